// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_FREE_BORDER_LSCM_H
#define CGAL_MESH_PARAMETERIZATION_FREE_BORDER_LSCM_H

/// \file lscm.h
/// Least squares conformal maps (Lévy, Petitjean, Ray & Maillot 2002; course §4.3).

#include <CGAL/Mesh_parameterization/free_border/internal/conformal_system.h>
#include <CGAL/Mesh_parameterization/free_border/internal/flip_repair.h>

namespace CGAL {
namespace Mesh_parameterization {
namespace internal {

// Adds, per face, the LSCM energy of course eq. 4.10, |T| |grad v - rot90 grad u|^2, as
// 1/2 x^T (2 |T| G^T G) x, where G = [-R M_T, M_T] maps (u_0, u_1, u_2, v_0, v_1, v_2) to the
// residual and M_T is the gradient operator of course eq. 4.7 in the face's reference frame.
// `frame(h0, x1, x2, y2)` gives the reference triangle of the face of h0: source(h0) at (0, 0),
// source(next(h0)) at (x1, 0), source(prev(h0)) at (x2, y2), y2 > 0 (false: no such triangle).
// Its scale does not matter (|T| |grad|^2 is scale invariant): the 3D face for LSCM, the
// triangle of the solved angles for ABF++.
template <typename TM, typename VertexIndex, typename HalfedgeOffsets, typename FaceFrame>
bool add_lscm_energy(const TM& tm, const VertexIndex& index, const HalfedgeOffsets& offsets,
                     Block_system<TM>& S, const FaceFrame& frame)
{
  using halfedge_descriptor = typename boost::graph_traits<TM>::halfedge_descriptor;
  for(auto f : faces(tm)) {
    const halfedge_descriptor h0 = halfedge(f, tm), h1 = next(h0, tm), h2 = prev(h0, tm);
    const int c[3] = {get(index, source(h0, tm)), get(index, source(h1, tm)), get(index, source(h2, tm))};
    double x1, x2, y2;
    if(!frame(h0, x1, x2, y2)) return false;
    const double two_area = x1 * y2;
    // gradient operator: grad u = (gx . u, gy . u)
    const double gx[3] = {-y2 / two_area, y2 / two_area, 0.};
    const double gy[3] = {(x2 - x1) / two_area, -x2 / two_area, x1 / two_area};
    // residual rows over (u_k, v_k): r0 = gy.u + gx.v, r1 = -gx.u + gy.v
    double G[2][6];
    for(int k = 0; k < 3; ++k) {
      G[0][k] = gy[k];
      G[0][3 + k] = gx[k];
      G[1][k] = -gx[k];
      G[1][3 + k] = gy[k];
    }
    // edge[q][p]: the halfedge from corner q to corner p
    halfedge_descriptor edge[3][3];
    edge[0][1] = h0;
    edge[1][2] = h1;
    edge[2][0] = h2;
    edge[1][0] = opposite(h0, tm);
    edge[2][1] = opposite(h1, tm);
    edge[0][2] = opposite(h2, tm);
    const double w = two_area; // 2 |T|
    for(int q = 0; q < 3; ++q)
      for(int p = 0; p < 3; ++p) {
        const Edge_offsets e = p == q ? Edge_offsets{} : get(offsets, edge[q][p]);
        for(int a = 0; a < 2; ++a)
          for(int b = 0; b < 2; ++b) {
            const int i = p + 3 * a, j = q + 3 * b;
            const double x = w * (G[0][i] * G[0][j] + G[1][i] * G[1][j]);
            if(p == q) {
              if(a == b) S.add(S.diagonal[std::size_t(c[p])][std::size_t(a)], x); // (u_p, v_p) is zero
            } else if(a == b) {
              S.add(a == 0 ? e.uu : e.vv, x);
            } else {
              S.add(a == 1 ? e.vu : e.uv, x); // present on border edges only (see Edge_offsets)
            }
          }
      }
  }
  return true;
}

// The LSCM energy of the 3D faces, their edge lengths lengthened by `length_offset`
// (intrinsic mollification).
template <typename TM, typename VPM, typename VertexIndex, typename HalfedgeOffsets>
Result add_lscm_energy(const TM& tm, const VPM& vpm, const VertexIndex& index,
                       const HalfedgeOffsets& offsets, Block_system<TM>& S, double length_offset = 0)
{
  const bool ok = add_lscm_energy(tm, index, offsets, S, [&](auto h0, double& x1, double& x2, double& y2) {
    return local_frame(to_array(get(vpm, source(h0, tm))), to_array(get(vpm, source(next(h0, tm), tm))),
                       to_array(get(vpm, source(prev(h0, tm), tm))), length_offset, x1, x2, y2);
  });
  return ok ? Result() : Result(Status::Degenerate_face, "a face has zero area");
}

} // namespace internal

/// \ingroup PkgMeshParameterizationFreeBorder
/// Computes the least squares conformal map of `tm` (Lévy et al. 2002, course §4.3): the uv that
/// minimize \f$\sum_T |T|\, |\nabla v - \mathrm{rot}_{90}\nabla u|^2\f$ (course eq. 4.10) with at
/// least two pinned vertices. The energy is assembled per face, straight into the
/// \f$2n \times 2n\f$ symmetric positive semidefinite matrix over \f$(u, v)\f$; the pins make it
/// definite, and one Cholesky factorization solves it, of its \f$n \times n\f$ complex Hermitian
/// form when the solver is a model of `Hermitian_solver_traits` (the default is). The border is
/// free: its shape comes out of the minimization. The result is the same as
/// `discrete_conformal_map()`'s with a free border (course §4.3 shows that both minimize the
/// same energy, assembled differently).
///
/// The map is not guaranteed to be injective: the `Result` says how many faces fold and
/// overlap (`check_validity`). With `repair_flips(true)`, a map that is not valid (not locally
/// injective, or overlapping when the full check runs) is replaced by a relaxed one: from the flip-free start of `minimize_distortion()` (the
/// mean-value map of the disk on a circle, or Tutte's), the projected Newton method minimizes
/// the MIPS energy, the flip-free conformal energy, with the border barrier of
/// `minimize_distortion()`, so that the repaired map is bijective (`Result::repaired_faces`
/// counts the faces that were flipped or degenerate; `Status::Not_converged` when the relaxation
/// stops at its 200 iterations; a mesh that is not a disk cannot be repaired and keeps
/// `Status::Invalid_map`).
///
/// Positional constraints (named parameter `constraints`, course §6.2): a soft constraint adds
/// \f$w\,|\sum_i b_i\,uv_i - \mathrm{target}|^2\f$ to the energy (Lévy 2001), which stays
/// symmetric positive semidefinite and real-weighted on \f$z = u + iv\f$, so that the Hermitian
/// path solves it as it is. A hard constraint on a vertex is a pin; a hard point inside a face is
/// met by a Lagrange multiplier (Desbrun et al. 2002), through the Schur complement of the one
/// factorization: one solve of \f$k + 1\f$ right-hand sides for \f$k\f$ such points, then a
/// dense \f$k \times k\f$ system, so that hard points are cheap when they are few. The default
/// pins are taken only when no pin is given and the constraints do not fix the similarity: when
/// two constraints (or a pin and a constraint) are at distinct places with distinct targets, no
/// default pin is added, and the targets set the position, orientation and size of the map. A
/// single hard constraint (and no pin) sets the position only: the map is the one of the default
/// pins, translated so that the constraint holds (pinning the default pins beside it would hold
/// the map at three places and fold it). Soft
/// constraints alone then compete with the energy for the size: with small weights, the map
/// shrinks towards its targets' centre. A constraint set that the connectivity cannot meet
/// without folding gives `Status::Constraints_fold` (the message names the constraints nearest
/// the faces at fault); `constraint_residuals()` gives the distance of each constraint from its
/// target. Constraints and `repair_flips(true)` are refused together (the repair keeps none of
/// the map).
///
/// Faces of zero or nearly zero area are mollified (`mollification_factor`): each face's energy is
/// that of the triangle of its edge lengths lengthened by `Result::mollification_offset`, so
/// that it is finite and its uv triangle has a positive area in the minimum.
///
/// \tparam TriangleMesh a model of `Triangle_face_graph`
/// \tparam UvMap a model of `Uv_map`
/// \param tm a connected triangle mesh with at least one border loop (several loops are fine);
///   it is not modified
/// \param uv receives the uv of every vertex that has a face
/// \param np optional named parameters among those listed below
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{pins}
///     \cgalParamDescription{a range of (vertex, 2D point) pairs, at least two, not all at the
///       same point; an empty range means the default}
///     \cgalParamDefault{the two ends of a diameter of the longest border loop (a double sweep
///       in linear time), at (0, 0) and (d, 0), d their 3D distance}
///   \cgalParamNEnd
///   \cgalParamNBegin{constraints}
///     \cgalParamDescription{a range of `Uv_constraint<TriangleMesh>`: vertices and points inside
///       faces sent to given uv, hard or soft (see below)}
///     \cgalParamDefault{none}
///   \cgalParamNEnd
///   \cgalParamNBegin{solver} \cgalParamDefault{`Default_solver` (symmetric; also for the
///     repair's Newton steps)} \cgalParamNEnd
///   \cgalParamNBegin{check_validity} \cgalParamDefault{`Validity_check::full`} \cgalParamNEnd
///   \cgalParamNBegin{repair_flips} \cgalParamDescription{relax a map that is not valid into a
///     bijective one, as above} \cgalParamDefault{`false`} \cgalParamNEnd
///   \cgalParamNBegin{mollification_factor} \cgalParamDefault{1e-4 (see `check_input_mesh()`)} \cgalParamNEnd
///   \cgalParamNBegin{stretch_bound} \cgalParamDefault{100 (`Result::quality`)} \cgalParamNEnd
///   \cgalParamNBegin{vertex_point_map} \cgalParamDefault{`get(CGAL::vertex_point, tm)`} \cgalParamNEnd
/// \cgalNamedParamsEnd
/// \return a `Result`; on failure (the statuses of `check_input_mesh()` with
///   `Topology_requirement::Has_border`, `Status::Invalid_option` for bad pins or constraints,
///   `Status::Solver_failure`) `uv` is not written; `Status::Invalid_map` (or
///   `Status::Constraints_fold` under constraints) when it is written but not valid.
template <Triangle_face_graph TriangleMesh, typename UvMap,
          typename NamedParameters = CGAL::parameters::Default_named_parameters>
  requires Uv_map<UvMap, TriangleMesh>
Result lscm(const TriangleMesh& tm, UvMap uv, const NamedParameters& np = CGAL::parameters::default_values())
{
  if constexpr(internal::has_parameter<NamedParameters, internal_np::constraints_t>())
    if(bool(CGAL::parameters::choose_parameter(CGAL::parameters::get_parameter(np, internal_np::repair_flips), false)))
      return Result(Status::Invalid_option, "repair_flips would not keep the constraints: give one or the other");
  Result r = internal::free_border_solve(tm, uv, np, "least squares conformal map", true,
                                         [&](auto& S, const auto& index, const auto& offsets, const auto& vpm,
                                             double length_offset) {
                                           return internal::add_lscm_energy(tm, vpm, index, offsets, S, length_offset);
                                         });
  // with repair_flips, a folded map is relaxed towards the conformal shapes of the 3D faces
  const auto vpm = CGAL::parameters::choose_parameter(CGAL::parameters::get_parameter(np, CGAL::internal_np::vertex_point),
                                                      get_const_property_map(CGAL::vertex_point, tm));
  internal::repair_flips(tm, uv, np, [&](auto h0, double& x1, double& x2, double& y2) {
    return internal::local_frame(internal::to_array(get(vpm, source(h0, tm))), internal::to_array(get(vpm, target(h0, tm))),
                                 internal::to_array(get(vpm, target(next(h0, tm), tm))), r.mollification_offset, x1, x2, y2);
  }, r);
  return r;
}

} // namespace Mesh_parameterization
} // namespace CGAL

#endif
