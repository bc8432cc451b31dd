# Installs the component Feature_curves_python of BUILD_DIR into PREFIX, then
# imports the installed package with PYTHON, the build tree out of the path,
# and checks that the module came from PREFIX and detects the corners of a cube.
foreach(v BUILD_DIR PREFIX PYTHON)
  if(NOT ${v})
    message(FATAL_ERROR "${v} is not set")
  endif()
endforeach()
file(REMOVE_RECURSE ${PREFIX})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${PREFIX} --component Feature_curves_python
                RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "cmake --install failed:\n${out}\n${err}")
endif()
file(GLOB_RECURSE modules ${PREFIX}/_core*.so)
list(LENGTH modules count)
if(NOT count EQUAL 1)
  message(FATAL_ERROR "expected one installed feature_curves/_core*.so under ${PREFIX}, found: ${modules}")
endif()
get_filename_component(package ${modules} DIRECTORY)
get_filename_component(site ${package} DIRECTORY)
get_filename_component(name ${package} NAME)
if(NOT name STREQUAL "feature_curves")
  message(FATAL_ERROR "the module is installed in ${package}, not in a folder feature_curves")
endif()
foreach(file __init__.py __init__.pyi py.typed)
  if(NOT EXISTS ${package}/${file})
    message(FATAL_ERROR "${file} is not installed in ${package}")
  endif()
endforeach()
set(check [=[
import sys, numpy as np, feature_curves as fc
assert fc.__file__.startswith(sys.argv[1]), fc.__file__
g = np.linspace(-1, 1, 21)
a, b = [x.ravel() for x in np.meshgrid(g, g)]
faces = [np.c_[s * np.ones_like(a), a, b][:, np.roll([0, 1, 2], k)] for k in range(3) for s in (-1, 1)]
net = fc.detect(np.unique(np.vstack(faces), axis=0))
print(len(net.polylines), len(net.junctions))
]=])
# From PREFIX: python -c puts the working folder first on the path.
execute_process(COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${site} ${PYTHON} -c "${check}" ${site} WORKING_DIRECTORY ${PREFIX}
                RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT status EQUAL 0 OR NOT out STREQUAL "12 8\n")
  message(FATAL_ERROR "the installed package failed (${status}): ${out}\n${err}")
endif()
message(STATUS "installed in ${site}: ${out}")
