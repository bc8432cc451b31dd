// The check of an OFF input that the `feature_curves` tool makes before
// CGAL's point reader (CGAL::IO::read_OFF) reads it.  That reader skips a
// vertex line that does not start with three numbers without a word, then
// takes the lines that follow (the faces) for vertices and reports the line
// where that goes wrong, counted without the comments: this check reads the
// file the way CGAL's reader does and reports the line of the file, and what
// is wrong there, first.
#ifndef FEATURE_CURVES_TOOL_INPUT_OFF_H
#define FEATURE_CURVES_TOOL_INPUT_OFF_H

#include "Types.h"

#include <CGAL/Feature_curves/IO/internal/parse_number.h>

#include <cstddef>
#include <istream>
#include <string>
#include <string_view>

namespace feature_curves_tool {

namespace input_detail {

// The lines that CGAL's reader reads: not empty, not starting with '#'
// (without their '\r', if any).  `line_number` counts every line of the file.
inline bool next_off_line(std::istream& is, std::string& line, std::size_t& line_number)
{
  while (std::getline(is, line)) {
    ++line_number;
    if (line.empty() || line[0] == '#') continue;
    if (line.back() == '\r') line.pop_back();
    return true;
  }
  return false;
}

// The values of a line before its comment, if any.
inline std::string_view off_values(std::string_view line) { return line.substr(0, line.find('#')); }

// The values of one vertex line: x y z, then nx ny nz when a fourth value is
// there (NOFF: always); what follows is ignored, as CGAL's reader does.
inline void check_off_vertex(std::string_view line, bool normals, unsigned long long vertex,
                             const std::string& name, std::size_t line_number)
{
  namespace io = CGAL::Feature_curves::IO::internal;
  const std::string where = "vertex " + std::to_string(vertex) + ": ";
  auto fail = [&](const std::string& message) { fail_at_line(name, line_number, where + message); };
  io::Tokenizer tokens(off_values(line));
  const std::size_t found = tokens.count_remaining();
  if (found < 3) fail("expected 3 coordinates (x y z), found " + std::to_string(found) + " values");
  if (normals && found < 6) fail("expected x y z nx ny nz (NOFF), found " + std::to_string(found) + " values");
  if (found > 3 && found < 6)
    fail("incomplete normal: expected x y z nx ny nz, found " + std::to_string(found) + " values");
  const std::size_t checked = found >= 6 ? 6 : 3;
  std::string_view token;
  for (std::size_t j = 0; j < checked; ++j) {
    tokens.next(token);
    double value = 0;
    const io::Number_status status = io::parse_double(token, value);
    if (status != io::Number_status::OK)
      fail("value " + std::to_string(j + 1) + " '" + std::string(token) + "' is " + io::describe(status));
  }
}

} // namespace input_detail

/// Checks an OFF file as CGAL's point reader reads it, lines that are empty or
/// start with '#' skipped: the signature `OFF` or `NOFF` alone on its line,
/// the line of the counts (vertices, faces, edges), then one line per vertex,
/// each of 3 finite numbers, or 6 (a normal), as NOFF requires.
/// \returns the number of vertices that the header declares.
/// \throws Input_error naming `name` and the line of the file.
inline unsigned long long check_off(std::istream& is, const std::string& name)
{
  namespace io = CGAL::Feature_curves::IO::internal;
  std::string line;
  std::size_t line_number = 0;
  std::string_view token;
  if (!input_detail::next_off_line(is, line, line_number))
    throw Input_error("'" + name + "': not an OFF file (it holds no line but comments)");
  io::Tokenizer signature(line);
  signature.next(token);
  if ((token != "OFF" && token != "NOFF") || signature.count_remaining() != 0)
    fail_at_line(name, line_number, "expected the signature OFF or NOFF alone on its line, found '" + line +
                                      "' (CGAL's point reader reads ASCII OFF and NOFF, the counts on the next line)");
  const bool normals = token == "NOFF";

  if (!input_detail::next_off_line(is, line, line_number))
    throw Input_error("'" + name + "': the OFF file ends before the line of its counts");
  io::Tokenizer counts(line);
  unsigned long long vertices = 0;
  long long faces = 0, edges = 0;
  std::string_view v, f, e;
  if (!counts.next(v) || !counts.next(f) || !counts.next(e) || io::parse_integer(v, vertices) != io::Number_status::OK ||
      io::parse_integer(f, faces) != io::Number_status::OK || io::parse_integer(e, edges) != io::Number_status::OK)
    fail_at_line(name, line_number, "expected the counts 'VERTICES FACES EDGES', found '" + line + "'");

  for (unsigned long long vertex = 1; vertex <= vertices;) {
    if (!input_detail::next_off_line(is, line, line_number))
      throw Input_error("'" + name + "': the header declares " + std::to_string(vertices) +
                        " vertices but the file ends after " + std::to_string(vertex - 1) + " (line " +
                        std::to_string(line_number) + ")");
    if (io::Tokenizer(input_detail::off_values(line)).count_remaining() == 0) continue; // CGAL's reader skips it too
    input_detail::check_off_vertex(line, normals, vertex, name, line_number);
    ++vertex;
  }
  return vertices;
}

} // namespace feature_curves_tool

#endif // FEATURE_CURVES_TOOL_INPUT_OFF_H
