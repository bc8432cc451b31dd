// SPDX-License-Identifier: GPL-3.0-or-later
// Exact k-nearest-neighbour queries on a static point set, without allocation
// per query: a kd-tree split at medians of the widest axis, small leaves with
// their points stored contiguously, and a bounded sorted list of the best.  It returns the
// same neighbours as CGAL's `Orthogonal_k_neighbor_search` (exact search),
// with ties broken by index so that the result never depends on traversal
// order or thread; it is several times faster for the k of this package.
#ifndef CGAL_FEATURE_CURVES_INTERNAL_POINT_KD_TREE_H
#define CGAL_FEATURE_CURVES_INTERNAL_POINT_KD_TREE_H

#include <CGAL/Feature_curves/internal/Default_init_allocator.h>
#include <CGAL/Feature_curves/internal/Parallel_blocks.h>
#include <CGAL/number_utils.h>
#include <CGAL/tags.h>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/parallel_invoke.h>
#endif

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Feature_curves {
namespace internal {

class Point_kd_tree
{
public:
  // (squared distance, index): ordered lexicographically, so ties go to the
  // smaller index.
  typedef std::pair<double, std::uint32_t> Neighbor;

  // Built in parallel with ConcurrencyTag = Parallel_tag (the two halves of
  // a large node at once), into the same tree as sequentially.
  template <class Point_3, class ConcurrencyTag = CGAL::Sequential_tag>
  explicit Point_kd_tree(const std::vector<Point_3>& points, ConcurrencyTag = ConcurrencyTag())
  {
    const std::size_t n = points.size();
    m_coordinates.resize(n);
    m_order.resize(n);
    for_each_block<ConcurrencyTag>(n, 16384, [&](std::size_t begin, std::size_t end) {
      for (std::size_t i = begin; i < end; ++i) {
        m_coordinates[i] = {CGAL::to_double(points[i].x()), CGAL::to_double(points[i].y()),
                            CGAL::to_double(points[i].z())};
        m_order[i] = std::uint32_t(i);
      }
    });
    if (n > 0) m_nodes = build_subtree<ConcurrencyTag>(0, std::uint32_t(n));
    // Leaf points stored in tree order, for locality.
    m_sorted.resize(n);
    for_each_block<ConcurrencyTag>(n, 16384, [&](std::size_t begin, std::size_t end) {
      for (std::size_t i = begin; i < end; ++i) m_sorted[i] = m_coordinates[m_order[i]];
    });
    m_coordinates.clear();
    m_coordinates.shrink_to_fit();
  }

  // The k nearest points of `query` (itself included when it is a point of
  // the set), sorted by increasing distance, written to `out` (resized to
  // min(k, n)).  `best` is scratch space, reused between calls.
  void nearest(const std::array<double, 3>& query, std::size_t k, std::vector<Neighbor>& best,
               std::vector<std::uint32_t>& out) const
  {
    best.clear();
    k = std::min(k, m_order.size());
    out.clear();
    if (k == 0) return;
    std::array<double, 3> offsets = {0, 0, 0};
    search(0, query, k, best, offsets, 0.0);
    for (const Neighbor& nb : best) out.push_back(nb.second);
  }

  // The points in the order of the leaves: queries in this order reuse the
  // cache from one to the next.
  const Uninitialized_vector<std::uint32_t>& order() const { return m_order; }

private:
  typedef Uninitialized_vector<std::array<double, 3>> Coordinates;

  static constexpr std::uint32_t leaf_size = 12;
  static constexpr std::uint32_t no_child = std::numeric_limits<std::uint32_t>::max();

  struct Node
  {
    std::uint32_t begin, end;   // range of m_order
    std::uint32_t left, right;  // children, no_child for a leaf
    int axis;
    double split;
  };

  // The nodes of the subtree over m_order[begin, end) in depth-first order,
  // its root first, with indices local to the subtree.  With Parallel_tag,
  // the halves of a node over more than `parallel_size` points are built
  // at once and then put one after the other: the order of the sequential
  // build.
  template <class ConcurrencyTag>
  std::vector<Node> build_subtree(std::uint32_t begin, std::uint32_t end)
  {
    std::vector<Node> nodes;
#ifdef CGAL_LINKED_WITH_TBB
    constexpr std::uint32_t parallel_size = 16384;
    if (std::is_convertible<ConcurrencyTag, CGAL::Parallel_tag>::value && end - begin > parallel_size) {
      nodes.push_back(Node{begin, end, no_child, no_child, 0, 0.0});
      std::uint32_t middle;
      if (!split(nodes[0], middle)) return nodes;
      std::vector<Node> left, right;
      tbb::parallel_invoke([&] { left = build_subtree<ConcurrencyTag>(begin, middle); },
                           [&] { right = build_subtree<ConcurrencyTag>(middle, end); });
      nodes[0].left = 1;
      nodes[0].right = std::uint32_t(1 + left.size());
      for (const std::vector<Node>* part : {&left, &right}) {
        const std::uint32_t shift = std::uint32_t(nodes.size());
        for (Node node : *part) {
          if (node.left != no_child) {
            node.left += shift;
            node.right += shift;
          }
          nodes.push_back(node);
        }
      }
      return nodes;
    }
#endif
    nodes.reserve(2 * ((end - begin) / leaf_size + 1));
    build(begin, end, nodes);
    return nodes;
  }

  // Chooses the axis and the split of `node` (widest extent, median point)
  // and partitions its range; false if it stays a leaf.
  bool split(Node& node, std::uint32_t& middle)
  {
    const std::uint32_t begin = node.begin, end = node.end;
    if (end - begin <= leaf_size) return false;
    double lo[3] = {HUGE_VAL, HUGE_VAL, HUGE_VAL}, hi[3] = {-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
    for (std::uint32_t i = begin; i < end; ++i)
      for (int a = 0; a < 3; ++a) {
        lo[a] = std::min(lo[a], m_coordinates[m_order[i]][a]);
        hi[a] = std::max(hi[a], m_coordinates[m_order[i]][a]);
      }
    int axis = 0;
    for (int a = 1; a < 3; ++a)
      if (hi[a] - lo[a] > hi[axis] - lo[axis]) axis = a;
    if (!(hi[axis] > lo[axis])) return false; // all coincide: keep as a leaf
    middle = begin + (end - begin) / 2;
    std::nth_element(m_order.begin() + begin, m_order.begin() + middle, m_order.begin() + end,
                     [&](std::uint32_t a, std::uint32_t b) {
                       const double ca = m_coordinates[a][axis], cb = m_coordinates[b][axis];
                       return ca != cb ? ca < cb : a < b;
                     });
    // Left gets the coordinates below the split, right the others, so that a
    // query on the split plane descends first where the points on the plane
    // are.  With the ties at the median left on both sides, or on the wrong
    // one, a query on a plane of equal coordinates (the faces of a CAD part)
    // started far from its neighbours and visited a number of leaves growing
    // with the cloud: 640 a query on a 4M-point cube, against 20 at 100k.
    const auto coordinate = [&](std::uint32_t i) { return m_coordinates[i][axis]; };
    const auto first = m_order.begin() + begin, last = m_order.begin() + end;
    double value = coordinate(m_order[middle]);
    auto cut = std::partition(first, m_order.begin() + middle,
                              [&](std::uint32_t i) { return coordinate(i) < value; });
    if (cut == first) { // the median is the least value: the split goes above it
      cut = std::partition(m_order.begin() + middle, last,
                           [&](std::uint32_t i) { return !(value < coordinate(i)); });
      value = coordinate(*std::min_element(cut, last, [&](std::uint32_t a, std::uint32_t b) {
        return coordinate(a) < coordinate(b);
      }));
    }
    middle = std::uint32_t(cut - m_order.begin());
    node.axis = axis;
    node.split = value;
    return true;
  }

  // Appends the subtree over [begin, end) to `nodes`; returns its root.
  std::uint32_t build(std::uint32_t begin, std::uint32_t end, std::vector<Node>& nodes)
  {
    const std::uint32_t id = std::uint32_t(nodes.size());
    nodes.push_back(Node{begin, end, no_child, no_child, 0, 0.0});
    std::uint32_t middle;
    if (!split(nodes[id], middle)) return id;
    const std::uint32_t left = build(begin, middle, nodes);
    const std::uint32_t right = build(middle, end, nodes);
    nodes[id].left = left;
    nodes[id].right = right;
    return id;
  }

  // `best` is kept sorted (insertion is cheaper than a heap for these k).
  static void offer(const Neighbor& candidate, std::size_t k, std::vector<Neighbor>& best)
  {
    if (best.size() == k) {
      if (!(candidate < best.back())) return;
      best.pop_back();
    }
    std::size_t i = best.size();
    best.push_back(candidate);
    while (i > 0 && candidate < best[i - 1]) {
      best[i] = best[i - 1];
      --i;
    }
    best[i] = candidate;
  }

  // `offsets[a]`: how far the query lies outside the cell of the node along
  // axis a; `cell_distance2`, their sum of squares, is a lower bound of the
  // squared distances of the node's points (the incremental bound of Arya and
  // Mount).
  void search(std::uint32_t id, const std::array<double, 3>& q, std::size_t k, std::vector<Neighbor>& best,
              std::array<double, 3>& offsets, double cell_distance2) const
  {
    const Node& node = m_nodes[id];
    if (node.left == no_child) {
      for (std::uint32_t i = node.begin; i < node.end; ++i) {
        const std::array<double, 3>& p = m_sorted[i];
        const double dx = p[0] - q[0], dy = p[1] - q[1], dz = p[2] - q[2];
        offer(Neighbor(dx * dx + dy * dy + dz * dz, m_order[i]), k, best);
      }
      return;
    }
    const double delta = q[node.axis] - node.split;
    const std::uint32_t near = delta < 0 ? node.left : node.right;
    const std::uint32_t far = delta < 0 ? node.right : node.left;
    search(near, q, k, best, offsets, cell_distance2);
    const double old_offset = offsets[node.axis];
    const double far_distance2 = cell_distance2 - old_offset * old_offset + delta * delta;
    // Visit the far side if it may hold a point closer than (or as close as,
    // for ties by index) the current k-th.
    if (best.size() < k || far_distance2 <= best.back().first) {
      offsets[node.axis] = delta;
      search(far, q, k, best, offsets, far_distance2);
      offsets[node.axis] = old_offset;
    }
  }

  Coordinates m_coordinates;                    // by input index, during the build only
  Coordinates m_sorted;                         // by tree order
  Uninitialized_vector<std::uint32_t> m_order; // tree order -> input index
  std::vector<Node> m_nodes;
};

} // namespace internal
} // namespace Feature_curves
} // namespace CGAL

#endif // CGAL_FEATURE_CURVES_INTERNAL_POINT_KD_TREE_H
