// SPDX-License-Identifier: GPL-3.0-or-later
// The exception of the files of a tiled run.
#ifndef CGAL_FEATURE_CURVES_TILE_FILE_ERROR_H
#define CGAL_FEATURE_CURVES_TILE_FILE_ERROR_H

#include <CGAL/Feature_curves/Invalid_input_error.h>

#include <string>

namespace CGAL {
namespace Feature_curves {

/// \ingroup PkgFeatureCurvesTiles
/// An error of the files of a tiled run: not enough disk space for them, a
/// file that cannot be written, or one that an earlier step should have written.
class Tile_file_error : public Invalid_input_error
{
public:
  /// An error described by `message`.
  explicit Tile_file_error(const std::string& message) : Invalid_input_error(message) {}
};

} // namespace Feature_curves
} // namespace CGAL

#endif // CGAL_FEATURE_CURVES_TILE_FILE_ERROR_H
