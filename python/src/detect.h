// detect(): detect_feature_curves() on numpy arrays (library::detect()),
// the callback relayed, the result as Python objects.
#ifndef FEATURE_CURVES_PYTHON_DETECT_H
#define FEATURE_CURVES_PYTHON_DETECT_H

#include <pybind11/pybind11.h>

namespace feature_curves_python {

namespace py = pybind11;

/// The C++ side of feature_curves.detect(): a dict for the Python layer
/// (network_to_dict(), plus "statistics", and "point_results" when asked
/// and not interrupted).
py::dict detect(const py::object& points, const py::object& normals, const py::object& policy,
                const py::object& callback, bool per_point, const py::dict& parameters);

} // namespace feature_curves_python

#endif // FEATURE_CURVES_PYTHON_DETECT_H
