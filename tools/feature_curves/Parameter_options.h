// The detection parameters of the `feature_curves` tool, each described
// once: its option names, its key in the configuration file, its default and
// meaning for `--help`, and how its value is read.  The parser
// (Parse_options.h) and the help (Help.h) both read this table, so that a new
// parameter is one line here, one member of `Parameters` (and of
// `override_with()`), and its use in Detection.h.
#ifndef FEATURE_CURVES_TOOL_PARAMETER_OPTIONS_H
#define FEATURE_CURVES_TOOL_PARAMETER_OPTIONS_H

#include "Options.h"

#include <CGAL/Feature_curves/IO/internal/parse_number.h>

#include <algorithm>
#include <cctype>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

namespace feature_curves_tool {

namespace internal {

using CGAL::Feature_curves::IO::internal::Number_status;
using CGAL::Feature_curves::IO::internal::describe;

inline std::string quote(std::string_view s) { return "'" + std::string(s) + "'"; }

inline std::string lower(std::string_view s)
{
  std::string r(s);
  for (char& c : r) c = char(std::tolower(static_cast<unsigned char>(c)));
  return r;
}

inline std::string number_error(std::string_view value, Number_status status, const char* what)
{
  if (status == Number_status::EMPTY) return std::string("missing value (expected ") + what + ")";
  return quote(value) + " is " + describe(status) + " (expected " + what + ")";
}

template <std::optional<double> Parameters::*Member, bool allow_infinity = false>
std::string set_double(Parameters& p, std::string_view value)
{
  double x = 0;
  const Number_status s = CGAL::Feature_curves::IO::internal::parse_double(value, x, allow_infinity);
  if (s != Number_status::OK)
    return number_error(value, s, allow_infinity ? "a number or +-inf" : "a finite number");
  p.*Member = x;
  return {};
}

template <std::optional<long long> Parameters::*Member>
std::string set_integer(Parameters& p, std::string_view value)
{
  long long x = 0;
  const Number_status s = CGAL::Feature_curves::IO::internal::parse_integer(value, x);
  if (s != Number_status::OK) return number_error(value, s, "an integer");
  p.*Member = x;
  return {};
}

inline std::string set_heuristic(Parameters& p, std::string_view value)
{
  const std::string v = lower(value);
  if (v == "ellipsoid" || v == "pca") p.heuristic = Heuristic::ELLIPSOID;
  else if (v == "incremental") p.heuristic = Heuristic::INCREMENTAL;
  else return quote(value) + " is not a heuristic (expected ellipsoid, pca or incremental)";
  return {};
}

inline std::string set_join(Parameters& p, std::string_view value)
{
  const std::string v = lower(value);
  if (v == "true" || v == "1" || v == "yes") p.join_t_junctions = true;
  else if (v == "false" || v == "0" || v == "no") p.join_t_junctions = false;
  else return quote(value) + " is not a boolean (expected true or false)";
  return {};
}

inline std::string number_text(double x)
{
  std::ostringstream s;
  s << x;
  return s.str();
}

inline std::string times_omega(double factor) { return number_text(factor) + " omega"; }
// The default curvature thresholds, as detect_feature_curves() sets them.
inline std::string threshold_default(double factor)
{
  const double exponent = Defaults::threshold_growth_exponent;
  const std::string k = std::to_string(Defaults::number_of_neighbors);
  return number_text(factor) + " / omega, times (k / " + k + ")^" + number_text(exponent) + " for k > " + k +
         " neighbours";
}

// "--max-gap" -> "max_gap"
inline std::string config_key(const char* option_name)
{
  std::string key(option_name + 2);
  std::replace(key.begin(), key.end(), '-', '_');
  return key;
}

} // namespace internal

/// The table of the detection parameters, in the order of `--help`.
inline const std::vector<Parameter_option>& parameter_options()
{
  using namespace internal;
  typedef Defaults D;
  typedef Parameters P;
  static const std::vector<Parameter_option> table = {
    {"--neighbors", nullptr, "K", nullptr, true, "number_of_neighbors",
     std::to_string(Defaults::number_of_neighbors) + ", more on noisy points",
     "k nearest neighbours of the jet fit, phase 1", &set_integer<&P::number_of_neighbors>},
    {"--degree-fitting", nullptr, "D", nullptr, true, "degree_fitting",
     std::to_string(Defaults::degree_fitting), "degree of the fitted jet, 2 to 4",
     &set_integer<&P::degree_fitting>},
    {"--degree-monge", nullptr, "D", nullptr, true, "degree_monge",
     std::to_string(Defaults::degree_monge), "degree of the Monge form, 2 to degree-fitting",
     &set_integer<&P::degree_monge>},
    {"--kappa", nullptr, "KAPPA", nullptr, true, "neighbor_radius_factor",
     number_text(D::neighbor_radius_factor), "omega = kappa * average spacing, unless --radius",
     &set_double<&P::neighbor_radius_factor>},
    {"--radius", nullptr, "OMEGA", nullptr, true, "neighbor_radius",
     "kappa * spacing, more on noisy points", "omega, the scale of every other length",
     &set_double<&P::neighbor_radius>},
    {"--upper-bound", "--ridge-threshold", "U", nullptr, true, "ridge_threshold",
     threshold_default(D::ridge_threshold_factor),
     "curvature above which a point is a ridge candidate (inf: no ridges)",
     &set_double<&P::ridge_threshold, true>},
    {"--lower-bound", "--valley-threshold", "L", nullptr, true, "valley_threshold",
     threshold_default(D::valley_threshold_factor),
     "curvature below which a point is a valley candidate, negative (-inf: no valleys)",
     &set_double<&P::valley_threshold, true>},
    {"--heuristic", nullptr, "NAME", nullptr, true, "neighborhood_policy", "ellipsoid",
     "phase 2 neighbourhood: ellipsoid (alias pca: Oriented_ellipsoid_neighborhood) or "
     "incremental (Growing_sphere_neighborhood)",
     &set_heuristic},
    {"--sigma", "--correlation-threshold", "SIGMA", nullptr, true, "correlation_threshold",
     number_text(D::correlation_threshold), "minimum linearity of a candidate's neighbourhood, in [0, 1]",
     &set_double<&P::correlation_threshold>},
    {"--delta", "--correlation-radius", "DELTA", nullptr, true, "correlation_radius",
     times_omega(D::correlation_radius_factor), "size of the neighbourhood of phase 2",
     &set_double<&P::correlation_radius>},
    {"--ellipsoid-ratio", nullptr, "C", nullptr, true, "ellipsoid_ratio",
     number_text(D::ellipsoid_ratio), "short / long axes of the ellipsoid, in (0, 1]",
     &set_double<&P::ellipsoid_ratio>},
    {"--xi", "--gap-cone-angle", "DEGREES", nullptr, true, "gap_cone_angle",
     number_text(D::gap_cone_angle), "half-angle of the cone in which a curve end looks for another, in (0, 90)",
     &set_double<&P::gap_cone_angle>},
    {"--max-gap", nullptr, "LENGTH", nullptr, true, "maximum_gap_length",
     times_omega(D::maximum_gap_factor), "longest gap bridged (phase 4)", &set_double<&P::maximum_gap_length>},
    {"--min-length", nullptr, "LENGTH", nullptr, true, "minimum_curve_length",
     times_omega(D::minimum_curve_length_factor), "isolated curves shorter than this are dropped",
     &set_double<&P::minimum_curve_length>},
    {"--join-tees", nullptr, nullptr, "true", true, "join_t_junctions", "on",
     "join curve ends to the inside of other curves (T-junctions); key join_tees=true|false", &set_join},
    {"--no-join-tees", nullptr, nullptr, "false", false, "join_t_junctions", "",
     "do not join T-junctions", &set_join},
  };
  return table;
}

/// Finds a parameter option by its name or alias; nullptr if none.
inline const Parameter_option* find_parameter_option(std::string_view name)
{
  for (const Parameter_option& o : parameter_options())
    if (name == o.name || (o.alias && name == o.alias)) return &o;
  return nullptr;
}

} // namespace feature_curves_tool

#endif // FEATURE_CURVES_TOOL_PARAMETER_OPTIONS_H
