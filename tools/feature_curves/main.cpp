// feature_curves: detects the ridge and valley curves of a point cloud and
// writes them as polylines, PLY, OBJ, parametric curves (lines, arcs and
// B-splines fitted to them), a summary and a picture.  This file runs the
// steps and turns errors into exit statuses; the headers below it, layer by
// layer, are listed in README.md.  `feature_curves --help` documents the tool.
#include "Atomic_output.h"
#include "Check_options.h"
#include "Curve_files.h"
#include "Detection.h"
#include "Help.h"
#include "Input.h"
#include "Input_curves.h"
#include "Options.h"
#include "Parametric_json.h"
#include "Parse_options.h"
#include "Picture.h"
#include "Point_phases.h"
#include "Points_ply.h"
#include "Progress_bar.h"
#include "Report.h"
#include "Summary_json.h"
#include "Tiled_detection.h"
#include "Types.h"

#include <CGAL/Feature_curves/IO/write_polylines.h>
#include <CGAL/version.h>

#include <unistd.h>

#include <atomic>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <iterator>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace {

using namespace feature_curves_tool;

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

// The command line, under it the configuration file, checked complete.
Options read_options(const std::vector<std::string>& arguments)
{
  Options options = parse_command_line(arguments);
  if (options.help || options.version) return options;
  if (!options.config_file.empty())
    apply_configuration(parse_configuration(read_text_file(options.config_file), options.config_file),
                        options);
  check_complete(options);
  if (!options.quiet)
    for (const std::string& note : options.notes) std::cerr << "feature_curves: note: " << note << "\n";
  return options;
}

// The curves of --render-curves FILE when it is no output of this run (which
// Check_options.h allows only for -o and --parametric-polylines, drawn from
// the run itself), read before the run.
Network read_given_curves(const Options& options)
{
  Network given;
  const Render_options& r = options.render;
  if (r.curves_file.empty() || !options.output_option_of(r.curves_file).empty()) return given;
  given.polylines = read_curves(r.curves_file);
  if (!r.curve_types_file.empty()) given.types = read_types(r.curve_types_file, given.polylines.size());
  return given;
}

// Every output of the run, each with its temporary file from the start, so
// that a bad path fails before the run.
class Outputs
{
public:
  explicit Outputs(const Options& options)
  {
    for (const auto& file : options.output_files()) {
      m_outputs.push_back(std::make_unique<Atomic_output>(file.second));
      m_by_option[file.first] = m_outputs.back().get();
    }
  }

  // The output of `option`, or nullptr if the run does not write it.
  Atomic_output* operator()(const char* option) const
  {
    const auto found = m_by_option.find(option);
    return found == m_by_option.end() ? nullptr : found->second;
  }

  // Renames every output onto its destination once all are complete.
  void commit(bool quiet)
  {
    for (const auto& out : m_outputs) out->close();
    if (interrupt_requested.load()) throw Interrupted();
    for (const auto& out : m_outputs) out->commit();
    if (!quiet)
      for (const auto& out : m_outputs) std::cout << "wrote     " << out->path() << "\n";
  }

private:
  std::vector<std::unique_ptr<Atomic_output>> m_outputs;
  std::map<std::string, Atomic_output*> m_by_option;
};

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

// The detection (on the points, or tile by tile from INPUT), with the
// progress bar and Ctrl-C.
Detection run_detection(const Options& options, const Point_set& points)
{
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  Detection d;
  std::unique_ptr<Progress_bar> bar = make_progress_bar(options);
  Progress_bar* shown = bar.get();
  const std::function<bool(double)> callback = [shown](double advancement) {
    if (shown) shown->update(advancement);
    return !interrupt_requested.load();
  };
  if (options.tiles.enabled) {
    if (options.sequential) detect_tiled<CGAL::Sequential_tag>(options, callback, d);
    else detect_tiled<CGAL::Parallel_if_available_tag>(options, callback, d);
  } else {
    if (options.sequential) detect<CGAL::Sequential_tag>(points, options.parameters, callback, d);
    else detect<CGAL::Parallel_if_available_tag>(points, options.parameters, callback, d);
  }
  if (bar) bar->finish(!d.network.statistics.interrupted);
  if (d.network.statistics.interrupted || interrupt_requested.load()) throw Interrupted();
  return d;
}

void write_polylines_to(Atomic_output& out, const Polylines& polylines)
{
  if (!fc::IO::write_polylines(out.stream(), polylines)) throw Output_error("error while writing '" + out.path() + "'");
}

// What a run has to write.
struct Results
{
  const Point_set& points;
  const Detection& detection;
  const Fitting& fitting;
  const Network& sampled; ///< the fitted segments sampled back into polylines, if the run needs them
  const std::vector<Point_phase>& phases;
  const Network& given;   ///< the curves of --render-curves FILE, if read
  double reading_seconds;
};

// The curves that --render draws, or nullptr for none.
const Network* curves_to_draw(const Options& options, const Results& r)
{
  const Render_options& render = options.render;
  if (!render.draw_curves) return nullptr;
  if (render.curves_file.empty()) return &r.detection.network;
  const std::string own = options.output_option_of(render.curves_file);
  if (own == "-o") return &r.detection.network;
  if (own == "--parametric-polylines") return &r.sampled;
  return &r.given;
}

void write_outputs(const Options& options, const Results& r, const Outputs& written)
{
  const Network& n = r.detection.network;
  if (Atomic_output* out = written("-o")) write_polylines_to(*out, n.polylines);
  if (Atomic_output* out = written("--types")) write_types(out->stream(), n.types);
  if (Atomic_output* out = written("--ply")) write_curves_ply(out->stream(), n.polylines, n.types, options.binary);
  if (Atomic_output* out = written("--obj")) write_curves_obj(out->stream(), n.polylines, n.types);
  if (Atomic_output* out = written("--parametric")) write_parametric_json(out->stream(), r.fitting.network);
  if (Atomic_output* out = written("--parametric-polylines")) write_polylines_to(*out, r.sampled.polylines);
  if (Atomic_output* out = written("--parametric-types")) write_types(out->stream(), r.sampled.types);
  if (Atomic_output* out = written("--points"))
    write_points_ply(out->stream(), r.points, r.phases, r.detection.candidates, options.binary);
  if (Atomic_output* out = written("--render")) {
    const Image image = render_picture(options.render, r.points, r.detection, r.phases, curves_to_draw(options, r));
    const std::string error = image.write_png(out->temporary_path());
    if (!error.empty()) throw Output_error("cannot write '" + out->path() + "' (" + error + ")");
  }
  if (Atomic_output* out = written("--json"))
    write_summary_json(out->stream(), options, r.points, r.detection, r.fitting, r.reading_seconds);
}

int run(const std::vector<std::string>& arguments)
{
  const Options options = read_options(arguments);
  if (options.help) {
    std::cout << help_text("feature_curves");
    return 0;
  }
  if (options.version) {
    std::cout << "feature_curves " << FEATURE_CURVES_VERSION << " (CGAL " << CGAL_VERSION_STR << ")\n";
    return 0;
  }
  // A step of a distributed tiled run: only the last writes the outputs.
  Detection step;
  if (!options.tiles.step.empty()) {
    const bool curves = options.sequential ? run_tile_step<CGAL::Sequential_tag>(options, step, std::cout)
                                           : run_tile_step<CGAL::Parallel_if_available_tag>(options, step, std::cout);
    if (!curves) return 0;
  }
  const Clock::time_point reading_start = Clock::now();
  // A tiled run reads INPUT itself, tile by tile.
  const Point_set points = options.tiles.enabled ? tiled_input(options) : read_input(options.input);
  const double reading_seconds = seconds_since(reading_start);
  const Network given = read_given_curves(options);
  Outputs outputs(options);

  const Detection d = options.tiles.step.empty() ? run_detection(options, points) : step;
  if (!options.quiet) report(std::cout, options, points, d.network);
  const Network& n = d.network;
  Fitting fitting;
  if (options.fits_parametric_curves()) {
    fitting = fit(n, options.fitting);
    if (!options.quiet) report_fitting(std::cout, fitting);
  }
  if (interrupt_requested.load()) throw Interrupted();
  const Network sampled =
    options.samples_parametric_curves() ? fitting.network.sample(n.statistics.parameters.average_spacing) : Network();
  std::vector<Point_phase> phases;
  if (!options.points_output.empty() ||
      (!options.render_output.empty() && options.render.point_colors == Point_colors::PHASE))
    phases = classify_points(points, d.candidates, d.features, n.polylines, n.types, n.statistics.parameters.neighbor_radius);

  write_outputs(options, {points, d, fitting, sampled, phases, given, reading_seconds}, outputs);
  outputs.commit(options.quiet);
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
  } catch (const fc::IO::Read_error& e) {
    return fail(Exit_status::INPUT, e.what());
  } catch (const fc::Tile_file_error& e) {
    return fail(Exit_status::OUTPUT, e.what());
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
