// Tests of the clamped B-spline basis of the parametric fitter
// (internal/parametric/Bspline_basis.h) against analytic answers: the clamped
// uniform knots, the knot span at the ends and at the knots, the partition of
// unity, the Bernstein polynomials of a single span and the values 1/6, 2/3,
// 1/6 of the uniform cubic at a knot, the interpolation of the end control
// points and the end tangents, linear precision, and the derivative curve
// against central differences.
#include <CGAL/Feature_curves/internal/parametric/Bspline_basis.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <random>
#include <vector>

namespace P = CGAL::Feature_curves::internal::parametric;

namespace {

const int cubic = 3;

// The parameters 0, 1 and n - 1 evenly spaced between them, then the knots.
std::vector<double> parameters(const std::vector<double>& U, std::size_t n)
{
  std::vector<double> t;
  for (std::size_t i = 0; i <= n; ++i) t.push_back(double(i) / double(n));
  t.insert(t.end(), U.begin(), U.end());
  return t;
}

// The four basis functions of a cubic that do not vanish at t, by control point.
std::vector<double> basis_by_control_point(const std::vector<double>& U, std::size_t m, double t)
{
  const std::size_t k = P::find_span(U, cubic, m, t);
  double N[8];
  P::basis_functions(U, cubic, k, t, N);
  std::vector<double> all(m, 0.0);
  for (std::size_t j = 0; j <= 3; ++j) all[k - 3 + j] = N[j];
  return all;
}

std::vector<P::V3> random_control_points(std::size_t m, unsigned seed)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<P::V3> control;
  for (std::size_t i = 0; i < m; ++i) {
    const double x = u(rng), y = u(rng), z = u(rng);
    control.emplace_back(x, y, z);
  }
  return control;
}

} // namespace

// m control points: 0 four times, the m - 4 interior knots j / (m - 3), 1 four times.
TEST(ParametricBsplines, ClampedUniformKnots)
{
  EXPECT_EQ(P::clamped_uniform_knots(4), (std::vector<double>{0, 0, 0, 0, 1, 1, 1, 1}));
  const std::vector<double> U = P::clamped_uniform_knots(7);
  const std::vector<double> expected{0, 0, 0, 0, 0.25, 0.5, 0.75, 1, 1, 1, 1};
  ASSERT_EQ(U.size(), expected.size());
  for (std::size_t i = 0; i < U.size(); ++i) EXPECT_DOUBLE_EQ(U[i], expected[i]) << i;
  for (std::size_t m = 4; m <= 30; ++m) {
    const std::vector<double> V = P::clamped_uniform_knots(m);
    ASSERT_EQ(V.size(), m + 4) << m;
    for (std::size_t i = 1; i < V.size(); ++i) EXPECT_LE(V[i - 1], V[i]) << m;
  }
}

// The span [U[k], U[k+1]) holds t, p <= k <= n - 1: at 0 (and below) the
// first span, at 1 (and above) the last one, closed at 1.
TEST(ParametricBsplines, KnotSpanAtTheEndsAndAtTheKnots)
{
  const std::size_t m = 7;
  const std::vector<double> U = P::clamped_uniform_knots(m); // interior knots at indices 4, 5, 6
  EXPECT_EQ(P::find_span(U, cubic, m, 0.0), 3u);
  EXPECT_EQ(P::find_span(U, cubic, m, -0.5), 3u);
  EXPECT_EQ(P::find_span(U, cubic, m, 1.0), m - 1);
  EXPECT_EQ(P::find_span(U, cubic, m, 1.5), m - 1);
  EXPECT_EQ(P::find_span(U, cubic, m, std::nextafter(1.0, 0.0)), m - 1);
  EXPECT_EQ(P::find_span(U, cubic, m, std::nextafter(0.0, 1.0)), 3u);
  EXPECT_EQ(P::find_span(U, cubic, m, 0.25), 4u);
  EXPECT_EQ(P::find_span(U, cubic, m, std::nextafter(0.25, 0.0)), 3u);
  EXPECT_EQ(P::find_span(U, cubic, m, 0.5), 5u);
  EXPECT_EQ(P::find_span(U, cubic, m, 0.75), 6u);
  for (double t : parameters(U, 200)) {
    const std::size_t k = P::find_span(U, cubic, m, t);
    ASSERT_GE(k, 3u);
    ASSERT_LE(k, m - 1);
    EXPECT_LE(U[k], t) << t;
    EXPECT_TRUE(t < U[k + 1] || (k == m - 1 && t == 1.0)) << t;
  }
  // A single span (a Bezier curve): always span 3.
  const std::vector<double> bezier = P::clamped_uniform_knots(4);
  for (double t : {0.0, 0.3, 1.0}) EXPECT_EQ(P::find_span(bezier, cubic, 4, t), 3u) << t;
}

// The basis functions are non-negative and sum to 1 everywhere on [0, 1].
TEST(ParametricBsplines, PartitionOfUnity)
{
  for (std::size_t m : {4u, 5u, 7u, 12u}) {
    const std::vector<double> U = P::clamped_uniform_knots(m);
    for (double t : parameters(U, 300)) {
      const std::vector<double> N = basis_by_control_point(U, m, t);
      double sum = 0;
      for (double v : N) {
        EXPECT_GE(v, -1e-15) << "m " << m << ", t " << t;
        sum += v;
      }
      EXPECT_NEAR(sum, 1.0, 1e-14) << "m " << m << ", t " << t;
    }
  }
}

// With four control points the basis is Bernstein's: C(3, j) t^j (1 - t)^(3 - j).
TEST(ParametricBsplines, SingleSpanIsBernstein)
{
  const std::vector<double> U = P::clamped_uniform_knots(4);
  const double binomial[4] = {1, 3, 3, 1};
  for (int i = 0; i <= 100; ++i) {
    const double t = i / 100.0;
    const std::vector<double> N = basis_by_control_point(U, 4, t);
    for (int j = 0; j <= 3; ++j)
      EXPECT_NEAR(N[std::size_t(j)], binomial[j] * std::pow(t, j) * std::pow(1 - t, 3 - j), 1e-15)
        << "t " << t << ", j " << j;
  }
}

// Away from the clamped ends the knots are uniform, and at a knot the cubic
// basis is 1/6, 2/3, 1/6 (and 0 for the function starting there).
TEST(ParametricBsplines, UniformCubicAtAKnot)
{
  const std::size_t m = 10; // interior knots j / 7 at indices 4 to 9
  const std::vector<double> U = P::clamped_uniform_knots(m);
  const double t = U[7]; // 4 / 7: the supports of functions 4, 5 and 6 are uniform
  ASSERT_EQ(P::find_span(U, cubic, m, t), 7u);
  double N[8];
  P::basis_functions(U, cubic, 7, t, N);
  EXPECT_NEAR(N[0], 1.0 / 6, 1e-14);
  EXPECT_NEAR(N[1], 2.0 / 3, 1e-14);
  EXPECT_NEAR(N[2], 1.0 / 6, 1e-14);
  EXPECT_NEAR(N[3], 0.0, 1e-14);
}

// A clamped spline starts at its first control point and ends at its last,
// with the tangents 3 (P1 - P0) / U[4] and 3 (P[m-1] - P[m-2]) / (1 - U[m-1]).
TEST(ParametricBsplines, ClampedEndsInterpolateTheEndControlPoints)
{
  for (std::size_t m : {4u, 6u, 9u}) {
    SCOPED_TRACE(m);
    const std::vector<double> U = P::clamped_uniform_knots(m);
    const std::vector<P::V3> control = random_control_points(m, 42);
    EXPECT_LT((P::evaluate_bspline(U, cubic, control, 0.0) - control.front()).norm(), 1e-15);
    EXPECT_LT((P::evaluate_bspline(U, cubic, control, 1.0) - control.back()).norm(), 1e-15);

    std::vector<double> dU;
    std::vector<P::V3> dP;
    P::derivative_bspline(U, cubic, control, dU, dP);
    ASSERT_EQ(dU.size(), U.size() - 2);
    ASSERT_EQ(dP.size(), m - 1);
    const P::V3 start = 3 * (control[1] - control[0]) / U[4];
    const P::V3 end = 3 * (control[m - 1] - control[m - 2]) / (1 - U[m - 1]);
    EXPECT_LT((P::evaluate_bspline(dU, 2, dP, 0.0) - start).norm(), 1e-12 * start.norm());
    EXPECT_LT((P::evaluate_bspline(dU, 2, dP, 1.0) - end).norm(), 1e-12 * end.norm());
  }
}

// Control points at the Greville abscissae (U[i+1] + U[i+2] + U[i+3]) / 3 of
// a line give the line itself, linear in the parameter: C(t) = a + t (b - a).
TEST(ParametricBsplines, LinearPrecision)
{
  const std::size_t m = 8;
  const std::vector<double> U = P::clamped_uniform_knots(m);
  const P::V3 a(1, -2, 0.5), b(-3, 4, 2);
  std::vector<P::V3> control;
  for (std::size_t i = 0; i < m; ++i) control.push_back(a + (U[i + 1] + U[i + 2] + U[i + 3]) / 3 * (b - a));
  for (double t : parameters(U, 100))
    EXPECT_LT((P::evaluate_bspline(U, cubic, control, t) - (a + t * (b - a))).norm(), 1e-14) << t;
}

// The derivative curve (degree 2, and its own derivative of degree 1) against
// central differences of the curve, h = 1e-5, at parameters that no step
// carries across a knot: within a span the difference of a cubic is off by
// h^2 / 6 times its third derivative, that of a quadratic only by rounding.
TEST(ParametricBsplines, DerivativeAgainstFiniteDifferences)
{
  const std::size_t m = 9;
  const std::vector<double> U = P::clamped_uniform_knots(m);
  const std::vector<P::V3> control = random_control_points(m, 7);
  std::vector<double> dU, ddU;
  std::vector<P::V3> dP, ddP;
  P::derivative_bspline(U, cubic, control, dU, dP);
  P::derivative_bspline(dU, 2, dP, ddU, ddP);
  auto C = [&](double t) { return P::evaluate_bspline(U, cubic, control, t); };
  auto D = [&](double t) { return P::evaluate_bspline(dU, 2, dP, t); };
  const double h = 1e-5;
  double largest = 0;
  for (int i = 0; i < 200; ++i) {
    const double t = (i + 0.5) / 200.0; // the knots are j / 6
    const P::V3 first = (C(t + h) - C(t - h)) / (2 * h);
    const P::V3 second = (D(t + h) - D(t - h)) / (2 * h);
    EXPECT_LT((D(t) - first).norm(), 1e-6 * (1 + D(t).norm())) << t;
    EXPECT_LT((P::evaluate_bspline(ddU, 1, ddP, t) - second).norm(), 1e-5 * (1 + second.norm())) << t;
    largest = std::max(largest, D(t).norm());
  }
  EXPECT_GT(largest, 1.0); // a curve that moves: the comparison says something
}
