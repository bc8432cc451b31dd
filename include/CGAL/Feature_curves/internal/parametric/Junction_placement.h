// SPDX-License-Identifier: GPL-3.0-or-later
// The junctions of the fitted segments: their meeting points, and the ends of
// the segments moved there.
#ifndef CGAL_FEATURE_CURVES_INTERNAL_PARAMETRIC_JUNCTION_PLACEMENT_H
#define CGAL_FEATURE_CURVES_INTERNAL_PARAMETRIC_JUNCTION_PLACEMENT_H

#include <CGAL/Feature_curves/internal/parametric/Fitted_segment.h>
#include <CGAL/Feature_curves/internal/parametric/Fitting_settings.h>
#include <CGAL/Feature_curves/internal/parametric/Least_squares_models.h>
#include <CGAL/Feature_curves/internal/parametric/Piece_fit.h>
#include <CGAL/Feature_curves/internal/parametric/Primitive.h>
#include <CGAL/Feature_curves/internal/parametric/Statistical_tests.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <utility>
#include <vector>

namespace CGAL {
namespace Feature_curves {
namespace internal {
namespace parametric {

// Junctions.

// A point of the primitive near x and the unit tangent there: the local line
// that the junction's least-squares solve uses.
inline void local_line(const Primitive& c, const V3& x, double spacing, V3& q, V3& d)
{
  const double t = c.closest_parameter(x, spacing);
  q = c.point(t);
  d = c.derivative(t);
  d = d.norm() > 0 ? V3(d.normalized()) : V3(V3::Zero());
}

// The least-squares meeting point of the fitted segments at one junction:
// the point nearest to the tangent lines of the segments at their points
// closest to it, pulled weakly towards the former junction `j0` so that
// segments meeting (almost) in line keep it where it was along their
// direction; three rounds, each from the previous estimate.  A point that
// would move further than the tolerance from j0 is not trusted: the mean
// of the closest points is used instead.
inline V3 meeting_point(const std::vector<const Fitted_segment*>& segments, const V3& j0, const Fitting_settings& s)
{
  // Each segment weighs 1 / (e^2 + (tolerance / 4)^2), e its fitting error:
  // a coarse fit says less about where it ends.
  std::vector<double> weight;
  double total = 0;
  for (const Fitted_segment* f : segments) {
    weight.push_back(1.0 / (f->error * f->error + 0.0625 * s.tolerance * s.tolerance));
    total += weight.back();
  }
  const double lambda = 0.01 * total;
  V3 x = j0;
  for (int round = 0; round < 3; ++round) {
    Eigen::Matrix3d A = lambda * Eigen::Matrix3d::Identity();
    Eigen::Vector3d b = lambda * j0;
    for (std::size_t k = 0; k < segments.size(); ++k) {
      V3 q, d;
      local_line(segments[k]->primitive, x, s.spacing, q, d);
      const Eigen::Matrix3d P = weight[k] * (Eigen::Matrix3d::Identity() - d * d.transpose());
      A += P;
      b += P * q;
    }
    const V3 next = A.ldlt().solve(b);
    if (!next.allFinite()) break;
    x = next;
  }
  if (!((x - j0).norm() <= s.tolerance)) {
    x = V3::Zero();
    for (const Fitted_segment* f : segments) {
      V3 q, d;
      local_line(f->primitive, j0, s.spacing, q, d);
      x += q;
    }
    x /= double(segments.size());
  }
  return x;
}

// The arc from A to B nearest to the flagged points in the least-squares
// sense: its plane turns about the chord AB and its center moves along the
// chord's bisector in that plane, two parameters found by Levenberg-Marquardt
// steps (numerical derivatives) from the fitted circle.  The arc runs from A
// counterclockwise around the normal, which stays on the side of the fitted
// one, to B; it must still pass by the middle of the fitted arc.
inline bool arc_through(const V3& A, const V3& B, const Primitive& fitted, const std::vector<V3>& p,
                        const std::vector<char>& inlier, Primitive& out)
{
  const V3 chord = B - A;
  const double L = chord.norm();
  if (!(L > 0)) return false;
  const V3 u = chord / L, mid = 0.5 * (A + B);
  V3 n0 = fitted.normal - fitted.normal.dot(u) * u;
  if (!(n0.norm() > 1e-3)) return false;
  n0.normalize();
  const V3 b0 = u.cross(n0);
  auto frame = [&](double theta, double delta, V3& c, V3& n) {
    n = std::cos(theta) * n0 + std::sin(theta) * b0;
    c = mid + delta * n.cross(u);
  };
  auto residuals = [&](double theta, double delta, std::vector<double>& r) {
    Circle_model circle;
    frame(theta, delta, circle.center, circle.normal);
    circle.radius = (A - circle.center).norm();
    r.clear();
    double cost = 0;
    for (std::size_t i = 0; i < p.size(); ++i)
      if (inlier[i]) {
        r.push_back(circle.distance(p[i]));
        cost += r.back() * r.back();
      }
    return cost;
  };
  double theta = 0, delta = (fitted.center - mid).dot(n0.cross(u));
  std::vector<double> r0, r1, r2, trial;
  double cost = residuals(theta, delta, r0), mu = 1e-3;
  for (int it = 0; it < 30 && mu < 1e8; ++it) {
    const double h1 = 1e-7, h2 = 1e-7 * (L + std::abs(delta));
    residuals(theta + h1, delta, r1);
    residuals(theta, delta + h2, r2);
    Eigen::Matrix2d JtJ = Eigen::Matrix2d::Zero();
    Eigen::Vector2d Jtr = Eigen::Vector2d::Zero();
    for (std::size_t i = 0; i < r0.size(); ++i) {
      const Eigen::Vector2d J((r1[i] - r0[i]) / h1, (r2[i] - r0[i]) / h2);
      JtJ += J * J.transpose();
      Jtr += J * r0[i];
    }
    Eigen::Matrix2d damped = JtJ;
    damped(0, 0) += mu * JtJ(0, 0) + 1e-30;
    damped(1, 1) += mu * JtJ(1, 1) + 1e-30;
    const Eigen::Vector2d step = damped.ldlt().solve(-Jtr);
    if (!step.allFinite()) break;
    const double next = residuals(theta + step(0), delta + step(1), trial);
    if (next < cost) {
      theta += step(0);
      delta += step(1);
      cost = next;
      r0.swap(trial);
      mu *= 0.3;
      if (std::abs(step(0)) < 1e-12 && std::abs(step(1)) < 1e-12 * L) break;
    } else {
      mu *= 10;
    }
  }
  out = fitted;
  frame(theta, delta, out.center, out.normal);
  out.radius = (A - out.center).norm();
  out.source = A;
  out.target = B;
  out.angle = ccw_angle(A - out.center, B - out.center, out.normal);
  const double middle = ccw_angle(A - out.center, fitted.point(0.5) - out.center, out.normal);
  return out.angle > 0 && middle < out.angle && std::isfinite(out.radius);
}

// Places the ends of a fitted segment at `source` and `target`.  A line
// takes them as its end points and a spline as its end control points (a
// clamped spline passes through them).  An arc becomes the arc through the
// new ends nearest to the vertices (`arc_through`), when that arc still fits
// them; otherwise it keeps its circle, ends at the new points exactly, and
// its angle is that between the projections of the new ends.
inline void place_ends(Fitted_segment& f, const V3& source, const V3& target, const Fitting_settings& s)
{
  Primitive& c = f.primitive;
  switch (c.kind) {
  case Kind::line:
    c.source = source;
    c.target = target;
    return;
  case Kind::spline:
    c.control.front() = source;
    c.control.back() = target;
    c.source = source;
    c.target = target;
    return;
  case Kind::arc:
    break;
  }
  if (c.source == source && c.target == target) return;
  Primitive rebuilt;
  if (arc_through(source, target, c, f.points, f.inlier, rebuilt)) {
    const double error = two_sided_error(rebuilt, f.points, f.inlier, false, s.spacing);
    if (error <= std::max(s.tolerance, 1.5 * f.error)) {
      c = rebuilt;
      return;
    }
  }
  Circle_model circle;
  circle.center = c.center;
  circle.normal = c.normal;
  circle.radius = c.radius;
  const V3 ps = circle.project(source), pt = circle.project(target);
  double angle = ccw_angle(ps - c.center, pt - c.center, c.normal);
  if (!(angle > 1e-12)) angle = 2 * pi;
  c.source = source;
  c.target = target;
  c.angle = angle;
}

// A line or an arc whose ends move to junctions off its line or circle (the
// detector's junction vertex off the crease, or two junctions merged into
// one) pivots or slides away from its vertices, which no longer tell where
// it lies.  And a line fitted to a bowed crease passes through the middle
// of its bow, within the floor of the test of lack of fit, but once its ends
// are at the junctions it is the chord of the bow, off the middle vertices
// by the whole sagitta.  So the moved segment must still pass the test of
// lack of fit of the fitted ones (explained_by_jitter, with the jitter of its
// polyline), and its root mean square distance must not grow more than
// `moved_end_growth` times beyond `moved_end_floor` tolerances; otherwise
// the segment becomes the spline through the new ends nearest to its
// vertices (its control points chosen as in fit_spline_piece), when that
// spline is nearer to them.
constexpr double moved_end_growth = 2.0;
constexpr double moved_end_floor = 0.25;

// The sum of the squared distances of the inliers to `c`.
inline double squared_distances(const Primitive& c, const std::vector<V3>& p, const std::vector<char>& inlier,
                                double spacing)
{
  const double length = c.length();
  double squares = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (inlier[i]) squares += std::pow(c.distance(p[i], spacing, length), 2);
  return squares;
}

// Moves the ends of a fitted segment to `source` and `target` (place_ends),
// a line or an arc that the move takes away from its vertices becoming the
// spline through them (above).
inline void move_ends(Fitted_segment& f, const V3& source, const V3& target, const Fitting_settings& s)
{
  if (f.primitive.kind == Kind::spline) {
    place_ends(f, source, target, s);
    return;
  }
  const std::size_t inliers = count(f.inlier);
  auto rms = [&](double squares) { return std::sqrt(squares / double(std::max<std::size_t>(1, inliers))); };
  const double rms_before = rms(squared_distances(f.primitive, f.points, f.inlier, s.spacing));
  place_ends(f, source, target, s);
  const Primitive& c = f.primitive;
  if (c.source == c.target) return; // a full circle
  const double squares_after = squared_distances(c, f.points, f.inlier, s.spacing), rms_after = rms(squares_after);
  const bool grown = rms_after > moved_end_growth * rms_before && rms_after > moved_end_floor * s.tolerance;
  if (!grown && explained_by_jitter(rms_after, squares_after, inliers, c.kind == Kind::line ? 4 : 6, s)) return;
  std::vector<V3> through = f.points;
  through.front() = source;
  through.back() = target;
  Fitted_segment spline = f;
  spline.accepted = false;
  fit_spline_piece(through, s, spline); // fewer than four vertices: a chord, not taken
  if (spline.primitive.kind == Kind::spline &&
      squared_distances(spline.primitive, f.points, f.inlier, s.spacing) < squares_after)
    f = std::move(spline);
}

} // namespace parametric
} // namespace internal
} // namespace Feature_curves
} // namespace CGAL

#endif // CGAL_FEATURE_CURVES_INTERNAL_PARAMETRIC_JUNCTION_PLACEMENT_H
