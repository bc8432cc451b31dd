// Tests of phase 1, CGAL/Feature_curves/compute_principal_curvatures.h:
// analytic curvatures of quadrics and of a smooth ridge, CGAL's
// Monge_via_jet_fitting as an independent reference, orientation, duplicates,
// degenerate and bad input, the callback, and sequential/parallel agreement.
#include <CGAL/Feature_curves/compute_principal_curvatures.h>

#include <CGAL/Feature_curves/internal/Point_kd_tree.h>
#include <CGAL/Feature_curves/internal/Sheet_split.h>
#include <CGAL/Feature_curves/internal/orient_normals.h>

#include "analytic_surfaces.h"

#include <CGAL/Monge_via_jet_fitting.h>
#include <CGAL/compute_average_spacing.h>
#include <CGAL/property_map.h>
#include <CGAL/tags.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <iostream>
#include <limits>
#include <numeric>
#include <random>
#include <utility>
#include <vector>

namespace {

namespace FC = CGAL::Feature_curves;
namespace FCP = CGAL::Feature_curves::parameters;
using namespace feature_curves_testing;

typedef FC::Principal_curvatures<Kernel> Curvatures;
typedef std::pair<Point_3, Vector_3> Point_with_normal;
typedef CGAL::First_of_pair_property_map<Point_with_normal> Point_map;
typedef CGAL::Second_of_pair_property_map<Point_with_normal> Normal_map;

const double nan = std::numeric_limits<double>::quiet_NaN();
const double inf = std::numeric_limits<double>::infinity();

std::vector<Point_with_normal> with_normals(const std::vector<Point_3>& points,
                                            const std::vector<Vector_3>& normals)
{
  std::vector<Point_with_normal> out;
  for (std::size_t i = 0; i < points.size(); ++i) out.emplace_back(points[i], normals[i]);
  return out;
}

double length(const Vector_3& v) { return std::sqrt(v.squared_length()); }

// Median of a copy of `values`.
double median(std::vector<double> values)
{
  std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
  return values[values.size() / 2];
}

// Every field, bitwise.
void expect_identical(const Curvatures& a, const Curvatures& b, std::size_t i)
{
  ASSERT_EQ(a.valid, b.valid) << "point " << i;
  ASSERT_EQ(a.k_max, b.k_max) << "point " << i;
  ASSERT_EQ(a.k_min, b.k_min) << "point " << i;
  ASSERT_EQ(a.d_max, b.d_max) << "point " << i;
  ASSERT_EQ(a.d_min, b.d_min) << "point " << i;
  ASSERT_EQ(a.normal, b.normal) << "point " << i;
}

// (d_max, d_min, normal) is a direct orthonormal frame.
void expect_direct_orthonormal_frame(const Curvatures& c, double tolerance, std::size_t i)
{
  EXPECT_NEAR(length(c.d_max), 1.0, tolerance) << "point " << i;
  EXPECT_NEAR(length(c.d_min), 1.0, tolerance) << "point " << i;
  EXPECT_NEAR(length(c.normal), 1.0, tolerance) << "point " << i;
  EXPECT_NEAR(c.d_max * c.d_min, 0.0, tolerance) << "point " << i;
  EXPECT_NEAR(c.d_max * c.normal, 0.0, tolerance) << "point " << i;
  EXPECT_NEAR(c.d_min * c.normal, 0.0, tolerance) << "point " << i;
  EXPECT_NEAR(CGAL::cross_product(c.d_max, c.d_min) * c.normal, 1.0, tolerance) << "point " << i;
}

// ---------------------------------------------------------------------------
// Sphere

// Sphere of radius 2, 4000 uniform random points, k = 24, no noise.
// Analytic: k_max = k_min = +1/r for outward normals.  The degree-2 jet of a
// sphere is exact only to O(rho^2 / r^2), rho ~ 0.3 the neighbourhood size:
// asserted |k r - 1| <= 2% at every point and median <= 0.5%.
TEST(ComputePrincipalCurvatures, SphereHasCurvatureOneOverRadiusAndOutwardNormals)
{
  const double r = 2.0;
  const std::vector<Point_3> points = sample_sphere(4000, r, 0.0, 7);
  const auto c = FC::compute_principal_curvatures<CGAL::Sequential_tag>(points);
  ASSERT_EQ(c.size(), points.size());

  std::vector<double> errors;
  double worst = 0, worst_alignment = 1;
  for (std::size_t i = 0; i < points.size(); ++i) {
    ASSERT_TRUE(c[i].valid) << "point " << i;
    const Vector_3 radial = unit(points[i] - CGAL::ORIGIN);
    EXPECT_GT(c[i].normal * (points[i] - CGAL::ORIGIN), 0.0) << "inward normal at point " << i;
    worst_alignment = std::min(worst_alignment, c[i].normal * radial);
    for (double k : {c[i].k_max, c[i].k_min}) {
      errors.push_back(std::abs(k * r - 1.0));
      worst = std::max(worst, errors.back());
    }
    expect_direct_orthonormal_frame(c[i], 1e-9, i);
  }
  std::cout << "sphere r=2: max |k r - 1| = " << worst << ", median = " << median(errors)
            << ", min n.radial = " << worst_alignment << std::endl;
  EXPECT_LE(worst, 0.02);
  EXPECT_LE(median(errors), 0.01);
  EXPECT_GT(worst_alignment, 0.999);
}

// Inward user normals (of any length: here -2 p) flip the orientation: the same
// fits seen from the other side, so exactly k_max = -k_min(outward),
// k_min = -k_max(outward), the directions swapped, the normal negated.
TEST(ComputePrincipalCurvatures, InwardNormalMapGivesMinusOneOverRadius)
{
  const double r = 2.0;
  const std::vector<Point_3> points = sample_sphere(4000, r, 0.0, 7);
  std::vector<Vector_3> inward;
  for (const Point_3& p : points) inward.push_back(-2.0 * (p - CGAL::ORIGIN));
  const auto pwn = with_normals(points, inward);

  const auto outward = FC::compute_principal_curvatures<CGAL::Sequential_tag>(points);
  const auto c = FC::compute_principal_curvatures<CGAL::Sequential_tag>(
    pwn, CGAL::parameters::point_map(Point_map()).normal_map(Normal_map()));
  ASSERT_EQ(c.size(), points.size());
  double worst = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    ASSERT_TRUE(c[i].valid);
    EXPECT_LT(c[i].normal * (points[i] - CGAL::ORIGIN), 0.0) << "point " << i;
    worst = std::max({worst, std::abs(c[i].k_max * r + 1.0), std::abs(c[i].k_min * r + 1.0)});
    EXPECT_EQ(c[i].k_max, -outward[i].k_min) << "point " << i;
    EXPECT_EQ(c[i].k_min, -outward[i].k_max) << "point " << i;
    EXPECT_EQ(c[i].d_max, outward[i].d_min) << "point " << i;
    EXPECT_EQ(c[i].d_min, outward[i].d_max) << "point " << i;
    EXPECT_EQ(c[i].normal, -outward[i].normal) << "point " << i;
    expect_direct_orthonormal_frame(c[i], 1e-9, i);
  }
  EXPECT_LE(worst, 0.02);
}

// ---------------------------------------------------------------------------
// Cylinder

// Cylinder of radius 1 around the x axis, |x| <= 3, 8000 uniform random
// points; checked on |x| <= 2.5 (away from the open ends).  Analytic for the
// outward normal: k_max = 1/r, k_min = 0, d_max across the axis, d_min and
// feature_direction() along it.  Asserted: |k_max r - 1| <= 3%,
// |k_min| r <= 0.03, |d_max . x| <= 0.05, |d_min . x| >= 0.999, normals outward.
TEST(ComputePrincipalCurvatures, CylinderHasOneOverRadiusAcrossAndZeroAlongTheAxis)
{
  const double r = 1.0;
  const Surface_sample s = sample_cylinder(8000, r, 3.0, 0.0, 11);
  const auto c = FC::compute_principal_curvatures<CGAL::Sequential_tag>(s.points);
  ASSERT_EQ(c.size(), s.points.size());
  const Vector_3 axis(1, 0, 0);
  double e_max = 0, e_min = 0, worst_across = 0, worst_along = 1;
  std::size_t checked = 0;
  for (std::size_t i = 0; i < s.points.size(); ++i) {
    ASSERT_TRUE(c[i].valid);
    EXPECT_GT(c[i].normal * s.normals[i], 0.99) << "point " << i;
    if (std::abs(s.points[i].x()) > 2.5) continue;
    ++checked;
    e_max = std::max(e_max, std::abs(c[i].k_max * r - 1.0));
    e_min = std::max(e_min, std::abs(c[i].k_min * r));
    worst_across = std::max(worst_across, std::abs(c[i].d_max * axis));
    worst_along = std::min(worst_along, std::abs(c[i].d_min * axis));
    EXPECT_EQ(c[i].feature_direction(), c[i].d_min);
    EXPECT_EQ(c[i].cross_direction(), c[i].d_max);
    EXPECT_EQ(c[i].feature_curvature(), c[i].k_max);
  }
  std::cout << "cylinder r=1 (" << checked << " points): max |k_max r - 1| = " << e_max
            << ", max |k_min r| = " << e_min << ", max |d_max.x| = " << worst_across
            << ", min |d_min.x| = " << worst_along << std::endl;
  EXPECT_GT(checked, 6000u);
  EXPECT_LE(e_max, 0.03);
  EXPECT_LE(e_min, 0.03);
  EXPECT_LE(worst_across, 0.05);
  EXPECT_GE(worst_along, 0.999);
}

// ---------------------------------------------------------------------------
// CGAL's Monge_via_jet_fitting as the reference

// The k nearest points of `points[i]`, itself first then by increasing
// distance, by brute force.
std::vector<Point_3> brute_force_neighborhood(const std::vector<Point_3>& points, std::size_t i, std::size_t k)
{
  std::vector<std::pair<double, std::size_t>> by_distance;
  for (std::size_t j = 0; j < points.size(); ++j)
    if (j != i) by_distance.emplace_back(CGAL::squared_distance(points[i], points[j]), j);
  std::partial_sort(by_distance.begin(), by_distance.begin() + (k - 1), by_distance.end());
  std::vector<Point_3> neighborhood(1, points[i]);
  for (std::size_t j = 0; j + 1 < k; ++j) neighborhood.push_back(points[by_distance[j].second]);
  return neighborhood;
}

struct Fit_case
{
  std::size_t k, degree_fitting, degree_monge;
};

class AgainstMongeViaJetFitting : public ::testing::TestWithParam<Fit_case>
{};

// Noisy Gaussian ridge (a = 0.6, w = 0.5, noise 0.005 along z, 31 x 31
// jittered grid of step 0.1).  For every point: our curvatures are minus
// CGAL's once CGAL's Monge form is made to comply with our normal
// (ours k_max = -CGAL k_min, ours k_min = -CGAL k_max), within 1e-9 relative
// to max(1, |k|); normals equal within 1e-9; directions equal up to sign
// (1 - |cos| <= 1e-9) where the principal curvatures differ by more than 1e-3
// (elsewhere the directions are not defined).
TEST_P(AgainstMongeViaJetFitting, CurvaturesAndDirectionsMatchCgalsFit)
{
  const Fit_case fit = GetParam();
  const Surface_sample s = sample_height_field(Gaussian_ridge{0.6, 0.5}, 1.5, 1.5, 0.1, 0.8, 0.005, 5);
  const auto c = FC::compute_principal_curvatures<CGAL::Sequential_tag>(
    s.points, FCP::number_of_neighbors(fit.k).degree_fitting(fit.degree_fitting).degree_monge(fit.degree_monge));
  ASSERT_EQ(c.size(), s.points.size());

  double worst_k = 0, worst_d = 0, worst_n = 0;
  std::size_t directions_checked = 0;
  for (std::size_t i = 0; i < s.points.size(); ++i) {
    ASSERT_TRUE(c[i].valid) << "point " << i;
    const std::vector<Point_3> neighborhood = brute_force_neighborhood(s.points, i, fit.k);
    CGAL::Monge_via_jet_fitting<Kernel> fitter;
    auto monge = fitter(neighborhood.begin(), neighborhood.end(), fit.degree_fitting, fit.degree_monge);
    monge.comply_wrt_given_normal(c[i].normal);
    const double cgal_k1 = monge.principal_curvatures(0), cgal_k2 = monge.principal_curvatures(1);
    const double scale = std::max({1.0, std::abs(cgal_k1), std::abs(cgal_k2)});
    const double ek = std::max(std::abs(c[i].k_max + cgal_k2), std::abs(c[i].k_min + cgal_k1)) / scale;
    EXPECT_LE(ek, 1e-9) << "point " << i << ": ours (" << c[i].k_max << ", " << c[i].k_min
                        << "), CGAL (" << cgal_k1 << ", " << cgal_k2 << ")";
    worst_k = std::max(worst_k, ek);
    const double en = length(c[i].normal - monge.normal_direction());
    EXPECT_LE(en, 1e-9) << "point " << i;
    worst_n = std::max(worst_n, en);
    if (std::abs(cgal_k1 - cgal_k2) > 1e-3) {
      ++directions_checked;
      const double ed = std::max(1 - std::abs(c[i].d_max * monge.minimal_principal_direction()),
                                 1 - std::abs(c[i].d_min * monge.maximal_principal_direction()));
      EXPECT_LE(ed, 1e-9) << "point " << i;
      worst_d = std::max(worst_d, ed);
    }
  }
  std::cout << "k=" << fit.k << " degrees " << fit.degree_fitting << "/" << fit.degree_monge
            << ": max relative curvature difference " << worst_k << ", normal " << worst_n
            << ", direction (1-|cos|) " << worst_d << " on " << directions_checked << " of "
            << s.points.size() << " points" << std::endl;
  EXPECT_GT(directions_checked, s.points.size() * 9 / 10);
}

INSTANTIATE_TEST_SUITE_P(Degrees, AgainstMongeViaJetFitting,
                         ::testing::Values(Fit_case{24, 2, 2}, Fit_case{40, 3, 3}, Fit_case{60, 4, 2}));

// Orientation on its own: 40 separate small spheres and one large one, each
// point's true outward normal tilted by up to 0.2 rad and flipped at random.
// Each sphere is a component of the neighbour graph whose highest point faces
// +z, i.e. outward, so every normal must come out pointing outward; a wrong
// parity anywhere on a path of the spanning forest would flip a whole
// subtree.  The signs must not depend on the concurrency tag.
template <class Tag>
std::vector<signed char> orientation_signs(const std::vector<Point_3>& points, const std::vector<Vector_3>& normals)
{
  FC::internal::Progress progress;
  FC::internal::Neighbor_graph<Kernel> graph;
  graph.template build<Tag>(points, 12, progress);
  return FC::internal::orient_normals_along_mst<Tag, Kernel>(
    points, graph, [&](std::uint32_t i) { return normals[i]; });
}

TEST(OrientNormals, RandomlyFlippedNormalsOfManySpheresAllTurnOutward)
{
  std::mt19937 rng(5);
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::uniform_real_distribution<double> tilt(-0.1, 0.1);
  std::vector<Point_3> points;
  std::vector<Vector_3> outward, given;
  auto sphere = [&](const Point_3& centre, double radius, int count) {
    for (int i = 0; i < count; ++i) {
      Vector_3 d(gauss(rng), gauss(rng), gauss(rng));
      d = d / length(d);
      points.push_back(centre + radius * d);
      outward.push_back(d);
      Vector_3 n = d + Vector_3(tilt(rng), tilt(rng), tilt(rng));
      n = n / length(n);
      given.push_back(rng() % 2 ? n : -n);
    }
  };
  sphere(Point_3(0, 0, 0), 1.0, 20000);
  for (int s = 0; s < 40; ++s) sphere(Point_3(3.0 + 0.5 * (s % 8), 0.5 * (s / 8), 0), 0.1, 60);
  const std::vector<signed char> signs = orientation_signs<CGAL::Sequential_tag>(points, given);
  std::size_t inward = 0;
  for (std::size_t i = 0; i < points.size(); ++i) inward += signs[i] * (given[i] * outward[i]) < 0;
  EXPECT_EQ(inward, 0u);
#ifdef CGAL_LINKED_WITH_TBB
  EXPECT_TRUE(orientation_signs<CGAL::Parallel_tag>(points, given) == signs);
#endif
}

// ---------------------------------------------------------------------------
// The smooth ridge (the trap: the feature direction is that of the curvature
// of SMALLER magnitude).

// Gaussian ridge z = a exp(-x^2 / (2 w^2)), a = 0.5, w = 0.5, along y; jittered
// grid of step 0.04 on [-1.5, 1.5]^2.  Crest points: |x| <= 0.02, |y| <= 1.2.
// Analytic on the crest: dominant curvature a / w^2 = 2 (positive: a ridge for
// upward normals) across (x), 0 along (y).  Asserted on every crest point:
// |feature_direction() . y| > 0.99, |cross_direction() . x| > 0.99,
// |feature_curvature() - 2| <= 3% of 2, |secondary_curvature()| <= 0.05 * 2.
struct Crest_report
{
  std::size_t count = 0;
  double worst_curvature = 0, worst_secondary = 0, worst_along = 1, worst_across = 1;
};

Crest_report check_crest(const Surface_sample& s, const std::vector<Curvatures>& c, double expected)
{
  Crest_report report;
  for (std::size_t i = 0; i < s.points.size(); ++i) {
    if (std::abs(s.points[i].x()) > 0.02 || std::abs(s.points[i].y()) > 1.2) continue;
    ++report.count;
    const Curvatures& q = c[i];
    EXPECT_TRUE(q.valid);
    const double along = std::abs(q.feature_direction() * Vector_3(0, 1, 0));
    const double across = std::abs(q.cross_direction() * Vector_3(1, 0, 0));
    EXPECT_GT(along, 0.99) << "point " << i;
    EXPECT_GT(across, 0.99) << "point " << i;
    EXPECT_NEAR(q.feature_curvature(), expected, 0.03 * std::abs(expected)) << "point " << i;
    EXPECT_LE(std::abs(q.secondary_curvature()), 0.05 * std::abs(expected)) << "point " << i;
    report.worst_curvature = std::max(report.worst_curvature, std::abs(q.feature_curvature() / expected - 1));
    report.worst_secondary = std::max(report.worst_secondary, std::abs(q.secondary_curvature() / expected));
    report.worst_along = std::min(report.worst_along, along);
    report.worst_across = std::min(report.worst_across, across);
  }
  std::cout << report.count << " crest points: max relative error of the dominant curvature "
            << report.worst_curvature << ", max |secondary| / k " << report.worst_secondary
            << ", min |feature_direction.y| " << report.worst_along << ", min |cross_direction.x| "
            << report.worst_across << std::endl;
  return report;
}

TEST(ComputePrincipalCurvatures, GaussianRidgeFeatureDirectionRunsAlongTheCrest)
{
  const Gaussian_ridge ridge{0.5, 0.5};
  const Surface_sample s = sample_height_field(ridge, 1.5, 1.5, 0.04, 0.8, 0.0, 3);
  const auto c = FC::compute_principal_curvatures<CGAL::Sequential_tag>(s.points);
  ASSERT_EQ(c.size(), s.points.size());
  for (std::size_t i = 0; i < c.size(); ++i) ASSERT_GT(c[i].normal.z(), 0.0) << "downward normal at " << i;
  const Crest_report report = check_crest(s, c, ridge.crest_curvature());
  EXPECT_GT(report.count, 40u);
  // On the crest the dominant curvature is k_max, so the feature direction is d_min.
  for (std::size_t i = 0; i < s.points.size(); ++i)
    if (std::abs(s.points[i].x()) <= 0.02 && std::abs(s.points[i].y()) <= 1.2) {
      EXPECT_EQ(c[i].feature_curvature(), c[i].k_max);
      EXPECT_EQ(c[i].feature_direction(), c[i].d_min);
    }
}

// The same ridge seen with downward user normals: the crest bends towards the
// normal, so the dominant curvature is -a / w^2 (a valley for these normals),
// same directions, same tolerances.
TEST(ComputePrincipalCurvatures, GaussianRidgeWithDownwardNormalsIsAValley)
{
  const Gaussian_ridge ridge{0.5, 0.5};
  Surface_sample s = sample_height_field(ridge, 1.5, 1.5, 0.04, 0.8, 0.0, 3);
  std::vector<Vector_3> down;
  for (const Vector_3& n : s.normals) down.push_back(-n);
  const auto c = FC::compute_principal_curvatures<CGAL::Sequential_tag>(
    with_normals(s.points, down), CGAL::parameters::point_map(Point_map()).normal_map(Normal_map()));
  for (std::size_t i = 0; i < c.size(); ++i) ASSERT_LT(c[i].normal.z(), 0.0) << "upward normal at " << i;
  const Crest_report report = check_crest(s, c, -ridge.crest_curvature());
  EXPECT_GT(report.count, 40u);
}

// The mirrored surface z = -a exp(...) (a valley), normals oriented by the
// package (upward): dominant curvature -a / w^2 on the trough, carried by k_min,
// so the feature direction is d_max; same tolerances.
TEST(ComputePrincipalCurvatures, MirroredGaussianRidgeIsAValley)
{
  const Gaussian_ridge valley{-0.5, 0.5};
  const Surface_sample s = sample_height_field(valley, 1.5, 1.5, 0.04, 0.8, 0.0, 3);
  const auto c = FC::compute_principal_curvatures<CGAL::Sequential_tag>(s.points);
  for (std::size_t i = 0; i < c.size(); ++i) ASSERT_GT(c[i].normal.z(), 0.0) << "downward normal at " << i;
  const Crest_report report = check_crest(s, c, valley.crest_curvature());
  EXPECT_GT(report.count, 40u);
  for (std::size_t i = 0; i < s.points.size(); ++i)
    if (std::abs(s.points[i].x()) <= 0.02 && std::abs(s.points[i].y()) <= 1.2) {
      EXPECT_EQ(c[i].feature_curvature(), c[i].k_min);
      EXPECT_EQ(c[i].feature_direction(), c[i].d_max);
    }
}

// ---------------------------------------------------------------------------
// Saddle

// z = (x^2 - y^2) / (2 R), R = 0.8, jittered grid of step 0.05 on [-1, 1]^2
// plus the origin itself.  At the origin, analytic for the upward normal:
// k_max = +1/R along y, k_min = -1/R along x.  Asserted: |k_max R - 1| and
// |k_min R + 1| <= 3e-3, |k_max + k_min| R <= 3e-3, |d_max . y| and
// |d_min . x| >= 0.999, normal . z >= 0.9999.
TEST(ComputePrincipalCurvatures, SaddleHasOppositeCurvaturesAtTheOrigin)
{
  const Saddle saddle{0.8};
  Surface_sample s = sample_height_field(saddle, 1.0, 1.0, 0.05, 0.8, 0.0, 9);
  s.points.push_back(Point_3(0, 0, 0));
  const auto c = FC::compute_principal_curvatures<CGAL::Sequential_tag>(s.points);
  const Curvatures& o = c.back();
  ASSERT_TRUE(o.valid);
  const double R = saddle.R;
  std::cout << "saddle at the origin: k_max R = " << o.k_max * R << ", k_min R = " << o.k_min * R
            << ", |d_max.y| = " << std::abs(o.d_max.y()) << ", |d_min.x| = " << std::abs(o.d_min.x())
            << std::endl;
  EXPECT_NEAR(o.k_max * R, 1.0, 3e-3);
  EXPECT_NEAR(o.k_min * R, -1.0, 3e-3);
  EXPECT_NEAR((o.k_max + o.k_min) * R, 0.0, 3e-3);
  EXPECT_GE(std::abs(o.d_max * Vector_3(0, 1, 0)), 0.999);
  EXPECT_GE(std::abs(o.d_min * Vector_3(1, 0, 0)), 0.999);
  EXPECT_GE(o.normal.z(), 0.9999);
}

// ---------------------------------------------------------------------------
// Sequential and parallel runs agree bitwise.

template <class Tag>
class ConcurrencyTest : public ::testing::Test
{};
typedef ::testing::Types<CGAL::Sequential_tag, CGAL::Parallel_if_available_tag> Concurrency_tags;
TYPED_TEST_SUITE(ConcurrencyTest, Concurrency_tags);

// A noisy cube (sharp edges, corners, MST orientation across them): every
// field of every point equal to the sequential run's, bitwise.
TYPED_TEST(ConcurrencyTest, SameResultAsSequentialBitwise)
{
#ifdef CGAL_LINKED_WITH_TBB
  std::cout << "CGAL_LINKED_WITH_TBB: Parallel_if_available_tag is Parallel_tag" << std::endl;
#endif
  const std::vector<Point_3> points = sample_cube(12000, 1.0, 0.003, 21);
  const auto reference = FC::compute_principal_curvatures<CGAL::Sequential_tag>(points);
  const auto c = FC::compute_principal_curvatures<TypeParam>(points);
  ASSERT_EQ(c.size(), reference.size());
  for (std::size_t i = 0; i < c.size(); ++i) expect_identical(c[i], reference[i], i);
}

// The callback is told values in [0, 1], ending with 1; a callback that
// always returns false gives an empty result.
TYPED_TEST(ConcurrencyTest, CallbackValuesInUnitIntervalAndInterruption)
{
  const std::vector<Point_3> points = sample_sphere(3000, 1.0, 0.0, 4);
  std::vector<double> values;
  std::function<bool(double)> record = [&](double v) {
    values.push_back(v);
    return true;
  };
  const auto c = FC::compute_principal_curvatures<TypeParam>(points, CGAL::parameters::callback(record));
  EXPECT_EQ(c.size(), points.size());
  ASSERT_FALSE(values.empty());
  for (double v : values) {
    EXPECT_GE(v, 0.0);
    EXPECT_LE(v, 1.0);
  }
  EXPECT_EQ(values.back(), 1.0);

  const auto stopped = FC::compute_principal_curvatures<TypeParam>(
    points, CGAL::parameters::callback([](double) { return false; }));
  EXPECT_TRUE(stopped.empty());
}

// Sequentially the advancement never goes back; stopping half-way (a lambda
// passed directly) gives an empty result and no call after the refusal.
TEST(ComputePrincipalCurvatures, SequentialCallbackIsNonDecreasingAndStopsHalfWay)
{
  const std::vector<Point_3> points = sample_sphere(3000, 1.0, 0.0, 4);
  std::vector<double> values;
  const auto c = FC::compute_principal_curvatures<CGAL::Sequential_tag>(
    points, CGAL::parameters::callback([&](double v) {
      values.push_back(v);
      return true;
    }));
  EXPECT_EQ(c.size(), points.size());
  ASSERT_GT(values.size(), 10u);
  EXPECT_EQ(values.front(), 0.0);
  EXPECT_EQ(values.back(), 1.0);
  for (std::size_t i = 1; i < values.size(); ++i) EXPECT_GE(values[i], values[i - 1]) << "call " << i;

  std::size_t calls = 0, calls_after_refusal = 0;
  bool refused = false;
  const auto stopped = FC::compute_principal_curvatures<CGAL::Sequential_tag>(
    points, CGAL::parameters::callback([&](double v) {
      ++calls;
      if (refused) ++calls_after_refusal;
      if (v >= 0.5) refused = true;
      return !refused;
    }));
  EXPECT_TRUE(stopped.empty());
  EXPECT_TRUE(refused);
  EXPECT_EQ(calls_after_refusal, 0u);
}

// ---------------------------------------------------------------------------
// Duplicates and degenerate input

// The duplicate merge on its own, over several blocks of its parallel loops:
// 15,000 distinct points, each given three times in shuffled order, so that
// groups of copies straddle the block boundaries.  Every input point must map
// to a distinct point equal to it, and both tags must give the same merge.
TEST(InputPoints, CopiesAcrossBlocksMergeIntoOneDistinctPoint)
{
  const std::vector<Point_3> once = sample_sphere(15000, 1.0, 0.0, 3);
  std::vector<Point_3> input;
  for (int copy = 0; copy < 3; ++copy) input.insert(input.end(), once.begin(), once.end());
  std::shuffle(input.begin(), input.end(), std::mt19937(8));
  const CGAL::Identity_property_map<Point_3> map;
  const auto merged = FC::internal::read_input_points<Kernel, CGAL::Sequential_tag>(input, map);
  ASSERT_EQ(merged.unique_points.size(), once.size());
  ASSERT_EQ(merged.unique_index.size(), input.size());
  std::size_t wrong = 0;
  for (std::size_t i = 0; i < input.size(); ++i) wrong += merged.unique_points[merged.unique_index[i]] != input[i];
  EXPECT_EQ(wrong, 0u);
  std::vector<Point_3> sorted = merged.unique_points;
  std::sort(sorted.begin(), sorted.end());
  EXPECT_TRUE(std::adjacent_find(sorted.begin(), sorted.end()) == sorted.end());
#ifdef CGAL_LINKED_WITH_TBB
  const auto parallel = FC::internal::read_input_points<Kernel, CGAL::Parallel_tag>(input, map);
  EXPECT_TRUE(parallel.unique_points == merged.unique_points);
  EXPECT_TRUE(parallel.unique_index == merged.unique_index);
#endif
}

// Every point three times, either as three copies of the cloud or as three
// consecutive copies of each point: each copy gets exactly (bitwise) the
// values of the cloud given once.
TEST(ComputePrincipalCurvatures, TriplicatedPointsGiveTheSameValues)
{
  const std::vector<Point_3> once = sample_sphere(2000, 1.0, 0.002, 13);
  std::vector<Point_3> concatenated, interleaved;
  for (int copy = 0; copy < 3; ++copy) concatenated.insert(concatenated.end(), once.begin(), once.end());
  for (const Point_3& p : once)
    for (int copy = 0; copy < 3; ++copy) interleaved.push_back(p);

  const auto reference = FC::compute_principal_curvatures<CGAL::Sequential_tag>(once);
  const auto a = FC::compute_principal_curvatures<CGAL::Sequential_tag>(concatenated);
  const auto b = FC::compute_principal_curvatures<CGAL::Sequential_tag>(interleaved);
  ASSERT_EQ(a.size(), 3 * once.size());
  ASSERT_EQ(b.size(), 3 * once.size());
  for (std::size_t i = 0; i < once.size(); ++i) {
    ASSERT_TRUE(reference[i].valid);
    for (std::size_t copy = 0; copy < 3; ++copy) {
      expect_identical(a[copy * once.size() + i], reference[i], i);
      expect_identical(b[3 * i + copy], reference[i], i);
    }
  }
}

// 60 collinear points (on a line of direction (1, 2, -3), so the coordinates
// carry rounding): no exception, every point invalid with zero curvatures.
TEST(ComputePrincipalCurvatures, CollinearPointsAreInvalidWithoutThrowing)
{
  const std::vector<Point_3> points = sample_segment(60, Point_3(1, -2, 0.5), Vector_3(1, 2, -3), 5.0, 8);
  std::vector<Curvatures> c;
  ASSERT_NO_THROW(c = FC::compute_principal_curvatures<CGAL::Sequential_tag>(points));
  ASSERT_EQ(c.size(), points.size());
  std::size_t valid = 0;
  double largest = 0;
  for (std::size_t i = 0; i < c.size(); ++i) {
    if (c[i].valid) ++valid;
    largest = std::max({largest, std::abs(c[i].k_max), std::abs(c[i].k_min)});
    if (!c[i].valid) {
      EXPECT_EQ(c[i].k_max, 0.0) << "point " << i;
      EXPECT_EQ(c[i].k_min, 0.0) << "point " << i;
    }
  }
  std::cout << "collinear: " << valid << " of " << c.size() << " points reported valid, max |k| = "
            << largest << std::endl;
  EXPECT_EQ(valid, 0u) << "points on a line have no tangent plane";
}

// The same along a coordinate axis (no rounding off the line).
TEST(ComputePrincipalCurvatures, PointsOnAnAxisAreInvalidWithoutThrowing)
{
  const std::vector<Point_3> points = sample_segment(60, Point_3(0, 0, 0), Vector_3(0, 1, 0), 5.0, 8);
  std::vector<Curvatures> c;
  ASSERT_NO_THROW(c = FC::compute_principal_curvatures<CGAL::Sequential_tag>(points));
  std::size_t valid = 0;
  for (const Curvatures& q : c) valid += q.valid ? 1 : 0;
  EXPECT_EQ(valid, 0u);
}

// The tilted plane z = 1 + 0.3 x - 0.2 y (jittered grid of step 0.05): every
// point valid, |k_max| and |k_min| <= 1e-8 (the spacing is 0.05, so a
// curvature of 1e-8 bends the neighbourhood by ~1e-11), normal equal to the
// plane's upward normal within 1e-9.
TEST(ComputePrincipalCurvatures, PlaneHasNoCurvature)
{
  const Plane plane{0.3, -0.2, 1.0};
  const Surface_sample s = sample_height_field(plane, 1.0, 1.0, 0.05, 0.8, 0.0, 17);
  const auto c = FC::compute_principal_curvatures<CGAL::Sequential_tag>(s.points);
  const Vector_3 n = s.normals.front();
  double worst = 0, worst_normal = 0;
  for (std::size_t i = 0; i < c.size(); ++i) {
    ASSERT_TRUE(c[i].valid);
    worst = std::max({worst, std::abs(c[i].k_max), std::abs(c[i].k_min)});
    worst_normal = std::max(worst_normal, length(c[i].normal - n));
  }
  std::cout << "plane: max |k| = " << worst << ", max |n - n_plane| = " << worst_normal << std::endl;
  EXPECT_LE(worst, 1e-8);
  EXPECT_LE(worst_normal, 1e-9);
}

// Both sides of a thin wall: the planes z = 0 and z = 0.06, sampled every
// 0.05 (the wall is 1.2 spacings thick, far thinner than a neighbourhood of
// 24 points), with their outward normals.  With the normals, each fit keeps
// to its own side, which is a plane: no curvature (1e-8, as a single plane).
// Without them the fits take both sheets; the curvature this gives is printed.
TEST(ComputePrincipalCurvatures, NormalMapKeepsTheFitsOnTheirSideOfAThinWall)
{
  const double thickness = 0.06;
  const Surface_sample bottom = sample_height_field(Plane{}, 1.0, 1.0, 0.05, 0.8, 0.0, 17);
  const Surface_sample top = sample_height_field(Plane{0, 0, thickness}, 1.0, 1.0, 0.05, 0.8, 0.0, 18);
  std::vector<Point_3> points;
  std::vector<Vector_3> normals;
  for (const Point_3& p : bottom.points) {
    points.push_back(p);
    normals.emplace_back(0, 0, -1);
  }
  for (const Point_3& p : top.points) {
    points.push_back(p);
    normals.emplace_back(0, 0, 1);
  }
  const auto pwn = with_normals(points, normals);
  auto worst_curvature = [](const std::vector<Curvatures>& c) {
    double worst = 0;
    for (const Curvatures& ci : c) worst = std::max({worst, std::abs(ci.k_max), std::abs(ci.k_min)});
    return worst;
  };
  const auto c = FC::compute_principal_curvatures<CGAL::Sequential_tag>(
    pwn, CGAL::parameters::point_map(Point_map()).normal_map(Normal_map()));
  ASSERT_EQ(c.size(), points.size());
  for (std::size_t i = 0; i < c.size(); ++i) {
    ASSERT_TRUE(c[i].valid) << "point " << i;
    EXPECT_GT(c[i].normal * normals[i], 0.999) << "point " << i;
  }
  const double across = worst_curvature(FC::compute_principal_curvatures<CGAL::Sequential_tag>(points));
  std::cout << "thin wall: max |k| = " << worst_curvature(c) << " with its normals, " << across
            << " without" << std::endl;
  EXPECT_LE(worst_curvature(c), 1e-8);
}

// A plane sampled twice as densely on one side of x = 0 as on the other:
// away from the seam, the local scale of the dense side (four fifths of the
// points, so the typical spacing) is 1, and that of the sparse side is the
// ratio of the two sides' spacings (each measured on that side alone by
// CGAL::compute_average_spacing), within 10%; with a given neighbor_radius
// it is 1 everywhere.
TEST(ComputePrincipalCurvatures, LocalScaleFollowsTheDensity)
{
  const double h = 0.01;
  const Surface_sample dense = sample_height_field(Plane{}, 0.5, 0.5, h, 0.8, 0.0, 3);
  const Surface_sample sparse = sample_height_field(Plane{}, 0.5, 0.5, 2 * h, 0.8, 0.0, 4);
  std::vector<Point_3> left, right;
  for (const Point_3& p : dense.points)
    if (p.x() < 0) left.push_back(p);
  for (const Point_3& p : sparse.points)
    if (p.x() >= 0) right.push_back(p);
  std::vector<Point_3> points = left;
  points.insert(points.end(), right.begin(), right.end());
  const double s_left = CGAL::compute_average_spacing<CGAL::Sequential_tag>(left, 6);
  const double s_right = CGAL::compute_average_spacing<CGAL::Sequential_tag>(right, 6);
  const auto c = FC::compute_principal_curvatures<CGAL::Sequential_tag>(points);
  ASSERT_EQ(c.size(), points.size());
  std::vector<double> on_left, on_right;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const double x = points[i].x(), y = points[i].y();
    if (std::abs(y) > 0.4 || std::abs(x) > 0.4 || std::abs(x) < 0.1) continue; // away from seam and border
    (x < 0 ? on_left : on_right).push_back(c[i].local_scale);
  }
  auto median = [](std::vector<double> v) {
    std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(v.size() / 2), v.end());
    return v[v.size() / 2];
  };
  ASSERT_GT(on_left.size(), 100u);
  ASSERT_GT(on_right.size(), 100u);
  const double ratio = s_right / s_left;
  std::cout << "local scale: left " << median(on_left) << " (expected 1), right " << median(on_right)
            << " (expected " << ratio << ")" << std::endl;
  EXPECT_NEAR(median(on_left), 1.0, 0.1);
  EXPECT_NEAR(median(on_right), ratio, 0.1 * ratio);
  for (double v : on_left) EXPECT_NEAR(v, 1.0, 0.25);
  for (double v : on_right) EXPECT_NEAR(v, ratio, 0.25 * ratio);

  const auto fixed = FC::compute_principal_curvatures<CGAL::Sequential_tag>(points, CGAL::parameters::neighbor_radius(5 * h));
  for (const Curvatures& f : fixed) EXPECT_EQ(f.local_scale, 1.0);
}

// The same wall two average spacings thick, without normals: the rows are
// split at the gap between the sheets, so that every fit is of one plane.
TEST(ComputePrincipalCurvatures, WithoutNormalsTheFitsKeepToTheirSheet)
{
  const Surface_sample bottom = sample_height_field(Plane{}, 1.0, 1.0, 0.05, 0.8, 0.0, 17);
  const double s = CGAL::compute_average_spacing<CGAL::Sequential_tag>(bottom.points, 6);
  const Surface_sample top = sample_height_field(Plane{0, 0, 2 * s}, 1.0, 1.0, 0.05, 0.8, 0.0, 18);
  std::vector<Point_3> points = bottom.points;
  points.insert(points.end(), top.points.begin(), top.points.end());
  const auto c = FC::compute_principal_curvatures<CGAL::Sequential_tag>(points);
  ASSERT_EQ(c.size(), points.size());
  double worst = 0, worst_normal = 0;
  for (std::size_t i = 0; i < c.size(); ++i) {
    ASSERT_TRUE(c[i].valid) << "point " << i;
    worst = std::max({worst, std::abs(c[i].k_max), std::abs(c[i].k_min)});
    worst_normal = std::max(worst_normal, 1 - std::abs(c[i].normal.z()));
  }
  std::cout << "wall of 2 s without normals: max |k| = " << worst << ", max 1 - |n.z| = " << worst_normal << std::endl;
  EXPECT_LE(worst, 1e-8);
  EXPECT_LE(worst_normal, 1e-12);
}

// A crease is one sheet: its other face rises from the crease with no gap,
// so no row near the crease of two half-planes meeting at 90 degrees (nor at
// 150, a gentle one) is split, and the fit at the crease bends.
TEST(SheetSplit, TheFacesOfACreaseAreOneSheet)
{
  for (double opening_degrees : {90.0, 150.0}) {
    const double half = 0.5 * opening_degrees * 3.14159265358979323846 / 180;
    // Two half-planes through the y axis, at +-half from the vertical: z = |x| / tan(half).
    struct Wedge
    {
      double slope;
      double z(double x, double) const { return std::abs(x) * slope; }
      double dz_dx(double x, double) const { return x < 0 ? -slope : slope; }
      double dz_dy(double, double) const { return 0; }
    };
    const Surface_sample w = sample_height_field(Wedge{1 / std::tan(half)}, 0.6, 0.6, 0.05, 0.8, 0.0, 5);
    const FC::internal::Point_kd_tree tree(w.points);
    std::vector<FC::internal::Point_kd_tree::Neighbor> scratch;
    std::vector<std::uint32_t> row, kept;
    std::size_t split = 0, near = 0;
    for (std::size_t i = 0; i < w.points.size(); ++i) {
      const Point_3& p = w.points[i];
      if (std::abs(p.x()) > 0.3 || std::abs(p.y()) > 0.4) continue;
      ++near;
      tree.nearest({p.x(), p.y(), p.z()}, 24, scratch, row);
      std::iter_swap(row.begin(), std::find(row.begin(), row.end(), std::uint32_t(i))); // the point first
      split += FC::internal::split_sheets(w.points, row.data(), row.size(), kept);
    }
    EXPECT_GT(near, 100u);
    EXPECT_EQ(split, 0u) << opening_degrees << " degrees: " << split << " of " << near << " rows split";
  }
}

// ---------------------------------------------------------------------------
// Bad input

TEST(ComputePrincipalCurvatures, RefusesBadPointsAndNormals)
{
  const std::vector<Point_3> good = sample_sphere(200, 1.0, 0.0, 2);
  EXPECT_THROW(FC::compute_principal_curvatures<CGAL::Sequential_tag>(std::vector<Point_3>()),
               FC::Invalid_input_error);

  // Five distinct points (a degree-2 jet needs six), even repeated ten times.
  std::vector<Point_3> five(good.begin(), good.begin() + 5), five_repeated;
  for (int copy = 0; copy < 10; ++copy) five_repeated.insert(five_repeated.end(), five.begin(), five.end());
  EXPECT_THROW(FC::compute_principal_curvatures<CGAL::Sequential_tag>(five), FC::Invalid_input_error);
  EXPECT_THROW(FC::compute_principal_curvatures<CGAL::Sequential_tag>(five_repeated), FC::Invalid_input_error);
  std::vector<Point_3> six(good.begin(), good.begin() + 6);
  EXPECT_NO_THROW(FC::compute_principal_curvatures<CGAL::Sequential_tag>(six));
  // A degree-3 jet needs ten.
  std::vector<Point_3> nine(good.begin(), good.begin() + 9);
  EXPECT_THROW(FC::compute_principal_curvatures<CGAL::Sequential_tag>(
                 nine, FCP::number_of_neighbors(10).degree_fitting(3)),
               FC::Invalid_input_error);

  for (double bad : {nan, inf, -inf})
    for (int axis = 0; axis < 3; ++axis) {
      std::vector<Point_3> points = good;
      double xyz[3] = {points[17].x(), points[17].y(), points[17].z()};
      xyz[axis] = bad;
      points[17] = Point_3(xyz[0], xyz[1], xyz[2]);
      EXPECT_THROW(FC::compute_principal_curvatures<CGAL::Sequential_tag>(points), FC::Invalid_input_error)
        << "coordinate " << axis << " = " << bad;

      std::vector<Vector_3> normals;
      for (const Point_3& p : good) normals.push_back(p - CGAL::ORIGIN);
      double n[3] = {normals[33].x(), normals[33].y(), normals[33].z()};
      n[axis] = bad;
      normals[33] = Vector_3(n[0], n[1], n[2]);
      EXPECT_THROW(FC::compute_principal_curvatures<CGAL::Sequential_tag>(
                     with_normals(good, normals), CGAL::parameters::point_map(Point_map()).normal_map(Normal_map())),
                   FC::Invalid_input_error)
        << "normal coordinate " << axis << " = " << bad;
    }
}

TEST(ComputePrincipalCurvatures, RefusesParametersOutOfRange)
{
  const std::vector<Point_3> points = sample_sphere(300, 1.0, 0.0, 2);
  auto run = [&](const auto& np) { return FC::compute_principal_curvatures<CGAL::Sequential_tag>(points, np); };
  EXPECT_THROW(run(FCP::number_of_neighbors(0)), FC::Invalid_input_error);
  EXPECT_THROW(run(FCP::number_of_neighbors(5)), FC::Invalid_input_error);
  EXPECT_THROW(run(FCP::number_of_neighbors(10001)), FC::Invalid_input_error);
  EXPECT_THROW(run(FCP::number_of_neighbors(-24)), FC::Invalid_input_error);
  EXPECT_THROW(run(FCP::number_of_neighbors(12.5)), FC::Invalid_input_error);
  EXPECT_THROW(run(FCP::number_of_neighbors(9).degree_fitting(3)), FC::Invalid_input_error);
  EXPECT_THROW(run(CGAL::parameters::degree_fitting(1)), FC::Invalid_input_error);
  EXPECT_THROW(run(CGAL::parameters::degree_fitting(5)), FC::Invalid_input_error);
  EXPECT_THROW(run(CGAL::parameters::degree_fitting(2).degree_monge(3)), FC::Invalid_input_error);
  EXPECT_THROW(run(CGAL::parameters::degree_fitting(3).degree_monge(4)), FC::Invalid_input_error);
  EXPECT_THROW(run(CGAL::parameters::degree_monge(1)), FC::Invalid_input_error);
  // The limits themselves are accepted.
  EXPECT_NO_THROW(run(FCP::number_of_neighbors(6)));
  EXPECT_NO_THROW(run(FCP::number_of_neighbors(10000)));
  EXPECT_NO_THROW(run(FCP::number_of_neighbors(15).degree_fitting(4).degree_monge(4)));
}

} // namespace
