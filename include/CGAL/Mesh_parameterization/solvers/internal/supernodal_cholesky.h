// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_SOLVERS_INTERNAL_SUPERNODAL_CHOLESKY_H
#define CGAL_MESH_PARAMETERIZATION_SOLVERS_INTERNAL_SUPERNODAL_CHOLESKY_H

// The numeric supernodal Cholesky factorization of a matrix already permuted, into the symbolic
// supernodal factor of CHOLMOD's analysis, without OpenMP. CHOLMOD's own (cholmod_super_numeric()
// in Debian's SuiteSparse 5.12, built with OpenMP) opens OpenMP parallel regions for each
// supernode and for each update between two supernodes. Each is a libgomp team even when it runs
// on one thread (an `if` clause or max-active-levels 0 only makes the team one thread), and
// libgomp ends each team with a futex wake system call: about 27K of them per factorization of a
// 69K-row matrix with 2x2 blocks (`strace -c`), 1 to 1.3 us each on the test machine. Measured
// against it (the same symbolic factor, runs alternated in one process, results.md): LSCM on
// camelhead.off 25.0 ms against 31.4, on beetle.off 41.4 against 53.2; ABF++ on
// stanford-bunny.obj 0.70-0.96 s against 0.82-1.10; MIPS on face.obj, mostly refactorizations,
// 575 ms against 687; the same factors to the last digits printed. The algorithm is the same
// left-looking one: for each supernode in order, assemble its columns of A, subtract the update
// of each earlier supernode that has rows in its columns (one SYRK/HERK and one GEMM into a
// dense buffer, then a scatter), factor its diagonal block (POTRF) and solve its rows below
// (TRSM). The factor is left in CHOLMOD's layout, so that CHOLMOD's solves use it.
//
// The BLAS and LAPACK routines are looked up at run time in what the process has loaded
// (CHOLMOD links both, see loaded_function()), so nothing more needs to be linked; where one is
// missing, the caller uses cholmod_super_numeric().

#include <CGAL/Mesh_parameterization/internal/parallel_chunks.h>
#include <CGAL/Mesh_parameterization/solvers/internal/solver_threads.h>
#include <CGAL/Mesh_parameterization/solvers/internal/supernodal_schedule.h>

#include <cholmod.h>

#include <Eigen/Core>

#include <algorithm>
#include <complex>
#include <type_traits>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Mesh_parameterization {
namespace internal {

// the dense kernels, Fortran calling convention (a hidden length after the other arguments for
// each character argument, as gfortran passes them)
template <typename Scalar>
struct Dense_cholesky_kernels
{
  using Real = typename Eigen::NumTraits<Scalar>::Real;
  using Length = std::size_t;
  // SYRK (real) or HERK (complex): C = alpha A A^H + beta C, lower triangle; alpha, beta real
  using Rank_update = void (*)(const char*, const char*, const int*, const int*, const Real*, const Scalar*,
                               const int*, const Real*, Scalar*, const int*, Length, Length);
  using Gemm = void (*)(const char*, const char*, const int*, const int*, const int*, const Scalar*, const Scalar*,
                        const int*, const Scalar*, const int*, const Scalar*, Scalar*, const int*, Length, Length);
  using Trsm = void (*)(const char*, const char*, const char*, const char*, const int*, const int*, const Scalar*,
                        const Scalar*, const int*, Scalar*, const int*, Length, Length, Length, Length);
  using Potrf = void (*)(const char*, const int*, Scalar*, const int*, int*, Length);
  Rank_update rank_update = nullptr;
  Gemm gemm = nullptr;
  Trsm trsm = nullptr;
  Potrf potrf = nullptr;

  bool found() const { return rank_update && gemm && trsm && potrf; }

  static const Dense_cholesky_kernels& instance()
  {
    static const Dense_cholesky_kernels k = [] {
      Dense_cholesky_kernels r;
      constexpr bool complex = Eigen::NumTraits<Scalar>::IsComplex;
      r.rank_update = loaded_function<Rank_update>(complex ? "zherk_" : "dsyrk_");
      r.gemm = loaded_function<Gemm>(complex ? "zgemm_" : "dgemm_");
      r.trsm = loaded_function<Trsm>(complex ? "ztrsm_" : "dtrsm_");
      r.potrf = loaded_function<Potrf>(complex ? "zpotrf_" : "dpotrf_");
      return r;
    }();
    return k;
  }
};

// Whether supernodal_cholesky() can run for this scalar type (its kernels were found).
template <typename Scalar>
bool has_supernodal_cholesky()
{
  return Dense_cholesky_kernels<Scalar>::instance().found();
}

// The bookkeeping of a left-looking supernodal factorization in the layout of CHOLMOD's symbolic
// factor L: supernode by supernode in order, the earlier supernodes whose rows reach its columns
// (a list per supernode) and how far down its rows each has been used.
struct Supernodal_updates
{
  explicit Supernodal_updates(const cholmod_factor& L)
    : super(static_cast<const int*>(L.super)), row_start(static_cast<const int*>(L.pi)),
      rows(static_cast<const int*>(L.s)), supernode_of(supernode_of_columns(L)), head(L.nsuper, -1),
      next(L.nsuper, -1), used_rows(L.nsuper, 0)
  {
  }

  // f(d, top, m1, m2) for each earlier supernode d with rows in the columns of s: its rows from
  // rows[top] on, m1 of them in the columns of s and m2 to its last; then d waits for the next
  // supernode its rows reach
  template <typename F>
  void for_each(int s, F f)
  {
    const int k2 = super[s + 1];
    for(int d = head[std::size_t(s)]; d != -1;) {
      const int next_d = next[std::size_t(d)];
      const int d_first = row_start[d], d_end = row_start[d + 1];
      const int top = d_first + used_rows[std::size_t(d)]; // d's first row in s's columns
      int below = top;                                        // its first row after them
      while(below < d_end && rows[below] < k2) ++below;
      f(d, top, below - top, d_end - top);
      used_rows[std::size_t(d)] = below - d_first;
      if(below < d_end) wait(d, below);
      d = next_d;
    }
  }

  // s, factored, waits for the first supernode its rows below its own columns reach
  void factored(int s)
  {
    const int columns = super[s + 1] - super[s];
    if(row_start[s + 1] - row_start[s] == columns) return;
    used_rows[std::size_t(s)] = columns;
    wait(s, row_start[s] + columns);
  }

private:
  void wait(int d, int row)
  {
    const int later = supernode_of[std::size_t(rows[row])];
    next[std::size_t(d)] = head[std::size_t(later)];
    head[std::size_t(later)] = d;
  }
  const int *super, *row_start, *rows;
  std::vector<int> supernode_of, head, next, used_rows;
};

// Factors the symmetric (Hermitian) matrix of lower triangle S (CHOLMOD_INT indices, packed,
// stype < 0, already permuted by L->Perm: the matrix cholmod_super_numeric() takes) into the
// supernodal factor L of CHOLMOD's analysis, L L^H. False if S is not positive definite, with
// L->minor the first column that failed (as CHOLMOD; with a concurrent schedule, the first
// among those its workers reached); true and L->minor = n on success. With a concurrent
// `schedule` (supernodal_schedule.h, made for L), its workers factor their subtrees concurrently
// (run_concurrently(): TBB's threads), each with its own update lists, and sum their updates to
// the top supernodes; then one thread factors the top: BLAS and LAPACK are called from several
// threads at once, which they allow.
// Precondition: has_supernodal_cholesky<Scalar>(), L supernodal with CHOLMOD_INT indices, and S
// of the pattern L was analyzed for.
template <typename Scalar>
bool supernodal_cholesky(const cholmod_sparse& S, cholmod_factor* L, cholmod_common& common,
                         const Supernodal_schedule* schedule = nullptr)
{
  constexpr bool complex = Eigen::NumTraits<Scalar>::IsComplex;
  using Real = typename Eigen::NumTraits<Scalar>::Real;
  using Dense = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
  const Dense_cholesky_kernels<Scalar>& blas = Dense_cholesky_kernels<Scalar>::instance();
  const int n = int(L->n);
  if(L->xtype == CHOLMOD_PATTERN &&
     !cholmod_change_factor(complex ? CHOLMOD_COMPLEX : CHOLMOD_REAL, 1, 1, 1, 1, L, &common))
    return false;
  L->is_ll = 1;
  const int nsuper = int(L->nsuper);
  const int* super = static_cast<const int*>(L->super);
  const int* row_start = static_cast<const int*>(L->pi);   // of each supernode, in L->s
  const int* value_start = static_cast<const int*>(L->px); // of each supernode, in L->x
  const int* rows = static_cast<const int*>(L->s);
  Scalar* x = static_cast<Scalar*>(L->x);
  const int* a_outer = static_cast<const int*>(S.p);
  const int* a_inner = static_cast<const int*>(S.i);
  const Scalar* a_values = static_cast<const Scalar*>(S.x);
  const Scalar one(1), zero(0);
  const Real real_one(1), real_zero(0);

  // what a worker writes: the place of each row in the supernode being factored, the update to
  // subtract and the places of its rows
  struct Workspace
  {
    std::vector<int> place;
    std::vector<Scalar> update;
    std::vector<int> update_place;
  };
  auto workspace = [&] {
    Workspace w;
    w.place.assign(L->n, -1);
    w.update.resize(std::max<std::size_t>(L->maxcsize, 1));
    return w;
  };
  // the columns of A in supernode s's block (row_count x columns, column-major), and the place of
  // each of its rows in w
  auto assemble = [&](int s, Workspace& w) {
    const int k1 = super[s], k2 = super[s + 1], columns = k2 - k1;
    const int first_row = row_start[s], row_count = row_start[s + 1] - first_row;
    Scalar* block = x + value_start[s];
    for(int k = 0; k < row_count; ++k) w.place[std::size_t(rows[first_row + k])] = k;
    std::fill(block, block + std::ptrdiff_t(row_count) * columns, zero);
    for(int j = k1; j < k2; ++j)
      for(int p = a_outer[j]; p < a_outer[j + 1]; ++p) {
        const int i = a_inner[p];
        if(i >= j) block[w.place[std::size_t(i)] + std::ptrdiff_t(j - k1) * row_count] += a_values[p];
      }
  };
  // subtracts from `target` (laid out as s's block, w.place set for s's rows) the updates to s
  // of the supernodes listed in `list`
  auto subtract_updates = [&](int s, Supernodal_updates& list, Scalar* target, Workspace& w) {
    const int k1 = super[s], row_count = row_start[s + 1] - row_start[s];
    list.for_each(s, [&](int d, int top, int m1, int m2) {
      const int d_columns = super[d + 1] - super[d];
      const int d_first = row_start[d], d_row_count = row_start[d + 1] - d_first;
      const Scalar* d_top = x + value_start[d] + (top - d_first);
      if(std::size_t(m1) * std::size_t(m2) > w.update.size()) w.update.resize(std::size_t(m1) * std::size_t(m2));
      // update = (d's rows from top) (d's rows in s's columns)^H, m2 x m1. The small real ones
      // by Eigen: OpenBLAS's calls take a lock, which two workers calling it for small products
      // contend for (16 x 16 x 16 products: 283 ms on two threads against 156 on one); the
      // complex ones by the BLAS (Eigen's took LSCM's factorization on camelhead.off from 14 to
      // 32 ms; complex factors are not shared among workers, see Cholmod_supernodal)
      if(!complex && std::size_t(m1) * std::size_t(m2) * std::size_t(d_columns) <= 4096) {
        const Eigen::Map<const Dense, 0, Eigen::OuterStride<>> D(d_top, m2, d_columns, Eigen::OuterStride<>(d_row_count));
        Eigen::Map<Dense>(w.update.data(), m2, m1).noalias() = D.lazyProduct(D.topRows(m1).adjoint());
      } else {
        blas.rank_update("L", "N", &m1, &d_columns, &real_one, d_top, &d_row_count, &real_zero, w.update.data(), &m2, 1,
                         1);
        const int m3 = m2 - m1;
        if(m3 > 0)
          blas.gemm("N", "C", &m3, &m1, &d_columns, &one, d_top + m1, &d_row_count, d_top, &d_row_count, &zero,
                    w.update.data() + m1, &m2, 1, 1);
      }
      w.update_place.resize(std::size_t(m2));
      for(int i = 0; i < m2; ++i) w.update_place[std::size_t(i)] = w.place[std::size_t(rows[top + i])];
      for(int j = 0; j < m1; ++j) {
        Scalar* column = target + std::ptrdiff_t(rows[top + j] - k1) * row_count;
        const Scalar* u = w.update.data() + std::ptrdiff_t(j) * m2;
        for(int i = j; i < m2; ++i) column[w.update_place[std::size_t(i)]] -= u[i];
      }
    });
  };
  // factors s's updated block and lists s in `mine` for its own updates; returns the column that
  // failed, or -1
  auto finish = [&](int s, Supernodal_updates& mine) -> int {
    const int k1 = super[s], columns = super[s + 1] - k1;
    const int row_count = row_start[s + 1] - row_start[s], below_count = row_count - columns;
    Scalar* block = x + value_start[s];
    if(!complex && columns <= 16) { // by Eigen too, for the same reason
      Eigen::Map<Dense, 0, Eigen::OuterStride<>> B(block, row_count, columns, Eigen::OuterStride<>(row_count));
      for(int j = 0; j < columns; ++j) { // the unblocked Cholesky, column by column
        const Real d = Eigen::numext::real(B(j, j)) - B.row(j).head(j).squaredNorm();
        if(!(d > 0)) return k1 + j;
        const Real l = std::sqrt(d);
        B(j, j) = Scalar(l);
        const int tail = row_count - j - 1;
        if(tail > 0) {
          if(j > 0) B.col(j).tail(tail).noalias() -= B.bottomLeftCorner(tail, j) * B.row(j).head(j).adjoint();
          B.col(j).tail(tail) /= l;
        }
      }
    } else {
      int info = 0;
      blas.potrf("L", &columns, block, &row_count, &info, 1);
      if(info != 0) return k1 + info - 1;
      if(below_count > 0)
        blas.trsm("R", "L", "C", "N", &below_count, &columns, &one, block, &row_count, block + columns, &row_count, 1,
                  1, 1, 1);
    }
    mine.factored(s);
    return -1;
  };
  auto factor_supernode = [&](int s, Supernodal_updates& updates, Workspace& w) {
    assemble(s, w);
    subtract_updates(s, updates, x + value_start[s], w);
    return finish(s, updates);
  };

  int failed = -1;
  if(schedule == nullptr || !schedule->concurrent()) {
    Supernodal_updates updates(*L);
    Workspace w = workspace();
    for(int s = 0; s < nsuper && failed < 0; ++s) failed = factor_supernode(s, updates, w);
  } else {
    // Each worker factors its subtrees, then sums the updates of its supernodes to the top ones
    // into buffers laid out as their blocks; the top supernodes subtract those, then the updates
    // between them (in `top_updates`), one thread.
    const std::size_t count = schedule->workers.size();
    std::vector<std::size_t> top_offset(schedule->top.size() + 1, 0);
    for(std::size_t t = 0; t < schedule->top.size(); ++t) {
      const int s = schedule->top[t];
      top_offset[t + 1] = top_offset[t] + std::size_t(row_start[s + 1] - row_start[s]) * std::size_t(super[s + 1] - super[s]);
    }
    std::vector<std::vector<Scalar>> top_sums(count);
    std::vector<int> worker_failed(count, -1);
    run_concurrently(count, [&](std::size_t k) {
      Supernodal_updates updates(*L);
      Workspace w = workspace();
      for(int s : schedule->workers[k])
        if((worker_failed[k] = factor_supernode(s, updates, w)) >= 0) return;
      top_sums[k].assign(top_offset.back(), zero);
      for(std::size_t t = 0; t < schedule->top.size(); ++t) {
        const int s = schedule->top[t];
        for(int r = row_start[s]; r < row_start[s + 1]; ++r) w.place[std::size_t(rows[r])] = r - row_start[s];
        subtract_updates(s, updates, top_sums[k].data() + top_offset[t], w);
      }
    });
    for(int f : worker_failed)
      if(f >= 0 && (failed < 0 || f < failed)) failed = f;
    Supernodal_updates top_updates(*L);
    Workspace w = workspace();
    for(std::size_t t = 0; t < schedule->top.size() && failed < 0; ++t) {
      const int s = schedule->top[t];
      assemble(s, w);
      Scalar* block = x + value_start[s];
      const std::size_t size = top_offset[t + 1] - top_offset[t];
      for(const std::vector<Scalar>& sums : top_sums) // the workers' sums are subtracted already
        for(std::size_t i = 0; i < size; ++i) block[i] += sums[top_offset[t] + i];
      subtract_updates(s, top_updates, block, w);
      failed = finish(s, top_updates);
    }
  }
  if(failed >= 0) {
    L->minor = std::size_t(failed);
    common.status = CHOLMOD_NOT_POSDEF;
    return false;
  }
  L->minor = std::size_t(n);
  return true;
}

// The triangular solves with a real supernodal factor, in double precision or with the factor
// rounded to single precision (float): half the memory that each solve reads, which bounds its
// time (the factor of a 74K-unknown Newton matrix is 46 MB in double precision). Single precision
// is for preconditioning (the conjugate gradient of minimize_distortion() on a later matrix),
// where a solve to 7 digits is as good as one to 16. The BLAS level-2 kernels of the large
// supernodes:
template <typename Real>
struct Supernodal_solve_kernels
{
  using Length = std::size_t;
  using Trsv = void (*)(const char*, const char*, const char*, const int*, const Real*, const int*, Real*,
                        const int*, Length, Length, Length);
  using Gemv = void (*)(const char*, const int*, const int*, const Real*, const Real*, const int*, const Real*,
                        const int*, const Real*, Real*, const int*, Length);
  Trsv trsv = nullptr;
  Gemv gemv = nullptr;

  bool found() const { return trsv && gemv; }

  static const Supernodal_solve_kernels& instance()
  {
    static const Supernodal_solve_kernels k = [] {
      Supernodal_solve_kernels r;
      constexpr bool single = std::is_same_v<Real, float>;
      r.trsv = loaded_function<Trsv>(single ? "strsv_" : "dtrsv_");
      r.gemv = loaded_function<Gemv>(single ? "sgemv_" : "dgemv_");
      return r;
    }();
    return k;
  }
};

// The work arrays of supernodal_solve(): per worker, a column of updates and the updates of its
// subtrees to the rows of the top (zero between solves).
template <typename Real>
struct Supernodal_solve_workspace
{
  std::vector<std::vector<Real>> work, top_updates;
};

// L L^T y = b, in place in y (b in the order of the factor, i.e. already permuted by L.Perm),
// with `values` the factor's values (L.x in its layout, or rounded to float). With a concurrent
// `schedule` (made for L), the forward solve of the workers' subtrees and the backward one run
// concurrently (run_concurrently()), the top's on one thread in between: a worker's rows below
// its supernodes are its own or the top's, whose updates it keeps apart.
// Precondition: Supernodal_solve_kernels<Real>::instance().found(), L real and supernodal.
template <typename Real>
void supernodal_solve(const cholmod_factor& L, const Real* values, Real* y, Supernodal_solve_workspace<Real>& workspace,
                      const Supernodal_schedule* schedule = nullptr)
{
  using Vector = Eigen::Matrix<Real, Eigen::Dynamic, 1>;
  using Block = Eigen::Map<const Eigen::Matrix<Real, Eigen::Dynamic, Eigen::Dynamic>, 0, Eigen::OuterStride<>>;
  const Supernodal_solve_kernels<Real>& blas = Supernodal_solve_kernels<Real>::instance();
  const int* super = static_cast<const int*>(L.super);
  const int* row_start = static_cast<const int*>(L.pi);
  const int* value_start = static_cast<const int*>(L.px);
  const int* rows = static_cast<const int*>(L.s);
  const bool concurrent = schedule != nullptr && schedule->concurrent();
  const std::size_t count = concurrent ? schedule->workers.size() : 1;
  workspace.work.resize(count);
  for(std::vector<Real>& w : workspace.work) w.resize(std::max<std::size_t>(L.maxesize, 1));
  if(concurrent) {
    workspace.top_updates.resize(count);
    for(std::vector<Real>& t : workspace.top_updates) t.resize(L.n, Real(0));
  }
  const Real one = 1, zero = 0, minus_one = -1;
  const int stride = 1;
  // Eigen's kernels on the small supernodes (most of them), which take no lock, the BLAS on the
  // others: OpenBLAS locks its buffers at each call, which concurrent workers contend for
  constexpr int small = 64;
  // L z = y on supernode s; `top_updates` null or where its updates to the top rows go
  auto forward = [&](int s, std::vector<Real>& work, Real* top_updates) {
    const int k1 = super[s], columns = super[s + 1] - k1;
    const int first_row = row_start[s], row_count = row_start[s + 1] - first_row, below = row_count - columns;
    const Real* block = values + value_start[s];
    if(columns <= small) {
      const Block D(block, row_count, columns, Eigen::OuterStride<>(row_count));
      Eigen::Map<Vector> z(y + k1, columns);
      D.topRows(columns).template triangularView<Eigen::Lower>().solveInPlace(z);
      Eigen::Map<Vector>(work.data(), below).noalias() = D.bottomRows(below) * z;
    } else {
      blas.trsv("L", "N", "N", &columns, block, &row_count, y + k1, &stride, 1, 1, 1);
      if(below > 0)
        blas.gemv("N", &below, &columns, &one, block + columns, &row_count, y + k1, &stride, &zero, work.data(),
                  &stride, 1);
    }
    const int* below_rows = rows + first_row + columns;
    if(top_updates == nullptr)
      for(int i = 0; i < below; ++i) y[below_rows[i]] -= work[std::size_t(i)];
    else
      for(int i = 0; i < below; ++i) {
        const int r = below_rows[i];
        if(schedule->is_top_row[std::size_t(r)]) top_updates[r] += work[std::size_t(i)];
        else y[r] -= work[std::size_t(i)];
      }
  };
  // L^T w = z on supernode s
  auto backward = [&](int s, std::vector<Real>& work) {
    const int k1 = super[s], columns = super[s + 1] - k1;
    const int first_row = row_start[s], row_count = row_start[s + 1] - first_row, below = row_count - columns;
    const Real* block = values + value_start[s];
    for(int i = 0; i < below; ++i) work[std::size_t(i)] = y[rows[first_row + columns + i]];
    if(columns <= small) {
      const Block D(block, row_count, columns, Eigen::OuterStride<>(row_count));
      Eigen::Map<Vector> z(y + k1, columns);
      z.noalias() -= D.bottomRows(below).transpose() * Eigen::Map<const Vector>(work.data(), below);
      D.topRows(columns).template triangularView<Eigen::Lower>().transpose().solveInPlace(z);
    } else {
      if(below > 0)
        blas.gemv("T", &below, &columns, &minus_one, block + columns, &row_count, work.data(), &stride, &one, y + k1,
                  &stride, 1);
      blas.trsv("L", "T", "N", &columns, block, &row_count, y + k1, &stride, 1, 1, 1);
    }
  };
  if(!concurrent) {
    const int nsuper = int(L.nsuper);
    for(int s = 0; s < nsuper; ++s) forward(s, workspace.work[0], nullptr);
    for(int s = nsuper - 1; s >= 0; --s) backward(s, workspace.work[0]);
    return;
  }
  run_concurrently(count, [&](std::size_t k) {
    for(int s : schedule->workers[k]) forward(s, workspace.work[k], workspace.top_updates[k].data());
  });
  for(std::vector<Real>& t : workspace.top_updates)
    for(int r : schedule->top_rows) {
      y[r] -= t[std::size_t(r)];
      t[std::size_t(r)] = 0;
    }
  for(int s : schedule->top) forward(s, workspace.work[0], nullptr);
  for(auto s = schedule->top.rbegin(); s != schedule->top.rend(); ++s) backward(*s, workspace.work[0]);
  run_concurrently(count, [&](std::size_t k) {
    const std::vector<int>& mine = schedule->workers[k];
    for(auto s = mine.rbegin(); s != mine.rend(); ++s) backward(*s, workspace.work[k]);
  });
}

} // namespace internal
} // namespace Mesh_parameterization
} // namespace CGAL

#endif
