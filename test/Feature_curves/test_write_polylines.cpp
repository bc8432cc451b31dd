// Tests of CGAL/Feature_curves/IO/write_polylines.h.
#include <CGAL/Feature_curves/IO/write_polylines.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Simple_cartesian.h>

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <limits>
#include <locale>
#include <sstream>
#include <string>
#include <vector>

namespace {

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef Kernel::Point_3 Point_3;
typedef std::vector<std::vector<Point_3>> Polylines;

namespace io = CGAL::Feature_curves::IO;

std::string written(const Polylines& polylines)
{
  std::ostringstream os;
  EXPECT_TRUE(io::write_polylines(os, polylines));
  return os.str();
}

std::string temporary_path(const std::string& name)
{
  return (std::filesystem::temp_directory_path() / ("test_write_polylines_" + name)).string();
}

TEST(WritePolylines, OnePolylinePerLineCountThenCoordinates)
{
  const Polylines polylines = {{Point_3(0, 0.5, 1), Point_3(1, 2, 3)}, {Point_3(-4, 5, -6)}};
  EXPECT_EQ(written(polylines), "2 0 0.5 1 1 2 3\n1 -4 5 -6\n");
}

TEST(WritePolylines, SeventeenSignificantDigits)
{
  EXPECT_EQ(written({{Point_3(0.1, 1.0 / 3.0, 2e-300)}}),
            "1 0.10000000000000001 0.33333333333333331 2.0000000000000001e-300\n");
}

TEST(WritePolylines, EmptyRangeAndEmptyPolyline)
{
  EXPECT_EQ(written({}), "");
  EXPECT_EQ(written({{}, {Point_3(1, 1, 1)}}), "0\n1 1 1 1\n");
}

TEST(WritePolylines, RestoresTheStreamState)
{
  std::ostringstream os;
  os << std::fixed << std::setprecision(3) << std::showpos;
  ASSERT_TRUE(io::write_polylines(os, Polylines{{Point_3(1.5, 2, 3)}}));
  EXPECT_EQ(os.str(), "1 1.5 2 3\n"); // neither fixed nor showpos leaked into the file
  EXPECT_EQ(os.precision(), 3);
  EXPECT_TRUE(os.flags() & std::ios::fixed);
  EXPECT_TRUE(os.flags() & std::ios::showpos);
}

// A locale whose decimal separator is a comma, built without relying on
// installed system locales.
struct Comma_numpunct : std::numpunct<char>
{
  char do_decimal_point() const override { return ','; }
  char do_thousands_sep() const override { return '.'; }
  std::string do_grouping() const override { return "\3"; }
};

TEST(WritePolylines, ClassicLocaleWhateverTheStreams)
{
  std::ostringstream os;
  os.imbue(std::locale(std::locale::classic(), new Comma_numpunct));
  os << 1234.5; // the stream does use the comma
  EXPECT_EQ(os.str(), "1.234,5");
  os.str("");
  ASSERT_TRUE(io::write_polylines(os, Polylines{{Point_3(1234.5, 0.25, 1e6)}}));
  EXPECT_EQ(os.str(), "1 1234.5 0.25 1000000\n");
  os.str("");
  os << 0.5; // and gets its locale back
  EXPECT_EQ(os.str(), "0,5");
}

TEST(WritePolylines, RefusesNonFiniteCoordinatesAndWritesNothing)
{
  for (double bad : {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
                     -std::numeric_limits<double>::infinity()}) {
    std::ostringstream os;
    const Polylines polylines = {{Point_3(0, 0, 0), Point_3(1, 1, 1)}, {Point_3(0, bad, 0)}};
    EXPECT_FALSE(io::write_polylines(os, polylines));
    EXPECT_TRUE(os.fail());
    EXPECT_EQ(os.str(), "");
  }
}

TEST(WritePolylines, OtherKernelsAndContainers)
{
  typedef CGAL::Simple_cartesian<float>::Point_3 Float_point;
  std::vector<std::vector<Float_point>> polylines = {{Float_point(0.5f, 1.f, 2.f)}};
  std::ostringstream os;
  ASSERT_TRUE(io::write_polylines(os, polylines));
  EXPECT_EQ(os.str(), "1 0.5 1 2\n");
}

TEST(WritePolylines, FileOverload)
{
  const std::string path = temporary_path("file.polylines.txt");
  ASSERT_TRUE(io::write_polylines(path, Polylines{{Point_3(1, 2, 3), Point_3(4, 5, 6)}}));
  std::ifstream is(path);
  std::stringstream content;
  content << is.rdbuf();
  EXPECT_EQ(content.str(), "2 1 2 3 4 5 6\n");
  std::remove(path.c_str());
}

TEST(WritePolylines, FileOverloadReportsFailure)
{
  EXPECT_FALSE(io::write_polylines(temporary_path("no_such_folder/x.polylines.txt"), Polylines{}));
  const std::string path = temporary_path("nan.polylines.txt");
  EXPECT_FALSE(io::write_polylines(
    path, Polylines{{Point_3(std::numeric_limits<double>::quiet_NaN(), 0, 0)}}));
  EXPECT_EQ(std::filesystem::file_size(path), 0u);
  std::remove(path.c_str());
}

} // namespace
