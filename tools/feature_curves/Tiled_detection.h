// The tiled, out-of-core run of the `feature_curves` tool (`--tiles`):
// tiled_detect_feature_curves() with the options of the command line, or
// one step of it (`--tile-step`) on the files of `--tile-dir`, as the
// distributed driver (tools/feature_curves_dask/) runs them on its workers.
#ifndef FEATURE_CURVES_TOOL_TILED_DETECTION_H
#define FEATURE_CURVES_TOOL_TILED_DETECTION_H

#include "Detection.h"
#include "Options.h"
#include "Types.h"

#include <CGAL/Feature_curves/tiled_detect_feature_curves.h>

#include <functional>
#include <iostream>
#include <string>

namespace feature_curves_tool {

/// The folder of the tile files: --tile-dir, else the first output's name
/// with `.tiles`.
inline std::string tile_directory(const Options& o)
{
  if (!o.tiles.directory.empty()) return o.tiles.directory;
  const auto files = o.output_files();
  return (files.empty() ? std::string("feature_curves") : files.front().second) + ".tiles";
}

/// What the report and the summary say of INPUT in a tiled run, which reads
/// it tile by tile: no point, but a normal map when the file has normals
/// (the tiled run's statistics give the counts).
/// \throws fc::IO::Read_error if INPUT is not a streamed format or its header is bad.
inline Point_set tiled_input(const Options& o)
{
  Point_set none;
  // The last step of a distributed run reads only tile files.
  if (!o.input.empty() && fc::IO::Point_stream(o.input).has_normals()) none.add_normal_map();
  return none;
}

inline fc::Tiling_options tiling_options(const Options& o)
{
  fc::Tiling_options t;
  t.tile_directory = tile_directory(o);
  t.tile_points = o.tiles.tile_points;
  t.keep_tile_files = o.tiles.keep;
  return t;
}

template <class ConcurrencyTag, class Policy>
void detect_tiled(const Options& o, const Policy& policy, const std::function<bool(double)>& callback, Detection& d)
{
  d.network = fc::tiled_detect_feature_curves<ConcurrencyTag>(o.input, tiling_options(o),
                                                              named_parameters(o.parameters, policy, callback));
  if (d.network.statistics.interrupted) return;
  d.used = used_parameters(o.parameters, d.network.statistics.parameters);
}

/// The whole tiled run.
template <class ConcurrencyTag>
void detect_tiled(const Options& o, const std::function<bool(double)>& callback, Detection& d)
{
  if (o.parameters.heuristic.value_or(Heuristic::ELLIPSOID) == Heuristic::INCREMENTAL)
    detect_tiled<ConcurrencyTag>(o, fc::Growing_sphere_neighborhood(), callback, d);
  else
    detect_tiled<ConcurrencyTag>(o, fc::Oriented_ellipsoid_neighborhood(), callback, d);
}

template <class ConcurrencyTag, class Policy>
bool run_step(const Options& o, const Policy& policy, Detection& d, std::ostream& out)
{
  const std::string& step = o.tiles.step;
  const auto np = named_parameters(o.parameters, policy, std::function<bool(double)>());
  if (step == "plan") {
    const fc::Tiled_detection run = fc::Tiled_detection::plan(o.input, tiling_options(o), np);
    out << "tiles " << run.size() << "\n";
    return false;
  }
  const fc::Tiled_detection run(o.tiles.directory);
  const std::size_t t = std::size_t(o.tiles.tile);
  if (o.tiles.tile >= 0 && t >= run.size())
    throw Usage_error("option --tile: tile " + std::to_string(t) + " of " + std::to_string(run.size()));
  if (step == "sort") run.sort(t);
  else if (step == "scale") run.scale<ConcurrencyTag>(t);
  else if (step == "resolve") run.resolve(np);
  else if (step == "fit") run.fit<ConcurrencyTag>(t);
  else if (step == "orient") {
    const auto s = run.orient();
    out << "pieces " << s[0] << " flipped " << s[1] << " votes " << s[2] << " against " << s[3] << "\n";
  } else if (step == "filter") run.filter<ConcurrencyTag>(t, policy);
  else if (step == "grow") run.grow<ConcurrencyTag>();
  else if (step == "crest") run.crest<ConcurrencyTag>(t);
  else if (step == "chain") {
    d.network = run.chain<ConcurrencyTag>();
    d.used = used_parameters(o.parameters, d.network.statistics.parameters);
    return true;
  }
  return false;
}

/// One step of a tiled run (`--tile-step`); returns whether it produced the
/// curves (the last step), which the tool then writes.
template <class ConcurrencyTag>
bool run_tile_step(const Options& o, Detection& d, std::ostream& out)
{
  if (o.parameters.heuristic.value_or(Heuristic::ELLIPSOID) == Heuristic::INCREMENTAL)
    return run_step<ConcurrencyTag>(o, fc::Growing_sphere_neighborhood(), d, out);
  return run_step<ConcurrencyTag>(o, fc::Oriented_ellipsoid_neighborhood(), d, out);
}

} // namespace feature_curves_tool

#endif // FEATURE_CURVES_TOOL_TILED_DETECTION_H
