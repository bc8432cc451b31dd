// curve_graph(): make_feature_curve_graph() on the curves and junctions of a
// Network, as arrays where every junction or curve has one value (degrees,
// kinds, the end junctions) and a list where their number varies (the curves
// meeting each junction).
#include "arrays.h"
#include "phases.h"

#include <CGAL/Feature_curves/Feature_curve_graph.h>

#include <cstdint>

namespace feature_curves_python {

namespace {

typedef fc::Feature_curve_graph Graph;

py::dict curve_graph(const py::object& polylines, const py::object& types, const py::object& junctions)
{
  const Network network = network_from_python(polylines, types, junctions);
  Graph graph;
  {
    py::gil_scoped_release release;
    graph = fc::make_feature_curve_graph(network); // Invalid_input_error: ValueError with its message
  }
  const py::ssize_t j = py::ssize_t(graph.junctions.size());
  py::array_t<long long> degrees(j);
  py::array_t<std::uint8_t> kinds(j);
  py::list curves;
  for (py::ssize_t k = 0; k < j; ++k) {
    const Graph::Junction& junction = graph.junctions[std::size_t(k)];
    degrees.mutable_data()[k] = (long long)(junction.degree);
    kinds.mutable_data()[k] = std::uint8_t(junction.kind);
    // One row per curve there: the curve, its vertex at the junction, the incidence kind.
    py::array_t<long long> rows({py::ssize_t(junction.curves.size()), py::ssize_t(3)});
    long long* out = rows.mutable_data();
    for (const fc::Junction_incidence& i : junction.curves) {
      *out++ = (long long)(i.curve);
      *out++ = (long long)(i.vertex);
      *out++ = (long long)(i.kind);
    }
    curves.append(rows);
  }
  py::array_t<long long> curve_ends({py::ssize_t(graph.curve_ends.size()), py::ssize_t(2)});
  long long* out = curve_ends.mutable_data();
  for (const auto& ends : graph.curve_ends)
    for (const Graph::Junction_id& end : ends) *out++ = end ? (long long)(*end) : -1;
  py::dict d;
  d["degrees"] = degrees;
  d["kinds"] = kinds;
  d["curves"] = curves;
  d["curve_ends"] = curve_ends;
  return d;
}

} // namespace

void bind_graph(py::module_& m)
{
  py::dict kinds;
  kinds["CORNER"] = int(fc::Junction_kind::CORNER);
  kinds["T_JUNCTION"] = int(fc::Junction_kind::T_JUNCTION);
  kinds["CLOSING_POINT"] = int(fc::Junction_kind::CLOSING_POINT);
  m.attr("junction_kind_values") = kinds;
  py::dict incidences;
  incidences["FRONT"] = int(fc::Junction_incidence_kind::FRONT);
  incidences["BACK"] = int(fc::Junction_incidence_kind::BACK);
  incidences["THROUGH"] = int(fc::Junction_incidence_kind::THROUGH);
  m.attr("incidence_kind_values") = incidences;
  m.def("curve_graph", &curve_graph, py::arg("polylines"), py::arg("types"), py::arg("junctions"));
}

} // namespace feature_curves_python
