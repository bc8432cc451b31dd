// The point sets that the `feature_curves` tool reads, by file extension:
// .xyz, .pwn and .obj by its own readers (Input_text.h), .ply and .off by
// CGAL's, after the tool's checks (Input_ply.h, Input_off.h).
#ifndef FEATURE_CURVES_TOOL_INPUT_H
#define FEATURE_CURVES_TOOL_INPUT_H

#include "Input_off.h"
#include "Input_ply.h"
#include "Input_text.h"
#include "Types.h"

#include <CGAL/Point_set_3/IO.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <istream>
#include <sstream>
#include <string>
#include <vector>

namespace feature_curves_tool {

/// The extensions that `read_input()` knows, lower-case, with the dot.
inline const std::vector<std::string>& input_extensions()
{
  static const std::vector<std::string> extensions = {".xyz", ".pwn", ".ply", ".off", ".obj"};
  return extensions;
}

namespace input_detail {

// Runs `read` with std::cerr captured (CGAL's readers print their own
// messages there); returns what was printed, on one line.
template <class Read>
std::string quietly(Read&& read)
{
  std::ostringstream captured;
  std::streambuf* old = std::cerr.rdbuf(captured.rdbuf());
  try {
    read();
  } catch (...) {
    std::cerr.rdbuf(old);
    throw;
  }
  std::cerr.rdbuf(old);
  std::string text = captured.str();
  for (char& c : text)
    if (c == '\n' || c == '\r') c = ' ';
  while (!text.empty() && text.back() == ' ') text.pop_back();
  return text;
}

} // namespace input_detail

// Reads `is` with the reader of `extension`; `ok` and `messages` say what
// CGAL's readers returned and printed.
inline void read_points_by_extension(std::istream& is, const std::string& filename, const std::string& extension,
                                     Point_set& points, bool& ok, std::string& messages)
{
  const std::string quoted = "'" + filename + "'";
  if (extension == ".xyz" || extension == ".pwn") {
    read_point_columns(is, filename, extension == ".pwn", points);
  } else if (extension == ".ply") {
    check_ply(is, filename);
    is.clear();
    is.seekg(0);
    messages = input_detail::quietly([&] { ok = CGAL::IO::read_PLY(is, points); });
  } else if (extension == ".off") {
    const unsigned long long declared = check_off(is, filename);
    is.clear();
    is.seekg(0);
    messages = input_detail::quietly([&] { ok = CGAL::IO::read_OFF(is, points); });
    if (ok && declared != points.size()) // what the check should have found
      throw Input_error(quoted + ": the header declares " + std::to_string(declared) + " vertices but " +
                        std::to_string(points.size()) + " could be read (malformed or missing vertex " +
                        std::to_string(points.size() + 1) + ")");
  } else if (extension == ".obj") {
    read_obj_vertices(is, filename, points);
  }
}

/// Reads the points of `filename` by its extension (see `input_extensions()`):
/// .xyz and .pwn by `read_point_columns()`, .ply by `CGAL::IO::read_PLY`
/// (normals kept when present), .off by `CGAL::IO::read_OFF` (the vertices;
/// normals of NOFF kept; the file checked by `check_off()` first), .obj by
/// `read_obj_vertices()` (normals kept when the file gives one per vertex).
/// Normals that are all zero are dropped.
/// \throws Input_error if the file is missing, a directory, of unknown type,
/// unreadable or without points.
inline Point_set read_input(const std::string& filename)
{
  const std::string quoted = "'" + filename + "'";
  const auto& known = input_extensions();
  std::string list;
  for (const std::string& e : known) list += (list.empty() ? "" : ", ") + e;
  check_file_exists(filename, "a point file (" + list + ")");
  const std::string extension = extension_of(filename);
  if (std::find(known.begin(), known.end(), extension) == known.end())
    throw Input_error(quoted + ": unknown file type '" + extension + "' (expected " + list + ")");
  std::ifstream is(filename, std::ios::binary);
  if (!is) throw Input_error(quoted + ": cannot open");

  Point_set points;
  bool ok = true;
  std::string messages; // what CGAL's reader printed
  try {
    read_points_by_extension(is, filename, extension, points, ok, messages);
  } catch (const CGAL::Failure_exception& failure) { // a check of CGAL's that ours missed
    throw Input_error(quoted + ": cannot read it as " + extension.substr(1) + " (CGAL: " + failure.expression() + ")");
  }
  if (!ok)
    throw Input_error(quoted + ": cannot read it as " + extension.substr(1) +
                      (messages.empty() ? std::string(" (malformed file?)") : " (" + messages + ")"));
  if (points.empty()) throw Input_error(quoted + ": contains no points");

  if (points.has_normal_map()) {
    const bool all_zero = std::all_of(points.begin(), points.end(), [&](Point_set::Index i) {
      return points.normal(i) == CGAL::NULL_VECTOR;
    });
    if (all_zero) points.remove_normal_map();
  }
  return points;
}

} // namespace feature_curves_tool

#endif // FEATURE_CURVES_TOOL_INPUT_H
