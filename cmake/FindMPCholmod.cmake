# Finds SuiteSparse CHOLMOD and the libraries it needs, and defines the imported target
# MP::CHOLMOD. Debian: libsuitesparse-dev (headers in /usr/include/suitesparse), and
# libopenblas-dev for a fast BLAS (CHOLMOD's supernodal factorization spends its time there).
find_path(MPCholmod_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse)
find_library(MPCholmod_LIBRARY cholmod)
find_library(MPCholmod_SUITESPARSECONFIG_LIBRARY suitesparseconfig)
include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(MPCholmod
  REQUIRED_VARS MPCholmod_LIBRARY MPCholmod_INCLUDE_DIR MPCholmod_SUITESPARSECONFIG_LIBRARY)
if(MPCholmod_FOUND AND NOT TARGET MP::CHOLMOD)
  set(MPCholmod_LIBRARIES ${MPCholmod_LIBRARY} ${MPCholmod_SUITESPARSECONFIG_LIBRARY})
  add_library(MP::CHOLMOD INTERFACE IMPORTED)
  set_target_properties(MP::CHOLMOD PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${MPCholmod_INCLUDE_DIR}"
    INTERFACE_LINK_LIBRARIES "${MPCholmod_LIBRARIES}")
endif()
mark_as_advanced(MPCholmod_INCLUDE_DIR MPCholmod_LIBRARY MPCholmod_SUITESPARSECONFIG_LIBRARY)
