// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_IO_READ_MESH_H
#define CGAL_MESH_PARAMETERIZATION_IO_READ_MESH_H

/// \file read_mesh.h
/// Reads a mesh file and says, with a status, why a file that is not a valid polygon mesh was
/// refused: CGAL's readers only say that they failed.

#include <CGAL/Mesh_parameterization/result.h>

#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Mesh_parameterization {
namespace IO {

/// \ingroup PkgMeshParameterizationIO
/// Reads the OFF, OBJ, PLY or STL file `filename` (by extension) into `mesh`, a mesh with
/// `CGAL::Euler` operations (`CGAL::Surface_mesh`, `CGAL::Polyhedron_3`, ...). The file is read
/// as a polygon soup first, so that a file that is not a valid mesh gets a precise status:
/// `Status::Unreadable_input` (no such file, or not parsable), `Status::Empty_mesh`,
/// `Status::Non_manifold_edge` (an edge of three faces or more), `Status::Not_oriented` (two
/// faces run along an edge in the same direction: the faces are not consistently oriented, or
/// the surface is not orientable), `Status::Non_manifold_vertex` (the faces around a vertex form
/// several fans). Faces that are not triangles are kept (the methods report them). On failure,
/// `mesh` is left empty.
template <typename PolygonMesh>
Result read_mesh(const std::string& filename, PolygonMesh& mesh)
{
  using Point = typename boost::property_traits<
    typename boost::property_map<PolygonMesh, CGAL::vertex_point_t>::type>::value_type;
  clear(mesh);
  std::vector<Point> points;
  std::vector<std::vector<std::size_t>> polygons;
  if(!CGAL::IO::read_polygon_soup(filename, points, polygons))
    return Result(Status::Unreadable_input, "cannot read '" + filename + "' as a polygon mesh");
  if(polygons.empty()) return Result(Status::Empty_mesh, "'" + filename + "' has no face");
  for(const auto& poly : polygons) {
    if(poly.size() < 3)
      return Result(Status::Unreadable_input, "'" + filename + "' has a face with fewer than 3 vertices");
    for(std::size_t i : poly)
      if(i >= points.size())
        return Result(Status::Unreadable_input, "'" + filename + "' has a face with a bad vertex index");
    for(std::size_t k = 0; k < poly.size(); ++k)
      if(poly[k] == poly[(k + 1) % poly.size()] ||
         std::count(poly.begin(), poly.end(), poly[k]) > 1)
        return Result(Status::Degenerate_face, "'" + filename + "' has a face with a repeated vertex");
  }
  // directed uses of every undirected edge
  std::map<std::pair<std::size_t, std::size_t>, std::pair<int, int>> uses;
  for(const auto& poly : polygons)
    for(std::size_t k = 0; k < poly.size(); ++k) {
      const std::size_t a = poly[k], b = poly[(k + 1) % poly.size()];
      auto& u = uses[std::minmax(a, b)];
      (a < b ? u.first : u.second) += 1;
    }
  for(const auto& e : uses) {
    if(e.second.first + e.second.second > 2)
      return Result(Status::Non_manifold_edge,
                    "'" + filename + "' has an edge shared by more than two faces (non-manifold); "
                    "repair it first (CGAL::Polygon_mesh_processing::repair_polygon_soup)");
  }
  for(const auto& e : uses)
    if(e.second.first > 1 || e.second.second > 1)
      return Result(Status::Not_oriented,
                    "'" + filename + "' has faces that are not consistently oriented (or the "
                    "surface is not orientable); reorient it first "
                    "(CGAL::Polygon_mesh_processing::orient_polygon_soup)");
  if(!CGAL::Polygon_mesh_processing::is_polygon_soup_a_polygon_mesh(polygons))
    return Result(Status::Non_manifold_vertex,
                  "'" + filename + "' has a vertex where several fans of faces meet "
                  "(non-manifold); split it first (CGAL::Polygon_mesh_processing::orient_polygon_soup "
                  "duplicates such vertices)");
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, polygons, mesh);
  return Result();
}

} // namespace IO
} // namespace Mesh_parameterization
} // namespace CGAL

#endif
