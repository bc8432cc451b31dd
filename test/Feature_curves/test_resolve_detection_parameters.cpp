// Tests of resolve_detection_parameters() and of the phases called one by
// one with its result: the defaults against their rules on a cloud of known
// spacing, the parameters a run reports, the phases against
// detect_feature_curves() bit for bit (a noisy cube, whose noise raises k,
// and fandisk), and the refusals, which repeat the refused value.
#include <CGAL/Feature_curves/detect_feature_curves.h>
#include <CGAL/Feature_curves/resolve_detection_parameters.h>

#include "feature_shapes.h"
#include "models.h"

#include <CGAL/IO/read_points.h>
#include <CGAL/compute_average_spacing.h>
#include <CGAL/tags.h>

#include <gtest/gtest.h>

#include <iterator>
#include <string>
#include <vector>

namespace FC = CGAL::Feature_curves;
namespace FP = CGAL::Feature_curves::parameters;
using namespace feature_curves_testing;

namespace {

typedef FC::Default_parameters D;

// The five public phase calls, as the manual shows them.
template <class Tag, class NP>
Network run_phases(const std::vector<Point_3>& points, const NP& np)
{
  const FC::Detection_parameters p = FC::resolve_detection_parameters<Tag>(points, np);
  const auto curvatures = FC::compute_principal_curvatures<Tag>(points, p, np);
  const auto candidates = FC::select_feature_candidates<Tag>(curvatures, p);
  const auto features = FC::filter_feature_candidates<Tag>(points, curvatures, candidates, p, np);
  Network grown = FC::grow_feature_curves<Tag>(points, curvatures, features, p, np);
  return FC::chain_feature_curves<Tag>(points, candidates, std::move(grown), p, np);
}

void expect_same_parameters(const FC::Detection_parameters& a, const FC::Detection_parameters& b)
{
  EXPECT_EQ(a.average_spacing, b.average_spacing);
  EXPECT_EQ(a.noise, b.noise);
  EXPECT_EQ(a.scale_neighbors, b.scale_neighbors);
  EXPECT_EQ(a.number_of_neighbors, b.number_of_neighbors);
  EXPECT_EQ(a.degree_fitting, b.degree_fitting);
  EXPECT_EQ(a.degree_monge, b.degree_monge);
  EXPECT_EQ(a.neighbor_radius, b.neighbor_radius);
  EXPECT_EQ(a.ridge_threshold, b.ridge_threshold);
  EXPECT_EQ(a.valley_threshold, b.valley_threshold);
  EXPECT_EQ(a.correlation_radius, b.correlation_radius);
  EXPECT_EQ(a.ellipsoid_ratio, b.ellipsoid_ratio);
  EXPECT_EQ(a.correlation_threshold, b.correlation_threshold);
  EXPECT_EQ(a.maximum_gap_length, b.maximum_gap_length);
  EXPECT_EQ(a.gap_cone_angle, b.gap_cone_angle);
  EXPECT_EQ(a.join_t_junctions, b.join_t_junctions);
  EXPECT_EQ(a.minimum_curve_length, b.minimum_curve_length);
}

template <class Tag, class NP>
void expect_phases_reproduce_detect(const std::vector<Point_3>& points, const NP& np, const std::string& what)
{
  const Network whole = FC::detect_feature_curves<Tag>(points, np);
  const Network phases = run_phases<Tag>(points, np);
  ASSERT_FALSE(whole.polylines.empty()) << what;
  EXPECT_TRUE(phases.polylines == whole.polylines) << what << ": " << phases.size() << " curves against "
                                                   << whole.size();
  EXPECT_TRUE(phases.types == whole.types) << what;
  EXPECT_TRUE(phases.junctions == whole.junctions) << what << ": " << phases.junctions.size()
                                                   << " junctions against " << whole.junctions.size();
  EXPECT_EQ(phases.statistics.gaps_bridged, whole.statistics.gaps_bridged) << what;
  EXPECT_EQ(phases.statistics.t_junctions, whole.statistics.t_junctions) << what;
  expect_same_parameters(phases.statistics.parameters, whole.statistics.parameters);
}

std::string refusal(const std::function<void()>& run)
{
  try {
    run();
  } catch (const FC::Invalid_input_error& e) {
    return e.what();
  }
  return "(accepted)";
}

} // namespace

// On a clean cube the scale is CGAL's average spacing, k the default, and
// every length and threshold its rule in Default_parameters.
TEST(ResolveDetectionParameters, DefaultsFollowTheSpacing)
{
  const std::vector<Point_3> points = sample_cube(20000, 1.0, 0.0, 7);
  const double s = CGAL::compute_average_spacing<CGAL::Sequential_tag>(points, 6);
  const FC::Detection_parameters p = FC::resolve_detection_parameters(points);
  EXPECT_NEAR(p.average_spacing, s, 1e-12 * s);
  EXPECT_LT(p.noise, 0.05 * s) << "a clean cube has no noise beyond the misfit at its edges";
  EXPECT_EQ(p.number_of_neighbors, D::number_of_neighbors);
  EXPECT_EQ(p.scale_neighbors, D::number_of_neighbors);
  EXPECT_EQ(p.degree_fitting, 2u);
  EXPECT_EQ(p.degree_monge, 2u);
  const double omega = 2.5 * p.average_spacing;
  EXPECT_NEAR(p.neighbor_radius, omega, 1e-15 * omega);
  EXPECT_NEAR(p.ridge_threshold, 0.5 / omega, 1e-12 / omega);
  EXPECT_NEAR(p.valley_threshold, -0.5 / omega, 1e-12 / omega);
  EXPECT_NEAR(p.correlation_radius, 3 * omega, 1e-12 * omega);
  EXPECT_EQ(p.ellipsoid_ratio, 0.5);
  EXPECT_EQ(p.correlation_threshold, 0.75);
  EXPECT_NEAR(p.maximum_gap_length, 4 * omega, 1e-12 * omega);
  EXPECT_EQ(p.gap_cone_angle, 30.0);
  EXPECT_TRUE(p.join_t_junctions);
  EXPECT_NEAR(p.minimum_curve_length, 3 * omega, 1e-12 * omega);
}

// Noise of 0.3 spacings raises k to 24 * 3 and omega by sqrt(3); given
// values are taken as they are.
TEST(ResolveDetectionParameters, NoiseRaisesKAndGivenValuesStand)
{
  const std::vector<Point_3> clean = sample_cube(20000, 1.0, 0.0, 7);
  const double s = CGAL::compute_average_spacing<CGAL::Sequential_tag>(clean, 6);
  const std::vector<Point_3> noisy = sample_cube(20000, 1.0, 0.3 * s, 7);
  const FC::Detection_parameters p = FC::resolve_detection_parameters(noisy);
  const double ratio = double(p.number_of_neighbors) / 24.0;
  EXPECT_NEAR(p.noise / p.average_spacing, 0.1 * ratio, 0.1 * 0.5 / 24 + 1e-12) << "k = round(24 sigma / 0.1 s)";
  EXPECT_GT(p.number_of_neighbors, 48u);
  EXPECT_NEAR(p.neighbor_radius, 2.5 * p.average_spacing * std::sqrt(ratio), 1e-12 * s);
  EXPECT_NEAR(p.ridge_threshold, 0.5 * std::pow(ratio, 0.25) / p.neighbor_radius, 1e-9 / s);

  const FC::Detection_parameters given = FC::resolve_detection_parameters(
    noisy, FP::combine(FP::number_of_neighbors(30), CGAL::parameters::neighbor_radius(0.25),
                       FP::correlation_radius(0.6), FP::join_t_junctions(false), FP::gap_cone_angle(20.0)));
  EXPECT_EQ(given.number_of_neighbors, 30u);
  EXPECT_EQ(given.scale_neighbors, 30u);
  EXPECT_EQ(given.neighbor_radius, 0.25);
  EXPECT_EQ(given.correlation_radius, 0.6);
  EXPECT_NEAR(given.maximum_gap_length, 1.0, 1e-15);
  EXPECT_FALSE(given.join_t_junctions);
  EXPECT_EQ(given.gap_cone_angle, 20.0);
}

TEST(ResolveDetectionParameters, RunReportsWhatItUsed)
{
  const std::vector<Point_3> points = sample_cube(15000, 1.0, 0.0, 3);
  const Network net = FC::detect_feature_curves(points);
  expect_same_parameters(net.statistics.parameters, FC::resolve_detection_parameters(points));
}

// The phases one by one give exactly the curves of the main call: on a noisy
// cube (k raised by the noise, both concurrency tags) and on fandisk.
TEST(ResolveDetectionParameters, PhasesReproduceDetectOnANoisyCube)
{
  const std::vector<Point_3> clean = sample_cube(20000, 1.0, 0.0, 11);
  const double s = CGAL::compute_average_spacing<CGAL::Sequential_tag>(clean, 6);
  const std::vector<Point_3> noisy = sample_cube(20000, 1.0, 0.25 * s, 11);
  expect_phases_reproduce_detect<CGAL::Sequential_tag>(noisy, CGAL::parameters::default_values(), "noisy cube");
  expect_phases_reproduce_detect<CGAL::Parallel_if_available_tag>(noisy, CGAL::parameters::default_values(),
                                                                  "noisy cube, parallel");
  // Duplicated points, which every phase merges.
  std::vector<Point_3> doubled = noisy;
  doubled.insert(doubled.end(), noisy.begin(), noisy.begin() + 5000);
  expect_phases_reproduce_detect<CGAL::Sequential_tag>(doubled, FP::join_t_junctions(false), "with duplicates");
}

TEST(ResolveDetectionParameters, PhasesReproduceDetectOnFandisk)
{
  const std::string file = model_path("fandisk.off");
  FEATURE_CURVES_NEED_MODEL(file);
  std::vector<Point_3> points;
  ASSERT_TRUE(CGAL::IO::read_points(file, std::back_inserter(points)));
  expect_phases_reproduce_detect<CGAL::Parallel_if_available_tag>(points, CGAL::parameters::default_values(),
                                                                  "fandisk");
}

// A refused value is named and repeated.
TEST(ResolveDetectionParameters, RefusalsRepeatTheValue)
{
  const std::vector<Point_3> points = sample_cube(3000, 1.0, 0.0, 5);
  auto resolve = [&](const auto& np) { return [&points, np] { FC::resolve_detection_parameters(points, np); }; };
  EXPECT_EQ(refusal(resolve(FP::correlation_threshold(1.5))), "Feature_curves: correlation_threshold must be in [0, 1], got 1.5");
  EXPECT_EQ(refusal(resolve(FP::join_t_junctions(2))), "Feature_curves: join_t_junctions must be true or false, got 2");
  EXPECT_EQ(refusal(resolve(FP::ellipsoid_ratio(0.0))), "Feature_curves: ellipsoid_ratio must be in (0, 1], got 0");
  EXPECT_EQ(refusal(resolve(FP::gap_cone_angle(90.0))), "Feature_curves: gap_cone_angle must be in (0, 90) degrees, got 90");
  EXPECT_EQ(refusal(resolve(FP::ridge_threshold(-1.0))),
            "Feature_curves: ridge_threshold must be positive (+infinity: no ridges), got -1");
  EXPECT_EQ(refusal(resolve(CGAL::parameters::neighbor_radius(-2.0))),
            "Feature_curves: neighbor_radius must be a positive finite length, got -2");
  EXPECT_EQ(refusal(resolve(FP::number_of_neighbors(3))),
            "Feature_curves: number_of_neighbors must be an integer in [6, 10000]: a jet of degree 2 needs that many points, got 3");
  EXPECT_EQ(refusal(resolve(FP::minimum_curve_length(-1.0))),
            "Feature_curves: minimum_curve_length must be a non-negative finite length, got -1");
  // The controls: values in range pass, true and false as numbers too.
  EXPECT_EQ(refusal(resolve(FP::join_t_junctions(0))), "(accepted)");
  EXPECT_EQ(refusal(resolve(FP::correlation_threshold(1.0))), "(accepted)");
}

// Parameters that did not come from resolve_detection_parameters() are checked by each phase.
TEST(ResolveDetectionParameters, PhasesCheckTheParametersTheyGet)
{
  const std::vector<Point_3> points = sample_cube(3000, 1.0, 0.0, 5);
  const FC::Detection_parameters good = FC::resolve_detection_parameters(points);
  const auto curvatures = FC::compute_principal_curvatures(points, good);
  const auto candidates = FC::select_feature_candidates(curvatures, good);
  FC::Detection_parameters empty; // never resolved
  EXPECT_NE(refusal([&] { FC::compute_principal_curvatures(points, empty); }), "(accepted)");
  EXPECT_NE(refusal([&] { FC::filter_feature_candidates(points, curvatures, candidates, empty); }), "(accepted)");
  EXPECT_NE(refusal([&] { FC::grow_feature_curves(points, curvatures, candidates, empty); }), "(accepted)");
  EXPECT_NE(refusal([&] { FC::chain_feature_curves(points, candidates, Network(), empty); }), "(accepted)");
  const std::vector<FC::Feature_type> too_short(10, FC::Feature_type::NONE);
  EXPECT_EQ(refusal([&] { FC::filter_feature_candidates(points, curvatures, too_short, good); }),
            "Feature_curves: candidates must have one value per input point (3000), not 10");
}
