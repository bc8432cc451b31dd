// SPDX-License-Identifier: GPL-3.0-or-later
// The points of a tile and its halo as the phases see them: distinct, in the
// order of the distinct points of the whole cloud (its Morton order over the
// whole bounding box, then the coordinates), so that every tie that the
// phases break by index is broken as on the whole cloud; with each point's
// clearance, the radius within which the loaded points are all the cloud's.
#ifndef CGAL_FEATURE_CURVES_INTERNAL_TILES_TILE_POINTS_H
#define CGAL_FEATURE_CURVES_INTERNAL_TILES_TILE_POINTS_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Feature_curves/internal/Input_points.h>
#include <CGAL/Feature_curves/internal/Parallel_blocks.h>
#include <CGAL/Feature_curves/internal/tiles/Tile_files.h>
#include <CGAL/Feature_curves/internal/tiles/Tile_plan.h>

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <tuple>
#include <vector>

namespace CGAL {
namespace Feature_curves {
namespace internal {
namespace tiles {

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef Kernel::Point_3 Point_3;
typedef Kernel::Vector_3 Vector_3;

// The order of the distinct points of the whole cloud: Morton key over its
// box, then x, y, z (as read_input_points sorts them).
struct Global_order
{
  Morton_frame frame;

  explicit Global_order(const Box& bounds) : frame(Morton_frame::of_box(bounds.lo.data(), bounds.hi.data())) {}

  std::uint64_t key(const double* p) const { return frame.key(p[0], p[1], p[2]); }
  std::uint64_t key(const Point_3& p) const { return frame.key(p.x(), p.y(), p.z()); }

  // Sorts `items` by the point `point_of(item)` gives, in the cloud's order;
  // `tie(a, b)` orders items at one position.
  template <class ConcurrencyTag, class Item, class PointOf, class Tie>
  void sort(std::vector<Item>& items, const PointOf& point_of, const Tie& tie) const
  {
    std::vector<std::pair<std::uint64_t, std::uint32_t>> keyed(items.size());
    for_each_block<ConcurrencyTag>(items.size(), 16384, [&](std::size_t begin, std::size_t end) {
      for (std::size_t i = begin; i < end; ++i) keyed[i] = {key(point_of(items[i])), std::uint32_t(i)};
    });
    sort_with<ConcurrencyTag>(keyed.begin(), keyed.end(), [&](const auto& a, const auto& b) {
      if (a.first != b.first) return a.first < b.first;
      const auto &p = point_of(items[a.second]), &q = point_of(items[b.second]);
      if (p[0] != q[0]) return p[0] < q[0];
      if (p[1] != q[1]) return p[1] < q[1];
      if (p[2] != q[2]) return p[2] < q[2];
      return tie(items[a.second], items[b.second]);
    });
    std::vector<Item> sorted;
    sorted.reserve(items.size());
    for (const auto& k : keyed) sorted.push_back(items[k.second]);
    items.swap(sorted);
  }
};

// A tile's points and those of its halo, distinct, in the cloud's order.
struct Tile_points
{
  std::vector<Point_3> points;
  std::vector<Vector_3> normals;          // the input's, when it has them
  std::vector<std::uint32_t> owner;       // the tile each point belongs to
  std::vector<std::uint64_t> record;      // its first record in the owner's files
  std::vector<std::uint32_t> item;        // that record's place in the region read
  std::vector<double> clearance;          // see Box::clearance
  std::vector<std::uint32_t> own_record_point; // for each record of the tile's own file, its point
  std::size_t own = 0;                    // points owned by the tile

  std::size_t size() const { return points.size(); }
  bool is_own(std::size_t i, std::size_t tile) const { return owner[i] == tile; }
};

// The distinct points of `region` (read around tile `tile` with the box
// `loaded`), in the order of the whole cloud.  Exact duplicates belong to one
// tile, and the first of them in its file (the first in the input) stands
// for them all, as on the whole cloud.
template <class ConcurrencyTag>
Tile_points make_tile_points(const Region& region, Record_layout layout, const Tile_plan& plan, std::size_t tile,
                             const Box& loaded)
{
  const Global_order order(plan.bounds);
  std::vector<std::uint32_t> items(region.size());
  std::iota(items.begin(), items.end(), 0u);
  auto point_of = [&](std::uint32_t i) { return &region.records[std::size_t(i) * layout.doubles]; };
  order.sort<ConcurrencyTag>(items, point_of, [&](std::uint32_t a, std::uint32_t b) {
    return std::make_pair(region.tile[a], region.record[a]) < std::make_pair(region.tile[b], region.record[b]);
  });
  Tile_points tp;
  std::uint64_t own_records = 0;
  for (std::size_t i = 0; i < region.size(); ++i)
    if (region.tile[i] == tile) own_records = std::max<std::uint64_t>(own_records, region.record[i] + 1);
  tp.own_record_point.assign(own_records, 0);
  const double* previous = nullptr;
  for (std::uint32_t i : items) {
    const double* p = point_of(i);
    const bool duplicate = previous && p[0] == previous[0] && p[1] == previous[1] && p[2] == previous[2];
    if (!duplicate) {
      tp.points.emplace_back(p[0], p[1], p[2]);
      if (layout.doubles == 6) tp.normals.emplace_back(p[3], p[4], p[5]);
      tp.owner.push_back(region.tile[i]);
      tp.record.push_back(region.record[i]);
      tp.item.push_back(i);
      tp.clearance.push_back(loaded.clearance(p, plan.bounds));
      tp.own += region.tile[i] == tile;
    }
    if (region.tile[i] == tile) tp.own_record_point[region.record[i]] = std::uint32_t(tp.points.size() - 1);
    previous = p;
  }
  return tp;
}

// Reads tile `tile` and the points of the other tiles within `halo` of its box.
template <class ConcurrencyTag>
Tile_points read_tile_points(const std::string& folder, const Tile_plan& plan, Record_layout layout, std::size_t tile,
                             double halo)
{
  const Box loaded = plan.tiles[tile].expanded(halo);
  return make_tile_points<ConcurrencyTag>(read_region(folder, plan, layout, tile, loaded), layout, plan, tile, loaded);
}

} // namespace tiles
} // namespace internal
} // namespace Feature_curves
} // namespace CGAL

#endif // CGAL_FEATURE_CURVES_INTERNAL_TILES_TILE_POINTS_H
