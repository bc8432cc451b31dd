// tiles_benchmark: the figures of the tiled run (scripts/run_tiles.sh).
//
//   tiles_benchmark compare CLOUD.ply TILE_DIR [TILE_POINTS]
//     the tiled steps, then the phases on the whole cloud in memory with the
//     parameters the tiles resolved: feature points and candidates compared
//     one by one, F1 at 1 s between the two sets of curves (each resampled
//     every s/4), junctions matched within 1 s, and the time of each.
//   tiles_benchmark halos TILE_DIR
//     per tile of a kept tile folder (--keep-tiles): its own points, the
//     halo of phase 1 (in spacings) and the points it loaded with it.
//   tiles_benchmark score CURVES.polylines.txt SPACING MESH.off
//     F1 at 1, 2 and 4 s of the curves against the creases of the fandisk
//     mesh (the truth of evaluate_accuracy, its ignored creases left out).
#include <CGAL/Feature_curves/IO/Point_stream.h>
#include <CGAL/Feature_curves/IO/read_polylines.h>
#include <CGAL/Feature_curves/chain_feature_curves.h>
#include <CGAL/Feature_curves/compute_principal_curvatures.h>
#include <CGAL/Feature_curves/filter_feature_candidates.h>
#include <CGAL/Feature_curves/grow_feature_curves.h>
#include <CGAL/Feature_curves/select_feature_candidates.h>
#include <CGAL/Feature_curves/tiled_detect_feature_curves.h>

#include "evaluation/metrics.h"
#include "evaluation/shapes.h"

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <set>
#include <string>
#include <tuple>
#include <vector>

namespace FC = CGAL::Feature_curves;
namespace E = feature_curves_evaluation;
typedef E::Kernel Kernel;
typedef Kernel::Point_3 Point_3;
typedef FC::Feature_curve_network<Kernel> Network;
typedef std::set<std::tuple<double, double, double, int>> Labelled_points;

namespace {

double since(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

std::vector<Point_3> read_cloud(const std::string& path)
{
  FC::IO::Point_stream in(path);
  FC::IO::Point_chunk chunk;
  std::vector<Point_3> points;
  if (in.expected_size()) points.reserve(in.expected_size());
  while (in.read(chunk, 1 << 16))
    for (std::size_t i = 0; i < chunk.size(); ++i)
      points.emplace_back(chunk.xyz[3 * i], chunk.xyz[3 * i + 1], chunk.xyz[3 * i + 2]);
  return points;
}

int compare(const std::string& cloud, const std::string& folder, std::uint64_t tile_points)
{
  FC::Tiling_options options;
  options.tile_directory = folder;
  options.tile_points = tile_points;
  auto start = std::chrono::steady_clock::now();
  const FC::Tiled_detection run = FC::Tiled_detection::plan(cloud, options);
  for (std::size_t t = 0; t < run.size(); ++t) run.sort(t);
  for (std::size_t t = 0; t < run.size(); ++t) run.scale(t);
  const FC::Detection_parameters p = run.resolve();
  for (std::size_t t = 0; t < run.size(); ++t) run.fit(t);
  const auto orientation = run.orient();
  for (std::size_t t = 0; t < run.size(); ++t) run.filter(t);
  run.grow();
  for (std::size_t t = 0; t < run.size(); ++t) run.crest(t);
  const Network tiled = run.chain();
  const double tiled_seconds = since(start);
  Labelled_points tiled_features;
  {
    const auto files = FC::internal::tiles::Tile_run_files::open(folder);
    for (std::size_t t = 0; t < run.size(); ++t) {
      std::vector<FC::internal::tiles::Curvature_record> records;
      FC::internal::tiles::load_filter_part(files, t, &records, nullptr);
      for (const auto& r : records) tiled_features.insert({r.p[0], r.p[1], r.p[2], r.type});
    }
  }
  std::filesystem::remove_all(folder);

  start = std::chrono::steady_clock::now();
  const std::vector<Point_3> points = read_cloud(cloud);
  const auto curvatures = FC::compute_principal_curvatures(points, p);
  const auto candidates = FC::select_feature_candidates(curvatures, p);
  const auto features = FC::filter_feature_candidates(points, curvatures, candidates, p);
  Network grown = FC::grow_feature_curves(points, curvatures, features, p);
  const Network whole = FC::chain_feature_curves(points, candidates, std::move(grown), p);
  const double whole_seconds = since(start);
  Labelled_points whole_features;
  std::size_t whole_candidates = 0;
  {
    std::set<std::tuple<double, double, double>> seen;
    for (std::size_t i = 0; i < points.size(); ++i) {
      if (!seen.insert({points[i].x(), points[i].y(), points[i].z()}).second) continue;
      whole_candidates += candidates[i] != FC::Feature_type::NONE;
      if (features[i] != FC::Feature_type::NONE)
        whole_features.insert({points[i].x(), points[i].y(), points[i].z(), int(features[i])});
    }
  }

  std::size_t common = 0;
  for (const auto& f : tiled_features) common += whole_features.count(f);
  const double s = p.average_spacing;
  const E::Sample_set a = E::sample_polylines(whole.polylines, whole.types, s / 4);
  const E::Sample_set b = E::sample_polylines(tiled.polylines, tiled.types, s / 4);
  const E::Curve_scores scores = E::score_curves(b, a, s, {1.0});
  const E::Junction_scores junctions = E::score_junctions(tiled.junctions, whole.junctions, 1.0 * s);
  std::cout.precision(6);
  std::cout << "points " << points.size() << " tiles " << run.size() << " spacing " << s << "\n"
            << "seconds tiled " << tiled_seconds << " whole " << whole_seconds << "\n"
            << "orientation pieces " << orientation[0] << " flipped " << orientation[1] << " votes " << orientation[2]
            << " against " << orientation[3] << "\n"
            << "candidates tiled " << tiled.statistics.candidates << " whole " << whole_candidates << "\n"
            << "feature_points tiled " << tiled_features.size() << " whole " << whole_features.size() << " common "
            << common << "\n"
            << "curves tiled " << tiled.size() << " whole " << whole.size() << " identical "
            << (tiled.polylines == whole.polylines && tiled.types == whole.types) << "\n"
            << "f1_at_1s " << scores.f1[0] << " precision " << scores.precision[0] << " recall " << scores.recall[0]
            << "\n"
            << "junctions tiled " << tiled.junctions.size() << " whole " << whole.junctions.size()
            << " matched_within_1s " << junctions.matched << " identical " << (tiled.junctions == whole.junctions)
            << "\n";
  return 0;
}

int halos(const std::string& folder)
{
  namespace T = FC::internal::tiles;
  const T::Tile_run_files run = T::Tile_run_files::open(folder);
  const double s = T::load_parameters(run.file("parameters.txt")).average_spacing;
  double own = 0, loaded = 0;
  std::cout << "tile own_points halo_in_s loaded_points\n";
  for (std::size_t t = 0; t < run.plan.size(); ++t) {
    const double halo = T::load_fit_part(run, t, true).halo;
    const T::Tile_points tp = T::read_tile_points<CGAL::Sequential_tag>(run.folder, run.plan, run.layout, t, halo);
    std::cout << t << ' ' << tp.own << ' ' << halo / s << ' ' << tp.size() << "\n";
    own += double(tp.own);
    loaded += double(tp.size());
  }
  std::cout << "halo_overhead " << loaded / own - 1 << "\n";
  return 0;
}

int score(const std::string& curves_file, double s, const std::string& mesh)
{
  std::ifstream in(curves_file);
  std::vector<std::vector<Point_3>> polylines;
  if (!FC::IO::read_polylines(in, polylines)) {
    std::cerr << "tiles_benchmark: cannot read " << curves_file << "\n";
    return 1;
  }
  const E::Shape shape = E::fandisk(mesh, 1000);
  const E::Sample_set truth = E::sample_polylines(shape.truth.curves, shape.truth.types, s / 4);
  const E::Sample_set ignored = E::sample_polylines(shape.ignored, {}, s / 4);
  const E::Nearest_sample to_ignored(ignored), to_truth(truth);
  const double reach = E::default_tolerances().back() * s;
  const E::Scoring_region region = [&](const Point_3& q) {
    const double d = to_ignored(q).distance;
    return !(d <= reach && d < to_truth(q).distance);
  };
  const E::Sample_set detected = E::sample_polylines(polylines, {}, s / 4);
  const E::Curve_scores scores = E::score_curves(detected, truth, s, E::default_tolerances(), region);
  std::cout.precision(4);
  std::cout << "curves " << polylines.size() << " spacing " << s;
  for (std::size_t i = 0; i < scores.tolerances.size(); ++i)
    std::cout << " f1_at_" << scores.tolerances[i] << "s " << scores.f1[i];
  std::cout << "\n";
  return 0;
}

} // namespace

int main(int argc, char* argv[])
{
  const std::vector<std::string> a(argv + 1, argv + argc);
  try {
    if (a.size() >= 3 && a[0] == "compare")
      return compare(a[1], a[2], a.size() > 3 ? std::strtoull(a[3].c_str(), nullptr, 10) : 0);
    if (a.size() == 2 && a[0] == "halos") return halos(a[1]);
    if (a.size() == 4 && a[0] == "score") return score(a[1], std::strtod(a[2].c_str(), nullptr), a[3]);
  } catch (const std::exception& e) {
    std::cerr << "tiles_benchmark: " << e.what() << "\n";
    return 1;
  }
  std::cerr << "usage: tiles_benchmark compare CLOUD.ply TILE_DIR [TILE_POINTS]\n"
               "       tiles_benchmark halos TILE_DIR\n"
               "       tiles_benchmark score CURVES.polylines.txt SPACING MESH.off\n";
  return 1;
}
