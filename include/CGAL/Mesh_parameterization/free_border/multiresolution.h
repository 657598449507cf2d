// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_FREE_BORDER_MULTIRESOLUTION_H
#define CGAL_MESH_PARAMETERIZATION_FREE_BORDER_MULTIRESOLUTION_H

/// \file multiresolution.h
/// `Multiresolution`, the value of the `multiresolution` named parameter of
/// `minimize_distortion()`: the hierarchy of course Fig. 4.7, built with CGAL's
/// Surface_mesh_simplification, which only the translation units that include this header compile.

#include <CGAL/Mesh_parameterization/free_border/internal/multiresolution.h>

#include <Eigen/Core>

#include <array>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Mesh_parameterization {

/// \ingroup PkgMeshParameterizationNonLinear
/// Asks `minimize_distortion()` to optimize a simplified mesh first (half-edge collapses with
/// CGAL's Surface_mesh_simplification) and to put the vertices back level by level, each level
/// optimized in turn (course Fig. 4.7): pass `parameters::multiresolution(Multiresolution{})`.
struct Multiresolution
{
  /// the vertices of the coarsest level; 0, the default, for a sixteenth of the mesh's (at least 300)
  std::size_t coarse_vertices = 0;

  /// \cond SKIP_IN_MANUAL
  // the hierarchy's minimization, called by minimize_distortion()
  template <typename Energy, typename Optimize>
  internal::Minimization_outcome minimize(const Energy& energy, const std::vector<std::array<double, 3>>& points,
                                          const std::vector<std::array<int, 3>>& triangles, Eigen::VectorXd& x,
                                          const internal::Minimization_options& options, Optimize optimize_level) const
  {
    return internal::multiresolution_minimize(energy, points, triangles, x, options, optimize_level, coarse_vertices);
  }
  /// \endcond
};

} // namespace Mesh_parameterization
} // namespace CGAL

#endif // CGAL_MESH_PARAMETERIZATION_FREE_BORDER_MULTIRESOLUTION_H
