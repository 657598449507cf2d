// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_ANGLE_SPACE_INTERNAL_ANGLE_SYSTEM_H
#define CGAL_MESH_PARAMETERIZATION_ANGLE_SPACE_INTERNAL_ANGLE_SYSTEM_H

// What ABF and ABF++ share (course ch. 5): the corners and their optimal angles, the numbering
// of the constraint rows, the safeguarded iteration with the convex-border active set, the
// residuals, and the end of a run (solved angles out, uv through angles_to_uv).
//
// Corner 3t + k is the corner of face t at target(h_k), with h_0 = halfedge(f), h_1 = next(h_0),
// h_2 = next(h_1). In face t, the corner after 3t + k is 3t + (k + 1) % 3 (at target(next(h_k)))
// and the one before it 3t + (k + 2) % 3. By the sine rule, going around the vertex of corner c
// from the edge h_k to the edge next(h_k) multiplies the length by sin(prev) / sin(next): eq.
// 5.3 asks that the products of these ratios around an interior vertex be 1.

#include <CGAL/Mesh_parameterization/angle_space/angle_space_result.h>
#include <CGAL/Mesh_parameterization/angle_space/angles_to_uv.h>
#include <CGAL/Mesh_parameterization/border/border_loops.h>
#include <CGAL/Mesh_parameterization/free_border/internal/flip_repair.h>
#include <CGAL/Mesh_parameterization/internal/mollified_lengths.h>
#include <CGAL/Mesh_parameterization/internal/named_parameters_helpers.h>
#include <CGAL/Mesh_parameterization/internal/one_ring.h>
#include <CGAL/Mesh_parameterization/validity/check_input_mesh.h>

#include <CGAL/boost/graph/helpers.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

namespace CGAL {
namespace Mesh_parameterization {
namespace internal {

// The default weight of an angle in the energy: 1 / beta^2 (Sheffer & de Sturler 2001).
struct Inverse_square_angle_weight
{
  double operator()(double beta) const { return 1. / (beta * beta); }
};

template <typename TM>
struct Angle_problem
{
  using halfedge_descriptor = typename boost::graph_traits<TM>::halfedge_descriptor;
  using vertex_descriptor = typename boost::graph_traits<TM>::vertex_descriptor;

  std::size_t face_count = 0;
  std::vector<halfedge_descriptor> corner_halfedge; // 3t + k -> h_k of face t
  std::vector<int> corner_vertex;                   // 3t + k -> index of target(h_k)
  std::vector<double> beta, weight;                 // optimal angle and weight of each corner
  std::vector<vertex_descriptor> vertex_of;         // index -> vertex
  std::vector<char> interior;                       // the vertex is not on a border
  std::vector<double> angle_sum;                    // the angle sum of an interior vertex: 2 pi, or
                                                    // its cone angle (abf_plus_plus_with_cones())
  // On a closed mesh, the interior vertex whose rows are implied by the others' (-1: none): the
  // angle sums of the faces and of the other vertices give its sum (Gauss-Bonnet), and the log
  // ratios of the sines of all the vertices sum to 0 identically, so its two rows would make the
  // system singular.
  int implied_vertex = -1;
  std::vector<char> on_convex_loop;                 // on the loop kept convex (convex_border)
  std::vector<char> convex_active;                  // its angle sum is constrained (active set)
  double convex_margin = 0;                         // the exterior angle of an active vertex
  // constraint rows besides the triangles: an interior vertex has two (planarity, then
  // reconstruction) from row_start, an active convex-border vertex one (its angle sum)
  std::vector<int> row_start;
  int row_count = 0;

  std::size_t corner_count() const { return 3 * face_count; }
  std::size_t vertex_count() const { return vertex_of.size(); }
  int rows_of(int v) const
  {
    return interior[std::size_t(v)] ? (v == implied_vertex ? 0 : 2) : convex_active[std::size_t(v)] ? 1 : 0;
  }
  // the angle sum a row's vertex must reach
  double planarity_target(int v) const
  {
    return interior[std::size_t(v)] ? angle_sum[std::size_t(v)] : std::numbers::pi - convex_margin;
  }
  void number_rows()
  {
    row_start.assign(vertex_count(), -1);
    row_count = 0;
    for(std::size_t v = 0; v < vertex_count(); ++v) {
      const int n = rows_of(int(v));
      if(n > 0) row_start[v] = row_count;
      row_count += n;
    }
  }
};

// The iterate: the angles and the Lagrange multipliers of the triangle constraints and of the
// rows of Angle_problem.
struct Angle_state
{
  std::vector<double> alpha, tri, rows;
};

// The angle sum of every interior vertex in a plane map: 2 pi.
struct Flat_angle_sum
{
  template <typename V>
  double operator()(const V&) const { return 2 * std::numbers::pi; }
};

// Corners, optimal angles (the 3D angles, scaled at each interior vertex so that they sum to
// its target angle_sum(v), 2 pi but at cones), weights, the loop kept convex. The mesh has been
// checked; the 3D angles are those of the edge lengths lengthened by `length_offset` (intrinsic
// mollification), so that a zero-area face has angles in (0, pi) too.
template <typename TM, typename VPM, typename NP, typename AngleSum = Flat_angle_sum>
Result set_up_angle_problem(const TM& tm, const VPM& vpm, const NP& np, Angle_problem<TM>& P,
                            double length_offset = 0, const AngleSum& angle_sum = AngleSum())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  const auto weight_of = choose_parameter(get_parameter(np, internal_np::angle_weights), Inverse_square_angle_weight{});
  const bool convex = choose_parameter(get_parameter(np, internal_np::convex_border), false);

  auto index = vertex_map<int>(tm, -1);
  for(auto v : vertices(tm)) {
    if(halfedge(v, tm) == boost::graph_traits<TM>::null_halfedge()) continue;
    put(index, v, int(P.vertex_of.size()));
    P.vertex_of.push_back(v);
    P.interior.push_back(is_border(v, tm) ? 0 : 1);
    P.angle_sum.push_back(double(angle_sum(v)));
  }
  P.corner_halfedge.clear();
  P.corner_halfedge.reserve(3 * std::size_t(num_faces(tm)));
  for(auto f : faces(tm)) {
    const auto h0 = halfedge(f, tm);
    P.corner_halfedge.push_back(h0);
    P.corner_halfedge.push_back(next(h0, tm));
    P.corner_halfedge.push_back(next(next(h0, tm), tm));
  }
  P.face_count = P.corner_halfedge.size() / 3;
  P.corner_vertex.resize(P.corner_count());
  P.beta.resize(P.corner_count());
  std::vector<double> sum(P.vertex_count(), 0.);
  auto point = [&](auto v) {
    const auto a = to_array(get(vpm, v));
    return Eigen::Vector3d(a[0], a[1], a[2]);
  };
  for(std::size_t c = 0; c < P.corner_count(); ++c) {
    const auto h = P.corner_halfedge[c];
    const int v = get(index, target(h, tm));
    P.corner_vertex[c] = v;
    P.beta[c] = angle_at(point(target(h, tm)), point(source(h, tm)), point(target(next(h, tm), tm)), length_offset);
    sum[std::size_t(v)] += P.beta[c];
  }
  // A vertex whose scaled angles would reach pi (a cone much wider than the 3D angles around it,
  // or a needle's tip): its angles are scaled so as to sum to the target with none above 0.9 pi
  // (or all at 0.9 pi, if that is short of the target; the constraints then take them there).
  std::vector<std::vector<std::size_t>> capped_corners;
  std::vector<int> capped(P.vertex_count(), -1); // vertex index -> its entry in capped_corners
  for(std::size_t c = 0; c < P.corner_count(); ++c) {
    const std::size_t v = std::size_t(P.corner_vertex[c]);
    if(!P.interior[v]) continue;
    if(P.beta[c] * P.angle_sum[v] / sum[v] < std::numbers::pi) continue;
    if(capped[v] < 0) {
      capped[v] = int(capped_corners.size());
      capped_corners.emplace_back();
    }
  }
  if(!capped_corners.empty())
    for(std::size_t c = 0; c < P.corner_count(); ++c)
      if(const int k = capped[std::size_t(P.corner_vertex[c])]; k >= 0) capped_corners[std::size_t(k)].push_back(c);
  for(std::size_t c = 0; c < P.corner_count(); ++c)
    if(const std::size_t v = std::size_t(P.corner_vertex[c]); P.interior[v] && capped[v] < 0)
      P.beta[c] *= P.angle_sum[v] / sum[v];
  for(const auto& corners : capped_corners) {
    const double cap = 0.9 * std::numbers::pi, target = P.angle_sum[std::size_t(P.corner_vertex[corners.front()])];
    std::vector<char> at_cap(corners.size(), 0);
    for(bool changed = true; changed;) {
      changed = false;
      double free_sum = 0, left = target;
      for(std::size_t i = 0; i < corners.size(); ++i)
        if(at_cap[i]) left -= cap;
        else free_sum += P.beta[corners[i]];
      const double factor = free_sum > 0 ? std::max(left, 0.) / free_sum : 0;
      for(std::size_t i = 0; i < corners.size(); ++i)
        if(!at_cap[i] && P.beta[corners[i]] * factor > cap) at_cap[i] = 1, changed = true;
      if(!changed)
        for(std::size_t i = 0; i < corners.size(); ++i) P.beta[corners[i]] = at_cap[i] ? cap : P.beta[corners[i]] * factor;
    }
  }
  P.weight.resize(P.corner_count());
  for(std::size_t c = 0; c < P.corner_count(); ++c) {
    if(!(P.beta[c] > 0) || !(P.beta[c] < std::numbers::pi))
      return Result(Status::Degenerate_face, "a face has an angle of 0 or pi in floating point"
                                             " (mollification_factor 0 or too small)");
    P.weight[c] = double(weight_of(P.beta[c]));
    if(!std::isfinite(P.weight[c]) || !(P.weight[c] > 0))
      return Result(Status::Invalid_option, "the angle weights must be positive and finite");
  }
  P.on_convex_loop.assign(P.vertex_count(), 0);
  P.convex_active.assign(P.vertex_count(), 0);
  if(convex) {
    const auto loop = border_loop_vertices(longest_border_halfedge(tm, vpm), tm);
    for(auto v : loop) P.on_convex_loop[std::size_t(get(index, v))] = 1;
    // a quarter of the mean exterior angle: the active vertices can never take all of 2 pi
    P.convex_margin = std::numbers::pi / (2. * double(loop.size()));
  }
  P.number_rows();
  return Result();
}

// The longest step t <= 1 along (d_alpha) that keeps every angle in (0, pi), leaving at least a
// tenth of the distance to 0 or pi (the fraction-to-the-boundary rule of interior point methods).
inline double positive_step(const std::vector<double>& alpha, const std::vector<double>& d_alpha)
{
  double t = 1;
  for(std::size_t c = 0; c < alpha.size(); ++c) {
    const double a = alpha[c], d = d_alpha[c];
    if(a + d < 0.1 * a) t = std::min(t, 0.9 * a / -d);
    else if(a + d > std::numbers::pi - 0.1 * (std::numbers::pi - a)) t = std::min(t, 0.9 * (std::numbers::pi - a) / d);
  }
  return t;
}

// Activates the vertices of the convex loop whose exterior angle is below half the margin.
// Their multipliers start at 0. Returns the number of vertices activated.
template <typename TM>
std::size_t activate_reflex_border_vertices(Angle_problem<TM>& P, Angle_state& S)
{
  std::vector<double> sum(P.vertex_count(), 0.);
  for(std::size_t c = 0; c < P.corner_count(); ++c) sum[std::size_t(P.corner_vertex[c])] += S.alpha[c];
  std::size_t added = 0;
  for(std::size_t v = 0; v < P.vertex_count(); ++v)
    if(P.on_convex_loop[v] && !P.convex_active[v] && std::numbers::pi - sum[v] < 0.5 * P.convex_margin) {
      P.convex_active[v] = 1;
      ++added;
    }
  if(added == 0) return 0;
  const std::vector<int> old_start = P.row_start;
  std::vector<double> old_rows = S.rows;
  P.number_rows();
  S.rows.assign(std::size_t(P.row_count), 0.);
  for(std::size_t v = 0; v < P.vertex_count(); ++v)
    if(old_start[v] >= 0)
      for(int k = 0; k < P.rows_of(int(v)); ++k) S.rows[std::size_t(P.row_start[v] + k)] = old_rows[std::size_t(old_start[v] + k)];
  return added;
}

// The residuals of eqs. 5.1-5.3 (the last in logarithms) and the extreme angles, into r.
template <typename TM>
void measure_angle_residuals(const Angle_problem<TM>& P, const std::vector<double>& alpha, Angle_space_result& r)
{
  std::vector<double> sum(P.vertex_count(), 0.), log_ratio(P.vertex_count(), 0.);
  r.triangle_residual = 0;
  r.smallest_angle = std::numbers::pi;
  r.largest_angle = 0;
  for(std::size_t t = 0; t < P.face_count; ++t) {
    double s = 0;
    for(std::size_t k = 0; k < 3; ++k) {
      const std::size_t c = 3 * t + k;
      s += alpha[c];
      r.smallest_angle = std::min(r.smallest_angle, alpha[c]);
      r.largest_angle = std::max(r.largest_angle, alpha[c]);
      const std::size_t v = std::size_t(P.corner_vertex[c]);
      sum[v] += alpha[c];
      log_ratio[v] += std::log(std::sin(alpha[3 * t + (k + 1) % 3])) - std::log(std::sin(alpha[3 * t + (k + 2) % 3]));
    }
    r.triangle_residual = std::max(r.triangle_residual, std::abs(s - std::numbers::pi));
  }
  r.planarity_residual = 0;
  r.reconstruction_residual = 0;
  for(std::size_t v = 0; v < P.vertex_count(); ++v)
    if(P.interior[v]) {
      r.planarity_residual = std::max(r.planarity_residual, std::abs(sum[v] - P.angle_sum[v]));
      r.reconstruction_residual = std::max(r.reconstruction_residual, std::abs(log_ratio[v]));
    }
  r.convex_border_constraints = std::size_t(std::count(P.convex_active.begin(), P.convex_active.end(), 1));
}

// How the iteration of an angle-space method ended.
struct Angle_iteration_end
{
  bool converged = false, diverged = false;
  double smallest_gradient = std::numeric_limits<double>::infinity();
};

// The iteration of an angle-space method from the state S of the problem P. `Method` is the
// iteration of ABF or ABF++:
//   void rows_changed(const Angle_problem&)       the constraint rows were renumbered
//   double gradient(const Angle_problem&, const Angle_state&)
//                                                  the norm of the gradient of the Lagrangian
//   bool step(const Angle_problem&, const Angle_state&, Angle_state& d)
//                                                  the (Gauss-)Newton step at the state of the
//                                                  last gradient(); false: the solver failed
//   std::string solver_name(), std::size_t system_size(), std::size_t system_nonzeros()
// The iteration stops when the gradient norm is below `tolerance` or after
// `maximum_iterations` steps; with `convex_border`, reflex border vertices are then constrained
// and the iteration goes on from the same state, until no vertex is reflex. False when it
// failed (r says why); else the figures of the iteration and the residuals are in r.
template <typename TM, typename NP, typename Method>
bool iterate_angles(Angle_problem<TM>& P, Angle_state& S, Angle_state& D, Method& method, const NP& np,
                    double tolerance, Angle_space_result& r, Angle_iteration_end& end)
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  const std::size_t maximum_iterations = choose_parameter(get_parameter(np, internal_np::maximum_iterations), 50);
  const bool keep_positive = choose_parameter(get_parameter(np, internal_np::keep_angles_positive), true);
  const auto callback = choose_parameter(get_parameter(np, internal_np::iteration_callback), [](std::size_t, double) {});
  bool& converged = end.converged;
  bool& diverged = end.diverged;
  double& smallest_gradient = end.smallest_gradient;
  {
    Phase_timer timer(r.outcome);
    for(;;) { // a round of the active set
      for(std::size_t k = 0;; ++k) {
        r.gradient_norm = method.gradient(P, S);
        if(!std::isfinite(r.gradient_norm)) {
          r.fail(Status::Solver_failure, "the gradient of the Lagrangian is not finite");
          return false;
        }
        if(k > 0) callback(r.iterations, r.gradient_norm);
        converged = r.gradient_norm < tolerance;
        if(converged) {
          // A Newton step can end below the tolerance with constraint residuals up to 4e-7
          // (nefertiti.off; its linearization error): the gradient norm does not tell them apart
          // from the angle part. One more step, while they are above a hundredth of the
          // tolerance (cheap: near the solution a step is a few triangular solves).
          measure_angle_residuals(P, S.alpha, r);
          converged = std::max({r.triangle_residual, r.planarity_residual, r.reconstruction_residual}) <
                      std::max(1e-2 * tolerance, 1e-11);
        }
        // A gradient 10^4 times the smallest one seen: the steps run into the positivity
        // safeguard again and again, the multipliers grow tenfold per step (a closed cow cut
        // along one short path: 21 to 6e23 in 50 steps). Stop rather than iterate on.
        smallest_gradient = std::min(smallest_gradient, r.gradient_norm);
        diverged = r.gradient_norm > 1e4 * smallest_gradient;
        if(converged || diverged || k == maximum_iterations) break;
        if(!method.step(P, S, D)) {
          r.solver = method.solver_name();
          const auto active = std::count(P.convex_active.begin(), P.convex_active.end(), 1);
          r.fail(Status::Solver_failure,
                 "the factorization of the " + r.method + " system failed (" + r.solver + ")" +
                   (active > 0 ? " with " + std::to_string(active) +
                                   " convex-border constraints, which may be too many for this border; try without convex_border"
                               : std::string()));
          return false;
        }
        const double t = keep_positive ? positive_step(S.alpha, D.alpha) : 1.;
        for(std::size_t c = 0; c < S.alpha.size(); ++c) S.alpha[c] += t * D.alpha[c];
        for(std::size_t i = 0; i < S.tri.size(); ++i) S.tri[i] += t * D.tri[i];
        for(std::size_t i = 0; i < S.rows.size(); ++i) S.rows[i] += t * D.rows[i];
        ++r.iterations;
        if(!keep_positive) {
          const auto bad = std::count_if(S.alpha.begin(), S.alpha.end(),
                                         [](double a) { return !(a > 0 && a < std::numbers::pi); });
          if(bad > 0) {
            r.solver = method.solver_name();
            measure_angle_residuals(P, S.alpha, r);
            r.fail(Status::Non_positive_angle, std::to_string(bad) + " angles left (0, pi) at iteration " +
                                                 std::to_string(r.iterations) + "; keep_angles_positive(true) shortens the steps");
            return false;
          }
        }
      }
      if(!converged || P.convex_margin == 0 || activate_reflex_border_vertices(P, S) == 0) break;
      smallest_gradient = std::numeric_limits<double>::infinity(); // new constraints: a new start
      method.rows_changed(P);
    }
    timer.lap("iterations");
  }
  r.solver = method.solver_name();
  r.unknowns = method.system_size();
  r.nonzeros = method.system_nonzeros();
  if constexpr(requires { method.newton_steps(); }) r.newton_steps = method.newton_steps();
  else r.newton_steps = r.iterations;
  if(!converged) measure_angle_residuals(P, S.alpha, r); // else measured by the convergence test
  return true;
}

// The status of a map written from angles that did not converge (r a success so far); `why`
// tells what may make the iteration diverge.
inline void conclude_angle_iteration(Angle_space_result& r, const Angle_iteration_end& end, double tolerance,
                                     const std::string& why = "with this border the angles cannot stay near the 3D "
                                                              "ones; a longer cut (distortion_driven_cut()) leaves "
                                                              "less curvature to the border")
{
  if(r && end.diverged)
    r.fail(Status::Not_converged,
           "the iteration diverges (gradient norm " + std::to_string(r.gradient_norm) + " after " +
             std::to_string(r.iterations) + " steps, down to " + std::to_string(end.smallest_gradient) +
             " before): " + why);
  else if(r && !end.converged)
    r.fail(Status::Not_converged, "the gradient norm is " + std::to_string(r.gradient_norm) + " after " +
                                    std::to_string(r.iterations) + " iterations (tolerance " +
                                    std::to_string(tolerance) + "); the uv are those of the last angles");
}

// A run of an angle-space method (`Method` as iterate_angles() takes it). It comes in an
// optional, which is emptied after the last step: its matrices and factorization are freed
// before the conversion to uv.
template <typename TM, typename UvMap, typename NP, typename Method>
Angle_space_result run_angle_method(const TM& tm, UvMap uv, const NP& np, std::string name,
                                    std::optional<Method>& iteration)
{
  Method& method = *iteration;
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  Angle_space_result r;
  r.method = std::move(name);
  if(std::string m; refuses_constraints<NP>(r.method, m)) {
    r.fail(Status::Invalid_option, m);
    return r;
  }
  const auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                    get_const_property_map(CGAL::vertex_point, tm));
  const double tolerance = choose_parameter(get_parameter(np, internal_np::tolerance), 1e-6);
  {
    Phase_timer timer(r.outcome);
    if(Outcome c = check_input_mesh(tm, Topology_requirement::Has_border, np); !c) {
      r.fail(c.status(), c.message());
      return r;
    }
    if(!(tolerance > 0) || !std::isfinite(tolerance)) {
      r.fail(Status::Invalid_option, "the tolerance must be positive and finite");
      return r;
    }
    r.mollification_offset = mollification_offset(tm, vpm, mollification_factor(np));
    timer.lap("input checks");
  }

  Angle_problem<TM> P;
  Angle_state S, D;
  {
    Phase_timer timer(r.outcome);
    if(Result s = set_up_angle_problem(tm, vpm, np, P, r.mollification_offset); !s) {
      r.fail(s.status(), s.message());
      return r;
    }
    S.alpha = P.beta;
    S.tri.assign(P.face_count, 0.);
    S.rows.assign(std::size_t(P.row_count), 0.);
    method.rows_changed(P);
    timer.lap("set-up");
  }
  Angle_iteration_end end;
  if(!iterate_angles(P, S, D, method, np, tolerance, r, end)) return r;

  auto angles = halfedge_map<double>(tm, 0.);
  for(std::size_t c = 0; c < P.corner_count(); ++c) put(angles, P.corner_halfedge[c], S.alpha[c]);
  if constexpr(has_parameter<NP, internal_np::corner_angle_map_t>()) {
    auto out = CGAL::parameters::get_parameter(np, internal_np::corner_angle_map);
    for(std::size_t c = 0; c < P.corner_count(); ++c) put(out, P.corner_halfedge[c], S.alpha[c]);
  }
  // The conversion allocates a system of its own: the memory of the iterations, given back
  // first, is where it goes, instead of pages the system would have to fault in afresh.
  iteration.reset();
  P = Angle_problem<TM>();
  S = D = Angle_state();
  const std::string iterate_solver = r.solver;
  const std::size_t iterate_unknowns = r.unknowns, iterate_nonzeros = r.nonzeros;
  solve_uv_from_angles(tm, angles, uv, np, r);
  // the figures of the iterations, not of the final LSCM solve
  r.solver = iterate_solver + " (iterations), " + r.solver + " (angles to uv)";
  r.unknowns = iterate_unknowns;
  r.nonzeros = iterate_nonzeros;
  conclude_angle_iteration(r, end, tolerance);
  conclude_validity(r);
  // with repair_flips, a folded map is relaxed towards the triangles of the solved angles
  repair_flips(tm, uv, np, [&](auto h0, double& x1, double& x2, double& y2) {
    return angle_triangle(tm, angles, h0, x1, x2, y2);
  }, r);
  return r;
}

} // namespace internal
} // namespace Mesh_parameterization
} // namespace CGAL

#endif
