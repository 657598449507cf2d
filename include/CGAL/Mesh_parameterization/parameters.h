// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_PARAMETERS_H
#define CGAL_MESH_PARAMETERIZATION_PARAMETERS_H

/// \file parameters.h
/// Named parameters of the package, in the style of CGAL's: options are chained,
/// `parameters::weights(W).border_shape(S).solver(T)`, and each has a documented default.
/// They extend `CGAL::Named_function_parameters`, so CGAL's own `CGAL::parameters::...` (for
/// instance `vertex_point_map`) can be passed as well.

#include <CGAL/Named_function_parameters.h>

namespace CGAL {
namespace Mesh_parameterization {
namespace internal_np {

enum weights_t { weights };
enum border_shape_t { border_shape };
enum border_distribution_t { border_distribution };
enum corners_t { corners };
enum border_halfedge_t { border_halfedge };
enum solver_t { solver };
enum check_validity_t { check_validity };
enum face_distortion_map_t { face_distortion_map };
enum normalize_uv_area_t { normalize_uv_area };
enum histogram_bins_t { histogram_bins };
enum uv_orientation_t { uv_orientation };
enum maximum_overlaps_t { maximum_overlaps };
enum pins_t { pins };
enum conformal_weight_t { conformal_weight };
enum maximum_iterations_t { maximum_iterations };
enum tolerance_t { tolerance };
enum iteration_callback_t { iteration_callback };
enum angle_weights_t { angle_weights };
enum corner_angle_map_t { corner_angle_map };
enum convex_border_t { convex_border };
enum keep_angles_positive_t { keep_angles_positive };
enum start_from_uv_t { start_from_uv };
enum gradient_tolerance_t { gradient_tolerance };
enum prevent_border_overlaps_t { prevent_border_overlaps };
enum optimizer_t { optimizer };
enum multiresolution_t { multiresolution };

} // namespace internal_np

/// \ingroup PkgMeshParameterizationNamedParameters
/// A chain of named parameters. It is a `CGAL::Named_function_parameters`, with the setters of
/// this package's options added; users do not name this type, they call the free functions of
/// `CGAL::Mesh_parameterization::parameters`.
template <typename T, typename Tag, typename Base = CGAL::internal_np::No_property>
struct Named_parameters : CGAL::Named_function_parameters<T, Tag, Base>
{
  using CGAL_base = CGAL::Named_function_parameters<T, Tag, Base>;
  using self = Named_parameters<T, Tag, Base>;
  using CGAL_base::CGAL_base;

#define CGAL_MP_ADD_NAMED_PARAMETER(TAG, NAME)                                           \
  template <typename K>                                                                 \
  Named_parameters<K, TAG, self> NAME(const K& k) const                                 \
  {                                                                                     \
    return Named_parameters<K, TAG, self>(k, *this);                                    \
  }
  CGAL_MP_ADD_NAMED_PARAMETER(internal_np::weights_t, weights)
  CGAL_MP_ADD_NAMED_PARAMETER(internal_np::border_shape_t, border_shape)
  CGAL_MP_ADD_NAMED_PARAMETER(internal_np::border_distribution_t, border_distribution)
  CGAL_MP_ADD_NAMED_PARAMETER(internal_np::corners_t, corners)
  CGAL_MP_ADD_NAMED_PARAMETER(internal_np::border_halfedge_t, border_halfedge)
  CGAL_MP_ADD_NAMED_PARAMETER(internal_np::solver_t, solver)
  CGAL_MP_ADD_NAMED_PARAMETER(internal_np::check_validity_t, check_validity)
  CGAL_MP_ADD_NAMED_PARAMETER(internal_np::face_distortion_map_t, face_distortion_map)
  CGAL_MP_ADD_NAMED_PARAMETER(internal_np::normalize_uv_area_t, normalize_uv_area)
  CGAL_MP_ADD_NAMED_PARAMETER(internal_np::histogram_bins_t, histogram_bins)
  CGAL_MP_ADD_NAMED_PARAMETER(internal_np::uv_orientation_t, uv_orientation)
  CGAL_MP_ADD_NAMED_PARAMETER(internal_np::maximum_overlaps_t, maximum_overlaps)
  CGAL_MP_ADD_NAMED_PARAMETER(internal_np::pins_t, pins)
  CGAL_MP_ADD_NAMED_PARAMETER(internal_np::conformal_weight_t, conformal_weight)
  CGAL_MP_ADD_NAMED_PARAMETER(internal_np::maximum_iterations_t, maximum_iterations)
  CGAL_MP_ADD_NAMED_PARAMETER(internal_np::tolerance_t, tolerance)
  CGAL_MP_ADD_NAMED_PARAMETER(internal_np::iteration_callback_t, iteration_callback)
  CGAL_MP_ADD_NAMED_PARAMETER(internal_np::angle_weights_t, angle_weights)
  CGAL_MP_ADD_NAMED_PARAMETER(internal_np::corner_angle_map_t, corner_angle_map)
  CGAL_MP_ADD_NAMED_PARAMETER(internal_np::convex_border_t, convex_border)
  CGAL_MP_ADD_NAMED_PARAMETER(internal_np::keep_angles_positive_t, keep_angles_positive)
  CGAL_MP_ADD_NAMED_PARAMETER(internal_np::start_from_uv_t, start_from_uv)
  CGAL_MP_ADD_NAMED_PARAMETER(internal_np::gradient_tolerance_t, gradient_tolerance)
  CGAL_MP_ADD_NAMED_PARAMETER(internal_np::prevent_border_overlaps_t, prevent_border_overlaps)
  CGAL_MP_ADD_NAMED_PARAMETER(internal_np::optimizer_t, optimizer)
  CGAL_MP_ADD_NAMED_PARAMETER(internal_np::multiresolution_t, multiresolution)
  CGAL_MP_ADD_NAMED_PARAMETER(CGAL::internal_np::vertex_point_t, vertex_point_map)
  CGAL_MP_ADD_NAMED_PARAMETER(CGAL::internal_np::geom_traits_t, geom_traits)
#undef CGAL_MP_ADD_NAMED_PARAMETER
};

/// Free functions that start a chain of named parameters.
namespace parameters {

/// no option: every default applies
inline CGAL::parameters::Default_named_parameters default_values()
{
  return CGAL::parameters::default_values();
}

#define CGAL_MP_ADD_FREE_NAMED_PARAMETER(TAG, NAME)                                      \
  template <typename K>                                                                 \
  Named_parameters<K, TAG> NAME(const K& k)                                             \
  {                                                                                     \
    return Named_parameters<K, TAG>(k);                                                 \
  }
/// the weight policy of a barycentric map; default `Mean_value_weights`
CGAL_MP_ADD_FREE_NAMED_PARAMETER(internal_np::weights_t, weights)
/// the shape of the fixed border; default `Circle_border`
CGAL_MP_ADD_FREE_NAMED_PARAMETER(internal_np::border_shape_t, border_shape)
/// how border vertices are spread along the shape; default `Chord_length_distribution`
CGAL_MP_ADD_FREE_NAMED_PARAMETER(internal_np::border_distribution_t, border_distribution)
/// the vertices placed at the corners of a square border (a range of four vertex descriptors);
/// default: the four border vertices closest to the quarters of the border's arc length
CGAL_MP_ADD_FREE_NAMED_PARAMETER(internal_np::corners_t, corners)
/// a halfedge of the border loop to map (a border halfedge: its face is null, or its opposite's
/// face is null); default: a halfedge of the longest border loop
CGAL_MP_ADD_FREE_NAMED_PARAMETER(internal_np::border_halfedge_t, border_halfedge)
/// the sparse solver traits; default `Default_solver` (CHOLMOD when found for symmetric systems,
/// else Eigen's `SimplicialLDLT`; Eigen's `SparseLU` for non-symmetric ones)
CGAL_MP_ADD_FREE_NAMED_PARAMETER(internal_np::solver_t, solver)
/// how much of the validity of the result to check with exact predicates
/// (`check_uv_validity()`): a `Validity_check`, or `true` (`Validity_check::full`) or `false`
/// (`Validity_check::none`); default `Validity_check::full` for the methods, which costs a few
/// percent of a solve (see the user manual)
CGAL_MP_ADD_FREE_NAMED_PARAMETER(internal_np::check_validity_t, check_validity)
/// a writable face property map with value type `Face_distortion`, filled by
/// `distortion_metrics()`; default none
CGAL_MP_ADD_FREE_NAMED_PARAMETER(internal_np::face_distortion_map_t, face_distortion_map)
/// whether `distortion_metrics()` scales the layout so that its area equals the surface area
/// before measuring stretch, area and energies; default `true`
CGAL_MP_ADD_FREE_NAMED_PARAMETER(internal_np::normalize_uv_area_t, normalize_uv_area)
/// number of bins of the histograms of `distortion_metrics()`; default 10
CGAL_MP_ADD_FREE_NAMED_PARAMETER(internal_np::histogram_bins_t, histogram_bins)
/// the orientation (`CGAL::COUNTERCLOCKWISE` or `CGAL::CLOCKWISE`) that uv faces must have to
/// count as not flipped; default: the orientation of the majority of the faces
CGAL_MP_ADD_FREE_NAMED_PARAMETER(internal_np::uv_orientation_t, uv_orientation)
/// the number of overlapping face pairs after which `check_uv_validity()` stops looking for
/// more; default 100000
CGAL_MP_ADD_FREE_NAMED_PARAMETER(internal_np::maximum_overlaps_t, maximum_overlaps)
/// the pinned vertices of a free-border method and their uv: a range of pairs
/// (vertex descriptor, 2D point), at least two of them at distinct positions; default: the two
/// ends of a diameter of the longest border loop, at (0, 0) and (d, 0), d their 3D distance
CGAL_MP_ADD_FREE_NAMED_PARAMETER(internal_np::pins_t, pins)
/// the weight \f$\lambda \in [0, 1]\f$ of the conformal energy in the intrinsic
/// parameterizations of `discrete_conformal_map()` (1 - λ goes to the authalic one); default 1
CGAL_MP_ADD_FREE_NAMED_PARAMETER(internal_np::conformal_weight_t, conformal_weight)
/// the maximum number of iterations of an iterative method; default given by the method
CGAL_MP_ADD_FREE_NAMED_PARAMETER(internal_np::maximum_iterations_t, maximum_iterations)
/// the convergence tolerance of an iterative method; default given by the method
CGAL_MP_ADD_FREE_NAMED_PARAMETER(internal_np::tolerance_t, tolerance)
/// a function object called after each iteration of an iterative method as
/// `callback(std::size_t iteration, double energy)`, the energy being the quantity the method
/// reports in its documentation (for a progress line, a plot, a log); default none
CGAL_MP_ADD_FREE_NAMED_PARAMETER(internal_np::iteration_callback_t, iteration_callback)
/// the weight of each angle in the energy of the angle-space methods, a function object
/// `double(double beta)` of the optimal angle \f$\beta\f$ (radians); default
/// \f$1/\beta^2\f$ (Sheffer & de Sturler 2001: the relative error of every angle counts alike)
CGAL_MP_ADD_FREE_NAMED_PARAMETER(internal_np::angle_weights_t, angle_weights)
/// a writable halfedge property map with value type `double` that receives, for every halfedge
/// `h` with a face, the planar angle an angle-space method solved at the corner of `face(h)` at
/// `target(h)`; default none
CGAL_MP_ADD_FREE_NAMED_PARAMETER(internal_np::corner_angle_map_t, corner_angle_map)
/// whether the angle-space methods constrain the angle sum at every vertex of the longest border
/// loop to at most π, so that this border comes out convex (Zayer, Rössl & Seidel 2003);
/// default `false`
CGAL_MP_ADD_FREE_NAMED_PARAMETER(internal_np::convex_border_t, convex_border)
/// whether the steps of the angle-space methods are shortened so that every angle stays in
/// (0, π); default `true`. With `false`, the full steps are taken and an angle that leaves
/// (0, π) gives `Status::Non_positive_angle`
CGAL_MP_ADD_FREE_NAMED_PARAMETER(internal_np::keep_angles_positive_t, keep_angles_positive)
/// whether `minimize_distortion()` starts from the uv already in its uv map (which must be
/// locally injective) instead of computing its default start, the mean-value map on a circle;
/// default `false`
CGAL_MP_ADD_FREE_NAMED_PARAMETER(internal_np::start_from_uv_t, start_from_uv)
/// `minimize_distortion()` stops when the norm of the gradient of its mean energy, in units where
/// the surface has area 1, falls below this value; default 0 (this criterion is off)
CGAL_MP_ADD_FREE_NAMED_PARAMETER(internal_np::gradient_tolerance_t, gradient_tolerance)
/// whether `minimize_distortion()` keeps the uv border from overlapping itself (a barrier
/// between border vertices and border edges, and a line search that stops before any contact,
/// Smith & Schaefer 2015); default `true`
CGAL_MP_ADD_FREE_NAMED_PARAMETER(internal_np::prevent_border_overlaps_t, prevent_border_overlaps)
/// the optimizer of `minimize_distortion()`, a `Distortion_optimizer`; default
/// `Distortion_optimizer::newton`
CGAL_MP_ADD_FREE_NAMED_PARAMETER(internal_np::optimizer_t, optimizer)
/// whether `minimize_distortion()` first optimizes a simplified mesh and then puts the removed
/// vertices back level by level (course Fig. 4.7); default `false`
CGAL_MP_ADD_FREE_NAMED_PARAMETER(internal_np::multiresolution_t, multiresolution)
/// the vertex → 3D point map; default `get(CGAL::vertex_point, tm)`
CGAL_MP_ADD_FREE_NAMED_PARAMETER(CGAL::internal_np::vertex_point_t, vertex_point_map)
/// a CGAL kernel whose predicates decide orientation and collinearity; default the kernel of the
/// points of the vertex point map
CGAL_MP_ADD_FREE_NAMED_PARAMETER(CGAL::internal_np::geom_traits_t, geom_traits)
#undef CGAL_MP_ADD_FREE_NAMED_PARAMETER

} // namespace parameters
} // namespace Mesh_parameterization
} // namespace CGAL

#endif // CGAL_MESH_PARAMETERIZATION_PARAMETERS_H
