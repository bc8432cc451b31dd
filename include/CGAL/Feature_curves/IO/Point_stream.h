// SPDX-License-Identifier: GPL-3.0-or-later
// Points read from a file chunk by chunk, never the whole file at once: what
// a tiled run reads clouds larger than memory with.
#ifndef CGAL_FEATURE_CURVES_IO_POINT_STREAM_H
#define CGAL_FEATURE_CURVES_IO_POINT_STREAM_H

#include <CGAL/Feature_curves/IO/internal/parse_number.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace CGAL {
namespace Feature_curves {
namespace IO {

/// \ingroup PkgFeatureCurvesRef
/// A file that cannot be read as points; the message names the file and,
/// where it makes sense, the line.
class Read_error : public std::runtime_error
{
public:
  /// An error with the message `message`.
  explicit Read_error(const std::string& message) : std::runtime_error(message) {}
};

/// \ingroup PkgFeatureCurvesRef
/// A chunk of points: coordinates `x y z` one after the other, and the
/// normals likewise when the file has them (else empty).
struct Point_chunk
{
  std::vector<double> xyz;     ///< 3 coordinates per point
  std::vector<double> normals; ///< 3 per point, or empty
  /// The number of points.
  std::size_t size() const { return xyz.size() / 3; }
  /// Empties the chunk.
  void clear()
  {
    xyz.clear();
    normals.clear();
  }
};

namespace internal {

inline bool ends_with(const std::string& s, const char* suffix)
{
  const std::size_t n = std::strlen(suffix);
  if (s.size() < n) return false;
  for (std::size_t i = 0; i < n; ++i)
    if (std::tolower(static_cast<unsigned char>(s[s.size() - n + i])) != suffix[i]) return false;
  return true;
}

// `x y z` (.xyz) or `x y z nx ny nz` (.pwn) then anything, one point per
// line: the extension decides, as in the tool's reader, so that a file reads
// the same tiled or whole.  Blank lines, lines whose first non-blank
// character is `#`, and a first line holding a single integer (the point
// count of some writers) are skipped.
class Xyz_stream
{
public:
  Xyz_stream(const std::string& path, bool with_normals)
    : m_path(path), m_in(path, std::ios::binary), m_normals(with_normals)
  {
    if (!m_in) throw Read_error("cannot open '" + path + "'");
  }

  bool has_normals() const { return m_normals; }
  std::uint64_t expected_size() const { return 0; }

  bool read(Point_chunk& chunk, std::size_t max_points)
  {
    chunk.clear();
    std::string line;
    while (chunk.size() < max_points && std::getline(m_in, line)) {
      ++m_line;
      double v[6];
      if (!parse_line(line, v)) continue;
      chunk.xyz.insert(chunk.xyz.end(), v, v + 3);
      if (m_normals) chunk.normals.insert(chunk.normals.end(), v + 3, v + 6);
    }
    if (m_in.bad()) throw Read_error("error while reading '" + m_path + "'");
    return chunk.size() > 0;
  }

private:
  // The values of one line into `v`; false for a line without a point.
  bool parse_line(const std::string& line, double v[6])
  {
    Tokenizer tokens(line);
    std::string_view token;
    if (!tokens.next(token) || token[0] == '#') return false;
    const bool first = m_first;
    m_first = false;
    if (first && tokens.count_remaining() == 0) {
      unsigned long long count = 0;
      if (parse_integer(token, count) == Number_status::OK) return false;
    }
    const std::size_t columns = m_normals ? 6 : 3, found = 1 + tokens.count_remaining();
    if (found < columns)
      fail(std::string(m_normals ? "expected 6 values (x y z nx ny nz)" : "expected 3 coordinates (x y z)") +
           ", found " + std::to_string(found));
    for (std::size_t j = 0; j < columns; ++j) {
      if (j > 0) tokens.next(token);
      const Number_status s = parse_double(token, v[j]);
      if (s != Number_status::OK)
        fail("value " + std::to_string(j + 1) + " '" + std::string(token) + "' is " + describe(s));
    }
    return true;
  }

  [[noreturn]] void fail(const std::string& what) const
  {
    throw Read_error("'" + m_path + "', line " + std::to_string(m_line) + ": " + what);
  }

  std::string m_path;
  std::ifstream m_in;
  bool m_normals = false, m_first = true;
  std::size_t m_line = 0;
};

// A PLY file whose first element is `vertex` with `x`, `y`, `z` (and
// optionally `nx`, `ny`, `nz`) among scalar properties of any type, in
// ASCII or binary of either byte order.  Elements after the vertices are
// not read.
class Ply_stream
{
public:
  explicit Ply_stream(const std::string& path) : m_path(path), m_in(path, std::ios::binary)
  {
    if (!m_in) throw Read_error("cannot open '" + path + "'");
    read_header();
  }

  bool has_normals() const { return m_field[3] >= 0; }
  std::uint64_t expected_size() const { return m_count; }

  bool read(Point_chunk& chunk, std::size_t max_points)
  {
    chunk.clear();
    const std::size_t n = std::size_t(std::min<std::uint64_t>(max_points, m_count - m_read));
    if (n == 0) return false;
    chunk.xyz.resize(3 * n);
    if (has_normals()) chunk.normals.resize(3 * n);
    if (m_ascii) read_ascii(chunk, n);
    else read_binary(chunk, n);
    m_read += n;
    return true;
  }

private:
  enum class Scalar { INT8, UINT8, INT16, UINT16, INT32, UINT32, FLOAT32, FLOAT64 };

  struct Property
  {
    std::string type;
    Scalar scalar = Scalar::FLOAT32;
    std::size_t size = 0, offset = 0;
  };

  static Scalar scalar_of(const std::string& t)
  {
    if (t == "char" || t == "int8") return Scalar::INT8;
    if (t == "uchar" || t == "uint8") return Scalar::UINT8;
    if (t == "short" || t == "int16") return Scalar::INT16;
    if (t == "ushort" || t == "uint16") return Scalar::UINT16;
    if (t == "int" || t == "int32") return Scalar::INT32;
    if (t == "uint" || t == "uint32") return Scalar::UINT32;
    if (t == "float" || t == "float32") return Scalar::FLOAT32;
    return Scalar::FLOAT64;
  }

  static std::size_t type_size(const std::string& t)
  {
    if (t == "char" || t == "uchar" || t == "int8" || t == "uint8") return 1;
    if (t == "short" || t == "ushort" || t == "int16" || t == "uint16") return 2;
    if (t == "int" || t == "uint" || t == "float" || t == "int32" || t == "uint32" || t == "float32") return 4;
    if (t == "double" || t == "float64") return 8;
    return 0;
  }

  [[noreturn]] void fail(const std::string& what) const
  {
    throw Read_error("'" + m_path + "'" + (m_line > 0 ? ", line " + std::to_string(m_line) : std::string()) + ": " +
                     what);
  }

  void read_header()
  {
    std::string line;
    bool in_vertex = false, seen_vertex = false;
    auto next_line = [&] {
      if (!std::getline(m_in, line)) fail("the header ends before 'end_header'");
      ++m_line;
      if (!line.empty() && line.back() == '\r') line.pop_back();
    };
    next_line();
    if (line != "ply") fail("not a PLY file (no 'ply' on the first line)");
    for (;;) {
      next_line();
      Tokenizer tokens(line);
      std::string_view word;
      if (!tokens.next(word)) continue;
      if (word == "end_header") break;
      if (word == "format") {
        std::string_view format;
        tokens.next(format);
        m_ascii = format == "ascii";
        m_swap = format == "binary_big_endian";
        if (!m_ascii && !m_swap && format != "binary_little_endian") fail("unknown format '" + std::string(format) + "'");
      } else if (word == "element") {
        std::string_view name, count;
        tokens.next(name);
        tokens.next(count);
        if (in_vertex || seen_vertex) {
          in_vertex = false;
          continue; // elements after the vertices are not read
        }
        if (name != "vertex") fail("the first element must be 'vertex', not '" + std::string(name) + "'");
        double c = 0;
        if (parse_double(count, c) != Number_status::OK || c < 0 || c != double(std::uint64_t(c)))
          fail("bad vertex count '" + std::string(count) + "'");
        m_count = std::uint64_t(c);
        in_vertex = seen_vertex = true;
      } else if (word == "property" && in_vertex) {
        std::string_view type, name;
        tokens.next(type);
        if (type == "list") fail("a list property in 'vertex' is not supported");
        tokens.next(name);
        Property p;
        p.type = std::string(type);
        p.size = type_size(p.type);
        if (p.size == 0) fail("unknown property type '" + p.type + "'");
        p.scalar = scalar_of(p.type);
        p.offset = m_record;
        m_record += p.size;
        const char* names[6] = {"x", "y", "z", "nx", "ny", "nz"};
        for (int f = 0; f < 6; ++f)
          if (name == names[f]) m_field[f] = int(m_properties.size());
        m_properties.push_back(p);
      }
    }
    if (!seen_vertex) fail("no 'vertex' element");
    for (int f = 0; f < 3; ++f)
      if (m_field[f] < 0) fail("the vertices have no x, y and z");
    if ((m_field[3] >= 0) != (m_field[4] >= 0) || (m_field[3] >= 0) != (m_field[5] >= 0))
      fail("the vertices have some of nx, ny, nz but not all");
    m_header_lines = m_line;
  }

  double decode(const char* bytes, const Property& p) const
  {
    unsigned char b[8];
    std::memcpy(b, bytes + p.offset, p.size);
    if (m_swap) std::reverse(b, b + p.size);
    switch (p.scalar) {
    case Scalar::FLOAT32: { float v; std::memcpy(&v, b, 4); return v; }
    case Scalar::FLOAT64: { double v; std::memcpy(&v, b, 8); return v; }
    case Scalar::INT8: { std::int8_t v; std::memcpy(&v, b, 1); return v; }
    case Scalar::UINT8: { std::uint8_t v; std::memcpy(&v, b, 1); return v; }
    case Scalar::INT16: { std::int16_t v; std::memcpy(&v, b, 2); return v; }
    case Scalar::UINT16: { std::uint16_t v; std::memcpy(&v, b, 2); return v; }
    case Scalar::INT32: { std::int32_t v; std::memcpy(&v, b, 4); return v; }
    default: { std::uint32_t v; std::memcpy(&v, b, 4); return v; }
    }
  }

  void read_binary(Point_chunk& chunk, std::size_t n)
  {
    m_buffer.resize(n * m_record);
    m_in.read(m_buffer.data(), std::streamsize(m_buffer.size()));
    if (std::size_t(m_in.gcount()) != m_buffer.size())
      throw Read_error("'" + m_path + "': the file ends after " + std::to_string(m_read + std::size_t(m_in.gcount()) / m_record) +
                       " of its " + std::to_string(m_count) + " vertices");
    for (std::size_t i = 0; i < n; ++i) {
      const char* record = m_buffer.data() + i * m_record;
      for (int f = 0; f < 3; ++f) chunk.xyz[3 * i + f] = decode(record, m_properties[std::size_t(m_field[f])]);
      if (has_normals())
        for (int f = 0; f < 3; ++f)
          chunk.normals[3 * i + f] = decode(record, m_properties[std::size_t(m_field[f + 3])]);
    }
  }

  void read_ascii(Point_chunk& chunk, std::size_t n)
  {
    std::string line;
    std::vector<double> values(m_properties.size());
    for (std::size_t i = 0; i < n;) {
      if (!std::getline(m_in, line))
        throw Read_error("'" + m_path + "': the file ends after " + std::to_string(m_read + i) + " of its " +
                         std::to_string(m_count) + " vertices");
      ++m_line;
      Tokenizer tokens(line);
      std::string_view token;
      std::size_t k = 0;
      while (k < values.size() && tokens.next(token)) {
        if (parse_double(token, values[k], true) != Number_status::OK)
          fail("'" + std::string(token) + "' is not a number");
        ++k;
      }
      if (k == 0) continue;
      if (k < values.size()) fail("expected " + std::to_string(values.size()) + " values");
      for (int f = 0; f < 3; ++f) chunk.xyz[3 * i + f] = values[std::size_t(m_field[f])];
      if (has_normals())
        for (int f = 0; f < 3; ++f) chunk.normals[3 * i + f] = values[std::size_t(m_field[f + 3])];
      ++i;
    }
  }

  std::string m_path;
  std::ifstream m_in;
  bool m_ascii = false, m_swap = false;
  std::uint64_t m_count = 0, m_read = 0;
  std::vector<Property> m_properties;
  int m_field[6] = {-1, -1, -1, -1, -1, -1};
  std::size_t m_record = 0, m_line = 0, m_header_lines = 0;
  std::vector<char> m_buffer;
};

} // namespace internal

/*!
  \ingroup PkgFeatureCurvesRef
  Reads the points of a file chunk by chunk, so that a file of any size is
  read in the memory of one chunk: `.xyz` (`x y z` a line) and `.pwn`
  (`x y z nx ny nz`), then anything on the line, `.ply` (ASCII or binary of either byte order,
  its `vertex` element first, with `x y z` and optionally `nx ny nz` of any
  scalar type; other properties are skipped).
  \code
  CGAL::Feature_curves::IO::Point_stream in("big.ply");
  CGAL::Feature_curves::IO::Point_chunk chunk;
  while (in.read(chunk, 1 << 20)) ...;  // chunk.size() points
  \endcode
*/
class Point_stream
{
public:
  /// Opens `path` and reads its header.
  /// \throws Read_error if it cannot be opened, its extension is unknown or its header is bad.
  explicit Point_stream(const std::string& path)
  {
    if (internal::ends_with(path, ".ply")) m_ply = std::make_unique<internal::Ply_stream>(path);
    else if (internal::ends_with(path, ".xyz") || internal::ends_with(path, ".pwn"))
      m_xyz = std::make_unique<internal::Xyz_stream>(path, internal::ends_with(path, ".pwn"));
    else throw Read_error("'" + path + "': a streamed input must be .xyz, .pwn or .ply");
  }

  /// Whether the points come with normals.
  bool has_normals() const { return m_ply ? m_ply->has_normals() : m_xyz->has_normals(); }
  /// The number of points the header announces (PLY), 0 when unknown.
  std::uint64_t expected_size() const { return m_ply ? m_ply->expected_size() : m_xyz->expected_size(); }
  /// The next at most `max_points` points into `chunk`; false at the end of the file.
  /// \throws Read_error on a bad line or a truncated file.
  bool read(Point_chunk& chunk, std::size_t max_points)
  {
    return m_ply ? m_ply->read(chunk, max_points) : m_xyz->read(chunk, max_points);
  }

private:
  std::unique_ptr<internal::Ply_stream> m_ply;
  std::unique_ptr<internal::Xyz_stream> m_xyz;
};

} // namespace IO
} // namespace Feature_curves
} // namespace CGAL

#endif // CGAL_FEATURE_CURVES_IO_POINT_STREAM_H
