// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_FREE_BORDER_INTERNAL_FLIP_FREE_START_H
#define CGAL_MESH_PARAMETERIZATION_FREE_BORDER_INTERNAL_FLIP_FREE_START_H

// The start of the flip-free optimizers (minimize_distortion(), the flip repair of lscm() and
// abf_plus_plus()): a barycentric map of the disk onto a circle, read into the optimizer's
// vector, counterclockwise, and scaled to the area of the surface. The mean-value map of the
// mollified edge lengths has positive weights, so onto a convex border it is an embedding
// (Floater 2003) whatever the 3D triangles; where round-off still leaves a face flipped or
// degenerate in it (weights of very different sizes around a vertex), Tutte's uniform weights,
// which ignore the geometry, give the start.

#include <CGAL/Mesh_parameterization/fixed_border/barycentric_map.h>
#include <CGAL/Mesh_parameterization/fixed_border/weights/uniform_weights.h>
#include <CGAL/Mesh_parameterization/free_border/internal/distortion_problem.h>
#include <CGAL/Mesh_parameterization/result.h>

#include <Eigen/Core>

#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

namespace CGAL {
namespace Mesh_parameterization {
namespace internal {

// The barycentric map start, not checked: mean value weights of the edge lengths mollified
// with `mollification_factor`, or Tutte's uniform weights.
template <typename TM, typename UvMap, typename VPM>
Result barycentric_start(const TM& tm, UvMap uv, const VPM& vpm, double mollification_factor, bool uniform)
{
  const auto np = parameters::vertex_point_map(vpm).check_validity(false).mollification_factor(mollification_factor);
  return uniform ? barycentric_map(tm, uv, np.weights(Uniform_weights{})) : barycentric_map(tm, uv, np);
}

// the faces of P whose Jacobian in x has no positive determinant
inline std::size_t count_not_positive(const Distortion_problem& P, const Eigen::VectorXd& x)
{
  std::size_t not_positive = 0;
  for(std::size_t f = 0; f < P.triangles.size(); ++f)
    not_positive += !(face_jacobian_matrix(P.frames[f], face_uv(x, P.triangles[f])).determinant() > 0);
  return not_positive;
}

// Reads the uv of the vertices of P (vertex i is vertex_of[i]) into x, mirrored if most of the
// uv area is clockwise and scaled to the area of P; returns the number of faces whose Jacobian
// then has no positive determinant (flipped, degenerate, or too small for double precision: a
// face whose corners are a few units in the last place apart, which the scaling may merge; the
// energies are infinite on them), and the uv area before the scaling in `uv_area`.
// `to_surface_area` false: neither mirrored nor scaled, the start of constraints in the caller's
// uv coordinates.
template <typename UvMap, typename Vertices>
std::size_t read_start(const Distortion_problem& P, const UvMap& uv, const Vertices& vertex_of, Eigen::VectorXd& x,
                       double& uv_area, bool to_surface_area = true)
{
  x.resize(Eigen::Index(2 * P.vertices));
  for(std::size_t i = 0; i < P.vertices; ++i) {
    const auto q = get(uv, vertex_of[i]);
    x[Eigen::Index(2 * i)] = CGAL::to_double(q.x());
    x[Eigen::Index(2 * i + 1)] = CGAL::to_double(q.y());
  }
  uv_area = 0;
  for(const auto& t : P.triangles) {
    const Face_uv q = face_uv(x, t);
    uv_area += 0.5 * ((q[1] - q[0]).x() * (q[2] - q[0]).y() - (q[1] - q[0]).y() * (q[2] - q[0]).x());
  }
  if(uv_area < 0 && to_surface_area) {
    for(std::size_t i = 0; i < P.vertices; ++i) x[Eigen::Index(2 * i + 1)] = -x[Eigen::Index(2 * i + 1)];
    uv_area = -uv_area;
  }
  if(!(uv_area > 0) || !std::isfinite(uv_area)) return P.triangles.size();
  if(to_surface_area) x *= std::sqrt(P.area / uv_area);
  return count_not_positive(P, x);
}

// Why neither the mean-value nor Tutte's map could start a flip-free optimizer.
inline std::string start_failure_message(std::size_t bad)
{
  return "no flip-free start: " + std::to_string(bad) +
         " faces are flipped, degenerate or too small for double precision in the mean-value and Tutte "
         "maps onto a circle (a cut that leaves long parts of the mesh, which those maps compress "
         "exponentially; cut further, e.g. distortion_driven_cut(), or give a start)";
}

// The whole start for a disk: the mean-value map, or Tutte's when some face is not
// counterclockwise in it, into x scaled to the area of P. Fails with the barycentric map's
// status, or Solver_failure if no start is flip-free.
template <typename TM, typename UvMap, typename VPM, typename Vertices>
Result flip_free_start(const TM& tm, UvMap uv, const VPM& vpm, double mollification_factor, const Distortion_problem& P,
                       const Vertices& vertex_of, Eigen::VectorXd& x)
{
  std::size_t bad = 0;
  double uv_area = 0;
  for(const bool uniform : {false, true}) {
    if(Result s = barycentric_start(tm, uv, vpm, mollification_factor, uniform); !s) return s;
    bad = read_start(P, uv, vertex_of, x, uv_area);
    if(bad == 0) return Result();
  }
  return Result(Status::Solver_failure, start_failure_message(bad));
}

} // namespace internal
} // namespace Mesh_parameterization
} // namespace CGAL

#endif // CGAL_MESH_PARAMETERIZATION_FREE_BORDER_INTERNAL_FLIP_FREE_START_H
