// detect(): reading the input, and the result as Python objects (detect.h).
#include "detect.h"

#include <CGAL/Feature_curves/chain_feature_curves.h>
#include <CGAL/Feature_curves/compute_principal_curvatures.h>
#include <CGAL/Feature_curves/filter_feature_candidates.h>

namespace feature_curves_python {

Detect_input::Detect_input(const py::object& points_, const py::object& normals_, const py::object& callback_,
                           bool per_point_, const py::dict& kwargs)
  : points(point_array(points_, "points")), parameters(read_parameters(kwargs, DETECT, "detect")),
    callback(callback_), per_point(per_point_)
{
  if (!callback.is_none() && !PyCallable_Check(callback.ptr()))
    throw py::type_error("callback must be callable or None");
  if (!normals_.is_none()) {
    normals = double_rows(normals_, "normals");
    check_same_rows(points, *normals, "normals");
  }
}

namespace {

// The parameters as the run used them.  The values derived from omega are
// derived again here as the library does (its settings structures), until
// Detection_statistics reports them.
py::dict used_parameters(const Parameters& p, const fc::Detection_statistics& s, const std::string& policy)
{
  namespace internal = CGAL::Feature_curves::internal;
  const auto np = make_named_parameters(p, {});
  const internal::Fit_settings fit = internal::Fit_settings::from(np);
  const double omega = s.neighbor_radius;
  const auto correlation = internal::Correlation_settings::from(np, omega);
  const auto chaining = internal::Chaining_settings::from(np, omega);
  py::dict d;
  d["number_of_neighbors"] = s.number_of_neighbors;
  d["degree_fitting"] = fit.degree_fitting;
  d["degree_monge"] = fit.degree_monge;
  d["neighbor_radius"] = omega;
  d["neighbor_radius_factor"] = p.neighbor_radius_factor.value_or(Defaults::neighbor_radius_factor);
  d["ridge_threshold"] = s.ridge_threshold;
  d["valley_threshold"] = s.valley_threshold;
  d["policy"] = policy;
  d["correlation_threshold"] = correlation.threshold;
  d["correlation_radius"] = correlation.radius;
  d["ellipsoid_ratio"] = correlation.ratio;
  d["gap_cone_angle"] = p.gap_cone_angle.value_or(Defaults::gap_cone_angle_degrees);
  d["maximum_gap_length"] = chaining.maximum_gap;
  d["join_t_junctions"] = chaining.join_t_junctions;
  d["minimum_curve_length"] = chaining.minimum_length;
  return d;
}

py::dict statistics_to_dict(const fc::Detection_statistics& s)
{
  py::dict d;
  d["input_points"] = s.input_points;
  d["distinct_points"] = s.distinct_points;
  d["candidates"] = s.candidates;
  d["feature_points"] = s.feature_points;
  d["grown_polylines"] = s.grown_polylines;
  d["gaps_bridged"] = s.gaps_bridged;
  d["t_junctions"] = s.t_junctions;
  d["short_curves_removed"] = s.short_curves_removed;
  d["average_spacing"] = s.average_spacing;
  d["noise"] = s.noise;
  py::dict seconds;
  const char* phases[] = {"curvatures", "linearity", "growing", "chaining"};
  for (int i = 0; i < 4; ++i) seconds[phases[i]] = s.phase_seconds[i];
  d["phase_seconds"] = seconds;
  d["interrupted"] = s.interrupted;
  return d;
}

} // namespace

py::dict detect_result(const Network& network, const Detect_input& input, const Point_outputs& outputs)
{
  py::dict out = network_to_dict(network);
  py::dict statistics = statistics_to_dict(network.statistics);
  if (!network.statistics.interrupted) {
    statistics["parameters"] = used_parameters(input.parameters, network.statistics, input.policy_name);
    outputs.store(out);
  }
  out["statistics"] = statistics;
  return out;
}

} // namespace feature_curves_python
