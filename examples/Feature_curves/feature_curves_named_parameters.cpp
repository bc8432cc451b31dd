// Named parameters: points with normals stored as pairs, read through CGAL's
// property maps, and the package's own parameters, among which the growing
// sphere of Pang & Pang instead of the default ellipsoid for phase 2; then
// the same detection with CGAL's neighbour search and jet fitter in phase 1.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Feature_curves/Growing_sphere_neighborhood.h>
#include <CGAL/Feature_curves/Monge_jet_fitter.h>
#include <CGAL/Feature_curves/Orthogonal_neighbor_search.h>
#include <CGAL/Feature_curves/detect_feature_curves.h>
#include <CGAL/Feature_curves/parameters.h>
#include <CGAL/property_map.h>

#include <cstdlib>
#include <iostream>
#include <random>
#include <utility>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef Kernel::Point_3 Point_3;
typedef Kernel::Vector_3 Vector_3;
typedef std::pair<Point_3, Vector_3> Point_with_normal;

// A step, y in [-1, 1]: the floor z = 0 for x < 0, a wall x = 0 up to z = 0.5,
// the top z = 0.5 for x > 0, with upward normals.  The top edge of the wall is
// convex (a ridge), its foot concave (a valley).
std::vector<Point_with_normal> sample_step(std::size_t n)
{
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Point_with_normal> points;
  for (std::size_t i = 0; i < n; ++i) {
    const double y = 2 * u(rng) - 1, area = 5 * u(rng); // floor 2, wall 1, top 2
    if (area < 2) points.emplace_back(Point_3(-u(rng), y, 0.0), Vector_3(0, 0, 1));
    else if (area < 3) points.emplace_back(Point_3(0.0, y, 0.5 * u(rng)), Vector_3(-1, 0, 0));
    else points.emplace_back(Point_3(u(rng), y, 0.5), Vector_3(0, 0, 1));
  }
  return points;
}

int main()
{
  const std::vector<Point_with_normal> points = sample_step(8000);

  //! [Parameters]
  namespace FC = CGAL::Feature_curves;
  const auto curves = FC::detect_feature_curves(
    points,
    FC::parameters::combine(
      CGAL::parameters::point_map(CGAL::First_of_pair_property_map<Point_with_normal>())
        .normal_map(CGAL::Second_of_pair_property_map<Point_with_normal>()),
      FC::parameters::neighborhood_policy(FC::Growing_sphere_neighborhood()),
      FC::parameters::number_of_neighbors(30),
      FC::parameters::correlation_threshold(0.7),
      FC::parameters::minimum_curve_length(0.5)));
  //! [Parameters]

  std::size_t ridges = 0, valleys = 0;
  for (FC::Feature_type type : curves.types) {
    ridges += type == FC::Feature_type::RIDGE;
    valleys += type == FC::Feature_type::VALLEY;
  }
  std::cout << curves.size() << " feature curves: " << ridges << " ridges, " << valleys << " valleys"
            << " (omega " << curves.statistics.parameters.neighbor_radius << ")" << std::endl;

  //! [CGAL models]
  const auto with_cgal = FC::detect_feature_curves(
    points, FC::parameters::combine(CGAL::parameters::point_map(CGAL::First_of_pair_property_map<Point_with_normal>()),
                                    FC::parameters::neighbor_search(FC::Orthogonal_neighbor_search()),
                                    FC::parameters::jet_fitter(FC::Monge_jet_fitter())));
  //! [CGAL models]
  std::cout << "with CGAL's search and fitter: " << with_cgal.size() << " feature curves" << std::endl;
  return ridges > 0 && valleys > 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
