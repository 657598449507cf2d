// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_SPHERE_PRAUN_HOPPE_MAP_H
#define CGAL_MESH_PARAMETERIZATION_SPHERE_PRAUN_HOPPE_MAP_H

/// \file praun_hoppe_map.h
/// A spherical map of a closed genus-0 mesh by multiresolution stretch-minimizing embedding
/// (Praun & Hoppe 2003; Shapiro & Tal 1998; course §8.1): the mesh coarsened to a tetrahedron,
/// the vertices inserted back inside their spherical kernels, the stretch relaxed at each level.

#include <CGAL/Mesh_parameterization/concepts.h>
#include <CGAL/Mesh_parameterization/sphere/internal/indexed_sphere_mesh.h>
#include <CGAL/Mesh_parameterization/sphere/internal/multiresolution_sphere.h>
#include <CGAL/Mesh_parameterization/sphere/spherical_distortion.h>
#include <CGAL/Mesh_parameterization/sphere/spherical_result.h>
#include <CGAL/Mesh_parameterization/validity/check_input_mesh.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Mesh_parameterization {

/// \ingroup PkgMeshParameterizationSphere
/// Maps the closed genus-0 mesh `tm` onto the unit sphere by multiresolution stretch-minimizing
/// embedding (Praun & Hoppe 2003; Shapiro & Tal 1998; course §8.1). A copy of the connectivity
/// is coarsened by half-edge collapses (each vertex merged into a neighbour, the shortest 3D
/// edge first, in rounds that remove an independent set of vertices; a collapse is made only
/// when the link condition holds, so every level is a closed genus-0 triangulation) down to a
/// tetrahedron, which is placed on a regular tetrahedron inscribed in the sphere. The vertices
/// are then inserted back in the reverse order, each strictly inside the spherical kernel of its
/// one-ring \f$r_1 \dots r_d\f$, the intersection of the hemispheres
/// \f$\det(r_k, r_{k+1}, x) > 0\f$, which contains points near the vertex it was merged into:
/// every level is a bijection onto the sphere. After each round whose level has grown by a
/// quarter, every vertex is moved, inside its kernel, to decrease the L2 stretch of its faces
/// (Sander et al. 2001: \f$\sum_T A_T (\Gamma_T^2 + \gamma_T^2)/2\f$, \f$\Gamma_T \ge \gamma_T\f$
/// the singular values of the map from the chord triangle of the face on the sphere to its 3D
/// triangle, \f$A_T\f$ the 3D area), by a diagonal Newton step with central differences in the
/// tangent plane, bounded by the kernel and halved until the stretch decreases (a vertex that
/// moved less than `tolerance` is left until a neighbour moves more). The chord area of a face is
/// taken times the distance of its plane from the centre, so that the stretch grows without
/// bound as a face nears the centre, and the 3D triangles of the coarse levels, which may be
/// flat, are blended with equilateral ones (a tenth of their mean squared edge length) so that
/// none can collapse. The finest level is relaxed for `maximum_iterations` sweeps, or until no
/// vertex moved more than `tolerance`.
///
/// \tparam TriangleMesh a model of `Triangle_face_graph`
/// \tparam SpherePointMap a model of `Sphere_point_map`
/// \param tm the input mesh, a closed surface of genus 0; it is not modified
/// \param sphere_points receives the point on the unit sphere of every vertex that has a face
/// \param np optional named parameters among those listed below
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{maximum_iterations}
///     \cgalParamDescription{the largest number of sweeps of the stretch relaxation on the finest
///       level (the coarser levels have two each)}
///     \cgalParamDefault{8}
///   \cgalParamNEnd
///   \cgalParamNBegin{tolerance}
///     \cgalParamDescription{the largest move of a vertex in a sweep of the finest level at which
///       the relaxation stops}
///     \cgalParamDefault{1e-4}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_point_map} \cgalParamDefault{`get(CGAL::vertex_point, tm)`} \cgalParamNEnd
///   \cgalParamNBegin{geom_traits} \cgalParamDefault{the kernel of the vertex points} \cgalParamNEnd
/// \cgalNamedParamsEnd
/// \return a `Spherical_result` whose `iterations` is the number of sweeps of the finest level:
///   on failure its status says why (the input checks of `check_input_mesh()` for
///   `Topology_requirement::Closed_genus_0`, among them `Status::Not_a_sphere`;
///   `Status::Solver_failure` when the coarsening finds no edge to collapse or a kernel is empty
///   in floating point) and `sphere_points` is not written; `Status::Invalid_map` when the exact
///   judge finds the written map not bijective (which the construction is meant to exclude).
template <Triangle_face_graph TriangleMesh, typename SpherePointMap,
          typename NamedParameters = CGAL::parameters::Default_named_parameters>
  requires Sphere_point_map<SpherePointMap, TriangleMesh>
Spherical_result praun_hoppe_spherical_map(const TriangleMesh& tm, SpherePointMap sphere_points,
                                           const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  const auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                    get_const_property_map(CGAL::vertex_point, tm));
  const std::size_t maximum_iterations =
    choose_parameter(get_parameter(np, internal_np::maximum_iterations), std::size_t(8));
  const double tolerance = choose_parameter(get_parameter(np, internal_np::tolerance), 1e-4);

  Spherical_result r;
  r.method = "Praun-Hoppe, multiresolution stretch";
  internal::Phase_timer timer(r.outcome);
  if(Outcome c = check_input_mesh(tm, Topology_requirement::Closed_genus_0, np); !c) {
    r.outcome.fail(c.status(), c.message());
    return r;
  }
  const internal::Indexed_sphere_mesh<TriangleMesh> m(tm, vpm);
  const std::size_t n = m.vertices.size();
  // the 3D points scaled to the area of the sphere
  std::vector<Eigen::Vector3d> p(n);
  const double scale = std::sqrt(4 * CGAL_PI / m.total_area);
  for(std::size_t i = 0; i < n; ++i) p[i] = scale * m.point(tm, vpm, int(i));
  internal::Ring_mesh mesh;
  if(!mesh.build(n, m.faces)) {
    r.outcome.fail(Status::Not_a_sphere, "the faces around a vertex do not form one cycle");
    return r;
  }
  timer.lap("input checks");

  // coarsening: rounds of collapses of untouched vertices, the shortest edge first
  internal::Collapse_sequence seq;
  std::vector<int> mark(n, -1), touched(n, -1);
  std::vector<char> alive(n, 1);
  std::size_t alive_count = n;
  std::size_t degree_cap = 16;
  int stamp = 0;
  std::vector<std::pair<double, int>> order, candidates;
  for(int round = 0; alive_count > 4; ++round) {
    order.clear();
    for(std::size_t v = 0; v < n; ++v) {
      if(!alive[v]) continue;
      double shortest = std::numeric_limits<double>::infinity();
      for(int w : mesh.ring[v]) shortest = std::min(shortest, (p[std::size_t(w)] - p[v]).squaredNorm());
      order.emplace_back(shortest, int(v));
    }
    std::sort(order.begin(), order.end());
    const std::size_t before = seq.records.size();
    for(const auto& [length, v] : order) {
      if(alive_count <= 4) break;
      if(touched[std::size_t(v)] == round) continue;
      const auto& rv = mesh.ring[std::size_t(v)];
      candidates.clear();
      for(int u : rv) candidates.emplace_back((p[std::size_t(u)] - p[std::size_t(v)]).squaredNorm(), u);
      std::sort(candidates.begin(), candidates.end());
      for(const auto& [l, u] : candidates) {
        if(mesh.ring[std::size_t(u)].size() + rv.size() > degree_cap + 4) continue;
        if(!internal::collapse(mesh, v, u, seq, mark, ++stamp)) continue;
        alive[std::size_t(v)] = 0;
        --alive_count;
        touched[std::size_t(v)] = round;
        const auto& c = seq.records.back();
        for(std::size_t k = 0; k < c.size; ++k) touched[std::size_t(seq.rings[c.first + k])] = round;
        break;
      }
    }
    if(seq.records.size() == before) {
      if(degree_cap < n) {
        degree_cap = n;
        continue;
      }
      r.outcome.fail(Status::Solver_failure, "the coarsening found no edge to collapse at " +
                                               std::to_string(alive_count) + " vertices");
      return r;
    }
    seq.round_ends.push_back(seq.records.size());
  }
  timer.lap("coarsening");

  // the tetrahedron on the sphere
  internal::Sphere_points x(n, Eigen::Vector3d::Zero());
  {
    std::vector<int> base;
    for(std::size_t v = 0; v < n; ++v)
      if(alive[v]) base.push_back(int(v));
    const double s = 1 / std::sqrt(3.);
    const Eigen::Vector3d corners[4] = {{s, s, s}, {s, -s, -s}, {-s, s, -s}, {-s, -s, s}};
    const auto& r0 = mesh.ring[std::size_t(base[0])];
    const int order4[4] = {base[0], r0[0], r0[1], r0[2]};
    for(int k = 0; k < 4; ++k) x[std::size_t(order4[k])] = corners[k];
    if(x[std::size_t(order4[0])].dot(x[std::size_t(order4[1])].cross(x[std::size_t(order4[2])])) < 0)
      std::swap(x[std::size_t(order4[1])], x[std::size_t(order4[2])]);
  }

  // refinement: reverse vertex splits, each vertex inside its kernel, and the relaxation
  internal::Vertex_stretch stretch;
  std::vector<int> active;
  for(std::size_t v = 0; v < n; ++v)
    if(alive[v]) active.push_back(int(v));
  auto relax = [&](int i) {
    stretch.set(i, mesh.ring[std::size_t(i)], p, x);
    Eigen::Vector3d y = x[std::size_t(i)];
    const bool moved = internal::stretch_step(stretch, y, x);
    const double move = (y - x[std::size_t(i)]).norm();
    x[std::size_t(i)] = y;
    return moved ? move : 0.;
  };
  std::size_t relaxed_size = 4;
  std::vector<char> quiet(n, 0); // vertices that moved by less than `tolerance`, nor did their neighbours since
  std::vector<internal::Vertex_stretch::Face> cache;
  std::vector<std::size_t> cache_start(n, 0);

  bool kernel_failure = false;
  for(std::size_t round = seq.round_ends.size(); round-- > 0 && !kernel_failure;) {
    const std::size_t begin = round == 0 ? 0 : seq.round_ends[round - 1];
    for(std::size_t c = seq.round_ends[round]; c-- > begin;) {
      const internal::Collapse_record& rec = seq.records[c];
      internal::split(mesh, seq, rec);
      const int v = rec.v;
      const int* ring = seq.rings.data() + rec.first;
      stretch.set(v, mesh.ring[std::size_t(v)], p, x);
      Eigen::Vector3d y;
      if(!internal::kernel_point_near(stretch, ring, rec.size, x, y)) {
        kernel_failure = true;
        break;
      }
      // towards the mean of the ring as far as the kernel allows, then down the stretch
      Eigen::Vector3d mean = Eigen::Vector3d::Zero();
      for(std::size_t k = 0; k < rec.size; ++k) mean += x[std::size_t(ring[k])];
      if(mean.norm() > 0) {
        mean.normalize();
        const double t = std::min(1., 0.8 * stretch.reach(y, mean));
        const Eigen::Vector3d z = (y + t * (mean - y)).normalized();
        if(stretch.inside(z)) y = z;
      }
      x[std::size_t(v)] = y;
      // the new vertex and the one it was merged into, whose faces towards it are thin
      relax(v);
      relax(ring[0]);
      relax(v);
      active.push_back(v);
    }
    if(kernel_failure) break;
    const bool finest = round == 0;
    if(!finest && 4 * active.size() < 5 * relaxed_size) continue;
    relaxed_size = active.size();
    // the coarse levels are cheap: more sweeps there
    const std::size_t sweeps = finest ? maximum_iterations : std::clamp<std::size_t>(20000 / active.size(), 2, 50);
    // the 3D data of the faces of the level, computed once for its sweeps
    cache.clear();
    for(int i : active) {
      quiet[std::size_t(i)] = 0;
      cache_start[std::size_t(i)] = cache.size();
      stretch.set_geometry(i, mesh.ring[std::size_t(i)], p);
      cache.insert(cache.end(), stretch.faces.begin(), stretch.faces.end());
    }
    for(std::size_t s = 0; s < sweeps; ++s) {
      double largest = 0;
      for(int i : active) {
        if(quiet[std::size_t(i)]) continue;
        const auto begin = cache.begin() + std::ptrdiff_t(cache_start[std::size_t(i)]);
        stretch.faces.assign(begin, begin + std::ptrdiff_t(mesh.ring[std::size_t(i)].size()));
        stretch.set_normals(x);
        Eigen::Vector3d y = x[std::size_t(i)];
        const double move = internal::stretch_step(stretch, y, x) ? (y - x[std::size_t(i)]).norm() : 0.;
        x[std::size_t(i)] = y;
        largest = std::max(largest, move);
        if(move <= tolerance) quiet[std::size_t(i)] = 1;
        else for(int w : mesh.ring[std::size_t(i)]) quiet[std::size_t(w)] = 0;
      }
      if(finest) {
        ++r.iterations;
        if(largest <= tolerance) break;
      }
    }
  }
  timer.lap("refinement and relaxation");
  if(kernel_failure) {
    r.outcome.fail(Status::Solver_failure,
                   "the kernel of a vertex's one-ring is empty in floating point; the sphere points are not written");
    return r;
  }
  internal::write_sphere_points(m, x, sphere_points);
  internal::conclude_spherical_map(r, tm, vpm, m, x);
  timer.lap("validity and distortion");
  return r;
}

} // namespace Mesh_parameterization
} // namespace CGAL

#endif
