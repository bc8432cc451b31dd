// SPDX-License-Identifier: GPL-3.0-or-later
// A uniform grid over a subset of points, for the fixed-radius queries of the
// phases 2 and 3 (candidates and feature points are a few percent of the cloud,
// so a grid built per phase costs little and answers balls in O(1) cells).
#ifndef CGAL_FEATURE_CURVES_INTERNAL_POINT_GRID_H
#define CGAL_FEATURE_CURVES_INTERNAL_POINT_GRID_H

#include <CGAL/Kernel/global_functions.h>
#include <CGAL/Feature_curves/internal/Parallel_blocks.h>
#include <CGAL/number_utils.h>
#include <CGAL/tags.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <unordered_map>
#include <vector>

namespace CGAL {
namespace Feature_curves {
namespace internal {

// Where the cells of a grid lie: its origin (the low corner of the members'
// box) and the side of its cells.  A grid over part of a cloud given the
// frame of a grid over the whole cloud has the same cells, so that its balls
// list their points in the same order (a tiled run relies on it).
struct Grid_frame
{
  double origin[3] = {0, 0, 0};
  double cell = 1;

  // The frame of a grid of cells of `cell_size` over the box [lo, hi]: at
  // most 2^20 cells per axis, so that keys fit in 64 bits.
  static Grid_frame of_box(const double lo[3], const double hi[3], double cell_size)
  {
    Grid_frame f;
    double extent = 0;
    for (int a = 0; a < 3; ++a) {
      f.origin[a] = lo[a];
      extent = std::max(extent, hi[a] - lo[a]);
    }
    f.cell = std::max({cell_size, extent / double(1 << 20), 1e-300});
    return f;
  }
};

template <class GeomTraits>
class Point_grid
{
public:
  typedef typename GeomTraits::FT FT;
  typedef typename GeomTraits::Point_3 Point_3;

  // `members` are indices into `points`; `cell_size` is the typical query
  // radius.  With Parallel_tag the keys are computed and sorted in parallel
  // (the same grid).
  template <class ConcurrencyTag = CGAL::Sequential_tag>
  Point_grid(const std::vector<Point_3>& points, std::vector<std::uint32_t> members, FT cell_size,
             ConcurrencyTag tag = ConcurrencyTag())
    : m_points(points), m_members(std::move(members))
  {
    if (m_members.empty()) return;
    double lo[3], hi[3];
    members_box(lo, hi);
    build(Grid_frame::of_box(lo, hi, CGAL::to_double(cell_size)), hi, tag);
  }

  // The same in the cells of `frame`, whose origin must lie at or below
  // every member.
  template <class ConcurrencyTag = CGAL::Sequential_tag>
  Point_grid(const std::vector<Point_3>& points, std::vector<std::uint32_t> members, const Grid_frame& frame,
             ConcurrencyTag tag = ConcurrencyTag())
    : m_points(points), m_members(std::move(members))
  {
    if (m_members.empty()) return;
    double lo[3], hi[3];
    members_box(lo, hi);
    build(frame, hi, tag);
  }

  const std::vector<std::uint32_t>& members() const { return m_members; }

  // Calls f(i) for every member i with |p_i - center| <= radius, in a fixed order.
  template <class F>
  void for_each_in_ball(const Point_3& center, FT radius, F&& f) const
  {
    if (m_members.empty() || !(radius >= FT(0))) return;
    const double r = CGAL::to_double(radius), r2 = r * r;
    auto inside = [&](std::uint32_t i) {
      if (CGAL::to_double((m_points[i] - center).squared_length()) <= r2) f(i);
    };
    std::int64_t lo[3], hi[3];
    double cells = 1;
    for (int a = 0; a < 3; ++a) {
      const double c = CGAL::to_double(center[a]) - m_origin[a];
      lo[a] = std::int64_t(std::max(0.0, std::floor((c - r) / m_cell)));
      hi[a] = std::int64_t(std::min(double(m_last_cell[a]), std::floor((c + r) / m_cell)));
      if (lo[a] > hi[a]) return;
      cells *= double(hi[a] - lo[a] + 1);
    }
    // A ball much larger than the cells: scanning the members is cheaper.
    if (cells > double(m_members.size())) {
      for (std::uint32_t i : m_members) inside(i);
      return;
    }
    for (std::int64_t x = lo[0]; x <= hi[0]; ++x)
      for (std::int64_t y = lo[1]; y <= hi[1]; ++y)
        for (std::int64_t z = lo[2]; z <= hi[2]; ++z) {
          auto it = m_cells.find(key_of({x, y, z}));
          if (it == m_cells.end()) continue;
          for (std::uint32_t j = it->second.first; j < it->second.second; ++j) inside(m_members[j]);
        }
  }

private:
  static constexpr std::int64_t max_cell = (std::int64_t(1) << 21) - 1;

  void members_box(double lo[3], double hi[3]) const
  {
    for (int a = 0; a < 3; ++a) lo[a] = HUGE_VAL, hi[a] = -HUGE_VAL;
    for (std::uint32_t i : m_members)
      for (int a = 0; a < 3; ++a) {
        lo[a] = std::min(lo[a], coordinate(i, a));
        hi[a] = std::max(hi[a], coordinate(i, a));
      }
  }

  template <class ConcurrencyTag>
  void build(const Grid_frame& frame, const double hi[3], ConcurrencyTag)
  {
    for (int a = 0; a < 3; ++a) m_origin[a] = frame.origin[a];
    m_cell = frame.cell;
    for (int a = 0; a < 3; ++a)
      m_last_cell[a] = std::min<std::int64_t>(max_cell, std::int64_t((hi[a] - m_origin[a]) / m_cell));

    std::vector<std::pair<std::uint64_t, std::uint32_t>> keyed(m_members.size());
    for_each_block<ConcurrencyTag>(m_members.size(), 4096, [&](std::size_t begin, std::size_t end) {
      for (std::size_t j = begin; j < end; ++j) keyed[j] = {key_of(cell_of(m_points[m_members[j]])), m_members[j]};
    });
    sort_with<ConcurrencyTag>(keyed.begin(), keyed.end(), std::less<std::pair<std::uint64_t, std::uint32_t>>());
    // One entry per cell, not one look-up per member: on a grid of the whole
    // cloud (the crest locator's) the look-ups cost more than the sort.
    std::size_t cells = 0;
    for (std::size_t j = 0; j < keyed.size(); ++j) cells += j == 0 || keyed[j].first != keyed[j - 1].first;
    m_cells.reserve(cells);
    std::uint32_t first = 0;
    for (std::size_t j = 0; j < keyed.size(); ++j) {
      m_members[j] = keyed[j].second;
      if (j + 1 == keyed.size() || keyed[j + 1].first != keyed[j].first) {
        m_cells.emplace(keyed[j].first, std::make_pair(first, std::uint32_t(j + 1)));
        first = std::uint32_t(j + 1);
      }
    }
  }

  double coordinate(std::uint32_t i, int a) const { return CGAL::to_double(m_points[i][a]); }

  std::array<std::int64_t, 3> cell_of(const Point_3& p) const
  {
    std::array<std::int64_t, 3> c;
    for (int a = 0; a < 3; ++a)
      c[a] = std::min<std::int64_t>(max_cell, std::int64_t((CGAL::to_double(p[a]) - m_origin[a]) / m_cell));
    return c;
  }

  static std::uint64_t key_of(const std::array<std::int64_t, 3>& c)
  {
    return (std::uint64_t(c[0]) << 42) | (std::uint64_t(c[1]) << 21) | std::uint64_t(c[2]);
  }

  const std::vector<Point_3>& m_points;
  std::vector<std::uint32_t> m_members;
  double m_origin[3] = {0, 0, 0};
  std::int64_t m_last_cell[3] = {0, 0, 0};
  double m_cell = 1;
  std::unordered_map<std::uint64_t, std::pair<std::uint32_t, std::uint32_t>> m_cells;
};

} // namespace internal
} // namespace Feature_curves
} // namespace CGAL

#endif // CGAL_FEATURE_CURVES_INTERNAL_POINT_GRID_H
