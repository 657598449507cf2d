// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_ANGLE_SPACE_ABF_PLUS_PLUS_H
#define CGAL_MESH_PARAMETERIZATION_ANGLE_SPACE_ABF_PLUS_PLUS_H

/// \file abf_plus_plus.h
/// ABF++ (Sheffer, Lévy, Mogilnitsky & Bogomyakov 2005; course ch. 5).

#include <CGAL/Mesh_parameterization/angle_space/internal/abf_plus_plus_iteration.h>

namespace CGAL {
namespace Mesh_parameterization {

/// \ingroup PkgMeshParameterizationAngleSpace
/// Computes the ABF++ parameterization of `tm` (Sheffer, Lévy, Mogilnitsky & Bogomyakov 2005;
/// course ch. 5): the planar corner angles \f$\alpha\f$ closest to the 3D ones,
/// \f$\min \sum w\,(\alpha - \beta)^2\f$ with \f$w = 1/\beta^2\f$ and \f$\beta\f$ the 3D angles
/// scaled at each interior vertex to sum to \f$2\pi\f$, subject to the constraints of course
/// eqs. 5.1–5.3 (each face sums to π, each interior vertex to 2π, and the sine rule closes
/// around each interior vertex), then the uv of these angles by `angles_to_uv()`.
///
/// The constrained minimum is found by Gauss-Newton steps on the Lagrangian (the Hessian of the
/// energy in place of the Lagrangian's), then, near the solution, Newton steps (the Lagrangian's,
/// which is diagonal in the angles too). The angle block and the triangle constraints are
/// eliminated in closed form, so the matrix factored at each step is the symmetric one of the
/// vertex constraints: 2 rows per interior vertex, about the number of faces (the symbolic
/// factorization is done once). The reconstruction constraint is written with logarithms,
/// \f$\sum \log\sin\alpha_{k\oplus 1} = \sum \log\sin\alpha_{k\ominus 1}\f$: the same
/// constraint, better scaled at high valences. A step is Newton's only when the solver can count
/// the negative pivots of its factorization (`Default_solver`, `Eigen_simplicial_ldlt`; with
/// `Cholmod_supernodal_llt` only where the reduced matrix must be positive definite) and they
/// show a minimum; `Angle_space_result::newton_steps` tells how many were. `Default_solver`
/// factors the reduced matrix supernodally where its fill says so, except the Newton matrices
/// that must have negative eigenvalues, whose count only the simplicial \f$ LDL^T \f$ tells
/// (`Default_solver::set_inertia_needed()`). The iteration stops when the
/// norm of the gradient of the Lagrangian is below `tolerance` and the constraint residuals are
/// below a hundredth of it.
///
/// The map has no flipped face when the constraints are met and the angles are in (0, π)
/// (local injectivity); the border is free and may overlap itself unless `convex_border` is
/// set. Where the solved angles cannot be met exactly (a long iteration, a mesh whose cut leaves
/// much curvature to the border), faces may flip: with `repair_flips(true)`, such a map is
/// replaced by a relaxed one, as in `lscm()`, whose target is the triangle of the solved angles
/// of each face (`Result::repaired_faces`). The optimal angles of faces of zero or nearly zero
/// area are those of the mollified edge lengths (`mollification_factor`), in (0, π). The `Angle_space_result` gives the iterations, the final gradient norm and the
/// constraint residuals, and says whether the map is valid (`check_validity`).
///
/// \tparam ConcurrencyTag `CGAL::Sequential_tag` (the default) or `CGAL::Parallel_tag`: with the
///   second, the default solver may share its large factorizations among TBB's threads
///   (`Default_symmetric_solver::set_concurrent_subtrees()`); with the first, everything runs on the
///   calling thread
/// \tparam TriangleMesh a model of `Triangle_face_graph`
/// \tparam UvMap a model of `Uv_map`
/// \param tm a connected triangle mesh with at least one border loop (several loops are fine),
///   e.g. a `CGAL::Seam_mesh`; it is not modified
/// \param uv receives the uv of every vertex that has a face
/// \param np optional named parameters among those listed below
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{maximum_iterations} \cgalParamDefault{50 (per round of `convex_border`)} \cgalParamNEnd
///   \cgalParamNBegin{tolerance} \cgalParamDefault{1e-6, on the gradient norm (as the course)} \cgalParamNEnd
///   \cgalParamNBegin{iteration_callback} \cgalParamDescription{called after each step with the
///     gradient norm} \cgalParamNEnd
///   \cgalParamNBegin{angle_weights} \cgalParamDefault{\f$1/\beta^2\f$} \cgalParamNEnd
///   \cgalParamNBegin{convex_border}
///     \cgalParamDescription{constrain the vertices of the longest border loop that would be
///       reflex to an exterior angle of a quarter of the mean one, round after round, until none
///       is reflex (Zayer, Rössl & Seidel 2003: on a disk, a convex border and no flipped face
///       make the map bijective)}
///     \cgalParamDefault{`false`}
///   \cgalParamNEnd
///   \cgalParamNBegin{keep_angles_positive} \cgalParamDefault{`true`: steps are shortened so that
///     every angle stays in (0, π)} \cgalParamNEnd
///   \cgalParamNBegin{corner_angle_map} \cgalParamDescription{receives the solved angles}
///     \cgalParamNEnd
///   \cgalParamNBegin{pins} \cgalParamDefault{as `lscm()`} \cgalParamNEnd
///   \cgalParamNBegin{solver} \cgalParamDefault{`Default_symmetric_solver` (for the steps and
///     for the angles to uv)} \cgalParamNEnd
///   \cgalParamNBegin{check_validity} \cgalParamDefault{`Validity_check::full`} \cgalParamNEnd
///   \cgalParamNBegin{repair_flips} \cgalParamDescription{relax a map that is not valid into a
///     bijective one, as above} \cgalParamDefault{`false`} \cgalParamNEnd
///   \cgalParamNBegin{mollification_factor} \cgalParamDefault{1e-4 (see `check_input_mesh()`)} \cgalParamNEnd
///   \cgalParamNBegin{stretch_bound} \cgalParamDefault{100 (`Result::quality`)} \cgalParamNEnd
///   \cgalParamNBegin{vertex_point_map} \cgalParamDefault{`get(CGAL::vertex_point, tm)`} \cgalParamNEnd
/// \cgalNamedParamsEnd
/// \return an `Angle_space_result`. `Status::Not_converged` when `maximum_iterations` is reached
///   first (the uv of the last angles are written); on failure (the statuses of
///   `check_input_mesh()` with `Topology_requirement::Has_border`, `Status::Non_positive_angle`
///   with `keep_angles_positive(false)`, `Status::Invalid_option`, `Status::Solver_failure`)
///   `uv` is not written.
template <typename ConcurrencyTag = CGAL::Sequential_tag, Triangle_face_graph TriangleMesh, typename UvMap,
          typename NamedParameters = CGAL::parameters::Default_named_parameters>
  requires Uv_map<UvMap, TriangleMesh>
Angle_space_result abf_plus_plus(const TriangleMesh& tm, UvMap uv,
                                 const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  auto solver = choose_parameter(get_parameter(np, internal_np::solver), Default_symmetric_solver{});
  using Solver = std::remove_cv_t<decltype(solver)>;
  static_assert(Sparse_solver_traits<Solver>, "the `solver` named parameter must be a model of Sparse_solver_traits");
  if constexpr(requires { solver.set_concurrent_subtrees(true); })
    solver.set_concurrent_subtrees(internal::runs_in_parallel<ConcurrencyTag>());
  std::optional<internal::Abf_plus_plus_iteration<TriangleMesh, Solver>> iteration(std::in_place, solver);
  return internal::run_angle_method(tm, uv, np, "ABF++", iteration);
}

} // namespace Mesh_parameterization
} // namespace CGAL

#endif
