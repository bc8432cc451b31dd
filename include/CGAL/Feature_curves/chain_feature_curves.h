// SPDX-License-Identifier: GPL-3.0-or-later
// Phase 4: the junction-aware chainer.
#ifndef CGAL_FEATURE_CURVES_CHAIN_FEATURE_CURVES_H
#define CGAL_FEATURE_CURVES_CHAIN_FEATURE_CURVES_H

#include <CGAL/Kernel/global_functions.h>
#include <CGAL/Feature_curves/Feature_curve_network.h>
#include <CGAL/Feature_curves/Invalid_input_error.h>
#include <CGAL/Feature_curves/Detection_parameters.h>
#include <CGAL/Feature_curves/internal/Parallel_blocks.h>
#include <CGAL/Feature_curves/internal/Resolve_parameters.h>
#include <CGAL/Feature_curves/internal/User_input.h>
#include <CGAL/Feature_curves/resolve_detection_parameters.h>
#include <CGAL/Feature_curves/parameters.h>
#include <CGAL/Feature_curves/internal/chaining/End_geometry.h>
#include <CGAL/Feature_curves/internal/chaining/End_index.h>
#include <CGAL/Feature_curves/internal/chaining/Join_ends.h>
#include <CGAL/Feature_curves/internal/chaining/Junctions_on_surface.h>
#include <CGAL/Feature_curves/internal/chaining/Merge_and_prune.h>
#include <CGAL/Feature_curves/internal/chaining/Polylines.h>
#include <CGAL/Feature_curves/internal/chaining/T_junctions.h>

#include <cmath>
#include <utility>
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

  static Chaining_settings from(const Detection_parameters& p)
  {
    Chaining_settings s;
    s.maximum_gap = p.maximum_gap_length;
    s.cone_cosine = std::cos(p.gap_cone_angle * 3.14159265358979323846 / 180.0);
    s.join_t_junctions = p.join_t_junctions;
    s.minimum_length = p.minimum_curve_length;
    return s;
  }
};

// Checks resolved parameters of phase 4 (they may come from anywhere).
inline void check_chaining_parameters(const Detection_parameters& p)
{
  check_positive_length(p.maximum_gap_length, "maximum_gap_length");
  check_gap_cone_angle(p.gap_cone_angle);
  check_minimum_curve_length(p.minimum_curve_length);
}

template <class GeomTraits>
void check_chainable(const Feature_curve_network<GeomTraits>& curves)
{
  if (curves.types.size() != curves.polylines.size())
    throw Invalid_input_error("chain_feature_curves: one type per polyline is needed");
  for (const auto& polyline : curves.polylines)
    for (const auto& p : polyline)
      if (!is_finite_point(p)) throw Invalid_input_error("a polyline has a non-finite vertex");
}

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
//     it (Junctions_on_surface.h): chain_on_surface() below runs it on the
//     result.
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

// Phase 4 as detect_feature_curves() runs it, on the distinct points: the
// chainer, while the grid of the candidates is built, then the junctions put
// back on the surface.
template <class ConcurrencyTag, class GeomTraits>
void chain_on_surface(const std::vector<typename GeomTraits::Point_3>& points,
                      const std::vector<Feature_type>& candidates, const Detection_parameters& p,
                      Feature_curve_network<GeomTraits>& curves)
{
  chaining::Candidate_grid<GeomTraits> surface;
  run_together<ConcurrencyTag>(
    [&] { Curve_chainer<GeomTraits>(Chaining_settings::from(p)).run(curves); },
    [&] { surface.template build<ConcurrencyTag>(points, candidates, p.neighbor_radius); });
  chaining::keep_junctions_on_surface(points, surface, p.neighbor_radius, curves);
}

} // namespace internal

/*!
  \ingroup PkgFeatureCurvesAlgorithms
  Phase 4 on polylines alone: joins the polylines of `grow_feature_curves()`
  into a curve graph, as the call with the points below does, but for its last
  step (junctions put back on the surface), which needs the cloud.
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
    \cgalParamNBegin{neighbor_radius}
      \cgalParamDescription{omega, the unit of the defaults below; needed unless both
        `maximum_gap_length` and `minimum_curve_length` are given}
      \cgalParamType{`double`, a positive finite length}
      \cgalParamDefault{none: it cannot be measured without the points}
    \cgalParamNEnd
    \fcNamedParamsChaining
  \cgalNamedParamsEnd
  \throws Invalid_input_error when a length is missing or out of range.
*/
template <class GeomTraits, class NP = CGAL::parameters::Default_named_parameters>
void chain_feature_curves(Feature_curve_network<GeomTraits>& curves,
                          const NP& np = CGAL::parameters::default_values())
{
  internal::check_chainable(curves);
  Detection_parameters p;
  const bool needs_omega = !internal::parameter_given(np, internal_np::maximum_gap_length) ||
                           !internal::parameter_given(np, internal_np::minimum_curve_length);
  if (needs_omega) {
    if (!internal::parameter_given(np, CGAL::internal_np::neighbor_radius))
      throw Invalid_input_error("chain_feature_curves needs neighbor_radius, or both maximum_gap_length "
                                "and minimum_curve_length");
    p.neighbor_radius = internal::resolve_neighbor_radius(np, 0.0, 0);
  }
  internal::resolve_chaining(np, p);
  internal::Curve_chainer<GeomTraits>(internal::Chaining_settings::from(p)).run(curves);
}


/*!
  \ingroup PkgFeatureCurvesAlgorithms
  Phase 4 with the parameters of `resolve_detection_parameters()`: joins the
  polylines of `grow_feature_curves()` into a curve graph, as
  `detect_feature_curves()` does, in these steps:
  1. ends that face each other across a gap are bridged; three or more ends
     whose rays meet (a corner where creases meet) move to one junction, the
     least-squares meeting point of their rays;
  2. with `parameters.join_t_junctions`, an end that points at the inside of
     another curve of its type is joined to it, and that curve is split there;
  3. two curves of one type that meet at a point where nothing else ends
     become one, and a curve whose ends meet is closed;
  4. curves shorter than `parameters.minimum_curve_length` that touch no other are dropped;
  5. a junction that lies farther than omega from every candidate point (rays
     of nearly parallel ends can meet in the air) moves onto the nearest
     candidate, in every curve that ends there.
  An end joins only what lies within `parameters.maximum_gap_length` and
  inside its cone of half-angle `parameters.gap_cone_angle` around its tangent.

  \tparam ConcurrencyTag `CGAL::Sequential_tag`, `CGAL::Parallel_tag` or
  `CGAL::Parallel_if_available_tag`; all give the same curves.
  \param points the input points
  \param candidates the output of `select_feature_candidates()` on `points`
  (the candidates of both types hold the surface of step 5)
  \param curves the output of `grow_feature_curves()`; taken by value, so that
  a caller that no longer needs it can move it in
  \param parameters the output of `resolve_detection_parameters()` on `points`
  \param np optional named parameters (the others are taken from `parameters`):
  \cgalNamedParamsBegin
    \fcNamedParamPointMap
  \cgalNamedParamsEnd
  \returns the curve graph: curves that meet share the identical point as an
  end point, and a closed curve has `front() == back()`; its
  `statistics.parameters` is `parameters`.
*/
template <class ConcurrencyTag = CGAL::Parallel_if_available_tag, class PointRange, class GeomTraits,
          class NP = CGAL::parameters::Default_named_parameters>
Feature_curve_network<GeomTraits>
chain_feature_curves(const PointRange& points, const std::vector<Feature_type>& candidates,
                     Feature_curve_network<GeomTraits> curves, const Detection_parameters& parameters,
                     const NP& np = CGAL::parameters::default_values())
{
  internal::check_chainable(curves);
  internal::check_chaining_parameters(parameters);
  internal::check_positive_length(parameters.neighbor_radius, "neighbor_radius");
  const auto input = internal::read_distinct_input<ConcurrencyTag>(points, np);
  const auto distinct_candidates = internal::on_distinct_points(candidates, input.input, "candidates");
  internal::chain_on_surface<ConcurrencyTag>(input.points(), distinct_candidates, parameters, curves);
  curves.statistics.parameters = parameters;
  return curves;
}

/*!
  \ingroup PkgFeatureCurvesAlgorithms
  Phase 4 with named parameters: \fcAsResolvedFromNamedParameters.

  \param points the input points
  \param candidates the output of `select_feature_candidates()` on `points`
  \param curves the output of `grow_feature_curves()`
  \param np optional named parameters:
  \cgalNamedParamsBegin
    \fcNamedParamPointMap
    \fcNamedParamsScale
    \fcNamedParamsChaining
  \cgalNamedParamsEnd
  \returns as the call above.
*/
template <class ConcurrencyTag = CGAL::Parallel_if_available_tag, class PointRange, class GeomTraits,
          class NP = CGAL::parameters::Default_named_parameters>
Feature_curve_network<GeomTraits>
chain_feature_curves(const PointRange& points, const std::vector<Feature_type>& candidates,
                     Feature_curve_network<GeomTraits> curves, const NP& np = CGAL::parameters::default_values())
{
  return chain_feature_curves<ConcurrencyTag>(points, candidates, std::move(curves),
                                              internal::resolve_for_phase<ConcurrencyTag>(points, np), np);
}

} // namespace Feature_curves
} // namespace CGAL

#endif // CGAL_FEATURE_CURVES_CHAIN_FEATURE_CURVES_H
