// SPDX-License-Identifier: GPL-3.0-or-later
// A sum of doubles without rounding error, rounded once at the end.
#ifndef CGAL_FEATURE_CURVES_INTERNAL_EXACT_SUM_H
#define CGAL_FEATURE_CURVES_INTERNAL_EXACT_SUM_H

#include <cmath>
#include <cstddef>
#include <utility>
#include <vector>

namespace CGAL {
namespace Feature_curves {
namespace internal {

// The exact sum of finite doubles, kept as non-overlapping partials of
// increasing magnitude (Shewchuk's expansions): each addition is split into
// the rounded sum and its error, which two-sum gives exactly.  value() is the
// exact sum rounded to nearest, ties to even: it does not depend on the order
// of the additions, so that a cloud's average spacing is the same to the last
// bit whether its terms are summed in one pass or tile by tile (the curves are
// sensitive to that last bit).  The partials of a part can be merged into
// another sum with add_partials().
class Exact_sum
{
public:
  void add(double x)
  {
    std::size_t kept = 0;
    for (double y : m_partials) {
      if (std::abs(x) < std::abs(y)) std::swap(x, y);
      const double high = x + y;
      const double low = y - (high - x); // exact: |x| >= |y|
      if (low != 0) m_partials[kept++] = low;
      x = high;
    }
    m_partials.resize(kept);
    m_partials.push_back(x);
  }

  void add_partials(const std::vector<double>& partials)
  {
    for (double p : partials) add(p);
  }

  const std::vector<double>& partials() const { return m_partials; }

  double value() const
  {
    if (m_partials.empty()) return 0;
    std::size_t n = m_partials.size() - 1;
    double high = m_partials[n], low = 0;
    // From the largest partial down, until a sum is inexact.
    while (n > 0) {
      const double x = high, y = m_partials[--n];
      high = x + y;
      low = y - (high - x);
      if (low != 0) break;
    }
    // The rest, below `low`, decides a tie of the rounding of high + low.
    if (n > 0 && ((low < 0 && m_partials[n - 1] < 0) || (low > 0 && m_partials[n - 1] > 0))) {
      const double y = 2 * low, x = high + y;
      if (y == x - high) high = x;
    }
    return high;
  }

private:
  std::vector<double> m_partials;
};

} // namespace internal
} // namespace Feature_curves
} // namespace CGAL

#endif // CGAL_FEATURE_CURVES_INTERNAL_EXACT_SUM_H
