// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_CUTTING_CUT_GRAPH_H
#define CGAL_MESH_PARAMETERIZATION_CUTTING_CUT_GRAPH_H

/// \file cut_graph.h
/// Cuts a mesh of any genus, any number of border loops and any number of components into
/// topological disks, one per component (course §6.1.2): the seams to give to a `CGAL::Seam_mesh`.

#include <CGAL/Mesh_parameterization/cutting/internal/shortest_paths.h>
#include <CGAL/Mesh_parameterization/cutting/seams.h>
#include <CGAL/Mesh_parameterization/validity/check_input_mesh.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/properties.h>
#include <CGAL/property_map.h>

#include <deque>
#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace CGAL {
namespace Mesh_parameterization {
namespace internal {

// Marks the vertices on the cut: those of a cut edge or of a border edge.
template <typename TM, typename SeamEdgeMap, typename VertexFlags>
void mark_cut_vertices(const TM& tm, const SeamEdgeMap& seams, VertexFlags on_cut)
{
  for(auto v : vertices(tm)) put(on_cut, v, false);
  for(auto e : edges(tm))
    if(get(seams, e) || CGAL::is_border(e, tm)) put(on_cut, source(e, tm), true), put(on_cut, target(e, tm), true);
}

// The shortest path of edges from `apex` to the nearest vertex on the cut of its component,
// listed from that vertex (empty if there is none). Its other vertices are off the cut: they are
// closer to the apex than the nearest cut vertex.
template <typename TM, typename Length, typename VertexFlags, typename PredecessorMap, typename DistanceMap>
std::vector<typename boost::graph_traits<TM>::edge_descriptor>
shortest_path_to_cut(const TM& tm, const Length& length, typename boost::graph_traits<TM>::vertex_descriptor apex,
                     const VertexFlags& on_cut, PredecessorMap predecessor, DistanceMap distance)
{
  using vertex_descriptor = typename boost::graph_traits<TM>::vertex_descriptor;
  shortest_path_tree(tm, length, {apex}, predecessor, distance);
  vertex_descriptor nearest = boost::graph_traits<TM>::null_vertex();
  double nearest_distance = std::numeric_limits<double>::infinity();
  for(auto v : vertices(tm))
    if(get(on_cut, v) && get(distance, v) < nearest_distance) nearest = v, nearest_distance = get(distance, v);
  if(nearest == boost::graph_traits<TM>::null_vertex()) return {};
  return path_to_source(tm, predecessor, nearest);
}

// Shortens a cut graph: each chain of seams between two distinct branch points (vertices with
// other than two seams, or on a border) is replaced by the shortest path of edges between them
// that keeps off the rest of the cut (its edges, its other vertices and the borders), when that
// path is shorter and every component stays a disk, the lengths being `length(h)`. Returns the
// number of chains replaced.
template <typename TM, typename Length, typename SeamEdgeMap>
std::size_t shorten_cut_chains(const TM& tm, const Length& length, SeamEdgeMap seams, std::size_t components)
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
        c.length += length(h);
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
    // The path must not take an edge of the rest of the cut: where two chains join the same
    // two branch points, the other chain may be a single edge between them, and a path along
    // it would be no replacement (and undoing the trial would remove that chain).
    shortest_paths(tm, {c.from}, [&](edge_descriptor e) {
      const vertex_descriptor a = source(e, tm), b = target(e, tm);
      const bool closed = get(seams, e) || CGAL::is_border(e, tm) || (get(on_cut, a) && a != c.from && a != c.to) ||
                          (get(on_cut, b) && b != c.from && b != c.to);
      return closed ? std::numeric_limits<double>::infinity() : length(halfedge(e, tm));
    }, predecessor, distance, [&](vertex_descriptor v) { return v == c.to || !(get(distance, v) < c.length); });
    std::vector<edge_descriptor> path;
    if(get(distance, c.to) < c.length * (1 - 1e-9)) path = path_to_source(tm, predecessor, c.to);
    for(auto e : path) put(seams, e, true);
    if(!path.empty() && seams_make_disks(tm, seams, components)) {
      ++replaced;
      continue;
    }
    // none of the path's edges was a seam: this restores the cut
    for(auto e : path) put(seams, e, false);
    for(auto e : c.edges) put(seams, e, true);
  }
  return replaced;
}

} // namespace internal

/// \ingroup PkgMeshParameterizationCutting
/// Computes seams that cut each connected component of `tm` into a topological disk (Gu,
/// Gortler & Hoppe 2002, course §6.1.2, with the tree-cotree construction of Eppstein and of
/// Erickson & Whittlesey so that the loops follow shortest paths). In each component:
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
///    disk (`steps` in the result counts the chains replaced);
/// 5. a closed genus-0 component would be pruned to nothing: it gets the shortest path between
///    two far vertices (a double sweep of Dijkstra) instead.
///
/// A component that is already a disk gets no seam. The cut mesh (a `CGAL::Seam_mesh` with these
/// seams, `add_seams()`) has one border loop per component of `tm`, made of the component's
/// border loops and both sides of its seams, and each of its components has Euler characteristic
/// 1. The methods map one connected mesh at a time: to map a mesh of several components, copy each
/// component with its seams into a mesh of its own (a `CGAL::Face_filtered_graph` of the component
/// and `CGAL::copy_face_graph()` with `halfedge_to_halfedge_output_iterator`, which says where
/// each seam went), as the `unwrap` tool does (`tools/unwrap/components.cpp`, which also lays the
/// charts out side by side), or split the mesh first
/// (`CGAL::Polygon_mesh_processing::split_connected_components()`) and cut each part.
///
/// \tparam SeamEdgeMap a writable edge → `bool` property map (the `CGAL::Seam_mesh` convention)
/// \param tm an oriented, manifold triangle mesh of any genus, any number of border loops and
///   any number of connected components; it is not modified
/// \param seams receives `true` for the seam edges and `false` for the others; no border edge
///   is a seam
/// \param np optional named parameters
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{vertex_point_map} \cgalParamDefault{`get(CGAL::vertex_point, tm)`} \cgalParamNEnd
///   \cgalParamNBegin{geom_traits} \cgalParamDefault{the kernel of the vertex points} \cgalParamNEnd
/// \cgalNamedParamsEnd
/// \return a `Cut_result`: the statuses of `check_input_mesh()` with `Topology_requirement::Any`
///   other than `Status::Several_components`, or success with the figures of the seams
///   (`cut_statistics()`).
template <Triangle_face_graph TriangleMesh, typename SeamEdgeMap,
          typename NamedParameters = CGAL::parameters::Default_named_parameters>
  requires Seam_edge_map<SeamEdgeMap, TriangleMesh>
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
  if(Outcome c = check_input_mesh(tm, Topology_requirement::Any, np);
     !c && c.status() != Status::Several_components)
    return Cut_result(c);
  timer.lap("input checks");

  // the components, and a root in each: on a border if it has one, else any vertex with a face
  const auto topology = internal::mesh_topology(tm);
  const std::size_t components = topology.count();
  auto component_of = [&](halfedge_descriptor h) {
    return get(topology.component, face(h, tm) != GTr::null_face() ? face(h, tm) : face(opposite(h, tm), tm));
  };
  std::vector<vertex_descriptor> roots(components, GTr::null_vertex());
  for(auto h : border_loops(tm))
    if(roots[component_of(h)] == GTr::null_vertex()) roots[component_of(h)] = target(h, tm);
  for(auto v : vertices(tm))
    if(halfedge(v, tm) != GTr::null_halfedge() && roots[component_of(halfedge(v, tm))] == GTr::null_vertex())
      roots[component_of(halfedge(v, tm))] = v;

  // 1. the shortest-path trees, one per component
  auto predecessor = internal::vertex_map<vertex_descriptor>(tm, GTr::null_vertex());
  auto distance = internal::vertex_map<double>(tm, 0.);
  internal::shortest_path_tree(tm, internal::edge_lengths(tm, vpm), roots, predecessor, distance);
  const auto in_tree = internal::tree_halfedges(tm, predecessor);
  timer.lap("shortest-path tree");

  // 2. the cotrees: faces glued across interior edges not in the tree, breadth first from a face
  // of each component. With a border, tree paths between border vertices separate the faces;
  // the search then crosses a tree edge, as few times as it can: the dual tree spans all faces
  // of the component, so the cut component is a disk.
  auto glued = internal::halfedge_map<bool>(tm, false);
  auto reached = internal::face_map<bool>(tm, false);
  std::deque<face_descriptor> queue;
  std::vector<halfedge_descriptor> across_tree;
  auto glue = [&](halfedge_descriptor h) {
    const face_descriptor g = face(opposite(h, tm), tm);
    put(reached, g, true);
    put(glued, h, true), put(glued, opposite(h, tm), true);
    queue.push_back(g);
  };
  for(face_descriptor seed : faces(tm)) {
    if(get(reached, seed)) continue;
    put(reached, seed, true);
    queue.push_back(seed);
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
  // 4. shortened: the chains between branch points become shortest paths where that keeps disks
  r.steps = internal::shorten_cut_chains(tm, internal::edge_lengths(tm, vpm), seams, components);
  timer.lap("shortening");

  // 5. the closed spheres: the shortest path between two far vertices of each, all spheres in
  // one double sweep (the first from their roots, the second from the farthest vertices found)
  std::vector<vertex_descriptor> sweep;
  for(std::size_t c = 0; c < components; ++c)
    if(topology.loops[c] == 0 && topology.genus(c) == 0) sweep.push_back(roots[c]);
  if(!sweep.empty()) {
    auto farthest = [&](const std::vector<vertex_descriptor>& from) {
      internal::shortest_path_tree(tm, internal::edge_lengths(tm, vpm), from, predecessor, distance);
      std::vector<vertex_descriptor> best(components, GTr::null_vertex());
      for(auto v : vertices(tm)) {
        if(halfedge(v, tm) == GTr::null_halfedge() || !(get(distance, v) < std::numeric_limits<double>::infinity()))
          continue;
        vertex_descriptor& b = best[component_of(halfedge(v, tm))];
        if(b == GTr::null_vertex() || get(distance, v) > get(distance, b)) b = v;
      }
      std::vector<vertex_descriptor> found;
      for(vertex_descriptor b : best)
        if(b != GTr::null_vertex()) found.push_back(b);
      return found;
    };
    const std::vector<vertex_descriptor> ends = farthest(farthest(sweep)); // the trees are rooted at the first ends
    for(vertex_descriptor b : ends)
      for(auto e : internal::path_to_source(tm, predecessor, b)) put(seams, e, true);
    timer.lap("sphere cut");
  }
  static_cast<Cut_statistics&>(r) = cut_statistics(tm, seams, np);
  return r;
}

} // namespace Mesh_parameterization
} // namespace CGAL

#endif
