// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_SOLVERS_INTERNAL_DENSE_KERNELS_H
#define CGAL_MESH_PARAMETERIZATION_SOLVERS_INTERNAL_DENSE_KERNELS_H

// The BLAS and LAPACK routines of the package's supernodal factorizations and solves, looked up at
// run time among the functions the process has loaded (CHOLMOD links both: see loaded_function()),
// so that nothing more needs to be linked; where one is missing, the callers use CHOLMOD's own
// numeric factorization and solves.

#include <CGAL/Mesh_parameterization/solvers/internal/solver_threads.h>

#include <Eigen/Core>

#include <cstddef>
#include <type_traits>

namespace CGAL {
namespace Mesh_parameterization {
namespace internal {

// the dense kernels, Fortran calling convention (a hidden length after the other arguments for
// each character argument, as gfortran passes them)
template <typename Scalar>
struct Dense_cholesky_kernels
{
  using Real = typename Eigen::NumTraits<Scalar>::Real;
  using Length = std::size_t;
  // SYRK (real) or HERK (complex): C = alpha A A^H + beta C, lower triangle; alpha, beta real
  using Rank_update = void (*)(const char*, const char*, const int*, const int*, const Real*, const Scalar*,
                               const int*, const Real*, Scalar*, const int*, Length, Length);
  using Gemm = void (*)(const char*, const char*, const int*, const int*, const int*, const Scalar*, const Scalar*,
                        const int*, const Scalar*, const int*, const Scalar*, Scalar*, const int*, Length, Length);
  using Trsm = void (*)(const char*, const char*, const char*, const char*, const int*, const int*, const Scalar*,
                        const Scalar*, const int*, Scalar*, const int*, Length, Length, Length, Length);
  using Potrf = void (*)(const char*, const int*, Scalar*, const int*, int*, Length);
  Rank_update rank_update = nullptr;
  Gemm gemm = nullptr;
  Trsm trsm = nullptr;
  Potrf potrf = nullptr;

  bool found() const { return rank_update && gemm && trsm && potrf; }

  static const Dense_cholesky_kernels& instance()
  {
    static const Dense_cholesky_kernels k = [] {
      Dense_cholesky_kernels r;
      constexpr bool complex = Eigen::NumTraits<Scalar>::IsComplex;
      r.rank_update = loaded_function<Rank_update>(complex ? "zherk_" : "dsyrk_");
      r.gemm = loaded_function<Gemm>(complex ? "zgemm_" : "dgemm_");
      r.trsm = loaded_function<Trsm>(complex ? "ztrsm_" : "dtrsm_");
      r.potrf = loaded_function<Potrf>(complex ? "zpotrf_" : "dpotrf_");
      return r;
    }();
    return k;
  }
};

// Whether supernodal_cholesky() can run for this scalar type (its kernels were found).
template <typename Scalar>
bool has_supernodal_cholesky()
{
  return Dense_cholesky_kernels<Scalar>::instance().found();
}

// The BLAS level-2 kernels of supernodal_solve() on large supernodes, in double or single
// precision.
template <typename Real>
struct Supernodal_solve_kernels
{
  using Length = std::size_t;
  using Trsv = void (*)(const char*, const char*, const char*, const int*, const Real*, const int*, Real*,
                        const int*, Length, Length, Length);
  using Gemv = void (*)(const char*, const int*, const int*, const Real*, const Real*, const int*, const Real*,
                        const int*, const Real*, Real*, const int*, Length);
  Trsv trsv = nullptr;
  Gemv gemv = nullptr;

  bool found() const { return trsv && gemv; }

  static const Supernodal_solve_kernels& instance()
  {
    static const Supernodal_solve_kernels k = [] {
      Supernodal_solve_kernels r;
      constexpr bool single = std::is_same_v<Real, float>;
      r.trsv = loaded_function<Trsv>(single ? "strsv_" : "dtrsv_");
      r.gemv = loaded_function<Gemv>(single ? "sgemv_" : "dgemv_");
      return r;
    }();
    return k;
  }
};

} // namespace internal
} // namespace Mesh_parameterization
} // namespace CGAL

#endif // CGAL_MESH_PARAMETERIZATION_SOLVERS_INTERNAL_DENSE_KERNELS_H
