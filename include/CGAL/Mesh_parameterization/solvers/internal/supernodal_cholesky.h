// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_SOLVERS_INTERNAL_SUPERNODAL_CHOLESKY_H
#define CGAL_MESH_PARAMETERIZATION_SOLVERS_INTERNAL_SUPERNODAL_CHOLESKY_H

// The numeric supernodal Cholesky factorization of a matrix already permuted, into the symbolic
// supernodal factor of CHOLMOD's analysis, without OpenMP. CHOLMOD's own (cholmod_super_numeric(),
// in Debian's SuiteSparse built with OpenMP) opens an OpenMP parallel region for each supernode
// and for each update between two supernodes; each is a libgomp team even on one thread, ended by
// a futex system call, and on the many small supernodes of mesh matrices those calls cost more
// than the arithmetic (benchmark/Mesh_parameterization/results.md, kernel_rule_benchmark). The
// algorithm is the same left-looking one: for each supernode in order, assemble its columns of A,
// subtract the update of each earlier supernode that has rows in its columns (one SYRK/HERK and one
// GEMM into a dense buffer, then a scatter), factor its diagonal block (POTRF) and solve its rows
// below (TRSM). The factor is left in CHOLMOD's layout, so that CHOLMOD's solves can use it.

#include <CGAL/Mesh_parameterization/internal/parallel_chunks.h>
#include <CGAL/Mesh_parameterization/solvers/internal/dense_kernels.h>
#include <CGAL/Mesh_parameterization/solvers/internal/supernodal_schedule.h>
#include <CGAL/Mesh_parameterization/solvers/internal/supernodal_updates.h>

#include <cholmod.h>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Mesh_parameterization {
namespace internal {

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
      // contend for, two threads then being slower than one; the complex ones by the BLAS, whose
      // complex kernels are much faster than Eigen's (complex factors are not shared among
      // workers, see Cholmod_supernodal)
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

} // namespace internal
} // namespace Mesh_parameterization
} // namespace CGAL

#endif // CGAL_MESH_PARAMETERIZATION_SOLVERS_INTERNAL_SUPERNODAL_CHOLESKY_H
