// Tests of the accuracy metrics of the evaluation harness
// (benchmark/Feature_curves/evaluation/metrics.h), on layouts whose scores are
// known by hand, and sanity checks of its synthetic shapes.
#include "evaluation/metrics.h"
#include "evaluation/shapes.h"
#include "models.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>
#include <vector>

using namespace feature_curves_evaluation;

namespace {

const double s = 0.01; // the unit of the metrics

// A straight polyline from (x0, y, 0) to (x1, y, 0), with vertices every 0.7 s
// (not a multiple of the sampling step).
Polyline line(double x0, double x1, double y = 0.0, double z = 0.0)
{
  Polyline p;
  const std::size_t pieces = std::size_t(std::ceil(std::abs(x1 - x0) / (0.7 * s)));
  for (std::size_t k = 0; k <= pieces; ++k) p.emplace_back(x0 + (x1 - x0) * double(k) / pieces, y, z);
  return p;
}

Sample_set samples(const std::vector<Polyline>& polylines, Feature_type type = Feature_type::RIDGE)
{
  return sample_polylines(polylines, std::vector<Feature_type>(polylines.size(), type), s / 4);
}

} // namespace

// ---------------------------------------------------------------------------
// Resampling.

TEST(EvaluationSampling, OpenPolylineIsSampledEvenlyWithBothEnds)
{
  const Sample_set set = samples({line(0, 10 * s)});
  ASSERT_EQ(set.size(), 41u); // 10 s at s / 4: 40 pieces
  for (std::size_t i = 0; i < set.size(); ++i) EXPECT_NEAR(set.points[i].x(), i * s / 4, 1e-12);
  EXPECT_EQ(set.number_of_curves(), 1u);
  EXPECT_FALSE(set.closed[0]);
}

TEST(EvaluationSampling, StepIsAnUpperBound)
{
  // 10.1 s: 41 pieces of 10.1 / 41 s.
  const Sample_set set = samples({line(0, 10.1 * s)});
  ASSERT_EQ(set.size(), 42u);
  EXPECT_NEAR(set.points[1].x(), 10.1 * s / 41, 1e-12);
  EXPECT_NEAR(set.points.back().x(), 10.1 * s, 1e-12);
}

TEST(EvaluationSampling, ClosedPolylineDoesNotRepeatItsStart)
{
  const Polyline square{Point_3(0, 0, 0), Point_3(s, 0, 0), Point_3(s, s, 0), Point_3(0, s, 0), Point_3(0, 0, 0)};
  const Sample_set set = samples({square});
  EXPECT_TRUE(set.closed[0]);
  EXPECT_EQ(set.size(), 16u); // perimeter 4 s
}

TEST(EvaluationSampling, DegeneratePolylinesGiveOneSampleOrNone)
{
  const Sample_set set = samples({Polyline{Point_3(1, 2, 3)}, Polyline{}, Polyline{Point_3(0, 0, 0), Point_3(0, 0, 0)}});
  EXPECT_EQ(set.size(), 2u);
  EXPECT_EQ(set.number_of_curves(), 3u);
  EXPECT_EQ(set.begin[1] - set.begin[0], 1u);
  EXPECT_EQ(set.begin[2] - set.begin[1], 0u);
}

TEST(EvaluationSampling, DistanceIsRefinedToTheSegments)
{
  // Samples of the x axis every s / 4; a query above the middle of two samples
  // is 0.5 s from the line, more than that from both samples.
  const Sample_set set = samples({line(0, 10 * s)});
  const Nearest_sample nearest(set);
  EXPECT_NEAR(nearest(Point_3(1.125 * s, 0.5 * s, 0)).distance, 0.5 * s, 1e-12);
  // Beyond the end: the distance to the end point.
  EXPECT_NEAR(nearest(Point_3(13 * s, 4 * s, 0)).distance, 5 * s, 1e-12);
  // Labelled points are not joined.
  const Sample_set points = sample_points({Point_3(0, 0, 0), Point_3(s, 0, 0)});
  EXPECT_NEAR(Nearest_sample(points)(Point_3(0.5 * s, 0.5 * s, 0)).distance, std::sqrt(0.5) * s, 1e-12);
}

// ---------------------------------------------------------------------------
// Precision, recall, F1, distances, Err.

TEST(EvaluationCurveScores, IdenticalCurvesScoreOne)
{
  const std::vector<Polyline> truth{line(0, 40 * s), line(0, 40 * s, 20 * s)};
  const Curve_scores c = score_curves(samples(truth), samples(truth), s);
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_DOUBLE_EQ(c.precision[k], 1.0);
    EXPECT_DOUBLE_EQ(c.recall[k], 1.0);
    EXPECT_DOUBLE_EQ(c.f1[k], 1.0);
  }
  EXPECT_NEAR(c.mean_distance, 0.0, 1e-12);
  EXPECT_NEAR(c.err, 0.0, 1e-12);
  EXPECT_DOUBLE_EQ(c.type_agreement, 1.0);
}

TEST(EvaluationCurveScores, ShiftedByThreeSpacingsScoresOnlyAtFour)
{
  const Curve_scores c = score_curves(samples({line(0, 40 * s, 3 * s)}), samples({line(0, 40 * s)}), s);
  EXPECT_DOUBLE_EQ(c.precision[0], 0.0);
  EXPECT_DOUBLE_EQ(c.recall[0], 0.0);
  EXPECT_DOUBLE_EQ(c.f1[0], 0.0);
  EXPECT_DOUBLE_EQ(c.precision[1], 0.0);
  EXPECT_DOUBLE_EQ(c.recall[1], 0.0);
  EXPECT_DOUBLE_EQ(c.precision[2], 1.0);
  EXPECT_DOUBLE_EQ(c.recall[2], 1.0);
  EXPECT_DOUBLE_EQ(c.f1[2], 1.0);
  EXPECT_NEAR(c.mean_distance, 3.0, 1e-9);
  // Every distance is 3: exp(3) for all, no variance.  Err does not see a
  // uniform shift (a property of the thesis' definition).
  EXPECT_NEAR(c.err, 0.0, 1e-9);
}

TEST(EvaluationCurveScores, HalfTheTruthMissingGivesRecallOneHalf)
{
  // Truth 400 s long, detected its first 200.1 s (the cut between two true
  // samples): true samples up to t s past the cut are recalled at tolerance t.
  const Curve_scores c = score_curves(samples({line(0, 200.1 * s)}), samples({line(0, 400 * s)}), s);
  const double n = 1601; // true samples
  EXPECT_NEAR(c.recall[0], 805 / n, 1e-12);
  EXPECT_NEAR(c.recall[1], 809 / n, 1e-12);
  EXPECT_NEAR(c.recall[2], 817 / n, 1e-12);
  EXPECT_NEAR(c.recall[0], 0.5, 0.005);
  EXPECT_DOUBLE_EQ(c.precision[0], 1.0);
  EXPECT_NEAR(c.f1[0], 2 * c.recall[0] / (1 + c.recall[0]), 1e-12);
  EXPECT_GT(c.err, 1e70); // distances up to 200 s: Err explodes
}

TEST(EvaluationCurveScores, SpuriousCurveHalvesPrecision)
{
  const Curve_scores c =
    score_curves(samples({line(0, 40 * s), line(0, 40 * s, 50 * s)}), samples({line(0, 40 * s)}), s);
  EXPECT_NEAR(c.precision[2], 0.5, 1e-12);
  EXPECT_DOUBLE_EQ(c.recall[2], 1.0);
  EXPECT_NEAR(c.f1[2], 2 * 0.5 / 1.5, 1e-12);
  EXPECT_NEAR(c.mean_distance, 25.0, 1e-9);
}

TEST(EvaluationCurveScores, ErrIsTheVarianceOfExpDistance)
{
  // Two true points, 0 and 1 s from the only detected point: w = {1, e}.
  const Sample_set detected = sample_points({Point_3(0, 0, 0)});
  const Sample_set truth = sample_points({Point_3(0, 0, 0), Point_3(0, s, 0)});
  const Curve_scores c = score_curves(detected, truth, s);
  const double e = std::exp(1.0);
  EXPECT_NEAR(c.err, (e - 1) * (e - 1) / 4, 1e-12);
  EXPECT_DOUBLE_EQ(c.recall[1], 1.0);
}

TEST(EvaluationCurveScores, PointLabelsAreSamples)
{
  // Flagged points 1.5 s off the truth, every s along it.
  std::vector<Point_3> flagged;
  for (int i = 0; i <= 40; ++i) flagged.emplace_back(i * s, 1.5 * s, 0);
  const Curve_scores c = score_curves(sample_points(flagged), samples({line(0, 40 * s)}), s);
  EXPECT_DOUBLE_EQ(c.precision[0], 0.0);
  EXPECT_DOUBLE_EQ(c.precision[1], 1.0);
  EXPECT_DOUBLE_EQ(c.recall[0], 0.0); // 1.5 s or more from every flag
  EXPECT_DOUBLE_EQ(c.recall[1], 1.0); // at most sqrt(1.5^2 + 0.5^2) = 1.58 s
  EXPECT_TRUE(std::isnan(c.type_agreement));
}

TEST(EvaluationCurveScores, NothingDetected)
{
  const Curve_scores c = score_curves(Sample_set(), samples({line(0, 40 * s)}), s);
  EXPECT_TRUE(std::isnan(c.precision[1]));
  EXPECT_DOUBLE_EQ(c.recall[1], 0.0);
  EXPECT_DOUBLE_EQ(c.f1[1], 0.0);
  EXPECT_TRUE(std::isinf(c.err));
  EXPECT_TRUE(std::isnan(c.mean_distance));
}

TEST(EvaluationCurveScores, RegionLeavesSamplesOut)
{
  // A spurious curve at x > 50 s is outside the scored region; the truth
  // outside it is not counted either.
  const Scoring_region region = [](const Point_3& p) { return p.x() <= 45.1 * s; };
  const Curve_scores c = score_curves(samples({line(0, 40 * s), line(60 * s, 100 * s)}),
                                      samples({line(0, 100 * s, 0.0, 30 * s), line(0, 40 * s)}), s,
                                      default_tolerances(), region);
  EXPECT_DOUBLE_EQ(c.precision[2], 1.0);
  EXPECT_NEAR(c.recall[2], 161.0 / (161 + 181), 1e-12); // the second truth, of 161 + 181 counted samples
}

TEST(EvaluationCurveScores, TypeAgreement)
{
  const std::vector<Polyline> truth{line(0, 40 * s)};
  const Curve_scores wrong = score_curves(samples(truth, Feature_type::VALLEY), samples(truth, Feature_type::RIDGE), s);
  EXPECT_DOUBLE_EQ(wrong.type_agreement, 0.0);
  EXPECT_DOUBLE_EQ(wrong.f1[0], 1.0); // the scores do not look at types
}

// ---------------------------------------------------------------------------
// Chamfer and Hausdorff distances.

TEST(EvaluationDistances, UnitBoxScaleIsOneOverTheLargestSide)
{
  EXPECT_DOUBLE_EQ(unit_box_scale({Point_3(0, 0, 0), Point_3(2, 1, 0.5), Point_3(1, -0.5, 0)}), 0.5);
  EXPECT_TRUE(std::isnan(unit_box_scale({})));
  EXPECT_TRUE(std::isnan(unit_box_scale({Point_3(1, 1, 1)})));
}

// Two parallel lines 3 s apart, sampled at the same abscissas: every nearest
// distance is 3 s, so both the Chamfer and the Hausdorff distances are 3 s
// times the scale.
TEST(EvaluationDistances, ParallelLines)
{
  const double scale = 0.5;
  const Distance_scores d = score_distances(samples({line(0, 40 * s, 3 * s)}), samples({line(0, 40 * s)}), scale);
  EXPECT_NEAR(d.detected_to_truth, 3 * s * scale, 1e-12);
  EXPECT_NEAR(d.truth_to_detected, 3 * s * scale, 1e-12);
  EXPECT_NEAR(d.chamfer, 3 * s * scale, 1e-12);
  EXPECT_NEAR(d.hausdorff, 3 * s * scale, 1e-12);
}

// The detection covers the first half of the truth exactly and adds a point
// 10 s away: from the detection, the mean is 10 s over its 81 samples; from
// the truth, the second half is 0 to 20 s from the detection's end; the
// Hausdorff distance is the farthest of all, 20 s.
TEST(EvaluationDistances, DirectedMeansAndTheLargestDistance)
{
  const Sample_set truth = samples({line(0, 40 * s)});
  const Sample_set detected = samples({line(0, 20 * s), Polyline{Point_3(10 * s, 10 * s, 0)}});
  const Distance_scores d = score_distances(detected, truth, 1.0);
  EXPECT_NEAR(d.detected_to_truth, 10 * s / 82, 1e-12);
  // Truth samples k = 0..160 at k s / 4; those beyond 20 s are k s / 4 - 20 s
  // from its end, unless the added point is nearer (never: it is 10 s up).
  double sum = 0;
  for (int k = 81; k <= 160; ++k) sum += k * s / 4 - 20 * s;
  EXPECT_NEAR(d.truth_to_detected, sum / 161, 1e-12);
  EXPECT_NEAR(d.chamfer, 0.5 * (10 * s / 82 + sum / 161), 1e-12);
  EXPECT_NEAR(d.hausdorff, 20 * s, 1e-12);
  // Point to point: a detection between two true samples is at a distance from them.
  const Distance_scores between = score_distances(sample_points({Point_3(s / 8, 0, 0)}), truth, 1.0);
  EXPECT_NEAR(between.detected_to_truth, s / 8, 1e-12);
}

TEST(EvaluationDistances, NothingDetectedOrOutsideTheRegion)
{
  const Sample_set truth = samples({line(0, 40 * s)});
  EXPECT_TRUE(std::isnan(score_distances(Sample_set(), truth, 1.0).chamfer));
  EXPECT_TRUE(std::isnan(score_distances(Sample_set(), truth, 1.0).hausdorff));
  // The region leaves out the samples beyond x = 20 s, of both sets.
  const Scoring_region left = [](const Point_3& p) { return p.x() <= 20 * s + 1e-12; };
  const Distance_scores d = score_distances(samples({line(0, 20 * s)}), truth, 1.0, left);
  EXPECT_NEAR(d.chamfer, 0.0, 1e-12);
  EXPECT_NEAR(d.hausdorff, 0.0, 1e-12);
}

// ---------------------------------------------------------------------------
// Lines and arcs of the truth, kinds of fitted segments.

namespace {

// n + 1 vertices on the circle of radius r around (cx, cy, 0), from angle a0
// to a1 (radians), densified as the true curves are (every s / 10 along the
// chords).
Polyline tessellated_arc(double cx, double cy, double r, double a0, double a1, int n)
{
  Polyline vertices;
  for (int k = 0; k <= n; ++k) {
    const double a = a0 + (a1 - a0) * k / n;
    vertices.emplace_back(cx + r * std::cos(a), cy + r * std::sin(a), 0);
  }
  Polyline dense{vertices.front()};
  for (std::size_t k = 1; k < vertices.size(); ++k)
    for (int i = 1; i <= 10; ++i) dense.push_back(vertices[k - 1] + (i / 10.0) * (vertices[k] - vertices[k - 1]));
  return dense;
}

std::vector<Primitive_kind> kinds_of(const std::vector<Primitive_piece>& pieces)
{
  std::vector<Primitive_kind> k;
  for (const Primitive_piece& p : pieces) k.push_back(p.kind);
  return k;
}

const double tiny = 1e-6;

} // namespace

TEST(EvaluationPrimitives, LinesArcsAndTheirJoins)
{
  typedef std::vector<Primitive_kind> Kinds;
  const Primitive_kind L = Primitive_kind::LINE, A = Primitive_kind::ARC;
  // A densified straight line: one line with all its points.
  const std::vector<Primitive_piece> straight = split_into_primitives(line(0, 40 * s), tiny);
  ASSERT_EQ(kinds_of(straight), (Kinds{L}));
  EXPECT_EQ(straight[0].points.size(), line(0, 40 * s).size());
  // An arc of 90 degrees tessellated in 8 chords, densified: one arc (the
  // chords are inside the circle by far more than the tolerance, the vertices on it).
  EXPECT_EQ(kinds_of(split_into_primitives(tessellated_arc(0, 0, 1, 0, pi / 2, 8), tiny)), (Kinds{A}));
  // An L: two lines meeting at the corner.
  Polyline ell = line(0, 20 * s);
  for (int k = 1; k <= 20; ++k) ell.emplace_back(20 * s, k * s, 0);
  const std::vector<Primitive_piece> corner = split_into_primitives(ell, tiny);
  ASSERT_EQ(kinds_of(corner), (Kinds{L, L}));
  EXPECT_EQ(corner[0].points.back(), Point_3(20 * s, 0, 0));
  EXPECT_EQ(corner[1].points.front(), Point_3(20 * s, 0, 0));
  // A line, then a tangent quarter circle of radius 1, then a line: the three, in order.
  Polyline rounded = line(-1, 0, -1);
  const Polyline quarter = tessellated_arc(0, 0, 1, -pi / 2, 0, 12);
  rounded.insert(rounded.end(), quarter.begin() + 1, quarter.end());
  for (int k = 1; k <= 10; ++k) rounded.emplace_back(1, 0.1 * k, 0);
  EXPECT_EQ(kinds_of(split_into_primitives(rounded, tiny)), (Kinds{L, A, L}));
  // A closed circle: one arc, closed.
  Polyline circle = tessellated_arc(0, 0, 0.5, 0, 2 * pi, 40);
  circle.back() = circle.front();
  const std::vector<Primitive_piece> full = split_into_primitives(circle, tiny);
  ASSERT_EQ(kinds_of(full), (Kinds{A}));
  EXPECT_EQ(full[0].points.front(), full[0].points.back());
  EXPECT_TRUE(std::isinf(full[0].chord_deviation));
  EXPECT_NEAR(straight[0].chord_deviation, 0.0, 1e-15);
  // An ellipse is no circle: more than one piece (short arcs).
  Polyline ellipse;
  for (int k = 0; k <= 200; ++k) ellipse.emplace_back(1.5 * std::cos(2 * pi * k / 200), 0.75 * std::sin(2 * pi * k / 200), 0);
  ellipse.back() = ellipse.front();
  EXPECT_GT(split_into_primitives(ellipse, tiny).size(), 4u);
  // A larger tolerance takes the gentle arc for a line; nothing for fewer than two points.
  EXPECT_EQ(kinds_of(split_into_primitives(tessellated_arc(0, 0, 100, 0, 0.008, 8), 1e-3)), (Kinds{L}));
  EXPECT_TRUE(split_into_primitives(Polyline{Point_3(0, 0, 0)}, tiny).empty());
}

TEST(EvaluationPrimitives, SegmentsAreTypedByTheirPiece)
{
  // The truth: a line along x, then (far from it) an arc.
  std::vector<Primitive_piece> truth = split_into_primitives(line(0, 40 * s), tiny);
  const std::vector<Primitive_piece> half_circle =
    split_into_primitives(tessellated_arc(0, 100 * s, 20 * s, 0, pi, 30), tiny);
  ASSERT_EQ(truth.size(), 1u);
  ASSERT_EQ(half_circle.size(), 1u);
  truth.push_back(half_circle[0]);
  ASSERT_EQ(truth[0].kind, Primitive_kind::LINE);
  ASSERT_EQ(truth[1].kind, Primitive_kind::ARC);
  // A line on the line (right), a spline on the arc (wrong), a line on the
  // arc's chord (most of it more than 4 s away: still the arc's), a line far away (spurious).
  const std::vector<Polyline> segments{line(0, 40 * s, 1 * s), truth[1].points, line(-20 * s, 20 * s, 100 * s),
                                       line(0, 40 * s, 60 * s)};
  const std::vector<Primitive_kind> kinds{Primitive_kind::LINE, Primitive_kind::SPLINE, Primitive_kind::LINE,
                                          Primitive_kind::LINE};
  const Typing_scores t = score_segment_types(segments, kinds, truth, s);
  EXPECT_EQ(t.segments, 4u);
  EXPECT_EQ(t.counted, 3u);
  EXPECT_EQ(t.correct, 1u);
  EXPECT_DOUBLE_EQ(t.share(), 1.0 / 3.0);
  EXPECT_EQ(t.assigned[0], 1u);
  EXPECT_EQ(t.right[0], 1u);
  EXPECT_EQ(t.assigned[1], 2u);
  EXPECT_EQ(t.right[1], 0u);
  EXPECT_EQ(t.correct_lenient, 1u); // the arc is 20 s from its chord: no line at any tolerance below
  // The arc typed as an arc: right.
  const Typing_scores arc = score_segment_types({truth[1].points}, {Primitive_kind::ARC}, truth, s);
  EXPECT_DOUBLE_EQ(arc.share(), 1.0);
  // Its chord deviation is its radius (a half circle); a line on it is right
  // only leniently, at a tolerance of 20 s or more, and the assignment is told.
  EXPECT_NEAR(truth[1].chord_deviation, 20 * s, 1e-9);
  std::vector<std::size_t> assignment;
  const Typing_scores line_on_arc = score_segment_types({truth[1].points}, {Primitive_kind::LINE}, truth, s, 4.0,
                                                        Scoring_region(), 20.001 * s, &assignment);
  EXPECT_EQ(line_on_arc.correct, 0u);
  EXPECT_EQ(line_on_arc.correct_lenient, 1u);
  EXPECT_DOUBLE_EQ(line_on_arc.lenient_share(), 1.0);
  EXPECT_EQ(assignment, (std::vector<std::size_t>{1}));
  EXPECT_EQ(score_segment_types({truth[1].points}, {Primitive_kind::LINE}, truth, s, 4.0, Scoring_region(), 19.9 * s)
              .correct_lenient,
            0u);
  EXPECT_TRUE(std::isnan(score_segment_types({}, {}, truth, s).share()));
}

// ---------------------------------------------------------------------------
// Junctions.

TEST(EvaluationJunctions, SharedEndsOfThreePolylinesAreAJunction)
{
  // A T built as three polylines sharing the identical point (0, 0, 0).
  const std::vector<Polyline> t{line(0, -20 * s), line(0, 20 * s),
                                Polyline{Point_3(0, 0, 0), Point_3(0, 10 * s, 0), Point_3(0, 20 * s, 0)}};
  std::vector<bool> on_interior;
  const std::vector<Point_3> j = find_junctions(t, 1e-9 * s, &on_interior);
  ASSERT_EQ(j.size(), 1u);
  EXPECT_EQ(j[0], Point_3(0, 0, 0));
  EXPECT_EQ(on_interior, std::vector<bool>{false});
  const Junction_scores scores = score_junctions(j, {Point_3(s, s, 0)}, 4 * s);
  EXPECT_EQ(scores.matched, 1u);
  EXPECT_DOUBLE_EQ(scores.precision(), 1.0);
  EXPECT_DOUBLE_EQ(scores.recall(), 1.0);
}

TEST(EvaluationJunctions, EndOnTheInsideOfAnotherPolylineIsAJunction)
{
  // The stem ends on the bar between two of its vertices.
  const std::vector<Polyline> t{Polyline{Point_3(-20 * s, 0, 0), Point_3(20 * s, 0, 0)},
                                Polyline{Point_3(3 * s, 0, 0), Point_3(3 * s, 20 * s, 0)}};
  std::vector<bool> on_interior;
  const std::vector<Point_3> j = find_junctions(t, 1e-9 * s, &on_interior);
  ASSERT_EQ(j.size(), 1u);
  EXPECT_EQ(j[0], Point_3(3 * s, 0, 0));
  EXPECT_EQ(on_interior, std::vector<bool>{true});
  // Lifted off the bar by 1e-6 s, it is not.
  const std::vector<Polyline> apart{t[0], Polyline{Point_3(3 * s, 1e-6 * s, 0), Point_3(3 * s, 20 * s, 0)}};
  EXPECT_TRUE(find_junctions(apart, 1e-9 * s).empty());
}

TEST(EvaluationJunctions, TwoEndsOrAClosedCurveAreNotJunctions)
{
  const Polyline a = line(0, 20 * s), b = line(20 * s, 40 * s);
  const Polyline loop{Point_3(0, 0, s), Point_3(s, 0, s), Point_3(s, s, s), Point_3(0, 0, s)};
  EXPECT_TRUE(find_junctions({a, b, loop}, 1e-9 * s).empty());
  // A third curve at the closing point of the loop makes one.
  const Polyline tail{Point_3(0, 0, s), Point_3(-5 * s, 0, s)};
  EXPECT_EQ(find_junctions({loop, tail}, 1e-9 * s).size(), 1u);
}

TEST(EvaluationJunctions, MatchingIsOneToOneWithinTheTolerance)
{
  // Two detections near one true junction, one true junction far from all.
  const std::vector<Point_3> detected{Point_3(0, 0, 0), Point_3(2 * s, 0, 0)};
  const std::vector<Point_3> truth{Point_3(s, 0, 0), Point_3(100 * s, 0, 0)};
  const Junction_scores scores = score_junctions(detected, truth, 4 * s);
  EXPECT_EQ(scores.matched, 1u);
  EXPECT_DOUBLE_EQ(scores.precision(), 0.5);
  EXPECT_DOUBLE_EQ(scores.recall(), 0.5);
  // Greedy by distance: the nearest pair first.
  const Junction_scores two =
    score_junctions({Point_3(0, 0, 0), Point_3(3.5 * s, 0, 0)}, {Point_3(0.5 * s, 0, 0), Point_3(7 * s, 0, 0)}, 4 * s);
  EXPECT_EQ(two.matched, 2u);
  const Junction_scores none = score_junctions({}, {}, 4 * s);
  EXPECT_TRUE(std::isnan(none.precision()));
  EXPECT_TRUE(std::isnan(none.recall()));
}

// ---------------------------------------------------------------------------
// Fragmentation.

TEST(EvaluationFragmentation, CurveSplitInTwoCountsTwo)
{
  const Sample_set truth = samples({line(0, 100 * s), line(0, 100 * s, 50 * s)});
  const Sample_set detected = samples({line(0, 45 * s, s), line(55 * s, 100 * s, s), line(0, 100 * s, 50 * s)});
  const Fragmentation_scores f = score_fragmentation(detected, truth, s);
  EXPECT_EQ(f.truth_curves, 2u);
  EXPECT_EQ(f.found_curves, 2u);
  EXPECT_DOUBLE_EQ(f.fragments_per_curve(), 1.5); // 2 and 1
  EXPECT_DOUBLE_EQ(f.share_found(), 1.0);
  // The first curve alone, split in two: 2.
  const Fragmentation_scores g = score_fragmentation(samples({line(0, 45 * s), line(55 * s, 100 * s)}),
                                                     samples({line(0, 100 * s)}), s);
  EXPECT_DOUBLE_EQ(g.fragments_per_curve(), 2.0);
}

TEST(EvaluationFragmentation, MissingCurvesAndSpuriousPolylines)
{
  const Sample_set truth = samples({line(0, 100 * s), line(0, 100 * s, 50 * s)});
  const Sample_set detected = samples({line(0, 100 * s), line(0, 100 * s, 20 * s)});
  const Fragmentation_scores f = score_fragmentation(detected, truth, s);
  EXPECT_EQ(f.found_curves, 1u);
  EXPECT_DOUBLE_EQ(f.share_found(), 0.5);
  EXPECT_DOUBLE_EQ(f.fragments_per_curve(), 1.0);
  EXPECT_EQ(f.unassigned_polylines, 1u); // 20 s from both truths
}

// A spur from the end of a true curve: 10 s along it, then 30 s straight
// away from it.  Fewer than half of its samples are within 4 s of the truth:
// spurious, no second piece of the curve.  Turned the other way (30 s on it,
// 10 s away) it is a piece.
TEST(EvaluationFragmentation, SpurMostlyAwayFromTheTruthIsSpurious)
{
  const Sample_set truth = samples({line(0, 100 * s)});
  const Polyline on_it = line(0, 100 * s);
  const Polyline spur{Point_3(90 * s, 0, 0), Point_3(100 * s, 0, 0), Point_3(100 * s, 30 * s, 0)};
  const Fragmentation_scores f = score_fragmentation(samples({on_it, spur}), truth, s);
  EXPECT_EQ(f.found_curves, 1u);
  EXPECT_EQ(f.assigned_polylines, 1u);
  EXPECT_EQ(f.unassigned_polylines, 1u);
  EXPECT_DOUBLE_EQ(f.fragments_per_curve(), 1.0);
  const Polyline piece{Point_3(70 * s, 0, 0), Point_3(100 * s, 0, 0), Point_3(100 * s, 10 * s, 0)};
  const Fragmentation_scores g = score_fragmentation(samples({on_it, piece}), truth, s);
  EXPECT_EQ(g.unassigned_polylines, 0u);
  EXPECT_DOUBLE_EQ(g.fragments_per_curve(), 2.0);
}

TEST(EvaluationFragmentation, PolylineGoesToTheCurveNearestToMostOfIt)
{
  // An L: 30 s along the first truth, then 10 s along the second.
  const Sample_set truth =
    samples({line(0, 30 * s), Polyline{Point_3(30 * s, 0, 0), Point_3(30 * s, 40 * s, 0)}});
  const Sample_set detected =
    samples({Polyline{Point_3(0, 0, 0), Point_3(30 * s, 0, 0), Point_3(30 * s, 10 * s, 0)}});
  const Fragmentation_scores f = score_fragmentation(detected, truth, s);
  EXPECT_EQ(f.found_curves, 1u);
  EXPECT_DOUBLE_EQ(f.share_found(), 0.5); // merged across the corner: the second is not found
}

// ---------------------------------------------------------------------------
// The synthetic shapes: the truth is where the surface says it is.

TEST(EvaluationShapes, TSphereCrestIsTheTruth)
{
  const double a = 0.16;
  const Shape shape = t_sphere(20000, 1, a, 0.08);
  ASSERT_EQ(shape.points.size(), 20000u);
  ASSERT_EQ(shape.truth.curves.size(), 3u);
  for (const Polyline& c : shape.truth.curves)
    for (const Point_3& p : c) ASSERT_NEAR(std::sqrt((p - CGAL::ORIGIN).squared_length()), 1 + a, 1e-12);
  // The sampled points nearest to the truth are on the crest, at radius ~1 + a.
  const Sample_set truth = sample_polylines(shape.truth.curves, shape.truth.types, 0.01);
  const Nearest_sample nearest(truth);
  std::size_t near = 0;
  for (std::size_t i = 0; i < shape.points.size(); ++i) {
    const Point_3& p = shape.points[i];
    ASSERT_NEAR(shape.normals[i].squared_length(), 1.0, 1e-9);
    if (nearest(p).distance < 0.01) {
      ++near;
      EXPECT_NEAR(std::sqrt((p - CGAL::ORIGIN).squared_length()), 1 + a, 2e-3);
    }
  }
  EXPECT_GT(near, 50u);
  // Far from the T, the sphere of radius 1 with the radial normal.
  for (std::size_t i = 0; i < shape.points.size(); ++i) {
    const Point_3& p = shape.points[i];
    if (p.x() < -0.5) {
      EXPECT_NEAR(std::sqrt((p - CGAL::ORIGIN).squared_length()), 1.0, 1e-9);
      EXPECT_NEAR(shape.normals[i] * (p - CGAL::ORIGIN), 1.0, 1e-9);
    }
  }
}

TEST(EvaluationShapes, NoiseHasTheRequestedDeviation)
{
  const Shape clean = cube(20000, 2);
  const Shape noisy = with_noise(clean, 0.003, 1002);
  const double sigma = 0.003 * bounding_box_diagonal(clean.points);
  double sum2 = 0;
  for (std::size_t i = 0; i < clean.points.size(); ++i) sum2 += CGAL::squared_distance(clean.points[i], noisy.points[i]);
  EXPECT_NEAR(std::sqrt(sum2 / (3 * clean.points.size())), sigma, 0.02 * sigma);
  EXPECT_EQ(with_noise(clean, 0.0, 1002).points, clean.points);
}

TEST(EvaluationShapes, ParallelRidgesFollowTheProfile)
{
  const Shape shape = parallel_ridges(20000, 3);
  ASSERT_EQ(shape.truth.curves.size(), 5u);
  ASSERT_TRUE(bool(shape.distance_to_border));
  // Ridges 3.5 omega = 8.75 s apart, s of the clean sampling (about: the
  // spacing is predicted from a flat sampling).
  const double spacing = CGAL::compute_average_spacing<CGAL::Sequential_tag>(shape.points, 6);
  const double D = shape.truth.curves[3].front().x() - shape.truth.curves[1].front().x();
  EXPECT_NEAR(D / spacing, 8.75, 0.5);
  EXPECT_EQ(shape.truth.types[1], Feature_type::RIDGE);
  EXPECT_EQ(shape.truth.types[2], Feature_type::VALLEY);
}

TEST(EvaluationShapes, FandiskCreases)
{
  const std::string file = feature_curves_testing::model_path("fandisk.off");
  FEATURE_CURVES_NEED_MODEL(file);
  const Shape shape = fandisk(file, 5000, 4);
  EXPECT_EQ(shape.points.size(), 5000u);
  EXPECT_FALSE(shape.truth.junctions.empty());
  std::size_t ridges = 0, valleys = 0;
  for (Feature_type t : shape.truth.types) (t == Feature_type::RIDGE ? ridges : valleys)++;
  EXPECT_GT(ridges, 0u);
  EXPECT_GT(valleys, 0u);
  // Every junction is an end of at least three curves.
  for (const Point_3& j : shape.truth.junctions) {
    int ends = 0;
    for (const Polyline& c : shape.truth.curves) ends += (c.front() == j) + (c.back() == j);
    EXPECT_GE(ends, 3);
  }
}
