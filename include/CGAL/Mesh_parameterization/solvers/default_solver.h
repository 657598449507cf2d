// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_SOLVERS_DEFAULT_SOLVER_H
#define CGAL_MESH_PARAMETERIZATION_SOLVERS_DEFAULT_SOLVER_H

/// \file default_solver.h
/// The solver traits used when the `solver` named parameter is not given.

#include <CGAL/Mesh_parameterization/solvers/default_nonsymmetric_solver.h>
#include <CGAL/Mesh_parameterization/solvers/default_symmetric_solver.h>

#include <cstddef>
#include <limits>
#include <string_view>
#include <type_traits>

namespace CGAL {
namespace Mesh_parameterization {

/// \ingroup PkgMeshParameterizationSolvers
/// The default solver traits: `symmetric` (a `Default_symmetric_solver`) for the symmetric and
/// Hermitian systems, `nonsymmetric` (a `Default_nonsymmetric_solver`) for the others; the caller
/// says which through `set_symmetric()`. An algorithm that knows the kind of its system when it is
/// compiled (`barycentric_map()` from its weights, the symmetric systems of `lscm()`,
/// `minimize_distortion()`, `abf_plus_plus()`) uses the part it needs as its default directly, so
/// that the other part is not compiled; given a `Default_solver`, it uses both. `name()` names the
/// factorization that ran. Model of `Sparse_solver_traits` and `Hermitian_solver_traits`.
///
/// Use it as `Default_solver`; the template parameter only defers the compilation of its members
/// to the translation units that call them.
template <typename Instantiate_on_use = void>
struct Basic_default_solver
{
  /// the sparse matrix type
  using Matrix = Sparse_matrix;
  /// the dense matrix type of right-hand sides and solutions
  using Dense_matrix = Mesh_parameterization::Dense_matrix;
  /// the complex sparse matrix type of the Hermitian systems
  using Complex_matrix = Complex_sparse_matrix;
  /// the complex dense matrix type of their right-hand sides and solutions
  using Complex_dense_matrix = Mesh_parameterization::Complex_dense_matrix;
  /// whether the matrices given to `factor()` must be symmetric
  static constexpr bool requires_symmetric = false;

  /// the solver of the symmetric and Hermitian systems, with its thresholds
  Default_symmetric_solver symmetric;
  /// the solver of the non-symmetric systems
  Default_nonsymmetric_solver nonsymmetric;

  /// tells whether the next matrix to factor is symmetric
  void set_symmetric(bool s) { is_symmetric = s; }
  /// see `Basic_default_nonsymmetric_solver::set_pivoting_needed()`
  void set_pivoting_needed(bool p) { nonsymmetric.set_pivoting_needed(p); }
  /// see `Basic_default_symmetric_solver::set_inertia_needed()`
  void set_inertia_needed(bool n) { symmetric.set_inertia_needed(n); }
  /// see `Basic_default_symmetric_solver::set_block_size()`
  void set_block_size(int b) { symmetric.set_block_size(b); }
  /// see `Basic_default_symmetric_solver::set_concurrent_subtrees()`
  void set_concurrent_subtrees(bool c) { symmetric.set_concurrent_subtrees(c); }

  /// the name that results and reports give
  std::string_view name() const { return is_symmetric ? symmetric.name() : nonsymmetric.name(); }

  /// factors `A`; false if the factorization fails
  bool factor(const Matrix& A) { return is_symmetric ? symmetric.factor(A) : nonsymmetric.factor(A); }
  /// see `Basic_default_symmetric_solver::analyze()`; false for a non-symmetric matrix
  bool analyze(const Matrix& A) { return is_symmetric && symmetric.analyze(A); }
  /// factors a matrix with the same pattern and symmetry as the last one, keeping the symbolic
  /// analysis of the symmetric factorizations
  bool refactor(const Matrix& A) { return is_symmetric ? symmetric.refactor(A) : nonsymmetric.factor(A); }
  /// solves for each column of `B` with the last factorization into `X`; false on failure
  bool solve(const Dense_matrix& B, Dense_matrix& X)
  {
    return is_symmetric ? symmetric.solve(B, X) : nonsymmetric.solve(B, X);
  }
  /// see `Basic_default_symmetric_solver::solve_in_single_precision()`
  bool solve_in_single_precision(const Dense_matrix& B, Dense_matrix& X)
  {
    return is_symmetric ? symmetric.solve_in_single_precision(B, X) : nonsymmetric.solve(B, X);
  }
  /// whether the symmetric matrix last factored is positive definite (false after a
  /// non-symmetric one)
  bool is_positive_definite() const { return is_symmetric && symmetric.is_positive_definite(); }
  /// see `Basic_default_symmetric_solver::negative_pivots()`; the largest `std::size_t` after a
  /// non-symmetric matrix
  std::size_t negative_pivots() const
  {
    return is_symmetric ? symmetric.negative_pivots() : std::numeric_limits<std::size_t>::max();
  }
  /// factors a complex Hermitian matrix (its lower triangle), see `Hermitian_solver_traits`
  bool factor_hermitian(const Complex_matrix& A)
  {
    is_symmetric = true;
    return symmetric.factor_hermitian(A);
  }
  /// solves with the Hermitian matrix last factored
  bool solve_hermitian(const Complex_dense_matrix& B, Complex_dense_matrix& X) { return symmetric.solve_hermitian(B, X); }

private:
  bool is_symmetric = false;
};

/// \ingroup PkgMeshParameterizationSolvers
/// The default solver traits: see `Basic_default_solver`.
using Default_solver = Basic_default_solver<>;

namespace internal {

// The default solver of an algorithm whose systems are symmetric (or Hermitian) when `symmetric`,
// else non-symmetric: only that part of Default_solver is compiled.
template <bool symmetric>
using Default_solver_for = std::conditional_t<symmetric, Default_symmetric_solver, Default_nonsymmetric_solver>;

} // namespace internal

} // namespace Mesh_parameterization
} // namespace CGAL

#endif // CGAL_MESH_PARAMETERIZATION_SOLVERS_DEFAULT_SOLVER_H
