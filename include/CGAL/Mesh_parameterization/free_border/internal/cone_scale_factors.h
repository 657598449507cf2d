// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_FREE_BORDER_INTERNAL_CONE_SCALE_FACTORS_H
#define CGAL_MESH_PARAMETERIZATION_FREE_BORDER_INTERNAL_CONE_SCALE_FACTORS_H

// What place_cones() and boundary_first_flattening_with_cones() share: the vertices of a mesh
// numbered with their angle defects, the cotangent Laplacian of all of them, and the log scale
// factors u of the conformal change of metric that gives the free vertices a target curvature
// while u = 0 at the fixed ones (the discrete Yamabe equation, linearized: (A u)_v = K~_v - K_v,
// Ben-Chen, Gotsman & Bunin 2008; Sawhney & Crane 2017).

#include <CGAL/Mesh_parameterization/concepts.h>
#include <CGAL/Mesh_parameterization/internal/cotangent_laplacian.h>
#include <CGAL/Mesh_parameterization/internal/mollified_lengths.h>
#include <CGAL/Mesh_parameterization/internal/named_parameters_helpers.h>
#include <CGAL/Mesh_parameterization/solvers/eigen_solvers.h>

#include <CGAL/boost/graph/helpers.h>

#include <Eigen/Core>

#include <cmath>
#include <numbers>
#include <vector>

namespace CGAL {
namespace Mesh_parameterization {
namespace internal {

template <typename TM>
struct Cone_mesh_data
{
  using vertex_descriptor = typename boost::graph_traits<TM>::vertex_descriptor;
  std::vector<vertex_descriptor> vertices;             // those with a face, numbered in this order
  decltype(vertex_map<int>(std::declval<const TM&>(), 0)) number; // -1 for a vertex with no face
  Cotangent_weights<TM> w;
  Sparse_matrix laplacian;      // of all numbered vertices
  std::vector<double> defect;   // 2 pi - angle sum (the Gaussian curvature of an interior vertex)
  std::vector<char> on_border;  // on a border of tm
  std::vector<double> area;     // a third of the 3D areas of the faces around the vertex
};

// False when a cotangent is not finite.
template <typename TM, typename VPM>
bool cone_mesh_data(const TM& tm, const VPM& vpm, double offset, Cone_mesh_data<TM>& d)
{
  d.number = vertex_map<int>(tm, -1);
  d.vertices.clear();
  for(auto v : vertices(tm)) {
    if(halfedge(v, tm) == boost::graph_traits<TM>::null_halfedge()) continue;
    put(d.number, v, int(d.vertices.size()));
    d.vertices.push_back(v);
  }
  if(!cotangent_weights(tm, vpm, offset, d.w)) return false;
  d.laplacian = laplacian_block(tm, d.vertices, d.number, d.w);
  const std::size_t n = d.vertices.size();
  d.defect.assign(n, 0.);
  d.on_border.assign(n, 0);
  d.area.assign(n, 0.);
  for(std::size_t i = 0; i < n; ++i) {
    d.defect[i] = 2 * std::numbers::pi - get(d.w.angle_sum, d.vertices[i]);
    d.on_border[i] = bool(CGAL::is_border(d.vertices[i], tm));
  }
  for(auto f : faces(tm)) {
    const auto h = halfedge(f, tm);
    const auto a = to_array(get(vpm, source(h, tm))), b = to_array(get(vpm, target(h, tm))),
               c = to_array(get(vpm, target(next(h, tm), tm)));
    const Eigen::Vector3d u(b[0] - a[0], b[1] - a[1], b[2] - a[2]), v(c[0] - a[0], c[1] - a[1], c[2] - a[2]);
    const double third = u.cross(v).norm() / 6;
    for(auto g : CGAL::halfedges_around_face(h, tm)) d.area[std::size_t(get(d.number, target(g, tm)))] += third;
  }
  return true;
}

// The solves (A u)_v = rhs_v at the free vertices, u_v = 0 at the fixed ones, for changing sets
// of fixed vertices: the Laplacian with the rows and columns of the fixed vertices replaced by
// those of the identity, their off-diagonal entries kept as explicit zeros so that every matrix
// has the pattern of the first and the solver refactors it with its first symbolic analysis.
template <typename Solver>
class Dirichlet_scale_factors
{
public:
  Dirichlet_scale_factors(const Sparse_matrix& laplacian, Solver& solver) : A0_(laplacian), A_(laplacian), solver_(solver) {}

  // u (n x 1) for the fixed flags and right-hand side (n x 1, its fixed entries are ignored).
  bool solve(const std::vector<char>& fixed, const Dense_matrix& rhs, Dense_matrix& u)
  {
    for(int c = 0; c < A_.outerSize(); ++c) {
      Sparse_matrix::InnerIterator it(A_, c), it0(A0_, c);
      for(; it; ++it, ++it0) {
        const int r = int(it.row());
        if(fixed[std::size_t(c)] || fixed[std::size_t(r)]) it.valueRef() = r == c ? 1. : 0.;
        else it.valueRef() = it0.value();
      }
    }
    bool ok;
    if constexpr(requires { solver_.refactor(A_); }) ok = factored_ ? solver_.refactor(A_) : solver_.factor(A_);
    else ok = solver_.factor(A_);
    if(!ok) return false;
    factored_ = true;
    Dense_matrix b = rhs;
    for(Eigen::Index i = 0; i < b.rows(); ++i)
      if(fixed[std::size_t(i)]) b(i, 0) = 0;
    return solver_.solve(b, u) && u.allFinite();
  }

  // (A u)_i, of the Laplacian itself
  double apply(const Dense_matrix& u, Eigen::Index i) const
  {
    double y = 0;
    for(Sparse_matrix::InnerIterator it(A0_, i); it; ++it) y += it.value() * u(it.row(), 0);
    return y;
  }

private:
  const Sparse_matrix& A0_;
  Sparse_matrix A_;
  Solver& solver_;
  bool factored_ = false;
};

} // namespace internal
} // namespace Mesh_parameterization
} // namespace CGAL

#endif // CGAL_MESH_PARAMETERIZATION_FREE_BORDER_INTERNAL_CONE_SCALE_FACTORS_H
