// SPDX-License-Identifier: GPL-3.0-or-later
// The vector type, the settings of a fit and small helpers of the parametric
// fitter (fit_parametric_curves()), which works on Eigen vectors of doubles.
#ifndef CGAL_FEATURE_CURVES_INTERNAL_PARAMETRIC_FITTING_SETTINGS_H
#define CGAL_FEATURE_CURVES_INTERNAL_PARAMETRIC_FITTING_SETTINGS_H

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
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

inline std::size_t count(const std::vector<char>& flags)
{
  return std::size_t(std::count(flags.begin(), flags.end(), char(1)));
}

} // namespace parametric
} // namespace internal
} // namespace Feature_curves
} // namespace CGAL

#endif // CGAL_FEATURE_CURVES_INTERNAL_PARAMETRIC_FITTING_SETTINGS_H
