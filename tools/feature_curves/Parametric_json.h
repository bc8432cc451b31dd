// The parametric curves as JSON (`--parametric`); the schema is documented
// in doc/Feature_curves/tool.md, "Parametric curves".
#ifndef FEATURE_CURVES_TOOL_PARAMETRIC_JSON_H
#define FEATURE_CURVES_TOOL_PARAMETRIC_JSON_H

#include "Detection.h"
#include "Json_writer.h"
#include "Types.h"

#include <cstddef>
#include <ostream>

namespace feature_curves_tool {

/// The version of the schema that `write_parametric_json()` writes.
constexpr std::size_t parametric_json_version = 1;

/*!
  Writes the fitted segments as JSON (the schema is documented in
  doc/Feature_curves/tool.md, "Parametric curves"), every number with 17
  significant digits:

      {"version": 1, "average_spacing": s, "tolerance": t,
       "junctions": [{"id": 0, "point": [x, y, z], "degree": 3}, ...],
       "segments": [{"type": "line" | "arc" | "circle" | "bspline", "feature": "ridge" | "valley",
                     "polyline": i, "source": [x, y, z], "target": [x, y, z],
                     "source_junction": id | null, "target_junction": id | null, "fitting_error": e,
                     arc and circle: "center", "normal", "radius", "angle";
                     bspline: "degree": 3, "control_points": [[x, y, z], ...], "knots": [...]}, ...]}

  `polyline` is the index of the polyline the segment was fitted to, in the
  order of `-o`.  An end at a junction is the junction's point, identical.
*/
inline void write_parametric_json(std::ostream& os, const Parametric_network& network)
{
  Json_writer json(os, 17);
  json.begin_object()
    .value("version", parametric_json_version)
    .value("average_spacing", double(network.average_spacing))
    .value("tolerance", double(network.tolerance));
  json.begin_array("junctions");
  for (std::size_t j = 0; j < network.junctions.size(); ++j)
    json.begin_object(nullptr, true)
      .value("id", j)
      .triple("point", network.junctions[j])
      .value("degree", network.degree(j))
      .end_object();
  json.end_array();
  json.begin_array("segments");
  typedef fc::Parametric_segment<Kernel> Segment;
  for (const Segment& segment : network.segments) {
    json.begin_object()
      .value("type", parametric_type_name(segment))
      .value("feature", type_name(segment.feature_type))
      .value("polyline", segment.polyline)
      .triple("source", segment.source)
      .triple("target", segment.target);
    auto junction = [&](const char* key, std::size_t j) {
      if (j == Segment::no_junction) json.null(key);
      else json.value(key, j);
    };
    junction("source_junction", segment.source_junction);
    junction("target_junction", segment.target_junction);
    json.value("fitting_error", double(segment.fitting_error));
    if (segment.type == fc::Parametric_curve_type::CIRCULAR_ARC) {
      json.triple("center", segment.center)
        .triple("normal", segment.normal)
        .value("radius", double(segment.radius))
        .value("angle", double(segment.angle));
    } else if (segment.type == fc::Parametric_curve_type::CUBIC_BSPLINE) {
      json.value("degree", std::size_t(3)).begin_array("control_points");
      for (const Point_3& p : segment.control_points) json.triple(nullptr, p);
      json.end_array().begin_array("knots", true);
      for (double u : segment.knots) json.value(nullptr, u);
      json.end_array();
    }
    json.end_object();
  }
  json.end_array();
  json.end_object().finish();
}

} // namespace feature_curves_tool

#endif // FEATURE_CURVES_TOOL_PARAMETRIC_JSON_H
