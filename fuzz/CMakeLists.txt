# Fuzz targets (libFuzzer) for every parser that the project owns and for the
# point-set readers behind the command-line tool, plus one that feeds small
# hostile clouds to the whole pipeline.  A separate project, built with clang:
#   CXX=clang++ cmake -S fuzz -B build-fuzz && cmake --build build-fuzz
# scripts/fuzz.sh does that and runs every target; see fuzz/README.md.
cmake_minimum_required(VERSION 3.16)
project(Feature_curves_fuzz LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "libFuzzer needs clang: configure with CXX=clang++")
endif()

find_package(CGAL 5.5 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
include(CGAL_Eigen3_support)

set(repository ${CMAKE_CURRENT_SOURCE_DIR}/..)
# -O1 -g: fast enough to fuzz, precise reports.  Every sanitizer report aborts.
set(fuzz_flags -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer -O1 -g)

function(feature_curves_fuzz_target name)
  add_executable(${name} ${name}.cpp)
  target_include_directories(${name} PRIVATE ${repository}/include ${repository}/tools/feature_curves)
  target_compile_options(${name} PRIVATE ${fuzz_flags})
  target_link_options(${name} PRIVATE ${fuzz_flags})
  target_link_libraries(${name} PRIVATE CGAL::CGAL ${ARGN})
endfunction()

feature_curves_fuzz_target(fuzz_read_polylines)
feature_curves_fuzz_target(fuzz_configuration)
feature_curves_fuzz_target(fuzz_command_line)
feature_curves_fuzz_target(fuzz_point_readers)
feature_curves_fuzz_target(fuzz_detect CGAL::Eigen3_support)
