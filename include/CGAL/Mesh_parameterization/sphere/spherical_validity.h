// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_SPHERE_SPHERICAL_VALIDITY_H
#define CGAL_MESH_PARAMETERIZATION_SPHERE_SPHERICAL_VALIDITY_H

/// \file spherical_validity.h
/// Whether a map of a closed genus-0 mesh onto the unit sphere is a bijection: the orientation of
/// every face seen from the centre, decided with an exact predicate, and the degree of the
/// covering, from the signed spherical areas.

#include <CGAL/Mesh_parameterization/concepts.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/number_utils.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <utility>
#include <vector>

namespace CGAL {
namespace Mesh_parameterization {

/// \ingroup PkgMeshParameterizationSphere
/// A read-write property map from the vertices of `G` to 3D points built from three doubles:
/// the output of the spherical maps (a point on the unit sphere per vertex).
template <typename Map, typename G>
concept Sphere_point_map =
  Triangle_face_graph<G> &&
  requires(Map m, typename boost::graph_traits<G>::vertex_descriptor v,
           typename boost::property_traits<Map>::value_type p) {
    put(m, v, p);
    { CGAL::to_double(get(m, v).x()) } -> std::convertible_to<double>;
    { CGAL::to_double(get(m, v).y()) } -> std::convertible_to<double>;
    { CGAL::to_double(get(m, v).z()) } -> std::convertible_to<double>;
  } &&
  std::constructible_from<typename boost::property_traits<Map>::value_type, double, double, double>;

/// \ingroup PkgMeshParameterizationSphere
/// A readable property map from the vertices of `G` to 3D points: what the spherical judges read.
template <typename Map, typename G>
concept Sphere_point_read_map =
  Triangle_face_graph<G> &&
  requires(const Map& m, typename boost::graph_traits<G>::vertex_descriptor v) {
    { CGAL::to_double(get(m, v).x()) } -> std::convertible_to<double>;
    { CGAL::to_double(get(m, v).y()) } -> std::convertible_to<double>;
    { CGAL::to_double(get(m, v).z()) } -> std::convertible_to<double>;
  };

/// \ingroup PkgMeshParameterizationSphere
/// The verdict of `check_spherical_validity()` on a map of a closed mesh onto the unit sphere.
template <typename TriangleMesh>
struct Spherical_validity
{
  /// the face type of `TriangleMesh`
  using face_descriptor = typename boost::graph_traits<TriangleMesh>::face_descriptor;

  /// the orientation a face must have not to be flipped, that of the majority of the faces:
  /// `CGAL::POSITIVE` when the faces turn counterclockwise seen from outside the sphere, as
  /// those of an outward-oriented mesh do under an orientation-preserving map
  CGAL::Orientation orientation = CGAL::POSITIVE;
  std::size_t positive_faces = 0; ///< faces with `orientation(O, p, q, r) == POSITIVE`
  std::size_t negative_faces = 0; ///< faces with `orientation(O, p, q, r) == NEGATIVE`
  /// faces whose orientation is opposite to `orientation`
  std::vector<face_descriptor> flipped_faces;
  /// faces whose plane contains the centre, or whose corners are collinear (two corners at the
  /// same point, or antipodal): they have no orientation
  std::vector<face_descriptor> degenerate_faces;
  /// the sum of the signed areas of the spherical triangles of the faces (geodesic triangles on
  /// the corners projected on the unit sphere), positive for the faces of `orientation`
  double spherical_area = 0;
  /// the total area of the flipped faces' spherical triangles
  double flipped_area = 0;
  /// `spherical_area` divided by \f$4\pi\f$ and rounded: the number of times the faces cover the
  /// sphere when no face is flipped or degenerate
  long covering_degree = 0;
  /// the largest \f$|\,\|p\| - 1|\f$ over the vertices: how far the points are from the unit sphere
  double largest_radius_error = 0;

  /// no flipped face and no degenerate face
  bool is_orientation_preserving() const { return flipped_faces.empty() && degenerate_faces.empty(); }
  /// the faces cover the sphere exactly once: no face is flipped or degenerate and the signed
  /// spherical areas sum to \f$4\pi\f$. Every face then keeps its orientation, so the map is a
  /// branched covering whose degree is the total area over \f$4\pi\f$; a covering of degree one
  /// has no branch point, and is a homeomorphism.
  bool is_bijective() const { return is_orientation_preserving() && covering_degree == 1; }
};

namespace internal {

using Sphere_vector = std::array<double, 3>;

inline double dot3(const Sphere_vector& a, const Sphere_vector& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

inline Sphere_vector normalized3(const Sphere_vector& a)
{
  const double n = std::sqrt(dot3(a, a));
  if(!(n > 0)) return a;
  return {a[0] / n, a[1] / n, a[2] / n};
}

// The signed area of the geodesic triangle of the unit vectors a, b, c (Van Oosterom and
// Strackee 1983: tan(E/2) = det(a, b, c) / (1 + a.b + b.c + c.a)), in (-2π, 2π).
inline double signed_spherical_area(const Sphere_vector& a, const Sphere_vector& b, const Sphere_vector& c)
{
  const double det = a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
                     a[2] * (b[0] * c[1] - b[1] * c[0]);
  return 2 * std::atan2(det, 1 + dot3(a, b) + dot3(b, c) + dot3(c, a));
}

template <typename Point>
Sphere_vector to_vector3(const Point& p)
{
  return {CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())};
}

} // namespace internal

/// \ingroup PkgMeshParameterizationSphere
/// Judges a map of the closed mesh `tm` onto the unit sphere centred at the origin. For each face
/// with images \f$p, q, r\f$ (in the order of the face), `CGAL::orientation(O, p, q, r)` of the
/// origin and the three points, computed with the exact predicates of
/// `CGAL::Exact_predicates_inexact_constructions_kernel` on the double coordinates, says whether
/// the face turns counterclockwise (`POSITIVE`) or clockwise seen from outside, or is degenerate
/// (its plane contains the centre); a face turned against the majority is flipped. The points
/// need not be exactly on the sphere (they seldom are in double): the orientation does not depend
/// on their distance to the centre, and the spherical areas are those of their projections.
///
/// The faces cover the sphere exactly once if and only if no face is flipped or degenerate and
/// their signed spherical areas sum to \f$4\pi\f$ (`Spherical_validity::is_bijective()`): the
/// test of coverage is the degree of the map, an integer once every face is well oriented, so the
/// rounding of the summed areas cannot change it. Runs in linear time; never modifies `tm`.
///
/// \tparam TriangleMesh a model of `Triangle_face_graph`
/// \tparam SpherePointMap a model of `Sphere_point_read_map`
/// \param tm a closed triangle mesh (what `check_input_mesh()` with
///   `Topology_requirement::Closed_genus_0` accepts); on a mesh with a border the faces cannot
///   cover the sphere and `covering_degree` says so
/// \param sphere_points the point of each vertex, on or near the unit sphere
template <Triangle_face_graph TriangleMesh, typename SpherePointMap>
  requires Sphere_point_read_map<SpherePointMap, TriangleMesh>
Spherical_validity<TriangleMesh> check_spherical_validity(const TriangleMesh& tm, const SpherePointMap& sphere_points)
{
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  using face_descriptor = typename boost::graph_traits<TriangleMesh>::face_descriptor;
  Spherical_validity<TriangleMesh> result;
  const K::Point_3 origin(0, 0, 0);
  auto orientation = K().orientation_3_object();
  std::vector<std::pair<face_descriptor, int>> signs;
  std::vector<double> areas;
  signs.reserve(num_faces(tm));
  areas.reserve(num_faces(tm));
  for(auto f : faces(tm)) {
    std::array<internal::Sphere_vector, 3> p;
    int k = 0;
    for(auto v : CGAL::vertices_around_face(halfedge(f, tm), tm))
      if(k < 3) p[std::size_t(k++)] = internal::to_vector3(get(sphere_points, v));
    const CGAL::Orientation o = orientation(origin, K::Point_3(p[0][0], p[0][1], p[0][2]),
                                            K::Point_3(p[1][0], p[1][1], p[1][2]),
                                            K::Point_3(p[2][0], p[2][1], p[2][2]));
    const int sign = o == CGAL::POSITIVE ? 1 : o == CGAL::NEGATIVE ? -1 : 0;
    if(sign > 0) ++result.positive_faces;
    if(sign < 0) ++result.negative_faces;
    signs.emplace_back(f, sign);
    areas.push_back(sign == 0 ? 0. : internal::signed_spherical_area(internal::normalized3(p[0]), internal::normalized3(p[1]),
                                                                     internal::normalized3(p[2])));
  }
  for(auto v : vertices(tm)) {
    const auto p = internal::to_vector3(get(sphere_points, v));
    const double e = std::abs(std::sqrt(internal::dot3(p, p)) - 1);
    if(!(e <= result.largest_radius_error)) result.largest_radius_error = e; // NaN stays
  }
  const int expected = result.negative_faces > result.positive_faces ? -1 : 1;
  result.orientation = expected > 0 ? CGAL::POSITIVE : CGAL::NEGATIVE;
  for(std::size_t i = 0; i < signs.size(); ++i) {
    const auto [f, sign] = signs[i];
    // an area of the wrong sign is a rounding of a nearly degenerate face: the predicate decides
    const double area = sign == 0 ? 0. : sign * std::abs(areas[i]);
    result.spherical_area += expected * area;
    if(sign == 0) result.degenerate_faces.push_back(f);
    else if(sign != expected) {
      result.flipped_faces.push_back(f);
      result.flipped_area += std::abs(area);
    }
  }
  result.covering_degree = std::isfinite(result.spherical_area)
                             ? long(std::lround(result.spherical_area / (4 * CGAL_PI)))
                             : 0;
  return result;
}

} // namespace Mesh_parameterization
} // namespace CGAL

#endif
