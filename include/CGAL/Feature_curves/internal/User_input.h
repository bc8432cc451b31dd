// SPDX-License-Identifier: GPL-3.0-or-later
// The user's range read once for every public function: the distinct points
// in the order all phases use (see Input_points), the normals of the
// `normal_map` on them, and per-point values carried between the user's
// order and that one.  Every phase runs on the distinct points, so that the
// phases called one by one compute exactly what detect_feature_curves() does.
#ifndef CGAL_FEATURE_CURVES_INTERNAL_USER_INPUT_H
#define CGAL_FEATURE_CURVES_INTERNAL_USER_INPUT_H

#include <CGAL/Feature_curves/Invalid_input_error.h>
#include <CGAL/Feature_curves/internal/Input_points.h>
#include <CGAL/Feature_curves/internal/Resolve_parameters.h>

#include <CGAL/boost/graph/named_params_helper.h>

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace CGAL {
template <class Point, class Vector> class Point_set_3;

namespace Feature_curves {
namespace internal {

template <class PointRange, class NP>
struct Input_traits
{
  typedef Point_set_processing_3_np_helper<PointRange, NP> Helper;
  typedef typename Helper::Geom_traits Geom_traits;
  static constexpr bool has_normals = Helper::has_normal_map();
};

// Point_set_3 reports a normal map even when it holds no normals: ask it.
template <class PointRange>
bool range_has_normals(const PointRange&) { return true; }
template <class P, class V>
bool range_has_normals(const CGAL::Point_set_3<P, V>& ps) { return ps.has_normal_map(); }

// Reads the user's normals (one per input point) onto the distinct points.
template <class GeomTraits, class PointRange, class NormalMap>
std::vector<typename GeomTraits::Vector_3>
read_reference_normals(const PointRange& range, NormalMap normal_map, const Input_points<GeomTraits>& input)
{
  std::vector<typename GeomTraits::Vector_3> normals(input.unique_points.size());
  std::vector<char> seen(normals.size(), 0);
  std::size_t i = 0;
  for (const auto& item : range) {
    const auto& n = get(normal_map, item);
    if (!std::isfinite(CGAL::to_double(n.x())) || !std::isfinite(CGAL::to_double(n.y())) ||
        !std::isfinite(CGAL::to_double(n.z())))
      throw Invalid_input_error("input normal " + std::to_string(i) + " has a non-finite coordinate");
    const std::uint32_t u = input.unique_index[i++];
    if (!seen[u]) {
      normals[u] = n;
      seen[u] = 1;
    }
  }
  return normals;
}

inline void check_enough_points(std::size_t distinct, std::size_t degree_fitting)
{
  const std::size_t needed = jet_coefficients(degree_fitting);
  if (distinct < needed)
    throw Invalid_input_error("the input has " + std::to_string(distinct) + " distinct points; a jet of degree " +
                              std::to_string(degree_fitting) + " needs at least " + std::to_string(needed));
}

// The distinct points of the user's range and, when its `normal_map` gives
// them, their normals.
template <class GeomTraits>
struct Distinct_input
{
  Input_points<GeomTraits> input;
  std::vector<typename GeomTraits::Vector_3> reference; // empty: no normals

  const std::vector<typename GeomTraits::Point_3>& points() const { return input.unique_points; }
  const std::vector<typename GeomTraits::Vector_3>* normals() const
  {
    return reference.empty() ? nullptr : &reference;
  }
};

template <class ConcurrencyTag, class PointRange, class NP>
Distinct_input<typename Input_traits<PointRange, NP>::Geom_traits> read_distinct_input(const PointRange& points,
                                                                                        const NP& np)
{
  typedef Input_traits<PointRange, NP> Traits;
  typedef typename Traits::Geom_traits GT;
  typedef typename Traits::Helper Helper;
  Distinct_input<GT> result;
  result.input = read_input_points<GT, ConcurrencyTag>(points, Helper::get_const_point_map(points, np));
  if constexpr (Traits::has_normals) {
    if (range_has_normals(points))
      result.reference = read_reference_normals<GT>(points, Helper::get_normal_map(points, np), result.input);
  }
  return result;
}

// Per-point values given in the user's order, on the distinct points (the
// value of each point's first occurrence).
template <class T, class GeomTraits>
std::vector<T> on_distinct_points(const std::vector<T>& values, const Input_points<GeomTraits>& input,
                                  const char* what)
{
  if (values.size() != input.input_size())
    throw Invalid_input_error(std::string(what) + " must have one value per input point (" +
                              std::to_string(input.input_size()) + "), not " + std::to_string(values.size()));
  std::vector<T> result(input.unique_points.size());
  std::vector<char> seen(result.size(), 0);
  for (std::size_t i = 0; i < values.size(); ++i) {
    const std::uint32_t u = input.unique_index[i];
    if (!seen[u]) {
      result[u] = values[i];
      seen[u] = 1;
    }
  }
  return result;
}

// Per-point values on the distinct points, back in the user's order
// (duplicates get the value of their point).
template <class T, class GeomTraits>
std::vector<T> on_input_points(const std::vector<T>& values, const Input_points<GeomTraits>& input)
{
  std::vector<T> result(input.input_size());
  for (std::size_t i = 0; i < result.size(); ++i) result[i] = values[input.unique_index[i]];
  return result;
}

} // namespace internal
} // namespace Feature_curves
} // namespace CGAL

#endif // CGAL_FEATURE_CURVES_INTERNAL_USER_INPUT_H
