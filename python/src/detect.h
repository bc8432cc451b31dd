// detect(): detect_feature_curves() on numpy arrays.  The template is
// instantiated once per neighbourhood policy, each in its own translation
// unit (detect_ellipsoid.cpp, detect_sphere.cpp), so that the two compile in
// parallel.
#ifndef FEATURE_CURVES_PYTHON_DETECT_H
#define FEATURE_CURVES_PYTHON_DETECT_H

#include "arrays.h"
#include "parameters.h"
#include "progress.h"

#include <CGAL/Feature_curves/Growing_sphere_neighborhood.h>
#include <CGAL/Feature_curves/Oriented_ellipsoid_neighborhood.h>

#include <pybind11/pybind11.h>

namespace feature_curves_python {

/// What detect() was given, read and checked.
struct Detect_input
{
  py::array points;                                   // float64 or float32, C-contiguous
  std::optional<py::array_t<double, py::array::c_style>> normals;
  Parameters parameters;
  py::object callback;
  bool per_point = false;

  Detect_input(const py::object& points, const py::object& normals, const py::object& callback, bool per_point,
               const py::dict& kwargs);
};

/// The result of detect() as a dict for the Python layer (network_to_dict(),
/// plus "statistics", and "point_results" when asked and not interrupted).
py::dict detect_result(const Network& network, const Detect_input& input, const Point_outputs& outputs);

py::dict detect_ellipsoid(Detect_input& input, const fc::Oriented_ellipsoid_neighborhood& policy);
py::dict detect_sphere(Detect_input& input, const fc::Growing_sphere_neighborhood& policy);

} // namespace feature_curves_python

#endif // FEATURE_CURVES_PYTHON_DETECT_H
