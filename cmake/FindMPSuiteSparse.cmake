# Finds SuiteSparse's CHOLMOD and UMFPACK and defines the imported targets MP::CHOLMOD and
# MP::UMFPACK. Debian: libsuitesparse-dev (headers in /usr/include/suitesparse), with
# libopenblas-dev for a fast BLAS (CHOLMOD's supernodal factorization spends its time there).
# The solver traits look up OpenBLAS's and OpenMP's thread controls with dlsym: CMAKE_DL_LIBS.
find_path(MPSuiteSparse_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse)
find_library(MPSuiteSparse_CHOLMOD_LIBRARY cholmod)
find_library(MPSuiteSparse_UMFPACK_LIBRARY umfpack)
find_library(MPSuiteSparse_CONFIG_LIBRARY suitesparseconfig)
include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(MPSuiteSparse
  REQUIRED_VARS MPSuiteSparse_CHOLMOD_LIBRARY MPSuiteSparse_INCLUDE_DIR MPSuiteSparse_CONFIG_LIBRARY)
if(MPSuiteSparse_FOUND AND NOT TARGET MP::CHOLMOD)
  add_library(MP::CHOLMOD INTERFACE IMPORTED)
  set_target_properties(MP::CHOLMOD PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${MPSuiteSparse_INCLUDE_DIR}"
    INTERFACE_LINK_LIBRARIES "${MPSuiteSparse_CHOLMOD_LIBRARY};${MPSuiteSparse_CONFIG_LIBRARY};${CMAKE_DL_LIBS}")
  if(MPSuiteSparse_UMFPACK_LIBRARY)
    add_library(MP::UMFPACK INTERFACE IMPORTED)
    set_target_properties(MP::UMFPACK PROPERTIES
      INTERFACE_INCLUDE_DIRECTORIES "${MPSuiteSparse_INCLUDE_DIR}"
      INTERFACE_LINK_LIBRARIES "${MPSuiteSparse_UMFPACK_LIBRARY};${MPSuiteSparse_CONFIG_LIBRARY};${CMAKE_DL_LIBS}")
  endif()
endif()
mark_as_advanced(MPSuiteSparse_INCLUDE_DIR MPSuiteSparse_CHOLMOD_LIBRARY MPSuiteSparse_UMFPACK_LIBRARY
                 MPSuiteSparse_CONFIG_LIBRARY)
