// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_VALIDITY_CHECK_INPUT_MESH_H
#define CGAL_MESH_PARAMETERIZATION_VALIDITY_CHECK_INPUT_MESH_H

/// \file check_input_mesh.h
/// The checks every method runs on its input before any solve.

#include <CGAL/Mesh_parameterization/border/border_loops.h>
#include <CGAL/Mesh_parameterization/concepts.h>
#include <CGAL/Mesh_parameterization/internal/mollified_lengths.h>
#include <CGAL/Mesh_parameterization/internal/named_parameters_helpers.h>
#include <CGAL/Mesh_parameterization/metrics/quality_verdict.h>
#include <CGAL/Mesh_parameterization/result.h>

#include <CGAL/boost/graph/iterator.h>
#include <CGAL/Dynamic_property_map.h>

#include <cmath>
#include <string>
#include <vector>

namespace CGAL {
namespace Mesh_parameterization {

/// \ingroup PkgMeshParameterizationValidity
/// The topology a method needs.
enum class Topology_requirement {
  Any,           ///< any connected mesh
  Has_border,    ///< a connected mesh with at least one border loop (free-border methods)
  Disk,          ///< a topological disk: connected, one border loop, genus 0 (fixed border)
  Closed_genus_0 ///< a topological sphere: connected, no border, genus 0 (spherical maps)
};

/// \ingroup PkgMeshParameterizationValidity
/// Checks that `tm` is a valid input for a method that needs `requirement`, in this order:
/// `Status::Invalid_option` (a negative or non-finite `mollification_factor`, a `stretch_bound`
/// that is not positive),
/// `Status::Empty_mesh`, `Status::Not_triangle_mesh`, `Status::Non_finite_coordinates`,
/// `Status::Non_manifold_vertex`, `Status::Degenerate_face` (the three corners are collinear,
/// decided with `Collinear_3` of `geom_traits`; only when `mollification_factor` is 0),
/// `Status::Several_components` (faces connected through edges), then for `Disk`
/// `Status::No_border`, `Status::Several_borders`, `Status::Not_a_disk`, for `Has_border`
/// `Status::No_border`, and for `Closed_genus_0` `Status::Not_a_sphere` (a border, or a genus
/// above 0). Isolated vertices (with no face) are ignored. Runs in linear time; never
/// modifies `tm`.
///
/// Faces of zero area (collinear corners, repeated positions) are accepted by default: every
/// method of the package mollifies the edge lengths (Sharp & Crane 2020, §4.5: all of them are
/// lengthened by the smallest offset that gives every triangle its triangle inequalities with a
/// margin of `mollification_factor` times the mean edge length), so that such faces have finite
/// angles, cotangents and areas. With `mollification_factor(0)` the lengths are used as they are
/// and a zero-area face is refused.
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{mollification_factor}
///     \cgalParamDescription{the margin of the triangle inequalities of the mollified lengths,
///       relative to the mean edge length; 0 turns mollification off}
///     \cgalParamDefault{1e-4}
///   \cgalParamNEnd
///   \cgalParamNBegin{stretch_bound}
///     \cgalParamDescription{the bound of the quality verdict of the methods (`Quality_verdict`)}
///     \cgalParamDefault{100}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_point_map} \cgalParamDefault{`get(CGAL::vertex_point, tm)`} \cgalParamNEnd
///   \cgalParamNBegin{geom_traits} \cgalParamDefault{the kernel of the vertex points} \cgalParamNEnd
/// \cgalNamedParamsEnd
template <Triangle_face_graph TriangleMesh,
          typename NamedParameters = CGAL::parameters::Default_named_parameters>
Outcome check_input_mesh(const TriangleMesh& tm, Topology_requirement requirement,
                        const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  using GTr = boost::graph_traits<TriangleMesh>;
  using Kernel = typename CGAL::GetGeomTraits<TriangleMesh, NamedParameters>::type;
  const auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                    get_const_property_map(CGAL::vertex_point, tm));
  const Kernel gt = choose_parameter<Kernel>(get_parameter(np, CGAL::internal_np::geom_traits));
  const double mollification = internal::mollification_factor(np);
  if(!internal::valid_mollification_factor(mollification)) return internal::invalid_mollification_factor();
  if(!(internal::stretch_bound(np) > 0)) return Outcome(Status::Invalid_option, "stretch_bound must be positive");

  std::size_t nf = 0;
  for(auto f : faces(tm)) {
    ++nf;
    std::size_t degree = 0;
    for([[maybe_unused]] auto h : CGAL::halfedges_around_face(halfedge(f, tm), tm))
      if(++degree > 3) break;
    if(degree != 3)
      return Outcome(Status::Not_triangle_mesh,
                    "a face is not a triangle; triangulate the mesh first "
                    "(CGAL::Polygon_mesh_processing::triangulate_faces)");
  }
  if(nf == 0) return Outcome(Status::Empty_mesh, "the mesh has no face");

  // vertices used by faces, non-finite coordinates and pinched vertices
  auto incident = internal::vertex_map<int>(tm, 0);
  for(auto h : halfedges(tm))
    if(face(h, tm) != GTr::null_face()) put(incident, target(h, tm), get(incident, target(h, tm)) + 1);
  std::size_t nv = 0;
  for(auto v : vertices(tm)) {
    const int n = get(incident, v);
    if(n == 0) continue; // isolated vertex
    ++nv;
    const auto p = internal::to_array(get(vpm, v));
    if(!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
      return Outcome(Status::Non_finite_coordinates, "a vertex has a NaN or infinite coordinate");
    // A manifold vertex has one fan: circulating around it meets all its faces, and at most
    // one border halfedge (a pinch linked through the border cycle meets several).
    int around = 0, borders = 0;
    for(auto h : CGAL::halfedges_around_target(halfedge(v, tm), tm)) {
      if(face(h, tm) != GTr::null_face()) ++around;
      else ++borders;
    }
    if(around != n || borders > 1)
      return Outcome(Status::Non_manifold_vertex,
                    "a vertex joins several fans of faces (non-manifold); split it first "
                    "(CGAL::Polygon_mesh_processing::duplicate_non_manifold_vertices)");
  }

  auto collinear = gt.collinear_3_object();
  if(mollification == 0)
    for(auto f : faces(tm)) {
      const auto h = halfedge(f, tm);
      if(collinear(get(vpm, source(h, tm)), get(vpm, target(h, tm)), get(vpm, target(next(h, tm), tm))))
        return Outcome(Status::Degenerate_face,
                      "a face has zero area (collinear corners) and mollification_factor is 0; "
                      "mollify the edge lengths (a positive mollification_factor) or remove "
                      "degenerate faces first (CGAL::Polygon_mesh_processing::remove_degenerate_faces)");
    }

  // connected components through edges: a breadth-first walk from the first face
  auto seen = internal::face_map<bool>(tm, false);
  std::vector<typename GTr::face_descriptor> stack{*faces(tm).begin()};
  put(seen, stack.back(), true);
  std::size_t reached = 0, ne2 = 0;
  while(!stack.empty()) {
    const auto f = stack.back();
    stack.pop_back();
    ++reached;
    for(auto h : CGAL::halfedges_around_face(halfedge(f, tm), tm)) {
      const auto g = face(opposite(h, tm), tm);
      if(g != GTr::null_face() && !get(seen, g)) {
        put(seen, g, true);
        stack.push_back(g);
      }
    }
  }
  if(reached != nf)
    return Outcome(Status::Several_components,
                  "the mesh has several connected components; parameterize each one "
                  "(CGAL::Polygon_mesh_processing::split_connected_components)");
  if(requirement == Topology_requirement::Any) return Outcome();

  const auto loops = border_loops(tm);
  for(auto h : halfedges(tm))
    if(face(h, tm) != GTr::null_face() || face(opposite(h, tm), tm) != GTr::null_face()) ++ne2;
  if(requirement == Topology_requirement::Closed_genus_0) {
    if(!loops.empty())
      return Outcome(Status::Not_a_sphere,
                    "the mesh has " + std::to_string(loops.size()) +
                      " border loop(s): a spherical map needs a closed surface of genus 0; fill "
                      "the holes first (CGAL::Polygon_mesh_processing::triangulate_hole), or use "
                      "a planar method");
    // Euler characteristic of a sphere: V - E + F = 2
    const long chi = long(nv) - long(ne2 / 2) + long(nf);
    if(chi != 2)
      return Outcome(Status::Not_a_sphere,
                    "the mesh is closed but has genus " + std::to_string((2 - chi) / 2) +
                      ": a spherical map needs genus 0; cut it into a disk for a planar map "
                      "(cut_graph()) or segment it into charts");
    return Outcome();
  }
  if(loops.empty())
    return Outcome(Status::No_border,
                  "the mesh is closed: this method needs a border; cut it into a disk first");
  if(requirement == Topology_requirement::Has_border) return Outcome();
  if(loops.size() > 1)
    return Outcome(Status::Several_borders,
                  "the mesh has " + std::to_string(loops.size()) +
                    " border loops: a fixed-border map needs a disk; fill the holes or cut "
                    "them to one border first");
  // Euler characteristic of a disk: V - E + F = 1
  const long chi = long(nv) - long(ne2 / 2) + long(nf);
  if(chi != 1)
    return Outcome(Status::Not_a_disk,
                  "the mesh has one border loop but genus " + std::to_string((1 - chi) / 2) +
                    ": cut its handles first");
  return Outcome();
}

} // namespace Mesh_parameterization
} // namespace CGAL

#endif
