// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_INTERNAL_ONE_RING_H
#define CGAL_MESH_PARAMETERIZATION_INTERNAL_ONE_RING_H

#include <CGAL/Mesh_parameterization/internal/named_parameters_helpers.h>
#include <CGAL/boost/graph/iterator.h>

#include <Eigen/Core>

#include <cmath>
#include <vector>

namespace CGAL {
namespace Mesh_parameterization {
namespace internal {

// The one-ring of an interior vertex v: its point and the points of its neighbours n_k =
// source(h_k) for the halfedges h_k of halfedges_around_target(halfedge(v)). Consecutive
// neighbours n_k, n_{k+1} (cyclically) span the face of h_k, the triangle (n_k, v, n_{k+1}).
struct One_ring
{
  Eigen::Vector3d center;
  std::vector<Eigen::Vector3d> neighbors;

  std::size_t size() const { return neighbors.size(); }
  const Eigen::Vector3d& operator[](std::size_t k) const { return neighbors[k]; }
  const Eigen::Vector3d& next(std::size_t k) const { return neighbors[(k + 1) % size()]; }
  const Eigen::Vector3d& prev(std::size_t k) const { return neighbors[(k + size() - 1) % size()]; }
};

template <typename TM, typename VPM>
const One_ring& gather_one_ring(typename boost::graph_traits<TM>::vertex_descriptor v,
                                const TM& tm, const VPM& vpm)
{
  thread_local One_ring ring;
  const auto c = to_array(get(vpm, v));
  ring.center = Eigen::Vector3d(c[0], c[1], c[2]);
  ring.neighbors.clear();
  for(auto h : CGAL::halfedges_around_target(halfedge(v, tm), tm)) {
    const auto p = to_array(get(vpm, source(h, tm)));
    ring.neighbors.emplace_back(p[0], p[1], p[2]);
  }
  return ring;
}

// cotangent of the angle at a of the triangle (a, b, c)
inline double cot_at(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c)
{
  const Eigen::Vector3d u = b - a, w = c - a;
  return u.dot(w) / u.cross(w).norm();
}

// angle at a of the triangle (a, b, c), in [0, pi]
inline double angle_at(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c)
{
  const Eigen::Vector3d u = b - a, w = c - a;
  return std::atan2(u.cross(w).norm(), u.dot(w));
}

// tan(alpha / 2) for the angle alpha at a of (a, b, c), by the half-angle formula
// sin(alpha) / (1 + cos(alpha)), stable for small angles.
inline double tan_half_angle_at(const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                const Eigen::Vector3d& c)
{
  const Eigen::Vector3d u = b - a, w = c - a;
  return u.cross(w).norm() / (u.norm() * w.norm() + u.dot(w));
}

} // namespace internal
} // namespace Mesh_parameterization
} // namespace CGAL

#endif
