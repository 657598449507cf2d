// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// --cut tree: the seams of cut_graph() make the mesh a disk; the tool splits the mesh along
// them into a new Surface_mesh (one vertex per wedge of faces between seams), so that every
// registered method runs on it unchanged, and carries the uv back to the corners of the
// original mesh, where a seam splits the texture coordinates and not the vertex.

#include "unwrap.h"

#include <CGAL/Mesh_parameterization/cutting/cut_graph.h>
#include <CGAL/Mesh_parameterization/cutting/distortion_driven_cut.h>
#include <CGAL/Mesh_parameterization/cutting/seamster_cut.h>
#include <CGAL/Mesh_parameterization/cutting/vertex_visibility.h>

#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>

#include <iterator>

namespace unwrap {

MP::Outcome cut_into_disk(const Mesh& mesh, const std::string& how, Cut_mesh& out)
{
  using Halfedge = Mesh::Halfedge_index;
  auto seams = get(CGAL::dynamic_edge_property_t<bool>(), mesh);
  out.cut = MP::cut_graph(mesh, seams);
  if(!out.cut) return out.cut.outcome;
  if(how == "gu" || how == "seamster" || how == "hidden") {
    // lengthen the tree cut towards the worst stretch while it helps, or to the most curved stars
    auto timings = out.cut.outcome.timings;
    if(how == "gu") {
      out.cut = MP::distortion_driven_cut(mesh, seams, MP::parameters::worst_stretch_output(std::back_inserter(out.worst_stretch)));
    } else if(how == "seamster") {
      out.cut = MP::seamster_cut(mesh, seams);
    } else {
      auto visibility = get(CGAL::dynamic_vertex_property_t<double>(), mesh);
      const MP::Outcome seen = MP::vertex_visibility<CGAL::Parallel_tag>(mesh, visibility);
      if(!seen) return seen;
      for(const auto& t : seen.timings) timings.push_back({"visibility " + t.first, t.second});
      out.cut = MP::seamster_cut(mesh, seams, MP::parameters::vertex_visibility_map(visibility));
    }
    if(!out.cut) return out.cut.outcome;
    out.cut.outcome.timings.insert(out.cut.outcome.timings.begin(), timings.begin(), timings.end());
  }
  // the mesh opens along the cut edges; the border edges separate wedges already
  auto separates = [&](Halfedge h) { return mesh.is_border(mesh.edge(h)) || MP::is_cut_edge(mesh.edge(h), mesh, seams); };

  // one new vertex per wedge: the corners around a vertex between two seam or border edges
  std::vector<std::size_t> wedge_of(mesh.number_of_halfedges(), 0); // by incoming halfedge
  std::vector<Point_3> points;
  for(auto v : vertices(mesh)) {
    if(mesh.is_isolated(v)) continue;
    // start just after a separating edge, if there is one
    Halfedge start = mesh.halfedge(v);
    for(Halfedge h : CGAL::halfedges_around_target(mesh.halfedge(v), mesh))
      if(separates(mesh.next(h))) {
        start = mesh.opposite(mesh.next(h)); // the incoming halfedge after the edge of next(h)
        break;
      }
    bool new_wedge = true;
    for(Halfedge h : CGAL::halfedges_around_target(start, mesh)) {
      if(mesh.is_border(h)) {
        new_wedge = true;
        continue;
      }
      if(new_wedge) points.push_back(mesh.point(v)), new_wedge = false;
      wedge_of[std::size_t(h)] = points.size() - 1;
      if(separates(mesh.next(h))) new_wedge = true;
    }
  }
  std::vector<std::vector<std::size_t>> polygons;
  std::vector<std::vector<Halfedge>> corners;
  for(auto f : faces(mesh)) {
    polygons.emplace_back();
    corners.emplace_back();
    for(Halfedge h : CGAL::halfedges_around_face(mesh.halfedge(f), mesh)) {
      polygons.back().push_back(wedge_of[std::size_t(h)]);
      corners.back().push_back(h);
    }
  }
  out.mesh.clear();
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, polygons, out.mesh);
  // faces of a fresh Surface_mesh come in the order of the polygons, vertices in that of the points
  out.original.assign(out.mesh.number_of_halfedges(), Halfedge());
  std::size_t i = 0;
  for(auto f : faces(out.mesh)) {
    for(Halfedge h : CGAL::halfedges_around_face(out.mesh.halfedge(f), out.mesh)) {
      const std::size_t w = std::size_t(out.mesh.target(h));
      const auto k = std::find(polygons[i].begin(), polygons[i].end(), w) - polygons[i].begin();
      out.original[std::size_t(h)] = corners[i][std::size_t(k)];
    }
    ++i;
  }
  return out.cut.outcome;
}

} // namespace unwrap
