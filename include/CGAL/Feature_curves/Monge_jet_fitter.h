// SPDX-License-Identifier: GPL-3.0-or-later
// CGAL's `Monge_via_jet_fitting` as a model of `JetFitter`.
#ifndef CGAL_FEATURE_CURVES_MONGE_JET_FITTER_H
#define CGAL_FEATURE_CURVES_MONGE_JET_FITTER_H

#include <CGAL/Feature_curves/Principal_curvatures.h>
#include <CGAL/Feature_curves/internal/Jet_fits.h>

#include <cstddef>

namespace CGAL {
namespace Feature_curves {

/*!
  \ingroup PkgFeatureCurvesPhase1Models
  \cgalModels `JetFitter`

  `CGAL::Monge_via_jet_fitting` at every degree: the PCA of the points (on
  their absolute coordinates), the least-squares jet solved by an SVD of the
  k x m matrix of the fit, the Monge form read from it.  The same mathematics
  as `Quadric_jet_fitter` at degree 2, several times slower, and less precise
  far from the origin, where CGAL's sums of squares of absolute coordinates
  lose the spread of a neighbourhood.
*/
class Monge_jet_fitter
{
public:
  /// The curvatures of the jet of degree `degree_fitting` fitted to
  /// `point(0)`, ..., `point(count - 1)`, at `point(0)` (see `JetFitter`).
  template <class GeomTraits, class PointAccess>
  Principal_curvatures<GeomTraits> fit(std::size_t count, const PointAccess& point, std::size_t degree_fitting,
                                       std::size_t degree_monge) const
  {
    return internal::monge_curvatures<GeomTraits>(count, point, degree_fitting, degree_monge);
  }
};

} // namespace Feature_curves
} // namespace CGAL

#endif // CGAL_FEATURE_CURVES_MONGE_JET_FITTER_H
