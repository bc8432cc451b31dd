// Tests of the headers of the feature_curves tool that the end-to-end tests
// see only from outside: the atomic output files, the writers (the JSON of
// the parametric curves read back by a small JSON reader), the point phases,
// the progress bar, the picture and the inputs.  The options are tested by
// test_feature_curves_options.cpp.
#include "Atomic_output.h"
#include "Colors.h"
#include "Curve_files.h"
#include "Input.h"
#include "Input_curves.h"
#include "Json_writer.h"
#include "Parametric_json.h"
#include "Point_phases.h"
#include "Points_ply.h"
#include "Progress_bar.h"
#include "Render.h"
#include "Summary_json.h"
#include "Tiled_detection.h"

#include <gtest/gtest.h>

#include <sys/stat.h>

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <limits>
#include <map>
#include <random>
#include <sstream>
#include <stdexcept>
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

// ---------------------------------------------------------------- parametric curves

// A minimal JSON reader for the tests: the whole grammar of RFC 8259 but
// \u escapes beyond ASCII; numbers keep their text.  Throws std::runtime_error
// with the offset of the first error.
struct Json
{
  enum Kind { NUL, BOOLEAN, NUMBER, STRING, ARRAY, OBJECT } kind = NUL;
  bool boolean = false;
  double number = 0;
  std::string text; // a string's value, or a number as written
  std::vector<Json> items;
  std::vector<std::pair<std::string, Json>> members; // in order

  bool has(const std::string& key) const
  {
    for (const auto& m : members)
      if (m.first == key) return true;
    return false;
  }
  const Json& operator[](const std::string& key) const
  {
    for (const auto& m : members)
      if (m.first == key) return m.second;
    throw std::runtime_error("no member '" + key + "'");
  }
  const Json& operator[](std::size_t i) const { return items.at(i); }
  std::size_t size() const { return kind == ARRAY ? items.size() : members.size(); }
};

class Json_reader
{
public:
  static Json parse(const std::string& text)
  {
    Json_reader r(text);
    Json value = r.value();
    r.space();
    if (r.m_i != text.size()) r.fail("trailing characters");
    return value;
  }

private:
  explicit Json_reader(const std::string& text) : m_s(text) {}

  [[noreturn]] void fail(const std::string& what) const
  {
    throw std::runtime_error("JSON, offset " + std::to_string(m_i) + ": " + what);
  }
  void space()
  {
    while (m_i < m_s.size() && (m_s[m_i] == ' ' || m_s[m_i] == '\n' || m_s[m_i] == '\r' || m_s[m_i] == '\t')) ++m_i;
  }
  bool eat(char c)
  {
    space();
    if (m_i < m_s.size() && m_s[m_i] == c) {
      ++m_i;
      return true;
    }
    return false;
  }
  void expect(char c)
  {
    if (!eat(c)) fail(std::string("expected '") + c + "'");
  }
  bool word(const char* w)
  {
    const std::size_t n = std::strlen(w);
    if (m_s.compare(m_i, n, w) != 0) return false;
    m_i += n;
    return true;
  }
  std::string string()
  {
    expect('"');
    std::string out;
    for (;;) {
      if (m_i >= m_s.size()) fail("unterminated string");
      const char c = m_s[m_i++];
      if (c == '"') return out;
      if (static_cast<unsigned char>(c) < 0x20) fail("control character in a string");
      if (c != '\\') {
        out += c;
        continue;
      }
      if (m_i >= m_s.size()) fail("unterminated escape");
      const char e = m_s[m_i++];
      switch (e) {
      case '"': out += '"'; break;
      case '\\': out += '\\'; break;
      case '/': out += '/'; break;
      case 'b': out += '\b'; break;
      case 'f': out += '\f'; break;
      case 'n': out += '\n'; break;
      case 'r': out += '\r'; break;
      case 't': out += '\t'; break;
      case 'u': {
        if (m_i + 4 > m_s.size()) fail("short \\u escape");
        const long code = std::strtol(m_s.substr(m_i, 4).c_str(), nullptr, 16);
        if (code > 0x7f) fail("\\u escape beyond ASCII");
        out += char(code);
        m_i += 4;
        break;
      }
      default: fail("bad escape");
      }
    }
  }
  Json value()
  {
    space();
    if (m_i >= m_s.size()) fail("expected a value");
    Json v;
    const char c = m_s[m_i];
    if (c == '{') {
      v.kind = Json::OBJECT;
      ++m_i;
      if (eat('}')) return v;
      do {
        space();
        std::string key = string();
        expect(':');
        v.members.emplace_back(std::move(key), value());
      } while (eat(','));
      expect('}');
    } else if (c == '[') {
      v.kind = Json::ARRAY;
      ++m_i;
      if (eat(']')) return v;
      do v.items.push_back(value());
      while (eat(','));
      expect(']');
    } else if (c == '"') {
      v.kind = Json::STRING;
      v.text = string();
    } else if (word("true") || word("false")) {
      v.kind = Json::BOOLEAN;
      v.boolean = m_s[m_i - 1] == 'e' && m_s[m_i - 2] == 'u';
    } else if (word("null")) {
      v.kind = Json::NUL;
    } else {
      // -? (0 | [1-9][0-9]*) (. [0-9]+)? ([eE] [+-]? [0-9]+)?
      const std::size_t begin = m_i;
      auto digits = [&] {
        const std::size_t start = m_i;
        while (m_i < m_s.size() && std::isdigit(static_cast<unsigned char>(m_s[m_i]))) ++m_i;
        if (m_i == start) fail("expected a digit");
      };
      if (m_s[m_i] == '-') ++m_i;
      if (m_i < m_s.size() && m_s[m_i] == '0') ++m_i;
      else digits();
      if (m_i < m_s.size() && m_s[m_i] == '.') {
        ++m_i;
        digits();
      }
      if (m_i < m_s.size() && (m_s[m_i] == 'e' || m_s[m_i] == 'E')) {
        ++m_i;
        if (m_i < m_s.size() && (m_s[m_i] == '+' || m_s[m_i] == '-')) ++m_i;
        digits();
      }
      v.kind = Json::NUMBER;
      v.text = m_s.substr(begin, m_i - begin);
      v.number = std::strtod(v.text.c_str(), nullptr);
    }
    return v;
  }

  const std::string& m_s;
  std::size_t m_i = 0;
};

TEST(ParametricJson, TheReaderReadsAndRefuses)
{
  const Json j = Json_reader::parse(" {\"a\": [1, -2.5e-3, true, false, null], \"b\": {\"c\": \"x\\\"\\u0041\"}} ");
  EXPECT_EQ(j["a"].size(), 5u);
  EXPECT_EQ(j["a"][1].number, -2.5e-3);
  EXPECT_EQ(j["a"][1].text, "-2.5e-3");
  EXPECT_TRUE(j["a"][2].boolean);
  EXPECT_FALSE(j["a"][3].boolean);
  EXPECT_EQ(j["a"][4].kind, Json::NUL);
  EXPECT_EQ(j["b"]["c"].text, "x\"A");
  for (const char* bad : {"", "{", "[1,]", "{\"a\" 1}", "01", "1.", "-", "tru", "\"a", "[1] 2", "{\"a\": nan}"})
    EXPECT_THROW(Json_reader::parse(bad), std::runtime_error) << bad;
}

typedef fc::Parametric_segment<Kernel> Parametric_segment;

// Clean polylines about `s` apart: a line and a quarter arc meeting at
// (1, 0, 0), a helix with free ends, a closed circle.
fc::Feature_curve_network<Kernel> four_curves(double s)
{
  const double pi = 3.14159265358979323846;
  fc::Feature_curve_network<Kernel> n;
  std::vector<Point_3> line, arc, helix, circle;
  for (int i = 0; i <= 20; ++i) line.emplace_back(i / 20.0, 0.0, 0.0);
  for (int i = 0; i <= 25; ++i) {
    const double a = -pi / 2 + (pi / 2) * i / 25.0;
    arc.emplace_back(1.0 + 0.8 * std::cos(a), 0.8 + 0.8 * std::sin(a), 0.0);
  }
  arc.front() = line.back();
  const std::size_t parts = std::size_t(std::ceil(2.5 * pi * std::sqrt(0.25 + 0.0225) / s));
  for (std::size_t i = 0; i <= parts; ++i) {
    const double t = 2.5 * pi * double(i) / double(parts);
    helix.emplace_back(0.5 * std::cos(t), 3.0 + 0.5 * std::sin(t), 0.15 * t);
  }
  for (int i = 0; i < 63; ++i) circle.emplace_back(0.5 * std::cos(2 * pi * i / 63.0), 0.5 * std::sin(2 * pi * i / 63.0), -2.0);
  circle.push_back(circle.front());
  n.polylines = {line, arc, helix, circle};
  n.types = {fc::Feature_type::RIDGE, fc::Feature_type::VALLEY, fc::Feature_type::RIDGE, fc::Feature_type::VALLEY};
  return n;
}

// The number of significant digits of a number as written ("0.0012" has 2).
std::size_t significant_digits(const std::string& number)
{
  std::string mantissa = number.substr(0, number.find_first_of("eE"));
  std::string digits;
  for (char c : mantissa)
    if (std::isdigit(static_cast<unsigned char>(c))) digits += c;
  const std::size_t first = digits.find_first_not_of('0');
  return first == std::string::npos ? 0 : digits.size() - first;
}

void expect_triple(const Json& j, const Point_3& p)
{
  ASSERT_EQ(j.kind, Json::ARRAY);
  ASSERT_EQ(j.size(), 3u);
  EXPECT_EQ(j[0].number, p.x());
  EXPECT_EQ(j[1].number, p.y());
  EXPECT_EQ(j[2].number, p.z());
}

// The JSON of --parametric, read back: the schema of doc/Feature_curves/tool.md,
// each type with its members only, every number exactly the double it stands
// for in at most 17 significant digits (and 17 for those that need them),
// free ends null, ends at a junction written as the junction's point.
TEST(ParametricJson, EveryTypeWrittenAndReadBack)
{
  const double s = 0.05; // not a binary fraction: needs 17 digits
  const Parametric_network net = fc::fit_parametric_curves(four_curves(s), s);
  std::map<std::string, std::size_t> types;
  for (const Parametric_segment& seg : net.segments) ++types[parametric_type_name(seg)];
  ASSERT_EQ(types["line"], 1u);
  ASSERT_EQ(types["arc"], 1u);
  ASSERT_EQ(types["bspline"], 1u);
  ASSERT_EQ(types["circle"], 1u);
  ASSERT_EQ(net.junctions.size(), 1u);

  std::ostringstream os;
  write_parametric_json(os, net);
  const std::string text = os.str();
  const Json j = Json_reader::parse(text);
  ASSERT_EQ(j.kind, Json::OBJECT);
  std::vector<std::string> keys;
  for (const auto& m : j.members) keys.push_back(m.first);
  EXPECT_EQ(keys, (std::vector<std::string>{"version", "average_spacing", "tolerance", "junctions", "segments"}));
  EXPECT_EQ(j["version"].text, "1");
  EXPECT_EQ(j["average_spacing"].number, s);
  EXPECT_EQ(j["average_spacing"].text, "0.050000000000000003");
  EXPECT_EQ(j["tolerance"].number, double(net.tolerance));

  ASSERT_EQ(j["junctions"].size(), 1u);
  EXPECT_EQ(j["junctions"][0]["id"].text, "0");
  expect_triple(j["junctions"][0]["point"], net.junctions[0]);
  EXPECT_EQ(j["junctions"][0]["degree"].text, "2");

  ASSERT_EQ(j["segments"].size(), net.size());
  for (std::size_t k = 0; k < net.size(); ++k) {
    const Parametric_segment& seg = net.segments[k];
    const Json& js = j["segments"][k];
    const std::string type = parametric_type_name(seg);
    SCOPED_TRACE(type);
    EXPECT_EQ(js["type"].text, type);
    EXPECT_EQ(js["feature"].text, seg.feature_type == fc::Feature_type::RIDGE ? "ridge" : "valley");
    EXPECT_EQ(js["polyline"].number, double(seg.polyline));
    expect_triple(js["source"], seg.source);
    expect_triple(js["target"], seg.target);
    for (const char* end : {"source_junction", "target_junction"}) {
      const std::size_t id = std::string(end) == "source_junction" ? seg.source_junction : seg.target_junction;
      if (id == Parametric_segment::no_junction) {
        EXPECT_EQ(js[end].kind, Json::NUL) << end;
      } else {
        ASSERT_EQ(js[end].kind, Json::NUMBER) << end;
        EXPECT_EQ(js[end].number, double(id));
        // Written as the junction's point, character for character.
        const Json& point = js[std::string(end) == "source_junction" ? "source" : "target"];
        const Json& junction = j["junctions"][id]["point"];
        for (std::size_t c = 0; c < 3; ++c) EXPECT_EQ(point[c].text, junction[c].text);
      }
    }
    EXPECT_EQ(js["fitting_error"].number, double(seg.fitting_error));
    const bool arc = type == "arc" || type == "circle", spline = type == "bspline";
    for (const char* member : {"center", "normal", "radius", "angle"}) EXPECT_EQ(js.has(member), arc) << member;
    for (const char* member : {"degree", "control_points", "knots"}) EXPECT_EQ(js.has(member), spline) << member;
    EXPECT_EQ(js.size(), 8u + (arc ? 4u : 0u) + (spline ? 3u : 0u));
    if (arc) {
      expect_triple(js["center"], seg.center);
      const Json& n = js["normal"];
      EXPECT_EQ(n[0].number, seg.normal.x());
      EXPECT_EQ(n[1].number, seg.normal.y());
      EXPECT_EQ(n[2].number, seg.normal.z());
      EXPECT_EQ(js["radius"].number, double(seg.radius));
      EXPECT_EQ(js["angle"].number, double(seg.angle));
    }
    if (type == "circle") {
      EXPECT_EQ(js["angle"].number, 2 * 3.14159265358979323846);
      EXPECT_EQ(js["source_junction"].kind, Json::NUL);
    }
    if (spline) {
      EXPECT_EQ(js["degree"].text, "3");
      ASSERT_EQ(js["control_points"].size(), seg.control_points.size());
      for (std::size_t i = 0; i < seg.control_points.size(); ++i)
        expect_triple(js["control_points"][i], seg.control_points[i]);
      ASSERT_EQ(js["knots"].size(), seg.knots.size());
      EXPECT_EQ(js["knots"].size(), seg.control_points.size() + 4);
      for (std::size_t i = 0; i < seg.knots.size(); ++i) EXPECT_EQ(js["knots"][i].number, double(seg.knots[i]));
    }
  }
  // Every number in at most 17 significant digits; those that need them in 17.
  std::size_t numbers = 0, with_17 = 0;
  std::function<void(const Json&)> visit = [&](const Json& v) {
    if (v.kind == Json::NUMBER) {
      ++numbers;
      const std::size_t d = significant_digits(v.text);
      EXPECT_LE(d, 17u) << v.text;
      with_17 += d == 17;
      char shortest[64];
      std::snprintf(shortest, sizeof(shortest), "%.17g", v.number);
      EXPECT_EQ(v.text, std::string(shortest)); // exactly %.17g
    }
    for (const Json& item : v.items) visit(item);
    for (const auto& m : v.members) visit(m.second);
  };
  visit(j);
  EXPECT_GT(numbers, 60u);
  EXPECT_GE(with_17, 20u); // the coordinates of the fitted points, not shortened

  // An empty network: no junction, no segment.
  std::ostringstream empty;
  write_parametric_json(empty, Parametric_network());
  const Json e = Json_reader::parse(empty.str());
  EXPECT_EQ(e["junctions"].size(), 0u);
  EXPECT_EQ(e["segments"].size(), 0u);
  EXPECT_EQ(empty.str().back(), '\n');
}

// A stem ending on the inside of a valley it passes, and a ridge apart: the
// graph of the summary gives the T with the vertex the valley passes through,
// the stem's end junction, and null for the ends at no junction.
TEST(SummaryJson, GraphOfATAndAFreeCurve)
{
  Network net;
  const Point_3 foot(0.1, 0, 0);
  net.polylines = {{Point_3(-1, 0, 0), foot, Point_3(1, 0, 0)},
                   {Point_3(0.1, 2, 0), Point_3(0.1, 1, 0), foot},
                   {Point_3(5, 5, 5), Point_3(6, 5, 5)}};
  net.types = {fc::Feature_type::VALLEY, fc::Feature_type::VALLEY, fc::Feature_type::RIDGE};
  net.junctions = {foot};
  std::ostringstream os;
  Json_writer writer(os);
  writer.begin_object();
  summary_detail::write_graph(writer, net);
  writer.end_object().finish();
  const Json g = Json_reader::parse(os.str())["graph"];

  ASSERT_EQ(g["junctions"].size(), 1u);
  const Json& t = g["junctions"][0];
  EXPECT_EQ(t["id"].text, "0");
  expect_triple(t["point"], foot);
  EXPECT_EQ(t["degree"].text, "3");
  EXPECT_EQ(t["kind"].text, "t_junction");
  ASSERT_EQ(t["curves"].size(), 2u);
  EXPECT_EQ(t["curves"][0]["curve"].text, "0");
  EXPECT_EQ(t["curves"][0]["end"].text, "through");
  EXPECT_EQ(t["curves"][0]["vertex"].text, "1");
  EXPECT_EQ(t["curves"][1]["curve"].text, "1");
  EXPECT_EQ(t["curves"][1]["end"].text, "back");
  EXPECT_EQ(t["curves"][1]["vertex"].text, "2");

  ASSERT_EQ(g["curves"].size(), 3u);
  const char* types[] = {"valley", "valley", "ridge"};
  const Json::Kind front[] = {Json::NUL, Json::NUL, Json::NUL}, back[] = {Json::NUL, Json::NUMBER, Json::NUL};
  for (std::size_t c = 0; c < 3; ++c) {
    EXPECT_EQ(g["curves"][c]["id"].number, double(c));
    EXPECT_EQ(g["curves"][c]["type"].text, types[c]);
    ASSERT_EQ(g["curves"][c]["ends"].size(), 2u);
    EXPECT_EQ(g["curves"][c]["ends"][0].kind, front[c]) << "curve " << c;
    EXPECT_EQ(g["curves"][c]["ends"][1].kind, back[c]) << "curve " << c;
  }
  EXPECT_EQ(g["curves"][1]["ends"][1].text, "0");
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

// A run that passes several tenths between two draws of the bar, as phase 1
// of a short run does, still gets one line per tenth, 10% to 100%, in order.
TEST(ProgressBar, LinesEveryTenthEvenWhenTheRunJumps)
{
  std::ostringstream os;
  {
    Progress_bar bar(os, Progress_bar::Style::LINES, 0.0, 0.005);
    bar.update(0.05);
    std::this_thread::sleep_for(std::chrono::milliseconds(30));
    bar.update(0.65);
    std::this_thread::sleep_for(std::chrono::milliseconds(30));
    bar.update(0.97);
    bar.finish(true);
  }
  std::istringstream lines(os.str());
  std::string line;
  int tenth = 0;
  while (std::getline(lines, line)) {
    ++tenth;
    const std::string percent = (tenth < 10 ? "]  " : "] ") + std::to_string(10 * tenth) + "%";
    EXPECT_NE(line.find(percent), std::string::npos) << line;
  }
  EXPECT_EQ(tenth, 10) << os.str();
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

// A plane of points in the very colour of a curve across it, seen from above:
// the curve stands out by its outline, dark around a light curve and light
// around a dark one, on both sides, and keeps its colour inside.
TEST(Render, CurvesStandOutOverPointsOfTheirColour)
{
  for (const std::array<double, 3> color : {std::array<double, 3>{1.0, 0.2, 0.15}, std::array<double, 3>{0.08, 0.08, 0.08}}) {
    SCOPED_TRACE(color[0]);
    Render_scene scene;
    for (int i = -40; i <= 40; ++i)
      for (int j = -40; j <= 40; ++j) {
        scene.points.push_back({i / 40.0, j / 40.0, 0.0});
        scene.colors.push_back(color);
      }
    scene.curves.push_back({{0, -1, 0}, {0, 1, 0}}); // seen from above, z up: the row y = 50
    scene.curve_colors.push_back(color);
    Render_settings settings;
    settings.width = settings.height = 100;
    settings.views = {{0, 90}};
    settings.curve_width_pixels = 6;
    const Image image = render(scene, settings);
    // Down the column x = 30, far from the ends of the curve.
    auto brightness = [&](int y) {
      const auto p = image.pixel(30, y);
      return (p[0] + p[1] + p[2]) / (3.0 * 255);
    };
    const auto core = image.pixel(30, 50);
    for (int c = 0; c < 3; ++c) EXPECT_EQ(int(core[c]), int(std::lround(255 * color[c])));
    const bool light = color[0] > 0.5;
    int outlined_above = 0, outlined_below = 0;
    for (int d = 4; d <= 7; ++d) {
      outlined_above += light ? brightness(50 - d) < 0.1 : brightness(50 - d) > 0.9;
      outlined_below += light ? brightness(50 + d) < 0.1 : brightness(50 + d) > 0.9;
    }
    EXPECT_GE(outlined_above, 2);
    EXPECT_GE(outlined_below, 2);
    // The points, away from the curve, shaded by 0.85 without normals.
    EXPECT_NEAR(brightness(30), 0.85 * (color[0] + color[1] + color[2]) / 3, 0.01);
  }
}

// The curves of the picture are lighter than any point can be drawn in the
// same hue: a point is at most 0.95 of its colour, and on a curve it takes
// the colour of the curve's type.
TEST(Render, CurveColoursAreNotThoseOfThePoints)
{
  for (fc::Feature_type type : {fc::Feature_type::RIDGE, fc::Feature_type::VALLEY}) {
    const Rgb curve = Colors::in_picture(type);
    for (Point_phase phase : {Point_phase::NONE, Point_phase::CANDIDATE, Point_phase::FEATURE_POINT,
                              Point_phase::ON_CURVE}) {
      const Rgb point = phase_color(phase, type);
      int difference = 0;
      for (int c = 0; c < 3; ++c) difference = std::max(difference, std::abs(int(curve[c]) - int(0.95 * point[c])));
      EXPECT_GE(difference, 40) << int(phase);
    }
  }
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

// fuzz_point_readers found this: CGAL's PLY reader asserted (and the tool
// aborted) on a binary vertex whose x is a uchar while y and z are floats.
TEST(ToolInput, PlyCoordinatesOfMixedTypesAreRefused)
{
  const fs::path folder = test_folder("ply_types");
  const std::string header_start = "ply\nformat binary_little_endian 1.0\nelement vertex 1\n";
  const float yz[2] = {2.0f, 3.0f};
  {
    std::ofstream os(folder / "mixed.ply", std::ios::binary);
    os << header_start << "property uchar x\nproperty float y\nproperty float z\nend_header\n";
    os.put(char(1));
    os.write(reinterpret_cast<const char*>(yz), sizeof yz);
  }
  try {
    read_input((folder / "mixed.ply").string());
    ADD_FAILURE() << "mixed.ply was read";
  } catch (const Input_error& e) {
    EXPECT_NE(std::string(e.what()).find("vertex property x has type 'uchar'"), std::string::npos) << e.what();
  }
  {
    std::ofstream os(folder / "floats.ply", std::ios::binary);
    os << header_start << "property float32 x\nproperty float y\nproperty float z\nend_header\n";
    const float x = 1.0f;
    os.write(reinterpret_cast<const char*>(&x), sizeof x);
    os.write(reinterpret_cast<const char*>(yz), sizeof yz);
  }
  const Point_set points = read_input((folder / "floats.ply").string());
  ASSERT_EQ(points.size(), 1u);
  EXPECT_EQ(points.point(*points.begin()), Point_3(1, 2, 3));
}

// ---------------------------------------------------------------- tiled run

// The faces of the cube [-1, 1]^3, `n` points uniformly at random (12 creases).
std::vector<Point_3> random_cube(std::size_t n)
{
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Point_3> points;
  for (std::size_t i = 0; i < n; ++i) {
    const int face = int(i % 6);
    const double a = u(rng), b = u(rng), side = face % 2 ? 1.0 : -1.0;
    points.push_back(face < 2 ? Point_3(side, a, b) : face < 4 ? Point_3(a, side, b) : Point_3(a, b, side));
  }
  return points;
}

double largest_distance(const Network& a, const Network& b)
{
  double d = 0;
  for (std::size_t c = 0; c < a.polylines.size(); ++c)
    for (std::size_t i = 0; i < a.polylines[c].size(); ++i)
      d = std::max(d, std::sqrt(CGAL::squared_distance(a.polylines[c][i], b.polylines[c][i])));
  for (std::size_t j = 0; j < a.junctions.size(); ++j)
    d = std::max(d, std::sqrt(CGAL::squared_distance(a.junctions[j], b.junctions[j])));
  return d;
}

// --tiles gives the curves of the run on the points in memory: the same
// parameters to the last bit, the same counts, the same curves and junctions
// (within 1e-9 spacings: the tool compares them as a user would, the library's
// test compares bits).  The progress is told once per
// tile and step, in order, up to 1; the tile files are removed.
TEST(TiledDetection, TilesGiveTheCurvesOfTheWholeCloudWithProgressOverTheTiles)
{
  const fs::path folder = test_folder("tiles");
  const std::string input = (folder / "cube.xyz").string();
  {
    std::ofstream out(input);
    out.precision(17);
    for (const Point_3& p : random_cube(6000)) out << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
  }
  Options o; // as --tile-points 1200 sets them
  o.input = input;
  o.output = (folder / "c.polylines.txt").string();
  o.tiles.enabled = true;
  o.tiles.tile_points = 1200;
  EXPECT_EQ(tile_directory(o), (folder / "c.polylines.txt.tiles").string());
  std::vector<double> advancement;
  Detection tiled;
  detect_tiled<CGAL::Parallel_if_available_tag>(o, [&](double a) { advancement.push_back(a); return true; }, tiled);
  Detection whole;
  detect<CGAL::Parallel_if_available_tag>(read_input(input), o.parameters, std::function<bool(double)>(), whole);

  const Network& t = tiled.network;
  const Network& w = whole.network;
  const double s = w.statistics.parameters.average_spacing;
  EXPECT_EQ(t.statistics.parameters.average_spacing, s);
  EXPECT_EQ(t.statistics.input_points, 6000u);
  EXPECT_EQ(t.statistics.candidates, w.statistics.candidates);
  EXPECT_EQ(t.statistics.feature_points, w.statistics.feature_points);
  EXPECT_EQ(w.size(), 12u);
  ASSERT_EQ(t.size(), w.size());
  EXPECT_EQ(t.types, w.types);
  for (std::size_t c = 0; c < w.size(); ++c) ASSERT_EQ(t.polylines[c].size(), w.polylines[c].size()) << c;
  ASSERT_EQ(t.junctions.size(), w.junctions.size());
  EXPECT_LE(largest_distance(t, w), 1e-9 * s);
  EXPECT_EQ(tiled.used.ridge_threshold.value, whole.used.ridge_threshold.value);
  EXPECT_TRUE(tiled.used.ridge_threshold.is_default);

  ASSERT_FALSE(advancement.empty());
  EXPECT_TRUE(std::is_sorted(advancement.begin(), advancement.end()));
  EXPECT_EQ(advancement.back(), 1.0);
  EXPECT_GE(advancement.size(), 5 * 5u + 1) << "5 steps of each of at least 5 tiles of 1200 points, then the end";
  EXPECT_FALSE(fs::exists(tile_directory(o)));
}

} // namespace
