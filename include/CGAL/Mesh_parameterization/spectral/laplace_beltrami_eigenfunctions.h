// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_SPECTRAL_LAPLACE_BELTRAMI_EIGENFUNCTIONS_H
#define CGAL_MESH_PARAMETERIZATION_SPECTRAL_LAPLACE_BELTRAMI_EIGENFUNCTIONS_H

/// \file laplace_beltrami_eigenfunctions.h
/// The first eigenfunctions of the Laplace-Beltrami operator of a mesh (manifold harmonics,
/// Vallet & Lévy 2008; course §8.3).

#include <CGAL/Mesh_parameterization/concepts.h>
#include <CGAL/Mesh_parameterization/internal/cotangent_laplacian.h>
#include <CGAL/Mesh_parameterization/internal/mollified_lengths.h>
#include <CGAL/Mesh_parameterization/internal/named_parameters_helpers.h>
#include <CGAL/Mesh_parameterization/parameters.h>
#include <CGAL/Mesh_parameterization/result.h>
#include <CGAL/Mesh_parameterization/solvers/default_symmetric_solver.h>
#include <CGAL/Mesh_parameterization/spectral/internal/shift_invert_lanczos.h>
#include <CGAL/Mesh_parameterization/validity/check_input_mesh.h>

#include <CGAL/boost/graph/iterator.h>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>
#include <Eigen/SparseCore>

#include <array>
#include <cmath>
#include <cstddef>
#include <string>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Mesh_parameterization {

/// \ingroup PkgMeshParameterizationSpectral
/// What `laplace_beltrami_eigenfunctions()` found: its outcome, the eigenvalues and the residual
/// of each eigenpair, and the figures of the eigensolver.
struct Eigenfunctions_result : Outcome_accessors<Eigenfunctions_result>
{
  Outcome outcome; ///< the status, the message and the time of each phase
  /// the eigenvalues \f$\lambda_0 = 0 \le \lambda_1 \le \dots\f$, ascending, one per eigenfunction
  std::vector<double> eigenvalues;
  /// for each eigenpair, \f$\|L\phi - \lambda M\phi\|_{M^{-1}}\f$ (\f$\phi\f$ has
  /// \f$\phi^T M \phi = 1\f$), measured on the eigenpairs written
  std::vector<double> residuals;
  /// name of the sparse solver that factored \f$L + sM\f$ (empty if none ran)
  std::string solver;
  /// the shift s of the factored matrix \f$L + sM\f$
  double shift = 0;
  /// number of vertices (the size of the problem)
  std::size_t unknowns = 0;
  /// number of non-zero entries of the factored matrix
  std::size_t nonzeros = 0;
  /// number of applications of \f$(L + sM)^{-1}M\f$ to a block of vectors (0 when the problem
  /// was small enough to be solved densely)
  std::size_t block_steps = 0;
  /// number of solves with the factorization (vectors), over all block steps
  std::size_t solves = 0;
  /// number of thick restarts of the Lanczos basis
  std::size_t restarts = 0;
  /// the offset that intrinsic mollification added to every edge length (see `Result`)
  double mollification_offset = 0;

  Eigenfunctions_result() = default;
  /// a result with this outcome and no eigenpair
  Eigenfunctions_result(Outcome o) : outcome(std::move(o)) {}
  /// sets the status and message, keeping the figures gathered so far
  Eigenfunctions_result& fail(Status s, std::string m)
  {
    outcome.fail(s, std::move(m));
    return *this;
  }
};

namespace internal {

// The problems of at most this many vertices are solved densely: the Lanczos basis would be a
// good part of the space.
constexpr Eigen::Index dense_eigenproblem_size = 400;

// The cotangent Laplacian L (L_ij = -(cot a + cot b) / 2, rows summing to 0) and the lumped
// (barycentric) mass M (a third of the area of each face at each of its corners) of the
// vertices `numbered` (their ranks in `index`), from the edge lengths lengthened by `offset`.
// False if a face has no finite cotangent or no area (zero area without mollification).
template <typename TM, typename VPM, typename VertexIndex>
bool assemble_laplacian_and_mass(const TM& tm, const VPM& vpm,
                                 const std::vector<typename boost::graph_traits<TM>::vertex_descriptor>& numbered,
                                 const VertexIndex& index, double offset, Sparse_matrix& L, Eigen::VectorXd& mass)
{
  Cotangent_weights<TM> w;
  if(!cotangent_weights(tm, vpm, offset, w)) return false;
  L = laplacian_block(tm, numbered, index, w);
  mass = Eigen::VectorXd::Zero(Eigen::Index(numbered.size()));
  for(auto f : faces(tm)) {
    const auto h = halfedge(f, tm);
    const std::array<std::array<double, 3>, 3> p = {to_array(get(vpm, source(h, tm))), to_array(get(vpm, target(h, tm))),
                                                    to_array(get(vpm, target(next(h, tm), tm)))};
    std::array<double, 3> l; // l[c]: the length of the edge opposite corner c
    for(int c = 0; c < 3; ++c) l[std::size_t(c)] = distance(p[std::size_t((c + 1) % 3)], p[std::size_t((c + 2) % 3)]) + offset;
    const double area = 0.25 * four_area_from_lengths(l[0], l[1], l[2]);
    if(!(area > 0)) return false;
    for(auto v : {source(h, tm), target(h, tm), target(next(h, tm), tm)}) mass(get(index, v)) += area / 3;
  }
  return true;
}

} // namespace internal

/// \ingroup PkgMeshParameterizationSpectral
/// Computes the `k` smallest eigenpairs of the Laplace-Beltrami operator of `tm` ("manifold
/// harmonics", Vallet & Lévy 2008): the generalized eigenproblem \f$L\phi = \lambda M\phi\f$ with
/// \f$L\f$ the cotangent Laplacian (\f$L_{ij} = -(\cot\alpha_{ij} + \cot\beta_{ij})/2\f$, of the
/// mollified edge lengths, see `check_input_mesh()`) and \f$M\f$ the lumped mass matrix (a third
/// of the area of each face at each of its corners). On a border the eigenfunctions satisfy the
/// natural (Neumann) condition. They approximate the eigenfunctions of \f$-\Delta\f$ of the
/// surface: on the unit sphere \f$\lambda = l(l+1)\f$ with multiplicity \f$2l+1\f$.
///
/// The first pair is \f$\lambda_0 = 0\f$ with the constant \f$\phi_0\f$. The others are found by
/// shift-invert block Lanczos with one factorization of \f$L + sM\f$ (s > 0 small, \f$10^{-6}\f$ of
/// the ratio of the traces of \f$L\f$ and \f$M\f$, so that the matrix is positive definite) by the
/// `solver`: full M-orthogonalization of the basis, thick restarts (Wu & Simon 2000) when the
/// basis reaches its size (\f$\max(2k + 2b, k + 4b)\f$ vectors, blocks of
/// \f$b = \min(16, \max(6, k/3))\f$ vectors: a multiple eigenvalue is found whole when its
/// multiplicity is at most b), and the Rayleigh-Ritz pairs accepted when the residual of every
/// one of the `k` is below `tolerance`, relatively. Meshes of at most 400 vertices are solved
/// densely instead.
///
/// The eigenvectors are M-orthonormal: \f$\phi_i^T M \phi_j = \delta_{ij}\f$. Each is defined up
/// to its sign, and within a multiple eigenvalue up to a rotation of its eigenspace.
///
/// \tparam EigenfunctionMap a writable vertex property map whose value type is
///   `std::vector<double>`
/// \param tm a connected triangle mesh, closed or with borders, of any genus; it is not modified
/// \param k the number of eigenpairs, at least 1 and below the number of vertices
/// \param eigenfunctions receives, for every vertex that has a face, the values
///   \f$(\phi_0(v), \dots, \phi_{k-1}(v))\f$ of the eigenfunctions, in the order of the
///   eigenvalues
/// \param np optional named parameters among those listed below
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{tolerance}
///     \cgalParamDescription{a Ritz pair \f$(\theta, y)\f$ of \f$(L + sM)^{-1}M\f$ is accepted when
///       \f$\|(L + sM)^{-1}My - \theta y\|_M \le\f$ `tolerance` \f$\theta\f$}
///     \cgalParamDefault{1e-10}
///   \cgalParamNEnd
///   \cgalParamNBegin{maximum_iterations}
///     \cgalParamDescription{the largest number of block steps}
///     \cgalParamDefault{1000}
///   \cgalParamNEnd
///   \cgalParamNBegin{solver} \cgalParamDefault{`Default_symmetric_solver`} \cgalParamNEnd
///   \cgalParamNBegin{mollification_factor} \cgalParamDefault{1e-4} \cgalParamNEnd
///   \cgalParamNBegin{vertex_point_map} \cgalParamDefault{`get(CGAL::vertex_point, tm)`} \cgalParamNEnd
///   \cgalParamNBegin{geom_traits} \cgalParamDefault{the kernel of the vertex points} \cgalParamNEnd
/// \cgalNamedParamsEnd
/// \return an `Eigenfunctions_result` with the eigenvalues and residuals; the statuses of
///   `check_input_mesh()` with `Topology_requirement::Any` (a mesh of several components is
///   refused: compute each apart), `Status::Invalid_option` for a `k` out of range or a bad
///   tolerance or iteration count, `Status::Solver_failure` when the factorization or a solve
///   fails, `Status::Not_converged` when the block steps run out (the current approximations are
///   written, with their residuals).
template <Triangle_face_graph TriangleMesh, typename EigenfunctionMap,
          typename NamedParameters = CGAL::parameters::Default_named_parameters>
  requires std::is_same_v<typename boost::property_traits<EigenfunctionMap>::value_type, std::vector<double>>
Eigenfunctions_result laplace_beltrami_eigenfunctions(const TriangleMesh& tm, int k, EigenfunctionMap eigenfunctions,
                                                      const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  using GTr = boost::graph_traits<TriangleMesh>;
  const auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                    get_const_property_map(CGAL::vertex_point, tm));
  auto solver = choose_parameter(get_parameter(np, internal_np::solver), Default_symmetric_solver{});
  using Solver = std::remove_cv_t<decltype(solver)>;
  static_assert(Sparse_solver_traits<Solver>, "the `solver` named parameter must be a model of Sparse_solver_traits");
  const int max_iterations = int(choose_parameter(get_parameter(np, internal_np::maximum_iterations), 1000));
  const double tolerance = double(choose_parameter(get_parameter(np, internal_np::tolerance), 1e-10));

  Eigenfunctions_result r;
  internal::Phase_timer timer(r.outcome);
  if(!(max_iterations > 0) || !(tolerance > 0))
    return r.fail(Status::Invalid_option, "maximum_iterations and tolerance must be positive");
  if(Outcome c = check_input_mesh(tm, Topology_requirement::Any, np); !c) return r.fail(c.status(), c.message());
  auto index = internal::vertex_map<int>(tm, -1);
  std::vector<typename GTr::vertex_descriptor> numbered;
  for(auto v : vertices(tm))
    if(halfedge(v, tm) != GTr::null_halfedge()) put(index, v, int(numbered.size())), numbered.push_back(v);
  const Eigen::Index n = Eigen::Index(numbered.size());
  if(k < 1 || Eigen::Index(k) >= n)
    return r.fail(Status::Invalid_option, "the number of eigenpairs must be at least 1 and below the number of vertices (" +
                                            std::to_string(n) + ")");
  r.mollification_offset = internal::mollification_offset(tm, vpm, internal::mollification_factor(np));
  timer.lap("input checks");

  Sparse_matrix L;
  Eigen::VectorXd mass;
  if(!internal::assemble_laplacian_and_mass(tm, vpm, numbered, index, r.mollification_offset, L, mass))
    return r.fail(Status::Degenerate_face, "a face has zero area");
  r.unknowns = std::size_t(n);
  r.shift = 1e-6 * L.diagonal().sum() / mass.sum();
  timer.lap("assembly");

  Eigen::VectorXd lambda;
  Dense_matrix phi;
  if(n <= internal::dense_eigenproblem_size) {
    const Eigen::GeneralizedSelfAdjointEigenSolver<Dense_matrix> dense(Dense_matrix(L), Dense_matrix(mass.asDiagonal()));
    if(dense.info() != Eigen::Success) return r.fail(Status::Solver_failure, "the dense eigensolver failed");
    r.solver = "dense generalized eigensolver (Eigen)";
    lambda = dense.eigenvalues().head(k);
    phi = dense.eigenvectors().leftCols(k);
    timer.lap("eigensolver");
  } else {
    Sparse_matrix A = L + r.shift * Sparse_matrix(mass.asDiagonal());
    r.nonzeros = std::size_t(A.nonZeros());
    if constexpr(requires { solver.set_symmetric(true); }) solver.set_symmetric(true);
    const bool factored = solver.factor(A);
    r.solver = std::string(solver.name());
    if(!factored) return r.fail(Status::Solver_failure, "the factorization failed (" + r.solver + ")");
    timer.lap("factorization");
    internal::Lanczos_outcome lanczos =
      internal::shift_invert_lanczos(mass, r.shift, Eigen::Index(k), solver, tolerance, std::size_t(max_iterations));
    r.block_steps = lanczos.block_steps;
    r.solves = lanczos.solves;
    r.restarts = lanczos.restarts;
    if(lanczos.verdict == internal::Lanczos_outcome::Solve_failed)
      return r.fail(Status::Solver_failure, "a solve failed or gave non-finite values (" + r.solver + ")");
    lambda = std::move(lanczos.eigenvalues);
    phi = std::move(lanczos.eigenvectors);
    timer.lap("eigensolver");
    if(lanczos.verdict == internal::Lanczos_outcome::Not_converged)
      r.fail(Status::Not_converged, "the eigenpairs did not converge in " + std::to_string(max_iterations) +
                                      " block steps; raise maximum_iterations or tolerance");
  }
  for(Eigen::Index i = 0; i < Eigen::Index(k); ++i) {
    r.eigenvalues.push_back(lambda(i));
    const Eigen::VectorXd residual = L * phi.col(i) - lambda(i) * mass.cwiseProduct(phi.col(i));
    r.residuals.push_back(std::sqrt(residual.cwiseAbs2().cwiseQuotient(mass).sum()));
  }
  std::vector<double> values(static_cast<std::size_t>(k));
  for(Eigen::Index j = 0; j < n; ++j) {
    for(Eigen::Index i = 0; i < Eigen::Index(k); ++i) values[std::size_t(i)] = phi(j, i);
    put(eigenfunctions, numbered[std::size_t(j)], values);
  }
  timer.lap("output");
  return r;
}

} // namespace Mesh_parameterization
} // namespace CGAL

#endif // CGAL_MESH_PARAMETERIZATION_SPECTRAL_LAPLACE_BELTRAMI_EIGENFUNCTIONS_H
