// Lines, circular arcs and cubic B-splines fitted to the feature curves of
// fandisk (fandisk.off, from CGAL's data) with fit_parametric_curves(), then
// sampled back into polylines for viewers.
//   fit_parametric_curves [model.off|.xyz|.ply [OUTPUT_PREFIX]]
// writes PREFIX.polylines.txt (one polyline per segment) and PREFIX.types
// (the ridge or valley of each segment); the prefix is fandisk_parametric
// by default.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Feature_curves/IO/write_polylines.h>
#include <CGAL/Feature_curves/detect_feature_curves.h>
#include <CGAL/Feature_curves/fit_parametric_curves.h>
#include <CGAL/IO/read_points.h>

#include <cstdlib>
#include <fstream>
#include <iostream>
#include <iterator>
#include <string>
#include <vector>

#ifndef FEATURE_CURVES_MODELS_DIR
#define FEATURE_CURVES_MODELS_DIR "."
#endif

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef Kernel::Point_3 Point_3;
namespace FC = CGAL::Feature_curves;

int main(int argc, char* argv[])
{
  const std::string input = argc > 1 ? argv[1] : FEATURE_CURVES_MODELS_DIR "/fandisk.off";
  const std::string prefix = argc > 2 ? argv[2] : "fandisk_parametric";

  std::vector<Point_3> points;
  if (!CGAL::IO::read_points(input, std::back_inserter(points)) || points.empty()) {
    std::cerr << "fit_parametric_curves: cannot read points from '" << input
              << "' (scripts/setup.sh unpacks the models)" << std::endl;
    return EXIT_FAILURE;
  }

  //! [Fit]
  const FC::Feature_curve_network<Kernel> curves = FC::detect_feature_curves(points);
  const double spacing = curves.statistics.parameters.average_spacing; // the unit of the tolerance
  const FC::Parametric_curve_network<Kernel> fitted = FC::fit_parametric_curves(
    curves, spacing,
    FC::parameters::combine(FC::parameters::fitting_tolerance(2.0), FC::parameters::corner_angle(45.0)));
  //! [Fit]

  //! [Segments]
  std::size_t lines = 0, arcs = 0, circles = 0, splines = 0;
  for (const FC::Parametric_segment<Kernel>& segment : fitted.segments) {
    switch (segment.type) {
    case FC::Parametric_curve_type::LINE:
      ++lines; // from segment.source to segment.target
      break;
    case FC::Parametric_curve_type::CIRCULAR_ARC:
      ++(segment.is_closed() ? circles : arcs); // segment.center, normal, radius, angle
      break;
    case FC::Parametric_curve_type::CUBIC_BSPLINE:
      ++splines; // segment.control_points on segment.knots
      break;
    }
  }
  std::cout << curves.size() << " polylines fitted with " << fitted.size() << " segments: " << lines << " lines, "
            << arcs << " arcs, " << circles << " circles, " << splines << " B-splines, meeting at "
            << fitted.junctions.size() << " junctions" << std::endl;
  //! [Segments]
  if (fitted.empty()) {
    std::cerr << "fit_parametric_curves: no segment fitted" << std::endl;
    return EXIT_FAILURE;
  }

  //! [Sample]
  // Vertices at most one spacing apart; segments that meet share the end point.
  const FC::Feature_curve_network<Kernel> sampled = fitted.sample(spacing);
  //! [Sample]
  std::ofstream types(prefix + ".types");
  for (FC::Feature_type t : sampled.types) types << (t == FC::Feature_type::RIDGE ? "ridge" : "valley") << '\n';
  types.close();
  if (!FC::IO::write_polylines(prefix + ".polylines.txt", sampled.polylines) || types.fail()) {
    std::cerr << "fit_parametric_curves: cannot write '" << prefix << ".polylines.txt' or '" << prefix << ".types'"
              << std::endl;
    return EXIT_FAILURE;
  }
  std::cout << "wrote " << prefix << ".polylines.txt and " << prefix << ".types" << std::endl;
  return EXIT_SUCCESS;
}
