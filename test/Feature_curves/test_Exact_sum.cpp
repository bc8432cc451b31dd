// Tests of internal::Exact_sum, the sum of the average spacing: exact sums
// that naive summation gets wrong, the rounding of a tie, and the same bits
// whatever the order of the terms or their split into parts (as tiles).
#include <CGAL/Feature_curves/internal/Exact_sum.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

using CGAL::Feature_curves::internal::Exact_sum;

namespace {

double exact_sum(const std::vector<double>& terms)
{
  Exact_sum s;
  for (double t : terms) s.add(t);
  return s.value();
}

TEST(ExactSum, SumsThatRoundingLoses)
{
  EXPECT_EQ(exact_sum({}), 0.0);
  EXPECT_EQ(exact_sum({1e16, 1.0, -1e16}), 1.0); // naively 0
  // Ten times the double nearest 0.1 is 1 + 5.55e-17, which rounds to 1.
  EXPECT_EQ(exact_sum(std::vector<double>(10, 0.1)), 1.0);
  double naive = 0;
  for (int i = 0; i < 10; ++i) naive += 0.1;
  EXPECT_NE(naive, 1.0) << "the case shows nothing if naive summation gets it right";
  // 1 + 2^-53 is a tie, rounded to even (1); a tiny positive rest breaks it upwards.
  const double half_ulp = std::ldexp(1.0, -53);
  EXPECT_EQ(exact_sum({1.0, half_ulp}), 1.0);
  EXPECT_EQ(exact_sum({1.0, half_ulp, 1e-300}), std::nextafter(1.0, 2.0));
  EXPECT_EQ(exact_sum({1e-300, half_ulp, 1.0}), std::nextafter(1.0, 2.0));
}

TEST(ExactSum, TheSameBitsInAnyOrderAndSplit)
{
  std::mt19937 rng(42);
  std::lognormal_distribution<double> term(0.0, 3.0);
  std::vector<double> terms(20000);
  for (double& t : terms) t = term(rng);
  const double reference = exact_sum(terms);
  int naive_differs = 0;
  for (int trial = 0; trial < 5; ++trial) {
    std::shuffle(terms.begin(), terms.end(), rng);
    EXPECT_EQ(exact_sum(terms), reference) << trial;
    double naive = 0;
    for (double t : terms) naive += t;
    naive_differs += naive != reference;
    // In parts, as the tiles of a run: their partials merged.
    Exact_sum whole;
    for (std::size_t begin = 0; begin < terms.size(); begin += 3000 + 700 * std::size_t(trial)) {
      Exact_sum part;
      for (std::size_t i = begin; i < std::min(terms.size(), begin + 3000 + 700 * std::size_t(trial)); ++i)
        part.add(terms[i]);
      whole.add_partials(part.partials());
    }
    EXPECT_EQ(whole.value(), reference) << trial;
  }
  EXPECT_GT(naive_differs, 0) << "the orders tried do not change the naive sum: the test shows nothing";
}

} // namespace
