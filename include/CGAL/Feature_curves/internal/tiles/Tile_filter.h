// SPDX-License-Identifier: GPL-3.0-or-later
// Phase 2 on one tile: the linearity test of the tile's own candidates,
// among the candidates of every tile within the correlation radius (their
// fits are exact, computed by their own tiles; their orientation is the
// one the orientation step chose), in the grid frame of the whole cloud's
// candidates, so that each neighbourhood is summed in the whole cloud's order.
#ifndef CGAL_FEATURE_CURVES_INTERNAL_TILES_TILE_FILTER_H
#define CGAL_FEATURE_CURVES_INTERNAL_TILES_TILE_FILTER_H

#include <CGAL/Feature_curves/Candidate_set.h>
#include <CGAL/Feature_curves/internal/Curvature_estimation.h>
#include <CGAL/Feature_curves/internal/Point_grid.h>
#include <CGAL/Feature_curves/internal/tiles/Tile_fit.h>
#include <CGAL/Feature_curves/internal/tiles/Tile_orientation.h>

#include <CGAL/for_each.h>

#include <vector>

namespace CGAL {
namespace Feature_curves {
namespace internal {
namespace tiles {

// A candidate's position and type, what the chainer's last step needs.
struct Typed_point
{
  double p[3];
  std::int32_t type;
  std::int32_t unused;
};

// The candidates of tile `t` (or of every tile meeting `box`, those inside
// it), flipped as the orientation step decided, at their local scale in a
// cloud of median local spacing `typical`, and labelled as
// select_feature_candidates() labels them.
inline std::vector<Curvature_record> flipped_candidates(const Tile_run_files& run, const Detection_parameters& p,
                                                        double typical, std::size_t t, const Box* box = nullptr)
{
  std::vector<Curvature_record> result;
  const std::vector<int> tiles = box ? run.plan.tiles_meeting(*box) : std::vector<int>{int(t)};
  for (int u : tiles) {
    const Fit_part part = load_fit_part(run, std::size_t(u), true);
    const std::vector<std::uint8_t> flips = load_flips(run, std::size_t(u));
    for (const Curvature_record& r : part.candidates) {
      if (box && std::size_t(u) != t && !box->contains(r.p)) continue;
      Principal_curvatures<Kernel> c;
      const Feature_type type = label_candidate(r, flips.at(r.piece) != 0, p, typical, c);
      if (type == Feature_type::NONE) continue;
      result.push_back(Curvature_record::of(r.point(), c, r.local_spacing, std::uint32_t(u), std::int32_t(type)));
    }
  }
  return result;
}

template <class ConcurrencyTag, class Policy>
void filter_tile(const Tile_run_files& run, std::size_t t, const Policy& policy)
{
  const Detection_parameters p = load_parameters(run.file("parameters.txt"));
  const Orientation_result orientation = Orientation_result::load(run);
  // The balls of the test are delta at the candidate's local scale wide.
  const double reach = p.correlation_radius * std::max(orientation.largest_scale[0], orientation.largest_scale[1]);
  const Box box = run.plan.tiles[t].expanded(reach * (1 + 1e-6));
  // `piece` now holds each candidate's tile.
  std::vector<Curvature_record> loaded = flipped_candidates(run, p, orientation.typical_spacing, t, &box);
  const Global_order order(run.plan.bounds);
  order.sort<ConcurrencyTag>(loaded, [](const Curvature_record& r) { return r.p; },
                             [](const Curvature_record&, const Curvature_record&) { return false; });
  std::vector<Point_3> points;
  std::vector<Principal_curvatures<Kernel>> curvatures;
  for (const Curvature_record& r : loaded) {
    points.push_back(r.point());
    curvatures.push_back(r.curvatures());
  }
  std::vector<char> feature(loaded.size(), 0);
  for (Feature_type type : {Feature_type::RIDGE, Feature_type::VALLEY}) {
    std::vector<std::uint32_t> members, own;
    for (std::uint32_t i = 0; i < loaded.size(); ++i) {
      if (loaded[i].type != std::int32_t(type)) continue;
      members.push_back(i);
      if (loaded[i].piece == t) own.push_back(i);
    }
    if (own.empty()) continue;
    const Box& all = orientation.boxes[type == Feature_type::RIDGE ? 0 : 1];
    const double cell = p.correlation_radius * orientation.largest_scale[type == Feature_type::RIDGE ? 0 : 1];
    const Grid_frame frame = Grid_frame::of_box(all.lo.data(), all.hi.data(), cell);
    const Candidate_set<Kernel> set(points, curvatures, members, p.correlation_radius, p.ellipsoid_ratio,
                                    p.correlation_threshold, p.neighbor_radius, frame);
    CGAL::for_each<ConcurrencyTag>(own, [&](std::uint32_t i) {
      feature[i] = CGAL::to_double(policy.linearity(i, set)) >= p.correlation_threshold;
      return true;
    });
  }
  std::vector<Curvature_record> features;
  std::vector<Typed_point> candidates;
  for (std::size_t i = 0; i < loaded.size(); ++i) {
    if (loaded[i].piece != t) continue;
    Typed_point c;
    for (int a = 0; a < 3; ++a) c.p[a] = loaded[i].p[a];
    c.type = loaded[i].type;
    c.unused = 0;
    candidates.push_back(c);
    if (feature[i]) features.push_back(loaded[i]);
  }
  Output_file out(run.file("filter", t, "bin"));
  out.write_vector(features);
  out.write_vector(candidates);
  out.commit();
}

inline void load_filter_part(const Tile_run_files& run, std::size_t t, std::vector<Curvature_record>* features,
                             std::vector<Typed_point>* candidates)
{
  Input_file in(run.file("filter", t, "bin"));
  std::vector<Curvature_record> f = in.read_vector<Curvature_record>();
  if (features) features->insert(features->end(), f.begin(), f.end());
  if (!candidates) return;
  std::vector<Typed_point> c = in.read_vector<Typed_point>();
  candidates->insert(candidates->end(), c.begin(), c.end());
}

} // namespace tiles
} // namespace internal
} // namespace Feature_curves
} // namespace CGAL

#endif // CGAL_FEATURE_CURVES_INTERNAL_TILES_TILE_FILTER_H
