// The input clouds of the speed benchmark (benchmark_speed.cpp): the example
// models' vertices, the armadillo surface resampled to the thesis' size, and a
// synthetic series.  Every random draw uses a fixed seed.
#ifndef FEATURE_CURVES_SPEED_CLOUDS_H
#define FEATURE_CURVES_SPEED_CLOUDS_H

#include "evaluation/shapes.h"

#include <CGAL/IO/read_points.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

namespace feature_curves_speed {

typedef feature_curves_evaluation::Kernel Kernel;
typedef Kernel::Point_3 Point_3;
typedef Kernel::Vector_3 Vector_3;

// The vertices of a model file (.off, .xyz, .ply: CGAL::IO::read_points).
inline std::vector<Point_3> read_vertices(const std::string& file)
{
  std::vector<Point_3> points;
  if (!CGAL::IO::read_points(file, std::back_inserter(points)) || points.empty())
    throw std::runtime_error("cannot read the points of " + file + " (run scripts/setup.sh to unpack the models)");
  return points;
}

/*!
  Points drawn uniformly over the area of the triangle mesh in `file`: a
  triangle is chosen with probability proportional to its area (one uniform
  draw against the cumulative areas), then a uniform point in it (two draws
  u, v: with r = sqrt(u), the barycentric coordinates (1 - r, r (1 - v), r v)),
  three draws per point, in that order.
*/
class Mesh_area_sampler
{
public:
  explicit Mesh_area_sampler(const std::string& file)
  {
    typedef CGAL::Surface_mesh<Point_3> Mesh;
    Mesh mesh;
    if (!CGAL::IO::read_polygon_mesh(file, mesh) || mesh.is_empty() || !CGAL::is_triangle_mesh(mesh))
      throw std::runtime_error("cannot read the triangle mesh " + file + " (run scripts/setup.sh)");
    for (auto f : mesh.faces()) {
      const auto h = mesh.halfedge(f);
      const std::array<Point_3, 3> t = {mesh.point(mesh.source(h)), mesh.point(mesh.target(h)),
                                        mesh.point(mesh.target(mesh.next(h)))};
      const double area = std::sqrt(CGAL::cross_product(t[1] - t[0], t[2] - t[0]).squared_length()) / 2;
      if (!(area > 0)) continue;
      m_total += area;
      m_triangles.push_back(t);
      m_cumulative.push_back(m_total);
    }
  }

  template <class Random>
  Point_3 operator()(Random& rng) const
  {
    std::uniform_real_distribution<double> uniform(0.0, 1.0);
    const double pick = uniform(rng) * m_total;
    const double u = uniform(rng);
    const double v = uniform(rng);
    const std::size_t k = std::min<std::size_t>(
      m_triangles.size() - 1,
      std::size_t(std::upper_bound(m_cumulative.begin(), m_cumulative.end(), pick) - m_cumulative.begin()));
    const auto& t = m_triangles[k];
    const double r = std::sqrt(u);
    const double a = 1 - r, b = r * (1 - v), c = r * v;
    return Point_3(a * t[0].x() + b * t[1].x() + c * t[2].x(), a * t[0].y() + b * t[1].y() + c * t[2].y(),
                   a * t[0].z() + b * t[1].z() + c * t[2].z());
  }

private:
  std::vector<std::array<Point_3, 3>> m_triangles;
  std::vector<double> m_cumulative;
  double m_total = 0;
};

/// Exactly `n` points of Mesh_area_sampler, std::mt19937 with `seed`.
inline std::vector<Point_3> resample_mesh(const std::string& file, std::size_t n, unsigned seed)
{
  const Mesh_area_sampler sample(file);
  std::mt19937 rng(seed);
  std::vector<Point_3> points;
  points.reserve(n);
  while (points.size() < n) points.push_back(sample(rng));
  return points;
}

// The synthetic series: the surface of the cube [-1, 1]^3 sampled uniformly
// (evaluation/shapes.h: 12 sharp edges, 8 corners; the same sharp features at
// every size, so that the work per point of every phase is comparable).
inline std::vector<Point_3> cube_points(std::size_t n, unsigned seed)
{
  return feature_curves_evaluation::cube(n, seed).points;
}

// The thesis' sphere with a T of raised ridges (evaluation/shapes.h), with
// isotropic Gaussian noise of standard deviation `sigma` (model units; the
// sphere has radius 1), for the comparison with the thesis' Table 4.1.
inline std::vector<Point_3> t_sphere_points(std::size_t n, unsigned seed, double sigma)
{
  const auto clean = feature_curves_evaluation::t_sphere(n, seed);
  if (sigma == 0) return clean.points;
  const double diagonal = feature_curves_evaluation::bounding_box_diagonal(clean.points);
  return feature_curves_evaluation::with_noise(clean, sigma / diagonal, 1000 + seed).points;
}

} // namespace feature_curves_speed

#endif // FEATURE_CURVES_SPEED_CLOUDS_H
