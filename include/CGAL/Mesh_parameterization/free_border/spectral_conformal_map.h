// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_FREE_BORDER_SPECTRAL_CONFORMAL_MAP_H
#define CGAL_MESH_PARAMETERIZATION_FREE_BORDER_SPECTRAL_CONFORMAL_MAP_H

/// \file spectral_conformal_map.h
/// Spectral conformal parameterization (Mullen, Tong, Alliez & Desbrun 2008): no pins.

#include <CGAL/Mesh_parameterization/free_border/internal/conformal_system.h>

#include <cmath>

namespace CGAL {
namespace Mesh_parameterization {

/// \ingroup PkgMeshParameterizationFreeBorder
/// Computes the spectral conformal parameterization of `tm` (Mullen et al. 2008): instead of
/// pins, the uv minimize the conformal energy \f$E_C\f$ of `discrete_conformal_map()` under the
/// constraints that the border be centred and of unit mass, \f$x^T B x = 1\f$, with \f$B\f$ the
/// lumped mass of the border (half the length of the border edges at each border vertex, for u
/// and v). The solution is the smallest non-trivial generalized eigenvector of
/// \f$E_C x = \mu B x\f$, found by inverse iteration with one factorization of
/// \f$E_C + \varepsilon B\f$ (symmetric positive definite; \f$\varepsilon\f$ is \f$10^{-8}\f$ of
/// the ratio of the traces): each iteration is one solve, and the translations (the kernel of
/// \f$E_C\f$) are projected out. The smallest non-trivial eigenvalue is double (rotating the uv
/// by 90 degrees keeps the energy), so the result is defined up to a rotation, and it is
/// invariant under rigid motions of the input. The uv are then scaled so that their area equals
/// the surface area.
///
/// \param tm a connected triangle mesh with at least one border loop; it is not modified
/// \param uv receives the uv of every vertex that has a face
/// \param np optional named parameters among those listed below
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{maximum_iterations} \cgalParamDefault{200} \cgalParamNEnd
///   \cgalParamNBegin{tolerance}
///     \cgalParamDescription{stop when the Rayleigh quotient changes by less than this, relatively}
///     \cgalParamDefault{1e-10}
///   \cgalParamNEnd
///   \cgalParamNBegin{iteration_callback}
///     \cgalParamDescription{called as `callback(iteration, rayleigh_quotient)` after each
///       inverse iteration}
///     \cgalParamDefault{none}
///   \cgalParamNEnd
///   \cgalParamNBegin{solver} \cgalParamDefault{`Default_solver` (symmetric)} \cgalParamNEnd
///   \cgalParamNBegin{check_validity} \cgalParamDefault{`Validity_check::full`} \cgalParamNEnd
///   \cgalParamNBegin{mollification_factor} \cgalParamDescription{the cotangents are those of the
///     edge lengths mollified with it (see `check_input_mesh()`), finite on zero-area faces}
///     \cgalParamDefault{1e-4} \cgalParamNEnd
///   \cgalParamNBegin{stretch_bound} \cgalParamDefault{100 (`Result::quality`)} \cgalParamNEnd
///   \cgalParamNBegin{vertex_point_map} \cgalParamDefault{`get(CGAL::vertex_point, tm)`} \cgalParamNEnd
/// \cgalNamedParamsEnd
/// \return a `Result` with the number of `iterations`; the statuses of `check_input_mesh()` with
///   `Topology_requirement::Has_border`, `Status::Invalid_option` for a bad tolerance or iteration
///   count, `Status::Solver_failure` (also when the iteration does not converge).
template <Triangle_face_graph TriangleMesh, typename UvMap,
          typename NamedParameters = CGAL::parameters::Default_named_parameters>
  requires Uv_map<UvMap, TriangleMesh>
Result spectral_conformal_map(const TriangleMesh& tm, UvMap uv,
                              const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  using GTr = boost::graph_traits<TriangleMesh>;
  using Uv_point = typename boost::property_traits<UvMap>::value_type;
  const auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                    get_const_property_map(CGAL::vertex_point, tm));
  auto solver = choose_parameter(get_parameter(np, internal_np::solver), Default_symmetric_solver{});
  using Solver = std::remove_cv_t<decltype(solver)>;
  static_assert(Sparse_solver_traits<Solver>, "the `solver` named parameter must be a model of Sparse_solver_traits");
  const int max_iterations = int(choose_parameter(get_parameter(np, internal_np::maximum_iterations), 200));
  const double tolerance = double(choose_parameter(get_parameter(np, internal_np::tolerance), 1e-10));

  Result r;
  r.method = "spectral conformal map";
  if(std::string m; internal::refuses_constraints<NamedParameters>(r.method, m)) return r.fail(Status::Invalid_option, m);
  internal::Phase_timer timer(r.outcome);
  if(!(max_iterations > 0) || !(tolerance > 0))
    return r.fail(Status::Invalid_option, "maximum_iterations and tolerance must be positive");
  if(Outcome c = check_input_mesh(tm, Topology_requirement::Has_border, np); !c)
    return r.fail(c.status(), c.message());
  r.mollification_offset = internal::mollification_offset(tm, vpm, internal::mollification_factor(np));
  const double length_offset = r.mollification_offset;
  if constexpr(requires { solver.set_symmetric(true); }) solver.set_symmetric(true);
  timer.lap("input checks");

  internal::Block_system<TriangleMesh> S;
  auto index = internal::vertex_map<int>(tm, -1);
  auto offsets = internal::halfedge_map<internal::Edge_offsets>(tm, internal::Edge_offsets{});
  internal::build_block_pattern(tm, index, offsets, S);
  if(!internal::add_dirichlet_energy(tm, vpm, index, offsets, 1., S, length_offset))
    return r.fail(Status::Degenerate_face, "a face has zero area");
  internal::add_border_area_term(tm, offsets, 1., S);
  const Eigen::Index N = S.size();
  const Sparse_matrix& E = S.matrix;
  // lumped border mass
  Eigen::VectorXd mass = Eigen::VectorXd::Zero(N);
  for(auto h : halfedges(tm)) {
    if(face(h, tm) != GTr::null_face()) continue;
    const auto p = internal::to_array(get(vpm, source(h, tm))), q = internal::to_array(get(vpm, target(h, tm)));
    const double len =
      std::sqrt((p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) + (p[2] - q[2]) * (p[2] - q[2])) + length_offset;
    for(int s : {get(index, source(h, tm)), get(index, target(h, tm))})
      for(int a = 0; a < 2; ++a) mass(2 * s + a) += 0.5 * len;
  }
  double trace_e = 0;
  for(Eigen::Index i = 0; i < N; ++i) trace_e += E.coeff(i, i);
  const double epsilon = 1e-8 * trace_e / mass.sum();
  Sparse_matrix A = E;
  for(Eigen::Index i = 0; i < N; ++i) A.coeffRef(i, i) += epsilon * mass(i);
  r.unknowns = std::size_t(N);
  r.nonzeros = std::size_t(A.nonZeros());
  timer.lap("assembly");
  const bool factored = solver.factor(A);
  r.solver = std::string(solver.name());
  if(!factored) return r.fail(Status::Solver_failure, "the factorization failed (" + r.solver + ")");
  timer.lap("factorization");

  // B-orthogonal projection away from the translations, and B-normalization
  auto normalize = [&](Eigen::VectorXd& x) {
    for(int a = 0; a < 2; ++a) {
      double num = 0, den = 0;
      for(Eigen::Index i = a; i < N; i += 2) {
        num += mass(i) * x(i);
        den += mass(i);
      }
      for(Eigen::Index i = a; i < N; i += 2) x(i) -= num / den;
    }
    const double norm = std::sqrt(x.dot(mass.cwiseProduct(x)));
    if(norm > 0) x /= norm;
    return norm > 0;
  };
  // a start that does not depend on the embedding: a fixed pseudo-random sequence
  Eigen::VectorXd x(N);
  for(Eigen::Index i = 0; i < N; ++i) x(i) = std::sin(12.9898 * double(i + 1)) * 43758.5453 - std::floor(std::sin(12.9898 * double(i + 1)) * 43758.5453) - 0.5;
  normalize(x);
  double rayleigh = x.dot(E * x), previous = std::numeric_limits<double>::infinity();
  Dense_matrix rhs(N, 1), y(N, 1);
  int it = 0;
  for(; it < max_iterations; ++it) {
    rhs.col(0) = mass.cwiseProduct(x);
    if(!solver.solve(rhs, y)) return r.fail(Status::Solver_failure, "a solve failed (" + r.solver + ")");
    x = y.col(0);
    if(!normalize(x)) return r.fail(Status::Solver_failure, "the inverse iteration collapsed");
    previous = rayleigh;
    rayleigh = x.dot(E * x);
    if constexpr(internal::has_parameter<NamedParameters, internal_np::iteration_callback_t>())
      CGAL::parameters::get_parameter_reference(np, internal_np::iteration_callback)(std::size_t(it + 1), rayleigh);
    // relative to the eigenvalue, or to the shift when the eigenvalue is zero (a developable
    // mesh has an exactly conformal map)
    if(std::abs(previous - rayleigh) <= tolerance * (std::abs(rayleigh) + epsilon)) {
      ++it;
      break;
    }
  }
  r.iterations = std::size_t(it);
  if(!(std::abs(previous - rayleigh) <= tolerance * (std::abs(rayleigh) + epsilon)))
    return r.fail(Status::Solver_failure, "the inverse iteration did not converge in " + std::to_string(max_iterations) +
                                            " iterations; raise maximum_iterations or tolerance");
  timer.lap("solve");

  // scale to the surface area
  double area_3d = 0, area_uv = 0;
  for(auto f : faces(tm)) {
    const auto h = halfedge(f, tm);
    const int a = get(index, source(h, tm)), b = get(index, target(h, tm)), c = get(index, target(next(h, tm), tm));
    double x1, x2, y2;
    if(internal::local_frame(internal::to_array(get(vpm, source(h, tm))), internal::to_array(get(vpm, target(h, tm))),
                             internal::to_array(get(vpm, target(next(h, tm), tm))), length_offset, x1, x2, y2))
      area_3d += 0.5 * x1 * y2;
    area_uv += 0.5 * std::abs((x(2 * b) - x(2 * a)) * (x(2 * c + 1) - x(2 * a + 1)) -
                              (x(2 * b + 1) - x(2 * a + 1)) * (x(2 * c) - x(2 * a)));
  }
  const double scale = area_uv > 0 ? std::sqrt(area_3d / area_uv) : 1.;
  for(std::size_t i = 0; i < S.vertices.size(); ++i)
    put(uv, S.vertices[i], Uv_point(scale * x(Eigen::Index(2 * i)), scale * x(Eigen::Index(2 * i + 1))));
  internal::record_quality(r, tm, uv, np);
  internal::record_validity(r, tm, uv, np);
  if(r.validity) timer.lap("validity");
  return internal::conclude_validity(r);
}

} // namespace Mesh_parameterization
} // namespace CGAL

#endif
