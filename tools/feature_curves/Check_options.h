// The checks of a complete command line of the `feature_curves` tool, once
// the command line and the configuration file are parsed (Parse_options.h):
// an input and an output, outputs that are distinct files named with the
// extension of their format, options that need others.  Like the parser,
// nothing here reads a file or prints anything.
#ifndef FEATURE_CURVES_TOOL_CHECK_OPTIONS_H
#define FEATURE_CURVES_TOOL_CHECK_OPTIONS_H

#include "Options.h"
#include "Parameter_options.h"
#include "Types.h"

#include <algorithm>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace feature_curves_tool {

namespace internal {

// The format of each output, and the extension its name ends in.
struct Output_format
{
  const char* option;
  const char* extension;   ///< ".png"; ".txt" for text, which a name without a known extension also fits
  const char* writes;      ///< "a PNG image"
  const char* example;     ///< ".png", ".polylines.txt"
};

inline const std::vector<Output_format>& output_formats()
{
  static const std::vector<Output_format> formats = {
    {"-o", ".txt", "polylines as text", ".polylines.txt"},
    {"--types", ".txt", "curve types as text", ".types"},
    {"--ply", ".ply", "a PLY file", ".ply"},
    {"--obj", ".obj", "an OBJ file", ".obj"},
    {"--parametric", ".json", "JSON", ".json"},
    {"--parametric-polylines", ".txt", "polylines as text", ".polylines.txt"},
    {"--parametric-types", ".txt", "curve types as text", ".types"},
    {"--points", ".ply", "a PLY file", ".ply"},
    {"--render", ".png", "a PNG image", ".png"},
    {"--json", ".json", "JSON", ".json"},
  };
  return formats;
}

// The extensions that name a format; an output named with one of them must
// be of that format.
inline bool names_a_format(const std::string& extension)
{
  static const std::vector<std::string> known = {
    ".txt", ".png", ".jpg", ".jpeg", ".gif", ".bmp", ".tif", ".tiff", ".webp", ".ppm", ".svg", ".pdf", ".eps",
    ".ply", ".obj", ".off", ".stl", ".xyz", ".pwn", ".las", ".laz", ".vtk", ".vtp", ".json", ".csv", ".xml"};
  return std::find(known.begin(), known.end(), extension) != known.end();
}

// No two outputs are the same file.
inline void check_distinct_outputs(const std::vector<std::pair<const char*, std::string>>& files)
{
  for (std::size_t i = 0; i < files.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (same_file(files[i].second, files[j].second))
        throw Usage_error("options " + std::string(files[j].first) + " and " + files[i].first +
                          " name the same file " + quote(files[i].second));
}

// No output is named with the extension of another format (--render a.jpg).
inline void check_output_extensions(const std::vector<std::pair<const char*, std::string>>& files)
{
  for (const auto& file : files)
    for (const Output_format& f : output_formats()) {
      const std::string extension = extension_of(file.second);
      if (file.first != std::string(f.option) || extension == f.extension || !names_a_format(extension)) continue;
      throw Usage_error("option " + std::string(f.option) + ": " + quote(file.second) + " ends in " + extension +
                        ", but " + f.option + " writes " + f.writes + ": name it " + f.example);
    }
}

// The curves of --render-curves and their types, when they are outputs of
// this run: only the polylines of -o and --parametric-polylines can be drawn,
// with their own types.
inline void check_curves_of_the_run(const Options& options)
{
  const Render_options& r = options.render;
  const std::string curves = options.output_option_of(r.curves_file);
  const std::string types = options.output_option_of(r.curve_types_file);
  if (!curves.empty() && curves != "-o" && curves != "--parametric-polylines")
    throw Usage_error("option --render-curves: " + quote(r.curves_file) + " is the file of " + curves +
                      " of this run, which holds no polylines (those of -o and --parametric-polylines can be drawn)");
  const std::string own_types = curves == "-o" ? "--types" : curves.empty() ? "" : "--parametric-types";
  if (!types.empty() && types != own_types)
    throw Usage_error("option --render-curve-types: " + quote(r.curve_types_file) + " is the file of " + types +
                      " of this run, not the types of the curves drawn");
  if (!curves.empty() && !r.curve_types_file.empty() && types.empty())
    throw Usage_error("option --render-curve-types: the curves of " + curves +
                      " of this run are drawn with their own types (give no --render-curve-types)");
}

// The options of the picture need --render; those of the fit an output of it.
inline void check_dependent_options(const Options& options)
{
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

// The options of a tiled run: no output that needs the points in memory, and
// what a single step needs.
inline void check_tile_options(const Options& options)
{
  const Tile_options& t = options.tiles;
  if (!options.points_output.empty() || !options.render_output.empty())
    throw Usage_error("--points and --render need the points in memory: not with --tiles, --tile-points or "
                      "--tile-step");
  const std::string& s = t.step;
  const bool per_tile = s == "sort" || s == "scale" || s == "fit" || s == "filter" || s == "crest";
  if (per_tile && t.tile < 0) throw Usage_error("option --tile-step " + s + " needs --tile T");
  if (!per_tile && t.tile >= 0) throw Usage_error("option --tile needs --tile-step sort, scale, fit, filter or crest");
  if (!s.empty() && t.directory.empty()) throw Usage_error("option --tile-step needs --tile-dir DIR");
}

} // namespace internal

/// \throws Usage_error if the input or every output is missing (not needed with
/// --help or --version), if two outputs are the same file, if an output is
/// named with the extension of another format, if options of the picture are
/// given without --render, or options of the fit without an output of
/// parametric curves, or if --render-curves names an output of the run that
/// holds no polylines.
inline void check_complete(const Options& options)
{
  if (options.help || options.version) return;
  if (!options.tiles.enabled && (!options.tiles.directory.empty() || options.tiles.keep))
    throw Usage_error("--tile-dir and --keep-tiles need --tiles auto, --tile-points N or --tile-step");
  if (options.tiles.enabled || options.tiles.tile >= 0) internal::check_tile_options(options);
  // A step of a tiled run but the first and the last reads and writes only tile files.
  const std::string& step = options.tiles.step;
  if (!step.empty() && step != "plan" && step != "chain") return;
  if (options.input.empty() && step != "chain") throw Usage_error("missing INPUT (see --help)");
  if (step == "plan") return;
  const auto files = options.output_files();
  if (files.empty())
    throw Usage_error("missing -o OUTPUT.polylines.txt, or another output (--ply, --obj, --parametric, "
                      "--parametric-polylines, --points, --json, --render; see --help)");
  internal::check_distinct_outputs(files);
  internal::check_dependent_options(options);
  internal::check_output_extensions(files);
  internal::check_curves_of_the_run(options);
}

} // namespace feature_curves_tool

#endif // FEATURE_CURVES_TOOL_CHECK_OPTIONS_H
