# End-to-end runs of the tool on small generated files.  The data goes to the
# build tree at configure time: the six faces of the cube [-20, 20]^3 sampled on
# a 20 x 20 grid of cell centres (2400 distinct points, 12 convex edges), in
# every input format, plus malformed files.
set(data ${CMAKE_CURRENT_BINARY_DIR}/test_data)
file(MAKE_DIRECTORY ${data})
set(out ${CMAKE_CURRENT_BINARY_DIR}/test_output)
file(MAKE_DIRECTORY ${out})
set(xyz "# the cube [-20, 20]^3\n\n")
set(pwn "")
set(obj "# the cube [-20, 20]^3, vertices only\n")
set(obj_vn "# the cube, a normal after each vertex\n")
set(obj_faces "")          # the vertices of the cube
set(obj_face_normals "")   # one normal per side of the cube
set(obj_face_list "")      # quads of 4 consecutive vertices of one side, with the side's normal
set(ply_extra "")          # x y z nx ny nz quality label
set(ply_plain "")          # x y z
set(count 0)
set(side_index 0)
foreach(axis 0 1 2)
  foreach(side -20 20)
    if(side LESS 0)
      set(normal -1)
    else()
      set(normal 1)
    endif()
    math(EXPR side_index "${side_index} + 1")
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
        string(APPEND obj_vn "v ${p}\nvn ${n}\n")
        string(APPEND obj_faces "v ${p}\n")
        string(APPEND ply_extra "${p} ${n} 0.${j} ${side_index}\n")
        string(APPEND ply_plain "${p}\n")
        math(EXPR count "${count} + 1")
        math(EXPR corner "${count} % 4")
        if(corner EQUAL 0)
          math(EXPR v1 "${count} - 3")
          math(EXPR v2 "${count} - 2")
          math(EXPR v3 "${count} - 1")
          string(APPEND obj_face_list
                 "f ${v1}//${side_index} ${v2}//${side_index} ${v3}//${side_index} ${count}//${side_index}\n")
        endif()
      endforeach()
    endforeach()
    string(APPEND obj_face_normals "vn ${n}\n")
  endforeach()
endforeach()
file(WRITE ${data}/cube.xyz "${xyz}")
file(WRITE ${data}/cube_vn.obj "${obj_vn}")
file(WRITE ${data}/cube_faces.obj "${obj_faces}${obj_face_normals}${obj_face_list}")
file(WRITE ${data}/cube_extra.ply "ply\nformat ascii 1.0\ncomment extra properties\nelement vertex ${count}\n"
     "property float x\nproperty float y\nproperty float z\nproperty float nx\nproperty float ny\n"
     "property float nz\nproperty float quality\nproperty int label\nend_header\n${ply_extra}")
file(WRITE ${data}/cube_plain.ply "ply\nformat ascii 1.0\nelement vertex ${count}\nproperty double x\n"
     "property double y\nproperty double z\nend_header\n${ply_plain}")
set(ply_header "ply\nformat ascii 1.0\nelement vertex 4\nproperty double x\nproperty double y\nproperty double z\nend_header\n")
file(WRITE ${data}/bad_value.ply "${ply_header}0 0 0\n1 0 0\n0 x 0\n1 1 1\n")
file(WRITE ${data}/short_line.ply "${ply_header}0 0 0\n1 0\n0 1 0\n1 1 1\n")
file(WRITE ${data}/truncated.ply "${ply_header}0 0 0\n1 0 0\n")
file(WRITE ${data}/not_ply.ply "plx\nformat ascii 1.0\n")
file(WRITE ${data}/no_xyz.ply "ply\nformat ascii 1.0\nelement vertex 1\nproperty double x\nproperty double y\nend_header\n0 0\n")
# CGAL's reader asserted on coordinates of mixed types (found by fuzz_point_readers)
file(WRITE ${data}/mixed_types.ply "ply\nformat ascii 1.0\nelement vertex 1\nproperty uchar x\nproperty float y\n"
     "property float z\nend_header\n1 2 3\n")
file(WRITE ${data}/mixed_normals.ply "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
     "property float z\nproperty double nx\nproperty double ny\nproperty double nz\nend_header\n1 2 3 0 0 1\n")
file(WRITE ${data}/huge_faces.ply "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
     "property float z\nelement face 99999999999999\nproperty list uchar int vertex_indices\nend_header\n1 2 3\n")
file(WRITE ${data}/twice_vertex.ply "ply\nformat ascii 1.0\nelement vertex 0\nproperty float x\nproperty float y\n"
     "property float z\nelement vertex 5\nproperty float x\nproperty float y\nproperty float z\nend_header\n")
file(WRITE ${data}/twice_x.ply "ply\nformat ascii 1.0\nelement vertex 1\nproperty uchar x\nproperty float x\n"
     "property float y\nproperty float z\nend_header\n1 2 3 4\n")
file(WRITE ${data}/truncated_binary.ply "ply\nformat binary_little_endian 1.0\nelement vertex 40\nproperty double x\n"
     "property double y\nproperty double z\nend_header\nabc")
# A cloud of 10^14 points (only its header): no disk holds its tile files.
file(WRITE ${data}/huge_cloud.ply "ply\nformat binary_little_endian 1.0\nelement vertex 100000000000000\n"
     "property float x\nproperty float y\nproperty float z\nend_header\n")
file(WRITE ${data}/bad_face.obj "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 7\n")
file(WRITE ${data}/given.polylines.txt "3 -20 -20 20 0 -20 20 20 -20 20\n2 -20 20 20 20 20 20\n")
file(WRITE ${data}/given.types "ridge\nvalley\n")
file(WRITE ${data}/short.types "ridge\n")
file(WRITE ${data}/bad_word.types "ridge\ncrest\n")
file(WRITE ${data}/bad.polylines.txt "3 -20 -20 20 0 -20 20 20 -20 20\n2 0 0 0 1 1\n")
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
# OFF files that CGAL's reader misreads or reports at another line
file(WRITE ${data}/nan_vertex.off "OFF\n4 1 0\n0 0 0\n0 nan 0\n1 0 0\n0 1 0\n3 0 2 3\n")
file(WRITE ${data}/commented_bad.off "# made by hand\nOFF\n3 0 0\n# the vertices\n0 0 0\n1 0 0 1\n0 1 0\n")
file(WRITE ${data}/noff_without_normal.off "NOFF\n2 0 0\n0 0 0 0 0 1\n1 0 0\n")
file(WRITE ${data}/colored.off "COFF\n1 0 0\n0 0 0 255 0 0\n")
# A folder, given where a file is expected
file(MAKE_DIRECTORY ${data}/points_folder)
file(WRITE ${data}/cube.cfg "# the thesis' configuration\nfile = ${data}/cube.xyz\n kappa=2.5 \n"
     "upper_bound = 0.02\nlower_bound=-0.02\nheuristic=pca\njoin_tees = false\n"
     "ground_truth = cube_labels.txt\n")
file(WRITE ${data}/unknown_key.cfg "kappa = 2\n\nradius_of_doom = 3\n")
