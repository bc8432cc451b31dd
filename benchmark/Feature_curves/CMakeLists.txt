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

  # The metrics and shapes of the evaluation, against hand-worked answers.
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_executable(test_evaluation_metrics tests/test_evaluation_metrics.cpp)
  target_include_directories(test_evaluation_metrics PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
                             ${PROJECT_SOURCE_DIR}/test/Feature_curves/support)
  target_link_libraries(test_evaluation_metrics PRIVATE Feature_curves::Feature_curves GTest::gtest GTest::gtest_main)
  target_compile_definitions(test_evaluation_metrics PRIVATE FEATURE_CURVES_MODELS_DIR="${FEATURE_CURVES_MODELS_DIR}")
  gtest_discover_tests(test_evaluation_metrics DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

  # compare_parametric.py (the paired differences that scripts/run_draws.sh
  # tabulates) on hand-made CSV files whose means and standard errors are
  # worked out by hand: two draws of fandisk (+0.01 and -0.03: -0.0100 ±
  # 0.0200), three ABC models (+0.02, -0.04, 0: -0.0067 ± 0.0176); a folder
  # without its CSV is refused.  Skipped without a python3.
  find_package(Python3 COMPONENTS Interpreter QUIET)
  if(Python3_Interpreter_FOUND)
    set(compare ${CMAKE_CURRENT_SOURCE_DIR}/compare_parametric.py)
    set(tables ${CMAKE_CURRENT_SOURCE_DIR}/tests/compare_parametric)
    add_test(NAME compare_parametric_differences
             COMMAND ${Python3_EXECUTABLE} ${compare} --abc ${tables}/abc ${tables}/draw_0 ${tables}/draw_1)
    set_tests_properties(compare_parametric_differences PROPERTIES PASS_REGULAR_EXPRESSION
      "\\| abc_noisy \\(mean of models\\) \\| 3 \\| 0\\.6000 \\| -0\\.0067 ± 0\\.0176 \\| -0\\.0400 \\| 1 \\|\n\\| cube 0\\.6% \\| 2 \\| 0\\.9950 \\| \\+0\\.0050 ± 0\\.0050 \\| \\+0\\.0000 \\| 0 \\|\n\\| fandisk 0\\.3% \\| 2 \\| 0\\.9000 \\| -0\\.0100 ± 0\\.0200 \\| -0\\.0300 \\| 1 \\|\n$")
    add_test(NAME compare_parametric_refuses_a_folder_without_results
             COMMAND ${Python3_EXECUTABLE} ${compare} ${tables}/abc)
    set_tests_properties(compare_parametric_refuses_a_folder_without_results PROPERTIES
      PASS_REGULAR_EXPRESSION "^compare_parametric: no accuracy_synthetic.csv in [^\n]*tests/compare_parametric/abc\n$")
  endif()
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

# The tiled, out-of-core run (scripts/run_tiles.sh): a
# streaming sampler of a mesh into a binary PLY, and the comparison of the
# tiled run with the whole cloud and with the fandisk truth.  Not tests, and
# built only when asked for (the script asks).
add_executable(sample_mesh_ply EXCLUDE_FROM_ALL tiles/sample_mesh_ply.cpp)
target_include_directories(sample_mesh_ply PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sample_mesh_ply PRIVATE Feature_curves::Feature_curves)
add_executable(tiles_benchmark EXCLUDE_FROM_ALL tiles/tiles_benchmark.cpp)
target_include_directories(tiles_benchmark PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tiles_benchmark PRIVATE Feature_curves::Feature_curves)
