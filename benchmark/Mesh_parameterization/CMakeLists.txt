# Benchmarks of the Mesh_parameterization package (built with -DMESH_PARAMETERIZATION_BUILD_BENCHMARKS=ON).
#   fixed_border_benchmark : barycentric_map() vs CGAL 5.5 Surface_mesh_parameterization vs a bare solve
#   solver_study           : bare assembly + factorization + solve with many sparse solvers
#   free_border_benchmark  : lscm() vs CGAL 5.5 LSCM_parameterizer_3 vs a bare solve
#   judges_benchmark       : check_uv_validity() and distortion_metrics() on one-million-face layouts
#   io_benchmark           : read_mesh() and write_obj_with_uv() vs CGAL's readers and an iostream writer
#   cgal_smp_unwrap        : CGAL SMP's whole process (read, map, write), for whole_process.sh
#   cutting_benchmark      : cut_graph() and distortion_driven_cut() on the shared meshes
#   constraints_benchmark  : lscm() (or minimize_distortion()) with 10 hard and 10 soft positional
#                            constraints against plain
#   angle_space_benchmark  : abf_plus_plus() and abf() (with lscm() for comparison) on the shared meshes
#   non_linear_benchmark   : minimize_distortion() (MIPS, symmetric Dirichlet, L2 stretch; Newton and
#                            the classical vertex relaxation) on the shared open disks
#   supernodal_study       : the package's symmetric systems, Eigen simplicial LDL^T vs CHOLMOD supernodal
#   newton_curvature_study : the quadratic model of minimize_distortion()'s Newton steps against the
#                            energy's curvature along them
#   sphere_benchmark       : spherical_map() by each method on the shared closed genus-0 meshes
#   spectral_benchmark     : laplace_beltrami_eigenfunctions() (k = 20, 50) and homology_basis()
#   base_complex_benchmark : maps_base_complex() (MAPS) on igea.off, against CGAL's plain edge_collapse()
#   bounded_distortion_benchmark : bounded_distortion_charts() (Sorkine et al. 2002) on kitten, bunny, igea
#   iso_charts_benchmark   : iso_charts() (the default segmentation) on kitten, igea, bunny, cow
#   pins_study             : minimize_distortion() under k hard vertex constraints, at the lscm() map's
#                            places and at the unconstrained minimizer's
#   bff_cones_benchmark    : place_cones() and boundary_first_flattening_with_cones() (8, 16 cones) on
#                            the shared closed genus-0 meshes and bunny.off subdivided
#   abf_cones_benchmark    : abf_plus_plus_with_cones() against boundary_first_flattening_with_cones()
#                            (6, 8 placed cones) on bunny, cow, spot
#   global_conformal_benchmark : global_conformal_map() (Gu & Yau 2003) on the shared genus > 0 meshes
# All but judges_benchmark, cutting_benchmark, constraints_benchmark, angle_space_benchmark,
# non_linear_benchmark and newton_curvature_study need SuiteSparse (CHOLMOD, UMFPACK) for
# their bare solves, independently of how the library itself was configured.

set(MESH_PARAMETERIZATION_SHARED_MESHES "${PROJECT_SOURCE_DIR}/../shared/data/meshes"
    CACHE PATH "Folder of the shared test meshes (shared/data/meshes)")

# The extra cost of positional constraints in lscm() (hard and soft) on a 100K-face disk.
add_executable(constraints_benchmark constraints_benchmark.cpp)
target_link_libraries(constraints_benchmark PRIVATE CGAL::Mesh_parameterization)

# Cutting into a disk (cut_graph, distortion_driven_cut) on the shared meshes; CGAL and Eigen only.
add_executable(cutting_benchmark cutting_benchmark.cpp)
target_link_libraries(cutting_benchmark PRIVATE CGAL::Mesh_parameterization)
target_compile_definitions(cutting_benchmark PRIVATE
  MP_SHARED_MESH_DIR="${MESH_PARAMETERIZATION_SHARED_MESHES}")

# Angle space (abf_plus_plus, abf, with lscm for comparison) on the shared meshes and their Loop
# subdivisions (CGAL Subdivision_method_3, headers only); CGAL and Eigen only.
add_executable(angle_space_benchmark angle_space_benchmark.cpp)
target_link_libraries(angle_space_benchmark PRIVATE CGAL::Mesh_parameterization)
target_compile_definitions(angle_space_benchmark PRIVATE
  MP_SHARED_MESH_DIR="${MESH_PARAMETERIZATION_SHARED_MESHES}")

# The spherical maps on the shared closed genus-0 meshes; CGAL and Eigen only.
add_executable(sphere_benchmark sphere_benchmark.cpp)
target_link_libraries(sphere_benchmark PRIVATE CGAL::Mesh_parameterization)
target_compile_definitions(sphere_benchmark PRIVATE
  MP_SHARED_MESH_DIR="${MESH_PARAMETERIZATION_SHARED_MESHES}")

# The MAPS base complex on the shared meshes (igea.off by default); CGAL only.
add_executable(base_complex_benchmark base_complex_benchmark.cpp)
target_link_libraries(base_complex_benchmark PRIVATE CGAL::Mesh_parameterization)
target_compile_definitions(base_complex_benchmark PRIVATE
  MP_SHARED_MESH_DIR="${MESH_PARAMETERIZATION_SHARED_MESHES}")

# The Laplace-Beltrami eigenfunctions and the homology basis on the shared meshes; CGAL and Eigen
# only (the library's own CHOLMOD when it was configured with it).
add_executable(spectral_benchmark spectral_benchmark.cpp)
target_link_libraries(spectral_benchmark PRIVATE CGAL::Mesh_parameterization)
target_compile_definitions(spectral_benchmark PRIVATE
  MP_SHARED_MESH_DIR="${MESH_PARAMETERIZATION_SHARED_MESHES}")

# Cone singularities (place_cones, boundary_first_flattening_with_cones) on the shared closed meshes.
add_executable(bff_cones_benchmark bff_cones_benchmark.cpp)
target_link_libraries(bff_cones_benchmark PRIVATE CGAL::Mesh_parameterization)
target_compile_definitions(bff_cones_benchmark PRIVATE
  MP_SHARED_MESH_DIR="${MESH_PARAMETERIZATION_SHARED_MESHES}")

# ABF++ with cones against boundary first flattening with cones, same cones.
add_executable(abf_cones_benchmark abf_cones_benchmark.cpp)
target_link_libraries(abf_cones_benchmark PRIVATE CGAL::Mesh_parameterization)
target_compile_definitions(abf_cones_benchmark PRIVATE
  MP_SHARED_MESH_DIR="${MESH_PARAMETERIZATION_SHARED_MESHES}")

# Gu & Yau's global conformal map on the shared meshes of genus > 0; CGAL and Eigen only (the
# library's own CHOLMOD when it was configured with it).
add_executable(global_conformal_benchmark global_conformal_benchmark.cpp)
target_link_libraries(global_conformal_benchmark PRIVATE CGAL::Mesh_parameterization)
target_compile_definitions(global_conformal_benchmark PRIVATE
  MP_SHARED_MESH_DIR="${MESH_PARAMETERIZATION_SHARED_MESHES}")

# The non-linear free-border methods (minimize_distortion) on the shared open disks; CGAL and Eigen
# only (the library's own CHOLMOD when it was configured with it).
add_executable(non_linear_benchmark non_linear_benchmark.cpp)
target_link_libraries(non_linear_benchmark PRIVATE CGAL::Mesh_parameterization)
target_compile_definitions(non_linear_benchmark PRIVATE
  MP_SHARED_MESH_DIR="${MESH_PARAMETERIZATION_SHARED_MESHES}")

# bounded_distortion_charts() on the shared meshes: time, charts, seams; CGAL and Eigen only.
add_executable(bounded_distortion_benchmark bounded_distortion_benchmark.cpp)
target_link_libraries(bounded_distortion_benchmark PRIVATE CGAL::Mesh_parameterization)
target_compile_definitions(bounded_distortion_benchmark PRIVATE
  MP_SHARED_MESH_DIR="${MESH_PARAMETERIZATION_SHARED_MESHES}")

# iso_charts() (the default segmentation) on kitten, igea, bunny, cow: best time, charts, border,
# and each chart's LSCM stretch checked again; CGAL and Eigen only.
add_executable(iso_charts_benchmark iso_charts_benchmark.cpp)
target_link_libraries(iso_charts_benchmark PRIVATE CGAL::Mesh_parameterization)
target_compile_definitions(iso_charts_benchmark PRIVATE
  MP_SHARED_MESH_DIR="${MESH_PARAMETERIZATION_SHARED_MESHES}")

# The projected Newton steps of minimize_distortion() against the exact curvature of the energy
# along them (results.md); CGAL and Eigen only.
add_executable(newton_curvature_study newton_curvature_study.cpp)
target_link_libraries(newton_curvature_study PRIVATE CGAL::Mesh_parameterization)
target_compile_definitions(newton_curvature_study PRIVATE
  MP_SHARED_MESH_DIR="${MESH_PARAMETERIZATION_SHARED_MESHES}")

# What hard vertex constraints do to minimize_distortion()'s iterations (results.md, issue 34).
add_executable(pins_study pins_study.cpp)
target_link_libraries(pins_study PRIVATE CGAL::Mesh_parameterization)

# The mesh readers (read_mesh.h) and the OBJ writer (write_uv.h) against CGAL's readers, on the
# shared kitten.obj written in every format; CGAL only.
add_executable(io_benchmark io_benchmark.cpp)
target_link_libraries(io_benchmark PRIVATE CGAL::Mesh_parameterization)
target_compile_definitions(io_benchmark PRIVATE
  MP_SHARED_MESH_DIR="${PROJECT_SOURCE_DIR}/../shared/data/meshes")

# The whole process with CGAL's Surface_mesh_parameterization (read, parameterize, write an OBJ),
# against the unwrap tool in whole_process.sh; CGAL and Eigen only.
add_executable(cgal_smp_unwrap cgal_smp_unwrap.cpp)
target_link_libraries(cgal_smp_unwrap PRIVATE CGAL::CGAL Eigen3::Eigen)
target_compile_definitions(cgal_smp_unwrap PRIVATE CGAL_EIGEN3_ENABLED)

# The judges (validity/ and metrics/) on one-million-face layouts; CGAL and Eigen only.
add_executable(judges_benchmark judges_benchmark.cpp)
target_link_libraries(judges_benchmark PRIVATE CGAL::Mesh_parameterization)

find_path(MPBENCH_SUITESPARSE_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse)
find_library(MPBENCH_CHOLMOD_LIBRARY cholmod)
find_library(MPBENCH_UMFPACK_LIBRARY umfpack)
find_library(MPBENCH_AMD_LIBRARY amd)
find_library(MPBENCH_COLAMD_LIBRARY colamd)
find_library(MPBENCH_SUITESPARSECONFIG_LIBRARY suitesparseconfig)
mark_as_advanced(MPBENCH_SUITESPARSE_INCLUDE_DIR MPBENCH_CHOLMOD_LIBRARY MPBENCH_UMFPACK_LIBRARY
                 MPBENCH_AMD_LIBRARY MPBENCH_COLAMD_LIBRARY MPBENCH_SUITESPARSECONFIG_LIBRARY)

if(NOT MPBENCH_SUITESPARSE_INCLUDE_DIR OR NOT MPBENCH_CHOLMOD_LIBRARY OR NOT MPBENCH_UMFPACK_LIBRARY
   OR NOT MPBENCH_SUITESPARSECONFIG_LIBRARY)
  message(WARNING "Mesh_parameterization benchmarks need SuiteSparse (CHOLMOD and UMFPACK): not built")
  return()
endif()

add_library(mp_benchmark_suitesparse INTERFACE)
target_include_directories(mp_benchmark_suitesparse INTERFACE ${MPBENCH_SUITESPARSE_INCLUDE_DIR})
target_link_libraries(mp_benchmark_suitesparse INTERFACE
  ${MPBENCH_CHOLMOD_LIBRARY} ${MPBENCH_UMFPACK_LIBRARY} ${MPBENCH_SUITESPARSECONFIG_LIBRARY})
foreach(lib MPBENCH_AMD_LIBRARY MPBENCH_COLAMD_LIBRARY)
  if(${lib})
    target_link_libraries(mp_benchmark_suitesparse INTERFACE ${${lib}})
  endif()
endforeach()
target_link_libraries(mp_benchmark_suitesparse INTERFACE ${CMAKE_DL_LIBS})

# CGAL's Surface_mesh_parameterization needs CGAL_EIGEN3_ENABLED.
include(CGAL_Eigen3_support OPTIONAL)

add_executable(fixed_border_benchmark fixed_border_benchmark.cpp)
target_link_libraries(fixed_border_benchmark PRIVATE CGAL::Mesh_parameterization mp_benchmark_suitesparse)
if(TARGET CGAL::Eigen3_support)
  target_link_libraries(fixed_border_benchmark PRIVATE CGAL::Eigen3_support)
else()
  target_compile_definitions(fixed_border_benchmark PRIVATE CGAL_EIGEN3_ENABLED)
endif()

# lscm() vs CGAL 5.5 LSCM_parameterizer_3 vs a bare CHOLMOD solve of the same matrix.
add_executable(free_border_benchmark free_border_benchmark.cpp)
target_link_libraries(free_border_benchmark PRIVATE CGAL::Mesh_parameterization mp_benchmark_suitesparse)
if(TARGET CGAL::Eigen3_support)
  target_link_libraries(free_border_benchmark PRIVATE CGAL::Eigen3_support)
else()
  target_compile_definitions(free_border_benchmark PRIVATE CGAL_EIGEN3_ENABLED)
endif()

add_executable(solver_study solver_study.cpp)
target_link_libraries(solver_study PRIVATE CGAL::CGAL Eigen3::Eigen mp_benchmark_suitesparse)

# The package's symmetric systems (captured from the algorithms) factored by Eigen's simplicial
# LDL^T and by CHOLMOD's supernodal LL^T with two amalgamation settings: the measurements behind
# the solver thresholds and Cholmod_supernodal_llt::amalgamation_columns.
add_executable(supernodal_study supernodal_study.cpp)
target_link_libraries(supernodal_study PRIVATE CGAL::Mesh_parameterization mp_benchmark_suitesparse)
target_compile_definitions(supernodal_study PRIVATE
  MP_SHARED_MESH_DIR="${MESH_PARAMETERIZATION_SHARED_MESHES}")

# The package's own factorization kernels against SuiteSparse's on the same ordering, in whole
# calls, with the process tuning off and on (the 1.3x rule of issue 31).
add_executable(kernel_rule_benchmark kernel_rule_benchmark.cpp)
target_link_libraries(kernel_rule_benchmark PRIVATE CGAL::Mesh_parameterization mp_benchmark_suitesparse)
target_compile_definitions(kernel_rule_benchmark PRIVATE
  MP_SHARED_MESH_DIR="${MESH_PARAMETERIZATION_SHARED_MESHES}")

# Meshes with degenerate triangles: every method with mollified lengths, the collapse barrier
# and repair_flips on camel_69k (cut), camelhead, face.obj and mannequin-devil (results.md).
add_executable(degenerate_study degenerate_study.cpp)
target_link_libraries(degenerate_study PRIVATE CGAL::Mesh_parameterization)
target_compile_definitions(degenerate_study PRIVATE
  MP_SHARED_MESH_DIR="${MESH_PARAMETERIZATION_SHARED_MESHES}")
