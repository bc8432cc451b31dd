// SPDX-License-Identifier: GPL-3.0-or-later
// The linearity measure of phase 2, accumulated point by point.
//
// The thesis projects a neighbourhood onto the plane of its two largest
// principal axes and takes Pearson's correlation of the projected x and y.  In
// those very axes the covariance is diagonal, so that correlation is zero by
// construction; in any other frame it depends on the frame.  This package uses
// the frame-independent value instead: the largest correlation over all
// rotations of the plane, which for a 2D spread of eigenvalues l1 >= l2 is
// (l1 - l2) / (l1 + l2) (reached at 45 degrees from the principal axes).  It is
// 1 for points on a line, 0 for an isotropic spread.  The eigenvalues of the
// projection onto the plane of the two largest axes are the two largest
// eigenvalues of the 3D covariance, so no projection is needed.
#ifndef CGAL_FEATURE_CURVES_LINEARITY_ACCUMULATOR_H
#define CGAL_FEATURE_CURVES_LINEARITY_ACCUMULATOR_H

#include <CGAL/Default_diagonalize_traits.h>

#include <array>
#include <cstddef>

namespace CGAL {
namespace Feature_curves {

/*!
  \ingroup PkgFeatureCurvesRef
  Accumulates points and returns the linearity (l1 - l2) / (l1 + l2) of their
  spread, where l1 >= l2 are the two largest eigenvalues of their covariance.
  Coordinates are taken relative to `origin` (pass a point near the data to
  keep precision far from the origin of the coordinates).
*/
template <class GeomTraits>
class Linearity_accumulator
{
public:
  /// Number type of the traits.
  typedef typename GeomTraits::FT FT;
  /// Point type of the traits.
  typedef typename GeomTraits::Point_3 Point_3;

  /// An empty accumulator; coordinates are taken relative to `origin`.
  explicit Linearity_accumulator(const Point_3& origin = Point_3(0, 0, 0)) : m_origin(origin) {}

  /// Adds the point `p`.
  void add(const Point_3& p)
  {
    const double d[3] = {CGAL::to_double(p.x() - m_origin.x()), CGAL::to_double(p.y() - m_origin.y()),
                         CGAL::to_double(p.z() - m_origin.z())};
    ++m_count;
    int m = 0;
    for (int a = 0; a < 3; ++a) {
      m_sum[a] += d[a];
      for (int b = a; b < 3; ++b) m_products[m++] += d[a] * d[b];
    }
  }

  /// The number of points added.
  std::size_t size() const { return m_count; }

  /// The two largest eigenvalues of the covariance, largest first, and its
  /// principal axis (the unit eigenvector of the largest).
  void principal_spread(double& l1, double& l2, std::array<double, 3>& axis) const
  {
    l1 = l2 = 0;
    axis = {0, 0, 0};
    if (m_count < 2) return;
    const double n = double(m_count), mean[3] = {m_sum[0] / n, m_sum[1] / n, m_sum[2] / n};
    std::array<double, 6> covariance;
    int m = 0;
    for (int a = 0; a < 3; ++a)
      for (int b = a; b < 3; ++b, ++m) covariance[m] = m_products[m] / n - mean[a] * mean[b];
    std::array<double, 3> values;
    std::array<double, 9> vectors;
    CGAL::Default_diagonalize_traits<double, 3>::diagonalize_selfadjoint_covariance_matrix(
      covariance, values, vectors);
    // Ascending order.
    l1 = std::max(values[2], 0.0);
    l2 = std::max(values[1], 0.0);
    axis = {vectors[6], vectors[7], vectors[8]};
  }

  /// (l1 - l2) / (l1 + l2), or 0 when the points do not spread (fewer than
  /// two distinct points, up to the rounding of their coordinates).
  FT linearity() const
  {
    double l1, l2;
    std::array<double, 3> axis;
    principal_spread(l1, l2, axis);
    if (m_count < 2) return FT(0);
    // E[x x] - mean^2 loses the digits that the coordinates (relative to the
    // origin) carry: a spread below that rounding is no spread.
    const double n = double(m_count);
    const double magnitude = (m_products[0] + m_products[3] + m_products[5]) / n;
    if (!(l1 > 1e-12 * magnitude) || !(l1 + l2 > 0)) return FT(0);
    return FT((l1 - l2) / (l1 + l2));
  }

private:
  Point_3 m_origin;
  std::size_t m_count = 0;
  double m_sum[3] = {0, 0, 0};
  double m_products[6] = {0, 0, 0, 0, 0, 0};
};

} // namespace Feature_curves
} // namespace CGAL

#endif // CGAL_FEATURE_CURVES_LINEARITY_ACCUMULATOR_H
