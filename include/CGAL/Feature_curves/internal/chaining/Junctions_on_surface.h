// SPDX-License-Identifier: GPL-3.0-or-later
// The last step of the chainer, for callers that have the point cloud: the
// junctions that the chainer placed off the surface are moved back onto it.
#ifndef CGAL_FEATURE_CURVES_INTERNAL_CHAINING_JUNCTIONS_ON_SURFACE_H
#define CGAL_FEATURE_CURVES_INTERNAL_CHAINING_JUNCTIONS_ON_SURFACE_H

#include <CGAL/Kernel/global_functions.h>
#include <CGAL/squared_distance_3.h>
#include <CGAL/Feature_curves/Feature_curve_network.h>
#include <CGAL/Feature_curves/Principal_curvatures.h>
#include <CGAL/Feature_curves/internal/Point_grid.h>

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

namespace CGAL {
namespace Feature_curves {
namespace internal {
namespace chaining {

// The candidate points (phase 1) and a grid of them, of cell `radius`: what
// keep_junctions_on_surface() searches.  It does not depend on the curves,
// so that it can be built while the chainer runs.
template <class GT>
struct Candidate_grid
{
  std::vector<std::uint32_t> members;
  std::unique_ptr<const Point_grid<GT>> grid;

  // `points` must outlive the grid; `candidates[i]` is the type of point i.
  template <class ConcurrencyTag>
  void build(const std::vector<typename GT::Point_3>& points, const std::vector<Feature_type>& candidates,
             double radius)
  {
    for (std::uint32_t i = 0; i < candidates.size(); ++i)
      if (candidates[i] != Feature_type::NONE) members.push_back(i);
    if (!members.empty()) grid = std::make_unique<const Point_grid<GT>>(points, members, radius, ConcurrencyTag());
  }
};

// Run after Curve_chainer::run(), on its result `curves`: puts back on the
// surface the junctions farther than `radius` from every candidate point
// (`candidates`, built on `points`).  Rays of nearly parallel or bending
// ends can meet in the air, and no corner lies where the cloud has no
// crease.  Such a junction moves to its nearest candidate (the first in the
// order of the points among equally near ones), in `curves.junctions` and
// in every curve that ends there.  Returns the number of junctions moved.
template <class GT>
std::size_t keep_junctions_on_surface(const std::vector<typename GT::Point_3>& points,
                                      const Candidate_grid<GT>& candidates, double radius,
                                      Feature_curve_network<GT>& curves)
{
  typedef typename GT::Point_3 Point_3;
  const std::vector<std::uint32_t>& members = candidates.members;
  if (members.empty() || curves.junctions.empty()) return 0;
  const Point_grid<GT>& grid = *candidates.grid;
  std::size_t moved = 0;
  for (Point_3& junction : curves.junctions) {
    bool near = false;
    grid.for_each_in_ball(junction, radius, [&](std::size_t) { near = true; });
    if (near) continue;
    double best = HUGE_VAL;
    std::uint32_t nearest = members.front();
    for (std::uint32_t i : members) {
      const double d = CGAL::to_double(CGAL::squared_distance(points[i], junction));
      if (d < best) best = d, nearest = i;
    }
    const Point_3 old = junction;
    junction = points[nearest];
    for (auto& polyline : curves.polylines) {
      if (polyline.front() == old) polyline.front() = junction;
      if (polyline.back() == old) polyline.back() = junction;
    }
    ++moved;
  }
  return moved;
}

} // namespace chaining
} // namespace internal
} // namespace Feature_curves
} // namespace CGAL

#endif // CGAL_FEATURE_CURVES_INTERNAL_CHAINING_JUNCTIONS_ON_SURFACE_H
