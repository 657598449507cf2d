// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_ANGLE_SPACE_ANGLES_TO_UV_H
#define CGAL_MESH_PARAMETERIZATION_ANGLE_SPACE_ANGLES_TO_UV_H

/// \file angles_to_uv.h
/// The stable conversion of planar angles to uv of ABF++ (Sheffer et al. 2005, course ch. 5).

#include <CGAL/Mesh_parameterization/free_border/lscm.h>

#include <cmath>
#include <numbers>
#include <string>

namespace CGAL {
namespace Mesh_parameterization {
namespace internal {

// The triangle of the angles of the face of h0 (sine rule): source(h0) at (0, 0), source(h1) at
// (sin a1, 0), source(h2) at sin a0 (cos a2, sin a2), where a_k is the angle at target(h_k);
// false when the angles make no such triangle.
template <typename TM, typename AngleMap>
bool angle_triangle(const TM& tm, const AngleMap& angles, typename boost::graph_traits<TM>::halfedge_descriptor h0,
                    double& x1, double& x2, double& y2)
{
  const double a0 = CGAL::to_double(get(angles, h0)), a1 = CGAL::to_double(get(angles, next(h0, tm))),
               a2 = CGAL::to_double(get(angles, prev(h0, tm)));
  x1 = std::sin(a1);
  x2 = std::sin(a0) * std::cos(a2);
  y2 = std::sin(a0) * std::sin(a2);
  return x1 > 0 && y2 > 0 && std::isfinite(x2);
}

// The least squares conformal map whose reference triangle of each face is the triangle of its
// angles (angle_triangle()). On a mesh already checked; the status and figures go to r.
template <typename TM, typename AngleMap, typename UvMap, typename NP>
void solve_uv_from_angles(const TM& tm, const AngleMap& angles, UvMap uv, const NP& np, Result& r)
{
  solve_pinned_system(tm, uv, np, true, [&](auto& S, const auto& index, const auto& offsets, const auto&, double) {
    const bool ok = add_lscm_energy(tm, index, offsets, S, [&](auto h0, double& x1, double& x2, double& y2) {
      return angle_triangle(tm, angles, h0, x1, x2, y2);
    });
    return ok ? Result() : Result(Status::Non_positive_angle, "a face has an angle outside (0, pi)");
  }, r);
}

} // namespace internal

/// \ingroup PkgMeshParameterizationAngleSpace
/// Computes the uv whose triangles have the given corner angles as nearly as possible: the
/// least squares conformal map (course eq. 4.10) of the triangles that the angles define by the
/// sine rule, one per face, with two pins (Sheffer et al. 2005, §4). This is the conversion of
/// `abf()` and `abf_plus_plus()`; it is stable where propagating edge lengths from face to face
/// (ABF's original conversion) accumulates errors. When the angles meet the constraints of
/// course eqs. 5.1–5.3 exactly, the uv triangles have exactly these angles.
///
/// \tparam TriangleMesh a model of `Triangle_face_graph`
/// \tparam CornerAngleMap a readable halfedge property map with a value convertible to
///   `double`: for every halfedge `h` with a face, the angle (radians) of the corner of
///   `face(h)` at `target(h)`
/// \tparam UvMap a model of `Uv_map`
/// \param tm a connected triangle mesh with at least one border loop; it is not modified
/// \param angles the corner angles, each in (0, π)
/// \param uv receives the uv of every vertex that has a face
/// \param np optional named parameters among those listed below
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{pins} \cgalParamDefault{as `lscm()`} \cgalParamNEnd
///   \cgalParamNBegin{solver} \cgalParamDefault{`Default_solver` (symmetric)} \cgalParamNEnd
///   \cgalParamNBegin{check_validity} \cgalParamDefault{`Validity_check::full`} \cgalParamNEnd
///   \cgalParamNBegin{vertex_point_map} \cgalParamDefault{`get(CGAL::vertex_point, tm)`} \cgalParamNEnd
/// \cgalNamedParamsEnd
/// \return a `Result`; on failure (the statuses of `check_input_mesh()` with
///   `Topology_requirement::Has_border`, `Status::Non_positive_angle` for an angle that is not in
///   (0, π), `Status::Invalid_option` for bad pins, `Status::Solver_failure`) `uv` is not written.
template <Triangle_face_graph TriangleMesh, typename CornerAngleMap, typename UvMap,
          typename NamedParameters = CGAL::parameters::Default_named_parameters>
  requires Uv_map<UvMap, TriangleMesh>
Result angles_to_uv(const TriangleMesh& tm, const CornerAngleMap& angles, UvMap uv,
                    const NamedParameters& np = CGAL::parameters::default_values())
{
  Result r;
  r.method = "angles to uv (least squares conformal)";
  {
    internal::Phase_timer timer(r.outcome);
    if(Outcome c = check_input_mesh(tm, Topology_requirement::Has_border, np); !c) return r.fail(c.status(), c.message());
    for(auto h : halfedges(tm)) {
      if(is_border(h, tm)) continue;
      const double a = CGAL::to_double(get(angles, h));
      if(!(a > 0 && a < std::numbers::pi)) // NaN too
        return r.fail(Status::Non_positive_angle, "a corner angle is not in (0, pi): " + std::to_string(a));
    }
    timer.lap("input checks");
  }
  internal::solve_uv_from_angles(tm, angles, uv, np, r);
  return internal::conclude_validity(r);
}

} // namespace Mesh_parameterization
} // namespace CGAL

#endif
