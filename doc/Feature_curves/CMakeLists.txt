# The reference manual, built by Doxygen (Debian's doxygen, installed by
# scripts/setup.sh):
#   cmake --build build --target Feature_curves_doc   ->  build/doc/Feature_curves/html/index.html
# and the test feature_curves_doxygen, which builds it and fails on any warning;
# then feature_curves_manual_check (check_manual.py) checks what it shows.
# The command lines that the manual shows come from make_images.sh, which
# renders its pictures and writes the numbers the pages quote (figures.md):
# the test feature_curves_manual_commands runs it (into the build tree) so
# that they keep working, and feature_curves_figures compares its output with
# what is committed.
set(models_for_images bunny00.off armadillo.off fandisk.off)
set(have_models TRUE)
foreach(model ${models_for_images})
  if(NOT EXISTS ${FEATURE_CURVES_MODELS_DIR}/${model})
    set(have_models FALSE)
  endif()
endforeach()
find_program(FEATURE_CURVES_BASH bash)
find_package(PNG QUIET)
if(FEATURE_CURVES_BUILD_TESTS AND FEATURE_CURVES_BUILD_EXAMPLES AND have_models AND FEATURE_CURVES_BASH AND PNG_FOUND)
  add_test(NAME feature_curves_manual_commands
           COMMAND ${FEATURE_CURVES_BASH} ${CMAKE_CURRENT_SOURCE_DIR}/make_images.sh
                   ${CMAKE_CURRENT_BINARY_DIR}/images ${CMAKE_BINARY_DIR} ${FEATURE_CURVES_MODELS_DIR})
  set_tests_properties(feature_curves_manual_commands PROPERTIES TIMEOUT 300 FIXTURES_SETUP feature_curves_fresh_figures)

  # The pictures and the numbers that the pages quote (figures.md) must be
  # those of that fresh run: compare_images tolerates the slack of another
  # machine, figures.md only the measured seconds.
  add_executable(compare_images compare_images.cpp)
  target_link_libraries(compare_images PRIVATE PNG::PNG)
  add_test(NAME feature_curves_figures
           COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR} -DFRESH_DIR=${CMAKE_CURRENT_BINARY_DIR}/images
                   -DCOMPARE=$<TARGET_FILE:compare_images> -P ${CMAKE_CURRENT_SOURCE_DIR}/check_figures.cmake)
  set_tests_properties(feature_curves_figures PROPERTIES TIMEOUT 120 FIXTURES_REQUIRED feature_curves_fresh_figures)
elseif(FEATURE_CURVES_BUILD_TESTS)
  message(STATUS "Feature_curves: the models, bash or libpng are missing, "
                 "tests feature_curves_manual_commands and feature_curves_figures skipped")
endif()

find_package(Doxygen QUIET)
if(NOT DOXYGEN_EXECUTABLE)
  message(STATUS "Feature_curves: doxygen not found (scripts/setup.sh installs it): "
                 "no target Feature_curves_doc, test feature_curves_doxygen skipped")
  return()
endif()

set(run_doxygen ${CMAKE_COMMAND} -DDOXYGEN=${DOXYGEN_EXECUTABLE} -DDOC_DIR=${CMAKE_CURRENT_SOURCE_DIR}
                -DOUTPUT_DIR=${CMAKE_CURRENT_BINARY_DIR} -DVERSION=${PROJECT_VERSION}
                -P ${CMAKE_CURRENT_SOURCE_DIR}/run_doxygen.cmake)
add_custom_target(Feature_curves_doc COMMAND ${run_doxygen} VERBATIM
                  COMMENT "Building the reference manual in ${CMAKE_CURRENT_BINARY_DIR}/html")

if(FEATURE_CURVES_BUILD_TESTS)
  add_test(NAME feature_curves_doxygen COMMAND ${run_doxygen})
  set_tests_properties(feature_curves_doxygen PROPERTIES TIMEOUT 300 FIXTURES_SETUP feature_curves_manual_xml)

  # The manual shows what its text says: excerpts, signatures, the reference's
  # declarations and named-parameter tables, the licence lines
  # (check_manual.py), on the XML that feature_curves_doxygen writes.
  find_package(Python3 COMPONENTS Interpreter QUIET)
  get_target_property(cgal_includes CGAL::CGAL INTERFACE_INCLUDE_DIRECTORIES)
  find_file(FEATURE_CURVES_CGAL_PARAMETERS_INTERFACE CGAL/STL_Extension/internal/parameters_interface.h
            HINTS ${cgal_includes} ${CGAL_INCLUDE_DIRS} PATHS /usr/include)
  if(Python3_Interpreter_FOUND AND FEATURE_CURVES_CGAL_PARAMETERS_INTERFACE)
    add_test(NAME feature_curves_manual_check
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_manual.py ${CMAKE_CURRENT_SOURCE_DIR}
                     ${CMAKE_CURRENT_BINARY_DIR}/xml ${FEATURE_CURVES_CGAL_PARAMETERS_INTERFACE})
    set_tests_properties(feature_curves_manual_check PROPERTIES TIMEOUT 120 FIXTURES_REQUIRED feature_curves_manual_xml)
  else()
    message(STATUS "Feature_curves: no python3 or no CGAL parameters_interface.h, test feature_curves_manual_check skipped")
  endif()
endif()
