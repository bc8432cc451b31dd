// The files of the curves that the `feature_curves` tool writes besides -o:
// their types (`--types`), a PLY of vertices and edges (`--ply`) and an OBJ
// of lines (`--obj`).  The writers take streams and plain data, so that the
// tests check them without running the tool.
#ifndef FEATURE_CURVES_TOOL_CURVE_FILES_H
#define FEATURE_CURVES_TOOL_CURVE_FILES_H

#include "Colors.h"
#include "Types.h"

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <map>
#include <ostream>
#include <vector>

namespace feature_curves_tool {

/// Writes one word per polyline, "ridge" or "valley".
inline void write_types(std::ostream& os, const std::vector<fc::Feature_type>& types)
{
  for (fc::Feature_type t : types) os << type_name(t) << '\n';
}

/// The curves as a graph: identical points (the shared ends of curves that
/// meet) become one vertex.
struct Curve_graph
{
  std::vector<Point_3> vertices;
  std::vector<fc::Feature_type> vertex_types; ///< the type of the first curve through the vertex
  std::vector<std::vector<std::size_t>> curves; ///< vertex indices of each polyline

  Curve_graph(const std::vector<std::vector<Point_3>>& polylines, const std::vector<fc::Feature_type>& types)
  {
    std::map<std::array<double, 3>, std::size_t> index;
    for (std::size_t c = 0; c < polylines.size(); ++c) {
      std::vector<std::size_t> curve;
      for (const Point_3& p : polylines[c]) {
        const auto inserted = index.emplace(std::array<double, 3>{p.x(), p.y(), p.z()}, vertices.size());
        if (inserted.second) {
          vertices.push_back(p);
          vertex_types.push_back(c < types.size() ? types[c] : fc::Feature_type::NONE);
        }
        curve.push_back(inserted.first->second);
      }
      curves.push_back(std::move(curve));
    }
  }

  std::size_t number_of_edges() const
  {
    std::size_t n = 0;
    for (const auto& c : curves) n += c.empty() ? 0 : c.size() - 1;
    return n;
  }
};

namespace output_detail {

template <class T>
void put_binary(std::ostream& os, T value) // little-endian, as the PLY files declare
{
  unsigned char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  const std::uint16_t one = 1;
  unsigned char low = 0;
  std::memcpy(&low, &one, 1);
  if (low != 1) std::reverse(bytes, bytes + sizeof(T)); // a big-endian machine
  os.write(reinterpret_cast<const char*>(bytes), sizeof(T));
}

} // namespace output_detail

/// Writes the curves as a PLY with two elements: `vertex` (x y z as double,
/// red green blue) and `edge` (vertex1 vertex2 as int, red green blue, the
/// index of its polyline `curve` and its `type`, 1 ridge, 2 valley), the form
/// that MeshLab and CloudCompare display.  Curves that meet share the vertex.
inline void write_curves_ply(std::ostream& os, const std::vector<std::vector<Point_3>>& polylines,
                             const std::vector<fc::Feature_type>& types, bool binary)
{
  using output_detail::put_binary;
  const Curve_graph graph(polylines, types);
  os << "ply\n"
     << (binary ? "format binary_little_endian 1.0\n" : "format ascii 1.0\n")
     << "comment feature curves written by feature_curves (CGAL::Feature_curves): ridges red, valleys blue\n"
     << "element vertex " << graph.vertices.size() << "\n"
     << "property double x\nproperty double y\nproperty double z\n"
     << "property uchar red\nproperty uchar green\nproperty uchar blue\n"
     << "element edge " << graph.number_of_edges() << "\n"
     << "property int vertex1\nproperty int vertex2\n"
     << "property uchar red\nproperty uchar green\nproperty uchar blue\n"
     << "property int curve\nproperty uchar type\n"
     << "end_header\n";
  const std::streamsize precision = os.precision(17);
  for (std::size_t v = 0; v < graph.vertices.size(); ++v) {
    const Point_3& p = graph.vertices[v];
    const Rgb c = Colors::of(graph.vertex_types[v]);
    if (binary) {
      put_binary(os, double(p.x()));
      put_binary(os, double(p.y()));
      put_binary(os, double(p.z()));
      for (std::uint8_t x : c) put_binary(os, x);
    } else {
      os << p.x() << ' ' << p.y() << ' ' << p.z() << ' ' << int(c[0]) << ' ' << int(c[1]) << ' ' << int(c[2])
         << '\n';
    }
  }
  for (std::size_t k = 0; k < graph.curves.size(); ++k) {
    const fc::Feature_type type = k < types.size() ? types[k] : fc::Feature_type::NONE;
    const Rgb c = Colors::of(type);
    const auto& curve = graph.curves[k];
    for (std::size_t i = 1; i < curve.size(); ++i) {
      if (binary) {
        put_binary(os, std::int32_t(curve[i - 1]));
        put_binary(os, std::int32_t(curve[i]));
        for (std::uint8_t x : c) put_binary(os, x);
        put_binary(os, std::int32_t(k));
        put_binary(os, std::uint8_t(type));
      } else {
        os << curve[i - 1] << ' ' << curve[i] << ' ' << int(c[0]) << ' ' << int(c[1]) << ' ' << int(c[2]) << ' '
           << k << ' ' << int(type) << '\n';
      }
    }
  }
  os.precision(precision);
}

/// Writes the curves as Wavefront OBJ: `v` lines, then one `l` line per
/// polyline (1-based indices; a closed curve repeats its first vertex), in the
/// groups `ridges` and `valleys`.  Curves that meet share the vertex.
inline void write_curves_obj(std::ostream& os, const std::vector<std::vector<Point_3>>& polylines,
                             const std::vector<fc::Feature_type>& types)
{
  const Curve_graph graph(polylines, types);
  const std::streamsize precision = os.precision(17);
  os << "# feature curves written by feature_curves (CGAL::Feature_curves)\n"
     << "# " << graph.vertices.size() << " vertices, " << graph.curves.size() << " polylines\n";
  for (const Point_3& p : graph.vertices) os << "v " << p.x() << ' ' << p.y() << ' ' << p.z() << '\n';
  for (fc::Feature_type group : {fc::Feature_type::RIDGE, fc::Feature_type::VALLEY, fc::Feature_type::NONE}) {
    bool first = true;
    for (std::size_t k = 0; k < graph.curves.size(); ++k) {
      const fc::Feature_type type = k < types.size() ? types[k] : fc::Feature_type::NONE;
      if (type != group || graph.curves[k].size() < 2) continue;
      if (first) os << "g " << (group == fc::Feature_type::RIDGE ? "ridges" : group == fc::Feature_type::VALLEY ? "valleys" : "curves") << '\n';
      first = false;
      os << 'l';
      for (std::size_t v : graph.curves[k]) os << ' ' << v + 1;
      os << '\n';
    }
  }
  os.precision(precision);
}

} // namespace feature_curves_tool

#endif // FEATURE_CURVES_TOOL_CURVE_FILES_H
