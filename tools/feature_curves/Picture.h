// The picture of a run (`--render`): the scene that Render.h draws, from the
// points, their labels and the curves.
#ifndef FEATURE_CURVES_TOOL_PICTURE_H
#define FEATURE_CURVES_TOOL_PICTURE_H

#include "Colors.h"
#include "Detection.h"
#include "Options.h"
#include "Point_phases.h"
#include "Render.h"
#include "Types.h"

#include <algorithm>
#include <array>
#include <cstddef>
#include <optional>
#include <vector>

namespace feature_curves_tool {

inline std::array<double, 3> rgb(const Rgb& c) { return {c[0] / 255.0, c[1] / 255.0, c[2] / 255.0}; }

// The colour of point i in the picture, or nothing for the default.
inline std::optional<std::array<double, 3>> point_color(Point_colors mode, std::size_t i, const Detection& d,
                                                 const std::vector<Point_phase>& phases)
{
  const fc::Feature_type candidate = d.candidates[i], feature = d.features[i];
  const bool ridge = candidate == fc::Feature_type::RIDGE;
  switch (mode) {
  case Point_colors::PHASE: return rgb(phase_color(phases[i], candidate));
  case Point_colors::CANDIDATES:
    if (candidate == fc::Feature_type::NONE) return std::nullopt;
    return ridge ? std::array<double, 3>{0.93, 0.42, 0.36} : std::array<double, 3>{0.36, 0.52, 0.95};
  case Point_colors::FEATURES:
    if (feature != fc::Feature_type::NONE)
      return feature == fc::Feature_type::RIDGE ? std::array<double, 3>{0.88, 0.22, 0.16}
                                                : std::array<double, 3>{0.18, 0.36, 0.92};
    if (candidate == fc::Feature_type::NONE) return std::nullopt;
    return ridge ? std::array<double, 3>{0.98, 0.83, 0.80} : std::array<double, 3>{0.82, 0.87, 0.99};
  default: return std::nullopt;
  }
}

/// The picture of `--render`: the points coloured as `--render-points` says,
/// and `curves` (the detected ones, those of a file or of the fit; nullptr for
/// none) with their junctions, in the colours of `Colors::in_picture()`, a
/// curve without a type in black.
inline Image render_picture(const Render_options& r, const Point_set& points, const Detection& d,
                            const std::vector<Point_phase>& phases, const Network* curves)
{
  Render_scene scene;
  const std::array<double, 3> plain = {0.82, 0.80, 0.76};
  std::size_t i = 0;
  for (auto it = points.begin(); it != points.end(); ++it, ++i) {
    const Point_3& p = points.point(*it);
    scene.points.push_back({p.x(), p.y(), p.z()});
    Vector_3 normal = d.curvatures[i].normal;
    if (!d.curvatures[i].valid && points.has_normal_map()) normal = points.normal(*it);
    scene.normals.push_back({normal.x(), normal.y(), normal.z()});
    scene.colors.push_back(point_color(r.point_colors, i, d, phases).value_or(plain));
  }
  if (curves) {
    for (std::size_t c = 0; c < curves->polylines.size(); ++c) {
      std::vector<std::array<double, 3>> curve;
      for (const Point_3& p : curves->polylines[c]) curve.push_back({p.x(), p.y(), p.z()});
      scene.curves.push_back(std::move(curve));
      const fc::Feature_type type = c < curves->types.size() ? curves->types[c] : fc::Feature_type::NONE;
      scene.curve_colors.push_back(rgb(Colors::in_picture(type)));
    }
    for (const Point_3& j : curves->junctions) scene.markers.push_back({j.x(), j.y(), j.z()});
  }
  Render_settings settings;
  settings.width = r.width;
  settings.height = r.height;
  settings.views = r.views;
  settings.up_axis = r.up_axis;
  settings.curve_width_pixels = std::max(2.0, std::min(r.width, r.height) / 250.0);
  return render(scene, settings);
}

} // namespace feature_curves_tool

#endif // FEATURE_CURVES_TOOL_PICTURE_H
