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
#include <CGAL/Feature_curves/internal/Default_parameters.h>
#include <CGAL/Feature_curves/internal/Parallel_blocks.h>
#include <CGAL/Feature_curves/internal/Point_grid.h>
#include <CGAL/Feature_curves/parameters.h>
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

// The defaults are multiples of 1 / omega, times (k / 24)^(1/4) when the
// fits have k > 24 neighbours (see Default_parameters).
template <class NP>
void curvature_thresholds(const NP& np, double omega, std::size_t number_of_neighbors, double& ridge,
                          double& valley)
{
  const double growth =
    std::pow(std::max(1.0, neighbors_ratio(number_of_neighbors)), Default_parameters::threshold_growth_exponent);
  ridge =
    parameter_value(np, internal_np::ridge_threshold, Default_parameters::ridge_threshold_factor * growth / omega);
  valley =
    parameter_value(np, internal_np::valley_threshold, Default_parameters::valley_threshold_factor * growth / omega);
  if (!(ridge > 0)) throw Invalid_input_error("ridge_threshold must be positive (+infinity: no ridges)");
  if (!(valley < 0)) throw Invalid_input_error("valley_threshold must be negative (-infinity: no valleys)");
}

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

// The candidate points and a grid of them, of cell `radius`: what
// keep_junctions_on_surface() searches.  It does not depend on the curves,
// so that it can be built while the chainer runs.
template <class GT>
struct Candidate_grid
{
  std::vector<std::uint32_t> members;
  std::unique_ptr<const Point_grid<GT>> grid;

  template <class ConcurrencyTag>
  void build(const std::vector<typename GT::Point_3>& points, const std::vector<Feature_type>& candidates,
             double radius)
  {
    for (std::uint32_t i = 0; i < candidates.size(); ++i)
      if (candidates[i] != Feature_type::NONE) members.push_back(i);
    if (!members.empty()) grid = std::make_unique<const Point_grid<GT>>(points, members, radius, ConcurrencyTag());
  }
};

// Puts back on the surface the junctions that the chainer placed farther than
// `radius` from every candidate point: rays of nearly parallel or bending ends
// can meet in the air, and no corner lies where the cloud has no crease.  Such
// a junction moves to its nearest candidate, in every curve that shares it.
template <class GT>
std::size_t keep_junctions_on_surface(const std::vector<typename GT::Point_3>& points,
                                      const Candidate_grid<GT>& candidates, double radius,
                                      Feature_curve_network<GT>& curves)
{
  typedef typename GT::Point_3 Point_3;
  const std::vector<std::uint32_t>& members = candidates.members;
  if (members.empty() || curves.junctions.empty()) return 0;
  const Point_grid<GT>& grid = *candidates.grid;
  std::size_t moved = 0;
  for (Point_3& junction : curves.junctions) {
    bool near = false;
    grid.for_each_in_ball(junction, radius, [&](std::size_t) { near = true; });
    if (near) continue;
    double best = HUGE_VAL;
    std::uint32_t nearest = members.front();
    for (std::uint32_t i : members) {
      const double d = CGAL::to_double(CGAL::squared_distance(points[i], junction));
      if (d < best) best = d, nearest = i;
    }
    const Point_3 old = junction;
    junction = points[nearest];
    for (auto& polyline : curves.polylines) {
      if (polyline.front() == old) polyline.front() = junction;
      if (polyline.back() == old) polyline.back() = junction;
    }
    ++moved;
  }
  return moved;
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
  \param np optional named parameters (CGAL's and `CGAL::Feature_curves::parameters`,
  joined with `parameters::combine()`):
  \cgalNamedParamsBegin
    \cgalParamNBegin{point_map} \cgalParamDefault{`CGAL::Identity_property_map`} \cgalParamNEnd
    \cgalParamNBegin{normal_map}
      \cgalParamDescription{normals fixing the orientation (ridge = convex for them), and
        keeping each fit on its side of a thin wall (neighbours whose normal points more than
        120 degrees away are left out).  Without them, the fitted normals are oriented along
        a minimum spanning tree, the highest point's normal towards +z (outward on closed
        surfaces).}
    \cgalParamNEnd
    \cgalParamNBegin{geom_traits} \cgalParamDefault{the kernel of the point type} \cgalParamNEnd
    \cgalParamNBegin{number_of_neighbors} \cgalParamDescription{k of the jet fit} \cgalParamDefault{24} \cgalParamNEnd
    \cgalParamNBegin{degree_fitting} \cgalParamDefault{2} \cgalParamNEnd
    \cgalParamNBegin{degree_monge} \cgalParamDefault{2} \cgalParamNEnd
    \cgalParamNBegin{neighbor_radius} \cgalParamDescription{omega} \cgalParamDefault{kappa times the average spacing} \cgalParamNEnd
    \cgalParamNBegin{neighbor_radius_factor} \cgalParamDescription{kappa} \cgalParamDefault{2.5} \cgalParamNEnd
    \cgalParamNBegin{ridge_threshold} \cgalParamDescription{upper_bound, > 0} \cgalParamDefault{0.5 / omega, times (k / 24)^(1/4) when k > 24} \cgalParamNEnd
    \cgalParamNBegin{valley_threshold} \cgalParamDescription{lower_bound, < 0} \cgalParamDefault{-0.5 / omega, times (k / 24)^(1/4) when k > 24} \cgalParamNEnd
    \cgalParamNBegin{neighborhood_policy} \cgalParamDefault{`Oriented_ellipsoid_neighborhood()`} \cgalParamNEnd
    \cgalParamNBegin{correlation_threshold} \cgalParamDescription{sigma_min} \cgalParamDefault{0.75} \cgalParamNEnd
    \cgalParamNBegin{correlation_radius} \cgalParamDescription{delta} \cgalParamDefault{3 omega} \cgalParamNEnd
    \cgalParamNBegin{ellipsoid_ratio} \cgalParamDescription{c} \cgalParamDefault{0.5} \cgalParamNEnd
    \cgalParamNBegin{gap_cone_angle} \cgalParamDescription{xi, degrees} \cgalParamDefault{30} \cgalParamNEnd
    \cgalParamNBegin{maximum_gap_length} \cgalParamDefault{4 omega} \cgalParamNEnd
    \cgalParamNBegin{join_t_junctions} \cgalParamDefault{true} \cgalParamNEnd
    \cgalParamNBegin{minimum_curve_length} \cgalParamDefault{3 omega} \cgalParamNEnd
    \cgalParamNBegin{callback}
      \cgalParamDescription{`std::function<bool(double)>`, told the advancement in [0, 1];
        returning `false` stops the run: the result is then empty with
        `statistics.interrupted` set, and no property map is written.}
    \cgalParamNEnd
    \cgalParamNBegin{principal_curvatures_map} \cgalParamDescription{output, value `Principal_curvatures`} \cgalParamNEnd
    \cgalParamNBegin{candidate_map} \cgalParamDescription{output, value `Feature_type` after phase 1} \cgalParamNEnd
    \cgalParamNBegin{feature_point_map} \cgalParamDescription{output, value `Feature_type` after phase 2} \cgalParamNEnd
  \cgalNamedParamsEnd

  \returns the curve network; a flat or featureless cloud gives no curves.
  \throws Invalid_input_error on empty input, fewer distinct points than the
  fit needs, non-finite coordinates or normals, and parameters out of range.
*/
template <class ConcurrencyTag = CGAL::Parallel_if_available_tag, class PointRange,
          class NP = CGAL::parameters::Default_named_parameters>
Feature_curve_network<typename internal::Input_traits<PointRange, NP>::Geom_traits>
detect_feature_curves(const PointRange& points, const NP& np = CGAL::parameters::default_values())
{
  typedef internal::Input_traits<PointRange, NP> Traits;
  typedef typename Traits::Geom_traits GT;
  typedef typename Traits::Helper Helper;
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;

  Feature_curve_network<GT> result;
  Detection_statistics& stats = result.statistics;
  const internal::Fit_settings fit = internal::Fit_settings::from(np);
  const auto policy = choose_parameter(get_parameter(np, internal_np::neighborhood_policy),
                                       Oriented_ellipsoid_neighborhood());
  const auto input = internal::read_input_points<GT, ConcurrencyTag>(points, Helper::get_const_point_map(points, np));
  const std::vector<typename GT::Point_3>& pts = input.unique_points;
  internal::check_enough_points<GT>(pts.size(), fit);
  stats.input_points = input.input_size();
  stats.distinct_points = pts.size();

  std::vector<typename GT::Vector_3> reference;
  if constexpr (Traits::has_normals) {
    if (internal::range_has_normals(points))
      reference = internal::read_reference_normals<GT>(points, Helper::get_normal_map(points, np), input);
  }
  internal::Progress progress(
    choose_parameter(get_parameter(np, CGAL::internal_np::callback), std::function<bool(double)>()));
  auto interrupted = [&]() {
    Feature_curve_network<GT> empty;
    empty.statistics = stats;
    empty.statistics.interrupted = true;
    return empty;
  };

  // Phase 1: neighbours, spacing, noise, jets, orientation, candidates.
  std::vector<Principal_curvatures<GT>> curvatures;
  std::vector<Feature_type> candidates;
  internal::Correlation_settings correlation;
  internal::Chaining_settings chaining;
  {
    internal::Phase_timer timer(stats.phase_seconds[0]);
    internal::Curvature_estimate<GT> estimate;
    if (!internal::estimate_curvatures<ConcurrencyTag>(pts, fit, reference.empty() ? nullptr : &reference,
                                                        progress, 0.0, 0.9, estimate))
      return interrupted();
    stats.average_spacing = estimate.average_spacing;
    stats.noise = estimate.noise;
    stats.number_of_neighbors = estimate.number_of_neighbors;
    const double omega = internal::pipeline_neighbor_radius(np, estimate);
    stats.neighbor_radius = omega;
    internal::curvature_thresholds(np, omega, estimate.number_of_neighbors, stats.ridge_threshold,
                                   stats.valley_threshold);
    correlation = internal::Correlation_settings::from(np, omega);
    chaining = internal::Chaining_settings::from(np, omega);
    curvatures = std::move(estimate.curvatures);
    candidates = select_feature_candidates<ConcurrencyTag>(curvatures, stats.ridge_threshold, stats.valley_threshold);
    for (Feature_type t : candidates) stats.candidates += t != Feature_type::NONE;
  }

  // Phase 2: linearity of the candidates' neighbourhoods.
  std::vector<Feature_type> features;
  {
    internal::Phase_timer timer(stats.phase_seconds[1]);
    progress.start_step(stats.candidates, 0.9, 0.97);
    if (!internal::filter_candidates<ConcurrencyTag>(pts, curvatures, candidates, policy, correlation,
                                                     progress, features))
      return interrupted();
    for (Feature_type t : features) stats.feature_points += t != Feature_type::NONE;
  }

  // Phase 3: growing.
  Feature_curve_network<GT> curves;
  {
    internal::Phase_timer timer(stats.phase_seconds[2]);
    curves = internal::grow_curves<ConcurrencyTag>(pts, curvatures, features, stats.neighbor_radius);
    stats.grown_polylines = curves.polylines.size();
  }
  if (!progress.report(0.98)) return interrupted();

  // Phase 4: chaining.
  {
    internal::Phase_timer timer(stats.phase_seconds[3]);
    internal::Candidate_grid<GT> surface;
    internal::run_together<ConcurrencyTag>(
      [&] { internal::Curve_chainer<GT>(chaining).run(curves); },
      [&] { surface.template build<ConcurrencyTag>(pts, candidates, stats.neighbor_radius); });
    internal::keep_junctions_on_surface(pts, surface, stats.neighbor_radius, curves);
  }
  if (!progress.report(1.0)) return interrupted();

  result.polylines = std::move(curves.polylines);
  result.types = std::move(curves.types);
  result.junctions = std::move(curves.junctions);
  stats.gaps_bridged = curves.statistics.gaps_bridged;
  stats.t_junctions = curves.statistics.t_junctions;
  stats.short_curves_removed = curves.statistics.short_curves_removed;

  internal::write_point_map(points, np, internal_np::principal_curvatures_map, curvatures, input.unique_index);
  internal::write_point_map(points, np, internal_np::candidate_map, candidates, input.unique_index);
  internal::write_point_map(points, np, internal_np::feature_point_map, features, input.unique_index);
  return result;
}

} // namespace Feature_curves
} // namespace CGAL

#endif // CGAL_FEATURE_CURVES_DETECT_FEATURE_CURVES_H
