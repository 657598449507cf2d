// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_IO_MESH_REPAIR_REPORT_H
#define CGAL_MESH_PARAMETERIZATION_IO_MESH_REPAIR_REPORT_H

/// \file mesh_repair_report.h
/// What `read_and_repair_mesh()` changed to make a mesh of a file, and where each vertex of the
/// mesh is in the file (so that `write_obj_with_uv()` can write the file's vertices in their order).

#include <array>
#include <cstddef>
#include <string>
#include <vector>

namespace CGAL {
namespace Mesh_parameterization {
namespace IO {

/// \ingroup PkgMeshParameterizationIO
/// What `read_and_repair_mesh()` changed in the polygon soup of a file to make an oriented
/// manifold mesh of it, and which point of the file each vertex of the mesh is.
struct Mesh_repair_report
{
  /// points of the file with the coordinates of an earlier point, merged into it
  std::size_t merged_points = 0;
  /// points of the file on no face, left out of the mesh
  std::size_t unused_points = 0;
  /// faces removed: those with fewer than three distinct points once equal points are merged
  /// (or with a repeated vertex), and those that repeat another face
  std::size_t removed_faces = 0;
  /// faces whose orientation was reversed so that every two neighbours agree
  std::size_t reversed_faces = 0;
  /// vertices added as copies of a point where the faces around it do not form one manifold
  /// fan, or along an edge of more than two faces, or to cut a surface that cannot be oriented
  std::size_t duplicated_vertices = 0;
  /// the points of the file, in its order
  std::vector<std::array<double, 3>> file_points;
  /// for each vertex of the mesh, in the order of `vertices(mesh)`, the index (0-based) of its
  /// point in `file_points`; the copies of a point all have the point's index
  std::vector<std::size_t> file_vertex;

  /// whether anything was changed (the mesh is then not what `read_mesh()` would read, were it
  /// to accept the file)
  bool changed() const
  {
    return merged_points + unused_points + removed_faces + reversed_faces + duplicated_vertices > 0;
  }

  /// what was changed, in words: "merged 2 points, reversed 14 faces", or "nothing to repair"
  std::string summary() const
  {
    std::string s;
    auto add = [&s](std::size_t n, const char* what, const char* one, const char* many) {
      if(n == 0) return;
      s += (s.empty() ? "" : ", ") + std::string(what) + " " + std::to_string(n) + " " + (n == 1 ? one : many);
    };
    add(merged_points, "merged", "point", "points");
    add(unused_points, "left out", "unused point", "unused points");
    add(removed_faces, "removed", "face", "faces");
    add(reversed_faces, "reversed", "face", "faces");
    add(duplicated_vertices, "duplicated", "vertex", "vertices");
    return s.empty() ? "nothing to repair" : s;
  }
};

} // namespace IO
} // namespace Mesh_parameterization
} // namespace CGAL

#endif
