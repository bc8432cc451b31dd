// Reading the keywords of the table (parameters.h) from Python.
#include "parameters.h"

#include <Python.h>

namespace feature_curves_python {

namespace {

std::string type_name(const py::handle& value) { return py::str(py::type::handle_of(value).attr("__name__")); }

void read_value(const py::handle& value, const char* name, std::optional<double>& out)
{
  if (PyBool_Check(value.ptr()) || PyUnicode_Check(value.ptr()) || PyBytes_Check(value.ptr()) ||
      !PyNumber_Check(value.ptr()))
    throw py::type_error(std::string(name) + " must be a number, not " + type_name(value));
  const double x = PyFloat_AsDouble(value.ptr());
  if (x == -1.0 && PyErr_Occurred()) throw py::error_already_set();
  out = x;
}

void read_value(const py::handle& value, const char* name, std::optional<bool>& out)
{
  static const py::handle numpy_bool = py::object(py::module_::import("numpy").attr("bool_")).release();
  if (PyBool_Check(value.ptr()) || py::isinstance(value, numpy_bool)) {
    out = PyObject_IsTrue(value.ptr()) == 1;
    return;
  }
  throw py::type_error(std::string(name) + " must be True or False, not " + type_name(value));
}

py::object default_object(const Parameter_entry& e)
{
  if (!e.default_value) return py::none();
  switch (e.kind) {
  case Kind::BOOLEAN: return py::bool_(*e.default_value != 0);
  case Kind::INTEGER: return py::int_(static_cast<long long>(*e.default_value));
  default: return py::float_(*e.default_value);
  }
}

} // namespace

Parameters read_parameters(const py::dict& kwargs, unsigned function, const char* function_name)
{
  Parameters p;
  const auto& table = parameter_table();
  for (const auto& item : kwargs) {
    const std::string key = py::str(item.first);
    const Parameter_entry* entry = nullptr;
    for (const Parameter_entry& e : table)
      if (key == e.name && (e.functions & function) != 0) entry = &e;
    if (entry == nullptr)
      throw py::type_error(std::string(function_name) + "() got an unexpected keyword argument '" + key + "'");
    if (item.second.is_none()) continue;
#define FEATURE_CURVES_READ(NAME, FUNCTION, KIND, FUNCTIONS, DEFAULT, MEANING) \
    if (key == #NAME) read_value(item.second, #NAME, p.NAME);
    FEATURE_CURVES_PYTHON_PARAMETERS(FEATURE_CURVES_READ)
#undef FEATURE_CURVES_READ
  }
  return p;
}

py::list parameter_table_for_python()
{
  py::list rows;
  for (const Parameter_entry& e : parameter_table()) {
    py::list names;
    const std::pair<unsigned, const char*> all[] = {
      {DETECT, "detect"},         {CURVATURES, "compute_principal_curvatures"},
      {FILTER, "filter_feature_candidates"}, {GROW, "grow_feature_curves"},
      {CHAIN, "chain_feature_curves"},       {FIT, "fit_parametric"}};
    for (const auto& f : all)
      if (e.functions & f.first) names.append(f.second);
    const char* kind = e.kind == Kind::BOOLEAN ? "bool" : e.kind == Kind::INTEGER ? "int" : "float";
    rows.append(py::make_tuple(e.name, kind, names, default_object(e), e.meaning));
  }
  return rows;
}

} // namespace feature_curves_python
