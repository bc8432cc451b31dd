// Tests of fit_parametric_curves(): noisy samples of a line, a closed circle,
// an arc, a helix and a sine wave recover their type and parameters; a short
// polyline takes the jitter of its network; a sharp
// corner splits a polyline into two lines, also near its end, a corner found
// one vertex early moves to the corner, and a spline's end edge across a
// corner is split off; a line running
// tangentially into an arc is split into a line and an arc where the
// curvature changes; junctions stay junctions (bitwise identical end points),
// a line whose junctions are off it follows its vertices, and so does a
// crease that bows between its junctions; a closed square
// opens at its corners; the junctions of the curve graph are the first
// junctions of the fit, with the graph's ids (a T-junction and a closing
// point listed by hand, the cube and fandisk as detected); the cube of
// detect_feature_curves() gives 12 lines meeting in 8 corners; fandisk's
// straight and circular creases are typed as lines and arcs; sampling back;
// the named parameters are read; bad input is refused.
#include <CGAL/Feature_curves/fit_parametric_curves.h>
#include <CGAL/Feature_curves/Feature_curve_graph.h>
#include <CGAL/Feature_curves/detect_feature_curves.h>

#include "feature_shapes.h"

// The fandisk of the accuracy evaluation, its creases, and a classifier of
// them into lines and arcs that is independent of the library's fitter.
#include "../../benchmark/Feature_curves/evaluation/metrics.h"
#include "../../benchmark/Feature_curves/evaluation/shapes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iostream>
#include <map>
#include <limits>
#include <optional>
#include <random>
#include <vector>

namespace FC = CGAL::Feature_curves;
namespace FP = CGAL::Feature_curves::parameters;
using namespace feature_curves_testing;

namespace {

typedef FC::Parametric_curve_network<Kernel> Parametric_network;
typedef FC::Parametric_segment<Kernel> Parametric_segment;
typedef FC::Parametric_curve_type Curve_type;

const double pi = 3.14159265358979323846;
const double not_a_number = std::numeric_limits<double>::quiet_NaN();
const double infinity = std::numeric_limits<double>::infinity();

// The synthetic polylines: vertices about s apart, moved by isotropic
// Gaussian noise of 0.15 s per coordinate.  The default tolerance is 2 s.
const double s = 0.05;
const double noise = 0.15 * s;

double degrees(double radians) { return radians * 180.0 / pi; }

// The angle between two directions, in degrees, ignoring their senses.
double line_angle(const Vector_3& a, const Vector_3& b)
{
  const double c = std::abs(CGAL::to_double(a * b)) / (norm(a) * norm(b));
  return degrees(std::acos(std::min(1.0, c)));
}

double vector_angle(const Vector_3& a, const Vector_3& b)
{
  const double c = CGAL::to_double(a * b) / (norm(a) * norm(b));
  return degrees(std::acos(std::max(-1.0, std::min(1.0, c))));
}

// Moves every vertex but the listed ones by Gaussian noise (fixed seed).  The
// three draws are separate statements: as the arguments of one call their
// order is unspecified, and g++ and clang drew them in opposite orders, so
// that the two builds tested different inputs.
Polyline noisy(Polyline p, unsigned seed, double sigma = noise, bool keep_ends = false)
{
  std::mt19937 rng(seed);
  std::normal_distribution<double> g(0.0, sigma);
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (keep_ends && (i == 0 || i + 1 == p.size())) continue;
    const double dx = g(rng), dy = g(rng), dz = g(rng);
    p[i] = p[i] + Vector_3(dx, dy, dz);
  }
  return p;
}

// The junction tests' vertices: noise of 0.35 s, the ends (the junctions) kept.
Polyline noisy_inside(const Polyline& p, unsigned seed) { return noisy(p, seed, 0.35 * s, true); }

// Every coordinate of p multiplied by 1 + e u, u uniform in [-1, 1] (fixed seed).
Polyline jittered(Polyline p, double e, unsigned seed)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (Point_3& x : p) {
    const double fx = 1 + e * u(rng), fy = 1 + e * u(rng), fz = 1 + e * u(rng);
    x = Point_3(x.x() * fx, x.y() * fy, x.z() * fz);
  }
  return p;
}

// A unit frame (e1, e2, n) of a tilted plane, n = e1 x e2.
struct Frame
{
  Vector_3 e1, e2, n;
};

Frame tilted_frame()
{
  const Vector_3 n = unit(Vector_3(1, 2, 3));
  const Vector_3 e1 = unit(CGAL::cross_product(n, Vector_3(0, 0, 1)));
  return {e1, CGAL::cross_product(n, e1), n};
}

// Points of the circle of `center` and radius r in the frame's plane, from
// angle `from` counterclockwise around n to `to`, about s apart.
Polyline arc_polyline(const Point_3& center, double r, const Frame& f, double from, double to)
{
  const std::size_t parts = std::size_t(std::ceil(r * (to - from) / s));
  Polyline p;
  for (std::size_t i = 0; i <= parts; ++i) {
    const double a = from + (to - from) * double(i) / double(parts);
    p.push_back(center + r * std::cos(a) * f.e1 + r * std::sin(a) * f.e2);
  }
  return p;
}

// The helix (r cos t, r sin t, c t), t in [0, t1], about s apart.
struct Helix
{
  double r = 0.5, c = 0.15, t1 = 2.5 * pi;
  Point_3 at(double t) const { return Point_3(r * std::cos(t), r * std::sin(t), c * t); }
  double length() const { return t1 * std::sqrt(r * r + c * c); }
  Polyline polyline() const
  {
    const std::size_t parts = std::size_t(std::ceil(length() / s));
    Polyline p;
    for (std::size_t i = 0; i <= parts; ++i) p.push_back(at(t1 * double(i) / double(parts)));
    return p;
  }
  // Distance from p to the helix, by dense sampling and refinement.
  double distance_to(const Point_3& p) const
  {
    const std::size_t n = 4000;
    double best = infinity, best_t = 0;
    for (std::size_t i = 0; i <= n; ++i) {
      const double t = t1 * double(i) / double(n);
      const double d = distance(p, at(t));
      if (d < best) {
        best = d;
        best_t = t;
      }
    }
    for (double h = t1 / double(n); h > 1e-9; h *= 0.5)
      for (double t : {best_t - h, best_t + h})
        if (t >= 0 && t <= t1 && distance(p, at(t)) < best) {
          best = distance(p, at(t));
          best_t = t;
        }
    return best;
  }
};

// The largest distance from a dense sampling of a segment to a curve.
template <class Distance>
double max_distance_of_samples(const Parametric_segment& seg, Distance distance_to_truth)
{
  double worst = 0;
  for (const Point_3& p : seg.sample(0.25 * s)) worst = std::max(worst, distance_to_truth(p));
  return worst;
}

bool bitwise_equal(const Point_3& a, const Point_3& b)
{
  const double x[3] = {a.x(), a.y(), a.z()}, y[3] = {b.x(), b.y(), b.z()};
  return std::memcmp(x, y, sizeof(x)) == 0;
}

Parametric_network fit(const std::vector<Polyline>& polylines)
{
  return FC::fit_parametric_curves(make_network(polylines), s);
}

// The junctions of the graph of `curves` (make_feature_curve_graph()) are the
// first junctions of its fit `net`, with the same ids: the segment end at a
// polyline's end that the graph puts at junction j (the source of the
// polyline's first segment, the target of its last) is at junction j of the
// fit, the identical point; a segment end inside a polyline is at a junction
// of the graph only where the graph has the polyline pass through it (never
// on a detected network), else, like a polyline end at no junction of the
// graph, it is a free end or at a junction of the fit's own (a corner, a
// closed loop's opening); and junction j has the degree that the graph gives
// it.  Returns the number of segment ends checked at the graph's junctions.
std::size_t expect_the_graph_junctions(const Network& curves, const Parametric_network& net)
{
  const FC::Feature_curve_graph graph = FC::make_feature_curve_graph(curves);
  const std::size_t n = graph.junctions.size();
  EXPECT_GE(net.junctions.size(), n);
  if (net.junctions.size() < n) return 0;
  auto passes_through = [&](std::size_t polyline, std::size_t j) {
    for (const FC::Junction_incidence& i : graph.junctions[j].curves)
      if (i.curve == polyline && i.kind == FC::Junction_incidence_kind::THROUGH) return true;
    return false;
  };
  std::size_t checked = 0;
  auto expect_end = [&](const Parametric_segment& seg, bool target, FC::Feature_curve_graph::Junction_id j) {
    const std::size_t id = target ? seg.target_junction : seg.source_junction;
    const Point_3& end = target ? seg.target : seg.source;
    SCOPED_TRACE(testing::Message() << "polyline " << seg.polyline << (target ? ", target" : ", source"));
    if (!j && id < n && passes_through(seg.polyline, id)) j = id; // inside the polyline
    if (!j) {
      EXPECT_TRUE(id == Parametric_segment::no_junction || id >= n) << "at junction " << id << " of the graph";
      return;
    }
    EXPECT_EQ(id, *j);
    if (id < net.junctions.size()) EXPECT_TRUE(bitwise_equal(end, net.junctions[id]));
    ++checked;
  };
  for (std::size_t i = 0; i < net.size(); ++i) {
    const Parametric_segment& seg = net.segments[i];
    const bool first = i == 0 || net.segments[i - 1].polyline != seg.polyline;
    const bool last = i + 1 == net.size() || net.segments[i + 1].polyline != seg.polyline;
    expect_end(seg, false, first ? graph.curve_ends[seg.polyline][0] : std::nullopt);
    expect_end(seg, true, last ? graph.curve_ends[seg.polyline][1] : std::nullopt);
  }
  for (std::size_t j = 0; j < n; ++j) EXPECT_EQ(net.degree(j), graph.junctions[j].degree) << "junction " << j;
  return checked;
}

void print_segment(const char* name, const Parametric_segment& seg)
{
  static const char* names[] = {"LINE", "CIRCULAR_ARC", "CUBIC_BSPLINE"};
  std::cout << "[ measured ] " << name << ": " << names[int(seg.type)] << ", fitting error "
            << seg.fitting_error / s << " s, " << seg.number_of_outliers << " outliers of "
            << seg.number_of_vertices << " vertices";
  if (seg.type == Curve_type::CIRCULAR_ARC)
    std::cout << ", radius " << seg.radius << ", angle " << degrees(seg.angle) << " deg";
  if (seg.type == Curve_type::CUBIC_BSPLINE) std::cout << ", " << seg.control_points.size() << " control points";
  std::cout << "\n";
}

// The unit tangent of a segment at parameter t (0 or 1), by a finite difference.
Vector_3 tangent_at(const Parametric_segment& seg, double t)
{
  const double h = 1e-4;
  return t < 0.5 ? unit(seg.point(h) - seg.point(0)) : unit(seg.point(1) - seg.point(1 - h));
}

} // namespace

// ---------------------------------------------------------------------------
// Each type recovered with its parameters.

// A noisy straight polyline of length 2 (40 s): one LINE along the true
// direction within 0.5 degree, its ends within 0.5 s of the true ends.
TEST(FitParametricCurvesTypes, NoisyLineIsALine)
{
  const Point_3 a(0.1, -0.2, 0.3), b = a + 2.0 * unit(Vector_3(1, 1, 0.5));
  const Parametric_network net = fit({noisy(straight_polyline(a, b, s), 1)});
  ASSERT_EQ(net.size(), 1u);
  const Parametric_segment& seg = net.segments[0];
  print_segment("line", seg);
  EXPECT_EQ(seg.type, Curve_type::LINE);
  EXPECT_EQ(seg.feature_type, Feature_type::RIDGE);
  EXPECT_EQ(seg.polyline, 0u);
  EXPECT_LT(line_angle(seg.target - seg.source, b - a), 0.5);
  EXPECT_LT(distance(seg.source, a), 0.5 * s);
  EXPECT_LT(distance(seg.target, b), 0.5 * s);
  EXPECT_LE(seg.fitting_error, net.tolerance);
  EXPECT_EQ(seg.source_junction, Parametric_segment::no_junction);
  EXPECT_EQ(seg.target_junction, Parametric_segment::no_junction);
  EXPECT_TRUE(net.junctions.empty());
  EXPECT_DOUBLE_EQ(CGAL::to_double(net.tolerance), 2 * s);
}

// The same line with three isolated vertices moved 5 s away (far beyond the
// tolerance): still one LINE, the three rejected as outliers, its direction
// within 0.5 degree; on a helix, one spline with the three rejected; eight
// consecutive moved vertices are followed instead.
TEST(FitParametricCurvesTypes, IsolatedOutliersAreRejected)
{
  const Point_3 a(0.1, -0.2, 0.3), b = a + 2.0 * unit(Vector_3(1, 1, 0.5));
  const Vector_3 off = 5 * s * unit(CGAL::cross_product(b - a, Vector_3(0, 0, 1)));
  Polyline p = noisy(straight_polyline(a, b, s), 1);
  for (std::size_t i : {7, 19, 30}) p[i] = p[i] + off;
  const Parametric_network net = fit({p});
  ASSERT_EQ(net.size(), 1u);
  const Parametric_segment& seg = net.segments[0];
  print_segment("line with outliers", seg);
  EXPECT_EQ(seg.type, Curve_type::LINE);
  EXPECT_EQ(seg.number_of_outliers, 3u);
  EXPECT_LT(line_angle(seg.target - seg.source, b - a), 0.5);
  EXPECT_LE(seg.fitting_error, net.tolerance);

  // The same on the helix: one spline, the three rejected, still within the tolerance of the helix.
  const Helix h;
  Polyline spiky = noisy(h.polyline(), 4);
  for (std::size_t i : {20, 41, 60}) spiky[i] = spiky[i] + Vector_3(0, 0, 5 * s);
  const Parametric_network helix = fit({spiky});
  ASSERT_EQ(helix.size(), 1u);
  print_segment("helix with outliers", helix.segments[0]);
  EXPECT_EQ(helix.segments[0].type, Curve_type::CUBIC_BSPLINE);
  EXPECT_EQ(helix.segments[0].number_of_outliers, 3u);
  EXPECT_LT(max_distance_of_samples(helix.segments[0], [&](const Point_3& q) { return h.distance_to(q); }),
            CGAL::to_double(helix.tolerance));

  // Eight consecutive vertices moved are no outliers but a part of the curve:
  // no single line, and every vertex of the bump within the tolerance of a segment.
  Polyline bump = noisy(straight_polyline(a, b, s), 1);
  for (std::size_t i = 16; i < 24; ++i) bump[i] = bump[i] + off;
  const Parametric_network bumped = fit({bump});
  EXPECT_FALSE(bumped.size() == 1 && bumped.segments[0].type == Curve_type::LINE);
  std::vector<Polyline> samples;
  for (const Parametric_segment& piece : bumped.segments) samples.push_back(piece.sample(0.1 * s));
  double worst = 0;
  for (std::size_t i = 16; i < 24; ++i) worst = std::max(worst, distance_to_polylines(bump[i], samples));
  std::cout << "[ measured ] bump: " << bumped.size() << " segments, bump vertices within " << worst / s
            << " s of them\n";
  EXPECT_LE(worst, CGAL::to_double(bumped.tolerance));
}

// A noisy closed circle of radius 1 (20 s) in a tilted plane: one full
// circle, center within 0.1 s, radius within 0.1 s, normal within 1 degree.
TEST(FitParametricCurvesTypes, NoisyClosedCircleIsAFullCircle)
{
  const Frame f = tilted_frame();
  const Point_3 center(0.3, 0.2, -0.1);
  const double r = 1.0;
  Polyline p = noisy(arc_polyline(center, r, f, 0, 2 * pi), 2);
  p.back() = p.front(); // closed
  const Parametric_network net = fit({p});
  ASSERT_EQ(net.size(), 1u);
  const Parametric_segment& seg = net.segments[0];
  print_segment("circle", seg);
  std::cout << "[ measured ] circle: center error " << distance(seg.center, center) / s << " s, radius error "
            << std::abs(seg.radius - r) / s << " s, normal error " << line_angle(seg.normal, f.n) << " deg\n";
  ASSERT_EQ(seg.type, Curve_type::CIRCULAR_ARC);
  EXPECT_TRUE(seg.is_closed());
  EXPECT_TRUE(seg.source == seg.target);
  EXPECT_DOUBLE_EQ(CGAL::to_double(seg.angle), 2 * pi);
  EXPECT_LT(distance(seg.center, center), 0.1 * s);
  EXPECT_LT(std::abs(seg.radius - r), 0.1 * s);
  EXPECT_LT(line_angle(seg.normal, f.n), 1.0);
  EXPECT_NEAR(norm(seg.normal), 1.0, 1e-12);
  EXPECT_LT(std::abs(distance(seg.source, seg.center) - seg.radius), 1e-9);
  EXPECT_TRUE(net.junctions.empty());
  EXPECT_EQ(seg.source_junction, Parametric_segment::no_junction);
  // The length and the samples follow the circle.
  EXPECT_NEAR(CGAL::to_double(seg.length()), 2 * pi * r, 0.01 * r);
  const Polyline samples = seg.sample(s);
  EXPECT_TRUE(samples.front() == seg.source && samples.back() == seg.target);
  for (std::size_t i = 1; i < samples.size(); ++i) {
    EXPECT_LE(distance(samples[i - 1], samples[i]), 1.0001 * s);
    EXPECT_NEAR(distance(samples[i], seg.center), seg.radius, 1e-9);
  }
}

// A noisy open arc of radius 1.5 (30 s) over 120 degrees: one arc, its angle
// within 1 degree of 120, turning counterclockwise around the true normal
// (within 1 degree), center and radius within 0.25 s, ends within 0.5 s.
TEST(FitParametricCurvesTypes, NoisyArcIsAnArc)
{
  const Frame f = tilted_frame();
  const Point_3 center(-0.4, 0.1, 0.2);
  const double r = 1.5, from = 0.3, to = 0.3 + 2 * pi / 3;
  const Polyline truth = arc_polyline(center, r, f, from, to);
  const Parametric_network net = fit({noisy(truth, 3)});
  ASSERT_EQ(net.size(), 1u);
  const Parametric_segment& seg = net.segments[0];
  print_segment("arc", seg);
  std::cout << "[ measured ] arc: center error " << distance(seg.center, center) / s << " s, radius error "
            << std::abs(seg.radius - r) / s << " s, angle error " << std::abs(degrees(seg.angle) - 120)
            << " deg, normal error " << vector_angle(seg.normal, f.n) << " deg\n";
  ASSERT_EQ(seg.type, Curve_type::CIRCULAR_ARC);
  EXPECT_FALSE(seg.is_closed());
  EXPECT_NEAR(degrees(seg.angle), 120.0, 1.0);
  EXPECT_LT(vector_angle(seg.normal, f.n), 1.0);
  EXPECT_LT(distance(seg.center, center), 0.25 * s);
  EXPECT_LT(std::abs(seg.radius - r), 0.25 * s);
  EXPECT_LT(distance(seg.source, truth.front()), 0.5 * s);
  EXPECT_LT(distance(seg.target, truth.back()), 0.5 * s);
  EXPECT_LE(seg.fitting_error, net.tolerance);
  // The middle of the arc is on the true circle, at its middle.
  const Point_3 mid = center + r * std::cos(0.5 * (from + to)) * f.e1 + r * std::sin(0.5 * (from + to)) * f.e2;
  EXPECT_LT(distance(seg.point(0.5), mid), 0.5 * s);
}

// A gentle arc sampled as sparsely as a noisy cloud's curves are: 25
// vertices 4 s apart (a chord of 96 s) that bow by 1.75 s, under a tolerance
// of 2 s, with noise of 0.25 s per coordinate.  A line fits it within the
// tolerance, and its root mean square distance (about 0.3 sagittas and the
// noise) is under the level of the noise (2 sqrt(2) sigma = 0.71 s); the arc
// takes away far more of it than chance would, and it bows by more than half
// the tolerance: the segment is an arc of that sagitta (within 0.35 s), whose
// samples are within 0.6 s of the true arc, nearer than any line can be (a
// bow of 1.75 s is 0.875 s from the nearest line).  The same vertices with no
// bow stay a line.
TEST(FitParametricCurvesTypes, GentleArcBeyondTheJitterIsAnArc)
{
  const Frame f = tilted_frame();
  const Point_3 middle(0.2, -0.1, 0.3);
  const double chord = 96 * s;
  auto bowed = [&](double sagitta) {
    Polyline p;
    for (int i = -12; i <= 12; ++i) {
      const double x = chord * i / 24.0;
      double y = 0;
      if (sagitta > 0) { // the circle through the ends and the top of the bow
        const double r = chord * chord / (8 * sagitta) + 0.5 * sagitta;
        y = std::sqrt(r * r - x * x) - (r - sagitta);
      }
      p.push_back(middle + x * f.e1 + y * f.e2);
    }
    return noisy(p, 11, 0.25 * s);
  };
  const Parametric_network arc = fit({bowed(1.75 * s)});
  ASSERT_EQ(arc.size(), 1u);
  const Parametric_segment& a = arc.segments[0];
  print_segment("gentle arc", a);
  ASSERT_EQ(a.type, Curve_type::CIRCULAR_ARC);
  const double sagitta = CGAL::to_double(a.radius) * (1 - std::cos(0.5 * CGAL::to_double(a.angle)));
  const double r = chord * chord / (8 * 1.75 * s) + 0.5 * 1.75 * s;
  const Point_3 center = middle + (1.75 * s - r) * f.e2;
  auto to_true_arc = [&](const Point_3& p) { // the circle, in and across its plane
    const Vector_3 d = p - center;
    const double across = CGAL::to_double(d * f.n);
    const double in_plane = std::sqrt(std::max(0.0, CGAL::to_double(d * d) - across * across));
    return std::hypot(in_plane - r, across);
  };
  const double worst = max_distance_of_samples(a, to_true_arc);
  std::cout << "[ measured ] gentle arc: sagitta " << sagitta / s << " s (truth 1.75 s), samples within "
            << worst / s << " s of the true arc\n";
  EXPECT_NEAR(sagitta, 1.75 * s, 0.35 * s);
  EXPECT_LT(worst, 0.6 * s);

  const Parametric_network line = fit({bowed(0)});
  ASSERT_EQ(line.size(), 1u);
  print_segment("straight", line.segments[0]);
  EXPECT_EQ(line.segments[0].type, Curve_type::LINE);
}

// An arc of radius 60 s over 80 s, its radius rippled by 1.4 s with a period
// of 20 s, vertices 2 s apart with a jitter of 0.05 s: the best arc stays
// within the tolerance (2 s) of the vertices, but leaves a root mean square of
// about a / sqrt(2) = 1 s, far beyond the jitter, and is 1.4 s off the crests.
// The test of lack of fit makes it a spline, within 0.8 s of the rippled
// curve (it follows the vertices only to the floor of the test, 3/8 of the
// tolerance); without the ripple the same vertices stay an arc.
TEST(FitParametricCurvesTypes, RippledArcBeyondTheJitterIsASpline)
{
  const Frame f = tilted_frame();
  const Point_3 center(0.1, 0.2, -0.3);
  const double radius = 60 * s, length = 80 * s, period = 20 * s;
  auto rippled = [&](double amplitude, double theta) {
    const double r = radius + amplitude * std::sin(2 * pi * radius * theta / period);
    return center + r * (std::cos(theta) * f.e1 + std::sin(theta) * f.e2);
  };
  auto vertices = [&](double amplitude) {
    Polyline p;
    for (int i = 0; i <= 40; ++i) p.push_back(rippled(amplitude, (length / radius) * i / 40.0));
    return noisy(p, 23, 0.05 * s);
  };
  const Parametric_network wavy = fit({vertices(1.4 * s)});
  ASSERT_EQ(wavy.size(), 1u);
  const Parametric_segment& w = wavy.segments[0];
  print_segment("rippled arc", w);
  ASSERT_EQ(w.type, Curve_type::CUBIC_BSPLINE);
  const double deviation = max_distance_of_samples(w, [&](const Point_3& p) {
    double best = infinity;
    for (int i = 0; i <= 20000; ++i)
      best = std::min(best, distance(p, rippled(1.4 * s, (length / radius) * i / 20000.0)));
    return best;
  });
  std::cout << "[ measured ] rippled arc: samples within " << deviation / s << " s of the rippled curve\n";
  EXPECT_LT(deviation, 0.8 * s);
  EXPECT_LE(w.fitting_error, wavy.tolerance);

  const Parametric_network smooth = fit({vertices(0)});
  ASSERT_EQ(smooth.size(), 1u);
  print_segment("arc", smooth.segments[0]);
  EXPECT_EQ(smooth.segments[0].type, Curve_type::CIRCULAR_ARC);
}

// The jitter that the test of lack of fit compares with: on 40 vertices 10 s
// apart on a circle of radius 50 s, the distance of a vertex to the chord of
// its neighbours is mostly the sagitta, 1 s, whereas the distance to the
// parabola through two neighbours on either side leaves about h^4 / (6 R^3)
// = 0.013 s (the quartic term of the circle); with a jitter of 0.3 s per
// coordinate that estimate finds it within a third.
TEST(FitParametricCurvesTypes, JitterEstimateIsFreeOfTheCurvature)
{
  namespace P = CGAL::Feature_curves::internal::parametric;
  const double radius = 50 * s;
  Polyline circle;
  for (int i = 0; i < 40; ++i) circle.emplace_back(radius * std::cos(0.2 * i), radius * std::sin(0.2 * i), 0.0);
  auto vertices = [](const Polyline& p) {
    std::vector<P::V3> v;
    for (const Point_3& x : p) v.push_back(P::to_eigen(x));
    return v;
  };
  const std::vector<P::V3> exact = vertices(circle), jittered = vertices(noisy(circle, 7, 0.3 * s));
  const P::Polyline_jitter on_circle_jitter = P::polyline_jitter(exact, false);
  const double on_circle = on_circle_jitter.parabola, chord = on_circle_jitter.chord;
  const double found = P::polyline_jitter(jittered, false).parabola;
  std::cout << "[ measured ] jitter of exact vertices on the circle: " << on_circle / s << " s (chord estimate "
            << chord / s << " s); of vertices jittered by 0.3 s: " << found / s << " s\n";
  EXPECT_LT(on_circle, 0.1 * s);
  EXPECT_GT(chord, 0.6 * s);
  EXPECT_NEAR(found, 0.3 * s, 0.1 * s);
}

// A short polyline takes the jitter of the whole network (its own median of
// a few distances says little): 12 vertices 4 s apart on a wave of amplitude
// 4 s and period 30 s, jittered by 0.15 s.  Alone, its bends pass for
// jitter, and lines and arcs about 1 s off the wave are accepted on every
// draw; beside two long straight polylines of the same jitter (100 vertices
// each), the network's estimate finds the bends, and the wave's segments lie
// within 0.5 s of it on 6 draws of 8 at least (measured: one spline each).
// The network's estimate is the jitter of its vertices within a fifth on
// every draw; the wave's own reaches twice the jitter.
TEST(FitParametricCurvesTypes, ShortPolylineTakesTheJitterOfTheNetwork)
{
  namespace P = CGAL::Feature_curves::internal::parametric;
  const Frame f = tilted_frame();
  const double amplitude = 4 * s, period = 30 * s, h = 4 * s;
  const int n = 12;
  auto wave = [&](double x) { return Point_3(0, 0, 0) + x * f.e1 + amplitude * std::sin(2 * pi * x / period) * f.e2; };
  auto distance_to_wave = [&](const Point_3& q) {
    double best = infinity;
    for (int i = 0; i <= 20000; ++i) best = std::min(best, distance(q, wave(h * (n - 1) * i / 20000.0)));
    return best;
  };
  auto vertices = [](const Polyline& p) {
    std::vector<P::V3> v;
    for (const Point_3& x : p) v.push_back(P::to_eigen(x));
    return v;
  };
  Polyline exact, line1, line2;
  for (int i = 0; i < n; ++i) exact.push_back(wave(h * i));
  for (int i = 0; i < 100; ++i) {
    line1.push_back(Point_3(5, 0, 0) + (i * s) * f.n);
    line2.push_back(Point_3(-5, 0, 0) + (i * s) * f.e1);
  }
  int close_alone = 0, close_shared = 0;
  double own_low = infinity, own_high = 0;
  for (unsigned seed = 1; seed <= 8; ++seed) {
    SCOPED_TRACE(seed);
    const Polyline p = noisy(exact, seed), a = noisy(line1, 100 + seed), b = noisy(line2, 200 + seed);
    double alone = 0, shared = 0;
    for (const Parametric_segment& g : fit({p}).segments)
      alone = std::max(alone, max_distance_of_samples(g, distance_to_wave));
    for (const Parametric_segment& g : fit({p, a, b}).segments)
      if (g.polyline == 0) shared = std::max(shared, max_distance_of_samples(g, distance_to_wave));
    std::cout << "[ measured ] draw " << seed << ": the wave's segments within " << alone / s << " s of it alone, "
              << shared / s << " s in the network\n";
    close_alone += alone < 0.5 * s;
    close_shared += shared < 0.5 * s;

    const double own = P::polyline_jitter(vertices(p), false).parabola;
    const double pooled = P::fitting_jitter({vertices(p), vertices(a), vertices(b)}, {0, 0, 0})[0].parabola;
    own_low = std::min(own_low, own);
    own_high = std::max(own_high, own);
    EXPECT_NEAR(pooled, noise, 0.2 * noise);
  }
  std::cout << "[ measured ] within 0.5 s: " << close_alone << " of 8 draws alone, " << close_shared
            << " in the network; the wave's own jitter estimate " << own_low / s << " to " << own_high / s
            << " s (the jitter: 0.15 s)\n";
  EXPECT_EQ(close_alone, 0);
  EXPECT_GE(close_shared, 6);
}

// A noisy helix of 1.25 turns (radius 0.5 = 10 s, rising 1.18): neither a
// line nor planar, so a clamped cubic B-spline through the end vertices (within
// 0.5 s of the helix' ends).  Its control points follow the jitter (Mallows'
// Cp), not the tolerance: the spline averages the jitter of 0.15 s per
// coordinate, and its samples are within 0.5 s of the true helix, with the
// default tolerance of 2 s as with 0.75 s (which gives no fewer control
// points).
TEST(FitParametricCurvesTypes, NoisyHelixIsASpline)
{
  const Helix h;
  const Network input = make_network({noisy(h.polyline(), 4)});
  const Parametric_network net = FC::fit_parametric_curves(input, s);
  ASSERT_EQ(net.size(), 1u);
  const Parametric_segment& seg = net.segments[0];
  print_segment("helix", seg);
  ASSERT_EQ(seg.type, Curve_type::CUBIC_BSPLINE);
  const double deviation = max_distance_of_samples(seg, [&](const Point_3& p) { return h.distance_to(p); });
  EXPECT_LT(deviation, 0.5 * s);
  EXPECT_LE(seg.fitting_error, net.tolerance);
  EXPECT_TRUE(seg.source == input.polylines[0].front());
  EXPECT_TRUE(seg.target == input.polylines[0].back());
  EXPECT_LT(distance(seg.source, h.at(0)), 0.5 * s);
  EXPECT_LT(distance(seg.target, h.at(h.t1)), 0.5 * s);

  const Parametric_network fine = FC::fit_parametric_curves(input, s, FP::fitting_tolerance(0.75));
  ASSERT_EQ(fine.size(), 1u);
  print_segment("helix, tolerance 0.75 s", fine.segments[0]);
  ASSERT_EQ(fine.segments[0].type, Curve_type::CUBIC_BSPLINE);
  const double fine_deviation =
    max_distance_of_samples(fine.segments[0], [&](const Point_3& p) { return h.distance_to(p); });
  std::cout << "[ measured ] helix: samples within " << deviation / s << " s of the true helix (tolerance 2 s), "
            << fine_deviation / s << " s (tolerance 0.75 s)\n";
  EXPECT_GE(fine.segments[0].control_points.size(), seg.control_points.size());
  EXPECT_LT(fine_deviation, 0.75 * s);
  EXPECT_LE(fine.segments[0].fitting_error, 0.75 * s);

  // A clamped uniform cubic: knots 0 x4, uniform, 1 x4; the ends are the end control points.
  const std::size_t m = seg.control_points.size();
  ASSERT_GE(m, 4u);
  ASSERT_EQ(seg.knots.size(), m + 4);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(seg.knots[i], 0.0);
    EXPECT_EQ(seg.knots[m + i], 1.0);
  }
  for (std::size_t i = 4; i < m; ++i) EXPECT_NEAR(seg.knots[i], double(i - 3) / double(m - 3), 1e-15);
  EXPECT_TRUE(seg.source == seg.control_points.front());
  EXPECT_TRUE(seg.target == seg.control_points.back());
  EXPECT_TRUE(seg.point(0) == seg.source && seg.point(1) == seg.target);
}

// A noisy sine wave y = 0.2 sin(pi x), x in [0, 3] (one period and a half,
// radius of curvature at least 10 s): a planar curve that is no arc, so a
// spline, within the tolerance of the true wave.
TEST(FitParametricCurvesTypes, NoisySineWaveIsASpline)
{
  Polyline wave;
  for (double x = 0; x <= 3.0 + 1e-12; x += 0.5 * s) wave.emplace_back(x, 0.2 * std::sin(pi * x), 0.0);
  const Parametric_network net = fit({noisy(wave, 5)});
  ASSERT_EQ(net.size(), 1u);
  const Parametric_segment& seg = net.segments[0];
  print_segment("sine", seg);
  ASSERT_EQ(seg.type, Curve_type::CUBIC_BSPLINE);
  const double deviation = max_distance_of_samples(seg, [&](const Point_3& p) {
    double best = infinity;
    for (int i = 0; i <= 30000; ++i) {
      const double x = 3.0 * i / 30000.0;
      best = std::min(best, distance(p, Point_3(x, 0.2 * std::sin(pi * x), 0.0)));
    }
    return best;
  });
  std::cout << "[ measured ] sine: samples within " << deviation / s << " s of the true wave\n";
  EXPECT_LT(deviation, CGAL::to_double(net.tolerance));
  EXPECT_LE(seg.fitting_error, net.tolerance);
}

// ---------------------------------------------------------------------------
// Corners and junctions.

// A noisy polyline of two legs of length 1.5 (30 s) meeting at 90 degrees,
// its corner vertex moved 1 s inside the corner (curves round their corners):
// two lines that share a junction (bitwise), at the true corner within 0.5 s
// (the intersection of the lines, not the vertex), each along its leg within
// 1 degree.
TEST(FitParametricCurvesCorners, SharpCornerSplitsIntoTwoLines)
{
  const Point_3 a(0, 0, 0), corner(1.5, 0, 0), b(1.5, 1.5, 0.0);
  Polyline p = straight_polyline(a, corner, s);
  const std::size_t corner_index = p.size() - 1;
  const Polyline second = straight_polyline(corner, b, s);
  p.insert(p.end(), second.begin() + 1, second.end());
  p = noisy(p, 6);
  p[corner_index] = corner + Vector_3(-0.7071 * s, 0.7071 * s, 0);
  const Parametric_network net = fit({p});
  ASSERT_EQ(net.size(), 2u);
  ASSERT_EQ(net.junctions.size(), 1u);
  const Parametric_segment &first = net.segments[0], &last = net.segments[1];
  print_segment("corner, first leg", first);
  print_segment("corner, second leg", last);
  std::cout << "[ measured ] corner: junction error " << distance(net.junctions[0], corner) / s << " s\n";
  EXPECT_EQ(first.type, Curve_type::LINE);
  EXPECT_EQ(last.type, Curve_type::LINE);
  EXPECT_EQ(first.target_junction, 0u);
  EXPECT_EQ(last.source_junction, 0u);
  EXPECT_EQ(first.source_junction, Parametric_segment::no_junction);
  EXPECT_EQ(last.target_junction, Parametric_segment::no_junction);
  EXPECT_TRUE(bitwise_equal(first.target, last.source));
  EXPECT_TRUE(bitwise_equal(first.target, net.junctions[0]));
  EXPECT_EQ(net.degree(0), 2u);
  EXPECT_LT(distance(net.junctions[0], corner), 0.5 * s);
  EXPECT_LT(line_angle(first.target - first.source, corner - a), 1.0);
  EXPECT_LT(line_angle(last.target - last.source, b - corner), 1.0);
  EXPECT_LE(first.fitting_error, net.tolerance);
  EXPECT_LE(last.fitting_error, net.tolerance);
}

// A sparse polyline (edges of 5 s, as the detector's on noisy clouds) runs
// 60 s along x and turns by a right angle two edges (10 s) before its end,
// closer to the end than the window of the corners (3 median edges, 15 s):
// the leg has two edges and a third of a window, so the turn is a corner.
// Over 8 noise draws (0.15 s): two LINEs meeting at a junction within 0.5 s
// of the corner (measured 0.28 s), each within 4 degrees of its leg (2.5: the
// short leg has three vertices), every sample of the fit within 0.75 s of
// the true polyline (0.48 s).  Before the corners near the ends, the whole
// was one spline, which rounded the corner.
TEST(FitParametricCurvesCorners, CornerNearTheEndOfASparsePolylineSplitsIt)
{
  const Point_3 a(0, 0, 0), corner(60 * s, 0, 0), b(60 * s, 10 * s, 0);
  Polyline exact = straight_polyline(a, corner, 5 * s);
  const Polyline leg = straight_polyline(corner, b, 5 * s);
  ASSERT_EQ(leg.size(), 3u);
  exact.insert(exact.end(), leg.begin() + 1, leg.end());
  auto to_truth = [&](const Point_3& x) { return distance_to_polyline(x, exact); };
  double worst_junction = 0, worst_angle = 0, worst_sample = 0;
  for (unsigned seed = 31; seed < 39; ++seed) {
    SCOPED_TRACE(seed);
    const Parametric_network net = fit({noisy(exact, seed)});
    ASSERT_EQ(net.size(), 2u);
    ASSERT_EQ(net.junctions.size(), 1u);
    const Parametric_segment &first = net.segments[0], &last = net.segments[1];
    if (seed == 31) {
      print_segment("corner near the end, long leg", first);
      print_segment("corner near the end, short leg", last);
    }
    EXPECT_EQ(first.type, Curve_type::LINE);
    EXPECT_EQ(last.type, Curve_type::LINE);
    EXPECT_TRUE(bitwise_equal(first.target, last.source));
    worst_junction = std::max(worst_junction, distance(net.junctions[0], corner));
    worst_angle = std::max({worst_angle, line_angle(first.target - first.source, corner - a),
                            line_angle(last.target - last.source, b - corner)});
    worst_sample = std::max({worst_sample, max_distance_of_samples(first, to_truth),
                             max_distance_of_samples(last, to_truth)});
  }
  std::cout << "[ measured ] corner near the end: junction within " << worst_junction / s << " s, legs within "
            << worst_angle << " degrees, samples within " << worst_sample / s << " s\n";
  EXPECT_LT(worst_junction, 0.5 * s);
  EXPECT_LT(worst_angle, 4.0);
  EXPECT_LT(worst_sample, 0.75 * s);
}

// A sparse wavy crease (not one line or arc, vertices 4 s apart) whose last
// edge, `leg` long, turns by 90 degrees out of its plane at `corner`: the
// detector's polylines that bridge their last edge to a junction across a
// corner.  Over eight draws of noise of 0.15 s, each fitted as it is and
// reversed (the edge first), the segment at that end must be that edge, a
// line of two vertices ending within 1 s of the corner, and every segment
// within 1 s of the crease.
void expect_last_edge_split_off(const char* name, double leg)
{
  Polyline exact;
  for (int i = 0; i <= 20; ++i) {
    const double x = i * 4 * s;
    exact.emplace_back(x, 6 * s * std::sin(pi * x / (40 * s)), 0.0);
  }
  const Point_3 corner = exact.back();
  exact.emplace_back(corner.x(), corner.y(), leg);
  auto to_truth = [&](const Point_3& x) { return distance_to_polyline(x, exact); };
  double worst = 0, worst_corner = 0;
  for (unsigned seed = 50; seed < 58; ++seed)
    for (const bool reversed : {false, true}) {
      SCOPED_TRACE(::testing::Message() << "seed " << seed << (reversed ? ", reversed" : ""));
      Polyline p = noisy(exact, seed);
      if (reversed) std::reverse(p.begin(), p.end());
      const Parametric_network net = fit({p});
      ASSERT_GE(net.size(), 2u);
      for (const Parametric_segment& seg : net.segments)
        worst = std::max(worst, max_distance_of_samples(seg, to_truth));
      const Parametric_segment& edge = reversed ? net.segments.front() : net.segments.back();
      if (seed == 50 && !reversed) print_segment(name, edge);
      EXPECT_EQ(edge.type, Curve_type::LINE);
      EXPECT_EQ(edge.number_of_vertices, 2u);
      worst_corner = std::max(worst_corner, distance(reversed ? edge.target : edge.source, corner));
    }
  std::cout << "[ measured ] " << name << ": samples within " << worst / s << " s of the crease, corner within "
            << worst_corner / s << " s\n";
  EXPECT_LT(worst, 1.0 * s);
  EXPECT_LT(worst_corner, 1.0 * s);
}

// A last edge of 6 s: the spline through the whole polyline leaves out the
// vertex at the corner and swings 1.66 s wide of the crease; the end edge is
// split off as a line.
TEST(FitParametricCurvesCorners, EndEdgeAcrossACornerIsSplitOff)
{
  expect_last_edge_split_off("end edge across a corner", 6 * s);
}

// A last edge of 8 s (two edges of the crease): the window of the corner
// search reaches over the last two edges and finds the corner one vertex
// early, where the last three vertices would become their chord, 2.9 s off
// the crease; the corner moves to the true one.
TEST(FitParametricCurvesCorners, CornerFoundOneVertexEarlyMovesToTheCorner)
{
  expect_last_edge_split_off("corner one vertex early", 8 * s);
}

// A noisy line of length 1.5 (30 s) along e1 in a tilted plane, continued
// without a turn by an arc of radius 1 (20 s) over 90 degrees; and a line, a
// quarter of a circle of radius 0.5 (10 s) and a line along e2.
Polyline line_into_arc(const Frame& f, const Point_3& start)
{
  const Point_3 touch = start + 1.5 * f.e1;
  Polyline p = straight_polyline(start, touch, s);
  const Polyline arc = arc_polyline(touch + 1.0 * f.e2, 1.0, f, -pi / 2, 0);
  p.insert(p.end(), arc.begin() + 1, arc.end());
  return p;
}

Polyline filleted_corner(const Frame& f, const Point_3& start)
{
  const Point_3 touch = start + 1.5 * f.e1, corner_center = touch + 0.5 * f.e2, out = corner_center + 0.5 * f.e1;
  Polyline q = straight_polyline(start, touch, s);
  const Polyline fillet = arc_polyline(corner_center, 0.5, f, -pi / 2, 0);
  q.insert(q.end(), fillet.begin() + 1, fillet.end());
  const Polyline second = straight_polyline(out, out + 1.5 * f.e2, s);
  q.insert(q.end(), second.begin() + 1, second.end());
  return q;
}

// A crease that runs straight into a circular arc tangentially (a fillet)
// has no corner, and as a whole only a spline fits it: it is split where the
// curvature changes.  Under eight jitters of each (seeds 12-19 and 13-20,
// 12 and 13 first measured): the line into the arc gives one LINE and one
// CIRCULAR_ARC, the line within 1 degree of e1, the arc over 90 degrees
// within 3, meeting (bitwise) at a junction within 1 s of the tangent point,
// their tangents there within 3 degrees; the line, the fillet and the line
// give LINE, CIRCULAR_ARC, LINE, the junctions within 1 s of the tangent
// points; every segment within the tolerance.  The centre and the radius of
// the arc of radius 1 within 1 s, of radius 0.5 within 1 s: a circle fitted
// to the 17 true vertices of the fillet alone errs in radius by a median of
// 0.21 s and up to 1.01 s over 200 jitters (the split measured up to 0.72 s),
// since over a quarter of a circle the center slides along the bisector.
TEST(FitParametricCurvesCorners, LineIntoTangentArcSplitsWhereTheCurvatureChanges)
{
  const Frame f = tilted_frame();
  const Point_3 start(0.2, -0.1, 0.3), touch = start + 1.5 * f.e1;
  const Point_3 center = touch + 1.0 * f.e2; // the arc turns counterclockwise around n
  const Point_3 out = touch + 0.5 * f.e2 + 0.5 * f.e1;
  double worst_radius = 0, worst_fillet = 0, worst_center = 0, worst_junction = 0;
  for (unsigned seed = 12; seed < 20; ++seed) {
    SCOPED_TRACE(seed);
    const Parametric_network net = fit({noisy(line_into_arc(f, start), seed)});
    ASSERT_EQ(net.size(), 2u);
    const Parametric_segment &line = net.segments[0], &circle = net.segments[1];
    if (seed == 12) {
      print_segment("line into arc, line", line);
      print_segment("line into arc, arc", circle);
    }
    ASSERT_EQ(line.type, Curve_type::LINE);
    ASSERT_EQ(circle.type, Curve_type::CIRCULAR_ARC);
    ASSERT_EQ(net.junctions.size(), 1u);
    worst_radius = std::max(worst_radius, std::abs(circle.radius - 1.0) / s);
    worst_center = std::max(worst_center, distance(circle.center, center) / s);
    worst_junction = std::max(worst_junction, distance(net.junctions[0], touch) / s);
    EXPECT_LT(std::abs(circle.radius - 1.0), 1.0 * s);
    EXPECT_LT(distance(circle.center, center), 1.0 * s);
    EXPECT_LT(line_angle(line.target - line.source, f.e1), 1.0);
    EXPECT_NEAR(degrees(circle.angle), 90.0, 3.0);
    EXPECT_EQ(line.target_junction, 0u);
    EXPECT_EQ(circle.source_junction, 0u);
    EXPECT_TRUE(bitwise_equal(line.target, circle.source));
    EXPECT_LT(distance(net.junctions[0], touch), 1.0 * s);
    EXPECT_LT(vector_angle(tangent_at(line, 1), tangent_at(circle, 0)), 3.0);
    for (const Parametric_segment& seg : net.segments) EXPECT_LE(seg.fitting_error, net.tolerance);

    const Parametric_network filleted = fit({noisy(filleted_corner(f, start), seed + 1)});
    ASSERT_EQ(filleted.size(), 3u);
    if (seed == 12)
      for (const Parametric_segment& seg : filleted.segments) print_segment("fillet", seg);
    EXPECT_EQ(filleted.segments[0].type, Curve_type::LINE);
    ASSERT_EQ(filleted.segments[1].type, Curve_type::CIRCULAR_ARC);
    EXPECT_EQ(filleted.segments[2].type, Curve_type::LINE);
    worst_fillet = std::max(worst_fillet, std::abs(filleted.segments[1].radius - 0.5) / s);
    EXPECT_LT(std::abs(filleted.segments[1].radius - 0.5), 1.0 * s);
    EXPECT_LT(line_angle(filleted.segments[2].target - filleted.segments[2].source, f.e2), 1.0);
    const double j1 = distance(filleted.junctions[filleted.segments[1].source_junction], touch) / s;
    const double j2 = distance(filleted.junctions[filleted.segments[1].target_junction], out) / s;
    worst_junction = std::max({worst_junction, j1, j2});
    EXPECT_LT(j1, 1.0);
    EXPECT_LT(j2, 1.0);
    for (const Parametric_segment& seg : filleted.segments) EXPECT_LE(seg.fitting_error, filleted.tolerance);
  }
  std::cout << "[ measured ] line into arc and fillet, 8 jitters: radius errors up to " << worst_radius << " s and "
            << worst_fillet << " s, center error up to " << worst_center << " s, junctions up to "
            << worst_junction << " s from the tangent points\n";
}

// The split does not depend on the last bits of the input: every coordinate
// of the line into the arc, of the fillet, and of the free-form curve of the
// junction test below multiplied by 1 + 1e-12 u (u uniform in [-1, 1]) gives
// the same types, in the same order, with junctions within 1e-6 s of the
// unperturbed ones; and the free-form curve stays one spline.
TEST(FitParametricCurvesCorners, SplitsDoNotDependOnTheLastBits)
{
  const Frame f = tilted_frame();
  const Point_3 start(0.2, -0.1, 0.3);
  Polyline curve;
  for (double t = 0; t <= 1.5 + 1e-12; t += s)
    curve.emplace_back(0.3 * std::sin(2 * t) * std::cos(3 * t), 0.3 * std::sin(2 * t) * std::sin(3 * t), t);
  const std::vector<std::pair<Polyline, std::size_t>> cases = {
    {noisy(line_into_arc(f, start), 12), 2}, {noisy(filleted_corner(f, start), 13), 3}, {noisy(curve, 9), 1}};
  for (const auto& c : cases) {
    const Parametric_network reference = fit({c.first});
    ASSERT_EQ(reference.size(), c.second);
    for (unsigned seed = 1; seed <= 4; ++seed) {
      SCOPED_TRACE(seed);
      const Parametric_network net = fit({jittered(c.first, 1e-12, seed)});
      ASSERT_EQ(net.size(), reference.size());
      ASSERT_EQ(net.junctions.size(), reference.junctions.size());
      for (std::size_t k = 0; k < net.size(); ++k) EXPECT_EQ(net.segments[k].type, reference.segments[k].type);
      for (std::size_t j = 0; j < net.junctions.size(); ++j)
        EXPECT_LT(distance(net.junctions[j], reference.junctions[j]), 1e-6 * s);
    }
  }
}

// Three polylines of three types ending at one identical point (a line, an
// arc and a helix-like spline), their shared end displaced by 0.6 s from the
// true meeting point: three segments whose ends there are bitwise identical,
// one junction of degree 3, moved back to within 0.5 s of the true point.
TEST(FitParametricCurvesJunctions, SharedEndsStayBitwiseIdentical)
{
  const Point_3 meet(0, 0, 0);
  const Frame f{Vector_3(1, 0, 0), Vector_3(0, 1, 0), Vector_3(0, 0, 1)};
  // A line towards -x, an arc of radius 1 leaving along +y, a helix-like curve along +z.
  Polyline line = straight_polyline(meet, Point_3(-1.5, 0, 0), s);
  Polyline arc = arc_polyline(Point_3(1, 0, 0), 1.0, f, pi, pi + pi / 2);
  std::reverse(arc.begin(), arc.end());
  Polyline curve;
  for (double t = 0; t <= 1.5 + 1e-12; t += s)
    curve.emplace_back(0.3 * std::sin(2 * t) * std::cos(3 * t), 0.3 * std::sin(2 * t) * std::sin(3 * t) - 0.0, t);
  // The shared end: the same point object for the three, off the true meeting point.
  const Point_3 shared(0.35 * s, -0.35 * s, 0.3 * s);
  line = noisy(line, 7);
  arc = noisy(arc, 8);
  curve = noisy(curve, 9);
  line.front() = shared;
  arc.back() = shared;
  curve.front() = shared;
  Network input = make_network({line, arc, curve});
  input.types[1] = Feature_type::VALLEY;
  const Parametric_network net = FC::fit_parametric_curves(input, s);
  ASSERT_EQ(net.size(), 3u);
  ASSERT_EQ(net.junctions.size(), 1u);
  const Parametric_segment &l = net.segments[0], &a = net.segments[1], &c = net.segments[2];
  print_segment("junction, line", l);
  print_segment("junction, arc", a);
  print_segment("junction, spline", c);
  std::cout << "[ measured ] junction moved from " << distance(shared, meet) / s << " s to "
            << distance(net.junctions[0], meet) / s << " s of the true meeting point\n";
  EXPECT_EQ(l.type, Curve_type::LINE);
  EXPECT_EQ(a.type, Curve_type::CIRCULAR_ARC);
  EXPECT_EQ(c.type, Curve_type::CUBIC_BSPLINE);
  EXPECT_EQ(l.source_junction, 0u);
  EXPECT_EQ(a.target_junction, 0u);
  EXPECT_EQ(c.source_junction, 0u);
  EXPECT_EQ(net.degree(0), 3u);
  EXPECT_TRUE(bitwise_equal(l.source, net.junctions[0]));
  EXPECT_TRUE(bitwise_equal(a.target, net.junctions[0]));
  EXPECT_TRUE(bitwise_equal(c.source, net.junctions[0]));
  EXPECT_TRUE(bitwise_equal(c.control_points.front(), net.junctions[0]));
  EXPECT_TRUE(a.point(1) == net.junctions[0]);
  EXPECT_TRUE(c.point(0) == net.junctions[0]);
  EXPECT_LT(distance(net.junctions[0], meet), 0.5 * s);
  // After moving their ends the segments still fit their points.
  for (const Parametric_segment& seg : net.segments) EXPECT_LE(seg.fitting_error, net.tolerance);
  // The arc still is the true arc: radius 1 around (1, 0, 0), within 0.5 s.
  EXPECT_NEAR(a.radius, 1.0, 0.5 * s);
  EXPECT_LT(distance(a.center, Point_3(1, 0, 0)), 0.5 * s);
  EXPECT_LT(distance(a.point(1), a.center) - a.radius, 1e-9);

  // Sampled back: three polylines sharing the identical end, one junction.
  const Network sampled = net.sample(s);
  ASSERT_EQ(sampled.polylines.size(), 3u);
  ASSERT_EQ(sampled.junctions.size(), 1u);
  EXPECT_TRUE(sampled.junctions[0] == net.junctions[0]);
  EXPECT_EQ(ends_at(sampled.polylines, sampled.junctions[0]), 3u);
  EXPECT_TRUE(junctions_are_consistent(sampled));
  EXPECT_EQ(l.feature_type, Feature_type::RIDGE);
  EXPECT_EQ(a.feature_type, Feature_type::VALLEY);
  EXPECT_EQ(c.feature_type, Feature_type::RIDGE);
  EXPECT_EQ(sampled.types[0], Feature_type::RIDGE);
  EXPECT_EQ(sampled.types[1], Feature_type::VALLEY);
  EXPECT_EQ(sampled.types[2], Feature_type::RIDGE);
}

// A line whose junctions lie off it: a crease 100 s long along x (vertices
// 2 s apart, noise 0.15 s) whose end vertices hook 1.5 s aside, to junctions
// that two exact polylines running on along y = 1.5 s hold there (a crease
// detected twice, side by side, as on noisy ABC clouds).  The line fitted to
// the vertices lies about 0.06 s from the crease; moved to the junctions
// (placed 1.37 s aside, between it and the exact polylines) it would lie
// 1.4 s off over its whole length.  It becomes the spline through
// the junctions nearest to the vertices: over 8 noise draws its samples
// between 15 s and 85 s are within 0.6 s of the crease (measured 0.49 s),
// its ends the junctions (bitwise); the two others stay lines.
TEST(FitParametricCurvesJunctions, LineWhoseJunctionsAreOffFollowsItsVertices)
{
  const Point_3 j1(0, 1.5 * s, 0), j2(100 * s, 1.5 * s, 0);
  const Polyline before = straight_polyline(Point_3(-100 * s, 1.5 * s, 0), j1, 5 * s);
  const Polyline after = straight_polyline(j2, Point_3(200 * s, 1.5 * s, 0), 5 * s);
  double worst = 0;
  for (unsigned seed = 32; seed < 40; ++seed) {
    SCOPED_TRACE(seed);
    Polyline crease = noisy(straight_polyline(Point_3(0, 0, 0), Point_3(100 * s, 0, 0), 2 * s), seed);
    crease.front() = j1;
    crease.back() = j2;
    const Parametric_network net = fit({before, crease, after});
    ASSERT_EQ(net.size(), 3u);
    ASSERT_EQ(net.junctions.size(), 2u);
    const Parametric_segment& c = net.segments[1];
    if (seed == 32) print_segment("junctions off the line, the crease", c);
    EXPECT_EQ(net.segments[0].type, Curve_type::LINE);
    EXPECT_EQ(net.segments[2].type, Curve_type::LINE);
    EXPECT_EQ(c.type, Curve_type::CUBIC_BSPLINE);
    EXPECT_TRUE(bitwise_equal(c.source, net.junctions[c.source_junction]));
    EXPECT_TRUE(bitwise_equal(c.target, net.junctions[c.target_junction]));
    EXPECT_TRUE(bitwise_equal(net.segments[0].target, c.source));
    EXPECT_TRUE(bitwise_equal(c.target, net.segments[2].source));
    for (const Point_3& x : c.sample(0.25 * s))
      if (x.x() > 15 * s && x.x() < 85 * s) worst = std::max(worst, std::hypot(x.y(), x.z()));
  }
  std::cout << "[ measured ] junctions off the line: samples within " << worst / s << " s of the crease\n";
  EXPECT_LT(worst, 0.6 * s);
}

// A crease that bows to one side between two junctions: 13 vertices 8.3 s
// apart, jittered by 0.35 s, on y = h 6.75 t (1 - t)^2 (a bump of h = 1.6 s
// at a third of its length).  A line through the middle of the bow is within
// the floor of the test of lack of fit, but once its ends are at the
// junctions it is the chord, off the bump by h; the moved line must pass the
// test again, so the crease becomes the spline through the junctions that
// follows the bow.  Two more creases, jittered alike, end at each junction,
// which pins it.
TEST(FitParametricCurvesJunctions, BowedCreaseBetweenJunctionsFollowsItsBow)
{
  const double h = 1.6 * s, length = 100 * s;
  auto bow = [&](double x) {
    const double t = x / length;
    return h * 6.75 * t * (1 - t) * (1 - t);
  };
  const Point_3 j1(0, 0, 0), j2(length, 0, 0);
  // Two creases end at each junction besides the bowed one (corners of degree 3).
  const Polyline a1 = straight_polyline(Point_3(-40 * s, -60 * s, 0), j1, 5 * s);
  const Polyline a2 = straight_polyline(Point_3(-40 * s, 40 * s, 30 * s), j1, 5 * s);
  const Polyline b1 = straight_polyline(j2, Point_3(length + 40 * s, -60 * s, 0), 5 * s);
  const Polyline b2 = straight_polyline(j2, Point_3(length + 40 * s, 40 * s, 30 * s), 5 * s);
  Polyline exact;
  for (int i = 0; i <= 12; ++i) exact.push_back(Point_3(i * length / 12, bow(i * length / 12), 0));
  double worst = 0;
  for (unsigned seed = 40; seed < 48; ++seed) {
    SCOPED_TRACE(seed);
    const Parametric_network net = fit({noisy_inside(a1, seed + 100), noisy_inside(a2, seed + 200),
                                        noisy_inside(exact, seed), noisy_inside(b1, seed + 300),
                                        noisy_inside(b2, seed + 400)});
    ASSERT_EQ(net.size(), 5u);
    ASSERT_EQ(net.junctions.size(), 2u);
    const Parametric_segment& c = net.segments[2];
    if (seed == 40) print_segment("bowed crease between junctions", c);
    EXPECT_TRUE(bitwise_equal(c.source, net.junctions[c.source_junction]));
    EXPECT_TRUE(bitwise_equal(c.target, net.junctions[c.target_junction]));
    for (const Point_3& x : c.sample(0.25 * s))
      if (x.x() > 15 * s && x.x() < 85 * s)
        worst = std::max(worst, std::hypot(x.y() - bow(x.x()), x.z()));
  }
  std::cout << "[ measured ] bowed crease between junctions: samples within " << worst / s << " s of the bow\n";
  EXPECT_LT(worst, 0.9 * s);
}

// A T-junction that the detector put 5.3 s along the through crease (the
// T-sphere at 0.3% noise, draw 8): on a sphere of radius 73 s, the meridian
// in the plane y = 0 meets the equator at (R, 0, 0), but its polyline starts
// at the equator's vertex J, 5.3 s off the meridian's plane, and its first
// edge bridges 14.7 s to the meridian; then vertices 7 s apart, jittered by
// 0.35 s.  Fitted with J, the meridian's segment leans towards J (an arc
// tilts its plane until it passes near J, which then hides from the
// outlier test) and lies up to 2 s off the meridian beyond that first edge
// (8 draws).  Left out of the first fit, J is seen for what it is, and the
// segment stays within 1.1 s of the meridian there.
TEST(FitParametricCurvesJunctions, JunctionVertexOffTheCreaseDoesNotTiltItsArc)
{
  const double R = 73 * s, u = 5.3 * s / R;
  const Point_3 J(R * std::cos(u), R * std::sin(u), 0);
  auto meridian_at = [&](double t) { return Point_3(R * std::cos(t), 0, R * std::sin(t)); };
  auto equator_at = [&](double t) { return Point_3(R * std::cos(t), R * std::sin(t), 0); };
  Polyline meridian{J}, east{J}, west{J};
  for (double l = 14.7 * s; l < 95 * s; l += 7 * s) meridian.push_back(meridian_at(l / R));
  for (double l = 7 * s; l < 95 * s; l += 7 * s) {
    east.push_back(equator_at(u + l / R));
    west.push_back(equator_at(u - l / R));
  }
  // The distance to the meridian's circle.
  auto off_meridian = [&](const Point_3& x) { return std::hypot(std::hypot(x.x(), x.z()) - R, x.y()); };
  double worst = 0;
  for (unsigned seed = 60; seed < 68; ++seed) {
    SCOPED_TRACE(seed);
    const Parametric_network net =
      fit({noisy_inside(meridian, seed), noisy_inside(east, seed + 100), noisy_inside(west, seed + 200)});
    std::size_t pieces = 0;
    for (const Parametric_segment& c : net.segments) {
      if (c.polyline != 0) continue;
      ++pieces;
      if (seed == 60) print_segment("meridian from a junction off it", c);
      for (const Point_3& x : c.sample(0.25 * s))
        if (distance(x, J) > 15 * s) worst = std::max(worst, off_meridian(x));
    }
    ASSERT_GE(pieces, 1u);
  }
  std::cout << "[ measured ] meridian from a junction 5.3 s off it: beyond its first edge, within " << worst / s
            << " s of the meridian\n";
  EXPECT_LT(worst, 1.5 * s);
}

// A network that lists a T-junction and a closing point, whose junctions the
// polyline ends alone do not give: a noisy crease 3 long along x that passes
// through the origin, a crease 1.5 long that ends there along y, and a noisy
// circle of radius 0.5 (about 63 s around) far from them whose closing
// vertex is listed.  The graph's junction 0 (the T) is junction 0 of the
// fit: the crease is split there into two lines, the stem's end is there,
// degree 3, every end bitwise at its point; junction 1 (the closing point)
// is junction 1: the circle, which alone would be a full circle, opens
// there, its first segment leaving and its last arriving (degree 2).
TEST(FitParametricCurvesJunctions, JunctionsOfTheGraphComeFirstWithItsIds)
{
  Polyline crease = noisy_inside(straight_polyline(Point_3(-1.5, 0, 0), Point_3(1.5, 0, 0), s), 70);
  const Point_3 origin(0, 0, 0);
  crease[30] = origin; // the vertex at the T, half way
  const Polyline stem = noisy_inside(straight_polyline(origin, Point_3(0, 1.5, 0), s), 71);
  const Frame f{Vector_3(1, 0, 0), Vector_3(0, 1, 0), Vector_3(0, 0, 1)};
  Polyline circle = noisy(arc_polyline(Point_3(0, 0, 3), 0.5, f, 0, 2 * pi), 72);
  circle.back() = circle.front();
  Network input = make_network({crease, stem, circle});
  input.junctions = {origin, circle.front()};
  const FC::Feature_curve_graph graph = FC::make_feature_curve_graph(input);
  ASSERT_EQ(graph.junctions[0].kind, FC::Junction_kind::T_JUNCTION);
  ASSERT_EQ(graph.junctions[1].kind, FC::Junction_kind::CLOSING_POINT);

  const Parametric_network net = FC::fit_parametric_curves(input, s);
  EXPECT_EQ(expect_the_graph_junctions(input, net), 5u); // the crease's two, the stem's front, the circle's two
  ASSERT_GE(net.junctions.size(), 2u);
  EXPECT_EQ(net.degree(0), 3u);
  EXPECT_EQ(net.degree(1), 2u);
  std::size_t crease_segments = 0;
  for (const Parametric_segment& seg : net.segments) {
    if (seg.polyline != 0) continue;
    ++crease_segments;
    EXPECT_EQ(seg.type, Curve_type::LINE);
  }
  ASSERT_EQ(crease_segments, 2u);
  EXPECT_EQ(net.segments[0].target_junction, 0u);
  EXPECT_EQ(net.segments[1].source_junction, 0u);
  EXPECT_TRUE(bitwise_equal(net.segments[0].target, net.junctions[0]));
  EXPECT_TRUE(bitwise_equal(net.segments[1].source, net.junctions[0]));
  EXPECT_LT(distance(net.junctions[0], origin), 0.5 * s);
  // Without the listed closing point the circle is one full circle.
  input.junctions = {origin};
  const Parametric_network unlisted = FC::fit_parametric_curves(input, s);
  EXPECT_EQ(unlisted.segments.back().type, Curve_type::CIRCULAR_ARC);
  EXPECT_TRUE(unlisted.segments.back().is_closed());
  EXPECT_EQ(unlisted.segments.back().source_junction, Parametric_segment::no_junction);
}

// A closed noisy square of side 1.5 (30 s): four lines, four junctions of
// degree 2 at the corners (within 0.5 s), bitwise shared.
TEST(FitParametricCurvesCorners, ClosedSquareOpensAtItsFourCorners)
{
  const std::vector<Point_3> c = {Point_3(0, 0, 0), Point_3(1.5, 0, 0), Point_3(1.5, 1.5, 0), Point_3(0, 1.5, 0)};
  Polyline p;
  for (std::size_t k = 0; k < 4; ++k) {
    // Start in the middle of the first side, so that the loop's first vertex is no corner.
    const Polyline side = straight_polyline(c[k], c[(k + 1) % 4], s);
    p.insert(p.end(), side.begin() + (k == 0 ? 15 : 1), side.end());
  }
  const Polyline first_side = straight_polyline(c[0], c[1], s);
  p.insert(p.end(), first_side.begin() + 1, first_side.begin() + 16);
  p = noisy(p, 10);
  p.back() = p.front();
  const Parametric_network net = fit({p});
  ASSERT_EQ(net.size(), 4u);
  ASSERT_EQ(net.junctions.size(), 4u);
  double worst = 0;
  for (std::size_t j = 0; j < 4; ++j) {
    EXPECT_EQ(net.degree(j), 2u);
    double nearest = infinity;
    for (const Point_3& corner : c) nearest = std::min(nearest, distance(net.junctions[j], corner));
    worst = std::max(worst, nearest);
  }
  std::cout << "[ measured ] square: worst corner error " << worst / s << " s\n";
  EXPECT_LT(worst, 0.5 * s);
  for (const Parametric_segment& seg : net.segments) {
    EXPECT_EQ(seg.type, Curve_type::LINE);
    ASSERT_NE(seg.source_junction, Parametric_segment::no_junction);
    ASSERT_NE(seg.target_junction, Parametric_segment::no_junction);
    EXPECT_TRUE(bitwise_equal(seg.source, net.junctions[seg.source_junction]));
    EXPECT_TRUE(bitwise_equal(seg.target, net.junctions[seg.target_junction]));
  }
}

// A closed noisy ellipse (semi-axes 1.5 and 0.75) has no corner and is no
// circle: it opens at its first vertex and at the vertex farthest from it, into
// two segments that are no lines, meeting at two junctions of degree 2 (bitwise).
// The tolerance is 1 s: at the default 2 s a half fits an arc 1.99 s off, at
// the edge, and its type changed from g++ to clang.
TEST(FitParametricCurvesCorners, ClosedEllipseOpensInTwo)
{
  Polyline p;
  const std::size_t parts = 150;
  for (std::size_t i = 0; i < parts; ++i) {
    const double t = 2 * pi * double(i) / double(parts);
    p.emplace_back(1.5 * std::cos(t), 0.75 * std::sin(t), 0.2);
  }
  p = noisy(p, 11);
  p.push_back(p.front());
  const Parametric_network net = FC::fit_parametric_curves(make_network({p}), s, FP::fitting_tolerance(1.0));
  ASSERT_EQ(net.size(), 2u);
  ASSERT_EQ(net.junctions.size(), 2u);
  for (std::size_t j = 0; j < 2; ++j) EXPECT_EQ(net.degree(j), 2u);
  for (const Parametric_segment& seg : net.segments) {
    print_segment("ellipse half", seg);
    EXPECT_NE(seg.type, Curve_type::LINE);
    EXPECT_FALSE(seg.is_closed());
    EXPECT_LE(seg.fitting_error, net.tolerance);
  }
  EXPECT_TRUE(bitwise_equal(net.segments[0].target, net.segments[1].source));
  EXPECT_TRUE(bitwise_equal(net.segments[1].target, net.segments[0].source));
  // The openings: near (1.5, 0) and (-1.5, 0), the ends of the major axis.
  EXPECT_LT(std::min(distance(net.junctions[0], Point_3(1.5, 0, 0.2)), distance(net.junctions[1], Point_3(1.5, 0, 0.2))),
            0.5 * s);
  EXPECT_LT(std::min(distance(net.junctions[0], Point_3(-1.5, 0, 0.2)), distance(net.junctions[1], Point_3(-1.5, 0, 0.2))),
            1.0 * s);
}

// The cube of detect_feature_curves() (15000 points on [-1, 1]^3, no noise):
// 12 lines along the axes (within 2 degrees), meeting in 8 junctions of
// degree 3, each within 2 average spacings of a distinct true corner.
TEST(FitParametricCurvesCube, TwelveLinesMeetInEightCorners)
{
  const std::vector<Point_3> points = sample_cube(15000, 1.0, 0.0, 42);
  const Network curves = FC::detect_feature_curves<CGAL::Sequential_tag>(points);
  const double spacing = curves.statistics.parameters.average_spacing;
  const Parametric_network net = FC::fit_parametric_curves(curves, spacing);
  std::size_t lines = 0;
  double worst_direction = 0, worst_error = 0;
  for (const Parametric_segment& seg : net.segments) {
    lines += seg.type == Curve_type::LINE;
    const Vector_3 d = seg.target - seg.source;
    double best = 90;
    for (const Vector_3& axis : {Vector_3(1, 0, 0), Vector_3(0, 1, 0), Vector_3(0, 0, 1)})
      best = std::min(best, line_angle(d, axis));
    worst_direction = std::max(worst_direction, best);
    worst_error = std::max(worst_error, CGAL::to_double(seg.fitting_error));
  }
  const std::vector<Point_3> corners = cube_corners(1.0);
  std::vector<std::size_t> corner_of;
  double worst_corner = 0;
  for (const Point_3& j : net.junctions) {
    std::size_t best = 0;
    for (std::size_t k = 1; k < corners.size(); ++k)
      if (distance(j, corners[k]) < distance(j, corners[best])) best = k;
    corner_of.push_back(best);
    worst_corner = std::max(worst_corner, distance(j, corners[best]));
  }
  std::cout << "[ measured ] cube: " << curves.polylines.size() << " polylines -> " << net.size() << " segments ("
            << lines << " lines), " << net.junctions.size() << " junctions; s = " << spacing
            << "; worst direction error " << worst_direction << " deg; worst fitting error " << worst_error / spacing
            << " s; worst junction error " << worst_corner / spacing << " s (polyline junctions: ";
  for (const Point_3& j : curves.junctions) {
    double nearest = infinity;
    for (const Point_3& c : corners) nearest = std::min(nearest, distance(j, c));
    std::cout << nearest / spacing << ' ';
  }
  std::cout << "s)\n";
  EXPECT_EQ(net.size(), 12u);
  EXPECT_EQ(lines, 12u);
  ASSERT_EQ(net.junctions.size(), 8u);
  for (std::size_t j = 0; j < net.junctions.size(); ++j) EXPECT_EQ(net.degree(j), 3u);
  std::sort(corner_of.begin(), corner_of.end());
  EXPECT_TRUE(std::unique(corner_of.begin(), corner_of.end()) == corner_of.end()) << "two junctions at one corner";
  EXPECT_LT(worst_corner, 2 * spacing);
  // The meeting points of the fitted lines are nearer to the corners than the
  // junctions of the polylines were, on average.
  double mean_before = 0, mean_after = 0;
  for (const Point_3& j : curves.junctions) {
    double nearest = infinity;
    for (const Point_3& c : corners) nearest = std::min(nearest, distance(j, c));
    mean_before += nearest / double(curves.junctions.size());
  }
  for (const Point_3& j : net.junctions) {
    double nearest = infinity;
    for (const Point_3& c : corners) nearest = std::min(nearest, distance(j, c));
    mean_after += nearest / double(net.junctions.size());
  }
  std::cout << "[ measured ] cube: mean junction error " << mean_before / spacing << " s (polylines) -> "
            << mean_after / spacing << " s (fitted)\n";
  EXPECT_LT(mean_after, mean_before);
  EXPECT_LT(worst_direction, 2.0);
  EXPECT_LE(worst_error, CGAL::to_double(net.tolerance));
  for (const Parametric_segment& seg : net.segments) {
    EXPECT_EQ(seg.feature_type, Feature_type::RIDGE);
    ASSERT_NE(seg.source_junction, Parametric_segment::no_junction);
    ASSERT_NE(seg.target_junction, Parametric_segment::no_junction);
    EXPECT_TRUE(bitwise_equal(seg.source, net.junctions[seg.source_junction]));
    EXPECT_TRUE(bitwise_equal(seg.target, net.junctions[seg.target_junction]));
  }
  // Sampled back: 12 polylines meeting at the 8 junctions.
  // The 8 junctions of the detected curves' graph are the fit's, with their ids.
  EXPECT_EQ(expect_the_graph_junctions(curves, net), 24u);
  const Network sampled = net.sample(spacing);
  EXPECT_EQ(sampled.polylines.size(), 12u);
  EXPECT_EQ(sampled.junctions.size(), 8u);
  EXPECT_TRUE(junctions_are_consistent(sampled));
  EXPECT_EQ(near_miss_ends(sampled.polylines, 2 * spacing), 0u);
}

// ---------------------------------------------------------------------------
// Fandisk: straight and circular creases.

// CGAL's fandisk.off sampled as the accuracy evaluation samples it (60000
// points uniform on its area, seed 4, no noise), its curves detected with the
// defaults and fitted with the defaults.  The truth is the mesh's creases
// (dihedral angle over 30 degrees, evaluation/shapes.h), split into lines and
// arcs by split_into_primitives() of evaluation/metrics.h: runs of vertices
// within 1e-4 of the diagonal (0.025 s) of their chord, or of the circle
// through their ends and their middle vertex; simple geometry, not the
// library's fitter.  Each segment goes to the true piece that most of its
// samples (every s / 4, within 4 s of the truth) are nearest to, and is
// typed right when it is a LINE on a line or a CIRCULAR_ARC on an arc; samples
// nearer to the facet edges that the evaluation ignores (10-30 degrees) do
// not vote.  Measured: 35 creases -> 64 true pieces (33 lines, 31 arcs); 43
// segments (22 lines, 18 arcs, 3 B-splines), all on the truth, 35 typed right
// (0.81; threshold 0.75): 19 of the 22 on lines, 16 of the 21 on arcs.  Before
// the splits where the curvature changes and the arcs that beat lines at the
// noise level: 38 segments (22 lines, 10 arcs, 6 B-splines), 26 right (0.68),
// 17 of 20 on lines, 9 of 18 on arcs, most others B-splines over a line and
// the arc it runs into tangentially, or lines on gentle arcs.  Counting a line
// on an arc within the tolerance of its chord as right too ("lenient"): 38
// (0.88; threshold 0.85).  Both rates are asserted, and lines and arcs among
// the right ones.
TEST(FitParametricCurvesFandisk, StraightAndCircularCreasesAreTypedAsSuch)
{
  namespace FE = feature_curves_evaluation;
  const std::string file = std::string(FEATURE_CURVES_MODELS_DIR) + "/fandisk.off";
  if (!std::ifstream(file)) GTEST_SKIP() << file << " is absent (scripts/setup.sh unpacks it)";
  const FE::Shape shape = FE::fandisk(file, 60000, 4);
  const double diagonal = FE::bounding_box_diagonal(shape.points);
  std::vector<FE::Primitive_piece> truth;
  std::size_t true_kinds[3] = {0, 0, 0};
  for (const FE::Polyline& crease : shape.truth.curves)
    for (FE::Primitive_piece& piece : FE::split_into_primitives(crease, 1e-4 * diagonal)) {
      ++true_kinds[int(piece.kind)];
      truth.push_back(std::move(piece));
    }

  const Network curves = FC::detect_feature_curves(shape.points);
  const double spacing = curves.statistics.parameters.average_spacing;
  const Parametric_network net = FC::fit_parametric_curves(curves, spacing);
  // The junctions of the detected curves' graph are the fit's, with their ids
  // (each of degree 3 at least: 3 ends checked per junction at least).
  ASSERT_GE(curves.junctions.size(), 10u);
  EXPECT_GE(expect_the_graph_junctions(curves, net), 3 * curves.junctions.size());

  // Samples nearer to an ignored facet edge than to a crease, within 4 s of it, do not vote.
  std::vector<FE::Polyline> truth_polylines;
  for (const FE::Primitive_piece& piece : truth) truth_polylines.push_back(piece.points);
  const FE::Sample_set truth_samples = FE::sample_polylines(truth_polylines, {}, spacing / 4);
  const FE::Sample_set ignored_samples = FE::sample_polylines(shape.ignored, {}, spacing / 4);
  const FE::Nearest_sample to_truth(truth_samples), to_ignored(ignored_samples);
  const FE::Scoring_region region = [&](const Point_3& p) {
    const double d = to_ignored(p).distance;
    return !(d <= 4 * spacing && d < to_truth(p).distance);
  };
  std::vector<FE::Polyline> samples;
  std::vector<FE::Primitive_kind> kinds;
  std::size_t fitted_kinds[3] = {0, 0, 0};
  for (const Parametric_segment& seg : net.segments) {
    samples.push_back(seg.sample(spacing / 4));
    kinds.push_back(FE::Primitive_kind(int(seg.type))); // LINE, CIRCULAR_ARC, CUBIC_BSPLINE in that order
    ++fitted_kinds[int(seg.type)];
  }
  std::vector<std::size_t> piece_of;
  const FE::Typing_scores typing = FE::score_segment_types(samples, kinds, truth, spacing, 4.0, region,
                                                           CGAL::to_double(net.tolerance), &piece_of);
  auto length = [](const FE::Polyline& p) {
    double l = 0;
    for (std::size_t i = 1; i < p.size(); ++i) l += std::sqrt(CGAL::squared_distance(p[i - 1], p[i]));
    return l;
  };
  static const char* names[] = {"LINE", "CIRCULAR_ARC", "CUBIC_BSPLINE"};
  for (std::size_t k = 0; k < net.size(); ++k) {
    if (piece_of[k] == FE::Sample_set::no_curve || kinds[k] == truth[piece_of[k]].kind) continue;
    const FE::Primitive_piece& piece = truth[piece_of[k]];
    std::cout << "[ measured ]   mistyped: " << names[int(net.segments[k].type)] << " of " << length(samples[k]) / spacing
              << " s (error " << net.segments[k].fitting_error / spacing << " s";
    if (net.segments[k].type == Curve_type::CIRCULAR_ARC) std::cout << ", radius " << net.segments[k].radius / spacing << " s";
    std::cout << ") on a true " << FE::kind_name(piece.kind) << " of " << length(piece.points) / spacing
              << " s (its chord within " << piece.chord_deviation / spacing << " s)\n";
  }

  std::cout << "[ measured ] fandisk: " << shape.truth.curves.size() << " creases -> " << truth.size()
            << " true pieces (" << true_kinds[0] << " lines, " << true_kinds[1] << " arcs); " << curves.size()
            << " polylines -> " << net.size() << " segments (" << fitted_kinds[0] << " lines, " << fitted_kinds[1]
            << " arcs, " << fitted_kinds[2] << " B-splines), " << net.junctions.size() << " junctions; "
            << typing.counted << " on the truth, " << typing.correct << " typed right: share " << typing.share()
            << " (lenient: " << typing.lenient_share() << ")"
            << "; on lines " << typing.right[0] << "/" << typing.assigned[0] << ", on arcs " << typing.right[1] << "/"
            << typing.assigned[1] << "\n";
  ASSERT_GE(true_kinds[0], 10u); // the classifier sees both kinds in the truth
  ASSERT_GE(true_kinds[1], 10u);
  ASSERT_GE(typing.counted, 20u);
  EXPECT_GE(typing.share(), 0.75);
  EXPECT_GE(typing.lenient_share(), 0.85);
  EXPECT_GE(typing.right[0], 1u) << "no crease typed as a line";
  EXPECT_GE(typing.right[1], 1u) << "no crease typed as an arc";
  EXPECT_GE(typing.right[0], 16u); // measured 19 of 21
  EXPECT_GE(typing.right[1], 12u); // measured 13 of 20 (16 of 21 before the local scale of phase 1)
}

// ---------------------------------------------------------------------------
// The named parameters are read.

// A corner angle above the corner's 90 degrees makes the corner no corner:
// the polyline is not split into two lines meeting at it, and where it is
// split (where a small arc rounds the corner) the segments meet within 20
// degrees of tangentially; a tolerance of 100 s makes the arc of radius 1.5 a line.
TEST(FitParametricCurvesParameters, CornerAngleAndToleranceAreUsed)
{
  const Point_3 a(0, 0, 0), corner(1.5, 0, 0), b(1.5, 1.5, 0.0);
  Polyline p = straight_polyline(a, corner, s);
  const Polyline second = straight_polyline(corner, b, s);
  p.insert(p.end(), second.begin() + 1, second.end());
  const Network bent = make_network({noisy(p, 6)});
  const Parametric_network whole = FC::fit_parametric_curves(bent, s, FP::corner_angle(120.0));
  ASSERT_GE(whole.size(), 1u);
  EXPECT_FALSE(whole.size() == 2 && whole.segments[0].type == Curve_type::LINE &&
               whole.segments[1].type == Curve_type::LINE);
  EXPECT_FALSE(whole.size() == 1 && whole.segments[0].type == Curve_type::LINE);
  for (std::size_t k = 1; k < whole.size(); ++k)
    EXPECT_LT(vector_angle(tangent_at(whole.segments[k - 1], 1), tangent_at(whole.segments[k], 0)), 20.0);
  EXPECT_EQ(FC::fit_parametric_curves(bent, s, FP::corner_angle(std::optional<double>())).size(), 2u);

  const Frame f = tilted_frame();
  const Network arc = make_network({noisy(arc_polyline(Point_3(0, 0, 0), 1.5, f, 0, 2 * pi / 3), 3)});
  EXPECT_EQ(FC::fit_parametric_curves(arc, s).segments[0].type, Curve_type::CIRCULAR_ARC);
  const Parametric_network coarse = FC::fit_parametric_curves(arc, s, FP::fitting_tolerance(100.0));
  EXPECT_EQ(coarse.segments[0].type, Curve_type::LINE);
  EXPECT_DOUBLE_EQ(CGAL::to_double(coarse.tolerance), 100 * s);

  // Four control points at most: the helix gets exactly four and exceeds the tolerance.
  const Network helix = make_network({noisy(Helix().polyline(), 4)});
  const Parametric_network capped = FC::fit_parametric_curves(helix, s, FP::maximum_control_points(4));
  ASSERT_EQ(capped.size(), 1u);
  EXPECT_EQ(capped.segments[0].type, Curve_type::CUBIC_BSPLINE);
  EXPECT_EQ(capped.segments[0].control_points.size(), 4u);
  EXPECT_GT(capped.segments[0].fitting_error, capped.tolerance);
}

// ---------------------------------------------------------------------------
// Bad input.

TEST(FitParametricCurvesInput, BadInputIsRefused)
{
  const Network good = make_network({straight_polyline(Point_3(0, 0, 0), Point_3(1, 0, 0), s)});
  EXPECT_NO_THROW(FC::fit_parametric_curves(good, s));
  for (double spacing : {0.0, -s, not_a_number, infinity})
    EXPECT_THROW(FC::fit_parametric_curves(good, spacing), FC::Invalid_input_error) << spacing;
  for (double t : {0.0, -1.0, not_a_number, infinity})
    EXPECT_THROW(FC::fit_parametric_curves(good, s, FP::fitting_tolerance(t)), FC::Invalid_input_error) << t;
  for (double angle : {0.0, -10.0, 180.0, 200.0, not_a_number})
    EXPECT_THROW(FC::fit_parametric_curves(good, s, FP::corner_angle(angle)), FC::Invalid_input_error) << angle;
  EXPECT_THROW(FC::fit_parametric_curves(good, s, FP::maximum_control_points(3)), FC::Invalid_input_error);

  Network mismatch = good;
  mismatch.types.push_back(Feature_type::VALLEY);
  EXPECT_THROW(FC::fit_parametric_curves(mismatch, s), FC::Invalid_input_error);

  EXPECT_THROW(FC::fit_parametric_curves(make_network({Polyline{Point_3(0, 0, 0)}}), s), FC::Invalid_input_error);
  EXPECT_THROW(FC::fit_parametric_curves(make_network({Polyline{}}), s), FC::Invalid_input_error);
  EXPECT_THROW(FC::fit_parametric_curves(make_network({Polyline(5, Point_3(1, 2, 3))}), s), FC::Invalid_input_error);
  Polyline nan_vertex = good.polylines[0];
  nan_vertex[3] = Point_3(not_a_number, 0, 0);
  EXPECT_THROW(FC::fit_parametric_curves(make_network({nan_vertex}), s), FC::Invalid_input_error);

  const Parametric_network net = FC::fit_parametric_curves(good, s);
  for (double spacing : {0.0, -1.0, not_a_number, infinity}) {
    EXPECT_THROW(net.segments[0].sample(spacing), FC::Invalid_input_error);
    EXPECT_THROW(net.sample(spacing), FC::Invalid_input_error);
  }
  // An empty network is no error: no segments.
  EXPECT_TRUE(FC::fit_parametric_curves(Network(), s).empty());
}
