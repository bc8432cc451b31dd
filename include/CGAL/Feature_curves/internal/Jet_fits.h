// SPDX-License-Identifier: GPL-3.0-or-later
// The two jet fits behind the models of `JetFitter`, in the package's
// convention of `Principal_curvatures`: the package's degree-2 quadric and
// CGAL's `Monge_via_jet_fitting`, each refusing a neighbourhood without a
// tangent plane.
#ifndef CGAL_FEATURE_CURVES_INTERNAL_JET_FITS_H
#define CGAL_FEATURE_CURVES_INTERNAL_JET_FITS_H

#include <CGAL/Feature_curves/Principal_curvatures.h>
#include <CGAL/Feature_curves/internal/Quadric_jet_fitter.h>

#include <CGAL/Monge_via_jet_fitting.h>

#include <array>
#include <cmath>
#include <vector>

namespace CGAL {
namespace Feature_curves {
namespace internal {

// Turns a Monge form (CGAL's convention: k1 >= k2, positive when the surface
// bends towards the Monge normal n, (d1, d2, n) direct) into the package's
// convention with the normal kept as n: curvatures change sign, so the
// largest of ours is -k2 along d2.  (d2, -d1, n) is direct.
template <class GeomTraits, class MongeForm>
Principal_curvatures<GeomTraits> from_monge_form(const MongeForm& m)
{
  Principal_curvatures<GeomTraits> c;
  c.k_max = -m.principal_curvatures(1);
  c.k_min = -m.principal_curvatures(0);
  c.d_max = m.minimal_principal_direction();
  c.d_min = -m.maximal_principal_direction();
  c.normal = m.normal_direction();
  c.valid = true;
  return c;
}

template <class GeomTraits>
bool is_finite(const Principal_curvatures<GeomTraits>& c)
{
  auto ok = [](const typename GeomTraits::Vector_3& v) {
    return std::isfinite(CGAL::to_double(v.x())) && std::isfinite(CGAL::to_double(v.y())) &&
           std::isfinite(CGAL::to_double(v.z()));
  };
  return std::isfinite(CGAL::to_double(c.k_max)) && std::isfinite(CGAL::to_double(c.k_min)) &&
         ok(c.d_max) && ok(c.d_min) && ok(c.normal);
}

// The package's curvatures from a degree-2 jet (CGAL's convention, normal n
// kept), as `from_monge_form` does for CGAL's Monge form.
template <class GeomTraits>
Principal_curvatures<GeomTraits> from_quadric_jet(const Quadric_jet& jet)
{
  typedef typename GeomTraits::Vector_3 Vector_3;
  auto vector = [](const std::array<double, 3>& v) { return Vector_3(v[0], v[1], v[2]); };
  Principal_curvatures<GeomTraits> c;
  c.k_max = -jet.k2;
  c.k_min = -jet.k1;
  c.d_max = vector(jet.d2);
  c.d_min = -vector(jet.d1);
  c.normal = vector(jet.n);
  c.valid = true;
  return c;
}

// A neighbourhood whose points are (nearly) collinear has no tangent plane.
// The bound is well above the rounding of the eigenvalues of exactly collinear
// points (about 1e-9 of the largest), and well below any real strip of a
// surface (its width would be a thousandth of its length).
inline bool has_tangent_plane(double pca_largest, double pca_middle)
{
  return pca_middle > 1e-6 * pca_largest;
}

// The curvatures of a fit, or invalid ones when a value is not finite.
template <class GeomTraits>
Principal_curvatures<GeomTraits> finite_or_invalid(const Principal_curvatures<GeomTraits>& c)
{
  return is_finite(c) ? c : Principal_curvatures<GeomTraits>();
}

// The package's degree-2 fit of the `count` points `point(0)`, ... (the
// point of evaluation first).  `residual`, when given, receives the RMS
// height residual of the fit, if it has a tangent plane.
template <class GeomTraits, class PointAccess>
Principal_curvatures<GeomTraits> quadric_curvatures(std::size_t count, const PointAccess& point,
                                                    double* residual = nullptr)
{
  const Quadric_jet jet = fit_quadric_jet(count, point);
  if (!jet.valid || !has_tangent_plane(jet.pca_largest, jet.pca_middle)) return Principal_curvatures<GeomTraits>();
  if (residual) *residual = jet.residual;
  return finite_or_invalid(from_quadric_jet<GeomTraits>(jet));
}

// `CGAL::Monge_via_jet_fitting` on the same points, of the given degrees.
template <class GeomTraits, class PointAccess>
Principal_curvatures<GeomTraits> monge_curvatures(std::size_t count, const PointAccess& point,
                                                  std::size_t degree_fitting, std::size_t degree_monge)
{
  typedef typename GeomTraits::Point_3 Point_3;
  thread_local std::vector<Point_3> neighborhood;
  neighborhood.clear();
  for (std::size_t j = 0; j < count; ++j) neighborhood.push_back(point(j));
  CGAL::Monge_via_jet_fitting<GeomTraits> fitter;
  const auto monge = fitter(neighborhood.begin(), neighborhood.end(), degree_fitting, degree_monge);
  if (!has_tangent_plane(CGAL::to_double(fitter.pca_basis(0).first), CGAL::to_double(fitter.pca_basis(1).first)))
    return Principal_curvatures<GeomTraits>();
  return finite_or_invalid(from_monge_form<GeomTraits>(monge));
}

} // namespace internal
} // namespace Feature_curves
} // namespace CGAL

#endif // CGAL_FEATURE_CURVES_INTERNAL_JET_FITS_H
