// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_SPECTRAL_INTERNAL_SHIFT_INVERT_LANCZOS_H
#define CGAL_MESH_PARAMETERIZATION_SPECTRAL_INTERNAL_SHIFT_INVERT_LANCZOS_H

// The smallest eigenpairs of L x = lambda M x, L symmetric positive semi-definite with the
// constant vector as its kernel (a Laplacian of a connected mesh), M diagonal positive (a lumped
// mass): block Lanczos on the operator Op = (L + s M)^-1 M, which is self-adjoint in the
// M-inner product and whose largest eigenvalues theta = 1 / (lambda + s) are the smallest
// lambda, with one factorization of L + s M (s > 0, so that it is positive definite). The basis
// is kept M-orthonormal by full reorthogonalization (twice, Gram-Schmidt in blocks), which also
// gives the projected matrix H = V^T M Op V column block by column block; when the basis is full,
// it is restarted thickly (Stewart's Krylov-Schur restart for the symmetric case, as in Wu &
// Simon's thick-restart Lanczos) on its best Ritz vectors, so that Op V = V H + Q B E^T keeps
// holding: the residual of a Ritz vector is then read from B without an extra solve. A block
// holds each multiple eigenvalue up to its size. The constant, the eigenvector of lambda = 0, is
// known: it is projected out of every vector, which keeps the others from fighting its huge theta.

#include <CGAL/Mesh_parameterization/solvers/eigen_solvers.h>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

namespace CGAL {
namespace Mesh_parameterization {
namespace internal {

struct Lanczos_outcome
{
  enum Verdict { Converged, Not_converged, Solve_failed } verdict = Converged;
  Eigen::VectorXd eigenvalues; // k, ascending, the first one 0
  Dense_matrix eigenvectors;   // n x k, M-orthonormal, the first one constant
  std::size_t block_steps = 0, solves = 0, restarts = 0;
  Eigen::Index block_size = 0, basis_size = 0;
};

// The number of vectors of a block and of the basis for k eigenpairs of a problem of size n.
// Six at least: a round sphere's eigenvalue l(l+1) has multiplicity 2l + 1, which a mesh with
// icosahedral symmetry splits into groups of at most five.
inline Eigen::Index lanczos_block_size(Eigen::Index k) { return std::clamp<Eigen::Index>(k / 3, 6, 16); }
inline Eigen::Index lanczos_basis_size(Eigen::Index k, Eigen::Index b) { return std::max(2 * k + 2 * b, k + 4 * b); }

// A reproducible pseudo-random vector in [-0.5, 0.5) (splitmix64: the same numbers everywhere).
inline void fill_pseudo_random(Eigen::Ref<Eigen::VectorXd> x, std::uint64_t& state)
{
  for(Eigen::Index i = 0; i < x.size(); ++i) {
    std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    x(i) = double(z >> 11) * 0x1.0p-53 - 0.5;
  }
}

// The k smallest eigenpairs, the constant one first. `solver` holds the factorization of
// L + s M. tolerance: a Ritz pair (theta, y) of Op is accepted when |Op y - theta y|_M <=
// tolerance * theta. At most `max_block_steps` applications of Op to a block.
template <typename Solver>
Lanczos_outcome shift_invert_lanczos(const Eigen::VectorXd& mass, double s, Eigen::Index k, Solver& solver,
                                     double tolerance, std::size_t max_block_steps)
{
  Lanczos_outcome out;
  const Eigen::Index n = mass.size();
  const Eigen::Index wanted = k - 1; // besides the constant
  const Eigen::Index b = std::min(lanczos_block_size(k), n - 1);
  const Eigen::Index m_max = std::min(lanczos_basis_size(k, b), n - 1);
  out.block_size = b;
  out.basis_size = m_max;
  const Eigen::VectorXd constant = Eigen::VectorXd::Constant(n, 1. / std::sqrt(mass.sum()));
  Dense_matrix V(n, m_max);          // the M-orthonormal basis, columns [0, m)
  Dense_matrix H = Dense_matrix::Zero(m_max, m_max);
  Eigen::Index m = 0, last = 0;      // the last block, [last, last + b), is the one Op is applied to next
  std::uint64_t seed = 1;

  // M-orthonormalizes the columns of W against the constant, V[:, 0:m) and one another; C
  // receives the coefficients on V (m x b), B those on the new columns (b x b, upper
  // triangular). A column that was (numerically) in the span is replaced by a random one, with
  // a zero column in B: Op V = V H + Q B E^T still holds.
  auto orthonormalize = [&](Dense_matrix& W, Dense_matrix& C, Dense_matrix& B) {
    const Eigen::Index c = W.cols();
    C = Dense_matrix::Zero(m, c);
    B = Dense_matrix::Zero(c, c);
    Eigen::VectorXd before(c); // the norms before any projection, against which a column is judged lost
    for(Eigen::Index j = 0; j < c; ++j) before(j) = std::sqrt(W.col(j).dot(mass.cwiseProduct(W.col(j))));
    for(int pass = 0; pass < 2; ++pass) {
      W -= constant * (constant.transpose() * mass.asDiagonal() * W);
      if(m > 0) {
        const Dense_matrix D = V.leftCols(m).transpose() * (mass.asDiagonal() * W);
        W.noalias() -= V.leftCols(m) * D;
        C += D;
      }
    }
    for(Eigen::Index j = 0; j < c; ++j) {
      for(int attempt = 0;; ++attempt) {
        for(int pass = 0; pass < 2; ++pass)
          for(Eigen::Index i = 0; i < j; ++i) {
            const double d = W.col(i).dot(mass.cwiseProduct(W.col(j)));
            W.col(j) -= d * W.col(i);
            if(attempt == 0) B(i, j) += d;
          }
        const double norm = std::sqrt(W.col(j).dot(mass.cwiseProduct(W.col(j))));
        if(attempt == 0 && norm > 1e-13 * before(j) && norm > 0) {
          B(j, j) = norm;
          W.col(j) /= norm;
          break;
        }
        if(attempt > 0 && norm > 0.5) { // a random vector mostly outside the span
          W.col(j) /= norm;
          break;
        }
        // replace it by a random vector, made M-orthogonal to the rest twice
        if(attempt == 0) B.col(j).setZero();
        fill_pseudo_random(W.col(j), seed);
        W.col(j) /= std::sqrt(W.col(j).dot(mass.cwiseProduct(W.col(j))));
        for(int pass = 0; pass < 2; ++pass) {
          W.col(j) -= constant * constant.dot(mass.cwiseProduct(W.col(j)));
          if(m > 0) W.col(j) -= V.leftCols(m) * (V.leftCols(m).transpose() * mass.cwiseProduct(W.col(j)));
        }
        if(attempt > 8) return false;
      }
    }
    return true;
  };

  Dense_matrix W(n, b), C, B, X;
  for(Eigen::Index j = 0; j < b; ++j) fill_pseudo_random(W.col(j), seed);
  if(!orthonormalize(W, C, B)) return out.verdict = Lanczos_outcome::Solve_failed, out;
  V.leftCols(b) = W;
  m = b;
  Eigen::SelfAdjointEigenSolver<Dense_matrix> ritz;
  Eigen::VectorXd theta;
  Dense_matrix S;
  for(;;) {
    // Op applied to the last block
    const Dense_matrix rhs = mass.asDiagonal() * V.middleCols(last, b);
    if(!solver.solve(rhs, X) || !X.allFinite()) return out.verdict = Lanczos_outcome::Solve_failed, out;
    ++out.block_steps;
    out.solves += std::size_t(b);
    W = X;
    if(!orthonormalize(W, C, B)) return out.verdict = Lanczos_outcome::Solve_failed, out;
    H.block(0, last, m, b) = C;
    H.block(last, 0, b, m) = C.transpose();
    // Rayleigh-Ritz on the m vectors; the largest theta are the smallest lambda
    ritz.compute(H.topLeftCorner(m, m));
    theta = ritz.eigenvalues().reverse();
    S = ritz.eigenvectors().rowwise().reverse();
    const Eigen::Index found = std::min(wanted, m);
    bool converged = found == wanted;
    for(Eigen::Index i = 0; i < found && converged; ++i)
      converged = (B * S.block(last, i, b, 1)).norm() <= tolerance * theta(i);
    const bool stop = converged || out.block_steps >= max_block_steps;
    if(stop) {
      out.verdict = converged ? Lanczos_outcome::Converged : Lanczos_outcome::Not_converged;
      out.eigenvalues.resize(k);
      out.eigenvectors.resize(n, k);
      out.eigenvalues(0) = 0;
      out.eigenvectors.col(0) = constant;
      for(Eigen::Index i = 0; i < found; ++i) {
        out.eigenvalues(i + 1) = 1. / theta(i) - s;
        out.eigenvectors.col(i + 1) = V.leftCols(m) * S.col(i);
      }
      for(Eigen::Index i = found; i < wanted; ++i) { // only when not converged with a tiny basis
        out.eigenvalues(i + 1) = std::numeric_limits<double>::quiet_NaN();
        out.eigenvectors.col(i + 1).setZero();
      }
      return out;
    }
    if(m + b <= m_max) {
      V.middleCols(m, b) = W;
      last = m;
      m += b;
      continue;
    }
    // thick restart on the `keep` best Ritz vectors: Op Y = Y Theta + W B E^T S
    const Eigen::Index keep = std::min(m_max - b, wanted + b);
    const Dense_matrix Y = V.leftCols(m) * S.leftCols(keep);
    V.leftCols(keep) = Y;
    H.setZero();
    H.topLeftCorner(keep, keep) = theta.head(keep).asDiagonal();
    V.middleCols(keep, b) = W;
    last = keep;
    m = keep + b;
    ++out.restarts;
  }
}

} // namespace internal
} // namespace Mesh_parameterization
} // namespace CGAL

#endif // CGAL_MESH_PARAMETERIZATION_SPECTRAL_INTERNAL_SHIFT_INVERT_LANCZOS_H
