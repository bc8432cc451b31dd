// The point sets that the `feature_curves` tool reads, by file extension.
#ifndef FEATURE_CURVES_TOOL_INPUT_H
#define FEATURE_CURVES_TOOL_INPUT_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Feature_curves/IO/read_polylines.h> // the package's strict number parsing
#include <CGAL/Point_set_3.h>
#include <CGAL/Point_set_3/IO.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <istream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace feature_curves_tool {

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef Kernel::Point_3 Point_3;
typedef Kernel::Vector_3 Vector_3;
/// Points, with a normal map only when the file gives normals.
typedef CGAL::Point_set_3<Point_3, Vector_3> Point_set;

/// An input file that cannot be read; `what()` names the file (and the line).
class Input_error : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};

/// The extensions that `read_input()` knows, lower-case, with the dot.
inline const std::vector<std::string>& input_extensions()
{
  static const std::vector<std::string> extensions = {".xyz", ".pwn", ".ply", ".off", ".obj"};
  return extensions;
}

/// Lower-case extension of `filename`, with the dot ("" if none).
inline std::string extension_of(const std::string& filename)
{
  std::string e = std::filesystem::path(filename).extension().string();
  for (char& c : e) c = char(std::tolower(static_cast<unsigned char>(c)));
  return e;
}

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
    auto fail = [&](const std::string& message) {
      throw Input_error("'" + name + "', line " + std::to_string(line_number) + ": " + message);
    };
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

/// Reads the `v x y z` lines of a Wavefront OBJ file (a fourth value or
/// vertex colours after x y z are ignored, as are faces and every other
/// statement).  CGAL's `read_OBJ` would refuse an OBJ without faces, which
/// point clouds exported as OBJ often are.
/// \throws Input_error naming `name` and the line of a malformed vertex.
inline void read_obj_vertices(std::istream& is, const std::string& name, Point_set& points)
{
  namespace io = CGAL::Feature_curves::IO::internal;
  std::string line;
  std::size_t line_number = 0;
  while (std::getline(is, line)) {
    ++line_number;
    io::Tokenizer tokens(line);
    std::string_view token;
    if (!tokens.next(token) || token != "v") continue;
    double c[3];
    for (int j = 0; j < 3; ++j) {
      const bool present = tokens.next(token);
      const io::Number_status s = io::parse_double(token, c[j]);
      if (s != io::Number_status::OK)
        throw Input_error("'" + name + "', line " + std::to_string(line_number) + ": vertex " +
                          (present ? "coordinate '" + std::string(token) + "' is " + io::describe(s)
                                   : std::string("with fewer than 3 coordinates")));
    }
    points.insert(Point_3(c[0], c[1], c[2]));
  }
  if (is.bad()) throw Input_error("'" + name + "': read error");
}

/// The number of vertices that the header of an OFF file declares, or -1 if
/// the header is not one that this function knows (binary, dimension given):
/// CGAL's OFF reader stops silently at a malformed or missing vertex, so the
/// tool compares the count.
inline long long off_vertex_count(std::istream& is)
{
  namespace io = CGAL::Feature_curves::IO::internal;
  std::string line;
  std::vector<std::string> header;
  while (header.size() < 2 && std::getline(is, line)) {
    line = line.substr(0, line.find('#'));
    io::Tokenizer tokens(line);
    std::string_view token;
    while (header.size() < 2 && tokens.next(token)) header.emplace_back(token);
  }
  long long count = -1;
  const std::string& keyword = header.empty() ? std::string() : header[0];
  const bool known = keyword.size() >= 3 && keyword.compare(keyword.size() - 3, 3, "OFF") == 0 &&
                     keyword.find('n') == std::string::npos && keyword.find('4') == std::string::npos;
  if (!known || header.size() < 2 || io::parse_integer(header[1], count) != io::Number_status::OK) return -1;
  return count;
}

/// Reads the points of `filename` by its extension (see `input_extensions()`):
/// .xyz and .pwn by `read_point_columns()`, .ply by `CGAL::IO::read_PLY`
/// (normals kept when present), .off by `CGAL::IO::read_OFF` (the vertices;
/// normals of NOFF kept; their number checked against the header), .obj by `read_obj_vertices()`.  Normals that are
/// all zero are dropped.
/// \throws Input_error if the file is missing, of unknown type, unreadable or without points.
inline Point_set read_input(const std::string& filename)
{
  const std::string quoted = "'" + filename + "'";
  const std::string extension = extension_of(filename);
  const auto& known = input_extensions();
  if (std::find(known.begin(), known.end(), extension) == known.end()) {
    std::string list;
    for (const std::string& e : known) list += (list.empty() ? "" : ", ") + e;
    throw Input_error(quoted + ": unknown file type '" + extension + "' (expected " + list + ")");
  }
  std::error_code error;
  if (!std::filesystem::exists(filename, error)) throw Input_error(quoted + ": no such file");
  if (std::filesystem::is_directory(filename, error)) throw Input_error(quoted + ": is a directory");
  std::ifstream is(filename, std::ios::binary);
  if (!is) throw Input_error(quoted + ": cannot open");

  Point_set points;
  bool ok = true;
  if (extension == ".xyz" || extension == ".pwn") {
    read_point_columns(is, filename, extension == ".pwn", points);
  } else if (extension == ".ply") {
    ok = CGAL::IO::read_PLY(is, points);
  } else if (extension == ".off") {
    const long long declared = off_vertex_count(is);
    is.clear();
    is.seekg(0);
    ok = CGAL::IO::read_OFF(is, points);
    if (ok && declared >= 0 && std::size_t(declared) != points.size())
      throw Input_error(quoted + ": the header declares " + std::to_string(declared) + " vertices but " +
                        std::to_string(points.size()) + " could be read (malformed or missing vertex " +
                        std::to_string(points.size() + 1) + ")");
  } else if (extension == ".obj") {
    read_obj_vertices(is, filename, points);
  }
  if (!ok) throw Input_error(quoted + ": cannot read it as " + extension.substr(1) + " (malformed file?)");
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
