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

struct Robust_fit
{
  bool defined = false;     // the model could be fitted
  bool accepted = false;    // and it passes the tolerance
  double error = std::numeric_limits<double>::infinity(); // largest residual of an inlier
  std::vector<char> inlier;
  std::size_t outliers = 0;
};

template <class Model>
Robust_fit robust_fit(Model& model, const std::vector<V3>& p, double tolerance, bool cyclic, bool fixed_front = false,
                      bool fixed_back = false)
{
  Robust_fit result;
  const std::size_t n = p.size();
  std::vector<char> used(n, 1), next(n, 1);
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
  for (std::size_t i = 0; i < n; ++i) {
    const bool fixed = (i == 0 && fixed_front) || (i + 1 == n && fixed_back);
    if (residuals[i] > limit && !fixed) result.inlier[i] = 0;
    else result.error = std::max(result.error, residuals[i]);
  }
  result.outliers = n - count(result.inlier);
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
// closed loop), else a spline with as few control points as the tolerance
// allows.

struct Piece
{
  std::vector<V3> points;
  bool fixed_source = false, fixed_target = false; // ends that will move to a junction
  std::size_t polyline = 0;
  std::size_t source_junction = none, target_junction = none;
};

struct Fitted_segment
{
  Primitive primitive;
  std::size_t polyline = 0;
  std::size_t source_junction = none, target_junction = none;
  std::vector<V3> points;  // the vertices of the piece
  std::vector<char> inlier;
  std::size_t outliers = 0;
  double error = 0;        // largest distance of an inlier to the primitive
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

inline bool fit_line_piece(const Piece& piece, const Fitting_settings& s, Fitted_segment& out)
{
  const std::vector<V3>& p = piece.points;
  Line_model line;
  Robust_fit r = robust_fit(line, p, s.tolerance, false, piece.fixed_source, piece.fixed_target);
  if (!r.accepted) return false;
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
  out.accepted = true;
  return true;
}

inline bool fit_arc_piece(const Piece& piece, bool closed, const Fitting_settings& s, Fitted_segment& out)
{
  const std::vector<V3>& p = piece.points;
  Circle_model circle;
  Robust_fit r = robust_fit(circle, p, s.tolerance, closed, piece.fixed_source, piece.fixed_target);
  if (!r.accepted) return false;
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
  out.accepted = true;
  return true;
}

inline void fit_spline_piece(const std::vector<V3>& p, const Fitting_settings& s, Fitted_segment& out)
{
  const std::size_t cap = std::max<std::size_t>(4, std::min(s.maximum_control_points, p.size() / 2));
  bool have = false;
  for (std::size_t m = 4; m <= cap; m += std::max<std::size_t>(1, m / 5)) {
    Spline_model spline;
    spline.m = m;
    Robust_fit r = robust_fit(spline, p, s.tolerance, false);
    if (!r.defined) continue;
    {
      Primitive c;
      c.kind = Kind::spline;
      c.control = spline.control;
      c.knots = spline.knots;
      c.source = c.control.front();
      c.target = c.control.back();
      const double back = distance_to_polyline(c, p, s.spacing);
      r.accepted = r.accepted && back <= s.tolerance;
      r.error = std::max(r.error, back);
    }
    if (!have || r.accepted || r.error < out.error) {
      Primitive& c = out.primitive;
      c = Primitive();
      c.kind = Kind::spline;
      c.control = spline.control;
      c.knots = spline.knots;
      c.source = c.control.front();
      c.target = c.control.back();
      out.inlier = r.inlier;
      out.outliers = r.outliers;
      out.error = r.error;
      out.accepted = r.accepted;
      have = true;
    }
    if (r.accepted) return;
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

inline Fitted_segment fit_piece(const Piece& piece, const Fitting_settings& s)
{
  Fitted_segment out;
  out.polyline = piece.polyline;
  out.source_junction = piece.source_junction;
  out.target_junction = piece.target_junction;
  out.points = piece.points;
  if (!fit_line_piece(piece, s, out) && !fit_arc_piece(piece, false, s, out))
    fit_spline_piece(piece.points, s, out);
  return out;
}

// ---------------------------------------------------------------------------
// Corners along a polyline: vertices where the direction of the chord over
// the window before the vertex and that over the window after it differ by
// more than the corner angle, the largest turns first, at least a window
// apart.  On a closed loop (`cyclic`, the last vertex not repeated) the
// windows wrap around.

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

  // The point at arc length x (wrapped on a loop).
  auto at = [&](double x) -> V3 {
    if (cyclic) x = std::fmod(std::fmod(x, total) + total, total);
    const std::size_t last = cyclic ? n : n - 1;
    std::size_t j = std::size_t(std::upper_bound(L.begin(), L.begin() + std::ptrdiff_t(last) + 1, x) - L.begin());
    j = std::min(std::max<std::size_t>(j, 1), last);
    const double span = L[j] - L[j - 1];
    const double f = span > 0 ? (x - L[j - 1]) / span : 0.0;
    return p[(j - 1) % n] + f * (p[j % n] - p[(j - 1) % n]);
  };

  std::vector<std::pair<double, std::size_t>> candidates; // (cosine, vertex)
  for (std::size_t i = cyclic ? 0 : 1; i + (cyclic ? 0 : 1) < n; ++i) {
    if (!cyclic && (L[i] < w || L[i] > total - w)) continue;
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
// would move further than three tolerances from j0 is not trusted: the mean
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

// Moves the ends of a fitted segment to `source` and `target`.  A line takes
// them as its end points and a spline as its end control points (a clamped
// spline passes through them).  An arc becomes the arc through the new ends
// nearest to the vertices (`arc_through`), when that arc still fits them;
// otherwise it keeps its circle, ends at the new points exactly, and its
// angle is that between the projections of the new ends.
inline void move_ends(Fitted_segment& f, const V3& source, const V3& target, const Fitting_settings& s)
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

// ---------------------------------------------------------------------------
// The pieces of a polyline.

// Fits the pieces of `p` between consecutive `breaks` (cyclically on a closed
// loop, whose last vertex is then not repeated); then, while two pieces meet
// at a break flagged in `corner` where the two together fit as one piece, and
// either their fitted segments turn by less than the corner angle or the one
// piece has a simpler type, that break is removed: a corner that noise made.  Other breaks stay (the ends, the
// openings of a loop), and a loop keeps two breaks at least.  `fixed` tells
// the breaks that are junctions (all but free ends).
inline std::vector<Fitted_segment> fit_between_breaks(const std::vector<V3>& p, bool cyclic,
                                                      std::vector<std::size_t>& breaks, std::vector<char>& corner,
                                                      std::vector<char>& fixed, std::size_t polyline,
                                                      const Fitting_settings& s)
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
      const V3 dl = left.primitive.derivative(1), dr = right.primitive.derivative(0);
      const bool turns = dl.norm() > 0 && dr.norm() > 0 && dl.normalized().dot(dr.normalized()) < s.corner_cosine;
      const bool simpler = int(both.primitive.kind) < std::max(int(left.primitive.kind), int(right.primitive.kind));
      if (turns && !simpler) continue;
      breaks.erase(breaks.begin() + std::ptrdiff_t(b));
      corner.erase(corner.begin() + std::ptrdiff_t(b));
      fixed.erase(fixed.begin() + std::ptrdiff_t(b));
      merged = true;
    }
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
};

inline std::array<double, 3> key(const V3& p) { return {p.x(), p.y(), p.z()}; }

// Fits the polylines (each with at least two distinct vertices, consecutive
// duplicates allowed).  Polyline ends that are the identical point become one
// junction, and so do the corners where a polyline is split; the junctions
// are then re-estimated from the fitted segments and every segment's ends
// moved onto them, so that the segments of one junction share its point.
inline Fitted_network fit_network(const std::vector<std::vector<V3>>& input, const Fitting_settings& s)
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
    return result.junctions.size() - 1;
  };
  for (const std::vector<V3>& p : polylines) {
    junction_at(p.front());
    junction_at(p.back());
  }
  auto new_junction = [&](const V3& p) {
    result.junctions.push_back(p);
    return result.junctions.size() - 1;
  };

  for (std::size_t k = 0; k < polylines.size(); ++k) {
    const std::vector<V3>& p = polylines[k];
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
      std::vector<Fitted_segment> fitted = fit_between_breaks(p, false, breaks, corner, fixed, k, s);
      std::vector<std::size_t> ids(breaks.size());
      ids.front() = junction_at(p.front());
      ids.back() = junction_at(p.back());
      for (std::size_t b = 1; b + 1 < breaks.size(); ++b) ids[b] = new_junction(p[breaks[b]]);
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
    std::vector<Fitted_segment> fitted = fit_between_breaks(loop, true, breaks, corner, fixed, k, s);
    std::vector<std::size_t> ids;
    for (std::size_t b : breaks)
      ids.push_back(b == 0 && front_junction != none ? front_junction : new_junction(loop[b]));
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
  for (std::size_t j = 0; j < result.junctions.size(); ++j)
    moved[j] = incident[j].empty() ? result.junctions[j] : meeting_point(incident[j], result.junctions[j], s);
  result.junctions = moved;
  for (Fitted_segment& f : result.segments) {
    const V3 source = f.source_junction != none ? result.junctions[f.source_junction] : f.primitive.source;
    const V3 target = f.target_junction != none ? result.junctions[f.target_junction] : f.primitive.target;
    move_ends(f, source, target, s);
    // The error of the final segment, both ways: from the vertices (outliers
    // excepted) to it, and from it to the polyline of the vertices.
    const bool full_circle = f.primitive.kind == Kind::arc && f.primitive.source == f.primitive.target;
    f.error = two_sided_error(f.primitive, f.points, f.inlier, full_circle, s.spacing);
  }
  return result;
}

} // namespace parametric
} // namespace internal
} // namespace Feature_curves
} // namespace CGAL

#endif // CGAL_FEATURE_CURVES_INTERNAL_PARAMETRIC_FITTING_H
