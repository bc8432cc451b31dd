// Tests of tiled_detect_feature_curves() against the phases run on the whole
// cloud with the same parameters: tile borders across a crease, along one
// and through a corner of a cube, tiles by count, an empty tile, the
// orientation of tiles without normals, a graded density (local scales),
// and the refusals (no disk space, no
// points, a bad file), which leave no tile file behind.
#include <CGAL/Feature_curves/IO/Point_stream.h>
#include <CGAL/Feature_curves/chain_feature_curves.h>
#include <CGAL/Feature_curves/compute_principal_curvatures.h>
#include <CGAL/Feature_curves/filter_feature_candidates.h>
#include <CGAL/Feature_curves/grow_feature_curves.h>
#include <CGAL/Feature_curves/resolve_detection_parameters.h>
#include <CGAL/Feature_curves/select_feature_candidates.h>
#include <CGAL/Feature_curves/tiled_detect_feature_curves.h>

#include "synthetic_shapes.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <set>
#include <string>
#include <tuple>
#include <vector>

namespace FC = CGAL::Feature_curves;
namespace fs = std::filesystem;
using namespace feature_curves_testing;

namespace {

typedef FC::Feature_curve_network<Kernel> Network;

std::string temporary(const std::string& name)
{
  return (fs::temp_directory_path() / ("feature_curves_tiles_" + std::to_string(::getpid()) + "_" + name)).string();
}

void write_xyz(const std::string& path, const std::vector<Point_3>& points)
{
  std::ofstream out(path);
  out.precision(17);
  for (const Point_3& p : points) out << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
}

std::vector<Point_3> read_back(const std::string& path)
{
  FC::IO::Point_stream in(path);
  FC::IO::Point_chunk chunk;
  std::vector<Point_3> points;
  while (in.read(chunk, 4096))
    for (std::size_t i = 0; i < chunk.size(); ++i)
      points.emplace_back(chunk.xyz[3 * i], chunk.xyz[3 * i + 1], chunk.xyz[3 * i + 2]);
  return points;
}

// The phases on the whole cloud with the parameters `p`.
struct Whole_run
{
  Network curves;
  std::set<std::tuple<double, double, double, int>> features;
  std::size_t candidates = 0;
};

Whole_run run_whole(const std::vector<Point_3>& points, const FC::Detection_parameters& p)
{
  Whole_run w;
  const auto curvatures = FC::compute_principal_curvatures(points, p);
  const auto candidates = FC::select_feature_candidates(curvatures, p);
  const auto features = FC::filter_feature_candidates(points, curvatures, candidates, p);
  Network grown = FC::grow_feature_curves(points, curvatures, features, p);
  w.curves = FC::chain_feature_curves(points, candidates, std::move(grown), p);
  std::set<std::tuple<double, double, double>> seen;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!seen.insert({points[i].x(), points[i].y(), points[i].z()}).second) continue;
    w.candidates += candidates[i] != FC::Feature_type::NONE;
    if (features[i] != FC::Feature_type::NONE)
      w.features.insert({points[i].x(), points[i].y(), points[i].z(), int(features[i])});
  }
  return w;
}

std::set<std::tuple<double, double, double, int>> tiled_features(const FC::Tiled_detection& run)
{
  std::set<std::tuple<double, double, double, int>> f;
  for (std::size_t t = 0; t < run.size(); ++t) {
    std::vector<FC::internal::tiles::Curvature_record> records;
    FC::internal::tiles::load_filter_part(FC::internal::tiles::Tile_run_files::open(run.directory()), t, &records,
                                          nullptr);
    for (const auto& r : records) f.insert({r.p[0], r.p[1], r.p[2], r.type});
  }
  return f;
}

// The steps one by one (as a driver would), then the whole cloud with the
// parameters they resolved: the same feature points and the same curves, to
// the last bit.
struct Comparison
{
  std::array<std::uint64_t, 4> orientation;
  std::size_t tiles = 0, empty_tiles = 0;
};

Comparison expect_tiled_equals_whole(const std::vector<Point_3>& points, const FC::Tiling_options& options,
                                     const std::string& what)
{
  const std::string input = options.tile_directory + ".xyz";
  write_xyz(input, points);
  const std::vector<Point_3> same = read_back(input);
  Comparison c;
  const FC::Tiled_detection run = FC::Tiled_detection::plan(input, options);
  c.tiles = run.size();
  for (std::size_t t = 0; t < run.size(); ++t) {
    c.empty_tiles += run.tile_size(t) == 0;
    run.sort(t);
  }
  for (std::size_t t = 0; t < run.size(); ++t) run.scale(t);
  const FC::Detection_parameters p = run.resolve();
  for (std::size_t t = 0; t < run.size(); ++t) run.fit(t);
  c.orientation = run.orient();
  for (std::size_t t = 0; t < run.size(); ++t) run.filter(t);
  run.grow();
  for (std::size_t t = 0; t < run.size(); ++t) run.crest(t);
  const Network tiled = run.chain();

  // The parameters resolved from the tiles' parts are the whole cloud's, to
  // the last bit (the spacing is an exact sum, whatever the order of its terms).
  const FC::Detection_parameters q = FC::resolve_detection_parameters(same);
  EXPECT_EQ(p.average_spacing, q.average_spacing) << what;
  EXPECT_EQ(p.neighbor_radius, q.neighbor_radius) << what;
  EXPECT_EQ(p.number_of_neighbors, q.number_of_neighbors) << what;
  EXPECT_EQ(p.ridge_threshold, q.ridge_threshold) << what;
  const Whole_run whole = run_whole(same, p);
  EXPECT_FALSE(whole.curves.polylines.empty()) << what;
  EXPECT_EQ(tiled.statistics.candidates, whole.candidates) << what;
  EXPECT_TRUE(tiled_features(run) == whole.features)
    << what << ": " << tiled_features(run).size() << " feature points against " << whole.features.size();
  EXPECT_TRUE(tiled.polylines == whole.curves.polylines)
    << what << ": " << tiled.size() << " curves against " << whole.curves.size();
  EXPECT_TRUE(tiled.types == whole.curves.types) << what;
  EXPECT_TRUE(tiled.junctions == whole.curves.junctions)
    << what << ": " << tiled.junctions.size() << " junctions against " << whole.curves.junctions.size();
  fs::remove_all(options.tile_directory);
  fs::remove(input);
  return c;
}

TEST(TiledDetection, CubeWithBordersAcrossAlongAndThroughACornerGivesTheWholeCloudsCurves)
{
  FC::Tiling_options options;
  options.tile_directory = temporary("cuts");
  // x = 0.1 crosses the four creases along x; y = 0.97 runs along the
  // creases at y = 1, within their band of candidates; the three planes at
  // 0.97 meet beside the corner (1, 1, 1).
  options.cuts = {std::vector<double>{0.1, 0.97}, std::vector<double>{0.97}, std::vector<double>{0.97}};
  const Comparison c = expect_tiled_equals_whole(sample_cube(60000), options, "cut cube");
  EXPECT_EQ(c.tiles, 12u);
  EXPECT_GT(c.orientation[2], 1000u);
  EXPECT_EQ(c.orientation[3], 0u) << "votes against the chosen orientation";
}

// The cube standing on a corner (its diagonal along z), cut below the
// lowest of its middle vertices: the lower tile holds only faces that face
// down, so its own spanning tree, started from its highest point facing +z,
// orients it inwards; the orientation step must flip it, across the three
// creases that run down to the corner.
TEST(TiledDetection, ATileOrientedInwardsIsFlippedThroughItsHalo)
{
  const Vector_3 e3 = Vector_3(1, 1, 1) / std::sqrt(3.0), e1 = Vector_3(1, -1, 0) / std::sqrt(2.0);
  const Vector_3 e2 = CGAL::cross_product(e3, e1);
  std::vector<Point_3> points;
  for (const Point_3& p : sample_cube(60000, 1.0, 0.0, 11)) {
    const Vector_3 v = p - CGAL::ORIGIN;
    points.emplace_back(v * e1, v * e2, v * e3);
  }
  FC::Tiling_options options;
  options.tile_directory = temporary("corner");
  options.cuts = {std::vector<double>{0.2}, std::vector<double>{}, std::vector<double>{-0.9}};
  const Comparison c = expect_tiled_equals_whole(points, options, "cube on its corner");
  EXPECT_EQ(c.tiles, 4u);
  EXPECT_GT(c.orientation[1], 0u) << "no piece flipped";
  EXPECT_EQ(c.orientation[3], 0u) << "votes against the chosen orientation";
}

TEST(TiledDetection, TilesByCountGiveTheWholeCloudsCurves)
{
  FC::Tiling_options options;
  options.tile_directory = temporary("count");
  options.tile_points = 12000;
  const Comparison c = expect_tiled_equals_whole(sample_cube(60000, 1.0, 0.0, 7), options, "cube by count");
  EXPECT_GE(c.tiles, 5u);
}

// A cube whose density falls sixfold from x = 1 to x = -1, with a little
// noise: each point at its own local scale, whose spacings are medians over
// rows that reach into the neighbouring tiles.
TEST(TiledDetection, GradedDensityGivesTheWholeCloudsLocalScalesAndCurves)
{
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<Point_3> points;
  for (const Point_3& p : sample_cube(90000, 1.0, 0.002, 9))
    if (u(rng) < 1.0 / 6 + (5.0 / 6) * (p.x() + 1) / 2) points.push_back(p);
  // The local scales vary (else the test would not test them).
  const FC::Detection_parameters q = FC::resolve_detection_parameters(points);
  const auto curvatures = FC::compute_principal_curvatures(points, q);
  double lo = HUGE_VAL, hi = 0;
  for (const auto& c : curvatures) lo = std::min(lo, c.local_scale), hi = std::max(hi, c.local_scale);
  EXPECT_LT(lo, 0.8);
  EXPECT_GT(hi, 1.5);
  FC::Tiling_options options;
  options.tile_directory = temporary("graded");
  options.cuts = {std::vector<double>{-0.3, 0.4}, std::vector<double>{0.2}, std::vector<double>{}};
  const Comparison c = expect_tiled_equals_whole(points, options, "graded cube");
  EXPECT_EQ(c.tiles, 6u);
}

TEST(TiledDetection, AnEmptyTileGivesTheWholeCloudsCurves)
{
  FC::Tiling_options options;
  options.tile_directory = temporary("empty");
  // The middle box of the hollow cube holds no point.
  options.cuts = {std::vector<double>{-0.5, 0.5}, std::vector<double>{-0.5, 0.5}, std::vector<double>{-0.5, 0.5}};
  const Comparison c = expect_tiled_equals_whole(sample_cube(30000, 1.0, 0.0, 3), options, "empty tile");
  EXPECT_EQ(c.tiles, 27u);
  EXPECT_GE(c.empty_tiles, 1u);
}

TEST(TiledDetection, OneCallGivesTheStepsCurvesAndRemovesItsFiles)
{
  FC::Tiling_options options;
  options.tile_directory = temporary("one_call");
  options.tile_points = 15000;
  const std::string input = options.tile_directory + ".xyz";
  write_xyz(input, sample_cube(30000, 1.0, 0.0, 5));
  std::vector<double> advancement;
  const Network curves = FC::tiled_detect_feature_curves(
    input, options, CGAL::parameters::callback(std::function<bool(double)>([&](double a) {
      advancement.push_back(a);
      return true;
    })));
  EXPECT_FALSE(curves.polylines.empty());
  EXPECT_FALSE(fs::exists(options.tile_directory));
  ASSERT_FALSE(advancement.empty());
  EXPECT_EQ(advancement.back(), 1.0);
  EXPECT_TRUE(std::is_sorted(advancement.begin(), advancement.end()));
  EXPECT_EQ(curves.statistics.input_points, 30000u);
  fs::remove(input);
}

std::string refusal(const std::function<void()>& f)
{
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

TEST(TiledDetection, NotEnoughDiskIsRefusedBeforeAnyTileFileIsWritten)
{
  FC::Tiling_options options;
  options.tile_directory = temporary("disk");
  const std::string input = options.tile_directory + ".ply";
  {
    std::ofstream out(input, std::ios::binary);
    out << "ply\nformat binary_little_endian 1.0\nelement vertex 100000000000000\nproperty float x\n"
           "property float y\nproperty float z\nend_header\n";
    const float xyz[3] = {0, 0, 0};
    out.write(reinterpret_cast<const char*>(xyz), sizeof xyz);
  }
  const std::string message = refusal([&] { FC::tiled_detect_feature_curves(input, options); });
  EXPECT_NE(message.find("need"), std::string::npos) << message;
  EXPECT_NE(message.find("free"), std::string::npos) << message;
  EXPECT_FALSE(fs::exists(options.tile_directory));
  fs::remove(input);
}

TEST(TiledDetection, BadFilesAreRefusedWithTheirLineAndLeaveNoTileFile)
{
  FC::Tiling_options options;
  options.tile_directory = temporary("bad");
  const std::string input = options.tile_directory + ".xyz";
  {
    std::ofstream out(input);
    out << "0 0 0\n1 0 0\n1 nan 0\n";
  }
  std::string message = refusal([&] { FC::tiled_detect_feature_curves(input, options); });
  EXPECT_NE(message.find("line 3"), std::string::npos) << message;
  EXPECT_FALSE(fs::exists(options.tile_directory));
  {
    std::ofstream out(input);
    out << "# nothing\n";
  }
  message = refusal([&] { FC::tiled_detect_feature_curves(input, options); });
  EXPECT_NE(message.find("no point"), std::string::npos) << message;
  EXPECT_FALSE(fs::exists(options.tile_directory));
  fs::remove(input);
  {
    std::ofstream out(input + ".ply", std::ios::binary);
    out << "ply\nformat binary_little_endian 1.0\nelement vertex 10\nproperty float x\nproperty float y\n"
           "property float z\nend_header\n";
  }
  message = refusal([&] { FC::tiled_detect_feature_curves(input + ".ply", options); });
  EXPECT_NE(message.find("ends after 0 of its 10"), std::string::npos) << message;
  EXPECT_FALSE(fs::exists(options.tile_directory));
  fs::remove(input + ".ply");
}

} // namespace
