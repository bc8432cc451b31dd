// Documentation only: the concept of the jet fitters of phase 1.

/*!
\ingroup PkgFeatureCurvesConcepts
\cgalConcept

The jet fit of phase 1 (`CGAL::Feature_curves::compute_principal_curvatures()`
and `CGAL::Feature_curves::detect_feature_curves()`, through the named
parameter `jet_fitter`): given a point and its nearest neighbours, it fits a
jet of degree `degree_fitting` (a polynomial height over a local frame, in
the least-squares sense) and reads the principal curvatures and directions of
its Monge form of degree `degree_monge` at the point, as
`CGAL::Monge_via_jet_fitting` defines them.

The result is in the package's convention (`CGAL::Feature_curves::Principal_curvatures`):
the curvatures are positive where the surface bends away from `normal`,
`k_max >= k_min`, `(d_max, d_min, normal)` is direct; the normal is that of
the fit, not yet oriented (phase 1 orients it afterwards).  A neighbourhood
without a tangent plane, one whose second PCA eigenvalue is at most 1e-6 of
the largest (nearly collinear points), and a fit with a value that is not
finite give `valid == false`.

The noise estimate of phase 1 is the residual of the package's degree-2
least-squares quadric whatever the fitter: it is a measure of the cloud, not
a curvature.

Requirements:
- copy constructible: the named parameter stores a copy;
- `fit()` is `const` and is called from several threads at once under
  `CGAL::Parallel_tag`.

\cgalHasModel `CGAL::Feature_curves::Quadric_jet_fitter` (the default)
\cgalHasModel `CGAL::Feature_curves::Monge_jet_fitter` (CGAL's `Monge_via_jet_fitting`)

\sa `NeighborSearch`, \ref FeatureCurvesMethod "the method", phase 1.
*/
class JetFitter
{
public:
  /*!
    returns the curvatures at `point(0)` of the jet fitted to `point(0)`, ...,
    `point(count - 1)`.

    \tparam GeomTraits a model of `Kernel`, that of the result
    \tparam PointAccess a callable, `point(j)` returning the `j`-th point as a
      `GeomTraits::Point_3` (or a reference to one)
    \param count the number of points, at least the coefficients of the jet
      (6 for degree 2)
    \param point the access to the points, `point(0)` the point of evaluation
    \param degree_fitting the degree of the jet, in [2, 4]
    \param degree_monge the degree of the Monge form, in [2, `degree_fitting`]
  */
  template <class GeomTraits, class PointAccess>
  CGAL::Feature_curves::Principal_curvatures<GeomTraits>
  fit(std::size_t count, const PointAccess& point, std::size_t degree_fitting, std::size_t degree_monge) const;
};
