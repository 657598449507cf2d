// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_SOLVERS_DEFAULT_NONSYMMETRIC_SOLVER_H
#define CGAL_MESH_PARAMETERIZATION_SOLVERS_DEFAULT_NONSYMMETRIC_SOLVER_H

/// \file default_nonsymmetric_solver.h
/// The solver traits the algorithms use by default for their non-symmetric systems.

#include <CGAL/Mesh_parameterization/solvers/eigen_solvers.h>
#ifdef CGAL_MESH_PARAMETERIZATION_HAS_CHOLMOD
#include <CGAL/Mesh_parameterization/solvers/supernodal_unpivoted_ldu.h>
#endif
#ifdef CGAL_MESH_PARAMETERIZATION_HAS_UMFPACK
#include <CGAL/Mesh_parameterization/solvers/umfpack_solver.h>
#endif

#include <string_view>

namespace CGAL {
namespace Mesh_parameterization {

/// \ingroup PkgMeshParameterizationSolvers
/// The default solver traits of non-symmetric systems (the non-symmetric part of
/// `Default_solver`): when the package was configured with CHOLMOD
/// (`CGAL_MESH_PARAMETERIZATION_HAS_CHOLMOD`) and the caller did not say that the matrix may need
/// pivoting (`set_pivoting_needed()`), `Supernodal_unpivoted_ldu`, which refuses a pivot that is not
/// clearly non-zero; then, or without CHOLMOD, a pivoting LU: `Umfpack_lu` when configured with
/// UMFPACK (`CGAL_MESH_PARAMETERIZATION_HAS_UMFPACK`), else `Eigen_sparse_lu`. `name()` names the
/// factorization that ran. Model of `Sparse_solver_traits`.
///
/// Use it as `Default_nonsymmetric_solver`; the template parameter only defers the compilation of
/// its members to the translation units that call them.
template <typename Instantiate_on_use = void>
struct Basic_default_nonsymmetric_solver
{
  /// the sparse matrix type
  using Matrix = Sparse_matrix;
  /// the dense matrix type of right-hand sides and solutions
  using Dense_matrix = Mesh_parameterization::Dense_matrix;
  /// whether the matrices given to `factor()` must be symmetric
  static constexpr bool requires_symmetric = false;
  /// the pivoting LU that takes over on a doubtful pivot
#ifdef CGAL_MESH_PARAMETERIZATION_HAS_UMFPACK
  using Pivoting_solver = Umfpack_lu;
#else
  using Pivoting_solver = Eigen_sparse_lu;
#endif

  /// tells that the next matrices may need pivoting (they are not M-matrices like those of
  /// positive barycentric weights), so that no factorization without pivoting is tried
  void set_pivoting_needed(bool p) { pivoting_needed = p; }

  /// the name that results and reports give
  std::string_view name() const
  {
#ifdef CGAL_MESH_PARAMETERIZATION_HAS_CHOLMOD
    if(use_unpivoted) return unpivoted.name();
#endif
    return pivoting.name();
  }

  /// factors `A`; false if the factorization fails
  bool factor(const Matrix& A)
  {
#ifdef CGAL_MESH_PARAMETERIZATION_HAS_CHOLMOD
    use_unpivoted = !pivoting_needed && Supernodal_unpivoted_ldu::is_available() && unpivoted.factor(A);
    if(use_unpivoted) return true; // else a doubtful pivot, or no dense kernels: the pivoting LU
#endif
    return pivoting.factor(A);
  }

  /// solves for each column of `B` with the last factorization into `X`; false on failure
  bool solve(const Dense_matrix& B, Dense_matrix& X)
  {
#ifdef CGAL_MESH_PARAMETERIZATION_HAS_CHOLMOD
    if(use_unpivoted) return unpivoted.solve(B, X);
#endif
    return pivoting.solve(B, X);
  }

private:
  bool pivoting_needed = false;
#ifdef CGAL_MESH_PARAMETERIZATION_HAS_CHOLMOD
  bool use_unpivoted = false;
  Supernodal_unpivoted_ldu unpivoted;
#endif
  Pivoting_solver pivoting;
};

/// \ingroup PkgMeshParameterizationSolvers
/// The default solver traits of non-symmetric systems: see `Basic_default_nonsymmetric_solver`.
using Default_nonsymmetric_solver = Basic_default_nonsymmetric_solver<>;

} // namespace Mesh_parameterization
} // namespace CGAL

#endif // CGAL_MESH_PARAMETERIZATION_SOLVERS_DEFAULT_NONSYMMETRIC_SOLVER_H
