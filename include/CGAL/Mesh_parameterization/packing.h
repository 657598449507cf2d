// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_PACKING_H
#define CGAL_MESH_PARAMETERIZATION_PACKING_H

/// \file packing.h
/// Packing the charts of a per-corner uv map into one texture atlas: `pack_charts()`.

#include <CGAL/Mesh_parameterization/packing/pack_charts.h>

#endif
