// SPDX-License-Identifier: GPL-3.0-or-later
// Least-squares fits of a line, a circle and a clamped cubic B-spline to
// flagged points.
#ifndef CGAL_FEATURE_CURVES_INTERNAL_PARAMETRIC_LEAST_SQUARES_MODELS_H
#define CGAL_FEATURE_CURVES_INTERNAL_PARAMETRIC_LEAST_SQUARES_MODELS_H

#include <CGAL/Feature_curves/internal/parametric/Bspline_basis.h>
#include <CGAL/Feature_curves/internal/parametric/Fitting_settings.h>

#include <Eigen/Dense>

#include <cmath>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Feature_curves {
namespace internal {
namespace parametric {

// Least-squares fits of one model to the points flagged in `inlier`; each
// fills `residuals` for all the points and returns false when the model is
// undefined (too few points, degenerate configuration).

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

} // namespace parametric
} // namespace internal
} // namespace Feature_curves
} // namespace CGAL

#endif // CGAL_FEATURE_CURVES_INTERNAL_PARAMETRIC_LEAST_SQUARES_MODELS_H
