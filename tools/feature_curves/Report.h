// The report of a run on the console: what each phase did, where the time
// went, and the fit.
#ifndef FEATURE_CURVES_TOOL_REPORT_H
#define FEATURE_CURVES_TOOL_REPORT_H

#include "Detection.h"
#include "Options.h"
#include "Types.h"

#include <iomanip>
#include <ostream>

namespace feature_curves_tool {

/// The line of the fit.
inline void report_fitting(std::ostream& out, const Fitting& f)
{
  const Parametric_counts c(f.network);
  out << "parametric " << f.network.size() << " segments (" << c.lines << " lines, " << c.arcs << " arcs, "
      << c.circles << " circles, " << c.bsplines << " B-splines), " << f.network.junctions.size()
      << " junctions, tolerance " << f.network.tolerance << ", " << std::fixed << std::setprecision(3)
      << f.seconds << " s" << std::defaultfloat << "\n";
}

/// What each phase did and where the time went.
inline void report(std::ostream& out, const Options& options, const Point_set& points, const Network& result)
{
  const fc::Detection_statistics& s = result.statistics;
  const Curve_counts counts(result);
  const double total = s.phase_seconds[0] + s.phase_seconds[1] + s.phase_seconds[2] + s.phase_seconds[3];
  out << "input     " << options.input << ": " << s.input_points << " points (" << s.distinct_points
      << " distinct), " << (points.has_normal_map() ? "with" : "without") << " normals\n"
      << "scale     average spacing " << s.parameters.average_spacing << ", k " << s.parameters.number_of_neighbors
      << ", omega " << s.parameters.neighbor_radius << ", ridge threshold " << s.parameters.ridge_threshold
      << ", valley threshold " << s.parameters.valley_threshold << "\n"
      << std::fixed << std::setprecision(3)
      << "phase 1   " << std::setw(8) << s.phase_seconds[0] << " s  curvatures: " << s.candidates
      << " candidates\n"
      << "phase 2   " << std::setw(8) << s.phase_seconds[1] << " s  linearity: " << s.feature_points
      << " feature points\n"
      << "phase 3   " << std::setw(8) << s.phase_seconds[2] << " s  growing: " << s.grown_polylines
      << " polylines\n"
      << "phase 4   " << std::setw(8) << s.phase_seconds[3] << " s  chaining: " << s.gaps_bridged
      << " gaps bridged, " << s.t_junctions << " T-junctions, " << s.short_curves_removed
      << " short curves removed\n"
      << "total     " << std::setw(8) << total << " s\n" << std::defaultfloat
      << "curves    " << result.polylines.size() << " polylines (" << counts.ridges << " ridges, "
      << counts.valleys << " valleys), " << result.junctions.size() << " junctions\n";
}

} // namespace feature_curves_tool

#endif // FEATURE_CURVES_TOOL_REPORT_H
