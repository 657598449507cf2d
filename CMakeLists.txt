# CGAL Mesh Parameterization: a header-only CGAL package (C++20).
cmake_minimum_required(VERSION 3.20)
project(CGAL_Mesh_parameterization VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(MESH_PARAMETERIZATION_PRECOMPILED_HEADERS
       "Precompile the CGAL, Eigen and standard headers that the tests, examples and tool include" ON)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  # ccache caches the compilations that use a precompiled header only with this sloppiness
  # (ccache's manual, "Precompiled headers")
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CMAKE_COMMAND} -E env
      CCACHE_SLOPPINESS=pch_defines,time_macros,include_file_mtime,include_file_ctime ${CCACHE_PROGRAM})
endif()

# mp_precompile_headers(TARGET [REUSE_FROM OTHER] [EXTRA HEADER...]): TARGET compiles with
# cmake/precompiled_headers.h (and the EXTRA headers) precompiled, or with OTHER's precompiled
# header, OTHER having the same compile options.
function(mp_precompile_headers target)
  if(NOT MESH_PARAMETERIZATION_PRECOMPILED_HEADERS)
    return()
  endif()
  cmake_parse_arguments(PARSE_ARGV 1 ARG "" "REUSE_FROM" "EXTRA")
  if(ARG_REUSE_FROM)
    target_precompile_headers(${target} REUSE_FROM ${ARG_REUSE_FROM})
  else()
    target_precompile_headers(${target} PRIVATE ${PROJECT_SOURCE_DIR}/cmake/precompiled_headers.h ${ARG_EXTRA})
  endif()
endfunction()

# The examples and the tests run once, on small meshes: their compile time is the budget of the
# test command, and in the examples a third of it is the optimizer's at -O3 (benchmark/.../
# results.md, "Compile cost: the optimization level of the checks"). They compile at a lower
# level unless this is off; the tool, the benchmarks and a user's own programs keep the build
# type's flags.
option(MESH_PARAMETERIZATION_FAST_COMPILED_CHECKS
       "Compile the examples and the tests at -O1 (GCC, Clang) whatever the build type's level" ON)
# mp_check_optimization(TARGET LEVEL): TARGET, an example or a test, compiles at -O<LEVEL>
# (given after the build type's flags, so it wins) in the optimized build types.
function(mp_check_optimization target level)
  if(MESH_PARAMETERIZATION_FAST_COMPILED_CHECKS AND CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(${target} PRIVATE $<$<CONFIG:Release,RelWithDebInfo,MinSizeRel>:-O${level}>)
  endif()
endfunction()

option(MESH_PARAMETERIZATION_BUILD_EXAMPLES "Build the examples" ON)
option(MESH_PARAMETERIZATION_BUILD_TESTS "Build the tests" ON)
option(MESH_PARAMETERIZATION_BUILD_BENCHMARKS "Build the benchmarks" OFF)
option(MESH_PARAMETERIZATION_BUILD_TOOLS "Build the unwrap command-line tool" ON)
option(MESH_PARAMETERIZATION_WITH_SUITESPARSE "Use SuiteSparse (CHOLMOD, UMFPACK) when found" ON)
option(MESH_PARAMETERIZATION_WITH_TBB "Use TBB (CGAL_LINKED_WITH_TBB: CGAL::Parallel_tag) when found" ON)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")

# CGAL 5.5 prints a warning when the build type is Release with CGAL_DO_NOT_WARN...; keep it quiet.
set(CGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE TRUE)
find_package(CGAL 5.5 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)

# Optional components, found automatically and reported below.
set(MP_HAS_CHOLMOD OFF)
set(MP_HAS_UMFPACK OFF)
if(MESH_PARAMETERIZATION_WITH_SUITESPARSE)
  find_package(MPSuiteSparse QUIET)
  if(TARGET MP::CHOLMOD)
    set(MP_HAS_CHOLMOD ON)
  endif()
  if(TARGET MP::UMFPACK)
    set(MP_HAS_UMFPACK ON)
  endif()
endif()
find_package(ZLIB QUIET) # compressed PNG files; without it they are stored uncompressed
find_package(OpenMesh QUIET)
set(MP_HAS_TBB OFF)
if(MESH_PARAMETERIZATION_WITH_TBB)
  find_package(TBB QUIET)
  if(TARGET TBB::tbb)
    set(MP_HAS_TBB ON)
  endif()
endif()

add_library(CGAL_Mesh_parameterization INTERFACE)
add_library(CGAL::Mesh_parameterization ALIAS CGAL_Mesh_parameterization)
set_target_properties(CGAL_Mesh_parameterization PROPERTIES EXPORT_NAME Mesh_parameterization)
target_compile_features(CGAL_Mesh_parameterization INTERFACE cxx_std_20)
# The package's named parameters join CGAL's list through a file that stands in for CGAL's
# (parameters.h): its folder must come before CGAL's headers.
target_include_directories(CGAL_Mesh_parameterization BEFORE INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include/CGAL/Mesh_parameterization/internal/cgal_parameters>
  $<INSTALL_INTERFACE:include/CGAL/Mesh_parameterization/internal/cgal_parameters>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(CGAL_Mesh_parameterization INTERFACE CGAL::CGAL Eigen3::Eigen)
if(MP_HAS_CHOLMOD)
  target_link_libraries(CGAL_Mesh_parameterization INTERFACE MP::CHOLMOD)
  target_compile_definitions(CGAL_Mesh_parameterization INTERFACE
    CGAL_MESH_PARAMETERIZATION_HAS_CHOLMOD)
endif()
if(MP_HAS_UMFPACK)
  target_link_libraries(CGAL_Mesh_parameterization INTERFACE MP::UMFPACK)
  target_compile_definitions(CGAL_Mesh_parameterization INTERFACE
    CGAL_MESH_PARAMETERIZATION_HAS_UMFPACK)
endif()

# CGAL's convention: CGAL_LINKED_WITH_TBB makes CGAL::Parallel_if_available_tag CGAL::Parallel_tag
if(MP_HAS_TBB)
  target_link_libraries(CGAL_Mesh_parameterization INTERFACE TBB::tbb)
  target_compile_definitions(CGAL_Mesh_parameterization INTERFACE CGAL_LINKED_WITH_TBB)
endif()

set(MP_HAS_ZLIB OFF)
if(TARGET ZLIB::ZLIB)
  set(MP_HAS_ZLIB ON)
  target_link_libraries(CGAL_Mesh_parameterization INTERFACE ZLIB::ZLIB)
  target_compile_definitions(CGAL_Mesh_parameterization INTERFACE CGAL_MESH_PARAMETERIZATION_HAS_ZLIB)
endif()
message(STATUS "Mesh_parameterization: zlib     ${ZLIB_FOUND}")
message(STATUS "Mesh_parameterization: CHOLMOD  ${MP_HAS_CHOLMOD} ${MPSuiteSparse_CHOLMOD_LIBRARY}")
message(STATUS "Mesh_parameterization: UMFPACK  ${MP_HAS_UMFPACK} ${MPSuiteSparse_UMFPACK_LIBRARY}")
if(TARGET OpenMeshCore)
  set(MP_HAS_OPENMESH ON)
else()
  set(MP_HAS_OPENMESH OFF)
endif()
message(STATUS "Mesh_parameterization: OpenMesh ${MP_HAS_OPENMESH}")
message(STATUS "Mesh_parameterization: TBB      ${MP_HAS_TBB}")

# Installation: headers and a CMake package, find_package(CGAL_Mesh_parameterization).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(DIRECTORY include/CGAL DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS CGAL_Mesh_parameterization EXPORT CGAL_Mesh_parameterizationTargets)
set(MP_CONFIG_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/CGAL_Mesh_parameterization)
install(EXPORT CGAL_Mesh_parameterizationTargets NAMESPACE CGAL:: DESTINATION ${MP_CONFIG_DIR})
configure_package_config_file(cmake/CGAL_Mesh_parameterizationConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/CGAL_Mesh_parameterizationConfig.cmake
  INSTALL_DESTINATION ${MP_CONFIG_DIR})
write_basic_package_version_file(
  ${CMAKE_CURRENT_BINARY_DIR}/CGAL_Mesh_parameterizationConfigVersion.cmake
  COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
install(FILES
  ${CMAKE_CURRENT_BINARY_DIR}/CGAL_Mesh_parameterizationConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/CGAL_Mesh_parameterizationConfigVersion.cmake
  cmake/FindMPSuiteSparse.cmake
  DESTINATION ${MP_CONFIG_DIR})

if(MESH_PARAMETERIZATION_BUILD_EXAMPLES OR MESH_PARAMETERIZATION_BUILD_TESTS)
  enable_testing()
endif()
if(MESH_PARAMETERIZATION_BUILD_TOOLS OR MESH_PARAMETERIZATION_BUILD_TESTS)
  add_subdirectory(tools/unwrap)
endif()
if(MESH_PARAMETERIZATION_BUILD_EXAMPLES)
  add_subdirectory(examples/Mesh_parameterization)
endif()
if(MESH_PARAMETERIZATION_BUILD_TESTS)
  add_subdirectory(test/Mesh_parameterization)
  add_subdirectory(doc/Mesh_parameterization) # the `documentation` test
endif()
if(MESH_PARAMETERIZATION_BUILD_BENCHMARKS)
  add_subdirectory(benchmark/Mesh_parameterization)
endif()
