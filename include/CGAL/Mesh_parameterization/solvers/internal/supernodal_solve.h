// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_SOLVERS_INTERNAL_SUPERNODAL_SOLVE_H
#define CGAL_MESH_PARAMETERIZATION_SOLVERS_INTERNAL_SUPERNODAL_SOLVE_H

// The triangular solves with a real supernodal factor in CHOLMOD's layout, in double precision or
// with the factor rounded to single precision (float), which halves the memory each solve reads
// and bounds its time. Single precision is for preconditioning (the conjugate gradient of
// minimize_distortion() on a later matrix), where a solve to 7 digits serves as well as one to 16.

#include <CGAL/Mesh_parameterization/internal/parallel_chunks.h>
#include <CGAL/Mesh_parameterization/solvers/internal/dense_kernels.h>
#include <CGAL/Mesh_parameterization/solvers/internal/supernodal_schedule.h>

#include <cholmod.h>

#include <Eigen/Core>

#include <algorithm>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Mesh_parameterization {
namespace internal {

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

#endif // CGAL_MESH_PARAMETERIZATION_SOLVERS_INTERNAL_SUPERNODAL_SOLVE_H
