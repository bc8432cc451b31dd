# Builds the manual, HTML and XML (cmake -P): DOXYGEN, DOC_DIR (this folder),
# OUTPUT_DIR, VERSION.  Doxygen runs in DOC_DIR, where the Doxyfile's relative
# paths start; the output folder, the version and the warning log are set on
# top of it.
# Fails, listing them, if Doxygen gives any warning.
foreach(v DOXYGEN DOC_DIR OUTPUT_DIR)
  if(NOT ${v})
    message(FATAL_ERROR "${v} is not set")
  endif()
endforeach()
set(log ${OUTPUT_DIR}/doxygen_warnings.txt)
file(REMOVE ${log})
file(REMOVE_RECURSE ${OUTPUT_DIR}/html ${OUTPUT_DIR}/xml)
# The XML output is what check_manual.py reads (the test feature_curves_manual_check).
file(WRITE ${OUTPUT_DIR}/Doxyfile.build
     "@INCLUDE = ${DOC_DIR}/Doxyfile\n"
     "OUTPUT_DIRECTORY = ${OUTPUT_DIR}\n"
     "GENERATE_XML = YES\n"
     "XML_PROGRAMLISTING = NO\n"
     "WARN_LOGFILE = ${log}\n"
     "PROJECT_NUMBER = ${VERSION}\n")
execute_process(COMMAND ${DOXYGEN} ${OUTPUT_DIR}/Doxyfile.build WORKING_DIRECTORY ${DOC_DIR}
                RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "doxygen failed (${status}):\n${out}\n${err}")
endif()
set(warnings "")
if(EXISTS ${log})
  file(READ ${log} warnings)
endif()
string(STRIP "${warnings}${err}" warnings)
if(NOT warnings STREQUAL "")
  message(FATAL_ERROR "doxygen warnings:\n${warnings}")
endif()
if(NOT EXISTS ${OUTPUT_DIR}/html/index.html)
  message(FATAL_ERROR "doxygen wrote no ${OUTPUT_DIR}/html/index.html")
endif()
message(STATUS "manual: ${OUTPUT_DIR}/html/index.html")
