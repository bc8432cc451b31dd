// Reads a user's point range through its point map into contiguous storage,
// checks it, and merges exact duplicates (which would otherwise fill the
// neighbourhoods of the fit with copies of one point).
#ifndef CGAL_FEATURE_CURVES_INTERNAL_INPUT_POINTS_H
#define CGAL_FEATURE_CURVES_INTERNAL_INPUT_POINTS_H

#include <CGAL/Feature_curves/Invalid_input_error.h>
#include <CGAL/property_map.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <string>
#include <vector>

namespace CGAL {
namespace Feature_curves {
namespace internal {

template <class GeomTraits>
struct Input_points
{
  typedef typename GeomTraits::Point_3 Point_3;

  std::vector<Point_3> unique_points;      // distinct positions, in order of first appearance
  std::vector<std::uint32_t> unique_index; // for each input point, its entry in unique_points
  std::size_t input_size() const { return unique_index.size(); }
};

template <class Point_3>
bool is_finite_point(const Point_3& p)
{
  return std::isfinite(CGAL::to_double(p.x())) && std::isfinite(CGAL::to_double(p.y())) &&
         std::isfinite(CGAL::to_double(p.z()));
}

template <class GeomTraits, class PointRange, class PointMap>
Input_points<GeomTraits> read_input_points(const PointRange& range, PointMap point_map)
{
  typedef typename GeomTraits::Point_3 Point_3;
  std::vector<Point_3> points;
  points.reserve(std::distance(range.begin(), range.end()));
  for (const auto& item : range) {
    const Point_3& p = get(point_map, item);
    if (!is_finite_point(p))
      throw Invalid_input_error("input point " + std::to_string(points.size()) +
                                " has a non-finite coordinate (NaN or infinity)");
    points.push_back(p);
  }
  if (points.empty()) throw Invalid_input_error("the input point range is empty");
  if (points.size() > std::size_t(std::numeric_limits<std::uint32_t>::max()))
    throw Invalid_input_error("more than 2^32 - 1 input points");

  // Sort indices lexicographically so that equal positions are adjacent; the
  // first occurrence in input order represents each group, which keeps the
  // output independent of the sort.
  std::vector<std::uint32_t> order(points.size());
  std::iota(order.begin(), order.end(), 0u);
  auto less = [&](std::uint32_t a, std::uint32_t b) {
    const Point_3 &p = points[a], &q = points[b];
    if (p.x() != q.x()) return p.x() < q.x();
    if (p.y() != q.y()) return p.y() < q.y();
    if (p.z() != q.z()) return p.z() < q.z();
    return a < b;
  };
  std::sort(order.begin(), order.end(), less);
  std::vector<std::uint32_t> representative(points.size());
  for (std::size_t i = 0; i < order.size();) {
    std::size_t j = i;
    while (j < order.size() && points[order[j]] == points[order[i]]) {
      representative[order[j]] = order[i];
      ++j;
    }
    i = j;
  }

  Input_points<GeomTraits> result;
  result.unique_index.resize(points.size());
  std::vector<std::uint32_t> unique_of(points.size(), std::numeric_limits<std::uint32_t>::max());
  for (std::size_t i = 0; i < points.size(); ++i) {
    const std::uint32_t r = representative[i];
    if (unique_of[r] == std::numeric_limits<std::uint32_t>::max()) {
      unique_of[r] = std::uint32_t(result.unique_points.size());
      result.unique_points.push_back(points[r]);
    }
    result.unique_index[i] = unique_of[r];
  }
  return result;
}

} // namespace internal
} // namespace Feature_curves
} // namespace CGAL

#endif // CGAL_FEATURE_CURVES_INTERNAL_INPUT_POINTS_H
