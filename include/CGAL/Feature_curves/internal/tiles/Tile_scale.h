// SPDX-License-Identifier: GPL-3.0-or-later
// The scale of a tiled cloud, measured tile by tile: the average spacing
// exactly (each tile's points with the neighbours they have in the whole
// cloud, certified by the halo), the noise approximately (the median fit
// residual at evenly spread samples of each tile instead of the whole
// cloud's samples), and from them every parameter, resolved as
// resolve_detection_parameters() resolves them.
#ifndef CGAL_FEATURE_CURVES_INTERNAL_TILES_TILE_SCALE_H
#define CGAL_FEATURE_CURVES_INTERNAL_TILES_TILE_SCALE_H

#include <CGAL/Feature_curves/Default_parameters.h>
#include <CGAL/Feature_curves/Detection_parameters.h>
#include <CGAL/Feature_curves/internal/Curvature_estimation.h>
#include <CGAL/Feature_curves/internal/Exact_sum.h>
#include <CGAL/Feature_curves/internal/Point_kd_tree.h>
#include <CGAL/Feature_curves/internal/Neighbor_graph.h>
#include <CGAL/Feature_curves/internal/Parallel_blocks.h>
#include <CGAL/Feature_curves/internal/Progress.h>
#include <CGAL/Feature_curves/internal/Resolve_parameters.h>
#include <CGAL/Feature_curves/internal/User_input.h>
#include <CGAL/Feature_curves/internal/tiles/Tile_files.h>
#include <CGAL/Feature_curves/internal/tiles/Tile_points.h>
#include <CGAL/Feature_curves/internal/tiles/Tile_records.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <string>
#include <vector>

namespace CGAL {
namespace Feature_curves {
namespace internal {
namespace tiles {

// The folder of a tiled run, its plan and the layout of its point records.
struct Tile_run_files
{
  std::string folder;
  Tile_plan plan;
  Record_layout layout;

  static Tile_run_files open(const std::string& folder)
  {
    Tile_run_files run;
    run.folder = folder;
    run.plan = Tile_plan::load(run_file(folder, "plan.txt"));
    run.layout.doubles = run.plan.has_normals ? 6 : 3;
    return run;
  }
  std::string file(const char* name) const { return run_file(folder, name); }
  std::string file(const char* name, std::size_t t, const char* extension) const
  {
    return tile_file(folder, name, t, extension);
  }
};

// What the scale step needs besides the plan: k of the first graph (the
// user's k, or the default when the noise chooses it), the first halo
// tried, and one sample of the noise every `sample_step` points.
struct Scale_settings
{
  std::size_t first_k = Default_parameters::number_of_neighbors;
  bool adaptive = true;
  double halo = 0;
  std::uint64_t sample_step = 1;

  void save(const std::string& path) const
  {
    std::ostringstream s;
    s.precision(17);
    s << first_k << ' ' << adaptive << ' ' << halo << ' ' << sample_step << "\n";
    const std::string text = s.str();
    write_file(path, std::vector<char>(text.begin(), text.end()));
  }
  static Scale_settings load(const std::string& path)
  {
    Scale_settings s;
    std::ifstream in(path);
    if (!(in >> s.first_k >> s.adaptive >> s.halo >> s.sample_step))
      throw Tile_file_error("cannot read '" + path + "'");
    return s;
  }
};

// The largest distance from an own point to its k-th neighbour, and
// whether every such neighbourhood lies inside the loaded points (the
// point's clearance exceeds it), so that it is the neighbourhood the whole
// cloud gives.
struct Neighbourhood_check
{
  double largest = 0;
  bool exact = true;
};

inline double distance(const Point_3& a, const Point_3& b) { return std::sqrt(CGAL::to_double((a - b).squared_length())); }

// `k` is the length of the rows the whole cloud would give.
template <class Graph>
Neighbourhood_check check_neighbourhoods(const Tile_points& tp, const Graph& graph, std::size_t k, std::size_t tile)
{
  Neighbourhood_check c;
  if (graph.k() < k) { // fewer points loaded than a row needs
    c.exact = false;
    c.largest = HUGE_VAL;
    return c;
  }
  for (std::size_t i = 0; i < tp.size(); ++i) {
    if (!tp.is_own(i, tile)) continue;
    const double r = distance(tp.points[i], tp.points[graph.neighbors(i)[k - 1]]);
    c.largest = std::max(c.largest, r);
    if (!(r < tp.clearance[i])) c.exact = false;
  }
  return c;
}

// Whether the box `loaded` holds the whole cloud.
inline bool holds_everything(const Box& loaded, const Box& bounds)
{
  return loaded.contains(bounds.lo.data()) && loaded.contains(bounds.hi.data());
}

// The next halo to try after `halo` failed for neighbourhoods up to `largest`.
inline double grown_halo(double halo, double largest, const Box& bounds)
{
  const double h = std::max(2 * halo, 1.5 * largest);
  return std::isfinite(h) ? h : 2 * bounds.diagonal();
}

// The tile's part of the scale: the exact sum of its own points' spacing terms
// (as Neighbor_graph::average_spacing computes them, from their 6 nearest
// neighbours), their number, the noise residuals at its samples (fits to
// their `first_k` nearest neighbours), and the largest distance to the 6th
// neighbour (what the halo of phase 1 starts from).  Only the tile's own
// points are searched, and only 7 neighbours of each but the samples.
struct Scale_part
{
  double points = 0, largest_radius = 0, halo = 0;
  std::vector<double> spacing_partials; // of Exact_sum
  std::vector<double> residuals;
};

// The `k` nearest points of loaded point i, itself first, into `row`.
inline void nearest_row(const Point_kd_tree& tree, const std::vector<Point_3>& points, std::uint32_t i, std::size_t k,
                        std::vector<std::uint32_t>& row)
{
  thread_local std::vector<Point_kd_tree::Neighbor> best;
  thread_local std::vector<std::uint32_t> found;
  const Point_3& q = points[i];
  tree.nearest({q.x(), q.y(), q.z()}, k, best, found);
  row.clear();
  row.push_back(i);
  for (std::size_t j = 0; j < found.size() && row.size() < k; ++j)
    if (found[j] != i) row.push_back(found[j]);
}

// The noise residuals at the samples (own point s * step has row
// sample_rows[s]), as estimate_noise() measures them: the RMS residual of a
// degree-2 fit to the row kept on the point's sheet, scaled for its six
// coefficients.
inline std::vector<double> noise_residuals(const Tile_points& tp, const std::vector<std::uint32_t>& own,
                                           const std::vector<std::vector<std::uint32_t>>& sample_rows,
                                           std::uint64_t step)
{
  std::vector<double> residuals;
  const Same_side_rows<Kernel> same_side(tp.points, tp.normals.empty() ? nullptr : &tp.normals);
  const Fit_settings quadric;
  for (std::size_t s = 0; s < sample_rows.size(); ++s) {
    std::vector<std::uint32_t> scratch;
    std::size_t kept = sample_rows[s].size();
    const std::uint32_t i = own[s * step];
    const std::uint32_t* row = same_side(i, sample_rows[s].data(), kept, scratch);
    if (kept <= 6) continue;
    double residual = -1;
    fit_jet_at<Kernel>(row, tp.points, kept, quadric, &residual);
    if (residual >= 0) residuals.push_back(residual * std::sqrt(double(kept) / double(kept - 6)));
  }
  return residuals;
}

template <class ConcurrencyTag>
void scale_tile(const Tile_run_files& run, std::size_t t)
{
  const Scale_settings settings = Scale_settings::load(run.file("scale_settings.txt"));
  const std::size_t graph_k = std::max<std::size_t>(settings.first_k, 7);
  Scale_part part;
  double halo = settings.halo;
  for (;;) {
    const Tile_points tp = read_tile_points<ConcurrencyTag>(run.folder, run.plan, run.layout, t, halo);
    part.points = double(tp.own);
    part.halo = halo;
    if (tp.own == 0) break;
    const Box loaded = run.plan.tiles[t].expanded(halo);
    const bool everything = holds_everything(loaded, run.plan.bounds);
    // The whole cloud's graph has rows of graph_k (fewer on a tiny cloud);
    // the spacing reads their first 7 points, the noise their first first_k.
    const std::size_t rows = std::min<std::uint64_t>(graph_k, everything ? tp.size() : run.plan.input_points);
    const std::size_t spacing_k = std::min<std::size_t>(7, rows);
    if (tp.size() < rows && !everything) {
      halo = grown_halo(halo, HUGE_VAL, run.plan.bounds);
      continue;
    }
    const Point_kd_tree tree(tp.points, ConcurrencyTag());
    std::vector<std::uint32_t> own;
    for (std::uint32_t i = 0; i < tp.size(); ++i)
      if (tp.is_own(i, t)) own.push_back(i);
    std::vector<double> terms(own.size(), 0), radius(own.size(), 0);
    const std::size_t count = spacing_k - 1;
    auto row_of = [&](std::uint32_t i, std::size_t k, std::vector<std::uint32_t>& row) {
      nearest_row(tree, tp.points, i, k, row);
    };
    for_each_block<ConcurrencyTag>(own.size(), 1024, [&](std::size_t begin, std::size_t end) {
      std::vector<std::uint32_t> row;
      for (std::size_t o = begin; o < end; ++o) {
        const std::uint32_t i = own[o];
        row_of(i, spacing_k, row);
        double sum = 0;
        for (std::size_t j = 1; j <= count; ++j)
          sum += std::sqrt(CGAL::to_double((tp.points[i] - tp.points[row[j]]).squared_length()));
        terms[o] = count >= 1 ? sum / double(count + 1) : 0.0;
        radius[o] = distance(tp.points[i], tp.points[row.back()]);
      }
    });
    bool exact = true;
    for (std::size_t o = 0; o < own.size(); ++o) {
      part.largest_radius = std::max(part.largest_radius, radius[o]);
      if (!(radius[o] < tp.clearance[own[o]])) exact = false;
    }
    // The noise samples need first_k neighbours inside the loaded points too.
    const std::size_t noise_k = std::min(settings.first_k, rows);
    std::vector<std::vector<std::uint32_t>> sample_rows;
    for (std::size_t o = 0; o < own.size() && noise_k > 6; o += settings.sample_step) {
      sample_rows.emplace_back();
      row_of(own[o], noise_k, sample_rows.back());
      if (!(distance(tp.points[own[o]], tp.points[sample_rows.back().back()]) < tp.clearance[own[o]])) exact = false;
    }
    if (!exact && !everything) {
      halo = grown_halo(halo, part.largest_radius * std::sqrt(double(graph_k) / 7.0), run.plan.bounds);
      part.largest_radius = 0;
      continue;
    }
    Exact_sum spacing;
    for (double term : terms) spacing.add(term);
    part.spacing_partials = spacing.partials();
    part.residuals = noise_residuals(tp, own, sample_rows, settings.sample_step);
    break;
  }
  Output_file out(run.file("scale", t, "bin"));
  const std::vector<double> head = {part.points, part.largest_radius, part.halo};
  out.write_vector(head);
  out.write_vector(part.spacing_partials);
  out.write_vector(part.residuals);
  out.commit();
}

inline Scale_part load_scale_part(const Tile_run_files& run, std::size_t t)
{
  Input_file in(run.file("scale", t, "bin"));
  const std::vector<double> head = in.read_vector<double>();
  Scale_part part;
  part.points = head.at(0);
  part.largest_radius = head.at(1);
  part.halo = head.at(2);
  part.spacing_partials = in.read_vector<double>();
  part.residuals = in.read_vector<double>();
  return part;
}

// Every parameter from the tiles' parts and the user's `np`, as
// measure_scale() and resolve_lengths() resolve them on the whole cloud.
template <class NP>
Detection_parameters resolve_tiled_parameters(const Tile_run_files& run, const NP& np)
{
  Detection_parameters p;
  bool adaptive = true;
  resolve_fit(np, p, adaptive);
  const Scale_settings settings = Scale_settings::load(run.file("scale_settings.txt"));
  double points = 0;
  Exact_sum sum;
  std::vector<double> residuals;
  for (std::size_t t = 0; t < run.plan.size(); ++t) {
    const Scale_part part = load_scale_part(run, t);
    points += part.points;
    sum.add_partials(part.spacing_partials);
    residuals.insert(residuals.end(), part.residuals.begin(), part.residuals.end());
  }
  const std::size_t n = std::size_t(points);
  check_enough_points(n, p.degree_fitting);
  p.scale_neighbors = std::min(std::max<std::size_t>(settings.first_k, 7), n);
  p.average_spacing = sum.value() / points;
  p.noise = 0;
  if (std::min(settings.first_k, p.scale_neighbors) > 6 && !residuals.empty()) {
    std::nth_element(residuals.begin(), residuals.begin() + std::ptrdiff_t(residuals.size() / 2), residuals.end());
    p.noise = residuals[residuals.size() / 2];
  }
  p.number_of_neighbors = std::min(adapted_neighbors(adaptive, p.number_of_neighbors, p.noise, p.average_spacing), n);
  resolve_lengths(np, p);
  save_parameters(run.file("parameters.txt"), p);
  return p;
}

} // namespace tiles
} // namespace internal
} // namespace Feature_curves
} // namespace CGAL

#endif // CGAL_FEATURE_CURVES_INTERNAL_TILES_TILE_SCALE_H
