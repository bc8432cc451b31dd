// The template behind detect_ellipsoid() and detect_sphere() (detect.h):
// included by those two files only.
#ifndef FEATURE_CURVES_PYTHON_DETECT_IMPL_H
#define FEATURE_CURVES_PYTHON_DETECT_IMPL_H

#include "detect.h"

#include <CGAL/Feature_curves/detect_feature_curves.h>

namespace feature_curves_python {

// The C++ call, on the rows of `points` (Scalar: double or float), with the
// normals when given; the per-point outputs go straight into their arrays.
template <class Scalar, class Policy>
Network run_detect(const Scalar* points, std::size_t n, const double* normals, const Policy& policy,
                   const Parameters& parameters, const std::function<bool(double)>& callback,
                   const Point_outputs& outputs)
{
  const auto np = fcp::combine(make_named_parameters(parameters, callback),
                               CGAL::parameters::point_map(Point_rows<Scalar>{points}),
                               fcp::neighborhood_policy(policy),
                               fcp::principal_curvatures_map(outputs.curvature_map),
                               fcp::candidate_map(outputs.candidate_map),
                               fcp::feature_point_map(outputs.feature_map));
  if (normals != nullptr)
    return fc::detect_feature_curves(rows(n), fcp::combine(np, CGAL::parameters::normal_map(Vector_rows{normals})));
  return fc::detect_feature_curves(rows(n), np);
}

template <class Policy>
py::dict detect_with(Detect_input& input, const Policy& policy)
{
  const std::size_t n = std::size_t(input.points.shape(0));
  const Point_outputs outputs(n, input.per_point);
  const double* normals = input.normals ? input.normals->data() : nullptr;
  const bool single = py::isinstance<py::array_t<float>>(input.points);
  const void* data = input.points.data();
  Progress_relay relay(input.callback);
  const Network network = relay.run([&](const std::function<bool(double)>& callback) {
    if (single)
      return run_detect(static_cast<const float*>(data), n, normals, policy, input.parameters, callback, outputs);
    return run_detect(static_cast<const double*>(data), n, normals, policy, input.parameters, callback, outputs);
  });
  return detect_result(network, input, outputs);
}

} // namespace feature_curves_python

#endif // FEATURE_CURVES_PYTHON_DETECT_IMPL_H
