// SPDX-License-Identifier: GPL-3.0-or-later
// The main entry point: the four phases in one call.
#ifndef CGAL_FEATURE_CURVES_DETECT_FEATURE_CURVES_H
#define CGAL_FEATURE_CURVES_DETECT_FEATURE_CURVES_H

#include <CGAL/Feature_curves/Feature_curve_network.h>
#include <CGAL/Feature_curves/Growing_sphere_neighborhood.h>
#include <CGAL/Feature_curves/Invalid_input_error.h>
#include <CGAL/Feature_curves/Oriented_ellipsoid_neighborhood.h>
#include <CGAL/Feature_curves/Principal_curvatures.h>
#include <CGAL/Feature_curves/chain_feature_curves.h>
#include <CGAL/Feature_curves/compute_principal_curvatures.h>
#include <CGAL/Feature_curves/filter_feature_candidates.h>
#include <CGAL/Feature_curves/grow_feature_curves.h>
#include <CGAL/Feature_curves/internal/Curvature_estimation.h>
#include <CGAL/Feature_curves/internal/Resolve_parameters.h>
#include <CGAL/Feature_curves/internal/User_input.h>
#include <CGAL/Feature_curves/parameters.h>
#include <CGAL/Feature_curves/resolve_detection_parameters.h>
#include <CGAL/Feature_curves/select_feature_candidates.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>
#include <memory>
#include <vector>

namespace CGAL {
namespace Feature_curves {
namespace internal {

class Phase_timer
{
public:
  explicit Phase_timer(double& seconds) : m_seconds(seconds), m_start(std::chrono::steady_clock::now()) {}
  ~Phase_timer()
  {
    m_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - m_start).count();
  }

private:
  double& m_seconds;
  std::chrono::steady_clock::time_point m_start;
};

// Writes per-point results to the user's maps, duplicates included.
template <class PointRange, class NP, class Tag, class Values>
void write_point_map(const PointRange& points, const NP& np, Tag tag, const Values& values,
                     const std::vector<std::uint32_t>& unique_index)
{
  if constexpr (!CGAL::parameters::is_default_parameter<NP, Tag>::value) {
    auto map = CGAL::parameters::get_parameter(np, tag);
    std::size_t i = 0;
    for (const auto& item : points) put(map, item, values[unique_index[i++]]);
  }
}

// The points that carry a type (ridge or valley): the counts of phases 1 and 2.
inline std::size_t count_typed(const std::vector<Feature_type>& labels)
{
  std::size_t count = 0;
  for (Feature_type t : labels) count += t != Feature_type::NONE;
  return count;
}

// What an interrupted detection returns: no curves, the statistics so far.
template <class GeomTraits>
Feature_curve_network<GeomTraits> interrupted_network(const Detection_statistics& stats)
{
  Feature_curve_network<GeomTraits> empty;
  empty.statistics = stats;
  empty.statistics.interrupted = true;
  return empty;
}

// The chained curves of phase 4 moved into `result`, with the counts of
// phase 4 (the counts of the other phases are already in `result`).
template <class GeomTraits>
void take_chained_curves(Feature_curve_network<GeomTraits>& curves, Feature_curve_network<GeomTraits>& result)
{
  result.polylines = std::move(curves.polylines);
  result.types = std::move(curves.types);
  result.junctions = std::move(curves.junctions);
  result.statistics.gaps_bridged = curves.statistics.gaps_bridged;
  result.statistics.t_junctions = curves.statistics.t_junctions;
  result.statistics.short_curves_removed = curves.statistics.short_curves_removed;
}

// The per-point results of phases 1 and 2 written to the output maps of
// `np` that the user gave, duplicates of a point included.
template <class PointRange, class NP, class Curvatures>
void write_point_maps(const PointRange& points, const NP& np, const std::vector<std::uint32_t>& unique_index,
                      const Curvatures& curvatures, const std::vector<Feature_type>& candidates,
                      const std::vector<Feature_type>& features)
{
  write_point_map(points, np, internal_np::principal_curvatures_map, curvatures, unique_index);
  write_point_map(points, np, internal_np::candidate_map, candidates, unique_index);
  write_point_map(points, np, internal_np::feature_point_map, features, unique_index);
}

} // namespace internal

/*!
  \ingroup PkgFeatureCurvesAlgorithms
  Detects the ridge and valley curves of a point cloud, in the four phases of
  Hmíra's thesis (after Pang & Pang 2011):
  1. jet fitting at each point (`compute_principal_curvatures()`) and candidates
     by thresholds on the dominant curvature (`select_feature_candidates()`);
  2. the linearity test on each candidate's neighbourhood (`filter_feature_candidates()`);
  3. polylines grown along the feature direction (`grow_feature_curves()`);
  4. gaps bridged, corners and T-junctions joined (`chain_feature_curves()`).

  Every length defaults to a multiple of omega = `neighbor_radius_factor` times
  the average spacing, and the curvature thresholds to multiples of 1 / omega
  (on noisy clouds, where k and omega grow, the thresholds fall as
  (k / 24)^(-1/4) only), so that the defaults follow the scale of the data.

  \tparam ConcurrencyTag `CGAL::Sequential_tag`, `CGAL::Parallel_tag` or
  `CGAL::Parallel_if_available_tag`; both give the same curves.
  \tparam PointRange a range whose items `point_map` maps to points: a
  `std::vector<Point_3>`, a vector of point-normal pairs with maps, a `CGAL::Point_set_3`.

  \param points the input points
  \param np \fcBothKindsOfNamedParameters:
  \cgalNamedParamsBegin
    \fcNamedParamsPhaseOne
    \fcNamedParamsOmegaAndThresholds
    \fcNamedParamNeighborhoodPolicy
    \fcNamedParamsCorrelation
    \fcNamedParamsChaining
    \cgalParamNBegin{callback}
      \cgalParamDescription{told the advancement, in [0, 1]; returning `false` stops the run: the
        result is then empty with `statistics.interrupted` set, and no property map is written
        (under `CGAL::Parallel_tag` it is called from a worker thread)}
      \cgalParamType{`std::function<bool(double)>`}
      \cgalParamDefault{none: no progress reported}
    \cgalParamNEnd
    \fcParamNBegin{principal_curvatures_map}
      \cgalParamDescription{output: receives the principal curvatures and directions of each item}
      \cgalParamType{a model of `WritablePropertyMap` whose key type is the value type of
        `PointRange` (an item of `points`), not its index, and whose value type is
        `Principal_curvatures<GeomTraits>`}
      \cgalParamDefault{none: not written}
    \cgalParamNEnd
    \fcParamNBegin{candidate_map}
      \cgalParamDescription{output: receives the type of each item after phase 1
        (`Feature_type::NONE` when it is no candidate)}
      \cgalParamType{a model of `WritablePropertyMap` whose key type is the value type of
        `PointRange` (an item of `points`), not its index, and whose value type is `Feature_type`}
      \cgalParamDefault{none: not written}
    \cgalParamNEnd
    \fcParamNBegin{feature_point_map}
      \cgalParamDescription{output: receives the type of each item after phase 2
        (`Feature_type::NONE` when it is no feature point)}
      \cgalParamType{a model of `WritablePropertyMap` whose key type is the value type of
        `PointRange` (an item of `points`), not its index, and whose value type is `Feature_type`}
      \cgalParamDefault{none: not written}
    \cgalParamNEnd
  \cgalNamedParamsEnd

  \returns the curve network, a `Feature_curve_network<GeomTraits>` where
  `GeomTraits` is the type of `geom_traits`: by default the kernel of the
  points of `point_map` (`CGAL::Kernel_traits<Point_3>::Kernel`), such as
  `CGAL::Exact_predicates_inexact_constructions_kernel` for its `Point_3`.  A
  flat or featureless cloud gives no curves.
  \throws Invalid_input_error on empty input, fewer distinct points than the
  fit needs, non-finite coordinates or normals, and parameters out of range.
*/
#ifdef DOXYGEN_RUNNING
// The declaration as documented, which the manual's page quotes between
// these markers: the return type named as the reference explains it.
// [Signature]
template <class ConcurrencyTag = CGAL::Parallel_if_available_tag, class PointRange,
          class NP = CGAL::parameters::Default_named_parameters>
Feature_curve_network<GeomTraits>
detect_feature_curves(const PointRange& points, const NP& np = CGAL::parameters::default_values());
// [Signature]
#else
template <class ConcurrencyTag = CGAL::Parallel_if_available_tag, class PointRange,
          class NP = CGAL::parameters::Default_named_parameters>
Feature_curve_network<typename internal::Input_traits<PointRange, NP>::Geom_traits>
detect_feature_curves(const PointRange& points, const NP& np = CGAL::parameters::default_values())
{
  typedef typename internal::Input_traits<PointRange, NP>::Geom_traits GT;
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;

  Feature_curve_network<GT> result;
  Detection_statistics& stats = result.statistics;
  Detection_parameters& parameters = stats.parameters;
  bool adaptive = true;
  internal::resolve_fit(np, parameters, adaptive);
  const auto policy = choose_parameter(get_parameter(np, internal_np::neighborhood_policy),
                                       Oriented_ellipsoid_neighborhood());
  const auto input = internal::read_distinct_input<ConcurrencyTag>(points, np);
  const std::vector<typename GT::Point_3>& pts = input.points();
  internal::check_enough_points(pts.size(), parameters.degree_fitting);
  stats.input_points = input.input.input_size();
  stats.distinct_points = pts.size();

  internal::Progress progress(internal::callback_of(np));
  auto interrupted = [&]() { return internal::interrupted_network<GT>(stats); };

  // Phase 1: neighbours, spacing, noise, jets, orientation, candidates.
  std::vector<Principal_curvatures<GT>> curvatures;
  std::vector<Feature_type> candidates;
  {
    internal::Phase_timer timer(stats.phase_seconds[0]);
    if (!internal::estimate_curvatures<ConcurrencyTag>(
          pts, adaptive, input.normals(), progress, 0.0, 0.9, parameters,
          [&](Detection_parameters& p) { internal::resolve_lengths(np, p); }, curvatures,
          internal::estimation_models_of(np)))
      return interrupted();
    candidates = select_feature_candidates<ConcurrencyTag>(curvatures, parameters);
    stats.candidates = internal::count_typed(candidates);
  }

  // Phase 2: linearity of the candidates' neighbourhoods.
  std::vector<Feature_type> features;
  {
    internal::Phase_timer timer(stats.phase_seconds[1]);
    progress.start_step(stats.candidates, 0.9, 0.97);
    if (!internal::filter_candidates<ConcurrencyTag>(pts, curvatures, candidates, policy,
                                                     internal::Correlation_settings::from(parameters), progress,
                                                     features))
      return interrupted();
    stats.feature_points = internal::count_typed(features);
  }

  // Phase 3: growing.
  Feature_curve_network<GT> curves;
  {
    internal::Phase_timer timer(stats.phase_seconds[2]);
    curves = internal::grow_curves<ConcurrencyTag>(pts, curvatures, features, parameters.neighbor_radius);
    stats.grown_polylines = curves.polylines.size();
  }
  if (!progress.report(0.98)) return interrupted();

  // Phase 4: chaining.
  {
    internal::Phase_timer timer(stats.phase_seconds[3]);
    internal::chain_on_surface<ConcurrencyTag>(pts, candidates, parameters, curves);
  }
  if (!progress.report(1.0)) return interrupted();

  internal::take_chained_curves(curves, result);
  internal::write_point_maps(points, np, input.input.unique_index, curvatures, candidates, features);
  return result;
}
#endif // DOXYGEN_RUNNING

} // namespace Feature_curves
} // namespace CGAL

#endif // CGAL_FEATURE_CURVES_DETECT_FEATURE_CURVES_H
