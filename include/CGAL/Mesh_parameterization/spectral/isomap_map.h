// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_SPECTRAL_ISOMAP_MAP_H
#define CGAL_MESH_PARAMETERIZATION_SPECTRAL_ISOMAP_MAP_H

/// \file isomap_map.h
/// The ISOMAP parameterization of a disk (Zigelman, Kimmel & Kiryati 2002): multidimensional
/// scaling of its geodesic distances to the plane (course §8.3).

#include <CGAL/Mesh_parameterization/concepts.h>
#include <CGAL/Mesh_parameterization/cutting/internal/shortest_paths.h>
#include <CGAL/Mesh_parameterization/internal/named_parameters_helpers.h>
#include <CGAL/Mesh_parameterization/metrics/quality_verdict.h>
#include <CGAL/Mesh_parameterization/parameters.h>
#include <CGAL/Mesh_parameterization/result.h>
#include <CGAL/Mesh_parameterization/solvers/eigen_solvers.h>
#include <CGAL/Mesh_parameterization/validity/check_input_mesh.h>
#include <CGAL/Mesh_parameterization/validity/uv_validity.h>

#include <CGAL/boost/graph/iterator.h>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>
#include <vector>

namespace CGAL {
namespace Mesh_parameterization {

/// \ingroup PkgMeshParameterizationSpectral
/// The number of landmarks of `isomap_map()`, or all the vertices when the mesh has fewer.
constexpr std::size_t isomap_landmarks = 64;

/// \ingroup PkgMeshParameterizationSpectral
/// Computes the ISOMAP parameterization of the disk `tm` (Zigelman, Kimmel & Kiryati 2002): the
/// uv whose Euclidean distances best match the geodesic distances of the surface, by classical
/// multidimensional scaling to two dimensions, in its landmark form (de Silva & Tenenbaum 2004)
/// so that the cost stays linear in the size of the mesh:
/// 1. `isomap_landmarks` landmark vertices (all of them on a smaller mesh), by farthest-point
///    sampling: each the vertex farthest from the landmarks before it, the first the vertex
///    farthest from the first vertex;
/// 2. the distances from each landmark to every vertex: shortest paths along the edges
///    (Dijkstra), which are longer than the geodesics of the surface by up to a few percent,
///    depending on the directions of the edges;
/// 3. classical MDS of the landmarks: the two largest eigenpairs \f$(\mu_i, e_i)\f$ of
///    \f$-\frac12 J D^2 J\f$, \f$D^2\f$ their squared distances, \f$J\f$ the centring matrix;
/// 4. each vertex x placed by its squared distances \f$\delta_x\f$ to the landmarks,
///    \f$u_i(x) = -\frac12 e_i^T(\delta_x - \bar\delta)/\sqrt{\mu_i}\f$, \f$\bar\delta\f$ the
///    mean of the columns of \f$D^2\f$; mirrored if need be so that the faces are oriented
///    counterclockwise.
///
/// The uv are at the scale of the surface (not normalized). On a planar convex disk the edge
/// distances are nearly Euclidean and the map is nearly the identity up to a rigid motion; on a
/// curved disk it is not isometric (no map is) and may fold where the surface is far from
/// developable: the validity check of the result says so (`Status::Invalid_map`).
///
/// \param tm a topological disk (connected, one border loop, genus 0); it is not modified
/// \param uv receives the uv of every vertex that has a face
/// \param np optional named parameters among those listed below
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{check_validity} \cgalParamDefault{`Validity_check::full`} \cgalParamNEnd
///   \cgalParamNBegin{stretch_bound} \cgalParamDefault{100 (`Result::quality`)} \cgalParamNEnd
///   \cgalParamNBegin{vertex_point_map} \cgalParamDefault{`get(CGAL::vertex_point, tm)`} \cgalParamNEnd
///   \cgalParamNBegin{geom_traits} \cgalParamDefault{the kernel of the vertex points} \cgalParamNEnd
/// \cgalNamedParamsEnd
/// \return a `Result` (`unknowns`: the number of landmarks); the statuses of `check_input_mesh()`
///   with `Topology_requirement::Disk`, `Status::Solver_failure` when the distances have no
///   two-dimensional part (fewer than two positive eigenvalues), `Status::Invalid_map` when the
///   map is not valid.
template <Triangle_face_graph TriangleMesh, typename UvMap,
          typename NamedParameters = CGAL::parameters::Default_named_parameters>
  requires Uv_map<UvMap, TriangleMesh>
Result isomap_map(const TriangleMesh& tm, UvMap uv, const NamedParameters& np = CGAL::parameters::default_values())
{
  using GTr = boost::graph_traits<TriangleMesh>;
  using vertex_descriptor = typename GTr::vertex_descriptor;
  using Uv_point = typename boost::property_traits<UvMap>::value_type;
  const auto vpm = CGAL::parameters::choose_parameter(CGAL::parameters::get_parameter(np, CGAL::internal_np::vertex_point),
                                                      get_const_property_map(CGAL::vertex_point, tm));
  Result r;
  r.method = "ISOMAP (landmark MDS of edge distances)";
  if(std::string m; internal::refuses_constraints<NamedParameters>(r.method, m)) return r.fail(Status::Invalid_option, m);
  internal::Phase_timer timer(r.outcome);
  if(Outcome c = check_input_mesh(tm, Topology_requirement::Disk, np); !c) return r.fail(c.status(), c.message());
  auto index = internal::vertex_map<int>(tm, -1);
  std::vector<vertex_descriptor> numbered;
  for(auto v : vertices(tm))
    if(halfedge(v, tm) != GTr::null_halfedge()) put(index, v, int(numbered.size())), numbered.push_back(v);
  const std::size_t n = numbered.size();
  timer.lap("input checks");

  // 1-2. the landmarks and their distances to every vertex (row l: landmark l)
  const std::size_t count = std::min(isomap_landmarks, n);
  Dense_matrix landmark_distance = Dense_matrix::Zero(Eigen::Index(count), Eigen::Index(n));
  std::vector<std::size_t> landmarks;
  auto predecessor = internal::vertex_map<vertex_descriptor>(tm, GTr::null_vertex());
  auto from_source = internal::vertex_map<double>(tm, 0.);
  auto distances_from = [&](vertex_descriptor s, auto&& row) {
    internal::shortest_path_tree(tm, internal::edge_lengths(tm, vpm), {s}, predecessor, from_source);
    for(std::size_t j = 0; j < n; ++j) row(Eigen::Index(j)) = get(from_source, numbered[j]);
  };
  Eigen::RowVectorXd nearest = Eigen::RowVectorXd::Zero(Eigen::Index(n));
  distances_from(numbered[0], nearest);
  for(std::size_t l = 0; l < count; ++l) {
    Eigen::Index farthest = 0;
    nearest.maxCoeff(&farthest);
    landmarks.push_back(std::size_t(farthest));
    distances_from(numbered[std::size_t(farthest)], landmark_distance.row(Eigen::Index(l)));
    if(l == 0) nearest = landmark_distance.row(0);
    else nearest = nearest.cwiseMin(landmark_distance.row(Eigen::Index(l)));
  }
  r.unknowns = count;
  timer.lap("distances");

  // 3. classical MDS of the landmarks
  const Eigen::Index L = Eigen::Index(count);
  Dense_matrix squared = landmark_distance.array().square().matrix(); // L x n
  Dense_matrix D2(L, L);
  for(Eigen::Index a = 0; a < L; ++a)
    for(Eigen::Index b = 0; b < L; ++b) D2(a, b) = squared(a, Eigen::Index(landmarks[std::size_t(b)]));
  D2 = (0.5 * (D2 + D2.transpose())).eval(); // the edge distances are symmetric up to the order of additions
  const Eigen::VectorXd mean = D2.rowwise().mean();
  Dense_matrix B = D2;
  B.rowwise() -= D2.colwise().mean();
  B.colwise() -= D2.rowwise().mean();
  B.array() += D2.mean();
  B *= -0.5;
  const Eigen::SelfAdjointEigenSolver<Dense_matrix> mds(B);
  if(mds.info() != Eigen::Success) return r.fail(Status::Solver_failure, "the eigensolver of the MDS failed");
  const double mu0 = mds.eigenvalues()(L - 1), mu1 = mds.eigenvalues()(L - 2);
  if(!(mu1 > 1e-12 * mu0) || !(mu0 > 0))
    return r.fail(Status::Solver_failure, "the geodesic distances have no two-dimensional embedding");
  r.solver = "dense symmetric eigensolver (Eigen), " + std::to_string(count) + " landmarks";
  timer.lap("MDS");

  // 4. every vertex from its squared distances to the landmarks
  Dense_matrix project(2, L);
  project.row(0) = mds.eigenvectors().col(L - 1).transpose() / std::sqrt(mu0);
  project.row(1) = mds.eigenvectors().col(L - 2).transpose() / std::sqrt(mu1);
  Dense_matrix X = -0.5 * project * (squared.colwise() - mean); // 2 x n
  double signed_area = 0;
  for(auto f : faces(tm)) {
    const auto h = halfedge(f, tm);
    const Eigen::Index a = get(index, source(h, tm)), b = get(index, target(h, tm)), c = get(index, target(next(h, tm), tm));
    signed_area += (X(0, b) - X(0, a)) * (X(1, c) - X(1, a)) - (X(1, b) - X(1, a)) * (X(0, c) - X(0, a));
  }
  if(signed_area < 0) X.row(1) *= -1;
  for(std::size_t j = 0; j < n; ++j) put(uv, numbered[j], Uv_point(X(0, Eigen::Index(j)), X(1, Eigen::Index(j))));
  timer.lap("uv");
  internal::record_quality(r, tm, uv, np);
  internal::record_validity(r, tm, uv, np);
  if(r.validity) timer.lap("validity");
  return internal::conclude_validity(r);
}

} // namespace Mesh_parameterization
} // namespace CGAL

#endif // CGAL_MESH_PARAMETERIZATION_SPECTRAL_ISOMAP_MAP_H
