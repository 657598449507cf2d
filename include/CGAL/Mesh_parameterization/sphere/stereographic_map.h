// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_SPHERE_STEREOGRAPHIC_MAP_H
#define CGAL_MESH_PARAMETERIZATION_SPHERE_STEREOGRAPHIC_MAP_H

/// \file stereographic_map.h
/// A spherical map of a closed genus-0 mesh by a planar conformal map of the mesh with a pole in
/// one face, the inverse stereographic projection and a Möbius normalization (Haker et al. 2000,
/// course §8.1).

#include <CGAL/Mesh_parameterization/fixed_border/barycentric_map.h>
#include <CGAL/Mesh_parameterization/fixed_border/weights/discrete_harmonic_weights.h>
#include <CGAL/Mesh_parameterization/sphere/internal/indexed_sphere_mesh.h>
#include <CGAL/Mesh_parameterization/sphere/mobius_centering.h>
#include <CGAL/Mesh_parameterization/sphere/spherical_distortion.h>
#include <CGAL/Mesh_parameterization/sphere/spherical_result.h>
#include <CGAL/Mesh_parameterization/validity/check_input_mesh.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <string>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Mesh_parameterization {

namespace internal {

// The face of median 3D area: a face like most others, which puts neither a large hole nor a
// sliver around the pole.
template <typename TM>
std::size_t median_area_face(const Indexed_sphere_mesh<TM>& m)
{
  std::vector<std::size_t> order(m.faces.size());
  std::iota(order.begin(), order.end(), std::size_t(0));
  const auto middle = order.begin() + std::ptrdiff_t(order.size() / 2);
  std::nth_element(order.begin(), middle, order.end(),
                   [&](std::size_t a, std::size_t b) { return m.areas[a] < m.areas[b]; });
  return *middle;
}

// Where the inverse stereographic projection from the south pole puts the point (u, v) of the
// plane: the origin goes to the north pole, infinity to the south pole, and a triangle that turns
// counterclockwise in the plane turns counterclockwise seen from outside the sphere.
inline Eigen::Vector3d inverse_stereographic(double u, double v)
{
  const double r2 = u * u + v * v;
  return Eigen::Vector3d(2 * u, 2 * v, 1 - r2) / (1 + r2);
}

} // namespace internal

/// \ingroup PkgMeshParameterizationSphere
/// Maps the closed genus-0 mesh `tm` onto the unit sphere after Haker et al. (2000, course
/// §8.1): a conformal map \f$z = u + iv\f$ of the mesh into the plane with a simple pole in one
/// face \f$ABC\f$, the solution of \f$\Delta z = (\partial_u - i\,\partial_v)\,\delta_P\f$ for a
/// point \f$P\f$ of the face, is wrapped onto the sphere by the inverse stereographic projection;
/// the face around the pole becomes the region around the point at infinity, and a Möbius
/// normalization (`mobius_centering()`) then balances the area around the centre. In finite
/// elements (Haker et al., §4) the Laplacian is the cotangent one, assembled as the rows of
/// `barycentric_map()` with `Discrete_harmonic_weights`, and the right-hand side is the
/// derivative of the hat functions of \f$A\f$, \f$B\f$ and \f$C\f$ in the face's own frame
/// (\f$u\f$ along \f$AB\f$); one vertex is pinned at the origin, and the two real systems share
/// one factorization. Before the projection the plane is translated and scaled so that the
/// area-weighted centre of the faces is at the origin and half the surface area falls inside the
/// unit circle, which starts the normalization near its end.
///
/// The pole is in the face given by `pole_face`, by default in a face of median 3D area: a face
/// like most others, which puts neither a large hole nor a sliver around the pole. Before the
/// Möbius normalization the pole's face covers the south pole \f$(0, 0, -1)\f$, the image of the
/// point at infinity; so `pole_face` chooses where on the surface the map is least resolved, e.g.
/// under the base of a statue. The map is conformal up to discretization error,
/// but not always bijective: cotangent weights are negative on obtuse meshes and may fold the
/// planar map, and even a planar embedding can flip a spherical triangle (course §8.1). The
/// result then says so (`Status::Invalid_map`, with the counts of the spherical judge); with
/// `weights(Uniform_weights{})` the planar map is a Tutte-like embedding, more often bijective,
/// but not conformal.
///
/// (The variant in which the face is removed and the remaining disk is mapped with the face's
/// triangle as a fixed border is not used: pinning the three corners of the face forces angles
/// of the face at vertices whose remaining angles sum to nearly \f$2\pi\f$, which spreads a
/// conformal distortion over the whole mesh that the pole formulation does not have.)
///
/// \tparam TriangleMesh a model of `Triangle_face_graph`
/// \tparam SpherePointMap a model of `Sphere_point_map`
/// \param tm the input mesh, a closed surface of genus 0; it is not modified
/// \param sphere_points receives the point on the unit sphere of every vertex that has a face
/// \param np optional named parameters among those listed below
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{weights}
///     \cgalParamDescription{a symmetric weight policy, a model of `Weight_policy` whose
///       `is_symmetric` is `true`: the Laplacian of the planar step; only cotangent weights make
///       the map conformal}
///     \cgalParamDefault{`Discrete_harmonic_weights`}
///   \cgalParamNEnd
///   \cgalParamNBegin{solver}
///     \cgalParamDescription{a model of `Sparse_solver_traits`, for the symmetric system of the
///       planar step}
///     \cgalParamDefault{`Default_solver`, its symmetric part}
///   \cgalParamNEnd
///   \cgalParamNBegin{pole_face}
///     \cgalParamDescription{a face descriptor of `tm`: the face of the pole; the null face
///       means the default}
///     \cgalParamDefault{a face of median 3D area}
///   \cgalParamNEnd
///   \cgalParamNBegin{mobius_normalization}
///     \cgalParamDescription{a `bool`: whether to run the Möbius normalization}
///     \cgalParamDefault{`true`}
///   \cgalParamNEnd
///   \cgalParamNBegin{tolerance}
///     \cgalParamDescription{the norm of the area centroid at which the Möbius normalization stops}
///     \cgalParamDefault{1e-9}
///   \cgalParamNEnd
///   \cgalParamNBegin{maximum_iterations}
///     \cgalParamDescription{the largest number of Möbius steps}
///     \cgalParamDefault{100}
///   \cgalParamNEnd
///   \cgalParamNBegin{mollification_factor}
///     \cgalParamDescription{the margin of the mollified edge lengths of the weights, see
///       `check_input_mesh()`}
///     \cgalParamDefault{1e-4}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_point_map} \cgalParamDefault{`get(CGAL::vertex_point, tm)`} \cgalParamNEnd
///   \cgalParamNBegin{geom_traits} \cgalParamDefault{the kernel of the vertex points} \cgalParamNEnd
/// \cgalNamedParamsEnd
/// \return a `Spherical_result`: on failure its status says why (the input checks of
///   `check_input_mesh()` for `Topology_requirement::Closed_genus_0`, among them
///   `Status::Not_a_sphere`; `Status::Degenerate_face` for a face around the pole with no area;
///   `Status::Invalid_option` for a `pole_face` that is not a face of `tm`;
///   `Status::Solver_failure`) and `sphere_points` is not written; `Status::Invalid_map` when
///   the spherical judge found the map not bijective, `Status::Not_converged` when the Möbius
///   normalization stopped above its tolerance on a bijective map, both with `sphere_points`
///   written.
template <Triangle_face_graph TriangleMesh, typename SpherePointMap,
          typename NamedParameters = CGAL::parameters::Default_named_parameters>
  requires Sphere_point_map<SpherePointMap, TriangleMesh>
Spherical_result stereographic_spherical_map(const TriangleMesh& tm, SpherePointMap sphere_points,
                                             const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  using GTr = boost::graph_traits<TriangleMesh>;

  const auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                    get_const_property_map(CGAL::vertex_point, tm));
  using VPM = std::remove_cv_t<decltype(vpm)>;
  const auto weights = choose_parameter(get_parameter(np, internal_np::weights), Discrete_harmonic_weights{});
  using Weights = std::remove_cv_t<decltype(weights)>;
  static_assert(Weight_policy<Weights, TriangleMesh, VPM> && Weights::is_symmetric,
                "the `weights` of stereographic_spherical_map() must be a symmetric Weight_policy");
  auto solver = choose_parameter(get_parameter(np, internal_np::solver), internal::Default_solver_for<true>{});
  using Solver = std::remove_cv_t<decltype(solver)>;
  static_assert(Sparse_solver_traits<Solver>, "the `solver` named parameter must be a model of Sparse_solver_traits");
  if constexpr(requires { solver.set_symmetric(true); }) solver.set_symmetric(true);
  const bool normalize = choose_parameter(get_parameter(np, internal_np::mobius_normalization), true);
  const double tolerance = choose_parameter(get_parameter(np, internal_np::tolerance), 1e-9);
  const std::size_t maximum_iterations =
    choose_parameter(get_parameter(np, internal_np::maximum_iterations), std::size_t(100));

  Spherical_result r;
  r.method = "stereographic, " + std::string(weights.name()) + " weights";
  auto fail = [&r](Status s, std::string message) {
    r.outcome.fail(s, std::move(message));
    return r;
  };
  internal::Phase_timer timer(r.outcome);
  if(Outcome c = check_input_mesh(tm, Topology_requirement::Closed_genus_0, np); !c)
    return fail(c.status(), c.message());
  const internal::Indexed_sphere_mesh<TriangleMesh> m(tm, vpm);
  const std::size_t n = m.vertices.size();
  timer.lap("input checks");

  // The Laplacian of every vertex but the first, pinned at the origin: the rows of a barycentric
  // map whose border is that vertex. The right-hand side of the pole is consistent (each column
  // sums to zero), so the equation of the pinned vertex holds too.
  auto index = internal::vertex_map<int>(tm, 0);
  std::vector<typename GTr::vertex_descriptor> unknowns;
  put(index, m.vertices[0], -1);
  for(std::size_t i = 1; i < n; ++i) {
    put(index, m.vertices[i], int(unknowns.size()));
    unknowns.push_back(m.vertices[i]);
  }
  const std::vector<std::array<double, 2>> pinned{{0., 0.}};
  const double offset = internal::mollification_offset(tm, vpm, internal::mollification_factor(np));
  Sparse_matrix A;
  Dense_matrix B;
  std::size_t negative = 0;
  if(Result a = internal::assemble_barycentric_system(tm, vpm, weights, unknowns, index, pinned, A, B, negative, offset); !a)
    return fail(a.status(), a.message());

  // the pole: in the face's frame, A = (0, 0), B = (l, 0), C = (x, y), the hat functions have
  // the derivatives d/du = (-1/l, 1/l, 0) and d/dv = (-(1 - x/l)/y, -(x/l)/y, 1/y)
  std::size_t pole = internal::median_area_face(m);
  if constexpr(!std::is_same_v<std::remove_cv_t<decltype(get_parameter(np, internal_np::pole_face))>,
                               CGAL::internal_np::Param_not_found>) {
    const typename GTr::face_descriptor given = get_parameter(np, internal_np::pole_face);
    if(given != GTr::null_face()) {
      std::size_t rank = 0;
      for(auto f : faces(tm)) { // the faces of m are in the order of faces(tm)
        if(f == given) break;
        ++rank;
      }
      if(rank == m.faces.size()) return fail(Status::Invalid_option, "the pole_face is not a face of the mesh");
      pole = rank;
    }
  }
  const auto& corner = m.faces[pole];
  const Eigen::Vector3d pa = m.point(tm, vpm, corner[0]), pb = m.point(tm, vpm, corner[1]), pc = m.point(tm, vpm, corner[2]);
  const double l = (pb - pa).norm();
  const double x = l > 0 ? (pb - pa).dot(pc - pa) / l : 0;
  const double y = std::sqrt(std::max(0., (pc - pa).squaredNorm() - x * x));
  if(!(l > 0) || !(y > 0)) return fail(Status::Degenerate_face, "the face chosen for the pole has no area");
  const std::array<double, 3> du{-1 / l, 1 / l, 0.}, dv{-(1 - x / l) / y, -(x / l) / y, 1 / y};
  for(int k = 0; k < 3; ++k) {
    const int i = get(index, m.vertices[std::size_t(corner[std::size_t(k)])]);
    if(i < 0) continue;
    B(i, 0) += du[std::size_t(k)];
    B(i, 1) -= dv[std::size_t(k)];
  }
  timer.lap("assembly");
  const bool factored = solver.factor(A);
  r.solver = std::string(solver.name());
  if(!factored) return fail(Status::Solver_failure, "the factorization failed (" + r.solver + ")");
  timer.lap("factorization");
  Dense_matrix X;
  if(!solver.solve(B, X)) return fail(Status::Solver_failure, "the solve failed or gave non-finite values (" + r.solver + ")");
  timer.lap("solve");

  std::vector<Eigen::Vector2d> z(n, Eigen::Vector2d::Zero());
  for(std::size_t i = 1; i < n; ++i) z[i] = Eigen::Vector2d(X(Eigen::Index(i - 1), 0), X(Eigen::Index(i - 1), 1));
  auto face_centre = [&](std::size_t f) {
    const auto& t = m.faces[f];
    return Eigen::Vector2d((z[std::size_t(t[0])] + z[std::size_t(t[1])] + z[std::size_t(t[2])]) / 3);
  };
  // The faces around the pole keep the mesh's orientation in the plane; should the convention of
  // the derivatives mirror the plane, most faces turn clockwise, and the plane is turned over.
  std::size_t clockwise = 0;
  for(std::size_t f = 0; f < m.faces.size(); ++f) {
    const auto& t = m.faces[f];
    const Eigen::Vector2d e1 = z[std::size_t(t[1])] - z[std::size_t(t[0])], e2 = z[std::size_t(t[2])] - z[std::size_t(t[0])];
    if(f != pole && e1[0] * e2[1] - e1[1] * e2[0] < 0) ++clockwise;
  }
  if(2 * clockwise > m.faces.size())
    for(auto& w : z) w[1] = -w[1];
  // centre and scale: the area-weighted centre of the faces, and the median distance to it of
  // the surface area
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  double weight = 0;
  for(std::size_t f = 0; f < m.faces.size(); ++f)
    if(f != pole) centre += m.areas[f] * face_centre(f), weight += m.areas[f];
  centre /= weight;
  std::vector<std::pair<double, double>> radii; // (distance, area)
  for(std::size_t f = 0; f < m.faces.size(); ++f)
    if(f != pole) radii.emplace_back((face_centre(f) - centre).norm(), m.areas[f]);
  std::sort(radii.begin(), radii.end());
  double below = 0, scale = 1;
  for(const auto& [distance, area] : radii)
    if((below += area) >= weight / 2) {
      scale = distance;
      break;
    }
  if(!(scale > 0)) scale = 1;
  internal::Sphere_points points(n);
  for(std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d w = (z[i] - centre) / scale;
    points[i] = internal::inverse_stereographic(w[0], w[1]);
  }
  timer.lap("stereographic projection");

  if(normalize) {
    internal::normalize_spherical_map(r, m, points, maximum_iterations, tolerance);
    timer.lap("Möbius normalization");
  }
  internal::write_sphere_points(m, points, sphere_points);
  r.negative_weights = negative;
  internal::conclude_spherical_map(r, tm, vpm, m, points);
  timer.lap("validity and distortion");
  return r;
}

} // namespace Mesh_parameterization
} // namespace CGAL

#endif
