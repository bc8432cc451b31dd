// detect() with the growing sphere of Pang & Pang.
#include "detect_impl.h"

namespace feature_curves_python {

py::dict detect_sphere(Detect_input& input, const fc::Growing_sphere_neighborhood& policy)
{
  return detect_with(input, policy);
}

} // namespace feature_curves_python
