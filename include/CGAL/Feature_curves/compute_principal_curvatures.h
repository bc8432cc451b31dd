// Phase 1: principal curvatures and directions of every point by jet fitting.
#ifndef CGAL_FEATURE_CURVES_COMPUTE_PRINCIPAL_CURVATURES_H
#define CGAL_FEATURE_CURVES_COMPUTE_PRINCIPAL_CURVATURES_H

#include <CGAL/Feature_curves/Invalid_input_error.h>
#include <CGAL/Feature_curves/Principal_curvatures.h>
#include <CGAL/Feature_curves/internal/Default_parameters.h>
#include <CGAL/Feature_curves/internal/Input_points.h>
#include <CGAL/Feature_curves/internal/Neighbor_graph.h>
#include <CGAL/Feature_curves/internal/Parallel_blocks.h>
#include <CGAL/Feature_curves/internal/Progress.h>
#include <CGAL/Feature_curves/internal/Quadric_jet_fitter.h>
#include <CGAL/Feature_curves/internal/orient_normals.h>
#include <CGAL/Feature_curves/parameters.h>

#include <CGAL/Monge_via_jet_fitting.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/tags.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <iterator>
#include <string>
#include <vector>

namespace CGAL {
template <class Point, class Vector> class Point_set_3;

namespace Feature_curves {
namespace internal {

// Settings of phase 1, read from a named-parameter pack and checked.
struct Fit_settings
{
  static constexpr std::size_t default_neighbors = 24;
  // Noise (in average spacings) up to which the default k suffices; above it
  // k grows in proportion, up to `maximum_adaptive_neighbors`.
  static constexpr double noise_for_default_neighbors = 0.1;
  static constexpr std::size_t maximum_adaptive_neighbors = 256;

  std::size_t number_of_neighbors = default_neighbors;
  bool adaptive = true; // k not given: chosen from the estimated noise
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
    Fit_settings s;
    const double k = parameter_value(np, internal_np::number_of_neighbors, double(default_neighbors));
    s.adaptive = !parameter_given(np, internal_np::number_of_neighbors);
    const double d = parameter_value(np, CGAL::internal_np::degree_fitting, 2.0);
    const double m = parameter_value(np, CGAL::internal_np::degree_monge, 2.0);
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

// The package's curvatures from a degree-2 jet (CGAL's convention, normal n
// kept), as `from_monge_form` does for CGAL's Monge form.
template <class GeomTraits>
Principal_curvatures<GeomTraits> from_quadric_jet(const Quadric_jet& jet)
{
  typedef typename GeomTraits::Vector_3 Vector_3;
  auto vector = [](const std::array<double, 3>& v) { return Vector_3(v[0], v[1], v[2]); };
  Principal_curvatures<GeomTraits> c;
  c.k_max = -jet.k2;
  c.k_min = -jet.k1;
  c.d_max = vector(jet.d2);
  c.d_min = -vector(jet.d1);
  c.normal = vector(jet.n);
  c.valid = true;
  return c;
}

// A neighbourhood whose points are (nearly) collinear has no tangent plane.
// The bound is well above the rounding of the eigenvalues of exactly collinear
// points (about 1e-9 of the largest), and well below any real strip of a
// surface (its width would be a thousandth of its length).
inline bool has_tangent_plane(double pca_largest, double pca_middle)
{
  return pca_middle > 1e-6 * pca_largest;
}

// Fits a jet to the k points of `row` (the point, then its nearest
// neighbours): the package's own degree-2 fitter by default,
// `CGAL::Monge_via_jet_fitting` for higher degrees.  `residual` receives the
// fit's RMS residual (degree 2 only).
template <class GeomTraits>
Principal_curvatures<GeomTraits> fit_jet_at(const std::uint32_t* row, const std::vector<typename GeomTraits::Point_3>& points,
                                            std::size_t k, const Fit_settings& settings, double* residual = nullptr)
{
  typedef typename GeomTraits::Point_3 Point_3;
  Principal_curvatures<GeomTraits> c;
  if (settings.degree_fitting == 2 && settings.degree_monge == 2) {
    const Quadric_jet jet = fit_quadric_jet(k, [&](std::size_t j) -> const Point_3& { return points[row[j]]; });
    if (!jet.valid || !has_tangent_plane(jet.pca_largest, jet.pca_middle)) return c;
    if (residual) *residual = jet.residual;
    c = from_quadric_jet<GeomTraits>(jet);
  } else {
    thread_local std::vector<Point_3> neighborhood;
    neighborhood.clear();
    for (std::size_t j = 0; j < k; ++j) neighborhood.push_back(points[row[j]]);
    CGAL::Monge_via_jet_fitting<GeomTraits> fitter;
    const auto monge = fitter(neighborhood.begin(), neighborhood.end(), settings.degree_fitting,
                              settings.degree_monge);
    if (!has_tangent_plane(CGAL::to_double(fitter.pca_basis(0).first),
                           CGAL::to_double(fitter.pca_basis(1).first)))
      return c;
    c = from_monge_form<GeomTraits>(monge);
  }
  if (!is_finite(c)) return Principal_curvatures<GeomTraits>();
  return c;
}

// The neighbourhoods of the fits, kept on one side of thin walls when the
// user gave normals: a neighbour whose normal points more than 120 degrees
// away from the point's lies on the far side of a plate thinner than the
// neighbourhood (a CAD part's wall a few spacings thick), and is left out.
// A fit across both sides sees two sheets and takes their gap for noise and
// for curvature.  A crease (faces meeting at up to 120 degrees between their
// normals) keeps both its faces.
template <class GeomTraits>
class Same_side_rows
{
public:
  typedef typename GeomTraits::Vector_3 Vector_3;

  // `reference`: one normal per point, or null (rows are then kept whole).
  explicit Same_side_rows(const std::vector<Vector_3>* reference) : m_reference(reference) {}

  // The row to fit at point i from `row`, its k nearest points (itself
  // first): `row` when none of them is across a wall, otherwise those on
  // i's side, copied to `scratch`.  `k` becomes the length of the row
  // returned.  (Searching further for k points on i's side would double the
  // cost of phase 1 on such clouds, for fits that half a row already makes.)
  const std::uint32_t* operator()(std::uint32_t i, const std::uint32_t* row, std::size_t& k,
                                  std::vector<std::uint32_t>& scratch) const
  {
    if (m_reference == nullptr || std::all_of(row, row + k, [&](std::uint32_t j) { return same_side(i, j); }))
      return row;
    scratch.clear();
    std::copy_if(row, row + k, std::back_inserter(scratch), [&](std::uint32_t j) { return same_side(i, j); });
    k = scratch.size();
    return scratch.data();
  }

private:
  // cos(120 degrees) = -0.5, without a square root: a . b >= -|a| |b| / 2.
  bool same_side(std::uint32_t i, std::uint32_t j) const
  {
    const Vector_3 &a = (*m_reference)[i], &b = (*m_reference)[j];
    const double dot = CGAL::to_double(a * b);
    return dot >= 0 || 4 * dot * dot <= CGAL::to_double(a.squared_length() * b.squared_length());
  }

  const std::vector<Vector_3>* m_reference;
};

// Fits a jet at every point to its k nearest points: from the rows of
// `graph` when it holds k, otherwise found again and not stored (a graph of
// k = 60 on a noisy cloud would take 240 bytes a point).  Normals are left as
// the fits give them.
template <class ConcurrencyTag, class GeomTraits>
bool fit_jets(const std::vector<typename GeomTraits::Point_3>& points,
              const Neighbor_graph<GeomTraits>& graph, std::size_t k, const Fit_settings& settings,
              const Same_side_rows<GeomTraits>& same_side, Progress& progress,
              std::vector<Principal_curvatures<GeomTraits>>& out)
{
  out.resize(points.size()); // every entry is written below
  k = std::min(k, points.size());
  auto fit = [&](std::uint32_t i, const std::uint32_t* row) {
    thread_local std::vector<std::uint32_t> scratch;
    std::size_t kept = k;
    const std::uint32_t* fitted = same_side(i, row, kept, scratch);
    // Too few left on its side for a jet: no curvature (as for collinear points).
    out[i] = kept >= settings.points_needed() ? fit_jet_at<GeomTraits>(fitted, points, kept, settings)
                                              : Principal_curvatures<GeomTraits>();
  };
  if (k > graph.k()) return Neighbor_graph<GeomTraits>::template for_each_row<ConcurrencyTag>(points, k, progress, fit);
  for_each_block<ConcurrencyTag>(points.size(), 256, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end && progress.advance(); ++i) fit(std::uint32_t(i), graph.neighbors(i));
  });
  return !progress.interrupted();
}

// The noise of the cloud: the median RMS residual of degree-2 fits to the
// default neighbourhoods of up to 4000 evenly spread points, each scaled for
// the six fitted coefficients.  On clean surfaces it is the (tiny)
// third-order misfit; creases are too few to move the median.
template <class ConcurrencyTag, class GeomTraits>
double estimate_noise(const std::vector<typename GeomTraits::Point_3>& points,
                      const Neighbor_graph<GeomTraits>& graph, std::size_t k,
                      const Same_side_rows<GeomTraits>& same_side)
{
  // With six points or fewer the quadric interpolates: nothing measures noise.
  if (k <= 6) return 0;
  Fit_settings quadric;
  const std::size_t step = std::max<std::size_t>(1, points.size() / 4000);
  std::vector<double> residuals((points.size() + step - 1) / step, -1.0); // sample s is point s * step; -1: no fit
  for_each_block<ConcurrencyTag>(residuals.size(), 64, [&](std::size_t begin, std::size_t end) {
    for (std::size_t s = begin; s < end; ++s) {
      thread_local std::vector<std::uint32_t> scratch;
      std::size_t kept = k;
      const std::uint32_t* row = same_side(std::uint32_t(s * step), graph.neighbors(s * step), kept, scratch);
      if (kept <= 6) continue;
      fit_jet_at<GeomTraits>(row, points, kept, quadric, &residuals[s]);
      if (residuals[s] >= 0) residuals[s] *= std::sqrt(double(kept) / double(kept - 6));
    }
  });
  residuals.erase(std::remove_if(residuals.begin(), residuals.end(), [](double r) { return !(r >= 0); }),
                  residuals.end());
  if (residuals.empty()) return 0;
  std::nth_element(residuals.begin(), residuals.begin() + residuals.size() / 2, residuals.end());
  return residuals[residuals.size() / 2];
}

// Orients the normals of `curvatures`: along `reference` normals when given
// (one per point), otherwise along a minimum spanning tree of `graph`.
template <class ConcurrencyTag, class GeomTraits>
void orient_curvatures(const std::vector<typename GeomTraits::Point_3>& points,
                       const Neighbor_graph<GeomTraits>& graph,
                       const std::vector<typename GeomTraits::Vector_3>* reference,
                       std::vector<Principal_curvatures<GeomTraits>>& curvatures)
{
  if (reference != nullptr) {
    for_each_block<ConcurrencyTag>(curvatures.size(), 16384, [&](std::size_t begin, std::size_t end) {
      for (std::size_t i = begin; i < end; ++i)
        if (curvatures[i].valid && curvatures[i].normal * (*reference)[i] < 0) flip_orientation(curvatures[i]);
    });
    return;
  }
  const typename GeomTraits::Vector_3 none(0, 0, 0);
  auto normal_of = [&](std::size_t i) -> const typename GeomTraits::Vector_3& {
    return curvatures[i].valid ? curvatures[i].normal : none;
  };
  const std::vector<signed char> sign = orient_normals_along_mst<ConcurrencyTag>(points, graph, normal_of);
  for_each_block<ConcurrencyTag>(curvatures.size(), 16384, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i)
      if (sign[i] < 0) flip_orientation(curvatures[i]);
  });
}

// Phase 1 on distinct points: the neighbour graph, the average spacing, the
// noise, the number of neighbours, and the oriented curvatures.
template <class GeomTraits>
struct Curvature_estimate
{
  Neighbor_graph<GeomTraits> graph;
  std::vector<Principal_curvatures<GeomTraits>> curvatures;
  double average_spacing = 0;
  double noise = 0;                    // estimated standard deviation, model units
  std::size_t number_of_neighbors = 0; // k of the fits
};

// The number of neighbours for a cloud whose noise is `noise`: the default
// up to 0.1 spacings, then in proportion to the noise (the curvature noise of
// a quadric fit then stays below that of a clean cloud with the default).
inline std::size_t adapted_neighbors(const Fit_settings& settings, double noise, double spacing)
{
  if (!settings.adaptive) return settings.number_of_neighbors;
  const double ratio = spacing > 0 ? noise / spacing / Fit_settings::noise_for_default_neighbors : 0;
  if (!(ratio > 1)) return Fit_settings::default_neighbors;
  return std::size_t(std::min(double(Fit_settings::maximum_adaptive_neighbors),
                              std::round(double(Fit_settings::default_neighbors) * ratio)));
}

// The first steps of phase 1, which also give omega: the neighbour graph,
// the average spacing, the noise and the number of neighbours of the fits.
template <class ConcurrencyTag, class GeomTraits>
bool measure_scale(const std::vector<typename GeomTraits::Point_3>& points, const Fit_settings& settings,
                   const Same_side_rows<GeomTraits>& same_side, Progress& progress,
                   Curvature_estimate<GeomTraits>& out)
{
  const std::size_t first_k = settings.adaptive ? Fit_settings::default_neighbors : settings.number_of_neighbors;
  if (!out.graph.template build<ConcurrencyTag>(points, std::max<std::size_t>(first_k, 7), progress)) return false;
  out.average_spacing = CGAL::to_double(out.graph.template average_spacing<ConcurrencyTag>(points));
  out.noise = estimate_noise<ConcurrencyTag>(points, out.graph, std::min(first_k, out.graph.k()), same_side);
  out.number_of_neighbors = std::min(adapted_neighbors(settings, out.noise, out.average_spacing), points.size());
  return true;
}

// k of the fits against the default: what omega (and the thresholds) grow by.
inline double neighbors_ratio(std::size_t k) { return double(k) / double(Fit_settings::default_neighbors); }

// omega from the named parameters and the scale measured by measure_scale():
// the default grows with the number of neighbours of the fits.
template <class GeomTraits, class NP>
double pipeline_neighbor_radius(const NP& np, const Curvature_estimate<GeomTraits>& scale)
{
  return neighbor_radius(np, scale.average_spacing, neighbors_ratio(scale.number_of_neighbors));
}

template <class ConcurrencyTag, class GeomTraits>
bool estimate_curvatures(const std::vector<typename GeomTraits::Point_3>& points, const Fit_settings& settings,
                         const std::vector<typename GeomTraits::Vector_3>* reference, Progress& progress,
                         double begin, double end, Curvature_estimate<GeomTraits>& out)
{
  const std::size_t n = points.size();
  const double span = end - begin;
  progress.start_step(n, begin, begin + 0.3 * span);
  // The curvature array (96 bytes a point, constructed by one thread) is
  // made while the neighbour graph is built.
  bool measured = false;
  const Same_side_rows<GeomTraits> same_side(reference);
  run_together<ConcurrencyTag>(
    [&] { measured = measure_scale<ConcurrencyTag>(points, settings, same_side, progress, out); },
    [&] { out.curvatures.resize(n); });
  if (!measured) return false;
  progress.start_step(n, begin + 0.3 * span, begin + 0.95 * span);
  if (!fit_jets<ConcurrencyTag>(points, out.graph, out.number_of_neighbors, settings, same_side, progress,
                                out.curvatures))
    return false;
  orient_curvatures<ConcurrencyTag>(points, out.graph, reference, out.curvatures);
  return progress.report(end);
}

// omega as the pipeline chooses it, for a phase function called on its own:
// the named parameter, or the default from the spacing and the noise of the
// distinct points.
template <class GeomTraits, class NP>
double standalone_neighbor_radius(const std::vector<typename GeomTraits::Point_3>& points, const NP& np)
{
  if (parameter_given(np, CGAL::internal_np::neighbor_radius)) return neighbor_radius(np, 0.0);
  const auto input = read_input_points<GeomTraits>(points, CGAL::Identity_property_map<typename GeomTraits::Point_3>());
  Curvature_estimate<GeomTraits> scale;
  Progress silent;
  const Same_side_rows<GeomTraits> no_normals(nullptr);
  measure_scale<CGAL::Sequential_tag>(input.unique_points, Fit_settings::from(np), no_normals, silent, scale);
  return pipeline_neighbor_radius(np, scale);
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
        They also keep each fit on its side of a thin wall: neighbours whose normal points
        more than 120 degrees away from the point's are left out of its fit (and of the
        noise estimate).  Without them the normals of the fit are oriented along a minimum
        spanning tree of the neighbour graph, the highest point's normal pointing to +z.}
    \cgalParamNEnd
    \cgalParamNBegin{geom_traits} \cgalParamDefault{the kernel of the point type} \cgalParamNEnd
    \cgalParamNBegin{number_of_neighbors}
      \cgalParamDescription{k, the points of each fit, the point itself included}
      \cgalParamDefault{24, raised on noisy clouds: with the noise estimated as sigma
        (median residual of the fits) and the average spacing s, k = 24 sigma / (0.1 s) when
        sigma > 0.1 s, at most 256}
    \cgalParamNEnd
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
  const auto input = internal::read_input_points<GT, ConcurrencyTag>(points, Helper::get_const_point_map(points, np));
  internal::check_enough_points<GT>(input.unique_points.size(), settings);
  internal::Progress progress(
    choose_parameter(get_parameter(np, CGAL::internal_np::callback), std::function<bool(double)>()));

  std::vector<typename GT::Vector_3> reference;
  if constexpr (Traits::has_normals) {
    if (internal::range_has_normals(points))
      reference = internal::read_reference_normals<GT>(points, Helper::get_normal_map(points, np), input);
  }

  internal::Curvature_estimate<GT> estimate;
  if (!internal::estimate_curvatures<ConcurrencyTag>(input.unique_points, settings,
                                                      reference.empty() ? nullptr : &reference, progress, 0.0,
                                                      1.0, estimate))
    return {};
  const std::vector<Principal_curvatures<GT>>& unique = estimate.curvatures;

  std::vector<Principal_curvatures<GT>> result(input.input_size());
  for (std::size_t i = 0; i < result.size(); ++i) result[i] = unique[input.unique_index[i]];
  return result;
}

} // namespace Feature_curves
} // namespace CGAL

#endif // CGAL_FEATURE_CURVES_COMPUTE_PRINCIPAL_CURVATURES_H
