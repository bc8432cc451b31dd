// The calls of the detection library (library.h): the one translation unit
// of the module that instantiates it.
#include "library.h"

#include <CGAL/Feature_curves/chain_feature_curves.h>
#include <CGAL/Feature_curves/compute_principal_curvatures.h>
#include <CGAL/Feature_curves/detect_feature_curves.h>
#include <CGAL/Feature_curves/filter_feature_candidates.h>
#include <CGAL/Feature_curves/grow_feature_curves.h>
#include <CGAL/Feature_curves/resolve_detection_parameters.h>
#include <CGAL/Feature_curves/select_feature_candidates.h>

#include <utility>

namespace feature_curves_python {
namespace library {

namespace {

// `call(np)` with the normals of `points` added to `np` when there are some.
template <class NP, class Call>
auto with_normals(const Point_input& points, const NP& np, Call&& call)
{
  if (points.normals != nullptr)
    return call(fcp::combine(np, CGAL::parameters::normal_map(Vector_rows{points.normals})));
  return call(np);
}

auto point_map(const Point_input& points) { return CGAL::parameters::point_map(points.points); }

} // namespace

Network detect(const Point_input& points, const Parameters& parameters, const Chosen_neighborhood& policy,
               const Callback& callback, const Point_maps& maps)
{
  const auto np = fcp::combine(make_named_parameters(parameters, callback), point_map(points),
                               fcp::neighborhood_policy(policy), fcp::principal_curvatures_map(maps.curvatures),
                               fcp::candidate_map(maps.candidates), fcp::feature_point_map(maps.features));
  return with_normals(points, np, [&](const auto& all) { return fc::detect_feature_curves(rows(points.size), all); });
}

Detection_parameters resolve_detection_parameters(const Point_input& points, const Parameters& parameters)
{
  const auto np = fcp::combine(make_named_parameters(parameters, {}), point_map(points));
  return with_normals(points, np,
                      [&](const auto& all) { return fc::resolve_detection_parameters(rows(points.size), all); });
}

std::vector<Curvatures> compute_principal_curvatures(const Point_input& points, const Detection_parameters& p,
                                                     const Callback& callback)
{
  const auto np = fcp::combine(CGAL::parameters::callback(callback), point_map(points));
  return with_normals(points, np,
                      [&](const auto& all) { return fc::compute_principal_curvatures(rows(points.size), p, all); });
}

Labels select_feature_candidates(const std::vector<Curvatures>& curvatures, const Detection_parameters& p)
{
  return fc::select_feature_candidates<CGAL::Parallel_if_available_tag>(curvatures, p);
}

Labels filter_feature_candidates(const Point_input& points, const std::vector<Curvatures>& curvatures,
                                 const Labels& candidates, const Detection_parameters& p,
                                 const Chosen_neighborhood& policy, const Callback& callback)
{
  return fc::filter_feature_candidates(
    rows(points.size), curvatures, candidates, p,
    fcp::combine(CGAL::parameters::callback(callback), point_map(points), fcp::neighborhood_policy(policy)));
}

Network grow_feature_curves(const Point_input& points, const std::vector<Curvatures>& curvatures,
                            const Labels& features, const Detection_parameters& p)
{
  return fc::grow_feature_curves(rows(points.size), curvatures, features, p, point_map(points));
}

Network chain_feature_curves(const Point_input& points, const Labels& candidates, Network grown,
                             const Detection_parameters& p)
{
  return fc::chain_feature_curves(rows(points.size), candidates, std::move(grown), p, point_map(points));
}

void chain_polylines(Network& network, const Parameters& parameters)
{
  fc::chain_feature_curves(network, make_named_parameters(parameters, {}));
}

} // namespace library
} // namespace feature_curves_python
