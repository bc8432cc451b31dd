// The feature curves of fandisk (fandisk.off, from CGAL's data), a CAD part
// whose sharp edges are ridges and valleys that meet at corners.
//   fandisk_feature_curves [model.off|.xyz|.ply] [output.polylines.txt]
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Feature_curves/IO/write_polylines.h>
#include <CGAL/Feature_curves/detect_feature_curves.h>
#include <CGAL/IO/read_points.h>

#include <cstdlib>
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
  const std::string output = argc > 2 ? argv[2] : "fandisk.polylines.txt";

  std::vector<Point_3> points; // the vertices of the mesh
  if (!CGAL::IO::read_points(input, std::back_inserter(points)) || points.empty()) {
    std::cerr << "fandisk_feature_curves: cannot read points from '" << input
              << "' (scripts/setup.sh unpacks the models)" << std::endl;
    return EXIT_FAILURE;
  }

  const auto curves = FC::detect_feature_curves(points);

  std::size_t ridges = 0, valleys = 0;
  for (FC::Feature_type type : curves.types) {
    ridges += type == FC::Feature_type::RIDGE;
    valleys += type == FC::Feature_type::VALLEY;
  }
  const FC::Detection_statistics& s = curves.statistics;
  std::cout << s.input_points << " points, " << s.candidates << " candidates, " << s.feature_points
            << " feature points\n"
            << curves.size() << " polylines (" << ridges << " ridges, " << valleys << " valleys), "
            << curves.junctions.size() << " junctions, " << s.gaps_bridged << " gaps bridged, "
            << s.t_junctions << " T-junctions" << std::endl;

  if (!FC::IO::write_polylines(output, curves.polylines)) {
    std::cerr << "fandisk_feature_curves: cannot write '" << output << "'" << std::endl;
    return EXIT_FAILURE;
  }
  std::cout << "wrote " << output << std::endl;
  return EXIT_SUCCESS;
}
