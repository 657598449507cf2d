// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_ATLAS_ATLAS_RESULT_H
#define CGAL_MESH_PARAMETERIZATION_ATLAS_ATLAS_RESULT_H

/// \file atlas_result.h
/// What `compute_atlas()` returns: the outcome, the charts with their figures, and the figures
/// of the whole atlas.

#include <CGAL/Mesh_parameterization/packing/packing_result.h>
#include <CGAL/Mesh_parameterization/result.h>
#include <CGAL/Mesh_parameterization/segmentation/segmentation_result.h>

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace CGAL {
namespace Mesh_parameterization {

/// \ingroup PkgMeshParameterizationAtlas
/// The method that maps each chart of an atlas (named parameter `chart_method` of
/// `compute_atlas()`).
enum class Chart_method {
  abf_plus_plus, ///< `abf_plus_plus()`, with `lscm()` as the fallback when its map is not bijective
  lscm           ///< `lscm()`
};

/// \ingroup PkgMeshParameterizationAtlas
/// A short name of a chart method: `"abf++"` or `"lscm"`.
inline std::string_view to_string(Chart_method m)
{
  switch(m) {
    case Chart_method::abf_plus_plus: return "abf++";
    case Chart_method::lscm: return "lscm";
  }
  return "unknown";
}

/// \ingroup PkgMeshParameterizationAtlas
/// The figures of one chart of an atlas.
struct Atlas_chart
{
  /// number of faces
  std::size_t faces = 0;
  /// 3D area
  double area = 0;
  /// Sander's \f$L^2\f$ stretch of the chart's map, its uv area scaled to its 3D area (1 for
  /// an isometry)
  double l2_stretch = 0;
  /// what mapped it: `"abf++"`, `"lscm"` (first choice, or fallback after ABF++), or
  /// `"lscm, repaired"` (relaxed into a bijective map, see `repair_flips` of `lscm()`)
  std::string method;
  /// `true` if the exact judge found the chart's own map bijective
  bool bijective = false;
  /// the chart of the segmentation it comes from (`Atlas_result::segmentation`); for a merged
  /// chart, that of its larger part at each merge
  std::size_t segmentation_chart = 0;
  /// how many times that chart was split to reach this one (0: the segmentation's chart itself);
  /// for a merged chart, the most of its parts
  std::size_t splits = 0;
  /// how many merges of two charts made this one (0: not merged; named parameter
  /// `merge_charts` of `compute_atlas()`)
  std::size_t merges = 0;
  /// the chart's importance (named parameter `face_importance_map` of `compute_atlas()`): its uv
  /// area is this times its 3D area, before the packing's one scale; 1 without the parameter
  double importance = 1;
};

/// \ingroup PkgMeshParameterizationAtlas
/// The result of `compute_atlas()`.
///
/// The status is `Status::Success` when every chart was mapped, the charts were packed, and
/// the exact judge found the whole atlas bijective (no flipped or degenerate face, no two faces
/// overlapping, charts against each other included). `Status::Invalid_map` when the uv were
/// written but the judge found faults (the counts are in `validity`); the statuses of
/// `segment_into_charts()` and of `pack_charts()` when those steps failed.
class Atlas_result : public Outcome_accessors<Atlas_result>
{
public:
  /// a successful result with no chart
  Atlas_result() = default;
  /// a result with this outcome and no chart
  Atlas_result(Outcome o) : outcome(std::move(o)) {}

  /// the status, the message and the timings (phases `"segmentation"`, `"charts"`, `"merges"`
  /// (with `merge_charts`), `"scaling"`, `"packing"`, `"validity"`)
  Outcome outcome;
  /// the segmentation the atlas started from, before any chart was split
  Segmentation_result segmentation;
  /// the packing of the charts into the unit square
  Packing_result packing;
  /// number of charts of the atlas; the chart ids of the face chart map are 0 to
  /// `number_of_charts - 1`
  std::size_t number_of_charts = 0;
  /// the figures of each chart, indexed by chart id
  std::vector<Atlas_chart> charts;
  /// number of splits of a chart whose map was not bijective
  std::size_t splits_for_validity = 0;
  /// number of splits of a chart whose map was bijective but stretched above
  /// `maximum_chart_stretch`
  std::size_t splits_for_stretch = 0;
  /// number of merges of two neighbouring charts into one
  std::size_t merges = 0;
  /// number of charts mapped by `lscm()` because the map of `abf_plus_plus()` was not bijective
  std::size_t fallback_charts = 0;
  /// number of charts whose map was relaxed into a bijective one (`repair_flips`)
  std::size_t repaired_charts = 0;
  /// number of charts whose own map is not bijective (too small to be split further)
  std::size_t invalid_charts = 0;
  /// number of charts whose \f$L^2\f$ stretch is above `maximum_chart_stretch` (too small to be
  /// split further)
  std::size_t charts_above_stretch_bound = 0;
  /// Sander's \f$L^2\f$ stretch of the whole atlas, at its one texel density (with charts of
  /// different importance, it also measures how their densities differ)
  double l2_stretch = 0;
  /// 3D length of the seams: the edges whose two faces are in different charts
  double seam_length = 0;
  /// the verdict of the exact judge on the whole atlas (empty when the check was not asked for)
  std::optional<Validity_counts> validity;

  /// `true` if the full check ran and the whole atlas is bijective
  bool is_bijective() const { return validity && validity->is_bijective(); }
};

} // namespace Mesh_parameterization
} // namespace CGAL

#endif
