// SPDX-License-Identifier: GPL-3.0-or-later
// Phase 4: the junction-aware chainer.
#ifndef CGAL_FEATURE_CURVES_CHAIN_FEATURE_CURVES_H
#define CGAL_FEATURE_CURVES_CHAIN_FEATURE_CURVES_H

#include <CGAL/Kernel/global_functions.h>
#include <CGAL/Feature_curves/Feature_curve_network.h>
#include <CGAL/Feature_curves/Invalid_input_error.h>
#include <CGAL/Feature_curves/Detection_parameters.h>
#include <CGAL/Feature_curves/internal/Input_points.h>
#include <CGAL/Feature_curves/internal/Parallel_blocks.h>
#include <CGAL/Feature_curves/internal/Resolve_parameters.h>
#include <CGAL/Feature_curves/internal/User_input.h>
#include <CGAL/Feature_curves/resolve_detection_parameters.h>
#include <CGAL/Feature_curves/internal/Point_grid.h>
#include <CGAL/Feature_curves/parameters.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <numeric>
#include <set>
#include <tuple>
#include <vector>

namespace CGAL {
namespace Feature_curves {
namespace internal {

struct Chaining_settings
{
  double maximum_gap = 0;       // longest gap bridged
  double cone_cosine = 0;       // cosine of the cone half-angle xi
  bool join_t_junctions = true;
  double minimum_length = 0;    // isolated curves shorter than this are dropped

  static Chaining_settings from(const Detection_parameters& p)
  {
    Chaining_settings s;
    s.maximum_gap = p.maximum_gap_length;
    s.cone_cosine = std::cos(p.gap_cone_angle * 3.14159265358979323846 / 180.0);
    s.join_t_junctions = p.join_t_junctions;
    s.minimum_length = p.minimum_curve_length;
    return s;
  }
};

// Checks resolved parameters of phase 4 (they may come from anywhere).
inline void check_chaining_parameters(const Detection_parameters& p)
{
  check_positive_length(p.maximum_gap_length, "maximum_gap_length");
  if (!(p.gap_cone_angle > 0 && p.gap_cone_angle < 90)) refuse("gap_cone_angle must be in (0, 90) degrees", p.gap_cone_angle);
  if (!(p.minimum_curve_length >= 0) || !std::isfinite(p.minimum_curve_length))
    refuse("minimum_curve_length must be a non-negative finite length", p.minimum_curve_length);
}

template <class GeomTraits>
void check_chainable(const Feature_curve_network<GeomTraits>& curves)
{
  if (curves.types.size() != curves.polylines.size())
    throw Invalid_input_error("chain_feature_curves: one type per polyline is needed");
  for (const auto& polyline : curves.polylines)
    for (const auto& p : polyline)
      if (!is_finite_point(p)) throw Invalid_input_error("a polyline has a non-finite vertex");
}

// Joins the polylines of phase 3 into a curve graph:
//  1. ends that face each other, or whose rays meet, within the maximum gap
//     and inside each other's cone are clustered; a cluster's ends all move to
//     one junction point, the point nearest to all their rays (two facing
//     ends: a bridged gap; three or more: a corner);
//  2. (optional) every end still free that points, inside its cone, at the
//     inside of a curve of its own type within the gap is joined to it there,
//     and that curve is split, so that the junction is an end of all three;
//  3. two curves of one type that end at the same point and nothing else
//     ends there become one; a curve whose ends meet is closed;
//  4. curves shorter than the minimum length that touch no other are dropped.
template <class GeomTraits>
class Curve_chainer
{
public:
  typedef typename GeomTraits::Point_3 Point_3;
  typedef typename GeomTraits::Vector_3 Vector_3;
  typedef std::vector<Point_3> Polyline;

  explicit Curve_chainer(const Chaining_settings& settings) : m_settings(settings) {}

  void run(Feature_curve_network<GeomTraits>& network)
  {
    m_polylines.clear();
    m_types.clear();
    for (std::size_t i = 0; i < network.polylines.size(); ++i)
      if (network.polylines[i].size() >= 2) {
        m_polylines.push_back(network.polylines[i]);
        m_types.push_back(network.types[i]);
      }
    Detection_statistics& stats = network.statistics;
    stats.gaps_bridged = join_ends();
    stats.t_junctions = m_settings.join_t_junctions ? join_t_junctions() : 0;
    merge_through_points();
    stats.short_curves_removed = remove_short_isolated();
    network.polylines = std::move(m_polylines);
    network.types = std::move(m_types);
    network.junctions = junctions(network.polylines);
  }

  // Points where three or more curve ends meet, a closed curve bringing two
  // to its closing point: a curve that ends there branches off the loop.
  static std::vector<Point_3> junctions(const std::vector<Polyline>& polylines)
  {
    std::vector<Point_3> result;
    for (const auto& entry : count_ends(polylines))
      if (entry.second >= 3) result.emplace_back(entry.first[0], entry.first[1], entry.first[2]);
    return result;
  }

private:
  // The number of curve ends at each point, a closed curve bringing two to
  // its closing point.
  static std::map<std::array<double, 3>, std::size_t> count_ends(const std::vector<Polyline>& polylines)
  {
    std::map<std::array<double, 3>, std::size_t> count;
    for (const Polyline& p : polylines) {
      if (p.size() < 2) continue;
      ++count[key(p.front())];
      ++count[key(p.back())];
    }
    return count;
  }

  struct End
  {
    std::size_t curve;
    bool at_back;
    Point_3 point;
    Vector_3 tangent; // unit, pointing out of the curve
  };

  static std::array<double, 3> key(const Point_3& p)
  {
    return {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())};
  }

  static double length(const Vector_3& v) { return std::sqrt(CGAL::to_double(v.squared_length())); }

  static bool is_closed(const Polyline& p) { return p.size() >= 3 && p.front() == p.back(); }

  static double polyline_length(const Polyline& p)
  {
    double l = 0;
    for (std::size_t i = 1; i < p.size(); ++i) l += length(p[i] - p[i - 1]);
    return l;
  }

  // Outward tangent at an end, from the chord to the vertex about one gap
  // length back (a single segment is too noisy).
  End make_end(std::size_t curve, bool at_back) const
  {
    const Polyline& p = m_polylines[curve];
    const std::size_t n = p.size();
    auto vertex = [&](std::size_t from_end) { return at_back ? p[n - 1 - from_end] : p[from_end]; };
    const Point_3 tip = vertex(0);
    std::size_t j = 1;
    double reach = length(vertex(1) - tip);
    while (j + 1 < n && reach < 0.5 * m_settings.maximum_gap) reach = length(vertex(++j) - tip);
    Vector_3 t = tip - vertex(j);
    const double l = length(t);
    return End{curve, at_back, tip, l > 0 ? t / l : t};
  }

  std::vector<End> free_ends() const
  {
    std::vector<End> ends;
    for (std::size_t c = 0; c < m_polylines.size(); ++c)
      if (!is_closed(m_polylines[c])) {
        ends.push_back(make_end(c, false));
        ends.push_back(make_end(c, true));
      }
    return ends;
  }

  // Ends closer than this to a point count as reaching it; curves stop a
  // little beside the exact crease, and near a tip that offset alone would
  // otherwise decide the angle of the cone.
  double tolerance() const { return m_settings.maximum_gap / 6; }

  // Whether `target` lies in the cone of an end: within the gap, not behind
  // it, and within the cone's angle or the lateral tolerance of the ray.
  bool in_cone(const End& e, const Point_3& target) const
  {
    const Vector_3 v = target - e.point;
    const double d = length(v);
    if (d > m_settings.maximum_gap) return false;
    const double along = CGAL::to_double(v * e.tangent);
    if (along < -tolerance()) return false;
    const double lateral = std::sqrt(std::max(0.0, d * d - along * along));
    return lateral <= tolerance() || along >= m_settings.cone_cosine * d;
  }

  // The thesis' gap test: each end sees the other's tip inside its cone.
  bool facing(const End& a, const End& b) const
  {
    return CGAL::to_double(a.tangent * b.tangent) < 0 && in_cone(a, b.point) && in_cone(b, a.point);
  }

  // Rays that meet (a corner): the points of closest approach of the two
  // lines are close to each other, and lie inside both cones, ahead of both
  // tips.  An end already at the meeting point says nothing by its direction,
  // so it is left to `absorb_ends`.
  bool converging(const End& a, const End& b) const
  {
    const double c = CGAL::to_double(a.tangent * b.tangent);
    if (std::abs(c) > 0.94) return false; // (anti)parallel: no single meeting point
    const Vector_3 w = a.point - b.point;
    const double d = CGAL::to_double(a.tangent * w), e = CGAL::to_double(b.tangent * w);
    const double s = (c * e - d) / (1 - c * c), r = (e - c * d) / (1 - c * c);
    const double ahead = 0.05 * m_settings.maximum_gap;
    if (s < ahead || r < ahead) return false;
    const Point_3 on_a = a.point + s * a.tangent, on_b = b.point + r * b.tangent;
    const Point_3 meeting = CGAL::midpoint(on_a, on_b);
    return length(on_a - on_b) <= 2 * tolerance() && in_cone(a, meeting) && in_cone(b, meeting);
  }

  // The point nearest to the lines of `ends` in the least-squares sense.  Two
  // facing ends (nearly parallel lines) meet half-way between their tips.
  Point_3 junction_point(const std::vector<End>& ends) const
  {
    Vector_3 centroid(0, 0, 0);
    for (const End& e : ends) centroid = centroid + (e.point - CGAL::ORIGIN);
    const Point_3 tips = CGAL::ORIGIN + centroid / double(ends.size());
    if (ends.size() == 2 && std::abs(CGAL::to_double(ends[0].tangent * ends[1].tangent)) > 0.94)
      return tips;

    std::array<double, 6> A = {0, 0, 0, 0, 0, 0}; // upper triangle, row by row
    double rhs[3] = {0, 0, 0};
    for (const End& e : ends) {
      const double t[3] = {CGAL::to_double(e.tangent.x()), CGAL::to_double(e.tangent.y()),
                           CGAL::to_double(e.tangent.z())};
      const double p[3] = {CGAL::to_double(e.point.x()), CGAL::to_double(e.point.y()),
                           CGAL::to_double(e.point.z())};
      for (int i = 0, m = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
          const double a = (i == j ? 1.0 : 0.0) - t[i] * t[j];
          if (j >= i) A[m++] += a;
          rhs[i] += a * p[j];
        }
    }
    const double a00 = A[0], a01 = A[1], a02 = A[2], a11 = A[3], a12 = A[4], a22 = A[5];
    const double c00 = a11 * a22 - a12 * a12, c01 = a02 * a12 - a01 * a22, c02 = a01 * a12 - a02 * a11;
    const double det = a00 * c00 + a01 * c01 + a02 * c02;
    const double trace = a00 + a11 + a22;
    // Lines all nearly parallel: no meeting point; use the tips.
    if (!(det > 1e-6 * trace * trace * trace)) return tips;
    const double c11 = a00 * a22 - a02 * a02, c12 = a01 * a02 - a00 * a12, c22 = a00 * a11 - a01 * a01;
    const Point_3 junction((c00 * rhs[0] + c01 * rhs[1] + c02 * rhs[2]) / det,
                           (c01 * rhs[0] + c11 * rhs[1] + c12 * rhs[2]) / det,
                           (c02 * rhs[0] + c12 * rhs[1] + c22 * rhs[2]) / det);
    for (const End& e : ends)
      if (!(length(junction - e.point) <= m_settings.maximum_gap)) return tips;
    return junction;
  }

  // Moves an end of a curve to `target`: replaces the tip when the target is
  // very close to it, appends it otherwise.
  void move_end(std::size_t curve, bool at_back, const Point_3& target)
  {
    Polyline& p = m_polylines[curve];
    Point_3& tip = at_back ? p.back() : p.front();
    if (length(tip - target) <= 0.1 * m_settings.maximum_gap && p.size() > 2) tip = target;
    else if (at_back) p.push_back(target);
    else p.insert(p.begin(), target);
  }

  // Step 1.  Returns the number of pairs of ends joined.
  std::size_t join_ends()
  {
    std::vector<End> ends = free_ends();
    struct Pair_candidate
    {
      double distance;
      std::size_t a, b;
    };
    std::vector<Pair_candidate> pairs;
    {
      std::vector<Point_3> tips;
      for (const End& e : ends) tips.push_back(e.point);
      std::vector<std::uint32_t> all(tips.size());
      std::iota(all.begin(), all.end(), 0u);
      const Point_grid<GeomTraits> grid(tips, all, m_settings.maximum_gap);
      for (std::size_t a = 0; a < ends.size(); ++a)
        grid.for_each_in_ball(tips[a], m_settings.maximum_gap, [&](std::size_t b) {
          if (b <= a) return;
          if (ends[a].curve == ends[b].curve &&
              polyline_length(m_polylines[ends[a].curve]) < 2 * m_settings.maximum_gap)
            return; // a short curve does not close on itself
          if (facing(ends[a], ends[b]) || converging(ends[a], ends[b]))
            pairs.push_back({length(ends[a].point - ends[b].point), a, b});
        });
    }
    std::sort(pairs.begin(), pairs.end(), [](const Pair_candidate& x, const Pair_candidate& y) {
      return std::tie(x.distance, x.a, x.b) < std::tie(y.distance, y.a, y.b);
    });

    // Clusters by union-find, closest pairs first.  A cluster never holds both
    // ends of a curve together with other ends, and stays within two gaps.
    std::vector<std::size_t> parent(ends.size());
    std::iota(parent.begin(), parent.end(), 0);
    std::vector<std::vector<std::size_t>> members(ends.size());
    for (std::size_t i = 0; i < ends.size(); ++i) members[i] = {i};
    std::function<std::size_t(std::size_t)> root = [&](std::size_t i) {
      return parent[i] == i ? i : parent[i] = root(parent[i]);
    };
    std::size_t joined = 0;
    for (const Pair_candidate& pc : pairs) {
      std::size_t ra = root(pc.a), rb = root(pc.b);
      if (ra == rb) continue;
      std::vector<std::size_t> merged = members[ra];
      merged.insert(merged.end(), members[rb].begin(), members[rb].end());
      if (!acceptable_cluster(ends, merged)) continue;
      parent[rb] = ra;
      members[ra] = std::move(merged);
      members[rb].clear();
      ++joined;
    }

    std::vector<std::vector<std::size_t>> clusters;
    std::vector<Point_3> points;
    for (std::size_t r = 0; r < ends.size(); ++r) {
      if (root(r) != r || members[r].size() < 2) continue;
      // A ridge end and a valley end whose rays merely cross, with nothing
      // else there, are no corner (a raised ridge ends beside the valleys at
      // its foot); a ridge that turns into a valley faces it.
      if (members[r].size() == 2) {
        const End &e0 = ends[members[r][0]], &e1 = ends[members[r][1]];
        if (m_types[e0.curve] != m_types[e1.curve] && !facing(e0, e1)) {
          --joined;
          continue;
        }
      }
      std::vector<End> cluster;
      for (std::size_t i : members[r]) cluster.push_back(ends[i]);
      clusters.push_back(members[r]);
      points.push_back(junction_point(cluster));
    }
    std::vector<char> clustered(ends.size(), 0);
    for (const auto& c : clusters)
      for (std::size_t i : c) clustered[i] = 1;
    joined += absorb_ends(ends, clustered, clusters, points);
    for (std::size_t c = 0; c < clusters.size(); ++c)
      for (std::size_t i : clusters[c]) move_end(ends[i].curve, ends[i].at_back, points[c]);
    return joined;
  }

  // An end left alone that points at a junction (the junction inside its
  // cone) joins it; so does an end whose tip already lies there, whose
  // direction the pair tests could not judge.
  std::size_t absorb_ends(const std::vector<End>& ends, const std::vector<char>& clustered,
                          std::vector<std::vector<std::size_t>>& clusters,
                          const std::vector<Point_3>& points) const
  {
    std::size_t absorbed = 0;
    for (std::size_t i = 0; i < ends.size(); ++i) {
      if (clustered[i]) continue;
      std::size_t best = clusters.size();
      double best_distance = m_settings.maximum_gap;
      for (std::size_t c = 0; c < clusters.size(); ++c) {
        const double d = length(points[c] - ends[i].point);
        const bool same_curve = std::any_of(clusters[c].begin(), clusters[c].end(),
                                            [&](std::size_t j) { return ends[j].curve == ends[i].curve; });
        if (d <= best_distance && !same_curve && in_cone(ends[i], points[c])) {
          best = c;
          best_distance = d;
        }
      }
      if (best < clusters.size()) {
        clusters[best].push_back(i);
        ++absorbed;
      }
    }
    return absorbed;
  }

  bool acceptable_cluster(const std::vector<End>& ends, const std::vector<std::size_t>& cluster) const
  {
    if (cluster.size() > 2) {
      std::vector<std::size_t> curves;
      for (std::size_t i : cluster) curves.push_back(ends[i].curve);
      std::sort(curves.begin(), curves.end());
      if (std::adjacent_find(curves.begin(), curves.end()) != curves.end()) return false;
    }
    for (std::size_t i : cluster)
      for (std::size_t j : cluster)
        if (length(ends[i].point - ends[j].point) > 2 * m_settings.maximum_gap) return false;
    return true;
  }

  // A cut of a curve at `point` (on its segment [segment, segment + 1], at
  // `parameter`), to which the ends now at `tip` move.
  struct Split
  {
    std::size_t curve, segment;
    double parameter;
    Point_3 point, tip;
  };

  // Step 2.  Returns the number of T-junctions made.
  std::size_t join_t_junctions()
  {
    // Ends that step 1 left alone: not shared with any other end, nor lying
    // at the closing point of a loop.
    const std::map<std::array<double, 3>, std::size_t> end_count = count_ends(m_polylines);

    std::vector<Point_3> vertices;
    std::vector<std::pair<std::uint32_t, std::uint32_t>> owner; // (curve, vertex)
    for (std::size_t c = 0; c < m_polylines.size(); ++c)
      for (std::size_t v = 0; v < m_polylines[c].size(); ++v) {
        vertices.push_back(m_polylines[c][v]);
        owner.emplace_back(std::uint32_t(c), std::uint32_t(v));
      }
    double longest_segment = 0;
    for (const Polyline& p : m_polylines)
      for (std::size_t v = 1; v < p.size(); ++v) longest_segment = std::max(longest_segment, length(p[v] - p[v - 1]));
    std::vector<std::uint32_t> all(vertices.size());
    std::iota(all.begin(), all.end(), 0u);
    const Point_grid<GeomTraits> grid(vertices, all, m_settings.maximum_gap);

    std::vector<Split> splits;
    // The inside point of a curve nearest to `from` that `accept` takes, if
    // any within `reach`; never near a free end of that curve (meeting ends
    // there is the business of step 1).
    auto nearest_inside = [&](const Point_3& from, double reach, auto&& accept, Split& found) {
      double best = reach;
      bool any = false;
      grid.for_each_in_ball(from, reach + longest_segment, [&](std::size_t vi) {
        const std::size_t c = owner[vi].first, v = owner[vi].second;
        const Polyline& target = m_polylines[c];
        if (v + 1 >= target.size()) return;
        const Point_3 &p = target[v], &q = target[v + 1];
        const Vector_3 seg = q - p;
        const double l2 = CGAL::to_double(seg.squared_length());
        double t = l2 > 0 ? CGAL::to_double((from - p) * seg) / l2 : 0;
        t = std::min(1.0, std::max(0.0, t));
        const Point_3 x = p + t * seg;
        if (!is_closed(target) && (length(x - target.front()) < m_settings.maximum_gap ||
                                   length(x - target.back()) < m_settings.maximum_gap))
          return;
        const double d = length(x - from);
        if (d < best && accept(c, v, x)) {
          best = d;
          found.curve = c;
          found.segment = v;
          found.parameter = t;
          found.point = x;
          any = true;
        }
      });
      return any;
    };

    // A free end that points at the inside of a curve of its type.
    for (const End& e : free_ends()) {
      // A piece shorter than the gap it would bridge is no evidence of a branch.
      if (end_count.at(key(e.point)) != 1 || polyline_length(m_polylines[e.curve]) < m_settings.maximum_gap)
        continue;
      Split found{0, 0, 0, e.point, e.point};
      auto accept = [&](std::size_t c, std::size_t v, const Point_3& x) {
        return m_types[c] == m_types[e.curve] && (c != e.curve || far_along_curve(e, v)) && in_cone(e, x);
      };
      if (nearest_inside(e.point, m_settings.maximum_gap, accept, found)) splits.push_back(found);
    }
    // A junction of step 1 that lies on a curve passing through it: the ends
    // met where that curve runs, so it is split there and joins them.  Not
    // the closing point of a loop: the loop could not follow its ends there.
    std::set<std::array<double, 3>> closing_points;
    for (const Polyline& p : m_polylines)
      if (is_closed(p)) closing_points.insert(key(p.front()));
    for (const auto& [tip, count] : end_count) {
      if (count < 2 || closing_points.count(tip)) continue;
      const Point_3 junction(tip[0], tip[1], tip[2]);
      Split found{0, 0, 0, junction, junction};
      auto accept = [&](std::size_t c, std::size_t, const Point_3&) {
        return !(m_polylines[c].front() == junction || m_polylines[c].back() == junction);
      };
      if (nearest_inside(junction, 0.5 * m_settings.maximum_gap, accept, found)) splits.push_back(found);
    }
    return apply_splits(splits, end_count);
  }

  // For a T onto the curve's own body: the target vertex must be far from the
  // end along the curve (else it is the curve's own tail).
  bool far_along_curve(const End& e, std::size_t vertex) const
  {
    const Polyline& p = m_polylines[e.curve];
    double along = 0;
    if (e.at_back)
      for (std::size_t i = vertex + 1; i + 1 < p.size(); ++i) along += length(p[i + 1] - p[i]);
    else
      for (std::size_t i = 0; i < vertex; ++i) along += length(p[i + 1] - p[i]);
    return along > 3 * m_settings.maximum_gap;
  }

  // Cuts the target curves and moves the ends at each split's tip onto its
  // point.  Returns the number of T-junctions made.
  // `end_count`: count_ends() of the curves before the cuts.
  std::size_t apply_splits(std::vector<Split>& splits,
                           const std::map<std::array<double, 3>, std::size_t>& end_count)
  {
    // Targets on one curve closer than this share a single junction (several
    // ends meeting it at about the same place).  A lone target stays at the
    // foot of its end, not at the nearest vertex: vertices of a noisy curve
    // can lie several spacings apart.
    const double merge_distance = 0.25 * m_settings.maximum_gap;
    // A target on the tip of a moving end would be left behind by it.
    std::map<std::array<double, 3>, char> moving;
    for (const Split& s : splits) moving[key(s.tip)] = 1;
    std::vector<Split> kept;
    for (const Split& s : splits)
      if (!moving.count(key(s.point))) kept.push_back(s);

    std::vector<std::size_t> order(kept.size());
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      return std::tie(kept[a].curve, kept[a].segment, kept[a].parameter, a) <
             std::tie(kept[b].curve, kept[b].segment, kept[b].parameter, b);
    });
    std::vector<Split> sorted;
    for (std::size_t i : order) sorted.push_back(kept[i]);
    for (std::size_t i = 1; i < sorted.size(); ++i)
      if (sorted[i].curve == sorted[i - 1].curve && length(sorted[i].point - sorted[i - 1].point) <= merge_distance)
        sorted[i].point = sorted[i - 1].point;

    std::size_t first = 0;
    while (first < sorted.size()) {
      std::size_t last = first;
      while (last < sorted.size() && sorted[last].curve == sorted[first].curve) ++last;
      const Polyline& p = m_polylines[sorted[first].curve];
      const bool others_at_closing_point = is_closed(p) && end_count.at(key(p.front())) > 2;
      split_curve(sorted[first].curve, sorted, first, last, others_at_closing_point);
      first = last;
    }

    // The ends at each tip, found again once curves are cut (a tip is a free
    // end or a junction of step 1, never a cut point).
    std::map<std::array<double, 3>, std::vector<std::pair<std::size_t, bool>>> ends_at_tip;
    for (std::size_t c = 0; c < m_polylines.size(); ++c)
      if (!is_closed(m_polylines[c])) {
        ends_at_tip[key(m_polylines[c].front())].emplace_back(c, false);
        ends_at_tip[key(m_polylines[c].back())].emplace_back(c, true);
      }
    for (const Split& s : sorted) {
      const auto it = ends_at_tip.find(key(s.tip));
      if (it == ends_at_tip.end()) continue;
      for (const auto& [curve, at_back] : it->second) move_end(curve, at_back, s.point);
    }
    return sorted.size();
  }

  // Cuts a curve at the split points [first, last), sorted along it.  A
  // closed curve is also cut at its closing point when other curves end
  // there (`keep_closing_cut`): that point stays a junction.
  void split_curve(std::size_t curve, const std::vector<Split>& splits, std::size_t first, std::size_t last,
                   bool keep_closing_cut)
  {
    const Polyline original = m_polylines[curve];
    std::vector<Polyline> pieces(1);
    auto add = [&](const Point_3& x) {
      if (pieces.back().empty() || !(pieces.back().back() == x)) pieces.back().push_back(x);
    };
    std::size_t next = first;
    for (std::size_t v = 0; v < original.size(); ++v) {
      add(original[v]);
      if (v + 1 == original.size()) break;
      while (next < last && on_segment(original[v], original[v + 1], splits[next].point)) {
        const Point_3 x = splits[next].point;
        add(x);
        if (pieces.back().size() >= 2) pieces.emplace_back(1, x);
        while (next < last && splits[next].point == x) ++next;
      }
    }
    while (!pieces.empty() && pieces.back().size() < 2) pieces.pop_back();
    // A closed curve cut at one place or more opens there: its first and last
    // pieces join through the old closing vertex, unless that is a junction.
    if (is_closed(original) && pieces.size() >= 2 && !keep_closing_cut) {
      Polyline joined = pieces.back();
      joined.insert(joined.end(), pieces.front().begin() + 1, pieces.front().end());
      pieces.front() = std::move(joined);
      pieces.pop_back();
    }
    if (pieces.empty()) return;
    m_polylines[curve] = pieces[0];
    for (std::size_t i = 1; i < pieces.size(); ++i) {
      m_polylines.push_back(pieces[i]);
      m_types.push_back(m_types[curve]);
    }
  }

  static bool on_segment(const Point_3& p, const Point_3& q, const Point_3& x)
  {
    if (x == p || x == q) return true;
    const Vector_3 seg = q - p;
    const double l2 = CGAL::to_double(seg.squared_length());
    if (!(l2 > 0)) return false;
    const double s = CGAL::to_double((x - p) * seg) / l2;
    if (s < 0 || s > 1) return false;
    return CGAL::to_double((p + s * seg - x).squared_length()) <= 1e-18 * l2 + 1e-300;
  }

  // Step 3.  Where exactly two ends meet, the two curves become one (or the
  // curve closes, if both ends are its own), taking the points in increasing
  // order and always the least one where a merge can happen.  Built once and
  // updated, not rebuilt after each merge: a merge changes the ends only at
  // its point and at the far ends of the merged curve, so only those points
  // are looked at again.  Curves merged away are dropped at the end, the
  // others keeping their order.
  void merge_through_points()
  {
    typedef std::array<double, 3> Key;
    typedef std::pair<std::size_t, bool> Curve_end; // (curve, at back), fronts before backs
    std::map<Key, std::vector<Curve_end>> ends_at;
    // The closing points of loops: two curves ending there branch off the
    // loop and are not one curve through it.
    std::set<Key> loop_points;
    for (std::size_t c = 0; c < m_polylines.size(); ++c) {
      const Polyline& p = m_polylines[c];
      if (p.size() < 2) continue;
      if (is_closed(p)) {
        loop_points.insert(key(p.front()));
        continue;
      }
      ends_at[key(p.front())].emplace_back(c, false);
      ends_at[key(p.back())].emplace_back(c, true);
    }
    std::set<Key> pending;
    for (const auto& entry : ends_at) pending.insert(pending.end(), entry.first);
    std::vector<char> merged_away(m_polylines.size(), 0);
    auto forget = [&](std::size_t c) { // c closed: its ends no longer count
      loop_points.insert(key(m_polylines[c].front()));
      for (const Key& k : {key(m_polylines[c].front()), key(m_polylines[c].back())}) {
        auto& list = ends_at[k];
        list.erase(std::remove_if(list.begin(), list.end(), [&](const Curve_end& e) { return e.first == c; }),
                   list.end());
        pending.insert(k);
      }
    };
    while (!pending.empty()) {
      const Key at = *pending.begin();
      pending.erase(pending.begin());
      std::vector<Curve_end>& list = ends_at[at];
      if (list.size() != 2 || loop_points.count(at)) continue;
      const auto [a, a_back] = list[0];
      const auto [b, b_back] = list[1];
      if (a == b) { // both ends of one curve: close it
        Polyline& p = m_polylines[a];
        p.back() = p.front();
        list.clear();
        if (is_closed(p)) forget(a);
        continue;
      }
      if (m_types[a] != m_types[b]) continue;
      const Key a_far = key(a_back ? m_polylines[a].front() : m_polylines[a].back());
      const Key b_far = key(b_back ? m_polylines[b].front() : m_polylines[b].back());
      Polyline first = std::move(m_polylines[a]), second = std::move(m_polylines[b]);
      if (!a_back) std::reverse(first.begin(), first.end());
      if (b_back) std::reverse(second.begin(), second.end());
      first.insert(first.end(), second.begin() + 1, second.end());
      m_polylines[a] = std::move(first);
      merged_away[b] = 1;
      list.clear();
      // a's far end is now its front, b's far end its back.
      for (const auto& [far, was, now] : {std::make_tuple(a_far, Curve_end(a, !a_back), Curve_end(a, false)),
                                          std::make_tuple(b_far, Curve_end(b, !b_back), Curve_end(a, true))}) {
        auto& ends = ends_at[far];
        for (Curve_end& e : ends)
          if (e == was) e = now;
        std::sort(ends.begin(), ends.end());
        pending.insert(far);
      }
      if (is_closed(m_polylines[a])) forget(a);
    }
    std::size_t kept = 0;
    for (std::size_t c = 0; c < m_polylines.size(); ++c)
      if (!merged_away[c]) {
        if (kept != c) m_polylines[kept] = std::move(m_polylines[c]); // not onto itself: that would empty it
        m_types[kept++] = m_types[c];
      }
    m_polylines.resize(kept);
    m_types.resize(kept);
  }

  // Step 4.  Returns the number of curves removed.
  std::size_t remove_short_isolated()
  {
    std::map<std::array<double, 3>, std::size_t> end_count;
    for (const Polyline& p : m_polylines)
      if (!is_closed(p)) {
        ++end_count[key(p.front())];
        ++end_count[key(p.back())];
      }
    std::vector<Polyline> kept;
    std::vector<Feature_type> kept_types;
    std::size_t removed = 0;
    for (std::size_t c = 0; c < m_polylines.size(); ++c) {
      const Polyline& p = m_polylines[c];
      const bool isolated = is_closed(p) || (end_count[key(p.front())] == 1 && end_count[key(p.back())] == 1);
      if (isolated && polyline_length(p) < m_settings.minimum_length) {
        ++removed;
        continue;
      }
      kept.push_back(p);
      kept_types.push_back(m_types[c]);
    }
    m_polylines = std::move(kept);
    m_types = std::move(kept_types);
    return removed;
  }

  Chaining_settings m_settings;
  std::vector<Polyline> m_polylines;
  std::vector<Feature_type> m_types;
};

// The candidate points and a grid of them, of cell `radius`: what
// keep_junctions_on_surface() searches.  It does not depend on the curves,
// so that it can be built while the chainer runs.
template <class GT>
struct Candidate_grid
{
  std::vector<std::uint32_t> members;
  std::unique_ptr<const Point_grid<GT>> grid;

  template <class ConcurrencyTag>
  void build(const std::vector<typename GT::Point_3>& points, const std::vector<Feature_type>& candidates,
             double radius)
  {
    for (std::uint32_t i = 0; i < candidates.size(); ++i)
      if (candidates[i] != Feature_type::NONE) members.push_back(i);
    if (!members.empty()) grid = std::make_unique<const Point_grid<GT>>(points, members, radius, ConcurrencyTag());
  }
};

// Puts back on the surface the junctions that the chainer placed farther than
// `radius` from every candidate point: rays of nearly parallel or bending ends
// can meet in the air, and no corner lies where the cloud has no crease.  Such
// a junction moves to its nearest candidate, in every curve that shares it.
template <class GT>
std::size_t keep_junctions_on_surface(const std::vector<typename GT::Point_3>& points,
                                      const Candidate_grid<GT>& candidates, double radius,
                                      Feature_curve_network<GT>& curves)
{
  typedef typename GT::Point_3 Point_3;
  const std::vector<std::uint32_t>& members = candidates.members;
  if (members.empty() || curves.junctions.empty()) return 0;
  const Point_grid<GT>& grid = *candidates.grid;
  std::size_t moved = 0;
  for (Point_3& junction : curves.junctions) {
    bool near = false;
    grid.for_each_in_ball(junction, radius, [&](std::size_t) { near = true; });
    if (near) continue;
    double best = HUGE_VAL;
    std::uint32_t nearest = members.front();
    for (std::uint32_t i : members) {
      const double d = CGAL::to_double(CGAL::squared_distance(points[i], junction));
      if (d < best) best = d, nearest = i;
    }
    const Point_3 old = junction;
    junction = points[nearest];
    for (auto& polyline : curves.polylines) {
      if (polyline.front() == old) polyline.front() = junction;
      if (polyline.back() == old) polyline.back() = junction;
    }
    ++moved;
  }
  return moved;
}

// Phase 4 as detect_feature_curves() runs it, on the distinct points: the
// chainer, while the grid of the candidates is built, then the junctions put
// back on the surface.
template <class ConcurrencyTag, class GeomTraits>
void chain_on_surface(const std::vector<typename GeomTraits::Point_3>& points,
                      const std::vector<Feature_type>& candidates, const Detection_parameters& p,
                      Feature_curve_network<GeomTraits>& curves)
{
  Candidate_grid<GeomTraits> surface;
  run_together<ConcurrencyTag>(
    [&] { Curve_chainer<GeomTraits>(Chaining_settings::from(p)).run(curves); },
    [&] { surface.template build<ConcurrencyTag>(points, candidates, p.neighbor_radius); });
  keep_junctions_on_surface(points, surface, p.neighbor_radius, curves);
}

} // namespace internal

/*!
  \ingroup PkgFeatureCurvesAlgorithms
  Phase 4 on polylines alone: joins the polylines of `grow_feature_curves()`
  into a curve graph, as the call with the points below does, but for its last
  step (junctions put back on the surface), which needs the cloud.
  Two ends that face each other across a gap are bridged; three or more ends
  whose rays meet (a corner where creases meet) are moved to one junction
  point, the least-squares meeting point of their rays; with
  `join_t_junctions`, an end that points at the inside of another curve of its
  type is joined to it, and that curve is split there.  In the result, curves
  that meet share the identical point as an end point, and a closed curve has
  `front() == back()`.  An end joins only what lies within `maximum_gap_length`
  and inside its cone of half-angle `gap_cone_angle` around its tangent.

  \param curves the polylines to chain, modified in place
  \param np named parameters:
  \cgalNamedParamsBegin
    \cgalParamNBegin{neighbor_radius} \cgalParamDescription{omega, the unit of the defaults below;
      needed unless both `maximum_gap_length` and `minimum_curve_length` are given} \cgalParamNEnd
    \cgalParamNBegin{maximum_gap_length} \cgalParamDefault{4 omega} \cgalParamNEnd
    \cgalParamNBegin{gap_cone_angle} \cgalParamDescription{xi, degrees, in (0, 90)} \cgalParamDefault{30} \cgalParamNEnd
    \cgalParamNBegin{join_t_junctions} \cgalParamDefault{true} \cgalParamNEnd
    \cgalParamNBegin{minimum_curve_length}
      \cgalParamDescription{curves shorter than this that touch no other curve are dropped}
      \cgalParamDefault{3 omega}
    \cgalParamNEnd
  \cgalNamedParamsEnd
  \throws Invalid_input_error when a length is missing or out of range.
*/
template <class GeomTraits, class NP = CGAL::parameters::Default_named_parameters>
void chain_feature_curves(Feature_curve_network<GeomTraits>& curves,
                          const NP& np = CGAL::parameters::default_values())
{
  internal::check_chainable(curves);
  Detection_parameters p;
  const bool needs_omega = !internal::parameter_given(np, internal_np::maximum_gap_length) ||
                           !internal::parameter_given(np, internal_np::minimum_curve_length);
  if (needs_omega) {
    if (!internal::parameter_given(np, CGAL::internal_np::neighbor_radius))
      throw Invalid_input_error("chain_feature_curves needs neighbor_radius, or both maximum_gap_length "
                                "and minimum_curve_length");
    p.neighbor_radius = internal::resolve_neighbor_radius(np, 0.0, 0);
  }
  internal::resolve_chaining(np, p);
  internal::Curve_chainer<GeomTraits>(internal::Chaining_settings::from(p)).run(curves);
}


/*!
  \ingroup PkgFeatureCurvesAlgorithms
  Phase 4 with the parameters of `resolve_detection_parameters()`: joins the
  polylines of `grow_feature_curves()` into a curve graph, as
  `detect_feature_curves()` does, in these steps:
  1. ends that face each other across a gap are bridged; three or more ends
     whose rays meet (a corner where creases meet) move to one junction, the
     least-squares meeting point of their rays;
  2. with `parameters.join_t_junctions`, an end that points at the inside of
     another curve of its type is joined to it, and that curve is split there;
  3. two curves of one type that meet at a point where nothing else ends
     become one, and a curve whose ends meet is closed;
  4. curves shorter than `parameters.minimum_curve_length` that touch no other are dropped;
  5. a junction that lies farther than omega from every candidate point (rays
     of nearly parallel ends can meet in the air) moves onto the nearest
     candidate, in every curve that ends there.
  An end joins only what lies within `parameters.maximum_gap_length` and
  inside its cone of half-angle `parameters.gap_cone_angle` around its tangent.

  \tparam ConcurrencyTag `CGAL::Sequential_tag`, `CGAL::Parallel_tag` or
  `CGAL::Parallel_if_available_tag`; all give the same curves.
  \param points the input points
  \param candidates the output of `select_feature_candidates()` on `points`
  (the candidates of both types hold the surface of step 5)
  \param curves the output of `grow_feature_curves()`; taken by value, so that
  a caller that no longer needs it can move it in
  \param parameters the output of `resolve_detection_parameters()` on `points`
  \param np optional named parameters: `point_map`.
  \returns the curve graph: curves that meet share the identical point as an
  end point, and a closed curve has `front() == back()`; its
  `statistics.parameters` is `parameters`.
*/
template <class ConcurrencyTag = CGAL::Parallel_if_available_tag, class PointRange, class GeomTraits,
          class NP = CGAL::parameters::Default_named_parameters>
Feature_curve_network<GeomTraits>
chain_feature_curves(const PointRange& points, const std::vector<Feature_type>& candidates,
                     Feature_curve_network<GeomTraits> curves, const Detection_parameters& parameters,
                     const NP& np = CGAL::parameters::default_values())
{
  internal::check_chainable(curves);
  internal::check_chaining_parameters(parameters);
  internal::check_positive_length(parameters.neighbor_radius, "neighbor_radius");
  const auto input = internal::read_distinct_input<ConcurrencyTag>(points, np);
  const auto distinct_candidates = internal::on_distinct_points(candidates, input.input, "candidates");
  internal::chain_on_surface<ConcurrencyTag>(input.points(), distinct_candidates, parameters, curves);
  curves.statistics.parameters = parameters;
  return curves;
}

/*!
  \ingroup PkgFeatureCurvesAlgorithms
  Phase 4 with named parameters: as the call above with the parameters that
  `resolve_detection_parameters(points, np)` resolves (the scale is measured
  only when `neighbor_radius` is not given).

  \param points the input points
  \param candidates the output of `select_feature_candidates()` on `points`
  \param curves the output of `grow_feature_curves()`
  \param np optional named parameters: `point_map`, `neighbor_radius`,
  `maximum_gap_length`, `gap_cone_angle`, `join_t_junctions`,
  `minimum_curve_length`, as in `detect_feature_curves()`.
*/
template <class ConcurrencyTag = CGAL::Parallel_if_available_tag, class PointRange, class GeomTraits,
          class NP = CGAL::parameters::Default_named_parameters>
Feature_curve_network<GeomTraits>
chain_feature_curves(const PointRange& points, const std::vector<Feature_type>& candidates,
                     Feature_curve_network<GeomTraits> curves, const NP& np = CGAL::parameters::default_values())
{
  return chain_feature_curves<ConcurrencyTag>(points, candidates, std::move(curves),
                                              internal::resolve_for_phase<ConcurrencyTag>(points, np), np);
}

} // namespace Feature_curves
} // namespace CGAL

#endif // CGAL_FEATURE_CURVES_CHAIN_FEATURE_CURVES_H
