// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_SOLVERS_DEFAULT_SOLVER_H
#define CGAL_MESH_PARAMETERIZATION_SOLVERS_DEFAULT_SOLVER_H

/// \file default_solver.h
/// The solver traits used when the `solver` named parameter is not given.

#include <CGAL/Mesh_parameterization/solvers/eigen_solvers.h>
#include <CGAL/Mesh_parameterization/solvers/unpivoted_ldu.h>
#ifdef CGAL_MESH_PARAMETERIZATION_HAS_CHOLMOD
#include <CGAL/Mesh_parameterization/solvers/cholmod_solver.h>
#endif
#ifdef CGAL_MESH_PARAMETERIZATION_HAS_UMFPACK
#include <CGAL/Mesh_parameterization/solvers/umfpack_solver.h>
#endif

#include <cstddef>
#include <limits>
#include <string_view>

namespace CGAL {
namespace Mesh_parameterization {

/// \ingroup PkgMeshParameterizationSolvers
/// The default solver traits, chosen by measurement (benchmark/Mesh_parameterization):
/// - a symmetric system of fewer than `supernodal_threshold` unknowns: `Eigen_simplicial_ldlt`
///   (below 100K unknowns neither wins throughout on the LSCM systems: `lscm()` on face.obj,
///   34K faces, best of 5 in one process, 59 ms simplicial against 89 ms supernodal; on
///   stanford-bunny.obj, 69K faces, one call in each of 5 fresh processes, 433 to 637 ms against
///   273 to 412 ms, while up to beetle.off, 39K faces, the simplicial one still wins there);
/// - a larger symmetric system: `Cholmod_supernodal_llt` (AMD ordering) when the package was
///   configured with CHOLMOD (`CGAL_MESH_PARAMETERIZATION_HAS_CHOLMOD`), else
///   `Eigen_simplicial_ldlt`;
/// - a non-symmetric system of fewer than `supernodal_threshold` unknowns: `Unpivoted_ldu`
///   (0.36 to 0.40 times the time of UMFPACK on meshes of 22K to 34K faces), and if it
///   meets a pivot that is not clearly non-zero, a pivoting LU;
/// - a larger non-symmetric system, or that fallback: `Umfpack_lu` when configured with UMFPACK
///   (`CGAL_MESH_PARAMETERIZATION_HAS_UMFPACK`), else `Eigen_sparse_lu` (the simplicial
///   \f$ LDU \f$ does not scale to a million faces as the multifrontal LU does);
/// - a complex Hermitian system (`factor_hermitian()`: the conformal systems, see
///   `Hermitian_solver_traits`): `Eigen_simplicial_ldlt` below `hermitian_supernodal_threshold`
///   complex unknowns, else `Cholmod_supernodal_llt` when configured with CHOLMOD.
///
/// The algorithm says which through `set_symmetric()`; `name()` names the solver that ran.
/// Model of `Sparse_solver_traits` and `Hermitian_solver_traits`.
struct Default_solver
{
  using Matrix = Sparse_matrix;
  using Dense_matrix = Mesh_parameterization::Dense_matrix;
  static constexpr bool requires_symmetric = false;

#ifdef CGAL_MESH_PARAMETERIZATION_HAS_UMFPACK
  using General_solver = Umfpack_lu;
#else
  using General_solver = Eigen_sparse_lu;
#endif

  /// systems with at least this many unknowns use the supernodal Cholesky (symmetric) or the
  /// multifrontal LU (non-symmetric) factorization
  Eigen::Index supernodal_threshold = 100000;

  /// tells whether the next matrix to factor is symmetric
  void set_symmetric(bool s) { symmetric = s; }
  /// tells that the next non-symmetric matrix may need pivoting (it is not an M-matrix like
  /// those of positive barycentric weights), so that `Unpivoted_ldu` is not tried
  void set_pivoting_needed(bool p) { pivoting_needed = p; }

  std::string_view name() const
  {
    if(!symmetric) return use_ldu ? ldu.name() : general.name();
#ifdef CGAL_MESH_PARAMETERIZATION_HAS_CHOLMOD
    if(use_supernodal) return supernodal.name();
#endif
    return simplicial.name();
  }

  bool factor(const Matrix& A)
  {
    if(!symmetric) {
      use_ldu = !pivoting_needed && A.rows() < supernodal_threshold && ldu.factor(A);
      return use_ldu || general.factor(A);
    }
#ifdef CGAL_MESH_PARAMETERIZATION_HAS_CHOLMOD
    use_supernodal = A.rows() >= supernodal_threshold;
    if(use_supernodal) return supernodal.factor(A);
#endif
    return simplicial.factor(A);
  }

  /// factors a matrix with the same pattern and symmetry as the last one, keeping the
  /// symbolic analysis of the symmetric factorizations
  bool refactor(const Matrix& A)
  {
    if(!symmetric) return factor(A);
#ifdef CGAL_MESH_PARAMETERIZATION_HAS_CHOLMOD
    if(use_supernodal) return supernodal.refactor(A);
#endif
    return simplicial.refactor(A);
  }
  using Complex_matrix = Complex_sparse_matrix;
  using Complex_dense_matrix = Mesh_parameterization::Complex_dense_matrix;

  /// Hermitian systems with at least this many (complex) unknowns use the supernodal Cholesky
  /// factorization. Measured on the LSCM systems, best of 5 `lscm()` calls: the simplicial
  /// \f$ LDL^T \f$ is faster or within 10% up to beetle.off (19.9K unknowns: 81 ms against
  /// 93 ms; camelhead.off, 11.4K, and face.obj, 17.2K, within 10%), the supernodal one from
  /// stanford-bunny.obj (34.8K: 196 ms against 352 ms)
  Eigen::Index hermitian_supernodal_threshold = 25000;

  /// factors a complex Hermitian matrix (its lower triangle), see `Hermitian_solver_traits`
  bool factor_hermitian(const Complex_matrix& A)
  {
    symmetric = true;
#ifdef CGAL_MESH_PARAMETERIZATION_HAS_CHOLMOD
    use_supernodal = A.rows() >= hermitian_supernodal_threshold;
    if(use_supernodal) return supernodal.factor_hermitian(A);
#endif
    return simplicial.factor_hermitian(A);
  }
  /// solves with the Hermitian matrix last factored
  bool solve_hermitian(const Complex_dense_matrix& B, Complex_dense_matrix& X)
  {
#ifdef CGAL_MESH_PARAMETERIZATION_HAS_CHOLMOD
    if(use_supernodal) return supernodal.solve_hermitian(B, X);
#endif
    return simplicial.solve_hermitian(B, X);
  }

  bool solve(const Dense_matrix& B, Dense_matrix& X)
  {
    if(!symmetric) return use_ldu ? ldu.solve(B, X) : general.solve(B, X);
#ifdef CGAL_MESH_PARAMETERIZATION_HAS_CHOLMOD
    if(use_supernodal) return supernodal.solve(B, X);
#endif
    return simplicial.solve(B, X);
  }
  /// whether the symmetric matrix last factored is positive definite (false after a
  /// non-symmetric one)
  bool is_positive_definite() const
  {
    if(!symmetric) return false;
#ifdef CGAL_MESH_PARAMETERIZATION_HAS_CHOLMOD
    if(use_supernodal) return supernodal.is_positive_definite();
#endif
    return simplicial.is_positive_definite();
  }
  /// the number of negative eigenvalues of the symmetric matrix last factored, when the
  /// factorization tells it (`Eigen_simplicial_ldlt::negative_pivots()`); the largest
  /// `std::size_t` when it does not (a failed or non-symmetric factorization, or the supernodal
  /// \f$ LL^T \f$ of an indefinite matrix)
  std::size_t negative_pivots() const
  {
    if(!symmetric) return std::numeric_limits<std::size_t>::max();
#ifdef CGAL_MESH_PARAMETERIZATION_HAS_CHOLMOD
    if(use_supernodal) return supernodal.negative_pivots();
#endif
    return simplicial.negative_pivots();
  }

private:
  bool symmetric = false;
  bool pivoting_needed = false;
  bool use_supernodal = false;
  bool use_ldu = false;
  Unpivoted_ldu ldu;
  Eigen_simplicial_ldlt simplicial;
#ifdef CGAL_MESH_PARAMETERIZATION_HAS_CHOLMOD
  Cholmod_supernodal_llt supernodal;
#endif
  General_solver general;
};

} // namespace Mesh_parameterization
} // namespace CGAL

#endif
