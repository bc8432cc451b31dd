// Ground truth and synthetic inputs for the tests of phases 3 and 4 and of the
// whole pipeline: the edges and corners of the cube of `sample_cube()`, distances
// and coverage of segments by polylines, a checker of shared end points, simple
// polyline layouts, and bands of feature points with hand-built curvatures.
#ifndef FEATURE_CURVES_TEST_FEATURE_SHAPES_H
#define FEATURE_CURVES_TEST_FEATURE_SHAPES_H

#include "synthetic_shapes.h"

#include <CGAL/Feature_curves/Feature_curve_network.h>
#include <CGAL/Feature_curves/Principal_curvatures.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <random>
#include <utility>
#include <vector>

namespace feature_curves_testing {

typedef CGAL::Feature_curves::Feature_type Feature_type;
typedef CGAL::Feature_curves::Principal_curvatures<Kernel> Curvatures;
typedef CGAL::Feature_curves::Feature_curve_network<Kernel> Network;
typedef std::vector<Point_3> Polyline;

struct Segment
{
  Point_3 a, b;
  double length() const { return std::sqrt(CGAL::to_double((b - a).squared_length())); }
};

inline double norm(const Vector_3& v) { return std::sqrt(CGAL::to_double(v.squared_length())); }
inline Vector_3 unit(const Vector_3& v) { return v / norm(v); }
inline double distance(const Point_3& p, const Point_3& q) { return norm(p - q); }

// ---------------------------------------------------------------------------
// The cube [-h, h]^3.

// The 8 corners (+-h, +-h, +-h).
inline std::vector<Point_3> cube_corners(double h = 1.0)
{
  std::vector<Point_3> corners;
  for (int i = 0; i < 8; ++i)
    corners.emplace_back(i & 1 ? h : -h, i & 2 ? h : -h, i & 4 ? h : -h);
  return corners;
}

// The 12 edges: pairs of corners that differ in one coordinate.
inline std::vector<Segment> cube_edges(double h = 1.0)
{
  const std::vector<Point_3> c = cube_corners(h);
  std::vector<Segment> edges;
  for (int i = 0; i < 8; ++i)
    for (int bit : {1, 2, 4})
      if (!(i & bit)) edges.push_back({c[i], c[i | bit]});
  return edges;
}

// Outward normal of the face of the cube a surface point lies on (the face
// whose coordinate is extreme; ties, at edges, go to the first axis).
inline Vector_3 cube_outward_normal(const Point_3& p)
{
  int axis = 0;
  for (int a = 1; a < 3; ++a)
    if (std::abs(p[a]) > std::abs(p[axis])) axis = a;
  double n[3] = {0, 0, 0};
  n[axis] = p[axis] > 0 ? 1 : -1;
  return Vector_3(n[0], n[1], n[2]);
}

// ---------------------------------------------------------------------------
// Distances.

inline double distance_to_segment(const Point_3& p, const Point_3& a, const Point_3& b)
{
  const Vector_3 ab = b - a;
  const double l2 = CGAL::to_double(ab.squared_length());
  double t = l2 > 0 ? CGAL::to_double((p - a) * ab) / l2 : 0.0;
  t = std::min(1.0, std::max(0.0, t));
  return distance(p, a + t * ab);
}

inline double distance_to_segments(const Point_3& p, const std::vector<Segment>& segments)
{
  double best = std::numeric_limits<double>::infinity();
  for (const Segment& s : segments) best = std::min(best, distance_to_segment(p, s.a, s.b));
  return best;
}

// Distance from p to the infinite line through `origin` along `direction`.
inline double distance_to_line(const Point_3& p, const Point_3& origin, const Vector_3& direction)
{
  const Vector_3 u = unit(direction), d = p - origin;
  return norm(d - CGAL::to_double(d * u) * u);
}

inline double distance_to_polyline(const Point_3& p, const Polyline& polyline)
{
  if (polyline.size() == 1) return distance(p, polyline.front());
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 1; i < polyline.size(); ++i)
    best = std::min(best, distance_to_segment(p, polyline[i - 1], polyline[i]));
  return best;
}

inline double distance_to_polylines(const Point_3& p, const std::vector<Polyline>& polylines)
{
  double best = std::numeric_limits<double>::infinity();
  for (const Polyline& l : polylines) best = std::min(best, distance_to_polyline(p, l));
  return best;
}

inline double polyline_length(const Polyline& p)
{
  double l = 0;
  for (std::size_t i = 1; i < p.size(); ++i) l += distance(p[i - 1], p[i]);
  return l;
}

// The largest distance from a vertex of `polylines` to the segment set.
inline double max_vertex_distance(const std::vector<Polyline>& polylines, const std::vector<Segment>& segments)
{
  double worst = 0;
  for (const Polyline& l : polylines)
    for (const Point_3& p : l) worst = std::max(worst, distance_to_segments(p, segments));
  return worst;
}

// The fraction of the length of `s` lying within `tolerance` of the polylines,
// measured on `samples` evenly spaced points (midpoints of equal parts).
inline double coverage(const Segment& s, const std::vector<Polyline>& polylines, double tolerance,
                       std::size_t samples = 1000)
{
  std::size_t covered = 0;
  for (std::size_t i = 0; i < samples; ++i) {
    const double t = (double(i) + 0.5) / double(samples);
    if (distance_to_polylines(s.a + t * (s.b - s.a), polylines) <= tolerance) ++covered;
  }
  return double(covered) / double(samples);
}

// ---------------------------------------------------------------------------
// Shared end points (operator== on Point_3, no tolerance).

// Number of polyline ends identical to p (a curve with both ends at p counts twice).
inline std::size_t ends_at(const std::vector<Polyline>& polylines, const Point_3& p)
{
  std::size_t n = 0;
  for (const Polyline& l : polylines) {
    if (l.empty()) continue;
    n += l.front() == p;
    n += l.back() == p;
  }
  return n;
}

// Number of distinct polylines with an end identical to p.
inline std::size_t curves_ending_at(const std::vector<Polyline>& polylines, const Point_3& p)
{
  std::size_t n = 0;
  for (const Polyline& l : polylines)
    if (!l.empty() && (l.front() == p || l.back() == p)) ++n;
  return n;
}

// A point that is an end of every one of `polylines`, if there is one.
inline bool common_end(const std::vector<Polyline>& polylines, Point_3& common)
{
  if (polylines.empty() || polylines.front().empty()) return false;
  for (const Point_3& candidate : {polylines.front().front(), polylines.front().back()}) {
    bool all = true;
    for (const Polyline& l : polylines)
      all = all && !l.empty() && (l.front() == candidate || l.back() == candidate);
    if (all) {
      common = candidate;
      return true;
    }
  }
  return false;
}

inline bool is_closed(const Polyline& p) { return p.size() >= 3 && p.front() == p.back(); }

// Pairs of ends of open polylines that are closer than `epsilon` without being
// identical: curves that meet but do not share their end point.
inline std::size_t near_miss_ends(const std::vector<Polyline>& polylines, double epsilon)
{
  std::vector<Point_3> ends;
  for (const Polyline& l : polylines)
    if (l.size() >= 2 && !is_closed(l)) {
      ends.push_back(l.front());
      ends.push_back(l.back());
    }
  std::size_t misses = 0;
  for (std::size_t i = 0; i < ends.size(); ++i)
    for (std::size_t j = i + 1; j < ends.size(); ++j)
      misses += !(ends[i] == ends[j]) && distance(ends[i], ends[j]) < epsilon;
  return misses;
}

// Whether `network.junctions` lists exactly the points where three or more
// polyline ends meet (identical points; a closed polyline brings two ends to
// its closing point), each once.
inline bool junctions_are_consistent(const Network& network)
{
  std::vector<Point_3> expected;
  for (const Polyline& l : network.polylines) {
    if (l.size() < 2) continue;
    for (const Point_3& e : {l.front(), l.back()}) {
      std::size_t n = 0;
      for (const Polyline& m : network.polylines)
        if (m.size() >= 2) n += (m.front() == e) + (m.back() == e);
      if (n >= 3 && std::find(expected.begin(), expected.end(), e) == expected.end()) expected.push_back(e);
    }
  }
  if (expected.size() != network.junctions.size()) return false;
  for (const Point_3& j : network.junctions)
    if (std::count(network.junctions.begin(), network.junctions.end(), j) != 1 ||
        std::find(expected.begin(), expected.end(), j) == expected.end())
      return false;
  return true;
}

// The shared-vertex contract's other half: no curve end lies on the inside of
// another curve (off its ends) without that curve being split there.  Returns
// the number of such ends.
inline std::size_t ends_on_curve_insides(const Network& network, double eps = 1e-12)
{
  std::size_t count = 0;
  for (const Polyline& l : network.polylines) {
    if (l.size() < 2) continue;
    for (const Point_3& e : {l.front(), l.back()})
      for (const Polyline& m : network.polylines) {
        if (m.size() < 2 || m.front() == e || m.back() == e) continue;
        bool inside = false;
        for (std::size_t i = 1; i < m.size() && !inside; ++i)
          inside = distance_to_segment(e, m[i - 1], m[i]) <= eps;
        count += inside;
      }
  }
  return count;
}

// ---------------------------------------------------------------------------
// Synthetic polyline layouts.

// The segment [a, b] as a polyline with vertices about `step` apart, a and b included.
inline Polyline straight_polyline(const Point_3& a, const Point_3& b, double step)
{
  const std::size_t parts = std::max<std::size_t>(1, std::size_t(std::ceil(distance(a, b) / step - 1e-9)));
  Polyline p;
  for (std::size_t i = 0; i <= parts; ++i) p.push_back(a + (double(i) / double(parts)) * (b - a));
  p.back() = b;
  return p;
}

// The arc of the circle of `radius` around `center` in the xy-plane, from
// angle `from` to angle `to` (radians), with `parts` segments.
inline Polyline circle_arc(const Point_3& center, double radius, double from, double to, std::size_t parts)
{
  Polyline p;
  for (std::size_t i = 0; i <= parts; ++i) {
    const double a = from + (to - from) * double(i) / double(parts);
    p.push_back(center + Vector_3(radius * std::cos(a), radius * std::sin(a), 0));
  }
  return p;
}

// Rotates `p` about the axis through `pivot` along the unit vector `axis` by `angle` (Rodrigues).
inline Point_3 rotate(const Point_3& p, const Point_3& pivot, const Vector_3& axis, double angle)
{
  const Vector_3 k = unit(axis), v = p - pivot;
  const double c = std::cos(angle), s = std::sin(angle);
  const Vector_3 r = c * v + s * CGAL::cross_product(k, v) + (1 - c) * CGAL::to_double(k * v) * k;
  return pivot + r;
}

inline Network make_network(const std::vector<Polyline>& polylines, Feature_type type = Feature_type::RIDGE)
{
  Network n;
  n.polylines = polylines;
  n.types.assign(polylines.size(), type);
  return n;
}

// ---------------------------------------------------------------------------
// Bands of feature points with hand-built curvatures, the input of phase 3.

struct Feature_points
{
  std::vector<Point_3> points;
  std::vector<Curvatures> curvatures;
  std::vector<Feature_type> features;

  std::size_t size() const { return points.size(); }
};

// Which principal direction `Principal_curvatures::feature_direction()` returns
// for the points of a band.
enum class Band_direction {
  along, // the true one: the direction of the curvature of smaller magnitude runs along the band
  across // the trap: the feature direction is the direction of larger curvature, across the band
};

// A straight band of feature points of `type`: the rectangle
// {a + s u + t v : s in [0, |b - a|], t in [-width / 2, width / 2]}, u = (b - a) / |b - a|,
// v a unit vector orthogonal to u in the plane of `plane_normal`, sampled on a
// grid of step `spacing` jittered by up to 0.3 `spacing` (fixed seed).  Every
// point gets |feature curvature| = `curvature` across the band (positive for a
// ridge, negative for a valley) and a smaller secondary curvature in
// [0, 0.2 `curvature`) along it, so that seeds come in a random order.  With
// Band_direction::across the two principal directions are exchanged, so that
// feature_direction() is the cross direction.
inline void add_band(Feature_points& out, const Point_3& a, const Point_3& b, double width, double spacing,
                     Feature_type type, double curvature, Band_direction mode = Band_direction::along,
                     const Vector_3& plane_normal = Vector_3(0, 0, 1), unsigned seed = 42)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(-0.3 * spacing, 0.3 * spacing);
  std::uniform_real_distribution<double> secondary(0.0, 0.2 * curvature);
  const double length = distance(a, b);
  const Vector_3 u = unit(b - a);
  const Vector_3 v = unit(CGAL::cross_product(plane_normal, u));
  const std::size_t n_along = std::size_t(std::floor(length / spacing)) + 1;
  const std::size_t n_across = std::size_t(std::floor(width / spacing)) + 1;
  for (std::size_t i = 0; i < n_along; ++i)
    for (std::size_t j = 0; j < n_across; ++j) {
      double s = double(i) * spacing + jitter(rng), t = -0.5 * width + double(j) * spacing + jitter(rng);
      s = std::min(length, std::max(0.0, s));
      t = std::min(0.5 * width, std::max(-0.5 * width, t));
      out.points.push_back(a + s * u + t * v);

      // The dominant direction (across for a true ridge) and the other one.
      const Vector_3 dominant = mode == Band_direction::along ? v : u;
      const Vector_3 other = mode == Band_direction::along ? u : v;
      Curvatures c;
      c.valid = true;
      if (type == Feature_type::RIDGE) { // k_max dominant, positive
        c.k_max = curvature;
        c.k_min = secondary(rng);
        c.d_max = dominant;
        c.d_min = other;
      } else { // k_min dominant, negative
        c.k_min = -curvature;
        c.k_max = secondary(rng);
        c.d_min = dominant;
        c.d_max = other;
      }
      c.normal = CGAL::cross_product(c.d_max, c.d_min); // (d_max, d_min, normal) direct
      out.curvatures.push_back(c);
      out.features.push_back(type);
    }
}

} // namespace feature_curves_testing

#endif // FEATURE_CURVES_TEST_FEATURE_SHAPES_H
