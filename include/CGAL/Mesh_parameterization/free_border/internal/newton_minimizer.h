// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_FREE_BORDER_INTERNAL_NEWTON_MINIMIZER_H
#define CGAL_MESH_PARAMETERIZATION_FREE_BORDER_INTERNAL_NEWTON_MINIMIZER_H

// The projected Newton method of minimize_distortion() (Teran et al. 2005; Smith & Schaefer
// 2015 for parameterization): per-face Hessians projected to positive semidefinite
// (face_energy.h) summed into one sparse matrix over all uv, whose pattern, built once, is the
// mesh's; the symbolic factorization is kept and only the numeric one redone each iteration.
// The line search starts below the first step at which a face degenerates (and, with the border
// barrier, at which the border would touch itself), so that every iterate is locally injective
// and, with the barrier, has a simple border.

#include <CGAL/Mesh_parameterization/concepts.h>
#include <CGAL/Mesh_parameterization/free_border/internal/border_barrier.h>
#include <CGAL/Mesh_parameterization/free_border/internal/constraint_terms.h>
#include <CGAL/Mesh_parameterization/free_border/internal/distortion_problem.h>
#include <CGAL/Mesh_parameterization/solvers/default_solver.h>

#include <Eigen/Core>
#include <Eigen/SparseCore>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

namespace CGAL {
namespace Mesh_parameterization {
namespace internal {

// The 2n x 2n pattern: column 2i + a holds the rows 2j, 2j + 1 of i and of its neighbours j, in
// increasing order, so the block (j, i) of a face is at four known offsets.
struct Newton_pattern
{
  Sparse_matrix H;                          // the matrix; its values are overwritten each iteration
  std::vector<std::array<int, 9>> blocks;   // per face: offset of (2 c_p, 2 c_q) for p, q in 0..2
  std::vector<int> column_length;           // per vertex: rows in each of its two columns
  std::vector<int> diagonal;                // per vertex: offset of (2i, 2i)

  void build(const Distortion_problem& P)
  {
    const std::size_t n = P.vertices;
    // the vertices of each vertex's column, itself and its neighbours, sorted (CSR)
    std::vector<int> row_start(n + 1, 0), rows, ring;
    rows.reserve(8 * n);
    for(std::size_t i = 0; i < n; ++i) {
      ring.assign(1, int(i));
      for(int k = P.vertex_face_offsets[i]; k < P.vertex_face_offsets[i + 1]; ++k)
        for(int c : P.triangles[std::size_t(P.vertex_faces[std::size_t(k)])]) ring.push_back(c);
      std::sort(ring.begin(), ring.end());
      rows.insert(rows.end(), ring.begin(), std::unique(ring.begin(), ring.end()));
      row_start[i + 1] = int(rows.size());
    }
    // column 2i + a: the rows 2j, 2j + 1 of each j of vertex i's list; both columns of i alike
    const std::size_t nnz = 4 * rows.size();
    H.resize(Eigen::Index(2 * n), Eigen::Index(2 * n));
    H.resizeNonZeros(Eigen::Index(nnz));
    int* outer = H.outerIndexPtr();
    int* inner = H.innerIndexPtr();
    column_length.assign(n, 0);
    diagonal.assign(n, 0);
    std::vector<int> first(n, 0); // offset of column 2i
    int o = 0;
    outer[0] = 0;
    for(std::size_t i = 0; i < n; ++i) {
      column_length[i] = 2 * (row_start[i + 1] - row_start[i]);
      first[i] = o;
      for(int a = 0; a < 2; ++a) {
        for(int k = row_start[i]; k < row_start[i + 1]; ++k) {
          if(a == 0 && rows[std::size_t(k)] == int(i)) diagonal[i] = o;
          inner[o++] = 2 * rows[std::size_t(k)];
          inner[o++] = 2 * rows[std::size_t(k)] + 1;
        }
        outer[2 * i + std::size_t(a) + 1] = o;
      }
    }
    std::fill(H.valuePtr(), H.valuePtr() + nnz, 0.);
    auto offset_of = [&](int row_vertex, int col_vertex) {
      const auto begin = rows.begin() + row_start[std::size_t(col_vertex)], end = rows.begin() + row_start[std::size_t(col_vertex) + 1];
      return first[std::size_t(col_vertex)] + 2 * int(std::lower_bound(begin, end, row_vertex) - begin);
    };
    blocks.resize(P.triangles.size());
    for(std::size_t f = 0; f < P.triangles.size(); ++f)
      for(int p = 0; p < 3; ++p)
        for(int q = 0; q < 3; ++q)
          blocks[f][std::size_t(3 * p + q)] = offset_of(P.triangles[f][std::size_t(p)], P.triangles[f][std::size_t(q)]);
  }

  // adds the 2x2 block B at (row vertex of corner p, column vertex of corner q) of face f to
  // `values`, laid out as those of H
  void add_block(double* values, std::size_t f, int p, int q, int column_vertex, const Eigen::Matrix2d& B) const
  {
    const int o = blocks[f][std::size_t(3 * p + q)], L = column_length[std::size_t(column_vertex)];
    values[o] += B(0, 0);
    values[o + 1] += B(1, 0);
    values[o + L] += B(0, 1);
    values[o + L + 1] += B(1, 1);
  }
};

// Adds the gradient and projected Hessian of the faces [f0, f1) to g and to `values` (laid out
// as those of H); returns their energy (+infinity, and stops, at a flipped face).
template <typename Energy>
double add_face_terms(const Energy& energy, const Distortion_problem& P, const Eigen::VectorXd& x, std::size_t f0,
                      std::size_t f1, const Newton_pattern& pattern, Eigen::VectorXd& g, double* values)
{
  double e = 0;
  Eigen::Matrix<double, 6, 1> fg;
  Eigen::Matrix<double, 6, 6> fh;
  for(std::size_t f = f0; f < f1; ++f) {
    const auto& t = P.triangles[f];
    e += face_energy_derivatives(energy, P.frames[f], face_uv(x, t), fg, &fh);
    if(!std::isfinite(e)) return e;
    for(int p = 0; p < 3; ++p) {
      g.segment<2>(2 * t[std::size_t(p)]) += fg.segment<2>(2 * p);
      for(int q = 0; q < 3; ++q) pattern.add_block(values, f, p, q, t[std::size_t(q)], fh.block<2, 2>(2 * p, 2 * q));
    }
  }
  return e;
}

// What the chunks after the first add into while the faces are assembled in `chunks` chunks
// (parallel_chunks.h): a gradient and the values of H each, added to g and H afterwards.
struct Newton_chunk_buffers
{
  std::vector<Eigen::VectorXd> gradients;
  std::vector<std::vector<double>> values;
};

// Fills g and H with the gradient and projected Hessian of the total energy sum |T| f (not
// divided by the area), the faces cut into `chunks` chunks; returns the energy (+infinity if a
// face is flipped).
template <typename Energy>
double assemble_newton_system(const Energy& energy, const Distortion_problem& P, const Eigen::VectorXd& x,
                              Eigen::VectorXd& g, Newton_pattern& pattern, std::size_t chunks = 1,
                              Newton_chunk_buffers* buffers = nullptr)
{
  const std::size_t nnz = std::size_t(pattern.H.nonZeros());
  double* H_values = pattern.H.valuePtr();
  if(chunks <= 1 || buffers == nullptr) {
    g.setZero(x.size());
    std::fill(H_values, H_values + nnz, 0.);
    return add_face_terms(energy, P, x, 0, P.triangles.size(), pattern, g, H_values);
  }
  buffers->gradients.resize(chunks - 1);
  buffers->values.resize(chunks - 1);
  const double total = sum_over_chunks(P.triangles.size(), chunks, [&](std::size_t c, std::size_t f0, std::size_t f1) {
    // each chunk clears what it adds into, concurrently
    Eigen::VectorXd& gc = c == 0 ? g : buffers->gradients[c - 1];
    double* vc = c == 0 ? H_values : (buffers->values[c - 1].resize(nnz), buffers->values[c - 1].data());
    gc.setZero(x.size());
    std::fill(vc, vc + nnz, 0.);
    return add_face_terms(energy, P, x, f0, f1, pattern, gc, vc);
  });
  if(!std::isfinite(total)) return std::numeric_limits<double>::infinity();
  for_each_chunk(nnz, chunks, [&](std::size_t, std::size_t i0, std::size_t i1) {
    for(const std::vector<double>& vc : buffers->values)
      for(std::size_t i = i0; i < i1; ++i) H_values[i] += vc[i];
  });
  for(const Eigen::VectorXd& gc : buffers->gradients) g += gc;
  return total;
}

// sum |T| f over the faces, in `chunks` chunks (+infinity if a face is flipped)
template <typename Energy>
double total_face_energy(const Energy& energy, const Distortion_problem& P, const Eigen::VectorXd& x,
                         std::size_t chunks)
{
  const double total = sum_over_chunks(P.triangles.size(), chunks, [&](std::size_t, std::size_t f0, std::size_t f1) {
    double e = 0;
    for(std::size_t f = f0; f < f1 && std::isfinite(e); ++f) e += face_energy(energy, P.frames[f], face_uv(x, P.triangles[f]));
    return e;
  });
  return std::isfinite(total) ? total : std::numeric_limits<double>::infinity();
}

// the solve of the conjugate gradient's preconditioner: in single precision where the solver
// can (Default_solver with a supernodal factor), since it only needs to be close
template <typename Solver>
bool precondition(Solver& solver, const Dense_matrix& r, Dense_matrix& z)
{
  if constexpr(requires { solver.solve_in_single_precision(r, z); }) return solver.solve_in_single_precision(r, z);
  else return solver.solve(r, z);
}

// y = H x for the symmetric H, computed as H^T x: each entry of y the dot product of a column of
// H with x, the columns in `chunks` chunks; returns x . y
inline double symmetric_product(const Sparse_matrix& H, const Dense_matrix& x, Dense_matrix& y, std::size_t chunks)
{
  y.resize(H.rows(), 1);
  const int* outer = H.outerIndexPtr();
  const int* inner = H.innerIndexPtr();
  const double* values = H.valuePtr();
  const double* xs = x.data();
  double* ys = y.data();
  return sum_over_chunks(std::size_t(H.cols()), chunks, [&](std::size_t, std::size_t j0, std::size_t j1) {
    double xy = 0;
    for(std::size_t j = j0; j < j1; ++j) {
      double sum = 0;
      for(int p = outer[j]; p < outer[j + 1]; ++p) sum += values[p] * xs[inner[p]];
      ys[j] = sum;
      xy += xs[j] * sum;
    }
    return xy;
  });
}

// Solves H x = -g by the conjugate gradient preconditioned by the factorization the solver
// holds (of an earlier H); false when the relative residual is still above `tolerance` after
// `maximum_iterations`.
// The products by H and the vector operations in `chunks` chunks, each loop over the vectors
// fused with the dot product that follows it (1-2% off the 74K L2 stretch minimization,
// results.md).
template <typename Solver>
bool preconditioned_cg(const Sparse_matrix& H, const Eigen::VectorXd& g, Solver& solver, Eigen::VectorXd& x,
                       double tolerance, int maximum_iterations, std::size_t chunks = 1)
{
  const std::size_t n = std::size_t(g.size());
  Dense_matrix r = -g, z, Hp;
  x.setZero(g.size());
  const double g_norm = g.norm(), target = tolerance * g_norm;
  if(!precondition(solver, r, z)) return false;
  Dense_matrix p = z;
  double* xs = x.data();
  double* rs = r.data();
  double* ps = p.data();
  auto dot_r_z = [&] {
    const double* zs = z.data();
    return sum_over_chunks(n, chunks, [&](std::size_t, std::size_t i0, std::size_t i1) {
      double sum = 0;
      for(std::size_t i = i0; i < i1; ++i) sum += rs[i] * zs[i];
      return sum;
    });
  };
  double rz = dot_r_z();
  for(int k = 0; k < maximum_iterations; ++k) {
    const double pHp = symmetric_product(H, p, Hp, chunks);
    if(!(pHp > 0)) return false;
    const double alpha = rz / pHp;
    const double* hps = Hp.data();
    const double residual = std::sqrt(sum_over_chunks(n, chunks, [&](std::size_t, std::size_t i0, std::size_t i1) {
      double sum = 0;
      for(std::size_t i = i0; i < i1; ++i) {
        xs[i] += alpha * ps[i];
        rs[i] -= alpha * hps[i];
        sum += rs[i] * rs[i];
      }
      return sum;
    }));
    if(residual <= target) return x.allFinite();
    // converging too slowly to make it in time: give up early, a factorization is cheaper
    if(k >= 2 && residual > std::pow(tolerance, double(k + 1) / maximum_iterations) * g_norm) return false;
    if(!precondition(solver, r, z)) return false;
    const double rz_next = dot_r_z(), beta = rz_next / rz;
    const double* zs = z.data();
    for_each_chunk(n, chunks, [&](std::size_t, std::size_t i0, std::size_t i1) {
      for(std::size_t i = i0; i < i1; ++i) ps[i] = zs[i] + beta * ps[i];
    });
    rz = rz_next;
  }
  return false;
}

// The soft constraint terms' gradient and Hessian added to g and H (the Hessian of a point in
// a face couples the corners of that face only, which the pattern has), and the gradient of
// the pinned unknowns cleared: the step is restricted to the free ones.
inline void add_constraint_derivatives(const Constraint_terms& C, const Eigen::VectorXd& x, Eigen::VectorXd& g,
                                       Newton_pattern& pattern)
{
  C.add_gradient(x, g);
  double* values = pattern.H.valuePtr();
  for(const Constraint_terms::Soft& s : C.soft) {
    if(s.count == 1) {
      const int v = s.vertex[0], o = pattern.diagonal[std::size_t(v)], L = pattern.column_length[std::size_t(v)];
      values[o] += 2 * s.weight;
      values[o + L + 1] += 2 * s.weight;
      continue;
    }
    for(int p = 0; p < 3; ++p)
      for(int q = 0; q < 3; ++q) {
        const double w = 2 * s.weight * s.coefficient[std::size_t(p)] * s.coefficient[std::size_t(q)];
        pattern.add_block(values, std::size_t(s.face), p, q, s.vertex[std::size_t(q)], w * Eigen::Matrix2d::Identity());
      }
  }
  if(C.has_pins)
    for(std::size_t i = 0; i < C.pinned.size(); ++i)
      if(C.pinned[i]) g.segment<2>(2 * Eigen::Index(i)).setZero();
}

// The rows and columns of the pinned unknowns of H replaced by those of `diagonal` times the
// identity: the unknowns taken out of the system without changing its pattern (whose analysis
// is kept), the step on them zero since their gradient is.
inline void hold_pinned_unknowns(const std::vector<char>& pinned, Sparse_matrix& H, double diagonal)
{
  const int* outer = H.outerIndexPtr();
  const int* inner = H.innerIndexPtr();
  double* values = H.valuePtr();
  for(Eigen::Index j = 0; j < H.cols(); ++j) {
    const bool column_pinned = pinned[std::size_t(j / 2)] != 0;
    for(int p = outer[j]; p < outer[j + 1]; ++p)
      if(column_pinned || pinned[std::size_t(inner[p] / 2)]) values[p] = inner[p] == j ? diagonal : 0.;
  }
}

// The Newton matrices' pattern and the solver that factors them. prepare() builds the pattern
// and, when the solver can (`analyze()`, as Default_solver), has it analyzed: the ordering and
// the symbolic factorization, which take longer than the numeric one on large meshes
// (results.md).
// minimize_distortion() prepares it while the mean-value start is computed.
template <typename Solver>
struct Newton_system
{
  Newton_pattern pattern;
  Solver solver;
  bool analyzed = false; // whether the solver holds an analysis of pattern.H

  void prepare(const Distortion_problem& P, bool parallel)
  {
    if constexpr(requires { solver.set_symmetric(true); }) solver.set_symmetric(true);
    // the u and v of a vertex share their pattern: the ordering is computed on the vertices
    if constexpr(requires { solver.set_block_size(2); }) solver.set_block_size(2);
    // the factorizations follow the concurrency tag too
    if constexpr(requires { solver.set_concurrent_subtrees(parallel); }) solver.set_concurrent_subtrees(parallel);
    pattern.build(P);
    if constexpr(requires { solver.analyze(pattern.H); solver.refactor(pattern.H); })
      analyzed = solver.analyze(pattern.H);
  }
};

// The minimization with a system prepared for P (and options.parallel); it may be used again
// for another minimization on P.
template <typename Energy, typename Solver>
Minimization_outcome newton_minimize(const Energy& energy, const Distortion_problem& P, Eigen::VectorXd& x,
                                     const Minimization_options& options, Newton_system<Solver>& system)
{
  Minimization_outcome out;
  Newton_pattern& pattern = system.pattern;
  Solver& solver = system.solver;
  const std::size_t n = P.vertices;

  Border_barrier barrier;
  const bool use_barrier = options.border_barrier && !P.border_loops.empty();
  const Constraint_terms* constraints =
    options.constraints != nullptr && !options.constraints->empty() ? options.constraints : nullptr;
  // hard points in faces: each step by the Schur complement, which the conjugate gradient on an
  // earlier factorization does not keep on the rows, so every step factors
  const bool hard_rows = constraints != nullptr && !constraints->hard.entries.empty();
  if(use_barrier) init_border_barrier(barrier, P.border_loops, x, P.area / double(P.triangles.size()));
  // the loops over the faces in chunks, concurrent with options.parallel (one chunk otherwise)
  const std::size_t chunks = chunk_count(options.parallel, P.triangles.size(), 2048);
  Newton_chunk_buffers chunk_buffers;
  auto total_energy = [&](const Eigen::VectorXd& y) {
    double e = total_face_energy(energy, P, y, chunks);
    if(!std::isfinite(e)) return e;
    if(constraints != nullptr) e += constraints->value(y);
    return use_barrier ? e + barrier.value(y) : e;
  };

  Eigen::VectorXd g(2 * n), step;
  Dense_matrix rhs(Eigen::Index(2 * n), 1), sol;
  std::vector<Eigen::Matrix2d> barrier_blocks;
  double E = total_energy(x);
  out.initial_energy = out.energy = E / P.area;
  if(!std::isfinite(E)) {
    out.stop = Minimization_stop::no_descent;
    return out;
  }
  bool factored = false;
  double damping = 0; // the Levenberg-Marquardt shift (see below)
  const double sqrt_area = std::sqrt(P.area);
  for(std::size_t it = 0; it < options.maximum_iterations; ++it) {
    assemble_newton_system(energy, P, x, g, pattern, chunks, &chunk_buffers);
    if(use_barrier) {
      barrier_blocks.assign(n, Eigen::Matrix2d::Zero());
      barrier.add_gradient_and_hessian(x, g, barrier_blocks);
      for(std::size_t i = 0; i < n; ++i) {
        if(barrier_blocks[i].isZero(0)) continue;
        double* v = pattern.H.valuePtr();
        const int o = pattern.diagonal[i], L = pattern.column_length[i];
        v[o] += barrier_blocks[i](0, 0);
        v[o + 1] += barrier_blocks[i](1, 0);
        v[o + L] += barrier_blocks[i](0, 1);
        v[o + L + 1] += barrier_blocks[i](1, 1);
      }
    }
    if(constraints != nullptr) add_constraint_derivatives(*constraints, x, g, pattern);
    out.gradient_norm = g.norm() / sqrt_area;
    if(options.gradient_tolerance > 0 && out.gradient_norm < options.gradient_tolerance) {
      out.stop = Minimization_stop::gradient_norm;
      return out;
    }
    // The translations (and, for scale-invariant energies, the similarities) are in the kernel
    // of the Hessian: a shift of 1e-10 of its mean diagonal makes it definite without changing
    // the step elsewhere. `damping` adds a Levenberg-Marquardt shift: the projection leaves the
    // Hessian singular along the faces whose energy is concave in some direction (compressed
    // faces of Green-Lagrange or ARAP), where the undamped step is huge and runs straight into
    // a degenerate face; it grows while the steps get cut short, and shrinks when they do not.
    double trace = 0;
    for(std::size_t i = 0; i < n; ++i)
      trace += pattern.H.valuePtr()[pattern.diagonal[i]] +
               pattern.H.valuePtr()[pattern.diagonal[i] + pattern.column_length[i] + 1];
    const double mean_diagonal = trace / double(2 * n);
    if(constraints != nullptr && constraints->has_pins) hold_pinned_unknowns(constraints->pinned, pattern.H, mean_diagonal);
    auto shift = [&](double mu) {
      for(std::size_t i = 0; i < n; ++i) {
        pattern.H.valuePtr()[pattern.diagonal[i]] += mu;
        pattern.H.valuePtr()[pattern.diagonal[i] + pattern.column_length[i] + 1] += mu;
      }
    };
    double mu = 1e-10 * mean_diagonal + damping;
    shift(mu);
    bool solved = false;
    // Inexact Newton: first the conjugate gradient on this Hessian, preconditioned by the last
    // factorization (the Hessian changes little from one iteration to the next near the end);
    // a new factorization only when it does not reach a relative residual of 3e-2 within 16
    // iterations. (1e-3 within 8 before: for MIPS and the symmetric Dirichlet energy the same
    // iterations, within one, and final energies to 1e-6 on the shared disks, with fewer
    // factorizations, 5 instead of 7 for MIPS on camelhead.off; the L2 stretch takes another
    // path along its slow valley, 49 iterations and 14 factorizations instead of 57 and 31 on
    // mushroom.off; results.md.)
    if(factored && !hard_rows && preconditioned_cg(pattern.H, g, solver, step, 3e-2, 16, chunks)) {
      solved = true;
      ++out.reused_factorizations;
    }
    for(int attempt = 0; attempt < 8 && !solved; ++attempt) {
      bool ok;
      if constexpr(requires { solver.refactor(pattern.H); })
        ok = factored || system.analyzed ? solver.refactor(pattern.H) : solver.factor(pattern.H);
      else
        ok = solver.factor(pattern.H);
      out.solver = std::string(solver.name());
      factored = factored || ok;
      system.analyzed = system.analyzed || ok;
      rhs.col(0) = -g;
      auto solve = [&] {
        if(!hard_rows) return solver.solve(rhs, sol);
        const Hard_rows<double> rows = constraints->step_rows(x);
        return bool(solve_with_hard_rows(rows, rhs, [&](const Dense_matrix& B, Dense_matrix& X) { return solver.solve(B, X); }, sol));
      };
      if(ok && solve() && sol.allFinite()) {
        solved = true;
        step = sol.col(0);
        ++out.factorizations;
        break;
      }
      // a failed factorization (round-off on a nearly singular matrix): a larger shift
      const double more = std::max(1e-6 * mean_diagonal, 100 * mu) - mu;
      shift(more);
      mu += more;
      damping = mu;
    }
    if(!solved) {
      out.stop = Minimization_stop::no_descent;
      return out;
    }
    double slope = g.dot(step);
    if(!(slope < 0)) { // not a descent direction (round-off): the gradient instead
      if(hard_rows) { // which would leave the hard rows
        out.stop = Minimization_stop::no_descent;
        return out;
      }
      step = -g;
      slope = -g.squaredNorm();
    }
    // the line search: below the first degenerate face and the first border contact
    double t = std::min(1., 0.9 * first_degenerate_step(P, x, step, 2., chunks));
    const double t_first = t;
    if(use_barrier) {
      const double contact = barrier.max_step(x, step, t);
      if(contact < t) t = 0.9 * contact;
    }
    Eigen::VectorXd y;
    double Ey = std::numeric_limits<double>::infinity();
    for(int k = 0; k < 60; ++k, t *= 0.5) {
      y = x + t * step;
      Ey = total_energy(y);
      if(Ey <= E + 1e-4 * t * slope) break;
    }
    if(!(Ey < E)) {
      out.stop = Minimization_stop::no_descent;
      return out;
    }
    x = y;
    out.relative_decrease = (E - Ey) / std::max(std::abs(E), std::numeric_limits<double>::min());
    E = Ey;
    out.energy = E / P.area;
    out.iterations = it + 1;
    if(options.callback) options.callback(out.iterations, out.energy);
    // a step cut to a quarter or less by a degenerate face or the backtracking: more damping;
    // a small decrease after such a step says nothing about convergence
    const bool cut = t < 0.25 || t_first < 0.25;
    if(cut) damping = damping == 0 ? 1e-4 * mean_diagonal : 4 * damping;
    else if(t >= 0.5) damping = damping < 1e-8 * mean_diagonal ? 0. : damping / 4;
    if(out.relative_decrease < options.energy_tolerance && (!cut || damping > mean_diagonal)) {
      out.stop = cut ? Minimization_stop::stalled : Minimization_stop::energy_decrease;
      return out;
    }
  }
  out.stop = Minimization_stop::iterations;
  return out;
}

template <typename Energy, typename Solver = Default_symmetric_solver>
  requires Sparse_solver_traits<Solver>
Minimization_outcome newton_minimize(const Energy& energy, const Distortion_problem& P, Eigen::VectorXd& x,
                                     const Minimization_options& options, Solver solver = Solver())
{
  Newton_system<Solver> system{{}, std::move(solver)};
  system.prepare(P, options.parallel);
  return newton_minimize(energy, P, x, options, system);
}

} // namespace internal
} // namespace Mesh_parameterization
} // namespace CGAL

#endif // CGAL_MESH_PARAMETERIZATION_FREE_BORDER_INTERNAL_NEWTON_MINIMIZER_H
