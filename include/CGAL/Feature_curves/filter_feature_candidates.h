// SPDX-License-Identifier: GPL-3.0-or-later
// Phase 2: keep the candidates whose neighbourhood lies along a line.
#ifndef CGAL_FEATURE_CURVES_FILTER_FEATURE_CANDIDATES_H
#define CGAL_FEATURE_CURVES_FILTER_FEATURE_CANDIDATES_H

#include <CGAL/Feature_curves/Candidate_set.h>
#include <CGAL/Feature_curves/Invalid_input_error.h>
#include <CGAL/Feature_curves/Oriented_ellipsoid_neighborhood.h>
#include <CGAL/Feature_curves/Principal_curvatures.h>
#include <CGAL/Feature_curves/Detection_parameters.h>
#include <CGAL/Feature_curves/compute_principal_curvatures.h>
#include <CGAL/Feature_curves/internal/Resolve_parameters.h>
#include <CGAL/Feature_curves/internal/User_input.h>
#include <CGAL/Feature_curves/resolve_detection_parameters.h>
#include <CGAL/Feature_curves/internal/Progress.h>
#include <CGAL/Feature_curves/parameters.h>

#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/for_each.h>
#include <CGAL/tags.h>

#include <functional>
#include <string>
#include <vector>

namespace CGAL {
namespace Feature_curves {
namespace internal {

struct Correlation_settings
{
  double radius = 0;          // delta
  double ratio = 0;           // c
  double threshold = 0;       // sigma_min
  double neighbor_radius = 0; // omega

  static Correlation_settings from(const Detection_parameters& p)
  {
    Correlation_settings s;
    s.radius = p.correlation_radius;
    s.ratio = p.ellipsoid_ratio;
    s.threshold = p.correlation_threshold;
    s.neighbor_radius = p.neighbor_radius;
    return s;
  }
};

// Runs `policy` on every candidate of each type; `linearity` (optional)
// receives the value measured for each candidate, 0 for other points.
template <class ConcurrencyTag, class GeomTraits, class Policy>
bool filter_candidates(const std::vector<typename GeomTraits::Point_3>& points,
                       const std::vector<Principal_curvatures<GeomTraits>>& curvatures,
                       const std::vector<Feature_type>& candidates, const Policy& policy,
                       const Correlation_settings& settings, Progress& progress,
                       std::vector<Feature_type>& features, std::vector<double>* linearity = nullptr)
{
  features.assign(points.size(), Feature_type::NONE);
  if (linearity) linearity->assign(points.size(), 0.0);
  for (Feature_type type : {Feature_type::RIDGE, Feature_type::VALLEY}) {
    std::vector<std::uint32_t> members;
    for (std::size_t i = 0; i < candidates.size(); ++i)
      if (candidates[i] == type) members.push_back(std::uint32_t(i));
    if (members.empty()) continue;
    const Candidate_set<GeomTraits> set(points, curvatures, members, settings.radius, settings.ratio,
                                        settings.threshold, settings.neighbor_radius);
    CGAL::for_each<ConcurrencyTag>(members, [&](std::uint32_t i) {
      if (!progress.advance()) return false;
      const double value = CGAL::to_double(policy.linearity(i, set));
      if (linearity) (*linearity)[i] = value;
      if (value >= settings.threshold) features[i] = type;
      return true;
    });
    if (progress.interrupted()) return false;
  }
  return true;
}

// Checks resolved parameters of phase 2 (they may come from anywhere).
inline void check_correlation_parameters(const Detection_parameters& p)
{
  check_positive_length(p.correlation_radius, "correlation_radius");
  check_positive_length(p.neighbor_radius, "neighbor_radius");
  check_ellipsoid_ratio(p.ellipsoid_ratio);
  check_correlation_threshold(p.correlation_threshold);
}

} // namespace internal

/*!
  \ingroup PkgFeatureCurvesAlgorithms
  Phase 2 with the parameters of `resolve_detection_parameters()`: keeps the
  candidates whose neighbourhood among the candidates of the same type is
  linear, in the sense of `Linearity_accumulator`: linearity at least
  `parameters.correlation_threshold`.  The neighbourhood is chosen by the
  policy.

  \tparam ConcurrencyTag `CGAL::Sequential_tag`, `CGAL::Parallel_tag` or
  `CGAL::Parallel_if_available_tag`; all give the same labels.
  \param points the input points
  \param curvatures the output of `compute_principal_curvatures()` on `points`
  \param candidates the output of `select_feature_candidates()`
  \param parameters the output of `resolve_detection_parameters()` on `points`
  \param np optional named parameters (the others are taken from `parameters`):
  \cgalNamedParamsBegin
    \fcNamedParamPointMap
    \fcNamedParamNeighborhoodPolicy
    \fcNamedParamCallbackTest
  \cgalNamedParamsEnd

  \returns the type of each point that passes, `Feature_type::NONE` for the others.
*/
template <class ConcurrencyTag = CGAL::Parallel_if_available_tag, class PointRange, class GeomTraits,
          class NP = CGAL::parameters::Default_named_parameters>
std::vector<Feature_type>
filter_feature_candidates(const PointRange& points, const std::vector<Principal_curvatures<GeomTraits>>& curvatures,
                          const std::vector<Feature_type>& candidates, const Detection_parameters& parameters,
                          const NP& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  internal::check_correlation_parameters(parameters);
  const auto input = internal::read_distinct_input<ConcurrencyTag>(points, np);
  const auto distinct_curvatures = internal::on_distinct_points(curvatures, input.input, "curvatures");
  const auto distinct_candidates = internal::on_distinct_points(candidates, input.input, "candidates");
  const auto policy = choose_parameter(get_parameter(np, internal_np::neighborhood_policy),
                                       Oriented_ellipsoid_neighborhood());
  internal::Progress progress(internal::callback_of(np));
  progress.start_step(input.points().size(), 0.0, 1.0);
  std::vector<Feature_type> features;
  if (!internal::filter_candidates<ConcurrencyTag>(input.points(), distinct_curvatures, distinct_candidates, policy,
                                                   internal::Correlation_settings::from(parameters), progress,
                                                   features))
    return {};
  return internal::on_input_points(features, input.input);
}

/*!
  \ingroup PkgFeatureCurvesAlgorithms
  Phase 2 with named parameters: \fcAsResolvedFromNamedParameters.

  \param points the input points
  \param curvatures the output of `compute_principal_curvatures()` on `points`
  \param candidates the output of `select_feature_candidates()`
  \returns as the call above.
  \param np optional named parameters:
  \cgalNamedParamsBegin
    \fcNamedParamPointMap
    \fcNamedParamNeighborhoodPolicy
    \fcNamedParamCallbackTest
    \fcNamedParamsScale
    \fcNamedParamsCorrelation
  \cgalNamedParamsEnd
*/
template <class ConcurrencyTag = CGAL::Parallel_if_available_tag, class PointRange, class GeomTraits,
          class NP = CGAL::parameters::Default_named_parameters>
std::vector<Feature_type>
filter_feature_candidates(const PointRange& points, const std::vector<Principal_curvatures<GeomTraits>>& curvatures,
                          const std::vector<Feature_type>& candidates,
                          const NP& np = CGAL::parameters::default_values())
{
  return filter_feature_candidates<ConcurrencyTag>(
    points, curvatures, candidates, internal::resolve_for_phase<ConcurrencyTag>(points, np), np);
}

} // namespace Feature_curves
} // namespace CGAL

#endif // CGAL_FEATURE_CURVES_FILTER_FEATURE_CANDIDATES_H
