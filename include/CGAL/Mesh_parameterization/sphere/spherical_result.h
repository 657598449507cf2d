// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_SPHERE_SPHERICAL_RESULT_H
#define CGAL_MESH_PARAMETERIZATION_SPHERE_SPHERICAL_RESULT_H

/// \file spherical_result.h
/// What the spherical maps return, and the names of the methods: a header of its own, so that
/// code that only reads the result (a report writer) does not compile the methods.

#include <CGAL/Mesh_parameterization/result.h>

#include <cstddef>
#include <limits>
#include <string>
#include <string_view>
#include <utility>

namespace CGAL {
namespace Mesh_parameterization {

/// \ingroup PkgMeshParameterizationSphere
/// The method of `spherical_map()` (named parameter `sphere_method`).
enum class Sphere_method {
  stereographic,  ///< a planar conformal map plus stereographic projection, `stereographic_spherical_map()`
  gauss_seidel,   ///< projected Gauss-Seidel relaxation, `gauss_seidel_spherical_map()`
  two_hemispheres, ///< two disks mapped onto the two hemispheres, `two_hemispheres_spherical_map()`
  spherical_barycentric, ///< spherical barycentric coordinates, `spherical_barycentric_map()`
  praun_hoppe ///< multiresolution stretch-minimizing embedding, `praun_hoppe_spherical_map()`
};

/// \ingroup PkgMeshParameterizationSphere
/// A short, stable name of a method (`"stereographic"`, `"gauss-seidel"`, `"hemispheres"`,
/// `"barycentric"`, `"praun-hoppe"`), used in reports and by the `unwrap` tool.
inline std::string_view to_string(Sphere_method m)
{
  switch(m) {
    case Sphere_method::stereographic: return "stereographic";
    case Sphere_method::gauss_seidel: return "gauss-seidel";
    case Sphere_method::two_hemispheres: return "hemispheres";
    case Sphere_method::spherical_barycentric: return "barycentric";
    case Sphere_method::praun_hoppe: return "praun-hoppe";
  }
  return "unknown";
}

/// \ingroup PkgMeshParameterizationSphere
/// The distortion of a map onto the sphere, aggregated over the faces (see
/// `spherical_distortion()`). Means are weighted by 3D face area; faces of zero 3D area are left
/// out; a face whose image is degenerate has infinite values.
struct Spherical_distortion
{
  std::size_t faces = 0;           ///< faces measured
  std::size_t zero_area_faces = 0; ///< faces of zero 3D area, left out
  /// mean of the conformal distortion \f$\sigma_1/\sigma_2\f$ of each face (1 when conformal),
  /// the singular values of the linear map from the 3D triangle to the triangle of its images
  double mean_conformal_distortion = 0;
  double max_conformal_distortion = 0; ///< largest conformal distortion of a face
  /// mean of the area distortion \f$\max(r, 1/r)\f$ of each face (1 when area-preserving), where
  /// \f$r\f$ is the fraction of the sphere its spherical triangle covers over the fraction of the
  /// surface area the face has
  double mean_area_distortion = 0;
  double max_area_distortion = 0; ///< largest area distortion of a face
  /// the L2 stretch of Sander et al. 2001 of the map from the chord triangles on the sphere to the
  /// 3D faces, \f$\sqrt{\sum_T A_T (\Gamma_T^2 + \gamma_T^2)/2 \,/\, \sum_T A_T}\f$ with
  /// \f$\Gamma_T \ge \gamma_T\f$ the singular values of that map on face \f$T\f$ and \f$A_T\f$
  /// its 3D area, the surface scaled to the total area of the chord triangles: 1 when every face
  /// keeps its shape and its share of the area, larger otherwise
  double l2_stretch = 0;
};

/// \ingroup PkgMeshParameterizationSphere
/// What a spherical map did: its `outcome` (status, message, time of each phase) and the figures
/// of the run and of the map. Converts to `true` exactly when the status is `Status::Success`.
/// The statuses: the input checks of `check_input_mesh()` for `Topology_requirement::Closed_genus_0`
/// (the map is not written); those of each method's own steps (`Status::Solver_failure`,
/// `Status::Degenerate_face`, `Status::Vanishing_weight_sum`: not written);
/// `Status::Invalid_map` (the map is written, but the spherical judge found flipped or degenerate
/// faces or a covering of degree other than one; with `collapsed` when the method detected a
/// collapse); `Status::Not_converged` (the map is written and bijective, but an iteration stopped
/// at its maximum before its tolerance: the Möbius normalization, or the relaxation).
class Spherical_result : public Outcome_accessors<Spherical_result>
{
public:
  /// a successful result with no figures
  Spherical_result() = default;
  /// a result with this outcome and no figures
  Spherical_result(Outcome o) : outcome(std::move(o)) {}

  /// the status, the message and the timings
  Outcome outcome;
  /// name of the method (e.g. `"stereographic, discrete harmonic weights"`)
  std::string method;
  /// name of the sparse solver of the planar step (empty if none ran)
  std::string solver;

  /// \name The run
  /// @{

  /// number of sweeps of an iterative method, or of Newton steps of `spherical_barycentric_map()`
  /// (0 for the stereographic map)
  std::size_t iterations = 0;
  /// number of steps of the Möbius normalization (0 when it did not run)
  std::size_t mobius_iterations = 0;
  /// the norm of the area-weighted centroid of the faces on the sphere at the end (see
  /// `mobius_centering()`); NaN when the map was not written
  double centroid_norm = std::numeric_limits<double>::quiet_NaN();
  /// `true` when the relaxation of `gauss_seidel_spherical_map()` or the Newton iteration of
  /// `spherical_barycentric_map()` detected a collapse
  bool collapsed = false;
  /// number of negative weights (vertex, neighbour) pairs of the planar step or the relaxation:
  /// cotangent weights are negative across obtuse angles, and may fold the map
  std::size_t negative_weights = 0;
  /// @}

  /// \name The verdict of the spherical judge, `check_spherical_validity()`
  /// @{
  std::size_t flipped_faces = 0;    ///< faces turned against the majority
  std::size_t degenerate_faces = 0; ///< faces whose plane contains the centre
  double spherical_area = 0;        ///< the summed signed spherical areas (\f$4\pi\f$ when bijective)
  double flipped_area = 0;          ///< the spherical area of the flipped faces
  long covering_degree = 0;         ///< `spherical_area` over \f$4\pi\f$, rounded
  /// `true` when the map was written and the faces cover the sphere exactly once
  bool bijective = false;
  /// @}

  /// the distortion of the map, when it was written
  Spherical_distortion distortion;

  /// `true` when the map was written and the judge found it bijective
  bool is_bijective() const { return bijective; }
};

} // namespace Mesh_parameterization
} // namespace CGAL

#endif
