// SPDX-License-Identifier: GPL-3.0-or-later
// Phase 1: principal curvatures and directions of every point by jet fitting.
#ifndef CGAL_FEATURE_CURVES_COMPUTE_PRINCIPAL_CURVATURES_H
#define CGAL_FEATURE_CURVES_COMPUTE_PRINCIPAL_CURVATURES_H

#include <CGAL/Feature_curves/Detection_parameters.h>
#include <CGAL/Feature_curves/Invalid_input_error.h>
#include <CGAL/Feature_curves/Principal_curvatures.h>
#include <CGAL/Feature_curves/internal/Curvature_estimation.h>
#include <CGAL/Feature_curves/internal/Progress.h>
#include <CGAL/Feature_curves/internal/Resolve_parameters.h>
#include <CGAL/Feature_curves/internal/User_input.h>
#include <CGAL/Feature_curves/parameters.h>

#include <CGAL/tags.h>

#include <functional>
#include <string>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Feature_curves {
namespace internal {

template <class NP>
std::function<bool(double)> callback_of(const NP& np)
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  // A copy: CGAL 5.5's choose_parameter may hand out a reference to a temporary.
  return choose_parameter(get_parameter(np, CGAL::internal_np::callback), std::function<bool(double)>());
}

inline void check_fit_parameters(const Detection_parameters& p)
{
  if (!(p.degree_fitting >= 2 && p.degree_fitting <= 4 && p.degree_monge >= 2 && p.degree_monge <= p.degree_fitting))
    throw Invalid_input_error("parameters: degree_fitting must be in [2, 4] and degree_monge in [2, degree_fitting], got " +
                              std::to_string(p.degree_fitting) + " and " + std::to_string(p.degree_monge));
  if (p.number_of_neighbors < jet_coefficients(p.degree_fitting) || p.scale_neighbors < 1)
    throw Invalid_input_error("parameters: number_of_neighbors " + std::to_string(p.number_of_neighbors) +
                              " and scale_neighbors " + std::to_string(p.scale_neighbors) +
                              " do not come from resolve_detection_parameters()");
}

} // namespace internal

/*!
  \ingroup PkgFeatureCurvesAlgorithms
  Phase 1: estimates the principal curvatures and directions of every point by
  fitting a jet to its `k` nearest neighbours, and orients the normals
  consistently.  The neighbour search and the fitter are models of
  `NeighborSearch` and `JetFitter`, chosen by the named parameters
  `neighbor_search` and `jet_fitter`: by default the package's own
  (`Point_kd_tree_search`, an exact k-d tree, and `Quadric_jet_fitter`, a
  degree-2 least-squares jet, which fits higher degrees with
  `CGAL::Monge_via_jet_fitting`), otherwise CGAL's
  (`Orthogonal_neighbor_search` and `Monge_jet_fitter`).

  \tparam ConcurrencyTag `CGAL::Sequential_tag`, `CGAL::Parallel_tag` or
  `CGAL::Parallel_if_available_tag`; all give the same values.
  \tparam PointRange a range of items that `point_map` maps to `Point_3`.

  \param points the input points
  \param np \fcBothKindsOfNamedParameters:
  \cgalNamedParamsBegin
    \fcNamedParamsPhaseOne
    \fcNamedParamCallbackComputation
  \cgalNamedParamsEnd

  \returns one `Principal_curvatures<GeomTraits>` per input point, in input
  order, where `GeomTraits` is the type of `geom_traits`: by default the
  kernel of the points of `point_map` (`CGAL::Kernel_traits<Point_3>::Kernel`).
  Exact duplicates of a point get the values of its first occurrence.
  \throws Invalid_input_error on empty input, non-finite coordinates or normals,
  fewer distinct points than the jet needs, or parameters out of range.
*/
template <class ConcurrencyTag = CGAL::Parallel_if_available_tag, class PointRange,
          class NP = CGAL::parameters::Default_named_parameters
#ifndef DOXYGEN_RUNNING
          , class = std::enable_if_t<!std::is_same<NP, Detection_parameters>::value>
#endif
          >
#ifdef DOXYGEN_RUNNING
std::vector<Principal_curvatures<GeomTraits>>
#else
std::vector<Principal_curvatures<typename internal::Input_traits<PointRange, NP>::Geom_traits>>
#endif
compute_principal_curvatures(const PointRange& points, const NP& np = CGAL::parameters::default_values())
{
  typedef typename internal::Input_traits<PointRange, NP>::Geom_traits GT;
  Detection_parameters parameters;
  bool adaptive = true;
  internal::resolve_fit(np, parameters, adaptive);
  const auto input = internal::read_distinct_input<ConcurrencyTag>(points, np);
  internal::check_enough_points(input.points().size(), parameters.degree_fitting);
  internal::Progress progress(internal::callback_of(np));
  std::vector<Principal_curvatures<GT>> curvatures;
  if (!internal::estimate_curvatures<ConcurrencyTag>(
        input.points(), adaptive, input.normals(), progress, 0.0, 1.0, parameters,
        [&](Detection_parameters& p) { internal::resolve_lengths(np, p); }, curvatures,
        internal::estimation_models_of(np)))
    return {};
  return internal::on_input_points(curvatures, input.input);
}

/*!
  \ingroup PkgFeatureCurvesAlgorithms
  Phase 1 with the parameters of `resolve_detection_parameters()` on the same
  points: the same values as the call above with the named parameters that
  resolved them, without measuring the scale again.

  \param points the input points
  \param parameters the output of `resolve_detection_parameters()` on `points`
  \returns as the call above.
  \param np optional named parameters (the others are taken from `parameters`):
  \cgalNamedParamsBegin
    \fcNamedParamsInput
    \fcParamNBegin{neighbor_search}
      \cgalParamDescription{as in the call above}
      \cgalParamType{a model of `NeighborSearch`}
      \cgalParamDefault{`Point_kd_tree_search()`}
    \cgalParamNEnd
    \fcParamNBegin{jet_fitter}
      \cgalParamDescription{as in the call above}
      \cgalParamType{a model of `JetFitter`}
      \cgalParamDefault{`Quadric_jet_fitter()`}
    \cgalParamNEnd
    \fcNamedParamCallbackComputation
  \cgalNamedParamsEnd
*/
template <class ConcurrencyTag = CGAL::Parallel_if_available_tag, class PointRange,
          class NP = CGAL::parameters::Default_named_parameters>
#ifdef DOXYGEN_RUNNING
std::vector<Principal_curvatures<GeomTraits>>
#else
std::vector<Principal_curvatures<typename internal::Input_traits<PointRange, NP>::Geom_traits>>
#endif
compute_principal_curvatures(const PointRange& points, const Detection_parameters& parameters,
                             const NP& np = CGAL::parameters::default_values())
{
  typedef typename internal::Input_traits<PointRange, NP>::Geom_traits GT;
  internal::check_fit_parameters(parameters);
  const auto input = internal::read_distinct_input<ConcurrencyTag>(points, np);
  internal::check_enough_points(input.points().size(), parameters.degree_fitting);
  internal::Progress progress(internal::callback_of(np));
  std::vector<Principal_curvatures<GT>> curvatures;
  if (!internal::fit_curvatures<ConcurrencyTag>(input.points(), parameters, input.normals(), progress, curvatures,
                                                 internal::estimation_models_of(np)))
    return {};
  return internal::on_input_points(curvatures, input.input);
}

} // namespace Feature_curves
} // namespace CGAL

#endif // CGAL_FEATURE_CURVES_COMPUTE_PRINCIPAL_CURVATURES_H
