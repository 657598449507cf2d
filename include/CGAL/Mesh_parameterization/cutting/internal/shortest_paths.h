// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_CUTTING_INTERNAL_SHORTEST_PATHS_H
#define CGAL_MESH_PARAMETERIZATION_CUTTING_INTERNAL_SHORTEST_PATHS_H

// The shortest-path trees along the edges of a mesh that the tree-cotree constructions share
// (cut_graph(), homology_basis()): Dijkstra from a set of sources, the tree's edges, and the
// path of the tree from a vertex back to its source.

#include <CGAL/Mesh_parameterization/cutting/seams.h>
#include <CGAL/Mesh_parameterization/internal/named_parameters_helpers.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/properties.h>

#include <boost/graph/dijkstra_shortest_paths.hpp>
#include <boost/property_map/function_property_map.hpp>

#include <functional>
#include <limits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Mesh_parameterization {
namespace internal {

// Shortest paths along the edges from the nearest of `sources` (Boost.Graph's Dijkstra on the
// mesh itself), with the edge weights `weight(e)`; an infinite weight closes an edge. A vertex
// that no source reaches (another component) keeps an infinite distance and is its own
// predecessor, as a source is. The search ends early at the first vertex v, in the order of
// distance, for which `stop(v)` is true: the distances and paths of the vertices before it are
// final.
struct Shortest_paths_stopped
{};
template <typename Stop>
struct Stopping_visitor : boost::default_dijkstra_visitor
{
  Stop stop;
  explicit Stopping_visitor(Stop s) : stop(std::move(s)) {}
  template <typename Vertex, typename Graph>
  void examine_vertex(Vertex v, const Graph&)
  {
    if(stop(v)) throw Shortest_paths_stopped{};
  }
};

template <typename TM, typename Weight, typename PredecessorMap, typename DistanceMap,
          typename Stop = bool (*)(typename boost::graph_traits<TM>::vertex_descriptor)>
void shortest_paths(const TM& tm, const std::vector<typename boost::graph_traits<TM>::vertex_descriptor>& sources,
                    const Weight& weight, PredecessorMap predecessor, DistanceMap distance,
                    Stop stop = [](typename boost::graph_traits<TM>::vertex_descriptor) { return false; })
{
  using edge_descriptor = typename boost::graph_traits<TM>::edge_descriptor;
  try {
    boost::dijkstra_shortest_paths(tm, sources.begin(), sources.end(), predecessor, distance,
                                   boost::make_function_property_map<edge_descriptor, double>(weight),
                                   CGAL::get_initialized_vertex_index_map(tm), std::less<double>(),
                                   std::plus<double>(), std::numeric_limits<double>::infinity(), 0.,
                                   Stopping_visitor<Stop>(std::move(stop)));
  } catch(const Shortest_paths_stopped&) {
  }
}

// The 3D length of a halfedge's edge, as a function of the halfedge: the lengths the cuts follow
// unless a caller weighs them (seamster_cut()'s visibility).
template <typename TM, typename VPM>
auto edge_lengths(const TM& tm, const VPM& vpm)
{
  return [&tm, vpm](typename boost::graph_traits<TM>::halfedge_descriptor h) { return edge_length(tm, vpm, h); };
}

// The same along the lengths `length(h)` of the edges.
template <typename TM, typename Length, typename PredecessorMap, typename DistanceMap>
void shortest_path_tree(const TM& tm, const Length& length,
                        const std::vector<typename boost::graph_traits<TM>::vertex_descriptor>& sources,
                        PredecessorMap predecessor, DistanceMap distance)
{
  using edge_descriptor = typename boost::graph_traits<TM>::edge_descriptor;
  shortest_paths(tm, sources, [&](edge_descriptor e) { return length(halfedge(e, tm)); }, predecessor, distance);
}

// The edges of the path of a shortest-path tree from `from` back to its source.
template <typename TM, typename PredecessorMap>
std::vector<typename boost::graph_traits<TM>::edge_descriptor>
path_to_source(const TM& tm, const PredecessorMap& predecessor, typename boost::graph_traits<TM>::vertex_descriptor from)
{
  std::vector<typename boost::graph_traits<TM>::edge_descriptor> path;
  for(auto v = from; get(predecessor, v) != v; v = get(predecessor, v))
    path.push_back(edge(halfedge(get(predecessor, v), v, tm).first, tm));
  return path;
}

// The edges of a shortest-path tree, as a halfedge -> bool map (both halfedges of a tree edge).
template <typename TM, typename PredecessorMap>
auto tree_halfedges(const TM& tm, const PredecessorMap& predecessor)
{
  auto in_tree = halfedge_map<bool>(tm, false);
  for(auto v : vertices(tm)) {
    const auto p = get(predecessor, v);
    if(p == v || p == boost::graph_traits<TM>::null_vertex()) continue;
    const auto h = halfedge(p, v, tm).first;
    put(in_tree, h, true), put(in_tree, opposite(h, tm), true);
  }
  return in_tree;
}

} // namespace internal
} // namespace Mesh_parameterization
} // namespace CGAL

#endif // CGAL_MESH_PARAMETERIZATION_CUTTING_INTERNAL_SHORTEST_PATHS_H
