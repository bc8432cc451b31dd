// SPDX-License-Identifier: GPL-3.0-or-later
// Splits of a piece where its curvature changes (a straight crease running
// tangentially into an arc), and the tangent points that place them.
#ifndef CGAL_FEATURE_CURVES_INTERNAL_PARAMETRIC_CURVATURE_SPLITS_H
#define CGAL_FEATURE_CURVES_INTERNAL_PARAMETRIC_CURVATURE_SPLITS_H

#include <CGAL/Feature_curves/internal/parametric/Fitted_segment.h>
#include <CGAL/Feature_curves/internal/parametric/Fitting_settings.h>
#include <CGAL/Feature_curves/internal/parametric/Jitter.h>
#include <CGAL/Feature_curves/internal/parametric/Least_squares_models.h>
#include <CGAL/Feature_curves/internal/parametric/Piece_fit.h>
#include <CGAL/Feature_curves/internal/parametric/Primitive.h>
#include <CGAL/Feature_curves/internal/parametric/Robust_fit.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

namespace CGAL {
namespace Feature_curves {
namespace internal {
namespace parametric {

// Splits where the curvature changes: a crease that runs straight into a
// circular arc tangentially (a fillet between two flat faces) has no corner,
// and as a whole only a spline fits it.  Such a piece is split into two to
// `most_parts_of_a_split` parts, lines and arcs in turn (no two lines, no two
// arcs in a row), each of which fits as its type within the tolerance and
// within the level of the noise, and no two neighbours of which fit as one
// line or one arc: the curvature jumps between 0 and 1 / R there.  Among such
// splits the one with the smallest sum of squared residuals plus a penalty of
// `part_penalty` noise variances per part wins.  A free-form curve (a helix, an
// ellipse, a wave) has no straight part at the noise level between arcs, or
// needs more parts than that: it stays a spline, whereas lines and arcs would
// follow it only at the tolerance.

constexpr std::size_t fewest_vertices_of_a_part = 4;
constexpr std::size_t most_parts_of_a_split = 4;
constexpr double part_penalty = 10.0;
constexpr double straight_ratio = 0.5;
constexpr double straight_margin = 2.0;
constexpr double constant_curvature_ratio = 1.75;
// Costs within this relative difference are equal: the split of fewer parts,
// then of the earlier vertex, wins, not the last bits of the sums.
constexpr double relative_tie = 1e-9;

struct Simple_fit
{
  bool ok = false;
  double cost = std::numeric_limits<double>::infinity(); // sum of squared residuals, outliers at the tolerance
  double curvature = 0; // of the circle fitted to the vertices, for a line too (0 when it has none)
  // The standard error of `curvature` that the jitter alone gives: a
  // parabola fitted by least squares to n vertices evenly spread over a chord
  // L, each off by sigma, has a second-order coefficient of variance
  // 180 sigma^2 / (n L^4), so the curvature (twice it) errs by 26.8 sigma /
  // (sqrt(n) L^2).  Over a few vertices it is large: a short part of any
  // curve looks straight.
  double curvature_error = 0;
};

// Vertices i to j (included) of q as a line (`arc` false) or as an arc,
// within the tolerance and the noise level; an end at a split or at a
// junction is fixed.
inline Simple_fit simple_fit(const std::vector<V3>& q, std::size_t i, std::size_t j, bool arc, bool fixed_i,
                             bool fixed_j, const Fitting_settings& s)
{
  Simple_fit result;
  if (j < i + fewest_vertices_of_a_part - 1) return result;
  const std::vector<V3> p(q.begin() + std::ptrdiff_t(i), q.begin() + std::ptrdiff_t(j) + 1);
  Circle_model circle;
  Robust_fit r = robust_fit(circle, p, s.tolerance, false, fixed_i, fixed_j);
  if (r.defined) result.curvature = 1 / circle.radius;
  const double chord = (p.back() - p.front()).norm(), sigma = s.noise / (noise_factor * std::sqrt(2.0));
  result.curvature_error = 26.8 * sigma / (std::sqrt(double(p.size())) * chord * chord);
  if (!arc) {
    Line_model line;
    r = robust_fit(line, p, s.tolerance, false, fixed_i, fixed_j);
  } else if (r.accepted) {
    const double sweep = std::abs(circle.sweep(p, r.inlier, false));
    r.accepted = sweep > 0 && sweep <= 2 * pi;
    // Of constant curvature: circles through either half bend alike (an arc
    // of an ellipse or of a spiral does not).
    const std::size_t n = p.size(), h = n / 2;
    if (r.accepted && h >= fewest_vertices_of_a_part) {
      const std::vector<V3> first(p.begin(), p.begin() + std::ptrdiff_t(h) + 1), second(p.begin() + std::ptrdiff_t(h), p.end());
      Circle_model c1, c2;
      const Robust_fit r1 = robust_fit(c1, first, s.tolerance, false, fixed_i, true);
      const Robust_fit r2 = robust_fit(c2, second, s.tolerance, false, true, fixed_j);
      if (r1.defined && r2.defined) {
        const double k1 = 1 / c1.radius, k2 = 1 / c2.radius;
        r.accepted = std::max(k1, k2) <= constant_curvature_ratio * std::min(k1, k2);
      }
    }
  }
  if (!r.accepted || r.rms > s.noise) return result;
  result.ok = true;
  result.cost = r.squares + double(r.outliers) * s.tolerance * s.tolerance;
  return result;
}

// The inner split vertices (increasing) of the vertices q of a piece, or none.
// Candidates are every vertex when q has at most 150 vertices, every
// ceil(n / 150)-th otherwise; dynamic programming over them.
inline std::vector<std::size_t> curvature_splits(const std::vector<V3>& q, bool fixed_front, bool fixed_back,
                                                 const Fitting_settings& s)
{
  const std::size_t n = q.size(), m = fewest_vertices_of_a_part;
  std::vector<std::size_t> none_found;
  if (n < 2 * m - 1 || !std::isfinite(s.noise)) return none_found;
  const std::size_t stride = std::max<std::size_t>(1, (n + 149) / 150);
  std::vector<std::size_t> c{0};
  for (std::size_t k = m - 1; k + m <= n; k += stride) c.push_back(k);
  c.push_back(n - 1);
  const std::size_t nc = c.size(), parts = most_parts_of_a_split;
  const double sigma = s.noise / noise_factor, penalty = part_penalty * sigma * sigma;
  // fit[kind][a][b]: candidates a < b as a line (0) or an arc (1).
  std::vector<std::vector<std::vector<Simple_fit>>> fit(2, std::vector<std::vector<Simple_fit>>(nc, std::vector<Simple_fit>(nc)));
  for (int kind = 0; kind < 2; ++kind)
    for (std::size_t a = 0; a < nc; ++a)
      for (std::size_t b = a + 1; b < nc; ++b)
        if (!(a == 0 && b == nc - 1))
          fit[kind][a][b] = simple_fit(q, c[a], c[b], kind == 1, a == 0 ? fixed_front : true,
                                       b == nc - 1 ? fixed_back : true, s);
  // cost[k][b][kind]: the best k + 1 parts from candidate 0 to b, the last of `kind`.
  const double infinity = std::numeric_limits<double>::infinity();
  std::vector<std::vector<std::array<double, 2>>> cost(parts, std::vector<std::array<double, 2>>(nc, {infinity, infinity}));
  std::vector<std::vector<std::array<std::size_t, 2>>> from(parts, std::vector<std::array<std::size_t, 2>>(nc, {0, 0}));
  // An arc is one where no line fits at the noise level.
  for (int kind = 0; kind < 2; ++kind)
    for (std::size_t b = 1; b < nc; ++b)
      if (fit[kind][0][b].ok && !(kind == 1 && fit[0][0][b].ok)) cost[0][b][kind] = fit[kind][0][b].cost + penalty;
  for (std::size_t k = 1; k < parts; ++k)
    for (int kind = 0; kind < 2; ++kind)
      for (std::size_t b = 1; b < nc; ++b)
        for (std::size_t a = 1; a < b; ++a) {
          const double before = cost[k - 1][a][1 - kind];
          if (!(before < infinity) || !fit[kind][a][b].ok || (kind == 1 && fit[0][a][b].ok)) continue;
          // Neighbours that fit as one line or one arc need no split between them.
          const std::size_t start = k == 1 ? 0 : from[k - 1][a][1 - kind];
          if (fit[0][start][b].ok || fit[1][start][b].ok) continue;
          // The line is straight beside the arc: a circle through its own
          // vertices bends much less (on a helix or an ellipse it does not),
          // by more than the jitter of its vertices can explain.
          const Simple_fit& line = kind == 0 ? fit[0][a][b] : fit[0][start][a];
          const Simple_fit& arc = kind == 0 ? fit[1][start][a] : fit[1][a][b];
          if (!(line.curvature + straight_margin * line.curvature_error < straight_ratio * arc.curvature)) continue;
          const double total = before + fit[kind][a][b].cost + penalty;
          if (total < cost[k][b][kind] * (1 - relative_tie)) {
            cost[k][b][kind] = total;
            from[k][b][kind] = a;
          }
        }
  double best = infinity;
  std::size_t best_k = 0;
  int best_kind = 0;
  for (std::size_t k = 1; k < parts; ++k)
    for (int kind = 0; kind < 2; ++kind)
      if (cost[k][nc - 1][kind] < best * (1 - relative_tie)) {
        best = cost[k][nc - 1][kind];
        best_k = k;
        best_kind = kind;
      }
  if (!(best < infinity)) return none_found;
  std::vector<std::size_t> splits;
  for (std::size_t k = best_k, b = nc - 1; k > 0; --k) {
    b = from[k][b][best_kind];
    splits.push_back(c[b]);
    best_kind = 1 - best_kind;
  }
  std::reverse(splits.begin(), splits.end());
  return splits;
}

// How far, in tolerances, the tangent point of a split where the curvature
// changes may lie from the vertex where the piece was split.
constexpr double tangent_reach = 4.0;

// The point where a line and an arc, or two arcs, fitted on either side of a
// split where the curvature changes touch: on a line, the foot of the
// perpendicular from the center, with its projection onto the circle; on two
// circles, their points on the line of the centers nearest to the former
// junction `j0`; the mean of the two points.  The vertex where the piece was
// split is uncertain along the curve by about sqrt(2 R e) for a radius R and
// residuals e, since the circle leaves its tangent only quadratically; the
// tangent point of the fitted primitives is not.  False when the primitives
// give no such point (two lines, a line through the center, concentric arcs).
inline bool tangent_point(const Primitive& a, const Primitive& b, const V3& j0, V3& x)
{
  auto on_circle = [](const Primitive& c, const V3& towards, V3& q) {
    V3 d = towards - c.center;
    d -= d.dot(c.normal) * c.normal;
    if (!(d.norm() > 1e-9 * c.radius)) return false;
    q = c.center + c.radius * d.normalized();
    return true;
  };
  if (a.kind == Kind::spline || b.kind == Kind::spline || (a.kind == Kind::line && b.kind == Kind::line))
    return false;
  if (a.kind == Kind::line || b.kind == Kind::line) {
    const Primitive& line = a.kind == Kind::line ? a : b;
    const Primitive& arc = a.kind == Kind::line ? b : a;
    const V3 d = (line.target - line.source).normalized();
    const V3 foot = line.source + (arc.center - line.source).dot(d) * d;
    V3 q;
    if (!d.allFinite() || !on_circle(arc, foot, q)) return false;
    x = 0.5 * (foot + q);
    return true;
  }
  const V3 axis = b.center - a.center;
  V3 qa, qb;
  const V3 ta = (j0 - a.center).dot(axis) >= 0 ? V3(a.center + axis) : V3(a.center - axis);
  const V3 tb = (j0 - b.center).dot(axis) >= 0 ? V3(b.center + axis) : V3(b.center - axis);
  if (!on_circle(a, ta, qa) || !on_circle(b, tb, qb)) return false;
  x = 0.5 * (qa + qb);
  return true;
}

// The vertex where a piece is split (`curvature_splits`) is uncertain (see
// tangent_point), so that another jitter of the same curve splits it some
// vertices away, and the parts then hold vertices of their neighbour's kind.
// Each split moves to the vertex nearest to the tangent point of the fitted
// parts, and the parts are refitted, until no split moves (at most
// `refine_rounds` rounds).  A split moves only to a
// vertex nearer by more than a tenth of a spacing (two vertices about as near
// do not take turns), and keeps `fewest_vertices_of_a_part` on either side.
constexpr int refine_rounds = 3;

inline void refine_splits(const std::vector<V3>& q, std::vector<std::size_t>& splits, bool fixed_front,
                          bool fixed_back, const Fitting_settings& s)
{
  const std::size_t m = fewest_vertices_of_a_part;
  for (int round = 0; round < refine_rounds; ++round) {
    std::vector<std::size_t> ends{0};
    ends.insert(ends.end(), splits.begin(), splits.end());
    ends.push_back(q.size() - 1);
    std::vector<Fitted_segment> parts;
    for (std::size_t k = 0; k + 1 < ends.size(); ++k) {
      Piece piece;
      piece.points.assign(q.begin() + std::ptrdiff_t(ends[k]), q.begin() + std::ptrdiff_t(ends[k + 1]) + 1);
      piece.fixed_source = k > 0 || fixed_front;
      piece.fixed_target = k + 2 < ends.size() || fixed_back;
      parts.push_back(fit_piece(piece, s));
    }
    bool moved = false;
    for (std::size_t k = 1; k + 1 < ends.size(); ++k) {
      V3 x;
      if (!tangent_point(parts[k - 1].primitive, parts[k].primitive, q[ends[k]], x) ||
          !((x - q[ends[k]]).norm() <= tangent_reach * s.tolerance))
        continue;
      std::size_t nearest = ends[k];
      for (std::size_t i = ends[k - 1] + m - 1; i + m - 1 <= ends[k + 1]; ++i)
        if ((q[i] - x).norm() < (q[nearest] - x).norm()) nearest = i;
      if ((q[nearest] - x).norm() < (q[ends[k]] - x).norm() - 0.1 * s.spacing) {
        splits[k - 1] = ends[k] = nearest; // the next split keeps its distance to this one
        moved = true;
      }
    }
    if (!moved) return;
  }
}

} // namespace parametric
} // namespace internal
} // namespace Feature_curves
} // namespace CGAL

#endif // CGAL_FEATURE_CURVES_INTERNAL_PARAMETRIC_CURVATURE_SPLITS_H
