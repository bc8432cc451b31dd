// Compares two PNG pictures, tolerantly: the test feature_curves_figures runs
// it on each picture of doc/Feature_curves/images and a fresh rendering by
// make_images.sh.
//   compare_images COMMITTED.png FRESH.png
// Exit status 0 when both have the same size and at most 0.2% of their pixels
// differ by more than 48 levels (of 255) in a channel, the slack of a
// rendering on another machine or compiler; 1 otherwise, with the share of
// differing pixels; 2 when a file cannot be read.  A curve drawn in another
// colour, a curve more or fewer, or points moved change far more pixels.
#include <png.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace {

constexpr int channel_tolerance = 48;
constexpr double share_tolerance = 0.002;

struct Picture
{
  png_uint_32 width = 0, height = 0;
  std::vector<png_byte> rgba;
};

bool read_picture(const char* path, Picture& picture)
{
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_file(&image, path)) {
    std::fprintf(stderr, "compare_images: cannot read '%s': %s\n", path, image.message);
    return false;
  }
  image.format = PNG_FORMAT_RGBA;
  picture.width = image.width;
  picture.height = image.height;
  picture.rgba.resize(PNG_IMAGE_SIZE(image));
  if (!png_image_finish_read(&image, nullptr, picture.rgba.data(), 0, nullptr)) {
    std::fprintf(stderr, "compare_images: cannot decode '%s': %s\n", path, image.message);
    png_image_free(&image);
    return false;
  }
  return true;
}

} // namespace

int main(int argc, char* argv[])
{
  if (argc != 3) {
    std::fprintf(stderr, "usage: compare_images COMMITTED.png FRESH.png\n");
    return 2;
  }
  Picture committed, fresh;
  if (!read_picture(argv[1], committed) || !read_picture(argv[2], fresh)) return 2;
  if (committed.width != fresh.width || committed.height != fresh.height) {
    std::printf("%s: %ux%u, but the fresh rendering is %ux%u\n", argv[1], unsigned(committed.width),
                unsigned(committed.height), unsigned(fresh.width), unsigned(fresh.height));
    return 1;
  }
  const std::size_t pixels = std::size_t(committed.width) * committed.height;
  std::size_t differing = 0;
  for (std::size_t p = 0; p < pixels; ++p) {
    int largest = 0;
    for (int c = 0; c < 4; ++c)
      largest = std::max(largest, std::abs(int(committed.rgba[4 * p + c]) - int(fresh.rgba[4 * p + c])));
    differing += largest > channel_tolerance;
  }
  const double share = double(differing) / double(pixels);
  const bool same = share <= share_tolerance;
  std::printf("%s: %.3f%% of the pixels differ from the fresh rendering by more than %d levels (at most %.1f%%)%s\n",
              argv[1], 100 * share, channel_tolerance, 100 * share_tolerance, same ? "" : ": stale");
  return same ? 0 : 1;
}
