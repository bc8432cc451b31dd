// SPDX-License-Identifier: GPL-3.0-or-later
// CGAL's `Orthogonal_k_neighbor_search` as a model of `NeighborSearch`.
#ifndef CGAL_FEATURE_CURVES_ORTHOGONAL_NEIGHBOR_SEARCH_H
#define CGAL_FEATURE_CURVES_ORTHOGONAL_NEIGHBOR_SEARCH_H

#include <CGAL/Kernel_traits.h>
#include <CGAL/Orthogonal_k_neighbor_search.h>
#include <CGAL/Search_traits_3.h>
#include <CGAL/Search_traits_adapter.h>
#include <CGAL/number_utils.h>
#include <CGAL/property_map.h>

#include <boost/iterator/counting_iterator.hpp>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace CGAL {
namespace Feature_curves {

/*!
  \ingroup PkgFeatureCurvesPhase1Models
  \cgalModels `NeighborSearch`

  CGAL's exact search: a `CGAL::Kd_tree` of the indices of the points with
  `CGAL::Search_traits_3` (through `CGAL::Search_traits_adapter`), queried by
  `CGAL::Orthogonal_k_neighbor_search` (exact, sorted).  CGAL chooses freely
  among points tied at the k-th distance; to obey the tie rule of
  `NeighborSearch`, a query asks for more points until the farthest returned
  is strictly farther than the k-th, then sorts them by (squared distance,
  index) and keeps k.
*/
class Orthogonal_neighbor_search
{
public:
  /// \cond SKIP_IN_MANUAL
  // The search structure over one point set, a model of `NeighborSearch::Tree`.
  template <class Point_3>
  class Tree
  {
    typedef typename CGAL::Kernel_traits<Point_3>::Kernel Kernel;
    typedef CGAL::Search_traits_3<Kernel> Base_traits;
    typedef typename CGAL::Pointer_property_map<Point_3>::const_type Point_map;
    typedef CGAL::Search_traits_adapter<std::size_t, Point_map, Base_traits> Traits;
    typedef CGAL::Orthogonal_k_neighbor_search<Traits> Search;
    typedef typename Search::Distance Distance;
    typedef typename Search::Tree Kd_tree;

  public:
    // Builds the tree over `points`, which must outlive it.
    template <class ConcurrencyTag>
    Tree(const std::vector<Point_3>& points, ConcurrencyTag)
      : m_points(&points),
        m_map(CGAL::make_property_map(points)),
        m_tree(boost::counting_iterator<std::size_t>(0), boost::counting_iterator<std::size_t>(points.size()),
               typename Kd_tree::Splitter(), Traits(m_map))
    {
      if (!points.empty()) m_tree.template build<ConcurrencyTag>();
      m_order.assign(m_tree.begin(), m_tree.end());
    }

    // The `min(k, n)` nearest points of `points[i]` into `row`.
    void nearest(std::size_t i, std::size_t k, std::vector<std::uint32_t>& row) const
    {
      thread_local std::vector<std::pair<double, std::uint32_t>> found;
      const std::size_t n = m_points->size();
      k = std::min(k, n);
      row.clear();
      if (k == 0) return;
      // Ask for m > k points until the m-th lies strictly beyond the k-th:
      // then every point tied with the k-th is among them.
      for (std::size_t m = std::min(n, k + 1);; m = std::min(n, 2 * m)) {
        search((*m_points)[i], m, found);
        if (m == n || found.back().first > found[k - 1].first) break;
      }
      std::sort(found.begin(), found.end());
      for (std::size_t j = 0; j < k; ++j) row.push_back(found[j].second);
    }

    // The points in the order of CGAL's tree.
    const std::vector<std::uint32_t>& order() const { return m_order; }

  private:
    // The m nearest points of q, sorted by distance as CGAL returns them.
    void search(const Point_3& q, std::size_t m, std::vector<std::pair<double, std::uint32_t>>& found) const
    {
      found.clear();
      const Search search(m_tree, q, static_cast<unsigned int>(m), 0, true, Distance(m_map), true);
      for (const auto& item : search)
        found.emplace_back(CGAL::to_double(item.second), static_cast<std::uint32_t>(item.first));
    }

    const std::vector<Point_3>* m_points;
    Point_map m_map;
    Kd_tree m_tree;
    std::vector<std::uint32_t> m_order;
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

#endif // CGAL_FEATURE_CURVES_ORTHOGONAL_NEIGHBOR_SEARCH_H
