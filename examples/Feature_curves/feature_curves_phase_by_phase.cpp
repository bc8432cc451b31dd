// The four phases one call at a time, as detect_feature_curves() chains them,
// with the default parameters written out, then the graph of the curves.  The user manual shows each phase
// from here; the pictures of its phases come from the files this writes.
//   feature_curves_phase_by_phase [points.off|.xyz|.ply OUTPUT_PREFIX]
// Without arguments it samples a cube and writes cube_grown.* and cube.*:
// PREFIX_grown.polylines.txt and PREFIX_grown.types after phase 3,
// PREFIX.polylines.txt and PREFIX.types after phase 4.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Feature_curves/Feature_curve_graph.h>
#include <CGAL/Feature_curves/IO/write_polylines.h>
#include <CGAL/Feature_curves/chain_feature_curves.h>
#include <CGAL/Feature_curves/compute_principal_curvatures.h>
#include <CGAL/Feature_curves/filter_feature_candidates.h>
#include <CGAL/Feature_curves/grow_feature_curves.h>
#include <CGAL/Feature_curves/select_feature_candidates.h>
#include <CGAL/IO/read_points.h>
#include <CGAL/compute_average_spacing.h>

#include <cstdlib>
#include <fstream>
#include <iostream>
#include <iterator>
#include <random>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef Kernel::Point_3 Point_3;
namespace FC = CGAL::Feature_curves;

// Points spread uniformly over the faces of the cube [-1, 1]^3.
std::vector<Point_3> sample_cube(std::size_t n)
{
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Point_3> points;
  for (std::size_t i = 0; i < n; ++i) {
    double c[3] = {u(rng), u(rng), u(rng)};
    c[(i / 2) % 3] = i % 2 ? 1.0 : -1.0;
    points.emplace_back(c[0], c[1], c[2]);
  }
  return points;
}

// The curves and, in a companion file, their types ("ridge" or "valley", one a line).
bool write_curves(const FC::Feature_curve_network<Kernel>& curves, const std::string& prefix)
{
  std::ofstream types(prefix + ".types");
  for (FC::Feature_type t : curves.types) types << (t == FC::Feature_type::RIDGE ? "ridge" : "valley") << '\n';
  types.close();
  return FC::IO::write_polylines(prefix + ".polylines.txt", curves.polylines) && !types.fail();
}

int main(int argc, char* argv[])
{
  std::vector<Point_3> points;
  std::string prefix = "cube";
  if (argc > 2) {
    prefix = argv[2];
    if (!CGAL::IO::read_points(argv[1], std::back_inserter(points)) || points.empty()) {
      std::cerr << "feature_curves_phase_by_phase: cannot read points from '" << argv[1] << "'" << std::endl;
      return EXIT_FAILURE;
    }
  } else {
    points = sample_cube(6000);
  }

  //! [Phase 1]
  // Phase 1: the curvatures of a jet fitted at each point, then the candidates:
  // the points whose dominant curvature exceeds +-0.5 / omega, omega being
  // 2.5 times the average spacing.
  const double spacing = CGAL::compute_average_spacing<CGAL::Sequential_tag>(points, 6);
  const double omega = 2.5 * spacing;
  const std::vector<FC::Principal_curvatures<Kernel>> curvatures = FC::compute_principal_curvatures(points);
  const std::vector<FC::Feature_type> candidates =
    FC::select_feature_candidates(curvatures, 0.5 / omega, -0.5 / omega);
  //! [Phase 1]

  //! [Phase 2]
  // Phase 2: keep the candidates whose neighbours among the candidates of their
  // type lie along a line (the oriented ellipsoid, delta = 3 omega).
  const std::vector<FC::Feature_type> features =
    FC::filter_feature_candidates(points, curvatures, candidates, CGAL::parameters::neighbor_radius(omega));
  //! [Phase 2]

  //! [Phase 3]
  // Phase 3: grow polylines through the feature points, in steps of omega.
  FC::Feature_curve_network<Kernel> curves =
    FC::grow_feature_curves(points, curvatures, features, CGAL::parameters::neighbor_radius(omega));
  //! [Phase 3]
  const std::size_t grown = curves.size();
  if (!write_curves(curves, prefix + "_grown")) return EXIT_FAILURE;

  //! [Phase 4]
  // Phase 4: bridge gaps, join corners and T-junctions, drop short isolated curves.
  FC::chain_feature_curves(curves, CGAL::parameters::neighbor_radius(omega));
  //! [Phase 4]
  if (!write_curves(curves, prefix)) return EXIT_FAILURE;

  //! [Graph]
  // The graph of the curves: each junction's degree, kind and curves, and the
  // junction at each end of each curve (none at a free end).
  const FC::Feature_curve_graph graph = FC::make_feature_curve_graph(curves);
  std::size_t corners = 0, free_ends = 0;
  for (const FC::Feature_curve_graph::Junction& junction : graph.junctions)
    corners += junction.kind == FC::Junction_kind::CORNER;
  for (const auto& ends : graph.curve_ends) free_ends += !ends[0] + !ends[1];
  //! [Graph]

  std::size_t number_of_candidates = 0, number_of_features = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    number_of_candidates += candidates[i] != FC::Feature_type::NONE;
    number_of_features += features[i] != FC::Feature_type::NONE;
  }
  std::cout << points.size() << " points, omega " << omega << ": " << number_of_candidates << " candidates, "
            << number_of_features << " feature points, " << grown << " grown polylines, " << curves.size()
            << " curves and " << curves.junctions.size() << " junctions after chaining (" << corners
            << " corners), " << free_ends << " free curve ends" << std::endl;
  std::cout << "wrote " << prefix << "_grown.polylines.txt, " << prefix << ".polylines.txt and their .types"
            << std::endl;
  return grown > 0 && !curves.empty() ? EXIT_SUCCESS : EXIT_FAILURE;
}
