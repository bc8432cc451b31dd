# Each example is a complete program and the source of the manual's snippets.
file(GLOB FEATURE_CURVES_EXAMPLE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(source ${FEATURE_CURVES_EXAMPLE_SOURCES})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE Feature_curves::Feature_curves)
  target_compile_definitions(${name} PRIVATE FEATURE_CURVES_MODELS_DIR="${FEATURE_CURVES_MODELS_DIR}")
endforeach()

# Every example runs as a test: each exits with a failure status when it finds
# nothing or cannot read or write its files.  Those on models run only where
# scripts/setup.sh has unpacked the models; they also refuse a missing model.
if(FEATURE_CURVES_BUILD_TESTS)
  set(model_of_bunny_feature_curves bunny00.off)
  set(model_of_armadillo_feature_curves armadillo.off)
  set(model_of_fandisk_feature_curves fandisk.off)
  set(model_of_fit_parametric_curves fandisk.off)
  set(model_of_feature_curves_point_maps fandisk.off)
  foreach(source ${FEATURE_CURVES_EXAMPLE_SOURCES})
    get_filename_component(name ${source} NAME_WE)
    set(model ${model_of_${name}})
    if(model AND NOT EXISTS ${FEATURE_CURVES_MODELS_DIR}/${model})
      message(STATUS "Feature_curves: ${FEATURE_CURVES_MODELS_DIR}/${model} is missing, test of ${name} skipped")
      continue()
    endif()
    add_test(NAME example_${name} COMMAND ${name} WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    set_tests_properties(example_${name} PROPERTIES TIMEOUT 300)
    if(model)
      add_test(NAME example_${name}_missing_model
               COMMAND ${name} ${CMAKE_CURRENT_BINARY_DIR}/no_such_model.off unused.polylines.txt
               WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
      set_tests_properties(example_${name}_missing_model PROPERTIES WILL_FAIL TRUE)
    endif()
  endforeach()

  # The tool passes every parameter it is not given at the library's default:
  # on fandisk it must write the very file that the example writes.
  if(TARGET feature_curves AND TEST example_fandisk_feature_curves)
    set_tests_properties(example_fandisk_feature_curves PROPERTIES FIXTURES_SETUP fandisk_example_output)
    add_test(NAME example_fandisk_feature_curves_cli
             COMMAND feature_curves ${FEATURE_CURVES_MODELS_DIR}/fandisk.off -o fandisk_cli.polylines.txt
             WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    set_tests_properties(example_fandisk_feature_curves_cli PROPERTIES FIXTURES_SETUP fandisk_cli_output)
    add_test(NAME example_fandisk_feature_curves_same_as_cli
             COMMAND ${CMAKE_COMMAND} -E compare_files fandisk.polylines.txt fandisk_cli.polylines.txt
             WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
    set_tests_properties(example_fandisk_feature_curves_same_as_cli PROPERTIES
                         FIXTURES_REQUIRED "fandisk_example_output;fandisk_cli_output")
  endif()
endif()
