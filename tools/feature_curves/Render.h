// A small headless renderer for the command-line tool and the documentation:
// the points as shaded splats, the curves as thick lines with an outline that
// sets them off from any colour of the points beneath, seen from one or more
// viewpoints side by side, written to PNG.
#ifndef FEATURE_CURVES_TOOLS_RENDER_H
#define FEATURE_CURVES_TOOLS_RENDER_H

#include <png.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

namespace feature_curves_tool {

struct Render_scene
{
  std::vector<std::array<double, 3>> points;
  std::vector<std::array<double, 3>> normals;  // empty, or one per point (orientation ignored)
  std::vector<std::array<double, 3>> colors;   // empty, or one per point, in [0, 1]
  std::vector<std::vector<std::array<double, 3>>> curves;
  std::vector<std::array<double, 3>> curve_colors; // one per curve
  std::vector<std::array<double, 3>> markers;      // drawn as dots over the curves (junctions)
  std::array<double, 3> marker_color = {0.05, 0.05, 0.05};
};

struct Render_settings
{
  int width = 800;   // of one view
  int height = 800;
  // Views as (azimuth, elevation) in degrees, around the centre of the points.
  std::vector<std::array<double, 2>> views = {{30, 20}, {210, 20}};
  int up_axis = 2;                 // 0, 1, 2: x, y or z points up in the picture
  double point_radius_pixels = 0;  // 0: from the density of the points
  double curve_width_pixels = 3.0;
  // The outline on each side of a curve, dark around a light curve and light
  // around a dark one; below 0: a third of the curve's width, at least 1.
  double curve_outline_pixels = -1;
};

class Image
{
public:
  Image(int width, int height)
    : m_width(width), m_height(height), m_rgb(std::size_t(width) * height * 3, 255),
      m_depth(std::size_t(width) * height, std::numeric_limits<double>::infinity())
  {}

  int width() const { return m_width; }
  int height() const { return m_height; }
  std::array<std::uint8_t, 3> pixel(int x, int y) const
  {
    const std::size_t i = 3 * (std::size_t(y) * m_width + x);
    return {m_rgb[i], m_rgb[i + 1], m_rgb[i + 2]};
  }

  void plot(int x, int y, double depth, const std::array<double, 3>& color)
  {
    if (x < 0 || y < 0 || x >= m_width || y >= m_height) return;
    const std::size_t i = std::size_t(y) * m_width + x;
    if (depth >= m_depth[i]) return;
    m_depth[i] = depth;
    for (int c = 0; c < 3; ++c)
      m_rgb[3 * i + c] = std::uint8_t(std::lround(255 * std::min(1.0, std::max(0.0, color[c]))));
  }

  // Copies `other` to the right of the views already in this image.
  void paste(const Image& other, int x0)
  {
    for (int y = 0; y < other.m_height && y < m_height; ++y)
      for (int x = 0; x < other.m_width && x0 + x < m_width; ++x)
        for (int c = 0; c < 3; ++c)
          m_rgb[3 * (std::size_t(y) * m_width + x0 + x) + c] = other.m_rgb[3 * (std::size_t(y) * other.m_width + x) + c];
  }

  // Returns an empty string on success, else the reason.
  std::string write_png(const std::string& path) const
  {
    FILE* file = std::fopen(path.c_str(), "wb");
    if (!file) return "cannot open " + path + " for writing";
    png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
    png_infop info = png ? png_create_info_struct(png) : nullptr;
    if (!png || !info || setjmp(png_jmpbuf(png))) {
      png_destroy_write_struct(&png, &info);
      std::fclose(file);
      return "cannot encode " + path;
    }
    png_init_io(png, file);
    png_set_IHDR(png, info, png_uint_32(m_width), png_uint_32(m_height), 8, PNG_COLOR_TYPE_RGB,
                 PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
    png_write_info(png, info);
    for (int y = 0; y < m_height; ++y)
      png_write_row(png, const_cast<png_bytep>(&m_rgb[std::size_t(y) * m_width * 3]));
    png_write_end(png, nullptr);
    png_destroy_write_struct(&png, &info);
    return std::fclose(file) == 0 ? std::string() : "cannot write " + path;
  }

private:
  int m_width, m_height;
  std::vector<std::uint8_t> m_rgb;
  std::vector<double> m_depth;
};

namespace render_detail {

typedef std::array<double, 3> V3;

inline V3 sub(const V3& a, const V3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
inline double dot(const V3& a, const V3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

// An orthographic camera looking at `center` from (azimuth, elevation).
struct Camera
{
  V3 right, up, forward, center;
  double scale, cx, cy;

  V3 project(const V3& p) const // pixel x, pixel y, depth
  {
    const V3 d = sub(p, center);
    return {cx + scale * dot(d, right), cy - scale * dot(d, up), dot(d, forward)};
  }
};

// Axes permuted so that `up_axis` plays the part of z.
inline V3 from_z_up(const V3& v, int up_axis)
{
  if (up_axis == 0) return {v[2], v[0], v[1]};
  if (up_axis == 1) return {v[1], v[2], v[0]};
  return v;
}

inline Camera make_camera(const V3& center, double extent, double azimuth, double elevation, int up_axis, int w,
                          int h)
{
  const double a = azimuth * 3.14159265358979323846 / 180, e = elevation * 3.14159265358979323846 / 180;
  Camera c;
  // From the eye towards the centre, with z up, then permuted.
  c.forward = from_z_up({-std::cos(e) * std::cos(a), -std::cos(e) * std::sin(a), -std::sin(e)}, up_axis);
  c.right = from_z_up({-std::sin(a), std::cos(a), 0}, up_axis);
  c.up = from_z_up({-std::sin(e) * std::cos(a), -std::sin(e) * std::sin(a), std::cos(e)}, up_axis);
  c.center = center;
  c.scale = 0.92 * std::min(w, h) / std::max(extent, 1e-300);
  c.cx = 0.5 * w;
  c.cy = 0.5 * h;
  return c;
}

inline void disc(Image& image, double x, double y, double depth, double radius, const V3& color)
{
  const int r = int(std::ceil(radius));
  for (int dy = -r; dy <= r; ++dy)
    for (int dx = -r; dx <= r; ++dx)
      if (dx * dx + dy * dy <= radius * radius) image.plot(int(std::lround(x)) + dx, int(std::lround(y)) + dy, depth, color);
}

// The outline of a curve of colour `c`: near black around a light colour,
// near white around a dark one.
inline V3 outline_of(const V3& c)
{
  const double luminance = 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2];
  return luminance < 0.25 ? V3{0.95, 0.95, 0.95} : V3{0.03, 0.03, 0.03};
}

// Discs of `radius` along every segment of `curve`, `lift` in front of it.
inline void stroke(Image& image, const Camera& camera, const std::vector<V3>& curve, double radius, double lift,
                   const V3& color)
{
  for (std::size_t i = 1; i < curve.size(); ++i) {
    const V3 a = camera.project(curve[i - 1]), b = camera.project(curve[i]);
    const double pixels = std::max(std::abs(b[0] - a[0]), std::abs(b[1] - a[1]));
    const int steps = std::max(1, int(std::ceil(pixels)));
    for (int s = 0; s <= steps; ++s) {
      const double t = double(s) / steps;
      disc(image, a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), a[2] + t * (b[2] - a[2]) - lift, radius, color);
    }
  }
}

// The points as splats about as wide as the spacing of points on a surface
// of the bounding box's size (unless set), shaded by a headlight a little
// above the eye.
inline void draw_points(Image& image, const Render_scene& scene, const Render_settings& settings,
                        const Camera& camera, double extent)
{
  const double radius = settings.point_radius_pixels > 0
                          ? settings.point_radius_pixels
                          : std::max(1.0, 1.2 * camera.scale * extent * std::sqrt(0.5 / double(scene.points.size())));
  const V3 light = {-camera.forward[0] + 0.3 * camera.up[0], -camera.forward[1] + 0.3 * camera.up[1],
                    -camera.forward[2] + 0.3 * camera.up[2]};
  const double light_norm = std::sqrt(dot(light, light));
  for (std::size_t i = 0; i < scene.points.size(); ++i) {
    const V3 q = camera.project(scene.points[i]);
    double shade = 0.85;
    if (!scene.normals.empty()) {
      const V3& n = scene.normals[i];
      const double nn = std::sqrt(dot(n, n));
      if (nn > 0) shade = 0.25 + 0.7 * std::abs(dot(n, light)) / (nn * light_norm);
    }
    const V3 base = scene.colors.empty() ? V3{0.82, 0.80, 0.76} : scene.colors[i];
    disc(image, q[0], q[1], q[2], radius, {base[0] * shade, base[1] * shade, base[2] * shade});
  }
}

// The curves in front of the surface, so that they stay visible where they
// lie on it: first every outline, then every curve a little further in
// front, so that no outline covers a curve where two cross; the markers in
// front of both.
inline void draw_curves(Image& image, const Render_scene& scene, const Render_settings& settings,
                        const Camera& camera, double lift)
{
  const double width = settings.curve_width_pixels;
  const double outline = settings.curve_outline_pixels >= 0 ? settings.curve_outline_pixels
                                                             : std::max(1.0, width / 3);
  auto color_of = [&](std::size_t c) {
    return c < scene.curve_colors.size() ? scene.curve_colors[c] : V3{0.85, 0.1, 0.1};
  };
  if (outline > 0)
    for (std::size_t c = 0; c < scene.curves.size(); ++c)
      stroke(image, camera, scene.curves[c], 0.5 * width + outline, lift, outline_of(color_of(c)));
  for (std::size_t c = 0; c < scene.curves.size(); ++c)
    stroke(image, camera, scene.curves[c], 0.5 * width, 1.5 * lift, color_of(c));
  for (const V3& m : scene.markers) {
    const V3 q = camera.project(m);
    disc(image, q[0], q[1], q[2] - 2 * lift, width + 1.5, scene.marker_color);
  }
}

} // namespace render_detail

// Renders `scene`, one view of `settings.views` beside the other.
inline Image render(const Render_scene& scene, const Render_settings& settings)
{
  using namespace render_detail;
  const int views = std::max<int>(1, int(settings.views.size()));
  Image out(settings.width * views, settings.height);
  if (scene.points.empty()) return out;

  V3 lo = scene.points[0], hi = scene.points[0];
  for (const V3& p : scene.points)
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::min(lo[a], p[a]);
      hi[a] = std::max(hi[a], p[a]);
    }
  const V3 center = {0.5 * (lo[0] + hi[0]), 0.5 * (lo[1] + hi[1]), 0.5 * (lo[2] + hi[2])};
  const double extent = std::sqrt(dot(sub(hi, lo), sub(hi, lo)));
  for (int v = 0; v < views; ++v) {
    const auto view = settings.views.empty() ? std::array<double, 2>{30, 20} : settings.views[std::size_t(v)];
    Image image(settings.width, settings.height);
    const Camera camera =
      make_camera(center, extent, view[0], view[1], settings.up_axis, settings.width, settings.height);
    draw_points(image, scene, settings, camera, extent);
    draw_curves(image, scene, settings, camera, 0.01 * extent);
    out.paste(image, v * settings.width);
  }
  return out;
}

} // namespace feature_curves_tool

#endif // FEATURE_CURVES_TOOLS_RENDER_H
