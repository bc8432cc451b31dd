// Tests of the headers of the feature_curves tool that the end-to-end tests
// see only from outside: the atomic output files, the writers, the point
// phases, the progress bar, the picture, and the options of the outputs.
#include "Input.h"
#include "Options.h"
#include "Output.h"
#include "Progress_bar.h"
#include "Render.h"

#include <gtest/gtest.h>

#include <sys/stat.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace {

using namespace feature_curves_tool;
namespace fs = std::filesystem;
typedef std::vector<std::vector<Point_3>> Polylines;

// A fresh folder for the files of one test.
fs::path test_folder(const std::string& name)
{
  const fs::path folder = fs::temp_directory_path() / ("feature_curves_tool_test_" + name);
  fs::remove_all(folder);
  fs::create_directories(folder);
  return folder;
}

std::string read_file(const fs::path& path)
{
  std::ifstream is(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(is)), std::istreambuf_iterator<char>());
}

std::size_t temporaries_in(const fs::path& folder)
{
  std::size_t n = 0;
  for (const auto& entry : fs::directory_iterator(folder))
    n += entry.path().filename().string().find(".tmp-") != std::string::npos;
  return n;
}

std::string usage_error(const std::function<void()>& f)
{
  try {
    f();
  } catch (const Usage_error& e) {
    return e.what();
  }
  return "";
}

// ---------------------------------------------------------------- Atomic_output

TEST(AtomicOutput, CommitReplacesTheFileAtOnce)
{
  const fs::path folder = test_folder("commit");
  const fs::path target = folder / "out.txt";
  std::ofstream(target) << "old\n";
  {
    Atomic_output out(target.string());
    EXPECT_EQ(fs::path(out.temporary_path()).parent_path(), folder); // same folder: rename is atomic
    EXPECT_EQ(temporaries_in(folder), 1u);
    out.stream() << "new\n";
    out.close();
    EXPECT_EQ(read_file(target), "old\n"); // untouched until the commit
    out.commit();
  }
  EXPECT_EQ(read_file(target), "new\n");
  EXPECT_EQ(temporaries_in(folder), 0u);
}

TEST(AtomicOutput, WithoutCommitNothingChanges)
{
  const fs::path folder = test_folder("no_commit");
  const fs::path existing = folder / "existing.txt", fresh = folder / "fresh.txt";
  std::ofstream(existing) << "old\n";
  {
    Atomic_output a(existing.string()), b(fresh.string());
    a.stream() << "half a fi";
    b.stream() << "half a fi";
    // destroyed as by an exception thrown before the commit
  }
  EXPECT_EQ(read_file(existing), "old\n");
  EXPECT_FALSE(fs::exists(fresh));
  EXPECT_EQ(temporaries_in(folder), 0u);
}

TEST(AtomicOutput, RefusesFoldersAndMissingFolders)
{
  const fs::path folder = test_folder("refuses");
  EXPECT_THROW(Atomic_output(folder.string()), Output_error);
  EXPECT_THROW(Atomic_output((folder / "missing" / "x.txt").string()), Output_error);
  try {
    Atomic_output out((folder / "missing" / "x.txt").string());
  } catch (const Output_error& e) {
    EXPECT_NE(std::string(e.what()).find("cannot write '"), std::string::npos) << e.what();
  }
  EXPECT_EQ(temporaries_in(folder), 0u);
}

TEST(AtomicOutput, ModesOfNewAndReplacedFiles)
{
  const fs::path folder = test_folder("modes");
  const mode_t mask = ::umask(022);
  {
    Atomic_output out((folder / "new.txt").string());
    out.commit();
  }
  ::umask(mask);
  struct stat s;
  ASSERT_EQ(::stat((folder / "new.txt").c_str(), &s), 0);
  EXPECT_EQ(s.st_mode & 0777, 0644u); // not mkstemp's 0600

  const fs::path kept = folder / "kept.txt";
  std::ofstream(kept) << "x";
  ::chmod(kept.c_str(), 0640);
  {
    Atomic_output out(kept.string());
    out.stream() << "y";
    out.commit();
  }
  ASSERT_EQ(::stat(kept.c_str(), &s), 0);
  EXPECT_EQ(s.st_mode & 0777, 0640u);
}

// ---------------------------------------------------------------- curve files

// Two ridges meeting at (1, 0, 0), a closed valley.
void sample_curves(Polylines& polylines, std::vector<fc::Feature_type>& types)
{
  polylines = {{Point_3(0, 0, 0), Point_3(0.5, 0, 0), Point_3(1, 0, 0)},
               {Point_3(1, 0, 0), Point_3(1, 1, 0)},
               {Point_3(0, 0, 5), Point_3(1, 0, 5), Point_3(0, 1, 5), Point_3(0, 0, 5)}};
  types = {fc::Feature_type::RIDGE, fc::Feature_type::RIDGE, fc::Feature_type::VALLEY};
}

TEST(CurveGraph, SharedEndsAreOneVertex)
{
  Polylines polylines;
  std::vector<fc::Feature_type> types;
  sample_curves(polylines, types);
  const Curve_graph graph(polylines, types);
  EXPECT_EQ(graph.vertices.size(), 7u); // 3 + 1 + 3: the junction and the closing point shared
  EXPECT_EQ(graph.curves[0].back(), graph.curves[1].front());
  EXPECT_EQ(graph.curves[2].front(), graph.curves[2].back());
  EXPECT_EQ(graph.number_of_edges(), 2u + 1u + 3u);
  EXPECT_EQ(graph.vertex_types[graph.curves[2][1]], fc::Feature_type::VALLEY);
}

TEST(CurvesPly, AsciiHeaderAndElements)
{
  Polylines polylines;
  std::vector<fc::Feature_type> types;
  sample_curves(polylines, types);
  std::ostringstream os;
  write_curves_ply(os, polylines, types, false);
  const std::string text = os.str();
  EXPECT_EQ(text.find("ply\nformat ascii 1.0\n"), 0u);
  EXPECT_NE(text.find("element vertex 7\n"), std::string::npos);
  EXPECT_NE(text.find("element edge 6\n"), std::string::npos);
  std::istringstream is(text.substr(text.find("end_header\n") + 11));
  std::string line;
  std::vector<std::string> lines;
  while (std::getline(is, line)) lines.push_back(line);
  ASSERT_EQ(lines.size(), 7u + 6u);
  EXPECT_EQ(lines[0], "0 0 0 200 30 30");
  EXPECT_EQ(lines[7], "0 1 200 30 30 0 1");  // first edge of curve 0, a ridge
  EXPECT_EQ(lines[9], "2 3 200 30 30 1 1");  // curve 1 starts at the shared vertex 2
  EXPECT_EQ(lines[12], "6 4 30 80 210 2 2"); // the valley closes on its first vertex
}

TEST(CurvesPly, BinaryBodySize)
{
  Polylines polylines;
  std::vector<fc::Feature_type> types;
  sample_curves(polylines, types);
  std::ostringstream os;
  write_curves_ply(os, polylines, types, true);
  const std::string text = os.str();
  EXPECT_EQ(text.find("ply\nformat binary_little_endian 1.0\n"), 0u);
  const std::size_t body = text.size() - (text.find("end_header\n") + 11);
  EXPECT_EQ(body, 7u * (3 * 8 + 3) + 6u * (4 + 4 + 3 + 4 + 1));
  // The first vertex's x, little-endian double 0; the first edge's vertex2 is 1.
  const std::size_t edges = text.size() - 6 * 16;
  EXPECT_EQ(text[edges + 4], char(1));
  EXPECT_EQ(text[edges + 5], char(0));
}

TEST(CurvesObj, LinesInGroups)
{
  Polylines polylines;
  std::vector<fc::Feature_type> types;
  sample_curves(polylines, types);
  std::ostringstream os;
  write_curves_obj(os, polylines, types);
  const std::string text = os.str();
  std::size_t v = 0;
  std::istringstream is(text);
  std::string line;
  std::vector<std::string> others;
  while (std::getline(is, line)) {
    if (line.compare(0, 2, "v ") == 0) ++v;
    else if (line[0] != '#') others.push_back(line);
  }
  EXPECT_EQ(v, 7u);
  const std::vector<std::string> expected = {"g ridges", "l 1 2 3", "l 3 4", "g valleys", "l 5 6 7 5"};
  EXPECT_EQ(others, expected);
}

TEST(Types, WrittenAndReadBack)
{
  const fs::path folder = test_folder("types");
  const std::vector<fc::Feature_type> types = {fc::Feature_type::RIDGE, fc::Feature_type::VALLEY};
  {
    std::ofstream os(folder / "t.types");
    write_types(os, types);
  }
  EXPECT_EQ(read_file(folder / "t.types"), "ridge\nvalley\n");
  EXPECT_EQ(read_types((folder / "t.types").string(), 2), types);
  std::ofstream(folder / "bad.types") << "ridge\n\n  valley  \nedge\n";
  try {
    read_types((folder / "bad.types").string(), 3);
    ADD_FAILURE() << "no error";
  } catch (const Input_error& e) {
    EXPECT_NE(std::string(e.what()).find("line 4: 'edge' is not a type"), std::string::npos) << e.what();
  }
  EXPECT_THROW(read_types((folder / "t.types").string(), 3), Input_error);
  EXPECT_THROW(read_types((folder / "missing.types").string(), 0), Input_error);
}

// ---------------------------------------------------------------- point phases

TEST(PointPhases, ClassifiedByLabelsAndDistance)
{
  Point_set points;
  const std::vector<Point_3> at = {Point_3(0, 0.5, 0),  // ridge feature point 0.5 from the ridge: on it
                                   Point_3(5, 2, 0),    // ridge feature point 2 away: not on it
                                   Point_3(5, 0.1, 0),  // valley feature point beside the ridge: not on it
                                   Point_3(3, 0, 0),    // ridge candidate that phase 2 rejected
                                   Point_3(9, 9, 9)};   // nothing
  for (const Point_3& p : at) points.insert(p);
  const auto R = fc::Feature_type::RIDGE, V = fc::Feature_type::VALLEY, N = fc::Feature_type::NONE;
  const std::vector<fc::Feature_type> candidates = {R, R, V, R, N}, features = {R, R, V, N, N};
  const Polylines curves = {{Point_3(-1, 0, 0), Point_3(10, 0, 0)}};
  const std::vector<Point_phase> phases = classify_points(points, candidates, features, curves, {R}, 1.0);
  const std::vector<Point_phase> expected = {Point_phase::ON_CURVE, Point_phase::FEATURE_POINT,
                                             Point_phase::FEATURE_POINT, Point_phase::CANDIDATE,
                                             Point_phase::NONE};
  EXPECT_EQ(phases, expected);
  EXPECT_EQ(phase_color(Point_phase::ON_CURVE, V), Colors::valley);
  EXPECT_EQ(phase_color(Point_phase::NONE, N), Colors::point);
}

TEST(PointsPly, KeepsPropertiesAndReplacesColours)
{
  Point_set points;
  points.add_normal_map();
  auto quality = points.add_property_map<float>("quality", 0.f).first;
  auto red = points.add_property_map<double>("red", 0.0).first; // colours of another type
  for (int i = 0; i < 3; ++i) {
    const auto it = points.insert(Point_3(i, 0, 0), Vector_3(0, 0, 1));
    quality[*it] = 0.25f * float(i);
    red[*it] = 0.5;
  }
  const auto R = fc::Feature_type::RIDGE, N = fc::Feature_type::NONE;
  const std::vector<Point_phase> phases = {Point_phase::ON_CURVE, Point_phase::CANDIDATE, Point_phase::NONE};
  for (bool binary : {false, true}) {
    SCOPED_TRACE(binary);
    std::stringstream ss;
    write_points_ply(ss, points, phases, {R, R, N}, binary);
    ASSERT_TRUE(ss);
    const std::string text = ss.str();
    EXPECT_NE(text.find("property float quality\n"), std::string::npos);
    EXPECT_EQ(text.find("property double red"), std::string::npos);
    EXPECT_NE(text.find("property uchar red\nproperty uchar green\nproperty uchar blue\nproperty uchar phase\n"
                        "property uchar feature_type\n"),
              std::string::npos);

    Point_set back;
    ASSERT_TRUE(CGAL::IO::read_PLY(ss, back));
    ASSERT_EQ(back.size(), 3u);
    EXPECT_TRUE(back.has_normal_map());
    const auto q = back.property_map<float>("quality");
    const auto phase = back.property_map<unsigned char>("phase");
    const auto type = back.property_map<unsigned char>("feature_type");
    const auto r = back.property_map<unsigned char>("red");
    ASSERT_TRUE(q.second && phase.second && type.second && r.second);
    std::size_t i = 0;
    for (auto it = back.begin(); it != back.end(); ++it, ++i) {
      EXPECT_EQ(q.first[*it], 0.25f * float(i));
      EXPECT_EQ(phase.first[*it], std::uint8_t(phases[i]));
      EXPECT_EQ(r.first[*it], phase_color(phases[i], i < 2 ? R : N)[0]);
    }
    EXPECT_EQ(type.first[*back.begin()], 1u);
  }
  // The input is left as it was.
  EXPECT_TRUE(points.property_map<double>("red").second);
  EXPECT_FALSE(points.property_map<unsigned char>("phase").second);
}

// ---------------------------------------------------------------- JSON

TEST(Json, NestingCommasAndEscapes)
{
  std::ostringstream os;
  Json_writer json(os);
  json.begin_object()
    .value("name", std::string("a \"b\"\\c\n\x01"))
    .begin_object("inline", true).value("x", 1.5).value("ok", true).end_object()
    .begin_array("list").value(nullptr, std::size_t(3)).value(nullptr, -0.25).end_array()
    .begin_array("empty").end_array()
    .value("inf", std::numeric_limits<double>::infinity())
    .value("minus_inf", -std::numeric_limits<double>::infinity())
    .value("tiny", 1e-300)
    .end_object()
    .finish();
  EXPECT_EQ(os.str(), "{\n"
                      "  \"name\": \"a \\\"b\\\"\\\\c\\n\\u0001\",\n"
                      "  \"inline\": {\"x\": 1.5, \"ok\": true},\n"
                      "  \"list\": [\n"
                      "    3,\n"
                      "    -0.25\n"
                      "  ],\n"
                      "  \"empty\": [],\n"
                      "  \"inf\": \"inf\",\n"
                      "  \"minus_inf\": \"-inf\",\n"
                      "  \"tiny\": 1e-300\n"
                      "}\n");
}

TEST(Json, NumbersRoundTrip)
{
  for (double x : {0.1, 1.0 / 3.0, 12345.678901234567, 6.02214076e23}) {
    std::ostringstream os;
    Json_writer(os).value(nullptr, x);
    EXPECT_EQ(std::stod(os.str()), x) << os.str();
  }
}

// ---------------------------------------------------------------- progress bar

TEST(ProgressBar, Text)
{
  EXPECT_EQ(Progress_bar::text(0.0, 0.0, 10), "feature_curves [          ]   0%  0.0 s");
  EXPECT_EQ(Progress_bar::text(0.456, 1.26, 10), "feature_curves [####      ]  45%  1.3 s");
  EXPECT_EQ(Progress_bar::text(1.0, 12.0, 10), "feature_curves [##########] 100%  12.0 s");
  EXPECT_EQ(Progress_bar::text(7.0, 0.0, 4), "feature_curves [####] 100%  0.0 s"); // clamped
  EXPECT_EQ(Progress_bar::text(-1.0, 0.0, 4), "feature_curves [    ]   0%  0.0 s");
}

TEST(ProgressBar, LinesOnePerTenthThenTheEnd)
{
  std::ostringstream os;
  {
    Progress_bar bar(os, Progress_bar::Style::LINES, 0.0, 0.005);
    for (int i = 0; i <= 4; ++i) {
      bar.update(0.1 * i + 0.01);
      std::this_thread::sleep_for(std::chrono::milliseconds(60));
    }
    bar.finish(true);
    EXPECT_TRUE(bar.drawn());
  }
  const std::string text = os.str();
  EXPECT_NE(text.find("]  40%"), std::string::npos) << text;
  EXPECT_NE(text.find("] 100%"), std::string::npos) << text;
  // Each line once, in order.
  EXPECT_LT(text.find("]  10%"), text.find("]  20%"));
  EXPECT_EQ(text.find("]  20%"), text.rfind("]  20%"));
  EXPECT_EQ(text.back(), '\n');
}

TEST(ProgressBar, NothingForAShortRun)
{
  std::ostringstream os;
  {
    Progress_bar bar(os, Progress_bar::Style::TERMINAL, 3600.0, 0.001);
    bar.update(0.5);
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    bar.finish(true);
    EXPECT_FALSE(bar.drawn());
  }
  {
    Progress_bar bar(os, Progress_bar::Style::LINES, 3600.0, 0.001);
    bar.update(1.0);
  } // destroyed unfinished: stops its thread
  EXPECT_EQ(os.str(), "");
}

TEST(ProgressBar, TerminalStyleIsErasedAtTheEnd)
{
  std::ostringstream os;
  Progress_bar bar(os, Progress_bar::Style::TERMINAL, 0.0, 0.002);
  bar.update(0.3);
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  bar.finish(true);
  const std::string text = os.str();
  ASSERT_TRUE(bar.drawn());
  EXPECT_NE(text.find("\rfeature_curves [#########"), std::string::npos);
  EXPECT_EQ(text.find('\n'), std::string::npos);
  EXPECT_EQ(text.back(), '\r');
  EXPECT_EQ(text.substr(text.rfind('\r', text.size() - 2) + 1).find_first_not_of(" \r"), std::string::npos);
}

TEST(ProgressBar, UpdatedFromManyThreads)
{
  std::ostringstream os;
  Progress_bar bar(os, Progress_bar::Style::LINES, 0.0, 0.001);
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&bar, t] {
      for (int i = 0; i <= 1000; ++i) bar.update((i + t) / 1003.0);
    });
  for (auto& thread : threads) thread.join();
  bar.finish(true);
  EXPECT_NE(os.str().find("] 100%"), std::string::npos);
}

// ---------------------------------------------------------------- picture

TEST(Render, ViewsSideBySideAndCurvesInFront)
{
  Render_scene scene;
  for (int i = -20; i <= 20; ++i)
    for (int j = -20; j <= 20; ++j) {
      scene.points.push_back({i / 20.0, j / 20.0, 0.0});
      scene.normals.push_back({0, 0, 1});
    }
  scene.curves.push_back({{-1, 0, 0}, {1, 0, 0}});
  scene.curve_colors.push_back({1, 0, 0});
  scene.markers.push_back({0, 0, 0});
  Render_settings settings;
  settings.width = 60;
  settings.height = 40;
  settings.views = {{0, 90}, {0, 90}, {0, 90}};
  const Image image = render(scene, settings);
  EXPECT_EQ(image.width(), 180);
  EXPECT_EQ(image.height(), 40);

  const fs::path folder = test_folder("render");
  ASSERT_EQ(image.write_png((folder / "x.png").string()), "");
  const std::string png = read_file(folder / "x.png");
  ASSERT_GT(png.size(), 33u);
  EXPECT_EQ(png.substr(1, 3), "PNG");
  // IHDR: width 180, height 40, big-endian.
  EXPECT_EQ((unsigned char)png[19], 180u);
  EXPECT_EQ((unsigned char)png[23], 40u);
  EXPECT_NE(image.write_png((folder / "missing" / "x.png").string()), "");
}

// ---------------------------------------------------------------- options

Options parse(const std::vector<std::string>& arguments) { return parse_command_line(arguments); }

TEST(ToolOptions, Outputs)
{
  const Options o = parse({"in.ply", "--ply", "c.ply", "--obj", "c.obj", "--points", "p.ply", "--json=s.json",
                           "--render", "r.png", "--binary", "-q", "--progress", "ALWAYS"});
  EXPECT_EQ(o.ply_output, "c.ply");
  EXPECT_EQ(o.obj_output, "c.obj");
  EXPECT_EQ(o.points_output, "p.ply");
  EXPECT_EQ(o.json_output, "s.json");
  EXPECT_EQ(o.render_output, "r.png");
  EXPECT_TRUE(o.binary);
  EXPECT_TRUE(o.quiet);
  EXPECT_EQ(o.progress, Progress_mode::ALWAYS);
  EXPECT_NO_THROW(check_complete(o)); // no -o: other outputs suffice
  EXPECT_EQ(o.output_files().size(), 5u);
  EXPECT_EQ(o.output_files().back().first, std::string("--json")); // the summary is written last
  EXPECT_TRUE(parse({"--quiet"}).quiet);
  EXPECT_TRUE(parse({"--version"}).version);
  EXPECT_NO_THROW(check_complete(parse({"--version"})));
  EXPECT_EQ(parse({}).progress, Progress_mode::AUTO);
  EXPECT_EQ(parse({"--progress", "never"}).progress, Progress_mode::NEVER);
}

TEST(ToolOptions, Picture)
{
  const Options o = parse({"in.xyz", "--render", "r.png", "--view", "10,20", "--view=-30.5,-90", "--up-axis", "Y",
                           "--render-size", "320x200", "--render-points", "features", "--render-curves", "c.txt",
                           "--render-curve-types", "c.types"});
  ASSERT_EQ(o.render.views.size(), 2u); // the first --view replaces the default views
  EXPECT_EQ(o.render.views[0], (std::array<double, 2>{10, 20}));
  EXPECT_EQ(o.render.views[1], (std::array<double, 2>{-30.5, -90}));
  EXPECT_EQ(o.render.up_axis, 1);
  EXPECT_EQ(o.render.width, 320);
  EXPECT_EQ(o.render.height, 200);
  EXPECT_EQ(o.render.point_colors, Point_colors::FEATURES);
  EXPECT_EQ(o.render.curves_file, "c.txt");
  EXPECT_EQ(o.render.curve_types_file, "c.types");
  EXPECT_NO_THROW(check_complete(o));

  const Options d = parse({"in.xyz", "--render", "r.png", "--render-size", "64", "--render-curves", "none"});
  EXPECT_EQ(d.render.views.size(), 2u);
  EXPECT_EQ(d.render.width, 64);
  EXPECT_EQ(d.render.height, 64);
  EXPECT_FALSE(d.render.draw_curves);
  EXPECT_TRUE(parse({"--render-curves", "detected"}).render.draw_curves);
  EXPECT_TRUE(parse({"--render-curves", "detected"}).render.curves_file.empty());
}

TEST(ToolOptions, Errors)
{
  auto error = [](const std::vector<std::string>& arguments) {
    return usage_error([&] { check_complete(parse(arguments)); });
  };
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
    {{"in.xyz", "--render", "r.png", "--view", "30"}, "is not AZIMUTH,ELEVATION"},
    {{"in.xyz", "--render", "r.png", "--view", "30,"}, "is not AZIMUTH,ELEVATION"},
    {{"in.xyz", "--render", "r.png", "--view", "a,b"}, "is not AZIMUTH,ELEVATION"},
    {{"in.xyz", "--render", "r.png", "--view", "0,90.5"}, "is not in [-90, 90]"},
    {{"in.xyz", "--render", "r.png", "--render-size", "15"}, "each in [16, 8192]"},
    {{"in.xyz", "--render", "r.png", "--render-size", "100x9000"}, "each in [16, 8192]"},
    {{"in.xyz", "--render", "r.png", "--render-size", "100x"}, "is not WIDTH or WIDTHxHEIGHT"},
    {{"in.xyz", "--render", "r.png", "--render-size", "1.5"}, "is not WIDTH or WIDTHxHEIGHT"},
    {{"in.xyz", "--render", "r.png", "--up-axis", "up"}, "is not one of x, y, z"},
    {{"in.xyz", "--render", "r.png", "--render-points", "rainbow"}, "is not one of plain, phase"},
    {{"in.xyz", "--render", "r.png", "--render-curves", ""}, "needs 'detected', 'none' or a file name"},
    {{"in.xyz", "--render", ""}, "option --render needs a file name"},
    {{"in.xyz", "--ply"}, "option --ply needs a value"},
    {{"in.xyz", "--binary=1"}, "takes no value"},
    {{"in.xyz", "--progress", "often"}, "is not one of auto, always, never"},
    {{"in.xyz", "-o", "a", "--up-axis", "y"}, "need --render FILE.png"},
    {{"in.xyz", "-o", "a", "--render-size", "100"}, "need --render FILE.png"},
    {{"in.xyz", "-o", "a", "--render-points", "phase"}, "need --render FILE.png"},
    {{"in.xyz", "--render", "r.png", "--render-curve-types", "t"}, "needs --render-curves FILE"},
    {{"in.xyz", "-o", "a", "--json", "a"}, "options -o and --json name the same file 'a'"},
    {{"in.xyz", "--quiet"}, "missing -o OUTPUT.polylines.txt, or another output"},
  };
  for (const auto& c : cases) {
    std::string shown;
    for (const std::string& a : c.first) shown += a + " ";
    SCOPED_TRACE(shown);
    const std::string message = error(c.first);
    EXPECT_NE(message.find(c.second), std::string::npos) << message;
  }
}

TEST(ToolOptions, HelpListsEveryToolOption)
{
  const std::string help = help_text("feature_curves");
  std::string flat; // line breaks and indentation as single spaces
  for (char c : help)
    if (!(c == ' ' || c == '\n') || flat.empty() || flat.back() != ' ') flat += c == '\n' ? ' ' : c;
  for (const char* option : {"--ply FILE", "--obj FILE", "--points FILE", "--json FILE", "--binary", "--render FILE",
                             "--view AZ,EL", "--up-axis AXIS", "--render-size W[xH]", "--render-points MODE",
                             "--render-curves WHAT", "--render-curve-types FILE", "--progress WHEN", "-q, --quiet",
                             "--version", "default: 800x800", "default: auto", "default: z", "default: plain",
                             "default: detected", "default: 30,20 and 210,20"})
    EXPECT_NE(flat.find(option), std::string::npos) << option;
  EXPECT_NE(help.find("\n  130  interrupted"), std::string::npos);
}

// ---------------------------------------------------------------- input

TEST(ToolInput, ObjNormals)
{
  const fs::path folder = test_folder("obj");
  std::ofstream(folder / "in_order.obj") << "v 0 0 0\nvn 0 0 2\nv 1 0 0\nvn 0 0 3\n";
  std::ofstream(folder / "by_faces.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 1 0 0\nvn 0 1 0\nf 1//2 2//1 -1//1\n";
  std::ofstream(folder / "partial.obj") << "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 1 0 0\nf 1//1 2 3\n";
  std::ofstream(folder / "textured.obj") << "v 0 0 0\nv 1 0 0\nvt 0 0\nf 1/1 2/1 1/1\n";
  const Point_set a = read_input((folder / "in_order.obj").string());
  ASSERT_TRUE(a.has_normal_map());
  EXPECT_EQ(a.normal(*(a.begin() + 1)), Vector_3(0, 0, 3));
  const Point_set b = read_input((folder / "by_faces.obj").string());
  ASSERT_TRUE(b.has_normal_map());
  EXPECT_EQ(b.normal(*b.begin()), Vector_3(0, 1, 0));
  EXPECT_EQ(b.normal(*(b.begin() + 2)), Vector_3(1, 0, 0)); // -1: the last vertex
  EXPECT_FALSE(read_input((folder / "partial.obj").string()).has_normal_map());
  EXPECT_FALSE(read_input((folder / "textured.obj").string()).has_normal_map());
  EXPECT_EQ(read_input((folder / "textured.obj").string()).size(), 2u);

  std::ofstream(folder / "bad_normal.obj") << "v 0 0 0\nvn 0 x 0\n";
  std::ofstream(folder / "bad_index.obj") << "v 0 0 0\nvn 0 0 1\nf 1//2\n";
  for (const auto& c : {std::make_pair("bad_normal.obj", "line 2: normal coordinate 'x' is not a number"),
                        std::make_pair("bad_index.obj", "line 3: face: normal index 2 refers to no normal")}) {
    try {
      read_input((folder / c.first).string());
      ADD_FAILURE() << c.first;
    } catch (const Input_error& e) {
      EXPECT_NE(std::string(e.what()).find(c.second), std::string::npos) << e.what();
    }
  }
}

} // namespace
