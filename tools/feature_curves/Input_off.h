// The check of an OFF input that the `feature_curves` tool makes before
// CGAL's reader reads it.
#ifndef FEATURE_CURVES_TOOL_INPUT_OFF_H
#define FEATURE_CURVES_TOOL_INPUT_OFF_H

#include "Types.h"

#include <CGAL/Feature_curves/IO/internal/parse_number.h>

#include <istream>
#include <string>
#include <string_view>
#include <vector>

namespace feature_curves_tool {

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

} // namespace feature_curves_tool

#endif // FEATURE_CURVES_TOOL_INPUT_OFF_H
