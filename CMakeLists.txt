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

include(GNUInstallDirs)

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

# Installation: `cmake --install` puts the headers under include/, the tool
# under bin/, and a package configuration under lib/cmake/Feature_curves/, so
# that another project does find_package(Feature_curves) and links the one
# target Feature_curves::Feature_curves, which brings CGAL, Eigen and TBB.
# Components: Feature_curves_development (headers, configuration), Feature_curves_tool.
include(CMakePackageConfigHelpers)
set(FEATURE_CURVES_CGAL_MINIMUM 5.5)
set(FEATURE_CURVES_EIGEN_MINIMUM 3.3)
if(TARGET CGAL::TBB_support)
  set(FEATURE_CURVES_WITH_TBB ON)
else()
  set(FEATURE_CURVES_WITH_TBB OFF)
endif()
set(FEATURE_CURVES_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/Feature_curves)
install(DIRECTORY include/CGAL DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
        COMPONENT Feature_curves_development FILES_MATCHING PATTERN "*.h")
install(TARGETS Feature_curves EXPORT Feature_curvesTargets COMPONENT Feature_curves_development)
install(EXPORT Feature_curvesTargets NAMESPACE Feature_curves:: DESTINATION ${FEATURE_CURVES_CMAKE_DIR}
        COMPONENT Feature_curves_development)
configure_package_config_file(cmake/Feature_curvesConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/Feature_curvesConfig.cmake
  INSTALL_DESTINATION ${FEATURE_CURVES_CMAKE_DIR}
  PATH_VARS CMAKE_INSTALL_INCLUDEDIR)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/Feature_curvesConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/Feature_curvesConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/Feature_curvesConfigVersion.cmake
        DESTINATION ${FEATURE_CURVES_CMAKE_DIR} COMPONENT Feature_curves_development)

if(FEATURE_CURVES_BUILD_TESTS)
  enable_testing()
  # Packaging: install the development component into a temporary prefix, then
  # configure, build and run test/Feature_curves/consumer against it.
  add_test(NAME feature_curves_install_and_consume
           COMMAND ${CMAKE_COMMAND}
                   -DBUILD_DIR=${CMAKE_BINARY_DIR}
                   -DCONSUMER_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/test/Feature_curves/consumer
                   -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer_test
                   -DGENERATOR=${CMAKE_GENERATOR}
                   -DCGAL_DIR=${CGAL_DIR} -DEigen3_DIR=${Eigen3_DIR} -DTBB_DIR=${TBB_DIR}
                   -DEXPECTED_WITH_TBB=${FEATURE_CURVES_WITH_TBB}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/test/Feature_curves/consumer/install_and_consume.cmake)
  set_tests_properties(feature_curves_install_and_consume PROPERTIES TIMEOUT 600)
endif()
add_subdirectory(tools/feature_curves)
if(FEATURE_CURVES_BUILD_EXAMPLES)
  add_subdirectory(examples/Feature_curves)
endif()
if(FEATURE_CURVES_BUILD_TESTS)
  add_subdirectory(test/Feature_curves)
endif()
# The Python module feature_curves (python/, pybind11): on by default when
# pybind11 and the headers of Debian's interpreter /usr/bin/python3 (where
# numpy, pytest and Open3D are) are found; another with -DPython_EXECUTABLE=.
if(NOT Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The interpreter of the Python module")
endif()
set(PYTHON_EXECUTABLE ${Python_EXECUTABLE} CACHE FILEPATH "The interpreter of the Python module (pybind11's name)")
find_package(Python 3.7 QUIET COMPONENTS Interpreter Development.Module)
if(Python_FOUND)
  find_package(pybind11 CONFIG QUIET)
endif()
# Not by default under sanitizers (scripts/sanitize.sh): an instrumented module
# cannot be loaded into the uninstrumented interpreter.
string(TOUPPER "${CMAKE_BUILD_TYPE}" build_type)
set(python_default ${pybind11_FOUND})
if("${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${build_type}}" MATCHES "-fsanitize")
  set(python_default OFF)
endif()
option(FEATURE_CURVES_BUILD_PYTHON "Build the Python module feature_curves (pybind11)" ${python_default})
if(FEATURE_CURVES_BUILD_PYTHON)
  add_subdirectory(python)
endif()
# The reference manual (Doxygen), and the test that fails on any warning.
add_subdirectory(doc/Feature_curves)
# The accuracy evaluation serves both the benchmarks and a quick regression
# test; the speed benchmarks (Google Benchmark) only with the option.
if(FEATURE_CURVES_BUILD_BENCHMARKS OR FEATURE_CURVES_BUILD_TESTS)
  add_subdirectory(benchmark/Feature_curves)
endif()
