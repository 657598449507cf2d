// A minimal indexed halfedge mesh with its own boost::graph_traits, written for the genericity
// test: the package must run on any model of the BGL halfedge interface, not only on the mesh
// types that CGAL ships. Halfedges 2e and 2e+1 are the two halves of edge e.
#ifndef MP_TEST_CUSTOM_MESH_H
#define MP_TEST_CUSTOM_MESH_H

#include "test_utils.h"

#include <CGAL/Iterator_range.h>
#include <CGAL/boost/graph/properties.h>
#include <boost/graph/graph_traits.hpp>
#include <boost/iterator/counting_iterator.hpp>

#include <array>
#include <cstddef>
#include <functional>
#include <map>
#include <utility>
#include <vector>

namespace mp_test {
namespace custom {

// A typed index: vertices, halfedges, edges and faces get distinct types, so that overloads such
// as halfedge(v, m) and halfedge(f, m) can be told apart. -1 is the null descriptor.
template <int Tag>
struct Index
{
  int i = -1;
  Index() = default;
  explicit Index(int j) : i(j) {}
  Index& operator++() { ++i; return *this; }
  friend bool operator==(Index a, Index b) { return a.i == b.i; }
  friend bool operator!=(Index a, Index b) { return a.i != b.i; }
  friend bool operator<(Index a, Index b) { return a.i < b.i; }
};
using Vertex = Index<0>;
using Halfedge = Index<1>;
using Edge = Index<2>;
using Face = Index<3>;

struct Mesh
{
  std::vector<Point_3> points;
  std::vector<int> vertex_halfedge;  // per vertex: a halfedge whose target it is (a border one if any)
  std::vector<int> face_halfedge;    // per face: one of its halfedges
  std::vector<int> next, prev, opposite, target, face; // per halfedge; face -1 on the border

  // Builds the mesh of a manifold, consistently oriented polygon soup (a face list).
  Mesh(std::vector<Point_3> pts, const std::vector<std::vector<int>>& polygons)
    : points(std::move(pts)), vertex_halfedge(points.size(), -1)
  {
    std::map<std::pair<int, int>, int> directed; // (source, target) -> halfedge
    auto find_or_add = [&](int s, int t) {
      if(auto it = directed.find({s, t}); it != directed.end()) return it->second;
      const int h = int(target.size());
      for(int k = 0; k < 2; ++k) {
        next.push_back(-1); prev.push_back(-1); face.push_back(-1);
        opposite.push_back(h + 1 - k);
      }
      target.push_back(t);
      target.push_back(s);
      directed[{s, t}] = h;
      directed[{t, s}] = h + 1;
      return h;
    };
    for(const auto& p : polygons) {
      const int f = int(face_halfedge.size()), n = int(p.size());
      std::vector<int> hs;
      for(int k = 0; k < n; ++k) hs.push_back(find_or_add(p[k], p[(k + 1) % n]));
      for(int k = 0; k < n; ++k) {
        next[hs[k]] = hs[(k + 1) % n];
        prev[hs[(k + 1) % n]] = hs[k];
        face[hs[k]] = f;
        vertex_halfedge[target[hs[k]]] = hs[k];
      }
      face_halfedge.push_back(hs[0]);
    }
    // border halfedges: the border halfedge leaving b follows the one arriving at b
    std::vector<int> border_out(points.size(), -1);
    for(int h = 0; h < int(target.size()); ++h)
      if(face[h] < 0) border_out[target[opposite[h]]] = h;
    for(int h = 0; h < int(target.size()); ++h)
      if(face[h] < 0) {
        next[h] = border_out[target[h]];
        prev[next[h]] = h;
        vertex_halfedge[target[h]] = h;
      }
  }
};

// BGL free functions, found by argument-dependent lookup.
inline Halfedge halfedge(Vertex v, const Mesh& m) { return Halfedge(m.vertex_halfedge[v.i]); }
inline Halfedge halfedge(Face f, const Mesh& m) { return Halfedge(m.face_halfedge[f.i]); }
inline Halfedge halfedge(Edge e, const Mesh&) { return Halfedge(2 * e.i); }
inline Edge edge(Halfedge h, const Mesh&) { return Edge(h.i / 2); }
inline Halfedge next(Halfedge h, const Mesh& m) { return Halfedge(m.next[h.i]); }
inline Halfedge prev(Halfedge h, const Mesh& m) { return Halfedge(m.prev[h.i]); }
inline Halfedge opposite(Halfedge h, const Mesh& m) { return Halfedge(m.opposite[h.i]); }
inline Vertex target(Halfedge h, const Mesh& m) { return Vertex(m.target[h.i]); }
inline Vertex source(Halfedge h, const Mesh& m) { return Vertex(m.target[m.opposite[h.i]]); }
inline Vertex source(Edge e, const Mesh& m) { return source(halfedge(e, m), m); }
inline Vertex target(Edge e, const Mesh& m) { return target(halfedge(e, m), m); }
inline Face face(Halfedge h, const Mesh& m) { return Face(m.face[h.i]); }
inline std::size_t num_vertices(const Mesh& m) { return m.points.size(); }
inline std::size_t num_faces(const Mesh& m) { return m.face_halfedge.size(); }
inline std::size_t num_halfedges(const Mesh& m) { return m.target.size(); }
inline std::size_t num_edges(const Mesh& m) { return m.target.size() / 2; }

template <typename D>
using Iterator = boost::counting_iterator<D, std::forward_iterator_tag, std::ptrdiff_t>;
template <typename D>
CGAL::Iterator_range<Iterator<D>> range(std::size_t n)
{
  return CGAL::make_range(Iterator<D>(D(0)), Iterator<D>(D(int(n))));
}
inline auto vertices(const Mesh& m) { return range<Vertex>(num_vertices(m)); }
inline auto faces(const Mesh& m) { return range<Face>(num_faces(m)); }
inline auto halfedges(const Mesh& m) { return range<Halfedge>(num_halfedges(m)); }
inline auto edges(const Mesh& m) { return range<Edge>(num_edges(m)); }

// The vertex point map: get(CGAL::vertex_point, m).
struct Point_map
{
  using key_type = Vertex;
  using value_type = Point_3;
  using reference = const Point_3&;
  using category = boost::readable_property_map_tag;
  const Mesh* mesh = nullptr;
  friend reference get(const Point_map& pm, Vertex v) { return pm.mesh->points[v.i]; }
};
inline Point_map get(boost::vertex_point_t, const Mesh& m) { return Point_map{&m}; }

} // namespace custom
} // namespace mp_test

namespace boost {
template <>
struct graph_traits<mp_test::custom::Mesh>
{
  using vertex_descriptor = mp_test::custom::Vertex;
  using halfedge_descriptor = mp_test::custom::Halfedge;
  using edge_descriptor = mp_test::custom::Edge;
  using face_descriptor = mp_test::custom::Face;
  using vertex_iterator = mp_test::custom::Iterator<vertex_descriptor>;
  using halfedge_iterator = mp_test::custom::Iterator<halfedge_descriptor>;
  using edge_iterator = mp_test::custom::Iterator<edge_descriptor>;
  using face_iterator = mp_test::custom::Iterator<face_descriptor>;
  using vertices_size_type = std::size_t;
  using halfedges_size_type = std::size_t;
  using edges_size_type = std::size_t;
  using faces_size_type = std::size_t;
  using directed_category = boost::undirected_tag;
  using edge_parallel_category = boost::disallow_parallel_edge_tag;
  struct traversal_category : boost::vertex_list_graph_tag, boost::edge_list_graph_tag {};
  static vertex_descriptor null_vertex() { return vertex_descriptor(); }
  static halfedge_descriptor null_halfedge() { return halfedge_descriptor(); }
  static face_descriptor null_face() { return face_descriptor(); }
};
template <>
struct property_map<mp_test::custom::Mesh, boost::vertex_point_t>
{
  using type = mp_test::custom::Point_map;
  using const_type = mp_test::custom::Point_map;
};
} // namespace boost

namespace CGAL {
template <>
struct graph_has_property<mp_test::custom::Mesh, boost::vertex_point_t> : CGAL::Tag_true {};
} // namespace CGAL

// for CGAL's default dynamic property maps (std::unordered_map)
template <int Tag>
struct std::hash<mp_test::custom::Index<Tag>>
{
  std::size_t operator()(mp_test::custom::Index<Tag> d) const { return std::hash<int>()(d.i); }
};

#endif
