// The checks of a PLY input that the `feature_curves` tool makes before
// CGAL's reader reads it: CGAL's reader checks some of these silently,
// reports others without the place, and asserts on a few.
#ifndef FEATURE_CURVES_TOOL_INPUT_PLY_H
#define FEATURE_CURVES_TOOL_INPUT_PLY_H

#include "Types.h"

#include <CGAL/Feature_curves/IO/internal/parse_number.h>

#include <algorithm>
#include <cstddef>
#include <istream>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

namespace feature_curves_tool {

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

// An element of a PLY header.
struct Ply_element
{
  std::string name;
  unsigned long long count = 0;
  std::vector<std::string> properties;
  std::vector<std::string> types; // "list" for a list property
  std::size_t record_size = 0; // bytes per item in binary, the largest size_t with a list property
  std::size_t least_binary_size = 0; // bytes per item in binary, lists empty
};

// What a PLY header declares; `line_number` is the line of `end_header`.
struct Ply_header
{
  std::string format;
  std::vector<Ply_element> elements;
  std::size_t line_number = 0;
};

// The rest of a `property` line, after the keyword, into `e`.
template <class Fail>
void read_ply_property(CGAL::Feature_curves::IO::internal::Tokenizer& tokens, Ply_element& e, const Fail& fail)
{
  const std::size_t variable = std::numeric_limits<std::size_t>::max();
  std::string_view type, property;
  if (!tokens.next(type)) fail("expected 'property TYPE NAME'");
  if (type == "list") {
    std::string_view count_type, item_type;
    if (!tokens.next(count_type) || !tokens.next(item_type) || !tokens.next(property) ||
        !ply_type_size(count_type) || !ply_type_size(item_type) || tokens.count_remaining() != 0)
      fail("expected 'property list COUNT_TYPE ITEM_TYPE NAME'");
    e.record_size = variable;
    e.least_binary_size += ply_type_size(count_type);
    e.types.emplace_back("list");
  } else {
    if (!ply_type_size(type)) fail("unknown property type '" + std::string(type) + "'");
    if (!tokens.next(property) || tokens.count_remaining() != 0) fail("expected 'property TYPE NAME'");
    e.least_binary_size += ply_type_size(type);
    if (e.record_size != variable) e.record_size += ply_type_size(type);
    e.types.emplace_back(type);
  }
  if (std::find(e.properties.begin(), e.properties.end(), property) != e.properties.end())
    fail("property '" + std::string(property) + "' appears twice in element '" + e.name + "'");
  e.properties.emplace_back(property);
}

// Reads the header up to `end_header`: magic, format, elements, properties.
inline Ply_header read_ply_header(std::istream& is, const std::string& name)
{
  namespace io = CGAL::Feature_curves::IO::internal;
  Ply_header header;
  std::size_t& line_number = header.line_number;
  auto fail = [&](const std::string& message) { fail_at_line(name, line_number, message); };
  std::string line;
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
      if (!header.format.empty()) fail("a second format line");
      tokens.next(word);
      header.format = std::string(word);
      if (header.format != "ascii" && header.format != "binary_little_endian" &&
          header.format != "binary_big_endian")
        fail("unknown format '" + header.format + "' (expected ascii, binary_little_endian or binary_big_endian)");
    } else if (keyword == "element") {
      Ply_element e;
      std::string_view count;
      if (!tokens.next(word) || !tokens.next(count) || io::parse_integer(count, e.count) != io::Number_status::OK ||
          tokens.count_remaining() != 0)
        fail("expected 'element NAME COUNT'");
      e.name = std::string(word);
      for (const Ply_element& before : header.elements)
        if (before.name == e.name) fail("element '" + e.name + "' appears twice");
      header.elements.push_back(e);
    } else if (keyword == "property") {
      if (header.elements.empty()) fail("a property before any element");
      read_ply_property(tokens, header.elements.back(), fail);
    } else {
      fail("unknown header line '" + std::string(keyword) + "'");
    }
  }
  if (!ended) throw Input_error("'" + name + "': the PLY header has no end_header");
  if (header.format.empty()) throw Input_error("'" + name + "': the PLY header has no format line");
  return header;
}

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

// Every element's items need some bytes (in ASCII at least a character per
// value): a count the file cannot hold is refused before CGAL's reader
// reserves memory for it, or loops over it.  `is` is just after the header.
inline void check_ply_data_size(std::istream& is, const Ply_header& header, const std::string& name)
{
  const std::streampos start = is.tellg();
  is.seekg(0, std::ios::end);
  const unsigned long long size = (unsigned long long)(std::max<std::streamoff>(0, is.tellg() - start));
  is.seekg(start);
  const bool ascii = header.format == "ascii";
  unsigned long long needed = 0;
  for (const Ply_element& e : header.elements) {
    if (e.count == 0) continue;
    if (e.properties.empty())
      throw Input_error("'" + name + "': element '" + e.name + "' declares " + std::to_string(e.count) +
                        " items but no property");
    const unsigned long long item = ascii ? e.properties.size() : e.least_binary_size;
    if (e.count > (size - std::min(size, needed)) / item) {
      const std::string what = e.name == "vertex" ? " vertices" : " items of element '" + e.name + "'";
      const std::string bytes = e.count > std::numeric_limits<unsigned long long>::max() / item
                                  ? std::string("more than 2^64")
                                  : std::to_string(needed + e.count * item);
      throw Input_error("'" + name + "': the header declares " + std::to_string(e.count) + what + " (" +
                        (ascii || e.record_size != e.least_binary_size ? "at least " : "") + bytes +
                        " bytes) but the file holds " + std::to_string(size) + " bytes of data (truncated?)");
    }
    needed += e.count * item;
  }
}

// Every line of the vertices of an ASCII file, just after the header: its
// number of values, and that they are numbers.
inline void check_ply_ascii_vertices(std::istream& is, const Ply_element& vertex, std::size_t line_number,
                                     const std::string& name)
{
  namespace io = CGAL::Feature_curves::IO::internal;
  const std::string declared = "the header declares " + std::to_string(vertex.count) + " vertices";
  const std::size_t columns = vertex.properties.size();
  std::string line;
  for (unsigned long long v = 0; v < vertex.count; ++v) {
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
        fail_at_line(name, line_number, "vertex " + std::to_string(v + 1) + ": value " + std::to_string(found + 1) +
                                          " '" + std::string(token) + "' is " + io::describe(status));
      ++found;
    }
    if (found != columns)
      fail_at_line(name, line_number, "vertex " + std::to_string(v + 1) + ": expected " + std::to_string(columns) +
                                        " values, found " + std::to_string(found));
  }
}

} // namespace input_detail

/// Checks what CGAL's PLY reader checks silently or reports without the
/// place: the header (magic, format, elements, properties, `end_header`), a
/// vertex element with x, y and z of one floating type, and, when the vertices come first (the
/// usual case), their data: in ASCII every vertex line, its number of values
/// and that they are numbers; in binary the size of the data.
/// \throws Input_error naming `name` and, where it makes sense, the line.
inline void check_ply(std::istream& is, const std::string& name)
{
  using namespace input_detail;
  const Ply_header header = read_ply_header(is, name);
  const auto vertex = std::find_if(header.elements.begin(), header.elements.end(),
                                   [](const Ply_element& e) { return e.name == "vertex"; });
  if (vertex == header.elements.end()) throw Input_error("'" + name + "': the PLY file has no vertex element");
  for (const char* coordinate : {"x", "y", "z"})
    if (std::find(vertex->properties.begin(), vertex->properties.end(), coordinate) == vertex->properties.end())
      throw Input_error("'" + name + "': the vertices of the PLY file have no property " + coordinate);
  check_ply_coordinate_types(vertex->properties, vertex->types, name);
  check_ply_data_size(is, header, name);
  if (vertex == header.elements.begin() && vertex->record_size != std::numeric_limits<std::size_t>::max() &&
      header.format == "ascii")
    check_ply_ascii_vertices(is, *vertex, header.line_number, name);
}

} // namespace feature_curves_tool

#endif // FEATURE_CURVES_TOOL_INPUT_PLY_H
