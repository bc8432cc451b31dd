// SPDX-License-Identifier: GPL-3.0-or-later
// The models of phase 1, a `NeighborSearch` and a `JetFitter`, as the named
// parameters choose them.
#ifndef CGAL_FEATURE_CURVES_INTERNAL_ESTIMATION_MODELS_H
#define CGAL_FEATURE_CURVES_INTERNAL_ESTIMATION_MODELS_H

#include <CGAL/Feature_curves/Point_kd_tree_search.h>
#include <CGAL/Feature_curves/Quadric_jet_fitter.h>
#include <CGAL/Feature_curves/parameters.h>

#include <type_traits>

namespace CGAL {
namespace Feature_curves {
namespace internal {

template <class NeighborSearch = Point_kd_tree_search, class JetFitter = Quadric_jet_fitter>
struct Estimation_models
{
  NeighborSearch search;
  JetFitter fitter;
};

// The models given by `neighbor_search` and `jet_fitter`, copied, or the defaults.
template <class NP>
auto estimation_models_of(const NP& np)
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  typedef std::decay_t<decltype(choose_parameter(get_parameter(np, internal_np::neighbor_search),
                                                 Point_kd_tree_search()))>
    Search;
  typedef std::decay_t<decltype(choose_parameter(get_parameter(np, internal_np::jet_fitter), Quadric_jet_fitter()))>
    Fitter;
  return Estimation_models<Search, Fitter>{
    choose_parameter(get_parameter(np, internal_np::neighbor_search), Point_kd_tree_search()),
    choose_parameter(get_parameter(np, internal_np::jet_fitter), Quadric_jet_fitter())};
}

} // namespace internal
} // namespace Feature_curves
} // namespace CGAL

#endif // CGAL_FEATURE_CURVES_INTERNAL_ESTIMATION_MODELS_H
