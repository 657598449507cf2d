// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_PACKING_INTERNAL_MINIMUM_AREA_BOX_H
#define CGAL_MESH_PARAMETERIZATION_PACKING_INTERNAL_MINIMUM_AREA_BOX_H

// The orientation of a chart's minimum-area bounding box: CGAL's rotating calipers
// (`min_rectangle_2`) on the convex hull of its uv.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/convex_hull_2.h>
#include <CGAL/min_quadrilateral_2.h>

#include <array>
#include <cmath>
#include <iterator>
#include <vector>

namespace CGAL {
namespace Mesh_parameterization {
namespace internal {

// The corners of the minimum-area bounding box of the points, in order; fewer than 4 when their
// hull is not a polygon.
inline std::vector<CGAL::Exact_predicates_inexact_constructions_kernel::Point_2>
minimum_area_box(const std::vector<std::array<double, 2>>& points)
{
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  std::vector<K::Point_2> in, hull, box;
  in.reserve(points.size());
  for(const auto& p : points) in.emplace_back(p[0], p[1]);
  CGAL::convex_hull_2(in.begin(), in.end(), std::back_inserter(hull));
  if(hull.size() < 3) return box;
  CGAL::min_rectangle_2(hull.begin(), hull.end(), std::back_inserter(box));
  return box;
}

// The angle by which to rotate the points (counterclockwise) so that their minimum-area
// bounding box is axis-aligned with its longer side along x; 0 when the hull is not a polygon.
inline double minimum_area_box_angle(const std::vector<std::array<double, 2>>& points)
{
  const auto box = minimum_area_box(points);
  if(box.size() != 4) return 0;
  const double ax = box[1].x() - box[0].x(), ay = box[1].y() - box[0].y();
  const double bx = box[2].x() - box[1].x(), by = box[2].y() - box[1].y();
  const bool a_longer = ax * ax + ay * ay >= bx * bx + by * by;
  const double angle = -std::atan2(a_longer ? ay : by, a_longer ? ax : bx);
  return std::isfinite(angle) ? angle : 0;
}

// The area of the minimum-area bounding box of the points; 0 when their hull is not a polygon.
inline double minimum_area_box_area(const std::vector<std::array<double, 2>>& points)
{
  const auto box = minimum_area_box(points);
  if(box.size() != 4) return 0;
  const double ax = box[1].x() - box[0].x(), ay = box[1].y() - box[0].y();
  const double bx = box[2].x() - box[1].x(), by = box[2].y() - box[1].y();
  return std::sqrt((ax * ax + ay * ay) * (bx * bx + by * by));
}

} // namespace internal
} // namespace Mesh_parameterization
} // namespace CGAL

#endif
