// Synthetic point clouds with known feature curves, generated with fixed seeds,
// shared by the tests and the benchmarks.
#ifndef FEATURE_CURVES_TEST_SYNTHETIC_SHAPES_H
#define FEATURE_CURVES_TEST_SYNTHETIC_SHAPES_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <cmath>
#include <random>
#include <vector>

namespace feature_curves_testing {

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef Kernel::Point_3 Point_3;
typedef Kernel::Vector_3 Vector_3;

// Points uniformly distributed on the surface of the axis-aligned cube
// [-h, h]^3 (an equal share per face), with isotropic Gaussian noise of
// standard deviation `noise`.
inline std::vector<Point_3> sample_cube(std::size_t n, double h = 1.0, double noise = 0.0,
                                        unsigned seed = 42)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-h, h);
  std::normal_distribution<double> g(0.0, noise > 0 ? noise : 1.0);
  std::vector<Point_3> points;
  points.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const int face = int(i % 6), axis = face / 2;
    const double side = face % 2 ? h : -h;
    double c[3] = {u(rng), u(rng), u(rng)};
    c[axis] = side;
    if (noise > 0)
      for (double& x : c) x += g(rng);
    points.emplace_back(c[0], c[1], c[2]);
  }
  return points;
}

// Points on a sphere of radius r (uniform), with Gaussian noise.
inline std::vector<Point_3> sample_sphere(std::size_t n, double r = 1.0, double noise = 0.0,
                                          unsigned seed = 42)
{
  std::mt19937 rng(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<Point_3> points;
  points.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    double x = g(rng), y = g(rng), z = g(rng);
    const double l = std::sqrt(x * x + y * y + z * z);
    x = x / l * r + noise * g(rng);
    y = y / l * r + noise * g(rng);
    z = z / l * r + noise * g(rng);
    points.emplace_back(x, y, z);
  }
  return points;
}

} // namespace feature_curves_testing

#endif
