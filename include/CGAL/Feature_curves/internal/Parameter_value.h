// SPDX-License-Identifier: GPL-3.0-or-later
// Reading a named parameter whose value may also be a `std::optional`: an
// empty optional means "the default", as if the parameter were absent.  Tools
// that choose at run time which parameters to set (the command-line tool)
// then need one parameter pack type instead of one per subset of parameters.
#ifndef CGAL_FEATURE_CURVES_INTERNAL_PARAMETER_VALUE_H
#define CGAL_FEATURE_CURVES_INTERNAL_PARAMETER_VALUE_H

#include <CGAL/Named_function_parameters.h>

#include <optional>
#include <type_traits>

namespace CGAL {
namespace Feature_curves {
namespace internal {

template <class T>
bool has_parameter_value(const T&) { return true; }
template <class T>
bool has_parameter_value(const std::optional<T>& value) { return value.has_value(); }
inline bool has_parameter_value(const CGAL::internal_np::Param_not_found&) { return false; }

template <class T>
const T& parameter_content(const T& value) { return value; }
template <class T>
const T& parameter_content(const std::optional<T>& value) { return *value; }

// Whether `np` sets the parameter `tag` (to a value, or to a non-empty optional).
template <class NP, class Tag>
bool parameter_given(const NP& np, Tag tag)
{
  return has_parameter_value(CGAL::parameters::get_parameter(np, tag));
}

// The parameter's value converted to D, or `fallback` when it is not given.
template <class D, class NP, class Tag>
D parameter_value(const NP& np, Tag tag, const D& fallback)
{
  const auto value = CGAL::parameters::get_parameter(np, tag);
  if constexpr (std::is_same<std::decay_t<decltype(value)>, CGAL::internal_np::Param_not_found>::value) {
    return fallback;
  } else {
    if (!has_parameter_value(value)) return fallback;
    return D(parameter_content(value));
  }
}

} // namespace internal
} // namespace Feature_curves
} // namespace CGAL

#endif // CGAL_FEATURE_CURVES_INTERNAL_PARAMETER_VALUE_H
