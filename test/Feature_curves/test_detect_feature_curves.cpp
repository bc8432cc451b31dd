// Tests of the whole pipeline, detect_feature_curves(): the cube against its
// true edges and corners, sequential against parallel, both neighbourhood
// policies, featureless and degenerate clouds, the input types, the output
// maps, the callback, and the refusal of bad input.
#include <CGAL/Feature_curves/detect_feature_curves.h>

#include "feature_shapes.h"
#include "models.h"

#include <CGAL/Point_set_3.h>
#include <CGAL/compute_average_spacing.h>
#include <CGAL/property_map.h>
#include <CGAL/tags.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <iostream>
#include <limits>
#include <map>
#include <random>
#include <set>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace FC = CGAL::Feature_curves;
namespace FP = CGAL::Feature_curves::parameters;
using namespace feature_curves_testing;

namespace {

typedef CGAL::Point_set_3<Point_3, Vector_3> Point_set;
typedef std::pair<Point_3, Vector_3> Point_with_normal;

const double not_a_number = std::numeric_limits<double>::quiet_NaN();
const double infinity = std::numeric_limits<double>::infinity();

// The cube of the contract: about 60k points on [-1, 1]^3, no noise, seed 42.
const std::size_t cube_size = 60000;
// A smaller cube for the tests of the interface (input types, maps, callback).
const std::size_t small_cube_size = 15000;

struct Cube_run
{
  std::vector<Point_3> points;
  double spacing = 0; // CGAL::compute_average_spacing(points, 6)
  Network network;
};

// The 60k cube detected once per concurrency tag, shared by the tests.
template <class Tag>
const Cube_run& cube_run()
{
  static const Cube_run run = [] {
    Cube_run r;
    r.points = sample_cube(cube_size, 1.0, 0.0, 42);
    r.spacing = CGAL::to_double(CGAL::compute_average_spacing<CGAL::Sequential_tag>(r.points, 6));
    r.network = FC::detect_feature_curves<Tag>(r.points);
    return r;
  }();
  return run;
}

// The cube's figures: what the contract is about.
struct Cube_figures
{
  double max_vertex_distance = 0;       // from a polyline vertex to the nearest true edge
  std::vector<double> edge_coverage;    // per true edge, within 2 s
  std::vector<double> junction_error;   // per junction, distance to its nearest corner
  std::vector<std::size_t> junction_corner; // per junction, its nearest corner
  std::vector<std::size_t> junction_ends;   // per junction, polyline ends identical to it
  std::vector<std::size_t> junction_curves; // per junction, polylines with an end identical to it
  std::size_t ridges = 0, valleys = 0;

  double min_coverage() const
  {
    return edge_coverage.empty() ? 0 : *std::min_element(edge_coverage.begin(), edge_coverage.end());
  }
  double max_junction_error() const
  {
    return junction_error.empty() ? 0 : *std::max_element(junction_error.begin(), junction_error.end());
  }
};

Cube_figures measure_cube(const Network& net, double tolerance)
{
  Cube_figures f;
  const std::vector<Segment> edges = cube_edges(1.0);
  const std::vector<Point_3> corners = cube_corners(1.0);
  f.max_vertex_distance = max_vertex_distance(net.polylines, edges);
  for (const Segment& e : edges) f.edge_coverage.push_back(coverage(e, net.polylines, tolerance));
  for (const Point_3& j : net.junctions) {
    std::size_t best = 0;
    for (std::size_t c = 1; c < corners.size(); ++c)
      if (distance(j, corners[c]) < distance(j, corners[best])) best = c;
    f.junction_corner.push_back(best);
    f.junction_error.push_back(distance(j, corners[best]));
    f.junction_ends.push_back(ends_at(net.polylines, j));
    f.junction_curves.push_back(curves_ending_at(net.polylines, j));
  }
  for (Feature_type t : net.types) {
    f.ridges += t == Feature_type::RIDGE;
    f.valleys += t == Feature_type::VALLEY;
  }
  return f;
}

void print_figures(const char* name, const Network& net, const Cube_figures& f, double s)
{
  std::cout << "[ measured ] " << name << ": " << net.polylines.size() << " polylines (" << f.ridges
            << " ridges, " << f.valleys << " valleys), " << net.junctions.size() << " junctions; s = " << s
            << "; max vertex distance to an edge " << f.max_vertex_distance / s << " s; edge coverage within 2 s:";
  for (double c : f.edge_coverage) std::cout << ' ' << c;
  std::cout << "; junction errors (s):";
  for (double e : f.junction_error) std::cout << ' ' << e / s;
  std::cout << "; ends per junction:";
  for (std::size_t n : f.junction_ends) std::cout << ' ' << n;
  const auto& st = net.statistics;
  std::cout << "; statistics: candidates " << st.candidates << ", feature points " << st.feature_points
            << ", grown " << st.grown_polylines << ", gaps bridged " << st.gaps_bridged << ", T-junctions "
            << st.t_junctions << ", short removed " << st.short_curves_removed << "\n";
}

bool same_curves(const Network& a, const Network& b)
{
  return a.polylines == b.polylines && a.types == b.types && a.junctions == b.junctions;
}

std::map<Feature_type, std::size_t> type_counts(const Network& net)
{
  std::map<Feature_type, std::size_t> counts;
  for (Feature_type t : net.types) ++counts[t];
  return counts;
}

// An out-of-range label, the initial value of output maps: a map entry still
// holding it was not written.
const Feature_type unwritten = static_cast<Feature_type>(77);

std::vector<Point_3> plane_patch(std::size_t n)
{
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Point_3> points;
  for (std::size_t i = 0; i < n; ++i) {
    const double x = u(rng), y = u(rng);
    points.emplace_back(x, y, 0.0);
  }
  return points;
}

} // namespace

// ---------------------------------------------------------------------------
// The ground truth itself.

TEST(DetectFeatureCurvesGroundTruth, CubeEdgesCornersAndMeasuresAreRight)
{
  const std::vector<Segment> edges = cube_edges(1.0);
  const std::vector<Point_3> corners = cube_corners(1.0);
  ASSERT_EQ(edges.size(), 12u);
  ASSERT_EQ(corners.size(), 8u);
  for (const Segment& e : edges) EXPECT_DOUBLE_EQ(e.length(), 2.0);
  for (const Point_3& c : corners) {
    std::size_t n = 0;
    for (const Segment& e : edges) n += (e.a == c) + (e.b == c);
    EXPECT_EQ(n, 3u);
  }
  EXPECT_DOUBLE_EQ(distance_to_segments(Point_3(0, 0, 1), edges), 1.0);  // a face centre
  EXPECT_DOUBLE_EQ(distance_to_segments(Point_3(1.5, 1.5, 0), edges), std::sqrt(0.5));
  const Segment& e = edges[0];
  const Polyline half = straight_polyline(e.a, e.a + 0.5 * (e.b - e.a), 0.1);
  EXPECT_NEAR(coverage(e, {half}, 1e-9), 0.5, 1e-3);
  EXPECT_NEAR(coverage(e, {half}, 0.2), 0.6, 2e-3); // 0.2 beyond its end, of a length of 2
  EXPECT_EQ(coverage(e, {}, 1.0), 0.0);
  const std::vector<Point_3> cube = sample_cube(600, 1.0, 0.0, 42);
  for (const Point_3& p : cube) {
    const Vector_3 n = cube_outward_normal(p);
    EXPECT_DOUBLE_EQ(CGAL::to_double((p - CGAL::ORIGIN) * n), 1.0); // on the face of its normal
  }
}

// ---------------------------------------------------------------------------
// The cube: 12 creases, 8 corners.

template <class Tag>
class DetectFeatureCurvesCube : public ::testing::Test
{};
typedef ::testing::Types<CGAL::Sequential_tag, CGAL::Parallel_if_available_tag> Concurrency_tags;
TYPED_TEST_SUITE(DetectFeatureCurvesCube, Concurrency_tags);

// The contract of the package on the cube at zero noise, s its average spacing:
// exactly 12 ridge polylines, every vertex within 2 s of a true edge, every edge
// covered over >= 90% of its length within 2 s, and 8 junctions, each within
// 2 s of a distinct corner and the identical end point of 3 polylines.
TYPED_TEST(DetectFeatureCurvesCube, TwelveCreasesMeetAtTheEightCorners)
{
  const Cube_run& run = cube_run<TypeParam>();
  const Network& net = run.network;
  const double s = run.spacing, tolerance = 2 * s;
  const Cube_figures f = measure_cube(net, tolerance);
  print_figures(std::is_same<TypeParam, CGAL::Sequential_tag>::value ? "cube (sequential)" : "cube (parallel)",
                net, f, s);

  EXPECT_EQ(net.statistics.input_points, cube_size);
  EXPECT_FALSE(net.statistics.interrupted);

  EXPECT_EQ(net.polylines.size(), 12u);
  EXPECT_EQ(net.types.size(), net.polylines.size());
  EXPECT_EQ(f.valleys, 0u) << "the cube is convex";
  EXPECT_LE(f.max_vertex_distance, tolerance);
  for (std::size_t e = 0; e < f.edge_coverage.size(); ++e) EXPECT_GE(f.edge_coverage[e], 0.9) << "edge " << e;

  // Curves that meet share the identical end point (no two distinct ends
  // within one s), the junctions are the points where 3 or more ends meet,
  // and no end lies on the inside of another curve.
  EXPECT_EQ(near_miss_ends(net.polylines, s), 0u);
  EXPECT_TRUE(junctions_are_consistent(net));
  EXPECT_EQ(ends_on_curve_insides(net), 0u);

  EXPECT_EQ(net.junctions.size(), 8u);
  EXPECT_EQ(std::set<std::size_t>(f.junction_corner.begin(), f.junction_corner.end()).size(),
            net.junctions.size())
    << "two junctions near one corner";
  for (std::size_t j = 0; j < net.junctions.size(); ++j) {
    EXPECT_LE(f.junction_error[j], tolerance) << "junction " << j;
    EXPECT_EQ(f.junction_ends[j], 3u) << "junction " << j;
    EXPECT_EQ(f.junction_curves[j], 3u) << "junction " << j;
  }
}

// The defaults scale with the average spacing as CGAL defines it,
// CGAL::compute_average_spacing(points, 6), and omega = 2.5 times it.
TEST(DetectFeatureCurvesDefaults, AverageSpacingIsCgalsAndOmegaIsTwoAndAHalfTimesIt)
{
  const Cube_run& run = cube_run<CGAL::Parallel_if_available_tag>();
  const double s = run.spacing;
  const auto& st = run.network.statistics;
  std::cout << "[ measured ] average spacing: CGAL " << s << ", package " << st.parameters.average_spacing
            << "; omega " << st.parameters.neighbor_radius << "\n";
  EXPECT_NEAR(st.parameters.average_spacing, s, 1e-9 * s);
  EXPECT_NEAR(st.parameters.neighbor_radius, 2.5 * st.parameters.average_spacing, 1e-12 * s);
  EXPECT_NEAR(st.parameters.neighbor_radius, 2.5 * s, 1e-9 * s);
}

// Sequential and parallel runs give the same output, bitwise.
TEST(DetectFeatureCurvesConcurrency, SequentialAndParallelAgreeBitwise)
{
#ifndef CGAL_LINKED_WITH_TBB
  GTEST_SKIP() << "TBB not linked: Parallel_if_available_tag is Sequential_tag, nothing to compare";
#endif
  const Network& a = cube_run<CGAL::Sequential_tag>().network;
  const Network& b = cube_run<CGAL::Parallel_if_available_tag>().network;
  EXPECT_EQ(a.polylines.size(), b.polylines.size());
  EXPECT_TRUE(a.polylines == b.polylines);
  EXPECT_TRUE(a.types == b.types);
  EXPECT_TRUE(a.junctions == b.junctions);
  EXPECT_EQ(a.statistics.candidates, b.statistics.candidates);
  EXPECT_EQ(a.statistics.feature_points, b.statistics.feature_points);
  EXPECT_EQ(a.statistics.grown_polylines, b.statistics.grown_polylines);
  EXPECT_EQ(a.statistics.parameters.average_spacing, b.statistics.parameters.average_spacing);
}

// ---------------------------------------------------------------------------
// The two neighbourhood policies of phase 2.

// Both policies find the creases of the cube: at least 12 curves, ridges only,
// no vertex further than 3 s from a true edge (no curve on a face), and every
// edge covered over >= 90% of its length within 2 s.  (The 12-curve, 8-corner
// contract is the default policy's and is asserted above.)
TEST(DetectFeatureCurvesPolicies, BothPoliciesFindTheCreasesOfTheCube)
{
  const Cube_run& run = cube_run<CGAL::Parallel_if_available_tag>();
  const double s = run.spacing;
  const Network ellipsoid = FC::detect_feature_curves(
    run.points, FP::neighborhood_policy(FC::Oriented_ellipsoid_neighborhood()));
  const Network sphere = FC::detect_feature_curves(run.points,
                                                   FP::neighborhood_policy(FC::Growing_sphere_neighborhood()));

  // The explicit default is the default.
  EXPECT_TRUE(same_curves(ellipsoid, run.network));

  for (const Network* net : {&ellipsoid, &sphere}) {
    const char* name = net == &ellipsoid ? "Oriented_ellipsoid_neighborhood" : "Growing_sphere_neighborhood";
    const Cube_figures f = measure_cube(*net, 2 * s);
    print_figures(name, *net, f, s);
    EXPECT_GE(net->polylines.size(), 12u) << name;
    EXPECT_EQ(f.valleys, 0u) << name;
    EXPECT_LE(f.max_vertex_distance, 3 * s) << name;
    for (std::size_t e = 0; e < f.edge_coverage.size(); ++e) EXPECT_GE(f.edge_coverage[e], 0.9) << name << ", edge " << e;
  }
}

// ---------------------------------------------------------------------------
// Featureless and degenerate clouds: no curves, no exception.

TEST(DetectFeatureCurvesFeatureless, PlanePatchHasNoCurves)
{
  const std::vector<Point_3> points = plane_patch(5000);
  Network net;
  ASSERT_NO_THROW(net = FC::detect_feature_curves(points));
  EXPECT_TRUE(net.polylines.empty());
  EXPECT_TRUE(net.junctions.empty());
  EXPECT_EQ(net.statistics.candidates, 0u);
}

// A unit sphere sampled so that omega is about 0.05: curvature 1 against a
// ridge threshold of 0.5 / omega = 10.
TEST(DetectFeatureCurvesFeatureless, LargeSphereHasNoCurves)
{
  const std::vector<Point_3> points = sample_sphere(20000, 1.0, 0.0, 42);
  Network net;
  ASSERT_NO_THROW(net = FC::detect_feature_curves(points));
  EXPECT_LT(net.statistics.parameters.neighbor_radius, 0.1);
  EXPECT_TRUE(net.polylines.empty());
  EXPECT_EQ(net.statistics.candidates, 0u);
}

// The default thresholds, as documented: +-0.5 / omega while k stays 24 (a
// clean sphere), +-0.5 (k / 24)^(1/4) / omega once the noise raises k (the
// same sphere with noise of 0.5% of its radius), omega then growing as
// sqrt(k / 24).
TEST(DetectFeatureCurvesFeatureless, DefaultThresholdsFollowTheNumberOfNeighbors)
{
  for (double noise : {0.0, 0.005}) {
    const std::vector<Point_3> points = sample_sphere(20000, 1.0, noise, 42);
    Network net;
    ASSERT_NO_THROW(net = FC::detect_feature_curves(points));
    const auto& s = net.statistics;
    const double ratio = double(s.parameters.number_of_neighbors) / 24.0;
    if (noise == 0) EXPECT_EQ(s.parameters.number_of_neighbors, 24u);
    else EXPECT_GT(s.parameters.number_of_neighbors, 24u) << "the noise should raise k";
    const double expected = 0.5 * std::pow(ratio, 0.25) / s.parameters.neighbor_radius;
    EXPECT_NEAR(s.parameters.ridge_threshold, expected, 1e-12 * expected) << "noise " << noise;
    EXPECT_NEAR(s.parameters.valley_threshold, -expected, 1e-12 * expected) << "noise " << noise;
    EXPECT_NEAR(s.parameters.neighbor_radius, 2.5 * s.parameters.average_spacing * std::sqrt(ratio), 1e-12 * s.parameters.neighbor_radius);
  }
}

TEST(DetectFeatureCurvesFeatureless, CollinearPointsHaveNoCurves)
{
  std::vector<Point_3> points;
  for (int i = 0; i < 300; ++i) points.emplace_back(0.01 * i, 0.02 * i, -0.005 * i);
  Network net;
  ASSERT_NO_THROW(net = FC::detect_feature_curves(points));
  EXPECT_TRUE(net.polylines.empty());
  EXPECT_EQ(net.statistics.candidates, 0u);
}

// ---------------------------------------------------------------------------
// Input types: one cloud given four ways.

TEST(DetectFeatureCurvesInput, AllInputTypesGiveTheSameCurves)
{
  const std::vector<Point_3> points = sample_cube(small_cube_size, 1.0, 0.0, 42);

  std::vector<Point_with_normal> pairs;
  for (const Point_3& p : points) pairs.emplace_back(p, cube_outward_normal(p));

  Point_set bare, with_normals(true);
  for (const Point_3& p : points) bare.insert(p);
  for (const Point_with_normal& pn : pairs) with_normals.insert(pn.first, pn.second);
  ASSERT_FALSE(bare.has_normal_map());
  ASSERT_TRUE(with_normals.has_normal_map());

  const Network from_vector = FC::detect_feature_curves(points);
  const Network from_pairs = FC::detect_feature_curves(
    pairs, CGAL::parameters::point_map(CGAL::First_of_pair_property_map<Point_with_normal>())
             .normal_map(CGAL::Second_of_pair_property_map<Point_with_normal>()));
  const Network from_bare_set = FC::detect_feature_curves(bare, CGAL::parameters::point_map(bare.point_map()));
  const Network from_set_with_normals = FC::detect_feature_curves(
    with_normals, CGAL::parameters::point_map(with_normals.point_map()).normal_map(with_normals.normal_map()));
  // A Point_set_3 with its own maps by default.
  const Network from_set_defaults = FC::detect_feature_curves(with_normals);

  std::cout << "[ measured ] input types: vector " << from_vector.polylines.size() << ", pairs+normals "
            << from_pairs.polylines.size() << ", Point_set_3 " << from_bare_set.polylines.size()
            << ", Point_set_3+normals " << from_set_with_normals.polylines.size() << " polylines; identical: "
            << same_curves(from_vector, from_bare_set) << same_curves(from_pairs, from_set_with_normals)
            << same_curves(from_vector, from_pairs) << "\n";

  ASSERT_FALSE(from_vector.polylines.empty());
  // The same information gives the same curves, bitwise.
  EXPECT_TRUE(same_curves(from_vector, from_bare_set));
  EXPECT_TRUE(same_curves(from_pairs, from_set_with_normals));
  EXPECT_TRUE(same_curves(from_set_with_normals, from_set_defaults));
  // Outward normals, or the orientation found without them (outward on a
  // closed convex surface, so the same sign at every point): the same curves
  // too, bitwise; at the least the same number of curves of each type.
  EXPECT_EQ(from_vector.polylines.size(), from_pairs.polylines.size());
  EXPECT_EQ(type_counts(from_vector), type_counts(from_pairs));
  EXPECT_EQ(type_counts(from_bare_set), type_counts(from_set_with_normals));
  EXPECT_TRUE(same_curves(from_vector, from_pairs));

  // Inward normals turn the convex creases into valleys.
  std::vector<Point_with_normal> inward = pairs;
  for (Point_with_normal& pn : inward) pn.second = -pn.second;
  const Network from_inward = FC::detect_feature_curves(
    inward, CGAL::parameters::point_map(CGAL::First_of_pair_property_map<Point_with_normal>())
              .normal_map(CGAL::Second_of_pair_property_map<Point_with_normal>()));
  EXPECT_EQ(from_inward.polylines.size(), from_pairs.polylines.size());
  EXPECT_EQ(type_counts(from_inward)[Feature_type::VALLEY], type_counts(from_pairs)[Feature_type::RIDGE]);
  EXPECT_EQ(type_counts(from_inward)[Feature_type::RIDGE], type_counts(from_pairs)[Feature_type::VALLEY]);
}

// ---------------------------------------------------------------------------
// Output maps.

TEST(DetectFeatureCurvesOutput, MapsAreWrittenForEveryPoint)
{
  Point_set ps;
  for (const Point_3& p : sample_cube(small_cube_size, 1.0, 0.0, 42)) ps.insert(p);
  auto candidate = ps.add_property_map<Feature_type>("candidate", unwritten).first;
  auto feature = ps.add_property_map<Feature_type>("feature", unwritten).first;
  Curvatures marker;
  marker.k_max = marker.k_min = 12345.0;
  auto curvature = ps.add_property_map<Curvatures>("curvatures", marker).first;

  const Network net = FC::detect_feature_curves(
    ps, FP::combine(CGAL::parameters::point_map(ps.point_map()), FP::candidate_map(candidate),
                    FP::feature_point_map(feature), FP::principal_curvatures_map(curvature)));
  const auto& st = net.statistics;
  ASSERT_FALSE(net.polylines.empty());

  std::size_t candidates = 0, features = 0, unwritten_entries = 0, inconsistent = 0, threshold_mismatch = 0;
  for (Point_set::Index i : ps) {
    const Feature_type c = candidate[i], f = feature[i];
    const Curvatures& k = curvature[i];
    if (c == unwritten || f == unwritten || k.k_max == 12345.0) {
      ++unwritten_entries;
      continue;
    }
    candidates += c != Feature_type::NONE;
    features += f != Feature_type::NONE;
    // Phase 2 keeps a subset of the candidates, with their types.
    inconsistent += f != Feature_type::NONE && f != c;
    // Phase 1 labels by the thresholds on the dominant curvature, at the
    // point's local scale.
    const double kf = CGAL::to_double(k.feature_curvature() * k.local_scale);
    const Feature_type expected = !k.valid                       ? Feature_type::NONE
                                  : kf > st.parameters.ridge_threshold  ? Feature_type::RIDGE
                                  : kf < st.parameters.valley_threshold ? Feature_type::VALLEY
                                                             : Feature_type::NONE;
    threshold_mismatch += c != expected;
  }
  EXPECT_EQ(unwritten_entries, 0u);
  EXPECT_EQ(candidates, st.candidates);
  EXPECT_EQ(features, st.feature_points);
  EXPECT_GT(features, 0u);
  EXPECT_EQ(inconsistent, 0u);
  EXPECT_EQ(threshold_mismatch, 0u);
  EXPECT_NEAR(st.parameters.ridge_threshold, 0.5 / st.parameters.neighbor_radius, 1e-12 / st.parameters.neighbor_radius);
  EXPECT_NEAR(st.parameters.valley_threshold, -0.5 / st.parameters.neighbor_radius, 1e-12 / st.parameters.neighbor_radius);
}

// ---------------------------------------------------------------------------
// Callback.

TEST(DetectFeatureCurvesCallback, AdvancementIsInUnitIntervalAndNonDecreasing)
{
  const std::vector<Point_3> points = sample_cube(small_cube_size, 1.0, 0.0, 42);
  std::vector<double> values;
  const std::function<bool(double)> callback = [&](double v) {
    values.push_back(v);
    return true;
  };
  const Network net = FC::detect_feature_curves<CGAL::Sequential_tag>(points, CGAL::parameters::callback(callback));
  const Network reference = FC::detect_feature_curves<CGAL::Sequential_tag>(points);

  ASSERT_GE(values.size(), 2u);
  for (std::size_t i = 0; i < values.size(); ++i) {
    EXPECT_GE(values[i], 0.0) << "call " << i;
    EXPECT_LE(values[i], 1.0) << "call " << i;
    if (i > 0) EXPECT_GE(values[i], values[i - 1]) << "call " << i;
  }
  EXPECT_EQ(values.back(), 1.0);
  EXPECT_FALSE(net.statistics.interrupted);
  // Watching does not change the result.
  EXPECT_TRUE(same_curves(net, reference));
  std::cout << "[ measured ] callback called " << values.size() << " times\n";
}

// A callback returning false at the first call, or once the advancement
// reaches 0.5 (phase 1), 0.95 (phase 2) or 0.99 (the last report, after
// phase 4): empty result, `interrupted` set, no map written.
TEST(DetectFeatureCurvesCallback, ReturningFalseStopsTheRunAndWritesNoMap)
{
  Point_set ps;
  for (const Point_3& p : sample_cube(small_cube_size, 1.0, 0.0, 42)) ps.insert(p);
  auto candidate = ps.add_property_map<Feature_type>("candidate", unwritten).first;
  auto feature = ps.add_property_map<Feature_type>("feature", unwritten).first;

  for (double stop_at : {0.0, 0.5, 0.95, 0.99}) {
    std::size_t calls = 0;
    const std::function<bool(double)> callback = [&](double v) {
      ++calls;
      return v < stop_at;
    };
    const Network net = FC::detect_feature_curves<CGAL::Sequential_tag>(
      ps, FP::combine(CGAL::parameters::point_map(ps.point_map()).callback(callback), FP::candidate_map(candidate),
                      FP::feature_point_map(feature)));
    EXPECT_TRUE(net.statistics.interrupted) << "stop at " << stop_at;
    EXPECT_TRUE(net.polylines.empty()) << "stop at " << stop_at;
    EXPECT_TRUE(net.types.empty()) << "stop at " << stop_at;
    EXPECT_TRUE(net.junctions.empty()) << "stop at " << stop_at;
    EXPECT_GE(calls, 1u);
    std::size_t written = 0;
    for (Point_set::Index i : ps) written += candidate[i] != unwritten || feature[i] != unwritten;
    EXPECT_EQ(written, 0u) << "stop at " << stop_at;
  }
}

// ---------------------------------------------------------------------------
// Bad input.

TEST(DetectFeatureCurvesInput, TooFewOrNonFinitePointsAreRefused)
{
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  auto random_points = [&](std::size_t n) {
    std::vector<Point_3> points;
    for (std::size_t i = 0; i < n; ++i) {
      const double x = u(rng), y = u(rng), z = u(rng);
      points.emplace_back(x, y, z);
    }
    return points;
  };

  EXPECT_THROW(FC::detect_feature_curves(std::vector<Point_3>()), FC::Invalid_input_error) << "empty";
  for (std::size_t n : {1, 2, 5})
    EXPECT_THROW(FC::detect_feature_curves(random_points(n)), FC::Invalid_input_error) << n << " points";
  // 30 points, but only 5 distinct ones.
  std::vector<Point_3> repeated;
  const std::vector<Point_3> five = random_points(5);
  for (int copy = 0; copy < 6; ++copy) repeated.insert(repeated.end(), five.begin(), five.end());
  EXPECT_THROW(FC::detect_feature_curves(repeated), FC::Invalid_input_error) << "5 distinct points";

  const std::vector<Point_3> cube = sample_cube(2000, 1.0, 0.0, 42);
  EXPECT_NO_THROW(FC::detect_feature_curves(cube)) << "the control";
  for (double bad : {not_a_number, infinity, -infinity}) {
    std::vector<Point_3> points = cube;
    points[1000] = Point_3(0.5, bad, 1.0);
    EXPECT_THROW(FC::detect_feature_curves(points), FC::Invalid_input_error) << "coordinate " << bad;
  }
  // A non-finite normal.
  std::vector<Point_with_normal> pairs;
  for (const Point_3& p : cube) pairs.emplace_back(p, cube_outward_normal(p));
  pairs[7].second = Vector_3(not_a_number, 0, 1);
  EXPECT_THROW(FC::detect_feature_curves(
                 pairs, CGAL::parameters::point_map(CGAL::First_of_pair_property_map<Point_with_normal>())
                          .normal_map(CGAL::Second_of_pair_property_map<Point_with_normal>())),
               FC::Invalid_input_error)
    << "NaN normal";
}

TEST(DetectFeatureCurvesInput, ParametersOutOfRangeAreRefused)
{
  const std::vector<Point_3> cube = sample_cube(2000, 1.0, 0.0, 42);
  auto refuses = [&](const auto& np, const std::string& what) {
    EXPECT_THROW(FC::detect_feature_curves(cube, np), FC::Invalid_input_error) << what;
  };
  for (double bad : {0.0, -1.0, not_a_number})
    refuses(CGAL::parameters::neighbor_radius(bad), "neighbor_radius " + std::to_string(bad));
  for (double bad : {0.0, -1.0, not_a_number})
    refuses(FP::ridge_threshold(bad), "ridge_threshold " + std::to_string(bad));
  for (double bad : {0.0, 1.0, not_a_number})
    refuses(FP::valley_threshold(bad), "valley_threshold " + std::to_string(bad));
  refuses(FP::number_of_neighbors(3), "number_of_neighbors 3");
  refuses(FP::ellipsoid_ratio(2.0), "ellipsoid_ratio 2");
  refuses(FP::correlation_threshold(1.5), "correlation_threshold 1.5");

  // The controls: values in range are accepted.
  EXPECT_NO_THROW(FC::detect_feature_curves(
    cube, FP::combine(CGAL::parameters::neighbor_radius(0.1), FP::ridge_threshold(5.0), FP::valley_threshold(-5.0),
                      FP::number_of_neighbors(12), FP::ellipsoid_ratio(0.5), FP::correlation_threshold(0.7))));
}

// Rays of ends that are nearly parallel or bend can meet far off the surface;
// on fandisk's vertices two corners landed 1.7 and 0.9 omega away from every
// vertex before junctions were kept on the surface.  Brute force here, apart
// from the grid the library uses.
TEST(DetectFeatureCurvesJunctions, FandiskJunctionsLieOnTheCloud)
{
  const std::string file = model_path("fandisk.off");
  FEATURE_CURVES_NEED_MODEL(file);
  std::ifstream in(file);
  std::string header;
  std::size_t vertices = 0, faces = 0, edges = 0;
  in >> header >> vertices >> faces >> edges;
  ASSERT_EQ(header, "OFF");
  std::vector<Point_3> points(vertices);
  for (Point_3& p : points) {
    double x, y, z;
    in >> x >> y >> z;
    p = Point_3(x, y, z);
  }
  ASSERT_TRUE(in) << file;
  const auto network = FC::detect_feature_curves<CGAL::Sequential_tag>(points);
  const double omega = network.statistics.parameters.neighbor_radius;
  ASSERT_GE(network.junctions.size(), 6u);
  for (const Point_3& j : network.junctions) {
    double nearest = HUGE_VAL;
    for (const Point_3& p : points) nearest = std::min(nearest, std::sqrt(CGAL::squared_distance(p, j)));
    EXPECT_LE(nearest, omega) << "junction " << j << " is " << nearest / omega << " omega off the cloud";
  }
}
