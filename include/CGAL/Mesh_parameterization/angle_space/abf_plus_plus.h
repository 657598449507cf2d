// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_ANGLE_SPACE_ABF_PLUS_PLUS_H
#define CGAL_MESH_PARAMETERIZATION_ANGLE_SPACE_ABF_PLUS_PLUS_H

/// \file abf_plus_plus.h
/// ABF++ (Sheffer, Lévy, Mogilnitsky & Bogomyakov 2005; course ch. 5).

#include <CGAL/Mesh_parameterization/angle_space/internal/angle_system.h>
#include <CGAL/Mesh_parameterization/internal/parallel_chunks.h>

#include <algorithm>
#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace CGAL {
namespace Mesh_parameterization {
namespace internal {

// The Gauss-Newton iteration of ABF++. The Hessian of the Lagrangian in the angles is replaced
// by that of the energy, Lambda = diag(2 w), so that with J1 the triangle constraints and J2
// the vertex rows (planarity and reconstruction, in logarithms: sum log sin(next) - sum log
// sin(prev)), the step solves
//   [Lambda J1^T J2^T] [d alpha ]     [b1]
//   [J1     0    0   ] [d lambda1] = -[b2]
//   [J2     0    0   ] [d lambda2]    [b3]
// Lambda is diagonal and each angle is in one triangle, so J1 Lambda^-1 J1^T is diagonal:
// eliminating d alpha and d lambda1 leaves the symmetric positive definite system
//   (J2 (Lambda^-1 - Lambda^-1 J1^T (J1 Lambda^-1 J1^T)^-1 J1 Lambda^-1) J2^T) d lambda2 = rhs
// of 2 rows per interior vertex (Sheffer et al. 2005, §3.1). It is a sum of one small block
// per face: with D = Lambda^-1 on the face's corners and d its diagonal, J2_t (D - d d^T / sum d)
// J2_t^T. Everything else is per face. The logarithms make the reconstruction rows as well
// scaled as the planarity ones, whatever the valence; the constraint set is the same as with
// products of sines, and so is the solution.
//
// Newton steps near the solution. With logarithms, the curvature of the constraints is
// diagonal in the angles too: d^2 log sin(a) / da^2 = -1 / sin^2 a, so the Hessian of the
// Lagrangian is Lambda = diag(2 w + (lambda_R(next vertex) - lambda_R(previous vertex)) / sin^2 a)
// (lambda_R the multipliers of the reconstruction rows), and the same elimination gives the
// Newton step, which converges quadratically where Gauss-Newton is linear, slow at needles
// (mannequin-devil.off: 33 steps at a rate of 0.6 with diag(2 w)). This Lambda has negative
// entries at needles (200 to 450 corners on camelhead.off and mannequin-devil.off, under 1%),
// and with the multipliers still far off the step may go to a saddle or, having no line search,
// overshoot. So a step is Newton's only
// - once the gradient is below 10 (with 100, mannequin-devil.off diverges),
// - if the inertia of the KKT matrix is that of a minimum (has_minimum_inertia(), told by the
//   solver's count of negative pivots, see `Sparse_solver_traits`; a step solved by conjugate
//   gradients on an earlier factorization is not checked again, the next rule covers it),
// - and until a Newton step makes the gradient larger;
// otherwise it is Gauss-Newton's. The shared open disks then take 1 to 9 steps (mannequin 9
// instead of 33, three_peaks 5 instead of 12, face.obj 5 instead of 7). Clamping the negative
// entries instead (to keep the matrix definite) was tried: it does not converge faster than
// Gauss-Newton, and on mannequin-devil.off not at all in 50 steps.
template <typename TM, typename Solver>
class Abf_plus_plus_iteration
{
public:
  explicit Abf_plus_plus_iteration(Solver s) : solver_(std::move(s))
  {
    if constexpr(requires { solver_.set_symmetric(true); }) solver_.set_symmetric(true);
  }

  std::string solver_name() const { return std::string(solver_.name()); }
  std::size_t system_size() const { return std::size_t(rows_); }
  std::size_t system_nonzeros() const { return std::size_t(A_.nonZeros()); }

  // The pattern of the reduced matrix: the rows of the vertices of each face couple, i.e. a
  // block per vertex and per edge. face_offsets_[18 t + 6 a + 2 b + j] is the offset of the
  // first row of corner a's vertex in the j-th column of corner b's vertex.
  void rows_changed(const Angle_problem<TM>& P)
  {
    rows_ = P.row_count;
    factored_ = false;
    last_step_newton_ = false;
    newton_allowed_ = true;
    // the corners of each vertex, in one flat array (a vector per vertex was 35K allocations on
    // stanford-bunny.obj)
    const std::size_t nv = P.vertex_count();
    std::vector<int> first(nv + 1, 0), corners(P.corner_count());
    for(std::size_t c = 0; c < P.corner_count(); ++c) ++first[std::size_t(P.corner_vertex[c]) + 1];
    for(std::size_t v = 0; v < nv; ++v) first[v + 1] += first[v];
    {
      std::vector<int> next(first.begin(), first.end() - 1);
      for(std::size_t c = 0; c < P.corner_count(); ++c) corners[std::size_t(next[std::size_t(P.corner_vertex[c])]++)] = int(c);
    }
    // the vertices that share a face with v, v included, sorted (row_start grows with the
    // vertex index), for each v with rows, one after the other; those with rows make the rows of
    // each column of v
    std::vector<int> list_start(nv + 1, 0), lists;
    lists.reserve(7 * nv);
    Eigen::Index nonzeros = 0;
    for(std::size_t v = 0; v < nv; ++v) {
      list_start[v] = int(lists.size());
      if(P.rows_of(int(v)) == 0) continue;
      lists.push_back(int(v));
      for(int k = first[v]; k < first[v + 1]; ++k) {
        const std::size_t t = std::size_t(corners[std::size_t(k)]) / 3, i = std::size_t(corners[std::size_t(k)]) % 3;
        lists.push_back(P.corner_vertex[3 * t + (i + 1) % 3]);
        lists.push_back(P.corner_vertex[3 * t + (i + 2) % 3]);
      }
      const auto begin = lists.begin() + list_start[v];
      std::sort(begin, lists.end());
      lists.erase(std::unique(begin, lists.end()), lists.end());
      int column_size = 0;
      for(auto u = begin; u != lists.end(); ++u) column_size += P.rows_of(*u);
      nonzeros += Eigen::Index(P.rows_of(int(v))) * column_size;
    }
    list_start[nv] = int(lists.size());
    // the matrix the solver factors, with this pattern, written in place; its values are
    // rewritten each step (allocating per step costs page faults on large meshes)
    A_.resize(rows_, rows_);
    A_.resizeNonZeros(nonzeros);
    int* outer = A_.outerIndexPtr();
    int* inner = A_.innerIndexPtr();
    outer[0] = 0;
    // face_offsets_ through the offset of each neighbour's rows in a column of v (position_in_column)
    face_offsets_.assign(18 * P.face_count, -1);
    std::vector<int> position_in_column(nv, -1);
    int col = 0;
    for(std::size_t v = 0; v < nv; ++v) {
      const int n = P.rows_of(int(v));
      if(n == 0) continue;
      for(int j = 0; j < n; ++j, ++col) {
        int offset = outer[col];
        for(int l = list_start[v]; l < list_start[v + 1]; ++l) {
          const int u = lists[std::size_t(l)];
          if(j == 0) position_in_column[std::size_t(u)] = offset - outer[col];
          for(int i = 0; i < P.rows_of(u); ++i) inner[offset++] = P.row_start[std::size_t(u)] + i;
        }
        outer[col + 1] = offset;
      }
      for(int k = first[v]; k < first[v + 1]; ++k) { // v is the vertex of corner b of face t
        const std::size_t t = std::size_t(corners[std::size_t(k)]) / 3;
        const int b = corners[std::size_t(k)] % 3;
        for(int a = 0; a < 3; ++a) {
          const int va = P.corner_vertex[3 * t + std::size_t(a)];
          if(P.rows_of(va) == 0) continue;
          for(int j = 0; j < n; ++j)
            face_offsets_[18 * t + std::size_t(6 * a + 2 * b + j)] = outer[P.row_start[v] + j] + position_in_column[std::size_t(va)];
        }
      }
    }
  }

  // The gradient of the Lagrangian at S, and which system the step from S will solve: Newton's
  // when the gradient is below newton_below_gradient (not at the start, where the multipliers
  // are 0 and both systems are the same) and no Newton step has made it larger, else
  // Gauss-Newton's. The gradient does not depend on that choice, so it comes first; the system
  // is assembled by step(), once, and not at all after the last gradient (the one that meets the
  // tolerance: 1 assembly in 7 on stanford-bunny.obj, 15-20 ms).
  double gradient(const Angle_problem<TM>& P, const Angle_state& S)
  {
    const double before = gradient_norm_; // 0 at the start
    const double norm = gradient_at(P, S);
    // a Newton step that made the gradient larger (no line search: far from the solution, the
    // multipliers overshoot): Gauss-Newton from here on, which does not diverge
    if(last_step_newton_ && norm > before) newton_allowed_ = false;
    newton_ = can_count_pivots && newton_allowed_ && before > 0 && norm < newton_below_gradient;
    return norm;
  }

  // the step from the S of the last gradient()
  bool step(const Angle_problem<TM>& P, const Angle_state& S, Angle_state& D)
  {
    assemble_system(P, S);
    Dense_matrix& x = x_;
    x.setZero(rows_, 1);
    if(rows_ > 0 && (!factored_ || !close_to_last_factor(S) || !solve_with_last_factor(A_, x))) {
      alpha_at_factor_ = S.alpha;
      bool ok = factor();
      if(newton_ && !(ok && has_minimum_inertia())) {
        // the Newton model has no minimum on the constraints: a Gauss-Newton step instead
        newton_ = false;
        assemble_system(P, S);
        ok = factor();
      }
      factored_ = ok;
      if(!ok || !solver_.solve(rhs_, x)) return false;
    }
    last_step_newton_ = newton_;
    if(newton_) ++newton_steps_;
    D.alpha.resize(P.corner_count());
    D.tri.resize(P.face_count);
    D.rows.assign(x.data(), x.data() + rows_);
    for(std::size_t t = 0; t < P.face_count; ++t) {
      const Face_rows F(P, S, t, newton_, cot_.data() + 3 * t, inverse_square_sine_.data() + 3 * t);
      std::array<double, 3> y{0., 0., 0.};
      double sum_inv = 0, iy = 0;
      for(int k = 0; k < 3; ++k) {
        for(int r = 0; r < F.count; ++r) y[std::size_t(k)] += F.J[r][k] * x(F.row[r], 0);
        sum_inv += F.inv[k];
        iy += F.inv[k] * y[std::size_t(k)];
      }
      const double d_tri = -(bstar_[t] + iy) / sum_inv;
      D.tri[t] = d_tri;
      for(int k = 0; k < 3; ++k) {
        const std::size_t c = 3 * t + std::size_t(k);
        D.alpha[c] = -(b1_[c] + d_tri + y[std::size_t(k)]) * F.inv[k];
      }
    }
    return true;
  }

  // steps taken as Newton steps (the others are Gauss-Newton)
  std::size_t newton_steps() const { return newton_steps_; }

private:
  static constexpr double newton_below_gradient = 10;
  static constexpr bool can_count_pivots =
    requires(const Solver& s) { { s.negative_pivots() } -> std::convertible_to<std::size_t>; };

  bool factor()
  {
    // A Newton matrix that must have negative eigenvalues (negative_corners_ > negative_faces_,
    // see has_minimum_inertia(): three_peaks.off, mannequin-devil.off) needs a factorization
    // that counts them; otherwise a successful LL^T shows that there are none, as it must.
    if constexpr(requires { solver_.set_inertia_needed(true); })
      solver_.set_inertia_needed(newton_ && negative_corners_ > negative_faces_);
    if constexpr(requires { solver_.refactor(A_); }) return factored_ ? solver_.refactor(A_) : solver_.factor(A_);
    else return solver_.factor(A_);
  }
  // Whether the Hessian of the Lagrangian is positive definite on the tangent space of the
  // constraints, i.e. whether the step goes to a minimum of the Newton model: by the inertia of
  // the whole KKT matrix, which must have as many positive eigenvalues as there are angles.
  // Eliminating the angles and the triangle multipliers splits it into the inertia of Lambda,
  // of minus the face sums of Lambda^-1 and of minus the reduced matrix, so the reduced matrix
  // must have exactly (negative entries of Lambda) - (faces whose sum of Lambda^-1 is negative)
  // negative eigenvalues (0 with Gauss-Newton's Lambda: positive definite).
  bool has_minimum_inertia() const
  {
    if constexpr(can_count_pivots)
      return solver_.negative_pivots() == negative_corners_ - negative_faces_;
    else
      return false;
  }

  // The gradient of the Lagrangian at S; its norm is returned (and kept as gradient_norm_), the
  // angle part is kept in b1_ and the constraint values in constraint_. The sines of the angles
  // are computed here only: the cotangents and 1 / sin^2 of every corner are kept for step()
  // and assemble_system() (they were evaluated up to four times per step; sin, cos and
  // log were 5% of a profile of stanford-bunny.obj's calls).
  double gradient_at(const Angle_problem<TM>& P, const Angle_state& S)
  {
    constraint_.assign(std::size_t(rows_), 0.);
    std::vector<double>& constraint = constraint_;
    b1_.resize(P.corner_count());
    cot_.resize(P.corner_count());
    inverse_square_sine_.resize(P.corner_count());
    double norm2 = 0;
    for(std::size_t t = 0; t < P.face_count; ++t) {
      double log_sin[3];
      for(std::size_t k = 0; k < 3; ++k) {
        const std::size_t c = 3 * t + k;
        const double sine = std::sin(S.alpha[c]);
        cot_[c] = std::cos(S.alpha[c]) / sine;
        inverse_square_sine_[c] = 1. / (sine * sine);
        log_sin[k] = std::log(sine);
      }
      const Face_rows F(P, t, cot_.data() + 3 * t);
      double b2 = -std::numbers::pi;
      for(int k = 0; k < 3; ++k) {
        const std::size_t c = 3 * t + std::size_t(k);
        double g = 2 * P.weight[c] * (S.alpha[c] - P.beta[c]) + S.tri[t];
        for(int r = 0; r < F.count; ++r) g += F.J[r][k] * S.rows[std::size_t(F.row[r])];
        b1_[c] = g;
        b2 += S.alpha[c];
        norm2 += g * g;
      }
      norm2 += b2 * b2;
      // the constraint value: the angle sum, or the log ratio of the sines
      for(int r = 0; r < F.count; ++r) {
        const int k = F.corner[r];
        constraint[std::size_t(F.row[r])] +=
          F.is_reconstruction[r] ? log_sin[(k + 1) % 3] - log_sin[(k + 2) % 3] : S.alpha[3 * t + std::size_t(k)];
      }
    }
    for(std::size_t v = 0; v < P.vertex_count(); ++v) {
      if(P.rows_of(int(v)) == 0) continue;
      constraint[std::size_t(P.row_start[v])] -= P.planarity_target(int(v));
    }
    for(int r = 0; r < rows_; ++r) norm2 += constraint[std::size_t(r)] * constraint[std::size_t(r)];
    gradient_norm_ = std::sqrt(norm2);
    return gradient_norm_;
  }

  // The reduced system of the step from S (Newton's if newton_, else Gauss-Newton's), from the
  // gradient_at() S.
  void assemble_system(const Angle_problem<TM>& P, const Angle_state& S)
  {
    double* values = A_.valuePtr();
    std::fill(values, values + A_.nonZeros(), 0.);
    rhs_.resize(rows_, 1);
    for(int r = 0; r < rows_; ++r) rhs_(r, 0) = constraint_[std::size_t(r)];
    bstar_.resize(P.face_count);
    negative_corners_ = negative_faces_ = 0;
    for(std::size_t t = 0; t < P.face_count; ++t) {
      const Face_rows F(P, S, t, newton_, cot_.data() + 3 * t, inverse_square_sine_.data() + 3 * t);
      double b2 = -std::numbers::pi, sum_inv = 0, bstar = 0;
      for(int k = 0; k < 3; ++k) {
        const std::size_t c = 3 * t + std::size_t(k);
        negative_corners_ += F.inv[k] < 0;
        b2 += S.alpha[c];
        sum_inv += F.inv[k];
        bstar += F.inv[k] * b1_[c];
      }
      negative_faces_ += sum_inv < 0;
      bstar -= b2;
      bstar_[t] = bstar;
      std::array<double, 3> z;
      for(int k = 0; k < 3; ++k) z[std::size_t(k)] = F.inv[k] * (b1_[3 * t + std::size_t(k)] - bstar / sum_inv);
      for(int r = 0; r < F.count; ++r) {
        double jz = 0;
        for(int k = 0; k < 3; ++k) jz += F.J[r][k] * z[std::size_t(k)];
        rhs_(F.row[r], 0) -= jz;
      }
      // J2_t (D - d d^T / sum d) J2_t^T, through JD = J2_t D
      double JD[6][3], Jd[6];
      for(int r = 0; r < F.count; ++r) {
        Jd[r] = 0;
        for(int k = 0; k < 3; ++k) {
          JD[r][k] = F.J[r][k] * F.inv[k];
          Jd[r] += JD[r][k];
        }
      }
      for(int r2 = 0; r2 < F.count; ++r2) {
        const int b = F.corner[r2], j = F.index_in_vertex[r2];
        for(int r1 = 0; r1 < F.count; ++r1) {
          const int a = F.corner[r1], i = F.index_in_vertex[r1];
          const double m = JD[r1][0] * F.J[r2][0] + JD[r1][1] * F.J[r2][1] + JD[r1][2] * F.J[r2][2] - Jd[r1] * Jd[r2] / sum_inv;
          values[face_offsets_[18 * t + std::size_t(6 * a + 2 * b + j)] + i] += m;
        }
      }
    }
  }

  // After the first steps the reduced matrix changes little (the angles hardly move; the
  // multipliers do, and they are not in it): conjugate gradients preconditioned by the last
  // factorization solve the new system in a few triangular solves, instead of a factorization.
  // False if they do not reach the relative residual min(1e-2, |grad L|) within 12 iterations:
  // factor anew. A step solved to 1e-2 far from the solution, and to |grad L| near it, gives
  // the same gradients to 2-3 digits as one solved to 1e-9 (an inexact Newton method, Eisenstat
  // & Walker: the forcing term follows the gradient, which keeps Newton's quadratic rate). With
  // Gauss-Newton steps only, on face.obj (34K faces) that was 2 solves per step instead of 7,
  // and camelhead.off 0.57 s instead of 0.72 s.
  template <typename Matrix>
  bool solve_with_last_factor(const Matrix& M, Dense_matrix& x)
  {
    const double relative_residual = std::min(1e-2, gradient_norm_);
    const double b_norm = rhs_.norm();
    if(b_norm == 0) return true; // x = 0
    Dense_matrix &r = r_, &z = z_, &p = p_, &Mp = Mp_;
    r = rhs_;
    if(!solver_.solve(r, z)) return false;
    p = z;
    double rz = r.col(0).dot(z.col(0));
    for(int k = 0; k < 12; ++k) {
      Mp.noalias() = M * p;
      const double pMp = p.col(0).dot(Mp.col(0));
      if(!(pMp > 0)) return false;
      const double step = rz / pMp;
      x += step * p;
      r -= step * Mp;
      if(r.norm() <= relative_residual * b_norm) return true;
      if(!solver_.solve(r, z)) return false;
      const double rz_next = r.col(0).dot(z.col(0));
      p = z + (rz_next / rz) * p;
      rz = rz_next;
    }
    x.setZero();
    return false;
  }

  // Whether the angles are close enough to those of the last factorization for
  // solve_with_last_factor() to be worth a try: no angle changed by more than 60% since. (The
  // first steps change some angles by 70% to 900%, and conjugate gradients then fail; at 40% to
  // 55% they succeed on some meshes and not on others; later steps change angles by 1% to 12%.)
  bool close_to_last_factor(const Angle_state& S) const
  {
    for(std::size_t c = 0; c < S.alpha.size(); ++c)
      if(std::abs(S.alpha[c] - alpha_at_factor_[c]) > 0.6 * S.alpha[c]) return false;
    return true;
  }

  // The vertex rows that a face's corners enter, with their Jacobian J2_t over the 3 corners:
  // planarity (or convex border) of the vertex of corner k: 1 at k; reconstruction of the
  // vertex of corner k: cot at the next corner, -cot at the previous one.
  struct Face_rows
  {
    int count = 0;
    int row[6], corner[6], index_in_vertex[6];
    bool is_reconstruction[6];
    double J[6][3];
    double inv[3]; // the inverse of Lambda on the corners (second constructor only)

    // cot: the cotangents of the face's 3 angles
    Face_rows(const Angle_problem<TM>& P, std::size_t t, const double* cot)
    {
      for(int k = 0; k < 3; ++k) {
        const int v = P.corner_vertex[3 * t + std::size_t(k)];
        const int n = P.rows_of(v);
        for(int j = 0; j < n; ++j, ++count) {
          row[count] = P.row_start[std::size_t(v)] + j;
          corner[count] = k;
          index_in_vertex[count] = j;
          is_reconstruction[count] = j == 1;
          for(int i = 0; i < 3; ++i) J[count][i] = 0;
          if(j == 0) {
            J[count][k] = 1;
          } else {
            J[count][(k + 1) % 3] = cot[(k + 1) % 3];
            J[count][(k + 2) % 3] = -cot[(k + 2) % 3];
          }
        }
      }
    }

    // and inv, Gauss-Newton's or (newton) Newton's; inverse_square_sine: 1 / sin^2 of the angles
    Face_rows(const Angle_problem<TM>& P, const Angle_state& S, std::size_t t, bool newton, const double* cot,
              const double* inverse_square_sine)
      : Face_rows(P, t, cot)
    {
      // the multiplier of the reconstruction row of the vertex of corner k (0 if it has none)
      auto reconstruction_multiplier = [&](int k) {
        const int v = P.corner_vertex[3 * t + std::size_t(k)];
        return P.rows_of(v) == 2 ? S.rows[std::size_t(P.row_start[std::size_t(v)] + 1)] : 0.;
      };
      for(int k = 0; k < 3; ++k) {
        double h = 2 * P.weight[3 * t + std::size_t(k)];
        if(newton) {
          // corner k is the next corner of vertex k + 2 and the previous one of vertex k + 1;
          // an entry near 0 is kept at 1e-3 of the energy's, with its sign
          const double floor = 1e-3 * h;
          h += (reconstruction_multiplier((k + 1) % 3) - reconstruction_multiplier((k + 2) % 3)) * inverse_square_sine[k];
          if(std::abs(h) < floor) h = h < 0 ? -floor : floor;
        }
        inv[k] = 1. / h;
      }
    }
  };

  Solver solver_;
  bool factored_ = false;
  bool newton_ = false; // the system assembled last is Newton's
  bool last_step_newton_ = false, newton_allowed_ = true;
  std::size_t newton_steps_ = 0;
  std::size_t negative_corners_ = 0, negative_faces_ = 0; // of the Lambda assembled last
  double gradient_norm_ = 0; // of the last gradient(): the tolerance of solve_with_last_factor()
  int rows_ = 0;
  std::vector<int> face_offsets_;
  Sparse_matrix A_;
  std::vector<double> alpha_at_factor_; // the angles of the last factorization
  std::vector<double> b1_, bstar_, constraint_;
  std::vector<double> cot_, inverse_square_sine_; // of each corner, at the S of the last gradient_at()
  Dense_matrix rhs_, x_, r_, z_, p_, Mp_; // kept from step to step: no allocation per step
};

} // namespace internal

/// \ingroup PkgMeshParameterizationAngleSpace
/// Computes the ABF++ parameterization of `tm` (Sheffer, Lévy, Mogilnitsky & Bogomyakov 2005;
/// course ch. 5): the planar corner angles \f$\alpha\f$ closest to the 3D ones,
/// \f$\min \sum w\,(\alpha - \beta)^2\f$ with \f$w = 1/\beta^2\f$ and \f$\beta\f$ the 3D angles
/// scaled at each interior vertex to sum to \f$2\pi\f$, subject to the constraints of course
/// eqs. 5.1–5.3 (each face sums to π, each interior vertex to 2π, and the sine rule closes
/// around each interior vertex), then the uv of these angles by `angles_to_uv()`.
///
/// The constrained minimum is found by Gauss-Newton steps on the Lagrangian (the Hessian of the
/// energy in place of the Lagrangian's), then, near the solution, Newton steps (the Lagrangian's,
/// which is diagonal in the angles too). The angle block and the triangle constraints are
/// eliminated in closed form, so the matrix factored at each step is the symmetric one of the
/// vertex constraints: 2 rows per interior vertex, about the number of faces (the symbolic
/// factorization is done once). The reconstruction constraint is written with logarithms,
/// \f$\sum \log\sin\alpha_{k\oplus 1} = \sum \log\sin\alpha_{k\ominus 1}\f$: the same
/// constraint, better scaled at high valences. A step is Newton's only when the solver can count
/// the negative pivots of its factorization (`Default_solver`, `Eigen_simplicial_ldlt`; with
/// `Cholmod_supernodal_llt` only where the reduced matrix must be positive definite) and they
/// show a minimum; `Angle_space_result::newton_steps` tells how many were. `Default_solver`
/// factors the reduced matrix supernodally where its fill says so, except the Newton matrices
/// that must have negative eigenvalues, whose count only the simplicial \f$ LDL^T \f$ tells
/// (`Default_solver::set_inertia_needed()`). The iteration stops when the
/// norm of the gradient of the Lagrangian is below `tolerance` and the constraint residuals are
/// below a hundredth of it.
///
/// The map has no flipped face when the constraints are met and the angles are in (0, π)
/// (local injectivity); the border is free and may overlap itself unless `convex_border` is
/// set. The `Angle_space_result` gives the iterations, the final gradient norm and the
/// constraint residuals, and says whether the map is valid (`check_validity`).
///
/// \tparam ConcurrencyTag `CGAL::Sequential_tag` (the default) or `CGAL::Parallel_tag`: with the
///   second, the default solver may share its large factorizations among TBB's threads
///   (`Default_symmetric_solver::set_concurrent_subtrees()`); with the first, everything runs on the
///   calling thread
/// \tparam TriangleMesh a model of `Triangle_face_graph`
/// \tparam UvMap a model of `Uv_map`
/// \param tm a connected triangle mesh with at least one border loop (several loops are fine),
///   e.g. a `CGAL::Seam_mesh`; it is not modified
/// \param uv receives the uv of every vertex that has a face
/// \param np optional named parameters among those listed below
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{maximum_iterations} \cgalParamDefault{50 (per round of `convex_border`)} \cgalParamNEnd
///   \cgalParamNBegin{tolerance} \cgalParamDefault{1e-6, on the gradient norm (as the course)} \cgalParamNEnd
///   \cgalParamNBegin{iteration_callback} \cgalParamDescription{called after each step with the
///     gradient norm} \cgalParamNEnd
///   \cgalParamNBegin{angle_weights} \cgalParamDefault{\f$1/\beta^2\f$} \cgalParamNEnd
///   \cgalParamNBegin{convex_border}
///     \cgalParamDescription{constrain the vertices of the longest border loop that would be
///       reflex to an exterior angle of a quarter of the mean one, round after round, until none
///       is reflex (Zayer, Rössl & Seidel 2003: on a disk, a convex border and no flipped face
///       make the map bijective)}
///     \cgalParamDefault{`false`}
///   \cgalParamNEnd
///   \cgalParamNBegin{keep_angles_positive} \cgalParamDefault{`true`: steps are shortened so that
///     every angle stays in (0, π)} \cgalParamNEnd
///   \cgalParamNBegin{corner_angle_map} \cgalParamDescription{receives the solved angles}
///     \cgalParamNEnd
///   \cgalParamNBegin{pins} \cgalParamDefault{as `lscm()`} \cgalParamNEnd
///   \cgalParamNBegin{solver} \cgalParamDefault{`Default_symmetric_solver` (for the steps and
///     for the angles to uv)} \cgalParamNEnd
///   \cgalParamNBegin{check_validity} \cgalParamDefault{`Validity_check::full`} \cgalParamNEnd
///   \cgalParamNBegin{vertex_point_map} \cgalParamDefault{`get(CGAL::vertex_point, tm)`} \cgalParamNEnd
/// \cgalNamedParamsEnd
/// \return an `Angle_space_result`. `Status::Not_converged` when `maximum_iterations` is reached
///   first (the uv of the last angles are written); on failure (the statuses of
///   `check_input_mesh()` with `Topology_requirement::Has_border`, `Status::Non_positive_angle`
///   with `keep_angles_positive(false)`, `Status::Invalid_option`, `Status::Solver_failure`)
///   `uv` is not written.
template <typename ConcurrencyTag = CGAL::Sequential_tag, Triangle_face_graph TriangleMesh, typename UvMap,
          typename NamedParameters = CGAL::parameters::Default_named_parameters>
  requires Uv_map<UvMap, TriangleMesh>
Angle_space_result abf_plus_plus(const TriangleMesh& tm, UvMap uv,
                                 const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  auto solver = choose_parameter(get_parameter(np, internal_np::solver), Default_symmetric_solver{});
  using Solver = std::remove_cv_t<decltype(solver)>;
  static_assert(Sparse_solver_traits<Solver>, "the `solver` named parameter must be a model of Sparse_solver_traits");
  if constexpr(requires { solver.set_concurrent_subtrees(true); })
    solver.set_concurrent_subtrees(internal::runs_in_parallel<ConcurrencyTag>());
  std::optional<internal::Abf_plus_plus_iteration<TriangleMesh, Solver>> iteration(std::in_place, solver);
  return internal::run_angle_method(tm, uv, np, "ABF++", iteration);
}

} // namespace Mesh_parameterization
} // namespace CGAL

#endif
