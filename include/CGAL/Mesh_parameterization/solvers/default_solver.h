// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_SOLVERS_DEFAULT_SOLVER_H
#define CGAL_MESH_PARAMETERIZATION_SOLVERS_DEFAULT_SOLVER_H

/// \file default_solver.h
/// The solver traits used when the `solver` named parameter is not given.

#include <CGAL/Mesh_parameterization/solvers/eigen_solvers.h>
#ifdef CGAL_MESH_PARAMETERIZATION_HAS_CHOLMOD
#include <CGAL/Mesh_parameterization/solvers/cholmod_solver.h>
#endif

#include <string_view>

namespace CGAL {
namespace Mesh_parameterization {

/// \ingroup PkgMeshParameterizationSolvers
/// The default solver traits: for a symmetric system, `Cholmod_supernodal_llt` when the package
/// was configured with CHOLMOD (`CGAL_MESH_PARAMETERIZATION_HAS_CHOLMOD`), else
/// `Eigen_simplicial_ldlt`; for a non-symmetric system, `Eigen_sparse_lu`. The algorithm tells
/// it which through `set_symmetric()`. Model of `Sparse_solver_traits`.
struct Default_solver
{
#ifdef CGAL_MESH_PARAMETERIZATION_HAS_CHOLMOD
  using Symmetric_solver = Cholmod_supernodal_llt;
#else
  using Symmetric_solver = Eigen_simplicial_ldlt;
#endif
  using General_solver = Eigen_sparse_lu;
  using Matrix = Sparse_matrix;
  using Dense_matrix = Mesh_parameterization::Dense_matrix;
  static constexpr bool requires_symmetric = false;

  /// tells whether the next matrix to factor is symmetric
  void set_symmetric(bool s) { symmetric = s; }
  std::string_view name() const { return symmetric ? sym.name() : general.name(); }
  bool factor(const Matrix& A) { return symmetric ? sym.factor(A) : general.factor(A); }
  bool solve(const Dense_matrix& B, Dense_matrix& X)
  {
    return symmetric ? sym.solve(B, X) : general.solve(B, X);
  }

  bool symmetric = false;
  Symmetric_solver sym;
  General_solver general;
};

} // namespace Mesh_parameterization
} // namespace CGAL

#endif
