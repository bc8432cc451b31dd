// The feature curves of the armadillo (armadillo.off, from CGAL's data), an
// organic shape, with a progress report through the `callback` parameter.
//   armadillo_feature_curves [model.off|.xyz|.ply] [output.polylines.txt]
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Feature_curves/IO/write_polylines.h>
#include <CGAL/Feature_curves/detect_feature_curves.h>
#include <CGAL/IO/read_points.h>

#include <cstdlib>
#include <functional>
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
  const std::string input = argc > 1 ? argv[1] : FEATURE_CURVES_MODELS_DIR "/armadillo.off";
  const std::string output = argc > 2 ? argv[2] : "armadillo.polylines.txt";

  std::vector<Point_3> points; // the vertices of the mesh
  if (!CGAL::IO::read_points(input, std::back_inserter(points)) || points.empty()) {
    std::cerr << "armadillo_feature_curves: cannot read points from '" << input
              << "' (scripts/setup.sh unpacks the models)" << std::endl;
    return EXIT_FAILURE;
  }

  // Called with the advancement in [0, 1], from a worker thread when the run
  // is parallel; returning false would stop the run.
  int reported = -1;
  const std::function<bool(double)> progress = [&](double advancement) {
    const int percent = int(advancement * 100);
    if (percent / 25 != reported / 25) std::cout << "  " << percent << "%" << std::endl;
    reported = percent;
    return true;
  };
  const auto curves = FC::detect_feature_curves(points, CGAL::parameters::callback(progress));

  std::size_t ridges = 0;
  for (FC::Feature_type type : curves.types) ridges += type == FC::Feature_type::RIDGE;
  const FC::Detection_statistics& s = curves.statistics;
  std::cout << s.input_points << " points, " << s.candidates << " candidates, " << s.feature_points
            << " feature points\n"
            << curves.size() << " polylines (" << ridges << " ridges, " << curves.size() - ridges
            << " valleys), " << curves.junctions.size() << " junctions\n"
            << "phases: " << s.phase_seconds[0] << " + " << s.phase_seconds[1] << " + " << s.phase_seconds[2]
            << " + " << s.phase_seconds[3] << " s" << std::endl;

  if (!FC::IO::write_polylines(output, curves.polylines)) {
    std::cerr << "armadillo_feature_curves: cannot write '" << output << "'" << std::endl;
    return EXIT_FAILURE;
  }
  std::cout << "wrote " << output << std::endl;
  return EXIT_SUCCESS;
}
