add_executable(feature_curves main.cpp)
target_link_libraries(feature_curves PRIVATE Feature_curves::Feature_curves)
install(TARGETS feature_curves RUNTIME DESTINATION bin)

if(NOT FEATURE_CURVES_BUILD_TESTS)
  return()
endif()

# End-to-end runs of the tool on small generated files.  The data goes to the
# build tree at configure time: the six faces of the cube [-20, 20]^3 sampled on
# a 20 x 20 grid of cell centres (2400 distinct points, 12 convex edges), in
# every input format, plus malformed files.
set(data ${CMAKE_CURRENT_BINARY_DIR}/test_data)
file(MAKE_DIRECTORY ${data})
set(xyz "# the cube [-20, 20]^3\n\n")
set(pwn "")
set(obj "# the cube [-20, 20]^3, vertices only\n")
set(count 0)
foreach(axis 0 1 2)
  foreach(side -20 20)
    if(side LESS 0)
      set(normal -1)
    else()
      set(normal 1)
    endif()
    foreach(i RANGE 19)
      math(EXPR a "2 * ${i} - 19")
      foreach(j RANGE 19)
        math(EXPR b "2 * ${j} - 19")
        if(axis EQUAL 0)
          set(p "${side} ${a} ${b}")
          set(n "${normal} 0 0")
        elseif(axis EQUAL 1)
          set(p "${a} ${side} ${b}")
          set(n "0 ${normal} 0")
        else()
          set(p "${a} ${b} ${side}")
          set(n "0 0 ${normal}")
        endif()
        string(APPEND xyz "${p} extra columns\n")
        string(APPEND pwn "${p} ${n}\n")
        string(APPEND obj "v ${p}\n")
        math(EXPR count "${count} + 1")
      endforeach()
    endforeach()
  endforeach()
endforeach()
file(WRITE ${data}/cube.xyz "${xyz}")
file(WRITE ${data}/cube.pwn "${pwn}")
file(WRITE ${data}/cube.obj "${obj}f 1 2 3\n")
file(WRITE ${data}/cube.ply "ply\nformat ascii 1.0\nelement vertex ${count}\nproperty double x\n"
     "property double y\nproperty double z\nproperty double nx\nproperty double ny\n"
     "property double nz\nend_header\n${pwn}")
string(REPLACE " extra columns" "" off "${xyz}")
string(REPLACE "# the cube [-20, 20]^3\n\n" "OFF\n${count} 0 0\n" off "${off}")
file(WRITE ${data}/cube.off "${off}")
file(WRITE ${data}/malformed.xyz "0 0 0\n1 0 0\n\n1 x 0\n")
file(WRITE ${data}/empty.xyz "# nothing\n")
file(WRITE ${data}/truncated.off "OFF\n10 0 0\n0 0 0\n1 0 0\n")
file(WRITE ${data}/cube.cfg "# the thesis' configuration\nfile = ${data}/cube.xyz\n kappa=2.5 \n"
     "upper_bound = 0.02\nlower_bound=-0.02\nheuristic=pca\njoin_tees = false\n"
     "ground_truth = cube_labels.txt\n")
file(WRITE ${data}/unknown_key.cfg "kappa = 2\n\nradius_of_doom = 3\n")

# Runs the command after "--" and checks its exit status (EXPECTED_STATUS), that
# stdout + stderr match EXPECTED_OUTPUT, that a failure prints exactly one line
# on stderr, and that the files of EXISTING_FILES exist and those of
# ABSENT_FILES ('|'-separated) do not.
set(check_script ${CMAKE_CURRENT_BINARY_DIR}/run_and_check.cmake)
file(WRITE ${check_script} [=[
set(command "")
set(after FALSE)
math(EXPR last "${CMAKE_ARGC} - 1")
foreach(i RANGE ${last})
  if(after)
    list(APPEND command "${CMAKE_ARGV${i}}")
  elseif(CMAKE_ARGV${i} STREQUAL "--")
    set(after TRUE)
  endif()
endforeach()
string(REPLACE "|" ";" EXISTING_FILES "${EXISTING_FILES}")
string(REPLACE "|" ";" ABSENT_FILES "${ABSENT_FILES}")
foreach(f ${EXISTING_FILES} ${ABSENT_FILES})
  file(REMOVE ${f})
endforeach()
execute_process(COMMAND ${command} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
string(REPLACE ";" " " shown "${command}")
set(report "command: ${shown}\nstdout:\n${out}\nstderr:\n${err}")
if(NOT status STREQUAL EXPECTED_STATUS)
  message(FATAL_ERROR "exit status ${status}, expected ${EXPECTED_STATUS}\n${report}")
endif()
if(DEFINED EXPECTED_OUTPUT AND NOT "${out}${err}" MATCHES "${EXPECTED_OUTPUT}")
  message(FATAL_ERROR "the output does not match '${EXPECTED_OUTPUT}'\n${report}")
endif()
if(NOT status EQUAL 0 AND NOT err MATCHES "^feature_curves: error: [^\n]*\n$")
  message(FATAL_ERROR "a failure must print one line 'feature_curves: error: ...' on stderr\n${report}")
endif()
foreach(f ${EXISTING_FILES})
  if(NOT EXISTS ${f})
    message(FATAL_ERROR "${f} was not written\n${report}")
  endif()
endforeach()
foreach(f ${ABSENT_FILES})
  if(EXISTS ${f})
    message(FATAL_ERROR "${f} should not exist after a failure\n${report}")
  endif()
endforeach()
]=])

# feature_curves_cli_test(NAME STATUS REGEX [EXISTING files...] [ABSENT files...] ARGS args...)
function(feature_curves_cli_test name status regex)
  cmake_parse_arguments(PARSE_ARGV 3 arg "" "" "EXISTING;ABSENT;ARGS")
  string(REPLACE ";" "|" existing "${arg_EXISTING}")
  string(REPLACE ";" "|" absent "${arg_ABSENT}")
  add_test(NAME feature_curves_cli_${name}
           COMMAND ${CMAKE_COMMAND} -DEXPECTED_STATUS=${status} "-DEXPECTED_OUTPUT=${regex}"
                   "-DEXISTING_FILES=${existing}" "-DABSENT_FILES=${absent}"
                   -P ${check_script} -- $<TARGET_FILE:feature_curves> ${arg_ARGS}
           WORKING_DIRECTORY ${data})
  set_tests_properties(feature_curves_cli_${name} PROPERTIES TIMEOUT 120)
endfunction()

set(out ${CMAKE_CURRENT_BINARY_DIR}/test_output)
file(MAKE_DIRECTORY ${out})
set(cube_curves "curves +[1-9][0-9]* polylines \\([1-9][0-9]* ridges, 0 valleys\\)")

feature_curves_cli_test(help 0 "--neighbors.*--min-length.*--no-join-tees.*Exit status" ARGS --help)
foreach(format xyz pwn ply off obj)
  feature_curves_cli_test(${format} 0 "${count} points.*phase 4.*${cube_curves}"
    EXISTING ${out}/cube_${format}.polylines.txt
    ARGS cube.${format} -o ${out}/cube_${format}.polylines.txt)
endforeach()
feature_curves_cli_test(types 0 "${cube_curves}.*wrote +.*cube.types"
  EXISTING ${out}/cube_types.polylines.txt ${out}/cube.types
  ARGS cube.xyz -o ${out}/cube_types.polylines.txt --types ${out}/cube.types)
feature_curves_cli_test(sequential_incremental 0 "${cube_curves}"
  ARGS cube.pwn -o ${out}/cube_incremental.polylines.txt --sequential --heuristic incremental
       --neighbors 30 --radius 5 --sigma 0.5 --delta 7 --xi 25 --max-gap 15 --min-length 10)
feature_curves_cli_test(all_parameters 0 "omega 5,.*ridge threshold 0.05, valley threshold -0.05"
  ARGS cube.xyz -o ${out}/cube_parameters.polylines.txt --radius=5 --ridge-threshold 0.05
       --valley-threshold -0.05 --ellipsoid-ratio 0.3 --gap-cone-angle 20 --correlation-threshold 0.7
       --correlation-radius 7 --degree-fitting 3 --degree-monge 2 --kappa 3 --no-join-tees)
feature_curves_cli_test(config 0 "ridge threshold 0.03,.*${cube_curves}.*ground_truth is ignored"
  EXISTING ${out}/cube_config.polylines.txt
  ARGS --config cube.cfg -o ${out}/cube_config.polylines.txt --upper-bound 0.03)

feature_curves_cli_test(missing_input 2 "'missing.xyz': no such file"
  ABSENT ${out}/missing.polylines.txt ARGS missing.xyz -o ${out}/missing.polylines.txt)
feature_curves_cli_test(malformed_xyz 2 "'malformed.xyz', line 4: value 2 'x' is not a number"
  ABSENT ${out}/malformed.polylines.txt ARGS malformed.xyz -o ${out}/malformed.polylines.txt)
feature_curves_cli_test(truncated_off 2 "declares 10 vertices but 2 could be read"
  ARGS truncated.off -o ${out}/x.polylines.txt)
feature_curves_cli_test(empty_xyz 2 "contains no points" ARGS empty.xyz -o ${out}/empty.polylines.txt)
feature_curves_cli_test(unknown_extension 2 "unknown file type '.cfg'" ARGS cube.cfg -o ${out}/x.polylines.txt)
feature_curves_cli_test(unknown_option 1 "unknown option '--frobnicate'"
  ARGS cube.xyz -o ${out}/x.polylines.txt --frobnicate)
feature_curves_cli_test(missing_value 1 "option --kappa needs a value" ARGS cube.xyz -o ${out}/x.polylines.txt --kappa)
feature_curves_cli_test(malformed_number 1 "option --kappa: '3x' is not a number"
  ARGS cube.xyz -o ${out}/x.polylines.txt --kappa 3x)
feature_curves_cli_test(overflowing_number 1 "option --radius: '1e400' is out of range"
  ARGS cube.xyz -o ${out}/x.polylines.txt --radius 1e400)
feature_curves_cli_test(bad_heuristic 1 "'sphere' is not a heuristic"
  ARGS cube.xyz -o ${out}/x.polylines.txt --heuristic sphere)
feature_curves_cli_test(missing_output 1 "missing -o" ARGS cube.xyz)
feature_curves_cli_test(unknown_config_key 1 "unknown_key.cfg, line 3: unknown key 'radius_of_doom'"
  ARGS --config unknown_key.cfg cube.xyz -o ${out}/x.polylines.txt)
feature_curves_cli_test(missing_config 1 "cannot read the configuration file 'missing.cfg'"
  ARGS --config missing.cfg cube.xyz -o ${out}/x.polylines.txt)
feature_curves_cli_test(negative_kappa 3 "neighbor_radius_factor must be positive.*option --kappa"
  ABSENT ${out}/refused.polylines.txt ${out}/refused.types
  ARGS cube.xyz -o ${out}/refused.polylines.txt --types ${out}/refused.types --kappa -1)
feature_curves_cli_test(sigma_out_of_range 3 "correlation_threshold must be in \\[0, 1\\]"
  ARGS cube.xyz -o ${out}/x.polylines.txt --sigma 2)
feature_curves_cli_test(too_few_neighbors 3 "number_of_neighbors must be an integer"
  ARGS cube.xyz -o ${out}/x.polylines.txt --neighbors 3)
feature_curves_cli_test(unwritable_output 4 "cannot write"
  ARGS cube.xyz -o ${out}/no_such_folder/x.polylines.txt)
