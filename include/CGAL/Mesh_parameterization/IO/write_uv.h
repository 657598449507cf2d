// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_IO_WRITE_UV_H
#define CGAL_MESH_PARAMETERIZATION_IO_WRITE_UV_H

/// \file write_uv.h
/// Writers for a uv map: a textured OBJ, and (from write_uv_svg.h) an SVG picture of the layout.

#include <CGAL/Mesh_parameterization/IO/mesh_repair_report.h>
#include <CGAL/Mesh_parameterization/IO/write_uv_svg.h>
#include <CGAL/Mesh_parameterization/concepts.h>
#include <CGAL/Mesh_parameterization/internal/corner_uv.h>
#include <CGAL/Mesh_parameterization/internal/named_parameters_helpers.h>

#include <CGAL/boost/graph/iterator.h>

#include <array>
#include <charconv>
#include <cstdio>
#include <string>
#include <string_view>
#include <vector>

namespace CGAL {
namespace Mesh_parameterization {
namespace IO {

namespace internal {

// Text written through a buffer with std::to_chars (shortest round-trip form of a double), to a
// C stream whose every failure, from the writes to the close, is remembered.
class Text_writer
{
public:
  explicit Text_writer(const std::string& filename) : file_(std::fopen(filename.c_str(), "wb")) { buffer_.reserve(capacity); }
  Text_writer(const Text_writer&) = delete;
  Text_writer& operator=(const Text_writer&) = delete;
  ~Text_writer() { if(file_ != nullptr) std::fclose(file_); }

  bool is_open() const { return file_ != nullptr; }
  void text(std::string_view s)
  {
    buffer_.append(s);
    if(buffer_.size() >= capacity) flush_buffer();
  }
  void character(char c) { buffer_.push_back(c); }
  template <typename Number>
  void number(Number x)
  {
    char digits[32];
    const auto end = std::to_chars(digits, digits + sizeof digits, x).ptr;
    buffer_.append(digits, std::size_t(end - digits));
  }
  void end_line()
  {
    buffer_.push_back('\n');
    if(buffer_.size() >= capacity) flush_buffer();
  }
  // writes what is left and closes the file; false if any write failed
  bool close()
  {
    if(file_ == nullptr) return false;
    flush_buffer();
    if(std::fflush(file_) != 0) failed_ = true;
    if(std::fclose(file_) != 0) failed_ = true;
    file_ = nullptr;
    return !failed_;
  }

private:
  static constexpr std::size_t capacity = std::size_t(1) << 16;
  void flush_buffer()
  {
    if(!buffer_.empty() && std::fwrite(buffer_.data(), 1, buffer_.size(), file_) != buffer_.size()) failed_ = true;
    buffer_.clear();
  }
  std::FILE* file_;
  std::string buffer_;
  bool failed_ = false;
};


// The vt and f lines of write_obj_with_uv() (and the material lines), once the v lines are
// written: `index` gives the number (from 1) of the v line of each vertex, of `number_of_v` lines.
template <typename TriangleMesh, typename UvMap, typename IndexMap>
bool write_obj_faces(Text_writer& out, const TriangleMesh& tm, const UvMap& uv, const IndexMap& index,
                     std::size_t number_of_v, const std::string& material_library, const std::string& material)
{
  // one vt per distinct (v line, uv): the vt of a v line are chained from its first, and the
  // corners of a vertex usually share one
  auto texture_index = Mesh_parameterization::internal::halfedge_map<std::size_t>(tm, 0);
  std::vector<std::size_t> first_vt(number_of_v, 0), next_vt(1, 0); // 0: none; vt are numbered from 1
  std::vector<std::array<double, 2>> vt_uv(1);
  for(auto f : faces(tm))
    for(auto h : CGAL::halfedges_around_face(halfedge(f, tm), tm)) {
      const std::array<double, 2> q = Mesh_parameterization::internal::corner_uv(tm, uv, h);
      std::size_t& first = first_vt[get(index, target(h, tm)) - 1];
      std::size_t t = first;
      while(t != 0 && vt_uv[t] != q) t = next_vt[t];
      if(t == 0) {
        t = vt_uv.size();
        vt_uv.push_back(q);
        next_vt.push_back(first);
        first = t;
        out.text("vt ");
        out.number(q[0]);
        out.character(' ');
        out.number(q[1]);
        out.end_line();
      }
      put(texture_index, h, t);
    }
  if(!material_library.empty()) {
    out.text("usemtl ");
    out.text(material);
    out.end_line();
  }
  for(auto f : faces(tm)) {
    out.character('f');
    for(auto h : CGAL::halfedges_around_face(halfedge(f, tm), tm)) {
      out.character(' ');
      out.number(get(index, target(h, tm)));
      out.character('/');
      out.number(get(texture_index, h));
    }
    out.end_line();
  }
  return out.close();
}

inline void write_obj_header(Text_writer& out, const std::string& material_library)
{
  out.text("# written by CGAL Mesh Parameterization\n");
  if(!material_library.empty()) {
    out.text("mtllib ");
    out.text(material_library);
    out.end_line();
  }
}

inline void write_obj_point(Text_writer& out, const std::array<double, 3>& p)
{
  out.text("v ");
  out.number(p[0]);
  out.character(' ');
  out.number(p[1]);
  out.character(' ');
  out.number(p[2]);
  out.end_line();
}

} // namespace internal

/// \ingroup PkgMeshParameterizationIO
/// Writes `tm` with its uv map to the OBJ file `filename`: `v` lines, `vt` lines and `f v/vt`
/// lines, and, if `material_library` is not empty, a `mtllib` line naming it and a `usemtl` line
/// for its material `material`. The uv map may be keyed by vertex or by face corner (a
/// `Corner_uv_map`): a vertex gets one `vt` line per distinct uv of its corners, so that a seam
/// splits the texture coordinates but not the vertex, and `read_obj_with_uv()` reads the same
/// mesh and corners back. Coordinates are written in the shortest form that reads back as the
/// same double (`std::to_chars`): exact. Returns `false` if the file cannot be opened or any
/// write, the final flush or the close fails (a full disk: the file is then incomplete).
template <Triangle_face_graph TriangleMesh, typename UvMap, typename VertexPointMap>
  requires Readable_uv_map<UvMap, TriangleMesh> && Vertex_point_map<VertexPointMap, TriangleMesh>
bool write_obj_with_uv(const std::string& filename, const TriangleMesh& tm, const UvMap& uv,
                       const VertexPointMap& vpm, const std::string& material_library = "",
                       const std::string& material = "checkerboard")
{
  internal::Text_writer out(filename);
  if(!out.is_open()) return false;
  internal::write_obj_header(out, material_library);
  auto index = Mesh_parameterization::internal::vertex_map<std::size_t>(tm, 0);
  std::size_t n = 0;
  for(auto v : vertices(tm)) {
    put(index, v, ++n);
    internal::write_obj_point(out, Mesh_parameterization::internal::to_array(get(vpm, v)));
  }
  return internal::write_obj_faces(out, tm, uv, index, n, material_library, material);
}

/// \ingroup PkgMeshParameterizationIO
/// Writes `tm`, read from a file by `read_and_repair_mesh()`, with its uv map to the OBJ file
/// `filename` as the other overload does, but with the file's own points as the `v` lines, all of
/// them and in the file's order (`report.file_points`), each corner naming the point of the file
/// of its vertex (`report.file_vertex`): the vertices of the file keep their numbers, whatever
/// the repair merged, left out or copied. Returns `false` also when `report.file_vertex` does not
/// have one entry per vertex of `tm` (nothing is then written).
template <Triangle_face_graph TriangleMesh, typename UvMap>
  requires Readable_uv_map<UvMap, TriangleMesh>
bool write_obj_with_uv(const std::string& filename, const TriangleMesh& tm, const UvMap& uv,
                       const Mesh_repair_report& report, const std::string& material_library = "",
                       const std::string& material = "checkerboard")
{
  if(report.file_vertex.size() != std::size_t(num_vertices(tm))) return false;
  for(const std::size_t i : report.file_vertex)
    if(i >= report.file_points.size()) return false;
  internal::Text_writer out(filename);
  if(!out.is_open()) return false;
  internal::write_obj_header(out, material_library);
  for(const auto& p : report.file_points) internal::write_obj_point(out, p);
  auto index = Mesh_parameterization::internal::vertex_map<std::size_t>(tm, 0);
  std::size_t k = 0;
  for(auto v : vertices(tm)) put(index, v, report.file_vertex[k++] + 1);
  return internal::write_obj_faces(out, tm, uv, index, report.file_points.size(), material_library, material);
}

} // namespace IO
} // namespace Mesh_parameterization
} // namespace CGAL

#endif
