// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_FIXED_BORDER_H
#define CGAL_MESH_PARAMETERIZATION_FIXED_BORDER_H

/// \file fixed_border.h
/// Everything needed for fixed-border maps: `barycentric_map()`, every weight policy, the border
/// shapes and distributions, and the default solver (include a solver's own header, e.g.
/// `solvers/cholmod_solver.h`, to name it).

#include <CGAL/Mesh_parameterization/border/border_map.h>
#include <CGAL/Mesh_parameterization/fixed_border/barycentric_map.h>
#include <CGAL/Mesh_parameterization/fixed_border/weights/chord_weights.h>
#include <CGAL/Mesh_parameterization/fixed_border/weights/discrete_harmonic_weights.h>
#include <CGAL/Mesh_parameterization/fixed_border/weights/intrinsic_weights.h>
#include <CGAL/Mesh_parameterization/fixed_border/weights/mean_value_weights.h>
#include <CGAL/Mesh_parameterization/fixed_border/weights/shape_preserving_weights.h>
#include <CGAL/Mesh_parameterization/fixed_border/weights/uniform_weights.h>
#include <CGAL/Mesh_parameterization/fixed_border/weights/wachspress_weights.h>
#include <CGAL/Mesh_parameterization/solvers/default_solver.h>

#endif
