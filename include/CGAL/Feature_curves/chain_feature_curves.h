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
#include <CGAL/Feature_curves/internal/chaining/T_junctions.h>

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
    stats.t_junctions = m_settings.join_t_junctions ? chaining::T_joiner<GeomTraits>(m_curves, m_geometry).run() : 0;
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
  typedef chaining::End_index<GeomTraits> End_index;

  static bool is_closed(const Polyline& p) { return chaining::is_closed_polyline(p); }
  static double polyline_length(const Polyline& p) { return chaining::polyline_length(p); }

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
