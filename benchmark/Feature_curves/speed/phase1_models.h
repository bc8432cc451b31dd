// The models of phase 1 side by side, one thread: the two neighbour searches
// (the tree built, then the k = 24 nearest of every point) and the two jet
// fitters (degree 2 on the same rows, found beforehand), on the clouds of the
// speed benchmark.  Registered by benchmark_speed.cpp as
// phase1_models/<cloud>/<search or fit>/<model>.
#ifndef FEATURE_CURVES_SPEED_PHASE1_MODELS_H
#define FEATURE_CURVES_SPEED_PHASE1_MODELS_H

#include <CGAL/Feature_curves/Monge_jet_fitter.h>
#include <CGAL/Feature_curves/Orthogonal_neighbor_search.h>
#include <CGAL/Feature_curves/Point_kd_tree_search.h>
#include <CGAL/Feature_curves/Quadric_jet_fitter.h>
#include <CGAL/tags.h>

#include <cstdint>
#include <iomanip>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

namespace feature_curves_speed {

const std::size_t phase1_models_k = 24;

// The rows of every point, k = 24, concatenated; with the tree's build.
template <class Search, class Point_3>
std::vector<std::uint32_t> search_rows(const std::vector<Point_3>& points)
{
  const auto tree = Search().template build<CGAL::Sequential_tag>(points);
  std::vector<std::uint32_t> rows, row;
  rows.reserve(points.size() * phase1_models_k);
  for (std::size_t i = 0; i < points.size(); ++i) {
    tree.nearest(i, phase1_models_k, row);
    rows.insert(rows.end(), row.begin(), row.end());
  }
  return rows;
}

// The number of valid degree-2 fits over `rows` (as search_rows makes them).
template <class Kernel, class Fitter>
std::size_t fit_rows(const std::vector<typename Kernel::Point_3>& points, const std::vector<std::uint32_t>& rows)
{
  typedef typename Kernel::Point_3 Point_3;
  const Fitter fitter;
  std::size_t valid = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const std::uint32_t* row = &rows[i * phase1_models_k];
    valid += fitter.template fit<Kernel>(phase1_models_k, [&](std::size_t j) -> const Point_3& { return points[row[j]]; },
                                         2, 2)
               .valid;
  }
  return valid;
}

// The table of the medians, `median(name, counter)` that of a counter
// ("wall_s", "cpu_s") over the runs of a registered benchmark (NaN when it
// did not run).  CPU seconds are what a loaded host inflates least.
template <class Median>
void write_phase1_models_table(std::ostream& os, const std::vector<std::string>& clouds, const Median& median)
{
  os << "\n## Phase 1 models side by side (one thread, k = 24; wall / CPU seconds, medians)\n\n"
     << "| cloud | search: Point_kd_tree_search | Orthogonal_neighbor_search | CPU ratio "
     << "| fit: Quadric_jet_fitter | Monge_jet_fitter | CPU ratio |\n|---|--:|--:|--:|--:|--:|--:|\n";
  const auto cell = [&](const std::string& name) {
    std::ostringstream c;
    c << std::fixed << std::setprecision(3) << median(name, "wall_s") << " / " << median(name, "cpu_s") << " s";
    return c.str();
  };
  const auto ratio = [&](const std::string& a, const std::string& b) {
    std::ostringstream c;
    c << std::fixed << std::setprecision(1) << median(b, "cpu_s") / median(a, "cpu_s");
    return c.str();
  };
  for (const std::string& c : clouds) {
    const std::string p = "phase1_models/" + c + "/";
    const std::string s0 = p + "search/point_kd_tree", s1 = p + "search/orthogonal";
    const std::string f0 = p + "fit/quadric", f1 = p + "fit/monge";
    if (!(median(s0, "wall_s") >= 0)) continue;
    os << "| " << c << " | " << cell(s0) << " | " << cell(s1) << " | " << ratio(s0, s1) << " | " << cell(f0) << " | "
       << cell(f1) << " | " << ratio(f0, f1) << " |\n";
  }
}

} // namespace feature_curves_speed

#endif // FEATURE_CURVES_SPEED_PHASE1_MODELS_H
