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
#include <CGAL/Mesh_parameterization/solvers/supernodal_unpivoted_ldu.h>
#endif
#ifdef CGAL_MESH_PARAMETERIZATION_HAS_UMFPACK
#include <CGAL/Mesh_parameterization/solvers/umfpack_solver.h>
#endif

#include <algorithm>
#include <cstddef>
#include <limits>
#include <string_view>
#include <vector>

namespace CGAL {
namespace Mesh_parameterization {

/// \ingroup PkgMeshParameterizationSolvers
/// The default solver traits, chosen by measurement (benchmark/Mesh_parameterization,
/// `supernodal_study.cpp` and results.md):
/// - a symmetric system: `Eigen_simplicial_ldlt`, unless the package was configured with CHOLMOD
///   (`CGAL_MESH_PARAMETERIZATION_HAS_CHOLMOD`) and the system has `supernodal_threshold`
///   unknowns or more, or its factorization would take `supernodal_operations` (3e6)
///   multiply-adds or more in SuiteSparse's AMD ordering (as CHOLMOD's symbolic analysis tells,
///   without allocating a factor). Then `Cholmod_supernodal_llt`; either factorization is given
///   that ordering, so the pattern is ordered once. The size alone does not tell: a long strip
///   (maze.obj's Newton matrix, 12K unknowns, 9 entries per column) factors faster simplicial,
///   a disk of a third of its size (mushroom.off's, 4.7K unknowns, 51 per column) faster
///   supernodal. When the caller needs the count of negative pivots (`set_inertia_needed()`),
///   `Eigen_simplicial_ldlt` below `inertia_threshold`;
/// - a non-symmetric system: `Unpivoted_ldu` (0.36 to 0.40 times the time of UMFPACK on meshes
///   of 22K to 34K faces) below `supernodal_ldu_threshold` unknowns, `Supernodal_unpivoted_ldu`
///   from there on when configured with CHOLMOD (without CHOLMOD, the multifrontal LU from
///   `multifrontal_threshold` on), and if it meets a pivot that is not clearly non-zero, a
///   pivoting LU: `Umfpack_lu` when configured with UMFPACK
///   (`CGAL_MESH_PARAMETERIZATION_HAS_UMFPACK`), else `Eigen_sparse_lu`;
/// - a symmetric system of blocks (`set_block_size()`: the Newton matrices of
///   `minimize_distortion()`) from `supernodal_threshold` unknowns on: ordered on the graph of
///   its blocks, by METIS nested dissection where that saves enough work
///   (`nested_dissection_operations`);
/// - a complex Hermitian system (`factor_hermitian()`: the conformal systems, see
///   `Hermitian_solver_traits`): likewise, with `hermitian_supernodal_threshold` and
///   `hermitian_supernodal_operations` (the work of the factorization decides there, not the fill).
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

  /// symmetric systems with at least this many unknowns use the supernodal Cholesky
  /// factorization without a symbolic analysis to choose: every real symmetric system of the
  /// package measured from 19K unknowns on factors faster supernodally (results.md), and the
  /// analysis, which the supernodal factorization does again, costs 235 to 305 ms on ABF++'s
  /// reduced matrix of stanford-bunny.obj (69K unknowns), a fifth of the whole call
  Eigen::Index supernodal_threshold = 20000;

  /// without CHOLMOD, non-symmetric systems with at least this many unknowns use the
  /// multifrontal LU (the simplicial \f$ LDU \f$ does not scale to a million faces as it does)
  Eigen::Index multifrontal_threshold = 100000;

  /// with CHOLMOD, non-symmetric systems with at least this many unknowns use
  /// `Supernodal_unpivoted_ldu` (at any size: it is also faster than UMFPACK's multifrontal LU,
  /// 0.83 to 0.99 s against 1.9 to 2.2 s on a mean-value-like system of 287K unknowns). Measured
  /// on such systems (results.md): `Unpivoted_ldu` is faster at 4.4K unknowns (nefertiti_9k.off:
  /// 7 ms against 12), the supernodal one from 7.9K (hemisphere.obj subdivided once: 10 ms
  /// against 32; camelhead.off, 11K: 14 against 44)
  Eigen::Index supernodal_ldu_threshold = 6000;

  /// below `supernodal_threshold`, a symmetric system whose factorization takes at least this
  /// many multiply-adds (CHOLMOD's flop count: the sum of the squared column counts of its
  /// factor, diagonal included, in SuiteSparse's AMD ordering) uses the supernodal Cholesky
  /// factorization; see `hermitian_supernodal_operations` for why the work decides, not the fill.
  /// Measured on `minimize_distortion()`'s Newton matrices (MIPS, whole calls, results.md): the
  /// simplicial factorization is faster at 1e6 (maze.obj, 12K unknowns, 9 entries per column:
  /// 106 ms against 120), the supernodal one from 6.8e6 (three_peaks.off, 3.8K unknowns: 82 ms
  /// against 99; hemisphere.obj, 1.6e7: 13 against 20; mushroom.off, 2.9e7: 42 against 75)
  double supernodal_operations = 3e6;

  /// tells whether the next matrix to factor is symmetric
  void set_symmetric(bool s) { symmetric = s; }
  /// tells that the next non-symmetric matrix may need pivoting (it is not an M-matrix like
  /// those of positive barycentric weights), so that `Unpivoted_ldu` is not tried
  void set_pivoting_needed(bool p) { pivoting_needed = p; }
  /// tells that the caller needs `negative_pivots()` of the next symmetric factorizations (the
  /// Newton steps of `abf_plus_plus()` on an indefinite matrix), which only the simplicial
  /// \f$ LDL^T \f$ counts: it is used below `inertia_threshold` unknowns
  void set_inertia_needed(bool n) { inertia_needed = n; }
  /// tells that the unknowns of the next symmetric matrices come in blocks of `b` consecutive
  /// ones sharing their pattern (the u and v of each vertex in the Newton matrices of
  /// `minimize_distortion()`; 1, the default, for none): from `supernodal_threshold` unknowns on,
  /// the fill-reducing ordering is then computed on the graph of the blocks (AMD, or METIS
  /// nested dissection from `nested_dissection_operations`), which is `b` times smaller
  void set_block_size(int b) { block_size = b; }
  /// whether the supernodal factorizations and single-precision solves may share their work among
  /// TBB's threads (`Cholmod_supernodal_llt::concurrent_subtrees`, on by default);
  /// `minimize_distortion<CGAL::Sequential_tag>()` turns it off
  void set_concurrent_subtrees(bool c)
  {
#ifdef CGAL_MESH_PARAMETERIZATION_HAS_CHOLMOD
    supernodal.concurrent_subtrees = c;
#else
    (void)c;
#endif
  }
  /// with `set_block_size()` above 1, a matrix of `supernodal_threshold` unknowns or more whose
  /// factorization would take at least this many multiply-adds in the AMD ordering of its blocks
  /// (CHOLMOD's count) is ordered by METIS nested dissection instead, when METIS's ordering
  /// takes fewer (and CHOLMOD was built with METIS). Measured on the Newton matrices of
  /// `minimize_distortion()` (results.md): on the 74K-face disk of the benchmark (74K unknowns,
  /// 3.6e9 multiply-adds with AMD, 1.5e9 with METIS) the ordering costs 140 ms and each
  /// factorization is about 1.6 times faster; on face.obj (34K unknowns, 2.9e8 against 2.3e8)
  /// the ordering would cost more than it saves
  double nested_dissection_operations = 1e9;
  /// with `set_inertia_needed(true)`, systems of fewer unknowns are factored by the simplicial
  /// \f$ LDL^T \f$, larger ones by the supernodal \f$ LL^T \f$ as usual (which tells whether there
  /// is no negative eigenvalue, not how many there are)
  Eigen::Index inertia_threshold = 100000;

  std::string_view name() const
  {
    if(!symmetric) {
#ifdef CGAL_MESH_PARAMETERIZATION_HAS_CHOLMOD
      if(use_supernodal_ldu) return supernodal_ldu.name();
#endif
      return use_ldu ? ldu.name() : general.name();
    }
#ifdef CGAL_MESH_PARAMETERIZATION_HAS_CHOLMOD
    if(use_supernodal) return supernodal.name();
#endif
    return simplicial.name();
  }

  bool factor(const Matrix& A)
  {
    if(!symmetric) {
      use_ldu = false;
#ifdef CGAL_MESH_PARAMETERIZATION_HAS_CHOLMOD
      use_supernodal_ldu = false;
      if(!pivoting_needed && A.rows() >= supernodal_ldu_threshold && Supernodal_unpivoted_ldu::is_available()) {
        use_supernodal_ldu = supernodal_ldu.factor(A);
        return use_supernodal_ldu || general.factor(A); // a doubtful pivot: the pivoting LU
      }
#endif
      use_ldu = !pivoting_needed && A.rows() < multifrontal_threshold && ldu.factor(A);
      return use_ldu || general.factor(A);
    }
#ifndef CGAL_MESH_PARAMETERIZATION_HAS_CHOLMOD
    return simplicial.factor(A);
#else
    return choose_ordering(A) && factor_same_pattern(A);
#endif
  }

  /// analyzes the pattern of the symmetric matrix `A` (its values are not read) as `factor()`
  /// would and prepares its factorization, without factoring it: the fill-reducing ordering, the
  /// symbolic factor, and with `Cholmod_supernodal_llt` the rest of what its first factorization
  /// does before the numeric work (`Cholmod_supernodal_llt::analyze()`). `refactor()` then factors
  /// a matrix of this pattern numerically only. False when nothing was analyzed (a non-symmetric
  /// matrix, or the analysis failed): the next factorization is then `factor()`.
  bool analyze(const Matrix& A)
  {
    if(!symmetric) return false;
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

  /// factors a matrix with the same pattern and symmetry as the last one, keeping the
  /// symbolic analysis of the symmetric factorizations
  bool refactor(const Matrix& A)
  {
    if(!symmetric) return factor(A);
    return factor_same_pattern(A);
  }
  using Complex_matrix = Complex_sparse_matrix;
  using Complex_dense_matrix = Mesh_parameterization::Complex_dense_matrix;

  /// Hermitian systems with at least this many (complex) unknowns use the supernodal Cholesky
  /// factorization, without a symbolic analysis to choose (which the supernodal factorization
  /// does again): LSCM 6 to 9% faster from 11K unknowns on (camelhead.off 26.5 ms against 28.9,
  /// beetle.off 31.2 against 34.3, results.md). Below, the analysis still chooses: a long strip
  /// (maze.obj, 6.1K unknowns, 4.3 entries per column) factors faster simplicial
  Eigen::Index hermitian_supernodal_threshold = 10000;

  /// below `hermitian_supernodal_threshold`, a Hermitian system whose factorization takes at
  /// least this many multiply-adds (CHOLMOD's flop count: the sum of the squared column counts
  /// of its factor, diagonal included, in SuiteSparse's AMD ordering) uses the supernodal
  /// Cholesky factorization. Its fixed costs (the dense kernels' calls, the supernodes'
  /// bookkeeping) are what the simplicial one saves on small systems, not the fill, so the work
  /// decides. Measured on the LSCM systems of the shared meshes (whole calls, results.md): the
  /// simplicial factorization is faster only on tiny ones (nefertiti.off, 562 faces), the two tie at
  /// 8.4e5 (three_peaks.off, 1.9K unknowns), the supernodal one wins from 1e6 (head.off, 1.5K
  /// unknowns: 3.2 ms against 3.6; mushroom.off, 3.6e6: 5.1 against 7.6; mannequin-devil.off,
  /// 1.9e7: 32 against 40)
  double hermitian_supernodal_operations = 1e6;

  /// factors a complex Hermitian matrix (its lower triangle), see `Hermitian_solver_traits`
  bool factor_hermitian(const Complex_matrix& A)
  {
    symmetric = true;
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

  bool solve(const Dense_matrix& B, Dense_matrix& X)
  {
    if(!symmetric) {
#ifdef CGAL_MESH_PARAMETERIZATION_HAS_CHOLMOD
      if(use_supernodal_ldu) return supernodal_ldu.solve(B, X);
#endif
      return use_ldu ? ldu.solve(B, X) : general.solve(B, X);
    }
#ifdef CGAL_MESH_PARAMETERIZATION_HAS_CHOLMOD
    if(use_supernodal) return supernodal.solve(B, X);
#endif
    return simplicial.solve(B, X);
  }
  /// solves with the symmetric matrix last factored, in single precision where the factor is
  /// supernodal (`Cholmod_supernodal_llt::solve_in_single_precision()`), else as `solve()`: for
  /// preconditioners
  bool solve_in_single_precision(const Dense_matrix& B, Dense_matrix& X)
  {
#ifdef CGAL_MESH_PARAMETERIZATION_HAS_CHOLMOD
    if(symmetric && use_supernodal) return supernodal.solve_in_single_precision(B, X);
#endif
    return solve(B, X);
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
  /// factorization tells it (`Eigen_simplicial_ldlt::negative_pivots()`, or 0 after a
  /// successful supernodal \f$ LL^T \f$); the largest `std::size_t` when it does not (a failed or
  /// non-symmetric factorization, or the supernodal \f$ LL^T \f$ of an indefinite matrix)
  std::size_t negative_pivots() const
  {
    if(!symmetric) return std::numeric_limits<std::size_t>::max();
#ifdef CGAL_MESH_PARAMETERIZATION_HAS_CHOLMOD
    if(use_supernodal) return supernodal.negative_pivots();
#endif
    return simplicial.negative_pivots();
  }

private:
#ifdef CGAL_MESH_PARAMETERIZATION_HAS_CHOLMOD
  // The fill-reducing ordering of a new symmetric pattern, and the factorization it prefers;
  // forgets the analyses of the last one. False if the ordering failed.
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

  // A symmetric matrix with the pattern of the last factor(): by the factorization that pattern
  // prefers, or the simplicial one when the inertia is needed; each analyzes the pattern the
  // first time it factors it.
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

  bool symmetric = false;
  bool pivoting_needed = false;
  bool inertia_needed = false;
  int block_size = 1;
  bool use_supernodal = false;
  bool use_ldu = false;
#ifdef CGAL_MESH_PARAMETERIZATION_HAS_CHOLMOD
  bool use_supernodal_ldu = false;
  Supernodal_unpivoted_ldu supernodal_ldu;
  bool prefers_supernodal = false;                                 // by the work of the pattern
  bool simplicial_has_pattern = false, supernodal_has_pattern = false; // of the last factor()
  // the fill-reducing ordering of the last factor()'s pattern, if it was analyzed (SuiteSparse's
  // AMD below the threshold, the ordering of its blocks above it with set_block_size())
  Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> ordering;
#endif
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
