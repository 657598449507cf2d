// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_PACKING_PACK_CHARTS_H
#define CGAL_MESH_PARAMETERIZATION_PACKING_PACK_CHARTS_H

/// \file pack_charts.h
/// `pack_charts()`: the charts of a per-corner uv map, each in its own frame, turned and moved
/// into the unit square with one scale for all, no two closer than a gutter (course §6.1.1).

#include <CGAL/Mesh_parameterization/concepts.h>
#include <CGAL/Mesh_parameterization/internal/corner_uv.h>
#include <CGAL/Mesh_parameterization/packing/internal/chart_raster.h>
#include <CGAL/Mesh_parameterization/packing/internal/minimum_area_box.h>
#include <CGAL/Mesh_parameterization/packing/internal/raster_packer.h>
#include <CGAL/Mesh_parameterization/packing/internal/tetris_packer.h>
#include <CGAL/Mesh_parameterization/packing/packing_result.h>
#include <CGAL/Mesh_parameterization/parameters.h>
#include <CGAL/Mesh_parameterization/result.h>
#include <CGAL/Mesh_parameterization/segmentation/face_chart_map.h>

#include <CGAL/boost/graph/iterator.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numeric>
#include <string>
#include <vector>

namespace CGAL {
namespace Mesh_parameterization {
namespace internal {

// One chart as pack_charts() reads it: its corners (three per face, in the order of the faces)
// and their uv.
template <typename halfedge_descriptor>
struct Packed_chart
{
  std::vector<halfedge_descriptor> corners;
  std::vector<Packing_point> uv;
  double area = 0;      // sum of the absolute uv areas of its faces
  double box_angle = 0; // see minimum_area_box_angle()
};

// The rotations (cos, sin) of a chart that are rasterized, each then tried at the quarter turns
// of `chart_turns()`: the one that makes its minimum-area box axis-aligned with its longer side
// along x (the box frame packs at least as well as the input frame on charts of real meshes,
// whose input frame is arbitrary) and, for the raster packer, that one turned by an eighth of a
// turn, so that a chart is tried at eight orientations (more holes fit a chart; see
// benchmark/.../results.md). The identity only without rotations.
inline std::vector<std::array<double, 2>> chart_frames(Packing_strategy strategy, bool allow_rotations, double box_angle)
{
  if(!allow_rotations) return {{1., 0.}};
  const double c = std::cos(box_angle), s = std::sin(box_angle);
  if(strategy == Packing_strategy::tetris) return {{c, s}};
  const double h = std::sqrt(0.5);
  return {{c, s}, {h * (c - s), h * (c + s)}};
}

// The quarter turns at which each frame of a chart is tried: all four for the raster packer,
// none and a half turn for Tetris.
inline std::vector<int> chart_turns(Packing_strategy strategy, bool allow_rotations)
{
  if(!allow_rotations) return {0};
  if(strategy == Packing_strategy::tetris) return {0, 2};
  return {0, 1, 2, 3};
}

inline std::string texels_text(double x)
{
  std::string t = std::to_string(x);
  t.erase(t.find_last_not_of('0') + 1);
  if(!t.empty() && t.back() == '.') t.pop_back();
  return t;
}

// The options of pack_charts() that can be refused before anything is computed (compute_atlas()
// checks them first too, so that a bad option does not wait for every chart to be mapped).
template <typename NP>
Outcome check_packing_options(const NP& np)
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  const double resolution = double(choose_parameter(get_parameter(np, internal_np::atlas_resolution), 1024));
  const double gutter = double(choose_parameter(get_parameter(np, internal_np::gutter), 2.0));
  if(!(resolution >= 8 && resolution <= 16384) || resolution != std::floor(resolution))
    return Outcome(Status::Invalid_option, "atlas_resolution must be a whole number of texels in [8, 16384]");
  if(!std::isfinite(gutter) || gutter < 0)
    return Outcome(Status::Invalid_option, "gutter must be a finite, non-negative number of texels");
  return Outcome();
}

} // namespace internal

/// \ingroup PkgMeshParameterizationPacking
/// Packs the charts of a per-corner uv map into one texture atlas (course §6.1.1): each chart is
/// turned (never mirrored) and moved, and all are multiplied by one scale, so that every uv lies
/// in \f$[0,1]^2\f$ and no two charts come closer than the gutter, measured in texels of an atlas of
/// `atlas_resolution` texels a side. The charts keep their shapes and their relative sizes, so
/// that they keep the texel density the caller gave them.
///
/// Each chart is rasterized at the atlas resolution, conservatively: a texel belongs to a chart
/// when one of its triangles meets the texel grown by a small safety margin, and the texels of two
/// charts are kept more than the gutter apart (Chebyshev distance, in whole texels), so that the
/// triangles of two charts are at least the gutter apart whatever the rounding. The largest scale
/// at which all charts fit is searched for, from the scale at which they would cover three
/// quarters of the atlas, by growing or shrinking it until one fits and one does not, then by
/// bisection to a fraction of a percent. Two strategies place the charts (`packing_strategy`):
/// - `Packing_strategy::raster` (the default): charts by decreasing uv area, each tried at the
///   eight orientations: the four quarter turns of the frame of its minimum-area bounding box
///   (rotating calipers on its convex hull) and of that frame turned by an eighth of a turn (one
///   rasterization per frame: a quarter turn of a chart turns its raster), and put at the lowest
///   free position of an occupancy bitmap (row by row, as
///   xatlas's brute-force packer), at the orientation whose top is lowest: charts fill the holes
///   between others;
/// - `Packing_strategy::tetris`, the packer of Lévy et al. 2002 (§4): each chart turned so that its
///   minimum-area bounding box is axis-aligned with its longer side horizontal, or that turned by
///   a half turn; charts by decreasing height, each
///   dropped onto the horizon of the charts already packed, at the column where the area left
///   empty between horizon and chart is least.
///
/// The chart of a face is `get(chart, f)`; the ids need not be consecutive (an id with no face is
/// ignored). The uv of each chart are read in the chart's own frame: every corner of every face,
/// the corner of `face(h)` at `target(h)` being `get(uv, h)`, so that two charts that share a
/// vertex give it one uv each. Every corner uv is rewritten; the mesh is not modified. Nothing
/// is checked of a chart's own map (a chart that folds or overlaps itself is packed as it is;
/// the orientation of each chart is kept): `check_uv_validity()` judges the result.
///
/// Statuses: `Status::Empty_mesh` for a mesh without faces, `Status::Not_triangle_mesh`,
/// `Status::Non_finite_coordinates` for a uv that is not finite, `Status::Degenerate_face` for a
/// chart whose uv area is zero, `Status::Invalid_option` for a resolution outside [8, 16384] or
/// not whole, a negative or non-finite gutter, or charts too many to fit at the resolution with
/// the gutter even when each is shrunk to a texel. On any failure the uv are not written.
///
/// \tparam TriangleMesh a model of `Triangle_face_graph`
/// \tparam FaceChartMap a model of `Face_chart_map` that is also readable (`get(chart, f)`
///   converts to `std::size_t`)
/// \tparam CornerUvMap a model of `Corner_uv_output_map`
/// \param tm the mesh
/// \param chart the chart of each face
/// \param uv the corner uv of each chart in its own frame, all at the same texel density; on
///   success, the packed uv
/// \param np optional named parameters among those listed below
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{packing_strategy}
///     \cgalParamDescription{a `Packing_strategy`: how the charts are placed}
///     \cgalParamDefault{`Packing_strategy::raster`}
///   \cgalParamNEnd
///   \cgalParamNBegin{atlas_resolution}
///     \cgalParamDescription{the number of texels of a side of the atlas, a whole number in
///       [8, 16384]: the grid on which the charts are rasterized and the unit of the gutter}
///     \cgalParamDefault{1024}
///   \cgalParamNEnd
///   \cgalParamNBegin{gutter}
///     \cgalParamDescription{the least distance between two charts, in texels (a non-negative
///       number); the charts are kept `ceil(gutter)` whole texels apart. With 0, charts may touch
///       but not overlap}
///     \cgalParamDefault{2}
///   \cgalParamNEnd
///   \cgalParamNBegin{allow_rotations}
///     \cgalParamDescription{whether charts may be turned; with `false` each keeps the
///       orientation of its input frame}
///     \cgalParamDefault{`true`}
///   \cgalParamNEnd
///   \cgalParamNBegin{square_atlas}
///     \cgalParamDescription{with `true` the atlas is the unit square; with `false` it is as wide
///       and only as high as the rows the charts use, h texels of a width of w, and the uv lie in
///       \f$[0,1] \times [0, h/w]\f$ (the scale is then the one, among those tried, that gives the
///       highest utilization)}
///     \cgalParamDefault{`true`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
/// \return a `Packing_result`: the status, the scale, the atlas size and its utilization
template <Triangle_face_graph TriangleMesh, typename FaceChartMap, typename CornerUvMap,
          typename NamedParameters = CGAL::parameters::Default_named_parameters>
  requires Face_chart_map<FaceChartMap, TriangleMesh> && Corner_uv_output_map<CornerUvMap, TriangleMesh> &&
           requires(const FaceChartMap& m, typename boost::graph_traits<TriangleMesh>::face_descriptor f) {
             { get(m, f) } -> std::convertible_to<std::size_t>;
           }
Packing_result pack_charts(const TriangleMesh& tm, const FaceChartMap& chart, CornerUvMap uv,
                           const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  using halfedge_descriptor = typename boost::graph_traits<TriangleMesh>::halfedge_descriptor;
  using face_descriptor = typename boost::graph_traits<TriangleMesh>::face_descriptor;
  using Uv_point = typename boost::property_traits<CornerUvMap>::value_type;
  using internal::Packing_point;

  const Packing_strategy strategy =
    choose_parameter(get_parameter(np, internal_np::packing_strategy), Packing_strategy::raster);
  const double resolution_option = double(choose_parameter(get_parameter(np, internal_np::atlas_resolution), 1024));
  const double gutter = double(choose_parameter(get_parameter(np, internal_np::gutter), 2.0));
  const bool allow_rotations = choose_parameter(get_parameter(np, internal_np::allow_rotations), true);
  const bool square = choose_parameter(get_parameter(np, internal_np::square_atlas), true);

  Packing_result result;
  result.strategy = std::string(to_string(strategy));
  internal::Phase_timer timer(result.outcome);
  if(const Outcome checked = internal::check_packing_options(np); !checked) {
    result.outcome = checked;
    return result;
  }
  const std::size_t resolution = std::size_t(resolution_option);
  const std::size_t radius = std::size_t(std::ceil(gutter));
  if(faces(tm).empty()) {
    result.outcome.fail(Status::Empty_mesh, "the mesh has no face");
    return result;
  }

  // the charts, by increasing id
  std::vector<std::size_t> face_ids;
  face_ids.reserve(num_faces(tm));
  for(face_descriptor f : faces(tm)) face_ids.push_back(std::size_t(get(chart, f)));
  std::vector<std::size_t> ids = face_ids;
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  std::vector<internal::Packed_chart<halfedge_descriptor>> charts(ids.size());
  std::size_t ordinal = 0;
  for(face_descriptor f : faces(tm)) {
    const std::size_t c = std::size_t(std::lower_bound(ids.begin(), ids.end(), face_ids[ordinal++]) - ids.begin());
    const halfedge_descriptor h = halfedge(f, tm);
    if(next(next(next(h, tm), tm), tm) != h) {
      result.outcome.fail(Status::Not_triangle_mesh, "a face is not a triangle");
      return result;
    }
    std::array<Packing_point, 3> t;
    std::size_t k = 0;
    for(halfedge_descriptor g : {prev(h, tm), h, next(h, tm)}) {
      t[k] = internal::corner_uv(tm, uv, g);
      if(!std::isfinite(t[k][0]) || !std::isfinite(t[k][1])) {
        result.outcome.fail(Status::Non_finite_coordinates,
                            "a corner uv of chart " + std::to_string(ids[c]) + " is not finite");
        return result;
      }
      charts[c].corners.push_back(g);
      charts[c].uv.push_back(t[k++]);
    }
    charts[c].area += std::abs((t[1][0] - t[0][0]) * (t[2][1] - t[0][1]) - (t[2][0] - t[0][0]) * (t[1][1] - t[0][1])) / 2;
  }
  double total_area = 0, largest_extent = 0;
  for(std::size_t c = 0; c < charts.size(); ++c) {
    if(!std::isfinite(charts[c].area)) {
      result.outcome.fail(Status::Non_finite_coordinates,
                          "the uv area of chart " + std::to_string(ids[c]) + " is not finite (uv too large)");
      return result;
    }
    if(charts[c].area == 0) {
      result.outcome.fail(Status::Degenerate_face, "chart " + std::to_string(ids[c]) + " has zero uv area");
      return result;
    }
    total_area += charts[c].area;
    double lo[2] = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
    double hi[2] = {-lo[0], -lo[1]};
    for(const auto& p : charts[c].uv)
      for(int d = 0; d < 2; ++d) lo[d] = std::min(lo[d], p[d]), hi[d] = std::max(hi[d], p[d]);
    largest_extent = std::max(largest_extent, std::hypot(hi[0] - lo[0], hi[1] - lo[1]));
    if(allow_rotations) charts[c].box_angle = internal::minimum_area_box_angle(charts[c].uv);
  }
  if(!std::isfinite(total_area) || !std::isfinite(largest_extent)) {
    result.outcome.fail(Status::Non_finite_coordinates, "the uv are too large");
    return result;
  }
  result.number_of_charts = charts.size();
  timer.lap("read charts");

  // the order of placement: largest area first (raster), tallest box first (Tetris)
  const std::vector<int> turns = internal::chart_turns(strategy, allow_rotations);
  std::vector<std::vector<std::array<double, 2>>> frames(charts.size());
  std::vector<double> priority(charts.size());
  for(std::size_t c = 0; c < charts.size(); ++c) {
    frames[c] = internal::chart_frames(strategy, allow_rotations, charts[c].box_angle);
    if(strategy == Packing_strategy::raster) {
      priority[c] = charts[c].area;
    } else {
      const auto [cs, sn] = frames[c].front();
      double lo = std::numeric_limits<double>::infinity(), hi = -lo;
      for(const auto& p : charts[c].uv) {
        const double y = sn * p[0] + cs * p[1];
        lo = std::min(lo, y), hi = std::max(hi, y);
      }
      priority[c] = hi - lo;
    }
  }
  std::vector<std::size_t> order(charts.size());
  std::iota(order.begin(), order.end(), std::size_t(0));
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return priority[a] > priority[b]; });

  // the search for the largest scale (texels per uv unit) at which every chart fits
  const double safety = 1e-3, margin = 2 * safety; // in texels; see rasterize_triangles()
  const double R = double(resolution);
  std::vector<std::vector<internal::Oriented_chart>> oriented(charts.size());
  std::vector<internal::Chart_placement> placements;
  struct Layout
  {
    double scale = 0, utilization = 0;
    std::size_t height = 0;
    std::vector<internal::Oriented_chart> chosen; // the chosen orientation of each chart, its texels dropped
    std::vector<internal::Chart_placement> placements;
  };
  Layout best;
  auto try_scale = [&](double s) {
    ++result.attempts;
    for(std::size_t c = 0; c < charts.size(); ++c) {
      oriented[c].clear();
      for(const auto& [cs, sn] : frames[c])
        for(internal::Oriented_chart& o : internal::orient_chart(charts[c].uv, cs, sn, turns, s, margin, safety, radius))
          oriented[c].push_back(std::move(o));
    }
    std::size_t used_height = 0;
    const bool fits = strategy == Packing_strategy::raster
                        ? internal::raster_pack(oriented, order, resolution, radius, placements, used_height)
                        : internal::tetris_pack(oriented, order, resolution, radius, placements, used_height);
    if(!fits) return false;
    const double height = square ? R : double(used_height);
    const double utilization = total_area * s * s / (R * height);
    if(square ? s > best.scale : utilization > best.utilization) {
      best.scale = s;
      best.utilization = utilization;
      best.height = std::size_t(height);
      best.placements = placements;
      best.chosen.resize(charts.size());
      for(std::size_t c = 0; c < charts.size(); ++c) {
        const internal::Oriented_chart& o = oriented[c][placements[c].orientation];
        internal::Oriented_chart& chosen = best.chosen[c];
        chosen.cos = o.cos, chosen.sin = o.sin, chosen.min_x = o.min_x, chosen.min_y = o.min_y;
        chosen.quarter_turns = o.quarter_turns, chosen.box_width = o.box_width, chosen.box_height = o.box_height;
      }
    }
    return true;
  };
  const double start_utilization = strategy == Packing_strategy::raster ? 0.75 : 0.6;
  double s = R * std::sqrt(start_utilization / total_area);
  double fits_at = 0, fails_at = std::numeric_limits<double>::infinity();
  for(int attempt = 0; attempt < 80; ++attempt) {
    if(try_scale(s)) fits_at = s;
    else fails_at = s;
    if(fits_at > 0 && fails_at < std::numeric_limits<double>::infinity()) {
      if(fails_at / fits_at < 1.004) break;
      s = std::sqrt(fits_at * fails_at);
    } else if(fits_at > 0) {
      s *= 1.15;
    } else {
      if(s * largest_extent < 0.5) break; // every chart is within a texel already
      s *= 0.8;
    }
  }
  timer.lap("pack");
  if(best.scale == 0) {
    result.outcome.fail(Status::Invalid_option,
                        std::to_string(charts.size()) + " charts do not fit in an atlas of " + std::to_string(resolution) +
                          " x " + std::to_string(resolution) + " texels with a gutter of " + internal::texels_text(gutter) +
                          " texels, even shrunk to a texel each: raise atlas_resolution or lower gutter");
    return result;
  }

  for(std::size_t c = 0; c < charts.size(); ++c) {
    const internal::Oriented_chart& o = best.chosen[c];
    const internal::Chart_placement& p = best.placements[c];
    if(o.is_rotated()) ++result.rotated_charts;
    for(std::size_t k = 0; k < charts[c].corners.size(); ++k) {
      const Packing_point q = o.local(charts[c].uv[k], best.scale, margin);
      put(uv, charts[c].corners[k], Uv_point((q[0] + double(p.x)) / R, (q[1] + double(p.y)) / R));
    }
  }
  result.width_in_texels = resolution;
  result.height_in_texels = best.height;
  result.scale = best.scale / R;
  result.utilization = best.utilization;
  result.outcome.fail(Status::Success, std::to_string(charts.size()) + " charts packed by " + result.strategy +
                                     " in " + std::to_string(resolution) + " x " + std::to_string(best.height) +
                                     " texels, utilization " +
                                     internal::texels_text(std::round(best.utilization * 1000) / 1000));
  timer.lap("write uv");
  return result;
}

} // namespace Mesh_parameterization
} // namespace CGAL

#endif
