// SPDX-License-Identifier: GPL-3.0-or-later
// The reference neighbourhood of Pang & Pang (2011) for phase 2.
#ifndef CGAL_FEATURE_CURVES_GROWING_SPHERE_NEIGHBORHOOD_H
#define CGAL_FEATURE_CURVES_GROWING_SPHERE_NEIGHBORHOOD_H

#include <CGAL/Kernel/global_functions.h>
#include <CGAL/Feature_curves/Invalid_input_error.h>
#include <CGAL/Feature_curves/Linearity_accumulator.h>

#include <algorithm>
#include <utility>
#include <vector>

namespace CGAL {
namespace Feature_curves {

/*!
  \ingroup PkgFeatureCurvesNeighborhoods
  \cgalModels `CorrelationNeighborhood`

  The sphere of Pang & Pang: centred on the candidate, its radius grows from
  `initial_fraction * delta` to `delta` in `number_of_steps` equal steps, and
  the candidate passes at the first radius whose neighbourhood is linear enough;
  if none is, it is an outlier.  The candidates within `delta` are gathered
  once and sorted by distance, so each step adds only the points of its shell.
*/
class Growing_sphere_neighborhood
{
public:
  /// A sphere grown from `initial_fraction * delta`, in (0, 1], to `delta` in
  /// `number_of_steps` steps, at least 1.
  /// \throws Invalid_input_error when a value is out of range.
  explicit Growing_sphere_neighborhood(double initial_fraction = 0.5, unsigned number_of_steps = 6)
    : m_initial_fraction(initial_fraction), m_steps(number_of_steps)
  {
    if (!(initial_fraction > 0 && initial_fraction <= 1))
      throw Invalid_input_error("Growing_sphere_neighborhood: initial_fraction must be in (0, 1]");
    if (number_of_steps < 1)
      throw Invalid_input_error("Growing_sphere_neighborhood: number_of_steps must be at least 1");
  }

  /// The first radius, as a fraction of `delta`.
  double initial_fraction() const { return m_initial_fraction; }
  /// The number of radii tried.
  unsigned number_of_steps() const { return m_steps; }

  /// The linearity at the first radius that passes the threshold, else the
  /// largest linearity met.
  template <class CandidateSet>
  typename CandidateSet::FT linearity(std::size_t i, const CandidateSet& candidates) const
  {
    typedef typename CandidateSet::FT FT;
    const auto& p = candidates.point(i);
    const double delta = CGAL::to_double(candidates.correlation_radius(i));
    const double threshold = CGAL::to_double(candidates.correlation_threshold());

    thread_local std::vector<std::pair<double, std::size_t>> by_distance;
    by_distance.clear();
    candidates.for_each_in_ball(p, candidates.correlation_radius(i), [&](std::size_t j) {
      by_distance.emplace_back(CGAL::to_double((candidates.point(j) - p).squared_length()), j);
    });
    std::sort(by_distance.begin(), by_distance.end());

    Linearity_accumulator<typename CandidateSet::Geom_traits> spread(p);
    double best = 0;
    std::size_t next = 0;
    for (unsigned step = 0; step < m_steps; ++step) {
      const double radius = m_steps == 1 ? delta
                          : delta * (m_initial_fraction + (1 - m_initial_fraction) * step / (m_steps - 1));
      while (next < by_distance.size() && by_distance[next].first <= radius * radius)
        spread.add(candidates.point(by_distance[next++].second));
      if (spread.size() < CandidateSet::minimum_neighborhood_size) continue;
      const double value = CGAL::to_double(spread.linearity());
      if (value >= threshold) return FT(value);
      best = std::max(best, value);
    }
    return FT(best);
  }

private:
  double m_initial_fraction;
  unsigned m_steps;
};

} // namespace Feature_curves
} // namespace CGAL

#endif // CGAL_FEATURE_CURVES_GROWING_SPHERE_NEIGHBORHOOD_H
