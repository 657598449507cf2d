// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_SOLVERS_UNPIVOTED_LDU_H
#define CGAL_MESH_PARAMETERIZATION_SOLVERS_UNPIVOTED_LDU_H

/// \file unpivoted_ldu.h
/// A sparse \f$ LDU \f$ factorization without pivoting, on the elimination tree of the
/// symmetrized pattern: for the non-symmetric but diagonally dominant systems of barycentric
/// maps with positive weights.

#include <CGAL/Mesh_parameterization/solvers/eigen_solvers.h>

#include <Eigen/OrderingMethods>
#include <Eigen/SparseCore>

#include <cmath>
#include <string_view>
#include <vector>

namespace CGAL {
namespace Mesh_parameterization {

/// \ingroup PkgMeshParameterizationSolvers
/// Sparse \f$ A = L D U \f$ without pivoting (\f$ L \f$ unit lower, \f$ U \f$ unit upper
/// triangular), after an AMD ordering of the pattern of \f$ A + A^T \f$: the up-looking
/// algorithm of the \f$ LDL^T \f$ factorization (Davis 2005, "Algorithm 849") carried to a
/// non-symmetric matrix, so \f$ L \f$ and \f$ U^T \f$ have the pattern of a Cholesky factor
/// and the cost is about twice a Cholesky factorization, well below a pivoting LU.
///
/// Without pivoting it is only safe for matrices whose Gaussian elimination needs none: the
/// row-diagonally-dominant M-matrices of barycentric maps with positive weights (mean value,
/// shape-preserving; Floater 2003) are such. A pivot that is not clearly non-zero (relative to
/// its row) makes `factor()` return `false`, so that a caller can fall back on a pivoting LU;
/// `Default_solver` does. Model of `Sparse_solver_traits`.
struct Unpivoted_ldu
{
  using Matrix = Sparse_matrix;
  using Dense_matrix = Mesh_parameterization::Dense_matrix;
  static constexpr bool requires_symmetric = false;

  /// a pivot \f$ d_k \f$ with \f$ |d_k| \le \f$ `pivot_tolerance` \f$ \cdot \max_j |a_{kj}| \f$
  /// fails the factorization
  double pivot_tolerance = 1e-10;

  std::string_view name() const { return "unpivoted sparse LDU"; }

  bool factor(const Matrix& A)
  {
    const int n = int(A.rows());
    if(A.rows() != A.cols()) return false;
    // fill-reducing ordering of the symmetrized pattern
    Eigen::AMDOrdering<int> amd;
    amd(A, perm_);
    const Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> P = perm_.inverse();
    const Matrix C = P * A * P.transpose();
    const Matrix Ct = C.transpose();               // the rows of C, as columns
    // symbolic: elimination tree and column counts of the pattern of C + C^T (ldl_symbolic)
    const std::size_t N = std::size_t(n);
    std::vector<int> parent(N, -1), flag(N, 0), count(N, 0);
    for(int k = 0; k < n; ++k) {
      flag[std::size_t(k)] = k;
      auto visit = [&](int i) {
        for(; flag[std::size_t(i)] != k; i = parent[std::size_t(i)]) {
          if(parent[std::size_t(i)] == -1) parent[std::size_t(i)] = k;
          ++count[std::size_t(i)];
          flag[std::size_t(i)] = k;
        }
      };
      for(Matrix::InnerIterator it(C, k); it; ++it) if(it.row() < k) visit(int(it.row()));
      for(Matrix::InnerIterator it(Ct, k); it; ++it) if(it.row() < k) visit(int(it.row()));
    }
    start_.assign(std::size_t(n) + 1, 0);
    for(int k = 0; k < n; ++k) start_[std::size_t(k) + 1] = start_[std::size_t(k)] + count[std::size_t(k)];
    const std::size_t nnz = std::size_t(start_[std::size_t(n)]);
    rows_.resize(nnz);
    lower_.resize(nnz);
    upper_.resize(nnz);
    diagonal_.assign(std::size_t(n), 0.);
    // numeric (ldl_numeric with two right-hand sides): column k of C above the diagonal gives
    // U(0:k, k), row k of C left of the diagonal gives L(k, 0:k)
    std::vector<double> y(N, 0.), z(N, 0.);
    std::vector<int> filled(N, 0), pattern(N, 0);
    for(int k = 0; k < n; ++k) {
      int top = n;
      flag[std::size_t(k)] = k;
      double row_max = 0;
      auto reach = [&](int i) {
        int len = 0;
        for(; flag[std::size_t(i)] != k; i = parent[std::size_t(i)]) {
          pattern[std::size_t(len++)] = i;
          flag[std::size_t(i)] = k;
        }
        while(len > 0) pattern[std::size_t(--top)] = pattern[std::size_t(--len)];
      };
      double dk = 0;
      for(Matrix::InnerIterator it(C, k); it; ++it) {
        const int i = int(it.row());
        if(i < k) { y[std::size_t(i)] += it.value(); reach(i); }
        else if(i == k) dk = it.value();
      }
      for(Matrix::InnerIterator it(Ct, k); it; ++it) {
        const int i = int(it.row());
        row_max = std::max(row_max, std::abs(it.value()));
        if(i < k) { z[std::size_t(i)] += it.value(); reach(i); }
      }
      for(; top < n; ++top) {
        const std::size_t i = std::size_t(pattern[std::size_t(top)]);
        const double yi = y[i], zi = z[i];
        y[i] = z[i] = 0;
        const std::size_t end = std::size_t(start_[i] + filled[i]);
        for(std::size_t p = std::size_t(start_[i]); p < end; ++p) {
          y[std::size_t(rows_[p])] -= lower_[p] * yi;
          z[std::size_t(rows_[p])] -= upper_[p] * zi;
        }
        const double lki = zi / diagonal_[i];
        dk -= lki * yi;
        rows_[end] = k;
        lower_[end] = lki;               // L(k, i)
        upper_[end] = yi / diagonal_[i]; // U(i, k)
        ++filled[i];
      }
      if(!(std::abs(dk) > pivot_tolerance * row_max) || !std::isfinite(dk)) return false;
      diagonal_[std::size_t(k)] = dk;
    }
    return true;
  }

  bool solve(const Dense_matrix& B, Dense_matrix& X)
  {
    const std::size_t n = diagonal_.size();
    if(std::size_t(B.rows()) != n) return false;
    X = perm_.inverse() * B; // P B
    for(Eigen::Index c = 0; c < X.cols(); ++c) {
      double* x = X.col(c).data();
      for(std::size_t j = 0; j < n; ++j) // L solve: column j of L holds L(r, j), r > j
        for(auto p = std::size_t(start_[j]); p < std::size_t(start_[j + 1]); ++p)
          x[rows_[p]] -= lower_[p] * x[j];
      for(std::size_t j = 0; j < n; ++j) x[j] /= diagonal_[j];
      for(std::size_t j = n; j-- > 0;) // U solve: column j of U^T holds U(j, r), r > j
        for(auto p = std::size_t(start_[j]); p < std::size_t(start_[j + 1]); ++p)
          x[j] -= upper_[p] * x[rows_[p]];
    }
    X = perm_ * X; // P^T
    return X.allFinite();
  }

private:
  Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> perm_;
  std::vector<int> start_, rows_;
  std::vector<double> lower_, upper_, diagonal_;
};

} // namespace Mesh_parameterization
} // namespace CGAL

#endif
