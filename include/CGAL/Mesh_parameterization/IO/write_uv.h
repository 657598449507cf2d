// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_IO_WRITE_UV_H
#define CGAL_MESH_PARAMETERIZATION_IO_WRITE_UV_H

/// \file write_uv.h
/// Writers for a uv map: a textured OBJ and an SVG picture of the layout.

#include <CGAL/Mesh_parameterization/concepts.h>
#include <CGAL/Mesh_parameterization/internal/named_parameters_helpers.h>

#include <CGAL/boost/graph/iterator.h>

#include <algorithm>
#include <fstream>
#include <limits>
#include <string>

namespace CGAL {
namespace Mesh_parameterization {
namespace IO {

/// \ingroup PkgMeshParameterizationIO
/// Writes `tm` with its uv map to the OBJ file `filename`: `v` lines, one `vt` line per vertex
/// and `f v/vt` lines, and, if `material_library` is not empty, a `mtllib` line naming it and a
/// `usemtl` line for its material `material`. Returns `false` if the file cannot be written.
template <Triangle_face_graph TriangleMesh, typename UvMap, typename VertexPointMap>
  requires Uv_map<UvMap, TriangleMesh> && Vertex_point_map<VertexPointMap, TriangleMesh>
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
  for(auto v : vertices(tm)) {
    const auto& q = get(uv, v);
    out << "vt " << CGAL::to_double(q.x()) << ' ' << CGAL::to_double(q.y()) << '\n';
  }
  if(!material_library.empty()) out << "usemtl " << material << "\n";
  for(auto f : faces(tm)) {
    out << 'f';
    for(auto v : CGAL::vertices_around_face(halfedge(f, tm), tm)) {
      const std::size_t i = get(index, v);
      out << ' ' << i << '/' << i;
    }
    out << '\n';
  }
  return bool(out);
}

/// \ingroup PkgMeshParameterizationIO
/// Writes an SVG picture of the uv layout of `tm`: every face filled in light blue, its edges in
/// grey, border edges in black, and the faces listed in `marked` (for instance the flipped ones)
/// filled in red. The layout is scaled to a `size` × `size` picture. Returns `false` if the
/// file cannot be written.
template <Triangle_face_graph TriangleMesh, typename UvMap, typename FaceRange>
  requires Uv_map<UvMap, TriangleMesh>
bool write_uv_svg(const std::string& filename, const TriangleMesh& tm, const UvMap& uv,
                  const FaceRange& marked, double size = 1024)
{
  using GTr = boost::graph_traits<TriangleMesh>;
  std::ofstream out(filename);
  if(!out) return false;
  double xmin = std::numeric_limits<double>::max(), ymin = xmin, xmax = -xmin, ymax = -xmin;
  for(auto f : faces(tm))
    for(auto v : CGAL::vertices_around_face(halfedge(f, tm), tm)) {
      const auto& q = get(uv, v);
      xmin = std::min(xmin, CGAL::to_double(q.x()));
      xmax = std::max(xmax, CGAL::to_double(q.x()));
      ymin = std::min(ymin, CGAL::to_double(q.y()));
      ymax = std::max(ymax, CGAL::to_double(q.y()));
    }
  const double extent = std::max({xmax - xmin, ymax - ymin, 1e-300});
  const double margin = 0.02 * size, scale = (size - 2 * margin) / extent;
  auto X = [&](const auto& q) { return margin + (CGAL::to_double(q.x()) - xmin) * scale; };
  auto Y = [&](const auto& q) { return size - margin - (CGAL::to_double(q.y()) - ymin) * scale; };
  auto is_marked = Mesh_parameterization::internal::face_map<bool>(tm, false);
  for(auto f : marked) put(is_marked, f, true);
  out << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << size << "\" height=\"" << size
      << "\" viewBox=\"0 0 " << size << ' ' << size << "\">\n"
      << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
      << "<g stroke=\"#888\" stroke-width=\"" << std::max(0.05, size / 4096) << "\">\n";
  out.precision(6);
  for(auto f : faces(tm)) {
    out << "<polygon fill=\"" << (get(is_marked, f) ? "#e00000" : "#cfe3f7") << "\" points=\"";
    for(auto v : CGAL::vertices_around_face(halfedge(f, tm), tm))
      out << X(get(uv, v)) << ',' << Y(get(uv, v)) << ' ';
    out << "\"/>\n";
  }
  out << "</g>\n<g stroke=\"black\" stroke-width=\"" << std::max(0.5, size / 1024) << "\">\n";
  for(auto h : halfedges(tm)) {
    if(face(h, tm) != GTr::null_face()) continue;
    const auto& a = get(uv, source(h, tm));
    const auto& b = get(uv, target(h, tm));
    out << "<line x1=\"" << X(a) << "\" y1=\"" << Y(a) << "\" x2=\"" << X(b) << "\" y2=\"" << Y(b)
        << "\"/>\n";
  }
  out << "</g>\n</svg>\n";
  return bool(out);
}

} // namespace IO
} // namespace Mesh_parameterization
} // namespace CGAL

#endif
