// SPDX-License-Identifier: GPL-3.0-or-later
// What a `CorrelationNeighborhood` policy sees of the candidates of phase 2.
#ifndef CGAL_FEATURE_CURVES_CANDIDATE_SET_H
#define CGAL_FEATURE_CURVES_CANDIDATE_SET_H

#include <CGAL/Feature_curves/Principal_curvatures.h>
#include <CGAL/Feature_curves/internal/Point_grid.h>

#include <algorithm>
#include <cstdint>
#include <vector>

namespace CGAL {
namespace Feature_curves {

/*!
  \ingroup PkgFeatureCurvesRef
  The candidates of one type (ridges or valleys) and the parameters of phase 2,
  as a `CorrelationNeighborhood` policy queries them.  Indices are those of the
  distinct points in the order in which the package processes them (exact
  duplicates merged, spatially sorted), not those of the user's range: a
  policy reads positions and curvatures through `point()` and `curvatures()`.
*/
template <class GeomTraits>
class Candidate_set
{
public:
  /// The geometric traits class (a CGAL kernel).
  typedef GeomTraits Geom_traits;
  /// Number type of the traits.
  typedef typename GeomTraits::FT FT;
  /// Point type of the traits.
  typedef typename GeomTraits::Point_3 Point_3;
  /// Vector type of the traits.
  typedef typename GeomTraits::Vector_3 Vector_3;

  /// Neighbourhoods with fewer points than this are not linear (linearity 0).
  static constexpr std::size_t minimum_neighborhood_size = 5;

  /// The candidates `members` (indices into `points`, all of one type) and the
  /// parameters of phase 2 at the average spacing; `points` and
  /// `curvatures` must outlive the set.
  Candidate_set(const std::vector<Point_3>& points,
                const std::vector<Principal_curvatures<GeomTraits>>& curvatures,
                std::vector<std::uint32_t> members, FT correlation_radius, FT ellipsoid_ratio,
                FT correlation_threshold, FT neighbor_radius)
    : m_points(points), m_curvatures(curvatures),
      m_grid(points, members, correlation_radius * largest_scale(curvatures, members)),
      m_radius(correlation_radius), m_ratio(ellipsoid_ratio), m_threshold(correlation_threshold),
      m_neighbor_radius(neighbor_radius)
  {}

  /// \cond
  // The same with its grid in `frame` (a tiled run gives each tile the frame
  // of the whole cloud's candidates, so that balls list them in its order).
  Candidate_set(const std::vector<Point_3>& points,
                const std::vector<Principal_curvatures<GeomTraits>>& curvatures,
                std::vector<std::uint32_t> members, FT correlation_radius, FT ellipsoid_ratio,
                FT correlation_threshold, FT neighbor_radius, const internal::Grid_frame& frame)
    : m_points(points), m_curvatures(curvatures),
      m_grid(points, std::move(members), frame),
      m_radius(correlation_radius), m_ratio(ellipsoid_ratio), m_threshold(correlation_threshold),
      m_neighbor_radius(neighbor_radius)
  {}
  /// \endcond

  /// Position of point `i`.
  const Point_3& point(std::size_t i) const { return m_points[i]; }
  /// Curvatures and directions of point `i` (phase 1).
  const Principal_curvatures<GeomTraits>& curvatures(std::size_t i) const { return m_curvatures[i]; }
  /// Calls `f(j)` for every candidate `j` of this set with |p_j - center| <= radius.
  template <class F>
  void for_each_in_ball(const Point_3& center, FT radius, F&& f) const
  {
    m_grid.for_each_in_ball(center, radius, std::forward<F>(f));
  }
  /// The candidates of this set.
  const std::vector<std::uint32_t>& members() const { return m_grid.members(); }

  FT correlation_radius() const { return m_radius; }      ///< delta at the average spacing
  FT ellipsoid_ratio() const { return m_ratio; }          ///< c
  FT correlation_threshold() const { return m_threshold; } ///< sigma_min
  FT neighbor_radius() const { return m_neighbor_radius; } ///< omega at the average spacing
  /// delta at candidate `i`, at its local scale (`Principal_curvatures::local_scale`).
  FT correlation_radius(std::size_t i) const { return m_radius * m_curvatures[i].local_scale; }
  /// omega at candidate `i`, at its local scale.
  FT neighbor_radius(std::size_t i) const { return m_neighbor_radius * m_curvatures[i].local_scale; }

private:
  static FT largest_scale(const std::vector<Principal_curvatures<GeomTraits>>& curvatures,
                          const std::vector<std::uint32_t>& members)
  {
    FT largest = FT(1);
    for (std::uint32_t i : members) largest = (std::max)(largest, curvatures[i].local_scale);
    return largest;
  }

  const std::vector<Point_3>& m_points;
  const std::vector<Principal_curvatures<GeomTraits>>& m_curvatures;
  internal::Point_grid<GeomTraits> m_grid;
  FT m_radius, m_ratio, m_threshold, m_neighbor_radius;
};

} // namespace Feature_curves
} // namespace CGAL

#endif // CGAL_FEATURE_CURVES_CANDIDATE_SET_H
