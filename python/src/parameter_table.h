// The tables of the Python module: the keyword arguments, from which the
// parameter pack of the C++ calls, the checks of the keywords, the signatures
// shown by help() and the type stubs are all made (adding a named parameter
// of the library to Python is one line of FEATURE_CURVES_PYTHON_PARAMETERS),
// and the fields of Detection_parameters, which Python sees as the dataclass
// DetectionParameters.  Every default comes from the library's
// Default_parameters.  (No pybind11 here: the C++ reference program of the
// tests reads its parameters through the same table.)
#ifndef FEATURE_CURVES_PYTHON_PARAMETER_TABLE_H
#define FEATURE_CURVES_PYTHON_PARAMETER_TABLE_H

#include <CGAL/Feature_curves/Default_parameters.h>
#include <CGAL/Feature_curves/Detection_parameters.h>
#include <CGAL/Feature_curves/parameters.h>
#include <CGAL/Named_function_parameters.h>

#include <cstddef>
#include <functional>
#include <optional>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

namespace feature_curves_python {

namespace fcp = CGAL::Feature_curves::parameters;
typedef CGAL::Feature_curves::Default_parameters Defaults;

/// The Python functions that take keywords of the table, as bits.
enum Function : unsigned {
  DETECT = 1u << 0,          ///< detect()
  RESOLVE = 1u << 1,         ///< resolve_detection_parameters()
  CHAIN_POLYLINES = 1u << 2, ///< chain_polylines()
  FIT = 1u << 3              ///< fit_parametric()
};
constexpr unsigned DETECTION = DETECT | RESOLVE;

/// How a value is read from Python: every number is passed to the library as
/// a double, which checks its range (and that an integer is one).  A BOOLEAN
/// is True or False, or the integers 0 and 1 as in C++.
enum class Kind { REAL, INTEGER, BOOLEAN };

/// A default of Default_parameters in a meaning: "0.5", "24".
inline std::string number(double value)
{
  std::ostringstream s;
  s.precision(10);
  s << value;
  return s.str();
}

// The defaults that follow the data are None in Python (the library derives
// them); the others show the library's value.
#define FEATURE_CURVES_NONE std::optional<double>()
#define FEATURE_CURVES_K number(double(Defaults::number_of_neighbors))
#define FEATURE_CURVES_GROWTH                                                                                 \
  (", times (k / " + FEATURE_CURVES_K + ")^" + number(Defaults::threshold_growth_exponent) + " when k > " + \
   FEATURE_CURVES_K)

// X(name, named-parameter function, kind, functions, default, meaning)
#define FEATURE_CURVES_PYTHON_PARAMETERS(X)                                                                          \
  X(number_of_neighbors, fcp::number_of_neighbors, INTEGER, DETECTION, FEATURE_CURVES_NONE,                           \
    "k, the points of each jet fit, the point itself included (an integer, at least the points the jet needs, at "   \
    "most 10000); None: " + FEATURE_CURVES_K + ", raised on noisy clouds to " + FEATURE_CURVES_K + " sigma / (" +      \
    number(Defaults::noise_for_default_neighbors) + " s) when the noise sigma exceeds " +                            \
    number(Defaults::noise_for_default_neighbors) + " average spacings s, at most " +                                \
    number(double(Defaults::maximum_adaptive_neighbors)))                                                            \
  X(degree_fitting, CGAL::parameters::degree_fitting, INTEGER, DETECTION, double(Defaults::degree_fitting),           \
    "degree of the fitted jet, in [2, 4]")                                                                            \
  X(degree_monge, CGAL::parameters::degree_monge, INTEGER, DETECTION, double(Defaults::degree_monge),                 \
    "degree of the Monge form, in [2, degree_fitting]")                                                               \
  X(neighbor_radius, CGAL::parameters::neighbor_radius, REAL, DETECTION | CHAIN_POLYLINES, FEATURE_CURVES_NONE,       \
    "omega, the unit of the lengths below; None: neighbor_radius_factor times the average spacing, times sqrt(k / " + \
    FEATURE_CURVES_K + ") when k > " + FEATURE_CURVES_K)                                                               \
  X(neighbor_radius_factor, fcp::neighbor_radius_factor, REAL, DETECTION, Defaults::neighbor_radius_factor,           \
    "kappa, omega in average spacings when neighbor_radius is None")                                                  \
  X(ridge_threshold, fcp::ridge_threshold, REAL, DETECTION, FEATURE_CURVES_NONE,                                      \
    "curvature above which a point is a ridge candidate (the thesis' upper_bound), > 0, inf for no ridges; None: " + \
    number(Defaults::ridge_threshold_factor) + " / omega" + FEATURE_CURVES_GROWTH)                                   \
  X(valley_threshold, fcp::valley_threshold, REAL, DETECTION, FEATURE_CURVES_NONE,                                    \
    "curvature below which a point is a valley candidate (lower_bound), < 0, -inf for no valleys; None: " +         \
    number(Defaults::valley_threshold_factor) + " / omega" + FEATURE_CURVES_GROWTH)                                  \
  X(correlation_threshold, fcp::correlation_threshold, REAL, DETECTION, Defaults::correlation_threshold,              \
    "sigma_min, the least linearity of a candidate's neighbourhood among the candidates of its type, in [0, 1]")     \
  X(correlation_radius, fcp::correlation_radius, REAL, DETECTION, FEATURE_CURVES_NONE,                                \
    "delta, the size of the neighbourhood of the linearity test; None: " +                                           \
    number(Defaults::correlation_radius_factor) + " omega")                                                          \
  X(ellipsoid_ratio, fcp::ellipsoid_ratio, REAL, DETECTION, Defaults::ellipsoid_ratio,                                \
    "c, the short to the long axes of the ellipsoid neighbourhood, in (0, 1]")                                       \
  X(gap_cone_angle, fcp::gap_cone_angle, REAL, DETECTION | CHAIN_POLYLINES, Defaults::gap_cone_angle,                 \
    "xi, in degrees in (0, 90): half-angle of the cone around a curve end in which it looks for what it joins")      \
  X(maximum_gap_length, fcp::maximum_gap_length, REAL, DETECTION | CHAIN_POLYLINES, FEATURE_CURVES_NONE,              \
    "the longest gap bridged between curve ends; None: " + number(Defaults::maximum_gap_factor) + " omega")         \
  X(join_t_junctions, fcp::join_t_junctions, BOOLEAN, DETECTION | CHAIN_POLYLINES, double(Defaults::join_t_junctions),\
    "whether a curve end that points at the inside of another curve of its type is joined to it (a T-junction)")    \
  X(minimum_curve_length, fcp::minimum_curve_length, REAL, DETECTION | CHAIN_POLYLINES, FEATURE_CURVES_NONE,          \
    "curves shorter than this that touch no other curve are dropped; None: " +                                       \
    number(Defaults::minimum_curve_length_factor) + " omega")                                                        \
  X(fitting_tolerance, fcp::fitting_tolerance, REAL, FIT, Defaults::fitting_tolerance,                                \
    "the largest distance, both ways, between a fitted segment and its piece of polyline, in average spacings")      \
  X(corner_angle, fcp::corner_angle, REAL, FIT, Defaults::corner_angle,                                               \
    "the turn, in degrees in (0, 180), above which a polyline is split at a corner")                                 \
  X(maximum_control_points, fcp::maximum_control_points, INTEGER, FIT, double(Defaults::maximum_control_points),      \
    "the most control points a fitted B-spline may get, at least 4")

/// One row of the table, as Python sees it.
struct Parameter_entry
{
  const char* name;
  Kind kind;
  unsigned functions;
  std::optional<double> default_value;
  std::string meaning;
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
/// parameter were absent (the library reads it so).
struct Parameters
{
#define FEATURE_CURVES_MEMBER(NAME, FUNCTION, KIND, FUNCTIONS, DEFAULT, MEANING) std::optional<double> NAME;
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

// X(name, kind, meaning): the fields of CGAL::Feature_curves::Detection_parameters,
// in its order (the checks below fail to compile when the struct changes).
#define FEATURE_CURVES_PYTHON_DETECTION_PARAMETERS(X)                                                         \
  X(average_spacing, REAL, "s, the average distance of a distinct point to its 6 nearest neighbours")         \
  X(noise, REAL, "the estimated standard deviation of the noise, in model units")                              \
  X(scale_neighbors, INTEGER,                                                                                  \
    "the neighbours of each point in the graph that measures s and the noise and orients the normals")        \
  X(number_of_neighbors, INTEGER, "k, the points of each jet fit")                                             \
  X(degree_fitting, INTEGER, "the degree of the jet")                                                          \
  X(degree_monge, INTEGER, "the degree of the Monge form")                                                     \
  X(neighbor_radius, REAL, "omega, the unit of the lengths")                                                   \
  X(ridge_threshold, REAL, "the dominant curvature above which a point is a ridge candidate")                  \
  X(valley_threshold, REAL, "the dominant curvature below which a point is a valley candidate")                \
  X(correlation_radius, REAL, "delta, the size of the neighbourhood of the linearity test")                    \
  X(ellipsoid_ratio, REAL, "c, the short to the long axes of the ellipsoid neighbourhood")                     \
  X(correlation_threshold, REAL, "sigma_min, the least linearity of a feature point's neighbourhood")          \
  X(maximum_gap_length, REAL, "the longest gap bridged between curve ends")                                    \
  X(gap_cone_angle, REAL, "xi, in degrees: half-angle of the cone in which a curve end looks for what it joins") \
  X(join_t_junctions, BOOLEAN, "whether curve ends are joined to the inside of other curves")                  \
  X(minimum_curve_length, REAL, "curves shorter than this that touch no other curve are dropped")             \
  X(local_scale, BOOLEAN, "whether omega, delta and the thresholds follow each point's local spacing")

/// The C++ type of a field of kind K.
template <Kind K>
using Field_type = std::conditional_t<K == Kind::REAL, double, std::conditional_t<K == Kind::INTEGER, std::size_t, bool>>;

/// One field of Detection_parameters, as Python sees it.
struct Field_entry
{
  const char* name;
  Kind kind;
  const char* meaning;
};

inline const std::vector<Field_entry>& detection_parameter_fields()
{
#define FEATURE_CURVES_FIELD(NAME, KIND, MEANING) Field_entry{#NAME, Kind::KIND, MEANING},
  static const std::vector<Field_entry> fields = {FEATURE_CURVES_PYTHON_DETECTION_PARAMETERS(FEATURE_CURVES_FIELD)};
#undef FEATURE_CURVES_FIELD
  return fields;
}

namespace table_checks {

typedef CGAL::Feature_curves::Detection_parameters Detection_parameters;

// The struct again, from the table: a field of the library's struct missing
// from the table, or of another type or place, fails one of the assertions.
struct Mirror
{
#define FEATURE_CURVES_MIRROR(NAME, KIND, MEANING) Field_type<Kind::KIND> NAME;
  FEATURE_CURVES_PYTHON_DETECTION_PARAMETERS(FEATURE_CURVES_MIRROR)
#undef FEATURE_CURVES_MIRROR
};
static_assert(sizeof(Mirror) == sizeof(Detection_parameters),
              "Detection_parameters has a field that FEATURE_CURVES_PYTHON_DETECTION_PARAMETERS lacks");
#define FEATURE_CURVES_CHECK_FIELD(NAME, KIND, MEANING)                                                         \
  static_assert(std::is_same<decltype(Detection_parameters::NAME), Field_type<Kind::KIND>>::value &&          \
                  offsetof(Detection_parameters, NAME) == offsetof(Mirror, NAME),                             \
                "Detection_parameters::" #NAME " is not of the kind or at the place the table says");
FEATURE_CURVES_PYTHON_DETECTION_PARAMETERS(FEATURE_CURVES_CHECK_FIELD)
#undef FEATURE_CURVES_CHECK_FIELD

} // namespace table_checks

} // namespace feature_curves_python

#endif // FEATURE_CURVES_PYTHON_PARAMETER_TABLE_H
