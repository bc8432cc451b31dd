// SPDX-License-Identifier: GPL-3.0-or-later
// The scale of a cloud measured, and every parameter of the detection
// resolved from it.
#ifndef CGAL_FEATURE_CURVES_RESOLVE_DETECTION_PARAMETERS_H
#define CGAL_FEATURE_CURVES_RESOLVE_DETECTION_PARAMETERS_H

#include <CGAL/Feature_curves/Detection_parameters.h>
#include <CGAL/Feature_curves/internal/Curvature_estimation.h>
#include <CGAL/Feature_curves/internal/Progress.h>
#include <CGAL/Feature_curves/internal/Resolve_parameters.h>
#include <CGAL/Feature_curves/internal/User_input.h>
#include <CGAL/Feature_curves/parameters.h>

#include <CGAL/tags.h>

namespace CGAL {
namespace Feature_curves {
namespace internal {

// The scale of the distinct points `input` into `p`, whose fit settings
// resolve_fit() has set, with the phase-1 models of `np`.
template <class ConcurrencyTag, class GeomTraits, class NP>
void measure_scale_of(const Distinct_input<GeomTraits>& input, bool adaptive, const NP& np, Detection_parameters& p)
{
  Progress silent;
  Neighbor_graph<GeomTraits> graph;
  const Same_side_rows<GeomTraits> same_side(input.points(), input.normals());
  measure_scale<ConcurrencyTag>(input.points(), adaptive, same_side, silent, graph, p, estimation_models_of(np));
}

// What a phase called on its own with named parameters uses: the scale is
// measured only when omega is not given (phases 2 to 4 need no other value
// of it).
template <class ConcurrencyTag, class PointRange, class NP>
Detection_parameters resolve_for_phase(const PointRange& points, const NP& np)
{
  Detection_parameters p;
  bool adaptive = true;
  resolve_fit(np, p, adaptive);
  if (!parameter_given(np, CGAL::internal_np::neighbor_radius)) {
    const auto input = read_distinct_input<ConcurrencyTag>(points, np);
    check_enough_points(input.points().size(), p.degree_fitting);
    measure_scale_of<ConcurrencyTag>(input, adaptive, np, p);
  }
  resolve_lengths(np, p);
  return p;
}

} // namespace internal

/*!
  \ingroup PkgFeatureCurvesAlgorithms
  Measures the scale of a cloud (its average spacing and its noise, on its
  distinct points) and resolves from it every parameter of the detection: the
  value the user gave, checked, or its default (`Default_parameters`).  Every
  phase function accepts the result, so that
  \code
  auto p = resolve_detection_parameters(points, np);
  auto curvatures = compute_principal_curvatures(points, p, np);
  auto candidates = select_feature_candidates(curvatures, p);
  auto features = filter_feature_candidates(points, curvatures, candidates, p, np);
  auto grown = grow_feature_curves(points, curvatures, features, p, np);
  auto curves = chain_feature_curves(points, candidates, grown, p, np);
  \endcode
  gives exactly the curves of `detect_feature_curves(points, np)`.

  \tparam ConcurrencyTag `CGAL::Sequential_tag`, `CGAL::Parallel_tag` or
  `CGAL::Parallel_if_available_tag`; all give the same values.
  \param points the input points
  \param np the named parameters of `detect_feature_curves()`: those below are
  read or resolved, the others (`jet_fitter`, `neighborhood_policy`, `callback`,
  the output maps) are left to the phases; every number also accepts a `std::optional`,
  an empty one meaning the default:
  \cgalNamedParamsBegin
    \fcNamedParamPointMap
    \cgalParamNBegin{normal_map}
      \cgalParamDescription{normals: neighbours whose normal points more than 120 degrees away are
        left out of the noise estimate, as of the fits}
      \cgalParamType{a model of `ReadablePropertyMap` whose key type is the value type of
        `PointRange` (an item of `points`) and whose value type is `Vector_3`}
      \cgalParamDefault{none: the normals of the fits, oriented along a minimum spanning tree of the
        neighbour graph, the highest point's towards +z (outward on closed surfaces); for a
        `CGAL::Point_set_3` with normals, its normal map}
    \cgalParamNEnd
    \fcNamedParamGeomTraits
    \fcNamedParamsFit
    \fcParamNBegin{neighbor_search}
      \cgalParamDescription{the search of the neighbour graph that measures the scale (see
        `compute_principal_curvatures()`); every model measures the same}
      \cgalParamType{a model of `NeighborSearch`}
      \cgalParamDefault{`Point_kd_tree_search()`}
    \cgalParamNEnd
    \fcNamedParamsOmegaAndThresholds
    \fcNamedParamsCorrelation
    \fcNamedParamsChaining
  \cgalNamedParamsEnd
  \throws Invalid_input_error on empty input, non-finite coordinates or
  normals, fewer distinct points than the jet needs, or a parameter out of
  range (the message repeats the value).
*/
template <class ConcurrencyTag = CGAL::Parallel_if_available_tag, class PointRange,
          class NP = CGAL::parameters::Default_named_parameters>
Detection_parameters resolve_detection_parameters(const PointRange& points,
                                                  const NP& np = CGAL::parameters::default_values())
{
  Detection_parameters p;
  bool adaptive = true;
  internal::resolve_fit(np, p, adaptive);
  const auto input = internal::read_distinct_input<ConcurrencyTag>(points, np);
  internal::check_enough_points(input.points().size(), p.degree_fitting);
  internal::measure_scale_of<ConcurrencyTag>(input, adaptive, np, p);
  internal::resolve_lengths(np, p);
  return p;
}

} // namespace Feature_curves
} // namespace CGAL

#endif // CGAL_FEATURE_CURVES_RESOLVE_DETECTION_PARAMETERS_H
