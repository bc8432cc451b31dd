// SPDX-License-Identifier: GPL-3.0-or-later
// Fitting one piece of a polyline: a line, else a circular arc (a full circle
// for a closed loop), else a clamped cubic B-spline whose number of control
// points Mallows' Cp chooses.
#ifndef CGAL_FEATURE_CURVES_INTERNAL_PARAMETRIC_PIECE_FIT_H
#define CGAL_FEATURE_CURVES_INTERNAL_PARAMETRIC_PIECE_FIT_H

#include <CGAL/Feature_curves/internal/parametric/Fitted_segment.h>
#include <CGAL/Feature_curves/internal/parametric/Fitting_settings.h>
#include <CGAL/Feature_curves/internal/parametric/Least_squares_models.h>
#include <CGAL/Feature_curves/internal/parametric/Primitive.h>
#include <CGAL/Feature_curves/internal/parametric/Robust_fit.h>
#include <CGAL/Feature_curves/internal/parametric/Statistical_tests.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <utility>
#include <vector>

namespace CGAL {
namespace Feature_curves {
namespace internal {
namespace parametric {

// Keeps a fit in `out`: the primitive, the inliers, outliers and root mean
// square distance of its robust fit, its error both ways, and whether it is
// accepted.
inline void keep_fit(const Primitive& c, const Robust_fit& r, double error, bool accepted, Fitted_segment& out)
{
  out.primitive = c;
  out.inlier = r.inlier;
  out.outliers = r.outliers;
  out.error = error;
  out.rms = r.rms;
  out.accepted = accepted;
}

inline bool fit_line_piece(const Piece& piece, const Fitting_settings& s, Fitted_segment& out)
{
  const std::vector<V3>& p = piece.points;
  Line_model line;
  Robust_fit r = robust_fit(line, piece, s.tolerance, false);
  if (!r.accepted || !explained_by_jitter(r, 4, s)) return false;
  Primitive c;
  c.kind = Kind::line;
  c.source = line.project(p.front());
  c.target = line.project(p.back());
  if (!((c.target - c.source).norm() > 1e-9 * s.spacing)) return false;
  // The segment, not only its line, is to follow the points (no hook beyond an end).
  const double error = two_sided_error(c, p, r.inlier, false, s.spacing);
  if (!(error <= s.tolerance)) return false;
  keep_fit(c, r, error, true, out);
  return true;
}

inline bool fit_arc_piece(const Piece& piece, bool closed, const Fitting_settings& s, Fitted_segment& out)
{
  const std::vector<V3>& p = piece.points;
  Circle_model circle;
  Robust_fit r = robust_fit(circle, piece, s.tolerance, closed);
  if (!r.accepted || !explained_by_jitter(r, 6, s)) return false;
  double sweep = circle.sweep(p, r.inlier, closed);
  if (sweep < 0) {
    circle.normal = -circle.normal;
    sweep = -sweep;
  }
  if (closed ? std::abs(sweep - 2 * pi) > 0.5 : !(sweep > 0 && sweep <= 2 * pi)) return false;
  Primitive a;
  a.kind = Kind::arc;
  a.center = circle.center;
  a.normal = circle.normal;
  a.radius = circle.radius;
  a.angle = closed ? 2 * pi : sweep;
  a.source = circle.project(p.front());
  V3 u, w;
  a.arc_frame(u, w);
  a.target = closed ? a.source : a.circle_point(u, w, a.angle);
  // The arc, not only its circle, is to follow the points.
  const double error = two_sided_error(a, p, r.inlier, closed, s.spacing);
  if (!(error <= s.tolerance)) return false;
  keep_fit(a, r, error, true, out);
  return true;
}

// A spline may get as many control points as the piece has vertices (at
// most the maximum): fewer leave a short piece that bends at every vertex
// beyond the tolerance, away from its vertices.  Among the splines within the
// tolerance, the number of control points is that of the least Mallows' Cp:
// the sum of squared distances plus `spline_penalty` sigma^2 per parameter
// (3 per inner control point), sigma the jitter of the vertices
// (`Fitting_settings::jitter`), an estimate of how far the spline lies from
// the curve that the vertices sample.  The fewest control points within the
// tolerance are too stiff on noisy polylines: they cut the bends of a
// free-form crease by up to the tolerance.  The splines with
// more control points are fitted without the outliers of the first one
// within the tolerance, or they would bend to follow them.
constexpr double spline_penalty = 2.0;

// The end control points are the end vertices: 3 parameters per inner one.
inline double spline_parameters(std::size_t m) { return 3.0 * double(m - 2); }

struct Spline_candidate
{
  Robust_fit fit;
  Primitive curve;
};

inline Spline_candidate fit_spline(const std::vector<V3>& p, std::size_t m, const Fitting_settings& s)
{
  Spline_candidate c;
  Spline_model spline;
  spline.m = m;
  c.fit = robust_fit(spline, p, s.tolerance, false);
  if (!c.fit.defined) return c;
  c.curve.kind = Kind::spline;
  c.curve.control = spline.control;
  c.curve.knots = spline.knots;
  c.curve.source = c.curve.control.front();
  c.curve.target = c.curve.control.back();
  const double back = distance_to_polyline(c.curve, p, s.spacing);
  c.fit.accepted = c.fit.accepted && back <= s.tolerance && explained_by_jitter(c.fit, spline_parameters(m), s);
  c.fit.error = std::max(c.fit.error, back);
  return c;
}

inline void keep_spline(const Spline_candidate& c, Fitted_segment& out)
{
  keep_fit(c.curve, c.fit, c.fit.error, c.fit.accepted, out);
}

inline void fit_spline_piece(const std::vector<V3>& p, const Fitting_settings& s, Fitted_segment& out)
{
  const std::size_t cap = std::max<std::size_t>(4, std::min(s.maximum_control_points, p.size()));
  auto next = [](std::size_t m) { return m + std::max<std::size_t>(1, m / 5); };
  // The fewest control points within the tolerance, else the closest spline.
  bool have = false;
  double first_squares = 0;
  std::size_t m = 4;
  for (; m <= cap && !out.accepted; m = next(m)) {
    const Spline_candidate c = fit_spline(p, m, s);
    if (c.fit.defined && (!have || c.fit.accepted || c.fit.error < out.error)) {
      keep_spline(c, out);
      first_squares = c.fit.squares;
      have = true;
    }
  }
  if (out.accepted) {
    // More control points, on the inliers of that spline, while Cp can still fall.
    std::vector<V3> kept;
    for (std::size_t i = 0; i < p.size(); ++i)
      if (out.inlier[i]) kept.push_back(p[i]);
    const double per_parameter = spline_penalty * s.jitter * s.jitter;
    double best = first_squares + per_parameter * spline_parameters(out.primitive.control.size());
    Spline_candidate chosen;
    for (; m <= std::min(cap, kept.size()); m = next(m)) {
      const double penalty = per_parameter * spline_parameters(m);
      if (!(penalty < best)) break; // no more control points can cost less
      Spline_candidate c = fit_spline(kept, m, s);
      const double cost = c.fit.squares + double(c.fit.outliers) * s.tolerance * s.tolerance + penalty;
      if (c.fit.defined && c.fit.accepted && cost < best) {
        best = cost;
        chosen = std::move(c);
      }
    }
    if (chosen.fit.defined) {
      // Its distances were measured on the inliers only; the outliers of the first stay outliers.
      std::vector<char> inlier = out.inlier;
      for (std::size_t i = 0, k = 0; i < p.size(); ++i)
        if (inlier[i]) inlier[i] = chosen.fit.inlier[k++];
      const std::size_t outliers = out.outliers + chosen.fit.outliers;
      keep_spline(chosen, out);
      out.inlier = std::move(inlier);
      out.outliers = outliers;
    }
  }
  if (!have) { // fewer than four points: the chord
    out.primitive = Primitive();
    out.primitive.kind = Kind::line;
    out.primitive.source = p.front();
    out.primitive.target = p.back();
    out.inlier.assign(p.size(), 1);
    out.outliers = 0;
    out.error = 0;
    for (const V3& x : p) out.error = std::max(out.error, out.primitive.distance(x, s.spacing));
    out.accepted = out.error <= s.tolerance;
  }
}

// A line that fits within the tolerance still loses to an arc when the arc's
// residuals are within the level of the noise (`Fitting_settings::noise`) and
// clearly smaller, and either the line's are beyond that level, or the arc
// bows away from its chord by half the tolerance at least and takes away
// more of the line's residuals than chance would (`arc_is_significant`): a
// gentle arc whose sagitta is below the tolerance but well above the jitter
// of the vertices.  The level alone misses long gentle arcs: it is twice the
// jitter and more (the curvature between sparse vertices adds to it), and a
// line leaves a root mean square of only about 0.3 sagittas on an arc.
constexpr double arc_over_line_ratio = 0.7;
constexpr double least_sagitta = 0.5; // in tolerances

inline bool arc_beats_line(const Fitted_segment& line, const Fitted_segment& arc, const Fitting_settings& s)
{
  if (!(arc.rms <= s.noise && arc.rms < arc_over_line_ratio * line.rms)) return false;
  if (line.rms > s.noise) return true;
  const Primitive& a = arc.primitive;
  const double sagitta = a.radius * (1 - std::cos(0.5 * std::min(a.angle, pi)));
  return sagitta >= least_sagitta * s.tolerance && arc_is_significant(line, arc);
}

inline Fitted_segment fit_piece(const Piece& piece, const Fitting_settings& s)
{
  Fitted_segment out;
  out.polyline = piece.polyline;
  out.source_junction = piece.source_junction;
  out.target_junction = piece.target_junction;
  out.points = piece.points;
  if (fit_line_piece(piece, s, out)) {
    Fitted_segment arc = out;
    if (fit_arc_piece(piece, false, s, arc) && arc_beats_line(out, arc, s)) return arc;
    return out;
  }
  if (!fit_arc_piece(piece, false, s, out)) fit_spline_piece(piece.points, s, out);
  return out;
}

} // namespace parametric
} // namespace internal
} // namespace Feature_curves
} // namespace CGAL

#endif // CGAL_FEATURE_CURVES_INTERNAL_PARAMETRIC_PIECE_FIT_H
