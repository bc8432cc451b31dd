find_package(PNG REQUIRED)
find_package(Threads REQUIRED)

add_executable(feature_curves main.cpp)
target_link_libraries(feature_curves PRIVATE Feature_curves::Feature_curves PNG::PNG Threads::Threads)
target_compile_definitions(feature_curves PRIVATE FEATURE_CURVES_VERSION="${PROJECT_VERSION}")
install(TARGETS feature_curves RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# The end-to-end and unit tests of the tool live beside it, in tests/.
if(FEATURE_CURVES_BUILD_TESTS)
  add_subdirectory(tests)
endif()
