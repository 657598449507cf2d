// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_SEGMENTATION_INTERNAL_BOUNDED_DISTORTION_GROWER_H
#define CGAL_MESH_PARAMETERIZATION_SEGMENTATION_INTERNAL_BOUNDED_DISTORTION_GROWER_H

// The chart growth of bounded_distortion_charts() (Sorkine, Cohen-Or, Goldenthal & Lischinski
// 2002), on an indexed copy of the mesh so that it is compiled once whatever the mesh type.
//
// A chart is a set of faces with one uv per vertex. It starts as one face laid flat, and grows
// by two operations that keep it a topological disk:
// - a vertex addition: a vertex v not in the chart, with a run of consecutive faces around it
//   (each face's edge opposite v is a border edge of the chart, each face shares an edge at v
//   with the next one); the run is open (a full ring would close the disk into a sphere), and
//   the faces of v that are candidates but not in the chosen run are left out (they would pinch
//   the chart at v);
// - a notch: a face whose three vertices are in the chart and two of whose edges are on its
//   border (the vertex between them becomes interior).
// Either is taken only if every new face is counterclockwise (exact orientation), its distortion
// is at most the bound, its uv triangle does not overlap a face of the chart (exact test against
// the chart's faces near it, found in a uniform grid), and the new border edges do not cross or
// touch the chart's border: the chart's map stays a bijection onto a simple polygon.
//
// The vertices on the front are processed by a priority queue: most new faces first (the vertex
// with most placed neighbours), the smallest distortion next. A vertex's plan (its run and its
// position, which minimizes the largest distortion of the run's faces by Nelder-Mead from the
// best isometric placement) is recomputed whenever a face next to one of its candidate faces
// joins the chart; stale entries are skipped.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Mesh_parameterization/internal/uv_triangle_tests.h>
#include <CGAL/Mesh_parameterization/metrics/face_jacobian.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <queue>
#include <tuple>
#include <unordered_map>
#include <vector>

namespace CGAL {
namespace Mesh_parameterization {
namespace internal {

// The distortion of Sorkine et al. 2002 from a face's Jacobian: max(sigma1, 1/sigma2), infinite
// for a flipped or degenerate uv face.
inline double sorkine_distortion_of(const Face_jacobian& fj)
{
  if(!(fj.area > 0) || !(fj.uv_area > 0) || !(fj.sigma2 > 0)) return std::numeric_limits<double>::infinity();
  return std::max(fj.sigma1, 1. / fj.sigma2);
}

// A triangle mesh by indices: corners counterclockwise, across[f][i] the face across the edge
// (tri[f][i], tri[f][i+1]) or -1 on the border.
struct Indexed_triangles
{
  std::vector<std::array<double, 3>> point;
  std::vector<std::array<std::uint32_t, 3>> tri;
  std::vector<std::array<std::int64_t, 3>> across;
  std::vector<std::uint32_t> first_face; // CSR: the faces of vertex v are faces_of[first_face[v] .. first_face[v + 1])
  std::vector<std::uint32_t> faces_of;

  void finish()
  {
    first_face.assign(point.size() + 1, 0);
    for(const auto& t : tri)
      for(std::uint32_t v : t) ++first_face[v + 1];
    for(std::size_t v = 0; v < point.size(); ++v) first_face[v + 1] += first_face[v];
    faces_of.resize(first_face.back());
    std::vector<std::uint32_t> fill(first_face.begin(), first_face.end() - 1);
    for(std::uint32_t f = 0; f < tri.size(); ++f)
      for(std::uint32_t v : tri[f]) faces_of[fill[v]++] = f;
  }
};

class Bounded_distortion_grower
{
public:
  using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;

  Bounded_distortion_grower(const Indexed_triangles& m, double bound)
    : m_(m), bound_(bound), predicates_(Kernel()), chart_of_(m.tri.size(), -1), placed_in_(m.point.size(), -1),
      pos_(m.point.size(), Uv{0, 0}), version_(m.point.size(), 0), plans_(m.point.size()), seen_(m.tri.size(), 0),
      frame_(m.tri.size(), {0, 0, 0})
  {
    // each face's corners in its own orthonormal frame, as face_jacobian() computes them
    for(std::size_t f = 0; f < m.tri.size(); ++f) {
      const auto& t = m.tri[f];
      if(!local_frame(m.point[t[0]], m.point[t[1]], m.point[t[2]], frame_[f][0], frame_[f][1], frame_[f][2]))
        frame_[f] = {0, 0, 0};
    }
    double total = 0;
    std::size_t n = 0;
    for(const auto& t : m.tri)
      for(int i = 0; i < 3; ++i, ++n) total += distance(m.point[t[i]], m.point[t[(i + 1) % 3]]);
    cell_ = n > 0 && total > 0 ? 2 * total / double(n) : 1.;
  }

  // the chart of each face, once run() returned
  const std::vector<std::int64_t>& chart_of() const { return chart_of_; }
  // the uv of each corner (3 per face), in the frame of its chart
  const std::vector<Uv>& corner_uv() const { return corner_uv_; }
  std::size_t number_of_charts() const { return charts_; }

  void run()
  {
    corner_uv_.assign(3 * m_.tri.size(), Uv{0, 0});
    std::vector<std::uint32_t> seeds; // faces across the borders of finished charts, first in first out
    std::size_t next_seed = 0, cursor = 0;
    for(;;) {
      std::int64_t seed = -1;
      while(next_seed < seeds.size() && seed < 0) {
        const std::uint32_t f = seeds[next_seed++];
        if(chart_of_[f] < 0) seed = f;
      }
      while(seed < 0 && cursor < m_.tri.size()) {
        if(chart_of_[cursor] < 0) seed = std::int64_t(cursor);
        ++cursor;
      }
      if(seed < 0) break;
      grow(std::uint32_t(seed));
      for(std::uint32_t f : chart_faces_) {
        for(int i = 0; i < 3; ++i) {
          corner_uv_[3 * f + i] = pos_[m_.tri[f][i]];
          const std::int64_t g = m_.across[f][i];
          if(g >= 0 && chart_of_[g] < 0) seeds.push_back(std::uint32_t(g));
        }
      }
      ++charts_;
    }
  }

private:
  struct Plan
  {
    std::vector<std::uint32_t> faces; // the run, in order around the vertex
    Uv p{0, 0};
    double distortion = std::numeric_limits<double>::infinity();
  };

  static double distance(const std::array<double, 3>& a, const std::array<double, 3>& b)
  {
    return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
  }

  bool in_chart(std::int64_t f) const { return f >= 0 && chart_of_[f] == chart_; }
  bool placed(std::uint32_t v) const { return placed_in_[v] == chart_; }
  int corner_of(std::uint32_t f, std::uint32_t v) const
  {
    return m_.tri[f][0] == v ? 0 : m_.tri[f][1] == v ? 1 : 2;
  }

  // the distortion of face f with vertex v (or none) at p and the others at their chart uv
  double distortion(std::uint32_t f, std::int64_t v, const Uv& p) const
  {
    // the arithmetic of face_jacobian(), with the face's frame computed once
    const auto& t = m_.tri[f];
    const auto& [x1, x2, y2] = frame_[f];
    if(!(x1 > 0)) return std::numeric_limits<double>::infinity();
    std::array<Uv, 3> q;
    for(int i = 0; i < 3; ++i) q[i] = std::int64_t(t[i]) == v ? p : pos_[t[i]];
    Face_jacobian fj;
    const double d1u = q[1][0] - q[0][0], d1v = q[1][1] - q[0][1];
    const double d2u = q[2][0] - q[0][0], d2v = q[2][1] - q[0][1];
    fj.uv_area = 0.5 * (d1u * d2v - d1v * d2u);
    fj.area = 0.5 * x1 * y2;
    fj.J(0, 0) = d1u / x1;
    fj.J(1, 0) = d1v / x1;
    fj.J(0, 1) = (d2u - x2 * fj.J(0, 0)) / y2;
    fj.J(1, 1) = (d2v - x2 * fj.J(1, 0)) / y2;
    const auto sv = singular_values_2x2(fj.J);
    fj.sigma1 = sv[0];
    fj.sigma2 = sv[1];
    return sorkine_distortion_of(fj);
  }

  std::array<Uv, 3> uv_triangle(std::uint32_t f, std::int64_t v, const Uv& p) const
  {
    const auto& t = m_.tri[f];
    std::array<Uv, 3> q;
    for(int i = 0; i < 3; ++i) q[i] = std::int64_t(t[i]) == v ? p : pos_[t[i]];
    return q;
  }

  // where v goes so that face f (whose two other corners are placed) is an isometric copy
  Uv isometric_placement(std::uint32_t f, std::uint32_t v) const
  {
    const int i = corner_of(f, v);
    const std::uint32_t a = m_.tri[f][(i + 1) % 3], b = m_.tri[f][(i + 2) % 3];
    // (a, b, v) is counterclockwise: v on the left of a -> b
    const auto &A = m_.point[a], &B = m_.point[b], &V = m_.point[v];
    const std::array<double, 3> e{B[0] - A[0], B[1] - A[1], B[2] - A[2]}, w{V[0] - A[0], V[1] - A[1], V[2] - A[2]};
    const double L = std::sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]);
    const std::array<double, 3> c{e[1] * w[2] - e[2] * w[1], e[2] * w[0] - e[0] * w[2], e[0] * w[1] - e[1] * w[0]};
    const double x = (e[0] * w[0] + e[1] * w[1] + e[2] * w[2]) / L;
    const double y = std::sqrt(c[0] * c[0] + c[1] * c[1] + c[2] * c[2]) / L;
    const Uv &qa = pos_[a], &qb = pos_[b];
    const double du = qb[0] - qa[0], dv = qb[1] - qa[1], l = std::sqrt(du * du + dv * dv);
    if(!(l > 0) || !(L > 0)) return qa;
    const double eu = du / l, ev = dv / l;
    return {qa[0] + x * eu - y * ev, qa[1] + x * ev + y * eu};
  }

  // The best run of candidate faces of v and the position that minimizes their largest
  // distortion; false if v has no candidate face.
  bool plan_vertex(std::uint32_t v, Plan& plan) const
  {
    std::vector<std::uint32_t> candidates;
    for(std::uint32_t k = m_.first_face[v]; k < m_.first_face[v + 1]; ++k) {
      const std::uint32_t f = m_.faces_of[k];
      if(chart_of_[f] >= 0) continue;
      if(in_chart(m_.across[f][(corner_of(f, v) + 1) % 3])) candidates.push_back(f);
    }
    if(candidates.empty()) return false;
    const auto is_candidate = [&](std::int64_t f) {
      return f >= 0 && std::find(candidates.begin(), candidates.end(), std::uint32_t(f)) != candidates.end();
    };
    const auto prev = [&](std::uint32_t f) { return m_.across[f][corner_of(f, v)]; };
    const auto next = [&](std::uint32_t f) { return m_.across[f][(corner_of(f, v) + 2) % 3]; };
    plan.faces.clear();
    std::vector<std::uint32_t> run;
    for(std::uint32_t c : candidates) {
      // walk back to the start of c's run (or once around a ring)
      std::uint32_t start = c;
      bool ring = false;
      for(std::size_t steps = 0; is_candidate(prev(start)); ++steps) {
        start = std::uint32_t(prev(start));
        if(start == c || steps > candidates.size()) { ring = true; break; }
      }
      if(ring) start = c; // a full ring: open it at c, whose previous face is left out
      run.assign(1, start);
      while(run.size() < candidates.size() && is_candidate(next(run.back())) && std::uint32_t(next(run.back())) != start)
        run.push_back(std::uint32_t(next(run.back())));
      if(ring && run.size() == candidates.size()) run.pop_back();
      if(run.size() > plan.faces.size()) plan.faces = run;
    }
    if(plan.faces.empty()) return false;

    const auto objective = [&](const Uv& p) {
      double d = 0;
      for(std::uint32_t f : plan.faces) d = std::max(d, distortion(f, v, p));
      return d;
    };
    // starts: each face's isometric placement, and their mean
    Uv best{0, 0}, mean{0, 0};
    double best_d = std::numeric_limits<double>::infinity();
    for(std::uint32_t f : plan.faces) {
      const Uv p = isometric_placement(f, v);
      mean[0] += p[0] / double(plan.faces.size());
      mean[1] += p[1] / double(plan.faces.size());
      const double d = objective(p);
      if(d < best_d) { best_d = d; best = p; }
    }
    if(plan.faces.size() > 1) {
      const double d = objective(mean);
      if(d < best_d) { best_d = d; best = mean; }
    }
    if(plan.faces.size() > 1 && best_d > 1 + 1e-9) nelder_mead(objective, best, best_d, v);
    plan.p = best;
    plan.distortion = best_d;
    return true;
  }

  // minimizes `objective` from `x` (value `fx`), a few dozen steps of Nelder-Mead
  template <typename F>
  void nelder_mead(const F& objective, Uv& x, double& fx, std::uint32_t v) const
  {
    double scale = std::numeric_limits<double>::infinity();
    for(std::uint32_t k = m_.first_face[v]; k < m_.first_face[v + 1]; ++k) {
      const auto& t = m_.tri[m_.faces_of[k]];
      for(int i = 0; i < 3; ++i) scale = std::min(scale, distance(m_.point[t[i]], m_.point[t[(i + 1) % 3]]));
    }
    if(!(scale > 0) || !std::isfinite(scale)) return;
    std::array<Uv, 3> s{x, Uv{x[0] + 0.1 * scale, x[1]}, Uv{x[0], x[1] + 0.1 * scale}};
    std::array<double, 3> fs{fx, objective(s[1]), objective(s[2])};
    for(int it = 0; it < 60; ++it) {
      std::array<int, 3> o{0, 1, 2};
      std::sort(o.begin(), o.end(), [&](int a, int b) { return fs[a] < fs[b]; });
      const int b = o[0], g = o[1], w = o[2];
      const double size = std::abs(s[g][0] - s[b][0]) + std::abs(s[g][1] - s[b][1]) +
                          std::abs(s[w][0] - s[b][0]) + std::abs(s[w][1] - s[b][1]);
      if(size < 1e-9 * scale) break;
      const Uv c{(s[b][0] + s[g][0]) / 2, (s[b][1] + s[g][1]) / 2};
      const auto along = [&](double t) { return Uv{c[0] + t * (s[w][0] - c[0]), c[1] + t * (s[w][1] - c[1])}; };
      const Uv r = along(-1);
      const double fr = objective(r);
      if(fr < fs[b]) {
        const Uv e = along(-2);
        const double fe = objective(e);
        if(fe < fr) { s[w] = e; fs[w] = fe; }
        else { s[w] = r; fs[w] = fr; }
      } else if(fr < fs[g]) {
        s[w] = r;
        fs[w] = fr;
      } else {
        const Uv k = along(fr < fs[w] ? -0.5 : 0.5);
        const double fk = objective(k);
        if(fk < std::min(fr, fs[w])) { s[w] = k; fs[w] = fk; }
        else { // shrink towards the best
          for(int j : {g, w}) {
            s[j] = Uv{(s[j][0] + s[b][0]) / 2, (s[j][1] + s[b][1]) / 2};
            fs[j] = objective(s[j]);
          }
        }
      }
    }
    for(int j = 0; j < 3; ++j)
      if(fs[j] < fx) { fx = fs[j]; x = s[j]; }
  }

  // the grid of the chart's faces, by uv bounding box
  template <typename Visit>
  void for_each_cell(const std::array<Uv, 3>& t, const Visit& visit) const
  {
    const double u0 = std::min({t[0][0], t[1][0], t[2][0]}), u1 = std::max({t[0][0], t[1][0], t[2][0]});
    const double v0 = std::min({t[0][1], t[1][1], t[2][1]}), v1 = std::max({t[0][1], t[1][1], t[2][1]});
    const std::int64_t i0 = std::int64_t(std::floor(u0 / cell_)), i1 = std::int64_t(std::floor(u1 / cell_));
    const std::int64_t j0 = std::int64_t(std::floor(v0 / cell_)), j1 = std::int64_t(std::floor(v1 / cell_));
    for(std::int64_t i = i0; i <= i1; ++i)
      for(std::int64_t j = j0; j <= j1; ++j) visit(std::uint64_t(i) * 0x9E3779B97F4A7C15ull ^ std::uint64_t(j));
  }

  // Whether the faces `added` (v at p, or v = -1) can join the chart: counterclockwise, within
  // the bound, no overlap with the chart, no contact of the new border with the chart's border.
  bool acceptable(const std::vector<std::uint32_t>& added, std::int64_t v, const Uv& p)
  {
    const auto is_added = [&](std::int64_t f) {
      return f >= 0 && std::find(added.begin(), added.end(), std::uint32_t(f)) != added.end();
    };
    std::vector<std::array<Uv, 3>> tris;
    for(std::uint32_t f : added) {
      tris.push_back(uv_triangle(f, v, p));
      const auto& t = tris.back();
      if(predicates_.orientation(t[0], t[1], t[2]) != CGAL::LEFT_TURN) return false;
      if(!(distortion(f, v, p) <= bound_)) return false;
    }
    for(std::size_t a = 0; a < tris.size(); ++a)
      for(std::size_t b = a + 1; b < tris.size(); ++b)
        if(predicates_.interiors_intersect(tris[a], tris[b])) return false;
    // the new border edges: the edges of the added faces with no chart face or added face across
    std::vector<std::array<Uv, 2>> new_border;
    for(std::size_t a = 0; a < added.size(); ++a)
      for(int i = 0; i < 3; ++i) {
        const std::int64_t g = m_.across[added[a]][i];
        if(!in_chart(g) && !is_added(g)) new_border.push_back({tris[a][i], tris[a][(i + 1) % 3]});
      }
    ++stamp_;
    for(std::size_t a = 0; a < added.size(); ++a) {
      bool bad = false;
      for_each_cell(tris[a], [&](std::uint64_t key) {
        if(bad) return;
        const auto it = grid_.find(key);
        if(it == grid_.end()) return;
        for(std::uint32_t g : it->second) {
          if(seen_[g] == stamp_) continue;
          seen_[g] = stamp_;
          const std::array<Uv, 3> s = uv_triangle(g, -1, p);
          if(predicates_.interiors_intersect(tris[a], s)) { bad = true; return; }
          for(int i = 0; i < 3 && !bad; ++i) {
            const std::int64_t h = m_.across[g][i];
            if(in_chart(h) || is_added(h)) continue; // not on the border once the faces are added
            for(const auto& e : new_border)
              if(predicates_.segments_intersect(e[0], e[1], s[i], s[(i + 1) % 3])) { bad = true; break; }
          }
        }
      });
      if(bad) return false;
    }
    return true;
  }

  void add(const std::vector<std::uint32_t>& added, std::int64_t v, const Uv& p)
  {
    if(v >= 0) {
      pos_[v] = p;
      placed_in_[v] = chart_;
      touched_.push_back(std::uint32_t(v));
    }
    for(std::uint32_t f : added) {
      chart_of_[f] = chart_;
      chart_faces_.push_back(f);
      for_each_cell(uv_triangle(f, -1, p), [&](std::uint64_t key) { grid_[key].push_back(f); });
    }
    // what may have changed: the faces across the new faces' edges
    for(std::uint32_t f : added)
      for(int i = 0; i < 3; ++i) {
        const std::int64_t g = m_.across[f][i];
        if(g < 0 || chart_of_[g] >= 0) continue;
        const int w_corner = [&] {
          for(int k = 0; k < 3; ++k)
            if(!placed(m_.tri[g][k])) return k;
          return -1;
        }();
        if(w_corner < 0) notches_.push_back(std::uint32_t(g));
        else replan(m_.tri[g][w_corner]);
      }
  }

  void replan(std::uint32_t w)
  {
    ++version_[w];
    if(plans_[w].faces.empty()) touched_.push_back(w);
    if(!plan_vertex(w, plans_[w]) || !(plans_[w].distortion <= bound_)) {
      plans_[w].faces.clear();
      return;
    }
    queue_.emplace(plans_[w].faces.size(), -plans_[w].distortion, w, version_[w]);
  }

  void grow(std::uint32_t seed)
  {
    chart_ = std::int64_t(charts_);
    chart_faces_.clear();
    grid_.clear();
    touched_.clear();
    const auto& t = m_.tri[seed];
    double x1 = 0, x2 = 0, y2 = 0;
    if(!local_frame(m_.point[t[0]], m_.point[t[1]], m_.point[t[2]], x1, x2, y2)) { x1 = 1; x2 = 0; y2 = 1; }
    const std::array<Uv, 3> q{Uv{0, 0}, Uv{x1, 0}, Uv{x2, y2}};
    for(int i = 0; i < 3; ++i) {
      pos_[t[i]] = q[i];
      placed_in_[t[i]] = chart_;
    }
    add({seed}, -1, Uv{0, 0});
    for(;;) {
      while(!notches_.empty()) {
        const std::uint32_t f = notches_.back();
        notches_.pop_back();
        if(chart_of_[f] >= 0) continue;
        int shared = 0;
        for(int i = 0; i < 3; ++i) shared += in_chart(m_.across[f][i]) ? 1 : 0;
        if(shared == 2 && acceptable({f}, -1, Uv{0, 0})) add({f}, -1, Uv{0, 0});
      }
      if(queue_.empty()) break;
      const auto [size, d, w, version] = queue_.top();
      queue_.pop();
      if(version != version_[w] || placed(w) || plans_[w].faces.empty()) continue;
      const Plan plan = plans_[w];
      plans_[w].faces.clear();
      if(acceptable(plan.faces, w, plan.p)) add(plan.faces, w, plan.p);
    }
    for(std::uint32_t w : touched_) plans_[w].faces.clear();
  }

  const Indexed_triangles& m_;
  double bound_;
  Uv_predicates<Kernel> predicates_;
  double cell_ = 1;
  std::vector<std::int64_t> chart_of_, placed_in_;
  std::vector<Uv> pos_, corner_uv_;
  std::vector<std::uint32_t> version_;
  std::vector<Plan> plans_;
  std::vector<std::uint32_t> seen_;
  std::vector<std::array<double, 3>> frame_; // x1, x2, y2 of local_frame(), x1 = 0 for a zero-area face
  std::uint32_t stamp_ = 0;
  std::int64_t chart_ = -1;
  std::size_t charts_ = 0;
  std::vector<std::uint32_t> chart_faces_, touched_, notches_;
  std::unordered_map<std::uint64_t, std::vector<std::uint32_t>> grid_;
  // (new faces, -distortion, vertex, version): most faces first, then the least distortion
  std::priority_queue<std::tuple<std::size_t, double, std::uint32_t, std::uint32_t>> queue_;
};

} // namespace internal
} // namespace Mesh_parameterization
} // namespace CGAL

#endif
