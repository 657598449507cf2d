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

// The frame of the reference triangle (0, 0), (x1, 0), (x2, y2), x1 > 0 and y2 > 0.
inline void set_face_frame(double x1, double x2, double y2, Face_frame& F)
{
  // J = [q1 - q0, q2 - q0] P^-1 with P = [[x1, x2], [0, y2]]: g_1, g_2 are the rows of P^-1
  F.g[1] = Eigen::Vector2d(1 / x1, -x2 / (x1 * y2));
  F.g[2] = Eigen::Vector2d(0, 1 / y2);
  F.g[0] = -F.g[1] - F.g[2];
  F.area = 0.5 * x1 * y2;
}

// false for a face of zero 3D area
inline bool make_face_frame(const std::array<double, 3>& p0, const std::array<double, 3>& p1,
                            const std::array<double, 3>& p2, Face_frame& F)
{
  double x1, x2, y2;
  if(!local_frame(p0, p1, p2, x1, x2, y2)) return false;
  set_face_frame(x1, x2, y2, F);
  return true;
}

using Face_uv = std::array<Eigen::Vector2d, 3>;

inline Eigen::Matrix2d face_jacobian_matrix(const Face_frame& F, const Face_uv& q)
{
  // written out: Eigen's sum of three outer products was a call of its own, 3% of the assembly;
  // from the edge vectors (g_0 = -g_1 - g_2), not the corners: a face far smaller than its
  // distance to the origin (a strongly compressed start) keeps its shape instead of cancelling
  Eigen::Matrix2d J;
  for(int a = 0; a < 2; ++a) {
    const double d1 = q[1][a] - q[0][a], d2 = q[2][a] - q[0][a];
    for(int c = 0; c < 2; ++c) J(a, c) = d1 * F.g[1][c] + d2 * F.g[2][c];
  }
  return J;
}

// Singular values of J with det J > 0 (s1 >= s2 > 0), from its conformal and anticonformal
// parts: J = q R + r S with R = [[ct, -st], [st, ct]] a rotation and S = [[cg, sg], [sg, -cg]] a
// reflection, s1 = q + r, s2 = q - r. With J = U diag(s1, s2) V^T and u_i, v_i the columns of
// U and V: R = U V^T = u1 v1^T + u2 v2^T and S = U diag(1, -1) V^T = u1 v1^T - u2 v2^T, which is
// all the derivatives below need of U and V (no angle, no trigonometric function).
struct Rotation_svd
{
  double s1, s2;
  double ct, st; // R
  double cg, sg; // S (1, 0 for a conformal J, where any reflection will do)
};

inline Rotation_svd rotation_svd(const Eigen::Matrix2d& J)
{
  const double e = 0.5 * (J(0, 0) + J(1, 1)), f = 0.5 * (J(1, 0) - J(0, 1));
  const double g = 0.5 * (J(0, 0) - J(1, 1)), h = 0.5 * (J(1, 0) + J(0, 1));
  const double q = std::sqrt(e * e + f * f), r = std::sqrt(g * g + h * h); // q > r: det J = q^2 - r^2 > 0
  const double inverse_q = 1 / q, inverse_r = r > 0 ? 1 / r : 0.;
  // s2 = det J / s1 rather than q - r, which cancels to 0 or below on a sliver (s2 / s1 near the
  // round-off) whose det J is still positive: the energies then stay finite wherever the face is
  // counterclockwise
  return {q + r, J.determinant() / (q + r), e * inverse_q, f * inverse_q, r > 0 ? g * inverse_r : 1., h * inverse_r};
}

// |T| f of a face; +infinity when its uv triangle is degenerate or flipped, so that no line
// search accepts such a step (for the energies without a barrier too).
template <typename Energy>
double face_energy(const Energy& energy, const Face_frame& F, const Face_uv& q)
{
  const Eigen::Matrix2d J = face_jacobian_matrix(F, q);
  if(!(J.determinant() > 0)) return std::numeric_limits<double>::infinity();
  const auto s = singular_values_2x2(J);
  const double v = F.area * energy.value(s[0], J.determinant() / s[0]); // s2 as in rotation_svd()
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
  const std::array<double, 2> df = energy.gradient(s1, s2);
  // The unit modes of the text above, from R and S: D1 = u1 v1^T = (R + S) / 2 and D2 = u2 v2^T
  // = (R - S) / 2 (the scaling directions), flip U [[0, 1], [1, 0]] V^T / sqrt 2 = [[-sg, cg], [cg, sg]] / sqrt 2,
  // twist U [[0, 1], [-1, 0]] V^T / sqrt 2 = [[st, ct], [-ct, st]] / sqrt 2. Each mode M acts on the
  // uv unknowns through W_M = (M g_0, M g_1, M g_2): the derivative of J along W_M's coordinates is M.
  const double ct = svd.ct, st = svd.st, cg = svd.cg, sg = svd.sg;
  using Mode = std::array<double, 4>; // M(0, 0), M(1, 0), M(0, 1), M(1, 1)
  const Mode D1{0.5 * (ct + cg), 0.5 * (st + sg), 0.5 * (sg - st), 0.5 * (ct - cg)};
  const Mode D2{0.5 * (ct - cg), 0.5 * (st - sg), -0.5 * (st + sg), 0.5 * (ct + cg)};
  auto apply = [&F](const Mode& M, double w[6]) {
    for(int k = 0; k < 3; ++k) {
      const Eigen::Vector2d& gk = F.g[std::size_t(k)];
      w[2 * k] = M[0] * gk.x() + M[2] * gk.y();
      w[2 * k + 1] = M[1] * gk.x() + M[3] * gk.y();
    }
  };
  double w1[6], w2[6];
  apply(D1, w1);
  apply(D2, w2);
  // dE/dq = |T| (df/dJ) : W, df/dJ = f1 D1 + f2 D2
  for(int i = 0; i < 6; ++i) grad[i] = F.area * (df[0] * w1[i] + df[1] * w2[i]);
  if(hessian == nullptr) return value;

  // H = |T| (sum over the scaling plane of K_ab W_a W_b^T + flip W_f W_f^T + twist W_t W_t^T), K
  // the 2x2 Hessian of f in (s1, s2); projected: K and the two eigenvalues clamped to positive
  // semidefinite (negative curvature dropped)
  const std::array<double, 3> h = energy.hessian(s1, s2);
  double k11 = h[0], k12 = h[1], k22 = h[2];
  if(project) {
    const double mean = 0.5 * (k11 + k22), dev = 0.5 * (k11 - k22);
    const double rad = std::sqrt(dev * dev + k12 * k12), upper = mean + rad, lower = mean - rad;
    if(!(upper > 0)) {
      k11 = k12 = k22 = 0;
    } else if(!(lower >= 0)) { // upper v v^T, v v^T = (K - lower Id) / (upper - lower)
      const double c = upper / (2 * rad);
      k11 = c * (k11 - lower);
      k12 = c * k12;
      k22 = c * (k22 - lower);
    }
  }
  // flip and twist; (f1 - f2) / (s1 - s2) tends to f11 - f12 as s1 - s2 -> 0 (f is symmetric)
  const double gap = s1 - s2;
  double flip = gap > 1e-8 * s1 ? (df[0] - df[1]) / gap : h[0] - h[1];
  double twist = (df[0] + df[1]) / (s1 + s2);
  if(project) {
    if(!(flip > 0)) flip = 0;
    if(!(twist > 0)) twist = 0;
  }
  const Mode Flip{-M_SQRT1_2 * sg, M_SQRT1_2 * cg, M_SQRT1_2 * cg, M_SQRT1_2 * sg};
  const Mode Twist{M_SQRT1_2 * st, -M_SQRT1_2 * ct, M_SQRT1_2 * ct, M_SQRT1_2 * st};
  double wf[6], wt[6];
  apply(Flip, wf);
  apply(Twist, wt);
  // a_i = |T| (K W)_1, b_i = |T| (K W)_2, and so on: each entry is then four products
  double a[6], b[6], cf[6], ctw[6];
  for(int i = 0; i < 6; ++i) {
    a[i] = F.area * (k11 * w1[i] + k12 * w2[i]);
    b[i] = F.area * (k12 * w1[i] + k22 * w2[i]);
    cf[i] = F.area * flip * wf[i];
    ctw[i] = F.area * twist * wt[i];
  }
  Eigen::Matrix<double, 6, 6>& H = *hessian;
  for(int j = 0; j < 6; ++j)
    for(int i = j; i < 6; ++i) {
      const double v = a[i] * w1[j] + b[i] * w2[j] + cf[i] * wf[j] + ctw[i] * wt[j];
      H(i, j) = v;
      H(j, i) = v;
    }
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
