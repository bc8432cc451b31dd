// The types the binding hands to the library, in plain C++ (no pybind11, so
// that library.cpp, which instantiates the library, does not parse it): the
// kernel, the rows of numpy arrays as property maps (the points read in
// place, float64 or float32 alike), and the maps that write the per-point
// outputs straight into arrays.
#ifndef FEATURE_CURVES_PYTHON_POINT_MAPS_H
#define FEATURE_CURVES_PYTHON_POINT_MAPS_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Feature_curves/Feature_curve_network.h>
#include <CGAL/Feature_curves/Principal_curvatures.h>
#include <CGAL/property_map.h>

#include <boost/range/counting_range.hpp>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace feature_curves_python {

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

/// Row i of an (N, 3) C-contiguous array of float64 or float32 as a point.
/// The type is one for both, the choice made at run time, so that the
/// library is instantiated once for either dtype.
struct Point_rows
{
  typedef std::size_t key_type;
  typedef Point_3 value_type;
  typedef Point_3 reference;
  typedef boost::readable_property_map_tag category;
  const double* doubles = nullptr; // one of the two is set
  const float* floats = nullptr;
  friend Point_3 get(const Point_rows& m, std::size_t i)
  {
    if (m.doubles != nullptr) {
      const double* p = m.doubles + 3 * i;
      return Point_3(p[0], p[1], p[2]);
    }
    const float* p = m.floats + 3 * i;
    return Point_3(double(p[0]), double(p[1]), double(p[2]));
  }
};

/// Row i of an (N, 3) C-contiguous float64 array as a vector.
struct Vector_rows
{
  typedef std::size_t key_type;
  typedef Vector_3 value_type;
  typedef Vector_3 reference;
  typedef boost::readable_property_map_tag category;
  const double* data = nullptr;
  friend Vector_3 get(const Vector_rows& m, std::size_t i)
  {
    const double* p = m.data + 3 * i;
    return Vector_3(p[0], p[1], p[2]);
  }
};

/// The points of a call, and their normals when given (float64 rows).
struct Point_input
{
  Point_rows points;
  std::size_t size = 0;
  const double* normals = nullptr; // none when null
};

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
  double* local_scale = nullptr; // (N,): the local spacing over the average spacing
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
    m.local_scale[i] = c.local_scale;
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

/// The per-point outputs of detect(): one type whether they are wanted or not.
struct Point_maps
{
  Curvature_columns curvatures;
  Label_column candidates, features;
};

} // namespace feature_curves_python

#endif // FEATURE_CURVES_PYTHON_POINT_MAPS_H
