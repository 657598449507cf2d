// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_CUTTING_CONE_CUT_H
#define CGAL_MESH_PARAMETERIZATION_CUTTING_CONE_CUT_H

/// \file cone_cut.h
/// `cut_through_cones()`: the seams that join the cones of a closed genus-0 mesh to one another,
/// or those of a disk to its border, by a tree of shortest edge paths, so that the cut mesh is a
/// disk with every cone on its border.

#include <CGAL/Mesh_parameterization/cutting/internal/shortest_paths.h>
#include <CGAL/Mesh_parameterization/cutting/seams.h>
#include <CGAL/Mesh_parameterization/validity/check_input_mesh.h>

#include <CGAL/boost/graph/helpers.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

namespace CGAL {
namespace Mesh_parameterization {
namespace internal {

// The topology the cone methods take: a closed genus-0 mesh (closed = true) or a disk; the
// statuses of check_input_mesh() with Topology_requirement::Any, then Status::Not_a_sphere for
// a closed mesh of higher genus, Status::Several_borders and Status::Not_a_disk.
template <typename TM, typename NP>
Outcome cone_topology(const TM& tm, const NP& np, bool& closed)
{
  if(Outcome c = check_input_mesh(tm, Topology_requirement::Any, np); !c) return c;
  const auto t = mesh_topology(tm);
  closed = t.loops[0] == 0;
  if(closed && t.genus(0) > 0)
    return Outcome(Status::Not_a_sphere, "a closed mesh of genus " + std::to_string(t.genus(0)) +
                                           ": cones are placed and cut on a closed mesh of genus 0 or a disk "
                                           "(cut the handles first, cut_graph())");
  if(t.loops[0] > 1)
    return Outcome(Status::Several_borders, "the mesh has " + std::to_string(t.loops[0]) +
                                              " border loops: cones are cut on a closed mesh of genus 0 or a disk");
  if(!closed && t.genus(0) > 0) return Outcome(Status::Not_a_disk, "one border loop, but the genus is not zero");
  return Outcome();
}

// The cones of a range checked: each a vertex of tm with a face, not on a border, given once.
template <typename TM, typename VertexRange>
Outcome check_cone_vertices(const TM& tm, const VertexRange& cones)
{
  auto seen = vertex_map<bool>(tm, false);
  std::size_t k = 0;
  for(auto v : cones) {
    const std::string which = "cone " + std::to_string(k++);
    if(halfedge(v, tm) == boost::graph_traits<TM>::null_halfedge())
      return Outcome(Status::Invalid_option, which + " is a vertex with no face");
    if(CGAL::is_border(v, tm))
      return Outcome(Status::Invalid_option, which + " is a border vertex: cones must be interior vertices");
    if(get(seen, v)) return Outcome(Status::Invalid_option, which + " is given twice");
    put(seen, v, true);
  }
  return Outcome();
}

// The cones of a range of (vertex, cone angle) pairs read and checked, as the cone methods take
// them: angles positive and finite, vertices as check_cone_vertices() wants them, and on a closed
// mesh at least three whose curvatures 2 pi - angle sum to 4 pi (Gauss-Bonnet) within 1e-6, the
// rest spread evenly so that the sums agree to rounding. `curvature[k]` is that of `vertices[k]`.
template <typename TM, typename ConeRange, typename Vertex>
Outcome read_cones(const TM& tm, const ConeRange& cones, bool closed, std::vector<Vertex>& vertices,
                   std::vector<double>& curvature)
{
  constexpr double pi = std::numbers::pi;
  vertices.clear();
  curvature.clear();
  for(const auto& c : cones) {
    const double angle = double(c.second);
    if(!(angle > 0) || !std::isfinite(angle))
      return Outcome(Status::Invalid_option, "cone " + std::to_string(vertices.size()) + " has the angle " +
                                               std::to_string(angle) + ": cone angles must be positive and finite");
    vertices.push_back(c.first);
    curvature.push_back(2 * pi - angle);
  }
  if(Outcome c = check_cone_vertices(tm, vertices); !c) return c;
  if(closed) {
    double total = 0;
    for(double k : curvature) total += k;
    if(vertices.size() < 3 || !(std::abs(total - 4 * pi) <= 1e-6))
      return Outcome(Status::Invalid_option,
                     "the cone curvatures (2 pi - angle) of a closed genus-0 mesh sum to 4 pi (Gauss-Bonnet), with "
                     "three cones or more; these " + std::to_string(vertices.size()) + " sum to " + std::to_string(total));
    for(double& k : curvature) k += (4 * pi - total) / double(curvature.size());
  }
  return Outcome();
}

} // namespace internal

/// \ingroup PkgMeshParameterizationCutting
/// Computes the seams that cut `tm` through the cones `cones`, a tree of shortest edge paths
/// (Dijkstra along the 3D edge lengths), grown as in the shortest-path heuristic for Steiner
/// trees (Takahashi & Matsuyama 1980): on a closed mesh of genus 0 the tree starts at the first
/// cone, on a disk it starts at the border; the nearest cone not yet on the tree is joined to it
/// by the shortest path to any of its vertices, until every cone is on it. Each path meets the
/// tree at its first vertex only, so that the cut mesh (a `CGAL::Seam_mesh` with these seams,
/// `add_seams()`) is a disk with every cone on its border: a leaf of the tree is a cone. This is
/// the cut of `boundary_first_flattening_with_cones()`.
///
/// \tparam VertexRange a range of vertex descriptors of `tm`
/// \tparam SeamEdgeMap a writable edge → `bool` property map (the `CGAL::Seam_mesh` convention)
/// \param tm a closed mesh of genus 0 or a topological disk; it is not modified
/// \param cones the cone vertices, interior vertices of `tm`, each once: at least two on a closed
///   mesh; none on a disk gives no seam
/// \param seams receives `true` for the seam edges and `false` for the others
/// \param np optional named parameters
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{vertex_point_map} \cgalParamDefault{`get(CGAL::vertex_point, tm)`} \cgalParamNEnd
///   \cgalParamNBegin{geom_traits} \cgalParamDefault{the kernel of the vertex points} \cgalParamNEnd
/// \cgalNamedParamsEnd
/// \return a `Cut_result` (`steps` counts the paths): the statuses of `check_input_mesh()` with
///   `Topology_requirement::Any`, `Status::Not_a_sphere` (a closed mesh of higher genus),
///   `Status::Several_borders`, `Status::Not_a_disk`, `Status::Invalid_option` (a cone on a
///   border, with no face or given twice, or fewer than two cones on a closed mesh), or success
///   with the figures of the seams (`cut_statistics()`).
template <Triangle_face_graph TriangleMesh, typename VertexRange, typename SeamEdgeMap,
          typename NamedParameters = CGAL::parameters::Default_named_parameters>
  requires Seam_edge_map<SeamEdgeMap, TriangleMesh>
Cut_result cut_through_cones(const TriangleMesh& tm, const VertexRange& cones, SeamEdgeMap seams,
                             const NamedParameters& np = CGAL::parameters::default_values())
{
  using GTr = boost::graph_traits<TriangleMesh>;
  using vertex_descriptor = typename GTr::vertex_descriptor;
  const auto vpm = CGAL::parameters::choose_parameter(CGAL::parameters::get_parameter(np, CGAL::internal_np::vertex_point),
                                                      get_const_property_map(CGAL::vertex_point, tm));
  Cut_result r;
  r.method = "cut through cones (shortest paths)";
  internal::Phase_timer timer(r.outcome);
  for(auto e : edges(tm)) put(seams, e, false);
  bool closed = false;
  if(Outcome c = internal::cone_topology(tm, np, closed); !c) return Cut_result(c);
  if(Outcome c = internal::check_cone_vertices(tm, cones); !c) return Cut_result(c);
  std::vector<vertex_descriptor> remaining(std::begin(cones), std::end(cones));
  if(closed && remaining.size() < 2)
    return Cut_result(Outcome(Status::Invalid_option, "a closed mesh is cut into a disk through two cones or more, not " +
                                                        std::to_string(remaining.size())));
  timer.lap("input checks");

  // the tree, its vertices as the sources of the searches
  auto on_tree = internal::vertex_map<bool>(tm, false);
  std::vector<vertex_descriptor> tree;
  auto add = [&](vertex_descriptor v) {
    if(!get(on_tree, v)) put(on_tree, v, true), tree.push_back(v);
  };
  if(closed) add(remaining.front());
  else
    for(auto v : vertices(tm))
      if(CGAL::is_border(v, tm)) add(v);
  auto is_cone = internal::vertex_map<bool>(tm, false);
  for(auto v : remaining) put(is_cone, v, true);
  auto predecessor = internal::vertex_map<vertex_descriptor>(tm, GTr::null_vertex());
  auto distance = internal::vertex_map<double>(tm, 0.);
  const auto length = internal::edge_lengths(tm, vpm);
  auto off_tree = [&] {
    return std::count_if(remaining.begin(), remaining.end(), [&](vertex_descriptor v) { return !get(on_tree, v); });
  };
  while(off_tree() > 0) {
    // the nearest cone off the tree: the first one the search from the tree examines
    vertex_descriptor found = GTr::null_vertex();
    internal::shortest_paths(tm, tree, [&](auto e) { return length(halfedge(e, tm)); }, predecessor, distance,
                             [&](vertex_descriptor v) {
                               if(!get(is_cone, v) || get(on_tree, v)) return false;
                               found = v;
                               return true;
                             });
    if(found == GTr::null_vertex()) break;
    for(auto e : internal::path_to_source(tm, predecessor, found)) {
      put(seams, e, true);
      add(source(e, tm)), add(target(e, tm));
    }
    ++r.steps;
  }
  timer.lap("shortest paths");
  static_cast<Cut_statistics&>(r) = cut_statistics(tm, seams, np);
  return r;
}

} // namespace Mesh_parameterization
} // namespace CGAL

#endif // CGAL_MESH_PARAMETERIZATION_CUTTING_CONE_CUT_H
