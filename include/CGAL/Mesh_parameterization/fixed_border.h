// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_FIXED_BORDER_H
#define CGAL_MESH_PARAMETERIZATION_FIXED_BORDER_H

/// \file fixed_border.h
/// Everything needed for fixed-border maps: `barycentric_map()`, every weight policy, the border
/// shapes and distributions, and the solver traits.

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
#include <CGAL/Mesh_parameterization/solvers/eigen_solvers.h>
#include <CGAL/Mesh_parameterization/solvers/sor_solver.h>
#include <CGAL/Mesh_parameterization/solvers/unpivoted_ldu.h>
#ifdef CGAL_MESH_PARAMETERIZATION_HAS_CHOLMOD
#include <CGAL/Mesh_parameterization/solvers/cholmod_solver.h>
#include <CGAL/Mesh_parameterization/solvers/supernodal_unpivoted_ldu.h>
#endif
#ifdef CGAL_MESH_PARAMETERIZATION_HAS_UMFPACK
#include <CGAL/Mesh_parameterization/solvers/umfpack_solver.h>
#endif

#endif
