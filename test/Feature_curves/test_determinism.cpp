// Determinism and cancellation (issue 6).
//
// Contract tested here:
// - the same input and parameters give bit-identical output (polylines, types,
//   junctions, every statistic but the timings, and every per-point map) from
//   run to run, in one process and across processes (address-space layout
//   differs), sequentially and in parallel, with 1, 2, 3, 4 and 8 threads (TBB
//   arenas of that many slots under a tbb::global_control of that parallelism);
//   no tolerance is needed: each point's result is computed by one thread into
//   its own slot, and nothing is reduced across threads;
// - a callback that returns false stops the run, sequential or parallel,
//   wherever it happens: the result is then empty with `interrupted` set, and
//   no output map is written (not one entry); a run whose callback never
//   returns false is the uninterrupted result, bitwise;
// - the phase functions called on their own return an empty vector when
//   interrupted;
// - a callback that throws: the exception reaches the caller (sequential and
//   parallel), no map is written, and the next run is unaffected;
// - an interrupted run of `Parallel_tag` reports the interruption whichever
//   thread the callback was called from.
#include <CGAL/Feature_curves/IO/write_polylines.h>
#include <CGAL/Feature_curves/compute_principal_curvatures.h>
#include <CGAL/Feature_curves/detect_feature_curves.h>

#include "feature_shapes.h"

#include <CGAL/property_map.h>
#include <CGAL/tags.h>

#include <gtest/gtest.h>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/global_control.h>
#include <tbb/task_arena.h>
#endif

#include <atomic>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <iterator>
#include <memory>
#include <mutex>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <thread>
#include <type_traits>
#include <vector>

namespace FC = CGAL::Feature_curves;
namespace FP = CGAL::Feature_curves::parameters;
using namespace feature_curves_testing;

namespace {

const Feature_type unwritten = static_cast<Feature_type>(77);

// The input: a noisy cube (noise about 0.2 s, so that the adaptive k and
// omega are exercised): ridges, corners, and short curves that the chainer
// removes.
const std::vector<Point_3>& input()
{
  static const std::vector<Point_3> points = sample_cube(12000, 1.0, 0.006, 42);
  return points;
}

// Everything a run gives: the network and the three per-point maps.
struct Detection_run
{
  Network network;
  std::vector<Curvatures> curvatures;
  std::vector<Feature_type> candidates, features;
};

Curvatures marker()
{
  Curvatures c;
  c.k_max = c.k_min = 12345.0;
  return c;
}

bool is_marker(const Curvatures& c) { return c.k_max == 12345.0 && c.k_min == 12345.0 && !c.valid; }

std::uint64_t bits(double x)
{
  std::uint64_t b;
  std::memcpy(&b, &x, sizeof b);
  return b;
}

// The bits of everything in a run, as text: equal strings mean bitwise equal runs.
std::string fingerprint(const Detection_run& r)
{
  std::ostringstream s;
  auto point = [&](const Point_3& p) { s << bits(p.x()) << ' ' << bits(p.y()) << ' ' << bits(p.z()) << ' '; };
  auto vector = [&](const Vector_3& v) { s << bits(v.x()) << ' ' << bits(v.y()) << ' ' << bits(v.z()) << ' '; };
  const Network& n = r.network;
  for (std::size_t i = 0; i < n.polylines.size(); ++i) {
    s << "curve " << int(n.types[i]) << ':';
    for (const Point_3& p : n.polylines[i]) point(p);
    s << '\n';
  }
  s << "junctions:";
  for (const Point_3& p : n.junctions) point(p);
  const auto& st = n.statistics;
  s << "\nstatistics " << st.input_points << ' ' << st.distinct_points << ' ' << st.candidates << ' '
    << st.feature_points << ' ' << st.grown_polylines << ' ' << st.gaps_bridged << ' ' << st.t_junctions << ' '
    << st.short_curves_removed << ' ' << bits(st.parameters.average_spacing) << ' ' << bits(st.parameters.noise) << ' '
    << st.parameters.number_of_neighbors << ' ' << bits(st.parameters.neighbor_radius) << ' ' << bits(st.parameters.ridge_threshold) << ' '
    << bits(st.parameters.valley_threshold) << ' ' << st.interrupted << "\nmaps\n";
  for (std::size_t i = 0; i < r.curvatures.size(); ++i) {
    const Curvatures& c = r.curvatures[i];
    s << bits(CGAL::to_double(c.k_max)) << ' ' << bits(CGAL::to_double(c.k_min)) << ' ';
    vector(c.d_max);
    vector(c.d_min);
    vector(c.normal);
    s << c.valid << ' ' << int(r.candidates[i]) << ' ' << int(r.features[i]) << '\n';
  }
  return s.str();
}

// Fills the maps of `r` with markers, then runs the detection into it (`r`
// keeps its maps when the detection throws).
template <class Tag, class Policy = FC::Oriented_ellipsoid_neighborhood>
void run_detection_into(Detection_run& r, const std::vector<Point_3>& points, const std::function<bool(double)>& callback = {},
                        const Policy& policy = Policy())
{
  r.network = Network();
  r.curvatures.assign(points.size(), marker());
  r.candidates.assign(points.size(), unwritten);
  r.features.assign(points.size(), unwritten);
  std::vector<std::size_t> indices(points.size());
  for (std::size_t i = 0; i < indices.size(); ++i) indices[i] = i;
  r.network = FC::detect_feature_curves<Tag>(
    indices, FP::combine(CGAL::parameters::point_map(CGAL::make_property_map(points)).callback(callback),
                         FP::principal_curvatures_map(CGAL::make_property_map(r.curvatures)),
                         FP::candidate_map(CGAL::make_property_map(r.candidates)),
                         FP::feature_point_map(CGAL::make_property_map(r.features)),
                         FP::neighborhood_policy(policy)));
}

template <class Tag, class Policy = FC::Oriented_ellipsoid_neighborhood>
Detection_run run_detection(const std::vector<Point_3>& points, const std::function<bool(double)>& callback = {},
                  const Policy& policy = Policy())
{
  Detection_run r;
  run_detection_into<Tag>(r, points, callback, policy);
  return r;
}

const Detection_run& sequential_reference()
{
  static const Detection_run r = run_detection<CGAL::Sequential_tag>(input());
  return r;
}

// Entries of the maps still holding their initial value.
std::size_t unwritten_entries(const Detection_run& r)
{
  std::size_t n = 0;
  for (std::size_t i = 0; i < r.curvatures.size(); ++i)
    n += is_marker(r.curvatures[i]) + (r.candidates[i] == unwritten) + (r.features[i] == unwritten);
  return n;
}

#ifdef CGAL_LINKED_WITH_TBB
// Runs `f` in an arena of `threads` slots, with TBB allowed that many threads.
template <class F>
void with_threads(int threads, F&& f)
{
  tbb::global_control control(tbb::global_control::max_allowed_parallelism, std::size_t(threads));
  tbb::task_arena arena(threads);
  arena.execute(f);
}
#endif

// A policy that records the threads that run phase 2.
struct Thread_recording_neighborhood
{
  std::set<std::thread::id>* threads;
  std::mutex* mutex;

  template <class CandidateSet>
  typename CandidateSet::FT linearity(std::size_t i, const CandidateSet& candidates) const
  {
    {
      std::lock_guard<std::mutex> lock(*mutex);
      threads->insert(std::this_thread::get_id());
    }
    return FC::Oriented_ellipsoid_neighborhood().linearity(i, candidates);
  }
};

} // namespace

// The reference is a real result: curves on the cube's edges, maps written.
TEST(Determinism, ReferenceRunFindsTheCube)
{
  const Detection_run& r = sequential_reference();
  std::cout << "[ measured ] reference: " << r.network.polylines.size() << " polylines, "
            << r.network.junctions.size() << " junctions, k " << r.network.statistics.parameters.number_of_neighbors
            << ", noise " << r.network.statistics.parameters.noise / r.network.statistics.parameters.average_spacing << " s, "
            << r.network.statistics.short_curves_removed << " short curves removed\n";
  EXPECT_GE(r.network.polylines.size(), 12u);
  EXPECT_LE(max_vertex_distance(r.network.polylines, cube_edges(1.0)), 3 * r.network.statistics.parameters.average_spacing);
  EXPECT_EQ(unwritten_entries(r), 0u);
  EXPECT_GT(r.network.statistics.parameters.number_of_neighbors, 24u) << "the noise should raise k (adaptive path)";
}

TEST(Determinism, RepeatedRunsAreBitwiseIdentical)
{
  const std::string reference = fingerprint(sequential_reference());
  for (int i = 0; i < 2; ++i) {
    EXPECT_EQ(fingerprint(run_detection<CGAL::Sequential_tag>(input())), reference) << "sequential run " << i;
    EXPECT_EQ(fingerprint(run_detection<CGAL::Parallel_if_available_tag>(input())), reference) << "parallel run " << i;
  }
}

TEST(Determinism, ThreadCountsGiveBitwiseIdenticalResults)
{
#ifndef CGAL_LINKED_WITH_TBB
  GTEST_SKIP() << "TBB not linked";
#else
  const std::string reference = fingerprint(sequential_reference());
  const auto curvatures = FC::compute_principal_curvatures<CGAL::Sequential_tag>(input());
  for (int threads : {1, 2, 3, 4, 8}) {
    std::set<std::thread::id> seen;
    std::mutex mutex;
    Detection_run r;
    with_threads(threads, [&] {
      r = run_detection<CGAL::Parallel_tag>(input(), {}, Thread_recording_neighborhood{&seen, &mutex});
    });
    std::cout << "[ measured ] " << threads << " threads allowed: phase 2 ran on " << seen.size() << "\n";
    EXPECT_LE(seen.size(), std::size_t(threads));
    EXPECT_EQ(fingerprint(r), reference) << threads << " threads";

    std::vector<Curvatures> parallel;
    with_threads(threads, [&] { parallel = FC::compute_principal_curvatures<CGAL::Parallel_tag>(input()); });
    ASSERT_EQ(parallel.size(), curvatures.size());
    std::size_t differing = 0;
    for (std::size_t i = 0; i < parallel.size(); ++i) {
      Detection_run a, b;
      a.curvatures = {parallel[i]};
      b.curvatures = {curvatures[i]};
      a.candidates = b.candidates = a.features = b.features = {Feature_type::NONE};
      differing += fingerprint(a) != fingerprint(b);
    }
    EXPECT_EQ(differing, 0u) << threads << " threads: compute_principal_curvatures";
  }
#endif
}

TEST(Determinism, GrowingSpherePolicyIsDeterministicToo)
{
  const Detection_run sequential = run_detection<CGAL::Sequential_tag>(input(), {}, FC::Growing_sphere_neighborhood());
  EXPECT_FALSE(sequential.network.polylines.empty());
  const Detection_run parallel = run_detection<CGAL::Parallel_if_available_tag>(input(), {}, FC::Growing_sphere_neighborhood());
  EXPECT_EQ(fingerprint(parallel), fingerprint(sequential));
}

// Another process (another address-space layout) gives the same bits.  The
// child is this very executable, run with a filter that selects the test
// below and an output file in the environment.
TEST(Determinism, AnotherProcessGivesTheSameBits)
{
  const char* child_output = std::getenv("FEATURE_CURVES_DETERMINISM_CHILD_OUTPUT");
  if (child_output != nullptr) GTEST_SKIP() << "in the child";
  const std::string file = ::testing::TempDir() + "feature_curves_determinism_child.txt";
  std::remove(file.c_str());
  const std::string self = std::filesystem::read_symlink("/proc/self/exe").string();
  const std::string command = "FEATURE_CURVES_DETERMINISM_CHILD_OUTPUT='" + file + "' '" + self +
                              "' --gtest_filter=Determinism.ChildWritesItsFingerprint > /dev/null";
  ASSERT_EQ(std::system(command.c_str()), 0) << command;
  std::ifstream is(file);
  ASSERT_TRUE(bool(is)) << file;
  const std::string text((std::istreambuf_iterator<char>(is)), std::istreambuf_iterator<char>());
  EXPECT_EQ(text, fingerprint(sequential_reference()));
  std::remove(file.c_str());
}

TEST(Determinism, ChildWritesItsFingerprint)
{
  const char* child_output = std::getenv("FEATURE_CURVES_DETERMINISM_CHILD_OUTPUT");
  if (child_output == nullptr) GTEST_SKIP() << "run by AnotherProcessGivesTheSameBits";
  std::ofstream os(child_output);
  os << fingerprint(run_detection<CGAL::Parallel_if_available_tag>(input()));
  ASSERT_TRUE(bool(os));
}

// ---------------------------------------------------------------------------
// Cancellation.

// Stops at the n-th call of the callback (counting from 1), from whatever
// thread calls it; `stopped` tells whether it ever returned false.
struct Stop_at_call
{
  std::size_t n;
  std::shared_ptr<std::atomic<std::size_t>> calls = std::make_shared<std::atomic<std::size_t>>(0);
  std::shared_ptr<std::atomic<bool>> stopped = std::make_shared<std::atomic<bool>>(false);

  bool operator()(double) const
  {
    if (++*calls >= n) {
      *stopped = true;
      return false;
    }
    return true;
  }
};

template <class Tag>
void check_cancellation_everywhere(const char* name)
{
  const Detection_run& reference = sequential_reference();
  const std::string reference_bits = fingerprint(reference);
  // How many calls a whole run makes.
  Stop_at_call counter{std::size_t(-1)};
  const Detection_run whole = run_detection<Tag>(input(), counter);
  EXPECT_EQ(fingerprint(whole), reference_bits) << name << ": a callback that never stops changes nothing";
  const std::size_t total = counter.calls->load();
  ASSERT_GE(total, 10u);

  std::vector<std::size_t> stops;
  for (std::size_t i = 1; i <= 12; ++i) stops.push_back(std::max<std::size_t>(1, total * i / 12));
  for (std::size_t i : {std::size_t(1), std::size_t(2), total - 1, total, total + 1}) stops.push_back(i);
  std::size_t interrupted_runs = 0;
  for (std::size_t stop : stops) {
    Stop_at_call callback{stop};
    const Detection_run r = run_detection<Tag>(input(), callback);
    const bool stopped = callback.stopped->load();
    SCOPED_TRACE(std::string(name) + ": stop at call " + std::to_string(stop) + " of " + std::to_string(total));
    EXPECT_EQ(r.network.statistics.interrupted, stopped);
    if (stopped) {
      ++interrupted_runs;
      EXPECT_TRUE(r.network.polylines.empty());
      EXPECT_TRUE(r.network.types.empty());
      EXPECT_TRUE(r.network.junctions.empty());
      EXPECT_EQ(unwritten_entries(r), 3 * input().size()) << "an interrupted run wrote to a map";
    } else {
      EXPECT_EQ(fingerprint(r), reference_bits);
    }
  }
  // In parallel a report is skipped while another thread reports, so the
  // number of calls varies from run to run; sequentially it does not.
  if (std::is_same<Tag, CGAL::Sequential_tag>::value)
    EXPECT_EQ(interrupted_runs, stops.size() - 1) << "every stop but the one after the last call interrupts";
  else
    EXPECT_GE(interrupted_runs, stops.size() - 3);
}

TEST(Cancellation, SequentialStopsAnywhereLeaveEmptyResultsAndUntouchedMaps)
{
  check_cancellation_everywhere<CGAL::Sequential_tag>("sequential");
}

TEST(Cancellation, ParallelStopsAnywhereLeaveEmptyResultsAndUntouchedMaps)
{
  check_cancellation_everywhere<CGAL::Parallel_if_available_tag>("parallel");
}

TEST(Cancellation, PhaseFunctionsReturnEmptyWhenInterrupted)
{
  const std::vector<Point_3>& points = input();
  const std::function<bool(double)> stop = [](double) { return false; };
  EXPECT_TRUE(FC::compute_principal_curvatures<CGAL::Sequential_tag>(points, CGAL::parameters::callback(stop)).empty());
  EXPECT_TRUE(
    FC::compute_principal_curvatures<CGAL::Parallel_if_available_tag>(points, CGAL::parameters::callback(stop)).empty());
  const auto curvatures = FC::compute_principal_curvatures(points);
  const auto candidates = FC::select_feature_candidates(curvatures, 5.0, -5.0);
  ASSERT_GT(std::count(candidates.begin(), candidates.end(), Feature_type::RIDGE), 0);
  EXPECT_TRUE(FC::filter_feature_candidates<CGAL::Sequential_tag>(points, curvatures, candidates,
                                                                  CGAL::parameters::callback(stop))
                .empty());
  EXPECT_TRUE(FC::filter_feature_candidates<CGAL::Parallel_if_available_tag>(points, curvatures, candidates,
                                                                             CGAL::parameters::callback(stop))
                .empty());
  // Interrupted late in phase 1 (after the neighbour graph).
  Stop_at_call late{40};
  EXPECT_TRUE(FC::compute_principal_curvatures<CGAL::Sequential_tag>(
                points, CGAL::parameters::callback(std::function<bool(double)>(late)))
                .empty());
  EXPECT_TRUE(late.stopped->load());
}

TEST(Cancellation, ACallbackThatThrowsReachesTheCaller)
{
  for (std::size_t at : {std::size_t(1), std::size_t(30), std::size_t(200)}) {
    auto calls = std::make_shared<std::atomic<std::size_t>>(0);
    const std::function<bool(double)> thrower = [calls, at](double) -> bool {
      if (++*calls >= at) throw std::runtime_error("user abort");
      return true;
    };
    Detection_run r;
    EXPECT_THROW(run_detection_into<CGAL::Sequential_tag>(r, input(), thrower), std::runtime_error) << "call " << at;
    EXPECT_EQ(unwritten_entries(r), 3 * input().size()) << "sequential, call " << at << ": a map was written";
    *calls = 0;
    EXPECT_THROW(run_detection_into<CGAL::Parallel_if_available_tag>(r, input(), thrower), std::runtime_error)
      << "call " << at;
    EXPECT_EQ(unwritten_entries(r), 3 * input().size()) << "parallel, call " << at << ": a map was written";
  }
  // Nothing is left behind: the next run is the reference.
  EXPECT_EQ(fingerprint(run_detection<CGAL::Parallel_if_available_tag>(input())), fingerprint(sequential_reference()));
}
