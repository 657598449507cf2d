// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_FREE_BORDER_PLACE_CONES_H
#define CGAL_MESH_PARAMETERIZATION_FREE_BORDER_PLACE_CONES_H

/// \file place_cones.h
/// `place_cones()`: cone singularities placed greedily where the conformal scale factor is
/// largest (Ben-Chen, Gotsman & Bunin 2008), with the cone angles that the curvature
/// concentrated there gives, for `boundary_first_flattening_with_cones()`.

#include <CGAL/Mesh_parameterization/concepts.h>
#include <CGAL/Mesh_parameterization/cutting/cone_cut.h>
#include <CGAL/Mesh_parameterization/free_border/internal/cone_scale_factors.h>
#include <CGAL/Mesh_parameterization/internal/mollified_lengths.h>
#include <CGAL/Mesh_parameterization/internal/named_parameters_helpers.h>
#include <CGAL/Mesh_parameterization/parameters.h>
#include <CGAL/Mesh_parameterization/result.h>
#include <CGAL/Mesh_parameterization/solvers/default_symmetric_solver.h>

#include <cmath>
#include <cstddef>
#include <iomanip>
#include <numbers>
#include <sstream>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Mesh_parameterization {

/// \ingroup PkgMeshParameterizationFreeBorder
/// What `place_cones()` did: its outcome and the figures of the cones it placed.
struct Cone_placement_result : Outcome_accessors<Cone_placement_result>
{
  Outcome outcome;            ///< the status, the message and the time of each phase
  std::string solver;         ///< name of the sparse solver that was used
  std::size_t cones = 0;      ///< number of cones written
  std::size_t solves = 0;     ///< number of scale-factor solves (one factorization each)
  /// the largest \f$|u|\f$ of the log scale factor that flattens the mesh with the cones placed
  /// (\f$u = 0\f$ at the cones and, on a disk, on the border): the map of
  /// `boundary_first_flattening_with_cones()` scales areas by about \f$e^{2u}\f$
  double largest_scale_factor = 0;
  /// the sum of the cone curvatures \f$\sum (2\pi - \Theta_i)\f$: \f$4\pi\f$ on a closed mesh
  double total_curvature = 0;
};

/// \ingroup PkgMeshParameterizationFreeBorder
/// Places `number_of_cones` cone singularities on `tm`, greedily, as Ben-Chen, Gotsman & Bunin
/// 2008 ("Conformal flattening by curvature prescription and metric scaling") and the
/// implementation of boundary first flattening (Sawhney & Crane 2017) do. With \f$A\f$ the
/// cotangent Laplacian and \f$K\f$ the angle defects of the (mollified) mesh, and a set \f$S\f$
/// of fixed vertices, the log scale factor \f$u\f$ that flattens every other vertex solves
/// \f[ (Au)_v = -K_v \;(v \notin S), \qquad u_v = 0 \;(v \in S), \f]
/// the linearized discrete Yamabe equation; \f$e^{u}\f$ is how much the flat metric scales the
/// lengths near \f$v\f$, so that the vertex of largest \f$|u|\f$ is where a cone relieves the
/// most area distortion:
/// 1. \f$S\f$ starts with the border vertices on a disk, and with the vertex of largest angle
///    defect on a closed mesh (a first cone);
/// 2. the interior vertex not in \f$S\f$ of largest \f$|u|\f$ becomes a cone and joins \f$S\f$,
///    until there are `number_of_cones` cones; one solve per cone, each a factorization of
///    \f$A\f$ with the rows and columns of \f$S\f$ replaced by the identity's (its symbolic
///    analysis reused when the solver can, `refactor()`);
/// 3. the curvature of each cone \f$s\f$ is what the flat metric concentrates there,
///    \f$\tilde K_s = K_s + (Au)_s\f$ with the last \f$u\f$, and its cone angle is
///    \f$\Theta_s = 2\pi - \tilde K_s\f$. On a closed mesh the \f$\tilde K_s\f$ sum to the total
///    curvature \f$4\pi = 2\pi\chi\f$ (Gauss-Bonnet) up to the solver's rounding, which is
///    spread evenly over the cones so that the sum is \f$4\pi\f$; on a disk the border takes the rest.
///
/// Written to `out` in the order they were placed, as `std::pair(vertex, cone angle)`, the
/// cones are those `boundary_first_flattening_with_cones()` takes. A cone angle is not
/// guaranteed to be positive (a very curved mesh with few cones): that function refuses it.
///
/// \tparam OutputIterator an output iterator of `std::pair<vertex_descriptor, double>`
/// \param tm a closed mesh of genus 0 or a topological disk; it is not modified
/// \param number_of_cones how many cones: at least 3 on a closed mesh, fewer than its vertices;
///   at most the number of interior vertices on a disk
/// \param out receives the cones and their angles (radians)
/// \param np optional named parameters among those listed below
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{solver} \cgalParamDefault{`Default_symmetric_solver`} \cgalParamNEnd
///   \cgalParamNBegin{mollification_factor} \cgalParamDescription{the cotangents and angles are
///     those of the edge lengths mollified with it (see `check_input_mesh()`)}
///     \cgalParamDefault{1e-4} \cgalParamNEnd
///   \cgalParamNBegin{vertex_point_map} \cgalParamDefault{`get(CGAL::vertex_point, tm)`} \cgalParamNEnd
///   \cgalParamNBegin{geom_traits} \cgalParamDefault{the kernel of the vertex points} \cgalParamNEnd
/// \cgalNamedParamsEnd
/// \return a `Cone_placement_result`: the statuses of `check_input_mesh()` with
///   `Topology_requirement::Any`, `Status::Not_a_sphere` (a closed mesh of higher genus),
///   `Status::Several_borders`, `Status::Not_a_disk`, `Status::Invalid_option` (a number of
///   cones out of range), `Status::Degenerate_face`, `Status::Solver_failure`; nothing is
///   written to `out` on failure.
template <Triangle_face_graph TriangleMesh, typename OutputIterator,
          typename NamedParameters = CGAL::parameters::Default_named_parameters>
Cone_placement_result place_cones(const TriangleMesh& tm, std::size_t number_of_cones, OutputIterator out,
                                  const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  using vertex_descriptor = typename boost::graph_traits<TriangleMesh>::vertex_descriptor;
  const auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                    get_const_property_map(CGAL::vertex_point, tm));
  auto solver = choose_parameter(get_parameter(np, internal_np::solver), Default_symmetric_solver{});
  using Solver = std::remove_cv_t<decltype(solver)>;
  static_assert(Sparse_solver_traits<Solver>, "the `solver` named parameter must be a model of Sparse_solver_traits");
  if constexpr(requires { solver.set_symmetric(true); }) solver.set_symmetric(true);
  constexpr double pi = std::numbers::pi;

  Cone_placement_result r;
  internal::Phase_timer timer(r.outcome);
  auto fail = [&](Status s, std::string m) {
    r.outcome.fail(s, std::move(m));
    return r;
  };
  bool closed = false;
  if(Outcome c = internal::cone_topology(tm, np, closed); !c) return fail(c.status(), c.message());
  internal::Cone_mesh_data<TriangleMesh> d;
  const double offset = internal::mollification_offset(tm, vpm, internal::mollification_factor(np));
  if(!internal::cone_mesh_data(tm, vpm, offset, d)) return fail(Status::Degenerate_face, "a face has zero area");
  const std::size_t n = d.vertices.size();
  std::size_t interior = 0;
  for(char b : d.on_border) interior += !b;
  if(closed && (number_of_cones < 3 || number_of_cones >= n))
    return fail(Status::Invalid_option, "a closed mesh of " + std::to_string(n) + " vertices takes 3 to " +
                                          std::to_string(n - 1) + " cones (Gauss-Bonnet: their curvatures sum to 4 pi, "
                                          "each below 2 pi), not " + std::to_string(number_of_cones));
  if(!closed && number_of_cones > interior)
    return fail(Status::Invalid_option, "a disk with " + std::to_string(interior) + " interior vertices takes at most " +
                                          std::to_string(interior) + " cones, not " + std::to_string(number_of_cones));
  timer.lap("input checks");

  std::vector<char> fixed(d.on_border);
  std::vector<std::size_t> cones;
  if(closed) {
    std::size_t seed = 0;
    for(std::size_t i = 1; i < n; ++i)
      if(d.defect[i] > d.defect[seed]) seed = i;
    fixed[seed] = 1;
    cones.push_back(seed);
  }
  Dense_matrix rhs(Eigen::Index(n), 1), u;
  for(std::size_t i = 0; i < n; ++i) rhs(Eigen::Index(i), 0) = -d.defect[i];
  internal::Dirichlet_scale_factors<Solver> scale(d.laplacian, solver);
  r.solver = std::string(solver.name());
  auto solve = [&] {
    ++r.solves;
    return scale.solve(fixed, rhs, u);
  };
  if(!cones.empty() || number_of_cones > 0) {
    for(;;) {
      if(!solve()) return fail(Status::Solver_failure, "a scale-factor solve failed (" + r.solver + ")");
      if(cones.size() == number_of_cones) break;
      std::size_t best = n;
      for(std::size_t i = 0; i < n; ++i)
        if(!fixed[i] && (best == n || std::abs(u(Eigen::Index(i), 0)) > std::abs(u(Eigen::Index(best), 0)))) best = i;
      fixed[best] = 1;
      cones.push_back(best);
    }
    r.largest_scale_factor = u.cwiseAbs().maxCoeff();
  }
  timer.lap("scale factors");

  std::vector<double> curvature(cones.size());
  double total = 0;
  for(std::size_t k = 0; k < cones.size(); ++k) {
    curvature[k] = d.defect[cones[k]] + scale.apply(u, Eigen::Index(cones[k]));
    total += curvature[k];
  }
  if(closed)
    for(double& c : curvature) c += (4 * pi - total) / double(cones.size());
  r.total_curvature = 0;
  for(std::size_t k = 0; k < cones.size(); ++k) {
    *out++ = std::pair<vertex_descriptor, double>(d.vertices[cones[k]], 2 * pi - curvature[k]);
    r.total_curvature += curvature[k];
  }
  r.cones = cones.size();
  std::ostringstream m;
  m << r.cones << " cones placed, largest |u| " << std::setprecision(3) << r.largest_scale_factor;
  r.outcome.fail(Status::Success, m.str());
  return r;
}

} // namespace Mesh_parameterization
} // namespace CGAL

#endif // CGAL_MESH_PARAMETERIZATION_FREE_BORDER_PLACE_CONES_H
