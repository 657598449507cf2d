// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_SPHERE_SPHERICAL_MAP_H
#define CGAL_MESH_PARAMETERIZATION_SPHERE_SPHERICAL_MAP_H

/// \file spherical_map.h
/// `spherical_map()`: a map of a closed genus-0 mesh onto the unit sphere, by the method the
/// named parameter `sphere_method` names.

#include <CGAL/Mesh_parameterization/sphere/gauss_seidel_sphere_map.h>
#include <CGAL/Mesh_parameterization/sphere/praun_hoppe_map.h>
#include <CGAL/Mesh_parameterization/sphere/spherical_barycentric_map.h>
#include <CGAL/Mesh_parameterization/sphere/spherical_result.h>
#include <CGAL/Mesh_parameterization/sphere/stereographic_map.h>
#include <CGAL/Mesh_parameterization/sphere/two_hemispheres_map.h>

namespace CGAL {
namespace Mesh_parameterization {

/// \ingroup PkgMeshParameterizationSphere
/// Maps the closed genus-0 mesh `tm` onto the unit sphere centred at the origin: every vertex
/// gets a point of the sphere, and the map is valid when every face keeps its orientation seen
/// from the centre and the faces cover the sphere once (`check_spherical_validity()`, whose
/// verdict is in the result). The method is the named parameter `sphere_method`:
/// `Sphere_method::stereographic` (the default, `stereographic_spherical_map()`),
/// `Sphere_method::gauss_seidel` (`gauss_seidel_spherical_map()`),
/// `Sphere_method::two_hemispheres` (`two_hemispheres_spherical_map()`),
/// `Sphere_method::spherical_barycentric` (`spherical_barycentric_map()`) or
/// `Sphere_method::praun_hoppe` (`praun_hoppe_spherical_map()`); the other named
/// parameters are those of the method. The stereographic map is the default: one sparse solve and a few
/// Möbius steps, conformal up to discretization error, where the relaxation takes many sweeps
/// and can collapse (see benchmark/Mesh_parameterization/results.md for both on the meshes of
/// the tests).
///
/// \tparam TriangleMesh a model of `Triangle_face_graph`
/// \tparam SpherePointMap a model of `Sphere_point_map`
/// \param tm the input mesh, a closed surface of genus 0; it is not modified
/// \param sphere_points receives the point on the unit sphere of every vertex that has a face
/// \param np optional named parameters among those listed below, and those of the method
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{sphere_method}
///     \cgalParamDescription{a `Sphere_method`: which method maps the mesh}
///     \cgalParamDefault{`Sphere_method::stereographic`}
///   \cgalParamNEnd
///   \cgalParamNBegin{mobius_normalization}
///     \cgalParamDescription{a `bool`: whether the map is Möbius-normalized, see
///       `stereographic_spherical_map()`; the relaxation and the Praun-Hoppe map do not read it}
///     \cgalParamDefault{`true` for the stereographic map and the two hemispheres, `false` for the
///       spherical barycentric map, whose equations the normalization would leave}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
/// \return the `Spherical_result` of the method
template <Triangle_face_graph TriangleMesh, typename SpherePointMap,
          typename NamedParameters = CGAL::parameters::Default_named_parameters>
  requires Sphere_point_map<SpherePointMap, TriangleMesh>
Spherical_result spherical_map(const TriangleMesh& tm, SpherePointMap sphere_points,
                               const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  const Sphere_method method =
    choose_parameter(get_parameter(np, internal_np::sphere_method), Sphere_method::stereographic);
  switch(method) {
    case Sphere_method::gauss_seidel: return gauss_seidel_spherical_map(tm, sphere_points, np);
    case Sphere_method::two_hemispheres: return two_hemispheres_spherical_map(tm, sphere_points, np);
    case Sphere_method::spherical_barycentric: return spherical_barycentric_map(tm, sphere_points, np);
    case Sphere_method::praun_hoppe: return praun_hoppe_spherical_map(tm, sphere_points, np);
    case Sphere_method::stereographic: break;
  }
  return stereographic_spherical_map(tm, sphere_points, np);
}

} // namespace Mesh_parameterization
} // namespace CGAL

#endif
