// The parametric fit of a whole curve network: the polylines split and fitted,
// their junctions kept, re-estimated from the fitted segments, and the ends of
// the segments moved onto them.
#ifndef CGAL_FEATURE_CURVES_INTERNAL_PARAMETRIC_NETWORK_FIT_H
#define CGAL_FEATURE_CURVES_INTERNAL_PARAMETRIC_NETWORK_FIT_H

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
#include <vector>

namespace CGAL {
namespace Feature_curves {
namespace internal {
namespace parametric {

// The whole network.

struct Fitted_network
{
  std::vector<Fitted_segment> segments;
  std::vector<V3> junctions;
  std::vector<char> tangent; // per junction: a split where the curvature changes
};

inline std::array<double, 3> key(const V3& p) { return {p.x(), p.y(), p.z()}; }

// Fits the polylines (each with at least two distinct vertices, consecutive
// duplicates allowed).  Polyline ends that are the identical point become one
// junction, and so do the corners where a polyline is split; the junctions
// are then re-estimated from the fitted segments and every segment's ends
// moved onto them, so that the segments of one junction share its point.
inline Fitted_network fit_network(const std::vector<std::vector<V3>>& input, const Fitting_settings& settings)
{
  Fitted_network result;
  std::vector<std::vector<V3>> polylines;
  for (const std::vector<V3>& raw : input) {
    std::vector<V3> p;
    for (const V3& v : raw)
      if (p.empty() || !(v == p.back())) p.push_back(v);
    polylines.push_back(std::move(p));
  }
  auto closed = [](const std::vector<V3>& p) { return p.size() >= 3 && p.front() == p.back(); };

  // Ends of polylines: a point is a junction when two ends are at it (a
  // closed loop's two ends count once).
  std::map<std::array<double, 3>, std::size_t> ends;
  for (const std::vector<V3>& p : polylines) {
    ++ends[key(p.front())];
    if (!closed(p)) ++ends[key(p.back())];
  }
  std::map<std::array<double, 3>, std::size_t> junction_id;
  auto junction_at = [&](const V3& p) -> std::size_t {
    const auto e = ends.find(key(p));
    if (e == ends.end() || e->second < 2) return none;
    const auto found = junction_id.find(key(p));
    if (found != junction_id.end()) return found->second;
    junction_id.emplace(key(p), result.junctions.size());
    result.junctions.push_back(p);
    result.tangent.push_back(0);
    return result.junctions.size() - 1;
  };
  for (const std::vector<V3>& p : polylines) {
    junction_at(p.front());
    junction_at(p.back());
  }
  auto new_junction = [&](const V3& p, bool tangent) {
    result.junctions.push_back(p);
    result.tangent.resize(result.junctions.size(), 0);
    result.tangent.back() = tangent;
    return result.junctions.size() - 1;
  };

  std::vector<Polyline_jitter> jitter;
  {
    std::vector<std::vector<V3>> vertices; // a closed loop's last vertex not repeated
    std::vector<char> cyclic;
    for (const std::vector<V3>& p : polylines) {
      vertices.push_back(closed(p) ? std::vector<V3>(p.begin(), p.end() - 1) : p);
      cyclic.push_back(closed(p));
    }
    jitter = fitting_jitter(vertices, cyclic);
  }

  for (std::size_t k = 0; k < polylines.size(); ++k) {
    const std::vector<V3>& p = polylines[k];
    const Fitting_settings s = polyline_settings(settings, jitter[k]);
    std::vector<char> smooth;
    if (!closed(p)) {
      // A polyline that is one line or one arc has no corner worth the name.
      Piece whole;
      whole.points = p;
      whole.fixed_source = junction_at(p.front()) != none;
      whole.fixed_target = junction_at(p.back()) != none;
      Fitted_segment simple;
      std::vector<std::size_t> breaks;
      if (!fit_line_piece(whole, s, simple) && !fit_arc_piece(whole, false, s, simple))
        breaks = find_corners(p, false, s);
      std::vector<char> corner(breaks.size(), 1), fixed(breaks.size(), 1);
      breaks.insert(breaks.begin(), 0);
      breaks.push_back(p.size() - 1);
      corner.insert(corner.begin(), 0);
      corner.push_back(0);
      fixed.insert(fixed.begin(), junction_at(p.front()) != none);
      fixed.push_back(junction_at(p.back()) != none);
      std::vector<Fitted_segment> fitted = fit_between_breaks(p, false, breaks, corner, fixed, smooth, k, s);
      std::vector<std::size_t> ids(breaks.size());
      ids.front() = junction_at(p.front());
      ids.back() = junction_at(p.back());
      for (std::size_t b = 1; b + 1 < breaks.size(); ++b) ids[b] = new_junction(p[breaks[b]], smooth[b]);
      for (std::size_t b = 0; b < fitted.size(); ++b) {
        fitted[b].source_junction = ids[b];
        fitted[b].target_junction = ids[b + 1];
        result.segments.push_back(std::move(fitted[b]));
      }
      continue;
    }
    // A closed loop: a full circle when it is one and nothing else ends on it.
    const std::vector<V3> loop(p.begin(), p.end() - 1);
    const std::size_t front_junction = junction_at(p.front());
    if (front_junction == none) {
      Fitted_segment circle;
      circle.polyline = k;
      circle.points = loop;
      Piece piece;
      piece.points = loop;
      if (fit_arc_piece(piece, true, s, circle)) {
        result.segments.push_back(std::move(circle));
        continue;
      }
    }
    // Otherwise it opens at its corners, at its first vertex if other curves
    // end there, and at two vertices at least (the second the farthest from
    // the first).
    std::vector<std::size_t> breaks = find_corners(loop, true, s);
    std::vector<char> corner(breaks.size(), 1);
    if (front_junction != none && std::find(breaks.begin(), breaks.end(), 0) == breaks.end()) {
      breaks.insert(breaks.begin(), 0);
      corner.insert(corner.begin(), 0);
    }
    if (breaks.empty()) {
      breaks.push_back(0);
      corner.push_back(0);
    }
    if (breaks.size() == 1) {
      std::size_t far = breaks[0];
      for (std::size_t i = 0; i < loop.size(); ++i)
        if ((loop[i] - loop[breaks[0]]).norm() > (loop[far] - loop[breaks[0]]).norm()) far = i;
      const bool after = far > breaks[0];
      breaks.insert(after ? breaks.end() : breaks.begin(), far);
      corner.insert(after ? corner.end() : corner.begin(), 0);
    }
    std::vector<char> fixed(breaks.size(), 1);
    std::vector<Fitted_segment> fitted = fit_between_breaks(loop, true, breaks, corner, fixed, smooth, k, s);
    std::vector<std::size_t> ids;
    for (std::size_t b = 0; b < breaks.size(); ++b)
      ids.push_back(breaks[b] == 0 && front_junction != none ? front_junction : new_junction(loop[breaks[b]], smooth[b]));
    for (std::size_t b = 0; b < fitted.size(); ++b) {
      fitted[b].source_junction = ids[b];
      fitted[b].target_junction = ids[(b + 1) % breaks.size()];
      result.segments.push_back(std::move(fitted[b]));
    }
  }

  // Junctions re-estimated from the fitted primitives.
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
  for (Fitted_segment& f : result.segments) {
    const V3 source = f.source_junction != none ? result.junctions[f.source_junction] : f.primitive.source;
    const V3 target = f.target_junction != none ? result.junctions[f.target_junction] : f.primitive.target;
    move_ends(f, source, target, polyline_settings(settings, jitter[f.polyline]));
    // The error of the final segment, both ways: from the vertices (outliers
    // excepted) to it, and from it to the polyline of the vertices.
    const bool full_circle = f.primitive.kind == Kind::arc && f.primitive.source == f.primitive.target;
    f.error = two_sided_error(f.primitive, f.points, f.inlier, full_circle, settings.spacing);
  }
  return result;
}

} // namespace parametric
} // namespace internal
} // namespace Feature_curves
} // namespace CGAL

#endif // CGAL_FEATURE_CURVES_INTERNAL_PARAMETRIC_NETWORK_FIT_H
