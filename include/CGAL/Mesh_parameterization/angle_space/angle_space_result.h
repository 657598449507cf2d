// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_ANGLE_SPACE_ANGLE_SPACE_RESULT_H
#define CGAL_MESH_PARAMETERIZATION_ANGLE_SPACE_ANGLE_SPACE_RESULT_H

/// \file angle_space_result.h
/// What the angle-space methods (`abf()`, `abf_plus_plus()`) report beyond a `Result`.

#include <CGAL/Mesh_parameterization/result.h>

#include <cstddef>
#include <limits>

namespace CGAL {
namespace Mesh_parameterization {

/// \ingroup PkgMeshParameterizationAngleSpace
/// The result of an angle-space method: a `Result` (`iterations` counts the Newton or
/// Gauss-Newton steps), with how well the solved angles meet the constraints of course
/// eqs. 5.1–5.3. The residuals are measured on the angles that were converted to uv.
struct Angle_space_result : Result
{
  /// the Euclidean norm of the gradient of the Lagrangian (angles and multipliers) at the
  /// solved angles; the iterations stop when it is below `tolerance`
  double gradient_norm = std::numeric_limits<double>::quiet_NaN();
  /// the largest \f$|\alpha_1^t + \alpha_2^t + \alpha_3^t - \pi|\f$ over the faces (eq. 5.1)
  double triangle_residual = std::numeric_limits<double>::quiet_NaN();
  /// the largest \f$|\sum_{v^*} \alpha - 2\pi|\f$ over the interior vertices (eq. 5.2)
  double planarity_residual = std::numeric_limits<double>::quiet_NaN();
  /// the largest \f$|\sum_{v^*} \log\sin\alpha_{k\oplus 1} - \sum_{v^*} \log\sin\alpha_{k\ominus 1}|\f$
  /// over the interior vertices (eq. 5.3 in logarithms): the relative error of the length of an
  /// edge after going once around the vertex with the sine rule
  double reconstruction_residual = std::numeric_limits<double>::quiet_NaN();
  /// the smallest solved angle, in radians
  double smallest_angle = std::numeric_limits<double>::quiet_NaN();
  /// the largest solved angle, in radians
  double largest_angle = std::numeric_limits<double>::quiet_NaN();
  /// the number of border vertices whose angle sum was constrained to keep the border convex
  /// (named parameter `convex_border`)
  std::size_t convex_border_constraints = 0;
  /// `abf_plus_plus()`: how many of the `iterations` were Newton steps (the Hessian of the
  /// Lagrangian, near the solution); the others were Gauss-Newton steps. `abf()`: all of them.
  std::size_t newton_steps = 0;
};

} // namespace Mesh_parameterization
} // namespace CGAL

#endif
