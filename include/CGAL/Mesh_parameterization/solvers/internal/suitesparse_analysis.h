// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_SOLVERS_INTERNAL_SUITESPARSE_ANALYSIS_H
#define CGAL_MESH_PARAMETERIZATION_SOLVERS_INTERNAL_SUITESPARSE_ANALYSIS_H

// CHOLMOD's symbolic analysis of a symmetric pattern without a factor: the fill-reducing ordering
// and the work of the factorization it gives, by which the default solver chooses.

#include <cholmod.h>

#include <Eigen/CholmodSupport>
#include <Eigen/Core>

#include <algorithm>
#include <vector>

namespace CGAL {
namespace Mesh_parameterization {
namespace internal {

// SuiteSparse's AMD ordering of the symmetric matrix of lower triangle `a`, in the convention of
// Simplicial_ldlt (row ordering.indices()[k] of `a` comes k-th), and the size of the simplicial
// factor in that ordering: its entries below the diagonal and the multiply-adds of its
// factorization (CHOLMOD's flop count, the sum of the squared column counts, diagonal
// included). CHOLMOD's symbolic analysis gives both without allocating the factor's values.
// Given this ordering, CHOLMOD's supernodal factorization is faster than given Eigen's AMD for
// about the same fill (results.md). An empty ordering if it failed.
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

} // namespace internal
} // namespace Mesh_parameterization
} // namespace CGAL

#endif // CGAL_MESH_PARAMETERIZATION_SOLVERS_INTERNAL_SUITESPARSE_ANALYSIS_H
