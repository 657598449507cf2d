// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_FREE_BORDER_H
#define CGAL_MESH_PARAMETERIZATION_FREE_BORDER_H

/// \file free_border.h
/// Everything of the linear free-border methods (course §4.3): `lscm()`,
/// `discrete_conformal_map()` and `spectral_conformal_map()`, and `boundary_first_flattening()`
/// (Sawhney & Crane 2017), with the solvers.

#include <CGAL/Mesh_parameterization/free_border/bff_cones.h>
#include <CGAL/Mesh_parameterization/free_border/boundary_first_flattening.h>
#include <CGAL/Mesh_parameterization/free_border/discrete_conformal_map.h>
#include <CGAL/Mesh_parameterization/free_border/lscm.h>
#include <CGAL/Mesh_parameterization/free_border/place_cones.h>
#include <CGAL/Mesh_parameterization/free_border/spectral_conformal_map.h>
#include <CGAL/Mesh_parameterization/solvers/default_solver.h>

#endif
