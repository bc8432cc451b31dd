// SPDX-License-Identifier: GPL-3.0-or-later
// The output of fit_parametric_curves(): parametric segments and their junctions.
#ifndef CGAL_FEATURE_CURVES_PARAMETRIC_CURVE_NETWORK_H
#define CGAL_FEATURE_CURVES_PARAMETRIC_CURVE_NETWORK_H

#include <CGAL/Feature_curves/Feature_curve_network.h>
#include <CGAL/Feature_curves/Invalid_input_error.h>
#include <CGAL/Feature_curves/Parametric_segment.h>

#include <CGAL/number_utils.h>

#include <cmath>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Feature_curves {

/*!
  \ingroup PkgFeatureCurvesParametric
  The result of `fit_parametric_curves()`: parametric segments and the
  junctions where they meet.  A junction is a point where segment ends meet:
  first the junctions of the input's graph (`make_feature_curve_graph()`),
  with the same indices; then points where polylines of the input shared an
  end point that the input lists at no junction; then where a polyline was
  split at a corner (or a closed loop opened to be fitted).  Every segment
  end at junction `j` is the identical point `junctions[j]`.

  \tparam GeomTraits a CGAL kernel, that of the points of the curves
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
    result.statistics.parameters.average_spacing = CGAL::to_double(average_spacing);
    return result;
  }
};

} // namespace Feature_curves
} // namespace CGAL

#endif // CGAL_FEATURE_CURVES_PARAMETRIC_CURVE_NETWORK_H
