// The run of the `feature_curves` tool: detect_feature_curves() with the
// options of the command line, the parameters as the run used them (for the
// summary), and fit_parametric_curves() on its curves.
#ifndef FEATURE_CURVES_TOOL_DETECTION_H
#define FEATURE_CURVES_TOOL_DETECTION_H

#include "Options.h"
#include "Types.h"

#include <CGAL/Feature_curves/detect_feature_curves.h>
#include <CGAL/Feature_curves/fit_parametric_curves.h>

#include <chrono>
#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace feature_curves_tool {

namespace fcp = CGAL::Feature_curves::parameters;
typedef fc::Feature_curve_network<Kernel> Network;
typedef fc::Parametric_curve_network<Kernel> Parametric_network;
typedef std::chrono::steady_clock Clock;

inline double seconds_since(Clock::time_point start)
{
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// A parameter as the run used it, and whether it was the default.
struct Used_value
{
  double value = 0;
  bool is_default = true;
};

struct Used_parameters
{
  Used_value number_of_neighbors, degree_fitting, degree_monge, neighbor_radius, neighbor_radius_factor,
    ridge_threshold, valley_threshold, correlation_threshold, correlation_radius, ellipsoid_ratio, gap_cone_angle,
    maximum_gap_length, minimum_curve_length;
  bool join_t_junctions = true, join_t_junctions_default = true;
  bool incremental = false, policy_default = true;
};

// What the detection gives: the curves and the labels of each point.
struct Detection
{
  Network network;
  std::vector<fc::Feature_type> candidates, features;
  std::vector<fc::Principal_curvatures<Kernel>> curvatures;
  Used_parameters used;
};

template <class T>
Used_value used(const std::optional<T>& given, double value)
{
  return {value, !given.has_value()};
}

// The named parameters of the options.  Every parameter is passed as a
// std::optional: an empty one means the library's default, so one parameter
// pack serves every command line; `extra` (the output maps) are appended.
template <class Policy, class... Extra>
auto named_parameters(const Parameters& p, const Policy& policy, const std::function<bool(double)>& callback,
                      const Extra&... extra)
{
  return fcp::combine(
    CGAL::parameters::degree_fitting(p.degree_fitting).degree_monge(p.degree_monge).neighbor_radius(p.neighbor_radius)
      .callback(callback),
    fcp::number_of_neighbors(p.number_of_neighbors), fcp::neighbor_radius_factor(p.neighbor_radius_factor),
    fcp::ridge_threshold(p.ridge_threshold), fcp::valley_threshold(p.valley_threshold),
    fcp::correlation_threshold(p.correlation_threshold), fcp::correlation_radius(p.correlation_radius),
    fcp::ellipsoid_ratio(p.ellipsoid_ratio), fcp::gap_cone_angle(p.gap_cone_angle),
    fcp::maximum_gap_length(p.maximum_gap_length), fcp::minimum_curve_length(p.minimum_curve_length),
    fcp::join_t_junctions(p.join_t_junctions), fcp::neighborhood_policy(policy), extra...);
}

// Every value as the library resolved it (`r`), and whether it was the default.
inline Used_parameters used_parameters(const Parameters& p, const fc::Detection_parameters& r)
{
  Used_parameters u;
  u.number_of_neighbors = used(p.number_of_neighbors, double(r.number_of_neighbors));
  u.degree_fitting = used(p.degree_fitting, double(r.degree_fitting));
  u.degree_monge = used(p.degree_monge, double(r.degree_monge));
  u.neighbor_radius = used(p.neighbor_radius, r.neighbor_radius);
  u.neighbor_radius_factor =
    used(p.neighbor_radius_factor, p.neighbor_radius_factor.value_or(Defaults::neighbor_radius_factor));
  u.ridge_threshold = used(p.ridge_threshold, r.ridge_threshold);
  u.valley_threshold = used(p.valley_threshold, r.valley_threshold);
  u.correlation_threshold = used(p.correlation_threshold, r.correlation_threshold);
  u.correlation_radius = used(p.correlation_radius, r.correlation_radius);
  u.ellipsoid_ratio = used(p.ellipsoid_ratio, r.ellipsoid_ratio);
  u.gap_cone_angle = used(p.gap_cone_angle, r.gap_cone_angle);
  u.maximum_gap_length = used(p.maximum_gap_length, r.maximum_gap_length);
  u.minimum_curve_length = used(p.minimum_curve_length, r.minimum_curve_length);
  u.join_t_junctions = r.join_t_junctions;
  u.join_t_junctions_default = !p.join_t_junctions.has_value();
  u.incremental = p.heuristic.value_or(Heuristic::ELLIPSOID) == Heuristic::INCREMENTAL;
  u.policy_default = !p.heuristic.has_value();
  return u;
}

template <class ConcurrencyTag, class Policy>
void detect(const Point_set& points, const Parameters& p, const Policy& policy,
            const std::function<bool(double)>& callback, Detection& d)
{
  d.candidates.assign(points.size(), fc::Feature_type::NONE);
  d.features.assign(points.size(), fc::Feature_type::NONE);
  d.curvatures.assign(points.size(), fc::Principal_curvatures<Kernel>());
  const auto np = named_parameters(p, policy, callback, fcp::candidate_map(CGAL::make_property_map(d.candidates)),
                                   fcp::feature_point_map(CGAL::make_property_map(d.features)),
                                   fcp::principal_curvatures_map(CGAL::make_property_map(d.curvatures)));
  d.network = fc::detect_feature_curves<ConcurrencyTag>(points, np);
  if (d.network.statistics.interrupted) return;
  d.used = used_parameters(p, d.network.statistics.parameters);
}

template <class ConcurrencyTag>
void detect(const Point_set& points, const Parameters& p, const std::function<bool(double)>& callback,
            Detection& d)
{
  if (p.heuristic.value_or(Heuristic::ELLIPSOID) == Heuristic::INCREMENTAL)
    detect<ConcurrencyTag>(points, p, fc::Growing_sphere_neighborhood(), callback, d);
  else
    detect<ConcurrencyTag>(points, p, fc::Oriented_ellipsoid_neighborhood(), callback, d);
}

/// The name of a segment's type in the JSON of `--parametric`: "line", "arc",
/// "circle" (a closed arc) or "bspline".
inline const char* parametric_type_name(const fc::Parametric_segment<Kernel>& segment)
{
  switch (segment.type) {
  case fc::Parametric_curve_type::LINE: return "line";
  case fc::Parametric_curve_type::CIRCULAR_ARC: return segment.is_closed() ? "circle" : "arc";
  default: return "bspline";
  }
}

// The parametric curves fitted to the detected ones (--parametric, --parametric-polylines).
struct Fitting
{
  bool ran = false;
  Parametric_network network;
  Used_value fitting_tolerance, corner_angle;
  double seconds = 0;
};

struct Parametric_counts
{
  std::size_t lines = 0, arcs = 0, circles = 0, bsplines = 0;
  explicit Parametric_counts(const Parametric_network& n)
  {
    for (const auto& segment : n.segments) {
      const std::string type = parametric_type_name(segment);
      lines += type == "line";
      arcs += type == "arc";
      circles += type == "circle";
      bsplines += type == "bspline";
    }
  }
};

// Fits the curves of `n`; the tolerance is in units of the spacing the library measured.
inline Fitting fit(const Network& n, const Fitting_parameters& p)
{
  Fitting f;
  f.ran = true;
  f.fitting_tolerance = used(p.fitting_tolerance, p.fitting_tolerance.value_or(Defaults::fitting_tolerance));
  f.corner_angle = used(p.corner_angle, p.corner_angle.value_or(Defaults::corner_angle));
  const Clock::time_point start = Clock::now();
  f.network = fc::fit_parametric_curves(
    n, n.statistics.parameters.average_spacing,
    fcp::combine(fcp::fitting_tolerance(p.fitting_tolerance), fcp::corner_angle(p.corner_angle)));
  f.seconds = seconds_since(start);
  return f;
}

struct Curve_counts
{
  std::size_t ridges = 0, valleys = 0, closed = 0, vertices = 0;
  explicit Curve_counts(const Network& n)
  {
    for (fc::Feature_type t : n.types) {
      ridges += t == fc::Feature_type::RIDGE;
      valleys += t == fc::Feature_type::VALLEY;
    }
    for (const auto& polyline : n.polylines) {
      closed += polyline.size() > 2 && polyline.front() == polyline.back();
      vertices += polyline.size();
    }
  }
};

} // namespace feature_curves_tool

#endif // FEATURE_CURVES_TOOL_DETECTION_H
