// SPDX-License-Identifier: GPL-3.0-or-later
// The files of a tiled run, all in one folder: each tile's points (binary
// doubles, x y z and the normal when the input has one), grouped by the
// blocks of a 32^3 grid over the tile's box with the offset of each block,
// so that the halo of a neighbouring tile reads only the blocks it needs;
// per-point results in files of the same order; and the outputs of each
// step, each written under a temporary name and renamed into place, so that
// a step killed half way leaves no file that a later step would trust.
#ifndef CGAL_FEATURE_CURVES_INTERNAL_TILES_TILE_FILES_H
#define CGAL_FEATURE_CURVES_INTERNAL_TILES_TILE_FILES_H

#include <CGAL/Feature_curves/Tile_file_error.h>
#include <CGAL/Feature_curves/internal/tiles/Tile_plan.h>

#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <numeric>
#include <string>
#include <vector>

namespace CGAL {
namespace Feature_curves {
namespace internal {
namespace tiles {

using CGAL::Feature_curves::Tile_file_error;

inline std::string tile_file(const std::string& folder, const std::string& name, std::size_t tile,
                             const char* extension)
{
  return (std::filesystem::path(folder) / (name + "_" + std::to_string(tile) + "." + extension)).string();
}

inline std::string run_file(const std::string& folder, const char* name)
{
  return (std::filesystem::path(folder) / name).string();
}

// A file written under a temporary name beside `path`, renamed onto it by
// commit(); destroyed uncommitted, it removes the temporary.
class Output_file
{
public:
  explicit Output_file(const std::string& path) : m_path(path)
  {
    std::string pattern = path + ".tmp-XXXXXX";
    std::vector<char> name(pattern.begin(), pattern.end());
    name.push_back('\0');
    const int fd = ::mkstemp(name.data());
    if (fd < 0) throw Tile_file_error("cannot write '" + path + "': " + std::strerror(errno));
    m_temporary = name.data();
    m_file = ::fdopen(fd, "wb");
    if (!m_file) {
      ::close(fd);
      throw Tile_file_error("cannot write '" + path + "': " + std::strerror(errno));
    }
    std::setvbuf(m_file, nullptr, _IOFBF, 1 << 16);
  }
  Output_file(const Output_file&) = delete;
  Output_file& operator=(const Output_file&) = delete;
  ~Output_file()
  {
    if (m_file) std::fclose(m_file);
    if (!m_committed) std::remove(m_temporary.c_str());
  }

  void write(const void* data, std::size_t bytes)
  {
    if (bytes > 0 && std::fwrite(data, 1, bytes, m_file) != bytes)
      throw Tile_file_error("cannot write '" + m_path + "': " + std::strerror(errno));
  }
  template <class T>
  void write_vector(const std::vector<T>& v)
  {
    const std::uint64_t n = v.size();
    write(&n, sizeof n);
    write(v.data(), v.size() * sizeof(T));
  }
  void commit()
  {
    const int closed = std::fclose(m_file);
    m_file = nullptr;
    if (closed != 0) throw Tile_file_error("cannot write '" + m_path + "': " + std::strerror(errno));
    if (std::rename(m_temporary.c_str(), m_path.c_str()) != 0)
      throw Tile_file_error("cannot rename onto '" + m_path + "': " + std::strerror(errno));
    m_committed = true;
  }

private:
  std::string m_path, m_temporary;
  std::FILE* m_file = nullptr;
  bool m_committed = false;
};

// A whole file written at once, atomically.
template <class T>
void write_file(const std::string& path, const std::vector<T>& v)
{
  Output_file out(path);
  out.write(v.data(), v.size() * sizeof(T));
  out.commit();
}

class Input_file
{
public:
  explicit Input_file(const std::string& path) : m_path(path), m_file(std::fopen(path.c_str(), "rb"))
  {
    if (!m_file) throw Tile_file_error("cannot read '" + path + "': " + std::strerror(errno));
  }
  Input_file(const Input_file&) = delete;
  Input_file& operator=(const Input_file&) = delete;
  ~Input_file() { std::fclose(m_file); }

  std::uint64_t size() const
  {
    std::error_code e;
    return std::filesystem::file_size(m_path, e);
  }
  void read_at(std::uint64_t offset, void* data, std::size_t bytes)
  {
    if (bytes == 0) return;
    if (::fseeko(m_file, off_t(offset), SEEK_SET) != 0 || std::fread(data, 1, bytes, m_file) != bytes)
      throw Tile_file_error("'" + m_path + "' is truncated");
  }
  void read(void* data, std::size_t bytes)
  {
    if (bytes > 0 && std::fread(data, 1, bytes, m_file) != bytes) throw Tile_file_error("'" + m_path + "' is truncated");
  }
  template <class T>
  std::vector<T> read_vector()
  {
    std::uint64_t n = 0;
    read(&n, sizeof n);
    std::vector<T> v(n);
    read(v.data(), n * sizeof(T));
    return v;
  }

private:
  std::string m_path;
  std::FILE* m_file;
};

template <class T>
std::vector<T> read_file(const std::string& path)
{
  Input_file in(path);
  std::vector<T> v(in.size() / sizeof(T));
  in.read(v.data(), v.size() * sizeof(T));
  return v;
}

// The blocks of a tile: a grid of `side`^3 over its box.
struct Block_grid
{
  static constexpr int side = 32;
  Box box;

  int coordinate(double x, int a) const
  {
    const double w = box.hi[std::size_t(a)] - box.lo[std::size_t(a)];
    if (!(w > 0)) return 0;
    const double c = std::floor((x - box.lo[std::size_t(a)]) / w * side);
    return int(std::min(double(side - 1), std::max(0.0, c)));
  }
  std::uint32_t block_of(const double* p) const
  {
    return std::uint32_t((coordinate(p[0], 0) * side + coordinate(p[1], 1)) * side + coordinate(p[2], 2));
  }
  static std::size_t blocks() { return std::size_t(side) * side * side; }
};

// The records of the tiles' point files: 3 doubles, or 6 with normals.
struct Record_layout
{
  std::size_t doubles = 3;
  std::size_t bytes() const { return doubles * sizeof(double); }
};

// Appends the input's points to one unsorted file per tile, through a
// buffer of its own per tile.
class Tile_binner
{
public:
  Tile_binner(const std::string& folder, const Tile_plan& plan, Record_layout layout)
    : m_plan(plan), m_layout(layout), m_counts(plan.size(), 0), m_buffers(plan.size())
  {
    for (std::size_t t = 0; t < plan.size(); ++t)
      m_files.push_back(std::make_unique<Output_file>(tile_file(folder, "unsorted", t, "pts")));
  }

  void add(const double* xyz, const double* normal)
  {
    const std::size_t t = std::size_t(m_plan.tile_of(xyz));
    std::vector<double>& buffer = m_buffers[t];
    buffer.insert(buffer.end(), xyz, xyz + 3);
    if (m_layout.doubles == 6) buffer.insert(buffer.end(), normal, normal + 3);
    ++m_counts[t];
    if (buffer.size() >= flush_doubles) flush(t);
  }

  std::vector<std::uint64_t> commit()
  {
    for (std::size_t t = 0; t < m_files.size(); ++t) {
      flush(t);
      m_files[t]->commit();
    }
    return m_counts;
  }

private:
  static constexpr std::size_t flush_doubles = 1 << 15;

  void flush(std::size_t t)
  {
    m_files[t]->write(m_buffers[t].data(), m_buffers[t].size() * sizeof(double));
    m_buffers[t].clear();
  }

  const Tile_plan& m_plan;
  Record_layout m_layout;
  std::vector<std::unique_ptr<Output_file>> m_files;
  std::vector<std::uint64_t> m_counts;
  std::vector<std::vector<double>> m_buffers;
};

// Sorts the unsorted points of tile `t` by block (keeping the input order
// within a block: a counting sort), into its point file and its block offsets.
inline void sort_tile_file(const std::string& folder, const Tile_plan& plan, Record_layout layout, std::size_t t)
{
  const std::string unsorted = tile_file(folder, "unsorted", t, "pts");
  const std::vector<double> records = read_file<double>(unsorted);
  const std::size_t n = records.size() / layout.doubles;
  Block_grid grid{plan.tiles[t]};
  std::vector<std::uint32_t> block(n);
  std::vector<std::uint64_t> offsets(Block_grid::blocks() + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    block[i] = grid.block_of(&records[i * layout.doubles]);
    ++offsets[block[i] + 1];
  }
  std::partial_sum(offsets.begin(), offsets.end(), offsets.begin());
  std::vector<std::uint64_t> next(offsets.begin(), offsets.end() - 1);
  std::vector<double> sorted(records.size());
  for (std::size_t i = 0; i < n; ++i)
    std::copy_n(&records[i * layout.doubles], layout.doubles, &sorted[next[block[i]]++ * layout.doubles]);
  write_file(tile_file(folder, "tile", t, "pts"), sorted);
  write_file(tile_file(folder, "tile", t, "blocks"), offsets);
  std::remove(unsorted.c_str());
}

// The ranges of records of tile `t`'s files whose block meets `box`, as
// (first record, end) pairs; the records of a range need not all lie in `box`.
inline std::vector<std::pair<std::uint64_t, std::uint64_t>>
block_ranges(const Tile_plan& plan, const std::vector<std::uint64_t>& offsets, std::size_t t, const Box& box)
{
  std::vector<std::pair<std::uint64_t, std::uint64_t>> ranges;
  const Box& own = plan.tiles[t];
  if (!own.intersects(box)) return ranges;
  Block_grid grid{own};
  int lo[3], hi[3];
  for (int a = 0; a < 3; ++a) {
    lo[a] = grid.coordinate(std::max(box.lo[std::size_t(a)], own.lo[std::size_t(a)]), a);
    hi[a] = grid.coordinate(std::min(box.hi[std::size_t(a)], own.hi[std::size_t(a)]), a);
  }
  const int s = Block_grid::side;
  for (int x = lo[0]; x <= hi[0]; ++x)
    for (int y = lo[1]; y <= hi[1]; ++y) {
      const std::size_t first = std::size_t((x * s + y) * s + lo[2]), last = std::size_t((x * s + y) * s + hi[2]);
      const std::uint64_t begin = offsets[first], end = offsets[last + 1];
      if (begin == end) continue;
      if (!ranges.empty() && ranges.back().second == begin) ranges.back().second = end;
      else ranges.emplace_back(begin, end);
    }
  return ranges;
}

// Reads the records of `ranges` from a file of `record_bytes` per record.
inline std::vector<char> read_ranges(const std::string& path, std::size_t record_bytes,
                                     const std::vector<std::pair<std::uint64_t, std::uint64_t>>& ranges)
{
  std::uint64_t total = 0;
  for (const auto& r : ranges) total += r.second - r.first;
  std::vector<char> data(total * record_bytes);
  if (total == 0) return data;
  Input_file in(path);
  std::uint64_t at = 0;
  for (const auto& r : ranges) {
    in.read_at(r.first * record_bytes, &data[at * record_bytes], (r.second - r.first) * record_bytes);
    at += r.second - r.first;
  }
  return data;
}

// The points of the tiles of a plan that lie in a box, with where each comes
// from: the tile and its record in the tile's files; and optionally the
// records of another file of each tile in the same order (results of an
// earlier step), `extra_bytes` each.
struct Region
{
  std::vector<double> records; // layout.doubles per point
  std::vector<std::uint32_t> tile;
  std::vector<std::uint64_t> record;
  std::vector<char> extra;
  std::size_t size() const { return tile.size(); }
};

// The points of every tile that lie in `box` (of tile `own` all its points,
// the others through the blocks that meet the box); with `extra_name`, the
// records of the tiles' files `extra_name`_t.`extra_extension`.
inline Region read_region(const std::string& folder, const Tile_plan& plan, Record_layout layout, std::size_t own,
                          const Box& box, const char* extra_name = nullptr, const char* extra_extension = nullptr,
                          std::size_t extra_bytes = 0)
{
  Region region;
  for (int t : plan.tiles_meeting(box)) {
    const std::vector<std::uint64_t> offsets =
      read_file<std::uint64_t>(tile_file(folder, "tile", std::size_t(t), "blocks"));
    std::vector<std::pair<std::uint64_t, std::uint64_t>> ranges;
    if (std::size_t(t) == own) ranges.emplace_back(0, offsets.back());
    else ranges = block_ranges(plan, offsets, std::size_t(t), box);
    const std::vector<char> data =
      read_ranges(tile_file(folder, "tile", std::size_t(t), "pts"), layout.bytes(), ranges);
    std::vector<char> extra;
    if (extra_name)
      extra = read_ranges(tile_file(folder, extra_name, std::size_t(t), extra_extension), extra_bytes, ranges);
    const double* d = reinterpret_cast<const double*>(data.data());
    std::size_t i = 0;
    for (const auto& r : ranges)
      for (std::uint64_t j = r.first; j < r.second; ++j, ++i) {
        const double* p = d + i * layout.doubles;
        if (std::size_t(t) != own && !box.contains(p)) continue;
        region.records.insert(region.records.end(), p, p + layout.doubles);
        region.tile.push_back(std::uint32_t(t));
        region.record.push_back(j);
        if (extra_name) region.extra.insert(region.extra.end(), &extra[i * extra_bytes], &extra[(i + 1) * extra_bytes]);
      }
  }
  return region;
}

} // namespace tiles
} // namespace internal
} // namespace Feature_curves
} // namespace CGAL

#endif // CGAL_FEATURE_CURVES_INTERNAL_TILES_TILE_FILES_H
