// The numerical part of fit_parametric_curves(): lines, circles and clamped
// cubic B-splines fitted by robust least squares to the vertices of a
// polyline, the corners along a polyline, and the junctions re-estimated from
// the fitted primitives.  Everything here works on Eigen vectors of doubles;
// the public header converts from and to the points of the kernel.
#ifndef CGAL_FEATURE_CURVES_INTERNAL_PARAMETRIC_FITTING_H
#define CGAL_FEATURE_CURVES_INTERNAL_PARAMETRIC_FITTING_H

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <map>
#include <vector>

namespace CGAL {
namespace Feature_curves {
namespace internal {
namespace parametric {

typedef Eigen::Vector3d V3;

constexpr double pi = 3.14159265358979323846;
constexpr std::size_t none = std::numeric_limits<std::size_t>::max();

struct Fitting_settings
{
  double spacing = 1;        // average spacing s
  double tolerance = 1;      // largest accepted robust distance, a length
  double corner_cosine = 0;  // cosine of the corner angle
  double window = 4;         // arc length on each side over which the turn is measured
  std::size_t maximum_control_points = 50;
  // The root mean square distance to the right model that the jitter of the
  // vertices explains (see noise_level); a simple type whose residuals exceed
  // it follows the shape of the curve no better than its jitter allows.
  double noise = std::numeric_limits<double>::infinity();
  // The deviation per coordinate of that jitter, free of the curvature (see
  // parabola_distances), for the test of lack of fit (explained_by_jitter).
  double jitter = 0;
};

// Outlier rejection (see robust_fit): a point is left out of the least
// squares when its residual exceeds `outlier_factor` times the median residual
// (and `outlier_floor` times the tolerance), and is an outlier when it exceeds
// that many median residuals and the tolerance; a fit is refused when more
// than `outlier_share` of the points are outliers, or a run of more than
// `outlier_run` consecutive ones, which is a part of the curve that the model
// does not follow rather than noise.
constexpr double outlier_factor = 3.0;
constexpr double outlier_floor = 0.25;
constexpr double outlier_share = 0.1;
constexpr std::size_t outlier_run = 3;
constexpr int robust_iterations = 4;

// ---------------------------------------------------------------------------
// Small helpers.

inline V3 any_orthogonal(const V3& n)
{
  const V3 a = std::abs(n.x()) < 0.9 ? V3(1, 0, 0) : V3(0, 1, 0);
  return n.cross(a).normalized();
}

// Angle in [0, 2 pi) from u to v, counterclockwise around the unit normal n.
inline double ccw_angle(const V3& u, const V3& v, const V3& n)
{
  double a = std::atan2(n.dot(u.cross(v)), u.dot(v));
  if (a < 0) a += 2 * pi;
  return a;
}

inline double median(std::vector<double> values)
{
  if (values.empty()) return 0;
  const std::size_t mid = values.size() / 2;
  std::nth_element(values.begin(), values.begin() + std::ptrdiff_t(mid), values.end());
  return values[mid];
}

// ---------------------------------------------------------------------------
// Clamped B-splines.

// The knot span [U[k], U[k+1]) holding t for a clamped knot vector of degree
// p and n control points: p <= k <= n - 1, the last span closed at 1.
inline std::size_t find_span(const std::vector<double>& U, int p, std::size_t n, double t)
{
  if (t >= U[n]) return n - 1;
  if (t <= U[std::size_t(p)]) return std::size_t(p);
  const auto it = std::upper_bound(U.begin() + p, U.begin() + std::ptrdiff_t(n) + 1, t);
  return std::size_t(it - U.begin()) - 1;
}

// The p + 1 basis functions of degree p that do not vanish on span k, N[j]
// being that of control point k - p + j, by the Cox-de Boor recursion.
inline void basis_functions(const std::vector<double>& U, int p, std::size_t k, double t, double* N)
{
  N[0] = 1.0;
  double next[8];
  for (int d = 1; d <= p; ++d) {
    // next[j] is N_{i,d} for i = k - d + j; N[j'] holds N_{k-d+1+j', d-1}.
    for (int j = 0; j <= d; ++j) {
      const std::size_t i = k - std::size_t(d) + std::size_t(j);
      double v = 0;
      if (j >= 1) {
        const double den = U[i + std::size_t(d)] - U[i];
        if (den > 0) v += (t - U[i]) / den * N[j - 1];
      }
      if (j < d) {
        const double den = U[i + std::size_t(d) + 1] - U[i + 1];
        if (den > 0) v += (U[i + std::size_t(d) + 1] - t) / den * N[j];
      }
      next[j] = v;
    }
    for (int j = 0; j <= d; ++j) N[j] = next[j];
  }
}

inline V3 evaluate_bspline(const std::vector<double>& U, int p, const std::vector<V3>& P, double t)
{
  if (p == 0 || P.size() == 1) return P[std::min(find_span(U, p, P.size(), t), P.size() - 1)];
  const std::size_t k = find_span(U, p, P.size(), t);
  double N[8];
  basis_functions(U, p, k, t, N);
  V3 c = V3::Zero();
  for (int j = 0; j <= p; ++j) c += N[j] * P[k - std::size_t(p) + std::size_t(j)];
  return c;
}

// The derivative of a B-spline of degree p >= 1 is a B-spline of degree p - 1
// on the knots without the first and the last, whose control points are
// p (P[i+1] - P[i]) / (U[i+p+1] - U[i+1]).
inline void derivative_bspline(const std::vector<double>& U, int p, const std::vector<V3>& P,
                               std::vector<double>& dU, std::vector<V3>& dP)
{
  dU.assign(U.begin() + 1, U.end() - 1);
  dP.clear();
  for (std::size_t i = 0; i + 1 < P.size(); ++i) {
    const double den = U[i + std::size_t(p) + 1] - U[i + 1];
    dP.push_back(den > 0 ? V3(double(p) * (P[i + 1] - P[i]) / den) : V3(V3::Zero()));
  }
}

// Clamped uniform knots of a cubic with m >= 4 control points on [0, 1].
inline std::vector<double> clamped_uniform_knots(std::size_t m)
{
  std::vector<double> U(4, 0.0);
  for (std::size_t j = 1; j + 3 < m; ++j) U.push_back(double(j) / double(m - 3));
  U.insert(U.end(), 4, 1.0);
  return U;
}

// ---------------------------------------------------------------------------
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

// ---------------------------------------------------------------------------
// Least-squares fits of one model to the points flagged in `inlier`; each
// fills `residuals` for all the points and returns false when the model is
// undefined (too few points, degenerate configuration).

inline std::size_t count(const std::vector<char>& flags)
{
  return std::size_t(std::count(flags.begin(), flags.end(), char(1)));
}

// Centroid and eigenvectors (ascending eigenvalues) of the flagged points.
inline bool principal_axes(const std::vector<V3>& p, const std::vector<char>& inlier, V3& centroid,
                           Eigen::Matrix3d& axes, Eigen::Vector3d& values)
{
  const std::size_t n = count(inlier);
  if (n < 2) return false;
  centroid = V3::Zero();
  for (std::size_t i = 0; i < p.size(); ++i)
    if (inlier[i]) centroid += p[i];
  centroid /= double(n);
  Eigen::Matrix3d C = Eigen::Matrix3d::Zero();
  for (std::size_t i = 0; i < p.size(); ++i)
    if (inlier[i]) C += (p[i] - centroid) * (p[i] - centroid).transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(C / double(n));
  if (solver.info() != Eigen::Success) return false;
  axes = solver.eigenvectors();
  values = solver.eigenvalues();
  return values(2) > 0;
}

struct Line_model
{
  static constexpr bool anchors_ends = false;
  V3 origin = V3::Zero(), direction = V3::UnitX();

  bool fit(const std::vector<V3>& p, const std::vector<char>& inlier, std::vector<double>& residuals)
  {
    Eigen::Matrix3d axes;
    Eigen::Vector3d values;
    if (!principal_axes(p, inlier, origin, axes, values)) return false;
    direction = axes.col(2).normalized();
    residuals.resize(p.size());
    for (std::size_t i = 0; i < p.size(); ++i) {
      const V3 d = p[i] - origin;
      residuals[i] = (d - d.dot(direction) * direction).norm();
    }
    return true;
  }

  V3 project(const V3& x) const { return origin + (x - origin).dot(direction) * direction; }
};

// Plane by principal component analysis, then the algebraic circle of Kasa
// in that plane (a linear least-squares problem), then Gauss-Newton steps on
// the geometric distances.  The residual of a point is its distance in space
// to the circle.
struct Circle_model
{
  static constexpr bool anchors_ends = false;
  V3 center = V3::Zero(), normal = V3::UnitZ();
  double radius = 0;

  bool fit(const std::vector<V3>& p, const std::vector<char>& inlier, std::vector<double>& residuals)
  {
    if (count(inlier) < 3) return false;
    V3 c;
    Eigen::Matrix3d axes;
    Eigen::Vector3d values;
    if (!principal_axes(p, inlier, c, axes, values) || !(values(1) > 1e-12 * values(2))) return false;
    const V3 e1 = axes.col(2), e2 = axes.col(1);
    normal = axes.col(0).normalized();
    std::vector<double> x, y;
    for (std::size_t i = 0; i < p.size(); ++i)
      if (inlier[i]) {
        x.push_back((p[i] - c).dot(e1));
        y.push_back((p[i] - c).dot(e2));
      }
    // Kasa: x^2 + y^2 + D x + E y + F = 0 in the least-squares sense.
    Eigen::Matrix3d M = Eigen::Matrix3d::Zero();
    Eigen::Vector3d b = Eigen::Vector3d::Zero();
    for (std::size_t i = 0; i < x.size(); ++i) {
      const Eigen::Vector3d row(x[i], y[i], 1.0);
      M += row * row.transpose();
      b -= row * (x[i] * x[i] + y[i] * y[i]);
    }
    const Eigen::FullPivLU<Eigen::Matrix3d> lu(M);
    if (!lu.isInvertible()) return false;
    const Eigen::Vector3d def = lu.solve(b);
    double cx = -0.5 * def(0), cy = -0.5 * def(1);
    const double r2 = cx * cx + cy * cy - def(2);
    if (!(r2 > 0) || !std::isfinite(r2)) return false;
    double r = std::sqrt(r2);
    // Gauss-Newton on d_i - r, d_i the distance of point i to (cx, cy).
    for (int it = 0; it < 10; ++it) {
      Eigen::Matrix3d JtJ = Eigen::Matrix3d::Zero();
      Eigen::Vector3d Jtr = Eigen::Vector3d::Zero();
      for (std::size_t i = 0; i < x.size(); ++i) {
        const double dx = x[i] - cx, dy = y[i] - cy, d = std::sqrt(dx * dx + dy * dy);
        if (!(d > 0)) continue;
        const Eigen::Vector3d J(-dx / d, -dy / d, -1.0);
        JtJ += J * J.transpose();
        Jtr += J * (d - r);
      }
      const Eigen::LDLT<Eigen::Matrix3d> ldlt(JtJ);
      if (ldlt.info() != Eigen::Success) break;
      const Eigen::Vector3d step = ldlt.solve(-Jtr);
      if (!step.allFinite()) break;
      cx += step(0);
      cy += step(1);
      r += step(2);
      if (step.norm() <= 1e-13 * r) break;
    }
    if (!(r > 0) || !std::isfinite(r)) return false;
    center = c + cx * e1 + cy * e2;
    radius = r;
    residuals.resize(p.size());
    for (std::size_t i = 0; i < p.size(); ++i) residuals[i] = distance(p[i]);
    return true;
  }

  double distance(const V3& x) const
  {
    const V3 d = x - center;
    const double h = d.dot(normal);
    const double rho = (d - h * normal).norm();
    return std::sqrt(h * h + (rho - radius) * (rho - radius));
  }

  // The point of the circle closest to x.
  V3 project(const V3& x) const
  {
    V3 d = x - center;
    d -= d.dot(normal) * normal;
    const V3 u = d.norm() > 0 ? V3(d.normalized()) : any_orthogonal(normal);
    return center + radius * u;
  }

  // Signed angle swept by the flagged points in order, counterclockwise
  // around `normal`; with `cyclic`, the closing step from the last to the
  // first is counted too (the winding number times 2 pi).
  double sweep(const std::vector<V3>& p, const std::vector<char>& inlier, bool cyclic) const
  {
    double total = 0;
    V3 previous = V3::Zero(), first = V3::Zero();
    bool started = false;
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (!inlier[i]) continue;
      const V3 r = p[i] - center;
      if (started) total += signed_angle(previous, r);
      else first = r;
      previous = r;
      started = true;
    }
    if (cyclic && started) total += signed_angle(previous, first);
    return total;
  }

  double signed_angle(const V3& a, const V3& b) const
  {
    return std::atan2(normal.dot(a.cross(b)), a.dot(b) - a.dot(normal) * b.dot(normal));
  }
};

// Least-squares clamped uniform cubic B-spline with m control points, the
// first and the last at the end points (which then keep the parameters 0 and
// 1), on chord-length parameters improved by projecting the points onto the
// curve (two rounds); a very small second-difference penalty keeps the system
// definite when a knot span holds no point.
struct Spline_model
{
  static constexpr bool anchors_ends = true;
  std::size_t m = 4;
  std::vector<double> knots;
  std::vector<V3> control;
  std::vector<double> parameters;

  bool solve(const std::vector<V3>& p, const std::vector<char>& inlier)
  {
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(Eigen::Index(m), Eigen::Index(m));
    Eigen::MatrixXd B = Eigen::MatrixXd::Zero(Eigen::Index(m), 3);
    double N[8];
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (!inlier[i]) continue;
      const std::size_t k = find_span(knots, 3, m, parameters[i]);
      basis_functions(knots, 3, k, parameters[i], N);
      for (int a = 0; a <= 3; ++a) {
        const Eigen::Index ia = Eigen::Index(k - 3 + std::size_t(a));
        for (int b = 0; b <= 3; ++b) A(ia, Eigen::Index(k - 3 + std::size_t(b))) += N[a] * N[b];
        B.row(ia) += N[a] * p[i].transpose();
      }
    }
    const double lambda = 1e-6 * (A.trace() / double(m));
    for (std::size_t j = 1; j + 1 < m; ++j) {
      const Eigen::Index idx[3] = {Eigen::Index(j - 1), Eigen::Index(j), Eigen::Index(j + 1)};
      const double w[3] = {1, -2, 1};
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) A(idx[a], idx[b]) += lambda * w[a] * w[b];
    }
    // The end control points are the end points; the inner ones are free.
    const Eigen::Index inner = Eigen::Index(m) - 2;
    Eigen::MatrixXd ends(2, 3);
    ends.row(0) = p.front().transpose();
    ends.row(1) = p.back().transpose();
    Eigen::MatrixXd coupling(inner, 2);
    coupling.col(0) = A.block(1, 0, inner, 1);
    coupling.col(1) = A.block(1, Eigen::Index(m) - 1, inner, 1);
    const Eigen::MatrixXd rhs = B.block(1, 0, inner, 3) - coupling * ends;
    const Eigen::LDLT<Eigen::MatrixXd> ldlt(A.block(1, 1, inner, inner));
    if (ldlt.info() != Eigen::Success) return false;
    const Eigen::MatrixXd X = ldlt.solve(rhs);
    if (!X.allFinite()) return false;
    control.resize(m);
    control.front() = p.front();
    control.back() = p.back();
    for (Eigen::Index j = 0; j < inner; ++j) control[std::size_t(j) + 1] = X.row(j).transpose();
    return true;
  }

  // Newton steps on (C(t) - p) . C'(t) = 0 for each point.
  void correct_parameters(const std::vector<V3>& p)
  {
    std::vector<double> dU, ddU;
    std::vector<V3> dP, ddP;
    derivative_bspline(knots, 3, control, dU, dP);
    derivative_bspline(dU, 2, dP, ddU, ddP);
    // The ends keep parameters 0 and 1, so that the curve ends at them.
    for (std::size_t i = 1; i + 1 < p.size(); ++i) {
      double t = parameters[i];
      for (int it = 0; it < 2; ++it) {
        const V3 c = evaluate_bspline(knots, 3, control, t) - p[i];
        const V3 d1 = evaluate_bspline(dU, 2, dP, t), d2 = evaluate_bspline(ddU, 1, ddP, t);
        const double f = c.dot(d1), df = d1.squaredNorm() + c.dot(d2);
        if (!(df > 0)) break;
        t = std::min(1.0, std::max(0.0, t - f / df));
      }
      parameters[i] = t;
    }
  }

  bool fit(const std::vector<V3>& p, const std::vector<char>& inlier, std::vector<double>& residuals)
  {
    if (count(inlier) < 4) return false;
    knots = clamped_uniform_knots(m);
    // Chord-length parameters over all the points (outliers keep their place).
    parameters.assign(p.size(), 0.0);
    for (std::size_t i = 1; i < p.size(); ++i) parameters[i] = parameters[i - 1] + (p[i] - p[i - 1]).norm();
    const double total = parameters.back();
    if (!(total > 0)) return false;
    for (double& t : parameters) t /= total;
    for (int round = 0; round < 3; ++round) {
      if (!solve(p, inlier)) return false;
      correct_parameters(p);
    }
    residuals.resize(p.size());
    for (std::size_t i = 0; i < p.size(); ++i)
      residuals[i] = (evaluate_bspline(knots, 3, control, parameters[i]) - p[i]).norm();
    return true;
  }
};

// ---------------------------------------------------------------------------
// Robust fitting: least squares, then the points beyond three times the
// median residual (and beyond a quarter of the tolerance) are left out and the
// model refitted, until the set of points used is stable.  Then the outliers
// are the points beyond three times the median residual and beyond the
// tolerance; the fit passes when every other point is within the tolerance
// and the outliers are few and isolated.  A model that anchors its ends on
// the end points (a spline) always uses them.  An end point that will be
// moved to a junction (`fixed_front`, `fixed_back`) is never an outlier: the
// segment is to reach it.
//
// But a junction of the input network is the detector's estimate, and it
// can lie off the creases that meet there (on a clean ABC cloud, 12 of the
// 22 junctions of 00007043 lie 1.5-2.5 s off the corners, while the
// polylines' second vertices lie within 0.6 s of the creases).  At the end
// of a line or an arc such a vertex has the longest lever: it tilts the fit
// until the fit passes near it, and so hides from the test that would
// leave it out (on the T-sphere at 0.3% noise, a junction vertex 5.4 s off
// the meridian, that the meridian's arc passed within 1 s of, dragging the
// arc 2.5-4 s off over 10 s).  So an end of a line or an arc flagged in
// `open_front`, `open_back` starts out of the least squares, on five points
// or more, and comes back only when the fit without it passes within the
// same threshold of it as any other point.

struct Robust_fit
{
  bool defined = false;     // the model could be fitted
  bool accepted = false;    // and it passes the tolerance
  double error = std::numeric_limits<double>::infinity(); // largest residual of an inlier
  double rms = std::numeric_limits<double>::infinity();   // root mean square residual of the inliers
  double squares = std::numeric_limits<double>::infinity(); // sum of their squares
  std::vector<char> inlier;
  std::size_t outliers = 0;
};

template <class Model>
Robust_fit robust_fit(Model& model, const std::vector<V3>& p, double tolerance, bool cyclic, bool fixed_front = false,
                      bool fixed_back = false, bool open_front = false, bool open_back = false)
{
  Robust_fit result;
  const std::size_t n = p.size();
  std::vector<char> used(n, 1), next(n, 1);
  if (!Model::anchors_ends && n >= 5) {
    used.front() = !open_front;
    used.back() = !open_back;
  }
  std::vector<double> residuals;
  for (int it = 0; it < robust_iterations; ++it) {
    if (!model.fit(p, used, residuals)) return result;
    const double threshold = std::max(outlier_factor * median(residuals), outlier_floor * tolerance);
    for (std::size_t i = 0; i < n; ++i) next[i] = residuals[i] <= threshold ? 1 : 0;
    if (Model::anchors_ends) next.front() = next.back() = 1;
    if (next == used || count(next) < 2) break;
    if (it + 1 < robust_iterations) used = next;
  }
  result.defined = true;
  const double limit = std::max(outlier_factor * median(residuals), tolerance);
  result.inlier.assign(n, 1);
  result.error = 0;
  result.squares = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const bool fixed = (i == 0 && fixed_front) || (i + 1 == n && fixed_back);
    if (residuals[i] > limit && !fixed) {
      result.inlier[i] = 0;
    } else {
      result.error = std::max(result.error, residuals[i]);
      result.squares += residuals[i] * residuals[i];
    }
  }
  result.outliers = n - count(result.inlier);
  result.rms = std::sqrt(result.squares / double(std::max<std::size_t>(1, n - result.outliers)));
  // The longest run of consecutive outliers (cyclically on a closed loop).
  std::size_t run = 0, longest = 0;
  for (std::size_t i = 0; i < (cyclic ? 2 * n : n); ++i) {
    run = result.inlier[i % n] ? 0 : run + 1;
    longest = std::max(longest, std::min(run, n));
  }
  result.accepted = result.error <= tolerance &&
                    double(result.outliers) <= outlier_share * double(n) && longest <= outlier_run;
  return result;
}

// ---------------------------------------------------------------------------
// Fitting one piece of a polyline: a line, else an arc (a full circle for a
// closed loop), else a spline (its control points chosen by Mallows' Cp).

struct Piece
{
  std::vector<V3> points;
  bool fixed_source = false, fixed_target = false; // ends that will move to a junction
  bool open_source = false, open_target = false;   // ends at a junction of the input (see robust_fit)
  std::size_t polyline = 0;
  std::size_t source_junction = none, target_junction = none;
};

// robust_fit of a line or a circle to a piece, with its ends as they are flagged.
template <class Model>
Robust_fit robust_fit(Model& model, const Piece& piece, double tolerance, bool cyclic)
{
  return robust_fit(model, piece.points, tolerance, cyclic, piece.fixed_source, piece.fixed_target,
                    piece.open_source, piece.open_target);
}

struct Fitted_segment
{
  Primitive primitive;
  std::size_t polyline = 0;
  std::size_t source_junction = none, target_junction = none;
  std::vector<V3> points;  // the vertices of the piece
  std::vector<char> inlier;
  std::size_t outliers = 0;
  double error = 0;        // largest distance of an inlier to the primitive
  double rms = 0;          // root mean square distance of the inliers to the fitted model
  bool accepted = false;   // within the tolerance when fitted
};

// The largest distance from the curve (sampled every half spacing) to the
// polyline through the points: the other half of the two-sided distance, for
// a spline may stray where it is fitted to no point.
inline double distance_to_polyline(const Primitive& c, const std::vector<V3>& p, double spacing)
{
  const std::size_t n =
    std::min<std::size_t>(4096, std::max<std::size_t>(16, std::size_t(std::ceil(c.length() / (0.5 * spacing)))));
  double worst = 0;
  for (const V3& x : c.dense(n)) {
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i + 1 < p.size(); ++i) {
      const V3 d = p[i + 1] - p[i];
      const double l2 = d.squaredNorm();
      const double t = l2 > 0 ? std::min(1.0, std::max(0.0, (x - p[i]).dot(d) / l2)) : 0.0;
      best = std::min(best, (p[i] + t * d - x).squaredNorm());
    }
    worst = std::max(worst, best);
  }
  return std::sqrt(worst);
}

// The two-sided distance between a primitive and the polyline of the points
// (closed: the last point joined to the first): the largest of the distances
// from an inlier to the primitive and from the primitive to the polyline.
inline double two_sided_error(const Primitive& c, const std::vector<V3>& p, const std::vector<char>& inlier,
                              bool closed, double spacing)
{
  std::vector<V3> polyline = p;
  if (closed) polyline.push_back(p.front());
  double error = polyline.size() > 1 ? distance_to_polyline(c, polyline, spacing) : 0.0;
  const double length = c.length();
  for (std::size_t i = 0; i < p.size(); ++i)
    if (inlier[i]) error = std::max(error, c.distance(p[i], spacing, length));
  return error;
}

// A test of lack of fit: a model whose distances have a root mean square
// above `lack_of_fit_floor` tolerances must also leave no more than the
// jitter of the vertices explains, its sum of squared distances at most
// sigma^2 times the upper 0.1% point of chi-square with 2 n - p degrees of
// freedom (two components across the curve for each of n vertices, p the
// parameters of the model; the quantile of Wilson and Hilferty).  A curve
// that a simple type follows within the tolerance, but far beyond the
// jitter, is of another type (fandisk's free-form creases as arcs at 0.3%
// noise, 2.8 s off the truth where their vertices were within 1 s).  Below
// the floor every fit within the tolerance passes: the vertices of a clean
// polyline err together along it, so their differences see less than the
// models leave (the lines of the clean cube leave 1.2 to 2.3 times the root
// mean square that the jitter of the chord estimate gives).
constexpr double lack_of_fit_floor = 0.375;
constexpr double lack_of_fit_z = 3.09; // the upper 0.1% point of the normal law

inline bool explained_by_jitter(double rms, double squares, std::size_t inliers, double parameters,
                                const Fitting_settings& s)
{
  if (!(rms > lack_of_fit_floor * s.tolerance)) return true;
  const double m = 2 * double(inliers) - parameters;
  if (!(m >= 1)) return true;
  const double a = 2 / (9 * m), quantile = m * std::pow(1 - a + lack_of_fit_z * std::sqrt(a), 3);
  return squares <= s.jitter * s.jitter * quantile;
}

inline bool explained_by_jitter(const Robust_fit& r, double parameters, const Fitting_settings& s)
{
  return explained_by_jitter(r.rms, r.squares, count(r.inlier), parameters, s);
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
  out.primitive = c;
  out.inlier = r.inlier;
  out.outliers = r.outliers;
  out.error = error;
  out.rms = r.rms;
  out.accepted = true;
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
  out.primitive = a;
  out.inlier = r.inlier;
  out.outliers = r.outliers;
  out.error = error;
  out.rms = r.rms;
  out.accepted = true;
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
// free-form crease by up to the tolerance (a spline of fandisk at 0.6% noise
// lay 0.6-3.8 s from the truth, its vertices 1.2-2.15 s).  The splines with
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
  out.primitive = c.curve;
  out.inlier = c.fit.inlier;
  out.outliers = c.fit.outliers;
  out.error = c.fit.error;
  out.rms = c.fit.rms;
  out.accepted = c.fit.accepted;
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
constexpr double arc_significance = 0.01;
constexpr double least_sagitta = 0.5; // in tolerances

// An F-test of the arc against the line on the same vertices: the distances
// have two components across the curve, a line has 4 parameters and a
// circle 6 (center, normal, radius), so with n vertices F = ((RSS_line -
// RSS_arc) / 2) / (RSS_arc / m), m = 2 n - 6, follows F(2, m) when the
// vertices lie on a line, whose upper tail is exactly (1 + 2 f / m)^(-m / 2).
inline bool arc_is_significant(const Fitted_segment& line, const Fitted_segment& arc)
{
  const double n = double(std::min(count(line.inlier), count(arc.inlier)));
  const double m = 2 * n - 6;
  if (!(m >= 1)) return false;
  const double rss_line = line.rms * line.rms * n, rss_arc = arc.rms * arc.rms * n;
  if (!(rss_arc > 0)) return rss_line > 0;
  const double f = 0.5 * (rss_line - rss_arc) / (rss_arc / m);
  const double critical = 0.5 * m * (std::pow(arc_significance, -2.0 / m) - 1);
  return f > critical;
}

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

// The jitter of the vertices of a polyline and its level of noise: with the
// jitter independent, Gaussian of deviation sigma per coordinate, the
// distance of a vertex to the chord of its two neighbours is Rayleigh
// distributed (two coordinates across the chord, each of variance 1.5
// sigma^2), of median 1.442 sigma, while the curvature adds only h^2 / (2 R)
// for edges h and a radius R.  Sigma (Polyline_jitter::chord) is the median
// of those distances over 1.442, and the distances to the right model then have a root
// mean square of sqrt(2) sigma: the level (noise_level) is `noise_factor`
// times that, and at least an eighth of the tolerance (exact vertices have no
// jitter, but the curves that they sample are not exactly of one type
// either).
constexpr double noise_factor = 2.0;

// The distance of each vertex to the chord of its two neighbours.
inline std::vector<double> chord_distances(const std::vector<V3>& p, bool cyclic)
{
  const std::size_t n = p.size();
  std::vector<double> d;
  for (std::size_t i = cyclic ? 0 : 1; i < (cyclic ? n : n - 1) && n >= 3; ++i) {
    const V3& a = p[(i + n - 1) % n];
    const V3& b = p[(i + 1) % n];
    const V3 chord = b - a;
    const double l2 = chord.squaredNorm();
    if (!(l2 > 0)) continue;
    const V3 r = p[i] - a;
    d.push_back((r - r.dot(chord) / l2 * chord).norm());
  }
  return d;
}

// The two estimates of sigma from the distances to the chords and to the
// parabolas (below); with fewer than three of the latter, the chord estimate
// stands in for the one free of the curvature.
struct Polyline_jitter
{
  double chord = 0;
  double parabola = 0;
};

inline Polyline_jitter jitter_from(const std::vector<double>& chord, const std::vector<double>& parabola)
{
  Polyline_jitter j;
  j.chord = chord.size() >= 3 ? median(chord) / 1.442 : 0.0;
  j.parabola = parabola.size() >= 3 ? median(parabola) / 1.642 : j.chord;
  return j;
}

inline double noise_level(double sigma, const Fitting_settings& s)
{
  return std::max(noise_factor * std::sqrt(2.0) * sigma, 0.125 * s.tolerance);
}

// The settings of one polyline: the network's, with the noise level and the
// jitter of that polyline (see fitting_jitter).
inline Fitting_settings polyline_settings(const Fitting_settings& network, const Polyline_jitter& jitter)
{
  Fitting_settings s = network;
  s.noise = noise_level(jitter.chord, network);
  s.jitter = jitter.parabola;
  return s;
}

// The jitter again, from the distance of each vertex to the parabola fitted
// (least squares, chord-length parameters) through its two neighbours on
// either side, across the parabola's tangent: free of the curvature term,
// which sparse vertices make large (edges of 10 s on a radius of 50 s add
// 1 s), so that the test of lack of fit does not take the bend of a curve for
// jitter.  With evenly spaced vertices the prediction at the vertex is
// 2/3 (p[i-1] + p[i+1]) - 1/6 (p[i-2] + p[i+2]), its error of variance
// 35/18 sigma^2 per coordinate, and the distance has a median of 1.642 sigma.
// Fewer than 7 vertices give no distance, and the chord estimate stands in.
inline std::vector<double> parabola_distances(const std::vector<V3>& p, bool cyclic)
{
  const std::size_t n = p.size();
  std::vector<double> d;
  if (n < 7) return d;
  for (std::size_t i = cyclic ? 0 : 2; i < (cyclic ? n : n - 2); ++i) {
    const V3* q[4] = {&p[(i + n - 2) % n], &p[(i + n - 1) % n], &p[(i + 1) % n], &p[(i + 2) % n]};
    const double before = -(p[i] - *q[1]).norm(), after = (*q[2] - p[i]).norm();
    const double t[4] = {before - (*q[1] - *q[0]).norm(), before, after, after + (*q[3] - *q[2]).norm()};
    Eigen::Matrix3d A = Eigen::Matrix3d::Zero(), B = Eigen::Matrix3d::Zero();
    for (int k = 0; k < 4; ++k) {
      const Eigen::Vector3d phi(1, t[k], t[k] * t[k]);
      A += phi * phi.transpose();
      B += phi * q[k]->transpose();
    }
    // Rows of C: the parabola's point at the vertex, its tangent, half its second derivative.
    const Eigen::Matrix3d C = A.ldlt().solve(B);
    const V3 at = C.row(0).transpose(), tangent = C.row(1).transpose();
    if (!C.allFinite() || !(tangent.norm() > 0)) continue;
    const V3 u = tangent.normalized(), r = p[i] - at;
    d.push_back((r - r.dot(u) * u).norm());
  }
  return d;
}

// The two estimates of one polyline alone.
inline Polyline_jitter polyline_jitter(const std::vector<V3>& p, bool cyclic)
{
  return jitter_from(chord_distances(p, cyclic), parabola_distances(p, cyclic));
}

// The jitter each polyline of a network is fitted with.  A median of a few
// distances says little (a short polyline of sparse vertices that turns at a
// junction took its bend for noise, and its spline got too few control
// points), so a polyline of fewer than `own_jitter_vertices` vertices takes
// the estimates of the whole network, from the distances at the vertices of
// all its polylines: the noise of the cloud, which they share.  Longer
// polylines keep their own, for the noise of the detected curves varies
// along a shape (the graded cylinder's).  A closed polyline (`cyclic`) comes
// without its last vertex, which repeats the first.
constexpr std::size_t own_jitter_vertices = 20;

inline std::vector<Polyline_jitter> fitting_jitter(const std::vector<std::vector<V3>>& polylines,
                                                   const std::vector<char>& cyclic)
{
  std::vector<Polyline_jitter> jitter;
  std::vector<double> chord, parabola;
  for (std::size_t k = 0; k < polylines.size(); ++k) {
    const std::vector<double> c = chord_distances(polylines[k], cyclic[k]);
    const std::vector<double> q = parabola_distances(polylines[k], cyclic[k]);
    jitter.push_back(jitter_from(c, q));
    chord.insert(chord.end(), c.begin(), c.end());
    parabola.insert(parabola.end(), q.begin(), q.end());
  }
  const Polyline_jitter shared = jitter_from(chord, parabola);
  for (std::size_t k = 0; k < polylines.size(); ++k)
    if (polylines[k].size() < own_jitter_vertices) jitter[k] = shared;
  return jitter;
}

// ---------------------------------------------------------------------------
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

// ---------------------------------------------------------------------------
// Corners along a polyline: vertices where the direction of the chord over
// the window before the vertex and that over the window after it differ by
// more than the corner angle, the largest turns first, at least a window
// apart.  On a closed loop (`cyclic`, the last vertex not repeated) the
// windows wrap around.  On an open polyline a vertex nearer than a window to
// an end is a corner too when the leg to that end has `end_leg_edges` edges
// and `end_leg_share` of a window at least (the chord to the end vertex is
// then that side's direction): the detector's polylines often turn into a
// junction a few sparse vertices before their end (on fandisk at 0.3% noise,
// a right angle 12 s from the end with 5 s edges, which a spline then
// rounded 3 s off the crease).
constexpr std::size_t end_leg_edges = 2;
constexpr double end_leg_share = 0.3;

inline std::vector<std::size_t> find_turns(const std::vector<V3>& p, bool cyclic, const Fitting_settings& s)
{
  const std::size_t n = p.size();
  std::vector<std::size_t> corners;
  if (n < 3) return corners;
  std::vector<double> L(n + 1, 0.0); // arc length of vertex i; L[n] closes the loop
  std::vector<double> edges;
  for (std::size_t i = 1; i <= n; ++i) {
    if (i == n && !cyclic) break;
    const double e = (p[i % n] - p[i - 1]).norm();
    L[i] = L[i - 1] + e;
    edges.push_back(e);
  }
  const double total = cyclic ? L[n] : L[n - 1];
  const double w = std::max(s.window, 3 * median(edges));
  if (!(total > (cyclic ? 3 : 2) * w)) return corners;

  // The point at arc length x (wrapped on a loop, clamped to the ends otherwise).
  auto at = [&](double x) -> V3 {
    x = cyclic ? std::fmod(std::fmod(x, total) + total, total) : std::min(total, std::max(0.0, x));
    const std::size_t last = cyclic ? n : n - 1;
    std::size_t j = std::size_t(std::upper_bound(L.begin(), L.begin() + std::ptrdiff_t(last) + 1, x) - L.begin());
    j = std::min(std::max<std::size_t>(j, 1), last);
    const double span = L[j] - L[j - 1];
    const double f = span > 0 ? (x - L[j - 1]) / span : 0.0;
    return p[(j - 1) % n] + f * (p[j % n] - p[(j - 1) % n]);
  };

  std::vector<std::pair<double, std::size_t>> candidates; // (cosine, vertex)
  for (std::size_t i = cyclic ? 0 : 1; i + (cyclic ? 0 : 1) < n; ++i) {
    if (!cyclic) {
      auto short_leg = [&](double length, std::size_t edges) {
        return length < w && !(length >= end_leg_share * w && edges >= end_leg_edges);
      };
      if (short_leg(L[i], i) || short_leg(total - L[i], n - 1 - i)) continue;
    }
    const V3 before = p[i] - at(L[i] - w), after = at(L[i] + w) - p[i];
    if (!(before.norm() > 0 && after.norm() > 0)) continue;
    const double c = before.normalized().dot(after.normalized());
    if (c < s.corner_cosine) candidates.emplace_back(c, i);
  }
  std::sort(candidates.begin(), candidates.end());
  auto separation = [&](std::size_t a, std::size_t b) {
    const double d = std::abs(L[a] - L[b]);
    return cyclic ? std::min(d, total - d) : d;
  };
  for (const auto& candidate : candidates) {
    bool isolated = true;
    for (std::size_t c : corners) isolated = isolated && separation(c, candidate.second) >= w;
    if (isolated) corners.push_back(candidate.second);
  }
  std::sort(corners.begin(), corners.end());
  return corners;
}

// The corners of `find_turns`, found on the polyline without its stray
// vertices: runs of one to three vertices that make a detour longer than twice
// the chord that skips them plus twice the tolerance (a spike of noise, which
// would turn the chords sharply and stretch the arc length).
inline std::vector<std::size_t> find_corners(const std::vector<V3>& p, bool cyclic, const Fitting_settings& s)
{
  const std::size_t n = p.size();
  std::vector<char> stray(n, 0);
  for (std::size_t i = cyclic ? 0 : 1; i < (cyclic ? n : n - 1) && n >= 5; ++i)
    for (std::size_t k = 1; k <= 3; ++k) {
      if (!cyclic && i + k > n - 1) break;
      const V3& a = p[(i + n - 1) % n];
      const V3& b = p[(i + k) % n];
      double path = (p[i] - a).norm() + (b - p[(i + k - 1) % n]).norm();
      for (std::size_t j = i; j + 1 < i + k; ++j) path += (p[(j + 1) % n] - p[j % n]).norm();
      if (path > 2 * (b - a).norm() + 2 * s.tolerance) {
        for (std::size_t j = i; j < i + k; ++j) stray[j % n] = 1;
        break;
      }
    }
  std::vector<V3> kept;
  std::vector<std::size_t> index;
  for (std::size_t i = 0; i < n; ++i)
    if (!stray[i]) {
      kept.push_back(p[i]);
      index.push_back(i);
    }
  std::vector<std::size_t> corners;
  if (kept.size() < 3) return corners;
  for (std::size_t c : find_turns(kept, cyclic, s)) corners.push_back(index[c]);
  return corners;
}

// ---------------------------------------------------------------------------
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
// it lies: on a noisy ABC cloud (00007043) a line 100 s long slid 2 s off
// its crease to meet its junctions.  And a line fitted to a bowed crease
// passes through the middle of its bow, within the floor of the test of lack
// of fit, but once its ends are at the junctions it is the chord of the bow,
// off the middle vertices by the whole sagitta (fandisk at 0.6% noise: a
// line 100 s long 1.2-2.8 s off six vertices that were within 1 s of the
// crease).  So the moved segment must still pass the test of lack of fit of
// the fitted ones (explained_by_jitter, with the jitter of its polyline), and
// its root mean square distance must not grow more than `moved_end_growth`
// times beyond `moved_end_floor` tolerances; otherwise the segment becomes
// the spline through the new ends nearest to its vertices (its control
// points chosen as in fit_spline_piece), when that spline is nearer to them.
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

// ---------------------------------------------------------------------------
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

// ---------------------------------------------------------------------------
// The whole network.

struct Fitted_network
{
  std::vector<Fitted_segment> segments;
  std::vector<V3> junctions;
  std::vector<char> tangent; // per junction: a split where the curvature changes
};

inline std::array<double, 3> key(const V3& p) { return {p.x(), p.y(), p.z()}; }

// Fits the polylines (each with at least two distinct vertices, consecutive
// duplicates allowed).  Polyline ends that are the identical point become one
// junction, and so do the corners where a polyline is split; the junctions
// are then re-estimated from the fitted segments and every segment's ends
// moved onto them, so that the segments of one junction share its point.
inline Fitted_network fit_network(const std::vector<std::vector<V3>>& input, const Fitting_settings& settings)
{
  Fitted_network result;
  std::vector<std::vector<V3>> polylines;
  for (const std::vector<V3>& raw : input) {
    std::vector<V3> p;
    for (const V3& v : raw)
      if (p.empty() || !(v == p.back())) p.push_back(v);
    polylines.push_back(std::move(p));
  }
  auto closed = [](const std::vector<V3>& p) { return p.size() >= 3 && p.front() == p.back(); };

  // Ends of polylines: a point is a junction when two ends are at it (a
  // closed loop's two ends count once).
  std::map<std::array<double, 3>, std::size_t> ends;
  for (const std::vector<V3>& p : polylines) {
    ++ends[key(p.front())];
    if (!closed(p)) ++ends[key(p.back())];
  }
  std::map<std::array<double, 3>, std::size_t> junction_id;
  auto junction_at = [&](const V3& p) -> std::size_t {
    const auto e = ends.find(key(p));
    if (e == ends.end() || e->second < 2) return none;
    const auto found = junction_id.find(key(p));
    if (found != junction_id.end()) return found->second;
    junction_id.emplace(key(p), result.junctions.size());
    result.junctions.push_back(p);
    result.tangent.push_back(0);
    return result.junctions.size() - 1;
  };
  for (const std::vector<V3>& p : polylines) {
    junction_at(p.front());
    junction_at(p.back());
  }
  auto new_junction = [&](const V3& p, bool tangent) {
    result.junctions.push_back(p);
    result.tangent.resize(result.junctions.size(), 0);
    result.tangent.back() = tangent;
    return result.junctions.size() - 1;
  };

  std::vector<Polyline_jitter> jitter;
  {
    std::vector<std::vector<V3>> vertices; // a closed loop's last vertex not repeated
    std::vector<char> cyclic;
    for (const std::vector<V3>& p : polylines) {
      vertices.push_back(closed(p) ? std::vector<V3>(p.begin(), p.end() - 1) : p);
      cyclic.push_back(closed(p));
    }
    jitter = fitting_jitter(vertices, cyclic);
  }

  for (std::size_t k = 0; k < polylines.size(); ++k) {
    const std::vector<V3>& p = polylines[k];
    const Fitting_settings s = polyline_settings(settings, jitter[k]);
    std::vector<char> smooth;
    if (!closed(p)) {
      // A polyline that is one line or one arc has no corner worth the name.
      Piece whole;
      whole.points = p;
      whole.fixed_source = junction_at(p.front()) != none;
      whole.fixed_target = junction_at(p.back()) != none;
      Fitted_segment simple;
      std::vector<std::size_t> breaks;
      if (!fit_line_piece(whole, s, simple) && !fit_arc_piece(whole, false, s, simple))
        breaks = find_corners(p, false, s);
      std::vector<char> corner(breaks.size(), 1), fixed(breaks.size(), 1);
      breaks.insert(breaks.begin(), 0);
      breaks.push_back(p.size() - 1);
      corner.insert(corner.begin(), 0);
      corner.push_back(0);
      fixed.insert(fixed.begin(), junction_at(p.front()) != none);
      fixed.push_back(junction_at(p.back()) != none);
      std::vector<Fitted_segment> fitted = fit_between_breaks(p, false, breaks, corner, fixed, smooth, k, s);
      std::vector<std::size_t> ids(breaks.size());
      ids.front() = junction_at(p.front());
      ids.back() = junction_at(p.back());
      for (std::size_t b = 1; b + 1 < breaks.size(); ++b) ids[b] = new_junction(p[breaks[b]], smooth[b]);
      for (std::size_t b = 0; b < fitted.size(); ++b) {
        fitted[b].source_junction = ids[b];
        fitted[b].target_junction = ids[b + 1];
        result.segments.push_back(std::move(fitted[b]));
      }
      continue;
    }
    // A closed loop: a full circle when it is one and nothing else ends on it.
    const std::vector<V3> loop(p.begin(), p.end() - 1);
    const std::size_t front_junction = junction_at(p.front());
    if (front_junction == none) {
      Fitted_segment circle;
      circle.polyline = k;
      circle.points = loop;
      Piece piece;
      piece.points = loop;
      if (fit_arc_piece(piece, true, s, circle)) {
        result.segments.push_back(std::move(circle));
        continue;
      }
    }
    // Otherwise it opens at its corners, at its first vertex if other curves
    // end there, and at two vertices at least (the second the farthest from
    // the first).
    std::vector<std::size_t> breaks = find_corners(loop, true, s);
    std::vector<char> corner(breaks.size(), 1);
    if (front_junction != none && std::find(breaks.begin(), breaks.end(), 0) == breaks.end()) {
      breaks.insert(breaks.begin(), 0);
      corner.insert(corner.begin(), 0);
    }
    if (breaks.empty()) {
      breaks.push_back(0);
      corner.push_back(0);
    }
    if (breaks.size() == 1) {
      std::size_t far = breaks[0];
      for (std::size_t i = 0; i < loop.size(); ++i)
        if ((loop[i] - loop[breaks[0]]).norm() > (loop[far] - loop[breaks[0]]).norm()) far = i;
      const bool after = far > breaks[0];
      breaks.insert(after ? breaks.end() : breaks.begin(), far);
      corner.insert(after ? corner.end() : corner.begin(), 0);
    }
    std::vector<char> fixed(breaks.size(), 1);
    std::vector<Fitted_segment> fitted = fit_between_breaks(loop, true, breaks, corner, fixed, smooth, k, s);
    std::vector<std::size_t> ids;
    for (std::size_t b = 0; b < breaks.size(); ++b)
      ids.push_back(breaks[b] == 0 && front_junction != none ? front_junction : new_junction(loop[breaks[b]], smooth[b]));
    for (std::size_t b = 0; b < fitted.size(); ++b) {
      fitted[b].source_junction = ids[b];
      fitted[b].target_junction = ids[(b + 1) % breaks.size()];
      result.segments.push_back(std::move(fitted[b]));
    }
  }

  // Junctions re-estimated from the fitted primitives.
  std::vector<std::vector<const Fitted_segment*>> incident(result.junctions.size());
  for (const Fitted_segment& f : result.segments) {
    if (f.source_junction != none) incident[f.source_junction].push_back(&f);
    if (f.target_junction != none) incident[f.target_junction].push_back(&f);
  }
  std::vector<V3> moved(result.junctions.size());
  for (std::size_t j = 0; j < result.junctions.size(); ++j) {
    moved[j] = incident[j].empty() ? result.junctions[j] : meeting_point(incident[j], result.junctions[j], settings);
    V3 x;
    if (result.tangent[j] && incident[j].size() == 2 &&
        tangent_point(incident[j][0]->primitive, incident[j][1]->primitive, result.junctions[j], x) &&
        (x - result.junctions[j]).norm() <= tangent_reach * settings.tolerance)
      moved[j] = x;
  }
  result.junctions = moved;
  for (Fitted_segment& f : result.segments) {
    const V3 source = f.source_junction != none ? result.junctions[f.source_junction] : f.primitive.source;
    const V3 target = f.target_junction != none ? result.junctions[f.target_junction] : f.primitive.target;
    move_ends(f, source, target, polyline_settings(settings, jitter[f.polyline]));
    // The error of the final segment, both ways: from the vertices (outliers
    // excepted) to it, and from it to the polyline of the vertices.
    const bool full_circle = f.primitive.kind == Kind::arc && f.primitive.source == f.primitive.target;
    f.error = two_sided_error(f.primitive, f.points, f.inlier, full_circle, settings.spacing);
  }
  return result;
}

} // namespace parametric
} // namespace internal
} // namespace Feature_curves
} // namespace CGAL

#endif // CGAL_FEATURE_CURVES_INTERNAL_PARAMETRIC_FITTING_H
