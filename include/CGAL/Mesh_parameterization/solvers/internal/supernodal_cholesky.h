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

#include <CGAL/Mesh_parameterization/solvers/internal/suitesparse_tuning.h>

#include <cholmod.h>

#include <Eigen/Core>

#include <algorithm>
#include <complex>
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
      rows(static_cast<const int*>(L.s)), supernode_of(L.n), head(L.nsuper, -1), next(L.nsuper, -1),
      used_rows(L.nsuper, 0)
  {
    for(int s = 0; s < int(L.nsuper); ++s)
      std::fill(supernode_of.begin() + super[s], supernode_of.begin() + super[s + 1], s);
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
// L->minor the first column that failed (as CHOLMOD); true and L->minor = n on success.
// Precondition: has_supernodal_cholesky<Scalar>(), L supernodal with CHOLMOD_INT indices, and S
// of the pattern L was analyzed for.
template <typename Scalar>
bool supernodal_cholesky(const cholmod_sparse& S, cholmod_factor* L, cholmod_common& common)
{
  constexpr bool complex = Eigen::NumTraits<Scalar>::IsComplex;
  using Real = typename Eigen::NumTraits<Scalar>::Real;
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

  // the place of each row in the supernode being factored, and the updates to subtract
  std::vector<int> place(L->n, -1);
  Supernodal_updates updates(*L);
  std::vector<Scalar> update(std::max<std::size_t>(L->maxcsize, 1));
  std::vector<int> update_place;
  const Scalar one(1), zero(0);
  const Real real_one(1), real_zero(0);

  for(int s = 0; s < nsuper; ++s) {
    const int k1 = super[s], k2 = super[s + 1], columns = k2 - k1;
    const int first_row = row_start[s], row_count = row_start[s + 1] - first_row;
    Scalar* block = x + value_start[s]; // row_count x columns, column-major
    for(int k = 0; k < row_count; ++k) place[std::size_t(rows[first_row + k])] = k;
    std::fill(block, block + std::ptrdiff_t(row_count) * columns, zero);
    for(int j = k1; j < k2; ++j)
      for(int p = a_outer[j]; p < a_outer[j + 1]; ++p) {
        const int i = a_inner[p];
        if(i >= j) block[place[std::size_t(i)] + std::ptrdiff_t(j - k1) * row_count] += a_values[p];
      }

    updates.for_each(s, [&](int d, int top, int m1, int m2) {
      const int d_columns = super[d + 1] - super[d];
      const int d_first = row_start[d], d_row_count = row_start[d + 1] - d_first;
      const Scalar* d_top = x + value_start[d] + (top - d_first);
      if(std::size_t(m1) * std::size_t(m2) > update.size()) update.resize(std::size_t(m1) * std::size_t(m2));
      // update = (d's rows from top) (d's rows in s's columns)^H, m2 x m1
      blas.rank_update("L", "N", &m1, &d_columns, &real_one, d_top, &d_row_count, &real_zero, update.data(), &m2, 1, 1);
      const int m3 = m2 - m1;
      if(m3 > 0)
        blas.gemm("N", "C", &m3, &m1, &d_columns, &one, d_top + m1, &d_row_count, d_top, &d_row_count, &zero,
                  update.data() + m1, &m2, 1, 1);
      update_place.resize(std::size_t(m2));
      for(int i = 0; i < m2; ++i) update_place[std::size_t(i)] = place[std::size_t(rows[top + i])];
      for(int j = 0; j < m1; ++j) {
        Scalar* column = block + std::ptrdiff_t(rows[top + j] - k1) * row_count;
        const Scalar* u = update.data() + std::ptrdiff_t(j) * m2;
        for(int i = j; i < m2; ++i) column[update_place[std::size_t(i)]] -= u[i];
      }
    });

    int info = 0;
    blas.potrf("L", &columns, block, &row_count, &info, 1);
    if(info != 0) {
      L->minor = std::size_t(k1 + info - 1);
      common.status = CHOLMOD_NOT_POSDEF;
      return false;
    }
    const int below_count = row_count - columns;
    if(below_count > 0)
      blas.trsm("R", "L", "C", "N", &below_count, &columns, &one, block, &row_count, block + columns, &row_count, 1, 1,
                1, 1);
    updates.factored(s);
  }
  L->minor = std::size_t(n);
  return true;
}

// Solves with a real supernodal factor rounded to single precision: half the memory that each
// triangular solve reads, which bounds its time (the factor of a 74K-unknown Newton matrix is 46
// MB in double precision). For preconditioning (the conjugate gradient of minimize_distortion()
// on a later matrix), where a solve to 7 digits is as good as one to 16.
struct Single_precision_solve_kernels
{
  using Length = std::size_t;
  using Trsv = void (*)(const char*, const char*, const char*, const int*, const float*, const int*, float*,
                        const int*, Length, Length, Length);
  using Gemv = void (*)(const char*, const int*, const int*, const float*, const float*, const int*, const float*,
                        const int*, const float*, float*, const int*, Length);
  Trsv trsv = nullptr;
  Gemv gemv = nullptr;

  bool found() const { return trsv && gemv; }

  static const Single_precision_solve_kernels& instance()
  {
    static const Single_precision_solve_kernels k = [] {
      Single_precision_solve_kernels r;
      r.trsv = loaded_function<Trsv>("strsv_");
      r.gemv = loaded_function<Gemv>("sgemv_");
      return r;
    }();
    return k;
  }
};

// L L^T y = b in single precision, in place in y (b in the order of the factor, i.e. already
// permuted by L.Perm), with `values` the factor's values rounded to float (L.x in its layout).
// Precondition: Single_precision_solve_kernels::instance().found(), L real and supernodal.
inline void single_precision_supernodal_solve(const cholmod_factor& L, const float* values, float* y,
                                              std::vector<float>& work)
{
  const Single_precision_solve_kernels& blas = Single_precision_solve_kernels::instance();
  const int nsuper = int(L.nsuper);
  const int* super = static_cast<const int*>(L.super);
  const int* row_start = static_cast<const int*>(L.pi);
  const int* value_start = static_cast<const int*>(L.px);
  const int* rows = static_cast<const int*>(L.s);
  work.resize(std::max<std::size_t>(L.maxesize, 1));
  const float one = 1, zero = 0, minus_one = -1;
  const int stride = 1;
  for(int s = 0; s < nsuper; ++s) { // L z = y
    const int k1 = super[s], columns = super[s + 1] - k1;
    const int first_row = row_start[s], row_count = row_start[s + 1] - first_row, below = row_count - columns;
    const float* block = values + value_start[s];
    blas.trsv("L", "N", "N", &columns, block, &row_count, y + k1, &stride, 1, 1, 1);
    if(below == 0) continue;
    blas.gemv("N", &below, &columns, &one, block + columns, &row_count, y + k1, &stride, &zero, work.data(), &stride, 1);
    for(int i = 0; i < below; ++i) y[rows[first_row + columns + i]] -= work[std::size_t(i)];
  }
  for(int s = nsuper - 1; s >= 0; --s) { // L^T w = z
    const int k1 = super[s], columns = super[s + 1] - k1;
    const int first_row = row_start[s], row_count = row_start[s + 1] - first_row, below = row_count - columns;
    const float* block = values + value_start[s];
    if(below > 0) {
      for(int i = 0; i < below; ++i) work[std::size_t(i)] = y[rows[first_row + columns + i]];
      blas.gemv("T", &below, &columns, &minus_one, block + columns, &row_count, work.data(), &stride, &one, y + k1,
                &stride, 1);
    }
    blas.trsv("L", "T", "N", &columns, block, &row_count, y + k1, &stride, 1, 1, 1);
  }
}

} // namespace internal
} // namespace Mesh_parameterization
} // namespace CGAL

#endif
