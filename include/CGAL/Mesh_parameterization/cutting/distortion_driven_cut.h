// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_CUTTING_DISTORTION_DRIVEN_CUT_H
#define CGAL_MESH_PARAMETERIZATION_CUTTING_DISTORTION_DRIVEN_CUT_H

/// \file distortion_driven_cut.h
/// Gu, Gortler & Hoppe's distortion-driven cutting (2002, course §6.1.2): lengthen the seams
/// towards the point of largest stretch while the stretch goes down.

#include <CGAL/Mesh_parameterization/cutting/cut_graph.h>
#include <CGAL/Mesh_parameterization/fixed_border/barycentric_map.h>
#include <CGAL/Mesh_parameterization/fixed_border/weights/mean_value_weights.h>
#include <CGAL/Mesh_parameterization/metrics/distortion_metrics.h>

#include <CGAL/boost/graph/Seam_mesh.h>
#include <CGAL/iterator.h>

#include <boost/property_map/function_property_map.hpp>

#include <algorithm>
#include <limits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Mesh_parameterization {

namespace internal {

// The mean value map onto a circle of `tm` cut along `seams` (a disk): the L-infinity stretch
// (Sander et al.) of its worst face and, in `face_stretch`, that of every face; the outcome of
// the map if it could not be made.
template <typename TM, typename VPM, typename SeamEdgeMap, typename FaceValues>
std::pair<Outcome, double> worst_stretch_after_cut(const TM& tm, const VPM& vpm, const SeamEdgeMap& seams,
                                                   FaceValues& face_stretch)
{
  auto seam_edges = edge_map<bool>(tm, false);
  auto seam_vertices = vertex_map<bool>(tm, false);
  using Seam = CGAL::Seam_mesh<TM, decltype(seam_edges), decltype(seam_vertices)>;
  Seam seam(tm, seam_edges, seam_vertices);
  add_seams(seam, tm, seams);
  // the points of the seam mesh's vertices: those of the vertices of tm they are copies of
  using Point_3 = typename boost::property_traits<VPM>::value_type;
  const auto seam_points = boost::make_function_property_map<typename boost::graph_traits<Seam>::vertex_descriptor, Point_3>(
    [&](typename boost::graph_traits<Seam>::vertex_descriptor v) {
      const typename boost::graph_traits<TM>::halfedge_descriptor h = v;
      return Point_3(get(vpm, target(h, tm)));
    });
  // uv on the halfedges of the underlying mesh, the vertices of the seam mesh
  using Point_2 = typename CGAL::Kernel_traits<Point_3>::Kernel::Point_2;
  auto uv = halfedge_map<Point_2>(tm, Point_2(0, 0));
  const Result map = barycentric_map(seam, uv, parameters::weights(Mean_value_weights{})
                                                 .check_validity(Validity_check::none)
                                                 .vertex_point_map(seam_points));
  if(!map) return {map.outcome, std::numeric_limits<double>::infinity()};
  auto distortion = face_map<Face_distortion>(tm, Face_distortion{});
  const Distortion_metrics m =
    distortion_metrics(seam, uv, parameters::face_distortion_map(distortion).vertex_point_map(seam_points));
  for(auto f : faces(tm)) put(face_stretch, f, get(distortion, f).linf_stretch);
  return {Outcome(), m.linf_stretch.max};
}

} // namespace internal

/// \ingroup PkgMeshParameterizationCutting
/// Lengthens the seams of `seams` (which must already cut `tm` into a disk, as those of
/// `cut_graph()`) by Gu, Gortler & Hoppe's distortion-driven rule (2002, course §6.1.2): map
/// the cut mesh with mean value weights onto a circle, find the vertex off the seams and
/// borders whose faces have the largest L∞ stretch (Sander et al.), and cut the shortest path
/// of edges from the seams or borders to it. A step is kept only if it lowers the largest L∞
/// stretch (if it does not, the next two worst vertices are tried); the cut stops when no
/// step does, when the stretch is below `tolerance`, or after `maximum_iterations` steps. The
/// mesh stays a disk: each step cuts a path from the border to an interior vertex.
///
/// The stretch after each step is an optional output, so it is a named parameter that takes an
/// output iterator (`worst_stretch_output`), as CGAL's newer functions take their optional
/// outputs and visitors; the main output, the seams, stays positional.
///
/// \tparam SeamEdgeMap a readable and writable edge → `bool` property map
/// \param tm a connected, oriented, manifold triangle mesh (the cut mesh is mapped as a whole,
///   so a mesh of several components is refused: cut each one on its own,
///   `CGAL::Polygon_mesh_processing::split_connected_components()`); it is not modified
/// \param seams the seams, which make `tm` a disk; edges are added to them
/// \param np optional named parameters
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{maximum_iterations} \cgalParamDescription{the most steps} \cgalParamDefault{20} \cgalParamNEnd
///   \cgalParamNBegin{tolerance} \cgalParamDescription{the largest L∞ stretch at which the cut
///     stops} \cgalParamDefault{1} \cgalParamNEnd
///   \cgalParamNBegin{worst_stretch_output} \cgalParamDescription{an output iterator of `double`
///     that receives the largest L∞ stretch before the first step and after each kept one (a
///     decreasing sequence of `steps + 1` values)} \cgalParamDefault{none} \cgalParamNEnd
///   \cgalParamNBegin{vertex_point_map} \cgalParamDefault{`get(CGAL::vertex_point, tm)`} \cgalParamNEnd
///   \cgalParamNBegin{geom_traits} \cgalParamDefault{the kernel of the vertex points} \cgalParamNEnd
/// \cgalNamedParamsEnd
/// \return a `Cut_result` with the figures of the seams, whose `steps` are the steps kept: the
///   statuses of `check_input_mesh()` with `Topology_requirement::Any`, `Status::Invalid_option`
///   if the seams do not make a disk, or the status of the first mean value map if it fails
template <Triangle_face_graph TriangleMesh, typename SeamEdgeMap,
          typename NamedParameters = CGAL::parameters::Default_named_parameters>
  requires Seam_edge_map<SeamEdgeMap, TriangleMesh>
Cut_result distortion_driven_cut(const TriangleMesh& tm, SeamEdgeMap seams,
                                 const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  using GTr = boost::graph_traits<TriangleMesh>;
  using vertex_descriptor = typename GTr::vertex_descriptor;
  const auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                    get_const_property_map(CGAL::vertex_point, tm));
  const int max_steps = int(choose_parameter(get_parameter(np, internal_np::maximum_iterations), 20));
  const double stretch_target = double(choose_parameter(get_parameter(np, internal_np::tolerance), 1.));
  auto worst_stretch = choose_parameter(get_parameter(np, internal_np::worst_stretch_output), CGAL::Emptyset_iterator());
  Cut_result r;
  r.method = "distortion-driven cut (Gu et al. 2002)";
  internal::Phase_timer timer(r.outcome);
  if(Outcome c = check_input_mesh(tm, Topology_requirement::Any, np); !c) return Cut_result(c);
  if(!internal::seams_make_disks(tm, seams, 1))
    return Cut_result(Outcome(Status::Invalid_option, "the seams do not cut the mesh into a disk"));

  auto face_stretch = internal::face_map<double>(tm, 0.);
  const auto [map, first] = internal::worst_stretch_after_cut(tm, vpm, seams, face_stretch);
  if(!map) return Cut_result(Outcome(map.status(), "the mean value map of the cut mesh failed: " + map.message()));
  double worst = first;
  *worst_stretch++ = worst;
  auto predecessor = internal::vertex_map<vertex_descriptor>(tm, GTr::null_vertex());
  auto distance = internal::vertex_map<double>(tm, 0.);
  auto on_cut = internal::vertex_map<bool>(tm, false);
  auto trial = internal::face_map<double>(tm, 0.);
  for(int step = 0; step < max_steps && worst > stretch_target; ++step) {
    // the vertices off the cut whose faces stretch most, worst first
    internal::mark_cut_vertices(tm, seams, on_cut);
    std::vector<std::pair<double, vertex_descriptor>> candidates;
    for(auto v : vertices(tm)) {
      if(get(on_cut, v) || halfedge(v, tm) == GTr::null_halfedge()) continue;
      double s = 0;
      for(auto f : CGAL::faces_around_target(halfedge(v, tm), tm))
        if(f != GTr::null_face()) s = std::max(s, get(face_stretch, f));
      candidates.emplace_back(s, v);
    }
    const std::size_t tries = std::min<std::size_t>(3, candidates.size());
    std::partial_sort(candidates.begin(), candidates.begin() + std::ptrdiff_t(tries), candidates.end(),
                      [](const auto& a, const auto& b) { return a.first > b.first; });
    // cut towards the worst one; if that does not help, towards the next (at most three)
    bool improved = false;
    for(std::size_t c = 0; c < tries && !improved; ++c) {
      const vertex_descriptor apex = candidates[c].second;
      // the shortest path from the cut to it
      const auto path = internal::shortest_path_to_cut(tm, internal::edge_lengths(tm, vpm), apex, on_cut, predecessor, distance);
      if(path.empty()) break;
      for(auto e : path) put(seams, e, true);
      const double after = internal::worst_stretch_after_cut(tm, vpm, seams, trial).second;
      if(!(after < worst)) { // no better (or no map): undo this path, whose edges were off the cut
        for(auto e : path) put(seams, e, false);
        continue;
      }
      improved = true;
      worst = after;
      *worst_stretch++ = worst;
      for(auto f : faces(tm)) put(face_stretch, f, get(trial, f));
      ++r.steps;
    }
    if(!improved) break;
  }
  timer.lap("cutting");
  static_cast<Cut_statistics&>(r) = cut_statistics(tm, seams, np);
  return r;
}

} // namespace Mesh_parameterization
} // namespace CGAL

#endif
