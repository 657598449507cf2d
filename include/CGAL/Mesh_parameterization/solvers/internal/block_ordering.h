// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_SOLVERS_INTERNAL_BLOCK_ORDERING_H
#define CGAL_MESH_PARAMETERIZATION_SOLVERS_INTERNAL_BLOCK_ORDERING_H

// The fill-reducing ordering of a matrix whose unknowns come in blocks, computed on the graph of
// its blocks (the Newton matrices of minimize_distortion()).

#include <CGAL/Mesh_parameterization/solvers/internal/suitesparse_analysis.h>

#include <cholmod.h>

#include <cstddef>
#include <vector>

namespace CGAL {
namespace Mesh_parameterization {
namespace internal {

// The fill-reducing ordering of a symmetric matrix (lower triangle `a`) whose unknowns come in
// blocks of `block` consecutive ones sharing their pattern (the u and v of a vertex in the
// Newton matrices of minimize_distortion()): computed on the graph of the blocks, `block` times
// smaller in nodes and `block`^2 in entries, and expanded (the unknowns of a block stay
// together; row order[k] of `a` comes k-th). AMD, then METIS nested dissection when AMD's
// factor would take at least `nested_dissection_operations` multiply-adds and METIS's takes
// fewer. `operations` estimates the multiply-adds of the factorization in the ordering kept
// (CHOLMOD's count on the block graph, times block^3). METIS on the block graph is much faster
// than on the whole matrix; on large disks its ordering more than halves the work of each
// factorization, on smaller meshes it costs more than it saves (results.md). `order` is empty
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
} // namespace Mesh_parameterization
} // namespace CGAL

#endif // CGAL_MESH_PARAMETERIZATION_SOLVERS_INTERNAL_BLOCK_ORDERING_H
