// SPDX-License-Identifier: GPL-3.0-or-later
// The exception through which every public function of the package refuses bad input.
#ifndef CGAL_FEATURE_CURVES_INVALID_INPUT_ERROR_H
#define CGAL_FEATURE_CURVES_INVALID_INPUT_ERROR_H

#include <stdexcept>
#include <string>

namespace CGAL {
namespace Feature_curves {

/// \ingroup PkgFeatureCurvesRef
/// Thrown when the input or a parameter cannot be processed: empty input, fewer
/// points than the fit needs, non-finite coordinates, non-positive radii,
/// thresholds out of range, inconsistent sizes.  `what()` names the offending
/// input or parameter and the accepted range.  Checks are always on: they do not
/// depend on `NDEBUG`.
class Invalid_input_error : public std::invalid_argument
{
public:
  /// `what()` is "Feature_curves: " followed by `message`.
  explicit Invalid_input_error(const std::string& message)
    : std::invalid_argument("Feature_curves: " + message)
  {}
};

} // namespace Feature_curves
} // namespace CGAL

#endif // CGAL_FEATURE_CURVES_INVALID_INPUT_ERROR_H
