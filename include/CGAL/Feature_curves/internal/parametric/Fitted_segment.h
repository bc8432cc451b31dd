// SPDX-License-Identifier: GPL-3.0-or-later
// A piece of polyline to fit, the segment fitted to it, and the two-sided
// distance between them.
#ifndef CGAL_FEATURE_CURVES_INTERNAL_PARAMETRIC_FITTED_SEGMENT_H
#define CGAL_FEATURE_CURVES_INTERNAL_PARAMETRIC_FITTED_SEGMENT_H

#include <CGAL/Feature_curves/internal/parametric/Fitting_settings.h>
#include <CGAL/Feature_curves/internal/parametric/Primitive.h>
#include <CGAL/Feature_curves/internal/parametric/Robust_fit.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

namespace CGAL {
namespace Feature_curves {
namespace internal {
namespace parametric {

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

} // namespace parametric
} // namespace internal
} // namespace Feature_curves
} // namespace CGAL

#endif // CGAL_FEATURE_CURVES_INTERNAL_PARAMETRIC_FITTED_SEGMENT_H
