// SPDX-License-Identifier: GPL-3.0-or-later
// Moves a curve vertex onto the crest of the surface.
//
// The centroid of the band of feature points around a crease lies inside a
// convex crease (outside a concave one), by a fraction of the band's width,
// and the band widens with the neighbourhood of the fit, that is with noise.
// So each vertex is placed again from all the points of the cloud in a thin
// slab across the curve: their profile (offset u across the curve, height h
// along the surface normal) is fitted by least squares with a parabola, which
// suits rounded ridges, and with a wedge of two slopes meeting at (u0, h0),
// which suits sharp creases, the wedge only to the points that it explains
// (the slab may reach beyond the faces of the crease); the better fit gives
// the crest.  A fit that does not peak (or trough, for a valley) inside the
// slab leaves the vertex where it was, and a vertex never moves by more than
// half the radius.
#ifndef CGAL_FEATURE_CURVES_INTERNAL_CREASE_LOCATOR_H
#define CGAL_FEATURE_CURVES_INTERNAL_CREASE_LOCATOR_H

#include <CGAL/Feature_curves/Principal_curvatures.h>
#include <CGAL/Feature_curves/internal/Point_grid.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace CGAL {
namespace Feature_curves {
namespace internal {

template <class GeomTraits>
class Crease_locator
{
public:
  typedef typename GeomTraits::Point_3 Point_3;
  typedef typename GeomTraits::Vector_3 Vector_3;

  // With Parallel_tag its grid of the whole cloud is built in parallel.
  template <class ConcurrencyTag = CGAL::Sequential_tag>
  Crease_locator(const std::vector<Point_3>& points,
                 const std::vector<Principal_curvatures<GeomTraits>>& curvatures, double radius,
                 ConcurrencyTag tag = ConcurrencyTag())
    : m_points(points), m_curvatures(curvatures), m_radius(radius),
      m_grid(points, all_indices(points.size()), radius, tag)
  {}

  // The same over part of a cloud (a tile and its halo), its grid in
  // `frame`, that of the grid of the whole cloud: a vertex whose ball lies
  // in the part is placed exactly as on the whole cloud.
  template <class ConcurrencyTag = CGAL::Sequential_tag>
  Crease_locator(const std::vector<Point_3>& points,
                 const std::vector<Principal_curvatures<GeomTraits>>& curvatures, double radius,
                 const Grid_frame& frame, ConcurrencyTag tag = ConcurrencyTag())
    : m_points(points), m_curvatures(curvatures), m_radius(radius),
      m_grid(points, all_indices(points.size()), frame, tag)
  {}

  // The crest point near `vertex` for a curve of direction `tangent` (unit)
  // and type `type`.
  // `radius`: omega at the vertex, at most the radius the locator was built with.
  Point_3 locate(const Point_3& vertex, const Vector_3& tangent, Feature_type type) const
  {
    return locate(vertex, tangent, type, m_radius);
  }

  Point_3 locate(const Point_3& vertex, const Vector_3& tangent, Feature_type type, double radius) const
  {
    thread_local std::vector<std::uint32_t> slab;
    slab.clear();
    Vector_3 normal_sum(0, 0, 0);
    m_grid.for_each_in_ball(vertex, radius, [&](std::size_t j) {
      if (std::abs(CGAL::to_double((m_points[j] - vertex) * tangent)) > 0.5 * radius) return;
      slab.push_back(std::uint32_t(j));
      if (m_curvatures[j].valid) normal_sum = normal_sum + m_curvatures[j].normal;
    });
    if (slab.size() < 8) return vertex;
    Vector_3 across = CGAL::cross_product(tangent, normal_sum);
    const double across_length = length(across);
    if (!(across_length > 0)) return vertex;
    across = across / across_length;
    const Vector_3 up = CGAL::cross_product(across, tangent);

    thread_local std::vector<std::pair<double, double>> profile;
    profile.clear();
    for (std::uint32_t j : slab) {
      const Vector_3 d = m_points[j] - vertex;
      profile.emplace_back(CGAL::to_double(d * across), CGAL::to_double(d * up));
    }
    // For a valley the crest is a trough: flip heights so that both peak.
    const double sign = type == Feature_type::VALLEY ? -1.0 : 1.0;
    for (auto& uh : profile) uh.second *= sign;

    // Each model is judged by its mean square residual over the points it is
    // fitted to: all of them, but for the wedge (see trimmed_wedge).
    const Profile_fit straight = fit_line(profile, radius);
    const Profile_fit parabola = fit_parabola(profile, radius);
    const Profile_fit wedge = trimmed_wedge(profile, radius);
    // A bend must explain most of what a straight profile leaves: else the
    // profile is flat (or noise) and says nothing about where the crest is.
    const double flat = 1e-6 * radius * radius; // RMS bend below R / 1000
    if (!straight.ok || !(straight.mean_square() > flat)) return vertex;
    const bool parabola_bends = parabola.crest && parabola.mean_square() < 0.5 * straight.mean_square();
    const bool wedge_bends = wedge.crest && wedge.mean_square() < 0.5 * straight.mean_square();
    double u = 0, h = 0;
    if (wedge_bends && (!parabola_bends || wedge.mean_square() < parabola.mean_square())) {
      u = wedge.u;
      h = wedge.h;
    } else if (parabola_bends) {
      u = parabola.u;
      h = parabola.h;
    } else {
      return vertex;
    }
    Vector_3 move = u * across + (sign * h) * up;
    const double moved = length(move);
    if (moved > 0.5 * radius) move = move * (0.5 * radius / moved);
    return vertex + move;
  }

private:
  static std::vector<std::uint32_t> all_indices(std::size_t n)
  {
    std::vector<std::uint32_t> all(n);
    for (std::uint32_t i = 0; i < n; ++i) all[i] = i;
    return all;
  }

  static double length(const Vector_3& v) { return std::sqrt(CGAL::to_double(v.squared_length())); }

  typedef std::vector<std::pair<double, double>> Profile; // (u, h) of the points of the slab

  // A model h(u) of the profile fitted by least squares: its residual at
  // every point, its sum of squares over the points it was fitted to, and its
  // crest (u, h) when it has one inside the slab.
  struct Profile_fit
  {
    bool ok = false;    // the model could be fitted
    bool crest = false; // and it peaks inside the slab, at (u, h)
    double u = 0, h = 0;
    double squares = 0;
    std::size_t used = 0;
    std::vector<double> residuals;
    double mean_square() const { return used > 0 ? squares / double(used) : 0.0; }
  };

  // h = c . basis(u) by least squares over the points `used`, with the
  // residuals at every point of `all` unless it is null.
  template <int N, class Basis>
  static Profile_fit least_squares(const Profile& used, const Profile* all, const Basis& basis,
                                   Eigen::Matrix<double, N, 1>& c)
  {
    typedef Eigen::Matrix<double, N, 1> Vector;
    Eigen::Matrix<double, N, N> normal = Eigen::Matrix<double, N, N>::Zero();
    Vector rhs = Vector::Zero();
    Profile_fit fit;
    for (const auto& [x, y] : used) {
      const Vector row = basis(x);
      normal += row * row.transpose();
      rhs += row * y;
    }
    const Eigen::LDLT<Eigen::Matrix<double, N, N>> solver(normal);
    if (solver.info() != Eigen::Success) return fit;
    c = solver.solve(rhs);
    if (!c.allFinite()) return fit;
    fit.ok = true;
    fit.used = used.size();
    for (const auto& [x, y] : used) {
      const double r = y - c.dot(basis(x));
      fit.squares += r * r;
    }
    if (all)
      for (const auto& [x, y] : *all) fit.residuals.push_back(y - c.dot(basis(x)));
    return fit;
  }

  // h = a + b u.
  Profile_fit fit_line(const Profile& profile, double radius) const
  {
    Eigen::Vector2d c;
    return least_squares<2>(profile, nullptr, [&](double x) { return Eigen::Vector2d(1, x / radius); }, c);
  }

  // h = a + b u + c u^2, with a crest when c < 0 and its apex inside the slab.
  Profile_fit fit_parabola(const Profile& profile, double radius) const
  {
    Eigen::Vector3d c;
    Profile_fit fit = least_squares<3>(profile, nullptr, [&](double x) {
      const double t = x / radius;
      return Eigen::Vector3d(1, t, t * t);
    }, c);
    if (!fit.ok || !(c[2] < 0)) return fit;
    const double apex = -c[1] / (2 * c[2]);
    if (!(std::abs(apex) <= 0.5)) return fit;
    fit.u = apex * radius;
    fit.h = c[0] + c[1] * apex + c[2] * apex * apex;
    fit.crest = std::isfinite(fit.u) && std::isfinite(fit.h);
    return fit;
  }

  // h = h0 + s1 min(0, u - u0) + s2 max(0, u - u0) with s1 > 0 > s2 over the
  // points `used`: the best u0 on a grid over the middle of the slab, then on
  // a finer one (only the finer one around `near` when given); with its
  // residuals at every point of `all`.
  Profile_fit fit_wedge(const Profile& used, const Profile& all, double radius, const double* near = nullptr) const
  {
    auto basis_at = [&](double u0) {
      return [u0, radius](double x) {
        const double t = (x - u0) / radius;
        return Eigen::Vector3d(1, std::min(0.0, t), std::max(0.0, t));
      };
    };
    Profile_fit best;
    Eigen::Vector3d best_c;
    auto evaluate = [&](double u0) {
      Eigen::Vector3d c;
      Profile_fit fit = least_squares<3>(used, nullptr, basis_at(u0), c);
      fit.crest = fit.ok && c[1] > 0 && c[2] < 0;
      if (!fit.crest || (best.crest && !(fit.squares < best.squares))) return;
      best = fit;
      best.u = u0;
      best.h = c[0];
      best_c = c;
    };
    const double half = 0.5 * radius, step = half / 10;
    if (!near)
      for (int i = -10; i <= 10; ++i) evaluate(i * step);
    const double coarse = near ? *near : best.u;
    if (!near && !best.crest) return best;
    for (int i = -5; i <= 5; ++i) evaluate(coarse + i * step / 5);
    if (best.crest) { // the residuals of the winner, from its coefficients
      const auto basis = basis_at(best.u);
      for (const auto& [x, y] : all) best.residuals.push_back(y - best_c.dot(basis(x)));
    }
    return best;
  }

  // The wedge fitted to the points of the profile that it explains.  The
  // slab holds the whole ball of the neighbourhood, which near another crease
  // (two close parallel ridges, a narrow face) spans the slope beyond it, and
  // fitted to those points too the wedge leans towards that crease.  So it is
  // fitted again without the points whose residuals exceed `trim_factor`
  // robust deviations (1.4826 times the median absolute residual: the
  // deviation of Gaussian noise), chosen again from all the points each round,
  // up to `trim_rounds` rounds.  Measured on the accuracy suite at 0.6% noise
  // (F1 at 2 spacings): fandisk 0.24 -> 0.71, the graded cylinder 0.27 -> 0.91.
  Profile_fit trimmed_wedge(const Profile& profile, double radius) const
  {
    Profile_fit fit = fit_wedge(profile, profile, radius);
    Profile kept;
    std::vector<double> absolute;
    for (int round = 0; fit.crest && round < trim_rounds; ++round) {
      absolute.clear();
      for (double r : fit.residuals) absolute.push_back(std::abs(r));
      std::vector<double> sorted = absolute;
      std::nth_element(sorted.begin(), sorted.begin() + std::ptrdiff_t(sorted.size() / 2), sorted.end());
      const double limit = trim_factor * 1.4826 * sorted[sorted.size() / 2];
      kept.clear();
      for (std::size_t i = 0; i < profile.size(); ++i)
        if (absolute[i] <= limit) kept.push_back(profile[i]);
      if (kept.size() < 8 || kept.size() == fit.used) break;
      Profile_fit refit = fit_wedge(kept, profile, radius, &fit.u);
      if (!refit.crest) break;
      fit = std::move(refit);
    }
    return fit;
  }

  static constexpr double trim_factor = 1.5;
  static constexpr int trim_rounds = 3;

  const std::vector<Point_3>& m_points;
  const std::vector<Principal_curvatures<GeomTraits>>& m_curvatures;
  double m_radius;
  Point_grid<GeomTraits> m_grid;
};

} // namespace internal
} // namespace Feature_curves
} // namespace CGAL

#endif // CGAL_FEATURE_CURVES_INTERNAL_CREASE_LOCATOR_H
