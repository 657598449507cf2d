// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_ATLAS_INTERNAL_CHART_PIECES_H
#define CGAL_MESH_PARAMETERIZATION_ATLAS_INTERNAL_CHART_PIECES_H

// The charts of an atlas, each copied into a mesh of its own (a "piece"), so that every method
// of the package maps it as a disk. A piece knows, for each of its face halfedges, the corner of
// the input it stands for, as an index into the atlas's table of input corners: the pieces and
// all that maps them are then of one type, whatever the input mesh type, and compiled once.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/iterator.h>

#include <CGAL/Mesh_parameterization/internal/named_parameters_helpers.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

namespace CGAL {
namespace Mesh_parameterization {
namespace internal {

using Piece_kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Piece_mesh = CGAL::Surface_mesh<Piece_kernel::Point_3>;

constexpr std::size_t no_corner = std::numeric_limits<std::size_t>::max();

struct Chart_piece
{
  Piece_mesh mesh;
  // by halfedge index of `mesh`: the input corner, or no_corner for a border halfedge
  std::vector<std::size_t> corner;
  // the chart of the segmentation it comes from, and how many splits led to it
  std::size_t segmentation_chart = 0;
  std::size_t splits = 0;
  // the texel density of its chart relative to the others' (face_importance_map of compute_atlas())
  double importance = 1;
};

// Copies the faces of `g` into one piece per label (0..n-1; a face whose label is n or more is
// left out), each face with its corners' indices (`corner_of(h)` for a halfedge `h` of `g`).
// `false` if a face could not be added (the labels do not make manifold pieces).
template <typename G, typename VPM, typename LabelOf, typename CornerOf>
bool copy_into_pieces(const G& g, const VPM& vpm, std::size_t n, const LabelOf& label_of,
                      const CornerOf& corner_of, std::vector<Chart_piece>& pieces)
{
  using vertex_descriptor = typename boost::graph_traits<G>::vertex_descriptor;
  using Vertex = Piece_mesh::Vertex_index;
  const std::size_t first = pieces.size();
  pieces.resize(first + n);
  // a vertex is on several charts' borders: it gets a copy in each, found through the label
  // of the piece that copied it last (the faces are visited label by label)
  std::vector<std::vector<typename boost::graph_traits<G>::face_descriptor>> faces_of(n);
  for(auto f : faces(g)) {
    const std::size_t c = label_of(f);
    if(c < n) faces_of[c].push_back(f);
  }
  auto last_label = vertex_map<std::size_t>(g, std::numeric_limits<std::size_t>::max());
  auto copy_of = vertex_map<std::uint32_t>(g, 0);
  for(std::size_t c = 0; c < n; ++c) {
    Chart_piece& p = pieces[first + c];
    p.mesh.reserve(Piece_mesh::size_type(faces_of[c].size() + 2), Piece_mesh::size_type(3 * faces_of[c].size()),
                   Piece_mesh::size_type(faces_of[c].size()));
    const auto copy = [&](vertex_descriptor v) {
      if(get(last_label, v) != c) {
        put(last_label, v, c);
        const auto& q = get(vpm, v);
        put(copy_of, v, std::uint32_t(p.mesh.add_vertex(Piece_kernel::Point_3(
                                        CGAL::to_double(q.x()), CGAL::to_double(q.y()), CGAL::to_double(q.z())))));
      }
      return Vertex(get(copy_of, v));
    };
    // at most three edges a face, two halfedges an edge
    p.corner.assign(6 * faces_of[c].size(), no_corner);
    for(auto f : faces_of[c]) {
      const auto h0 = halfedge(f, g), h1 = next(h0, g), h2 = next(h1, g);
      const std::array<Vertex, 3> v{copy(target(h0, g)), copy(target(h1, g)), copy(target(h2, g))};
      const Piece_mesh::Face_index pf = p.mesh.add_face(v[0], v[1], v[2]);
      if(pf == Piece_mesh::null_face()) return false;
      const std::array<std::size_t, 3> corner{corner_of(h0), corner_of(h1), corner_of(h2)};
      for(auto h : CGAL::halfedges_around_face(p.mesh.halfedge(pf), p.mesh)) {
        const std::size_t k = p.mesh.target(h) == v[0] ? 0 : p.mesh.target(h) == v[1] ? 1 : 2;
        p.corner[std::size_t(h)] = corner[k];
      }
    }
    p.corner.resize(p.mesh.number_of_halfedges(), no_corner);
  }
  return true;
}

} // namespace internal
} // namespace Mesh_parameterization
} // namespace CGAL

#endif
