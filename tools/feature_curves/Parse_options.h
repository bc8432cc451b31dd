// Option parsing of the `feature_curves` tool: the command line and the
// thesis' configuration file into `Options` (Options.h); Check_options.h
// checks the result.  Pure parsing: no function here reads a file or prints
// anything, so that the whole header can be unit-tested and fuzzed.
#ifndef FEATURE_CURVES_TOOL_PARSE_OPTIONS_H
#define FEATURE_CURVES_TOOL_PARSE_OPTIONS_H

#include "Options.h"
#include "Parameter_options.h"
#include "Types.h"

#include <CGAL/Feature_curves/IO/internal/parse_number.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace feature_curves_tool {

namespace internal {

inline std::string_view trim(std::string_view s)
{
  while (!s.empty() && CGAL::Feature_curves::IO::internal::is_space(s.front())) s.remove_prefix(1);
  while (!s.empty() && CGAL::Feature_curves::IO::internal::is_space(s.back())) s.remove_suffix(1);
  return s;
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


// One option of the command line, at `arguments[i]`: its name, and its value
// after '=' (`--kappa=2`) or as the next argument (`--kappa 2`, which moves `i`).
class Option_argument
{
public:
  Option_argument(const std::vector<std::string>& arguments, std::size_t& i) : m_arguments(arguments), m_i(i)
  {
    const std::string& argument = arguments[i];
    m_name = argument;
    const std::size_t eq = argument.compare(0, 2, "--") == 0 ? argument.find('=') : std::string::npos;
    if (eq != std::string::npos) {
      m_name = argument.substr(0, eq);
      m_inline_value = argument.substr(eq + 1);
    }
  }

  const std::string& name() const { return m_name; }
  bool is(std::initializer_list<const char*> names) const
  {
    return std::any_of(names.begin(), names.end(), [&](const char* n) { return m_name == n; });
  }

  /// \throws Usage_error if the value is missing.
  std::string value()
  {
    if (m_inline_value) return *m_inline_value;
    if (m_i + 1 >= m_arguments.size()) throw Usage_error("option " + m_name + " needs a value");
    return m_arguments[++m_i];
  }
  /// A value that names a file. \throws Usage_error if it is missing or empty.
  std::string file()
  {
    std::string v = value();
    if (v.empty()) throw Usage_error("option " + m_name + " needs a file name");
    return v;
  }
  /// \throws Usage_error if the option was given a value after '='.
  void no_value() const
  {
    if (m_inline_value) throw Usage_error("option " + m_name + " takes no value");
  }
  /// The index in `words` of the value (lower-cased). \throws Usage_error if it is none of them.
  std::size_t choice(std::initializer_list<const char*> words)
  {
    const std::string v = lower(value());
    std::size_t i = 0;
    std::string list;
    for (const char* w : words) {
      if (v == w) return i;
      list += (i++ ? ", " : "") + std::string(w);
    }
    throw Usage_error("option " + m_name + ": " + quote(v) + " is not one of " + list);
  }

private:
  const std::vector<std::string>& m_arguments;
  std::size_t& m_i;
  std::string m_name;
  std::optional<std::string> m_inline_value;
};

// The options that name an output or the configuration file; false if `a` is none.
inline bool parse_file_option(Option_argument& a, Options& o)
{
  static const std::vector<std::pair<const char*, std::string Options::*>> files = {
    {"-o", &Options::output},
    {"--output", &Options::output},
    {"--types", &Options::types_output},
    {"--ply", &Options::ply_output},
    {"--obj", &Options::obj_output},
    {"--points", &Options::points_output},
    {"--json", &Options::json_output},
    {"--render", &Options::render_output},
    {"--parametric", &Options::parametric_output},
    {"--parametric-polylines", &Options::parametric_polylines_output},
    {"--parametric-types", &Options::parametric_types_output},
    {"--config", &Options::config_file},
  };
  for (const auto& f : files)
    if (a.name() == f.first) {
      o.*f.second = a.file();
      return true;
    }
  return false;
}

// The options that take no value; false if `a` is none.
inline bool parse_flag_option(const Option_argument& a, Options& o)
{
  static const std::vector<std::pair<const char*, bool Options::*>> flags = {
    {"-h", &Options::help},         {"--help", &Options::help},       {"--version", &Options::version},
    {"-q", &Options::quiet},        {"--quiet", &Options::quiet},     {"--sequential", &Options::sequential},
    {"--binary", &Options::binary},
  };
  for (const auto& f : flags)
    if (a.name() == f.first) {
      a.no_value();
      o.*f.second = true;
      return true;
    }
  return false;
}

// The options of the picture (--render FILE aside); false if `a` is none.
inline bool parse_picture_option(Option_argument& a, Render_options& r)
{
  if (a.is({"--view"})) {
    const std::array<double, 2> view = parse_view(a.value());
    if (!r.views_given) r.views.clear();
    r.views_given = true;
    r.views.push_back(view);
  } else if (a.is({"--up-axis"})) {
    r.up_axis = int(a.choice({"x", "y", "z"}));
  } else if (a.is({"--render-size"})) {
    parse_size(a.value(), r.width, r.height);
  } else if (a.is({"--render-points"})) {
    static const Point_colors modes[] = {Point_colors::PLAIN, Point_colors::PHASE, Point_colors::CANDIDATES,
                                         Point_colors::FEATURES};
    r.point_colors = modes[a.choice({"plain", "phase", "candidates", "features"})];
  } else if (a.is({"--render-curves"})) {
    const std::string v = a.value();
    if (v.empty()) throw Usage_error("option --render-curves needs 'detected', 'none' or a file name");
    r.draw_curves = v != "none";
    r.curves_file = v == "none" || v == "detected" ? std::string() : v;
  } else if (a.is({"--render-curve-types"})) {
    r.curve_types_file = a.file();
  } else {
    return false;
  }
  return true;
}

// The options of the tiled run; false if `a` is none.
inline bool parse_tile_option(Option_argument& a, Tile_options& t)
{
  auto count = [&](long long least, const char* what) {
    namespace io = CGAL::Feature_curves::IO::internal;
    const std::string v = a.value();
    long long n = 0;
    if (io::parse_integer(v, n) != Number_status::OK || n < least)
      throw Usage_error("option " + a.name() + " needs " + what + ", got " + quote(v));
    return n;
  };
  if (a.is({"--tiles"})) {
    a.choice({"auto"});
    t.enabled = true;
  } else if (a.is({"--tile-points"})) {
    t.tile_points = std::uint64_t(count(1, "a positive number of points"));
    t.enabled = true;
  } else if (a.is({"--tile-dir"})) {
    t.directory = a.file();
  } else if (a.is({"--keep-tiles"})) {
    a.no_value();
    t.keep = true;
  } else if (a.is({"--tile-step"})) {
    const std::initializer_list<const char*> steps = {"plan",   "sort",   "scale", "resolve", "fit",
                                                      "orient", "filter", "grow",  "crest",   "chain"};
    t.step = *(steps.begin() + a.choice(steps));
    t.enabled = true;
  } else if (a.is({"--tile"})) {
    t.tile = count(0, "a tile number");
  } else {
    return false;
  }
  return true;
}

// --progress, the options of the fit and the detection parameters; false if `a` is none.
inline bool parse_run_option(Option_argument& a, Options& o)
{
  if (parse_tile_option(a, o.tiles)) return true;
  if (a.is({"--progress"})) {
    static const Progress_mode modes[] = {Progress_mode::AUTO, Progress_mode::ALWAYS, Progress_mode::NEVER};
    o.progress = modes[a.choice({"auto", "always", "never"})];
  } else if (a.is({"--fitting-tolerance"})) {
    o.fitting.fitting_tolerance = parse_fitting_value(a.name(), a.value());
  } else if (a.is({"--corner-angle"})) {
    o.fitting.corner_angle = parse_fitting_value(a.name(), a.value());
  } else if (const Parameter_option* p = find_parameter_option(a.name())) {
    std::string v;
    if (p->metavar) {
      v = a.value();
    } else {
      a.no_value();
      v = p->flag_value;
    }
    const std::string error = p->set(o.parameters, v);
    if (!error.empty()) throw Usage_error("option " + a.name() + ": " + error);
  } else {
    return false;
  }
  return true;
}

} // namespace internal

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
    internal::Option_argument option(arguments, i);
    if (!internal::parse_file_option(option, options) && !internal::parse_flag_option(option, options) &&
        !internal::parse_picture_option(option, options.render) && !internal::parse_run_option(option, options))
      throw Usage_error("unknown option " + internal::quote(option.name()) + " (see --help)");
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

} // namespace feature_curves_tool

#endif // FEATURE_CURVES_TOOL_PARSE_OPTIONS_H
