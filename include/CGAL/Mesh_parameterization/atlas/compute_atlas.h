// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_ATLAS_COMPUTE_ATLAS_H
#define CGAL_MESH_PARAMETERIZATION_ATLAS_COMPUTE_ATLAS_H

/// \file compute_atlas.h
/// A texture atlas of any triangle mesh: charts, a map of each, one texel density, packing into
/// the unit square, and the exact judge of the whole (course §6.1.1).

#include <CGAL/Mesh_parameterization/atlas/atlas_result.h>
#include <CGAL/Mesh_parameterization/atlas/internal/chart_pieces.h>
#include <CGAL/Mesh_parameterization/atlas/internal/map_chart_piece.h>
#include <CGAL/Mesh_parameterization/atlas/internal/merge_charts.h>
#include <CGAL/Mesh_parameterization/concepts.h>
#include <CGAL/Mesh_parameterization/internal/named_parameters_helpers.h>
#include <CGAL/Mesh_parameterization/internal/parallel_chunks.h>
#include <CGAL/Mesh_parameterization/metrics/distortion_metrics.h>
#include <CGAL/Mesh_parameterization/packing/pack_charts.h>
#include <CGAL/Mesh_parameterization/parameters.h>
#include <CGAL/Mesh_parameterization/segmentation/face_chart_map.h>
#include <CGAL/Mesh_parameterization/segmentation/internal/face_area_vector.h>
#include <CGAL/Mesh_parameterization/segmentation/segment_into_charts.h>
#include <CGAL/Mesh_parameterization/validity/uv_validity.h>

#include <CGAL/boost/graph/iterator.h>
#include <CGAL/tags.h>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#endif

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Mesh_parameterization {
namespace internal {

// a chart placed in the atlas: its corners' uv (input corner index, uv) and its figures
struct Finished_chart
{
  std::vector<std::pair<std::size_t, Piece_kernel::Point_2>> corners;
  Atlas_chart figures;
};

// Scales a mapped chart so that its uv area is its 3D area times its importance (one texel
// density for all charts), mirrored if its map came out clockwise: the methods orient the faces
// of one chart alike, not those of different charts.
inline Finished_chart to_texel_density(const Mapped_chart& mapped)
{
  const Piece_mesh& m = mapped.piece.mesh;
  const double area = mapped.figures.area * mapped.piece.importance;
  const double signed_area = signed_uv_area(mapped);
  double s = 1;
  if(std::isfinite(signed_area) && signed_area != 0 && area > 0) s = std::sqrt(area / std::abs(signed_area));
  const double sx = signed_area < 0 ? -s : s;
  Finished_chart chart;
  chart.figures = mapped.figures;
  for(auto h : m.halfedges()) {
    const std::size_t c = mapped.piece.corner[std::size_t(h)];
    if(c == no_corner) continue;
    const auto& p = mapped.uv[std::size_t(m.target(h))];
    chart.corners.emplace_back(c, Piece_kernel::Point_2(sx * p.x(), s * p.y()));
  }
  return chart;
}

template <typename ConcurrencyTag, typename F>
void for_each_index(std::size_t n, const F& f)
{
#ifdef CGAL_LINKED_WITH_TBB
  if constexpr(runs_in_parallel<ConcurrencyTag>()) {
    // one chart a task: chart sizes differ by orders of magnitude, TBB balances them
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 1), [&](const tbb::blocked_range<std::size_t>& r) {
      for(std::size_t i = r.begin(); i != r.end(); ++i) f(i);
    });
    return;
  }
#endif
  for(std::size_t i = 0; i < n; ++i) f(i);
}

// Maps the pieces, splitting those the rules say, round after round until every piece is a
// mapped chart. The order of the mapped charts depends on the input only.
template <typename ConcurrencyTag>
std::vector<Mapped_chart> map_all_pieces(std::vector<Chart_piece> pending, Chart_method method,
                                         const Chart_split_rules& rules, Atlas_result& result)
{
  std::vector<Mapped_chart> mapped;
  while(!pending.empty()) {
    std::vector<Piece_outcome> outs(pending.size());
    // the largest first, so that the last task to finish is a small one
    std::vector<std::size_t> order(pending.size());
    for(std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      return pending[a].mesh.number_of_faces() > pending[b].mesh.number_of_faces();
    });
    for_each_index<ConcurrencyTag>(order.size(), [&](std::size_t k) {
      const std::size_t i = order[k];
      outs[i] = map_chart_piece(pending[i], method, rules);
    });
    std::vector<Chart_piece> next;
    for(std::size_t i = 0; i < pending.size(); ++i) {
      Piece_outcome& out = outs[i];
      if(out.split) {
        ++(out.split_for_stretch ? result.splits_for_stretch : result.splits_for_validity);
        for(Chart_piece& part : out.parts) next.push_back(std::move(part));
        continue;
      }
      Mapped_chart chart;
      chart.piece = std::move(pending[i]);
      chart.uv = std::move(out.uv);
      chart.figures = std::move(out.figures);
      chart.fallback = out.fallback;
      chart.repaired = out.repaired;
      chart.above_bound = out.above_bound;
      mapped.push_back(std::move(chart));
    }
    pending = std::move(next);
  }
  // charts of the same segmentation chart together, in the order they were mapped
  std::stable_sort(mapped.begin(), mapped.end(), [](const Mapped_chart& a, const Mapped_chart& b) {
    return a.figures.segmentation_chart < b.figures.segmentation_chart;
  });
  return mapped;
}

} // namespace internal

/// \ingroup PkgMeshParameterizationAtlas
/// Computes a texture atlas of `tm`: a uv map of every face corner in \f$[0,1]^2\f$ in which
/// every chart is a bijective map of a topological disk of the surface and no two charts
/// overlap (course §6.1.1). `tm` may be closed, of any genus, with holes and several
/// components.
///
/// The steps:
/// 1. `segment_into_charts()` cuts `tm` into charts that are topological disks, by the
///    strategy of the named parameter `segmentation_strategy` (default
///    `Segmentation_strategy::d_charts`, quasi-developable charts, which flatten with little
///    stretch) and its options.
/// 2. Each chart is copied into a mesh of its own and mapped by the `chart_method`, judged by
///    the exact judge (`check_uv_validity()`, full check) and measured
///    (`distortion_metrics()`). With `Chart_method::abf_plus_plus` (the default), a chart whose
///    ABF++ map is not bijective is mapped by `lscm()` instead.
/// 3. A chart whose map is still not bijective is split in two (`segment_into_charts()` with
///    `Segmentation_strategy::vsa` and two charts: the split follows the chart's largest change
///    of normal) and both halves are mapped again; a chart too small to be split is relaxed into
///    a bijective map (`repair_flips` of `lscm()`). A bijective chart whose \f$L^2\f$ stretch is
///    above `maximum_chart_stretch` is split the same way while it has at least 64 faces, at
///    most six times in a row. Under `CGAL::Parallel_tag`, the charts are mapped concurrently
///    (TBB); the result does not depend on the scheduling.
/// 4. With `merge_charts` (the default), neighbouring charts are merged two at a time, the pairs
///    that remove most of the shorter chart's border first, when the union is a topological disk
///    whose `lscm()` map is bijective, has an \f$L^2\f$ stretch of at most
///    `maximum_chart_stretch`, and whose minimum-area bounding box (at one texel density) is at
///    most 95% of the two charts' boxes together. A merged chart keeps that LSCM map. Charts of
///    different importance are not merged.
/// 5. Every chart is scaled so that its uv area is its 3D area: one texel density for all; with
///    `face_importance_map`, its 3D area times its importance, the mean importance of the faces
///    of its segmentation chart weighted by their 3D areas (a chart split in step 3 keeps the
///    importance of the chart it comes from).
/// 6. `pack_charts()` places the charts into \f$[0,1]^2\f$ with a gutter between them, by the
///    options `packing_strategy`, `atlas_resolution`, `gutter`, `allow_rotations` and
///    `square_atlas`.
/// 7. The exact judge checks the whole atlas, charts against each other included.
///
/// `Atlas_result` gives the charts with their figures (faces, area, stretch, the method that
/// mapped them, splits, merges), the packing's utilization, the \f$L^2\f$ stretch of the whole atlas,
/// the seam length, and the judge's counts.
///
/// \tparam ConcurrencyTag `CGAL::Sequential_tag` (the default) or `CGAL::Parallel_tag`
/// \tparam TriangleMesh a model of `Triangle_face_graph`
/// \tparam FaceChartMap a model of `Face_chart_map`
/// \tparam CornerUvMap a model of `Corner_uv_output_map`
/// \param tm a triangle mesh, manifold; it is not modified
/// \param face_chart_map receives the chart id of every face, 0 to
///   `Atlas_result::number_of_charts - 1`
/// \param uv receives the uv of every corner (every halfedge that has a face)
/// \param np optional named parameters among those listed below
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{segmentation_strategy}
///     \cgalParamDescription{how the charts are drawn, and the options of that strategy
///       (`number_of_charts`, `maximum_fitting_error`, `minimum_chart_size`, ... as
///       `segment_into_charts()`)}
///     \cgalParamDefault{`Segmentation_strategy::d_charts`}
///   \cgalParamNEnd
///   \cgalParamNBegin{chart_method}
///     \cgalParamDescription{a `Chart_method`: how each chart is mapped}
///     \cgalParamDefault{`Chart_method::abf_plus_plus`}
///   \cgalParamNEnd
///   \cgalParamNBegin{maximum_chart_stretch}
///     \cgalParamDescription{the \f$L^2\f$ stretch above which a chart is split, at least 1;
///       `std::numeric_limits<double>::infinity()` splits only charts whose map is not bijective,
///       and merges none}
///     \cgalParamDefault{1.1}
///   \cgalParamNEnd
///   \cgalParamNBegin{merge_charts}
///     \cgalParamDescription{a `bool`: whether neighbouring charts are merged (step 4); with an
///       infinite `maximum_chart_stretch`, none is}
///     \cgalParamDefault{`true`}
///   \cgalParamNEnd
///   \cgalParamNBegin{face_importance_map}
///     \cgalParamDescription{a readable face property map of `tm` whose values convert to
///       `double`, each finite and positive: how much texture a face deserves per unit of area.
///       The texel density of a chart is the square root of its importance times the others':
///       an importance of 4 gives a chart twice the texels along each direction}
///     \cgalParamDefault{1 for every face}
///   \cgalParamNEnd
///   \cgalParamNBegin{packing_strategy} \cgalParamDescription{see `pack_charts()`} \cgalParamNEnd
///   \cgalParamNBegin{atlas_resolution} \cgalParamDescription{see `pack_charts()`} \cgalParamNEnd
///   \cgalParamNBegin{gutter} \cgalParamDescription{see `pack_charts()`} \cgalParamNEnd
///   \cgalParamNBegin{allow_rotations} \cgalParamDescription{see `pack_charts()`} \cgalParamNEnd
///   \cgalParamNBegin{square_atlas} \cgalParamDescription{see `pack_charts()`} \cgalParamNEnd
///   \cgalParamNBegin{check_validity}
///     \cgalParamDescription{how much of the whole atlas the judge checks at the end (each
///       chart's own map is always checked in full)}
///     \cgalParamDefault{`Validity_check::full`}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_point_map} \cgalParamDefault{`get(CGAL::vertex_point, tm)`} \cgalParamNEnd
/// \cgalNamedParamsEnd
/// \return an `Atlas_result`. On failure of the input checks or of the segmentation
///   (`segment_into_charts()`'s statuses), nothing is written; `Status::Invalid_option` for a
///   bad `maximum_chart_stretch`, an importance that is not finite and positive, or a packing
///   option `pack_charts()` refuses (checked first); when the packing fails (`pack_charts()`'s statuses) the charts
///   and each chart's uv in its own frame are written.
template <typename ConcurrencyTag = CGAL::Sequential_tag, Triangle_face_graph TriangleMesh,
          Face_chart_map<TriangleMesh> FaceChartMap, typename CornerUvMap,
          typename NamedParameters = CGAL::parameters::Default_named_parameters>
  requires Corner_uv_output_map<CornerUvMap, TriangleMesh>
Atlas_result compute_atlas(const TriangleMesh& tm, FaceChartMap face_chart_map, CornerUvMap uv,
                           const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  using halfedge_descriptor = typename boost::graph_traits<TriangleMesh>::halfedge_descriptor;
  using Uv = typename boost::property_traits<CornerUvMap>::value_type;

  Atlas_result result;
  internal::Phase_timer timer(result.outcome);
  const auto refuse = [&](Status status, std::string message) {
    result.outcome.fail(status, std::move(message));
    return result;
  };
  const auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                    get_const_property_map(CGAL::vertex_point, tm));
  const Chart_method method = choose_parameter(get_parameter(np, internal_np::chart_method), Chart_method::abf_plus_plus);
  internal::Chart_split_rules rules;
  rules.maximum_stretch = double(choose_parameter(get_parameter(np, internal_np::maximum_chart_stretch), 1.1));
  const bool merge = choose_parameter(get_parameter(np, internal_np::merge_charts), true);
  if(!(rules.maximum_stretch >= 1))
    return refuse(Status::Invalid_option,
                  "maximum_chart_stretch must be at least 1 (the L2 stretch of an isometry) or infinite");

  if(const Outcome checked = internal::check_packing_options(np); !checked)
    return refuse(checked.status(), checked.message());
  // the importance of every face, checked before any work
  if constexpr(internal::has_parameter<NamedParameters, internal_np::face_importance_map_t>()) {
    const auto importance = get_parameter(np, internal_np::face_importance_map);
    std::size_t ordinal = 0;
    for(auto f : faces(tm)) {
      const double w = double(get(importance, f));
      if(!std::isfinite(w) || !(w > 0))
        return refuse(Status::Invalid_option, "face_importance_map: the importance of face " + std::to_string(ordinal) +
                                                " is " + std::to_string(w) + ", not a finite positive number");
      ++ordinal;
    }
  }

  // 1. the segmentation
  auto segment = internal::face_map<std::size_t>(tm, 0);
  {
    // the segmentation's own options only: calls that differ in others share its instantiation
    const auto segmentation_np = internal::segmentation_parameters(np);
    const Segmentation_strategy strategy =
      choose_parameter(get_parameter(np, internal_np::segmentation_strategy), Segmentation_strategy::d_charts);
    result.segmentation = segment_into_charts(
      tm, segment, internal::with_parameter<internal_np::segmentation_strategy_t>(segmentation_np, strategy));
  }
  if(!result.segmentation)
    return refuse(result.segmentation.status(), "segmentation: " + result.segmentation.message());
  timer.lap("segmentation");

  // 2-5. the charts, each mapped in a mesh of its own, merged, scaled
  std::vector<halfedge_descriptor> corners;
  corners.reserve(3 * std::size_t(num_faces(tm)));
  auto corner_index = get(CGAL::dynamic_halfedge_property_t<std::size_t>(), tm);
  for(auto f : faces(tm))
    for(halfedge_descriptor h : CGAL::halfedges_around_face(halfedge(f, tm), tm)) {
      put(corner_index, h, corners.size());
      corners.push_back(h);
    }
  std::vector<internal::Chart_piece> pieces;
  if(!internal::copy_into_pieces(
       tm, vpm, result.segmentation.number_of_charts, [&](auto f) { return get(segment, f); },
       [&](halfedge_descriptor h) { return get(corner_index, h); }, pieces))
    return refuse(Status::Non_manifold_vertex, "a chart could not be copied into a mesh of its own: the mesh is not manifold");
  for(std::size_t c = 0; c < pieces.size(); ++c) pieces[c].segmentation_chart = c;
  if constexpr(internal::has_parameter<NamedParameters, internal_np::face_importance_map_t>()) {
    // each segmentation chart's importance: its faces', weighted by their 3D areas (1 for a chart
    // of no area, which to_texel_density() leaves unscaled anyway)
    const auto importance = get_parameter(np, internal_np::face_importance_map);
    std::vector<double> weighted(pieces.size(), 0), area(pieces.size(), 0);
    for(auto f : faces(tm)) {
      const std::size_t c = get(segment, f);
      if(c >= pieces.size()) continue;
      const double a = internal::norm(internal::face_area_vector(tm, vpm, f));
      weighted[c] += a * double(get(importance, f));
      area[c] += a;
    }
    for(std::size_t c = 0; c < pieces.size(); ++c) pieces[c].importance = area[c] > 0 ? weighted[c] / area[c] : 1.;
  }
  std::vector<internal::Mapped_chart> mapped =
    internal::map_all_pieces<ConcurrencyTag>(std::move(pieces), method, rules, result);
  timer.lap("charts");
  if(merge) {
    // each corner's vertex and the corner across its edge, for gluing charts back together
    internal::Corner_links links;
    auto ordinal = internal::vertex_map<std::size_t>(tm, 0);
    std::size_t next_vertex = 0;
    for(auto v : vertices(tm)) put(ordinal, v, next_vertex++);
    links.vertex.resize(corners.size());
    links.opposite.resize(corners.size(), internal::no_corner);
    for(std::size_t c = 0; c < corners.size(); ++c) {
      links.vertex[c] = get(ordinal, target(corners[c], tm));
      const halfedge_descriptor o = opposite(corners[c], tm);
      if(!is_border(o, tm)) links.opposite[c] = get(corner_index, o);
    }
    result.merges = internal::merge_charts(mapped, links, rules.maximum_stretch,
                                           [](std::size_t n, const auto& f) { internal::for_each_index<ConcurrencyTag>(n, f); });
    timer.lap("merges");
  }
  std::vector<internal::Finished_chart> finished;
  finished.reserve(mapped.size());
  for(internal::Mapped_chart& chart : mapped) {
    result.fallback_charts += chart.fallback ? 1 : 0;
    result.repaired_charts += chart.repaired ? 1 : 0;
    result.invalid_charts += chart.figures.bijective ? 0 : 1;
    result.charts_above_stretch_bound += chart.above_bound ? 1 : 0;
    finished.push_back(internal::to_texel_density(chart));
    chart = internal::Mapped_chart(); // its piece is no longer needed
  }

  result.number_of_charts = finished.size();
  auto chart_of = internal::face_map<std::size_t>(tm, 0);
  for(std::size_t k = 0; k < finished.size(); ++k) {
    for(const auto& [c, p] : finished[k].corners) {
      put(uv, corners[c], Uv(p.x(), p.y()));
      put(chart_of, face(corners[c], tm), k);
      put(face_chart_map, face(corners[c], tm), k);
    }
    result.charts.push_back(std::move(finished[k].figures));
  }
  timer.lap("scaling");

  // 6. the packing
  result.packing = pack_charts(tm, chart_of, uv, np);
  if(!result.packing) return refuse(result.packing.status(), "packing: " + result.packing.message());
  timer.lap("packing");

  // 7. the whole atlas, judged and measured
  {
    Result judged;
    internal::record_validity(judged, tm, uv, np);
    result.validity = judged.validity;
  }
  result.l2_stretch = distortion_metrics(tm, uv, CGAL::parameters::histogram_bins(0).vertex_point_map(vpm)).l2_stretch.rms;
  for(auto e : edges(tm)) {
    const halfedge_descriptor h = halfedge(e, tm), o = opposite(h, tm);
    if(is_border(h, tm) || is_border(o, tm) || get(chart_of, face(h, tm)) == get(chart_of, face(o, tm))) continue;
    const auto p = internal::to_array(get(vpm, source(h, tm))), q = internal::to_array(get(vpm, target(h, tm)));
    result.seam_length += std::sqrt((p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) + (p[2] - q[2]) * (p[2] - q[2]));
  }
  timer.lap("validity");

  std::string summary = std::to_string(result.number_of_charts) + " charts, utilization " +
                        std::to_string(result.packing.utilization) + ", L2 stretch " + std::to_string(result.l2_stretch);
  if(result.validity && !result.validity->is_valid()) {
    const Validity_counts& v = *result.validity;
    return refuse(Status::Invalid_map,
                  "the atlas is not valid: " + std::to_string(v.flipped_faces) + " flipped, " +
                    std::to_string(v.degenerate_uv_faces) + " degenerate faces, " +
                    std::to_string(v.overlapping_face_pairs.value_or(0)) + " overlapping face pairs (" + summary +
                    "); the uv are written");
  }
  result.outcome.fail(Status::Success, summary);
  return result;
}

} // namespace Mesh_parameterization
} // namespace CGAL

#endif
