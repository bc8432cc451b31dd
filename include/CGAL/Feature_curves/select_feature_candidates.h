// SPDX-License-Identifier: GPL-3.0-or-later
// Candidate selection (end of phase 1): thresholds on the dominant curvature.
#ifndef CGAL_FEATURE_CURVES_SELECT_FEATURE_CANDIDATES_H
#define CGAL_FEATURE_CURVES_SELECT_FEATURE_CANDIDATES_H

#include <CGAL/Feature_curves/Detection_parameters.h>
#include <CGAL/Feature_curves/Invalid_input_error.h>
#include <CGAL/Feature_curves/internal/Resolve_parameters.h>
#include <CGAL/Feature_curves/Principal_curvatures.h>
#include <CGAL/Feature_curves/internal/Parallel_blocks.h>
#include <CGAL/tags.h>

#include <cmath>
#include <vector>

namespace CGAL {
namespace Feature_curves {

namespace internal {

// The labels of phase 1; with `at_local_scale`, each point's dominant
// curvature is multiplied by its local scale before the comparison (its
// thresholds, which go as 1 / omega, divided by it).
template <class ConcurrencyTag, class GeomTraits>
std::vector<Feature_type> label_candidates(const std::vector<Principal_curvatures<GeomTraits>>& curvatures,
                                           double ridge_threshold, double valley_threshold, bool at_local_scale)
{
  if (!(ridge_threshold > 0)) refuse("ridge_threshold must be positive (or +infinity to find no ridges)", ridge_threshold);
  if (!(valley_threshold < 0))
    refuse("valley_threshold must be negative (or -infinity to find no valleys)", valley_threshold);
  std::vector<Feature_type> labels(curvatures.size(), Feature_type::NONE);
  for_each_block<ConcurrencyTag>(curvatures.size(), 16384, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) {
      const Principal_curvatures<GeomTraits>& c = curvatures[i];
      if (!c.valid) continue;
      const double k = CGAL::to_double(at_local_scale ? c.feature_curvature() * c.local_scale : c.feature_curvature());
      if (k > ridge_threshold) labels[i] = Feature_type::RIDGE;
      else if (k < valley_threshold) labels[i] = Feature_type::VALLEY;
    }
  });
  return labels;
}

} // namespace internal

/*!
  \ingroup PkgFeatureCurvesAlgorithms
  Labels each point by its dominant curvature k (`Principal_curvatures::feature_curvature()`):
  a ridge candidate when k > `ridge_threshold`, a valley candidate when
  k < `valley_threshold`, `Feature_type::NONE` otherwise or when the fit failed.
  These are the thesis' `upper_bound` and `lower_bound`, the same at every point.

  \param curvatures the output of `compute_principal_curvatures()`
  \param ridge_threshold positive, or `+infinity` to find no ridges
  \param valley_threshold negative, or `-infinity` to find no valleys
  \tparam ConcurrencyTag `CGAL::Sequential_tag` (the default) or `CGAL::Parallel_tag`; the
  labels are the same with either.
  \throws Invalid_input_error when a threshold has the wrong sign or is NaN.
*/
template <class ConcurrencyTag = CGAL::Sequential_tag, class GeomTraits>
std::vector<Feature_type>
select_feature_candidates(const std::vector<Principal_curvatures<GeomTraits>>& curvatures,
                          double ridge_threshold, double valley_threshold)
{
  return internal::label_candidates<ConcurrencyTag>(curvatures, ridge_threshold, valley_threshold, false);
}

/*!
  \ingroup PkgFeatureCurvesAlgorithms
  The candidates with the thresholds of `resolve_detection_parameters()`, at
  each point's own scale: the thresholds, which go as 1 / omega, are divided
  by the point's `Principal_curvatures::local_scale` (1 everywhere when
  `neighbor_radius` was given).
*/
template <class ConcurrencyTag = CGAL::Sequential_tag, class GeomTraits>
std::vector<Feature_type> select_feature_candidates(const std::vector<Principal_curvatures<GeomTraits>>& curvatures,
                                                    const Detection_parameters& parameters)
{
  return internal::label_candidates<ConcurrencyTag>(curvatures, parameters.ridge_threshold,
                                                    parameters.valley_threshold, true);
}

} // namespace Feature_curves
} // namespace CGAL

#endif // CGAL_FEATURE_CURVES_SELECT_FEATURE_CANDIDATES_H
