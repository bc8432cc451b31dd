# Each example is a complete program and the source of the manual's snippets.
file(GLOB FEATURE_CURVES_EXAMPLE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(source ${FEATURE_CURVES_EXAMPLE_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE Feature_curves::Feature_curves)
  target_compile_definitions(${name} PRIVATE FEATURE_CURVES_MODELS_DIR="${FEATURE_CURVES_MODELS_DIR}")
endforeach()
