// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_SOLVERS_SUPERNODAL_UNPIVOTED_LDU_H
#define CGAL_MESH_PARAMETERIZATION_SOLVERS_SUPERNODAL_UNPIVOTED_LDU_H

/// \file supernodal_unpivoted_ldu.h
/// A supernodal LU factorization without pivoting, on CHOLMOD's symbolic analysis, for the
/// non-symmetric systems of barycentric maps with positive weights. Needs CHOLMOD (see
/// cholmod_solver.h).

#include <CGAL/Mesh_parameterization/solvers/eigen_solvers.h>
#include <CGAL/Mesh_parameterization/solvers/internal/dense_kernels.h>
#include <CGAL/Mesh_parameterization/solvers/internal/supernodal_ldu.h>

#include <cstddef>
#include <memory>
#include <string_view>

namespace CGAL {
namespace Mesh_parameterization {

/// \ingroup PkgMeshParameterizationSolvers
/// \f$ A = L U \f$ without pivoting (\f$ L \f$ unit lower, \f$ U \f$ upper triangular), for
/// matrices whose Gaussian elimination needs no pivoting: the row-diagonally-dominant M-matrices
/// of barycentric maps with positive weights (mean value, shape-preserving; Floater 2003) are such.
/// CHOLMOD orders and analyzes the pattern of \f$ A + A^T \f$ as for a Cholesky factorization
/// (AMD, supernodes), \f$ L \f$ and \f$ U^T \f$ take the pattern of that factor, and each
/// supernode is factored with dense kernels (BLAS, found in the process as by
/// `Cholmod_supernodal_llt`): for each earlier supernode with rows in its columns, two GEMM updates
/// (its columns of \f$ L \f$ and its rows of \f$ U \f$), then a blocked LU without pivoting of
/// its diagonal block and two triangular solves below it. It does about twice the work of a
/// Cholesky factorization, well below a pivoting LU (`kernel_rule_benchmark` compares it with
/// UMFPACK given the same ordering). A pivot \f$ |u_{kk}| \le \f$ `pivot_tolerance`
/// \f$ \cdot \max_j |a_{kj}| \f$ makes `factor()` return `false`, so that a caller can fall back
/// on a pivoting LU; `Default_solver` does. The dense kernels run with the process's BLAS thread
/// settings. Model of `Sparse_solver_traits`.
///
/// Use it as `Supernodal_unpivoted_ldu`; the template parameter only defers the compilation of
/// its members to the translation units that call them.
template <typename Instantiate_on_use = void>
struct Basic_supernodal_unpivoted_ldu
{
  /// the sparse matrix type
  using Matrix = Sparse_matrix;
  /// the dense matrix type of right-hand sides and solutions
  using Dense_matrix = Mesh_parameterization::Dense_matrix;
  /// whether the matrices given to `factor()` must be symmetric
  static constexpr bool requires_symmetric = false;

  /// a pivot smaller than this fraction of its row's largest entry fails the factorization
  double pivot_tolerance = 1e-10;

  /// the name that results and reports give
  std::string_view name() const { return "supernodal unpivoted LDU"; }

  /// whether the dense kernels were found in the process (else `factor()` returns `false`)
  static bool is_available() { return internal::Dense_cholesky_kernels<double>::instance().found(); }

  /// factors `A`; false if the factorization fails
  bool factor(const Matrix& A)
  {
    factored_ = false;
    if(A.rows() != A.cols() || !A.isCompressed() || !is_available()) return false;
    state_ = std::make_shared<Factor>();
    factored_ = state_->factor(A, pivot_tolerance);
    return factored_;
  }

  /// solves for each column of `B` with the last factorization into `X`; false on failure
  bool solve(const Dense_matrix& B, Dense_matrix& X)
  {
    if(!factored_ || std::size_t(B.rows()) != state_->perm.size()) return false;
    state_->solve(B, X);
    return X.allFinite();
  }

private:
  using Factor = internal::Supernodal_ldu_factor<Matrix, Dense_matrix>;
  std::shared_ptr<Factor> state_; // shared: the traits are copied by the algorithms, the factor is not
  bool factored_ = false;
};

/// \ingroup PkgMeshParameterizationSolvers
/// The supernodal LU factorization without pivoting: see `Basic_supernodal_unpivoted_ldu`.
using Supernodal_unpivoted_ldu = Basic_supernodal_unpivoted_ldu<>;

} // namespace Mesh_parameterization
} // namespace CGAL

#endif
