// SPDX-License-Identifier: GPL-3.0-or-later
// Every parameter of one detection, as resolved for one cloud.
#ifndef CGAL_FEATURE_CURVES_DETECTION_PARAMETERS_H
#define CGAL_FEATURE_CURVES_DETECTION_PARAMETERS_H

#include <cstddef>

namespace CGAL {
namespace Feature_curves {

/*!
  \ingroup PkgFeatureCurvesRef
  The parameters of a detection as numbers: the scale measured on the cloud
  and every default resolved from it (see `Default_parameters`), or the value
  the user gave.  `resolve_detection_parameters()` computes them; each phase
  function accepts them, so that the phases called one after the other give
  exactly what `detect_feature_curves()` gives; `Detection_statistics::parameters`
  reports those of a run.
*/
struct Detection_parameters
{
  /// \name The scale of the cloud
  /// @{
  double average_spacing = 0; ///< s, over the distinct points (their 6 nearest neighbours)
  double noise = 0;           ///< estimated standard deviation of the noise, model units
  /// Neighbours of each point in the graph that measures s and the noise and
  /// orients the normals.
  std::size_t scale_neighbors = 0;
  /// @}

  /// \name Phase 1
  /// @{
  std::size_t number_of_neighbors = 0; ///< k of the jet fits
  std::size_t degree_fitting = 0;      ///< degree of the jet
  std::size_t degree_monge = 0;        ///< degree of the Monge form
  double neighbor_radius = 0;          ///< omega, the unit of the lengths below
  double ridge_threshold = 0;          ///< dominant curvature above which a point is a ridge candidate
  double valley_threshold = 0;         ///< dominant curvature below which a point is a valley candidate
  /// @}

  /// \name Phase 2
  /// @{
  double correlation_radius = 0;    ///< delta
  double ellipsoid_ratio = 0;       ///< c
  double correlation_threshold = 0; ///< sigma_min
  /// @}

  /// \name Phase 4
  /// @{
  double maximum_gap_length = 0;   ///< longest gap bridged
  double gap_cone_angle = 0;       ///< xi, degrees
  bool join_t_junctions = true;    ///< whether ends join the inside of other curves
  double minimum_curve_length = 0; ///< isolated curves shorter than this are dropped
  /// @}

  /// Whether phase 1 measures each point's local scale
  /// (`Principal_curvatures::local_scale`), which then scales omega, delta
  /// and the curvature thresholds at the point: the values above are those
  /// at the typical (median) spacing of the cloud.  `false` when `neighbor_radius` was given: the
  /// lengths are then the same everywhere.
  bool local_scale = true;
};

} // namespace Feature_curves
} // namespace CGAL

#endif // CGAL_FEATURE_CURVES_DETECTION_PARAMETERS_H
