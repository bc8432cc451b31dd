// The feature curves of the Stanford bunny (bunny00.off, from CGAL's data),
// read into a CGAL::Point_set_3, with the default parameters.
//   bunny_feature_curves [model.off|.xyz|.ply] [output.polylines.txt]
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Feature_curves/IO/write_polylines.h>
#include <CGAL/Feature_curves/detect_feature_curves.h>
#include <CGAL/Point_set_3.h>
#include <CGAL/Point_set_3/IO.h>

#include <cstdlib>
#include <iostream>
#include <string>

#ifndef FEATURE_CURVES_MODELS_DIR
#define FEATURE_CURVES_MODELS_DIR "."
#endif

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef CGAL::Point_set_3<Kernel::Point_3, Kernel::Vector_3> Point_set;
namespace FC = CGAL::Feature_curves;

int main(int argc, char* argv[])
{
  const std::string input = argc > 1 ? argv[1] : FEATURE_CURVES_MODELS_DIR "/bunny00.off";
  const std::string output = argc > 2 ? argv[2] : "bunny00.polylines.txt";

  Point_set points; // its normals, if the file has any, orient the curvatures
  if (!CGAL::IO::read_point_set(input, points) || points.empty()) {
    std::cerr << "bunny_feature_curves: cannot read points from '" << input
              << "' (scripts/setup.sh unpacks the models)" << std::endl;
    return EXIT_FAILURE;
  }

  const auto curves = FC::detect_feature_curves(points);

  std::size_t ridges = 0;
  for (FC::Feature_type type : curves.types) ridges += type == FC::Feature_type::RIDGE;
  const FC::Detection_statistics& s = curves.statistics;
  std::cout << s.input_points << " points, " << s.candidates << " candidates, " << s.feature_points
            << " feature points\n"
            << curves.size() << " polylines (" << ridges << " ridges, " << curves.size() - ridges
            << " valleys), " << curves.junctions.size() << " junctions" << std::endl;

  if (!FC::IO::write_polylines(output, curves.polylines)) {
    std::cerr << "bunny_feature_curves: cannot write '" << output << "'" << std::endl;
    return EXIT_FAILURE;
  }
  std::cout << "wrote " << output << std::endl;
  return EXIT_SUCCESS;
}
