// SPDX-License-Identifier: GPL-3.0-or-later
// Named parameters turned into the numbers of a `Detection_parameters`: each
// is the user's value, checked, or its default from `Default_parameters` and
// the scale of the cloud.  Every message of a refused value repeats it.
#ifndef CGAL_FEATURE_CURVES_INTERNAL_RESOLVE_PARAMETERS_H
#define CGAL_FEATURE_CURVES_INTERNAL_RESOLVE_PARAMETERS_H

#include <CGAL/Feature_curves/Default_parameters.h>
#include <CGAL/Feature_curves/Detection_parameters.h>
#include <CGAL/Feature_curves/Invalid_input_error.h>
#include <CGAL/Feature_curves/internal/Parameter_value.h>
#include <CGAL/Feature_curves/parameters.h>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

namespace CGAL {
namespace Feature_curves {
namespace internal {

inline std::string value_text(double value)
{
  std::ostringstream s;
  s.precision(10);
  s << value;
  return s.str();
}

inline void refuse(const std::string& rule, double value)
{
  throw Invalid_input_error(rule + ", got " + value_text(value));
}

inline double check_positive_length(double value, const char* name)
{
  if (!(value > 0) || !std::isfinite(value)) refuse(std::string(name) + " must be a positive finite length", value);
  return value;
}

// The ranges of the numbers that are not lengths, each stated once: checked
// when they are resolved from named parameters and again when a phase takes
// a Detection_parameters, which may come from anywhere.
inline void check_ellipsoid_ratio(double c)
{
  if (!(c > 0 && c <= 1)) refuse("ellipsoid_ratio must be in (0, 1]", c);
}

inline void check_correlation_threshold(double sigma)
{
  if (!(sigma >= 0 && sigma <= 1)) refuse("correlation_threshold must be in [0, 1]", sigma);
}

inline void check_gap_cone_angle(double degrees)
{
  if (!(degrees > 0 && degrees < 90)) refuse("gap_cone_angle must be in (0, 90) degrees", degrees);
}

inline void check_minimum_curve_length(double length)
{
  if (!(length >= 0) || !std::isfinite(length))
    refuse("minimum_curve_length must be a non-negative finite length", length);
}

// A number from `np`, or `fallback`, passed through `check` (one of the above).
template <class NP, class Tag, class Check>
double checked_parameter(const NP& np, Tag tag, double fallback, const Check& check)
{
  const double value = parameter_value(np, tag, fallback);
  check(value);
  return value;
}

// A length from `np` if given (then checked), `fallback` otherwise.
template <class NP, class Tag>
double length_parameter(const NP& np, Tag tag, double fallback, const char* name)
{
  if (!parameter_given(np, tag)) return fallback;
  return check_positive_length(parameter_value(np, tag, fallback), name);
}

// A flag from `np`: `true`, `false`, or the numbers 1 and 0.
template <class NP, class Tag>
bool flag_parameter(const NP& np, Tag tag, bool fallback, const char* name)
{
  if (!parameter_given(np, tag)) return fallback;
  const double value = parameter_value(np, tag, fallback ? 1.0 : 0.0);
  if (!(value == 0 || value == 1)) refuse(std::string(name) + " must be true or false", value);
  return value == 1;
}

// The number of coefficients of a jet of degree `degree`: the points a fit needs.
inline std::size_t jet_coefficients(std::size_t degree) { return (degree + 1) * (degree + 2) / 2; }

// k and the degrees of the fits.  `adaptive`: k is not given, so the noise
// chooses it (see adapted_neighbors).
template <class NP>
void resolve_fit(const NP& np, Detection_parameters& p, bool& adaptive)
{
  const double k = parameter_value(np, internal_np::number_of_neighbors, double(Default_parameters::number_of_neighbors));
  adaptive = !parameter_given(np, internal_np::number_of_neighbors);
  const double d = parameter_value(np, CGAL::internal_np::degree_fitting, double(Default_parameters::degree_fitting));
  const double m = parameter_value(np, CGAL::internal_np::degree_monge, double(Default_parameters::degree_monge));
  if (!(d >= 2 && d <= 4 && d == std::floor(d))) refuse("degree_fitting must be an integer in [2, 4]", d);
  if (!(m >= 2 && m <= d && m == std::floor(m))) refuse("degree_monge must be an integer in [2, degree_fitting]", m);
  p.degree_fitting = std::size_t(d);
  p.degree_monge = std::size_t(m);
  const std::size_t needed = jet_coefficients(p.degree_fitting);
  if (!(k >= double(needed) && k <= 10000 && k == std::floor(k)))
    refuse("number_of_neighbors must be an integer in [" + std::to_string(needed) + ", 10000]: a jet of degree " +
             std::to_string(p.degree_fitting) + " needs that many points",
           k);
  p.number_of_neighbors = std::size_t(k);
}

// k of the fits against the default: what omega and the thresholds grow by.
inline double neighbors_ratio(std::size_t k) { return double(k) / double(Default_parameters::number_of_neighbors); }

// The number of neighbours of the fits on a cloud of noise `noise` and
// spacing `spacing`: the default up to `noise_for_default_neighbors`
// spacings, then in proportion to the noise, at most
// `maximum_adaptive_neighbors`; the user's k when given.
inline std::size_t adapted_neighbors(bool adaptive, std::size_t given, double noise, double spacing)
{
  if (!adaptive) return given;
  const double ratio = spacing > 0 ? noise / spacing / Default_parameters::noise_for_default_neighbors : 0;
  if (!(ratio > 1)) return Default_parameters::number_of_neighbors;
  return std::size_t(std::min(double(Default_parameters::maximum_adaptive_neighbors),
                              std::round(double(Default_parameters::number_of_neighbors) * ratio)));
}

// omega: `neighbor_radius` if given, else kappa * s * sqrt(k / 24) once the
// fits have more than the default number of neighbours.
template <class NP>
double resolve_neighbor_radius(const NP& np, double average_spacing, std::size_t number_of_neighbors)
{
  if (parameter_given(np, CGAL::internal_np::neighbor_radius))
    return check_positive_length(parameter_value(np, CGAL::internal_np::neighbor_radius, 1.0), "neighbor_radius");
  const double kappa = parameter_value(np, internal_np::neighbor_radius_factor, Default_parameters::neighbor_radius_factor);
  if (!(kappa > 0) || !std::isfinite(kappa)) refuse("neighbor_radius_factor must be positive and finite", kappa);
  if (!(average_spacing > 0))
    throw Invalid_input_error("the points have no spacing (all coincide): pass neighbor_radius");
  return kappa * average_spacing * std::sqrt(std::max(1.0, neighbors_ratio(number_of_neighbors)));
}

// The curvature thresholds: multiples of 1 / omega, times (k / 24)^(1/4)
// when the fits have more than the default number of neighbours.
template <class NP>
void resolve_thresholds(const NP& np, Detection_parameters& p)
{
  const double growth = std::pow(std::max(1.0, neighbors_ratio(p.number_of_neighbors)),
                                 Default_parameters::threshold_growth_exponent);
  const double omega = p.neighbor_radius;
  p.ridge_threshold =
    parameter_value(np, internal_np::ridge_threshold, Default_parameters::ridge_threshold_factor * growth / omega);
  p.valley_threshold =
    parameter_value(np, internal_np::valley_threshold, Default_parameters::valley_threshold_factor * growth / omega);
  if (!(p.ridge_threshold > 0)) refuse("ridge_threshold must be positive (+infinity: no ridges)", p.ridge_threshold);
  if (!(p.valley_threshold < 0)) refuse("valley_threshold must be negative (-infinity: no valleys)", p.valley_threshold);
}

// Phase 2, from omega = p.neighbor_radius.
template <class NP>
void resolve_correlation(const NP& np, Detection_parameters& p)
{
  p.correlation_radius = length_parameter(np, internal_np::correlation_radius,
                                          Default_parameters::correlation_radius_factor * p.neighbor_radius,
                                          "correlation_radius");
  p.ellipsoid_ratio =
    checked_parameter(np, internal_np::ellipsoid_ratio, Default_parameters::ellipsoid_ratio, check_ellipsoid_ratio);
  p.correlation_threshold = checked_parameter(np, internal_np::correlation_threshold,
                                              Default_parameters::correlation_threshold, check_correlation_threshold);
}

// Phase 4, from omega = p.neighbor_radius.
template <class NP>
void resolve_chaining(const NP& np, Detection_parameters& p)
{
  p.maximum_gap_length = length_parameter(np, internal_np::maximum_gap_length,
                                          Default_parameters::maximum_gap_factor * p.neighbor_radius,
                                          "maximum_gap_length");
  p.gap_cone_angle =
    checked_parameter(np, internal_np::gap_cone_angle, Default_parameters::gap_cone_angle, check_gap_cone_angle);
  p.join_t_junctions =
    flag_parameter(np, internal_np::join_t_junctions, Default_parameters::join_t_junctions, "join_t_junctions");
  p.minimum_curve_length =
    checked_parameter(np, internal_np::minimum_curve_length,
                      Default_parameters::minimum_curve_length_factor * p.neighbor_radius, check_minimum_curve_length);
}

// Everything that follows from the scale: p.average_spacing and
// p.number_of_neighbors must be set.
template <class NP>
void resolve_lengths(const NP& np, Detection_parameters& p)
{
  p.neighbor_radius = resolve_neighbor_radius(np, p.average_spacing, p.number_of_neighbors);
  p.local_scale = !parameter_given(np, CGAL::internal_np::neighbor_radius);
  resolve_thresholds(np, p);
  resolve_correlation(np, p);
  resolve_chaining(np, p);
}

} // namespace internal
} // namespace Feature_curves
} // namespace CGAL

#endif // CGAL_FEATURE_CURVES_INTERNAL_RESOLVE_PARAMETERS_H
