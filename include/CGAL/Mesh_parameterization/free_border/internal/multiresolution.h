// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_FREE_BORDER_INTERNAL_MULTIRESOLUTION_H
#define CGAL_MESH_PARAMETERIZATION_FREE_BORDER_INTERNAL_MULTIRESOLUTION_H

// The multiresolution of course §4.2 (Fig. 4.7, after Hoppe's progressive meshes): the disk is
// simplified by half-edge collapses, the coarse mesh is parameterized and optimized, then the
// collapses are undone in reverse order (vertex splits), each re-inserted vertex placed inside
// the kernel of its one-ring, with an optimization each time the mesh has grown by a factor.
// The coarse levels fix the low frequencies of the map, which local optimizers (the vertex
// relaxation) are slowest at.
//
// The border is kept whole on every level: only interior vertices are removed, and only by
// collapsing them into a neighbour. So every level has the input's border loop, the coarse map
// starts from it on a circle, and every split re-inserts an interior vertex between two faces
// that reappear inside the mesh, into a closed one-ring whose kernel is not empty: no split
// ever touches the border, whose simplicity the optimizers' barrier alone keeps. (A border
// vertex re-inserted on a border edge would have an open fan, no kernel to aim at, and could
// fold the border onto itself.) The price: the coarsest level keeps all B border vertices.
//
// Every level's map is flip-free: the optimizers keep it so, and each split is placed and
// checked with exact orientations.

#include <CGAL/Mesh_parameterization/fixed_border/barycentric_map.h>
#include <CGAL/Mesh_parameterization/free_border/internal/distortion_problem.h>
#include <CGAL/Mesh_parameterization/free_border/internal/vertex_relaxation.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/LindstromTurk_cost.h>
#include <CGAL/Surface_mesh_simplification/edge_collapse.h>
#include <CGAL/boost/graph/helpers.h>

#include <boost/optional.hpp>

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

namespace CGAL {
namespace Mesh_parameterization {
namespace internal {

// A half-edge collapse, in input indices: `vertex` was merged into `into`, which kept its
// position; `ring` holds the faces around `vertex` before, as oriented triples.
struct Vertex_split
{
  int vertex = -1, into = -1;
  std::vector<std::array<int, 3>> ring;
};

struct Progressive_mesh
{
  std::vector<std::array<int, 3>> coarse_triangles; // in input indices
  std::vector<Vertex_split> splits;                 // in the order of the collapses
};

namespace multiresolution_impl {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
using vertex_descriptor = Mesh::Vertex_index;

// Which endpoint of the edge survives: never remove a border vertex (-1: no collapse when both
// are on the border, whether the edge is a border edge or a chord); between two interior
// vertices, the one whose position costs less by Lindstrom-Turk's measure.
template <typename Profile>
int kept_endpoint(const Profile& profile)
{
  const Mesh& m = profile.surface_mesh();
  const bool b0 = CGAL::is_border(profile.v0(), m) != boost::none;
  const bool b1 = CGAL::is_border(profile.v1(), m) != boost::none;
  if(b0 && b1) return -1;
  if(b0) return 0;
  if(b1) return 1;
  const CGAL::Surface_mesh_simplification::LindstromTurk_cost<Mesh> cost;
  const auto c0 = cost(profile, boost::optional<Kernel::Point_3>(profile.p0()));
  const auto c1 = cost(profile, boost::optional<Kernel::Point_3>(profile.p1()));
  if(!c0) return c1 ? 1 : 0;
  return c1 && *c1 < *c0 ? 1 : 0;
}

// The placement of a half-edge collapse: the position of the endpoint that is kept
struct Endpoint_placement
{
  template <typename Profile>
  boost::optional<typename Profile::Point> operator()(const Profile& profile) const
  {
    const int k = kept_endpoint(profile);
    if(k < 0) return boost::none;
    return k == 0 ? profile.p0() : profile.p1();
  }
};

struct Collapse_state
{
  Mesh::Property_map<vertex_descriptor, int> label; // the input index of a vertex of the mesh
  std::vector<Vertex_split>* splits = nullptr;
  std::size_t vertices = 0; // left in the mesh
  std::size_t target = 0;
};

struct Stop_at_vertex_count
{
  const Collapse_state* state;
  template <typename F, typename Profile>
  bool operator()(const F&, const Profile&, std::size_t, std::size_t) const
  {
    return state->vertices <= state->target;
  }
};

// Records each collapse and keeps the labels of the vertices (a model of EdgeCollapseSimplificationVisitor)
struct Collapse_recorder
{
  Collapse_state* state;
  int kept = -1;

  explicit Collapse_recorder(Collapse_state* s) : state(s) {}

  void OnStarted(Mesh&) {}
  void OnFinished(Mesh&) {}
  template <typename Profile>
  void OnStopConditionReached(const Profile&) {}
  template <typename Profile, typename Cost>
  void OnCollected(const Profile&, const Cost&) {}
  template <typename Profile, typename Cost, typename Size>
  void OnSelected(const Profile&, const Cost&, Size, Size) {}
  template <typename Profile>
  void OnNonCollapsable(const Profile&) {}

  template <typename Profile, typename Point>
  void OnCollapsing(const Profile& profile, const boost::optional<Point>& placement)
  {
    const Mesh& m = profile.surface_mesh();
    // the placement is one endpoint's point, as chosen by Endpoint_placement
    const bool keep0 = placement && *placement == profile.p0();
    const vertex_descriptor removed = keep0 ? profile.v1() : profile.v0();
    kept = get(state->label, keep0 ? profile.v0() : profile.v1());
    Vertex_split s;
    s.vertex = get(state->label, removed);
    s.into = kept;
    for(auto h : CGAL::halfedges_around_target(halfedge(removed, m), m)) {
      if(is_border(h, m)) continue;
      const auto g = halfedge(face(h, m), m);
      s.ring.push_back({get(state->label, source(g, m)), get(state->label, target(g, m)),
                        get(state->label, target(next(g, m), m))});
    }
    state->splits->push_back(std::move(s));
  }

  template <typename Profile>
  void OnCollapsed(const Profile&, vertex_descriptor v)
  {
    put(state->label, v, kept);
    --state->vertices;
  }
};

inline bool same_face(const std::array<int, 3>& a, const std::array<int, 3>& b)
{
  for(int r = 0; r < 3; ++r)
    if(a[0] == b[std::size_t(r)] && a[1] == b[std::size_t((r + 1) % 3)] && a[2] == b[std::size_t((r + 2) % 3)])
      return true;
  return false;
}

inline double cross(const Eigen::Vector2d& u, const Eigen::Vector2d& w) { return u.x() * w.y() - u.y() * w.x(); }

// The current level while the splits are replayed: its triangles (in input indices) and the
// faces of each vertex.
struct Level_state
{
  std::vector<std::array<int, 3>> triangles;
  std::vector<std::vector<int>> faces_of; // per input vertex
  std::vector<char> active;
  std::size_t active_count = 0;

  void add_face(const std::array<int, 3>& t)
  {
    const int f = int(triangles.size());
    triangles.push_back(t);
    for(int c : t) faces_of[std::size_t(c)].push_back(f);
  }

  // The topology of the split: the faces of `into` that were `vertex`'s get it back, the two
  // faces of their common edge reappear. false if the record does not match the level.
  bool split_topology(const Vertex_split& s)
  {
    const int r = s.vertex, q = s.into;
    auto& fq = faces_of[std::size_t(q)];
    for(const auto& R : s.ring) {
      if(R[0] == q || R[1] == q || R[2] == q) {
        add_face(R);
        continue;
      }
      std::array<int, 3> merged = R;
      for(int& c : merged)
        if(c == r) c = q;
      const auto it = std::find_if(fq.begin(), fq.end(), [&](int f) { return same_face(triangles[std::size_t(f)], merged); });
      if(it == fq.end()) return false;
      const int f = *it;
      fq.erase(it);
      for(int& c : triangles[std::size_t(f)])
        if(c == q) c = r;
      faces_of[std::size_t(r)].push_back(f);
    }
    active[std::size_t(r)] = 1;
    ++active_count;
    return true;
  }
};

// The uv of vertex r, just re-inserted next to q (which has not moved): strictly inside the
// kernel of its one-ring, and every face of r with a finite energy. With r = q + t d and only r
// moving, the determinant of each face (r, a, b) is linear in t, det(0) - t cross(d, b - a):
// positive at t = 0 for the faces r takes over from q, zero for the two that reappear, which
// only need cross(d, b - a) < 0 (d points into the wedge the faces r takes over leave at q).
// Aims at a mean of r's neighbours, moving at most halfway to the first zero of a determinant.
template <typename Energy>
bool place_split(const Energy& energy, const std::vector<std::array<double, 3>>& points, const Level_state& L,
                 int r, int q, Eigen::VectorXd& x)
{
  auto uv = [&](int v) { return Eigen::Vector2d(x[2 * v], x[2 * v + 1]); };
  const Eigen::Vector2d s = uv(q);
  const auto& faces = L.faces_of[std::size_t(r)];
  // each face as (r, a, b) counterclockwise
  std::vector<std::array<int, 2>> ring;
  for(int f : faces) {
    const auto& t = L.triangles[std::size_t(f)];
    const int i = t[0] == r ? 0 : (t[1] == r ? 1 : 2);
    ring.push_back({t[std::size_t((i + 1) % 3)], t[std::size_t((i + 2) % 3)]});
  }
  // The aim: the combination of the neighbours with the 3D mean-value weights (Floater 2003),
  // which puts r where an affine map of its ring would (linear reproduction); the uniform
  // mean when a weight is not finite.
  Eigen::Vector2d mean = Eigen::Vector2d::Zero(), uniform = Eigen::Vector2d::Zero();
  double weight_sum = 0;
  {
    const Eigen::Vector3d pr(points[std::size_t(r)].data());
    for(const auto& ab : ring) {
      const Eigen::Vector3d ea = Eigen::Vector3d(points[std::size_t(ab[0])].data()) - pr;
      const Eigen::Vector3d eb = Eigen::Vector3d(points[std::size_t(ab[1])].data()) - pr;
      const double la = ea.norm(), lb = eb.norm();
      // tan(theta / 2) = |ea x eb| / (la lb + ea . eb)
      const double half_tan = ea.cross(eb).norm() / (la * lb + ea.dot(eb));
      mean += half_tan * (uv(ab[0]) / la + uv(ab[1]) / lb);
      weight_sum += half_tan * (1 / la + 1 / lb);
      uniform += uv(ab[0]); // each neighbour once around an interior vertex
    }
  }
  uniform /= double(ring.size());
  mean = weight_sum > 0 && std::isfinite(weight_sum) && mean.allFinite() ? Eigen::Vector2d(mean / weight_sum) : uniform;
  auto in_new_wedges = [&](const Eigen::Vector2d& d) {
    for(const auto& ab : ring)
      if((ab[0] == q || ab[1] == q) && !(cross(d, uv(ab[1]) - uv(ab[0])) < 0)) return false;
    return true;
  };
  Eigen::Vector2d d = mean - s;
  if(!in_new_wedges(d)) {
    // the sum of the unit normals of the two conditions satisfies both (unless they are
    // opposite, which the positive wedge at q rules out)
    Eigen::Vector2d n = Eigen::Vector2d::Zero();
    for(const auto& ab : ring)
      if(ab[0] == q || ab[1] == q) {
        const Eigen::Vector2d e = uv(ab[1]) - uv(ab[0]);
        if(e.norm() > 0) n += Eigen::Vector2d(-e.y(), e.x()) / e.norm();
      }
    double scale = (mean - s).norm();
    if(!(scale > 0))
      for(const auto& ab : ring) scale = std::max(scale, (uv(ab[0]) - s).norm());
    if(!(n.norm() > 0)) return false;
    d = n * (scale / n.norm());
    if(!in_new_wedges(d)) return false;
  }
  double t_max = std::numeric_limits<double>::infinity();
  for(const auto& ab : ring) {
    const Eigen::Vector2d a = uv(ab[0]), b = uv(ab[1]);
    const double c0 = cross(a - s, b - s), c1 = cross(d, b - a);
    if(c1 > 0) t_max = std::min(t_max, c0 / c1);
  }
  double t = std::min(1., 0.5 * t_max);
  for(int trial = 0; trial < 60 && t > 0; ++trial, t *= 0.5) {
    const Eigen::Vector2d p = s + t * d;
    bool ok = p != s;
    for(std::size_t k = 0; k < ring.size() && ok; ++k) {
      const Eigen::Vector2d a = uv(ring[k][0]), b = uv(ring[k][1]);
      ok = CGAL::orientation(Kernel::Point_2(p.x(), p.y()), Kernel::Point_2(a.x(), a.y()),
                             Kernel::Point_2(b.x(), b.y())) == CGAL::LEFT_TURN;
      Face_frame F;
      if(ok && make_face_frame(points[std::size_t(r)], points[std::size_t(ring[k][0])], points[std::size_t(ring[k][1])], F))
        ok = std::isfinite(face_energy(energy, F, Face_uv{p, a, b}));
    }
    if(ok) {
      x[2 * r] = p.x();
      x[2 * r + 1] = p.y();
      return true;
    }
  }
  return false;
}

// A few vertex relaxation moves (move_vertex()) of the interior vertex v on the current level
template <typename Energy>
void relax_on_level(const Energy& energy, const std::vector<std::array<double, 3>>& points, const Level_state& L,
                    int v, int moves, Eigen::VectorXd& x)
{
  const auto& faces = L.faces_of[std::size_t(v)];
  std::vector<Face_frame> frames(faces.size());
  for(std::size_t k = 0; k < faces.size(); ++k) {
    const auto& t = L.triangles[std::size_t(faces[k])];
    if(!make_face_frame(points[std::size_t(t[0])], points[std::size_t(t[1])], points[std::size_t(t[2])], frames[k]))
      return;
  }
  No_move_hook hook;
  for(int m = 0; m < moves; ++m)
    if(!move_vertex(energy, v, faces.size(), [&](std::size_t k) {
         return Local_face{&L.triangles[std::size_t(faces[k])], &frames[k]};
       }, x, hook))
      return;
}

// The mean-value map on a circle of a disk given as arrays, scaled to its 3D area, every face
// counterclockwise; false if the map fails or is not so.
inline bool mean_value_start(const std::vector<std::array<double, 3>>& points,
                             const std::vector<std::array<int, 3>>& triangles, const Distortion_problem& P,
                             Eigen::VectorXd& x)
{
  Mesh m;
  for(const auto& p : points) m.add_vertex(Kernel::Point_3(p[0], p[1], p[2]));
  for(const auto& t : triangles)
    if(m.add_face(vertex_descriptor(t[0]), vertex_descriptor(t[1]), vertex_descriptor(t[2])) == Mesh::null_face())
      return false;
  auto uv = m.add_property_map<vertex_descriptor, Kernel::Point_2>("v:mp_uv", Kernel::Point_2(0, 0)).first;
  if(!barycentric_map(m, uv, parameters::check_validity(false))) return false;
  x.resize(Eigen::Index(2 * points.size()));
  for(auto v : vertices(m)) {
    x[2 * Eigen::Index(v)] = get(uv, v).x();
    x[2 * Eigen::Index(v) + 1] = get(uv, v).y();
  }
  double area = 0;
  std::size_t positive = 0, negative = 0;
  for(const auto& t : triangles) {
    const Face_uv q = face_uv(x, t);
    const double a = 0.5 * cross(q[1] - q[0], q[2] - q[0]);
    area += a;
    positive += a > 0;
    negative += a < 0;
  }
  if(area < 0) { // the circle ran the other way round the border
    for(std::size_t i = 0; i < points.size(); ++i) x[Eigen::Index(2 * i + 1)] = -x[Eigen::Index(2 * i + 1)];
    std::swap(positive, negative);
    area = -area;
  }
  if(positive != triangles.size()) return false;
  x *= std::sqrt(P.area / area);
  return true;
}

} // namespace multiresolution_impl

// Simplifies the disk (points, triangles) by half-edge collapses down to `vertex_target` vertices (or
// as far as it goes): CGAL's edge_collapse() with Lindstrom-Turk costs, the kept endpoint's
// position as the placement, border vertices never removed. false if the arrays are not a
// valid triangle mesh.
inline bool build_progressive_mesh(const std::vector<std::array<double, 3>>& points,
                                   const std::vector<std::array<int, 3>>& triangles, std::size_t vertex_target,
                                   Progressive_mesh& pm)
{
  namespace SMS = CGAL::Surface_mesh_simplification;
  using namespace multiresolution_impl;
  pm = Progressive_mesh();
  Mesh m;
  for(const auto& p : points) m.add_vertex(Kernel::Point_3(p[0], p[1], p[2]));
  for(const auto& t : triangles)
    if(m.add_face(vertex_descriptor(t[0]), vertex_descriptor(t[1]), vertex_descriptor(t[2])) == Mesh::null_face())
      return false;
  Collapse_state state;
  state.label = m.add_property_map<vertex_descriptor, int>("v:mp_label", -1).first;
  state.splits = &pm.splits;
  state.target = vertex_target;
  for(auto v : vertices(m)) {
    put(state.label, v, int(v));
    if(halfedge(v, m) != Mesh::null_halfedge()) ++state.vertices;
  }
  if(state.vertices > vertex_target)
    SMS::edge_collapse(m, Stop_at_vertex_count{&state},
                       CGAL::parameters::get_cost(SMS::LindstromTurk_cost<Mesh>())
                         .get_placement(Endpoint_placement())
                         .visitor(Collapse_recorder(&state)));
  for(auto f : faces(m)) {
    const auto h = halfedge(f, m);
    pm.coarse_triangles.push_back({get(state.label, source(h, m)), get(state.label, target(h, m)),
                                   get(state.label, target(next(h, m), m))});
  }
  return true;
}

// Minimizes the energy of the disk (points, triangles) with the multiresolution of course
// §4.2 (Fig. 4.7): a progressive mesh by half-edge collapses down to `coarse_vertices`
// (0: max(n / 16, 300)); the coarse level starts from the mean-value map on a circle scaled to
// its 3D area and is optimized with `options`; the collapses are then undone in reverse order,
// each re-inserted vertex placed by place_split() (so that every level is flip-free) then
// moved a few times with its neighbour alone (move_vertex()), and each time the vertex count
// has doubled the level is optimized with a loose tolerance (1e-4, at most 50 iterations); the
// finest level, the input, with `options`.
// optimize_level(P, x, options) is relax_vertices() or newton_minimize(); options.callback is
// only called on the finest level, and x is then the caller's vector, kept current by the
// optimizer. The input x is not read. On return x holds the uv of all input vertices (0 for a
// vertex without a face); the outcome has the iterations summed over the levels and the
// energies of the finest level (initial_energy: the mean energy of its first iterate, after the
// last splits). Should the hierarchy fail (a coarse face of zero area, a split that finds no
// place), the finest level is optimized from its own mean-value map; a failure of that map, or
// arrays that are not a disk, give stop = no_descent and infinite energies.
template <class Energy, class Optimize>
Minimization_outcome multiresolution_minimize(const Energy& energy, const std::vector<std::array<double, 3>>& points,
                                              const std::vector<std::array<int, 3>>& triangles, Eigen::VectorXd& x,
                                              const Minimization_options& options, Optimize optimize_level,
                                              std::size_t coarse_vertices = 0)
{
  using namespace multiresolution_impl;
  Minimization_outcome failed;
  failed.initial_energy = failed.energy = failed.gradient_norm = std::numeric_limits<double>::infinity();
  failed.stop = Minimization_stop::no_descent;
  const std::size_t n = points.size();
  x = Eigen::VectorXd::Zero(Eigen::Index(2 * n));
  Distortion_problem fine;
  if(!make_distortion_problem(points, triangles, fine) || fine.border_loops.size() != 1) return failed;

  std::vector<char> referenced(n, 0);
  for(const auto& t : triangles)
    for(int c : t) referenced[std::size_t(c)] = 1;
  const std::size_t used = std::size_t(std::count(referenced.begin(), referenced.end(), 1));
  const std::size_t target = coarse_vertices > 0 ? coarse_vertices : std::max<std::size_t>(used / 16, 300);

  std::size_t iterations = 0;
  auto single_level = [&]() {
    Eigen::VectorXd y;
    if(!mean_value_start(points, triangles, fine, y)) return failed;
    x = y;
    Minimization_outcome out = optimize_level(fine, x, options);
    out.iterations += iterations;
    return out;
  };
  Progressive_mesh pm;
  if(!build_progressive_mesh(points, triangles, target, pm)) return failed;
  if(pm.splits.empty()) return single_level();

  // a level as its own problem: the active vertices in increasing input index
  Level_state L;
  L.faces_of.resize(n);
  L.active.assign(n, 0);
  for(const auto& t : pm.coarse_triangles) L.add_face(t);
  for(const auto& t : pm.coarse_triangles)
    for(int c : t)
      if(!L.active[std::size_t(c)]) {
        L.active[std::size_t(c)] = 1;
        ++L.active_count;
      }
  std::vector<char> on_border(n, 0);
  for(int v : fine.border_loops.front()) on_border[std::size_t(v)] = 1;
  std::vector<int> compact(n, -1);
  auto optimize_current = [&](const Minimization_options& o, bool start) {
    std::vector<std::array<double, 3>> level_points;
    std::vector<int> input_of;
    for(std::size_t i = 0; i < n; ++i)
      if(L.active[i]) {
        compact[i] = int(input_of.size());
        input_of.push_back(int(i));
        level_points.push_back(points[i]);
      }
    std::vector<std::array<int, 3>> level_triangles;
    level_triangles.reserve(L.triangles.size());
    for(const auto& t : L.triangles)
      level_triangles.push_back({compact[std::size_t(t[0])], compact[std::size_t(t[1])], compact[std::size_t(t[2])]});
    Distortion_problem P;
    if(!make_distortion_problem(level_points, level_triangles, P)) return false;
    Eigen::VectorXd y(Eigen::Index(2 * input_of.size()));
    if(start) {
      if(!mean_value_start(level_points, level_triangles, P, y)) return false;
    } else {
      for(std::size_t k = 0; k < input_of.size(); ++k) y.segment<2>(Eigen::Index(2 * k)) = x.segment<2>(2 * input_of[k]);
    }
    iterations += optimize_level(P, y, o).iterations;
    for(std::size_t k = 0; k < input_of.size(); ++k) x.segment<2>(2 * input_of[k]) = y.segment<2>(Eigen::Index(2 * k));
    return true;
  };

  Minimization_options coarse = options, loose = options;
  coarse.callback = nullptr;
  loose.callback = nullptr;
  loose.energy_tolerance = std::max(options.energy_tolerance, 1e-4);
  loose.maximum_iterations = std::min<std::size_t>(options.maximum_iterations, 50);
  if(!optimize_current(coarse, true)) return single_level();

  constexpr double growth = 2;
  std::size_t optimized = L.active_count;
  for(std::size_t k = pm.splits.size(); k-- > 0;) {
    const Vertex_split& s = pm.splits[k];
    if(!L.split_topology(s) || !place_split(energy, points, L, s.vertex, s.into, x)) return single_level();
    // a few local moves of the vertices whose faces changed, r and, inside, q: what a whole
    // level's optimization would do first, for a fraction of its cost
    relax_on_level(energy, points, L, s.vertex, 2, x);
    if(!on_border[std::size_t(s.into)]) relax_on_level(energy, points, L, s.into, 2, x);
    relax_on_level(energy, points, L, s.vertex, 2, x);
    // a level between: grown enough, and far enough from the finest
    if(double(L.active_count) >= growth * double(optimized) && double(used) >= 1.5 * double(L.active_count)) {
      optimize_current(loose, false);
      optimized = L.active_count;
    }
  }
  Minimization_outcome out = optimize_level(fine, x, options);
  out.iterations += iterations;
  return out;
}

} // namespace internal
} // namespace Mesh_parameterization
} // namespace CGAL

#endif // CGAL_MESH_PARAMETERIZATION_FREE_BORDER_INTERNAL_MULTIRESOLUTION_H
