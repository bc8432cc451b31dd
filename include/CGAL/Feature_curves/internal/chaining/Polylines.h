// SPDX-License-Identifier: GPL-3.0-or-later
// What every step of the chainer asks of the polylines it edits: lengths,
// closedness, the exact key of a point, moving an end, and dropping curves.
#ifndef CGAL_FEATURE_CURVES_INTERNAL_CHAINING_POLYLINES_H
#define CGAL_FEATURE_CURVES_INTERNAL_CHAINING_POLYLINES_H

#include <CGAL/Feature_curves/internal/chaining/Chaining_rules.h>
#include <CGAL/number_utils.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <utility>
#include <vector>

namespace CGAL {
namespace Feature_curves {
namespace internal {
namespace chaining {

// The coordinates of a point, compared lexicographically: curve ends meet
// only at identical points, and the steps visit those points in this order.
typedef std::array<double, 3> Point_key;

template <class Point_3>
Point_key point_key(const Point_3& p)
{
  return {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())};
}

template <class Vector_3>
double vector_length(const Vector_3& v)
{
  return std::sqrt(CGAL::to_double(v.squared_length()));
}

// A closed polyline has three vertices or more and front() == back().
template <class Point_3>
bool is_closed_polyline(const std::vector<Point_3>& p)
{
  return p.size() >= 3 && p.front() == p.back();
}

template <class Point_3>
double polyline_length(const std::vector<Point_3>& p)
{
  double l = 0;
  for (std::size_t i = 1; i < p.size(); ++i) l += vector_length(p[i] - p[i - 1]);
  return l;
}

// Moves the front or the back end of `p` onto `target`: the tip becomes the
// target when it lies within the tip snap distance (Chaining_rules) and `p`
// has three vertices or more; otherwise the target is added beyond the tip.
template <class Point_3>
void move_polyline_end(std::vector<Point_3>& p, bool at_back, const Point_3& target, double maximum_gap)
{
  Point_3& tip = at_back ? p.back() : p.front();
  if (vector_length(tip - target) <= Chaining_rules::tip_snap * maximum_gap && p.size() > 2) tip = target;
  else if (at_back) p.push_back(target);
  else p.insert(p.begin(), target);
}

// Keeps the curves c of `curves` (polylines and types) for which keep(c)
// holds, in their order, and returns the number dropped.  keep(c) sees
// curve c as it was: only curves before it have moved.
template <class Network, class Keep>
std::size_t keep_curves_if(Network& curves, const Keep& keep)
{
  const std::size_t n = curves.polylines.size();
  std::size_t kept = 0;
  for (std::size_t c = 0; c < n; ++c)
    if (keep(c)) {
      if (kept != c) curves.polylines[kept] = std::move(curves.polylines[c]); // not onto itself: that would empty it
      curves.types[kept++] = curves.types[c];
    }
  curves.polylines.resize(kept);
  curves.types.resize(kept);
  return n - kept;
}

} // namespace chaining
} // namespace internal
} // namespace Feature_curves
} // namespace CGAL

#endif // CGAL_FEATURE_CURVES_INTERNAL_CHAINING_POLYLINES_H
