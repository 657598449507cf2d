// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The non-linear free-border methods of the unwrap tool (course 4.2): one distortion energy
// each, all minimized by minimize_distortion() from the mean-value map on a circle (under
// --constraints, from the LSCM map under the same constraints, or where it folds from the
// mean-value map pulled onto the hard ones without a flip), so they take a disk.

#include "unwrap.h"

#include <CGAL/Mesh_parameterization/free_border/minimize_distortion.h>
#include <CGAL/Mesh_parameterization/free_border/multiresolution.h>

namespace unwrap {
namespace {

// Runs minimize_distortion() with the options every energy reads, the library's defaults where
// the command line is silent, and its figures for the report.
template <typename Energy>
Method_result run_energy(const Energy& energy, const Mesh& mesh, Vertex_uv_map uv, const Method_options& o,
                         const Progress& p)
{
  p.phase("minimizing the " + energy.name() + " energy");
  const auto np = MP::parameters::energy(energy)
                    .maximum_iterations(std::size_t(o.iterations.value_or(200)))
                    .tolerance(o.tolerance.value_or(1e-6))
                    .optimizer(o.optimizer == "relaxation" ? MP::Distortion_optimizer::vertex_relaxation
                                                           : MP::Distortion_optimizer::newton)
                    .prevent_border_overlaps(o.border_barrier)
                    .iteration_callback([&](std::size_t k, double e) { p.iteration(energy.name() + " energy", k, e); })
                    .check_validity(MP::Validity_check::none)
                    .constraints(o.constraints); // an empty range: none
  auto minimize = [&](const auto& with) { return MP::minimize_distortion<CGAL::Parallel_if_available_tag>(mesh, uv, with); };
  const MP::Distortion_result r = o.multiresolution ? minimize(np.multiresolution(MP::Multiresolution{})) : minimize(np);
  Method_result out(r,
                       {{"initial_energy", r.initial_energy},
                        {"energy", r.energy},
                        {"relative_decrease", r.relative_decrease},
                        {"gradient_norm", r.gradient_norm},
                        {"factorizations", double(r.factorizations)}},
                       {{"stopped_by", std::string(MP::to_string(r.stop))}});
  add_constraint_figures(mesh, uv, o, out);
  return out;
}

const std::string newton_details =
  "It is minimized from the mean-value map on a circle by a projected Newton method that never flips a "
  "face and, unless --no-border-barrier, never lets the border overlap itself; --optimizer relaxation "
  "moves one vertex at a time instead (course Fig. 4.6), --multiresolution starts on a simplified mesh. "
  "--constraints FILE sends vertices and points inside faces to given uv, exactly or (soft) with a weighted "
  "term in the energy, from the LSCM map under the same constraints, or where that map folds from the "
  "mean-value map pulled onto the hard ones by a rising penalty without a flip (not with --multiresolution, "
  "nor hard points in faces with --optimizer relaxation); the report gives each one's residual.";

const std::vector<std::string> common = {"iterations", "tolerance", "optimizer", "multiresolution", "no-border-barrier",
                                         "constraints"};
std::vector<std::string> with(std::vector<std::string> extra)
{
  extra.insert(extra.begin(), common.begin(), common.end());
  return extra;
}

const Register_method mips{{
  .name = "mips",
  .summary = "MIPS, Hormann & Greiner 2000: sigma1/sigma2 + sigma2/sigma1 (course 4.2.2)",
  .details = "The conformal energy sigma1/sigma2 + sigma2/sigma1 of every face, area-weighted. " + newton_details,
  .needs = Needs::disk,
  .options = with({}),
  .order = 300,
  .run = [](const Mesh& m, Vertex_uv_map uv, const Method_options& o, const Progress& p) {
    return run_energy(MP::Mips_energy{}, m, uv, o, p);
  }}};

const Register_method l2_stretch{{
  .name = "stretch",
  .summary = "Sander et al. 2001 stretch, scale-normalized, --order (course 4.2.3)",
  .details = "Sander's stretch of order --order, normalized for scale: 2 (the default) is the L2 stretch, "
             "larger orders approach the Linf stretch. " + newton_details,
  .needs = Needs::disk,
  .options = with({"order"}),
  .order = 301,
  .run = [](const Mesh& m, Vertex_uv_map uv, const Method_options& o, const Progress& p) {
    return run_energy(MP::Stretch_energy{o.order.value_or(2.)}, m, uv, o, p);
  }}};

const Register_method sorkine{{
  .name = "sorkine",
  .summary = "Sorkine et al. 2002 symmetric energy max(sigma1, 1/sigma2) (course 4.2.4)",
  .details = "The symmetric stretch max(sigma1, 1/sigma2) of Sorkine et al., smoothed to order --order "
             "(default 4). " + newton_details,
  .needs = Needs::disk,
  .options = with({"order"}),
  .order = 302,
  .run = [](const Mesh& m, Vertex_uv_map uv, const Method_options& o, const Progress& p) {
    return run_energy(MP::Sorkine_symmetric_energy{o.order.value_or(4.)}, m, uv, o, p);
  }}};

const Register_method combined{{
  .name = "combined",
  .summary = "Degener et al. 2003 combined energy E_angle * E_area^theta (course 4.2.5)",
  .details = "The angle energy (MIPS) times the area energy to the power --theta (default 1), which trades "
             "area for angles: 0 is MIPS. " + newton_details,
  .needs = Needs::disk,
  .options = with({"theta"}),
  .order = 303,
  .run = [](const Mesh& m, Vertex_uv_map uv, const Method_options& o, const Progress& p) {
    return run_energy(MP::Combined_energy{o.theta.value_or(1.)}, m, uv, o, p);
  }}};

const Register_method green_lagrange{{
  .name = "green-lagrange",
  .summary = "Green-Lagrange energy |J^T J - Id|^2, Maillot et al. 1993 (course 4.2.1)",
  .details = "The squared Frobenius norm of the Green-Lagrange strain J^T J - Id of every face. " + newton_details,
  .needs = Needs::disk,
  .options = with({}),
  .order = 304,
  .run = [](const Mesh& m, Vertex_uv_map uv, const Method_options& o, const Progress& p) {
    return run_energy(MP::Green_lagrange_energy{}, m, uv, o, p);
  }}};

const Register_method symmetric_dirichlet{{
  .name = "symmetric-dirichlet",
  .summary = "symmetric Dirichlet energy, Smith & Schaefer 2015",
  .details = "sigma1^2 + sigma1^-2 + sigma2^2 + sigma2^-2 of every face: infinite for a degenerate face, "
             "so that a flip is never a way down. " + newton_details,
  .needs = Needs::disk,
  .options = with({}),
  .order = 305,
  .run = [](const Mesh& m, Vertex_uv_map uv, const Method_options& o, const Progress& p) {
    return run_energy(MP::Symmetric_dirichlet_energy{}, m, uv, o, p);
  }}};

const Register_method arap{{
  .name = "arap",
  .summary = "as-rigid-as-possible energy, Liu et al. 2008",
  .details = "(sigma1 - 1)^2 + (sigma2 - 1)^2 of every face: the squared distance of its Jacobian to the "
             "nearest rotation. " +
             newton_details,
  .needs = Needs::disk,
  .options = with({}),
  .order = 306,
  .run = [](const Mesh& m, Vertex_uv_map uv, const Method_options& o, const Progress& p) {
    return run_energy(MP::Arap_energy{}, m, uv, o, p);
  }}};

} // namespace
} // namespace unwrap
