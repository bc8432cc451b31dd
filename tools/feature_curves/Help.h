// The help text of the `feature_curves` tool (`--help`): the options of the
// outputs, the fit, the picture and the run, then every detection parameter
// from its table (Parameter_options.h), and the exit statuses.
#ifndef FEATURE_CURVES_TOOL_HELP_H
#define FEATURE_CURVES_TOOL_HELP_H

#include "Options.h"
#include "Parameter_options.h"
#include "Types.h"

#include <CGAL/Feature_curves/IO/internal/parse_number.h>

#include <cstddef>
#include <sstream>
#include <string>
#include <string_view>

namespace feature_curves_tool {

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

// The rows and paragraphs of the help: an option and its meaning in two
// columns, text wrapped at 100 columns.
struct Help_writer
{
  std::ostringstream out;
  std::size_t column = 32;

  void row(const std::string& left, const std::string& right)
  {
    out << "  " << left;
    if (left.size() + 2 < column) out << std::string(column - 2 - left.size(), ' ');
    else out << "\n" << std::string(column, ' ');
    wrap(out, right, column, column);
  }
  void paragraph(const std::string& text)
  {
    out << "\n";
    wrap(out, text, 0, 0);
  }
  void status(Exit_status e, const char* meaning)
  {
    out << "  " << code(e) << "  ";
    wrap(out, meaning, 4 + std::to_string(code(e)).size(), 5);
  }
};

// What the tool does, and its inputs.
inline void help_usage(Help_writer& h, const std::string& program)
{
  h.out << "Usage: " << program << " INPUT -o OUTPUT.polylines.txt [options]\n"
        << "       " << program << " INPUT --render PICTURE.png [--ply CURVES.ply] [options]\n";
  h.paragraph("Detects the ridge and valley curves of a point cloud "
              "(CGAL::Feature_curves::detect_feature_curves) and writes them as polylines, as files that "
              "MeshLab, CloudCompare and other viewers open, and as a picture.  At least one output is needed.");
  h.paragraph("INPUT, by extension: .xyz (x y z per line; extra columns ignored; blank lines and '#' "
              "comments skipped), .pwn (x y z nx ny nz: the normals orient the curvatures), .ply "
              "(ASCII or binary; normals used when present, other vertex properties kept for --points), "
              ".off (ASCII OFF or NOFF) and .obj (the vertices of the mesh; normals used from NOFF, and from OBJ "
              "when every vertex gets one).  A file that cannot be read is named with the line where it is wrong.");
}

// The outputs of the curves and of the points, and the configuration file.
inline void help_outputs(Help_writer& h)
{
  h.out << "\nOutputs (each written to a temporary file in its folder, then renamed: a failed or interrupted run\n"
           "leaves every existing file as it was and no partial file; a name that ends in the extension of\n"
           "another format, such as --render a.jpg or --ply a.obj, is a usage error):\n";
  h.row("-o, --output FILE", "the polylines, in CGAL's format: one per line, n x1 y1 z1 ... xn yn zn");
  h.row("--types FILE", "the type of each polyline, 'ridge' or 'valley', one per line in the same order");
  h.row("--ply FILE", "the curves as a PLY of vertices and edges, ridges red, valleys blue (per-vertex and "
                      "per-edge colours; edges also carry their curve's index and type: 1 ridge, 2 valley); "
                      "curves that meet share the vertex");
  h.row("--obj FILE", "the curves as OBJ 'l' lines, in groups 'ridges' and 'valleys'; curves that meet share "
                      "the vertex");
  h.row("--points FILE", "the input points as a PLY, with their normals and other properties, coloured by the "
                         "last phase they reached: grey none, yellow candidate (phase 1), orange feature point "
                         "(phase 2), red on a ridge or blue on a valley (within omega of a curve of the point's "
                         "type); also properties 'phase' (0 to 3) and 'feature_type' (0 none, 1 ridge, 2 valley)");
  h.row("--json FILE", "a summary: version, input, every parameter as used (and whether it was a default), "
                       "scale, counts of each phase, the curve graph (each junction's point, degree, kind and "
                       "curves; each curve's end junctions, null for none), times, outputs");
  h.row("--binary", "write the PLY files in binary (little-endian) rather than ASCII");
  h.row("--config FILE", "the thesis' configuration file: key=value lines, '#' comments; keys file (INPUT "
                         "when none is given on the command line, relative to the working directory), "
                         "kappa, lower_bound, upper_bound, heuristic, join_tees (true|false), "
                         "ground_truth (ignored), and every parameter below by its long name with '_' "
                         "for '-' (max_gap=...). The command line overrides the file.");
}

// The outputs and the options of the fit.
inline void help_parametric(Help_writer& h)
{
  h.out << "\nParametric curves (CGAL::Feature_curves::fit_parametric_curves: each polyline split at its corners,\n"
           "then each piece the simplest of a line, a circular arc or a cubic B-spline within the tolerance;\n"
           "curves that met still meet, at re-estimated junctions):\n";
  h.row("--parametric FILE", "the fitted segments as JSON (schema in doc/Feature_curves/tool.md): version, "
                             "average_spacing, tolerance, junctions (id, point, degree), segments (type line, arc, "
                             "circle or bspline; feature ridge or valley; source, target, their junction ids or "
                             "null, fitting_error, and the parameters of the type); 17 significant digits");
  h.row("--parametric-polylines FILE", "the fitted segments sampled back into polylines at the average "
                                       "spacing, one per segment, in the format of -o, for viewers");
  h.row("--parametric-types FILE", "the type of each of those polylines, as --types writes them, so that "
                                   "--render-curves and --render-curve-types draw them coloured by type");
  h.row("--fitting-tolerance S", "the largest distance, both ways, between a fitted segment and its piece of "
                                 "polyline, in average spacings, positive [default: " +
                                   number_text(Defaults::fitting_tolerance) +
                                   "; fitting_tolerance]");
  h.row("--corner-angle DEG", "the turn of the tangent, in degrees, in (0, 180), above which a polyline is split "
                              "before fitting [default: " +
                                number_text(Defaults::corner_angle) + "; corner_angle]");
}

// The options of --render.
inline void help_picture(Help_writer& h)
{
  h.out << "\nPicture (headless: no display needed):\n";
  h.row("--render FILE", "draw the points (shaded splats) and the curves (ridges red, valleys blue, outlined so "
                         "that they stand out over the points; junctions black) into a PNG, one view beside the "
                         "other");
  h.row("--view AZ,EL", "a viewpoint: azimuth around the up axis and elevation, in degrees; repeat for more "
                        "views [default: 30,20 and 210,20]");
  h.row("--up-axis AXIS", "x, y or z: the axis that points up in the picture (the Stanford bunny and armadillo "
                          "are y-up) [default: z]");
  h.row("--render-size W[xH]", "size of one view in pixels, 16 to 8192 [default: 800x800]");
  h.row("--render-points MODE", "colour of the points: plain, phase (as --points), candidates (phase 1: "
                                "ridge and valley candidates), features (phase 2: feature points, rejected "
                                "candidates pale) [default: plain]");
  h.row("--render-curves WHAT", "detected, none, or a .polylines.txt file to draw instead of the detected "
                                "curves: the output of an earlier run, or the -o or --parametric-polylines "
                                "file of this run, drawn with its types [default: detected]");
  h.row("--render-curve-types FILE", "the types of the curves of --render-curves FILE, as --types and "
                                     "--parametric-types write them (without it they are drawn in black)");
}

// How the tool runs.
inline void help_running(Help_writer& h)
{
  h.out << "\nRunning:\n";
  h.row("--sequential", "run on one thread (default: in parallel when TBB is available)");
  h.row("--progress WHEN", "progress bar on stderr: auto (when stderr is a terminal and the run lasts more "
                           "than a second), always (on a terminal from the start, elsewhere one line per "
                           "tenth, 10% to 100%), never [default: auto]");
  h.row("--tiles auto", "read and process INPUT (.xyz, .pwn or .ply) tile by tile from files, in the memory "
                       "of one tile, for clouds larger than memory; the curves are those of a run on the whole "
                       "cloud (see doc/Feature_curves/tiles.md); not with --points or --render");
  h.row("--tile-points N", "tiles of about N points (implies --tiles) [default: 1000000]");
  h.row("--tile-dir DIR", "the folder of the tile files, which need about 2 x 24 + 32 + 8 bytes a point (48 more "
                          "with normals); checked before the run [default: OUTPUT.tiles beside the first output]");
  h.row("--keep-tiles", "leave the tile files (else removed at the end, also on failure)");
  h.row("--tile-step STEP", "run one step of a tiled run on the files of --tile-dir, for a distributed driver "
                            "(see doc/Feature_curves/tiles.md): plan, sort, scale, resolve, fit, orient, filter, grow, "
                            "crest, chain (chain writes the outputs); sort, scale, fit, filter and crest need "
                            "--tile T");
  h.row("--tile T", "the tile of a per-tile --tile-step, from 0");
  h.row("-q, --quiet", "print nothing but errors: no report, no progress bar, no notes");
  h.row("--version", "print the version and exit");
  h.row("-h, --help", "print this help and exit");
}

// Every detection parameter, from its table.
inline void help_parameters(Help_writer& h)
{
  h.out << "\nDetection parameters, with [the default; the named parameter of detect_feature_curves].\n"
        << "Lengths are in the unit of the data; their defaults are multiples of omega, the neighbour radius:\n";
  for (const Parameter_option& o : parameter_options()) {
    std::string left = o.name;
    if (o.alias) left += ", " + std::string(o.alias);
    if (o.metavar) left += " " + std::string(o.metavar);
    const std::string default_text = o.default_text.empty() ? "" : "default: " + o.default_text + "; ";
    h.row(left, std::string(o.meaning) + " [" + default_text + o.library_name + "]");
  }
  h.paragraph("A value must be the whole argument, a finite decimal number (1e400, nan, 3x are refused), "
              "an integer where an integer is expected; the library checks the ranges. Options take their "
              "value as the next argument or after '=' (--kappa=3); '--' ends the options.");
  h.paragraph("Prints the time of each of the four phases, the counts of input points, candidates, "
              "feature points, polylines (ridges, valleys) and junctions, the spacing and omega used, and "
              "the files written.  Ctrl-C stops the run cleanly.");
}

// The exit statuses.
inline void help_statuses(Help_writer& h)
{
  h.out << "\nExit status:\n";
  h.status(Exit_status::SUCCESS, "success");
  h.status(Exit_status::USAGE, "usage error: unknown option, missing or malformed value (or, for "
                               "--fitting-tolerance and --corner-angle, out of range), bad configuration file, "
                               "missing INPUT or output");
  h.status(Exit_status::INPUT, "input file (or a file of --render-curves or --render-curve-types) missing, a "
                              "directory, unreadable, of unknown type, malformed or without points");
  h.status(Exit_status::REFUSED, "parameters or input refused by the library (its Invalid_input_error message "
                                 "is printed)");
  h.status(Exit_status::OUTPUT, "an output file cannot be written");
  h.status(Exit_status::INTERNAL, "unexpected error");
  h.status(Exit_status::INTERRUPTED, "interrupted (Ctrl-C, SIGTERM): nothing written");
}

} // namespace internal

/// The text of `--help`.
inline std::string help_text(const std::string& program)
{
  internal::Help_writer h;
  internal::help_usage(h, program);
  internal::help_outputs(h);
  internal::help_parametric(h);
  internal::help_picture(h);
  internal::help_running(h);
  internal::help_parameters(h);
  internal::help_statuses(h);
  return h.out.str();
}

} // namespace feature_curves_tool

#endif // FEATURE_CURVES_TOOL_HELP_H
