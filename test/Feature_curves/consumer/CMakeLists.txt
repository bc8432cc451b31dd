# A tiny project that uses an installed Feature_curves as any CGAL package is
# used: find_package, then one target.  The test feature_curves_install_and_consume
# configures it with CMAKE_PREFIX_PATH pointing at a temporary installation.
cmake_minimum_required(VERSION 3.16)
project(Feature_curves_consumer LANGUAGES CXX)

# [Use]
find_package(Feature_curves 0.1 REQUIRED CONFIG)
add_executable(consumer consumer.cpp)
target_link_libraries(consumer PRIVATE Feature_curves::Feature_curves)
# [Use]

message(STATUS "Feature_curves ${Feature_curves_VERSION} found in ${Feature_curves_DIR}")
message(STATUS "Feature_curves headers in ${Feature_curves_INCLUDE_DIR}")
