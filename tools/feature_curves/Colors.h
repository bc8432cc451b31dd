// The colours of the curves and of the points in the files and the picture
// of the `feature_curves` tool.
#ifndef FEATURE_CURVES_TOOL_COLORS_H
#define FEATURE_CURVES_TOOL_COLORS_H

#include "Point_phases.h"
#include "Types.h"

#include <array>
#include <cstdint>

namespace feature_curves_tool {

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

  // The curves in the picture, lighter than any point of the same hue can be
  // (a point is at most 0.95 of its colour, shaded), and outlined (Render.h).
  static constexpr Rgb ridge_in_picture = {255, 50, 40};
  static constexpr Rgb valley_in_picture = {50, 125, 255};

  static Rgb of(fc::Feature_type type)
  {
    return type == fc::Feature_type::RIDGE ? ridge : type == fc::Feature_type::VALLEY ? valley : no_type;
  }
  static Rgb in_picture(fc::Feature_type type)
  {
    return type == fc::Feature_type::RIDGE    ? ridge_in_picture
           : type == fc::Feature_type::VALLEY ? valley_in_picture
                                              : no_type;
  }
};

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

} // namespace feature_curves_tool

#endif // FEATURE_CURVES_TOOL_COLORS_H
