find_package(GTest REQUIRED)
include(GoogleTest)

# One executable per test file (one file per public header).
file(GLOB FEATURE_CURVES_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(source ${FEATURE_CURVES_TEST_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/support)
  target_link_libraries(${name} PRIVATE Feature_curves::Feature_curves GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE
    FEATURE_CURVES_MODELS_DIR="${FEATURE_CURVES_MODELS_DIR}"
    FEATURE_CURVES_SHARED_DATA_DIR="${FEATURE_CURVES_SHARED_DATA_DIR}"
    FEATURE_CURVES_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
endforeach()
