// Parametric feature curves: lines, circular arcs and cubic B-splines fitted
// to the polylines of a curve network, junctions kept.
#ifndef CGAL_FEATURE_CURVES_FIT_PARAMETRIC_CURVES_H
#define CGAL_FEATURE_CURVES_FIT_PARAMETRIC_CURVES_H

#include <CGAL/Feature_curves/Feature_curve_network.h>
#include <CGAL/Feature_curves/Invalid_input_error.h>
#include <CGAL/Feature_curves/Principal_curvatures.h>
#include <CGAL/Feature_curves/internal/Parameter_value.h>
#include <CGAL/Feature_curves/internal/parametric/Network_fit.h>
#include <CGAL/Feature_curves/parameters.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/number_utils.h>
#include <CGAL/Origin.h>

#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

namespace CGAL {
namespace Feature_curves {

/// \ingroup PkgFeatureCurvesRef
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

template <class Point_3>
V3 to_eigen(const Point_3& p)
{
  return V3(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
}

template <class GeomTraits>
typename GeomTraits::Point_3 to_point(const V3& v)
{
  return typename GeomTraits::Point_3(v.x(), v.y(), v.z());
}

// A segment in the form of the numerical code.
template <class GeomTraits>
Primitive to_primitive(const Parametric_segment<GeomTraits>& segment);

} // namespace parametric
} // namespace internal
/// \endcond

/*!
  \ingroup PkgFeatureCurvesRef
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

/*!
  \ingroup PkgFeatureCurvesRef
  The result of `fit_parametric_curves()`: parametric segments and the
  junctions where they meet.  A junction is a point where two or more segment
  ends meet: where polylines of the input shared an end point, and where a
  polyline was split at a corner (or a closed loop opened to be fitted).
  Every segment end at junction `j` is the identical point `junctions[j]`.
*/
template <class GeomTraits>
struct Parametric_curve_network
{
  /// Number type.
  typedef typename GeomTraits::FT FT;
  /// Point type.
  typedef typename GeomTraits::Point_3 Point_3;
  /// The segment type.
  typedef Parametric_segment<GeomTraits> Segment;

  /// The segments, in the order of the polylines they come from, and along each.
  std::vector<Segment> segments;
  /// The junction points, indexed by `Segment::source_junction` and `Segment::target_junction`.
  std::vector<Point_3> junctions;
  /// The average spacing the fit was given.
  FT average_spacing = FT(0);
  /// The tolerance used, as a length (`fitting_tolerance` times the average spacing).
  FT tolerance = FT(0);

  /// The number of segments.
  std::size_t size() const { return segments.size(); }
  /// Whether there is no segment.
  bool empty() const { return segments.empty(); }

  /// The number of segment ends at junction `j` (a segment with both ends there counts twice).
  std::size_t degree(std::size_t j) const
  {
    std::size_t n = 0;
    for (const Segment& s : segments) n += (s.source_junction == j) + (s.target_junction == j);
    return n;
  }

  /// The segments sampled back into polylines at most `spacing` apart (see
  /// `Parametric_segment::sample()`), with their feature types: a curve
  /// network whose curves meet at identical end points, and whose
  /// `junctions` are, as `Feature_curve_network` defines them, the junctions
  /// of three or more segment ends.  It can be written with `write_polylines()`.
  /// \throws Invalid_input_error when `spacing` is not positive and finite.
  Feature_curve_network<GeomTraits> sample(double spacing) const
  {
    if (!(spacing > 0) || !std::isfinite(spacing))
      throw Invalid_input_error("the sampling spacing must be a positive finite length");
    Feature_curve_network<GeomTraits> result;
    for (const Segment& s : segments) {
      result.polylines.push_back(s.sample(spacing));
      result.types.push_back(s.feature_type);
    }
    for (std::size_t j = 0; j < junctions.size(); ++j)
      if (degree(j) >= 3) result.junctions.push_back(junctions[j]);
    result.statistics.average_spacing = CGAL::to_double(average_spacing);
    return result;
  }
};

/*!
  \ingroup PkgFeatureCurvesAlgorithms
  Fits lines, circular arcs and cubic B-splines to the polylines of a curve
  network, keeping its junctions.

  1. A polyline that is not one line or one arc as a whole is split at its
     corners: the vertices where the direction of the curve over a window
     before the vertex and that over a window after it (4 average spacings, or
     three times the median edge of the polyline if that is longer) differ by
     more than `corner_angle`, the largest turns first, at least a window
     apart.  Nearer than a window to an end of an open polyline, a vertex is
     a corner when the leg to the end has two edges and 0.3 windows at least
     (that leg's chord is then the direction on that side): the detector's
     polylines often turn into a junction a few sparse vertices before they
     end.  Stray vertices (runs of one to three that make a detour longer
     than twice their chord plus twice the tolerance) are skipped there.  Two
     pieces that fit as one are merged again when the segments fitted on
     either side (step 2) turn by less than `corner_angle` at their corner, or
     when the one piece takes a simpler type: the corner was noise.  A corner
     left two edges from an end moves to the vertex between them when those
     edges turn there by more than `corner_angle` and the piece on its other
     side, extended to that vertex, still fits with a type as simple: the
     window after the corner reached over both edges and found the turn one
     vertex early.
  2. Each piece is fitted with a line, else a circular arc, else a clamped
     uniform cubic B-spline with 4, 5, 6, ... control points, the first and the
     last at the end vertices (least squares on chord-length parameters,
     themselves corrected by projection onto the curve): the simplest type
     within the tolerance of the piece wins.  A spline gets, among the numbers
     of control points within the tolerance, that of the least Mallows' Cp: its
     sum of squared distances plus 2 sigma^2 per parameter (3 per inner control
     point, sigma the jitter of the vertices, below), the splines beyond the
     fewest control points fitted without that one's outliers; the fewest
     control points within the tolerance would cut the bends of a noisy
     free-form crease by up to the tolerance.  Within the tolerance means both
     ways: every vertex but the outliers is within the tolerance of the
     segment, and every point of the segment within the tolerance of the
     polyline.  The fits are robust: vertices further than three times the
     median distance are left out of the least squares and the model refitted;
     the outliers are those further than three median distances and than the
     tolerance, and a model with more than a tenth of the vertices outliers, or
     more than 3 in a row, does not fit.  An end that goes to a junction (step
     3) is never an outlier.  But the junctions of the input are the
     detector's estimates, often off the creases that meet there, and at the
     end of a line or an arc such a vertex tilts the fit until the fit passes
     near it: so a polyline's end vertex at a junction (not a corner found
     along it) starts out of the least squares of lines and arcs on pieces
     of five vertices or more, and comes back only when the fit without it
     passes as near to it as to be used (three median distances).  Lines and
     planes come from principal component analysis; a circle from the
     algebraic fit of Kasa in the plane of the points, followed by
     Gauss-Newton steps on the geometric distance.  A closed polyline that
     nothing else ends on becomes a full circle when it is one;
     otherwise it is opened at its corners (or at its first vertex and the
     vertex farthest from it) and fitted as open pieces.  When no spline with up
     to `maximum_control_points` control points (nor more than the vertices)
     fits, the closest of them is kept, and its `fitting_error` exceeds the
     tolerance.  A fit whose root mean square distance exceeds 3/8 of the
     tolerance must moreover leave no more than the jitter of the vertices
     explains (a test of lack of fit): its sum of squared distances at most
     sigma^2 times the upper 0.1% point of chi-square with 2 n - p degrees of
     freedom, for n vertices and p = 4 for a line, 6 for an arc and 3 per inner
     control point of a spline, sigma the jitter estimated from the median
     distance of a vertex to the parabola through its two neighbours on either
     side (free of the curvature, unlike the estimate below, which sparse
     vertices inflate); a free-form crease that an arc follows within the
     tolerance but far beyond its jitter is a spline.  A line within the
     tolerance still gives way to an arc whose root mean square distance is
     within the level of the noise and under 0.7 times the line's, when the
     line's exceeds that level, or when the arc bows away from its chord by
     half the tolerance at least and an F-test at 1% finds it significant (the
     line's sum of squared distances against the arc's, with 2 and 2 n - 6
     degrees of freedom for n vertices): the level is twice the root mean
     square distance that the jitter of the vertices alone gives, sqrt(2)
     sigma, with sigma estimated from the median distance of a vertex to the
     chord of its two neighbours, and at least an eighth of the tolerance.  Both
     estimates are the polyline's own when it has 20 vertices or more, and
     otherwise those of the whole network (the medians over the vertices of
     all its polylines): a median of a few distances says little, and a short
     polyline of sparse vertices that bends took its bends for noise.  Then
     a piece that only a spline fits is split where its curvature changes, as
     where a straight crease runs tangentially into a fillet: into two to four
     parts, lines and arcs in turn, each fitting its type within the tolerance
     and at the level of the noise (an arc only where no line does, of the same
     curvature on either half, and a line bending less than half as much as its
     neighbouring arc by more than twice the standard error that the jitter
     gives the curvature of its vertices, so that a few vertices of a free-form
     curve do not pass for a line), no two neighbours fitting as one; the split
     of least squared residuals (plus a penalty of 10 noise variances per part)
     wins, costs within a relative 1e-9 counting as equal (then fewer parts,
     then the earlier vertex).  The vertex found is uncertain along the curve (a
     circle leaves its tangent only quadratically), the tangent point of the
     fitted parts is not: each split moves to the vertex nearest to that point
     (when nearer by more than a tenth of a spacing) and the parts are
     refitted, up to three rounds.  The split is kept when its parts then fit as
     lines and arcs in turn and meet within `corner_angle`.  A free-form curve
     (a helix, an ellipse, a wave) has no such split and stays a spline.  Each
     split is a junction, placed at the tangent point of the line and the arc
     (the foot of the perpendicular from the center, with its projection onto
     the circle) or of the two arcs, when that is within 4 tolerances of it.
     Before that split, a spline that leaves out, as an outlier, the vertex
     next to an end of its piece turns there: the end edge crosses a corner,
     as where the detector's polyline bridges its last edge to a junction.
     That edge becomes a piece of its own (a line) when the rest of the piece
     fits within the tolerance without it, the two meeting at a junction.
  3. Polyline ends that are the identical point are one junction, and so is
     each corner of step 1 and each end edge split off in step 2.  Each
     junction is then placed at the least-squares meeting point of its
     segments: the point nearest to their tangent lines where they come
     closest to it, each weighted by the inverse of
     e^2 + (tolerance / 4)^2, e its fitting error, and pulled weakly towards
     the former junction (which it keeps along segments that meet in line);
     a point further than the tolerance from the former junction is replaced
     by the mean of the segments' points nearest to it.  The ends of its
     segments are then moved there exactly: the end points of a line, the end
     control points of a spline, the ends of an arc (which becomes the arc
     through its new ends nearest to the vertices, when that still fits; else
     it keeps its circle).  So segments that met still meet, at one identical
     point.  A line or an arc that the move takes away from its vertices (the
     root mean square of their distances more than doubled, and above a
     quarter of the tolerance: a junction off its line, as where a crease was
     detected twice side by side), or that no longer passes the test of lack
     of fit of step 2 once moved (a line through the middle of a bowed crease
     that becomes the chord between its junctions), becomes the spline
     through its new ends nearest to the vertices, when that spline is
     nearer.  Moving the ends
     can take a segment beyond the tolerance of its polyline, by a fraction
     of it (up to about 1.5 times the tolerance on the example models);
     `fitting_error` is measured after the move.

  The tolerance should exceed about three times the noise of the polylines'
  vertices, or noise will be fitted with splines.  The default, 2 average
  spacings, is the accuracy that `detect_feature_curves()` promises for its
  vertices (within 2 s of the crease on the cube): their jitter is about
  0.3 s, but single vertices stray by 1 to 1.5 s, so that with a tolerance of
  1 s most straight edges of the cube would be typed as splines.

  \tparam GeomTraits the kernel of the network's points
  \param curves the curve network, for example the result of `detect_feature_curves()`;
         every polyline needs two distinct vertices and one type
  \param average_spacing the average spacing of the points the curves were
         detected on (`curves.statistics.average_spacing` after
         `detect_feature_curves()`), the unit of the tolerance and of the window
         of the corners
  \param np optional named parameters of `CGAL::Feature_curves::parameters`:
  \cgalNamedParamsBegin
    \cgalParamNBegin{fitting_tolerance}
      \cgalParamDescription{the largest distance, both ways, between a fitted segment and its piece of
        polyline (outliers excepted), in average spacings}
      \cgalParamType{double, positive}
      \cgalParamDefault{2.0}
    \cgalParamNEnd
    \cgalParamNBegin{corner_angle}
      \cgalParamDescription{the turn, in degrees, above which a polyline is split}
      \cgalParamType{double, in (0, 180)}
      \cgalParamDefault{45}
    \cgalParamNEnd
    \cgalParamNBegin{maximum_control_points}
      \cgalParamDescription{the most control points a spline may get}
      \cgalParamType{std::size_t, at least 4}
      \cgalParamDefault{50}
    \cgalParamNEnd
  \cgalNamedParamsEnd

  \returns the segments and their junctions.
  \throws Invalid_input_error when `average_spacing` or a parameter is out of
  range, when the numbers of polylines and of types differ, or when a polyline
  has fewer than two distinct vertices or a non-finite coordinate.
*/
template <class GeomTraits, class NamedParameters = CGAL::parameters::Default_named_parameters>
Parametric_curve_network<GeomTraits>
fit_parametric_curves(const Feature_curve_network<GeomTraits>& curves, double average_spacing,
                      const NamedParameters& np = CGAL::parameters::default_values())
{
  using namespace internal::parametric;
  typedef Parametric_segment<GeomTraits> Segment;

  if (!(average_spacing > 0) || !std::isfinite(average_spacing))
    throw Invalid_input_error("fit_parametric_curves: average_spacing must be a positive finite length");
  const double tolerance = internal::parameter_value(np, internal_np::fitting_tolerance, 2.0);
  if (!(tolerance > 0) || !std::isfinite(tolerance))
    throw Invalid_input_error("fitting_tolerance must be positive and finite (in average spacings)");
  const double corner = internal::parameter_value(np, internal_np::corner_angle, 45.0);
  if (!(corner > 0 && corner < 180))
    throw Invalid_input_error("corner_angle must be in (0, 180) degrees");
  const double control = internal::parameter_value(np, internal_np::maximum_control_points, 50.0);
  if (!(control >= 4) || !std::isfinite(control))
    throw Invalid_input_error("maximum_control_points must be at least 4");
  if (curves.types.size() != curves.polylines.size())
    throw Invalid_input_error("fit_parametric_curves: one type per polyline is needed");

  Fitting_settings settings;
  settings.spacing = average_spacing;
  settings.tolerance = tolerance * average_spacing;
  settings.corner_cosine = std::cos(corner * pi / 180.0);
  settings.window = 4 * average_spacing;
  settings.maximum_control_points = std::size_t(control);

  std::vector<std::vector<V3>> polylines;
  polylines.reserve(curves.polylines.size());
  for (std::size_t i = 0; i < curves.polylines.size(); ++i) {
    std::vector<V3> p;
    bool distinct = false;
    for (const auto& q : curves.polylines[i]) {
      const V3 v = to_eigen(q);
      if (!v.allFinite())
        throw Invalid_input_error("polyline " + std::to_string(i) + " has a non-finite coordinate");
      distinct = distinct || (!p.empty() && !(v == p.front()));
      p.push_back(v);
    }
    if (!distinct)
      throw Invalid_input_error("polyline " + std::to_string(i) + " has fewer than two distinct vertices");
    polylines.push_back(std::move(p));
  }

  const Fitted_network fitted = fit_network(polylines, settings);

  Parametric_curve_network<GeomTraits> result;
  result.average_spacing = average_spacing;
  result.tolerance = settings.tolerance;
  for (const V3& j : fitted.junctions) result.junctions.push_back(to_point<GeomTraits>(j));
  for (const Fitted_segment& f : fitted.segments) {
    Segment s;
    s.polyline = f.polyline;
    s.feature_type = curves.types[f.polyline];
    s.source_junction = f.source_junction == none ? Segment::no_junction : f.source_junction;
    s.target_junction = f.target_junction == none ? Segment::no_junction : f.target_junction;
    // Ends at a junction are copies of the junction's point, so that they are identical.
    s.source = s.source_junction != Segment::no_junction ? result.junctions[s.source_junction]
                                                         : to_point<GeomTraits>(f.primitive.source);
    s.target = s.target_junction != Segment::no_junction ? result.junctions[s.target_junction]
                                                         : to_point<GeomTraits>(f.primitive.target);
    const Primitive& c = f.primitive;
    switch (c.kind) {
    case Kind::line:
      s.type = Parametric_curve_type::LINE;
      break;
    case Kind::arc:
      s.type = Parametric_curve_type::CIRCULAR_ARC;
      s.center = to_point<GeomTraits>(c.center);
      s.normal = typename GeomTraits::Vector_3(c.normal.x(), c.normal.y(), c.normal.z());
      s.radius = c.radius;
      s.angle = c.angle;
      if (c.source == c.target) s.target = s.source; // a full circle
      break;
    case Kind::spline:
      s.type = Parametric_curve_type::CUBIC_BSPLINE;
      for (const V3& p : c.control) s.control_points.push_back(to_point<GeomTraits>(p));
      s.control_points.front() = s.source;
      s.control_points.back() = s.target;
      for (double u : c.knots) s.knots.push_back(u);
      break;
    }
    s.fitting_error = f.error;
    s.number_of_vertices = f.points.size();
    s.number_of_outliers = f.outliers;
    result.segments.push_back(std::move(s));
  }
  return result;
}

} // namespace Feature_curves
} // namespace CGAL

#endif // CGAL_FEATURE_CURVES_FIT_PARAMETRIC_CURVES_H
