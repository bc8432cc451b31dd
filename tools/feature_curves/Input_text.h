// The point readers of the `feature_curves` tool's own: the columns of .xyz
// and .pwn files, and the vertices (and normals) of .obj files.
#ifndef FEATURE_CURVES_TOOL_INPUT_TEXT_H
#define FEATURE_CURVES_TOOL_INPUT_TEXT_H

#include "Types.h"

#include <CGAL/Feature_curves/IO/internal/parse_number.h>

#include <algorithm>
#include <cstddef>
#include <istream>
#include <string>
#include <string_view>
#include <vector>

namespace feature_curves_tool {

/// Reads whitespace-separated columns: x y z (`with_normals`: x y z nx ny nz)
/// then anything, one point per line.  Blank lines and lines whose first
/// non-blank character is '#' are skipped, as is a first line holding a
/// single integer (the point count of some .xyz writers).
/// \throws Input_error naming `name` and the line of a malformed line.
inline void read_point_columns(std::istream& is, const std::string& name, bool with_normals,
                               Point_set& points)
{
  namespace io = CGAL::Feature_curves::IO::internal;
  const int columns = with_normals ? 6 : 3;
  if (with_normals) points.add_normal_map();
  std::string line;
  std::size_t line_number = 0;
  bool first = true;
  while (std::getline(is, line)) {
    ++line_number;
    io::Tokenizer tokens(line);
    std::string_view token;
    if (!tokens.next(token) || token[0] == '#') continue;
    auto fail = [&](const std::string& message) { fail_at_line(name, line_number, message); };
    if (first && tokens.count_remaining() == 0) {
      unsigned long long count = 0;
      first = false;
      if (io::parse_integer(token, count) == io::Number_status::OK) continue;
    }
    first = false;
    double c[6];
    const std::size_t found = 1 + tokens.count_remaining();
    if (found < std::size_t(columns))
      fail("expected " + std::to_string(columns) + (with_normals ? " values (x y z nx ny nz)" : " coordinates (x y z)") +
           ", found " + std::to_string(found));
    for (int j = 0; j < columns; ++j) {
      if (j > 0) tokens.next(token);
      const io::Number_status s = io::parse_double(token, c[j]);
      if (s != io::Number_status::OK)
        fail("value " + std::to_string(j + 1) + " '" + std::string(token) + "' is " + io::describe(s));
    }
    if (with_normals) points.insert(Point_3(c[0], c[1], c[2]), Vector_3(c[3], c[4], c[5]));
    else points.insert(Point_3(c[0], c[1], c[2]));
  }
  if (is.bad()) throw Input_error("'" + name + "': read error");
}

/// Reads the vertices of a Wavefront OBJ file (`v x y z`; a fourth value or
/// vertex colours after x y z are ignored) and their normals when the file
/// gives them: through the faces (`f 1//3 2//5 ...`) when every vertex gets a
/// normal that way, else in order when there are as many `vn` lines as `v`
/// lines.  Texture coordinates and every other statement are ignored.  CGAL's
/// `read_OBJ` would refuse an OBJ without faces, which point clouds exported as
/// OBJ often are.
/// \throws Input_error naming `name` and the line of a malformed vertex,
/// normal, or face corner.
inline void read_obj_vertices(std::istream& is, const std::string& name, Point_set& points)
{
  namespace io = CGAL::Feature_curves::IO::internal;
  std::vector<Point_3> vertices;
  std::vector<Vector_3> normals;
  std::vector<long long> normal_of; // per vertex, from the faces; -1: none
  std::string line;
  std::size_t line_number = 0;
  auto fail = [&](const std::string& message) { fail_at_line(name, line_number, message); };
  auto read_three = [&](io::Tokenizer& tokens, const char* what, double c[3]) {
    std::string_view token;
    for (int j = 0; j < 3; ++j) {
      const bool present = tokens.next(token);
      const io::Number_status s = io::parse_double(token, c[j]);
      if (s != io::Number_status::OK)
        fail(std::string(what) + (present ? " coordinate '" + std::string(token) + "' is " + io::describe(s)
                                          : std::string(" with fewer than 3 coordinates")));
    }
  };
  // An OBJ index: 1-based, or negative (relative to the end), into `count` items.
  auto index = [&](std::string_view token, std::size_t count, const char* what) -> long long {
    long long i = 0;
    if (io::parse_integer(token, i) != io::Number_status::OK || i == 0)
      fail(std::string("face: '") + std::string(token) + "' is not a " + what + " index");
    const long long resolved = i > 0 ? i - 1 : (long long)(count) + i;
    if (resolved < 0 || resolved >= (long long)(count))
      fail(std::string("face: ") + what + " index " + std::to_string(i) + " refers to no " + what);
    return resolved;
  };
  bool faces_give_normals = false;
  while (std::getline(is, line)) {
    ++line_number;
    io::Tokenizer tokens(line);
    std::string_view token;
    if (!tokens.next(token)) continue;
    if (token == "v") {
      double c[3];
      read_three(tokens, "vertex", c);
      vertices.emplace_back(c[0], c[1], c[2]);
      normal_of.push_back(-1);
    } else if (token == "vn") {
      double c[3];
      read_three(tokens, "normal", c);
      normals.emplace_back(c[0], c[1], c[2]);
    } else if (token == "f") {
      std::string_view corner;
      while (tokens.next(corner)) {
        const std::size_t slash = corner.find('/');
        const long long v = index(corner.substr(0, slash), vertices.size(), "vertex");
        const std::size_t second = slash == std::string_view::npos ? slash : corner.find('/', slash + 1);
        if (second == std::string_view::npos || second + 1 >= corner.size()) continue;
        normal_of[std::size_t(v)] = index(corner.substr(second + 1), normals.size(), "normal");
        faces_give_normals = true;
      }
    }
  }
  if (is.bad()) throw Input_error("'" + name + "': read error");

  const bool by_faces = faces_give_normals &&
                        std::all_of(normal_of.begin(), normal_of.end(), [](long long n) { return n >= 0; });
  const bool in_order = !by_faces && !normals.empty() && normals.size() == vertices.size();
  if (by_faces || in_order) points.add_normal_map();
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    if (by_faces) points.insert(vertices[i], normals[std::size_t(normal_of[i])]);
    else if (in_order) points.insert(vertices[i], normals[i]);
    else points.insert(vertices[i]);
  }
}

} // namespace feature_curves_tool

#endif // FEATURE_CURVES_TOOL_INPUT_TEXT_H
