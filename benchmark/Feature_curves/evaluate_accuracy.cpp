// evaluate_accuracy: how well detect_feature_curves() finds the feature curves
// of synthetic shapes with exact ground truth, and of the labelled ABC clouds,
// compared with CGAL's Voronoi covariance measure (VCM); and how well
// fit_parametric_curves() keeps them (the "parametric" row: the default
// method's curves fitted with lines, arcs and B-splines, sampled back).
//
//   evaluate_accuracy [--quick] [--shapes a,b,...] [--noise 0,0.1,0.3,0.6]
//                     [--methods m,...] [--points N] [--draw K] [--out DIR] [--data DIR]
//                     [--models DIR] [--no-abc] [--no-normals] [--write-curves]
//                     [--min-f1 F] [--no-parametric] [--tune-vcm [--vcm-offsets ...]]
//
// For each shape and noise level it runs every method, scores it with
// evaluation/metrics.h (lengths in units of s, the average spacing of the clean
// sampling) and prints a Markdown table; the same table and CSV files are
// written into --out.  --help lists the options.
#include "evaluation/metrics.h"
#include "evaluation/shapes.h"

#include <CGAL/Feature_curves/IO/write_polylines.h>
#include <CGAL/Feature_curves/detect_feature_curves.h>
#include <CGAL/Feature_curves/fit_parametric_curves.h>
#include <CGAL/Point_set_3.h>
#include <CGAL/Point_set_3/IO.h>
#include <CGAL/compute_average_spacing.h>
#include <CGAL/property_map.h>
#include <CGAL/vcm_estimate_edges.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <exception>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#ifndef FEATURE_CURVES_MODELS_DIR
#define FEATURE_CURVES_MODELS_DIR "build/models"
#endif
#ifndef FEATURE_CURVES_SHARED_DATA_DIR
#define FEATURE_CURVES_SHARED_DATA_DIR "/work/shared/data"
#endif

namespace FC = CGAL::Feature_curves;
namespace FCP = CGAL::Feature_curves::parameters;
namespace fs = std::filesystem;
using namespace feature_curves_evaluation;

namespace {

typedef FC::Feature_curve_network<Kernel> Network;
typedef FC::Parametric_curve_network<Kernel> Parametric_network;
typedef std::pair<Point_3, Vector_3> Point_with_normal;

// ---------------------------------------------------------------------------
// Settings of the evaluation.

/*
  CGAL's VCM (compute_vcm + vcm_is_on_feature_edge), its parameters as
  multiples of s, tuned ONCE for the whole suite with --tune-vcm: each setting
  of a grid is scored by its mean F1 at 2 s over the five synthetic shapes at
  0 and 0.3% noise (tuned on the test shapes themselves: if anything this
  favours the VCM).
  - Stage 1, 20k points per shape: offset radius R in {3, 6, 12} s,
    convolution radius r in {2, 4} s, threshold in {0.10, ..., 0.30}: best
    R 6, r 2, threshold 0.12 (0.829).
  - Stage 2, 20k points: R in {4.5, 6, 8}, r in {1, 2, 3}: best R 8, r 2,
    threshold 0.11 (0.849).  But at the evaluation's 50-60k points that
    setting misses the T-sphere's smooth crest (F1 0.04 instead of 0.92): the
    VCM responds to a smooth crest according to R against the crest's radius
    of curvature (0.04 here), not against s, so the tuning moved to the
    evaluation's own point counts.
  - Stage 3, the evaluation's clouds (the default grid of --tune-vcm): R in
    {4, 6, 8, 12}, r in {2, 3}, threshold in {0.08, ..., 0.20}: best R 12,
    r 3, threshold 0.10 (0.689; R 8 r 3 t 0.12: 0.667; R 6 r 3 t 0.20: 0.660,
    better on the sharp shapes but blind to the T-sphere's crest).  Past the
    grid's corner: R 12 r 4 t 0.12: 0.688, R 16 r 3 t 0.09: 0.670, R 16 r 4
    t 0.11: 0.673.  Kept: R 12 s, r 3 s, threshold 0.10.
  The ratio lambda_1 / (lambda_0 + lambda_1 + lambda_2) that
  vcm_is_on_feature_edge thresholds is scale-free; the radii follow s.
*/
struct Vcm_parameters
{
  double offset_radius;      // in s
  double convolution_radius; // in s
  double threshold;          // on lambda_1 / (lambda_0 + lambda_1 + lambda_2), eigenvalues ascending
};
const Vcm_parameters tuned_vcm{12.0, 3.0, 0.10};

const double junction_tolerance = 4.0;  // in s: matching of junctions
const double fragment_tolerance = 4.0;  // in s: votes of the fragmentation
const double border_margin = 10.0;      // in s: left out around the border of an open patch
const double end_coincidence = 1e-9;    // in s: an end on another polyline

const double type_tolerance_factor = 1e-4; // of the shape's diagonal: the vertices of a true line or arc

struct Method
{
  std::string key;   // command line, CSV
  std::string label; // tables
  bool curves;       // polylines (else flagged points)
};

// "parametric" is not a detector: it is the curves of "ellipsoid" fitted by
// fit_parametric_curves() (default parameters, the library's average spacing)
// and sampled back at that spacing.  It comes with "ellipsoid" (right after
// it) unless --no-parametric; asked for alone, it runs the ellipsoid's
// detection without reporting it.
const std::vector<Method>& all_methods()
{
  static const std::vector<Method> m{{"ellipsoid", "ellipsoid", true},
                                     {"parametric", "parametric (ellipsoid fitted)", true},
                                     {"ellipsoid_no_t", "ellipsoid, no T-joining", true},
                                     {"sphere", "growing sphere", true},
                                     {"sphere_no_t", "growing sphere, no T-joining", true},
                                     {"vcm", "VCM", false}};
  return m;
}

struct Shape_spec
{
  std::string name;
  std::size_t points; // full run
  unsigned seed;
};

const std::vector<Shape_spec>& all_shapes()
{
  static const std::vector<Shape_spec> s{{"t_sphere", 50000, 1},
                                         {"cube", 60000, 2},
                                         {"parallel_ridges", 50000, 3},
                                         {"fandisk", 60000, 4},
                                         {"graded_cylinder", 60000, 5},
                                         {"scanned_fandisk", 60000, 6}};
  return s;
}

// The seed of a shape's noise; `draw` > 0 gives other draws of the same noise level.
unsigned noise_seed(unsigned shape_seed, unsigned draw) { return 1000 + shape_seed + 100 * draw; }

struct Options
{
  bool quick = false;
  bool abc = true;
  bool normals = true;
  bool write_curves = false;
  bool tune_vcm = false;
  bool parametric = true;
  std::vector<std::string> shapes;
  std::vector<double> noise_percent{0, 0.1, 0.3, 0.6};
  bool noise_given = false;
  std::vector<std::string> methods;
  std::size_t points = 0; // 0: the shape's own count
  unsigned draw = 0;       // which draw of the noise (--draw)
  std::string out = "accuracy_results";
  std::string data_dir = FEATURE_CURVES_SHARED_DATA_DIR;
  std::string models_dir = FEATURE_CURVES_MODELS_DIR;
  std::vector<std::string> abc_sets; // empty: every variant of abc_variants()
  std::string abc_split = "all";     // all, tuning or held-out (see abc_in_split)
  double min_f1 = -1;
  // The grid of --tune-vcm (radii in s); the defaults are the last stage of the search.
  std::vector<double> vcm_offsets{4, 6, 8, 12};
  std::vector<double> vcm_convolutions{2, 3};
  std::vector<double> vcm_thresholds{0.08, 0.10, 0.11, 0.12, 0.13, 0.14, 0.16, 0.18, 0.20};
};

// ---------------------------------------------------------------------------
// Formatting.

std::string fixed(double v, int digits = 2)
{
  if (std::isnan(v)) return "-";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  std::ostringstream os;
  os << std::fixed << std::setprecision(digits) << v;
  return os.str();
}

std::string general(double v, int digits = 3)
{
  if (std::isnan(v)) return "-";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  std::ostringstream os;
  os << std::setprecision(digits) << v;
  return os.str();
}

std::string csv_number(double v)
{
  if (std::isnan(v)) return "";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  std::ostringstream os;
  os << std::setprecision(6) << v;
  return os.str();
}

std::string noise_label(double percent)
{
  std::ostringstream os;
  os << percent << "%";
  return os.str();
}

std::vector<std::string> split(const std::string& s, char sep = ',')
{
  std::vector<std::string> parts;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, sep))
    if (!item.empty()) parts.push_back(item);
  return parts;
}

// ---------------------------------------------------------------------------
// Running the methods.

struct Run_output
{
  bool curves = true;
  std::vector<Polyline> polylines;
  std::vector<Feature_type> types;
  std::vector<Point_3> library_junctions;
  std::vector<Point_3> flagged;
  FC::Detection_statistics statistics;
  double seconds = 0;
  // "parametric": the fitted segments (the polylines above are their samples), the time of the fit alone.
  std::shared_ptr<const Parametric_network> parametric;
  double fit_seconds = 0;
  std::size_t polyline_numbers = 0; // of the polylines that were fitted (see numbers_of)
};

template <class Range, class BaseNP>
Network detect(const Range& points, const BaseNP& base, const std::string& key)
{
  const FC::Growing_sphere_neighborhood sphere;
  if (key == "ellipsoid") return FC::detect_feature_curves(points, base);
  if (key == "ellipsoid_no_t") return FC::detect_feature_curves(points, FCP::combine(base, FCP::join_t_junctions(false)));
  if (key == "sphere") return FC::detect_feature_curves(points, FCP::combine(base, FCP::neighborhood_policy(sphere)));
  if (key == "sphere_no_t")
    return FC::detect_feature_curves(
      points, FCP::combine(base, FCP::neighborhood_policy(sphere), FCP::join_t_junctions(false)));
  throw std::invalid_argument("unknown method " + key);
}

std::vector<Point_3> vcm_flags(const std::vector<Point_3>& points, double s, const Vcm_parameters& p)
{
  std::vector<std::array<double, 6>> covariance;
  CGAL::compute_vcm(points, covariance, p.offset_radius * s, p.convolution_radius * s);
  std::vector<Point_3> flagged;
  for (std::size_t i = 0; i < points.size(); ++i)
    if (CGAL::vcm_is_on_feature_edge(covariance[i], p.threshold)) flagged.push_back(points[i]);
  return flagged;
}

double seconds_since(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Runs one method on `points`.  `normals` may be empty (the detector then
// orients its own); `s` is the unit of the VCM radii.  The time is that of the
// call to the method alone.
Run_output run_method(const Method& method, const std::vector<Point_3>& points, const std::vector<Vector_3>& normals,
                      double s, const Vcm_parameters& vcm = tuned_vcm)
{
  Run_output out;
  out.curves = method.curves;
  if (!method.curves) {
    const auto start = std::chrono::steady_clock::now();
    out.flagged = vcm_flags(points, s, vcm);
    out.seconds = seconds_since(start);
    return out;
  }
  Network network;
  if (!normals.empty()) {
    std::vector<Point_with_normal> pwn(points.size());
    for (std::size_t i = 0; i < points.size(); ++i) pwn[i] = {points[i], normals[i]};
    const auto base = CGAL::parameters::point_map(CGAL::First_of_pair_property_map<Point_with_normal>())
                        .normal_map(CGAL::Second_of_pair_property_map<Point_with_normal>());
    const auto start = std::chrono::steady_clock::now();
    network = detect(pwn, base, method.key);
    out.seconds = seconds_since(start);
  } else {
    const auto start = std::chrono::steady_clock::now();
    network = detect(points, CGAL::parameters::point_map(CGAL::Identity_property_map<Point_3>()), method.key);
    out.seconds = seconds_since(start);
  }
  out.polylines = std::move(network.polylines);
  out.types = std::move(network.types);
  out.library_junctions = std::move(network.junctions);
  out.statistics = network.statistics;
  return out;
}

// The numbers that store a segment, as --parametric's JSON has them without
// its redundancies: a line its two ends (6); an arc its ends, center, normal,
// radius and angle (14); a full circle a point on it, its center, normal and
// radius (11: the target is the source, the angle 2 pi); a B-spline its
// control points (3 each: the ends are the first and the last, the clamped
// uniform knots follow from their count).
std::size_t numbers_of(const FC::Parametric_segment<Kernel>& segment)
{
  switch (segment.type) {
  case FC::Parametric_curve_type::LINE: return 6;
  case FC::Parametric_curve_type::CIRCULAR_ARC: return segment.is_closed() ? 11 : 14;
  default: return 3 * segment.control_points.size();
  }
}

std::size_t numbers_of(const std::vector<Polyline>& polylines) // 3 per vertex, as -o writes them
{
  std::size_t n = 0;
  for (const Polyline& p : polylines) n += 3 * p.size();
  return n;
}

struct Warnings
{
  std::vector<std::string> lines;
  void add(const std::string& s)
  {
    lines.push_back(s);
    std::cerr << "warning: " << s << "\n";
  }
};

// "parametric": the curves of `detected` fitted with fit_parametric_curves()
// at the library's average spacing, and sampled back at that spacing.  The
// time is that of the detection plus the fit.
Run_output fit_method(const Run_output& detected)
{
  Network n;
  n.polylines = detected.polylines;
  n.types = detected.types;
  n.junctions = detected.library_junctions;
  n.statistics = detected.statistics;
  const double spacing = detected.statistics.parameters.average_spacing;
  const auto start = std::chrono::steady_clock::now();
  auto fitted = std::make_shared<const Parametric_network>(FC::fit_parametric_curves(n, spacing));
  Run_output out;
  out.fit_seconds = seconds_since(start);
  const Network sampled = fitted->sample(spacing);
  out.polylines = sampled.polylines;
  out.types = sampled.types;
  out.library_junctions = sampled.junctions;
  out.statistics = detected.statistics;
  out.seconds = detected.seconds + out.fit_seconds;
  out.parametric = std::move(fitted);
  out.polyline_numbers = numbers_of(detected.polylines);
  return out;
}

// Runs `methods` on one cloud, in order; "parametric" fits the curves of
// "ellipsoid", which runs for it when it is not among them.  A method that
// throws is left out, with a warning.
std::vector<std::pair<Method, Run_output>> run_methods(const std::vector<Method>& methods,
                                                       const std::vector<Point_3>& points,
                                                       const std::vector<Vector_3>& normals, double s,
                                                       const std::string& where, Warnings& warnings)
{
  std::vector<std::pair<Method, Run_output>> runs;
  std::shared_ptr<Run_output> ellipsoid;
  for (const Method& m : methods) {
    try {
      if (m.key == "parametric") {
        if (!ellipsoid) ellipsoid = std::make_shared<Run_output>(run_method(all_methods()[0], points, normals, s));
        runs.emplace_back(m, fit_method(*ellipsoid));
      } else {
        runs.emplace_back(m, run_method(m, points, normals, s));
        if (m.key == "ellipsoid") ellipsoid = std::make_shared<Run_output>(runs.back().second);
      }
    } catch (const std::exception& e) {
      warnings.add(where + " " + m.label + ": threw " + e.what());
    }
  }
  return runs;
}

// ---------------------------------------------------------------------------
// Scoring.

struct Row
{
  std::string set;   // shape name, or ABC folder
  std::string model; // ABC model, or empty
  double noise_percent = 0;
  std::string method;
  std::string method_label;
  std::size_t points = 0;
  double s = 0;
  Curve_scores curve;
  bool has_structure = false; // junctions and fragmentation apply
  Junction_scores junctions;
  Fragmentation_scores fragmentation;
  std::size_t excluded_samples = 0; // detected samples outside the scoring region
  std::size_t polylines = 0;
  std::size_t flagged = 0;
  FC::Detection_statistics statistics;
  double seconds = 0;
  // "ellipsoid" and "parametric" (on the synthetic shapes: distances; "parametric": typing).
  bool has_distances = false;
  Distance_scores distances; // in the unit box
  bool has_typing = false;
  Typing_scores typing;
  std::size_t numbers = 0;          // that store the curves of the row (0: not counted)
  std::size_t polyline_numbers = 0; // that store the polylines they came from (the ellipsoid's)
  bool is_parametric = false;
  std::size_t segments = 0, lines = 0, arcs = 0, circles = 0, bsplines = 0, parametric_junctions = 0;
  double fit_seconds = 0;
  double compactness() const { return numbers ? double(polyline_numbers) / double(numbers) : not_a_number; }
};

// Checks of the library's output that the scores would hide.
void check_output(const Run_output& out, double s, const std::string& where, Warnings& warnings)
{
  if (!out.curves) return;
  if (out.types.size() != out.polylines.size())
    warnings.add(where + ": " + std::to_string(out.polylines.size()) + " polylines but " +
                 std::to_string(out.types.size()) + " types");
  std::size_t short_ones = 0, untyped = 0;
  for (std::size_t i = 0; i < out.polylines.size(); ++i) {
    short_ones += out.polylines[i].size() < 2;
    untyped += i < out.types.size() && out.types[i] == Feature_type::NONE;
  }
  if (short_ones) warnings.add(where + ": " + std::to_string(short_ones) + " polylines of fewer than 2 points");
  if (untyped) warnings.add(where + ": " + std::to_string(untyped) + " polylines of type NONE");

  // Feature_curve_network::junctions should be the points where 3 or more ends meet.
  std::vector<bool> on_interior;
  const std::vector<Point_3> found = find_junctions(out.polylines, end_coincidence * s, &on_interior);
  std::vector<Point_3> meeting;
  std::size_t touching = 0;
  for (std::size_t k = 0; k < found.size(); ++k) {
    if (on_interior[k]) ++touching;
    else meeting.push_back(found[k]);
  }
  auto missing = [&](const std::vector<Point_3>& a, const std::vector<Point_3>& b) {
    std::size_t count = 0;
    for (const Point_3& p : a) {
      bool present = false;
      for (const Point_3& q : b) present = present || std::sqrt(CGAL::squared_distance(p, q)) <= end_coincidence * s;
      count += !present;
    }
    return count;
  };
  const std::size_t not_listed = missing(meeting, out.library_junctions);
  const std::size_t not_meeting = missing(out.library_junctions, meeting);
  if (not_listed || not_meeting)
    warnings.add(where + ": Feature_curve_network::junctions differs from the points where 3 or more ends meet: " +
                 std::to_string(not_listed) + " of " + std::to_string(meeting.size()) + " such points not listed, " +
                 std::to_string(not_meeting) + " of " + std::to_string(out.library_junctions.size()) +
                 " listed points are not such points");
  if (touching)
    warnings.add(where + ": " + std::to_string(touching) +
                 " polyline end(s) lie on the inside of another polyline without splitting it (counted as junctions)");
}

// `region`: where samples are scored; `fragment_region`: where they count
// for fragmentation (samples near an ignored crease too: a polyline that runs
// mostly along one is no piece of the truth).
Row score_run(const Run_output& out, const Sample_set& truth_samples, const std::vector<Point_3>& truth_junctions,
              bool truth_has_curves, double s, const Scoring_region& region, const Scoring_region& fragment_region,
              const std::string& where, Warnings& warnings)
{
  Row row;
  row.seconds = out.seconds;
  row.statistics = out.statistics;
  const Sample_set detected = out.curves ? sample_polylines(out.polylines, out.types, s / 4) : sample_points(out.flagged);
  row.curve = score_curves(detected, truth_samples, s, default_tolerances(), region);
  row.excluded_samples = detected.size() - row.curve.detected_samples;
  row.polylines = out.polylines.size();
  row.flagged = out.flagged.size();
  if (out.curves && truth_has_curves) {
    row.has_structure = true;
    const std::vector<Point_3> junctions = find_junctions(out.polylines, end_coincidence * s);
    check_output(out, s, where, warnings);
    row.junctions = score_junctions(junctions, truth_junctions, junction_tolerance * s, region);
    row.fragmentation = score_fragmentation(detected, truth_samples, s, fragment_tolerance, fragment_region);
  } else if (out.curves) {
    check_output(out, s, where, warnings);
  }
  return row;
}

// Where samples are counted: away from the border of an open patch, and
// (`with_ignored`) not nearer to an ignored crease than to the truth (within
// the largest tolerance of it).
Scoring_region region_of(const Shape& shape, const std::shared_ptr<const Sample_set>& truth, double s,
                         bool with_ignored = true)
{
  const auto border = shape.distance_to_border;
  const double margin = border_margin * s;
  std::shared_ptr<const Sample_set> ignored;
  std::shared_ptr<const Nearest_sample> to_ignored, to_truth;
  if (with_ignored && !shape.ignored.empty()) {
    ignored = std::make_shared<const Sample_set>(sample_polylines(shape.ignored, {}, s / 4));
    to_ignored = std::make_shared<const Nearest_sample>(*ignored);
    to_truth = std::make_shared<const Nearest_sample>(*truth);
  }
  if (!border && !ignored) return Scoring_region();
  const double reach = default_tolerances().back() * s;
  return [=](const Point_3& p) {
    if (border && border(p) < margin) return false;
    if (ignored) {
      const double d = (*to_ignored)(p).distance;
      if (d <= reach && d < (*to_truth)(p).distance) return false;
    }
    return true;
  };
}

Shape make_shape(const Shape_spec& spec, std::size_t n, const Options& options)
{
  if (spec.name == "t_sphere") return t_sphere(n, spec.seed);
  if (spec.name == "cube") return cube(n, spec.seed);
  if (spec.name == "parallel_ridges") return parallel_ridges(n, spec.seed);
  if (spec.name == "fandisk") return fandisk((fs::path(options.models_dir) / "fandisk.off").string(), n, spec.seed);
  if (spec.name == "graded_cylinder") return graded_cylinder(n, spec.seed);
  if (spec.name == "scanned_fandisk")
    return fandisk((fs::path(options.models_dir) / "fandisk.off").string(), n, spec.seed, Mesh_sampling::SCAN_LINES);
  throw std::invalid_argument("unknown shape " + spec.name);
}

double clean_spacing(const std::vector<Point_3>& points)
{
  return CGAL::compute_average_spacing<CGAL::Parallel_if_available_tag>(points, 6);
}

// ---------------------------------------------------------------------------
// Tables.

std::string prf(const Curve_scores& c, std::size_t k)
{
  return fixed(c.precision[k]) + "/" + fixed(c.recall[k]) + "/" + fixed(c.f1[k]);
}

void synthetic_table(std::ostream& os, const std::vector<Row>& rows)
{
  os << "| shape | noise | method | P/R/F1 @1s | P/R/F1 @2s | P/R/F1 @4s | Err | junct. P/R | "
        "fragments/curve | curves found | mean dist (s) | type ok | Chamfer | Hausdorff | typed | numbers | "
        "time (s) |\n"
     << "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const Row& r : rows) {
    os << "| " << r.set << " | " << noise_label(r.noise_percent) << " | " << r.method_label << " | "
       << prf(r.curve, 0) << " | " << prf(r.curve, 1) << " | " << prf(r.curve, 2) << " | " << general(r.curve.err)
       << " | ";
    if (r.has_structure)
      os << fixed(r.junctions.precision()) << "/" << fixed(r.junctions.recall()) << " (" << r.junctions.matched << "/"
         << r.junctions.detected << "/" << r.junctions.truth << ") | " << fixed(r.fragmentation.fragments_per_curve())
         << " | " << fixed(r.fragmentation.share_found()) << " | ";
    else
      os << "- | - | - | ";
    os << fixed(r.curve.mean_distance) << " | " << fixed(r.curve.type_agreement) << " | ";
    if (r.has_distances) os << general(r.distances.chamfer) << " | " << general(r.distances.hausdorff) << " | ";
    else os << "- | - | ";
    if (r.has_typing) os << fixed(r.typing.share()) << " (" << r.typing.correct << "/" << r.typing.counted << ") | ";
    else os << "- | ";
    if (!r.numbers) os << "- | ";
    else if (r.is_parametric) os << r.numbers << " (x" << fixed(r.compactness(), 1) << ") | ";
    else os << r.numbers << " | ";
    os << fixed(r.seconds, 1) << " |\n";
  }
}

// The parametric rows beside the rows of the polylines they were fitted to.
void parametric_table(std::ostream& os, const std::vector<Row>& rows)
{
  os << "| shape | noise | F1 @2s polylines / parametric | Chamfer | Hausdorff | segments L/A/C/B | junctions | "
        "typed: all, on lines, on arcs, lenient | numbers: polylines / parametric (x fewer) | fit (s) |\n"
     << "|---|---|---|---|---|---|---|---|---|---|\n";
  for (const Row& r : rows) {
    if (!r.is_parametric) continue;
    const Row* source = nullptr;
    for (const Row& e : rows)
      if (e.method == "ellipsoid" && e.set == r.set && e.model == r.model && e.noise_percent == r.noise_percent)
        source = &e;
    auto pair = [&](double a, double b, bool use_general) {
      return (source ? (use_general ? general(a) : fixed(a)) : std::string("-")) + " / " +
             (use_general ? general(b) : fixed(b));
    };
    os << "| " << r.set << " | " << noise_label(r.noise_percent) << " | "
       << pair(source ? source->curve.f1[1] : not_a_number, r.curve.f1[1], false) << " | ";
    if (r.has_distances)
      os << pair(source ? source->distances.chamfer : not_a_number, r.distances.chamfer, true) << " | "
         << pair(source ? source->distances.hausdorff : not_a_number, r.distances.hausdorff, true) << " | ";
    else
      os << "- | - | ";
    os << r.lines << "/" << r.arcs << "/" << r.circles << "/" << r.bsplines << " | " << r.parametric_junctions << " | ";
    if (r.has_typing)
      os << fixed(r.typing.share()) << " (" << r.typing.correct << "/" << r.typing.counted << "), "
         << r.typing.right[0] << "/" << r.typing.assigned[0] << ", " << r.typing.right[1] << "/"
         << r.typing.assigned[1] << ", " << fixed(r.typing.lenient_share()) << " | ";
    else
      os << "- | ";
    os << r.polyline_numbers << " / " << r.numbers << " (x" << fixed(r.compactness(), 1) << ") | "
       << fixed(r.fit_seconds, 2) << " |\n";
  }
}

void write_csv_header(std::ostream& os)
{
  os << "set,model,noise_percent,method,points,s";
  for (double t : default_tolerances())
    os << ",precision_" << t << "s,recall_" << t << "s,f1_" << t << "s";
  os << ",err,mean_distance_s,type_agreement,detected_samples,excluded_samples,truth_samples,junctions_truth,junctions_detected,"
        "junctions_matched,junction_precision,junction_recall,truth_curves,found_curves,assigned_polylines,"
        "unassigned_polylines,fragments_per_curve,share_found,polylines,flagged_points,candidates,feature_points,"
        "grown_polylines,gaps_bridged,t_junctions,short_curves_removed,library_spacing,omega,seconds,"
        "chamfer,hausdorff,detected_to_truth,truth_to_detected,typed_counted,typed_correct,typed_share,"
        "typed_on_lines,typed_lines_correct,typed_on_arcs,typed_arcs_correct,typed_share_lenient,numbers,"
        "polyline_numbers,compactness,"
        "segments,lines,arcs,circles,bsplines,parametric_junctions,fit_seconds\n";
}

void write_csv_row(std::ostream& os, const Row& r)
{
  os << r.set << "," << r.model << "," << r.noise_percent << "," << r.method << "," << r.points << ","
     << csv_number(r.s);
  for (std::size_t k = 0; k < r.curve.tolerances.size(); ++k)
    os << "," << csv_number(r.curve.precision[k]) << "," << csv_number(r.curve.recall[k]) << ","
       << csv_number(r.curve.f1[k]);
  os << "," << csv_number(r.curve.err) << "," << csv_number(r.curve.mean_distance) << ","
     << csv_number(r.curve.type_agreement) << "," << r.curve.detected_samples << "," << r.excluded_samples << ","
     << r.curve.truth_samples;
  if (r.has_structure)
    os << "," << r.junctions.truth << "," << r.junctions.detected << "," << r.junctions.matched << ","
       << csv_number(r.junctions.precision()) << "," << csv_number(r.junctions.recall()) << ","
       << r.fragmentation.truth_curves << "," << r.fragmentation.found_curves << ","
       << r.fragmentation.assigned_polylines << "," << r.fragmentation.unassigned_polylines << ","
       << csv_number(r.fragmentation.fragments_per_curve()) << "," << csv_number(r.fragmentation.share_found());
  else
    os << ",,,,,,,,,,,";
  const FC::Detection_statistics& st = r.statistics;
  os << "," << r.polylines << "," << r.flagged << "," << st.candidates << "," << st.feature_points << ","
     << st.grown_polylines << "," << st.gaps_bridged << "," << st.t_junctions << "," << st.short_curves_removed
     << "," << csv_number(st.parameters.average_spacing) << "," << csv_number(st.parameters.neighbor_radius) << ","
     << csv_number(r.seconds);
  if (r.has_distances)
    os << "," << csv_number(r.distances.chamfer) << "," << csv_number(r.distances.hausdorff) << ","
       << csv_number(r.distances.detected_to_truth) << "," << csv_number(r.distances.truth_to_detected);
  else
    os << ",,,,";
  if (r.has_typing)
    os << "," << r.typing.counted << "," << r.typing.correct << "," << csv_number(r.typing.share()) << ","
       << r.typing.assigned[0] << "," << r.typing.right[0] << "," << r.typing.assigned[1] << "," << r.typing.right[1]
       << "," << csv_number(r.typing.lenient_share());
  else
    os << ",,,,,,,,";
  if (r.numbers) os << "," << r.numbers << "," << r.polyline_numbers << "," << csv_number(r.compactness());
  else os << ",,,";
  if (r.is_parametric)
    os << "," << r.segments << "," << r.lines << "," << r.arcs << "," << r.circles << "," << r.bsplines << ","
       << r.parametric_junctions << "," << csv_number(r.fit_seconds);
  else
    os << ",,,,,,,";
  os << "\n";
}

// ---------------------------------------------------------------------------
// The labelled ABC clouds.

struct Labelled_cloud
{
  std::vector<Point_3> points;
  std::vector<Vector_3> normals;
  std::vector<Point_3> edge_points;
};

bool read_labelled_cloud(const std::string& file, Labelled_cloud& cloud, std::string& error)
{
  CGAL::Point_set_3<Point_3> ps;
  std::ifstream in(file, std::ios::binary);
  if (!in || !CGAL::IO::read_PLY(in, ps)) {
    error = "cannot read " + file;
    return false;
  }
  auto red = ps.property_map<boost::uint8_t>("red");
  auto green = ps.property_map<boost::uint8_t>("green");
  auto blue = ps.property_map<boost::uint8_t>("blue");
  if (!red.second || !green.second || !blue.second) {
    error = file + " has no uchar red, green, blue";
    return false;
  }
  const bool normals = ps.has_normal_map();
  for (auto it = ps.begin(); it != ps.end(); ++it) {
    const Point_3& p = ps.point(*it);
    cloud.points.push_back(p);
    if (normals) cloud.normals.push_back(ps.normal(*it));
    // A point on a sharp edge is red (the README's rule).
    if (red.first[*it] >= 150 && green.first[*it] < 100 && blue.first[*it] < 100) cloud.edge_points.push_back(p);
  }
  for (const Vector_3& n : cloud.normals)
    if (!(n.squared_length() > 0)) { // unusable normals: let the detector orient its own
      cloud.normals.clear();
      break;
    }
  return true;
}

// ---------------------------------------------------------------------------

void usage(std::ostream& os)
{
  os << "evaluate_accuracy: accuracy of detect_feature_curves() on shapes with exact ground truth\n"
        "  --quick            a small subset for a CTest regression run (cube and t_sphere,\n"
        "                     20k points, noise 0 and 0.3%, no ABC)\n"
        "  --shapes a,b,...   among t_sphere, cube, parallel_ridges, fandisk, graded_cylinder,\n"
        "                     scanned_fandisk\n"
        "                     (none: only the ABC clouds)\n"
        "  --noise 0,0.1,...  noise levels, in percent of the bounding-box diagonal\n"
        "                     (standard deviation of each coordinate)\n"
        "  --methods m,...    among ellipsoid, parametric, ellipsoid_no_t, sphere, sphere_no_t, vcm\n"
        "                     (parametric: the ellipsoid's curves fitted with fit_parametric_curves()\n"
        "                     and sampled back; it comes with ellipsoid unless --no-parametric)\n"
        "  --points N         number of points of every shape (default: the shape's own)\n"
        "  --draw K           the K-th draw of the noise of the synthetic shapes (default 0)\n"
        "  --out DIR          where accuracy.md and the CSV files go (default accuracy_results)\n"
        "  --data DIR         the shared data folder holding abc_labeled/ (default "
     << FEATURE_CURVES_SHARED_DATA_DIR
     << ")\n"
        "  --models DIR       the folder holding fandisk.off (default "
     << FEATURE_CURVES_MODELS_DIR
     << ")\n"
        "  --no-abc           skip the labelled ABC clouds\n"
        "  --abc-sets a,...   among clean, noise_0.04 (the data's folders), clean_no_normals, clean+0.1%,\n"
        "                     clean+0.2%, clean+0.5% (the clean clouds with Gaussian noise added, sigma of\n"
        "                     each coordinate that share of the diagonal, scored against the clean positions\n"
        "                     of their labelled points; seed from the model's name and --draw); default all\n"
        "  --abc-split S      all (default), tuning (the models at even positions in name order) or\n"
        "                     held-out (the odd ones): defaults are tuned on the first half only\n"
        "  --no-normals       do not give the exact normals to the detector (it then orients its own)\n"
        "  --write-curves     also write the detected and true curves (.polylines.txt) into DIR/curves\n"
        "  --min-f1 F         exit with status 1 if a run of the default method (or of parametric)\n"
        "                     has F1 at 2 s below F\n"
        "  --no-parametric    do not add the parametric row to ellipsoid\n"
        "  --tune-vcm         grid-search the VCM parameters instead of evaluating (on the selected\n"
        "                     shapes, by default at noise 0 and 0.3%), over\n"
        "  --vcm-offsets a,b  offset radii, in s (default 4,6,8,12)\n"
        "  --vcm-convolutions a,b  convolution radii, in s (default 2,3)\n"
        "  --vcm-thresholds a,b    thresholds (default 0.08,0.10,...,0.20)\n";
}

std::vector<double> numbers(const std::string& list)
{
  std::vector<double> v;
  for (const std::string& item : split(list)) v.push_back(std::stod(item));
  return v;
}

bool parse(int argc, char** argv, Options& o)
{
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw std::invalid_argument(a + " needs a value");
      return argv[++i];
    };
    if (a == "--help" || a == "-h") {
      usage(std::cout);
      return false;
    } else if (a == "--quick") o.quick = true;
    else if (a == "--shapes") o.shapes = split(value());
    else if (a == "--noise") {
      o.noise_percent = numbers(value());
      o.noise_given = true;
    } else if (a == "--methods") o.methods = split(value());
    else if (a == "--points") o.points = std::stoul(value());
    else if (a == "--draw") o.draw = unsigned(std::stoul(value()));
    else if (a == "--out") o.out = value();
    else if (a == "--data") o.data_dir = value();
    else if (a == "--models") o.models_dir = value();
    else if (a == "--no-abc") o.abc = false;
    else if (a == "--abc-sets") o.abc_sets = split(value());
    else if (a == "--abc-split") {
      o.abc_split = value();
      if (o.abc_split != "all" && o.abc_split != "tuning" && o.abc_split != "held-out")
        throw std::invalid_argument("--abc-split takes all, tuning or held-out");
    }
    else if (a == "--no-normals") o.normals = false;
    else if (a == "--write-curves") o.write_curves = true;
    else if (a == "--min-f1") o.min_f1 = std::stod(value());
    else if (a == "--no-parametric") o.parametric = false;
    else if (a == "--tune-vcm") o.tune_vcm = true;
    else if (a == "--vcm-offsets") o.vcm_offsets = numbers(value());
    else if (a == "--vcm-convolutions") o.vcm_convolutions = numbers(value());
    else if (a == "--vcm-thresholds") o.vcm_thresholds = numbers(value());
    else throw std::invalid_argument("unknown option " + a + " (--help lists them)");
  }
  if (o.quick) {
    if (o.shapes.empty()) o.shapes = {"cube", "t_sphere"};
    if (!o.noise_given) o.noise_percent = {0, 0.3};
    if (o.points == 0) o.points = 20000;
    o.abc = false;
  }
  return true;
}

std::vector<Shape_spec> selected_shapes(const Options& o)
{
  if (o.shapes.empty()) return all_shapes();
  std::vector<Shape_spec> out;
  if (o.shapes == std::vector<std::string>{"none"}) return out;
  for (const std::string& name : o.shapes) {
    bool found = false;
    for (const Shape_spec& s : all_shapes())
      if (s.name == name) {
        out.push_back(s);
        found = true;
      }
    if (!found) throw std::invalid_argument("unknown shape " + name);
  }
  return out;
}

std::vector<Method> selected_methods(const Options& o)
{
  std::vector<std::string> keys = o.methods;
  if (keys.empty())
    for (const Method& m : all_methods()) keys.push_back(m.key);
  std::vector<Method> out;
  for (const std::string& key : keys) {
    bool found = false;
    for (const Method& m : all_methods())
      if (m.key == key && (key != "parametric" || o.parametric)) {
        bool again = false;
        for (const Method& done : out) again = again || done.key == key;
        if (!again) out.push_back(m);
        found = true;
        // The parametric row comes with the ellipsoid's, right after it.
        if (key == "ellipsoid" && o.parametric && std::find(keys.begin(), keys.end(), "parametric") == keys.end())
          out.push_back(all_methods()[1]);
      }
    if (!found && !(key == "parametric" && !o.parametric)) throw std::invalid_argument("unknown method " + key);
  }
  return out;
}

std::string file_stem(const std::string& set, double noise, const std::string& what)
{
  std::ostringstream os;
  os << set << "_noise" << noise << "_" << what;
  return os.str();
}

void write_polylines_file(const fs::path& file, const std::vector<Polyline>& polylines)
{
  std::ofstream out(file);
  FC::IO::write_polylines(out, polylines);
}

// The clean clouds of the selected shapes with their spacing and truth.
struct Prepared_shape
{
  Shape_spec spec;
  Shape clean;
  double s;
  std::shared_ptr<const Sample_set> truth;
  Scoring_region region;
  Scoring_region fragment_region;      // the border alone
  double unit_scale;                   // into the unit box (Chamfer, Hausdorff)
  std::vector<Primitive_piece> pieces; // the lines and arcs of the truth
};

bool prepare(const Shape_spec& spec, const Options& o, Prepared_shape& p, std::ostream& log)
{
  p.spec = spec;
  try {
    p.clean = make_shape(spec, o.points ? o.points : spec.points, o);
  } catch (const std::exception& e) {
    log << "skipping " << spec.name << ": " << e.what() << "\n";
    return false;
  }
  p.s = clean_spacing(p.clean.points);
  p.truth = std::make_shared<const Sample_set>(sample_polylines(p.clean.truth.curves, p.clean.truth.types, p.s / 4));
  p.region = region_of(p.clean, p.truth, p.s);
  p.fragment_region = region_of(p.clean, p.truth, p.s, false);
  p.unit_scale = unit_box_scale(p.clean.points);
  const double tolerance = type_tolerance_factor * bounding_box_diagonal(p.clean.points);
  p.pieces.clear();
  for (const Polyline& curve : p.clean.truth.curves)
    for (Primitive_piece& piece : split_into_primitives(curve, tolerance)) p.pieces.push_back(std::move(piece));
  return true;
}

// The numbers of "ellipsoid" and "parametric", and for parametric its segments.
void count_numbers(Row& row, const Run_output& out)
{
  row.numbers = row.polyline_numbers = numbers_of(out.polylines);
  if (!out.parametric) return;
  const Parametric_network& net = *out.parametric;
  row.is_parametric = true;
  row.numbers = 0;
  for (const auto& segment : net.segments) {
    row.numbers += numbers_of(segment);
    row.lines += segment.type == FC::Parametric_curve_type::LINE;
    row.arcs += segment.type == FC::Parametric_curve_type::CIRCULAR_ARC && !segment.is_closed();
    row.circles += segment.is_closed();
    row.bsplines += segment.type == FC::Parametric_curve_type::CUBIC_BSPLINE;
  }
  row.polyline_numbers = out.polyline_numbers;
  row.segments = net.size();
  row.parametric_junctions = net.junctions.size();
  row.fit_seconds = out.fit_seconds;
}

// Chamfer and Hausdorff distances in the unit box for "ellipsoid" and
// "parametric", and for parametric the kinds of its segments.
void score_against_truth(Row& row, const Run_output& out, const Prepared_shape& p)
{
  const Sample_set detected = sample_polylines(out.polylines, out.types, p.s / 4);
  row.has_distances = true;
  row.distances = score_distances(detected, *p.truth, p.unit_scale, p.region);
  if (!out.parametric) return;
  std::vector<Polyline> samples;
  std::vector<Primitive_kind> kinds;
  for (const auto& segment : out.parametric->segments) {
    samples.push_back(segment.sample(p.s / 4));
    kinds.push_back(segment.type == FC::Parametric_curve_type::LINE           ? Primitive_kind::LINE
                    : segment.type == FC::Parametric_curve_type::CIRCULAR_ARC ? Primitive_kind::ARC
                                                                              : Primitive_kind::SPLINE);
  }
  row.typing = score_segment_types(samples, kinds, p.pieces, p.s, fragment_tolerance, p.region,
                                   double(out.parametric->tolerance));
  row.has_typing = true;
}

// --tune-vcm: the grid of the VCM parameters.
// The sets of ABC clouds evaluated: the two folders of the data, and the
// clean clouds with Gaussian noise added (sigma of each coordinate a
// percentage of the bounding-box diagonal, as for the synthetic shapes) or
// with their normals dropped.
struct Abc_variant
{
  std::string name;   // row set "abc_" + name
  std::string folder; // clean or noise_0.04
  double noise_percent = 0;
  bool normals = true;
};

const std::vector<Abc_variant>& abc_variants()
{
  static const std::vector<Abc_variant> v{{"clean", "clean", 0, true},
                                          {"noise_0.04", "noise_0.04", 0, true},
                                          {"clean_no_normals", "clean", 0, false},
                                          {"clean+0.1%", "clean", 0.1, true},
                                          {"clean+0.2%", "clean", 0.2, true},
                                          {"clean+0.5%", "clean", 0.5, true}};
  return v;
}

std::vector<Abc_variant> selected_abc_variants(const Options& o)
{
  if (o.abc_sets.empty()) return abc_variants();
  std::vector<Abc_variant> out;
  for (const std::string& name : o.abc_sets) {
    const auto it = std::find_if(abc_variants().begin(), abc_variants().end(),
                                 [&](const Abc_variant& v) { return v.name == name; });
    if (it == abc_variants().end()) throw std::invalid_argument("unknown ABC set " + name + " (--help lists them)");
    out.push_back(*it);
  }
  return out;
}

// The models are split once, by their sorted position, into a tuning half
// (even positions) and a held-out half (odd positions): defaults are tuned
// on the first only, and the second shows whether they carry over.
bool abc_in_split(const std::string& split, std::size_t position)
{
  if (split == "tuning") return position % 2 == 0;
  if (split == "held-out") return position % 2 == 1;
  return true;
}

// The seed of the noise added to an ABC model: from its name and the draw.
unsigned abc_noise_seed(const std::string& model, unsigned draw)
{
  unsigned seed = 7919;
  for (char c : model) seed = seed * 31 + unsigned(c);
  return seed + 100 * draw;
}

void add_gaussian_noise(Labelled_cloud& cloud, double percent, unsigned seed)
{
  const double sigma = percent / 100 * bounding_box_diagonal(cloud.points);
  std::mt19937 rng(seed);
  std::normal_distribution<double> g(0.0, sigma);
  for (Point_3& p : cloud.points) {
    const double dx = g(rng), dy = g(rng), dz = g(rng);
    p = Point_3(p.x() + dx, p.y() + dy, p.z() + dz);
  }
}

std::vector<fs::path> abc_files(const fs::path& folder)
{
  std::vector<fs::path> files;
  if (fs::is_directory(folder))
    for (const auto& e : fs::directory_iterator(folder))
      if (e.path().extension() == ".ply") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files;
}

// Every method on one cloud of a variant, scored against its labels, which
// stay those of the clean cloud when noise is added (the labels mark the
// points of the sharp edges, wherever noise moves them).
void evaluate_abc_cloud(const Options& o, const Abc_variant& variant, const fs::path& file,
                        const std::vector<Method>& methods, Warnings& warnings, std::vector<Row>& rows)
{
  Labelled_cloud cloud;
  std::string error;
  if (!read_labelled_cloud(file.string(), cloud, error)) {
    warnings.add("ABC: " + error);
    return;
  }
  const std::string model = file.stem().string(), where = "ABC " + variant.name + "/" + model;
  const double s = clean_spacing(cloud.points); // of the clean cloud, as for the synthetic shapes
  if (variant.noise_percent > 0) {
    add_gaussian_noise(cloud, variant.noise_percent, abc_noise_seed(model, o.draw));
  }
  const Sample_set truth = sample_points(cloud.edge_points);
  std::cerr << where << ": " << cloud.points.size() << " points, " << cloud.edge_points.size() << " labelled\n";
  const bool normals = o.normals && variant.normals;
  const auto runs = run_methods(methods, cloud.points, normals ? cloud.normals : std::vector<Vector_3>(), s, where,
                                warnings);
  for (const auto& run : runs) {
    const Method& m = run.first;
    Row row = score_run(run.second, truth, {}, false, s, Scoring_region(), Scoring_region(), where + " " + m.label,
                        warnings);
    if (m.key == "ellipsoid" || m.key == "parametric") count_numbers(row, run.second);
    row.set = "abc_" + variant.name;
    row.model = model;
    row.noise_percent = variant.noise_percent;
    row.method = m.key;
    row.method_label = m.label;
    row.points = cloud.points.size();
    row.s = s;
    std::cerr << "  " << where << " " << m.label << ": F1 @2s " << fixed(row.curve.f1[1]) << "\n";
    rows.push_back(row);
  }
}

std::vector<Row> evaluate_abc(const Options& o, const std::vector<Abc_variant>& variants,
                              const std::vector<Method>& methods, std::ostringstream& notes, Warnings& warnings)
{
  std::vector<Row> rows;
  const fs::path abc_dir = fs::path(o.data_dir) / "abc_labeled";
  if (!fs::is_directory(abc_dir)) {
    notes << "ABC clouds skipped: " << abc_dir.string() << " is absent.\n";
    return rows;
  }
  if (o.abc_split != "all") notes << "ABC clouds: the " << o.abc_split << " half of the models only.\n";
  for (const Abc_variant& variant : variants) {
    const std::vector<fs::path> files = abc_files(abc_dir / variant.folder);
    if (files.empty()) notes << "ABC " << variant.name << ": no .ply files in " << (abc_dir / variant.folder).string() << "\n";
    for (std::size_t i = 0; i < files.size(); ++i)
      if (abc_in_split(o.abc_split, i)) evaluate_abc_cloud(o, variant, files[i], methods, warnings, rows);
  }
  return rows;
}

int tune_vcm(const Options& o)
{
  Options t = o;
  if (!t.noise_given) t.noise_percent = {0, 0.3};
  const std::vector<double>&offsets = t.vcm_offsets, &convolutions = t.vcm_convolutions,
                             &thresholds = t.vcm_thresholds;
  // sum of F1 at 2 s per (offset, convolution, threshold)
  std::map<std::tuple<double, double, double>, std::pair<double, int>> total;
  for (const Shape_spec& spec : selected_shapes(t)) {
    Prepared_shape p;
    if (!prepare(spec, t, p, std::cout)) continue;
    for (double noise : t.noise_percent) {
      const Shape noisy = with_noise(p.clean, noise / 100, noise_seed(spec.seed, o.draw));
      for (double R : offsets)
        for (double r : convolutions) {
          std::vector<std::array<double, 6>> cov;
          CGAL::compute_vcm(noisy.points, cov, R * p.s, r * p.s);
          for (double th : thresholds) {
            std::vector<Point_3> flagged;
            for (std::size_t i = 0; i < noisy.points.size(); ++i)
              if (CGAL::vcm_is_on_feature_edge(cov[i], th)) flagged.push_back(noisy.points[i]);
            const Curve_scores c = score_curves(sample_points(flagged), *p.truth, p.s, default_tolerances(), p.region);
            auto& acc = total[{R, r, th}];
            acc.first += c.f1[1];
            acc.second += 1;
            std::cout << spec.name << " noise " << noise << "% R " << R << " r " << r << " threshold " << th
                      << ": P/R/F1 @2s " << prf(c, 1) << "\n";
          }
        }
    }
  }
  std::vector<std::pair<double, std::tuple<double, double, double>>> ranked;
  for (const auto& e : total) ranked.emplace_back(e.second.first / e.second.second, e.first);
  std::sort(ranked.rbegin(), ranked.rend());
  std::cout << "\n| offset R (s) | convolution r (s) | threshold | mean F1 @2s |\n|---|---|---|---|\n";
  for (const auto& e : ranked)
    std::cout << "| " << std::get<0>(e.second) << " | " << std::get<1>(e.second) << " | " << std::get<2>(e.second)
              << " | " << fixed(e.first, 3) << " |\n";
  return 0;
}

} // namespace

int main(int argc, char** argv)
{
  Options o;
  try {
    if (!parse(argc, argv, o)) return 0;
    if (o.tune_vcm) return tune_vcm(o);
  } catch (const std::exception& e) {
    std::cerr << "evaluate_accuracy: " << e.what() << "\n";
    return 2;
  }

  const auto start = std::chrono::steady_clock::now();
  std::vector<Shape_spec> shapes;
  std::vector<Method> methods;
  try {
    shapes = selected_shapes(o);
    methods = selected_methods(o);
  } catch (const std::exception& e) {
    std::cerr << "evaluate_accuracy: " << e.what() << "\n";
    return 2;
  }
  fs::create_directories(o.out);
  if (o.write_curves) fs::create_directories(fs::path(o.out) / "curves");
  Warnings warnings;
  std::ostringstream notes; // skipped data and the like

  // Synthetic shapes.
  std::vector<Row> rows;
  std::ostringstream shape_table;
  shape_table << "| shape | points | s | curves | junctions | description |\n|---|---|---|---|---|---|\n";
  for (const Shape_spec& spec : shapes) {
    Prepared_shape p;
    if (!prepare(spec, o, p, notes)) continue;
    shape_table << "| " << spec.name << " | " << p.clean.points.size() << " | " << general(p.s, 4) << " | "
                << p.clean.truth.curves.size() << " | " << p.clean.truth.junctions.size() << " | "
                << p.clean.description << " |\n";
    std::cerr << spec.name << ": " << p.clean.points.size() << " points, s = " << p.s << "\n";
    if (o.write_curves) {
      write_polylines_file(fs::path(o.out) / "curves" / (spec.name + "_truth.polylines.txt"), p.clean.truth.curves);
      if (!p.clean.ignored.empty())
        write_polylines_file(fs::path(o.out) / "curves" / (spec.name + "_ignored.polylines.txt"), p.clean.ignored);
    }
    for (double noise : o.noise_percent) {
      const Shape noisy = with_noise(p.clean, noise / 100, noise_seed(spec.seed, o.draw));
      if (o.write_curves) { // the cloud too, so that the tool can draw it with the curves
        std::ofstream xyz((fs::path(o.out) / "curves" / file_stem(spec.name, noise, "points")).string() + ".xyz");
        xyz.precision(17);
        for (const Point_3& q : noisy.points) xyz << q.x() << " " << q.y() << " " << q.z() << "\n";
      }
      const auto runs = run_methods(methods, noisy.points, o.normals ? noisy.normals : std::vector<Vector_3>(), p.s,
                                    spec.name + " " + noise_label(noise), warnings);
      for (const auto& run : runs) {
        const Method& m = run.first;
        const Run_output& out = run.second;
        const std::string where = spec.name + " " + noise_label(noise) + " " + m.label;
        Row row = score_run(out, *p.truth, p.clean.truth.junctions, true, p.s, p.region, p.fragment_region, where,
                            warnings);
        if (m.key == "ellipsoid" || m.key == "parametric") {
          count_numbers(row, out);
          score_against_truth(row, out, p);
        }
        row.set = spec.name;
        row.noise_percent = noise;
        row.method = m.key;
        row.method_label = m.label;
        row.points = noisy.points.size();
        row.s = p.s;
        rows.push_back(row);
        std::cerr << "  " << where << ": F1 @2s " << fixed(row.curve.f1[1]) << ", " << fixed(row.seconds, 1)
                  << " s\n";
        if (o.write_curves && m.curves) {
          const fs::path stem = fs::path(o.out) / "curves" / file_stem(spec.name, noise, m.key);
          write_polylines_file(stem.string() + ".polylines.txt", out.polylines);
          std::ofstream types(stem.string() + ".types.txt");
          for (Feature_type t : out.types) types << (t == Feature_type::RIDGE ? "ridge" : t == Feature_type::VALLEY ? "valley" : "none") << "\n";
        }
      }
    }
  }

  // The labelled ABC clouds.
  const std::vector<Abc_variant> abc_sets = selected_abc_variants(o);
  std::vector<Row> abc_rows;
  if (o.abc) abc_rows = evaluate_abc(o, abc_sets, methods, notes, warnings);

  const double total_seconds = seconds_since(start);

  // The report.
  std::ostringstream md;
  md << "# Feature_curves accuracy evaluation\n\n"
     << "Lengths are in units of s, the average spacing of the CLEAN sampling "
        "(CGAL::compute_average_spacing, 6 neighbours).  Curves are resampled every s/4 at most; "
        "P = share of detected samples within the tolerance of the truth, R = share of true samples within "
        "the tolerance of a detection (length-weighted), at 1, 2 and 4 s.  Err = variance over true samples of "
        "exp(distance to the nearest detection in s) (the thesis' eq. 4.1-4.3).  Junctions: P/R (matched/"
        "detected/true), one-to-one within "
     << junction_tolerance
     << " s.  Fragments/curve: detected polylines per found true curve (a polyline belongs to the true curve "
        "nearest to most of its samples within 4 s, and to none when fewer than half of its samples, those near "
        "an ignored crease included, are within 4 s of the truth); curves found: share of the true curves "
        "to which a polyline is assigned.  Mean dist: from detected samples to the truth, in s.  Type ok: share of "
        "detected samples within 2 s of the truth with the type (ridge/valley) of the nearest true curve.  Time: "
        "wall time of the method alone (parametric: the detection plus the fit).\n\n"
     << "Parametric: the ellipsoid's curves fitted by fit_parametric_curves() (default tolerance 2 average "
        "spacings, corner angle 45 degrees, the library's own spacing) and sampled back at that spacing; its "
        "samples are scored as every method's.  For ellipsoid and parametric only: Chamfer = (mean over the "
        "detected samples of the distance to the nearest true sample + mean over the true samples of the distance "
        "to the nearest detected sample) / 2, and Hausdorff = the largest of those distances, the samples s/4 apart "
        "at most, the shape scaled uniformly into the unit cube (its bounding box's largest side 1), over the "
        "scored samples (as the learning papers report them; some sum the two means instead: twice ours).  "
        "Typed: the share of the fitted segments of the kind (line, arc) of the true piece that most of their "
        "samples within 4 s are nearest to (the true curves split into lines and arcs whose vertices lie within "
        "1e-4 of the shape's diagonal of their chord or of a circle; segments away from the truth not counted), "
        "with the counts right/counted.  Numbers: the numbers that store the curves: 3 per polyline vertex, or "
        "for the parametric segments 6 per line, 14 per arc, 11 per full circle, 3 per B-spline control point "
        "(the knots follow from their count), and (x) how many times fewer than the polylines they came from.\n\n"
     << "Noise: Gaussian, standard deviation of each coordinate in percent of the bounding-box diagonal.  "
     << (o.normals ? "The detector is given the exact normals (they fix only the orientation). "
                   : "The detector orients its own normals. ")
     << "VCM: offset radius " << tuned_vcm.offset_radius << " s, convolution radius "
     << tuned_vcm.convolution_radius << " s, threshold " << tuned_vcm.threshold
     << " (tuned once, see evaluate_accuracy.cpp).  Open patches: points within " << border_margin
     << " s of the border are not scored; detected samples nearer to an ignored crease of a shape (the "
        "T-sphere's seams, fandisk's facet edges of 10-30 degrees) than to the truth, within 4 s of it, are not "
        "scored either.\n\n";
  if (!rows.empty()) {
    md << "## Shapes\n\n" << shape_table.str() << "\n## Synthetic shapes\n\n";
    synthetic_table(md, rows);
    bool any_parametric = false;
    for (const Row& r : rows) any_parametric = any_parametric || r.is_parametric;
    if (any_parametric) {
      md << "\n## Parametric curves\n\n"
         << "The parametric rows beside the ellipsoid's polylines they were fitted to: F1 at 2 s, Chamfer and "
            "Hausdorff distances (unit box), segments (lines/arcs/circles/B-splines) and their junctions, typed "
            "segments (all, those on true lines, those on true arcs: right/counted; lenient: also counting a line "
            "on a true arc that lies within the fit's tolerance of its chord, where the simpler type does fit), "
            "numbers, time of the fit alone.\n\n";
      parametric_table(md, rows);
    }
  }

  if (!abc_rows.empty()) {
    md << "\n## ABC clouds (PCEDNet's labelled set)\n\n"
       << "Means over the models of P/R/F1 of the detected samples against the points labelled as sharp edges "
          "(a band a few points wide), s taken from each cloud.  A model with no detection counts 0 in F1 and is "
          "left out of the mean P.  The published figures are per-point classification scores (labels against "
          "labels), printed for scale, not strictly comparable: PCEDNet "
          "0.75/0.66/0.67, EC-Net 0.39/0.62/0.45, covariance analysis 0.32/0.85/0.45 on the clean clouds; every "
          "method there falls to a mean F1 of about 0.2-0.34 on the noisy ones.\n\n"
       << "| set | method | models | P/R/F1 @1s | P/R/F1 @2s | P/R/F1 @4s | mean dist (s) | time (s) | published "
          "P/R/F1 |\n|---|---|---|---|---|---|---|---|---|\n";
    for (const Abc_variant& variant : abc_sets)
      for (const Method& m : methods) {
        const std::string set = variant.name;
        std::vector<const Row*> sel;
        for (const Row& r : abc_rows)
          if (r.set == "abc_" + set && r.method == m.key) sel.push_back(&r);
        if (sel.empty()) continue;
        auto mean = [&](auto get) {
          double sum = 0;
          int count = 0;
          for (const Row* r : sel) {
            const double v = get(*r);
            if (!std::isnan(v)) {
              sum += v;
              ++count;
            }
          }
          return count ? sum / count : not_a_number;
        };
        double seconds = 0;
        for (const Row* r : sel) seconds += r->seconds;
        md << "| " << set << " | " << m.label << " | " << sel.size() << " | ";
        for (std::size_t k = 0; k < default_tolerances().size(); ++k)
          md << fixed(mean([&](const Row& r) { return r.curve.precision[k]; })) << "/"
             << fixed(mean([&](const Row& r) { return r.curve.recall[k]; })) << "/"
             << fixed(mean([&](const Row& r) { return r.curve.f1[k]; })) << " | ";
        md << fixed(mean([](const Row& r) { return r.curve.mean_distance; })) << " | " << fixed(seconds, 1) << " | "
           << (set == "clean" ? "PCEDNet 0.75/0.66/0.67" : set == "noise_0.04" ? "F1 0.2-0.34" : "-") << " |\n";
      }
  }
  if (!notes.str().empty()) md << "\n## Notes\n\n" << notes.str();
  if (!warnings.lines.empty()) {
    md << "\n## Warnings about the library's output\n\n";
    for (const std::string& w : warnings.lines) md << "- " << w << "\n";
  }
  md << "\nTotal time: " << fixed(total_seconds, 0) << " s.\n";

  std::cout << md.str();
  {
    std::ofstream f(fs::path(o.out) / "accuracy.md");
    f << md.str();
  }
  {
    std::ofstream f(fs::path(o.out) / "accuracy_synthetic.csv");
    write_csv_header(f);
    for (const Row& r : rows) write_csv_row(f, r);
  }
  if (!abc_rows.empty()) {
    std::ofstream f(fs::path(o.out) / "accuracy_abc.csv");
    write_csv_header(f);
    for (const Row& r : abc_rows) write_csv_row(f, r);
  }

  if (o.min_f1 >= 0) {
    bool failed = false;
    for (const Row& r : rows)
      if ((r.method == "ellipsoid" || r.method == "parametric") && !(r.curve.f1[1] >= o.min_f1)) {
        std::cerr << "regression: " << r.set << " " << noise_label(r.noise_percent) << " " << r.method
                  << " F1 @2s " << fixed(r.curve.f1[1]) << " < " << o.min_f1 << "\n";
        failed = true;
      }
    if (failed) return 1;
  }
  return 0;
}
