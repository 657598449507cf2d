// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_FREE_BORDER_BOUNDARY_FIRST_FLATTENING_H
#define CGAL_MESH_PARAMETERIZATION_FREE_BORDER_BOUNDARY_FIRST_FLATTENING_H

/// \file boundary_first_flattening.h
/// Boundary first flattening (Sawhney & Crane 2017): a conformal map of a disk whose border is
/// free (least area distortion), a circle or a convex polygon.

#include <CGAL/Mesh_parameterization/border/border_loops.h>
#include <CGAL/Mesh_parameterization/border/border_map.h>
#include <CGAL/Mesh_parameterization/border/border_shapes.h>
#include <CGAL/Mesh_parameterization/concepts.h>
#include <CGAL/Mesh_parameterization/internal/cotangent_laplacian.h>
#include <CGAL/Mesh_parameterization/internal/mollified_lengths.h>
#include <CGAL/Mesh_parameterization/internal/named_parameters_helpers.h>
#include <CGAL/Mesh_parameterization/metrics/quality_verdict.h>
#include <CGAL/Mesh_parameterization/parameters.h>
#include <CGAL/Mesh_parameterization/result.h>
#include <CGAL/Mesh_parameterization/solvers/default_symmetric_solver.h>
#include <CGAL/Mesh_parameterization/validity/check_input_mesh.h>
#include <CGAL/Mesh_parameterization/validity/uv_validity.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

namespace CGAL {
namespace Mesh_parameterization {
namespace internal {

// The Neumann solves of a circle target at most: its fixed point is not unique (the Möbius maps
// of the disk keep it a disk), so that the iteration drifts along the family instead of
// converging; the first solves make the curvature that of the target lengths.
constexpr int bff_circle_solves = 5;

// What the border of a boundary first flattening becomes: free (the scale factor 0 along it),
// a circle, or a convex polygon with its corners at the loop vertices of `corner_index`.
struct Bff_target
{
  enum class Kind { free_border, circle, polygon } kind = Kind::free_border;
  std::vector<std::array<double, 2>> polygon; // counterclockwise
  std::vector<std::size_t> corner_index;      // strictly increasing, one per polygon corner
};

// The target of a `border_shape` (a std::variant is visited). Invalid_option for a shape BFF
// does not take; the statuses of polygon_and_corners() for a bad polygon or bad corners.
template <typename TM, typename GT, typename Shape, typename NP>
Result bff_target(const std::vector<typename boost::graph_traits<TM>::vertex_descriptor>& loop, const GT& gt,
                  const Shape& shape, const std::vector<double>& t, const NP& np, Bff_target& target)
{
  if constexpr(is_variant<Shape>::value) {
    return std::visit([&](const auto& s) { return bff_target<TM>(loop, gt, s, t, np, target); }, shape);
  } else if constexpr(std::is_same_v<Shape, Circle_border>) {
    target.kind = Bff_target::Kind::circle;
    return Result();
  } else if constexpr(std::is_same_v<Shape, Square_border> || std::is_same_v<Shape, Convex_polygon_border>) {
    target.kind = Bff_target::Kind::polygon;
    return polygon_and_corners<TM>(loop, gt, shape, t, np, target.polygon, target.corner_index);
  } else {
    return Result(Status::Invalid_option,
                  "boundary_first_flattening() takes a Circle_border, a Square_border or a Convex_polygon_border "
                  "as border_shape, or none for a free border (not a projected or other shape)");
  }
}

// The closed border curve of the target lengths `length` (of the edges loop[k] -> loop[k+1])
// and exterior angles `turn` (at the loop vertices), its edge `first` leaving `start` in the
// direction `direction`: the edge directions are the sums of the turns, and the lengths are
// corrected by the least change that closes the curve (Sawhney & Crane 2017, §5.2: minimize
// sum (l*_k - l_k)^2 / l_k under sum l*_k T_k = 0, whose solution is l* = l - N T (T^T N T)^-1
// T^T l with N = diag(l)). False when a corrected length is not positive.
inline bool closed_border_curve(const std::vector<double>& length, const std::vector<double>& turn, std::size_t first,
                                std::array<double, 2> start, double direction,
                                std::vector<std::array<double, 2>>& curve)
{
  const std::size_t n = length.size();
  std::vector<std::array<double, 2>> tangent(n);
  double phi = direction;
  for(std::size_t j = 0; j < n; ++j) {
    const std::size_t k = (first + j) % n;
    if(j > 0) phi += turn[k];
    tangent[k] = {std::cos(phi), std::sin(phi)};
  }
  // T^T N T (2 x 2, symmetric) and T^T l
  double m00 = 0, m01 = 0, m11 = 0, g0 = 0, g1 = 0;
  for(std::size_t k = 0; k < n; ++k) {
    const auto& T = tangent[k];
    m00 += length[k] * T[0] * T[0];
    m01 += length[k] * T[0] * T[1];
    m11 += length[k] * T[1] * T[1];
    g0 += length[k] * T[0];
    g1 += length[k] * T[1];
  }
  const double det = m00 * m11 - m01 * m01;
  if(!(std::abs(det) > 0)) return false;
  const double lambda0 = (m11 * g0 - m01 * g1) / det, lambda1 = (m00 * g1 - m01 * g0) / det;
  curve.assign(n, start);
  std::array<double, 2> p = start;
  for(std::size_t j = 0; j < n; ++j) {
    const std::size_t k = (first + j) % n;
    const auto& T = tangent[k];
    const double corrected = length[k] - length[k] * (T[0] * lambda0 + T[1] * lambda1);
    if(!(corrected > 0)) return false;
    curve[k] = p;
    p = {p[0] + corrected * T[0], p[1] + corrected * T[1]};
  }
  return true;
}

} // namespace internal

/// \ingroup PkgMeshParameterizationFreeBorder
/// Computes the boundary first flattening of the disk `tm` (Sawhney & Crane 2017, "Boundary
/// First Flattening", ACM TOG 37(1)): a conformal map whose border is controlled, free with the
/// least area distortion, a circle or a convex polygon. With the cotangent Laplacian \f$A\f$ of
/// the mollified edge lengths (as the other conformal maps), the angle defects \f$K\f$ of the
/// interior vertices and the exterior angles \f$k\f$ of the border vertices, a log scale factor
/// \f$u\f$ flattens the mesh when \f$(Au)_I = -K_I\f$ and turns the border by
/// \f$\tilde k = k + (Au)_B\f$ (the discrete Yamabe equation and its border part):
/// - no `border_shape`: the free border of least area distortion, \f$u_B = 0\f$ (the border
///   keeps its lengths), \f$u_I\f$ from the Poisson problem \f$A_{II} u_I = -K_I\f$, and
///   \f$\tilde k = k + A_{BI} u_I\f$ (Dirichlet to Neumann);
/// - `Circle_border`: \f$\tilde k\f$ proportional to the dual lengths of the border edges (half the
///   target lengths of the two edges at a vertex), summing to \f$2\pi\f$, and \f$u_B\f$ from the
///   Neumann problem \f$Au = (-K_I, \tilde k - k)\f$. As the dual lengths depend on \f$u_B\f$, the two
///   are iterated, a few times only (`Result::iterations` counts the solves, at most 5): the
///   solution is not unique (a Möbius map of the disk onto itself keeps it conformal and a disk),
///   and further iterations drift along that family instead of converging. The border vertices are
///   put on the circle at the central angles of their target lengths, which gives them the
///   exterior angles \f$\tilde k\f$ exactly and closes the curve with no correction;
/// - `Square_border` or `Convex_polygon_border`: \f$\tilde k\f$ is the polygon's exterior angle at
///   the corner vertices (the `corners` named parameter, or the vertices `barycentric_map()`
///   would put at the corners) and 0 elsewhere, so that the sides come out straight and the
///   corners have the polygon's angles; \f$u_B\f$ from the Neumann problem. The lengths of the sides
///   are those the conformal map gives, not the polygon's: the layout has the polygon's angles, not
///   its shape (a square becomes a rectangle).
///
/// The border curve has the target lengths \f$\tilde l_{ij} = e^{(u_i + u_j)/2} l_{ij}\f$ and the
/// exterior angles \f$\tilde k\f$, closed (but the circle's, above) by the least change of its
/// lengths (the paper's correction, weighted by the inverse lengths), which keeps the edge directions (the sides of a
/// polygon stay straight); with a circle or a polygon, \f$u\f$ is shifted so that the border
/// keeps its 3D length. The interior is the harmonic extension of both uv coordinates (the
/// Dirichlet problem with \f$A_{II}\f$), not the paper's extension of one coordinate by its
/// conjugate harmonic function: the border is exactly the curve, and the map is conformal up to
/// the discretization (a harmonic map with the border of a conformal map). One factorization of
/// \f$A_{II}\f$ serves every Dirichlet solve; with a circle or a polygon, one of \f$A\f$ grounded at a
/// border vertex (symmetric positive definite, its system consistent by Gauss-Bonnet) every
/// Neumann solve. A flat disk is reproduced up to a rigid motion (\f$u = 0\f$).
///
/// The free border keeps the 3D lengths of the border edges up to the closure correction, small
/// when the discrete equations hold; the map is not guaranteed to be injective (negative cotangent
/// weights, or a free border that overlaps itself): the `Result` says so (`check_validity`).
///
/// \tparam TriangleMesh a model of `Triangle_face_graph`
/// \tparam UvMap a model of `Uv_map`
/// \param tm a topological disk (connected, one border loop, genus 0); it is not modified
/// \param uv receives the uv of every vertex that has a face
/// \param np optional named parameters among those listed below
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{border_shape}
///     \cgalParamDescription{`Circle_border`, `Square_border`, `Convex_polygon_border`, or a
///       `std::variant` of border shapes to choose at run time; `Projected_border` and other shapes
///       are refused with `Status::Invalid_option`}
///     \cgalParamDefault{none: the free border of least area distortion}
///   \cgalParamNEnd
///   \cgalParamNBegin{corners}
///     \cgalParamDescription{with a polygon, a range of the border vertices at its corners, in
///       border order; an empty range means the default}
///     \cgalParamDefault{as `map_border()`: the vertices nearest to the corners' fractions of the
///       border's chord length}
///   \cgalParamNEnd
///   \cgalParamNBegin{solver} \cgalParamDefault{`Default_symmetric_solver`} \cgalParamNEnd
///   \cgalParamNBegin{check_validity} \cgalParamDefault{`Validity_check::full`} \cgalParamNEnd
///   \cgalParamNBegin{mollification_factor} \cgalParamDescription{the cotangents, angles and
///     lengths are those of the edge lengths mollified with it (see `check_input_mesh()`)}
///     \cgalParamDefault{1e-4} \cgalParamNEnd
///   \cgalParamNBegin{stretch_bound} \cgalParamDefault{100 (`Result::quality`)} \cgalParamNEnd
///   \cgalParamNBegin{vertex_point_map} \cgalParamDefault{`get(CGAL::vertex_point, tm)`} \cgalParamNEnd
///   \cgalParamNBegin{geom_traits} \cgalParamDefault{the kernel of the vertex points} \cgalParamNEnd
///   \cgalParamNBegin{constraints} \cgalParamDescription{not taken: refused with
///     `Status::Invalid_option`} \cgalParamNEnd
/// \cgalNamedParamsEnd
/// \return a `Result` with the number of negative weights (interior vertex, neighbour) and, for
///   a circle, the number of Neumann solves in `iterations`. On failure `uv` is not written: the
///   statuses of `check_input_mesh()` with `Topology_requirement::Disk`, `Status::Invalid_option`
///   (a border shape it does not take, bad corners, constraints), `Status::Non_convex_polygon`,
///   `Status::Too_few_border_vertices`, `Status::Solver_failure` (also when the closed border
///   curve would have an edge of non-positive length). `Status::Invalid_map` when the map is
///   written but not valid.
template <Triangle_face_graph TriangleMesh, typename UvMap,
          typename NamedParameters = CGAL::parameters::Default_named_parameters>
  requires Uv_map<UvMap, TriangleMesh>
Result boundary_first_flattening(const TriangleMesh& tm, UvMap uv,
                                 const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  using GTr = boost::graph_traits<TriangleMesh>;
  using vertex_descriptor = typename GTr::vertex_descriptor;
  using Kernel = typename CGAL::GetGeomTraits<TriangleMesh, NamedParameters>::type;
  using Uv_point = typename boost::property_traits<UvMap>::value_type;
  const auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                    get_const_property_map(CGAL::vertex_point, tm));
  const Kernel gt = choose_parameter<Kernel>(get_parameter(np, CGAL::internal_np::geom_traits));
  auto solver = choose_parameter(get_parameter(np, internal_np::solver), Default_symmetric_solver{});
  using Solver = std::remove_cv_t<decltype(solver)>;
  static_assert(Sparse_solver_traits<Solver>, "the `solver` named parameter must be a model of Sparse_solver_traits");
  constexpr double pi = std::numbers::pi;

  Result r;
  r.method = "boundary first flattening";
  if(std::string m; internal::refuses_constraints<NamedParameters>(r.method, m)) return r.fail(Status::Invalid_option, m);
  internal::Phase_timer timer(r.outcome);
  if(Outcome c = check_input_mesh(tm, Topology_requirement::Disk, np); !c) return r.fail(c.status(), c.message());
  r.mollification_offset = internal::mollification_offset(tm, vpm, internal::mollification_factor(np));
  const double offset = r.mollification_offset;
  if constexpr(requires { solver.set_symmetric(true); }) solver.set_symmetric(true);

  // the border loop (faces on the left) and the target
  const auto loop = border_loop_vertices(border_loops(tm).front(), tm);
  const std::size_t nb = loop.size();
  internal::Bff_target target;
  if constexpr(internal::has_parameter<NamedParameters, internal_np::border_shape_t>()) {
    const internal::Lengthened_distribution<Chord_length_distribution> chord{{}, offset};
    if(Result t = internal::bff_target<TriangleMesh>(loop, gt, get_parameter(np, internal_np::border_shape),
                                                      internal::border_parameters<TriangleMesh>(loop, vpm, chord), np,
                                                      target);
       !t)
      return r.fail(t.status(), t.message());
  }
  timer.lap("input checks");

  // numbering: interior vertices 0..ni-1 (index), border vertex loop[k] at -1-k
  auto index = internal::vertex_map<int>(tm, 0);
  for(std::size_t k = 0; k < nb; ++k) put(index, loop[k], -1 - int(k));
  std::vector<vertex_descriptor> interior;
  for(auto v : vertices(tm)) {
    if(get(index, v) < 0 || halfedge(v, tm) == GTr::null_halfedge()) continue;
    put(index, v, int(interior.size()));
    interior.push_back(v);
  }
  const std::size_t ni = interior.size();
  internal::Cotangent_weights<TriangleMesh> w;
  if(!internal::cotangent_weights(tm, vpm, offset, w)) return r.fail(Status::Degenerate_face, "a face has zero area");
  // the 3D (mollified) length of the border edge loop[k] -> loop[k+1], the exterior angle k and
  // the angle defect K
  std::vector<double> length(nb), turn(nb);
  for(std::size_t k = 0; k < nb; ++k) {
    length[k] = internal::distance(internal::to_array(get(vpm, loop[k])), internal::to_array(get(vpm, loop[(k + 1) % nb]))) +
                offset;
    turn[k] = pi - get(w.angle_sum, loop[k]);
  }
  Dense_matrix defect(Eigen::Index(ni), 1);
  for(std::size_t i = 0; i < ni; ++i) defect(Eigen::Index(i), 0) = 2 * pi - get(w.angle_sum, interior[i]);
  // (A x)_v over the neighbours of v, for x given at the interior vertices (x_I) and at the border
  // ones (x_B); column `c` of each
  auto apply_laplacian = [&](vertex_descriptor v, const Dense_matrix& x_I, const Dense_matrix& x_B, Eigen::Index c) {
    auto value = [&](vertex_descriptor u) {
      const int i = get(index, u);
      return i >= 0 ? x_I(i, c) : x_B(-1 - i, c);
    };
    const double xv = value(v);
    double y = 0;
    for(auto h : CGAL::halfedges_around_target(halfedge(v, tm), tm)) y += get(w.weight, h) * (xv - value(source(h, tm)));
    return y;
  };
  auto interior_number = internal::vertex_map<int>(tm, -1);
  for(std::size_t i = 0; i < ni; ++i) put(interior_number, interior[i], int(i));
  const Sparse_matrix A_II = internal::laplacian_block(tm, interior, interior_number, w, &r.negative_weights);
  r.unknowns = ni;
  r.nonzeros = std::size_t(A_II.nonZeros());
  timer.lap("assembly");

  Solver neumann_solver = solver; // before any factorization: its own
  bool factored = ni == 0 || solver.factor(A_II);
  r.solver = std::string(solver.name());
  if(!factored) return r.fail(Status::Solver_failure, "the factorization of the interior Laplacian failed (" + r.solver + ")");
  timer.lap("factorization");
  auto solve = [&](auto& s, const Dense_matrix& B, Dense_matrix& X) { return s.solve(B, X) && X.allFinite(); };

  // the log scale factors of the border, u_B, and the target exterior angles
  Dense_matrix u_B = Dense_matrix::Zero(Eigen::Index(nb), 1), u_I = Dense_matrix::Zero(Eigen::Index(ni), 1);
  std::vector<double> target_turn(nb);
  if(target.kind == internal::Bff_target::Kind::free_border) {
    // Dirichlet to Neumann: u_B = 0, A_II u_I = -K_I, then k~ = k + (A u)_B
    if(ni > 0 && !solve(solver, -defect, u_I)) return r.fail(Status::Solver_failure, "the Poisson solve failed (" + r.solver + ")");
    for(std::size_t k = 0; k < nb; ++k) target_turn[k] = turn[k] + apply_laplacian(loop[k], u_I, u_B, 0);
  } else {
    if(target.kind == internal::Bff_target::Kind::polygon) {
      std::fill(target_turn.begin(), target_turn.end(), 0.);
      const auto& poly = target.polygon;
      const std::size_t m = poly.size();
      for(std::size_t j = 0; j < m; ++j) {
        const auto &a = poly[(j + m - 1) % m], &b = poly[j], &c = poly[(j + 1) % m];
        target_turn[target.corner_index[j]] =
          std::atan2((b[0] - a[0]) * (c[1] - b[1]) - (b[1] - a[1]) * (c[0] - b[0]),
                     (b[0] - a[0]) * (c[0] - b[0]) + (b[1] - a[1]) * (c[1] - b[1]));
      }
    }
    // Neumann to Dirichlet: A u = (-K_I, k~ - k) on A grounded at the last border vertex (u = 0
    // there); the right-hand side sums to 0 by Gauss-Bonnet, so the solution is exact
    std::vector<vertex_descriptor> grounded = interior;
    auto grounded_number = internal::vertex_map<int>(tm, -1);
    for(std::size_t i = 0; i < ni; ++i) put(grounded_number, interior[i], int(i));
    for(std::size_t k = 0; k + 1 < nb; ++k) {
      put(grounded_number, loop[k], int(grounded.size()));
      grounded.push_back(loop[k]);
    }
    const Sparse_matrix A_grounded = internal::laplacian_block(tm, grounded, grounded_number, w);
    timer.lap("grounded assembly");
    if(!neumann_solver.factor(A_grounded))
      return r.fail(Status::Solver_failure, "the factorization of the grounded Laplacian failed (" + r.solver + ")");
    timer.lap("grounded factorization");
    Dense_matrix rhs(A_grounded.rows(), 1), x;
    rhs.topRows(Eigen::Index(ni)) = -defect;
    const bool circle = target.kind == internal::Bff_target::Kind::circle;
    // k~ of a circle: proportional to the dual lengths of the target lengths of u_B; returns the
    // largest change of k~
    auto circle_turns = [&] {
      double total = 0, change = 0;
      std::vector<double> l(nb);
      for(std::size_t k = 0; k < nb; ++k) {
        l[k] = std::exp(0.5 * (u_B(Eigen::Index(k), 0) + u_B(Eigen::Index((k + 1) % nb), 0))) * length[k];
        total += l[k];
      }
      for(std::size_t k = 0; k < nb; ++k) {
        const double t = pi * (l[(k + nb - 1) % nb] + l[k]) / total;
        change = std::max(change, std::abs(t - target_turn[k]));
        target_turn[k] = t;
      }
      return change;
    };
    int solves = 0;
    if(circle) circle_turns();
    for(;;) {
      for(std::size_t k = 0; k + 1 < nb; ++k) rhs(Eigen::Index(ni + k), 0) = target_turn[k] - turn[k];
      if(!solve(neumann_solver, rhs, x)) return r.fail(Status::Solver_failure, "the Neumann solve failed (" + r.solver + ")");
      ++solves;
      for(std::size_t k = 0; k + 1 < nb; ++k) u_B(Eigen::Index(k), 0) = x(Eigen::Index(ni + k), 0);
      if(!circle) break;
      const double change = circle_turns();
      if(change < 1e-12 * 2 * pi / double(nb) || solves == internal::bff_circle_solves) break;
    }
    if(circle) r.iterations = std::size_t(solves);
  }
  timer.lap("scale factors");

  // the border curve of the target lengths, the layout of the border
  std::vector<double> target_length(nb);
  double total = 0, total_3d = 0;
  for(std::size_t k = 0; k < nb; ++k) {
    target_length[k] = std::exp(0.5 * (u_B(Eigen::Index(k), 0) + u_B(Eigen::Index((k + 1) % nb), 0))) * length[k];
    total += target_length[k];
    total_3d += length[k];
  }
  if(target.kind != internal::Bff_target::Kind::free_border) // the constant of u: the 3D border length
    for(auto& l : target_length) l *= total_3d / total;
  std::size_t first = 0;
  std::array<double, 2> start{0., 0.};
  double direction = 0;
  if(target.kind == internal::Bff_target::Kind::polygon) { // the first corner at the first corner, the first side along it
    first = target.corner_index[0];
    start = target.polygon[0];
    direction = std::atan2(target.polygon[1][1] - target.polygon[0][1], target.polygon[1][0] - target.polygon[0][0]);
  }
  std::vector<std::array<double, 2>> curve;
  if(target.kind == internal::Bff_target::Kind::circle) {
    // the inscribed polygon whose central angles are those of the target lengths: its exterior
    // angles are k~ exactly, and it closes without a correction of the lengths (the chords are
    // shorter than the arcs, relatively by theta^2 / 24)
    curve.resize(nb);
    const double radius = total_3d / (2 * pi);
    double angle = 0;
    for(std::size_t k = 0; k < nb; ++k) {
      curve[k] = {radius * std::cos(angle), radius * std::sin(angle)};
      angle += target_length[k] / radius;
    }
  } else if(!internal::closed_border_curve(target_length, target_turn, first, start, direction, curve))
    return r.fail(Status::Solver_failure, "the closed border curve would have an edge of non-positive length");
  Dense_matrix x_B(Eigen::Index(nb), 2), x_I(Eigen::Index(ni), 2);
  for(std::size_t k = 0; k < nb; ++k) x_B(Eigen::Index(k), 0) = curve[k][0], x_B(Eigen::Index(k), 1) = curve[k][1];

  // the harmonic extension of both coordinates: A_II x_I = -A_IB x_B
  if(ni > 0) {
    Dense_matrix rhs(Eigen::Index(ni), 2);
    const Dense_matrix zero = Dense_matrix::Zero(Eigen::Index(ni), 2);
    for(std::size_t i = 0; i < ni; ++i)
      for(Eigen::Index c = 0; c < 2; ++c) rhs(Eigen::Index(i), c) = -apply_laplacian(interior[i], zero, x_B, c);
    if(!solve(solver, rhs, x_I)) return r.fail(Status::Solver_failure, "the harmonic extension failed (" + r.solver + ")");
  }
  timer.lap("solve");
  for(std::size_t k = 0; k < nb; ++k) put(uv, loop[k], Uv_point(x_B(Eigen::Index(k), 0), x_B(Eigen::Index(k), 1)));
  for(std::size_t i = 0; i < ni; ++i) put(uv, interior[i], Uv_point(x_I(Eigen::Index(i), 0), x_I(Eigen::Index(i), 1)));
  internal::record_quality(r, tm, uv, np);
  internal::record_validity(r, tm, uv, np);
  if(r.validity) timer.lap("validity");
  return internal::conclude_validity(r);
}

} // namespace Mesh_parameterization
} // namespace CGAL

#endif // CGAL_MESH_PARAMETERIZATION_FREE_BORDER_BOUNDARY_FIRST_FLATTENING_H
