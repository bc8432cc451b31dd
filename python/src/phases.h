// The bindings of the module besides detect(): resolve_detection_parameters()
// and the phases (phases.cpp), fit_parametric() and its result
// (parametric.cpp), the readers and writers (io.cpp).
#ifndef FEATURE_CURVES_PYTHON_PHASES_H
#define FEATURE_CURVES_PYTHON_PHASES_H

#include "library.h"

#include <CGAL/Feature_curves/Parametric_curve_network.h>

#include <pybind11/pybind11.h>

namespace feature_curves_python {

namespace py = pybind11;

typedef fc::Parametric_curve_network<Kernel> Parametric_network;

/// The policy of phase 2: 'ellipsoid', 'sphere', or one of the bound
/// classes; TypeError or ValueError for anything else.
Chosen_neighborhood read_policy(const py::object& policy);

void bind_phases(py::module_& m);
void bind_parametric(py::module_& m);
void bind_io(py::module_& m);

} // namespace feature_curves_python

#endif // FEATURE_CURVES_PYTHON_PHASES_H
