// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_FREE_BORDER_INTERNAL_COLLAPSE_BARRIER_H
#define CGAL_MESH_PARAMETERIZATION_FREE_BORDER_INTERNAL_COLLAPSE_BARRIER_H

// What minimize_distortion() minimizes for an energy without a flip barrier (Green-Lagrange,
// ARAP: finite on a degenerate face). Such an energy lets a face be squashed for little cost
// (a sliver of small area), so that its flip-free minimum may lie on the boundary of the
// flip-free maps: the line search then stops each step just before the face degenerates, the
// face gets thinner at each iteration, and the minimization stalls with a face collapsed to a
// segment (ARAP on camelhead.off and face.obj without this barrier, results.md). The barrier adds, for each singular value below a floor s0,
//   b(s) = (s0 / s - 1)^2,   b'(s) = -2 s0 (s0 / s - 1) / s^2,   b''(s) = 2 s0 (3 s0 - 2 s) / s^4,
// zero (with its derivative) at s0 and above, so that the energy is unchanged where no face is
// compressed below s0 and infinite as a face degenerates: the minimum is then inside the
// flip-free maps, where Newton's method converges. b is convex below 1.5 s0, so the Hessian of
// b(s1) + b(s2) in (s1, s2) is positive definite where it is not zero.

#include <array>
#include <string>

namespace CGAL {
namespace Mesh_parameterization {
namespace internal {

// The singular value below which the barrier acts, in the layout scaled to the area of the
// surface (an isometry has 1, 1): a face compressed more than ten times in some direction.
constexpr double collapse_barrier_floor = 0.1;

template <typename Energy>
struct With_collapse_barrier
{
  static constexpr bool has_flip_barrier = true;
  Energy energy;
  double floor = collapse_barrier_floor;

  std::string name() const { return energy.name() + " with a collapse barrier"; }
  double value(double s1, double s2) const { return energy.value(s1, s2) + barrier(s1) + barrier(s2); }
  std::array<double, 2> gradient(double s1, double s2) const
  {
    std::array<double, 2> g = energy.gradient(s1, s2);
    g[0] += barrier_derivative(s1);
    g[1] += barrier_derivative(s2);
    return g;
  }
  std::array<double, 3> hessian(double s1, double s2) const
  {
    std::array<double, 3> h = energy.hessian(s1, s2);
    h[0] += barrier_second_derivative(s1);
    h[2] += barrier_second_derivative(s2);
    return h;
  }

private:
  double barrier(double s) const { return s < floor ? (floor / s - 1) * (floor / s - 1) : 0.; }
  double barrier_derivative(double s) const { return s < floor ? -2 * floor * (floor / s - 1) / (s * s) : 0.; }
  double barrier_second_derivative(double s) const
  {
    return s < floor ? 2 * floor * (3 * floor - 2 * s) / (s * s * s * s) : 0.;
  }
};

template <typename Energy>
With_collapse_barrier<Energy> with_collapse_barrier(const Energy& energy)
{
  return {energy};
}

} // namespace internal
} // namespace Mesh_parameterization
} // namespace CGAL

#endif // CGAL_MESH_PARAMETERIZATION_FREE_BORDER_INTERNAL_COLLAPSE_BARRIER_H
