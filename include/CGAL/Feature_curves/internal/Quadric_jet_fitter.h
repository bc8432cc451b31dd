// SPDX-License-Identifier: GPL-3.0-or-later
// A degree-2 jet fit with the mathematics of `CGAL::Monge_via_jet_fitting`
// (degree 2, Monge degree 2), in fixed-size linear algebra and without
// allocation: the same PCA frame (CGAL's own diagonalisation), the same
// preconditioning, the same Weingarten map and principal frame.  The least
// squares problem is solved through its 6x6 normal equations (Cholesky)
// instead of an SVD of the k x 6 matrix; both solve the same problem, so the
// results agree to rounding (the tests compare them with a tight tolerance).
// It also returns the residual of the fit, from which the noise is estimated.
#ifndef CGAL_FEATURE_CURVES_INTERNAL_QUADRIC_JET_FITTER_H
#define CGAL_FEATURE_CURVES_INTERNAL_QUADRIC_JET_FITTER_H

#include <CGAL/Default_diagonalize_traits.h>

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

namespace CGAL {
namespace Feature_curves {
namespace internal {

struct Quadric_jet
{
  // World coordinates.  (d1, d2, n) is direct, k1 >= k2, in CGAL's convention
  // (positive when the surface bends towards n).
  std::array<double, 3> d1, d2, n;
  double k1 = 0, k2 = 0;
  double pca_largest = 0, pca_middle = 0; // the two largest PCA eigenvalues
  double residual = 0; // root mean square height residual of the fit
  bool valid = false;
};

// The fit's steps, in the order of `CGAL::Monge_via_jet_fitting`: the PCA
// frame, the heights over its tangent plane, the least-squares quadric, the
// Monge frame read from it.  Each step is a function so that it can be read
// against the corresponding step of CGAL; together they do the arithmetic of
// the single function they were, in the same order, to the last bit.

// The fitting frame: v1, v2 span the tangent plane, v3 is the normal guess.
struct Jet_frame
{
  Eigen::Vector3d v1, v2, v3;
};

// PCA of the neighbourhood, as CGAL computes it (sums divided as it goes),
// but relative to the query point: CGAL's absolute sums of squares lose
// every digit of the spread on a cloud far from the origin.  Sets the PCA
// values of `jet`.
template <class PointAccess>
Jet_frame pca_frame(std::size_t count, const PointAccess& point, Quadric_jet& jet)
{
  const auto p0 = point(0);
  const double o[3] = {CGAL::to_double(p0.x()), CGAL::to_double(p0.y()), CGAL::to_double(p0.z())};
  double mean[3] = {0, 0, 0}, second[6] = {0, 0, 0, 0, 0, 0};
  const double inv_n = 1.0 / double(count);
  for (std::size_t i = 0; i < count; ++i) {
    const auto p = point(i);
    const double c[3] = {CGAL::to_double(p.x()) - o[0], CGAL::to_double(p.y()) - o[1],
                         CGAL::to_double(p.z()) - o[2]};
    for (int a = 0, m = 0; a < 3; ++a) {
      mean[a] += c[a] * inv_n;
      for (int b = a; b < 3; ++b) second[m++] += c[a] * c[b] * inv_n;
    }
  }
  std::array<double, 6> covariance;
  for (int a = 0, m = 0; a < 3; ++a)
    for (int b = a; b < 3; ++b, ++m) covariance[m] = second[m] - mean[a] * mean[b];
  std::array<double, 3> values;
  std::array<double, 9> vectors;
  CGAL::Default_diagonalize_traits<double, 3>::diagonalize_selfadjoint_covariance_matrix(covariance, values,
                                                                                        vectors);
  jet.pca_largest = values[2];
  jet.pca_middle = values[1];
  Jet_frame frame{Eigen::Vector3d(vectors[6], vectors[7], vectors[8]),
                  Eigen::Vector3d(vectors[3], vectors[4], vectors[5]),
                  Eigen::Vector3d(vectors[0], vectors[1], vectors[2])};
  if (frame.v1.cross(frame.v2).dot(frame.v3) < 0) frame.v1 = -frame.v1; // CGAL's switch_to_direct_orientation
  return frame;
}

// The points in the frame, relative to the query point, into `local`, and
// CGAL's preconditioning: the mean of |x| + |y|, halved (returned).
template <class PointAccess>
double heights_over_frame(std::size_t count, const PointAccess& point, const Jet_frame& frame,
                          std::vector<std::array<double, 3>>& local)
{
  local.resize(count);
  double precondition = 0;
  const auto p0 = point(0);
  const Eigen::Vector3d origin(CGAL::to_double(p0.x()), CGAL::to_double(p0.y()), CGAL::to_double(p0.z()));
  for (std::size_t i = 0; i < count; ++i) {
    const auto p = point(i);
    const Eigen::Vector3d d =
      Eigen::Vector3d(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())) - origin;
    local[i] = {frame.v1.dot(d), frame.v2.dot(d), frame.v3.dot(d)};
    precondition += std::abs(local[i][0]) + std::abs(local[i][1]);
  }
  return precondition / (2.0 * double(count));
}

// The coefficients A of z = A0 + A1 x + A2 y + A3 x^2/2 + A4 xy + A5 y^2/2
// that fit the heights best, solved on the normal equations in
// preconditioned coordinates (then scaled back), and the root mean square
// residual of that fit; false when the equations are singular.
inline bool fit_quadric(const std::vector<std::array<double, 3>>& local, double precondition,
                        Eigen::Matrix<double, 6, 1>& A, double& residual)
{
  const std::size_t count = local.size();
  Eigen::Matrix<double, 6, 6> normal = Eigen::Matrix<double, 6, 6>::Zero();
  Eigen::Matrix<double, 6, 1> rhs = Eigen::Matrix<double, 6, 1>::Zero();
  double zz = 0;
  for (std::size_t i = 0; i < count; ++i) {
    const double x = local[i][0] / precondition, y = local[i][1] / precondition, z = local[i][2];
    const double row[6] = {1, x, y, 0.5 * x * x, x * y, 0.5 * y * y};
    for (int a = 0; a < 6; ++a) {
      rhs[a] += row[a] * z;
      for (int b = a; b < 6; ++b) normal(a, b) += row[a] * row[b];
    }
    zz += z * z;
  }
  normal = normal.selfadjointView<Eigen::Upper>();
  const Eigen::LDLT<Eigen::Matrix<double, 6, 6>> solver(normal);
  if (solver.info() != Eigen::Success) return false;
  A = solver.solve(rhs);
  // Residual sum of squares of the least-squares fit: z.z - A.(M^T z).
  const double rss = std::max(0.0, zz - A.dot(rhs));
  residual = std::sqrt(rss / double(count));
  A[1] /= precondition;
  A[2] /= precondition;
  for (int i = 3; i < 6; ++i) A[i] /= precondition * precondition;
  return true;
}

// The principal curvatures and frame of the quadric at the origin, in the
// fitting frame's coordinates.
struct Monge_frame
{
  Eigen::Vector3d d_max, d_min, n;
  double k_max = 0, k_min = 0;
};

// The Monge frame and the Weingarten map at the origin, as CGAL derives them
// from the coefficients of fit_quadric().
inline Monge_frame monge_frame(const Eigen::Matrix<double, 6, 1>& A)
{
  Monge_frame monge;
  const double norm2 = 1 + A[1] * A[1] + A[2] * A[2];
  monge.n = Eigen::Vector3d(-A[1], -A[2], 1.0);
  monge.n /= std::sqrt(norm2);
  const double e = 1 + A[1] * A[1], f = A[1] * A[2], g = 1 + A[2] * A[2];
  const double l = A[3], m = A[4], nn = A[5];
  const double scale = 1.0 / (std::sqrt(norm2) * norm2);
  Eigen::Matrix2d W;
  W << (g * l - f * m) * scale, (g * m - f * nn) * scale, (e * m - f * l) * scale, (e * nn - f * m) * scale;
  const Eigen::Vector3d Xu(1, 0, A[1]), Xv(0, 1, A[2]);
  const double norm_xu = Xu.norm();
  const Eigen::Vector3d Y = Xu / norm_xu;
  const double xu_xv = Xu.dot(Xv);
  Eigen::Vector3d Z = Xv - xu_xv * Xu / (norm_xu * norm_xu);
  const double norm_z = Z.norm();
  Z /= norm_z;
  Eigen::Matrix2d change;
  change << 1 / norm_xu, -xu_xv / (norm_xu * norm_xu * norm_z), 0, 1 / norm_z;
  W = change.inverse() * W * change;
  std::array<double, 3> w = {W(0, 0), W(1, 0), W(1, 1)};
  std::array<double, 2> eval;
  std::array<double, 4> evec;
  CGAL::Default_diagonalize_traits<double, 2>::diagonalize_selfadjoint_covariance_matrix(w, eval, evec);
  monge.d_max = evec[2] * Y + evec[3] * Z;
  monge.d_min = evec[0] * Y + evec[1] * Z;
  if (monge.d_max.cross(monge.d_min).dot(monge.n) < 0) monge.d_max = -monge.d_max;
  monge.k_max = eval[1];
  monge.k_min = eval[0];
  return monge;
}

// Fits `count` points (the query point first) given as a callable
// `point(i) -> Point_3`.
template <class PointAccess>
Quadric_jet fit_quadric_jet(std::size_t count, const PointAccess& point)
{
  Quadric_jet jet;
  if (count < 6) return jet;
  const Jet_frame frame = pca_frame(count, point, jet);
  thread_local std::vector<std::array<double, 3>> local; // no allocation once grown
  const double precondition = heights_over_frame(count, point, frame, local);
  if (!(precondition > 0)) return jet;
  Eigen::Matrix<double, 6, 1> A;
  if (!fit_quadric(local, precondition, A, jet.residual)) return jet;
  const Monge_frame monge = monge_frame(A);

  // Back to world coordinates: the fitting frame's rows are v1, v2, v3.
  auto world = [&](const Eigen::Vector3d& u) {
    const Eigen::Vector3d r = u[0] * frame.v1 + u[1] * frame.v2 + u[2] * frame.v3;
    return std::array<double, 3>{r[0], r[1], r[2]};
  };
  jet.d1 = world(monge.d_max);
  jet.d2 = world(monge.d_min);
  jet.n = world(monge.n);
  jet.k1 = monge.k_max;
  jet.k2 = monge.k_min;
  jet.valid = std::isfinite(jet.k1) && std::isfinite(jet.k2);
  return jet;
}

} // namespace internal
} // namespace Feature_curves
} // namespace CGAL

#endif // CGAL_FEATURE_CURVES_INTERNAL_QUADRIC_JET_FITTER_H
