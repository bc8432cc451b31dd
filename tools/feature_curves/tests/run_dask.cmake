# Runs the Dask driver on a local cluster of 2 worker processes
# (cmake -DPYTHON=python3 -DDRIVER=feature_curves_dask.py -DTOOL=feature_curves
#  -DINPUT=in.xyz -DTILE_POINTS=N -DFOLDER=tiles -DOUTPUT=out.polylines.txt
#  -DREFERENCE=ref.polylines.txt [-DKILL=STEP:TILE] -P run_dask.cmake):
# its curves must be REFERENCE's (the single-process --tiles run), byte for
# byte, and the tile folder gone.  With KILL, the worker that first runs that
# step on that tile dies (the driver's fault injection): the tile must be run
# again elsewhere, with the same curves.
file(REMOVE_RECURSE ${FOLDER})
file(REMOVE ${OUTPUT})
set(marker ${OUTPUT}.killed)
file(REMOVE ${marker})
set(environment "")
if(KILL)
  set(environment ${CMAKE_COMMAND} -E env FEATURE_CURVES_DASK_KILL=${KILL}:${marker})
endif()
execute_process(COMMAND ${environment} ${PYTHON} ${DRIVER} ${INPUT} -o ${OUTPUT} --tile-dir ${FOLDER}
                        --local-workers 2 --tile-points ${TILE_POINTS} --tool ${TOOL}
                RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "the driver failed (${status}):\n${out}\n${err}")
endif()
if(KILL AND NOT EXISTS ${marker})
  message(FATAL_ERROR "no worker was killed: the test shows nothing")
endif()
file(READ ${OUTPUT} curves)
file(READ ${REFERENCE} reference)
if(curves STREQUAL "" OR NOT curves STREQUAL reference)
  message(FATAL_ERROR "the curves of the cluster (${OUTPUT}) are not those of --tiles (${REFERENCE})\n${out}\n${err}")
endif()
if(EXISTS ${FOLDER})
  message(FATAL_ERROR "the tile folder ${FOLDER} is left")
endif()
message(STATUS "${out}")
