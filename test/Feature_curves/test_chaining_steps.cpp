// Tests of the steps of the chainer on their own (internal/chaining/): the
// geometry of ends against analytic answers, the union-find against a naive
// partition, the index of ends on hand-made layouts, the splitting and the
// merging of curves, and the last step that puts junctions back on the surface.
#include <CGAL/Feature_curves/internal/chaining/End_geometry.h>
#include <CGAL/Feature_curves/internal/chaining/End_index.h>
#include <CGAL/Feature_curves/internal/chaining/Junctions_on_surface.h>
#include <CGAL/Feature_curves/internal/chaining/Merge_and_prune.h>
#include <CGAL/Feature_curves/internal/chaining/Split_curves.h>
#include <CGAL/Feature_curves/internal/chaining/Union_find.h>

#include "feature_shapes.h"

#include <CGAL/tags.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <random>
#include <vector>

namespace FCC = CGAL::Feature_curves::internal::chaining;
using namespace feature_curves_testing;

namespace {

typedef FCC::End<Kernel> End;
typedef FCC::End_geometry<Kernel> Geometry;
typedef FCC::End_index<Kernel> Index;

const double pi = 3.14159265358979323846;
const double gap = 4.0;
const double cone_degrees = 30.0;
const Geometry geometry(gap, std::cos(cone_degrees * pi / 180.0));

End end_at(const Point_3& tip, const Vector_3& direction, std::size_t curve = 0)
{
  return End{curve, false, tip, unit(direction)};
}

// The point at distance `d` from the origin, at `degrees` from the x-axis in the xy-plane.
Point_3 at_angle(double d, double degrees)
{
  const double a = degrees * pi / 180.0;
  return Point_3(d * std::cos(a), d * std::sin(a), 0);
}

void expect_near(const Point_3& p, const Point_3& q, double tolerance)
{
  EXPECT_NEAR(CGAL::to_double(p.x()), CGAL::to_double(q.x()), tolerance);
  EXPECT_NEAR(CGAL::to_double(p.y()), CGAL::to_double(q.y()), tolerance);
  EXPECT_NEAR(CGAL::to_double(p.z()), CGAL::to_double(q.z()), tolerance);
}

void expect_near(const Vector_3& u, const Vector_3& v, double tolerance)
{
  expect_near(CGAL::ORIGIN + u, CGAL::ORIGIN + v, tolerance);
}

} // namespace

// ---------------------------------------------------------------------------
// End geometry.

// On an arc of radius 10 with vertices 0.05 rad apart, the chord from the
// tip reaches half the gap (2) first at the 5th vertex (20 sin(0.025 k) >= 2
// for k >= 4.007): the tangent is that chord, at 0.125 rad from the circle's
// tangent at the tip, pointing out of the curve.
TEST(ChainingEndGeometry, TangentIsTheChordAboutHalfAGapBack)
{
  const double radius = 10, step = 0.05;
  const Polyline arc = circle_arc(Point_3(0, 0, 0), radius, 0.0, 40 * step, 40);
  const End front = geometry.make_end(arc, 7, false);
  EXPECT_EQ(front.curve, 7u);
  EXPECT_FALSE(front.at_back);
  EXPECT_TRUE(front.point == arc.front());
  const double half = 0.5 * 5 * step;
  expect_near(front.tangent, Vector_3(std::sin(half), -std::cos(half), 0), 1e-12);

  // The back end at angle 2 rad: the same chord, mirrored.
  const End back = geometry.make_end(arc, 7, true);
  EXPECT_TRUE(back.at_back);
  EXPECT_TRUE(back.point == arc.back());
  const double a = 40 * step - half; // the chord's direction is the circle's tangent at its middle
  expect_near(back.tangent, Vector_3(-std::sin(a), std::cos(a), 0), 1e-12);

  // A curve shorter than half the gap: the chord to its other end.
  const Polyline short_curve = straight_polyline(Point_3(0, 0, 0), Point_3(1, 1, 0), 0.25);
  expect_near(geometry.make_end(short_curve, 0, false).tangent, unit(Vector_3(-1, -1, 0)), 1e-15);
  expect_near(geometry.make_end(short_curve, 0, true).tangent, unit(Vector_3(1, 1, 0)), 1e-15);
}

TEST(ChainingEndGeometry, FreeEndsAreBothEndsOfOpenCurves)
{
  const std::vector<Polyline> polylines = {straight_polyline(Point_3(0, 0, 0), Point_3(3, 0, 0), 1),
                                           circle_arc(Point_3(0, 0, 0), 1, 0, 2 * pi, 8)};
  std::vector<Polyline> closed = polylines;
  closed[1].back() = closed[1].front();
  const std::vector<End> ends = geometry.free_ends(closed);
  ASSERT_EQ(ends.size(), 2u);
  EXPECT_EQ(ends[0].curve, 0u);
  EXPECT_FALSE(ends[0].at_back);
  EXPECT_TRUE(ends[1].at_back);
  expect_near(ends[0].tangent, Vector_3(-1, 0, 0), 0);
  expect_near(ends[1].tangent, Vector_3(1, 0, 0), 0);
}

// An end at the origin along +x, cone of 30 degrees, gap 4, lateral tolerance
// 4 / 6: at 3 from the tip the angle decides, to within a millionth of a
// degree; near the tip the lateral tolerance does, and behind the tip by no
// more than it a point still counts.
TEST(ChainingEndGeometry, ConeTestAtTheBoundaryAngle)
{
  const End e = end_at(Point_3(0, 0, 0), Vector_3(1, 0, 0));
  const double tolerance = gap / 6;
  EXPECT_DOUBLE_EQ(geometry.tolerance(), tolerance);
  EXPECT_TRUE(geometry.in_cone(e, at_angle(3, cone_degrees - 1e-6)));
  EXPECT_FALSE(geometry.in_cone(e, at_angle(3, cone_degrees + 1e-6)));
  EXPECT_TRUE(geometry.in_cone(e, at_angle(3, -(cone_degrees - 1e-6))));
  EXPECT_FALSE(geometry.in_cone(e, at_angle(3, -(cone_degrees + 1e-6))));
  // Within the gap, and not beyond it.
  EXPECT_TRUE(geometry.in_cone(e, Point_3(gap - 1e-9, 0, 0)));
  EXPECT_FALSE(geometry.in_cone(e, Point_3(gap + 1e-9, 0, 0)));
  // At 50 degrees, inside the lateral tolerance only.
  EXPECT_TRUE(geometry.in_cone(e, Point_3(0.5, tolerance - 1e-9, 0)));
  EXPECT_FALSE(geometry.in_cone(e, Point_3(0.5, tolerance + 1e-9, 0)));
  // Behind the tip.
  EXPECT_TRUE(geometry.in_cone(e, Point_3(-(tolerance - 1e-9), 0, 0)));
  EXPECT_FALSE(geometry.in_cone(e, Point_3(-(tolerance + 1e-9), 0, 0)));
}

TEST(ChainingEndGeometry, FacingAndConvergingEnds)
{
  // Collinear ends 2 apart, pointing at each other: facing, not converging (parallel).
  const End left = end_at(Point_3(-1, 0, 0), Vector_3(1, 0, 0), 0);
  const End right = end_at(Point_3(1, 0, 0), Vector_3(-1, 0, 0), 1);
  EXPECT_TRUE(geometry.facing(left, right));
  EXPECT_FALSE(geometry.converging(left, right));
  // Pointing away from each other: neither.
  const End away = end_at(Point_3(1, 0, 0), Vector_3(1, 0, 0), 1);
  EXPECT_FALSE(geometry.facing(left, away));

  // Perpendicular rays meeting at (1, 1, 0), 1 ahead of both tips: converging.
  const End a = end_at(Point_3(0, 1, 0), Vector_3(1, 0, 0), 0);
  const End b = end_at(Point_3(1, 0, 0), Vector_3(0, 1, 0), 1);
  EXPECT_TRUE(geometry.converging(a, b));
  EXPECT_FALSE(geometry.facing(a, b)); // the tangents do not oppose
  // Lifted apart by more than twice the lateral tolerance: the rays miss each other.
  const End lifted = end_at(Point_3(1, 0, 2 * geometry.tolerance() + 1e-6), Vector_3(0, 1, 0), 1);
  EXPECT_FALSE(geometry.converging(a, lifted));
  const End lifted_less = end_at(Point_3(1, 0, 2 * geometry.tolerance() - 1e-6), Vector_3(0, 1, 0), 1);
  EXPECT_TRUE(geometry.converging(a, lifted_less));
  // Meeting behind one tip: not converging.
  const End past = end_at(Point_3(1, 2, 0), Vector_3(0, 1, 0), 1);
  EXPECT_FALSE(geometry.converging(a, past));
  // Tangents at cos > 0.94 (19 degrees apart) are parallel for this test.
  EXPECT_TRUE(Geometry::parallel(std::cos(19.0 * pi / 180.0)));
  EXPECT_FALSE(Geometry::parallel(std::cos(20.5 * pi / 180.0)));
  EXPECT_TRUE(Geometry::parallel(-std::cos(19.0 * pi / 180.0)));
}

// Three rays through (1, 2, 3) along non-coplanar directions, their tips 1.5
// to 2.5 before it: the least-squares point is (1, 2, 3).
TEST(ChainingEndGeometry, JunctionOfThreeRaysThroughAKnownPoint)
{
  const Point_3 j(1, 2, 3);
  const std::vector<Vector_3> directions = {unit(Vector_3(1, 0.2, -0.1)), unit(Vector_3(-0.3, 1, 0.4)),
                                            unit(Vector_3(0.2, -0.5, 1))};
  const double distances[3] = {1.5, 2.0, 2.5};
  std::vector<End> ends;
  for (std::size_t i = 0; i < 3; ++i) ends.push_back(end_at(j - distances[i] * directions[i], directions[i], i));
  Point_3 nearest(0, 0, 0);
  ASSERT_TRUE(FCC::nearest_point_to_lines<Kernel>(ends, nearest));
  expect_near(nearest, j, 1e-12);
  expect_near(geometry.junction_point(ends), j, 1e-12);

  // The same rays with their tips farther than the gap (4) from the point:
  // the junction falls back to the centroid of the tips.
  std::vector<End> far;
  for (std::size_t i = 0; i < 3; ++i) far.push_back(end_at(j - (4.5 + i) * directions[i], directions[i], i));
  const Vector_3 sum = (far[0].point - CGAL::ORIGIN) + (far[1].point - CGAL::ORIGIN) + (far[2].point - CGAL::ORIGIN);
  expect_near(geometry.junction_point(far), CGAL::ORIGIN + sum / 3.0, 1e-12);
}

// Two skew perpendicular lines, x-axis and the line z = 1 along y: the point
// nearest to both is the middle of their common perpendicular, (0, 0, 0.5).
TEST(ChainingEndGeometry, JunctionOfTwoSkewRaysIsTheMiddleOfTheirCommonPerpendicular)
{
  const std::vector<End> ends = {end_at(Point_3(-1, 0, 0), Vector_3(1, 0, 0), 0),
                                 end_at(Point_3(0, -1, 1), Vector_3(0, 1, 0), 1)};
  expect_near(geometry.junction_point(ends), Point_3(0, 0, 0.5), 1e-12);
}

// Parallel rays have no meeting point: two facing ends meet half-way between
// their tips, and three parallel lines make a singular system.
TEST(ChainingEndGeometry, ParallelRaysMeetAtTheCentroidOfTheirTips)
{
  const std::vector<End> facing = {end_at(Point_3(-1, 0.1, 0), Vector_3(1, 0, 0), 0),
                                   end_at(Point_3(2, -0.1, 0), Vector_3(-1, 0, 0), 1)};
  expect_near(geometry.junction_point(facing), Point_3(0.5, 0, 0), 1e-15);

  const std::vector<End> three = {end_at(Point_3(0, 0, 0), Vector_3(0, 0, 1), 0),
                                  end_at(Point_3(1, 0, 0.5), Vector_3(0, 0, 1), 1),
                                  end_at(Point_3(0, 1, 1), Vector_3(0, 0, -1), 2)};
  Point_3 untouched(7, 7, 7);
  EXPECT_FALSE(FCC::nearest_point_to_lines<Kernel>(three, untouched));
  EXPECT_TRUE(untouched == Point_3(7, 7, 7));
  expect_near(geometry.junction_point(three), Point_3(1.0 / 3, 1.0 / 3, 0.5), 1e-15);
}

// ---------------------------------------------------------------------------
// Union-find.

TEST(ChainingUnionFind, MembersInUnionOrderUnderTheFirstLeader)
{
  FCC::Union_find sets(6);
  EXPECT_EQ(sets.size(), 6u);
  EXPECT_TRUE(sets.unite(0, 1));
  EXPECT_TRUE(sets.unite(2, 3));
  EXPECT_TRUE(sets.unite(1, 3));
  EXPECT_FALSE(sets.unite(3, 0)); // already one set
  EXPECT_EQ(sets.members(2), (std::vector<std::size_t>{0, 1, 2, 3}));
  EXPECT_EQ(sets.leader(3), 0u);
  EXPECT_TRUE(sets.same_set(0, 3));
  EXPECT_FALSE(sets.same_set(0, 4));
  EXPECT_EQ(sets.members(5), (std::vector<std::size_t>{5}));

  // A single element named first leads the union of four, although the tree
  // of the four keeps its root (union by size).
  const std::size_t big_root = sets.find(0);
  EXPECT_TRUE(sets.unite(4, 0));
  EXPECT_EQ(sets.find(4), big_root);
  EXPECT_EQ(sets.leader(2), 4u);
  EXPECT_EQ(sets.members(1), (std::vector<std::size_t>{4, 0, 1, 2, 3}));
}

// Random unions against a naive partition that relabels and concatenates.
TEST(ChainingUnionFind, AgreesWithANaivePartition)
{
  const std::size_t n = 200;
  FCC::Union_find sets(n);
  std::vector<std::size_t> label(n);
  std::vector<std::vector<std::size_t>> lists(n);
  for (std::size_t i = 0; i < n; ++i) label[i] = i, lists[i] = {i};
  std::mt19937 rng(42);
  std::uniform_int_distribution<std::size_t> pick(0, n - 1);
  for (int step = 0; step < 150; ++step) {
    const std::size_t a = pick(rng), b = pick(rng);
    const std::size_t la = label[a], lb = label[b];
    EXPECT_EQ(sets.unite(a, b), la != lb);
    if (la == lb) continue;
    for (std::size_t i : lists[lb]) label[i] = la;
    lists[la].insert(lists[la].end(), lists[lb].begin(), lists[lb].end());
    lists[lb].clear();
  }
  for (std::size_t i = 0; i < n; ++i) {
    EXPECT_EQ(sets.leader(i), label[i]) << i;
    EXPECT_EQ(sets.members(i), lists[label[i]]) << i;
  }
}

// ---------------------------------------------------------------------------
// The index of ends.

// Three open curves meeting at P; a loop closing at Q, and a fourth curve
// from Q to R; a two-vertex curve whose ends are both S.
TEST(ChainingEndIndex, DegreesAtPointsWithClosedCurvesCountingTwo)
{
  const Point_3 P(0, 0, 0), Q(5, 0, 0), R(8, 0, 0), S(-3, 1, 0);
  std::vector<Polyline> polylines = {
    straight_polyline(Point_3(-2, 0, 0), P, 1), straight_polyline(P, Point_3(0, 2, 0), 1),
    straight_polyline(Point_3(0, -2, 0), P, 1), circle_arc(Point_3(6, 0, 0), 1, pi, 3 * pi, 12),
    straight_polyline(Q, R, 1), Polyline{S, S}};
  polylines[3].front() = polylines[3].back() = Q;
  const Index index(polylines);

  // Points in increasing order of their coordinates.
  ASSERT_EQ(index.size(), 7u);
  for (std::size_t id = 1; id < index.size(); ++id)
    EXPECT_TRUE(FCC::point_key(index.point(id - 1)) < FCC::point_key(index.point(id)));

  EXPECT_EQ(index.degree_at(P), 3u);
  EXPECT_EQ(index.degree_at(Q), 3u); // the loop brings two
  EXPECT_EQ(index.open_degree_at(Q), 1u);
  EXPECT_EQ(index.degree_at(R), 1u);
  EXPECT_EQ(index.degree_at(S), 2u);
  EXPECT_EQ(index.degree_at(Point_3(-1, 0, 0)), 0u); // an inside vertex
  EXPECT_EQ(index.find(Point_3(-1, 0, 0)), index.size());

  const std::size_t q = index.find(Q);
  ASSERT_LT(q, index.size());
  EXPECT_TRUE(index.is_closing_point(q));
  EXPECT_FALSE(index.is_closing_point(index.find(P)));
  EXPECT_FALSE(index.is_closing_point(index.find(S))); // two vertices do not close a curve
  EXPECT_EQ(index.open_ends(q), (std::vector<Index::Curve_end>{{4, false}}));
  // Curves in order, the front of a curve before its back.
  EXPECT_EQ(index.open_ends(index.find(P)), (std::vector<Index::Curve_end>{{0, true}, {1, false}, {2, true}}));
  EXPECT_EQ(index.open_ends(index.find(S)), (std::vector<Index::Curve_end>{{5, false}, {5, true}}));

  // The junctions, in the order of their points: P (0, 0, 0) before Q (5, 0, 0).
  const std::vector<Point_3> junctions = index.junctions();
  ASSERT_EQ(junctions.size(), 2u);
  EXPECT_TRUE(junctions[0] == P);
  EXPECT_TRUE(junctions[1] == Q);
}

TEST(ChainingEndIndex, PolylinesOfFewerThanTwoVerticesHaveNoEnds)
{
  const std::vector<Polyline> polylines = {Polyline{}, Polyline{Point_3(1, 1, 1)}};
  const Index index(polylines);
  EXPECT_EQ(index.size(), 0u);
  EXPECT_TRUE(index.junctions().empty());
}

// ---------------------------------------------------------------------------
// Splitting, merging and pruning.

TEST(ChainingSplits, PointsOnASegment)
{
  const Point_3 p(0, 0, 0), q(2, 2, 0);
  EXPECT_TRUE(FCC::on_segment(p, q, Point_3(1, 1, 0)));
  EXPECT_TRUE(FCC::on_segment(p, q, q));
  EXPECT_FALSE(FCC::on_segment(p, q, Point_3(1, 1, 1e-6)));
  EXPECT_FALSE(FCC::on_segment(p, q, Point_3(3, 3, 0))); // on the line, past q
  EXPECT_FALSE(FCC::on_segment(p, p, Point_3(1, 1, 0))); // a degenerate segment holds only p
}

// A curve of four unit segments, cut at 0.5 and at 2.5 along it (and a second
// split at 2.5 on the same point): three pieces that share the cut points.
TEST(ChainingSplits, CurveCutIntoPiecesAtItsSplits)
{
  Network net = make_network({straight_polyline(Point_3(0, 0, 0), Point_3(4, 0, 0), 1)}, Feature_type::VALLEY);
  const Index index(net.polylines);
  typedef FCC::Split<Kernel> Split;
  const std::vector<Split> splits = {Split{0, 0, 0.5, Point_3(0.5, 0, 0), Point_3(0.5, 3, 0)},
                                     Split{0, 2, 0.5, Point_3(2.5, 0, 0), Point_3(2.5, 3, 0)},
                                     Split{0, 2, 0.5, Point_3(2.5, 0, 0), Point_3(2.5, -3, 0)}};
  FCC::Curve_splitter<Kernel>(net, index, gap).split_curve(0, splits, 0, splits.size(), false);
  ASSERT_EQ(net.polylines.size(), 3u);
  ASSERT_EQ(net.types.size(), 3u);
  EXPECT_EQ(net.polylines[0], (Polyline{Point_3(0, 0, 0), Point_3(0.5, 0, 0)}));
  EXPECT_EQ(net.polylines[1], (Polyline{Point_3(0.5, 0, 0), Point_3(1, 0, 0), Point_3(2, 0, 0), Point_3(2.5, 0, 0)}));
  EXPECT_EQ(net.polylines[2], (Polyline{Point_3(2.5, 0, 0), Point_3(3, 0, 0), Point_3(4, 0, 0)}));
  EXPECT_EQ(net.types[2], Feature_type::VALLEY);
}

// Two curves of one type whose ends meet at (3, 0, 0), the second one given
// backwards: one curve from (0, 0, 0) to (6, 0, 0) through the shared point.
// A curve of the other type ending at (6, 0, 0) is left alone, and so is a
// pair of ends of different types.
TEST(ChainingMerge, CurvesMergeThroughAPointOfDegreeTwo)
{
  Network net = make_network({straight_polyline(Point_3(0, 0, 0), Point_3(3, 0, 0), 1),
                              straight_polyline(Point_3(6, 0, 0), Point_3(3, 0, 0), 1),
                              straight_polyline(Point_3(6, 0, 0), Point_3(6, 5, 0), 1)});
  net.types[2] = Feature_type::VALLEY;
  FCC::Curve_merger<Kernel>(net).run();
  ASSERT_EQ(net.polylines.size(), 2u);
  EXPECT_EQ(net.polylines[0], straight_polyline(Point_3(0, 0, 0), Point_3(6, 0, 0), 1));
  EXPECT_EQ(net.types[0], Feature_type::RIDGE);
  EXPECT_EQ(net.types[1], Feature_type::VALLEY);
}

// Two half circles ending at each other's ends: merged at the first point,
// (-1, 0, 0), they make one curve whose ends meet at (1, 0, 0), closed.
TEST(ChainingMerge, CurvesWhoseEndsMeetCloseIntoALoop)
{
  const Polyline upper = circle_arc(Point_3(0, 0, 0), 1, 0, pi, 8);
  Polyline lower = circle_arc(Point_3(0, 0, 0), 1, pi, 2 * pi, 8);
  lower.back() = upper.front();
  Network net = make_network({upper, lower});
  FCC::Curve_merger<Kernel>(net).run();
  ASSERT_EQ(net.polylines.size(), 1u);
  EXPECT_TRUE(is_closed(net.polylines[0]));
  EXPECT_TRUE(net.polylines[0].front() == upper.front());
  EXPECT_EQ(net.polylines[0].size(), 17u);
}

// Two curves that end where a loop closes branch off the loop: they stay two.
TEST(ChainingMerge, NoMergeThroughTheClosingPointOfALoop)
{
  Polyline loop = circle_arc(Point_3(1, 0, 0), 1, pi, 3 * pi, 16);
  loop.front() = loop.back() = Point_3(0, 0, 0);
  Network net = make_network({loop, straight_polyline(Point_3(-3, 0, 0), Point_3(0, 0, 0), 1),
                              straight_polyline(Point_3(0, 0, 0), Point_3(0, 3, 0), 1)});
  FCC::Curve_merger<Kernel>(net).run();
  EXPECT_EQ(net.polylines.size(), 3u);
}

// Of three curves of length 2 (minimum 3): one alone is dropped, and two
// sharing an end are kept; a closed curve of length ~6.3 is kept.
TEST(ChainingPrune, ShortIsolatedCurvesAreDropped)
{
  Polyline loop = circle_arc(Point_3(10, 0, 0), 1, 0, 2 * pi, 32);
  loop.back() = loop.front();
  Network net = make_network({straight_polyline(Point_3(0, 0, 0), Point_3(2, 0, 0), 1),
                              straight_polyline(Point_3(0, 5, 0), Point_3(2, 5, 0), 1),
                              straight_polyline(Point_3(2, 5, 0), Point_3(2, 7, 0), 1), loop});
  EXPECT_EQ(FCC::remove_short_isolated(net, 3.0), 1u);
  ASSERT_EQ(net.polylines.size(), 3u);
  EXPECT_TRUE(net.polylines[0].front() == Point_3(0, 5, 0));
  EXPECT_TRUE(is_closed(net.polylines[2]));
  EXPECT_EQ(FCC::remove_short_isolated(net, 7.0), 1u); // the loop is isolated too
  EXPECT_EQ(net.polylines.size(), 2u);
}

// ---------------------------------------------------------------------------
// Junctions back on the surface.

// Candidates along the x-axis every 0.1; a junction 0.05 above them stays,
// one 2 above (0.43, 0, 0) moves to the candidate (0.4, 0, 0), in the list of
// junctions and in the curves that end there, and non-candidates are ignored.
TEST(ChainingJunctionsOnSurface, JunctionsFarFromEveryCandidateMoveToTheNearest)
{
  std::vector<Point_3> points;
  std::vector<Feature_type> candidates;
  for (int i = 0; i <= 10; ++i) {
    points.emplace_back(0.1 * i, 0, 0);
    candidates.push_back(Feature_type::RIDGE);
  }
  points.emplace_back(0.43, 0, 1.9); // nearer, but no candidate
  candidates.push_back(Feature_type::NONE);
  FCC::Candidate_grid<Kernel> grid;
  grid.build<CGAL::Sequential_tag>(points, candidates, 0.25);
  EXPECT_EQ(grid.members.size(), 11u);

  const Point_3 on(0.5, 0.05, 0), off(0.43, 0, 2);
  Network net = make_network({Polyline{Point_3(0, 5, 0), on}, Polyline{off, Point_3(5, 5, 5)},
                              Polyline{Point_3(-5, 0, 3), off}});
  net.junctions = {on, off};
  EXPECT_EQ(FCC::keep_junctions_on_surface(points, grid, 0.25, net), 1u);
  EXPECT_TRUE(net.junctions[0] == on);
  EXPECT_TRUE(net.junctions[1] == points[4]);
  EXPECT_TRUE(net.polylines[0].back() == on);
  EXPECT_TRUE(net.polylines[1].front() == points[4]);
  EXPECT_TRUE(net.polylines[2].back() == points[4]);
  EXPECT_TRUE(net.polylines[1].back() == Point_3(5, 5, 5));
}

TEST(ChainingJunctionsOnSurface, NoCandidatesMovesNothing)
{
  const std::vector<Point_3> points = {Point_3(0, 0, 0)};
  FCC::Candidate_grid<Kernel> grid;
  grid.build<CGAL::Sequential_tag>(points, {Feature_type::NONE}, 1.0);
  Network net = make_network({Polyline{Point_3(0, 5, 0), Point_3(9, 9, 9)}});
  net.junctions = {Point_3(9, 9, 9)};
  EXPECT_EQ(FCC::keep_junctions_on_surface(points, grid, 1.0, net), 0u);
  EXPECT_TRUE(net.junctions[0] == Point_3(9, 9, 9));
}
