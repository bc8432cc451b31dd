# Benchmarks of Feature_curves.  The top-level CMakeLists.txt adds this folder
# with the tests (for the accuracy regression test) or with
# FEATURE_CURVES_BUILD_BENCHMARKS=ON (for everything).
#
# evaluate_accuracy: accuracy on synthetic shapes with exact ground truth and on
# the labelled ABC clouds (evaluation/ holds its shapes and metrics).  It needs
# only the library; the speed benchmarks (Google Benchmark) come beside it,
# built only with FEATURE_CURVES_BUILD_BENCHMARKS.
add_executable(evaluate_accuracy evaluate_accuracy.cpp)
target_include_directories(evaluate_accuracy PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(evaluate_accuracy PRIVATE Feature_curves::Feature_curves)
target_compile_definitions(evaluate_accuracy PRIVATE
  FEATURE_CURVES_MODELS_DIR="${FEATURE_CURVES_MODELS_DIR}"
  FEATURE_CURVES_SHARED_DATA_DIR="${FEATURE_CURVES_SHARED_DATA_DIR}")

# A quick regression run under CTest (cube and T-sphere, 20k points, 2 noise
# levels; under a minute): fails if the default method's F1 at 2 s, or that
# of its curves fitted with fit_parametric_curves() and sampled back (the
# "parametric" row), drops below the bound on any of them.
if(FEATURE_CURVES_BUILD_TESTS)
  add_test(NAME evaluate_accuracy_quick
           COMMAND evaluate_accuracy --quick --min-f1 0.6 --out ${CMAKE_CURRENT_BINARY_DIR}/accuracy_quick)
  set_tests_properties(evaluate_accuracy_quick PROPERTIES TIMEOUT 300)
endif()

# benchmark_speed: the speed of the pipeline per phase, both policies,
# sequential and parallel, peak memory, and the peers (CGAL's VCM, a plain
# k-neighbour + Monge_via_jet_fitting loop) on the same clouds (Google
# Benchmark, Debian's libbenchmark-dev).  Not a test: scripts/run_benchmarks.sh
# builds and runs it.  -g (no change to the code generated) lets callgrind
# attribute instructions to source lines.
if(FEATURE_CURVES_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(benchmark_speed benchmark_speed.cpp)
  target_include_directories(benchmark_speed PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(benchmark_speed PRIVATE Feature_curves::Feature_curves benchmark::benchmark)
  target_compile_options(benchmark_speed PRIVATE -g)
  target_compile_definitions(benchmark_speed PRIVATE FEATURE_CURVES_MODELS_DIR="${FEATURE_CURVES_MODELS_DIR}")
endif()
