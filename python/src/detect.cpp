// detect(): reading the input, the run, and the result as Python objects (detect.h).
#include "detect.h"

#include "arrays.h"
#include "library.h"
#include "parameters.h"
#include "phases.h"
#include "progress.h"

namespace feature_curves_python {

namespace {

// The statistics of a run ("parameters" only when it was not interrupted).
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
  if (!s.interrupted) d["parameters"] = parameters_to_python(s.parameters);
  return d;
}

} // namespace

py::dict detect(const py::object& points, const py::object& normals, const py::object& policy_,
                const py::object& callback, bool per_point, const py::dict& kwargs)
{
  const Point_arrays input(points, normals);
  const Parameters parameters = read_parameters(kwargs, DETECT, "detect");
  const Chosen_neighborhood policy = read_policy(policy_);
  if (!callback.is_none() && !PyCallable_Check(callback.ptr()))
    throw py::type_error("callback must be callable or None");
  const Point_outputs outputs(input.size(), per_point);
  Progress_relay relay(callback);
  const Network network = relay.run([&](const library::Callback& cb) {
    return library::detect(input.input(), parameters, policy, cb, outputs.maps);
  });
  py::dict out = network_to_dict(network);
  if (!network.statistics.interrupted) outputs.store(out);
  out["statistics"] = statistics_to_dict(network.statistics);
  return out;
}

} // namespace feature_curves_python
