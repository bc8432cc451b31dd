// detect(): reading the input, and the result as Python objects (detect.h).
#include "detect.h"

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
    statistics["parameters"] = parameters_to_python(network.statistics.parameters);
    outputs.store(out);
  }
  out["statistics"] = statistics;
  return out;
}

} // namespace feature_curves_python
