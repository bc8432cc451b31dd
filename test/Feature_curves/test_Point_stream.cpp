// Tests of IO::Point_stream, the chunked reader of tiled runs: the rules of
// the tool's own readers for .xyz and .pwn (the extension decides the
// columns, trailing columns and a count line are skipped), binary PLY of
// several scalar types and both byte orders, chunks across the file, and the
// refusals with the file and the line.
#include <CGAL/Feature_curves/IO/Point_stream.h>

#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace IO = CGAL::Feature_curves::IO;
namespace fs = std::filesystem;

namespace {

std::string temporary(const std::string& name)
{
  return (fs::temp_directory_path() / ("feature_curves_stream_" + std::to_string(::getpid()) + "_" + name)).string();
}

struct Read_back
{
  std::vector<double> xyz, normals;
  std::size_t chunks = 0;
  bool has_normals = false;
};

Read_back read_all(const std::string& path, std::size_t chunk_points)
{
  IO::Point_stream in(path);
  Read_back r;
  r.has_normals = in.has_normals();
  IO::Point_chunk chunk;
  while (in.read(chunk, chunk_points)) {
    ++r.chunks;
    EXPECT_LE(chunk.size(), chunk_points);
    r.xyz.insert(r.xyz.end(), chunk.xyz.begin(), chunk.xyz.end());
    r.normals.insert(r.normals.end(), chunk.normals.begin(), chunk.normals.end());
  }
  return r;
}

std::string refusal(const std::string& path)
{
  try {
    read_all(path, 2);
  } catch (const IO::Read_error& e) {
    return e.what();
  }
  return "";
}

void write_text(const std::string& path, const std::string& text)
{
  std::ofstream out(path, std::ios::binary);
  out << text;
}

TEST(PointStream, XyzReadsThreeColumnsAndSkipsTheRestCommentsAndACountLine)
{
  const std::string path = temporary("a.xyz");
  write_text(path, "3\n# a comment\n1 2 3 extra columns\n\n  4 5 6 0 0 1\n7 8 9\n");
  const Read_back r = read_all(path, 2);
  EXPECT_FALSE(r.has_normals);
  EXPECT_EQ(r.xyz, (std::vector<double>{1, 2, 3, 4, 5, 6, 7, 8, 9}));
  EXPECT_TRUE(r.normals.empty());
  EXPECT_EQ(r.chunks, 2u);
  fs::remove(path);
}

TEST(PointStream, PwnReadsAPointAndItsNormalALine)
{
  const std::string path = temporary("a.pwn");
  write_text(path, "1 2 3 0 0 1 label\n4 5 6 0 1 0\n");
  const Read_back r = read_all(path, 10);
  EXPECT_TRUE(r.has_normals);
  EXPECT_EQ(r.xyz, (std::vector<double>{1, 2, 3, 4, 5, 6}));
  EXPECT_EQ(r.normals, (std::vector<double>{0, 0, 1, 0, 1, 0}));
  fs::remove(path);
}

TEST(PointStream, BinaryPlyOfMixedTypesInBothByteOrders)
{
  for (const bool big : {false, true}) {
    const std::string path = temporary(big ? "big.ply" : "little.ply");
    std::ofstream out(path, std::ios::binary);
    out << "ply\nformat " << (big ? "binary_big_endian" : "binary_little_endian")
        << " 1.0\ncomment x as double, y as float, z as short, a byte between\nelement vertex 2\n"
           "property double x\nproperty uchar label\nproperty float y\nproperty int16 z\nend_header\n";
    auto put = [&](const void* v, std::size_t n) {
      unsigned char b[8];
      std::memcpy(b, v, n);
      if (big) std::reverse(b, b + n);
      out.write(reinterpret_cast<const char*>(b), std::streamsize(n));
    };
    for (int i = 0; i < 2; ++i) {
      const double x = 0.5 + i;
      const std::uint8_t label = 7;
      const float y = -2.25f * float(i + 1);
      const std::int16_t z = std::int16_t(-300 * (i + 1));
      put(&x, 8);
      put(&label, 1);
      put(&y, 4);
      put(&z, 2);
    }
    out.close();
    const Read_back r = read_all(path, 1);
    EXPECT_FALSE(r.has_normals);
    EXPECT_EQ(r.xyz, (std::vector<double>{0.5, -2.25, -300, 1.5, -4.5, -600})) << path;
    EXPECT_EQ(r.chunks, 2u);
    fs::remove(path);
  }
}

TEST(PointStream, BadFilesAreRefusedWithTheFileAndTheLine)
{
  const std::string xyz = temporary("bad.xyz"), pwn = temporary("bad.pwn"), other = temporary("bad.las");
  write_text(xyz, "1 2 3\n1 2\n");
  std::string message = refusal(xyz);
  EXPECT_NE(message.find("bad.xyz', line 2: expected 3 coordinates (x y z), found 2"), std::string::npos) << message;
  write_text(xyz, "1 2 3\n1 inf 3\n");
  message = refusal(xyz);
  EXPECT_NE(message.find("line 2: value 2 'inf' is"), std::string::npos) << message;
  write_text(pwn, "1 2 3 0 0\n");
  message = refusal(pwn);
  EXPECT_NE(message.find("line 1: expected 6 values (x y z nx ny nz), found 5"), std::string::npos) << message;
  write_text(other, "1 2 3\n");
  message = refusal(other);
  EXPECT_NE(message.find("must be .xyz, .pwn or .ply"), std::string::npos) << message;
  for (const std::string& f : {xyz, pwn, other}) fs::remove(f);
}

} // namespace
