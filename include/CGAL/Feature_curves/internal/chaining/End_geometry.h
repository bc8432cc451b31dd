// SPDX-License-Identifier: GPL-3.0-or-later
// The geometry of curve ends: where an end is and where it points, what lies
// in its cone, which ends face each other or have rays that meet, and the
// point nearest to the rays of several ends.
#ifndef CGAL_FEATURE_CURVES_INTERNAL_CHAINING_END_GEOMETRY_H
#define CGAL_FEATURE_CURVES_INTERNAL_CHAINING_END_GEOMETRY_H

#include <CGAL/Kernel/global_functions.h>
#include <CGAL/Origin.h>
#include <CGAL/Feature_curves/internal/chaining/Chaining_rules.h>
#include <CGAL/Feature_curves/internal/chaining/Polylines.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Feature_curves {
namespace internal {
namespace chaining {

// An end of curve `curve`, its back end if `at_back`: its tip `point` and its
// outward unit `tangent` (zero when the curve has no length).
template <class GeomTraits>
struct End
{
  typedef typename GeomTraits::Point_3 Point_3;
  typedef typename GeomTraits::Vector_3 Vector_3;

  std::size_t curve;
  bool at_back;
  Point_3 point;
  Vector_3 tangent;
};

// The point nearest, in the least-squares sense, to the lines through the
// tips of `ends` along their tangents, into `point`.  Returns false, leaving
// `point` alone, when the lines are all nearly parallel (the system is
// singular by Chaining_rules::singular_determinant).
template <class GeomTraits>
bool nearest_point_to_lines(const std::vector<End<GeomTraits>>& ends, typename GeomTraits::Point_3& point)
{
  std::array<double, 6> A = {0, 0, 0, 0, 0, 0}; // upper triangle, row by row
  double rhs[3] = {0, 0, 0};
  for (const End<GeomTraits>& e : ends) {
    const double t[3] = {CGAL::to_double(e.tangent.x()), CGAL::to_double(e.tangent.y()),
                         CGAL::to_double(e.tangent.z())};
    const double p[3] = {CGAL::to_double(e.point.x()), CGAL::to_double(e.point.y()), CGAL::to_double(e.point.z())};
    for (int i = 0, m = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        const double a = (i == j ? 1.0 : 0.0) - t[i] * t[j];
        if (j >= i) A[m++] += a;
        rhs[i] += a * p[j];
      }
  }
  const double a00 = A[0], a01 = A[1], a02 = A[2], a11 = A[3], a12 = A[4], a22 = A[5];
  const double c00 = a11 * a22 - a12 * a12, c01 = a02 * a12 - a01 * a22, c02 = a01 * a12 - a02 * a11;
  const double det = a00 * c00 + a01 * c01 + a02 * c02;
  const double trace = a00 + a11 + a22;
  if (!(det > Chaining_rules::singular_determinant * trace * trace * trace)) return false;
  const double c11 = a00 * a22 - a02 * a02, c12 = a01 * a02 - a00 * a12, c22 = a00 * a11 - a01 * a01;
  point = typename GeomTraits::Point_3((c00 * rhs[0] + c01 * rhs[1] + c02 * rhs[2]) / det,
                                       (c01 * rhs[0] + c11 * rhs[1] + c12 * rhs[2]) / det,
                                       (c02 * rhs[0] + c12 * rhs[1] + c22 * rhs[2]) / det);
  return true;
}

// The tests of the chainer on ends, for one maximum gap and one cone.
template <class GeomTraits>
class End_geometry
{
public:
  typedef typename GeomTraits::Point_3 Point_3;
  typedef typename GeomTraits::Vector_3 Vector_3;
  typedef std::vector<Point_3> Polyline;
  typedef chaining::End<GeomTraits> End;

  // `cone_cosine`: the cosine of the cone's half-angle around a tangent.
  End_geometry(double maximum_gap, double cone_cosine) : m_gap(maximum_gap), m_cone_cosine(cone_cosine) {}

  double maximum_gap() const { return m_gap; }

  // See Chaining_rules::lateral_tolerance_divisor.
  double tolerance() const { return m_gap / Chaining_rules::lateral_tolerance_divisor; }

  // The end of `p` (curve `curve`), its tangent along the chord to the first
  // vertex at least Chaining_rules::tangent_chord gaps from the tip.
  End make_end(const Polyline& p, std::size_t curve, bool at_back) const
  {
    const std::size_t n = p.size();
    auto vertex = [&](std::size_t from_end) { return at_back ? p[n - 1 - from_end] : p[from_end]; };
    const Point_3 tip = vertex(0);
    std::size_t j = 1;
    double reach = vector_length(vertex(1) - tip);
    while (j + 1 < n && reach < Chaining_rules::tangent_chord * m_gap) reach = vector_length(vertex(++j) - tip);
    const Vector_3 t = tip - vertex(j);
    const double l = vector_length(t);
    return End{curve, at_back, tip, l > 0 ? t / l : t};
  }

  // Both ends of every curve that is not closed, fronts before backs.
  std::vector<End> free_ends(const std::vector<Polyline>& polylines) const
  {
    std::vector<End> ends;
    for (std::size_t c = 0; c < polylines.size(); ++c)
      if (!is_closed_polyline(polylines[c])) {
        ends.push_back(make_end(polylines[c], c, false));
        ends.push_back(make_end(polylines[c], c, true));
      }
    return ends;
  }

  // Whether `target` lies in the cone of `e`: within the gap, not behind it
  // by more than the tolerance, and within the cone's angle or the
  // tolerance of the ray.
  bool in_cone(const End& e, const Point_3& target) const
  {
    const Vector_3 v = target - e.point;
    const double d = vector_length(v);
    if (d > m_gap) return false;
    const double along = CGAL::to_double(v * e.tangent);
    if (along < -tolerance()) return false;
    const double lateral = std::sqrt(std::max(0.0, d * d - along * along));
    return lateral <= tolerance() || along >= m_cone_cosine * d;
  }

  // The thesis' gap test: the tangents oppose, and each end sees the other's
  // tip inside its cone.
  bool facing(const End& a, const End& b) const
  {
    return CGAL::to_double(a.tangent * b.tangent) < 0 && in_cone(a, b.point) && in_cone(b, a.point);
  }

  // Rays that meet (a corner): not parallel, their points of closest
  // approach close to each other and ahead of both tips, and their midpoint
  // inside both cones.  An end already at the meeting point says nothing by
  // its direction: this test leaves it out.
  bool converging(const End& a, const End& b) const
  {
    const double c = CGAL::to_double(a.tangent * b.tangent);
    if (parallel(c)) return false;
    const Vector_3 w = a.point - b.point;
    const double d = CGAL::to_double(a.tangent * w), e = CGAL::to_double(b.tangent * w);
    const double s = (c * e - d) / (1 - c * c), r = (e - c * d) / (1 - c * c);
    const double ahead = Chaining_rules::ahead * m_gap;
    if (s < ahead || r < ahead) return false;
    const Point_3 on_a = a.point + s * a.tangent, on_b = b.point + r * b.tangent;
    const Point_3 meeting = CGAL::midpoint(on_a, on_b);
    return vector_length(on_a - on_b) <= Chaining_rules::meeting_tolerances * tolerance() &&
           in_cone(a, meeting) && in_cone(b, meeting);
  }

  // Where the ends of a cluster meet: the point nearest to their rays
  // (nearest_point_to_lines), or the centroid of their tips when the rays
  // are nearly parallel (two facing ends: the middle of the gap) or when
  // that point lies farther than the gap from a tip.
  Point_3 junction_point(const std::vector<End>& ends) const
  {
    Vector_3 centroid(0, 0, 0);
    for (const End& e : ends) centroid = centroid + (e.point - CGAL::ORIGIN);
    const Point_3 tips = CGAL::ORIGIN + centroid / double(ends.size());
    if (ends.size() == 2 && parallel(CGAL::to_double(ends[0].tangent * ends[1].tangent))) return tips;
    Point_3 junction = tips;
    if (!nearest_point_to_lines(ends, junction)) return tips;
    for (const End& e : ends)
      if (!(vector_length(junction - e.point) <= m_gap)) return tips;
    return junction;
  }

  // Whether unit tangents of cosine `cosine` are parallel or opposite.
  static bool parallel(double cosine) { return std::abs(cosine) > Chaining_rules::parallel_cosine; }

private:
  double m_gap;
  double m_cone_cosine;
};

} // namespace chaining
} // namespace internal
} // namespace Feature_curves
} // namespace CGAL

#endif // CGAL_FEATURE_CURVES_INTERNAL_CHAINING_END_GEOMETRY_H
