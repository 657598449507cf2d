// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_SOLVERS_CHOLMOD_SOLVER_H
#define CGAL_MESH_PARAMETERIZATION_SOLVERS_CHOLMOD_SOLVER_H

/// \file cholmod_solver.h
/// Solver traits over CHOLMOD's supernodal Cholesky factorization (SuiteSparse). Needs CHOLMOD:
/// link the `CGAL::Mesh_parameterization` CMake target, which links CHOLMOD and defines
/// `CGAL_MESH_PARAMETERIZATION_HAS_CHOLMOD` when it is found.

#include <CGAL/Mesh_parameterization/internal/parallel_chunks.h>
#include <CGAL/Mesh_parameterization/solvers/eigen_solvers.h>
#include <CGAL/Mesh_parameterization/solvers/internal/cholmod_supernodal_factor.h>
#include <CGAL/Mesh_parameterization/solvers/internal/solver_threads.h>

#include <array>
#include <cstddef>
#include <limits>
#include <memory>
#include <string_view>

namespace CGAL {
namespace Mesh_parameterization {

/// \ingroup PkgMeshParameterizationSolvers
/// The fill-reducing ordering CHOLMOD uses.
enum class Cholmod_ordering {
  Automatic, ///< CHOLMOD's own choice: AMD, then METIS if AMD's fill is high
  Amd,       ///< approximate minimum degree: the default (the fastest in total on mesh matrices)
  Metis,     ///< METIS nested dissection: less fill, but the ordering itself is slow
  Nesdis     ///< CHOLMOD's nested dissection (METIS with constrained minimum degree)
};

/// \ingroup PkgMeshParameterizationSolvers
/// CHOLMOD's supernodal \f$ LL^T \f$ factorization for symmetric positive definite matrices, and
/// for complex Hermitian ones; with an optimized BLAS it is the fastest factorization of the package
/// on large meshes, and `Default_solver` uses it for large symmetric systems when CHOLMOD is found.
/// CHOLMOD orders the matrix and analyzes it; the numeric factorization and, for real factors, the
/// solves are the package's (the same left-looking supernodal algorithm without the OpenMP regions
/// that cost Debian's CHOLMOD a system call each; `benchmark/Mesh_parameterization/kernel_rule_benchmark.cpp`
/// compares them in whole calls), CHOLMOD's own where the BLAS and LAPACK routines they need are not
/// found in the process. It prints nothing (CHOLMOD's messages are off: a matrix that is not
/// positive definite is told by `factor()` returning false), and it changes no setting of the
/// process (see `tune_suitesparse_for_this_process()`). Model of `Sparse_solver_traits` and
/// `Hermitian_solver_traits`.
///
/// Use it as `Cholmod_supernodal_llt`; the template parameter only defers the compilation of its
/// members to the translation units that call them.
template <typename Instantiate_on_use = void>
struct Basic_cholmod_supernodal_llt
{
  /// the sparse matrix type
  using Matrix = Sparse_matrix;
  /// the dense matrix type of right-hand sides and solutions
  using Dense_matrix = Mesh_parameterization::Dense_matrix;
  /// whether the matrices given to `factor()` must be symmetric
  static constexpr bool requires_symmetric = true;

  /// the fill-reducing ordering. AMD by default: METIS's orderings of mesh matrices have less fill,
  /// but take longer to compute than they save (benchmark/Mesh_parameterization/solver_study.cpp)
  Cholmod_ordering ordering = Cholmod_ordering::Amd;

  /// whether the real factorizations share the independent subtrees of the elimination tree among
  /// TBB's threads (when CGAL is linked with TBB), each subtree factored on one thread, which then
  /// sums its updates to the top of the tree (the last separators), factored after them; the solves
  /// with such a factor are shared the same way. Off by default: the algorithms turn it on for a
  /// `CGAL::Parallel_tag` (through `Default_solver::set_concurrent_subtrees()`). It takes effect only
  /// in a process tuned by `tune_suitesparse_for_this_process()`, where OpenBLAS runs one thread
  /// per call: elsewhere OpenBLAS's own threads, inside each worker's products, and the workers
  /// compete for the cores, and sharing was measured slower than one thread. The complex
  /// (Hermitian) factorizations stay on one thread: their small products go through the BLAS,
  /// whose calls take a lock the workers would contend for. The result is the factor of one thread
  /// up to round-off (the updates of the top come in another order); small factors, for which
  /// starting the workers would cost more than it saves, are not shared.
  bool concurrent_subtrees = false;

  /// CHOLMOD's relaxed supernodal amalgamation (its `nrelax`): a supernode and its parent are
  /// merged when the result has at most `amalgamation_columns[0]` columns, or at most
  /// `amalgamation_columns[1]` and at most 80% explicit zeros, or at most
  /// `amalgamation_columns[2]` and at most 10% (CHOLMOD's `zrelax`, kept at its defaults). The
  /// default is CHOLMOD's own, the fastest measured with the package's numeric factorization
  /// (larger supernodes only paid while CHOLMOD's OpenMP regions cost a system call each).
  std::array<std::size_t, 3> amalgamation_columns = {4, 16, 48};

  /// the name that results and reports give
  std::string_view name() const { return "CHOLMOD supernodal LLT"; }

  /// the complex sparse matrix type of the Hermitian systems
  using Complex_matrix = Complex_sparse_matrix;
  /// the complex dense matrix type of their right-hand sides and solutions
  using Complex_dense_matrix = Mesh_parameterization::Complex_dense_matrix;

  /// factors `A`; false if the factorization fails
  bool factor(const Matrix& A) { return compute(solver, A); }

  /// factors a complex Hermitian matrix, of which only the lower triangle is read (see
  /// `Hermitian_solver_traits`), with the same options
  bool factor_hermitian(const Complex_matrix& A) { return compute(hermitian, A); }

  /// solves with the Hermitian matrix last factored
  bool solve_hermitian(const Complex_dense_matrix& B, Complex_dense_matrix& X) { return solve_with(hermitian, B, X); }

  /// factors a matrix with the same pattern as the last one, keeping its ordering and symbolic
  /// analysis (the iterations of `abf_plus_plus()` do this)
  bool refactor(const Matrix& A)
  {
    if(!solver) return factor(A);
    internal::Scoped_solver_threads limit;
    solver->set_workers(workers());
    solver->factorize(A);
    return solver->info() == Eigen::Success;
  }

  /// analyzes the pattern of `A` (its values are not read) for the factorizations to come, with
  /// the fill-reducing ordering `order` if it is not null (as `factor(A, order)`), and prepares
  /// them: CHOLMOD's symbolic factor, the layout of the permuted matrix, the schedule of the
  /// workers, and the factor's memory, touched once. `refactor()` then factors a matrix of this
  /// pattern numerically only. (`minimize_distortion()` has its Newton matrix analyzed while the
  /// mean-value start is computed.)
  bool analyze(const Matrix& A, const int* order = nullptr)
  {
    if(!analyze_into(solver, A, order)) return false;
    internal::Scoped_solver_threads limit;
    solver->prepare_factorization(A);
    return true;
  }

  /// solves for each column of `B` with the last factorization into `X`; false on failure
  bool solve(const Dense_matrix& B, Dense_matrix& X) { return solve_with(solver, B, X); }

  /// solves with the matrix last factored, its factor rounded to single precision (once per
  /// factorization, at the first such solve): the triangular solves read half the memory, which
  /// bounds their time, and round to about 7 digits instead of 16 (the error of the solution
  /// grows with the condition number of the matrix from there). For preconditioners (the
  /// conjugate gradient of `minimize_distortion()` on later Newton matrices, which solves many
  /// times with each factor). Solves in double precision where the single-precision BLAS
  /// routines are not found.
  bool solve_in_single_precision(const Dense_matrix& B, Dense_matrix& X)
  {
    if(!solver) return false;
    {
      internal::Scoped_solver_threads limit;
      if(solver->solve_in_single_precision(B, X)) return true;
    }
    return solve(B, X);
  }

  /// factors `A` with the fill-reducing ordering `order` instead of `ordering` (row `order[k]`
  /// of `A` comes k-th; CHOLMOD's postordering is applied on top)
  bool factor(const Matrix& A, const int* order) { return compute(solver, A, order); }
  /// the same for a Hermitian matrix
  bool factor_hermitian(const Complex_matrix& A, const int* order) { return compute(hermitian, A, order); }

  /// whether the matrix last factored is positive definite (an \f$ LL^T \f$ factorization
  /// fails on any other)
  bool is_positive_definite() const { return solver && solver->info() == Eigen::Success; }
  /// 0 if the matrix last factored is positive definite, else unknown: the largest `std::size_t`
  std::size_t negative_pivots() const { return is_positive_definite() ? 0 : std::numeric_limits<std::size_t>::max(); }

  /// \cond SKIP_IN_MANUAL
  using Solver = internal::Cholmod_supernodal<Sparse_matrix>;
  std::shared_ptr<Solver> solver; // created by factor(): Eigen's solvers are not copyable
  using Hermitian_solver = internal::Cholmod_supernodal<Complex_matrix>;
  std::shared_ptr<Hermitian_solver> hermitian; // created by factor_hermitian()
  /// \endcond

private:
  std::size_t workers() const
  {
    return concurrent_subtrees && internal::solver_thread_limits_enabled().load() ? internal::concurrent_threads() : 1;
  }

  // a new analysis (real or complex) with this object's options, and the ordering `order` if given
  template <typename S, typename M>
  bool analyze_into(std::shared_ptr<S>& s, const M& A, const int* order)
  {
    internal::Scoped_solver_threads limit;
    s = std::make_shared<S>();
    s->set_workers(workers());
    configure(s->cholmod());
    if(order) s->analyze_pattern_ordered(A, order);
    else s->analyzePattern(A);
    return s->info() == Eigen::Success;
  }
  // a new factorization: analysis, then numeric factorization
  template <typename S, typename M>
  bool compute(std::shared_ptr<S>& s, const M& A, const int* order = nullptr)
  {
    if(!analyze_into(s, A, order)) return false;
    internal::Scoped_solver_threads limit;
    s->factorize(A);
    return s->info() == Eigen::Success;
  }
  template <typename S, typename D>
  bool solve_with(const std::shared_ptr<S>& s, const D& B, D& X) const
  {
    if(!s) return false;
    internal::Scoped_solver_threads limit;
    if(s->solve_concurrently(B, X)) return true;
    X = s->solve(B);
    return s->info() == Eigen::Success && X.allFinite();
  }
  void configure(cholmod_common& c) const
  {
    switch(ordering) {
      case Cholmod_ordering::Automatic: c.nmethods = 0; break;
      case Cholmod_ordering::Amd: c.nmethods = 1; c.method[0].ordering = CHOLMOD_AMD; break;
      case Cholmod_ordering::Metis: c.nmethods = 1; c.method[0].ordering = CHOLMOD_METIS; break;
      case Cholmod_ordering::Nesdis: c.nmethods = 1; c.method[0].ordering = CHOLMOD_NESDIS; break;
    }
    c.postorder = 1;
    for(int k = 0; k < 3; ++k) c.nrelax[k] = amalgamation_columns[std::size_t(k)];
    // A library does not print: CHOLMOD would write "warning: not definite" on standard output
    // for every indefinite matrix (minimize_distortion() factors some on purpose, then shifts
    // them); the caller learns it from the return value. An indefinite matrix also stops the
    // factorization at the first bad pivot instead of finishing a factor nobody uses.
    c.print = 0;
    c.quick_return_if_not_posdef = 1;
  }
};

/// \ingroup PkgMeshParameterizationSolvers
/// CHOLMOD's supernodal \f$ LL^T \f$ factorization: see `Basic_cholmod_supernodal_llt`.
using Cholmod_supernodal_llt = Basic_cholmod_supernodal_llt<>;

} // namespace Mesh_parameterization
} // namespace CGAL

#endif
