// SPDX-License-Identifier: GPL-3.0-or-later
// Robust least squares: a model refitted without the points far from it, and
// the outliers and acceptance of the fit.
#ifndef CGAL_FEATURE_CURVES_INTERNAL_PARAMETRIC_ROBUST_FIT_H
#define CGAL_FEATURE_CURVES_INTERNAL_PARAMETRIC_ROBUST_FIT_H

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
// can lie further off the creases that meet there than the vertices next to
// it.  At the end of a line or an arc such a vertex has the longest lever:
// it tilts the fit until the fit passes near it, and so hides from the test
// that would leave it out.  So an end of a line or an arc flagged in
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

} // namespace parametric
} // namespace internal
} // namespace Feature_curves
} // namespace CGAL

#endif // CGAL_FEATURE_CURVES_INTERNAL_PARAMETRIC_ROBUST_FIT_H
