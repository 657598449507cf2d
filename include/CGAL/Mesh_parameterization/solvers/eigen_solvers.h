// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_SOLVERS_EIGEN_SOLVERS_H
#define CGAL_MESH_PARAMETERIZATION_SOLVERS_EIGEN_SOLVERS_H

/// \file eigen_solvers.h
/// Solver traits over Eigen's sparse direct and iterative solvers.

#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <Eigen/SparseLU>

#include <algorithm>
#include <complex>
#include <cstddef>
#include <limits>
#include <memory>
#include <string_view>

namespace CGAL {
namespace Mesh_parameterization {

/// \ingroup PkgMeshParameterizationSolvers
/// The sparse matrix type of every solver traits class of the package.
using Sparse_matrix = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;
/// \ingroup PkgMeshParameterizationSolvers
/// The dense right-hand-side and solution type: one column per coordinate (u and v).
using Dense_matrix = Eigen::MatrixXd;
/// \ingroup PkgMeshParameterizationSolvers
/// The complex sparse matrix type of the Hermitian factorizations (`Hermitian_solver_traits`).
using Complex_sparse_matrix = Eigen::SparseMatrix<std::complex<double>, Eigen::ColMajor, int>;
/// \ingroup PkgMeshParameterizationSolvers
/// The complex dense right-hand-side and solution type of the Hermitian solves.
using Complex_dense_matrix = Eigen::MatrixXcd;

namespace internal {

inline bool all_finite(const Dense_matrix& X) { return X.allFinite(); }

// A direct Eigen solver: analyze + factorize once, then solve every column. Its matrices are
// those of the Eigen solver (real, or complex for the Hermitian factorization).
template <typename Solver, bool symmetric>
struct Eigen_direct_solver
{
  /// the sparse matrix type
  using Matrix = typename Solver::MatrixType;
  /// the dense matrix type of right-hand sides and solutions
  using Dense_matrix = Eigen::Matrix<typename Matrix::Scalar, Eigen::Dynamic, Eigen::Dynamic>;
  /// whether the matrices given to `factor()` must be symmetric
  static constexpr bool requires_symmetric = symmetric;

  /// factors `A`; false if the factorization fails
  bool factor(const Matrix& A)
  {
    solver = std::make_shared<Solver>();
    solver->compute(A);
    return solver->info() == Eigen::Success;
  }
  // The ordering and symbolic analysis alone; refactor() then factors a matrix of this pattern.
  bool analyze(const Matrix& A)
  {
    solver = std::make_shared<Solver>();
    solver->analyzePattern(A);
    return solver->info() == Eigen::Success;
  }
  // The same with a given fill-reducing ordering (see Simplicial_ldlt::analyze_pattern_ordered()).
  template <typename Permutation>
  bool analyze(const Matrix& A, const Permutation& ordering)
  {
    solver = std::make_shared<Solver>();
    solver->analyze_pattern_ordered(A, ordering);
    return solver->info() == Eigen::Success;
  }
  // A matrix with the pattern of the last one factored (or analyzed): the ordering and symbolic
  // analysis are kept, only the numeric factorization is redone.
  bool refactor(const Matrix& A)
  {
    if(!solver) return factor(A);
    solver->factorize(A);
    return solver->info() == Eigen::Success;
  }
  /// solves for each column of `B` with the last factorization into `X`; false on failure
  bool solve(const Dense_matrix& B, Dense_matrix& X)
  {
    if(!solver) return false;
    X = solver->solve(B);
    return solver->info() == Eigen::Success && X.allFinite();
  }

  // Eigen's solvers are not copyable; traits are (they are passed by value as options), so the
  // factorization lives behind a pointer, created by factor().
  /// \cond SKIP_IN_MANUAL
  std::shared_ptr<Solver> solver;
  /// \endcond
};

// Eigen's SimplicialLDLT, which also tells the size of its factor, and can be given the ordering
// of its analysis: a caller that learns the size of the factor elsewhere (CHOLMOD's symbolic
// analysis) chooses the factorization without allocating this one's factor, whose complex values
// Eigen's analysis writes, zeros, page by page.
template <typename M>
struct Simplicial_ldlt : Eigen::SimplicialLDLT<M>
{
  /// \cond SKIP_IN_MANUAL
  using Base = Eigen::SimplicialLDLT<M>;
  /// \endcond
  using Permutation = Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, typename M::StorageIndex>;

  // the entries of L below the diagonal, known from analyzePattern() on
  Eigen::Index factor_entries() const { return this->m_matrix.nonZeros(); }

  // analyzePattern() with the ordering `inverse`: its k-th index is the row of `a` that comes
  // k-th in the factor (Eigen's inverse permutation, CHOLMOD's `Perm`)
  void analyze_pattern_ordered(const M& a, const Permutation& inverse)
  {
    this->m_Pinv = inverse;
    this->m_P = inverse.inverse();
    typename Base::CholMatrixType ap(a.rows(), a.cols());
    ap.template selfadjointView<Eigen::Upper>() = a.template selfadjointView<Eigen::Lower>().twistedBy(this->m_P);
    this->analyzePattern_preordered(ap, true);
  }
};

} // namespace internal

/// \ingroup PkgMeshParameterizationSolvers
/// Eigen's `SimplicialLDLT` (AMD ordering): a sparse Cholesky factorization for symmetric
/// positive definite matrices, and complex Hermitian ones. `Default_solver` uses it for small
/// symmetric systems, and for all of them when CHOLMOD is not available. Model of
/// `Sparse_solver_traits` and `Hermitian_solver_traits`.
///
/// Use it as `Eigen_simplicial_ldlt`; the template parameter only defers the compilation of its
/// members to the translation units that call them.
template <typename Instantiate_on_use = void>
struct Basic_eigen_simplicial_ldlt : internal::Eigen_direct_solver<internal::Simplicial_ldlt<Sparse_matrix>, true>
{
  /// the complex sparse matrix type of the Hermitian systems
  using Complex_matrix = Complex_sparse_matrix;
  /// the complex dense matrix type of their right-hand sides and solutions
  using Complex_dense_matrix = Mesh_parameterization::Complex_dense_matrix;

  /// the name that results and reports give
  std::string_view name() const { return "Eigen SimplicialLDLT"; }

  /// factors a complex Hermitian matrix, of which only the lower triangle is read (see
  /// `Hermitian_solver_traits`)
  bool factor_hermitian(const Complex_matrix& A) { return hermitian.factor(A); }
  /// solves with the Hermitian matrix last factored
  bool solve_hermitian(const Complex_dense_matrix& B, Complex_dense_matrix& X) { return hermitian.solve(B, X); }

  /// whether the matrix last factored is positive definite: every pivot of \f$ LDL^T \f$ is
  /// positive (the factorization itself also goes through for some indefinite matrices)
  bool is_positive_definite() const { return negative_pivots() == 0; }
  /// the number of pivots of \f$ LDL^T \f$ that are not positive: the number of negative
  /// eigenvalues of the matrix last factored (Sylvester's law of inertia) when none is zero;
  /// the largest `std::size_t` if the factorization failed
  std::size_t negative_pivots() const
  {
    if(!solver || solver->info() != Eigen::Success) return std::numeric_limits<std::size_t>::max();
    return std::size_t((solver->vectorD().array() <= 0).count());
  }

  /// \cond SKIP_IN_MANUAL
  internal::Eigen_direct_solver<internal::Simplicial_ldlt<Complex_matrix>, true> hermitian;
  /// \endcond
};

/// \ingroup PkgMeshParameterizationSolvers
/// Eigen's `SimplicialLDLT`: see `Basic_eigen_simplicial_ldlt`.
using Eigen_simplicial_ldlt = Basic_eigen_simplicial_ldlt<>;

/// \ingroup PkgMeshParameterizationSolvers
/// Eigen's `SparseLU` (COLAMD ordering), for general square matrices: the pivoting LU of
/// `Default_solver` when UMFPACK is not available. Model of `Sparse_solver_traits`.
struct Eigen_sparse_lu : internal::Eigen_direct_solver<Eigen::SparseLU<Sparse_matrix>, false>
{
  /// the name that results and reports give
  std::string_view name() const { return "Eigen SparseLU"; }
};

namespace internal {

template <typename Solver, bool symmetric>
struct Eigen_iterative_solver
{
  /// the sparse matrix type
  using Matrix = Sparse_matrix;
  /// the dense matrix type of right-hand sides and solutions
  using Dense_matrix = Mesh_parameterization::Dense_matrix;
  /// whether the matrices given to `factor()` must be symmetric
  static constexpr bool requires_symmetric = symmetric;

  /// relative residual tolerance \f$ \|AX - B\| / \|B\| \f$
  double tolerance = 1e-10;
  /// maximum number of iterations per column; 0 means Eigen's default (twice the size)
  int max_iterations = 0;
  /// iterations used by the last solve (the largest over the columns)
  int iterations = 0;

  /// factors `A`; false if the factorization fails
  bool factor(const Matrix& A)
  {
    solver = std::make_shared<Solver>();
    solver->setTolerance(tolerance);
    if(max_iterations > 0) solver->setMaxIterations(max_iterations);
    solver->compute(A);
    return solver->info() == Eigen::Success;
  }
  /// solves for each column of `B` with the last factorization into `X`; false on failure
  bool solve(const Dense_matrix& B, Dense_matrix& X)
  {
    if(!solver) return false;
    X.resize(B.rows(), B.cols());
    iterations = 0;
    for(Eigen::Index c = 0; c < B.cols(); ++c) {
      X.col(c) = solver->solve(B.col(c));
      iterations = std::max(iterations, int(solver->iterations()));
      if(solver->info() != Eigen::Success) return false;
    }
    return all_finite(X);
  }

  /// \cond SKIP_IN_MANUAL
  std::shared_ptr<Solver> solver;
  /// \endcond
};

} // namespace internal

/// \ingroup PkgMeshParameterizationSolvers
/// Eigen's conjugate gradient for symmetric positive definite matrices, with a preconditioner
/// (default: incomplete Cholesky). Model of `Sparse_solver_traits`.
template <typename Preconditioner = Eigen::IncompleteCholesky<double>>
struct Eigen_conjugate_gradient
  : internal::Eigen_iterative_solver<
      Eigen::ConjugateGradient<Sparse_matrix, Eigen::Lower | Eigen::Upper, Preconditioner>, true>
{
  /// the name that results and reports give
  std::string_view name() const { return "Eigen ConjugateGradient"; }
};

/// \ingroup PkgMeshParameterizationSolvers
/// Eigen's BiCGSTAB for general matrices, with a preconditioner (default: incomplete LU with
/// threshold). Model of `Sparse_solver_traits`.
template <typename Preconditioner = Eigen::IncompleteLUT<double>>
struct Eigen_bicgstab
  : internal::Eigen_iterative_solver<Eigen::BiCGSTAB<Sparse_matrix, Preconditioner>, false>
{
  /// the name that results and reports give
  std::string_view name() const { return "Eigen BiCGSTAB"; }
};

} // namespace Mesh_parameterization
} // namespace CGAL

#endif
