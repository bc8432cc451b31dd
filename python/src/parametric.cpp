// fit_parametric(): fit_parametric_curves() on the curves, and its result,
// the segments' parameters as arrays, one row per segment, read from the C++
// network that the object keeps.  (The fitter shares nothing with the
// detection: it is instantiated here, beside library.cpp.)
#include "arrays.h"
#include "parameters.h"
#include "phases.h"

#include <CGAL/Feature_curves/fit_parametric_curves.h>

#include <pybind11/stl.h>

namespace feature_curves_python {

namespace {

typedef fc::Parametric_segment<Kernel> Segment;

// One value per segment, as a one-dimensional array of T.
template <class T, class F>
py::array_t<T> per_segment(const Parametric_network& n, F&& value)
{
  py::array_t<T> a(py::ssize_t(n.segments.size()));
  T* out = a.mutable_data();
  for (const Segment& s : n.segments) *out++ = T(value(s));
  return a;
}

// One point or vector per segment, as an (s, 3) array.
template <class F>
py::array_t<double> rows_per_segment(const Parametric_network& n, F&& value)
{
  py::array_t<double> a({py::ssize_t(n.segments.size()), py::ssize_t(3)});
  double* out = a.mutable_data();
  for (const Segment& s : n.segments) {
    const auto v = value(s);
    *out++ = CGAL::to_double(v.x());
    *out++ = CGAL::to_double(v.y());
    *out++ = CGAL::to_double(v.z());
  }
  return a;
}

long long junction_index(std::size_t j) { return j == Segment::no_junction ? -1 : (long long)(j); }

Parametric_network fit_parametric(const py::object& polylines, const py::object& types, const py::object& junctions,
                                  double average_spacing, const py::dict& kwargs)
{
  const Parameters p = read_parameters(kwargs, FIT, "fit_parametric");
  // With its junctions: the fit's first junctions are those of its graph, with the same ids.
  const Network network = network_from_python(polylines, types, junctions);
  py::gil_scoped_release release;
  return fc::fit_parametric_curves(network, average_spacing, make_named_parameters(p, {}));
}

} // namespace

void bind_parametric(py::module_& m)
{
  m.def("fit_parametric", &fit_parametric, py::arg("polylines"), py::arg("types"), py::arg("junctions"),
        py::arg("average_spacing"), py::arg("parameters"));
  py::class_<Parametric_network>(m, "ParametricNetwork", "The C++ result of fit_parametric_curves().")
    .def("__len__", &Parametric_network::size)
    .def_property_readonly("types", [](const Parametric_network& n) {
      return per_segment<std::uint8_t>(n, [](const Segment& s) { return s.type; });
    })
    .def_property_readonly("feature_types", [](const Parametric_network& n) {
      return per_segment<std::uint8_t>(n, [](const Segment& s) { return s.feature_type; });
    })
    .def_property_readonly("polyline", [](const Parametric_network& n) {
      return per_segment<long long>(n, [](const Segment& s) { return s.polyline; });
    })
    .def_property_readonly("source", [](const Parametric_network& n) {
      return rows_per_segment(n, [](const Segment& s) { return s.source; });
    })
    .def_property_readonly("target", [](const Parametric_network& n) {
      return rows_per_segment(n, [](const Segment& s) { return s.target; });
    })
    .def_property_readonly("source_junction", [](const Parametric_network& n) {
      return per_segment<long long>(n, [](const Segment& s) { return junction_index(s.source_junction); });
    })
    .def_property_readonly("target_junction", [](const Parametric_network& n) {
      return per_segment<long long>(n, [](const Segment& s) { return junction_index(s.target_junction); });
    })
    .def_property_readonly("center", [](const Parametric_network& n) {
      return rows_per_segment(n, [](const Segment& s) { return s.center; });
    })
    .def_property_readonly("normal", [](const Parametric_network& n) {
      return rows_per_segment(n, [](const Segment& s) { return s.normal; });
    })
    .def_property_readonly("radius", [](const Parametric_network& n) {
      return per_segment<double>(n, [](const Segment& s) { return s.radius; });
    })
    .def_property_readonly("angle", [](const Parametric_network& n) {
      return per_segment<double>(n, [](const Segment& s) { return s.angle; });
    })
    .def_property_readonly("fitting_error", [](const Parametric_network& n) {
      return per_segment<double>(n, [](const Segment& s) { return s.fitting_error; });
    })
    .def_property_readonly("number_of_vertices", [](const Parametric_network& n) {
      return per_segment<long long>(n, [](const Segment& s) { return s.number_of_vertices; });
    })
    .def_property_readonly("number_of_outliers", [](const Parametric_network& n) {
      return per_segment<long long>(n, [](const Segment& s) { return s.number_of_outliers; });
    })
    .def_property_readonly("control_points", [](const Parametric_network& n) {
      py::list l;
      for (const Segment& s : n.segments) l.append(to_array(s.control_points));
      return l;
    })
    .def_property_readonly("knots", [](const Parametric_network& n) {
      py::list l;
      for (const Segment& s : n.segments) l.append(py::array_t<double>(py::ssize_t(s.knots.size()), s.knots.data()));
      return l;
    })
    .def_property_readonly("junctions", [](const Parametric_network& n) { return to_array(n.junctions); })
    .def_property_readonly("average_spacing", [](const Parametric_network& n) { return n.average_spacing; })
    .def_property_readonly("tolerance", [](const Parametric_network& n) { return n.tolerance; })
    .def("point", [](const Parametric_network& n, std::size_t i, double t) {
      if (i >= n.segments.size()) throw py::index_error("no segment " + std::to_string(i));
      const Point_3 p = n.segments[i].point(t);
      return py::make_tuple(p.x(), p.y(), p.z());
    }, py::arg("segment"), py::arg("t"))
    .def("length", [](const Parametric_network& n, std::size_t i) {
      if (i >= n.segments.size()) throw py::index_error("no segment " + std::to_string(i));
      return n.segments[i].length();
    }, py::arg("segment"))
    .def("sample", [](const Parametric_network& n, double spacing) { return network_to_dict(n.sample(spacing)); },
         py::arg("spacing"));
}

} // namespace feature_curves_python
