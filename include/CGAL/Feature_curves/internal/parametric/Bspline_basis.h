// SPDX-License-Identifier: GPL-3.0-or-later
// Clamped B-splines: the knot span of a parameter, the basis functions by the
// Cox-de Boor recursion, evaluation, the derivative curve, and clamped uniform
// knot vectors.
#ifndef CGAL_FEATURE_CURVES_INTERNAL_PARAMETRIC_BSPLINE_BASIS_H
#define CGAL_FEATURE_CURVES_INTERNAL_PARAMETRIC_BSPLINE_BASIS_H

#include <CGAL/Feature_curves/internal/parametric/Fitting_settings.h>

#include <algorithm>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Feature_curves {
namespace internal {
namespace parametric {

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

} // namespace parametric
} // namespace internal
} // namespace Feature_curves
} // namespace CGAL

#endif // CGAL_FEATURE_CURVES_INTERNAL_PARAMETRIC_BSPLINE_BASIS_H
