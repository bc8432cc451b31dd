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

#include <CGAL/Feature_curves/internal/Default_init_allocator.h>
#include <CGAL/Feature_curves/internal/Neighbor_graph.h>
#include <CGAL/Feature_curves/internal/Parallel_blocks.h>
#include <CGAL/for_each.h>
#include <CGAL/tags.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <memory>
#include <numeric>
#include <utility>
#include <vector>

namespace CGAL {
namespace Feature_curves {
namespace internal {

// The agreement S of the normals ni at p and nj at q, seen across the edge
// p-q (symmetric in the two ends, to the last bit).
template <class Point_3, class Vector_3>
double normal_agreement(const Point_3& p, const Point_3& q, const Vector_3& ni, const Vector_3& nj)
{
  const auto d = q - p;
  const double l2 = CGAL::to_double(d.squared_length());
  const double direct = CGAL::to_double(ni * nj);
  if (!(l2 > 0)) return direct;
  return direct - CGAL::to_double(ni * d) * CGAL::to_double(nj * d) / l2;
}

// The edges of the neighbour graph that the tree may use, each once: point i
// to its neighbour in slot j (1 <= j <= degree <= 2^slot_bits <= 16), both
// with a normal, unless the neighbour lists i among its own first `degree`
// (then the edge is listed from the smaller index).  Each edge is packed as (weight bits << 32 |
// e), e = i << slot_bits | j - 1: the weights are non-negative floats, whose
// bits order as they do, and e breaks ties, so that the packed values order
// the edges totally, and the minimum spanning forest is unique.
template <class ConcurrencyTag, class GeomTraits, class NormalOf>
Uninitialized_vector<std::uint64_t> weighted_tree_edges(const std::vector<typename GeomTraits::Point_3>& points,
                                               const Neighbor_graph<GeomTraits>& graph, std::size_t degree,
                                               unsigned slot_bits,
                                               const NormalOf& normal_of, const std::vector<char>& has_normal)
{
  const std::size_t n = points.size();
  auto listed_by = [&](std::uint32_t i, std::uint32_t other) { // is i among other's neighbours?
    const std::uint32_t* row = graph.neighbors(other) + 1;
    bool found = false; // no early exit: the loop vectorises
    for (std::size_t j = 0; j < degree; ++j) found |= row[j] == i;
    return found;
  };
  // Chosen slots of each point as a bit mask, counted by chunks of points,
  // then filled, each chunk into its own range: e ascends.
  std::vector<std::uint16_t> slots(n, 0);
  const std::size_t chunk = 4096, chunks = (n + chunk - 1) / chunk;
  std::vector<std::size_t> offset(chunks + 1, 0);
  std::vector<std::uint32_t> all_chunks(chunks);
  std::iota(all_chunks.begin(), all_chunks.end(), 0u);
  CGAL::for_each<ConcurrencyTag>(all_chunks, [&](std::uint32_t c) {
    std::size_t count = 0;
    for (std::uint32_t i = std::uint32_t(c * chunk); i < std::min(n, (c + 1) * chunk); ++i) {
      if (!has_normal[i]) continue;
      for (std::size_t j = 1; j <= degree; ++j) {
        const std::uint32_t other = graph.neighbors(i)[j];
        if (has_normal[other] && (i < other || !listed_by(i, other))) {
          slots[i] |= std::uint16_t(1u << (j - 1));
          ++count;
        }
      }
    }
    offset[c + 1] = count;
    return true;
  });
  std::partial_sum(offset.begin(), offset.end(), offset.begin());
  Uninitialized_vector<std::uint64_t> edges(offset[chunks]); // every entry written below
  CGAL::for_each<ConcurrencyTag>(all_chunks, [&](std::uint32_t c) {
    std::size_t out = offset[c];
    for (std::uint32_t i = std::uint32_t(c * chunk); i < std::min(n, (c + 1) * chunk); ++i)
      for (std::size_t j = 1; j <= degree; ++j) {
        if (!(slots[i] >> (j - 1) & 1u)) continue;
        const std::uint32_t other = graph.neighbors(i)[j];
        const double s = normal_agreement(points[i], points[other], normal_of(i), normal_of(other));
        const float weight = float(1.0 - std::min(1.0, std::abs(s)));
        std::uint32_t bits;
        std::memcpy(&bits, &weight, sizeof bits);
        edges[out++] = (std::uint64_t(bits) << 32) | std::uint64_t(i) << slot_bits | std::uint64_t(j - 1);
      }
    return true;
  });
  return edges;
}

// The minimum spanning forest of the packed `edges` (see weighted_tree_edges)
// by Borůvka's algorithm: in each round every component takes its lightest
// edge to another, found in parallel with Parallel_tag, and the components
// joined by those edges merge; the edges inside a component are then dropped.
// The packed values order the edges totally, so the forest is the one
// Kruskal's algorithm gives, whatever the tag.  Returns the edges of the
// forest as pairs of points; `component` receives each point's component.
template <class ConcurrencyTag, class EndsOf>
std::vector<std::pair<std::uint32_t, std::uint32_t>>
minimum_spanning_forest(std::size_t n, Uninitialized_vector<std::uint64_t> edges, const EndsOf& ends_of,
                        std::vector<std::uint32_t>& component)
{
  constexpr std::uint64_t no_edge = std::numeric_limits<std::uint64_t>::max();
  std::vector<std::pair<std::uint32_t, std::uint32_t>> forest;
  std::vector<std::uint32_t> parent(n), size(n, 1);
  std::iota(parent.begin(), parent.end(), 0u);
  auto find = [&](std::uint32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  component = parent;
  std::unique_ptr<std::atomic<std::uint64_t>[]> lightest(new std::atomic<std::uint64_t>[n]);
  for (std::size_t i = 0; i < n; ++i) lightest[i].store(no_edge, std::memory_order_relaxed);
  auto offer = [&](std::uint32_t c, std::uint64_t value) {
    std::uint64_t current = lightest[c].load(std::memory_order_relaxed);
    while (value < current && !lightest[c].compare_exchange_weak(current, value, std::memory_order_relaxed)) {
    }
  };
  const std::size_t block = 16384;
  std::vector<std::uint32_t> blocks, roots(n);
  std::iota(roots.begin(), roots.end(), 0u);
  while (!edges.empty()) {
    blocks.resize((edges.size() + block - 1) / block);
    std::iota(blocks.begin(), blocks.end(), 0u);
    CGAL::for_each<ConcurrencyTag>(blocks, [&](std::uint32_t b) {
      for (std::size_t i = b * block; i < std::min(edges.size(), (b + 1) * block); ++i) {
        const auto [u, v] = ends_of(edges[i]);
        const std::uint32_t cu = component[u], cv = component[v];
        if (cu == cv) continue;
        offer(cu, edges[i]);
        offer(cv, edges[i]);
      }
      return true;
    });
    // Components in index order; an edge chosen by both its components joins once.
    for (std::uint32_t c : roots) {
      const std::uint64_t chosen = lightest[c].exchange(no_edge, std::memory_order_relaxed);
      if (chosen == no_edge) continue;
      const auto [u, v] = ends_of(chosen);
      std::uint32_t ru = find(u), rv = find(v);
      if (ru == rv) continue;
      if (size[ru] < size[rv]) std::swap(ru, rv);
      parent[rv] = ru;
      size[ru] += size[rv];
      forest.emplace_back(u, v);
    }
    // Every point's label is the root of an old component: point the old
    // roots straight at the new ones, then relabel the points in parallel.
    for (std::uint32_t c : roots) parent[c] = find(c);
    roots.erase(std::remove_if(roots.begin(), roots.end(), [&](std::uint32_t c) { return parent[c] != c; }),
                roots.end());
    for_each_block<ConcurrencyTag>(n, block, [&](std::size_t begin, std::size_t end) {
      for (std::size_t i = begin; i < end; ++i) component[i] = parent[component[i]];
    });
    // Drops the edges inside a component: each block in place, in parallel,
    // then the blocks moved together.
    std::vector<std::size_t> kept(blocks.size());
    CGAL::for_each<ConcurrencyTag>(blocks, [&](std::uint32_t b) {
      const auto first = edges.begin() + std::ptrdiff_t(b * block);
      const auto last = edges.begin() + std::ptrdiff_t(std::min(edges.size(), (b + 1) * block));
      kept[b] = std::size_t(std::remove_if(first, last, [&](std::uint64_t e) {
                              const auto [u, v] = ends_of(e);
                              return component[u] == component[v];
                            }) - first);
      return true;
    });
    std::size_t size_kept = 0;
    for (std::size_t b = 0; b < blocks.size(); ++b) {
      std::copy_n(edges.begin() + std::ptrdiff_t(b * block), kept[b], edges.begin() + std::ptrdiff_t(size_kept));
      size_kept += kept[b];
    }
    edges.resize(size_kept);
  }
  return forest;
}

// Returns, for each point, +1 to keep its normal and -1 to flip it.  Points
// whose normal (`normal_of(i)`) is null (failed fits) keep +1 and carry no
// orientation.  Only the nearest `max_degree` neighbours of each point are
// used: the tree needs local links only, and large k (noisy clouds) would
// make it costly.
//
// The signs propagate down a minimum spanning forest of the neighbour graph
// from the highest point of each component.  Prim's algorithm with a binary
// heap took two thirds of phase 1 on 173k points; Kruskal's on radix-sorted
// edges a fifth of it; Borůvka's, which needs no sort and runs in parallel,
// gives the same forest faster still.  The result does not depend on
// ConcurrencyTag.
template <class ConcurrencyTag, class GeomTraits, class NormalOf>
std::vector<signed char>
orient_normals_along_mst(const std::vector<typename GeomTraits::Point_3>& points,
                         const Neighbor_graph<GeomTraits>& graph, const NormalOf& normal_of,
                         std::size_t max_degree = 16)
{
  const std::size_t n = points.size();
  // e = i << slot_bits | slot must fit in 32 bits: 16 slots up to 2^28 points.
  unsigned slot_bits = 4;
  while (slot_bits > 0 && (std::uint64_t(n) << slot_bits) > (std::uint64_t(1) << 32)) --slot_bits;
  const std::size_t k = std::min({graph.k(), std::min<std::size_t>(max_degree, 16) + 1, (std::size_t(1) << slot_bits) + 1});
  std::vector<signed char> sign(n, 1);
  if (n == 0 || k < 2) return sign;
  const std::size_t degree = k - 1;
  std::vector<char> has_normal(n);
  for (std::size_t i = 0; i < n; ++i) has_normal[i] = normal_of(i).squared_length() > 0;

  auto ends_of = [&](std::uint64_t packed) {
    const std::uint32_t e = std::uint32_t(packed), a = e >> slot_bits;
    return std::make_pair(a, graph.neighbors(a)[(e & ((1u << slot_bits) - 1)) + 1]);
  };
  std::vector<std::uint32_t> component;
  const std::vector<std::pair<std::uint32_t, std::uint32_t>> tree = minimum_spanning_forest<ConcurrencyTag>(
    n, weighted_tree_edges<ConcurrencyTag>(points, graph, degree, slot_bits, normal_of, has_normal), ends_of,
    component);
  std::vector<std::uint32_t> tree_start(n + 1, 0);
  for (const auto& [a, b] : tree) {
    ++tree_start[a + 1];
    ++tree_start[b + 1];
  }
  std::partial_sum(tree_start.begin(), tree_start.end(), tree_start.begin());
  std::vector<std::uint32_t> tree_edges(tree_start[n]);
  {
    std::vector<std::uint32_t> fill(tree_start.begin(), tree_start.end() - 1);
    for (const auto& [a, b] : tree) {
      tree_edges[fill[a]++] = b;
      tree_edges[fill[b]++] = a;
    }
  }

  // Each component from its highest point (largest z, then smallest index),
  // made to face +z.
  auto higher = [&](std::uint32_t a, std::uint32_t b) {
    return points[a].z() != points[b].z() ? points[a].z() > points[b].z() : a < b;
  };
  constexpr std::uint32_t none = std::numeric_limits<std::uint32_t>::max();
  std::vector<std::uint32_t> highest(n, none); // by component
  for (std::uint32_t i = 0; i < n; ++i) {
    if (!has_normal[i]) continue;
    std::uint32_t& h = highest[component[i]];
    if (h == none || higher(i, h)) h = i;
  }
  std::vector<char> done(n, 0);
  std::vector<std::uint32_t> stack;
  for (std::uint32_t root = 0; root < n; ++root) {
    if (highest[root] == none) continue;
    const std::uint32_t seed = highest[root];
    done[seed] = 1;
    sign[seed] = normal_of(seed).z() < 0 ? -1 : 1;
    stack.assign(1, seed);
    while (!stack.empty()) {
      const std::uint32_t from = stack.back();
      stack.pop_back();
      for (std::uint32_t t = tree_start[from]; t < tree_start[from + 1]; ++t) {
        const std::uint32_t to = tree_edges[t];
        if (done[to]) continue;
        done[to] = 1;
        const double s = normal_agreement(points[from], points[to], normal_of(from), normal_of(to));
        sign[to] = static_cast<signed char>(s < 0 ? -sign[from] : sign[from]);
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
