// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_BASE_COMPLEX_MAPS_BASE_COMPLEX_H
#define CGAL_MESH_PARAMETERIZATION_BASE_COMPLEX_MAPS_BASE_COMPLEX_H

/// \file maps_base_complex.h
/// The base complex of MAPS (Lee et al. 1998, course §8.2): a coarse mesh made by simplifying
/// the input, and the map of every input vertex onto it, as a base face and barycentric
/// coordinates; and its judge, `check_base_locations()`.

#include <CGAL/Mesh_parameterization/base_complex/internal/maps_tracking.h>
#include <CGAL/Mesh_parameterization/concepts.h>
#include <CGAL/Mesh_parameterization/internal/named_parameters_helpers.h>
#include <CGAL/Mesh_parameterization/result.h>
#include <CGAL/Mesh_parameterization/validity/check_input_mesh.h>

#include <CGAL/Surface_mesh_simplification/edge_collapse.h>
#include <CGAL/boost/graph/copy_face_graph.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Mesh_parameterization {

/// \ingroup PkgMeshParameterizationBaseComplex
/// Where an input vertex lies on the base mesh: a face of `BaseMesh` and its barycentric
/// coordinates \f$(w_0, w_1, w_2)\f$, \f$w_i \in [0, 1]\f$, \f$w_0 + w_1 + w_2 = 1\f$, with
/// respect to `source(halfedge(f))`, `target(halfedge(f))` and `target(next(halfedge(f)))`.
/// It is the same type as `CGAL::Polygon_mesh_processing::Face_location<BaseMesh, double>`, so
/// `CGAL::Polygon_mesh_processing::construct_point()` gives its point on the base mesh.
template <typename BaseMesh>
using Base_location = std::pair<typename boost::graph_traits<BaseMesh>::face_descriptor, std::array<double, 3>>;

/// \ingroup PkgMeshParameterizationBaseComplex
/// What `maps_base_complex()` did: its outcome (the phases `"input checks"`, `"copy"`,
/// `"simplification and tracking"`, `"base mesh"`) and its figures.
struct Base_complex_result : Outcome_accessors<Base_complex_result>
{
  Outcome outcome;                    ///< the status, the message and the time of each phase
  std::size_t input_vertices = 0;     ///< vertices of the input mesh that have a face
  std::size_t base_vertices = 0;      ///< vertices of the base mesh
  std::size_t base_faces = 0;         ///< faces of the base mesh
  std::size_t collapses = 0;          ///< edge collapses done, one input vertex removed each
  std::size_t rejected_collapses = 0; ///< collapses refused because neither endpoint could go
                                      ///< with a valid flat one-ring
  /// locations whose coordinates came out of \f$[0, 1]\f$ by rounding (the point on an edge of
  /// the new faces, or just across it), clamped to 0 and renormalized
  std::size_t clamped_locations = 0;
  /// the largest amount by which such a coordinate was below 0 before it was clamped
  double largest_excursion = 0;

  Base_complex_result() = default;
  /// a result with this outcome and no figures
  Base_complex_result(Outcome o) : outcome(std::move(o)) {}
};

/// \ingroup PkgMeshParameterizationBaseComplex
/// Computes the base complex of MAPS (multiresolution adaptive parameterization of surfaces,
/// Lee, Sweldens, Schröder, Cowsar & Dobkin 1998; course §8.2): `base_mesh` becomes a copy of
/// `tm` simplified by edge collapses (`CGAL::Surface_mesh_simplification::edge_collapse()`)
/// down to `number_of_base_vertices` vertices, and every vertex of `tm` gets its place on it,
/// a base face and barycentric coordinates (`Base_location`), written to `base_location_map`.
///
/// Every collapse removes one vertex r and joins the other endpoint k, which keeps its
/// position, to the one-ring of r: the base vertices are input vertices, and they are mapped to
/// themselves (a coordinate 1 at their corner). The one-ring of r is flattened by the conformal
/// map \f$z^a\f$ of MAPS: the angles of the faces at r are scaled by
/// \f$a = 2\pi / \Theta\f$ (\f$\pi / \Theta\f$ on the border), \f$\Theta\f$ their sum, and the
/// spokes of length \f$\ell_i\f$ get the radii \f$(\ell_i / \bar\ell)^a\f$ (\f$\bar\ell\f$ their
/// mean, which makes the map independent of the unit of length). Each point tracked in the old
/// faces of the ring, and r itself, is placed in the flat ring by its barycentric coordinates,
/// located in the new flat faces, and gets its coordinates there. A collapse is only made if the
/// flat ring, old and new faces, is positively oriented (so that both tile the same polygon and
/// every point lands in a new face); of the two endpoints the one whose new flat faces are the
/// better shaped goes. On the border only a border edge is collapsed and r is a border vertex,
/// its ring a half-disk. The cost, which orders the collapses, is the length of the edge, so
/// the base mesh is about even; `CGAL::Surface_mesh_simplification::edge_collapse()` keeps the
/// mesh manifold (its link condition) and refuses a collapse that would flip a face in 3D.
///
/// \tparam BaseMesh a model of `MutableFaceGraph` with an internal vertex point map whose
///   points are constructible from three `double` (through CGAL's kernel converters), e.g.
///   `CGAL::Surface_mesh`
/// \tparam BaseLocationMap a model of `WritablePropertyMap` with key
///   `boost::graph_traits<TriangleMesh>::%vertex_descriptor` and value `Base_location<BaseMesh>`
/// \param tm a connected manifold triangle mesh, closed or not; it is not modified
/// \param number_of_base_vertices the number of vertices of the base mesh, at least 4 and at
///   most the number of vertices of `tm`
/// \param base_mesh receives the base mesh (its previous content is removed)
/// \param base_location_map receives, for every vertex of `tm` with a face, its place on
///   `base_mesh`; isolated vertices get the null face
/// \param np optional named parameters
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{vertex_point_map} \cgalParamDefault{`get(CGAL::vertex_point, tm)`} \cgalParamNEnd
///   \cgalParamNBegin{geom_traits} \cgalParamDefault{the kernel of the vertex points} \cgalParamNEnd
/// \cgalNamedParamsEnd
/// \return a `Base_complex_result`: the statuses of `check_input_mesh()` with
///   `Topology_requirement::Any` (non-triangle, non-manifold, empty, non-finite, several
///   components); `Status::Invalid_option` if `number_of_base_vertices` is below 4 or above the
///   number of vertices of `tm` (nothing written); `Status::Not_converged` if the
///   simplification stopped above `number_of_base_vertices` because no edge left could be
///   collapsed (the base mesh and the locations are written, and valid); otherwise success.
template <Triangle_face_graph TriangleMesh, typename BaseMesh, typename BaseLocationMap,
          typename NamedParameters = CGAL::parameters::Default_named_parameters>
Base_complex_result maps_base_complex(const TriangleMesh& tm, std::size_t number_of_base_vertices,
                                      BaseMesh& base_mesh, BaseLocationMap base_location_map,
                                      const NamedParameters& np = CGAL::parameters::default_values())
{
  namespace SMS = CGAL::Surface_mesh_simplification;
  namespace M = internal::maps;
  using GTr = boost::graph_traits<TriangleMesh>;
  using BTr = boost::graph_traits<BaseMesh>;
  const auto vpm = CGAL::parameters::choose_parameter(CGAL::parameters::get_parameter(np, CGAL::internal_np::vertex_point),
                                                      get_const_property_map(CGAL::vertex_point, tm));
  Base_complex_result r;
  internal::Phase_timer timer(r.outcome);
  if(Outcome c = check_input_mesh(tm, Topology_requirement::Any, np); !c) return Base_complex_result(c);
  std::size_t nv = 0;
  for(auto v : vertices(tm))
    if(halfedge(v, tm) != GTr::null_halfedge()) ++nv;
  r.input_vertices = nv;
  if(number_of_base_vertices < 4 || number_of_base_vertices > nv)
    return Base_complex_result(Outcome(Status::Invalid_option,
                                       "the number of base vertices must be at least 4 and at most the " +
                                         std::to_string(nv) + " vertices of the mesh (given: " +
                                         std::to_string(number_of_base_vertices) + ")"));
  timer.lap("input checks");

  // the working copy: a Surface_mesh of the vertices with a face, each knowing its input index
  M::Work_mesh work;
  std::vector<typename GTr::vertex_descriptor> input_vertex; // by index
  auto index = internal::vertex_map<std::size_t>(tm, std::size_t(-1));
  for(auto v : vertices(tm)) {
    if(halfedge(v, tm) == GTr::null_halfedge()) continue;
    const auto p = internal::to_array(get(vpm, v));
    put(index, v, input_vertex.size());
    input_vertex.push_back(v);
    work.add_vertex(M::Point_3(p[0], p[1], p[2]));
  }
  for(auto f : faces(tm)) {
    std::array<M::Vertex, 3> c;
    int i = 0;
    for(auto v : CGAL::vertices_around_face(halfedge(f, tm), tm)) c[i++] = M::Vertex(M::Work_mesh::size_type(get(index, v)));
    if(work.add_face(c[0], c[1], c[2]) == M::Work_mesh::null_face())
      return Base_complex_result(Outcome(Status::Non_manifold_edge, "the faces could not be copied into a manifold "
                                                                    "mesh (an edge with more than two faces)"));
  }
  M::State state(work, number_of_base_vertices, nv);
  for(M::Vertex v : work.vertices()) put(state.origin, v, std::size_t(v));
  timer.lap("copy");

  SMS::edge_collapse(work, M::Stop_at_vertex_count{&state},
                     CGAL::parameters::get_cost(M::Squared_length_cost{})
                       .get_placement(M::Endpoint_placement{&state})
                       .visitor(M::Tracking_visitor(&state)));
  r.collapses = state.collapses;
  r.rejected_collapses = state.rejected_collapses;
  r.clamped_locations = state.clamped_locations;
  r.largest_excursion = state.largest_excursion;
  timer.lap("simplification and tracking");

  // the base mesh, and the locations in the order of its faces' halfedges
  CGAL::clear(base_mesh);
  std::vector<std::pair<M::Vertex, typename BTr::vertex_descriptor>> v2v;
  std::vector<std::pair<M::Face, typename BTr::face_descriptor>> f2f;
  CGAL::copy_face_graph(work, base_mesh,
                        CGAL::parameters::vertex_to_vertex_output_iterator(std::back_inserter(v2v))
                          .face_to_face_output_iterator(std::back_inserter(f2f)));
  std::vector<typename BTr::face_descriptor> base_face(work.number_of_faces() + work.number_of_removed_faces(),
                                                       BTr::null_face());
  for(const auto& [wf, bf] : f2f) base_face[std::size_t(wf)] = bf;
  auto base_origin = internal::vertex_map<std::size_t>(base_mesh, 0);
  for(const auto& [wv, bv] : v2v) put(base_origin, bv, get(state.origin, wv));
  for(auto v : vertices(tm))
    if(halfedge(v, tm) == GTr::null_halfedge()) put(base_location_map, v, Base_location<BaseMesh>(BTr::null_face(), {1, 0, 0}));
  for(const auto& [wv, bv] : v2v) { // the base vertices, at a corner of one of their faces
    auto h = halfedge(bv, base_mesh); // target bv
    if(face(h, base_mesh) == BTr::null_face()) h = prev(opposite(h, base_mesh), base_mesh);
    const auto f = face(h, base_mesh);
    std::array<double, 3> b{0, 0, 0};
    auto c = halfedge(f, base_mesh);
    for(int i = 0; i < 3; ++i, c = next(c, base_mesh))
      if(source(c, base_mesh) == bv) b[i] = 1;
    put(base_location_map, input_vertex[get(state.origin, wv)], Base_location<BaseMesh>(f, b));
  }
  for(std::size_t i = 0; i < nv; ++i) {
    if(!state.tracked[i]) continue;
    const M::Tracked_point& t = *state.tracked[i];
    const auto f = base_face[std::size_t(t.face)];
    std::array<double, 3> b{0, 0, 0};
    auto c = halfedge(f, base_mesh);
    for(int k = 0; k < 3; ++k, c = next(c, base_mesh)) {
      const std::size_t o = get(base_origin, source(c, base_mesh));
      for(int j = 0; j < 3; ++j)
        if(t.corners[j] == o) b[k] = t.coordinates[j];
    }
    put(base_location_map, input_vertex[i], Base_location<BaseMesh>(f, b));
  }
  r.base_vertices = num_vertices(base_mesh);
  r.base_faces = num_faces(base_mesh);
  timer.lap("base mesh");
  if(r.base_vertices > number_of_base_vertices)
    r.outcome.fail(Status::Not_converged,
                   "the simplification stopped at " + std::to_string(r.base_vertices) + " base vertices, above the " +
                     std::to_string(number_of_base_vertices) +
                     " asked for: no edge left can be collapsed with a valid flat one-ring; the base mesh "
                     "and the locations are written");
  else
    r.outcome.fail(Status::Success, "base complex of " + std::to_string(r.base_vertices) + " vertices and " +
                                      std::to_string(r.base_faces) + " faces; every input vertex located");
  return r;
}

/// \ingroup PkgMeshParameterizationBaseComplex
/// What `check_base_locations()` found.
struct Base_location_check
{
  std::size_t checked_vertices = 0;        ///< vertices of the input mesh with a face
  std::size_t without_face = 0;            ///< of them, those whose location has no face of the base mesh
  std::size_t coordinates_out_of_range = 0;///< those with a coordinate outside \f$[0, 1]\f$
  std::size_t sums_off = 0;                ///< those whose coordinates do not sum to 1 (within the tolerance)
  double largest_sum_error = 0;            ///< the largest \f$|w_0 + w_1 + w_2 - 1|\f$
  /// `true` if every vertex has a face and valid coordinates
  bool is_valid() const { return without_face == 0 && coordinates_out_of_range == 0 && sums_off == 0; }
};

/// \ingroup PkgMeshParameterizationBaseComplex
/// The judge of a map onto a base mesh: checks that every vertex of `tm` that has a face is
/// located in a face of `base_mesh` (a face descriptor that `faces(base_mesh)` lists, compared
/// with `operator<`) with
/// barycentric coordinates in \f$[0, 1]\f$ that sum to 1 within `tolerance`.
/// \tparam BaseLocationMap a model of `ReadablePropertyMap` with key
///   `boost::graph_traits<TriangleMesh>::%vertex_descriptor` and value `Base_location<BaseMesh>`
/// \param tm the input mesh of `maps_base_complex()`
/// \param base_mesh the base mesh
/// \param base_location_map the place of each vertex of `tm` on `base_mesh`
/// \param tolerance how far the sum of the coordinates may be from 1
template <typename TriangleMesh, typename BaseMesh, typename BaseLocationMap>
Base_location_check check_base_locations(const TriangleMesh& tm, const BaseMesh& base_mesh,
                                         const BaseLocationMap& base_location_map, double tolerance = 1e-9)
{
  using GTr = boost::graph_traits<TriangleMesh>;
  std::set<typename boost::graph_traits<BaseMesh>::face_descriptor> base_faces(faces(base_mesh).begin(),
                                                                              faces(base_mesh).end());
  Base_location_check c;
  for(auto v : vertices(tm)) {
    if(halfedge(v, tm) == GTr::null_halfedge()) continue;
    ++c.checked_vertices;
    const Base_location<BaseMesh> loc = get(base_location_map, v);
    const bool found = base_faces.count(loc.first) != 0;
    if(!found) {
      ++c.without_face;
      continue;
    }
    const auto& b = loc.second;
    if(!(b[0] >= 0 && b[0] <= 1 && b[1] >= 0 && b[1] <= 1 && b[2] >= 0 && b[2] <= 1)) ++c.coordinates_out_of_range;
    const double e = std::abs(b[0] + b[1] + b[2] - 1);
    if(!(e <= tolerance)) ++c.sums_off;
    if(e > c.largest_sum_error || !std::isfinite(e)) c.largest_sum_error = e;
  }
  return c;
}

} // namespace Mesh_parameterization
} // namespace CGAL

#endif
