// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_FREE_BORDER_DISTORTION_ENERGIES_H
#define CGAL_MESH_PARAMETERIZATION_FREE_BORDER_DISTORTION_ENERGIES_H

/// \file distortion_energies.h
/// The distortion energies of the non-linear free-border methods (course §4.2), as functions of
/// the singular values \f$\sigma_1 \ge \sigma_2 > 0\f$ of the surface → plane Jacobian of a face
/// (`Face_jacobian`). Each is a small class, a model of `Distortion_energy`, that
/// `minimize_distortion()` minimizes as \f$\sum_T |T|\, f(\sigma_1, \sigma_2)\f$, \f$|T|\f$ the
/// 3D area. The energies of the course that use the plane → surface map (Sander's stretch,
/// Sorkine's and Degener's) are written here with \f$\sigma'_1 = 1/\sigma_2\f$ and
/// \f$\sigma'_2 = 1/\sigma_1\f$.

#include <CGAL/ipower.h>

#include <array>
#include <cmath>
#include <sstream>
#include <string>

namespace CGAL {
namespace Mesh_parameterization {
namespace internal {

// a parameter of an energy in its name: 8, 0.5
inline std::string energy_parameter(double x)
{
  std::ostringstream s;
  s << x;
  return s.str();
}

// x^e: by CGAL's square-and-multiply for an integer exponent of magnitude up to 32 (the orders
// of the energies below are), std::pow otherwise; std::pow took 7% of an L2 stretch minimization
inline double power(double x, double e)
{
  const double n = std::abs(e);
  if(n > 32 || n != std::floor(n)) return std::pow(x, e);
  const double r = CGAL::ipower(x, int(n));
  return e < 0 ? 1 / r : r;
}

} // namespace internal

/// \ingroup PkgMeshParameterizationNonLinear
/// Maillot, Yahia & Verroust 1993 (course §4.2.1): the squared Frobenius norm of the
/// Green-Lagrange tensor, \f$\|J^T J - Id\|_F^2 = (\sigma_1^2 - 1)^2 + (\sigma_2^2 - 1)^2\f$.
/// Zero exactly for isometries; finite on degenerate faces (no barrier, see `Distortion_energy`).
struct Green_lagrange_energy
{
  /// the name that results and reports give
  std::string name() const { return "Green-Lagrange"; }
  /// the energy density of a map with singular values `s1` >= `s2`
  double value(double s1, double s2) const { return sq(s1 * s1 - 1) + sq(s2 * s2 - 1); }
  /// the derivatives of `value()` in `s1` and `s2`
  std::array<double, 2> gradient(double s1, double s2) const
  {
    return {4 * s1 * (s1 * s1 - 1), 4 * s2 * (s2 * s2 - 1)};
  }
  /// the second derivatives of `value()`: d2/ds1^2, d2/ds1 ds2, d2/ds2^2
  std::array<double, 3> hessian(double s1, double s2) const
  {
    return {12 * s1 * s1 - 4, 0., 12 * s2 * s2 - 4};
  }

private:
  static double sq(double x) { return x * x; }
};

/// \ingroup PkgMeshParameterizationNonLinear
/// MIPS, Hormann & Greiner 2000 (course §4.2.2): \f$\sigma_1/\sigma_2 + \sigma_2/\sigma_1 =
/// \|J\|_F^2 / \det J\f$, the Dirichlet energy per uv area. It is 2 exactly for conformal faces,
/// does not depend on the scale of the layout, and is infinite on degenerate faces (a barrier
/// against flips).
struct Mips_energy
{
  /// infinite on degenerate faces (see `Distortion_energy`)
  static constexpr bool has_flip_barrier = true;
  /// the name that results and reports give
  std::string name() const { return "MIPS"; }
  /// the energy density of a map with singular values `s1` >= `s2`
  double value(double s1, double s2) const { return s1 / s2 + s2 / s1; }
  /// the derivatives of `value()` in `s1` and `s2`
  std::array<double, 2> gradient(double s1, double s2) const
  {
    return {1 / s2 - s2 / (s1 * s1), 1 / s1 - s1 / (s2 * s2)};
  }
  /// the second derivatives of `value()`: d2/ds1^2, d2/ds1 ds2, d2/ds2^2
  std::array<double, 3> hessian(double s1, double s2) const
  {
    return {2 * s2 / (s1 * s1 * s1), -1 / (s1 * s1) - 1 / (s2 * s2), 2 * s1 / (s2 * s2 * s2)};
  }
};

/// \ingroup PkgMeshParameterizationNonLinear
/// Sander's stretch of order \f$p\f$ (Sander, Snyder, Gortler & Hoppe 2001; course §4.2.3),
/// normalized for scale. Sander's \f$L^2\f$ stretch \f$\sqrt{(\sigma_1'^2 + \sigma_2'^2)/2}\f$
/// decreases when the layout grows, so it is compared after scaling the layout to the area of the
/// surface: the quantity minimized is \f$S \cdot A_{uv}\f$, with
/// \f$S = \sum_T |T| (\sigma_1^{-p} + \sigma_2^{-p}) / p\f$ and \f$A_{uv}\f$ the uv area. Its
/// minimizers are exactly those of the per-face energy used here,
/// \f$f = (\sigma_1^{-p} + \sigma_2^{-p})/p + \sigma_1 \sigma_2\f$ (the second term sums to
/// \f$A_{uv}\f$; minimizing \f$S + A_{uv}\f$ over the scale of any layout gives
/// \f$2\sqrt{S A_{uv}}\f$), so an isometry minimizes it, at the scale of the surface.
/// With \f$p = 2\f$ (`L2_stretch_energy`) it is Sander's \f$L^2\f$ stretch; as \f$p\f$ grows it
/// tends to the largest stretch \f$L^\infty = \max_T 1/\sigma_2\f$ (`Linf_stretch_energy`, a
/// smooth stand-in for that non-smooth maximum). Infinite on degenerate faces.
struct Stretch_energy
{
  /// infinite on degenerate faces (see `Distortion_energy`)
  static constexpr bool has_flip_barrier = true;
  /// the order \f$p \ge 1\f$
  double p = 2;

  /// the name that results and reports give
  std::string name() const
  {
    if(p == 2) return "L2 stretch";
    return "stretch of order " + internal::energy_parameter(p);
  }
  /// `p > 0`
  bool has_valid_parameters() const { return p > 0 && std::isfinite(p); }
  /// the energy density of a map with singular values `s1` >= `s2` (p = 2, the L2 stretch, is
  /// written out: its Newton assembly is faster than through `power()`, results.md)
  double value(double s1, double s2) const
  {
    if(p == 2) return 0.5 * (1 / (s1 * s1) + 1 / (s2 * s2)) + s1 * s2;
    return (internal::power(s1, -p) + internal::power(s2, -p)) / p + s1 * s2;
  }
  /// the derivatives of `value()` in `s1` and `s2`
  std::array<double, 2> gradient(double s1, double s2) const
  {
    if(p == 2) return {s2 - 1 / (s1 * s1 * s1), s1 - 1 / (s2 * s2 * s2)};
    return {-internal::power(s1, -p - 1) + s2, -internal::power(s2, -p - 1) + s1};
  }
  /// the second derivatives of `value()`: d2/ds1^2, d2/ds1 ds2, d2/ds2^2
  std::array<double, 3> hessian(double s1, double s2) const
  {
    if(p == 2) {
      const double i1 = 1 / (s1 * s1), i2 = 1 / (s2 * s2);
      return {3 * i1 * i1, 1., 3 * i2 * i2};
    }
    return {(p + 1) * internal::power(s1, -p - 2), 1., (p + 1) * internal::power(s2, -p - 2)};
  }
};

/// \ingroup PkgMeshParameterizationNonLinear
/// Sander's \f$L^2\f$ stretch, scale-normalized: `Stretch_energy` with \f$p = 2\f$,
/// \f$f = (\sigma_1^{-2} + \sigma_2^{-2})/2 + \sigma_1\sigma_2\f$.
struct L2_stretch_energy : Stretch_energy
{
  L2_stretch_energy() : Stretch_energy{2} {}
};

/// \ingroup PkgMeshParameterizationNonLinear
/// A smooth stand-in for Sander's \f$L^\infty\f$ stretch \f$\max_T 1/\sigma_2\f$: `Stretch_energy`
/// of order \f$p\f$ (default 8), whose per-face term \f$\sigma_2^{-p}\f$ is dominated by the most
/// stretched faces.
struct Linf_stretch_energy : Stretch_energy
{
  /// the order \f$p\f$ (default 8)
  explicit Linf_stretch_energy(double order = 8) : Stretch_energy{order} {}
  /// the name that results and reports give
  std::string name() const { return "Linf stretch (order " + internal::energy_parameter(p) + ")"; }
};

/// \ingroup PkgMeshParameterizationNonLinear
/// Sorkine, Cohen-Or, Goldenthal & Lischinski 2002 (course §4.2.4): the distortion of a face is
/// the largest of its stretch and its shrink, \f$D_T = \max(\sigma_1, 1/\sigma_2)\f$ (the
/// course's formula swaps the primes: stretch and shrink of the same map are meant). The maximum is
/// not smooth; what is minimized is its smooth version of order \f$p\f$ (default 4),
/// \f$f = \sigma_1^p + \sigma_2^p + \sigma_1^{-p} + \sigma_2^{-p}\f$, whose \f$p\f$-th root tends to
/// \f$D_T\f$ as \f$p\f$ grows (with \f$p = 2\f$ it is the symmetric Dirichlet energy).
/// Infinite on degenerate faces.
struct Sorkine_symmetric_energy
{
  /// infinite on degenerate faces (see `Distortion_energy`)
  static constexpr bool has_flip_barrier = true;
  /// the order \f$p \ge 1\f$
  double p = 4;

  /// the name that results and reports give
  std::string name() const { return "symmetric (Sorkine, order " + internal::energy_parameter(p) + ")"; }
  /// `p > 0`
  bool has_valid_parameters() const { return p > 0 && std::isfinite(p); }
  /// the energy density of a map with singular values `s1` >= `s2`
  double value(double s1, double s2) const
  {
    return internal::power(s1, p) + internal::power(s2, p) + internal::power(s1, -p) + internal::power(s2, -p);
  }
  /// the derivatives of `value()` in `s1` and `s2`
  std::array<double, 2> gradient(double s1, double s2) const
  {
    return {p * (internal::power(s1, p - 1) - internal::power(s1, -p - 1)), p * (internal::power(s2, p - 1) - internal::power(s2, -p - 1))};
  }
  /// the second derivatives of `value()`: d2/ds1^2, d2/ds1 ds2, d2/ds2^2
  std::array<double, 3> hessian(double s1, double s2) const
  {
    return {p * ((p - 1) * internal::power(s1, p - 2) + (p + 1) * internal::power(s1, -p - 2)), 0.,
            p * ((p - 1) * internal::power(s2, p - 2) + (p + 1) * internal::power(s2, -p - 2))};
  }
};

/// \ingroup PkgMeshParameterizationNonLinear
/// Degener, Meseth & Klein 2003 (course §4.2.5): \f$E_{angle} \cdot E_{area}^\theta\f$ with
/// \f$E_{angle} = \sigma_1/\sigma_2 + \sigma_2/\sigma_1\f$ (MIPS) and
/// \f$E_{area} = \sigma_1\sigma_2 + 1/(\sigma_1\sigma_2)\f$; both are the same for the map and its
/// inverse. \f$\theta \ge 0\f$ (default 1) trades area for angles; \f$\theta = 0\f$ is MIPS.
/// Minimal (\f$2^{1+\theta}\f$) exactly for isometries when \f$\theta > 0\f$. Infinite on
/// degenerate faces.
struct Combined_energy
{
  /// infinite on degenerate faces (see `Distortion_energy`)
  static constexpr bool has_flip_barrier = true;
  /// the exponent \f$\theta\f$ of the area term
  double theta = 1;

  /// the name that results and reports give
  std::string name() const { return "combined (Degener, theta " + internal::energy_parameter(theta) + ")"; }
  /// `theta >= 0`
  bool has_valid_parameters() const { return theta >= 0 && std::isfinite(theta); }
  /// the energy density of a map with singular values `s1` >= `s2`
  double value(double s1, double s2) const
  {
    const double d = s1 * s2;
    return (s1 / s2 + s2 / s1) * internal::power(d + 1 / d, theta);
  }
  /// the derivatives of `value()` in `s1` and `s2`
  std::array<double, 2> gradient(double s1, double s2) const
  {
    const Parts t = parts(s1, s2);
    return {t.a1 * t.b + t.a * t.b1, t.a2 * t.b + t.a * t.b2};
  }
  /// the second derivatives of `value()`: d2/ds1^2, d2/ds1 ds2, d2/ds2^2
  std::array<double, 3> hessian(double s1, double s2) const
  {
    const Parts t = parts(s1, s2);
    return {t.a11 * t.b + 2 * t.a1 * t.b1 + t.a * t.b11, t.a12 * t.b + t.a1 * t.b2 + t.a2 * t.b1 + t.a * t.b12,
            t.a22 * t.b + 2 * t.a2 * t.b2 + t.a * t.b22};
  }

private:
  // a = E_angle and b = E_area^theta with their first and second derivatives
  struct Parts
  {
    double a, a1, a2, a11, a12, a22, b, b1, b2, b11, b12, b22;
  };
  Parts parts(double s1, double s2) const
  {
    Parts t;
    const Mips_energy mips;
    t.a = mips.value(s1, s2);
    const auto ga = mips.gradient(s1, s2);
    const auto ha = mips.hessian(s1, s2);
    t.a1 = ga[0];
    t.a2 = ga[1];
    t.a11 = ha[0];
    t.a12 = ha[1];
    t.a22 = ha[2];
    // b = g(d)^theta, g = d + 1/d, d = s1 s2
    const double d = s1 * s2, g = d + 1 / d, g1 = 1 - 1 / (d * d), g2 = 2 / (d * d * d);
    const double b = internal::power(g, theta);
    const double bd = theta * internal::power(g, theta - 1) * g1;                                        // db/dd
    const double bdd = theta * ((theta - 1) * internal::power(g, theta - 2) * g1 * g1 + internal::power(g, theta - 1) * g2);
    t.b = b;
    t.b1 = bd * s2;
    t.b2 = bd * s1;
    t.b11 = bdd * s2 * s2;
    t.b22 = bdd * s1 * s1;
    t.b12 = bdd * s1 * s2 + bd; // d/ds2 (bd(d) s2) = bdd s1 s2 + bd
    return t;
  }
};

/// \ingroup PkgMeshParameterizationNonLinear
/// The symmetric Dirichlet energy (Smith & Schaefer 2015; beyond the course):
/// \f$\|J\|_F^2 + \|J^{-1}\|_F^2 = \sigma_1^2 + \sigma_2^2 + \sigma_1^{-2} + \sigma_2^{-2}\f$,
/// 4 exactly for isometries, infinite on degenerate faces.
struct Symmetric_dirichlet_energy
{
  /// infinite on degenerate faces (see `Distortion_energy`)
  static constexpr bool has_flip_barrier = true;
  /// the name that results and reports give
  std::string name() const { return "symmetric Dirichlet"; }
  /// the energy density of a map with singular values `s1` >= `s2`
  double value(double s1, double s2) const { return s1 * s1 + s2 * s2 + 1 / (s1 * s1) + 1 / (s2 * s2); }
  /// the derivatives of `value()` in `s1` and `s2`
  std::array<double, 2> gradient(double s1, double s2) const
  {
    return {2 * s1 - 2 / (s1 * s1 * s1), 2 * s2 - 2 / (s2 * s2 * s2)};
  }
  /// the second derivatives of `value()`: d2/ds1^2, d2/ds1 ds2, d2/ds2^2
  std::array<double, 3> hessian(double s1, double s2) const
  {
    return {2 + 6 / (s1 * s1 * s1 * s1), 0., 2 + 6 / (s2 * s2 * s2 * s2)};
  }
};

/// \ingroup PkgMeshParameterizationNonLinear
/// The as-rigid-as-possible energy (Liu, Zhang, Xu, Gotsman & Gortler 2008; beyond the course):
/// \f$(\sigma_1 - 1)^2 + (\sigma_2 - 1)^2\f$, the squared distance of \f$J\f$ to the nearest
/// rotation. Zero exactly for isometries; finite on degenerate faces (no barrier).
struct Arap_energy
{
  /// the name that results and reports give
  std::string name() const { return "ARAP"; }
  /// the energy density of a map with singular values `s1` >= `s2`
  double value(double s1, double s2) const { return (s1 - 1) * (s1 - 1) + (s2 - 1) * (s2 - 1); }
  /// the derivatives of `value()` in `s1` and `s2`
  std::array<double, 2> gradient(double s1, double s2) const { return {2 * (s1 - 1), 2 * (s2 - 1)}; }
  /// the second derivatives of `value()`: d2/ds1^2, d2/ds1 ds2, d2/ds2^2
  std::array<double, 3> hessian(double, double) const { return {2., 0., 2.}; }
};

} // namespace Mesh_parameterization
} // namespace CGAL

#endif // CGAL_MESH_PARAMETERIZATION_FREE_BORDER_DISTORTION_ENERGIES_H
