// SPDX-License-Identifier: GPL-3.0-or-later
// fit_parametric_curves(): lines, circular arcs and cubic B-splines fitted to
// the polylines of a curve network, the junctions of its graph kept.
#ifndef CGAL_FEATURE_CURVES_FIT_PARAMETRIC_CURVES_H
#define CGAL_FEATURE_CURVES_FIT_PARAMETRIC_CURVES_H

#include <CGAL/Feature_curves/Feature_curve_graph.h>
#include <CGAL/Feature_curves/Feature_curve_network.h>
#include <CGAL/Feature_curves/Invalid_input_error.h>
#include <CGAL/Feature_curves/Parametric_curve_network.h>
#include <CGAL/Feature_curves/Parametric_segment.h>
#include <CGAL/Feature_curves/Default_parameters.h>
#include <CGAL/Feature_curves/internal/Parameter_value.h>
#include <CGAL/Feature_curves/internal/parametric/Network_fit.h>
#include <CGAL/Feature_curves/internal/parametric/Point_conversion.h>
#include <CGAL/Feature_curves/parameters.h>

#include <CGAL/Named_function_parameters.h>

#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

namespace CGAL {
namespace Feature_curves {

/// \cond SKIP_IN_MANUAL
namespace internal {
namespace parametric {

// The settings of the fit: the named parameters of `np` (or their defaults),
// checked, the lengths in the unit of the data.
template <class NP>
Fitting_settings fitting_settings(const NP& np, double average_spacing)
{
  if (!(average_spacing > 0) || !std::isfinite(average_spacing))
    throw Invalid_input_error("fit_parametric_curves: average_spacing must be a positive finite length");
  const double tolerance = parameter_value(np, internal_np::fitting_tolerance, Default_parameters::fitting_tolerance);
  if (!(tolerance > 0) || !std::isfinite(tolerance))
    throw Invalid_input_error("fitting_tolerance must be positive and finite (in average spacings)");
  const double corner = parameter_value(np, internal_np::corner_angle, Default_parameters::corner_angle);
  if (!(corner > 0 && corner < 180))
    throw Invalid_input_error("corner_angle must be in (0, 180) degrees");
  const double control = parameter_value(np, internal_np::maximum_control_points,
                                         double(Default_parameters::maximum_control_points));
  if (!(control >= 4) || !std::isfinite(control))
    throw Invalid_input_error("maximum_control_points must be at least 4");
  Fitting_settings settings;
  settings.spacing = average_spacing;
  settings.tolerance = tolerance * average_spacing;
  settings.corner_cosine = std::cos(corner * pi / 180.0);
  settings.window = Default_parameters::corner_window * average_spacing;
  settings.maximum_control_points = std::size_t(control);
  return settings;
}

// The polylines as Eigen vectors; each must have finite coordinates and two
// distinct vertices.
template <class GeomTraits>
std::vector<std::vector<V3>> eigen_polylines(const Feature_curve_network<GeomTraits>& curves)
{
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
  return polylines;
}

// A fitted segment in the kernel of the network, of feature type `type`.  Its
// ends at a junction are copies of the junction's point, so that they are
// identical.
template <class GeomTraits>
Parametric_segment<GeomTraits> to_segment(const Fitted_segment& f, Feature_type type,
                                          const std::vector<typename GeomTraits::Point_3>& junctions)
{
  typedef Parametric_segment<GeomTraits> Segment;
  Segment s;
  s.polyline = f.polyline;
  s.feature_type = type;
  s.source_junction = f.source_junction == none ? Segment::no_junction : f.source_junction;
  s.target_junction = f.target_junction == none ? Segment::no_junction : f.target_junction;
  s.source = s.source_junction != Segment::no_junction ? junctions[s.source_junction]
                                                       : to_point<GeomTraits>(f.primitive.source);
  s.target = s.target_junction != Segment::no_junction ? junctions[s.target_junction]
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
  return s;
}

} // namespace parametric
} // namespace internal
/// \endcond

/*!
  \ingroup PkgFeatureCurvesAlgorithms
  Fits lines, circular arcs and cubic B-splines to the polylines of a curve
  network, keeping its junctions.

  Each polyline is split at its corners, where it turns by more than
  `corner_angle`, and each piece is fitted with the simplest of a line, a
  circular arc (a full circle for a closed curve) and a clamped cubic
  B-spline that lies within the tolerance of its vertices both ways, by
  robust least squares; a piece that only a B-spline fits is split into
  lines and arcs where its curvature changes, when each part then fits.  The
  junctions of the network, the corners and those splits are the junctions
  of the result: each is placed at the meeting point of its segments, and
  their ends are moved there, so that segments that met still meet, at one
  identical point.  \ref FeatureCurvesParametric "Parametric curves"
  describes the method and its rules.

  The topology of the network is that of its graph,
  `make_feature_curve_graph(curves)`, and the junctions of the result are
  numbered in this order:
  - first the graph's junctions, in its order: junction `j` of the result,
    for `j` below `curves.junctions.size()`, is junction `j` of the graph,
    re-placed.  A segment end at such a junction `j` is the end of a polyline
    that the graph puts at `j` (the source of its first segment, the target
    of its last, both for a closed polyline closing there) or the point where
    the graph has a polyline pass through `j` (the polyline is split there);
    every such end of the graph has one, so that
    `Parametric_curve_network::degree(j)` is the graph's degree of `j`.  No
    other segment end is at one of these junctions;
  - then the points where two or more polyline ends that the graph puts at
    no junction are the identical point (a closed polyline's two ends count
    once), in the order of the polylines: the junctions of a network that
    does not list them, made by hand;
  - then the corners and splits, along each polyline in the order of the
    polylines.

  \tparam GeomTraits the kernel of the network's points
  \tparam NamedParameters a sequence of named parameters of `CGAL::Feature_curves::parameters`
  \param curves the curve network, for example the result of `detect_feature_curves()`;
         every polyline needs two distinct vertices and one type; its `junctions`
         are those of its graph
  \param average_spacing the average spacing of the points the curves were
         detected on (`curves.statistics.parameters.average_spacing` after
         `detect_feature_curves()`), the unit of the tolerance
  \param np optional named parameters of `CGAL::Feature_curves::parameters`:
  \cgalNamedParamsBegin
    \fcParamNBegin{fitting_tolerance}
      \cgalParamDescription{the largest distance, both ways, between a fitted segment and its piece
        of polyline (outliers excepted), in average spacings; it should exceed about three times the
        noise of the vertices}
      \cgalParamType{`double`, positive}
      \cgalParamDefault{2}
    \cgalParamNEnd
    \fcParamNBegin{corner_angle}
      \cgalParamDescription{the turn, in degrees, above which a polyline is split at a corner}
      \cgalParamType{`double` in (0, 180)}
      \cgalParamDefault{45}
    \cgalParamNEnd
    \fcParamNBegin{maximum_control_points}
      \cgalParamDescription{the most control points a fitted B-spline may get}
      \cgalParamType{`std::size_t`, at least 4}
      \cgalParamDefault{50}
    \cgalParamNEnd
  \cgalNamedParamsEnd

  \returns the segments and their junctions; a segment's `fitting_error` may
  exceed the tolerance where moving its ends to the junctions bent it, or
  when no B-spline with up to `maximum_control_points` control points fits.
  \throws Invalid_input_error when `average_spacing` or a parameter is out of
  range, when the numbers of polylines and of types differ, when a polyline
  has fewer than two distinct vertices or a non-finite coordinate, or when
  `make_feature_curve_graph()` refuses the junctions of `curves`.
*/
// The declaration that the manual's page quotes, between these markers.
// [Signature]
template <class GeomTraits, class NamedParameters = CGAL::parameters::Default_named_parameters>
Parametric_curve_network<GeomTraits>
fit_parametric_curves(const Feature_curve_network<GeomTraits>& curves, double average_spacing,
                      const NamedParameters& np = CGAL::parameters::default_values())
// [Signature]
{
  using namespace internal::parametric;
  const Fitting_settings settings = fitting_settings(np, average_spacing);
  if (curves.types.size() != curves.polylines.size())
    throw Invalid_input_error("fit_parametric_curves: one type per polyline is needed");
  const std::vector<std::vector<V3>> polylines = eigen_polylines(curves);
  const Feature_curve_graph graph = make_feature_curve_graph(curves);
  std::vector<V3> graph_junctions;
  for (const auto& j : curves.junctions) graph_junctions.push_back(to_eigen(j));
  const Fitted_network fitted = fit_network(polylines, graph, graph_junctions, settings);

  Parametric_curve_network<GeomTraits> result;
  result.average_spacing = average_spacing;
  result.tolerance = settings.tolerance;
  for (const V3& j : fitted.junctions) result.junctions.push_back(to_point<GeomTraits>(j));
  for (const Fitted_segment& f : fitted.segments)
    result.segments.push_back(to_segment<GeomTraits>(f, curves.types[f.polyline], result.junctions));
  return result;
}

} // namespace Feature_curves
} // namespace CGAL

#endif // CGAL_FEATURE_CURVES_FIT_PARAMETRIC_CURVES_H
