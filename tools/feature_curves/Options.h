// Option data of the `feature_curves` tool: what the command line and the
// configuration file set, with the defaults that the tool states itself.  No
// parsing and no text here: Parse_options.h fills these structures,
// Parameter_options.h describes each detection parameter once (for the
// parser, the configuration file and the help), Help.h prints them.
#ifndef FEATURE_CURVES_TOOL_OPTIONS_H
#define FEATURE_CURVES_TOOL_OPTIONS_H

#include "Types.h"

#include <CGAL/Feature_curves/Default_parameters.h>
#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace feature_curves_tool {

/// Neighbourhood of phase 2: the thesis' "PCA" heuristic (an ellipsoid along the
/// feature direction) or its "incremental" one (Pang & Pang's growing sphere).
enum class Heuristic { ELLIPSOID, INCREMENTAL };

/// The parameters of `fit_parametric_curves()` (`--fitting-tolerance`,
/// `--corner-angle`); an unset member means the library's default.  The
/// parser checks their ranges, so that a bad value is a usage error.
struct Fitting_parameters
{
  std::optional<double> fitting_tolerance; // in average spacings, positive
  std::optional<double> corner_angle;      // degrees, in (0, 180)
};

/// The library's defaults, shown by --help and reported when a parameter is
/// not given.  Without --neighbors the library chooses k itself: this one on
/// clean data, more on noisy data.
typedef CGAL::Feature_curves::Default_parameters Defaults;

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
  std::string curves_file;  ///< --render-curves FILE: these polylines instead of the detected ones (a file, or -o or --parametric-polylines of the run)
  std::string curve_types_file; ///< --render-curve-types: the types of those polylines
};

/// The tiled, out-of-core run (`--tiles`) and its steps for a distributed driver.
struct Tile_options
{
  bool enabled = false;        ///< --tiles auto, or --tile-points N
  std::uint64_t tile_points = 0; ///< --tile-points: target points per tile (0: the library's default)
  std::string directory;       ///< --tile-dir: the tile files (default: OUTPUT.tiles beside the first output)
  bool keep = false;           ///< --keep-tiles
  std::string step;            ///< --tile-step: one step of a distributed run (plan, sort, ..., chain)
  long long tile = -1;         ///< --tile: the tile of a per-tile step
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
  std::string parametric_types_output; ///< --parametric-types: the type of each of those polylines
  std::string config_file;  ///< --config
  bool binary = false;      ///< --binary: binary PLY files
  bool help = false;
  bool version = false;
  bool quiet = false;       ///< nothing on stdout, no progress bar, no notes; errors only
  bool sequential = false;  ///< Sequential_tag instead of Parallel_if_available_tag
  Progress_mode progress = Progress_mode::AUTO;
  Render_options render;
  Tile_options tiles;
  Parameters parameters;
  Fitting_parameters fitting;
  std::vector<std::string> notes; ///< remarks for the user (e.g. ignored keys)

  /// Whether the run fits parametric curves (an output needs them).
  bool fits_parametric_curves() const
  {
    return !parametric_output.empty() || !parametric_polylines_output.empty() || !parametric_types_output.empty();
  }

  /// Whether the run samples the fitted segments back into polylines.
  bool samples_parametric_curves() const
  {
    return !parametric_polylines_output.empty() || !parametric_types_output.empty() ||
           output_option_of(render.curves_file) == "--parametric-polylines";
  }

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
    add("--parametric-types", parametric_types_output);
    add("--points", points_output);
    add("--render", render_output);
    add("--json", json_output);
    return files;
  }

  /// The option of the output of this run that `file` names ("" if none).
  std::string output_option_of(const std::string& file) const
  {
    if (file.empty()) return {};
    for (const auto& output : output_files())
      if (same_file(output.second, file)) return output.first;
    return {};
  }
};

/// What a configuration file sets.
struct Configuration
{
  std::string file; ///< `file=`, empty if absent
  Parameters parameters;
  std::vector<std::string> notes;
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

} // namespace feature_curves_tool

#endif // FEATURE_CURVES_TOOL_OPTIONS_H
