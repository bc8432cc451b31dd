// Tests of internal::tiles::value_of_rank(), the median local spacing of a
// tiled cloud: against std::nth_element on the same values, with few held
// in memory (so that the ranges narrow over several rounds), with repeated
// values, outliers far out, and all values equal.
#include <CGAL/Feature_curves/internal/tiles/Value_of_rank.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

using CGAL::Feature_curves::internal::tiles::value_of_rank;

namespace {

double nth(std::vector<double> v, std::size_t rank)
{
  std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(rank), v.end());
  return v[rank];
}

// value_of_rank over `values`, passed as a stream, with `held` values in memory at most.
double streamed(const std::vector<double>& values, std::size_t rank, std::uint64_t held, int* passes = nullptr)
{
  const double lo = *std::min_element(values.begin(), values.end());
  const double hi = *std::max_element(values.begin(), values.end());
  return value_of_rank(
    [&](auto&& f) {
      if (passes) ++*passes;
      for (double v : values) f(v);
    },
    rank, lo, hi, held);
}

// Spacings as a tiled cloud has them: most near one value, a few sparse
// points far out, many repeated.
std::vector<double> spacings(std::size_t n, unsigned seed)
{
  std::mt19937 rng(seed);
  std::lognormal_distribution<double> typical(0.0, 0.05);
  std::uniform_real_distribution<double> far(10.0, 1e4);
  std::vector<double> v;
  for (std::size_t i = 0; i < n; ++i) {
    if (i % 97 == 0) v.push_back(far(rng));
    else if (i % 50 == 0) v.push_back(v[i / 2]); // a repeated value
    else v.push_back(typical(rng));
  }
  return v;
}

TEST(ValueOfRank, EveryRankIsNthElementsWithFewValuesHeld)
{
  const std::vector<double> v = spacings(20000, 3);
  for (std::size_t rank : {std::size_t(0), std::size_t(1), std::size_t(777), v.size() / 3, v.size() / 2, v.size() - 2,
                           v.size() - 1}) {
    int passes = 0;
    EXPECT_EQ(streamed(v, rank, 50, &passes), nth(v, rank)) << "rank " << rank;
    // At the median, in the dense cluster, the range narrows at least once
    // (two passes) before the selection (two more); the first and last ranks
    // end alone in their bin at once.
    if (rank == v.size() / 2) EXPECT_GE(passes, 4) << "the test would not test the rounds";
  }
  // With everything held, one counting pass and the selection.
  int passes = 0;
  EXPECT_EQ(streamed(v, v.size() / 2, v.size(), &passes), nth(v, v.size() / 2));
  EXPECT_EQ(passes, 2);
}

TEST(ValueOfRank, MediansOfManyDrawsAreNthElements)
{
  for (unsigned seed = 0; seed < 20; ++seed) {
    const std::vector<double> v = spacings(5000 + 37 * seed, seed);
    EXPECT_EQ(streamed(v, v.size() / 2, 10), nth(v, v.size() / 2)) << "seed " << seed;
  }
}

TEST(ValueOfRank, EqualValuesAndTwoValues)
{
  const std::vector<double> same(1000, 0.25);
  EXPECT_EQ(streamed(same, 500, 10), 0.25);
  std::vector<double> two(1000, 1.0);
  std::fill(two.begin(), two.begin() + 400, 0.5);
  EXPECT_EQ(streamed(two, 399, 10), 0.5);
  EXPECT_EQ(streamed(two, 400, 10), 1.0);
  // Two neighbouring doubles.
  std::vector<double> close(1000, 1.0);
  std::fill(close.begin(), close.begin() + 700, std::nextafter(1.0, 0.0));
  EXPECT_EQ(streamed(close, 699, 10), std::nextafter(1.0, 0.0));
  EXPECT_EQ(streamed(close, 700, 10), 1.0);
}

} // namespace
