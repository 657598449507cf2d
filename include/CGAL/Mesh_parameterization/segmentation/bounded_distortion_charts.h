// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_SEGMENTATION_BOUNDED_DISTORTION_CHARTS_H
#define CGAL_MESH_PARAMETERIZATION_SEGMENTATION_BOUNDED_DISTORTION_CHARTS_H

/// \file bounded_distortion_charts.h
/// Simultaneous cutting and parameterization with a distortion bound (Sorkine, Cohen-Or,
/// Goldenthal & Lischinski 2002; course §6.1.2): charts grown vertex by vertex, each flattened
/// as it grows, the mesh cut wherever a face would exceed the bound.

#include <CGAL/Mesh_parameterization/concepts.h>
#include <CGAL/Mesh_parameterization/internal/named_parameters_helpers.h>
#include <CGAL/Mesh_parameterization/metrics/face_jacobian.h>
#include <CGAL/Mesh_parameterization/result.h>
#include <CGAL/Mesh_parameterization/segmentation/face_chart_map.h>
#include <CGAL/Mesh_parameterization/segmentation/internal/bounded_distortion_grower.h>
#include <CGAL/Mesh_parameterization/validity/check_input_mesh.h>

#include <CGAL/boost/graph/iterator.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Mesh_parameterization {

/// \ingroup PkgMeshParameterizationSegmentation
/// The distortion of a face in Sorkine et al. 2002: \f$D = \max(\sigma_1, 1/\sigma_2)\f$ for
/// the singular values \f$\sigma_1 \ge \sigma_2\f$ of the Jacobian of its map (`Face_jacobian`).
/// It treats stretching and shrinking alike and does not depend on the direction of the map
/// (surface → plane or plane → surface: the inverse has singular values \f$1/\sigma_2 \ge
/// 1/\sigma_1\f$, and the same \f$D\f$). It is 1 exactly for an isometry and grows with the
/// largest stretch or shrink along any direction. Infinite for a face that is flipped or
/// degenerate in uv, or of zero 3D area.
inline double sorkine_distortion(const Face_jacobian& fj) { return internal::sorkine_distortion_of(fj); }

/// \ingroup PkgMeshParameterizationSegmentation
/// The figures of one chart of `bounded_distortion_charts()`.
struct Bounded_distortion_chart
{
  /// number of faces
  std::size_t faces = 0;
  /// 3D area
  double area = 0;
  /// the largest distortion `sorkine_distortion()` of a face of the chart
  double worst_distortion = 0;
  /// the mean distortion of its faces, weighted by their 3D areas
  double mean_distortion = 0;
};

/// \ingroup PkgMeshParameterizationSegmentation
/// What `bounded_distortion_charts()` did: its `outcome` (status, message, time of each phase)
/// and, on success, the charts with their distortion. Converts to `true` exactly when the
/// status is `Status::Success`.
class Bounded_distortion_result : public Outcome_accessors<Bounded_distortion_result>
{
public:
  /// a successful result with no chart
  Bounded_distortion_result() = default;
  /// a result with this outcome and no chart
  Bounded_distortion_result(Outcome o) : outcome(std::move(o)) {}

  /// the status, the message and the timings (phases `"checks"`, `"charts"`, `"output"`)
  Outcome outcome;
  /// the bound on the distortion of every face (named parameter `stretch_bound`)
  double bound = 0;
  /// number of charts; the chart ids of the face chart map are 0 to `number_of_charts - 1`
  std::size_t number_of_charts = 0;
  /// the figures of each chart, indexed by chart id
  std::vector<Bounded_distortion_chart> charts;
  /// the largest distortion of a face over all charts
  double worst_distortion = 0;
  /// number of faces whose distortion is above `bound` (0 on success)
  std::size_t faces_above_bound = 0;
  /// 3D length of the seams: the edges whose two faces are in different charts
  double seam_length = 0;
};

/// \ingroup PkgMeshParameterizationSegmentation
/// Cuts `tm` into charts and maps each into the plane at once, so that the distortion of every
/// face stays under a bound (Sorkine, Cohen-Or, Goldenthal & Lischinski 2002
/// \cgalCite{Sorkine2002}; course §6.1.2).
///
/// The distortion of a face is that of the paper, \f$D = \max(\sigma_1, 1/\sigma_2)\f$ for the
/// singular values \f$\sigma_1 \ge \sigma_2\f$ of its map (`sorkine_distortion()`): 1 for an
/// isometry, \f$\ge 1\f$ always, and at most the bound \f$B\f$ (`stretch_bound`) means that no
/// direction of the face is stretched or shrunk by more than a factor \f$B\f$. The uv are in the
/// units of the mesh: a chart is an (almost) isometric copy of its part of the surface.
///
/// A chart starts from a seed face laid flat and grows by adding the vertices of its front one
/// at a time. The vertex with the most faces to add (those whose other two corners are already in
/// the chart, a run of consecutive faces around it) comes first, the one with the least
/// distortion among equals; it is placed where the largest distortion of its new faces is
/// smallest (a local optimization by Nelder-Mead from the isometric placements of the faces).
/// The faces join the chart only if each is counterclockwise (exact orientation test), its
/// distortion is at most \f$B\f$, its uv triangle does not overlap any face of the chart (exact
/// tests against the chart's faces near it, found in a uniform grid) and the new border does not
/// cross or touch the chart's border; otherwise the vertex is left for later, when more of its
/// neighbours are placed, or for another chart. A face whose three corners are already in the
/// chart and two of whose edges are on its border fills that notch under the same tests. A
/// chart ends when no vertex of its front can be added: the mesh is cut there. The next seed is
/// the first face still without a chart across the border of the charts made so far, so that
/// the charts follow each other over the surface; each connected component gets its own.
///
/// Every chart is therefore an edge-connected topological disk (vertex additions along an open
/// run of border edges and notch fillings keep it one), its map is a bijection onto a simple
/// polygon, and every face meets the bound. The paper's price is the charts' borders, which can
/// be long and ragged: there is no smoothing of the cuts.
///
/// \tparam TriangleMesh a model of `Triangle_face_graph`
/// \tparam FaceChartMap a model of `Face_chart_map`
/// \tparam CornerUvMap a model of `Corner_uv_output_map`
/// \param tm a triangle mesh, manifold, possibly closed, of any genus, of several components;
///   it is not modified
/// \param face_chart_map receives the chart id of every face, 0 to
///   `Bounded_distortion_result::number_of_charts - 1`
/// \param uv receives the uv of every corner (every halfedge that has a face), each chart in its
///   own frame (charts overlap each other in the plane; `pack_charts()` places them apart)
/// \param np optional named parameters among those listed below
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{stretch_bound}
///     \cgalParamDescription{the bound \f$B\f$ on the distortion of every face, finite and above 1}
///     \cgalParamDefault{2}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_point_map} \cgalParamDefault{`get(CGAL::vertex_point, tm)`} \cgalParamNEnd
///   \cgalParamNBegin{geom_traits} \cgalParamDefault{the kernel of the vertex points} \cgalParamNEnd
/// \cgalNamedParamsEnd
/// \return a `Bounded_distortion_result`. `Status::Invalid_option` for a bound that is not
///   finite or not above 1; the statuses of `check_input_mesh()` (an empty mesh, a face that is
///   not a triangle, a non-finite coordinate, a non-manifold vertex, and `Status::Degenerate_face`
///   for a face of zero area, whose distortion is infinite in any map); in these cases nothing
///   is written. Several components are accepted.
template <Triangle_face_graph TriangleMesh, Face_chart_map<TriangleMesh> FaceChartMap, typename CornerUvMap,
          typename NamedParameters = CGAL::parameters::Default_named_parameters>
  requires Corner_uv_output_map<CornerUvMap, TriangleMesh>
Bounded_distortion_result bounded_distortion_charts(const TriangleMesh& tm, FaceChartMap face_chart_map, CornerUvMap uv,
                                                    const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  using halfedge_descriptor = typename boost::graph_traits<TriangleMesh>::halfedge_descriptor;
  using face_descriptor = typename boost::graph_traits<TriangleMesh>::face_descriptor;
  using Uv = typename boost::property_traits<CornerUvMap>::value_type;

  Bounded_distortion_result result;
  internal::Phase_timer timer(result.outcome);
  const auto refuse = [&](Status status, std::string message) {
    result.outcome.fail(status, std::move(message));
    return result;
  };
  result.bound = double(choose_parameter(get_parameter(np, internal_np::stretch_bound), 2.));
  if(!std::isfinite(result.bound) || !(result.bound > 1))
    return refuse(Status::Invalid_option, "stretch_bound must be finite and above 1 (the distortion of an isometry)");
  const auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                    get_const_property_map(CGAL::vertex_point, tm));
  {
    // zero-area faces are refused (no mollification): their distortion is infinite in any map
    const Outcome checked = check_input_mesh(
      tm, Topology_requirement::Any,
      internal::with_parameter<internal_np::mollification_factor_t>(
        internal::with_parameter<internal_np::stretch_bound_t>(np, result.bound), 0.));
    if(!checked && checked.status() != Status::Several_components) {
      if(checked.status() == Status::Degenerate_face)
        return refuse(checked.status(), checked.message() + "; a face of zero area has no bounded distortion");
      return refuse(checked.status(), checked.message());
    }
  }
  timer.lap("checks");

  // the indexed copy
  internal::Indexed_triangles m;
  auto vertex_index = internal::vertex_map<std::uint32_t>(tm, 0);
  for(auto v : vertices(tm)) {
    put(vertex_index, v, std::uint32_t(m.point.size()));
    m.point.push_back(internal::to_array(get(vpm, v)));
  }
  std::vector<face_descriptor> face_list;
  auto face_index = internal::face_map<std::int64_t>(tm, -1);
  for(auto f : faces(tm)) {
    put(face_index, f, std::int64_t(face_list.size()));
    face_list.push_back(f);
  }
  for(face_descriptor f : face_list) {
    const halfedge_descriptor h0 = halfedge(f, tm), h1 = next(h0, tm), h2 = next(h1, tm);
    m.tri.push_back({get(vertex_index, source(h0, tm)), get(vertex_index, target(h0, tm)), get(vertex_index, target(h1, tm))});
    std::array<std::int64_t, 3> across{-1, -1, -1};
    const std::array<halfedge_descriptor, 3> hs{h0, h1, h2};
    for(int i = 0; i < 3; ++i) {
      const halfedge_descriptor o = opposite(hs[i], tm);
      if(!is_border(o, tm)) across[i] = get(face_index, face(o, tm));
    }
    m.across.push_back(across);
  }
  m.finish();

  internal::Bounded_distortion_grower grower(m, result.bound);
  grower.run();
  timer.lap("charts");

  // the output and the figures
  result.number_of_charts = grower.number_of_charts();
  result.charts.assign(result.number_of_charts, Bounded_distortion_chart());
  const auto& chart_of = grower.chart_of();
  const auto& corner_uv = grower.corner_uv();
  for(std::size_t k = 0; k < face_list.size(); ++k) {
    const face_descriptor f = face_list[k];
    const std::size_t c = std::size_t(chart_of[k]);
    put(face_chart_map, f, c);
    const halfedge_descriptor h0 = halfedge(f, tm), h1 = next(h0, tm), h2 = next(h1, tm);
    // the halfedge hs[i] ends at corner i + 1
    const std::array<halfedge_descriptor, 3> hs{h0, h1, h2};
    for(int i = 0; i < 3; ++i) {
      const auto& q = corner_uv[3 * k + (i + 1) % 3];
      put(uv, hs[i], Uv(q[0], q[1]));
    }
    const auto& t = m.tri[k];
    const Face_jacobian fj = face_jacobian(m.point[t[0]], m.point[t[1]], m.point[t[2]], corner_uv[3 * k],
                                           corner_uv[3 * k + 1], corner_uv[3 * k + 2]);
    const double d = sorkine_distortion(fj);
    Bounded_distortion_chart& chart = result.charts[c];
    ++chart.faces;
    chart.area += fj.area;
    chart.worst_distortion = std::max(chart.worst_distortion, d);
    chart.mean_distortion += fj.area * d;
    result.worst_distortion = std::max(result.worst_distortion, d);
    if(!(d <= result.bound)) ++result.faces_above_bound;
    for(int i = 0; i < 3; ++i) {
      const std::int64_t g = m.across[k][i];
      if(g > std::int64_t(k) && chart_of[g] != chart_of[k]) {
        const auto &p = m.point[t[i]], &r = m.point[t[(i + 1) % 3]];
        result.seam_length += std::sqrt((p[0] - r[0]) * (p[0] - r[0]) + (p[1] - r[1]) * (p[1] - r[1]) + (p[2] - r[2]) * (p[2] - r[2]));
      }
    }
  }
  for(Bounded_distortion_chart& chart : result.charts)
    if(chart.area > 0) chart.mean_distortion /= chart.area;
  timer.lap("output");

  const std::string summary = std::to_string(result.number_of_charts) + " charts, largest distortion " +
                              std::to_string(result.worst_distortion) + " (bound " + std::to_string(result.bound) + ")";
  if(result.faces_above_bound > 0)
    return refuse(Status::Invalid_map, std::to_string(result.faces_above_bound) +
                                         " faces could not be flattened within the bound even alone (" + summary +
                                         "); the uv are written");
  result.outcome.fail(Status::Success, summary);
  return result;
}

} // namespace Mesh_parameterization
} // namespace CGAL

#endif
