// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_SPHERE_INTERNAL_INDEXED_SPHERE_MESH_H
#define CGAL_MESH_PARAMETERIZATION_SPHERE_INTERNAL_INDEXED_SPHERE_MESH_H

// What the spherical maps share: the mesh as index triples with its 3D face areas, the points on
// the sphere as an array, and the conversions to and from the user's property map.

#include <CGAL/Mesh_parameterization/internal/named_parameters_helpers.h>
#include <CGAL/Mesh_parameterization/sphere/spherical_validity.h>

#include <CGAL/boost/graph/iterator.h>

#include <Eigen/Core>

#include <array>
#include <cmath>
#include <cstddef>
#include <utility>
#include <vector>

namespace CGAL {
namespace Mesh_parameterization {
namespace internal {

template <typename TM>
struct Indexed_sphere_mesh
{
  using vertex_descriptor = typename boost::graph_traits<TM>::vertex_descriptor;
  std::vector<vertex_descriptor> vertices;        // rank -> vertex (those with a face)
  std::vector<std::array<int, 3>> faces;          // corners, in the order of faces(tm)
  std::vector<double> areas;                      // 3D area of each face
  double total_area = 0;
  decltype(vertex_map<int>(std::declval<const TM&>(), 0)) index; // vertex -> rank, -1 if isolated

  template <typename VPM>
  Indexed_sphere_mesh(const TM& tm, const VPM& vpm) : index(vertex_map<int>(tm, -1))
  {
    faces.reserve(num_faces(tm));
    for(auto f : CGAL::faces(tm)) {
      std::array<int, 3> t{};
      int k = 0;
      for(auto v : CGAL::vertices_around_face(halfedge(f, tm), tm)) {
        if(get(index, v) < 0) {
          put(index, v, int(vertices.size()));
          vertices.push_back(v);
        }
        if(k < 3) t[std::size_t(k++)] = get(index, v);
      }
      faces.push_back(t);
      const Eigen::Vector3d a = point(tm, vpm, t[0]), b = point(tm, vpm, t[1]), c = point(tm, vpm, t[2]);
      areas.push_back(0.5 * (b - a).cross(c - a).norm());
      total_area += areas.back();
    }
    // a mesh whose faces all have zero area: every face weighs the same
    if(!(total_area > 0)) {
      for(double& a : areas) a = 1;
      total_area = double(areas.size());
    }
  }

  template <typename VPM>
  Eigen::Vector3d point(const TM&, const VPM& vpm, int i) const
  {
    const auto p = to_array(get(vpm, vertices[std::size_t(i)]));
    return {p[0], p[1], p[2]};
  }
};

using Sphere_points = std::vector<Eigen::Vector3d>;

// The area-weighted centroid of the faces on the sphere: each face weighs its 3D area and sits
// at the projection on the sphere of the mean of its corners.
template <typename TM>
Eigen::Vector3d area_centroid(const Indexed_sphere_mesh<TM>& m, const Sphere_points& x)
{
  Eigen::Vector3d mu = Eigen::Vector3d::Zero();
  for(std::size_t f = 0; f < m.faces.size(); ++f) {
    const auto& t = m.faces[f];
    const Eigen::Vector3d c = x[std::size_t(t[0])] + x[std::size_t(t[1])] + x[std::size_t(t[2])];
    const double n = c.norm();
    if(n > 0) mu += (m.areas[f] / n) * c;
  }
  return mu / m.total_area;
}

template <typename TM, typename SphereMap>
void write_sphere_points(const Indexed_sphere_mesh<TM>& m, const Sphere_points& x, SphereMap& out)
{
  using Point = typename boost::property_traits<SphereMap>::value_type;
  for(std::size_t i = 0; i < m.vertices.size(); ++i) put(out, m.vertices[i], Point(x[i][0], x[i][1], x[i][2]));
}

template <typename TM, typename SphereMap>
Sphere_points read_sphere_points(const Indexed_sphere_mesh<TM>& m, const SphereMap& in)
{
  Sphere_points x(m.vertices.size());
  for(std::size_t i = 0; i < m.vertices.size(); ++i) {
    const auto p = to_vector3(get(in, m.vertices[i]));
    x[i] = Eigen::Vector3d(p[0], p[1], p[2]);
  }
  return x;
}

} // namespace internal
} // namespace Mesh_parameterization
} // namespace CGAL

#endif
