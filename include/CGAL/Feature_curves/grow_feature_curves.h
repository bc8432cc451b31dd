// SPDX-License-Identifier: GPL-3.0-or-later
// Phase 3: polylines grown through the feature points.
#ifndef CGAL_FEATURE_CURVES_GROW_FEATURE_CURVES_H
#define CGAL_FEATURE_CURVES_GROW_FEATURE_CURVES_H

#include <CGAL/Feature_curves/Feature_curve_network.h>
#include <CGAL/Feature_curves/Invalid_input_error.h>
#include <CGAL/Feature_curves/Principal_curvatures.h>
#include <CGAL/Feature_curves/Detection_parameters.h>
#include <CGAL/Feature_curves/internal/User_input.h>
#include <CGAL/Feature_curves/resolve_detection_parameters.h>
#include <CGAL/Feature_curves/internal/Crease_locator.h>
#include <CGAL/Feature_curves/internal/Parallel_blocks.h>
#include <CGAL/Feature_curves/internal/Point_grid.h>
#include <CGAL/Feature_curves/parameters.h>
#include <CGAL/for_each.h>
#include <CGAL/tags.h>

#include <CGAL/boost/graph/named_params_helper.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace CGAL {
namespace Feature_curves {
namespace internal {

// Grows the polylines of one feature type, seed after seed in order of
// decreasing curvature ratio (the thesis' heap).  From a seed, the curve steps
// along the feature direction (the direction of least curvature, along the
// ridge) in both senses.  Each step goes omega ahead, takes the centroid of the
// feature points there whose direction agrees with the curve's, and follows
// their mean direction.  Points near each vertex are marked with the time of
// the step; a curve goes on while the points ahead are unmarked or were marked
// in its last steps, so it stops where the feature points end or where an
// earlier curve (or its own start, on a closed curve) already passed.
template <class GeomTraits>
class Curve_grower
{
public:
  typedef typename GeomTraits::Point_3 Point_3;
  typedef typename GeomTraits::Vector_3 Vector_3;

  // Feature directions within this angle of the curve's count as the same line.
  static constexpr double alignment_cosine = 0.8191520442889918; // cos 35 degrees
  // A curve stops rather than turn by more than this in one step.
  static constexpr double turn_cosine = 0.7071067811865476;      // cos 45 degrees

  // `neighbor_radius`: omega at the average spacing.
  Curve_grower(const std::vector<Point_3>& points,
               const std::vector<Principal_curvatures<GeomTraits>>& curvatures,
               const std::vector<Feature_type>& features, double neighbor_radius)
    : m_points(points), m_curvatures(curvatures), m_features(features), m_default_radius(neighbor_radius),
      m_stamp(points.size(), 0)
  {}

  // The polylines of `type` into `out`, and the omega of each of their
  // vertices into `radii`.
  void grow(Feature_type type, Feature_curve_network<GeomTraits>& out, std::vector<std::vector<double>>& radii)
  {
    std::vector<std::uint32_t> members;
    for (std::size_t i = 0; i < m_features.size(); ++i)
      if (m_features[i] == type) members.push_back(std::uint32_t(i));
    if (members.empty()) return;
    double largest = 0;
    for (std::uint32_t i : members) largest = std::max(largest, omega_of(i));
    const Point_grid<GeomTraits> grid(m_points, members, largest);
    m_grid = &grid;

    // The heap of the thesis, as one sort: same order, no updates needed.
    std::sort(members.begin(), members.end(), [&](std::uint32_t a, std::uint32_t b) {
      const double ra = CGAL::to_double(m_curvatures[a].curvature_ratio());
      const double rb = CGAL::to_double(m_curvatures[b].curvature_ratio());
      if (ra != rb) return ra > rb;
      const double ka = std::abs(CGAL::to_double(m_curvatures[a].feature_curvature()));
      const double kb = std::abs(CGAL::to_double(m_curvatures[b].feature_curvature()));
      return ka != kb ? ka > kb : a < b;
    });

    for (std::uint32_t seed : members) {
      if (m_stamp[seed] != 0) continue;
      std::vector<double> vertex_radii;
      std::vector<Point_3> polyline = grow_from(seed, vertex_radii);
      // A seed that grows by less than two steps is a stray feature point
      // beside a curve already grown, not a curve.
      if (polyline.size() >= 3) {
        out.polylines.push_back(std::move(polyline));
        out.types.push_back(type);
        radii.push_back(std::move(vertex_radii));
      }
    }
    m_grid = nullptr;
  }

private:
  Vector_3 direction(std::uint32_t i) const { return m_curvatures[i].feature_direction(); }
  double omega_of(std::uint32_t i) const
  {
    return m_default_radius * CGAL::to_double(m_curvatures[i].local_scale);
  }

  // Mean position and sign-aligned mean direction of the feature points within
  // omega of `center` whose direction is within the alignment angle of `axis`.
  struct Local_line
  {
    Vector_3 position_sum = Vector_3(0, 0, 0), direction_sum = Vector_3(0, 0, 0);
    double radius_sum = 0;           // of the omegas of the aligned points
    std::size_t count = 0, open = 0; // aligned points; those not passed by an earlier curve
    double radius() const { return radius_sum / double(count); }
  };

  Local_line local_line(const Point_3& center, const Vector_3& axis, double radius, std::size_t recent = 0) const
  {
    Local_line line;
    m_grid->for_each_in_ball(center, radius, [&](std::size_t j) {
      const Vector_3 t = direction(std::uint32_t(j));
      const double c = CGAL::to_double(t * axis);
      if (std::abs(c) < alignment_cosine) return;
      line.position_sum = line.position_sum + (m_points[j] - center);
      line.direction_sum = line.direction_sum + (c < 0 ? -t : t);
      line.radius_sum += omega_of(std::uint32_t(j));
      ++line.count;
      if (m_stamp[j] == 0 || m_stamp[j] >= recent) ++line.open;
    });
    return line;
  }

  // Marks the points that a curve vertex at `center` with direction `axis`
  // accounts for (aligned points within omega, any point within omega / 2)
  // with the time of this step.
  void mark(const Point_3& center, const Vector_3& axis, double radius)
  {
    ++m_clock;
    const double half2 = 0.25 * radius * radius;
    m_grid->for_each_in_ball(center, radius, [&](std::size_t j) {
      if (m_stamp[j] != 0) return;
      if (std::abs(CGAL::to_double(direction(std::uint32_t(j)) * axis)) >= alignment_cosine ||
          CGAL::to_double((m_points[j] - center).squared_length()) <= half2)
        m_stamp[j] = m_clock;
    });
  }

  static Vector_3 normalized(const Vector_3& v)
  {
    const double l = std::sqrt(CGAL::to_double(v.squared_length()));
    return l > 0 ? v / l : v;
  }

  // The polyline grown from `seed`, and the omega of each vertex: the seed's,
  // then at each step the mean omega of the aligned points found ahead.
  std::vector<Point_3> grow_from(std::uint32_t seed, std::vector<double>& radii)
  {
    const Vector_3 t = direction(seed);
    const double radius = omega_of(seed);
    // Start on the centre line of the band of feature points: move the seed
    // across the feature, not along it.
    const Local_line around = local_line(m_points[seed], t, radius);
    Point_3 start = m_points[seed];
    if (around.count > 0) {
      const Vector_3 offset = around.position_sum / double(around.count);
      start = start + (offset - (offset * t) * t);
    }
    mark(start, t, radius);
    if (m_stamp[seed] == 0) m_stamp[seed] = m_clock;

    std::vector<double> backward_radii, forward_radii;
    std::vector<Point_3> backward = march(start, -t, radius, backward_radii),
                         forward = march(start, t, radius, forward_radii);
    std::vector<Point_3> polyline(backward.rbegin(), backward.rend());
    radii.assign(backward_radii.rbegin(), backward_radii.rend());
    polyline.push_back(start);
    radii.push_back(radius);
    polyline.insert(polyline.end(), forward.begin(), forward.end());
    radii.insert(radii.end(), forward_radii.begin(), forward_radii.end());
    return polyline;
  }

  std::vector<Point_3> march(Point_3 current, Vector_3 heading, double radius, std::vector<double>& radii)
  {
    std::vector<Point_3> vertices;
    const std::size_t start_clock = m_clock + 1;
    // Each step advances by at least omega / 4 over points marked at most two
    // steps before, so the march ends; this bound only guards the loop.
    for (std::size_t step = 0; step < m_points.size(); ++step) {
      const Point_3 probe = current + radius * heading;
      const std::size_t recent = std::max(start_clock, m_clock > 2 ? m_clock - 2 : std::size_t(1));
      const Local_line ahead = local_line(probe, heading, radius, recent);
      if (ahead.open == 0) break;
      const Point_3 next = probe + ahead.position_sum / double(ahead.count);
      const Vector_3 chord = next - current;
      if (CGAL::to_double(chord * heading) < 0.25 * radius) break;
      const Vector_3 new_heading = normalized(normalized(ahead.direction_sum) + normalized(chord));
      if (CGAL::to_double(new_heading * heading) < turn_cosine) break;
      radius = ahead.radius();
      mark(next, new_heading, radius);
      vertices.push_back(next);
      radii.push_back(radius);
      current = next;
      heading = new_heading;
    }
    return vertices;
  }

  const std::vector<Point_3>& m_points;
  const std::vector<Principal_curvatures<GeomTraits>>& m_curvatures;
  const std::vector<Feature_type>& m_features;
  double m_default_radius;
  std::vector<std::size_t> m_stamp; // 0: not yet passed by a curve
  std::size_t m_clock = 0;
  const Point_grid<GeomTraits>* m_grid = nullptr;
};

// The vertices `vertices` ((curve, vertex) pairs) of the grown curves
// `original` placed on the crest by `locator`, written to `placed` (a copy of
// `original`): each with the curve's direction at the vertex and its omega
// (`radii`, one per vertex).  Vertices are placed independently of each
// other, in parallel with Parallel_tag.
template <class ConcurrencyTag, class GeomTraits, class Vertices>
void place_on_crests(const Crease_locator<GeomTraits>& locator,
                     const std::vector<std::vector<typename GeomTraits::Point_3>>& original,
                     const std::vector<Feature_type>& types, const std::vector<std::vector<double>>& radii,
                     const Vertices& vertices, std::vector<std::vector<typename GeomTraits::Point_3>>& placed)
{
  typedef typename GeomTraits::Vector_3 Vector_3;
  CGAL::for_each<ConcurrencyTag>(vertices, [&](const std::pair<std::uint32_t, std::uint32_t>& v) {
    const auto& line = original[v.first];
    const std::size_t i = v.second;
    const std::size_t before = i > 0 ? i - 1 : i, after = i + 1 < line.size() ? i + 1 : i;
    Vector_3 tangent = line[after] - line[before];
    const double l = std::sqrt(CGAL::to_double(tangent.squared_length()));
    if (l > 0) placed[v.first][i] = locator.locate(line[i], tangent / l, types[v.first], radii[v.first][i]);
    return true;
  });
}

// The largest omega of the vertices of the grown curves: the cell of the
// crest locator's grid.
inline double largest_radius(const std::vector<std::vector<double>>& radii)
{
  double largest = 0;
  for (const auto& line : radii)
    for (double r : line) largest = std::max(largest, r);
  return largest;
}

// Places every vertex of the grown curves on the crest of the surface (see
// Crease_locator), with the omega of each vertex (`radii`).
template <class ConcurrencyTag, class GeomTraits>
void locate_on_crests(const std::vector<typename GeomTraits::Point_3>& points,
                      const std::vector<Principal_curvatures<GeomTraits>>& curvatures,
                      const std::vector<std::vector<double>>& radii, Feature_curve_network<GeomTraits>& network)
{
  const double largest = largest_radius(radii);
  if (!(largest > 0)) return;
  const Crease_locator<GeomTraits> locator(points, curvatures, largest, ConcurrencyTag());
  const auto original = network.polylines;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> vertices; // (curve, vertex)
  for (std::size_t c = 0; c < original.size(); ++c)
    for (std::size_t i = 0; i < original[c].size(); ++i) vertices.emplace_back(std::uint32_t(c), std::uint32_t(i));
  place_on_crests<ConcurrencyTag>(locator, original, network.types, radii, vertices, network.polylines);
}

// The polylines grown through the feature points, before their vertices are
// placed on the crests, and the omega of each vertex into `radii`: the
// points given need be only the feature points (in the order of the
// distinct points of the cloud).  Omega is `neighbor_radius` times each
// point's `Principal_curvatures::local_scale`.
template <class ConcurrencyTag = CGAL::Sequential_tag, class GeomTraits>
Feature_curve_network<GeomTraits>
grow_polylines(const std::vector<typename GeomTraits::Point_3>& points,
               const std::vector<Principal_curvatures<GeomTraits>>& curvatures,
               const std::vector<Feature_type>& features, double neighbor_radius,
               std::vector<std::vector<double>>& radii)
{
  // A point is a ridge or a valley point, never both, so the two kinds grow
  // apart (at once with Parallel_tag), each with its own marks; ridges are
  // listed first either way.
  Feature_curve_network<GeomTraits> network, valleys;
  std::vector<std::vector<double>> valley_radii;
  radii.clear();
  auto grow = [&](Feature_type type, Feature_curve_network<GeomTraits>& out, std::vector<std::vector<double>>& r) {
    Curve_grower<GeomTraits>(points, curvatures, features, neighbor_radius).grow(type, out, r);
  };
  run_together<ConcurrencyTag>([&] { grow(Feature_type::RIDGE, network, radii); },
                               [&] { grow(Feature_type::VALLEY, valleys, valley_radii); });
  for (std::size_t c = 0; c < valleys.polylines.size(); ++c) {
    network.polylines.push_back(std::move(valleys.polylines[c]));
    network.types.push_back(valleys.types[c]);
    radii.push_back(std::move(valley_radii[c]));
  }
  return network;
}

// Phase 3 on the distinct points.
template <class ConcurrencyTag = CGAL::Sequential_tag, class GeomTraits>
Feature_curve_network<GeomTraits>
grow_curves(const std::vector<typename GeomTraits::Point_3>& points,
            const std::vector<Principal_curvatures<GeomTraits>>& curvatures,
            const std::vector<Feature_type>& features, double neighbor_radius)
{
  std::vector<std::vector<double>> radii;
  Feature_curve_network<GeomTraits> network =
    grow_polylines<ConcurrencyTag>(points, curvatures, features, neighbor_radius, radii);
  locate_on_crests<ConcurrencyTag>(points, curvatures, radii, network);
  network.statistics.grown_polylines = network.polylines.size();
  return network;
}

} // namespace internal

/*!
  \ingroup PkgFeatureCurvesAlgorithms
  Phase 3 with the parameters of `resolve_detection_parameters()`: grows
  polylines through the feature points (the output of
  `filter_feature_candidates()`), ridges and valleys apart.  Seeds are taken by
  decreasing curvature ratio; from each, the curve advances by steps of omega
  along the feature direction, the principal direction of the curvature of
  smaller magnitude, which runs along a ridge or valley; each vertex is then
  placed on the crest of the points around it.

  \tparam ConcurrencyTag `CGAL::Sequential_tag`, `CGAL::Parallel_tag` or
  `CGAL::Parallel_if_available_tag`; all give the same polylines.
  \param points the input points
  \param curvatures the output of `compute_principal_curvatures()`
  \param features the output of `filter_feature_candidates()`
  \param parameters the output of `resolve_detection_parameters()` on `points`
  (omega is `parameters.neighbor_radius`)
  \param np optional named parameters (the others are taken from `parameters`):
  \cgalNamedParamsBegin
    \fcNamedParamPointMap
  \cgalNamedParamsEnd
  \returns the polylines, not yet chained (no junctions); its
  `statistics.parameters` is `parameters`.
*/
template <class ConcurrencyTag = CGAL::Parallel_if_available_tag, class PointRange, class GeomTraits,
          class NP = CGAL::parameters::Default_named_parameters>
Feature_curve_network<GeomTraits>
grow_feature_curves(const PointRange& points, const std::vector<Principal_curvatures<GeomTraits>>& curvatures,
                    const std::vector<Feature_type>& features, const Detection_parameters& parameters,
                    const NP& np = CGAL::parameters::default_values())
{
  internal::check_positive_length(parameters.neighbor_radius, "neighbor_radius");
  const auto input = internal::read_distinct_input<ConcurrencyTag>(points, np);
  Feature_curve_network<GeomTraits> network = internal::grow_curves<ConcurrencyTag>(
    input.points(), internal::on_distinct_points(curvatures, input.input, "curvatures"),
    internal::on_distinct_points(features, input.input, "features"), parameters.neighbor_radius);
  network.statistics.parameters = parameters;
  return network;
}

/*!
  \ingroup PkgFeatureCurvesAlgorithms
  Phase 3 with named parameters: \fcAsResolvedFromNamedParameters.

  \param points the input points
  \param curvatures the output of `compute_principal_curvatures()`
  \param features the output of `filter_feature_candidates()`
  \param np optional named parameters:
  \cgalNamedParamsBegin
    \fcNamedParamPointMap
    \fcNamedParamsScale
  \cgalNamedParamsEnd
  \returns as the call above.
*/
template <class ConcurrencyTag = CGAL::Parallel_if_available_tag, class PointRange, class GeomTraits,
          class NP = CGAL::parameters::Default_named_parameters>
Feature_curve_network<GeomTraits>
grow_feature_curves(const PointRange& points, const std::vector<Principal_curvatures<GeomTraits>>& curvatures,
                    const std::vector<Feature_type>& features, const NP& np = CGAL::parameters::default_values())
{
  return grow_feature_curves<ConcurrencyTag>(points, curvatures, features,
                                             internal::resolve_for_phase<ConcurrencyTag>(points, np), np);
}

} // namespace Feature_curves
} // namespace CGAL

#endif // CGAL_FEATURE_CURVES_GROW_FEATURE_CURVES_H
