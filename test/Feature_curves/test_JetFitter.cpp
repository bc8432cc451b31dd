// Tests of the concept JetFitter and of its two models,
// CGAL/Feature_curves/Quadric_jet_fitter.h (the default) and
// CGAL/Feature_curves/Monge_jet_fitter.h (CGAL's Monge_via_jet_fitting): the
// same typed tests for both against the analytic curvatures of paraboloids,
// at the origin and 1e7 away from it, each model with its own tolerance
// there (CGAL's PCA of absolute coordinates loses digits far from the
// origin); then both through phase 1, whose curvatures must agree.
#include <CGAL/Feature_curves/Monge_jet_fitter.h>
#include <CGAL/Feature_curves/Quadric_jet_fitter.h>
#include <CGAL/Feature_curves/compute_principal_curvatures.h>

#include "analytic_surfaces.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <string>
#include <utility>
#include <vector>

namespace {

namespace FC = CGAL::Feature_curves;
namespace FCP = CGAL::Feature_curves::parameters;
using namespace feature_curves_testing;

typedef FC::Principal_curvatures<Kernel> Curvatures;

// z = (a x^2 + b y^2) / 2 on the grid (i h, j h), |i|, |j| <= 3, the origin
// first, moved by `offset`.  The grid is symmetric in x and y, so the PCA
// frame is that of the axes and the quadric fits exactly: the curvatures at
// the origin are those of the surface, -a and -b for the upward normal in the
// package's convention, to rounding.
std::vector<Point_3> paraboloid_grid(double a, double b, double h, const Vector_3& offset)
{
  std::vector<Point_3> points(1, Point_3(0, 0, 0) + offset);
  for (int i = -3; i <= 3; ++i)
    for (int j = -3; j <= 3; ++j)
      if (i != 0 || j != 0) {
        const double x = i * h, y = j * h;
        points.push_back(Point_3(x, y, (a * x * x + b * y * y) / 2) + offset);
      }
  return points;
}

// The curvatures seen from the upward normal.
Curvatures upward(Curvatures c)
{
  if (c.normal.z() < 0) {
    const double k_max = c.k_max;
    c.k_max = -c.k_min;
    c.k_min = -k_max;
    c.normal = -c.normal;
  }
  return c;
}

// The largest error of k_max and k_min against the paraboloid's, relative to
// max(|a|, |b|); infinite for an invalid fit.
template <class Fitter>
double curvature_error(double a, double b, double h, const Vector_3& offset, std::size_t degree = 2)
{
  const std::vector<Point_3> points = paraboloid_grid(a, b, h, offset);
  const Curvatures c = upward(Fitter().template fit<Kernel>(
    points.size(), [&](std::size_t j) -> const Point_3& { return points[j]; }, degree, degree));
  if (!c.valid) return HUGE_VAL;
  const double k_max = std::max(-a, -b), k_min = std::min(-a, -b);
  return std::max(std::abs(c.k_max - k_max), std::abs(c.k_min - k_min)) / std::max(std::abs(a), std::abs(b));
}

// The relative error each model reaches, or `refused`: the fit is invalid.
// Near the origin, rounding.  1e7 away, on a grid of size 0.6 (h = 0.1) and
// of size 6 (h = 1, curvatures divided by 10): the package's PCA, relative to
// the point, keeps what the coordinates keep (measured: 6e-9 to 1.3e-8 and
// 0.9e-9 to 1.3e-9); CGAL's PCA of absolute coordinates (squares of 1e7,
// rounded to 0.016) keeps nothing of a spread of 0.01 and finds no tangent
// plane, and a few digits of a spread of 1 (measured: 1.4e-5 to 3.6e-5).
constexpr double refused = HUGE_VAL;

template <class Fitter>
struct Tolerance;
template <>
struct Tolerance<FC::Quadric_jet_fitter>
{
  static constexpr double origin = 1e-12, far_small = 1e-6, far_large = 1e-7;
};
template <>
struct Tolerance<FC::Monge_jet_fitter>
{
  static constexpr double origin = 1e-12, far_small = refused, far_large = 1e-4;
};

void expect_error_within(double error, double tolerance, const std::string& what)
{
  std::cout << what << ": relative error " << error << std::endl;
  if (tolerance == refused)
    EXPECT_EQ(error, refused) << what << ": expected the fit to be refused";
  else
    EXPECT_LE(error, tolerance) << what;
}

const std::vector<std::pair<double, double>> surfaces = {{1.5, -0.5}, {0.8, 0.3}, {-2.0, -0.25}};

const Vector_3 no_offset(0, 0, 0), far_offset(1e7, -1e7, 1e7);

template <class Fitter>
class JetFitterModel : public ::testing::Test
{};

typedef ::testing::Types<FC::Quadric_jet_fitter, FC::Monge_jet_fitter> Fitters;
TYPED_TEST_SUITE(JetFitterModel, Fitters);

TYPED_TEST(JetFitterModel, ParaboloidCurvaturesAtTheOrigin)
{
  for (const auto& ab : surfaces)
    expect_error_within(curvature_error<TypeParam>(ab.first, ab.second, 0.1, no_offset), Tolerance<TypeParam>::origin,
                        "a " + std::to_string(ab.first) + ", b " + std::to_string(ab.second));
}

TYPED_TEST(JetFitterModel, ParaboloidCurvaturesAtAnOffsetOf1e7)
{
  for (const auto& ab : surfaces) {
    const std::string what = "a " + std::to_string(ab.first) + ", b " + std::to_string(ab.second) + " at 1e7";
    expect_error_within(curvature_error<TypeParam>(ab.first, ab.second, 0.1, far_offset),
                        Tolerance<TypeParam>::far_small, what + ", size 0.6");
    expect_error_within(curvature_error<TypeParam>(ab.first / 10, ab.second / 10, 1.0, far_offset),
                        Tolerance<TypeParam>::far_large, what + ", size 6, curvatures / 10");
  }
}

TYPED_TEST(JetFitterModel, HigherDegreesFitTheParaboloidExactly)
{
  for (std::size_t degree : {3u, 4u}) {
    const double e = curvature_error<TypeParam>(1.5, -0.5, 0.1, no_offset, degree);
    std::cout << "degree " << degree << ": relative error " << e << std::endl;
    EXPECT_LE(e, 1e-9) << "degree " << degree;
  }
}

// A neighbourhood too thin for a tangent plane (collinear points) gives
// invalid curvatures.
TYPED_TEST(JetFitterModel, CollinearPointsHaveNoCurvature)
{
  std::vector<Point_3> points;
  for (int i = 0; i < 24; ++i) points.emplace_back(0.1 * i, 0.2 * i, -0.05 * i);
  const Curvatures c =
    TypeParam().template fit<Kernel>(points.size(), [&](std::size_t j) -> const Point_3& { return points[j]; }, 2, 2);
  EXPECT_FALSE(c.valid);
}

// Through phase 1 on a sphere of radius 2 (outward normals given): both
// fitters within 2% of 1/2, and within 1e-9 of each other.
TEST(JetFitterParameter, PhaseOneCurvaturesAgreeBetweenTheModels)
{
  const Surface_sample s = sample_sphere_patch(4000, 2.0, 1.2);
  std::vector<std::pair<Point_3, Vector_3>> points;
  for (std::size_t i = 0; i < s.points.size(); ++i) points.emplace_back(s.points[i], s.normals[i]);
  const auto maps = CGAL::parameters::point_map(CGAL::First_of_pair_property_map<std::pair<Point_3, Vector_3>>())
                      .normal_map(CGAL::Second_of_pair_property_map<std::pair<Point_3, Vector_3>>());
  const auto ours = FC::compute_principal_curvatures(points, maps);
  const auto cgal = FC::compute_principal_curvatures(points, FCP::combine(maps, FCP::jet_fitter(FC::Monge_jet_fitter())));
  ASSERT_EQ(ours.size(), cgal.size());
  double worst_analytic = 0, worst_between = 0;
  for (std::size_t i = 0; i < ours.size(); ++i) {
    ASSERT_TRUE(ours[i].valid && cgal[i].valid) << "point " << i;
    for (double k : {ours[i].k_max, ours[i].k_min, cgal[i].k_max, cgal[i].k_min})
      worst_analytic = std::max(worst_analytic, std::abs(k - 0.5) / 0.5);
    worst_between = std::max({worst_between, std::abs(ours[i].k_max - cgal[i].k_max),
                              std::abs(ours[i].k_min - cgal[i].k_min)});
  }
  std::cout << "sphere: worst relative error " << worst_analytic << ", worst difference " << worst_between
            << std::endl;
  EXPECT_LE(worst_analytic, 0.02);
  EXPECT_LE(worst_between, 1e-9);
}

} // namespace
