// SPDX-License-Identifier: GPL-3.0-or-later
// Step 1 of the chainer: free ends that face each other, or whose rays meet,
// are clustered, and the ends of a cluster move to one junction point.
#ifndef CGAL_FEATURE_CURVES_INTERNAL_CHAINING_JOIN_ENDS_H
#define CGAL_FEATURE_CURVES_INTERNAL_CHAINING_JOIN_ENDS_H

#include <CGAL/Feature_curves/Feature_curve_network.h>
#include <CGAL/Feature_curves/internal/Point_grid.h>
#include <CGAL/Feature_curves/internal/chaining/Chaining_rules.h>
#include <CGAL/Feature_curves/internal/chaining/End_geometry.h>
#include <CGAL/Feature_curves/internal/chaining/Polylines.h>
#include <CGAL/Feature_curves/internal/chaining/Union_find.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <numeric>
#include <tuple>
#include <vector>

namespace CGAL {
namespace Feature_curves {
namespace internal {
namespace chaining {

// Pairs of ends within the gap that face each other or converge are joined,
// closest first, into clusters by union-find; a cluster never holds both
// ends of one curve together with other ends, and stays within the cluster
// diameter.  A cluster's ends move to its junction point (two facing ends:
// a bridged gap; more: a corner), and ends left alone that point at a
// junction join it.
template <class GeomTraits>
class End_joiner
{
public:
  typedef typename GeomTraits::Point_3 Point_3;
  typedef chaining::End<GeomTraits> End;

  End_joiner(Feature_curve_network<GeomTraits>& curves, const End_geometry<GeomTraits>& geometry)
    : m_curves(curves), m_geometry(geometry)
  {}

  // Returns the number of pairs of ends joined.
  std::size_t run()
  {
    m_ends = m_geometry.free_ends(m_curves.polylines);
    Union_find sets(m_ends.size());
    const std::size_t unions = cluster(candidate_pairs(), sets);
    std::vector<std::vector<std::size_t>> clusters;
    std::vector<Point_3> points;
    const std::size_t dropped = junctions_of_clusters(sets, clusters, points);
    const std::size_t absorbed = absorb_ends(clusters, points);
    for (std::size_t c = 0; c < clusters.size(); ++c)
      for (std::size_t i : clusters[c])
        move_polyline_end(m_curves.polylines[m_ends[i].curve], m_ends[i].at_back, points[c], m_geometry.maximum_gap());
    return unions - dropped + absorbed;
  }

private:
  struct Pair_candidate
  {
    double distance;
    std::size_t a, b;
  };

  // The pairs of ends that face each other or converge, closest first.
  std::vector<Pair_candidate> candidate_pairs() const
  {
    const double gap = m_geometry.maximum_gap();
    std::vector<Pair_candidate> pairs;
    std::vector<Point_3> tips;
    for (const End& e : m_ends) tips.push_back(e.point);
    std::vector<std::uint32_t> all(tips.size());
    std::iota(all.begin(), all.end(), 0u);
    const Point_grid<GeomTraits> grid(tips, all, gap);
    for (std::size_t a = 0; a < m_ends.size(); ++a)
      grid.for_each_in_ball(tips[a], gap, [&](std::size_t b) {
        if (b <= a) return;
        const End &ea = m_ends[a], &eb = m_ends[b];
        if (ea.curve == eb.curve &&
            polyline_length(m_curves.polylines[ea.curve]) < Chaining_rules::shortest_self_closing * gap)
          return;
        if (m_geometry.facing(ea, eb) || m_geometry.converging(ea, eb))
          pairs.push_back({vector_length(ea.point - eb.point), a, b});
      });
    std::sort(pairs.begin(), pairs.end(), [](const Pair_candidate& x, const Pair_candidate& y) {
      return std::tie(x.distance, x.a, x.b) < std::tie(y.distance, y.a, y.b);
    });
    return pairs;
  }

  // Unites the ends of each pair, in order, where the union is an acceptable
  // cluster.  Returns the number of unions.
  std::size_t cluster(const std::vector<Pair_candidate>& pairs, Union_find& sets) const
  {
    std::size_t unions = 0;
    for (const Pair_candidate& pc : pairs) {
      if (sets.same_set(pc.a, pc.b)) continue;
      std::vector<std::size_t> merged = sets.members(pc.a);
      const std::vector<std::size_t>& other = sets.members(pc.b);
      merged.insert(merged.end(), other.begin(), other.end());
      if (!acceptable_cluster(merged)) continue;
      sets.unite(pc.a, pc.b);
      ++unions;
    }
    return unions;
  }

  bool acceptable_cluster(const std::vector<std::size_t>& cluster) const
  {
    if (cluster.size() > 2) {
      std::vector<std::size_t> curves;
      for (std::size_t i : cluster) curves.push_back(m_ends[i].curve);
      std::sort(curves.begin(), curves.end());
      if (std::adjacent_find(curves.begin(), curves.end()) != curves.end()) return false;
    }
    const double diameter = Chaining_rules::cluster_diameter * m_geometry.maximum_gap();
    for (std::size_t i : cluster)
      for (std::size_t j : cluster)
        if (vector_length(m_ends[i].point - m_ends[j].point) > diameter) return false;
    return true;
  }

  // The clusters of two ends or more, in the order of their leaders, and
  // their junction points.  A ridge end and a valley end whose rays merely
  // cross, with nothing else there, are no corner (a raised ridge ends
  // beside the valleys at its foot): such a pair is dropped (a ridge that
  // turns into a valley faces it).  Returns the number of pairs dropped.
  std::size_t junctions_of_clusters(Union_find& sets, std::vector<std::vector<std::size_t>>& clusters,
                                    std::vector<Point_3>& points) const
  {
    std::size_t dropped = 0;
    for (std::size_t r = 0; r < m_ends.size(); ++r) {
      if (sets.leader(r) != r || sets.members(r).size() < 2) continue;
      const std::vector<std::size_t>& members = sets.members(r);
      if (members.size() == 2) {
        const End &e0 = m_ends[members[0]], &e1 = m_ends[members[1]];
        if (m_curves.types[e0.curve] != m_curves.types[e1.curve] && !m_geometry.facing(e0, e1)) {
          ++dropped;
          continue;
        }
      }
      std::vector<End> cluster;
      for (std::size_t i : members) cluster.push_back(m_ends[i]);
      clusters.push_back(members);
      points.push_back(m_geometry.junction_point(cluster));
    }
    return dropped;
  }

  // An end in no cluster joins the nearest junction inside its cone, of a
  // cluster without an end of its curve: an end whose tip already lies
  // there, whose direction the pair tests could not judge, or one that
  // points at it.  Returns the number of ends so joined.
  std::size_t absorb_ends(std::vector<std::vector<std::size_t>>& clusters, const std::vector<Point_3>& points) const
  {
    std::vector<char> clustered(m_ends.size(), 0);
    for (const auto& c : clusters)
      for (std::size_t i : c) clustered[i] = 1;
    std::size_t absorbed = 0;
    for (std::size_t i = 0; i < m_ends.size(); ++i) {
      if (clustered[i]) continue;
      const End& e = m_ends[i];
      std::size_t best = clusters.size();
      double best_distance = m_geometry.maximum_gap();
      for (std::size_t c = 0; c < clusters.size(); ++c) {
        const double d = vector_length(points[c] - e.point);
        const bool same_curve = std::any_of(clusters[c].begin(), clusters[c].end(),
                                            [&](std::size_t j) { return m_ends[j].curve == e.curve; });
        if (d <= best_distance && !same_curve && m_geometry.in_cone(e, points[c])) {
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

  Feature_curve_network<GeomTraits>& m_curves;
  const End_geometry<GeomTraits>& m_geometry;
  std::vector<End> m_ends;
};

} // namespace chaining
} // namespace internal
} // namespace Feature_curves
} // namespace CGAL

#endif // CGAL_FEATURE_CURVES_INTERNAL_CHAINING_JOIN_ENDS_H
