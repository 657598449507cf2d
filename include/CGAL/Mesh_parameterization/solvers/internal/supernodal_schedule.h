// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_SOLVERS_INTERNAL_SUPERNODAL_SCHEDULE_H
#define CGAL_MESH_PARAMETERIZATION_SOLVERS_INTERNAL_SUPERNODAL_SCHEDULE_H

// The supernodes of a supernodal factor shared among concurrent workers. CHOLMOD postorders its
// supernodal elimination tree, so the subtree of supernode s is the supernodes first[s] .. s. A
// left-looking factorization of s needs only its descendants factored (the supernodes whose rows
// reach its columns are all below it in the tree), and so does the forward solve of its rows:
// whole subtrees given to different workers never wait for each other. The schedule gives each
// worker whole subtrees of about the same estimated work and keeps the supernodes above them,
// the top of the tree, for one thread afterwards. On the 2D meshes' matrices, ordered by nested
// dissection or AMD, the root separators are that top, a few large supernodes; the workers sum
// their updates to it, so that little of its work is left for the one thread.

#include <cholmod.h>

#include <algorithm>
#include <cstddef>
#include <limits>
#include <vector>

namespace CGAL {
namespace Mesh_parameterization {
namespace internal {

struct Supernodal_schedule
{
  std::vector<std::vector<int>> workers; // per worker, its supernodes in increasing order
  std::vector<int> top;                  // the other supernodes, in increasing order
  std::vector<int> top_rows;             // the columns of L in the top supernodes
  std::vector<char> is_top_row;          // per column of L

  bool concurrent() const { return workers.size() > 1; }
};

// the supernode of each column of the supernodal factor L
inline std::vector<int> supernode_of_columns(const cholmod_factor& L)
{
  const int* super = static_cast<const int*>(L.super);
  std::vector<int> supernode_of(L.n);
  for(std::size_t s = 0; s < L.nsuper; ++s)
    std::fill(supernode_of.begin() + super[s], supernode_of.begin() + super[s + 1], int(s));
  return supernode_of;
}

// The estimated work of supernode s: columns x rows^2, the order of its own factorization and of
// the updates it sends to its ancestors.
inline double supernode_work(const cholmod_factor& L, int s)
{
  const int* super = static_cast<const int*>(L.super);
  const int* row_start = static_cast<const int*>(L.pi);
  const double columns = super[s + 1] - super[s], rows = row_start[s + 1] - row_start[s];
  return columns * rows * rows + 1;
}

// A schedule for `worker_count` workers; empty (no worker: not concurrent) when there is one
// worker, when the estimated work of the whole factor is below `minimum_work`, or when no split
// brings the longest path (the busiest worker, then the top) under 80% of the whole work.
inline Supernodal_schedule make_supernodal_schedule(const cholmod_factor& L, std::size_t worker_count,
                                                    double minimum_work)
{
  Supernodal_schedule schedule;
  if(worker_count <= 1 || !L.is_super || L.itype != CHOLMOD_INT || L.nsuper < 2) return schedule;
  const std::size_t nsuper = L.nsuper;
  const int* super = static_cast<const int*>(L.super);
  const int* row_start = static_cast<const int*>(L.pi);
  const int* rows = static_cast<const int*>(L.s);
  const std::vector<int> supernode_of = supernode_of_columns(L);
  std::vector<int> first(nsuper);
  std::vector<double> work(nsuper), subtree(nsuper, 0.);
  std::vector<std::vector<int>> children(nsuper);
  std::vector<int> candidates; // roots of the subtrees still to give out
  for(std::size_t s = 0; s < nsuper; ++s) first[s] = int(s);
  double total = 0;
  for(std::size_t s = 0; s < nsuper; ++s) {
    work[s] = supernode_work(L, int(s));
    total += work[s];
    subtree[s] += work[s];
    const int columns = super[s + 1] - super[s];
    if(row_start[s + 1] - row_start[s] > columns) { // its parent holds its first row below its columns
      const std::size_t p = std::size_t(supernode_of[std::size_t(rows[row_start[s] + columns])]);
      subtree[p] += subtree[s];
      first[p] = std::min(first[p], first[s]);
      children[p].push_back(int(s));
    } else {
      candidates.push_back(int(s));
    }
  }
  if(total < minimum_work) return schedule;

  // Proportional mapping, greedily: give the candidate subtrees out, largest first, each to the
  // least loaded worker; while that leaves the busiest worker much above the others, move the
  // largest candidate's root to the top and its children in its place. The best split seen is kept.
  std::vector<int> top;
  double top_work = 0, best = std::numeric_limits<double>::infinity();
  std::vector<std::vector<int>> best_roots;
  std::vector<int> best_top;
  const auto larger = [&](int a, int b) { return subtree[std::size_t(a)] > subtree[std::size_t(b)]; };
  for(int round = 0; round < 256 && !candidates.empty(); ++round) {
    std::sort(candidates.begin(), candidates.end(), larger);
    std::vector<double> load(worker_count, 0.);
    std::vector<std::vector<int>> roots(worker_count);
    for(int c : candidates) {
      const std::size_t w = std::size_t(std::min_element(load.begin(), load.end()) - load.begin());
      load[w] += subtree[std::size_t(c)];
      roots[w].push_back(c);
    }
    const double longest = *std::max_element(load.begin(), load.end()) + top_work;
    if(longest < best) {
      best = longest;
      best_roots = roots;
      best_top = top;
    }
    const int largest = candidates.front();
    if(children[std::size_t(largest)].empty() || top_work > best) break;
    candidates.erase(candidates.begin());
    top.push_back(largest);
    top_work += work[std::size_t(largest)];
    for(int c : children[std::size_t(largest)]) candidates.push_back(c);
  }
  if(!(best < 0.8 * total)) return schedule;

  schedule.workers.resize(worker_count);
  for(std::size_t w = 0; w < worker_count; ++w) {
    for(int root : best_roots[w])
      for(int s = first[std::size_t(root)]; s <= root; ++s) schedule.workers[w].push_back(s);
    std::sort(schedule.workers[w].begin(), schedule.workers[w].end());
  }
  schedule.top = best_top;
  std::sort(schedule.top.begin(), schedule.top.end());
  schedule.is_top_row.assign(L.n, 0);
  for(int s : schedule.top)
    for(int j = super[s]; j < super[s + 1]; ++j) {
      schedule.top_rows.push_back(j);
      schedule.is_top_row[std::size_t(j)] = 1;
    }
  return schedule;
}

} // namespace internal
} // namespace Mesh_parameterization
} // namespace CGAL

#endif // CGAL_MESH_PARAMETERIZATION_SOLVERS_INTERNAL_SUPERNODAL_SCHEDULE_H
