// SPDX-License-Identifier: GPL-3.0-or-later
// The parametric fit of a whole curve network: the polylines split and fitted,
// the junctions of its graph kept, re-estimated from the fitted segments, and
// the ends of the segments moved onto them.
#ifndef CGAL_FEATURE_CURVES_INTERNAL_PARAMETRIC_NETWORK_FIT_H
#define CGAL_FEATURE_CURVES_INTERNAL_PARAMETRIC_NETWORK_FIT_H

#include <CGAL/Feature_curves/Feature_curve_graph.h>
#include <CGAL/Feature_curves/internal/parametric/Corners.h>
#include <CGAL/Feature_curves/internal/parametric/Curvature_splits.h>
#include <CGAL/Feature_curves/internal/parametric/Fitted_segment.h>
#include <CGAL/Feature_curves/internal/parametric/Fitting_settings.h>
#include <CGAL/Feature_curves/internal/parametric/Jitter.h>
#include <CGAL/Feature_curves/internal/parametric/Junction_placement.h>
#include <CGAL/Feature_curves/internal/parametric/Piece_fit.h>
#include <CGAL/Feature_curves/internal/parametric/Polyline_pieces.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <map>
#include <utility>
#include <vector>

namespace CGAL {
namespace Feature_curves {
namespace internal {
namespace parametric {

struct Fitted_network
{
  std::vector<Fitted_segment> segments;
  std::vector<V3> junctions;
  std::vector<char> tangent; // per junction: a split where the curvature changes
};

inline bool is_closed(const std::vector<V3>& p) { return p.size() >= 3 && p.front() == p.back(); }

// The polylines without their consecutive duplicate vertices.
inline std::vector<std::vector<V3>> without_repeated_vertices(const std::vector<std::vector<V3>>& input)
{
  std::vector<std::vector<V3>> polylines;
  for (const std::vector<V3>& raw : input) {
    std::vector<V3> p;
    for (const V3& v : raw)
      if (p.empty() || !(v == p.back())) p.push_back(v);
    polylines.push_back(std::move(p));
  }
  return polylines;
}

// Whether break a comes before break b along an open polyline.
inline bool earlier_vertex(const Break& a, const Break& b) { return a.vertex < b.vertex; }

// The junctions of a network as its polylines are fitted.  The first are
// those of the network's graph (make_feature_curve_graph()), in its order and
// at its points: a polyline end, or a vertex that a polyline passes through,
// is at the junction that the graph gives it.  After them come the points
// where two or more polyline ends that the graph puts at no junction are the
// identical point (a closed loop's two ends count once: a network that does
// not list its junctions), numbered in the order of the polylines; the
// corners and splits found along the polylines are added after those.
class Network_junctions
{
public:
  // `input`: the polylines as the graph was made of them; `polylines`: the
  // same without their repeated vertices; `points`: the graph's junctions.
  Network_junctions(const std::vector<std::vector<V3>>& input, const std::vector<std::vector<V3>>& polylines,
                    const Feature_curve_graph& graph, const std::vector<V3>& points, Fitted_network& network)
    : network_(network), ends_(polylines.size(), {none, none}), passing_(polylines.size())
  {
    for (const V3& p : points) add(p, false);
    for (std::size_t k = 0; k < polylines.size(); ++k)
      for (std::size_t end = 0; end < 2; ++end)
        if (graph.curve_ends[k][end]) ends_[k][end] = *graph.curve_ends[k][end];
    add_passing(input, polylines, graph);
    add_shared_ends(polylines);
  }

  // The junction at the front (`back` false) or the back of polyline k, or `none`.
  std::size_t at(std::size_t k, bool back) const { return ends_[k][back]; }

  // The junctions that polyline k passes through, as fixed breaks in the order of its vertices.
  const Breaks& passing(std::size_t k) const { return passing_[k]; }

  // A new junction at p, `tangent` when it is a split where the curvature changes.
  std::size_t add(const V3& p, bool tangent)
  {
    network_.junctions.push_back(p);
    network_.tangent.push_back(tangent);
    return network_.junctions.size() - 1;
  }

private:
  typedef std::array<double, 3> Key;
  static Key key(const V3& p) { return {p.x(), p.y(), p.z()}; }

  // The graph's `THROUGH` incidences, their vertex indices moved from the
  // input polyline to the one without repeated vertices (where a repeated
  // vertex at the junction counts once, and an end is no passage).
  void add_passing(const std::vector<std::vector<V3>>& input, const std::vector<std::vector<V3>>& polylines,
                   const Feature_curve_graph& graph)
  {
    for (std::size_t j = 0; j < graph.junctions.size(); ++j)
      for (const Junction_incidence& i : graph.junctions[j].curves) {
        if (i.kind != Junction_incidence_kind::THROUGH) continue;
        const std::vector<V3>& raw = input[i.curve];
        std::size_t v = 0;
        for (std::size_t r = 1; r <= i.vertex; ++r) v += !(raw[r] == raw[r - 1]);
        Breaks& breaks = passing_[i.curve];
        const bool known = std::any_of(breaks.begin(), breaks.end(), [v](const Break& b) { return b.vertex == v; });
        if (v == 0 || v + 1 == polylines[i.curve].size() || known) continue;
        breaks.push_back(Break{v, false, true, false, j});
      }
    for (Breaks& breaks : passing_)
      std::sort(breaks.begin(), breaks.end(), earlier_vertex);
  }

  // A junction for each point where two or more ends that the graph puts at
  // no junction are.
  void add_shared_ends(const std::vector<std::vector<V3>>& polylines)
  {
    std::map<Key, std::size_t> count;
    for (std::size_t k = 0; k < polylines.size(); ++k) {
      if (ends_[k][0] == none) ++count[key(polylines[k].front())];
      if (ends_[k][1] == none && !is_closed(polylines[k])) ++count[key(polylines[k].back())];
    }
    std::map<Key, std::size_t> id;
    for (std::size_t k = 0; k < polylines.size(); ++k)
      for (std::size_t end = 0; end < 2; ++end) {
        const V3& p = end ? polylines[k].back() : polylines[k].front();
        if (ends_[k][end] != none || count[key(p)] < 2) continue;
        const auto found = id.emplace(key(p), network_.junctions.size());
        if (found.second) add(p, false);
        ends_[k][end] = found.first->second;
      }
  }

  Fitted_network& network_;
  std::vector<std::array<std::size_t, 2>> ends_;
  std::vector<Breaks> passing_;
};

// The jitter of each polyline (fitting_jitter), a closed loop's last vertex
// not repeated.
inline std::vector<Polyline_jitter> network_jitter(const std::vector<std::vector<V3>>& polylines)
{
  std::vector<std::vector<V3>> vertices;
  std::vector<char> cyclic;
  for (const std::vector<V3>& p : polylines) {
    vertices.push_back(is_closed(p) ? std::vector<V3>(p.begin(), p.end() - 1) : p);
    cyclic.push_back(is_closed(p));
  }
  return fitting_jitter(vertices, cyclic);
}

// The junctions that a polyline passes through (fixed breaks, in order) and
// its corners, where no such junction is, in the order of its vertices.
inline Breaks passing_and_corners(const Breaks& passing, const std::vector<std::size_t>& corners)
{
  Breaks breaks = passing;
  for (std::size_t corner : corners) {
    const auto at = [corner](const Break& b) { return b.vertex == corner; };
    if (std::none_of(passing.begin(), passing.end(), at)) breaks.push_back(Break{corner, true, true, false});
  }
  std::sort(breaks.begin(), breaks.end(), earlier_vertex);
  return breaks;
}

// An open polyline: split at the junctions it passes through and at its
// corners, unless it is one line or one arc as a whole (it then has no
// corner worth the name), and fitted between its breaks; the breaks along it
// that are no junction of the network become new junctions.
inline void fit_open_polyline(const std::vector<V3>& p, std::size_t k, const Fitting_settings& s,
                              Network_junctions& junctions, Fitted_network& result)
{
  const std::size_t front = junctions.at(k, false), back = junctions.at(k, true);
  Piece whole;
  whole.points = p;
  whole.fixed_source = front != none;
  whole.fixed_target = back != none;
  Fitted_segment simple;
  std::vector<std::size_t> corners;
  if (!fit_line_piece(whole, s, simple) && !fit_arc_piece(whole, false, s, simple)) corners = find_corners(p, false, s);
  Breaks breaks = passing_and_corners(junctions.passing(k), corners);
  breaks.insert(breaks.begin(), Break{0, false, front != none, false, front});
  breaks.push_back(Break{p.size() - 1, false, back != none, false, back});
  std::vector<Fitted_segment> fitted = fit_between_breaks(p, false, breaks, k, s);
  std::vector<std::size_t> ids(breaks.size());
  ids.front() = front;
  ids.back() = back;
  for (std::size_t b = 1; b + 1 < breaks.size(); ++b)
    ids[b] = breaks[b].junction != none ? breaks[b].junction : junctions.add(p[breaks[b].vertex], breaks[b].smooth);
  for (std::size_t b = 0; b < fitted.size(); ++b) {
    fitted[b].source_junction = ids[b];
    fitted[b].target_junction = ids[b + 1];
    result.segments.push_back(std::move(fitted[b]));
  }
}

// The breaks where a closed loop of vertices `loop` opens: the junctions it
// passes through, its corners, its first vertex if junction `front` is
// there (`none` if none is), and two breaks at least (the second at the
// vertex farthest from the first), every one a junction.
inline Breaks loop_openings(const std::vector<V3>& loop, std::size_t front, const Breaks& passing,
                            const Fitting_settings& s)
{
  Breaks breaks = passing_and_corners(passing, find_corners(loop, true, s));
  if (front != none) {
    if (!breaks.empty() && breaks.front().vertex == 0) breaks.front() = Break{0, false, true, false, front};
    else breaks.insert(breaks.begin(), Break{0, false, true, false, front});
  }
  if (breaks.empty()) breaks.push_back(Break{0, false, true, false});
  if (breaks.size() == 1) {
    std::size_t far = breaks[0].vertex;
    for (std::size_t i = 0; i < loop.size(); ++i)
      if ((loop[i] - loop[breaks[0].vertex]).norm() > (loop[far] - loop[breaks[0].vertex]).norm()) far = i;
    const bool after = far > breaks[0].vertex;
    breaks.insert(after ? breaks.end() : breaks.begin(), Break{far, false, true, false});
  }
  return breaks;
}

// A closed polyline: a full circle when it is one and it is at no junction;
// otherwise opened (loop_openings) and fitted between its breaks.
inline void fit_closed_polyline(const std::vector<V3>& p, std::size_t k, const Fitting_settings& s,
                                Network_junctions& junctions, Fitted_network& result)
{
  const std::vector<V3> loop(p.begin(), p.end() - 1);
  const std::size_t front = junctions.at(k, false);
  if (front == none && junctions.passing(k).empty()) {
    Fitted_segment circle;
    circle.polyline = k;
    circle.points = loop;
    Piece piece;
    piece.points = loop;
    if (fit_arc_piece(piece, true, s, circle)) {
      result.segments.push_back(std::move(circle));
      return;
    }
  }
  Breaks breaks = loop_openings(loop, front, junctions.passing(k), s);
  std::vector<Fitted_segment> fitted = fit_between_breaks(loop, true, breaks, k, s);
  std::vector<std::size_t> ids;
  for (const Break& b : breaks) ids.push_back(b.junction != none ? b.junction : junctions.add(loop[b.vertex], b.smooth));
  for (std::size_t b = 0; b < fitted.size(); ++b) {
    fitted[b].source_junction = ids[b];
    fitted[b].target_junction = ids[(b + 1) % breaks.size()];
    result.segments.push_back(std::move(fitted[b]));
  }
}

// Each junction re-estimated from the fitted primitives that meet there
// (meeting_point); a split where the curvature changes, between two
// segments, at their tangent point when that is near.
inline void place_junctions(Fitted_network& result, const Fitting_settings& settings)
{
  std::vector<std::vector<const Fitted_segment*>> incident(result.junctions.size());
  for (const Fitted_segment& f : result.segments) {
    if (f.source_junction != none) incident[f.source_junction].push_back(&f);
    if (f.target_junction != none) incident[f.target_junction].push_back(&f);
  }
  std::vector<V3> moved(result.junctions.size());
  for (std::size_t j = 0; j < result.junctions.size(); ++j) {
    moved[j] = incident[j].empty() ? result.junctions[j] : meeting_point(incident[j], result.junctions[j], settings);
    V3 x;
    if (result.tangent[j] && incident[j].size() == 2 &&
        tangent_point(incident[j][0]->primitive, incident[j][1]->primitive, result.junctions[j], x) &&
        (x - result.junctions[j]).norm() <= tangent_reach * settings.tolerance)
      moved[j] = x;
  }
  result.junctions = moved;
}

// The ends of every segment moved onto its junctions (move_ends, with the
// jitter of its polyline), then its error measured both ways: from the
// vertices (outliers excepted) to it, and from it to the polyline of the
// vertices.
inline void move_segment_ends(Fitted_network& result, const Fitting_settings& settings,
                              const std::vector<Polyline_jitter>& jitter)
{
  for (Fitted_segment& f : result.segments) {
    const V3 source = f.source_junction != none ? result.junctions[f.source_junction] : f.primitive.source;
    const V3 target = f.target_junction != none ? result.junctions[f.target_junction] : f.primitive.target;
    move_ends(f, source, target, polyline_settings(settings, jitter[f.polyline]));
    const bool full_circle = f.primitive.kind == Kind::arc && f.primitive.source == f.primitive.target;
    f.error = two_sided_error(f.primitive, f.points, f.inlier, full_circle, settings.spacing);
  }
}

// Fits the polylines (each with at least two distinct vertices, consecutive
// duplicates allowed) of a network of graph `graph`, whose junctions are at
// `points`.  The graph's junctions are the first junctions of the result,
// in its order (Network_junctions); polyline ends that the graph puts at no
// junction and that are the identical point become one junction, and so do
// the corners where a polyline is split; the junctions are then
// re-estimated from the fitted segments and every segment's ends moved onto
// them, so that the segments of one junction share its point.
inline Fitted_network fit_network(const std::vector<std::vector<V3>>& input, const Feature_curve_graph& graph,
                                  const std::vector<V3>& points, const Fitting_settings& settings)
{
  Fitted_network result;
  const std::vector<std::vector<V3>> polylines = without_repeated_vertices(input);
  Network_junctions junctions(input, polylines, graph, points, result);
  const std::vector<Polyline_jitter> jitter = network_jitter(polylines);
  for (std::size_t k = 0; k < polylines.size(); ++k) {
    const Fitting_settings s = polyline_settings(settings, jitter[k]);
    if (is_closed(polylines[k])) fit_closed_polyline(polylines[k], k, s, junctions, result);
    else fit_open_polyline(polylines[k], k, s, junctions, result);
  }
  place_junctions(result, settings);
  move_segment_ends(result, settings, jitter);
  return result;
}

} // namespace parametric
} // namespace internal
} // namespace Feature_curves
} // namespace CGAL

#endif // CGAL_FEATURE_CURVES_INTERNAL_PARAMETRIC_NETWORK_FIT_H
