// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_FREE_BORDER_INTERNAL_CONSTRAINT_HOMOTOPY_H
#define CGAL_MESH_PARAMETERIZATION_FREE_BORDER_INTERNAL_CONSTRAINT_HOMOTOPY_H

// A flip-free start that meets the hard constraints of minimize_distortion() (issue 34), for
// when the lscm() map under them folds: from a locally injective map moved by the similarity
// that best fits the constraints' points to their targets (fit_similarity() of the penalty's
// terms, by the caller), the flip-free energy plus a penalty
// w |sum_i b_i x_i - t|^2 on every hard constraint is minimized in rounds, the weight raised
// tenfold from one round to the next, each round from the last one's map; the optimizer's line
// search keeps every iterate flip-free. (Shifting the penalty's targets by the residuals, the
// method of multipliers, took more iterations on the cases of results.md: its first rounds
// overshoot.)
// When every hard residual is below a tenth of the mean edge length, the pinned
// vertices are put on their targets and the points in faces brought onto theirs (the smallest
// move of their corners), a move taken only if no face degenerates along it; the caller then
// minimizes with the constraints hard. Independent of the FaceGraph, like constraint_terms.h.

#include <CGAL/Mesh_parameterization/free_border/internal/constraint_terms.h>
#include <CGAL/Mesh_parameterization/free_border/internal/distortion_problem.h>
#include <CGAL/Mesh_parameterization/free_border/internal/flip_free_start.h>
#include <CGAL/Mesh_parameterization/internal/parallel_chunks.h>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Mesh_parameterization {
namespace internal {

// The hard constraints as the penalty terms of the homotopy, with the soft ones as they are:
// `penalty.soft[k]` is the term of constraint row k.
struct Constraint_penalty
{
  Constraint_terms terms;
  std::vector<char> from_hard;   // per soft term: the penalty of a hard constraint
  std::vector<std::size_t> item; // its rank in the user's range

  // the distance from each hard constraint's point to its target in x (0 for the soft ones)
  std::vector<double> residuals(const Eigen::VectorXd& x) const
  {
    std::vector<double> out(terms.soft.size(), 0.);
    for(std::size_t k = 0; k < out.size(); ++k) {
      if(!from_hard[k]) continue;
      const auto r = Constraint_terms::residual(terms.soft[k], x);
      out[k] = std::hypot(r[0], r[1]);
    }
    return out;
  }
};

template <typename TM, typename FaceRank>
Result make_constraint_penalty(const std::vector<Constraint_row<TM>>& rows, std::size_t n, const FaceRank& face_rank,
                               Constraint_penalty& penalty)
{
  std::vector<Constraint_row<TM>> soft = rows;
  for(auto& r : soft)
    if(r.hard) r.hard = false, r.weight = 1.;
  if(Result c = make_constraint_terms(soft, n, face_rank, penalty.terms); !c) return c;
  penalty.from_hard.clear();
  penalty.item.clear();
  for(const auto& r : rows) {
    penalty.from_hard.push_back(r.hard);
    penalty.item.push_back(r.item);
  }
  return Result();
}

// The hard constraints met in x by the smallest move: the pinned vertices on their targets, the
// hard points in faces by projections onto their rows (Kaczmarz, exact in one pass for rows on
// distinct unknowns), taken only if no face degenerates along the move; false otherwise.
inline bool snap_onto_hard_constraints(const Distortion_problem& P, const Constraint_terms& hard, Eigen::VectorXd& x,
                                       std::size_t chunks)
{
  Eigen::VectorXd y = x;
  hard.snap_pins(y);
  const auto& rows = hard.hard;
  double scale = 1;
  for(double t : rows.target) scale = std::max(scale, std::abs(t));
  for(int pass = 0; pass < 100 && !rows.entries.empty(); ++pass) {
    double largest = 0;
    for(std::size_t j = 0; j < rows.entries.size(); ++j) {
      double s = rows.target[j], norm = 0;
      for(const auto& [m, b] : rows.entries[j]) s -= b * y[m], norm += b * b;
      largest = std::max(largest, std::abs(s));
      if(norm > 0)
        for(const auto& [m, b] : rows.entries[j]) y[m] += b * s / norm;
    }
    if(largest <= 1e-15 * scale) break;
  }
  if(!y.allFinite() || !(first_degenerate_step(P, x, y - x, 2., chunks) > 1.)) return false;
  if(count_not_positive(P, y) > 0) return false;
  x = y;
  return true;
}

struct Constraint_homotopy_outcome
{
  bool reached = false;          // x meets the hard constraints and is locally injective
  std::size_t rounds = 0, iterations = 0, factorizations = 0;
  std::vector<double> residuals; // per constraint row, in the last round's map (0 for the soft ones)
};

// Moves the locally injective x (already fitted to the targets: `penalty.terms.fit_similarity()`)
// onto the hard constraints of `hard` (see above); `minimize(y, options)` runs the flip-free
// optimizer from y under options.constraints. The weight of the first round is 1 (no unit, as
// the soft constraints'), of the last 10^(maximum_rounds - 1); the rounds stop at the energy
// tolerance of `options` or 1e-4, the larger, and at its maximum iterations each. The snap
// is tried once every hard residual is below 0.1 times the mean edge length of the surface
// (the square root of its area per face): 1e-3 took more rounds for the same results on the
// cases of results.md, and 0.1 reached sets where 1e-3 gave up (camelhead.off, 5 and 8 pins).
// The rounds give up when the largest residual has not decreased by 10% over two rounds: the
// barrier holds the map off the targets.
template <typename Minimize>
Constraint_homotopy_outcome reach_hard_constraints(const Distortion_problem& P, Eigen::VectorXd& x,
                                                   const Constraint_terms& hard, Constraint_penalty penalty,
                                                   const Minimization_options& options, Minimize minimize,
                                                   std::size_t maximum_rounds = 10)
{
  Constraint_homotopy_outcome out;
  if(penalty.terms.soft.empty()) return out;
  const std::size_t chunks = chunk_count(options.parallel, P.triangles.size(), 2048);
  const double tolerance = 0.1 * std::sqrt(P.area / double(std::max<std::size_t>(P.triangles.size(), 1)));
  Minimization_options o = options;
  o.constraints = &penalty.terms;
  // the rounds converge only as far as the next one needs
  o.energy_tolerance = std::max(options.energy_tolerance, 1e-4);
  // the start may meet them already (two pins fitted by the similarity)
  out.residuals = penalty.residuals(x);
  if(*std::max_element(out.residuals.begin(), out.residuals.end()) <= tolerance &&
     snap_onto_hard_constraints(P, hard, x, chunks)) {
    out.reached = true;
    return out;
  }
  std::vector<double> history; // the largest residual of each round
  double weight = 1;
  for(std::size_t round = 0; round < maximum_rounds; ++round, weight *= 10) {
    for(std::size_t k = 0; k < penalty.terms.soft.size(); ++k)
      if(penalty.from_hard[k]) penalty.terms.soft[k].weight = weight;
    const Minimization_outcome m = minimize(x, o);
    out.rounds = round + 1;
    out.iterations += m.iterations;
    out.factorizations += m.factorizations;
    out.residuals = penalty.residuals(x);
    const double largest = *std::max_element(out.residuals.begin(), out.residuals.end());
    if(!x.allFinite()) return out;
    if(largest <= tolerance && snap_onto_hard_constraints(P, hard, x, chunks)) {
      out.reached = true;
      std::fill(out.residuals.begin(), out.residuals.end(), 0.);
      return out;
    }
    // no progress over two tenfold rises of the weight: the barrier holds the map off them
    history.push_back(largest);
    if(round >= 2 && largest > 0.9 * history[round - 2]) return out;
  }
  return out;
}

// The message of a homotopy that did not reach the hard constraints: the three farthest.
inline std::string far_constraints_message(const Constraint_homotopy_outcome& h, const std::vector<std::size_t>& item)
{
  std::vector<std::pair<double, std::size_t>> far;
  for(std::size_t k = 0; k < h.residuals.size(); ++k)
    if(h.residuals[k] > 0) far.emplace_back(-h.residuals[k], item[k]);
  std::sort(far.begin(), far.end());
  std::string s = "a flip-free map pulled toward the targets in " + std::to_string(h.rounds) +
                  " rounds (penalty weight up to 10^" + std::to_string(h.rounds == 0 ? 0 : h.rounds - 1) +
                  ") stays farthest from ";
  for(std::size_t i = 0; i < far.size() && i < 3; ++i)
    s += (i ? ", constraint " : "constraint ") + std::to_string(far[i].second) + " (uv distance " +
         std::to_string(-far[i].first) + ")";
  return s;
}

} // namespace internal
} // namespace Mesh_parameterization
} // namespace CGAL

#endif // CGAL_MESH_PARAMETERIZATION_FREE_BORDER_INTERNAL_CONSTRAINT_HOMOTOPY_H
