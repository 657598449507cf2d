// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_GLOBAL_INTERNAL_HARMONIC_ONE_FORMS_H
#define CGAL_MESH_PARAMETERIZATION_GLOBAL_INTERNAL_HARMONIC_ONE_FORMS_H

// The pieces of global_conformal_map() (Gu & Yau 2003): one-forms as values on the edges, the
// dual cocycles of homology loops, their harmonic projection by the cotangent Laplacian, the
// per-face gradients that give the conjugates and the area distortion of a holomorphic form, and
// the integration of a closed form on the mesh cut into a disk.

#include <CGAL/Mesh_parameterization/internal/cotangent_laplacian.h>
#include <CGAL/Mesh_parameterization/internal/mollified_lengths.h>
#include <CGAL/Mesh_parameterization/internal/named_parameters_helpers.h>
#include <CGAL/Mesh_parameterization/solvers/eigen_solvers.h>

#include <CGAL/boost/graph/iterator.h>

#include <Eigen/Dense>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <deque>
#include <numbers>
#include <string>
#include <tuple>
#include <vector>

namespace CGAL {
namespace Mesh_parameterization {
namespace internal {

// n one-forms by their values on the edges: values(i, k) is the integral of form k along
// halfedge(e, tm), e the i-th edge of edges(tm). (The halfedge of an edge descriptor made by
// edge(h, tm) may be h itself, as with CGAL::Surface_mesh: the halfedges are numbered here.)
template <typename TM>
struct Edge_forms
{
  using halfedge_descriptor = typename boost::graph_traits<TM>::halfedge_descriptor;
  const TM& tm;
  decltype(halfedge_map<int>(std::declval<const TM&>(), 0)) row; // i + 1 along halfedge(e_i), -(i + 1) against
  Eigen::MatrixXd values;

  Edge_forms(const TM& m, std::size_t n) : tm(m), row(halfedge_map<int>(m, 0))
  {
    int i = 0;
    for(auto e : edges(tm)) {
      ++i;
      put(row, halfedge(e, tm), i);
      put(row, opposite(halfedge(e, tm), tm), -i);
    }
    values = Eigen::MatrixXd::Zero(i, Eigen::Index(n));
  }
  // the integral along h of the form with edge values x
  template <typename Vector>
  double value(const Vector& x, halfedge_descriptor h) const
  {
    const int i = get(row, h);
    return i > 0 ? x(i - 1) : -x(-i - 1);
  }
  double value(Eigen::Index k, halfedge_descriptor h) const { return value(values.col(k), h); }
};

// The dual cocycle of each simple loop (its halfedges head to tail): the differential, on the
// mesh cut along the loop, of the function that is 1 at the corners on the left of the loop
// (the faces of its halfedges) and 0 elsewhere; closed exactly (it telescopes around a face), 0
// on the loop's edges. Combined by the inverse of the matrix of periods (loop j, cocycle k), so
// that the integral of form k along loop j is delta_jk; false if that matrix is singular.
template <typename TM, typename Loops>
bool loop_cocycles(const TM& tm, const Loops& loops, Edge_forms<TM>& forms)
{
  using halfedge_descriptor = typename boost::graph_traits<TM>::halfedge_descriptor;
  const Eigen::Index n = Eigen::Index(loops.size());
  auto left = halfedge_map<char>(tm, 0);
  for(Eigen::Index k = 0; k < n; ++k) {
    const auto& loop = loops[std::size_t(k)];
    std::vector<halfedge_descriptor> marked;
    for(std::size_t i = 0; i < loop.size(); ++i) {
      // the corners at v = target(h_in) from face(h_in) round to face(h_out), crossing no edge
      // of the loop
      const halfedge_descriptor h_in = loop[i], h_out = loop[(i + 1) % loop.size()];
      for(halfedge_descriptor h = h_in;; h = opposite(next(h, tm), tm)) {
        put(left, h, 1);
        marked.push_back(h);
        if(next(h, tm) == h_out) break;
      }
    }
    Eigen::Index i = 0;
    for(auto e : edges(tm)) {
      const halfedge_descriptor h = halfedge(e, tm);
      forms.values(i++, k) = double(get(left, h)) - double(get(left, prev(h, tm)));
    }
    for(halfedge_descriptor h : marked) put(left, h, 0);
  }
  Eigen::MatrixXd P(n, n);
  for(Eigen::Index j = 0; j < n; ++j)
    for(Eigen::Index k = 0; k < n; ++k) {
      double p = 0;
      for(halfedge_descriptor h : loops[std::size_t(j)]) p += forms.value(k, h);
      P(j, k) = p;
    }
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(P);
  if(!lu.isInvertible()) return false;
  forms.values = forms.values * lu.inverse();
  return true;
}

// The co-differential of each form at each vertex: sum_j w_ij omega(i -> j), into `div`
// (vertices by number, forms by column).
template <typename TM, typename Numbering>
void codifferential(const TM& tm, const Cotangent_weights<TM>& w, const Edge_forms<TM>& forms, const Numbering& number,
                    Eigen::MatrixXd& div)
{
  div.setZero();
  for(auto v : vertices(tm)) {
    const int i = get(number, v);
    if(i < 0) continue;
    for(auto h : CGAL::halfedges_around_target(halfedge(v, tm), tm))
      for(Eigen::Index k = 0; k < forms.values.cols(); ++k) div(i, k) -= get(w.weight, h) * forms.value(k, h);
  }
}

// omega_k += d f_k with L f_k = delta omega_k, L the cotangent Laplacian grounded at the last
// vertex (the right-hand side sums to zero, so the solution is exact), factored once for all
// forms, with one step of iterative refinement. False with a message on a solver failure.
template <typename TM, typename Solver>
bool make_harmonic(const TM& tm, const Cotangent_weights<TM>& w, Solver& solver, Edge_forms<TM>& forms,
                   std::string& message)
{
  using vertex_descriptor = typename boost::graph_traits<TM>::vertex_descriptor;
  std::vector<vertex_descriptor> grounded; // the vertices with a face (isolated ones are left out)
  for(auto v : vertices(tm))
    if(halfedge(v, tm) != boost::graph_traits<TM>::null_halfedge()) grounded.push_back(v);
  grounded.pop_back();
  auto number = vertex_map<int>(tm, -1);
  for(std::size_t i = 0; i < grounded.size(); ++i) put(number, grounded[i], int(i));
  const Sparse_matrix L = laplacian_block(tm, grounded, number, w);
  if(!solver.factor(L)) {
    message = "the factorization of the grounded cotangent Laplacian failed (" + std::string(solver.name()) + ")";
    return false;
  }
  Dense_matrix B(L.rows(), forms.values.cols()), F, D;
  codifferential(tm, w, forms, number, B);
  if(!solver.solve(B, F) || !F.allFinite()) {
    message = "the harmonic projection failed (" + std::string(solver.name()) + ")";
    return false;
  }
  const Dense_matrix residual = B - L * F;
  if(solver.solve(residual, D) && D.allFinite()) F += D;
  auto f = [&](vertex_descriptor v, Eigen::Index k) {
    const int i = get(number, v);
    return i < 0 ? 0. : F(i, k);
  };
  Eigen::Index i = 0;
  for(auto e : edges(tm)) {
    const auto h = halfedge(e, tm);
    for(Eigen::Index k = 0; k < forms.values.cols(); ++k) forms.values(i, k) += f(target(h, tm), k) - f(source(h, tm), k);
    ++i;
  }
  return true;
}

// The largest |sum of a form around a face|.
template <typename TM>
double closedness_residual(const TM& tm, const Edge_forms<TM>& forms)
{
  double worst = 0;
  for(auto f : faces(tm))
    for(Eigen::Index k = 0; k < forms.values.cols(); ++k) {
      double s = 0;
      for(auto h : CGAL::halfedges_around_face(halfedge(f, tm), tm)) s += forms.value(k, h);
      worst = std::max(worst, std::abs(s));
    }
  return worst;
}

// The largest |sum_j w_ij omega(i -> j)| at a vertex (all vertices, the grounded one included).
template <typename TM>
double coclosedness_residual(const TM& tm, const Cotangent_weights<TM>& w, const Edge_forms<TM>& forms)
{
  auto number = vertex_map<int>(tm, -1);
  int i = 0;
  for(auto v : vertices(tm))
    if(halfedge(v, tm) != boost::graph_traits<TM>::null_halfedge()) put(number, v, i++);
  Eigen::MatrixXd div(i, forms.values.cols());
  codifferential(tm, w, forms, number, div);
  return div.size() == 0 ? 0. : div.cwiseAbs().maxCoeff();
}

// The gradients of the basis forms on each face, in the face's frame q0 = (0, 0), q1 = (x1, 0),
// q2 = (x2, y2) of its (mollified) edge lengths (q0, q1, q2 at source(h0), target(h0),
// target(next(h0)), h0 = halfedge(f)), and the areas: what the conjugates, the distortion and the
// zeros of a holomorphic form are computed from. Faces by their number in faces(tm).
template <typename TM>
struct Face_gradients
{
  Eigen::Index n = 0;                     // forms
  std::vector<double> area;               // of each face
  std::vector<std::array<double, 3>> frame; // x1, x2, y2 of each face
  Eigen::MatrixXd M;                      // rows 2f, 2f + 1: the gradients of the forms on face f
  Eigen::VectorXd weight;                 // rows 2f, 2f + 1: the area of face f
  double total_area = 0;

  template <typename VPM>
  Face_gradients(const TM& tm, const VPM& vpm, double offset, const Edge_forms<TM>& forms) : n(forms.values.cols())
  {
    const Eigen::Index nf = Eigen::Index(faces(tm).size());
    M.resize(2 * nf, n);
    weight.resize(2 * nf);
    Eigen::Index f = 0;
    for(auto fd : faces(tm)) {
      const auto h0 = halfedge(fd, tm), h1 = next(h0, tm);
      double x1 = 1, x2 = 0, y2 = 1;
      local_frame(to_array(get(vpm, source(h0, tm))), to_array(get(vpm, target(h0, tm))),
                  to_array(get(vpm, target(h1, tm))), offset, x1, x2, y2);
      for(Eigen::Index k = 0; k < n; ++k) {
        // f0 = 0, f1 = omega(h0), f2 = omega(h0) + omega(h1): g . (x1, 0) = f1, g . (x2, y2) = f2
        const double f1 = forms.value(k, h0), f2 = f1 + forms.value(k, h1);
        M(2 * f, k) = f1 / x1;
        M(2 * f + 1, k) = (f2 - M(2 * f, k) * x2) / y2;
      }
      frame.push_back({x1, x2, y2});
      area.push_back(0.5 * x1 * y2);
      weight(2 * f) = weight(2 * f + 1) = area.back();
      total_area += area.back();
      ++f;
    }
  }

  // the gradients turned by a quarter turn
  Eigen::MatrixXd turned(const Eigen::MatrixXd& X) const
  {
    Eigen::MatrixXd Y(X.rows(), X.cols());
    for(Eigen::Index r = 0; r < X.rows(); r += 2) Y.row(r) = -X.row(r + 1), Y.row(r + 1) = X.row(r);
    return Y;
  }

  // S with *omega_k ~ sum_l S(l, k) omega_l, *omega the gradient turned by a quarter turn: the
  // L2 projection G S = H; `residual` the largest relative L2 distance of a *omega_k to it
  Eigen::MatrixXd conjugate_matrix(double& residual) const
  {
    const Eigen::MatrixXd WM = weight.asDiagonal() * M;
    const Eigen::MatrixXd G = WM.transpose() * M, H = WM.transpose() * turned(M);
    const Eigen::MatrixXd S = G.ldlt().solve(H);
    residual = 0;
    const Eigen::MatrixXd projected = S.transpose() * G * S; // squared norms of the projections
    for(Eigen::Index k = 0; k < n; ++k)
      residual = std::max(residual, std::sqrt(std::max(0., 1 - projected(k, k) / G(k, k))));
    return S;
  }

  // mean(rho^2) / mean(rho)^2 of the form with real part a (conjugate part S a), rho the
  // conformal factor (|grad u|^2 + |grad v|^2) / 2 of each face, and its gradient in a if asked;
  // MS = M S
  double energy(const Eigen::VectorXd& a, const Eigen::MatrixXd& MS, Eigen::VectorXd* gradient = nullptr) const
  {
    const Eigen::VectorXd yu = M * a, yv = MS * a;
    Eigen::VectorXd rho(yu.size());
    double N = 0, D = 0;
    for(Eigen::Index r = 0; r < yu.size(); r += 2) {
      const double x = 0.5 * (yu(r) * yu(r) + yu(r + 1) * yu(r + 1) + yv(r) * yv(r) + yv(r + 1) * yv(r + 1));
      rho(r) = rho(r + 1) = x;
      N += weight(r) * x * x;
      D += weight(r) * x;
    }
    if(gradient) {
      // d rho_f = M_f^T yu_f + MS_f^T yv_f
      const Eigen::VectorXd c = (2 * weight.cwiseProduct(rho) / (D * D)).array() - 2 * N / (D * D * D) * weight.array();
      *gradient = total_area * (M.transpose() * c.cwiseProduct(yu) + MS.transpose() * c.cwiseProduct(yv));
    }
    return total_area * N / (D * D);
  }
  double area_distortion(const Eigen::VectorXd& a, const Eigen::MatrixXd& S) const
  {
    return std::sqrt(std::max(0., energy(a, M * S) - 1));
  }

  // The coefficients of least energy(): gradient descent on the unit sphere with backtracking,
  // from the best basis form; scaled so that the mean conformal factor is 1.
  Eigen::VectorXd least_area_distortion(const Eigen::MatrixXd& S) const
  {
    const Eigen::MatrixXd MS = M * S;
    Eigen::VectorXd a = Eigen::VectorXd::Unit(n, 0);
    double best = energy(a, MS);
    for(Eigen::Index k = 1; k < n; ++k) {
      const Eigen::VectorXd e = Eigen::VectorXd::Unit(n, k);
      if(const double x = energy(e, MS); x < best) best = x, a = e;
    }
    double step = 1;
    Eigen::VectorXd g;
    for(int iteration = 0; iteration < 500; ++iteration) {
      const double x = energy(a, MS, &g);
      g -= g.dot(a) * a; // on the tangent plane of the sphere
      if(g.norm() < 1e-12 * std::max(1., x)) break;
      bool moved = false;
      for(int tries = 0; tries < 40; ++tries, step *= 0.5) {
        const Eigen::VectorXd c = (a - step * g).normalized();
        const double y = energy(c, MS);
        if(y <= x - 1e-4 * step * g.squaredNorm()) {
          moved = x - y > 1e-13 * x;
          a = c;
          break;
        }
      }
      if(!moved) break;
      step *= 4;
    }
    // mean rho = 1
    const Eigen::VectorXd yu = M * a, yv = MS * a;
    const double D = 0.5 * (weight.dot(yu.cwiseAbs2()) + weight.dot(yv.cwiseAbs2()));
    return a * std::sqrt(total_area / D);
  }

  // The index of the gradient field of the form with coefficients a (per-face vectors) at each
  // vertex, in the order of vertices(tm): (T + K) / 2 pi, T its rotation going once around the
  // vertex through the faces laid out flat around it (the wrapped angle change across each
  // edge) and K the angle defect. They sum to the Euler characteristic (each edge's change is
  // counted once either way, and the defects sum to 2 pi chi); a zero of order k of a
  // holomorphic form is a saddle of index -k of the gradient of its real part.
  std::vector<int> indices(const TM& tm, const Eigen::VectorXd& a) const
  {
    constexpr double pi = std::numbers::pi;
    const Eigen::VectorXd y = M * a;
    auto face_number = face_map<int>(tm, 0);
    int fi = 0;
    for(auto f : faces(tm)) put(face_number, f, fi++);
    auto wrap = [&](double t) { return t - 2 * pi * std::round(t / (2 * pi)); };
    std::vector<int> result;
    for(auto v : vertices(tm)) {
      const auto start = halfedge(v, tm);
      if(start == boost::graph_traits<TM>::null_halfedge()) { // isolated
        result.push_back(0);
        continue;
      }
      double sum_alpha = 0, turn = 0, first = 0, last = 0;
      bool is_first = true;
      auto h = start;
      do {
        const auto f = face(h, tm);
        const int i = get(face_number, f);
        const auto h0 = halfedge(f, tm);
        const auto& [x1, x2, y2] = frame[std::size_t(i)];
        const std::array<std::array<double, 2>, 3> q{{{0, 0}, {x1, 0}, {x2, y2}}};
        // corners of v, a = source(h), b = target(next(h)) in the frame
        const int cv = h == h0 ? 1 : h == next(h0, tm) ? 2 : 0;
        const auto &pv = q[std::size_t(cv)], &pa = q[std::size_t((cv + 2) % 3)], &pb = q[std::size_t((cv + 1) % 3)];
        const double sx = pb[0] - pv[0], sy = pb[1] - pv[1], ex = pa[0] - pv[0], ey = pa[1] - pv[1];
        const double gx = y(2 * i), gy = y(2 * i + 1);
        const double alpha = std::atan2(sx * ey - sy * ex, sx * ex + sy * ey);
        const double angle = sum_alpha + std::atan2(sx * gy - sy * gx, sx * gx + sy * gy); // in the layout
        if(is_first) first = angle, is_first = false;
        else turn += wrap(angle - last);
        last = angle;
        sum_alpha += alpha;
        h = prev(opposite(h, tm), tm); // the next corner counterclockwise
      } while(h != start);
      turn += wrap(first + sum_alpha - last);
      result.push_back(int(std::lround((turn + 2 * pi - sum_alpha) / (2 * pi))));
    }
    return result;
  }
};

// The uv of every corner (halfedge with a face) of the integral of the closed form (du, dv) on
// tm cut along `seams` into a disk: the corners around a vertex between two seams (a wedge) get
// one uv, found from a neighbouring wedge across a face, breadth first from the first corner.
template <typename TM, typename SeamEdgeMap>
auto integrate_on_cut_mesh(const TM& tm, const SeamEdgeMap& seams, const Edge_forms<TM>& forms, const Eigen::VectorXd& du,
                           const Eigen::VectorXd& dv)
{
  using halfedge_descriptor = typename boost::graph_traits<TM>::halfedge_descriptor;
  auto uv = halfedge_map<std::array<double, 2>>(tm, {0., 0.});
  auto wedge = halfedge_map<int>(tm, -1);
  std::vector<std::vector<halfedge_descriptor>> corners; // of each wedge
  // a wedge starts after a seam: rotating around target(h), h -> opposite(next(h)) crosses next(h)
  auto is_seam = [&](halfedge_descriptor h) { return bool(get(seams, edge(h, tm))); };
  for(auto v : vertices(tm)) {
    const halfedge_descriptor hv = halfedge(v, tm);
    if(hv == boost::graph_traits<TM>::null_halfedge()) continue; // isolated
    std::vector<halfedge_descriptor> starts;
    for(auto h : CGAL::halfedges_around_target(hv, tm))
      if(is_seam(h)) starts.push_back(h);
    if(starts.empty()) starts.push_back(hv);
    for(halfedge_descriptor s : starts) {
      const int id = int(corners.size());
      corners.emplace_back();
      for(halfedge_descriptor h = s;; h = opposite(next(h, tm), tm)) {
        put(wedge, h, id);
        corners.back().push_back(h);
        if(is_seam(next(h, tm)) || opposite(next(h, tm), tm) == s) break;
      }
    }
  }
  std::vector<std::array<double, 2>> at(corners.size(), {0., 0.});
  std::vector<char> known(corners.size(), 0);
  std::deque<int> queue{0};
  known[0] = 1;
  while(!queue.empty()) {
    const int c = queue.front();
    queue.pop_front();
    for(halfedge_descriptor h : corners[std::size_t(c)]) {
      // the corners of face(h) at target(next(h)) and at source(h)
      const halfedge_descriptor g = next(h, tm);
      for(const auto& [corner, sign, along] : {std::tuple{g, 1., g}, std::tuple{prev(h, tm), -1., h}}) {
        const int d = get(wedge, corner);
        if(known[std::size_t(d)]) continue;
        known[std::size_t(d)] = 1;
        at[std::size_t(d)] = {at[std::size_t(c)][0] + sign * forms.value(du, along),
                              at[std::size_t(c)][1] + sign * forms.value(dv, along)};
        queue.push_back(d);
      }
    }
  }
  for(auto h : halfedges(tm))
    if(get(wedge, h) >= 0) put(uv, h, at[std::size_t(get(wedge, h))]);
  return uv;
}

} // namespace internal
} // namespace Mesh_parameterization
} // namespace CGAL

#endif // CGAL_MESH_PARAMETERIZATION_GLOBAL_INTERNAL_HARMONIC_ONE_FORMS_H
