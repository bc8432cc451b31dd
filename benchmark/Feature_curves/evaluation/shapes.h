// Synthetic shapes with exact ground truth for the accuracy evaluation of
// Feature_curves (benchmark/Feature_curves/evaluate_accuracy.cpp).
//
// Each generator samples a surface with a fixed seed (std::mt19937, one draw per
// statement so that the order of the draws, hence the cloud, is the same with
// every compiler) and returns:
//   - the points, and the exact unit outward normal of the surface at each;
//   - the ground-truth feature curves as densely sampled polylines (a closed
//     curve has front() == back()), each a ridge (convex crease or crest) or a
//     valley (concave);
//   - the ground-truth junctions, where three or more curves meet.
// Noise is added afterwards by `with_noise()`, so that every noise level of a
// shape perturbs the same clean sampling.
#ifndef FEATURE_CURVES_EVALUATION_SHAPES_H
#define FEATURE_CURVES_EVALUATION_SHAPES_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Feature_curves/Principal_curvatures.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/compute_average_spacing.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <functional>
#include <limits>
#include <map>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace feature_curves_evaluation {

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef Kernel::Point_3 Point_3;
typedef Kernel::Vector_3 Vector_3;
typedef std::vector<Point_3> Polyline;
typedef CGAL::Feature_curves::Feature_type Feature_type;

const double pi = 3.14159265358979323846;

/// The exact feature curves of a shape.
struct Ground_truth
{
  std::vector<Polyline> curves;    ///< densely sampled; a closed curve has front() == back()
  std::vector<Feature_type> types; ///< RIDGE = convex, VALLEY = concave; one per curve
  std::vector<Point_3> junctions;  ///< points where three or more curves meet
};

/// A sampled surface with its ground truth.
struct Shape
{
  std::string name;        ///< short identifier, used in tables and file names
  std::string description; ///< one line: the geometry and its parameters
  std::vector<Point_3> points;
  std::vector<Vector_3> normals; ///< unit outward normals at the points (of the clean surface)
  Ground_truth truth;
  /// Creases of the sampled surface that are not features of the modelled
  /// shape (the facets of a tessellated cylinder, the seams where two smooth
  /// bumps meet): a detection there is neither right nor wrong, and the scorer
  /// leaves out the detected samples that are nearer to these curves than to
  /// the truth (within its largest tolerance).
  std::vector<Polyline> ignored;
  /// For an open patch: the distance from a point to the patch's border (the
  /// border is not a feature, so its neighbourhood is left out of the scores).
  /// Empty for a closed surface.
  std::function<double(const Point_3&)> distance_to_border;
};

// ---------------------------------------------------------------------------
// Small helpers.

namespace internal {

inline double norm(const Vector_3& v) { return std::sqrt(v.squared_length()); }
inline Vector_3 unit(const Vector_3& v) { return v / norm(v); }

// Subdivides every segment of `polyline` into pieces no longer than `step`.
inline Polyline densify(const Polyline& polyline, double step)
{
  Polyline out;
  if (polyline.empty()) return out;
  out.push_back(polyline.front());
  for (std::size_t i = 1; i < polyline.size(); ++i) {
    const Vector_3 d = polyline[i] - polyline[i - 1];
    const std::size_t pieces = std::max<std::size_t>(1, std::size_t(std::ceil(norm(d) / step)));
    for (std::size_t k = 1; k < pieces; ++k) out.push_back(polyline[i - 1] + (double(k) / pieces) * d);
    out.push_back(polyline[i]);
  }
  return out;
}

// An arc of great circle on the unit sphere: a cos t + b sin t, t in [0, length],
// with a and b orthonormal.
struct Sphere_arc
{
  Vector_3 a, b;
  double length;

  Sphere_arc(const Vector_3& a_, const Vector_3& b_, double length_) : a(a_), b(b_), length(length_)
  {
    if (std::abs(a * a - 1) > 1e-12 || std::abs(b * b - 1) > 1e-12 || std::abs(a * b) > 1e-12)
      throw std::logic_error("Sphere_arc: a and b must be orthonormal");
  }

  Vector_3 at(double t) const { return std::cos(t) * a + std::sin(t) * b; }

  // Geodesic distance from the unit vector u to the arc; `nearest` receives
  // the nearest point of the arc.  Outside the arc's angular range the
  // distance to the great-circle point grows with the angular offset, so the
  // nearest point is then one of the two ends.
  double distance(const Vector_3& u, Vector_3& nearest) const
  {
    const double x = u * a, y = u * b;
    const double t = std::atan2(y, x);
    if (x * x + y * y > 0 && t >= 0 && t <= length) {
      nearest = at(t);
    } else {
      const Vector_3 end = at(length);
      nearest = (u * a >= u * end) ? a : end;
    }
    return std::atan2(norm(CGAL::cross_product(u, nearest)), u * nearest);
  }

  Polyline polyline(double radius, std::size_t pieces) const
  {
    Polyline p;
    for (std::size_t k = 0; k <= pieces; ++k)
      p.push_back(CGAL::ORIGIN + radius * at(length * double(k) / pieces));
    return p;
  }
};

inline Vector_3 random_unit_vector(std::mt19937& rng)
{
  std::normal_distribution<double> gauss(0.0, 1.0);
  for (;;) {
    const double x = gauss(rng);
    const double y = gauss(rng);
    const double z = gauss(rng);
    const double n2 = x * x + y * y + z * z;
    if (n2 > 1e-20) return Vector_3(x, y, z) / std::sqrt(n2);
  }
}

} // namespace internal

/// Diagonal of the axis-aligned bounding box of `points`.
inline double bounding_box_diagonal(const std::vector<Point_3>& points)
{
  if (points.empty()) return 0.0;
  const CGAL::Bbox_3 box = CGAL::bbox_3(points.begin(), points.end());
  const double dx = box.xmax() - box.xmin(), dy = box.ymax() - box.ymin(), dz = box.zmax() - box.zmin();
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

/// A copy of `clean` whose points are moved by isotropic Gaussian noise: each
/// coordinate gets an independent N(0, sigma^2) displacement with
/// sigma = `fraction` times the diagonal of the clean bounding box (the mean
/// displacement is then about 1.6 sigma).  The normals stay those of the clean
/// surface.  For a given seed the displacements of two noise levels are the
/// same draws scaled, so the levels differ only in amplitude.
inline Shape with_noise(const Shape& clean, double fraction, unsigned seed)
{
  Shape noisy = clean;
  if (fraction == 0) return noisy;
  const double sigma = fraction * bounding_box_diagonal(clean.points);
  std::mt19937 rng(seed);
  std::normal_distribution<double> gauss(0.0, 1.0);
  for (Point_3& p : noisy.points) {
    const double dx = gauss(rng);
    const double dy = gauss(rng);
    const double dz = gauss(rng);
    p = p + sigma * Vector_3(dx, dy, dz);
  }
  return noisy;
}

// ---------------------------------------------------------------------------
// 1. The thesis' sphere with a T of raised ridges.

/*!
  The unit sphere with three smooth ridges meeting in a T: a bar (an arc of
  the equator, `bar_degrees` long, centred on (1, 0, 0)) and a stem (the arc of
  the meridian of longitude 0 from (1, 0, 0) towards the north pole,
  `stem_degrees` long).  In the direction of the unit vector u the surface has
  radius r(u) = 1 + a exp(-d^2 / (2 w^2)), d being the geodesic distance from u
  to the union of the arcs, so the crest is the T itself at radius 1 + a, with
  a normal curvature across it of a / w^2 + 1 / (1 + a) (the crest's second
  derivative is exactly -a / w^2, its slope zero).

  Defaults a = 0.16, w = 0.08: a crest curvature of about 26, twice the default
  ridge threshold 0.5 / omega of the detector at 50k points (omega = 2.5 times
  the spacing, about 0.03), a Gaussian wide enough (w is about 6 spacings) that
  the jet fit over 24 neighbours resolves it, and the steepest slope of the
  flanks 0.6 a / w = 1.2.  The foot of the bump is concave: at sqrt(3) w
  from the crest the profile's second derivative is 2 e^-1.5 a / w^2 = 11, so
  with the slope there (0.77) the curvature across is about -4.6, below the
  valley threshold of a clean cloud (-14.7) but not of a noisy one, whose
  larger fits lower the threshold (about -4.8 at 0.3% noise).  These valleys
  are `ignored`, not scored.

  Where bar and stem meet, r = max of the two bumps, so the surface is only
  C0 along the two bisectors of the inner corners of the T (the points
  equidistant from bar and stem): two short concave creases, sharp (over 30
  degrees) to about 2 w from the arcs and fading by 3 w.  They are not
  features of the T: they are `ignored` up to 3 w from the arcs.

  Sampling: uniform over the area of the surface (directions drawn uniformly
  and kept with a probability proportional to the area element
  r sqrt(r^2 + |grad r|^2)); exact normals r u - grad r.

  Ground truth: three ridges starting at the junction (1 + a, 0, 0): the two
  halves of the bar and the stem.
*/
inline Shape t_sphere(std::size_t n = 50000, unsigned seed = 1, double a = 0.16, double w = 0.08,
                      double bar_degrees = 120, double stem_degrees = 60)
{
  using internal::Sphere_arc;
  const double deg = pi / 180;
  const Vector_3 x(1, 0, 0), y(0, 1, 0), z(0, 0, 1);
  const double half_bar = 0.5 * bar_degrees * deg;
  // From longitude -bar/2 eastwards along the equator.
  const Sphere_arc bar{std::cos(half_bar) * x - std::sin(half_bar) * y, std::sin(half_bar) * x + std::cos(half_bar) * y,
                       bar_degrees * deg};
  const Sphere_arc stem{x, z, stem_degrees * deg};

  Shape shape;
  shape.name = "t_sphere";
  std::ostringstream d;
  d << "unit sphere with a T of Gaussian ridges (bar " << bar_degrees << " deg, stem " << stem_degrees
    << " deg, a = " << a << ", w = " << w << ", crest curvature ~" << a / (w * w) + 1 / (1 + a)
    << "); the 2 seams at its inner corners and the valleys at the feet ignored";
  shape.description = d.str();

  // Upper bound of the area element r sqrt(r^2 + r_d^2), r <= 1 + a, |r_d| <= a / w e^-1/2.
  const double max_slope = a / w * std::exp(-0.5);
  const double max_element = (1 + a) * std::sqrt((1 + a) * (1 + a) + max_slope * max_slope);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  shape.points.reserve(n);
  shape.normals.reserve(n);
  while (shape.points.size() < n) {
    const Vector_3 u = internal::random_unit_vector(rng);
    const double keep = uniform(rng);
    Vector_3 c_bar, c_stem;
    const double d_bar = bar.distance(u, c_bar), d_stem = stem.distance(u, c_stem);
    const double dist = std::min(d_bar, d_stem);
    const Vector_3 c = d_bar <= d_stem ? c_bar : c_stem;
    const double bump = a * std::exp(-dist * dist / (2 * w * w));
    const double r = 1 + bump;
    const double r_d = -dist / (w * w) * bump; // dr / dd
    if (keep * max_element > r * std::sqrt(r * r + r_d * r_d)) continue;
    // Unit tangent direction in which d grows (away from the nearest arc point).
    Vector_3 g = u * (u * c) - c;
    const double gl = internal::norm(g);
    g = gl > 0 ? g / gl : Vector_3(0, 0, 0);
    shape.points.push_back(CGAL::ORIGIN + r * u);
    shape.normals.push_back(internal::unit(r * u - r_d * g));
  }

  const double radius = 1 + a;
  const std::size_t pieces = 2000;
  shape.truth.curves.push_back(Sphere_arc{x, -y, 0.5 * bar_degrees * deg}.polyline(radius, pieces));
  shape.truth.curves.push_back(Sphere_arc{x, y, 0.5 * bar_degrees * deg}.polyline(radius, pieces));
  shape.truth.curves.push_back(stem.polyline(radius, pieces));
  shape.truth.types.assign(3, Feature_type::RIDGE);
  shape.truth.junctions.push_back(CGAL::ORIGIN + radius * x);
  // The seams: |u.y| = |u.z| = c with u.x > 0, c from 0 (the junction) to sin(3 w).
  for (double side : {-1.0, 1.0}) {
    Polyline seam;
    for (std::size_t k = 0; k <= pieces; ++k) {
      const double c = std::sin(3 * w) * double(k) / pieces;
      const Vector_3 u(std::sqrt(1 - 2 * c * c), side * c, c);
      const double dist = std::asin(c);
      seam.push_back(CGAL::ORIGIN + (1 + a * std::exp(-dist * dist / (2 * w * w))) * u);
    }
    shape.ignored.push_back(seam);
  }
  // The feet: a raised ridge is concave on both sides, most at sqrt(3) w from
  // its crest where the Gaussian profile inflects the most; those are real
  // valleys of the surface that the thesis' ground truth leaves out, found
  // when the threshold of the curvature is low enough (as on noisy clouds,
  // whose larger fits make weaker bends count).  They are `ignored`: pieces
  // of the curves at sqrt(3) w from each arc (both sides and around the free
  // ends), kept where no other arc is nearer.
  const double foot = std::sqrt(3.0) * w;
  const double foot_radius = 1 + a * std::exp(-1.5);
  for (const Sphere_arc* arc : {&bar, &stem}) {
    const Vector_3 normal = CGAL::cross_product(arc->a, arc->b);
    auto keep_piece = [&](const std::vector<Vector_3>& directions) {
      Polyline piece;
      for (const Vector_3& u : directions) {
        Vector_3 c_bar, c_stem;
        const double nearest = std::min(bar.distance(u, c_bar), stem.distance(u, c_stem));
        if (nearest >= foot - 1e-9) {
          piece.push_back(CGAL::ORIGIN + foot_radius * u);
        } else {
          if (piece.size() >= 2) shape.ignored.push_back(piece);
          piece.clear();
        }
      }
      if (piece.size() >= 2) shape.ignored.push_back(piece);
    };
    for (double side : {-1.0, 1.0}) {
      std::vector<Vector_3> directions;
      for (std::size_t k = 0; k <= pieces; ++k)
        directions.push_back(std::cos(foot) * arc->at(arc->length * double(k) / pieces) +
                             side * std::sin(foot) * normal);
      keep_piece(directions);
    }
    // Around each end: the points at distance `foot` beyond it.
    for (double t : {0.0, arc->length}) {
      const Vector_3 end = arc->at(t), outward = t == 0 ? -arc->at(pi / 2) : arc->at(t + pi / 2);
      std::vector<Vector_3> directions;
      for (std::size_t k = 0; k <= pieces / 4; ++k) {
        const double phi = -pi / 2 + pi * double(k) / (pieces / 4);
        const Vector_3 tangent = std::cos(phi) * outward + std::sin(phi) * normal;
        directions.push_back(std::cos(foot) * end + std::sin(foot) * tangent);
      }
      keep_piece(directions);
    }
  }
  return shape;
}

// ---------------------------------------------------------------------------
// 2. The cube.

/// The surface of the cube [-1, 1]^3, sampled uniformly (a face chosen
/// uniformly, then a uniform point on it).  Ground truth: the 12 edges
/// (convex, 90 degrees), the 8 corners as three-way junctions.
inline Shape cube(std::size_t n = 60000, unsigned seed = 2)
{
  Shape shape;
  shape.name = "cube";
  shape.description = "surface of the cube [-1,1]^3, uniform; 12 edges, 8 corners";
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> face(0, 5);
  std::uniform_real_distribution<double> coordinate(-1.0, 1.0);
  shape.points.reserve(n);
  shape.normals.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    const int f = face(rng);
    const double u = coordinate(rng);
    const double v = coordinate(rng);
    const int axis = f / 2;
    const double side = (f % 2) ? 1.0 : -1.0;
    double c[3], nv[3] = {0, 0, 0};
    c[axis] = side;
    c[(axis + 1) % 3] = u;
    c[(axis + 2) % 3] = v;
    nv[axis] = side;
    shape.points.emplace_back(c[0], c[1], c[2]);
    shape.normals.emplace_back(nv[0], nv[1], nv[2]);
  }
  for (int i = 0; i < 8; ++i) {
    const Point_3 corner(i & 1 ? 1 : -1, i & 2 ? 1 : -1, i & 4 ? 1 : -1);
    shape.truth.junctions.push_back(corner);
    for (int bit : {1, 2, 4}) {
      if (i & bit) continue;
      const int j = i | bit;
      const Point_3 other(j & 1 ? 1 : -1, j & 2 ? 1 : -1, j & 4 ? 1 : -1);
      shape.truth.curves.push_back(internal::densify({corner, other}, 1e-3));
      shape.truth.types.push_back(Feature_type::RIDGE);
    }
  }
  return shape;
}

// ---------------------------------------------------------------------------
// 3. Two close parallel ridges (the thesis' interference case).

/*!
  An open square patch |x|, |y| <= 1 with the piecewise-linear profile
  z(x) = max(0, h - m |x - x1|, h - m |x - x2|), x1 = -D / 2, x2 = D / 2:
  two roofs of slope m whose inner slopes meet between them.  Ground truth,
  all along y in [-1, 1]: the two ridges (x = x1, x2, turning angle
  2 atan m), the valley where the roofs meet (x = 0) and the two valleys at
  their feet (x = x1 - h / m, x2 + h / m).  No junctions.

  D is set from the sampling so that the ridges are `ridge_distance_in_omega`
  times the detector's default omega (2.5 average spacings) apart: the
  spacing s of a flat square sampled with the same n and seed is measured
  (CGAL::compute_average_spacing, 6 neighbours) and scaled by the square root
  of the ratio of the areas.  With the defaults (3.5 omega, m = 1, h = 0.25)
  the ridges are about 8.75 s apart and the middle valley 4.4 s from each.

  The border of the patch is not a feature: `distance_to_border` lets the
  scorer leave out its neighbourhood.  Sampling uniform over the area.
*/
inline Shape parallel_ridges(std::size_t n = 50000, unsigned seed = 3, double ridge_distance_in_omega = 3.5,
                             double m = 1.0, double h = 0.25)
{
  // The spacing of a flat sampling of the square with the same count.
  double flat_spacing;
  {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> coordinate(-1.0, 1.0);
    std::vector<Point_3> flat;
    flat.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
      const double x = coordinate(rng);
      const double y = coordinate(rng);
      flat.emplace_back(x, y, 0.0);
    }
    flat_spacing = CGAL::compute_average_spacing<CGAL::Sequential_tag>(flat, 6);
  }
  const double slant = std::sqrt(1 + m * m);
  // The sloped band is D + 2 h / m wide; its area is larger by `slant`.
  auto area = [&](double D) { return 2.0 * ((2.0 - (D + 2 * h / m)) + (D + 2 * h / m) * slant); };
  double D = ridge_distance_in_omega * 2.5 * flat_spacing;
  D = ridge_distance_in_omega * 2.5 * flat_spacing * std::sqrt(area(D) / 4.0);
  const double x1 = -D / 2, x2 = D / 2;

  Shape shape;
  shape.name = "parallel_ridges";
  std::ostringstream d;
  d << "open square patch, two roofs (slope " << m << ", height " << h << ") with ridges " << D
    << " apart (~" << ridge_distance_in_omega << " omega), 3 valleys; border excluded";
  shape.description = d.str();

  auto height = [&](double x, int& piece) {
    const double r1 = h - m * std::abs(x - x1), r2 = h - m * std::abs(x - x2);
    piece = 0;
    double z = 0;
    if (r1 > z) { z = r1; piece = 1; }
    if (r2 > z) { z = r2; piece = 2; }
    return z;
  };

  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> coordinate(-1.0, 1.0);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  shape.points.reserve(n);
  shape.normals.reserve(n);
  while (shape.points.size() < n) {
    const double x = coordinate(rng);
    const double y = coordinate(rng);
    const double keep = uniform(rng);
    int piece;
    const double z = height(x, piece);
    const double element = piece == 0 ? 1.0 : slant;
    if (keep * slant > element) continue;
    double dzdx = 0;
    if (piece == 1) dzdx = x > x1 ? -m : m;
    if (piece == 2) dzdx = x > x2 ? -m : m;
    shape.points.emplace_back(x, y, z);
    shape.normals.push_back(internal::unit(Vector_3(-dzdx, 0, 1)));
  }

  auto line = [&](double x, double z, Feature_type type) {
    shape.truth.curves.push_back(internal::densify({Point_3(x, -1, z), Point_3(x, 1, z)}, 1e-3));
    shape.truth.types.push_back(type);
  };
  line(x1 - h / m, 0, Feature_type::VALLEY);
  line(x1, h, Feature_type::RIDGE);
  line(0, h - m * D / 2, Feature_type::VALLEY);
  line(x2, h, Feature_type::RIDGE);
  line(x2 + h / m, 0, Feature_type::VALLEY);
  shape.distance_to_border = [](const Point_3& p) {
    return std::min(1.0 - std::abs(p.x()), 1.0 - std::abs(p.y()));
  };
  return shape;
}

// ---------------------------------------------------------------------------
// 4. Fandisk.

/*!
  The triangle mesh `off_file` (CGAL's fandisk.off) sampled uniformly over its
  area (a face chosen with probability proportional to its area, then a
  uniform point in it), with the exact normal of the face (outward: the mesh
  is reoriented if needed).

  Ground truth: the mesh edges whose dihedral angle, the angle between the
  normals of their two faces, exceeds `crease_degrees` (30 by default), convex
  (ridge) or concave (valley) by the side of the second face's opposite vertex
  with respect to the first face's plane.  They are chained into curves that
  end at vertices where the number of crease edges is not 2, or where the
  type changes; chains without such a vertex are closed curves.  Junctions are
  the vertices with three or more crease edges.

  fandisk.off has, besides its creases of 75-95 degrees and a few of 30-70,
  about 150 edges of 22-23 degrees and 90 of 11 degrees: the facets of its
  coarsely tessellated cylindrical parts.  The sampled surface does bend
  there, but these are not features of the modelled shape: the edges between
  `ignored_degrees` (10) and `crease_degrees` are `ignored` (each edge a
  polyline), the gentler ones (the fine tessellation of the smooth parts,
  under 10 degrees) are simply not features.

  \throws std::runtime_error if the file cannot be read as a triangle mesh.
*/
namespace internal {

typedef CGAL::Surface_mesh<Point_3> Mesh;

// The triangle mesh of `off_file`, outward oriented when it is closed, and
// the unit normal of each face (zero for a degenerate face).
inline Mesh read_oriented_mesh(const std::string& off_file, std::map<Mesh::Face_index, Vector_3>& face_normal)
{
  Mesh mesh;
  if (!CGAL::IO::read_polygon_mesh(off_file, mesh) || mesh.is_empty() || !CGAL::is_triangle_mesh(mesh))
    throw std::runtime_error("cannot read the triangle mesh " + off_file +
                             " (run scripts/setup.sh to unpack the models)");
  if (CGAL::is_closed(mesh) && !CGAL::Polygon_mesh_processing::is_outward_oriented(mesh))
    CGAL::Polygon_mesh_processing::reverse_face_orientations(mesh);
  for (Mesh::Face_index f : mesh.faces()) {
    const Mesh::Halfedge_index h = mesh.halfedge(f);
    const Point_3 &p = mesh.point(mesh.source(h)), &q = mesh.point(mesh.target(h)),
                  &r = mesh.point(mesh.target(mesh.next(h)));
    const Vector_3 c = CGAL::cross_product(q - p, r - p);
    const double twice_area = norm(c);
    face_normal[f] = twice_area > 0 ? c / twice_area : Vector_3(0, 0, 0);
  }
  return mesh;
}

// n points uniform over the area of `mesh` (a face chosen with probability
// proportional to its area, then a uniform point in it), with their face's normal.
inline void sample_uniformly(const Mesh& mesh, const std::map<Mesh::Face_index, Vector_3>& face_normal,
                             std::size_t n, unsigned seed, Shape& shape)
{
  std::vector<Mesh::Face_index> faces(mesh.faces().begin(), mesh.faces().end());
  std::vector<double> cumulative_area;
  double total = 0;
  for (Mesh::Face_index f : faces) {
    const Mesh::Halfedge_index h = mesh.halfedge(f);
    const Point_3 &p = mesh.point(mesh.source(h)), &q = mesh.point(mesh.target(h)),
                  &r = mesh.point(mesh.target(mesh.next(h)));
    total += 0.5 * norm(CGAL::cross_product(q - p, r - p));
    cumulative_area.push_back(total);
  }
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  shape.points.reserve(n);
  shape.normals.reserve(n);
  while (shape.points.size() < n) {
    const double pick = uniform(rng) * total;
    const double s1 = uniform(rng);
    const double s2 = uniform(rng);
    const std::size_t k = std::min<std::size_t>(
      faces.size() - 1,
      std::size_t(std::upper_bound(cumulative_area.begin(), cumulative_area.end(), pick) - cumulative_area.begin()));
    const Mesh::Face_index f = faces[k];
    if (face_normal.at(f) == Vector_3(0, 0, 0)) continue;
    const Mesh::Halfedge_index h = mesh.halfedge(f);
    const Point_3 &p = mesh.point(mesh.source(h)), &q = mesh.point(mesh.target(h)),
                  &r = mesh.point(mesh.target(mesh.next(h)));
    const double root = std::sqrt(s1);
    shape.points.push_back(p + root * (1 - s2) * (q - p) + root * s2 * (r - p));
    shape.normals.push_back(face_normal.at(f));
  }
}

// The mesh cut by the planes a . x = c0 + j h (a unit), as a scanner sweeps
// it: on each face, the segment where a plane crosses it, with points every
// `step` along it from a random start.  Returns the number of points.
inline std::size_t sample_scan_lines(const Mesh& mesh, const std::map<Mesh::Face_index, Vector_3>& face_normal,
                                     const Vector_3& a, double h, double step, unsigned seed, Shape* shape)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  std::size_t count = 0;
  for (Mesh::Face_index f : mesh.faces()) {
    if (face_normal.at(f) == Vector_3(0, 0, 0)) continue;
    const Mesh::Halfedge_index e = mesh.halfedge(f);
    const Point_3 v[3] = {mesh.point(mesh.source(e)), mesh.point(mesh.target(e)),
                          mesh.point(mesh.target(mesh.next(e)))};
    double height[3], low = HUGE_VAL, high = -HUGE_VAL;
    for (int i = 0; i < 3; ++i) {
      height[i] = (v[i] - CGAL::ORIGIN) * a;
      low = std::min(low, height[i]);
      high = std::max(high, height[i]);
    }
    for (double c = std::ceil(low / h) * h; c < high; c += h) {
      Point_3 ends[2];
      int found = 0;
      for (int i = 0; i < 3 && found < 2; ++i) {
        const int j = (i + 1) % 3;
        if ((height[i] - c) * (height[j] - c) > 0 || height[i] == height[j]) continue;
        const double t = (c - height[i]) / (height[j] - height[i]);
        ends[found++] = v[i] + t * (v[j] - v[i]);
      }
      if (found < 2) continue;
      const Vector_3 along = ends[1] - ends[0];
      const double length = norm(along);
      for (double s = uniform(rng) * step; s < length; s += step, ++count)
        if (shape) {
          shape->points.push_back(ends[0] + (s / length) * along);
          shape->normals.push_back(face_normal.at(f));
        }
    }
  }
  return count;
}

} // namespace internal

/// How the triangle mesh of `fandisk()` is sampled.
enum class Mesh_sampling
{
  UNIFORM,   ///< uniformly over the area
  SCAN_LINES ///< along parallel lines three times farther apart than the points along them
};

inline Shape fandisk(const std::string& off_file, std::size_t n = 60000, unsigned seed = 4,
                     Mesh_sampling sampling = Mesh_sampling::UNIFORM, double crease_degrees = 30,
                     double ignored_degrees = 10)
{
  typedef internal::Mesh Mesh;
  typedef Mesh::Vertex_index Vertex;
  typedef Mesh::Halfedge_index Halfedge;

  std::map<Mesh::Face_index, Vector_3> face_normal;
  const Mesh mesh = internal::read_oriented_mesh(off_file, face_normal);
  Shape shape;
  shape.name = sampling == Mesh_sampling::UNIFORM ? "fandisk" : "scanned_fandisk";
  std::ostringstream d;
  if (sampling == Mesh_sampling::UNIFORM) {
    internal::sample_uniformly(mesh, face_normal, n, seed, shape);
  } else {
    // Lines 3 steps apart, oblique to every crease of the model; the step
    // is chosen for about n points.
    const Vector_3 a = internal::unit(Vector_3(1.0, 0.37, 0.21));
    double area = 0;
    for (Mesh::Face_index f : mesh.faces()) {
      const Halfedge h = mesh.halfedge(f);
      area += 0.5 * internal::norm(CGAL::cross_product(mesh.point(mesh.target(h)) - mesh.point(mesh.source(h)),
                                                      mesh.point(mesh.target(mesh.next(h))) - mesh.point(mesh.source(h))));
    }
    double step = std::sqrt(area / (3.0 * double(n)));
    for (int round = 0; round < 3; ++round) {
      const std::size_t count = internal::sample_scan_lines(mesh, face_normal, a, 3 * step, step, seed, nullptr);
      step *= std::sqrt(double(count) / double(n));
    }
    internal::sample_scan_lines(mesh, face_normal, a, 3 * step, step, seed, &shape);
    d << "scan lines 3 x " << step << " apart, ";
  }

  // Crease edges and their types, keyed by a halfedge of each.
  const double cos_bound = std::cos(crease_degrees * pi / 180);
  const double cos_ignored = std::cos(ignored_degrees * pi / 180);
  std::map<Mesh::Edge_index, Feature_type> crease;
  for (Mesh::Edge_index e : mesh.edges()) {
    const Halfedge h = mesh.halfedge(e);
    if (mesh.is_border(e)) continue;
    const Vector_3 &n1 = face_normal[mesh.face(h)], &n2 = face_normal[mesh.face(mesh.opposite(h))];
    if (!(n1 * n2 < cos_bound)) {
      if (n1 * n2 < cos_ignored)
        shape.ignored.push_back(internal::densify({mesh.point(mesh.source(h)), mesh.point(mesh.target(h))}, 1e-3));
      continue;
    }
    const Point_3& opposite_vertex = mesh.point(mesh.target(mesh.next(mesh.opposite(h))));
    const bool convex = (opposite_vertex - mesh.point(mesh.source(h))) * n1 < 0;
    crease[e] = convex ? Feature_type::RIDGE : Feature_type::VALLEY;
  }
  std::map<Vertex, std::vector<Halfedge>> outgoing; // crease halfedges leaving each vertex
  for (const auto& c : crease) {
    const Halfedge h = mesh.halfedge(c.first);
    outgoing[mesh.source(h)].push_back(h);
    outgoing[mesh.target(h)].push_back(mesh.opposite(h));
  }
  auto is_break = [&](Vertex v) {
    const std::vector<Halfedge>& out = outgoing[v];
    return out.size() != 2 || crease[mesh.edge(out[0])] != crease[mesh.edge(out[1])];
  };
  for (const auto& vo : outgoing)
    if (vo.second.size() >= 3) shape.truth.junctions.push_back(mesh.point(vo.first));
  d << "fandisk.off (" << mesh.number_of_faces() << " triangles), " << (sampling == Mesh_sampling::UNIFORM ? "uniform on the area" : "scanned") << "; creases: dihedral > "
    << crease_degrees << " deg (" << crease.size() << " edges); " << shape.ignored.size() << " edges of "
    << ignored_degrees << "-" << crease_degrees << " deg ignored";
  shape.description = d.str();

  const double step = 1e-3 * bounding_box_diagonal(std::vector<Point_3>(mesh.points().begin(), mesh.points().end()));
  std::map<Mesh::Edge_index, bool> visited;
  auto walk = [&](Halfedge first) {
    // Follows crease edges from source(first) until a break vertex, or back to the start.
    Polyline chain{mesh.point(mesh.source(first))};
    const Feature_type type = crease[mesh.edge(first)];
    Halfedge h = first;
    for (;;) {
      visited[mesh.edge(h)] = true;
      const Vertex v = mesh.target(h);
      chain.push_back(mesh.point(v));
      if (v == mesh.source(first) || is_break(v)) break;
      const std::vector<Halfedge>& out = outgoing[v];
      const Halfedge next = mesh.edge(out[0]) == mesh.edge(h) ? out[1] : out[0];
      if (visited[mesh.edge(next)]) break;
      h = next;
    }
    shape.truth.curves.push_back(internal::densify(chain, step));
    shape.truth.types.push_back(type);
  };
  for (const auto& vo : outgoing)
    if (is_break(vo.first))
      for (Halfedge h : vo.second)
        if (!visited[mesh.edge(h)]) walk(h);
  for (const auto& c : crease) // what remains are closed chains
    if (!visited[c.first]) walk(mesh.halfedge(c.first));
  return shape;
}

// ---------------------------------------------------------------------------
// 5. A capped cylinder of graded density.

/*!
  The closed cylinder of radius 1 over z in [-1, 1] with its two flat caps,
  sampled with a density that grows by `density_ratio` (10) from bottom to
  top: exponentially along the side, density_ratio^((z + 1) / 2), and
  constant on each cap at the value of its rim (1 at the bottom, 10 at the
  top), so the spacing is about sqrt(10) = 3.2 times larger at the bottom
  rim than at the top one.  Ground truth: the two rims, closed circular
  ridges (90 degrees).  No junctions.

  What it breaks: every length of the detector is a multiple of one global
  omega, while the local spacing here varies 3.2 times; the curves are also
  curved and closed, with no end to start or stop at.
*/
inline Shape graded_cylinder(std::size_t n = 60000, unsigned seed = 5, double density_ratio = 10)
{
  Shape shape;
  shape.name = "graded_cylinder";
  std::ostringstream d;
  d << "capped cylinder r = 1, z in [-1,1], density x" << density_ratio
    << " from bottom to top; 2 closed circular creases";
  shape.description = d.str();

  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  const double side_area = 4 * pi, cap_area = pi;
  shape.points.reserve(n);
  shape.normals.reserve(n);
  while (shape.points.size() < n) {
    const double part = uniform(rng) * (side_area + 2 * cap_area);
    const double u = uniform(rng);
    const double v = uniform(rng);
    const double keep = uniform(rng);
    Point_3 p;
    Vector_3 normal;
    double density;
    if (part < side_area) {
      const double angle = 2 * pi * u, z = 2 * v - 1;
      p = Point_3(std::cos(angle), std::sin(angle), z);
      normal = Vector_3(std::cos(angle), std::sin(angle), 0);
      density = std::pow(density_ratio, (z + 1) / 2);
    } else {
      const bool top = part >= side_area + cap_area;
      const double radius = std::sqrt(u), angle = 2 * pi * v;
      p = Point_3(radius * std::cos(angle), radius * std::sin(angle), top ? 1.0 : -1.0);
      normal = Vector_3(0, 0, top ? 1.0 : -1.0);
      density = top ? density_ratio : 1.0;
    }
    if (keep * density_ratio > density) continue;
    shape.points.push_back(p);
    shape.normals.push_back(normal);
  }
  for (double z : {-1.0, 1.0}) {
    Polyline circle;
    const std::size_t pieces = 6000;
    for (std::size_t k = 0; k < pieces; ++k) {
      const double angle = 2 * pi * double(k) / pieces;
      circle.emplace_back(std::cos(angle), std::sin(angle), z);
    }
    circle.push_back(circle.front());
    shape.truth.curves.push_back(circle);
    shape.truth.types.push_back(Feature_type::RIDGE);
  }
  return shape;
}

} // namespace feature_curves_evaluation

#endif // FEATURE_CURVES_EVALUATION_SHAPES_H
