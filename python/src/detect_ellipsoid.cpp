// detect() with the thesis' oriented ellipsoid (the default policy).
#include "detect_impl.h"

namespace feature_curves_python {

py::dict detect_ellipsoid(Detect_input& input, const fc::Oriented_ellipsoid_neighborhood& policy)
{
  return detect_with(input, policy);
}

} // namespace feature_curves_python
