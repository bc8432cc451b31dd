// SPDX-License-Identifier: GPL-3.0-or-later
// Cutting curves where other curves' ends join their inside (step 2 of the
// chainer, after T_junctions.h has found where).
#ifndef CGAL_FEATURE_CURVES_INTERNAL_CHAINING_SPLIT_CURVES_H
#define CGAL_FEATURE_CURVES_INTERNAL_CHAINING_SPLIT_CURVES_H

#include <CGAL/Feature_curves/Feature_curve_network.h>
#include <CGAL/Feature_curves/internal/chaining/Chaining_rules.h>
#include <CGAL/Feature_curves/internal/chaining/End_index.h>
#include <CGAL/Feature_curves/internal/chaining/Polylines.h>

#include <algorithm>
#include <cstddef>
#include <numeric>
#include <set>
#include <tuple>
#include <vector>

namespace CGAL {
namespace Feature_curves {
namespace internal {
namespace chaining {

// A cut of curve `curve` at `point` (on its segment [segment, segment + 1],
// at `parameter` along it), to which the ends now at `tip` move.
template <class GeomTraits>
struct Split
{
  typedef typename GeomTraits::Point_3 Point_3;

  std::size_t curve, segment;
  double parameter;
  Point_3 point, tip;
};

// Whether `x` lies on the segment [p, q] (to the numerical tolerance of
// Chaining_rules); its end points always do.
template <class Point_3>
bool on_segment(const Point_3& p, const Point_3& q, const Point_3& x)
{
  if (x == p || x == q) return true;
  const auto seg = q - p;
  const double l2 = CGAL::to_double(seg.squared_length());
  if (!(l2 > 0)) return false;
  const double s = CGAL::to_double((x - p) * seg) / l2;
  if (s < 0 || s > 1) return false;
  return CGAL::to_double((p + s * seg - x).squared_length()) <=
         Chaining_rules::on_segment_squared_fraction * l2 + Chaining_rules::on_segment_squared_floor;
}

// Applies the splits of `curves`: cuts the target curves, then moves the
// ends at each split's tip onto its point.
template <class GeomTraits>
class Curve_splitter
{
public:
  typedef typename GeomTraits::Point_3 Point_3;
  typedef std::vector<Point_3> Polyline;
  typedef chaining::Split<GeomTraits> Split;

  // `ends`: the index of the curves before the cuts.
  Curve_splitter(Feature_curve_network<GeomTraits>& curves, const End_index<GeomTraits>& ends, double maximum_gap)
    : m_curves(curves), m_ends(ends), m_gap(maximum_gap)
  {}

  // Returns the number of T-junctions made.
  std::size_t run(const std::vector<Split>& splits)
  {
    const std::vector<Split> sorted = along_curves(not_on_moving_tips(splits));
    cut_curves(sorted);
    move_tips(sorted);
    return sorted.size();
  }

  // Cuts curve `curve` at the split points [first, last) of `splits`, sorted
  // along it.  A closed curve cut somewhere opens there, its first and last
  // pieces joined through the old closing point, unless `keep_closing_cut`
  // (other curves end there: that point stays a junction).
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
    if (is_closed_polyline(original) && pieces.size() >= 2 && !keep_closing_cut) {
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

private:
  // A split whose point is the tip of a moving end would be left behind by it.
  static std::vector<Split> not_on_moving_tips(const std::vector<Split>& splits)
  {
    std::set<Point_key> moving;
    for (const Split& s : splits) moving.insert(point_key(s.tip));
    std::vector<Split> kept;
    for (const Split& s : splits)
      if (!moving.count(point_key(s.point))) kept.push_back(s);
    return kept;
  }

  // The splits sorted along each curve, curves in order.  Points on one
  // curve within Chaining_rules::t_target_merge gaps of the previous one
  // share its point (several ends meeting the curve at about the same place);
  // a lone point stays at the foot of its end, not at the nearest vertex:
  // the vertices of a noisy curve can lie several spacings apart.
  std::vector<Split> along_curves(const std::vector<Split>& splits) const
  {
    std::vector<std::size_t> order(splits.size());
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      return std::tie(splits[a].curve, splits[a].segment, splits[a].parameter, a) <
             std::tie(splits[b].curve, splits[b].segment, splits[b].parameter, b);
    });
    std::vector<Split> sorted;
    for (std::size_t i : order) sorted.push_back(splits[i]);
    const double merge_distance = Chaining_rules::t_target_merge * m_gap;
    for (std::size_t i = 1; i < sorted.size(); ++i)
      if (sorted[i].curve == sorted[i - 1].curve &&
          vector_length(sorted[i].point - sorted[i - 1].point) <= merge_distance)
        sorted[i].point = sorted[i - 1].point;
    return sorted;
  }

  // Cuts each target curve at its splits (`sorted` as along_curves() gives).
  void cut_curves(const std::vector<Split>& sorted)
  {
    std::size_t first = 0;
    while (first < sorted.size()) {
      std::size_t last = first;
      while (last < sorted.size() && sorted[last].curve == sorted[first].curve) ++last;
      const Polyline& p = m_curves.polylines[sorted[first].curve];
      const bool others_at_closing_point = is_closed_polyline(p) && m_ends.degree_at(p.front()) > 2;
      split_curve(sorted[first].curve, sorted, first, last, others_at_closing_point);
      first = last;
    }
  }

  // Moves the ends at each split's tip onto its point, the ends found again
  // once the curves are cut (a tip is a free end or a junction of step 1,
  // never a cut point).
  void move_tips(const std::vector<Split>& sorted)
  {
    const End_index<GeomTraits> ends(m_curves.polylines);
    for (const Split& s : sorted) {
      const std::size_t id = ends.find(s.tip);
      if (id == ends.size()) continue;
      for (const auto& [curve, at_back] : ends.open_ends(id))
        move_polyline_end(m_curves.polylines[curve], at_back, s.point, m_gap);
    }
  }

  Feature_curve_network<GeomTraits>& m_curves;
  const End_index<GeomTraits>& m_ends;
  double m_gap;
};

} // namespace chaining
} // namespace internal
} // namespace Feature_curves
} // namespace CGAL

#endif // CGAL_FEATURE_CURVES_INTERNAL_CHAINING_SPLIT_CURVES_H
