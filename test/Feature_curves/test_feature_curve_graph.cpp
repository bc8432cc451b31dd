// Tests of make_feature_curve_graph(): hand-made networks whose graph is
// known (a T, a closed loop, a five-way junction, a curve at no junction),
// the chainer's T-junction, the cube from detect_feature_curves() against the
// cube's own graph, and the refusal of networks that are no graph.
#include <CGAL/Feature_curves/Feature_curve_graph.h>
#include <CGAL/Feature_curves/chain_feature_curves.h>
#include <CGAL/Feature_curves/detect_feature_curves.h>
#include <CGAL/IO/read_points.h>

#include "feature_shapes.h"
#include "models.h"
#include "synthetic_shapes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <map>
#include <string>
#include <limits>
#include <set>
#include <utility>
#include <vector>

namespace FC = CGAL::Feature_curves;
using namespace feature_curves_testing;

namespace {

typedef FC::Feature_curve_graph Graph;
typedef FC::Junction_incidence_kind Incidence;
typedef Graph::Junction_id Junction_id;

const Point_3 origin(0, 0, 0);

Network with_junctions(const std::vector<Polyline>& polylines, const std::vector<Point_3>& junctions)
{
  Network net = make_network(polylines);
  net.junctions = junctions;
  return net;
}

void expect_incidence(const FC::Junction_incidence& i, std::size_t curve, std::size_t vertex, Incidence kind)
{
  EXPECT_EQ(i.curve, curve);
  EXPECT_EQ(i.vertex, vertex);
  EXPECT_EQ(i.kind, kind);
}

// The invariants of any graph: each end junction of a curve lists that end,
// each listed end names the junction back, and the degrees add up to the
// curve ends at junctions plus twice the curves passing through.
void expect_consistent(const Network& net, const Graph& g)
{
  ASSERT_EQ(g.junctions.size(), net.junctions.size());
  ASSERT_EQ(g.curve_ends.size(), net.polylines.size());
  std::size_t ends_at_junctions = 0, degrees = 0, through = 0;
  for (std::size_t c = 0; c < g.curve_ends.size(); ++c)
    for (int e = 0; e < 2; ++e) {
      const Junction_id j = g.curve_ends[c][e];
      if (!j) continue;
      ++ends_at_junctions;
      const Incidence kind = e ? Incidence::BACK : Incidence::FRONT;
      std::size_t listed = 0;
      for (const FC::Junction_incidence& i : g.junctions[*j].curves) listed += i.curve == c && i.kind == kind;
      EXPECT_EQ(listed, 1u) << "curve " << c << " end " << e;
      EXPECT_EQ(net.junctions[*j], e ? net.polylines[c].back() : net.polylines[c].front());
    }
  for (std::size_t j = 0; j < g.junctions.size(); ++j) {
    degrees += g.junctions[j].degree;
    for (const FC::Junction_incidence& i : g.junctions[j].curves) {
      EXPECT_EQ(net.polylines[i.curve][i.vertex], net.junctions[j]) << "junction " << j;
      if (i.kind == Incidence::THROUGH) ++through;
      else EXPECT_EQ(g.curve_ends[i.curve][i.kind == Incidence::BACK], Junction_id(j)) << "junction " << j;
    }
  }
  EXPECT_EQ(degrees, ends_at_junctions + 2 * through);
}

// `n` straight curves of 4 vertices from the origin outwards, in the plane z = 0
// at angles 2 pi k / n; the odd ones reversed, so that they end there.
std::vector<Polyline> star(std::size_t n)
{
  std::vector<Polyline> curves;
  for (std::size_t k = 0; k < n; ++k) {
    const double a = 2 * 3.14159265358979323846 * double(k) / double(n);
    Polyline p = straight_polyline(origin, Point_3(3 * std::cos(a), 3 * std::sin(a), 0), 1.0);
    if (k % 2) std::reverse(p.begin(), p.end());
    curves.push_back(p);
  }
  return curves;
}

// The graph of a network of the detection: consistent, every junction a
// corner (the chainer splits the bar of a T), and every curve end that shares
// its point with two or more other ends (counted independently, by
// coordinates) at a junction, every other end at none.
void expect_graph_of_detection(const Network& net)
{
  const Graph g = FC::make_feature_curve_graph(net);
  expect_consistent(net, g);
  for (std::size_t j = 0; j < g.junctions.size(); ++j) {
    EXPECT_EQ(g.junctions[j].kind, FC::Junction_kind::CORNER) << "junction " << j;
    EXPECT_GE(g.junctions[j].degree, 3u) << "junction " << j;
  }
  std::map<std::array<double, 3>, std::size_t> ends_at;
  auto key = [](const Point_3& p) { return std::array<double, 3>{p.x(), p.y(), p.z()}; };
  for (const Polyline& p : net.polylines) ++ends_at[key(p.front())], ++ends_at[key(p.back())];
  for (std::size_t c = 0; c < net.polylines.size(); ++c) {
    EXPECT_EQ(bool(g.curve_ends[c][0]), ends_at[key(net.polylines[c].front())] >= 3) << "curve " << c;
    EXPECT_EQ(bool(g.curve_ends[c][1]), ends_at[key(net.polylines[c].back())] >= 3) << "curve " << c;
  }
}

} // namespace

// A stem ending on the inside of a bar, the bar not split: a T of degree 3,
// the bar listed with its vertex there, only the stem ending at the junction.
TEST(FeatureCurveGraph, StemOnTheInsideOfABarIsAT)
{
  const Polyline bar = straight_polyline(Point_3(-2, 0, 0), Point_3(2, 0, 0), 1.0);
  const Polyline stem = straight_polyline(Point_3(0, 3, 0), origin, 1.0);
  ASSERT_EQ(bar[2], origin);
  const Network net = with_junctions({bar, stem}, {origin});
  const Graph g = FC::make_feature_curve_graph(net);
  expect_consistent(net, g);

  ASSERT_EQ(g.junctions.size(), 1u);
  EXPECT_EQ(g.junctions[0].kind, FC::Junction_kind::T_JUNCTION);
  EXPECT_EQ(g.junctions[0].degree, 3u);
  ASSERT_EQ(g.junctions[0].curves.size(), 2u);
  expect_incidence(g.junctions[0].curves[0], 0, 2, Incidence::THROUGH);
  expect_incidence(g.junctions[0].curves[1], 1, 3, Incidence::BACK);
  EXPECT_EQ(g.curve_ends[0][0], std::nullopt);
  EXPECT_EQ(g.curve_ends[0][1], std::nullopt);
  EXPECT_EQ(g.curve_ends[1][0], std::nullopt);
  EXPECT_EQ(g.curve_ends[1][1], Junction_id(0));
}

// The chainer splits the bar that a stem meets: three curve ends at one
// point, a corner of degree 3, as the documentation says.
TEST(FeatureCurveGraph, ChainersTJunctionIsACornerOfDegreeThree)
{
  const Polyline bar = straight_polyline(Point_3(-5, 0, 0), Point_3(5, 0, 0), 1.0);
  const Polyline stem = straight_polyline(Point_3(0.37, 1.5, 0), Point_3(0.37, 7.5, 0), 0.5);
  Network net = make_network({bar, stem});
  FC::chain_feature_curves(net, CGAL::parameters::neighbor_radius(1.0));
  ASSERT_EQ(net.statistics.t_junctions, 1u);
  const Graph g = FC::make_feature_curve_graph(net);
  expect_consistent(net, g);

  ASSERT_EQ(g.junctions.size(), 1u);
  EXPECT_EQ(g.junctions[0].kind, FC::Junction_kind::CORNER);
  EXPECT_EQ(g.junctions[0].degree, 3u);
  ASSERT_EQ(g.curve_ends.size(), 3u);
  std::size_t ends = 0;
  for (const auto& e : g.curve_ends) ends += (e[0] == Junction_id(0)) + (e[1] == Junction_id(0));
  EXPECT_EQ(ends, 3u);
}

// A closed square listed as a junction at its closing point: a closing point
// of degree 2, both ends of the square there.  A curve that also ends there
// makes it a corner of degree 3.
TEST(FeatureCurveGraph, ClosedLoopAloneMakesAClosingPoint)
{
  const Polyline square = {origin, Point_3(1, 0, 0), Point_3(1, 1, 0), Point_3(0, 1, 0), origin};
  const Network loop = with_junctions({square}, {origin});
  const Graph g = FC::make_feature_curve_graph(loop);
  expect_consistent(loop, g);
  ASSERT_EQ(g.junctions.size(), 1u);
  EXPECT_EQ(g.junctions[0].kind, FC::Junction_kind::CLOSING_POINT);
  EXPECT_EQ(g.junctions[0].degree, 2u);
  ASSERT_EQ(g.junctions[0].curves.size(), 2u);
  expect_incidence(g.junctions[0].curves[0], 0, 0, Incidence::FRONT);
  expect_incidence(g.junctions[0].curves[1], 0, 4, Incidence::BACK);
  EXPECT_EQ(g.curve_ends[0][0], Junction_id(0));
  EXPECT_EQ(g.curve_ends[0][1], Junction_id(0));

  const Network tail = with_junctions({square, straight_polyline(Point_3(-2, -2, 0), origin, 1.0)}, {origin});
  const Graph h = FC::make_feature_curve_graph(tail);
  expect_consistent(tail, h);
  EXPECT_EQ(h.junctions[0].kind, FC::Junction_kind::CORNER);
  EXPECT_EQ(h.junctions[0].degree, 3u);
}

// Five curves meeting at the origin, three by their front and two by their
// back: a corner of degree 5, each curve listed once with its end.
TEST(FeatureCurveGraph, FiveCurvesMeetInACornerOfDegreeFive)
{
  const Network net = with_junctions(star(5), {origin});
  const Graph g = FC::make_feature_curve_graph(net);
  expect_consistent(net, g);

  ASSERT_EQ(g.junctions.size(), 1u);
  EXPECT_EQ(g.junctions[0].kind, FC::Junction_kind::CORNER);
  EXPECT_EQ(g.junctions[0].degree, 5u);
  ASSERT_EQ(g.junctions[0].curves.size(), 5u);
  for (std::size_t k = 0; k < 5; ++k) {
    const bool back = k % 2;
    expect_incidence(g.junctions[0].curves[k], k, back ? net.polylines[k].size() - 1 : 0,
                     back ? Incidence::BACK : Incidence::FRONT);
    EXPECT_EQ(g.curve_ends[k][back], Junction_id(0));
    EXPECT_EQ(g.curve_ends[k][!back], std::nullopt);
  }
}

// A curve that touches no junction has none at either end; the other curves'
// junction is unaffected.  With no junction at all, no curve has one.
TEST(FeatureCurveGraph, CurveAwayFromEveryJunctionHasNone)
{
  std::vector<Polyline> curves = star(3);
  curves.push_back(straight_polyline(Point_3(10, 0, 0), Point_3(10, 5, 0), 1.0));
  const Network net = with_junctions(curves, {origin});
  const Graph g = FC::make_feature_curve_graph(net);
  expect_consistent(net, g);
  EXPECT_EQ(g.junctions[0].degree, 3u);
  EXPECT_EQ(g.curve_ends[3][0], std::nullopt);
  EXPECT_EQ(g.curve_ends[3][1], std::nullopt);

  const Network lone = make_network({curves[3]});
  const Graph h = FC::make_feature_curve_graph(lone);
  EXPECT_TRUE(h.junctions.empty());
  ASSERT_EQ(h.curve_ends.size(), 1u);
  EXPECT_EQ(h.curve_ends[0][0], std::nullopt);
  EXPECT_EQ(h.curve_ends[0][1], std::nullopt);
}

// Matching is exact: an end one unit in the last place away from the
// junction is not at it.
TEST(FeatureCurveGraph, EndOneUlpAwayIsNotAtTheJunction)
{
  std::vector<Polyline> curves = star(4);
  curves[3].back() = Point_3(std::nextafter(0.0, 1.0), 0, 0);
  const Network net = with_junctions(curves, {origin});
  const Graph g = FC::make_feature_curve_graph(net);
  expect_consistent(net, g);
  EXPECT_EQ(g.junctions[0].degree, 3u);
  EXPECT_EQ(g.curve_ends[3][1], std::nullopt);
}

// The empty network has the empty graph; networks that are no graph are
// refused: a junction no curve meets, one with a lone end, one with two ends
// of two curves, one that curves only pass through, two junctions at one
// point, a curve of one vertex, a junction that is not a point.
TEST(FeatureCurveGraph, EmptyNetworkHasAnEmptyGraphAndBadNetworksAreRefused)
{
  const Graph empty = FC::make_feature_curve_graph(Network());
  EXPECT_TRUE(empty.junctions.empty());
  EXPECT_TRUE(empty.curve_ends.empty());

  const Polyline bar = straight_polyline(Point_3(-2, 0, 0), Point_3(2, 0, 0), 1.0);
  const Polyline upright = straight_polyline(Point_3(0, -2, 0), Point_3(0, 2, 0), 1.0);
  EXPECT_THROW(FC::make_feature_curve_graph(with_junctions({}, {origin})), FC::Invalid_input_error);
  EXPECT_THROW(FC::make_feature_curve_graph(with_junctions({bar}, {Point_3(5, 5, 5)})), FC::Invalid_input_error);
  EXPECT_THROW(FC::make_feature_curve_graph(with_junctions({bar}, {bar.back()})), FC::Invalid_input_error);
  EXPECT_THROW(FC::make_feature_curve_graph(with_junctions(star(2), {origin})), FC::Invalid_input_error);
  EXPECT_THROW(FC::make_feature_curve_graph(with_junctions({bar, upright}, {origin})), FC::Invalid_input_error);
  EXPECT_THROW(FC::make_feature_curve_graph(with_junctions(star(3), {origin, origin})), FC::Invalid_input_error);
  EXPECT_THROW(FC::make_feature_curve_graph(with_junctions({bar, Polyline{origin}}, {})), FC::Invalid_input_error);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(FC::make_feature_curve_graph(with_junctions(star(3), {origin, Point_3(nan, 0, 0)})),
               FC::Invalid_input_error);
}

// The cube of detect_feature_curves(): its graph is the cube's, 8 corners of
// degree 3 each within 2 s of a distinct corner of the cube, and 12 curves,
// each ending at two junctions that a cube edge joins (12 distinct edges).
TEST(FeatureCurveGraph, CubeHasEightCornersOfDegreeThreeJoinedByItsTwelveEdges)
{
  const Network net = FC::detect_feature_curves(sample_cube(60000, 1.0, 0.0, 42));
  const double s = net.statistics.parameters.average_spacing;
  const Graph g = FC::make_feature_curve_graph(net);
  expect_consistent(net, g);

  ASSERT_EQ(g.junctions.size(), 8u);
  const std::vector<Point_3> corners = cube_corners(1.0);
  std::vector<std::size_t> corner_of(8);
  std::set<std::size_t> corners_found;
  for (std::size_t j = 0; j < 8; ++j) {
    EXPECT_EQ(g.junctions[j].kind, FC::Junction_kind::CORNER) << "junction " << j;
    EXPECT_EQ(g.junctions[j].degree, 3u) << "junction " << j;
    std::size_t nearest = 0;
    for (std::size_t k = 1; k < 8; ++k)
      if (distance(net.junctions[j], corners[k]) < distance(net.junctions[j], corners[nearest])) nearest = k;
    EXPECT_LE(distance(net.junctions[j], corners[nearest]), 2 * s) << "junction " << j;
    corner_of[j] = nearest;
    corners_found.insert(nearest);
  }
  EXPECT_EQ(corners_found.size(), 8u);

  ASSERT_EQ(g.curve_ends.size(), 12u);
  std::set<std::pair<std::size_t, std::size_t>> edges;
  for (std::size_t c = 0; c < 12; ++c) {
    ASSERT_TRUE(g.curve_ends[c][0] && g.curve_ends[c][1]) << "curve " << c;
    const std::size_t a = corner_of[*g.curve_ends[c][0]], b = corner_of[*g.curve_ends[c][1]];
    EXPECT_NEAR(distance(corners[a], corners[b]), 2.0, 1e-12) << "curve " << c << " joins no edge";
    edges.insert(std::minmax(a, b));
  }
  EXPECT_EQ(edges.size(), 12u);
}

// The graph of noisy cubes and of fandisk (its T-junctions among them), where
// the curves stop short of some corners and free ends appear.
TEST(FeatureCurveGraph, DetectedNetworksUnderNoiseAndFandiskKeepTheInvariants)
{
  for (const double noise : {0.003, 0.006}) {
    SCOPED_TRACE(noise);
    expect_graph_of_detection(FC::detect_feature_curves(sample_cube(30000, 1.0, noise, 42)));
  }
  const std::string file = model_path("fandisk.off");
  FEATURE_CURVES_NEED_MODEL(file);
  std::vector<Point_3> points;
  ASSERT_TRUE(CGAL::IO::read_points(file, std::back_inserter(points)));
  const Network fandisk = FC::detect_feature_curves(points);
  EXPECT_GT(fandisk.statistics.t_junctions, 0u);
  EXPECT_GT(fandisk.junctions.size(), 0u);
  expect_graph_of_detection(fandisk);
}
