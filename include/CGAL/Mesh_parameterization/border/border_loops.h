// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_BORDER_BORDER_LOOPS_H
#define CGAL_MESH_PARAMETERIZATION_BORDER_BORDER_LOOPS_H

/// \file border_loops.h
/// The border loops of a face graph, and the vertex sequence of one of them.

#include <CGAL/Mesh_parameterization/concepts.h>
#include <CGAL/Mesh_parameterization/internal/named_parameters_helpers.h>

#include <CGAL/boost/graph/iterator.h>
#include <CGAL/Dynamic_property_map.h>

#include <cmath>
#include <vector>

namespace CGAL {
namespace Mesh_parameterization {

/// \ingroup PkgMeshParameterizationBorder
/// Returns one border halfedge (a halfedge whose face is null) per border loop of `tm`.
template <Triangle_face_graph TriangleMesh>
std::vector<typename boost::graph_traits<TriangleMesh>::halfedge_descriptor>
border_loops(const TriangleMesh& tm)
{
  using GT = boost::graph_traits<TriangleMesh>;
  auto visited = internal::halfedge_map<bool>(tm, false);
  std::vector<typename GT::halfedge_descriptor> loops;
  for(auto h : halfedges(tm)) {
    if(face(h, tm) != GT::null_face() || get(visited, h)) continue;
    loops.push_back(h);
    typename GT::halfedge_descriptor c = h; // not auto: OpenMesh ranges yield "smart" handles
    do {
      put(visited, c, true);
      c = next(c, tm);
    } while(c != h && !get(visited, c));
  }
  return loops;
}

/// \ingroup PkgMeshParameterizationBorder
/// Returns the vertices of the border loop of the border halfedge `hb` (its face must be null),
/// in the counterclockwise order of the mesh's orientation: walking along them, the faces are on
/// the left, so that a counterclockwise border shape gives positively oriented uv faces.
template <Triangle_face_graph TriangleMesh>
std::vector<typename boost::graph_traits<TriangleMesh>::vertex_descriptor>
border_loop_vertices(typename boost::graph_traits<TriangleMesh>::halfedge_descriptor hb,
                     const TriangleMesh& tm)
{
  std::vector<typename boost::graph_traits<TriangleMesh>::vertex_descriptor> loop;
  // The border cycle runs clockwise around the faces; the opposite halfedges run
  // counterclockwise: go backwards along the border cycle.
  auto h = hb;
  do {
    loop.push_back(target(h, tm));
    h = prev(h, tm);
  } while(h != hb);
  return loop;
}

/// \ingroup PkgMeshParameterizationBorder
/// Returns the length of the border loop of the border halfedge `hb`.
template <Triangle_face_graph TriangleMesh, Vertex_point_map<TriangleMesh> VertexPointMap>
double border_loop_length(typename boost::graph_traits<TriangleMesh>::halfedge_descriptor hb,
                          const TriangleMesh& tm, const VertexPointMap& vpm)
{
  double len = 0;
  for(auto h : CGAL::halfedges_around_face(hb, tm)) {
    const auto& p = get(vpm, source(h, tm));
    const auto& q = get(vpm, target(h, tm));
    const double dx = CGAL::to_double(q.x()) - CGAL::to_double(p.x());
    const double dy = CGAL::to_double(q.y()) - CGAL::to_double(p.y());
    const double dz = CGAL::to_double(q.z()) - CGAL::to_double(p.z());
    len += std::sqrt(dx * dx + dy * dy + dz * dz);
  }
  return len;
}

/// \ingroup PkgMeshParameterizationBorder
/// Returns a border halfedge of the longest border loop of `tm` (3D length), or the null
/// halfedge if `tm` is closed.
template <Triangle_face_graph TriangleMesh, Vertex_point_map<TriangleMesh> VertexPointMap>
typename boost::graph_traits<TriangleMesh>::halfedge_descriptor
longest_border_halfedge(const TriangleMesh& tm, const VertexPointMap& vpm)
{
  auto best = boost::graph_traits<TriangleMesh>::null_halfedge();
  double best_len = -1;
  for(auto h : border_loops(tm)) {
    const double len = border_loop_length(h, tm, vpm);
    if(len > best_len) {
      best_len = len;
      best = h;
    }
  }
  return best;
}

} // namespace Mesh_parameterization
} // namespace CGAL

#endif // CGAL_MESH_PARAMETERIZATION_BORDER_BORDER_LOOPS_H
