// Reading the keywords of the table (parameter_table.h) from Python.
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

/// The table as Python tuples (name, kind, functions, default, meaning), for
/// the signatures, the docstrings and the stubs.
py::list parameter_table_for_python();

} // namespace feature_curves_python

#endif // FEATURE_CURVES_PYTHON_PARAMETERS_H
