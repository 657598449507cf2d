// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_VALIDITY_UV_ORIENTATION_H
#define CGAL_MESH_PARAMETERIZATION_VALIDITY_UV_ORIENTATION_H

/// \file uv_orientation.h
/// Orientation of the uv faces, decided with exact predicates.

#include <CGAL/Mesh_parameterization/concepts.h>
#include <CGAL/Mesh_parameterization/internal/named_parameters_helpers.h>

#include <CGAL/boost/graph/named_params_helper.h>

#include <cstddef>
#include <vector>

namespace CGAL {
namespace Mesh_parameterization {

/// \ingroup PkgMeshParameterizationValidity
/// How many faces have a counterclockwise, clockwise or degenerate (collinear) uv triangle.
struct Uv_orientation_counts
{
  std::size_t counterclockwise = 0; ///< positively oriented uv faces
  std::size_t clockwise = 0;        ///< negatively oriented uv faces
  std::size_t degenerate = 0;       ///< uv faces with collinear corners
};

/// \ingroup PkgMeshParameterizationValidity
/// Counts the faces of `tm` by the orientation of their uv triangle, decided by the
/// `Orientation_2` predicate of `geom_traits` (exact with the default kernel,
/// `CGAL::Exact_predicates_inexact_constructions_kernel`), on the uv coordinates converted to
/// `double`. If `flipped` is not null, the clockwise faces are appended to it.
template <Triangle_face_graph TriangleMesh, typename UvMap,
          typename NamedParameters = CGAL::parameters::Default_named_parameters>
  requires Uv_map<UvMap, TriangleMesh>
Uv_orientation_counts count_uv_orientations(
  const TriangleMesh& tm, const UvMap& uv,
  std::vector<typename boost::graph_traits<TriangleMesh>::face_descriptor>* flipped = nullptr,
  const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  using Kernel = typename CGAL::GetGeomTraits<TriangleMesh, NamedParameters>::type;
  using P = typename Kernel::Point_2;
  const Kernel gt = choose_parameter<Kernel>(get_parameter(np, CGAL::internal_np::geom_traits));
  auto orientation = gt.orientation_2_object();
  auto point = [&](auto v) {
    const auto& q = get(uv, v);
    return P(CGAL::to_double(q.x()), CGAL::to_double(q.y()));
  };
  Uv_orientation_counts counts;
  for(auto f : faces(tm)) {
    const auto h = halfedge(f, tm);
    switch(orientation(point(source(h, tm)), point(target(h, tm)), point(target(next(h, tm), tm)))) {
      case CGAL::LEFT_TURN: ++counts.counterclockwise; break;
      case CGAL::RIGHT_TURN:
        ++counts.clockwise;
        if(flipped) flipped->push_back(f);
        break;
      default: ++counts.degenerate;
    }
  }
  return counts;
}

} // namespace Mesh_parameterization
} // namespace CGAL

#endif
