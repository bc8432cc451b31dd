// SPDX-License-Identifier: GPL-3.0-or-later
// The neighbours of a point that lie on its own sheet of a thin wall, found
// without normals.
//
// Near a plate a few spacings thick, the nearest neighbours of a point on
// one face include points of the other face.  Seen along the normal of the
// point's own sheet, those form a second, tight layer of heights, separated
// from the point's layer by an empty gap, on a plane nearly parallel to the
// point's.  The other face of a crease does not: its heights rise steadily
// from the crease, with no gap wider than the layer itself, and its plane is
// inclined.  So the row is cut where the sorted heights leave a gap of at
// least `gap_factor` local spacings, and a side beyond the cut is left out
// only when the first layer there is thinner than the gap, across from the
// point's layer and parallel to it.
#ifndef CGAL_FEATURE_CURVES_INTERNAL_SHEET_SPLIT_H
#define CGAL_FEATURE_CURVES_INTERNAL_SHEET_SPLIT_H

#include <CGAL/Default_diagonalize_traits.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

namespace CGAL {
namespace Feature_curves {
namespace internal {

struct Sheet_split_rules
{
  // The plane of the point's own sheet is first fitted to its nearest
  // neighbours (fewer than reach a face two spacings away, even at the
  // border of a sheet), then again to its layer once that is found.  When
  // those points are far from a plane (one of them is on the other face, at
  // the corner of a sheet) and no split is found, the plane of the three
  // nearest is tried, with a wider gap: planes of so few points also find
  // gaps in the curved faces of a CAD mesh, whose vertices lie in rows.
  static constexpr std::size_t plane_points = 5;
  static constexpr std::size_t fallback_plane_points = 4;
  static constexpr double flat = 0.05;
  static constexpr double fallback_gap_factor = 1.4;
  // A gap between two layers, in local spacings (the mean distance to the
  // six nearest neighbours).
  static constexpr double gap_factor = 0.75;
  // Points beyond a gap form a sheet only if at least this many lie there.
  static constexpr std::size_t sheet_points = 3;
  // ... and only if they lie on a plane within about 30 degrees of the
  // point's own: the two sides of a wall are nearly parallel, the faces of a
  // crease are not (the vertices of a CAD mesh near a crease can leave a gap
  // in the heights too).
  static constexpr double parallel_cosine = 0.866;
};

// The unit normal of the plane fitted to points[row[0..m)] by principal
// component analysis, relative to the first point; false if they do not span a plane.
// `flatness` receives the ratio of the smallest eigenvalue to the middle one
// (0 for points on a plane).
template <class Point_3>
bool plane_normal(const std::vector<Point_3>& points, const std::uint32_t* row, std::size_t m,
                  std::array<double, 3>& normal, double* flatness = nullptr)
{
  const Point_3& o = points[row[0]];
  double mean[3] = {0, 0, 0}, second[6] = {0, 0, 0, 0, 0, 0};
  for (std::size_t j = 0; j < m; ++j) {
    const Point_3& p = points[row[j]];
    const double c[3] = {CGAL::to_double(p.x() - o.x()), CGAL::to_double(p.y() - o.y()),
                         CGAL::to_double(p.z() - o.z())};
    for (int a = 0, s = 0; a < 3; ++a) {
      mean[a] += c[a] / double(m);
      for (int b = a; b < 3; ++b) second[s++] += c[a] * c[b] / double(m);
    }
  }
  std::array<double, 6> covariance;
  for (int a = 0, s = 0; a < 3; ++a)
    for (int b = a; b < 3; ++b, ++s) covariance[s] = second[s] - mean[a] * mean[b];
  std::array<double, 3> values;
  std::array<double, 9> vectors;
  CGAL::Default_diagonalize_traits<double, 3>::diagonalize_selfadjoint_covariance_matrix(covariance, values, vectors);
  if (!(values[1] > 1e-6 * values[2])) return false;
  normal = {vectors[0], vectors[1], vectors[2]}; // smallest eigenvalue first
  if (flatness) *flatness = std::max(0.0, values[0]) / values[1];
  return true;
}

// The heights of the points of `row` over the plane through its first point
// of unit normal `n`, sorted, with their positions in the row.
template <class Point_3>
void sorted_heights(const std::vector<Point_3>& points, const std::uint32_t* row, std::size_t k,
                    const std::array<double, 3>& n, std::vector<std::pair<double, std::uint32_t>>& height)
{
  const Point_3& o = points[row[0]];
  height.clear();
  for (std::size_t j = 0; j < k; ++j) {
    const Point_3& p = points[row[j]];
    height.emplace_back(CGAL::to_double((p.x() - o.x()) * n[0] + (p.y() - o.y()) * n[1] + (p.z() - o.z()) * n[2]),
                        std::uint32_t(j));
  }
  std::sort(height.begin(), height.end());
}

// The layers of the sorted heights around the point (position 0 of the
// row): its own [first, last] (no gap inside it), and the first layer beyond
// each side when it may be another sheet (enough points, thinner than the
// gap before it), empty otherwise.
struct Layers
{
  std::size_t first = 0, last = 0;
  std::size_t below_begin = 0, below_end = 0; // [begin, end) in `height`
  std::size_t above_begin = 0, above_end = 0;
};

inline Layers find_layers(const std::vector<std::pair<double, std::uint32_t>>& height, double gap)
{
  typedef Sheet_split_rules R;
  const std::size_t k = height.size();
  Layers l;
  l.first = l.last = std::size_t(
    std::find_if(height.begin(), height.end(), [](const std::pair<double, std::uint32_t>& h) { return h.second == 0; }) -
    height.begin());
  while (l.first > 0 && height[l.first].first - height[l.first - 1].first < gap) --l.first;
  while (l.last + 1 < k && height[l.last + 1].first - height[l.last].first < gap) ++l.last;
  if (l.first > 0) { // below: from l.first - 1 down
    std::size_t end = l.first - 1;
    while (end > 0 && height[end].first - height[end - 1].first < gap) --end;
    const double cut = height[l.first].first - height[l.first - 1].first;
    if (l.first - end >= R::sheet_points && height[l.first - 1].first - height[end].first < cut)
      l.below_begin = end, l.below_end = l.first;
  }
  if (l.last + 1 < k) { // above: from l.last + 1 up
    std::size_t end = l.last + 1;
    while (end + 1 < k && height[end + 1].first - height[end].first < gap) ++end;
    const double cut = height[l.last + 1].first - height[l.last].first;
    if (end - l.last >= R::sheet_points && height[end].first - height[l.last + 1].first < cut)
      l.above_begin = l.last + 1, l.above_end = end + 1;
  }
  return l;
}

// The points of `row` (k points, the point itself first) on the point's own
// sheet, in row order, into `kept`; returns false (and leaves `kept` alone)
// when the whole row is one sheet.
template <class Point_3>
class Sheet_splitter
{
public:
  Sheet_splitter(const std::vector<Point_3>& points, const std::uint32_t* row, std::size_t k)
    : m_points(points), m_row(row), m_k(k)
  {}

  bool split(std::vector<std::uint32_t>& kept)
  {
    typedef Sheet_split_rules R;
    if (m_k < R::plane_points + R::sheet_points) return false;
    const Point_3& o = m_points[m_row[0]];
    double spacing = 0;
    for (std::size_t j = 1; j <= 6; ++j) spacing += std::sqrt(CGAL::to_double((m_points[m_row[j]] - o).squared_length()));
    m_gap = R::gap_factor * spacing / 6;
    double flatness = 0;
    if (!plane_normal(m_points, m_row, R::plane_points, m_normal, &flatness)) return false;
    if (!cut(kept)) {
      if (!(flatness > R::flat) || !plane_normal(m_points, m_row, R::fallback_plane_points, m_normal)) return false;
      m_gap *= R::fallback_gap_factor;
      if (!cut(kept)) return false;
    }
    // Again over the plane of the point's own sheet.
    std::vector<std::uint32_t> first_cut = kept;
    if (plane_normal(m_points, first_cut.data(), std::min<std::size_t>(first_cut.size(), 2 * R::plane_points), m_normal) &&
        !cut(kept))
      return false;
    return true;
  }

private:
  // Splits along m_normal; false when nothing is left out.
  bool cut(std::vector<std::uint32_t>& kept)
  {
    thread_local std::vector<std::pair<double, std::uint32_t>> height;
    sorted_heights(m_points, m_row, m_k, m_normal, height);
    const Layers l = find_layers(height, m_gap);
    // Another sheet also lies across from the point's layer, not beside it
    // as the far face of a crease does: the two layers' centroids, seen
    // along the normal, are closer than the gap between them.
    const bool below = l.below_end > l.below_begin &&
                       facing(height, l.first, l.last + 1, l.below_begin, l.below_end,
                              height[l.first].first - height[l.first - 1].first) &&
                       parallel(height, l.below_begin, l.below_end);
    const bool above = l.above_end > l.above_begin &&
                       facing(height, l.first, l.last + 1, l.above_begin, l.above_end,
                              height[l.last + 1].first - height[l.last].first) &&
                       parallel(height, l.above_begin, l.above_end);
    if (!below && !above) return false;
    thread_local std::vector<std::uint32_t> positions;
    positions.clear();
    for (std::size_t h = below ? l.first : 0; h < (above ? l.last + 1 : m_k); ++h) positions.push_back(height[h].second);
    std::sort(positions.begin(), positions.end());
    kept.clear();
    for (std::uint32_t j : positions) kept.push_back(m_row[j]);
    return true;
  }

  bool facing(const std::vector<std::pair<double, std::uint32_t>>& height, std::size_t a0, std::size_t a1,
              std::size_t b0, std::size_t b1, double gap_between) const
  {
    const std::array<double, 3> ca = centroid(height, a0, a1), cb = centroid(height, b0, b1);
    double d[3], along = 0;
    for (int c = 0; c < 3; ++c) {
      d[c] = cb[c] - ca[c];
      along += d[c] * m_normal[c];
    }
    double lateral2 = 0;
    for (int c = 0; c < 3; ++c) lateral2 += (d[c] - along * m_normal[c]) * (d[c] - along * m_normal[c]);
    return lateral2 < gap_between * gap_between;
  }

  // Whether the layer height[begin, end) lies on a plane nearly parallel to
  // the point's own (three points in a row span no plane: they count as
  // parallel, the other tests having found them across from the point).
  bool parallel(const std::vector<std::pair<double, std::uint32_t>>& height, std::size_t begin, std::size_t end) const
  {
    thread_local std::vector<std::uint32_t> layer;
    layer.clear();
    for (std::size_t h = begin; h < end; ++h) layer.push_back(m_row[height[h].second]);
    std::array<double, 3> n;
    if (!plane_normal(m_points, layer.data(), layer.size(), n)) return true;
    return std::abs(n[0] * m_normal[0] + n[1] * m_normal[1] + n[2] * m_normal[2]) >= Sheet_split_rules::parallel_cosine;
  }

  std::array<double, 3> centroid(const std::vector<std::pair<double, std::uint32_t>>& height, std::size_t begin,
                                 std::size_t end) const
  {
    std::array<double, 3> c = {0, 0, 0};
    for (std::size_t h = begin; h < end; ++h) {
      const Point_3& p = m_points[m_row[height[h].second]];
      c[0] += CGAL::to_double(p.x()) / double(end - begin);
      c[1] += CGAL::to_double(p.y()) / double(end - begin);
      c[2] += CGAL::to_double(p.z()) / double(end - begin);
    }
    return c;
  }

  const std::vector<Point_3>& m_points;
  const std::uint32_t* m_row;
  std::size_t m_k;
  double m_gap = 0;
  std::array<double, 3> m_normal = {0, 0, 1};
};

template <class Point_3>
bool split_sheets(const std::vector<Point_3>& points, const std::uint32_t* row, std::size_t k,
                  std::vector<std::uint32_t>& kept)
{
  return Sheet_splitter<Point_3>(points, row, k).split(kept);
}

} // namespace internal
} // namespace Feature_curves
} // namespace CGAL

#endif // CGAL_FEATURE_CURVES_INTERNAL_SHEET_SPLIT_H
