// Tests of phase 4, chain_feature_curves(): hand-made polyline layouts whose
// chained result is known (bridged gaps, T-junctions, corners, closed loops,
// short curves), and the refusal of bad parameters.
#include <CGAL/Feature_curves/chain_feature_curves.h>

#include "feature_shapes.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <limits>
#include <vector>

namespace FC = CGAL::Feature_curves;
namespace FP = CGAL::Feature_curves::parameters;
using namespace feature_curves_testing;

namespace {

const double omega = 1.0;
// The defaults, in units of omega: maximum_gap_length 4, minimum_curve_length 3, cone 30 degrees.
const double maximum_gap = 4 * omega;
const double pi = 3.14159265358979323846;
const double not_a_number = std::numeric_limits<double>::quiet_NaN();

void chain(Network& net) { FC::chain_feature_curves(net, CGAL::parameters::neighbor_radius(omega)); }

// Two polylines along the x-axis, of length 6 omega each, facing each other
// across a gap of `gap` centred on the origin.
std::vector<Polyline> facing_pair(double gap)
{
  return {straight_polyline(Point_3(-0.5 * gap - 6 * omega, 0, 0), Point_3(-0.5 * gap, 0, 0), 0.5 * omega),
          straight_polyline(Point_3(0.5 * gap, 0, 0), Point_3(0.5 * gap + 6 * omega, 0, 0), 0.5 * omega)};
}

bool same_polylines(const std::vector<Polyline>& a, const std::vector<Polyline>& b)
{
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i] != b[i]) return false;
  return true;
}

} // namespace

// Two collinear ends facing each other across 1.5 omega (< 3 omega): one curve
// from end to end, through the middle of the gap.
TEST(ChainFeatureCurves, FacingEndsAcrossAShortGapAreBridged)
{
  const double gap = 1.5 * omega;
  Network net = make_network(facing_pair(gap));
  chain(net);

  ASSERT_EQ(net.polylines.size(), 1u);
  ASSERT_EQ(net.types.size(), 1u);
  EXPECT_EQ(net.types[0], Feature_type::RIDGE);
  EXPECT_TRUE(net.junctions.empty());
  EXPECT_EQ(net.statistics.gaps_bridged, 1u);
  const Polyline& p = net.polylines[0];
  const Point_3 left(-0.5 * gap - 6 * omega, 0, 0), right(0.5 * gap + 6 * omega, 0, 0);
  // The far ends are untouched, bitwise.
  EXPECT_TRUE((p.front() == left && p.back() == right) || (p.front() == right && p.back() == left));
  EXPECT_FALSE(is_closed(p));
  // The curve stays on the axis and spans it without folding back.
  EXPECT_NEAR(polyline_length(p), 12 * omega + gap, 1e-9);
  for (const Point_3& q : p) {
    EXPECT_NEAR(CGAL::to_double(q.y()), 0.0, 1e-12);
    EXPECT_NEAR(CGAL::to_double(q.z()), 0.0, 1e-12);
  }
  // The bridge passes through the middle of the gap, within 1e-9.
  EXPECT_LE(distance_to_polyline(Point_3(0, 0, 0), p), 1e-9);
}

// The same gap with the end of one curve turned by 40 degrees (> the 30-degree
// cone): that end does not face the other one, so nothing is joined, neither
// by the bridging step nor by the T-junction step.
TEST(ChainFeatureCurves, EndTurnedOutsideTheConeIsNotBridged)
{
  const double gap = 1.5 * omega;
  std::vector<Polyline> input = facing_pair(gap);
  // Turn the right curve about its tip, in the xy-plane, by 40 degrees.
  for (Point_3& q : input[1]) q = rotate(q, input[1].front(), Vector_3(0, 0, 1), 40.0 * pi / 180.0);
  for (const Point_3& q : input[1]) ASSERT_GE(CGAL::to_double(q.y()), -1e-12);

  for (bool t_junctions : {true, false}) {
    Network net = make_network(input);
    FC::chain_feature_curves(net, FP::combine(CGAL::parameters::neighbor_radius(omega),
                                              FP::join_t_junctions(t_junctions)));
    EXPECT_EQ(net.polylines.size(), 2u) << "join_t_junctions " << t_junctions;
    EXPECT_TRUE(same_polylines(net.polylines, input)) << "join_t_junctions " << t_junctions;
    EXPECT_EQ(net.statistics.gaps_bridged, 0u) << "join_t_junctions " << t_junctions;
    EXPECT_EQ(net.statistics.t_junctions, 0u) << "join_t_junctions " << t_junctions;
    EXPECT_TRUE(net.junctions.empty());
  }

  // The control: turned by 20 degrees (inside the cone), the ends are joined.
  std::vector<Polyline> inside = facing_pair(gap);
  for (Point_3& q : inside[1]) q = rotate(q, inside[1].front(), Vector_3(0, 0, 1), 20.0 * pi / 180.0);
  Network net = make_network(inside);
  chain(net);
  EXPECT_EQ(net.polylines.size(), 1u);
}

// Facing ends 1.2 times the maximum gap apart are not joined.
TEST(ChainFeatureCurves, GapLongerThanTheMaximumIsNotBridged)
{
  const std::vector<Polyline> input = facing_pair(1.2 * maximum_gap);
  Network net = make_network(input);
  chain(net);
  EXPECT_EQ(net.polylines.size(), 2u);
  EXPECT_TRUE(same_polylines(net.polylines, input));
  EXPECT_EQ(net.statistics.gaps_bridged, 0u);

  // With an explicit maximum_gap_length above the gap, they are.
  Network wide = make_network(input);
  FC::chain_feature_curves(wide, FP::combine(CGAL::parameters::neighbor_radius(omega),
                                             FP::maximum_gap_length(1.5 * maximum_gap)));
  EXPECT_EQ(wide.polylines.size(), 1u);
}

// A stem whose end lies 1.5 omega from the inside of a bar (between two of its
// vertices): the bar is split there and the three curves share that end point.
TEST(ChainFeatureCurves, StemMeetingABarMakesATJunction)
{
  const double d = 1.5 * omega, foot_x = 0.37 * omega;
  const Polyline bar = straight_polyline(Point_3(-5 * omega, 0, 0), Point_3(5 * omega, 0, 0), omega);
  const Polyline stem = straight_polyline(Point_3(foot_x, d, 0), Point_3(foot_x, d + 6 * omega, 0), 0.5 * omega);

  Network net = make_network({bar, stem});
  chain(net);
  ASSERT_EQ(net.polylines.size(), 3u);
  Point_3 j;
  ASSERT_TRUE(common_end(net.polylines, j)) << "the three curves share no end point";
  EXPECT_EQ(ends_at(net.polylines, j), 3u);
  // At the foot of the stem, not at the bar's nearest vertex 0.37 omega away.
  EXPECT_LE(distance(j, Point_3(foot_x, 0, 0)), 1e-9 * omega);
  ASSERT_EQ(net.junctions.size(), 1u);
  EXPECT_TRUE(net.junctions[0] == j);
  EXPECT_EQ(net.statistics.t_junctions, 1u);
  EXPECT_TRUE(junctions_are_consistent(net));
  EXPECT_EQ(near_miss_ends(net.polylines, omega), 0u);
  // The bar's two pieces keep its far ends and its length (the junction is on it).
  double bar_length = 0;
  std::size_t bar_pieces = 0;
  for (const Polyline& p : net.polylines)
    if (p.front() == bar.front() || p.back() == bar.front() || p.front() == bar.back() || p.back() == bar.back()) {
      bar_length += polyline_length(p);
      ++bar_pieces;
    }
  EXPECT_EQ(bar_pieces, 2u);
  EXPECT_NEAR(bar_length, 10 * omega, 1e-9);
  std::cout << "[ measured ] T-junction at (" << j << "), " << distance(j, Point_3(foot_x, 0, 0))
            << " from the foot of the stem\n";

  // Without T-junctions: nothing changes.
  Network off = make_network({bar, stem});
  FC::chain_feature_curves(off, FP::combine(CGAL::parameters::neighbor_radius(omega), FP::join_t_junctions(false)));
  EXPECT_EQ(off.polylines.size(), 2u);
  EXPECT_TRUE(same_polylines(off.polylines, {bar, stem}));
  EXPECT_TRUE(off.junctions.empty());
  EXPECT_EQ(off.statistics.t_junctions, 0u);
}

// Two parallel stems whose feet on a bar lie 0.3 omega apart (less than a
// quarter of the maximum gap): they meet the bar at one junction, the foot
// met first along the bar, and four ends meet there.
TEST(ChainFeatureCurves, StemsMeetingABarCloseTogetherShareOneJunction)
{
  const double d = 1.5 * omega, first_foot = 0.37 * omega, second_foot = 0.67 * omega;
  const Polyline bar = straight_polyline(Point_3(-5 * omega, 0, 0), Point_3(5 * omega, 0, 0), omega);
  const Polyline up = straight_polyline(Point_3(first_foot, d, 0), Point_3(first_foot, d + 6 * omega, 0), 0.5 * omega);
  const Polyline beside =
      straight_polyline(Point_3(second_foot, d, 0), Point_3(second_foot, d + 6 * omega, 0), 0.5 * omega);

  Network net = make_network({bar, up, beside});
  chain(net);
  ASSERT_EQ(net.polylines.size(), 4u);
  ASSERT_EQ(net.junctions.size(), 1u);
  const Point_3 j = net.junctions[0];
  EXPECT_LE(distance(j, Point_3(first_foot, 0, 0)), 1e-9 * omega);
  EXPECT_EQ(ends_at(net.polylines, j), 4u);
  EXPECT_EQ(ends_on_curve_insides(net), 0u);
  EXPECT_TRUE(junctions_are_consistent(net));
}

// Three curves along +x, +y and +z ending 0.8 omega short of the origin: their
// rays meet exactly at the origin, which becomes their common end.
TEST(ChainFeatureCurves, ThreeRaysMeetingAtACornerAreJoinedThere)
{
  const double e = 0.8 * omega, l = 6 * omega;
  const std::vector<Polyline> input = {straight_polyline(Point_3(l, 0, 0), Point_3(e, 0, 0), 0.5 * omega),
                                       straight_polyline(Point_3(0, l, 0), Point_3(0, e, 0), 0.5 * omega),
                                       straight_polyline(Point_3(0, 0, l), Point_3(0, 0, e), 0.5 * omega)};
  Network net = make_network(input);
  chain(net);

  ASSERT_EQ(net.polylines.size(), 3u);
  ASSERT_EQ(net.junctions.size(), 1u);
  const Point_3 j = net.junctions[0];
  const double error = distance(j, CGAL::ORIGIN);
  std::cout << "[ measured ] corner junction at (" << j << "), " << error << " from the origin\n";
  EXPECT_LE(error, 1e-9);
  EXPECT_EQ(ends_at(net.polylines, j), 3u);
  EXPECT_EQ(curves_ending_at(net.polylines, j), 3u);
  EXPECT_TRUE(junctions_are_consistent(net));
  // The far ends are untouched.
  for (const Polyline& p : input) EXPECT_EQ(ends_at(net.polylines, p.front()), 1u);
}

// A circle of radius 5 omega with a gap of about omega: closed into a loop.
TEST(ChainFeatureCurves, NearlyClosedCurveIsClosed)
{
  const double r = 5 * omega, gap_angle = omega / r;
  const Polyline arc = circle_arc(Point_3(0, 0, 0), r, 0.0, 2 * pi - gap_angle, 60);
  Network net = make_network({arc});
  chain(net);

  ASSERT_EQ(net.polylines.size(), 1u);
  const Polyline& p = net.polylines[0];
  EXPECT_TRUE(is_closed(p));
  EXPECT_TRUE(net.junctions.empty());
  // Every vertex, the closing one included, within 0.15 omega of the circle.
  // The closing vertex lies where the rays of the two ends meet; with exact
  // tangents that is r (1 / cos(gap_angle / 2) - 1) = 0.025 omega outside the
  // circle, and the tangents of the chainer are chords about 1.5 omega long,
  // which turn each ray outwards by about 0.15 rad: 0.025 + 0.5 tan(0.15) = 0.1 omega.
  double worst = 0;
  for (const Point_3& q : p) worst = std::max(worst, std::abs(distance(q, CGAL::ORIGIN) - r));
  EXPECT_LE(worst, 0.15 * omega);
  EXPECT_NEAR(polyline_length(p), 2 * pi * r, 0.05 * 2 * pi * r);
  std::cout << "[ measured ] closed loop: " << p.size() << " vertices, max distance to the circle " << worst << "\n";
}

// An isolated curve shorter than minimum_curve_length (3 omega) is dropped;
// a short curve between two corners is kept.
TEST(ChainFeatureCurves, ShortIsolatedCurveIsDroppedShortLinkIsKept)
{
  const double e = 0.5 * omega, d = 2.5 * omega, l = 5 * omega;
  std::vector<Polyline> input = {
    // The link, of length d - 2e = 1.5 omega, along x between two corners.
    straight_polyline(Point_3(e, 0, 0), Point_3(d - e, 0, 0), 0.5 * omega),
    // The corner at the origin: +y and +z.
    straight_polyline(Point_3(0, l, 0), Point_3(0, e, 0), 0.5 * omega),
    straight_polyline(Point_3(0, 0, l), Point_3(0, 0, e), 0.5 * omega),
    // The corner at (d, 0, 0): -y and -z.
    straight_polyline(Point_3(d, -l, 0), Point_3(d, -e, 0), 0.5 * omega),
    straight_polyline(Point_3(d, 0, -l), Point_3(d, 0, -e), 0.5 * omega),
    // Far from everything, omega long.
    straight_polyline(Point_3(20, 20, 0), Point_3(21, 20, 0), 0.5 * omega)};

  Network net = make_network(input);
  chain(net);
  EXPECT_EQ(net.polylines.size(), 5u);
  EXPECT_EQ(net.statistics.short_curves_removed, 1u);
  EXPECT_EQ(net.junctions.size(), 2u);
  std::size_t links = 0;
  for (const Polyline& p : net.polylines)
    if (ends_at(net.polylines, p.front()) == 3 && ends_at(net.polylines, p.back()) == 3) {
      ++links;
      EXPECT_LT(polyline_length(p), 3 * omega);
    }
  EXPECT_EQ(links, 1u);
  EXPECT_TRUE(junctions_are_consistent(net));
  EXPECT_EQ(near_miss_ends(net.polylines, omega), 0u);
  for (const Polyline& p : net.polylines) EXPECT_GE(distance(p.front(), Point_3(20.5, 20, 0)), 5.0);

  // With minimum_curve_length below its length, the isolated curve is kept.
  Network kept = make_network(input);
  FC::chain_feature_curves(kept, FP::combine(CGAL::parameters::neighbor_radius(omega),
                                             FP::minimum_curve_length(0.5 * omega)));
  EXPECT_EQ(kept.polylines.size(), 6u);
  EXPECT_EQ(kept.statistics.short_curves_removed, 0u);
}

// Explicit lengths replace neighbor_radius.
TEST(ChainFeatureCurves, ExplicitLengthsNeedNoNeighborRadius)
{
  Network net = make_network(facing_pair(1.5 * omega));
  EXPECT_NO_THROW(FC::chain_feature_curves(
    net, FP::combine(FP::maximum_gap_length(maximum_gap), FP::minimum_curve_length(3 * omega))));
  EXPECT_EQ(net.polylines.size(), 1u);
}

TEST(ChainFeatureCurves, BadParametersAreRefused)
{
  const Network good = make_network(facing_pair(1.5 * omega));
  const auto radius = CGAL::parameters::neighbor_radius(omega);
  auto refuses = [&](const auto& np, const char* what) {
    Network net = good;
    EXPECT_THROW(FC::chain_feature_curves(net, np), FC::Invalid_input_error) << what;
  };

  refuses(FP::combine(radius, FP::gap_cone_angle(0.0)), "gap_cone_angle 0");
  refuses(FP::combine(radius, FP::gap_cone_angle(90.0)), "gap_cone_angle 90");
  refuses(FP::combine(radius, FP::gap_cone_angle(-10.0)), "gap_cone_angle -10");
  refuses(FP::combine(radius, FP::gap_cone_angle(not_a_number)), "gap_cone_angle NaN");
  refuses(FP::combine(radius, FP::maximum_gap_length(-1.0)), "maximum_gap_length -1");
  refuses(FP::combine(radius, FP::maximum_gap_length(0.0)), "maximum_gap_length 0");
  refuses(FP::combine(radius, FP::maximum_gap_length(not_a_number)), "maximum_gap_length NaN");
  refuses(FP::combine(radius, FP::minimum_curve_length(-1.0)), "minimum_curve_length -1");
  refuses(FP::combine(radius, FP::minimum_curve_length(not_a_number)), "minimum_curve_length NaN");
  refuses(CGAL::parameters::neighbor_radius(-1.0), "neighbor_radius -1");
  refuses(CGAL::parameters::neighbor_radius(0.0), "neighbor_radius 0");
  refuses(CGAL::parameters::neighbor_radius(not_a_number), "neighbor_radius NaN");
  refuses(CGAL::parameters::default_values(), "no neighbor_radius and no lengths");
  refuses(FP::maximum_gap_length(maximum_gap), "maximum_gap_length alone");
  refuses(FP::minimum_curve_length(3 * omega), "minimum_curve_length alone");

  {
    Network net = good;
    net.types.push_back(Feature_type::VALLEY);
    EXPECT_THROW(FC::chain_feature_curves(net, radius), FC::Invalid_input_error) << "more types than polylines";
    net.types.resize(1);
    EXPECT_THROW(FC::chain_feature_curves(net, radius), FC::Invalid_input_error) << "fewer types than polylines";
  }
  for (double bad : {not_a_number, std::numeric_limits<double>::infinity()}) {
    Network net = good;
    net.polylines[1][2] = Point_3(0, bad, 0);
    EXPECT_THROW(FC::chain_feature_curves(net, radius), FC::Invalid_input_error) << "vertex coordinate " << bad;
  }

  // The control: the same network with valid parameters is accepted.
  Network net = good;
  EXPECT_NO_THROW(FC::chain_feature_curves(net, FP::combine(radius, FP::gap_cone_angle(45.0))));
}

// A closed curve brings two ends to its closing point: a curve ending there
// makes a junction of three branches, two curves ending there one of four,
// and neither is merged with the other through the loop's point.
TEST(ChainFeatureCurves, CurvesEndingAtTheClosingPointOfALoopMakeAJunction)
{
  const Point_3 p(5 * omega, 0, 0);
  Polyline loop = circle_arc(Point_3(0, 0, 0), 5 * omega, 0, 2 * 3.14159265358979323846, 40);
  loop.front() = loop.back() = p;
  const Polyline out = straight_polyline(p, Point_3(5 * omega, 0, 8 * omega), 0.5 * omega);
  const Polyline down = straight_polyline(p, Point_3(5 * omega, 0, -8 * omega), 0.5 * omega);
  for (bool both : {false, true}) {
    Network net = both ? make_network({loop, out, down}) : make_network({loop, out});
    chain(net);
    ASSERT_EQ(net.polylines.size(), both ? 3u : 2u) << (both ? "two curves" : "one curve");
    ASSERT_EQ(net.junctions.size(), 1u) << (both ? "two curves" : "one curve");
    EXPECT_TRUE(net.junctions[0] == p);
    EXPECT_TRUE(junctions_are_consistent(net));
  }
}

// The loop above, with one curve at its closing point p, is also met by a T
// at its far side: cutting the loop there must not join its two pieces again
// through p, where the other curve still ends (its end would be left on the
// inside of the loop, no junction).
TEST(ChainFeatureCurves, LoopCutByATKeepsTheJunctionAtItsClosingPoint)
{
  const Point_3 p(5 * omega, 0, 0), far_side(-5 * omega, 0, 0);
  Polyline loop = circle_arc(Point_3(0, 0, 0), 5 * omega, 0, 2 * pi, 20); // a vertex at far_side
  loop.front() = loop.back() = p;
  const Polyline out = straight_polyline(p, Point_3(5 * omega, 0, 8 * omega), 0.5 * omega);
  const Polyline bar = straight_polyline(Point_3(-13 * omega, 0, 0), Point_3(-6 * omega, 0, 0), 0.5 * omega);
  Network net = make_network({loop, out, bar});
  chain(net);
  EXPECT_EQ(net.statistics.t_junctions, 1u);
  EXPECT_EQ(ends_on_curve_insides(net), 0u);
  ASSERT_EQ(net.polylines.size(), 4u); // two halves of the loop, out, bar
  ASSERT_EQ(net.junctions.size(), 2u);
  const bool at_p = net.junctions[0] == p || net.junctions[1] == p;
  const double far = std::min(distance(net.junctions[0], far_side), distance(net.junctions[1], far_side));
  EXPECT_TRUE(at_p);
  EXPECT_LT(far, 1e-9 * omega);
  EXPECT_TRUE(junctions_are_consistent(net));
}
