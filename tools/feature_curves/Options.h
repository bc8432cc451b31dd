// Command line and configuration file of the `feature_curves` tool.
//
// Pure parsing: no function here reads a file or prints anything, so that the
// whole header can be unit-tested and fuzzed.  Every detection parameter is
// described once, in `parameter_options()`; the command line, the
// configuration file and `--help` all read that table, so a new parameter is
// one line there, one member of `Parameters` (and of `override_with()`), and
// its use in main.cpp.
#ifndef FEATURE_CURVES_TOOL_OPTIONS_H
#define FEATURE_CURVES_TOOL_OPTIONS_H

#include <CGAL/Feature_curves/IO/read_polylines.h> // the package's strict number parsing
#include <CGAL/Feature_curves/Default_parameters.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cstddef>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace feature_curves_tool {

/// Neighbourhood of phase 2: the thesis' "PCA" heuristic (an ellipsoid along the
/// feature direction) or its "incremental" one (Pang & Pang's growing sphere).
enum class Heuristic { ELLIPSOID, INCREMENTAL };

/// Defaults of `fit_parametric_curves()`, which the library keeps in its
/// header; the tests check that both agree.
struct Fitting_defaults
{
  static constexpr double fitting_tolerance = 2.0; // in average spacings
  static constexpr double corner_angle = 45.0;     // degrees
};

/// The parameters of `fit_parametric_curves()` (`--fitting-tolerance`,
/// `--corner-angle`); an unset member means the library's default.  The
/// parser checks their ranges, so that a bad value is a usage error.
struct Fitting_parameters
{
  std::optional<double> fitting_tolerance; // in average spacings, positive
  std::optional<double> corner_angle;      // degrees, in (0, 180)
};

/// Defaults of the parameters whose defaults the library keeps outside
/// `internal::Default_parameters` (its `Fit_settings`); the tests check that
/// both agree.  Without --neighbors the library chooses k itself: this one on
/// clean data, more on noisy data.
struct Fit_defaults
{
  static constexpr long long number_of_neighbors = 24;
  static constexpr long long degree_fitting = 2;
  static constexpr long long degree_monge = 2;
};

/// The parameters of `detect_feature_curves()`; an unset member means "the
/// library's default", which for lengths and thresholds depends on omega.
struct Parameters
{
  std::optional<long long> number_of_neighbors;  // k
  std::optional<double> neighbor_radius;         // omega
  std::optional<double> neighbor_radius_factor;  // kappa
  std::optional<double> ridge_threshold;         // upper_bound
  std::optional<double> valley_threshold;        // lower_bound
  std::optional<double> correlation_threshold;   // sigma
  std::optional<double> correlation_radius;      // delta
  std::optional<double> ellipsoid_ratio;         // c
  std::optional<double> gap_cone_angle;          // xi, degrees
  std::optional<double> maximum_gap_length;
  std::optional<double> minimum_curve_length;
  std::optional<long long> degree_fitting;
  std::optional<long long> degree_monge;
  std::optional<Heuristic> heuristic;
  std::optional<bool> join_t_junctions;

  /// Takes every member that `other` sets.
  void override_with(const Parameters& other)
  {
    auto take = [](auto& mine, const auto& theirs) {
      if (theirs) mine = theirs;
    };
    take(number_of_neighbors, other.number_of_neighbors);
    take(neighbor_radius, other.neighbor_radius);
    take(neighbor_radius_factor, other.neighbor_radius_factor);
    take(ridge_threshold, other.ridge_threshold);
    take(valley_threshold, other.valley_threshold);
    take(correlation_threshold, other.correlation_threshold);
    take(correlation_radius, other.correlation_radius);
    take(ellipsoid_ratio, other.ellipsoid_ratio);
    take(gap_cone_angle, other.gap_cone_angle);
    take(maximum_gap_length, other.maximum_gap_length);
    take(minimum_curve_length, other.minimum_curve_length);
    take(degree_fitting, other.degree_fitting);
    take(degree_monge, other.degree_monge);
    take(heuristic, other.heuristic);
    take(join_t_junctions, other.join_t_junctions);
  }
};

/// When the progress bar is drawn on stderr.
enum class Progress_mode
{
  AUTO,   ///< when stderr is a terminal, once the run has lasted a second
  ALWAYS, ///< from the start, terminal or not (a line per tenth when not)
  NEVER
};

/// How `--render` colours the points.
enum class Point_colors
{
  PLAIN,      ///< one colour, shaded
  PHASE,      ///< by the last phase each point reached (as `--points`)
  CANDIDATES, ///< phase 1: ridge and valley candidates
  FEATURES    ///< phase 2: ridge and valley feature points, rejected candidates light
};

/// What `--render` draws and from where.
struct Render_options
{
  std::vector<std::array<double, 2>> views = {{30, 20}, {210, 20}}; ///< (azimuth, elevation), degrees
  bool views_given = false; ///< the first --view replaces the default views
  int up_axis = 2;          ///< 0, 1, 2: x, y or z up
  int width = 800, height = 800; ///< of one view, in pixels
  Point_colors point_colors = Point_colors::PLAIN;
  bool draw_curves = true;  ///< --render-curves none: false
  std::string curves_file;  ///< --render-curves FILE: these polylines instead of the detected ones
  std::string curve_types_file; ///< --render-curve-types: the types of those polylines
};

/// Everything the tool needs to run.
struct Options
{
  std::string input;        ///< INPUT, or the configuration's `file=`
  std::string output;       ///< -o: the polylines
  std::string types_output; ///< --types: one word per polyline
  std::string ply_output;   ///< --ply: the curves as a PLY of vertices and edges
  std::string obj_output;   ///< --obj: the curves as OBJ `l` lines
  std::string points_output; ///< --points: the input points coloured by phase, PLY
  std::string json_output;  ///< --json: summary of the run
  std::string render_output; ///< --render: a picture, PNG
  std::string parametric_output; ///< --parametric: the fitted lines, arcs and B-splines, JSON
  std::string parametric_polylines_output; ///< --parametric-polylines: those sampled back into polylines
  std::string config_file;  ///< --config
  bool binary = false;      ///< --binary: binary PLY files
  bool help = false;
  bool version = false;
  bool quiet = false;       ///< nothing on stdout, no progress bar, no notes; errors only
  bool sequential = false;  ///< Sequential_tag instead of Parallel_if_available_tag
  Progress_mode progress = Progress_mode::AUTO;
  Render_options render;
  Parameters parameters;
  Fitting_parameters fitting;
  std::vector<std::string> notes; ///< remarks for the user (e.g. ignored keys)

  /// Whether the run fits parametric curves (an output needs them).
  bool fits_parametric_curves() const { return !parametric_output.empty() || !parametric_polylines_output.empty(); }

  /// The files this run writes, in the order it writes them, with their options.
  std::vector<std::pair<const char*, std::string>> output_files() const
  {
    std::vector<std::pair<const char*, std::string>> files;
    auto add = [&](const char* option, const std::string& file) {
      if (!file.empty()) files.emplace_back(option, file);
    };
    add("-o", output);
    add("--types", types_output);
    add("--ply", ply_output);
    add("--obj", obj_output);
    add("--parametric", parametric_output);
    add("--parametric-polylines", parametric_polylines_output);
    add("--points", points_output);
    add("--render", render_output);
    add("--json", json_output);
    return files;
  }
};

/// What a configuration file sets.
struct Configuration
{
  std::string file; ///< `file=`, empty if absent
  Parameters parameters;
  std::vector<std::string> notes;
};

/// A bad command line or configuration file; `what()` is a one-line message.
class Usage_error : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};

/// One detection parameter as the command line, the configuration file and
/// `--help` see it.  `set` parses a value and returns an empty string, or a
/// description of what is wrong with the value.
struct Parameter_option
{
  const char* name;         ///< "--kappa"
  const char* alias;        ///< second name or nullptr
  const char* metavar;      ///< "K", or nullptr for a flag
  const char* flag_value;   ///< the value a flag stands for
  bool has_config_key;      ///< the configuration file knows it by its name with '_' for '-'
  const char* library_name; ///< the named parameter of detect_feature_curves()
  std::string default_text;
  const char* meaning;
  std::string (*set)(Parameters&, std::string_view);
};

namespace internal {

using CGAL::Feature_curves::IO::internal::Number_status;
using CGAL::Feature_curves::IO::internal::describe;

inline std::string quote(std::string_view s) { return "'" + std::string(s) + "'"; }

inline std::string lower(std::string_view s)
{
  std::string r(s);
  for (char& c : r) c = char(std::tolower(static_cast<unsigned char>(c)));
  return r;
}

inline std::string number_error(std::string_view value, Number_status status, const char* what)
{
  if (status == Number_status::EMPTY) return std::string("missing value (expected ") + what + ")";
  return quote(value) + " is " + describe(status) + " (expected " + what + ")";
}

template <std::optional<double> Parameters::*Member, bool allow_infinity = false>
std::string set_double(Parameters& p, std::string_view value)
{
  double x = 0;
  const Number_status s = CGAL::Feature_curves::IO::internal::parse_double(value, x, allow_infinity);
  if (s != Number_status::OK)
    return number_error(value, s, allow_infinity ? "a number or +-inf" : "a finite number");
  p.*Member = x;
  return {};
}

template <std::optional<long long> Parameters::*Member>
std::string set_integer(Parameters& p, std::string_view value)
{
  long long x = 0;
  const Number_status s = CGAL::Feature_curves::IO::internal::parse_integer(value, x);
  if (s != Number_status::OK) return number_error(value, s, "an integer");
  p.*Member = x;
  return {};
}

inline std::string set_heuristic(Parameters& p, std::string_view value)
{
  const std::string v = lower(value);
  if (v == "ellipsoid" || v == "pca") p.heuristic = Heuristic::ELLIPSOID;
  else if (v == "incremental") p.heuristic = Heuristic::INCREMENTAL;
  else return quote(value) + " is not a heuristic (expected ellipsoid, pca or incremental)";
  return {};
}

inline std::string set_join(Parameters& p, std::string_view value)
{
  const std::string v = lower(value);
  if (v == "true" || v == "1" || v == "yes") p.join_t_junctions = true;
  else if (v == "false" || v == "0" || v == "no") p.join_t_junctions = false;
  else return quote(value) + " is not a boolean (expected true or false)";
  return {};
}

inline std::string number_text(double x)
{
  std::ostringstream s;
  s << x;
  return s.str();
}

inline std::string times_omega(double factor) { return number_text(factor) + " omega"; }
// The default curvature thresholds, as detect_feature_curves() sets them.
inline std::string threshold_default(double factor)
{
  const double exponent = CGAL::Feature_curves::Default_parameters::threshold_growth_exponent;
  const std::string k = std::to_string(Fit_defaults::number_of_neighbors);
  return number_text(factor) + " / omega, times (k / " + k + ")^" + number_text(exponent) + " for k > " + k +
         " neighbours";
}

inline std::string_view trim(std::string_view s)
{
  while (!s.empty() && CGAL::Feature_curves::IO::internal::is_space(s.front())) s.remove_prefix(1);
  while (!s.empty() && CGAL::Feature_curves::IO::internal::is_space(s.back())) s.remove_suffix(1);
  return s;
}

// "--max-gap" -> "max_gap"
inline std::string config_key(const char* option_name)
{
  std::string key(option_name + 2);
  std::replace(key.begin(), key.end(), '-', '_');
  return key;
}

// "AZ,EL" in degrees: the azimuth around the up axis, the elevation above the
// horizontal plane, in [-90, 90].
inline std::array<double, 2> parse_view(std::string_view value)
{
  namespace io = CGAL::Feature_curves::IO::internal;
  const std::size_t comma = value.find(',');
  std::array<double, 2> view = {0, 0};
  if (comma == std::string_view::npos ||
      io::parse_double(value.substr(0, comma), view[0]) != Number_status::OK ||
      io::parse_double(value.substr(comma + 1), view[1]) != Number_status::OK)
    throw Usage_error("option --view: " + quote(value) + " is not AZIMUTH,ELEVATION in degrees (e.g. 30,20)");
  if (!(view[1] >= -90 && view[1] <= 90))
    throw Usage_error("option --view: the elevation " + quote(value.substr(comma + 1)) + " is not in [-90, 90]");
  return view;
}

// The value of --fitting-tolerance (positive) or --corner-angle (in (0, 180)):
// a finite number in range, else a usage error naming the option.
inline double parse_fitting_value(const std::string& option, std::string_view value)
{
  namespace io = CGAL::Feature_curves::IO::internal;
  const bool angle = option == "--corner-angle";
  const char* expected = angle ? "an angle in degrees, in (0, 180)" : "a positive number of average spacings";
  double x = 0;
  const Number_status s = io::parse_double(value, x);
  if (s != Number_status::OK) throw Usage_error("option " + option + ": " + number_error(value, s, expected));
  if (angle ? !(x > 0 && x < 180) : !(x > 0))
    throw Usage_error("option " + option + ": " + quote(value) + " is out of range (expected " + expected + ")");
  return x;
}

// "W" or "WxH", in pixels, each in [16, 8192].
inline void parse_size(std::string_view value, int& width, int& height)
{
  namespace io = CGAL::Feature_curves::IO::internal;
  const std::size_t x = std::min(value.find('x'), value.size());
  long long w = 0, h = 0;
  const bool ok = io::parse_integer(value.substr(0, x), w) == Number_status::OK &&
                  (x == value.size() ? (h = w, true)
                                     : io::parse_integer(value.substr(x + 1), h) == Number_status::OK);
  if (!ok || w < 16 || h < 16 || w > 8192 || h > 8192)
    throw Usage_error("option --render-size: " + quote(value) +
                      " is not WIDTH or WIDTHxHEIGHT in pixels, each in [16, 8192]");
  width = int(w);
  height = int(h);
}

} // namespace internal

/// The table of the detection parameters, in the order of `--help`.
inline const std::vector<Parameter_option>& parameter_options()
{
  using namespace internal;
  typedef CGAL::Feature_curves::Default_parameters D;
  typedef Parameters P;
  static const std::vector<Parameter_option> table = {
    {"--neighbors", nullptr, "K", nullptr, true, "number_of_neighbors",
     std::to_string(Fit_defaults::number_of_neighbors) + ", more on noisy points",
     "k nearest neighbours of the jet fit, phase 1", &set_integer<&P::number_of_neighbors>},
    {"--degree-fitting", nullptr, "D", nullptr, true, "degree_fitting",
     std::to_string(Fit_defaults::degree_fitting), "degree of the fitted jet, 2 to 4",
     &set_integer<&P::degree_fitting>},
    {"--degree-monge", nullptr, "D", nullptr, true, "degree_monge",
     std::to_string(Fit_defaults::degree_monge), "degree of the Monge form, 2 to degree-fitting",
     &set_integer<&P::degree_monge>},
    {"--kappa", nullptr, "KAPPA", nullptr, true, "neighbor_radius_factor",
     number_text(D::neighbor_radius_factor), "omega = kappa * average spacing, unless --radius",
     &set_double<&P::neighbor_radius_factor>},
    {"--radius", nullptr, "OMEGA", nullptr, true, "neighbor_radius",
     "kappa * spacing, more on noisy points", "omega, the scale of every other length",
     &set_double<&P::neighbor_radius>},
    {"--upper-bound", "--ridge-threshold", "U", nullptr, true, "ridge_threshold",
     threshold_default(D::ridge_threshold_factor),
     "curvature above which a point is a ridge candidate (inf: no ridges)",
     &set_double<&P::ridge_threshold, true>},
    {"--lower-bound", "--valley-threshold", "L", nullptr, true, "valley_threshold",
     threshold_default(D::valley_threshold_factor),
     "curvature below which a point is a valley candidate, negative (-inf: no valleys)",
     &set_double<&P::valley_threshold, true>},
    {"--heuristic", nullptr, "NAME", nullptr, true, "neighborhood_policy", "ellipsoid",
     "phase 2 neighbourhood: ellipsoid (alias pca: Oriented_ellipsoid_neighborhood) or "
     "incremental (Growing_sphere_neighborhood)",
     &set_heuristic},
    {"--sigma", "--correlation-threshold", "SIGMA", nullptr, true, "correlation_threshold",
     number_text(D::correlation_threshold), "minimum linearity of a candidate's neighbourhood, in [0, 1]",
     &set_double<&P::correlation_threshold>},
    {"--delta", "--correlation-radius", "DELTA", nullptr, true, "correlation_radius",
     times_omega(D::correlation_radius_factor), "size of the neighbourhood of phase 2",
     &set_double<&P::correlation_radius>},
    {"--ellipsoid-ratio", nullptr, "C", nullptr, true, "ellipsoid_ratio",
     number_text(D::ellipsoid_ratio), "short / long axes of the ellipsoid, in (0, 1]",
     &set_double<&P::ellipsoid_ratio>},
    {"--xi", "--gap-cone-angle", "DEGREES", nullptr, true, "gap_cone_angle",
     number_text(D::gap_cone_angle), "half-angle of the cone in which a curve end looks for another, in (0, 90)",
     &set_double<&P::gap_cone_angle>},
    {"--max-gap", nullptr, "LENGTH", nullptr, true, "maximum_gap_length",
     times_omega(D::maximum_gap_factor), "longest gap bridged (phase 4)", &set_double<&P::maximum_gap_length>},
    {"--min-length", nullptr, "LENGTH", nullptr, true, "minimum_curve_length",
     times_omega(D::minimum_curve_length_factor), "isolated curves shorter than this are dropped",
     &set_double<&P::minimum_curve_length>},
    {"--join-tees", nullptr, nullptr, "true", true, "join_t_junctions", "on",
     "join curve ends to the inside of other curves (T-junctions); key join_tees=true|false", &set_join},
    {"--no-join-tees", nullptr, nullptr, "false", false, "join_t_junctions", "",
     "do not join T-junctions", &set_join},
  };
  return table;
}

/// Finds a parameter option by its name or alias; nullptr if none.
inline const Parameter_option* find_parameter_option(std::string_view name)
{
  for (const Parameter_option& o : parameter_options())
    if (name == o.name || (o.alias && name == o.alias)) return &o;
  return nullptr;
}

/// Parses the arguments after the program name.  Options take their value as
/// the next argument or after '=' (`--kappa 2` or `--kappa=2`); a value may
/// start with '-' (`--lower-bound -3`).  `--` ends the options.  Later
/// occurrences of an option override earlier ones.
/// \throws Usage_error on an unknown option, a missing or malformed value or a second INPUT.
inline Options parse_command_line(const std::vector<std::string>& arguments)
{
  Options options;
  bool only_positional = false;
  for (std::size_t i = 0; i < arguments.size(); ++i) {
    const std::string& argument = arguments[i];
    if (only_positional || argument.empty() || argument[0] != '-' || argument == "-") {
      if (!options.input.empty())
        throw Usage_error("more than one INPUT: " + internal::quote(options.input) + " and " +
                          internal::quote(argument));
      options.input = argument;
      continue;
    }
    if (argument == "--") {
      only_positional = true;
      continue;
    }
    std::string name = argument;
    std::optional<std::string> inline_value;
    if (argument.compare(0, 2, "--") == 0) {
      const std::size_t eq = argument.find('=');
      if (eq != std::string::npos) {
        name = argument.substr(0, eq);
        inline_value = argument.substr(eq + 1);
      }
    }
    auto value = [&]() -> std::string {
      if (inline_value) return *inline_value;
      if (i + 1 >= arguments.size()) throw Usage_error("option " + name + " needs a value");
      return arguments[++i];
    };
    auto no_value = [&]() {
      if (inline_value) throw Usage_error("option " + name + " takes no value");
    };

    if (name == "-h" || name == "--help") {
      no_value();
      options.help = true;
    } else if (name == "-o" || name == "--output") {
      options.output = value();
      if (options.output.empty()) throw Usage_error("option " + name + " needs a file name");
    } else if (name == "--types") {
      options.types_output = value();
      if (options.types_output.empty()) throw Usage_error("option --types needs a file name");
    } else if (name == "--config") {
      options.config_file = value();
      if (options.config_file.empty()) throw Usage_error("option --config needs a file name");
    } else if (name == "--ply" || name == "--obj" || name == "--points" || name == "--json" ||
               name == "--render" || name == "--render-curve-types" || name == "--parametric" ||
               name == "--parametric-polylines") {
      std::string& file = name == "--ply"        ? options.ply_output
                        : name == "--obj"        ? options.obj_output
                        : name == "--points"     ? options.points_output
                        : name == "--json"       ? options.json_output
                        : name == "--render"     ? options.render_output
                        : name == "--parametric" ? options.parametric_output
                        : name == "--parametric-polylines" ? options.parametric_polylines_output
                                                 : options.render.curve_types_file;
      file = value();
      if (file.empty()) throw Usage_error("option " + name + " needs a file name");
    } else if (name == "--sequential" || name == "--binary" || name == "-q" || name == "--quiet" ||
               name == "--version") {
      no_value();
      bool& flag = name == "--sequential" ? options.sequential
                 : name == "--binary"     ? options.binary
                 : name == "--version"    ? options.version
                                          : options.quiet;
      flag = true;
    } else if (name == "--fitting-tolerance") {
      options.fitting.fitting_tolerance = internal::parse_fitting_value(name, value());
    } else if (name == "--corner-angle") {
      options.fitting.corner_angle = internal::parse_fitting_value(name, value());
    } else if (name == "--progress") {
      const std::string v = internal::lower(value());
      if (v == "auto") options.progress = Progress_mode::AUTO;
      else if (v == "always") options.progress = Progress_mode::ALWAYS;
      else if (v == "never") options.progress = Progress_mode::NEVER;
      else throw Usage_error("option --progress: " + internal::quote(v) + " is not one of auto, always, never");
    } else if (name == "--view") {
      const std::array<double, 2> view = internal::parse_view(value());
      if (!options.render.views_given) options.render.views.clear();
      options.render.views_given = true;
      options.render.views.push_back(view);
    } else if (name == "--up-axis") {
      const std::string v = internal::lower(value());
      if (v == "x") options.render.up_axis = 0;
      else if (v == "y") options.render.up_axis = 1;
      else if (v == "z") options.render.up_axis = 2;
      else throw Usage_error("option --up-axis: " + internal::quote(v) + " is not one of x, y, z");
    } else if (name == "--render-size") {
      internal::parse_size(value(), options.render.width, options.render.height);
    } else if (name == "--render-points") {
      const std::string v = internal::lower(value());
      if (v == "plain") options.render.point_colors = Point_colors::PLAIN;
      else if (v == "phase") options.render.point_colors = Point_colors::PHASE;
      else if (v == "candidates") options.render.point_colors = Point_colors::CANDIDATES;
      else if (v == "features") options.render.point_colors = Point_colors::FEATURES;
      else
        throw Usage_error("option --render-points: " + internal::quote(v) +
                          " is not one of plain, phase, candidates, features");
    } else if (name == "--render-curves") {
      const std::string v = value();
      if (v.empty()) throw Usage_error("option --render-curves needs 'detected', 'none' or a file name");
      options.render.draw_curves = v != "none";
      options.render.curves_file = v == "none" || v == "detected" ? std::string() : v;
    } else if (const Parameter_option* o = find_parameter_option(name)) {
      std::string v;
      if (o->metavar) v = value();
      else {
        no_value();
        v = o->flag_value;
      }
      const std::string error = o->set(options.parameters, v);
      if (!error.empty()) throw Usage_error("option " + name + ": " + error);
    } else {
      throw Usage_error("unknown option " + internal::quote(name) + " (see --help)");
    }
  }
  return options;
}

/// Parses the thesis' configuration file: `key=value` lines, `#` starting a
/// comment (to the end of the line), blank lines and whitespace around keys and
/// values ignored.  Keys: `file` (the input), `kappa`, `lower_bound`,
/// `upper_bound`, `heuristic` (pca|incremental|ellipsoid), `join_tees`
/// (true|false), `ground_truth` (accepted, ignored: noted in `notes`), and the
/// long name of every other parameter option with '_' for '-' (`neighbors`,
/// `sigma`, `correlation_threshold`, `max_gap`, ...).  A later line overrides
/// an earlier one.
/// \param text the content of the file
/// \param name the file name, for the messages
/// \throws Usage_error naming the file and the line of an unknown key, a line
/// without '=' or a bad value.
inline Configuration parse_configuration(std::string_view text, const std::string& name)
{
  Configuration configuration;
  std::size_t line_number = 0;
  for (std::size_t begin = 0; begin < text.size();) {
    const std::size_t end = std::min(text.find('\n', begin), text.size());
    std::string_view line = text.substr(begin, end - begin);
    begin = end + 1;
    ++line_number;
    const std::string where = name + ", line " + std::to_string(line_number) + ": ";
    auto fail = [&](const std::string& message) { throw Usage_error(where + message); };

    line = internal::trim(line.substr(0, std::min(line.find('#'), line.size())));
    if (line.empty()) continue;
    const std::size_t eq = line.find('=');
    if (eq == std::string_view::npos) fail("expected key=value, found " + internal::quote(line));
    const std::string key(internal::trim(line.substr(0, eq)));
    const std::string_view value = internal::trim(line.substr(eq + 1));
    if (key.empty()) fail("missing key before '='");

    if (key == "file") {
      if (value.empty()) fail("file: missing file name");
      configuration.file = std::string(value);
      continue;
    }
    if (key == "ground_truth") {
      configuration.notes.push_back(where + "ground_truth is ignored (the tool does not evaluate)");
      continue;
    }
    const Parameter_option* option = nullptr;
    for (const Parameter_option& o : parameter_options())
      if (o.has_config_key && (key == internal::config_key(o.name) ||
                               (o.alias && key == internal::config_key(o.alias))))
        option = &o;
    if (!option) fail("unknown key " + internal::quote(key));
    const std::string error = option->set(configuration.parameters, value);
    if (!error.empty()) fail(key + ": " + error);
  }
  return configuration;
}

/// Applies a configuration file under the command line: the options given on
/// the command line win; `file=` supplies the input when none was given.
inline void apply_configuration(const Configuration& configuration, Options& options)
{
  Parameters merged = configuration.parameters;
  merged.override_with(options.parameters);
  options.parameters = merged;
  if (options.input.empty()) options.input = configuration.file;
  options.notes.insert(options.notes.end(), configuration.notes.begin(), configuration.notes.end());
}

/// \throws Usage_error if the input or every output is missing (not needed with
/// --help or --version), if two outputs are the same file, if options of the
/// picture are given without --render, or options of the fit without an output
/// of parametric curves.
inline void check_complete(const Options& options)
{
  if (options.help || options.version) return;
  if (options.input.empty()) throw Usage_error("missing INPUT (see --help)");
  const auto files = options.output_files();
  if (files.empty())
    throw Usage_error("missing -o OUTPUT.polylines.txt, or another output (--ply, --obj, --parametric, "
                      "--parametric-polylines, --points, --json, --render; see --help)");
  for (std::size_t i = 0; i < files.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (files[i].second == files[j].second)
        throw Usage_error("options " + std::string(files[j].first) + " and " + files[i].first +
                          " name the same file " + internal::quote(files[i].second));
  const Render_options defaults;
  const Render_options& r = options.render;
  if (options.render_output.empty() &&
      (r.views_given || r.up_axis != defaults.up_axis || r.width != defaults.width || r.height != defaults.height ||
       r.point_colors != defaults.point_colors || !r.draw_curves || !r.curves_file.empty() ||
       !r.curve_types_file.empty()))
    throw Usage_error("the options --view, --up-axis, --render-size, --render-points, --render-curves and "
                      "--render-curve-types need --render FILE.png");
  if (!r.curve_types_file.empty() && r.curves_file.empty())
    throw Usage_error("option --render-curve-types needs --render-curves FILE");
  if (!options.fits_parametric_curves() &&
      (options.fitting.fitting_tolerance || options.fitting.corner_angle))
    throw Usage_error("the options --fitting-tolerance and --corner-angle need --parametric FILE.json or "
                      "--parametric-polylines FILE");
}

/// Exit statuses of the tool.
enum class Exit_status : int
{
  SUCCESS = 0,
  USAGE = 1,
  INPUT = 2,
  REFUSED = 3,
  OUTPUT = 4,
  INTERNAL = 5,
  INTERRUPTED = 130 ///< 128 + SIGINT, as shells report a process stopped by Ctrl-C
};

namespace internal {

// Appends `text` to `out`, wrapped at `width` columns, continuation lines
// indented by `indent` spaces; the first line starts at column `column`.
inline void wrap(std::ostringstream& out, std::string_view text, std::size_t column, std::size_t indent,
                 std::size_t width = 100)
{
  CGAL::Feature_curves::IO::internal::Tokenizer words(text);
  std::string_view word;
  bool first = true;
  while (words.next(word)) {
    if (!first && column + 1 + word.size() > width) {
      out << "\n" << std::string(indent, ' ');
      column = indent;
    } else if (!first) {
      out << ' ';
      ++column;
    }
    out << word;
    column += word.size();
    first = false;
  }
  out << "\n";
}

inline int code(Exit_status s) { return int(s); }

} // namespace internal

/// The text of `--help`.
inline std::string help_text(const std::string& program)
{
  using internal::code;
  std::ostringstream s;
  const std::size_t column = 32;
  auto row = [&](const std::string& left, const std::string& right) {
    s << "  " << left;
    if (left.size() + 2 < column) s << std::string(column - 2 - left.size(), ' ');
    else s << "\n" << std::string(column, ' ');
    internal::wrap(s, right, column, column);
  };
  auto paragraph = [&](const std::string& text) {
    s << "\n";
    internal::wrap(s, text, 0, 0);
  };

  s << "Usage: " << program << " INPUT -o OUTPUT.polylines.txt [options]\n"
    << "       " << program << " INPUT --render PICTURE.png [--ply CURVES.ply] [options]\n";
  paragraph("Detects the ridge and valley curves of a point cloud "
            "(CGAL::Feature_curves::detect_feature_curves) and writes them as polylines, as files that "
            "MeshLab, CloudCompare and other viewers open, and as a picture.  At least one output is needed.");
  paragraph("INPUT, by extension: .xyz (x y z per line; extra columns ignored; blank lines and '#' "
            "comments skipped), .pwn (x y z nx ny nz: the normals orient the curvatures), .ply "
            "(ASCII or binary; normals used when present, other vertex properties kept for --points), "
            ".off and .obj (the vertices of the mesh; normals used from NOFF, and from OBJ when every vertex "
            "gets one).");
  s << "\nOutputs (each written to a temporary file in its folder, then renamed: a failed or interrupted "
       "run\nleaves every existing file as it was and no partial file):\n";
  row("-o, --output FILE", "the polylines, in CGAL's format: one per line, n x1 y1 z1 ... xn yn zn");
  row("--types FILE", "the type of each polyline, 'ridge' or 'valley', one per line in the same order");
  row("--ply FILE", "the curves as a PLY of vertices and edges, ridges red, valleys blue (per-vertex and "
                    "per-edge colours; edges also carry their curve's index and type: 1 ridge, 2 valley); "
                    "curves that meet share the vertex");
  row("--obj FILE", "the curves as OBJ 'l' lines, in groups 'ridges' and 'valleys'; curves that meet share "
                    "the vertex");
  row("--points FILE", "the input points as a PLY, with their normals and other properties, coloured by the "
                       "last phase they reached: grey none, yellow candidate (phase 1), orange feature point "
                       "(phase 2), red on a ridge or blue on a valley (within omega of a curve of the point's "
                       "type); also properties 'phase' (0 to 3) and 'feature_type' (0 none, 1 ridge, 2 valley)");
  row("--json FILE", "a summary: version, input, every parameter as used (and whether it was a default), "
                     "scale, counts of each phase, times, outputs");
  row("--binary", "write the PLY files in binary (little-endian) rather than ASCII");
  row("--config FILE", "the thesis' configuration file: key=value lines, '#' comments; keys file (INPUT "
                       "when none is given on the command line, relative to the working directory), "
                       "kappa, lower_bound, upper_bound, heuristic, join_tees (true|false), "
                       "ground_truth (ignored), and every parameter below by its long name with '_' "
                       "for '-' (max_gap=...). The command line overrides the file.");

  s << "\nParametric curves (CGAL::Feature_curves::fit_parametric_curves: each polyline split at its corners,\n"
       "then each piece the simplest of a line, a circular arc or a cubic B-spline within the tolerance;\n"
       "curves that met still meet, at re-estimated junctions):\n";
  row("--parametric FILE", "the fitted segments as JSON (schema in doc/Feature_curves/tool.md): version, "
                           "average_spacing, tolerance, junctions (id, point, degree), segments (type line, arc, "
                           "circle or bspline; feature ridge or valley; source, target, their junction ids or "
                           "null, fitting_error, and the parameters of the type); 17 significant digits");
  row("--parametric-polylines FILE", "the fitted segments sampled back into polylines at the average "
                                     "spacing, one per segment, in the format of -o, for viewers");
  row("--fitting-tolerance S", "the largest distance, both ways, between a fitted segment and its piece of "
                               "polyline, in average spacings, positive [default: " +
                                 internal::number_text(Fitting_defaults::fitting_tolerance) +
                                 "; fitting_tolerance]");
  row("--corner-angle DEG", "the turn of the tangent, in degrees, in (0, 180), above which a polyline is split "
                            "before fitting [default: " +
                              internal::number_text(Fitting_defaults::corner_angle) + "; corner_angle]");

  s << "\nPicture (headless: no display needed):\n";
  row("--render FILE", "draw the points (shaded splats) and the curves (ridges red, valleys blue, junctions "
                       "black) into a PNG, one view beside the other");
  row("--view AZ,EL", "a viewpoint: azimuth around the up axis and elevation, in degrees; repeat for more "
                      "views [default: 30,20 and 210,20]");
  row("--up-axis AXIS", "x, y or z: the axis that points up in the picture (the Stanford bunny and armadillo "
                        "are y-up) [default: z]");
  row("--render-size W[xH]", "size of one view in pixels, 16 to 8192 [default: 800x800]");
  row("--render-points MODE", "colour of the points: plain, phase (as --points), candidates (phase 1: "
                              "ridge and valley candidates), features (phase 2: feature points, rejected "
                              "candidates pale) [default: plain]");
  row("--render-curves WHAT", "detected, none, or a .polylines.txt file to draw instead of the detected "
                              "curves (e.g. the output of an earlier run) [default: detected]");
  row("--render-curve-types FILE", "the types of the curves of --render-curves FILE, as --types writes "
                                   "them (without it they are drawn in black)");

  s << "\nRunning:\n";
  row("--sequential", "run on one thread (default: in parallel when TBB is available)");
  row("--progress WHEN", "progress bar on stderr: auto (when stderr is a terminal and the run lasts more "
                         "than a second), always (on a terminal from the start, elsewhere one line per "
                         "tenth), never [default: auto]");
  row("-q, --quiet", "print nothing but errors: no report, no progress bar, no notes");
  row("--version", "print the version and exit");
  row("-h, --help", "print this help and exit");

  s << "\nDetection parameters, with [the default; the named parameter of detect_feature_curves].\n"
    << "Lengths are in the unit of the data; their defaults are multiples of omega, the neighbour radius:\n";
  for (const Parameter_option& o : parameter_options()) {
    std::string left = o.name;
    if (o.alias) left += ", " + std::string(o.alias);
    if (o.metavar) left += " " + std::string(o.metavar);
    const std::string default_text = o.default_text.empty() ? "" : "default: " + o.default_text + "; ";
    row(left, std::string(o.meaning) + " [" + default_text + o.library_name + "]");
  }
  paragraph("A value must be the whole argument, a finite decimal number (1e400, nan, 3x are refused), "
            "an integer where an integer is expected; the library checks the ranges. Options take their "
            "value as the next argument or after '=' (--kappa=3); '--' ends the options.");
  paragraph("Prints the time of each of the four phases, the counts of input points, candidates, "
            "feature points, polylines (ridges, valleys) and junctions, the spacing and omega used, and "
            "the files written.  Ctrl-C stops the run cleanly.");
  s << "\nExit status:\n";
  auto status = [&](Exit_status e, const char* meaning) {
    s << "  " << code(e) << "  ";
    internal::wrap(s, meaning, 4 + std::to_string(code(e)).size(), 5);
  };
  status(Exit_status::SUCCESS, "success");
  status(Exit_status::USAGE, "usage error: unknown option, missing or malformed value (or, for "
                             "--fitting-tolerance and --corner-angle, out of range), bad configuration file, "
                             "missing INPUT or output");
  status(Exit_status::INPUT, "input file (or a file of --render-curves) missing, unreadable, of unknown type, "
                            "malformed or without points");
  status(Exit_status::REFUSED, "parameters or input refused by the library (its Invalid_input_error message "
                               "is printed)");
  status(Exit_status::OUTPUT, "an output file cannot be written");
  status(Exit_status::INTERNAL, "unexpected error");
  status(Exit_status::INTERRUPTED, "interrupted (Ctrl-C, SIGTERM): nothing written");
  return s.str();
}

} // namespace feature_curves_tool

#endif // FEATURE_CURVES_TOOL_OPTIONS_H
