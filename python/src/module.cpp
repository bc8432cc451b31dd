// The extension module feature_curves._core.  The Python package
// (python/feature_curves/__init__.py) builds the public API on it: the
// signatures and docstrings from parameter_table(), the result classes.
#include "detect.h"
#include "parameters.h"
#include "phases.h"

#include <CGAL/version.h>

#include <pybind11/pybind11.h>

#ifndef FEATURE_CURVES_VERSION
#define FEATURE_CURVES_VERSION "unknown"
#endif

namespace py = pybind11;

PYBIND11_MODULE(_core, m)
{
  namespace fcpy = feature_curves_python;
  m.doc() = "The C++ core of feature_curves: CGAL::Feature_curves on numpy arrays.";
  m.attr("__version__") = FEATURE_CURVES_VERSION;
  m.attr("cgal_version") = CGAL_VERSION_STR;
  py::dict types;
  types["NONE"] = int(CGAL::Feature_curves::Feature_type::NONE);
  types["RIDGE"] = int(CGAL::Feature_curves::Feature_type::RIDGE);
  types["VALLEY"] = int(CGAL::Feature_curves::Feature_type::VALLEY);
  m.attr("feature_type_values") = types;
  py::dict parametric;
  parametric["LINE"] = int(CGAL::Feature_curves::Parametric_curve_type::LINE);
  parametric["CIRCULAR_ARC"] = int(CGAL::Feature_curves::Parametric_curve_type::CIRCULAR_ARC);
  parametric["CUBIC_BSPLINE"] = int(CGAL::Feature_curves::Parametric_curve_type::CUBIC_BSPLINE);
  m.attr("parametric_type_values") = parametric;

  m.def("parameter_table", &fcpy::parameter_table_for_python,
        "The keywords: (name, type, functions taking it, default, meaning) for each.");
  m.def("detection_parameter_fields", &fcpy::detection_parameter_fields_for_python,
        "The fields of Detection_parameters: (name, type, default, meaning) for each, in the order of the C++ "
        "struct.");
  fcpy::bind_phases(m);
  fcpy::bind_parametric(m);
  fcpy::bind_io(m);
  m.def("detect", &fcpy::detect, py::arg("points"), py::arg("normals"), py::arg("policy"), py::arg("callback"),
        py::arg("per_point"), py::arg("parameters"));
}
