// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The linear free-border methods of the unwrap tool (course 4.3): LSCM, the discrete conformal
// map with its intrinsic family, and the spectral conformal map, which take any connected mesh
// with a border, several border loops included; boundary first flattening, on a disk; and the
// ISOMAP map of a disk (spectral, course 8.3), which the same disks take.

#include "unwrap.h"

#include <CGAL/Mesh_parameterization/free_border.h>
#include <CGAL/Mesh_parameterization/spectral/isomap_map.h>

namespace unwrap {
namespace {

const Register_method lscm{{
  .name = "lscm",
  .summary = "least squares conformal map, Levy et al. 2002; two pins (course 4.3)",
  .details = "The conformal energy of the piecewise-linear map minimized with two vertices pinned (by default "
             "the ends of a diameter of the longest border loop); one sparse Cholesky factorization of the "
             "complex Hermitian system. The free border may overlap itself: the judge says so. --constraints FILE "
             "sends vertices and points inside faces to given uv, exactly or (soft) in the least-squares "
             "sense; the report gives each one's residual.",
  .needs = Needs::border,
  .options = {"pin", "constraints"},
  .order = 100,
  .run = [](const Mesh& mesh, Vertex_uv_map uv, const Method_options& o, const Progress& p) {
    p.phase("solving the LSCM system");
    // an empty range of pins means the default ones (the ends of a border diameter), and an
    // empty range of constraints none
    Method_result r = MP::lscm(
      mesh, uv, MP::parameters::pins(o.pins).constraints(o.constraints).check_validity(MP::Validity_check::none));
    add_constraint_figures(mesh, uv, o, r);
    return r;
  }}};

const Register_method dcp{{
  .name = "dcp",
  .summary = "discrete conformal map with a free border, Desbrun et al. 2002 (course 4.3)",
  .details = "The discrete conformal energy with a free border and two pins; --lambda below 1 (but above 0: a "
             "free border needs a conformal part) mixes in the discrete authalic energy. With lambda 1 the "
             "map is the LSCM one.",
  .needs = Needs::border,
  .options = {"pin", "lambda", "constraints"},
  .order = 101,
  .run = [](const Mesh& mesh, Vertex_uv_map uv, const Method_options& o, const Progress& p) {
    p.phase("solving the discrete conformal system");
    Method_result r = MP::discrete_conformal_map(
      mesh, uv,
      MP::parameters::pins(o.pins).constraints(o.constraints).conformal_weight(o.lambda).check_validity(
        MP::Validity_check::none));
    add_constraint_figures(mesh, uv, o, r);
    return r;
  }}};

const Register_method spectral{{
  .name = "spectral-conformal",
  .summary = "spectral conformal map, Mullen et al. 2008: no pins, a generalized eigenvector",
  .details = "The conformal energy minimized under a unit-norm constraint instead of pins: the Fiedler "
             "vector of a generalized eigenproblem, found by inverse iteration (--iterations, --tolerance).",
  .needs = Needs::border,
  .options = {"iterations", "tolerance"},
  .order = 102,
  .run = [](const Mesh& mesh, Vertex_uv_map uv, const Method_options& o, const Progress& p) {
    p.phase("inverse iteration for the spectral conformal map");
    // the library's defaults, written here because the tool passes both parameters always
    return MP::spectral_conformal_map(
      mesh, uv,
      MP::parameters::maximum_iterations(o.iterations.value_or(200))
        .tolerance(o.tolerance.value_or(1e-10))
        .iteration_callback([&p](std::size_t k, double rayleigh) { p.iteration("inverse iteration", k, rayleigh); })
        .check_validity(MP::Validity_check::none));
  }}};

const Register_method bff{{
  .name = "bff",
  .summary = "boundary first flattening, Sawhney & Crane 2017: border free, circle, polygon",
  .details = "A conformal map whose border is chosen: without --border, free with the least area distortion (the "
             "border edges keep their lengths); --border circle, a disk; --border square or polygon (--polygon, "
             "--corners), the polygon's angles at the corner vertices and straight sides, whose lengths the "
             "conformal map gives. One Cholesky factorization of the interior cotangent Laplacian, and one of "
             "the grounded full one for a circle or a polygon; the interior is the harmonic extension of the "
             "border curve.",
  .needs = Needs::disk,
  .options = {"border", "polygon", "corners"},
  .order = 103,
  .run = [](const Mesh& mesh, Vertex_uv_map uv, const Method_options& o, const Progress& p) -> Method_result {
    p.phase("boundary first flattening");
    const auto no_check = MP::parameters::check_validity(MP::Validity_check::none);
    if(!o.border_given) return MP::boundary_first_flattening(mesh, uv, no_check);
    // --border projected is refused by the method, with its message
    return MP::boundary_first_flattening(mesh, uv, no_check.border_shape(border_shape_of(o)).corners(o.corners));
  }}};

const Register_method isomap{{
  .name = "isomap",
  .summary = "ISOMAP, Zigelman et al. 2002: scaling of geodesic distances (course 8.3)",
  .details = "Classical multidimensional scaling of the shortest-path distances along the edges, in its landmark "
             "form: 64 landmarks by farthest-point sampling, a Dijkstra search from each, every vertex placed by "
             "its distances to them. Nearly an isometry on a developable disk; on a curved one no map is, and "
             "this one may fold where the surface is far from developable (the judge says so).",
  .needs = Needs::disk,
  .options = {},
  .order = 104,
  .run = [](const Mesh& mesh, Vertex_uv_map uv, const Method_options&, const Progress& p) -> Method_result {
    p.phase("landmark multidimensional scaling");
    return MP::isomap_map(mesh, uv, MP::parameters::check_validity(MP::Validity_check::none));
  }}};

} // namespace
} // namespace unwrap
