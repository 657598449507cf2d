// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_IO_WRITE_UV_H
#define CGAL_MESH_PARAMETERIZATION_IO_WRITE_UV_H

/// \file write_uv.h
/// Writers for a uv map: a textured OBJ, and (from write_uv_svg.h) an SVG picture of the layout.

#include <CGAL/Mesh_parameterization/IO/write_uv_svg.h>
#include <CGAL/Mesh_parameterization/concepts.h>
#include <CGAL/Mesh_parameterization/internal/corner_uv.h>
#include <CGAL/Mesh_parameterization/internal/named_parameters_helpers.h>

#include <CGAL/boost/graph/iterator.h>

#include <algorithm>
#include <array>
#include <fstream>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Mesh_parameterization {
namespace IO {

/// \ingroup PkgMeshParameterizationIO
/// Writes `tm` with its uv map to the OBJ file `filename`: `v` lines, `vt` lines and `f v/vt`
/// lines, and, if `material_library` is not empty, a `mtllib` line naming it and a `usemtl` line
/// for its material `material`. The uv map may be keyed by vertex or by face corner (a
/// `Corner_uv_map`): a vertex gets one `vt` line per distinct uv of its corners, so that a seam
/// splits the texture coordinates but not the vertex, and `read_obj_with_uv()` reads the same
/// mesh and corners back. Coordinates are written with 17 significant digits (exact for
/// doubles). Returns `false` if the file cannot be written.
template <Triangle_face_graph TriangleMesh, typename UvMap, typename VertexPointMap>
  requires Readable_uv_map<UvMap, TriangleMesh> && Vertex_point_map<VertexPointMap, TriangleMesh>
bool write_obj_with_uv(const std::string& filename, const TriangleMesh& tm, const UvMap& uv,
                       const VertexPointMap& vpm, const std::string& material_library = "",
                       const std::string& material = "checkerboard")
{
  std::ofstream out(filename);
  if(!out) return false;
  out.precision(17);
  out << "# written by CGAL Mesh Parameterization\n";
  if(!material_library.empty()) out << "mtllib " << material_library << "\n";
  auto index = Mesh_parameterization::internal::vertex_map<std::size_t>(tm, 0);
  std::size_t n = 0;
  for(auto v : vertices(tm)) {
    put(index, v, ++n);
    const auto p = Mesh_parameterization::internal::to_array(get(vpm, v));
    out << "v " << p[0] << ' ' << p[1] << ' ' << p[2] << '\n';
  }
  // one vt per distinct (vertex, uv): the corners of a vertex usually share one
  auto texture_index = Mesh_parameterization::internal::halfedge_map<std::size_t>(tm, 0);
  std::vector<std::vector<std::pair<std::array<double, 2>, std::size_t>>> seen(n);
  std::size_t m = 0;
  for(auto f : faces(tm))
    for(auto h : CGAL::halfedges_around_face(halfedge(f, tm), tm)) {
      const std::array<double, 2> q = Mesh_parameterization::internal::corner_uv(tm, uv, h);
      auto& list = seen[get(index, target(h, tm)) - 1];
      auto it = std::find_if(list.begin(), list.end(), [&](const auto& e) { return e.first == q; });
      if(it == list.end()) {
        list.emplace_back(q, ++m);
        out << "vt " << q[0] << ' ' << q[1] << '\n';
        it = list.end() - 1;
      }
      put(texture_index, h, it->second);
    }
  if(!material_library.empty()) out << "usemtl " << material << "\n";
  for(auto f : faces(tm)) {
    out << 'f';
    for(auto h : CGAL::halfedges_around_face(halfedge(f, tm), tm))
      out << ' ' << get(index, target(h, tm)) << '/' << get(texture_index, h);
    out << '\n';
  }
  return bool(out);
}

} // namespace IO
} // namespace Mesh_parameterization
} // namespace CGAL

#endif
