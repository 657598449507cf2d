// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_SPHERE_MOBIUS_CENTERING_H
#define CGAL_MESH_PARAMETERIZATION_SPHERE_MOBIUS_CENTERING_H

/// \file mobius_centering.h
/// The Möbius normalization of a map onto the sphere: the conformal automorphism of the sphere
/// that puts the area-weighted centroid of the faces at the centre.

#include <CGAL/Mesh_parameterization/concepts.h>
#include <CGAL/Mesh_parameterization/parameters.h>
#include <CGAL/Mesh_parameterization/sphere/internal/indexed_sphere_mesh.h>
#include <CGAL/Mesh_parameterization/sphere/spherical_result.h>
#include <CGAL/Mesh_parameterization/sphere/spherical_validity.h>

#include <CGAL/boost/graph/named_params_helper.h>

#include <Eigen/Dense>

#include <cmath>
#include <cstddef>
#include <string>

namespace CGAL {
namespace Mesh_parameterization {

/// \ingroup PkgMeshParameterizationSphere
/// What `mobius_centering()` did.
struct Mobius_centering_result
{
  /// number of Möbius steps applied
  std::size_t iterations = 0;
  /// the norm of the area-weighted centroid of the faces before the first step
  double initial_centroid_norm = 0;
  /// the norm of the area-weighted centroid of the faces after the last step
  double centroid_norm = 0;
  /// `true` if `centroid_norm` is at most the tolerance
  bool converged = false;
};

namespace internal {

// The Möbius transformation of the unit ball that sends c (|c| < 1) to the centre, on a point x
// of the unit sphere: (1 - |c|^2)(x - c)/|x - c|^2 - c. It maps the sphere onto itself, keeps
// its orientation and its angles.
inline Eigen::Vector3d mobius_to_centre(const Eigen::Vector3d& c, const Eigen::Vector3d& x)
{
  const Eigen::Vector3d d = x - c;
  return ((1 - c.squaredNorm()) / d.squaredNorm()) * d - c;
}

// Moves the points by Möbius transformations until the area centroid is within `tolerance` of
// the centre (Baden, Crane and Kazhdan 2018, "Möbius registration", the centring step): at the
// identity, the transformation of the point c moves x by -2 (I - x x^T) c, so the centroid mu
// moves by -2 (I - M) c with M the area-weighted second moment of the face points; the step
// c = (I - M)^-1 mu / 2 cancels it to first order. A step that does not lower |mu| is halved.
template <typename TM>
Mobius_centering_result center_by_mobius(const Indexed_sphere_mesh<TM>& m, Sphere_points& x,
                                         std::size_t maximum_iterations, double tolerance)
{
  Mobius_centering_result r;
  for(auto& p : x) p.normalize();
  Eigen::Vector3d mu = area_centroid(m, x);
  r.initial_centroid_norm = mu.norm();
  Sphere_points trial(x.size());
  while(!(mu.norm() <= tolerance) && r.iterations < maximum_iterations) {
    Eigen::Matrix3d M = Eigen::Matrix3d::Zero();
    for(std::size_t f = 0; f < m.faces.size(); ++f) {
      const auto& t = m.faces[f];
      const Eigen::Vector3d c = (x[std::size_t(t[0])] + x[std::size_t(t[1])] + x[std::size_t(t[2])]).normalized();
      M += m.areas[f] * c * c.transpose();
    }
    M /= m.total_area;
    // the Jacobian is singular when all the area is at one point: a small shift keeps the step
    // finite, and the halving below keeps it useful
    Eigen::Vector3d c = 0.5 * (Eigen::Matrix3d::Identity() - M + 1e-6 * Eigen::Matrix3d::Identity()).ldlt().solve(mu);
    if(!c.allFinite()) break;
    // well inside the ball: a transformation with |c| near 1 crushes most of the sphere
    if(c.norm() > 0.9) c *= 0.9 / c.norm();
    bool improved = false;
    for(int halving = 0; halving < 40 && !improved; ++halving, c *= 0.5) {
      for(std::size_t i = 0; i < x.size(); ++i) trial[i] = mobius_to_centre(c, x[i]).normalized();
      const Eigen::Vector3d trial_mu = area_centroid(m, trial);
      if(trial_mu.norm() < mu.norm()) {
        improved = true;
        std::swap(x, trial);
        mu = trial_mu;
      }
    }
    if(!improved) break;
    ++r.iterations;
  }
  r.centroid_norm = mu.norm();
  r.converged = r.centroid_norm <= tolerance;
  return r;
}

// The Möbius normalization that ends a spherical method: its steps into `r`, and
// `Status::Not_converged` when it stopped with the centroid above the tolerance.
template <typename TM>
void normalize_spherical_map(Spherical_result& r, const Indexed_sphere_mesh<TM>& m, Sphere_points& x,
                             std::size_t maximum_iterations, double tolerance)
{
  const Mobius_centering_result mc = center_by_mobius(m, x, maximum_iterations, tolerance);
  r.mobius_iterations = mc.iterations;
  if(!mc.converged)
    r.outcome.fail(Status::Not_converged, "the Möbius normalization stopped with the area centroid at " +
                                            std::to_string(mc.centroid_norm) + " from the centre, above the tolerance");
}

} // namespace internal

/// \ingroup PkgMeshParameterizationSphere
/// The Möbius normalization of a map onto the unit sphere (course §8.1, Haker et al. 2000): moves
/// the points of `sphere_points` by the conformal automorphism of the sphere (a boost, the
/// Möbius transformation of the unit ball that sends a point \f$c\f$ of the ball to the centre)
/// that puts the area-weighted centroid of the faces at the origin. The centroid is
/// \f$\mu = \sum_f A_f \, \hat c_f / \sum_f A_f\f$, where \f$A_f\f$ is the 3D area of the face
/// and \f$\hat c_f\f$ the projection on the sphere of the mean of its images: the surface's area,
/// carried to the sphere by the map, is then balanced around the centre. Angles are kept, so a
/// conformal map stays conformal and its area distortion is spread evenly instead of shrinking
/// one side of the sphere; the orientation of every face, and so the verdict of
/// `check_spherical_validity()`, is kept up to rounding.
///
/// Newton's iteration (Baden, Crane and Kazhdan 2018, the centring step of their Möbius
/// registration), each step halved until it lowers \f$|\mu|\f$, from the identity; the points
/// are first projected on the sphere.
///
/// \tparam TriangleMesh a model of `Triangle_face_graph`
/// \tparam SpherePointMap a model of `Sphere_point_map`
/// \param tm the mesh; it is not modified
/// \param sphere_points the points of the vertices on the unit sphere, read and rewritten
/// \param np optional named parameters among those listed below
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{tolerance}
///     \cgalParamDescription{the norm of the centroid at which the iteration stops}
///     \cgalParamDefault{1e-9}
///   \cgalParamNEnd
///   \cgalParamNBegin{maximum_iterations}
///     \cgalParamDescription{the largest number of Möbius steps}
///     \cgalParamDefault{100}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{the 3D points, whose face areas weigh the faces}
///     \cgalParamDefault{`get(CGAL::vertex_point, tm)`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
/// \return the number of steps and the norm of the centroid before and after; `converged` is
///   `false` when the iteration stopped at `maximum_iterations`, or could not lower the norm
///   any more, above the tolerance
template <Triangle_face_graph TriangleMesh, typename SpherePointMap,
          typename NamedParameters = CGAL::parameters::Default_named_parameters>
  requires Sphere_point_map<SpherePointMap, TriangleMesh>
Mobius_centering_result mobius_centering(const TriangleMesh& tm, SpherePointMap sphere_points,
                                         const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  const auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                    get_const_property_map(CGAL::vertex_point, tm));
  const double tolerance = choose_parameter(get_parameter(np, internal_np::tolerance), 1e-9);
  const std::size_t maximum_iterations =
    choose_parameter(get_parameter(np, internal_np::maximum_iterations), std::size_t(100));
  const internal::Indexed_sphere_mesh<TriangleMesh> m(tm, vpm);
  internal::Sphere_points x = internal::read_sphere_points(m, sphere_points);
  const Mobius_centering_result r = internal::center_by_mobius(m, x, maximum_iterations, tolerance);
  internal::write_sphere_points(m, x, sphere_points);
  return r;
}

} // namespace Mesh_parameterization
} // namespace CGAL

#endif
