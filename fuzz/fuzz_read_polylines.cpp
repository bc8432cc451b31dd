// Fuzz target: CGAL::Feature_curves::IO::read_polylines (the package's own
// parser of the .polylines.txt format).
//
// Property: any input is either refused with Invalid_input_error or read; what
// is read writes back with write_polylines and reads again to the very same
// doubles (the round trip that the format promises).
#include <CGAL/Feature_curves/IO/read_polylines.h>
#include <CGAL/Feature_curves/IO/write_polylines.h>
#include <CGAL/Simple_cartesian.h>

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

namespace {

typedef CGAL::Simple_cartesian<double>::Point_3 Point_3;
typedef std::vector<std::vector<Point_3>> Polylines;

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  namespace io = CGAL::Feature_curves::IO;
  std::istringstream is(std::string(reinterpret_cast<const char*>(data), size));
  Polylines polylines;
  try {
    if (!io::read_polylines(is, polylines)) std::abort(); // a string stream never fails
  } catch (const CGAL::Feature_curves::Invalid_input_error&) {
    return 0;
  }
  std::ostringstream os;
  if (!io::write_polylines(os, polylines)) std::abort(); // the reader accepts finite numbers only
  std::istringstream back(os.str());
  Polylines again;
  if (!io::read_polylines(back, again) || again.size() != polylines.size()) std::abort();
  for (std::size_t i = 0; i < polylines.size(); ++i) {
    if (again[i].size() != polylines[i].size()) std::abort();
    for (std::size_t j = 0; j < polylines[i].size(); ++j)
      for (int c = 0; c < 3; ++c)
        if (!same_bits(again[i][j][c], polylines[i][j][c])) std::abort();
  }
  return 0;
}
