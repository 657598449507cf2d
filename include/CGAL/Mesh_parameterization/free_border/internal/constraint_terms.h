// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_FREE_BORDER_INTERNAL_CONSTRAINT_TERMS_H
#define CGAL_MESH_PARAMETERIZATION_FREE_BORDER_INTERNAL_CONSTRAINT_TERMS_H

// The positional constraints of minimize_distortion() over the optimizers' unknowns
// x = (u_0, v_0, u_1, v_1, ...): the soft ones as the quadratic w |sum_i b_i x_i - t|^2 added to
// the energy (its Hessian 2 w b b^T on u and on v, positive semidefinite, so the projected
// Newton matrix stays so), the hard vertex constraints as fixed unknowns, the hard points in
// faces as rows C x = t that every step keeps (the Newton step by the Schur complement of
// constrained_system.h). Independent of the FaceGraph, like distortion_problem.h.

#include <CGAL/Mesh_parameterization/constraints/internal/constrained_system.h>

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <cstddef>
#include <utility>
#include <vector>

namespace CGAL {
namespace Mesh_parameterization {
namespace internal {

struct Constraint_terms
{
  // a soft constraint: `count` corners (1: a vertex, 3: the corners of triangle `face` in its order)
  struct Soft
  {
    std::array<int, 3> vertex{-1, -1, -1};
    std::array<double, 3> coefficient{0., 0., 0.};
    int count = 0;
    int face = -1;
    std::array<double, 2> target{0., 0.};
    double weight = 1.;
  };
  std::vector<Soft> soft;
  std::vector<int> soft_offsets, vertex_soft; // the soft terms of vertex i (CSR), for the relaxation
  std::vector<char> pinned;                   // per vertex: held by a hard vertex constraint
  std::vector<std::pair<int, std::array<double, 2>>> pins; // those vertices and their targets
  bool has_pins = false;
  // the hard points in faces, over the unknowns of their corners that are not pinned (pinned
  // corners moved into the targets: hard_rows() of constrained_system.h)
  Hard_rows<double> hard;

  bool empty() const { return soft.empty() && !has_pins && hard.entries.empty(); }

  // w (sum_i b_i x_i - t) in u and v, the derivative of the term over 2
  static std::array<double, 2> residual(const Soft& s, const Eigen::VectorXd& x)
  {
    std::array<double, 2> r{-s.target[0], -s.target[1]};
    for(int i = 0; i < s.count; ++i)
      for(int a = 0; a < 2; ++a) r[std::size_t(a)] += s.coefficient[std::size_t(i)] * x[2 * s.vertex[std::size_t(i)] + a];
    return r;
  }
  static double value(const Soft& s, const Eigen::VectorXd& x)
  {
    const auto r = residual(s, x);
    return s.weight * (r[0] * r[0] + r[1] * r[1]);
  }

  // the sum of the soft terms
  double value(const Eigen::VectorXd& x) const
  {
    double e = 0;
    for(const Soft& s : soft) e += value(s, x);
    return e;
  }

  // the soft terms' gradient added to g
  void add_gradient(const Eigen::VectorXd& x, Eigen::VectorXd& g) const
  {
    for(const Soft& s : soft) {
      const auto r = residual(s, x);
      for(int i = 0; i < s.count; ++i)
        for(int a = 0; a < 2; ++a)
          g[2 * s.vertex[std::size_t(i)] + a] += 2 * s.weight * s.coefficient[std::size_t(i)] * r[std::size_t(a)];
    }
  }

  // the terms of vertex v alone (the others fixed): their value, and their gradient and
  // Hessian block in v added to g and H
  double vertex_value(int v, const Eigen::VectorXd& x) const
  {
    double e = 0;
    for(int k = soft_offsets[std::size_t(v)]; k < soft_offsets[std::size_t(v) + 1]; ++k)
      e += value(soft[std::size_t(vertex_soft[std::size_t(k)])], x);
    return e;
  }
  void add_vertex_derivatives(int v, const Eigen::VectorXd& x, Eigen::Vector2d& g, Eigen::Matrix2d& H) const
  {
    for(int k = soft_offsets[std::size_t(v)]; k < soft_offsets[std::size_t(v) + 1]; ++k) {
      const Soft& s = soft[std::size_t(vertex_soft[std::size_t(k)])];
      double b = 0;
      for(int i = 0; i < s.count; ++i) b += s.vertex[std::size_t(i)] == v ? s.coefficient[std::size_t(i)] : 0.;
      const auto r = residual(s, x);
      g += 2 * s.weight * b * Eigen::Vector2d(r[0], r[1]);
      H += 2 * s.weight * b * b * Eigen::Matrix2d::Identity();
    }
  }

  bool has_hard() const { return has_pins || !hard.entries.empty(); }

  // the largest distance of a hard constraint from its target in x
  double largest_hard_residual(const Eigen::VectorXd& x) const
  {
    double largest = 0;
    for(const auto& [v, t] : pins) largest = std::max(largest, std::hypot(x[2 * v] - t[0], x[2 * v + 1] - t[1]));
    for(std::size_t j = 0; j < hard.entries.size(); j += 2) { // u and v rows of one point
      double r[2] = {hard.target[j], hard.target[j + 1]};
      for(int a = 0; a < 2; ++a)
        for(const auto& [m, b] : hard.entries[j + std::size_t(a)]) r[a] -= b * x[m];
      largest = std::max(largest, std::hypot(r[0], r[1]));
    }
    return largest;
  }

  // the pinned vertices moved onto their targets
  void snap_pins(Eigen::VectorXd& x) const
  {
    for(const auto& [v, t] : pins) x[2 * v] = t[0], x[2 * v + 1] = t[1];
  }

  // x moved by the similarity z -> a z + b (z = u + iv) that brings the soft points closest to
  // their targets in the weighted least-squares sense; a translation alone when the points are
  // at one place or the targets are (the similarity would then shrink the map to a point)
  void fit_similarity(Eigen::VectorXd& x) const
  {
    using C = std::complex<double>;
    if(soft.empty()) return;
    double W = 0;
    C z_mean = 0, t_mean = 0;
    std::vector<C> z;
    for(const Soft& s : soft) {
      const auto r = residual(s, x); // landing - target
      const C t(s.target[0], s.target[1]);
      z.push_back(C(r[0], r[1]) + t);
      W += s.weight;
      z_mean += s.weight * z.back();
      t_mean += s.weight * t;
    }
    z_mean /= W, t_mean /= W;
    C num = 0;
    double den = 0, spread = 0;
    for(std::size_t k = 0; k < soft.size(); ++k) {
      const C dz = z[k] - z_mean, dt = C(soft[k].target[0], soft[k].target[1]) - t_mean;
      num += soft[k].weight * std::conj(dz) * dt;
      den += soft[k].weight * std::norm(dz);
      spread = std::max(spread, std::abs(dz));
    }
    C a = den > 0 ? num / den : C(1);
    if(!(std::abs(a) > 1e-12) || !std::isfinite(std::abs(a)) || !(spread > 0)) a = 1;
    const C b = t_mean - a * z_mean;
    for(Eigen::Index i = 0; i + 1 < x.size(); i += 2) {
      const C q = a * C(x[i], x[i + 1]) + b;
      x[i] = q.real(), x[i + 1] = q.imag();
    }
  }

  // the hard rows of the Newton step d from x: C d = t - C x, so that a full step meets them
  // again whatever round-off moved x off them
  Hard_rows<double> step_rows(const Eigen::VectorXd& x) const
  {
    Hard_rows<double> c = hard;
    for(std::size_t j = 0; j < c.entries.size(); ++j)
      for(const auto& [m, b] : c.entries[j]) c.target[j] -= b * x[m];
    return c;
  }
};

// The terms of the constraint rows of read_constraints() over n vertices, the face of a point
// in a face given by `face_rank(face)`, its rank among the optimizer's triangles (whose corners
// are in the row's order). Invalid_option when a vertex is pinned twice, or as hard_rows().
template <typename TM, typename FaceRank>
Result make_constraint_terms(const std::vector<Constraint_row<TM>>& rows, std::size_t n, const FaceRank& face_rank,
                             Constraint_terms& terms)
{
  terms = Constraint_terms();
  terms.pinned.assign(n, 0);
  auto& pins = terms.pins;
  for(const auto& r : rows) {
    if(r.is_pin()) {
      if(terms.pinned[std::size_t(r.vertex[0])])
        return Result(Status::Invalid_option,
                      "constraint " + std::to_string(r.item) + ": its vertex is pinned twice (by another hard constraint)");
      terms.pinned[std::size_t(r.vertex[0])] = 1;
      terms.has_pins = true;
      pins.emplace_back(r.vertex[0], r.target);
    } else if(!r.hard) {
      Constraint_terms::Soft s;
      s.vertex = r.vertex;
      s.coefficient = r.coefficient;
      s.count = r.count;
      s.face = r.count == 3 ? int(face_rank(r.face)) : -1;
      s.target = r.target;
      s.weight = r.weight;
      terms.soft.push_back(s);
    }
  }
  terms.soft_offsets.assign(n + 1, 0);
  for(const auto& s : terms.soft)
    for(int i = 0; i < s.count; ++i) ++terms.soft_offsets[std::size_t(s.vertex[std::size_t(i)]) + 1];
  for(std::size_t i = 0; i < n; ++i) terms.soft_offsets[i + 1] += terms.soft_offsets[i];
  terms.vertex_soft.resize(std::size_t(terms.soft_offsets.back()));
  std::vector<int> fill(terms.soft_offsets.begin(), terms.soft_offsets.end() - 1);
  for(std::size_t k = 0; k < terms.soft.size(); ++k)
    for(int i = 0; i < terms.soft[k].count; ++i)
      terms.vertex_soft[std::size_t(fill[std::size_t(terms.soft[k].vertex[std::size_t(i)])]++)] = int(k);
  return hard_rows(rows, pins, n, terms.hard);
}

} // namespace internal
} // namespace Mesh_parameterization
} // namespace CGAL

#endif // CGAL_MESH_PARAMETERIZATION_FREE_BORDER_INTERNAL_CONSTRAINT_TERMS_H
