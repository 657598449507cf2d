// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_ANGLE_SPACE_ABF_PLUS_PLUS_WITH_CONES_H
#define CGAL_MESH_PARAMETERIZATION_ANGLE_SPACE_ABF_PLUS_PLUS_WITH_CONES_H

/// \file abf_plus_plus_with_cones.h
/// `abf_plus_plus_with_cones()`: ABF++ with cone singularities in its angle sums, solved on the
/// closed genus-0 mesh or the disk itself, then laid out on the mesh cut through its cones: seamless
/// up to rotation along the cut.

#include <CGAL/Mesh_parameterization/angle_space/internal/abf_plus_plus_iteration.h>
#include <CGAL/Mesh_parameterization/cutting/cone_cut.h>
#include <CGAL/Mesh_parameterization/free_border/bff_cones.h>
#include <CGAL/Mesh_parameterization/global/seamlessness.h>

#include <CGAL/boost/graph/Seam_mesh.h>
#include <boost/property_map/function_property_map.hpp>

#include <cmath>
#include <cstddef>
#include <iterator>
#include <iomanip>
#include <limits>
#include <numbers>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace CGAL {
namespace Mesh_parameterization {

/// \ingroup PkgMeshParameterizationAngleSpace
/// The result of `abf_plus_plus_with_cones()`: an `Angle_space_result` (the planarity residual
/// is measured against the cone angle at a cone) with the `Cone_map_figures`, and how far the
/// seams are from quarter turns.
struct Cone_angle_space_result : Angle_space_result, Cone_map_figures
{
  /// `Seamlessness_result::largest_residual` of `check_seamlessness()`: how far the two copies
  /// of a seam edge are from differing by a multiple of \f$90^\circ\f$ and a translation, in uv
  /// units; as small as `seam_residual` when the cone angles are multiples of \f$\pi/2\f$
  double quarter_turn_residual = std::numeric_limits<double>::quiet_NaN();
};

/// \ingroup PkgMeshParameterizationAngleSpace
/// Computes the ABF++ parameterization of `tm` with the cone singularities `cones`, a map flat
/// everywhere but at the cones, of the mesh cut through them and seamless up to rotation along
/// the cut:
/// 1. the angles are those of `abf_plus_plus()` on the uncut mesh, with the angle sum
///    \f$\Theta_v\f$ at a cone and \f$2\pi\f$ at every other interior vertex (the 3D angles
///    scaled to these sums are the optimal angles \f$\beta\f$), every interior vertex with its
///    reconstruction (wheel) constraint. On a closed mesh the constraints of one vertex are
///    implied by the others (Gauss-Bonnet gives its sum, and the log ratios of the sines of all
///    the vertices sum to 0): they are left out, so that the system stays regular;
/// 2. the mesh is cut through the cones (`cut_through_cones()`), a disk;
/// 3. the angles are laid out on the cut disk (a `CGAL::Seam_mesh`) by `angles_to_uv()`, one
///    uv per corner.
///
/// Since the angle sums and the wheel conditions hold at every vertex of the uncut mesh, the
/// triangles of the angles fit together around every vertex that is not a cone, seams included:
/// the two copies of a seam edge differ by a rotation and a translation
/// (`Cone_angle_space_result::seam_residual`), by a multiple of \f$90^\circ\f$ when the cone
/// angles are multiples of \f$\pi/2\f$ (`Cone_angle_space_result::quarter_turn_residual`, of
/// `check_seamlessness()`). A cube with a cone of angle \f$3\pi/2\f$ at each corner unfolds
/// isometrically. The map has no flipped face when the constraints are met (local injectivity),
/// but its border, the two sides of the cut, may overlap itself: the `Result` says so
/// (`check_validity`).
///
/// \tparam TriangleMesh a model of `Triangle_face_graph`
/// \tparam ConeRange a range of pairs (`first` a vertex descriptor of `tm`, `second` its cone
///   angle in radians), as `place_cones()` writes them and
///   `boundary_first_flattening_with_cones()` takes them
/// \tparam CornerUvMap a model of `Corner_uv_output_map`
/// \param tm a closed mesh of genus 0 or a topological disk; it is not modified
/// \param cones the cones: interior vertices, each once, with finite cone angles
///   \f$0 < \Theta_v < \pi d_v\f$ (\f$d_v\f$ the valence); on a closed mesh at least three, their
///   curvatures \f$2\pi - \Theta\f$ summing to \f$4\pi\f$ (Gauss-Bonnet) within \f$10^{-6}\f$
///   radians, the rest spread evenly; on a disk any number (none gives `abf_plus_plus()`'s
///   angles, laid out per corner)
/// \param uv receives the uv of every corner (every halfedge with a face)
/// \param np optional named parameters among those listed below
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{maximum_iterations} \cgalParamDefault{50} \cgalParamNEnd
///   \cgalParamNBegin{tolerance} \cgalParamDefault{1e-6, on the gradient norm} \cgalParamNEnd
///   \cgalParamNBegin{iteration_callback} \cgalParamDescription{called after each step with the
///     gradient norm} \cgalParamNEnd
///   \cgalParamNBegin{angle_weights} \cgalParamDefault{\f$1/\beta^2\f$} \cgalParamNEnd
///   \cgalParamNBegin{keep_angles_positive} \cgalParamDefault{`true`} \cgalParamNEnd
///   \cgalParamNBegin{corner_angle_map} \cgalParamDescription{receives the solved angles}
///     \cgalParamNEnd
///   \cgalParamNBegin{solver} \cgalParamDefault{`Default_symmetric_solver` for the steps,
///     `Default_solver` for the angles to uv} \cgalParamNEnd
///   \cgalParamNBegin{check_validity} \cgalParamDefault{`Validity_check::full`} \cgalParamNEnd
///   \cgalParamNBegin{mollification_factor} \cgalParamDefault{1e-4 (see `check_input_mesh()`)} \cgalParamNEnd
///   \cgalParamNBegin{stretch_bound} \cgalParamDefault{100 (`Result::quality`)} \cgalParamNEnd
///   \cgalParamNBegin{vertex_point_map} \cgalParamDefault{`get(CGAL::vertex_point, tm)`} \cgalParamNEnd
///   \cgalParamNBegin{geom_traits} \cgalParamDefault{the kernel of the vertex points} \cgalParamNEnd
///   \cgalParamNBegin{convex_border, repair_flips, constraints} \cgalParamDescription{not taken:
///     refused with `Status::Invalid_option` (`convex_border` and `repair_flips` when `true`)}
///     \cgalParamNEnd
/// \cgalNamedParamsEnd
/// \return a `Cone_angle_space_result`. `Status::Not_converged` when `maximum_iterations` is
///   reached first (the uv of the last angles are written). On failure `uv` is not written: the
///   statuses of `check_input_mesh()` with `Topology_requirement::Any`, `Status::Not_a_sphere`
///   (a closed mesh of higher genus), `Status::Several_borders`, `Status::Not_a_disk`,
///   `Status::Invalid_option` (a cone on a border, with no face or given twice, a cone angle
///   that is not finite or not in \f$(0, \pi d_v)\f$, cone curvatures that break Gauss-Bonnet,
///   a tolerance that is not positive, the options not taken), `Status::Degenerate_face`,
///   `Status::Non_positive_angle`, `Status::Solver_failure`. `Status::Invalid_map` when the map
///   is written but not valid.
template <Triangle_face_graph TriangleMesh, typename ConeRange, typename CornerUvMap,
          typename NamedParameters = CGAL::parameters::Default_named_parameters>
  requires Corner_uv_output_map<CornerUvMap, TriangleMesh>
Cone_angle_space_result abf_plus_plus_with_cones(const TriangleMesh& tm, const ConeRange& cones, CornerUvMap uv,
                                                 const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  using GTr = boost::graph_traits<TriangleMesh>;
  using vertex_descriptor = typename GTr::vertex_descriptor;
  using Uv_point = typename boost::property_traits<CornerUvMap>::value_type;
  constexpr double pi = std::numbers::pi;
  const auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                    get_const_property_map(CGAL::vertex_point, tm));
  const double tolerance = choose_parameter(get_parameter(np, internal_np::tolerance), 1e-6);

  Cone_angle_space_result r;
  r.method = "ABF++ with cones";
  auto fail = [&](Status s, std::string m) {
    r.fail(s, std::move(m));
    return r;
  };
  if(std::string m; internal::refuses_constraints<NamedParameters>(r.method, m)) return fail(Status::Invalid_option, m);
  if(choose_parameter(get_parameter(np, internal_np::convex_border), false) ||
     choose_parameter(get_parameter(np, internal_np::repair_flips), false))
    return fail(Status::Invalid_option, "ABF++ with cones takes neither convex_border nor repair_flips: its border is "
                                        "the cut through the cones");

  // 1. the input, the cones and their angle sums
  bool closed = false;
  std::vector<vertex_descriptor> cone_vertices;
  std::vector<double> cone_curvature;
  {
    internal::Phase_timer timer(r.outcome);
    if(Outcome c = internal::cone_topology(tm, np, closed); !c) return fail(c.status(), c.message());
    if(!(tolerance > 0) || !std::isfinite(tolerance)) return fail(Status::Invalid_option, "the tolerance must be positive and finite");
    // on a closed mesh the curvatures are spread to sum to 4 pi: the sums of the faces and of the
    // vertices then agree to rounding, and the rows left out hold
    if(Outcome c = internal::read_cones(tm, cones, closed, cone_vertices, cone_curvature); !c)
      return fail(c.status(), c.message());
    r.cones = cone_vertices.size();
    for(std::size_t k = 0; k < cone_vertices.size(); ++k) {
      const auto around = CGAL::halfedges_around_target(cone_vertices[k], tm);
      const double valence = double(std::distance(around.begin(), around.end()));
      if(!(2 * pi - cone_curvature[k] < pi * valence))
        return fail(Status::Invalid_option, "cone " + std::to_string(k) + " has the angle " +
                                              std::to_string(2 * pi - cone_curvature[k]) + ", not below pi times its " +
                                              std::to_string(int(valence)) + " corners");
    }
    r.mollification_offset = internal::mollification_offset(tm, vpm, internal::mollification_factor(np));
    timer.lap("input checks");
  }
  auto angle_sum = internal::vertex_map<double>(tm, 2 * pi);
  for(std::size_t k = 0; k < cone_vertices.size(); ++k) put(angle_sum, cone_vertices[k], 2 * pi - cone_curvature[k]);

  // 2. the angles, on the uncut mesh
  auto solver = choose_parameter(get_parameter(np, internal_np::solver), Default_symmetric_solver{});
  using Solver = std::remove_cv_t<decltype(solver)>;
  static_assert(Sparse_solver_traits<Solver>, "the `solver` named parameter must be a model of Sparse_solver_traits");
  auto angles = internal::halfedge_map<double>(tm, 0.);
  {
    internal::Angle_problem<TriangleMesh> P;
    internal::Angle_state S, D;
    std::optional<internal::Abf_plus_plus_iteration<TriangleMesh, Solver>> iteration(std::in_place, solver);
    {
      internal::Phase_timer timer(r.outcome);
      if(Result s = internal::set_up_angle_problem(tm, vpm, np, P, r.mollification_offset,
                                                   [&](vertex_descriptor v) { return get(angle_sum, v); });
         !s)
        return fail(s.status(), s.message());
      if(closed) { // the rows of the first cone are implied
        for(std::size_t i = 0; i < P.vertex_count(); ++i)
          if(P.vertex_of[i] == cone_vertices.front()) P.implied_vertex = int(i);
        P.number_rows();
      }
      S.alpha = P.beta;
      S.tri.assign(P.face_count, 0.);
      S.rows.assign(std::size_t(P.row_count), 0.);
      iteration->rows_changed(P);
      timer.lap("set-up");
    }
    internal::Angle_iteration_end end;
    if(!internal::iterate_angles(P, S, D, *iteration, np, tolerance, r, end)) return r;
    for(std::size_t c = 0; c < P.corner_count(); ++c) put(angles, P.corner_halfedge[c], S.alpha[c]);
    if constexpr(internal::has_parameter<NamedParameters, internal_np::corner_angle_map_t>()) {
      auto out = get_parameter(np, internal_np::corner_angle_map);
      for(std::size_t c = 0; c < P.corner_count(); ++c) put(out, P.corner_halfedge[c], S.alpha[c]);
    }
    // Not_converged: the uv are still written
    internal::conclude_angle_iteration(r, end, tolerance,
                                       "the cone angles are too far from the 3D angle sums for the angles to stay "
                                       "near the 3D ones (fewer cones, or other angles)");
  }
  const Status iteration_status = r.status();
  const std::string iteration_message = r.message();

  // 3. the cut, and the angles laid out on the cut disk
  auto seams = internal::edge_map<bool>(tm, false);
  {
    internal::Phase_timer timer(r.outcome);
    const Cut_result cut = cut_through_cones(tm, cone_vertices, seams, np);
    if(!cut) return fail(cut.status(), cut.message());
    r.cut_edges = cut.cut_edges;
    r.cut_length = cut.cut_length;
    timer.lap("cut");
  }
  auto seam_edges = internal::edge_map<bool>(tm, false);
  auto seam_vertices = internal::vertex_map<bool>(tm, false);
  using Seam = CGAL::Seam_mesh<TriangleMesh, decltype(seam_edges), decltype(seam_vertices)>;
  using seam_halfedge = typename boost::graph_traits<Seam>::halfedge_descriptor;
  using seam_vertex = typename boost::graph_traits<Seam>::vertex_descriptor;
  using tm_halfedge = typename GTr::halfedge_descriptor;
  Seam seam(tm, seam_edges, seam_vertices);
  add_seams(seam, tm, seams);
  using Point_3 = typename boost::property_traits<decltype(vpm)>::value_type;
  const auto seam_points = boost::make_function_property_map<seam_vertex, Point_3>([&](seam_vertex v) {
    const tm_halfedge h = v;
    return Point_3(get(vpm, target(h, tm)));
  });
  const auto seam_angles =
    boost::make_function_property_map<seam_halfedge, double>([&](seam_halfedge h) { return get(angles, h.tmhd); });
  auto seam_uv = internal::halfedge_map<Uv_point>(tm, Uv_point(0, 0)); // the uv of the seam mesh's vertices
  const std::string iterate_solver = r.solver;
  const std::size_t iterate_unknowns = r.unknowns, iterate_nonzeros = r.nonzeros;
  r.fail(Status::Success, "");
  internal::solve_uv_from_angles(seam, seam_angles, seam_uv,
                                 CGAL::parameters::check_validity(Validity_check::none)
                                   .vertex_point_map(seam_points)
                                   .solver(choose_parameter(get_parameter(np, internal_np::solver), Default_solver{})),
                                 r);
  r.solver = iterate_solver + " (iterations), " + r.solver + " (angles to uv)";
  r.unknowns = iterate_unknowns;
  r.nonzeros = iterate_nonzeros;
  if(!r) return r;
  for(auto f : faces(seam))
    for(seam_halfedge h : CGAL::halfedges_around_face(halfedge(f, seam), seam)) put(uv, h.tmhd, get(seam_uv, tm_halfedge(target(h, seam))));

  // 4. the figures
  {
    internal::Phase_timer timer(r.outcome);
    internal::measure_cone_map(tm, seams, uv, [&](vertex_descriptor v) { return get(angle_sum, v); }, r);
    r.quarter_turn_residual = check_seamlessness(tm, uv).largest_residual;
    timer.lap("seams");
  }
  internal::record_quality(r, tm, uv, np);
  internal::record_validity(r, tm, uv, np);
  r.fail(iteration_status, iteration_message);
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

#endif // CGAL_MESH_PARAMETERIZATION_ANGLE_SPACE_ABF_PLUS_PLUS_WITH_CONES_H
