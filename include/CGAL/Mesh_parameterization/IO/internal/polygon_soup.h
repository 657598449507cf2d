// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_IO_INTERNAL_POLYGON_SOUP_H
#define CGAL_MESH_PARAMETERIZATION_IO_INTERNAL_POLYGON_SOUP_H

// The polygon soup that every reader fills, the checks that say why a soup is not an oriented
// manifold polygon mesh, and the construction of the mesh from a soup that passed them.

#include <CGAL/Mesh_parameterization/result.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/properties.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Mesh_parameterization {
namespace IO {
namespace internal {

// What the readers return (the common part of a result: status and message).
using Read_result = Outcome;

// The points and the faces of a file, and where each face is in the file, for the messages.
struct Polygon_soup
{
  std::vector<std::array<double, 3>> points;
  std::vector<std::size_t> corners;           // the vertex of every face corner, face after face
  std::vector<std::size_t> face_start{0};     // face f has the corners [face_start[f], face_start[f + 1])
  std::vector<std::size_t> face_where;        // line number (text) or byte offset (binary) of face f
  bool binary = false;

  std::size_t number_of_faces() const { return face_start.size() - 1; }
  std::size_t degree(std::size_t f) const { return face_start[f + 1] - face_start[f]; }
  void end_face(std::size_t where)
  {
    face_start.push_back(corners.size());
    face_where.push_back(where);
  }
  // "line 12" or "face 3 (byte 96)", for a message
  std::string where(std::size_t f) const
  {
    return binary ? "face " + std::to_string(f) + " (byte " + std::to_string(face_where[f]) + ")"
                  : "line " + std::to_string(face_where[f]);
  }
};

inline Read_result soup_error(Status s, const std::string& filename, const std::string& where,
                              const std::string& why)
{
  return Read_result(s, "'" + filename + "' " + where + ": " + why);
}

// How the corners of a soup that passed check_polygon_soup() pair into edges: the directed edge
// from corner k to the next corner of its face is the halfedge of edge `edge[k]` when `first[k]`,
// its opposite otherwise; an edge with one use has a border halfedge.
struct Soup_edges
{
  std::vector<std::size_t> next;   // the next corner of the same face
  std::vector<std::size_t> edge;
  std::vector<unsigned char> first;
  std::vector<unsigned char> border; // per edge: used by one face only
  std::size_t number_of_edges = 0;
};

// The root of corner k in the union-find of corners around their vertex.
inline std::size_t fan_root(std::vector<std::size_t>& parent, std::size_t k)
{
  while(parent[k] != k) {
    parent[k] = parent[parent[k]];
    k = parent[k];
  }
  return k;
}

// Why the soup is not a valid oriented manifold polygon mesh, or success with its edges. Each test
// is O(n log n) in the number of corners: a face's repeated vertex is found by sorting its
// vertices, edges by bucketing the corners by their smaller vertex, fans by a union-find of the
// corners around each vertex.
inline Read_result check_polygon_soup(const std::string& filename, const Polygon_soup& soup,
                                      Soup_edges& edges)
{
  const std::size_t n_faces = soup.number_of_faces(), n_points = soup.points.size();
  const std::vector<std::size_t>& corners = soup.corners;
  if(n_faces == 0) return Read_result(Status::Empty_mesh, "'" + filename + "' has no face");
  std::vector<std::size_t> sorted;
  for(std::size_t f = 0; f < n_faces; ++f) {
    const std::size_t b = soup.face_start[f], e = soup.face_start[f + 1];
    if(e - b < 3)
      return soup_error(Status::Unreadable_input, filename, soup.where(f), "a face with fewer than 3 vertices");
    for(std::size_t k = b; k < e; ++k)
      if(corners[k] >= n_points)
        return soup_error(Status::Unreadable_input, filename, soup.where(f),
                          "vertex index " + std::to_string(corners[k]) + " (counted from 0) is out of range (" +
                            std::to_string(n_points) + " vertices)");
    std::size_t repeated = n_points;
    if(e - b == 3) { // most faces: no sort
      if(corners[b] == corners[b + 1] || corners[b] == corners[b + 2]) repeated = corners[b];
      else if(corners[b + 1] == corners[b + 2]) repeated = corners[b + 1];
    } else {
      sorted.assign(corners.begin() + std::ptrdiff_t(b), corners.begin() + std::ptrdiff_t(e));
      std::sort(sorted.begin(), sorted.end());
      const auto twice = std::adjacent_find(sorted.begin(), sorted.end());
      if(twice != sorted.end()) repeated = *twice;
    }
    if(repeated != n_points)
      return soup_error(Status::Degenerate_face, filename, soup.where(f),
                        "a face has a repeated vertex (" + std::to_string(repeated) + ", counted from 0)");
  }

  const std::size_t n_corners = corners.size();
  edges.next.resize(n_corners);
  for(std::size_t f = 0; f < n_faces; ++f) {
    const std::size_t b = soup.face_start[f], e = soup.face_start[f + 1];
    for(std::size_t k = b; k < e; ++k) edges.next[k] = k + 1 < e ? k + 1 : b;
  }
  auto face_of = [&](std::size_t k) { // for the messages only
    return std::size_t(std::upper_bound(soup.face_start.begin(), soup.face_start.end(), k) - soup.face_start.begin()) - 1;
  };
  // the directed edge of every corner, bucketed by its smaller vertex, then sorted by the larger
  struct Use
  {
    std::size_t hi, corner;
    bool operator<(const Use& o) const { return hi != o.hi ? hi < o.hi : corner < o.corner; }
  };
  std::vector<std::size_t> bucket_start(n_points + 1, 0);
  for(std::size_t k = 0; k < n_corners; ++k) ++bucket_start[std::min(corners[k], corners[edges.next[k]]) + 1];
  for(std::size_t v = 0; v < n_points; ++v) bucket_start[v + 1] += bucket_start[v];
  std::vector<Use> uses(n_corners);
  {
    std::vector<std::size_t> fill(bucket_start.begin(), bucket_start.end() - 1);
    for(std::size_t k = 0; k < n_corners; ++k) {
      const std::size_t a = corners[k], b = corners[edges.next[k]];
      uses[fill[std::min(a, b)]++] = Use{std::max(a, b), k};
    }
  }
  for(std::size_t v = 0; v < n_points; ++v)
    std::sort(uses.begin() + std::ptrdiff_t(bucket_start[v]), uses.begin() + std::ptrdiff_t(bucket_start[v + 1]));

  edges.edge.resize(n_corners);
  edges.first.assign(n_corners, 0);
  edges.border.clear();
  std::vector<std::size_t> parent(n_corners);
  for(std::size_t k = 0; k < n_corners; ++k) parent[k] = k;
  std::size_t misoriented = n_corners, misoriented_other = n_corners; // an edge run twice in one direction
  for(std::size_t v = 0; v < n_points; ++v) {
    const std::size_t bucket_end = bucket_start[v + 1];
    for(std::size_t i = bucket_start[v], j = i; i < bucket_end; i = j) {
      while(j < bucket_end && uses[j].hi == uses[i].hi) ++j;
      const std::size_t a = uses[i].corner;
      if(j - i > 2) {
        std::string lines;
        for(std::size_t u = i; u < j && u < i + 4; ++u) lines += (u > i ? ", " : "") + soup.where(face_of(uses[u].corner));
        return Read_result(Status::Non_manifold_edge,
                           "'" + filename + "' has an edge shared by " + std::to_string(j - i) +
                             " faces (non-manifold), between the vertices " + std::to_string(v) + " and " +
                             std::to_string(uses[i].hi) + " (counted from 0) of the faces of " + lines +
                             (j - i > 4 ? ", ..." : "") +
                             "; repair it first (CGAL::Polygon_mesh_processing::repair_polygon_soup)");
      }
      const std::size_t e = edges.border.size();
      edges.border.push_back(j - i == 1);
      edges.edge[a] = e;
      edges.first[a] = 1;
      if(j - i == 2) {
        const std::size_t b = uses[i + 1].corner;
        edges.edge[b] = e;
        if(corners[a] == corners[b]) {
          if(misoriented == n_corners) { misoriented = a; misoriented_other = b; }
        } else { // a runs x -> y and b runs y -> x: the corners of both faces at x, and at y, are in one fan
          parent[fan_root(parent, a)] = fan_root(parent, edges.next[b]);
          parent[fan_root(parent, b)] = fan_root(parent, edges.next[a]);
        }
      }
    }
  }
  edges.number_of_edges = edges.border.size();
  if(misoriented != n_corners) {
    const std::size_t x = corners[misoriented], y = corners[edges.next[misoriented]];
    return Read_result(Status::Not_oriented,
                       "'" + filename + "' has faces that are not consistently oriented (or the surface is not "
                       "orientable): the faces of " + soup.where(face_of(misoriented)) + " and " +
                         soup.where(face_of(misoriented_other)) + " run along the edge between the vertices " +
                         std::to_string(std::min(x, y)) + " and " + std::to_string(std::max(x, y)) +
                         " (counted from 0) in the same direction; reorient it first "
                         "(CGAL::Polygon_mesh_processing::orient_polygon_soup)");
  }
  // a vertex is manifold when its corners form one fan
  std::vector<std::size_t> fan_of_vertex(n_points, n_corners);
  for(std::size_t k = 0; k < n_corners; ++k) {
    const std::size_t r = fan_root(parent, k), v = corners[k];
    if(fan_of_vertex[v] == n_corners) fan_of_vertex[v] = r;
    else if(fan_of_vertex[v] != r)
      return Read_result(Status::Non_manifold_vertex,
                         "'" + filename + "' has a vertex where several fans of faces meet (non-manifold): the vertex " +
                           std::to_string(v) + " (counted from 0) of the faces of " + soup.where(face_of(fan_of_vertex[v])) +
                           " and " + soup.where(face_of(k)) +
                           "; split it first (CGAL::Polygon_mesh_processing::orient_polygon_soup duplicates such vertices)");
  }
  return Read_result();
}

// Builds `mesh` (empty) from a soup that passed check_polygon_soup(), with the halfedge
// operations of a MutableFaceGraph: each edge is created once with its two halfedges and linked
// directly, without the search for existing halfedges that CGAL::Euler::add_face() makes for every
// face. The faces and vertices come in the order of the file; halfedge(f) ends at the first corner
// of f and halfedge(v) is the border halfedge that ends at v or, for an inner vertex, the one of its
// last face, as CGAL::Euler::add_face() makes them. If `corner_halfedge` is given, it receives for every
// corner the halfedge of its face that ends at it.
template <typename PolygonMesh>
void build_polygon_mesh(const Polygon_soup& soup, const Soup_edges& edges, PolygonMesh& mesh,
                        std::vector<typename boost::graph_traits<PolygonMesh>::halfedge_descriptor>* corner_halfedge = nullptr)
{
  using GT = boost::graph_traits<PolygonMesh>;
  using vertex_descriptor = typename GT::vertex_descriptor;
  using halfedge_descriptor = typename GT::halfedge_descriptor;
  using Point = typename boost::property_traits<
    typename boost::property_map<PolygonMesh, CGAL::vertex_point_t>::type>::value_type;

  const std::size_t n_corners = soup.corners.size();
  reserve(mesh, typename GT::vertices_size_type(soup.points.size()),
          typename GT::edges_size_type(edges.number_of_edges), typename GT::faces_size_type(soup.number_of_faces()));
  auto vpm = get(CGAL::vertex_point, mesh);
  std::vector<vertex_descriptor> vertex_of(soup.points.size());
  for(std::size_t i = 0; i < soup.points.size(); ++i) {
    vertex_of[i] = add_vertex(mesh);
    const auto& p = soup.points[i];
    put(vpm, vertex_of[i], Point(p[0], p[1], p[2]));
  }
  // the edges in the order of their first use, along the first face that has them: the order in
  // which CGAL::Euler::add_face() creates them, so that the mesh is, index for index, the one of
  // CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh() (methods that take the first
  // border halfedge, for one, give the same map)
  std::vector<halfedge_descriptor> edge_halfedge(edges.number_of_edges);
  for(std::size_t k = 0; k < n_corners; ++k)
    if(edges.first[k]) edge_halfedge[edges.edge[k]] = halfedge(add_edge(mesh), mesh);
  // out[k]: the halfedge from corner k to the next corner of its face
  std::vector<halfedge_descriptor> out(n_corners);
  for(std::size_t k = 0; k < n_corners; ++k) {
    const halfedge_descriptor h = edge_halfedge[edges.edge[k]];
    out[k] = edges.first[k] ? h : opposite(h, mesh);
    set_target(out[k], vertex_of[soup.corners[edges.next[k]]], mesh);
    set_halfedge(vertex_of[soup.corners[edges.next[k]]], out[k], mesh);
  }
  for(std::size_t f = 0; f < soup.number_of_faces(); ++f) {
    const auto fd = add_face(mesh);
    const std::size_t b = soup.face_start[f], e = soup.face_start[f + 1];
    for(std::size_t k = b; k < e; ++k) {
      set_face(out[k], fd, mesh);
      set_next(out[k], out[edges.next[k]], mesh);
    }
    set_halfedge(fd, out[e - 1], mesh);
  }
  // border halfedges: the opposite of a corner's halfedge on an edge of one face; a border vertex
  // has one leaving and one arriving (its corners form one open fan), and keeps the arriving one
  std::vector<halfedge_descriptor> border_leaving(soup.points.size(), GT::null_halfedge());
  std::vector<std::size_t> border_corners;
  for(std::size_t k = 0; k < n_corners; ++k)
    if(edges.border[edges.edge[k]]) {
      const halfedge_descriptor b = opposite(out[k], mesh);
      set_target(b, vertex_of[soup.corners[k]], mesh);
      set_face(b, GT::null_face(), mesh);
      set_halfedge(vertex_of[soup.corners[k]], b, mesh);
      border_leaving[soup.corners[edges.next[k]]] = b;
      border_corners.push_back(k);
    }
  for(std::size_t k : border_corners)
    set_next(opposite(out[k], mesh), border_leaving[soup.corners[k]], mesh);
  if(corner_halfedge != nullptr) {
    corner_halfedge->resize(n_corners);
    for(std::size_t k = 0; k < n_corners; ++k) (*corner_halfedge)[edges.next[k]] = out[k];
  }
}

} // namespace internal
} // namespace IO
} // namespace Mesh_parameterization
} // namespace CGAL

#endif
