// SPDX-License-Identifier: GPL-3.0-or-later
// The output of the package: feature curves as polylines, with their types.
#ifndef CGAL_FEATURE_CURVES_FEATURE_CURVE_NETWORK_H
#define CGAL_FEATURE_CURVES_FEATURE_CURVE_NETWORK_H

#include <CGAL/Feature_curves/Detection_parameters.h>
#include <CGAL/Feature_curves/Principal_curvatures.h>

#include <cstddef>
#include <vector>

namespace CGAL {
namespace Feature_curves {

/// \ingroup PkgFeatureCurvesRef
/// Counts, timings and parameters of one run of `detect_feature_curves()`.
struct Detection_statistics
{
  std::size_t input_points = 0;    ///< points given
  std::size_t distinct_points = 0; ///< after merging exact duplicates
  std::size_t candidates = 0;      ///< phase 1: ridge and valley candidates
  std::size_t feature_points = 0;  ///< phase 2: candidates that passed the linearity test
  std::size_t grown_polylines = 0; ///< phase 3: polylines before chaining
  std::size_t gaps_bridged = 0;    ///< phase 4: pairs of ends joined
  std::size_t t_junctions = 0;     ///< phase 4: ends joined to the inside of a curve
  std::size_t short_curves_removed = 0; ///< phase 4: isolated curves shorter than the minimum
  double phase_seconds[4] = {0, 0, 0, 0}; ///< wall time of each phase
  bool interrupted = false;        ///< the callback stopped the run; the curves are then empty
  /// Every parameter as the run used it: the scale measured and the defaults resolved.
  Detection_parameters parameters;
};

/*!
  \ingroup PkgFeatureCurvesRef
  Feature curves as a graph: polyline `i` is `polylines[i]`, of type
  `types[i]`.  Curves that meet (at a bridged gap, a T-junction or a corner
  where three creases meet) share the identical point as an end point, and
  `junctions` lists the points where three or more curve ends meet.  A closed
  curve has `front() == back()`, and brings two ends to that point: a curve
  ending there makes a junction with it.  `make_feature_curve_graph()` gives
  the curves at each junction and the junctions at each curve's ends.
*/
template <class GeomTraits>
struct Feature_curve_network
{
  /// Point type of the vertices.
  typedef typename GeomTraits::Point_3 Point_3;
  /// One curve: its vertices in order.
  typedef std::vector<Point_3> Polyline;

  /// The curves.
  std::vector<Polyline> polylines;
  /// The type of each curve, `Feature_type::RIDGE` or `Feature_type::VALLEY`.
  std::vector<Feature_type> types;
  /// The points where three or more curve ends meet.
  std::vector<Point_3> junctions;
  /// Counts and timings of the run that found the curves.
  Detection_statistics statistics;

  /// The number of curves.
  std::size_t size() const { return polylines.size(); }
  /// Whether there is no curve.
  bool empty() const { return polylines.empty(); }
};

} // namespace Feature_curves
} // namespace CGAL

#endif // CGAL_FEATURE_CURVES_FEATURE_CURVE_NETWORK_H
