// The input points as a PLY coloured by phase (`--points`), with every
// property that they came with.
#ifndef FEATURE_CURVES_TOOL_POINTS_PLY_H
#define FEATURE_CURVES_TOOL_POINTS_PLY_H

#include "Colors.h"
#include "Point_phases.h"
#include "Types.h"

#include <CGAL/IO/io.h>
#include <CGAL/Point_set_3/IO/PLY.h>

#include <cstddef>
#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

namespace feature_curves_tool {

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

} // namespace feature_curves_tool

#endif // FEATURE_CURVES_TOOL_POINTS_PLY_H
