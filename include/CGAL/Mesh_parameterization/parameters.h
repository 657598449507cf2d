// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_PARAMETERS_H
#define CGAL_MESH_PARAMETERIZATION_PARAMETERS_H

/// \file parameters.h
/// The named parameters of the package. They are CGAL's named parameters: the package's names
/// (listed once, in `internal/parameters_list.h`) are added to CGAL's own list, so that options
/// chain in any order with CGAL's, `CGAL::parameters::vertex_point_map(vpm).check_validity(true)`
/// as well as `CGAL::Mesh_parameterization::parameters::check_validity(true).face_index_map(fim)`,
/// and every function of the package reads CGAL's (`vertex_point_map`, `geom_traits`, ...).
/// `CGAL::Mesh_parameterization::parameters` is another name of `CGAL::parameters`.
///
/// How the names are added: a CGAL package writes its names into CGAL's list,
/// `CGAL/STL_Extension/internal/parameters_interface.h`. Outside CGAL, the package ships a file
/// of that name (in `include/CGAL/Mesh_parameterization/internal/cgal_parameters/`) which reads
/// CGAL's list and then the package's; the CMake target `CGAL::Mesh_parameterization` puts its
/// folder before CGAL's in the include path. A build that does not use the target must do the
/// same (`-I.../internal/cgal_parameters` before CGAL's headers), or this header stops with an
/// error that says so. It relies on `#include_next` (GCC and Clang).
///
/// The options, their meaning and their default (each function lists those it reads):
/// - `weights`: the weight policy of a barycentric map; default `Mean_value_weights`
/// - `border_shape`: the shape of the fixed border; default `Circle_border`
/// - `border_distribution`: how border vertices are spread along the shape; default
///   `Chord_length_distribution`
/// - `corners`: the vertices placed at the corners of a square border (a range of four vertex
///   descriptors); default: the four border vertices closest to the quarters of the border's arc
///   length
/// - `border_halfedge`: a halfedge of the border loop to map (a border halfedge: its face is
///   null, or its opposite's face is null); default: a halfedge of the longest border loop
/// - `solver`: the sparse solver traits; default `Default_solver` (CHOLMOD when found for
///   symmetric systems, else Eigen's `SimplicialLDLT`; Eigen's `SparseLU` for non-symmetric ones)
/// - `check_validity`: how much of the validity of the result to check with exact predicates
///   (`check_uv_validity()`): a `Validity_check`, or `true` (`Validity_check::full`) or `false`
///   (`Validity_check::none`); default `Validity_check::full` for the methods, which costs a few
///   percent of a solve (see the user manual)
/// - `face_distortion_map`: a writable face property map with value type `Face_distortion`,
///   filled by `distortion_metrics()`; default none
/// - `normalize_uv_area`: whether `distortion_metrics()` scales the layout so that its area
///   equals the surface area before measuring stretch, area and energies; default `true`
/// - `histogram_bins`: number of bins of the histograms of `distortion_metrics()`; default 10
/// - `uv_orientation`: the orientation (`CGAL::COUNTERCLOCKWISE` or `CGAL::CLOCKWISE`) that uv
///   faces must have to count as not flipped; default: the orientation of the majority of the
///   faces
/// - `maximum_overlaps`: the number of overlapping face pairs after which `check_uv_validity()`
///   stops looking for more; default 100000
/// - `pins`: the pinned vertices of a free-border method and their uv: a range of pairs (vertex
///   descriptor, 2D point), at least two of them at distinct positions; default: the two ends of
///   a diameter of the longest border loop, at (0, 0) and (d, 0), d their 3D distance
/// - `constraints`: the positional constraints of `lscm()`, `discrete_conformal_map()` and
///   `minimize_distortion()`, a range
///   of `Uv_constraint<TriangleMesh>` (constraints/uv_constraints.h): vertices and points inside
///   faces sent to uv targets, hard (met exactly: pins, and Lagrange multipliers for points in
///   faces) or soft (a weighted least-squares term in the energy); with two of them at distinct
///   places with distinct targets, no default pin is added. The other methods refuse it with
///   `Status::Invalid_option`; default none
/// - `conformal_weight`: the weight \f$\lambda \in [0, 1]\f$ of the conformal energy in the
///   intrinsic parameterizations of `discrete_conformal_map()` (1 - λ goes to the authalic one);
///   default 1
/// - `maximum_iterations`: the maximum number of iterations of an iterative method; default given
///   by the method
/// - `tolerance`: the convergence tolerance of an iterative method; default given by the method
/// - `iteration_callback`: a function object called after each iteration of an iterative method
///   as `callback(std::size_t iteration, double energy)`, the energy being the quantity the
///   method reports in its documentation (for a progress line, a plot, a log); default none
/// - `angle_weights`: the weight of each angle in the energy of the angle-space methods, a
///   function object `double(double beta)` of the optimal angle \f$\beta\f$ (radians); default
///   \f$1/\beta^2\f$ (Sheffer & de Sturler 2001: the relative error of every angle counts alike)
/// - `corner_angle_map`: a writable halfedge property map with value type `double` that receives,
///   for every halfedge `h` with a face, the planar angle an angle-space method solved at the
///   corner of `face(h)` at `target(h)`; default none
/// - `convex_border`: whether the angle-space methods constrain the angle sum at every vertex of
///   the longest border loop to at most π, so that this border comes out convex (Zayer, Rössl &
///   Seidel 2003); default `false`
/// - `keep_angles_positive`: whether the steps of the angle-space methods are shortened so that
///   every angle stays in (0, π); default `true`. With `false`, the full steps are taken and an
///   angle that leaves (0, π) gives `Status::Non_positive_angle`
/// - `start_from_uv`: whether `minimize_distortion()` starts from the uv already in its uv map
///   (which must be locally injective) instead of computing its default start, the mean-value map
///   on a circle; default `false`
/// - `gradient_tolerance`: `minimize_distortion()` stops when the norm of the gradient of its
///   mean energy, in units where the surface has area 1, falls below this value; default 0 (this
///   criterion is off)
/// - `prevent_border_overlaps`: whether `minimize_distortion()` keeps the uv border from
///   overlapping itself (a barrier between border vertices and border edges, and a line search
///   that stops before any contact, Smith & Schaefer 2015); default `true`
/// - `optimizer`: the optimizer of `minimize_distortion()`, a `Distortion_optimizer`; default
///   `Distortion_optimizer::newton`
/// - `multiresolution`: whether `minimize_distortion()` first optimizes a simplified mesh and
///   then puts the removed vertices back level by level (course Fig. 4.7); default `false`
/// - `energy`: the distortion energy that `minimize_distortion()` minimizes, a model of
///   `Distortion_energy` (distortion_energies.h); default `Symmetric_dirichlet_energy`
/// - `worst_stretch_output`: an output iterator of `double` that receives the largest L∞ stretch
///   of `distortion_driven_cut()` before its first step and after each kept one; default none
/// - `extremities_output`: an output iterator of vertex descriptors that receives the
///   extremities `seamster_cut()` joins to the cut, most curved first; default none
/// - `pole_face`: the face of `tm` in which `stereographic_spherical_map()` puts its pole (the
///   south pole of the sphere before the Möbius normalization); default a face of median area
/// - `vertex_visibility_map`: a readable vertex → `double` property map of values in [0, 1]
///   (`vertex_visibility()`, or any the caller paints) by which `seamster_cut()` weighs the
///   lengths of its paths, so that seams go where it is low; default none (plain lengths)
/// - `mollification_factor`: the margin, relative to the mean edge length, with which the edge
///   lengths seen by the methods satisfy every triangle inequality: all of them are lengthened by
///   the smallest offset that gives every face this margin (intrinsic mollification, Sharp &
///   Crane 2020, §4.5), so that faces of zero or nearly zero area have finite angles, cotangents
///   and frames (`Result::mollification_offset` gives the offset, 0 when no face needed it);
///   0 uses the lengths as they are, and then a zero-area face is refused
///   (`Status::Degenerate_face`); default 1e-4
/// - `stretch_bound`: the bound of the quality verdict that every method gives with its map
///   (`Result::quality`, `Quality_verdict`): the faces whose stretch exceeds it are counted;
///   default 100
/// - `repair_flips`: whether `lscm()`, `abf()` and `abf_plus_plus()` relax a map that is not
///   valid (not locally injective, or overlapping after the full check) into a bijective one: the
///   map is replaced by a flip-free minimization of the MIPS energy from a flip-free start, which
///   keeps none of the method's layout (`Result::repaired_faces`); needs a disk; default `false`
/// - the options of `IO::write_uv_svg()`: `face_value_map` (a readable face property map of
///   numbers, the colour of each face; default none), `marked_faces` (a range of faces drawn in
///   red; default none), `svg_size` (the longer side of the layout in pixels; default 1024),
///   `svg_title` (default none), `value_name` (default "value"), `ideal_value` (the light low end
///   of the colour scale; default 1), `high_value` (its dark high end; default the
///   `high_quantile`, 0.98 by default, of the values), `value_scale` (an `IO::Uv_svg_scale`;
///   default automatic), `marked_name` (what the marked faces are, in the legend),
///   `draw_interior_edges` (default `true`) and `interior_edges_face_limit` (default 200000)
/// - the options of `segment_into_charts()` and its strategies: `segmentation_strategy` (a
///   `Segmentation_strategy`; default `Segmentation_strategy::vsa`), `number_of_charts` (the
///   number of raw charts the strategy aims at, at least 1: `vsa_charts()` and `d_charts()`;
///   default none), `maximum_fitting_error` (`vsa_charts()`: the relative \f$L^{2,1}\f$ error, in
///   (0, 1), at which it stops adding charts, default 0.1 when `number_of_charts` is not given;
///   `d_charts()`: the bound on the fitting error (n·N - cos θ)² of a face to its chart's cone of
///   constant slope, default 0.2, Julius et al.'s F_max), `minimum_chart_size` (charts of fewer
///   faces are merged into a neighbour: by `segment_into_charts()` when the union stays a disk,
///   default 0, no merging; by `d_charts()` and `feature_charts()`, default a thousandth of the
///   faces), `compactness_weight` (`d_charts()`: the exponent β of the compactness term of the
///   growing cost; default 0.7) and `feature_angle` (`feature_charts()`: the angle between the
///   normals of two faces, in radians, from which their edge is sharp; default π/4)
/// - the options of `compute_atlas()`: `chart_method` (a `Chart_method`, how each chart is mapped;
///   default `Chart_method::abf_plus_plus`) and `maximum_chart_stretch` (the \f$L^2\f$ stretch
///   above which a chart is split, at least 1; default 1.1), `merge_charts` (a `bool`: whether
///   neighbouring charts are merged while the merged chart's map is bijective and under that
///   bound; default `true`) and `face_importance_map`; `compute_atlas()` reads the options
///   of `segment_into_charts()` (its default strategy is `Segmentation_strategy::d_charts`) and
///   of `pack_charts()` too
/// - the options of `spherical_map()`: `sphere_method` (a `Sphere_method`; default
///   `Sphere_method::stereographic`) and `mobius_normalization` (a `bool`: whether
///   `stereographic_spherical_map()` moves its map by the Möbius transformation that puts the
///   area-weighted centroid of the faces at the centre, `mobius_centering()`; default `true`)
/// - the options of `pack_charts()`: `packing_strategy` (a `Packing_strategy`; default
///   `Packing_strategy::raster`), `atlas_resolution` (the texels of a side of the atlas, a whole
///   number in [8, 16384]; default 1024), `gutter` (the least distance between two charts, in
///   texels; default 2), `allow_rotations` (whether charts may be turned; default `true`) and
///   `square_atlas` (`false`: the atlas is only as high as the charts need, the uv in
///   \f$[0,1] \times [0, h/w]\f$; default `true`)
/// - `face_index_map`: numbers the faces 0..F-1; default `get_initialized_face_index_map(tm, np)`
/// - `vertex_point_map`: the vertex → 3D point map; default `get(CGAL::vertex_point, tm)`
/// - `geom_traits`: a CGAL kernel whose predicates decide orientation and collinearity: on the
///   3D points (degenerate faces, `check_input_mesh()`) and on a 2D border (`map_border()`), by
///   default the kernel of the points of the vertex point map; on uv maps (the judges,
///   `check_uv_validity()`), by default `CGAL::Exact_predicates_inexact_constructions_kernel`,
///   exact on their double coordinates whatever the kernel of the mesh. The optimizers of the
///   free-border methods decide on their own double uv with that kernel's filtered predicates,
///   which are exact, and compute lengths, angles and areas in double from the points'
///   coordinates, whatever the kernel

#include <CGAL/Named_function_parameters.h>

#ifndef CGAL_MESH_PARAMETERIZATION_NAMED_PARAMETERS_IN_CGAL_LIST
#error "CGAL Mesh Parameterization: its named parameters are not in CGAL's list. Put the folder include/CGAL/Mesh_parameterization/internal/cgal_parameters before CGAL's headers in the include path (the CMake target CGAL::Mesh_parameterization does it)."
#endif

namespace CGAL {
namespace Mesh_parameterization {

/// \ingroup PkgMeshParameterizationNamedParameters
/// The named parameters of the package are CGAL's: `parameters::weights(W).border_shape(S)`,
/// `parameters::default_values()`.
namespace parameters = CGAL::parameters;

namespace internal_np = CGAL::internal_np;

} // namespace Mesh_parameterization
} // namespace CGAL

#endif // CGAL_MESH_PARAMETERIZATION_PARAMETERS_H
