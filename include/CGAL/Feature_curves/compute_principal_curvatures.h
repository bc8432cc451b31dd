// Phase 1: principal curvatures and directions of every point by jet fitting.
#ifndef CGAL_FEATURE_CURVES_COMPUTE_PRINCIPAL_CURVATURES_H
#define CGAL_FEATURE_CURVES_COMPUTE_PRINCIPAL_CURVATURES_H

#include <CGAL/Feature_curves/Invalid_input_error.h>
#include <CGAL/Feature_curves/Principal_curvatures.h>
#include <CGAL/Feature_curves/internal/Input_points.h>
#include <CGAL/Feature_curves/internal/Neighbor_graph.h>
#include <CGAL/Feature_curves/internal/Progress.h>
#include <CGAL/Feature_curves/internal/orient_normals.h>
#include <CGAL/Feature_curves/parameters.h>

#include <CGAL/Monge_via_jet_fitting.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/for_each.h>
#include <CGAL/tags.h>

#include <cmath>
#include <functional>
#include <string>
#include <vector>

namespace CGAL {
template <class Point, class Vector> class Point_set_3;

namespace Feature_curves {
namespace internal {

// Settings of phase 1, read from a named-parameter pack and checked.
struct Fit_settings
{
  std::size_t number_of_neighbors = 24;
  std::size_t degree_fitting = 2;
  std::size_t degree_monge = 2;

  static std::size_t coefficients(std::size_t degree) { return (degree + 1) * (degree + 2) / 2; }
  std::size_t points_needed() const { return coefficients(degree_fitting); }
  // The neighbour graph also serves the average spacing, which needs 6
  // neighbours besides the point itself.
  std::size_t graph_size() const { return std::max<std::size_t>(number_of_neighbors, 7); }

  template <class NP>
  static Fit_settings from(const NP& np)
  {
    using CGAL::parameters::choose_parameter;
    using CGAL::parameters::get_parameter;
    Fit_settings s;
    const double k = double(choose_parameter(get_parameter(np, internal_np::number_of_neighbors), 24));
    const double d = double(choose_parameter(get_parameter(np, CGAL::internal_np::degree_fitting), 2));
    const double m = double(choose_parameter(get_parameter(np, CGAL::internal_np::degree_monge), 2));
    if (!(d >= 2 && d <= 4 && d == std::floor(d)))
      throw Invalid_input_error("degree_fitting must be an integer in [2, 4]");
    if (!(m >= 2 && m <= d && m == std::floor(m)))
      throw Invalid_input_error("degree_monge must be an integer in [2, degree_fitting]");
    s.degree_fitting = std::size_t(d);
    s.degree_monge = std::size_t(m);
    if (!(k >= double(s.points_needed()) && k <= 10000 && k == std::floor(k)))
      throw Invalid_input_error("number_of_neighbors must be an integer in [" +
                                std::to_string(s.points_needed()) +
                                ", 10000]: a jet of degree " + std::to_string(s.degree_fitting) +
                                " needs that many points");
    s.number_of_neighbors = std::size_t(k);
    return s;
  }
};

// Turns a Monge form (CGAL's convention: k1 >= k2, positive when the surface
// bends towards the Monge normal n, (d1, d2, n) direct) into the package's
// convention with the normal kept as n: curvatures change sign, so the
// largest of ours is -k2 along d2.  (d2, -d1, n) is direct.
template <class GeomTraits, class MongeForm>
Principal_curvatures<GeomTraits> from_monge_form(const MongeForm& m)
{
  Principal_curvatures<GeomTraits> c;
  c.k_max = -m.principal_curvatures(1);
  c.k_min = -m.principal_curvatures(0);
  c.d_max = m.minimal_principal_direction();
  c.d_min = -m.maximal_principal_direction();
  c.normal = m.normal_direction();
  c.valid = true;
  return c;
}

// The same quantities seen from the opposite normal.
template <class GeomTraits>
void flip_orientation(Principal_curvatures<GeomTraits>& c)
{
  const auto k_max = c.k_max;
  c.k_max = -c.k_min;
  c.k_min = -k_max;
  std::swap(c.d_max, c.d_min);
  c.normal = -c.normal;
}

template <class GeomTraits>
bool is_finite(const Principal_curvatures<GeomTraits>& c)
{
  auto ok = [](const typename GeomTraits::Vector_3& v) {
    return std::isfinite(CGAL::to_double(v.x())) && std::isfinite(CGAL::to_double(v.y())) &&
           std::isfinite(CGAL::to_double(v.z()));
  };
  return std::isfinite(CGAL::to_double(c.k_max)) && std::isfinite(CGAL::to_double(c.k_min)) &&
         ok(c.d_max) && ok(c.d_min) && ok(c.normal);
}

// Fits a jet at every point to its k nearest neighbours with
// `CGAL::Monge_via_jet_fitting`.  Normals are left as the fit gives them.
// A neighbourhood whose points are (nearly) collinear gives no surface: the
// point gets `valid == false`.
template <class ConcurrencyTag, class GeomTraits>
bool fit_jets(const std::vector<typename GeomTraits::Point_3>& points,
              const Neighbor_graph<GeomTraits>& graph, const Fit_settings& settings,
              Progress& progress, std::vector<Principal_curvatures<GeomTraits>>& out)
{
  typedef typename GeomTraits::Point_3 Point_3;
  typedef CGAL::Monge_via_jet_fitting<GeomTraits> Fitter;
  out.assign(points.size(), Principal_curvatures<GeomTraits>());
  std::vector<std::uint32_t> all(points.size());
  for (std::uint32_t i = 0; i < all.size(); ++i) all[i] = i;
  const std::size_t k = std::min(graph.k(), settings.number_of_neighbors);

  CGAL::for_each<ConcurrencyTag>(all, [&](std::uint32_t i) {
    if (!progress.advance()) return false;
    thread_local std::vector<Point_3> neighborhood;
    neighborhood.clear();
    for (std::size_t j = 0; j < k; ++j) neighborhood.push_back(points[graph.neighbors(i)[j]]);
    Fitter fitter;
    const auto monge = fitter(neighborhood.begin(), neighborhood.end(), settings.degree_fitting,
                              settings.degree_monge);
    // Collinear or coincident neighbourhoods have no tangent plane.
    const double l0 = CGAL::to_double(fitter.pca_basis(0).first);
    const double l1 = CGAL::to_double(fitter.pca_basis(1).first);
    if (!(l1 > 1e-12 * l0)) return true;
    Principal_curvatures<GeomTraits> c = from_monge_form<GeomTraits>(monge);
    if (is_finite(c)) out[i] = c;
    return true;
  });
  return !progress.interrupted();
}

// Orients the normals of `curvatures`: along `reference` normals when given
// (one per point), otherwise along a minimum spanning tree of `graph`.
template <class GeomTraits>
void orient_curvatures(const std::vector<typename GeomTraits::Point_3>& points,
                       const Neighbor_graph<GeomTraits>& graph,
                       const std::vector<typename GeomTraits::Vector_3>* reference,
                       std::vector<Principal_curvatures<GeomTraits>>& curvatures)
{
  if (reference != nullptr) {
    for (std::size_t i = 0; i < curvatures.size(); ++i)
      if (curvatures[i].valid && curvatures[i].normal * (*reference)[i] < 0)
        flip_orientation(curvatures[i]);
    return;
  }
  std::vector<typename GeomTraits::Vector_3> normals(curvatures.size());
  for (std::size_t i = 0; i < curvatures.size(); ++i)
    normals[i] = curvatures[i].valid ? curvatures[i].normal : typename GeomTraits::Vector_3(0, 0, 0);
  const std::vector<signed char> sign = orient_normals_along_mst(points, graph, normals);
  for (std::size_t i = 0; i < curvatures.size(); ++i)
    if (sign[i] < 0) flip_orientation(curvatures[i]);
}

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

template <class GeomTraits>
void check_enough_points(std::size_t distinct, const Fit_settings& settings)
{
  if (distinct < settings.points_needed())
    throw Invalid_input_error("the input has " + std::to_string(distinct) +
                              " distinct points; a jet of degree " +
                              std::to_string(settings.degree_fitting) + " needs at least " +
                              std::to_string(settings.points_needed()));
}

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

} // namespace internal

/*!
  \ingroup PkgFeatureCurvesAlgorithms
  Phase 1: estimates the principal curvatures and directions of every point by
  fitting a jet (`CGAL::Monge_via_jet_fitting`) to its `k` nearest neighbours
  (CGAL's orthogonal k-neighbour search), and orients the normals consistently.

  \tparam ConcurrencyTag `CGAL::Sequential_tag` or `CGAL::Parallel_tag`.
  \tparam PointRange a range of items that `point_map` maps to `Point_3`.

  \param points the input points
  \param np optional named parameters:
  \cgalNamedParamsBegin
    \cgalParamNBegin{point_map} \cgalParamDefault{`CGAL::Identity_property_map`} \cgalParamNEnd
    \cgalParamNBegin{normal_map}
      \cgalParamDescription{normals that fix the orientation; their length does not matter.
        Without them the normals of the fit are oriented along a minimum spanning tree
        of the neighbour graph, the highest point's normal pointing to +z.}
    \cgalParamNEnd
    \cgalParamNBegin{geom_traits} \cgalParamDefault{the kernel of the point type} \cgalParamNEnd
    \cgalParamNBegin{number_of_neighbors} \cgalParamDefault{24} \cgalParamNEnd
    \cgalParamNBegin{degree_fitting} \cgalParamDefault{2} \cgalParamNEnd
    \cgalParamNBegin{degree_monge} \cgalParamDefault{2} \cgalParamNEnd
    \cgalParamNBegin{callback}
      \cgalParamDescription{`std::function<bool(double)>` told the advancement; returning
        `false` stops the computation, which then returns an empty vector.}
    \cgalParamNEnd
  \cgalNamedParamsEnd

  \returns one `Principal_curvatures` per input point, in input order.  Exact
  duplicates of a point get the values of its first occurrence.
  \throws Invalid_input_error on empty input, non-finite coordinates or normals,
  fewer distinct points than the jet needs, or parameters out of range.
*/
template <class ConcurrencyTag = CGAL::Parallel_if_available_tag, class PointRange,
          class NP = CGAL::parameters::Default_named_parameters>
std::vector<Principal_curvatures<typename internal::Input_traits<PointRange, NP>::Geom_traits>>
compute_principal_curvatures(const PointRange& points,
                             const NP& np = CGAL::parameters::default_values())
{
  typedef internal::Input_traits<PointRange, NP> Traits;
  typedef typename Traits::Geom_traits GT;
  typedef typename Traits::Helper Helper;
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;

  const internal::Fit_settings settings = internal::Fit_settings::from(np);
  const auto input = internal::read_input_points<GT>(points, Helper::get_const_point_map(points, np));
  internal::check_enough_points<GT>(input.unique_points.size(), settings);
  internal::Progress progress(
    choose_parameter(get_parameter(np, CGAL::internal_np::callback), std::function<bool(double)>()));

  std::vector<typename GT::Vector_3> reference;
  if constexpr (Traits::has_normals) {
    if (internal::range_has_normals(points))
      reference = internal::read_reference_normals<GT>(points, Helper::get_normal_map(points, np), input);
  }

  internal::Neighbor_graph<GT> graph;
  std::vector<Principal_curvatures<GT>> unique;
  progress.start_step(input.unique_points.size(), 0.0, 0.4);
  if (!graph.template build<ConcurrencyTag>(input.unique_points, settings.graph_size(), progress))
    return {};
  progress.start_step(input.unique_points.size(), 0.4, 0.95);
  if (!internal::fit_jets<ConcurrencyTag>(input.unique_points, graph, settings, progress, unique))
    return {};
  internal::orient_curvatures(input.unique_points, graph, reference.empty() ? nullptr : &reference, unique);
  if (!progress.report(1.0)) return {};

  std::vector<Principal_curvatures<GT>> result(input.input_size());
  for (std::size_t i = 0; i < result.size(); ++i) result[i] = unique[input.unique_index[i]];
  return result;
}

} // namespace Feature_curves
} // namespace CGAL

#endif // CGAL_FEATURE_CURVES_COMPUTE_PRINCIPAL_CURVATURES_H
