// SPDX-License-Identifier: GPL-3.0-or-later
// Reads CGAL's polylines format, which CGAL 5.5 writes in its examples but
// offers no public reader for.
#ifndef CGAL_FEATURE_CURVES_IO_READ_POLYLINES_H
#define CGAL_FEATURE_CURVES_IO_READ_POLYLINES_H

#include <CGAL/Feature_curves/IO/internal/parse_number.h>
#include <CGAL/Feature_curves/Invalid_input_error.h>

#include <cstddef>
#include <fstream>
#include <istream>
#include <limits>
#include <string>
#include <string_view>
#include <utility>

namespace CGAL {
namespace Feature_curves {
namespace IO {

/// \cond SKIP_IN_MANUAL
namespace internal {

template <class PolylineRange>
bool read_polylines(std::istream& is, PolylineRange& polylines, const std::string& source)
{
  typedef typename PolylineRange::value_type Polyline;
  typedef typename Polyline::value_type Point;
  const std::string where = source.empty() ? std::string("line ") : source + ", line ";

  PolylineRange result;
  std::string line;
  std::size_t line_number = 0;
  while (std::getline(is, line)) {
    ++line_number;
    auto fail = [&](const std::string& message) {
      throw Invalid_input_error("read_polylines: " + where + std::to_string(line_number) + ": " + message);
    };
    Tokenizer tokens(line);
    std::string_view token;
    if (!tokens.next(token)) continue; // blank line

    long long n = 0;
    const Number_status status = parse_integer(token, n);
    if (status == Number_status::OUT_OF_RANGE)
      fail("absurd number of points '" + std::string(token) + "'");
    if (status != Number_status::OK)
      fail("the line must start with the number of points, found '" + std::string(token) + "'");
    if (n < 0) fail("negative number of points " + std::to_string(n));
    const std::size_t available = tokens.count_remaining();
    if (std::size_t(n) > available / 3)
      fail("expected " + std::to_string(n) + " points (" +
           (std::size_t(n) <= std::numeric_limits<std::size_t>::max() / 3 ? std::to_string(3 * std::size_t(n))
                                                                          : std::string("3n")) +
           " coordinates), found " + std::to_string(available) + " values");

    Polyline polyline;
    polyline.reserve(std::size_t(n));
    for (long long i = 0; i < n; ++i) {
      double c[3];
      for (int j = 0; j < 3; ++j) {
        tokens.next(token);
        const Number_status s = parse_double(token, c[j]);
        if (s != Number_status::OK)
          fail("coordinate " + std::to_string(3 * i + j + 1) + " '" + std::string(token) + "' is " +
               describe(s));
      }
      polyline.push_back(Point(c[0], c[1], c[2]));
    }
    // Whatever follows the n points on the line is ignored.
    result.push_back(std::move(polyline));
  }
  if (is.bad()) return false;
  polylines = std::move(result);
  return true;
}

} // namespace internal
/// \endcond

/*!
  \ingroup PkgFeatureCurvesIO
  Reads polylines in the format that `write_polylines()` and CGAL's examples
  write (`.polylines.txt`): one polyline per line, `n x1 y1 z1 ... xn yn zn`.

  - Blank lines are skipped; data after the `n` points of a line is ignored
    (CGAL's own files sometimes carry extra values there).
  - A line is refused, with an `Invalid_input_error` whose message gives its
    number (counting from 1, blank lines included), when it does not start with
    a non-negative integer `n` (a sign, a fraction, an absurdly large or a
    missing count), holds fewer than `3n` numbers after `n`, or when one of
    those is not a finite number (`nan`, `inf`, `1e400`, `3x`).
  - Numbers are read in the classic ("C") locale whatever the stream's.

  \tparam PolylineRange a default-constructible container of polylines with
  `push_back()`, each a container of points with `reserve()` and `push_back()`,
  the point being constructible from three `double`, e.g.
  `std::vector<std::vector<Kernel::Point_3>>`.

  \param is the input stream, read to its end
  \param polylines receives the polylines, in file order (its former content is
  replaced); left unchanged when the function throws or returns `false`

  \returns `true` on success (an empty stream gives zero polylines), `false` if
  the stream failed while reading (`badbit`).
  \throws Invalid_input_error on a malformed line, as above.
*/
template <class PolylineRange>
bool read_polylines(std::istream& is, PolylineRange& polylines)
{
  return internal::read_polylines(is, polylines, std::string());
}

/*!
  \ingroup PkgFeatureCurvesIO
  Reads the polylines of the file `filename`, as the stream overload does; the
  message of the exception then starts with the file name.

  \param filename the path of the file to read
  \param polylines receives the polylines (replaced)

  \returns `true` on success, `false` if the file cannot be opened or read.
  \throws Invalid_input_error on a malformed line.
*/
template <class PolylineRange>
bool read_polylines(const std::string& filename, PolylineRange& polylines)
{
  std::ifstream is(filename);
  if (!is) return false;
  return internal::read_polylines(is, polylines, filename);
}

} // namespace IO
} // namespace Feature_curves
} // namespace CGAL

#endif // CGAL_FEATURE_CURVES_IO_READ_POLYLINES_H
