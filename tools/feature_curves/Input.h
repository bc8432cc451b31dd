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
#include <iostream>
#include <limits>
#include <sstream>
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
  auto fail = [&](const std::string& message) {
    throw Input_error("'" + name + "', line " + std::to_string(line_number) + ": " + message);
  };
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

namespace input_detail {

// The size in bytes of a PLY scalar type, 0 if the name is not one.
inline std::size_t ply_type_size(std::string_view type)
{
  if (type == "char" || type == "uchar" || type == "int8" || type == "uint8") return 1;
  if (type == "short" || type == "ushort" || type == "int16" || type == "uint16") return 2;
  if (type == "int" || type == "uint" || type == "float" || type == "int32" || type == "uint32" ||
      type == "float32")
    return 4;
  if (type == "double" || type == "float64") return 8;
  return 0;
}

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

// CGAL's reader takes x, y, z (and nx, ny, nz when all three exist) as one
// floating type, chosen from the coordinates, and asserts when one of them
// has another type; say so before it gets there.
inline void check_ply_coordinate_types(const std::vector<std::string>& properties,
                                       const std::vector<std::string>& types, const std::string& name)
{
  auto type_of = [&](const char* property) -> std::string {
    const auto found = std::find(properties.begin(), properties.end(), property);
    return found == properties.end() ? std::string() : types[std::size_t(found - properties.begin())];
  };
  auto family = [](const std::string& type) -> std::string {
    if (type == "float" || type == "float32") return "float";
    if (type == "double" || type == "float64") return "double";
    return type;
  };
  std::vector<const char*> used = {"x", "y", "z"};
  if (!type_of("nx").empty() && !type_of("ny").empty() && !type_of("nz").empty())
    used.insert(used.end(), {"nx", "ny", "nz"});
  const std::string expected = family(type_of("x"));
  for (const char* property : used) {
    const std::string type = family(type_of(property));
    if ((type != "float" && type != "double") || type != expected)
      throw Input_error("'" + name + "': vertex property " + property + " has type '" + type_of(property) +
                        "'; x, y, z" + (used.size() > 3 ? ", nx, ny and nz" : "") +
                        " must all be float or all be double");
  }
}

/// Checks what CGAL's PLY reader checks silently or reports without the
/// place: the header (magic, format, elements, properties, `end_header`), a
/// vertex element with x, y and z of one floating type, and, when the vertices come first (the
/// usual case), their data: in ASCII every vertex line, its number of values
/// and that they are numbers; in binary the size of the data.
/// \throws Input_error naming `name` and, where it makes sense, the line.
inline void check_ply(std::istream& is, const std::string& name)
{
  namespace io = CGAL::Feature_curves::IO::internal;
  struct Element
  {
    std::string name;
    unsigned long long count = 0;
    std::vector<std::string> properties;
    std::vector<std::string> types; // "list" for a list property
    std::size_t record_size = 0; // bytes per item in binary, 0 with a list property
    std::size_t least_binary_size = 0; // bytes per item in binary, lists empty
  };
  std::vector<Element> elements;
  std::string line, format;
  std::size_t line_number = 0;
  auto fail = [&](const std::string& message) {
    throw Input_error("'" + name + "', line " + std::to_string(line_number) + ": " + message);
  };
  bool ended = false;
  while (!ended && std::getline(is, line)) {
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    io::Tokenizer tokens(line);
    std::string_view keyword, word;
    if (line_number == 1) {
      if (!tokens.next(keyword) || keyword != "ply" || tokens.count_remaining() != 0)
        fail("not a PLY file (the first line must be 'ply')");
      continue;
    }
    if (!tokens.next(keyword)) continue;
    if (keyword == "comment" || keyword == "obj_info") continue;
    if (keyword == "end_header") {
      ended = true;
    } else if (keyword == "format") {
      if (!format.empty()) fail("a second format line");
      tokens.next(word);
      format = std::string(word);
      if (format != "ascii" && format != "binary_little_endian" && format != "binary_big_endian")
        fail("unknown format '" + format + "' (expected ascii, binary_little_endian or binary_big_endian)");
    } else if (keyword == "element") {
      Element e;
      std::string_view count;
      if (!tokens.next(word) || !tokens.next(count) || io::parse_integer(count, e.count) != io::Number_status::OK ||
          tokens.count_remaining() != 0)
        fail("expected 'element NAME COUNT'");
      e.name = std::string(word);
      for (const Element& before : elements)
        if (before.name == e.name) fail("element '" + e.name + "' appears twice");
      elements.push_back(e);
    } else if (keyword == "property") {
      if (elements.empty()) fail("a property before any element");
      Element& e = elements.back();
      std::string_view type, property;
      if (!tokens.next(type)) fail("expected 'property TYPE NAME'");
      if (type == "list") {
        std::string_view count_type, item_type;
        if (!tokens.next(count_type) || !tokens.next(item_type) || !tokens.next(property) ||
            !input_detail::ply_type_size(count_type) || !input_detail::ply_type_size(item_type) ||
            tokens.count_remaining() != 0)
          fail("expected 'property list COUNT_TYPE ITEM_TYPE NAME'");
        e.record_size = std::numeric_limits<std::size_t>::max(); // variable
        e.least_binary_size += input_detail::ply_type_size(count_type);
        e.types.emplace_back("list");
      } else {
        if (!input_detail::ply_type_size(type)) fail("unknown property type '" + std::string(type) + "'");
        if (!tokens.next(property) || tokens.count_remaining() != 0) fail("expected 'property TYPE NAME'");
        e.least_binary_size += input_detail::ply_type_size(type);
        if (e.record_size != std::numeric_limits<std::size_t>::max()) e.record_size += input_detail::ply_type_size(type);
        e.types.emplace_back(type);
      }
      if (std::find(e.properties.begin(), e.properties.end(), property) != e.properties.end())
        fail("property '" + std::string(property) + "' appears twice in element '" + e.name + "'");
      e.properties.emplace_back(property);
    } else {
      fail("unknown header line '" + std::string(keyword) + "'");
    }
  }
  if (!ended) throw Input_error("'" + name + "': the PLY header has no end_header");
  if (format.empty()) throw Input_error("'" + name + "': the PLY header has no format line");
  auto vertex = std::find_if(elements.begin(), elements.end(), [](const Element& e) { return e.name == "vertex"; });
  if (vertex == elements.end()) throw Input_error("'" + name + "': the PLY file has no vertex element");
  for (const char* coordinate : {"x", "y", "z"})
    if (std::find(vertex->properties.begin(), vertex->properties.end(), coordinate) == vertex->properties.end())
      throw Input_error("'" + name + "': the vertices of the PLY file have no property " + coordinate);
  check_ply_coordinate_types(vertex->properties, vertex->types, name);

  // Every element's items need some bytes (in ASCII at least a character per
  // value): a count the file cannot hold is refused before
  // CGAL's reader reserves memory for it, or loops over it.
  const std::streampos start = is.tellg();
  is.seekg(0, std::ios::end);
  const unsigned long long size = (unsigned long long)(std::max<std::streamoff>(0, is.tellg() - start));
  is.seekg(start);
  unsigned long long needed = 0;
  for (const Element& e : elements) {
    if (e.count == 0) continue;
    if (e.properties.empty())
      throw Input_error("'" + name + "': element '" + e.name + "' declares " + std::to_string(e.count) +
                        " items but no property");
    const unsigned long long item = format == "ascii" ? e.properties.size() : e.least_binary_size;
    if (e.count > (size - std::min(size, needed)) / item) {
      const std::string what = e.name == "vertex" ? " vertices" : " items of element '" + e.name + "'";
      const std::string bytes = e.count > std::numeric_limits<unsigned long long>::max() / item
                                  ? std::string("more than 2^64")
                                  : std::to_string(needed + e.count * item);
      throw Input_error("'" + name + "': the header declares " + std::to_string(e.count) + what + " (" +
                        (format == "ascii" || e.record_size != e.least_binary_size ? "at least " : "") + bytes +
                        " bytes) but the file holds " + std::to_string(size) + " bytes of data (truncated?)");
    }
    needed += e.count * item;
  }
  if (vertex != elements.begin() || vertex->record_size == std::numeric_limits<std::size_t>::max() ||
      format != "ascii")
    return;

  const std::string declared = "the header declares " + std::to_string(vertex->count) + " vertices";
  const std::size_t columns = vertex->properties.size();
  for (unsigned long long v = 0; v < vertex->count; ++v) {
    if (!std::getline(is, line))
      throw Input_error("'" + name + "': " + declared + " but the file ends after " + std::to_string(v) +
                        " (line " + std::to_string(line_number) + ")");
    ++line_number;
    io::Tokenizer tokens(line);
    if (tokens.count_remaining() == 0) { // a blank line, which CGAL's reader skips too
      --v;
      continue;
    }
    std::string_view token;
    std::size_t found = 0;
    while (tokens.next(token)) {
      double value = 0;
      const io::Number_status status = io::parse_double(token, value, true);
      if (status != io::Number_status::OK && status != io::Number_status::NOT_FINITE)
        fail("vertex " + std::to_string(v + 1) + ": value " + std::to_string(found + 1) + " '" +
             std::string(token) + "' is " + io::describe(status));
      ++found;
    }
    if (found != columns)
      fail("vertex " + std::to_string(v + 1) + ": expected " + std::to_string(columns) + " values, found " +
           std::to_string(found));
  }
}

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
    const long long declared = off_vertex_count(is);
    is.clear();
    is.seekg(0);
    messages = input_detail::quietly([&] { ok = CGAL::IO::read_OFF(is, points); });
    if (ok && declared >= 0 && std::size_t(declared) != points.size())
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
/// normals of NOFF kept; their number checked against the header), .obj by
/// `read_obj_vertices()` (normals kept when the file gives one per vertex).
/// Normals that are all zero are dropped.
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
