// SPDX-License-Identifier: GPL-3.0-or-later
// Reads a user's point range through its point map into contiguous storage,
// checks it, and merges exact duplicates (which would otherwise fill the
// neighbourhoods of the fit with copies of one point).
#ifndef CGAL_FEATURE_CURVES_INTERNAL_INPUT_POINTS_H
#define CGAL_FEATURE_CURVES_INTERNAL_INPUT_POINTS_H

#include <CGAL/Feature_curves/Invalid_input_error.h>
#include <CGAL/Feature_curves/internal/Parallel_blocks.h>
#include <CGAL/property_map.h>
#include <CGAL/tags.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Feature_curves {
namespace internal {

template <class GeomTraits>
struct Input_points
{
  typedef typename GeomTraits::Point_3 Point_3;

  std::vector<Point_3> unique_points;      // distinct positions, in spatial (Morton) order
  std::vector<std::uint32_t> unique_index; // for each input point, its entry in unique_points
  std::size_t input_size() const { return unique_index.size(); }
};

template <class Point_3>
bool is_finite_point(const Point_3& p)
{
  return std::isfinite(CGAL::to_double(p.x())) && std::isfinite(CGAL::to_double(p.y())) &&
         std::isfinite(CGAL::to_double(p.z()));
}

// The Morton (Z-order) curve through a bounding box, 10 bits per axis: the
// key of a point is its position along it.  Equal points get equal keys.  The grid is
// coarse on purpose: with cells far wider than the rounding of coordinates,
// a translated or rounded copy of a cloud falls into the same cells, hence
// into the same order, and gives the same curves (the order still breaks
// ties); within a cell the coordinates decide.  A tiled run computes the
// keys of each tile's points in the frame of the whole cloud's box, so that
// they come in the order of a run on the whole cloud.
struct Morton_frame
{
  double lo[3] = {0, 0, 0}, scale[3] = {0, 0, 0};

  static constexpr double cells = double((1u << 10) - 1);

  // The frame of the box [lo, hi].
  static Morton_frame of_box(const double lo[3], const double hi[3])
  {
    Morton_frame f;
    for (int a = 0; a < 3; ++a) {
      f.lo[a] = lo[a];
      f.scale[a] = hi[a] > lo[a] ? cells / (hi[a] - lo[a]) : 0.0;
    }
    return f;
  }

  // Spreads the 21 low bits of v to every third bit.
  static std::uint64_t spread(std::uint64_t v)
  {
    v &= 0x1fffff;
    v = (v | v << 32) & 0x1f00000000ffffull;
    v = (v | v << 16) & 0x1f0000ff0000ffull;
    v = (v | v << 8) & 0x100f00f00f00f00full;
    v = (v | v << 4) & 0x10c30c30c30c30c3ull;
    v = (v | v << 2) & 0x1249249249249249ull;
    return v;
  }

  std::uint64_t key(double x, double y, double z) const
  {
    const double c[3] = {x, y, z};
    std::uint64_t k = 0;
    for (int a = 0; a < 3; ++a) {
      // min() keeps an overflowing difference (hi - lo beyond DBL_MAX) in range.
      const double cell = std::min(cells, (c[a] - lo[a]) * scale[a]);
      k |= spread(std::uint64_t(cell >= 0 ? cell : 0.0)) << a;
    }
    return k;
  }
};

// Each point's Morton key in the frame of the points' bounding box, paired
// with the point's index.
template <class ConcurrencyTag, class Point_3>
std::vector<std::pair<std::uint64_t, std::uint32_t>> morton_keyed(const std::vector<Point_3>& points)
{
  // The bounding box, by blocks then over the blocks (min and max are exact:
  // the same box in any order).
  const std::size_t block = 16384, blocks = (points.size() + block - 1) / block;
  std::vector<std::array<double, 6>> boxes(blocks);
  for_each_block<ConcurrencyTag>(points.size(), block, [&](std::size_t begin, std::size_t end) {
    std::array<double, 6> box = {HUGE_VAL, HUGE_VAL, HUGE_VAL, -HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
    for (std::size_t i = begin; i < end; ++i)
      for (int a = 0; a < 3; ++a) {
        box[a] = std::min(box[a], CGAL::to_double(points[i][a]));
        box[a + 3] = std::max(box[a + 3], CGAL::to_double(points[i][a]));
      }
    boxes[begin / block] = box;
  });
  double lo[3] = {HUGE_VAL, HUGE_VAL, HUGE_VAL}, hi[3] = {-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
  for (const auto& box : boxes)
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::min(lo[a], box[a]);
      hi[a] = std::max(hi[a], box[a + 3]);
    }
  const Morton_frame frame = Morton_frame::of_box(lo, hi);
  std::vector<std::pair<std::uint64_t, std::uint32_t>> keyed(points.size());
  for_each_block<ConcurrencyTag>(points.size(), block, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i)
      keyed[i] = {frame.key(CGAL::to_double(points[i].x()), CGAL::to_double(points[i].y()),
                            CGAL::to_double(points[i].z())),
                  std::uint32_t(i)};
  });
  return keyed;
}

// With Parallel_tag the sort runs in parallel, to the same result (the
// order is total).
template <class GeomTraits, class ConcurrencyTag = CGAL::Sequential_tag, class PointRange, class PointMap>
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
  // One sort both groups the duplicates and puts the distinct points in
  // spatial order (along a Morton curve), so that neighbours in space are
  // mostly neighbours in memory for every later phase.
  // (key, index) pairs, sorted in place: the keys are read from the array
  // being sorted, not looked up through the indices.
  std::vector<std::pair<std::uint64_t, std::uint32_t>> keyed = morton_keyed<ConcurrencyTag>(points);
  auto less = [&](const std::pair<std::uint64_t, std::uint32_t>& a, const std::pair<std::uint64_t, std::uint32_t>& b) {
    if (a.first != b.first) return a.first < b.first;
    const Point_3 &p = points[a.second], &q = points[b.second];
    if (p.x() != q.x()) return p.x() < q.x();
    if (p.y() != q.y()) return p.y() < q.y();
    if (p.z() != q.z()) return p.z() < q.z();
    return a.second < b.second;
  };
  sort_with<ConcurrencyTag>(keyed.begin(), keyed.end(), less);
  // Each block counts the groups that start in it, then writes its
  // representatives and indices from its offset.
  const std::size_t block = 16384;
  auto starts_group = [&](std::size_t i) {
    return i == 0 || points[keyed[i].second] != points[keyed[i - 1].second];
  };
  const std::vector<std::size_t> offset = block_offsets<ConcurrencyTag>(
    points.size(), block, [&](std::size_t begin, std::size_t end) {
      std::size_t count = 0;
      for (std::size_t i = begin; i < end; ++i) count += starts_group(i);
      return count;
    });

  Input_points<GeomTraits> result;
  result.unique_index.resize(points.size());
  result.unique_points.resize(offset.back());
  for_each_block<ConcurrencyTag>(points.size(), block, [&](std::size_t begin, std::size_t end) {
    std::size_t group = offset[begin / block];
    for (std::size_t i = begin; i < end; ++i) {
      if (starts_group(i)) result.unique_points[group++] = points[keyed[i].second];
      result.unique_index[keyed[i].second] = std::uint32_t(group - 1);
    }
  });
  return result;
}

} // namespace internal
} // namespace Feature_curves
} // namespace CGAL

#endif // CGAL_FEATURE_CURVES_INTERNAL_INPUT_POINTS_H
