// Tests of CGAL/Feature_curves/Linearity_accumulator.h: the linearity
// (l1 - l2) / (l1 + l2) of a point spread, checked on analytic sets, for
// invariance under rigid motions, and against an independent brute-force
// maximum of Pearson's correlation over the rotations of the 2D projection.
#include <CGAL/Feature_curves/Linearity_accumulator.h>

#include "analytic_surfaces.h"

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <random>
#include <vector>

namespace {

namespace FC = CGAL::Feature_curves;
using namespace feature_curves_testing;

typedef FC::Linearity_accumulator<Kernel> Accumulator;

double linearity(const std::vector<Point_3>& points, const Point_3& origin)
{
  Accumulator a(origin);
  for (const Point_3& p : points) a.add(p);
  return a.linearity();
}

double linearity(const std::vector<Point_3>& points) { return linearity(points, points.front()); }

// ---------------------------------------------------------------------------
// Independent reference, with Eigen: the points relative to their mean, their
// covariance, its eigenvectors by Eigen's iterative solver, and Pearson's
// correlation computed from the projected samples.

struct Projection
{
  std::vector<double> u, v; // coordinates in the plane of the two largest axes
};

Eigen::MatrixXd centred(const std::vector<Point_3>& points)
{
  Eigen::MatrixXd X(points.size(), 3);
  for (std::size_t i = 0; i < points.size(); ++i)
    X.row(Eigen::Index(i)) << points[i].x(), points[i].y(), points[i].z();
  const Eigen::RowVector3d mean = X.colwise().mean();
  X.rowwise() -= mean;
  return X;
}

// Projection onto the plane of the two largest principal axes, in the basis of
// those axes turned by `angle` within the plane (angle 0: the principal axes).
Projection project(const std::vector<Point_3>& points, double angle)
{
  const Eigen::MatrixXd X = centred(points);
  const Eigen::Matrix3d covariance = X.transpose() * X / double(points.size());
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance); // ascending
  const Eigen::Vector3d e1 = solver.eigenvectors().col(2), e2 = solver.eigenvectors().col(1);
  const Eigen::Vector3d b1 = std::cos(angle) * e1 + std::sin(angle) * e2;
  const Eigen::Vector3d b2 = -std::sin(angle) * e1 + std::cos(angle) * e2;
  Projection p;
  const Eigen::VectorXd u = X * b1, v = X * b2;
  p.u.assign(u.data(), u.data() + u.size());
  p.v.assign(v.data(), v.data() + v.size());
  return p;
}

// Pearson's correlation of (x, y) = (u, v) turned by theta.
double pearson(const Projection& p, double theta)
{
  const double c = std::cos(theta), s = std::sin(theta);
  const std::size_t n = p.u.size();
  double mx = 0, my = 0;
  for (std::size_t i = 0; i < n; ++i) {
    mx += c * p.u[i] - s * p.v[i];
    my += s * p.u[i] + c * p.v[i];
  }
  mx /= double(n);
  my /= double(n);
  double sxy = 0, sxx = 0, syy = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double x = c * p.u[i] - s * p.v[i] - mx, y = s * p.u[i] + c * p.v[i] - my;
    sxy += x * y;
    sxx += x * x;
    syy += y * y;
  }
  return sxy / std::sqrt(sxx * syy);
}

// max over theta of |pearson|: a grid of 3600 angles over [0, pi), then a
// golden-section search around the best node.
double brute_force_max_correlation(const Projection& p)
{
  const double pi = std::acos(-1.0);
  const int steps = 3600;
  double best = -1, best_theta = 0;
  for (int i = 0; i < steps; ++i) {
    const double theta = pi * i / steps, r = std::abs(pearson(p, theta));
    if (r > best) {
      best = r;
      best_theta = theta;
    }
  }
  double a = best_theta - pi / steps, b = best_theta + pi / steps;
  const double g = (std::sqrt(5.0) - 1) / 2;
  for (int it = 0; it < 100 && b - a > 1e-13; ++it) {
    const double x1 = b - g * (b - a), x2 = a + g * (b - a);
    if (std::abs(pearson(p, x1)) > std::abs(pearson(p, x2))) b = x2;
    else a = x1;
  }
  return std::max(best, std::abs(pearson(p, (a + b) / 2)));
}

// ---------------------------------------------------------------------------

// 200 points on a segment of direction (1, 2, -3) (coordinates carry rounding
// off the line), and 200 on the x axis (exact): linearity 1 within 1e-12.
TEST(LinearityAccumulator, PointsOnALineGiveOne)
{
  const auto oblique = sample_segment(200, Point_3(1, -2, 0.5), Vector_3(1, 2, -3), 5.0, 3);
  const auto on_axis = sample_segment(200, Point_3(0, 0, 0), Vector_3(1, 0, 0), 5.0, 3);
  const double a = linearity(oblique), b = linearity(on_axis);
  std::cout << "line: 1 - linearity = " << 1 - a << " (oblique), " << 1 - b << " (on the x axis)"
            << std::endl;
  EXPECT_NEAR(a, 1.0, 1e-12);
  EXPECT_NEAR(b, 1.0, 1e-12);
}

// Exactly isotropic sets: the 12 vertices of a regular polygon in a tilted
// plane, and a regular polygon repeated on several radii: linearity 0 within
// 1e-9.  A uniform random disk of 20000 points: below 0.03 (the sampling
// fluctuation of l1 - l2 is ~ 1 / sqrt(n) relative).
TEST(LinearityAccumulator, IsotropicSetsGiveZero)
{
  const double pi = std::acos(-1.0);
  std::mt19937 rng(5);
  const auto rotation = random_rotation(rng);
  std::vector<Point_3> polygon, rings;
  for (int i = 0; i < 12; ++i) {
    const double t = 2 * pi * i / 12;
    polygon.emplace_back(std::cos(t), std::sin(t), 0.0);
    for (double r : {0.5, 1.0, 2.0}) rings.emplace_back(r * std::cos(t + r), r * std::sin(t + r), 0.0);
  }
  const double a = linearity(rigid_motion(polygon, rotation, Vector_3(3, -1, 2)));
  const double b = linearity(rigid_motion(rings, rotation, Vector_3(3, -1, 2)));
  const double c = linearity(sample_disk(20000, 1.5, 6));
  std::cout << "isotropic: polygon " << a << ", rings " << b << ", random disk " << c << std::endl;
  EXPECT_NEAR(a, 0.0, 1e-9);
  EXPECT_NEAR(b, 0.0, 1e-9);
  EXPECT_GE(c, 0.0);
  EXPECT_LT(c, 0.03);
}

// An elongated blob (standard deviations 3, 1, 0.2; 500 points) under 20 random
// rotations: the same linearity within 1e-12; under the rotations plus a
// translation by 1e7 (a random direction), accumulated relative to a point of
// the data: within 1e-7 (the coordinates themselves lose ~1e-9 of the spread
// at 1e7).
TEST(LinearityAccumulator, InvariantUnderRigidMotionsAndFarTranslations)
{
  const auto blob = sample_gaussian_blob(500, 3.0, 1.0, 0.2, 8);
  const double reference = linearity(blob);
  std::mt19937 rng(9);
  std::normal_distribution<double> g(0.0, 1.0);
  double worst_rotation = 0, worst_far = 0, worst_far_default_origin = 0;
  for (int trial = 0; trial < 20; ++trial) {
    const auto rotation = random_rotation(rng);
    const Vector_3 far = 1e7 * unit(Vector_3(g(rng), g(rng), g(rng)));
    const auto turned = rigid_motion(blob, rotation, Vector_3(0, 0, 0));
    const auto moved = rigid_motion(blob, rotation, far);
    worst_rotation = std::max(worst_rotation, std::abs(linearity(turned) - reference));
    worst_far = std::max(worst_far, std::abs(linearity(moved) - reference));
    worst_far_default_origin =
      std::max(worst_far_default_origin, std::abs(linearity(moved, Point_3(0, 0, 0)) - reference));
  }
  std::cout << "linearity " << reference << ": max change under rotations " << worst_rotation
            << ", under rotations + 1e7 translations " << worst_far
            << " (with the default origin (0,0,0), not asserted: " << worst_far_default_origin << ")"
            << std::endl;
  EXPECT_LE(worst_rotation, 1e-12);
  EXPECT_LE(worst_far, 1e-7);
}

// The measure equals the largest |Pearson correlation| over all rotations of
// the projection onto the plane of the two largest axes, computed by brute
// force from the projected samples (start frame turned by 0.3 rad from the
// principal axes): within 1e-6, on blobs of several elongations and
// thicknesses in random orientations.
TEST(LinearityAccumulator, EqualsBruteForceMaximumOfPearsonCorrelation)
{
  struct Shape
  {
    double sx, sy, sz;
  };
  std::mt19937 rng(10);
  unsigned seed = 100;
  for (const Shape& shape : {Shape{1.2, 1.0, 0.1}, Shape{2.0, 1.0, 0.5}, Shape{5.0, 1.0, 0.9},
                             Shape{20.0, 1.0, 0.3}, Shape{3.0, 2.0, 1.5}}) {
    const auto blob = sample_gaussian_blob(400, shape.sx, shape.sy, shape.sz, seed++);
    const auto points = rigid_motion(blob, random_rotation(rng), Vector_3(2, 5, -1));
    const double measured = linearity(points);
    const double reference = brute_force_max_correlation(project(points, 0.3));
    std::cout << "blob (" << shape.sx << ", " << shape.sy << ", " << shape.sz << "): linearity "
              << measured << ", brute-force max |r| " << reference << std::endl;
    EXPECT_NEAR(measured, reference, 1e-6);
  }
}

// The thesis' trap: Pearson's correlation of the projection measured in the
// principal axes themselves is zero by construction (|r| <= 1e-9), although
// the cloud is clearly elongated: the measure is (16 - 1) / (16 + 1) = 0.882
// for standard deviations 4 : 1 (asserted within 0.05, and > 0.8).
TEST(LinearityAccumulator, PearsonInPrincipalAxesIsZeroButTheMeasureIsNot)
{
  const auto blob = sample_gaussian_blob(1000, 4.0, 1.0, 0.1, 12);
  std::mt19937 rng(13);
  const auto points = rigid_motion(blob, random_rotation(rng), Vector_3(0, 0, 0));
  const double r = pearson(project(points, 0.0), 0.0);
  const double measured = linearity(points);
  std::cout << "elongated 4:1 cloud: Pearson in the principal axes " << r << ", linearity " << measured
            << std::endl;
  EXPECT_LE(std::abs(r), 1e-9);
  EXPECT_GT(measured, 0.8);
  EXPECT_NEAR(measured, 15.0 / 17.0, 0.05);
}

// principal_spread(): the two largest eigenvalues of the covariance (relative
// 1e-9) and the principal axis (1 - |cos| <= 1e-9), against Eigen.
TEST(LinearityAccumulator, PrincipalSpreadMatchesEigen)
{
  const auto blob = sample_gaussian_blob(300, 2.5, 1.0, 0.4, 14);
  std::mt19937 rng(15);
  const auto points = rigid_motion(blob, random_rotation(rng), Vector_3(-4, 1, 7));
  Accumulator a(points.front());
  for (const Point_3& p : points) a.add(p);
  double l1, l2;
  std::array<double, 3> axis;
  a.principal_spread(l1, l2, axis);

  const Eigen::MatrixXd X = centred(points);
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(X.transpose() * X / double(points.size()));
  EXPECT_NEAR(l1, solver.eigenvalues()(2), 1e-9 * solver.eigenvalues()(2));
  EXPECT_NEAR(l2, solver.eigenvalues()(1), 1e-9 * solver.eigenvalues()(2));
  const Eigen::Vector3d e1 = solver.eigenvectors().col(2);
  EXPECT_NEAR(std::abs(axis[0] * e1(0) + axis[1] * e1(1) + axis[2] * e1(2)), 1.0, 1e-9);
  EXPECT_EQ(a.size(), points.size());
}

// No spread (documented: 0 for fewer than two distinct points): 0 points,
// 1 point, 10 copies of one point give linearity 0, also when the copies are
// accumulated relative to another origin.
TEST(LinearityAccumulator, NoSpreadGivesZero)
{
  Accumulator empty;
  EXPECT_EQ(empty.size(), 0u);
  EXPECT_EQ(empty.linearity(), 0.0);
  Accumulator one;
  one.add(Point_3(1, 2, 3));
  EXPECT_EQ(one.linearity(), 0.0);
  Accumulator same(Point_3(1, 2, 3));
  for (int i = 0; i < 10; ++i) same.add(Point_3(1, 2, 3));
  EXPECT_EQ(same.size(), 10u);
  EXPECT_EQ(same.linearity(), 0.0);
  for (const Point_3& p : {Point_3(0.1, 0.7, 0.3), Point_3(-3.3, 1e3 / 7, 2.0 / 3)}) {
    Accumulator copies; // origin (0, 0, 0)
    for (int i = 0; i < 10; ++i) copies.add(p);
    EXPECT_NEAR(copies.linearity(), 0.0, 1e-12) << p;
  }
}

} // namespace
