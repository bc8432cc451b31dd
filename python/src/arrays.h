// numpy arrays in and out: the points and normals as property maps on the
// arrays' memory (no copy of a C-contiguous float64 or float32 array), the
// per-point outputs written straight into arrays, and the curves as arrays.
#ifndef FEATURE_CURVES_PYTHON_ARRAYS_H
#define FEATURE_CURVES_PYTHON_ARRAYS_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Feature_curves/Feature_curve_network.h>
#include <CGAL/Feature_curves/Principal_curvatures.h>
#include <CGAL/property_map.h>

#include <boost/range/counting_range.hpp>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace feature_curves_python {

namespace py = pybind11;
namespace fc = CGAL::Feature_curves;

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef Kernel::Point_3 Point_3;
typedef Kernel::Vector_3 Vector_3;
typedef fc::Principal_curvatures<Kernel> Curvatures;
typedef fc::Feature_curve_network<Kernel> Network;
typedef std::vector<Point_3> Polyline;

/// The items of the point range handed to the library: the row indices.
typedef decltype(boost::counting_range(std::size_t(0), std::size_t(0))) Index_range;
inline Index_range rows(std::size_t n) { return boost::counting_range(std::size_t(0), n); }

/// Row i of an (N, 3) C-contiguous array of Scalar as a Value (a point or a vector).
template <class Value, class Scalar>
struct Row_map
{
  typedef std::size_t key_type;
  typedef Value value_type;
  typedef Value reference;
  typedef boost::readable_property_map_tag category;
  const Scalar* data = nullptr;
  friend Value get(const Row_map& m, std::size_t i)
  {
    const Scalar* p = m.data + 3 * i;
    return Value(double(p[0]), double(p[1]), double(p[2]));
  }
};
template <class Scalar>
using Point_rows = Row_map<Point_3, Scalar>;
typedef Row_map<Vector_3, double> Vector_rows;

/// The per-point curvatures written into arrays (nothing when `curvatures` is null).
struct Curvature_columns
{
  typedef std::size_t key_type;
  typedef Curvatures value_type;
  typedef const Curvatures& reference;
  typedef boost::writable_property_map_tag category;
  double* curvatures = nullptr; // (N, 2): k_max, k_min
  double* d_max = nullptr;      // (N, 3)
  double* d_min = nullptr;      // (N, 3)
  double* normals = nullptr;    // (N, 3)
  bool* valid = nullptr;        // (N,)
  friend void put(const Curvature_columns& m, std::size_t i, const Curvatures& c)
  {
    if (m.curvatures == nullptr) return;
    m.curvatures[2 * i] = c.k_max;
    m.curvatures[2 * i + 1] = c.k_min;
    for (int a = 0; a < 3; ++a) {
      m.d_max[3 * i + a] = c.d_max[a];
      m.d_min[3 * i + a] = c.d_min[a];
      m.normals[3 * i + a] = c.normal[a];
    }
    m.valid[i] = c.valid;
  }
};

/// Per-point labels written into a uint8 array (nothing when `labels` is null).
struct Label_column
{
  typedef std::size_t key_type;
  typedef fc::Feature_type value_type;
  typedef fc::Feature_type reference;
  typedef boost::writable_property_map_tag category;
  std::uint8_t* labels = nullptr;
  friend void put(const Label_column& m, std::size_t i, fc::Feature_type t)
  {
    if (m.labels != nullptr) m.labels[i] = std::uint8_t(t);
  }
};

/// An (N, 3) array of points as the library reads it: a C-contiguous float64
/// or float32 array is used as it is, anything else is converted once to
/// float64.  TypeError for a non-numeric array, ValueError for a wrong shape.
py::array point_array(const py::object& points, const char* name);

/// The same, always float64 and of `columns` columns (normals, the points of
/// the phase functions, the curvatures).
py::array_t<double, py::array::c_style> double_rows(const py::object& values, const char* name,
                                                    py::ssize_t columns = 3);

/// Checks that `normals` has as many rows as there are points.
void check_same_rows(const py::array& points, const py::array& normals, const char* name);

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
  py::array_t<std::uint8_t> candidates, features;
  Curvature_columns curvature_map;
  Label_column candidate_map, feature_map;

  /// Allocates them for `n` points, or nothing (maps that write nothing) when not `wanted`.
  Point_outputs(std::size_t n, bool wanted);
  /// The arrays of the curvatures (keyword arguments of PrincipalCurvatures).
  py::dict curvature_arrays() const;
  /// All the arrays, as out["point_results"] (nothing when not wanted).
  void store(py::dict& out) const;
};

} // namespace feature_curves_python

#endif // FEATURE_CURVES_PYTHON_ARRAYS_H
