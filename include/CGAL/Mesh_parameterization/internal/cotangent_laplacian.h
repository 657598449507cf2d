// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_INTERNAL_COTANGENT_LAPLACIAN_H
#define CGAL_MESH_PARAMETERIZATION_INTERNAL_COTANGENT_LAPLACIAN_H

// The cotangent Laplacian of a mesh as scalar edge weights and angle sums, of the mollified edge
// lengths (mollified_lengths.h), and its blocks as compressed-column matrices over a numbering
// of some of the vertices (the interior ones, all but one, or all): boundary_first_flattening()
// solves Dirichlet problems on the interior block and Neumann problems on the grounded full
// matrix, laplace_beltrami_eigenfunctions() takes the full matrix.

#include <CGAL/Mesh_parameterization/internal/mollified_lengths.h>
#include <CGAL/Mesh_parameterization/internal/named_parameters_helpers.h>
#include <CGAL/Mesh_parameterization/solvers/eigen_solvers.h>

#include <CGAL/boost/graph/iterator.h>

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>
#include <vector>

namespace CGAL {
namespace Mesh_parameterization {
namespace internal {

// The weights w_ij = (cot a + cot b) / 2 of the edges (one or two faces) and the sum of the
// corner angles at each vertex, of the edge lengths lengthened by `length_offset`.
template <typename TM>
struct Cotangent_weights
{
  decltype(halfedge_map<double>(std::declval<const TM&>(), 0.)) weight; // of a halfedge: its edge's
  decltype(vertex_map<double>(std::declval<const TM&>(), 0.)) angle_sum;
};

// False when a cotangent is not finite (a face of zero area without mollification).
template <typename TM, typename VPM>
bool cotangent_weights(const TM& tm, const VPM& vpm, double length_offset, Cotangent_weights<TM>& w)
{
  w.weight = halfedge_map<double>(tm, 0.);
  w.angle_sum = vertex_map<double>(tm, 0.);
  for(auto f : faces(tm)) {
    const auto h0 = halfedge(f, tm);
    const std::array<typename boost::graph_traits<TM>::halfedge_descriptor, 3> hs = {h0, next(h0, tm), prev(h0, tm)};
    std::array<Eigen::Vector3d, 3> p;
    for(std::size_t k = 0; k < 3; ++k) {
      const auto a = to_array(get(vpm, source(hs[k], tm)));
      p[k] = Eigen::Vector3d(a[0], a[1], a[2]);
    }
    for(std::size_t k = 0; k < 3; ++k) {
      // the edge hs[k] from p[k] to p[k+1], the corner opposite it at p[k+2]
      const Eigen::Vector3d &a = p[(k + 2) % 3], &b = p[k], &c = p[(k + 1) % 3];
      const double half_cot = 0.5 * cot_at(a, b, c, length_offset);
      if(!std::isfinite(half_cot)) return false;
      const auto h = hs[k];
      put(w.weight, h, get(w.weight, h) + half_cot);
      put(w.weight, opposite(h, tm), get(w.weight, opposite(h, tm)) + half_cot);
      const auto apex = source(hs[(k + 2) % 3], tm);
      put(w.angle_sum, apex, get(w.angle_sum, apex) + angle_at(a, b, c, length_offset));
    }
  }
  return true;
}

// The cotangent Laplacian (positive semidefinite: L_ii = sum_j w_ij, L_ij = -w_ij) restricted to
// the vertices of non-negative `number`, n of them, full columns (both triangles). The diagonal
// keeps the weights towards the vertices left out, so that the interior block of a disk is
// definite. `negative`, if given, counts the negative weights between numbered vertices and
// their neighbours.
template <typename TM, typename Numbering>
Sparse_matrix laplacian_block(const TM& tm, const std::vector<typename boost::graph_traits<TM>::vertex_descriptor>& numbered,
                              const Numbering& number, const Cotangent_weights<TM>& w,
                              std::size_t* negative = nullptr)
{
  const int n = int(numbered.size());
  Sparse_matrix A(n, n);
  int* outer = A.outerIndexPtr();
  outer[0] = 0;
  for(int c = 0; c < n; ++c) {
    int count = 1;
    for(auto h : CGAL::halfedges_around_target(halfedge(numbered[std::size_t(c)], tm), tm))
      count += get(number, source(h, tm)) >= 0;
    outer[c + 1] = outer[c] + count;
  }
  A.resizeNonZeros(outer[n]);
  int* inner = A.innerIndexPtr();
  double* values = A.valuePtr();
  std::vector<std::pair<int, double>> rows;
  for(int c = 0; c < n; ++c) {
    rows.clear();
    double diagonal = 0;
    for(auto h : CGAL::halfedges_around_target(halfedge(numbered[std::size_t(c)], tm), tm)) {
      const double wij = get(w.weight, h);
      diagonal += wij;
      if(negative && wij < 0) ++*negative;
      if(const int r = get(number, source(h, tm)); r >= 0) rows.emplace_back(r, -wij);
    }
    rows.emplace_back(c, diagonal);
    std::sort(rows.begin(), rows.end());
    int k = outer[c];
    for(const auto& [r, x] : rows) {
      inner[k] = r;
      values[k++] = x;
    }
  }
  return A;
}

} // namespace internal
} // namespace Mesh_parameterization
} // namespace CGAL

#endif // CGAL_MESH_PARAMETERIZATION_INTERNAL_COTANGENT_LAPLACIAN_H
