// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_SOLVERS_UMFPACK_SOLVER_H
#define CGAL_MESH_PARAMETERIZATION_SOLVERS_UMFPACK_SOLVER_H

/// \file umfpack_solver.h
/// Solver traits over UMFPACK's sparse LU factorization (SuiteSparse), through Eigen's
/// UmfPackSupport. Needs UMFPACK: link the `CGAL::Mesh_parameterization` CMake target, which
/// links it and defines `CGAL_MESH_PARAMETERIZATION_HAS_UMFPACK` when it is found.

#include <CGAL/Mesh_parameterization/solvers/eigen_solvers.h>

#include <Eigen/UmfPackSupport>

#include <string_view>

namespace CGAL {
namespace Mesh_parameterization {

/// \ingroup PkgMeshParameterizationSolvers
/// UMFPACK's multifrontal LU factorization with partial pivoting, for general square matrices;
/// with an optimized BLAS it is the fastest pivoting LU of the package on non-symmetric systems
/// (mean value, Wachspress, shape-preserving weights), faster than Eigen's `SparseLU` on large
/// meshes (benchmark/Mesh_parameterization/solver_study.cpp). Model of `Sparse_solver_traits`.
struct Umfpack_lu : internal::Eigen_direct_solver<Eigen::UmfPackLU<Sparse_matrix>, false>
{
  /// \cond SKIP_IN_MANUAL
  using Base = internal::Eigen_direct_solver<Eigen::UmfPackLU<Sparse_matrix>, false>;
  /// \endcond

  /// the name that results and reports give
  std::string_view name() const { return "UMFPACK LU"; }
};

} // namespace Mesh_parameterization
} // namespace CGAL

#endif
