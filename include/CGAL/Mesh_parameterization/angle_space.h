// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_ANGLE_SPACE_H
#define CGAL_MESH_PARAMETERIZATION_ANGLE_SPACE_H

/// \file angle_space.h
/// Everything of the angle-space methods (course ch. 5): `abf()`, `abf_plus_plus()`,
/// `circle_patterns()` and `angles_to_uv()`, with the solvers.

#include <CGAL/Mesh_parameterization/angle_space/abf.h>
#include <CGAL/Mesh_parameterization/angle_space/abf_plus_plus.h>
#include <CGAL/Mesh_parameterization/angle_space/abf_plus_plus_with_cones.h>
#include <CGAL/Mesh_parameterization/angle_space/angles_to_uv.h>
#include <CGAL/Mesh_parameterization/angle_space/circle_patterns.h>
#include <CGAL/Mesh_parameterization/solvers/default_solver.h>

#endif
