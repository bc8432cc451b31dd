// SPDX-License-Identifier: GPL-3.0-or-later
// The three fitted primitives (a line segment, a circular arc, a clamped cubic
// B-spline) as one type: points, derivatives, length, sampling and the closest
// point.
#ifndef CGAL_FEATURE_CURVES_INTERNAL_PARAMETRIC_PRIMITIVE_H
#define CGAL_FEATURE_CURVES_INTERNAL_PARAMETRIC_PRIMITIVE_H

#include <CGAL/Feature_curves/internal/parametric/Bspline_basis.h>
#include <CGAL/Feature_curves/internal/parametric/Fitting_settings.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

namespace CGAL {
namespace Feature_curves {
namespace internal {
namespace parametric {

// The three primitives.

enum class Kind { line, arc, spline };

// A fitted curve on t in [0, 1], with point(0) == source and point(1) == target
// exactly.  An arc is the circle of `center`, `radius` in the plane of the
// unit `normal`, swept counterclockwise around it by `angle` from the
// direction of `source`; when the junctions moved its ends off the circle the
// offsets are spread linearly along the arc, so that it still ends exactly at
// `source` and `target`.  A spline is the clamped cubic of `control` on
// `knots`, starting and ending at its first and last control points.
struct Primitive
{
  Kind kind = Kind::line;
  V3 source = V3::Zero(), target = V3::Zero();
  V3 center = V3::Zero(), normal = V3::Zero();
  double radius = 0, angle = 0;
  std::vector<V3> control;
  std::vector<double> knots;

  // The frame of an arc: u towards the source, w = normal x u.
  void arc_frame(V3& u, V3& w) const
  {
    V3 r = source - center;
    r -= r.dot(normal) * normal;
    u = r.norm() > 0 ? V3(r.normalized()) : any_orthogonal(normal);
    w = normal.cross(u);
  }

  V3 circle_point(const V3& u, const V3& w, double phi) const
  {
    return center + radius * (std::cos(phi) * u + std::sin(phi) * w);
  }

  V3 point(double t) const
  {
    if (t <= 0) return source;
    if (t >= 1) return target;
    switch (kind) {
    case Kind::line:
      return source + t * (target - source);
    case Kind::arc: {
      V3 u, w;
      arc_frame(u, w);
      const V3 start_offset = source - circle_point(u, w, 0);
      const V3 end_offset = target - circle_point(u, w, angle);
      return circle_point(u, w, t * angle) + (1 - t) * start_offset + t * end_offset;
    }
    case Kind::spline:
      return evaluate_bspline(knots, 3, control, t);
    }
    return source;
  }

  V3 derivative(double t) const
  {
    t = std::min(1.0, std::max(0.0, t));
    switch (kind) {
    case Kind::line:
      return target - source;
    case Kind::arc: {
      V3 u, w;
      arc_frame(u, w);
      const V3 start_offset = source - circle_point(u, w, 0);
      const V3 end_offset = target - circle_point(u, w, angle);
      const double phi = t * angle;
      return radius * angle * (-std::sin(phi) * u + std::cos(phi) * w) + end_offset - start_offset;
    }
    case Kind::spline: {
      std::vector<double> dU;
      std::vector<V3> dP;
      derivative_bspline(knots, 3, control, dU, dP);
      return evaluate_bspline(dU, 2, dP, t);
    }
    }
    return target - source;
  }

  // Points at n + 1 evenly spaced parameters, ends included.
  std::vector<V3> dense(std::size_t n) const
  {
    std::vector<V3> points;
    points.reserve(n + 1);
    for (std::size_t i = 0; i <= n; ++i) points.push_back(point(double(i) / double(n)));
    return points;
  }

  double length() const
  {
    if (kind == Kind::line) return (target - source).norm();
    const std::vector<V3> d = dense(kind == Kind::arc ? 256 : std::max<std::size_t>(256, 32 * control.size()));
    double l = 0;
    for (std::size_t i = 1; i < d.size(); ++i) l += (d[i] - d[i - 1]).norm();
    return l;
  }

  // Points about `spacing` apart along the curve (at most `spacing`), the
  // ends exactly source and target.
  std::vector<V3> sample(double spacing) const
  {
    if (kind == Kind::line) {
      const std::size_t parts = std::max<std::size_t>(1, std::size_t(std::ceil(length() / spacing)));
      return dense(parts);
    }
    // Arc length along a dense sampling, inverted piecewise linearly.
    const std::size_t fine = kind == Kind::arc ? 512 : std::max<std::size_t>(512, 64 * control.size());
    const std::vector<V3> d = dense(fine);
    std::vector<double> s(d.size(), 0.0);
    for (std::size_t i = 1; i < d.size(); ++i) s[i] = s[i - 1] + (d[i] - d[i - 1]).norm();
    const double total = s.back();
    const std::size_t parts = std::max<std::size_t>(1, std::size_t(std::ceil(total / spacing)));
    std::vector<V3> out;
    out.reserve(parts + 1);
    out.push_back(source);
    std::size_t j = 1;
    for (std::size_t i = 1; i < parts; ++i) {
      const double target_length = total * double(i) / double(parts);
      while (j + 1 < s.size() && s[j] < target_length) ++j;
      const double span = s[j] - s[j - 1];
      const double f = span > 0 ? (target_length - s[j - 1]) / span : 0.0;
      out.push_back(point((double(j - 1) + f) / double(fine)));
    }
    out.push_back(target);
    return out;
  }

  // The parameter of the point of the curve closest to x: the nearest of a
  // dense sampling (about every half spacing of the curve's `known_length`,
  // computed when not given), refined by golden-section search around it.
  double closest_parameter(const V3& x, double spacing, double known_length = -1) const
  {
    if (kind == Kind::line) {
      const V3 d = target - source;
      const double l2 = d.squaredNorm();
      return l2 > 0 ? std::min(1.0, std::max(0.0, (x - source).dot(d) / l2)) : 0.0;
    }
    const double l = known_length >= 0 ? known_length : length();
    const std::size_t n = std::min<std::size_t>(2048, std::max<std::size_t>(32, std::size_t(l / (0.5 * spacing))));
    std::size_t best = 0;
    double best_d = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i <= n; ++i) {
      const double d = (point(double(i) / double(n)) - x).squaredNorm();
      if (d < best_d) {
        best_d = d;
        best = i;
      }
    }
    double a = double(best == 0 ? 0 : best - 1) / double(n), b = double(std::min(best + 1, n)) / double(n);
    const double g = 0.5 * (std::sqrt(5.0) - 1);
    double c = b - g * (b - a), e = a + g * (b - a);
    double fc = (point(c) - x).squaredNorm(), fe = (point(e) - x).squaredNorm();
    for (int it = 0; it < 40; ++it) {
      if (fc < fe) {
        b = e;
        e = c;
        fe = fc;
        c = b - g * (b - a);
        fc = (point(c) - x).squaredNorm();
      } else {
        a = c;
        c = e;
        fc = fe;
        e = a + g * (b - a);
        fe = (point(e) - x).squaredNorm();
      }
    }
    const double t = 0.5 * (a + b);
    return (point(t) - x).squaredNorm() <= best_d ? t : double(best) / double(n);
  }

  double distance(const V3& x, double spacing, double known_length = -1) const
  {
    return (point(closest_parameter(x, spacing, known_length)) - x).norm();
  }
};

} // namespace parametric
} // namespace internal
} // namespace Feature_curves
} // namespace CGAL

#endif // CGAL_FEATURE_CURVES_INTERNAL_PARAMETRIC_PRIMITIVE_H
