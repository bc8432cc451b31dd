// The pieces of one polyline between its breaks (its ends, its corners, the
// openings of a closed loop), merged, moved and split until each fits.
#ifndef CGAL_FEATURE_CURVES_INTERNAL_PARAMETRIC_POLYLINE_PIECES_H
#define CGAL_FEATURE_CURVES_INTERNAL_PARAMETRIC_POLYLINE_PIECES_H

#include <CGAL/Feature_curves/internal/parametric/Curvature_splits.h>
#include <CGAL/Feature_curves/internal/parametric/Fitted_segment.h>
#include <CGAL/Feature_curves/internal/parametric/Fitting_settings.h>
#include <CGAL/Feature_curves/internal/parametric/Piece_fit.h>
#include <CGAL/Feature_curves/internal/parametric/Primitive.h>

#include <algorithm>
#include <cstddef>
#include <map>
#include <utility>
#include <vector>

namespace CGAL {
namespace Feature_curves {
namespace internal {
namespace parametric {

// The pieces of a polyline.

// Whether the direction turns by more than the corner angle from `before` to
// `after` (neither of them zero).
inline bool turns_by_corner_angle(const V3& before, const V3& after, const Fitting_settings& s)
{
  return before.norm() > 0 && after.norm() > 0 && before.normalized().dot(after.normalized()) < s.corner_cosine;
}

// Step 1 measures the turn at a vertex over a window on either side; two
// edges from an end, the window after the vertex reaches over both edges, so
// that where the polyline turns at its last vertex but one (its last edge
// bridging to a junction across a corner) the corner is found one vertex
// early, and the end piece, three vertices across the corner, becomes their
// chord (2.9 s off a crease whose last edge of 8 s turns by 90 degrees).
// Such a corner moves to the middle vertex of the end piece when the two
// edges turn there by more than the corner angle and the piece on its other
// side, extended to that vertex, still fits, with a type as simple.
template <class Fit>
void move_corners_to_end_edges(const std::vector<V3>& p, std::vector<std::size_t>& breaks,
                               const std::vector<char>& corner, const Fitting_settings& s, Fit& fitted)
{
  const std::size_t nb = breaks.size();
  if (nb < 3) return;
  auto turns_at = [&](std::size_t i) { return turns_by_corner_angle(p[i] - p[i - 1], p[i + 1] - p[i], s); };
  auto still_fits = [](const Fitted_segment& extended, const Fitted_segment& now) {
    return extended.accepted && int(extended.primitive.kind) <= int(now.primitive.kind);
  };
  bool moved_back = false;
  if (corner[nb - 2] && breaks[nb - 1] - breaks[nb - 2] == 2) {
    const std::size_t to = breaks[nb - 2] + 1, other = breaks[nb - 3];
    moved_back = turns_at(to) && still_fits(fitted(other, to), fitted(other, breaks[nb - 2]));
    if (moved_back) breaks[nb - 2] = to;
  }
  if (corner[1] && breaks[1] - breaks[0] == 2 && !(moved_back && nb == 3)) {
    const std::size_t to = breaks[1] - 1, other = breaks[2];
    if (turns_at(to) && still_fits(fitted(to, other), fitted(breaks[1], other))) breaks[1] = to;
  }
}

// A spline, anchored on the end vertices of its piece, that leaves out the
// vertex next to one of them as an outlier turns there: the end edge of the
// piece crosses a corner, as when the detector's polyline bridges its last
// edge to a junction (fandisk at 0.1% noise: a crease turning by 90 degrees
// one edge of 6 s before its junction, where the spline through both swung
// 3.5 s wide of the vertices it left out).  That edge becomes a piece of its
// own (a line, the two meeting at a junction), when the rest of the piece
// fits within the tolerance without it.  `fitted(from, to)` fits the piece
// between two vertices of the polyline of `n` vertices.
template <class Fit>
void split_end_edges(std::size_t n, bool cyclic, std::vector<std::size_t>& breaks, std::vector<char>& corner,
                     std::vector<char>& fixed, Fit& fitted)
{
  for (std::size_t b = 0; b < (cyclic ? breaks.size() : breaks.size() - 1); ++b) {
    const std::size_t from = breaks[b], to = breaks[(b + 1) % breaks.size()];
    const Fitted_segment& piece = fitted(from, to);
    const std::size_t m = piece.points.size();
    if (piece.primitive.kind != Kind::spline || m < 6) continue; // the rest keeps 4 vertices
    const bool front = !piece.inlier[1], back = !piece.inlier[m - 2];
    const std::size_t first = front ? (from + 1) % n : from, last = back ? (to + n - 1) % n : to;
    if ((!front && !back) || !fitted(first, last).accepted) continue;
    std::ptrdiff_t at = std::ptrdiff_t(b) + 1;
    for (const std::size_t split : {first, last}) {
      if (split == from || split == to) continue;
      breaks.insert(breaks.begin() + at, split);
      corner.insert(corner.begin() + at, 0);
      fixed.insert(fixed.begin() + at, 1);
      ++at;
      ++b;
    }
  }
}

// Fits the pieces of `p` between consecutive `breaks` (cyclically on a closed
// loop, whose last vertex is then not repeated); then, while two pieces meet
// at a break flagged in `corner` where the two together fit as one piece, and
// either their fitted segments turn by less than the corner angle or the one
// piece has a simpler type, that break is removed: a corner that noise
// made.  Other breaks stay (the ends, the openings of a loop), and a loop
// keeps two breaks at least.  `fixed` tells the breaks that are junctions
// (all but free ends).  Then a corner found two edges from an end may move
// to the vertex next to it (`move_corners_to_end_edges`), and a spline's end
// edge across a corner becomes a piece of its own (`split_end_edges`).
// Last, a piece that only a spline fits is split where its curvature changes
// (`curvature_splits`, the splits moved to the tangent points by
// `refine_splits`), when every part then fits as a line or an arc; those
// breaks are flagged in `smooth` (the segments meet tangentially there).
inline std::vector<Fitted_segment> fit_between_breaks(const std::vector<V3>& p, bool cyclic,
                                                      std::vector<std::size_t>& breaks, std::vector<char>& corner,
                                                      std::vector<char>& fixed, std::vector<char>& smooth,
                                                      std::size_t polyline, const Fitting_settings& s)
{
  auto is_fixed = [&](std::size_t index) {
    const std::size_t b = std::size_t(std::find(breaks.begin(), breaks.end(), index) - breaks.begin());
    return b < breaks.size() && fixed[b];
  };
  auto piece_points = [&](std::size_t from, std::size_t to) {
    std::vector<V3> q;
    if (!cyclic) return std::vector<V3>(p.begin() + std::ptrdiff_t(from), p.begin() + std::ptrdiff_t(to) + 1);
    for (std::size_t i = from;; i = (i + 1) % p.size()) {
      q.push_back(p[i]);
      if (i == to && q.size() > 1) break;
    }
    return q;
  };
  std::map<std::pair<std::size_t, std::size_t>, Fitted_segment> cache;
  auto fitted = [&](std::size_t from, std::size_t to) -> const Fitted_segment& {
    auto it = cache.find(std::make_pair(from, to));
    if (it == cache.end()) {
      Piece piece;
      piece.polyline = polyline;
      piece.points = piece_points(from, to);
      piece.fixed_source = is_fixed(from);
      piece.fixed_target = is_fixed(to);
      // The polyline's own ends, not the corners found along it.
      piece.open_source = !cyclic && from == 0 && piece.fixed_source;
      piece.open_target = !cyclic && to + 1 == p.size() && piece.fixed_target;
      it = cache.emplace(std::make_pair(from, to), fit_piece(piece, s)).first;
    }
    return it->second;
  };
  for (bool merged = true; merged && breaks.size() > 2;) {
    merged = false;
    const std::size_t nb = breaks.size();
    for (std::size_t b = cyclic ? 0 : 1; b < (cyclic ? nb : nb - 1) && !merged; ++b) {
      if (!corner[b]) continue;
      const std::size_t before = breaks[(b + nb - 1) % nb], after = breaks[(b + 1) % nb];
      const Fitted_segment& left = fitted(before, breaks[b]);
      const Fitted_segment& right = fitted(breaks[b], after);
      const Fitted_segment& both = fitted(before, after);
      if (!both.accepted) continue;
      // Merged when the segments on either side do not turn by the corner
      // angle, or when the two pieces together take a simpler type than one
      // of them (a corner at a stray vertex, which the pieces had to reach).
      const bool turns = turns_by_corner_angle(left.primitive.derivative(1), right.primitive.derivative(0), s);
      const bool simpler = int(both.primitive.kind) < std::max(int(left.primitive.kind), int(right.primitive.kind));
      if (turns && !simpler) continue;
      breaks.erase(breaks.begin() + std::ptrdiff_t(b));
      corner.erase(corner.begin() + std::ptrdiff_t(b));
      fixed.erase(fixed.begin() + std::ptrdiff_t(b));
      merged = true;
    }
  }
  if (!cyclic) move_corners_to_end_edges(p, breaks, corner, s, fitted);
  split_end_edges(p.size(), cyclic, breaks, corner, fixed, fitted);
  smooth.assign(breaks.size(), 0);
  for (std::size_t b = 0; b < (cyclic ? breaks.size() : breaks.size() - 1); ++b) {
    const std::size_t from = breaks[b], to = breaks[(b + 1) % breaks.size()];
    if (fitted(from, to).primitive.kind != Kind::spline) continue;
    const std::vector<V3> q = piece_points(from, to);
    std::vector<std::size_t> splits = curvature_splits(q, is_fixed(from), is_fixed(to), s);
    if (splits.empty()) continue;
    refine_splits(q, splits, is_fixed(from), is_fixed(to), s);
    const std::ptrdiff_t at = std::ptrdiff_t(b) + 1;
    for (std::size_t k = splits.size(); k-- > 0;) {
      breaks.insert(breaks.begin() + at, (from + splits[k]) % p.size());
      corner.insert(corner.begin() + at, 0);
      fixed.insert(fixed.begin() + at, 1);
      smooth.insert(smooth.begin() + at, 1);
    }
    // The parts, fitted with their two-sided errors, must all be lines and
    // arcs in turn, and meet without a corner.
    bool simple = true;
    for (std::size_t k = 0; k <= splits.size(); ++k) {
      const Fitted_segment& part = fitted(breaks[b + k], breaks[(b + k + 1) % breaks.size()]);
      simple = simple && part.accepted && part.primitive.kind != Kind::spline;
      if (k == 0 || !simple) continue;
      const Fitted_segment& previous = fitted(breaks[b + k - 1], breaks[b + k]);
      const V3 dl = previous.primitive.derivative(1), dr = part.primitive.derivative(0);
      simple = previous.primitive.kind != part.primitive.kind && dl.norm() > 0 && dr.norm() > 0 &&
               dl.normalized().dot(dr.normalized()) >= s.corner_cosine;
    }
    if (simple) {
      b += splits.size();
      continue;
    }
    breaks.erase(breaks.begin() + at, breaks.begin() + at + std::ptrdiff_t(splits.size()));
    corner.erase(corner.begin() + at, corner.begin() + at + std::ptrdiff_t(splits.size()));
    fixed.erase(fixed.begin() + at, fixed.begin() + at + std::ptrdiff_t(splits.size()));
    smooth.erase(smooth.begin() + at, smooth.begin() + at + std::ptrdiff_t(splits.size()));
  }
  std::vector<Fitted_segment> result;
  const std::size_t nb = breaks.size();
  for (std::size_t b = 0; b < (cyclic ? nb : nb - 1); ++b) result.push_back(fitted(breaks[b], breaks[(b + 1) % nb]));
  return result;
}

} // namespace parametric
} // namespace internal
} // namespace Feature_curves
} // namespace CGAL

#endif // CGAL_FEATURE_CURVES_INTERNAL_PARAMETRIC_POLYLINE_PIECES_H
