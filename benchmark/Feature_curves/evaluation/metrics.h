// Accuracy metrics of detected feature curves against a ground truth, for
// benchmark/Feature_curves/evaluate_accuracy.cpp.
//
// Every length is in units of s, the average spacing of the CLEAN sampling
// (CGAL::compute_average_spacing over 6 neighbours), so that the scores mean
// the same at any scale and density; the caller passes s.
//
// Curves, detected and true, are compared through samples: each polyline is
// resampled at a spacing of at most s / 4 (`sample_polylines()`), and a method
// that labels points (VCM, the labelled ABC clouds) gives its points as the
// samples (`sample_points()`).  Then, with d(x, Y) the distance from x to the
// nearest sample of Y, refined to the two polyline segments through that
// sample when Y is made of polylines (so it is within s / 8 of the distance
// to the polyline, never below it):
//   precision(t) = share of detected samples x with d(x, truth) <= t s,
//   recall(t)    = share of true samples y with d(y, detected) <= t s,
//   F1(t)        = 2 P R / (P + R).
// Samples are evenly spaced along the curves, so these shares are shares of
// curve length.  Only the samples inside the scoring region count (the
// reference sets are whole: a counted sample may be matched by one outside).
//
// Also: Chamfer and Hausdorff distances as the learning methods report them
// (`score_distances()`), and the kinds of fitted parametric segments against
// the lines and arcs of the truth (`split_into_primitives()`,
// `score_segment_types()`).
#ifndef FEATURE_CURVES_EVALUATION_METRICS_H
#define FEATURE_CURVES_EVALUATION_METRICS_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Feature_curves/Principal_curvatures.h>
#include <CGAL/Kd_tree.h>
#include <CGAL/Orthogonal_k_neighbor_search.h>
#include <CGAL/Search_traits_3.h>
#include <CGAL/Search_traits_adapter.h>
#include <CGAL/property_map.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <map>
#include <tuple>
#include <utility>
#include <vector>

namespace feature_curves_evaluation {

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef Kernel::Point_3 Point_3;
typedef std::vector<Point_3> Polyline;
typedef CGAL::Feature_curves::Feature_type Feature_type;

/// Where samples are counted; an empty function counts them everywhere.
typedef std::function<bool(const Point_3&)> Scoring_region;

/// The tolerances of the precision and recall, in units of s.
inline const std::vector<double>& default_tolerances()
{
  static const std::vector<double> t{1.0, 2.0, 4.0};
  return t;
}

const double not_a_number = std::numeric_limits<double>::quiet_NaN();
const double infinity = std::numeric_limits<double>::infinity();

// ---------------------------------------------------------------------------
// Samples.

/// Sample points, grouped by the curve they come from.
struct Sample_set
{
  static constexpr std::size_t no_curve = std::size_t(-1);

  std::vector<Point_3> points;
  std::vector<std::size_t> curve;  ///< curve of each sample; `no_curve` for labelled points
  std::vector<Feature_type> types; ///< type of each sample (NONE when unknown)
  /// The samples of curve c are points[begin[c]] .. points[begin[c + 1] - 1], in order.
  std::vector<std::size_t> begin{0};
  std::vector<bool> closed; ///< one per curve

  std::size_t size() const { return points.size(); }
  bool empty() const { return points.empty(); }
  std::size_t number_of_curves() const { return closed.size(); }
};

/*!
  Resamples each polyline at evenly spaced arc lengths, at most `step` apart,
  both ends included: a polyline of length L gets ceil(L / step) + 1 samples
  (a closed one, front() == back(), ceil(L / step), its start not repeated).
  A polyline of one point, or of length zero, gets one sample.  `types` may be
  empty (the types are then NONE).
*/
inline Sample_set sample_polylines(const std::vector<Polyline>& polylines, const std::vector<Feature_type>& types,
                                   double step)
{
  Sample_set set;
  for (std::size_t c = 0; c < polylines.size(); ++c) {
    const Polyline& p = polylines[c];
    const Feature_type type = c < types.size() ? types[c] : Feature_type::NONE;
    const bool closed = p.size() >= 3 && p.front() == p.back();
    auto add = [&](const Point_3& q) {
      set.points.push_back(q);
      set.curve.push_back(c);
      set.types.push_back(type);
    };
    double length = 0;
    for (std::size_t i = 1; i < p.size(); ++i) length += std::sqrt(CGAL::squared_distance(p[i - 1], p[i]));
    if (p.size() == 1 || (!p.empty() && !(length > 0))) {
      add(p.front());
    } else if (!p.empty()) {
      const std::size_t pieces = std::max<std::size_t>(1, std::size_t(std::ceil(length / step - 1e-9)));
      const std::size_t count = closed ? pieces : pieces + 1;
      std::size_t segment = 1;
      double segment_start = 0; // arc length at p[segment - 1]
      double segment_length = std::sqrt(CGAL::squared_distance(p[0], p[1]));
      for (std::size_t k = 0; k < count; ++k) {
        const double target = k == pieces ? length : length * double(k) / double(pieces);
        while (segment + 1 < p.size() && segment_start + segment_length < target) {
          segment_start += segment_length;
          ++segment;
          segment_length = std::sqrt(CGAL::squared_distance(p[segment - 1], p[segment]));
        }
        if (k == pieces) {
          add(p.back());
        } else {
          const double f = segment_length > 0 ? std::min(1.0, std::max(0.0, (target - segment_start) / segment_length)) : 0.0;
          add(p[segment - 1] + f * (p[segment] - p[segment - 1]));
        }
      }
    }
    set.begin.push_back(set.points.size());
    set.closed.push_back(closed);
  }
  return set;
}

/// Labelled points as samples (no curves): the points flagged by a
/// point-labelling method, or the points labelled as features.
inline Sample_set sample_points(const std::vector<Point_3>& points, Feature_type type = Feature_type::NONE)
{
  Sample_set set;
  set.points = points;
  set.curve.assign(points.size(), Sample_set::no_curve);
  set.types.assign(points.size(), type);
  return set;
}

/// Nearest-sample queries (a CGAL kd-tree over the samples).
class Nearest_sample
{
public:
  struct Result
  {
    std::size_t index = Sample_set::no_curve; ///< nearest sample; no_curve if the set is empty
    double distance = infinity;               ///< to the polylines through it (to it, for labelled points)
  };

  explicit Nearest_sample(const Sample_set& samples) : m_samples(samples)
  {
    for (std::size_t i = 0; i < samples.size(); ++i) m_tree.insert(Tree_point(samples.points[i], i));
    if (!samples.empty()) m_tree.build();
  }

  Result operator()(const Point_3& q) const
  {
    Result result;
    if (m_samples.empty()) return result;
    Search search(m_tree, q, 1);
    const auto nearest = search.begin();
    result.index = nearest->first.second;
    double d2 = nearest->second;
    // Refine to the segments from the sample to its neighbours on its curve.
    const std::size_t c = m_samples.curve[result.index];
    if (c != Sample_set::no_curve) {
      const std::size_t b = m_samples.begin[c], e = m_samples.begin[c + 1], i = result.index;
      const bool closed = m_samples.closed[c] && e - b >= 3;
      const std::size_t none = Sample_set::no_curve;
      const std::size_t previous = i > b ? i - 1 : (closed ? e - 1 : none);
      const std::size_t next = i + 1 < e ? i + 1 : (closed ? b : none);
      for (std::size_t j : {previous, next})
        if (j != none)
          d2 = std::min(d2, double(CGAL::squared_distance(
                               q, Kernel::Segment_3(m_samples.points[i], m_samples.points[j]))));
    }
    result.distance = std::sqrt(d2);
    return result;
  }

private:
  typedef std::pair<Point_3, std::size_t> Tree_point;
  typedef CGAL::Search_traits_adapter<Tree_point, CGAL::First_of_pair_property_map<Tree_point>,
                                      CGAL::Search_traits_3<Kernel>>
    Traits;
  typedef CGAL::Orthogonal_k_neighbor_search<Traits> Search;
  typedef Search::Tree Tree;

  const Sample_set& m_samples;
  Tree m_tree;
};

// ---------------------------------------------------------------------------
// Precision, recall, distances, Err.

/// Scores of detected samples against true samples.
struct Curve_scores
{
  std::vector<double> tolerances; ///< in units of s
  /// One per tolerance.  Precision is NaN when no detected sample is counted,
  /// recall NaN when no true sample is; F1 is then 0 (unless both are empty: NaN).
  std::vector<double> precision, recall, f1;
  /// Mean distance from the counted detected samples to the truth, in s.
  double mean_distance = not_a_number;
  /*!
    The thesis' Err (its equations 4.1-4.3): with d_i the distance from true
    sample i to the nearest detected curve IN UNITS OF s and w_i = exp(d_i),
    Err = (1 / N) sum_i (w_i - mean(w))^2, the population variance of w over
    the N counted true samples.  0 when every d_i is equal (a perfect
    detection, but also one shifted uniformly); dominated by the largest
    distances (one missed sample 10 s away weighs e^20 / N).  Infinite when
    nothing is detected or when exp overflows.
  */
  double err = not_a_number;
  /// Among the counted detected samples within `type_tolerance` s of the
  /// truth whose type is known, the share whose type is that of the nearest
  /// true sample.  NaN if there is none.
  double type_agreement = not_a_number;
  std::size_t detected_samples = 0; ///< counted
  std::size_t truth_samples = 0;    ///< counted
};

inline double f1_score(double precision, double recall)
{
  if (std::isnan(precision) && std::isnan(recall)) return not_a_number;
  if (std::isnan(precision) || std::isnan(recall)) return 0.0;
  return precision + recall > 0 ? 2 * precision * recall / (precision + recall) : 0.0;
}

/// Precision, recall and F1 at each tolerance (in units of `s`), mean
/// distance, Err and type agreement of `detected` against `truth`.
inline Curve_scores score_curves(const Sample_set& detected, const Sample_set& truth, double s,
                                 const std::vector<double>& tolerances = default_tolerances(),
                                 const Scoring_region& region = Scoring_region(), double type_tolerance = 2.0)
{
  Curve_scores scores;
  scores.tolerances = tolerances;
  const std::size_t nt = tolerances.size();
  std::vector<std::size_t> precise(nt, 0), recalled(nt, 0);
  auto counted = [&](const Point_3& p) { return !region || region(p); };

  const Nearest_sample to_truth(truth), to_detected(detected);
  double distance_sum = 0;
  std::size_t typed = 0, typed_right = 0;
  for (std::size_t i = 0; i < detected.size(); ++i) {
    if (!counted(detected.points[i])) continue;
    ++scores.detected_samples;
    const Nearest_sample::Result r = to_truth(detected.points[i]);
    const double d = r.distance / s;
    distance_sum += d;
    for (std::size_t k = 0; k < nt; ++k) precise[k] += d <= tolerances[k];
    if (d <= type_tolerance && detected.types[i] != Feature_type::NONE && r.index != Sample_set::no_curve &&
        truth.types[r.index] != Feature_type::NONE) {
      ++typed;
      typed_right += detected.types[i] == truth.types[r.index];
    }
  }
  std::vector<long double> w;
  for (std::size_t i = 0; i < truth.size(); ++i) {
    if (!counted(truth.points[i])) continue;
    ++scores.truth_samples;
    const double d = to_detected(truth.points[i]).distance / s;
    for (std::size_t k = 0; k < nt; ++k) recalled[k] += d <= tolerances[k];
    w.push_back(std::exp((long double)d));
  }

  for (std::size_t k = 0; k < nt; ++k) {
    const double p = scores.detected_samples ? double(precise[k]) / scores.detected_samples : not_a_number;
    const double r = scores.truth_samples ? double(recalled[k]) / scores.truth_samples : not_a_number;
    scores.precision.push_back(p);
    scores.recall.push_back(r);
    scores.f1.push_back(f1_score(p, r));
  }
  if (scores.detected_samples) scores.mean_distance = distance_sum / scores.detected_samples;
  if (typed) scores.type_agreement = double(typed_right) / typed;
  if (!w.empty()) {
    if (scores.detected_samples == 0 && detected.empty()) {
      scores.err = infinity;
    } else {
      long double mean = 0, variance = 0;
      for (long double x : w) mean += x;
      mean /= w.size();
      for (long double x : w) variance += (x - mean) * (x - mean);
      variance /= w.size();
      scores.err = std::isfinite(variance) && variance <= std::numeric_limits<double>::max() ? double(variance)
                                                                                               : infinity;
    }
  }
  return scores;
}

// ---------------------------------------------------------------------------
// Junctions.

/*!
  The junctions of a set of polylines: the points where three or more
  polyline ends meet (identical points; a closed polyline brings two ends to
  its closing point), and the polyline ends that lie within `eps` of the
  interior of another polyline (farther than `eps` from its two ends).
  Junctions closer than `eps` are merged.  An end that lies on the interior of
  its own polyline (a loop closing onto itself) is not detected.
  If `on_interior` is given, it receives for each junction whether it was
  found by the second rule only (fewer than three ends meet there).
*/
inline std::vector<Point_3> find_junctions(const std::vector<Polyline>& polylines, double eps,
                                           std::vector<bool>* on_interior = nullptr)
{
  auto less = [](const Point_3& a, const Point_3& b) {
    return std::make_tuple(a.x(), a.y(), a.z()) < std::make_tuple(b.x(), b.y(), b.z());
  };
  std::map<Point_3, std::size_t, decltype(less)> ends(less);
  for (const Polyline& p : polylines) {
    if (p.size() < 2) continue;
    ++ends[p.front()];
    ++ends[p.back()];
  }
  std::vector<CGAL::Bbox_3> boxes;
  for (const Polyline& p : polylines)
    boxes.push_back(p.empty() ? CGAL::Bbox_3() : CGAL::bbox_3(p.begin(), p.end()));

  const double eps2 = eps * eps;
  std::vector<Point_3> found;
  if (on_interior) on_interior->clear();
  for (const auto& end : ends) {
    const Point_3& q = end.first;
    bool junction = end.second >= 3;
    for (std::size_t c = 0; c < polylines.size() && !junction; ++c) {
      const Polyline& p = polylines[c];
      if (p.size() < 2) continue;
      const CGAL::Bbox_3& b = boxes[c];
      if (q.x() < b.xmin() - eps || q.x() > b.xmax() + eps || q.y() < b.ymin() - eps || q.y() > b.ymax() + eps ||
          q.z() < b.zmin() - eps || q.z() > b.zmax() + eps)
        continue;
      if (CGAL::squared_distance(q, p.front()) <= eps2 || CGAL::squared_distance(q, p.back()) <= eps2) continue;
      for (std::size_t i = 1; i < p.size() && !junction; ++i)
        junction = CGAL::squared_distance(q, Kernel::Segment_3(p[i - 1], p[i])) <= eps2;
    }
    if (!junction) continue;
    bool merged = false;
    for (std::size_t k = 0; k < found.size(); ++k)
      if (CGAL::squared_distance(found[k], q) <= eps2) {
        merged = true;
        if (on_interior && end.second >= 3) (*on_interior)[k] = false;
      }
    if (!merged) {
      found.push_back(q);
      if (on_interior) on_interior->push_back(end.second < 3);
    }
  }
  return found;
}

/// Junction counts after a one-to-one matching.
struct Junction_scores
{
  std::size_t truth = 0;    ///< counted true junctions
  std::size_t detected = 0; ///< counted detected junctions
  std::size_t matched = 0;  ///< pairs matched
  double precision() const { return detected ? double(matched) / detected : not_a_number; }
  double recall() const { return truth ? double(matched) / truth : not_a_number; }
};

/// Matches detected and true junctions one to one, greedily by increasing
/// distance, pairs farther than `max_distance` (a length, not in s) never.
inline Junction_scores score_junctions(const std::vector<Point_3>& detected, const std::vector<Point_3>& truth,
                                       double max_distance, const Scoring_region& region = Scoring_region())
{
  auto counted = [&](const Point_3& p) { return !region || region(p); };
  std::vector<Point_3> d, t;
  for (const Point_3& p : detected)
    if (counted(p)) d.push_back(p);
  for (const Point_3& p : truth)
    if (counted(p)) t.push_back(p);
  Junction_scores scores;
  scores.detected = d.size();
  scores.truth = t.size();
  std::vector<std::tuple<double, std::size_t, std::size_t>> pairs;
  for (std::size_t i = 0; i < d.size(); ++i)
    for (std::size_t j = 0; j < t.size(); ++j) {
      const double dist = std::sqrt(CGAL::squared_distance(d[i], t[j]));
      if (dist <= max_distance) pairs.emplace_back(dist, i, j);
    }
  std::sort(pairs.begin(), pairs.end());
  std::vector<bool> used_d(d.size(), false), used_t(t.size(), false);
  for (const auto& pr : pairs) {
    const std::size_t i = std::get<1>(pr), j = std::get<2>(pr);
    if (used_d[i] || used_t[j]) continue;
    used_d[i] = used_t[j] = true;
    ++scores.matched;
  }
  return scores;
}

// ---------------------------------------------------------------------------
// Fragmentation.

/*!
  Each detected polyline votes with each of its counted samples within
  `max_distance` s of the truth for the true curve of the nearest true
  sample, and is assigned to the curve with most votes (ties: the lower
  index).  A polyline with votes from fewer than half of its counted samples
  is unassigned (spurious): it lies mostly away from the truth, as a spur that
  leaves a true junction along a crease the truth ignores, and is no piece of
  the curve it starts on.  A true curve (with at least one counted sample) is
  found if a polyline is assigned to it.

  A polyline that runs along several true curves (a bar not split at a T, a
  chain turning a corner) is assigned to one of them only: the others then
  count as not found unless another polyline covers them, so `share_found`
  penalises curves merged across junctions and `fragments_per_curve`
  curves broken into pieces.
*/
struct Fragmentation_scores
{
  std::size_t truth_curves = 0;         ///< true curves with counted samples
  std::size_t found_curves = 0;         ///< of those, with an assigned polyline
  std::size_t assigned_polylines = 0;   ///< detected polylines assigned to a true curve
  std::size_t unassigned_polylines = 0; ///< detected polylines with counted samples but no vote
  /// Mean number of detected polylines per found true curve.
  double fragments_per_curve() const { return found_curves ? double(assigned_polylines) / found_curves : not_a_number; }
  /// Share of the true curves that are found.
  double share_found() const { return truth_curves ? double(found_curves) / truth_curves : not_a_number; }
};

inline Fragmentation_scores score_fragmentation(const Sample_set& detected, const Sample_set& truth, double s,
                                                double max_distance = 4.0,
                                                const Scoring_region& region = Scoring_region())
{
  auto counted = [&](const Point_3& p) { return !region || region(p); };
  Fragmentation_scores scores;
  std::vector<bool> truth_counted(truth.number_of_curves(), false);
  for (std::size_t i = 0; i < truth.size(); ++i)
    if (truth.curve[i] != Sample_set::no_curve && counted(truth.points[i])) truth_counted[truth.curve[i]] = true;
  std::vector<std::size_t> assigned(truth.number_of_curves(), 0);
  const Nearest_sample to_truth(truth);
  for (std::size_t c = 0; c < detected.number_of_curves(); ++c) {
    std::map<std::size_t, std::size_t> votes;
    std::size_t samples = 0, voting = 0;
    for (std::size_t i = detected.begin[c]; i < detected.begin[c + 1]; ++i) {
      if (!counted(detected.points[i])) continue;
      ++samples;
      const Nearest_sample::Result r = to_truth(detected.points[i]);
      if (r.index == Sample_set::no_curve || r.distance > max_distance * s) continue;
      const std::size_t curve = truth.curve[r.index];
      if (curve != Sample_set::no_curve) {
        ++votes[curve];
        ++voting;
      }
    }
    if (samples == 0) continue;
    if (2 * voting < samples) {
      ++scores.unassigned_polylines;
      continue;
    }
    std::size_t best = votes.begin()->first;
    for (const auto& v : votes)
      if (v.second > votes[best]) best = v.first;
    ++assigned[best];
  }
  for (std::size_t c = 0; c < truth.number_of_curves(); ++c) {
    if (!truth_counted[c]) continue;
    ++scores.truth_curves;
    if (assigned[c]) {
      ++scores.found_curves;
      scores.assigned_polylines += assigned[c];
    }
  }
  return scores;
}

// ---------------------------------------------------------------------------
// Chamfer and Hausdorff distances.

/// The factor that scales a shape uniformly into the unit cube: 1 over the
/// largest side of the axis-aligned bounding box of `points` (NaN if empty or flat).
inline double unit_box_scale(const std::vector<Point_3>& points)
{
  if (points.empty()) return not_a_number;
  const CGAL::Bbox_3 box = CGAL::bbox_3(points.begin(), points.end());
  const double side = std::max({box.xmax() - box.xmin(), box.ymax() - box.ymin(), box.zmax() - box.zmin()});
  return side > 0 ? 1.0 / side : not_a_number;
}

/// Distances between detected and true curves, in the unit of `score_distances()`'s scale.
struct Distance_scores
{
  double detected_to_truth = not_a_number; ///< mean over the detected samples of d(x, T)
  double truth_to_detected = not_a_number; ///< mean over the true samples of d(y, D)
  double chamfer = not_a_number;           ///< the mean of the two
  double hausdorff = not_a_number;         ///< the largest d(x, T) or d(y, D)
};

/*!
  Chamfer and Hausdorff distances between the samples of the detected curves
  D and those of the true curves T, as the learning methods (PIE-NET, NerVE,
  PI3DETR) report them: the curves sampled densely (every s / 4 at most by
  `sample_polylines()`), every distance multiplied by `scale` (with
  `unit_box_scale()` of the shape: the shape scaled uniformly so that its
  bounding box fits the unit cube, its largest side 1), and with d(x, Y) the
  distance from x to the nearest SAMPLE of Y (point to point, not to the
  polyline):

      Chamfer   = ( mean_{x in D} d(x, T) + mean_{y in T} d(y, D) ) / 2
      Hausdorff = max( max_{x in D} d(x, T), max_{y in T} d(y, D) )

  Only the samples in the scoring region count, as for the precision and the
  recall (the reference sets are whole).  Some papers sum the two means
  instead of averaging them: their Chamfer is twice this one.  Everything is
  NaN when D or T has no counted sample.
*/
inline Distance_scores score_distances(const Sample_set& detected, const Sample_set& truth, double scale,
                                       const Scoring_region& region = Scoring_region())
{
  Distance_scores scores;
  auto counted = [&](const Point_3& p) { return !region || region(p); };
  // Point sets without their curves: the distances are to the nearest sample.
  const Sample_set d_points = sample_points(detected.points), t_points = sample_points(truth.points);
  if (d_points.empty() || t_points.empty()) return scores;
  const Nearest_sample to_truth(t_points), to_detected(d_points);
  double largest = 0;
  auto directed_mean = [&](const Sample_set& from, const Nearest_sample& to) {
    double sum = 0;
    std::size_t n = 0;
    for (const Point_3& p : from.points) {
      if (!counted(p)) continue;
      const double d = to(p).distance * scale;
      sum += d;
      largest = std::max(largest, d);
      ++n;
    }
    return n ? sum / double(n) : not_a_number;
  };
  scores.detected_to_truth = directed_mean(d_points, to_truth);
  scores.truth_to_detected = directed_mean(t_points, to_detected);
  if (std::isnan(scores.detected_to_truth) || std::isnan(scores.truth_to_detected)) return Distance_scores();
  scores.chamfer = 0.5 * (scores.detected_to_truth + scores.truth_to_detected);
  scores.hausdorff = largest;
  return scores;
}

// ---------------------------------------------------------------------------
// Types of primitives: the pieces of the true curves, and fitted segments.

/// The kind of a primitive curve: a line segment, a circular arc (or full
/// circle), or anything else (a fitted B-spline).
enum class Primitive_kind { LINE = 0, ARC = 1, SPLINE = 2 };

inline const char* kind_name(Primitive_kind k)
{
  return k == Primitive_kind::LINE ? "line" : k == Primitive_kind::ARC ? "arc" : "spline";
}

/// A piece of a true curve: a run of its points, and whether it is a line or an arc.
struct Primitive_piece
{
  Polyline points;
  Primitive_kind kind = Primitive_kind::LINE;
  /// The largest distance from its points to the segment between its ends
  /// (infinite for a full circle): an arc closer than a fitting tolerance
  /// to its chord is also a line at that tolerance.
  double chord_deviation = 0;
};

namespace internal {

inline double vector_length(const Kernel::Vector_3& v) { return std::sqrt(v.squared_length()); }

// The circle through three points: false when they are (nearly) collinear.
inline bool circle_through(const Point_3& a, const Point_3& b, const Point_3& c, Point_3& center,
                           Kernel::Vector_3& normal, double& radius)
{
  const Kernel::Vector_3 ab = b - a, ac = c - a, n = CGAL::cross_product(ab, ac);
  const double n2 = n.squared_length();
  if (!(n2 > 1e-24 * ab.squared_length() * ac.squared_length())) return false;
  // The center is a + (|ac|^2 (n x ab) + |ab|^2 (ac x n)) / (2 |n|^2).
  center = a + (ac.squared_length() * CGAL::cross_product(n, ab) + ab.squared_length() * CGAL::cross_product(ac, n)) /
                 (2 * n2);
  normal = n / std::sqrt(n2);
  radius = vector_length(a - center);
  return std::isfinite(radius);
}

inline double distance_to_circle(const Point_3& p, const Point_3& center, const Kernel::Vector_3& normal,
                                 double radius)
{
  const Kernel::Vector_3 v = p - center;
  const double height = v * normal;
  const double in_plane = vector_length(v - height * normal);
  return std::sqrt((in_plane - radius) * (in_plane - radius) + height * height);
}

} // namespace internal

/*!
  Splits a curve (a true curve: its vertices exact to the precision of the
  model) into pieces that are lines or circular arcs within `tolerance` (a
  length: small, e.g. 1e-4 times the diagonal of the shape), by simple
  geometry only, independently of `fit_parametric_curves()`:

  1. The vertices are the points where the curve turns: a point that lies on
     the segment between its neighbours (to a relative 1e-9) is dropped, which
     undoes the densification of a polyline.
  2. A closed curve whose vertices are all within `tolerance` of the circle
     through three of them a third of the way apart is one arc (a full circle).
  3. Otherwise, greedily from the first vertex: the longest run of vertices
     within `tolerance` of the chord of its two ends (a line), and the
     longest run of at least 4 vertices within `tolerance` of the circle
     through its two ends and its vertex halfway along (an arc).  The longer
     run is the piece (the line on a tie), and the next piece starts at its
     last vertex.

  A run of two vertices is always a line, so every piece is a line or an arc,
  and a curve that is neither becomes a chain of short pieces.  The tessellated
  arcs of a mesh are arcs: their vertices lie on the circle, their chords
  inside it.  Each piece keeps all the points of the curve between its ends.
*/
inline std::vector<Primitive_piece> split_into_primitives(const Polyline& curve, double tolerance)
{
  std::vector<Primitive_piece> pieces;
  if (curve.size() < 2) return pieces;
  // 1. The vertices (indices into `curve`).
  std::vector<std::size_t> v{0};
  for (std::size_t k = 1; k + 1 < curve.size(); ++k) {
    const Kernel::Vector_3 before = curve[k] - curve[v.back()], after = curve[k + 1] - curve[k];
    const double lengths = internal::vector_length(before) * internal::vector_length(after);
    const bool on_segment =
      lengths == 0 || (internal::vector_length(CGAL::cross_product(before, after)) <= 1e-9 * lengths && before * after > 0);
    if (!on_segment) v.push_back(k);
  }
  v.push_back(curve.size() - 1);
  auto piece = [&](std::size_t from, std::size_t to, Primitive_kind kind) { // vertex positions
    Primitive_piece p;
    p.points.assign(curve.begin() + std::ptrdiff_t(v[from]), curve.begin() + std::ptrdiff_t(v[to]) + 1);
    p.kind = kind;
    if (p.points.front() == p.points.back()) {
      p.chord_deviation = infinity;
    } else {
      const Kernel::Segment_3 chord(p.points.front(), p.points.back());
      for (const Point_3& q : p.points)
        p.chord_deviation = std::max(p.chord_deviation, std::sqrt(CGAL::squared_distance(q, chord)));
    }
    pieces.push_back(std::move(p));
  };
  auto on_circle = [&](std::size_t from, std::size_t to, const Point_3& a, const Point_3& b, const Point_3& c) {
    Point_3 center;
    Kernel::Vector_3 normal;
    double radius;
    if (!internal::circle_through(a, b, c, center, normal, radius)) return false;
    for (std::size_t k = from; k <= to; ++k)
      if (internal::distance_to_circle(curve[v[k]], center, normal, radius) > tolerance) return false;
    return true;
  };
  const std::size_t n = v.size();
  // 2. A closed curve that is a circle.
  if (curve.front() == curve.back() && n >= 4 &&
      on_circle(0, n - 1, curve[v[0]], curve[v[n / 3]], curve[v[(2 * n) / 3]])) {
    piece(0, n - 1, Primitive_kind::ARC);
    return pieces;
  }
  // The vertex halfway along the curve between vertices i and j.
  std::vector<double> length(n, 0.0);
  for (std::size_t k = 1; k < n; ++k) length[k] = length[k - 1] + internal::vector_length(curve[v[k]] - curve[v[k - 1]]);
  auto middle = [&](std::size_t i, std::size_t j) {
    const double half = 0.5 * (length[i] + length[j]);
    std::size_t m = i + 1;
    while (m + 1 < j && length[m] < half) ++m;
    if (m > i + 1 && half - length[m - 1] < length[m] - half) --m;
    return m;
  };
  auto on_chord = [&](std::size_t i, std::size_t j) {
    const Kernel::Segment_3 chord(curve[v[i]], curve[v[j]]);
    for (std::size_t k = i + 1; k < j; ++k)
      if (std::sqrt(CGAL::squared_distance(curve[v[k]], chord)) > tolerance) return false;
    return true;
  };
  // 3. Greedy lines and arcs.
  for (std::size_t i = 0; i + 1 < n;) {
    std::size_t line_end = i + 1;
    while (line_end + 1 < n && on_chord(i, line_end + 1)) ++line_end;
    std::size_t arc_end = i;
    for (std::size_t j = n - 1; j >= i + 3 && j > line_end; --j)
      if (curve[v[i]] != curve[v[j]] && on_circle(i, j, curve[v[i]], curve[v[middle(i, j)]], curve[v[j]])) {
        arc_end = j;
        break;
      }
    if (arc_end > line_end) {
      piece(i, arc_end, Primitive_kind::ARC);
      i = arc_end;
    } else {
      piece(i, line_end, Primitive_kind::LINE);
      i = line_end;
    }
  }
  return pieces;
}

/// How many fitted segments have the kind of the true piece they lie along.
struct Typing_scores
{
  std::size_t segments = 0; ///< segments given
  std::size_t counted = 0;  ///< with a true piece (the others are spurious)
  std::size_t correct = 0;  ///< of those, of the kind of their piece
  /// Of the counted, of the kind of their piece or, on an arc within the
  /// `line_tolerance` of its chord, lines (at that tolerance the simpler type fits).
  std::size_t correct_lenient = 0;
  /// By the kind of the true piece (LINE, ARC): segments assigned, and of those correct.
  std::array<std::size_t, 3> assigned{{0, 0, 0}}, right{{0, 0, 0}};
  /// The share of the counted segments that are correct; NaN if none is counted.
  double share() const { return counted ? double(correct) / double(counted) : not_a_number; }
  double lenient_share() const { return counted ? double(correct_lenient) / double(counted) : not_a_number; }
};

/*!
  Scores the kinds of fitted segments against the pieces of the truth
  (`split_into_primitives()`).  Each segment is given by points along it (a
  sampling at most s / 4 apart) and its kind.  Each of its points in the
  scoring region within `max_distance` s of the truth votes for the piece of
  the nearest true sample (the pieces sampled every s / 4); the segment is
  assigned to the piece with most votes (ties: the lower index), and is
  correct when its kind is the piece's.  A segment without votes is spurious
  and not counted.  Every segment counts once, whatever its length.  The
  lenient count also takes a line on an arc whose `chord_deviation` is at
  most `line_tolerance` (a length; the fit's tolerance) for right: the arc
  is a line at that tolerance, and the fitter picks the simplest type that
  fits.  If `assignment` is given, it receives the piece of each segment
  (`Sample_set::no_curve` for a spurious one).
*/
inline Typing_scores score_segment_types(const std::vector<Polyline>& segments, const std::vector<Primitive_kind>& kinds,
                                         const std::vector<Primitive_piece>& truth, double s, double max_distance = 4.0,
                                         const Scoring_region& region = Scoring_region(), double line_tolerance = 0,
                                         std::vector<std::size_t>* assignment = nullptr)
{
  Typing_scores scores;
  scores.segments = segments.size();
  if (assignment) assignment->assign(segments.size(), Sample_set::no_curve);
  std::vector<Polyline> pieces;
  for (const Primitive_piece& p : truth) pieces.push_back(p.points);
  const Sample_set truth_samples = sample_polylines(pieces, {}, s / 4);
  const Nearest_sample nearest(truth_samples);
  for (std::size_t k = 0; k < segments.size(); ++k) {
    std::map<std::size_t, std::size_t> votes;
    for (const Point_3& p : segments[k]) {
      if (region && !region(p)) continue;
      const Nearest_sample::Result r = nearest(p);
      if (r.index == Sample_set::no_curve || r.distance > max_distance * s) continue;
      ++votes[truth_samples.curve[r.index]];
    }
    if (votes.empty()) continue;
    std::size_t best = votes.begin()->first;
    for (const auto& vote : votes)
      if (vote.second > votes[best]) best = vote.first;
    const std::size_t kind = std::size_t(truth[best].kind);
    if (assignment) (*assignment)[k] = best;
    ++scores.counted;
    ++scores.assigned[kind];
    if (k < kinds.size() && kinds[k] == truth[best].kind) {
      ++scores.correct;
      ++scores.correct_lenient;
      ++scores.right[kind];
    } else if (k < kinds.size() && kinds[k] == Primitive_kind::LINE && truth[best].kind == Primitive_kind::ARC &&
               truth[best].chord_deviation <= line_tolerance) {
      ++scores.correct_lenient;
    }
  }
  return scores;
}

} // namespace feature_curves_evaluation

#endif // FEATURE_CURVES_EVALUATION_METRICS_H
