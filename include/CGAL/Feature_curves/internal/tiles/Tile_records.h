// SPDX-License-Identifier: GPL-3.0-or-later
// What the steps of a tiled run hand each other through files: fixed-size
// records of points with their curvatures, normals, votes on orientation,
// and the resolved parameters as text.
#ifndef CGAL_FEATURE_CURVES_INTERNAL_TILES_TILE_RECORDS_H
#define CGAL_FEATURE_CURVES_INTERNAL_TILES_TILE_RECORDS_H

#include <CGAL/Feature_curves/Detection_parameters.h>
#include <CGAL/Feature_curves/Principal_curvatures.h>
#include <CGAL/Feature_curves/internal/tiles/Tile_files.h>
#include <CGAL/Feature_curves/internal/tiles/Tile_points.h>

#include <cstdint>
#include <fstream>
#include <sstream>
#include <string>

namespace CGAL {
namespace Feature_curves {
namespace internal {
namespace tiles {

constexpr std::uint32_t no_piece = 0xffffffffu;

// A point's oriented normal after phase 1 (zero when its fit failed), and
// the piece of its tile's orientation it belongs to.
struct Normal_record
{
  double n[3] = {0, 0, 0};
  std::uint32_t piece = no_piece;
  std::uint32_t unused = 0;
};

// A point with its curvatures and its local spacing (Local_scale.h), of
// type `type` (-1 while unknown); its local scale is known once the
// orientation step has the median local spacing of the cloud (1 before).
struct Curvature_record
{
  double p[3];
  double k_max, k_min;
  double d_max[3], d_min[3], normal[3];
  double local_spacing, local_scale;
  std::uint32_t piece;
  std::int32_t type;

  static Curvature_record of(const Point_3& q, const Principal_curvatures<Kernel>& c, double local_spacing,
                             std::uint32_t piece, std::int32_t type)
  {
    Curvature_record r;
    r.local_spacing = local_spacing;
    r.local_scale = c.local_scale;
    for (int a = 0; a < 3; ++a) {
      r.p[a] = q[a];
      r.d_max[a] = c.d_max[a];
      r.d_min[a] = c.d_min[a];
      r.normal[a] = c.normal[a];
    }
    r.k_max = c.k_max;
    r.k_min = c.k_min;
    r.piece = piece;
    r.type = type;
    return r;
  }
  Point_3 point() const { return Point_3(p[0], p[1], p[2]); }
  Principal_curvatures<Kernel> curvatures() const
  {
    Principal_curvatures<Kernel> c;
    c.k_max = k_max;
    c.k_min = k_min;
    c.d_max = Vector_3(d_max[0], d_max[1], d_max[2]);
    c.d_min = Vector_3(d_min[0], d_min[1], d_min[2]);
    c.normal = Vector_3(normal[0], normal[1], normal[2]);
    c.local_scale = local_scale;
    c.valid = true;
    return c;
  }
};

// A point of another tile's own set whose fit this tile computed exactly:
// its owner, its record there, and this tile's piece and normal for it.
struct Vote_record
{
  std::uint32_t owner;
  std::uint32_t piece;
  std::uint64_t record;
  double n[3];
};

// A piece of a tile's orientation (a connected component of its neighbour
// graph): its highest own point, which orients it on the whole cloud when
// it is the highest of its component.
struct Piece_record
{
  double highest[3];
  std::uint64_t own_points;
};

// A curve vertex placed on the crest: curve, vertex, position.
struct Placed_vertex
{
  std::uint32_t curve, vertex;
  double p[3];
};

// The parameters of a run as text, every number to the last bit.
inline void save_parameters(const std::string& path, const Detection_parameters& p)
{
  std::ostringstream s;
  s.precision(17);
  s << "average_spacing " << p.average_spacing << "\nnoise " << p.noise << "\nscale_neighbors " << p.scale_neighbors
    << "\nnumber_of_neighbors " << p.number_of_neighbors << "\ndegree_fitting " << p.degree_fitting
    << "\ndegree_monge " << p.degree_monge << "\nneighbor_radius " << p.neighbor_radius << "\nridge_threshold "
    << p.ridge_threshold << "\nvalley_threshold " << p.valley_threshold << "\ncorrelation_radius "
    << p.correlation_radius << "\nellipsoid_ratio " << p.ellipsoid_ratio << "\ncorrelation_threshold "
    << p.correlation_threshold << "\nmaximum_gap_length " << p.maximum_gap_length << "\ngap_cone_angle "
    << p.gap_cone_angle << "\njoin_t_junctions " << p.join_t_junctions << "\nminimum_curve_length "
    << p.minimum_curve_length << "\nlocal_scale " << p.local_scale << "\n";
  const std::string str = s.str();
  write_file(path, std::vector<char>(str.begin(), str.end()));
}

inline Detection_parameters load_parameters(const std::string& path)
{
  std::ifstream in(path);
  if (!in) throw Tile_file_error("cannot read '" + path + "': run the step that resolves the parameters first");
  Detection_parameters p;
  std::string name;
  auto number = [&](double& v) {
    std::string text;
    in >> text;
    v = std::strtod(text.c_str(), nullptr); // reads "inf" too
  };
  while (in >> name) {
    double v = 0;
    number(v);
    if (name == "average_spacing") p.average_spacing = v;
    else if (name == "noise") p.noise = v;
    else if (name == "scale_neighbors") p.scale_neighbors = std::size_t(v);
    else if (name == "number_of_neighbors") p.number_of_neighbors = std::size_t(v);
    else if (name == "degree_fitting") p.degree_fitting = std::size_t(v);
    else if (name == "degree_monge") p.degree_monge = std::size_t(v);
    else if (name == "neighbor_radius") p.neighbor_radius = v;
    else if (name == "ridge_threshold") p.ridge_threshold = v;
    else if (name == "valley_threshold") p.valley_threshold = v;
    else if (name == "correlation_radius") p.correlation_radius = v;
    else if (name == "ellipsoid_ratio") p.ellipsoid_ratio = v;
    else if (name == "correlation_threshold") p.correlation_threshold = v;
    else if (name == "maximum_gap_length") p.maximum_gap_length = v;
    else if (name == "gap_cone_angle") p.gap_cone_angle = v;
    else if (name == "join_t_junctions") p.join_t_junctions = v != 0;
    else if (name == "minimum_curve_length") p.minimum_curve_length = v;
    else if (name == "local_scale") p.local_scale = v != 0;
  }
  return p;
}

} // namespace tiles
} // namespace internal
} // namespace Feature_curves
} // namespace CGAL

#endif // CGAL_FEATURE_CURVES_INTERNAL_TILES_TILE_RECORDS_H
