// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_SPHERE_H
#define CGAL_MESH_PARAMETERIZATION_SPHERE_H

/// \file sphere.h
/// Maps of closed genus-0 meshes onto the unit sphere (course §8.1): `spherical_map()` and its
/// methods, the Möbius normalization, the spherical judge and the spherical distortion.

#include <CGAL/Mesh_parameterization/sphere/gauss_seidel_sphere_map.h>
#include <CGAL/Mesh_parameterization/sphere/mobius_centering.h>
#include <CGAL/Mesh_parameterization/sphere/praun_hoppe_map.h>
#include <CGAL/Mesh_parameterization/sphere/spherical_barycentric_map.h>
#include <CGAL/Mesh_parameterization/sphere/spherical_distortion.h>
#include <CGAL/Mesh_parameterization/sphere/spherical_map.h>
#include <CGAL/Mesh_parameterization/sphere/spherical_result.h>
#include <CGAL/Mesh_parameterization/sphere/spherical_validity.h>
#include <CGAL/Mesh_parameterization/sphere/stereographic_map.h>
#include <CGAL/Mesh_parameterization/sphere/two_hemispheres_map.h>

#endif
