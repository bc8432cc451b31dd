# The test feature_curves_figures (cmake -P): the numbers and pictures that
# the manual shows are those that make_images.sh produces now.
#   SOURCE_DIR  doc/Feature_curves, with the committed figures.md and images/
#   FRESH_DIR   where feature_curves_manual_commands ran make_images.sh
#   COMPARE     the compare_images program
# figures.md must equal the fresh one exactly, but for the measured seconds
# ("0.163 s"), which no two runs share; each committed picture must match its
# fresh rendering within compare_images' tolerance, and each fresh picture
# must be committed.  After a change of the results: run make_images.sh with
# no argument and commit what it writes.
cmake_minimum_required(VERSION 3.16)
foreach(v SOURCE_DIR FRESH_DIR COMPARE)
  if(NOT ${v})
    message(FATAL_ERROR "${v} is not set")
  endif()
endforeach()
set(problems "")

function(read_figures path result)
  if(NOT EXISTS ${path})
    set(${result} "(no file ${path})" PARENT_SCOPE)
    return()
  endif()
  file(READ ${path} text)
  string(REGEX REPLACE "[0-9]+\\.[0-9]+ s" "(seconds) s" text "${text}")
  set(${result} "${text}" PARENT_SCOPE)
endfunction()
read_figures(${SOURCE_DIR}/figures.md committed)
read_figures(${FRESH_DIR}/figures.md fresh)
if(NOT committed STREQUAL fresh)
  string(APPEND problems "doc/Feature_curves/figures.md is stale; committed:\n${committed}\nfresh (${FRESH_DIR}/figures.md):\n${fresh}\n")
endif()

file(GLOB committed_pictures RELATIVE ${SOURCE_DIR}/images ${SOURCE_DIR}/images/*.png)
file(GLOB fresh_pictures RELATIVE ${FRESH_DIR} ${FRESH_DIR}/*.png)
foreach(picture ${fresh_pictures})
  if(NOT picture IN_LIST committed_pictures)
    string(APPEND problems "make_images.sh draws ${picture}, which doc/Feature_curves/images does not hold\n")
  endif()
endforeach()
foreach(picture ${committed_pictures})
  if(NOT EXISTS ${FRESH_DIR}/${picture})
    string(APPEND problems "doc/Feature_curves/images/${picture}: make_images.sh does not draw it\n")
    continue()
  endif()
  execute_process(COMMAND ${COMPARE} ${SOURCE_DIR}/images/${picture} ${FRESH_DIR}/${picture}
                  RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  message(STATUS "${out}${err}")
  if(NOT status EQUAL 0)
    string(APPEND problems "${out}${err}")
  endif()
endforeach()

if(NOT problems STREQUAL "")
  message(FATAL_ERROR "the manual's figures differ from make_images.sh's (run it and commit what it writes):\n${problems}")
endif()
message(STATUS "figures.md and the pictures are those of make_images.sh")
