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
#include <cmath>
#include <cstring>
#include <cstdint>
#include <functional>
#include <numeric>
#include <utility>
#include <vector>

namespace CGAL {
namespace Feature_curves {
namespace internal {

// Returns, for each point, +1 to keep its normal and -1 to flip it.  Points
// whose normal is null (failed fits) keep +1 and carry no orientation.  Only
// the nearest `max_degree` neighbours of each point are used: the tree needs
// local links only, and large k (noisy clouds) would make it costly.
// Sorts `order` (indices into `keys`) by increasing key, stably: ties keep
// their index order, so the tree does not depend on the sort.  An LSD radix
// sort in three passes of 11 bits: the keys are the bits of non-negative
// floats, whose order as integers is their order as numbers.
inline void radix_sort_by_key(const std::vector<std::uint32_t>& keys, std::vector<std::uint32_t>& order)
{
  std::vector<std::uint32_t> buffer(order.size());
  for (int shift = 0; shift < 33; shift += 11) {
    std::uint32_t count[2049] = {0};
    for (std::uint32_t e : order) ++count[((keys[e] >> shift) & 2047u) + 1];
    for (int b = 0; b < 2048; ++b) count[b + 1] += count[b];
    for (std::uint32_t e : order) buffer[count[(keys[e] >> shift) & 2047u]++] = e;
    order.swap(buffer);
  }
}

// Returns, for each point, +1 to keep its normal and -1 to flip it.  Points
// whose normal is null (failed fits) keep +1 and carry no orientation.  Only
// the nearest `max_degree` neighbours of each point are used: the tree needs
// local links only, and large k (noisy clouds) would make it costly.
//
// The minimum spanning forest comes from Kruskal's algorithm on the edges
// radix-sorted by weight (five times faster than Prim's with a binary heap
// on 173k points, where it was two thirds of phase 1); the signs then
// propagate down the tree from the highest point of each component.
template <class GeomTraits>
std::vector<signed char>
orient_normals_along_mst(const std::vector<typename GeomTraits::Point_3>& points,
                         const Neighbor_graph<GeomTraits>& graph,
                         const std::vector<typename GeomTraits::Vector_3>& normals,
                         std::size_t max_degree = 16)
{
  const std::size_t n = points.size(), k = std::min(graph.k(), max_degree + 1);
  std::vector<signed char> sign(n, 1);
  if (n == 0 || k < 2) return sign;
  const std::size_t degree = k - 1;
  auto has_normal = [&](std::size_t i) { return normals[i].squared_length() > 0; };
  // The agreement S of the normals of i and j, seen across the edge i-j
  // (symmetric in i and j, to the last bit).
  auto agreement = [&](std::uint32_t i, std::uint32_t j) {
    const auto d = points[j] - points[i];
    const double l2 = CGAL::to_double(d.squared_length());
    const double direct = CGAL::to_double(normals[i] * normals[j]);
    if (!(l2 > 0)) return direct;
    return direct - CGAL::to_double(normals[i] * d) * CGAL::to_double(normals[j] * d) / l2;
  };

  // Edge e links point e / degree to its neighbour number e % degree + 1.
  auto head = [&](std::uint32_t e) { return graph.neighbors(e / degree)[e % degree + 1]; };
  std::vector<std::uint32_t> keys(n * degree), order;
  order.reserve(n * degree);
  for (std::uint32_t i = 0; i < n; ++i) {
    if (!has_normal(i)) continue;
    for (std::size_t j = 0; j < degree; ++j) {
      const std::uint32_t e = std::uint32_t(i * degree + j), other = head(e);
      if (!has_normal(other)) continue;
      const float weight = float(1.0 - std::min(1.0, std::abs(agreement(i, other))));
      std::memcpy(&keys[e], &weight, sizeof weight);
      order.push_back(e);
    }
  }
  radix_sort_by_key(keys, order);

  // Kruskal: union-find with path halving and union by size.
  std::vector<std::uint32_t> parent(n), size(n, 1);
  std::iota(parent.begin(), parent.end(), 0u);
  auto find = [&](std::uint32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  std::vector<std::uint32_t> tree_start(n + 1, 0), tree_edges;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> tree;
  for (std::uint32_t e : order) {
    const std::uint32_t a = e / std::uint32_t(degree), b = head(e);
    std::uint32_t ra = find(a), rb = find(b);
    if (ra == rb) continue;
    if (size[ra] < size[rb]) std::swap(ra, rb);
    parent[rb] = ra;
    size[ra] += size[rb];
    tree.emplace_back(a, b);
    ++tree_start[a + 1];
    ++tree_start[b + 1];
  }
  std::partial_sum(tree_start.begin(), tree_start.end(), tree_start.begin());
  tree_edges.resize(tree_start[n]);
  {
    std::vector<std::uint32_t> fill(tree_start.begin(), tree_start.end() - 1);
    for (const auto& [a, b] : tree) {
      tree_edges[fill[a]++] = b;
      tree_edges[fill[b]++] = a;
    }
  }

  // Each component from its highest point (largest z), made to face +z.
  std::vector<std::uint32_t> by_height(n);
  std::iota(by_height.begin(), by_height.end(), 0u);
  std::sort(by_height.begin(), by_height.end(), [&](std::uint32_t a, std::uint32_t b) {
    return points[a].z() != points[b].z() ? points[a].z() > points[b].z() : a < b;
  });
  std::vector<char> done(n, 0);
  std::vector<std::uint32_t> stack;
  for (std::uint32_t seed : by_height) {
    if (done[seed] || !has_normal(seed)) continue;
    done[seed] = 1;
    sign[seed] = normals[seed].z() < 0 ? -1 : 1;
    stack.assign(1, seed);
    while (!stack.empty()) {
      const std::uint32_t from = stack.back();
      stack.pop_back();
      for (std::uint32_t t = tree_start[from]; t < tree_start[from + 1]; ++t) {
        const std::uint32_t to = tree_edges[t];
        if (done[to]) continue;
        done[to] = 1;
        sign[to] = static_cast<signed char>(agreement(from, to) < 0 ? -sign[from] : sign[from]);
        stack.push_back(to);
      }
    }
  }
  return sign;
}

} // namespace internal
} // namespace Feature_curves
} // namespace CGAL

#endif // CGAL_FEATURE_CURVES_INTERNAL_ORIENT_NORMALS_H
