// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The angle-space methods of the unwrap tool (course ch. 5): ABF++, ABF and circle patterns.
// They take any connected mesh with a border, several border loops included.

#include "unwrap.h"

#include <CGAL/Mesh_parameterization/angle_space.h>

namespace unwrap {

// the figures of an angle-space run for the report (also those of --method abf++ --cones)
Method_result with_angle_space_figures(const MP::Angle_space_result& r)
{
  return Method_result(r, {{"gradient_norm", r.gradient_norm},
                           {"triangle_residual", r.triangle_residual},
                           {"planarity_residual", r.planarity_residual},
                           {"reconstruction_residual", r.reconstruction_residual},
                           {"smallest_angle", r.smallest_angle},
                           {"largest_angle", r.largest_angle},
                           {"convex_border_constraints", double(r.convex_border_constraints)},
                           {"newton_steps", double(r.newton_steps)}});
}

namespace {

// Runs an angle-space method (abf_plus_plus or abf) with the options both read, the library's
// defaults where the command line is silent, and their figures for the report.
template <typename Method>
Method_result run_angle_space(Method method, const std::string& name, const Mesh& mesh, Vertex_uv_map uv,
                              const Method_options& o, const Progress& p)
{
  p.phase(name + " iterations");
  const MP::Angle_space_result r =
    method(mesh, uv,
           MP::parameters::pins(o.pins)
             .maximum_iterations(std::size_t(o.iterations.value_or(50)))
             .tolerance(o.tolerance.value_or(1e-6))
             .convex_border(o.convex_border)
             .iteration_callback([&](std::size_t k, double gradient) { p.iteration(name + " gradient norm", k, gradient); })
             .check_validity(MP::Validity_check::none));
  return with_angle_space_figures(r);
}

const Register_method abf_plus_plus{{
  .name = "abf++",
  .summary = "ABF++, Sheffer et al. 2005: the angles closest to the 3D ones (course ch. 5)",
  .details = "Gauss-Newton, then Newton near the solution, on the angles, with the angle block and the "
             "triangle constraints eliminated; then the uv of those angles by their LSCM. --convex-border "
             "keeps the longest border loop convex (Zayer et al. 2003). --cones auto|N|FILE (closed genus-0 "
             "meshes and disks, no --cut) puts the cone angles in the angle sums of the uncut mesh and lays "
             "the angles out on the mesh cut through the cones, one uv per corner.",
  .needs = Needs::border,
  .options = {"pin", "iterations", "tolerance", "convex-border"},
  .order = 200,
  .run = [](const Mesh& mesh, Vertex_uv_map uv, const Method_options& o, const Progress& p) {
    return run_angle_space([](const auto&... a) { return MP::abf_plus_plus<CGAL::Parallel_if_available_tag>(a...); }, "ABF++", mesh, uv, o, p);
  }}};

const Register_method abf{{
  .name = "abf",
  .summary = "angle based flattening, Sheffer & de Sturler 2001 (course ch. 5)",
  .details = "Newton on the whole Lagrangian of the angle problem: slow, for meshes of a few thousand faces "
             "(abf++ solves the same problem faster); then the uv of the angles by their LSCM.",
  .needs = Needs::border,
  .options = {"pin", "iterations", "tolerance", "convex-border"},
  .order = 201,
  .run = [](const Mesh& mesh, Vertex_uv_map uv, const Method_options& o, const Progress& p) {
    return run_angle_space([](const auto&... a) { return MP::abf(a...); }, "ABF", mesh, uv, o, p);
  }}};

const Register_method circle_patterns{{
  .name = "circle-patterns",
  .summary = "circle patterns, Kharevych et al. 2006: one circle per face (course ch. 5)",
  .details = "Feasible angles near the 3D ones with the local Delaunay inequalities (an active-set QP), the "
             "intersection angles of the circumcircles from them, the radii by Newton on a convex energy, then "
             "the uv of the pattern's angles by their LSCM. Free border; the input triangulation is used as it "
             "is (no intrinsic Delaunay flips).",
  .needs = Needs::border,
  .options = {"pin", "iterations", "tolerance"},
  .order = 202,
  .run = [](const Mesh& mesh, Vertex_uv_map uv, const Method_options& o, const Progress& p) {
    p.phase("circle patterns");
    const MP::Circle_patterns_result r =
      MP::circle_patterns(mesh, uv,
                          MP::parameters::pins(o.pins)
                            .maximum_iterations(std::size_t(o.iterations.value_or(50)))
                            .tolerance(o.tolerance.value_or(1e-10))
                            .check_validity(MP::Validity_check::none));
    Method_result m = with_angle_space_figures(r);
    m.figures.emplace_back("angle_rounds", double(r.angle_rounds));
    m.figures.emplace_back("delaunay_constraints", double(r.delaunay_constraints));
    m.figures.emplace_back("positivity_constraints", double(r.positivity_constraints));
    m.figures.emplace_back("optimal_angles", r.optimal_angles ? 1. : 0.);
    m.figures.emplace_back("smallest_intersection_angle", r.smallest_intersection_angle);
    m.figures.emplace_back("intersection_angle_residual", r.intersection_angle_residual);
    return m;
  }}};

} // namespace
} // namespace unwrap
