// SPDX-License-Identifier: GPL-3.0-or-later
// Named parameters of the Feature_curves package.
//
// CGAL 5.5.1 generates the chainable members of `CGAL::Named_function_parameters`
// from a fixed list, which a package outside CGAL must not edit.  The lookup
// (`get_parameter`) works with any tag type, though, so this header declares the
// package's own tags and one free function per tag, each returning a
// `CGAL::Named_function_parameters` (CGAL's own members chain after it), plus
// `combine()` to concatenate packs, as CGAL 5.6's `parameters::combine` does.
#ifndef CGAL_FEATURE_CURVES_PARAMETERS_H
#define CGAL_FEATURE_CURVES_PARAMETERS_H

#include <CGAL/Named_function_parameters.h>

namespace CGAL {
namespace Feature_curves {

/// \cond SKIP_IN_MANUAL
namespace internal_np {
enum number_of_neighbors_t { number_of_neighbors };
enum neighbor_radius_factor_t { neighbor_radius_factor };
enum ridge_threshold_t { ridge_threshold };
enum valley_threshold_t { valley_threshold };
enum correlation_threshold_t { correlation_threshold };
enum correlation_radius_t { correlation_radius };
enum ellipsoid_ratio_t { ellipsoid_ratio };
enum neighborhood_policy_t { neighborhood_policy };
enum neighbor_search_t { neighbor_search };
enum jet_fitter_t { jet_fitter };
enum gap_cone_angle_t { gap_cone_angle };
enum maximum_gap_length_t { maximum_gap_length };
enum join_t_junctions_t { join_t_junctions };
enum minimum_curve_length_t { minimum_curve_length };
enum principal_curvatures_map_t { principal_curvatures_map };
enum candidate_map_t { candidate_map };
enum feature_point_map_t { feature_point_map };
enum fitting_tolerance_t { fitting_tolerance };
enum corner_angle_t { corner_angle };
enum maximum_control_points_t { maximum_control_points };
} // namespace internal_np
/// \endcond

namespace parameters {

using CGAL::parameters::choose_parameter;
using CGAL::parameters::get_parameter;
using CGAL::parameters::is_default_parameter;

#define CGAL_FEATURE_CURVES_NAMED_PARAMETER(NAME)                              \
  template <typename T>                                                       \
  CGAL::Named_function_parameters<T, internal_np::NAME##_t> NAME(const T& v)  \
  {                                                                           \
    return CGAL::Named_function_parameters<T, internal_np::NAME##_t>(v);      \
  }

/// \addtogroup PkgFeatureCurvesNamedParameters
/// @{

/** Number `k` of nearest neighbours of each point, the point itself included,
    used by the jet fit of phase 1. */
CGAL_FEATURE_CURVES_NAMED_PARAMETER(number_of_neighbors)
/** Factor kappa of the default `neighbor_radius` (omega = kappa * average spacing). */
CGAL_FEATURE_CURVES_NAMED_PARAMETER(neighbor_radius_factor)
/** Curvature above which a point is a ridge candidate (the thesis' `upper_bound`). */
CGAL_FEATURE_CURVES_NAMED_PARAMETER(ridge_threshold)
/** Curvature below which a point is a valley candidate (the thesis' `lower_bound`), negative. */
CGAL_FEATURE_CURVES_NAMED_PARAMETER(valley_threshold)
/** Minimum linearity sigma_min of a candidate's neighbourhood (phase 2). */
CGAL_FEATURE_CURVES_NAMED_PARAMETER(correlation_threshold)
/** Size delta of the neighbourhood of phase 2. */
CGAL_FEATURE_CURVES_NAMED_PARAMETER(correlation_radius)
/** Ratio c of the short to the long axes of the ellipsoid neighbourhood. */
CGAL_FEATURE_CURVES_NAMED_PARAMETER(ellipsoid_ratio)
/** Model of `CorrelationNeighborhood` used by phase 2. */
CGAL_FEATURE_CURVES_NAMED_PARAMETER(neighborhood_policy)
/** Model of `NeighborSearch` that finds the nearest neighbours of phase 1. */
CGAL_FEATURE_CURVES_NAMED_PARAMETER(neighbor_search)
/** Model of `JetFitter` that fits the jets of phase 1. */
CGAL_FEATURE_CURVES_NAMED_PARAMETER(jet_fitter)
/** Half-angle xi, in degrees, of the cone in which phase 4 looks for the end it joins. */
CGAL_FEATURE_CURVES_NAMED_PARAMETER(gap_cone_angle)
/** Longest gap that phase 4 bridges. */
CGAL_FEATURE_CURVES_NAMED_PARAMETER(maximum_gap_length)
/** Whether phase 4 joins curve ends to the inside of other curves (T-junctions). */
CGAL_FEATURE_CURVES_NAMED_PARAMETER(join_t_junctions)
/** Curves shorter than this that end nowhere are dropped as noise. */
CGAL_FEATURE_CURVES_NAMED_PARAMETER(minimum_curve_length)
/** Output: property map receiving the `Principal_curvatures` of each point.
    Its key is the item of the point range, not its index: on a
    `std::vector<Point_3>`, pass a range of indices with `point_map` (the
    example `feature_curves_point_maps.cpp`). */
CGAL_FEATURE_CURVES_NAMED_PARAMETER(principal_curvatures_map)
/** Output: property map receiving the `Feature_type` of each point after phase 1.
    Its key is the item of the point range, as for `principal_curvatures_map`. */
CGAL_FEATURE_CURVES_NAMED_PARAMETER(candidate_map)
/** Output: property map receiving the `Feature_type` of each point after phase 2.
    Its key is the item of the point range, as for `principal_curvatures_map`. */
CGAL_FEATURE_CURVES_NAMED_PARAMETER(feature_point_map)
/** `fit_parametric_curves()`: the largest distance, both ways, between a fitted
    segment and its piece of polyline, in average spacings. */
CGAL_FEATURE_CURVES_NAMED_PARAMETER(fitting_tolerance)
/** `fit_parametric_curves()`: the turn, in degrees, above which a polyline is split at a corner. */
CGAL_FEATURE_CURVES_NAMED_PARAMETER(corner_angle)
/** `fit_parametric_curves()`: the most control points a fitted B-spline may get. */
CGAL_FEATURE_CURVES_NAMED_PARAMETER(maximum_control_points)
/// @}

#undef CGAL_FEATURE_CURVES_NAMED_PARAMETER

/// \cond SKIP_IN_MANUAL
namespace internal {

// Rebuilds the pack `np` (innermost parameter first) on top of `base`.
template <typename Base>
const Base& append(const Base& base, const CGAL::parameters::Default_named_parameters&)
{
  return base;
}

template <typename Base, typename T, typename Tag>
CGAL::Named_function_parameters<T, Tag, Base>
append(const Base& base, const CGAL::Named_function_parameters<T, Tag, CGAL::internal_np::No_property>& np)
{
  return CGAL::Named_function_parameters<T, Tag, Base>(np.v, base);
}

template <typename Base, typename T, typename Tag, typename Inner>
auto append(const Base& base, const CGAL::Named_function_parameters<T, Tag, Inner>& np)
{
  auto inner = append(base, static_cast<const Inner&>(np));
  return CGAL::Named_function_parameters<T, Tag, decltype(inner)>(np.v, inner);
}

} // namespace internal
/// \endcond

/// \cond SKIP_IN_MANUAL
template <typename NP>
const NP& combine(const NP& np)
{
  return np;
}
/// \endcond

/*!
  \ingroup PkgFeatureCurvesNamedParameters
  Concatenates named-parameter packs, CGAL's and this package's, into one
  pack, as CGAL 5.6's `CGAL::parameters::combine()` does:
  `combine(CGAL::parameters::point_map(pm), ridge_threshold(2.0), join_t_junctions(false))`.
  It is needed because two of the package's parameters cannot be chained with
  `.`: CGAL 5.5's `Named_function_parameters` has a member for each of CGAL's
  parameters only, so `ridge_threshold(2.0).point_map(pm)` compiles but
  `ridge_threshold(2.0).join_t_junctions(false)` does not.

  \param np1, np2, rest packs of named parameters, each one parameter or a
  chain of them.
  \returns one pack holding every parameter of the packs.
*/
template <typename NP1, typename NP2, typename... Rest>
auto combine(const NP1& np1, const NP2& np2, const Rest&... rest)
{
  return combine(internal::append(np1, np2), rest...);
}

} // namespace parameters
} // namespace Feature_curves
} // namespace CGAL

#endif // CGAL_FEATURE_CURVES_PARAMETERS_H
