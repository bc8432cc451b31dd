// SPDX-License-Identifier: GPL-3.0-or-later
// Steps 3 and 4 of the chainer: curves merged through the points where
// exactly two curve ends meet, then short isolated curves dropped.
#ifndef CGAL_FEATURE_CURVES_INTERNAL_CHAINING_MERGE_AND_PRUNE_H
#define CGAL_FEATURE_CURVES_INTERNAL_CHAINING_MERGE_AND_PRUNE_H

#include <CGAL/Feature_curves/Feature_curve_network.h>
#include <CGAL/Feature_curves/internal/chaining/End_index.h>
#include <CGAL/Feature_curves/internal/chaining/Polylines.h>

#include <algorithm>
#include <cstddef>
#include <set>
#include <utility>
#include <vector>

namespace CGAL {
namespace Feature_curves {
namespace internal {
namespace chaining {

// Where exactly two ends meet, and no loop closes, the two curves become one
// if they have one type, or the curve closes if both ends are its own.  The
// points are taken in increasing order, always the least one where a merge
// can happen.  The index is built once and updated, not rebuilt after each
// merge: a merge changes the ends only at its point and at the far ends of
// the merged curve, so only those points are looked at again.  Curves merged
// away are dropped at the end, the others keeping their order.
template <class GeomTraits>
class Curve_merger
{
public:
  typedef typename GeomTraits::Point_3 Point_3;
  typedef std::vector<Point_3> Polyline;
  typedef typename End_index<GeomTraits>::Curve_end Curve_end;

  explicit Curve_merger(Feature_curve_network<GeomTraits>& curves)
    : m_curves(curves), m_ends(curves.polylines), m_merged_away(curves.polylines.size(), 0)
  {}

  void run()
  {
    for (std::size_t id = 0; id < m_ends.size(); ++id) m_pending.insert(m_pending.end(), id);
    while (!m_pending.empty()) {
      const std::size_t at = *m_pending.begin();
      m_pending.erase(m_pending.begin());
      std::vector<Curve_end>& ends = m_ends.open_ends(at);
      if (ends.size() != 2 || m_ends.is_closing_point(at)) continue;
      if (ends[0].first == ends[1].first) close_curve(ends);
      else if (m_curves.types[ends[0].first] == m_curves.types[ends[1].first]) merge_curves(ends);
    }
    keep_curves_if(m_curves, [&](std::size_t c) { return !m_merged_away[c]; });
  }

private:
  // `ends`: both ends of one curve.
  void close_curve(std::vector<Curve_end>& ends)
  {
    const std::size_t c = ends[0].first;
    Polyline& p = m_curves.polylines[c];
    p.back() = p.front();
    ends.clear();
    if (is_closed_polyline(p)) forget(c);
  }

  // `ends`: an end of each of two curves a and b.  b is appended to a, and
  // the far ends of both, now a's front and back, are looked at again.
  void merge_curves(std::vector<Curve_end>& ends)
  {
    const auto [a, a_back] = ends[0];
    const auto [b, b_back] = ends[1];
    const std::size_t a_far = m_ends.find(a_back ? m_curves.polylines[a].front() : m_curves.polylines[a].back());
    const std::size_t b_far = m_ends.find(b_back ? m_curves.polylines[b].front() : m_curves.polylines[b].back());
    Polyline first = std::move(m_curves.polylines[a]), second = std::move(m_curves.polylines[b]);
    if (!a_back) std::reverse(first.begin(), first.end());
    if (b_back) std::reverse(second.begin(), second.end());
    first.insert(first.end(), second.begin() + 1, second.end());
    m_curves.polylines[a] = std::move(first);
    m_merged_away[b] = 1;
    ends.clear();
    rename_end(a_far, Curve_end(a, !a_back), Curve_end(a, false));
    rename_end(b_far, Curve_end(b, !b_back), Curve_end(a, true));
    if (is_closed_polyline(m_curves.polylines[a])) forget(a);
  }

  void rename_end(std::size_t id, const Curve_end& was, const Curve_end& now)
  {
    std::vector<Curve_end>& ends = m_ends.open_ends(id);
    for (Curve_end& e : ends)
      if (e == was) e = now;
    std::sort(ends.begin(), ends.end());
    m_pending.insert(id);
  }

  // Curve c has closed: its ends no longer count, and its closing point is
  // a loop's.
  void forget(std::size_t c)
  {
    const std::size_t front = m_ends.find(m_curves.polylines[c].front());
    const std::size_t back = m_ends.find(m_curves.polylines[c].back());
    m_ends.add_closed_curve(front);
    for (std::size_t id : {front, back}) {
      std::vector<Curve_end>& ends = m_ends.open_ends(id);
      ends.erase(std::remove_if(ends.begin(), ends.end(), [&](const Curve_end& e) { return e.first == c; }),
                 ends.end());
      m_pending.insert(id);
    }
  }

  Feature_curve_network<GeomTraits>& m_curves;
  End_index<GeomTraits> m_ends;
  std::set<std::size_t> m_pending; // points, in increasing order
  std::vector<char> m_merged_away;
};

// Drops the curves shorter than `minimum_length` that touch no other curve:
// closed, or open with no other end at either end.  (A closed curve brings
// no open end: an open curve ending at a loop's closing point and nowhere
// else counts as touching none.)  Returns the number dropped.
template <class GeomTraits>
std::size_t remove_short_isolated(Feature_curve_network<GeomTraits>& curves, double minimum_length)
{
  const End_index<GeomTraits> ends(curves.polylines);
  return keep_curves_if(curves, [&](std::size_t c) {
    const std::vector<typename GeomTraits::Point_3>& p = curves.polylines[c];
    const bool isolated =
      is_closed_polyline(p) || (ends.open_degree_at(p.front()) == 1 && ends.open_degree_at(p.back()) == 1);
    return !(isolated && polyline_length(p) < minimum_length);
  });
}

} // namespace chaining
} // namespace internal
} // namespace Feature_curves
} // namespace CGAL

#endif // CGAL_FEATURE_CURVES_INTERNAL_CHAINING_MERGE_AND_PRUNE_H
