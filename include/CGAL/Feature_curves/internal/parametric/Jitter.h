// SPDX-License-Identifier: GPL-3.0-or-later
// The jitter of the vertices of the polylines and their level of noise, which
// the tests of the fitter compare residuals with.
#ifndef CGAL_FEATURE_CURVES_INTERNAL_PARAMETRIC_JITTER_H
#define CGAL_FEATURE_CURVES_INTERNAL_PARAMETRIC_JITTER_H

#include <CGAL/Feature_curves/internal/parametric/Fitting_settings.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Feature_curves {
namespace internal {
namespace parametric {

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
// h^2 / (2 R) for edges h on a radius R, which sparse vertices make large,
// so that the test of lack of fit does not take the bend of a curve for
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
// distances says little (a short polyline of sparse vertices that bends
// takes its bend for noise), so a polyline of fewer than
// `own_jitter_vertices` vertices takes
// the estimates of the whole network, from the distances at the vertices of
// all its polylines: the noise of the cloud, which they share.  Longer
// polylines keep their own, for the noise of the detected curves may vary
// along a shape.  A closed polyline (`cyclic`) comes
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

} // namespace parametric
} // namespace internal
} // namespace Feature_curves
} // namespace CGAL

#endif // CGAL_FEATURE_CURVES_INTERNAL_PARAMETRIC_JITTER_H
