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
// label.  In each round (run()) every component takes its lightest edge to
// another and hooks to the component across it, except the smaller of two
// components that chose the same edge; chains of hooks are followed to their
// end by pointer jumping, then every point takes its new label and parity.
// Every step runs in parallel with Parallel_tag, and none walks the tree.
template <class ConcurrencyTag, class EndsOf, class Flips>
class Spanning_forest_parity
{
public:
  Spanning_forest_parity(std::size_t n, Uninitialized_vector<std::uint64_t> edges, const EndsOf& ends_of,
                         const Flips& flips, std::vector<std::uint32_t>& component, std::vector<char>& parity)
    : m_n(n), m_edges(std::move(edges)), m_ends_of(ends_of), m_flips(flips), m_component(component),
      m_parity(parity), m_lightest(new std::atomic<std::uint64_t>[n]), m_roots(n), m_hook(n), m_next_hook(n),
      m_flip(n), m_next_flip(n)
  {
    m_component.resize(n);
    std::iota(m_component.begin(), m_component.end(), 0u);
    m_parity.assign(n, 0);
    for_each_block<ConcurrencyTag>(n, 16384, [&](std::size_t begin, std::size_t end) {
      for (std::size_t c = begin; c < end; ++c) m_lightest[c].store(no_edge, std::memory_order_relaxed);
    });
    const std::size_t blocks = (m_edges.size() + block - 1) / block;
    m_live.resize(blocks);
    for (std::size_t b = 0; b < blocks; ++b) m_live[b] = std::min(block, m_edges.size() - b * block);
    std::iota(m_roots.begin(), m_roots.end(), 0u);
  }

  // The rounds, until no edge joins two components.
  void run()
  {
    while (std::accumulate(m_live.begin(), m_live.end(), std::size_t(0)) > 0) {
      offer_lightest_edges();
      choose_hooks();
      follow_hooks();
      relabel_points();
      retire_hooked_roots();
      drop_inner_edges();
    }
  }

private:
  static constexpr std::uint64_t no_edge = std::numeric_limits<std::uint64_t>::max();
  // The edges stay in fixed blocks, each holding its live edges at its front:
  // dropping edges never moves them across blocks.
  static constexpr std::size_t block = 16384;

  // The smallest packed edge offered to component c wins, whatever the order
  // of the offers (lock-free, so the threads need not agree on one).
  void offer(std::uint32_t c, std::uint64_t value)
  {
    std::uint64_t current = m_lightest[c].load(std::memory_order_relaxed);
    while (value < current && !m_lightest[c].compare_exchange_weak(current, value, std::memory_order_relaxed)) {
    }
  }

  template <class F>
  void for_each_edge_block(const F& f)
  {
    for_each_block<ConcurrencyTag>(m_live.size(), 1, [&](std::size_t b, std::size_t) {
      f(b, m_edges.begin() + std::ptrdiff_t(b * block), m_edges.begin() + std::ptrdiff_t(b * block + m_live[b]));
    });
  }

  // Every live edge is offered to the components of both its ends.
  void offer_lightest_edges()
  {
    for_each_edge_block([&](std::size_t, auto first, auto last) {
      for (auto e = first; e != last; ++e) {
        const auto [u, v] = m_ends_of(*e);
        const std::uint32_t cu = m_component[u], cv = m_component[v];
        if (cu == cv) continue;
        offer(cu, *e);
        offer(cv, *e);
      }
    });
  }

  // Each root hooks to the component across its lightest edge, with the
  // parity of that step; of two roots that chose the same edge, the smaller
  // stays a root, so that the hooks make no cycle.
  void choose_hooks()
  {
    for_each_block<ConcurrencyTag>(m_roots.size(), 4096, [&](std::size_t begin, std::size_t end) {
      for (std::size_t r = begin; r < end; ++r) {
        const std::uint32_t c = m_roots[r];
        const std::uint64_t chosen = m_lightest[c].load(std::memory_order_relaxed);
        m_hook[c] = c;
        m_flip[c] = 0;
        if (chosen == no_edge) continue;
        auto [u, v] = m_ends_of(chosen);
        if (m_component[u] != c) std::swap(u, v);
        const std::uint32_t d = m_component[v];
        if (c < d && m_lightest[d].load(std::memory_order_relaxed) == chosen) continue;
        m_hook[c] = d;
        m_flip[c] = char(m_parity[u] ^ m_parity[v] ^ char(m_flips(u, v)));
      }
    });
  }

  // Pointer jumping: each root's hook becomes the end of its chain of hooks,
  // its flip the parity of the whole chain.  Reads one copy and writes the
  // other, so that the steps of a round do not see each other.
  void follow_hooks()
  {
    for (bool moved = true; moved;) {
      std::atomic<bool> any(false);
      for_each_block<ConcurrencyTag>(m_roots.size(), 4096, [&](std::size_t begin, std::size_t end) {
        bool mine = false;
        for (std::size_t r = begin; r < end; ++r) {
          const std::uint32_t c = m_roots[r], d = m_hook[c];
          m_next_hook[c] = m_hook[d];
          m_next_flip[c] = char(m_flip[c] ^ m_flip[d]);
          mine |= m_hook[d] != d;
        }
        if (mine) any.store(true, std::memory_order_relaxed);
      });
      std::swap(m_hook, m_next_hook);
      std::swap(m_flip, m_next_flip);
      moved = any.load();
    }
  }

  // Every point takes the label its component hooked to, and the parity of
  // the path to it.
  void relabel_points()
  {
    for_each_block<ConcurrencyTag>(m_n, 16384, [&](std::size_t begin, std::size_t end) {
      for (std::size_t i = begin; i < end; ++i) {
        const std::uint32_t c = m_component[i];
        m_component[i] = m_hook[c];
        m_parity[i] = char(m_parity[i] ^ m_flip[c]);
      }
    });
  }

  // The roots' offers are cleared for the next round; the roots that hooked
  // are roots no more.
  void retire_hooked_roots()
  {
    for (std::uint32_t c : m_roots) m_lightest[c].store(no_edge, std::memory_order_relaxed);
    m_roots.erase(std::remove_if(m_roots.begin(), m_roots.end(), [&](std::uint32_t c) { return m_hook[c] != c; }),
                  m_roots.end());
  }

  // Edges inside one component can no longer be chosen.
  void drop_inner_edges()
  {
    for_each_edge_block([&](std::size_t b, auto first, auto last) {
      m_live[b] = std::size_t(std::remove_if(first, last, [&](std::uint64_t e) {
                                const auto [u, v] = m_ends_of(e);
                                return m_component[u] == m_component[v];
                              }) - first);
    });
  }

  std::size_t m_n;
  Uninitialized_vector<std::uint64_t> m_edges;
  const EndsOf& m_ends_of;
  const Flips& m_flips;
  std::vector<std::uint32_t>& m_component;
  std::vector<char>& m_parity;
  std::unique_ptr<std::atomic<std::uint64_t>[]> m_lightest; // by root: the smallest edge offered
  std::vector<std::size_t> m_live;                          // by block of edges: its live edges
  // m_hook[c], m_flip[c]: where root c points and the parity of that step;
  // two copies for the pointer jumping.
  std::vector<std::uint32_t> m_roots, m_hook, m_next_hook;
  std::vector<char> m_flip, m_next_flip;
};

template <class ConcurrencyTag, class EndsOf, class Flips>
void spanning_forest_parity(std::size_t n, Uninitialized_vector<std::uint64_t> edges, const EndsOf& ends_of,
                            const Flips& flips, std::vector<std::uint32_t>& component,
                            std::vector<char>& parity)
{
  Spanning_forest_parity<ConcurrencyTag, EndsOf, Flips>(n, std::move(edges), ends_of, flips, component, parity).run();
}

// Returns, for each point, +1 to keep its normal and -1 to flip it.  Points
// whose normal (`normal_of(i)`) is null (failed fits) keep +1 and carry no
// orientation.  Only the nearest `max_degree` neighbours of each point are
// used: the tree needs local links only, and large k (noisy clouds) would
// make it costly.
//
// The signs propagate along a minimum spanning forest of the neighbour graph
// from the highest point of each component.  The forest is Borůvka's
// (spanning_forest_parity), which needs no sort and runs in parallel, and
// carries the parity of each path as it merges, so that no serial walk of the
// tree is left (Prim's with a heap and Kruskal's on sorted edges, the same
// forest, are serial and slower).  The result does not depend on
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
