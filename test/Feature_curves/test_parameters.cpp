// Tests of CGAL/Feature_curves/parameters.h: the package's own named
// parameters, chained with CGAL's and joined to CGAL's packs by combine().
#include <CGAL/Feature_curves/parameters.h>
#include <CGAL/Feature_curves/compute_principal_curvatures.h>
#include <CGAL/Feature_curves/Growing_sphere_neighborhood.h>

#include "synthetic_shapes.h"

#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/property_map.h>

#include <gtest/gtest.h>

#include <functional>
#include <type_traits>
#include <utility>
#include <vector>

namespace {

namespace FC = CGAL::Feature_curves;
namespace FCP = CGAL::Feature_curves::parameters;
namespace FNP = CGAL::Feature_curves::internal_np;
namespace CNP = CGAL::internal_np;
using namespace feature_curves_testing;
using CGAL::parameters::get_parameter;
using CGAL::parameters::is_default_parameter;

typedef std::pair<Point_3, Vector_3> Point_with_normal;
typedef CGAL::First_of_pair_property_map<Point_with_normal> Point_map;
typedef CGAL::Second_of_pair_property_map<Point_with_normal> Normal_map;
typedef FC::Principal_curvatures<Kernel> Curvatures;

template <class NP, class Tag>
constexpr bool is_default(const NP&, Tag)
{
  return is_default_parameter<NP, Tag>::value;
}

// A pack of CGAL's parameters combined with every parameter of the package:
// each value is found by get_parameter, with its type; parameters given nowhere
// stay default.
TEST(Parameters, CombineKeepsEveryValueOfBothPacks)
{
  int calls = 0;
  const std::function<bool(double)> callback = [&](double) { return ++calls > 0; };
  const FC::Growing_sphere_neighborhood policy(0.25, 4);
  const auto cgal = CGAL::parameters::point_map(Point_map())
                      .normal_map(Normal_map())
                      .degree_fitting(3)
                      .degree_monge(2)
                      .neighbor_radius(0.75)
                      .callback(callback);
  const auto np = FCP::combine(cgal, FCP::number_of_neighbors(18), FCP::neighbor_radius_factor(3.5),
                               FCP::ridge_threshold(2.5), FCP::valley_threshold(-1.5),
                               FCP::correlation_threshold(0.7), FCP::correlation_radius(1.25),
                               FCP::ellipsoid_ratio(0.3), FCP::neighborhood_policy(policy),
                               FCP::gap_cone_angle(20.0), FCP::maximum_gap_length(4.0),
                               FCP::join_t_junctions(false), FCP::minimum_curve_length(6.0),
                               FCP::principal_curvatures_map(7), FCP::candidate_map(8u),
                               FCP::feature_point_map('f'));

  // CGAL's.
  static_assert(std::is_same<std::decay_t<decltype(get_parameter(np, CNP::point_map))>, Point_map>::value, "");
  static_assert(std::is_same<std::decay_t<decltype(get_parameter(np, CNP::normal_map))>, Normal_map>::value, "");
  EXPECT_EQ(get_parameter(np, CNP::degree_fitting), 3);
  EXPECT_EQ(get_parameter(np, CNP::degree_monge), 2);
  EXPECT_EQ(get_parameter(np, CNP::neighbor_radius), 0.75);
  const std::function<bool(double)> stored = get_parameter(np, CNP::callback);
  EXPECT_TRUE(stored(0.5));
  EXPECT_EQ(calls, 1);
  // The package's.
  EXPECT_EQ(get_parameter(np, FNP::number_of_neighbors), 18);
  EXPECT_EQ(get_parameter(np, FNP::neighbor_radius_factor), 3.5);
  EXPECT_EQ(get_parameter(np, FNP::ridge_threshold), 2.5);
  EXPECT_EQ(get_parameter(np, FNP::valley_threshold), -1.5);
  EXPECT_EQ(get_parameter(np, FNP::correlation_threshold), 0.7);
  EXPECT_EQ(get_parameter(np, FNP::correlation_radius), 1.25);
  EXPECT_EQ(get_parameter(np, FNP::ellipsoid_ratio), 0.3);
  const FC::Growing_sphere_neighborhood found = get_parameter(np, FNP::neighborhood_policy);
  EXPECT_EQ(found.initial_fraction(), 0.25);
  EXPECT_EQ(found.number_of_steps(), 4u);
  EXPECT_EQ(get_parameter(np, FNP::gap_cone_angle), 20.0);
  EXPECT_EQ(get_parameter(np, FNP::maximum_gap_length), 4.0);
  EXPECT_EQ(get_parameter(np, FNP::join_t_junctions), false);
  EXPECT_EQ(get_parameter(np, FNP::minimum_curve_length), 6.0);
  EXPECT_EQ(get_parameter(np, FNP::principal_curvatures_map), 7);
  EXPECT_EQ(get_parameter(np, FNP::candidate_map), 8u);
  EXPECT_EQ(get_parameter(np, FNP::feature_point_map), 'f');
  static_assert(std::is_same<std::decay_t<decltype(get_parameter(np, FNP::join_t_junctions))>, bool>::value, "");
  static_assert(std::is_same<std::decay_t<decltype(get_parameter(np, FNP::candidate_map))>, unsigned>::value, "");

  // Present: not default.  Absent: default.
  EXPECT_FALSE(is_default(np, CNP::point_map));
  EXPECT_FALSE(is_default(np, CNP::callback));
  EXPECT_FALSE(is_default(np, FNP::number_of_neighbors));
  EXPECT_FALSE(is_default(np, FNP::feature_point_map));
  EXPECT_TRUE(is_default(np, CNP::geom_traits));
  EXPECT_TRUE(is_default(cgal, FNP::number_of_neighbors));
  EXPECT_TRUE(is_default(FCP::ridge_threshold(1.0), FNP::valley_threshold));
}

// The package's free functions return CGAL packs, so CGAL's members chain
// after them, and combine() joins several of the package's own.
TEST(Parameters, OwnParametersChainWithCgalMembers)
{
  const auto np = FCP::ridge_threshold(2.0).point_map(Point_map()).degree_fitting(4);
  EXPECT_EQ(get_parameter(np, FNP::ridge_threshold), 2.0);
  EXPECT_EQ(get_parameter(np, CNP::degree_fitting), 4);
  EXPECT_FALSE(is_default(np, CNP::point_map));
  const auto own = FCP::combine(FCP::ridge_threshold(2.0), FCP::valley_threshold(-3.0), FCP::number_of_neighbors(9));
  EXPECT_EQ(get_parameter(own, FNP::ridge_threshold), 2.0);
  EXPECT_EQ(get_parameter(own, FNP::valley_threshold), -3.0);
  EXPECT_EQ(get_parameter(own, FNP::number_of_neighbors), 9);
}

// A pack starting from CGAL::parameters::point_map(...) works with the
// lookups the package's functions make (Point_set_processing_3_np_helper for
// the maps and the kernel, choose_parameter for the rest) ...
TEST(Parameters, PackStartingFromCgalPointMapWorksWithTheLookups)
{
  typedef std::vector<Point_with_normal> Range;
  const auto np = FCP::combine(CGAL::parameters::point_map(Point_map()).normal_map(Normal_map()),
                               FCP::number_of_neighbors(12), FCP::ridge_threshold(0.8));
  typedef std::decay_t<decltype(np)> NP;
  typedef CGAL::Point_set_processing_3_np_helper<Range, NP> Helper;
  static_assert(std::is_same<Helper::Const_point_map, Point_map>::value, "point map found");
  static_assert(std::is_same<Helper::Normal_map, Normal_map>::value, "normal map found");
  static_assert(std::is_same<Helper::Geom_traits, Kernel>::value, "kernel deduced from the point map");
  static_assert(Helper::has_normal_map(), "");
  const Range range{{Point_3(1, 2, 3), Vector_3(0, 0, 1)}};
  EXPECT_EQ(get(Helper::get_const_point_map(range, np), range.front()), Point_3(1, 2, 3));
  EXPECT_EQ(get(Helper::get_normal_map(range, np), range.front()), Vector_3(0, 0, 1));
  EXPECT_EQ(CGAL::parameters::choose_parameter(get_parameter(np, FNP::ridge_threshold), 0.1), 0.8);
  EXPECT_EQ(CGAL::parameters::choose_parameter(get_parameter(np, FNP::valley_threshold), -0.1), -0.1);
}

// ... and through compute_principal_curvatures: points stored with normals
// and read through the combined pack give bitwise the results of the plain
// points with the same own parameter (k = 12, degree 3), and differ from
// those with k = 24 (so k was read).
TEST(Parameters, CombinedPackDrivesComputePrincipalCurvatures)
{
  const std::vector<Point_3> points = sample_sphere(1500, 1.0, 0.001, 5);
  std::vector<Point_with_normal> pwn;
  for (const Point_3& p : points) pwn.emplace_back(p, p - CGAL::ORIGIN);
  int calls = 0;
  const std::function<bool(double)> callback = [&](double) { return ++calls > 0; };
  const auto combined = FC::compute_principal_curvatures<CGAL::Sequential_tag>(
    pwn, FCP::combine(CGAL::parameters::point_map(Point_map()).normal_map(Normal_map()).degree_fitting(3),
                      FCP::number_of_neighbors(12), CGAL::parameters::callback(callback)));
  const auto plain = FC::compute_principal_curvatures<CGAL::Sequential_tag>(
    points, FCP::number_of_neighbors(12).degree_fitting(3));
  const auto other_k = FC::compute_principal_curvatures<CGAL::Sequential_tag>(
    points, CGAL::parameters::degree_fitting(3));
  ASSERT_EQ(combined.size(), plain.size());
  EXPECT_GT(calls, 0);
  std::size_t differ = 0;
  for (std::size_t i = 0; i < plain.size(); ++i) {
    EXPECT_EQ(combined[i].k_max, plain[i].k_max);
    EXPECT_EQ(combined[i].k_min, plain[i].k_min);
    EXPECT_EQ(combined[i].normal, plain[i].normal);
    EXPECT_EQ(combined[i].d_max, plain[i].d_max);
    differ += other_k[i].k_max != plain[i].k_max ? 1 : 0;
  }
  EXPECT_GT(differ, plain.size() / 2);
}

// combine() with default_values() is neutral: on either side the values are
// those of the other pack and absent parameters stay default; on the right
// the type itself is unchanged; a single pack is returned as is.
TEST(Parameters, CombiningWithDefaultValuesIsNeutral)
{
  const auto np = CGAL::parameters::degree_fitting(3).point_map(Point_map());
  const auto right = FCP::combine(np, CGAL::parameters::default_values());
  const auto left = FCP::combine(CGAL::parameters::default_values(), np);
  const auto own_left = FCP::combine(CGAL::parameters::default_values(), FCP::number_of_neighbors(7));
  const auto both = FCP::combine(CGAL::parameters::default_values(), CGAL::parameters::default_values());
  static_assert(std::is_same<std::decay_t<decltype(right)>, std::decay_t<decltype(np)>>::value, "");
  EXPECT_EQ(&FCP::combine(np), &np);
  for (int v : {get_parameter(right, CNP::degree_fitting), get_parameter(left, CNP::degree_fitting)}) EXPECT_EQ(v, 3);
  EXPECT_EQ(get_parameter(own_left, FNP::number_of_neighbors), 7);
  EXPECT_FALSE(is_default(left, CNP::point_map));
  EXPECT_FALSE(is_default(right, CNP::point_map));
  EXPECT_TRUE(is_default(left, CNP::normal_map));
  EXPECT_TRUE(is_default(right, FNP::ridge_threshold));
  EXPECT_TRUE(is_default(both, CNP::point_map));
  EXPECT_TRUE(is_default(both, FNP::number_of_neighbors));

  // Through compute_principal_curvatures: identical to the pack alone.
  const std::vector<Point_3> points = sample_sphere(800, 1.0, 0.0, 6);
  const auto a = FC::compute_principal_curvatures<CGAL::Sequential_tag>(points, FCP::number_of_neighbors(7));
  const auto b = FC::compute_principal_curvatures<CGAL::Sequential_tag>(points, own_left);
  const auto c = FC::compute_principal_curvatures<CGAL::Sequential_tag>(
    points, FCP::combine(FCP::number_of_neighbors(7), CGAL::parameters::default_values()));
  const auto d = FC::compute_principal_curvatures<CGAL::Sequential_tag>(points, both);
  const auto e = FC::compute_principal_curvatures<CGAL::Sequential_tag>(points);
  for (std::size_t i = 0; i < points.size(); ++i) {
    EXPECT_EQ(a[i].k_max, b[i].k_max);
    EXPECT_EQ(a[i].k_max, c[i].k_max);
    EXPECT_EQ(d[i].k_max, e[i].k_max);
    EXPECT_EQ(a[i].normal, b[i].normal);
  }
}

} // namespace
