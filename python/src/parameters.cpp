// The tables of parameter_table.h seen from Python (parameters.h).
#include "parameters.h"

#include <Python.h>

#include <cmath>

namespace feature_curves_python {

namespace {

std::string type_name(const py::handle& value) { return py::str(py::type::handle_of(value).attr("__name__")); }

const char* kind_name(Kind kind) { return kind == Kind::BOOLEAN ? "bool" : kind == Kind::INTEGER ? "int" : "float"; }

// A Python or numpy integer (a bool too: is_boolean() tells them apart).
bool is_integer(const py::handle& value)
{
  static const py::handle numpy_integer = py::object(py::module_::import("numpy").attr("integer")).release();
  return PyLong_Check(value.ptr()) || py::isinstance(value, numpy_integer);
}

bool is_boolean(const py::handle& value)
{
  static const py::handle numpy_bool = py::object(py::module_::import("numpy").attr("bool_")).release();
  return PyBool_Check(value.ptr()) || py::isinstance(value, numpy_bool);
}

// A number: any real number but a bool (or a string).
double read_number(const py::handle& value, const std::string& name)
{
  if (is_boolean(value) || PyUnicode_Check(value.ptr()) || PyBytes_Check(value.ptr()) ||
      !PyNumber_Check(value.ptr()))
    throw py::type_error(name + " must be a number, not " + type_name(value));
  const double x = PyFloat_AsDouble(value.ptr());
  if (x == -1.0 && PyErr_Occurred()) throw py::error_already_set();
  return x;
}

// A flag: True or False, or an integer, which the library refuses unless 0 or 1.
double read_flag(const py::handle& value, const std::string& name)
{
  if (is_boolean(value)) return PyObject_IsTrue(value.ptr()) == 1 ? 1.0 : 0.0;
  if (is_integer(value)) return read_number(value, name);
  throw py::type_error(name + " must be True or False (or 0 or 1), not " + type_name(value));
}

double read_value(const py::handle& value, Kind kind, const std::string& name)
{
  return kind == Kind::BOOLEAN ? read_flag(value, name) : read_number(value, name);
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

// A field of DetectionParameters into the C++ struct.
void read_field(const py::dict& fields, const char* name, double& out)
{
  out = read_number(fields[name], std::string("DetectionParameters.") + name);
}

void read_field(const py::dict& fields, const char* name, bool& out)
{
  const py::handle value = fields[name];
  if (!is_boolean(value))
    throw py::type_error(std::string("DetectionParameters.") + name + " must be True or False, not " +
                         type_name(value));
  out = PyObject_IsTrue(value.ptr()) == 1;
}

void read_field(const py::dict& fields, const char* name, std::size_t& out)
{
  const std::string full = std::string("DetectionParameters.") + name;
  const py::handle value = fields[name];
  if (is_boolean(value) || !is_integer(value)) throw py::type_error(full + " must be an int, not " + type_name(value));
  const double x = read_number(value, full);
  if (!(x >= 0 && x <= 9007199254740992.0))
    throw py::value_error(full + " must be a non-negative integer, got " + std::string(py::str(value)));
  out = std::size_t(x);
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
    if (key == #NAME) p.NAME = read_value(item.second, Kind::KIND, #NAME);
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
    const std::pair<unsigned, const char*> all[] = {{DETECT, "detect"},
                                                    {RESOLVE, "resolve_detection_parameters"},
                                                    {CHAIN_POLYLINES, "chain_polylines"},
                                                    {FIT, "fit_parametric"}};
    for (const auto& f : all)
      if (e.functions & f.first) names.append(f.second);
    rows.append(py::make_tuple(e.name, kind_name(e.kind), names, default_object(e), e.meaning));
  }
  return rows;
}

py::list detection_parameter_fields_for_python()
{
  const py::dict defaults = parameters_to_python(CGAL::Feature_curves::Detection_parameters());
  py::list rows;
  for (const Field_entry& f : detection_parameter_fields())
    rows.append(py::make_tuple(f.name, kind_name(f.kind), defaults[f.name], f.meaning));
  return rows;
}

py::dict parameters_to_python(const CGAL::Feature_curves::Detection_parameters& p)
{
  py::dict d;
#define FEATURE_CURVES_TO_PYTHON(NAME, KIND, MEANING) d[#NAME] = p.NAME;
  FEATURE_CURVES_PYTHON_DETECTION_PARAMETERS(FEATURE_CURVES_TO_PYTHON)
#undef FEATURE_CURVES_TO_PYTHON
  return d;
}

CGAL::Feature_curves::Detection_parameters parameters_from_python(const py::dict& fields)
{
  CGAL::Feature_curves::Detection_parameters p;
#define FEATURE_CURVES_FROM_PYTHON(NAME, KIND, MEANING)                                       \
  if (!fields.contains(#NAME)) throw py::type_error("DetectionParameters lacks the field " #NAME); \
  read_field(fields, #NAME, p.NAME);
  FEATURE_CURVES_PYTHON_DETECTION_PARAMETERS(FEATURE_CURVES_FROM_PYTHON)
#undef FEATURE_CURVES_FROM_PYTHON
  return p;
}

} // namespace feature_curves_python
