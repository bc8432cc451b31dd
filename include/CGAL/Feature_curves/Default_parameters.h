// SPDX-License-Identifier: GPL-3.0-or-later
// The default of every parameter of the detection, in one place.
#ifndef CGAL_FEATURE_CURVES_DEFAULT_PARAMETERS_H
#define CGAL_FEATURE_CURVES_DEFAULT_PARAMETERS_H

#include <cstddef>

namespace CGAL {
namespace Feature_curves {

/*!
  \ingroup PkgFeatureCurvesRef
  The defaults of the named parameters of `detect_feature_curves()`, of its
  phases and of `fit_parametric_curves()`.  Lengths are multiples of the neighbour radius omega, itself a
  multiple of the average spacing s, and curvatures multiples of 1 / omega, so
  that a call without parameters behaves the same whatever the unit of the
  data.  `resolve_detection_parameters()` turns them into numbers for one
  cloud, and `Detection_statistics::parameters` reports the numbers a run used.
*/
struct Default_parameters
{
  /// \name Phase 1: the jet fits
  /// @{

  /// k, the points of each fit (the point itself included), on a clean cloud.
  static constexpr std::size_t number_of_neighbors = 24;
  /// Degree of the fitted jet.
  static constexpr std::size_t degree_fitting = 2;
  /// Degree of the Monge form read from the jet.
  static constexpr std::size_t degree_monge = 2;
  /// Noise, in average spacings, up to which the default k suffices; above it
  /// k grows in proportion to the noise (the curvature noise of a quadric fit
  /// then stays below that of a clean cloud with the default k).
  static constexpr double noise_for_default_neighbors = 0.1;
  /// The largest k that the noise can raise the default to.
  static constexpr std::size_t maximum_adaptive_neighbors = 256;
  /// kappa: omega = kappa * s * sqrt(k / 24) (the radius of the fits grows as
  /// the square root of their number of points on a surface).
  static constexpr double neighbor_radius_factor = 2.5;
  /// Ridge threshold, times (k / 24)^`threshold_growth_exponent` / omega.
  static constexpr double ridge_threshold_factor = 0.5;
  /// Valley threshold, times (k / 24)^`threshold_growth_exponent` / omega.
  static constexpr double valley_threshold_factor = -0.5;
  /// omega grows as (k / 24)^(1/2), so the thresholds fall as (k / 24)^(-1/4):
  /// more slowly than the fitted curvature of a crease, which a larger fit
  /// rounds off.
  static constexpr double threshold_growth_exponent = 0.25;
  /// @}

  /// \name Phase 2: the linearity test
  /// @{

  /// delta = 3 omega: the ellipsoid is then longer than the band of candidates
  /// along a crease is wide.
  static constexpr double correlation_radius_factor = 3.0;
  /// c = 0.5: a band of candidates measures about 0.9 in the ellipsoid, while a
  /// patch of candidates clipped by it measures (1 - c^2) / (1 + c^2) = 0.6.
  static constexpr double ellipsoid_ratio = 0.5;
  /// sigma_min, between the two values above.
  static constexpr double correlation_threshold = 0.75;
  /// @}

  /// \name Phase 4: the chainer
  /// @{

  /// xi, the half-angle in degrees of the cone in which an end looks for another.
  static constexpr double gap_cone_angle = 30.0;
  /// Longest gap bridged, in omega: curves stop short of corners, where no
  /// direction dominates, by up to that much.
  static constexpr double maximum_gap_factor = 4.0;
  /// Whether ends are joined to the inside of other curves.
  static constexpr bool join_t_junctions = true;
  /// Shortest isolated curve kept, in omega.
  static constexpr double minimum_curve_length_factor = 3.0;
  /// @}

  /// \name fit_parametric_curves()
  /// @{

  /// The largest distance, both ways, between a fitted segment and its piece
  /// of polyline, in average spacings: the accuracy of the vertices of
  /// `detect_feature_curves()`.  It must exceed about three times the noise
  /// of the vertices, or the fit follows the noise with B-splines.
  static constexpr double fitting_tolerance = 2.0;
  /// The turn, in degrees, above which a polyline is split at a corner.
  static constexpr double corner_angle = 45.0;
  /// The most control points of a fitted B-spline.
  static constexpr int maximum_control_points = 50;
  /// The arc length before and after a vertex over which its turn is
  /// measured, in average spacings (or three times the median edge of the
  /// polyline, if longer).
  static constexpr double corner_window = 4.0;
  /// @}
};

} // namespace Feature_curves
} // namespace CGAL

#endif // CGAL_FEATURE_CURVES_DEFAULT_PARAMETERS_H
