// SPDX-License-Identifier: GPL-3.0-or-later
// The k nearest neighbours of every point, found once by a model of
// `NeighborSearch` (exact search, ties to the smaller index) and kept for the
// fit, the normal orientation and the average spacing.
#ifndef CGAL_FEATURE_CURVES_INTERNAL_NEIGHBOR_GRAPH_H
#define CGAL_FEATURE_CURVES_INTERNAL_NEIGHBOR_GRAPH_H

#include <CGAL/Kernel/global_functions.h>
#include <CGAL/Feature_curves/Point_kd_tree_search.h>
#include <CGAL/Feature_curves/internal/Default_init_allocator.h>
#include <CGAL/Feature_curves/internal/Exact_sum.h>
#include <CGAL/Feature_curves/internal/Parallel_blocks.h>
#include <CGAL/Feature_curves/internal/Progress.h>
#include <CGAL/for_each.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace CGAL {
namespace Feature_curves {
namespace internal {

template <class GeomTraits>
class Neighbor_graph
{
public:
  typedef typename GeomTraits::FT FT;
  typedef typename GeomTraits::Point_3 Point_3;

  Neighbor_graph() = default;

  // Row i lists the k nearest points of point i by increasing distance, as
  // `search` finds them; the point itself comes first (points are distinct).
  // Returns false if the progress callback interrupted the search.
  template <class ConcurrencyTag, class NeighborSearch = Point_kd_tree_search>
  bool build(const std::vector<Point_3>& points, std::size_t k, Progress& progress,
             const NeighborSearch& search = NeighborSearch())
  {
    m_k = std::min(k, points.size());
    m_indices.clear();
    m_indices.resize(points.size() * m_k); // filled below, in parallel with Parallel_tag
    const auto store = [&](std::uint32_t i, const std::uint32_t* row) {
      std::copy(row, row + m_k, &m_indices[std::size_t(i) * m_k]);
    };
    return for_each_row<ConcurrencyTag>(points, m_k, progress, store, search);
  }

  // Calls f(i, row) for every point i, with row its k nearest points as
  // `build` stores them, without storing them: for a k too large to keep
  // (k times 4 bytes a point).  Returns false if the callback interrupted.
  template <class ConcurrencyTag, class F, class NeighborSearch = Point_kd_tree_search>
  static bool for_each_row(const std::vector<Point_3>& points, std::size_t k, Progress& progress, const F& f,
                           const NeighborSearch& search = NeighborSearch())
  {
    k = std::min(k, points.size());
    const auto tree = search.template build<ConcurrencyTag>(points);
    CGAL::for_each<ConcurrencyTag>(tree.order(), [&](std::uint32_t i) {
      if (!progress.advance()) return false;
      thread_local std::vector<std::uint32_t> found, row;
      tree.nearest(i, k, found);
      row.clear();
      row.push_back(i);
      for (std::size_t j = 0; j < found.size() && row.size() < k; ++j)
        if (found[j] != i) row.push_back(found[j]);
      f(i, row.data());
      return true;
    });
    return !progress.interrupted();
  }

  std::size_t k() const { return m_k; }
  std::size_t size() const { return m_k == 0 ? 0 : m_indices.size() / m_k; }
  const std::uint32_t* neighbors(std::size_t i) const { return &m_indices[i * m_k]; }

  // The average, over all points, of the distances to their `count` nearest
  // other points and to themselves (zero), as
  // `CGAL::compute_average_spacing(points, count)` defines it (for k > count).
  // The terms are computed in parallel with Parallel_tag, and summed
  // exactly (rounded once): the same value, to the last bit, with either tag
  // and when a tiled run sums the same terms tile by tile (the curves are
  // sensitive to it).
  template <class ConcurrencyTag = CGAL::Sequential_tag>
  FT average_spacing(const std::vector<Point_3>& points, std::size_t count = 6) const
  {
    if (m_k < 2 || count < 1) return FT(0);
    const std::vector<double> terms = spacing_terms<ConcurrencyTag>(points, count);
    Exact_sum sum;
    for (double t : terms) sum.add(t);
    return FT(sum.value() / double(size()));
  }

  // Each point's term of the average spacing: the sum of its distances to its
  // `count` nearest neighbours over count + 1 (zeros when the rows hold none).
  template <class ConcurrencyTag = CGAL::Sequential_tag>
  std::vector<double> spacing_terms(const std::vector<Point_3>& points, std::size_t count = 6) const
  {
    count = m_k > 0 ? std::min(count, m_k - 1) : 0;
    std::vector<double> terms(size(), 0.0);
    if (count < 1) return terms;
    for_each_block<ConcurrencyTag>(size(), 4096, [&](std::size_t begin, std::size_t end) {
      for (std::size_t i = begin; i < end; ++i) {
        double row = 0;
        for (std::size_t j = 1; j <= count; ++j)
          row += std::sqrt(CGAL::to_double((points[i] - points[neighbors(i)[j]]).squared_length()));
        terms[i] = row / double(count + 1);
      }
    });
    return terms;
  }

private:
  std::size_t m_k = 0;
  Uninitialized_vector<std::uint32_t> m_indices;
};

} // namespace internal
} // namespace Feature_curves
} // namespace CGAL

#endif // CGAL_FEATURE_CURVES_INTERNAL_NEIGHBOR_GRAPH_H
