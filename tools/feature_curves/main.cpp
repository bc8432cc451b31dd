// feature_curves: detects the ridge and valley curves of a point cloud and
// writes them as polylines, PLY, OBJ, parametric curves (lines, arcs and
// B-splines fitted to them), a summary and a picture.  Parsing is in
// Options.h, reading in Input.h, the writers in Output.h, the picture in
// Render.h, the progress bar in Progress_bar.h; this file runs the detection
// and reports.  `feature_curves --help` documents it.
#include "Input.h"
#include "Options.h"
#include "Output.h"
#include "Progress_bar.h"
#include "Render.h"

#include <CGAL/Feature_curves/IO/read_polylines.h>
#include <CGAL/Feature_curves/IO/write_polylines.h>
#include <CGAL/Feature_curves/detect_feature_curves.h>
#include <CGAL/version.h>

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iomanip>
#include <iostream>
#include <iterator>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#ifndef FEATURE_CURVES_VERSION
#define FEATURE_CURVES_VERSION "unknown"
#endif

namespace {

namespace fcp = CGAL::Feature_curves::parameters;
using namespace feature_curves_tool;
typedef fc::Feature_curve_network<Kernel> Network;
typedef std::vector<std::vector<Point_3>> Polylines;
typedef std::chrono::steady_clock Clock;

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

// Ctrl-C and SIGTERM ask the library to stop (the callback returns false); a
// second signal ends the process at once.
std::atomic<bool> interrupt_requested{false};

extern "C" void on_signal(int signal)
{
  if (interrupt_requested.exchange(true)) {
    std::signal(signal, SIG_DFL);
    std::raise(signal);
  }
}

class Interrupted : public std::runtime_error
{
public:
  Interrupted() : std::runtime_error("interrupted: no file written") {}
};

// A parameter as the run used it, and whether it was the default.
struct Used_value
{
  double value = 0;
  bool is_default = true;
};

struct Used_parameters
{
  Used_value number_of_neighbors, degree_fitting, degree_monge, neighbor_radius, neighbor_radius_factor,
    ridge_threshold, valley_threshold, correlation_threshold, correlation_radius, ellipsoid_ratio, gap_cone_angle,
    maximum_gap_length, minimum_curve_length;
  bool join_t_junctions = true, join_t_junctions_default = true;
  bool incremental = false, policy_default = true;
};

// What the detection gives: the curves and the labels of each point.
struct Detection
{
  Network network;
  std::vector<fc::Feature_type> candidates, features;
  std::vector<fc::Principal_curvatures<Kernel>> curvatures;
  Used_parameters used;
};

template <class T>
Used_value used(const std::optional<T>& given, double value)
{
  return {value, !given.has_value()};
}

// Every parameter is passed as a std::optional: an empty one means the
// library's default, so one parameter pack serves every command line.
template <class ConcurrencyTag, class Policy>
void detect(const Point_set& points, const Parameters& p, const Policy& policy,
            const std::function<bool(double)>& callback, Detection& d)
{
  d.candidates.assign(points.size(), fc::Feature_type::NONE);
  d.features.assign(points.size(), fc::Feature_type::NONE);
  d.curvatures.assign(points.size(), fc::Principal_curvatures<Kernel>());
  const auto np = fcp::combine(
    CGAL::parameters::degree_fitting(p.degree_fitting).degree_monge(p.degree_monge).neighbor_radius(p.neighbor_radius)
      .callback(callback),
    fcp::number_of_neighbors(p.number_of_neighbors), fcp::neighbor_radius_factor(p.neighbor_radius_factor),
    fcp::ridge_threshold(p.ridge_threshold), fcp::valley_threshold(p.valley_threshold),
    fcp::correlation_threshold(p.correlation_threshold), fcp::correlation_radius(p.correlation_radius),
    fcp::ellipsoid_ratio(p.ellipsoid_ratio), fcp::gap_cone_angle(p.gap_cone_angle),
    fcp::maximum_gap_length(p.maximum_gap_length), fcp::minimum_curve_length(p.minimum_curve_length),
    fcp::join_t_junctions(p.join_t_junctions), fcp::neighborhood_policy(policy),
    fcp::candidate_map(CGAL::make_property_map(d.candidates)),
    fcp::feature_point_map(CGAL::make_property_map(d.features)),
    fcp::principal_curvatures_map(CGAL::make_property_map(d.curvatures)));
  d.network = fc::detect_feature_curves<ConcurrencyTag>(points, np);
  const fc::Detection_statistics& s = d.network.statistics;
  if (s.interrupted) return;

  // Every value as the library resolved it.
  const fc::Detection_parameters& r = s.parameters;
  Used_parameters& u = d.used;
  u.number_of_neighbors = used(p.number_of_neighbors, double(r.number_of_neighbors));
  u.degree_fitting = used(p.degree_fitting, double(r.degree_fitting));
  u.degree_monge = used(p.degree_monge, double(r.degree_monge));
  u.neighbor_radius = used(p.neighbor_radius, r.neighbor_radius);
  u.neighbor_radius_factor = used(p.neighbor_radius_factor,
                                  p.neighbor_radius_factor.value_or(fc::Default_parameters::neighbor_radius_factor));
  u.ridge_threshold = used(p.ridge_threshold, r.ridge_threshold);
  u.valley_threshold = used(p.valley_threshold, r.valley_threshold);
  u.correlation_threshold = used(p.correlation_threshold, r.correlation_threshold);
  u.correlation_radius = used(p.correlation_radius, r.correlation_radius);
  u.ellipsoid_ratio = used(p.ellipsoid_ratio, r.ellipsoid_ratio);
  u.gap_cone_angle = used(p.gap_cone_angle, r.gap_cone_angle);
  u.maximum_gap_length = used(p.maximum_gap_length, r.maximum_gap_length);
  u.minimum_curve_length = used(p.minimum_curve_length, r.minimum_curve_length);
  u.join_t_junctions = r.join_t_junctions;
  u.join_t_junctions_default = !p.join_t_junctions.has_value();
  u.incremental = p.heuristic.value_or(Heuristic::ELLIPSOID) == Heuristic::INCREMENTAL;
  u.policy_default = !p.heuristic.has_value();
}

template <class ConcurrencyTag>
void detect(const Point_set& points, const Parameters& p, const std::function<bool(double)>& callback,
            Detection& d)
{
  if (p.heuristic.value_or(Heuristic::ELLIPSOID) == Heuristic::INCREMENTAL)
    detect<ConcurrencyTag>(points, p, fc::Growing_sphere_neighborhood(), callback, d);
  else
    detect<ConcurrencyTag>(points, p, fc::Oriented_ellipsoid_neighborhood(), callback, d);
}

// The parametric curves fitted to the detected ones (--parametric, --parametric-polylines).
struct Fitting
{
  bool ran = false;
  Parametric_network network;
  Used_value fitting_tolerance, corner_angle;
  double seconds = 0;
};

struct Parametric_counts
{
  std::size_t lines = 0, arcs = 0, circles = 0, bsplines = 0;
  explicit Parametric_counts(const Parametric_network& n)
  {
    for (const auto& segment : n.segments) {
      const std::string type = parametric_type_name(segment);
      lines += type == "line";
      arcs += type == "arc";
      circles += type == "circle";
      bsplines += type == "bspline";
    }
  }
};

// Fits the curves of `n`; the tolerance is in units of the spacing the library measured.
Fitting fit(const Network& n, const Fitting_parameters& p)
{
  Fitting f;
  f.ran = true;
  f.fitting_tolerance = used(p.fitting_tolerance, p.fitting_tolerance.value_or(Fitting_defaults::fitting_tolerance));
  f.corner_angle = used(p.corner_angle, p.corner_angle.value_or(Fitting_defaults::corner_angle));
  const Clock::time_point start = Clock::now();
  f.network = fc::fit_parametric_curves(
    n, n.statistics.parameters.average_spacing,
    fcp::combine(fcp::fitting_tolerance(p.fitting_tolerance), fcp::corner_angle(p.corner_angle)));
  f.seconds = seconds_since(start);
  return f;
}

void report_fitting(const Fitting& f)
{
  const Parametric_counts c(f.network);
  std::cout << "parametric " << f.network.size() << " segments (" << c.lines << " lines, " << c.arcs << " arcs, "
            << c.circles << " circles, " << c.bsplines << " B-splines), " << f.network.junctions.size()
            << " junctions, tolerance " << f.network.tolerance << ", " << std::fixed << std::setprecision(3)
            << f.seconds << " s" << std::defaultfloat << "\n";
}

std::string read_text_file(const std::string& path)
{
  std::error_code error;
  std::ifstream is(path, std::ios::binary);
  if (!is || std::filesystem::is_directory(path, error))
    throw Usage_error("cannot read the configuration file '" + path + "'");
  std::string text((std::istreambuf_iterator<char>(is)), std::istreambuf_iterator<char>());
  if (is.bad()) throw Usage_error("error while reading the configuration file '" + path + "'");
  return text;
}

struct Curve_counts
{
  std::size_t ridges = 0, valleys = 0, closed = 0, vertices = 0;
  explicit Curve_counts(const Network& n)
  {
    for (fc::Feature_type t : n.types) {
      ridges += t == fc::Feature_type::RIDGE;
      valleys += t == fc::Feature_type::VALLEY;
    }
    for (const auto& polyline : n.polylines) {
      closed += polyline.size() > 2 && polyline.front() == polyline.back();
      vertices += polyline.size();
    }
  }
};

void report(const Options& options, const Point_set& points, const Network& result)
{
  const fc::Detection_statistics& s = result.statistics;
  const Curve_counts counts(result);
  const double total = s.phase_seconds[0] + s.phase_seconds[1] + s.phase_seconds[2] + s.phase_seconds[3];
  std::ostream& out = std::cout;
  out << "input     " << options.input << ": " << s.input_points << " points (" << s.distinct_points
      << " distinct), " << (points.has_normal_map() ? "with" : "without") << " normals\n"
      << "scale     average spacing " << s.parameters.average_spacing << ", k " << s.parameters.number_of_neighbors
      << ", omega " << s.parameters.neighbor_radius << ", ridge threshold " << s.parameters.ridge_threshold
      << ", valley threshold " << s.parameters.valley_threshold << "\n"
      << std::fixed << std::setprecision(3)
      << "phase 1   " << std::setw(8) << s.phase_seconds[0] << " s  curvatures: " << s.candidates
      << " candidates\n"
      << "phase 2   " << std::setw(8) << s.phase_seconds[1] << " s  linearity: " << s.feature_points
      << " feature points\n"
      << "phase 3   " << std::setw(8) << s.phase_seconds[2] << " s  growing: " << s.grown_polylines
      << " polylines\n"
      << "phase 4   " << std::setw(8) << s.phase_seconds[3] << " s  chaining: " << s.gaps_bridged
      << " gaps bridged, " << s.t_junctions << " T-junctions, " << s.short_curves_removed
      << " short curves removed\n"
      << "total     " << std::setw(8) << total << " s\n" << std::defaultfloat
      << "curves    " << result.polylines.size() << " polylines (" << counts.ridges << " ridges, "
      << counts.valleys << " valleys), " << result.junctions.size() << " junctions\n";
}

void write_json(std::ostream& os, const Options& options, const Point_set& points, const Detection& d,
                const Fitting& fitting, double reading_seconds)
{
  const Network& n = d.network;
  const fc::Detection_statistics& s = n.statistics;
  const Curve_counts counts(n);
  const Used_parameters& u = d.used;
  Json_writer json(os);
  json.begin_object();
  json.value("tool", "feature_curves").value("version", FEATURE_CURVES_VERSION).value("cgal_version", CGAL_VERSION_STR);

  json.begin_object("input").value("file", options.input).value("format", extension_of(options.input).substr(1));
  if (!options.config_file.empty()) json.value("config_file", options.config_file);
  json.value("points", s.input_points).value("distinct_points", s.distinct_points)
    .value("normals", points.has_normal_map());
  json.begin_array("properties", true);
  for (const std::string& name : points.properties())
    if (name != "index" && name != "point" && name != "normal") json.value(nullptr, name);
  json.end_array().end_object();

  json.begin_object("parameters");
  auto parameter = [&](const char* name, const Used_value& v) {
    json.begin_object(name, true).value("value", v.value).value("default", v.is_default).end_object();
  };
  parameter("number_of_neighbors", u.number_of_neighbors);
  parameter("degree_fitting", u.degree_fitting);
  parameter("degree_monge", u.degree_monge);
  parameter("neighbor_radius", u.neighbor_radius);
  parameter("neighbor_radius_factor", u.neighbor_radius_factor);
  parameter("ridge_threshold", u.ridge_threshold);
  parameter("valley_threshold", u.valley_threshold);
  json.begin_object("neighborhood_policy", true)
    .value("value", u.incremental ? "Growing_sphere_neighborhood" : "Oriented_ellipsoid_neighborhood")
    .value("default", u.policy_default)
    .end_object();
  parameter("correlation_threshold", u.correlation_threshold);
  parameter("correlation_radius", u.correlation_radius);
  parameter("ellipsoid_ratio", u.ellipsoid_ratio);
  parameter("gap_cone_angle", u.gap_cone_angle);
  parameter("maximum_gap_length", u.maximum_gap_length);
  json.begin_object("join_t_junctions", true)
    .value("value", u.join_t_junctions)
    .value("default", u.join_t_junctions_default)
    .end_object();
  parameter("minimum_curve_length", u.minimum_curve_length);
  if (fitting.ran) { // the parameters of fit_parametric_curves, when it ran
    parameter("fitting_tolerance", fitting.fitting_tolerance);
    parameter("corner_angle", fitting.corner_angle);
  }
  json.end_object();

  json.begin_object("scale").value("average_spacing", s.parameters.average_spacing).value("noise", s.parameters.noise)
    .value("neighbor_radius", s.parameters.neighbor_radius).end_object();

  json.begin_object("counts")
    .value("candidates", s.candidates)
    .value("feature_points", s.feature_points)
    .value("grown_polylines", s.grown_polylines)
    .value("gaps_bridged", s.gaps_bridged)
    .value("t_junctions", s.t_junctions)
    .value("short_curves_removed", s.short_curves_removed)
    .value("curves", n.polylines.size())
    .value("ridges", counts.ridges)
    .value("valleys", counts.valleys)
    .value("closed_curves", counts.closed)
    .value("curve_vertices", counts.vertices)
    .value("junctions", n.junctions.size());
  if (fitting.ran) {
    const Parametric_counts c(fitting.network);
    json.value("parametric_segments", fitting.network.size())
      .value("parametric_lines", c.lines)
      .value("parametric_arcs", c.arcs)
      .value("parametric_circles", c.circles)
      .value("parametric_bsplines", c.bsplines)
      .value("parametric_junctions", fitting.network.junctions.size());
  }
  json.end_object();

  const double detection = s.phase_seconds[0] + s.phase_seconds[1] + s.phase_seconds[2] + s.phase_seconds[3];
  json.begin_object("seconds")
    .value("reading", reading_seconds)
    .value("phase_1", s.phase_seconds[0])
    .value("phase_2", s.phase_seconds[1])
    .value("phase_3", s.phase_seconds[2])
    .value("phase_4", s.phase_seconds[3])
    .value("detection", detection);
  if (fitting.ran) json.value("fitting", fitting.seconds);
  json.end_object();
  json.value("concurrency", options.sequential ? "sequential" : "parallel_if_available");

  json.begin_array("outputs");
  for (const auto& file : options.output_files())
    json.begin_object(nullptr, true).value("option", file.first).value("file", file.second).end_object();
  json.end_array();
  json.end_object().finish();
}

std::array<double, 3> rgb(const Rgb& c) { return {c[0] / 255.0, c[1] / 255.0, c[2] / 255.0}; }

// The colour of point i in the picture, or nothing for the default.
std::optional<std::array<double, 3>> point_color(Point_colors mode, std::size_t i, const Detection& d,
                                                 const std::vector<Point_phase>& phases)
{
  const fc::Feature_type candidate = d.candidates[i], feature = d.features[i];
  const bool ridge = candidate == fc::Feature_type::RIDGE;
  switch (mode) {
  case Point_colors::PHASE: return rgb(phase_color(phases[i], candidate));
  case Point_colors::CANDIDATES:
    if (candidate == fc::Feature_type::NONE) return std::nullopt;
    return ridge ? std::array<double, 3>{0.93, 0.42, 0.36} : std::array<double, 3>{0.36, 0.52, 0.95};
  case Point_colors::FEATURES:
    if (feature != fc::Feature_type::NONE)
      return feature == fc::Feature_type::RIDGE ? std::array<double, 3>{0.88, 0.22, 0.16}
                                                : std::array<double, 3>{0.18, 0.36, 0.92};
    if (candidate == fc::Feature_type::NONE) return std::nullopt;
    return ridge ? std::array<double, 3>{0.98, 0.83, 0.80} : std::array<double, 3>{0.82, 0.87, 0.99};
  default: return std::nullopt;
  }
}

Image render_picture(const Options& options, const Point_set& points, const Detection& d,
                     const std::vector<Point_phase>& phases, const Polylines& given_curves,
                     const std::vector<fc::Feature_type>& given_types)
{
  const Render_options& r = options.render;
  Render_scene scene;
  const std::array<double, 3> plain = {0.82, 0.80, 0.76};
  std::size_t i = 0;
  for (auto it = points.begin(); it != points.end(); ++it, ++i) {
    const Point_3& p = points.point(*it);
    scene.points.push_back({p.x(), p.y(), p.z()});
    Vector_3 normal = d.curvatures[i].normal;
    if (!d.curvatures[i].valid && points.has_normal_map()) normal = points.normal(*it);
    scene.normals.push_back({normal.x(), normal.y(), normal.z()});
    scene.colors.push_back(point_color(r.point_colors, i, d, phases).value_or(plain));
  }
  if (r.draw_curves) {
    const bool given = !r.curves_file.empty();
    const Polylines& polylines = given ? given_curves : d.network.polylines;
    for (std::size_t c = 0; c < polylines.size(); ++c) {
      std::vector<std::array<double, 3>> curve;
      for (const Point_3& p : polylines[c]) curve.push_back({p.x(), p.y(), p.z()});
      scene.curves.push_back(std::move(curve));
      const fc::Feature_type type = given ? (c < given_types.size() ? given_types[c] : fc::Feature_type::NONE)
                                          : d.network.types[c];
      scene.curve_colors.push_back(rgb(Colors::of(type)));
    }
    if (!given)
      for (const Point_3& j : d.network.junctions) scene.markers.push_back({j.x(), j.y(), j.z()});
  }
  Render_settings settings;
  settings.width = r.width;
  settings.height = r.height;
  settings.views = r.views;
  settings.up_axis = r.up_axis;
  settings.curve_width_pixels = std::max(2.0, std::min(r.width, r.height) / 250.0);
  return render(scene, settings);
}

std::unique_ptr<Progress_bar> make_progress_bar(const Options& options)
{
  if (options.quiet || options.progress == Progress_mode::NEVER) return nullptr;
  const bool terminal = ::isatty(STDERR_FILENO) == 1;
  if (options.progress == Progress_mode::ALWAYS)
    return std::make_unique<Progress_bar>(std::cerr, terminal ? Progress_bar::Style::TERMINAL
                                                              : Progress_bar::Style::LINES, 0.0);
  if (!terminal) return nullptr;
  return std::make_unique<Progress_bar>(std::cerr, Progress_bar::Style::TERMINAL, 1.0);
}

int run(const std::vector<std::string>& arguments)
{
  Options options = parse_command_line(arguments);
  if (options.help) {
    std::cout << help_text("feature_curves");
    return 0;
  }
  if (options.version) {
    std::cout << "feature_curves " << FEATURE_CURVES_VERSION << " (CGAL " << CGAL_VERSION_STR << ")\n";
    return 0;
  }
  if (!options.config_file.empty())
    apply_configuration(parse_configuration(read_text_file(options.config_file), options.config_file),
                        options);
  check_complete(options);
  if (!options.quiet)
    for (const std::string& note : options.notes) std::cerr << "feature_curves: note: " << note << "\n";

  const Clock::time_point reading_start = Clock::now();
  const Point_set points = read_input(options.input);
  const double reading_seconds = seconds_since(reading_start);

  // Curves to draw instead of the detected ones.
  Polylines given_curves;
  std::vector<fc::Feature_type> given_types;
  if (!options.render.curves_file.empty()) {
    const std::string& file = options.render.curves_file;
    bool ok = false;
    try {
      ok = fc::IO::read_polylines(file, given_curves);
    } catch (const fc::Invalid_input_error& e) {
      std::string message = e.what(); // "Feature_curves: read_polylines: FILE, line N: ..."
      const std::string prefix = "Feature_curves: read_polylines: ";
      if (message.compare(0, prefix.size(), prefix) == 0) message.erase(0, prefix.size());
      throw Input_error(message);
    }
    if (!ok) throw Input_error("'" + file + "': cannot read polylines");
    if (!options.render.curve_types_file.empty())
      given_types = read_types(options.render.curve_types_file, given_curves.size());
  }

  // Every output gets its temporary file now, so that a bad path fails before the run.
  std::vector<std::unique_ptr<Atomic_output>> outputs;
  std::map<std::string, Atomic_output*> output_of;
  for (const auto& file : options.output_files()) {
    outputs.push_back(std::make_unique<Atomic_output>(file.second));
    output_of[file.first] = outputs.back().get();
  }

  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  Detection d;
  {
    std::unique_ptr<Progress_bar> bar = make_progress_bar(options);
    Progress_bar* shown = bar.get();
    const std::function<bool(double)> callback = [shown](double advancement) {
      if (shown) shown->update(advancement);
      return !interrupt_requested.load();
    };
    if (options.sequential) detect<CGAL::Sequential_tag>(points, options.parameters, callback, d);
    else detect<CGAL::Parallel_if_available_tag>(points, options.parameters, callback, d);
    if (bar) bar->finish(!d.network.statistics.interrupted);
  }
  if (d.network.statistics.interrupted || interrupt_requested.load()) throw Interrupted();
  if (!options.quiet) report(options, points, d.network);

  const Network& n = d.network;
  Fitting fitting;
  if (options.fits_parametric_curves()) {
    fitting = fit(n, options.fitting);
    if (!options.quiet) report_fitting(fitting);
  }
  if (interrupt_requested.load()) throw Interrupted();
  std::vector<Point_phase> phases;
  if (!options.points_output.empty() ||
      (!options.render_output.empty() && options.render.point_colors == Point_colors::PHASE))
    phases = classify_points(points, d.candidates, d.features, n.polylines, n.types, n.statistics.parameters.neighbor_radius);

  auto written = [&](const char* option) -> Atomic_output* {
    auto found = output_of.find(option);
    return found == output_of.end() ? nullptr : found->second;
  };
  if (Atomic_output* out = written("-o"))
    if (!fc::IO::write_polylines(out->stream(), n.polylines))
      throw Output_error("error while writing '" + out->path() + "'");
  if (Atomic_output* out = written("--types")) write_types(out->stream(), n.types);
  if (Atomic_output* out = written("--ply")) write_curves_ply(out->stream(), n.polylines, n.types, options.binary);
  if (Atomic_output* out = written("--obj")) write_curves_obj(out->stream(), n.polylines, n.types);
  if (Atomic_output* out = written("--parametric")) write_parametric_json(out->stream(), fitting.network);
  if (Atomic_output* out = written("--parametric-polylines"))
    if (!fc::IO::write_polylines(out->stream(), fitting.network.sample(n.statistics.parameters.average_spacing).polylines))
      throw Output_error("error while writing '" + out->path() + "'");
  if (Atomic_output* out = written("--points"))
    write_points_ply(out->stream(), points, phases, d.candidates, options.binary);
  if (Atomic_output* out = written("--render")) {
    const Image image = render_picture(options, points, d, phases, given_curves, given_types);
    const std::string error = image.write_png(out->temporary_path());
    if (!error.empty()) throw Output_error("cannot write '" + out->path() + "' (" + error + ")");
  }
  if (Atomic_output* out = written("--json")) write_json(out->stream(), options, points, d, fitting, reading_seconds);

  for (const auto& out : outputs) out->close();
  if (interrupt_requested.load()) throw Interrupted();
  for (const auto& out : outputs) out->commit();
  if (!options.quiet)
    for (const auto& out : outputs) std::cout << "wrote     " << out->path() << "\n";
  return 0;
}

// The option that sets the named parameter a library message starts with.
std::string option_hint(const std::string& message)
{
  for (const Parameter_option& o : parameter_options()) {
    const std::string name = std::string(o.library_name) + " ";
    if (message.compare(0, name.size(), name) == 0) return std::string(" (option ") + o.name + ")";
  }
  return {};
}

int fail(Exit_status status, const std::string& message)
{
  std::cout.flush();
  std::cerr << "feature_curves: error: " << message << "\n";
  return int(status);
}

} // namespace

int main(int argc, char* argv[])
{
  try {
    return run(std::vector<std::string>(argv + 1, argv + argc));
  } catch (const Usage_error& e) {
    return fail(Exit_status::USAGE, e.what());
  } catch (const Input_error& e) {
    return fail(Exit_status::INPUT, e.what());
  } catch (const fc::Invalid_input_error& e) {
    std::string message = e.what();
    const std::string prefix = "Feature_curves: ";
    if (message.compare(0, prefix.size(), prefix) == 0) message.erase(0, prefix.size());
    return fail(Exit_status::REFUSED, "refused by the library: " + message + option_hint(message));
  } catch (const Output_error& e) {
    return fail(Exit_status::OUTPUT, e.what());
  } catch (const Interrupted& e) {
    return fail(Exit_status::INTERRUPTED, e.what());
  } catch (const std::exception& e) {
    return fail(Exit_status::INTERNAL, std::string("unexpected: ") + e.what());
  } catch (...) {
    return fail(Exit_status::INTERNAL, "unexpected exception");
  }
}
