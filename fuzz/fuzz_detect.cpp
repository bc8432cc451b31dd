// Fuzz target: the whole pipeline, CGAL::Feature_curves::detect_feature_curves,
// on small hostile clouds.  Byte 0 chooses the coordinate encoding and byte 1
// the number of neighbours; then come the points:
//   - encoding 0: 3 x int8 per point, on a coarse grid (duplicates, ties,
//     collinear and coplanar sets, exact symmetries);
//   - encoding 1: 3 x int16 per point, times 1e-3;
//   - encoding 2: 3 x raw double per point (NaN, infinities, subnormals, 1e308).
// At most 400 points, sequentially.
//
// Property: the call either throws Invalid_input_error or returns a sane
// network: one type per polyline, RIDGE or VALLEY; at least 2 vertices per
// polyline; every vertex and junction finite.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Feature_curves/detect_feature_curves.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <vector>

namespace {

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef Kernel::Point_3 Point_3;

bool finite(const Point_3& p) { return std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.z()); }

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  namespace FC = CGAL::Feature_curves;
  if (size < 2) return 0;
  const int encoding = data[0] % 3;
  const unsigned neighbors = 6 + data[1] % 40;
  data += 2;
  size -= 2;
  const std::size_t width = encoding == 0 ? 1 : encoding == 1 ? 2 : 8;
  std::vector<Point_3> points;
  for (std::size_t at = 0; at + 3 * width <= size && points.size() < 400; at += 3 * width) {
    double c[3];
    for (int a = 0; a < 3; ++a) {
      const std::uint8_t* b = data + at + a * width;
      if (encoding == 0) c[a] = double(std::int8_t(b[0]));
      else if (encoding == 1) c[a] = 1e-3 * double(std::int16_t(std::uint16_t(b[0] | (b[1] << 8))));
      else std::memcpy(&c[a], b, sizeof(double));
    }
    points.emplace_back(c[0], c[1], c[2]);
  }
  try {
    const auto net = FC::detect_feature_curves<CGAL::Sequential_tag>(
      points, FC::parameters::number_of_neighbors(neighbors));
    if (net.types.size() != net.polylines.size()) std::abort();
    for (std::size_t i = 0; i < net.polylines.size(); ++i) {
      if (net.polylines[i].size() < 2) std::abort();
      if (net.types[i] != FC::Feature_type::RIDGE && net.types[i] != FC::Feature_type::VALLEY) std::abort();
      for (const Point_3& p : net.polylines[i])
        if (!finite(p)) std::abort();
    }
    for (const Point_3& p : net.junctions)
      if (!finite(p)) std::abort();
  } catch (const FC::Invalid_input_error&) {
  }
  return 0;
}
