// SPDX-License-Identifier: GPL-3.0-or-later
// The fixed rules of the chainer (phase 4).  Lengths are in units of the
// maximum gap length, the only scale the chainer knows; the cone's angle and
// the gap itself are parameters (Chaining_settings), not rules.
#ifndef CGAL_FEATURE_CURVES_INTERNAL_CHAINING_CHAINING_RULES_H
#define CGAL_FEATURE_CURVES_INTERNAL_CHAINING_CHAINING_RULES_H

namespace CGAL {
namespace Feature_curves {
namespace internal {
namespace chaining {

struct Chaining_rules
{
  // The outward tangent of an end is the chord from its tip to the first
  // vertex, counting from the tip, at least this far from it (the other end
  // of a curve that has none): a single segment is too noisy.
  static constexpr double tangent_chord = 0.5;

  // Two unit tangents whose cosine exceeds this in absolute value are
  // parallel (or opposite): their lines have no single meeting point.
  static constexpr double parallel_cosine = 0.94;

  // The lateral tolerance is the gap divided by this.  A point no farther
  // than the tolerance from an end's ray, and not farther behind its tip,
  // lies in the end's cone whatever its angle: curves stop a little beside
  // the exact crease, and near a tip that offset alone would otherwise decide
  // the angle.
  static constexpr double lateral_tolerance_divisor = 6;

  // Two rays meet where their points of closest approach are at most this
  // many lateral tolerances apart.
  static constexpr double meeting_tolerances = 2;

  // Two rays meet only at least this far ahead of both tips.
  static constexpr double ahead = 0.05;

  // An end moved onto a point at most this far from its tip has its tip
  // replaced by that point (if the curve has three vertices or more);
  // otherwise the point is added beyond the tip.
  static constexpr double tip_snap = 0.1;

  // Points where ends join the inside of one curve, at most this far apart
  // along it, become a single junction.
  static constexpr double t_target_merge = 0.25;

  // An end joins the inside of its own curve only at a vertex more than this
  // far from the end along the curve (nearer, it is the curve's own tail).
  static constexpr double far_along_curve = 3;

  // A cluster of joined ends spans at most this distance.
  static constexpr double cluster_diameter = 2;

  // A curve shorter than this does not close on itself.
  static constexpr double shortest_self_closing = 2;

  // A junction of joined ends splits a curve whose inside passes at most
  // this far from it.
  static constexpr double junction_on_curve = 0.5;

  // The least-squares system of the rays of a cluster is singular (the rays
  // nearly parallel) when its determinant is at most this times the cube of
  // its trace.
  static constexpr double singular_determinant = 1e-6;

  // A point lies on a segment when its squared distance to it is at most
  // this fraction of the segment's squared length, plus the floor below
  // (numerical tolerances, not lengths).
  static constexpr double on_segment_squared_fraction = 1e-18;
  static constexpr double on_segment_squared_floor = 1e-300;
};

} // namespace chaining
} // namespace internal
} // namespace Feature_curves
} // namespace CGAL

#endif // CGAL_FEATURE_CURVES_INTERNAL_CHAINING_CHAINING_RULES_H
