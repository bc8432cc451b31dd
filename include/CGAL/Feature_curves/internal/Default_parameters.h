// The defaults of every parameter, in one place.  Lengths are multiples of the
// neighbour radius omega, itself a multiple of the average spacing, so that a
// call without parameters behaves the same whatever the unit of the data.
#ifndef CGAL_FEATURE_CURVES_INTERNAL_DEFAULT_PARAMETERS_H
#define CGAL_FEATURE_CURVES_INTERNAL_DEFAULT_PARAMETERS_H

#include <CGAL/Feature_curves/Invalid_input_error.h>
#include <CGAL/Feature_curves/internal/Parameter_value.h>
#include <CGAL/Feature_curves/parameters.h>

#include <cmath>
#include <string>

namespace CGAL {
namespace Feature_curves {
namespace internal {

struct Default_parameters
{
  // omega = kappa * average spacing (the thesis' kappa).
  static constexpr double neighbor_radius_factor = 2.5;
  // Curvature thresholds, as multiples of 1 / omega, times (k / 24) to the
  // power threshold_growth_exponent when the fits have k > 24 neighbours.
  // omega grows as the square root of k / 24, so on noisy clouds the
  // thresholds fall only as its fourth root, more slowly than the fitted
  // crease curvature (tuned once on the whole accuracy suite: without the
  // growth, T-sphere F1 at 0.6% noise 0.63, with it 0.88).
  static constexpr double ridge_threshold_factor = 0.5;
  static constexpr double valley_threshold_factor = -0.5;
  static constexpr double threshold_growth_exponent = 0.25;
  // Phase 2: delta = 3 omega and c = 0.5, so that the ellipsoid is wider than
  // the band of candidates along a crease (a band then measures about 0.9)
  // while a patch of candidates clipped by it measures (1 - c^2) / (1 + c^2)
  // = 0.6; sigma_min lies between.  (The thesis' delta = 1.5 omega is for its
  // omega, the radius of the fit, which is larger than this package's.)
  static constexpr double correlation_radius_factor = 3.0;
  static constexpr double ellipsoid_ratio = 0.5;
  static constexpr double correlation_threshold = 0.75;
  // Phase 4.
  static constexpr double gap_cone_angle_degrees = 30.0;
  // Curves stop short of corners, where no direction is dominant: the gap
  // reaches 4 omega.
  static constexpr double maximum_gap_factor = 4.0;
  static constexpr double minimum_curve_length_factor = 3.0;
};

inline double check_positive_length(double value, const char* name)
{
  if (!(value > 0) || !std::isfinite(value))
    throw Invalid_input_error(std::string(name) + " must be a positive finite length");
  return value;
}

// A parameter from `np` if given (then checked), `fallback` otherwise.
template <class NP, class Tag>
double length_parameter(const NP& np, Tag tag, double fallback, const char* name)
{
  if (!parameter_given(np, tag)) return fallback;
  return check_positive_length(parameter_value(np, tag, fallback), name);
}

// omega: the named parameter `neighbor_radius`, else kappa * spacing, grown
// with the radius of the fits when noise raised their number of neighbours
// above the default (the band of candidates widens with that radius).
template <class NP>
double neighbor_radius(const NP& np, double average_spacing, double neighbors_ratio = 1.0)
{
  if (parameter_given(np, CGAL::internal_np::neighbor_radius))
    return check_positive_length(parameter_value(np, CGAL::internal_np::neighbor_radius, 1.0), "neighbor_radius");
  const double kappa = parameter_value(np, internal_np::neighbor_radius_factor,
                                       Default_parameters::neighbor_radius_factor);
  if (!(kappa > 0) || !std::isfinite(kappa))
    throw Invalid_input_error("neighbor_radius_factor must be positive and finite");
  if (!(average_spacing > 0))
    throw Invalid_input_error("the points have no spacing (all coincide): pass neighbor_radius");
  return kappa * average_spacing * std::sqrt(std::max(1.0, neighbors_ratio));
}

// ---------------------------------------------------------------------------
// fit_parametric_curves(): the defaults of its named parameters, and the
// window of its corners.  Lengths are in average spacings s.
struct Fitting_defaults
{
  // The largest distance, both ways, between a fitted segment and its piece
  // of polyline: the accuracy of the vertices of detect_feature_curves()
  // (within 2 s of the crease).  It must exceed about three times the noise
  // of the vertices, or the fit follows the noise with B-splines.
  static constexpr double fitting_tolerance = 2.0;
  // The turn, in degrees, above which a polyline is split at a corner.
  static constexpr double corner_angle = 45.0;
  // The most control points of a fitted B-spline.
  static constexpr int maximum_control_points = 50;
  // The arc length before and after a vertex over which its turn is
  // measured (or three times the median edge of the polyline, if longer).
  static constexpr double corner_window = 4.0;
};
// ---------------------------------------------------------------------------

} // namespace internal
} // namespace Feature_curves
} // namespace CGAL

#endif // CGAL_FEATURE_CURVES_INTERNAL_DEFAULT_PARAMETERS_H
