// Uses the installed package: the feature curves of a sampled cube, written in
// CGAL's polylines format to standard output's summary.  It must compile with
// nothing but the target Feature_curves::Feature_curves (C++17, CGAL, Eigen, TBB).
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Feature_curves/IO/write_polylines.h>
#include <CGAL/Feature_curves/detect_feature_curves.h>

#include <cstdlib>
#include <iostream>
#include <random>
#include <sstream>
#include <vector>

#ifndef CGAL_EIGEN3_ENABLED
#error "the target Feature_curves::Feature_curves must bring Eigen (CGAL::Eigen3_support)"
#endif

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;

int main()
{
  // 6000 points on the faces of the cube [-1, 1]^3.
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Kernel::Point_3> points;
  for (int i = 0; i < 6000; ++i) {
    double c[3] = {u(rng), u(rng), u(rng)};
    c[(i / 2) % 3] = i % 2 ? 1.0 : -1.0;
    points.emplace_back(c[0], c[1], c[2]);
  }

  //! [Use]
  namespace FC = CGAL::Feature_curves;
  const auto curves = FC::detect_feature_curves<CGAL::Parallel_if_available_tag>(points);
  std::size_t ridges = 0;
  for (FC::Feature_type t : curves.types) ridges += t == FC::Feature_type::RIDGE;
  //! [Use]
  std::ostringstream text;
  const bool written = FC::IO::write_polylines(text, curves.polylines);

#ifdef CGAL_LINKED_WITH_TBB
  std::cout << "TBB: ON\n";
#else
  std::cout << "TBB: OFF\n";
#endif
  std::cout << curves.size() << " curves, " << ridges << " ridges, " << curves.junctions.size() << " junctions\n";
  // The 12 convex edges of the cube are ridges.
  return written && !curves.empty() && ridges == curves.size() ? EXIT_SUCCESS : EXIT_FAILURE;
}
