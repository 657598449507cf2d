// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_METRICS_QUALITY_VERDICT_H
#define CGAL_MESH_PARAMETERIZATION_METRICS_QUALITY_VERDICT_H

/// \file quality_verdict.h
/// The quality verdict that every method gives with its map (`Result::quality`): the faces
/// whose stretch exceeds a bound.

#include <CGAL/Mesh_parameterization/internal/corner_uv.h>
#include <CGAL/Mesh_parameterization/internal/named_parameters_helpers.h>
#include <CGAL/Mesh_parameterization/metrics/face_jacobian.h>
#include <CGAL/Mesh_parameterization/parameters.h>
#include <CGAL/Mesh_parameterization/result.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

namespace CGAL {
namespace Mesh_parameterization {
namespace internal {

// The default of `stretch_bound`: a face whose texture is stretched a hundred times along some
// direction on the surface, whatever the method, is a face the map has all but collapsed.
constexpr double default_stretch_bound = 100;

template <typename NP>
double stretch_bound(const NP& np)
{
  return double(CGAL::parameters::choose_parameter(CGAL::parameters::get_parameter(np, internal_np::stretch_bound),
                                                   default_stretch_bound));
}

// The verdict of the map `uv` of `tm` for the bound of np (Quality_verdict says what stretch
// is), in two passes over the faces: the areas that scale the layout, then the stretches.
template <typename TM, typename UvMap, typename NP>
Quality_verdict quality_verdict(const TM& tm, const UvMap& uv, const NP& np)
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  const auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                    get_const_property_map(CGAL::vertex_point, tm));
  Quality_verdict q;
  q.stretch_bound = stretch_bound(np);
  std::vector<double> sigma2;
  sigma2.reserve(num_faces(tm));
  double area = 0, uv_area = 0;
  for(auto f : faces(tm)) {
    const auto h = halfedge(f, tm);
    const auto a = source(h, tm), b = target(h, tm), c = target(next(h, tm), tm);
    const auto t = face_uv(tm, uv, h); // a vertex or a corner map
    const Face_jacobian fj = face_jacobian(to_array(get(vpm, a)), to_array(get(vpm, b)), to_array(get(vpm, c)),
                                           t[0], t[1], t[2]);
    if(!(fj.area > 0)) {
      ++q.unmeasured_faces;
      continue;
    }
    area += fj.area;
    uv_area += std::abs(fj.uv_area);
    sigma2.push_back(fj.sigma2);
  }
  const double scale = uv_area > 0 ? std::sqrt(area / uv_area) : 1.;
  for(const double s : sigma2) {
    const double stretch = s > 0 ? 1 / (scale * s) : std::numeric_limits<double>::infinity();
    q.largest_stretch = std::max(q.largest_stretch, stretch);
    if(!(stretch <= q.stretch_bound)) ++q.faces_above_stretch_bound;
  }
  return q;
}

// Gives the result of a method the verdict of the map it wrote.
template <typename TM, typename UvMap, typename NP>
void record_quality(Result& r, const TM& tm, const UvMap& uv, const NP& np)
{
  r.quality = quality_verdict(tm, uv, np);
}

} // namespace internal
} // namespace Mesh_parameterization
} // namespace CGAL

#endif // CGAL_MESH_PARAMETERIZATION_METRICS_QUALITY_VERDICT_H
