// SPDX-License-Identifier: GPL-3.0-or-later
// The detection of a cloud larger than memory, tile by tile from files.
#ifndef CGAL_FEATURE_CURVES_TILED_DETECT_FEATURE_CURVES_H
#define CGAL_FEATURE_CURVES_TILED_DETECT_FEATURE_CURVES_H

#include <CGAL/Feature_curves/Feature_curve_network.h>
#include <CGAL/Feature_curves/IO/Point_stream.h>
#include <CGAL/Feature_curves/Invalid_input_error.h>
#include <CGAL/Feature_curves/Tile_file_error.h>
#include <CGAL/Feature_curves/Oriented_ellipsoid_neighborhood.h>
#include <CGAL/Feature_curves/internal/Point_kd_tree.h>
#include <CGAL/Feature_curves/internal/Resolve_parameters.h>
#include <CGAL/Feature_curves/internal/tiles/Tile_curves.h>
#include <CGAL/Feature_curves/internal/tiles/Tile_filter.h>
#include <CGAL/Feature_curves/internal/tiles/Tile_fit.h>
#include <CGAL/Feature_curves/internal/tiles/Tile_orientation.h>
#include <CGAL/Feature_curves/internal/tiles/Tile_plan.h>
#include <CGAL/Feature_curves/internal/tiles/Tile_scale.h>
#include <CGAL/Feature_curves/parameters.h>

#include <CGAL/tags.h>

#include <array>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <functional>
#include <random>
#include <string>
#include <vector>

namespace CGAL {
namespace Feature_curves {

/*!
  \ingroup PkgFeatureCurvesTiles
  How a tiled run cuts the cloud and where it keeps its files.
*/
struct Tiling_options
{
  /// The folder of the tile files (created if missing).
  std::string tile_directory;
  /// The target number of points of a tile; 0: `default_tile_points`.
  std::uint64_t tile_points = 0;
  /// Cut planes instead, per axis (x, y, z): the tiles are the boxes between them.
  std::array<std::vector<double>, 3> cuts;
  /// Whether the tile files stay after the run (else they are removed, also on failure).
  bool keep_tile_files = false;
  /// Points sampled to place the cuts.
  std::size_t sample_size = std::size_t(1) << 20;
  /// The target by default: phase 1 of a tile of that many points and its
  /// halo takes about 0.3 GB, and smaller tiles than the 4M points tried
  /// first cost less time too (their working set stays in cache; measured in
  /// `benchmark/Feature_curves/results/tiles_results.md`).
  static constexpr std::uint64_t default_tile_points = 1000000;
};

/// \ingroup PkgFeatureCurvesTiles
/// The disk space a tiled run of `points` points needs for its files, in
/// bytes (`with_normals`: the input has normals).
inline std::uint64_t tile_files_bytes(std::uint64_t points, bool with_normals)
{
  const std::uint64_t record = with_normals ? 48 : 24;
  // The unsorted and the sorted points while sorting, and the normals and
  // local spacings of phase 1.
  return points * (2 * record + sizeof(internal::tiles::Normal_record) + sizeof(double)) + (std::uint64_t(64) << 20);
}

namespace internal {
namespace tiles {

// The first streamed pass: the box, the count, a uniform sample (a
// reservoir with a fixed seed), and the number of points the whole cloud has.
struct Survey
{
  Box bounds;
  std::uint64_t points = 0;
  bool has_normals = false;
  std::vector<Coordinates> sample;
};

inline void check_disk_space(const std::string& folder, std::uint64_t points, bool with_normals)
{
  std::error_code error;
  const auto space = std::filesystem::space(folder, error);
  if (error) return;
  const std::uint64_t needed = tile_files_bytes(points, with_normals);
  if (space.available < needed) {
    auto gb = [](std::uint64_t b) {
      std::ostringstream s;
      s.precision(3);
      s << double(b) / 1e9 << " GB";
      return s.str();
    };
    throw Tile_file_error("the tile files of " + std::to_string(points) + " points need " + gb(needed) + " in '" +
                          folder + "', which has " + gb(space.available) +
                          " free: free some space or put the tile files on a larger disk");
  }
}

inline Survey survey(const std::string& path, const std::string& folder, std::size_t sample_size)
{
  IO::Point_stream in(path);
  Survey s;
  s.has_normals = in.has_normals();
  if (in.expected_size() > 0) check_disk_space(folder, in.expected_size(), s.has_normals);
  std::mt19937_64 random(42);
  IO::Point_chunk chunk;
  while (in.read(chunk, 1 << 16)) {
    for (std::size_t i = 0; i < chunk.size(); ++i, ++s.points) {
      const double* p = &chunk.xyz[3 * i];
      if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
        throw Invalid_input_error("input point " + std::to_string(s.points) +
                                  " has a non-finite coordinate (NaN or infinity)");
      s.bounds.add(p);
      const Coordinates c = {p[0], p[1], p[2]};
      if (s.sample.size() < sample_size) s.sample.push_back(c);
      else {
        const std::uint64_t j = random() % (s.points + 1);
        if (j < sample_size) s.sample[std::size_t(j)] = c;
      }
    }
  }
  if (s.points == 0) throw Invalid_input_error("'" + path + "' holds no point");
  check_disk_space(folder, s.points, s.has_normals);
  return s;
}

// The first halo of the scale step: twice the median distance to the k-th
// neighbour in the sample, scaled to the density of the cloud (as on a
// surface, by the square root of the ratio of the counts); the scale step
// grows it where it falls short.
inline double first_halo(const Survey& s, std::size_t k)
{
  std::vector<Point_3> sample;
  for (const Coordinates& c : s.sample) sample.emplace_back(c[0], c[1], c[2]);
  if (sample.size() <= k) return 0.01 * s.bounds.diagonal();
  const Point_kd_tree tree(sample, CGAL::Sequential_tag());
  std::vector<Point_kd_tree::Neighbor> best;
  std::vector<std::uint32_t> found;
  std::vector<double> radii;
  const std::size_t step = std::max<std::size_t>(1, sample.size() / 2000);
  for (std::size_t i = 0; i < sample.size(); i += step) {
    tree.nearest({sample[i].x(), sample[i].y(), sample[i].z()}, k + 1, best, found);
    radii.push_back(std::sqrt(CGAL::to_double((sample[found.back()] - sample[i]).squared_length())));
  }
  std::nth_element(radii.begin(), radii.begin() + std::ptrdiff_t(radii.size() / 2), radii.end());
  return 2 * radii[radii.size() / 2] * std::sqrt(double(sample.size()) / double(s.points));
}

} // namespace tiles
} // namespace internal

/*!
  \ingroup PkgFeatureCurvesTiles
  The steps of a tiled detection, for a driver that runs the tile steps
  where it likes (one after the other, or on the workers of a cluster that
  share the tile folder) and the others on one machine, in this order:

  | Step | Where | What |
  |---|---|---|
  | `plan()` | once | streams the input twice: its box and a sample, then the points binned into one file per tile |
  | `sort(t)` | each tile | the tile's file grouped by blocks, so that halos read only what they need |
  | `scale(t)` | each tile | the tile's share of the average spacing and its noise samples |
  | `resolve(np)` | once | every parameter, as `resolve_detection_parameters()` resolves them |
  | `fit(t)` | each tile | phase 1 on the tile and its halo |
  | `orient()` | once | one sign for each piece of each tile's orientation |
  | `filter(t)` | each tile | phase 2 on the tile's candidates |
  | `grow()` | once | phase 3's curves through the feature points of all tiles |
  | `crest(t)` | each tile | the vertices in the tile placed on the crest |
  | `chain()` | once | phase 4; returns the curves |

  Each step reads what the earlier ones wrote in the tile folder and writes
  its own files under temporary names renamed into place, so that a step
  that dies may be run again.  `doc/Feature_curves/tiles.md` explains the
  halos and the guarantees.
*/
class Tiled_detection
{
public:
  /// Streams `input` (`.xyz`, `.pwn` or `.ply`, see `IO::Point_stream`) into
  /// the tile files of `options.tile_directory`.  `np`: `number_of_neighbors`
  /// (the k of the first graph), as in `detect_feature_curves()`.
  /// \throws IO::Read_error on a bad file, Invalid_input_error on an empty
  /// cloud or non-finite coordinates or not enough disk space (checked
  /// before any tile file is written).
  template <class NP = CGAL::parameters::Default_named_parameters>
  static Tiled_detection plan(const std::string& input, const Tiling_options& options,
                              const NP& np = CGAL::parameters::default_values())
  {
    using namespace internal::tiles;
    namespace fs = std::filesystem;
    fs::create_directories(options.tile_directory);
    const Survey s = survey(input, options.tile_directory, options.sample_size);
    const std::uint64_t target = options.tile_points > 0 ? options.tile_points : Tiling_options::default_tile_points;
    const bool by_cuts = !options.cuts[0].empty() || !options.cuts[1].empty() || !options.cuts[2].empty();
    Tile_plan plan = by_cuts ? Tile_plan::from_cuts(s.bounds, options.cuts)
                             : Tile_plan::from_sample(s.bounds, s.sample, s.points, target);
    plan.has_normals = s.has_normals;
    plan.input_points = s.points;
    Record_layout layout;
    layout.doubles = s.has_normals ? 6 : 3;
    {
      Tile_binner binner(options.tile_directory, plan, layout);
      IO::Point_stream in(input);
      IO::Point_chunk chunk;
      while (in.read(chunk, 1 << 16))
        for (std::size_t i = 0; i < chunk.size(); ++i)
          binner.add(&chunk.xyz[3 * i], s.has_normals ? &chunk.normals[3 * i] : nullptr);
      plan.counts = binner.commit();
    }
    plan.save(run_file(options.tile_directory, "plan.txt"));
    Scale_settings settings;
    settings.adaptive = !internal::parameter_given(np, internal_np::number_of_neighbors);
    if (!settings.adaptive) {
      Detection_parameters p;
      bool adaptive = true;
      internal::resolve_fit(np, p, adaptive);
      settings.first_k = p.number_of_neighbors;
    }
    settings.halo = first_halo(s, std::max<std::size_t>(settings.first_k, 7));
    settings.sample_step = std::max<std::uint64_t>(1, s.points / 4000);
    settings.save(run_file(options.tile_directory, "scale_settings.txt"));
    return Tiled_detection(options.tile_directory);
  }

  /// Opens the tile folder of an earlier `plan()`.
  explicit Tiled_detection(const std::string& tile_directory)
    : m_run(internal::tiles::Tile_run_files::open(tile_directory))
  {}

  /// The number of tiles.
  std::size_t size() const { return m_run.plan.size(); }
  /// The number of input points of tile `t`.
  std::uint64_t tile_size(std::size_t t) const { return m_run.plan.counts.at(t); }
  /// The number of input points.
  std::uint64_t input_size() const { return m_run.plan.input_points; }

  /// Groups tile `t`'s file by blocks.
  void sort(std::size_t t) const { internal::tiles::sort_tile_file(m_run.folder, m_run.plan, m_run.layout, t); }
  /// Tile `t`'s share of the scale.
  template <class ConcurrencyTag = CGAL::Parallel_if_available_tag>
  void scale(std::size_t t) const { internal::tiles::scale_tile<ConcurrencyTag>(m_run, t); }
  /// Every parameter from the shares of the scale and `np` (the named
  /// parameters of `detect_feature_curves()`).
  template <class NP = CGAL::parameters::Default_named_parameters>
  Detection_parameters resolve(const NP& np = CGAL::parameters::default_values()) const
  {
    return internal::tiles::resolve_tiled_parameters(m_run, np);
  }
  /// Uses `parameters` instead of resolving them (they must suit this cloud).
  void use_parameters(const Detection_parameters& parameters) const
  {
    internal::tiles::save_parameters(m_run.file("parameters.txt"), parameters);
  }
  /// Phase 1 on tile `t` and its halo.
  template <class ConcurrencyTag = CGAL::Parallel_if_available_tag>
  void fit(std::size_t t) const { internal::tiles::fit_tile<ConcurrencyTag>(m_run, t); }
  /// The signs of the tiles' orientations; returns (pieces, flipped, votes, votes against).
  std::array<std::uint64_t, 4> orient() const
  {
    const auto s = internal::tiles::orient_tiles(m_run, parameters());
    return {s.pieces, s.flipped, s.votes, s.votes_against};
  }
  /// Phase 2 on tile `t`'s candidates with `policy` (a `CorrelationNeighborhood`
  /// whose balls are at most `correlation_radius` wide).
  template <class ConcurrencyTag = CGAL::Parallel_if_available_tag, class Policy = Oriented_ellipsoid_neighborhood>
  void filter(std::size_t t, const Policy& policy = Policy()) const
  {
    internal::tiles::filter_tile<ConcurrencyTag>(m_run, t, policy);
  }
  /// Phase 3's growing on all tiles' feature points.
  template <class ConcurrencyTag = CGAL::Parallel_if_available_tag>
  void grow() const
  {
    internal::tiles::grow_tiled<ConcurrencyTag>(m_run);
  }
  /// The vertices in tile `t` placed on the crest.
  template <class ConcurrencyTag = CGAL::Parallel_if_available_tag>
  void crest(std::size_t t) const { internal::tiles::crest_tile<ConcurrencyTag>(m_run, t); }
  /// Phase 4: the curves.
  template <class ConcurrencyTag = CGAL::Parallel_if_available_tag>
  Feature_curve_network<CGAL::Exact_predicates_inexact_constructions_kernel> chain() const
  {
    auto curves = internal::tiles::chain_tiled<ConcurrencyTag>(m_run);
    Detection_statistics& s = curves.statistics;
    s.input_points = m_run.plan.input_points;
    for (std::size_t t = 0; t < size(); ++t) s.distinct_points += std::size_t(internal::tiles::load_scale_part(m_run, t).points);
    return curves;
  }
  /// The parameters that `resolve()` or `use_parameters()` saved.
  Detection_parameters parameters() const { return internal::tiles::load_parameters(m_run.file("parameters.txt")); }
  /// The folder of the tile files.
  const std::string& directory() const { return m_run.folder; }

private:
  internal::tiles::Tile_run_files m_run;
};

namespace internal {
namespace tiles {

// Removes the files of a tiled run when it ends, unless they are to stay.
class Tile_folder_guard
{
public:
  Tile_folder_guard(const std::string& folder, bool keep) : m_folder(folder), m_keep(keep)
  {
    std::error_code e;
    m_created = !std::filesystem::exists(folder, e);
  }
  ~Tile_folder_guard()
  {
    if (m_keep) return;
    std::error_code e;
    if (m_created) {
      std::filesystem::remove_all(m_folder, e);
      return;
    }
    for (const auto& entry : std::filesystem::directory_iterator(m_folder, e)) {
      const std::string name = entry.path().filename().string();
      for (const char* prefix : {"unsorted_", "tile_", "scale", "fit_", "orient_", "filter_", "crest_", "grown.bin",
                                 "plan.txt", "parameters.txt", "candidate_boxes.bin"})
        if (name.rfind(prefix, 0) == 0) {
          std::filesystem::remove(entry.path(), e);
          break;
        }
    }
  }

private:
  std::string m_folder;
  bool m_keep, m_created = false;
};

} // namespace tiles
} // namespace internal

/*!
  \ingroup PkgFeatureCurvesAlgorithms
  Detects the feature curves of the points of the file `input`, read and
  processed tile by tile, so that memory follows the size of a tile, not of
  the cloud: the steps of `Tiled_detection` one after the other.  The curves
  are those of `detect_feature_curves()` with the same parameters, to the
  last bit, wherever the orientation of the normals agrees on the whole
  cloud and its tiles (see `doc/Feature_curves/tiles.md`).

  \param input a `.xyz`, `.pwn` or `.ply` file
  \param options the tile folder and size
  \param np the named parameters of `detect_feature_curves()` (without the
  output property maps); `callback` is told the advancement over the tiles,
  and returning `false` stops the run (the result then has
  `statistics.interrupted` set).
  \throws IO::Read_error, Invalid_input_error as `Tiled_detection::plan()`.
*/
template <class ConcurrencyTag = CGAL::Parallel_if_available_tag,
          class NP = CGAL::parameters::Default_named_parameters>
Feature_curve_network<CGAL::Exact_predicates_inexact_constructions_kernel>
tiled_detect_feature_curves(const std::string& input, const Tiling_options& options,
                            const NP& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  const internal::tiles::Tile_folder_guard guard(options.tile_directory, options.keep_tile_files);
  const std::function<bool(double)> callback = internal::callback_of(np);
  const auto policy = choose_parameter(get_parameter(np, internal_np::neighborhood_policy),
                                       Oriented_ellipsoid_neighborhood());
  Feature_curve_network<CGAL::Exact_predicates_inexact_constructions_kernel> interrupted;
  interrupted.statistics.interrupted = true;
  auto start = std::chrono::steady_clock::now();
  auto lap = [&](int phase) {
    const auto now = std::chrono::steady_clock::now();
    const double s = std::chrono::duration<double>(now - start).count();
    start = now;
    return std::make_pair(phase, s);
  };
  double phase_seconds[4] = {0, 0, 0, 0};
  const Tiled_detection run = Tiled_detection::plan(input, options, np);
  const double steps = 5.0 * double(run.size()) + 1;
  double done = 1;
  auto advance = [&] { return !callback || callback(std::min(1.0, ++done / steps)); };
  // The advancement: one step for the plan, then one per tile and per-tile step.
  for (std::size_t t = 0; t < run.size(); ++t) {
    run.sort(t);
    if (!advance()) return interrupted;
  }
  for (std::size_t t = 0; t < run.size(); ++t) {
    run.scale<ConcurrencyTag>(t);
    if (!advance()) return interrupted;
  }
  run.resolve(np);
  for (std::size_t t = 0; t < run.size(); ++t) {
    run.fit<ConcurrencyTag>(t);
    if (!advance()) return interrupted;
  }
  phase_seconds[0] += lap(0).second;
  run.orient();
  for (std::size_t t = 0; t < run.size(); ++t) {
    run.filter<ConcurrencyTag>(t, policy);
    if (!advance()) return interrupted;
  }
  phase_seconds[1] += lap(1).second;
  run.grow<ConcurrencyTag>();
  for (std::size_t t = 0; t < run.size(); ++t) {
    run.crest<ConcurrencyTag>(t);
    if (!advance()) return interrupted;
  }
  phase_seconds[2] += lap(2).second;
  Feature_curve_network<CGAL::Exact_predicates_inexact_constructions_kernel> curves = run.chain<ConcurrencyTag>();
  phase_seconds[3] += lap(3).second;
  for (int i = 0; i < 4; ++i) curves.statistics.phase_seconds[i] = phase_seconds[i];
  if (callback) callback(1.0);
  return curves;
}

} // namespace Feature_curves
} // namespace CGAL

#endif // CGAL_FEATURE_CURVES_TILED_DETECT_FEATURE_CURVES_H
