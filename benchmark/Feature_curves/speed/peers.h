// The peers of the speed benchmark, run on the same clouds as the detector:
//  - CGAL's Voronoi covariance measure: compute_vcm + vcm_is_on_feature_edge,
//    with the radii of the accuracy evaluation (offset radius 12 s,
//    convolution radius 3 s, threshold 0.10; s = compute_average_spacing(points, 6));
//  - the plain sequential loop that phase 1 replaces: CGAL's kd-tree,
//    Orthogonal_k_neighbor_search (k = 24) at every point, and
//    Monge_via_jet_fitting (degree 2, Monge degree 2) on the neighbours.
#ifndef FEATURE_CURVES_SPEED_PEERS_H
#define FEATURE_CURVES_SPEED_PEERS_H

#include <CGAL/Monge_via_jet_fitting.h>
#include <CGAL/Orthogonal_k_neighbor_search.h>
#include <CGAL/Search_traits_3.h>
#include <CGAL/compute_average_spacing.h>
#include <CGAL/vcm_estimate_edges.h>

#include <array>
#include <cstddef>
#include <vector>

namespace feature_curves_speed {

// The parameters of the accuracy evaluation (evaluate_accuracy.cpp, tuned_vcm).
struct Vcm_settings
{
  double offset_radius = 12.0;     // in s
  double convolution_radius = 3.0; // in s
  double threshold = 0.10;
};

// s as the accuracy evaluation computes it (not part of the VCM's timing).
template <class Point_3>
double average_spacing(const std::vector<Point_3>& points)
{
  return CGAL::compute_average_spacing<CGAL::Sequential_tag>(points, 6);
}

// The number of points that the VCM flags as on a feature edge.
template <class Point_3>
std::size_t vcm_feature_points(const std::vector<Point_3>& points, double spacing,
                               const Vcm_settings& settings = Vcm_settings())
{
  std::vector<std::array<double, 6>> covariance;
  CGAL::compute_vcm(points, covariance, settings.offset_radius * spacing, settings.convolution_radius * spacing);
  std::size_t flagged = 0;
  for (std::size_t i = 0; i < points.size(); ++i)
    flagged += CGAL::vcm_is_on_feature_edge(covariance[i], settings.threshold) ? 1 : 0;
  return flagged;
}

// What the Monge loop keeps of each fit.
template <class Kernel>
struct Monge_result
{
  typename Kernel::FT k1 = 0, k2 = 0; // CGAL's convention: k1 >= k2
  typename Kernel::Vector_3 d1, d2, normal;
};

// One sequential pass: k-neighbour search and a jet fit at every point.  The
// tree is built inside (its cost belongs to the loop).
template <class Kernel>
void monge_loop(const std::vector<typename Kernel::Point_3>& points, std::size_t k,
                std::vector<Monge_result<Kernel>>& out)
{
  typedef CGAL::Search_traits_3<Kernel> Traits;
  typedef CGAL::Orthogonal_k_neighbor_search<Traits> Search;
  typedef typename Search::Tree Tree;
  typedef CGAL::Monge_via_jet_fitting<Kernel> Fitter;

  Tree tree(points.begin(), points.end());
  tree.build();
  out.resize(points.size());
  std::vector<typename Kernel::Point_3> neighborhood;
  neighborhood.reserve(k);
  for (std::size_t i = 0; i < points.size(); ++i) {
    Search search(tree, points[i], unsigned(k));
    neighborhood.clear();
    for (auto it = search.begin(); it != search.end(); ++it) neighborhood.push_back(it->first);
    Fitter fitter;
    const typename Fitter::Monge_form m = fitter(neighborhood.begin(), neighborhood.end(), 2, 2);
    out[i].k1 = m.principal_curvatures(0);
    out[i].k2 = m.principal_curvatures(1);
    out[i].d1 = m.maximal_principal_direction();
    out[i].d2 = m.minimal_principal_direction();
    out[i].normal = m.normal_direction();
  }
}

} // namespace feature_curves_speed

#endif // FEATURE_CURVES_SPEED_PEERS_H
