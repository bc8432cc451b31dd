// Fuzz target: feature_curves_tool::read_input (tools/feature_curves/Input.h),
// the point-set readers behind the command-line tool: .xyz and .pwn (the
// tool's own column reader), .ply (CGAL::IO::read_PLY), .off
// (CGAL::IO::read_OFF with the tool's check of the vertex count) and .obj
// (the tool's vertex reader).  The first byte chooses the format; the rest is
// written to a file with that extension, which read_input then reads.
//
// Property: any file is either refused with Input_error or read to a
// non-empty point set.
#include "Input.h"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <unistd.h>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  using namespace feature_curves_tool;
  if (size == 0) return 0;
  const auto& extensions = input_extensions();
  const std::string& extension = extensions[data[0] % extensions.size()];
  static const std::string base =
    (std::filesystem::temp_directory_path() / ("feature_curves_fuzz_" + std::to_string(getpid()))).string();
  const std::string file = base + extension;
  {
    std::ofstream os(file, std::ios::binary);
    os.write(reinterpret_cast<const char*>(data + 1), std::streamsize(size - 1));
    if (!os) std::abort();
  }
  try {
    const Point_set points = read_input(file);
    if (points.empty()) std::abort(); // read_input refuses a file without points
  } catch (const Input_error&) {
  }
  std::remove(file.c_str());
  return 0;
}
