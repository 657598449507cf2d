// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

// CGAL's list of named parameters, followed by this package's. A CGAL package adds its named
// parameters to CGAL's list; a package outside CGAL cannot edit that file, so this one stands in
// for it: its folder is put before CGAL's in the include path (the CMake target
// CGAL::Mesh_parameterization does it), CGAL's Named_function_parameters.h reads it where it
// reads its own list, and `CGAL::parameters::vertex_point_map(vpm).check_validity(true)` chains
// CGAL's parameters and ours like any others. No include guard, as in CGAL's list.

#include_next <CGAL/STL_Extension/internal/parameters_interface.h>
#include <CGAL/Mesh_parameterization/internal/parameters_list.h>

#ifndef CGAL_MESH_PARAMETERIZATION_NAMED_PARAMETERS_IN_CGAL_LIST
#define CGAL_MESH_PARAMETERIZATION_NAMED_PARAMETERS_IN_CGAL_LIST 1
#endif
