// SPDX-License-Identifier: GPL-3.0-or-later
// The orientation of a tiled cloud without normals: each tile oriented its
// pieces (connected parts of its neighbour graph) along its own spanning
// tree, each from its highest point, so a piece may be flipped as a whole
// against the whole cloud's orientation.  Where two tiles' loaded points
// overlap, both computed the same fits for the same points (the votes): the
// normals agree or are opposite, exactly.  The pieces are the nodes of a
// graph whose edges weigh the votes (+1 agree, -1 opposite); a maximum
// spanning forest of it by |weight| fixes the relative signs, and in each
// of its trees the piece holding the highest point (as on the whole cloud,
// whose spanning tree starts there facing +z) keeps its sign.  With the
// user's normals every tile is oriented by them and nothing flips.
#ifndef CGAL_FEATURE_CURVES_INTERNAL_TILES_TILE_ORIENTATION_H
#define CGAL_FEATURE_CURVES_INTERNAL_TILES_TILE_ORIENTATION_H

#include <CGAL/Feature_curves/internal/Curvature_estimation.h>
#include <CGAL/Feature_curves/internal/Local_scale.h>
#include <CGAL/Feature_curves/internal/tiles/Tile_fit.h>
#include <CGAL/Feature_curves/internal/tiles/Tile_records.h>

#include <algorithm>
#include <cstdint>
#include <map>
#include <numeric>
#include <queue>
#include <tuple>
#include <vector>

namespace CGAL {
namespace Feature_curves {
namespace internal {
namespace tiles {

// What the orientation step decided, and how well the votes agreed with it.
struct Orientation_summary
{
  std::uint64_t pieces = 0, flipped = 0, votes = 0, votes_against = 0;
};

// The median local spacing of the cloud, over the own points of every tile
// (0 without the local scale).
inline double typical_spacing(const Tile_run_files& run, const Detection_parameters& p)
{
  if (!p.local_scale) return 0;
  std::vector<double> all;
  std::uint64_t points = 0;
  for (std::uint64_t c : run.plan.counts) points += c;
  all.reserve(std::size_t(points));
  for (std::size_t t = 0; t < run.plan.size(); ++t) {
    const std::vector<double> own = read_file<double>(run.file("fit", t, "spacings"));
    all.insert(all.end(), own.begin(), own.end());
  }
  return all.empty() ? 0 : median_of(all);
}

// The curvatures of candidate `r` flipped by `flip` and at its local scale
// in a cloud of median local spacing `typical`, and its type as
// select_feature_candidates() labels it at the local scale (NONE if neither).
inline Feature_type label_candidate(const Curvature_record& r, bool flip, const Detection_parameters& p,
                                    double typical, Principal_curvatures<Kernel>& c)
{
  c = r.curvatures();
  if (flip) flip_orientation(c);
  c.local_scale = scale_of_spacing(r.local_spacing, typical);
  const double k = c.feature_curvature() * c.local_scale;
  return k > p.ridge_threshold ? Feature_type::RIDGE : k < p.valley_threshold ? Feature_type::VALLEY : Feature_type::NONE;
}

// The flips of every tile's pieces, written as orient_t.flips; the boxes of
// the candidates of each type once flipped (the frames of phase 2's grids),
// the largest local scale of each type (their cells are delta times it,
// as Candidate_set makes them) and the median local spacing as
// candidate_boxes.bin.
inline Orientation_summary orient_tiles(const Tile_run_files& run, const Detection_parameters& p)
{
  const std::size_t tiles = run.plan.size();
  std::vector<Fit_part> parts(tiles);
  std::vector<std::size_t> first(tiles + 1, 0);
  for (std::size_t t = 0; t < tiles; ++t) {
    parts[t] = load_fit_part(run, t, false);
    first[t + 1] = first[t] + parts[t].pieces.size();
  }
  const std::size_t nodes = first[tiles];
  Orientation_summary summary;
  summary.pieces = nodes;
  std::vector<char> flip(nodes, 0);

  if (!run.plan.has_normals) {
    // The votes, summed per pair of pieces.
    std::map<std::pair<std::size_t, std::size_t>, long long> weight;
    for (std::size_t b = 0; b < tiles; ++b) {
      std::vector<Vote_record> votes = parts[b].votes;
      std::sort(votes.begin(), votes.end(), [](const Vote_record& x, const Vote_record& y) {
        return std::make_pair(x.owner, x.record) < std::make_pair(y.owner, y.record);
      });
      std::unique_ptr<Input_file> file;
      std::uint32_t open = no_piece;
      for (const Vote_record& v : votes) {
        if (v.owner != open) {
          file = std::make_unique<Input_file>(run.file("fit", v.owner, "normals"));
          open = v.owner;
        }
        Normal_record theirs;
        file->read_at(v.record * sizeof(Normal_record), &theirs, sizeof theirs);
        if (theirs.piece == no_piece || parts[b].pieces[v.piece].own_points == 0) continue;
        const double dot = theirs.n[0] * v.n[0] + theirs.n[1] * v.n[1] + theirs.n[2] * v.n[2];
        std::size_t u = first[b] + v.piece, w = first[v.owner] + theirs.piece;
        if (u > w) std::swap(u, w);
        weight[{u, w}] += dot >= 0 ? 1 : -1;
        ++summary.votes;
      }
    }
    // The maximum spanning forest by |weight| (ties by the pair), with the
    // sign of each tree edge.
    std::vector<std::tuple<long long, std::size_t, std::size_t>> edges;
    for (const auto& e : weight)
      if (e.second != 0) edges.emplace_back(e.second, e.first.first, e.first.second);
    std::sort(edges.begin(), edges.end(), [](const auto& x, const auto& y) {
      const long long ax = std::llabs(std::get<0>(x)), ay = std::llabs(std::get<0>(y));
      if (ax != ay) return ax > ay;
      return std::make_pair(std::get<1>(x), std::get<2>(x)) < std::make_pair(std::get<1>(y), std::get<2>(y));
    });
    std::vector<std::size_t> parent(nodes);
    std::iota(parent.begin(), parent.end(), std::size_t(0));
    auto find = [&](std::size_t i) {
      while (parent[i] != i) i = parent[i] = parent[parent[i]];
      return i;
    };
    std::vector<std::vector<std::pair<std::size_t, bool>>> tree(nodes); // (neighbour, opposite)
    for (const auto& [w, u, v] : edges) {
      const std::size_t a = find(u), b = find(v);
      if (a == b) continue;
      parent[std::max(a, b)] = std::min(a, b);
      tree[u].emplace_back(v, w < 0);
      tree[v].emplace_back(u, w < 0);
    }
    // Each tree from its highest point: largest z, then first in the cloud's order.
    const Global_order order(run.plan.bounds);
    auto point_of = [&](std::size_t node, std::size_t t) { return parts[t].pieces[node - first[t]].highest; };
    std::vector<std::size_t> tile_of(nodes);
    for (std::size_t t = 0; t < tiles; ++t)
      for (std::size_t n = first[t]; n < first[t + 1]; ++n) tile_of[n] = t;
    auto higher = [&](std::size_t a, std::size_t b) {
      const double* pa = point_of(a, tile_of[a]);
      const double* pb = point_of(b, tile_of[b]);
      if (pa[2] != pb[2]) return pa[2] > pb[2];
      const std::uint64_t ka = order.key(pa), kb = order.key(pb);
      if (ka != kb) return ka < kb;
      return std::lexicographical_compare(pa, pa + 3, pb, pb + 3);
    };
    std::vector<std::size_t> root(nodes, std::size_t(-1));
    for (std::size_t n = 0; n < nodes; ++n) {
      if (parts[tile_of[n]].pieces[n - first[tile_of[n]]].own_points == 0) continue;
      std::size_t& r = root[find(n)];
      if (r == std::size_t(-1) || higher(n, r)) r = n;
    }
    std::vector<char> seen(nodes, 0);
    for (std::size_t n = 0; n < nodes; ++n) {
      const std::size_t start = root[n];
      if (find(n) != n || start == std::size_t(-1)) continue;
      std::queue<std::size_t> queue;
      queue.push(start);
      seen[start] = 1;
      while (!queue.empty()) {
        const std::size_t u = queue.front();
        queue.pop();
        for (const auto& [v, opposite] : tree[u]) {
          if (seen[v]) continue;
          seen[v] = 1;
          flip[v] = char(flip[u] ^ char(opposite));
          queue.push(v);
        }
      }
    }
    for (const auto& [pair, w] : weight) {
      const bool opposite = flip[pair.first] != flip[pair.second];
      summary.votes_against += std::uint64_t(opposite ? std::max(0LL, w) : std::max(0LL, -w));
    }
  }
  for (std::size_t t = 0; t < tiles; ++t) {
    const std::vector<std::uint8_t> flips(flip.begin() + std::ptrdiff_t(first[t]), flip.begin() + std::ptrdiff_t(first[t + 1]));
    for (std::uint8_t f : flips) summary.flipped += f;
    write_file(run.file("orient", t, "flips"), flips);
  }

  // The boxes and largest scales of the candidates of each type, once flipped.
  const double typical = typical_spacing(run, p);
  Box boxes[2];
  std::uint64_t counts[2] = {0, 0};
  double largest_scale[2] = {1, 1};
  for (std::size_t t = 0; t < tiles; ++t) {
    const Fit_part part = load_fit_part(run, t, true);
    for (const Curvature_record& r : part.candidates) {
      Principal_curvatures<Kernel> c;
      const Feature_type label = label_candidate(r, flip[first[t] + r.piece] != 0, p, typical, c);
      if (label == Feature_type::NONE) continue;
      const int type = label == Feature_type::RIDGE ? 0 : 1;
      boxes[type].add(r.p);
      ++counts[type];
      largest_scale[type] = std::max(largest_scale[type], c.local_scale);
    }
  }
  std::vector<double> saved;
  for (int type = 0; type < 2; ++type) {
    saved.insert(saved.end(), boxes[type].lo.begin(), boxes[type].lo.end());
    saved.insert(saved.end(), boxes[type].hi.begin(), boxes[type].hi.end());
    saved.push_back(double(counts[type]));
    saved.push_back(largest_scale[type]);
  }
  saved.push_back(typical);
  const std::vector<double> stats = {double(summary.pieces), double(summary.flipped), double(summary.votes),
                                     double(summary.votes_against)};
  saved.insert(saved.end(), stats.begin(), stats.end());
  write_file(run.file("candidate_boxes.bin"), saved);
  return summary;
}

// The candidate boxes, counts, largest local scales, the median local
// spacing and the summary that orient_tiles() saved.
struct Orientation_result
{
  Box boxes[2];
  std::uint64_t counts[2] = {0, 0};
  double largest_scale[2] = {1, 1};
  double typical_spacing = 0;
  Orientation_summary summary;

  static Orientation_result load(const Tile_run_files& run)
  {
    const std::vector<double> v = read_file<double>(run.file("candidate_boxes.bin"));
    if (v.size() != 21) throw Tile_file_error("'" + run.file("candidate_boxes.bin") + "' is truncated");
    Orientation_result r;
    for (int type = 0; type < 2; ++type) {
      for (int a = 0; a < 3; ++a) r.boxes[type].lo[std::size_t(a)] = v[std::size_t(8 * type + a)];
      for (int a = 0; a < 3; ++a) r.boxes[type].hi[std::size_t(a)] = v[std::size_t(8 * type + 3 + a)];
      r.counts[type] = std::uint64_t(v[std::size_t(8 * type + 6)]);
      r.largest_scale[type] = v[std::size_t(8 * type + 7)];
    }
    r.typical_spacing = v[16];
    r.summary = {std::uint64_t(v[17]), std::uint64_t(v[18]), std::uint64_t(v[19]), std::uint64_t(v[20])};
    return r;
  }
};

// Tile `t`'s flips, by piece.
inline std::vector<std::uint8_t> load_flips(const Tile_run_files& run, std::size_t t)
{
  return read_file<std::uint8_t>(run.file("orient", t, "flips"));
}

} // namespace tiles
} // namespace internal
} // namespace Feature_curves
} // namespace CGAL

#endif // CGAL_FEATURE_CURVES_INTERNAL_TILES_TILE_ORIENTATION_H
