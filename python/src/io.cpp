// Readers and writers: the formats of the command-line tool, through the
// tool's own code (tools/feature_curves/: Input.h reads the points,
// Curve_files.h and Parametric_json.h write the curves, Atomic_output.h puts
// each file into place once complete, Colors.h gives the colours), and the
// package's polylines.
#include "arrays.h"
#include "phases.h"

#include "Atomic_output.h"
#include "Colors.h"
#include "Curve_files.h"
#include "Input.h"
#include "Parametric_json.h"

#include <CGAL/Feature_curves/IO/read_polylines.h>
#include <CGAL/Feature_curves/IO/write_polylines.h>

#include <pybind11/stl.h>

namespace feature_curves_python {

namespace {

namespace tool = feature_curves_tool;

py::tuple read_points(const std::string& path)
{
  tool::Point_set points;
  {
    py::gil_scoped_release release;
    points = tool::read_input(path);
  }
  const py::ssize_t n = py::ssize_t(points.size());
  py::array_t<double> xyz({n, py::ssize_t(3)});
  double* p = xyz.mutable_data();
  for (auto i : points) {
    const Point_3& q = points.point(i);
    *p++ = q.x();
    *p++ = q.y();
    *p++ = q.z();
  }
  if (!points.has_normal_map()) return py::make_tuple(xyz, py::none());
  py::array_t<double> normals({n, py::ssize_t(3)});
  double* v = normals.mutable_data();
  for (auto i : points) {
    const Vector_3& w = points.normal(i);
    *v++ = w.x();
    *v++ = w.y();
    *v++ = w.z();
  }
  return py::make_tuple(xyz, normals);
}

py::list read_polylines(const std::string& path)
{
  std::vector<Polyline> polylines;
  bool ok = false;
  {
    py::gil_scoped_release release;
    ok = fc::IO::read_polylines(path, polylines);
  }
  if (!ok) throw tool::Input_error("'" + path + "': cannot open or read");
  py::list out;
  for (const Polyline& p : polylines) out.append(to_array(p));
  return out;
}

// Writes through a temporary file renamed onto `path` once complete.
template <class Write>
void write_atomically(const std::string& path, Write&& write)
{
  py::gil_scoped_release release;
  tool::Atomic_output output(path);
  write(output.stream());
  output.commit(); // Output_error if writing failed
}

void write_curves(const std::string& path, const py::object& polylines, const py::object& types,
                  const std::string& format)
{
  const Network n = network_from_python(polylines, types, py::none());
  if (n.types.size() != n.polylines.size()) throw py::value_error("one type per polyline is needed");
  if (format == "polylines") {
    write_atomically(path, [&](std::ostream& os) {
      if (!fc::IO::write_polylines(os, n.polylines))
        throw tool::Output_error("cannot write '" + path + "': a coordinate is not finite");
    });
  } else if (format == "ply" || format == "ply_ascii") {
    write_atomically(path, [&](std::ostream& os) { tool::write_curves_ply(os, n.polylines, n.types, format == "ply"); });
  } else if (format == "obj") {
    write_atomically(path, [&](std::ostream& os) { tool::write_curves_obj(os, n.polylines, n.types); });
  } else if (format == "types") {
    write_atomically(path, [&](std::ostream& os) { tool::write_types(os, n.types); });
  } else {
    throw py::value_error("unknown format '" + format + "' (expected polylines, ply, ply_ascii, obj or types)");
  }
}

void write_parametric_json(const std::string& path, const Parametric_network& network)
{
  write_atomically(path, [&](std::ostream& os) { tool::write_parametric_json(os, network); });
}

py::dict colors()
{
  auto rgb = [](const tool::Rgb& c) { return py::make_tuple(c[0], c[1], c[2]); };
  py::dict d;
  d["ridge"] = rgb(tool::Colors::ridge);
  d["valley"] = rgb(tool::Colors::valley);
  d["none"] = rgb(tool::Colors::no_type);
  return d;
}

} // namespace

void bind_io(py::module_& m)
{
  py::register_exception<tool::Input_error>(m, "InputError", PyExc_ValueError);
  py::register_exception<tool::Output_error>(m, "OutputError", PyExc_OSError);
  m.def("read_points", &read_points, py::arg("path"));
  m.def("read_polylines", &read_polylines, py::arg("path"));
  m.def("write_curves", &write_curves, py::arg("path"), py::arg("polylines"), py::arg("types"), py::arg("format"));
  m.def("write_parametric_json", &write_parametric_json, py::arg("path"), py::arg("network"));
  m.def("input_extensions", &tool::input_extensions);
  m.attr("colors") = colors();
}

} // namespace feature_curves_python
