// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_CUTTING_VERTEX_VISIBILITY_H
#define CGAL_MESH_PARAMETERIZATION_CUTTING_VERTEX_VISIBILITY_H

/// \file vertex_visibility.h
/// How much of the world sees each vertex (the visibility of Seamster, Sheffer & Hart 2002):
/// seams laid where it is low are hard to see on the textured surface.

#include <CGAL/Mesh_parameterization/concepts.h>
#include <CGAL/Mesh_parameterization/internal/named_parameters_helpers.h>
#include <CGAL/Mesh_parameterization/internal/parallel_chunks.h>
#include <CGAL/Mesh_parameterization/result.h>

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/tags.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

namespace CGAL {
namespace Mesh_parameterization {
namespace internal {

// `count` directions spread evenly over the unit sphere (a Fibonacci spiral): the same set on
// every call, so that visibilities are repeatable
inline std::vector<std::array<double, 3>> sphere_directions(std::size_t count)
{
  std::vector<std::array<double, 3>> d;
  const double golden = std::numbers::pi * (3 - std::sqrt(5.));
  for(std::size_t i = 0; i < count; ++i) {
    const double z = 1 - (2 * double(i) + 1) / double(count);
    const double r = std::sqrt(std::max(0., 1 - z * z));
    d.push_back({r * std::cos(golden * double(i)), r * std::sin(golden * double(i)), z});
  }
  return d;
}

} // namespace internal

/// \ingroup PkgMeshParameterizationCutting
/// Computes the visibility of every vertex of `tm`, as Seamster (Sheffer & Hart 2002) weighs
/// its seams: the fraction of the directions of the open half-space above the vertex (the side
/// its normal, the sum of the cross products of its faces, points to) in which a ray leaving
/// the vertex meets no face of `tm`. A vertex on a convex part of a closed surface sees the
/// whole half-space (1); one at the bottom of a fold, a crease or between the legs of a figure
/// sees a small part of it (towards 0); so the value says how much of the surroundings of an
/// object sees the point, which is how conspicuous a seam through it is. The directions are a
/// fixed set of 64 spread evenly over the sphere (about 32 in each half-space), so the values
/// are multiples of about 1/32 and repeatable; the rays are tested against an AABB tree of the
/// faces with exact predicates (`CGAL::Epick`). The cost is about 32 ray queries per vertex: the
/// vertices are shared among threads under `CGAL::Parallel_tag`, with the same result.
///
/// Pass the map to `seamster_cut()` (named parameter `vertex_visibility_map`) to lay seams
/// where they are least seen.
///
/// \tparam ConcurrencyTag `CGAL::Sequential_tag` or `CGAL::Parallel_tag`
/// \tparam VisibilityMap a writable vertex → `double` property map
/// \param tm a triangle mesh; it is not modified
/// \param visibility receives the visibility, in [0, 1], of every vertex that has a face (1 for
///   a vertex whose normal vanishes, e.g. on a flat fold: none of its half-spaces is preferred)
/// \param np optional named parameters
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{vertex_point_map} \cgalParamDefault{`get(CGAL::vertex_point, tm)`} \cgalParamNEnd
/// \cgalNamedParamsEnd
/// \return an `Outcome`: `Status::Empty_mesh` for a mesh without faces, `Status::Non_finite_coordinates`
///   for a point that is not finite, otherwise success.
template <typename ConcurrencyTag = CGAL::Sequential_tag, Triangle_face_graph TriangleMesh, typename VisibilityMap,
          typename NamedParameters = CGAL::parameters::Default_named_parameters>
  requires requires(VisibilityMap m, typename boost::graph_traits<TriangleMesh>::vertex_descriptor v) { put(m, v, 0.); }
Outcome vertex_visibility(const TriangleMesh& tm, VisibilityMap visibility,
                          const NamedParameters& np = CGAL::parameters::default_values())
{
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  using Triangles = std::vector<K::Triangle_3>;
  using Tree = CGAL::AABB_tree<CGAL::AABB_traits<K, CGAL::AABB_triangle_primitive<K, Triangles::const_iterator>>>;
  using vertex_descriptor = typename boost::graph_traits<TriangleMesh>::vertex_descriptor;
  const auto vpm = CGAL::parameters::choose_parameter(CGAL::parameters::get_parameter(np, CGAL::internal_np::vertex_point),
                                                      get_const_property_map(CGAL::vertex_point, tm));
  Outcome out;
  internal::Phase_timer timer(out);
  if(CGAL::is_empty(tm) || faces(tm).empty()) return out.fail(Status::Empty_mesh, "the mesh has no face");
  auto point = [&](vertex_descriptor v) { return internal::to_array(get(vpm, v)); };
  Triangles triangles;
  triangles.reserve(num_faces(tm));
  double lo[3] = {HUGE_VAL, HUGE_VAL, HUGE_VAL}, hi[3] = {-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
  for(auto f : faces(tm)) {
    const auto h = halfedge(f, tm);
    std::array<K::Point_3, 3> p;
    int k = 0;
    for(auto v : {source(h, tm), target(h, tm), target(next(h, tm), tm)}) {
      const auto a = point(v);
      if(!std::isfinite(a[0]) || !std::isfinite(a[1]) || !std::isfinite(a[2]))
        return out.fail(Status::Non_finite_coordinates, "a vertex point is not finite");
      for(int i = 0; i < 3; ++i) lo[i] = std::min(lo[i], a[std::size_t(i)]), hi[i] = std::max(hi[i], a[std::size_t(i)]);
      p[std::size_t(k++)] = K::Point_3(a[0], a[1], a[2]);
    }
    triangles.emplace_back(p[0], p[1], p[2]);
  }
  Tree tree(triangles.begin(), triangles.end());
  timer.lap("tree");

  const std::vector<std::array<double, 3>> directions = internal::sphere_directions(64);
  // Each ray starts a hair's breadth along its direction, so that it leaves the faces of its
  // vertex (which it would otherwise meet at its origin) and meets only what lies beyond.
  const double offset = 1e-9 * std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) +
                                         (hi[2] - lo[2]) * (hi[2] - lo[2]));
  std::vector<vertex_descriptor> with_faces;
  for(auto v : vertices(tm))
    if(halfedge(v, tm) != boost::graph_traits<TriangleMesh>::null_halfedge())
      with_faces.push_back(v);
  std::vector<double> value(with_faces.size(), 1.);
  const std::size_t chunks = internal::chunk_count(internal::runs_in_parallel<ConcurrencyTag>(), with_faces.size(), 256);
  internal::for_each_chunk(with_faces.size(), chunks, [&](std::size_t, std::size_t begin, std::size_t end) {
    for(std::size_t i = begin; i < end; ++i) {
      const vertex_descriptor v = with_faces[i];
      const auto c = point(v);
      std::array<double, 3> n{0., 0., 0.};
      for(auto h : CGAL::halfedges_around_target(halfedge(v, tm), tm)) {
        if(CGAL::is_border(h, tm)) continue;
        const auto a = point(source(h, tm)), b = point(target(next(h, tm), tm));
        const double u[3] = {a[0] - c[0], a[1] - c[1], a[2] - c[2]}, w[3] = {b[0] - c[0], b[1] - c[1], b[2] - c[2]};
        // the face of h runs a, v, b counterclockwise: its normal is (v - a) × (b - v) = w × u
        n[0] += w[1] * u[2] - w[2] * u[1], n[1] += w[2] * u[0] - w[0] * u[2], n[2] += w[0] * u[1] - w[1] * u[0];
      }
      std::size_t above = 0, seen = 0;
      for(const auto& d : directions) {
        if(!(d[0] * n[0] + d[1] * n[1] + d[2] * n[2] > 0)) continue;
        ++above;
        const K::Point_3 origin(c[0] + offset * d[0], c[1] + offset * d[1], c[2] + offset * d[2]);
        if(!tree.do_intersect(K::Ray_3(origin, K::Vector_3(d[0], d[1], d[2])))) ++seen;
      }
      if(above > 0) value[i] = double(seen) / double(above);
    }
  });
  for(std::size_t i = 0; i < with_faces.size(); ++i) put(visibility, with_faces[i], value[i]);
  timer.lap("rays");
  return out;
}

} // namespace Mesh_parameterization
} // namespace CGAL

#endif // CGAL_MESH_PARAMETERIZATION_CUTTING_VERTEX_VISIBILITY_H
