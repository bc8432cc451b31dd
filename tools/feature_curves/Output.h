// The files that the `feature_curves` tool writes, and how it writes them.
//
// Every output goes to a temporary file in the folder of its destination,
// created before the detection runs (so that a bad path fails early) and
// renamed onto the destination only once every output is complete: a run that
// fails or is interrupted leaves the destinations as they were, and no partial
// file.  The writers take streams and plain data, so that the tests check them
// without running the tool.
#ifndef FEATURE_CURVES_TOOL_OUTPUT_H
#define FEATURE_CURVES_TOOL_OUTPUT_H

#include "Input.h"

#include <CGAL/AABB_segment_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Feature_curves/Principal_curvatures.h>
#include <CGAL/Feature_curves/fit_parametric_curves.h>
#include <CGAL/IO/io.h>
#include <CGAL/Point_set_3/IO/PLY.h>

#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <memory>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace feature_curves_tool {

namespace fc = CGAL::Feature_curves;

/// An output that cannot be written; `what()` names the file.
class Output_error : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};

/// A file written under a temporary name in the folder of `path`, then renamed
/// onto `path` by `commit()`; destroyed uncommitted, it removes the temporary
/// file and leaves `path` untouched.  The rename is atomic on POSIX file
/// systems: a reader sees the old file or the whole new one.
class Atomic_output
{
public:
  /// Creates the temporary file.
  /// \throws Output_error if `path` is a folder or its folder is not writable.
  explicit Atomic_output(const std::string& path) : m_path(path)
  {
    namespace fs = std::filesystem;
    std::error_code error;
    if (fs::is_directory(path, error)) throw Output_error("cannot write '" + path + "': it is a folder");
    const fs::path target(path);
    const fs::path folder = target.has_parent_path() ? target.parent_path() : fs::path(".");
    std::string pattern = (folder / ("." + target.filename().string() + ".tmp-XXXXXX")).string();
    std::vector<char> name(pattern.begin(), pattern.end());
    name.push_back('\0');
    const int fd = ::mkstemp(name.data());
    if (fd < 0)
      throw Output_error("cannot write '" + path + "': " + std::strerror(errno));
    m_temporary = name.data();
    // mkstemp creates the file for its owner only; give it the mode that the
    // destination has, or that a new file would get.
    struct stat existing;
    ::fchmod(fd, ::stat(path.c_str(), &existing) == 0 ? (existing.st_mode & 07777) : new_file_mode());
    ::close(fd);
  }

  Atomic_output(const Atomic_output&) = delete;
  Atomic_output& operator=(const Atomic_output&) = delete;

  ~Atomic_output()
  {
    if (m_committed) return;
    m_stream.reset();
    std::remove(m_temporary.c_str());
  }

  const std::string& path() const { return m_path; }
  const std::string& temporary_path() const { return m_temporary; }

  /// The stream on the temporary file (opened on the first call).
  std::ostream& stream()
  {
    if (!m_stream) {
      m_stream = std::make_unique<std::ofstream>(m_temporary, std::ios::binary | std::ios::trunc);
      if (!*m_stream) throw Output_error("cannot write '" + m_path + "'");
    }
    return *m_stream;
  }

  /// Closes the stream, if opened.  \throws Output_error if writing failed.
  void close()
  {
    if (!m_stream) return;
    m_stream->close();
    const bool failed = m_stream->fail();
    m_stream.reset();
    if (failed) throw Output_error("error while writing '" + m_path + "' (disk full?)");
  }

  /// Closes the file and renames it onto the destination.
  /// \throws Output_error if writing or renaming failed.
  void commit()
  {
    close();
    if (std::rename(m_temporary.c_str(), m_path.c_str()) != 0)
      throw Output_error("cannot write '" + m_path + "': " + std::strerror(errno));
    m_committed = true;
  }

private:
  static mode_t new_file_mode()
  {
    const mode_t mask = ::umask(0); // reading the mask sets it: put it back
    ::umask(mask);
    return 0666 & ~mask;
  }

  std::string m_path, m_temporary;
  std::unique_ptr<std::ofstream> m_stream;
  bool m_committed = false;
};

typedef std::array<std::uint8_t, 3> Rgb;

/// The colours of the outputs.
struct Colors
{
  static constexpr Rgb ridge = {200, 30, 30};
  static constexpr Rgb valley = {30, 80, 210};
  static constexpr Rgb no_type = {20, 20, 20};
  static constexpr Rgb point = {190, 190, 190};
  static constexpr Rgb candidate = {235, 195, 40};
  static constexpr Rgb feature_point = {240, 120, 20};

  static Rgb of(fc::Feature_type type)
  {
    return type == fc::Feature_type::RIDGE ? ridge : type == fc::Feature_type::VALLEY ? valley : no_type;
  }
};

inline const char* type_name(fc::Feature_type t)
{
  switch (t) {
  case fc::Feature_type::RIDGE: return "ridge";
  case fc::Feature_type::VALLEY: return "valley";
  default: return "none";
  }
}

/// Writes one word per polyline, "ridge" or "valley".
inline void write_types(std::ostream& os, const std::vector<fc::Feature_type>& types)
{
  for (fc::Feature_type t : types) os << type_name(t) << '\n';
}

/// Reads what `write_types()` writes: one word per line, blank lines skipped.
/// \throws Input_error naming the file and the line of any other word, or if
/// the count differs from `expected`.
inline std::vector<fc::Feature_type> read_types(const std::string& filename, std::size_t expected)
{
  std::ifstream is(filename);
  if (!is) throw Input_error("'" + filename + "': cannot open");
  std::vector<fc::Feature_type> types;
  std::string line;
  std::size_t line_number = 0;
  while (std::getline(is, line)) {
    ++line_number;
    CGAL::Feature_curves::IO::internal::Tokenizer tokens(line);
    std::string_view word;
    if (!tokens.next(word)) continue;
    if (word == "ridge") types.push_back(fc::Feature_type::RIDGE);
    else if (word == "valley") types.push_back(fc::Feature_type::VALLEY);
    else if (word == "none") types.push_back(fc::Feature_type::NONE);
    else
      throw Input_error("'" + filename + "', line " + std::to_string(line_number) + ": '" + std::string(word) +
                        "' is not a type (expected ridge, valley or none)");
  }
  if (is.bad()) throw Input_error("'" + filename + "': read error");
  if (types.size() != expected)
    throw Input_error("'" + filename + "': " + std::to_string(types.size()) + " types for " +
                      std::to_string(expected) + " polylines");
  return types;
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

/// The last phase that a point reached.
enum class Point_phase : std::uint8_t
{
  NONE = 0,          ///< not a candidate
  CANDIDATE = 1,     ///< a candidate of phase 1 that phase 2 rejected
  FEATURE_POINT = 2, ///< a feature point of phase 2 that no curve passes
  ON_CURVE = 3       ///< a feature point within omega of a curve of its type
};

/// The phase of each point, from the labels of phases 1 and 2 (one per point)
/// and the final curves: a feature point is on a curve when a curve of its type
/// passes within `omega` (the step and the reach of phase 3).
inline std::vector<Point_phase> classify_points(const Point_set& points,
                                                const std::vector<fc::Feature_type>& candidates,
                                                const std::vector<fc::Feature_type>& features,
                                                const std::vector<std::vector<Point_3>>& polylines,
                                                const std::vector<fc::Feature_type>& types, double omega)
{
  typedef Kernel::Segment_3 Segment;
  typedef std::vector<Segment>::const_iterator Iterator;
  typedef CGAL::AABB_segment_primitive<Kernel, Iterator> Primitive;
  typedef CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>> Tree;

  std::vector<Point_phase> phases(points.size(), Point_phase::NONE);
  std::size_t i = 0;
  for (auto it = points.begin(); it != points.end(); ++it, ++i) {
    if (i < features.size() && features[i] != fc::Feature_type::NONE) phases[i] = Point_phase::FEATURE_POINT;
    else if (i < candidates.size() && candidates[i] != fc::Feature_type::NONE) phases[i] = Point_phase::CANDIDATE;
  }
  for (fc::Feature_type type : {fc::Feature_type::RIDGE, fc::Feature_type::VALLEY}) {
    std::vector<Segment> segments;
    for (std::size_t k = 0; k < polylines.size() && k < types.size(); ++k)
      if (types[k] == type)
        for (std::size_t v = 1; v < polylines[k].size(); ++v)
          if (polylines[k][v - 1] != polylines[k][v]) segments.emplace_back(polylines[k][v - 1], polylines[k][v]);
    if (segments.empty()) continue;
    Tree tree(segments.begin(), segments.end());
    tree.accelerate_distance_queries();
    i = 0;
    for (auto it = points.begin(); it != points.end(); ++it, ++i)
      if (phases[i] == Point_phase::FEATURE_POINT && features[i] == type &&
          tree.squared_distance(points.point(*it)) <= omega * omega)
        phases[i] = Point_phase::ON_CURVE;
  }
  return phases;
}

/// The colour of a point in the PLY of `--points` and in `--render-points phase`.
inline Rgb phase_color(Point_phase phase, fc::Feature_type type)
{
  switch (phase) {
  case Point_phase::CANDIDATE: return Colors::candidate;
  case Point_phase::FEATURE_POINT: return Colors::feature_point;
  case Point_phase::ON_CURVE: return Colors::of(type);
  default: return Colors::point;
  }
}

namespace output_detail {

// Removes the property `name` whatever its type among PLY's, so that ours can take the name.
inline void remove_property(Point_set& points, const std::string& name)
{
  auto remove = [&](auto tag) {
    typedef decltype(tag) T;
    auto found = points.property_map<T>(name);
    if (found.second) points.remove_property_map(found.first);
  };
  remove(std::int8_t());
  remove(std::uint8_t());
  remove(std::int16_t());
  remove(std::uint16_t());
  remove(std::int32_t());
  remove(std::uint32_t());
  remove(std::int64_t());
  remove(std::uint64_t());
  remove(float());
  remove(double());
}

} // namespace output_detail

/// Writes `points` as a PLY with every property that it has (normals and the
/// extra properties of a PLY input), plus `red green blue` by phase (replacing
/// colours of the input), `phase` (`Point_phase`) and `feature_type` (0 none,
/// 1 ridge, 2 valley: the type of its candidate).  `points` is left unchanged.
inline void write_points_ply(std::ostream& os, const Point_set& points, const std::vector<Point_phase>& phases,
                             const std::vector<fc::Feature_type>& candidates, bool binary)
{
  Point_set copy(points);
  for (const char* name : {"red", "green", "blue", "phase", "feature_type"})
    output_detail::remove_property(copy, name);
  auto red = copy.add_property_map<std::uint8_t>("red", 0).first;
  auto green = copy.add_property_map<std::uint8_t>("green", 0).first;
  auto blue = copy.add_property_map<std::uint8_t>("blue", 0).first;
  auto phase = copy.add_property_map<std::uint8_t>("phase", 0).first;
  auto type = copy.add_property_map<std::uint8_t>("feature_type", 0).first;
  std::size_t i = 0;
  for (auto it = copy.begin(); it != copy.end(); ++it, ++i) {
    const fc::Feature_type t = i < candidates.size() ? candidates[i] : fc::Feature_type::NONE;
    const Point_phase p = i < phases.size() ? phases[i] : Point_phase::NONE;
    const Rgb c = phase_color(p, t);
    red[*it] = c[0];
    green[*it] = c[1];
    blue[*it] = c[2];
    phase[*it] = std::uint8_t(p);
    type[*it] = std::uint8_t(t);
  }
  if (binary) CGAL::IO::set_binary_mode(os);
  else CGAL::IO::set_ascii_mode(os);
  if (!CGAL::IO::write_PLY(os, copy, "points coloured by phase by feature_curves (CGAL::Feature_curves)",
                           CGAL::parameters::stream_precision(17)))
    os.setstate(std::ios::failbit);
}

/// A small JSON writer: values are appended in order, commas and nesting
/// handled; a container opened `on_one_line` keeps its members on one line.
/// Numbers are written in their shortest form that reads back exactly, or
/// with a fixed number of significant digits (`significant_digits`, as
/// printf's %.17g).  Non-finite numbers, which JSON lacks, are written as the
/// strings "inf", "-inf" and "nan".
class Json_writer
{
public:
  /// \param significant_digits 0 for the shortest exact form, else 1 to 17.
  explicit Json_writer(std::ostream& os, int significant_digits = 0)
    : m_os(os), m_digits(std::max(0, std::min(17, significant_digits)))
  {
  }

  Json_writer& begin_object(const char* key = nullptr, bool on_one_line = false)
  {
    return open(key, '{', on_one_line);
  }
  Json_writer& end_object() { return close('}'); }
  Json_writer& begin_array(const char* key = nullptr, bool on_one_line = false)
  {
    return open(key, '[', on_one_line);
  }
  Json_writer& end_array() { return close(']'); }

  Json_writer& value(const char* key, const std::string& v)
  {
    prefix(key);
    string(v);
    return *this;
  }
  Json_writer& value(const char* key, const char* v) { return value(key, std::string(v)); }
  Json_writer& value(const char* key, bool v)
  {
    prefix(key);
    m_os << (v ? "true" : "false");
    return *this;
  }
  Json_writer& value(const char* key, double v)
  {
    prefix(key);
    if (std::isnan(v)) string("nan");
    else if (std::isinf(v)) string(v > 0 ? "inf" : "-inf");
    else {
      char buffer[64];
      const auto result = m_digits == 0
                            ? std::to_chars(buffer, buffer + sizeof(buffer), v) // shortest round trip
                            : std::to_chars(buffer, buffer + sizeof(buffer), v, std::chars_format::general, m_digits);
      m_os.write(buffer, result.ptr - buffer);
    }
    return *this;
  }
  /// The JSON `null`.
  Json_writer& null(const char* key)
  {
    prefix(key);
    m_os << "null";
    return *this;
  }
  /// A point or vector as an array of its three coordinates, on one line.
  template <class P>
  Json_writer& triple(const char* key, const P& p)
  {
    begin_array(key, true);
    value(nullptr, double(CGAL::to_double(p.x())));
    value(nullptr, double(CGAL::to_double(p.y())));
    value(nullptr, double(CGAL::to_double(p.z())));
    return end_array();
  }
  Json_writer& value(const char* key, std::size_t v)
  {
    prefix(key);
    m_os << v;
    return *this;
  }

  /// Ends the document with a newline.
  void finish() { m_os << '\n'; }

private:
  struct Level
  {
    bool empty = true;
    bool one_line = false;
  };

  Json_writer& open(const char* key, char bracket, bool one_line)
  {
    prefix(key);
    m_os << bracket;
    m_levels.push_back({true, one_line || (!m_levels.empty() && m_levels.back().one_line)});
    return *this;
  }
  Json_writer& close(char bracket)
  {
    const Level level = m_levels.back();
    m_levels.pop_back();
    if (!level.empty && !level.one_line) newline();
    m_os << bracket;
    return *this;
  }
  void newline() { m_os << '\n' << std::string(2 * m_levels.size(), ' '); }
  void prefix(const char* key)
  {
    if (!m_levels.empty()) {
      Level& level = m_levels.back();
      if (!level.empty) m_os << ',';
      if (level.one_line) {
        if (!level.empty) m_os << ' ';
      } else {
        newline();
      }
      level.empty = false;
    }
    if (key) {
      string(key);
      m_os << ": ";
    }
  }
  void string(const std::string& s)
  {
    m_os << '"';
    for (unsigned char c : s) {
      switch (c) {
      case '"': m_os << "\\\""; break;
      case '\\': m_os << "\\\\"; break;
      case '\n': m_os << "\\n"; break;
      case '\r': m_os << "\\r"; break;
      case '\t': m_os << "\\t"; break;
      default:
        if (c < 0x20) {
          char buffer[8];
          std::snprintf(buffer, sizeof(buffer), "\\u%04x", c);
          m_os << buffer;
        } else {
          m_os << char(c);
        }
      }
    }
    m_os << '"';
  }

  std::ostream& m_os;
  int m_digits;
  std::vector<Level> m_levels; // the open containers
};

typedef fc::Parametric_curve_network<Kernel> Parametric_network;

/// The name of a segment's type in the JSON of `--parametric`: "line", "arc",
/// "circle" (a closed arc) or "bspline".
inline const char* parametric_type_name(const fc::Parametric_segment<Kernel>& segment)
{
  switch (segment.type) {
  case fc::Parametric_curve_type::LINE: return "line";
  case fc::Parametric_curve_type::CIRCULAR_ARC: return segment.is_closed() ? "circle" : "arc";
  default: return "bspline";
  }
}

/// The version of the schema that `write_parametric_json()` writes.
constexpr std::size_t parametric_json_version = 1;

/*!
  Writes the fitted segments as JSON (the schema is documented in
  doc/Feature_curves/tool.md, "Parametric curves"), every number with 17
  significant digits:

      {"version": 1, "average_spacing": s, "tolerance": t,
       "junctions": [{"id": 0, "point": [x, y, z], "degree": 3}, ...],
       "segments": [{"type": "line" | "arc" | "circle" | "bspline", "feature": "ridge" | "valley",
                     "polyline": i, "source": [x, y, z], "target": [x, y, z],
                     "source_junction": id | null, "target_junction": id | null, "fitting_error": e,
                     arc and circle: "center", "normal", "radius", "angle";
                     bspline: "degree": 3, "control_points": [[x, y, z], ...], "knots": [...]}, ...]}

  `polyline` is the index of the polyline the segment was fitted to, in the
  order of `-o`.  An end at a junction is the junction's point, identical.
*/
inline void write_parametric_json(std::ostream& os, const Parametric_network& network)
{
  Json_writer json(os, 17);
  json.begin_object()
    .value("version", parametric_json_version)
    .value("average_spacing", double(network.average_spacing))
    .value("tolerance", double(network.tolerance));
  json.begin_array("junctions");
  for (std::size_t j = 0; j < network.junctions.size(); ++j)
    json.begin_object(nullptr, true)
      .value("id", j)
      .triple("point", network.junctions[j])
      .value("degree", network.degree(j))
      .end_object();
  json.end_array();
  json.begin_array("segments");
  typedef fc::Parametric_segment<Kernel> Segment;
  for (const Segment& segment : network.segments) {
    json.begin_object()
      .value("type", parametric_type_name(segment))
      .value("feature", type_name(segment.feature_type))
      .value("polyline", segment.polyline)
      .triple("source", segment.source)
      .triple("target", segment.target);
    auto junction = [&](const char* key, std::size_t j) {
      if (j == Segment::no_junction) json.null(key);
      else json.value(key, j);
    };
    junction("source_junction", segment.source_junction);
    junction("target_junction", segment.target_junction);
    json.value("fitting_error", double(segment.fitting_error));
    if (segment.type == fc::Parametric_curve_type::CIRCULAR_ARC) {
      json.triple("center", segment.center)
        .triple("normal", segment.normal)
        .value("radius", double(segment.radius))
        .value("angle", double(segment.angle));
    } else if (segment.type == fc::Parametric_curve_type::CUBIC_BSPLINE) {
      json.value("degree", std::size_t(3)).begin_array("control_points");
      for (const Point_3& p : segment.control_points) json.triple(nullptr, p);
      json.end_array().begin_array("knots", true);
      for (double u : segment.knots) json.value(nullptr, u);
      json.end_array();
    }
    json.end_object();
  }
  json.end_array();
  json.end_object().finish();
}

} // namespace feature_curves_tool

#endif // FEATURE_CURVES_TOOL_OUTPUT_H
