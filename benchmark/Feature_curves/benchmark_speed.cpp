// benchmark_speed: the speed of detect_feature_curves() (Google Benchmark), per
// phase, for both neighbourhood policies, sequential and parallel, with its
// peak memory, beside two peers run on the same clouds in the same run:
// CGAL's VCM edge detection and a plain loop of k-neighbour search +
// Monge_via_jet_fitting; and the models of phase 1 (the two neighbour
// searches, the two jet fitters) side by side on fandisk and armadillo_173k
// (speed/phase1_models.h).  See README.md beside this file.
//
//   benchmark_speed [--out DIR] [--models DIR] [--quick] [--no-peers] [benchmark flags...]
//   benchmark_speed --profile CLOUD [--pipeline-only] [--models DIR]
//                                          (one sequential run, for callgrind or massif)
//
// Clouds (fixed seeds):
//   bunny, armadillo, fandisk   the vertices of the example models;
//   armadillo_173k              armadillo.off resampled (area-weighted uniform,
//                               std::mt19937 seed 172974) to 172,974 points;
//   cube_10k ... cube_4M        the cube of evaluation/shapes.h, 10k to 4M points;
//   t_sphere_*                  the thesis' T-sphere, 50k points, 4 noise levels.
//
// Every benchmark is one call per iteration, one iteration per repetition;
// the wall time of the call is the benchmark's (manual) time, and counters
// hold the phases (Detection_statistics::phase_seconds), the process CPU time,
// the peak heap (counting operator new) and the growth of the resident set.
// After the run, --out receives speed_results.md (the tables, with medians over
// the repetitions), speed_results.csv and speed_scaling.svg.
#include "speed/memory.h" // replaces operator new: this translation unit only

#include "speed/clouds.h"
#include "speed/peers.h"
#include "speed/phase1_models.h"
#include "speed/plot.h"

#include <CGAL/Feature_curves/Growing_sphere_neighborhood.h>
#include <CGAL/Feature_curves/compute_principal_curvatures.h>
#include <CGAL/Feature_curves/detect_feature_curves.h>
#include <CGAL/Feature_curves/chain_feature_curves.h>
#include <CGAL/Feature_curves/filter_feature_candidates.h>
#include <CGAL/Feature_curves/grow_feature_curves.h>
#include <CGAL/Feature_curves/select_feature_candidates.h>
#include <CGAL/version.h>

#include <benchmark/benchmark.h>
#include <tbb/version.h>

#if __has_include(<valgrind/callgrind.h>)
#include <valgrind/callgrind.h>
#else
#define CALLGRIND_START_INSTRUMENTATION
#define CALLGRIND_STOP_INSTRUMENTATION
#define CALLGRIND_ZERO_STATS
#define CALLGRIND_DUMP_STATS_AT(x)
#endif

#include <sys/utsname.h>
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>
#include <thread>
#include <string>
#include <utility>
#include <vector>

#ifndef FEATURE_CURVES_MODELS_DIR
#define FEATURE_CURVES_MODELS_DIR "build/models"
#endif

namespace FC = CGAL::Feature_curves;
namespace FCP = CGAL::Feature_curves::parameters;
namespace fs = std::filesystem;
using namespace feature_curves_speed;

namespace {

typedef FC::Feature_curve_network<Kernel> Network;

// ---------------------------------------------------------------------------
// Options and clouds.

struct Options
{
  std::string out = "speed_results";
  std::string models = FEATURE_CURVES_MODELS_DIR;
  bool quick = false;
  bool peers = true;
  std::string profile; // cloud name: callgrind mode
  std::string label;   // what was measured (commit, state of the sources), for the report
  bool pipeline_only = false; // --profile: the whole pipeline only, not the phase functions
};

enum class Policy { ELLIPSOID, SPHERE };
enum class Tag { SEQ, PAR };

const char* policy_key(Policy p) { return p == Policy::ELLIPSOID ? "ellipsoid" : "sphere"; }
const char* tag_key(Tag t) { return t == Tag::SEQ ? "seq" : "par"; }

struct Configuration
{
  Policy policy;
  Tag tag;
  int repetitions = 0; // 0: the cloud's
};

const std::vector<Configuration> all_configurations{
  {Policy::ELLIPSOID, Tag::SEQ}, {Policy::ELLIPSOID, Tag::PAR}, {Policy::SPHERE, Tag::SEQ}, {Policy::SPHERE, Tag::PAR}};

enum class Group { MODEL, SERIES, SPHERE };

struct Cloud
{
  std::string name;
  std::string description;
  Group group;
  std::function<std::vector<Point_3>()> make;
  int repetitions; // of the pipeline
  std::vector<Configuration> configurations;
  bool vcm, monge;
  int peer_repetitions;
  std::vector<Point_3> points; // filled before the run
  double spacing = 0;          // s, for the VCM radii
};

const unsigned armadillo_seed = 172974;

std::vector<Cloud> make_clouds(const Options& o)
{
  const std::string models = o.models + "/";
  auto model = [models](const std::string& file) {
    return [models, file]() { return read_vertices(models + file); };
  };
  std::vector<Cloud> c;
  c.push_back({"bunny", "bunny00.off, its vertices", Group::MODEL, model("bunny00.off"), 5, all_configurations,
               true, true, 3});
  c.push_back({"armadillo", "armadillo.off, its vertices", Group::MODEL, model("armadillo.off"), 5,
               all_configurations, true, true, 3});
  c.push_back({"armadillo_173k", "armadillo.off resampled to 172,974 points (the thesis' size)", Group::MODEL,
               [models]() { return resample_mesh(models + "armadillo.off", 172974, armadillo_seed); }, 5,
               all_configurations, true, true, 3});
  c.push_back({"fandisk", "fandisk.off, its vertices", Group::MODEL, model("fandisk.off"), 5, all_configurations,
               true, true, 3});
  struct Size
  {
    const char* name;
    std::size_t n;
    int repetitions;
    std::vector<Configuration> configurations;
    bool vcm, monge;
    int peer_repetitions;
  };
  // The large sizes: the growing sphere and the sequential runs fewer times,
  // at 4M the default configuration only (the whole run then fits in about
  // 15 minutes on 2 cores); the VCM up to 100k (about 2 minutes a run at 1M).
  const std::vector<Configuration> large{{Policy::ELLIPSOID, Tag::SEQ, 2},
                                         {Policy::ELLIPSOID, Tag::PAR, 3},
                                         {Policy::SPHERE, Tag::SEQ, 1},
                                         {Policy::SPHERE, Tag::PAR, 1}};
  const std::vector<Size> sizes =
    o.quick ? std::vector<Size>{{"cube_10k", 10000, 3, all_configurations, true, true, 1},
                                {"cube_100k", 100000, 3, all_configurations, false, false, 1}}
            : std::vector<Size>{{"cube_10k", 10000, 5, all_configurations, true, true, 3},
                                {"cube_100k", 100000, 5, all_configurations, true, true, 1},
                                {"cube_1M", 1000000, 3, large, false, true, 1},
                                {"cube_4M", 4000000, 3, {{Policy::ELLIPSOID, Tag::PAR, 3}}, false, false, 0}};
  for (const Size& s : sizes) {
    const std::size_t n = s.n;
    c.push_back({s.name, "cube surface, uniform, " + std::to_string(n) + " points", Group::SERIES,
                 [n]() { return cube_points(n, 2); }, s.repetitions, s.configurations, s.vcm, s.monge,
                 s.peer_repetitions});
  }
  if (!o.quick)
    for (double sigma : {0.0, 0.001, 0.005, 0.01}) {
      std::ostringstream name, d;
      name << "t_sphere_" << sigma;
      d << "T-sphere (evaluation/shapes.h), 50,000 points, noise sigma " << sigma;
      c.push_back({name.str(), d.str(), Group::SPHERE, [sigma]() { return t_sphere_points(50000, 1, sigma); }, 3,
                   {{Policy::ELLIPSOID, Tag::PAR}, {Policy::SPHERE, Tag::PAR}}, false, false, 0});
    }
  if (o.quick) {
    c.erase(std::remove_if(c.begin(), c.end(), [](const Cloud& x) { return x.name == "armadillo_173k"; }), c.end());
    for (Cloud& x : c) {
      x.repetitions = std::min(x.repetitions, 3);
      x.peer_repetitions = 1;
    }
  }
  return c;
}

// ---------------------------------------------------------------------------
// Measuring one call.

double cpu_seconds()
{
  timespec t;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

double load_average()
{
  std::ifstream in("/proc/loadavg");
  double l = -1;
  in >> l;
  return l;
}

// A digest of a curve network (coordinates bit for bit, types, junctions).
std::uint64_t digest(const Network& net)
{
  std::uint64_t h = 1469598103934665603ull;
  auto mix = [&](const void* data, std::size_t size) {
    const unsigned char* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < size; ++i) h = (h ^ p[i]) * 1099511628211ull;
  };
  auto point = [&](const Point_3& p) {
    const double c[3] = {p.x(), p.y(), p.z()};
    mix(c, sizeof c);
  };
  for (std::size_t i = 0; i < net.polylines.size(); ++i) {
    const std::uint64_t n = net.polylines[i].size();
    mix(&n, sizeof n);
    const unsigned char t = static_cast<unsigned char>(net.types[i]);
    mix(&t, 1);
    for (const Point_3& p : net.polylines[i]) point(p);
  }
  for (const Point_3& p : net.junctions) point(p);
  return h;
}

Network run_pipeline(const std::vector<Point_3>& points, Policy policy, Tag tag)
{
  if (policy == Policy::ELLIPSOID) {
    if (tag == Tag::SEQ) return FC::detect_feature_curves<CGAL::Sequential_tag>(points);
    return FC::detect_feature_curves<CGAL::Parallel_tag>(points);
  }
  const auto np = FCP::neighborhood_policy(FC::Growing_sphere_neighborhood());
  if (tag == Tag::SEQ) return FC::detect_feature_curves<CGAL::Sequential_tag>(points, np);
  return FC::detect_feature_curves<CGAL::Parallel_tag>(points, np);
}

// The digests of every run, by benchmark name: sequential and parallel runs
// of one policy must agree, and so must the repetitions.
std::map<std::string, std::vector<std::uint64_t>>& digests()
{
  static std::map<std::string, std::vector<std::uint64_t>> d;
  return d;
}

std::string pipeline_name(const Cloud& c, const Configuration& k)
{
  return std::string("pipeline/") + c.name + "/" + policy_key(k.policy) + "/" + tag_key(k.tag);
}

template <class F>
void measure(benchmark::State& state, std::size_t n, F&& call)
{
  for (auto _ : state) {
    const double load = load_average();
    const Resident_peak rss;
    const Heap_peak heap;
    const double c0 = cpu_seconds();
    const auto t0 = std::chrono::steady_clock::now();
    call(state);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double cpu = cpu_seconds() - c0;
    state.SetIterationTime(wall);
    state.counters["wall_s"] = wall;
    state.counters["cpu_s"] = cpu;
    state.counters["heap_B_per_pt"] = double(heap.bytes()) / double(n);
    state.counters["rss_B_per_pt"] = double(rss.bytes()) / double(n);
    state.counters["load1"] = load;
    state.counters["points"] = double(n);
  }
}

// The clouds on which the models of phase 1 are timed side by side.
bool times_phase1_models(const Cloud& c) { return c.name == "fandisk" || c.name == "armadillo_173k"; }

// phase1_models/<cloud>/...: each search (tree and rows), each fitter on the
// rows of the default search, found before the timed runs.
void register_phase1_models(const Cloud* c)
{
  namespace FC = CGAL::Feature_curves;
  const std::string prefix = "phase1_models/" + c->name + "/";
  auto rows = std::make_shared<std::vector<std::uint32_t>>();
  auto add = [&](const std::string& name, bool needs_rows, std::function<void(benchmark::State&)> run) {
    benchmark::RegisterBenchmark((prefix + name).c_str(), [c, rows, needs_rows, run](benchmark::State& state) {
      if (needs_rows && rows->empty()) *rows = search_rows<FC::Point_kd_tree_search>(c->points);
      measure(state, c->points.size(), run);
    })
      ->UseManualTime()
      ->Iterations(1)
      ->Repetitions(5)
      ->Unit(benchmark::kMillisecond);
  };
  add("search/point_kd_tree", false, [c](benchmark::State&) {
    benchmark::DoNotOptimize(search_rows<FC::Point_kd_tree_search>(c->points).data());
  });
  add("search/orthogonal", false, [c](benchmark::State&) {
    benchmark::DoNotOptimize(search_rows<FC::Orthogonal_neighbor_search>(c->points).data());
  });
  add("fit/quadric", true, [c, rows](benchmark::State& s) {
    s.counters["valid"] = double(fit_rows<Kernel, FC::Quadric_jet_fitter>(c->points, *rows));
  });
  add("fit/monge", true, [c, rows](benchmark::State& s) {
    s.counters["valid"] = double(fit_rows<Kernel, FC::Monge_jet_fitter>(c->points, *rows));
  });
}

void register_benchmarks(std::vector<Cloud>& clouds, const Options& o)
{
  for (Cloud& cloud : clouds) {
    const Cloud* c = &cloud;
    if (o.peers && times_phase1_models(cloud)) register_phase1_models(c);
    for (const Configuration& k : cloud.configurations) {
      const std::string name = pipeline_name(cloud, k);
      benchmark::RegisterBenchmark(name.c_str(), [c, k, name](benchmark::State& state) {
        measure(state, c->points.size(), [&](benchmark::State& s) {
          const Network net = run_pipeline(c->points, k.policy, k.tag);
          const auto& st = net.statistics;
          for (int p = 0; p < 4; ++p) s.counters["phase" + std::to_string(p + 1) + "_s"] = st.phase_seconds[p];
          s.counters["candidates"] = double(st.candidates);
          s.counters["features"] = double(st.feature_points);
          s.counters["curves"] = double(net.polylines.size());
          s.counters["k"] = double(st.parameters.number_of_neighbors);
          digests()[name].push_back(digest(net));
        });
      })
        ->UseManualTime()
        ->Iterations(1)
        ->Repetitions(k.repetitions > 0 ? k.repetitions : cloud.repetitions)
        ->Unit(benchmark::kMillisecond);
    }
    // The speed-up target, measured on pairs: a sequential call, then at once a
    // parallel one, so that the host's slow and fast spells (this virtual
    // machine's timings drift by some 25% within minutes) fall on both.
    if (cloud.name == "armadillo_173k")
      benchmark::RegisterBenchmark(("speedup_pairs/" + cloud.name).c_str(), [c](benchmark::State& state) {
        for (auto _ : state) {
          double wall[2];
          for (Tag tag : {Tag::SEQ, Tag::PAR}) {
            const Resident_peak trimmed; // the same start as every other run: malloc_trim
            const auto t0 = std::chrono::steady_clock::now();
            benchmark::DoNotOptimize(run_pipeline(c->points, Policy::ELLIPSOID, tag).polylines.size());
            wall[tag == Tag::PAR] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
          }
          state.SetIterationTime(wall[0] + wall[1]);
          state.counters["seq_s"] = wall[0];
          state.counters["par_s"] = wall[1];
          state.counters["speedup"] = wall[0] / wall[1];
          state.counters["load1"] = load_average();
        }
      })
        ->UseManualTime()
        ->Iterations(1)
        ->Repetitions(11)
        ->Unit(benchmark::kMillisecond);
    if (o.peers && cloud.vcm)
      benchmark::RegisterBenchmark(("vcm/" + cloud.name).c_str(), [c](benchmark::State& state) {
        measure(state, c->points.size(), [&](benchmark::State& s) {
          s.counters["flagged"] = double(vcm_feature_points(c->points, c->spacing));
        });
      })
        ->UseManualTime()
        ->Iterations(1)
        ->Repetitions(cloud.peer_repetitions)
        ->Unit(benchmark::kMillisecond);
    if (o.peers && cloud.monge)
      benchmark::RegisterBenchmark(("monge_loop/" + cloud.name).c_str(), [c](benchmark::State& state) {
        measure(state, c->points.size(), [&](benchmark::State&) {
          std::vector<Monge_result<Kernel>> forms;
          monge_loop<Kernel>(c->points, 24, forms);
          benchmark::DoNotOptimize(forms.data());
        });
      })
        ->UseManualTime()
        ->Iterations(1)
        ->Repetitions(cloud.peer_repetitions)
        ->Unit(benchmark::kMillisecond);
  }
}

// ---------------------------------------------------------------------------
// Collecting the runs.

struct Measurement
{
  std::vector<std::map<std::string, double>> runs; // counters of each repetition
  bool error = false;

  bool empty() const { return runs.empty(); }
  double median(const std::string& key) const
  {
    std::vector<double> v;
    for (const auto& r : runs) {
      auto it = r.find(key);
      if (it != r.end()) v.push_back(it->second);
    }
    if (v.empty()) return NAN;
    std::sort(v.begin(), v.end());
    const std::size_t m = v.size() / 2;
    return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
  }
  // Median over the runs of a * b / c (per run).
  double median_scaled(const std::string& a, const std::string& b, const std::string& c) const
  {
    std::vector<double> v;
    for (const auto& r : runs) {
      auto x = r.find(a), y = r.find(b), z = r.find(c);
      if (x != r.end() && y != r.end() && z != r.end()) v.push_back(x->second * y->second / z->second);
    }
    if (v.empty()) return NAN;
    std::sort(v.begin(), v.end());
    const std::size_t m = v.size() / 2;
    return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
  }
  double max(const std::string& key) const
  {
    double best = NAN;
    for (const auto& r : runs) {
      auto it = r.find(key);
      if (it != r.end() && !(it->second <= best)) best = it->second;
    }
    return best;
  }
};

class Collecting_reporter : public benchmark::ConsoleReporter
{
public:
  std::map<std::string, Measurement> measurements;

  void ReportRuns(const std::vector<Run>& reports) override
  {
    for (const Run& run : reports) {
      if (run.run_type != Run::RT_Iteration) continue;
      Measurement& m = measurements[run.run_name.function_name];
      if (run.error_occurred) {
        m.error = true;
        continue;
      }
      std::map<std::string, double> counters;
      for (const auto& entry : run.counters) counters[entry.first] = entry.second.value;
      m.runs.push_back(std::move(counters));
    }
    ConsoleReporter::ReportRuns(reports);
  }
};

// ---------------------------------------------------------------------------
// Phase 1 against the Monge loop, point by point (outside the timings).

struct Agreement
{
  std::string cloud;
  std::size_t points = 0, ties = 0, directions_checked = 0, over_1e9 = 0, over_1e9_untied = 0;
  double worst_k = 0, worst_k_untied = 0, worst_normal = 0, worst_direction = 0, median_k = 0;
};

// Points whose 24th and 25th nearest points (itself first) are equidistant:
// the neighbourhood of 24 is then not unique, and two exact searches may pick
// different ones.
std::vector<char> neighborhood_ties(const std::vector<Point_3>& points, std::size_t k)
{
  typedef CGAL::Search_traits_3<Kernel> Traits;
  typedef CGAL::Orthogonal_k_neighbor_search<Traits> Search;
  typename Search::Tree tree(points.begin(), points.end());
  tree.build();
  std::vector<char> tie(points.size(), 0);
  for (std::size_t i = 0; i < points.size(); ++i) {
    Search search(tree, points[i], unsigned(k + 1));
    std::vector<double> d;
    for (auto it = search.begin(); it != search.end(); ++it) d.push_back(it->second);
    std::sort(d.begin(), d.end());
    if (d.size() == k + 1 && d[k] - d[k - 1] <= 1e-12 * d[k]) tie[i] = 1;
  }
  return tie;
}

Agreement compare_with_monge(const Cloud& cloud)
{
  Agreement a;
  a.cloud = cloud.name;
  const auto ours =
    FC::compute_principal_curvatures<CGAL::Sequential_tag>(cloud.points, FCP::number_of_neighbors(24));
  std::vector<Monge_result<Kernel>> theirs;
  monge_loop<Kernel>(cloud.points, 24, theirs);
  const std::vector<char> tie = neighborhood_ties(cloud.points, 24);
  std::vector<double> ek;
  for (std::size_t i = 0; i < ours.size(); ++i) {
    if (!ours[i].valid) continue;
    Monge_result<Kernel> m = theirs[i];
    if (m.normal * ours[i].normal < 0) { // CGAL's comply_wrt_given_normal
      m.normal = -m.normal;
      std::swap(m.d1, m.d2);
      const double k1 = m.k1;
      m.k1 = -m.k2;
      m.k2 = -k1;
    }
    const double scale = std::max({1.0, std::abs(m.k1), std::abs(m.k2)});
    const double e = std::max(std::abs(ours[i].k_max + m.k2), std::abs(ours[i].k_min + m.k1)) / scale;
    ek.push_back(e);
    ++a.points;
    a.worst_k = std::max(a.worst_k, e);
    a.over_1e9 += e > 1e-9;
    if (tie[i]) {
      ++a.ties;
      continue;
    }
    a.worst_k_untied = std::max(a.worst_k_untied, e);
    a.over_1e9_untied += e > 1e-9;
    a.worst_normal = std::max(a.worst_normal, std::sqrt((ours[i].normal - m.normal).squared_length()));
    if (std::abs(m.k1 - m.k2) > 1e-3 * scale) {
      ++a.directions_checked;
      const double ed = std::max(1 - std::abs(ours[i].d_max * m.d2), 1 - std::abs(ours[i].d_min * m.d1));
      a.worst_direction = std::max(a.worst_direction, ed);
    }
  }
  if (!ek.empty()) {
    std::nth_element(ek.begin(), ek.begin() + ek.size() / 2, ek.end());
    a.median_k = ek[ek.size() / 2];
  }
  return a;
}

// ---------------------------------------------------------------------------
// The report.

std::string fmt(double v, int digits = 3)
{
  if (std::isnan(v)) return "-";
  std::ostringstream os;
  os << std::fixed << std::setprecision(digits) << v;
  return os.str();
}

std::string sci(double v)
{
  if (std::isnan(v)) return "-";
  std::ostringstream os;
  os << std::setprecision(2) << std::scientific << v;
  return os.str();
}

std::string with_commas(double v)
{
  if (std::isnan(v)) return "-";
  std::string s = std::to_string(static_cast<long long>(std::llround(v)));
  for (int i = int(s.size()) - 3; i > 0; i -= 3) s.insert(std::size_t(i), ",");
  return s;
}

std::string read_first_line(const std::string& file, const std::string& prefix)
{
  std::ifstream in(file);
  std::string line;
  while (std::getline(in, line))
    if (line.compare(0, prefix.size(), prefix) == 0) {
      const auto colon = line.find(':');
      return colon == std::string::npos ? line : line.substr(colon + 2);
    }
  return "?";
}

std::string machine_description()
{
  utsname u;
  uname(&u);
  std::ifstream mem("/proc/meminfo");
  std::string key;
  double kb = 0;
  mem >> key >> kb;
  std::ostringstream out;
  out << read_first_line("/proc/cpuinfo", "model name") << ", " << std::thread::hardware_concurrency()
      << " logical CPUs, " << fmt(kb / 1024 / 1024, 1) << " GiB; Linux " << u.release << "; g++ " << __VERSION__
      << "; CGAL " << CGAL_VERSION_STR << "; oneTBB " << TBB_VERSION_MAJOR << "." << TBB_VERSION_MINOR;
  return out.str();
}

struct Report
{
  const std::vector<Cloud>& clouds;
  const std::map<std::string, Measurement>& m;
  const std::vector<Agreement>& agreements;
  double load_start, load_end;
  std::string started, finished, label;

  const Measurement* find(const std::string& name) const
  {
    auto it = m.find(name);
    return it == m.end() || it->second.empty() ? nullptr : &it->second;
  }
  const Measurement* pipeline(const Cloud& c, Policy p, Tag t) const
  {
    return find(pipeline_name(c, {p, t}));
  }
  double wall(const Measurement* x) const { return x ? x->median("wall_s") : NAN; }

  // "yes" when the sequential and parallel runs of a policy gave the same
  // network, every repetition; "-" when one of them did not run.
  std::string identical(const Cloud& c, Policy p) const
  {
    const auto& d = digests();
    auto s = d.find(pipeline_name(c, {p, Tag::SEQ})), q = d.find(pipeline_name(c, {p, Tag::PAR}));
    if (s == d.end() || q == d.end() || s->second.empty() || q->second.empty()) return "-";
    for (auto v : s->second)
      if (v != s->second.front()) return "NO (seq repetitions differ)";
    for (auto v : q->second)
      if (v != s->second.front()) return "NO";
    return "yes";
  }

  void pipeline_table(std::ostream& os, bool models_only) const
  {
    os << "| cloud | points | policy | tag | wall s | phase 1 | phase 2 | phase 3 | phase 4 | other | CPU s "
          "| heap B/pt | RSS B/pt | cand. | feat. | curves | speed-up | seq = par |\n"
       << "|---|--:|---|---|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|---|\n";
    for (const Cloud& c : clouds) {
      if (models_only != (c.group != Group::SERIES)) continue;
      for (const Configuration& k : c.configurations) {
        const Measurement* x = pipeline(c, k.policy, k.tag);
        if (!x) continue;
        const double w = wall(x);
        double phases = 0;
        for (int p = 1; p <= 4; ++p) phases += x->median("phase" + std::to_string(p) + "_s");
        std::string speedup = "";
        if (k.tag == Tag::PAR) {
          const double s = wall(pipeline(c, k.policy, Tag::SEQ));
          speedup = fmt(s / w, 2);
        }
        os << "| " << c.name << " | " << with_commas(double(c.points.size())) << " | " << policy_key(k.policy)
           << " | " << tag_key(k.tag) << " | " << fmt(w) << " | " << fmt(x->median("phase1_s")) << " | "
           << fmt(x->median("phase2_s")) << " | " << fmt(x->median("phase3_s")) << " | "
           << fmt(x->median("phase4_s")) << " | " << fmt(w - phases) << " | " << fmt(x->median("cpu_s")) << " | "
           << fmt(x->max("heap_B_per_pt"), 0) << " | " << fmt(x->max("rss_B_per_pt"), 0) << " | "
           << with_commas(x->median("candidates")) << " | " << with_commas(x->median("features")) << " | "
           << with_commas(x->median("curves")) << " | " << speedup << " | "
           << (k.tag == Tag::PAR ? identical(c, k.policy) : "") << " |\n";
      }
    }
  }

  void peer_table(std::ostream& os) const
  {
    os << "| cloud | points | ours, default, par (s) | VCM (s) | VCM / ours | Monge loop (s) | Monge loop, us/pt "
          "| Monge loop / ours | Monge loop / our phase 1 seq | VCM CPU / ours seq CPU "
          "| Monge loop CPU / our phase 1 seq CPU |\n"
       << "|---|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|\n";
    for (const Cloud& c : clouds) {
      const Measurement *v = find("vcm/" + c.name), *g = find("monge_loop/" + c.name);
      if (!v && !g) continue;
      const Measurement* ours = pipeline(c, Policy::ELLIPSOID, Tag::PAR);
      const Measurement* seq = pipeline(c, Policy::ELLIPSOID, Tag::SEQ);
      const double o = wall(ours), p1s = seq ? seq->median("phase1_s") : NAN;
      const double p1_cpu = seq ? seq->median_scaled("phase1_s", "cpu_s", "wall_s") : NAN;
      const double seq_cpu = seq ? seq->median("cpu_s") : NAN;
      const double vw = wall(v), gw = wall(g);
      const double vc = v ? v->median("cpu_s") : NAN, gc = g ? g->median("cpu_s") : NAN;
      os << "| " << c.name << " | " << with_commas(double(c.points.size())) << " | " << fmt(o) << " | " << fmt(vw)
         << " | " << fmt(vw / o, 1) << " | " << fmt(gw) << " | " << fmt(gw / double(c.points.size()) * 1e6, 1)
         << " | " << fmt(gw / o, 1) << " | " << fmt(gw / p1s, 2) << " | " << fmt(vc / seq_cpu, 1) << " | "
         << fmt(gc / p1_cpu, 2) << " |\n";
    }
  }

  void thesis_table(std::ostream& os) const
  {
    os << "| source | model | points | heuristic | phase 1 | phase 2 | phase 3 | phase 4 | total | thesis / ours |\n"
       << "|---|---|--:|---|--:|--:|--:|--:|--:|--:|\n";
    struct Row
    {
      const char* model;
      const char* points;
      const char* heuristic;
      double p[4];
    };
    const Row thesis[] = {{"sphere, noise 0.01 (Table 4.1)", "?", "PCA", {8.378, 0.106, 0.021, 0.004}},
                          {"sphere, no noise (Table 4.1)", "?", "PCA", {8.170, 0.011, 0.023, 0.005}},
                          {"Armadillo (Table 4.2)", "172,974", "incremental", {72.244, 17.603, 0.074, 1.741}},
                          {"Armadillo (Table 4.2)", "172,974", "PCA", {72.689, 1.044, 0.075, 1.835}},
                          {"palate (Table 4.3)", "46,499", "incremental", {13.653, 1.693, 0.029, 0.108}},
                          {"palate (Table 4.3)", "46,499", "PCA", {13.109, 0.154, 0.030, 0.127}}};
    auto total = [](const Row& r) { return r.p[0] + r.p[1] + r.p[2] + r.p[3]; };
    auto ours_row = [&](const char* cloud, Policy p, Tag t, double reference) {
      for (const Cloud& c : clouds) {
        if (c.name != cloud) continue;
        const Measurement* x = pipeline(c, p, t);
        if (!x) return;
        const double w = wall(x);
        os << "| ours (" << tag_key(t) << ") | " << c.name << " | " << with_commas(double(c.points.size())) << " | "
           << (p == Policy::ELLIPSOID ? "ellipsoid (PCA)" : "growing sphere (incremental)") << " | "
           << fmt(x->median("phase1_s")) << " | " << fmt(x->median("phase2_s")) << " | "
           << fmt(x->median("phase3_s")) << " | " << fmt(x->median("phase4_s")) << " | " << fmt(w) << " | "
           << (std::isnan(reference) ? std::string("") : fmt(reference / w, 0)) << " |\n";
      }
    };
    for (const Row& r : thesis)
      os << "| thesis (C#, i7-3537U) | " << r.model << " | " << r.points << " | " << r.heuristic << " | "
         << fmt(r.p[0]) << " | " << fmt(r.p[1]) << " | " << fmt(r.p[2]) << " | " << fmt(r.p[3]) << " | "
         << fmt(total(r)) << " | |\n";
    ours_row("t_sphere_0.01", Policy::ELLIPSOID, Tag::PAR, total(thesis[0]));
    ours_row("t_sphere_0", Policy::ELLIPSOID, Tag::PAR, total(thesis[1]));
    ours_row("t_sphere_0.005", Policy::ELLIPSOID, Tag::PAR, NAN);
    ours_row("t_sphere_0.001", Policy::ELLIPSOID, Tag::PAR, NAN);
    ours_row("t_sphere_0.01", Policy::SPHERE, Tag::PAR, NAN);
    ours_row("t_sphere_0", Policy::SPHERE, Tag::PAR, NAN);
    for (Tag t : {Tag::SEQ, Tag::PAR}) {
      ours_row("armadillo_173k", Policy::SPHERE, t, total(thesis[2]));
      ours_row("armadillo_173k", Policy::ELLIPSOID, t, total(thesis[3]));
    }
    for (Tag t : {Tag::SEQ, Tag::PAR}) {
      ours_row("bunny", Policy::SPHERE, t, NAN);
      ours_row("bunny", Policy::ELLIPSOID, t, NAN);
    }
  }

  // Cost of the cube series, per point.
  void scaling_table(std::ostream& os) const
  {
    os << "| points | wall par (s) | us/pt par | wall seq (s) | us/pt seq | CPU seq (s) | CPU us/pt seq "
          "| phase 1 par, us/pt | phases 2-4 par, us/pt | speed-up | heap B/pt | RSS B/pt "
          "| growth exponent, wall par | growth exponent, CPU seq |\n"
       << "|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|--:|\n";
    double previous_n = NAN, previous_t = NAN, previous_c = NAN;
    for (const Cloud& c : clouds) {
      if (c.group != Group::SERIES) continue;
      const Measurement *p = pipeline(c, Policy::ELLIPSOID, Tag::PAR), *s = pipeline(c, Policy::ELLIPSOID, Tag::SEQ);
      if (!p) continue;
      const double n = double(c.points.size()), wp = wall(p), ws = wall(s), cs = s ? s->median("cpu_s") : NAN;
      const double rest = p->median("phase2_s") + p->median("phase3_s") + p->median("phase4_s");
      const double exponent = std::isnan(previous_n) ? NAN : std::log(wp / previous_t) / std::log(n / previous_n);
      const double cpu_exponent =
        std::isnan(previous_n) ? NAN : std::log(cs / previous_c) / std::log(n / previous_n);
      os << "| " << with_commas(n) << " | " << fmt(wp) << " | " << fmt(wp / n * 1e6, 2) << " | " << fmt(ws)
         << " | " << fmt(ws / n * 1e6, 2) << " | " << fmt(cs) << " | " << fmt(cs / n * 1e6, 2) << " | "
         << fmt(p->median("phase1_s") / n * 1e6, 2) << " | " << fmt(rest / n * 1e6, 2) << " | " << fmt(ws / wp, 2)
         << " | " << fmt(p->max("heap_B_per_pt"), 0) << " | " << fmt(p->max("rss_B_per_pt"), 0) << " | "
         << fmt(exponent, 2) << " | " << fmt(cpu_exponent, 2) << " |\n";
      previous_n = n;
      previous_t = wp;
      previous_c = cs;
    }
  }

  void agreement_table(std::ostream& os) const
  {
    os << "| cloud | points | median rel. curvature diff. | max (all) | points > 1e-9 (all) | with a tie at the "
          "24th neighbour | max, without ties | points > 1e-9, without ties | max normal diff., without ties "
          "| max direction 1-abs(cos), without ties (points) |\n"
       << "|---|--:|--:|--:|--:|--:|--:|--:|--:|--:|\n";
    for (const Agreement& a : agreements)
      os << "| " << a.cloud << " | " << with_commas(double(a.points)) << " | " << sci(a.median_k) << " | "
         << sci(a.worst_k) << " | " << a.over_1e9 << " | " << a.ties << " | " << sci(a.worst_k_untied) << " | "
         << a.over_1e9_untied << " | " << sci(a.worst_normal) << " | " << sci(a.worst_direction) << " ("
         << with_commas(double(a.directions_checked)) << ") |\n";
  }

  void targets(std::ostream& os) const
  {
    const Cloud* arm = nullptr;
    for (const Cloud& c : clouds)
      if (c.name == "armadillo_173k") arm = &c;
    auto line = [&](const std::string& what, const std::string& value, bool met) {
      os << "| " << what << " | " << value << " | " << (met ? "met" : "**missed**") << " |\n";
    };
    os << "| target | measured | |\n|---|---|---|\n";
    if (arm) {
      const Measurement *par = pipeline(*arm, Policy::ELLIPSOID, Tag::PAR),
                        *seq = pipeline(*arm, Policy::ELLIPSOID, Tag::SEQ);
      const double w = wall(par), ws = wall(seq);
      if (par)
        line("armadillo_173k, whole pipeline, default, 2 cores: <= 1.0 s",
             fmt(w) + " s wall (CPU " + fmt(par->median("cpu_s")) + " s over all threads; sequential run: CPU " +
               (seq ? fmt(seq->median("cpu_s")) : std::string("-")) + " s)",
             w <= 1.0);
      const Measurement* v = find("vcm/armadillo_173k");
      if (v && par)
        line("... at least 20x faster than VCM", fmt(wall(v) / w, 1) + "x wall (CPU, VCM / our sequential run: " +
             (seq ? fmt(v->median("cpu_s") / seq->median("cpu_s"), 1) : std::string("-")) + "x)",
             wall(v) / w >= 20);
      const Measurement* g = find("monge_loop/armadillo_173k");
      if (g && seq) {
        const double cpu_ratio = g->median("cpu_s") / seq->median_scaled("phase1_s", "cpu_s", "wall_s");
        line("phase 1 >= 3x faster per core than the Monge loop (both one thread)",
             fmt(wall(g) / seq->median("phase1_s"), 2) + "x wall, " + fmt(cpu_ratio, 2) + "x CPU",
             wall(g) / seq->median("phase1_s") >= 3);
      }
      if (par) {
        const double share = par->median("phase2_s") / w;
        line("phase 2 (ellipsoid) <= 5% of the total", fmt(100 * share, 1) + "%", share <= 0.05);
        const Measurement* sp = pipeline(*arm, Policy::SPHERE, Tag::PAR);
        if (sp)
          os << "| (growing sphere: phase 2) | " << fmt(sp->median("phase2_s")) << " s, "
             << fmt(100 * sp->median("phase2_s") / wall(sp), 1) << "% of its total | |\n";
      }
      const Measurement* pairs = find("speedup_pairs/armadillo_173k");
      if (pairs)
        line("parallel speed-up >= 1.8 on 2 cores",
             fmt(pairs->median("speedup"), 2) + ": median over " + std::to_string(pairs->runs.size()) +
               " pairs of a sequential and a parallel run back to back (sequential " + fmt(pairs->median("seq_s")) +
               " s, parallel " + fmt(pairs->median("par_s")) + " s; load average " + fmt(pairs->median("load1"), 1) +
               ")" + (par && seq ? "; from the medians of the two series above: " + fmt(ws / w, 2) : std::string()),
             pairs->median("speedup") >= 1.8);
      else if (par && seq)
        line("parallel speed-up >= 1.8 on 2 cores",
             fmt(ws / w, 2) + " (load average during the runs: " + fmt(par->median("load1"), 1) + ")", ws / w >= 1.8);
    }
    std::string all_identical = "yes";
    bool any = false;
    for (const Cloud& c : clouds)
      for (Policy p : {Policy::ELLIPSOID, Policy::SPHERE}) {
        const std::string r = identical(c, p);
        if (r == "-") continue;
        any = true;
        if (r != "yes") all_identical = "differ on " + c.name + "/" + policy_key(p);
      }
    if (any) line("sequential and parallel results identical (every cloud, both policies)", all_identical,
                  all_identical == "yes");
    double max_exponent = NAN, max_memory = NAN;
    std::string memory_where;
    const Cloud* last = nullptr;
    for (const Cloud& c : clouds) {
      if (c.group == Group::SERIES) last = &c;
      for (const Configuration& k : c.configurations)
        if (const Measurement* x = pipeline(c, k.policy, k.tag))
          if (!(x->max("heap_B_per_pt") <= max_memory)) {
            max_memory = x->max("heap_B_per_pt");
            memory_where = pipeline_name(c, k);
          }
    }
    const Cloud* first = nullptr;
    for (const Cloud& c : clouds)
      if (c.group == Group::SERIES && c.points.size() >= 100000 && !first) first = &c;
    if (first && last && first != last) {
      const Measurement *a = pipeline(*first, Policy::ELLIPSOID, Tag::PAR), *b = pipeline(*last, Policy::ELLIPSOID, Tag::PAR);
      if (a && b) {
        const double ratio = double(last->points.size()) / double(first->points.size());
        max_exponent = std::log(wall(b) / wall(a)) / std::log(ratio);
        const double per_point = (wall(b) / double(last->points.size())) / (wall(a) / double(first->points.size()));
        const double cpu_exponent = std::log(b->median("cpu_s") / a->median("cpu_s")) / std::log(ratio);
        line("linear growth (" + first->name + " to " + last->name + ", default par): exponent <= 1.1",
             "exponent " + fmt(max_exponent, 2) + " wall (cost per point x" + fmt(per_point, 2) + "), " +
               fmt(cpu_exponent, 2) + " CPU",
             max_exponent <= 1.1);
      }
    }
    if (!std::isnan(max_memory))
      line("peak memory <= 400 B per input point (heap, worst run)", fmt(max_memory, 0) + " B/pt (" + memory_where + ")",
           max_memory <= 400);
  }

  void write_markdown(std::ostream& os) const
  {
    os << "# Speed of Feature_curves: results of one run\n\n"
       << "Written by `benchmark_speed` (scripts/run_benchmarks.sh).  Medians over the repetitions; memory the "
          "worst repetition.\n\n"
       << "- machine: " << machine_description() << "\n"
       << (label.empty() ? std::string() : "- sources: " + label + "\n")
       << "- run: " << started << " to " << finished << "; load average (1 min) " << fmt(load_start, 2)
       << " at the start, " << fmt(load_end, 2) << " at the end\n"
       << "- wall s: the call of `detect_feature_curves()`; phase 1-4: `statistics.phase_seconds`; other: wall "
          "minus the phases (reading and merging the input, copying the result); CPU s: process CPU time of the "
          "call (all threads)\n"
       << "- heap B/pt: peak bytes allocated by operator new during the call, above those in use before it, per "
          "input point (the input itself, 24 B/pt, not included); RSS B/pt: growth of the resident set (VmHWM "
          "after the call minus VmRSS before it, after malloc_trim and a reset of the high-water mark)\n"
       << "- speed-up: seq wall / par wall; seq = par: the curve networks of every sequential and parallel "
          "repetition are identical bit for bit\n\n";
    os << "## Targets (armadillo_173k)\n\n";
    targets(os);
    os << "\n## Every cloud and configuration\n\n";
    pipeline_table(os, true);
    os << "\n## Peers on the same clouds, same run\n\n"
       << "VCM: `compute_vcm` (offset radius 12 s, convolution radius 3 s) + `vcm_is_on_feature_edge` (0.10), s = "
          "`compute_average_spacing(points, 6)` computed outside the timing.  Monge loop: CGAL kd-tree, "
          "`Orthogonal_k_neighbor_search` (k = 24) and `Monge_via_jet_fitting` (2, 2) at each point, one thread, "
          "tree construction included.  Ratios: peer time / ours.\n\n";
    peer_table(os);
    os << "\n## Beside the thesis' Tables 4.1-4.3\n\n"
       << "The thesis does not give the size of its sphere; ours is the T-sphere of the accuracy evaluation "
          "(50,000 points, noise sigma in units of the radius).  The palate (46,499 points) is not available; "
          "the bunny (37,706) is the nearest in size.\n\n";
    thesis_table(os);
    os << "\n## Scaling: the cube series (ellipsoid)\n\n"
       << "Growth exponent: log(t / t_previous) / log(n / n_previous) (1 is linear).\n\n";
    scaling_table(os);
    os << "\n";
    pipeline_table(os, false);
    os << "\n## Phase 1 against Monge_via_jet_fitting, point by point\n\n"
       << "`compute_principal_curvatures<Sequential_tag>(points, number_of_neighbors(24))` against the Monge "
          "loop's forms, CGAL's made to comply with our normal (our k_max = -CGAL k2, k_min = -CGAL k1); "
          "curvature differences relative to max(1, |k|); directions compared where |k1 - k2| > 1e-3 max(1, "
          "|k|).  Where the 24th and 25th nearest points are equidistant (mesh vertices on a regular pattern) the "
          "neighbourhood is not unique and the two searches may keep different ones: those points are counted "
          "apart.\n\n";
    agreement_table(os);
  }

  void write_csv(std::ostream& os) const
  {
    os << "benchmark,cloud,points,repetitions,wall_s,cpu_s,phase1_s,phase2_s,phase3_s,phase4_s,heap_B_per_pt,"
          "rss_B_per_pt,candidates,features,curves,load1\n";
    for (const auto& entry : m) {
      const Measurement& x = entry.second;
      if (x.empty()) continue;
      const std::string& name = entry.first;
      const auto slash = name.find('/');
      std::string cloud = name.substr(slash + 1);
      cloud = cloud.substr(0, cloud.find('/'));
      os << name << "," << cloud << "," << x.median("points") << "," << x.runs.size();
      for (const char* key : {"wall_s", "cpu_s", "phase1_s", "phase2_s", "phase3_s", "phase4_s"})
        os << "," << (std::isnan(x.median(key)) ? std::string() : sci(x.median(key)));
      for (const char* key : {"heap_B_per_pt", "rss_B_per_pt"})
        os << "," << (std::isnan(x.max(key)) ? std::string() : fmt(x.max(key), 1));
      for (const char* key : {"candidates", "features", "curves", "load1"})
        os << "," << (std::isnan(x.median(key)) ? std::string() : fmt(x.median(key), 2));
      os << "\n";
    }
  }

  bool write_plot(const std::string& file) const
  {
    Log_log_plot plot;
    plot.title = "Feature_curves: time of the whole pipeline vs number of points (cube)";
    plot.x_label = "points";
    plot.y_label = "seconds (median)";
    Plot_series par{"pipeline, 2 threads", "#1f77b4", {}}, seq{"pipeline, 1 thread", "#ff7f0e", {}},
      seq_cpu{"pipeline, 1 thread, CPU time", "#ff7f0e", {}, true},
      p1{"phase 1, 2 threads", "#2ca02c", {}}, rest{"phases 2-4, 2 threads", "#9467bd", {}},
      monge{"Monge loop, 1 thread", "#8c564b", {}}, vcm{"VCM", "#d62728", {}},
      linear{"linear (through 1M, 2 threads)", "#777", {}, true, false};
    double n_ref = NAN, t_ref = NAN, n_min = NAN, n_max = NAN;
    for (const Cloud& c : clouds) {
      if (c.group != Group::SERIES) continue;
      const double n = double(c.points.size());
      if (const Measurement* x = pipeline(c, Policy::ELLIPSOID, Tag::PAR)) {
        par.points.emplace_back(n, wall(x));
        p1.points.emplace_back(n, x->median("phase1_s"));
        rest.points.emplace_back(n, x->median("phase2_s") + x->median("phase3_s") + x->median("phase4_s"));
        if (std::isnan(n_ref) || std::abs(std::log10(n / 1e6)) < std::abs(std::log10(n_ref / 1e6))) {
          n_ref = n;
          t_ref = wall(x);
        }
        n_min = std::isnan(n_min) ? n : std::min(n_min, n);
        n_max = std::isnan(n_max) ? n : std::max(n_max, n);
      }
      if (const Measurement* x = pipeline(c, Policy::ELLIPSOID, Tag::SEQ)) {
        seq.points.emplace_back(n, wall(x));
        seq_cpu.points.emplace_back(n, x->median("cpu_s"));
      }
      if (const Measurement* x = find("monge_loop/" + c.name)) monge.points.emplace_back(n, wall(x));
      if (const Measurement* x = find("vcm/" + c.name)) vcm.points.emplace_back(n, wall(x));
    }
    if (!std::isnan(n_ref)) {
      linear.points.emplace_back(n_min, t_ref * n_min / n_ref);
      linear.points.emplace_back(n_max, t_ref * n_max / n_ref);
    }
    plot.series = {par, seq, seq_cpu, p1, rest, monge, vcm, linear};
    return plot.write_svg(file);
  }
};

std::string now_string()
{
  const std::time_t t = std::time(nullptr);
  char buffer[64];
  std::strftime(buffer, sizeof buffer, "%Y-%m-%d %H:%M:%S", std::localtime(&t));
  return buffer;
}

// ---------------------------------------------------------------------------
// --profile CLOUD: one sequential run of the pipeline, then of each public
// phase function, each dumped apart (valgrind --tool=callgrind
// --instr-atstart=no): "pipeline", "phase1" (compute_principal_curvatures +
// select_feature_candidates), "phase2-ellipsoid", "phase2-sphere", "phase3",
// "phase4".  Outside callgrind it prints the times of the same calls.

int profile(const Options& o)
{
  std::vector<Cloud> clouds = make_clouds(o);
  auto it = std::find_if(clouds.begin(), clouds.end(), [&](const Cloud& c) { return c.name == o.profile; });
  if (it == clouds.end()) {
    std::cerr << "unknown cloud " << o.profile << "\n";
    return 2;
  }
  const std::vector<Point_3> points = it->make();
  auto timed = [](const char* what, auto&& f) {
    const auto t0 = std::chrono::steady_clock::now();
    CALLGRIND_ZERO_STATS;
    CALLGRIND_START_INSTRUMENTATION;
    f();
    CALLGRIND_STOP_INSTRUMENTATION;
    CALLGRIND_DUMP_STATS_AT(what);
    std::cout << what << ": " << std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()
              << " s" << std::endl;
  };
  Network net;
  timed("pipeline", [&] { net = FC::detect_feature_curves<CGAL::Sequential_tag>(points); });
  const auto& st = net.statistics;
  std::cout << points.size() << " points, k " << st.parameters.number_of_neighbors << ", omega " << st.parameters.neighbor_radius << ", "
            << st.candidates << " candidates, " << st.feature_points << " feature points, " << net.polylines.size()
            << " curves; phases";
  for (double s : st.phase_seconds) std::cout << " " << s;
  std::cout << std::endl;
  if (o.pipeline_only) return 0;
  std::vector<FC::Principal_curvatures<Kernel>> curvatures;
  std::vector<FC::Feature_type> candidates, features;
  timed("phase1", [&] {
    curvatures = FC::compute_principal_curvatures<CGAL::Sequential_tag>(points);
    candidates = FC::select_feature_candidates(curvatures, st.parameters.ridge_threshold, st.parameters.valley_threshold);
  });
  const auto omega = FCP::combine(CGAL::parameters::neighbor_radius(st.parameters.neighbor_radius));
  timed("phase2-ellipsoid", [&] {
    features = FC::filter_feature_candidates<CGAL::Sequential_tag>(points, curvatures, candidates, omega);
  });
  timed("phase2-sphere", [&] {
    auto f = FC::filter_feature_candidates<CGAL::Sequential_tag>(
      points, curvatures, candidates,
      FCP::combine(CGAL::parameters::neighbor_radius(st.parameters.neighbor_radius),
                   FCP::neighborhood_policy(FC::Growing_sphere_neighborhood())));
    benchmark::DoNotOptimize(f.data());
  });
  Network grown;
  timed("phase3", [&] { grown = FC::grow_feature_curves(points, curvatures, features, omega); });
  timed("phase4", [&] { FC::chain_feature_curves(grown, omega); });
  return 0;
}

} // namespace

int main(int argc, char** argv)
{
  Options o;
  std::vector<char*> rest{argv[0]};
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::cerr << a << " needs a value\n";
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--out") o.out = value();
    else if (a == "--models") o.models = value();
    else if (a == "--quick") o.quick = true;
    else if (a == "--no-peers") o.peers = false;
    else if (a == "--profile") o.profile = value();
    else if (a == "--label") o.label = value();
    else if (a == "--pipeline-only") o.pipeline_only = true;
    else if (a == "--help" || a == "-h") {
      std::cout << "benchmark_speed [--out DIR] [--models DIR] [--quick] [--no-peers] [benchmark flags...]\n"
                   "benchmark_speed --profile CLOUD [--models DIR]\n"
                   "  --out DIR      where speed_results.md, .csv and speed_scaling.svg go (default speed_results)\n"
                   "  --models DIR   folder of bunny00.off, armadillo.off, fandisk.off\n"
                   "  --quick        a small subset (smoke test)\n"
                   "  --no-peers     without VCM and the Monge loop\n"
                   "  --profile C    one sequential run on cloud C, instrumented for callgrind\n"
                   "  --label TEXT   what is measured (e.g. the commit), written into the report\n"
                   "  --pipeline-only  with --profile: the pipeline only (e.g. under valgrind --tool=massif)\n"
                   "Google Benchmark's flags (--benchmark_filter=REGEX, ...) pass through.\n";
      return 0;
    } else rest.push_back(argv[i]);
  }
  if (!o.profile.empty()) return profile(o);

  int bench_argc = int(rest.size());
  benchmark::Initialize(&bench_argc, rest.data());
  if (benchmark::ReportUnrecognizedArguments(bench_argc, rest.data())) return 2;

  std::vector<Cloud> clouds = make_clouds(o);
  for (Cloud& c : clouds) {
    const auto t0 = std::chrono::steady_clock::now();
    c.points = c.make();
    if (c.vcm) c.spacing = average_spacing(c.points);
    std::cerr << "cloud " << c.name << ": " << c.points.size() << " points ("
              << std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() << " s)\n";
  }
  register_benchmarks(clouds, o);

  Report report{clouds, {}, {}, load_average(), 0, now_string(), "", o.label};
  Collecting_reporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);

  std::vector<Agreement> agreements;
  for (const Cloud& c : clouds)
    if (c.name == "armadillo_173k" || c.name == "fandisk" || (o.quick && c.name == "armadillo"))
      agreements.push_back(compare_with_monge(c));

  report.load_end = load_average();
  report.finished = now_string();
  const Report final_report{clouds, reporter.measurements, agreements, report.load_start, report.load_end,
                            report.started, report.finished, o.label};
  fs::create_directories(o.out);
  {
    std::ofstream md(fs::path(o.out) / "speed_results.md");
    final_report.write_markdown(md);
  }
  {
    std::ofstream csv(fs::path(o.out) / "speed_results.csv");
    final_report.write_csv(csv);
  }
  final_report.write_plot((fs::path(o.out) / "speed_scaling.svg").string());
  {
    std::vector<std::string> names;
    for (const Cloud& c : clouds)
      if (times_phase1_models(c)) names.push_back(c.name);
    const auto median = [&](const std::string& name, const std::string& counter) {
      const Measurement* m = final_report.find(name);
      return m ? m->median(counter) : NAN;
    };
    std::ofstream md(fs::path(o.out) / "speed_results.md", std::ios::app);
    write_phase1_models_table(md, names, median);
    write_phase1_models_table(std::cout, names, median);
  }
  std::cout << "\n";
  final_report.write_markdown(std::cout);
  std::cout << "\nwritten: " << (fs::path(o.out) / "speed_results.md").string() << ", speed_results.csv, "
            << "speed_scaling.svg\n";
  return 0;
}
