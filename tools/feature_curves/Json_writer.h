// The one JSON writer of the `feature_curves` tool, behind the summary
// (`--json`, Summary_json.h) and the parametric curves (`--parametric`,
// Parametric_json.h).
#ifndef FEATURE_CURVES_TOOL_JSON_WRITER_H
#define FEATURE_CURVES_TOOL_JSON_WRITER_H

#include <CGAL/number_utils.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <ostream>
#include <string>
#include <vector>

namespace feature_curves_tool {

/// A small JSON writer: values are appended in order, commas and nesting
/// handled; a container opened `on_one_line` keeps its members on one line.
/// Numbers are written in their shortest form that reads back exactly, or
/// with a fixed number of significant digits (`significant_digits`, as
/// printf's %.17g).  Non-finite numbers, which JSON lacks, are written as the
/// strings "inf", "-inf" and "nan".
class Json_writer
{
public:
  /// \param significant_digits 0 for the shortest exact form, else 1 to 17.
  explicit Json_writer(std::ostream& os, int significant_digits = 0)
    : m_os(os), m_digits(std::max(0, std::min(17, significant_digits)))
  {
  }

  Json_writer& begin_object(const char* key = nullptr, bool on_one_line = false)
  {
    return open(key, '{', on_one_line);
  }
  Json_writer& end_object() { return close('}'); }
  Json_writer& begin_array(const char* key = nullptr, bool on_one_line = false)
  {
    return open(key, '[', on_one_line);
  }
  Json_writer& end_array() { return close(']'); }

  Json_writer& value(const char* key, const std::string& v)
  {
    prefix(key);
    string(v);
    return *this;
  }
  Json_writer& value(const char* key, const char* v) { return value(key, std::string(v)); }
  Json_writer& value(const char* key, bool v)
  {
    prefix(key);
    m_os << (v ? "true" : "false");
    return *this;
  }
  Json_writer& value(const char* key, double v)
  {
    prefix(key);
    if (std::isnan(v)) string("nan");
    else if (std::isinf(v)) string(v > 0 ? "inf" : "-inf");
    else {
      char buffer[64];
      const auto result = m_digits == 0
                            ? std::to_chars(buffer, buffer + sizeof(buffer), v) // shortest round trip
                            : std::to_chars(buffer, buffer + sizeof(buffer), v, std::chars_format::general, m_digits);
      m_os.write(buffer, result.ptr - buffer);
    }
    return *this;
  }
  /// The JSON `null`.
  Json_writer& null(const char* key)
  {
    prefix(key);
    m_os << "null";
    return *this;
  }
  /// A point or vector as an array of its three coordinates, on one line.
  template <class P>
  Json_writer& triple(const char* key, const P& p)
  {
    begin_array(key, true);
    value(nullptr, double(CGAL::to_double(p.x())));
    value(nullptr, double(CGAL::to_double(p.y())));
    value(nullptr, double(CGAL::to_double(p.z())));
    return end_array();
  }
  Json_writer& value(const char* key, std::size_t v)
  {
    prefix(key);
    m_os << v;
    return *this;
  }

  /// Ends the document with a newline.
  void finish() { m_os << '\n'; }

private:
  struct Level
  {
    bool empty = true;
    bool one_line = false;
  };

  Json_writer& open(const char* key, char bracket, bool one_line)
  {
    prefix(key);
    m_os << bracket;
    m_levels.push_back({true, one_line || (!m_levels.empty() && m_levels.back().one_line)});
    return *this;
  }
  Json_writer& close(char bracket)
  {
    const Level level = m_levels.back();
    m_levels.pop_back();
    if (!level.empty && !level.one_line) newline();
    m_os << bracket;
    return *this;
  }
  void newline() { m_os << '\n' << std::string(2 * m_levels.size(), ' '); }
  void prefix(const char* key)
  {
    if (!m_levels.empty()) {
      Level& level = m_levels.back();
      if (!level.empty) m_os << ',';
      if (level.one_line) {
        if (!level.empty) m_os << ' ';
      } else {
        newline();
      }
      level.empty = false;
    }
    if (key) {
      string(key);
      m_os << ": ";
    }
  }
  void string(const std::string& s)
  {
    m_os << '"';
    for (unsigned char c : s) {
      switch (c) {
      case '"': m_os << "\\\""; break;
      case '\\': m_os << "\\\\"; break;
      case '\n': m_os << "\\n"; break;
      case '\r': m_os << "\\r"; break;
      case '\t': m_os << "\\t"; break;
      default:
        if (c < 0x20) {
          char buffer[8];
          std::snprintf(buffer, sizeof(buffer), "\\u%04x", c);
          m_os << buffer;
        } else {
          m_os << char(c);
        }
      }
    }
    m_os << '"';
  }

  std::ostream& m_os;
  int m_digits;
  std::vector<Level> m_levels; // the open containers
};

} // namespace feature_curves_tool

#endif // FEATURE_CURVES_TOOL_JSON_WRITER_H
