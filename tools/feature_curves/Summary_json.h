// The summary of a run as JSON (`--json`): the version, the input, every
// parameter as the run used it and whether it was the default, the scale, the
// counts of each phase and of the fit, the curve graph, the times, the outputs.
#ifndef FEATURE_CURVES_TOOL_SUMMARY_JSON_H
#define FEATURE_CURVES_TOOL_SUMMARY_JSON_H

#include "Detection.h"
#include "Json_writer.h"
#include "Options.h"
#include "Types.h"

#include <CGAL/Feature_curves/Feature_curve_graph.h>
#include <CGAL/version.h>

#include <ostream>
#include <string>

namespace feature_curves_tool {

namespace summary_detail {

inline void write_input(Json_writer& json, const Options& options, const Point_set& points,
                        const fc::Detection_statistics& s)
{
  json.begin_object("input").value("file", options.input).value("format", extension_of(options.input).substr(1));
  if (!options.config_file.empty()) json.value("config_file", options.config_file);
  json.value("points", s.input_points).value("distinct_points", s.distinct_points)
    .value("normals", points.has_normal_map());
  json.begin_array("properties", true);
  for (const std::string& name : points.properties())
    if (name != "index" && name != "point" && name != "normal") json.value(nullptr, name);
  json.end_array().end_object();
}

inline void write_parameters(Json_writer& json, const Used_parameters& u, const Fitting& fitting)
{
  json.begin_object("parameters");
  auto parameter = [&](const char* name, const Used_value& v) {
    json.begin_object(name, true).value("value", v.value).value("default", v.is_default).end_object();
  };
  parameter("number_of_neighbors", u.number_of_neighbors);
  parameter("degree_fitting", u.degree_fitting);
  parameter("degree_monge", u.degree_monge);
  parameter("neighbor_radius", u.neighbor_radius);
  parameter("neighbor_radius_factor", u.neighbor_radius_factor);
  parameter("ridge_threshold", u.ridge_threshold);
  parameter("valley_threshold", u.valley_threshold);
  json.begin_object("neighborhood_policy", true)
    .value("value", u.incremental ? "Growing_sphere_neighborhood" : "Oriented_ellipsoid_neighborhood")
    .value("default", u.policy_default)
    .end_object();
  parameter("correlation_threshold", u.correlation_threshold);
  parameter("correlation_radius", u.correlation_radius);
  parameter("ellipsoid_ratio", u.ellipsoid_ratio);
  parameter("gap_cone_angle", u.gap_cone_angle);
  parameter("maximum_gap_length", u.maximum_gap_length);
  json.begin_object("join_t_junctions", true)
    .value("value", u.join_t_junctions)
    .value("default", u.join_t_junctions_default)
    .end_object();
  parameter("minimum_curve_length", u.minimum_curve_length);
  if (fitting.ran) { // the parameters of fit_parametric_curves, when it ran
    parameter("fitting_tolerance", fitting.fitting_tolerance);
    parameter("corner_angle", fitting.corner_angle);
  }
  json.end_object();
}

inline void write_counts(Json_writer& json, const Network& n, const Fitting& fitting)
{
  const fc::Detection_statistics& s = n.statistics;
  const Curve_counts counts(n);
  json.begin_object("counts")
    .value("candidates", s.candidates)
    .value("feature_points", s.feature_points)
    .value("grown_polylines", s.grown_polylines)
    .value("gaps_bridged", s.gaps_bridged)
    .value("t_junctions", s.t_junctions)
    .value("short_curves_removed", s.short_curves_removed)
    .value("curves", n.polylines.size())
    .value("ridges", counts.ridges)
    .value("valleys", counts.valleys)
    .value("closed_curves", counts.closed)
    .value("curve_vertices", counts.vertices)
    .value("junctions", n.junctions.size());
  if (fitting.ran) {
    const Parametric_counts c(fitting.network);
    json.value("parametric_segments", fitting.network.size())
      .value("parametric_lines", c.lines)
      .value("parametric_arcs", c.arcs)
      .value("parametric_circles", c.circles)
      .value("parametric_bsplines", c.bsplines)
      .value("parametric_junctions", fitting.network.junctions.size());
  }
  json.end_object();
}

inline const char* junction_kind_name(fc::Junction_kind kind)
{
  switch (kind) {
  case fc::Junction_kind::CORNER: return "corner";
  case fc::Junction_kind::T_JUNCTION: return "t_junction";
  case fc::Junction_kind::CLOSING_POINT: return "closing_point";
  }
  return "unknown";
}

inline const char* incidence_name(fc::Junction_incidence_kind kind)
{
  switch (kind) {
  case fc::Junction_incidence_kind::FRONT: return "front";
  case fc::Junction_incidence_kind::BACK: return "back";
  case fc::Junction_incidence_kind::THROUGH: return "through";
  }
  return "unknown";
}

// The graph of make_feature_curve_graph(): junctions and curves by index, in
// the order of `counts`, `-o` and `--types`.
inline void write_graph(Json_writer& json, const Network& n)
{
  const fc::Feature_curve_graph graph = fc::make_feature_curve_graph(n);
  json.begin_object("graph").begin_array("junctions");
  for (std::size_t j = 0; j < graph.junctions.size(); ++j) {
    const fc::Feature_curve_graph::Junction& junction = graph.junctions[j];
    json.begin_object(nullptr, true).value("id", j).triple("point", n.junctions[j])
      .value("degree", junction.degree).value("kind", junction_kind_name(junction.kind)).begin_array("curves");
    for (const fc::Junction_incidence& i : junction.curves)
      json.begin_object().value("curve", i.curve).value("end", incidence_name(i.kind)).value("vertex", i.vertex)
        .end_object();
    json.end_array().end_object();
  }
  json.end_array().begin_array("curves");
  for (std::size_t c = 0; c < graph.curve_ends.size(); ++c) {
    json.begin_object(nullptr, true).value("id", c).value("type", type_name(n.types[c])).begin_array("ends");
    for (const fc::Feature_curve_graph::Junction_id& end : graph.curve_ends[c])
      end ? json.value(nullptr, *end) : json.null(nullptr);
    json.end_array().end_object();
  }
  json.end_array().end_object();
}

inline void write_seconds(Json_writer& json, const fc::Detection_statistics& s, const Fitting& fitting,
                          double reading_seconds)
{
  const double detection = s.phase_seconds[0] + s.phase_seconds[1] + s.phase_seconds[2] + s.phase_seconds[3];
  json.begin_object("seconds")
    .value("reading", reading_seconds)
    .value("phase_1", s.phase_seconds[0])
    .value("phase_2", s.phase_seconds[1])
    .value("phase_3", s.phase_seconds[2])
    .value("phase_4", s.phase_seconds[3])
    .value("detection", detection);
  if (fitting.ran) json.value("fitting", fitting.seconds);
  json.end_object();
}

} // namespace summary_detail

/// Writes the summary of the run of `options` on `points`.
inline void write_summary_json(std::ostream& os, const Options& options, const Point_set& points, const Detection& d,
                               const Fitting& fitting, double reading_seconds)
{
  using namespace summary_detail;
  const fc::Detection_statistics& s = d.network.statistics;
  Json_writer json(os);
  json.begin_object();
  json.value("tool", "feature_curves").value("version", FEATURE_CURVES_VERSION).value("cgal_version", CGAL_VERSION_STR);
  write_input(json, options, points, s);
  write_parameters(json, d.used, fitting);
  json.begin_object("scale").value("average_spacing", s.parameters.average_spacing).value("noise", s.parameters.noise)
    .value("neighbor_radius", s.parameters.neighbor_radius).end_object();
  write_counts(json, d.network, fitting);
  write_graph(json, d.network);
  write_seconds(json, s, fitting, reading_seconds);
  json.value("concurrency", options.sequential ? "sequential" : "parallel_if_available");
  json.begin_array("outputs");
  for (const auto& file : options.output_files())
    json.begin_object(nullptr, true).value("option", file.first).value("file", file.second).end_object();
  json.end_array();
  json.end_object().finish();
}

} // namespace feature_curves_tool

#endif // FEATURE_CURVES_TOOL_SUMMARY_JSON_H
