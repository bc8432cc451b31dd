# The tests of the feature_curves tool: end-to-end runs on small generated
# files (test_data.cmake writes them), checked by run_and_check.cmake and
# check_files.cmake, and the unit tests of its headers.
include(${CMAKE_CURRENT_SOURCE_DIR}/test_data.cmake)

# The checks of every end-to-end test (see the scripts for what they check).
set(check_script ${CMAKE_CURRENT_SOURCE_DIR}/run_and_check.cmake)
set(check_files_script ${CMAKE_CURRENT_SOURCE_DIR}/check_files.cmake)

# feature_curves_cli_test(NAME STATUS REGEX [EXISTING files...] [ABSENT files...]
#                         [PRESERVED files...] ARGS args...)
# runs the tool; every test also checks that no temporary file of the files it
# names is left.  The files of EXISTING can then be checked by
# feature_curves_file_test(NAME FILE REGEX...), which runs after it.
function(feature_curves_cli_test name status regex)
  cmake_parse_arguments(PARSE_ARGV 3 arg "" "" "EXISTING;ABSENT;PRESERVED;ARGS;ARGS_AS_IS")
  # ARGS_AS_IS: the whole command, for a tool run through another program.
  set(command $<TARGET_FILE:feature_curves> ${arg_ARGS})
  if(arg_ARGS_AS_IS)
    set(command ${arg_ARGS_AS_IS})
  endif()
  string(REPLACE ";" "|" existing "${arg_EXISTING}")
  string(REPLACE ";" "|" absent "${arg_ABSENT}")
  string(REPLACE ";" "|" preserved "${arg_PRESERVED}")
  add_test(NAME feature_curves_cli_${name}
           COMMAND ${CMAKE_COMMAND} -DEXPECTED_STATUS=${status} "-DEXPECTED_OUTPUT=${regex}"
                   "-DEXISTING_FILES=${existing}" "-DABSENT_FILES=${absent}" "-DPRESERVED_FILES=${preserved}"
                   -P ${check_script} -- ${command}
           WORKING_DIRECTORY ${data})
  set_tests_properties(feature_curves_cli_${name} PROPERTIES TIMEOUT 120
                       FIXTURES_SETUP feature_curves_cli_${name})
endfunction()

function(feature_curves_file_test name)
  add_test(NAME feature_curves_cli_${name}_files
           COMMAND ${CMAKE_COMMAND} -P ${check_files_script} -- ${ARGN})
  set_tests_properties(feature_curves_cli_${name}_files PROPERTIES FIXTURES_REQUIRED feature_curves_cli_${name})
endfunction()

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
feature_curves_cli_test(truncated_off 2 "'truncated.off': the header declares 10 vertices but the file ends after 2"
  ARGS truncated.off -o ${out}/x.polylines.txt)
# OFF: the line of the file where a vertex is wrong, and what is wrong there.
feature_curves_cli_test(off_nan_vertex 2 "'nan_vertex.off', line 4: vertex 2: value 2 'nan' is not finite"
  ARGS nan_vertex.off -o ${out}/x.polylines.txt)
feature_curves_cli_test(off_line_after_comments 2
  "'commented_bad.off', line 6: vertex 2: incomplete normal: expected x y z nx ny nz, found 4 values"
  ARGS commented_bad.off -o ${out}/x.polylines.txt)
feature_curves_cli_test(noff_without_normal 2
  "'noff_without_normal.off', line 4: vertex 2: expected x y z nx ny nz \\(NOFF\\), found 3 values"
  ARGS noff_without_normal.off -o ${out}/x.polylines.txt)
feature_curves_cli_test(off_signature 2 "'colored.off', line 1: expected the signature OFF or NOFF alone on its line, found 'COFF'"
  ARGS colored.off -o ${out}/x.polylines.txt)
# A folder where a file is expected, with or without an extension.
feature_curves_cli_test(input_is_a_folder 2
  "'points_folder': is a directory, not a point file \\(.xyz, .pwn, .ply, .off, .obj\\)"
  ABSENT ${out}/folder.polylines.txt ARGS points_folder -o ${out}/folder.polylines.txt)
feature_curves_cli_test(input_is_the_current_folder 2 "'.': is a directory, not a point file"
  ARGS . -o ${out}/x.polylines.txt)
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

# Inputs: PLY without normals, PLY with extra properties (kept by --points),
# OBJ with normals in order and through faces, a malformed OBJ face.
feature_curves_cli_test(ply_without_normals 0 "${count} points.*without normals.*${cube_curves}"
  ARGS cube_plain.ply -o ${out}/cube_plain.polylines.txt)
feature_curves_cli_test(obj_normals_in_order 0 "${count} points.*with normals.*${cube_curves}"
  ARGS cube_vn.obj -o ${out}/cube_vn.polylines.txt)
feature_curves_cli_test(obj_normals_by_faces 0 "${count} points.*with normals.*${cube_curves}"
  ARGS cube_faces.obj -o ${out}/cube_faces.polylines.txt)
feature_curves_cli_test(obj_bad_face 2 "'bad_face.obj', line 4: face: vertex index 7 refers to no vertex"
  ARGS bad_face.obj -o ${out}/x.polylines.txt)
feature_curves_cli_test(ply_bad_value 2 "'bad_value.ply', line 10: vertex 3: value 2 'x' is not a number"
  ARGS bad_value.ply -o ${out}/x.polylines.txt)
feature_curves_cli_test(ply_short_line 2 "'short_line.ply', line 9: vertex 2: expected 3 values, found 2"
  ARGS short_line.ply -o ${out}/x.polylines.txt)
feature_curves_cli_test(ply_truncated 2 "'truncated.ply': the header declares 4 vertices but the file ends after 2"
  ARGS truncated.ply -o ${out}/x.polylines.txt)
feature_curves_cli_test(ply_not_ply 2 "'not_ply.ply', line 1: not a PLY file"
  ARGS not_ply.ply -o ${out}/x.polylines.txt)
feature_curves_cli_test(ply_no_z 2 "'no_xyz.ply': the vertices of the PLY file have no property z"
  ARGS no_xyz.ply -o ${out}/x.polylines.txt)
feature_curves_cli_test(ply_mixed_coordinate_types 2 "vertex property x has type 'uchar'; x, y, z must all be float or all be double"
  ARGS mixed_types.ply -o ${out}/x.polylines.txt)
feature_curves_cli_test(ply_mixed_normal_types 2 "vertex property nx has type 'double'; x, y, z, nx, ny and nz must all be float"
  ARGS mixed_normals.ply -o ${out}/x.polylines.txt)
feature_curves_cli_test(ply_huge_face_count 2 "'huge_faces.ply': the header declares 99999999999999 items of element 'face' \\(at least 100000000000002 bytes\\) but the file holds 6 bytes"
  ARGS huge_faces.ply -o ${out}/x.polylines.txt)
feature_curves_cli_test(ply_element_twice 2 "'twice_vertex.ply', line 7: element 'vertex' appears twice"
  ARGS twice_vertex.ply -o ${out}/x.polylines.txt)
feature_curves_cli_test(ply_property_twice 2 "'twice_x.ply', line 5: property 'x' appears twice in element 'vertex'"
  ARGS twice_x.ply -o ${out}/x.polylines.txt)
feature_curves_cli_test(ply_truncated_binary 2 "declares 40 vertices \\(960 bytes\\) but the file holds 3 bytes"
  ARGS truncated_binary.ply -o ${out}/x.polylines.txt)
feature_curves_cli_test(ply_extra_properties 0 "${count} points.*with normals"
  EXISTING ${out}/extra_points.ply
  ARGS cube_extra.ply --points ${out}/extra_points.ply)
feature_curves_file_test(ply_extra_properties
  ${out}/extra_points.ply "^ply\nformat ascii 1.0\n.*element vertex ${count}\n.*property float quality\nproperty int label\n"
  ${out}/extra_points.ply "property uchar red\nproperty uchar green\nproperty uchar blue\nproperty uchar phase\nproperty uchar feature_type\nend_header\n"
  ${out}/extra_points.ply "property double nx\nproperty double ny\nproperty double nz\n")

# Every output of one run, then their content.
feature_curves_cli_test(all_outputs 0
  "${cube_curves}.*wrote +.*all.polylines.txt\nwrote +.*all.types\nwrote +.*all_curves.ply\nwrote +.*all_curves.obj\nwrote +.*all_points.ply\nwrote +.*all.png\nwrote +.*all.json\n$"
  EXISTING ${out}/all.polylines.txt ${out}/all.types ${out}/all_curves.ply ${out}/all_curves.obj
           ${out}/all_points.ply ${out}/all.png ${out}/all.json
  ARGS cube.pwn -o ${out}/all.polylines.txt --types ${out}/all.types --ply ${out}/all_curves.ply
       --obj ${out}/all_curves.obj --points ${out}/all_points.ply --render ${out}/all.png
       --render-size 64x48 --json ${out}/all.json)
feature_curves_file_test(all_outputs
  ${out}/all.types "^(ridge\n)+$"
  ${out}/all_curves.ply "^ply\nformat ascii 1.0\n(comment [^\n]*\n)*element vertex [1-9][0-9]*\nproperty double x\nproperty double y\nproperty double z\nproperty uchar red\nproperty uchar green\nproperty uchar blue\nelement edge [1-9][0-9]*\nproperty int vertex1\nproperty int vertex2\nproperty uchar red\nproperty uchar green\nproperty uchar blue\nproperty int curve\nproperty uchar type\nend_header\n"
  ${out}/all_curves.ply "\n[0-9]+ [0-9]+ 200 30 30 0 1\n"
  ${out}/all_curves.obj "\nv -?[0-9.e-]+ -?[0-9.e-]+ -?[0-9.e-]+\n.*\ng ridges\nl [0-9]+ [0-9]+"
  ${out}/all_curves.obj "!g valleys"
  ${out}/all_points.ply "element vertex ${count}\nproperty double x\nproperty double y\nproperty double z\nproperty double nx\nproperty double ny\nproperty double nz\nproperty uchar red"
  ${out}/all_points.ply "\n-?[0-9.e-]+ -?[0-9.e-]+ -?[0-9.e-]+ -?[0-9.e-]+ -?[0-9.e-]+ -?[0-9.e-]+ 200 30 30 3 1 \n"
  ${out}/all_points.ply "\n-?[0-9.e-]+ -?[0-9.e-]+ -?[0-9.e-]+ -?[0-9.e-]+ -?[0-9.e-]+ -?[0-9.e-]+ 190 190 190 0 0 \n"
  ${out}/all.png "hex:^89504e470d0a1a0a0000000d49484452000000800000003008020000"
  ${out}/all.json "^{\n  \"tool\": \"feature_curves\",\n  \"version\": \"${PROJECT_VERSION}\","
  ${out}/all.json "\"points\": ${count}, *\n.*\"normals\": true"
  ${out}/all.json "\"number_of_neighbors\": {\"value\": [1-9][0-9]*, \"default\": true}"
  ${out}/all.json "\"neighbor_radius\": {\"value\": [0-9.e-]+, \"default\": true}"
  ${out}/all.json "\"correlation_radius\": {\"value\": [0-9.e-]+, \"default\": true}"
  ${out}/all.json "\"join_t_junctions\": {\"value\": true, \"default\": true}"
  ${out}/all.json "\"counts\": {\n    \"candidates\": [1-9][0-9]*,\n    \"feature_points\": [1-9][0-9]*,"
  ${out}/all.json "\"valleys\": 0,"
  ${out}/all.json "\"seconds\": {\n    \"reading\": [0-9.e-]+,\n    \"phase_1\": [0-9.e-]+,\n    \"phase_2\": [0-9.e-]+,\n    \"phase_3\": [0-9.e-]+,\n    \"phase_4\": [0-9.e-]+,"
  ${out}/all.json "{\"option\": \"--render\", \"file\": \"[^\"]*all.png\"}"
  ${out}/all.json "\n}\n$")
# The parameters in the summary are those used, given or not.
feature_curves_cli_test(json_given_parameters 0 "omega 5,"
  EXISTING ${out}/given.json
  ARGS cube.xyz --json ${out}/given.json --radius 5 --no-join-tees --heuristic incremental --upper-bound inf
       --lower-bound -0.05 --min-length 10)
feature_curves_file_test(json_given_parameters
  ${out}/given.json "\"neighbor_radius\": {\"value\": 5, \"default\": false}"
  ${out}/given.json "\"correlation_radius\": {\"value\": 15, \"default\": true}"
  ${out}/given.json "\"maximum_gap_length\": {\"value\": 20, \"default\": true}"
  ${out}/given.json "\"minimum_curve_length\": {\"value\": 10, \"default\": false}"
  ${out}/given.json "\"ridge_threshold\": {\"value\": \"inf\", \"default\": false}"
  ${out}/given.json "\"join_t_junctions\": {\"value\": false, \"default\": false}"
  ${out}/given.json "\"neighborhood_policy\": {\"value\": \"Growing_sphere_neighborhood\", \"default\": false}"
  ${out}/given.json "\"curves\": 0,")

# Binary PLY: written with --binary, and read back (normals and extra properties kept).
feature_curves_cli_test(binary_ply 0 "${cube_curves}"
  EXISTING ${out}/binary_points.ply ${out}/binary_curves.ply
  ARGS cube_extra.ply --points ${out}/binary_points.ply --ply ${out}/binary_curves.ply --binary)
feature_curves_file_test(binary_ply
  ${out}/binary_points.ply "^ply\nformat binary_little_endian 1.0\n.*property float quality\nproperty int label\n.*end_header\n"
  ${out}/binary_curves.ply "^ply\nformat binary_little_endian 1.0\n.*element edge [1-9]")
feature_curves_cli_test(read_binary_ply 0 "${count} points.*with normals.*${cube_curves}"
  EXISTING ${out}/rebinary_points.ply
  ARGS ${out}/binary_points.ply --points ${out}/rebinary_points.ply)
set_tests_properties(feature_curves_cli_read_binary_ply PROPERTIES FIXTURES_REQUIRED feature_curves_cli_binary_ply)
feature_curves_file_test(read_binary_ply
  ${out}/rebinary_points.ply "^ply\nformat ascii 1.0\n.*property float quality\nproperty int label\n.*property uchar red\n"
  ${out}/rebinary_points.ply "!phase\n.*phase\n")

# Pictures: views, up axis, size, point colours, curves given or none.
feature_curves_cli_test(render_views 0 "wrote +.*views.png"
  EXISTING ${out}/views.png
  ARGS cube.xyz --render ${out}/views.png --view 0,0 --view 90,45 --view=-30,-90 --up-axis y --render-size 40x30
       --render-points phase)
# Three views of 40 x 30: 120 x 30 pixels.
feature_curves_file_test(render_views ${out}/views.png "hex:^89504e470d0a1a0a0000000d49484452000000780000001e")
foreach(mode plain candidates features)
  feature_curves_cli_test(render_points_${mode} 0 "wrote +.*points_${mode}.png" EXISTING ${out}/points_${mode}.png
    ARGS cube.pwn --render ${out}/points_${mode}.png --render-points ${mode} --render-curves none --render-size 32)
endforeach()
feature_curves_cli_test(render_given_curves 0 "wrote +.*given_curves.png" EXISTING ${out}/given_curves.png
  ARGS cube.xyz --render ${out}/given_curves.png --render-curves given.polylines.txt --render-curve-types given.types
       --render-size 32)
feature_curves_cli_test(render_given_curves_untyped 0 "wrote +.*untyped.png" EXISTING ${out}/untyped.png
  ARGS cube.xyz --render ${out}/untyped.png --render-curves given.polylines.txt --render-size 32)
# --render-curves draws the -o or --parametric-polylines file of the same run
# (from the run: the file does not exist before it), with its types.
feature_curves_cli_test(render_own_parametric 0 "wrote +.*own_parametric.polylines.txt.*wrote +.*own_parametric.png"
  EXISTING ${out}/own_parametric.polylines.txt ${out}/own_parametric.png
  ARGS cube.xyz --parametric-polylines ${out}/own_parametric.polylines.txt --render ${out}/own_parametric.png
       --render-curves ${out}/own_parametric.polylines.txt --render-size 32)
feature_curves_cli_test(render_own_polylines 0 "wrote +.*own.png"
  EXISTING ${out}/own.polylines.txt ${out}/own.types ${out}/own.png
  ARGS cube.xyz -o ${out}/own.polylines.txt --types ${out}/own.types --render ${out}/own.png
       --render-curves ${out}/own.polylines.txt --render-curve-types ${out}/own.types --render-size 32)
feature_curves_cli_test(render_own_ply 1 "option --render-curves: '[^']*own_curves.ply' is the file of --ply of this run"
  ABSENT ${out}/own_curves.ply ${out}/own_curves.png
  ARGS cube.xyz --ply ${out}/own_curves.ply --render ${out}/own_curves.png --render-curves ${out}/own_curves.ply)
feature_curves_cli_test(render_own_curves_other_types 1 "the curves of -o of this run are drawn with their own types"
  ARGS cube.xyz -o ${out}/own_untyped.polylines.txt --render ${out}/x.png
       --render-curves ${out}/own_untyped.polylines.txt --render-curve-types given.types)
feature_curves_cli_test(render_missing_curves 2 "'missing.polylines.txt': no such file"
  ABSENT ${out}/missing_curves.png
  ARGS cube.xyz --render ${out}/missing_curves.png --render-curves missing.polylines.txt)
feature_curves_cli_test(render_missing_types 2 "'missing.types': no such file"
  ABSENT ${out}/missing_types.png
  ARGS cube.xyz --render ${out}/missing_types.png --render-curves given.polylines.txt
       --render-curve-types missing.types)
feature_curves_cli_test(render_curves_folder 2 "'points_folder': is a directory, not a file of polylines"
  ARGS cube.xyz --render ${out}/x.png --render-curves points_folder)
feature_curves_cli_test(render_bad_curves 2 "bad.polylines.txt, line 2: expected 2 points"
  ARGS cube.xyz --render ${out}/x.png --render-curves bad.polylines.txt)
feature_curves_cli_test(render_types_count 2 "'short.types': 1 types for 2 polylines"
  ARGS cube.xyz --render ${out}/x.png --render-curves given.polylines.txt --render-curve-types short.types)
feature_curves_cli_test(render_bad_type 2 "'bad_word.types', line 2: 'crest' is not a type"
  ARGS cube.xyz --render ${out}/x.png --render-curves given.polylines.txt --render-curve-types bad_word.types)

# Running: quiet, progress, version.
feature_curves_cli_test(quiet 0 "^$" EXISTING ${out}/quiet.polylines.txt
  ARGS --config cube.cfg -o ${out}/quiet.polylines.txt --quiet)
feature_curves_cli_test(quiet_short 0 "^$" ARGS cube.xyz -q -o ${out}/quiet_short.polylines.txt)
# Not on a terminal: one line per tenth, 10% to 100%, each once and in
# order, right after the report on stdout.
set(tenth_lines "")
foreach(percent 10 20 30 40 50 60 70 80 90)
  string(APPEND tenth_lines "feature_curves \\[#+ +\\]  ${percent}%  [0-9.]+ s\n")
endforeach()
feature_curves_cli_test(progress_always 0
  "wrote +[^\n]*progress.polylines.txt\n${tenth_lines}feature_curves \\[#+\\] 100%  [0-9.]+ s\n$"
  ARGS cube.xyz -o ${out}/progress.polylines.txt --progress always)
feature_curves_cli_test(progress_auto_not_a_terminal 0 "^[^%]*$"
  ARGS cube.xyz -o ${out}/progress_auto.polylines.txt)
feature_curves_cli_test(progress_never 0 "^[^%]*$"
  ARGS cube.xyz -o ${out}/progress_never.polylines.txt --progress never)
# On a terminal (script(1) gives the tool one), the bar is redrawn in place and
# erased at the end; it needs a run of some length: the armadillo, sequential.
find_program(FEATURE_CURVES_SCRIPT script)
if(FEATURE_CURVES_SCRIPT AND EXISTS ${FEATURE_CURVES_MODELS_DIR}/armadillo.off)
  feature_curves_cli_test(progress_terminal 0
    "\rfeature_curves \\[#* *\\] +[0-9]+%  [0-9.]+ s\r.*\r +\rinput  "
    ARGS_AS_IS ${FEATURE_CURVES_SCRIPT} -qec
    "$<TARGET_FILE:feature_curves> ${FEATURE_CURVES_MODELS_DIR}/armadillo.off -o ${out}/terminal.polylines.txt --sequential --progress always"
    /dev/null)
endif()
feature_curves_cli_test(version 0 "^feature_curves ${PROJECT_VERSION} \\(CGAL [0-9.]+\\)\n$" ARGS --version)
feature_curves_cli_test(help_outputs 0
  "--ply FILE.*--obj FILE.*--points FILE.*--json FILE.*--binary.*--render FILE.*--view AZ,EL.*--up-axis.*--render-size.*--render-points.*--render-curves.*--render-curve-types.*--progress WHEN.*--quiet.*--version.*130  interrupted"
  ARGS --help)

# Usage errors of the new options.
feature_curves_cli_test(view_without_render 1 "need --render FILE.png" ARGS cube.xyz -o ${out}/x.polylines.txt --view 0,0)
feature_curves_cli_test(bad_view 1 "option --view: '30' is not AZIMUTH,ELEVATION"
  ARGS cube.xyz --render ${out}/x.png --view 30)
feature_curves_cli_test(bad_elevation 1 "the elevation '100' is not in \\[-90, 90\\]"
  ARGS cube.xyz --render ${out}/x.png --view 30,100)
feature_curves_cli_test(bad_render_size 1 "option --render-size: '8x8' is not WIDTH or WIDTHxHEIGHT"
  ARGS cube.xyz --render ${out}/x.png --render-size 8x8)
feature_curves_cli_test(bad_up_axis 1 "option --up-axis: 'w' is not one of x, y, z"
  ARGS cube.xyz --render ${out}/x.png --up-axis w)
feature_curves_cli_test(bad_render_points 1 "'normals' is not one of plain, phase, candidates, features"
  ARGS cube.xyz --render ${out}/x.png --render-points normals)
feature_curves_cli_test(types_without_curves 1 "option --render-curve-types needs --render-curves FILE"
  ARGS cube.xyz --render ${out}/x.png --render-curve-types given.types)
feature_curves_cli_test(bad_progress 1 "option --progress: 'sometimes' is not one of auto, always, never"
  ARGS cube.xyz -o ${out}/x.polylines.txt --progress sometimes)
feature_curves_cli_test(same_file_twice 1 "options -o and --ply name the same file"
  ARGS cube.xyz -o ${out}/same.txt --ply ${out}/same.txt)
# An output named with the extension of another format is refused, and nothing written.
feature_curves_cli_test(render_named_jpg 1 "option --render: '[^']*a.jpg' ends in .jpg, but --render writes a PNG image: name it .png"
  ABSENT ${out}/a.jpg ARGS cube.xyz --render ${out}/a.jpg)
feature_curves_cli_test(ply_named_obj 1 "option --ply: '[^']*a.obj' ends in .obj, but --ply writes a PLY file: name it .ply"
  ABSENT ${out}/a.obj ARGS cube.xyz --ply ${out}/a.obj)
feature_curves_cli_test(polylines_named_ply 1 "option -o: '[^']*b.ply' ends in .ply, but -o writes polylines as text"
  ABSENT ${out}/b.ply ARGS cube.xyz -o ${out}/b.ply)
feature_curves_cli_test(no_output 1 "missing -o OUTPUT.polylines.txt, or another output" ARGS cube.xyz --binary)

# The tiled run (--tiles): the report and a bar of one line per tenth over the
# tiles, the curves of the run in memory (test_feature_curves_tool compares
# them), the tile files removed or kept; its refusals leave no output and no
# tile file.  On the cube of 2400 points, tiles of 600 points.
feature_curves_cli_test(tiles 0
  "input +cube.xyz: 2400 points.*${cube_curves}, 8 junctions
wrote +[^
]*tiled.polylines.txt
${tenth_lines}feature_curves \\[#+\\] 100%"
  EXISTING ${out}/tiled.polylines.txt ABSENT ${out}/cli_tiles
  ARGS cube.xyz -o ${out}/tiled.polylines.txt --tiles auto --tile-points 600 --tile-dir ${out}/cli_tiles
       --progress always)
feature_curves_cli_test(tiles_kept 0 "${cube_curves}"
  EXISTING ${out}/kept_tiles/plan.txt ${out}/kept_tiles/parameters.txt
  ARGS cube.pwn -o ${out}/tiled_kept.polylines.txt --tile-points 600 --tile-dir ${out}/kept_tiles --keep-tiles)
feature_curves_cli_test(tiles_with_points 1 "--points and --render need the points in memory"
  ARGS cube.xyz -o ${out}/x.polylines.txt --tiles auto --points ${out}/x.ply)
feature_curves_cli_test(tiles_of_off 2 "'cube.off': a streamed input must be .xyz, .pwn or .ply"
  ABSENT ${out}/tiled_off.polylines.txt ${out}/off_tiles
  ARGS cube.off -o ${out}/tiled_off.polylines.txt --tiles auto --tile-dir ${out}/off_tiles)
feature_curves_cli_test(tiles_bad_line 2 "'malformed.xyz', line 4: value 2 'x' is not a number"
  ABSENT ${out}/tiled_bad.polylines.txt ${out}/bad_tiles
  ARGS malformed.xyz -o ${out}/tiled_bad.polylines.txt --tiles auto --tile-dir ${out}/bad_tiles)
feature_curves_cli_test(tiles_no_disk 4 "the tile files of 100000000000000 points need [0-9.e+]+ GB in '[^']*huge_tiles', which has [0-9.e+]+ GB free"
  ABSENT ${out}/huge.polylines.txt ${out}/huge_tiles
  ARGS huge_cloud.ply -o ${out}/huge.polylines.txt --tiles auto --tile-dir ${out}/huge_tiles)
# Step by step, each step a process (as a distributed driver runs them): the
# same curves as --tiles, byte for byte.
add_test(NAME feature_curves_cli_tile_steps
         COMMAND ${CMAKE_COMMAND} -DTOOL=$<TARGET_FILE:feature_curves> -DINPUT=cube.xyz -DTILE_POINTS=600
                 -DFOLDER=${out}/step_tiles -DOUTPUT=${out}/steps.polylines.txt
                 -DREFERENCE=${out}/tiled.polylines.txt -P ${CMAKE_CURRENT_SOURCE_DIR}/run_tile_steps.cmake
         WORKING_DIRECTORY ${data})
set_tests_properties(feature_curves_cli_tile_steps PROPERTIES FIXTURES_REQUIRED feature_curves_cli_tiles TIMEOUT 120)

# The distributed run (tools/feature_curves_dask/) on a local Dask cluster of
# 2 worker processes: --tiles' curves byte for byte, also when the worker
# running a tile's fit dies; a bad input fails with the tool's message and
# leaves no output and no tile folder.  Debian's python3-distributed.
find_program(FEATURE_CURVES_DEBIAN_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(FEATURE_CURVES_DEBIAN_PYTHON)
  execute_process(COMMAND ${FEATURE_CURVES_DEBIAN_PYTHON} -c "import distributed"
                  RESULT_VARIABLE no_dask OUTPUT_QUIET ERROR_QUIET)
endif()
set(dask_driver ${PROJECT_SOURCE_DIR}/tools/feature_curves_dask/feature_curves_dask.py)
if(FEATURE_CURVES_DEBIAN_PYTHON AND no_dask EQUAL 0)
  foreach(case "local;" "local_worker_dies;fit:1")
    list(GET case 0 name)
    list(GET case 1 kill)
    set(suffix _${name})
    add_test(NAME feature_curves_dask${suffix}
             COMMAND ${CMAKE_COMMAND} -DPYTHON=${FEATURE_CURVES_DEBIAN_PYTHON} -DDRIVER=${dask_driver}
                     -DTOOL=$<TARGET_FILE:feature_curves> -DINPUT=cube.xyz -DTILE_POINTS=600
                     -DFOLDER=${out}/dask_tiles${suffix} -DOUTPUT=${out}/dask${suffix}.polylines.txt
                     -DREFERENCE=${out}/tiled.polylines.txt -DKILL=${kill}
                     -P ${CMAKE_CURRENT_SOURCE_DIR}/run_dask.cmake
             WORKING_DIRECTORY ${data})
    # One local cluster at a time: each starts 2 worker processes on a 2-CPU machine.
    set_tests_properties(feature_curves_dask${suffix} PROPERTIES FIXTURES_REQUIRED feature_curves_cli_tiles
                         TIMEOUT 120 RESOURCE_LOCK dask_local_cluster)
  endforeach()
  feature_curves_cli_test(dask_bad_input 2 "^feature_curves: error: 'malformed.xyz', line 4: value 2 'x' is not a number\n$"
    ABSENT ${out}/dask_bad.polylines.txt ${out}/dask_bad_tiles
    ARGS_AS_IS ${FEATURE_CURVES_DEBIAN_PYTHON} ${dask_driver} malformed.xyz -o ${out}/dask_bad.polylines.txt
         --tile-dir ${out}/dask_bad_tiles --local-workers 2 --tool $<TARGET_FILE:feature_curves>)
  set_tests_properties(feature_curves_cli_dask_bad_input PROPERTIES RESOURCE_LOCK dask_local_cluster)
else()
  message(STATUS "Feature_curves: Debian's python3-distributed not found (scripts/setup.sh installs it): "
                 "the tests of the Dask driver skipped")
endif()

# Atomic outputs: a failed run leaves existing files as they were and no
# temporary file; a successful one replaces them.
feature_curves_cli_test(refused_keeps_files 3 "neighbor_radius_factor must be positive"
  PRESERVED ${out}/kept.polylines.txt ${out}/kept.ply ${out}/kept.json ${out}/kept.png
  ARGS cube.xyz -o ${out}/kept.polylines.txt --ply ${out}/kept.ply --json ${out}/kept.json
       --render ${out}/kept.png --kappa -1)
feature_curves_cli_test(unwritable_keeps_files 4 "cannot write '.*no_such_folder/x.json'"
  PRESERVED ${out}/kept_too.polylines.txt
  ARGS cube.xyz -o ${out}/kept_too.polylines.txt --json ${out}/no_such_folder/x.json)
feature_curves_cli_test(output_is_a_folder 4 "cannot write '.*test_output': it is a folder"
  PRESERVED ${out}/kept_three.polylines.txt
  ARGS cube.xyz -o ${out}/kept_three.polylines.txt --ply ${out})
feature_curves_cli_test(bad_input_keeps_files 2 "malformed.xyz', line 4"
  PRESERVED ${out}/kept_four.polylines.txt
  ARGS malformed.xyz -o ${out}/kept_four.polylines.txt)
feature_curves_cli_test(replaces_files 0 "${cube_curves}"
  EXISTING ${out}/replaced.polylines.txt
  ARGS cube.xyz -o ${out}/replaced.polylines.txt)
feature_curves_file_test(replaces_files ${out}/replaced.polylines.txt "^[0-9]+ -?[0-9]")

# The curve graph of the summary, on the cube: 8 corners of degree 3, 12
# curves each ending at two of them, checked by check_graph_json.cmake.
add_test(NAME feature_curves_cli_all_outputs_graph
         COMMAND ${CMAKE_COMMAND} -DFILE=${out}/all.json -DJUNCTIONS=8 -DCURVES=12 -DDEGREE=3 -DKIND=corner
                 -DFREE_ENDS=0 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_graph_json.cmake)
set_tests_properties(feature_curves_cli_all_outputs_graph PROPERTIES FIXTURES_REQUIRED feature_curves_cli_all_outputs)
# On fandisk, where it is unpacked: the chainer splits the bar of a T, so
# every junction is a corner, its T-junctions of degree 3.
if(EXISTS ${FEATURE_CURVES_MODELS_DIR}/fandisk.off)
  feature_curves_cli_test(fandisk_graph 0 "wrote +.*fandisk.json\n"
    EXISTING ${out}/fandisk.json
    ARGS ${FEATURE_CURVES_MODELS_DIR}/fandisk.off --json ${out}/fandisk.json)
  add_test(NAME feature_curves_cli_fandisk_graph_check
           COMMAND ${CMAKE_COMMAND} -DFILE=${out}/fandisk.json -DKIND=corner
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check_graph_json.cmake)
  set_tests_properties(feature_curves_cli_fandisk_graph_check PROPERTIES FIXTURES_REQUIRED feature_curves_cli_fandisk_graph)
endif()

# Parametric curves (--parametric, --parametric-polylines): on the cube, 12
# lines meeting in 8 corners of degree 3; the JSON checked against its schema
# by check_parametric_json.cmake (CMake's JSON parser), the sampled polylines
# one per segment, the parameters of the fit in the summary.
set(check_parametric_script ${CMAKE_CURRENT_SOURCE_DIR}/check_parametric_json.cmake)
feature_curves_cli_test(parametric 0
  "${cube_curves}.*\nparametric +12 segments \\(12 lines, 0 arcs, 0 circles, 0 B-splines\\), 8 junctions, tolerance [0-9.e+-]+, [0-9.]+ s\n.*wrote +.*cube.parametric.json\nwrote +.*cube_parametric.polylines.txt\n"
  EXISTING ${out}/cube.parametric.json ${out}/cube_parametric.polylines.txt ${out}/parametric_summary.json
  ARGS cube.xyz --parametric ${out}/cube.parametric.json --parametric-polylines ${out}/cube_parametric.polylines.txt
       --json ${out}/parametric_summary.json)
add_test(NAME feature_curves_cli_parametric_schema
         COMMAND ${CMAKE_COMMAND} -DFILE=${out}/cube.parametric.json -DSEGMENTS=12 -DLINES=12 -DARCS=0 -DCIRCLES=0
                 -DBSPLINES=0 -DJUNCTIONS=8 -DJUNCTION_DEGREE=3 -P ${check_parametric_script})
set_tests_properties(feature_curves_cli_parametric_schema PROPERTIES FIXTURES_REQUIRED feature_curves_cli_parametric)
feature_curves_file_test(parametric
  ${out}/cube_parametric.polylines.txt "^([1-9][0-9]*( -?[0-9][0-9.e+-]*)+\n)+$"
  ${out}/cube_parametric.polylines.txt "^[^\n]+\n[^\n]+\n[^\n]+\n[^\n]+\n[^\n]+\n[^\n]+\n[^\n]+\n[^\n]+\n[^\n]+\n[^\n]+\n[^\n]+\n[^\n]+\n$"
  ${out}/cube.parametric.json "^{\n  \"version\": 1,\n  \"average_spacing\": [0-9.e+-]+,\n  \"tolerance\": [0-9.e+-]+,\n  \"junctions\": .\n    {\"id\": 0, \"point\": \\[-?[0-9.e+-]+, -?[0-9.e+-]+, -?[0-9.e+-]+\\], \"degree\": 3},\n"
  ${out}/cube.parametric.json "\"segments\": .\n    {\n      \"type\": \"line\",\n      \"feature\": \"ridge\",\n      \"polyline\": [0-9]+,\n      \"source\": .[^\n]*,\n      \"target\": .[^\n]*,\n      \"source_junction\": [0-7],\n      \"target_junction\": [0-7],\n      \"fitting_error\": [0-9.e+-]+\n    },"
  ${out}/parametric_summary.json "\"fitting_tolerance\": {\"value\": 2, \"default\": true}"
  ${out}/parametric_summary.json "\"corner_angle\": {\"value\": 45, \"default\": true}"
  ${out}/parametric_summary.json "\"parametric_segments\": 12,\n    \"parametric_lines\": 12,"
  ${out}/parametric_summary.json "\"parametric_junctions\": 8\n"
  ${out}/parametric_summary.json "\"fitting\": [0-9.e+-]+\n"
  ${out}/parametric_summary.json "{\"option\": \"--parametric\", \"file\": \"[^\"]*cube.parametric.json\"}")
# --parametric-types: the type of each sampled polyline, with which a later
# run draws them coloured by type.
string(REPEAT "ridge\n" 12 twelve_ridges)
feature_curves_cli_test(parametric_types 0 "parametric +12 segments.*wrote +.*cube_sampled.types"
  EXISTING ${out}/cube_sampled.polylines.txt ${out}/cube_sampled.types
  ARGS cube.xyz --parametric-polylines ${out}/cube_sampled.polylines.txt --parametric-types ${out}/cube_sampled.types)
feature_curves_file_test(parametric_types ${out}/cube_sampled.types "^${twelve_ridges}$")
feature_curves_cli_test(render_parametric_types 0 "wrote +.*sampled_types.png"
  EXISTING ${out}/sampled_types.png
  ARGS cube.xyz --render ${out}/sampled_types.png --render-curves ${out}/cube_sampled.polylines.txt
       --render-curve-types ${out}/cube_sampled.types --render-size 32)
set_tests_properties(feature_curves_cli_render_parametric_types PROPERTIES FIXTURES_REQUIRED feature_curves_cli_parametric_types)
# Without the parametric outputs, nothing of the fit in the summary.
feature_curves_file_test(all_outputs_without_fit ${out}/all.json "!fitting_tolerance|parametric")
set_tests_properties(feature_curves_cli_all_outputs_without_fit_files PROPERTIES FIXTURES_REQUIRED feature_curves_cli_all_outputs)
# The options of the fit, given: in the summary as given.
feature_curves_cli_test(parametric_options 0 "parametric +[1-9][0-9]* segments"
  EXISTING ${out}/given.parametric.json ${out}/given_parametric.json
  ARGS cube.xyz --parametric ${out}/given.parametric.json --fitting-tolerance=3 --corner-angle 60
       --json ${out}/given_parametric.json)
feature_curves_file_test(parametric_options
  ${out}/given_parametric.json "\"fitting_tolerance\": {\"value\": 3, \"default\": false}"
  ${out}/given_parametric.json "\"corner_angle\": {\"value\": 60, \"default\": false}")
# Only the sampled polylines: the fit runs for them alone.
feature_curves_cli_test(parametric_polylines_only 0 "parametric +12 segments"
  EXISTING ${out}/only_parametric.polylines.txt
  ARGS cube.pwn --parametric-polylines ${out}/only_parametric.polylines.txt --corner-angle 30)
# Bad values of the options of the fit are usage errors (status 1), and nothing is written.
set(tolerance_range "out of range \\(expected a positive number of average spacings\\)")
set(angle_range "out of range \\(expected an angle in degrees, in \\(0, 180\\)\\)")
foreach(bad "zero_tolerance;--fitting-tolerance;0;'0' is ${tolerance_range}"
            "negative_tolerance;--fitting-tolerance;-1;'-1' is ${tolerance_range}"
            "malformed_tolerance;--fitting-tolerance;2s;'2s' is not a number"
            "infinite_tolerance;--fitting-tolerance;inf;'inf' is not finite"
            "zero_corner_angle;--corner-angle;0;'0' is ${angle_range}"
            "straight_corner_angle;--corner-angle;180;'180' is ${angle_range}"
            "negative_corner_angle;--corner-angle;-30;'-30' is ${angle_range}"
            "nan_corner_angle;--corner-angle;nan;'nan' is not finite")
  list(GET bad 0 name)
  list(GET bad 1 option)
  list(GET bad 2 value)
  list(GET bad 3 message)
  feature_curves_cli_test(parametric_${name} 1 "option ${option}: ${message}"
    ABSENT ${out}/bad.parametric.json
    ARGS cube.xyz --parametric ${out}/bad.parametric.json ${option} "${value}")
endforeach()
feature_curves_cli_test(parametric_missing_value 1 "option --corner-angle needs a value"
  ARGS cube.xyz --parametric ${out}/x.json --corner-angle)
feature_curves_cli_test(parametric_empty_value 1 "option --fitting-tolerance: missing value \\(expected a positive"
  ARGS cube.xyz --parametric ${out}/x.json --fitting-tolerance=)
feature_curves_cli_test(fitting_without_parametric 1
  "the options --fitting-tolerance and --corner-angle need --parametric FILE.json or --parametric-polylines FILE"
  ABSENT ${out}/unfitted.polylines.txt
  ARGS cube.xyz -o ${out}/unfitted.polylines.txt --fitting-tolerance 1.5)
feature_curves_cli_test(parametric_same_file 1 "options --parametric and --parametric-polylines name the same file"
  ARGS cube.xyz --parametric ${out}/same.json --parametric-polylines ${out}/same.json)
feature_curves_cli_test(parametric_refused_keeps_files 3 "neighbor_radius_factor must be positive"
  PRESERVED ${out}/kept.parametric.json ${out}/kept_parametric.polylines.txt
  ARGS cube.xyz --parametric ${out}/kept.parametric.json --parametric-polylines ${out}/kept_parametric.polylines.txt
       --kappa -1)
feature_curves_cli_test(help_parametric 0
  "Parametric curves.*--parametric FILE.*--parametric-polylines FILE.*--parametric-types FILE.*--fitting-tolerance S.*default:[ \n]+2;[ \n]+fitting_tolerance.*--corner-angle DEG.*default:[ \n]+45;[ \n]+corner_angle.*Picture"
  ARGS --help)

# The layers of the sources (README.md): each file includes only files below it.
add_test(NAME feature_curves_tool_layers
         COMMAND ${CMAKE_COMMAND} -DFOLDER=${CMAKE_CURRENT_SOURCE_DIR}/.. -P ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.cmake)

# Unit tests of the tool's headers: the options (test_feature_curves_options),
# and the writers, progress bar, picture and inputs (test_feature_curves_tool).
find_package(GTest QUIET)
if(GTest_FOUND)
  include(GoogleTest)
  foreach(name test_feature_curves_options test_feature_curves_tool)
    add_executable(${name} ${name}.cpp)
    target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
    target_link_libraries(${name} PRIVATE Feature_curves::Feature_curves PNG::PNG
                          GTest::gtest GTest::gtest_main Threads::Threads)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 120)
  endforeach()
endif()
