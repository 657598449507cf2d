// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_SPHERE_TWO_HEMISPHERES_MAP_H
#define CGAL_MESH_PARAMETERIZATION_SPHERE_TWO_HEMISPHERES_MAP_H

/// \file two_hemispheres_map.h
/// A spherical map of a closed genus-0 mesh cut into two disks, each mapped by a fixed-border
/// barycentric map onto the unit disk with the same border, and lifted to its hemisphere
/// (Isenburg, Gumhold & Gotsman 2001; course §8.1).

#include <CGAL/Mesh_parameterization/fixed_border/barycentric_map.h>
#include <CGAL/Mesh_parameterization/fixed_border/weights/mean_value_weights.h>
#include <CGAL/Mesh_parameterization/sphere/internal/indexed_sphere_mesh.h>
#include <CGAL/Mesh_parameterization/sphere/mobius_centering.h>
#include <CGAL/Mesh_parameterization/sphere/spherical_distortion.h>
#include <CGAL/Mesh_parameterization/sphere/spherical_result.h>
#include <CGAL/Mesh_parameterization/sphere/stereographic_map.h>
#include <CGAL/Mesh_parameterization/validity/check_input_mesh.h>

#include <CGAL/boost/graph/iterator.h>

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <queue>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Mesh_parameterization {

namespace internal {

// The mesh cut into two disks along a loop of edges: the side of each face, and the loop's
// vertices in the order of the upper disk's border (counterclockwise around it).
struct Hemisphere_cut
{
  std::vector<char> upper;  // per face (rank in faces(tm)): 1 in the upper disk, 0 in the lower
  std::vector<int> loop;    // vertex ranks along the loop
  std::vector<int> upper_count; // per vertex: its faces in the upper disk
  std::vector<int> degree;      // per vertex: its faces
  std::size_t moved_faces = 0;  // faces moved across the loop so that no face has its three corners on it
};

// The faces across the edges of each face: across[f][k] is the face on the other side of the
// edge that ends at corner k (from corner k - 1), as Indexed_sphere_mesh numbers the corners.
template <typename TM>
std::vector<std::array<int, 3>> faces_across(const TM& tm, const Indexed_sphere_mesh<TM>& m)
{
  auto rank = face_map<int>(tm, -1);
  int i = 0;
  for(auto f : faces(tm)) put(rank, f, i++);
  std::vector<std::array<int, 3>> across(m.faces.size());
  i = 0;
  for(auto f : faces(tm)) {
    int k = 0;
    for(auto h : CGAL::halfedges_around_face(halfedge(f, tm), tm))
      if(k < 3) across[std::size_t(i)][std::size_t(k++)] = get(rank, face(opposite(h, tm), tm));
    ++i;
  }
  return across;
}

// Grows the upper disk from the lowest face along the longest axis of the surface, a face at a
// time in the order of height, until it has half the area; a face joins only when the disk
// stays a disk bounded by a simple loop: it shares two edges with the disk, or one edge and a
// third corner not yet on the disk. The level set of the height is then approximated by a loop
// that never touches itself.
template <typename TM, typename VPM>
void grow_upper_disk(const TM& tm, const VPM& vpm, const Indexed_sphere_mesh<TM>& m,
                     const std::vector<std::array<int, 3>>& across, Hemisphere_cut& cut)
{
  const std::size_t nf = m.faces.size();
  std::vector<Eigen::Vector3d> centre(nf);
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for(std::size_t f = 0; f < nf; ++f) {
    const auto& t = m.faces[f];
    centre[f] = (m.point(tm, vpm, t[0]) + m.point(tm, vpm, t[1]) + m.point(tm, vpm, t[2])) / 3;
    mean += m.areas[f] * centre[f];
  }
  mean /= m.total_area;
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for(std::size_t f = 0; f < nf; ++f) covariance += m.areas[f] * (centre[f] - mean) * (centre[f] - mean).transpose();
  const Eigen::Vector3d axis = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(covariance).eigenvectors().col(2);
  std::vector<double> height(nf);
  for(std::size_t f = 0; f < nf; ++f) height[f] = axis.dot(centre[f] - mean);

  cut.upper.assign(nf, 0);
  cut.upper_count.assign(m.vertices.size(), 0);
  auto joins = [&](std::size_t f) {
    int shared = 0, edge = -1;
    for(int k = 0; k < 3; ++k)
      if(cut.upper[std::size_t(across[f][std::size_t(k)])]) ++shared, edge = k;
    if(shared == 2) return true;
    // the corner opposite the shared edge (from corner edge - 1 to corner edge) is corner edge + 1
    return shared == 1 && cut.upper_count[std::size_t(m.faces[f][std::size_t((edge + 1) % 3)])] == 0;
  };
  using Entry = std::pair<double, std::size_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> next;
  const std::size_t lowest = std::size_t(std::min_element(height.begin(), height.end()) - height.begin());
  double area = 0;
  for(std::size_t f = lowest;;) {
    cut.upper[f] = 1;
    area += m.areas[f];
    for(int c : m.faces[f]) ++cut.upper_count[std::size_t(c)];
    for(int g : across[f])
      if(!cut.upper[std::size_t(g)]) next.emplace(height[std::size_t(g)], std::size_t(g));
    if(2 * area >= m.total_area) break;
    f = nf;
    while(!next.empty() && f == nf) {
      const std::size_t g = next.top().second;
      next.pop();
      if(!cut.upper[g] && joins(g)) f = g;
    }
    if(f == nf) break; // no face can join: the disk is as large as it gets
  }
}

// Moves faces across the loop until no face has its three corners on it (such a face would be
// flat in the plane of the equator, through the centre): the face goes to the other side, and if
// that leaves its side in several pieces, all but the largest go with it. Each move shortens the
// loop, so the moves end. A move that would empty a side is not made. An ear (a face with two
// edges on the loop) cannot cut its side, and is moved without looking for pieces.
template <typename TM>
void clear_faces_on_the_loop(const Indexed_sphere_mesh<TM>& m, const std::vector<std::array<int, 3>>& across,
                             Hemisphere_cut& cut)
{
  const std::size_t nf = m.faces.size(), nv = m.vertices.size();
  cut.degree.assign(nv, 0);
  for(const auto& t : m.faces)
    for(int c : t) ++cut.degree[std::size_t(c)];
  // the faces of each vertex
  std::vector<std::size_t> first(nv + 1, 0);
  for(std::size_t v = 0; v < nv; ++v) first[v + 1] = first[v] + std::size_t(cut.degree[v]);
  std::vector<std::size_t> incident(first[nv]), filled(first.begin(), first.end() - 1);
  for(std::size_t f = 0; f < nf; ++f)
    for(int c : m.faces[f]) incident[filled[std::size_t(c)]++] = f;

  auto on_loop = [&](int v) {
    const int u = cut.upper_count[std::size_t(v)];
    return u > 0 && u < cut.degree[std::size_t(v)];
  };
  auto flat = [&](std::size_t f) {
    const auto& t = m.faces[f];
    return on_loop(t[0]) && on_loop(t[1]) && on_loop(t[2]);
  };
  auto move = [&](std::size_t f) {
    cut.upper[f] = char(1 - cut.upper[f]);
    for(int c : m.faces[f]) cut.upper_count[std::size_t(c)] += cut.upper[f] ? 1 : -1;
    ++cut.moved_faces;
  };
  std::vector<std::size_t> pending;
  auto collect = [&] {
    pending.clear();
    for(std::size_t f = 0; f < nf; ++f)
      if(flat(f)) pending.push_back(f);
  };
  std::vector<int> piece(nf);
  collect();
  while(!pending.empty()) {
    const std::size_t f = pending.back();
    pending.pop_back();
    if(!flat(f)) continue;
    const char side = cut.upper[f];
    int loop_edges = 0;
    for(int g : across[f]) loop_edges += cut.upper[std::size_t(g)] != side;
    if(loop_edges == 3) continue; // the side is this face alone
    if(loop_edges == 2) { // an ear: its side stays one disk
      move(f);
      for(int c : m.faces[f])
        for(std::size_t i = first[std::size_t(c)]; i < first[std::size_t(c) + 1]; ++i) pending.push_back(incident[i]);
      continue;
    }
    // the pieces of the side without f, by edges; the one of largest area stays
    cut.upper[f] = char(1 - side);
    std::fill(piece.begin(), piece.end(), -1);
    std::vector<double> piece_area;
    for(std::size_t s = 0; s < nf; ++s) {
      if(cut.upper[s] != side || piece[s] >= 0) continue;
      const int id = int(piece_area.size());
      piece_area.push_back(0);
      std::vector<std::size_t> stack{s};
      piece[s] = id;
      while(!stack.empty()) {
        const std::size_t g = stack.back();
        stack.pop_back();
        piece_area.back() += m.areas[g];
        for(int h : across[g])
          if(cut.upper[std::size_t(h)] == side && piece[std::size_t(h)] < 0) {
            piece[std::size_t(h)] = id;
            stack.push_back(std::size_t(h));
          }
      }
    }
    cut.upper[f] = side;
    if(piece_area.empty()) continue; // the side would be empty
    const int kept = int(std::max_element(piece_area.begin(), piece_area.end()) - piece_area.begin());
    move(f);
    for(std::size_t s = 0; s < nf; ++s)
      if(cut.upper[s] == side && piece[s] != kept) move(s);
    collect();
  }
}

// The loop's vertices in the order of the upper disk's border: an upper face's edge whose other
// face is lower goes, in the face's orientation, from one loop vertex to the next.
template <typename TM>
bool order_loop(const Indexed_sphere_mesh<TM>& m, const std::vector<std::array<int, 3>>& across, Hemisphere_cut& cut)
{
  std::vector<int> successor(m.vertices.size(), -1);
  std::size_t edges = 0;
  for(std::size_t f = 0; f < m.faces.size(); ++f) {
    if(!cut.upper[f]) continue;
    for(std::size_t k = 0; k < 3; ++k) {
      if(cut.upper[std::size_t(across[f][k])]) continue;
      const int from = m.faces[f][(k + 2) % 3], to = m.faces[f][k];
      if(successor[std::size_t(from)] >= 0) return false; // the loop touches itself at `from`
      successor[std::size_t(from)] = to;
      ++edges;
    }
  }
  cut.loop.clear();
  if(edges < 3) return false;
  int start = -1;
  for(std::size_t v = 0; v < successor.size() && start < 0; ++v)
    if(successor[v] >= 0) start = int(v);
  for(int v = start; cut.loop.size() <= edges;) {
    cut.loop.push_back(v);
    v = successor[std::size_t(v)];
    if(v < 0) return false;
    if(v == start) break;
  }
  return cut.loop.size() == edges; // one loop, through every border edge of the upper disk
}

} // namespace internal

/// \ingroup PkgMeshParameterizationSphere
/// Maps the closed genus-0 mesh `tm` onto the unit sphere after Isenburg, Gumhold and Gotsman
/// (2001, course §8.1): the mesh is cut along a loop of edges into two disks of about equal area,
/// each disk is mapped by a fixed-border barycentric map (the system of `barycentric_map()`, with
/// its weights) onto the unit disk, both with the same border, the loop's vertices at the angles
/// of its arc length, and each disk is lifted to its hemisphere by the inverse stereographic
/// projection, the lower one mirrored through the plane of the equator, so that the two
/// hemispheres meet along the loop on the equator.
///
/// The loop is grown as the border of a disk from the lowest face along the longest axis of the
/// surface (the principal axis of the face centroids), a face at a time by height, each joining
/// only when the disk stays a disk bounded by a simple loop, until the disk has half the area;
/// then no face may have its three corners on the loop, whose image on the equator would be
/// flat through the centre: such faces are moved to the other side (with the pieces of their side
/// they would cut off). With positive weights (the default, mean value) each disk's map is an
/// embedding (Floater 2003), and the lifts are homeomorphisms of the disk onto the hemispheres;
/// the faces are then judged by `check_spherical_validity()` as they are, flat between their
/// corners, which long faces near the equator may still fail (the result says so).
///
/// \tparam TriangleMesh a model of `Triangle_face_graph`
/// \tparam SpherePointMap a model of `Sphere_point_map`
/// \param tm the input mesh, a closed surface of genus 0; it is not modified
/// \param sphere_points receives the point on the unit sphere of every vertex that has a face
/// \param np optional named parameters among those listed below
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{weights}
///     \cgalParamDescription{the weight policy of both disks' maps, a model of `Weight_policy`;
///       only positive weights make each map an embedding}
///     \cgalParamDefault{`Mean_value_weights`}
///   \cgalParamNEnd
///   \cgalParamNBegin{solver}
///     \cgalParamDescription{a model of `Sparse_solver_traits`, for both systems}
///     \cgalParamDefault{`Default_solver`, its part for the symmetry of the weights}
///   \cgalParamNEnd
///   \cgalParamNBegin{mobius_normalization}
///     \cgalParamDescription{a `bool`: whether the map is then Möbius-normalized (`mobius_centering()`),
///       which balances the area around the centre}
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
///     \cgalParamDescription{the margin of the mollified edge lengths of the weights and of the
///       loop's arc length, see `check_input_mesh()`}
///     \cgalParamDefault{1e-4}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_point_map} \cgalParamDefault{`get(CGAL::vertex_point, tm)`} \cgalParamNEnd
///   \cgalParamNBegin{geom_traits} \cgalParamDefault{the kernel of the vertex points} \cgalParamNEnd
/// \cgalNamedParamsEnd
/// \return a `Spherical_result`: on failure its status says why (the input checks of
///   `check_input_mesh()` for `Topology_requirement::Closed_genus_0`, among them
///   `Status::Not_a_sphere`; `Status::Vanishing_weight_sum`, `Status::Degenerate_face` and
///   `Status::Solver_failure` of the disks' systems) and `sphere_points` is not written;
///   `Status::Invalid_map` when the spherical judge found the map not bijective,
///   `Status::Not_converged` when the Möbius normalization stopped above its tolerance on a
///   bijective map, both with `sphere_points` written.
template <Triangle_face_graph TriangleMesh, typename SpherePointMap,
          typename NamedParameters = CGAL::parameters::Default_named_parameters>
  requires Sphere_point_map<SpherePointMap, TriangleMesh>
Spherical_result two_hemispheres_spherical_map(const TriangleMesh& tm, SpherePointMap sphere_points,
                                               const NamedParameters& np = CGAL::parameters::default_values())
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  using GTr = boost::graph_traits<TriangleMesh>;

  const auto vpm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                                    get_const_property_map(CGAL::vertex_point, tm));
  using VPM = std::remove_cv_t<decltype(vpm)>;
  const auto weights = choose_parameter(get_parameter(np, internal_np::weights), Mean_value_weights{});
  using Weights = std::remove_cv_t<decltype(weights)>;
  static_assert(Weight_policy<Weights, TriangleMesh, VPM>,
                "the `weights` named parameter must be a model of Weight_policy");
  auto solver =
    choose_parameter(get_parameter(np, internal_np::solver), internal::Default_solver_for<Weights::is_symmetric>{});
  using Solver = std::remove_cv_t<decltype(solver)>;
  static_assert(Sparse_solver_traits<Solver>, "the `solver` named parameter must be a model of Sparse_solver_traits");
  if constexpr(requires { solver.set_symmetric(true); }) solver.set_symmetric(Weights::is_symmetric);
  const bool normalize = choose_parameter(get_parameter(np, internal_np::mobius_normalization), true);
  const double tolerance = choose_parameter(get_parameter(np, internal_np::tolerance), 1e-9);
  const std::size_t maximum_iterations =
    choose_parameter(get_parameter(np, internal_np::maximum_iterations), std::size_t(100));

  Spherical_result r;
  r.method = "two hemispheres, " + std::string(weights.name()) + " weights";
  auto fail = [&r](Status s, std::string message) {
    r.outcome.fail(s, std::move(message));
    return r;
  };
  internal::Phase_timer timer(r.outcome);
  if constexpr(Solver::requires_symmetric && !Weights::is_symmetric)
    return fail(Status::Solver_not_applicable, std::string(solver.name()) + " needs a symmetric matrix, but " +
                                                 std::string(weights.name()) + " weights are not symmetric");
  if(Outcome c = check_input_mesh(tm, Topology_requirement::Closed_genus_0, np); !c)
    return fail(c.status(), c.message());
  const internal::Indexed_sphere_mesh<TriangleMesh> m(tm, vpm);
  const std::size_t n = m.vertices.size();
  timer.lap("input checks");

  const auto across = internal::faces_across(tm, m);
  internal::Hemisphere_cut cut;
  internal::grow_upper_disk(tm, vpm, m, across, cut);
  internal::clear_faces_on_the_loop(m, across, cut);
  if(!internal::order_loop(m, across, cut))
    return fail(Status::Degenerate_face, "the mesh could not be cut into two disks along a simple loop (too few faces?)");
  timer.lap("cut");

  // the loop on the unit circle at the angles of its arc length, for both disks
  constexpr bool mollifies = internal::takes_length_offset<Weights, TriangleMesh, VPM>();
  const double offset = internal::mollification_offset(tm, vpm, internal::mollification_factor(np));
  std::vector<double> arc(cut.loop.size() + 1, 0.);
  for(std::size_t k = 0; k < cut.loop.size(); ++k) {
    const Eigen::Vector3d a = m.point(tm, vpm, cut.loop[k]), b = m.point(tm, vpm, cut.loop[(k + 1) % cut.loop.size()]);
    arc[k + 1] = arc[k] + (b - a).norm() + offset;
  }
  if(!(arc.back() > 0)) return fail(Status::Degenerate_face, "the loop of the cut has zero length");
  std::vector<std::array<double, 2>> circle(cut.loop.size());
  for(std::size_t k = 0; k < cut.loop.size(); ++k) {
    const double angle = 2 * CGAL_PI * arc[k] / arc.back();
    circle[k] = {std::cos(angle), std::sin(angle)};
  }

  // each disk: its interior vertices unknowns, the loop pinned on the circle; the lower disk's
  // border runs the other way in its own orientation, so its map comes out mirrored
  std::vector<Eigen::Vector2d> disk(n, Eigen::Vector2d::Zero());
  for(std::size_t k = 0; k < cut.loop.size(); ++k) disk[std::size_t(cut.loop[k])] = {circle[k][0], circle[k][1]};
  for(const char side : {char(1), char(0)}) {
    auto index = internal::vertex_map<int>(tm, 0);
    for(std::size_t k = 0; k < cut.loop.size(); ++k) put(index, m.vertices[std::size_t(cut.loop[k])], -1 - int(k));
    std::vector<typename GTr::vertex_descriptor> interior;
    std::vector<int> rank;
    for(std::size_t v = 0; v < n; ++v) {
      const bool inside = side ? cut.upper_count[v] == cut.degree[v] : cut.upper_count[v] == 0;
      if(!inside) continue;
      put(index, m.vertices[v], int(interior.size()));
      interior.push_back(m.vertices[v]);
      rank.push_back(int(v));
    }
    if(interior.empty()) continue;
    Sparse_matrix A;
    Dense_matrix B;
    std::size_t negative = 0;
    if(Result a = internal::assemble_barycentric_system(tm, vpm, weights, interior, index, circle, A, B, negative,
                                                        mollifies ? offset : 0.);
       !a)
      return fail(a.status(), a.message());
    r.negative_weights += negative;
    const bool factored = solver.factor(A);
    r.solver = std::string(solver.name());
    if(!factored) return fail(Status::Solver_failure, "the factorization failed (" + r.solver + ")");
    Dense_matrix X;
    if(!solver.solve(B, X)) return fail(Status::Solver_failure, "the solve failed or gave non-finite values (" + r.solver + ")");
    for(std::size_t i = 0; i < rank.size(); ++i)
      disk[std::size_t(rank[i])] = Eigen::Vector2d(X(Eigen::Index(i), 0), X(Eigen::Index(i), 1));
  }
  timer.lap("disk maps");

  // the lift: the upper disk to the upper hemisphere, the lower disk mirrored to the lower one
  internal::Sphere_points points(n);
  for(std::size_t v = 0; v < n; ++v) {
    points[v] = internal::inverse_stereographic(disk[v][0], disk[v][1]);
    if(cut.upper_count[v] == 0) points[v][2] = -points[v][2];
  }
  for(const int v : cut.loop) points[std::size_t(v)][2] = 0; // on the equator for both disks
  timer.lap("lift");

  if(normalize) {
    internal::normalize_spherical_map(r, m, points, maximum_iterations, tolerance);
    timer.lap("Möbius normalization");
  }
  internal::write_sphere_points(m, points, sphere_points);
  internal::conclude_spherical_map(r, tm, vpm, m, points);
  timer.lap("validity and distortion");
  return r;
}

} // namespace Mesh_parameterization
} // namespace CGAL

#endif
