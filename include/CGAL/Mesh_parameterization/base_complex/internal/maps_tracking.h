// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_BASE_COMPLEX_INTERNAL_MAPS_TRACKING_H
#define CGAL_MESH_PARAMETERIZATION_BASE_COMPLEX_INTERNAL_MAPS_TRACKING_H

// The machinery of maps_base_complex(): the conformal flattening of a one-ring (the z^a map of
// Lee et al. 1998, §3.2), and the policies of CGAL::Surface_mesh_simplification::edge_collapse()
// (stop predicate, cost, placement, visitor) that keep every input vertex located in a face of
// the coarse mesh while it is simplified.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_simplification/Edge_collapse_visitor_base.h>
#include <CGAL/boost/graph/iterator.h>

#include <boost/optional.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numbers>
#include <optional>
#include <vector>

namespace CGAL {
namespace Mesh_parameterization {
namespace internal {
namespace maps {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point_3 = Kernel::Point_3;
using Work_mesh = CGAL::Surface_mesh<Point_3>;
using Vertex = Work_mesh::Vertex_index;
using Halfedge = Work_mesh::Halfedge_index;
using Face = Work_mesh::Face_index;
using Flat = std::array<double, 2>;

// An input vertex removed from the coarse mesh: its face and its barycentric coordinates with
// respect to three vertices of that face, named by the input vertex they are (their origin:
// a vertex of the working mesh keeps the origin of the endpoint whose position it kept).
struct Tracked_point
{
  Face face;
  std::array<std::size_t, 3> corners{};
  std::array<double, 3> coordinates{};
};

// The one-ring of the vertex a collapse removes, flattened by the z^a map: ring[i] its
// neighbours in order, faces[i] the face (ring[i], removed, ring[i+1]), flat[i] the image of
// ring[i] (the removed vertex goes to the origin); `kept` the index in `ring` of the vertex that
// stays.
struct Flat_ring
{
  std::vector<Vertex> ring;
  std::vector<Face> faces;
  std::vector<Flat> flat;
  bool closed = true;
  std::size_t kept = 0;
  double quality = 0; // smallest shape quality of the new flat triangles, in (0, 1]
};

inline double cross(const Flat& o, const Flat& a, const Flat& b)
{
  return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
}

// 4 sqrt(3) area / (sum of the squared edge lengths): 1 for an equilateral triangle
inline double shape_quality(const Flat& a, const Flat& b, const Flat& c)
{
  auto sq = [](const Flat& p, const Flat& q) { return (p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]); };
  const double s = sq(a, b) + sq(b, c) + sq(c, a);
  return s > 0 ? 2 * std::sqrt(3.) * cross(a, b, c) / s : 0;
}

// The one-ring of `removed`, flattened, for the collapse that keeps `kept`; nothing when that
// collapse would not keep the map valid: the ring is not a closed fan (or, on the border, an
// open fan that `kept` ends), an edge has zero length, or a flat triangle (old or new) is not
// positively oriented with a margin. Then the old flat triangles and the new ones (`kept`
// joined to the ring) tile the same polygon, and a point of an old face lands in a new one.
inline std::optional<Flat_ring> flatten_one_ring(const Work_mesh& m, Vertex removed, Vertex kept)
{
  Flat_ring fr;
  Halfedge h0 = m.halfedge(removed); // a halfedge whose target is `removed`
  if(!h0.is_valid()) return std::nullopt;
  for(Halfedge h : CGAL::halfedges_around_target(h0, m))
    if(m.is_border(h)) {
      fr.closed = false;
      h0 = m.opposite(m.next(h));
      break;
    }
  for(Halfedge h = h0;;) {
    fr.ring.push_back(m.source(h));
    if(m.is_border(h)) break; // open fan: the last neighbour is the far end of the border
    fr.faces.push_back(m.face(h));
    h = m.opposite(m.next(h));
    if(h == h0) break;
    if(fr.ring.size() > 100000) return std::nullopt; // not a fan
  }
  const std::size_t d = fr.ring.size();
  const auto k = std::find(fr.ring.begin(), fr.ring.end(), kept);
  if(k == fr.ring.end() || fr.faces.size() < 3 - (fr.closed ? 0 : 1)) return std::nullopt;
  fr.kept = std::size_t(k - fr.ring.begin());
  if(!fr.closed && fr.kept != 0 && fr.kept != d - 1) return std::nullopt; // would move the border
  if(std::count(fr.ring.begin(), fr.ring.end(), kept) != 1) return std::nullopt;

  // angles at the removed vertex and lengths of the spokes
  const Point_3& c = m.point(removed);
  std::vector<double> length(d), angle(fr.faces.size());
  double mean_length = 0;
  for(std::size_t i = 0; i < d; ++i) {
    length[i] = std::sqrt(CGAL::to_double(CGAL::squared_distance(c, m.point(fr.ring[i]))));
    if(!(length[i] > 0)) return std::nullopt;
    mean_length += length[i] / double(d);
  }
  double total = 0;
  for(std::size_t i = 0; i < fr.faces.size(); ++i) {
    const auto a = m.point(fr.ring[i]) - c, b = m.point(fr.ring[(i + 1) % d]) - c;
    angle[i] = std::atan2(std::sqrt(CGAL::to_double(CGAL::cross_product(a, b).squared_length())), CGAL::to_double(a * b));
    total += angle[i];
  }
  if(!(total > 0) || !std::isfinite(total)) return std::nullopt;
  // z^a: angles scaled to sum 2 pi (pi on the border), radii (length / mean length)^a; the
  // spokes turn clockwise so that the faces (ring[i], removed, ring[i+1]) keep their orientation
  const double a = (fr.closed ? 2 : 1) * std::numbers::pi / total;
  fr.flat.resize(d);
  double phi = 0;
  for(std::size_t i = 0; i < d; ++i) {
    const double rho = std::pow(length[i] / mean_length, a);
    fr.flat[i] = {rho * std::cos(phi), -rho * std::sin(phi)};
    if(i < angle.size()) phi += a * angle[i];
  }
  const Flat origin{0, 0};
  double area = 0;
  for(std::size_t i = 0; i < fr.faces.size(); ++i) area += cross(fr.flat[i], origin, fr.flat[(i + 1) % d]);
  const double margin = 1e-10 * area;
  fr.quality = 1;
  for(std::size_t i = 0; i < fr.faces.size(); ++i) {
    const std::size_t j = (i + 1) % d;
    if(!(cross(fr.flat[i], origin, fr.flat[j]) > margin)) return std::nullopt;
    if(i == fr.kept || j == fr.kept) continue; // a face that the collapse removes
    if(!(cross(fr.flat[i], fr.flat[fr.kept], fr.flat[j]) > margin)) return std::nullopt;
    fr.quality = std::min(fr.quality, shape_quality(fr.flat[i], fr.flat[fr.kept], fr.flat[j]));
  }
  return fr;
}

// What the policies share: the working mesh, the origin of its vertices, the tracked points
// and, per face, which of them it holds.
struct State
{
  Work_mesh& mesh;
  Work_mesh::Property_map<Vertex, std::size_t> origin;
  std::size_t target_vertices;
  std::size_t live_vertices;
  std::vector<std::optional<Tracked_point>> tracked; // per input vertex; empty while it is a vertex
  std::vector<std::vector<std::size_t>> points_in_face;
  std::size_t collapses = 0, rejected_collapses = 0;
  std::size_t clamped_locations = 0;
  double largest_excursion = 0;
  // the edge popped from the queue: only its placement is checked (the flattening is too
  // costly for every cost update), then the decision is kept for the visitor
  Halfedge selected;
  std::optional<Flat_ring> decision;
  Vertex decided_removed;

  State(Work_mesh& m, std::size_t target, std::size_t input_vertices)
      : mesh(m), target_vertices(target), tracked(input_vertices), points_in_face(m.number_of_faces())
  {
    origin = m.add_property_map<Vertex, std::size_t>("v:mp_maps_origin", 0).first;
    live_vertices = m.number_of_vertices();
  }

  // the better of the two collapses of the edge of h (which endpoint goes), if one is valid
  void decide(Halfedge h)
  {
    const Vertex v0 = mesh.source(h), v1 = mesh.target(h);
    auto remove0 = flatten_one_ring(mesh, v0, v1);
    auto remove1 = flatten_one_ring(mesh, v1, v0);
    decision.reset();
    if(remove0 && (!remove1 || remove0->quality >= remove1->quality)) {
      decision = std::move(remove0);
      decided_removed = v0;
    } else if(remove1) {
      decision = std::move(remove1);
      decided_removed = v1;
    }
  }

  // locates the flat point q in the new faces of the ring and records it for input vertex p
  template <typename New_faces>
  void locate(std::size_t p, const Flat& q, const New_faces& new_faces)
  {
    double best_min = -std::numeric_limits<double>::infinity();
    Tracked_point best;
    for(const auto& [f, corners, flat] : new_faces) {
      const double area = cross(flat[0], flat[1], flat[2]);
      const std::array<double, 3> b{cross(q, flat[1], flat[2]) / area, cross(flat[0], q, flat[2]) / area,
                                    cross(flat[0], flat[1], q) / area};
      const double lowest = std::min({b[0], b[1], b[2]});
      if(lowest > best_min) {
        best_min = lowest;
        best = Tracked_point{f, corners, b};
      }
      if(lowest >= 0) break;
    }
    if(best_min < 0) { // outside every new face by rounding: clamp to the nearest one
      ++clamped_locations;
      largest_excursion = std::max(largest_excursion, -best_min);
      double sum = 0;
      for(double& x : best.coordinates) sum += (x = std::max(x, 0.));
      for(double& x : best.coordinates) x /= sum;
    }
    points_in_face[std::size_t(best.face)].push_back(p);
    tracked[p] = best;
  }

  // called once the edge is collapsed, `kept_vertex` the vertex left (with the kept position)
  void relocate(const Flat_ring& fr, std::size_t removed_origin, std::size_t kept_origin, Vertex kept_vertex)
  {
    put(origin, kept_vertex, kept_origin);
    const std::size_t d = fr.ring.size();
    auto flat_of = [&](std::size_t o) -> Flat {
      if(o == kept_origin) return fr.flat[fr.kept];
      if(o == removed_origin) return Flat{0, 0};
      for(std::size_t i = 0; i < d; ++i)
        if(get(origin, fr.ring[i]) == o) return fr.flat[i];
      return Flat{0, 0}; // not reached: the corners of the old faces are the ring and its centre
    };
    struct New_face
    {
      Face face;
      std::array<std::size_t, 3> corners;
      std::array<Flat, 3> flat;
    };
    std::vector<New_face> new_faces;
    std::vector<std::size_t> moving{removed_origin};
    for(std::size_t i = 0; i < fr.faces.size(); ++i) {
      std::vector<std::size_t>& in = points_in_face[std::size_t(fr.faces[i])];
      moving.insert(moving.end(), in.begin(), in.end());
      in.clear();
      const std::size_t j = (i + 1) % d;
      if(i == fr.kept || j == fr.kept) continue;
      new_faces.push_back({fr.faces[i],
                           {get(origin, fr.ring[i]), kept_origin, get(origin, fr.ring[j])},
                           {fr.flat[i], fr.flat[fr.kept], fr.flat[j]}});
    }
    for(std::size_t p : moving) {
      Flat q{0, 0};
      if(p != removed_origin) {
        const Tracked_point& t = *tracked[p];
        for(int c = 0; c < 3; ++c) {
          const Flat f = flat_of(t.corners[c]);
          q[0] += t.coordinates[c] * f[0];
          q[1] += t.coordinates[c] * f[1];
        }
      }
      locate(p, q, new_faces);
    }
  }
};

// Stop once the coarse mesh has the number of vertices asked for.
struct Stop_at_vertex_count
{
  const State* state;
  template <typename FT, typename Profile, typename Size>
  bool operator()(const FT&, const Profile&, Size, Size) const
  {
    return state->live_vertices <= state->target_vertices;
  }
};

// The cost: the squared length of the edge (short edges go first, the base mesh stays even).
struct Squared_length_cost
{
  template <typename Profile>
  boost::optional<double> operator()(const Profile& profile, const boost::optional<Point_3>& placement) const
  {
    if(!placement) return boost::none;
    return CGAL::to_double(CGAL::squared_distance(profile.p0(), profile.p1()));
  }
};

// The placement: the position of the endpoint that stays, so that base vertices are input
// vertices. Only for the edge about to be collapsed does it decide which endpoint goes (the
// valid collapse of better flat quality) and whether any may; the others get the position of
// an endpoint, enough for their cost.
struct Endpoint_placement
{
  State* state;
  template <typename Profile>
  boost::optional<Point_3> operator()(const Profile& profile) const
  {
    if(profile.v0_v1() != state->selected) return profile.p0();
    state->decide(profile.v0_v1());
    if(!state->decision) {
      ++state->rejected_collapses;
      return boost::none;
    }
    return state->decided_removed == profile.v0() ? profile.p1() : profile.p0();
  }
};

struct Tracking_visitor : CGAL::Surface_mesh_simplification::Edge_collapse_visitor_base<Work_mesh>
{
  State* state;
  std::size_t removed_origin = 0, kept_origin = 0;
  explicit Tracking_visitor(State* s) : state(s) {}

  void OnSelected(const Profile& profile, const boost::optional<double>&, std::size_t, std::size_t)
  {
    state->selected = profile.v0_v1();
  }
  void OnCollapsing(const Profile& profile, const boost::optional<Point_3>&)
  {
    const Vertex removed = state->decided_removed;
    const Vertex kept = removed == profile.v0() ? profile.v1() : profile.v0();
    removed_origin = get(state->origin, removed);
    kept_origin = get(state->origin, kept);
  }
  void OnCollapsed(const Profile&, const Vertex& kept_vertex)
  {
    ++state->collapses;
    --state->live_vertices;
    state->relocate(*state->decision, removed_origin, kept_origin, kept_vertex);
    state->selected = Halfedge();
  }
};

} // namespace maps
} // namespace internal
} // namespace Mesh_parameterization
} // namespace CGAL

#endif
