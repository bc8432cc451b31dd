// Consistent orientation of unoriented normals by propagation along a minimum
// spanning tree of the k-neighbour graph (after Hoppe et al. 1992, as in
// `CGAL::mst_orient_normals`), reusing the graph that phase 1 already built.
//
// Hoppe's rule compares the normals of two neighbours directly; across a
// sharp crease they are nearly orthogonal and that comparison decides
// nothing, and across a thin sheet they are opposite and it decides wrongly.
// Here the normals are compared after removing their components along the
// edge d between the two points: S = n_i.n_j - (n_i.d)(n_j.d) for unit d.
// On a flat or smooth patch (d in the tangent planes) S is n_i.n_j; across a
// crease of any angle, convex or concave, consistently oriented normals give
// S > 0 (each point lies on the same side of the other's tangent plane as the
// surface turns); across a thin sheet (d along the normals) S vanishes and
// the edge is avoided.  Edge weights are 1 - |S|, the orientation follows the
// sign of S.  Each connected component starts from its highest point (largest
// z), whose normal is made to point towards +z: outward on a closed surface.
#ifndef CGAL_FEATURE_CURVES_INTERNAL_ORIENT_NORMALS_H
#define CGAL_FEATURE_CURVES_INTERNAL_ORIENT_NORMALS_H

#include <CGAL/Feature_curves/internal/Neighbor_graph.h>

#include <algorithm>
#include <cstdint>
#include <functional>
#include <numeric>
#include <queue>
#include <vector>

namespace CGAL {
namespace Feature_curves {
namespace internal {

// Returns, for each point, +1 to keep its normal and -1 to flip it.  Points
// whose normal is null (failed fits) keep +1 and carry no orientation.  Only
// the nearest `max_degree` neighbours of each point are used: the tree needs
// local links only, and large k (noisy clouds) would make it costly.
template <class GeomTraits>
std::vector<signed char>
orient_normals_along_mst(const std::vector<typename GeomTraits::Point_3>& points,
                         const Neighbor_graph<GeomTraits>& graph,
                         const std::vector<typename GeomTraits::Vector_3>& normals,
                         std::size_t max_degree = 16)
{
  const std::size_t n = points.size(), k = std::min(graph.k(), max_degree + 1);
  auto has_normal = [&](std::size_t i) { return normals[i].squared_length() > 0; };

  // The k-neighbour relation is not symmetric: add the reverse edges so that
  // every neighbour pair can be crossed both ways.
  std::vector<std::uint32_t> reverse_start(n + 1, 0), reverse;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 1; j < k; ++j) ++reverse_start[graph.neighbors(i)[j] + 1];
  std::partial_sum(reverse_start.begin(), reverse_start.end(), reverse_start.begin());
  reverse.resize(reverse_start[n]);
  {
    std::vector<std::uint32_t> fill(reverse_start.begin(), reverse_start.end() - 1);
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 1; j < k; ++j) reverse[fill[graph.neighbors(i)[j]]++] = std::uint32_t(i);
  }

  std::vector<signed char> sign(n, 1);
  std::vector<char> done(n, 0);
  std::vector<std::uint32_t> by_height(n);
  std::iota(by_height.begin(), by_height.end(), 0u);
  std::sort(by_height.begin(), by_height.end(), [&](std::uint32_t a, std::uint32_t b) {
    return points[a].z() != points[b].z() ? points[a].z() > points[b].z() : a < b;
  });

  struct Edge
  {
    float weight;
    std::uint32_t from, to;
    bool operator>(const Edge& o) const
    {
      return weight != o.weight ? weight > o.weight : (to != o.to ? to > o.to : from > o.from);
    }
  };
  std::priority_queue<Edge, std::vector<Edge>, std::greater<Edge>> heap;
  // The agreement S of the normals of i and j, seen across the edge i-j.
  auto agreement = [&](std::uint32_t i, std::uint32_t j) {
    const auto d = points[j] - points[i];
    const double l2 = CGAL::to_double(d.squared_length());
    const double direct = CGAL::to_double(normals[i] * normals[j]);
    if (!(l2 > 0)) return direct;
    return direct - CGAL::to_double(normals[i] * d) * CGAL::to_double(normals[j] * d) / l2;
  };
  auto push_edges = [&](std::uint32_t i) {
    auto push = [&](std::uint32_t j) {
      if (done[j] || !has_normal(j)) return;
      heap.push(Edge{float(1.0 - std::abs(agreement(i, j))), i, j});
    };
    for (std::size_t j = 1; j < k; ++j) push(graph.neighbors(i)[j]);
    for (std::uint32_t r = reverse_start[i]; r < reverse_start[i + 1]; ++r) push(reverse[r]);
  };

  for (std::uint32_t seed : by_height) {
    if (done[seed] || !has_normal(seed)) continue;
    done[seed] = 1;
    sign[seed] = normals[seed].z() < 0 ? -1 : 1;
    push_edges(seed);
    while (!heap.empty()) {
      const Edge e = heap.top();
      heap.pop();
      if (done[e.to]) continue;
      done[e.to] = 1;
      sign[e.to] = static_cast<signed char>(agreement(e.from, e.to) < 0 ? -sign[e.from] : sign[e.from]);
      push_edges(e.to);
    }
  }
  return sign;
}

} // namespace internal
} // namespace Feature_curves
} // namespace CGAL

#endif // CGAL_FEATURE_CURVES_INTERNAL_ORIENT_NORMALS_H
