// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_IO_READ_MESH_H
#define CGAL_MESH_PARAMETERIZATION_IO_READ_MESH_H

/// \file read_mesh.h
/// Reads a mesh file and says, with a status, why a file that is not a valid polygon mesh was
/// refused (CGAL's readers only say that they failed), and reads an OBJ file with its texture
/// coordinates, so that any uv layout can be judged.

#include <CGAL/Mesh_parameterization/result.h>

#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>

#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Mesh_parameterization {
namespace IO {

namespace internal {

// Why a polygon soup is not a valid oriented manifold polygon mesh, or success.
template <typename Point>
Result check_polygon_soup(const std::string& filename, const std::vector<Point>& points,
                          const std::vector<std::vector<std::size_t>>& polygons)
{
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
  // every directed edge, sorted by its undirected edge: an edge is manifold when it has at most
  // two uses, oriented when they run in opposite directions (sorting is several times faster
  // than a map on large soups)
  struct Use
  {
    std::size_t lo, hi;
    bool forward;
    bool operator<(const Use& o) const { return lo != o.lo ? lo < o.lo : hi != o.hi ? hi < o.hi : forward < o.forward; }
  };
  std::vector<Use> uses;
  for(const auto& poly : polygons)
    for(std::size_t k = 0; k < poly.size(); ++k) {
      const std::size_t a = poly[k], b = poly[(k + 1) % poly.size()];
      uses.push_back({std::min(a, b), std::max(a, b), a < b});
    }
  std::sort(uses.begin(), uses.end());
  bool oriented = true;
  for(std::size_t i = 0, j = 0; i < uses.size(); i = j) {
    while(j < uses.size() && uses[j].lo == uses[i].lo && uses[j].hi == uses[i].hi) ++j;
    if(j - i > 2)
      return Result(Status::Non_manifold_edge,
                    "'" + filename + "' has an edge shared by more than two faces (non-manifold); "
                    "repair it first (CGAL::Polygon_mesh_processing::repair_polygon_soup)");
    if(j - i == 2 && uses[i].forward == uses[i + 1].forward) oriented = false;
  }
  if(!oriented)
    return Result(Status::Not_oriented,
                  "'" + filename + "' has faces that are not consistently oriented (or the "
                  "surface is not orientable); reorient it first "
                  "(CGAL::Polygon_mesh_processing::orient_polygon_soup)");
  if(!CGAL::Polygon_mesh_processing::is_polygon_soup_a_polygon_mesh(polygons))
    return Result(Status::Non_manifold_vertex,
                  "'" + filename + "' has a vertex where several fans of faces meet "
                  "(non-manifold); split it first (CGAL::Polygon_mesh_processing::orient_polygon_soup "
                  "duplicates such vertices)");
  return Result();
}

// One index of an OBJ face corner ("7", "-1"): 1-based, negative counts from the end.
inline bool obj_index(const std::string& text, std::size_t count, std::size_t& index)
{
  if(text.empty()) return false;
  char* end = nullptr;
  const long long i = std::strtoll(text.c_str(), &end, 10);
  if(*end != '\0' || i == 0) return false;
  const long long k = i > 0 ? i - 1 : (long long)(count) + i;
  if(k < 0 || k >= (long long)(count)) return false;
  index = std::size_t(k);
  return true;
}

} // namespace internal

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
  if(Result c = internal::check_polygon_soup(filename, points, polygons); !c) return c;
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, polygons, mesh);
  return Result();
}

/// \ingroup PkgMeshParameterizationIO
/// Reads the OBJ file `filename` with its texture coordinates: the mesh (`v` and `f` lines, as
/// `read_mesh()` reads it, with the same statuses) into `mesh`, and the uv of every face corner
/// (`vt` lines, named by `f v/vt` or `f v/vt/vn`) into `corner_uv`, so that a layout made by any
/// tool (this package's `unwrap`, Blender, xatlas, ...) can be judged with `check_uv_validity()`
/// and `distortion_metrics()`. A vertex may have several uv (a seam): the corners keep them
/// apart, and the mesh stays connected across the seam.
///
/// \tparam CornerUvMap a halfedge property map of `mesh` with a 2D point value type (a
///   `Corner_uv_map`: the uv of the corner of `face(h)` at `target(h)`); it is written after
///   the mesh is built, so it must be valid for the halfedges added to `mesh` (a
///   `CGAL::Surface_mesh` property map created before the call is)
/// \param filename an OBJ file
/// \param mesh an empty mesh with `CGAL::Euler` operations; on failure it is left empty
/// \param corner_uv receives the uv of every corner
/// \return `Status::Unreadable_input` (no such file, a malformed line, a bad index, a corner
///   without texture coordinates, `mesh` not empty), the statuses of `read_mesh()`, or success.
template <typename PolygonMesh, typename CornerUvMap>
Result read_obj_with_uv(const std::string& filename, PolygonMesh& mesh, CornerUvMap corner_uv)
{
  using Point = typename boost::property_traits<
    typename boost::property_map<PolygonMesh, CGAL::vertex_point_t>::type>::value_type;
  using Uv_point = typename boost::property_traits<CornerUvMap>::value_type;
  if(!CGAL::is_empty(mesh))
    return Result(Status::Unreadable_input, "read_obj_with_uv() needs an empty mesh");
  std::ifstream in(filename);
  if(!in) return Result(Status::Unreadable_input, "cannot open '" + filename + "'");
  std::vector<Point> points;
  std::vector<std::array<double, 2>> texture;
  std::vector<std::vector<std::size_t>> polygons, polygon_uv;
  std::string line;
  std::size_t line_number = 0;
  auto bad = [&](const std::string& why) {
    return Result(Status::Unreadable_input,
                  "'" + filename + "' line " + std::to_string(line_number) + ": " + why);
  };
  while(std::getline(in, line)) {
    ++line_number;
    if(!line.empty() && line.back() == '\r') line.pop_back(); // a file written on Windows
    std::istringstream ls(line);
    std::string key;
    if(!(ls >> key) || key[0] == '#') continue;
    if(key == "v") {
      double x, y, z;
      if(!(ls >> x >> y >> z)) return bad("a vertex needs three coordinates");
      points.emplace_back(x, y, z);
    } else if(key == "vt") {
      double u, v;
      if(!(ls >> u >> v)) return bad("a texture coordinate needs two values");
      texture.push_back({u, v});
    } else if(key == "f") {
      std::vector<std::size_t> poly, poly_uv;
      std::string corner;
      while(ls >> corner) {
        const std::size_t slash = corner.find('/');
        std::size_t vi = 0, ti = 0;
        if(!internal::obj_index(corner.substr(0, slash), points.size(), vi))
          return bad("bad vertex index '" + corner + "'");
        const std::string t = slash == std::string::npos ? std::string()
                                                         : corner.substr(slash + 1, corner.find('/', slash + 1) - slash - 1);
        if(t.empty()) return bad("a face corner has no texture coordinate ('f v/vt' expected)");
        if(!internal::obj_index(t, texture.size(), ti)) return bad("bad texture index '" + corner + "'");
        poly.push_back(vi);
        poly_uv.push_back(ti);
      }
      polygons.push_back(std::move(poly));
      polygon_uv.push_back(std::move(poly_uv));
    }
  }
  if(in.bad()) return Result(Status::Unreadable_input, "cannot read '" + filename + "'");
  if(Result c = internal::check_polygon_soup(filename, points, polygons); !c) return c;

  // Build the mesh face by face, so that each corner of each polygon finds its halfedge.
  using GTr = boost::graph_traits<PolygonMesh>;
  auto vpm = get(CGAL::vertex_point, mesh);
  std::vector<typename GTr::vertex_descriptor> vertex_of(points.size());
  for(std::size_t i = 0; i < points.size(); ++i) {
    vertex_of[i] = add_vertex(mesh);
    put(vpm, vertex_of[i], points[i]);
  }
  std::vector<typename GTr::vertex_descriptor> corners;
  for(std::size_t i = 0; i < polygons.size(); ++i) {
    corners.clear();
    for(std::size_t k : polygons[i]) corners.push_back(vertex_of[k]);
    const auto f = CGAL::Euler::add_face(corners, mesh);
    if(f == GTr::null_face()) { // cannot happen after the soup checks; never leave half a mesh
      clear(mesh);
      return Result(Status::Non_manifold_vertex, "'" + filename + "' is not a valid polygon mesh");
    }
    for(auto h : CGAL::halfedges_around_face(halfedge(f, mesh), mesh)) {
      const std::size_t k = std::size_t(std::find(corners.begin(), corners.end(), target(h, mesh)) - corners.begin());
      const auto& q = texture[polygon_uv[i][k]];
      put(corner_uv, h, Uv_point(q[0], q[1]));
    }
  }
  return Result();
}

} // namespace IO
} // namespace Mesh_parameterization
} // namespace CGAL

#endif
