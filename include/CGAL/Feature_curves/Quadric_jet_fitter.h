// SPDX-License-Identifier: GPL-3.0-or-later
// The package's degree-2 jet fitter, the default model of `JetFitter`.
#ifndef CGAL_FEATURE_CURVES_QUADRIC_JET_FITTER_H
#define CGAL_FEATURE_CURVES_QUADRIC_JET_FITTER_H

#include <CGAL/Feature_curves/Principal_curvatures.h>
#include <CGAL/Feature_curves/internal/Jet_fits.h>

#include <cstddef>

namespace CGAL {
namespace Feature_curves {

/*!
  \ingroup PkgFeatureCurvesPhase1Models
  \cgalModels `JetFitter`

  The default fitter: at degree 2 (jet and Monge form), the mathematics of
  `CGAL::Monge_via_jet_fitting` (its PCA frame and diagonalisation, its
  preconditioning, its Weingarten map and principal frame) in fixed-size
  linear algebra without allocation, the least squares solved through the 6 x 6
  normal equations, the PCA taken relative to the point of evaluation, so
  that a cloud far from the origin keeps its digits.  Other degrees are
  fitted by `Monge_jet_fitter`.
*/
class Quadric_jet_fitter
{
public:
  /// The curvatures of the jet of degree `degree_fitting` fitted to
  /// `point(0)`, ..., `point(count - 1)`, at `point(0)` (see `JetFitter`).
  template <class GeomTraits, class PointAccess>
  Principal_curvatures<GeomTraits> fit(std::size_t count, const PointAccess& point, std::size_t degree_fitting,
                                       std::size_t degree_monge) const
  {
    if (degree_fitting == 2 && degree_monge == 2) return internal::quadric_curvatures<GeomTraits>(count, point);
    return internal::monge_curvatures<GeomTraits>(count, point, degree_fitting, degree_monge);
  }
};

} // namespace Feature_curves
} // namespace CGAL

#endif // CGAL_FEATURE_CURVES_QUADRIC_JET_FITTER_H
