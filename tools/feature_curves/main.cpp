// feature_curves: detects the ridge and valley curves of a point cloud and
// writes them as polylines.  Parsing is in Options.h, reading in Input.h; this
// file runs the detection and reports.  `feature_curves --help` documents it.
#include "Input.h"
#include "Options.h"

#include <CGAL/Feature_curves/IO/write_polylines.h>
#include <CGAL/Feature_curves/detect_feature_curves.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <iterator>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fc = CGAL::Feature_curves;
namespace fcp = CGAL::Feature_curves::parameters;
using namespace feature_curves_tool;
typedef fc::Feature_curve_network<Kernel> Network;

class Output_error : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};

// An output file, opened before the run so that a bad path fails early, and
// removed again unless `commit()` is called.
class Output_file
{
public:
  explicit Output_file(const std::string& path) : m_path(path), m_stream(path)
  {
    if (!m_stream) throw Output_error("cannot write '" + path + "'");
  }
  ~Output_file()
  {
    if (m_committed) return;
    m_stream.close();
    std::remove(m_path.c_str());
  }
  std::ostream& stream() { return m_stream; }
  void commit()
  {
    m_stream.close();
    if (m_stream.fail()) throw Output_error("error while writing '" + m_path + "'");
    m_committed = true;
  }

private:
  std::string m_path;
  std::ofstream m_stream;
  bool m_committed = false;
};

// Every parameter is passed as a std::optional: an empty one means the
// library's default, so one parameter pack serves every command line.
template <class ConcurrencyTag, class Policy>
Network detect(const Point_set& points, const Parameters& p, const Policy& policy)
{
  const auto np = fcp::combine(
    CGAL::parameters::degree_fitting(p.degree_fitting).degree_monge(p.degree_monge).neighbor_radius(p.neighbor_radius),
    fcp::number_of_neighbors(p.number_of_neighbors), fcp::neighbor_radius_factor(p.neighbor_radius_factor),
    fcp::ridge_threshold(p.ridge_threshold), fcp::valley_threshold(p.valley_threshold),
    fcp::correlation_threshold(p.correlation_threshold), fcp::correlation_radius(p.correlation_radius),
    fcp::ellipsoid_ratio(p.ellipsoid_ratio), fcp::gap_cone_angle(p.gap_cone_angle),
    fcp::maximum_gap_length(p.maximum_gap_length), fcp::minimum_curve_length(p.minimum_curve_length),
    fcp::join_t_junctions(p.join_t_junctions), fcp::neighborhood_policy(policy));
  return fc::detect_feature_curves<ConcurrencyTag>(points, np);
}

template <class ConcurrencyTag>
Network detect(const Point_set& points, const Parameters& p)
{
  if (p.heuristic.value_or(Heuristic::ELLIPSOID) == Heuristic::INCREMENTAL)
    return detect<ConcurrencyTag>(points, p, fc::Growing_sphere_neighborhood());
  return detect<ConcurrencyTag>(points, p, fc::Oriented_ellipsoid_neighborhood());
}

std::string read_text_file(const std::string& path)
{
  std::error_code error;
  std::ifstream is(path, std::ios::binary);
  if (!is || std::filesystem::is_directory(path, error))
    throw Usage_error("cannot read the configuration file '" + path + "'");
  std::string text((std::istreambuf_iterator<char>(is)), std::istreambuf_iterator<char>());
  if (is.bad()) throw Usage_error("error while reading the configuration file '" + path + "'");
  return text;
}

void report(const Options& options, const Point_set& points, const Network& result)
{
  const fc::Detection_statistics& s = result.statistics;
  std::size_t ridges = 0, valleys = 0;
  for (fc::Feature_type t : result.types) {
    ridges += t == fc::Feature_type::RIDGE;
    valleys += t == fc::Feature_type::VALLEY;
  }
  const double total = s.phase_seconds[0] + s.phase_seconds[1] + s.phase_seconds[2] + s.phase_seconds[3];
  std::ostream& out = std::cout;
  out << "input     " << options.input << ": " << s.input_points << " points (" << s.distinct_points
      << " distinct), " << (points.has_normal_map() ? "with" : "without") << " normals\n"
      << "scale     average spacing " << s.average_spacing << ", k " << s.number_of_neighbors
      << ", omega " << s.neighbor_radius << ", ridge threshold " << s.ridge_threshold
      << ", valley threshold " << s.valley_threshold << "\n"
      << std::fixed << std::setprecision(3)
      << "phase 1   " << std::setw(8) << s.phase_seconds[0] << " s  curvatures: " << s.candidates
      << " candidates\n"
      << "phase 2   " << std::setw(8) << s.phase_seconds[1] << " s  linearity: " << s.feature_points
      << " feature points\n"
      << "phase 3   " << std::setw(8) << s.phase_seconds[2] << " s  growing: " << s.grown_polylines
      << " polylines\n"
      << "phase 4   " << std::setw(8) << s.phase_seconds[3] << " s  chaining: " << s.gaps_bridged
      << " gaps bridged, " << s.t_junctions << " T-junctions, " << s.short_curves_removed
      << " short curves removed\n"
      << "total     " << std::setw(8) << total << " s\n" << std::defaultfloat
      << "curves    " << result.polylines.size() << " polylines (" << ridges << " ridges, " << valleys
      << " valleys), " << result.junctions.size() << " junctions\n";
}

const char* type_name(fc::Feature_type t)
{
  switch (t) {
  case fc::Feature_type::RIDGE: return "ridge";
  case fc::Feature_type::VALLEY: return "valley";
  default: return "none";
  }
}

int run(const std::vector<std::string>& arguments)
{
  Options options = parse_command_line(arguments);
  if (options.help) {
    std::cout << help_text("feature_curves");
    return 0;
  }
  if (!options.config_file.empty())
    apply_configuration(parse_configuration(read_text_file(options.config_file), options.config_file),
                        options);
  check_complete(options);
  for (const std::string& note : options.notes) std::cerr << "feature_curves: note: " << note << "\n";

  const Point_set points = read_input(options.input);
  Output_file polylines(options.output);
  std::unique_ptr<Output_file> types;
  if (!options.types_output.empty()) types = std::make_unique<Output_file>(options.types_output);

  const Network result = options.sequential ? detect<CGAL::Sequential_tag>(points, options.parameters)
                                            : detect<CGAL::Parallel_if_available_tag>(points, options.parameters);
  report(options, points, result);

  if (!fc::IO::write_polylines(polylines.stream(), result.polylines))
    throw Output_error("error while writing '" + options.output + "'");
  polylines.commit();
  std::cout << "wrote     " << options.output << "\n";
  if (types) {
    for (fc::Feature_type t : result.types) types->stream() << type_name(t) << "\n";
    types->commit();
    std::cout << "wrote     " << options.types_output << "\n";
  }
  return 0;
}

// The option that sets the named parameter a library message starts with.
std::string option_hint(const std::string& message)
{
  for (const Parameter_option& o : parameter_options()) {
    const std::string name = std::string(o.library_name) + " ";
    if (message.compare(0, name.size(), name) == 0) return std::string(" (option ") + o.name + ")";
  }
  return {};
}

int fail(Exit_status status, const std::string& message)
{
  std::cerr << "feature_curves: error: " << message << "\n";
  return int(status);
}

} // namespace

int main(int argc, char* argv[])
{
  try {
    return run(std::vector<std::string>(argv + 1, argv + argc));
  } catch (const Usage_error& e) {
    return fail(Exit_status::USAGE, e.what());
  } catch (const Input_error& e) {
    return fail(Exit_status::INPUT, e.what());
  } catch (const fc::Invalid_input_error& e) {
    std::string message = e.what();
    const std::string prefix = "Feature_curves: ";
    if (message.compare(0, prefix.size(), prefix) == 0) message.erase(0, prefix.size());
    return fail(Exit_status::REFUSED, "refused by the library: " + message + option_hint(message));
  } catch (const Output_error& e) {
    return fail(Exit_status::OUTPUT, e.what());
  } catch (const std::exception& e) {
    return fail(Exit_status::INTERNAL, std::string("unexpected: ") + e.what());
  } catch (...) {
    return fail(Exit_status::INTERNAL, "unexpected exception");
  }
}
