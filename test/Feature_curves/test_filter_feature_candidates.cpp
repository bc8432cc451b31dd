// Tests of phase 2, CGAL/Feature_curves/filter_feature_candidates.h, with its
// two policies (Oriented_ellipsoid_neighborhood.h, Growing_sphere_neighborhood.h)
// and user-written ones.  The curvatures are built by hand, so that each test
// controls the candidates' positions and feature directions.
#include <CGAL/Feature_curves/filter_feature_candidates.h>
#include <CGAL/Feature_curves/Growing_sphere_neighborhood.h>
#include <CGAL/Feature_curves/Oriented_ellipsoid_neighborhood.h>

#include "analytic_surfaces.h"

#include <CGAL/compute_average_spacing.h>
#include <CGAL/tags.h>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <iostream>
#include <limits>
#include <memory>
#include <mutex>
#include <random>
#include <string>
#include <vector>

namespace {

namespace FC = CGAL::Feature_curves;
namespace FCP = CGAL::Feature_curves::parameters;
using namespace feature_curves_testing;

typedef FC::Principal_curvatures<Kernel> Curvatures;
typedef FC::Feature_type Type;
typedef FC::Candidate_set<Kernel> Set;

const double nan = std::numeric_limits<double>::quiet_NaN();

// Scale of the layouts: candidates 0.1 apart along a band of three rows
// 0.05 apart (a band 0.1 wide), omega = 0.4, delta = 0.6.  Unless a test says
// otherwise, c = 0.4 and sigma_min = 0.6 (the thesis' values), given
// explicitly so that the tests do not move with the package's defaults.
const double omega = 0.4, delta = 0.6;

struct Phase2_settings
{
  double c = 0.4, sigma = 0.6;
};

void PrintTo(const Phase2_settings& s, std::ostream* os) { *os << "c " << s.c << ", sigma_min " << s.sigma; }

// A candidate layout: points, hand-made curvatures and the labels of phase 1.
struct Layout
{
  std::vector<Point_3> points;
  std::vector<Curvatures> curvatures;
  std::vector<Type> labels;

  // A candidate whose feature direction is `t` (unit, horizontal), normal +z,
  // dominant curvature +5 (ridge) or -5 (valley); (d_max, d_min, n) direct.
  std::size_t add(const Point_3& p, const Vector_3& t, Type type)
  {
    const Vector_3 n(0, 0, 1);
    Curvatures c;
    c.normal = n;
    c.valid = true;
    if (type == Type::VALLEY) {
      c.k_max = 0.0;
      c.k_min = -5.0;
      c.d_max = t;
      c.d_min = CGAL::cross_product(n, t);
    } else {
      c.k_max = type == Type::RIDGE ? 5.0 : 0.0;
      c.k_min = 0.0;
      c.d_max = CGAL::cross_product(t, n);
      c.d_min = t;
    }
    points.push_back(p);
    curvatures.push_back(c);
    labels.push_back(type);
    return points.size() - 1;
  }

  // A band of candidates along [a, b]: `rows` rows `row_spacing` apart,
  // `spacing` apart along the band, each moved by up to +-jitter in x and y.
  // Returns the indices added.
  std::vector<std::size_t> add_band(const Point_3& a, const Point_3& b, Type type, std::mt19937& rng,
                                    double spacing = 0.1, int rows = 3, double row_spacing = 0.05,
                                    double jitter = 0.01)
  {
    std::uniform_real_distribution<double> u(-jitter, jitter);
    const Vector_3 t = unit(b - a), across = CGAL::cross_product(Vector_3(0, 0, 1), t);
    const double length = std::sqrt((b - a).squared_length());
    const int columns = int(std::floor(length / spacing + 1e-9));
    std::vector<std::size_t> added;
    for (int i = 0; i <= columns; ++i)
      for (int r = 0; r < rows; ++r) {
        const Point_3 p = a + (i * spacing) * t + ((r - (rows - 1) / 2.0) * row_spacing) * across;
        added.push_back(add(p + Vector_3(u(rng), u(rng), 0), t, type));
      }
    return added;
  }
};

template <class Tag = CGAL::Sequential_tag, class Policy>
std::vector<Type> run(const Layout& l, const Policy& policy, Phase2_settings settings = Phase2_settings())
{
  return FC::filter_feature_candidates<Tag>(
    l.points, l.curvatures, l.labels,
    FC::parameters::combine(CGAL::parameters::neighbor_radius(omega), FCP::correlation_radius(delta),
                            FCP::ellipsoid_ratio(settings.c), FCP::correlation_threshold(settings.sigma),
                            FCP::neighborhood_policy(policy)));
}

std::size_t count_kept(const std::vector<Type>& result, const std::vector<std::size_t>& indices)
{
  std::size_t n = 0;
  for (std::size_t i : indices) n += result[i] != Type::NONE ? 1 : 0;
  return n;
}

const FC::Oriented_ellipsoid_neighborhood ellipsoid;
const FC::Growing_sphere_neighborhood sphere;

// ---------------------------------------------------------------------------
// A band along a line and isolated candidates

// A ridge band of 183 candidates along x in [-3, 3], 40 isolated ridge
// candidates (pairwise farther than 1.2 delta, farther than delta from the
// band, random feature directions) and 300 non-candidates: each policy keeps
// exactly the 183 band candidates, no isolated one, and labels nothing else.
Layout band_and_isolated(std::vector<std::size_t>& band, std::vector<std::size_t>& isolated,
                         std::vector<std::size_t>& others, Type type)
{
  std::mt19937 rng(42);
  Layout l;
  band = l.add_band(Point_3(-3, 0, 0), Point_3(3, 0, 0), type, rng);
  std::uniform_real_distribution<double> x(-3.5, 3.5), y(-4.0, 4.0), angle(0.0, 6.283185307179586);
  std::vector<Point_3> placed;
  while (placed.size() < 40) {
    const Point_3 p(x(rng), y(rng), 0.0);
    if (std::abs(p.y()) < delta + 0.1) continue;
    bool far = true;
    for (const Point_3& q : placed) far = far && CGAL::squared_distance(p, q) > 1.44 * delta * delta;
    if (!far) continue;
    placed.push_back(p);
    const double a = angle(rng);
    isolated.push_back(l.add(p, Vector_3(std::cos(a), std::sin(a), 0), type));
  }
  for (int i = 0; i < 300; ++i) others.push_back(l.add(Point_3(x(rng), y(rng), 0.0), Vector_3(1, 0, 0), Type::NONE));
  return l;
}

TEST(FilterFeatureCandidates, BothPoliciesKeepABandAndDropIsolatedCandidates)
{
  for (Type type : {Type::RIDGE, Type::VALLEY}) {
    std::vector<std::size_t> band, isolated, others;
    const Layout l = band_and_isolated(band, isolated, others, type);
    ASSERT_EQ(band.size(), 183u);
    for (int p = 0; p < 2; ++p) {
      const std::vector<Type> result = p == 0 ? run(l, ellipsoid) : run(l, sphere);
      ASSERT_EQ(result.size(), l.points.size());
      EXPECT_EQ(count_kept(result, band), band.size()) << (p == 0 ? "ellipsoid" : "sphere");
      EXPECT_EQ(count_kept(result, isolated), 0u) << (p == 0 ? "ellipsoid" : "sphere");
      EXPECT_EQ(count_kept(result, others), 0u);
      for (std::size_t i : band) EXPECT_EQ(int(result[i]), int(type));
    }
  }
}

// Ridges and valleys are filtered separately: a ridge band along x crossed by
// a valley band along y (a "+") is, for each type, a clean line: every
// candidate of both bands is kept with its type by both policies.  Within one
// type the same "+" loses candidates near the crossing with the growing
// sphere (the control that shows the separation matters).
TEST(FilterFeatureCandidates, RidgesAndValleysDoNotDisturbEachOther)
{
  std::mt19937 rng(3);
  Layout mixed;
  const auto ridges = mixed.add_band(Point_3(-3, 0, 0), Point_3(3, 0, 0), Type::RIDGE, rng);
  const auto valleys = mixed.add_band(Point_3(0, -3, 0), Point_3(0, 3, 0), Type::VALLEY, rng);
  Layout same = mixed;
  for (std::size_t i : valleys) {
    same.labels[i] = Type::RIDGE;
    same.curvatures[i].k_max = 5.0;
    same.curvatures[i].k_min = 0.0;
    same.curvatures[i].d_min = same.curvatures[i].d_max; // feature direction y
    same.curvatures[i].d_max = CGAL::cross_product(same.curvatures[i].d_min, Vector_3(0, 0, 1));
  }
  for (int p = 0; p < 2; ++p) {
    const auto result = p == 0 ? run(mixed, ellipsoid) : run(mixed, sphere);
    EXPECT_EQ(count_kept(result, ridges), ridges.size());
    EXPECT_EQ(count_kept(result, valleys), valleys.size());
    for (std::size_t i : ridges) EXPECT_EQ(int(result[i]), int(Type::RIDGE));
    for (std::size_t i : valleys) EXPECT_EQ(int(result[i]), int(Type::VALLEY));
    const auto crossed = p == 0 ? run(same, ellipsoid) : run(same, sphere);
    const std::size_t kept = count_kept(crossed, ridges) + count_kept(crossed, valleys);
    std::cout << "same-type crossing, " << (p == 0 ? "ellipsoid" : "growing sphere") << ": kept " << kept
              << " of " << ridges.size() + valleys.size() << std::endl;
    if (p == 1) {
      EXPECT_LT(kept, ridges.size() + valleys.size());
    }
  }
}

// ---------------------------------------------------------------------------
// The thesis' claims: T-junctions and interference of parallel features

// Counts the candidates within `radius` of `center`, and those kept.
struct Tally
{
  std::size_t total = 0, ellipsoid = 0, sphere = 0;
};

Tally tally(const Layout& l, const std::vector<Type>& by_ellipsoid, const std::vector<Type>& by_sphere,
            const Point_3& center, double radius)
{
  Tally t;
  for (std::size_t i = 0; i < l.points.size(); ++i) {
    if (l.labels[i] == Type::NONE || CGAL::squared_distance(l.points[i], center) > radius * radius) continue;
    ++t.total;
    t.ellipsoid += by_ellipsoid[i] != Type::NONE ? 1 : 0;
    t.sphere += by_sphere[i] != Type::NONE ? 1 : 0;
  }
  return t;
}

// The two claims are checked with the thesis' c = 0.4, sigma_min = 0.6 and
// with the package's defaults at the time of writing, c = 0.5,
// sigma_min = 0.75 (delta stays 0.6, six band widths).
class ThesisClaims : public ::testing::TestWithParam<Phase2_settings>
{};

INSTANTIATE_TEST_SUITE_P(Settings, ThesisClaims,
                         ::testing::Values(Phase2_settings{0.4, 0.6}, Phase2_settings{0.5, 0.75}),
                         [](const ::testing::TestParamInfo<Phase2_settings>& info) {
                           return info.param.c == 0.4 ? std::string("Thesis_c04_sigma060")
                                                      : std::string("Defaults_c05_sigma075");
                         });

// A bar along x in [-3, 3] and a stem along y from y = 0.1 to 3 ending on it
// (both ridge bands as above).  Counted: the candidates within delta of the
// junction (the origin).  Asserted: the ellipsoid keeps more of them than the
// growing sphere (the thesis' claim), and both keep every candidate farther
// than 2 delta from the junction.
TEST_P(ThesisClaims, EllipsoidKeepsMoreCandidatesNearATJunction)
{
  const Phase2_settings settings = GetParam();
  std::mt19937 rng(5);
  Layout l;
  l.add_band(Point_3(-3, 0, 0), Point_3(3, 0, 0), Type::RIDGE, rng);
  l.add_band(Point_3(0, 0.1, 0), Point_3(0, 3, 0), Type::RIDGE, rng);
  const auto by_ellipsoid = run(l, ellipsoid, settings);
  const auto by_sphere = run(l, sphere, settings);
  const Point_3 junction(0, 0, 0);
  for (double radius : {0.5 * delta, delta, 2 * delta}) {
    const Tally t = tally(l, by_ellipsoid, by_sphere, junction, radius);
    std::cout << "c " << settings.c << ", sigma_min " << settings.sigma << ": T-junction, candidates within "
              << radius << " of the junction: " << t.total << ", kept by the ellipsoid " << t.ellipsoid
              << ", by the growing sphere " << t.sphere << std::endl;
  }
  const Tally near = tally(l, by_ellipsoid, by_sphere, junction, delta);
  EXPECT_GT(near.ellipsoid, near.sphere);
  for (std::size_t i = 0; i < l.points.size(); ++i)
    if (CGAL::squared_distance(l.points[i], junction) > 4 * delta * delta) {
      EXPECT_NE(int(by_ellipsoid[i]), int(Type::NONE)) << l.points[i];
      EXPECT_NE(int(by_sphere[i]), int(Type::NONE)) << l.points[i];
    }
}

// Two parallel ridge bands along x in [-3, 3], their centre lines `gap` apart
// (gap = delta / 3, delta / 2, 2 delta / 3: closer than the neighbourhood
// size).  Counted: the candidates with |x| <= 2 (away from the band ends).
// The thesis' claim, as measured: at 2 delta / 3 the growing sphere loses a
// fifth of the candidates and the ellipsoid none; at delta / 2 the ellipsoid
// never keeps fewer (with c 0.5 it keeps four times more); at delta / 3 the
// two bands act as one thick line and neither policy loses anything, so
// there the claim has nothing to improve on.
TEST_P(ThesisClaims, EllipsoidKeepsMoreCandidatesBesideAParallelFeature)
{
  const Phase2_settings settings = GetParam();
  for (double gap : {delta / 3, delta / 2, 2 * delta / 3}) {
    std::mt19937 rng(6);
    Layout l;
    l.add_band(Point_3(-3, 0, 0), Point_3(3, 0, 0), Type::RIDGE, rng);
    l.add_band(Point_3(-3, gap, 0), Point_3(3, gap, 0), Type::RIDGE, rng);
    const auto by_ellipsoid = run(l, ellipsoid, settings);
    const auto by_sphere = run(l, sphere, settings);
    Tally t;
    for (std::size_t i = 0; i < l.points.size(); ++i) {
      if (std::abs(l.points[i].x()) > 2) continue;
      ++t.total;
      t.ellipsoid += by_ellipsoid[i] != Type::NONE ? 1 : 0;
      t.sphere += by_sphere[i] != Type::NONE ? 1 : 0;
    }
    std::cout << "c " << settings.c << ", sigma_min " << settings.sigma << ": parallel bands " << gap
              << " apart (delta " << delta << "): " << t.total << " candidates with |x| <= 2, kept by the ellipsoid "
              << t.ellipsoid << ", by the growing sphere " << t.sphere << std::endl;
    EXPECT_GE(t.ellipsoid, t.sphere) << "gap " << gap;
    if (gap > 0.6 * delta) EXPECT_GT(t.ellipsoid, t.sphere + t.total / 10) << "gap " << gap;
    if (gap < 0.4 * delta) {
      EXPECT_GE(t.ellipsoid, 0.95 * t.total) << "gap " << gap;
      EXPECT_GE(t.sphere, 0.95 * t.total) << "gap " << gap;
    }
  }
}

// ---------------------------------------------------------------------------
// The policies' values on hand-made neighbourhoods, against an independent
// computation: the linearity (l1 - l2) / (l1 + l2) of the two largest
// eigenvalues of the covariance, by Eigen.

double reference_linearity(const std::vector<Point_3>& points)
{
  if (points.size() < Set::minimum_neighborhood_size) return 0.0;
  Eigen::MatrixXd X(points.size(), 3);
  for (std::size_t i = 0; i < points.size(); ++i) X.row(Eigen::Index(i)) << points[i].x(), points[i].y(), points[i].z();
  X.rowwise() -= X.colwise().mean();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> s(X.transpose() * X / double(points.size()));
  const double l1 = s.eigenvalues()(2), l2 = s.eigenvalues()(1);
  return (l1 - l2) / (l1 + l2);
}

// A cross: 25 candidates on the x axis in [-0.6, 0.6] (the feature direction
// of each is x) and 4 on the y axis at +-0.25, +-0.28 (feature direction y).
// For the candidate at the origin, delta = 0.6, c = 0.4 (across semi-axis
// 0.24): the ellipsoid leaves the four out (linearity exactly 1, 1e-12);
// the growing sphere (0.5 delta to delta in 6 steps) returns the linearity of
// the first ball that reaches sigma_min, or the largest if none does,
// computed here by brute force with Eigen (1e-9).
struct Cross
{
  Layout layout;
  std::size_t center = 0;
  Cross()
  {
    for (int i = -12; i <= 12; ++i) {
      const std::size_t k = layout.add(Point_3(0.05 * i, 0, 0), Vector_3(1, 0, 0), Type::RIDGE);
      if (i == 0) center = k;
    }
    for (double y : {-0.28, -0.25, 0.25, 0.28}) layout.add(Point_3(0, y, 0), Vector_3(0, 1, 0), Type::RIDGE);
  }
  Set set(double threshold) const
  {
    std::vector<std::uint32_t> members(layout.points.size());
    for (std::uint32_t i = 0; i < members.size(); ++i) members[i] = i;
    return Set(layout.points, layout.curvatures, members, delta, 0.4, threshold, omega);
  }
  // Growing sphere by brute force.
  double growing_sphere(double threshold, double fraction = 0.5, unsigned steps = 6) const
  {
    double best = 0;
    for (unsigned s = 0; s < steps; ++s) {
      const double r = steps == 1 ? delta : delta * (fraction + (1 - fraction) * s / (steps - 1));
      std::vector<Point_3> inside;
      for (const Point_3& p : layout.points)
        if (CGAL::squared_distance(p, layout.points[center]) <= r * r) inside.push_back(p);
      if (inside.size() < Set::minimum_neighborhood_size) continue;
      const double value = reference_linearity(inside);
      if (value >= threshold) return value;
      best = std::max(best, value);
    }
    return best;
  }
};

TEST(FilterFeatureCandidates, PoliciesMeasureTheDocumentedNeighbourhoods)
{
  const Cross cross;
  for (double threshold : {0.6, 0.99}) {
    const Set set = cross.set(threshold);
    EXPECT_NEAR(ellipsoid.linearity(cross.center, set), 1.0, 1e-12);
    const double expected = cross.growing_sphere(threshold);
    std::cout << "cross, sigma_min " << threshold << ": growing sphere expected " << expected << std::endl;
    EXPECT_LT(expected, 0.99);
    EXPECT_NEAR(sphere.linearity(cross.center, set), expected, 1e-9);
    const FC::Growing_sphere_neighborhood other(0.25, 3);
    EXPECT_NEAR(other.linearity(cross.center, set), cross.growing_sphere(threshold, 0.25, 3), 1e-9);
    const FC::Growing_sphere_neighborhood fixed(1.0, 1);
    EXPECT_NEAR(fixed.linearity(cross.center, set), cross.growing_sphere(threshold, 1.0, 1), 1e-9);
  }
  // Fewer than five candidates in the neighbourhood: 0.
  Layout few;
  for (int i = 0; i < 4; ++i) few.add(Point_3(0.1 * i, 0, 0), Vector_3(1, 0, 0), Type::RIDGE);
  const Set small(few.points, few.curvatures, {0, 1, 2, 3}, delta, 0.4, 0.6, omega);
  EXPECT_EQ(ellipsoid.linearity(0, small), 0.0);
  EXPECT_EQ(sphere.linearity(0, small), 0.0);
}

// ---------------------------------------------------------------------------
// User-written policies

// Counts its calls and records what the candidate set tells it, then defers
// to the ellipsoid.  Copies share the record (the function copies the policy).
struct Record
{
  std::atomic<std::size_t> calls{0};
  std::mutex mutex;
  std::vector<std::vector<Point_3>> member_lists; // the positions of the members, sorted
  double radius = 0, ratio = 0, threshold = 0, neighbor_radius = 0;
};

struct Counting_policy
{
  std::shared_ptr<Record> record = std::make_shared<Record>();

  template <class CandidateSet>
  typename CandidateSet::FT linearity(std::size_t i, const CandidateSet& candidates) const
  {
    ++record->calls;
    {
      std::lock_guard<std::mutex> lock(record->mutex);
      std::vector<Point_3> members;
      for (std::uint32_t j : candidates.members()) members.push_back(candidates.point(j));
      std::sort(members.begin(), members.end());
      if (std::find(record->member_lists.begin(), record->member_lists.end(), members) ==
          record->member_lists.end())
        record->member_lists.push_back(members);
      record->radius = candidates.correlation_radius();
      record->ratio = candidates.ellipsoid_ratio();
      record->threshold = candidates.correlation_threshold();
      record->neighbor_radius = candidates.neighbor_radius();
    }
    return FC::Oriented_ellipsoid_neighborhood().linearity(i, candidates);
  }
};

// The user's policy is called once per candidate, sees the candidates of one
// type at a time and the parameters given, and its values decide: the result
// equals the ellipsoid's, which it defers to.
TEST(FilterFeatureCandidates, UsesAUserWrittenCountingPolicy)
{
  std::mt19937 rng(8);
  Layout l;
  const auto ridges = l.add_band(Point_3(-2, 0, 0), Point_3(2, 0, 0), Type::RIDGE, rng);
  const auto valleys = l.add_band(Point_3(-2, 1.5, 0), Point_3(2, 1.5, 0), Type::VALLEY, rng);
  for (int i = 0; i < 50; ++i) l.add(Point_3(0.1 * i, -2, 0), Vector_3(1, 0, 0), Type::NONE);
  const Counting_policy policy;
  const auto result = FC::filter_feature_candidates<CGAL::Sequential_tag>(
    l.points, l.curvatures, l.labels,
    FC::parameters::combine(CGAL::parameters::neighbor_radius(0.45), FCP::correlation_radius(0.7),
                            FCP::ellipsoid_ratio(0.3), FCP::correlation_threshold(0.55),
                            FCP::neighborhood_policy(policy)));
  EXPECT_EQ(policy.record->calls.load(), ridges.size() + valleys.size());
  // The members are indices of the package's order of the points: the
  // policy sees the candidates of each type, wherever they lie in the input.
  std::vector<Point_3> ridge_members, valley_members;
  for (auto i : ridges) ridge_members.push_back(l.points[i]);
  for (auto i : valleys) valley_members.push_back(l.points[i]);
  std::sort(ridge_members.begin(), ridge_members.end());
  std::sort(valley_members.begin(), valley_members.end());
  ASSERT_EQ(policy.record->member_lists.size(), 2u);
  EXPECT_EQ(policy.record->member_lists[0], ridge_members);
  EXPECT_EQ(policy.record->member_lists[1], valley_members);
  EXPECT_EQ(policy.record->radius, 0.7);
  EXPECT_EQ(policy.record->ratio, 0.3);
  EXPECT_EQ(policy.record->threshold, 0.55);
  EXPECT_EQ(policy.record->neighbor_radius, 0.45);
  const auto reference = FC::filter_feature_candidates<CGAL::Sequential_tag>(
    l.points, l.curvatures, l.labels,
    FC::parameters::combine(CGAL::parameters::neighbor_radius(0.45), FCP::correlation_radius(0.7),
                            FCP::ellipsoid_ratio(0.3), FCP::correlation_threshold(0.55)));
  EXPECT_EQ(result, reference);
}

// A k-nearest policy: the linearity of the (up to) 20 nearest candidates
// within delta, by brute force over `members()`, computed with Eigen.
// Through the function it keeps the 183 band candidates (20 neighbours span
// ~7 columns of the 3-row band) and none of the 40 isolated ones.
struct K_nearest_policy
{
  std::size_t k = 20;

  template <class CandidateSet>
  typename CandidateSet::FT linearity(std::size_t i, const CandidateSet& candidates) const
  {
    std::vector<std::pair<double, std::uint32_t>> by_distance;
    const double r2 = candidates.correlation_radius() * candidates.correlation_radius();
    for (std::uint32_t j : candidates.members()) {
      const double d2 = CGAL::squared_distance(candidates.point(i), candidates.point(j));
      if (d2 <= r2) by_distance.emplace_back(d2, j);
    }
    std::sort(by_distance.begin(), by_distance.end());
    by_distance.resize(std::min(by_distance.size(), k));
    std::vector<Point_3> nearest;
    for (const auto& d : by_distance) nearest.push_back(candidates.point(d.second));
    return reference_linearity(nearest);
  }
};

TEST(FilterFeatureCandidates, UsesAUserWrittenKNearestPolicy)
{
  std::vector<std::size_t> band, isolated, others;
  const Layout l = band_and_isolated(band, isolated, others, Type::RIDGE);
  const auto result = run(l, K_nearest_policy());
  EXPECT_EQ(count_kept(result, band), band.size());
  EXPECT_EQ(count_kept(result, isolated), 0u);
  EXPECT_EQ(count_kept(result, others), 0u);
}

// A policy returning a constant decides alone, against sigma_min = 0.6
// inclusive: 1 and 0.6 keep every candidate (the isolated ones too) and no
// other point; 0.59 keeps none.
struct Constant_policy
{
  double value;
  template <class CandidateSet>
  typename CandidateSet::FT linearity(std::size_t, const CandidateSet&) const
  {
    return value;
  }
};

TEST(FilterFeatureCandidates, ThePolicyValueDecidesAgainstTheThreshold)
{
  std::vector<std::size_t> band, isolated, others;
  const Layout l = band_and_isolated(band, isolated, others, Type::RIDGE);
  for (double value : {1.0, 0.6, 0.59}) {
    const auto result = run(l, Constant_policy{value});
    const std::size_t expected = value >= 0.6 ? 1 : 0;
    EXPECT_EQ(count_kept(result, band), expected * band.size()) << value;
    EXPECT_EQ(count_kept(result, isolated), expected * isolated.size()) << value;
    EXPECT_EQ(count_kept(result, others), 0u) << value;
  }
}

// ---------------------------------------------------------------------------
// Defaults

// Without parameters, the documented defaults (the named-parameter table of
// filter_feature_candidates): omega = 2.5 times the average spacing as CGAL
// defines it (CGAL::compute_average_spacing with 6 neighbours; relative
// 1e-9), delta = 3 omega, c = 0.5, sigma_min = 0.75, as the candidate set
// reports them.
TEST(FilterFeatureCandidates, DefaultParameters)
{
  std::vector<std::size_t> band, isolated, others;
  const Layout l = band_and_isolated(band, isolated, others, Type::RIDGE);
  const Counting_policy policy;
  FC::filter_feature_candidates<CGAL::Sequential_tag>(l.points, l.curvatures, l.labels,
                                                      FCP::neighborhood_policy(policy));
  const double spacing = CGAL::compute_average_spacing<CGAL::Sequential_tag>(l.points, 6);
  std::cout << "default omega " << policy.record->neighbor_radius << ", 2.5 x compute_average_spacing(6) "
            << 2.5 * spacing << std::endl;
  EXPECT_NEAR(policy.record->neighbor_radius, 2.5 * spacing, 1e-9 * spacing);
  EXPECT_NEAR(policy.record->radius, 3.0 * policy.record->neighbor_radius, 1e-12);
  EXPECT_EQ(policy.record->ratio, 0.5);
  EXPECT_EQ(policy.record->threshold, 0.75);
}

// ---------------------------------------------------------------------------
// Sequential and parallel runs agree; the callback stops the run.

template <class Tag>
class FilterConcurrencyTest : public ::testing::Test
{};
typedef ::testing::Types<CGAL::Sequential_tag, CGAL::Parallel_if_available_tag> Concurrency_tags;
TYPED_TEST_SUITE(FilterConcurrencyTest, Concurrency_tags);

TYPED_TEST(FilterConcurrencyTest, SameResultAsSequential)
{
  std::mt19937 rng(11);
  Layout l;
  l.add_band(Point_3(-3, 0, 0), Point_3(3, 0, 0), Type::RIDGE, rng);
  l.add_band(Point_3(0, 0.1, 0), Point_3(0, 3, 0), Type::RIDGE, rng);
  l.add_band(Point_3(-3, 0.3, 0), Point_3(3, 0.3, 0), Type::VALLEY, rng);
  for (int p = 0; p < 2; ++p) {
    const auto a = p == 0 ? run<CGAL::Sequential_tag>(l, ellipsoid) : run<CGAL::Sequential_tag>(l, sphere);
    const auto b = p == 0 ? run<TypeParam>(l, ellipsoid) : run<TypeParam>(l, sphere);
    EXPECT_EQ(a, b);
  }
}

TYPED_TEST(FilterConcurrencyTest, CallbackReturningFalseGivesAnEmptyResult)
{
  std::vector<std::size_t> band, isolated, others;
  const Layout l = band_and_isolated(band, isolated, others, Type::RIDGE);
  const auto result = FC::filter_feature_candidates<TypeParam>(
    l.points, l.curvatures, l.labels,
    CGAL::parameters::neighbor_radius(omega).callback([](double) { return false; }));
  EXPECT_TRUE(result.empty());
  std::vector<double> values;
  const auto full = FC::filter_feature_candidates<TypeParam>(
    l.points, l.curvatures, l.labels, CGAL::parameters::neighbor_radius(omega).callback([&](double v) {
      values.push_back(v);
      return true;
    }));
  EXPECT_EQ(full.size(), l.points.size());
  for (double v : values) {
    EXPECT_GE(v, 0.0);
    EXPECT_LE(v, 1.0);
  }
}

// ---------------------------------------------------------------------------
// Bad parameters

TEST(FilterFeatureCandidates, RefusesBadParameters)
{
  std::vector<std::size_t> band, isolated, others;
  const Layout l = band_and_isolated(band, isolated, others, Type::RIDGE);
  auto with = [&](const auto& np) {
    return FC::filter_feature_candidates<CGAL::Sequential_tag>(
      l.points, l.curvatures, l.labels, FC::parameters::combine(CGAL::parameters::neighbor_radius(omega), np));
  };
  for (double c : {0.0, -0.2, 1.5, nan})
    EXPECT_THROW(with(FCP::ellipsoid_ratio(c)), FC::Invalid_input_error) << "ellipsoid_ratio " << c;
  for (double s : {-0.1, 1.1, nan})
    EXPECT_THROW(with(FCP::correlation_threshold(s)), FC::Invalid_input_error) << "correlation_threshold " << s;
  for (double d : {0.0, -1.0, nan, std::numeric_limits<double>::infinity()})
    EXPECT_THROW(with(FCP::correlation_radius(d)), FC::Invalid_input_error) << "correlation_radius " << d;
  for (double w : {0.0, -1.0, nan})
    EXPECT_THROW(FC::filter_feature_candidates<CGAL::Sequential_tag>(l.points, l.curvatures, l.labels,
                                                                     CGAL::parameters::neighbor_radius(w)),
                 FC::Invalid_input_error)
      << "neighbor_radius " << w;
  // The limits are accepted.
  EXPECT_NO_THROW(with(FCP::ellipsoid_ratio(1.0)));
  EXPECT_NO_THROW(with(FCP::correlation_threshold(0.0)));
  EXPECT_NO_THROW(with(FCP::correlation_threshold(1.0)));

  // Sizes of points, curvatures and candidates must agree.
  auto short_curvatures = l.curvatures;
  short_curvatures.pop_back();
  auto long_labels = l.labels;
  long_labels.push_back(Type::RIDGE);
  EXPECT_THROW(FC::filter_feature_candidates<CGAL::Sequential_tag>(l.points, short_curvatures, l.labels,
                                                                   CGAL::parameters::neighbor_radius(omega)),
               FC::Invalid_input_error);
  EXPECT_THROW(FC::filter_feature_candidates<CGAL::Sequential_tag>(l.points, l.curvatures, long_labels,
                                                                   CGAL::parameters::neighbor_radius(omega)),
               FC::Invalid_input_error);
  std::vector<Point_3> fewer_points(l.points.begin(), l.points.end() - 1);
  EXPECT_THROW(FC::filter_feature_candidates<CGAL::Sequential_tag>(fewer_points, l.curvatures, l.labels,
                                                                   CGAL::parameters::neighbor_radius(omega)),
               FC::Invalid_input_error);
  // Empty and non-finite points.
  EXPECT_THROW(FC::filter_feature_candidates<CGAL::Sequential_tag>(
                 std::vector<Point_3>(), std::vector<Curvatures>(), std::vector<Type>(),
                 CGAL::parameters::neighbor_radius(omega)),
               FC::Invalid_input_error);
  auto bad_points = l.points;
  bad_points[5] = Point_3(nan, 0, 0);
  EXPECT_THROW(FC::filter_feature_candidates<CGAL::Sequential_tag>(bad_points, l.curvatures, l.labels,
                                                                   CGAL::parameters::neighbor_radius(omega)),
               FC::Invalid_input_error);

  // The growing sphere's own parameters.
  // (Braces: `T(nan);` would declare a variable named nan.)
  EXPECT_THROW(FC::Growing_sphere_neighborhood{0.0}, FC::Invalid_input_error);
  EXPECT_THROW(FC::Growing_sphere_neighborhood{1.5}, FC::Invalid_input_error);
  EXPECT_THROW(FC::Growing_sphere_neighborhood{-0.5}, FC::Invalid_input_error);
  EXPECT_THROW(FC::Growing_sphere_neighborhood{nan}, FC::Invalid_input_error);
  EXPECT_THROW((FC::Growing_sphere_neighborhood{0.5, 0}), FC::Invalid_input_error);
  EXPECT_NO_THROW((FC::Growing_sphere_neighborhood{1.0, 1}));
}

} // namespace
