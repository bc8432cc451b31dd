// Tests of CGAL/Feature_curves/select_feature_candidates.h: thresholds on the
// dominant curvature, disabled types, and refused thresholds.
#include <CGAL/Feature_curves/select_feature_candidates.h>
#include <CGAL/Feature_curves/compute_principal_curvatures.h>
#include <CGAL/tags.h>

#include "synthetic_shapes.h"

#include <gtest/gtest.h>

#include <limits>
#include <vector>

namespace {

namespace FC = CGAL::Feature_curves;
using namespace feature_curves_testing;

typedef FC::Principal_curvatures<Kernel> Curvatures;
typedef FC::Feature_type Type;

const double nan = std::numeric_limits<double>::quiet_NaN();
const double inf = std::numeric_limits<double>::infinity();

Curvatures make(double k_max, double k_min, bool valid = true)
{
  Curvatures c;
  c.k_max = k_max;
  c.k_min = k_min;
  c.d_max = Vector_3(1, 0, 0);
  c.d_min = Vector_3(0, 1, 0);
  c.normal = Vector_3(0, 0, 1);
  c.valid = valid;
  return c;
}

// Hand-made curvatures and the labels expected for ridge_threshold 0.5 and
// valley_threshold -0.5: the dominant curvature (larger magnitude) decides,
// the comparison is strict, invalid points are never candidates.
struct Case
{
  Curvatures c;
  Type expected;
};

std::vector<Case> cases()
{
  return {
    {make(2.0, 0.1), Type::RIDGE},     // dominant k_max = 2
    {make(0.3, -0.8), Type::VALLEY},   // dominant k_min = -0.8 although k_max > 0
    {make(0.8, -0.6), Type::RIDGE},    // dominant k_max = 0.8
    {make(0.4, -0.4), Type::NONE},     // tie in magnitude: k_max = 0.4, below the threshold
    {make(0.5, 0.0), Type::NONE},      // exactly on the threshold: not above it
    {make(0.0, -0.5), Type::NONE},     // exactly on the threshold: not below it
    {make(0.50001, 0.0), Type::RIDGE},
    {make(0.0, -0.50001), Type::VALLEY},
    {make(0.2, 0.1), Type::NONE},
    {make(-0.1, -3.0), Type::VALLEY},
    {make(9.0, 1.0, false), Type::NONE}, // failed fit
    {make(-1.0, -9.0, false), Type::NONE},
  };
}

TEST(SelectFeatureCandidates, ThresholdsSelectTheRightPoints)
{
  std::vector<Curvatures> curvatures;
  for (const Case& c : cases()) curvatures.push_back(c.c);
  const std::vector<Type> labels = FC::select_feature_candidates(curvatures, 0.5, -0.5);
  ASSERT_EQ(labels.size(), curvatures.size());
  for (std::size_t i = 0; i < labels.size(); ++i)
    EXPECT_EQ(int(labels[i]), int(cases()[i].expected)) << "case " << i;
  EXPECT_TRUE(FC::select_feature_candidates(std::vector<Curvatures>(), 0.5, -0.5).empty());
}

// With resolved parameters, each point's thresholds are divided by its
// local scale: where the cloud is twice as sparse, omega is twice as long and
// a crease of half the curvature passes.  The positional thresholds are the
// same everywhere.
TEST(SelectFeatureCandidates, ResolvedThresholdsFollowTheLocalScale)
{
  FC::Detection_parameters p;
  p.ridge_threshold = 0.5;
  p.valley_threshold = -0.5;
  std::vector<Curvatures> curvatures = {make(0.3, 0.0), make(0.3, 0.0), make(0.0, -0.3), make(0.0, -0.3)};
  curvatures[1].local_scale = 2.0; // 0.3 * 2 > 0.5
  curvatures[3].local_scale = 1.5; // -0.3 * 1.5 = -0.45, not below -0.5
  const std::vector<Type> labels = FC::select_feature_candidates(curvatures, p);
  EXPECT_EQ(int(labels[0]), int(Type::NONE));
  EXPECT_EQ(int(labels[1]), int(Type::RIDGE));
  EXPECT_EQ(int(labels[2]), int(Type::NONE));
  EXPECT_EQ(int(labels[3]), int(Type::NONE));
  curvatures[3].local_scale = 2.0;
  EXPECT_EQ(int(FC::select_feature_candidates(curvatures, p)[3]), int(Type::VALLEY));
  for (Type t : FC::select_feature_candidates(curvatures, 0.5, -0.5)) EXPECT_EQ(int(t), int(Type::NONE));
}

// The cases repeated over several blocks of the parallel loop.
TEST(SelectFeatureCandidates, ParallelTagLabelsEveryBlockAlike)
{
  const std::vector<Case> all = cases();
  std::vector<Curvatures> curvatures;
  for (int r = 0; r < 5000; ++r)
    for (const Case& c : all) curvatures.push_back(c.c);
  const std::vector<Type> labels = FC::select_feature_candidates<CGAL::Parallel_tag>(curvatures, 0.5, -0.5);
  ASSERT_EQ(labels.size(), curvatures.size());
  std::size_t wrong = 0;
  for (std::size_t i = 0; i < labels.size(); ++i) wrong += labels[i] != all[i % all.size()].expected;
  EXPECT_EQ(wrong, 0u);
}

// +infinity finds no ridges, -infinity no valleys; the other type is unchanged.
TEST(SelectFeatureCandidates, InfiniteThresholdsDisableAType)
{
  std::vector<Curvatures> curvatures;
  for (const Case& c : cases()) curvatures.push_back(c.c);
  const auto no_ridges = FC::select_feature_candidates(curvatures, inf, -0.5);
  const auto no_valleys = FC::select_feature_candidates(curvatures, 0.5, -inf);
  const auto nothing = FC::select_feature_candidates(curvatures, inf, -inf);
  for (std::size_t i = 0; i < curvatures.size(); ++i) {
    const Type e = cases()[i].expected;
    EXPECT_EQ(int(no_ridges[i]), int(e == Type::RIDGE ? Type::NONE : e)) << "case " << i;
    EXPECT_EQ(int(no_valleys[i]), int(e == Type::VALLEY ? Type::NONE : e)) << "case " << i;
    EXPECT_EQ(int(nothing[i]), int(Type::NONE)) << "case " << i;
  }
}

TEST(SelectFeatureCandidates, RefusesWrongSignsAndNaN)
{
  const std::vector<Curvatures> curvatures{make(1.0, 0.0)};
  for (double ridge : {0.0, -0.0, -1.0, -inf, nan})
    EXPECT_THROW(FC::select_feature_candidates(curvatures, ridge, -0.5), FC::Invalid_input_error) << ridge;
  for (double valley : {0.0, -0.0, 1.0, inf, nan})
    EXPECT_THROW(FC::select_feature_candidates(curvatures, 0.5, valley), FC::Invalid_input_error) << valley;
}

// With phase 1 on a sphere of radius 2 (k = 1/2 everywhere within 2%): with
// outward normals every point is a ridge candidate for a threshold 0.4 and
// none for 0.6; with inward normals (the user's) every point is a valley.
TEST(SelectFeatureCandidates, SphereIsAllRidgeOutwardAndAllValleyInward)
{
  const std::vector<Point_3> points = sample_sphere(2000, 2.0, 0.0, 3);
  const auto outward = FC::compute_principal_curvatures<CGAL::Sequential_tag>(points);
  std::vector<std::pair<Point_3, Vector_3>> pwn;
  for (const Point_3& p : points) pwn.emplace_back(p, CGAL::ORIGIN - p);
  const auto inward = FC::compute_principal_curvatures<CGAL::Sequential_tag>(
    pwn, CGAL::parameters::point_map(CGAL::First_of_pair_property_map<std::pair<Point_3, Vector_3>>())
           .normal_map(CGAL::Second_of_pair_property_map<std::pair<Point_3, Vector_3>>()));
  const auto a = FC::select_feature_candidates(outward, 0.4, -0.4);
  const auto b = FC::select_feature_candidates(outward, 0.6, -0.4);
  const auto c = FC::select_feature_candidates(inward, 0.4, -0.4);
  for (std::size_t i = 0; i < points.size(); ++i) {
    EXPECT_EQ(int(a[i]), int(Type::RIDGE)) << "point " << i;
    EXPECT_EQ(int(b[i]), int(Type::NONE)) << "point " << i;
    EXPECT_EQ(int(c[i]), int(Type::VALLEY)) << "point " << i;
  }
}

} // namespace
