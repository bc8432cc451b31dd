// SPDX-License-Identifier: GPL-3.0-or-later
// The value of a given rank among more values than memory holds, exactly:
// the median local spacing of a tiled cloud, whose values are in the
// tiles' files.
#ifndef CGAL_FEATURE_CURVES_INTERNAL_TILES_VALUE_OF_RANK_H
#define CGAL_FEATURE_CURVES_INTERNAL_TILES_VALUE_OF_RANK_H

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace CGAL {
namespace Feature_curves {
namespace internal {
namespace tiles {

// The value of rank `rank` (0-based, in increasing order) of the values that
// `for_each_value(f)` passes to f, all of them in [lo, hi]: what
// std::nth_element gives at `rank` on them all.  Each round counts them in
// bins over the range that holds the rank and narrows the range to its bin,
// until at most `held` values are left in it; those are then selected.  A
// round passes over the values twice; a few rounds do.
template <class ForEachValue>
double value_of_rank(const ForEachValue& for_each_value, std::uint64_t rank, double lo, double hi,
                     std::uint64_t held = std::uint64_t(1) << 22)
{
  constexpr std::size_t bins = 1 << 16;
  std::uint64_t below = 0; // values under lo
  for (;;) {
    if (!(lo < hi)) return lo; // every value left is lo
    // Monotone in v, so that each bin holds a range of values.
    auto bin = [&](double v) {
      const double b = (v - lo) / (hi - lo) * double(bins);
      return std::min<std::size_t>(bins - 1, std::size_t(std::max(0.0, b)));
    };
    std::uint64_t in_range = 0;
    std::vector<std::uint64_t> count(bins, 0);
    for_each_value([&](double v) {
      if (v >= lo && v <= hi) ++count[bin(v)], ++in_range;
    });
    if (in_range <= held) break;
    std::size_t b = 0;
    for (; b + 1 < bins && below + count[b] <= rank; ++b) below += count[b];
    // The range of the values in bin b: those above it are above its largest.
    double new_lo = hi, new_hi = lo;
    for_each_value([&](double v) {
      if (v >= lo && v <= hi && bin(v) == b) new_lo = std::min(new_lo, v), new_hi = std::max(new_hi, v);
    });
    lo = new_lo;
    hi = new_hi;
  }
  std::vector<double> kept;
  for_each_value([&](double v) {
    if (v >= lo && v <= hi) kept.push_back(v);
  });
  const std::size_t at = std::size_t(rank - below);
  std::nth_element(kept.begin(), kept.begin() + std::ptrdiff_t(at), kept.end());
  return kept[at];
}

} // namespace tiles
} // namespace internal
} // namespace Feature_curves
} // namespace CGAL

#endif // CGAL_FEATURE_CURVES_INTERNAL_TILES_VALUE_OF_RANK_H
