// Samplers of analytic surfaces and curves whose differential quantities are
// known in closed form, for the tests of phases 1 and 2.  Every sampler takes
// its seed and draws from its own std::mt19937, so a test sees the same cloud
// on every run and every machine.
#ifndef FEATURE_CURVES_TEST_ANALYTIC_SURFACES_H
#define FEATURE_CURVES_TEST_ANALYTIC_SURFACES_H

#include "synthetic_shapes.h"

#include <array>
#include <cmath>
#include <random>
#include <vector>

namespace feature_curves_testing {

// Points with the exact unit normal of the surface at each (before noise).
struct Surface_sample
{
  std::vector<Point_3> points;
  std::vector<Vector_3> normals;
};

inline Vector_3 unit(const Vector_3& v) { return v / std::sqrt(v.squared_length()); }

// ---------------------------------------------------------------------------
// Height fields z = f(x, y), normals pointing up (+z side).

// z = a * exp(-x^2 / (2 w^2)): a smooth ridge along the y axis (a valley if
// a < 0).  On the crest x = 0 the principal curvatures, for the upward normal
// and this package's sign convention (positive when bending away from the
// normal), are a / w^2 across the ridge (along x) and 0 along it (along y).
struct Gaussian_ridge
{
  double a = 1.0, w = 1.0;
  double z(double x, double) const { return a * std::exp(-x * x / (2 * w * w)); }
  double dz_dx(double x, double y) const { return -x / (w * w) * z(x, y); }
  double dz_dy(double, double) const { return 0.0; }
  double crest_curvature() const { return a / (w * w); }
};

// z = (x^2 - y^2) / (2 R): a saddle whose principal curvatures at the origin,
// for the upward normal and this package's convention, are -1/R along x (the
// surface bends up, towards the normal) and +1/R along y.
struct Saddle
{
  double R = 1.0;
  double z(double x, double y) const { return (x * x - y * y) / (2 * R); }
  double dz_dx(double x, double) const { return x / R; }
  double dz_dy(double, double y) const { return -y / R; }
};

// z = c + a x + b y.
struct Plane
{
  double a = 0.0, b = 0.0, c = 0.0;
  double z(double x, double y) const { return c + a * x + b * y; }
  double dz_dx(double, double) const { return a; }
  double dz_dy(double, double) const { return b; }
};

// A jittered grid over [-half_x, half_x] x [-half_y, half_y] of step
// `spacing` (each node moved uniformly by up to +-jitter * spacing / 2 in x and
// y), lifted onto the height field, then moved by Gaussian noise of standard
// deviation `noise` along z.  `normals` are the exact upward unit normals at
// the noise-free positions.
template <class HeightField>
Surface_sample sample_height_field(const HeightField& f, double half_x, double half_y, double spacing,
                                   double jitter = 0.8, double noise = 0.0, unsigned seed = 42)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  std::normal_distribution<double> g(0.0, 1.0);
  Surface_sample s;
  const int nx = int(std::floor(half_x / spacing)), ny = int(std::floor(half_y / spacing));
  for (int i = -nx; i <= nx; ++i)
    for (int j = -ny; j <= ny; ++j) {
      const double x = i * spacing + jitter * spacing * u(rng);
      const double y = j * spacing + jitter * spacing * u(rng);
      const double z = f.z(x, y) + (noise > 0 ? noise * g(rng) : 0.0);
      s.points.emplace_back(x, y, z);
      s.normals.push_back(unit(Vector_3(-f.dz_dx(x, y), -f.dz_dy(x, y), 1.0)));
    }
  return s;
}

// ---------------------------------------------------------------------------
// Quadrics.

// Uniform points on the cap of the sphere of radius r centred at `center`
// within `max_angle` (radians) of the +z pole; outward normals.
inline Surface_sample sample_sphere_patch(std::size_t n, double r, double max_angle,
                                          const Point_3& center = Point_3(0, 0, 0),
                                          double noise = 0.0, unsigned seed = 42)
{
  std::mt19937 rng(seed);
  const double pi = std::acos(-1.0);
  std::uniform_real_distribution<double> cos_theta(std::cos(max_angle), 1.0), phi(0.0, 2 * pi);
  std::normal_distribution<double> g(0.0, 1.0);
  Surface_sample s;
  for (std::size_t i = 0; i < n; ++i) {
    const double c = cos_theta(rng), sn = std::sqrt(std::max(0.0, 1 - c * c)), p = phi(rng);
    const Vector_3 normal(sn * std::cos(p), sn * std::sin(p), c);
    const double radius = r + (noise > 0 ? noise * g(rng) : 0.0);
    s.points.push_back(center + radius * normal);
    s.normals.push_back(normal);
  }
  return s;
}

// Uniform points on the cylinder of radius r around the x axis, x in
// [-half_length, half_length]; outward normals.  Principal curvatures for the
// outward normal: 1/r across the axis, 0 along it.
inline Surface_sample sample_cylinder(std::size_t n, double r, double half_length, double noise = 0.0,
                                      unsigned seed = 42)
{
  std::mt19937 rng(seed);
  const double pi = std::acos(-1.0);
  std::uniform_real_distribution<double> x(-half_length, half_length), phi(0.0, 2 * pi);
  std::normal_distribution<double> g(0.0, 1.0);
  Surface_sample s;
  for (std::size_t i = 0; i < n; ++i) {
    const double px = x(rng), p = phi(rng);
    const Vector_3 normal(0.0, std::cos(p), std::sin(p));
    const double radius = r + (noise > 0 ? noise * g(rng) : 0.0);
    s.points.push_back(Point_3(px, 0, 0) + radius * normal);
    s.normals.push_back(normal);
  }
  return s;
}

// ---------------------------------------------------------------------------
// Curves and flat sets.

// `n` points uniformly spread on the segment [origin, origin + length * direction].
inline std::vector<Point_3> sample_segment(std::size_t n, const Point_3& origin, const Vector_3& direction,
                                           double length, unsigned seed = 42)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> t(0.0, length);
  const Vector_3 d = unit(direction);
  std::vector<Point_3> points;
  for (std::size_t i = 0; i < n; ++i) points.push_back(origin + t(rng) * d);
  return points;
}

// `n` points uniformly spread in the disk of radius r in the plane z = 0.
inline std::vector<Point_3> sample_disk(std::size_t n, double r, unsigned seed = 42)
{
  std::mt19937 rng(seed);
  const double pi = std::acos(-1.0);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Point_3> points;
  for (std::size_t i = 0; i < n; ++i) {
    const double rho = r * std::sqrt(u(rng)), phi = 2 * pi * u(rng);
    points.emplace_back(rho * std::cos(phi), rho * std::sin(phi), 0.0);
  }
  return points;
}

// `n` points with independent Gaussian coordinates of standard deviations
// (sx, sy, sz): an anisotropic blob whose covariance has principal axes x, y, z.
inline std::vector<Point_3> sample_gaussian_blob(std::size_t n, double sx, double sy, double sz,
                                                 unsigned seed = 42)
{
  std::mt19937 rng(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<Point_3> points;
  for (std::size_t i = 0; i < n; ++i) {
    const double x = sx * g(rng), y = sy * g(rng), z = sz * g(rng);
    points.emplace_back(x, y, z);
  }
  return points;
}

// ---------------------------------------------------------------------------
// Rigid motions.

// A uniformly random rotation (from a normalised Gaussian quaternion), as a
// row-major 3x3 matrix.
inline std::array<double, 9> random_rotation(std::mt19937& rng)
{
  std::normal_distribution<double> g(0.0, 1.0);
  double q[4] = {g(rng), g(rng), g(rng), g(rng)};
  const double l = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  for (double& c : q) c /= l;
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  return {1 - 2 * (y * y + z * z), 2 * (x * y - w * z),     2 * (x * z + w * y),
          2 * (x * y + w * z),     1 - 2 * (x * x + z * z), 2 * (y * z - w * x),
          2 * (x * z - w * y),     2 * (y * z + w * x),     1 - 2 * (x * x + y * y)};
}

inline Vector_3 rotate(const std::array<double, 9>& m, const Vector_3& v)
{
  return Vector_3(m[0] * v.x() + m[1] * v.y() + m[2] * v.z(), m[3] * v.x() + m[4] * v.y() + m[5] * v.z(),
                  m[6] * v.x() + m[7] * v.y() + m[8] * v.z());
}

// p -> R p + t.
inline std::vector<Point_3> rigid_motion(const std::vector<Point_3>& points, const std::array<double, 9>& m,
                                         const Vector_3& t)
{
  std::vector<Point_3> out;
  out.reserve(points.size());
  for (const Point_3& p : points) out.push_back(CGAL::ORIGIN + rotate(m, p - CGAL::ORIGIN) + t);
  return out;
}

} // namespace feature_curves_testing

#endif // FEATURE_CURVES_TEST_ANALYTIC_SURFACES_H
