// SPDX-License-Identifier: GPL-3.0-or-later
// The package's k-d tree, the default model of `NeighborSearch`.
#ifndef CGAL_FEATURE_CURVES_POINT_KD_TREE_SEARCH_H
#define CGAL_FEATURE_CURVES_POINT_KD_TREE_SEARCH_H

#include <CGAL/Feature_curves/internal/Point_kd_tree.h>
#include <CGAL/number_utils.h>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace CGAL {
namespace Feature_curves {

/*!
  \ingroup PkgFeatureCurvesPhase1Models
  \cgalModels `NeighborSearch`

  The default search: an exact k-d tree split at the median of the widest
  axis, with small leaves whose points are stored contiguously, and no
  allocation per query.  A query keeps the k best (squared distance, index)
  pairs in a sorted list, so ties go to the smaller index by construction.
*/
class Point_kd_tree_search
{
public:
  /// \cond SKIP_IN_MANUAL
  // The search structure over one point set, a model of `NeighborSearch::Tree`.
  template <class Point_3>
  class Tree
  {
  public:
    // Builds the tree over `points`, which must outlive it.
    template <class ConcurrencyTag>
    Tree(const std::vector<Point_3>& points, ConcurrencyTag tag) : m_points(&points), m_tree(points, tag)
    {
    }

    // The `min(k, n)` nearest points of `points[i]` into `row`.
    void nearest(std::size_t i, std::size_t k, std::vector<std::uint32_t>& row) const
    {
      thread_local std::vector<internal::Point_kd_tree::Neighbor> best;
      const Point_3& p = (*m_points)[i];
      m_tree.nearest({CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())}, k, best, row);
    }

    // The points in the order of the leaves.
    const internal::Uninitialized_vector<std::uint32_t>& order() const { return m_tree.order(); }

  private:
    const std::vector<Point_3>* m_points;
    internal::Point_kd_tree m_tree;
  };

  /// \endcond

  /// The tree over `points` (a model of `NeighborSearch::Tree`), built in
  /// parallel with `CGAL::Parallel_tag`.
  template <class ConcurrencyTag, class Point_3>
  Tree<Point_3> build(const std::vector<Point_3>& points) const
  {
    return Tree<Point_3>(points, ConcurrencyTag());
  }
};

} // namespace Feature_curves
} // namespace CGAL

#endif // CGAL_FEATURE_CURVES_POINT_KD_TREE_SEARCH_H
