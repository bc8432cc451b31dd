// The tables of parameter_table.h seen from Python: the keywords read, and
// Detection_parameters to and from the fields of DetectionParameters.
#ifndef FEATURE_CURVES_PYTHON_PARAMETERS_H
#define FEATURE_CURVES_PYTHON_PARAMETERS_H

#include "parameter_table.h"

#include <pybind11/pybind11.h>

namespace feature_curves_python {

namespace py = pybind11;

/// The keywords `kwargs` of the Python function `function` (named
/// `function_name` in messages).  TypeError for a keyword that it does not
/// take or a value of the wrong type; the ranges are the library's to check.
Parameters read_parameters(const py::dict& kwargs, unsigned function, const char* function_name);

/// The keyword table as Python tuples (name, kind, functions, default,
/// meaning), for the signatures, the docstrings and the stubs.
py::list parameter_table_for_python();

/// The fields of Detection_parameters as Python tuples (name, kind, default,
/// meaning), the default that of a default-constructed struct, from which the
/// Python layer makes the dataclass DetectionParameters.
py::list detection_parameter_fields_for_python();

/// The fields of `p` as a dict (name: int, float or bool).
py::dict parameters_to_python(const CGAL::Feature_curves::Detection_parameters& p);

/// A Detection_parameters from a dict of every field (of the dataclass).
/// TypeError for a value of the wrong type, ValueError for a negative or
/// fractional integer; the library checks the rest where a phase uses it.
CGAL::Feature_curves::Detection_parameters parameters_from_python(const py::dict& fields);

} // namespace feature_curves_python

#endif // FEATURE_CURVES_PYTHON_PARAMETERS_H
