// SPDX-License-Identifier: GPL-3.0-or-later
// The parallel building blocks the phases share: a loop over [0, n) cut into
// fixed blocks and the offsets of their outputs, two tasks at once, and a sort, each run in parallel with
// Parallel_tag and giving the same result with either tag.
#ifndef CGAL_FEATURE_CURVES_INTERNAL_PARALLEL_BLOCKS_H
#define CGAL_FEATURE_CURVES_INTERNAL_PARALLEL_BLOCKS_H

#include <CGAL/for_each.h>
#include <CGAL/tags.h>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/parallel_invoke.h>
#include <tbb/parallel_sort.h>
#endif

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Feature_curves {
namespace internal {

// f(begin, end) for the blocks [b * block, min(n, (b + 1) * block)), at once
// with Parallel_tag.
template <class ConcurrencyTag, class F>
void for_each_block(std::size_t n, std::size_t block, const F& f)
{
  std::vector<std::uint32_t> blocks((n + block - 1) / block);
  std::iota(blocks.begin(), blocks.end(), 0u);
  CGAL::for_each<ConcurrencyTag>(blocks, [&](std::uint32_t b) {
    f(b * block, std::min(n, (b + 1) * block));
    return true;
  });
}

// Where the output of each block starts when block [begin, end) of
// for_each_block writes count(begin, end) items: one offset per block, then
// the total.  The counts run in parallel with Parallel_tag.
template <class ConcurrencyTag, class Count>
std::vector<std::size_t> block_offsets(std::size_t n, std::size_t block, const Count& count)
{
  std::vector<std::size_t> offset((n + block - 1) / block + 1, 0);
  for_each_block<ConcurrencyTag>(n, block, [&](std::size_t begin, std::size_t end) {
    offset[begin / block + 1] = count(begin, end);
  });
  std::partial_sum(offset.begin(), offset.end(), offset.begin());
  return offset;
}

// f() and g(), at once with Parallel_tag (each may run parallel loops of
// its own), one after the other otherwise.
template <class ConcurrencyTag, class F, class G>
void run_together(const F& f, const G& g)
{
#ifdef CGAL_LINKED_WITH_TBB
  if (std::is_convertible<ConcurrencyTag, CGAL::Parallel_tag>::value) {
    tbb::parallel_invoke(f, g);
    return;
  }
#endif
  f();
  g();
}

// std::sort, or tbb::parallel_sort with Parallel_tag: the same order when
// `less` is a total order.
template <class ConcurrencyTag, class Iterator, class Less>
void sort_with(Iterator first, Iterator last, const Less& less)
{
#ifdef CGAL_LINKED_WITH_TBB
  if (std::is_convertible<ConcurrencyTag, CGAL::Parallel_tag>::value) {
    tbb::parallel_sort(first, last, less);
    return;
  }
#endif
  std::sort(first, last, less);
}

} // namespace internal
} // namespace Feature_curves
} // namespace CGAL

#endif // CGAL_FEATURE_CURVES_INTERNAL_PARALLEL_BLOCKS_H
