// Tests of the concept NeighborSearch and of its two models,
// CGAL/Feature_curves/Point_kd_tree_search.h (the default) and
// CGAL/Feature_curves/Orthogonal_neighbor_search.h (CGAL's
// Orthogonal_k_neighbor_search): the same typed tests for both, against brute
// force under the tie rule of the concept (by squared distance, then by
// index), so that the two give identical rows; then both through phase 1 and
// the whole detection, which must not depend on the model.
#include <CGAL/Feature_curves/Orthogonal_neighbor_search.h>
#include <CGAL/Feature_curves/Point_kd_tree_search.h>
#include <CGAL/Feature_curves/compute_principal_curvatures.h>
#include <CGAL/Feature_curves/detect_feature_curves.h>

#include "analytic_surfaces.h"

#include <CGAL/tags.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <random>
#include <utility>
#include <vector>

namespace {

namespace FC = CGAL::Feature_curves;
namespace FCP = CGAL::Feature_curves::parameters;
using namespace feature_curves_testing;

// The first min(k, n) indices of the order (squared distance to points[i], index).
std::vector<std::uint32_t> brute_force_row(const std::vector<Point_3>& points, std::size_t i, std::size_t k)
{
  std::vector<std::pair<double, std::uint32_t>> all;
  for (std::size_t j = 0; j < points.size(); ++j)
    all.emplace_back(CGAL::squared_distance(points[i], points[j]), std::uint32_t(j));
  k = std::min(k, all.size());
  std::partial_sort(all.begin(), all.begin() + k, all.end());
  std::vector<std::uint32_t> row;
  for (std::size_t j = 0; j < k; ++j) row.push_back(all[j].second);
  return row;
}

// Points of a cube's faces snapped to a grid of step 1/16 (planes of equal
// coordinates, many ties in distance, duplicates), one in ten off the grid.
std::vector<Point_3> snapped_cube(std::size_t n)
{
  std::mt19937 rng(11);
  std::uniform_int_distribution<int> face(0, 5), step(-16, 16);
  std::uniform_real_distribution<double> off_grid(-1.0, 1.0);
  std::vector<Point_3> points;
  for (std::size_t i = 0; i < n; ++i) {
    double c[3];
    const int f = face(rng), axis = f / 2;
    c[axis] = (f % 2) ? 1.0 : -1.0;
    c[(axis + 1) % 3] = i % 10 == 0 ? off_grid(rng) : step(rng) / 16.0;
    c[(axis + 2) % 3] = step(rng) / 16.0;
    points.emplace_back(c[0], c[1], c[2]);
  }
  return points;
}

// A regular grid of 9 x 9 x 9 integer points: every distance a tie.
std::vector<Point_3> integer_grid()
{
  std::vector<Point_3> points;
  for (int x = 0; x < 9; ++x)
    for (int y = 0; y < 9; ++y)
      for (int z = 0; z < 9; ++z) points.emplace_back(x, y, z);
  return points;
}

// Rows of `points` that differ from brute force, over every `stride`-th point.
template <class Search, class Tag = CGAL::Sequential_tag>
std::size_t mismatching_rows(const std::vector<Point_3>& points, std::size_t k, std::size_t stride = 1)
{
  const auto tree = Search().template build<Tag>(points);
  std::vector<std::uint32_t> row;
  std::size_t mismatches = 0;
  for (std::size_t i = 0; i < points.size(); i += stride) {
    tree.nearest(i, k, row);
    mismatches += row != brute_force_row(points, i, k);
  }
  return mismatches;
}

template <class Search>
class NeighborSearchModel : public ::testing::Test
{};

typedef ::testing::Types<FC::Point_kd_tree_search, FC::Orthogonal_neighbor_search> Searches;
TYPED_TEST_SUITE(NeighborSearchModel, Searches);

TYPED_TEST(NeighborSearchModel, RowsAreBruteForceOnPlanesOfEqualCoordinates)
{
  const std::vector<Point_3> points = snapped_cube(3000);
  for (std::size_t k : {1u, 7u, 24u, 60u}) EXPECT_EQ((mismatching_rows<TypeParam>(points, k, 3)), 0u) << "k " << k;
}

TYPED_TEST(NeighborSearchModel, RowsAreBruteForceOnAGridWhereEveryDistanceTies)
{
  const std::vector<Point_3> points = integer_grid();
  for (std::size_t k : {2u, 7u, 19u, 27u, 33u}) EXPECT_EQ((mismatching_rows<TypeParam>(points, k)), 0u) << "k " << k;
}

TYPED_TEST(NeighborSearchModel, RowsAreBruteForceOnARandomCloudAndForKAboveN)
{
  const std::vector<Point_3> points = sample_sphere_patch(500, 1.0, 1.0).points;
  EXPECT_EQ((mismatching_rows<TypeParam>(points, 24)), 0u);
  EXPECT_EQ((mismatching_rows<TypeParam>(points, 500, 50)), 0u);
  EXPECT_EQ((mismatching_rows<TypeParam>(points, 700, 50)), 0u);
}

TYPED_TEST(NeighborSearchModel, ParallelBuildGivesTheRowsOfTheSequentialOne)
{
  const std::vector<Point_3> points = sample_cube(40000);
  EXPECT_EQ((mismatching_rows<TypeParam, CGAL::Parallel_if_available_tag>(points, 24, 97)), 0u);
}

TYPED_TEST(NeighborSearchModel, OrderIsAPermutationOfTheIndices)
{
  const std::vector<Point_3> points = snapped_cube(1000);
  const auto tree = TypeParam().template build<CGAL::Sequential_tag>(points);
  std::vector<std::uint32_t> order(tree.order().begin(), tree.order().end());
  std::sort(order.begin(), order.end());
  ASSERT_EQ(order.size(), points.size());
  for (std::size_t i = 0; i < order.size(); ++i) ASSERT_EQ(order[i], i);
}

// Phase 1 fits the same rows with either model, so its curvatures are equal
// to the last bit; so are the curves of the detection (the cube's edges).
TEST(NeighborSearchParameter, CurvaturesAndCurvesDoNotDependOnTheModel)
{
  const std::vector<Point_3> points = sample_cube(8000);
  const auto ours = FC::compute_principal_curvatures(points);
  const auto cgal = FC::compute_principal_curvatures(points, FCP::neighbor_search(FC::Orthogonal_neighbor_search()));
  ASSERT_EQ(ours.size(), cgal.size());
  std::size_t different = 0;
  for (std::size_t i = 0; i < ours.size(); ++i)
    different += ours[i].k_max != cgal[i].k_max || ours[i].k_min != cgal[i].k_min ||
                 ours[i].normal != cgal[i].normal || ours[i].valid != cgal[i].valid;
  EXPECT_EQ(different, 0u);

  const auto curves = FC::detect_feature_curves(points);
  const auto cgal_curves = FC::detect_feature_curves(points, FCP::neighbor_search(FC::Orthogonal_neighbor_search()));
  EXPECT_GE(curves.polylines.size(), 12u);
  EXPECT_EQ(curves.polylines, cgal_curves.polylines);
  EXPECT_EQ(curves.statistics.parameters.noise, cgal_curves.statistics.parameters.noise);
}

} // namespace
