// Moves a curve vertex onto the crest of the surface.
//
// The centroid of the band of feature points around a crease lies inside a
// convex crease (outside a concave one), by a fraction of the band's width,
// and the band widens with the neighbourhood of the fit, that is with noise.
// So each vertex is placed again from all the points of the cloud in a thin
// slab across the curve: their profile (offset u across the curve, height h
// along the surface normal) is fitted by least squares with a parabola, which
// suits rounded ridges, and with a wedge of two slopes meeting at (u0, h0),
// which suits sharp creases; the better fit gives the crest.  A fit that does
// not peak (or trough, for a valley) inside the slab leaves the vertex where
// it was, and a vertex never moves by more than half the radius.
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

  // The crest point near `vertex` for a curve of direction `tangent` (unit)
  // and type `type`.
  Point_3 locate(const Point_3& vertex, const Vector_3& tangent, Feature_type type) const
  {
    thread_local std::vector<std::uint32_t> slab;
    slab.clear();
    Vector_3 normal_sum(0, 0, 0);
    m_grid.for_each_in_ball(vertex, m_radius, [&](std::size_t j) {
      if (std::abs(CGAL::to_double((m_points[j] - vertex) * tangent)) > 0.5 * m_radius) return;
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

    double u = 0, h = 0, parabola_error = 0, wedge_error = 0;
    bool parabola = fit_parabola(profile, u, h, parabola_error);
    double wu = 0, wh = 0;
    bool wedge = fit_wedge(profile, wu, wh, wedge_error);
    // A bend must explain most of what a straight profile leaves: else the
    // profile is flat (or noise) and says nothing about where the crest is.
    const double straight_error = line_error(profile);
    const double flat = double(profile.size()) * 1e-6 * m_radius * m_radius; // RMS bend below R / 1000
    if (!(straight_error > flat)) return vertex;
    parabola = parabola && parabola_error < 0.5 * straight_error;
    wedge = wedge && wedge_error < 0.5 * straight_error;
    if (wedge && (!parabola || wedge_error < parabola_error)) {
      u = wu;
      h = wh;
    } else if (!parabola) {
      return vertex;
    }
    Vector_3 move = u * across + (sign * h) * up;
    const double moved = length(move);
    if (moved > 0.5 * m_radius) move = move * (0.5 * m_radius / moved);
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

  // Residual sum of squares of the least-squares line h = a + b u.
  double line_error(const std::vector<std::pair<double, double>>& profile) const
  {
    Eigen::Matrix2d normal = Eigen::Matrix2d::Zero();
    Eigen::Vector2d rhs = Eigen::Vector2d::Zero();
    double hh = 0;
    for (const auto& [x, y] : profile) {
      const Eigen::Vector2d row(1, x / m_radius);
      normal += row * row.transpose();
      rhs += row * y;
      hh += y * y;
    }
    const Eigen::LDLT<Eigen::Matrix2d> solver(normal);
    if (solver.info() != Eigen::Success) return 0;
    return std::max(0.0, hh - solver.solve(rhs).dot(rhs));
  }

  // h = a + b u + c u^2 with c < 0 and its apex inside the slab.
  bool fit_parabola(const std::vector<std::pair<double, double>>& profile, double& u, double& h,
                    double& error) const
  {
    Eigen::Matrix3d normal = Eigen::Matrix3d::Zero();
    Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
    double hh = 0;
    const double scale = 1.0 / m_radius;
    for (const auto& [x, y] : profile) {
      const double t = x * scale;
      const Eigen::Vector3d row(1, t, t * t);
      normal += row * row.transpose();
      rhs += row * y;
      hh += y * y;
    }
    const Eigen::LDLT<Eigen::Matrix3d> solver(normal);
    if (solver.info() != Eigen::Success) return false;
    const Eigen::Vector3d c = solver.solve(rhs);
    error = std::max(0.0, hh - c.dot(rhs));
    if (!(c[2] < 0)) return false;
    const double apex = -c[1] / (2 * c[2]);
    if (!(std::abs(apex) <= 0.5)) return false;
    u = apex * m_radius;
    h = c[0] + c[1] * apex + c[2] * apex * apex;
    return std::isfinite(u) && std::isfinite(h);
  }

  // h = h0 + s1 min(0, u - u0) + s2 max(0, u - u0) with s1 > 0 > s2: the
  // best u0 on a grid over the middle of the slab, then on a finer one.
  bool fit_wedge(const std::vector<std::pair<double, double>>& profile, double& u, double& h,
                 double& error) const
  {
    double best_error = HUGE_VAL, best_u = 0, best_h = 0;
    bool found = false;
    auto evaluate = [&](double u0) {
      Eigen::Matrix3d normal = Eigen::Matrix3d::Zero();
      Eigen::Vector3d rhs = Eigen::Vector3d::Zero();
      double hh = 0;
      for (const auto& [x, y] : profile) {
        const double t = (x - u0) / m_radius;
        const Eigen::Vector3d row(1, std::min(0.0, t), std::max(0.0, t));
        normal += row * row.transpose();
        rhs += row * y;
        hh += y * y;
      }
      const Eigen::LDLT<Eigen::Matrix3d> solver(normal);
      if (solver.info() != Eigen::Success) return;
      const Eigen::Vector3d c = solver.solve(rhs);
      if (!(c[1] > 0 && c[2] < 0)) return;
      const double e = std::max(0.0, hh - c.dot(rhs));
      if (e < best_error) {
        best_error = e;
        best_u = u0;
        best_h = c[0];
        found = true;
      }
    };
    const double half = 0.5 * m_radius, step = half / 10;
    for (int i = -10; i <= 10; ++i) evaluate(i * step);
    if (!found) return false;
    const double coarse = best_u;
    for (int i = -5; i <= 5; ++i) evaluate(coarse + i * step / 5);
    u = best_u;
    h = best_h;
    error = best_error;
    return true;
  }

  const std::vector<Point_3>& m_points;
  const std::vector<Principal_curvatures<GeomTraits>>& m_curvatures;
  double m_radius;
  Point_grid<GeomTraits> m_grid;
};

} // namespace internal
} // namespace Feature_curves
} // namespace CGAL

#endif // CGAL_FEATURE_CURVES_INTERNAL_CREASE_LOCATOR_H
