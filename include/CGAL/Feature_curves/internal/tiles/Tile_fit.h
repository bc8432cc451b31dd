// SPDX-License-Identifier: GPL-3.0-or-later
// Phase 1 on one tile and its halo: the jets of the tile's own points, each
// from the neighbours it has in the whole cloud (the halo is grown until
// every own point's k-th neighbour is closer than the edge of the loaded
// points), oriented along the minimum spanning tree of the loaded points.
// That orientation holds up to one sign per connected piece of the tile's
// graph; the pieces, and the normals this tile finds for points of other
// tiles whose fits it computed exactly (the votes), let the orientation
// step choose the signs (Tile_orientation.h).
#ifndef CGAL_FEATURE_CURVES_INTERNAL_TILES_TILE_FIT_H
#define CGAL_FEATURE_CURVES_INTERNAL_TILES_TILE_FIT_H

#include <CGAL/Feature_curves/Detection_parameters.h>
#include <CGAL/Feature_curves/Principal_curvatures.h>
#include <CGAL/Feature_curves/internal/Curvature_estimation.h>
#include <CGAL/Feature_curves/internal/Local_scale.h>
#include <CGAL/Feature_curves/internal/Neighbor_graph.h>
#include <CGAL/Feature_curves/internal/Progress.h>
#include <CGAL/Feature_curves/internal/tiles/Tile_records.h>
#include <CGAL/Feature_curves/internal/tiles/Tile_scale.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

namespace CGAL {
namespace Feature_curves {
namespace internal {
namespace tiles {

// The halo phase 1 starts from on tile `t`: the largest distance to the
// 6th neighbour that the scale step measured there, grown for k neighbours
// (on a surface, as the square root of k, with a margin of a half), plus two
// spacings, so that a band of the neighbours' points has exact fits here too
// (the votes).  The local spacing reads three rings of rows (Local_scale.h:
// the rows of the rows' points, and the 6 nearest of theirs), so with the
// local scale the halo covers two rows and a 6th neighbour.  Where it falls
// short, fit_tile() grows it.
inline double fit_halo(const Scale_part& scale, const Detection_parameters& p, std::size_t graph_k)
{
  const double r6 = scale.largest_radius;
  double reach = r6 * std::sqrt(double(graph_k) / 7.0);
  if (p.local_scale) reach = std::max(reach, 2 * r6 * std::sqrt(double(p.scale_neighbors) / 7.0) + r6);
  return 1.5 * reach + 2 * p.average_spacing;
}

// Whether the local spacing of every own point of tile `tile` is the one
// of the whole cloud: the rows of `row_length` of the point and of every
// point of its row, and the 6 nearest of every point of those rows, lie
// inside the loaded points (closer than their clearance).
template <class Graph>
bool local_spacings_exact(const Tile_points& tp, const Graph& graph, std::size_t row_length, std::size_t tile)
{
  const std::size_t n = tp.size();
  const std::size_t s = std::min(row_length, graph.k()), last = std::min<std::size_t>(6, graph.k() - 1);
  auto inside = [&](std::size_t i, std::size_t j) {
    return distance(tp.points[i], tp.points[graph.neighbors(i)[j]]) < tp.clearance[i];
  };
  // rows_inside[i]: point i's row is inside, and the 6 nearest of each of its points.
  std::vector<char> six_inside(n), rows_inside(n);
  for (std::size_t i = 0; i < n; ++i) six_inside[i] = inside(i, last);
  for (std::size_t i = 0; i < n; ++i) {
    bool ok = inside(i, s - 1);
    for (std::size_t j = 0; j < s && ok; ++j) ok = six_inside[graph.neighbors(i)[j]] != 0;
    rows_inside[i] = ok;
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (!tp.is_own(i, tile)) continue;
    if (!rows_inside[i]) return false;
    for (std::size_t j = 0; j < s; ++j)
      if (!rows_inside[graph.neighbors(i)[j]]) return false;
  }
  return true;
}

// The connected pieces of the graph that the orientation's spanning tree
// uses (each point to its first neighbours, both with a normal), as
// orient_normals_along_mst() builds it: one sign per piece is all that the
// tile's orientation may differ by from the whole cloud's.
template <class Graph>
std::vector<std::uint32_t> orientation_pieces(const Graph& graph, const std::vector<Principal_curvatures<Kernel>>& c,
                                              std::size_t& pieces)
{
  const std::size_t n = c.size();
  const std::size_t degree = std::min<std::size_t>(graph.k(), 17) - 1;
  // Union-find by index, path halving (the chainer's keeps member lists,
  // too heavy for millions of points).
  std::vector<std::uint32_t> parent(n);
  std::iota(parent.begin(), parent.end(), 0u);
  auto find = [&](std::uint32_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  for (std::size_t i = 0; i < n; ++i) {
    if (!c[i].valid) continue;
    for (std::size_t j = 1; j <= degree; ++j) {
      const std::uint32_t other = graph.neighbors(i)[j];
      if (!c[other].valid) continue;
      const std::uint32_t a = find(std::uint32_t(i)), b = find(other);
      if (a != b) parent[std::max(a, b)] = std::min(a, b);
    }
  }
  std::vector<std::uint32_t> piece(n, no_piece);
  std::vector<std::uint32_t> id(n, no_piece);
  pieces = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!c[i].valid) continue;
    std::uint32_t& root = id[find(std::uint32_t(i))];
    if (root == no_piece) root = std::uint32_t(pieces++);
    piece[i] = root;
  }
  return piece;
}

// The pieces of tile t's orientation with their highest own point and
// their number of own points.
inline std::vector<Piece_record> highest_points(const Tile_points& tp, std::size_t t,
                                                const std::vector<std::uint32_t>& piece, std::size_t count)
{
  std::vector<Piece_record> pieces(count, Piece_record{{HUGE_VAL, HUGE_VAL, -HUGE_VAL}, 0});
  for (std::size_t i = 0; i < tp.size(); ++i) {
    if (!tp.is_own(i, t) || piece[i] == no_piece) continue;
    Piece_record& r = pieces[piece[i]];
    const double z = tp.points[i].z();
    if (r.own_points++ == 0 || z > r.highest[2])
      r.highest[0] = tp.points[i].x(), r.highest[1] = tp.points[i].y(), r.highest[2] = z;
  }
  return pieces;
}

// The votes of tile t: the other tiles' points whose fits (rows of k) were
// exact here, with their piece and normal.
template <class Graph>
std::vector<Vote_record> exact_votes(const Tile_points& tp, const Graph& graph, std::size_t k, std::size_t t,
                                     const std::vector<Principal_curvatures<Kernel>>& curvatures,
                                     const std::vector<std::uint32_t>& piece)
{
  std::vector<Vote_record> votes;
  for (std::size_t i = 0; i < tp.size(); ++i) {
    if (tp.is_own(i, t) || !curvatures[i].valid || graph.k() < k) continue;
    if (!(distance(tp.points[i], tp.points[graph.neighbors(i)[k - 1]]) < tp.clearance[i])) continue;
    Vote_record v;
    v.owner = tp.owner[i];
    v.piece = piece[i];
    v.record = tp.record[i];
    for (int a = 0; a < 3; ++a) v.n[a] = curvatures[i].normal[a];
    votes.push_back(v);
  }
  return votes;
}

template <class ConcurrencyTag>
void fit_tile(const Tile_run_files& run, std::size_t t)
{
  const Detection_parameters p = load_parameters(run.file("parameters.txt"));
  const std::size_t graph_k = std::max(p.scale_neighbors, p.number_of_neighbors);
  double halo = fit_halo(load_scale_part(run, t), p, graph_k);
  std::vector<Normal_record> normals;
  std::vector<Curvature_record> candidates;
  std::vector<Vote_record> votes;
  std::vector<Piece_record> pieces;
  std::vector<double> own_spacings;
  for (;;) {
    const Tile_points tp = read_tile_points<ConcurrencyTag>(run.folder, run.plan, run.layout, t, halo);
    if (tp.own == 0) break;
    Neighbor_graph<Kernel> graph;
    Progress silent;
    graph.template build<ConcurrencyTag>(tp.points, graph_k, silent);
    const bool everything = holds_everything(run.plan.tiles[t].expanded(halo), run.plan.bounds);
    const std::size_t k = p.number_of_neighbors;
    const Neighbourhood_check check = check_neighbourhoods(tp, graph, everything ? std::min(k, graph.k()) : k, t);
    const bool spacings_exact = !p.local_scale || everything || local_spacings_exact(tp, graph, p.scale_neighbors, t);
    if ((!check.exact || !spacings_exact) && !everything) {
      halo = grown_halo(halo, check.largest, run.plan.bounds);
      continue;
    }
    const std::vector<Vector_3>* reference = tp.normals.empty() ? nullptr : &tp.normals;
    const Same_side_rows<Kernel> same_side(tp.points, reference);
    std::vector<Principal_curvatures<Kernel>> curvatures(tp.size());
    const Estimation_models<> models;
    fit_jets<ConcurrencyTag>(tp.points, graph, k, Fit_settings::from(p), same_side, silent, curvatures, models);
    orient_curvatures<ConcurrencyTag>(tp.points, graph, reference, curvatures);
    // The local spacings now, their median and the local scales once every
    // tile has its own (the orientation step).
    std::vector<double> spacing(tp.size(), 0.0);
    if (p.local_scale) spacing = local_spacings<ConcurrencyTag>(tp.points, graph, p.scale_neighbors);
    for (std::size_t i = 0; i < tp.size(); ++i)
      if (tp.is_own(i, t)) own_spacings.push_back(spacing[i]);
    std::size_t count = 0;
    const std::vector<std::uint32_t> piece = orientation_pieces(graph, curvatures, count);

    // Own records: normal and piece; own pieces: their highest point.
    pieces = highest_points(tp, t, piece, count);
    normals.resize(tp.own_record_point.size());
    for (std::size_t r = 0; r < normals.size(); ++r) {
      const std::uint32_t i = tp.own_record_point[r];
      if (!curvatures[i].valid) continue;
      for (int a = 0; a < 3; ++a) normals[r].n[a] = curvatures[i].normal[a];
      normals[r].piece = piece[i];
    }
    // Own points that are candidates with either orientation and any local
    // scale (the thresholds are divided by it, at most Local_scale_rules::largest).
    double least = std::min(p.ridge_threshold, -p.valley_threshold);
    if (p.local_scale) least /= Local_scale_rules::largest;
    for (std::size_t i = 0; i < tp.size(); ++i)
      if (tp.is_own(i, t) && curvatures[i].valid && std::abs(CGAL::to_double(curvatures[i].feature_curvature())) > least)
        candidates.push_back(Curvature_record::of(tp.points[i], curvatures[i], spacing[i], piece[i], -1));
    votes = exact_votes(tp, graph, k, t, curvatures, piece);
    break;
  }
  write_file(run.file("fit", t, "normals"), normals);
  write_file(run.file("fit", t, "spacings"), own_spacings);
  Output_file out(run.file("fit", t, "bin"));
  out.write_vector(pieces);
  out.write_vector(votes);
  out.write_vector(candidates);
  out.write_vector(std::vector<double>{halo});
  out.commit();
}

struct Fit_part
{
  std::vector<Piece_record> pieces;
  std::vector<Vote_record> votes;
  std::vector<Curvature_record> candidates;
  double halo = 0;
};

// The outputs of fit_tile() on tile `t` (without its candidates unless asked).
inline Fit_part load_fit_part(const Tile_run_files& run, std::size_t t, bool with_candidates)
{
  Input_file in(run.file("fit", t, "bin"));
  Fit_part part;
  part.pieces = in.read_vector<Piece_record>();
  part.votes = in.read_vector<Vote_record>();
  if (!with_candidates) return part;
  part.candidates = in.read_vector<Curvature_record>();
  part.halo = in.read_vector<double>().at(0);
  return part;
}

} // namespace tiles
} // namespace internal
} // namespace Feature_curves
} // namespace CGAL

#endif // CGAL_FEATURE_CURVES_INTERNAL_TILES_TILE_FIT_H
