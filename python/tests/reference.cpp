// The C++ reference of the Python tests and of the overhead benchmark:
// detect_feature_curves() on the points of a file read as the tool reads it
// (which is what feature_curves.read_points() does), with the parameters
// given as name=value (the names of the Python keywords, read through the
// binding's own table), every number written exactly (C99 hexadecimal).
//
//   feature_curves_python_reference INPUT OUTPUT [--policy ellipsoid|sphere]
//       [--no-normals] [--fit] [--repeat N] [name=value ...]
//
// OUTPUT holds, one record a line:
//   polyline n x1 y1 z1 ... xn yn zn       (each curve, in order)
//   type t                                 (one per curve: 1 ridge, 2 valley)
//   junction x y z
//   point k_max k_min d_max(3) d_min(3) normal(3) valid candidate feature
//   segment type feature polyline source(3) target(3) source_junction target_junction
//           center(3) normal(3) radius angle fitting_error n control_points(3n) m knots(m)
//   fit_junction x y z
// With --repeat N the detection runs N times and the wall and processor
// times of each call are printed, one line "seconds WALL CPU" each (CPU: of
// all the threads of the process).
#include "Input.h"
#include "../src/parameter_table.h"

#include <CGAL/Feature_curves/detect_feature_curves.h>
#include <CGAL/Feature_curves/fit_parametric_curves.h>

#include <chrono>
#include <ctime>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

namespace {

namespace fc = CGAL::Feature_curves;
namespace fcpy = feature_curves_python;
namespace fcp = CGAL::Feature_curves::parameters;
using feature_curves_tool::Kernel;
using feature_curves_tool::Point_set;
using feature_curves_tool::Point_3;

struct Options
{
  std::string input, output, policy = "ellipsoid";
  bool normals = true, fit = false;
  int repeat = 1;
  fcpy::Parameters parameters;
};

// A number, or true / false as 1 / 0 (what Python's True and False become).
void set_value(std::optional<double>& v, const std::string& text)
{
  v = text == "true" || text == "True" ? 1.0 : text == "false" || text == "False" ? 0.0 : std::stod(text);
}

Options parse(int argc, char** argv)
{
  Options o;
  std::vector<std::string> positional;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--policy" && i + 1 < argc) o.policy = argv[++i];
    else if (a == "--no-normals") o.normals = false;
    else if (a == "--fit") o.fit = true;
    else if (a == "--repeat" && i + 1 < argc) o.repeat = std::atoi(argv[++i]);
    else if (a.find('=') != std::string::npos) {
      const std::string name = a.substr(0, a.find('=')), value = a.substr(a.find('=') + 1);
      bool known = false;
#define FEATURE_CURVES_SET(NAME, FUNCTION, KIND, FUNCTIONS, DEFAULT, MEANING) \
      if (name == #NAME) set_value(o.parameters.NAME, value), known = true;
      FEATURE_CURVES_PYTHON_PARAMETERS(FEATURE_CURVES_SET)
#undef FEATURE_CURVES_SET
      if (!known) throw std::invalid_argument("unknown parameter " + name);
    } else positional.push_back(a);
  }
  if (positional.size() != 2 || (o.policy != "ellipsoid" && o.policy != "sphere"))
    throw std::invalid_argument("usage: feature_curves_python_reference INPUT OUTPUT [--policy ellipsoid|sphere] "
                                "[--no-normals] [--fit] [--repeat N] [name=value ...]");
  o.input = positional[0];
  o.output = positional[1];
  return o;
}

struct Result
{
  fc::Feature_curve_network<Kernel> network;
  std::vector<fc::Principal_curvatures<Kernel>> curvatures;
  std::vector<fc::Feature_type> candidates, features;
};

template <class Policy>
void detect(const Point_set& points, const Options& o, const Policy& policy, Result& r)
{
  r.curvatures.assign(points.size(), {});
  r.candidates.assign(points.size(), fc::Feature_type::NONE);
  r.features.assign(points.size(), fc::Feature_type::NONE);
  const auto np = fcp::combine(fcpy::make_named_parameters(o.parameters, {}), fcp::neighborhood_policy(policy),
                               fcp::principal_curvatures_map(CGAL::make_property_map(r.curvatures)),
                               fcp::candidate_map(CGAL::make_property_map(r.candidates)),
                               fcp::feature_point_map(CGAL::make_property_map(r.features)));
  r.network = fc::detect_feature_curves(points, np);
}

void write_triple(std::FILE* f, double x, double y, double z) { std::fprintf(f, " %a %a %a", x, y, z); }

void write_result(std::FILE* f, const Result& r, const Options& o)
{
  for (const auto& line : r.network.polylines) {
    std::fprintf(f, "polyline %zu", line.size());
    for (const Point_3& p : line) write_triple(f, p.x(), p.y(), p.z());
    std::fprintf(f, "\n");
  }
  for (fc::Feature_type t : r.network.types) std::fprintf(f, "type %d\n", int(t));
  for (const Point_3& p : r.network.junctions) {
    std::fprintf(f, "junction");
    write_triple(f, p.x(), p.y(), p.z());
    std::fprintf(f, "\n");
  }
  for (std::size_t i = 0; i < r.curvatures.size(); ++i) {
    const auto& c = r.curvatures[i];
    std::fprintf(f, "point %a %a", c.k_max, c.k_min);
    write_triple(f, c.d_max.x(), c.d_max.y(), c.d_max.z());
    write_triple(f, c.d_min.x(), c.d_min.y(), c.d_min.z());
    write_triple(f, c.normal.x(), c.normal.y(), c.normal.z());
    std::fprintf(f, " %d %d %d\n", int(c.valid), int(r.candidates[i]), int(r.features[i]));
  }
  if (!o.fit || r.network.empty()) return;
  const auto np = fcpy::make_named_parameters(o.parameters, {});
  const auto fitted = fc::fit_parametric_curves(r.network, r.network.statistics.parameters.average_spacing, np);
  typedef fc::Parametric_segment<Kernel> Segment;
  auto junction = [](std::size_t j) { return j == Segment::no_junction ? -1LL : (long long)(j); };
  for (const Segment& s : fitted.segments) {
    std::fprintf(f, "segment %d %d %zu", int(s.type), int(s.feature_type), s.polyline);
    write_triple(f, s.source.x(), s.source.y(), s.source.z());
    write_triple(f, s.target.x(), s.target.y(), s.target.z());
    std::fprintf(f, " %lld %lld", junction(s.source_junction), junction(s.target_junction));
    write_triple(f, s.center.x(), s.center.y(), s.center.z());
    write_triple(f, s.normal.x(), s.normal.y(), s.normal.z());
    std::fprintf(f, " %a %a %a %zu", s.radius, s.angle, s.fitting_error, s.control_points.size());
    for (const Point_3& p : s.control_points) write_triple(f, p.x(), p.y(), p.z());
    std::fprintf(f, " %zu", s.knots.size());
    for (double u : s.knots) std::fprintf(f, " %a", u);
    std::fprintf(f, "\n");
  }
  for (const Point_3& p : fitted.junctions) {
    std::fprintf(f, "fit_junction");
    write_triple(f, p.x(), p.y(), p.z());
    std::fprintf(f, "\n");
  }
}

} // namespace

int main(int argc, char** argv)
{
  try {
    const Options o = parse(argc, argv);
    Point_set points = feature_curves_tool::read_input(o.input);
    if (!o.normals && points.has_normal_map()) points.remove_normal_map();
    Result r;
    for (int run = 0; run < o.repeat; ++run) {
      const auto start = std::chrono::steady_clock::now();
      const std::clock_t cpu = std::clock();
      if (o.policy == "sphere") detect(points, o, fc::Growing_sphere_neighborhood(), r);
      else detect(points, o, fc::Oriented_ellipsoid_neighborhood(), r);
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      if (o.repeat > 1) std::printf("seconds %.6f %.6f\n", seconds, double(std::clock() - cpu) / CLOCKS_PER_SEC);
    }
    std::FILE* f = std::fopen(o.output.c_str(), "w");
    if (f == nullptr) throw std::runtime_error("cannot write " + o.output);
    write_result(f, r, o);
    if (std::fclose(f) != 0) throw std::runtime_error("cannot write " + o.output);
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "feature_curves_python_reference: " << e.what() << '\n';
    return 1;
  }
}
