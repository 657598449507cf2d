// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_SEGMENTATION_SEGMENT_INTO_CHARTS_H
#define CGAL_MESH_PARAMETERIZATION_SEGMENTATION_SEGMENT_INTO_CHARTS_H

/// \file segment_into_charts.h
/// `segment_into_charts()`: every face gets a chart, every chart is an edge-connected
/// topological disk (course §6.1), whatever strategy drew the raw charts.

#include <CGAL/Mesh_parameterization/internal/named_parameters_helpers.h>
#include <CGAL/Mesh_parameterization/result.h>
#include <CGAL/Mesh_parameterization/segmentation/d_charts.h>
#include <CGAL/Mesh_parameterization/segmentation/face_chart_map.h>
#include <CGAL/Mesh_parameterization/segmentation/feature_charts.h>
#include <CGAL/Mesh_parameterization/segmentation/internal/chart_partition.h>
#include <CGAL/Mesh_parameterization/segmentation/internal/face_area_vector.h>
#include <CGAL/Mesh_parameterization/segmentation/iso_charts.h>
#include <CGAL/Mesh_parameterization/segmentation/segmentation_result.h>
#include <CGAL/Mesh_parameterization/segmentation/vsa_charts.h>
#include <CGAL/Mesh_parameterization/validity/check_input_mesh.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Mesh_parameterization {

namespace internal {

// The body of segment_into_charts(), the raw charts drawn by `draw_raw_charts(raw)`, which
// labels every face 0..n-1 in `raw` and returns n. segment_into_charts() passes its run-time
// switch over every strategy; a caller that needs one strategy only (the atlas's splits, by VSA)
// passes that one and so does not instantiate the others, the largest templates of the package.
template <typename TriangleMesh, typename FaceChartMap, typename NamedParameters, typename DrawRawCharts>
Segmentation_result segment_into_charts_by(const TriangleMesh& tm, FaceChartMap face_chart_map,
                                           const NamedParameters& np, Segmentation_strategy strategy,
                                           DrawRawCharts draw_raw_charts)
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  const auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                    get_const_property_map(CGAL::vertex_point, tm));
  const std::size_t minimum_chart_size =
    choose_parameter(get_parameter(np, CGAL::internal_np::minimum_chart_size), std::size_t(0));

  Segmentation_result result;
  result.strategy = std::string(to_string(strategy));
  internal::Phase_timer timer(result.outcome);
  const auto refuse = [&](Status status, std::string message) {
    result.outcome.fail(status, std::move(message));
    return result;
  };

  if constexpr(internal::has_parameter<NamedParameters, CGAL::internal_np::number_of_charts_t>())
    if(std::size_t(get_parameter(np, CGAL::internal_np::number_of_charts)) == 0)
      return refuse(Status::Invalid_option, "number_of_charts must be at least 1");
  if constexpr(internal::has_parameter<NamedParameters, CGAL::internal_np::maximum_fitting_error_t>()) {
    const double e = get_parameter(np, CGAL::internal_np::maximum_fitting_error);
    if(strategy == Segmentation_strategy::vsa && !(e > 0 && e < 1))
      return refuse(Status::Invalid_option,
                    "maximum_fitting_error must be in (0, 1): it is relative to the error of one "
                    "plane per connected component");
    if(!(e > 0) || !std::isfinite(e))
      return refuse(Status::Invalid_option, "maximum_fitting_error must be positive and finite");
  }
  if constexpr(internal::has_parameter<NamedParameters, CGAL::internal_np::stretch_bound_t>())
    if(strategy == Segmentation_strategy::iso_charts && !(internal::stretch_bound(np) >= 1))
      return refuse(Status::Invalid_option, "stretch_bound must be at least 1 (the L2 stretch of an isometry)");
  {
    Outcome checked = check_input_mesh(tm, Topology_requirement::Any, np);
    // several components are segmented one by one: the check stops there after all the others
    if(!checked && checked.status() != Status::Several_components)
      return refuse(checked.status(), checked.message());
  }
  timer.lap("input checks");

  auto raw = internal::face_map<std::size_t>(tm, 0);
  result.raw_charts = draw_raw_charts(raw);
  const bool has_l21_error = strategy == Segmentation_strategy::vsa;
  timer.lap(result.strategy);

  internal::Chart_partition<TriangleMesh, std::remove_const_t<decltype(vpm)>> partition(
    tm, vpm, [&](auto f) { return get(raw, f); });
  const std::size_t parts = partition.split_into_connected_parts();
  result.disconnected_parts = parts > result.raw_charts ? parts - result.raw_charts : 0;
  result.disk_splits = partition.split_until_disks();
  if(minimum_chart_size > 1) result.merged_charts = partition.merge_small_charts(minimum_chart_size);
  partition.renumber();
  for(std::size_t i = 0; i < partition.number_of_faces(); ++i)
    put(face_chart_map, partition.face_of(i), partition.label(i));
  timer.lap("disk charts");

  result.number_of_charts = partition.number_of_charts();
  result.charts.resize(result.number_of_charts);
  for(std::size_t c = 0; c < result.number_of_charts; ++c) {
    Chart_statistics& s = result.charts[c];
    s.faces = partition.chart(c).size();
    s.border_length = partition.border_length(c);
    std::array<double, 3> sum{0, 0, 0};
    for(const std::size_t i : partition.chart(c)) {
      const std::array<double, 3> n = internal::face_area_vector(tm, vpm, partition.face_of(i));
      for(int k = 0; k < 3; ++k) sum[k] += n[k];
      s.area += internal::norm(n);
    }
    if(has_l21_error) s.fitting_error = std::max(0., internal::l21_error(s.area, sum));
  }
  timer.lap("statistics");
  result.outcome.fail(Status::Success,
                      std::to_string(result.number_of_charts) + " charts, each a topological disk");
  return result;
}

// The named parameters that segment_into_charts() and its strategies read, out of `np`, but the
// strategy, which the caller sets: compute_atlas() segments with these, so that its calls that
// differ in other options (the chart method, the packing's) instantiate the segmentation once.
// A strategy that reads a new option must have it added here, or the atlas drops it.
template <typename NamedParameters>
auto segmentation_parameters(const NamedParameters& np)
{
  namespace np_ = CGAL::internal_np;
  return select_parameters<np_::number_of_charts_t, np_::maximum_fitting_error_t,
                           np_::minimum_chart_size_t, np_::compactness_weight_t, np_::feature_angle_t,
                           np_::stretch_bound_t, np_::maximum_iterations_t, np_::vertex_point_t,
                           np_::geom_traits_t, np_::face_index_t>(np);
}

} // namespace internal

/// \ingroup PkgMeshParameterizationSegmentation
/// Segments `tm` into charts (course §6.1): every face gets a chart id, and every chart is an
/// edge-connected topological disk (one border loop, genus 0), so that each can be mapped on its
/// own into the plane (the charts of a texture atlas). Charts never span two connected
/// components, so a mesh of several components is segmented component by component; closed
/// meshes, meshes of any genus and with any number of border loops get disks.
///
/// The strategy (named parameter `segmentation_strategy`) gives raw labels; they are then made
/// into charts:
/// 1. each edge-connected part of a label becomes a chart;
/// 2. a chart that is not a disk (an annulus around a handle, a closed component, faces that
///    meet at a single vertex) is split in two halves grown breadth first from two faces far
///    apart, again until every chart is a disk: a chart is a disk when its faces around each of
///    its vertices form one fan and its Euler characteristic is 1;
/// 3. charts of fewer than `minimum_chart_size` faces, smallest first, are merged into the
///    neighbour with which they share the longest border, among those with which the union
///    stays a disk (a small chart with no such neighbour stays);
/// 4. charts are numbered 0 to n-1 in the order of their first face in `faces(tm)`.
///
/// The input is checked first (`check_input_mesh()` with `Topology_requirement::Any`, several
/// components allowed): an empty mesh (`Status::Empty_mesh`), a face that is not a triangle
/// (`Status::Not_triangle_mesh`), a non-finite coordinate (`Status::Non_finite_coordinates`)
/// and a non-manifold vertex (`Status::Non_manifold_vertex`) are refused and the face chart map
/// is not written. A mesh with non-manifold vertices is refused rather than split, because a
/// chart through a pinched vertex cannot be a disk of `tm` itself: split the vertices on a copy
/// first (`CGAL::Polygon_mesh_processing::duplicate_non_manifold_vertices()`), segment the copy,
/// and carry the chart of each face back to `tm` (faces are not changed by the split). A
/// `number_of_charts` of 0 or a `maximum_fitting_error` outside (0, 1) gives
/// `Status::Invalid_option`. Faces of zero area are accepted. `tm` is never modified.
///
/// \tparam TriangleMesh a `Triangle_face_graph` with dynamic face and vertex properties
/// \tparam FaceChartMap a `Face_chart_map`
/// \param tm the mesh
/// \param face_chart_map receives the chart id of every face
/// \param np optional named parameters among:
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{segmentation_strategy}
///     \cgalParamDescription{the strategy that draws the raw charts}
///     \cgalParamType{`Segmentation_strategy`}
///     \cgalParamDefault{`Segmentation_strategy::vsa`}
///   \cgalParamNEnd
///   \cgalParamNBegin{number_of_charts}
///     \cgalParamDescription{for `vsa` and `d_charts`: the number of raw charts to stop at (see
///       `vsa_charts()`, `d_charts()`); the final count may be larger (splits) or smaller (merges)}
///     \cgalParamType{`std::size_t`, at least 1}
///     \cgalParamDefault{none}
///   \cgalParamNEnd
///   \cgalParamNBegin{maximum_fitting_error}
///     \cgalParamDescription{for `vsa`: the relative \f$L^{2,1}\f$ error to stop at, in (0, 1)
///       (see `vsa_charts()`); for `d_charts`: the bound on each face's fitting error, positive
///       (see `d_charts()`)}
///     \cgalParamType{`double`}
///     \cgalParamDefault{`vsa`: 0.1 when `number_of_charts` is not given, none otherwise;
///       `d_charts`: 0.2}
///   \cgalParamNEnd
///   \cgalParamNBegin{minimum_chart_size}
///     \cgalParamDescription{charts of fewer faces are merged into a neighbour when the union
///       stays a disk}
///     \cgalParamType{`std::size_t`}
///     \cgalParamDefault{0 (no merging; `d_charts()` and `feature_charts()` merge their own raw
///       charts of fewer than a thousandth of the faces)}
///   \cgalParamNEnd
///   \cgalParamNBegin{compactness_weight} \cgalParamDescription{see `d_charts()`} \cgalParamNEnd
///   \cgalParamNBegin{feature_angle} \cgalParamDescription{see `feature_charts()`} \cgalParamNEnd
///   \cgalParamNBegin{stretch_bound} \cgalParamDescription{for `iso_charts`: the largest
///     \f$L^2\f$ stretch of a chart's LSCM map, at least 1 (see `iso_charts()`)}
///     \cgalParamDefault{1.1} \cgalParamNEnd
///   \cgalParamNBegin{vertex_point_map} \cgalParamDefault{`get(CGAL::vertex_point, tm)`} \cgalParamNEnd
///   \cgalParamNBegin{geom_traits} \cgalParamDefault{the kernel of the vertex points} \cgalParamNEnd
/// \cgalNamedParamsEnd
/// \return the outcome, the number of charts and each chart's figures; the timings name the
///   phases `"input checks"`, the strategy (e.g. `"vsa"`), `"disk charts"` and `"statistics"`
template <Triangle_face_graph TriangleMesh, Face_chart_map<TriangleMesh> FaceChartMap,
          typename NamedParameters = CGAL::parameters::Default_named_parameters>
Segmentation_result segment_into_charts(const TriangleMesh& tm, FaceChartMap face_chart_map,
                                        const NamedParameters& np = CGAL::parameters::default_values())
{
  const Segmentation_strategy strategy = CGAL::parameters::choose_parameter(
    CGAL::parameters::get_parameter(np, CGAL::internal_np::segmentation_strategy), Segmentation_strategy::vsa);
  return internal::segment_into_charts_by(tm, face_chart_map, np, strategy, [&](auto& raw) -> std::size_t {
    switch(strategy) {
      case Segmentation_strategy::vsa: return vsa_charts(tm, raw, np);
      case Segmentation_strategy::d_charts: return d_charts(tm, raw, np);
      case Segmentation_strategy::features: return feature_charts(tm, raw, np);
      case Segmentation_strategy::iso_charts: return iso_charts(tm, raw, np);
    }
    return 0;
  });
}

} // namespace Mesh_parameterization
} // namespace CGAL

#endif
