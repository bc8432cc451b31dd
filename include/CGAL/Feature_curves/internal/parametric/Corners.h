// SPDX-License-Identifier: GPL-3.0-or-later
// The corners along a polyline, where it is split before fitting.
#ifndef CGAL_FEATURE_CURVES_INTERNAL_PARAMETRIC_CORNERS_H
#define CGAL_FEATURE_CURVES_INTERNAL_PARAMETRIC_CORNERS_H

#include <CGAL/Feature_curves/internal/parametric/Fitting_settings.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <utility>
#include <vector>

namespace CGAL {
namespace Feature_curves {
namespace internal {
namespace parametric {

// Corners along a polyline: vertices where the direction of the chord over
// the window before the vertex and that over the window after it differ by
// more than the corner angle, the largest turns first, at least a window
// apart.  On a closed loop (`cyclic`, the last vertex not repeated) the
// windows wrap around.  On an open polyline a vertex nearer than a window to
// an end is a corner too when the leg to that end has `end_leg_edges` edges
// and `end_leg_share` of a window at least (the chord to the end vertex is
// then that side's direction): a polyline that turns into a junction a few
// sparse vertices before its end is split there, rather than rounded off by
// a spline.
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

} // namespace parametric
} // namespace internal
} // namespace Feature_curves
} // namespace CGAL

#endif // CGAL_FEATURE_CURVES_INTERNAL_PARAMETRIC_CORNERS_H
