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
#include <CGAL/Feature_curves/internal/Default_parameters.h>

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
  std::string config_file;  ///< --config
  bool binary = false;      ///< --binary: binary PLY files
  bool help = false;
  bool version = false;
  bool quiet = false;       ///< nothing on stdout, no progress bar, no notes; errors only
  bool sequential = false;  ///< Sequential_tag instead of Parallel_if_available_tag
  Progress_mode progress = Progress_mode::AUTO;
  Render_options render;
  Parameters parameters;
  std::vector<std::string> notes; ///< remarks for the user (e.g. ignored keys)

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
inline std::string over_omega(double factor) { return number_text(factor) + " / omega"; }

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

} // namespace internal

/// The table of the detection parameters, in the order of `--help`.
inline const std::vector<Parameter_option>& parameter_options()
{
  using namespace internal;
  typedef CGAL::Feature_curves::internal::Default_parameters D;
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
     over_omega(D::ridge_threshold_factor), "curvature above which a point is a ridge candidate (inf: no ridges)",
     &set_double<&P::ridge_threshold, true>},
    {"--lower-bound", "--valley-threshold", "L", nullptr, true, "valley_threshold",
     over_omega(D::valley_threshold_factor),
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
     number_text(D::gap_cone_angle_degrees), "half-angle of the cone in which a curve end looks for another, in (0, 90)",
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
    } else if (name == "--sequential") {
      no_value();
      options.sequential = true;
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

/// \throws Usage_error if the input or the output is missing (not needed with --help).
inline void check_complete(const Options& options)
{
  if (options.help) return;
  if (options.input.empty()) throw Usage_error("missing INPUT (see --help)");
  if (options.output.empty()) throw Usage_error("missing -o OUTPUT.polylines.txt (see --help)");
}

/// Exit statuses of the tool.
enum class Exit_status : int { SUCCESS = 0, USAGE = 1, INPUT = 2, REFUSED = 3, OUTPUT = 4, INTERNAL = 5 };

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

  s << "Usage: " << program << " INPUT -o OUTPUT.polylines.txt [options]\n";
  paragraph("Detects the ridge and valley curves of a point cloud "
            "(CGAL::Feature_curves::detect_feature_curves) and writes them as polylines.");
  paragraph("INPUT, by extension: .xyz (x y z per line; extra columns ignored; blank lines and '#' "
            "comments skipped), .pwn (x y z nx ny nz: the normals orient the curvatures), .ply "
            "(normals used when present), .off and .obj (the vertices of the mesh).");
  s << "\nInput and output:\n";
  row("-o, --output FILE", "the polylines, in CGAL's format: one per line, n x1 y1 z1 ... xn yn zn "
                           "(required)");
  row("--types FILE", "the type of each polyline, 'ridge' or 'valley', one per line in the same order");
  row("--config FILE", "the thesis' configuration file: key=value lines, '#' comments; keys file (INPUT "
                       "when none is given on the command line, relative to the working directory), "
                       "kappa, lower_bound, upper_bound, heuristic, join_tees (true|false), "
                       "ground_truth (ignored), and every parameter below by its long name with '_' "
                       "for '-' (max_gap=...). The command line overrides the file.");
  row("--sequential", "run on one thread (default: in parallel when TBB is available)");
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
            "feature points, polylines (ridges, valleys) and junctions, and the spacing and omega used.");
  s << "\nExit status:\n";
  auto status = [&](Exit_status e, const char* meaning) {
    s << "  " << code(e) << "  ";
    internal::wrap(s, meaning, 5, 5);
  };
  status(Exit_status::SUCCESS, "success");
  status(Exit_status::USAGE, "usage error: unknown option, missing or malformed value, bad configuration "
                             "file, missing INPUT or -o");
  status(Exit_status::INPUT, "input file missing, unreadable, of unknown type, malformed or without points");
  status(Exit_status::REFUSED, "parameters or input refused by the library (its Invalid_input_error message "
                               "is printed)");
  status(Exit_status::OUTPUT, "an output file cannot be written");
  status(Exit_status::INTERNAL, "unexpected error");
  return s.str();
}

} // namespace feature_curves_tool

#endif // FEATURE_CURVES_TOOL_OPTIONS_H
