// Tests of CGAL/Feature_curves/IO/read_polylines.h.
#include <CGAL/Feature_curves/IO/read_polylines.h>
#include <CGAL/Feature_curves/IO/write_polylines.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <gtest/gtest.h>

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <sstream>
#include <string>
#include <vector>

namespace {

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef Kernel::Point_3 Point_3;
typedef std::vector<std::vector<Point_3>> Polylines;

namespace io = CGAL::Feature_curves::IO;
using CGAL::Feature_curves::Invalid_input_error;

Polylines read(const std::string& text)
{
  std::istringstream is(text);
  Polylines polylines;
  EXPECT_TRUE(io::read_polylines(is, polylines));
  return polylines;
}

std::uint64_t bits(double x)
{
  std::uint64_t b;
  std::memcpy(&b, &x, sizeof b);
  return b;
}

void expect_bitwise_equal(const Polylines& a, const Polylines& b)
{
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a[i].size(), b[i].size()) << "polyline " << i;
    for (std::size_t j = 0; j < a[i].size(); ++j)
      for (int c = 0; c < 3; ++c)
        ASSERT_EQ(bits(a[i][j][c]), bits(b[i][j][c]))
          << "polyline " << i << " point " << j << " coordinate " << c << ": " << a[i][j][c]
          << " != " << b[i][j][c];
  }
}

// Random doubles over the whole range: every exponent, both signs, zeros,
// subnormals and the extremes.
Polylines random_polylines()
{
  std::mt19937_64 rng(42);
  std::uniform_int_distribution<std::size_t> length(0, 40);
  std::uniform_int_distribution<std::uint64_t> any;
  Polylines polylines(200);
  for (auto& polyline : polylines) {
    const std::size_t n = length(rng);
    for (std::size_t j = 0; j < n; ++j) {
      double c[3];
      for (double& x : c) {
        do {
          const std::uint64_t b = any(rng);
          std::memcpy(&x, &b, sizeof x);
        } while (!std::isfinite(x));
      }
      polyline.emplace_back(c[0], c[1], c[2]);
    }
  }
  const double special[] = {0.0, -0.0, 0.1, 1.0 / 3.0, std::numeric_limits<double>::min(),
                            std::numeric_limits<double>::denorm_min(), -std::numeric_limits<double>::denorm_min(),
                            std::numeric_limits<double>::max(), -std::numeric_limits<double>::max(),
                            std::numeric_limits<double>::epsilon()};
  std::vector<Point_3> extremes;
  for (double x : special) extremes.emplace_back(x, -x, x * 0.5);
  polylines.push_back(extremes);
  return polylines;
}

TEST(ReadPolylines, RoundTripIsBitwiseExact)
{
  const Polylines original = random_polylines();
  std::stringstream file;
  ASSERT_TRUE(io::write_polylines(file, original));
  Polylines back;
  ASSERT_TRUE(io::read_polylines(file, back));
  expect_bitwise_equal(original, back);
}

TEST(ReadPolylines, ReadsWhatCGALsExamplesWrite)
{
  // CGAL's examples write `n` then each point with operator<<, precision 17.
  const Polylines original = random_polylines();
  std::stringstream file;
  file.precision(17);
  for (const auto& polyline : original) {
    file << polyline.size();
    for (const Point_3& p : polyline) file << " " << p;
    file << "\n";
  }
  Polylines back;
  ASSERT_TRUE(io::read_polylines(file, back));
  expect_bitwise_equal(original, back);
}

TEST(ReadPolylines, EmptyInputGivesNoPolylines)
{
  EXPECT_TRUE(read("").empty());
  EXPECT_TRUE(read("\n\n   \n\t\r\n").empty());
}

TEST(ReadPolylines, EmptyPolyline)
{
  const Polylines p = read("0\n1 1 2 3\n");
  ASSERT_EQ(p.size(), 2u);
  EXPECT_TRUE(p[0].empty());
  EXPECT_EQ(p[1][0], Point_3(1, 2, 3));
}

TEST(ReadPolylines, ToleratesTrailingDataBlankLinesAndLineEndings)
{
  const Polylines p = read("\n2 0 0 0 1 1 1 trailing words 42 nan\r\n\n\t1\t+5 -6e2 .5   \r\n1 7 8 9 10\n");
  ASSERT_EQ(p.size(), 3u);
  ASSERT_EQ(p[0].size(), 2u);
  EXPECT_EQ(p[0][1], Point_3(1, 1, 1));
  ASSERT_EQ(p[1].size(), 1u);
  EXPECT_EQ(p[1][0], Point_3(5, -600, 0.5));
  EXPECT_EQ(p[2][0], Point_3(7, 8, 9));
}

TEST(ReadPolylines, ReplacesTheContent)
{
  Polylines p = {{Point_3(0, 0, 0)}, {}};
  std::istringstream is("1 4 5 6\n");
  ASSERT_TRUE(io::read_polylines(is, p));
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0][0], Point_3(4, 5, 6));
}

struct Malformed
{
  const char* text;
  std::size_t line;
  const char* message;
};

// Each case must be refused, with its line number and a helpful message.
TEST(ReadPolylines, RefusesMalformedLinesWithTheirNumber)
{
  const Malformed cases[] = {
    {"x 0 0 0\n", 1, "must start with the number of points, found 'x'"},
    {"1 0 0 0\n\nabc 1 2 3\n", 3, "found 'abc'"},
    {"1.5 0 0 0 0 0 0\n", 1, "found '1.5'"},
    {"1e1 0 0 0\n", 1, "found '1e1'"},
    {"-1\n", 1, "negative number of points -1"},
    {"1 0 0 0\n-3 1 2 3\n", 2, "negative number of points -3"},
    {"99999999999999999999999 1 2 3\n", 1, "absurd number of points"},
    {"1000000000000 1 2 3\n", 1, "expected 1000000000000 points"},
    {"2 0 0 0 1 1\n", 1, "expected 2 points (6 coordinates), found 5 values"},
    {"1 0 0 0\n1 0 0 0\n2 1 1\n", 3, "expected 2 points"},
    {"3\n", 1, "found 0 values"},
    {"1 0 nan 0\n", 1, "coordinate 2 'nan' is not finite"},
    {"1 0 0 inf\n", 1, "coordinate 3 'inf' is not finite"},
    {"1 -infinity 0 0\n", 1, "coordinate 1 '-infinity' is not finite"},
    {"1 0 1e400 0\n", 1, "coordinate 2 '1e400' is out of range"},
    {"2 0 0 0 1 3x 1\n", 1, "coordinate 5 '3x' is not a number"},
    {"1 0,5 0 0\n", 1, "coordinate 1 '0,5' is not a number"},
    {"1 0x10 0 0\n", 1, "coordinate 1 '0x10' is not a number"},
    {"1 ++1 0 0\n", 1, "coordinate 1 '++1' is not a number"},
    {"1 0 0 0\n\n\n\n1 0 0 -\n", 5, "coordinate 3 '-' is not a number"},
  };
  for (const Malformed& c : cases) {
    SCOPED_TRACE(c.text);
    std::istringstream is(c.text);
    Polylines p = {{Point_3(9, 9, 9)}};
    try {
      io::read_polylines(is, p);
      ADD_FAILURE() << "accepted";
    } catch (const Invalid_input_error& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("line " + std::to_string(c.line) + ": "), std::string::npos) << what;
      EXPECT_NE(what.find(c.message), std::string::npos) << what;
    }
    // Nothing is changed on failure.
    ASSERT_EQ(p.size(), 1u);
    EXPECT_EQ(p[0][0], Point_3(9, 9, 9));
  }
}

TEST(ReadPolylines, FileOverload)
{
  const std::string path = (std::filesystem::temp_directory_path() / "test_read_polylines.polylines.txt").string();
  {
    std::ofstream os(path);
    os << "2 1 2 3 4 5 6\n\n1 0 0 x\n";
  }
  Polylines p;
  try {
    io::read_polylines(path, p);
    ADD_FAILURE() << "accepted";
  } catch (const Invalid_input_error& e) {
    EXPECT_NE(std::string(e.what()).find(path + ", line 3: coordinate 3 'x'"), std::string::npos) << e.what();
  }
  {
    std::ofstream os(path);
    os << "2 1 2 3 4 5 6\n";
  }
  ASSERT_TRUE(io::read_polylines(path, p));
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0][1], Point_3(4, 5, 6));
  std::remove(path.c_str());
  EXPECT_FALSE(io::read_polylines(path, p));
}

} // namespace
