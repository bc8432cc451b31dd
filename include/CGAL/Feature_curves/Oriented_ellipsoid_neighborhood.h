// SPDX-License-Identifier: GPL-3.0-or-later
// The thesis' neighbourhood for phase 2 (its "PCA heuristic").
#ifndef CGAL_FEATURE_CURVES_ORIENTED_ELLIPSOID_NEIGHBORHOOD_H
#define CGAL_FEATURE_CURVES_ORIENTED_ELLIPSOID_NEIGHBORHOOD_H

#include <CGAL/Feature_curves/Linearity_accumulator.h>

namespace CGAL {
namespace Feature_curves {

/*!
  \ingroup PkgFeatureCurvesNeighborhoods
  \cgalModels `CorrelationNeighborhood`

  One prolate spheroid per candidate, centred on it, with its long semi-axis
  `delta` along the candidate's feature direction (the principal direction of
  the curvature of smaller magnitude) and its two short semi-axes
  `c * delta`.  The candidates inside it are measured once: unlike the growing
  sphere, near a T-junction it leaves out most of the branch that crosses the
  feature direction, and beside a parallel feature most of the other one.
*/
class Oriented_ellipsoid_neighborhood
{
public:
  template <class CandidateSet>
  /// The linearity of the candidates inside the spheroid of candidate `i`, 0 if
  /// it holds fewer than `CandidateSet::minimum_neighborhood_size`.
  typename CandidateSet::FT linearity(std::size_t i, const CandidateSet& candidates) const
  {
    typedef typename CandidateSet::FT FT;
    const auto& p = candidates.point(i);
    const auto t = candidates.curvatures(i).feature_direction();
    const double delta = CGAL::to_double(candidates.correlation_radius(i));
    const double c = CGAL::to_double(candidates.ellipsoid_ratio());
    const double along2 = delta * delta, across2 = c * c * delta * delta;

    Linearity_accumulator<typename CandidateSet::Geom_traits> spread(p);
    candidates.for_each_in_ball(p, candidates.correlation_radius(i), [&](std::size_t j) {
      const auto d = candidates.point(j) - p;
      const double a = CGAL::to_double(d * t);
      const double r2 = CGAL::to_double(d.squared_length()) - a * a;
      if (a * a / along2 + r2 / across2 <= 1.0) spread.add(candidates.point(j));
    });
    if (spread.size() < CandidateSet::minimum_neighborhood_size) return FT(0);
    return spread.linearity();
  }
};

} // namespace Feature_curves
} // namespace CGAL

#endif // CGAL_FEATURE_CURVES_ORIENTED_ELLIPSOID_NEIGHBORHOOD_H
