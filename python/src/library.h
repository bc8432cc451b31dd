// The calls of the detection library, on the rows of numpy arrays, in plain
// C++ (no pybind11; the callers read the arrays and release the GIL).
//
// library.cpp is the one translation unit that instantiates them, with one
// type of each kind: one concurrency tag (the default), one point map for
// float64 and float32 (Point_rows), one neighbourhood policy chosen at run
// time (Chosen_neighborhood), one parameter pack (make_named_parameters()).
// detect_feature_curves() is so instantiated twice (with normals or without:
// the library reads them only when a normal_map is given), and the internals
// of each phase, which detect_feature_curves() shares with the phase
// functions, once.
#ifndef FEATURE_CURVES_PYTHON_LIBRARY_H
#define FEATURE_CURVES_PYTHON_LIBRARY_H

#include "parameter_table.h"
#include "point_maps.h"

#include <CGAL/Feature_curves/Detection_parameters.h>
#include <CGAL/Feature_curves/Growing_sphere_neighborhood.h>
#include <CGAL/Feature_curves/Oriented_ellipsoid_neighborhood.h>

#include <cstddef>
#include <functional>
#include <optional>
#include <vector>

namespace feature_curves_python {

/// The neighbourhood of phase 2 chosen at run time: the thesis' oriented
/// ellipsoid, or a growing sphere.  A model of the library's concept
/// CorrelationNeighborhood that hands each candidate to the chosen model, so
/// that phase 2 is instantiated once for both.
class Chosen_neighborhood
{
public:
  /// The ellipsoid.
  Chosen_neighborhood() = default;
  /// The sphere.
  explicit Chosen_neighborhood(const fc::Growing_sphere_neighborhood& sphere) : m_sphere(sphere) {}

  template <class CandidateSet>
  typename CandidateSet::FT linearity(std::size_t i, const CandidateSet& candidates) const
  {
    if (m_sphere) return m_sphere->linearity(i, candidates);
    return fc::Oriented_ellipsoid_neighborhood().linearity(i, candidates);
  }

private:
  std::optional<fc::Growing_sphere_neighborhood> m_sphere;
};

namespace library {

typedef std::function<bool(double)> Callback;
typedef CGAL::Feature_curves::Detection_parameters Detection_parameters;
typedef std::vector<fc::Feature_type> Labels;

/// detect_feature_curves(), the per-point outputs written through `maps`.
Network detect(const Point_input& points, const Parameters& parameters, const Chosen_neighborhood& policy,
               const Callback& callback, const Point_maps& maps);

/// resolve_detection_parameters().
Detection_parameters resolve_detection_parameters(const Point_input& points, const Parameters& parameters);

/// The phases with the resolved parameters.  Only phase 1 reads the normals.
std::vector<Curvatures> compute_principal_curvatures(const Point_input& points, const Detection_parameters& p,
                                                     const Callback& callback);
Labels select_feature_candidates(const std::vector<Curvatures>& curvatures, const Detection_parameters& p);
Labels filter_feature_candidates(const Point_input& points, const std::vector<Curvatures>& curvatures,
                                 const Labels& candidates, const Detection_parameters& p,
                                 const Chosen_neighborhood& policy, const Callback& callback);
Network grow_feature_curves(const Point_input& points, const std::vector<Curvatures>& curvatures,
                            const Labels& features, const Detection_parameters& p);
Network chain_feature_curves(const Point_input& points, const Labels& candidates, Network grown,
                             const Detection_parameters& p);

/// The chainer on polylines alone, in place, with the keywords' lengths.
void chain_polylines(Network& network, const Parameters& parameters);

} // namespace library

} // namespace feature_curves_python

#endif // FEATURE_CURVES_PYTHON_LIBRARY_H
