// Phase 4: the junction-aware chainer.
#ifndef CGAL_FEATURE_CURVES_CHAIN_FEATURE_CURVES_H
#define CGAL_FEATURE_CURVES_CHAIN_FEATURE_CURVES_H

#include <CGAL/Kernel/global_functions.h>
#include <CGAL/Feature_curves/Feature_curve_network.h>
#include <CGAL/Feature_curves/Invalid_input_error.h>
#include <CGAL/Feature_curves/internal/Default_parameters.h>
#include <CGAL/Feature_curves/internal/Input_points.h>
#include <CGAL/Feature_curves/internal/Point_grid.h>
#include <CGAL/Feature_curves/parameters.h>
#include <CGAL/Feature_curves/internal/chaining/End_geometry.h>
#include <CGAL/Feature_curves/internal/chaining/End_index.h>
#include <CGAL/Feature_curves/internal/chaining/Join_ends.h>
#include <CGAL/Feature_curves/internal/chaining/Merge_and_prune.h>
#include <CGAL/Feature_curves/internal/chaining/Polylines.h>
#include <CGAL/Feature_curves/internal/chaining/T_junctions.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <map>
#include <numeric>
#include <set>
#include <tuple>
#include <vector>

namespace CGAL {
namespace Feature_curves {
namespace internal {

struct Chaining_settings
{
  double maximum_gap = 0;       // longest gap bridged
  double cone_cosine = 0;       // cosine of the cone half-angle xi
  bool join_t_junctions = true;
  double minimum_length = 0;    // isolated curves shorter than this are dropped

  template <class NP>
  static Chaining_settings from(const NP& np, double omega)
  {
    Chaining_settings s;
    s.maximum_gap = length_parameter(np, internal_np::maximum_gap_length,
                                     Default_parameters::maximum_gap_factor * omega, "maximum_gap_length");
    const double xi = parameter_value(np, internal_np::gap_cone_angle, Default_parameters::gap_cone_angle_degrees);
    if (!(xi > 0 && xi < 90)) throw Invalid_input_error("gap_cone_angle must be in (0, 90) degrees");
    s.cone_cosine = std::cos(xi * 3.14159265358979323846 / 180.0);
    s.join_t_junctions = parameter_value(np, internal_np::join_t_junctions, true);
    s.minimum_length = parameter_value(np, internal_np::minimum_curve_length,
                                       Default_parameters::minimum_curve_length_factor * omega);
    if (!(s.minimum_length >= 0) || !std::isfinite(s.minimum_length))
      throw Invalid_input_error("minimum_curve_length must be a non-negative finite length");
    return s;
  }
};

// Joins the polylines of phase 3 into a curve graph, in the steps of
// internal/chaining/ (Chaining_rules.h holds the rules they share):
//  1. ends that face each other, or whose rays meet, within the maximum gap
//     and inside each other's cone are clustered; a cluster's ends all move to
//     one junction point, the point nearest to all their rays (two facing
//     ends: a bridged gap; three or more: a corner) (Join_ends.h);
//  2. (optional) every end still free that points, inside its cone, at the
//     inside of a curve of its own type within the gap is joined to it there,
//     and that curve is split, so that the junction is an end of all three
//     (T_junctions.h, Split_curves.h);
//  3. two curves of one type that end at the same point and nothing else
//     ends there become one; a curve whose ends meet is closed;
//  4. curves shorter than the minimum length that touch no other are dropped
//     (Merge_and_prune.h);
//  5. with the point cloud at hand, junctions off the surface move back onto
//     it: chaining::keep_junctions_on_surface() (Junctions_on_surface.h), which
//     the caller runs on the result.
template <class GeomTraits>
class Curve_chainer
{
public:
  explicit Curve_chainer(const Chaining_settings& settings) : m_settings(settings) {}

  void run(Feature_curve_network<GeomTraits>& network)
  {
    const chaining::End_geometry<GeomTraits> geometry(m_settings.maximum_gap, m_settings.cone_cosine);
    Detection_statistics& stats = network.statistics;
    chaining::keep_curves_if(network, [&](std::size_t c) { return network.polylines[c].size() >= 2; });
    stats.gaps_bridged = chaining::End_joiner<GeomTraits>(network, geometry).run();
    stats.t_junctions = m_settings.join_t_junctions ? chaining::T_joiner<GeomTraits>(network, geometry).run() : 0;
    chaining::Curve_merger<GeomTraits>(network).run();
    stats.short_curves_removed = chaining::remove_short_isolated(network, m_settings.minimum_length);
    network.junctions = chaining::End_index<GeomTraits>(network.polylines).junctions();
  }

private:
  Chaining_settings m_settings;
};

} // namespace internal

/*!
  \ingroup PkgFeatureCurvesAlgorithms
  Phase 4: joins the polylines of `grow_feature_curves()` into a curve graph.
  Two ends that face each other across a gap are bridged; three or more ends
  whose rays meet (a corner where creases meet) are moved to one junction
  point, the least-squares meeting point of their rays; with
  `join_t_junctions`, an end that points at the inside of another curve of its
  type is joined to it, and that curve is split there.  In the result, curves
  that meet share the identical point as an end point, and a closed curve has
  `front() == back()`.  An end joins only what lies within `maximum_gap_length`
  and inside its cone of half-angle `gap_cone_angle` around its tangent.

  \param curves the polylines to chain, modified in place
  \param np named parameters:
  \cgalNamedParamsBegin
    \cgalParamNBegin{neighbor_radius} \cgalParamDescription{omega, the unit of the defaults below;
      needed unless both `maximum_gap_length` and `minimum_curve_length` are given} \cgalParamNEnd
    \cgalParamNBegin{maximum_gap_length} \cgalParamDefault{4 omega} \cgalParamNEnd
    \cgalParamNBegin{gap_cone_angle} \cgalParamDescription{xi, degrees, in (0, 90)} \cgalParamDefault{30} \cgalParamNEnd
    \cgalParamNBegin{join_t_junctions} \cgalParamDefault{true} \cgalParamNEnd
    \cgalParamNBegin{minimum_curve_length}
      \cgalParamDescription{curves shorter than this that touch no other curve are dropped}
      \cgalParamDefault{3 omega}
    \cgalParamNEnd
  \cgalNamedParamsEnd
  \throws Invalid_input_error when a length is missing or out of range.
*/
template <class GeomTraits, class NP = CGAL::parameters::Default_named_parameters>
void chain_feature_curves(Feature_curve_network<GeomTraits>& curves,
                          const NP& np = CGAL::parameters::default_values())
{
  if (curves.types.size() != curves.polylines.size())
    throw Invalid_input_error("chain_feature_curves: one type per polyline is needed");
  double omega = 0;
  const bool needs_omega = !internal::parameter_given(np, internal_np::maximum_gap_length) ||
                           !internal::parameter_given(np, internal_np::minimum_curve_length);
  if (needs_omega) {
    if (!internal::parameter_given(np, CGAL::internal_np::neighbor_radius))
      throw Invalid_input_error("chain_feature_curves needs neighbor_radius, or both maximum_gap_length "
                                "and minimum_curve_length");
    omega = internal::neighbor_radius(np, 0.0);
  }
  for (const auto& polyline : curves.polylines)
    for (const auto& p : polyline)
      if (!internal::is_finite_point(p)) throw Invalid_input_error("a polyline has a non-finite vertex");
  internal::Curve_chainer<GeomTraits>(internal::Chaining_settings::from(np, omega)).run(curves);
}

} // namespace Feature_curves
} // namespace CGAL

#endif // CGAL_FEATURE_CURVES_CHAIN_FEATURE_CURVES_H
