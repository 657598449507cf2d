// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_SOLVERS_UMFPACK_SOLVER_H
#define CGAL_MESH_PARAMETERIZATION_SOLVERS_UMFPACK_SOLVER_H

/// \file umfpack_solver.h
/// Solver traits over UMFPACK's sparse LU factorization (SuiteSparse), through Eigen's
/// UmfPackSupport. Needs UMFPACK: link the `CGAL::Mesh_parameterization` CMake target, which
/// links it and defines `CGAL_MESH_PARAMETERIZATION_HAS_UMFPACK` when it is found.

#include <CGAL/Mesh_parameterization/solvers/eigen_solvers.h>
#include <CGAL/Mesh_parameterization/solvers/internal/suitesparse_tuning.h>

#include <Eigen/UmfPackSupport>

#include <string_view>

namespace CGAL {
namespace Mesh_parameterization {

/// \ingroup PkgMeshParameterizationSolvers
/// UMFPACK's multifrontal LU factorization with partial pivoting, for general square matrices;
/// with an optimized BLAS it is the fastest pivoting LU of the package on non-symmetric systems
/// (mean value, Wachspress, shape-preserving weights): 121 ms against 167 ms for Eigen's
/// `SparseLU` on a 34K-face disk, 6.6 s against 15.7 s on a 1M-face disk. Model of
/// `Sparse_solver_traits`.
struct Umfpack_lu : internal::Eigen_direct_solver<Eigen::UmfPackLU<Sparse_matrix>, false>
{
  using Base = internal::Eigen_direct_solver<Eigen::UmfPackLU<Sparse_matrix>, false>;

  /// whether SuiteSparse allocates its large blocks on transparent huge pages (Linux), as
  /// `Cholmod_supernodal_llt::huge_pages` does. On the test machine, where the first touch of a
  /// 4 KB page is slow, the LU of a 17K-vertex mesh matrix takes 48 to 67 ms instead of 78 to
  /// 83 ms, and of a 273K-vertex one 1.5 to 2.5 s instead of 2.4 to 2.5 s
  bool huge_pages = true;

  std::string_view name() const { return "UMFPACK LU"; }

  bool factor(const Matrix& A)
  {
    if(huge_pages) internal::use_huge_pages_in_suitesparse();
    return Base::factor(A);
  }
  bool refactor(const Matrix& A)
  {
    if(huge_pages) internal::use_huge_pages_in_suitesparse();
    return Base::refactor(A);
  }
};

} // namespace Mesh_parameterization
} // namespace CGAL

#endif
