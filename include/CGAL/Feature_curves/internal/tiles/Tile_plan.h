// SPDX-License-Identifier: GPL-3.0-or-later
// The tile plan of a tiled run: the bounding box of the cloud cut into boxes
// of about a target number of points (a k-d tree of cuts at the median of a
// sample), or along given planes.  Each point belongs to exactly one tile:
// a point on a cut goes to the upper side.
#ifndef CGAL_FEATURE_CURVES_INTERNAL_TILES_TILE_PLAN_H
#define CGAL_FEATURE_CURVES_INTERNAL_TILES_TILE_PLAN_H

#include <CGAL/Feature_curves/Invalid_input_error.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL {
namespace Feature_curves {
namespace internal {
namespace tiles {

typedef std::array<double, 3> Coordinates;

// A closed axis-aligned box.
struct Box
{
  Coordinates lo = {HUGE_VAL, HUGE_VAL, HUGE_VAL}, hi = {-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};

  bool empty() const { return !(lo[0] <= hi[0]); }
  void add(const double* p)
  {
    for (int a = 0; a < 3; ++a) lo[a] = std::min(lo[a], p[a]), hi[a] = std::max(hi[a], p[a]);
  }
  void add(const Box& b)
  {
    if (b.empty()) return;
    add(b.lo.data());
    add(b.hi.data());
  }
  bool contains(const double* p) const
  {
    for (int a = 0; a < 3; ++a)
      if (!(p[a] >= lo[a] && p[a] <= hi[a])) return false;
    return true;
  }
  bool intersects(const Box& b) const
  {
    for (int a = 0; a < 3; ++a)
      if (b.hi[a] < lo[a] || b.lo[a] > hi[a]) return false;
    return true;
  }
  Box expanded(double h) const
  {
    Box b = *this;
    for (int a = 0; a < 3; ++a) b.lo[a] -= h, b.hi[a] += h;
    return b;
  }
  // The distance from p, inside, to the nearest face of this box that lies
  // inside `bounds` (beyond the others there are no points): every point
  // closer to p than that lies in the box.
  double clearance(const double* p, const Box& bounds) const
  {
    double d = HUGE_VAL;
    for (int a = 0; a < 3; ++a) {
      if (lo[a] > bounds.lo[a]) d = std::min(d, p[a] - lo[a]);
      if (hi[a] < bounds.hi[a]) d = std::min(d, hi[a] - p[a]);
    }
    return d;
  }
  double diagonal() const
  {
    double s = 0;
    for (int a = 0; a < 3; ++a) s += (hi[a] - lo[a]) * (hi[a] - lo[a]);
    return std::sqrt(s);
  }
};

class Tile_plan
{
public:
  Box bounds;                       // of every input point
  std::uint64_t input_points = 0;   // records binned
  bool has_normals = false;
  std::vector<Box> tiles;           // the box each tile owns
  std::vector<std::uint64_t> counts; // records of each tile

  struct Node
  {
    int axis = -1;   // -1: a leaf
    double cut = 0;  // points with p[axis] < cut go left
    int left = -1, right = -1, tile = -1;
  };
  std::vector<Node> nodes; // nodes[0] is the root

  std::size_t size() const { return tiles.size(); }

  int tile_of(const double* p) const
  {
    int n = 0;
    while (nodes[std::size_t(n)].axis >= 0) {
      const Node& node = nodes[std::size_t(n)];
      n = p[node.axis] < node.cut ? node.left : node.right;
    }
    return nodes[std::size_t(n)].tile;
  }

  // The tiles whose box meets `box`.
  std::vector<int> tiles_meeting(const Box& box) const
  {
    std::vector<int> found;
    for (std::size_t t = 0; t < tiles.size(); ++t)
      if (tiles[t].intersects(box)) found.push_back(int(t));
    return found;
  }

  // Cut at the median of `sample` (points in `bounds`, standing for `total`
  // points) until a tile holds about `target` points at most.
  static Tile_plan from_sample(const Box& bounds, std::vector<Coordinates> sample, std::uint64_t total,
                               std::uint64_t target)
  {
    Tile_plan plan;
    plan.bounds = bounds;
    const double weight = sample.empty() ? 0.0 : double(total) / double(sample.size());
    plan.split(bounds, sample, 0, sample.size(), weight, double(std::max<std::uint64_t>(target, 1)));
    return plan;
  }

  // Cut along the planes `cuts[a]` (positions on axis a): the grid of boxes
  // between them.
  static Tile_plan from_cuts(const Box& bounds, std::array<std::vector<double>, 3> cuts)
  {
    Tile_plan plan;
    plan.bounds = bounds;
    for (auto& c : cuts) {
      std::sort(c.begin(), c.end());
      c.erase(std::unique(c.begin(), c.end()), c.end());
    }
    plan.grid(bounds, cuts, 0);
    return plan;
  }

  void save(const std::string& path) const
  {
    std::ostringstream s;
    s.precision(17);
    s << "feature_curves_tiles 1\n";
    s << "input_points " << input_points << "\nhas_normals " << has_normals << "\n";
    s << "bounds " << bounds.lo[0] << ' ' << bounds.lo[1] << ' ' << bounds.lo[2] << ' ' << bounds.hi[0] << ' '
      << bounds.hi[1] << ' ' << bounds.hi[2] << "\n";
    s << "tiles " << tiles.size() << "\n";
    for (std::size_t t = 0; t < tiles.size(); ++t) {
      const Box& b = tiles[t];
      s << b.lo[0] << ' ' << b.lo[1] << ' ' << b.lo[2] << ' ' << b.hi[0] << ' ' << b.hi[1] << ' ' << b.hi[2] << ' '
        << (t < counts.size() ? counts[t] : 0) << "\n";
    }
    s << "nodes " << nodes.size() << "\n";
    for (const Node& n : nodes) s << n.axis << ' ' << n.cut << ' ' << n.left << ' ' << n.right << ' ' << n.tile << "\n";
    std::ofstream out(path, std::ios::trunc);
    out << s.str();
    if (!out) throw Invalid_input_error("cannot write the tile plan '" + path + "'");
  }

  static Tile_plan load(const std::string& path)
  {
    std::ifstream in(path);
    std::string word;
    int version = 0;
    if (!(in >> word >> version) || word != "feature_curves_tiles" || version != 1)
      throw Invalid_input_error("'" + path + "' is no tile plan");
    Tile_plan plan;
    std::size_t n = 0;
    in >> word >> plan.input_points >> word >> plan.has_normals >> word;
    for (int a = 0; a < 3; ++a) in >> plan.bounds.lo[a];
    for (int a = 0; a < 3; ++a) in >> plan.bounds.hi[a];
    in >> word >> n;
    plan.tiles.resize(n);
    plan.counts.resize(n);
    for (std::size_t t = 0; t < n; ++t) {
      for (int a = 0; a < 3; ++a) in >> plan.tiles[t].lo[a];
      for (int a = 0; a < 3; ++a) in >> plan.tiles[t].hi[a];
      in >> plan.counts[t];
    }
    in >> word >> n;
    plan.nodes.resize(n);
    for (Node& node : plan.nodes) in >> node.axis >> node.cut >> node.left >> node.right >> node.tile;
    if (!in) throw Invalid_input_error("the tile plan '" + path + "' is truncated");
    return plan;
  }

private:
  int leaf(const Box& box)
  {
    Node node;
    node.tile = int(tiles.size());
    tiles.push_back(box);
    nodes.push_back(node);
    return int(nodes.size() - 1);
  }

  int inner(int axis, double cut)
  {
    Node node;
    node.axis = axis;
    node.cut = cut;
    nodes.push_back(node);
    return int(nodes.size() - 1);
  }

  int split(const Box& box, std::vector<Coordinates>& sample, std::size_t begin, std::size_t end, double weight,
            double target)
  {
    if (double(end - begin) * weight <= target || end - begin < 2) return leaf(box);
    int axis = 0;
    for (int a = 1; a < 3; ++a)
      if (box.hi[a] - box.lo[a] > box.hi[axis] - box.lo[axis]) axis = a;
    const std::size_t middle = begin + (end - begin) / 2;
    auto less = [axis](const Coordinates& a, const Coordinates& b) { return a[std::size_t(axis)] < b[std::size_t(axis)]; };
    std::nth_element(sample.begin() + std::ptrdiff_t(begin), sample.begin() + std::ptrdiff_t(middle),
                     sample.begin() + std::ptrdiff_t(end), less);
    double cut = sample[middle][std::size_t(axis)];
    // A cut on the box's face (many equal coordinates) would leave one side
    // empty: cut through the middle instead.
    if (!(cut > box.lo[std::size_t(axis)] && cut < box.hi[std::size_t(axis)]))
      cut = 0.5 * (box.lo[std::size_t(axis)] + box.hi[std::size_t(axis)]);
    if (!(cut > box.lo[std::size_t(axis)] && cut < box.hi[std::size_t(axis)])) return leaf(box);
    const auto mid = std::partition(sample.begin() + std::ptrdiff_t(begin), sample.begin() + std::ptrdiff_t(end),
                                    [&](const Coordinates& p) { return p[std::size_t(axis)] < cut; });
    const std::size_t m = std::size_t(mid - sample.begin());
    const int n = inner(axis, cut);
    Box low = box, high = box;
    low.hi[std::size_t(axis)] = cut;
    high.lo[std::size_t(axis)] = cut;
    const int l = split(low, sample, begin, m, weight, target);
    const int r = split(high, sample, m, end, weight, target);
    nodes[std::size_t(n)].left = l;
    nodes[std::size_t(n)].right = r;
    return n;
  }

  int grid(const Box& box, const std::array<std::vector<double>, 3>& cuts, int axis)
  {
    if (axis == 3) return leaf(box);
    std::vector<double> inside;
    for (double c : cuts[std::size_t(axis)])
      if (c > box.lo[std::size_t(axis)] && c < box.hi[std::size_t(axis)]) inside.push_back(c);
    return cut_along(box, cuts, axis, inside, 0, inside.size());
  }

  // The slabs of `box` between cuts[begin, end) along `axis`, as a balanced tree.
  int cut_along(const Box& box, const std::array<std::vector<double>, 3>& cuts, int axis,
                const std::vector<double>& inside, std::size_t begin, std::size_t end)
  {
    if (begin == end) return grid(box, cuts, axis + 1);
    const std::size_t middle = begin + (end - begin) / 2;
    const double cut = inside[middle];
    const int n = inner(axis, cut);
    Box low = box, high = box;
    low.hi[std::size_t(axis)] = cut;
    high.lo[std::size_t(axis)] = cut;
    const int l = cut_along(low, cuts, axis, inside, begin, middle);
    const int r = cut_along(high, cuts, axis, inside, middle + 1, end);
    nodes[std::size_t(n)].left = l;
    nodes[std::size_t(n)].right = r;
    return n;
  }
};

} // namespace tiles
} // namespace internal
} // namespace Feature_curves
} // namespace CGAL

#endif // CGAL_FEATURE_CURVES_INTERNAL_TILES_TILE_PLAN_H
