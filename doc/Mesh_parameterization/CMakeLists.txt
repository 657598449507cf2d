# The manual and the reference, built by Doxygen into the build folder. The `documentation`
# test builds them and fails on any Doxygen warning (an undocumented public symbol, a broken
# reference, a wrong command); the target `mesh_parameterization_doc` builds them alone.
find_program(MP_DOXYGEN_EXECUTABLE doxygen)
if(NOT MP_DOXYGEN_EXECUTABLE)
  message(STATUS "Mesh_parameterization: doxygen  not found: no `documentation` test "
                 "(scripts/install_dependencies.sh installs it)")
  return()
endif()
message(STATUS "Mesh_parameterization: doxygen  ${MP_DOXYGEN_EXECUTABLE}")

set(MP_DOC_COMMAND ${CMAKE_COMMAND} -DDOXYGEN=${MP_DOXYGEN_EXECUTABLE}
    -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT_DIR=${CMAKE_CURRENT_BINARY_DIR}
    -P ${CMAKE_CURRENT_SOURCE_DIR}/run_doxygen.cmake)
add_custom_target(mesh_parameterization_doc COMMAND ${MP_DOC_COMMAND} VERBATIM
                  COMMENT "Doxygen: ${CMAKE_CURRENT_BINARY_DIR}/html/index.html")
add_test(NAME documentation COMMAND ${MP_DOC_COMMAND})
