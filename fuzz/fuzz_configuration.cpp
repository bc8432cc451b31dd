// Fuzz target: feature_curves_tool::parse_configuration (the thesis'
// configuration file, tools/feature_curves/Parse_options.h).
//
// Property: any text is either refused with Usage_error or parsed; a parsed
// configuration holds finite numbers only (the thresholds may be infinite,
// never NaN) and applies to the options of a command line.
#include "Parse_options.h"

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>

namespace {

void check(const std::optional<double>& x, bool may_be_infinite = false)
{
  if (x && (std::isnan(*x) || (!may_be_infinite && std::isinf(*x)))) std::abort();
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  using namespace feature_curves_tool;
  const std::string text(reinterpret_cast<const char*>(data), size);
  Configuration configuration;
  try {
    configuration = parse_configuration(text, "fuzz.cfg");
  } catch (const Usage_error& e) {
    if (std::string(e.what()).compare(0, 9, "fuzz.cfg,") != 0) std::abort(); // names the file and the line
    return 0;
  }
  const Parameters& p = configuration.parameters;
  for (const auto* x : {&p.neighbor_radius, &p.neighbor_radius_factor, &p.correlation_threshold,
                        &p.correlation_radius, &p.ellipsoid_ratio, &p.gap_cone_angle, &p.maximum_gap_length,
                        &p.minimum_curve_length})
    check(*x);
  check(p.ridge_threshold, true);
  check(p.valley_threshold, true);
  Options options = parse_command_line({"--kappa", "3"});
  apply_configuration(configuration, options);
  if (options.parameters.neighbor_radius_factor != 3.0) std::abort(); // the command line wins
  if (options.input != configuration.file) std::abort();
  return 0;
}
