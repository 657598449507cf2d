// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_SOLVERS_SUITESPARSE_TUNING_H
#define CGAL_MESH_PARAMETERIZATION_SOLVERS_SUITESPARSE_TUNING_H

/// \file suitesparse_tuning.h
/// `tune_suitesparse_for_this_process()`: the one call that lets the package change how
/// SuiteSparse, OpenBLAS and the OpenMP runtime behave in the whole process.

#include <CGAL/Mesh_parameterization/solvers/internal/solver_threads.h>
#if defined(CGAL_MESH_PARAMETERIZATION_HAS_CHOLMOD) || defined(CGAL_MESH_PARAMETERIZATION_HAS_UMFPACK)
#include <CGAL/Mesh_parameterization/solvers/internal/huge_page_allocator.h>
#endif

namespace CGAL {
namespace Mesh_parameterization {

/// \ingroup PkgMeshParameterizationSolvers
/// What `tune_suitesparse_for_this_process()` changed.
struct Suitesparse_tuning
{
  /// SuiteSparse's allocators are the package's huge-page allocators
  bool huge_page_allocators = false;
  /// the solver traits limit OpenBLAS and CHOLMOD's OpenMP regions to one thread during their calls
  bool thread_limits = false;
};

/// \ingroup PkgMeshParameterizationSolvers
/// Tunes SuiteSparse (CHOLMOD, UMFPACK) and the libraries under it for the sparse systems of
/// mesh parameterization, in the whole process. For applications, such as the `unwrap` tool,
/// which call it once at the start of `main()`, before any SuiteSparse call; not for libraries,
/// which must leave the process's state to the application. Without this call no function of the
/// package changes any state of the process beyond its own objects.
///
/// It changes two things, for the rest of the process and for every user of these libraries in it:
/// - SuiteSparse's allocators (`SuiteSparse_config.malloc_func` and the others), if they are still
///   the C library's: blocks of 2 MB and more get a mapping of their own (`mmap`), aligned on 2 MB
///   and advised to transparent huge pages (`madvise(MADV_HUGEPAGE)`, Linux), the smaller ones
///   come from `malloc`. A new factor is written page by page, and with 4 KB pages the page
///   faults cost about as much as the factorization itself on large meshes.
/// - From then on, the solver traits of the package limit OpenBLAS to one thread
///   (`openblas_set_num_threads()`) and make the OpenMP parallel regions of the calling thread
///   inactive (`omp_set_max_active_levels(0)`, which Debian's CHOLMOD opens on every supernode)
///   for the duration of each of their calls, and restore the previous settings after it: on the
///   small supernodes of mesh matrices, starting and joining those threads costs more than they
///   compute. The controls are found among the functions the process has loaded; where they do
///   not exist (another BLAS, no OpenMP), nothing is limited. The package's own threads, which
///   follow the `ConcurrencyTag` of each call, are not affected.
///
/// The figures that justify both are in `benchmark/Mesh_parameterization/results.md`. Calling it
/// again changes nothing more; an allocator the application installed in SuiteSparse is left in
/// place. It must not be called while another thread uses SuiteSparse.
/// \return what is tuned after the call (false members: not available in this build or process)
inline Suitesparse_tuning tune_suitesparse_for_this_process()
{
  Suitesparse_tuning t;
#if defined(CGAL_MESH_PARAMETERIZATION_HAS_CHOLMOD) || defined(CGAL_MESH_PARAMETERIZATION_HAS_UMFPACK)
  t.huge_page_allocators = internal::install_huge_page_allocators_in_suitesparse();
#endif
  internal::solver_thread_limits_enabled() = true;
  const internal::Thread_control_functions& f = internal::Thread_control_functions::instance();
  t.thread_limits = f.blas_set != nullptr || f.omp_set_levels != nullptr;
  return t;
}

} // namespace Mesh_parameterization
} // namespace CGAL

#endif // CGAL_MESH_PARAMETERIZATION_SOLVERS_SUITESPARSE_TUNING_H
