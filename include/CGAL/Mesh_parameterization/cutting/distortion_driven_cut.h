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

#include <algorithm>
#include <vector>

namespace CGAL {
namespace Mesh_parameterization {

namespace internal {

// The L-infinity stretch (Sander et al.) of the worst face of the mean value map of `tm` cut
// along `seams` onto a circle, and that of every face; infinity if the map cannot be made.
template <typename TM, typename SeamEdgeMap, typename FaceValues>
double worst_stretch_after_cut(const TM& tm, const SeamEdgeMap& seams, FaceValues& face_stretch)
{
  auto seam_edges = edge_map<bool>(tm, false);
  auto seam_vertices = vertex_map<bool>(tm, false);
  using Seam = CGAL::Seam_mesh<TM, decltype(seam_edges), decltype(seam_vertices)>;
  Seam seam(tm, seam_edges, seam_vertices);
  add_seams(seam, tm, seams);
  // uv on the halfedges of the underlying mesh, the vertices of the seam mesh
  using Point_2 = typename CGAL::GetGeomTraits<TM>::type::Point_2;
  auto uv = halfedge_map<Point_2>(tm, Point_2(0, 0));
  if(!barycentric_map(seam, uv, parameters::weights(Mean_value_weights{}).check_validity(Validity_check::none)))
    return std::numeric_limits<double>::infinity();
  auto distortion = face_map<Face_distortion>(tm, Face_distortion{});
  const Distortion_metrics m = distortion_metrics(seam, uv, parameters::face_distortion_map(distortion));
  for(auto f : faces(tm)) put(face_stretch, f, get(distortion, f).linf_stretch);
  return m.linf_stretch.max;
}

} // namespace internal

/// \ingroup PkgMeshParameterizationCutting
/// Lengthens the seams of `seams` (which must already cut `tm` into a disk, as those of
/// `cut_graph()`) by Gu, Gortler & Hoppe's distortion-driven rule (2002, course §6.1.2): map
/// the cut mesh with mean value weights onto a circle, find the vertex off the seams and
/// borders whose faces have the largest L∞ stretch (Sander et al.), and cut the shortest path
/// of edges from the seams or borders to it. A step is kept only if it lowers the largest L∞
/// stretch (if it does not, the next two worst vertices are tried); the cut stops when no
/// step does, when the stretch is below
/// `tolerance`, or after `maximum_iterations` steps. The mesh stays a disk: each step cuts a
/// path from the border to an interior vertex.
///
/// \param tm a connected, oriented, manifold triangle mesh; it is not modified
/// \param seams an edge → `bool` map of seams that make `tm` a disk; edges are added to it
/// \param np optional named parameters: `maximum_iterations` (steps, default 20), `tolerance`
///   (the L∞ stretch to reach, default 1), `vertex_point_map`
/// \return a `Cut_result` with the seams' count and length, whose `iterations` are the steps
///   kept; `worst_stretch` receives the largest L∞ stretch before the first step and after
///   each kept one (decreasing)
template <Triangle_face_graph TriangleMesh, typename SeamEdgeMap,
          typename NamedParameters = CGAL::parameters::Default_named_parameters>
Cut_result distortion_driven_cut(const TriangleMesh& tm, SeamEdgeMap seams, std::vector<double>& worst_stretch,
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
  Cut_result r;
  r.method = "distortion-driven cut (Gu et al. 2002)";
  internal::Phase_timer timer(r.outcome);
  worst_stretch.clear();
  if(Outcome c = check_input_mesh(tm, Topology_requirement::Any, np); !c) return Cut_result(c);

  auto face_stretch = internal::face_map<double>(tm, 0.);
  double worst = internal::worst_stretch_after_cut(tm, seams, face_stretch);
  if(!std::isfinite(worst))
    return Cut_result(Outcome(Status::Invalid_option, "the seams do not cut the mesh into a disk"));
  worst_stretch.push_back(worst);
  auto predecessor = internal::vertex_map<vertex_descriptor>(tm, GTr::null_vertex());
  auto distance = internal::vertex_map<double>(tm, 0.);
  for(int step = 0; step < max_steps && worst > stretch_target; ++step) {
    // the vertices off the cut whose faces stretch most, worst first
    auto on_cut = internal::vertex_map<bool>(tm, false);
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
      const auto path = internal::shortest_path_to_cut(tm, vpm, apex, on_cut, predecessor, distance);
      if(path.empty()) break;
      for(auto e : path) put(seams, e, true);
      auto trial = internal::face_map<double>(tm, 0.);
      const double after = internal::worst_stretch_after_cut(tm, seams, trial);
      if(!(after < worst)) { // no better: undo this path
        for(auto e : path) put(seams, e, false);
        continue;
      }
      improved = true;
      worst = after;
      worst_stretch.push_back(worst);
      for(auto f : faces(tm)) put(face_stretch, f, get(trial, f));
      ++r.steps;
    }
    if(!improved) break;
  }
  for(auto e : edges(tm))
    if(get(seams, e)) {
      ++r.cut_edges;
      r.cut_length += internal::edge_length(tm, vpm, halfedge(e, tm));
    }
  timer.lap("cutting");
  return r;
}

} // namespace Mesh_parameterization
} // namespace CGAL

#endif
