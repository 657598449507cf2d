// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_INTERNAL_MOLLIFIED_LENGTHS_H
#define CGAL_MESH_PARAMETERIZATION_INTERNAL_MOLLIFIED_LENGTHS_H

// Intrinsic mollification (Sharp & Crane 2020, "A Laplacian for nonmanifold triangle meshes",
// §4.5): every edge length is lengthened by the same offset epsilon, the smallest that makes
// every triangle satisfy its triangle inequalities with a margin delta,
//   l_ij + l_jk >= l_ki + delta,   epsilon = max(0, max over corners of delta - l_ij - l_jk + l_ki),
// delta a small fraction of the mean edge length (named parameter `mollification_factor`).
// The lengths then describe a triangle of positive area for every face, zero-area ones
// included (collinear corners, repeated positions), so that cotangents, angles, areas and
// face frames are finite everywhere; on a mesh whose triangles all have the margin already,
// epsilon is 0 and nothing changes. The quantities below take the 3D corners and the offset;
// with an offset of 0 they are computed from the points as before (same round-off), with an
// offset from the lengthened edge lengths alone.

#include <CGAL/Mesh_parameterization/internal/named_parameters_helpers.h>
#include <CGAL/Mesh_parameterization/internal/one_ring.h>
#include <CGAL/Mesh_parameterization/metrics/face_jacobian.h>
#include <CGAL/Mesh_parameterization/parameters.h>
#include <CGAL/Mesh_parameterization/result.h>

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <utility>

namespace CGAL {
namespace Mesh_parameterization {
namespace internal {

// The default of `mollification_factor`: delta is this fraction of the mean edge length. A
// collinear triple of two equal edges then becomes a cap whose base angles are about half a
// degree: thin, but a triangle that every solve and every uv predicate sees as one.
constexpr double default_mollification_factor = 1e-4;

// The `mollification_factor` of np, or its default; negative or non-finite values are given
// back as they are for the caller to refuse (valid_mollification_factor()).
template <typename NP>
double mollification_factor(const NP& np)
{
  return double(CGAL::parameters::choose_parameter(CGAL::parameters::get_parameter(np, internal_np::mollification_factor),
                                                   default_mollification_factor));
}

inline bool valid_mollification_factor(double factor) { return factor >= 0 && std::isfinite(factor); }

inline Outcome invalid_mollification_factor()
{
  return Outcome(Status::Invalid_option, "mollification_factor must be finite and non-negative");
}

// 4 |T| of the triangle with edge lengths a, b, c, by Kahan's ordering of Heron's formula
// (accurate for needles and caps); 0 when the lengths violate a triangle inequality.
inline double four_area_from_lengths(double a, double b, double c)
{
  if(a < b) std::swap(a, b);
  if(b < c) std::swap(b, c);
  if(a < b) std::swap(a, b); // a >= b >= c
  const double p = (a + (b + c)) * (c - (a - b)) * (c + (a - b)) * (a + (b - c));
  return p > 0 ? std::sqrt(p) : 0.;
}

// The angle opposite the edge a of the triangle (a, b, c), by 2bc sin = 4|T| and 2bc cos =
// b^2 + c^2 - a^2, and its cotangent and half-angle tangent, sin / (1 + cos) = 4|T| / ((b + c
// - a)(b + c + a)).
inline double angle_from_lengths(double a, double b, double c)
{
  return std::atan2(four_area_from_lengths(a, b, c), b * b + c * c - a * a);
}
inline double cot_from_lengths(double a, double b, double c)
{
  return (b * b + c * c - a * a) / four_area_from_lengths(a, b, c);
}
inline double tan_half_from_lengths(double a, double b, double c)
{
  return four_area_from_lengths(a, b, c) / ((b + c - a) * (b + c + a));
}

// The face (0, 0), (x1, 0), (x2, y2), y2 > 0, of edge lengths l01, l12, l20; false when they
// are no triangle of positive area.
inline bool local_frame_from_lengths(double l01, double l12, double l20, double& x1, double& x2, double& y2)
{
  const double four_area = four_area_from_lengths(l01, l12, l20);
  if(!(l01 > 0) || !(four_area > 0)) return false;
  x1 = l01;
  x2 = (l01 * l01 + l20 * l20 - l12 * l12) / (2 * l01);
  y2 = 0.5 * four_area / l01;
  return std::isfinite(x2) && std::isfinite(y2);
}

inline double distance(const std::array<double, 3>& p, const std::array<double, 3>& q)
{
  return std::sqrt((p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) + (p[2] - q[2]) * (p[2] - q[2]));
}

// local_frame() of the face (p0, p1, p2) with its edge lengths lengthened by `offset`
inline bool local_frame(const std::array<double, 3>& p0, const std::array<double, 3>& p1,
                        const std::array<double, 3>& p2, double offset, double& x1, double& x2, double& y2)
{
  if(offset == 0) return local_frame(p0, p1, p2, x1, x2, y2);
  return local_frame_from_lengths(distance(p0, p1) + offset, distance(p1, p2) + offset, distance(p2, p0) + offset,
                                  x1, x2, y2);
}

// cot_at(), angle_at() and tan_half_angle_at() of one_ring.h (the corner at a of (a, b, c))
// with the edge lengths lengthened by `offset`
inline double cot_at(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c, double offset)
{
  if(offset == 0) return cot_at(a, b, c);
  return cot_from_lengths((b - c).norm() + offset, (a - b).norm() + offset, (a - c).norm() + offset);
}
inline double angle_at(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c, double offset)
{
  if(offset == 0) return angle_at(a, b, c);
  return angle_from_lengths((b - c).norm() + offset, (a - b).norm() + offset, (a - c).norm() + offset);
}
inline double tan_half_angle_at(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                                double offset)
{
  if(offset == 0) return tan_half_angle_at(a, b, c);
  return tan_half_from_lengths((b - c).norm() + offset, (a - b).norm() + offset, (a - c).norm() + offset);
}

// The offset epsilon of the mesh for a factor (delta = factor times the mean length of the
// faces' edges, each interior edge counted from both faces); 0 when factor is 0.
template <typename TM, typename VPM>
double mollification_offset(const TM& tm, const VPM& vpm, double factor)
{
  if(!(factor > 0)) return 0.;
  double sum = 0, worst = -std::numeric_limits<double>::infinity();
  std::size_t count = 0;
  for(auto f : faces(tm)) {
    const auto h = halfedge(f, tm);
    const auto p0 = to_array(get(vpm, source(h, tm))), p1 = to_array(get(vpm, target(h, tm))),
               p2 = to_array(get(vpm, target(next(h, tm), tm)));
    const double a = distance(p1, p2), b = distance(p2, p0), c = distance(p0, p1);
    sum += a + b + c;
    count += 3;
    // the smallest margin of the face's three triangle inequalities
    worst = std::max({worst, a - b - c, b - c - a, c - a - b});
  }
  if(count == 0) return 0.;
  const double delta = factor * sum / double(count);
  return std::max(0., delta + worst);
}

} // namespace internal
} // namespace Mesh_parameterization
} // namespace CGAL

#endif // CGAL_MESH_PARAMETERIZATION_INTERNAL_MOLLIFIED_LENGTHS_H
