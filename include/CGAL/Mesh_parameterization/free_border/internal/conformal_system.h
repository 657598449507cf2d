// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_FREE_BORDER_INTERNAL_CONFORMAL_SYSTEM_H
#define CGAL_MESH_PARAMETERIZATION_FREE_BORDER_INTERNAL_CONFORMAL_SYSTEM_H

// The linear systems of the free-border methods over the unknowns (u_0, v_0, u_1, v_1, ...):
// a compressed-column pattern built from the halfedges (u-u and v-v entries per edge, u-v
// entries on border edges only), filled straight by faces or edges (no triplets: a million
// faces would make 36 million), the pins, and their elimination. A conformal energy is
// assembled straight into the lower triangle of its n x n complex Hermitian form instead,
// when the solver can factor that.

#include <CGAL/Mesh_parameterization/border/border_loops.h>
#include <CGAL/Mesh_parameterization/constraints/internal/constrained_system.h>
#include <CGAL/Mesh_parameterization/internal/mollified_lengths.h>
#include <CGAL/Mesh_parameterization/internal/named_parameters_helpers.h>
#include <CGAL/Mesh_parameterization/internal/one_ring.h>
#include <CGAL/Mesh_parameterization/metrics/face_jacobian.h>
#include <CGAL/Mesh_parameterization/metrics/quality_verdict.h>
#include <CGAL/Mesh_parameterization/concepts.h>
#include <CGAL/Mesh_parameterization/parameters.h>
#include <CGAL/Mesh_parameterization/result.h>
#include <CGAL/Mesh_parameterization/solvers/default_solver.h>
#include <CGAL/Mesh_parameterization/validity/check_input_mesh.h>
#include <CGAL/Mesh_parameterization/validity/uv_validity.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Mesh_parameterization {
namespace internal {

// Offsets in `values` of the entries that an edge from vertex c to vertex r (a halfedge h with
// source c and target r) contributes to the columns of c: rows u_r and v_r of columns u_c and
// v_c, and, on a border edge only, the cross entries (row v_r, column u_c) and (row u_r,
// column v_c). Inside the mesh the cross entries of an edge cancel between its two faces (they
// are the area term, which telescopes to the border): leaving them out of the pattern keeps the
// u and v systems apart but along the border, which makes the factorization several times
// faster than with full 2x2 blocks.
struct Edge_offsets
{
  int uu = -1, vv = -1, vu = -1, uv = -1;
};

// The 2n x 2n matrix M of a conformal energy has 2x2 blocks [[a, -b], [b, a]], the real form of
// the complex number a + ib acting on u + iv: the u-u and v-v entries of an edge are equal, its
// u-v and v-u entries opposite (the area term). Then M x = y is H z = w over z_i = u_i + i v_i,
// w_i = y_(2i) + i y_(2i+1), with the n x n Hermitian H(r, c) = M(u_r, u_c) + i M(v_r, u_c).
// build_hermitian_pattern() lays out the lower triangle of H (all that the Hermitian
// factorizations read) and gives the same fill code offsets into it, seen as (real, imaginary)
// pairs of doubles: uu of a halfedge towards a higher index is the real part of its entry, vu
// the imaginary part (border edges only, as above); the entries the form makes redundant (vv,
// uv, the upper triangle) get no offset and are dropped. Half the unknowns and a quarter of
// the matrix entries of the real system, which makes lscm() faster (results.md). Assembled in
// place, not converted from the real matrix, which saves time and peak memory.
template <typename TM>
struct Block_system
{
  using vertex_descriptor = typename boost::graph_traits<TM>::vertex_descriptor;

  std::vector<vertex_descriptor> vertices; // vertex of index i; its unknowns are 2i (u), 2i + 1 (v)
  // the 2n x 2n matrix, assembled in place in its compressed columns (no triplets and no copy:
  // a copy would be as much new memory to fault in)
  Sparse_matrix matrix;
  // or the lower triangle of the n x n Hermitian form (build_hermitian_pattern())
  Complex_sparse_matrix hermitian;
  Dense_matrix rhs; // 2n rows in both cases
  std::vector<std::array<int, 2>> diagonal; // offsets of (u_i, u_i) and (v_i, v_i); -1: none
  double* values = nullptr; // where the offsets point: the values of `matrix` or of `hermitian`

  Eigen::Index size() const { return Eigen::Index(2 * vertices.size()); }
  void add(int offset, double x)
  {
    if(offset >= 0) values[offset] += x;
  }
};

// Numbers the vertices that have a face (in `index`, and S.vertices).
template <typename TM, typename VertexIndex>
void number_vertices(const TM& tm, VertexIndex& index, Block_system<TM>& S)
{
  S.vertices.clear();
  for(auto v : vertices(tm)) {
    if(halfedge(v, tm) == boost::graph_traits<TM>::null_halfedge()) continue;
    put(index, v, int(S.vertices.size()));
    S.vertices.push_back(v);
  }
}

// Builds the pattern: each vertex with a face gets an index (in `index`), each halfedge its
// Edge_offsets (in `offsets`).
template <typename TM, typename VertexIndex, typename HalfedgeOffsets>
void build_block_pattern(const TM& tm, VertexIndex& index, HalfedgeOffsets& offsets, Block_system<TM>& S)
{
  using GTr = boost::graph_traits<TM>;
  number_vertices(tm, index, S);
  const int n = int(S.vertices.size());
  auto on_border = [&](typename GTr::halfedge_descriptor h) { return CGAL::is_border_edge(h, tm); };
  // column sizes first, so that the pattern is written once into the matrix's own storage; both
  // columns of a vertex have the vertex, its neighbours and a cross entry per border edge
  S.matrix.resize(2 * n, 2 * n);
  int* outer = S.matrix.outerIndexPtr();
  outer[0] = 0;
  for(int c = 0; c < n; ++c) {
    int count = 1;
    for(auto hin : CGAL::halfedges_around_target(halfedge(S.vertices[std::size_t(c)], tm), tm))
      count += on_border(hin) ? 2 : 1;
    outer[2 * c + 1] = outer[2 * c] + count;
    outer[2 * c + 2] = outer[2 * c + 1] + count;
  }
  S.matrix.resizeNonZeros(outer[2 * n]);
  int* inner = S.matrix.innerIndexPtr();
  S.diagonal.assign(std::size_t(n), {-1, -1});
  // a row of a column: its index, the halfedge from the column's vertex (null: the diagonal)
  // and which entry of Edge_offsets it is (0 uu, 1 vv, 2 vu, 3 uv)
  struct Row
  {
    int row;
    typename GTr::halfedge_descriptor h;
    int which;
  };
  std::vector<Row> rows;
  for(int c = 0; c < n; ++c) {
    const auto v = S.vertices[std::size_t(c)];
    for(int b = 0; b < 2; ++b) { // column u_c, then v_c
      rows.clear();
      rows.push_back({2 * c + b, GTr::null_halfedge(), b});
      for(auto hin : CGAL::halfedges_around_target(halfedge(v, tm), tm)) {
        const typename GTr::halfedge_descriptor h = opposite(hin, tm); // from v to the neighbour
        const int r = get(index, target(h, tm));
        rows.push_back({2 * r + b, h, b});
        if(on_border(hin)) rows.push_back({2 * r + 1 - b, h, 2 + b});
      }
      std::sort(rows.begin(), rows.end(), [](const Row& x, const Row& y) { return x.row < y.row; });
      int offset = outer[2 * c + b];
      for(const Row& row : rows) {
        inner[offset] = row.row;
        if(row.h == GTr::null_halfedge()) {
          S.diagonal[std::size_t(c)][std::size_t(b)] = offset++;
          continue;
        }
        Edge_offsets e = get(offsets, row.h);
        (row.which == 0 ? e.uu : row.which == 1 ? e.vv : row.which == 2 ? e.vu : e.uv) = offset++;
        put(offsets, row.h, e);
      }
    }
  }
  std::fill(S.matrix.valuePtr(), S.matrix.valuePtr() + S.matrix.nonZeros(), 0.);
  S.values = S.matrix.valuePtr();
  S.rhs = Dense_matrix::Zero(2 * n, 1);
}

// The pattern of the lower triangle of the Hermitian form (see Block_system): column c has the
// diagonal, then the neighbours of higher index, sorted. Each halfedge from c to a higher
// index gets the offsets of its entry (uu: real part; vu: imaginary part, on border edges),
// every other halfedge none.
template <typename TM, typename VertexIndex, typename HalfedgeOffsets>
void build_hermitian_pattern(const TM& tm, VertexIndex& index, HalfedgeOffsets& offsets, Block_system<TM>& S)
{
  using halfedge_descriptor = typename boost::graph_traits<TM>::halfedge_descriptor;
  number_vertices(tm, index, S);
  const int n = int(S.vertices.size());
  Complex_sparse_matrix& H = S.hermitian;
  H.resize(n, n);
  int* outer = H.outerIndexPtr();
  outer[0] = 0;
  for(int c = 0; c < n; ++c) {
    int count = 1;
    for(auto hin : CGAL::halfedges_around_target(halfedge(S.vertices[std::size_t(c)], tm), tm))
      count += get(index, source(hin, tm)) > c;
    outer[c + 1] = outer[c] + count;
  }
  H.resizeNonZeros(outer[n]);
  int* inner = H.innerIndexPtr();
  S.diagonal.assign(std::size_t(n), {-1, -1});
  std::vector<std::pair<int, halfedge_descriptor>> rows; // a neighbour of higher index, the halfedge to it
  for(int c = 0; c < n; ++c) {
    rows.clear();
    for(auto hin : CGAL::halfedges_around_target(halfedge(S.vertices[std::size_t(c)], tm), tm)) {
      const int r = get(index, source(hin, tm));
      if(r > c) rows.emplace_back(r, opposite(hin, tm));
    }
    std::sort(rows.begin(), rows.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
    int offset = outer[c];
    inner[offset] = c;
    S.diagonal[std::size_t(c)][0] = 2 * offset++;
    for(const auto& [r, h] : rows) {
      inner[offset] = r;
      Edge_offsets e;
      e.uu = 2 * offset;
      if(CGAL::is_border_edge(h, tm)) e.vu = 2 * offset + 1;
      put(offsets, h, e);
      ++offset;
    }
  }
  S.values = reinterpret_cast<double*>(H.valuePtr()); // std::complex is an array of 2 doubles
  std::fill(S.values, S.values + 2 * H.nonZeros(), 0.);
  S.rhs = Dense_matrix::Zero(2 * n, 1);
}

// Default pins: the two ends of a diameter of the longest border loop, found by a double sweep
// (the border vertex farthest from the first one, then the one farthest from it), placed at
// (0, 0) and (d, 0) with d their 3D distance, so that the layout has about the size of the mesh.
template <typename TM, typename VPM>
std::vector<std::pair<typename boost::graph_traits<TM>::vertex_descriptor, std::array<double, 2>>>
default_pins(const TM& tm, const VPM& vpm)
{
  const auto hb = longest_border_halfedge(tm, vpm);
  const auto loop = border_loop_vertices(hb, tm);
  auto farthest = [&](std::size_t from, double& dist) {
    const auto p = to_array(get(vpm, loop[from]));
    std::size_t best = from;
    dist = -1;
    for(std::size_t k = 0; k < loop.size(); ++k) {
      const auto q = to_array(get(vpm, loop[k]));
      const double d = (q[0] - p[0]) * (q[0] - p[0]) + (q[1] - p[1]) * (q[1] - p[1]) + (q[2] - p[2]) * (q[2] - p[2]);
      if(d > dist) {
        dist = d;
        best = k;
      }
    }
    return best;
  };
  double d = 0;
  const std::size_t a = farthest(0, d);
  const std::size_t b = farthest(a, d);
  return {{loop[a], {0., 0.}}, {loop[b], {std::sqrt(d), 0.}}};
}

// Checks the user's pins (or takes the default ones) into `pins`, as (index, uv), with the hard
// vertex constraints among `constraints`. The default pins are taken when no pin is given and
// the constraints do not fix the similarity (constraints_fix_similarity()), but for one on a
// vertex that a constraint pins; when they fix it, fewer than two pins are fine.
template <typename TM, typename VPM, typename VertexIndex, typename NP>
Result read_pins(const TM& tm, const VPM& vpm, const VertexIndex& index, const NP& np,
                 std::vector<std::pair<int, std::array<double, 2>>>& pins,
                 const std::vector<Constraint_row<TM>>& constraints = {})
{
  pins.clear();
  if constexpr(has_parameter<NP, internal_np::pins_t>()) {
    for(const auto& pin : CGAL::parameters::get_parameter_reference(np, internal_np::pins)) {
      const auto v = pin.first;
      const std::array<double, 2> q{CGAL::to_double(pin.second.x()), CGAL::to_double(pin.second.y())};
      if(halfedge(v, tm) == boost::graph_traits<TM>::null_halfedge())
        return Result(Status::Invalid_option, "a pinned vertex has no face");
      if(!std::isfinite(q[0]) || !std::isfinite(q[1]))
        return Result(Status::Invalid_option, "a pin position is not finite");
      pins.emplace_back(get(index, v), q);
    }
  }
  const bool pins_given = !pins.empty();
  const bool fixed = !constraints.empty() && constraints_fix_similarity(constraints, pins);
  for(const auto& c : constraints)
    if(c.is_pin()) pins.emplace_back(c.vertex[0], c.target);
  if(!pins_given && !fixed) // none given, or an empty range: the default ones
    for(const auto& pin : default_pins(tm, vpm)) {
      const int i = get(index, pin.first);
      if(std::none_of(pins.begin(), pins.end(), [i](const auto& p) { return p.first == i; }))
        pins.emplace_back(i, pin.second);
    }
  std::sort(pins.begin(), pins.end());
  for(std::size_t k = 1; k < pins.size(); ++k)
    if(pins[k].first == pins[k - 1].first)
      return Result(Status::Invalid_option, constraints.empty() ? "a vertex is pinned twice"
                                                                : "a vertex is pinned twice (by pins or hard constraints)");
  if(fixed) return Result();
  if(pins.size() < 2)
    return Result(Status::Invalid_option, "a free border needs at least two pins");
  bool distinct = false;
  for(std::size_t k = 1; k < pins.size(); ++k) distinct = distinct || pins[k].second != pins[0].second;
  if(!distinct)
    return Result(Status::Invalid_option, "all pins are at the same position: the map would collapse");
  return Result();
}

// Replaces the rows and columns of the pinned unknowns by the identity, moving the columns to
// the right-hand side, so that a symmetric matrix stays symmetric.
template <typename TM>
void eliminate_pins(Block_system<TM>& S, const std::vector<std::pair<int, std::array<double, 2>>>& pins)
{
  const Eigen::Index N = S.size();
  std::vector<double> fixed(std::size_t(N), 0.);
  std::vector<char> is_pinned(std::size_t(N), 0);
  for(const auto& p : pins)
    for(int a = 0; a < 2; ++a) {
      is_pinned[std::size_t(2 * p.first + a)] = 1;
      fixed[std::size_t(2 * p.first + a)] = p.second[std::size_t(a)];
    }
  const int* outer = S.matrix.outerIndexPtr();
  const int* inner = S.matrix.innerIndexPtr();
  double* values = S.matrix.valuePtr();
  for(Eigen::Index col = 0; col < N; ++col) {
    for(int k = outer[col]; k < outer[col + 1]; ++k) {
      const int row = inner[k];
      if(is_pinned[std::size_t(col)]) {
        if(!is_pinned[std::size_t(row)]) S.rhs(row, 0) -= values[k] * fixed[std::size_t(col)];
        values[k] = row == col ? 1. : 0.;
      } else if(is_pinned[std::size_t(row)]) {
        values[k] = 0.;
      }
    }
  }
  for(Eigen::Index i = 0; i < N; ++i)
    if(is_pinned[std::size_t(i)]) S.rhs(i, 0) = fixed[std::size_t(i)];
}

// The same for the Hermitian form: `w` receives the complex right-hand side (from S.rhs). An
// entry h = H(r, c), r >= c, stands for H(c, r) = conj(h) as well.
template <typename TM, typename ComplexVector>
void eliminate_pins_hermitian(Block_system<TM>& S, const std::vector<std::pair<int, std::array<double, 2>>>& pins,
                              ComplexVector& w)
{
  using Complex = std::complex<double>;
  const Eigen::Index n = S.hermitian.rows();
  w.resize(n, 1);
  for(Eigen::Index i = 0; i < n; ++i) w(i, 0) = Complex(S.rhs(2 * i, 0), S.rhs(2 * i + 1, 0));
  std::vector<Complex> fixed(std::size_t(n), 0.);
  std::vector<char> is_pinned(std::size_t(n), 0);
  for(const auto& p : pins) {
    is_pinned[std::size_t(p.first)] = 1;
    fixed[std::size_t(p.first)] = Complex(p.second[0], p.second[1]);
  }
  const int* outer = S.hermitian.outerIndexPtr();
  const int* inner = S.hermitian.innerIndexPtr();
  Complex* values = S.hermitian.valuePtr();
  for(Eigen::Index col = 0; col < n; ++col) {
    for(int k = outer[col]; k < outer[col + 1]; ++k) {
      const int row = inner[k];
      if(is_pinned[std::size_t(col)]) {
        if(!is_pinned[std::size_t(row)]) w(row, 0) -= values[k] * fixed[std::size_t(col)];
        values[k] = row == col ? 1. : 0.;
      } else if(is_pinned[std::size_t(row)]) {
        w(col, 0) -= std::conj(values[k]) * fixed[std::size_t(row)];
        values[k] = 0.;
      }
    }
  }
  for(Eigen::Index i = 0; i < n; ++i)
    if(is_pinned[std::size_t(i)]) w(i, 0) = fixed[std::size_t(i)];
}

// Adds, for the border halfedges of `tm` (face on the left, from s to t), -scale times the
// quadratic form of the signed uv area of the border polygon: A = 1/2 sum (u_s v_t - u_t v_s).
// In 1/2 x^T M x, the term -scale * 1/2 u_s v_t is the pair M(u_s, v_t) = M(v_t, u_s) = -scale / 2.
template <typename TM, typename HalfedgeOffsets>
void add_border_area_term(const TM& tm, const HalfedgeOffsets& offsets, double scale, Block_system<TM>& S)
{
  using GTr = boost::graph_traits<TM>;
  for(auto h : halfedges(tm)) {
    if(face(h, tm) == GTr::null_face() || face(opposite(h, tm), tm) != GTr::null_face()) continue;
    const Edge_offsets st = get(offsets, h), ts = get(offsets, opposite(h, tm)); // s -> t, t -> s
    S.add(ts.uv, -0.5 * scale); // row u_s, column v_t
    S.add(st.vu, -0.5 * scale); // row v_t, column u_s
    S.add(st.uv, 0.5 * scale);  // row u_t, column v_s
    S.add(ts.vu, 0.5 * scale);  // row v_s, column u_t
  }
}

// Adds scale times the cotangent Laplacian to the u and to the v unknowns: the Dirichlet
// energy 1/2 (u^T L u + v^T L v) = 1/2 int |grad u|^2 + |grad v|^2, with L_ij = -(cot a + cot b)/2,
// the cotangents of the edge lengths lengthened by `length_offset` (intrinsic mollification).
template <typename TM, typename VPM, typename VertexIndex, typename HalfedgeOffsets>
bool add_dirichlet_energy(const TM& tm, const VPM& vpm, const VertexIndex& index,
                          const HalfedgeOffsets& offsets, double scale, Block_system<TM>& S,
                          double length_offset = 0)
{
  for(auto f : faces(tm)) {
    const auto h0 = halfedge(f, tm);
    const std::array<typename boost::graph_traits<TM>::halfedge_descriptor, 3> hs = {h0, next(h0, tm), prev(h0, tm)};
    std::array<Eigen::Vector3d, 3> p;
    for(int k = 0; k < 3; ++k) {
      const auto a = to_array(get(vpm, source(hs[std::size_t(k)], tm)));
      p[std::size_t(k)] = Eigen::Vector3d(a[0], a[1], a[2]);
    }
    for(int k = 0; k < 3; ++k) {
      // the edge hs[k], from p[k] to p[k+1], and the angle opposite it, at p[k+2]
      const double w =
        0.5 * scale * cot_at(p[std::size_t((k + 2) % 3)], p[std::size_t(k)], p[std::size_t((k + 1) % 3)], length_offset);
      if(!std::isfinite(w)) return false; // -L_ij gets cot / 2 from each face
      const auto h = hs[std::size_t(k)];
      const int s = get(index, source(h, tm)), t = get(index, target(h, tm));
      const Edge_offsets st = get(offsets, h), ts = get(offsets, opposite(h, tm));
      S.add(st.uu, -w);
      S.add(st.vv, -w);
      S.add(ts.uu, -w);
      S.add(ts.vv, -w);
      for(int a = 0; a < 2; ++a) {
        S.add(S.diagonal[std::size_t(s)][std::size_t(a)], w);
        S.add(S.diagonal[std::size_t(t)][std::size_t(a)], w);
      }
    }
  }
  return true;
}

// Solves the linear system of a free-border method over all the vertices with pins, on a mesh
// already checked: pattern, `fill(S, index, offsets, vpm, length_offset)` (which adds the energy
// and returns a failed Result if it cannot; length_offset is r.mollification_offset), pins, one factorization, uv, validity. `conformal`: the energy
// is symmetric with conformal 2x2 blocks (see Block_system), so that with a
// `Hermitian_solver_traits` solver it is assembled and solved in Hermitian form; otherwise the
// real 2n x 2n system, symmetric or not. The status, figures and timings go to `r` (a Result or
// a class derived from it).
// `takes_constraints`: whether the method reads the named parameter `constraints` (soft terms
// added after `fill`, hard points in faces by the Schur complement, a folded map under
// constraints concluded as Status::Constraints_fold); a method that does not refuses it.
template <typename TM, typename UvMap, typename NP, typename Fill>
void solve_pinned_system(const TM& tm, UvMap uv, const NP& np, bool conformal, Fill fill, Result& r,
                         bool takes_constraints = false)
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  using Uv_point = typename boost::property_traits<UvMap>::value_type;
  const auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                    get_const_property_map(CGAL::vertex_point, tm));
  auto solver = choose_parameter(get_parameter(np, internal_np::solver), Default_solver{});
  using Solver = std::remove_cv_t<decltype(solver)>;
  static_assert(Sparse_solver_traits<Solver>, "the `solver` named parameter must be a model of Sparse_solver_traits");
  Phase_timer timer(r.outcome);
  const bool symmetric = conformal;
  if(!symmetric && Solver::requires_symmetric) {
    r.fail(Status::Solver_not_applicable,
           std::string(solver.name()) + " needs a symmetric matrix; this system is not symmetric");
    return;
  }
  if constexpr(requires { solver.set_symmetric(true); }) solver.set_symmetric(symmetric);
  // the non-symmetric systems here are not M-matrices: no LU without pivoting
  if constexpr(requires { solver.set_pivoting_needed(true); }) solver.set_pivoting_needed(!symmetric);
  bool hermitian = false;
  if constexpr(Hermitian_solver_traits<Solver>) hermitian = conformal;

  Block_system<TM> S;
  auto index = vertex_map<int>(tm, -1);
  auto offsets = halfedge_map<Edge_offsets>(tm, Edge_offsets{});
  if(hermitian) build_hermitian_pattern(tm, index, offsets, S);
  else build_block_pattern(tm, index, offsets, S);
  std::vector<Constraint_row<TM>> constraints;
  if constexpr(has_parameter<NP, internal_np::constraints_t>()) {
    if(std::string m; !takes_constraints && refuses_constraints<NP>(r.method, m)) {
      r.fail(Status::Invalid_option, m);
      return;
    }
    if(Result c = read_constraints(tm, index, np, constraints); !c) { r.fail(c.status(), c.message()); return; }
  }
  // A single hard constraint fixes the position of the map but not its rotation and size: with
  // the default pins beside it the map would be pinned at three places, two in the default frame
  // and one in the caller's, and fold. The map is then the one of the default pins, translated
  // so that the constraint holds (the default pins are not moved: their frame is the map's).
  std::optional<Constraint_row<TM>> lone_hard;
  const std::vector<Constraint_row<TM>> all_constraints = constraints;
  bool pins_given = false;
  if constexpr(has_parameter<NP, internal_np::pins_t>())
    pins_given = !std::empty(CGAL::parameters::get_parameter_reference(np, internal_np::pins));
  if(constraints.size() == 1 && constraints.front().hard && !pins_given) {
    lone_hard = constraints.front();
    constraints.clear();
  }
  std::vector<std::pair<int, std::array<double, 2>>> pins;
  if(Result p = read_pins(tm, vpm, index, np, pins, constraints); !p) { r.fail(p.status(), p.message()); return; }
  if(Result f = fill(S, index, offsets, vpm, r.mollification_offset); !f) { r.fail(f.status(), f.message()); return; }
  if(!constraints.empty()) {
    // the hard points' term weighs as much as a mean diagonal entry of the energy
    double diagonal = 0;
    for(const auto& d : S.diagonal) diagonal += std::abs(S.values[d[0]]);
    add_constraint_terms(tm, offsets, constraints, diagonal / double(std::max<std::size_t>(S.diagonal.size(), 1)), S);
  }
  auto factorization_failed = [&] { r.fail(Status::Solver_failure, "the factorization failed (" + r.solver + ")"); };
  auto solve_failed = [&] {
    r.fail(Status::Solver_failure, "the solve failed or gave non-finite values (" + r.solver + ")");
  };
  Dense_matrix X;
  if constexpr(Hermitian_solver_traits<Solver>) {
    if(hermitian) {
      typename Solver::Complex_dense_matrix W, Z;
      eliminate_pins_hermitian(S, pins, W);
      const Complex_sparse_matrix& H = S.hermitian;
      r.unknowns = std::size_t(H.rows());
      r.nonzeros = std::size_t(H.nonZeros());
      timer.lap("assembly");
      bool factored;
      if constexpr(std::is_same_v<typename Solver::Complex_matrix, Complex_sparse_matrix>) factored = solver.factor_hermitian(H);
      else factored = solver.factor_hermitian(typename Solver::Complex_matrix(H));
      r.solver = std::string(solver.name()) + " (complex Hermitian)";
      if(!factored) return factorization_failed();
      timer.lap("factorization");
      Hard_rows<typename Solver::Complex_dense_matrix::Scalar> C;
      if(Result h = hard_rows(constraints, pins, S.vertices.size(), C); !h) { r.fail(h.status(), h.message()); return; }
      if(C.entries.empty()) {
        if(!solver.solve_hermitian(W, Z)) return solve_failed();
      } else if(Result h = solve_with_hard_rows(C, W, [&](const auto& B, auto& X) { return solver.solve_hermitian(B, X); }, Z); !h) {
        r.fail(h.status(), h.message() + " (" + r.solver + ")");
        return;
      }
      X.resize(2 * H.rows(), 1);
      for(Eigen::Index i = 0; i < H.rows(); ++i) X(2 * i, 0) = Z(i, 0).real(), X(2 * i + 1, 0) = Z(i, 0).imag();
    }
  }
  if(!hermitian) {
    eliminate_pins(S, pins);
    const Sparse_matrix& A = S.matrix;
    r.unknowns = std::size_t(A.rows());
    r.nonzeros = std::size_t(A.nonZeros());
    timer.lap("assembly");
    const bool factored = solver.factor(A);
    r.solver = std::string(solver.name());
    if(!factored) return factorization_failed();
    timer.lap("factorization");
    Hard_rows<double> C;
    if(Result h = hard_rows(constraints, pins, S.vertices.size(), C); !h) { r.fail(h.status(), h.message()); return; }
    if(C.entries.empty()) {
      if(!solver.solve(S.rhs, X)) return solve_failed();
    } else if(Result h = solve_with_hard_rows(C, S.rhs, [&](const auto& B, auto& Y) { return solver.solve(B, Y); }, X); !h) {
      r.fail(h.status(), h.message() + " (" + r.solver + ")");
      return;
    }
  }
  timer.lap("solve");
  if(lone_hard) {
    double landing[2] = {0., 0.};
    for(int k = 0; k < lone_hard->count; ++k)
      for(int a = 0; a < 2; ++a)
        landing[a] += lone_hard->coefficient[std::size_t(k)] * X(Eigen::Index(2 * lone_hard->vertex[std::size_t(k)] + a), 0);
    for(Eigen::Index i = 0; i + 1 < X.rows(); i += 2)
      for(int a = 0; a < 2; ++a) X(i + a, 0) += lone_hard->target[std::size_t(a)] - landing[a];
  }
  for(std::size_t i = 0; i < S.vertices.size(); ++i)
    put(uv, S.vertices[i], Uv_point(X(Eigen::Index(2 * i), 0), X(Eigen::Index(2 * i + 1), 0)));
  record_quality(r, tm, uv, np);
  record_validity(r, tm, uv, np);
  if(!all_constraints.empty()) {
    conclude_validity(r);
    conclude_constraints(r, tm, uv, np, all_constraints, S.vertices);
  }
  if(r.validity) timer.lap("validity");
}

// The run of a free-border method whose uv minimize (or solve) one linear system: input
// checks, the offset of intrinsic mollification, then solve_pinned_system(); the methods that
// run it (lscm(), discrete_conformal_map()) take constraints.
template <typename TM, typename UvMap, typename NP, typename Fill>
Result free_border_solve(const TM& tm, UvMap uv, const NP& np, std::string method, bool conformal, Fill fill)
{
  Result r;
  r.method = std::move(method);
  {
    Phase_timer timer(r.outcome);
    if(Outcome c = check_input_mesh(tm, Topology_requirement::Has_border, np); !c)
      return r.fail(c.status(), c.message());
    r.mollification_offset = mollification_offset(
      tm, CGAL::parameters::choose_parameter(CGAL::parameters::get_parameter(np, CGAL::internal_np::vertex_point),
                                             get_const_property_map(CGAL::vertex_point, tm)),
      mollification_factor(np));
    timer.lap("input checks");
  }
  solve_pinned_system(tm, uv, np, conformal, fill, r, true);
  return conclude_validity(r);
}

} // namespace internal
} // namespace Mesh_parameterization
} // namespace CGAL

#endif
