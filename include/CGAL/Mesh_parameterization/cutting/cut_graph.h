// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_CUTTING_CUT_GRAPH_H
#define CGAL_MESH_PARAMETERIZATION_CUTTING_CUT_GRAPH_H

/// \file cut_graph.h
/// Cuts a mesh of any genus and any number of border loops into a topological disk (course
/// §6.1.2): the seams to give to a `CGAL::Seam_mesh`.

#include <CGAL/Mesh_parameterization/border/border_loops.h>
#include <CGAL/Mesh_parameterization/concepts.h>
#include <CGAL/Mesh_parameterization/internal/named_parameters_helpers.h>
#include <CGAL/Mesh_parameterization/result.h>
#include <CGAL/Mesh_parameterization/validity/check_input_mesh.h>

#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/boost/graph/Seam_mesh.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/properties.h>
#include <CGAL/property_map.h>

#include <boost/graph/dijkstra_shortest_paths.hpp>
#include <boost/property_map/function_property_map.hpp>

#include <cmath>
#include <deque>
#include <limits>
#include <string>
#include <vector>

namespace CGAL {
namespace Mesh_parameterization {

/// \ingroup PkgMeshParameterizationCutting
/// What `cut_graph()` did: its status, and the size of the cut.
struct Cut_result : Outcome_accessors<Cut_result>
{
  Outcome outcome;             ///< the status, the message and the timings
  std::string method;          ///< name of the cut (e.g. `"cut graph (tree-cotree, pruned)"`)
  std::size_t cut_edges = 0;   ///< edges marked as seams
  double cut_length = 0;       ///< their total 3D length
  double border_length = 0;    ///< length of the one border of the cut mesh: the original borders plus both sides of every seam
  std::size_t genus = 0;       ///< genus of the input
  std::size_t border_loops = 0;///< border loops of the input
  std::size_t steps = 0;       ///< what the cut did step by step: `cut_graph()`, the seam chains it
                               ///< shortened; `distortion_driven_cut()`, the paths it added;
                               ///< `seamster_cut()`, the extremities it joined

  Cut_result() = default;
  /// a result with this outcome and no figures
  Cut_result(Outcome o) : outcome(std::move(o)) {}
};

namespace internal {

// the 3D length of the edge of h
template <typename TM, typename VPM>
double edge_length(const TM& tm, const VPM& vpm, typename boost::graph_traits<TM>::halfedge_descriptor h)
{
  return CGAL::to_double(CGAL::Polygon_mesh_processing::edge_length(h, tm, CGAL::parameters::vertex_point_map(vpm)));
}

// Shortest paths from `root` along the edges (Boost.Graph's Dijkstra on the mesh itself):
// the predecessor of every vertex and its distance.
template <typename TM, typename VPM, typename PredecessorMap, typename DistanceMap>
void shortest_path_tree(const TM& tm, const VPM& vpm, typename boost::graph_traits<TM>::vertex_descriptor root,
                        PredecessorMap predecessor, DistanceMap distance)
{
  using edge_descriptor = typename boost::graph_traits<TM>::edge_descriptor;
  const auto length = boost::make_function_property_map<edge_descriptor, double>(
    [&](edge_descriptor e) { return edge_length(tm, vpm, halfedge(e, tm)); });
  boost::dijkstra_shortest_paths(tm, root,
                                 boost::predecessor_map(predecessor)
                                   .distance_map(distance)
                                   .weight_map(length)
                                   .vertex_index_map(CGAL::get_initialized_vertex_index_map(tm)));
}

// Marks the vertices on the cut: those of a seam or of a border edge.
template <typename TM, typename SeamEdgeMap, typename VertexFlags>
void mark_cut_vertices(const TM& tm, const SeamEdgeMap& seams, VertexFlags on_cut)
{
  for(auto v : vertices(tm)) put(on_cut, v, false);
  for(auto e : edges(tm))
    if(get(seams, e) || CGAL::is_border(e, tm)) put(on_cut, source(e, tm), true), put(on_cut, target(e, tm), true);
}

// The shortest path of edges from `apex` to the nearest vertex on the cut, listed from that
// vertex (empty if the apex reaches none). Its other vertices are off the cut: they are closer
// to the apex than the nearest cut vertex.
template <typename TM, typename VPM, typename VertexFlags, typename PredecessorMap, typename DistanceMap>
std::vector<typename boost::graph_traits<TM>::edge_descriptor>
shortest_path_to_cut(const TM& tm, const VPM& vpm, typename boost::graph_traits<TM>::vertex_descriptor apex,
                     const VertexFlags& on_cut, PredecessorMap predecessor, DistanceMap distance)
{
  using vertex_descriptor = typename boost::graph_traits<TM>::vertex_descriptor;
  shortest_path_tree(tm, vpm, apex, predecessor, distance);
  vertex_descriptor nearest = boost::graph_traits<TM>::null_vertex();
  for(auto v : vertices(tm))
    if(get(on_cut, v) && (nearest == boost::graph_traits<TM>::null_vertex() || get(distance, v) < get(distance, nearest)))
      nearest = v;
  std::vector<typename boost::graph_traits<TM>::edge_descriptor> path;
  if(nearest == boost::graph_traits<TM>::null_vertex()) return path;
  for(vertex_descriptor v = nearest; v != apex; v = get(predecessor, v))
    path.push_back(edge(halfedge(get(predecessor, v), v, tm).first, tm));
  return path;
}

} // namespace internal

/// \ingroup PkgMeshParameterizationCutting
/// Marks the seams of `cut` (an edge → `bool` map, as `cut_graph()` writes it) in the seam mesh
/// `seam_mesh`, built on the same mesh, with `CGAL::Seam_mesh::add_seam()`. Returns the number
/// of seams added.
template <typename SeamMesh, typename TriangleMesh, typename SeamEdgeMap>
std::size_t add_seams(SeamMesh& seam_mesh, const TriangleMesh& tm, const SeamEdgeMap& cut)
{
  std::size_t n = 0;
  for(auto e : edges(tm))
    if(get(cut, e) && seam_mesh.add_seam(source(e, tm), target(e, tm))) ++n;
  return n;
}

namespace internal {

// Shortest paths along the edges from `root` with the edge weights `weight(e)`.
template <typename TM, typename Weight, typename PredecessorMap, typename DistanceMap>
void weighted_shortest_path_tree(const TM& tm, typename boost::graph_traits<TM>::vertex_descriptor root,
                                 const Weight& weight, PredecessorMap predecessor, DistanceMap distance)
{
  using edge_descriptor = typename boost::graph_traits<TM>::edge_descriptor;
  boost::dijkstra_shortest_paths(tm, root,
                                 boost::predecessor_map(predecessor)
                                   .distance_map(distance)
                                   .weight_map(boost::make_function_property_map<edge_descriptor, double>(weight))
                                   .vertex_index_map(CGAL::get_initialized_vertex_index_map(tm)));
}

// Whether the seams make tm a disk (the Seam_mesh they define passes the disk check).
template <typename TM, typename SeamEdgeMap>
bool seams_make_a_disk(const TM& tm, const SeamEdgeMap& seams)
{
  auto seam_edges = edge_map<bool>(tm, false);
  auto seam_vertices = vertex_map<bool>(tm, false);
  CGAL::Seam_mesh<TM, decltype(seam_edges), decltype(seam_vertices)> cut_mesh(tm, seam_edges, seam_vertices);
  add_seams(cut_mesh, tm, seams);
  return bool(check_input_mesh(cut_mesh, Topology_requirement::Disk));
}

// Shortens a cut graph: each chain of seams between two distinct branch points (vertices with
// other than two seams, or on a border) is replaced by the shortest path of edges between them
// that keeps off the rest of the cut, when that path is shorter and the mesh stays a disk.
// Returns the number of chains replaced.
template <typename TM, typename VPM, typename SeamEdgeMap>
std::size_t shorten_cut_chains(const TM& tm, const VPM& vpm, SeamEdgeMap seams)
{
  using GTr = boost::graph_traits<TM>;
  using vertex_descriptor = typename GTr::vertex_descriptor;
  using edge_descriptor = typename GTr::edge_descriptor;
  auto seam_degree = vertex_map<int>(tm, 0);
  for(auto e : edges(tm))
    if(get(seams, e)) {
      put(seam_degree, source(e, tm), get(seam_degree, source(e, tm)) + 1);
      put(seam_degree, target(e, tm), get(seam_degree, target(e, tm)) + 1);
    }
  auto is_node = [&](vertex_descriptor v) { return get(seam_degree, v) != 2 || bool(is_border(v, tm)); };
  // the chains, walked from their nodes
  struct Chain
  {
    vertex_descriptor from, to;
    std::vector<edge_descriptor> edges;
    double length = 0;
  };
  std::vector<Chain> chains;
  auto visited = edge_map<bool>(tm, false);
  for(auto n : vertices(tm)) {
    if(get(seam_degree, n) == 0 || !is_node(n)) continue;
    for(auto h0 : CGAL::halfedges_around_source(n, tm)) {
      if(!get(seams, edge(h0, tm)) || get(visited, edge(h0, tm))) continue;
      Chain c;
      c.from = n;
      auto h = h0;
      for(;;) {
        put(visited, edge(h, tm), true);
        c.edges.push_back(edge(h, tm));
        c.length += edge_length(tm, vpm, h);
        const vertex_descriptor v = target(h, tm);
        if(is_node(v)) {
          c.to = v;
          break;
        }
        // the other seam at v
        auto next_h = h;
        for(auto g : CGAL::halfedges_around_source(v, tm))
          if(get(seams, edge(g, tm)) && edge(g, tm) != edge(h, tm)) next_h = g;
        h = next_h;
      }
      if(c.to != c.from) chains.push_back(std::move(c));
    }
  }
  auto on_cut = vertex_map<bool>(tm, false);
  auto predecessor = vertex_map<vertex_descriptor>(tm, GTr::null_vertex());
  auto distance = vertex_map<double>(tm, 0.);
  std::size_t replaced = 0;
  for(const Chain& c : chains) {
    for(auto e : c.edges) put(seams, e, false);
    mark_cut_vertices(tm, seams, on_cut);
    // off the rest of the cut: edges of the border, or reaching a cut vertex other than the
    // chain's ends, cost too much to be taken
    constexpr double too_much = 1e300;
    weighted_shortest_path_tree(tm, c.from, [&](edge_descriptor e) {
      const vertex_descriptor a = source(e, tm), b = target(e, tm);
      const bool blocked = CGAL::is_border(e, tm) || (get(on_cut, a) && a != c.from && a != c.to) ||
                           (get(on_cut, b) && b != c.from && b != c.to);
      return blocked ? too_much : edge_length(tm, vpm, halfedge(e, tm));
    }, predecessor, distance);
    std::vector<edge_descriptor> path;
    if(get(distance, c.to) < c.length * (1 - 1e-9))
      for(vertex_descriptor v = c.to; v != c.from; v = get(predecessor, v))
        path.push_back(edge(halfedge(get(predecessor, v), v, tm).first, tm));
    for(auto e : path) put(seams, e, true);
    if(!path.empty() && seams_make_a_disk(tm, seams)) {
      ++replaced;
      continue;
    }
    for(auto e : path) put(seams, e, false);
    for(auto e : c.edges) put(seams, e, true);
  }
  return replaced;
}

} // namespace internal

/// \ingroup PkgMeshParameterizationCutting
/// Computes seams that cut `tm` into a topological disk (Gu, Gortler & Hoppe 2002, course
/// §6.1.2, with the tree-cotree construction of Eppstein and of Erickson & Whittlesey so that
/// the loops follow shortest paths):
/// 1. a shortest-path tree T of the edges from a root vertex (on a border when there is one);
/// 2. a spanning tree of the dual graph over the interior edges not in T (the cotree), which
///    crosses T only where T separates the faces (a path of T between two border vertices):
///    the faces glued across its edges form a disk;
/// 3. the cut graph is every other edge; its dangling branches are glued back (pruned) one
///    edge at a time, which keeps a disk, until only the border loops, the 2g loops around the
///    handles and the tree paths that join them to one another are left;
/// 4. it is shortened: each chain of seams between two distinct branch points (vertices with
///    other than two seams, or on a border) is replaced by the shortest path of edges between
///    them that keeps off the rest of the cut, when that path is shorter and the mesh stays a
///    disk (`iterations` in the result counts the chains replaced);
/// 5. a closed genus-0 mesh would be pruned to nothing: it gets the shortest path between two
///    far vertices (a double sweep of Dijkstra) instead.
///
/// A mesh that is already a disk gets no seam. The border of the cut mesh is one loop, made of
/// the original border loops and both sides of every seam, and its Euler characteristic is 1.
///
/// \tparam SeamEdgeMap a writable edge → `bool` property map (the `CGAL::Seam_mesh` convention)
/// \param tm a connected, oriented, manifold triangle mesh of any genus and any number of border
///   loops; it is not modified (to cut a mesh with several components, cut each one: a
///   `CGAL::Face_filtered_graph` per component of
///   `CGAL::Polygon_mesh_processing::connected_components()`)
/// \param seams receives `true` for the seam edges and `false` for the others
/// \param np optional named parameters: `vertex_point_map`, `geom_traits`
/// \return a `Cut_result`: the statuses of `check_input_mesh()` with `Topology_requirement::Any`,
///   or success with the number and length of the seams.
template <Triangle_face_graph TriangleMesh, typename SeamEdgeMap,
          typename NamedParameters = CGAL::parameters::Default_named_parameters>
Cut_result cut_graph(const TriangleMesh& tm, SeamEdgeMap seams,
                     const NamedParameters& np = CGAL::parameters::default_values())
{
  using GTr = boost::graph_traits<TriangleMesh>;
  using vertex_descriptor = typename GTr::vertex_descriptor;
  using halfedge_descriptor = typename GTr::halfedge_descriptor;
  using face_descriptor = typename GTr::face_descriptor;
  const auto vpm = CGAL::parameters::choose_parameter(CGAL::parameters::get_parameter(np, CGAL::internal_np::vertex_point),
                                                      get_const_property_map(CGAL::vertex_point, tm));
  Cut_result r;
  r.method = "cut graph (tree-cotree, pruned)";
  internal::Phase_timer timer(r.outcome);
  for(auto e : edges(tm)) put(seams, e, false);
  if(Outcome c = check_input_mesh(tm, Topology_requirement::Any, np); !c) return Cut_result(c);
  timer.lap("input checks");

  // topology of the input
  std::size_t nv = 0, ne = 0, nf = 0;
  for(auto v : vertices(tm))
    if(halfedge(v, tm) != GTr::null_halfedge()) ++nv;
  ne = std::size_t(std::distance(edges(tm).begin(), edges(tm).end()));
  nf = std::size_t(std::distance(faces(tm).begin(), faces(tm).end()));
  const auto loops = border_loops(tm);
  r.border_loops = loops.size();
  for(auto h : loops) r.border_length += border_loop_length(h, tm, vpm);
  const long chi = long(nv) - long(ne) + long(nf);
  r.genus = std::size_t((2 - long(r.border_loops) - chi) / 2);
  // the root: on a border if there is one, else any vertex with a face
  vertex_descriptor root = loops.empty() ? GTr::null_vertex() : target(loops.front(), tm);
  for(auto v : vertices(tm))
    if(root == GTr::null_vertex() && halfedge(v, tm) != GTr::null_halfedge()) root = v;

  // 1. the shortest-path tree
  auto predecessor = internal::vertex_map<vertex_descriptor>(tm, GTr::null_vertex());
  auto distance = internal::vertex_map<double>(tm, 0.);
  internal::shortest_path_tree(tm, vpm, root, predecessor, distance);
  auto in_tree = internal::halfedge_map<bool>(tm, false); // by edge: both halfedges
  for(auto v : vertices(tm)) {
    const vertex_descriptor p = get(predecessor, v);
    if(p == v || p == GTr::null_vertex()) continue;
    const halfedge_descriptor h = halfedge(p, v, tm).first;
    put(in_tree, h, true), put(in_tree, opposite(h, tm), true);
  }
  timer.lap("shortest-path tree");

  // 2. the cotree: faces glued across interior edges not in the tree, breadth first. With a
  // border, tree paths between border vertices separate the faces; the search then crosses a
  // tree edge, as few times as it can: the dual tree spans all faces, so the cut mesh is a disk.
  auto glued = internal::halfedge_map<bool>(tm, false);
  auto reached = internal::face_map<bool>(tm, false);
  std::deque<face_descriptor> queue{*faces(tm).begin()};
  std::vector<halfedge_descriptor> across_tree;
  put(reached, queue.front(), true);
  auto glue = [&](halfedge_descriptor h) {
    const face_descriptor g = face(opposite(h, tm), tm);
    put(reached, g, true);
    put(glued, h, true), put(glued, opposite(h, tm), true);
    queue.push_back(g);
  };
  while(!queue.empty() || !across_tree.empty()) {
    if(queue.empty()) {
      const halfedge_descriptor h = across_tree.back();
      across_tree.pop_back();
      if(!get(reached, face(opposite(h, tm), tm))) glue(h);
      continue;
    }
    const face_descriptor f = queue.front();
    queue.pop_front();
    for(auto h : CGAL::halfedges_around_face(halfedge(f, tm), tm)) {
      const face_descriptor g = face(opposite(h, tm), tm);
      if(g == GTr::null_face() || get(reached, g)) continue;
      if(get(in_tree, h)) across_tree.push_back(h);
      else glue(h);
    }
  }
  timer.lap("cotree");

  // 3. the cut graph, pruned: a vertex with one cut edge left glues it back
  auto in_cut = internal::halfedge_map<bool>(tm, false);
  auto degree = internal::vertex_map<std::size_t>(tm, 0);
  for(auto e : edges(tm)) {
    const halfedge_descriptor h = halfedge(e, tm);
    if(get(glued, h)) continue;
    put(in_cut, h, true), put(in_cut, opposite(h, tm), true);
    put(degree, source(h, tm), get(degree, source(h, tm)) + 1);
    put(degree, target(h, tm), get(degree, target(h, tm)) + 1);
  }
  std::vector<vertex_descriptor> leaves;
  for(auto v : vertices(tm))
    if(get(degree, v) == 1) leaves.push_back(v);
  while(!leaves.empty()) {
    const vertex_descriptor v = leaves.back();
    leaves.pop_back();
    if(get(degree, v) != 1) continue;
    for(auto h : CGAL::halfedges_around_target(v, tm)) {
      if(!get(in_cut, h)) continue;
      // border edges are never glued: a border vertex has two of them, so it is never a leaf
      put(in_cut, h, false), put(in_cut, opposite(h, tm), false);
      put(degree, v, 0);
      const vertex_descriptor w = source(h, tm);
      put(degree, w, get(degree, w) - 1);
      if(get(degree, w) == 1) leaves.push_back(w);
      break;
    }
  }
  timer.lap("pruning");

  for(auto e : edges(tm)) {
    const halfedge_descriptor h = halfedge(e, tm);
    if(get(in_cut, h) && !CGAL::is_border(e, tm)) put(seams, e, true);
  }
  // 4. shortened: the chains between branch points become shortest paths where that keeps a disk
  r.steps = internal::shorten_cut_chains(tm, vpm, seams);
  timer.lap("shortening");
  for(auto e : edges(tm))
    if(get(seams, e)) {
      ++r.cut_edges;
      r.cut_length += internal::edge_length(tm, vpm, halfedge(e, tm));
    }

  // 5. a closed sphere: the shortest path between two far vertices
  if(r.border_loops == 0 && r.genus == 0) {
    auto farthest = [&](vertex_descriptor from) {
      internal::shortest_path_tree(tm, vpm, from, predecessor, distance);
      vertex_descriptor best = from;
      for(auto v : vertices(tm))
        if(halfedge(v, tm) != GTr::null_halfedge() && get(distance, v) > get(distance, best)) best = v;
      return best;
    };
    const vertex_descriptor a = farthest(root);
    const vertex_descriptor b = farthest(a); // the tree is now rooted at a
    for(vertex_descriptor v = b; v != a;) {
      const vertex_descriptor p = get(predecessor, v);
      const auto e = edge(halfedge(p, v, tm).first, tm);
      put(seams, e, true);
      ++r.cut_edges;
      r.cut_length += internal::edge_length(tm, vpm, halfedge(e, tm));
      v = p;
    }
    timer.lap("sphere cut");
  }
  r.border_length += 2 * r.cut_length;
  return r;
}

} // namespace Mesh_parameterization
} // namespace CGAL

#endif
