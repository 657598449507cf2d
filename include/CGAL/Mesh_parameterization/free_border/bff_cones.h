// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_FREE_BORDER_BFF_CONES_H
#define CGAL_MESH_PARAMETERIZATION_FREE_BORDER_BFF_CONES_H

/// \file bff_cones.h
/// `boundary_first_flattening_with_cones()`: the conformal map of boundary first flattening
/// (Sawhney & Crane 2017) with cone singularities, for a closed genus-0 mesh or a disk cut
/// through its cones: seamless up to rotation along the cut.

#include <CGAL/Mesh_parameterization/concepts.h>
#include <CGAL/Mesh_parameterization/cutting/cone_cut.h>
#include <CGAL/Mesh_parameterization/free_border/internal/cone_scale_factors.h>
#include <CGAL/Mesh_parameterization/internal/corner_uv.h>
#include <CGAL/Mesh_parameterization/internal/cotangent_laplacian.h>
#include <CGAL/Mesh_parameterization/internal/mollified_lengths.h>
#include <CGAL/Mesh_parameterization/internal/named_parameters_helpers.h>
#include <CGAL/Mesh_parameterization/internal/uv_angle_sum.h>
#include <CGAL/Mesh_parameterization/metrics/quality_verdict.h>
#include <CGAL/Mesh_parameterization/parameters.h>
#include <CGAL/Mesh_parameterization/result.h>
#include <CGAL/Mesh_parameterization/solvers/default_symmetric_solver.h>
#include <CGAL/Mesh_parameterization/validity/uv_validity.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <iomanip>
#include <limits>
#include <numbers>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Mesh_parameterization {

/// \ingroup PkgMeshParameterizationFreeBorder
/// The figures of a map with cone singularities of the mesh cut through its cones, as
/// `boundary_first_flattening_with_cones()` and `abf_plus_plus_with_cones()` give them: the cut,
/// and how seamless the map is. The two residuals together say that the map is seamless up to
/// rotation: when both are zero, the two uv copies of every seam edge have the same length and,
/// at each vertex that is not a cone, the uv angles around it sum to \f$2\pi\f$, so that the
/// copies of a chain of seam edges differ by one rotation and translation.
struct Cone_map_figures
{
  std::size_t cones = 0;     ///< number of cones
  std::size_t cut_edges = 0; ///< number of seam edges (`cut_through_cones()`)
  double cut_length = 0;     ///< their total 3D length
  /// the largest difference of the uv lengths of the two copies of a seam edge, in uv units
  double seam_residual = std::numeric_limits<double>::quiet_NaN();
  /// the largest difference, in radians, between the signed uv angle sum around an interior
  /// vertex of the mesh and its target: the cone angle at a cone, \f$2\pi\f$ elsewhere
  double cone_angle_residual = std::numeric_limits<double>::quiet_NaN();
  /// the diagonal of the bounding box of the uv, the scale of `seam_residual`
  double uv_diagonal = 0;
};

/// \ingroup PkgMeshParameterizationFreeBorder
/// The result of `boundary_first_flattening_with_cones()`: a `Result` with the `Cone_map_figures`.
struct Cone_flattening_result : Result, Cone_map_figures
{
};

namespace internal {

// The half cotangent of the angle opposite each halfedge in its face, and the angle of the corner
// of face(h) at target(h), of the edge lengths lengthened by `offset`.
template <typename TM, typename VPM>
void corner_cotangents_and_angles(const TM& tm, const VPM& vpm, double offset,
                                  decltype(halfedge_map<double>(std::declval<const TM&>(), 0.))& half_cot,
                                  decltype(halfedge_map<double>(std::declval<const TM&>(), 0.))& angle)
{
  half_cot = halfedge_map<double>(tm, 0.);
  angle = halfedge_map<double>(tm, 0.);
  auto point = [&](auto v) {
    const auto a = to_array(get(vpm, v));
    return Eigen::Vector3d(a[0], a[1], a[2]);
  };
  for(auto f : faces(tm))
    for(auto h : CGAL::halfedges_around_face(halfedge(f, tm), tm)) {
      const Eigen::Vector3d a = point(source(h, tm)), b = point(target(h, tm)), c = point(target(next(h, tm), tm));
      put(half_cot, h, 0.5 * cot_at(c, a, b, offset));
      put(angle, h, angle_at(b, a, c, offset));
    }
}

// The closed curve of border edges of target lengths `length` and exterior angles `turn` (at the
// start of each edge), where the edges of a group (the two sides of a seam edge) keep one
// length: the least change sum_k (l*_k - l_k)^2 / l_k of the lengths, one unknown per group,
// that closes the curve (Sawhney & Crane 2017, §5.2, with the lengths of the two sides of a cut
// tied, as their implementation does). False when a corrected length is not positive.
inline bool closed_seamless_curve(const std::vector<double>& length, const std::vector<double>& turn,
                                  const std::vector<std::size_t>& group, std::size_t groups,
                                  std::vector<std::array<double, 2>>& curve)
{
  const std::size_t n = length.size();
  std::vector<std::array<double, 2>> tangent(n), group_tangent(groups, {0., 0.});
  std::vector<double> group_length(groups, 0.), copies(groups, 0.);
  double phi = 0;
  for(std::size_t k = 0; k < n; ++k) {
    if(k > 0) phi += turn[k];
    tangent[k] = {std::cos(phi), std::sin(phi)};
    const std::size_t g = group[k];
    group_tangent[g][0] += tangent[k][0], group_tangent[g][1] += tangent[k][1];
    group_length[g] = length[k];
    copies[g] += 1;
  }
  double m00 = 0, m01 = 0, m11 = 0, g0 = 0, g1 = 0;
  for(std::size_t g = 0; g < groups; ++g) {
    const auto& T = group_tangent[g];
    const double w = group_length[g] / copies[g];
    m00 += w * T[0] * T[0], m01 += w * T[0] * T[1], m11 += w * T[1] * T[1];
    g0 += group_length[g] * T[0], g1 += group_length[g] * T[1];
  }
  const double det = m00 * m11 - m01 * m01;
  if(!(std::abs(det) > 0)) return false;
  const double lambda0 = (m11 * g0 - m01 * g1) / det, lambda1 = (m00 * g1 - m01 * g0) / det;
  std::vector<double> corrected(groups);
  for(std::size_t g = 0; g < groups; ++g) {
    const auto& T = group_tangent[g];
    corrected[g] = group_length[g] - group_length[g] / copies[g] * (T[0] * lambda0 + T[1] * lambda1);
    if(!(corrected[g] > 0)) return false;
  }
  curve.assign(n, {0., 0.});
  std::array<double, 2> p{0., 0.};
  for(std::size_t k = 0; k < n; ++k) {
    curve[k] = p;
    p = {p[0] + corrected[group[k]] * tangent[k][0], p[1] + corrected[group[k]] * tangent[k][1]};
  }
  return true;
}

// The seam and cone residuals and the uv diagonal of `r` for the corner map uv, the seams and
// the target angle sum of every vertex (`target(v)`).
template <typename TM, typename SeamMap, typename UvMap, typename Target>
void measure_cone_map(const TM& tm, const SeamMap& seams, const UvMap& uv, const Target& target, Cone_map_figures& r)
{
  using Point = std::array<double, 2>;
  double lo[2] = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  double hi[2] = {-lo[0], -lo[1]};
  for(auto h : halfedges(tm)) {
    if(CGAL::is_border(h, tm)) continue;
    const Point p = corner_uv(tm, uv, h);
    for(int d = 0; d < 2; ++d) lo[d] = std::min(lo[d], p[d]), hi[d] = std::max(hi[d], p[d]);
  }
  r.uv_diagonal = std::hypot(hi[0] - lo[0], hi[1] - lo[1]);
  r.seam_residual = 0;
  for(auto e : edges(tm)) {
    if(!get(seams, e) || CGAL::is_border(e, tm)) continue;
    const auto h = halfedge(e, tm), o = opposite(h, tm);
    const Point a = corner_uv(tm, uv, prev(h, tm)), b = corner_uv(tm, uv, h);
    const Point a2 = corner_uv(tm, uv, o), b2 = corner_uv(tm, uv, prev(o, tm));
    r.seam_residual =
      std::max(r.seam_residual, std::abs(std::hypot(b[0] - a[0], b[1] - a[1]) - std::hypot(b2[0] - a2[0], b2[1] - a2[1])));
  }
  r.cone_angle_residual = 0;
  for(auto v : vertices(tm))
    if(const auto sum = uv_angle_sum(tm, uv, v)) // an interior vertex
      r.cone_angle_residual = std::max(r.cone_angle_residual, std::abs(*sum - target(v)));
}

} // namespace internal

/// \ingroup PkgMeshParameterizationFreeBorder
/// Computes the boundary first flattening of `tm` with the cone singularities `cones`
/// (Sawhney & Crane 2017, its cone singularities; Ben-Chen, Gotsman & Bunin 2008): a conformal map, flat
/// everywhere but at the cones, of the mesh cut through them, seamless up to rotation along the
/// cut. With the cotangent Laplacian \f$A\f$ and the angle defects \f$K\f$ of the (mollified)
/// mesh and the target curvature \f$\tilde K_v = 2\pi - \Theta_v\f$ at a cone of angle
/// \f$\Theta_v\f$, 0 at every other interior vertex:
/// 1. the log scale factor \f$u\f$ of the cone metric solves \f$(Au)_v = \tilde K_v - K_v\f$ at the
///    interior vertices (the linearized discrete Yamabe equation) with \f$u = 0\f$ on the border
///    of a disk (its border keeps its lengths, as the free border of
///    `boundary_first_flattening()`); on a closed mesh, where the \f$\tilde K\f$ must sum to
///    \f$4\pi\f$, \f$u\f$ is defined up to a constant, that of zero mean over the vertex areas;
/// 2. the mesh is cut through the cones (`cut_through_cones()`): a tree of shortest edge paths
///    joining them, and on a disk joining them to the border; the cut mesh is a disk;
/// 3. the border of the cut disk gets the target lengths \f$e^{(u_i+u_j)/2} l_{ij}\f$ and the exterior
///    angles \f$\tilde k = k + (A^{cut} u)_B\f$ of the cut mesh's Laplacian (Dirichlet to Neumann): at
///    a vertex of the cut that is not a cone, the exterior angles of its copies sum to 0, at a cone
///    to its \f$\tilde K\f$, so that the two sides of each seam are congruent; the curve is closed by
///    the least change of its lengths that keeps the two sides of each seam edge of one length,
///    which keeps them congruent;
/// 4. the interior is the harmonic extension of both uv coordinates, as in
///    `boundary_first_flattening()`. One factorization of the Laplacian for \f$u\f$, one of the cut
///    disk's interior block for the extension.
///
/// The map has a uv per corner: the two copies of a seam edge differ by a rotation and a
/// translation, a rotation by a multiple of \f$90^\circ\f$ when the cone angles are multiples of
/// \f$\pi/2\f$ (then `check_seamlessness()` finds no residual). A cube with a cone of angle
/// \f$3\pi/2\f$ at each corner unfolds isometrically. The map is not guaranteed to be injective:
/// the `Result` says so (`check_validity`); cones that leave a large \f$|u|\f$
/// (`Cone_placement_result::largest_scale_factor`) distort areas by about \f$e^{2u}\f$.
///
/// \tparam ConeRange a range of pairs (`first` a vertex descriptor of `tm`, `second` its cone
///   angle in radians), e.g. a `std::vector<std::pair<vertex_descriptor, double>>` or a `std::map`,
///   as `place_cones()` writes them
/// \tparam CornerUvMap a model of `Corner_uv_output_map`
/// \param tm a closed mesh of genus 0 or a topological disk; it is not modified
/// \param cones the cones: interior vertices, each once, with positive finite cone angles; on a
///   closed mesh at least three, their curvatures \f$2\pi - \Theta\f$ summing to \f$4\pi\f$
///   (Gauss-Bonnet) within \f$10^{-6}\f$ radians, the rest spread evenly; on a disk any number
///   (none gives the free-border boundary first flattening)
/// \param uv receives the uv of every corner (every halfedge with a face)
/// \param np optional named parameters among those listed below
/// \cgalNamedParamsBegin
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
/// \return a `Cone_flattening_result`. On failure `uv` is not written: the statuses of
///   `check_input_mesh()` with `Topology_requirement::Any`, `Status::Not_a_sphere` (a closed mesh
///   of higher genus), `Status::Several_borders`, `Status::Not_a_disk`, `Status::Invalid_option`
///   (a cone on a border, with no face or given twice, a cone angle that is not positive and
///   finite, cone curvatures that break Gauss-Bonnet, constraints), `Status::Degenerate_face`,
///   `Status::Solver_failure` (also when the closed border curve would have an edge of
///   non-positive length). `Status::Invalid_map` when the map is written but not valid.
template <Triangle_face_graph TriangleMesh, typename ConeRange, typename CornerUvMap,
          typename NamedParameters = CGAL::parameters::Default_named_parameters>
  requires Corner_uv_output_map<CornerUvMap, TriangleMesh>
Cone_flattening_result boundary_first_flattening_with_cones(const TriangleMesh& tm, const ConeRange& cones,
                                                            CornerUvMap uv,
                                                            const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  using GTr = boost::graph_traits<TriangleMesh>;
  using vertex_descriptor = typename GTr::vertex_descriptor;
  using halfedge_descriptor = typename GTr::halfedge_descriptor;
  using Uv_point = typename boost::property_traits<CornerUvMap>::value_type;
  const auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                    get_const_property_map(CGAL::vertex_point, tm));
  auto solver = choose_parameter(get_parameter(np, internal_np::solver), Default_symmetric_solver{});
  using Solver = std::remove_cv_t<decltype(solver)>;
  static_assert(Sparse_solver_traits<Solver>, "the `solver` named parameter must be a model of Sparse_solver_traits");
  if constexpr(requires { solver.set_symmetric(true); }) solver.set_symmetric(true);
  constexpr double pi = std::numbers::pi;

  Cone_flattening_result r;
  r.method = "boundary first flattening with cones";
  auto fail = [&](Status s, std::string m) {
    r.fail(s, std::move(m));
    return r;
  };
  if(std::string m; internal::refuses_constraints<NamedParameters>(r.method, m)) return fail(Status::Invalid_option, m);
  internal::Phase_timer timer(r.outcome);
  bool closed = false;
  if(Outcome c = internal::cone_topology(tm, np, closed); !c) return fail(c.status(), c.message());
  std::vector<vertex_descriptor> cone_vertices;
  std::vector<double> cone_curvature;
  if(Outcome c = internal::read_cones(tm, cones, closed, cone_vertices, cone_curvature); !c)
    return fail(c.status(), c.message());
  r.cones = cone_vertices.size();
  r.mollification_offset = internal::mollification_offset(tm, vpm, internal::mollification_factor(np));
  const double offset = r.mollification_offset;
  internal::Cone_mesh_data<TriangleMesh> d;
  if(!internal::cone_mesh_data(tm, vpm, offset, d)) return fail(Status::Degenerate_face, "a face has zero area");
  timer.lap("input checks");

  // 1. the scale factors of the cone metric
  const std::size_t n = d.vertices.size();
  std::vector<double> yamabe(n, 0.); // the target curvature minus the angle defect
  for(std::size_t i = 0; i < n; ++i) yamabe[i] = -d.defect[i];
  for(std::size_t k = 0; k < cone_vertices.size(); ++k) yamabe[std::size_t(get(d.number, cone_vertices[k]))] += cone_curvature[k];
  std::vector<char> fixed(d.on_border);
  if(closed) fixed[std::size_t(get(d.number, cone_vertices.front()))] = 1;
  Dense_matrix rhs(Eigen::Index(n), 1), u;
  for(std::size_t i = 0; i < n; ++i) rhs(Eigen::Index(i), 0) = yamabe[i];
  internal::Dirichlet_scale_factors<Solver> scale(d.laplacian, solver);
  r.solver = std::string(solver.name());
  if(!scale.solve(fixed, rhs, u)) return fail(Status::Solver_failure, "the scale-factor solve failed (" + r.solver + ")");
  if(closed) {
    double area = 0, mean = 0;
    for(std::size_t i = 0; i < n; ++i) area += d.area[i], mean += d.area[i] * u(Eigen::Index(i), 0);
    if(area > 0) u.array() -= mean / area;
  }
  auto u_of = [&](vertex_descriptor v) { return u(Eigen::Index(get(d.number, v)), 0); };
  timer.lap("scale factors");

  // 2. the cut
  auto seams = internal::edge_map<bool>(tm, false);
  const Cut_result cut = cut_through_cones(tm, cone_vertices, seams, np);
  if(!cut) return fail(cut.status(), cut.message());
  r.cut_edges = cut.cut_edges;
  r.cut_length = cut.cut_length;
  timer.lap("cut");

  // 3. the border of the cut disk: its halfedges (faces on the left), a wedge of corners at the
  // start of each; the corners at the other vertices numbered by vertex
  auto separates = [&](halfedge_descriptor h) { return get(seams, edge(h, tm)) || CGAL::is_border_edge(h, tm); };
  std::vector<halfedge_descriptor> loop;
  std::size_t border_halfedges = 0;
  for(auto h : halfedges(tm))
    if(!CGAL::is_border(h, tm) && separates(h)) {
      if(loop.empty()) {
        halfedge_descriptor b = h;
        do {
          loop.push_back(b);
          halfedge_descriptor g = next(b, tm);
          while(!separates(g)) g = next(opposite(g, tm), tm);
          b = g;
        } while(b != h);
      }
      ++border_halfedges;
    }
  if(loop.empty() || loop.size() != border_halfedges)
    return fail(Status::Solver_failure, "the cut through the cones does not make a disk");
  const std::size_t nb = loop.size();
  auto slot = internal::halfedge_map<int>(tm, 0); // of a corner: >= 0 its interior vertex, -1-k border vertex k
  auto on_cut = internal::vertex_map<bool>(tm, false);
  decltype(internal::halfedge_map<double>(tm, 0.)) half_cot, angle;
  internal::corner_cotangents_and_angles(tm, vpm, offset, half_cot, angle);
  std::vector<double> turn(nb), length(nb);
  std::vector<std::size_t> group(nb);
  auto group_of = internal::edge_map<int>(tm, -1);
  std::size_t groups = 0;
  for(std::size_t k = 0; k < nb; ++k) {
    const halfedge_descriptor b = loop[k];
    const vertex_descriptor v = source(b, tm);
    put(on_cut, v, true);
    // the wedge: from the corner before b, clockwise to the next border edge
    double angle_sum = 0, neumann = 0;
    halfedge_descriptor c = prev(b, tm);
    for(;;) {
      put(slot, c, -1 - int(k));
      angle_sum += get(angle, c);
      neumann += get(half_cot, c) * (u_of(v) - u_of(source(c, tm))) +
                 get(half_cot, next(c, tm)) * (u_of(v) - u_of(target(next(c, tm), tm)));
      if(separates(c)) break;
      c = prev(opposite(c, tm), tm);
    }
    turn[k] = pi - angle_sum + neumann; // k~ = k + (A u)_B
    length[k] = std::exp(0.5 * (u_of(source(b, tm)) + u_of(target(b, tm)))) *
                (internal::distance(internal::to_array(get(vpm, source(b, tm))), internal::to_array(get(vpm, target(b, tm)))) +
                 offset);
    if(get(group_of, edge(b, tm)) < 0) put(group_of, edge(b, tm), int(groups++));
    group[k] = std::size_t(get(group_of, edge(b, tm)));
  }
  std::vector<std::array<double, 2>> curve;
  if(!internal::closed_seamless_curve(length, turn, group, groups, curve))
    return fail(Status::Solver_failure, "the closed border curve would have an edge of non-positive length");
  timer.lap("border curve");

  // 4. the harmonic extension: A_II x_I = -A_IB x_B over the vertices off the cut
  std::vector<vertex_descriptor> interior;
  auto interior_number = internal::vertex_map<int>(tm, -1);
  for(auto v : d.vertices)
    if(!get(on_cut, v)) {
      put(interior_number, v, int(interior.size()));
      interior.push_back(v);
    }
  const std::size_t ni = interior.size();
  for(auto h : halfedges(tm))
    if(!CGAL::is_border(h, tm) && !get(on_cut, target(h, tm))) put(slot, h, get(interior_number, target(h, tm)));
  Dense_matrix x_I(Eigen::Index(ni), 2);
  if(ni > 0) {
    const Sparse_matrix A_II = internal::laplacian_block(tm, interior, interior_number, d.w, &r.negative_weights);
    r.unknowns = ni;
    r.nonzeros = std::size_t(A_II.nonZeros());
    Dense_matrix b = Dense_matrix::Zero(Eigen::Index(ni), 2);
    for(std::size_t i = 0; i < ni; ++i)
      for(auto h : CGAL::halfedges_around_target(halfedge(interior[i], tm), tm)) {
        if(!get(on_cut, source(h, tm))) continue;
        // the wedge of source(h) across the edge of h: its corner in face(h)
        const auto& p = curve[std::size_t(-1 - get(slot, prev(h, tm)))];
        b(Eigen::Index(i), 0) += get(d.w.weight, h) * p[0];
        b(Eigen::Index(i), 1) += get(d.w.weight, h) * p[1];
      }
    if(!solver.factor(A_II))
      return fail(Status::Solver_failure, "the factorization of the cut disk's interior Laplacian failed (" + r.solver + ")");
    if(!solver.solve(b, x_I) || !x_I.allFinite())
      return fail(Status::Solver_failure, "the harmonic extension failed (" + r.solver + ")");
  }
  timer.lap("harmonic extension");
  for(auto h : halfedges(tm)) {
    if(CGAL::is_border(h, tm)) continue;
    const int s = get(slot, h);
    if(s >= 0) put(uv, h, Uv_point(x_I(s, 0), x_I(s, 1)));
    else put(uv, h, Uv_point(curve[std::size_t(-1 - s)][0], curve[std::size_t(-1 - s)][1]));
  }

  auto cone_angle = internal::vertex_map<double>(tm, 2 * pi);
  for(std::size_t k = 0; k < cone_vertices.size(); ++k) put(cone_angle, cone_vertices[k], 2 * pi - cone_curvature[k]);
  internal::measure_cone_map(tm, seams, uv, [&](vertex_descriptor v) { return get(cone_angle, v); }, r);
  internal::record_quality(r, tm, uv, np);
  internal::record_validity(r, tm, uv, np);
  if(r.validity) timer.lap("validity");
  internal::conclude_validity(r);
  if(r) {
    std::ostringstream m;
    m << r.cones << " cones, " << r.cut_edges << " seam edges, seam residual " << std::setprecision(3) << r.seam_residual
      << ", cone angle residual " << r.cone_angle_residual;
    r.fail(Status::Success, m.str());
  }
  return r;
}

} // namespace Mesh_parameterization
} // namespace CGAL

#endif // CGAL_MESH_PARAMETERIZATION_FREE_BORDER_BFF_CONES_H
