// SPDX-License-Identifier: GPL-3.0-or-later
// Step 2 of the chainer (optional): ends joined to the inside of a curve.
#ifndef CGAL_FEATURE_CURVES_INTERNAL_CHAINING_T_JUNCTIONS_H
#define CGAL_FEATURE_CURVES_INTERNAL_CHAINING_T_JUNCTIONS_H

#include <CGAL/Feature_curves/Feature_curve_network.h>
#include <CGAL/Feature_curves/internal/Point_grid.h>
#include <CGAL/Feature_curves/internal/chaining/Chaining_rules.h>
#include <CGAL/Feature_curves/internal/chaining/End_geometry.h>
#include <CGAL/Feature_curves/internal/chaining/End_index.h>
#include <CGAL/Feature_curves/internal/chaining/Polylines.h>
#include <CGAL/Feature_curves/internal/chaining/Split_curves.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <numeric>
#include <utility>
#include <vector>

namespace CGAL {
namespace Feature_curves {
namespace internal {
namespace chaining {

// Every end still free that points, inside its cone, at the inside of a
// curve of its own type within the gap is joined to it there, and every
// junction of step 1 that lies on a curve passing through it joins that
// curve; the curve is split there (Curve_splitter), so that the junction is
// an end of all the curves that meet.
template <class GeomTraits>
class T_joiner
{
public:
  typedef typename GeomTraits::Point_3 Point_3;
  typedef typename GeomTraits::Vector_3 Vector_3;
  typedef std::vector<Point_3> Polyline;
  typedef chaining::End<GeomTraits> End;
  typedef chaining::Split<GeomTraits> Split;

  T_joiner(Feature_curve_network<GeomTraits>& curves, const End_geometry<GeomTraits>& geometry)
    : m_curves(curves), m_geometry(geometry), m_ends(curves.polylines), m_vertices(all_vertices(curves.polylines)),
      m_owner(owners(curves.polylines)), m_longest_segment(longest_segment(curves.polylines)),
      m_grid(m_vertices, all_members(m_vertices.size()), geometry.maximum_gap())
  {}

  // Returns the number of T-junctions made.
  std::size_t run()
  {
    std::vector<Split> splits = splits_of_free_ends();
    const std::vector<Split> at_junctions = splits_at_junctions();
    splits.insert(splits.end(), at_junctions.begin(), at_junctions.end());
    return Curve_splitter<GeomTraits>(m_curves, m_ends, m_geometry.maximum_gap()).run(splits);
  }

private:
  // A free end that points at the inside of a curve of its type.  Only ends
  // that step 1 left alone (not shared with any other end, nor at the
  // closing point of a loop), of a curve no shorter than the gap it would
  // bridge (a shorter piece is no evidence of a branch).
  std::vector<Split> splits_of_free_ends() const
  {
    const double gap = m_geometry.maximum_gap();
    std::vector<Split> splits;
    for (const End& e : m_geometry.free_ends(m_curves.polylines)) {
      if (m_ends.degree_at(e.point) != 1 || polyline_length(m_curves.polylines[e.curve]) < gap) continue;
      Split found{0, 0, 0, e.point, e.point};
      auto accept = [&](std::size_t c, std::size_t v, const Point_3& x) {
        return m_curves.types[c] == m_curves.types[e.curve] && (c != e.curve || far_along_curve(e, v)) &&
               m_geometry.in_cone(e, x);
      };
      if (nearest_inside(e.point, gap, accept, found)) splits.push_back(found);
    }
    return splits;
  }

  // A junction of step 1 that lies on a curve passing through it: the ends
  // met where that curve runs, so it is split there and joins them.  Not the
  // closing point of a loop: the loop could not follow its ends there.
  std::vector<Split> splits_at_junctions() const
  {
    std::vector<Split> splits;
    for (std::size_t id = 0; id < m_ends.size(); ++id) {
      if (m_ends.degree(id) < 2 || m_ends.is_closing_point(id)) continue;
      const Point_3 junction = m_ends.point(id);
      Split found{0, 0, 0, junction, junction};
      auto accept = [&](std::size_t c, std::size_t, const Point_3&) {
        return !(m_curves.polylines[c].front() == junction || m_curves.polylines[c].back() == junction);
      };
      if (nearest_inside(junction, Chaining_rules::junction_on_curve * m_geometry.maximum_gap(), accept, found))
        splits.push_back(found);
    }
    return splits;
  }

  // The inside point of a curve nearest to `from` that accept(curve, vertex,
  // point) takes, if any within `reach`, into `found`; never within the gap
  // of an end of an open curve (meeting ends there is the business of step 1).
  template <class Accept>
  bool nearest_inside(const Point_3& from, double reach, const Accept& accept, Split& found) const
  {
    const double gap = m_geometry.maximum_gap();
    double best = reach;
    bool any = false;
    m_grid.for_each_in_ball(from, reach + m_longest_segment, [&](std::size_t vi) {
      const std::size_t c = m_owner[vi].first, v = m_owner[vi].second;
      const Polyline& target = m_curves.polylines[c];
      if (v + 1 >= target.size()) return;
      const Point_3 &p = target[v], &q = target[v + 1];
      const Vector_3 seg = q - p;
      const double l2 = CGAL::to_double(seg.squared_length());
      double t = l2 > 0 ? CGAL::to_double((from - p) * seg) / l2 : 0;
      t = std::min(1.0, std::max(0.0, t));
      const Point_3 x = p + t * seg;
      if (!is_closed_polyline(target) &&
          (vector_length(x - target.front()) < gap || vector_length(x - target.back()) < gap))
        return;
      const double d = vector_length(x - from);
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
  }

  // For a T onto the curve's own body: whether `vertex` lies farther than
  // Chaining_rules::far_along_curve gaps from the end along the curve.
  bool far_along_curve(const End& e, std::size_t vertex) const
  {
    const Polyline& p = m_curves.polylines[e.curve];
    double along = 0;
    if (e.at_back)
      for (std::size_t i = vertex + 1; i + 1 < p.size(); ++i) along += vector_length(p[i + 1] - p[i]);
    else
      for (std::size_t i = 0; i < vertex; ++i) along += vector_length(p[i + 1] - p[i]);
    return along > Chaining_rules::far_along_curve * m_geometry.maximum_gap();
  }

  static std::vector<Point_3> all_vertices(const std::vector<Polyline>& polylines)
  {
    std::vector<Point_3> vertices;
    for (const Polyline& p : polylines) vertices.insert(vertices.end(), p.begin(), p.end());
    return vertices;
  }

  // (curve, vertex) of each of all_vertices().
  static std::vector<std::pair<std::uint32_t, std::uint32_t>> owners(const std::vector<Polyline>& polylines)
  {
    std::vector<std::pair<std::uint32_t, std::uint32_t>> owner;
    for (std::size_t c = 0; c < polylines.size(); ++c)
      for (std::size_t v = 0; v < polylines[c].size(); ++v) owner.emplace_back(std::uint32_t(c), std::uint32_t(v));
    return owner;
  }

  static double longest_segment(const std::vector<Polyline>& polylines)
  {
    double longest = 0;
    for (const Polyline& p : polylines)
      for (std::size_t v = 1; v < p.size(); ++v) longest = std::max(longest, vector_length(p[v] - p[v - 1]));
    return longest;
  }

  static std::vector<std::uint32_t> all_members(std::size_t n)
  {
    std::vector<std::uint32_t> all(n);
    std::iota(all.begin(), all.end(), 0u);
    return all;
  }

  Feature_curve_network<GeomTraits>& m_curves;
  const End_geometry<GeomTraits>& m_geometry;
  // The ends before the cuts.
  const End_index<GeomTraits> m_ends;
  // Every vertex of every curve, its owner, and a grid of them.
  const std::vector<Point_3> m_vertices;
  const std::vector<std::pair<std::uint32_t, std::uint32_t>> m_owner;
  const double m_longest_segment;
  const Point_grid<GeomTraits> m_grid;
};

} // namespace chaining
} // namespace internal
} // namespace Feature_curves
} // namespace CGAL

#endif // CGAL_FEATURE_CURVES_INTERNAL_CHAINING_T_JUNCTIONS_H
