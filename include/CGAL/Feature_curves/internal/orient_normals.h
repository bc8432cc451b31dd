// SPDX-License-Identifier: GPL-3.0-or-later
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
  const std::size_t chunk = 4096;
  const std::vector<std::size_t> offset = block_offsets<ConcurrencyTag>(n, chunk, [&](std::size_t begin, std::size_t end) {
    std::size_t count = 0;
    for (std::uint32_t i = std::uint32_t(begin); i < end; ++i) {
      if (!has_normal[i]) continue;
      for (std::size_t j = 1; j <= degree; ++j) {
        const std::uint32_t other = graph.neighbors(i)[j];
        if (has_normal[other] && (i < other || !listed_by(i, other))) {
          slots[i] |= std::uint16_t(1u << (j - 1));
          ++count;
        }
      }
    }
    return count;
  });
  Uninitialized_vector<std::uint64_t> edges(offset.back()); // every entry written below
  for_each_block<ConcurrencyTag>(n, chunk, [&](std::size_t begin, std::size_t end) {
    std::size_t out = offset[begin / chunk];
    for (std::uint32_t i = std::uint32_t(begin); i < end; ++i)
      for (std::size_t j = 1; j <= degree; ++j) {
        if (!(slots[i] >> (j - 1) & 1u)) continue;
        const std::uint32_t other = graph.neighbors(i)[j];
        const double s = normal_agreement(points[i], points[other], normal_of(i), normal_of(other));
        const float weight = float(1.0 - std::min(1.0, std::abs(s)));
        std::uint32_t bits;
        std::memcpy(&bits, &weight, sizeof bits);
        edges[out++] = (std::uint64_t(bits) << 32) | std::uint64_t(i) << slot_bits | std::uint64_t(j - 1);
      }
  });
  return edges;
}

// Borůvka's algorithm on the packed `edges` (see weighted_tree_edges), which
// yields the minimum spanning forest (the packed values order the edges
// totally, so it is the forest Kruskal's algorithm gives, whatever the tag),
// but keeps of it only what the orientation needs: each point's `component`
// (a point of it) and the `parity` of the number of flipping edges
// (`flips(u, v)`) on the forest's path from the point to its component's
// label.  In each round every component takes its lightest edge to
// another and hooks to the component across it, except the smaller of two
// components that chose the same edge; chains of hooks are followed to their
// end by pointer jumping, then every point takes its new label and parity.
// Every step runs in parallel with Parallel_tag, and none walks the tree.
template <class ConcurrencyTag, class EndsOf, class Flips>
void spanning_forest_parity(std::size_t n, Uninitialized_vector<std::uint64_t> edges, const EndsOf& ends_of,
                            const Flips& flips, std::vector<std::uint32_t>& component,
                            std::vector<char>& parity)
{
  constexpr std::uint64_t no_edge = std::numeric_limits<std::uint64_t>::max();
  component.resize(n);
  std::iota(component.begin(), component.end(), 0u);
  parity.assign(n, 0);
  std::unique_ptr<std::atomic<std::uint64_t>[]> lightest(new std::atomic<std::uint64_t>[n]);
  for_each_block<ConcurrencyTag>(n, 16384, [&](std::size_t begin, std::size_t end) {
    for (std::size_t c = begin; c < end; ++c) lightest[c].store(no_edge, std::memory_order_relaxed);
  });
  auto offer = [&](std::uint32_t c, std::uint64_t value) {
    std::uint64_t current = lightest[c].load(std::memory_order_relaxed);
    while (value < current && !lightest[c].compare_exchange_weak(current, value, std::memory_order_relaxed)) {
    }
  };
  // The edges stay in fixed blocks, each holding its live edges at its front:
  // dropping edges never moves them across blocks.
  const std::size_t block = 16384, blocks = (edges.size() + block - 1) / block;
  std::vector<std::size_t> live(blocks);
  for (std::size_t b = 0; b < blocks; ++b) live[b] = std::min(block, edges.size() - b * block);
  auto for_each_edge_block = [&](const auto& f) {
    for_each_block<ConcurrencyTag>(blocks, 1, [&](std::size_t b, std::size_t) {
      f(b, edges.begin() + std::ptrdiff_t(b * block), edges.begin() + std::ptrdiff_t(b * block + live[b]));
    });
  };
  // hook[c], flip[c]: where root c points and the parity of that step; two
  // copies for the pointer jumping, which reads one and writes the other.
  std::vector<std::uint32_t> roots(n), hook(n), next_hook(n);
  std::vector<char> flip(n), next_flip(n);
  std::iota(roots.begin(), roots.end(), 0u);
  while (std::accumulate(live.begin(), live.end(), std::size_t(0)) > 0) {
    for_each_edge_block([&](std::size_t, auto first, auto last) {
      for (auto e = first; e != last; ++e) {
        const auto [u, v] = ends_of(*e);
        const std::uint32_t cu = component[u], cv = component[v];
        if (cu == cv) continue;
        offer(cu, *e);
        offer(cv, *e);
      }
    });
    for_each_block<ConcurrencyTag>(roots.size(), 4096, [&](std::size_t begin, std::size_t end) {
      for (std::size_t r = begin; r < end; ++r) {
        const std::uint32_t c = roots[r];
        const std::uint64_t chosen = lightest[c].load(std::memory_order_relaxed);
        hook[c] = c;
        flip[c] = 0;
        if (chosen == no_edge) continue;
        auto [u, v] = ends_of(chosen);
        if (component[u] != c) std::swap(u, v);
        const std::uint32_t d = component[v];
        if (c < d && lightest[d].load(std::memory_order_relaxed) == chosen) continue;
        hook[c] = d;
        flip[c] = char(parity[u] ^ parity[v] ^ char(flips(u, v)));
      }
    });
    for (bool moved = true; moved;) {
      std::atomic<bool> any(false);
      for_each_block<ConcurrencyTag>(roots.size(), 4096, [&](std::size_t begin, std::size_t end) {
        bool mine = false;
        for (std::size_t r = begin; r < end; ++r) {
          const std::uint32_t c = roots[r], d = hook[c];
          next_hook[c] = hook[d];
          next_flip[c] = char(flip[c] ^ flip[d]);
          mine |= hook[d] != d;
        }
        if (mine) any.store(true, std::memory_order_relaxed);
      });
      std::swap(hook, next_hook);
      std::swap(flip, next_flip);
      moved = any.load();
    }
    for_each_block<ConcurrencyTag>(n, 16384, [&](std::size_t begin, std::size_t end) {
      for (std::size_t i = begin; i < end; ++i) {
        const std::uint32_t c = component[i];
        component[i] = hook[c];
        parity[i] = char(parity[i] ^ flip[c]);
      }
    });
    for (std::uint32_t c : roots) lightest[c].store(no_edge, std::memory_order_relaxed);
    roots.erase(std::remove_if(roots.begin(), roots.end(), [&](std::uint32_t c) { return hook[c] != c; }),
                roots.end());
    for_each_edge_block([&](std::size_t b, auto first, auto last) {
      live[b] = std::size_t(std::remove_if(first, last, [&](std::uint64_t e) {
                              const auto [u, v] = ends_of(e);
                              return component[u] == component[v];
                            }) - first);
    });
  }
}

// Returns, for each point, +1 to keep its normal and -1 to flip it.  Points
// whose normal (`normal_of(i)`) is null (failed fits) keep +1 and carry no
// orientation.  Only the nearest `max_degree` neighbours of each point are
// used: the tree needs local links only, and large k (noisy clouds) would
// make it costly.
//
// The signs propagate along a minimum spanning forest of the neighbour graph
// from the highest point of each component.  Prim's algorithm with a binary
// heap took two thirds of phase 1 on 173k points; Kruskal's on radix-sorted
// edges a fifth of it; Borůvka's, which needs no sort and runs in parallel,
// gives the same forest faster still, and carries the parity of each path
// as it merges, so that no serial walk of the tree is left.  The result does
// not depend on ConcurrencyTag.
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
  for_each_block<ConcurrencyTag>(n, 16384, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) has_normal[i] = normal_of(i).squared_length() > 0;
  });

  auto ends_of = [&](std::uint64_t packed) {
    const std::uint32_t e = std::uint32_t(packed), a = e >> slot_bits;
    return std::make_pair(a, graph.neighbors(a)[(e & ((1u << slot_bits) - 1)) + 1]);
  };
  std::vector<std::uint32_t> component;
  std::vector<char> parity;
  auto flips = [&](std::uint32_t u, std::uint32_t v) {
    return normal_agreement(points[u], points[v], normal_of(u), normal_of(v)) < 0;
  };
  spanning_forest_parity<ConcurrencyTag>(
    n, weighted_tree_edges<ConcurrencyTag>(points, graph, degree, slot_bits, normal_of, has_normal), ends_of, flips,
    component, parity);

  // Each component from its highest point (largest z, then smallest index),
  // made to face +z; the others follow by the parity of their path to it.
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
  for_each_block<ConcurrencyTag>(n, 16384, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) {
      if (!has_normal[i]) continue;
      const std::uint32_t seed = highest[component[i]];
      const signed char up = normal_of(seed).z() < 0 ? -1 : 1;
      sign[i] = parity[i] == parity[seed] ? up : static_cast<signed char>(-up);
    }
  });
  return sign;
}

} // namespace internal
} // namespace Feature_curves
} // namespace CGAL

#endif // CGAL_FEATURE_CURVES_INTERNAL_ORIENT_NORMALS_H
