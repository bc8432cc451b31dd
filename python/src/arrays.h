// numpy arrays in and out: the points and normals for the property maps of
// point_maps.h on the arrays' memory (no copy of a C-contiguous float64 or
// float32 array), the arrays of the per-point outputs, and the curves as arrays.
#ifndef FEATURE_CURVES_PYTHON_ARRAYS_H
#define FEATURE_CURVES_PYTHON_ARRAYS_H

#include "point_maps.h"

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace feature_curves_python {

namespace py = pybind11;

/// A C-contiguous float64 array.
typedef py::array_t<double, py::array::c_style> Rows;

/// An (N, 3) array of points as the library reads it: a C-contiguous float64
/// or float32 array is used as it is, anything else is converted once to
/// float64.  TypeError for a non-numeric array, ValueError for a wrong shape.
py::array point_array(const py::object& points, const char* name);

/// The same, always float64 and of `columns` columns (normals, the curvatures).
Rows double_rows(const py::object& values, const char* name, py::ssize_t columns = 3);

/// The points of a call and their normals (None: none), read and checked,
/// kept alive while the library reads them in place.
struct Point_arrays
{
  py::array points; // point_array()
  std::optional<Rows> normals;

  Point_arrays(const py::object& points, const py::object& normals);
  std::size_t size() const { return std::size_t(points.shape(0)); }
  /// The points and, when given, the normals, for the library.
  Point_input input() const;
};

/// An (n, 3) float64 array of the points.
py::array_t<double> to_array(const std::vector<Point_3>& points);

/// The curves as a dict: polylines (list of (n, 3) arrays), types (uint8), junctions ((m, 3)).
py::dict network_to_dict(const Network& network);

/// A network of the library from polylines (a list of (n, 3) arrays) and their types.
Network network_from_python(const py::object& polylines, const py::object& types, const py::object& junctions);

/// Zero-initialised arrays of the per-point outputs, and the maps that fill them.
struct Point_outputs
{
  py::array_t<double> curvatures, d_max, d_min, normals;
  py::array_t<bool> valid;
  py::array_t<double> local_scale;
  py::array_t<std::uint8_t> candidates, features;
  Point_maps maps;

  /// Allocates them for `n` points, or nothing (maps that write nothing) when not `wanted`.
  Point_outputs(std::size_t n, bool wanted);
  /// The arrays of the curvatures (keyword arguments of PrincipalCurvatures).
  py::dict curvature_arrays() const;
  /// All the arrays, as out["point_results"] (nothing when not wanted).
  void store(py::dict& out) const;
};

} // namespace feature_curves_python

#endif // FEATURE_CURVES_PYTHON_ARRAYS_H
