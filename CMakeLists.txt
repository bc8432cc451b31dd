cmake_minimum_required(VERSION 3.16)
project(Feature_curves VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(FEATURE_CURVES_BUILD_TESTS "Build the test suite" ON)
option(FEATURE_CURVES_BUILD_EXAMPLES "Build the example programs" ON)
option(FEATURE_CURVES_BUILD_BENCHMARKS "Build the benchmarks (Google Benchmark)" OFF)

# Where the example models live (unpacked from Debian's libcgal-demo by scripts/setup.sh).
set(FEATURE_CURVES_MODELS_DIR "${CMAKE_CURRENT_SOURCE_DIR}/build/models"
    CACHE PATH "Folder holding bunny00.off, armadillo.off, fandisk.off")
# Labelled clouds for developers' accuracy tests; absent on users' machines.
set(FEATURE_CURVES_SHARED_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../shared/data"
    CACHE PATH "Optional developer data (abc_labeled/, meshes/)")

find_package(CGAL 5.5 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(TBB QUIET)
include(CGAL_Eigen3_support)
if(TBB_FOUND)
  include(CGAL_TBB_support)
endif()

# The header-only library.
add_library(Feature_curves INTERFACE)
add_library(Feature_curves::Feature_curves ALIAS Feature_curves)
target_include_directories(Feature_curves INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_compile_features(Feature_curves INTERFACE cxx_std_17)
target_link_libraries(Feature_curves INTERFACE CGAL::CGAL CGAL::Eigen3_support)
if(TARGET CGAL::TBB_support)
  target_link_libraries(Feature_curves INTERFACE CGAL::TBB_support)
endif()

if(FEATURE_CURVES_BUILD_TESTS)
  enable_testing()
endif()
add_subdirectory(tools/feature_curves)
if(FEATURE_CURVES_BUILD_EXAMPLES)
  add_subdirectory(examples/Feature_curves)
endif()
if(FEATURE_CURVES_BUILD_TESTS)
  add_subdirectory(test/Feature_curves)
endif()
# The accuracy evaluation serves both the benchmarks and a quick regression
# test; the speed benchmarks (Google Benchmark) only with the option.
if(FEATURE_CURVES_BUILD_BENCHMARKS OR FEATURE_CURVES_BUILD_TESTS)
  add_subdirectory(benchmark/Feature_curves)
endif()
