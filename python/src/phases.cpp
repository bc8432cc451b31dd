// resolve_detection_parameters(), each phase as a function of its own that
// takes its result, as in C++, and chain_polylines() (the chainer on
// polylines alone).  The wrappers stay thin: read the arrays, call the
// library (library.h) with the GIL released, return arrays.
#include "arrays.h"
#include "library.h"
#include "parameters.h"
#include "phases.h"
#include "progress.h"

#include <cstring>
#include <utility>

namespace feature_curves_python {

namespace {

typedef library::Labels Labels;

// The per-point curvatures, from their arrays (a PrincipalCurvatures).
std::vector<Curvatures> curvatures_from_python(const py::object& c, std::size_t expected)
{
  const Rows k = double_rows(c.attr("curvatures"), "curvatures", 2);
  const Rows d_max = double_rows(c.attr("d_max"), "d_max");
  const Rows d_min = double_rows(c.attr("d_min"), "d_min");
  const Rows normals = double_rows(c.attr("normals"), "normals");
  const auto valid = py::array_t<bool, py::array::c_style | py::array::forcecast>::ensure(c.attr("valid"));
  const auto scale = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(c.attr("local_scale"));
  const std::size_t n = std::size_t(k.shape(0));
  if (!valid || valid.ndim() != 1 || std::size_t(valid.shape(0)) != n || std::size_t(d_max.shape(0)) != n ||
      std::size_t(d_min.shape(0)) != n || std::size_t(normals.shape(0)) != n || !scale || scale.ndim() != 1 ||
      std::size_t(scale.shape(0)) != n)
    throw py::value_error("the arrays of the curvatures must have one row per point each");
  if (expected != std::size_t(-1) && n != expected)
    throw py::value_error("the curvatures have " + std::to_string(n) + " rows for " + std::to_string(expected) +
                          " points");
  std::vector<Curvatures> out(n);
  for (std::size_t i = 0; i < n; ++i) {
    Curvatures& x = out[i];
    x.k_max = k.data()[2 * i];
    x.k_min = k.data()[2 * i + 1];
    const double *a = d_max.data() + 3 * i, *b = d_min.data() + 3 * i, *m = normals.data() + 3 * i;
    x.d_max = Vector_3(a[0], a[1], a[2]);
    x.d_min = Vector_3(b[0], b[1], b[2]);
    x.normal = Vector_3(m[0], m[1], m[2]);
    x.valid = valid.data()[i];
    x.local_scale = scale.data()[i];
  }
  return out;
}

py::dict curvatures_to_python(const std::vector<Curvatures>& curvatures)
{
  Point_outputs arrays(curvatures.size(), true);
  for (std::size_t i = 0; i < curvatures.size(); ++i) put(arrays.maps.curvatures, i, curvatures[i]);
  return arrays.curvature_arrays();
}

std::vector<fc::Feature_type> labels_from_python(const py::object& labels, const char* name, std::size_t expected)
{
  const auto a = py::array_t<std::uint8_t, py::array::c_style | py::array::forcecast>::ensure(labels);
  if (!a || a.ndim() != 1 || std::size_t(a.shape(0)) != expected)
    throw py::value_error(std::string(name) + " must be a one-dimensional array of one label per point (" +
                          std::to_string(expected) + ")");
  std::vector<fc::Feature_type> out(expected);
  for (std::size_t i = 0; i < expected; ++i) {
    if (a.data()[i] > std::uint8_t(fc::Feature_type::VALLEY))
      throw py::value_error(std::string(name) + " must hold FeatureType values (0, 1, 2)");
    out[i] = fc::Feature_type(a.data()[i]);
  }
  return out;
}

py::array_t<std::uint8_t> labels_to_python(const std::vector<fc::Feature_type>& labels)
{
  py::array_t<std::uint8_t> a(py::ssize_t(labels.size()));
  std::memcpy(a.mutable_data(), labels.data(), labels.size());
  return a;
}

py::dict resolve_detection_parameters(const py::object& points, const py::object& normals, const py::dict& kwargs)
{
  const Parameters p = read_parameters(kwargs, RESOLVE, "resolve_detection_parameters");
  const Point_arrays in(points, normals);
  fc::Detection_parameters resolved;
  {
    py::gil_scoped_release release;
    resolved = library::resolve_detection_parameters(in.input(), p);
  }
  return parameters_to_python(resolved);
}

py::dict compute_principal_curvatures(const py::object& points, const py::dict& parameters,
                                      const py::object& normals, const py::object& callback)
{
  const fc::Detection_parameters p = parameters_from_python(parameters);
  const Point_arrays in(points, normals);
  Progress_relay relay(callback);
  const std::vector<Curvatures> result = relay.run(
    [&](const library::Callback& cb) { return library::compute_principal_curvatures(in.input(), p, cb); });
  py::dict d = curvatures_to_python(result);
  d["interrupted"] = relay.stopped() && result.empty();
  return d;
}

py::array_t<std::uint8_t> select_feature_candidates(const py::object& curvatures, const py::dict& parameters)
{
  const fc::Detection_parameters p = parameters_from_python(parameters);
  const std::vector<Curvatures> c = curvatures_from_python(curvatures, std::size_t(-1));
  Labels labels;
  {
    py::gil_scoped_release release;
    labels = library::select_feature_candidates(c, p);
  }
  return labels_to_python(labels);
}

py::dict filter_feature_candidates(const py::object& points, const py::object& curvatures,
                                   const py::object& candidates, const py::dict& parameters,
                                   const py::object& policy_, const py::object& callback)
{
  const fc::Detection_parameters p = parameters_from_python(parameters);
  const Point_arrays in(points, py::none());
  const std::vector<Curvatures> c = curvatures_from_python(curvatures, in.size());
  const Labels labels = labels_from_python(candidates, "candidates", in.size());
  const Chosen_neighborhood policy = read_policy(policy_);
  Progress_relay relay(callback);
  const Labels features = relay.run([&](const library::Callback& cb) {
    return library::filter_feature_candidates(in.input(), c, labels, p, policy, cb);
  });
  py::dict d;
  d["features"] = labels_to_python(features);
  d["interrupted"] = relay.stopped() && features.empty();
  return d;
}

py::dict grow_feature_curves(const py::object& points, const py::object& curvatures, const py::object& features,
                             const py::dict& parameters)
{
  const fc::Detection_parameters p = parameters_from_python(parameters);
  const Point_arrays in(points, py::none());
  const std::vector<Curvatures> c = curvatures_from_python(curvatures, in.size());
  const Labels labels = labels_from_python(features, "features", in.size());
  Network network;
  {
    py::gil_scoped_release release;
    network = library::grow_feature_curves(in.input(), c, labels, p);
  }
  py::dict d = network_to_dict(network);
  py::dict statistics;
  statistics["grown_polylines"] = network.statistics.grown_polylines;
  statistics["parameters"] = parameters_to_python(network.statistics.parameters);
  d["statistics"] = statistics;
  return d;
}

// The counts of phase 4, and the parameters when they are known.
py::dict chaining_statistics(const fc::Detection_statistics& s, bool with_parameters)
{
  py::dict statistics;
  statistics["gaps_bridged"] = s.gaps_bridged;
  statistics["t_junctions"] = s.t_junctions;
  statistics["short_curves_removed"] = s.short_curves_removed;
  if (with_parameters) statistics["parameters"] = parameters_to_python(s.parameters);
  return statistics;
}

py::dict chain_feature_curves(const py::object& points, const py::object& candidates, const py::object& polylines,
                              const py::object& types, const py::dict& parameters)
{
  const fc::Detection_parameters p = parameters_from_python(parameters);
  const Point_arrays in(points, py::none());
  const Labels labels = labels_from_python(candidates, "candidates", in.size());
  Network network = network_from_python(polylines, types, py::none());
  {
    py::gil_scoped_release release;
    network = library::chain_feature_curves(in.input(), labels, std::move(network), p);
  }
  py::dict d = network_to_dict(network);
  d["statistics"] = chaining_statistics(network.statistics, true);
  return d;
}

py::dict chain_polylines(const py::object& polylines, const py::object& types, const py::dict& kwargs)
{
  const Parameters p = read_parameters(kwargs, CHAIN_POLYLINES, "chain_polylines");
  Network network = network_from_python(polylines, types, py::none());
  {
    py::gil_scoped_release release;
    library::chain_polylines(network, p);
  }
  py::dict d = network_to_dict(network);
  d["statistics"] = chaining_statistics(network.statistics, false);
  return d;
}

} // namespace

Chosen_neighborhood read_policy(const py::object& policy)
{
  if (py::isinstance<py::str>(policy)) {
    const std::string name = py::str(policy);
    if (name == "sphere") return Chosen_neighborhood(fc::Growing_sphere_neighborhood());
    if (name == "ellipsoid") return Chosen_neighborhood();
    throw py::value_error("policy must be 'ellipsoid' or 'sphere' (or a neighbourhood object), not '" + name + "'");
  }
  if (py::isinstance<fc::Growing_sphere_neighborhood>(policy))
    return Chosen_neighborhood(policy.cast<fc::Growing_sphere_neighborhood>());
  if (py::isinstance<fc::Oriented_ellipsoid_neighborhood>(policy)) return Chosen_neighborhood();
  throw py::type_error("policy must be 'ellipsoid', 'sphere', OrientedEllipsoidNeighborhood or "
                       "GrowingSphereNeighborhood, not " +
                       std::string(py::str(py::type::handle_of(policy).attr("__name__"))));
}

void bind_phases(py::module_& m)
{
  py::class_<fc::Oriented_ellipsoid_neighborhood>(m, "OrientedEllipsoidNeighborhood",
                                                  "The thesis' neighbourhood of the linearity test: a prolate "
                                                  "spheroid along the candidate's feature direction (policy "
                                                  "'ellipsoid').")
    .def(py::init<>())
    .def("__repr__", [](const fc::Oriented_ellipsoid_neighborhood&) { return "OrientedEllipsoidNeighborhood()"; });
  py::class_<fc::Growing_sphere_neighborhood>(m, "GrowingSphereNeighborhood",
                                              "The sphere of Pang & Pang (policy 'sphere'): its radius grows from "
                                              "initial_fraction * delta to delta in number_of_steps steps.")
    .def(py::init<double, unsigned>(), py::arg("initial_fraction") = 0.5, py::arg("number_of_steps") = 6)
    .def_property_readonly("initial_fraction", &fc::Growing_sphere_neighborhood::initial_fraction)
    .def_property_readonly("number_of_steps", &fc::Growing_sphere_neighborhood::number_of_steps)
    .def("__repr__", [](const fc::Growing_sphere_neighborhood& s) {
      return "GrowingSphereNeighborhood(initial_fraction=" + std::string(py::repr(py::float_(s.initial_fraction()))) +
             ", number_of_steps=" + std::to_string(s.number_of_steps()) + ")";
    });

  m.def("resolve_detection_parameters", &resolve_detection_parameters, py::arg("points"), py::arg("normals"),
        py::arg("parameters"));
  m.def("compute_principal_curvatures", &compute_principal_curvatures, py::arg("points"), py::arg("parameters"),
        py::arg("normals"), py::arg("callback"));
  m.def("select_feature_candidates", &select_feature_candidates, py::arg("curvatures"), py::arg("parameters"));
  m.def("filter_feature_candidates", &filter_feature_candidates, py::arg("points"), py::arg("curvatures"),
        py::arg("candidates"), py::arg("parameters"), py::arg("policy"), py::arg("callback"));
  m.def("grow_feature_curves", &grow_feature_curves, py::arg("points"), py::arg("curvatures"), py::arg("features"),
        py::arg("parameters"));
  m.def("chain_feature_curves", &chain_feature_curves, py::arg("points"), py::arg("candidates"),
        py::arg("polylines"), py::arg("types"), py::arg("parameters"));
  m.def("chain_polylines", &chain_polylines, py::arg("polylines"), py::arg("types"), py::arg("parameters"));
}

} // namespace feature_curves_python
