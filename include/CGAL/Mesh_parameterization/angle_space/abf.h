// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_ANGLE_SPACE_ABF_H
#define CGAL_MESH_PARAMETERIZATION_ANGLE_SPACE_ABF_H

/// \file abf.h
/// Angle based flattening (Sheffer & de Sturler 2001; course ch. 5).

#include <CGAL/Mesh_parameterization/angle_space/internal/angle_system.h>

#include <Eigen/SparseCore>

#include <optional>
#include <string>
#include <vector>

namespace CGAL {
namespace Mesh_parameterization {
namespace internal {

// Newton's method on the Lagrangian of ABF (course §10.5-10.6), with the reconstruction
// constraint as the paper writes it, prod sin(next) - prod sin(prev), and its exact second
// derivatives: the whole Karush-Kuhn-Tucker system over (alpha, lambda_tri, lambda_rows), of
// size 4 (faces) + 2 (interior vertices), is factored at each step by a pivoting LU.
template <typename TM, typename Solver>
class Abf_newton_iteration
{
public:
  explicit Abf_newton_iteration(Solver s) : solver_(std::move(s))
  {
    if constexpr(requires { solver_.set_symmetric(false); }) solver_.set_symmetric(false);
    if constexpr(requires { solver_.set_pivoting_needed(true); }) solver_.set_pivoting_needed(true);
  }

  std::string solver_name() const { return std::string(solver_.name()); }
  std::size_t system_size() const { return size_; }
  std::size_t system_nonzeros() const { return nonzeros_; }

  // the corners of each interior vertex (for the products around it)
  void rows_changed(const Angle_problem<TM>& P)
  {
    const std::size_t nv = P.vertex_count();
    first_.assign(nv + 1, 0);
    for(std::size_t c = 0; c < P.corner_count(); ++c) ++first_[std::size_t(P.corner_vertex[c]) + 1];
    for(std::size_t v = 0; v < nv; ++v) first_[v + 1] += first_[v];
    corners_.resize(P.corner_count());
    std::vector<int> fill(first_.begin(), first_.end() - 1);
    for(std::size_t c = 0; c < P.corner_count(); ++c) corners_[std::size_t(fill[std::size_t(P.corner_vertex[c])]++)] = int(c);
    size_ = 4 * P.face_count + std::size_t(P.row_count);
  }

  double gradient(const Angle_problem<TM>& P, const Angle_state& S)
  {
    products(P, S);
    const std::size_t nc = P.corner_count();
    residual_.setZero(Eigen::Index(size_), 1);
    for(std::size_t c = 0; c < nc; ++c) {
      const std::size_t t = c / 3, k = c % 3;
      double g = 2 * P.weight[c] * (S.alpha[c] - P.beta[c]) + S.tri[t];
      const int v = P.corner_vertex[c];
      if(P.rows_of(v) > 0) g += S.rows[std::size_t(P.row_start[std::size_t(v)])];
      // c is the next corner of the corner before it, the previous corner of the one after it
      const int before = P.corner_vertex[3 * t + (k + 2) % 3], after = P.corner_vertex[3 * t + (k + 1) % 3];
      const double cot = std::cos(S.alpha[c]) / std::sin(S.alpha[c]);
      if(P.interior[std::size_t(before)]) g += S.rows[std::size_t(P.row_start[std::size_t(before)] + 1)] * next_[std::size_t(before)] * cot;
      if(P.interior[std::size_t(after)]) g -= S.rows[std::size_t(P.row_start[std::size_t(after)] + 1)] * prev_[std::size_t(after)] * cot;
      residual_(Eigen::Index(c), 0) = g;
      residual_(Eigen::Index(nc + t), 0) += S.alpha[c];
    }
    for(std::size_t t = 0; t < P.face_count; ++t) residual_(Eigen::Index(nc + t), 0) -= std::numbers::pi;
    const std::size_t base = 4 * P.face_count;
    for(std::size_t v = 0; v < P.vertex_count(); ++v) {
      if(P.rows_of(int(v)) == 0) continue;
      double sum = 0;
      for(int i = first_[v]; i < first_[v + 1]; ++i) sum += S.alpha[std::size_t(corners_[std::size_t(i)])];
      const std::size_t row = base + std::size_t(P.row_start[v]);
      residual_(Eigen::Index(row), 0) = sum - P.planarity_target(int(v));
      if(P.interior[v]) residual_(Eigen::Index(row + 1), 0) = next_[v] - prev_[v];
    }
    return residual_.norm();
  }

  bool step(const Angle_problem<TM>& P, const Angle_state& S, Angle_state& D)
  {
    const std::size_t nc = P.corner_count(), base = 4 * P.face_count;
    std::vector<Eigen::Triplet<double>> T;
    T.reserve(8 * nc + 40 * P.vertex_count());
    auto symmetric = [&](std::size_t i, std::size_t j, double x) {
      T.emplace_back(int(i), int(j), x);
      T.emplace_back(int(j), int(i), x);
    };
    std::vector<double> cot(nc);
    for(std::size_t c = 0; c < nc; ++c) {
      cot[c] = std::cos(S.alpha[c]) / std::sin(S.alpha[c]);
      T.emplace_back(int(c), int(c), 2 * P.weight[c]);
      symmetric(nc + c / 3, c, 1.);
    }
    for(std::size_t v = 0; v < P.vertex_count(); ++v) {
      if(P.rows_of(int(v)) == 0) continue;
      const std::size_t row = base + std::size_t(P.row_start[v]);
      for(int i = first_[v]; i < first_[v + 1]; ++i) symmetric(row, std::size_t(corners_[std::size_t(i)]), 1.);
      if(!P.interior[v]) continue;
      // the reconstruction row and lambda times its Hessian: for a product P of sines,
      // dP/da_i = P cot a_i, d2P/da_i da_j = P cot a_i cot a_j (i != j), d2P/da_i^2 = -P
      const double lambda = S.rows[std::size_t(P.row_start[v] + 1)];
      for(int side = 0; side < 2; ++side) { // the next corners (+), then the previous ones (-)
        const double product = side == 0 ? next_[v] : prev_[v], sign = side == 0 ? 1. : -1.;
        for(int i = first_[v]; i < first_[v + 1]; ++i) {
          const std::size_t a = neighbour_corner(std::size_t(corners_[std::size_t(i)]), side);
          symmetric(row + 1, a, sign * product * cot[a]);
          T.emplace_back(int(a), int(a), -sign * lambda * product);
          for(int j = first_[v]; j < first_[v + 1]; ++j) {
            if(j == i) continue;
            const std::size_t b = neighbour_corner(std::size_t(corners_[std::size_t(j)]), side);
            T.emplace_back(int(a), int(b), sign * lambda * product * cot[a] * cot[b]);
          }
        }
      }
    }
    const Eigen::Index n = Eigen::Index(size_);
    Sparse_matrix K(n, n);
    K.setFromTriplets(T.begin(), T.end());
    nonzeros_ = std::size_t(K.nonZeros());
    Dense_matrix x;
    if(!solver_.factor(K) || !solver_.solve(-residual_, x)) return false;
    D.alpha.assign(x.data(), x.data() + nc);
    D.tri.assign(x.data() + nc, x.data() + base);
    D.rows.assign(x.data() + base, x.data() + size_);
    return true;
  }

private:
  // the corner after (side 0) or before (side 1) corner c in its face
  static std::size_t neighbour_corner(std::size_t c, int side)
  {
    return 3 * (c / 3) + (c % 3 + (side == 0 ? 1 : 2)) % 3;
  }

  // the products of the sines of the next and of the previous corners around each vertex
  void products(const Angle_problem<TM>& P, const Angle_state& S)
  {
    next_.assign(P.vertex_count(), 1.);
    prev_.assign(P.vertex_count(), 1.);
    for(std::size_t c = 0; c < P.corner_count(); ++c) {
      const std::size_t v = std::size_t(P.corner_vertex[c]);
      next_[v] *= std::sin(S.alpha[neighbour_corner(c, 0)]);
      prev_[v] *= std::sin(S.alpha[neighbour_corner(c, 1)]);
    }
  }

  Solver solver_;
  std::size_t size_ = 0, nonzeros_ = 0;
  std::vector<int> first_, corners_;
  std::vector<double> next_, prev_;
  Dense_matrix residual_;
};

} // namespace internal

/// \ingroup PkgMeshParameterizationAngleSpace
/// Computes the angle based flattening of `tm` (Sheffer & de Sturler 2001; course ch. 5): the
/// planar corner angles closest to the 3D ones, \f$\min \sum w\,(\alpha - \beta)^2\f$ with
/// \f$w = 1/\beta^2\f$ and \f$\beta\f$ the 3D angles scaled at each interior vertex to sum to
/// \f$2\pi\f$, subject to course eqs. 5.1–5.3 with the reconstruction constraint as a
/// difference of products of sines, then their uv by `angles_to_uv()` (the stable conversion of
/// ABF++; the paper's propagation from face to face accumulates errors on large meshes).
///
/// The stationary point of the Lagrangian is found by Newton's method with its exact Hessian
/// (course §10.5–10.6): each step factors the whole indefinite system over the angles and the
/// multipliers, \f$4 n_f + 2 n_v\f$ unknowns, with a pivoting LU. It converges quadratically
/// but each step costs far more than one of `abf_plus_plus()`, which reaches the same angles
/// and is the method to use on large meshes; `abf()` is the reference it is checked against.
///
/// The named parameters and the result are those of `abf_plus_plus()`; the gradient norm is
/// that of this Lagrangian (with products of sines), and the `solver` must handle indefinite
/// matrices (the default takes a pivoting LU; a symmetric-only solver gives
/// `Status::Solver_not_applicable`).
///
/// \tparam TriangleMesh a model of `Triangle_face_graph`
/// \tparam UvMap a model of `Uv_map`
/// \param tm a connected triangle mesh with at least one border loop; it is not modified
/// \param uv receives the uv of every vertex that has a face
/// \param np optional named parameters, as `abf_plus_plus()`
/// \return an `Angle_space_result`, as `abf_plus_plus()`
template <Triangle_face_graph TriangleMesh, typename UvMap,
          typename NamedParameters = CGAL::parameters::Default_named_parameters>
  requires Uv_map<UvMap, TriangleMesh>
Angle_space_result abf(const TriangleMesh& tm, UvMap uv, const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  auto solver = choose_parameter(get_parameter(np, internal_np::solver), Default_nonsymmetric_solver{});
  using Solver = std::remove_cv_t<decltype(solver)>;
  static_assert(Sparse_solver_traits<Solver>, "the `solver` named parameter must be a model of Sparse_solver_traits");
  if constexpr(Solver::requires_symmetric) {
    Angle_space_result r;
    r.method = "ABF";
    r.solver = std::string(solver.name());
    r.fail(Status::Solver_not_applicable,
           r.solver + " needs a symmetric positive definite matrix; ABF's Newton system is indefinite");
    return r;
  } else {
    std::optional<internal::Abf_newton_iteration<TriangleMesh, Solver>> iteration(std::in_place, solver);
    return internal::run_angle_method(tm, uv, np, "ABF", iteration);
  }
}

} // namespace Mesh_parameterization
} // namespace CGAL

#endif
