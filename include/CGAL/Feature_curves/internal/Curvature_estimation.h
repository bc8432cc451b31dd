// SPDX-License-Identifier: GPL-3.0-or-later
// Phase 1 on the distinct points: the neighbour graph, the scale of the cloud
// (average spacing, noise, number of neighbours of the fits), the jets and
// their orientation.
#ifndef CGAL_FEATURE_CURVES_INTERNAL_CURVATURE_ESTIMATION_H
#define CGAL_FEATURE_CURVES_INTERNAL_CURVATURE_ESTIMATION_H

#include <CGAL/Feature_curves/Default_parameters.h>
#include <CGAL/Feature_curves/Detection_parameters.h>
#include <CGAL/Feature_curves/Principal_curvatures.h>
#include <CGAL/Feature_curves/internal/Estimation_models.h>
#include <CGAL/Feature_curves/internal/Jet_fits.h>
#include <CGAL/Feature_curves/internal/Local_scale.h>
#include <CGAL/Feature_curves/internal/Neighbor_graph.h>
#include <CGAL/Feature_curves/internal/Parallel_blocks.h>
#include <CGAL/Feature_curves/internal/Progress.h>
#include <CGAL/Feature_curves/internal/Resolve_parameters.h>
#include <CGAL/Feature_curves/internal/Sheet_split.h>
#include <CGAL/Feature_curves/internal/orient_normals.h>

#include <algorithm>
#include <cmath>
#include <iterator>
#include <vector>

namespace CGAL {
namespace Feature_curves {
namespace internal {

// What a jet fit needs: the number of points and the degrees.
struct Fit_settings
{
  std::size_t number_of_neighbors = Default_parameters::number_of_neighbors;
  std::size_t degree_fitting = Default_parameters::degree_fitting;
  std::size_t degree_monge = Default_parameters::degree_monge;

  std::size_t points_needed() const { return jet_coefficients(degree_fitting); }

  static Fit_settings from(const Detection_parameters& p)
  {
    Fit_settings s;
    s.number_of_neighbors = p.number_of_neighbors;
    s.degree_fitting = p.degree_fitting;
    s.degree_monge = p.degree_monge;
    return s;
  }
};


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

// Fits a jet to the k points of `row` (the point, then its nearest
// neighbours) with `fitter`.  `residual`, when given, receives the RMS
// residual of the package's degree-2 fit instead, the measure of the noise
// whatever the fitter.
template <class GeomTraits, class JetFitter = Quadric_jet_fitter>
Principal_curvatures<GeomTraits> fit_jet_at(const std::uint32_t* row, const std::vector<typename GeomTraits::Point_3>& points,
                                            std::size_t k, const Fit_settings& settings, double* residual = nullptr,
                                            const JetFitter& fitter = JetFitter())
{
  typedef typename GeomTraits::Point_3 Point_3;
  const auto point = [&](std::size_t j) -> const Point_3& { return points[row[j]]; };
  if (residual) return quadric_curvatures<GeomTraits>(k, point, residual);
  return fitter.template fit<GeomTraits>(k, point, settings.degree_fitting, settings.degree_monge);
}

// The neighbourhoods of the fits, kept on one side of thin walls: a fit
// across both sides of a plate thinner than its neighbourhood (a CAD part's
// wall a few spacings thick) sees two sheets, and takes their gap for noise
// and for curvature.  With the user's normals, a neighbour whose normal
// points more than 120 degrees away from the point's is on the far side and
// is left out (a crease, whose faces meet at up to 120 degrees between their
// normals, keeps both).  Without normals, the row is split where its
// heights over the point's own sheet leave a gap (see Sheet_split.h).
template <class GeomTraits>
class Same_side_rows
{
public:
  typedef typename GeomTraits::Point_3 Point_3;
  typedef typename GeomTraits::Vector_3 Vector_3;

  // `reference`: one normal per point, or null.
  Same_side_rows(const std::vector<Point_3>& points, const std::vector<Vector_3>* reference)
    : m_points(points), m_reference(reference)
  {}

  // The row to fit at point i from `row`, its k nearest points (itself
  // first): `row` when none of them is across a wall, otherwise those on
  // i's side, copied to `scratch`.  `k` becomes the length of the row
  // returned.
  const std::uint32_t* operator()(std::uint32_t i, const std::uint32_t* row, std::size_t& k,
                                  std::vector<std::uint32_t>& scratch) const
  {
    if (m_reference == nullptr) {
      if (!split_sheets(m_points, row, k, scratch)) return row;
    } else {
      if (std::all_of(row, row + k, [&](std::uint32_t j) { return same_side(i, j); })) return row;
      scratch.clear();
      std::copy_if(row, row + k, std::back_inserter(scratch), [&](std::uint32_t j) { return same_side(i, j); });
    }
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

  const std::vector<Point_3>& m_points;
  const std::vector<Vector_3>* m_reference;
};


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


// The first steps of phase 1: the neighbour graph, the average spacing, the
// noise and the number of neighbours of the fits, into `p` (whose k is the
// user's when `adaptive` is false).
template <class ConcurrencyTag, class GeomTraits, class Models = Estimation_models<>>
bool measure_scale(const std::vector<typename GeomTraits::Point_3>& points, bool adaptive,
                   const Same_side_rows<GeomTraits>& same_side, Progress& progress,
                   Neighbor_graph<GeomTraits>& graph, Detection_parameters& p, const Models& models = Models())
{
  const std::size_t first_k = adaptive ? Default_parameters::number_of_neighbors : p.number_of_neighbors;
  if (!graph.template build<ConcurrencyTag>(points, std::max<std::size_t>(first_k, 7), progress, models.search))
    return false;
  p.scale_neighbors = graph.k();
  p.average_spacing = CGAL::to_double(graph.template average_spacing<ConcurrencyTag>(points));
  p.noise = estimate_noise<ConcurrencyTag>(points, graph, std::min(first_k, graph.k()), same_side);
  p.number_of_neighbors =
    std::min(adapted_neighbors(adaptive, p.number_of_neighbors, p.noise, p.average_spacing), points.size());
  return true;
}

// The jet of point i fitted to `row` (its k nearest points, itself first)
// kept on its sheet, by the fitter of `models`.
template <class GeomTraits, class Models>
Principal_curvatures<GeomTraits> fit_point(std::uint32_t i, const std::uint32_t* row, std::size_t k,
                                           const std::vector<typename GeomTraits::Point_3>& points,
                                           const Fit_settings& settings, const Same_side_rows<GeomTraits>& same_side,
                                           const Models& models)
{
  thread_local std::vector<std::uint32_t> scratch;
  std::size_t kept = k;
  const std::uint32_t* fitted = same_side(i, row, kept, scratch);
  // Too few left on its side for a jet: no curvature (as for collinear points).
  if (kept < settings.points_needed()) return Principal_curvatures<GeomTraits>();
  return fit_jet_at<GeomTraits>(fitted, points, kept, settings, nullptr, models.fitter);
}

// Fits a jet at every point to its k nearest points on its sheet: from the
// rows of `graph` when it holds k, otherwise found again and not stored (a
// graph of k = 60 on a noisy cloud would take 240 bytes a point).  Normals
// are left as the fits give them.
template <class ConcurrencyTag, class GeomTraits, class Models>
bool fit_jets(const std::vector<typename GeomTraits::Point_3>& points, const Neighbor_graph<GeomTraits>& graph,
              std::size_t k, const Fit_settings& settings, const Same_side_rows<GeomTraits>& same_side,
              Progress& progress, std::vector<Principal_curvatures<GeomTraits>>& out, const Models& models)
{
  out.resize(points.size()); // every entry is written below
  k = std::min(k, points.size());
  auto fit = [&](std::uint32_t i, const std::uint32_t* row) {
    out[i] = fit_point(i, row, k, points, settings, same_side, models);
  };
  if (k > graph.k())
    return Neighbor_graph<GeomTraits>::template for_each_row<ConcurrencyTag>(points, k, progress, fit, models.search);
  for_each_block<ConcurrencyTag>(points.size(), 256, [&](std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end && progress.advance(); ++i) fit(std::uint32_t(i), graph.neighbors(i));
  });
  return !progress.interrupted();
}

// Phase 1 once the scale is measured and `p` resolved: the jets of every
// point, each with its local scale (Local_scale.h), the
// normals oriented along those of `reference` or along the neighbour graph.
template <class ConcurrencyTag, class GeomTraits, class Models>
bool fit_local_jets(const std::vector<typename GeomTraits::Point_3>& points, const Neighbor_graph<GeomTraits>& graph,
                    const Detection_parameters& p, const std::vector<typename GeomTraits::Vector_3>* reference,
                    Progress& progress, std::vector<Principal_curvatures<GeomTraits>>& curvatures,
                    const Models& models)
{
  const Same_side_rows<GeomTraits> same_side(points, reference);
  if (!fit_jets<ConcurrencyTag>(points, graph, p.number_of_neighbors, Fit_settings::from(p), same_side, progress,
                                curvatures, models))
    return false;
  assign_local_scale<ConcurrencyTag>(points, graph, p, curvatures);
  orient_curvatures<ConcurrencyTag>(points, graph, reference, curvatures);
  return true;
}

// Phase 1 from the named parameters: the scale measured, the parameters
// resolved from it by `resolve` (a call of resolve_lengths()), then the jets,
// with the search and the fitter of `models`.  The progress covers
// [begin, end) of the run.
template <class ConcurrencyTag, class GeomTraits, class Resolve, class Models = Estimation_models<>>
bool estimate_curvatures(const std::vector<typename GeomTraits::Point_3>& points, bool adaptive,
                         const std::vector<typename GeomTraits::Vector_3>* reference, Progress& progress,
                         double begin, double end, Detection_parameters& p, const Resolve& resolve,
                         std::vector<Principal_curvatures<GeomTraits>>& curvatures,
                         const Models& models = Models())
{
  const std::size_t n = points.size();
  const double span = end - begin;
  progress.start_step(n, begin, begin + 0.3 * span);
  // The curvature array (constructed by one thread) is made while the
  // neighbour graph is built.
  bool measured = false;
  const Same_side_rows<GeomTraits> same_side(points, reference);
  Neighbor_graph<GeomTraits> graph;
  run_together<ConcurrencyTag>(
    [&] { measured = measure_scale<ConcurrencyTag>(points, adaptive, same_side, progress, graph, p, models); },
    [&] { curvatures.resize(n); });
  if (!measured) return false;
  resolve(p);
  progress.start_step(n, begin + 0.3 * span, begin + 0.95 * span);
  if (!fit_local_jets<ConcurrencyTag>(points, graph, p, reference, progress, curvatures, models))
    return false;
  return progress.report(end);
}

// Phase 1 from resolved parameters: the graph of `p.scale_neighbors`, then
// the jets, as estimate_curvatures() makes them.
template <class ConcurrencyTag, class GeomTraits, class Models = Estimation_models<>>
bool fit_curvatures(const std::vector<typename GeomTraits::Point_3>& points, const Detection_parameters& p,
                    const std::vector<typename GeomTraits::Vector_3>* reference, Progress& progress,
                    std::vector<Principal_curvatures<GeomTraits>>& curvatures, const Models& models = Models())
{
  const std::size_t n = points.size();
  progress.start_step(n, 0.0, 0.3);
  Neighbor_graph<GeomTraits> graph;
  if (!graph.template build<ConcurrencyTag>(points, p.scale_neighbors, progress, models.search)) return false;
  progress.start_step(n, 0.3, 0.95);
  if (!fit_local_jets<ConcurrencyTag>(points, graph, p, reference, progress, curvatures, models))
    return false;
  return progress.report(1.0);
}

} // namespace internal
} // namespace Feature_curves
} // namespace CGAL

#endif // CGAL_FEATURE_CURVES_INTERNAL_CURVATURE_ESTIMATION_H
