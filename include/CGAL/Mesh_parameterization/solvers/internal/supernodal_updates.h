// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_SOLVERS_INTERNAL_SUPERNODAL_UPDATES_H
#define CGAL_MESH_PARAMETERIZATION_SOLVERS_INTERNAL_SUPERNODAL_UPDATES_H

// Which earlier supernodes update a supernode, in a left-looking supernodal factorization
// (supernodal_cholesky.h, supernodal_ldu.h).

#include <CGAL/Mesh_parameterization/solvers/internal/supernodal_schedule.h>

#include <cholmod.h>

#include <vector>

namespace CGAL {
namespace Mesh_parameterization {
namespace internal {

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

} // namespace internal
} // namespace Mesh_parameterization
} // namespace CGAL

#endif // CGAL_MESH_PARAMETERIZATION_SOLVERS_INTERNAL_SUPERNODAL_UPDATES_H
