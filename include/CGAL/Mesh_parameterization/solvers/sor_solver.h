// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_SOLVERS_SOR_SOLVER_H
#define CGAL_MESH_PARAMETERIZATION_SOLVERS_SOR_SOLVER_H

/// \file sor_solver.h
/// Successive over-relaxation, the iterative method of course §10.2.

#include <CGAL/Mesh_parameterization/solvers/eigen_solvers.h>

#include <cmath>
#include <string_view>

namespace CGAL {
namespace Mesh_parameterization {

/// \ingroup PkgMeshParameterizationSolvers
/// Successive over-relaxation (course §10.2): Gauss-Seidel sweeps with relaxation factor
/// \f$\omega \in (0, 2)\f$. It converges for symmetric positive definite matrices and for the
/// diagonally dominant matrices of positive barycentric weights, but slowly on large meshes: it
/// is here for comparison, not as a default. Model of `Sparse_solver_traits`.
struct SOR_solver
{
  /// the sparse matrix type
  using Matrix = Sparse_matrix;
  /// the dense matrix type of right-hand sides and solutions
  using Dense_matrix = Mesh_parameterization::Dense_matrix;
  /// whether the matrices given to `factor()` must be symmetric
  static constexpr bool requires_symmetric = false;

  /// relaxation factor
  double omega = 1.5;
  /// relative residual tolerance \f$ \|AX - B\| / \|B\| \f$
  double tolerance = 1e-10;
  /// maximum number of sweeps
  int max_iterations = 100000;
  /// sweeps used by the last solve
  int iterations = 0;

  /// the name that results and reports give
  std::string_view name() const { return "SOR"; }

  /// factors `A`; false if the factorization fails
  bool factor(const Matrix& A)
  {
    if(!(omega > 0 && omega < 2) || A.rows() != A.cols()) return false;
    rows = A; // row-major copy: a sweep walks the rows
    diagonal = A.diagonal();
    return (diagonal.array() != 0).all();
  }

  /// solves for each column of `B` with the last factorization into `X`; false on failure
  bool solve(const Dense_matrix& B, Dense_matrix& X)
  {
    X = Dense_matrix::Zero(B.rows(), B.cols());
    const double bnorm = B.norm();
    if(bnorm == 0) return true;
    for(iterations = 0; iterations < max_iterations; ++iterations) {
      for(Eigen::Index i = 0; i < rows.outerSize(); ++i) {
        for(Eigen::Index c = 0; c < B.cols(); ++c) {
          double s = B(i, c);
          for(Row_matrix::InnerIterator it(rows, i); it; ++it)
            if(it.col() != i) s -= it.value() * X(it.col(), c);
          X(i, c) += omega * (s / diagonal[i] - X(i, c));
        }
      }
      // the residual is cheap next to a sweep only every few sweeps
      if(iterations % 10 == 9) {
        const double res = (rows * X - B).norm();
        if(!std::isfinite(res)) return false;
        if(res <= tolerance * bnorm) { ++iterations; return true; }
      }
    }
    return false;
  }

private:
  using Row_matrix = Eigen::SparseMatrix<double, Eigen::RowMajor, int>;
  Row_matrix rows;
  Eigen::VectorXd diagonal;
};

} // namespace Mesh_parameterization
} // namespace CGAL

#endif
