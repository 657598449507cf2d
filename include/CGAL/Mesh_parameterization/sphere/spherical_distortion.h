// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_SPHERE_SPHERICAL_DISTORTION_H
#define CGAL_MESH_PARAMETERIZATION_SPHERE_SPHERICAL_DISTORTION_H

/// \file spherical_distortion.h
/// How much a map onto the sphere distorts angles and areas, per face and aggregated.

#include <CGAL/Mesh_parameterization/metrics/face_jacobian.h>
#include <CGAL/Mesh_parameterization/parameters.h>
#include <CGAL/Mesh_parameterization/sphere/internal/indexed_sphere_mesh.h>
#include <CGAL/Mesh_parameterization/sphere/spherical_result.h>
#include <CGAL/Mesh_parameterization/sphere/spherical_validity.h>

#include <CGAL/boost/graph/named_params_helper.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace CGAL {
namespace Mesh_parameterization {

namespace internal {

// The conformal and area distortion of each face, aggregated (see Spherical_distortion).
template <typename TM, typename VPM>
Spherical_distortion spherical_distortion(const TM& tm, const VPM& vpm, const Indexed_sphere_mesh<TM>& m,
                                          const Sphere_points& x)
{
  Spherical_distortion d;
  const double inf = std::numeric_limits<double>::infinity();
  double weight = 0, stretch = 0, chord_area = 0;
  for(std::size_t f = 0; f < m.faces.size(); ++f) {
    const auto& t = m.faces[f];
    std::array<std::array<double, 3>, 3> p;
    std::array<Sphere_vector, 3> q;
    for(int k = 0; k < 3; ++k) {
      const Eigen::Vector3d a = m.point(tm, vpm, t[std::size_t(k)]);
      p[std::size_t(k)] = {a[0], a[1], a[2]};
      const Eigen::Vector3d& b = x[std::size_t(t[std::size_t(k)])];
      q[std::size_t(k)] = normalized3({b[0], b[1], b[2]});
    }
    double x1, x2, y2;
    if(!local_frame(p[0], p[1], p[2], x1, x2, y2)) {
      ++d.zero_area_faces;
      continue;
    }
    const double area = 0.5 * x1 * y2;
    // the triangle of the images in its own frame: the ratio of singular values does not depend
    // on the frame
    double u1, u2, v2;
    double conformal = inf, area_distortion = inf;
    if(!local_frame(q[0], q[1], q[2], u1, u2, v2)) stretch = inf;
    else {
      const Face_jacobian j = face_jacobian(p[0], p[1], p[2], {0., 0.}, {u1, 0.}, {u2, v2});
      if(j.sigma2 > 0) conformal = j.sigma1 / j.sigma2;
      stretch += j.sigma2 > 0 ? area * (1 / (j.sigma1 * j.sigma1) + 1 / (j.sigma2 * j.sigma2)) / 2 : inf;
      chord_area += 0.5 * u1 * v2;
      const double sphere_fraction = std::abs(signed_spherical_area(q[0], q[1], q[2])) / (4 * CGAL_PI);
      const double surface_fraction = area / m.total_area;
      const double ratio = sphere_fraction / surface_fraction;
      if(ratio > 0) area_distortion = std::max(ratio, 1 / ratio);
    }
    ++d.faces;
    weight += area;
    d.mean_conformal_distortion += area * conformal;
    d.mean_area_distortion += area * area_distortion;
    d.max_conformal_distortion = std::max(d.max_conformal_distortion, conformal);
    d.max_area_distortion = std::max(d.max_area_distortion, area_distortion);
  }
  if(weight > 0) {
    d.mean_conformal_distortion /= weight;
    d.mean_area_distortion /= weight;
    d.l2_stretch = std::sqrt(stretch / weight * chord_area / weight);
  }
  return d;
}

// The last step of every spherical map: the judge and the distortion of the written points, and
// the status that follows. `Status::Invalid_map` replaces `Status::Success` and
// `Status::Not_converged` (whose message is kept after the counts) when the map is not bijective.
template <typename TM, typename VPM>
void conclude_spherical_map(Spherical_result& r, const TM& tm, const VPM& vpm,
                            const Indexed_sphere_mesh<TM>& m, const Sphere_points& x)
{
  // the judge reads the points through a property map of the vertices
  using Point = CGAL::Exact_predicates_inexact_constructions_kernel::Point_3;
  auto points = vertex_map<Point>(tm, Point(0, 0, 0));
  for(std::size_t i = 0; i < m.vertices.size(); ++i) put(points, m.vertices[i], Point(x[i][0], x[i][1], x[i][2]));
  const auto v = check_spherical_validity(tm, points);
  r.flipped_faces = v.flipped_faces.size();
  r.degenerate_faces = v.degenerate_faces.size();
  r.spherical_area = v.spherical_area;
  r.flipped_area = v.flipped_area;
  r.covering_degree = v.covering_degree;
  r.bijective = v.is_bijective();
  r.distortion = spherical_distortion(tm, vpm, m, x);
  r.centroid_norm = area_centroid(m, x).norm();
  if(r.bijective && !r.collapsed) return;
  if(r.status() != Status::Success && r.status() != Status::Not_converged) return;
  std::string message = std::string(r.collapsed ? "the relaxation collapsed; " : "") + "the map is not a bijection onto the sphere: " +
                        std::to_string(r.flipped_faces) + " flipped faces, " + std::to_string(r.degenerate_faces) +
                        " degenerate faces, covering degree " + std::to_string(r.covering_degree) +
                        "; the sphere points are written";
  if(r.status() == Status::Not_converged) message += "; also " + r.message();
  r.outcome.fail(Status::Invalid_map, std::move(message));
}

} // namespace internal

/// \ingroup PkgMeshParameterizationSphere
/// The distortion of a map of `tm` onto the unit sphere: for each face, the conformal distortion
/// \f$\sigma_1/\sigma_2\f$ of the linear map from its 3D triangle to the triangle of its images
/// (the chords of the sphere: the discrete counterpart of the angle distortion, 1 for a
/// similarity), and the area distortion \f$\max(r, 1/r)\f$, \f$r\f$ the fraction of the sphere
/// that its spherical triangle covers over the fraction of the surface area it has; their
/// area-weighted means and maxima. Orientation is ignored (a flipped face has the distortion of
/// its mirror image; flips are judged by `check_spherical_validity()`).
///
/// \tparam TriangleMesh a model of `Triangle_face_graph`
/// \tparam SpherePointMap a model of `Sphere_point_read_map`
/// \param tm the mesh
/// \param sphere_points the points of the vertices, on or near the unit sphere (projected on it)
/// \param np optional named parameters among those listed below
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{vertex_point_map} \cgalParamDefault{`get(CGAL::vertex_point, tm)`} \cgalParamNEnd
/// \cgalNamedParamsEnd
template <Triangle_face_graph TriangleMesh, typename SpherePointMap,
          typename NamedParameters = CGAL::parameters::Default_named_parameters>
  requires Sphere_point_read_map<SpherePointMap, TriangleMesh>
Spherical_distortion spherical_distortion(const TriangleMesh& tm, const SpherePointMap& sphere_points,
                                          const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  const auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                    get_const_property_map(CGAL::vertex_point, tm));
  const internal::Indexed_sphere_mesh<TriangleMesh> m(tm, vpm);
  return internal::spherical_distortion(tm, vpm, m, internal::read_sphere_points(m, sphere_points));
}

} // namespace Mesh_parameterization
} // namespace CGAL

#endif
