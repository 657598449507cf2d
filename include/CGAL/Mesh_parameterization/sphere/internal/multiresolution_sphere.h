// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_SPHERE_INTERNAL_MULTIRESOLUTION_SPHERE_H
#define CGAL_MESH_PARAMETERIZATION_SPHERE_INTERNAL_MULTIRESOLUTION_SPHERE_H

// The machinery of multiresolution_spherical_map(): a closed triangulation stored as the
// counterclockwise one-ring of every vertex, its coarsening by half-edge collapses down to a
// tetrahedron and the reverse vertex splits, the spherical kernel of a one-ring, and the L2
// stretch of the faces around a vertex (Sander et al. 2001), minimized inside that kernel.

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Mesh_parameterization {
namespace internal {

// The one-rings of a closed oriented triangulation: ring[v] lists the neighbours of v
// counterclockwise, so that the faces around v are (v, ring[v][k], ring[v][k+1]).
struct Ring_mesh
{
  std::vector<std::vector<int>> ring;

  // false when a vertex's faces do not form one cycle (not a closed manifold)
  bool build(std::size_t n, const std::vector<std::array<int, 3>>& faces)
  {
    std::vector<std::vector<std::pair<int, int>>> wedges(n); // (b, c) of face (v, b, c)
    for(const auto& t : faces)
      for(int k = 0; k < 3; ++k)
        wedges[std::size_t(t[std::size_t(k)])].emplace_back(t[std::size_t((k + 1) % 3)], t[std::size_t((k + 2) % 3)]);
    ring.assign(n, {});
    for(std::size_t v = 0; v < n; ++v) {
      auto& w = wedges[v];
      if(w.size() < 3) return false;
      std::vector<int>& r = ring[v];
      r.reserve(w.size());
      int next = w.front().first;
      for(std::size_t k = 0; k < w.size(); ++k) {
        auto it = std::find_if(w.begin(), w.end(), [&](const auto& p) { return p.first == next; });
        if(it == w.end()) return false;
        r.push_back(next);
        next = it->second;
      }
      if(next != r.front()) return false;
    }
    return true;
  }

  static std::size_t position(const std::vector<int>& r, int v)
  {
    return std::size_t(std::find(r.begin(), r.end(), v) - r.begin());
  }
};

// One half-edge collapse v -> u, with the ring of v at that time, starting at u.
struct Collapse_record
{
  int v;
  std::size_t first; // in the flat buffer of rings
  std::size_t size;
};

// The collapses, in order, and the rings of the removed vertices.
struct Collapse_sequence
{
  std::vector<Collapse_record> records;
  std::vector<int> rings;
  std::vector<std::size_t> round_ends; // records.size() at the end of each round
};

// Collapses `v` into `u`, a neighbour of `v`, when the link condition holds (the common
// neighbours of u and v are the two apexes of the edge) and the apexes keep three neighbours;
// `stamp` and `mark` are scratch space of the size of the mesh.
inline bool collapse(Ring_mesh& m, int v, int u, Collapse_sequence& seq, std::vector<int>& mark, int stamp)
{
  std::vector<int>& rv = m.ring[std::size_t(v)];
  const std::size_t d = rv.size(), pu = Ring_mesh::position(rv, u);
  if(pu == d) return false;
  const int a = rv[(pu + 1) % d], b = rv[(pu + d - 1) % d];
  if(m.ring[std::size_t(a)].size() <= 3 || m.ring[std::size_t(b)].size() <= 3) return false;
  for(int w : m.ring[std::size_t(u)]) mark[std::size_t(w)] = stamp;
  for(std::size_t k = 2; k + 1 < d; ++k)
    if(mark[std::size_t(rv[(pu + k) % d])] == stamp) return false;
  // the ring of v from u: u, a, r1 ... rk, b
  const std::size_t first = seq.rings.size();
  for(std::size_t k = 0; k < d; ++k) seq.rings.push_back(rv[(pu + k) % d]);
  seq.records.push_back({v, first, d});
  const int* r = seq.rings.data() + first;
  std::vector<int>& ru = m.ring[std::size_t(u)];
  const std::size_t pv = Ring_mesh::position(ru, v);
  ru.erase(ru.begin() + std::ptrdiff_t(pv));
  ru.insert(ru.begin() + std::ptrdiff_t(pv), r + 2, r + d - 1);
  for(int w : {a, b}) {
    std::vector<int>& rw = m.ring[std::size_t(w)];
    rw.erase(rw.begin() + std::ptrdiff_t(Ring_mesh::position(rw, v)));
  }
  for(std::size_t k = 2; k + 1 < d; ++k) {
    std::vector<int>& rw = m.ring[std::size_t(r[k])];
    rw[Ring_mesh::position(rw, v)] = u;
  }
  rv.clear();
  return true;
}

// Undoes the collapse `c`, the last one not yet undone.
inline void split(Ring_mesh& m, const Collapse_sequence& seq, const Collapse_record& c)
{
  const int* r = seq.rings.data() + c.first;
  const std::size_t d = c.size;
  const int u = r[0], a = r[1], b = r[d - 1], v = c.v;
  std::vector<int>& ru = m.ring[std::size_t(u)];
  const std::size_t n = ru.size(), pa = Ring_mesh::position(ru, a);
  // in the ring of u, the k = d - 3 vertices after a are r1 ... rk: they become v
  std::vector<int> rotated;
  rotated.reserve(n - (d - 3) + 1);
  for(std::size_t k = 0; k < n; ++k) {
    const std::size_t j = (pa + k) % n;
    if(k >= 1 && k <= d - 3) continue;
    rotated.push_back(ru[j]);
    if(k == 0) rotated.push_back(v);
  }
  ru = std::move(rotated);
  {
    std::vector<int>& ra = m.ring[std::size_t(a)];
    ra.insert(ra.begin() + std::ptrdiff_t(Ring_mesh::position(ra, u)), v);
    std::vector<int>& rb = m.ring[std::size_t(b)];
    rb.insert(rb.begin() + std::ptrdiff_t(Ring_mesh::position(rb, u) + 1), v);
  }
  for(std::size_t k = 2; k + 1 < d; ++k) {
    std::vector<int>& rw = m.ring[std::size_t(r[k])];
    rw[Ring_mesh::position(rw, u)] = v;
  }
  m.ring[std::size_t(v)].assign(r, r + d);
}

// The stretch of the faces around one vertex as a function of its point x on the sphere: for
// the face (x, q_k, q_{k+1}) whose 3D triangle has area A and the chord triangle on the sphere
// area A' (taken as det(x, q_k, q_{k+1}) / 2, the chord area times the distance of its plane
// from the centre: the same for small faces, and vanishing when a large face's plane reaches the
// centre, where its orientation flips while its chord area does not vanish), the L2 stretch of the map from the chord triangle to the 3D one, times A,
// \f$A (\Gamma^2 + \gamma^2) / 2 = A \|J\|_F^2 / (2 s^2)\f$ with \f$J\f$ the map from 3D to the
// sphere and \f$s = A'/A\f$, that is \f$A / (8 A'^2) \sum_c d_c \|e_c\|^2\f$, \f$d_c\f$ the dot
// product of the two 3D edges at corner c and \f$e_c\f$ the opposite edge on the sphere; the 3D
// triangle is blended with an equilateral one (see set()).
struct Vertex_stretch
{
  struct Face
  {
    int j, k;         // the other two corners
    double area;      // 3D area
    double d0, d1, d2; // 3D dot products at the corners x, q_j, q_k
  };
  std::vector<Face> faces;
  std::vector<Eigen::Vector3d> normals; // q_j x q_k: the kernel is normals[k] . x > 0
  double regularization = 0.1;

  template <typename P3>
  void set(int i, const std::vector<int>& ring, const P3& p, const std::vector<Eigen::Vector3d>& x)
  {
    set_geometry(i, ring, p);
    set_normals(x);
  }

  // the kernel of the ring at the current points
  void set_normals(const std::vector<Eigen::Vector3d>& x)
  {
    normals.resize(faces.size());
    for(std::size_t k = 0; k < faces.size(); ++k)
      normals[k] = x[std::size_t(faces[k].j)].cross(x[std::size_t(faces[k].k)]);
  }

  // the 3D data of the faces around i
  template <typename P3>
  void set_geometry(int i, const std::vector<int>& ring, const P3& p)
  {
    const std::size_t d = ring.size();
    faces.resize(d);
    for(std::size_t k = 0; k < d; ++k) {
      const int j = ring[k], l = ring[(k + 1) % d];
      const Eigen::Vector3d e1 = p[std::size_t(j)] - p[std::size_t(i)], e2 = p[std::size_t(l)] - p[std::size_t(i)];
      const Eigen::Vector3d e3 = p[std::size_t(l)] - p[std::size_t(j)];
      // blended with an equilateral triangle of the same mean squared edge length: the faces of
      // the coarse levels may be needles or flat in 3D, and a face of zero 3D area would have no
      // stretch, so nothing would keep its image from collapsing
      const double sq = regularization * (e1.squaredNorm() + e2.squaredNorm() + e3.squaredNorm()) / 3;
      faces[k] = {j, l, 0.5 * e1.cross(e2).norm() + std::sqrt(3.) / 4 * sq, e1.dot(e2) + sq / 2,
                  -e1.dot(e3) + sq / 2, e2.dot(e3) + sq / 2};
    }
  }

  // +infinity outside the kernel
  double energy(const Eigen::Vector3d& y, const std::vector<Eigen::Vector3d>& x) const
  {
    double e = 0;
    for(std::size_t k = 0; k < faces.size(); ++k) {
      const double det = normals[k].dot(y);
      if(!(det > 0)) return std::numeric_limits<double>::infinity();
      const Face& f = faces[k];
      const Eigen::Vector3d& qj = x[std::size_t(f.j)];
      const Eigen::Vector3d& qk = x[std::size_t(f.k)];
      const double a2 = 0.25 * det * det;
      e += f.area / (8 * a2) * (f.d0 * (qk - qj).squaredNorm() + f.d1 * (qk - y).squaredNorm() + f.d2 * (qj - y).squaredNorm());
    }
    return e;
  }

  // the largest t of [0, 1] such that y + t (c - y) is in the kernel, y inside it
  double reach(const Eigen::Vector3d& y, const Eigen::Vector3d& c) const
  {
    double t = std::numeric_limits<double>::infinity();
    for(const auto& nk : normals) {
      const double a = nk.dot(y), b = nk.dot(c - y);
      if(b < 0) t = std::min(t, a / -b);
    }
    return t;
  }

  bool inside(const Eigen::Vector3d& y) const
  {
    for(const auto& nk : normals)
      if(!(nk.dot(y) > 1e-15 * nk.norm())) return false;
    return true;
  }
};

// One step of descent of the stretch of vertex i from its point y (inside its kernel): a
// diagonal Newton step from central differences in the tangent plane, bounded by the kernel and
// halved until the energy decreases. Returns whether the point moved.
inline bool stretch_step(const Vertex_stretch& s, Eigen::Vector3d& y, const std::vector<Eigen::Vector3d>& x)
{
  double length = 0;
  for(const auto& f : s.faces) length += (x[std::size_t(f.j)] - y).norm();
  length /= double(s.faces.size());
  const double e0 = s.energy(y, x);
  if(!std::isfinite(e0) || !(length > 0)) return false;
  const Eigen::Vector3d a = std::abs(y[0]) < 0.9 ? Eigen::Vector3d(1, 0, 0) : Eigen::Vector3d(0, 1, 0);
  const Eigen::Vector3d t1 = y.cross(a).normalized(), t2 = y.cross(t1);
  double h = 1e-3 * length;
  double g[2], H[2];
  for(int attempt = 0;; ++attempt) {
    bool finite = true;
    for(int k = 0; k < 2 && finite; ++k) {
      const Eigen::Vector3d& t = k == 0 ? t1 : t2;
      const double ep = s.energy((y + h * t).normalized(), x), em = s.energy((y - h * t).normalized(), x);
      finite = std::isfinite(ep) && std::isfinite(em);
      g[k] = (ep - em) / (2 * h);
      H[k] = (ep + em - 2 * e0) / (h * h);
    }
    if(finite) break;
    if(attempt == 20) return false;
    h /= 4;
  }
  const double gn = std::sqrt(g[0] * g[0] + g[1] * g[1]);
  if(!(gn > 0)) return false;
  double step[2];
  for(int k = 0; k < 2; ++k) step[k] = H[k] > 0 ? -g[k] / H[k] : -g[k] / gn * 0.25 * length;
  const double sn = std::sqrt(step[0] * step[0] + step[1] * step[1]), cap = 0.5 * length;
  if(sn > cap) step[0] *= cap / sn, step[1] *= cap / sn;
  // the Newton step, else the mean of the ring: the latter pulls a vertex off a thin kernel
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for(const auto& f : s.faces) mean += x[std::size_t(f.j)];
  for(const Eigen::Vector3d& c : {Eigen::Vector3d(y + step[0] * t1 + step[1] * t2), mean.normalized()}) {
    double t = std::min(1., 0.8 * s.reach(y, c));
    for(int k = 0; k < 30; ++k, t /= 2) {
      const Eigen::Vector3d z = (y + t * (c - y)).normalized();
      if(s.inside(z) && s.energy(z, x) < e0) {
        y = z;
        return true;
      }
    }
  }
  return false;
}

// A point strictly inside the kernel of `ring`, the ring of the vertex split off its first
// vertex u: the kernel contains points near u (the fan of u over the ring was valid), in the
// wedge of the bisector of the ring's angle at u (or its opposite, at a reflex angle), or in the
// faces of that fan; along each of these directions from u, the point of the largest smallest
// distance to the planes of the ring's edges (until it decreases), the best of all.
inline bool kernel_point_near(const Vertex_stretch& s, const int* ring, std::size_t d,
                              const std::vector<Eigen::Vector3d>& x, Eigen::Vector3d& out)
{
  const Eigen::Vector3d& u = x[std::size_t(ring[0])];
  const Eigen::Vector3d& a = x[std::size_t(ring[1])];
  const Eigen::Vector3d& b = x[std::size_t(ring[d - 1])];
  std::vector<Eigen::Vector3d> unit(s.normals.size());
  for(std::size_t k = 0; k < unit.size(); ++k) {
    const double n = s.normals[k].norm();
    if(!(n > 0)) return false;
    unit[k] = s.normals[k] / n;
  }
  auto score = [&](const Eigen::Vector3d& y) {
    double m = std::numeric_limits<double>::infinity();
    for(const auto& nk : unit) m = std::min(m, nk.dot(y));
    return m;
  };
  const Eigen::Vector3d ta = (a - a.dot(u) * u).normalized(), tb = (b - b.dot(u) * u).normalized();
  Eigen::Vector3d bisector = ta + tb;
  if(!(bisector.norm() > 1e-8)) bisector = u.cross(ta);
  bisector.normalize();
  std::vector<Eigen::Vector3d> directions = {bisector, -bisector};
  for(std::size_t k = 1; k + 1 < d; ++k) {
    const Eigen::Vector3d c = x[std::size_t(ring[k])] + x[std::size_t(ring[k + 1])] + u;
    directions.push_back((c / 3 - u).normalized());
  }
  const double length = std::min((a - u).norm(), (b - u).norm());
  double best = 0;
  for(const Eigen::Vector3d& dir : directions) {
    double eps = length, last = -std::numeric_limits<double>::infinity();
    bool rising = false;
    for(int k = 0; k < 60; ++k, eps /= 2) {
      const Eigen::Vector3d y = (u + eps * dir).normalized();
      const double sc = score(y);
      if(sc > best && s.inside(y)) {
        best = sc;
        out = y;
      }
      if(sc > 0 && sc < last && rising) break; // past the best point of this direction
      rising = rising || sc > 0;
      last = sc;
    }
  }
  return best > 0;
}

} // namespace internal
} // namespace Mesh_parameterization
} // namespace CGAL

#endif
