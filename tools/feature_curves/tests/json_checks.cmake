# What the JSON checks share: reading FILE into `text`, the problems found
# (listed in `problems` by problem()), and access to the values of `text` by
# path with CMake's JSON parser (string(JSON), CMake 3.19).  Included by
# check_parametric_json.cmake and check_graph_json.cmake.
if(NOT DEFINED FILE OR NOT EXISTS "${FILE}")
  message(FATAL_ERROR "${CMAKE_CURRENT_LIST_FILE}: no file '${FILE}'")
endif()
file(READ "${FILE}" text)
set(problems "")

# string(JSON MODE) at a path, or a FATAL_ERROR naming the path.
function(json_query out mode)
  string(JSON value ERROR_VARIABLE error ${mode} "${text}" ${ARGN})
  if(error)
    string(REPLACE ";" "." where "${ARGN}")
    message(FATAL_ERROR "${FILE}: ${where}: ${error}")
  endif()
  set(${out} "${value}" PARENT_SCOPE)
endfunction()

# The value at a path.
function(json_get out)
  json_query(value GET ${ARGN})
  set(${out} "${value}" PARENT_SCOPE)
endfunction()

function(json_type out)
  string(JSON value ERROR_VARIABLE error TYPE "${text}" ${ARGN})
  if(error)
    set(value "MISSING")
  endif()
  set(${out} "${value}" PARENT_SCOPE)
endfunction()

# The length of the array or object at a path.
function(json_length out)
  json_query(value LENGTH ${ARGN})
  set(${out} "${value}" PARENT_SCOPE)
endfunction()

macro(problem message)
  list(APPEND problems "${message}")
endmacro()

# For each EXPECTED:found pair, a problem when the variable EXPECTED (an
# expected count given to the script) is defined and differs from `found`.
macro(check_counts)
  foreach(check ${ARGN})
    string(REPLACE ":" ";" pair "${check}")
    list(GET pair 0 expected)
    list(GET pair 1 found)
    if(DEFINED ${expected} AND NOT ${found} EQUAL ${expected})
      string(TOLOWER "${expected}" what)
      problem("${what}: ${${found}}, expected ${${expected}}")
    endif()
  endforeach()
endmacro()

# Ends the check: a FATAL_ERROR listing the problems, if any.
macro(report_problems)
  if(problems)
    string(REPLACE ";" "\n  " shown "${problems}")
    message(FATAL_ERROR "${FILE}:\n  ${shown}")
  endif()
endmacro()
