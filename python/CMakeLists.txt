# The Python module feature_curves: a package whose C++ core _core is built
# with pybind11 (Debian's pybind11-dev) for the interpreter that the top-level
# CMakeLists.txt found (Debian's /usr/bin/python3 by default).
#   build/python/feature_curves/    the package, importable from the build tree
#                                   (PYTHONPATH=build/python), as the tests do
#   cmake --install build           puts it into that interpreter's site-packages
#                                   under the prefix (component Feature_curves_python)
if(NOT pybind11_FOUND)
  message(FATAL_ERROR "FEATURE_CURVES_BUILD_PYTHON needs pybind11 and the Python headers "
                      "(Debian: pybind11-dev python3-dev, which scripts/setup.sh installs)")
endif()
find_package(Threads REQUIRED)

set(package_dir ${CMAKE_CURRENT_BINARY_DIR}/feature_curves)
# NO_EXTRAS: no link-time optimisation, so that the module's code is compiled
# as the C++ programs' is (and links in seconds).
# src/library.cpp alone instantiates the detection (see src/library.h), and
# src/parametric.cpp the fitter; the others hold the bindings.
pybind11_add_module(feature_curves_python MODULE NO_EXTRAS
  src/library.cpp src/parametric.cpp src/io.cpp src/module.cpp src/parameters.cpp src/arrays.cpp src/detect.cpp
  src/phases.cpp)
set_target_properties(feature_curves_python PROPERTIES OUTPUT_NAME _core LIBRARY_OUTPUT_DIRECTORY ${package_dir})
# The tool's readers and writers serve read_points() and Network.write().
target_include_directories(feature_curves_python PRIVATE ${PROJECT_SOURCE_DIR}/tools/feature_curves)
target_link_libraries(feature_curves_python PRIVATE Feature_curves::Feature_curves Threads::Threads)
target_compile_definitions(feature_curves_python PRIVATE FEATURE_CURVES_VERSION="${PROJECT_VERSION}")

# The pure-Python part beside the module, and the type stubs generated from
# the module's table of keywords (tools/make_stub.py).
set(python_sources ${CMAKE_CURRENT_SOURCE_DIR}/feature_curves/__init__.py
                   ${CMAKE_CURRENT_SOURCE_DIR}/feature_curves/_results.py
                   ${CMAKE_CURRENT_SOURCE_DIR}/feature_curves/_api.py
                   ${CMAKE_CURRENT_SOURCE_DIR}/feature_curves/py.typed)
set(stub_template ${CMAKE_CURRENT_SOURCE_DIR}/feature_curves/__init__.pyi.in)
add_custom_command(TARGET feature_curves_python POST_BUILD
  COMMAND ${CMAKE_COMMAND} -E copy_if_different ${python_sources} ${package_dir}
  COMMAND ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tools/make_stub.py
          ${CMAKE_CURRENT_BINARY_DIR} ${stub_template} ${package_dir}/__init__.pyi
  COMMENT "Python package feature_curves in ${package_dir}" VERBATIM)
# Rebuild when a Python file or the template changes.
set_property(TARGET feature_curves_python APPEND PROPERTY LINK_DEPENDS ${python_sources} ${stub_template}
             ${CMAKE_CURRENT_SOURCE_DIR}/tools/make_stub.py)

# Installation into the interpreter's site-packages under the prefix: the
# folder of site.getsitepackages() that lies under it (Debian: dist-packages),
# else sysconfig's platlib for that prefix.
if(NOT FEATURE_CURVES_PYTHON_INSTALL_DIR)
  execute_process(
    COMMAND ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tools/site_packages.py ${CMAKE_INSTALL_PREFIX}
    OUTPUT_VARIABLE site_packages OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE status)
  # relative to the prefix, so that cmake --install --prefix moves it along
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "cannot ask ${Python_EXECUTABLE} for its site-packages")
  endif()
  set(FEATURE_CURVES_PYTHON_INSTALL_DIR ${site_packages})
endif()
install(TARGETS feature_curves_python LIBRARY DESTINATION ${FEATURE_CURVES_PYTHON_INSTALL_DIR}/feature_curves
        COMPONENT Feature_curves_python)
install(FILES ${python_sources} ${package_dir}/__init__.pyi
        DESTINATION ${FEATURE_CURVES_PYTHON_INSTALL_DIR}/feature_curves COMPONENT Feature_curves_python)

if(NOT FEATURE_CURVES_BUILD_TESTS)
  return()
endif()

# The C++ reference of the bit-identity tests: detect_feature_curves() and
# fit_parametric_curves() on a file of points, every number written exactly.
add_executable(feature_curves_python_reference tests/reference.cpp)
target_include_directories(feature_curves_python_reference PRIVATE ${PROJECT_SOURCE_DIR}/tools/feature_curves)
target_link_libraries(feature_curves_python_reference PRIVATE Feature_curves::Feature_curves)

# pytest with the interpreter of the module (python/tests; Debian's python3-pytest).
add_test(NAME python_tests
         COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider -rs ${CMAKE_CURRENT_SOURCE_DIR}/tests)
set_tests_properties(python_tests PROPERTIES TIMEOUT 900
  ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};PYTHONDONTWRITEBYTECODE=1;FEATURE_CURVES_REFERENCE=$<TARGET_FILE:feature_curves_python_reference>;FEATURE_CURVES_TOOL=$<TARGET_FILE:feature_curves>;FEATURE_CURVES_MODELS_DIR=${FEATURE_CURVES_MODELS_DIR};FEATURE_CURVES_PYTHON_WORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/test_output;FEATURE_CURVES_DOC_DIR=${PROJECT_SOURCE_DIR}/doc/Feature_curves;FEATURE_CURVES_PYTHON_EXAMPLES=${CMAKE_CURRENT_SOURCE_DIR}/examples")

# cmake --install of the component into a temporary prefix, then an import of
# the installed package alone (PYTHONPATH at the folder it went to).
add_test(NAME python_install
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DPREFIX=${CMAKE_CURRENT_BINARY_DIR}/install_test
                 -DPYTHON=${Python_EXECUTABLE}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/tests/install_and_import.cmake)
set_tests_properties(python_install PROPERTIES TIMEOUT 300)
