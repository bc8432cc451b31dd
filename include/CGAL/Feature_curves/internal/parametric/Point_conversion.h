// SPDX-License-Identifier: GPL-3.0-or-later
// The points of a kernel to and from the Eigen vectors of the parametric
// fitter.
#ifndef CGAL_FEATURE_CURVES_INTERNAL_PARAMETRIC_POINT_CONVERSION_H
#define CGAL_FEATURE_CURVES_INTERNAL_PARAMETRIC_POINT_CONVERSION_H

#include <CGAL/Feature_curves/internal/parametric/Fitting_settings.h>

#include <CGAL/number_utils.h>

namespace CGAL {
namespace Feature_curves {
namespace internal {
namespace parametric {

template <class Point_3>
V3 to_eigen(const Point_3& p)
{
  return V3(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
}

template <class GeomTraits>
typename GeomTraits::Point_3 to_point(const V3& v)
{
  return typename GeomTraits::Point_3(v.x(), v.y(), v.z());
}

} // namespace parametric
} // namespace internal
} // namespace Feature_curves
} // namespace CGAL

#endif // CGAL_FEATURE_CURVES_INTERNAL_PARAMETRIC_POINT_CONVERSION_H
