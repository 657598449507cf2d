// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_FREE_BORDER_INTERNAL_FACE_ENERGY_H
#define CGAL_MESH_PARAMETERIZATION_FREE_BORDER_INTERNAL_FACE_ENERGY_H

// The energy of one face, |T| f(sigma1, sigma2), its gradient with respect to the six uv
// coordinates of the face and a positive semidefinite approximation of its Hessian, for any
// model of Distortion_energy. The Hessian is the exact one with its negative eigenvalues
// clamped to zero, in closed form (Smith, De Goes & Kim 2019, "Analytic eigensystems for
// isotropic distortion energies", in 2D): with J = U diag(s1, s2) V^T, the Hessian of f(J) has
// the eigenvectors
//   scaling: the two eigenvectors of the 2x2 Hessian of f in (s1, s2), as U diag(.) V^T,
//   flip:    U [[0, 1], [1, 0]] V^T / sqrt 2,   eigenvalue (f1 - f2) / (s1 - s2),
//   twist:   U [[0, 1], [-1, 0]] V^T / sqrt 2,  eigenvalue (f1 + f2) / (s1 + s2),
// which a second-order expansion of the singular values of diag(s1, s2) + eps A shows.

#include <CGAL/Mesh_parameterization/metrics/face_jacobian.h>

#include <Eigen/Core>

#include <array>
#include <cmath>
#include <limits>

namespace CGAL {
namespace Mesh_parameterization {
namespace internal {

// A face in its own frame: the gradient vectors g_k of its three barycentric coordinates, so
// that the Jacobian of the map to uv is J = sum_k q_k g_k^T (q_k the uv of corner k), and its
// 3D area.
struct Face_frame
{
  std::array<Eigen::Vector2d, 3> g;
  double area = 0;
};

// false for a face of zero 3D area
inline bool make_face_frame(const std::array<double, 3>& p0, const std::array<double, 3>& p1,
                            const std::array<double, 3>& p2, Face_frame& F)
{
  double x1, x2, y2;
  if(!local_frame(p0, p1, p2, x1, x2, y2)) return false;
  // J = [q1 - q0, q2 - q0] P^-1 with P = [[x1, x2], [0, y2]]: g_1, g_2 are the rows of P^-1
  F.g[1] = Eigen::Vector2d(1 / x1, -x2 / (x1 * y2));
  F.g[2] = Eigen::Vector2d(0, 1 / y2);
  F.g[0] = -F.g[1] - F.g[2];
  F.area = 0.5 * x1 * y2;
  return true;
}

using Face_uv = std::array<Eigen::Vector2d, 3>;

inline Eigen::Matrix2d face_jacobian_matrix(const Face_frame& F, const Face_uv& q)
{
  return q[0] * F.g[0].transpose() + q[1] * F.g[1].transpose() + q[2] * F.g[2].transpose();
}

// Singular values of J with det J > 0 (s1 >= s2 > 0) and its singular vectors, from its
// conformal and anticonformal parts: J = q R(theta) + r R(gamma) diag(1, -1), s1 = q + r,
// s2 = q - r, J = U diag(s1, s2) V^T with U = R(alpha), V = R(alpha - theta), alpha =
// (theta + gamma) / 2. No trigonometric function: the rotations come from (e, f) / q and
// (g, h) / r, and alpha from the half-angle formulas.
struct Rotation_svd
{
  double s1, s2;
  Eigen::Vector2d u1, v1; // the first columns of U and V; the second ones are u1, v1 turned by 90 degrees
};

inline Rotation_svd rotation_svd(const Eigen::Matrix2d& J)
{
  const double e = 0.5 * (J(0, 0) + J(1, 1)), f = 0.5 * (J(1, 0) - J(0, 1));
  const double g = 0.5 * (J(0, 0) - J(1, 1)), h = 0.5 * (J(1, 0) + J(0, 1));
  const double q = std::sqrt(e * e + f * f), r = std::sqrt(g * g + h * h); // q > r: det J = q^2 - r^2 > 0
  const double ct = e / q, st = f / q;
  const double cg = r > 0 ? g / r : 1., sg = r > 0 ? h / r : 0.;
  const double cp = ct * cg - st * sg, sp = st * cg + ct * sg; // theta + gamma
  double c, s; // alpha = (theta + gamma) / 2, on the stable side of the half-angle formulas
  if(cp >= 0) {
    c = std::sqrt(0.5 * (1 + cp));
    s = sp / (2 * c);
  } else {
    s = std::copysign(std::sqrt(0.5 * (1 - cp)), sp);
    c = sp / (2 * s);
  }
  return {q + r, q - r, Eigen::Vector2d(c, s), Eigen::Vector2d(ct * c + st * s, ct * s - st * c)};
}

// |T| f of a face; +infinity when its uv triangle is degenerate or flipped, so that no line
// search accepts such a step (for the energies without a barrier too).
template <typename Energy>
double face_energy(const Energy& energy, const Face_frame& F, const Face_uv& q)
{
  const Eigen::Matrix2d J = face_jacobian_matrix(F, q);
  if(!(J.determinant() > 0)) return std::numeric_limits<double>::infinity();
  const auto s = singular_values_2x2(J);
  const double v = F.area * energy.value(s[0], s[1]);
  return std::isfinite(v) ? v : std::numeric_limits<double>::infinity();
}

// The energy, its gradient over (u0, v0, u1, v1, u2, v2) and, if `hessian` is not null, the
// Hessian, projected to positive semidefinite when `project` (the projection is done on the
// 4x4 Hessian in J, whose eigenvectors are known, and is then mapped to the six uv unknowns: a
// positive semidefinite matrix, not the closest one to the 6x6 Hessian). Returns +infinity (and leaves grad and hessian unspecified) when the face is
// degenerate or flipped in uv.
template <typename Energy>
double face_energy_derivatives(const Energy& energy, const Face_frame& F, const Face_uv& q,
                               Eigen::Matrix<double, 6, 1>& grad, Eigen::Matrix<double, 6, 6>* hessian,
                               bool project = true)
{
  const Eigen::Matrix2d J = face_jacobian_matrix(F, q);
  if(!(J.determinant() > 0)) return std::numeric_limits<double>::infinity();
  const Rotation_svd svd = rotation_svd(J);
  const double s1 = svd.s1, s2 = svd.s2;
  const double value = F.area * energy.value(s1, s2);
  if(!std::isfinite(value)) return std::numeric_limits<double>::infinity();
  const Eigen::Vector2d u1 = svd.u1, u2(-u1.y(), u1.x());
  const Eigen::Vector2d v1 = svd.v1, v2(-v1.y(), v1.x());
  const std::array<double, 2> df = energy.gradient(s1, s2);
  // dE/dq_k = |T| (df/dJ) g_k, df/dJ = U diag(f1, f2) V^T
  const Eigen::Matrix2d P = df[0] * u1 * v1.transpose() + df[1] * u2 * v2.transpose();
  for(int k = 0; k < 3; ++k) grad.segment<2>(2 * k) = F.area * (P * F.g[std::size_t(k)]);
  if(hessian == nullptr) return value;

  // H = |T| sum_i lambda_i W_i W_i^T, W_i = (M_i g_0, M_i g_1, M_i g_2) for the unit mode M_i
  hessian->setZero();
  auto add_mode = [&](double lambda, const Eigen::Matrix2d& M) {
    if(project && !(lambda > 0)) return; // the projection: negative curvature is dropped
    Eigen::Matrix<double, 6, 1> W;
    for(int k = 0; k < 3; ++k) W.segment<2>(2 * k) = M * F.g[std::size_t(k)];
    hessian->noalias() += (F.area * lambda) * W * W.transpose();
  };
  const std::array<double, 3> h = energy.hessian(s1, s2);
  // scaling modes: eigen-decomposition of [[h0, h1], [h1, h2]]
  {
    const double mean = 0.5 * (h[0] + h[2]), dev = 0.5 * (h[0] - h[2]);
    const double rad = std::sqrt(dev * dev + h[1] * h[1]);
    // the eigenvector (cos a, sin a) of mean + rad, a = atan2(h1, dev) / 2, by the half-angle
    // formulas on their stable side (no trigonometric function: atan2, cos and sin took 13% of
    // the assembly)
    double c = 1, s = 0;
    if(rad > 0) {
      if(dev >= 0) {
        c = std::sqrt(0.5 * (1 + dev / rad));
        s = h[1] / (2 * rad * c);
      } else {
        s = std::copysign(std::sqrt(0.5 * (1 - dev / rad)), h[1]);
        c = h[1] / (2 * rad * s);
      }
    }
    const Eigen::Matrix2d D1 = u1 * v1.transpose(), D2 = u2 * v2.transpose();
    add_mode(mean + rad, c * D1 + s * D2);
    add_mode(mean - rad, -s * D1 + c * D2);
  }
  // flip and twist; (f1 - f2) / (s1 - s2) tends to f11 - f12 as s1 - s2 -> 0 (f is symmetric)
  const double gap = s1 - s2;
  const double flip = gap > 1e-8 * s1 ? (df[0] - df[1]) / gap : h[0] - h[1];
  const double twist = (df[0] + df[1]) / (s1 + s2);
  const Eigen::Matrix2d A = u1 * v2.transpose(), B = u2 * v1.transpose();
  add_mode(flip, (A + B) * M_SQRT1_2);
  add_mode(twist, (A - B) * M_SQRT1_2);
  return value;
}

// The largest t in (0, upper] such that det J(q + s dq) > 0 for all s in [0, t): the first root of
// the quadratic det(D + s dD), D = [q1 - q0, q2 - q0] (J = D P^-1 and det P > 0), or `upper`.
inline double first_degenerate_step(const Face_uv& q, const Face_uv& dq, double upper)
{
  const Eigen::Vector2d a = q[1] - q[0], b = q[2] - q[0];
  const Eigen::Vector2d da = dq[1] - dq[0], db = dq[2] - dq[0];
  auto cross = [](const Eigen::Vector2d& x, const Eigen::Vector2d& y) { return x.x() * y.y() - x.y() * y.x(); };
  const double c0 = cross(a, b);                    // > 0
  const double c1 = cross(a, db) + cross(da, b);
  const double c2 = cross(da, db);
  double t = upper;
  auto consider = [&](double root) {
    if(root > 0 && root < t) t = root;
  };
  if(std::abs(c2) <= 1e-14 * (std::abs(c1) + c0 / upper)) { // linear
    if(c1 < 0) consider(-c0 / c1);
    return t;
  }
  const double disc = c1 * c1 - 4 * c2 * c0;
  if(disc < 0) return t; // no real root: the sign of the determinant never changes
  // the stable pair of roots of c2 t^2 + c1 t + c0
  const double sq = std::sqrt(disc);
  const double w = c1 >= 0 ? -0.5 * (c1 + sq) : -0.5 * (c1 - sq);
  consider(w / c2);
  if(w != 0) consider(c0 / w);
  return t;
}

} // namespace internal
} // namespace Mesh_parameterization
} // namespace CGAL

#endif // CGAL_MESH_PARAMETERIZATION_FREE_BORDER_INTERNAL_FACE_ENERGY_H
