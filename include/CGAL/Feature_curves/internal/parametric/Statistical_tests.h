// SPDX-License-Identifier: GPL-3.0-or-later
// The statistical tests of the parametric fitter: the test of lack of fit of a
// model against the jitter of the vertices, and the F-test of an arc against a
// line.
#ifndef CGAL_FEATURE_CURVES_INTERNAL_PARAMETRIC_STATISTICAL_TESTS_H
#define CGAL_FEATURE_CURVES_INTERNAL_PARAMETRIC_STATISTICAL_TESTS_H

#include <CGAL/Feature_curves/internal/parametric/Fitted_segment.h>
#include <CGAL/Feature_curves/internal/parametric/Fitting_settings.h>
#include <CGAL/Feature_curves/internal/parametric/Robust_fit.h>

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace CGAL {
namespace Feature_curves {
namespace internal {
namespace parametric {

// A test of lack of fit: a model whose distances have a root mean square
// above `lack_of_fit_floor` tolerances must also leave no more than the
// jitter of the vertices explains, its sum of squared distances at most
// sigma^2 times the upper 0.1% point of chi-square with 2 n - p degrees of
// freedom (two components across the curve for each of n vertices, p the
// parameters of the model; the quantile of Wilson and Hilferty).  A curve
// that a simple type follows within the tolerance, but far beyond the
// jitter, is of another type (a free-form crease that an arc follows).
// Below the floor every fit within the tolerance passes: the vertices of a
// clean polyline err together along it, so their differences see less than
// the models leave.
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

// The significance level of the F-test of an arc against a line.
constexpr double arc_significance = 0.01;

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

} // namespace parametric
} // namespace internal
} // namespace Feature_curves
} // namespace CGAL

#endif // CGAL_FEATURE_CURVES_INTERNAL_PARAMETRIC_STATISTICAL_TESTS_H
