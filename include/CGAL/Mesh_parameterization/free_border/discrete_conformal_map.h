// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_FREE_BORDER_DISCRETE_CONFORMAL_MAP_H
#define CGAL_MESH_PARAMETERIZATION_FREE_BORDER_DISCRETE_CONFORMAL_MAP_H

/// \file discrete_conformal_map.h
/// Discrete conformal parameterization with a free border and the intrinsic family of
/// Desbrun, Meyer & Alliez 2002 (course §4.3).

#include <CGAL/Mesh_parameterization/fixed_border/weights/intrinsic_weights.h>
#include <CGAL/Mesh_parameterization/free_border/internal/conformal_system.h>

#include <CGAL/boost/graph/helpers.h>

namespace CGAL {
namespace Mesh_parameterization {
namespace internal {

// Adds scale times the rows of the discrete authalic (chi) system of Desbrun et al. at the
// interior vertices, for u and v alike: sum_j w_ij (x_i - x_j) with the weights of
// authalic_one_ring_weights() (those of Intrinsic_weights). The conformal rows of E_C are half
// the discrete harmonic weights, so the authalic rows get half as well: a given lambda mixes the
// two energies as Intrinsic_weights does for a fixed border. Border rows get no authalic part:
// their natural condition is the conformal one, which the isometric unrolling of a developable
// mesh satisfies, as it satisfies the interior rows of both energies (Wachspress weights
// reproduce linear functions).
template <typename TM, typename VPM, typename VertexIndex, typename HalfedgeOffsets>
Result add_authalic_rows(const TM& tm, const VPM& vpm, const VertexIndex& index,
                         const HalfedgeOffsets& offsets, double scale, Block_system<TM>& S,
                         double length_offset = 0)
{
  std::vector<double> w;
  for(const auto v : S.vertices) {
    if(CGAL::is_border(v, tm)) continue;
    authalic_one_ring_weights(v, tm, vpm, w, length_offset);
    const int i = get(index, v);
    std::size_t k = 0;
    for(auto h : CGAL::halfedges_around_target(halfedge(v, tm), tm)) {
      // h goes from the neighbour j to i: its offsets are the rows of i in the columns of j
      const double wk = 0.5 * scale * w[k++];
      if(!std::isfinite(wk)) return Result(Status::Degenerate_face, "a face is too close to degenerate");
      const Edge_offsets e = get(offsets, h);
      for(int c = 0; c < 2; ++c) S.add(S.diagonal[std::size_t(i)][std::size_t(c)], wk);
      S.add(e.uu, -wk);
      S.add(e.vv, -wk);
    }
  }
  return Result();
}

} // namespace internal

/// \ingroup PkgMeshParameterizationFreeBorder
/// Computes a discrete conformal parameterization of `tm` with a free border (Desbrun, Meyer &
/// Alliez 2002, course §4.3): the uv that minimize the Dirichlet energy minus the uv area,
/// \f$E_C = \frac12\int|\nabla u|^2 + |\nabla v|^2 - A(u, v)\f$, assembled from the cotangent
/// weights of the edges and the signed area of the border polygon; the natural border
/// conditions come out of the minimization, and two or more pins fix the similarity. This is the
/// energy of `lscm()`, up to a factor 2, assembled another way; the tests check that both give
/// the same uv.
///
/// With `conformal_weight` \f$\lambda < 1\f$, the map is Desbrun et al.'s intrinsic
/// parameterization \f$\lambda E_C + (1 - \lambda) E_\chi\f$: the rows of the discrete authalic
/// system (the gradient of \f$E_\chi\f$, whose weights are Wachspress's) are added with weight
/// \f$1 - \lambda\f$, each made dimensionless by the mean squared length of its vertex's edges,
/// with the same weights and the same mix as `Intrinsic_weights` for a fixed border. Border vertices keep the natural condition
/// of the conformal energy only, so that a developable mesh is still unrolled isometrically. The
/// system is then not symmetric (an LU factorization solves it) and is not the minimum of an
/// energy: nothing keeps the border from folding, and the `Result` says whether it did. \f$\lambda = 0\f$ (authalic only) is refused: with a free border
/// that system has no conformal part to fix the shape, and collapses.
///
/// \param tm a connected triangle mesh with at least one border loop; it is not modified
/// \param uv receives the uv of every vertex that has a face
/// \param np optional named parameters among those listed below
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{conformal_weight} \cgalParamDescription{\f$\lambda \in (0, 1]\f$} \cgalParamDefault{1} \cgalParamNEnd
///   \cgalParamNBegin{pins} \cgalParamDefault{as for `lscm()`} \cgalParamNEnd
///   \cgalParamNBegin{constraints}
///     \cgalParamDescription{a range of `Uv_constraint<TriangleMesh>`, as for `lscm()`: soft
///       terms are added to \f$E_C\f$ (to the rows of the intrinsic system when
///       \f$\lambda < 1\f$), hard points are met by Lagrange multipliers}
///     \cgalParamDefault{none}
///   \cgalParamNEnd
///   \cgalParamNBegin{solver} \cgalParamDefault{`Default_solver`} \cgalParamNEnd
///   \cgalParamNBegin{check_validity} \cgalParamDefault{`Validity_check::full`} \cgalParamNEnd
///   \cgalParamNBegin{mollification_factor} \cgalParamDescription{the cotangents are those of the
///     edge lengths mollified with it (see `check_input_mesh()`), finite on zero-area faces}
///     \cgalParamDefault{1e-4} \cgalParamNEnd
///   \cgalParamNBegin{stretch_bound} \cgalParamDefault{100 (`Result::quality`)} \cgalParamNEnd
///   \cgalParamNBegin{vertex_point_map} \cgalParamDefault{`get(CGAL::vertex_point, tm)`} \cgalParamNEnd
/// \cgalNamedParamsEnd
/// \return a `Result`, with the statuses of `lscm()` (`Status::Constraints_fold` included), and `Status::Invalid_option` for a
///   `conformal_weight` outside \f$(0, 1]\f$.
template <Triangle_face_graph TriangleMesh, typename UvMap,
          typename NamedParameters = CGAL::parameters::Default_named_parameters>
  requires Uv_map<UvMap, TriangleMesh>
Result discrete_conformal_map(const TriangleMesh& tm, UvMap uv,
                              const NamedParameters& np = CGAL::parameters::default_values())
{
  const double lambda =
    double(CGAL::parameters::choose_parameter(CGAL::parameters::get_parameter(np, internal_np::conformal_weight), 1.));
  if(!(lambda > 0 && lambda <= 1))
    return Result(Status::Invalid_option,
                  "conformal_weight must be in (0, 1]: a free border needs a conformal part");
  const bool pure = lambda == 1;
  return internal::free_border_solve(
    tm, uv, np, pure ? "discrete conformal map" : "intrinsic map (conformal + authalic)", pure,
    [&](auto& S, const auto& index, const auto& offsets, const auto& vpm, double length_offset) {
      if(!internal::add_dirichlet_energy(tm, vpm, index, offsets, lambda, S, length_offset))
        return Result(Status::Degenerate_face, "a face has zero area");
      internal::add_border_area_term(tm, offsets, lambda, S);
      if(pure) return Result();
      return internal::add_authalic_rows(tm, vpm, index, offsets, 1 - lambda, S, length_offset);
    });
}

} // namespace Mesh_parameterization
} // namespace CGAL

#endif
