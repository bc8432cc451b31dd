// Per-point results written to property maps, on a std::vector of points and
// on a CGAL::Point_set_3.  The key of every output map (candidate_map,
// feature_point_map, principal_curvatures_map) is the item of the point range,
// as it is for point_map: an index of a Point_set_3, but a point of a
// std::vector<Point_3>, which cannot key a vector of results.  A vector of
// points is therefore passed as a range of indices, with the points as its
// point_map, and the results land in vectors indexed like the points.
//   feature_curves_point_maps [model.off|.xyz|.ply]
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Feature_curves/detect_feature_curves.h>
#include <CGAL/Feature_curves/parameters.h>
#include <CGAL/IO/read_points.h>
#include <CGAL/Point_set_3.h>
#include <CGAL/Point_set_3/IO.h>
#include <CGAL/property_map.h>

#include <cstdlib>
#include <iostream>
#include <iterator>
#include <numeric>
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
  std::vector<Point_3> points;
  CGAL::Point_set_3<Point_3> point_set;
  if (!CGAL::IO::read_points(input, std::back_inserter(points)) || points.empty() ||
      !CGAL::IO::read_point_set(input, point_set)) {
    std::cerr << "feature_curves_point_maps: cannot read points from '" << input << "'" << std::endl;
    return EXIT_FAILURE;
  }

  //! [Vector]
  // The range is the indices 0 .. n-1; point_map reads points[i].
  std::vector<std::size_t> indices(points.size());
  std::iota(indices.begin(), indices.end(), std::size_t(0));
  std::vector<FC::Principal_curvatures<Kernel>> curvatures(points.size());
  std::vector<FC::Feature_type> candidates(points.size()), features(points.size());
  const auto curves = FC::detect_feature_curves(
    indices, FC::parameters::combine(CGAL::parameters::point_map(CGAL::make_property_map(points)),
                                     FC::parameters::principal_curvatures_map(CGAL::make_property_map(curvatures)),
                                     FC::parameters::candidate_map(CGAL::make_property_map(candidates)),
                                     FC::parameters::feature_point_map(CGAL::make_property_map(features))));
  // features[i] is now the type of points[i] after phase 2.
  //! [Vector]

  //! [Point set]
  // The items of a Point_set_3 are its indices: its own property maps serve.
  auto feature = point_set.add_property_map<FC::Feature_type>("feature", FC::Feature_type::NONE).first;
  const auto curves_of_set = FC::detect_feature_curves(point_set, FC::parameters::feature_point_map(feature));
  //! [Point set]

  // Both ways read the same points: the same curves and the same labels.
  std::size_t feature_points = 0, differing = 0, i = 0;
  for (auto index : point_set) {
    feature_points += features[i] != FC::Feature_type::NONE;
    differing += feature[index] != features[i];
    ++i;
  }
  std::cout << curves.size() << " feature curves, " << feature_points << " feature points of " << points.size()
            << "; the point set gives " << curves_of_set.size() << " curves, " << differing
            << " points labelled otherwise" << std::endl;
  const bool same = curves.polylines == curves_of_set.polylines && differing == 0;
  return feature_points > 0 && !curves.empty() && same ? EXIT_SUCCESS : EXIT_FAILURE;
}
