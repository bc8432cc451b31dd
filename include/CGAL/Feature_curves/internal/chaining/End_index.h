// SPDX-License-Identifier: GPL-3.0-or-later
// Which curve ends lie at which exact point: the degrees of the curve graph.
#ifndef CGAL_FEATURE_CURVES_INTERNAL_CHAINING_END_INDEX_H
#define CGAL_FEATURE_CURVES_INTERNAL_CHAINING_END_INDEX_H

#include <CGAL/Feature_curves/internal/chaining/Polylines.h>

#include <algorithm>
#include <cstddef>
#include <utility>
#include <vector>

namespace CGAL {
namespace Feature_curves {
namespace internal {
namespace chaining {

// The points where curves end, numbered in increasing order of their
// coordinates (Point_key), with the ends of open curves at each and the
// closed curves that close there.  A closed curve brings two ends to its
// closing point.  Built from the polylines as they are; a step that edits
// them keeps the index up to date itself (open_ends(), add_closed_curve())
// or builds a new one.
template <class GeomTraits>
class End_index
{
public:
  typedef typename GeomTraits::Point_3 Point_3;
  typedef std::vector<Point_3> Polyline;
  // (curve, at back); at each point in increasing order: curves in order,
  // the front of a curve before its back.
  typedef std::pair<std::size_t, bool> Curve_end;

  explicit End_index(const std::vector<Polyline>& polylines)
  {
    struct Entry
    {
      Point_key key;
      Curve_end end;
      bool closed;
    };
    std::vector<Entry> entries;
    for (std::size_t c = 0; c < polylines.size(); ++c) {
      const Polyline& p = polylines[c];
      if (p.size() < 2) continue;
      const bool closed = is_closed_polyline(p);
      entries.push_back({point_key(p.front()), {c, false}, closed});
      if (!closed) entries.push_back({point_key(p.back()), {c, true}, false});
    }
    // Stable: the ends at a point stay in the order above, and the first one
    // gives the point its coordinates.
    std::stable_sort(entries.begin(), entries.end(),
                     [](const Entry& a, const Entry& b) { return a.key < b.key; });
    for (std::size_t i = 0; i < entries.size(); ++i) {
      if (i == 0 || entries[i - 1].key < entries[i].key) {
        m_keys.push_back(entries[i].key);
        m_open.emplace_back();
        m_closed.push_back(0);
      }
      if (entries[i].closed) ++m_closed.back();
      else m_open.back().push_back(entries[i].end);
    }
  }

  // The number of points.
  std::size_t size() const { return m_keys.size(); }

  // Point `id`, from the coordinates of its key.
  Point_3 point(std::size_t id) const { return Point_3(m_keys[id][0], m_keys[id][1], m_keys[id][2]); }

  // The number of the point at `p`, or size() when no curve ends there.
  std::size_t find(const Point_3& p) const
  {
    const Point_key k = point_key(p);
    const auto it = std::lower_bound(m_keys.begin(), m_keys.end(), k);
    return it == m_keys.end() || k < *it ? size() : std::size_t(it - m_keys.begin());
  }

  // The number of curve ends at point `id`, two for each closed curve.
  std::size_t degree(std::size_t id) const { return m_open[id].size() + 2 * m_closed[id]; }

  // The number of curve ends at `p`, none where no curve ends.
  std::size_t degree_at(const Point_3& p) const
  {
    const std::size_t id = find(p);
    return id < size() ? degree(id) : 0;
  }

  // Whether a closed curve closes at point `id`.
  bool is_closing_point(std::size_t id) const { return m_closed[id] > 0; }

  // The ends of open curves at point `id`.
  const std::vector<Curve_end>& open_ends(std::size_t id) const { return m_open[id]; }
  std::vector<Curve_end>& open_ends(std::size_t id) { return m_open[id]; }

  // The number of ends of open curves at `p`, none where no curve ends.
  std::size_t open_degree_at(const Point_3& p) const
  {
    const std::size_t id = find(p);
    return id < size() ? m_open[id].size() : 0;
  }

  // Records that a curve now closes at point `id` (its ends, if they were
  // listed as open, are the caller's to remove).
  void add_closed_curve(std::size_t id) { ++m_closed[id]; }

  // The junctions of the curve graph: the points where three or more curve
  // ends meet, in order.
  std::vector<Point_3> junctions() const
  {
    std::vector<Point_3> result;
    for (std::size_t id = 0; id < size(); ++id)
      if (degree(id) >= 3) result.push_back(point(id));
    return result;
  }

private:
  std::vector<Point_key> m_keys;
  std::vector<std::vector<Curve_end>> m_open;
  std::vector<std::size_t> m_closed;
};

} // namespace chaining
} // namespace internal
} // namespace Feature_curves
} // namespace CGAL

#endif // CGAL_FEATURE_CURVES_INTERNAL_CHAINING_END_INDEX_H
