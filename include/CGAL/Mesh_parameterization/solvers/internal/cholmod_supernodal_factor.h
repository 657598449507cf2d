// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_SOLVERS_INTERNAL_CHOLMOD_SUPERNODAL_FACTOR_H
#define CGAL_MESH_PARAMETERIZATION_SOLVERS_INTERNAL_CHOLMOD_SUPERNODAL_FACTOR_H

// The supernodal factor behind Cholmod_supernodal_llt: Eigen's CHOLMOD wrapper, with the
// analysis given an ordering, the matrix permuted once per pattern, and the package's numeric
// factorization and solves (supernodal_cholesky.h, supernodal_solve.h) where they can run.

#include <CGAL/Mesh_parameterization/internal/parallel_chunks.h>
#include <CGAL/Mesh_parameterization/solvers/internal/dense_kernels.h>
#include <CGAL/Mesh_parameterization/solvers/internal/supernodal_cholesky.h>
#include <CGAL/Mesh_parameterization/solvers/internal/supernodal_schedule.h>
#include <CGAL/Mesh_parameterization/solvers/internal/supernodal_solve.h>

#include <Eigen/CholmodSupport>

#include <algorithm>
#include <cstddef>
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
  // On large factors the first touch of their pages costs about as much as the numeric
  // factorization itself, so minimize_distortion() has it done while the start is computed.
  // Nothing is done where factorize() would not do it.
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
  // BLAS has for them, contend for OpenBLAS's lock, and two threads were slower than one.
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
  // below this estimated work (supernodal_schedule.h) a factor is not shared among workers: a
  // factorization of the order of a millisecond, which starting the workers would not pay for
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

} // namespace internal
} // namespace Mesh_parameterization
} // namespace CGAL

#endif // CGAL_MESH_PARAMETERIZATION_SOLVERS_INTERNAL_CHOLMOD_SUPERNODAL_FACTOR_H
