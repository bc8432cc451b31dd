// SPDX-License-Identifier: GPL-3.0-or-later
// The scale of every point, measured in its own neighbourhood: its spacing,
// and from it the scale of the later phases there.
//
// The local spacing is the median, over the point's neighbourhood in the
// graph, of each neighbour's term of the average spacing (the sum of its
// distances to its six nearest over seven, as CGAL::compute_average_spacing
// counts it), taken twice (over the two-ring): it follows a density that
// changes across the cloud, and not the jitter of one point's neighbours.
// Its ratio to the median of the local spacings scales the lengths of phases 2 to 4 at
// the point (omega, delta) and the curvature thresholds (which go as
// 1 / omega): the rules of Default_parameters with the local spacing.
#ifndef CGAL_FEATURE_CURVES_INTERNAL_LOCAL_SCALE_H
#define CGAL_FEATURE_CURVES_INTERNAL_LOCAL_SCALE_H

#include <CGAL/Feature_curves/Default_parameters.h>
#include <CGAL/Feature_curves/Detection_parameters.h>
#include <CGAL/Feature_curves/internal/Neighbor_graph.h>
#include <CGAL/Feature_curves/internal/Parallel_blocks.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace CGAL {
namespace Feature_curves {
namespace internal {

struct Local_scale_rules
{
  // The passes of the median that smooths the spacing (2: over the two-ring).
  static constexpr int spacing_passes = 2;
  // The local scale is clamped to [1 / largest, largest]: a stray point far
  // from the others would otherwise widen the search grids of the later
  // phases for every point.
  static constexpr double largest = 4;
};

template <class T>
T median_of(std::vector<T>& values)
{
  std::nth_element(values.begin(), values.begin() + std::ptrdiff_t(values.size() / 2), values.end());
  return values[values.size() / 2];
}

// The local spacing of every point (see the header comment), from the
// first `row_length` points of the rows of `graph` (all of them when 0: a
// tiled run's graph may hold longer rows than the whole cloud's).
template <class ConcurrencyTag, class GeomTraits>
std::vector<double> local_spacings(const std::vector<typename GeomTraits::Point_3>& points,
                                   const Neighbor_graph<GeomTraits>& graph, std::size_t row_length = 0)
{
  const std::size_t n = points.size();
  const std::size_t k = row_length > 0 ? std::min(row_length, graph.k()) : graph.k();
  std::vector<double> own = graph.template spacing_terms<ConcurrencyTag>(points), spacing(n, 0.0);
  if (k < 2) return spacing;
  // The median over the row, twice: over the two-ring of the point.
  const int passes = Local_scale_rules::spacing_passes;
  for (int pass = 0; pass < passes; ++pass) {
    for_each_block<ConcurrencyTag>(n, 4096, [&](std::size_t begin, std::size_t end) {
      thread_local std::vector<double> values;
      for (std::size_t i = begin; i < end; ++i) {
        values.clear();
        for (std::size_t j = 0; j < k; ++j) values.push_back(own[graph.neighbors(i)[j]]);
        spacing[i] = median_of(values);
      }
    });
    if (pass + 1 < passes) own.swap(spacing);
  }
  return spacing;
}

// The local scale of a point of local spacing `spacing` in a cloud whose
// median local spacing is `typical` (1 when either is unknown).
inline double scale_of_spacing(double spacing, double typical)
{
  if (!(spacing > 0) || !(typical > 0)) return 1;
  return std::min(Local_scale_rules::largest, std::max(1 / Local_scale_rules::largest, spacing / typical));
}

// The local scale of every point, into curvatures[i].local_scale: its local
// spacing over the median local spacing of the cloud (1 everywhere when the
// user fixed omega).  The median, not the average spacing: per-point
// spacings are skewed (a few sparse points raise the mean), and over the
// average a cloud of even density would be read at about 0.9 of its scale.
template <class ConcurrencyTag, class GeomTraits, class Curvatures>
void assign_local_scale(const std::vector<typename GeomTraits::Point_3>& points,
                        const Neighbor_graph<GeomTraits>& graph, const Detection_parameters& p,
                        Curvatures& curvatures)
{
  if (!p.local_scale || points.empty()) return;
  const std::vector<double> spacing = local_spacings<ConcurrencyTag>(points, graph);
  std::vector<double> sorted = spacing;
  const double typical = median_of(sorted);
  if (!(typical > 0)) return;
  for_each_block<ConcurrencyTag>(spacing.size(), 4096, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i)
      if (spacing[i] > 0) curvatures[i].local_scale = scale_of_spacing(spacing[i], typical);
  });
}

} // namespace internal
} // namespace Feature_curves
} // namespace CGAL

#endif // CGAL_FEATURE_CURVES_INTERNAL_LOCAL_SCALE_H
