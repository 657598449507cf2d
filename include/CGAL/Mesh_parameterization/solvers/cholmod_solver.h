// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_SOLVERS_CHOLMOD_SOLVER_H
#define CGAL_MESH_PARAMETERIZATION_SOLVERS_CHOLMOD_SOLVER_H

/// \file cholmod_solver.h
/// Solver traits over CHOLMOD's supernodal Cholesky factorization (SuiteSparse), through Eigen's
/// CholmodSupport. Needs CHOLMOD: link the `CGAL::Mesh_parameterization` CMake target, which
/// links CHOLMOD and defines `CGAL_MESH_PARAMETERIZATION_HAS_CHOLMOD` when it is found.

#include <CGAL/Mesh_parameterization/solvers/eigen_solvers.h>
#include <CGAL/Mesh_parameterization/solvers/internal/solver_threads.h>
#include <CGAL/Mesh_parameterization/solvers/internal/supernodal_cholesky.h>

#include <Eigen/CholmodSupport>

#include <algorithm>
#include <array>
#include <cstddef>
#include <limits>
#include <memory>
#include <string_view>
#include <vector>

namespace CGAL {
namespace Mesh_parameterization {
namespace internal {

// Whether the package's numeric supernodal factorization and solves are used (else CHOLMOD's,
// on the same analysis and permuted layout): a switch for benchmark/kernel_rule_benchmark.cpp,
// which decides whether they stay.
inline bool& own_supernodal_kernels()
{
  static bool on = true;
  return on;
}

// Eigen's CHOLMOD supernodal factorization, which can also be given the fill-reducing ordering
// of its analysis, and which permutes the matrix itself. CHOLMOD factors P A P^T: given the
// lower triangle of A, cholmod_factorize() makes two permuted and transposed copies of it for
// each factorization (triu(P A P^T), then its transpose), in new memory each time. Here the
// lower triangle of P A P^T is laid out once per analysis, in memory kept for the next
// factorizations of the same pattern; a factorization writes the values of A into it and calls
// cholmod_super_numeric(), which is what cholmod_factorize() calls on its copies.
template <typename M>
struct Cholmod_supernodal : Eigen::CholmodSupernodalLLT<M, Eigen::Lower>
{
  using Base = Eigen::CholmodSupernodalLLT<M, Eigen::Lower>;
  using Scalar = typename M::Scalar;

  Cholmod_supernodal() = default;
  Cholmod_supernodal(const Cholmod_supernodal&) = delete;
  Cholmod_supernodal& operator=(const Cholmod_supernodal&) = delete;
  ~Cholmod_supernodal() { forget_permuted_matrix(); }

  // analyzePattern() with the ordering `order`: row order[k] of `a` comes k-th in the factor
  // (CHOLMOD's `Perm`); CHOLMOD's postordering is still applied on top of it
  void analyze_pattern_ordered(const M& a, const int* order)
  {
    forget_permuted_matrix();
    if(this->m_cholmodFactor) {
      cholmod_free_factor(&this->m_cholmodFactor, &this->cholmod());
      this->m_cholmodFactor = nullptr;
    }
    cholmod_common& c = this->cholmod();
    const int methods = c.nmethods, ordering = c.method[0].ordering;
    c.nmethods = 1;
    c.method[0].ordering = CHOLMOD_GIVEN;
    cholmod_sparse A = Eigen::viewAsCholmod(a.template selfadjointView<Eigen::Lower>());
    this->m_cholmodFactor = cholmod_analyze_p(&A, const_cast<int*>(order), nullptr, 0, &c);
    c.nmethods = methods;
    c.method[0].ordering = ordering;
    this->m_isInitialized = true;
    this->m_info = this->m_cholmodFactor ? Eigen::Success : Eigen::NumericalIssue;
    this->m_analysisIsOk = this->m_cholmodFactor != nullptr;
    this->m_factorizationIsOk = false;
  }
  void analyzePattern(const M& a)
  {
    forget_permuted_matrix();
    Base::analyzePattern(a);
  }
  void compute(const M& a)
  {
    analyzePattern(a);
    if(this->m_info == Eigen::Success) factorize(a);
  }

  // the fill-reducing ordering of the analysis (CHOLMOD's `Perm`: row perm[k] of A comes k-th),
  // null before one
  const int* permutation() const
  {
    return this->m_cholmodFactor ? static_cast<const int*>(this->m_cholmodFactor->Perm) : nullptr;
  }

  // The numeric factorization of `a`, which must have the pattern of the analysis (as for
  // Eigen's factorize(); its size and column starts are checked). Eigen's, which lets CHOLMOD
  // permute, when `a` is not compressed or the permuted copy cannot be allocated.
  void factorize(const M& a)
  {
    eigen_assert(this->m_analysisIsOk && "analyze the pattern first");
    single_precision_valid_ = false;
    cholmod_factor* L = this->m_cholmodFactor;
    if(!a.isCompressed() || !L->is_super || L->itype != CHOLMOD_INT ||
       !(has_permuted_matrix_of(a) || lay_out_permuted_matrix(a))) {
      Base::factorize(a);
      return;
    }
    write_permuted_values(a);
    cholmod_common& c = this->cholmod();
    bool ok;
    if(has_supernodal_cholesky<Scalar>() && own_supernodal_kernels()) {
      make_schedule();
      ok = supernodal_cholesky<Scalar>(*permuted_, L, c, &schedule_);
    } else {
      double beta[2] = {0, 0};
      ok = cholmod_super_numeric(permuted_, nullptr, beta, L, &c);
    }
    // on failure, minor is the column at which it failed; on success, n (as in Eigen's)
    this->m_info = ok && L->minor == L->n ? Eigen::Success : Eigen::NumericalIssue;
    this->m_factorizationIsOk = true;
  }

  // What the first factorize() of a matrix of `a`'s pattern does before its numeric work, done
  // ahead (Cholmod_supernodal_llt::analyze()): the permuted copy laid out, the workers' schedule
  // made, and the factor's values and their single-precision copy allocated and written once.
  // The first touch of their pages costs about as much as the numeric factorization itself (56
  // ms of the first 126 on the 74K-face disk's Newton matrix; the first write of its 23 MB
  // single-precision copy made 7.3K of the L2 stretch minimization's 37K page faults). Nothing is
  // done where factorize() would not do it.
  void prepare_factorization(const M& a)
  {
    cholmod_factor* L = this->m_cholmodFactor;
    if(!this->m_analysisIsOk || !a.isCompressed() || !L->is_super || L->itype != CHOLMOD_INT ||
       !has_supernodal_cholesky<Scalar>() || !own_supernodal_kernels() || !(has_permuted_matrix_of(a) || lay_out_permuted_matrix(a)))
      return;
    make_schedule();
    constexpr int xtype = Eigen::NumTraits<Scalar>::IsComplex ? CHOLMOD_COMPLEX : CHOLMOD_REAL;
    if(L->xtype == CHOLMOD_PATTERN && cholmod_change_factor(xtype, 1, 1, 1, 1, L, &this->cholmod()))
      std::fill_n(static_cast<Scalar*>(L->x), L->xsize, Scalar(0));
    if constexpr(!Eigen::NumTraits<Scalar>::IsComplex)
      if(L->xtype == CHOLMOD_REAL && Supernodal_solve_kernels<float>::instance().found())
        single_precision_values_.assign(L->xsize, 0.f);
  }

  // Solves with the factor rounded to single precision (supernodal_solve<float>()), rounded once
  // per factorization, at the first such solve. False where it cannot run (a complex or
  // simplicial factor, the single-precision BLAS not found, no factorization): the caller then
  // solves in double precision.
  template <typename D>
  bool solve_in_single_precision(const D& B, D& X)
  {
    if constexpr(Eigen::NumTraits<Scalar>::IsComplex) {
      (void)B, (void)X;
      return false;
    } else {
      if(!can_solve_supernodal<float>()) return false;
      const cholmod_factor* L = this->m_cholmodFactor;
      if(!single_precision_valid_) {
        const double* x = static_cast<const double*>(L->x);
        single_precision_values_.assign(x, x + L->xsize);
        single_precision_valid_ = true;
      }
      return solve_supernodal(B, X, single_precision_values_.data(), single_precision_rhs_, single_precision_workspace_);
    }
  }

  // Solves with the factor by supernodal_solve<double>() when it is shared among workers (its
  // solves are then concurrent); false where it is not or cannot run: the caller then solves by
  // CHOLMOD's cholmod_solve().
  template <typename D>
  bool solve_concurrently(const D& B, D& X)
  {
    if constexpr(Eigen::NumTraits<Scalar>::IsComplex) {
      (void)B, (void)X;
      return false;
    } else {
      if(!schedule_made_ || !schedule_.concurrent() || !can_solve_supernodal<double>()) return false;
      return solve_supernodal(B, X, static_cast<const double*>(this->m_cholmodFactor->x), double_rhs_, double_workspace_);
    }
  }

  // The workers of the factorizations and of the solves with their factors: the independent
  // subtrees of the elimination tree are shared among them, run on TBB's threads
  // (supernodal_schedule.h; fewer threads than workers run them in turn); 1, the default, for one.
  // The complex (Hermitian) factors stay on one thread: their small products, which only the
  // BLAS has for them, contend for OpenBLAS's lock (LSCM on face.obj: 20.8 ms on two threads
  // against 19.3 on one).
  void set_workers(std::size_t workers)
  {
    if(Eigen::NumTraits<Scalar>::IsComplex) workers = 1;
    workers = std::max<std::size_t>(workers, 1);
    if(workers != workers_) schedule_made_ = false;
    workers_ = workers;
  }
  // the schedule of the last factorization (not concurrent before one, or if it was not shared)
  const Supernodal_schedule& schedule() const { return schedule_; }
  // CHOLMOD's factor, null before an analysis
  const cholmod_factor* factor() const { return this->m_cholmodFactor; }
  // below this estimated work (supernodal_schedule.h) a factor is not shared among workers:
  // about 1 ms of factorization, against some 20 us to start a worker
  static constexpr double minimum_concurrent_work = 2e7;

private:
  void make_schedule()
  {
    if(schedule_made_) return;
    schedule_ = make_supernodal_schedule(*this->m_cholmodFactor, workers_, minimum_concurrent_work);
    schedule_made_ = true;
  }
  // whether supernodal_solve<Real>() can solve with the factor
  template <typename Real>
  bool can_solve_supernodal() const
  {
    const cholmod_factor* L = this->m_cholmodFactor;
    return L && this->m_factorizationIsOk && this->m_info == Eigen::Success && L->is_super &&
           L->xtype == CHOLMOD_REAL && L->itype == CHOLMOD_INT && Supernodal_solve_kernels<Real>::instance().found() &&
           own_supernodal_kernels();
  }
  // X = A^-1 B by supernodal_solve() with the factor's values `values` (in Real), column by column
  template <typename D, typename Real>
  bool solve_supernodal(const D& B, D& X, const Real* values, std::vector<Real>& rhs,
                        Supernodal_solve_workspace<Real>& workspace)
  {
    const cholmod_factor* L = this->m_cholmodFactor;
    const int n = int(L->n);
    const int* perm = static_cast<const int*>(L->Perm);
    X.resize(B.rows(), B.cols());
    rhs.resize(std::size_t(n));
    // the permutations too in one chunk per worker
    const std::size_t chunks = schedule_made_ && schedule_.concurrent() ? schedule_.workers.size() : 1;
    for(Eigen::Index c = 0; c < B.cols(); ++c) {
      for_each_chunk(std::size_t(n), chunks, [&](std::size_t, std::size_t k0, std::size_t k1) {
        for(std::size_t k = k0; k < k1; ++k) rhs[k] = Real(B(perm[k], c));
      });
      supernodal_solve(*L, values, rhs.data(), workspace, schedule_made_ ? &schedule_ : nullptr);
      for_each_chunk(std::size_t(n), chunks, [&](std::size_t, std::size_t k0, std::size_t k1) {
        for(std::size_t k = k0; k < k1; ++k) X(perm[k], c) = double(rhs[k]);
      });
    }
    return X.allFinite();
  }

  void forget_permuted_matrix()
  {
    single_precision_valid_ = false;
    schedule_made_ = false;
    if(permuted_) cholmod_free_sparse(&permuted_, &this->cholmod());
    permuted_ = nullptr;
    outer_of_.clear();
  }

  bool has_permuted_matrix_of(const M& a) const
  {
    return permuted_ && outer_of_.size() == std::size_t(a.rows()) + 1 &&
           std::equal(outer_of_.begin(), outer_of_.end(), a.outerIndexPtr());
  }

  // Calls f(p, column, row, conjugated) for each entry p of `a`'s lower triangle, in the order
  // of `a`: its place (row, column) in the lower triangle of P a P^T, P of the analysis, i.e.
  // entry (i, j) goes to (new[i], new[j]), or conjugated to (new[j], new[i]) if that is the
  // lower one. Both the layout and each factorization's values follow this order.
  template <typename F>
  void for_each_permuted_entry(const M& a, F f) const
  {
    const int* outer = a.outerIndexPtr();
    const int* inner = a.innerIndexPtr();
    for(int j = 0; j < int(a.cols()); ++j)
      for(int p = outer[j]; p < outer[j + 1]; ++p) {
        if(inner[p] < j) continue; // the upper triangle is not read, as by CHOLMOD
        const int ni = new_index_[std::size_t(inner[p])], nj = new_index_[std::size_t(j)];
        if(ni >= nj) f(p, nj, ni, false);
        else f(p, ni, nj, true);
      }
  }

  // The pattern of the lower triangle of P a P^T, its rows not sorted (cholmod_super_numeric()
  // and supernodal_cholesky() add each entry into the factor wherever it is). Its memory comes
  // from SuiteSparse (on huge pages in a tuned process, tune_suitesparse_for_this_process()).
  bool lay_out_permuted_matrix(const M& a)
  {
    forget_permuted_matrix();
    const int n = int(a.rows());
    const int* perm = static_cast<const int*>(this->m_cholmodFactor->Perm);
    new_index_.resize(std::size_t(n));
    for(int k = 0; k < n; ++k) new_index_[std::size_t(perm[k])] = k;
    next_.assign(std::size_t(n) + 1, 0);
    for_each_permuted_entry(a, [&](int, int column, int, bool) { ++next_[std::size_t(column) + 1]; });
    for(int k = 0; k < n; ++k) next_[std::size_t(k) + 1] += next_[std::size_t(k)];
    cholmod_common& c = this->cholmod();
    constexpr int xtype = Eigen::NumTraits<Scalar>::IsComplex ? CHOLMOD_COMPLEX : CHOLMOD_REAL;
    permuted_ = cholmod_allocate_sparse(std::size_t(n), std::size_t(n), std::size_t(next_[std::size_t(n)]), 0, 1, -1,
                                        xtype, &c);
    if(!permuted_) return false;
    std::copy(next_.begin(), next_.end(), static_cast<int*>(permuted_->p));
    int* permuted_inner = static_cast<int*>(permuted_->i);
    for_each_permuted_entry(a, [&](int, int column, int row, bool) { permuted_inner[next_[std::size_t(column)]++] = row; });
    outer_of_.assign(a.outerIndexPtr(), a.outerIndexPtr() + n + 1);
    return true;
  }

  // the values of `a` into the permuted copy, in the order of lay_out_permuted_matrix()
  void write_permuted_values(const M& a)
  {
    const Scalar* values = a.valuePtr();
    Scalar* permuted_values = static_cast<Scalar*>(permuted_->x);
    const int* permuted_outer = static_cast<const int*>(permuted_->p);
    std::copy(permuted_outer, permuted_outer + a.rows(), next_.begin());
    for_each_permuted_entry(a, [&](int p, int column, int, bool conjugated) {
      Scalar& x = permuted_values[next_[std::size_t(column)]++];
      if constexpr(Eigen::NumTraits<Scalar>::IsComplex) x = conjugated ? std::conj(values[p]) : values[p];
      else x = values[p], (void)conjugated;
    });
  }

  cholmod_sparse* permuted_ = nullptr; // the lower triangle of P A P^T
  std::vector<int> outer_of_;          // the column starts of the A it was laid out for
  std::vector<int> new_index_, next_;  // P as new_index_[old], and a cursor per column
  // the factor's values rounded to float, valid until the next factorization, and work arrays
  std::vector<float> single_precision_values_, single_precision_rhs_;
  Supernodal_solve_workspace<float> single_precision_workspace_;
  std::vector<double> double_rhs_;
  Supernodal_solve_workspace<double> double_workspace_;
  bool single_precision_valid_ = false;
  // the schedule of the workers, made at the first factorization of an analysis
  std::size_t workers_ = 1;
  Supernodal_schedule schedule_;
  bool schedule_made_ = false;
};

// SuiteSparse's AMD ordering of the symmetric matrix of lower triangle `a`, in the convention of
// Simplicial_ldlt (row ordering.indices()[k] of `a` comes k-th), and the size of the simplicial
// factor in that ordering: its entries below the diagonal and the multiply-adds of its
// factorization (CHOLMOD's flop count, the sum of the squared column counts, diagonal
// included). CHOLMOD's symbolic analysis gives both without allocating the factor's values.
// Given this ordering, CHOLMOD's supernodal factorization is much faster than given Eigen's AMD
// for about the same fill (LSCM on camelhead.off: 42-45 ms against 62-65, results.md). An empty
// ordering if it failed.
struct Simplicial_analysis
{
  Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> ordering;
  double entries = 0, operations = 0;
};
template <typename M>
Simplicial_analysis suitesparse_analysis(const M& a)
{
  Simplicial_analysis result;
  cholmod_common c;
  cholmod_start(&c);
  c.print = 0;
  c.nmethods = 1;
  c.method[0].ordering = CHOLMOD_AMD;
  c.supernodal = CHOLMOD_SIMPLICIAL;
  cholmod_sparse A = Eigen::viewAsCholmod(a.template selfadjointView<Eigen::Lower>());
  if(cholmod_factor* L = cholmod_analyze(&A, &c)) {
    const int* perm = static_cast<const int*>(L->Perm);
    result.ordering.resize(a.rows());
    std::copy(perm, perm + a.rows(), result.ordering.indices().data());
    result.entries = c.lnz - double(a.rows());
    result.operations = c.fl;
    cholmod_free_factor(&L, &c);
  }
  cholmod_finish(&c);
  return result;
}

// A CHOLMOD view (no values) of the lower triangle of a symmetric pattern given by its column
// starts and rows, for cholmod_analyze(); the arrays must outlive the view
inline cholmod_sparse lower_pattern_view(std::vector<int>& outer, std::vector<int>& inner)
{
  cholmod_sparse G{};
  G.nrow = G.ncol = outer.size() - 1;
  G.nzmax = inner.size();
  G.p = outer.data();
  G.i = inner.data();
  G.stype = -1;
  G.itype = CHOLMOD_INT;
  G.xtype = CHOLMOD_PATTERN;
  G.dtype = CHOLMOD_DOUBLE;
  G.packed = 1;
  return G;
}

// The fill-reducing ordering of a symmetric matrix (lower triangle `a`) whose unknowns come in
// blocks of `block` consecutive ones sharing their pattern (the u and v of a vertex in the
// Newton matrices of minimize_distortion()): computed on the graph of the blocks, `block` times
// smaller in nodes and `block`^2 in entries, and expanded (the unknowns of a block stay
// together; row order[k] of `a` comes k-th). AMD, then METIS nested dissection when AMD's
// factor would take at least `nested_dissection_operations` multiply-adds and METIS's takes
// fewer. `operations` estimates the multiply-adds of the factorization in the ordering kept
// (CHOLMOD's count on the block graph, times block^3). On the 74K-face disk of the benchmark
// (37K vertices) METIS takes 140 ms on the block graph (250 ms on the whole matrix) and cuts
// the work of each factorization from 3.6e9 to 1.5e9 and the factor's entries by a quarter; on
// face.obj (34K unknowns: 2.9e8 against 2.3e8) it would not pay (results.md). `order` is empty
// if CHOLMOD failed or the size is not a multiple of `block`; AMD alone is used where CHOLMOD
// was built without METIS.
struct Block_ordering
{
  std::vector<int> order;
  double operations = 0;
  bool nested_dissection = false;
};
template <typename M>
Block_ordering block_fill_reducing_ordering(const M& a, int block, double nested_dissection_operations)
{
  Block_ordering result;
  const int n = int(a.rows());
  if(block < 1 || n % block != 0 || !a.isCompressed()) return result;
  const int nodes = n / block;
  // the lower triangle of the block graph: block row I in block column J when an entry of
  // column block J (the block's first column) has a row of block I >= J
  std::vector<int> outer(std::size_t(nodes) + 1, 0), inner, mark(std::size_t(nodes), -1);
  const int* a_outer = a.outerIndexPtr();
  const int* a_inner = a.innerIndexPtr();
  for(int J = 0; J < nodes; ++J) {
    const int j = block * J;
    for(int p = a_outer[j]; p < a_outer[j + 1]; ++p) {
      const int I = a_inner[p] / block;
      if(I < J || mark[std::size_t(I)] == J) continue;
      mark[std::size_t(I)] = J;
      inner.push_back(I);
    }
    outer[std::size_t(J) + 1] = int(inner.size());
  }
  cholmod_common c;
  cholmod_start(&c);
  c.print = 0;
  c.nmethods = 1;
  c.supernodal = CHOLMOD_SIMPLICIAL; // the analysis counts the work; no factor is allocated
  cholmod_sparse G = lower_pattern_view(outer, inner);
  std::vector<int> best;
  auto analyze = [&](int method) {
    c.method[0].ordering = method;
    cholmod_factor* L = cholmod_analyze(&G, &c);
    if(!L) return;
    // a column of the block graph stands for `block` columns of the factor, each about
    // `block` times as long
    const double operations = c.fl * block * block * block;
    if(best.empty() || operations < result.operations) {
      result.operations = operations;
      result.nested_dissection = method == CHOLMOD_METIS;
      const int* perm = static_cast<const int*>(L->Perm);
      best.assign(perm, perm + nodes);
    }
    cholmod_free_factor(&L, &c);
  };
  analyze(CHOLMOD_AMD);
  if(!best.empty() && result.operations >= nested_dissection_operations) analyze(CHOLMOD_METIS);
  cholmod_finish(&c);
  if(best.empty()) return result;
  result.order.resize(std::size_t(n));
  for(int k = 0; k < nodes; ++k)
    for(int b = 0; b < block; ++b) result.order[std::size_t(block * k + b)] = block * best[std::size_t(k)] + b;
  return result;
}

} // namespace internal

/// \ingroup PkgMeshParameterizationSolvers
/// The fill-reducing ordering CHOLMOD uses.
enum class Cholmod_ordering {
  Automatic, ///< CHOLMOD's own choice: AMD, then METIS if AMD's fill is high
  Amd,       ///< approximate minimum degree: the default (fastest in total, see below)
  Metis,     ///< METIS nested dissection: less fill, but the ordering itself is slow
  Nesdis     ///< CHOLMOD's nested dissection (METIS with constrained minimum degree)
};

/// \ingroup PkgMeshParameterizationSolvers
/// CHOLMOD's supernodal \f$ LL^T \f$ factorization for symmetric positive definite matrices; with
/// an optimized BLAS (OpenBLAS) it is the fastest solver of the package on large meshes, and the
/// default for symmetric systems when CHOLMOD is found. CHOLMOD orders the matrix, analyzes it
/// and solves with the factor (unless it is shared among threads, `concurrent_subtrees`); the
/// numeric factorization itself is the package's, the same
/// left-looking supernodal algorithm without the OpenMP regions that cost Debian's CHOLMOD a
/// system call each (whole calls 1.15 to 1.3 times faster, internal/supernodal_cholesky.h), with
/// CHOLMOD's own where the BLAS and LAPACK routines it needs are not found in the process. It
/// prints nothing (CHOLMOD's messages are off: a matrix that is not positive definite is told by
/// `factor()` returning false). Model of `Sparse_solver_traits` and `Hermitian_solver_traits`.
struct Cholmod_supernodal_llt
{
  using Matrix = Sparse_matrix;
  using Dense_matrix = Mesh_parameterization::Dense_matrix;
  static constexpr bool requires_symmetric = true;

  /// the fill-reducing ordering. AMD is the default: on a disk of 500K unknowns METIS halves the
  /// factorization flops, but computing the ordering costs 2.5 to 3 s, more than it saves
  /// (AMD: 3.6 s in all, METIS: 6.2 s, CHOLMOD's automatic choice: 5.7 s; see
  /// benchmark/Mesh_parameterization/solver_study.cpp)
  Cholmod_ordering ordering = Cholmod_ordering::Amd;

  /// whether the real factorizations share the independent subtrees of the elimination tree among
  /// TBB's threads (when CGAL is linked with TBB: the package's CMake target links it when found),
  /// each subtree factored on one thread, which then sums its updates to the top of the tree (the
  /// last separators), factored after them; the solves with such a factor, in double and in
  /// single precision, are shared the same way (they are then the package's, not CHOLMOD's).
  /// The complex (Hermitian) factorizations stay on one thread (their small products go through
  /// OpenBLAS's locked calls, and two threads were slower). The result is the factor of one thread up to
  /// round-off (the updates of the top come in another order). Factors of less than about 1 ms
  /// stay on one thread. On the 2-core test machine: 40 to 42 ms against 62 to 64 for the Newton
  /// matrix of the benchmark's 74K-face disk (whose top is one supernode of 888 columns);
  /// results.md.
  bool concurrent_subtrees = true;

  /// CHOLMOD's relaxed supernodal amalgamation (its `nrelax`): a supernode and its parent are
  /// merged when the result has at most `amalgamation_columns[0]` columns, or at most
  /// `amalgamation_columns[1]` and at most 80% explicit zeros, or at most
  /// `amalgamation_columns[2]` and at most 10% (CHOLMOD's `zrelax`, kept at its defaults). The
  /// default is CHOLMOD's own. (Larger supernodes, {16, 48, 128}, were faster while the numeric
  /// factorization was CHOLMOD's, whose OpenMP regions cost a system call per supernode and per
  /// update, see internal/supernodal_cholesky.h; with the package's own, CHOLMOD's default is the
  /// fastest measured: LSCM on face.obj 31 ms against 36, ABF++ on stanford-bunny.obj 0.72 s
  /// against 0.83, results.md.)
  std::array<std::size_t, 3> amalgamation_columns = {4, 16, 48};

  std::string_view name() const { return "CHOLMOD supernodal LLT"; }

  using Complex_matrix = Complex_sparse_matrix;
  using Complex_dense_matrix = Mesh_parameterization::Complex_dense_matrix;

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

  bool solve(const Dense_matrix& B, Dense_matrix& X) { return solve_with(solver, B, X); }

  /// solves with the matrix last factored, its factor rounded to single precision (once per
  /// factorization, at the first such solve): the triangular solves read half the memory, which
  /// bounds their time, and round to about 7 digits instead of 16 (the error of the solution
  /// grows with the condition number of the matrix from there). For preconditioners (the
  /// conjugate gradient of `minimize_distortion()` on later Newton matrices: 481 solves in
  /// the L2 stretch minimization of the benchmark's 74K-face disk, results.md). Solves in
  /// double precision where the single-precision BLAS routines are not found.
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

  using Solver = internal::Cholmod_supernodal<Sparse_matrix>;
  std::shared_ptr<Solver> solver; // created by factor(): Eigen's solvers are not copyable
  using Hermitian_solver = internal::Cholmod_supernodal<Complex_matrix>;
  std::shared_ptr<Hermitian_solver> hermitian; // created by factor_hermitian()

private:
  std::size_t workers() const { return concurrent_subtrees ? internal::concurrent_threads() : 1; }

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

} // namespace Mesh_parameterization
} // namespace CGAL

#endif
