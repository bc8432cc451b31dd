// SPDX-License-Identifier: GPL-3.0-or-later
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

// A vertex of a polyline where one piece ends and the next begins.
struct Break
{
  std::size_t vertex = 0; // its index in the polyline
  bool corner = false;    // a corner found along the polyline, which a merge may remove
  bool fixed = false;     // a junction, where the ends of the segments will move (all but free ends)
  bool smooth = false;    // a split where the curvature changes: the segments meet tangentially
  std::size_t junction = none; // the junction of the network there, or `none` (a junction the fit adds)
};

// The breaks of a polyline in order along it (cyclically on a closed loop).
typedef std::vector<Break> Breaks;

// Whether the direction turns by more than the corner angle from `before` to
// `after` (neither of them zero).
inline bool turns_by_corner_angle(const V3& before, const V3& after, const Fitting_settings& s)
{
  return before.norm() > 0 && after.norm() > 0 && before.normalized().dot(after.normalized()) < s.corner_cosine;
}

// The pieces of the polyline `p` (closed when `cyclic`, its last vertex then
// not repeated) between two of its vertices, and their fits, each made once:
// `fitted(from, to)` fits the piece with the ends flagged as the current
// breaks flag them when it is first asked for, and keeps it.
class Polyline_pieces
{
public:
  Polyline_pieces(const std::vector<V3>& p, bool cyclic, const Breaks& breaks, std::size_t polyline,
                  const Fitting_settings& s)
    : p_(p), cyclic_(cyclic), breaks_(breaks), polyline_(polyline), s_(s)
  {}

  std::size_t size() const { return p_.size(); }
  const V3& vertex(std::size_t i) const { return p_[i]; }

  // Whether the first break at vertex `i` is a junction.
  bool is_fixed(std::size_t i) const
  {
    const auto b = std::find_if(breaks_.begin(), breaks_.end(), [i](const Break& x) { return x.vertex == i; });
    return b != breaks_.end() && b->fixed;
  }

  // The vertices from `from` to `to`, both included (around the loop when cyclic).
  std::vector<V3> points(std::size_t from, std::size_t to) const
  {
    std::vector<V3> q;
    if (!cyclic_) return std::vector<V3>(p_.begin() + std::ptrdiff_t(from), p_.begin() + std::ptrdiff_t(to) + 1);
    for (std::size_t i = from;; i = (i + 1) % p_.size()) {
      q.push_back(p_[i]);
      if (i == to && q.size() > 1) break;
    }
    return q;
  }

  const Fitted_segment& operator()(std::size_t from, std::size_t to)
  {
    auto it = cache_.find(std::make_pair(from, to));
    if (it == cache_.end()) {
      Piece piece;
      piece.polyline = polyline_;
      piece.points = points(from, to);
      piece.fixed_source = is_fixed(from);
      piece.fixed_target = is_fixed(to);
      // The polyline's own ends, not the corners found along it.
      piece.open_source = !cyclic_ && from == 0 && piece.fixed_source;
      piece.open_target = !cyclic_ && to + 1 == p_.size() && piece.fixed_target;
      it = cache_.emplace(std::make_pair(from, to), fit_piece(piece, s_)).first;
    }
    return it->second;
  }

private:
  const std::vector<V3>& p_;
  bool cyclic_;
  const Breaks& breaks_;
  std::size_t polyline_;
  const Fitting_settings& s_;
  std::map<std::pair<std::size_t, std::size_t>, Fitted_segment> cache_;
};

// The number of pieces between the breaks: one fewer than the breaks of an
// open polyline, as many on a closed loop.
inline std::size_t number_of_pieces(const Breaks& breaks, bool cyclic)
{
  return cyclic ? breaks.size() : breaks.size() - 1;
}

// While two pieces meet at a corner where the two together fit as one piece,
// and either their fitted segments turn by less than the corner angle or the
// one piece has a simpler type than one of them (a corner at a stray vertex,
// which the pieces had to reach), that corner is removed: noise made it.
// Other breaks stay, and a loop keeps two breaks at least.
inline void merge_corners_of_noise(Breaks& breaks, bool cyclic, Polyline_pieces& fitted, const Fitting_settings& s)
{
  for (bool merged = true; merged && breaks.size() > 2;) {
    merged = false;
    const std::size_t nb = breaks.size();
    for (std::size_t b = cyclic ? 0 : 1; b < (cyclic ? nb : nb - 1) && !merged; ++b) {
      if (!breaks[b].corner) continue;
      const std::size_t at = breaks[b].vertex;
      const std::size_t before = breaks[(b + nb - 1) % nb].vertex, after = breaks[(b + 1) % nb].vertex;
      const Fitted_segment& left = fitted(before, at);
      const Fitted_segment& right = fitted(at, after);
      const Fitted_segment& both = fitted(before, after);
      if (!both.accepted) continue;
      const bool turns = turns_by_corner_angle(left.primitive.derivative(1), right.primitive.derivative(0), s);
      const bool simpler = int(both.primitive.kind) < std::max(int(left.primitive.kind), int(right.primitive.kind));
      if (turns && !simpler) continue;
      breaks.erase(breaks.begin() + std::ptrdiff_t(b));
      merged = true;
    }
  }
}

// The turn at a vertex is measured over a window on either side; two edges
// from an end, the window after the vertex reaches over both edges, so that
// where the polyline turns at its last vertex but one (its last edge
// bridging to a junction across a corner) the corner is found one vertex
// early, and the end piece, three vertices across the corner, would become
// their chord.  Such a corner moves to the middle vertex of the end piece
// when the two edges turn there by more than the corner angle and the piece
// on its other side, extended to that vertex, still fits, with a type as
// simple.  For an open polyline.
inline void move_corners_to_end_edges(Breaks& breaks, Polyline_pieces& fitted, const Fitting_settings& s)
{
  const std::size_t nb = breaks.size();
  if (nb < 3) return;
  auto turns_at = [&](std::size_t i) {
    return turns_by_corner_angle(fitted.vertex(i) - fitted.vertex(i - 1), fitted.vertex(i + 1) - fitted.vertex(i), s);
  };
  auto still_fits = [](const Fitted_segment& extended, const Fitted_segment& now) {
    return extended.accepted && int(extended.primitive.kind) <= int(now.primitive.kind);
  };
  bool moved_back = false;
  if (breaks[nb - 2].corner && breaks[nb - 1].vertex - breaks[nb - 2].vertex == 2) {
    const std::size_t to = breaks[nb - 2].vertex + 1, other = breaks[nb - 3].vertex;
    moved_back = turns_at(to) && still_fits(fitted(other, to), fitted(other, breaks[nb - 2].vertex));
    if (moved_back) breaks[nb - 2].vertex = to;
  }
  if (breaks[1].corner && breaks[1].vertex - breaks[0].vertex == 2 && !(moved_back && nb == 3)) {
    const std::size_t to = breaks[1].vertex - 1, other = breaks[2].vertex;
    if (turns_at(to) && still_fits(fitted(to, other), fitted(breaks[1].vertex, other))) breaks[1].vertex = to;
  }
}

// A spline, anchored on the end vertices of its piece, that leaves out the
// vertex next to one of them as an outlier turns there: the end edge of the
// piece crosses a corner, as when the detector's polyline bridges its last
// edge to a junction.  That edge becomes a piece of its own (a line, the two
// meeting at a junction), when the rest of the piece fits within the
// tolerance without it.
inline void split_end_edges(Breaks& breaks, bool cyclic, Polyline_pieces& fitted)
{
  const std::size_t n = fitted.size();
  for (std::size_t b = 0; b < number_of_pieces(breaks, cyclic); ++b) {
    const std::size_t from = breaks[b].vertex, to = breaks[(b + 1) % breaks.size()].vertex;
    const Fitted_segment& piece = fitted(from, to);
    const std::size_t m = piece.points.size();
    if (piece.primitive.kind != Kind::spline || m < 6) continue; // the rest keeps 4 vertices
    const bool front = !piece.inlier[1], back = !piece.inlier[m - 2];
    const std::size_t first = front ? (from + 1) % n : from, last = back ? (to + n - 1) % n : to;
    if ((!front && !back) || !fitted(first, last).accepted) continue;
    std::ptrdiff_t at = std::ptrdiff_t(b) + 1;
    for (const std::size_t split : {first, last}) {
      if (split == from || split == to) continue;
      Break inserted;
      inserted.vertex = split;
      inserted.fixed = true;
      breaks.insert(breaks.begin() + at, inserted);
      ++at;
      ++b;
    }
  }
}

// Whether the pieces between breaks `b` to `b + parts` all fit, as lines
// and arcs in turn, meeting without a corner.  Every piece is fitted.
inline bool lines_and_arcs_in_turn(const Breaks& breaks, std::size_t b, std::size_t parts, Polyline_pieces& fitted,
                                   const Fitting_settings& s)
{
  bool simple = true;
  for (std::size_t k = 0; k < parts; ++k) {
    const Fitted_segment& part = fitted(breaks[b + k].vertex, breaks[(b + k + 1) % breaks.size()].vertex);
    simple = simple && part.accepted && part.primitive.kind != Kind::spline;
    if (k == 0 || !simple) continue;
    const Fitted_segment& previous = fitted(breaks[b + k - 1].vertex, breaks[b + k].vertex);
    const V3 dl = previous.primitive.derivative(1), dr = part.primitive.derivative(0);
    simple = previous.primitive.kind != part.primitive.kind && dl.norm() > 0 && dr.norm() > 0 &&
             dl.normalized().dot(dr.normalized()) >= s.corner_cosine;
  }
  return simple;
}

// A piece that only a spline fits is split where its curvature changes
// (`curvature_splits`, the splits moved to the tangent points by
// `refine_splits`), when every part then fits as a line or an arc, in turn
// (`lines_and_arcs_in_turn`); those breaks are `smooth`.
inline void split_where_the_curvature_changes(Breaks& breaks, bool cyclic, Polyline_pieces& fitted,
                                              const Fitting_settings& s)
{
  for (std::size_t b = 0; b < number_of_pieces(breaks, cyclic); ++b) {
    const std::size_t from = breaks[b].vertex, to = breaks[(b + 1) % breaks.size()].vertex;
    if (fitted(from, to).primitive.kind != Kind::spline) continue;
    const std::vector<V3> q = fitted.points(from, to);
    std::vector<std::size_t> splits = curvature_splits(q, fitted.is_fixed(from), fitted.is_fixed(to), s);
    if (splits.empty()) continue;
    refine_splits(q, splits, fitted.is_fixed(from), fitted.is_fixed(to), s);
    Breaks inserted(splits.size());
    for (std::size_t k = 0; k < splits.size(); ++k) {
      inserted[k].vertex = (from + splits[k]) % fitted.size();
      inserted[k].fixed = true;
      inserted[k].smooth = true;
    }
    const auto at = breaks.begin() + std::ptrdiff_t(b) + 1;
    breaks.insert(at, inserted.begin(), inserted.end());
    if (lines_and_arcs_in_turn(breaks, b, splits.size() + 1, fitted, s)) {
      b += splits.size();
      continue;
    }
    const auto first = breaks.begin() + std::ptrdiff_t(b) + 1;
    breaks.erase(first, first + std::ptrdiff_t(splits.size()));
  }
}

// Fits the pieces of `p` between consecutive `breaks` (cyclically on a closed
// loop, whose last vertex is then not repeated), then merges the corners
// that noise made (`merge_corners_of_noise`), moves a corner found two edges
// from an end to the vertex next to it (`move_corners_to_end_edges`), makes
// a spline's end edge across a corner a piece of its own (`split_end_edges`)
// and splits a piece that only a spline fits where its curvature changes
// (`split_where_the_curvature_changes`).  Returns the segments of the pieces
// between the breaks as they are then.
inline std::vector<Fitted_segment> fit_between_breaks(const std::vector<V3>& p, bool cyclic, Breaks& breaks,
                                                      std::size_t polyline, const Fitting_settings& s)
{
  Polyline_pieces fitted(p, cyclic, breaks, polyline, s);
  merge_corners_of_noise(breaks, cyclic, fitted, s);
  if (!cyclic) move_corners_to_end_edges(breaks, fitted, s);
  split_end_edges(breaks, cyclic, fitted);
  split_where_the_curvature_changes(breaks, cyclic, fitted, s);
  std::vector<Fitted_segment> result;
  const std::size_t nb = breaks.size();
  for (std::size_t b = 0; b < number_of_pieces(breaks, cyclic); ++b)
    result.push_back(fitted(breaks[b].vertex, breaks[(b + 1) % nb].vertex));
  return result;
}

} // namespace parametric
} // namespace internal
} // namespace Feature_curves
} // namespace CGAL

#endif // CGAL_FEATURE_CURVES_INTERNAL_PARAMETRIC_POLYLINE_PIECES_H
