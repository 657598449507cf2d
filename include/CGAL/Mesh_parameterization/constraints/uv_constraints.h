// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_CONSTRAINTS_UV_CONSTRAINTS_H
#define CGAL_MESH_PARAMETERIZATION_CONSTRAINTS_UV_CONSTRAINTS_H

/// \file uv_constraints.h
/// Positional constraints of a uv map (course §6.2): a vertex, or a point inside a face, sent to
/// a given uv position, exactly (hard) or in the least-squares sense (soft, Lévy 2001). They are
/// the items of the named parameter `constraints` of `lscm()`, `discrete_conformal_map()` and
/// `minimize_distortion()`, and `IO::write_uv_svg()` marks them.

#include <CGAL/Mesh_parameterization/concepts.h>

#include <boost/graph/graph_traits.hpp>
#include <boost/property_map/property_map.hpp>

#include <CGAL/number_utils.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Mesh_parameterization {

/// \ingroup PkgMeshParameterizationConstraints
/// A positional constraint of a uv map of a mesh of type `TriangleMesh`: the point of the
/// surface at `vertex`, or, when `vertex` is null, the point of `face` of barycentric
/// coordinates `barycentric` (with respect to the corners `source(halfedge(face))`,
/// `target(halfedge(face))`, `target(next(halfedge(face)))`, in this order), must land at
/// `target` in uv.
///
/// A hard constraint is met exactly (to rounding): a hard vertex constraint is a pin, a hard
/// point in a face is enforced by a Lagrange multiplier (Desbrun, Meyer & Alliez 2002). A soft
/// constraint adds \f$w\,|\sum_i b_i\,uv_i - \mathrm{target}|^2\f$ to the energy of the method
/// (Lévy 2001), \f$w\f$ = `weight`: the larger the weight, the closer the point lands to its
/// target. The energies of `lscm()` and `discrete_conformal_map()` are in units of uv area and
/// the term in squared uv lengths, so the weight has no unit; so does it in `minimize_distortion()`,
/// whose energies \f$\sum_T |T| f_T\f$ are in units of 3D area with their minimum at the scale
/// of the surface, where uv lengths are 3D lengths. Build constraints with
/// `at_vertex()` and `in_face()`, and make them soft with `soft()`:
/// \code
/// std::vector<MP::Uv_constraint<Mesh>> c = {MP::Uv_constraint<Mesh>::at_vertex(v, {0, 0}),
///                                          MP::Uv_constraint<Mesh>::in_face(f, {0.2, 0.3, 0.5}, {1, 0}).soft(10)};
/// MP::lscm(mesh, uv, MP::parameters::constraints(c));
/// \endcode
template <typename TriangleMesh>
struct Uv_constraint
{
  /// the vertex type of `TriangleMesh`
  using vertex_descriptor = typename boost::graph_traits<TriangleMesh>::vertex_descriptor;
  /// the face type of `TriangleMesh`
  using face_descriptor = typename boost::graph_traits<TriangleMesh>::face_descriptor;

  /// the constrained vertex, or `boost::graph_traits<TriangleMesh>::null_vertex()` for a point
  /// inside `face`
  vertex_descriptor vertex = boost::graph_traits<TriangleMesh>::null_vertex();
  /// the face of the constrained point when `vertex` is null
  face_descriptor face = boost::graph_traits<TriangleMesh>::null_face();
  /// the barycentric coordinates of the point in `face`: non-negative, summing to 1
  std::array<double, 3> barycentric{1., 0., 0.};
  /// where the point must land in uv
  std::array<double, 2> target{0., 0.};
  /// `true`: met exactly; `false`: a weighted least-squares term
  bool hard = true;
  /// the weight of a soft constraint, positive and finite (not read for a hard one)
  double weight = 1.;

  /// `true` if the constraint is on a vertex
  bool on_vertex() const { return vertex != boost::graph_traits<TriangleMesh>::null_vertex(); }

  /// a hard constraint sending vertex `v` to `uv`
  static Uv_constraint at_vertex(vertex_descriptor v, std::array<double, 2> uv)
  {
    Uv_constraint c;
    c.vertex = v;
    c.target = uv;
    return c;
  }
  /// a hard constraint sending the point of `f` of barycentric coordinates `b` to `uv`
  static Uv_constraint in_face(face_descriptor f, std::array<double, 3> b, std::array<double, 2> uv)
  {
    Uv_constraint c;
    c.face = f;
    c.barycentric = b;
    c.target = uv;
    return c;
  }
  /// this constraint made soft with weight `w`
  Uv_constraint soft(double w) const
  {
    Uv_constraint c = *this;
    c.hard = false;
    c.weight = w;
    return c;
  }
};

/// \ingroup PkgMeshParameterizationConstraints
/// Where the point of constraint `c` lands in the uv map `uv`: \f$\sum_i b_i\,uv_i\f$.
/// \pre `c` is valid for `tm` (as `lscm()` checks).
template <typename TriangleMesh, typename UvMap>
  requires Vertex_uv_read_map<UvMap, TriangleMesh>
std::array<double, 2> constraint_landing(const TriangleMesh& tm, const UvMap& uv, const Uv_constraint<TriangleMesh>& c)
{
  if(c.on_vertex()) {
    const auto p = get(uv, c.vertex);
    return {CGAL::to_double(p.x()), CGAL::to_double(p.y())};
  }
  const auto h = halfedge(c.face, tm);
  const typename boost::graph_traits<TriangleMesh>::vertex_descriptor corner[3] = {
    source(h, tm), target(h, tm), target(next(h, tm), tm)};
  std::array<double, 2> q{0., 0.};
  for(int k = 0; k < 3; ++k) {
    const auto p = get(uv, corner[k]);
    q[0] += c.barycentric[std::size_t(k)] * CGAL::to_double(p.x());
    q[1] += c.barycentric[std::size_t(k)] * CGAL::to_double(p.y());
  }
  return q;
}

/// \ingroup PkgMeshParameterizationConstraints
/// The residual of each constraint of `constraints` in the uv map `uv`: the uv distance from
/// where its point lands (`constraint_landing()`) to its target, in the order of the range.
/// \tparam ConstraintRange a range of `Uv_constraint<TriangleMesh>`
/// \pre every constraint is valid for `tm` (as `lscm()` checks).
template <typename TriangleMesh, typename UvMap, typename ConstraintRange>
  requires Vertex_uv_read_map<UvMap, TriangleMesh>
std::vector<double> constraint_residuals(const TriangleMesh& tm, const UvMap& uv, const ConstraintRange& constraints)
{
  std::vector<double> out;
  for(const Uv_constraint<TriangleMesh>& c : constraints) {
    const auto q = constraint_landing(tm, uv, c);
    out.push_back(std::hypot(q[0] - c.target[0], q[1] - c.target[1]));
  }
  return out;
}

} // namespace Mesh_parameterization
} // namespace CGAL

#endif // CGAL_MESH_PARAMETERIZATION_CONSTRAINTS_UV_CONSTRAINTS_H
