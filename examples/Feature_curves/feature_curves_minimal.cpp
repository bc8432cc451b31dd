// The smallest use of the package: the feature curves of a sampled cube, with
// every parameter at its default, then with a few of them set.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Feature_curves/detect_feature_curves.h>
#include <CGAL/Feature_curves/parameters.h>
#include <CGAL/property_map.h>

#include <cstdlib>
#include <iostream>
#include <random>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef Kernel::Point_3 Point_3;

// Points spread uniformly over the surface of the cube [-1, 1]^3.
std::vector<Point_3> sample_cube(std::size_t n)
{
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Point_3> points;
  for (std::size_t i = 0; i < n; ++i) {
    double c[3] = {u(rng), u(rng), u(rng)};
    c[(i % 6) / 2] = i % 2 ? 1.0 : -1.0; // the face: axis and side
    points.emplace_back(c[0], c[1], c[2]);
  }
  return points;
}

int main()
{
  const std::vector<Point_3> points = sample_cube(6000);

  //! [Minimal]
  const auto curves = CGAL::Feature_curves::detect_feature_curves(points);
  std::cout << curves.size() << " feature curves" << std::endl;
  //! [Minimal]

  // The 12 edges of the cube are ridges; curves meet at its 8 corners.
  std::cout << curves.junctions.size() << " junctions" << std::endl;

  // With parameters: CGAL's (here point_map, the default made explicit) and
  // the package's.  CGAL 5.5's packs have a member for each of CGAL's
  // parameters only, so two of the package's cannot be chained with `.`
  // (`ridge_threshold(2.0).join_t_junctions(false)` does not compile): the
  // packs are joined with combine().
  //! [Combine]
  namespace FC = CGAL::Feature_curves;
  const auto tuned = FC::detect_feature_curves(
    points, FC::parameters::combine(CGAL::parameters::point_map(CGAL::Identity_property_map<Point_3>()),
                                    FC::parameters::ridge_threshold(2.0),
                                    FC::parameters::join_t_junctions(false)));
  std::cout << tuned.size() << " feature curves with a ridge threshold of 2 and no T-junctions" << std::endl;
  //! [Combine]
  return curves.empty() || tuned.empty() ? EXIT_FAILURE : EXIT_SUCCESS;
}
