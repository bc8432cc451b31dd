// SPDX-License-Identifier: GPL-3.0-or-later
// One segment of the parametric curves: a line, a circular arc or a clamped
// cubic B-spline, with its junctions.
#ifndef CGAL_FEATURE_CURVES_PARAMETRIC_SEGMENT_H
#define CGAL_FEATURE_CURVES_PARAMETRIC_SEGMENT_H

#include <CGAL/Feature_curves/Invalid_input_error.h>
#include <CGAL/Feature_curves/Principal_curvatures.h>
#include <CGAL/Feature_curves/internal/parametric/Point_conversion.h>
#include <CGAL/Feature_curves/internal/parametric/Primitive.h>

#include <CGAL/number_utils.h>
#include <CGAL/Origin.h>

#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

namespace CGAL {
namespace Feature_curves {

/// \ingroup PkgFeatureCurvesParametric
/// The kind of a parametric segment, in the order in which
/// `fit_parametric_curves()` tries them: the simplest that fits wins.
enum class Parametric_curve_type : unsigned char {
  LINE = 0,         ///< a line segment from `source` to `target`
  CIRCULAR_ARC = 1, ///< an arc of a circle, or the full circle (`source == target`, angle 2 pi)
  CUBIC_BSPLINE = 2 ///< a clamped uniform cubic B-spline
};

template <class GeomTraits>
struct Parametric_segment;

/// \cond SKIP_IN_MANUAL
namespace internal {
namespace parametric {

// A segment in the form of the numerical code.
template <class GeomTraits>
Primitive to_primitive(const Parametric_segment<GeomTraits>& segment);

} // namespace parametric
} // namespace internal
/// \endcond

/*!
  \ingroup PkgFeatureCurvesParametric
  One parametric segment of a `Parametric_curve_network`.

  Every segment has end points `source` and `target`, the type of the feature
  curve it was fitted to, and at each end the index of the junction it ends
  at in `Parametric_curve_network::junctions` (or `no_junction` for a free
  end).  Ends at the same junction are the identical point.  The parameters
  of its type are:

  - `LINE`: the segment [`source`, `target`];
  - `CIRCULAR_ARC`: the circle of `center` and `radius` in the plane through
    `center` orthogonal to the unit vector `normal`, from `source`
    counterclockwise around `normal` (right-hand rule) by `angle` radians to
    `target`.  A full circle (a closed curve) has `angle` = 2 pi and
    `source == target`.  When moving the ends to the junctions could not keep
    them on a circle that still fits the points, they are the junctions all
    the same and lie off the circle by a little (less than the tolerance), and
    `point()` spreads that offset linearly along the arc;
  - `CUBIC_BSPLINE`: the clamped cubic B-spline of `control_points` (at least
    4) on `knots` (`control_points.size() + 4` values, 0 four times, then
    uniform interior knots, then 1 four times), on the parameter range [0, 1].
    The curve starts at the first control point and ends at the last, which
    are `source` and `target`.

  The members of the other types are left at their defaults (zero, empty).

  \tparam GeomTraits a CGAL kernel, that of the points of the curves
*/
template <class GeomTraits>
struct Parametric_segment
{
  /// Number type.
  typedef typename GeomTraits::FT FT;
  /// Point type.
  typedef typename GeomTraits::Point_3 Point_3;
  /// Vector type.
  typedef typename GeomTraits::Vector_3 Vector_3;

  /// The junction index of a free end.
  static constexpr std::size_t no_junction = std::numeric_limits<std::size_t>::max();

  /// The kind of the segment.
  Parametric_curve_type type = Parametric_curve_type::LINE;
  /// The type of the feature curve the segment was fitted to.
  Feature_type feature_type = Feature_type::NONE;
  /// The index in the input network of the polyline the segment was fitted to.
  std::size_t polyline = 0;
  /// The start point, `point(0)`.
  Point_3 source = Point_3(CGAL::ORIGIN);
  /// The end point, `point(1)`.
  Point_3 target = Point_3(CGAL::ORIGIN);
  /// The junction at `source`, or `no_junction`.
  std::size_t source_junction = no_junction;
  /// The junction at `target`, or `no_junction`.
  std::size_t target_junction = no_junction;

  /// `CIRCULAR_ARC`: the center of the circle.
  Point_3 center = Point_3(CGAL::ORIGIN);
  /// `CIRCULAR_ARC`: the unit normal of its plane; the arc turns counterclockwise around it.
  Vector_3 normal = Vector_3(0, 0, 0);
  /// `CIRCULAR_ARC`: the radius.
  FT radius = FT(0);
  /// `CIRCULAR_ARC`: the angle swept from `source` to `target`, in radians, in (0, 2 pi].
  FT angle = FT(0);

  /// `CUBIC_BSPLINE`: the control points, the first `source` and the last `target`.
  std::vector<Point_3> control_points;
  /// `CUBIC_BSPLINE`: the clamped uniform knot vector on [0, 1].
  std::vector<FT> knots;

  /// The distance between the final segment (its ends at the junctions) and
  /// the piece of polyline it was fitted to, both ways: the largest of the
  /// distances from a vertex (outliers excepted) to the segment and from a
  /// point of the segment to the polyline.
  FT fitting_error = FT(0);
  /// The number of vertices of the piece of polyline the segment was fitted to.
  std::size_t number_of_vertices = 0;
  /// How many of them the robust fit rejected as outliers.
  std::size_t number_of_outliers = 0;

  /// Whether the segment is a full circle.
  bool is_closed() const { return type == Parametric_curve_type::CIRCULAR_ARC && source == target; }

  /// The point of parameter `t` in [0, 1], linear in the arc length for a
  /// line and an arc, the B-spline parameter for a spline; `point(0)` is
  /// `source` and `point(1)` is `target`, exactly.
  Point_3 point(double t) const
  {
    return internal::parametric::to_point<GeomTraits>(internal::parametric::to_primitive(*this).point(t));
  }

  /// The length of the segment (numerical for arcs and splines).
  FT length() const { return FT(internal::parametric::to_primitive(*this).length()); }

  /// The segment as a polyline of vertices at most `spacing` apart along
  /// it, evenly spaced, whose first and last vertices are exactly `source`
  /// and `target`.
  /// \throws Invalid_input_error when `spacing` is not positive and finite.
  std::vector<Point_3> sample(double spacing) const
  {
    if (!(spacing > 0) || !std::isfinite(spacing))
      throw Invalid_input_error("the sampling spacing must be a positive finite length");
    const std::vector<internal::parametric::V3> v = internal::parametric::to_primitive(*this).sample(spacing);
    std::vector<Point_3> result;
    result.reserve(v.size());
    result.push_back(source);
    for (std::size_t i = 1; i + 1 < v.size(); ++i) result.push_back(internal::parametric::to_point<GeomTraits>(v[i]));
    result.push_back(target);
    return result;
  }
};

/// \cond SKIP_IN_MANUAL
namespace internal {
namespace parametric {

template <class GeomTraits>
Primitive to_primitive(const Parametric_segment<GeomTraits>& segment)
{
  Primitive c;
  c.source = to_eigen(segment.source);
  c.target = to_eigen(segment.target);
  switch (segment.type) {
  case Parametric_curve_type::LINE:
    c.kind = Kind::line;
    break;
  case Parametric_curve_type::CIRCULAR_ARC:
    c.kind = Kind::arc;
    c.center = to_eigen(segment.center);
    c.normal = V3(CGAL::to_double(segment.normal.x()), CGAL::to_double(segment.normal.y()),
                  CGAL::to_double(segment.normal.z()));
    c.radius = CGAL::to_double(segment.radius);
    c.angle = CGAL::to_double(segment.angle);
    break;
  case Parametric_curve_type::CUBIC_BSPLINE:
    c.kind = Kind::spline;
    for (const auto& p : segment.control_points) c.control.push_back(to_eigen(p));
    for (const auto& u : segment.knots) c.knots.push_back(CGAL::to_double(u));
    break;
  }
  return c;
}

} // namespace parametric
} // namespace internal
/// \endcond

} // namespace Feature_curves
} // namespace CGAL

#endif // CGAL_FEATURE_CURVES_PARAMETRIC_SEGMENT_H
