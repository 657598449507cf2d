// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_SOLVERS_INTERNAL_SUPERNODAL_LDU_H
#define CGAL_MESH_PARAMETERIZATION_SOLVERS_INTERNAL_SUPERNODAL_LDU_H

// The supernodal LU factorization without pivoting of Supernodal_unpivoted_ldu, on CHOLMOD's
// symbolic analysis of the pattern of A + A^T, with the dense kernels of dense_kernels.h.

#include <CGAL/Mesh_parameterization/solvers/internal/dense_kernels.h>
#include <CGAL/Mesh_parameterization/solvers/internal/suitesparse_analysis.h>
#include <CGAL/Mesh_parameterization/solvers/internal/supernodal_updates.h>

#include <cholmod.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Mesh_parameterization {
namespace internal {

// The supernodal LDU factor of Supernodal_unpivoted_ldu, in CHOLMOD's supernodal layout: `lower` holds L below the diagonal blocks and,
// in each diagonal block, L (strictly lower) and U (upper); `upper` holds U^T below them
template <typename Matrix, typename Dense_matrix>
struct Supernodal_ldu_factor
{
  cholmod_common c;
  cholmod_factor* L = nullptr;
  double* lower = nullptr;
  double* upper = nullptr;
  std::size_t size = 0;
  std::vector<int> perm, inverse;

  Supernodal_ldu_factor()
  {
    cholmod_start(&c);
    c.print = 0;
  }
  Supernodal_ldu_factor(const Supernodal_ldu_factor&) = delete;
  Supernodal_ldu_factor& operator=(const Supernodal_ldu_factor&) = delete;
  ~Supernodal_ldu_factor()
  {
    if(lower) cholmod_free(size, sizeof(double), lower, &c);
    if(upper) cholmod_free(size, sizeof(double), upper, &c);
    if(L) cholmod_free_factor(&L, &c);
    cholmod_finish(&c);
  }

  bool factor(const Matrix& A, double pivot_tolerance)
  {
    const int n = int(A.rows());
    const Matrix At = A.transpose(); // the rows of A, as columns
    const int *a_outer = A.outerIndexPtr(), *a_inner = A.innerIndexPtr();
    const int *t_outer = At.outerIndexPtr(), *t_inner = At.innerIndexPtr();
    const double *a_values = A.valuePtr(), *t_values = At.valuePtr();
    // the lower triangle of the pattern of A + A^T, for the analysis
    std::vector<int> outer(static_cast<std::size_t>(n) + 1, 0), inner, mark(static_cast<std::size_t>(n), -1);
    inner.reserve(std::size_t(A.nonZeros()));
    auto add = [&](int i, int j) {
      if(i >= j && mark[std::size_t(i)] != j) mark[std::size_t(i)] = j, inner.push_back(i);
    };
    for(int j = 0; j < n; ++j) {
      for(int p = a_outer[j]; p < a_outer[j + 1]; ++p) add(a_inner[p], j);
      for(int p = t_outer[j]; p < t_outer[j + 1]; ++p) add(t_inner[p], j);
      outer[std::size_t(j) + 1] = int(inner.size());
    }
    cholmod_sparse G = lower_pattern_view(outer, inner);
    c.nmethods = 1;
    c.method[0].ordering = CHOLMOD_AMD;
    c.supernodal = CHOLMOD_SUPERNODAL;
    c.postorder = 1;
    L = cholmod_analyze(&G, &c);
    if(!L || !L->is_super) return false;
    const int* P = static_cast<const int*>(L->Perm);
    perm.assign(P, P + n);
    inverse.resize(std::size_t(n));
    for(int k = 0; k < n; ++k) inverse[std::size_t(perm[std::size_t(k)])] = k;
    size = L->xsize;
    lower = static_cast<double*>(cholmod_malloc(size, sizeof(double), &c));
    upper = static_cast<double*>(cholmod_malloc(size, sizeof(double), &c));
    if(!lower || !upper) return false;
    // the largest entry of each row of A, for the pivot test
    std::vector<double> row_max(static_cast<std::size_t>(n), 0.);
    for(int i = 0; i < n; ++i)
      for(int p = t_outer[i]; p < t_outer[i + 1]; ++p) row_max[std::size_t(i)] = std::max(row_max[std::size_t(i)], std::abs(t_values[p]));

    const auto& blas = Dense_cholesky_kernels<double>::instance();
    const int nsuper = int(L->nsuper);
    const int* super = static_cast<const int*>(L->super);
    const int* row_start = static_cast<const int*>(L->pi);
    const int* value_start = static_cast<const int*>(L->px);
    const int* rows = static_cast<const int*>(L->s);
    // as in supernodal_cholesky(): the place of each row in the current supernode,
    // and the earlier supernodes to subtract
    std::vector<int> place(static_cast<std::size_t>(n), -1);
    Supernodal_updates updates(*L);
    std::vector<double> lower_update(std::max<std::size_t>(L->maxcsize, 1)), upper_update(lower_update.size());
    std::vector<int> update_place;
    const double one = 1, zero = 0, minus_one = -1;
    for(int s = 0; s < nsuper; ++s) {
      const int k1 = super[s], k2 = super[s + 1], columns = k2 - k1;
      const int first_row = row_start[s], row_count = row_start[s + 1] - first_row;
      double* Lb = lower + value_start[s]; // row_count x columns, column-major
      double* Ub = upper + value_start[s]; // its rows below the diagonal block: U^T
      std::fill(Lb, Lb + std::ptrdiff_t(row_count) * columns, 0.);
      std::fill(Ub, Ub + std::ptrdiff_t(row_count) * columns, 0.);
      for(int k = 0; k < row_count; ++k) place[std::size_t(rows[first_row + k])] = k;
      // C = P A P^T: column j of C from column perm[j] of A (its rows from k1 on, the whole
      // diagonal block included), row j of C from row perm[j] of A (its columns below)
      for(int j = k1; j < k2; ++j) {
        const int original = perm[std::size_t(j)];
        const std::ptrdiff_t column = std::ptrdiff_t(j - k1) * row_count;
        for(int p = a_outer[original]; p < a_outer[original + 1]; ++p) {
          const int i = inverse[std::size_t(a_inner[p])];
          if(i >= k1) Lb[place[std::size_t(i)] + column] += a_values[p];
        }
        for(int p = t_outer[original]; p < t_outer[original + 1]; ++p) {
          const int i = inverse[std::size_t(t_inner[p])];
          if(i >= k2) Ub[place[std::size_t(i)] + column] += t_values[p];
        }
      }
      updates.for_each(s, [&](int d, int top, int m1, int m2) {
        const int d_columns = super[d + 1] - super[d];
        const int d_first = row_start[d], d_row_count = row_start[d + 1] - d_first, m3 = m2 - m1;
        const double* Ld = lower + value_start[d] + (top - d_first);
        const double* Ud = upper + value_start[d] + (top - d_first);
        if(std::size_t(m1) * std::size_t(m2) > lower_update.size()) {
          lower_update.resize(std::size_t(m1) * std::size_t(m2));
          upper_update.resize(lower_update.size());
        }
        // L(rows from top, d) U(d, s's columns): m2 x m1, the diagonal block whole
        blas.gemm("N", "T", &m2, &m1, &d_columns, &one, Ld, &d_row_count, Ud, &d_row_count, &zero,
                  lower_update.data(), &m2, 1, 1);
        // (L(s's columns, d) U(d, rows below))^T: m3 x m1
        if(m3 > 0)
          blas.gemm("N", "T", &m3, &m1, &d_columns, &one, Ud + m1, &d_row_count, Ld, &d_row_count, &zero,
                    upper_update.data(), &m3, 1, 1);
        update_place.resize(std::size_t(m2));
        for(int i = 0; i < m2; ++i) update_place[std::size_t(i)] = place[std::size_t(rows[top + i])];
        for(int j = 0; j < m1; ++j) {
          const std::ptrdiff_t column = std::ptrdiff_t(rows[top + j] - k1) * row_count;
          const double* u = lower_update.data() + std::ptrdiff_t(j) * m2;
          for(int i = 0; i < m2; ++i) Lb[column + update_place[std::size_t(i)]] -= u[i];
          const double* w = upper_update.data() + std::ptrdiff_t(j) * m3;
          for(int i = 0; i < m3; ++i) Ub[column + update_place[std::size_t(m1 + i)]] -= w[i];
        }
      });
      // the diagonal block: LU without pivoting, by panels of 32 columns (unblocked inside a
      // panel, then a triangular solve and a GEMM for the rest of the block)
      constexpr int panel = 32;
      for(int kb = 0; kb < columns; kb += panel) {
        const int width = std::min(panel, columns - kb);
        for(int k = kb; k < kb + width; ++k) {
          double* ck = Lb + std::ptrdiff_t(k) * row_count;
          const double pivot = ck[k];
          if(!(std::abs(pivot) > pivot_tolerance * row_max[std::size_t(perm[std::size_t(k1 + k)])]) ||
             !std::isfinite(pivot))
            return false;
          for(int i = k + 1; i < columns; ++i) ck[i] /= pivot;
          for(int j = k + 1; j < kb + width; ++j) {
            double* cj = Lb + std::ptrdiff_t(j) * row_count;
            const double ukj = cj[k];
            for(int i = k + 1; i < columns; ++i) cj[i] -= ck[i] * ukj;
          }
        }
        const int rest = columns - kb - width;
        if(rest > 0) {
          double* diagonal = Lb + kb + std::ptrdiff_t(kb) * row_count;
          double* right = Lb + kb + std::ptrdiff_t(kb + width) * row_count;
          blas.trsm("L", "L", "N", "U", &width, &rest, &one, diagonal, &row_count, right, &row_count, 1, 1, 1, 1);
          blas.gemm("N", "N", &rest, &rest, &width, &minus_one, diagonal + width, &row_count, right, &row_count, &one,
                    right + width, &row_count, 1, 1);
        }
      }
      const int below_count = row_count - columns;
      if(below_count > 0) {
        // L21 = A21 U11^-1 and U12^T = A12^T L11^-T
        blas.trsm("R", "U", "N", "N", &below_count, &columns, &one, Lb, &row_count, Lb + columns, &row_count, 1, 1, 1, 1);
        blas.trsm("R", "L", "T", "U", &below_count, &columns, &one, Lb, &row_count, Ub + columns, &row_count, 1, 1, 1, 1);
      }
      updates.factored(s);
    }
    return true;
  }

  void solve(const Dense_matrix& B, Dense_matrix& X) const
  {
    const int n = int(L->n), nsuper = int(L->nsuper);
    const int* super = static_cast<const int*>(L->super);
    const int* row_start = static_cast<const int*>(L->pi);
    const int* value_start = static_cast<const int*>(L->px);
    const int* rows = static_cast<const int*>(L->s);
    X.resize(B.rows(), B.cols());
    std::vector<double> y(static_cast<std::size_t>(n)), work(std::max<std::size_t>(L->maxesize, 1));
    for(Eigen::Index c = 0; c < B.cols(); ++c) {
      for(int k = 0; k < n; ++k) y[std::size_t(k)] = B(perm[std::size_t(k)], c);
      for(int s = 0; s < nsuper; ++s) { // L z = P b, L unit lower
        const int k1 = super[s], columns = super[s + 1] - k1;
        const int first_row = row_start[s], row_count = row_start[s + 1] - first_row, below = row_count - columns;
        const double* Lb = lower + value_start[s];
        double* z = y.data() + k1;
        for(int j = 0; j < columns; ++j)
          for(int i = j + 1; i < columns; ++i) z[i] -= Lb[i + std::ptrdiff_t(j) * row_count] * z[j];
        for(int i = 0; i < below; ++i) {
          double t = 0;
          for(int j = 0; j < columns; ++j) t += Lb[columns + i + std::ptrdiff_t(j) * row_count] * z[j];
          y[std::size_t(rows[first_row + columns + i])] -= t;
        }
      }
      for(int s = nsuper - 1; s >= 0; --s) { // U w = z
        const int k1 = super[s], columns = super[s + 1] - k1;
        const int first_row = row_start[s], row_count = row_start[s + 1] - first_row, below = row_count - columns;
        const double* Lb = lower + value_start[s];
        const double* Ub = upper + value_start[s];
        double* w = y.data() + k1;
        for(int i = 0; i < below; ++i) work[std::size_t(i)] = y[std::size_t(rows[first_row + columns + i])];
        for(int j = 0; j < columns; ++j) {
          double t = 0;
          for(int i = 0; i < below; ++i) t += Ub[columns + i + std::ptrdiff_t(j) * row_count] * work[std::size_t(i)];
          w[j] -= t;
        }
        for(int j = columns - 1; j >= 0; --j) {
          w[j] /= Lb[j + std::ptrdiff_t(j) * row_count];
          for(int i = 0; i < j; ++i) w[i] -= Lb[i + std::ptrdiff_t(j) * row_count] * w[j];
        }
      }
      for(int k = 0; k < n; ++k) X(perm[std::size_t(k)], c) = y[std::size_t(k)];
    }
  }
};

} // namespace internal
} // namespace Mesh_parameterization
} // namespace CGAL

#endif // CGAL_MESH_PARAMETERIZATION_SOLVERS_INTERNAL_SUPERNODAL_LDU_H
