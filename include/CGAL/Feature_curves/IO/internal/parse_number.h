// SPDX-License-Identifier: GPL-3.0-or-later
// Strict, locale-independent parsing of the numbers of a text file, and the
// whitespace-separated tokens they come in: shared by the package's readers
// (read_polylines) and by the command-line tool (its options and its point
// readers).  The whole token must be the number: "3x", "1e400" and "nan" are
// refused, each with its reason.
#ifndef CGAL_FEATURE_CURVES_IO_INTERNAL_PARSE_NUMBER_H
#define CGAL_FEATURE_CURVES_IO_INTERNAL_PARSE_NUMBER_H

#include <charconv>
#include <cmath>
#include <cstddef>
#include <string_view>
#include <system_error>

namespace CGAL {
namespace Feature_curves {
namespace IO {

/// \cond SKIP_IN_MANUAL
namespace internal {

enum class Number_status { OK, EMPTY, NOT_A_NUMBER, OUT_OF_RANGE, NOT_FINITE };

inline const char* describe(Number_status status)
{
  switch (status) {
  case Number_status::OK: return "a number";
  case Number_status::EMPTY: return "empty";
  case Number_status::NOT_A_NUMBER: return "not a number";
  case Number_status::OUT_OF_RANGE: return "out of range";
  case Number_status::NOT_FINITE: return "not finite";
  }
  return "not a number";
}

// A leading '+' is accepted (std::from_chars refuses it) unless a sign follows.
inline std::string_view skip_plus(std::string_view token)
{
  if (token.size() > 1 && token[0] == '+' && token[1] != '-' && token[1] != '+') token.remove_prefix(1);
  return token;
}

// A decimal or scientific floating-point number; "inf" and "nan" are refused
// unless `allow_infinity`, which accepts +-inf / +-infinity (never NaN).
inline Number_status parse_double(std::string_view token, double& value, bool allow_infinity = false)
{
  if (token.empty()) return Number_status::EMPTY;
  token = skip_plus(token);
  double v = 0;
  const auto [end, error] = std::from_chars(token.data(), token.data() + token.size(), v,
                                            std::chars_format::general);
  if (error == std::errc::result_out_of_range) return Number_status::OUT_OF_RANGE;
  if (error != std::errc() || end != token.data() + token.size()) return Number_status::NOT_A_NUMBER;
  if (std::isnan(v) || (std::isinf(v) && !allow_infinity)) return Number_status::NOT_FINITE;
  value = v;
  return Number_status::OK;
}

// A decimal integer ("12", "-3", "+7"; not "1e2" nor "3.0").
template <class Integer>
Number_status parse_integer(std::string_view token, Integer& value)
{
  if (token.empty()) return Number_status::EMPTY;
  token = skip_plus(token);
  Integer v = 0;
  const auto [end, error] = std::from_chars(token.data(), token.data() + token.size(), v, 10);
  if (error == std::errc::result_out_of_range) return Number_status::OUT_OF_RANGE;
  if (error != std::errc() || end != token.data() + token.size()) return Number_status::NOT_A_NUMBER;
  value = v;
  return Number_status::OK;
}

inline bool is_space(char c)
{
  return c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f' || c == '\v';
}

// Splits a line into whitespace-separated tokens, one at a time.
class Tokenizer
{
public:
  explicit Tokenizer(std::string_view line) : m_rest(line) {}

  bool next(std::string_view& token)
  {
    std::size_t b = 0;
    while (b < m_rest.size() && is_space(m_rest[b])) ++b;
    std::size_t e = b;
    while (e < m_rest.size() && !is_space(m_rest[e])) ++e;
    token = m_rest.substr(b, e - b);
    m_rest.remove_prefix(e);
    return !token.empty();
  }

  std::size_t count_remaining() const
  {
    Tokenizer copy(*this);
    std::size_t n = 0;
    std::string_view token;
    while (copy.next(token)) ++n;
    return n;
  }

private:
  std::string_view m_rest;
};

} // namespace internal
/// \endcond

} // namespace IO
} // namespace Feature_curves
} // namespace CGAL

#endif // CGAL_FEATURE_CURVES_IO_INTERNAL_PARSE_NUMBER_H
