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
#include <CGAL/Feature_curves/internal/tiles/Value_of_rank.h>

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

// The median local spacing of the cloud over the own points of every tile
// (0 without the local scale): the value median_of() gives on them all.
inline double typical_spacing(const Tile_run_files& run, const Detection_parameters& p)
{
  if (!p.local_scale) return 0;
  std::uint64_t n = 0;
  double lo = HUGE_VAL, hi = -HUGE_VAL;
  for (std::size_t t = 0; t < run.plan.size(); ++t)
    for (double v : read_file<double>(run.file("fit", t, "spacings"))) {
      ++n;
      lo = std::min(lo, v);
      hi = std::max(hi, v);
    }
  if (n == 0) return 0;
  return value_of_rank(
    [&](auto&& f) {
      for (std::size_t t = 0; t < run.plan.size(); ++t)
        for (double v : read_file<double>(run.file("fit", t, "spacings"))) f(v);
    },
    n / 2, lo, hi);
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

// The pieces of every tile's orientation, numbered across the tiles: the
// pieces of tile t are the nodes first[t] to first[t + 1] - 1.
struct Piece_nodes
{
  std::vector<Fit_part> parts; // without their candidates
  std::vector<std::size_t> first, tile_of;

  explicit Piece_nodes(const Tile_run_files& run) : parts(run.plan.size()), first(run.plan.size() + 1, 0)
  {
    for (std::size_t t = 0; t < parts.size(); ++t) {
      parts[t] = load_fit_part(run, t, false);
      first[t + 1] = first[t] + parts[t].pieces.size();
    }
    tile_of.resize(size());
    for (std::size_t t = 0; t < parts.size(); ++t)
      for (std::size_t n = first[t]; n < first[t + 1]; ++n) tile_of[n] = t;
  }
  std::size_t size() const { return first.back(); }
  const Piece_record& piece(std::size_t node) const { return parts[tile_of[node]].pieces[node - first[tile_of[node]]]; }
};

typedef std::map<std::pair<std::size_t, std::size_t>, long long> Vote_weights; // by pair of nodes, +1 agree, -1 opposite

// The normals file of a tile, read in windows of records: the votes come
// sorted by record, and a read per vote would cost a system call each
// (millions at 10^8 points).
class Normal_window
{
public:
  explicit Normal_window(const std::string& path) : m_file(path), m_records(m_file.size() / sizeof(Normal_record)) {}

  const Normal_record& at(std::uint64_t record)
  {
    if (record < m_first || record >= m_first + m_buffer.size()) {
      if (record >= m_records) throw Tile_file_error("a vote names record " + std::to_string(record) +
                                                     " of a normals file of " + std::to_string(m_records));
      m_buffer.resize(std::size_t(std::min<std::uint64_t>(window, m_records - record)));
      m_file.read_at(record * sizeof(Normal_record), m_buffer.data(), m_buffer.size() * sizeof(Normal_record));
      m_first = record;
    }
    return m_buffer[std::size_t(record - m_first)];
  }

private:
  static constexpr std::uint64_t window = 16384; // records, 512 KB
  Input_file m_file;
  std::uint64_t m_records, m_first = 0;
  std::vector<Normal_record> m_buffer;
};

// The votes, summed per pair of pieces: each point that a tile fitted exactly
// for another tile's own point, its normal against the owner's.
inline Vote_weights summed_votes(const Tile_run_files& run, const Piece_nodes& nodes, Orientation_summary& summary)
{
  Vote_weights weight;
  for (std::size_t b = 0; b < nodes.parts.size(); ++b) {
    std::vector<Vote_record> votes = nodes.parts[b].votes;
    // By owner and record, so that each owner's normals file is opened once and read in order.
    std::sort(votes.begin(), votes.end(), [](const Vote_record& x, const Vote_record& y) {
      return std::make_pair(x.owner, x.record) < std::make_pair(y.owner, y.record);
    });
    std::unique_ptr<Normal_window> normals;
    std::uint32_t open = no_piece;
    for (const Vote_record& v : votes) {
      if (v.owner != open) {
        normals = std::make_unique<Normal_window>(run.file("fit", v.owner, "normals"));
        open = v.owner;
      }
      const Normal_record& theirs = normals->at(v.record);
      if (theirs.piece == no_piece || nodes.parts[b].pieces[v.piece].own_points == 0) continue;
      const double dot = theirs.n[0] * v.n[0] + theirs.n[1] * v.n[1] + theirs.n[2] * v.n[2];
      std::size_t u = nodes.first[b] + v.piece, w = nodes.first[v.owner] + theirs.piece;
      if (u > w) std::swap(u, w);
      weight[{u, w}] += dot >= 0 ? 1 : -1;
      ++summary.votes;
    }
  }
  return weight;
}

// The maximum spanning forest of the pieces by |weight| (ties by the pair),
// each tree edge with whether its two pieces are opposite; `root[n]` the
// root of n's tree (its smallest node).
struct Piece_forest
{
  std::vector<std::vector<std::pair<std::size_t, bool>>> tree; // (neighbour, opposite)
  std::vector<std::size_t> root;

  Piece_forest(const Vote_weights& weight, std::size_t nodes) : tree(nodes), root(nodes)
  {
    std::vector<std::tuple<long long, std::size_t, std::size_t>> edges;
    for (const auto& e : weight)
      if (e.second != 0) edges.emplace_back(e.second, e.first.first, e.first.second);
    std::sort(edges.begin(), edges.end(), [](const auto& x, const auto& y) {
      const long long ax = std::llabs(std::get<0>(x)), ay = std::llabs(std::get<0>(y));
      if (ax != ay) return ax > ay;
      return std::make_pair(std::get<1>(x), std::get<2>(x)) < std::make_pair(std::get<1>(y), std::get<2>(y));
    });
    std::iota(root.begin(), root.end(), std::size_t(0));
    for (const auto& [w, u, v] : edges) {
      const std::size_t a = find(u), b = find(v);
      if (a == b) continue;
      root[std::max(a, b)] = std::min(a, b);
      tree[u].emplace_back(v, w < 0);
      tree[v].emplace_back(u, w < 0);
    }
  }
  // Union-find by index, path halving.
  std::size_t find(std::size_t i)
  {
    while (root[i] != i) i = root[i] = root[root[i]];
    return i;
  }
};

// One flip per piece: each tree of the forest keeps the sign of the piece
// holding its highest point (largest z, then first in the cloud's order),
// as the whole cloud's spanning tree starts there facing +z, and the others
// follow along the tree's edges.
inline std::vector<char> flips_from_highest(const Tile_run_files& run, const Piece_nodes& nodes, Piece_forest& forest)
{
  const std::size_t n_nodes = nodes.size();
  const Global_order order(run.plan.bounds);
  auto higher = [&](std::size_t a, std::size_t b) {
    const double* pa = nodes.piece(a).highest;
    const double* pb = nodes.piece(b).highest;
    if (pa[2] != pb[2]) return pa[2] > pb[2];
    const std::uint64_t ka = order.key(pa), kb = order.key(pb);
    if (ka != kb) return ka < kb;
    return std::lexicographical_compare(pa, pa + 3, pb, pb + 3);
  };
  std::vector<std::size_t> start(n_nodes, std::size_t(-1)); // by tree root: its highest piece
  for (std::size_t n = 0; n < n_nodes; ++n) {
    if (nodes.piece(n).own_points == 0) continue;
    std::size_t& r = start[forest.find(n)];
    if (r == std::size_t(-1) || higher(n, r)) r = n;
  }
  std::vector<char> flip(n_nodes, 0), seen(n_nodes, 0);
  for (std::size_t n = 0; n < n_nodes; ++n) {
    if (forest.find(n) != n || start[n] == std::size_t(-1)) continue;
    std::queue<std::size_t> queue;
    queue.push(start[n]);
    seen[start[n]] = 1;
    while (!queue.empty()) {
      const std::size_t u = queue.front();
      queue.pop();
      for (const auto& [v, opposite] : forest.tree[u]) {
        if (seen[v]) continue;
        seen[v] = 1;
        flip[v] = char(flip[u] ^ char(opposite));
        queue.push(v);
      }
    }
  }
  return flip;
}

// The boxes, counts and largest scales of the candidates of each type, once
// flipped, with the median local spacing `typical` and `summary`, as
// candidate_boxes.bin.
inline void save_candidate_boxes(const Tile_run_files& run, const Detection_parameters& p, const Piece_nodes& nodes,
                                 const std::vector<char>& flip, double typical, const Orientation_summary& summary)
{
  Box boxes[2];
  std::uint64_t counts[2] = {0, 0};
  double largest_scale[2] = {1, 1};
  for (std::size_t t = 0; t < nodes.parts.size(); ++t) {
    const Fit_part part = load_fit_part(run, t, true);
    for (const Curvature_record& r : part.candidates) {
      Principal_curvatures<Kernel> c;
      const Feature_type label = label_candidate(r, flip[nodes.first[t] + r.piece] != 0, p, typical, c);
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
}

// The orientation step: the flips of every tile's pieces, written as
// orient_t.flips (none with the user's normals), then the candidates'
// boxes, the largest local scale of each type (phase 2's grid cells are
// delta times it, as Candidate_set makes them) and the median local
// spacing as candidate_boxes.bin.
inline Orientation_summary orient_tiles(const Tile_run_files& run, const Detection_parameters& p)
{
  const Piece_nodes nodes(run);
  Orientation_summary summary;
  summary.pieces = nodes.size();
  std::vector<char> flip(nodes.size(), 0);
  if (!run.plan.has_normals) {
    const Vote_weights weight = summed_votes(run, nodes, summary);
    Piece_forest forest(weight, nodes.size());
    flip = flips_from_highest(run, nodes, forest);
    for (const auto& [pair, w] : weight) {
      const bool opposite = flip[pair.first] != flip[pair.second];
      summary.votes_against += std::uint64_t(opposite ? std::max(0LL, w) : std::max(0LL, -w));
    }
  }
  for (std::size_t t = 0; t < nodes.parts.size(); ++t) {
    const std::vector<std::uint8_t> flips(flip.begin() + std::ptrdiff_t(nodes.first[t]),
                                          flip.begin() + std::ptrdiff_t(nodes.first[t + 1]));
    for (std::uint8_t f : flips) summary.flipped += f;
    write_file(run.file("orient", t, "flips"), flips);
  }
  save_candidate_boxes(run, p, nodes, flip, typical_spacing(run, p), summary);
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
