// The keyword arguments of the Python functions: one table, from which the
// parameter pack of the C++ calls, the checks of the keywords, the signatures
// shown by help() and the type stubs are all made.  Adding a named parameter
// of the library to Python is one line of FEATURE_CURVES_PYTHON_PARAMETERS.
// (No pybind11 here: the C++ reference program of the tests reads its
// parameters through the same table.)
#ifndef FEATURE_CURVES_PYTHON_PARAMETER_TABLE_H
#define FEATURE_CURVES_PYTHON_PARAMETER_TABLE_H

#include <CGAL/Feature_curves/internal/Default_parameters.h>
#include <CGAL/Feature_curves/parameters.h>
#include <CGAL/Named_function_parameters.h>

#include <functional>
#include <optional>
#include <type_traits>
#include <vector>

namespace feature_curves_python {

namespace fcp = CGAL::Feature_curves::parameters;
typedef CGAL::Feature_curves::internal::Default_parameters Defaults;

/// The Python functions that take keywords of the table, as bits.
enum Function : unsigned {
  DETECT = 1u << 0,       ///< detect()
  CURVATURES = 1u << 1,   ///< compute_principal_curvatures()
  FILTER = 1u << 2,       ///< filter_feature_candidates()
  GROW = 1u << 3,         ///< grow_feature_curves()
  CHAIN = 1u << 4,        ///< chain_feature_curves()
  FIT = 1u << 5           ///< fit_parametric()
};

/// How a keyword's value is read from Python: every number is passed to the
/// library as a double, which checks its range (and that an integer is one).
enum class Kind { REAL, INTEGER, BOOLEAN };

// The omega-based defaults are None in Python: the library derives them from
// the data.  The others show the library's value.
constexpr unsigned SCALE = DETECT | CURVATURES | FILTER | GROW; // what the scale of the data depends on
#define FEATURE_CURVES_NONE std::optional<double>()

// X(name, named-parameter function, kind, functions, default, meaning)
#define FEATURE_CURVES_PYTHON_PARAMETERS(X)                                                                         \
  X(number_of_neighbors, fcp::number_of_neighbors, INTEGER, SCALE, FEATURE_CURVES_NONE,                               \
    "k, the points of each jet fit, the point itself included (an integer, at least the points the jet needs, at "  \
    "most 10000); None: 24, raised on noisy clouds to 24 sigma / (0.1 s) when the noise sigma exceeds 0.1 average " \
    "spacings s, at most 256")                                                                                       \
  X(degree_fitting, CGAL::parameters::degree_fitting, INTEGER, SCALE, 2.0, "degree of the fitted jet, in [2, 4]")   \
  X(degree_monge, CGAL::parameters::degree_monge, INTEGER, SCALE, 2.0,                                              \
    "degree of the Monge form, in [2, degree_fitting]")                                                              \
  X(neighbor_radius, CGAL::parameters::neighbor_radius, REAL, DETECT | FILTER | GROW | CHAIN, FEATURE_CURVES_NONE,   \
    "omega, the unit of the lengths below; None: neighbor_radius_factor times the average spacing, times "          \
    "sqrt(k / 24) when k > 24")                                                                                      \
  X(neighbor_radius_factor, fcp::neighbor_radius_factor, REAL, DETECT | FILTER | GROW,                               \
    Defaults::neighbor_radius_factor, "kappa, omega in average spacings when neighbor_radius is None")              \
  X(ridge_threshold, fcp::ridge_threshold, REAL, DETECT, FEATURE_CURVES_NONE,                                        \
    "curvature above which a point is a ridge candidate (the thesis' upper_bound), > 0, inf for no ridges; None: "  \
    "0.5 / omega, times (k / 24)^(1/4) when k > 24")                                                                 \
  X(valley_threshold, fcp::valley_threshold, REAL, DETECT, FEATURE_CURVES_NONE,                                      \
    "curvature below which a point is a valley candidate (lower_bound), < 0, -inf for no valleys; None: -0.5 / "    \
    "omega, times (k / 24)^(1/4) when k > 24")                                                                       \
  X(correlation_threshold, fcp::correlation_threshold, REAL, DETECT | FILTER, Defaults::correlation_threshold,      \
    "sigma_min, the least linearity of a candidate's neighbourhood among the candidates of its type, in [0, 1]")    \
  X(correlation_radius, fcp::correlation_radius, REAL, DETECT | FILTER, FEATURE_CURVES_NONE,                         \
    "delta, the size of the neighbourhood of the linearity test; None: 3 omega")                                    \
  X(ellipsoid_ratio, fcp::ellipsoid_ratio, REAL, DETECT | FILTER, Defaults::ellipsoid_ratio,                         \
    "c, the short to the long axes of the ellipsoid neighbourhood, in (0, 1]")                                      \
  X(gap_cone_angle, fcp::gap_cone_angle, REAL, DETECT | CHAIN, Defaults::gap_cone_angle_degrees,                     \
    "xi, in degrees in (0, 90): half-angle of the cone around a curve end in which it looks for what it joins")     \
  X(maximum_gap_length, fcp::maximum_gap_length, REAL, DETECT | CHAIN, FEATURE_CURVES_NONE,                          \
    "the longest gap bridged between curve ends; None: 4 omega")                                                     \
  X(join_t_junctions, fcp::join_t_junctions, BOOLEAN, DETECT | CHAIN, 1.0,                                           \
    "whether a curve end that points at the inside of another curve of its type is joined to it (a T-junction)")   \
  X(minimum_curve_length, fcp::minimum_curve_length, REAL, DETECT | CHAIN, FEATURE_CURVES_NONE,                      \
    "curves shorter than this that touch no other curve are dropped; None: 3 omega")                                 \
  X(fitting_tolerance, fcp::fitting_tolerance, REAL, FIT, 2.0,                                                       \
    "the largest distance, both ways, between a fitted segment and its piece of polyline, in average spacings")     \
  X(corner_angle, fcp::corner_angle, REAL, FIT, 45.0, "the turn, in degrees in (0, 180), above which a polyline is " \
                                                      "split at a corner")                                           \
  X(maximum_control_points, fcp::maximum_control_points, INTEGER, FIT, 50.0,                                         \
    "the most control points a fitted B-spline may get, at least 4")

/// One row of the table, as Python sees it.
struct Parameter_entry
{
  const char* name;
  Kind kind;
  unsigned functions;
  std::optional<double> default_value;
  const char* meaning;
};

inline const std::vector<Parameter_entry>& parameter_table()
{
#define FEATURE_CURVES_ENTRY(NAME, FUNCTION, KIND, FUNCTIONS, DEFAULT, MEANING) \
  Parameter_entry{#NAME, Kind::KIND, FUNCTIONS, DEFAULT, MEANING},
  static const std::vector<Parameter_entry> table = {FEATURE_CURVES_PYTHON_PARAMETERS(FEATURE_CURVES_ENTRY)};
#undef FEATURE_CURVES_ENTRY
  return table;
}

/// The values given: an empty optional is the library's default, as if the
/// parameter were absent (internal::parameter_value reads it so).
struct Parameters
{
#define FEATURE_CURVES_MEMBER(NAME, FUNCTION, KIND, FUNCTIONS, DEFAULT, MEANING) \
  std::optional<std::conditional_t<Kind::KIND == Kind::BOOLEAN, bool, double>> NAME;
  FEATURE_CURVES_PYTHON_PARAMETERS(FEATURE_CURVES_MEMBER)
#undef FEATURE_CURVES_MEMBER
};

/// The parameter pack of every C++ call: one type whatever was given.
inline auto make_named_parameters(const Parameters& p, const std::function<bool(double)>& callback)
{
#define FEATURE_CURVES_ARGUMENT(NAME, FUNCTION, KIND, FUNCTIONS, DEFAULT, MEANING) , FUNCTION(p.NAME)
  return fcp::combine(CGAL::parameters::callback(callback) FEATURE_CURVES_PYTHON_PARAMETERS(FEATURE_CURVES_ARGUMENT));
#undef FEATURE_CURVES_ARGUMENT
}

} // namespace feature_curves_python

#endif // FEATURE_CURVES_PYTHON_PARAMETER_TABLE_H
