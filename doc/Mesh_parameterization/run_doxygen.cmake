# Runs Doxygen on doc/Mesh_parameterization/Doxyfile with its output in OUTPUT_DIR, and fails if
# Doxygen fails or writes a single warning, which it then prints.
#   cmake -DDOXYGEN=doxygen -DSOURCE_DIR=<project root> -DOUTPUT_DIR=<folder> -P run_doxygen.cmake
foreach(var DOXYGEN SOURCE_DIR OUTPUT_DIR)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "run_doxygen.cmake: -D${var}=... is missing")
  endif()
endforeach()

file(REMOVE_RECURSE "${OUTPUT_DIR}/html")
file(MAKE_DIRECTORY "${OUTPUT_DIR}")
set(log "${OUTPUT_DIR}/warnings.log")
file(REMOVE "${log}")
# the package's configuration, then where the output and the warnings go (later lines win)
file(READ "${SOURCE_DIR}/doc/Mesh_parameterization/Doxyfile" config)
string(APPEND config "\nOUTPUT_DIRECTORY = \"${OUTPUT_DIR}\"\n"
                     "WARN_LOGFILE = \"${log}\"\n"
                     "WARN_AS_ERROR = FAIL_ON_WARNINGS\n")
file(WRITE "${OUTPUT_DIR}/Doxyfile" "${config}")

execute_process(COMMAND "${DOXYGEN}" "${OUTPUT_DIR}/Doxyfile"
                WORKING_DIRECTORY "${SOURCE_DIR}"
                RESULT_VARIABLE status OUTPUT_VARIABLE output ERROR_VARIABLE errors)
set(warnings "")
if(EXISTS "${log}")
  file(READ "${log}" warnings)
endif()
if(NOT status EQUAL 0 OR NOT warnings STREQUAL "")
  message(FATAL_ERROR "Doxygen (exit status ${status}) warned:\n${warnings}${errors}")
endif()
message(STATUS "the manual: ${OUTPUT_DIR}/html/index.html")
