// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_SEGMENTATION_SEGMENTATION_RESULT_H
#define CGAL_MESH_PARAMETERIZATION_SEGMENTATION_SEGMENTATION_RESULT_H

/// \file segmentation_result.h
/// What `segment_into_charts()` returns, and the names of its strategies: a header of its own,
/// so that code that only reads the result (a report writer) does not compile the strategies.

#include <CGAL/Mesh_parameterization/result.h>

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace CGAL {
namespace Mesh_parameterization {

/// \ingroup PkgMeshParameterizationSegmentation
/// The strategy that draws the raw charts of `segment_into_charts()` (named parameter
/// `segmentation_strategy`).
enum class Segmentation_strategy {
  vsa,      ///< planar charts by variational shape approximation, `vsa_charts()`
  d_charts, ///< quasi-developable charts, `d_charts()`
  features, ///< charts bounded by sharp features, `feature_charts()`
  iso_charts ///< charts split until their map meets a stretch bound, `iso_charts()`
};

/// \ingroup PkgMeshParameterizationSegmentation
/// A short, stable name of a strategy (`"vsa"`, `"dcharts"`, `"features"`,
/// `"isocharts"`), used in reports
/// and by the `unwrap` tool's `--charts`.
inline std::string_view to_string(Segmentation_strategy s)
{
  switch(s) {
    case Segmentation_strategy::vsa: return "vsa";
    case Segmentation_strategy::d_charts: return "dcharts";
    case Segmentation_strategy::features: return "features";
    case Segmentation_strategy::iso_charts: return "isocharts";
  }
  return "unknown";
}

/// \ingroup PkgMeshParameterizationSegmentation
/// The figures of one chart of `segment_into_charts()`.
struct Chart_statistics
{
  /// number of faces
  std::size_t faces = 0;
  /// 3D area
  double area = 0;
  /// 3D length of the border: the chart's edges whose other side is another chart or no face
  double border_length = 0;
  /// the fitting error of the strategy when it has one: for `Segmentation_strategy::vsa`, the
  /// \f$L^{2,1}\f$ error \f$\sum_f |f| \, \|n_f - n\|^2\f$ of the chart's faces (areas \f$|f|\f$,
  /// unit normals \f$n_f\f$) against its own best plane (\f$n\f$, the normalized area-weighted
  /// mean normal), which is \f$2(A - |M|)\f$ for the chart's area \f$A\f$ and summed area vector
  /// \f$M\f$: 0 for a planar chart, up to rounding
  std::optional<double> fitting_error;
};

/// \ingroup PkgMeshParameterizationSegmentation
/// What `segment_into_charts()` did: its `outcome` (status, message, time of each phase) and, on
/// success, the charts. Converts to `true` exactly when the status is `Status::Success`.
class Segmentation_result : public Outcome_accessors<Segmentation_result>
{
public:
  /// a successful result with no chart
  Segmentation_result() = default;
  /// a result with this outcome and no chart
  Segmentation_result(Outcome o) : outcome(std::move(o)) {}

  /// the status, the message and the timings
  Outcome outcome;
  /// the strategy that drew the raw charts (`to_string()` of `Segmentation_strategy`)
  std::string strategy;
  /// number of charts; the chart ids of the face chart map are 0 to `number_of_charts - 1`
  std::size_t number_of_charts = 0;
  /// the figures of each chart, indexed by chart id
  std::vector<Chart_statistics> charts;
  /// number of labels the strategy gave
  std::size_t raw_charts = 0;
  /// number of charts added because a label was not edge-connected (each part became a chart)
  std::size_t disconnected_parts = 0;
  /// number of splits of a chart that was not a topological disk
  std::size_t disk_splits = 0;
  /// number of charts below `minimum_chart_size` merged into a neighbour
  std::size_t merged_charts = 0;
};

} // namespace Mesh_parameterization
} // namespace CGAL

#endif
