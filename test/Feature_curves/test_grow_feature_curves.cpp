// Tests of phase 3, grow_feature_curves(): polylines grown through bands of
// feature points whose curvatures are built by hand, so that the answer (the
// centre line of each band) is known exactly.
#include <CGAL/Feature_curves/grow_feature_curves.h>
#include <CGAL/Feature_curves/internal/Crease_locator.h>

#include "feature_shapes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <random>
#include <utility>
#include <vector>

namespace FC = CGAL::Feature_curves;
using namespace feature_curves_testing;

namespace {

const double omega = 1.0;           // neighbor_radius
const double spacing = omega / 2.5; // the default ratio of omega to the average spacing
const double band_width = 0.8 * omega;
const double band_curvature = 4.0 / omega;

// An oblique band of length 20 omega, so that no axis is favoured.
const Point_3 band_start(1.0, -2.0, 0.5);
const Vector_3 band_axis = unit(Vector_3(3, 4, 12));
const double band_length = 20 * omega;
const Point_3 band_end = band_start + band_length * band_axis;
const Vector_3 band_plane_normal(0, 0, 1);

Network grow(const Feature_points& f)
{
  return FC::grow_feature_curves(f.points, f.curvatures, f.features, CGAL::parameters::neighbor_radius(omega));
}

// Abscissae of the vertices of `p` along the line through `origin` along the unit `u`.
std::pair<double, double> extent_along(const Polyline& p, const Point_3& origin, const Vector_3& u)
{
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const Point_3& q : p) {
    const double s = CGAL::to_double((q - origin) * u);
    lo = std::min(lo, s);
    hi = std::max(hi, s);
  }
  return {lo, hi};
}

double angle_degrees(const Vector_3& a, const Vector_3& b)
{
  const double c = std::abs(CGAL::to_double(a * b)) / (norm(a) * norm(b));
  return std::acos(std::min(1.0, c)) * 180.0 / 3.14159265358979323846;
}

} // namespace

// The helper builds what the tests claim: feature_direction() along the band
// (or across it for the trap), and a consistent frame.
TEST(GrowFeatureCurvesInput, HandBuiltCurvaturesHaveTheIntendedDirections)
{
  for (Feature_type type : {Feature_type::RIDGE, Feature_type::VALLEY})
    for (Band_direction mode : {Band_direction::along, Band_direction::across}) {
      Feature_points f;
      add_band(f, band_start, band_end, band_width, spacing, type, band_curvature, mode, band_plane_normal);
      ASSERT_GT(f.size(), 100u);
      for (const Curvatures& c : f.curvatures) {
        const double along = std::abs(CGAL::to_double(c.feature_direction() * band_axis));
        EXPECT_NEAR(along, mode == Band_direction::along ? 1.0 : 0.0, 1e-12);
        EXPECT_NEAR(std::abs(CGAL::to_double(c.feature_curvature())), band_curvature, 1e-12);
        EXPECT_EQ(CGAL::to_double(c.feature_curvature()) > 0, type == Feature_type::RIDGE);
        EXPECT_NEAR(CGAL::to_double(CGAL::cross_product(c.d_max, c.d_min) * c.normal), 1.0, 1e-12);
      }
    }
}

// A straight band: one polyline on its centre line, as long as the band.
TEST(GrowFeatureCurves, StraightBandGivesOnePolylineAlongTheLine)
{
  Feature_points f;
  add_band(f, band_start, band_end, band_width, spacing, Feature_type::RIDGE, band_curvature,
           Band_direction::along, band_plane_normal);
  const Network net = grow(f);

  ASSERT_EQ(net.polylines.size(), 1u);
  ASSERT_EQ(net.types.size(), 1u);
  EXPECT_EQ(net.types[0], Feature_type::RIDGE);
  EXPECT_TRUE(net.junctions.empty());
  EXPECT_EQ(net.statistics.grown_polylines, 1u);
  const Polyline& p = net.polylines[0];
  ASSERT_GE(p.size(), 2u);

  // Every vertex on the centre line, within a quarter of omega (the band is
  // 0.8 omega wide, its points jittered by 0.3 spacing).
  double worst = 0;
  for (const Point_3& q : p) worst = std::max(worst, distance_to_line(q, band_start, band_axis));
  EXPECT_LE(worst, 0.25 * omega);

  // As long as the band, within omega.
  const double length = polyline_length(p);
  EXPECT_NEAR(length, band_length, omega);
  const auto [lo, hi] = extent_along(p, band_start, band_axis);

  // Along the line: the chord within 2 degrees, every segment within 15.
  const double chord_angle = angle_degrees(p.back() - p.front(), band_axis);
  EXPECT_LE(chord_angle, 2.0);
  double worst_segment_angle = 0, shortest = std::numeric_limits<double>::infinity(), longest = 0;
  double shortest_end = std::numeric_limits<double>::infinity();
  for (std::size_t i = 1; i < p.size(); ++i) {
    const double step = distance(p[i], p[i - 1]);
    worst_segment_angle = std::max(worst_segment_angle, angle_degrees(p[i] - p[i - 1], band_axis));
    if (i == 1 || i + 1 == p.size()) {
      shortest_end = std::min(shortest_end, step);
    } else {
      shortest = std::min(shortest, step);
      longest = std::max(longest, step);
    }
  }
  EXPECT_LE(worst_segment_angle, 15.0);
  // Steps of omega: inner segments between 0.5 and 1.5 omega; the first and
  // last may be shorter (the band ends anywhere), but not degenerate.
  EXPECT_GE(shortest, 0.5 * omega);
  EXPECT_LE(longest, 1.5 * omega);
  EXPECT_GT(shortest_end, 1e-3 * omega);

  std::cout << "[ measured ] straight band: " << p.size() << " vertices, length " << length << " of "
            << band_length << ", abscissae [" << lo << ", " << hi << "], max distance to line " << worst
            << ", chord angle " << chord_angle << " deg, worst segment angle " << worst_segment_angle
            << " deg, inner steps [" << shortest << ", " << longest << "], shortest end step " << shortest_end << "\n";
}

// The thesis' trap: following the direction of LARGER curvature (across the
// band) does not trace the band.  The same band is grown twice, once with
// feature_direction() along it (what the package uses: the direction of the
// curvature of smaller magnitude) and once across it; only the first gives a
// polyline along the line.
TEST(GrowFeatureCurves, FollowingTheLargerCurvatureDirectionDoesNotTraceTheBand)
{
  auto longest_extent = [](const Network& net) {
    double best = 0;
    for (const Polyline& p : net.polylines) {
      const auto [lo, hi] = extent_along(p, band_start, band_axis);
      best = std::max(best, hi - lo);
    }
    return best;
  };

  Feature_points right, wrong;
  add_band(right, band_start, band_end, band_width, spacing, Feature_type::RIDGE, band_curvature,
           Band_direction::along, band_plane_normal);
  add_band(wrong, band_start, band_end, band_width, spacing, Feature_type::RIDGE, band_curvature,
           Band_direction::across, band_plane_normal);
  const Network along = grow(right), across = grow(wrong);

  // Along the smaller-curvature direction: one polyline spanning the band.
  EXPECT_EQ(along.polylines.size(), 1u);
  EXPECT_GE(longest_extent(along), band_length - 2 * omega);

  // Across: no polyline reaches along the line further than 2 omega (a tenth
  // of the band), and no segment of any polyline runs along it (within 45 degrees).
  EXPECT_LT(longest_extent(across), 2 * omega);
  std::size_t along_segments = 0;
  for (const Polyline& p : across.polylines)
    for (std::size_t i = 1; i < p.size(); ++i) along_segments += angle_degrees(p[i] - p[i - 1], band_axis) < 45.0;
  EXPECT_EQ(along_segments, 0u);

  std::cout << "[ measured ] trap: along-direction growth: " << along.polylines.size()
            << " polyline(s), longest extent " << longest_extent(along) << "; across-direction growth: "
            << across.polylines.size() << " polyline(s), longest extent along the band "
            << longest_extent(across) << ", segments within 45 deg of the band " << along_segments << "\n";
}

// A ridge band continued by a valley band on the same line: two curves, one of
// each type, each confined to its own band.
TEST(GrowFeatureCurves, RidgeAndValleyOnOneLineAreGrownApartAndTyped)
{
  const Point_3 middle = band_start + 0.5 * band_length * band_axis;
  Feature_points f;
  add_band(f, band_start, middle, band_width, spacing, Feature_type::RIDGE, band_curvature,
           Band_direction::along, band_plane_normal, 42);
  add_band(f, middle, band_end, band_width, spacing, Feature_type::VALLEY, band_curvature,
           Band_direction::along, band_plane_normal, 43);
  const Network net = grow(f);

  ASSERT_EQ(net.polylines.size(), 2u);
  ASSERT_EQ(net.types.size(), 2u);
  const std::size_t r = net.types[0] == Feature_type::RIDGE ? 0 : 1;
  EXPECT_EQ(net.types[r], Feature_type::RIDGE);
  EXPECT_EQ(net.types[1 - r], Feature_type::VALLEY);

  const double half = 0.5 * band_length;
  const auto [rlo, rhi] = extent_along(net.polylines[r], band_start, band_axis);
  const auto [vlo, vhi] = extent_along(net.polylines[1 - r], band_start, band_axis);
  // Each vertex is a mean of points of its own band only.
  EXPECT_GE(rlo, -1e-9);
  EXPECT_LE(rhi, half + 1e-9);
  EXPECT_GE(vlo, half - 1e-9);
  EXPECT_LE(vhi, band_length + 1e-9);
  // And each covers its band but for up to omega at each end.
  EXPECT_GE(rhi - rlo, half - 2 * omega);
  EXPECT_GE(vhi - vlo, half - 2 * omega);
  for (const Polyline& p : net.polylines)
    for (const Point_3& q : p) EXPECT_LE(distance_to_line(q, band_start, band_axis), 0.25 * omega);
}

// A ridge band and a valley band side by side, 1.2 omega apart (their points
// within one omega-ball of each other): were the types mixed, the means would
// fall between the lines.
TEST(GrowFeatureCurves, ParallelRidgeAndValleyStayOnTheirOwnLines)
{
  const Vector_3 across = unit(CGAL::cross_product(band_plane_normal, band_axis));
  const Vector_3 shift = 1.2 * omega * across;
  Feature_points f;
  add_band(f, band_start, band_end, band_width, spacing, Feature_type::RIDGE, band_curvature,
           Band_direction::along, band_plane_normal, 42);
  add_band(f, band_start + shift, band_end + shift, band_width, spacing, Feature_type::VALLEY, band_curvature,
           Band_direction::along, band_plane_normal, 43);
  const Network net = grow(f);

  ASSERT_EQ(net.polylines.size(), 2u);
  ASSERT_EQ(net.types.size(), 2u);
  std::size_t ridges = 0;
  for (std::size_t i = 0; i < 2; ++i) {
    const bool ridge = net.types[i] == Feature_type::RIDGE;
    ridges += ridge;
    const Point_3 origin = ridge ? band_start : band_start + shift;
    double worst = 0;
    for (const Point_3& q : net.polylines[i]) worst = std::max(worst, distance_to_line(q, origin, band_axis));
    EXPECT_LE(worst, 0.25 * omega) << (ridge ? "ridge" : "valley");
    EXPECT_GE(polyline_length(net.polylines[i]), band_length - 2 * omega);
  }
  EXPECT_EQ(ridges, 1u);
}

// Points that are not feature points are never used.
TEST(GrowFeatureCurves, NoFeaturePointsGiveNoCurves)
{
  Feature_points f;
  add_band(f, band_start, band_end, band_width, spacing, Feature_type::RIDGE, band_curvature,
           Band_direction::along, band_plane_normal);
  std::fill(f.features.begin(), f.features.end(), Feature_type::NONE);
  const Network net = grow(f);
  EXPECT_TRUE(net.polylines.empty());
  EXPECT_TRUE(net.types.empty());
}

TEST(GrowFeatureCurves, InconsistentSizesAndBadRadiusAreRefused)
{
  Feature_points f;
  add_band(f, band_start, band_end, band_width, spacing, Feature_type::RIDGE, band_curvature);
  const auto np = CGAL::parameters::neighbor_radius(omega);

  std::vector<Curvatures> short_curvatures(f.curvatures.begin(), f.curvatures.end() - 1);
  EXPECT_THROW(FC::grow_feature_curves(f.points, short_curvatures, f.features, np), FC::Invalid_input_error);
  std::vector<Feature_type> short_features(f.features.begin(), f.features.end() - 1);
  EXPECT_THROW(FC::grow_feature_curves(f.points, f.curvatures, short_features, np), FC::Invalid_input_error);

  for (double bad : {0.0, -1.0, std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()})
    EXPECT_THROW(FC::grow_feature_curves(f.points, f.curvatures, f.features, CGAL::parameters::neighbor_radius(bad)),
                 FC::Invalid_input_error)
      << "neighbor_radius " << bad;

  std::vector<Point_3> with_nan = f.points;
  with_nan[3] = Point_3(std::numeric_limits<double>::quiet_NaN(), 0, 0);
  EXPECT_THROW(FC::grow_feature_curves(with_nan, f.curvatures, f.features, np), FC::Invalid_input_error);

  // The control: the same input with a valid radius is accepted.
  EXPECT_NO_THROW(FC::grow_feature_curves(f.points, f.curvatures, f.features, np));
}

// The crest placement (internal::Crease_locator) on roofs of slope 1 whose
// ridges run along y.  Noisy heights (sigma 0.05) on a grid of step 0.1; the
// locator's ball of radius 2 around a vertex near the crest.
namespace {

struct Roofs
{
  std::vector<Point_3> points;
  std::vector<Curvatures> curvatures;
};

// Heights max over the ridges c of 1 - |x - c|, on [-4, 4] x [-3, 3].
Roofs roofs(const std::vector<double>& ridges, unsigned seed)
{
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, 0.05);
  Roofs r;
  for (int i = -40; i <= 40; ++i)
    for (int j = -30; j <= 30; ++j) {
      const double x = 0.1 * i, y = 0.1 * j;
      double z = -std::numeric_limits<double>::infinity();
      for (double c : ridges) z = std::max(z, 1 - std::abs(x - c));
      z += noise(rng);
      r.points.emplace_back(x, y, z);
      Curvatures k;
      k.normal = Vector_3(0, 0, 1);
      k.valid = true;
      r.curvatures.push_back(k);
    }
  return r;
}

// The crest found from a vertex `offset` across the ridge at x = `ridge`.
Point_3 locate_crest(const Roofs& r, double ridge, double offset)
{
  const FC::internal::Crease_locator<Kernel> locator(r.points, r.curvatures, 2.0);
  return locator.locate(Point_3(ridge + offset, 0, 1 - std::abs(offset)), Vector_3(0, 1, 0), Feature_type::RIDGE);
}

} // namespace

// Analytic answer: the crest at (c, 0, 1), from a vertex 0.3 off it.
TEST(CreaseLocator, LoneRidgeIsPlacedOnItsCrest)
{
  for (unsigned seed = 1; seed <= 5; ++seed) {
    const Point_3 p = locate_crest(roofs({-1.0}, seed), -1.0, 0.3);
    EXPECT_NEAR(CGAL::to_double(p.x()), -1.0, 0.05) << "seed " << seed;
    EXPECT_NEAR(CGAL::to_double(p.z()), 1.0, 0.05) << "seed " << seed;
  }
}

// A second ridge 2.5 away (1.25 radii), the valley between them: the ball
// spans the slope beyond the valley, which rises again.  The wedge fitted to
// all those points put the crest up to 0.13 off (from a vertex on it); the
// wedge fitted to the points it explains stays within 0.08 of it, from a
// vertex on the crest or 0.3 outside it.
TEST(CreaseLocator, NearbyParallelRidgePullsTheCrestLittle)
{
  for (unsigned seed = 1; seed <= 5; ++seed)
    for (double offset : {0.0, -0.3}) {
      const Point_3 p = locate_crest(roofs({-1.25, 1.25}, seed), -1.25, offset);
      EXPECT_NEAR(CGAL::to_double(p.x()), -1.25, 0.08) << "seed " << seed << ", offset " << offset;
      EXPECT_NEAR(CGAL::to_double(p.z()), 1.0, 0.08) << "seed " << seed << ", offset " << offset;
    }
}
