// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_SPHERE_GAUSS_SEIDEL_SPHERE_MAP_H
#define CGAL_MESH_PARAMETERIZATION_SPHERE_GAUSS_SEIDEL_SPHERE_MAP_H

/// \file gauss_seidel_sphere_map.h
/// A spherical map of a closed genus-0 mesh by projected Gauss-Seidel relaxation (Alexa 2000;
/// Gu & Yau 2003; Kobbelt et al. 1999; course §8.1), with its known failure, the collapse,
/// detected and reported.

#include <CGAL/Mesh_parameterization/concepts.h>
#include <CGAL/Mesh_parameterization/fixed_border/barycentric_map.h>
#include <CGAL/Mesh_parameterization/fixed_border/weights/uniform_weights.h>
#include <CGAL/Mesh_parameterization/internal/mollified_lengths.h>
#include <CGAL/Mesh_parameterization/sphere/internal/indexed_sphere_mesh.h>
#include <CGAL/Mesh_parameterization/sphere/spherical_distortion.h>
#include <CGAL/Mesh_parameterization/sphere/spherical_result.h>
#include <CGAL/Mesh_parameterization/validity/check_input_mesh.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/boost/graph/iterator.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Mesh_parameterization {

/// \ingroup PkgMeshParameterizationSphere
/// Maps the closed genus-0 mesh `tm` onto the unit sphere by projected Gauss-Seidel relaxation
/// (Alexa 2000; Gu & Yau 2003; Kobbelt et al. 1999; course §8.1): from the mesh's vertices,
/// centred at its area centroid, projected on the sphere, every sweep moves each vertex in turn
/// to the normalized weighted mean of its neighbours, \f$x_i \leftarrow \sum_j w_{ij} x_j /
/// \|\sum_j w_{ij} x_j\|\f$, the spherical counterpart of a barycentric map, then translates all
/// points by the area-weighted centroid of the faces and projects them back, since the
/// relaxation alone draws every point towards one (the collapse). The weights are computed once
/// on the 3D mesh. The run stops when no vertex moved more than `tolerance` in a sweep and the
/// spherical judge (`check_spherical_validity()`) finds the map bijective, or at
/// `maximum_iterations` sweeps.
///
/// The relaxation may still collapse: the recentring keeps the centroid at the centre, but the
/// points may gather around a few spots, folding the faces between them. Every tenth sweep the
/// run checks that the points are not all in a small cap (their mean is at least 0.99 from the
/// centre) and that the spherical area of the flipped faces has not grown over 20 checks in a
/// row; a collapse stops the run with `Spherical_result::collapsed` and `Status::Invalid_map`,
/// the points of the last sweep written.
///
/// \tparam TriangleMesh a model of `Triangle_face_graph`
/// \tparam SpherePointMap a model of `Sphere_point_map`
/// \param tm the input mesh, a closed surface of genus 0; it is not modified
/// \param sphere_points receives the point on the unit sphere of every vertex that has a face
/// \param np optional named parameters among those listed below
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{weights}
///     \cgalParamDescription{the weight policy, a model of `Weight_policy`, computed on the 3D
///       mesh: `Uniform_weights` (Tutte's, positive: Alexa 2000), `Discrete_harmonic_weights`
///       (cotangent, which may be negative: Gu & Yau 2003), `Mean_value_weights`...}
///     \cgalParamDefault{`Uniform_weights`}
///   \cgalParamNEnd
///   \cgalParamNBegin{maximum_iterations}
///     \cgalParamDescription{the largest number of sweeps}
///     \cgalParamDefault{20000}
///   \cgalParamNEnd
///   \cgalParamNBegin{tolerance}
///     \cgalParamDescription{the largest move of a vertex in a sweep at which the relaxation stops}
///     \cgalParamDefault{1e-5}
///   \cgalParamNEnd
///   \cgalParamNBegin{mollification_factor}
///     \cgalParamDescription{the margin of the mollified edge lengths of the weights, see
///       `check_input_mesh()`}
///     \cgalParamDefault{1e-4}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_point_map} \cgalParamDefault{`get(CGAL::vertex_point, tm)`} \cgalParamNEnd
///   \cgalParamNBegin{geom_traits} \cgalParamDefault{the kernel of the vertex points} \cgalParamNEnd
/// \cgalNamedParamsEnd
/// \return a `Spherical_result` with the number of sweeps: on failure its status says why (the
///   input checks of `check_input_mesh()` for `Topology_requirement::Closed_genus_0`, among them
///   `Status::Not_a_sphere`; `Status::Vanishing_weight_sum`) and `sphere_points` is not written;
///   `Status::Invalid_map` when the map is not bijective (a collapse, or a relaxation that
///   stopped on a folded map), `Status::Not_converged` when it is bijective but a vertex still
///   moved more than `tolerance` in the last sweep, both with `sphere_points` written.
template <Triangle_face_graph TriangleMesh, typename SpherePointMap,
          typename NamedParameters = CGAL::parameters::Default_named_parameters>
  requires Sphere_point_map<SpherePointMap, TriangleMesh>
Spherical_result gauss_seidel_spherical_map(const TriangleMesh& tm, SpherePointMap sphere_points,
                                            const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  using Point = CGAL::Exact_predicates_inexact_constructions_kernel::Point_3;
  const auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                    get_const_property_map(CGAL::vertex_point, tm));
  using VPM = std::remove_cv_t<decltype(vpm)>;
  const auto weights = choose_parameter(get_parameter(np, internal_np::weights), Uniform_weights{});
  using Weights = std::remove_cv_t<decltype(weights)>;
  static_assert(Weight_policy<Weights, TriangleMesh, VPM>,
                "the `weights` named parameter must be a model of Weight_policy");
  const std::size_t maximum_iterations =
    choose_parameter(get_parameter(np, internal_np::maximum_iterations), std::size_t(20000));
  const double tolerance = choose_parameter(get_parameter(np, internal_np::tolerance), 1e-5);

  Spherical_result r;
  r.method = "Gauss-Seidel, " + std::string(weights.name()) + " weights";
  internal::Phase_timer timer(r.outcome);
  if(Outcome c = check_input_mesh(tm, Topology_requirement::Closed_genus_0, np); !c) {
    r.outcome.fail(c.status(), c.message());
    return r;
  }
  const internal::Indexed_sphere_mesh<TriangleMesh> m(tm, vpm);
  const std::size_t n = m.vertices.size();
  timer.lap("input checks");

  // the weights of each vertex's neighbours, normalized to sum to one
  constexpr bool mollifies = internal::takes_length_offset<Weights, TriangleMesh, VPM>();
  const double offset = mollifies ? internal::mollification_offset(tm, vpm, internal::mollification_factor(np)) : 0.;
  std::vector<std::size_t> first(n + 1, 0);
  std::vector<std::pair<int, double>> ring;
  std::vector<double> w;
  for(std::size_t i = 0; i < n; ++i) {
    const auto v = m.vertices[i];
    if constexpr(mollifies) weights.one_ring_weights(v, tm, vpm, w, offset);
    else weights.one_ring_weights(v, tm, vpm, w);
    double sum = 0, sum_abs = 0;
    std::size_t k = 0;
    for(auto h : CGAL::halfedges_around_target(halfedge(v, tm), tm)) {
      if(k >= w.size()) break;
      ring.emplace_back(get(m.index, source(h, tm)), w[k]);
      sum += w[k];
      sum_abs += std::abs(w[k]);
      if(w[k] < 0) ++r.negative_weights;
      ++k;
    }
    if(!(std::abs(sum) > 1e-12 * sum_abs)) {
      r.outcome.fail(Status::Vanishing_weight_sum,
                     "the weights of a vertex sum to zero: its mean is undefined; use uniform or mean value weights");
      return r;
    }
    for(std::size_t j = first[i]; j < ring.size(); ++j) ring[j].second /= sum;
    first[i + 1] = ring.size();
  }
  timer.lap("weights");

  // the start: the vertices seen from the area centroid of the surface
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for(std::size_t f = 0; f < m.faces.size(); ++f) {
    const auto& t = m.faces[f];
    centre += m.areas[f] / 3 * (m.point(tm, vpm, t[0]) + m.point(tm, vpm, t[1]) + m.point(tm, vpm, t[2]));
  }
  centre /= m.total_area;
  internal::Sphere_points x(n);
  for(std::size_t i = 0; i < n; ++i) {
    x[i] = m.point(tm, vpm, int(i)) - centre;
    x[i] = x[i].norm() > 0 ? x[i].normalized() : Eigen::Vector3d(1, 0, 0);
  }

  auto points = internal::vertex_map<Point>(tm, Point(0, 0, 0));
  auto judge = [&] {
    for(std::size_t i = 0; i < n; ++i) put(points, m.vertices[i], Point(x[i][0], x[i][1], x[i][2]));
    return check_spherical_validity(tm, points);
  };
  double largest_move = 0;
  double last_flipped_area = -1;
  std::size_t growing = 0;
  bool converged = false;
  while(r.iterations < maximum_iterations) {
    largest_move = 0;
    for(std::size_t i = 0; i < n; ++i) {
      Eigen::Vector3d s = Eigen::Vector3d::Zero();
      for(std::size_t j = first[i]; j < first[i + 1]; ++j) s += ring[j].second * x[std::size_t(ring[j].first)];
      const double norm = s.norm();
      if(!(norm > 0)) continue; // the neighbours balance around the centre: no direction to take
      s /= norm;
      largest_move = std::max(largest_move, (s - x[i]).norm());
      x[i] = s;
    }
    const Eigen::Vector3d mu = internal::area_centroid(m, x);
    for(auto& p : x) {
      const Eigen::Vector3d q = p - mu;
      if(q.norm() > 0) p = q.normalized();
    }
    ++r.iterations;
    const bool small_move = largest_move <= tolerance;
    if(!small_move && r.iterations % 10 != 0) continue;
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    for(const auto& p : x) mean += p;
    if(mean.norm() >= 0.99 * double(n)) {
      r.collapsed = true;
      break;
    }
    const auto verdict = judge();
    if(verdict.flipped_area > 0 && verdict.flipped_area > last_flipped_area && last_flipped_area >= 0) {
      if(++growing >= 20) {
        r.collapsed = true;
        break;
      }
    } else {
      growing = 0;
    }
    last_flipped_area = verdict.flipped_area;
    if(small_move) {
      converged = true;
      break;
    }
  }
  timer.lap("relaxation");
  if(!converged && !r.collapsed)
    r.outcome.fail(Status::Not_converged, "the relaxation stopped at " + std::to_string(r.iterations) +
                                            " sweeps with a vertex still moving by " + std::to_string(largest_move));
  internal::write_sphere_points(m, x, sphere_points);
  internal::conclude_spherical_map(r, tm, vpm, m, x);
  timer.lap("validity and distortion");
  return r;
}

} // namespace Mesh_parameterization
} // namespace CGAL

#endif
