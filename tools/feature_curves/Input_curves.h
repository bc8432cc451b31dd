// The curves that `--render-curves FILE` draws instead of the detected ones:
// polylines in CGAL's format, and their types as `--types` writes them.
#ifndef FEATURE_CURVES_TOOL_INPUT_CURVES_H
#define FEATURE_CURVES_TOOL_INPUT_CURVES_H

#include "Types.h"

#include <CGAL/Feature_curves/IO/internal/parse_number.h>
#include <CGAL/Feature_curves/IO/read_polylines.h>

#include <cstddef>
#include <fstream>
#include <string>
#include <string_view>
#include <vector>

namespace feature_curves_tool {

/// Reads what `write_types()` writes: one word per line, blank lines skipped.
/// \throws Input_error naming the file: missing, a directory, unreadable,
/// with the line of any other word, or with a count other than `expected`.
inline std::vector<fc::Feature_type> read_types(const std::string& filename, std::size_t expected)
{
  check_file_exists(filename, "a file of types");
  std::ifstream is(filename);
  if (!is) throw Input_error("'" + filename + "': cannot open");
  std::vector<fc::Feature_type> types;
  std::string line;
  std::size_t line_number = 0;
  while (std::getline(is, line)) {
    ++line_number;
    CGAL::Feature_curves::IO::internal::Tokenizer tokens(line);
    std::string_view word;
    if (!tokens.next(word)) continue;
    if (word == "ridge") types.push_back(fc::Feature_type::RIDGE);
    else if (word == "valley") types.push_back(fc::Feature_type::VALLEY);
    else if (word == "none") types.push_back(fc::Feature_type::NONE);
    else
      fail_at_line(filename, line_number,
                   "'" + std::string(word) + "' is not a type (expected ridge, valley or none)");
  }
  if (is.bad()) throw Input_error("'" + filename + "': read error");
  if (types.size() != expected)
    throw Input_error("'" + filename + "': " + std::to_string(types.size()) + " types for " +
                      std::to_string(expected) + " polylines");
  return types;
}

/// Reads the polylines of `filename` (`CGAL::Feature_curves::IO::read_polylines`).
/// \throws Input_error naming the file: missing, a directory, unreadable, or
/// with the line of a malformed one.
inline Polylines read_curves(const std::string& filename)
{
  check_file_exists(filename, "a file of polylines");
  Polylines curves;
  bool ok = false;
  try {
    ok = fc::IO::read_polylines(filename, curves);
  } catch (const fc::Invalid_input_error& e) {
    std::string message = e.what(); // "Feature_curves: read_polylines: FILE, line N: ..."
    const std::string prefix = "Feature_curves: read_polylines: ";
    if (message.compare(0, prefix.size(), prefix) == 0) message.erase(0, prefix.size());
    throw Input_error(message);
  }
  if (!ok) throw Input_error("'" + filename + "': cannot read polylines");
  return curves;
}

} // namespace feature_curves_tool

#endif // FEATURE_CURVES_TOOL_INPUT_CURVES_H
