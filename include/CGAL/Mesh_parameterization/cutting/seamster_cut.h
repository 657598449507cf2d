// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_CUTTING_SEAMSTER_CUT_H
#define CGAL_MESH_PARAMETERIZATION_CUTTING_SEAMSTER_CUT_H

/// \file seamster_cut.h
/// Seamster (Sheffer & Hart 2002, course §6.1.2): seams from the cut to the vertices where the
/// surface curves most, so that a flattening does not have to stretch around them.

#include <CGAL/Mesh_parameterization/cutting/cut_graph.h>
#include <CGAL/Mesh_parameterization/internal/one_ring.h>

#include <CGAL/iterator.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Mesh_parameterization {
namespace internal {

// The angle defect of every vertex with a face: 2 pi (pi on a border) minus its corner angles:
// the Gaussian curvature concentrated at the vertex.
template <typename TM, typename VPM, typename DefectMap>
void angle_defects(const TM& tm, const VPM& vpm, DefectMap defect)
{
  auto point = [&](auto v) {
    const auto a = to_array(get(vpm, v));
    return Eigen::Vector3d(a[0], a[1], a[2]);
  };
  for(auto v : vertices(tm)) put(defect, v, is_border(v, tm) ? std::numbers::pi : 2 * std::numbers::pi);
  for(auto h : halfedges(tm)) {
    if(is_border(h, tm)) continue;
    const auto v = target(h, tm);
    put(defect, v, get(defect, v) - angle_at(point(v), point(source(h, tm)), point(target(next(h, tm), tm))));
  }
}

} // namespace internal

/// \ingroup PkgMeshParameterizationCutting
/// Lengthens the seams of `seams` (which must already cut each component of `tm` into a disk, as
/// those of `cut_graph()`) by the rule of Seamster (Sheffer & Hart 2002, course §6.1.2): the
/// extremities are the vertices off the seams and borders whose angle defect is a local maximum
/// and the positive curvature of whose star (the positive defects of the vertex and its
/// neighbours, less dependent on the resolution than the vertex's own) is at least `tolerance`;
/// from the most curved one down, each is joined to the seams of its component by the shortest
/// path of edges (a Steiner tree grown by shortest paths, so that every path leaves the cut at
/// one vertex and the mesh stays a disk). A flattening then opens the cut at the extremities
/// instead of stretching around them.
///
/// Seamster also weighs the lengths by visibility, to hide the seams. Given a
/// `vertex_visibility_map` (from `vertex_visibility()`, or one the caller paints: values in
/// [0, 1]), each edge's length is multiplied by \f$0.1 + 0.9\,\bar v\f$, \f$\bar v\f$ the mean
/// visibility of its two vertices, so that a path through what nobody sees costs a tenth of one
/// in plain view; the paths to the extremities follow these lengths, and then every chain of
/// seams between two branch points (the given seams included) is replaced by the shortest path
/// of these lengths between its ends when that keeps the mesh a disk, as `cut_graph()` shortens
/// its chains: the seams move into the folds and hollows of the surface.
///
/// The extremities are an optional output, so they go to an output iterator given as a named
/// parameter (`extremities_output`), as CGAL's newer functions take their optional outputs and
/// visitors; the main output, the seams, stays positional.
///
/// \tparam SeamEdgeMap a readable and writable edge → `bool` property map
/// \param tm an oriented, manifold triangle mesh, of one or several components; it is not modified
/// \param seams the seams, which make each component of `tm` a disk; edges are added to them
/// \param np optional named parameters
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{maximum_iterations} \cgalParamDescription{the most extremities joined}
///     \cgalParamDefault{16} \cgalParamNEnd
///   \cgalParamNBegin{tolerance} \cgalParamDescription{the smallest positive curvature of the star
///     of an extremity, in radians} \cgalParamDefault{π/2} \cgalParamNEnd
///   \cgalParamNBegin{extremities_output} \cgalParamDescription{an output iterator of vertex
///     descriptors of `tm` that receives the extremities joined, most curved first}
///     \cgalParamDefault{none} \cgalParamNEnd
///   \cgalParamNBegin{vertex_visibility_map} \cgalParamDescription{a readable vertex → `double`
///     property map of the visibility of the vertices, in [0, 1], by which the lengths are
///     weighed} \cgalParamDefault{none: the 3D lengths} \cgalParamNEnd
///   \cgalParamNBegin{vertex_point_map} \cgalParamDefault{`get(CGAL::vertex_point, tm)`} \cgalParamNEnd
///   \cgalParamNBegin{geom_traits} \cgalParamDefault{the kernel of the vertex points} \cgalParamNEnd
/// \cgalNamedParamsEnd
/// \return a `Cut_result` with the figures of the seams (`steps`: the extremities joined): the
///   statuses of `check_input_mesh()` with `Topology_requirement::Any` other than
///   `Status::Several_components`, or `Status::Invalid_option` if the seams do not make each
///   component a disk or the options are not positive
template <Triangle_face_graph TriangleMesh, typename SeamEdgeMap,
          typename NamedParameters = CGAL::parameters::Default_named_parameters>
  requires Seam_edge_map<SeamEdgeMap, TriangleMesh>
Cut_result seamster_cut(const TriangleMesh& tm, SeamEdgeMap seams,
                        const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  using GTr = boost::graph_traits<TriangleMesh>;
  using vertex_descriptor = typename GTr::vertex_descriptor;
  const auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                    get_const_property_map(CGAL::vertex_point, tm));
  const double most = double(choose_parameter(get_parameter(np, internal_np::maximum_iterations), 16));
  const double threshold = double(choose_parameter(get_parameter(np, internal_np::tolerance), std::numbers::pi / 2));
  auto extremities = choose_parameter(get_parameter(np, internal_np::extremities_output), CGAL::Emptyset_iterator());
  const auto visibility = get_parameter(np, internal_np::vertex_visibility_map);
  constexpr bool weighs = !std::is_same_v<std::remove_cv_t<decltype(visibility)>, CGAL::internal_np::Param_not_found>;
  auto length = [&](typename GTr::halfedge_descriptor h) {
    const double l = internal::edge_length(tm, vpm, h);
    if constexpr(weighs) {
      const double v = 0.5 * (double(get(visibility, source(h, tm))) + double(get(visibility, target(h, tm))));
      return l * (0.1 + 0.9 * std::clamp(v, 0., 1.));
    } else {
      return l;
    }
  };
  Cut_result r;
  r.method = "Seamster cut (Sheffer & Hart 2002)";
  internal::Phase_timer timer(r.outcome);
  if(Outcome c = check_input_mesh(tm, Topology_requirement::Any, np);
     !c && c.status() != Status::Several_components)
    return Cut_result(c);
  if(!(most >= 0) || !(threshold > 0))
    return Cut_result(Outcome(Status::Invalid_option, "the number of extremities and the curvature must be positive"));
  if(!internal::seams_make_disks(tm, seams, internal::mesh_topology(tm).count()))
    return Cut_result(Outcome(Status::Invalid_option, "the seams do not cut each component of the mesh into a disk"));
  auto on_cut = internal::vertex_map<bool>(tm, false);
  internal::mark_cut_vertices(tm, seams, on_cut);

  // the curvature of each star, and its local maxima off the cut
  auto defect = internal::vertex_map<double>(tm, 0.);
  internal::angle_defects(tm, vpm, defect);
  auto star = internal::vertex_map<double>(tm, 0.);
  for(auto v : vertices(tm)) {
    if(halfedge(v, tm) == GTr::null_halfedge()) continue;
    // the positive curvature only: the saddles around the base of a spike would cancel its tip
    double k = std::max(get(defect, v), 0.);
    for(auto h : CGAL::halfedges_around_target(halfedge(v, tm), tm)) k += std::max(get(defect, source(h, tm)), 0.);
    put(star, v, k);
  }
  std::vector<std::pair<double, vertex_descriptor>> candidates;
  for(auto v : vertices(tm)) {
    if(halfedge(v, tm) == GTr::null_halfedge() || get(on_cut, v) || get(star, v) < threshold) continue;
    // a maximum of the vertex's own defect (the tip itself: its neighbours may have larger
    // stars, which include the tip), ties going to the first vertex
    bool maximum = true;
    for(auto h : CGAL::halfedges_around_target(halfedge(v, tm), tm)) {
      const vertex_descriptor w = source(h, tm);
      if(get(defect, w) > get(defect, v) || (get(defect, w) == get(defect, v) && w < v)) maximum = false;
    }
    if(maximum) candidates.emplace_back(get(star, v), v);
  }
  std::sort(candidates.begin(), candidates.end(), [](const auto& a, const auto& b) {
    return a.first > b.first || (a.first == b.first && a.second < b.second);
  });

  // join them, most curved first, each by the shortest path to the cut grown so far
  auto predecessor = internal::vertex_map<vertex_descriptor>(tm, GTr::null_vertex());
  auto distance = internal::vertex_map<double>(tm, 0.);
  for(const auto& candidate : candidates) {
    if(double(r.steps) >= most) break;
    const vertex_descriptor apex = candidate.second;
    if(get(on_cut, apex)) continue; // an earlier path went through it
    const auto path = internal::shortest_path_to_cut(tm, length, apex, on_cut, predecessor, distance);
    if(path.empty()) continue;
    for(auto e : path) {
      put(seams, e, true);
      put(on_cut, source(e, tm), true), put(on_cut, target(e, tm), true);
    }
    *extremities++ = apex;
    ++r.steps;
  }
  timer.lap("cutting");
  if constexpr(weighs) {
    internal::shorten_cut_chains(tm, length, seams, internal::mesh_topology(tm).count());
    timer.lap("seams moved out of sight");
  }
  static_cast<Cut_statistics&>(r) = cut_statistics(tm, seams, np);
  return r;
}

} // namespace Mesh_parameterization
} // namespace CGAL

#endif
