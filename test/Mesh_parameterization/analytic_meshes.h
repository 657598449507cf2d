// Generated meshes with a known uv map, to test distortion metrics against closed forms
// (course §2.3): developable patches whose uv is the exact unrolling, hemisphere charts with
// known orthographic / stereographic distortion, and a developable strip with a non-convex border.
#ifndef MP_TEST_ANALYTIC_MESHES_H
#define MP_TEST_ANALYTIC_MESHES_H

#include "test_utils.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <map>
#include <numbers>
#include <stdexcept>
#include <tuple>
#include <utility>
#include <vector>

namespace mp_test {

// A mesh and a uv per vertex: uv[i] is the uv of vertex Mesh::Vertex_index(i).
struct Mesh_with_uv
{
  Mesh mesh;
  std::vector<Point_2> uv;
};

namespace analytic_internal {

// Adds a face and fails loudly: a silently dropped face would break the disk topology.
inline void add_face_or_throw(Mesh& m, int a, int b, int c)
{
  if(m.add_face(vertex_descriptor(a), vertex_descriptor(b), vertex_descriptor(c)) == Mesh::null_face())
    throw std::logic_error("analytic mesh: non-manifold face");
}

// The triangles of an (n0+1) x (n1+1) vertex grid, vertex (i, j) having index j * (n0 + 1) + i.
// Each quad is split into two with the diagonal alternating in a checkerboard pattern, so that no
// diagonal direction is privileged. Counterclockwise when (i, j) -> uv preserves orientation.
inline std::vector<std::array<int, 3>> grid_triangles(int n0, int n1)
{
  std::vector<std::array<int, 3>> tris;
  auto at = [n0](int i, int j) { return j * (n0 + 1) + i; };
  for(int j = 0; j < n1; ++j)
    for(int i = 0; i < n0; ++i) {
      const int a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1), d = at(i, j + 1);
      if((i + j) % 2 == 0) {
        tris.push_back({a, b, c});
        tris.push_back({a, c, d});
      } else {
        tris.push_back({a, b, d});
        tris.push_back({b, c, d});
      }
    }
  return tris;
}

inline void add_grid_faces(Mesh& m, int n0, int n1)
{
  for(const auto& t : grid_triangles(n0, n1)) add_face_or_throw(m, t[0], t[1], t[2]);
}

} // namespace analytic_internal

// (a) Developable patches. The vertices lie exactly on the smooth surface, but the mesh edges are
// chords, shorter than their images under the smooth unrolling (r t, z). The uv is therefore the
// exact unrolling of the *piecewise-linear* surface: every quad is a planar rectangle (cylinder)
// or trapezoid (cone), and the uv spacing along t uses the chord (cylinder) or the 3D angle
// between neighbouring rulings (cone). Edge lengths then agree with their uv lengths up to
// rounding, so all singular values are 1.

// Cylinder of radius `radius`: vertex (i, j) at t = angle * i / nu, z = height * j / nv, 3D point
// (r cos t, r sin t, z). uv = (i * c, z) with c = 2 r sin(dt / 2), the chord; c -> r dt as nu grows.
inline Mesh_with_uv make_cylinder_patch(int nu, int nv, double radius = 1.0, double angle = 2.0,
                                        double height = 1.5)
{
  Mesh_with_uv out;
  const double dt = angle / nu;
  const double chord = 2 * radius * std::sin(dt / 2);
  for(int j = 0; j <= nv; ++j)
    for(int i = 0; i <= nu; ++i) {
      const double t = dt * i, z = height * j / nv;
      out.mesh.add_vertex(Point_3(radius * std::cos(t), radius * std::sin(t), z));
      out.uv.push_back(Point_2(chord * i, z));
    }
  analytic_internal::add_grid_faces(out.mesh, nu, nv);
  return out;
}

// Cone of half-opening `half_angle` with apex at the origin (apex not included): vertex (i, j) at
// slant distance s = s0 + (s1 - s0) i / nr and azimuth t = span * j / nt, 3D point
// (s sin a cos t, s sin a sin t, s cos a). uv in polar form (s, j * phi), phi the angle between
// two neighbouring rulings, phi = 2 asin(sin a sin(dt / 2)) (-> dt sin a as nt grows).
inline Mesh_with_uv make_cone_patch(int nr, int nt, double half_angle = 0.5, double s0 = 0.5,
                                    double s1 = 2.0, double span = 2.5)
{
  Mesh_with_uv out;
  const double dt = span / nt;
  const double sa = std::sin(half_angle), ca = std::cos(half_angle);
  const double phi = 2 * std::asin(sa * std::sin(dt / 2));
  for(int j = 0; j <= nt; ++j)
    for(int i = 0; i <= nr; ++i) {
      const double s = s0 + (s1 - s0) * i / nr, t = dt * j, w = phi * j;
      out.mesh.add_vertex(Point_3(s * sa * std::cos(t), s * sa * std::sin(t), s * ca));
      out.uv.push_back(Point_2(s * std::cos(w), s * std::sin(w)));
    }
  // (i, j) = (radial, angular): orientation-preserving in the uv plane
  analytic_internal::add_grid_faces(out.mesh, nr, nt);
  return out;
}

// (b) The unit hemisphere over a uv disk of radius r_max < 1 (course §2.3 examples 4 and 5).
// The uv triangulation is the ring layout of make_planar_disk (ring k has 6k vertices) scaled by
// r_max; the 3D points are the images of the uv under the chart, so the closed-form distortion
// of the chart is sampled at the vertices (not exact per triangle).
namespace analytic_internal {

template <typename Chart>
Mesh_with_uv make_hemisphere(int rings, double r_max, Chart chart)
{
  Mesh_with_uv out;
  out.mesh = make_planar_disk(rings);
  out.uv.resize(out.mesh.number_of_vertices());
  for(vertex_descriptor v : out.mesh.vertices()) {
    const Point_3& p = out.mesh.point(v);
    const double u = r_max * p.x(), w = r_max * p.y();
    out.uv[v.idx()] = Point_2(u, w);
    out.mesh.point(v) = chart(u, w);
  }
  return out;
}

} // namespace analytic_internal

// Orthographic projection (example 4): 3D = (u, v, sqrt(1 - u^2 - v^2)).
inline Mesh_with_uv make_hemisphere_orthographic(int rings, double r_max = 0.8)
{
  return analytic_internal::make_hemisphere(rings, r_max, [](double u, double v) {
    return Point_3(u, v, std::sqrt(std::max(0., 1 - u * u - v * v)));
  });
}

// Inverse stereographic projection from the south pole (example 5), conformal:
// 3D = (2u d, 2v d, (1 - u^2 - v^2) d), d = 1 / (1 + u^2 + v^2).
inline Mesh_with_uv make_hemisphere_stereographic(int rings, double r_max = 0.8)
{
  return analytic_internal::make_hemisphere(rings, r_max, [](double u, double v) {
    const double d = 1 / (1 + u * u + v * v);
    return Point_3(2 * u * d, 2 * v * d, (1 - u * u - v * v) * d);
  });
}

// (c) A developable strip with a far-from-convex border. In the plane: a strip of width 0.3
// around the Archimedean spiral rho = 1 + 0.16 theta over 1.75 turns (gap between turns
// 2 pi 0.16 ~ 1.0, so the strip cannot overlap itself), sampled evenly in (approximate) arc
// length, each quad split into two triangles (checkerboard diagonals). Then bent around an axis
// parallel to y onto a cylinder of radius R = 8.
//
// Mapping each vertex with x' = R sin(x / R), z = R (1 - cos(x / R)) would not be exact: a chord
// across the bend is shorter than its uv length, and the bent triangles would no longer fit
// together flat. Instead the strip is folded along lines x = X_f, about every 0.45: between two
// folds the map is a rigid motion, the slab centred at x being turned by x / R, i.e. the strip is
// wrapped on a polygonal cylinder approximating the one of radius R. Faces must not straddle a
// fold, so
//  - the folds are placed where they pass far (in x) from the vertices of the triangles they
//    cross, and the vertices still close to a fold (less than 0.3 of the smallest altitude of
//    their triangles) are moved sideways onto it, which flips or flattens no triangle;
//  - the triangles crossing a fold are cut along it (new vertices where a fold crosses an edge)
//    and each convex piece is triangulated.
// Every face is then flat within one slab and uv is the exact unrolling of the 3D mesh. The uv
// is the planar spiral up to those small moves, and the vertex count exceeds
// (segments_along + 1) * (segments_across + 1).
inline Mesh_with_uv make_spiral_strip(int segments_along = 200, int segments_across = 3)
{
  const double rho0 = 1.0, pitch = 0.16, turns = 1.75, width = 0.3, R = 8.0, fold_spacing = 0.45;
  const double snap = 0.3; // < 1/2: a triangle's x-extent is at least its smallest altitude
  const double theta_max = 2 * M_PI * turns;
  // arc length of rho0 + pitch theta is ~ rho0 theta + pitch theta^2 / 2 (up to O(pitch^2))
  const double length = rho0 * theta_max + pitch * theta_max * theta_max / 2;
  const int na = segments_along, nc = segments_across;

  // planar grid: (i, k), i along the spiral, k across from the outer side (k = 0) inwards, which
  // makes (i, k) -> xy orientation-preserving
  std::vector<Point_2> uv;
  for(int k = 0; k <= nc; ++k)
    for(int i = 0; i <= na; ++i) {
      const double s = length * i / na;
      const double theta = (std::sqrt(rho0 * rho0 + 2 * pitch * s) - rho0) / pitch;
      const double r = rho0 + pitch * theta + width * (0.5 - double(k) / nc);
      uv.push_back(Point_2(r * std::cos(theta), r * std::sin(theta)));
    }
  const std::vector<std::array<int, 3>> tris = analytic_internal::grid_triangles(na, nc);
  const int n_corners = int(uv.size());
  auto longest_edge = [&](const std::array<int, 3>& t) {
    const Point_2 &p = uv[t[0]], &q = uv[t[1]], &r = uv[t[2]];
    return std::sqrt(std::max(
      {CGAL::squared_distance(p, q), CGAL::squared_distance(q, r), CGAL::squared_distance(r, p)}));
  };
  // per vertex, the smallest altitude of its triangles: moving it by less keeps them positive
  std::vector<double> altitude(std::size_t(n_corners), 1e300);
  for(const auto& t : tris) {
    const double h = 2 * std::abs(CGAL::area(uv[t[0]], uv[t[1]], uv[t[2]])) / longest_edge(t);
    for(int v : t) altitude[std::size_t(v)] = std::min(altitude[std::size_t(v)], h);
  }

  // fold positions: one in each window of width fold_spacing / 2 around
  // x_min + fold_spacing (f + 1/2), maximizing the smallest distance in x from the fold to a
  // vertex of a triangle it crosses, relative to that triangle's longest edge
  auto cut_score = [&](double x) {
    double score = 1e300;
    for(const auto& t : tris) {
      const double x0 = std::min({uv[t[0]].x(), uv[t[1]].x(), uv[t[2]].x()});
      const double x1 = std::max({uv[t[0]].x(), uv[t[1]].x(), uv[t[2]].x()});
      if(x < x0 || x > x1) continue;
      score = std::min(score, std::min(x - x0, x1 - x) / longest_edge(t));
      for(int v : t) score = std::min(score, std::abs(uv[v].x() - x) / longest_edge(t));
    }
    return score;
  };
  double x_min = uv[0].x(), x_max = uv[0].x();
  for(const Point_2& p : uv) {
    x_min = std::min(x_min, p.x());
    x_max = std::max(x_max, p.x());
  }
  std::vector<double> folds;
  for(double target = x_min + fold_spacing / 2; target < x_max - fold_spacing / 4;
      target += fold_spacing) {
    const int samples = 128;
    double best = target, best_score = -1;
    for(int k = 0; k <= samples; ++k) {
      const double x = target + fold_spacing / 2 * (double(k) / samples - 0.5);
      const double score = cut_score(x);
      if(score > best_score) {
        best_score = score;
        best = x;
      }
    }
    folds.push_back(best);
  }
  const int nf = int(folds.size());

  // position of a vertex along x, in a single integer: 2 s strictly inside slab s (between
  // folds s - 1 and s), 2 f + 1 exactly on fold f
  std::vector<int> pos;
  for(int v = 0; v < n_corners; ++v) {
    const double x = uv[v].x();
    const int s = int(std::upper_bound(folds.begin(), folds.end(), x) - folds.begin());
    int p = 2 * s;
    for(int f : {s - 1, s})
      if(f >= 0 && f < nf && std::abs(x - folds[f]) < snap * altitude[std::size_t(v)]) {
        uv[v] = Point_2(folds[f], uv[v].y());
        p = 2 * f + 1;
      }
    pos.push_back(p);
  }

  // a vertex where fold f crosses edge (a, b), shared by both faces of the edge
  std::map<std::tuple<int, int, int>, int> crossing;
  auto crossing_vertex = [&](int a, int b, int f) {
    if(a > b) std::swap(a, b);
    auto [it, inserted] = crossing.emplace(std::make_tuple(a, b, f), int(uv.size()));
    if(inserted) {
      const double t = (folds[f] - uv[a].x()) / (uv[b].x() - uv[a].x());
      uv.push_back(Point_2(folds[f], uv[a].y() + t * (uv[b].y() - uv[a].y())));
      pos.push_back(2 * f + 1);
    }
    return it->second;
  };

  // cut each triangle into its slab pieces: the piece in slab s is the part of the boundary cycle
  // (corners and fold crossings, in order) in the closed slab, a strictly convex polygon
  std::vector<std::array<int, 3>> faces;
  auto quality = [&](int a, int b, int c) { // area / sum of squared edges, to choose a fan
    const Point_2 &p = uv[a], &q = uv[b], &r = uv[c];
    return CGAL::area(p, q, r) /
           (CGAL::squared_distance(p, q) + CGAL::squared_distance(q, r) + CGAL::squared_distance(r, p));
  };
  for(const auto& t : tris) {
    std::vector<int> cycle;
    for(int e = 0; e < 3; ++e) {
      const int a = t[e], b = t[(e + 1) % 3];
      cycle.push_back(a);
      if(pos[a] < pos[b])
        for(int f = 0; f < nf; ++f) {
          if(pos[a] < 2 * f + 1 && 2 * f + 1 < pos[b]) cycle.push_back(crossing_vertex(a, b, f));
        }
      else
        for(int f = nf - 1; f >= 0; --f)
          if(pos[b] < 2 * f + 1 && 2 * f + 1 < pos[a]) cycle.push_back(crossing_vertex(a, b, f));
    }
    if(cycle.size() == 3) { // in one slab, maybe touching a fold
      faces.push_back(t);
      continue;
    }
    const int pmin = std::min({pos[t[0]], pos[t[1]], pos[t[2]]});
    const int pmax = std::max({pos[t[0]], pos[t[1]], pos[t[2]]});
    for(int s = (pmin + 1) / 2; 2 * s <= pmax; ++s) {
      std::vector<int> piece;
      for(int v : cycle)
        if(std::abs(pos[v] - 2 * s) <= 1) piece.push_back(v);
      const int n = int(piece.size());
      int best_apex = 0;
      double best_q = -1e300;
      for(int a = 0; a < n; ++a) {
        double q = 1e300;
        for(int j = 1; j + 1 < n; ++j)
          q = std::min(q, quality(piece[a], piece[(a + j) % n], piece[(a + j + 1) % n]));
        if(q > best_q) {
          best_q = q;
          best_apex = a;
        }
      }
      for(int j = 1; j + 1 < n; ++j)
        faces.push_back(
          {piece[best_apex], piece[(best_apex + j) % n], piece[(best_apex + j + 1) % n]});
    }
  }

  // the fold map in the (x', z) plane: slab s has direction turned by (its centre) / R, fold f
  // maps to fold_x[f], fold_z[f], the first fold lying on the cylinder of radius R
  std::vector<double> dir_x(std::size_t(nf) + 1, 0.), dir_z(std::size_t(nf) + 1, 0.);
  for(int s = 0; s <= nf; ++s) {
    const double left = s > 0 ? folds[s - 1] : folds[0] - fold_spacing;
    const double right = s < nf ? folds[s] : folds[nf - 1] + fold_spacing;
    dir_x[s] = std::cos((left + right) / 2 / R);
    dir_z[s] = std::sin((left + right) / 2 / R);
  }
  std::vector<double> fold_x(std::size_t(nf), 0.), fold_z(std::size_t(nf), 0.);
  fold_x[0] = R * std::sin(folds[0] / R);
  fold_z[0] = R * (1 - std::cos(folds[0] / R));
  for(int f = 1; f < nf; ++f) {
    fold_x[f] = fold_x[f - 1] + (folds[f] - folds[f - 1]) * dir_x[f];
    fold_z[f] = fold_z[f - 1] + (folds[f] - folds[f - 1]) * dir_z[f];
  }

  Mesh_with_uv out;
  for(std::size_t v = 0; v < uv.size(); ++v) {
    const double x = uv[v].x(), y = uv[v].y();
    if(pos[v] % 2 == 1) {
      const int f = pos[v] / 2;
      out.mesh.add_vertex(Point_3(fold_x[f], y, fold_z[f]));
    } else {
      const int s = pos[v] / 2;
      const int anchor = s > 0 ? s - 1 : 0; // slab 0 is measured from its right fold
      const double d = x - folds[anchor];
      out.mesh.add_vertex(Point_3(fold_x[anchor] + d * dir_x[s], y, fold_z[anchor] + d * dir_z[s]));
    }
  }
  for(const auto& f : faces) analytic_internal::add_face_or_throw(out.mesh, f[0], f[1], f[2]);
  out.uv = std::move(uv);
  return out;
}

// The surface of the cube [0, n]^3, each side an n x n grid of squares cut in two triangles,
// shifted by `offset` along x.
inline Mesh make_grid_cube(int n, double offset = 0, Mesh m = Mesh())
{
  std::map<std::array<int, 3>, vertex_descriptor> vertex;
  auto at = [&](std::array<int, 3> p) {
    auto it = vertex.find(p);
    if(it == vertex.end()) it = vertex.emplace(p, m.add_vertex(Point_3(p[0] + offset, p[1], p[2]))).first;
    return it->second;
  };
  for(int a = 0; a < 3; ++a) {
    const int b = (a + 1) % 3, c = (a + 2) % 3; // e_b x e_c = e_a
    for(int side : {0, n})
      for(int i = 0; i < n; ++i)
        for(int j = 0; j < n; ++j) {
          auto corner = [&](int di, int dj) {
            std::array<int, 3> p{};
            p[a] = side;
            p[b] = i + di;
            p[c] = j + dj;
            return at(p);
          };
          const auto p00 = corner(0, 0), p10 = corner(1, 0), p11 = corner(1, 1), p01 = corner(0, 1);
          if(side == n) {
            m.add_face(p00, p10, p11);
            m.add_face(p00, p11, p01);
          } else {
            m.add_face(p00, p11, p10);
            m.add_face(p00, p01, p11);
          }
        }
  }
  return m;
}

// The eight corners of make_grid_cube(n), each with the cone angle 3 pi / 2 of the cube's net.
inline std::vector<std::pair<vertex_descriptor, double>> grid_cube_corner_cones(const Mesh& m, int n)
{
  std::vector<std::pair<vertex_descriptor, double>> cones;
  for(auto v : vertices(m)) {
    const auto& p = m.point(v);
    auto end = [&](double x) { return x == 0 || x == n; };
    if(end(p.x()) && end(p.y()) && end(p.z())) cones.emplace_back(v, 1.5 * std::numbers::pi);
  }
  return cones;
}

// A subdivided icosahedron, its vertices projected on the unit sphere: 20 * 4^levels faces.
inline Mesh icosphere(int levels)
{
  const double t = (1 + std::sqrt(5.)) / 2;
  std::vector<std::array<double, 3>> p = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                                          {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  std::vector<std::array<int, 3>> f = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                                       {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                       {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                                       {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  for(int l = 0; l < levels; ++l) {
    std::map<std::pair<int, int>, int> middle;
    auto mid = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      if(auto it = middle.find(key); it != middle.end()) return it->second;
      p.push_back({(p[std::size_t(a)][0] + p[std::size_t(b)][0]) / 2, (p[std::size_t(a)][1] + p[std::size_t(b)][1]) / 2,
                   (p[std::size_t(a)][2] + p[std::size_t(b)][2]) / 2});
      return middle[key] = int(p.size()) - 1;
    };
    std::vector<std::array<int, 3>> g;
    for(const auto& c : f) {
      const int a = mid(c[0], c[1]), b = mid(c[1], c[2]), d = mid(c[2], c[0]);
      g.push_back({c[0], a, d});
      g.push_back({c[1], b, a});
      g.push_back({c[2], d, b});
      g.push_back({a, b, d});
    }
    f = g;
  }
  Mesh mesh;
  std::vector<vertex_descriptor> v;
  for(const auto& q : p) {
    const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2]);
    v.push_back(mesh.add_vertex(Point_3(q[0] / n, q[1] / n, q[2] / n)));
  }
  for(const auto& c : f) mesh.add_face(v[std::size_t(c[0])], v[std::size_t(c[1])], v[std::size_t(c[2])]);
  return mesh;
}

} // namespace mp_test

#endif
