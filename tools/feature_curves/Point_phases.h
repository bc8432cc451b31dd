// The last phase that each input point reached, for `--points` and for
// `--render-points phase`: from the labels of phases 1 and 2 and the final
// curves.
#ifndef FEATURE_CURVES_TOOL_POINT_PHASES_H
#define FEATURE_CURVES_TOOL_POINT_PHASES_H

#include "Types.h"

#include <CGAL/AABB_segment_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace feature_curves_tool {

/// The last phase that a point reached.
enum class Point_phase : std::uint8_t
{
  NONE = 0,          ///< not a candidate
  CANDIDATE = 1,     ///< a candidate of phase 1 that phase 2 rejected
  FEATURE_POINT = 2, ///< a feature point of phase 2 that no curve passes
  ON_CURVE = 3       ///< a feature point within omega of a curve of its type
};

/// The phase of each point, from the labels of phases 1 and 2 (one per point)
/// and the final curves: a feature point is on a curve when a curve of its type
/// passes within `omega` (the step and the reach of phase 3).
inline std::vector<Point_phase> classify_points(const Point_set& points,
                                                const std::vector<fc::Feature_type>& candidates,
                                                const std::vector<fc::Feature_type>& features,
                                                const std::vector<std::vector<Point_3>>& polylines,
                                                const std::vector<fc::Feature_type>& types, double omega)
{
  typedef Kernel::Segment_3 Segment;
  typedef std::vector<Segment>::const_iterator Iterator;
  typedef CGAL::AABB_segment_primitive<Kernel, Iterator> Primitive;
  typedef CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>> Tree;

  std::vector<Point_phase> phases(points.size(), Point_phase::NONE);
  std::size_t i = 0;
  for (auto it = points.begin(); it != points.end(); ++it, ++i) {
    if (i < features.size() && features[i] != fc::Feature_type::NONE) phases[i] = Point_phase::FEATURE_POINT;
    else if (i < candidates.size() && candidates[i] != fc::Feature_type::NONE) phases[i] = Point_phase::CANDIDATE;
  }
  for (fc::Feature_type type : {fc::Feature_type::RIDGE, fc::Feature_type::VALLEY}) {
    std::vector<Segment> segments;
    for (std::size_t k = 0; k < polylines.size() && k < types.size(); ++k)
      if (types[k] == type)
        for (std::size_t v = 1; v < polylines[k].size(); ++v)
          if (polylines[k][v - 1] != polylines[k][v]) segments.emplace_back(polylines[k][v - 1], polylines[k][v]);
    if (segments.empty()) continue;
    Tree tree(segments.begin(), segments.end());
    tree.accelerate_distance_queries();
    i = 0;
    for (auto it = points.begin(); it != points.end(); ++it, ++i)
      if (phases[i] == Point_phase::FEATURE_POINT && features[i] == type &&
          tree.squared_distance(points.point(*it)) <= omega * omega)
        phases[i] = Point_phase::ON_CURVE;
  }
  return phases;
}

} // namespace feature_curves_tool

#endif // FEATURE_CURVES_TOOL_POINT_PHASES_H
