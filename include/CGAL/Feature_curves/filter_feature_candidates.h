// Phase 2: keep the candidates whose neighbourhood lies along a line.
#ifndef CGAL_FEATURE_CURVES_FILTER_FEATURE_CANDIDATES_H
#define CGAL_FEATURE_CURVES_FILTER_FEATURE_CANDIDATES_H

#include <CGAL/Feature_curves/Candidate_set.h>
#include <CGAL/Feature_curves/Invalid_input_error.h>
#include <CGAL/Feature_curves/Oriented_ellipsoid_neighborhood.h>
#include <CGAL/Feature_curves/Principal_curvatures.h>
#include <CGAL/Feature_curves/compute_principal_curvatures.h>
#include <CGAL/Feature_curves/internal/Default_parameters.h>
#include <CGAL/Feature_curves/internal/Input_points.h>
#include <CGAL/Feature_curves/internal/Neighbor_graph.h>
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
  double radius = 0;     // delta
  double ratio = 0;      // c
  double threshold = 0;  // sigma_min
  double neighbor_radius = 0; // omega

  template <class NP>
  static Correlation_settings from(const NP& np, double omega)
  {
    Correlation_settings s;
    s.neighbor_radius = omega;
    s.radius = length_parameter(np, internal_np::correlation_radius,
                                Default_parameters::correlation_radius_factor * omega, "correlation_radius");
    s.ratio = parameter_value(np, internal_np::ellipsoid_ratio, Default_parameters::ellipsoid_ratio);
    if (!(s.ratio > 0 && s.ratio <= 1)) throw Invalid_input_error("ellipsoid_ratio must be in (0, 1]");
    s.threshold = parameter_value(np, internal_np::correlation_threshold, Default_parameters::correlation_threshold);
    if (!(s.threshold >= 0 && s.threshold <= 1))
      throw Invalid_input_error("correlation_threshold must be in [0, 1]");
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

template <class GeomTraits, class PointRange, class PointMap>
std::vector<typename GeomTraits::Point_3> copy_points(const PointRange& range, PointMap point_map)
{
  std::vector<typename GeomTraits::Point_3> points;
  for (const auto& item : range) {
    points.push_back(get(point_map, item));
    if (!is_finite_point(points.back()))
      throw Invalid_input_error("input point " + std::to_string(points.size() - 1) +
                                " has a non-finite coordinate (NaN or infinity)");
  }
  if (points.empty()) throw Invalid_input_error("the input point range is empty");
  return points;
}

template <class Curvatures, class Labels>
void check_sizes(std::size_t n, const Curvatures& curvatures, const Labels& labels)
{
  if (curvatures.size() != n || labels.size() != n)
    throw Invalid_input_error("points, curvatures and labels must have the same size (" +
                              std::to_string(n) + ", " + std::to_string(curvatures.size()) + ", " +
                              std::to_string(labels.size()) + ")");
}

} // namespace internal

/*!
  \ingroup PkgFeatureCurvesAlgorithms
  Phase 2: keeps the candidates whose neighbourhood among the candidates of the
  same type is linear, in the sense of `Linearity_accumulator`: linearity at
  least `correlation_threshold`.  The neighbourhood is chosen by the policy.

  \tparam ConcurrencyTag `CGAL::Sequential_tag` or `CGAL::Parallel_tag`.
  \param points the input points
  \param curvatures the output of `compute_principal_curvatures()` on `points`
  \param candidates the output of `select_feature_candidates()`
  \param np optional named parameters:
  \cgalNamedParamsBegin
    \cgalParamNBegin{point_map} \cgalParamDefault{`CGAL::Identity_property_map`} \cgalParamNEnd
    \cgalParamNBegin{neighborhood_policy}
      \cgalParamDescription{a model of `CorrelationNeighborhood`}
      \cgalParamDefault{`Oriented_ellipsoid_neighborhood()`}
    \cgalParamNEnd
    \cgalParamNBegin{neighbor_radius}
      \cgalParamDescription{omega} \cgalParamDefault{`neighbor_radius_factor` (2.5) times the average spacing}
    \cgalParamNEnd
    \cgalParamNBegin{correlation_radius} \cgalParamDescription{delta} \cgalParamDefault{3 omega} \cgalParamNEnd
    \cgalParamNBegin{ellipsoid_ratio} \cgalParamDescription{c, in (0, 1]} \cgalParamDefault{0.5} \cgalParamNEnd
    \cgalParamNBegin{correlation_threshold} \cgalParamDescription{sigma_min, in [0, 1]} \cgalParamDefault{0.75} \cgalParamNEnd
    \cgalParamNBegin{callback} \cgalParamDescription{progress; `false` stops and returns an empty vector} \cgalParamNEnd
  \cgalNamedParamsEnd

  \returns the type of each point that passes, `Feature_type::NONE` for the others.
*/
template <class ConcurrencyTag = CGAL::Parallel_if_available_tag, class PointRange, class GeomTraits,
          class NP = CGAL::parameters::Default_named_parameters>
std::vector<Feature_type>
filter_feature_candidates(const PointRange& points,
                          const std::vector<Principal_curvatures<GeomTraits>>& curvatures,
                          const std::vector<Feature_type>& candidates,
                          const NP& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  typedef Point_set_processing_3_np_helper<PointRange, NP> Helper;
  const auto pts = internal::copy_points<GeomTraits>(points, Helper::get_const_point_map(points, np));
  internal::check_sizes(pts.size(), curvatures, candidates);
  const double omega = internal::standalone_neighbor_radius<GeomTraits>(pts, np);
  const auto settings = internal::Correlation_settings::from(np, omega);
  const auto policy = choose_parameter(get_parameter(np, internal_np::neighborhood_policy),
                                       Oriented_ellipsoid_neighborhood());
  internal::Progress progress(
    choose_parameter(get_parameter(np, CGAL::internal_np::callback), std::function<bool(double)>()));
  progress.start_step(pts.size(), 0.0, 1.0);
  std::vector<Feature_type> features;
  if (!internal::filter_candidates<ConcurrencyTag>(pts, curvatures, candidates, policy, settings,
                                                   progress, features))
    return {};
  return features;
}

} // namespace Feature_curves
} // namespace CGAL

#endif // CGAL_FEATURE_CURVES_FILTER_FEATURE_CANDIDATES_H
