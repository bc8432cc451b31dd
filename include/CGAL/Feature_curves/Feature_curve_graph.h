// SPDX-License-Identifier: GPL-3.0-or-later
// The graph of a curve network made explicit: which curves meet at each
// junction, and at which junction each curve ends.
#ifndef CGAL_FEATURE_CURVES_FEATURE_CURVE_GRAPH_H
#define CGAL_FEATURE_CURVES_FEATURE_CURVE_GRAPH_H

#include <CGAL/Feature_curves/Feature_curve_network.h>
#include <CGAL/Feature_curves/Invalid_input_error.h>
#include <CGAL/Feature_curves/internal/Input_points.h>
#include <CGAL/Feature_curves/internal/chaining/Polylines.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Feature_curves {

/// \ingroup PkgFeatureCurvesRef
/// How a curve meets a junction: by its first vertex, by its last, or by a
/// vertex in between (the curve passes through the junction).
enum class Junction_incidence_kind { FRONT, BACK, THROUGH };

/// \ingroup PkgFeatureCurvesRef
/// The kinds of junction of a `Feature_curve_graph`; see there for their definitions.
enum class Junction_kind { CORNER, T_JUNCTION, CLOSING_POINT };

/// \ingroup PkgFeatureCurvesRef
/// One curve at one junction.
struct Junction_incidence
{
  std::size_t curve = 0;  ///< the index of the curve in the network
  std::size_t vertex = 0; ///< the index of its vertex at the junction: 0 for `FRONT`, the last for `BACK`
  Junction_incidence_kind kind = Junction_incidence_kind::FRONT; ///< which end, or passing through
};

/*!
  \ingroup PkgFeatureCurvesRef
  The graph of a `Feature_curve_network`, as `make_feature_curve_graph()`
  returns it: junction `j` is `network.junctions[j]`, curve `c` is
  `network.polylines[c]`.

  A curve meets a junction where one of its vertices has the very
  coordinates of the junction point: by an end (its first vertex, `FRONT`,
  or its last, `BACK`), or by a vertex in between (`THROUGH`: the curve
  passes through the junction).  A closed curve (`front() == back()`) whose
  closing point is the junction meets it by both ends.

  The degree of a junction is the number of curve branches that leave it:
  one for each curve end there, two for each curve passing through.  With no
  curve passing through, it is the number of curve ends, as
  `Parametric_curve_network::degree()` counts them.

  The kinds of junction:
  - `CORNER`: three or more curve ends, and no curve passes through;
  - `T_JUNCTION`: at least one curve end, and at least one curve passing
    through (a stem that meets the inside of another curve);
  - `CLOSING_POINT`: the two ends of one closed curve, and nothing else.

  `detect_feature_curves()` and `chain_feature_curves()` split the curve
  that a stem meets, so that their T-junctions are ends of all three curves:
  in their networks every junction is a `CORNER` (of degree 3 at a
  T-junction), and `T_JUNCTION` and `CLOSING_POINT` come from networks built
  otherwise.  Their junctions are the points where three or more curve ends
  meet, so a closed curve that meets no other is at no junction.
*/
struct Feature_curve_graph
{
  /// The index of a junction, or `std::nullopt` for a curve end at none.
  typedef std::optional<std::size_t> Junction_id;

  /// One junction.
  struct Junction
  {
    /// The curve branches that leave it (see above).
    std::size_t degree = 0;
    /// Its kind (see above).
    Junction_kind kind = Junction_kind::CORNER;
    /// The curves that meet it, in the order of the curves, and along each
    /// curve in the order of its vertices.
    std::vector<Junction_incidence> curves;
  };

  /// One per junction of the network, in its order.
  std::vector<Junction> junctions;
  /// One per curve of the network, in its order: the junction at its first
  /// vertex and the one at its last, or none.
  std::vector<std::array<Junction_id, 2>> curve_ends;
};

namespace internal {
namespace graph {

typedef chaining::Point_key Point_key;

// The junctions sorted by their coordinates, to find one in logarithmic time
// (a non-finite coordinate, which no curve end can match and no order can
// sort, is refused).
template <class GeomTraits>
std::vector<std::pair<Point_key, std::size_t>> sorted_junctions(const Feature_curve_network<GeomTraits>& network)
{
  std::vector<std::pair<Point_key, std::size_t>> sorted;
  for (std::size_t j = 0; j < network.junctions.size(); ++j) {
    if (!is_finite_point(network.junctions[j]))
      throw Invalid_input_error("make_feature_curve_graph: junction " + std::to_string(j) +
                                " has a non-finite coordinate");
    sorted.emplace_back(chaining::point_key(network.junctions[j]), j);
  }
  std::sort(sorted.begin(), sorted.end());
  for (std::size_t i = 1; i < sorted.size(); ++i)
    if (sorted[i].first == sorted[i - 1].first)
      throw Invalid_input_error("make_feature_curve_graph: junctions " + std::to_string(sorted[i - 1].second) +
                                " and " + std::to_string(sorted[i].second) + " are the same point");
  return sorted;
}

inline std::optional<std::size_t> find_junction(const std::vector<std::pair<Point_key, std::size_t>>& sorted,
                                                const Point_key& key)
{
  const auto it = std::lower_bound(sorted.begin(), sorted.end(), std::make_pair(key, std::size_t(0)));
  if (it == sorted.end() || it->first != key) return std::nullopt;
  return it->second;
}

// Records every vertex of curve `c` that lies at a junction.
template <class Point_3>
void add_incidences(const std::vector<std::pair<Point_key, std::size_t>>& sorted, std::size_t c,
                    const std::vector<Point_3>& polyline, Feature_curve_graph& graph)
{
  const std::size_t last = polyline.size() - 1;
  for (std::size_t v = 0; v <= last; ++v) {
    const std::optional<std::size_t> j = find_junction(sorted, chaining::point_key(polyline[v]));
    if (!j) continue;
    const Junction_incidence_kind kind = v == 0      ? Junction_incidence_kind::FRONT
                                         : v == last ? Junction_incidence_kind::BACK
                                                     : Junction_incidence_kind::THROUGH;
    graph.junctions[*j].curves.push_back({c, v, kind});
    if (kind != Junction_incidence_kind::THROUGH) graph.curve_ends[c][kind == Junction_incidence_kind::BACK] = j;
  }
}

// The degree and kind of `junction` (number `j`) from its curves; a junction
// of no kind is refused.
template <class Polyline>
void classify(Feature_curve_graph::Junction& junction, std::size_t j, const std::vector<Polyline>& polylines)
{
  std::size_t ends = 0, through = 0;
  for (const Junction_incidence& i : junction.curves)
    ++(i.kind == Junction_incidence_kind::THROUGH ? through : ends);
  junction.degree = ends + 2 * through;
  const bool one_closed_curve = ends == 2 && through == 0 && junction.curves[0].curve == junction.curves[1].curve &&
                                chaining::is_closed_polyline(polylines[junction.curves[0].curve]);
  if (through > 0 && ends > 0) junction.kind = Junction_kind::T_JUNCTION;
  else if (through == 0 && ends >= 3) junction.kind = Junction_kind::CORNER;
  else if (one_closed_curve) junction.kind = Junction_kind::CLOSING_POINT;
  else
    throw Invalid_input_error("make_feature_curve_graph: junction " + std::to_string(j) + " is no junction: " +
                              std::to_string(ends) + " curve end(s) and " + std::to_string(through) +
                              " curve(s) passing through meet there");
}

} // namespace graph
} // namespace internal

/*!
  \ingroup PkgFeatureCurvesAlgorithms
  The graph of `network`: for each junction, its degree, its kind and the
  curves that meet it; for each curve, the junction at each end (see
  `Feature_curve_graph` for the definitions).

  A curve meets a junction only where one of its vertices has exactly the
  junction's coordinates, with no tolerance: `detect_feature_curves()` and
  `chain_feature_curves()` guarantee that curves meeting at a junction all
  end at the identical point, which is the one `network.junctions` lists.

  \tparam GeomTraits a CGAL kernel, that of the network's points
  \param network the curves and their junctions; only `polylines` and
  `junctions` are read
  \returns the graph; empty for a network with no curve and no junction
  \throws Invalid_input_error when a curve has fewer than two vertices, when
  a junction has a non-finite coordinate or two junctions are the same
  point, or when a junction is of none of the
  three kinds (no curve meets it, a lone curve end, two curves ending there
  and nothing else, curves that only pass through).
*/
template <class GeomTraits>
Feature_curve_graph make_feature_curve_graph(const Feature_curve_network<GeomTraits>& network)
{
  const auto sorted = internal::graph::sorted_junctions(network);
  Feature_curve_graph graph;
  graph.junctions.resize(network.junctions.size());
  graph.curve_ends.resize(network.polylines.size());
  for (std::size_t c = 0; c < network.polylines.size(); ++c) {
    if (network.polylines[c].size() < 2)
      throw Invalid_input_error("make_feature_curve_graph: curve " + std::to_string(c) +
                                " has fewer than two vertices");
    internal::graph::add_incidences(sorted, c, network.polylines[c], graph);
  }
  for (std::size_t j = 0; j < graph.junctions.size(); ++j)
    internal::graph::classify(graph.junctions[j], j, network.polylines);
  return graph;
}

} // namespace Feature_curves
} // namespace CGAL

#endif // CGAL_FEATURE_CURVES_FEATURE_CURVE_GRAPH_H
