// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_FREE_BORDER_MINIMIZE_DISTORTION_H
#define CGAL_MESH_PARAMETERIZATION_FREE_BORDER_MINIMIZE_DISTORTION_H

/// \file minimize_distortion.h
/// The non-linear free-border methods (course §4.2): one flip-free optimizer,
/// `minimize_distortion()`, for every `Distortion_energy`.

#include <CGAL/Mesh_parameterization/concepts.h>
#include <CGAL/Mesh_parameterization/fixed_border/barycentric_map.h>
#include <CGAL/Mesh_parameterization/free_border/distortion_energies.h>
#include <CGAL/Mesh_parameterization/free_border/lscm.h>
#include <CGAL/Mesh_parameterization/free_border/internal/collapse_barrier.h>
#include <CGAL/Mesh_parameterization/free_border/internal/constraint_homotopy.h>
#include <CGAL/Mesh_parameterization/free_border/internal/constraint_terms.h>
#include <CGAL/Mesh_parameterization/free_border/internal/distortion_problem.h>
#include <CGAL/Mesh_parameterization/free_border/internal/flip_free_start.h>
#include <CGAL/Mesh_parameterization/free_border/internal/newton_minimizer.h>
#include <CGAL/Mesh_parameterization/free_border/internal/vertex_relaxation.h>
#include <CGAL/Mesh_parameterization/internal/mollified_lengths.h>
#include <CGAL/Mesh_parameterization/internal/named_parameters_helpers.h>
#include <CGAL/Mesh_parameterization/metrics/quality_verdict.h>
#include <CGAL/Mesh_parameterization/parameters.h>
#include <CGAL/Mesh_parameterization/result.h>
#include <CGAL/Mesh_parameterization/solvers/default_solver.h>
#include <CGAL/Mesh_parameterization/validity/check_input_mesh.h>
#include <CGAL/Mesh_parameterization/validity/uv_validity.h>

#include <cmath>
#include <type_traits>
#include <functional>
#include <ostream>
#include <string>
#include <vector>

namespace CGAL {
namespace Mesh_parameterization {

/// \ingroup PkgMeshParameterizationNonLinear
/// How `minimize_distortion()` minimizes.
enum class Distortion_optimizer {
  /// Newton's method on all the uv at once, with the per-face Hessians projected to positive
  /// semidefinite (Teran et al. 2005, Smith & Schaefer 2015); one sparse factorization per
  /// iteration, whose symbolic analysis is done once
  newton,
  /// the course's classical scheme (course Fig. 4.6): vertex by vertex, each one moved by a 2×2
  /// Newton step inside the kernel of its one-ring; an iteration is a sweep over all vertices
  vertex_relaxation
};

/// \ingroup PkgMeshParameterizationNonLinear
/// Why `minimize_distortion()` stopped.
enum class Distortion_stop {
  energy_decrease,    ///< the relative energy decrease of an iteration fell below `tolerance`
  gradient_norm,      ///< the gradient norm fell below `gradient_tolerance`
  maximum_iterations, ///< `maximum_iterations` were done (`Status::Not_converged`)
  no_descent,         ///< no step decreased the energy any more: a minimum to round-off
  stalled             ///< the energy hardly decreased, but because the steps were cut short by
                      ///< faces about to degenerate or by border contacts, even with a strong
                      ///< damping: not a minimum (`Status::Not_converged`)
};

/// \ingroup PkgMeshParameterizationNonLinear
/// A short name of a `Distortion_stop`, e.g. `"energy-decrease"`.
inline std::string_view to_string(Distortion_stop s)
{
  switch(s) {
    case Distortion_stop::energy_decrease: return "energy-decrease";
    case Distortion_stop::gradient_norm: return "gradient-norm";
    case Distortion_stop::maximum_iterations: return "maximum-iterations";
    case Distortion_stop::no_descent: return "no-descent";
    case Distortion_stop::stalled: return "stalled";
  }
  return "unknown";
}

/// \ingroup PkgMeshParameterizationNonLinear
/// Writes the name of a `Distortion_stop`.
inline std::ostream& operator<<(std::ostream& os, Distortion_stop s) { return os << to_string(s); }

/// \ingroup PkgMeshParameterizationNonLinear
/// The `Result` of `minimize_distortion()`, with the figures of the minimization. Energies are
/// means over the surface, \f$\sum_T |T| f_T / \sum_T |T|\f$. (What the optimizer minimizes,
/// and what `iteration_callback` reports, adds the border barrier of `prevent_border_overlaps`,
/// zero unless two parts of the uv border come closer than a quarter of a border edge, and the
/// terms of the soft constraints; `constraint_residuals()` gives the constraints' residuals.)
struct Distortion_result : Result
{
  using Result::Result;
  double initial_energy = 0;    ///< the energy of the start
  double energy = 0;            ///< the energy of the result
  double relative_decrease = 0; ///< the relative energy decrease of the last iteration
  double gradient_norm = 0;     ///< the norm of the gradient of the energy at the last iteration, surface of area 1
  std::size_t factorizations = 0; ///< Newton: numeric factorizations (the other steps reused the last one in a conjugate gradient; with `multiresolution`, those of the finest level)
  Distortion_stop stop = Distortion_stop::maximum_iterations; ///< why the minimization stopped
};

namespace internal {

template <typename Energy>
constexpr bool has_flip_barrier()
{
  if constexpr(requires { Energy::has_flip_barrier; }) return Energy::has_flip_barrier;
  else return false;
}

inline Distortion_stop to_public(Minimization_stop s)
{
  switch(s) {
    case Minimization_stop::energy_decrease: return Distortion_stop::energy_decrease;
    case Minimization_stop::gradient_norm: return Distortion_stop::gradient_norm;
    case Minimization_stop::iterations: return Distortion_stop::maximum_iterations;
    case Minimization_stop::stalled: return Distortion_stop::stalled;
    case Minimization_stop::no_descent: break;
  }
  return Distortion_stop::no_descent;
}

// The options of the optimizers, from the named parameters of minimize_distortion().
template <typename NamedParameters>
Minimization_options minimization_options(const NamedParameters& np, bool parallel)
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  Minimization_options options;
  options.maximum_iterations = std::size_t(choose_parameter(get_parameter(np, internal_np::maximum_iterations), 200));
  options.energy_tolerance = double(choose_parameter(get_parameter(np, internal_np::tolerance), 1e-6));
  options.gradient_tolerance = double(choose_parameter(get_parameter(np, internal_np::gradient_tolerance), 0.));
  options.border_barrier = choose_parameter(get_parameter(np, internal_np::prevent_border_overlaps), true);
  options.parallel = parallel;
  return options;
}

// What the optimizers work on: the vertices that have a face (the unknowns 2i, 2i + 1 are the
// uv of vertex_of[i]), their points, and the triangles by these indices.
template <typename TriangleMesh>
struct Optimizer_arrays
{
  std::vector<typename boost::graph_traits<TriangleMesh>::vertex_descriptor> vertex_of;
  std::vector<std::array<double, 3>> points;
  std::vector<std::array<int, 3>> triangles;
};

template <typename TriangleMesh, typename VertexPointMap>
Optimizer_arrays<TriangleMesh> optimizer_arrays(const TriangleMesh& tm, const VertexPointMap& vpm)
{
  Optimizer_arrays<TriangleMesh> a;
  auto index = vertex_map<int>(tm, -1);
  for(auto v : vertices(tm)) {
    if(halfedge(v, tm) == boost::graph_traits<TriangleMesh>::null_halfedge()) continue;
    put(index, v, int(a.vertex_of.size()));
    a.vertex_of.push_back(v);
    a.points.push_back(to_array(get(vpm, v)));
  }
  a.triangles.reserve(num_faces(tm));
  for(auto f : faces(tm)) {
    const auto h = halfedge(f, tm);
    a.triangles.push_back({get(index, source(h, tm)), get(index, source(next(h, tm), tm)), get(index, target(next(h, tm), tm))});
  }
  return a;
}

// what is wrong with the tolerances or the energy's parameters; empty if nothing
template <typename Energy>
std::string invalid_minimization_option(const Minimization_options& options, const Energy& energy)
{
  if(!(options.energy_tolerance >= 0) || !(options.gradient_tolerance >= 0) ||
     !std::isfinite(options.energy_tolerance) || !std::isfinite(options.gradient_tolerance))
    return "tolerance and gradient_tolerance must be finite and non-negative";
  if constexpr(requires { energy.has_valid_parameters(); })
    if(!energy.has_valid_parameters())
      return "the parameters of the " + std::string(energy.name()) + " energy are out of range";
  return {};
}

// the iterate x into the uv map
template <typename UvMap, typename VertexRange>
void write_iterate(UvMap uv, const VertexRange& vertex_of, const Eigen::VectorXd& x)
{
  using Uv_point = typename boost::property_traits<UvMap>::value_type;
  for(std::size_t i = 0; i < vertex_of.size(); ++i)
    put(uv, vertex_of[i], Uv_point(x[Eigen::Index(2 * i)], x[Eigen::Index(2 * i + 1)]));
}

// The figures of the minimization, and Status::Not_converged when it stopped short of its
// tolerance.
inline void record_minimization(Distortion_result& r, const Minimization_outcome& out, std::size_t warm_up_iterations,
                                const Minimization_options& options)
{
  r.iterations = out.iterations + warm_up_iterations;
  r.relative_decrease = out.relative_decrease;
  r.gradient_norm = out.gradient_norm;
  r.factorizations += out.factorizations;
  r.stop = to_public(out.stop);
  if(out.stop == Minimization_stop::stalled)
    r.fail(Status::Not_converged, "stalled after " + std::to_string(out.iterations) +
                                    " iterations: the steps are cut short by faces about to degenerate or by "
                                    "border contacts (a start far from the result, e.g. a very concave border "
                                    "on a circle; try another start)");
  else if(out.stop == Minimization_stop::iterations)
    r.fail(Status::Not_converged, "stopped after " + std::to_string(out.iterations) +
                                    " iterations, the last one decreasing the energy by a fraction " +
                                    std::to_string(out.relative_decrease) + " (tolerance " +
                                    std::to_string(options.energy_tolerance) + ")");
}

// minimize_distortion() once its energy is known
template <typename ConcurrencyTag, typename TriangleMesh, typename UvMap, typename Energy, typename NamedParameters>
Distortion_result minimize_energy(const TriangleMesh& tm, UvMap uv, const Energy& energy, const NamedParameters& np)
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  const auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                    get_const_property_map(CGAL::vertex_point, tm));
  const Distortion_optimizer optimizer =
    choose_parameter(get_parameter(np, internal_np::optimizer), Distortion_optimizer::newton);
  // the hierarchy's code is compiled only when the parameter is a Multiresolution (multiresolution.h)
  const auto hierarchy = choose_parameter(get_parameter(np, internal_np::multiresolution), false);
  constexpr bool has_hierarchy = !std::is_convertible_v<decltype(hierarchy), bool>;
  bool multiresolution = false;
  if constexpr(has_hierarchy) multiresolution = true;
  else multiresolution = hierarchy;
  const bool start_from_uv = choose_parameter(get_parameter(np, internal_np::start_from_uv), false);
  internal::Minimization_options options = internal::minimization_options(np, internal::runs_in_parallel<ConcurrencyTag>());
  const auto callback = choose_parameter(get_parameter(np, internal_np::iteration_callback), [](std::size_t, double) {});
  auto solver = choose_parameter(get_parameter(np, internal_np::solver), Default_symmetric_solver{});
  using Solver = std::remove_cv_t<decltype(solver)>;
  static_assert(Sparse_solver_traits<Solver>, "the `solver` named parameter must be a model of Sparse_solver_traits");

  Distortion_result r;
  r.method = "minimize distortion, " + std::string(energy.name()) +
             (optimizer == Distortion_optimizer::newton ? ", projected Newton" : ", vertex relaxation") +
             (multiresolution ? ", multiresolution" : "");
  internal::Phase_timer timer(r.outcome);
  auto fail = [&r](Status s, std::string m) -> Distortion_result {
    r.fail(s, std::move(m));
    return r;
  };
  if(const std::string bad = internal::invalid_minimization_option(options, energy); !bad.empty())
    return fail(Status::Invalid_option, bad);
  if constexpr(!has_hierarchy)
    if(multiresolution)
      return fail(Status::Invalid_option, "multiresolution(true): include <CGAL/Mesh_parameterization/free_border/"
                                          "multiresolution.h> and pass multiresolution(Multiresolution{})");
  if(start_from_uv && multiresolution)
    return fail(Status::Invalid_option, "multiresolution starts from the mean-value map of its coarsest level: "
                                        "it cannot be combined with start_from_uv");
  constexpr bool has_constraints = internal::has_parameter<NamedParameters, internal_np::constraints_t>();
  const Topology_requirement needs = start_from_uv ? Topology_requirement::Has_border : Topology_requirement::Disk;
  if(Outcome c = check_input_mesh(tm, needs, np); !c) return fail(c.status(), c.message());
  const double mollification = internal::mollification_factor(np);
  r.mollification_offset = internal::mollification_offset(tm, vpm, mollification);
  if(multiresolution && r.mollification_offset > 0)
    return fail(Status::Degenerate_face, "the mesh has zero-area or nearly degenerate faces, which only the "
                                         "single-level optimizers mollify: run without multiresolution");
  timer.lap("input checks");

  const internal::Optimizer_arrays<TriangleMesh> arrays = internal::optimizer_arrays(tm, vpm);
  const auto& vertex_of = arrays.vertex_of;
  const auto& points = arrays.points;
  const auto& triangles = arrays.triangles;
  // the constraints over the optimizer's unknowns
  std::vector<internal::Constraint_row<TriangleMesh>> constraint_rows;
  internal::Constraint_terms constraint_terms;
  internal::Constraint_penalty constraint_penalty; // the hard ones as penalties, for the homotopy
  if constexpr(has_constraints) {
    auto index = internal::vertex_map<int>(tm, -1);
    for(std::size_t i = 0; i < vertex_of.size(); ++i) put(index, vertex_of[i], int(i));
    if(Result c = internal::read_constraints(tm, index, np, constraint_rows); !c) return fail(c.status(), c.message());
    auto rank = internal::face_map<int>(tm, -1);
    int k = 0;
    for(auto f : faces(tm)) put(rank, f, k++);
    if(Result c = internal::make_constraint_terms(constraint_rows, vertex_of.size(), [&](auto f) { return get(rank, f); },
                                                  constraint_terms);
       !c)
      return fail(c.status(), c.message());
    if(constraint_terms.has_hard())
      if(Result c = internal::make_constraint_penalty(constraint_rows, vertex_of.size(), [&](auto f) { return get(rank, f); },
                                                      constraint_penalty);
         !c)
        return fail(c.status(), c.message());
    if(optimizer == Distortion_optimizer::vertex_relaxation && !constraint_terms.hard.entries.empty())
      return fail(Status::Invalid_option, "the vertex relaxation moves one vertex at a time, which cannot keep a hard "
                                          "point inside a face on its target: use the Newton optimizer, or make the "
                                          "constraint soft");
    options.constraints = &constraint_terms;
  }
  // an empty range of constraints is none
  const bool constrained = !constraint_rows.empty();
  if(constrained && multiresolution)
    return fail(Status::Invalid_option, "multiresolution does not take constraints (its coarse levels have other "
                                        "vertices): run without it");
  const bool has_hard = constraint_terms.has_hard();
  Result lscm_start; // with constraints: the lscm() map that starts the minimization
  // hard constraints whose lscm() map is not valid: the start reaches them from the mean-value
  // map by the homotopy of constraint_homotopy.h; the lscm() map is kept for a refusal
  bool homotopy = false;
  Eigen::VectorXd lscm_x;
  auto keep_lscm_map = [&] {
    lscm_x.resize(Eigen::Index(2 * vertex_of.size()));
    for(std::size_t i = 0; i < vertex_of.size(); ++i) {
      const auto q = get(uv, vertex_of[i]);
      lscm_x[Eigen::Index(2 * i)] = CGAL::to_double(q.x());
      lscm_x[Eigen::Index(2 * i + 1)] = CGAL::to_double(q.y());
    }
    homotopy = true;
  };
  // The start, and meanwhile (with threads) the problem and the Newton matrices' pattern and
  // analysis, which do not depend on it: the two take about as long on large meshes (results.md).
  Result start;
  internal::Distortion_problem P;
  bool has_problem = false;
  const bool prepares_newton = optimizer == Distortion_optimizer::newton && !multiresolution;
  internal::Newton_system<Solver> newton_system{{}, solver};
  auto compute_start = [&] {
    if(start_from_uv) return;
    if constexpr(has_constraints) if(constrained) {
      // at least the local check: a start that folds cannot be used
      const Validity_check level = internal::to_validity_check(choose_parameter(
        get_parameter(np, internal_np::check_validity), Validity_check::full)) == Validity_check::full
                                     ? Validity_check::full
                                     : Validity_check::local;
      lscm_start = lscm(tm, uv,
                        parameters::vertex_point_map(vpm)
                          .mollification_factor(mollification)
                          .check_validity(level)
                          .constraints(CGAL::parameters::get_parameter_reference(np, internal_np::constraints)));
      bool use_lscm = bool(lscm_start);
#ifdef CGAL_MESH_PARAMETERIZATION_CONSTRAINT_HOMOTOPY_ALWAYS // for the measurements of results.md only
      use_lscm = use_lscm && !has_hard;
#endif
      if(use_lscm) return;
      if(has_hard) {
        if(!lscm_start && lscm_start.status() != Status::Constraints_fold && lscm_start.status() != Status::Invalid_map)
          return;
        keep_lscm_map();
      }
    }
    start = internal::barycentric_start(tm, uv, vpm, mollification, false);
  };
  auto set_up_problem = [&] {
    has_problem = internal::make_distortion_problem(points, triangles, P, r.mollification_offset);
    if(has_problem && prepares_newton) newton_system.prepare(P, options.parallel);
  };
  if(options.parallel && !start_from_uv) {
#ifdef CGAL_MESH_PARAMETERIZATION_HAS_CHOLMOD
    // the start's BLAS calls on its own thread: OpenBLAS's threads would compete with the other
    // task for the cores, and the start's round-off would vary with their number
    internal::Scoped_solver_threads one_blas_thread(1);
#endif
    internal::run_concurrently(2, [&](std::size_t k) { k == 0 ? compute_start() : set_up_problem(); });
  } else {
    compute_start();
    set_up_problem();
  }
  if(has_hard && !start_from_uv && !lscm_start && !homotopy)
    return fail(lscm_start.status(), "the lscm() start under the constraints failed: " + lscm_start.message());
  if(!start) return fail(start.status(), "the mean-value start failed: " + start.message());
  if(!has_problem) return fail(Status::Degenerate_face, "a face has zero area");
  bool from_lscm = constrained && !start_from_uv && bool(lscm_start) && !homotopy;
  timer.lap(start_from_uv ? "set-up" : from_lscm ? "start (lscm() under the constraints) and set-up"
                                                 : "start (mean-value map) and set-up");
  // counterclockwise faces, every one of them, scaled to the area of the surface; a start in the
  // constraints' uv coordinates as it is
  Eigen::VectorXd x;
  double uv_area = 0;
  std::size_t not_positive = internal::read_start(P, uv, vertex_of, x, uv_area, !(from_lscm || (constrained && start_from_uv)));
  if(not_positive > 0 && from_lscm) {
    // the mean-value start, moved below onto the soft constraints' targets by a similarity, and
    // onto the hard ones by the homotopy
    if(has_hard) {
      keep_lscm_map();
      lscm_start.fail(Status::Constraints_fold, "it has " + std::to_string(not_positive) +
                                                  " faces flipped or degenerate in double precision");
    }
    from_lscm = false;
    if(Result mean_value = internal::barycentric_start(tm, uv, vpm, mollification, false); !mean_value)
      return fail(mean_value.status(), "the mean-value start failed: " + mean_value.message());
    not_positive = internal::read_start(P, uv, vertex_of, x, uv_area);
  }
  if(not_positive > 0 && !start_from_uv) { // round-off in the mean-value map: Tutte's
    if(Result tutte = internal::barycentric_start(tm, uv, vpm, mollification, true); !tutte)
      return fail(tutte.status(), "the Tutte start failed: " + tutte.message());
    not_positive = internal::read_start(P, uv, vertex_of, x, uv_area);
  }
  if(not_positive > 0)
    return fail(start_from_uv ? Status::Invalid_option : Status::Solver_failure,
                start_from_uv ? "the start is not locally injective: " + std::to_string(not_positive) +
                                  " faces are flipped or degenerate in uv (or too small for double precision)"
                              : internal::start_failure_message(not_positive));
  if(constrained && !start_from_uv && !from_lscm) {
    // a start of the surface's size, moved by the similarity that best fits the soft targets,
    // or for the homotopy every target
    if(homotopy) constraint_penalty.terms.fit_similarity(x);
    else constraint_terms.fit_similarity(x);
    if(internal::count_not_positive(P, x) > 0)
      return fail(Status::Solver_failure, internal::start_failure_message(internal::count_not_positive(P, x)));
  }
  if(has_hard && start_from_uv) {
    // the caller's start must meet the hard constraints; it is then moved onto them exactly
    double lo[2] = {x[0], x[1]}, hi[2] = {x[0], x[1]};
    for(Eigen::Index i = 0; i + 1 < x.size(); i += 2)
      for(int a = 0; a < 2; ++a) lo[a] = std::min(lo[a], x[i + a]), hi[a] = std::max(hi[a], x[i + a]);
    const double size = std::hypot(hi[0] - lo[0], hi[1] - lo[1]);
    double miss = constraint_terms.largest_hard_residual(x);
    constraint_terms.snap_pins(x);
    miss = std::max(miss, constraint_terms.largest_hard_residual(x));
    if(!(miss <= 1e-6 * size))
      return fail(Status::Invalid_option, "the start (start_from_uv) misses a hard constraint by " +
                                            std::to_string(miss) + ", more than 1e-6 times the layout size " +
                                            std::to_string(size));
    if(const std::size_t bad = internal::count_not_positive(P, x); bad > 0)
      return fail(Status::Invalid_option, "the start moved onto its pins is not locally injective: " +
                                            std::to_string(bad) + " faces are flipped or degenerate in uv");
  }
  // the callback sees the iterate in uv (the optimizers keep x current when they call it); the
  // coarse levels of the multiresolution have other vertex sets, so there it only gets energies
  options.callback = [&](std::size_t k, double e) {
    if(!multiresolution) internal::write_iterate(uv, vertex_of, x);
    callback(k, e);
  };

  // the minimization
  auto minimize = [&](const auto& e) {
    auto optimize_e = [&](const internal::Distortion_problem& Q, Eigen::VectorXd& y, const internal::Minimization_options& o) {
      if(optimizer == Distortion_optimizer::newton)
        return multiresolution ? internal::newton_minimize(e, Q, y, o, solver)
                               : internal::newton_minimize(e, Q, y, o, newton_system);
      return internal::relax_vertices(e, Q, y, o);
    };
    if constexpr(has_hierarchy) return hierarchy.minimize(e, points, triangles, x, options, optimize_e);
    else return optimize_e(P, x, options);
  };
  const double initial_energy = internal::mean_energy(energy, P, x);
  std::size_t warm_up_iterations = 0;
  if(homotopy) {
    // the start moved onto the hard constraints without a flip (constraint_homotopy.h); by the
    // energy itself, or the symmetric Dirichlet energy for one without a flip barrier
    auto run = [&](Eigen::VectorXd& y, const internal::Minimization_options& o) {
      auto by = [&](const auto& e) {
        return optimizer == Distortion_optimizer::newton ? internal::newton_minimize(e, P, y, o, newton_system)
                                                         : internal::relax_vertices(e, P, y, o);
      };
      if constexpr(internal::has_flip_barrier<Energy>()) return by(energy);
      else return by(Symmetric_dirichlet_energy{});
    };
    const internal::Constraint_homotopy_outcome h =
      internal::reach_hard_constraints(P, x, constraint_terms, constraint_penalty, options, run);
    warm_up_iterations = h.iterations;
    r.factorizations = h.factorizations;
    timer.lap("flip-free start onto the hard constraints");
    if(!h.reached) {
      // uv holds the lscm() map, which meets them and folds (its judge's verdict, unless only
      // round-off in double precision flipped its faces)
      internal::write_iterate(uv, vertex_of, lscm_x);
      if(lscm_start.validity && !lscm_start.validity->is_valid()) r.validity = lscm_start.validity;
      return fail(Status::Constraints_fold,
                  "the start, the lscm() map under the same constraints, is not valid, and " +
                    internal::far_constraints_message(h, constraint_penalty.item) +
                    " (the hard constraints may have no valid map with this connectivity); lscm(): " +
                    lscm_start.message());
    }
  }
  if constexpr(!internal::has_flip_barrier<Energy>()) {
    // without a barrier, Newton's steps from a strongly distorted start head through degenerate
    // faces, and the line search that keeps them from flipping makes them thinner at each step
    // (Green-Lagrange from the mean-value map of a developable strip: stalled at a mean energy of
    // 2923, where the minimum is 0); the symmetric Dirichlet minimizer, with the same isometric minimum and a
    // barrier, is a start from which they converge
    const internal::Minimization_outcome warm = minimize(Symmetric_dirichlet_energy{});
    warm_up_iterations += warm.iterations;
    r.factorizations += warm.factorizations;
    timer.lap("minimization (symmetric Dirichlet start)");
  }
  // an energy finite on degenerate faces would let some of them collapse (collapse_barrier.h)
  internal::Minimization_outcome out;
  if constexpr(internal::has_flip_barrier<Energy>()) out = minimize(energy);
  else out = minimize(internal::with_collapse_barrier(energy));
  timer.lap("minimization");
  r.initial_energy = initial_energy;
  r.energy = internal::mean_energy(energy, P, x);
  r.unknowns = 2 * P.vertices;
  // the name of the solver that ran (the copy the optimizer used), not of the unused original
  if(optimizer == Distortion_optimizer::newton) r.solver = out.solver.empty() ? std::string(solver.name()) : out.solver;
  internal::record_minimization(r, out, warm_up_iterations, options);
  if(!x.allFinite() || !std::isfinite(out.energy))
    return fail(Status::Solver_failure, "the minimization gave non-finite uv");

  internal::write_iterate(uv, vertex_of, x);
  internal::record_quality(r, tm, uv, np);
  internal::record_validity(r, tm, uv, np);
  if(r.validity) timer.lap("validity");
  internal::conclude_validity(r);
  if constexpr(has_constraints) internal::conclude_constraints(r, tm, uv, np, constraint_rows, vertex_of);
  return r;
}

} // namespace internal

/// \ingroup PkgMeshParameterizationNonLinear
/// Minimizes a distortion energy \f$\sum_T |T| f(\sigma_1, \sigma_2)\f$ over the uv of all the
/// vertices of `tm`, border included (course §4.2), without ever flipping a face: the energy, the
/// named parameter `energy`, is one of distortion_energies.h (`Symmetric_dirichlet_energy`, the
/// default, `Mips_energy`, `L2_stretch_energy`, ...) or a user's model of `Distortion_energy`.
///
/// It starts from a locally injective map, by default the mean-value map on a circle (which is
/// bijective, Floater 2003), scaled to the area of the surface; should round-off leave a face
/// flipped or degenerate in it, Tutte's uniform map onto the circle instead. Faces of zero or
/// nearly zero area are mollified (`mollification_factor`): the energy of each face is measured
/// against the triangle of its edge lengths lengthened by `Result::mollification_offset`, and so
/// are the weights of the start, which stay positive. An energy without a flip barrier
/// (`Green_lagrange_energy`, `Arap_energy`, see `Distortion_energy`) is minimized from the
/// minimizer of the symmetric Dirichlet energy, found first (its iterations are counted and
/// reported to the callback too), with a barrier added on each singular value below 0.1 in the
/// layout of the surface's area, \f$(0.1/\sigma - 1)^2\f$, zero above: such an energy is finite
/// on a degenerate face, and its flip-free minimum could otherwise squash a face into a segment;
/// the energies reported are the energy's alone. Every iterate stays locally
/// injective: each line search starts below the first step at which some face would degenerate
/// (a quadratic in the step per face), so no face flips, whatever the energy. With
/// `prevent_border_overlaps` (the default) the border cannot overlap itself either (a barrier
/// between border vertices and non-adjacent border edges, and a line search that stops before
/// any contact; Smith & Schaefer 2015): a bijective start then gives a bijective result.
///
/// Positional constraints (named parameter `constraints`, course §6.2; `Uv_constraint`): a soft
/// constraint adds \f$w\,|\sum_i b_i\,uv_i - \mathrm{target}|^2\f$ to the energy, a quadratic
/// whose positive semidefinite Hessian adds to the projected Newton matrix; \f$f\f$ has no unit
/// and the minimum of the energy is at the scale of the surface (uv lengths are 3D lengths), so
/// that `weight` has no unit, as in `lscm()`. A hard constraint on a vertex takes its unknowns
/// out of every step; hard points inside faces restrict each Newton step to the subspace where
/// they hold (Lagrange multipliers through the Schur complement of the step's factorization, a
/// new factorization at every step then). The line search is that of the unconstrained problem,
/// so no face flips. The targets are in the caller's uv coordinates: the start is the map of
/// `lscm()` under the same constraints (not scaled), which meets the hard ones. When that map is
/// not valid (`check_validity`, at least `Validity_check::local`, or a face not counterclockwise
/// in double precision), a set with a hard constraint starts from the mean-value map moved by
/// the similarity that best fits all the constraints' points to their targets, and reaches the
/// hard ones without a flip: the energy (for an energy without a flip barrier, the symmetric
/// Dirichlet energy) plus a penalty \f$w\,|\sum_i b_i\,uv_i - \mathrm{target}|^2\f$ on each hard
/// constraint is minimized in rounds, \f$w = 1, 10, \ldots, 10^9\f$ (each round at most
/// `maximum_iterations`, to the relative decrease `tolerance` or \f$10^{-4}\f$, the larger);
/// once every hard constraint is within a tenth of the mean edge length (the square root
/// of the surface's area per face) of its target, the pinned vertices are put on their targets
/// and the points in faces onto theirs, a move taken only if no face degenerates along it, and
/// the minimization goes on with the constraints hard (the rounds' iterations and
/// factorizations are counted in the result, and reported to the callback, with the penalty in
/// the energy: it rises from one round to the next). Where the rounds do not come that close
/// (they stop early once two rounds have not decreased the largest residual by 10%; the
/// connectivity may have no valid map that meets them), the result is
/// `Status::Constraints_fold`, the message naming the three hard constraints the rounds stay
/// farthest from, with their uv distances, and the constraints of the `lscm()` map nearest its
/// faces at fault; `uv` then holds that map, which meets them and folds. A set of soft
/// constraints only starts, when the `lscm()` map is not valid, from the mean-value map moved by
/// the similarity that best fits the constraints' points to their targets. With `start_from_uv`, the start is
/// taken as it is (neither mirrored nor scaled) and must meet the hard constraints within
/// \f$10^{-6}\f$ times the diagonal of its bounding box (else `Status::Invalid_option`); its
/// pinned vertices are then moved onto their targets and its points in faces are brought onto
/// theirs by the first step. A result that is not valid under constraints (the border overlaps,
/// without `prevent_border_overlaps`) gives `Status::Constraints_fold` too.
///
/// \tparam ConcurrencyTag `CGAL::Sequential_tag` (the default) or `CGAL::Parallel_tag` (which
///   `CGAL::Parallel_if_available_tag` is when CGAL is linked with TBB): with the second,
///   the projected Newton optimizer evaluates the energy, its derivatives and the steps that
///   degenerate a face over its faces in one contiguous chunk per TBB thread, concurrently
///   (at least 2048 faces per chunk), and its conjugate gradient multiplies by the Hessian by
///   columns and updates its vectors in chunks too; the default solver's supernodal
///   factorizations and solves are then shared among the threads in a process tuned by
///   `tune_suitesparse_for_this_process()` (`Cholmod_supernodal_llt::concurrent_subtrees`), and
///   the Newton matrix's pattern is analyzed
///   (the solver's `analyze()`) while the mean-value start is computed. The chunks, not the
///   scheduling, fix the order of the sums, so a run is repeatable on a given machine; a
///   different number of threads can change the last digits and, through them, the path of a
///   long minimization. With `CGAL::Sequential_tag` everything runs on the calling thread, the
///   default solver's factorizations included (`Default_solver::set_concurrent_subtrees()`). The
///   vertex relaxation is sequential.
/// \tparam TriangleMesh a model of `Triangle_face_graph`
/// \tparam UvMap a model of `Uv_map`
/// \param tm a connected triangle mesh with a border; a disk unless `start_from_uv` is given;
///   it is not modified
/// \param uv receives the uv of every vertex; with `start_from_uv`, it holds the start
/// \param np optional named parameters among those listed below
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{energy}
///     \cgalParamDescription{the energy to minimize, a model of `Distortion_energy`; a type that
///       is not one stops the compilation with a message that says so. The default is the usual
///       choice of the flip-free methods since Smith & Schaefer 2015: infinite on degenerate
///       faces, so that it needs neither the symmetric Dirichlet start nor the collapse barrier of
///       the energies without a flip barrier; minimal exactly for isometries, so that it keeps
///       areas as well as angles (MIPS keeps angles only, and lets the scale of the layout drift
///       from part to part); and symmetric in a stretch \f$\sigma\f$ and a shrink
///       \f$1/\sigma\f$, which Sander's stretch and Green-Lagrange are not}
///     \cgalParamDefault{`Symmetric_dirichlet_energy`} \cgalParamNEnd
///   \cgalParamNBegin{optimizer} \cgalParamDescription{a `Distortion_optimizer`}
///     \cgalParamDefault{`Distortion_optimizer::newton`} \cgalParamNEnd
///   \cgalParamNBegin{constraints}
///     \cgalParamDescription{a range of `Uv_constraint<TriangleMesh>`, soft or hard, as above;
///       with both optimizers, except hard points inside faces with
///       `Distortion_optimizer::vertex_relaxation`, which moves one vertex at a time and so cannot
///       keep them, and not with `multiresolution`, whose coarse levels have other vertices (both
///       `Status::Invalid_option`); constraints that are not valid for `tm` are refused as by
///       `lscm()`}
///     \cgalParamDefault{none: the start is the mean-value map scaled to the area of the surface}
///   \cgalParamNEnd
///   \cgalParamNBegin{multiresolution}
///     \cgalParamDescription{a `Multiresolution` (free_border/multiresolution.h, whose code only
///       the translation units including it compile): optimize a simplified mesh first (half-edge
///       collapses with CGAL's Surface_mesh_simplification) and put the vertices back level by
///       level, each level optimized in turn (course Fig. 4.7); needs a disk. `false` for none;
///       `true` gives `Status::Invalid_option`}
///     \cgalParamDefault{`false`} \cgalParamNEnd
///   \cgalParamNBegin{start_from_uv}
///     \cgalParamDescription{whether `uv` holds the start, which must be locally injective and meet the hard constraints
///       (not with `multiresolution`, which starts from the mean-value map of its coarsest level)}
///     \cgalParamDefault{`false`: the mean-value map on a circle, or under constraints the `lscm()` map
///       (or, when it is not valid, the mean-value map moved onto the constraints as above)} \cgalParamNEnd
///   \cgalParamNBegin{maximum_iterations} \cgalParamDefault{200} \cgalParamNEnd
///   \cgalParamNBegin{tolerance}
///     \cgalParamDescription{stop when an iteration decreases the energy by less than this
///       fraction} \cgalParamDefault{1e-6} \cgalParamNEnd
///   \cgalParamNBegin{gradient_tolerance}
///     \cgalParamDescription{stop when the gradient norm (surface of area 1) is below it}
///     \cgalParamDefault{0: off} \cgalParamNEnd
///   \cgalParamNBegin{prevent_border_overlaps} \cgalParamDefault{`true`} \cgalParamNEnd
///   \cgalParamNBegin{iteration_callback}
///     \cgalParamDescription{called as `callback(iteration, energy)` after each iteration, with
///       `uv` holding the iterate (with `multiresolution`, the levels' iterations are reported
///       and `uv` is only written at the end); the energy is that of `Distortion_result::energy`
///       plus the border barrier and, for an energy without a flip barrier, the collapse
///       barrier: what is minimized, so it never increases within one minimization (the penalty
///       rounds that bring a start onto hard constraints, above, are minimizations of their own,
///       each with a larger penalty)}
///     \cgalParamDefault{none} \cgalParamNEnd
///   \cgalParamNBegin{solver}
///     \cgalParamDescription{a symmetric model of `Sparse_solver_traits` for the Newton steps;
///       its `refactor()` is used when it has one}
///     \cgalParamDefault{`Default_solver`} \cgalParamNEnd
///   \cgalParamNBegin{check_validity} \cgalParamDefault{`Validity_check::full`} \cgalParamNEnd
///   \cgalParamNBegin{mollification_factor} \cgalParamDescription{see `check_input_mesh()`; a mesh
///     that needs mollification is refused with `multiresolution` (`Status::Degenerate_face`),
///     whose coarse levels do not mollify} \cgalParamDefault{1e-4} \cgalParamNEnd
///   \cgalParamNBegin{stretch_bound} \cgalParamDefault{100 (`Result::quality`)} \cgalParamNEnd
///   \cgalParamNBegin{vertex_point_map} \cgalParamDefault{`get(CGAL::vertex_point, tm)`} \cgalParamNEnd
///   \cgalParamNBegin{geom_traits}
///     \cgalParamDescription{the kernel whose predicates find the degenerate faces of the input
///       (`check_input_mesh()`) and judge the result (`check_uv_validity()`). The optimizer's own
///       decisions (that no face flips and that the border meets no other part of it) are taken
///       with the filtered predicates of `CGAL::Exact_predicates_inexact_constructions_kernel`
///       on its uv, which are doubles: they are exact whatever the kernel of the mesh, so that
///       another kernel could make them slower but not more exact. Lengths, angles and areas
///       are computed in double from the coordinates of the points (`CGAL::to_double()`)}
///     \cgalParamDefault{the kernel of the vertex points; for the judge,
///       `CGAL::Exact_predicates_inexact_constructions_kernel`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
/// \return a `Distortion_result`. Reaching `maximum_iterations` gives `Status::Not_converged`
///   with the last iterate written. On failure (the statuses of `check_input_mesh()`, those of
///   `barycentric_map()` for the default start, those of `lscm()` for the start under
///   constraints, `Status::Invalid_option` for a bad option or constraint, or a start that is not
///   locally injective or misses a hard constraint) `uv` is not written; `Status::Constraints_fold`
///   as above.
template <typename ConcurrencyTag = CGAL::Sequential_tag, Triangle_face_graph TriangleMesh, typename UvMap,
          typename NamedParameters = CGAL::parameters::Default_named_parameters>
  requires Uv_map<UvMap, TriangleMesh>
Distortion_result minimize_distortion(const TriangleMesh& tm, UvMap uv,
                                      const NamedParameters& np = CGAL::parameters::default_values())
{
  if constexpr(Distortion_energy<NamedParameters>) { // the positional energy of earlier versions
    static_assert(!Distortion_energy<NamedParameters>,
                  "minimize_distortion(tm, uv, np): the energy is the named parameter `energy`, "
                  "e.g. CGAL::Mesh_parameterization::parameters::energy(Mips_energy{})");
    return Distortion_result{};
  } else {
    const auto energy = CGAL::parameters::choose_parameter(CGAL::parameters::get_parameter(np, internal_np::energy),
                                                           Symmetric_dirichlet_energy{});
    using Energy = std::remove_cv_t<decltype(energy)>;
    static_assert(Distortion_energy<Energy>,
                  "the `energy` named parameter of minimize_distortion() must be a model of Distortion_energy "
                  "(concepts.h): value(s1, s2), gradient(s1, s2), hessian(s1, s2) and name()");
    if constexpr(Distortion_energy<Energy>) return internal::minimize_energy<ConcurrencyTag>(tm, uv, energy, np);
    else return Distortion_result{};
  }
}

} // namespace Mesh_parameterization
} // namespace CGAL

#endif // CGAL_MESH_PARAMETERIZATION_FREE_BORDER_MINIMIZE_DISTORTION_H
