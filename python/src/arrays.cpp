// numpy arrays in and out (arrays.h).
#include "arrays.h"

#include <algorithm>
#include <cstring>
#include <sstream>

namespace feature_curves_python {

namespace {

std::string shape_text(const py::array& a)
{
  std::ostringstream s;
  s << '(';
  for (py::ssize_t d = 0; d < a.ndim(); ++d) s << (d ? ", " : "") << a.shape(d);
  s << (a.ndim() == 1 ? ",)" : ")");
  return s.str();
}

// Any array-like as an ndarray, without a copy when it already is one.
py::array as_ndarray(const py::object& values, const char* name, py::ssize_t columns = 3)
{
  static const py::handle numpy = py::module_::import("numpy").release();
  const std::string wanted = "(N, " + std::to_string(columns) + ") array";
  if (values.is_none()) throw py::type_error(std::string(name) + " must be an " + wanted + ", not None");
  py::array a = py::reinterpret_steal<py::array>(numpy.attr("asarray")(values).release());
  const char kind = a.dtype().kind();
  if (kind != 'f' && kind != 'i' && kind != 'u')
    throw py::type_error(std::string(name) + " must be an array of real numbers, not of dtype " +
                         std::string(py::str(a.dtype())));
  if (a.ndim() != 2 || a.shape(1) != columns)
    throw py::value_error(std::string(name) + " must be an " + wanted + ", not of shape " + shape_text(a));
  return a;
}

} // namespace

py::array point_array(const py::object& points, const char* name)
{
  py::array a = as_ndarray(points, name);
  const bool contiguous = (a.flags() & py::array::c_style) != 0;
  if (contiguous && (py::isinstance<py::array_t<double>>(a) || py::isinstance<py::array_t<float>>(a))) return a;
  return py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(a);
}

Rows double_rows(const py::object& values, const char* name, py::ssize_t columns)
{
  return py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(as_ndarray(values, name, columns));
}

Point_arrays::Point_arrays(const py::object& points_, const py::object& normals_)
  : points(point_array(points_, "points"))
{
  if (normals_.is_none()) return;
  normals = double_rows(normals_, "normals");
  if (normals->shape(0) != points.shape(0))
    throw py::value_error("normals must have one row per point: " + std::to_string(normals->shape(0)) +
                          " rows for " + std::to_string(points.shape(0)) + " points");
}

Point_input Point_arrays::input() const
{
  Point_input in;
  if (py::isinstance<py::array_t<float>>(points)) in.points.floats = static_cast<const float*>(points.data());
  else in.points.doubles = static_cast<const double*>(points.data());
  in.size = size();
  if (normals) in.normals = normals->data();
  return in;
}

py::array_t<double> to_array(const std::vector<Point_3>& points)
{
  py::array_t<double> a({py::ssize_t(points.size()), py::ssize_t(3)});
  double* out = a.mutable_data();
  for (const Point_3& p : points) {
    *out++ = p.x();
    *out++ = p.y();
    *out++ = p.z();
  }
  return a;
}

py::dict network_to_dict(const Network& network)
{
  py::dict d;
  py::list polylines;
  for (const Polyline& p : network.polylines) polylines.append(to_array(p));
  py::array_t<std::uint8_t> types(py::ssize_t(network.types.size()));
  std::transform(network.types.begin(), network.types.end(), types.mutable_data(),
                 [](fc::Feature_type t) { return std::uint8_t(t); });
  d["polylines"] = polylines;
  d["types"] = types;
  d["junctions"] = to_array(network.junctions);
  return d;
}

Network network_from_python(const py::object& polylines, const py::object& types, const py::object& junctions)
{
  Network network;
  for (const py::handle& p : polylines) {
    const auto a = double_rows(py::reinterpret_borrow<py::object>(p), "a polyline");
    const double* v = a.data();
    Polyline line;
    line.reserve(std::size_t(a.shape(0)));
    for (py::ssize_t i = 0; i < a.shape(0); ++i, v += 3) line.emplace_back(v[0], v[1], v[2]);
    network.polylines.push_back(std::move(line));
  }
  const auto t = py::array_t<std::uint8_t, py::array::c_style | py::array::forcecast>::ensure(types);
  if (!t || t.ndim() != 1)
    throw py::value_error("types must be a one-dimensional array of FeatureType values");
  for (py::ssize_t i = 0; i < t.shape(0); ++i) {
    const std::uint8_t value = t.data()[i];
    if (value > std::uint8_t(fc::Feature_type::VALLEY))
      throw py::value_error("types must hold FeatureType values (0, 1, 2), not " + std::to_string(value));
    network.types.push_back(fc::Feature_type(value));
  }
  if (!junctions.is_none()) {
    const auto j = double_rows(junctions, "junctions");
    for (py::ssize_t i = 0; i < j.shape(0); ++i) network.junctions.emplace_back(j.at(i, 0), j.at(i, 1), j.at(i, 2));
  }
  return network;
}

Point_outputs::Point_outputs(std::size_t n, bool wanted)
{
  if (!wanted) return;
  const py::ssize_t rows = py::ssize_t(n);
  curvatures = py::array_t<double>({rows, py::ssize_t(2)});
  d_max = py::array_t<double>({rows, py::ssize_t(3)});
  d_min = py::array_t<double>({rows, py::ssize_t(3)});
  normals = py::array_t<double>({rows, py::ssize_t(3)});
  valid = py::array_t<bool>(rows);
  local_scale = py::array_t<double>(rows);
  candidates = py::array_t<std::uint8_t>(rows);
  features = py::array_t<std::uint8_t>(rows);
  for (py::array* a : std::initializer_list<py::array*>{&curvatures, &d_max, &d_min, &normals, &valid,
                                                        &local_scale, &candidates, &features})
    std::memset(a->mutable_data(), 0, std::size_t(a->nbytes()));
  maps.curvatures = {curvatures.mutable_data(), d_max.mutable_data(), d_min.mutable_data(), normals.mutable_data(),
                     valid.mutable_data(), local_scale.mutable_data()};
  maps.candidates.labels = candidates.mutable_data();
  maps.features.labels = features.mutable_data();
}

py::dict Point_outputs::curvature_arrays() const
{
  py::dict p;
  p["curvatures"] = curvatures;
  p["d_max"] = d_max;
  p["d_min"] = d_min;
  p["normals"] = normals;
  p["valid"] = valid;
  p["local_scale"] = local_scale;
  return p;
}

void Point_outputs::store(py::dict& out) const
{
  if (maps.curvatures.curvatures == nullptr) return;
  py::dict p = curvature_arrays();
  p["candidates"] = candidates;
  p["features"] = features;
  out["point_results"] = p;
}

} // namespace feature_curves_python
