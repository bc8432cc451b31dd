// SPDX-License-Identifier: GPL-3.0-or-later
// Writes feature curves in CGAL's polylines format.
#ifndef CGAL_FEATURE_CURVES_IO_WRITE_POLYLINES_H
#define CGAL_FEATURE_CURVES_IO_WRITE_POLYLINES_H

#include <CGAL/number_utils.h>

#include <cmath>
#include <fstream>
#include <ios>
#include <iterator>
#include <locale>
#include <ostream>
#include <string>

namespace CGAL {
namespace Feature_curves {
namespace IO {

/*!
  \ingroup PkgFeatureCurvesIO
  Writes `polylines` in the format of CGAL's examples (`.polylines.txt`): one
  polyline per line, `n x1 y1 z1 ... xn yn zn`, each coordinate with 17
  significant digits, so that `read_polylines()` gives back the same doubles.
  An empty polyline is written as the line `0`.

  The stream's precision, format flags and locale are restored afterwards; the
  numbers are written in the classic ("C") locale whatever the stream's.
  Nothing is written if a coordinate is not finite (NaN or infinity cannot be
  read back): the function then sets `failbit` on `os` and returns `false`.

  \tparam PolylineRange a range of ranges of points with `x()`, `y()` and
  `z()` (the `polylines` of a `Feature_curve_network`, a
  `std::vector<std::vector<Point_3>>`, ...).

  \param os the output stream
  \param polylines the polylines to write

  \returns `true` if everything was written, `false` if a coordinate is not
  finite or the stream failed.
*/
template <class PolylineRange>
bool write_polylines(std::ostream& os, const PolylineRange& polylines)
{
  for (const auto& polyline : polylines)
    for (const auto& p : polyline)
      if (!std::isfinite(CGAL::to_double(p.x())) || !std::isfinite(CGAL::to_double(p.y())) ||
          !std::isfinite(CGAL::to_double(p.z()))) {
        os.setstate(std::ios::failbit);
        return false;
      }

  const std::streamsize precision = os.precision(17);
  const std::ios::fmtflags flags = os.flags(std::ios::dec);
  const std::locale locale = os.imbue(std::locale::classic());
  for (const auto& polyline : polylines) {
    os << std::distance(std::begin(polyline), std::end(polyline));
    for (const auto& p : polyline)
      os << ' ' << CGAL::to_double(p.x()) << ' ' << CGAL::to_double(p.y()) << ' '
         << CGAL::to_double(p.z());
    os << '\n';
  }
  os.imbue(locale);
  os.flags(flags);
  os.precision(precision);
  return bool(os);
}

/*!
  \ingroup PkgFeatureCurvesIO
  Writes `polylines` to the file `filename` (created or truncated), as the
  stream overload does.

  \param filename the path of the file to write, by convention ending in `.polylines.txt`
  \param polylines the polylines to write

  \returns `true` on success, `false` if the file cannot be opened or written,
  or a coordinate is not finite (the file is then left empty).
*/
template <class PolylineRange>
bool write_polylines(const std::string& filename, const PolylineRange& polylines)
{
  std::ofstream os(filename);
  if (!os) return false;
  if (!write_polylines(os, polylines)) return false;
  os.close();
  return !os.fail();
}

} // namespace IO
} // namespace Feature_curves
} // namespace CGAL

#endif // CGAL_FEATURE_CURVES_IO_WRITE_POLYLINES_H
