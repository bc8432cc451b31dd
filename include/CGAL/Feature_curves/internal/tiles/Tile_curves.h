// SPDX-License-Identifier: GPL-3.0-or-later
// Phases 3 and 4 of a tiled run.  The feature points of all tiles (a few
// percent of the cloud) are gathered in the whole cloud's order and the
// curves grown through them at once, so that no curve stops at a tile's
// border; each tile then places on the crest the vertices that fall in it,
// from its points and those within omega (their normals from phase 1,
// flipped as the orientation step decided), in the grid frame of the whole
// cloud; the chainer runs on all the curves, with the candidates of all
// tiles for its last step.  Each is what detect_feature_curves() computes,
// to the last bit, from the same feature points and normals.
#ifndef CGAL_FEATURE_CURVES_INTERNAL_TILES_TILE_CURVES_H
#define CGAL_FEATURE_CURVES_INTERNAL_TILES_TILE_CURVES_H

#include <CGAL/Feature_curves/Feature_curve_network.h>
#include <CGAL/Feature_curves/chain_feature_curves.h>
#include <CGAL/Feature_curves/grow_feature_curves.h>
#include <CGAL/Feature_curves/internal/Crease_locator.h>
#include <CGAL/Feature_curves/internal/Point_grid.h>
#include <CGAL/Feature_curves/internal/tiles/Tile_filter.h>
#include <CGAL/Feature_curves/internal/tiles/Tile_orientation.h>

#include <array>
#include <cmath>
#include <map>
#include <vector>

namespace CGAL {
namespace Feature_curves {
namespace internal {
namespace tiles {

typedef Feature_curve_network<Kernel> Network;

// The grown polylines with the omega of each vertex (`radii`).
inline void save_polylines(const std::string& path, const Network& n, const std::vector<std::vector<double>>& radii)
{
  std::vector<std::uint64_t> sizes;
  std::vector<std::int32_t> types;
  std::vector<double> coordinates, omegas;
  for (std::size_t c = 0; c < n.polylines.size(); ++c) {
    sizes.push_back(n.polylines[c].size());
    types.push_back(std::int32_t(n.types[c]));
    for (const Point_3& q : n.polylines[c]) coordinates.insert(coordinates.end(), {q.x(), q.y(), q.z()});
    omegas.insert(omegas.end(), radii[c].begin(), radii[c].end());
  }
  Output_file out(path);
  out.write_vector(sizes);
  out.write_vector(types);
  out.write_vector(coordinates);
  out.write_vector(omegas);
  out.commit();
}

inline Network load_polylines(const std::string& path, std::vector<std::vector<double>>* radii = nullptr)
{
  Input_file in(path);
  const std::vector<std::uint64_t> sizes = in.read_vector<std::uint64_t>();
  const std::vector<std::int32_t> types = in.read_vector<std::int32_t>();
  const std::vector<double> coordinates = in.read_vector<double>();
  const std::vector<double> omegas = in.read_vector<double>();
  Network n;
  std::size_t at = 0;
  if (radii) radii->clear();
  for (std::size_t c = 0; c < sizes.size(); ++c) {
    n.types.push_back(Feature_type(types[c]));
    n.polylines.emplace_back();
    if (radii)
      radii->emplace_back(omegas.begin() + std::ptrdiff_t(at / 3), omegas.begin() + std::ptrdiff_t(at / 3 + sizes[c]));
    for (std::uint64_t i = 0; i < sizes[c]; ++i, at += 3)
      n.polylines.back().emplace_back(coordinates[at], coordinates[at + 1], coordinates[at + 2]);
  }
  return n;
}

// The counts of phases 1 to 3 over all tiles.
struct Grown_counts
{
  std::size_t candidates = 0, feature_points = 0, polylines = 0;
};

// Phase 3's growing on the feature points of every tile, saved as grown.bin.
template <class ConcurrencyTag>
Grown_counts grow_tiled(const Tile_run_files& run)
{
  const Detection_parameters p = load_parameters(run.file("parameters.txt"));
  std::vector<Curvature_record> features;
  std::vector<Typed_point> candidates;
  Grown_counts counts;
  for (std::size_t t = 0; t < run.plan.size(); ++t) {
    candidates.clear();
    load_filter_part(run, t, &features, &candidates);
    counts.candidates += candidates.size();
  }
  const Global_order order(run.plan.bounds);
  order.sort<ConcurrencyTag>(features, [](const Curvature_record& r) { return r.p; },
                             [](const Curvature_record&, const Curvature_record&) { return false; });
  std::vector<Point_3> points;
  std::vector<Principal_curvatures<Kernel>> curvatures;
  std::vector<Feature_type> labels;
  for (const Curvature_record& r : features) {
    points.push_back(r.point());
    curvatures.push_back(r.curvatures());
    labels.push_back(Feature_type(r.type));
  }
  std::vector<std::vector<double>> radii;
  const Network grown = grow_polylines<ConcurrencyTag>(points, curvatures, labels, p.neighbor_radius, radii);
  save_polylines(run.file("grown.bin"), grown, radii);
  counts.feature_points = features.size();
  counts.polylines = grown.polylines.size();
  return counts;
}

// The points of `region` within `radius` of one of the vertices `mine` of
// `curves`: all that the crest of those vertices reads (their order kept).
inline Region near_vertices(const Region& region, Record_layout layout, const Network& curves,
                            const std::vector<std::pair<std::uint32_t, std::uint32_t>>& mine, double radius)
{
  auto cell_of = [radius](const double* p) {
    std::array<std::int64_t, 3> c;
    for (int a = 0; a < 3; ++a) c[std::size_t(a)] = std::int64_t(std::floor(p[a] / radius));
    return c;
  };
  std::map<std::array<std::int64_t, 3>, std::vector<std::array<double, 3>>> cells;
  for (const auto& [c, i] : mine) {
    const Point_3& q = curves.polylines[c][i];
    const std::array<double, 3> v = {q.x(), q.y(), q.z()};
    cells[cell_of(v.data())].push_back(v);
  }
  Region kept;
  const std::size_t extra = region.size() ? region.extra.size() / region.size() : 0;
  for (std::size_t i = 0; i < region.size(); ++i) {
    const double* p = &region.records[i * layout.doubles];
    const std::array<std::int64_t, 3> c = cell_of(p);
    bool near = false;
    for (std::int64_t dx = -1; dx <= 1 && !near; ++dx)
      for (std::int64_t dy = -1; dy <= 1 && !near; ++dy)
        for (std::int64_t dz = -1; dz <= 1 && !near; ++dz) {
          const auto found = cells.find({c[0] + dx, c[1] + dy, c[2] + dz});
          if (found == cells.end()) continue;
          for (const auto& v : found->second) {
            const double d2 = (p[0] - v[0]) * (p[0] - v[0]) + (p[1] - v[1]) * (p[1] - v[1]) + (p[2] - v[2]) * (p[2] - v[2]);
            if (d2 <= radius * radius) {
              near = true;
              break;
            }
          }
        }
    if (!near) continue;
    kept.records.insert(kept.records.end(), p, p + layout.doubles);
    kept.tile.push_back(region.tile[i]);
    kept.record.push_back(region.record[i]);
    kept.extra.insert(kept.extra.end(), region.extra.begin() + std::ptrdiff_t(i * extra),
                      region.extra.begin() + std::ptrdiff_t((i + 1) * extra));
  }
  return kept;
}

// Places on the crest the grown vertices that lie in tile `t`.
template <class ConcurrencyTag>
void crest_tile(const Tile_run_files& run, std::size_t t)
{
  std::vector<std::vector<double>> radii;
  const Network grown = load_polylines(run.file("grown.bin"), &radii);
  // The locator's grid has cells of the largest omega of all vertices, as on the whole cloud.
  const double radius = largest_radius(radii);
  std::vector<std::pair<std::uint32_t, std::uint32_t>> mine;
  for (std::size_t c = 0; c < grown.polylines.size(); ++c)
    for (std::size_t i = 0; i < grown.polylines[c].size(); ++i) {
      const Point_3& q = grown.polylines[c][i];
      const double xyz[3] = {q.x(), q.y(), q.z()};
      if (std::size_t(run.plan.tile_of(xyz)) == t) mine.emplace_back(std::uint32_t(c), std::uint32_t(i));
    }
  std::vector<Placed_vertex> placed_vertices;
  if (!mine.empty() && radius > 0) {
    const Box loaded = run.plan.tiles[t].expanded(radius * (1 + 1e-6));
    const Region region = near_vertices(
      read_region(run.folder, run.plan, run.layout, t, loaded, "fit", "normals", sizeof(Normal_record)), run.layout,
      grown, mine, radius * (1 + 1e-6));
    const Tile_points tp = make_tile_points<ConcurrencyTag>(region, run.layout, run.plan, t, loaded);
    std::vector<std::vector<std::uint8_t>> flips(run.plan.size());
    for (int u : run.plan.tiles_meeting(loaded)) flips[std::size_t(u)] = load_flips(run, std::size_t(u));
    std::vector<Principal_curvatures<Kernel>> curvatures(tp.size());
    for (std::size_t i = 0; i < tp.size(); ++i) {
      Normal_record r;
      std::memcpy(&r, &region.extra[std::size_t(tp.item[i]) * sizeof(Normal_record)], sizeof r);
      if (r.piece == no_piece) continue;
      const double sign = flips[tp.owner[i]].at(r.piece) ? -1.0 : 1.0;
      curvatures[i].valid = true;
      curvatures[i].normal = Vector_3(r.n[0], r.n[1], r.n[2]);
      if (sign < 0) curvatures[i].normal = -curvatures[i].normal;
    }
    const Grid_frame frame = Grid_frame::of_box(run.plan.bounds.lo.data(), run.plan.bounds.hi.data(), radius);
    const Crease_locator<Kernel> locator(tp.points, curvatures, radius, frame, ConcurrencyTag());
    std::vector<std::vector<Point_3>> placed = grown.polylines;
    place_on_crests<ConcurrencyTag>(locator, grown.polylines, grown.types, radii, mine, placed);
    for (const auto& [c, i] : mine) {
      const Point_3& q = placed[c][i];
      placed_vertices.push_back(Placed_vertex{c, i, {q.x(), q.y(), q.z()}});
    }
  }
  Output_file out(run.file("crest", t, "bin"));
  out.write_vector(placed_vertices);
  out.commit();
}

// Phase 4 on the placed curves, with the candidates of every tile.
template <class ConcurrencyTag>
Network chain_tiled(const Tile_run_files& run)
{
  const Detection_parameters p = load_parameters(run.file("parameters.txt"));
  Network curves = load_polylines(run.file("grown.bin"));
  std::vector<Typed_point> candidates;
  std::size_t features = 0;
  for (std::size_t t = 0; t < run.plan.size(); ++t) {
    Input_file in(run.file("crest", t, "bin"));
    for (const Placed_vertex& v : in.read_vector<Placed_vertex>())
      curves.polylines.at(v.curve).at(v.vertex) = Point_3(v.p[0], v.p[1], v.p[2]);
    std::vector<Curvature_record> tile_features;
    load_filter_part(run, t, &tile_features, &candidates);
    features += tile_features.size();
  }
  const Global_order order(run.plan.bounds);
  order.sort<ConcurrencyTag>(candidates, [](const Typed_point& r) { return r.p; },
                             [](const Typed_point&, const Typed_point&) { return false; });
  std::vector<Point_3> points;
  std::vector<Feature_type> types;
  for (const Typed_point& c : candidates) {
    points.emplace_back(c.p[0], c.p[1], c.p[2]);
    types.push_back(Feature_type(c.type));
  }
  curves.statistics.grown_polylines = curves.polylines.size();
  curves.statistics.candidates = candidates.size();
  curves.statistics.feature_points = features;
  chain_on_surface<ConcurrencyTag>(points, types, p, curves);
  curves.statistics.parameters = p;
  return curves;
}

} // namespace tiles
} // namespace internal
} // namespace Feature_curves
} // namespace CGAL

#endif // CGAL_FEATURE_CURVES_INTERNAL_TILES_TILE_CURVES_H
