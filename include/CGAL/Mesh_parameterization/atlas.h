// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_ATLAS_H
#define CGAL_MESH_PARAMETERIZATION_ATLAS_H

/// \file atlas.h
/// Texture atlases of any mesh: `compute_atlas()` and `Atlas_result`.

#include <CGAL/Mesh_parameterization/atlas/compute_atlas.h>

#endif
