// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_IO_READ_AND_REPAIR_MESH_H
#define CGAL_MESH_PARAMETERIZATION_IO_READ_AND_REPAIR_MESH_H

/// \file read_and_repair_mesh.h
/// Reads a mesh file as `read_mesh()` does, but repairs what `read_mesh()` refuses (duplicated
/// points, degenerate and repeated faces, inconsistent orientation, non-manifold edges and
/// vertices) with CGAL's Polygon_mesh_processing, and reports what it changed.

#include <CGAL/Mesh_parameterization/IO/mesh_repair_report.h>
#include <CGAL/Mesh_parameterization/IO/read_mesh.h>
#include <CGAL/Mesh_parameterization/result.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>

#include <cstddef>
#include <map>
#include <new>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Mesh_parameterization {
namespace IO {

namespace internal {

// Counts the faces that orient_polygon_soup() reverses (a face reversed twice is not) and keeps,
// for each point it adds, the point it copies.
struct Repair_orientation_visitor : CGAL::Polygon_mesh_processing::Default_orientation_visitor
{
  std::vector<char>* reversed = nullptr;
  std::vector<std::pair<std::size_t, std::size_t>>* copies = nullptr; // (original, copy)
  void polygon_orientation_reversed(std::size_t f) { (*reversed)[f] ^= 1; }
  void duplicated_vertex(std::size_t original, std::size_t copy) { copies->emplace_back(original, copy); }
};

} // namespace internal

/// \ingroup PkgMeshParameterizationIO
/// Reads the mesh file `filename` into `mesh` as `read_mesh()` does (same formats, same statuses
/// for a file that cannot be read), and repairs the file's polygon soup before the mesh is built,
/// if `read_mesh()` would refuse it (a soup that `read_mesh()` takes is not touched): with CGAL's `Polygon_mesh_processing::repair_polygon_soup()`
/// (points with equal coordinates merged, faces with fewer than three distinct points and repeated
/// faces removed, unused points left out), then `Polygon_mesh_processing::orient_polygon_soup()`
/// (faces reversed so that neighbours agree; points copied where the faces around them form
/// several fans or meet along an edge of three faces or more, and to cut a surface that cannot be
/// oriented). Several components stay in one mesh. What was changed, and the point of the file
/// that each vertex of `mesh` is, go to `report`; `write_obj_with_uv()` takes the report to write
/// the file's points in the file's order. A file that `read_mesh()` accepts gives the same mesh
/// (vertices and faces in the file's order) and a report where `changed()` is `false`.
///
/// \return the statuses of `read_mesh()` for a file that cannot be read (`Status::Unreadable_input`,
///   `Status::Non_finite_coordinates`), `Status::Empty_mesh` if no face is left, and otherwise
///   success (or, should the repaired soup still not be an oriented manifold mesh, the status that
///   `read_mesh()` gives such a soup). On failure, `mesh` is left empty.
template <typename PolygonMesh>
Outcome read_and_repair_mesh(const std::string& filename, PolygonMesh& mesh, Mesh_repair_report& report)
{
  namespace PMP = CGAL::Polygon_mesh_processing;
  using Point = CGAL::Exact_predicates_inexact_constructions_kernel::Point_3;
  clear(mesh);
  report = Mesh_repair_report();
  try {
    internal::Polygon_soup soup;
    if(internal::Read_result r = internal::read_polygon_soup(filename, soup); !r) return r;
    report.file_points = soup.points;
    // a soup that read_mesh() takes is not touched (a repair would merge the points that such a
    // file has apart on purpose, as the two copies of a vertex where two fans meet)
    if(internal::Soup_edges edges; internal::check_polygon_soup(filename, soup, edges)) {
      internal::build_polygon_mesh(soup, edges, mesh);
      report.file_vertex.resize(soup.points.size());
      for(std::size_t i = 0; i < soup.points.size(); ++i) report.file_vertex[i] = i;
      return Outcome();
    }

    // the first point of the file at each position; the points on no face
    std::map<std::array<double, 3>, std::size_t> first_at;
    for(std::size_t i = 0; i < soup.points.size(); ++i)
      if(!first_at.emplace(soup.points[i], i).second) ++report.merged_points;
    std::vector<char> used(soup.points.size(), 0);
    for(const std::size_t c : soup.corners) used[c] = 1;
    for(const char u : used) report.unused_points += u == 0;

    std::vector<Point> points;
    points.reserve(soup.points.size());
    for(const auto& p : soup.points) points.emplace_back(p[0], p[1], p[2]);
    std::vector<std::vector<std::size_t>> polygons(soup.number_of_faces());
    for(std::size_t f = 0; f < polygons.size(); ++f)
      polygons[f].assign(soup.corners.begin() + std::ptrdiff_t(soup.face_start[f]),
                         soup.corners.begin() + std::ptrdiff_t(soup.face_start[f + 1]));
    const std::size_t file_faces = polygons.size();
    soup = internal::Polygon_soup();

    PMP::repair_polygon_soup(points, polygons);
    report.removed_faces = file_faces > polygons.size() ? file_faces - polygons.size() : 0;
    if(polygons.empty()) return Outcome(Status::Empty_mesh, "'" + filename + "': no face is left once repaired");
    const std::size_t repaired_points = points.size();
    std::vector<char> reversed(polygons.size(), 0);
    std::vector<std::pair<std::size_t, std::size_t>> copies;
    internal::Repair_orientation_visitor visitor;
    visitor.reversed = &reversed;
    visitor.copies = &copies;
    PMP::orient_polygon_soup(points, polygons, CGAL::parameters::visitor(visitor));
    for(const char r : reversed) report.reversed_faces += r != 0;
    report.duplicated_vertices = points.size() - repaired_points;

    // each point of the repaired soup is a point of the file: its first at that position, or
    // for a copy, the point of the file of what it copies
    report.file_vertex.assign(points.size(), 0);
    for(std::size_t i = 0; i < repaired_points; ++i)
      report.file_vertex[i] = first_at.at({points[i].x(), points[i].y(), points[i].z()});
    for(const auto& [original, copy] : copies) report.file_vertex[copy] = report.file_vertex[original];

    soup.points.reserve(points.size());
    for(const Point& p : points) soup.points.push_back({p.x(), p.y(), p.z()});
    for(std::size_t f = 0; f < polygons.size(); ++f) {
      soup.corners.insert(soup.corners.end(), polygons[f].begin(), polygons[f].end());
      soup.end_face(f + 1);
    }
    internal::Soup_edges edges;
    if(internal::Read_result r = internal::check_polygon_soup(filename + " (repaired)", soup, edges); !r) {
      report.file_vertex.clear();
      return r;
    }
    internal::build_polygon_mesh(soup, edges, mesh);
    return Outcome();
  } catch(const std::bad_alloc&) {
    clear(mesh);
    return internal::out_of_memory(filename);
  }
}

} // namespace IO
} // namespace Mesh_parameterization
} // namespace CGAL

#endif
