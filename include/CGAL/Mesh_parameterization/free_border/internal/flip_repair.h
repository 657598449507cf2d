// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_FREE_BORDER_INTERNAL_FLIP_REPAIR_H
#define CGAL_MESH_PARAMETERIZATION_FREE_BORDER_INTERNAL_FLIP_REPAIR_H

// The repair of the methods whose map may fold (lscm(), abf(), abf_plus_plus(); named parameter
// `repair_flips`): when the map a method wrote is not valid (not locally injective, or, after the
// full check, with overlaps), it is replaced by a map
// relaxed into the flip-free ones towards the method's own target. A folded map cannot be the
// start of a flip-free optimizer, so the relaxation starts from the flip-free start of
// minimize_distortion() (flip_free_start.h: the mean-value map of the disk on a circle, or
// Tutte's) and minimizes, with the same projected Newton method and border barrier, the MIPS
// energy of each face measured against the method's triangle for it rather than the 3D one:
// the mollified 3D triangle for LSCM (whose energy is conformal), the triangle of the solved
// angles for the angle-space methods. MIPS is the flip-free conformal energy (infinite on
// degenerate faces) and ignores scale, as the methods do; each face weighs its 3D area, as in
// LSCM. Every iterate is locally injective and, with the barrier, the border does not overlap
// itself, so the repaired map is bijective even where it is not converged.

#include <CGAL/Mesh_parameterization/free_border/distortion_energies.h>
#include <CGAL/Mesh_parameterization/free_border/internal/distortion_problem.h>
#include <CGAL/Mesh_parameterization/free_border/internal/flip_free_start.h>
#include <CGAL/Mesh_parameterization/free_border/internal/newton_minimizer.h>
#include <CGAL/Mesh_parameterization/internal/mollified_lengths.h>
#include <CGAL/Mesh_parameterization/internal/named_parameters_helpers.h>
#include <CGAL/Mesh_parameterization/metrics/quality_verdict.h>
#include <CGAL/Mesh_parameterization/result.h>
#include <CGAL/Mesh_parameterization/solvers/default_solver.h>
#include <CGAL/Mesh_parameterization/validity/check_input_mesh.h>
#include <CGAL/Mesh_parameterization/validity/uv_validity.h>

#include <Eigen/Core>

#include <array>
#include <cmath>
#include <string>
#include <vector>

namespace CGAL {
namespace Mesh_parameterization {
namespace internal {

// The iterations of the relaxation: those of minimize_distortion()'s default.
constexpr std::size_t flip_repair_iterations = 200;

// Whether np asks for the repair (false when it does not name `repair_flips`, so that a method
// called without it does not instantiate the repair).
template <typename NP>
constexpr bool may_repair_flips()
{
  return has_parameter<NP, internal_np::repair_flips_t>();
}

// The number of faces that make the map `uv` not valid (flipped or degenerate; at least 1 when
// the map is not valid otherwise: a fold vertex, overlaps), from the verdict of r when it has
// one (the check the caller asked for), else from a local check.
template <typename TM, typename UvMap, typename NP>
std::size_t faces_to_repair(const TM& tm, const UvMap& uv, const NP& np, Result& r)
{
  if(!r.validity) {
    const auto v = check_uv_validity(tm, uv, with_parameter<internal_np::check_validity_t>(np, Validity_check::local));
    Validity_counts c;
    c.flipped_faces = v.flipped_faces.size();
    c.degenerate_uv_faces = v.degenerate_faces.size();
    c.non_injective_vertices = v.non_injective_vertices.size();
    if(c.is_locally_injective()) return 0;
    r.validity = c; // the map was found invalid: the result says so, repaired or not
  }
  const Validity_counts& c = *r.validity;
  if(c.is_valid()) return 0;
  return std::max<std::size_t>(c.flipped_faces + c.degenerate_uv_faces, 1);
}

// Repairs the map `uv` that a method wrote into r, if np asks for it and the map is not valid
// (faces_to_repair()). `target_triangle(h0, x1, x2, y2)` gives the method's triangle of the face of h0, as
// the frame of add_lscm_energy(): source(h0) at (0, 0), source(next(h0)) at (x1, 0),
// source(prev(h0)) at (x2, y2), y2 > 0; it is scaled to the area of the mollified 3D face. On success the map is
// replaced, r.repaired_faces is set and the status and verdicts are those of the new map; a
// repair that cannot run (not a disk, no flip-free start) leaves the map and says why.
template <typename TM, typename UvMap, typename NP, typename Target>
void repair_flips(const TM& tm, UvMap uv, const NP& np, const Target& target_triangle, Result& r)
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  using Uv_point = typename boost::property_traits<UvMap>::value_type;
  using vertex_descriptor = typename boost::graph_traits<TM>::vertex_descriptor;
  if constexpr(may_repair_flips<NP>()) {
    if(!bool(choose_parameter(get_parameter(np, internal_np::repair_flips), false))) return;
    if(r.status() != Status::Success && r.status() != Status::Invalid_map && r.status() != Status::Not_converged)
      return; // no map was written
    Phase_timer timer(r.outcome);
    const std::size_t bad = faces_to_repair(tm, uv, np, r);
    if(bad == 0) return;
    auto cannot = [&](const std::string& why) {
      conclude_validity(r);
      r.fail(Status::Invalid_map, r.message() + "; repair_flips could not run: " + why);
    };
    if(Outcome c = check_input_mesh(tm, Topology_requirement::Disk, np); !c)
      return cannot("its flip-free start needs a disk (" + c.message() + ")");
    const auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                      get_const_property_map(CGAL::vertex_point, tm));

    // the problem: the method's triangles, each with the area of its mollified 3D face
    auto index = vertex_map<int>(tm, -1);
    std::vector<vertex_descriptor> vertex_of;
    for(auto v : vertices(tm)) {
      if(halfedge(v, tm) == boost::graph_traits<TM>::null_halfedge()) continue;
      put(index, v, int(vertex_of.size()));
      vertex_of.push_back(v);
    }
    Distortion_problem P;
    P.vertices = vertex_of.size();
    P.triangles.reserve(num_faces(tm));
    P.frames.reserve(num_faces(tm));
    for(auto f : faces(tm)) {
      const auto h = halfedge(f, tm);
      P.triangles.push_back({get(index, source(h, tm)), get(index, source(next(h, tm), tm)), get(index, target(next(h, tm), tm))});
      double x1, x2, y2, a1, a2, b2;
      if(!target_triangle(h, x1, x2, y2) ||
         !local_frame(to_array(get(vpm, source(h, tm))), to_array(get(vpm, target(h, tm))),
                      to_array(get(vpm, target(next(h, tm), tm))), r.mollification_offset, a1, a2, b2))
        return cannot("a face has no target triangle");
      const double scale = std::sqrt((a1 * b2) / (x1 * y2));
      P.frames.emplace_back();
      set_face_frame(scale * x1, scale * x2, scale * y2, P.frames.back());
    }
    if(!finish_distortion_problem(P)) return cannot("the border is not made of loops");
    Eigen::VectorXd x;
    if(Result s = flip_free_start(tm, uv, vpm, mollification_factor(np), P, vertex_of, x); !s)
      return cannot(s.message());

    Minimization_options options;
    options.maximum_iterations = flip_repair_iterations;
    auto solver = choose_parameter(get_parameter(np, internal_np::solver), Default_symmetric_solver{});
    const Minimization_outcome out = newton_minimize(Mips_energy{}, P, x, options, solver);
    if(!x.allFinite() || !std::isfinite(out.energy)) return cannot("the relaxation gave non-finite uv");
    for(std::size_t i = 0; i < P.vertices; ++i)
      put(uv, vertex_of[i], Uv_point(x[Eigen::Index(2 * i)], x[Eigen::Index(2 * i + 1)]));
    r.repaired_faces = bad;
    const bool converged = out.stop != Minimization_stop::iterations && out.stop != Minimization_stop::stalled;
    r.fail(converged ? Status::Success : Status::Not_converged,
           "repaired " + std::to_string(bad) + " flipped or degenerate faces: the map is relaxed from a flip-free "
             "start towards the method's triangles (MIPS, " + std::to_string(out.iterations) + " iterations" +
             (converged ? ")" : ", stopped before convergence)"));
    r.validity.reset();
    record_quality(r, tm, uv, np);
    record_validity(r, tm, uv, np);
    timer.lap("flip repair");
    conclude_validity(r);
  }
}

} // namespace internal
} // namespace Mesh_parameterization
} // namespace CGAL

#endif // CGAL_MESH_PARAMETERIZATION_FREE_BORDER_INTERNAL_FLIP_REPAIR_H
