// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_GLOBAL_HOMOLOGY_BASIS_H
#define CGAL_MESH_PARAMETERIZATION_GLOBAL_HOMOLOGY_BASIS_H

/// \file homology_basis.h
/// A basis of the first homology of a surface made of 2g short closed edge loops (course §8.3):
/// the loops a global parameterization prescribes its periods on.

#include <CGAL/Mesh_parameterization/border/border_loops.h>
#include <CGAL/Mesh_parameterization/concepts.h>
#include <CGAL/Mesh_parameterization/cutting/internal/shortest_paths.h>
#include <CGAL/Mesh_parameterization/cutting/seams.h>
#include <CGAL/Mesh_parameterization/internal/named_parameters_helpers.h>
#include <CGAL/Mesh_parameterization/result.h>
#include <CGAL/Mesh_parameterization/validity/check_input_mesh.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/assertions.h>

#include <algorithm>
#include <cstddef>
#include <numeric>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Mesh_parameterization {

/// \ingroup PkgMeshParameterizationGlobal
/// What `homology_basis()` found: its outcome, the topology of the mesh and the length of each
/// loop, in the order the loops were written.
struct Homology_basis_result : Outcome_accessors<Homology_basis_result>
{
  Outcome outcome;                  ///< the status, the message and the time of each phase
  std::size_t genus = 0;            ///< genus g of the mesh (the loops are 2g)
  std::size_t border_loops = 0;     ///< border loops of the mesh (filled, see `homology_basis()`)
  std::vector<double> loop_lengths; ///< 3D length of each loop
  /// sum of `loop_lengths`
  double total_length() const { return std::accumulate(loop_lengths.begin(), loop_lengths.end(), 0.); }

  Homology_basis_result() = default;
  /// a result with this outcome and no loop
  Homology_basis_result(Outcome o) : outcome(std::move(o)) {}
};

namespace internal {

// Union-find over the nodes of the dual graph, with path halving.
class Disjoint_sets
{
public:
  explicit Disjoint_sets(std::size_t n) : parent_(n) { std::iota(parent_.begin(), parent_.end(), std::size_t(0)); }
  std::size_t find(std::size_t x)
  {
    while(parent_[x] != x) x = parent_[x] = parent_[parent_[x]];
    return x;
  }
  // joins the sets of a and b; false if they were one set already
  bool unite(std::size_t a, std::size_t b)
  {
    a = find(a), b = find(b);
    if(a == b) return false;
    parent_[a] = b;
    return true;
  }

private:
  std::vector<std::size_t> parent_;
};

// The loop of a shortest-path tree and the edge `h` (from s to t) not in it: h, then the tree
// path from t up to the lowest common ancestor of s and t, then down to s. Leaving out the part
// that both tree paths to the root share keeps the homology class and makes the loop simple.
template <typename TM, typename PredecessorMap>
std::vector<typename boost::graph_traits<TM>::halfedge_descriptor>
tree_loop(const TM& tm, const PredecessorMap& predecessor, typename boost::graph_traits<TM>::halfedge_descriptor h,
          std::vector<typename boost::graph_traits<TM>::vertex_descriptor>& up_from_s)
{
  using vertex_descriptor = typename boost::graph_traits<TM>::vertex_descriptor;
  up_from_s.clear();
  for(vertex_descriptor v = source(h, tm);; v = get(predecessor, v)) {
    up_from_s.push_back(v);
    if(get(predecessor, v) == v) break;
  }
  std::vector<typename boost::graph_traits<TM>::halfedge_descriptor> loop{h};
  vertex_descriptor v = target(h, tm);
  auto on_s_path = [&](vertex_descriptor w) { return std::find(up_from_s.begin(), up_from_s.end(), w); };
  auto lca = on_s_path(v);
  while(lca == up_from_s.end()) {
    const vertex_descriptor p = get(predecessor, v);
    loop.push_back(halfedge(v, p, tm).first);
    v = p;
    lca = on_s_path(v);
  }
  // down from the common ancestor to s
  for(auto it = lca; it != up_from_s.begin(); --it) loop.push_back(halfedge(*it, *(it - 1), tm).first);
  return loop;
}

} // namespace internal

/// \ingroup PkgMeshParameterizationGlobal
/// Computes 2g closed edge loops of `tm` whose homology classes form a basis of the first
/// homology group of the surface (with coefficients in \f$\mathbb{Z}\f$, hence in every field),
/// g its genus, by Erickson & Whittlesey's greedy tree-cotree construction (2005), which gives
/// short loops:
/// 1. T, the shortest-path tree of the edges (3D lengths) from a root vertex;
/// 2. each edge e = (s, t) not in T has the loop \f$\sigma(e)\f$: the path of T from the root to
///    s, e, and the path of T from t back to the root;
/// 3. the cotree C, a spanning tree of the dual graph over the edges not in T of *maximum* total
///    length of \f$\sigma(e)\f$ (Kruskal's algorithm, longest first);
/// 4. the 2g edges in neither T nor C give the loops \f$\sigma(e)\f$, written in the order of
///    increasing length. The part of its two tree paths that a loop shares (from the root to the
///    lowest common ancestor of s and t) is left out: it cancels in homology, and the loop is
///    then simple.
///
/// Erickson & Whittlesey show that the untrimmed loops are the shortest system of loops through
/// the root that generates the fundamental group; trimming only shortens them. The loops may
/// share vertices and edges (their tree paths). Cutting the surface along all of them leaves it
/// connected and of genus 0 (the test of this basis).
///
/// A mesh with border loops is treated as the closed surface obtained by filling each border
/// loop with a disk: every border loop is one node of the dual graph. The loops then form a basis
/// of the homology of that closed surface; the loops around the holes, which are zero there, are
/// not part of it (`border_loops()` gives them). A loop may run along border edges.
///
/// \tparam LoopOutputIterator an output iterator accepting
///   `std::vector<boost::graph_traits<TriangleMesh>::%halfedge_descriptor>`
/// \param tm a connected, oriented, manifold triangle mesh; it is not modified
/// \param out_loops receives the 2g loops, each as its halfedges head to tail (the target of the
///   last one is the source of the first one), every halfedge having a face or being a border
///   halfedge of `tm`; nothing for a mesh of genus 0
/// \param np optional named parameters
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{vertex_point_map} \cgalParamDefault{`get(CGAL::vertex_point, tm)`} \cgalParamNEnd
///   \cgalParamNBegin{geom_traits} \cgalParamDefault{the kernel of the vertex points} \cgalParamNEnd
/// \cgalNamedParamsEnd
/// \return a `Homology_basis_result`: the statuses of `check_input_mesh()` with
///   `Topology_requirement::Any` (`Status::Several_components` included: map each component
///   apart), or success with the genus and the length of each loop.
template <Triangle_face_graph TriangleMesh, typename LoopOutputIterator,
          typename NamedParameters = CGAL::parameters::Default_named_parameters>
Homology_basis_result homology_basis(const TriangleMesh& tm, LoopOutputIterator out_loops,
                                     const NamedParameters& np = CGAL::parameters::default_values())
{
  using GTr = boost::graph_traits<TriangleMesh>;
  using vertex_descriptor = typename GTr::vertex_descriptor;
  using halfedge_descriptor = typename GTr::halfedge_descriptor;
  using edge_descriptor = typename GTr::edge_descriptor;
  const auto vpm = CGAL::parameters::choose_parameter(CGAL::parameters::get_parameter(np, CGAL::internal_np::vertex_point),
                                                      get_const_property_map(CGAL::vertex_point, tm));
  Homology_basis_result r;
  internal::Phase_timer timer(r.outcome);
  if(Outcome c = check_input_mesh(tm, Topology_requirement::Any, np); !c) return Homology_basis_result(c);
  const auto topology = internal::mesh_topology(tm);
  r.genus = topology.genus(0);
  r.border_loops = topology.loops[0];
  timer.lap("input checks");

  // 1. the shortest-path tree from the first vertex with a face
  vertex_descriptor root = GTr::null_vertex();
  for(auto v : vertices(tm))
    if(halfedge(v, tm) != GTr::null_halfedge()) {
      root = v;
      break;
    }
  auto predecessor = internal::vertex_map<vertex_descriptor>(tm, GTr::null_vertex());
  auto distance = internal::vertex_map<double>(tm, 0.);
  internal::shortest_path_tree(tm, internal::edge_lengths(tm, vpm), {root}, predecessor, distance);
  const auto in_tree = internal::tree_halfedges(tm, predecessor);
  timer.lap("shortest-path tree");

  // 2-3. the dual graph: a node per face and per border loop (the disk that fills it); the
  // cotree over the edges not in T, longest loop first
  auto node = internal::halfedge_map<std::size_t>(tm, 0); // the node on the left of a halfedge
  std::size_t nodes = 0;
  {
    auto face_node = internal::face_map<std::size_t>(tm, 0);
    for(auto f : faces(tm)) put(face_node, f, nodes++);
    for(auto h : halfedges(tm))
      if(face(h, tm) != GTr::null_face()) put(node, h, get(face_node, face(h, tm)));
    for(halfedge_descriptor hb : border_loops(tm)) {
      for(auto h : CGAL::halfedges_around_face(hb, tm)) put(node, h, nodes);
      ++nodes;
    }
  }
  std::vector<std::pair<double, edge_descriptor>> candidates;
  for(auto e : edges(tm)) {
    const halfedge_descriptor h = halfedge(e, tm);
    if(get(in_tree, h)) continue;
    candidates.emplace_back(get(distance, source(h, tm)) + internal::edge_length(tm, vpm, h) + get(distance, target(h, tm)), e);
  }
  std::stable_sort(candidates.begin(), candidates.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  internal::Disjoint_sets dual(nodes);
  std::vector<edge_descriptor> leftover;
  for(const auto& [length, e] : candidates) {
    const halfedge_descriptor h = halfedge(e, tm);
    if(!dual.unite(get(node, h), get(node, opposite(h, tm)))) leftover.push_back(e);
  }
  timer.lap("cotree");
  // E - (V - 1) - (F + b - 1) = 2 - (V - E + F + b) = 2g on a connected manifold mesh
  CGAL_assertion(leftover.size() == 2 * r.genus);

  // 4. the loops, shortest first
  std::vector<std::pair<double, std::vector<halfedge_descriptor>>> loops;
  std::vector<vertex_descriptor> path;
  for(edge_descriptor e : leftover) {
    std::vector<halfedge_descriptor> loop = internal::tree_loop(tm, predecessor, halfedge(e, tm), path);
    double length = 0;
    for(halfedge_descriptor h : loop) length += internal::edge_length(tm, vpm, h);
    loops.emplace_back(length, std::move(loop));
  }
  std::stable_sort(loops.begin(), loops.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  for(auto& [length, loop] : loops) {
    r.loop_lengths.push_back(length);
    *out_loops++ = std::move(loop);
  }
  timer.lap("loops");
  r.outcome.fail(Status::Success, "success: " + std::to_string(loops.size()) + " loops, genus " + std::to_string(r.genus));
  return r;
}

} // namespace Mesh_parameterization
} // namespace CGAL

#endif // CGAL_MESH_PARAMETERIZATION_GLOBAL_HOMOLOGY_BASIS_H
