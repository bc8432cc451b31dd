// Phase 4: the junction-aware chainer.
#ifndef CGAL_FEATURE_CURVES_CHAIN_FEATURE_CURVES_H
#define CGAL_FEATURE_CURVES_CHAIN_FEATURE_CURVES_H

#include <CGAL/Kernel/global_functions.h>
#include <CGAL/Feature_curves/Feature_curve_network.h>
#include <CGAL/Feature_curves/Invalid_input_error.h>
#include <CGAL/Feature_curves/internal/Default_parameters.h>
#include <CGAL/Feature_curves/internal/Input_points.h>
#include <CGAL/Feature_curves/internal/Point_grid.h>
#include <CGAL/Feature_curves/parameters.h>
#include <CGAL/Feature_curves/internal/chaining/End_geometry.h>
#include <CGAL/Feature_curves/internal/chaining/End_index.h>
#include <CGAL/Feature_curves/internal/chaining/Join_ends.h>
#include <CGAL/Feature_curves/internal/chaining/Polylines.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <map>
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

  template <class NP>
  static Chaining_settings from(const NP& np, double omega)
  {
    Chaining_settings s;
    s.maximum_gap = length_parameter(np, internal_np::maximum_gap_length,
                                     Default_parameters::maximum_gap_factor * omega, "maximum_gap_length");
    const double xi = parameter_value(np, internal_np::gap_cone_angle, Default_parameters::gap_cone_angle_degrees);
    if (!(xi > 0 && xi < 90)) throw Invalid_input_error("gap_cone_angle must be in (0, 90) degrees");
    s.cone_cosine = std::cos(xi * 3.14159265358979323846 / 180.0);
    s.join_t_junctions = parameter_value(np, internal_np::join_t_junctions, true);
    s.minimum_length = parameter_value(np, internal_np::minimum_curve_length,
                                       Default_parameters::minimum_curve_length_factor * omega);
    if (!(s.minimum_length >= 0) || !std::isfinite(s.minimum_length))
      throw Invalid_input_error("minimum_curve_length must be a non-negative finite length");
    return s;
  }
};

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

  explicit Curve_chainer(const Chaining_settings& settings)
    : m_settings(settings), m_geometry(settings.maximum_gap, settings.cone_cosine)
  {}

  void run(Feature_curve_network<GeomTraits>& network)
  {
    m_curves = Feature_curve_network<GeomTraits>();
    for (std::size_t i = 0; i < network.polylines.size(); ++i)
      if (network.polylines[i].size() >= 2) {
        m_curves.polylines.push_back(network.polylines[i]);
        m_curves.types.push_back(network.types[i]);
      }
    Detection_statistics& stats = network.statistics;
    stats.gaps_bridged = chaining::End_joiner<GeomTraits>(m_curves, m_geometry).run();
    stats.t_junctions = m_settings.join_t_junctions ? join_t_junctions() : 0;
    merge_through_points();
    stats.short_curves_removed = remove_short_isolated();
    network.polylines = std::move(m_curves.polylines);
    network.types = std::move(m_curves.types);
    network.junctions = junctions(network.polylines);
  }

  // Points where three or more curve ends meet, a closed curve bringing two
  // to its closing point: a curve that ends there branches off the loop.
  static std::vector<Point_3> junctions(const std::vector<Polyline>& polylines)
  {
    return End_index(polylines).junctions();
  }

private:
  typedef chaining::End<GeomTraits> End;
  typedef chaining::End_index<GeomTraits> End_index;
  typedef chaining::Chaining_rules Rules;

  static std::array<double, 3> key(const Point_3& p) { return chaining::point_key(p); }
  static double length(const Vector_3& v) { return chaining::vector_length(v); }
  static bool is_closed(const Polyline& p) { return chaining::is_closed_polyline(p); }
  static double polyline_length(const Polyline& p) { return chaining::polyline_length(p); }

  void move_end(std::size_t curve, bool at_back, const Point_3& target)
  {
    chaining::move_polyline_end(m_curves.polylines[curve], at_back, target, m_settings.maximum_gap);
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
    const End_index ends_before(m_curves.polylines);

    std::vector<Point_3> vertices;
    std::vector<std::pair<std::uint32_t, std::uint32_t>> owner; // (curve, vertex)
    for (std::size_t c = 0; c < m_curves.polylines.size(); ++c)
      for (std::size_t v = 0; v < m_curves.polylines[c].size(); ++v) {
        vertices.push_back(m_curves.polylines[c][v]);
        owner.emplace_back(std::uint32_t(c), std::uint32_t(v));
      }
    double longest_segment = 0;
    for (const Polyline& p : m_curves.polylines)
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
        const Polyline& target = m_curves.polylines[c];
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
    for (const End& e : m_geometry.free_ends(m_curves.polylines)) {
      // A piece shorter than the gap it would bridge is no evidence of a branch.
      if (ends_before.degree_at(e.point) != 1 || polyline_length(m_curves.polylines[e.curve]) < m_settings.maximum_gap)
        continue;
      Split found{0, 0, 0, e.point, e.point};
      auto accept = [&](std::size_t c, std::size_t v, const Point_3& x) {
        return m_curves.types[c] == m_curves.types[e.curve] && (c != e.curve || far_along_curve(e, v)) &&
               m_geometry.in_cone(e, x);
      };
      if (nearest_inside(e.point, m_settings.maximum_gap, accept, found)) splits.push_back(found);
    }
    // A junction of step 1 that lies on a curve passing through it: the ends
    // met where that curve runs, so it is split there and joins them.  Not
    // the closing point of a loop: the loop could not follow its ends there.
    for (std::size_t id = 0; id < ends_before.size(); ++id) {
      if (ends_before.degree(id) < 2 || ends_before.is_closing_point(id)) continue;
      const Point_3 junction = ends_before.point(id);
      Split found{0, 0, 0, junction, junction};
      auto accept = [&](std::size_t c, std::size_t, const Point_3&) {
        return !(m_curves.polylines[c].front() == junction || m_curves.polylines[c].back() == junction);
      };
      if (nearest_inside(junction, Rules::junction_on_curve * m_settings.maximum_gap, accept, found))
        splits.push_back(found);
    }
    return apply_splits(splits, ends_before);
  }

  // For a T onto the curve's own body: the target vertex must be far from the
  // end along the curve (else it is the curve's own tail).
  bool far_along_curve(const End& e, std::size_t vertex) const
  {
    const Polyline& p = m_curves.polylines[e.curve];
    double along = 0;
    if (e.at_back)
      for (std::size_t i = vertex + 1; i + 1 < p.size(); ++i) along += length(p[i + 1] - p[i]);
    else
      for (std::size_t i = 0; i < vertex; ++i) along += length(p[i + 1] - p[i]);
    return along > Rules::far_along_curve * m_settings.maximum_gap;
  }

  // Cuts the target curves and moves the ends at each split's tip onto its
  // point.  Returns the number of T-junctions made.
  // `ends_before`: the index of the curves before the cuts.
  std::size_t apply_splits(std::vector<Split>& splits, const End_index& ends_before)
  {
    // Targets on one curve closer than this share a single junction (several
    // ends meeting it at about the same place).  A lone target stays at the
    // foot of its end, not at the nearest vertex: vertices of a noisy curve
    // can lie several spacings apart.
    const double merge_distance = Rules::t_target_merge * m_settings.maximum_gap;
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
      const Polyline& p = m_curves.polylines[sorted[first].curve];
      const bool others_at_closing_point = is_closed(p) && ends_before.degree_at(p.front()) > 2;
      split_curve(sorted[first].curve, sorted, first, last, others_at_closing_point);
      first = last;
    }

    // The ends at each tip, found again once curves are cut (a tip is a free
    // end or a junction of step 1, never a cut point).
    const End_index ends_at_tip(m_curves.polylines);
    for (const Split& s : sorted) {
      const std::size_t id = ends_at_tip.find(s.tip);
      if (id == ends_at_tip.size()) continue;
      for (const auto& [curve, at_back] : ends_at_tip.open_ends(id)) move_end(curve, at_back, s.point);
    }
    return sorted.size();
  }

  // Cuts a curve at the split points [first, last), sorted along it.  A
  // closed curve is also cut at its closing point when other curves end
  // there (`keep_closing_cut`): that point stays a junction.
  void split_curve(std::size_t curve, const std::vector<Split>& splits, std::size_t first, std::size_t last,
                   bool keep_closing_cut)
  {
    const Polyline original = m_curves.polylines[curve];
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
    m_curves.polylines[curve] = pieces[0];
    for (std::size_t i = 1; i < pieces.size(); ++i) {
      m_curves.polylines.push_back(pieces[i]);
      m_curves.types.push_back(m_curves.types[curve]);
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
    return CGAL::to_double((p + s * seg - x).squared_length()) <=
           Rules::on_segment_squared_fraction * l2 + Rules::on_segment_squared_floor;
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
    typedef typename End_index::Curve_end Curve_end; // (curve, at back), fronts before backs
    // The ends at each point, and the closing points of loops: two curves
    // ending there branch off the loop and are not one curve through it.
    End_index ends_at(m_curves.polylines);
    std::set<std::size_t> pending; // points, in increasing order
    for (std::size_t id = 0; id < ends_at.size(); ++id) pending.insert(pending.end(), id);
    std::vector<char> merged_away(m_curves.polylines.size(), 0);
    auto forget = [&](std::size_t c) { // c closed: its ends no longer count
      const std::size_t front = ends_at.find(m_curves.polylines[c].front());
      const std::size_t back = ends_at.find(m_curves.polylines[c].back());
      ends_at.add_closed_curve(front);
      for (std::size_t id : {front, back}) {
        auto& list = ends_at.open_ends(id);
        list.erase(std::remove_if(list.begin(), list.end(), [&](const Curve_end& e) { return e.first == c; }),
                   list.end());
        pending.insert(id);
      }
    };
    while (!pending.empty()) {
      const std::size_t at = *pending.begin();
      pending.erase(pending.begin());
      std::vector<Curve_end>& list = ends_at.open_ends(at);
      if (list.size() != 2 || ends_at.is_closing_point(at)) continue;
      const auto [a, a_back] = list[0];
      const auto [b, b_back] = list[1];
      if (a == b) { // both ends of one curve: close it
        Polyline& p = m_curves.polylines[a];
        p.back() = p.front();
        list.clear();
        if (is_closed(p)) forget(a);
        continue;
      }
      if (m_curves.types[a] != m_curves.types[b]) continue;
      const std::size_t a_far = ends_at.find(a_back ? m_curves.polylines[a].front() : m_curves.polylines[a].back());
      const std::size_t b_far = ends_at.find(b_back ? m_curves.polylines[b].front() : m_curves.polylines[b].back());
      Polyline first = std::move(m_curves.polylines[a]), second = std::move(m_curves.polylines[b]);
      if (!a_back) std::reverse(first.begin(), first.end());
      if (b_back) std::reverse(second.begin(), second.end());
      first.insert(first.end(), second.begin() + 1, second.end());
      m_curves.polylines[a] = std::move(first);
      merged_away[b] = 1;
      list.clear();
      // a's far end is now its front, b's far end its back.
      for (const auto& [far, was, now] : {std::make_tuple(a_far, Curve_end(a, !a_back), Curve_end(a, false)),
                                          std::make_tuple(b_far, Curve_end(b, !b_back), Curve_end(a, true))}) {
        auto& ends = ends_at.open_ends(far);
        for (Curve_end& e : ends)
          if (e == was) e = now;
        std::sort(ends.begin(), ends.end());
        pending.insert(far);
      }
      if (is_closed(m_curves.polylines[a])) forget(a);
    }
    std::size_t kept = 0;
    for (std::size_t c = 0; c < m_curves.polylines.size(); ++c)
      if (!merged_away[c]) {
        // Not onto itself: that would empty it.
        if (kept != c) m_curves.polylines[kept] = std::move(m_curves.polylines[c]);
        m_curves.types[kept++] = m_curves.types[c];
      }
    m_curves.polylines.resize(kept);
    m_curves.types.resize(kept);
  }

  // Step 4.  Returns the number of curves removed.
  std::size_t remove_short_isolated()
  {
    const End_index ends(m_curves.polylines);
    std::vector<Polyline> kept;
    std::vector<Feature_type> kept_types;
    std::size_t removed = 0;
    for (std::size_t c = 0; c < m_curves.polylines.size(); ++c) {
      const Polyline& p = m_curves.polylines[c];
      const bool isolated = is_closed(p) || (ends.open_degree_at(p.front()) == 1 && ends.open_degree_at(p.back()) == 1);
      if (isolated && polyline_length(p) < m_settings.minimum_length) {
        ++removed;
        continue;
      }
      kept.push_back(p);
      kept_types.push_back(m_curves.types[c]);
    }
    m_curves.polylines = std::move(kept);
    m_curves.types = std::move(kept_types);
    return removed;
  }

  Chaining_settings m_settings;
  chaining::End_geometry<GeomTraits> m_geometry;
  Feature_curve_network<GeomTraits> m_curves;
};

} // namespace internal

/*!
  \ingroup PkgFeatureCurvesAlgorithms
  Phase 4: joins the polylines of `grow_feature_curves()` into a curve graph.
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
  if (curves.types.size() != curves.polylines.size())
    throw Invalid_input_error("chain_feature_curves: one type per polyline is needed");
  double omega = 0;
  const bool needs_omega = !internal::parameter_given(np, internal_np::maximum_gap_length) ||
                           !internal::parameter_given(np, internal_np::minimum_curve_length);
  if (needs_omega) {
    if (!internal::parameter_given(np, CGAL::internal_np::neighbor_radius))
      throw Invalid_input_error("chain_feature_curves needs neighbor_radius, or both maximum_gap_length "
                                "and minimum_curve_length");
    omega = internal::neighbor_radius(np, 0.0);
  }
  for (const auto& polyline : curves.polylines)
    for (const auto& p : polyline)
      if (!internal::is_finite_point(p)) throw Invalid_input_error("a polyline has a non-finite vertex");
  internal::Curve_chainer<GeomTraits>(internal::Chaining_settings::from(np, omega)).run(curves);
}

} // namespace Feature_curves
} // namespace CGAL

#endif // CGAL_FEATURE_CURVES_CHAIN_FEATURE_CURVES_H
