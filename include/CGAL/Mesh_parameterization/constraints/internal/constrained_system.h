// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_CONSTRAINTS_INTERNAL_CONSTRAINED_SYSTEM_H
#define CGAL_MESH_PARAMETERIZATION_CONSTRAINTS_INTERNAL_CONSTRAINED_SYSTEM_H

// The constraints of the named parameter `constraints` in the linear systems of the
// free-border methods (conformal_system.h): checked and turned into rows over the vertex
// indices, soft ones added to the energy as w |sum b_i z_i - t|^2, hard ones in faces met by
// Lagrange multipliers through the Schur complement of the factored matrix, and the
// constraints nearest the faces of a folded map named.

#include <CGAL/Mesh_parameterization/constraints/uv_constraints.h>
#include <CGAL/Mesh_parameterization/internal/named_parameters_helpers.h>
#include <CGAL/Mesh_parameterization/result.h>
#include <CGAL/Mesh_parameterization/validity/uv_validity.h>

#include <CGAL/boost/graph/iterator.h>

#include <Eigen/Core>
#include <Eigen/LU>

#include <algorithm>
#include <array>
#include <cmath>
#include <complex>
#include <cstddef>
#include <functional>
#include <type_traits>
#include <limits>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace CGAL {
namespace Mesh_parameterization {
namespace internal {

// A constraint over the unknowns: up to three vertex indices with their coefficients.
template <typename TM>
struct Constraint_row
{
  std::size_t item = 0; // rank in the user's range, for messages
  typename boost::graph_traits<TM>::face_descriptor face = boost::graph_traits<TM>::null_face(); // null: on a vertex
  std::array<int, 3> vertex{-1, -1, -1};
  std::array<double, 3> coefficient{0., 0., 0.};
  int count = 0; // 1 on a vertex, 3 in a face
  std::array<double, 2> target{0., 0.};
  bool hard = true;
  double weight = 1.;

  // a hard constraint on one vertex is a pin
  bool is_pin() const { return hard && count == 1; }
};

// found[i]: whether queries[i] is one of `all`, in one pass over `all`.
template <typename D, typename Range>
std::vector<char> are_members(const std::vector<D>& queries, const Range& all)
{
  std::vector<char> found(queries.size(), 0);
  if(queries.empty()) return found;
  if constexpr(requires(const D& d) { std::hash<D>{}(d); }) {
    std::unordered_map<D, std::vector<std::size_t>> where;
    for(std::size_t i = 0; i < queries.size(); ++i) where[queries[i]].push_back(i);
    for(const auto d : all)
      if(const auto it = where.find(d); it != where.end())
        for(std::size_t i : it->second) found[i] = 1;
  } else {
    for(const auto d : all)
      for(std::size_t i = 0; i < queries.size(); ++i) found[i] = found[i] || queries[i] == d;
  }
  return found;
}

// Checks the constraints of the named parameter `constraints` and turns them into rows over
// the indices of `index`. A constraint is refused (Status::Invalid_option, with its rank) when
// its vertex or face is not one of the mesh, its vertex has no face, its barycentric
// coordinates are not finite, negative beyond 1e-12 or do not sum to 1 within 1e-12, its
// target is not finite, or its weight (soft) is not positive and finite. A hard point in a
// face that sits on one corner (the other coordinates within 1e-12 of 0) is a pin there.
template <typename TM, typename VertexIndex, typename NP>
Result read_constraints(const TM& tm, const VertexIndex& index, const NP& np, std::vector<Constraint_row<TM>>& rows)
{
  using GTr = boost::graph_traits<TM>;
  rows.clear();
  if constexpr(has_parameter<NP, internal_np::constraints_t>()) {
    std::vector<Uv_constraint<TM>> items;
    for(const Uv_constraint<TM>& c : CGAL::parameters::get_parameter_reference(np, internal_np::constraints))
      items.push_back(c);
    std::vector<typename GTr::vertex_descriptor> qv;
    std::vector<typename GTr::face_descriptor> qf;
    for(const auto& c : items) {
      if(c.on_vertex()) qv.push_back(c.vertex);
      else if(c.face != GTr::null_face()) qf.push_back(c.face);
    }
    const std::vector<char> vertex_found = are_members(qv, vertices(tm));
    const std::vector<char> face_found = are_members(qf, faces(tm));
    std::size_t kv = 0, kf = 0;
    constexpr double tolerance = 1e-12;
    for(std::size_t k = 0; k < items.size(); ++k) {
      const Uv_constraint<TM>& c = items[k];
      auto refuse = [&](const std::string& why) {
        return Result(Status::Invalid_option, "constraint " + std::to_string(k) + ": " + why);
      };
      Constraint_row<TM> row;
      row.item = k;
      if(c.on_vertex()) {
        if(!vertex_found[kv++]) return refuse("its vertex is not a vertex of the mesh");
        if(halfedge(c.vertex, tm) == GTr::null_halfedge()) return refuse("its vertex has no face");
        row.vertex[0] = get(index, c.vertex);
        row.coefficient[0] = 1.;
        row.count = 1;
      } else {
        if(c.face == GTr::null_face()) return refuse("it has neither a vertex nor a face");
        if(!face_found[kf++]) return refuse("its face is not a face of the mesh");
        double sum = 0;
        for(double b : c.barycentric) {
          if(!std::isfinite(b)) return refuse("a barycentric coordinate is not finite");
          if(b < -tolerance) return refuse("a barycentric coordinate is negative");
          sum += b;
        }
        if(std::abs(sum - 1) > tolerance) return refuse("its barycentric coordinates do not sum to 1");
        row.face = c.face;
        const auto h = halfedge(c.face, tm);
        const typename GTr::vertex_descriptor corner[3] = {source(h, tm), target(h, tm), target(next(h, tm), tm)};
        int nonzero = 0, last = 0;
        for(int i = 0; i < 3; ++i) {
          row.vertex[std::size_t(i)] = get(index, corner[i]);
          row.coefficient[std::size_t(i)] = c.barycentric[std::size_t(i)];
          if(std::abs(c.barycentric[std::size_t(i)]) > tolerance) ++nonzero, last = i;
        }
        row.count = 3;
        if(c.hard && nonzero == 1) { // on a corner: a pin
          row.face = GTr::null_face();
          row.vertex = {row.vertex[std::size_t(last)], -1, -1};
          row.coefficient = {1., 0., 0.};
          row.count = 1;
        }
      }
      if(!std::isfinite(c.target[0]) || !std::isfinite(c.target[1])) return refuse("its target is not finite");
      row.hard = c.hard;
      row.weight = c.weight;
      if(!c.hard && !(c.weight > 0 && std::isfinite(c.weight)))
        return refuse("the weight of a soft constraint must be positive and finite");
      row.target = c.target;
      rows.push_back(row);
    }
  }
  return Result();
}

// Whether the pins and the constraints hold two points at distinct places of the surface with
// distinct targets: then the energy plus the constraint terms is definite and has a minimum
// of the size of the targets, and no default pin is needed. One point, or several at one place
// or with one target, leaves the scale to the energy, which shrinks the map to a point.
template <typename TM>
bool constraints_fix_similarity(const std::vector<Constraint_row<TM>>& rows,
                                const std::vector<std::pair<int, std::array<double, 2>>>& pins)
{
  struct Place
  {
    std::vector<std::pair<int, double>> where; // (vertex, coefficient), sorted, zeros dropped
    std::array<double, 2> target;
  };
  std::vector<Place> places;
  for(const auto& p : pins) places.push_back({{{p.first, 1.}}, p.second});
  for(const auto& r : rows) {
    Place p{{}, r.target};
    for(int i = 0; i < r.count; ++i)
      if(std::abs(r.coefficient[std::size_t(i)]) > 1e-12)
        p.where.emplace_back(r.vertex[std::size_t(i)], r.coefficient[std::size_t(i)]);
    std::sort(p.where.begin(), p.where.end());
    places.push_back(std::move(p));
  }
  auto same_place = [](const Place& a, const Place& b) {
    if(a.where.size() != b.where.size()) return false;
    for(std::size_t i = 0; i < a.where.size(); ++i)
      if(a.where[i].first != b.where[i].first || std::abs(a.where[i].second - b.where[i].second) > 1e-12) return false;
    return true;
  };
  for(std::size_t i = 0; i < places.size(); ++i)
    for(std::size_t j = i + 1; j < places.size(); ++j)
      if(places[i].target != places[j].target && !same_place(places[i], places[j])) return true;
  return false;
}

// Adds the term w |sum_i b_i z_i - t|^2 of every constraint that is not a pin to the system S
// (a Block_system of conformal_system.h), as 1/2 x^T M x - rhs^T x: M(u_p, u_q) and M(v_p, v_q)
// get 2 w b_p b_q, rhs(u_p) and rhs(v_p) get 2 w b_p t. The weight is the constraint's for a soft
// one, `hard_weight` for a hard one: that term vanishes where the hard constraint holds, so it
// does not move the constrained minimum, but it makes the matrix definite when the hard points
// are what fixes the similarity. A real-weighted term on z = u + iv: its 2x2 blocks are real
// multiples of the identity, the form of a real number in the Hermitian form, and a point in a
// face couples the corners of the face only, which are neighbours: the pattern already has
// every entry, and the Hermitian path takes it as it is.
template <typename TM, typename HalfedgeOffsets, typename System>
void add_constraint_terms(const TM& tm, const HalfedgeOffsets& offsets, const std::vector<Constraint_row<TM>>& rows,
                          double hard_weight, System& S)
{
  using halfedge_descriptor = typename boost::graph_traits<TM>::halfedge_descriptor;
  for(const auto& r : rows) {
    if(r.is_pin()) continue;
    const double w = 2 * (r.hard ? hard_weight : r.weight);
    halfedge_descriptor edge[3][3]; // edge[q][p]: from corner q to corner p
    if(r.count == 3) {
      const halfedge_descriptor h0 = halfedge(r.face, tm), h1 = next(h0, tm), h2 = prev(h0, tm);
      edge[0][1] = h0, edge[1][2] = h1, edge[2][0] = h2;
      edge[1][0] = opposite(h0, tm), edge[2][1] = opposite(h1, tm), edge[0][2] = opposite(h2, tm);
    }
    for(int p = 0; p < r.count; ++p) {
      const double bp = r.coefficient[std::size_t(p)];
      const int vp = r.vertex[std::size_t(p)];
      for(int a = 0; a < 2; ++a) S.rhs(2 * vp + a, 0) += w * bp * r.target[std::size_t(a)];
      for(int q = 0; q < r.count; ++q) {
        const double x = w * bp * r.coefficient[std::size_t(q)];
        if(p == q) {
          for(int a = 0; a < 2; ++a) S.add(S.diagonal[std::size_t(vp)][std::size_t(a)], x);
        } else {
          const auto e = get(offsets, edge[q][p]); // column of corner q, row of corner p
          S.add(e.uu, x);
          S.add(e.vv, x);
        }
      }
    }
  }
}

// The hard constraints that are not pins, as rows over the unknowns of the system that is
// solved (`Scalar` complex: one row per constraint over the vertices; double: two rows, u and v,
// over the unknowns 2i and 2i + 1), with the pinned corners moved to the targets.
template <typename Scalar>
struct Hard_rows
{
  std::vector<std::vector<std::pair<Eigen::Index, double>>> entries;
  std::vector<Scalar> target;
  std::vector<std::size_t> item;
};

template <typename Scalar, typename TM>
Result hard_rows(const std::vector<Constraint_row<TM>>& rows, const std::vector<std::pair<int, std::array<double, 2>>>& pins,
                 std::size_t n, Hard_rows<Scalar>& out)
{
  constexpr bool complex = !std::is_same_v<Scalar, double>;
  if(std::none_of(rows.begin(), rows.end(), [](const auto& r) { return r.hard && !r.is_pin(); })) return Result();
  std::vector<char> is_pinned(n, 0);
  std::vector<std::array<double, 2>> fixed(n, {0., 0.});
  double scale = 1;
  for(const auto& p : pins) {
    is_pinned[std::size_t(p.first)] = 1;
    fixed[std::size_t(p.first)] = p.second;
    scale = std::max({scale, std::abs(p.second[0]), std::abs(p.second[1])});
  }
  for(const auto& r : rows) {
    if(!r.hard || r.is_pin()) continue;
    std::vector<std::pair<Eigen::Index, double>> free_part;
    std::array<double, 2> t = r.target;
    for(int i = 0; i < r.count; ++i) {
      const int v = r.vertex[std::size_t(i)];
      const double b = r.coefficient[std::size_t(i)];
      if(is_pinned[std::size_t(v)]) {
        for(int a = 0; a < 2; ++a) t[std::size_t(a)] -= b * fixed[std::size_t(v)][std::size_t(a)];
      } else if(b != 0) {
        free_part.emplace_back(v, b);
      }
    }
    if(free_part.empty()) {
      if(std::max(std::abs(t[0]), std::abs(t[1])) <= 1e-12 * std::max({scale, std::abs(r.target[0]), std::abs(r.target[1])}))
        continue; // the pins meet it
      return Result(Status::Invalid_option, "constraint " + std::to_string(r.item) +
                                              ": every corner of its face is pinned, and the pins do not meet it");
    }
    if constexpr(complex) {
      out.entries.push_back(free_part);
      out.target.push_back(Scalar(t[0], t[1]));
      out.item.push_back(r.item);
    } else {
      for(int a = 0; a < 2; ++a) {
        std::vector<std::pair<Eigen::Index, double>> e;
        for(const auto& [v, b] : free_part) e.emplace_back(2 * v + a, b);
        out.entries.push_back(std::move(e));
        out.target.push_back(t[std::size_t(a)]);
        out.item.push_back(r.item);
      }
    }
  }
  return Result();
}

// Solves A x = rhs under the rows C x = t (Desbrun et al. 2002: the saddle-point system
// [A C^T; C 0] [x; lambda] = [rhs; t]) by the Schur complement through the factorization of A
// that `solve(B, X)` applies: one solve of k + 1 columns gives x0 = A^-1 rhs and Y = A^-1 C^T,
// then the k x k system (C Y) lambda = C x0 - t and x = x0 - Y lambda. A few corrections with
// the same Y and LU bring C x to t to rounding, whatever the conditioning of the complement.
template <typename Scalar, typename Vector, typename Solve>
Result solve_with_hard_rows(const Hard_rows<Scalar>& C, const Vector& rhs, Solve solve, Vector& x)
{
  using Matrix = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;
  const Eigen::Index N = rhs.rows(), k = Eigen::Index(C.entries.size());
  Matrix B = Matrix::Zero(N, k + 1);
  B.col(0) = rhs.col(0);
  for(Eigen::Index j = 0; j < k; ++j)
    for(const auto& [m, c] : C.entries[std::size_t(j)]) B(m, 1 + j) = c;
  Matrix X;
  if(!solve(B, X)) return Result(Status::Solver_failure, "the solve failed or gave non-finite values");
  const Matrix Y = X.rightCols(k);
  Matrix Sc = Matrix::Zero(k, k);
  for(Eigen::Index j = 0; j < k; ++j)
    for(const auto& [m, c] : C.entries[std::size_t(j)]) Sc.row(j) += c * Y.row(m);
  const Eigen::FullPivLU<Matrix> lu(Sc);
  if(lu.rank() < k)
    return Result(Status::Invalid_option,
                  "the hard constraints are not independent (two at one point, or more than the map can meet)");
  x = X.col(0);
  Matrix residual(k, 1);
  for(int pass = 0; pass < 3; ++pass) {
    double largest = 0, size = 0;
    for(Eigen::Index j = 0; j < k; ++j) {
      Scalar s = -C.target[std::size_t(j)];
      for(const auto& [m, c] : C.entries[std::size_t(j)]) s += c * x(m, 0);
      residual(j, 0) = s;
      largest = std::max(largest, std::abs(s));
      size = std::max(size, std::abs(C.target[std::size_t(j)]));
    }
    if(pass > 0 && largest <= 1e-14 * std::max(size, 1.)) break;
    x.col(0) -= Y * lu.solve(residual);
  }
  if(!x.allFinite()) return Result(Status::Solver_failure, "the constrained solve gave non-finite values");
  return Result();
}

// A folded map under constraints: Status::Constraints_fold, and the message names up to three
// constraints nearest the faces at fault (those of invalid_uv_faces()): first those whose face,
// or a face around whose vertex, is at fault, then by the uv distance from where they landed to
// the nearest centroid of such a face.
template <typename TM, typename UvMap, typename NP>
void conclude_constraints(Result& r, const TM& tm, const UvMap& uv, const NP& np,
                          const std::vector<Constraint_row<TM>>& rows,
                          const std::vector<typename boost::graph_traits<TM>::vertex_descriptor>& vertex_of)
{
  if(rows.empty() || r.status() != Status::Invalid_map) return;
  using face_descriptor = typename boost::graph_traits<TM>::face_descriptor;
  const Validity_check level = to_validity_check(
    CGAL::parameters::choose_parameter(CGAL::parameters::get_parameter(np, internal_np::check_validity), Validity_check::full));
  const auto bad = invalid_uv_faces(tm, check_uv_validity(tm, uv, with_parameter<internal_np::check_validity_t>(np, level)));
  auto at_fault = face_map<char>(tm, 0);
  std::vector<std::array<double, 2>> centroids;
  for(face_descriptor f : bad) {
    put(at_fault, f, 1);
    std::array<double, 2> c{0., 0.};
    for(auto v : CGAL::vertices_around_face(halfedge(f, tm), tm)) {
      const auto p = get(uv, v);
      c[0] += CGAL::to_double(p.x()) / 3;
      c[1] += CGAL::to_double(p.y()) / 3;
    }
    centroids.push_back(c);
  }
  std::vector<std::pair<double, std::size_t>> near; // (distance, item); 0: on a face at fault
  for(const auto& row : rows) {
    bool inside = false;
    if(row.count == 3) inside = get(at_fault, row.face) != 0;
    else
      for(face_descriptor f : CGAL::faces_around_target(halfedge(vertex_of[std::size_t(row.vertex[0])], tm), tm))
        inside = inside || (f != boost::graph_traits<TM>::null_face() && get(at_fault, f));
    double d = 0;
    if(!inside) {
      std::array<double, 2> q{0., 0.};
      for(int i = 0; i < row.count; ++i) {
        const auto p = get(uv, vertex_of[std::size_t(row.vertex[std::size_t(i)])]);
        q[0] += row.coefficient[std::size_t(i)] * CGAL::to_double(p.x());
        q[1] += row.coefficient[std::size_t(i)] * CGAL::to_double(p.y());
      }
      d = std::numeric_limits<double>::infinity();
      for(const auto& c : centroids) d = std::min(d, std::hypot(q[0] - c[0], q[1] - c[1]));
    }
    near.emplace_back(d, row.item);
  }
  std::sort(near.begin(), near.end());
  std::string names;
  for(std::size_t i = 0; i < near.size() && i < 3; ++i) {
    names += (i ? ", constraint " : "constraint ") + std::to_string(near[i].second);
    names += near[i].first == 0 ? " (on a face at fault)" : " (uv distance " + std::to_string(near[i].first) + ")";
  }
  r.fail(Status::Constraints_fold, "the map under the constraints is not valid; nearest the faces at fault: " + names +
                                     "; " + r.message());
}

} // namespace internal
} // namespace Mesh_parameterization
} // namespace CGAL

#endif // CGAL_MESH_PARAMETERIZATION_CONSTRAINTS_INTERNAL_CONSTRAINED_SYSTEM_H
