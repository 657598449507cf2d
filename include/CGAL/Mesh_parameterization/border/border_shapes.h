// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_BORDER_BORDER_SHAPES_H
#define CGAL_MESH_PARAMETERIZATION_BORDER_BORDER_SHAPES_H

/// \file border_shapes.h
/// Shapes of a fixed border and distributions of the border vertices along them (course §3.4).

#include <CGAL/number_utils.h>

#include <array>
#include <cmath>
#include <vector>

namespace CGAL {
namespace Mesh_parameterization {

/// \ingroup PkgMeshParameterizationBorder
/// The border is mapped onto the unit circle, counterclockwise. Convex: with positive weights the
/// barycentric map is a bijection (Tutte 1963, Floater 1997). The default shape.
struct Circle_border {};

/// \ingroup PkgMeshParameterizationBorder
/// The border is mapped onto the unit square [0,1]², counterclockwise from (0,0). Four border
/// vertices go to the corners: the ones given with the `corners` named parameter, in the order
/// of the border, or by default the vertices nearest to the quarters of the distribution.
struct Square_border {};

/// \ingroup PkgMeshParameterizationBorder
/// The border is mapped onto the rectangle \f$[0,a]\times[0,1]\f$ of aspect ratio (width over
/// height) \f$a\f$ = `aspect`, counterclockwise from (0,0); `aspect` 1 is `Square_border`. Four
/// border vertices go to the corners, chosen as for the square: the ones given with the
/// `corners` named parameter, in the order of the border, or by default the vertices nearest to
/// the corners' fractions of the rectangle's perimeter. An aspect that is not positive and finite
/// is rejected with `Status::Invalid_option`. Convex, as the square: with positive weights the
/// barycentric map is a bijection.
struct Rectangle_border
{
  /// the width over the height of the rectangle, positive
  double aspect = 1;
};

/// \ingroup PkgMeshParameterizationBorder
/// The border is mapped onto a strictly convex polygon given by its corners, in counterclockwise
/// or clockwise order (a clockwise polygon is reversed). A polygon that is not strictly convex is
/// rejected with `Status::Non_convex_polygon`. As with `Square_border`, border vertices go to the
/// corners: those of the `corners` named parameter, or by default the vertices nearest to the
/// corners' positions along the perimeter.
struct Convex_polygon_border
{
  /// the corners of the polygon, as (x, y) pairs
  std::vector<std::array<double, 2>> corners;

  Convex_polygon_border() = default;
  /// the polygon of the points of `range` (anything with `x()` and `y()`)
  template <typename PointRange>
  explicit Convex_polygon_border(const PointRange& range)
  {
    for(const auto& p : range) corners.push_back({CGAL::to_double(p.x()), CGAL::to_double(p.y())});
  }
  /// the polygon of the given (x, y) pairs
  explicit Convex_polygon_border(std::vector<std::array<double, 2>> c) : corners(std::move(c)) {}
};

/// \ingroup PkgMeshParameterizationBorder
/// Each border vertex is projected onto the least-squares plane of the border vertices (course
/// §3.4), with axes chosen so that the projected border runs counterclockwise. For a planar mesh
/// this is an isometry, so that weights with linear reproduction reproduce the mesh. The shape is
/// generally not convex, so the map may fold; a projected border that is not a simple polygon
/// (checked with exact predicates) is rejected with `Status::Border_not_simple`. The
/// distribution is not used.
struct Projected_border {};

/// \ingroup PkgMeshParameterizationBorder
/// Border vertices are spread at equal distances along the shape.
struct Uniform_distribution
{
  /// the parameter step of a border edge of 3D length `length`
  double step(double /*length*/) const { return 1.; }
};

/// \ingroup PkgMeshParameterizationBorder
/// Border vertices are spread in proportion to the 3D lengths of the border edges (chord length,
/// Ahlberg et al. 1967). The default distribution.
struct Chord_length_distribution
{
  /// the parameter step of a border edge of 3D length `length`
  double step(double length) const { return length; }
};

/// \ingroup PkgMeshParameterizationBorder
/// Border vertices are spread in proportion to the square roots of the border edge lengths
/// (centripetal, Lee 1989), which places vertices more evenly than chord length where the border
/// has very short and very long edges.
struct Centripetal_distribution
{
  /// the parameter step of a border edge of 3D length `length`
  double step(double length) const { return std::sqrt(length); }
};

} // namespace Mesh_parameterization
} // namespace CGAL

#endif // CGAL_MESH_PARAMETERIZATION_BORDER_BORDER_SHAPES_H
