// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_SOLVERS_DEFAULT_SYMMETRIC_SOLVER_H
#define CGAL_MESH_PARAMETERIZATION_SOLVERS_DEFAULT_SYMMETRIC_SOLVER_H

/// \file default_symmetric_solver.h
/// The solver traits the algorithms use by default for their symmetric and Hermitian systems.

#include <CGAL/Mesh_parameterization/solvers/eigen_solvers.h>
#ifdef CGAL_MESH_PARAMETERIZATION_HAS_CHOLMOD
#include <CGAL/Mesh_parameterization/solvers/cholmod_solver.h>
#include <CGAL/Mesh_parameterization/solvers/internal/block_ordering.h>
#include <CGAL/Mesh_parameterization/solvers/internal/suitesparse_analysis.h>
#endif

#include <algorithm>
#include <cstddef>
#include <limits>
#include <string_view>

namespace CGAL {
namespace Mesh_parameterization {

/// \ingroup PkgMeshParameterizationSolvers
/// The default solver traits of symmetric positive definite and complex Hermitian systems (the
/// symmetric part of `Default_solver`): `Eigen_simplicial_ldlt` or, when the package was configured
/// with CHOLMOD (`CGAL_MESH_PARAMETERIZATION_HAS_CHOLMOD`), `Cholmod_supernodal_llt` for the systems
/// whose factorization is much work:
/// - from `supernodal_threshold` unknowns on (`hermitian_supernodal_threshold` for Hermitian
///   systems), always supernodal;
/// - below, SuiteSparse's AMD ordering and CHOLMOD's symbolic analysis tell the multiply-adds of the
///   factorization without allocating a factor, and the supernodal factorization is used from
///   `supernodal_operations` (`hermitian_supernodal_operations`) on. The size alone does not tell:
///   a long strip with few entries per column factors faster simplicially than a disk of a third
///   of its size. Either factorization is given that ordering, so the pattern is ordered once;
/// - with `set_inertia_needed(true)` (the Newton steps of `abf_plus_plus()`, which need the count of
///   negative pivots that only the simplicial \f$ LDL^T \f$ gives), simplicial below
///   `inertia_threshold`;
/// - with `set_block_size()` above 1 (the Newton matrices of `minimize_distortion()`) and from
///   `supernodal_threshold` on, ordered on the graph of its blocks, by METIS nested dissection where
///   that saves enough work (`nested_dissection_operations`).
///
/// The thresholds were chosen by measurement (`benchmark/Mesh_parameterization/supernodal_study.cpp`,
/// results.md). `name()` names the factorization that ran. Model of `Sparse_solver_traits` and
/// `Hermitian_solver_traits`, for symmetric matrices only (of which the lower triangle is read).
///
/// Use it as `Default_symmetric_solver`; the template parameter only defers the compilation of its
/// members to the translation units that call them, so that a call compiles only the
/// factorizations it may choose between.
template <typename Instantiate_on_use = void>
struct Basic_default_symmetric_solver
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
  static constexpr bool requires_symmetric = true;

  /// symmetric systems with at least this many unknowns use the supernodal factorization without
  /// the symbolic analysis that chooses (which the supernodal factorization does again): every
  /// real symmetric system of the package of this size factors faster supernodally
  Eigen::Index supernodal_threshold = 20000;
  /// below `supernodal_threshold`, a symmetric system whose factorization takes at least this many
  /// multiply-adds (CHOLMOD's flop count: the sum of the squared column counts of its factor,
  /// diagonal included, in SuiteSparse's AMD ordering) uses the supernodal factorization
  double supernodal_operations = 3e6;
  /// with `set_block_size()` above 1, a matrix of `supernodal_threshold` unknowns or more whose
  /// factorization would take at least this many multiply-adds in the AMD ordering of its blocks is
  /// ordered by METIS nested dissection instead, when METIS's ordering takes fewer (and CHOLMOD was
  /// built with METIS); below, computing METIS's ordering costs more than it saves
  double nested_dissection_operations = 1e9;
  /// with `set_inertia_needed(true)`, systems of fewer unknowns are factored by the simplicial
  /// \f$ LDL^T \f$, larger ones by the supernodal \f$ LL^T \f$ as usual (which tells whether there
  /// is no negative eigenvalue, not how many there are)
  Eigen::Index inertia_threshold = 100000;
  /// Hermitian systems with at least this many (complex) unknowns use the supernodal factorization
  /// without the symbolic analysis that chooses
  Eigen::Index hermitian_supernodal_threshold = 10000;
  /// below `hermitian_supernodal_threshold`, a Hermitian system whose factorization takes at least
  /// this many multiply-adds uses the supernodal factorization. Its fixed costs (the dense kernels'
  /// calls, the supernodes' bookkeeping) are what the simplicial one saves on small systems, not
  /// the fill, so the work decides
  double hermitian_supernodal_operations = 1e6;

  /// tells that the caller needs `negative_pivots()` of the next factorizations
  void set_inertia_needed(bool n) { inertia_needed = n; }
  /// tells that the unknowns of the next matrices come in blocks of `b` consecutive ones sharing
  /// their pattern (the u and v of each vertex in the Newton matrices of `minimize_distortion()`;
  /// 1, the default, for none): from `supernodal_threshold` unknowns on, the fill-reducing ordering
  /// is then computed on the graph of the blocks, which is `b` times smaller
  void set_block_size(int b) { block_size = b; }
  /// whether the supernodal factorizations and solves may share their work among TBB's threads
  /// (`Cholmod_supernodal_llt::concurrent_subtrees`): off by default; the algorithms turn it on for
  /// a `CGAL::Parallel_tag`
  void set_concurrent_subtrees(bool c)
  {
#ifdef CGAL_MESH_PARAMETERIZATION_HAS_CHOLMOD
    supernodal.concurrent_subtrees = c;
#else
    (void)c;
#endif
  }

  /// the name that results and reports give
  std::string_view name() const
  {
#ifdef CGAL_MESH_PARAMETERIZATION_HAS_CHOLMOD
    if(use_supernodal) return supernodal.name();
#endif
    return simplicial.name();
  }

  /// factors `A`; false if the factorization fails
  bool factor(const Matrix& A)
  {
#ifndef CGAL_MESH_PARAMETERIZATION_HAS_CHOLMOD
    return simplicial.factor(A);
#else
    return choose_ordering(A) && factor_same_pattern(A);
#endif
  }

  /// analyzes the pattern of `A` (its values are not read) as `factor()` would and prepares its
  /// factorization, without factoring it: the fill-reducing ordering, the symbolic factor, and with
  /// `Cholmod_supernodal_llt` the rest of what its first factorization does before the numeric work
  /// (`Cholmod_supernodal_llt::analyze()`). `refactor()` then factors a matrix of this pattern
  /// numerically only. False when nothing was analyzed (the next factorization is then `factor()`).
  bool analyze(const Matrix& A)
  {
#ifndef CGAL_MESH_PARAMETERIZATION_HAS_CHOLMOD
    return simplicial.analyze(A);
#else
    if(!choose_ordering(A)) return false;
    use_supernodal = prefers_supernodal && !(inertia_needed && A.rows() < inertia_threshold);
    if(use_supernodal)
      supernodal_has_pattern = supernodal.analyze(A, ordering.size() == 0 ? nullptr : ordering.indices().data());
    else
      simplicial_has_pattern = ordering.size() == 0 ? simplicial.analyze(A) : simplicial.analyze(A, ordering);
    return supernodal_has_pattern || simplicial_has_pattern;
#endif
  }

  /// factors a matrix with the same pattern as the last one, keeping the symbolic analysis
  bool refactor(const Matrix& A) { return factor_same_pattern(A); }

  /// solves for each column of `B` with the last factorization into `X`; false on failure
  bool solve(const Dense_matrix& B, Dense_matrix& X)
  {
#ifdef CGAL_MESH_PARAMETERIZATION_HAS_CHOLMOD
    if(use_supernodal) return supernodal.solve(B, X);
#endif
    return simplicial.solve(B, X);
  }
  /// solves with the matrix last factored, in single precision where the factor is supernodal
  /// (`Cholmod_supernodal_llt::solve_in_single_precision()`), else as `solve()`: for preconditioners
  bool solve_in_single_precision(const Dense_matrix& B, Dense_matrix& X)
  {
#ifdef CGAL_MESH_PARAMETERIZATION_HAS_CHOLMOD
    if(use_supernodal) return supernodal.solve_in_single_precision(B, X);
#endif
    return solve(B, X);
  }
  /// whether the matrix last factored is positive definite
  bool is_positive_definite() const
  {
#ifdef CGAL_MESH_PARAMETERIZATION_HAS_CHOLMOD
    if(use_supernodal) return supernodal.is_positive_definite();
#endif
    return simplicial.is_positive_definite();
  }
  /// the number of negative eigenvalues of the matrix last factored, when the factorization tells
  /// it (`Eigen_simplicial_ldlt::negative_pivots()`, or 0 after a successful supernodal
  /// \f$ LL^T \f$); the largest `std::size_t` when it does not (a failed factorization, or the
  /// supernodal \f$ LL^T \f$ of an indefinite matrix)
  std::size_t negative_pivots() const
  {
#ifdef CGAL_MESH_PARAMETERIZATION_HAS_CHOLMOD
    if(use_supernodal) return supernodal.negative_pivots();
#endif
    return simplicial.negative_pivots();
  }

  /// factors a complex Hermitian matrix (its lower triangle), see `Hermitian_solver_traits`
  bool factor_hermitian(const Complex_matrix& A)
  {
#ifdef CGAL_MESH_PARAMETERIZATION_HAS_CHOLMOD
    use_supernodal = A.rows() >= hermitian_supernodal_threshold;
    if(use_supernodal) return supernodal.factor_hermitian(A);
    // as factor(): one ordering, for the factorization its work chooses
    const internal::Simplicial_analysis analysis = internal::suitesparse_analysis(A);
    if(analysis.ordering.size() == 0) return false;
    use_supernodal = analysis.operations >= hermitian_supernodal_operations;
    if(use_supernodal) return supernodal.factor_hermitian(A, analysis.ordering.indices().data());
    return simplicial.hermitian.analyze(A, analysis.ordering) && simplicial.hermitian.refactor(A);
#else
    return simplicial.factor_hermitian(A);
#endif
  }
  /// solves with the Hermitian matrix last factored
  bool solve_hermitian(const Complex_dense_matrix& B, Complex_dense_matrix& X)
  {
#ifdef CGAL_MESH_PARAMETERIZATION_HAS_CHOLMOD
    if(use_supernodal) return supernodal.solve_hermitian(B, X);
#endif
    return simplicial.solve_hermitian(B, X);
  }

private:
#ifdef CGAL_MESH_PARAMETERIZATION_HAS_CHOLMOD
  // The fill-reducing ordering of a new pattern, and the factorization it prefers; forgets the
  // analyses of the last one. False if the ordering failed.
  bool choose_ordering(const Matrix& A)
  {
    supernodal_has_pattern = false;
    simplicial_has_pattern = false;
    ordering.resize(0);
    if(A.rows() >= supernodal_threshold) {
      prefers_supernodal = true;
      if(block_size > 1) { // else CHOLMOD's AMD on the whole matrix
        const internal::Block_ordering blocks =
          internal::block_fill_reducing_ordering(A, block_size, nested_dissection_operations);
        if(!blocks.order.empty()) {
          ordering.resize(A.rows());
          std::copy(blocks.order.begin(), blocks.order.end(), ordering.indices().data());
        }
      }
    } else {
      // one fill-reducing ordering, and the work of its factorization, without allocating a
      // factor; the factorization that wins takes that ordering
      const internal::Simplicial_analysis analysis = internal::suitesparse_analysis(A);
      if(analysis.ordering.size() == 0) return false;
      ordering = analysis.ordering;
      prefers_supernodal = analysis.operations >= supernodal_operations;
    }
    return true;
  }
#endif

  // A matrix with the pattern of the last factor(): by the factorization that pattern prefers, or
  // the simplicial one when the inertia is needed; each analyzes the pattern the first time it
  // factors it.
  bool factor_same_pattern(const Matrix& A)
  {
#ifdef CGAL_MESH_PARAMETERIZATION_HAS_CHOLMOD
    use_supernodal = prefers_supernodal && !(inertia_needed && A.rows() < inertia_threshold);
    if(use_supernodal) {
      bool ok;
      if(supernodal_has_pattern) ok = supernodal.refactor(A);
      else if(ordering.size() == 0) ok = supernodal.factor(A);
      else ok = supernodal.factor(A, ordering.indices().data());
      supernodal_has_pattern = true;
      return ok;
    }
    bool ok;
    if(simplicial_has_pattern) ok = simplicial.refactor(A);
    else if(ordering.size() == 0) ok = simplicial.factor(A);
    else ok = simplicial.analyze(A, ordering) && simplicial.refactor(A);
    simplicial_has_pattern = true;
    return ok;
#else
    return simplicial.refactor(A);
#endif
  }

  bool inertia_needed = false;
  int block_size = 1;
  bool use_supernodal = false;
#ifdef CGAL_MESH_PARAMETERIZATION_HAS_CHOLMOD
  bool prefers_supernodal = false;                                     // by the work of the pattern
  bool simplicial_has_pattern = false, supernodal_has_pattern = false; // of the last factor()
  // the fill-reducing ordering of the last factor()'s pattern, if it was analyzed (SuiteSparse's
  // AMD below the threshold, the ordering of its blocks above it with set_block_size())
  Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> ordering;
  Cholmod_supernodal_llt supernodal;
#endif
  Eigen_simplicial_ldlt simplicial;
};

/// \ingroup PkgMeshParameterizationSolvers
/// The default solver traits of symmetric and Hermitian systems: see
/// `Basic_default_symmetric_solver`.
using Default_symmetric_solver = Basic_default_symmetric_solver<>;

} // namespace Mesh_parameterization
} // namespace CGAL

#endif // CGAL_MESH_PARAMETERIZATION_SOLVERS_DEFAULT_SYMMETRIC_SOLVER_H
