// The phase functions, the neighbourhood policies and the parametric curves.
#ifndef FEATURE_CURVES_PYTHON_PHASES_H
#define FEATURE_CURVES_PYTHON_PHASES_H

#include "arrays.h"

#include <CGAL/Feature_curves/Growing_sphere_neighborhood.h>
#include <CGAL/Feature_curves/fit_parametric_curves.h>

#include <pybind11/pybind11.h>

#include <optional>
#include <string>

namespace feature_curves_python {

typedef fc::Parametric_curve_network<Kernel> Parametric_network;

/// The policy of phase 2: 'ellipsoid', 'sphere', or one of the bound classes.
struct Policy_choice
{
  std::optional<fc::Growing_sphere_neighborhood> sphere; // empty: the ellipsoid
};

/// TypeError or ValueError for anything else.
Policy_choice read_policy(const py::object& policy);

void bind_phases(py::module_& m);
void bind_parametric(py::module_& m);
void bind_io(py::module_& m);

} // namespace feature_curves_python

#endif // FEATURE_CURVES_PYTHON_PHASES_H
