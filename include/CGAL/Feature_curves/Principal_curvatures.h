// SPDX-License-Identifier: GPL-3.0-or-later
// Per-point differential quantities computed by phase 1, and the labels of the
// later phases.
#ifndef CGAL_FEATURE_CURVES_PRINCIPAL_CURVATURES_H
#define CGAL_FEATURE_CURVES_PRINCIPAL_CURVATURES_H

#include <CGAL/number_utils.h>

#include <cmath>
#include <limits>

namespace CGAL {
namespace Feature_curves {

/// \ingroup PkgFeatureCurvesRef
/// Kind of a feature point or feature curve.  A ridge is convex (positive
/// curvature for outward normals), a valley concave.
enum class Feature_type : unsigned char { NONE = 0, RIDGE = 1, VALLEY = 2 };

/// \ingroup PkgFeatureCurvesRef
/// Principal curvatures and directions at one point, as phase 1 estimates them.
///
/// Sign convention: a curvature is positive where the surface bends away from
/// `normal` (convex for outward normals: a sphere of radius r with outward
/// normals has `k_max == k_min == 1/r`).  This is the opposite of the sign of
/// `CGAL::Monge_via_jet_fitting`, whose curvatures are positive when the surface
/// bends towards the Monge normal.
///
/// `(d_max, d_min, normal)` is a direct orthonormal frame.  A point that could
/// not be fitted (degenerate neighbourhood) has `valid == false` and zero
/// curvatures; it is never a candidate.
template <class GeomTraits>
struct Principal_curvatures
{
  /// Number type of the traits.
  typedef typename GeomTraits::FT FT;
  /// Vector type of the traits.
  typedef typename GeomTraits::Vector_3 Vector_3;

  FT k_max = FT(0);   ///< larger principal curvature
  FT k_min = FT(0);   ///< smaller principal curvature
  Vector_3 d_max = Vector_3(0, 0, 0);  ///< unit principal direction of `k_max`
  Vector_3 d_min = Vector_3(0, 0, 0);  ///< unit principal direction of `k_min`
  Vector_3 normal = Vector_3(0, 0, 0); ///< unit normal, consistently oriented
  /// Whether the fit succeeded; `false` for a degenerate neighbourhood.
  bool valid = false;
  /// The spacing of the cloud around this point over the typical (median)
  /// spacing of the cloud (1 when `neighbor_radius` is given): phases 2 to 4 multiply omega and
  /// delta by it and divide the curvature thresholds by it, so that each
  /// point is treated at the scale of its own neighbourhood.
  FT local_scale = FT(1);

  /// The principal curvature of larger magnitude, the thesis' k_i.
  FT feature_curvature() const { return max_is_dominant() ? k_max : k_min; }
  /// The principal curvature of smaller magnitude.
  FT secondary_curvature() const { return max_is_dominant() ? k_min : k_max; }
  /// Direction across a ridge or valley: that of `feature_curvature()`.
  Vector_3 cross_direction() const { return max_is_dominant() ? d_max : d_min; }
  /// Direction along a ridge or valley: that of the curvature of smaller
  /// magnitude, the direction in which the surface bends least.
  Vector_3 feature_direction() const { return max_is_dominant() ? d_min : d_max; }
  /// Anisotropy |k_feature| / |k_secondary|, infinite on a cylinder; the
  /// priority of curve growing (phase 3).
  FT curvature_ratio() const
  {
    const FT big = CGAL::abs(feature_curvature()), small = CGAL::abs(secondary_curvature());
    if (small > FT(0)) return big / small;
    return big > FT(0) ? std::numeric_limits<FT>::infinity() : FT(1);
  }

private:
  bool max_is_dominant() const { return CGAL::abs(k_max) >= CGAL::abs(k_min); }
};

} // namespace Feature_curves
} // namespace CGAL

#endif // CGAL_FEATURE_CURVES_PRINCIPAL_CURVATURES_H
