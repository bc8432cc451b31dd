// Tests of internal/Point_grid.h on its own, the fixed-radius search of
// phases 2 to 4: every ball query against brute force (members only, the
// boundary included), for radii below, at and far above the cell size, for
// centres inside and outside the members' box; the order of the calls fixed
// and the same for a grid built in parallel; degenerate grids (no members,
// coincident members, an extent of 2^20 cells and more).
#include <CGAL/Feature_curves/internal/Point_grid.h>

#include "synthetic_shapes.h"

#include <CGAL/tags.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

namespace {

namespace FCI = CGAL::Feature_curves::internal;
using namespace feature_curves_testing;

typedef FCI::Point_grid<Kernel> Grid;

// The members within `radius` of `center` (squared distances compared as the
// grid compares them), sorted.
std::vector<std::uint32_t> brute_force_ball(const std::vector<Point_3>& points,
                                            const std::vector<std::uint32_t>& members, const Point_3& center,
                                            double radius)
{
  std::vector<std::uint32_t> inside;
  for (std::uint32_t i : members)
    if ((points[i] - center).squared_length() <= radius * radius) inside.push_back(i);
  std::sort(inside.begin(), inside.end());
  return inside;
}

std::vector<std::uint32_t> ball(const Grid& grid, const Point_3& center, double radius)
{
  std::vector<std::uint32_t> found;
  grid.for_each_in_ball(center, radius, [&](std::uint32_t i) { found.push_back(i); });
  return found;
}

std::vector<std::uint32_t> sorted(std::vector<std::uint32_t> v)
{
  std::sort(v.begin(), v.end());
  return v;
}

// 4000 points in [-1, 1]^3, every third a member.
struct Cloud
{
  std::vector<Point_3> points;
  std::vector<std::uint32_t> members;
};

Cloud random_cloud()
{
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Cloud c;
  for (std::uint32_t i = 0; i < 4000; ++i) {
    c.points.emplace_back(u(rng), u(rng), u(rng));
    if (i % 3 == 0) c.members.push_back(i);
  }
  return c;
}

TEST(PointGrid, BallsAreThoseOfBruteForceAtEveryRadius)
{
  const Cloud c = random_cloud();
  const double cell = 0.1;
  const Grid grid(c.points, c.members, cell);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.5, 1.5); // some centres outside the box
  std::size_t mismatches = 0, found = 0;
  for (double radius : {0.0, 0.03, 0.1, 0.25, 1.0, 5.0}) // 5: the scan of all members
    for (int q = 0; q < 200; ++q) {
      const Point_3 center = q % 4 == 0 ? c.points[std::size_t(q) * 7] : Point_3(u(rng), u(rng), u(rng));
      const std::vector<std::uint32_t> expected = brute_force_ball(c.points, c.members, center, radius);
      mismatches += sorted(ball(grid, center, radius)) != expected;
      found += expected.size();
    }
  EXPECT_EQ(mismatches, 0u);
  EXPECT_GT(found, 10000u); // the queries are not all empty
}

// Points on the integer grid, queried at integer radii: members exactly on
// the sphere are inside; non-members at the centre are not reported.
TEST(PointGrid, TheBoundaryIsInsideAndOnlyMembersAreReported)
{
  std::vector<Point_3> points;
  std::vector<std::uint32_t> members;
  for (int x = -3; x <= 3; ++x)
    for (int y = -3; y <= 3; ++y)
      for (int z = -3; z <= 3; ++z) {
        if ((x + y + z) % 2 == 0) members.push_back(std::uint32_t(points.size()));
        points.emplace_back(x, y, z);
      }
  const Grid grid(points, members, 1.0);
  // Around (0, 0, 1), a non-member: its 6 axis neighbours at distance 1 are
  // members (coordinate sums of even parity).
  EXPECT_EQ(ball(grid, Point_3(0, 0, 1), 0.5).size(), 0u);
  EXPECT_EQ(ball(grid, Point_3(0, 0, 1), 1.0).size(), 6u);
  // Around the origin, a member: itself, no member at distance 1 (odd sums),
  // the 12 at distance sqrt(2).
  EXPECT_EQ(ball(grid, Point_3(0, 0, 0), 1.0).size(), 1u);
  EXPECT_EQ(ball(grid, Point_3(0, 0, 0), std::sqrt(2.0)).size(), 13u);
  EXPECT_EQ(sorted(ball(grid, Point_3(0, 0, 0), 2.0)),
            brute_force_ball(points, members, Point_3(0, 0, 0), 2.0));
}

TEST(PointGrid, OrderIsFixedAndTheSameForAParallelBuild)
{
  const Cloud c = random_cloud();
  const Grid sequential(c.points, c.members, 0.1);
  const Grid parallel(c.points, c.members, 0.1, CGAL::Parallel_if_available_tag());
  EXPECT_EQ(sequential.members(), parallel.members());
  EXPECT_EQ(sorted(sequential.members()), c.members);
  for (int q = 0; q < 50; ++q) {
    const Point_3& center = c.points[std::size_t(q) * 31];
    const std::vector<std::uint32_t> first = ball(sequential, center, 0.3);
    EXPECT_EQ(ball(sequential, center, 0.3), first);
    EXPECT_EQ(ball(parallel, center, 0.3), first);
  }
}

TEST(PointGrid, EmptyGridsAndNegativeOrNanRadiiReportNothing)
{
  const Cloud c = random_cloud();
  const Grid empty(c.points, {}, 0.1);
  EXPECT_TRUE(ball(empty, Point_3(0, 0, 0), 10.0).empty());
  const Grid grid(c.points, c.members, 0.1);
  EXPECT_TRUE(ball(grid, Point_3(0, 0, 0), -1.0).empty());
  EXPECT_TRUE(ball(grid, Point_3(0, 0, 0), std::nan("")).empty());
  EXPECT_FALSE(ball(grid, Point_3(0, 0, 0), 0.5).empty());
}

TEST(PointGrid, CoincidentMembersAreFoundAtRadiusZero)
{
  const std::vector<Point_3> points(5, Point_3(0.25, -0.5, 3.0));
  const Grid grid(points, {0, 1, 2, 3, 4}, 0.1);
  EXPECT_EQ(sorted(ball(grid, Point_3(0.25, -0.5, 3.0), 0.0)), (std::vector<std::uint32_t>{0, 1, 2, 3, 4}));
  EXPECT_TRUE(ball(grid, Point_3(0.25, -0.5, 3.1), 0.05).empty());
}

// Members 1e9 apart with cells of 1e-3 asked for: the grid widens its cells
// to 2^20 per axis, and still answers exactly, at both ends and between.
TEST(PointGrid, AnExtentOfMoreThan2To20CellsStillAnswersExactly)
{
  std::vector<Point_3> points;
  std::vector<std::uint32_t> members;
  for (int i = 0; i < 50; ++i) {
    points.emplace_back(1e-3 * i, 0, 0);
    points.emplace_back(1e9 - 1e-3 * i, 1e9, -1e9);
    points.emplace_back(5e8 + i, 5e8, 0);
  }
  for (std::uint32_t i = 0; i < points.size(); ++i) members.push_back(i);
  const Grid grid(points, members, 1e-3);
  for (const Point_3& center : {Point_3(0, 0, 0), Point_3(1e9, 1e9, -1e9), Point_3(5e8 + 10, 5e8, 0)})
    for (double radius : {1e-3, 0.02, 20.0, 2e9})
      EXPECT_EQ(sorted(ball(grid, center, radius)), brute_force_ball(points, members, center, radius))
        << "centre " << center << ", radius " << radius;
}

} // namespace
