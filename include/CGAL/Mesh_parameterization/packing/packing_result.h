// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_PACKING_PACKING_RESULT_H
#define CGAL_MESH_PARAMETERIZATION_PACKING_PACKING_RESULT_H

/// \file packing_result.h
/// What `pack_charts()` returns, and the names of its strategies: a header of its own, so that
/// code that only reads the result (a report writer) does not compile the packers.

#include <CGAL/Mesh_parameterization/result.h>

#include <cstddef>
#include <string>
#include <string_view>
#include <utility>

namespace CGAL {
namespace Mesh_parameterization {

/// \ingroup PkgMeshParameterizationPacking
/// How `pack_charts()` places the charts in the atlas (named parameter `packing_strategy`).
enum class Packing_strategy {
  tetris, ///< the Tetris packer of Lévy et al. 2002 (§4): each chart turned so that its
          ///< minimum-area bounding box is axis-aligned, longer side horizontal, tallest charts
          ///< first, each put on the horizon of what is packed where it wastes least area below
  raster  ///< each chart rasterized with its gutter and tried at eight orientations,
          ///< placed at the lowest free position of an occupancy bitmap (as xatlas's brute force)
};

/// \ingroup PkgMeshParameterizationPacking
/// A short, stable name of a strategy (`"tetris"`, `"raster"`), used in reports.
inline std::string_view to_string(Packing_strategy s)
{
  switch(s) {
    case Packing_strategy::tetris: return "tetris";
    case Packing_strategy::raster: return "raster";
  }
  return "unknown";
}

/// \ingroup PkgMeshParameterizationPacking
/// What `pack_charts()` did: its `outcome` (status, message, time of each phase) and, on success,
/// the figures of the atlas. Converts to `true` exactly when the status is `Status::Success`.
class Packing_result : public Outcome_accessors<Packing_result>
{
public:
  /// a successful result with no chart
  Packing_result() = default;
  /// a result with this outcome and no chart
  Packing_result(Outcome o) : outcome(std::move(o)) {}

  /// the status, the message and the timings
  Outcome outcome;
  /// the strategy that placed the charts (`to_string()` of `Packing_strategy`)
  std::string strategy;
  /// number of charts packed: the chart ids that have at least one face
  std::size_t number_of_charts = 0;
  /// number of charts placed with a rotation other than the identity
  std::size_t rotated_charts = 0;
  /// width of the atlas in texels: the named parameter `atlas_resolution`
  std::size_t width_in_texels = 0;
  /// height of the atlas in texels: `atlas_resolution` for a square atlas, else the rows the
  /// charts use (the uv are then in \f$[0,1] \times [0, h/w]\f$)
  std::size_t height_in_texels = 0;
  /// the uv area of the charts over the area of the atlas rectangle
  double utilization = 0;
  /// the factor by which every chart's uv were multiplied (before its rotation and translation):
  /// one for all charts, so that their texel densities stay equal
  double scale = 0;
  /// number of global scales at which a packing was tried (the search for the largest that fits)
  std::size_t attempts = 0;
};

} // namespace Mesh_parameterization
} // namespace CGAL

#endif
