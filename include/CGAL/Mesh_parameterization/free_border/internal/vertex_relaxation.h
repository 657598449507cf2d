// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_FREE_BORDER_INTERNAL_VERTEX_RELAXATION_H
#define CGAL_MESH_PARAMETERIZATION_FREE_BORDER_INTERNAL_VERTEX_RELAXATION_H

// The classical optimizer of the non-linear methods of course §4.2 (MIPS, Sander's stretch,
// Sorkine's and Degener's energies): Gauss-Seidel sweeps over the vertices, each moving alone to
// lower the energy of its incident faces, constrained to the kernel of its one-ring (course
// Fig. 4.6) so that no face ever flips. One iteration is one sweep. It needs no linear solver
// and each move is local, but the error of the low frequencies decays slowly: the
// multiresolution (multiresolution.h) or the Newton method (newton_minimizer.h) do better on
// large meshes.

#include <CGAL/Mesh_parameterization/free_border/internal/border_barrier.h>
#include <CGAL/Mesh_parameterization/free_border/internal/constraint_terms.h>
#include <CGAL/Mesh_parameterization/free_border/internal/distortion_problem.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <unordered_map>
#include <vector>

namespace CGAL {
namespace Mesh_parameterization {
namespace internal {

// A face of the one-ring of a moving vertex
struct Local_face
{
  const std::array<int, 3>* triangle;
  const Face_frame* frame;
};

// What a move does without a border barrier
struct No_move_hook
{
  bool prepare(const Eigen::Vector2d&, Eigen::Vector2d&, Eigen::Matrix2d&) { return true; }
  double limit(const Eigen::Vector2d&, double t) { return t; }
  bool clear(const Eigen::Vector2d&) const { return true; }
  double base() const { return 0; }
  double value() const { return 0; }
};

// Moves vertex v alone by one damped 2x2 Newton step on the energy of its faces, face_at(k)
// for k < face_count (Local_face), plus what `hook` adds (prepare: its gradient and Hessian
// block, false to refuse; limit: a cap on the step; clear(from): whether the way from `from`
// to the current x is allowed; base, value: its energy before and at the current x): the
// PSD-projected Hessian block, shifted by a small multiple of the identity when
// not safely definite; the step cut to 0.9 of the way to the border of the kernel of the
// one-ring; then halved until the energy decreases, every trial counterclockwise by exact
// predicates. false, x unchanged, if no step lowers the energy or a face is flipped at the start.
template <typename Energy, typename FaceAt, typename Hook>
bool move_vertex(const Energy& energy, int v, std::size_t face_count, const FaceAt& face_at, Eigen::VectorXd& x,
                 Hook& hook)
{
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  if(face_count == 0) return false;
  auto point = [&](int w) { return Eigen::Vector2d(x[2 * w], x[2 * w + 1]); };
  auto cross = [](const Eigen::Vector2d& u, const Eigen::Vector2d& w) { return u.x() * w.y() - u.y() * w.x(); };
  auto corner = [v](const std::array<int, 3>& t) { return t[0] == v ? 0 : (t[1] == v ? 1 : 2); };
  const Eigen::Vector2d p = point(v);
  double e0 = 0;
  Eigen::Vector2d g = Eigen::Vector2d::Zero();
  Eigen::Matrix2d H = Eigen::Matrix2d::Zero();
  Eigen::Matrix<double, 6, 1> fg;
  Eigen::Matrix<double, 6, 6> fh;
  for(std::size_t k = 0; k < face_count; ++k) {
    const Local_face F = face_at(k);
    const int c = corner(*F.triangle);
    e0 += face_energy_derivatives(energy, *F.frame, face_uv(x, *F.triangle), fg, &fh);
    if(!std::isfinite(e0)) return false; // a flipped face: no kernel to stay in
    g += fg.segment<2>(2 * c);
    H += fh.block<2, 2>(2 * c, 2 * c); // a principal block of a PSD matrix is PSD
  }
  if(!hook.prepare(p, g, H)) return false;
  if(!(g.squaredNorm() > 0) || !g.allFinite()) return false;

  // the Newton direction
  const double a = H(0, 0), c = H(1, 1), b = 0.5 * (H(0, 1) + H(1, 0));
  const double mean = 0.5 * (a + c), rad = std::sqrt(0.25 * (a - c) * (a - c) + b * b);
  const double lmax = mean + rad, lmin = mean - rad;
  Eigen::Vector2d d;
  if(lmax > 0 && std::isfinite(lmax)) {
    const double shift = lmin > 1e-8 * lmax ? 0. : 1e-8 * lmax - lmin;
    const double a2 = a + shift, c2 = c + shift, det = a2 * c2 - b * b;
    d = Eigen::Vector2d(-(c2 * g.x() - b * g.y()) / det, -(a2 * g.y() - b * g.x()) / det);
  } else {
    // no curvature at all: the steepest descent, as long as the one-ring, cut by the kernel
    double ring = 0;
    for(std::size_t k = 0; k < face_count; ++k)
      for(int w : *face_at(k).triangle) ring = std::max(ring, (point(w) - p).norm());
    d = -g * (ring / g.norm());
  }
  if(!d.allFinite() || !(d.squaredNorm() > 0)) return false;

  // With one corner moving, the determinant of each face is linear in the step:
  // det(t) = det(0) - t cross(d, b - a) for the face (v, a, b). Its first zero bounds the
  // kernel of the one-ring along d; a fraction of it stays strictly inside.
  double t_kernel = std::numeric_limits<double>::infinity();
  for(std::size_t k = 0; k < face_count; ++k) {
    const auto& tri = *face_at(k).triangle;
    const int i = corner(tri);
    const Eigen::Vector2d qa = point(tri[std::size_t((i + 1) % 3)]), qb = point(tri[std::size_t((i + 2) % 3)]);
    const double c0 = cross(qa - p, qb - p), c1 = cross(d, qb - qa);
    if(c1 > 0) t_kernel = std::min(t_kernel, c0 / c1);
  }
  double t = hook.limit(d, std::min(1., 0.9 * t_kernel));
  if(!(t > 0)) return false;

  // backtracking until the local energy decreases, every trial inside the kernel
  const double before = e0 + hook.base();
  for(int trial = 0; trial < 40; ++trial, t *= 0.5) {
    const Eigen::Vector2d q = p + t * d;
    if(q == p) break;
    x[2 * v] = q.x();
    x[2 * v + 1] = q.y();
    double e = 0;
    bool valid = true;
    for(std::size_t k = 0; k < face_count && valid; ++k) {
      const Local_face F = face_at(k);
      const auto& tri = *F.triangle;
      // the exact orientation: the float determinant of face_energy() alone could round a
      // sliver the wrong way
      valid = CGAL::orientation(K::Point_2(x[2 * tri[0]], x[2 * tri[0] + 1]), K::Point_2(x[2 * tri[1]], x[2 * tri[1] + 1]),
                                K::Point_2(x[2 * tri[2]], x[2 * tri[2] + 1])) == CGAL::LEFT_TURN;
      if(valid) e += face_energy(energy, *F.frame, face_uv(x, tri));
    }
    valid = valid && hook.clear(p);
    if(valid) e += hook.value();
    if(valid && e < before) return true;
  }
  x[2 * v] = p.x();
  x[2 * v + 1] = p.y();
  return false;
}

// The terms of a Border_barrier that one border vertex v is in, and the first contact of the
// border with itself as v alone moves: what a move of v needs. The whole barrier costs
// O(B log B) a call, several calls a move, B moves a sweep; here the pairs of v are gathered
// from a grid of the border segments (kept up to date as border vertices move), and evaluated
// alone, by the barrier's own functions: which pairs count, their terms and derivatives
// (border_barrier.h; the tests check the two forms against each other). The contacts are those
// of any pair, p reaching ab with p not in {a, b}: with one vertex moving, the contact is the
// root of a linear function of the step, where Border_barrier::max_step() solves a quadratic.
class Vertex_border_barrier
{
public:
  // the barrier whose terms these are; it must outlive this object
  void init(const Border_barrier& barrier)
  {
    barrier_ = &barrier;
    border_.clear();
    for(const auto& segment : barrier.segments()) border_.push_back(segment[0]);
    vertices_ = 0;
    for(int a : border_) vertices_ = std::max(vertices_, std::size_t(a) + 1);
  }

  double epsilon() const { return barrier_->epsilon(); }
  bool on_border(int v) const { return barrier_->on_border(v); }

  // Rebuilds the grid of the border segments, cells of the mean segment length: gather()
  // then looks at the cells near v only. Without a grid (none built, or one that would be too
  // large: segments much longer than the mean) it looks at every segment.
  void build_grid(const Eigen::VectorXd& x)
  {
    cells_.clear();
    grid_ = false;
    if(border_.empty()) return;
    double length = 0;
    for(int a : border_) length += (at(x, next(a)) - at(x, a)).norm();
    cell_ = length / double(border_.size());
    if(!(cell_ > 0) || !std::isfinite(cell_)) return;
    range_.resize(vertices_);
    std::size_t entries = 0;
    for(int a : border_) {
      const auto r = cell_range(segment_box(x, a, 0.));
      entries += std::size_t((r[2] - r[0] + 1) * (r[3] - r[1] + 1));
      if(entries > 16 * border_.size()) {
        cells_.clear();
        return;
      }
      insert(a, r);
    }
    segment_stamp_.assign(vertices_, 0);
    point_stamp_.assign(vertices_, 0);
    grid_ = true;
  }

  // after a move of the border vertex v: its two segments in their new cells
  void moved(const Eigen::VectorXd& x, int v)
  {
    if(!grid_) return;
    for(int a : {barrier_->previous(v), v}) {
      erase(a);
      insert(a, cell_range(segment_box(x, a, 0.)));
    }
  }

  // Keeps the pairs v is in at a distance below `radius`, with a margin (a superset): by the
  // grid, or, with `every_segment` or no grid, by a pass over the border.
  void gather(const Eigen::VectorXd& x, int v, double radius, bool every_segment = false)
  {
    pairs_.clear();
    energy_pairs_.clear();
    const int u = barrier_->previous(v), w = next(v);
    const Eigen::Vector2d pv = at(x, v), pu = at(x, u), pw = at(x, w);
    auto add = [&](int p, int a, int b, const Eigen::Vector2d& q, const Eigen::Vector2d& qa, const Eigen::Vector2d& qb) {
      if(q.x() < std::min(qa.x(), qb.x()) - radius || q.x() > std::max(qa.x(), qb.x()) + radius ||
         q.y() < std::min(qa.y(), qb.y()) - radius || q.y() > std::max(qa.y(), qb.y()) + radius)
        return;
      pairs_.push_back({p, a, b});
      if(barrier_->counts(p, a, b)) energy_pairs_.push_back({p, a, b});
    };
    auto segment_pair = [&](int a) { // v and the segment ab
      const int b = next(a);
      if(a != v && b != v) add(v, a, b, pv, at(x, a), at(x, b));
    };
    auto point_pairs = [&](int a) { // a and the segments of v
      if(a == v) return;
      const Eigen::Vector2d pa = at(x, a);
      if(a != u) add(a, u, v, pa, pu, pv);
      if(a != w) add(a, v, w, pa, pv, pw);
    };
    const std::array<double, 4> around_v = {pv.x() - radius, pv.y() - radius, pv.x() + radius, pv.y() + radius};
    const std::array<double, 4> around_segments = {std::min({pu.x(), pv.x(), pw.x()}) - radius,
                                                   std::min({pu.y(), pv.y(), pw.y()}) - radius,
                                                   std::max({pu.x(), pv.x(), pw.x()}) + radius,
                                                   std::max({pu.y(), pv.y(), pw.y()}) + radius};
    const auto r1 = cell_range(around_v), r2 = cell_range(around_segments);
    const double cells = double(r2[2] - r2[0] + 1) * double(r2[3] - r2[1] + 1);
    if(every_segment || !grid_ || !(cells <= double(border_.size()))) {
      for(int a : border_) {
        segment_pair(a);
        point_pairs(a);
      }
      return;
    }
    // A segment near v has its box in a cell of r1; a point near a segment of v is in a cell
    // of r2, where both its segments are.
    ++stamp_;
    for_each_cell(r1, [&](int a) {
      if(segment_stamp_[std::size_t(a)] == stamp_) return;
      segment_stamp_[std::size_t(a)] = stamp_;
      segment_pair(a);
    });
    for_each_cell(r2, [&](int a) {
      for(int p : {a, next(a)}) {
        if(point_stamp_[std::size_t(p)] == stamp_) continue;
        point_stamp_[std::size_t(p)] = stamp_;
        point_pairs(p);
      }
    });
  }

  // the pairs gathered, as (point, segment start, segment end), to compare two gatherings
  std::vector<std::array<int, 3>> gathered() const
  {
    std::vector<std::array<int, 3>> r;
    for(const Pair& q : pairs_) r.push_back({q.p, q.a, q.b});
    std::sort(r.begin(), r.end());
    return r;
  }

  // the barrier energy of the gathered pairs
  double value(const Eigen::VectorXd& x) const { return barrier_->energy(x, energy_pairs_); }

  // Adds the gradient of value() in v and its Gauss-Newton block
  void add_derivatives(const Eigen::VectorXd& x, int v, Eigen::Vector2d& g, Eigen::Matrix2d& H) const
  {
    barrier_->for_each_acting_pair(x, energy_pairs_, [&](const Pair& q, const Border_barrier::Term& T) {
      Border_barrier::add_term_derivatives(T, Border_barrier::gradient_factor(q, v, T.t), g, H);
    });
  }

  // The first t in (0, t_upper] at which, v alone moving along d, the point of a gathered pair
  // comes onto its segment; t_upper if none, 0 if one is on it already. With one of the three
  // moving, cross(b - a, p - a) is linear in t: its root, if the point is then within the
  // segment (up to a tolerance that errs on the side of a contact).
  double max_step(const Eigen::VectorXd& x, int v, const Eigen::Vector2d& d, double t_upper) const
  {
    double best = t_upper;
    for(const Pair& q : pairs_) {
      const Eigen::Vector2d p0 = at(x, q.p), a0 = at(x, q.a), b0 = at(x, q.b);
      if(Border_barrier::is_on_segment(p0, a0, b0)) return 0;
      auto moved = [&](int k, const Eigen::Vector2d& y, double t) { return k == v ? Eigen::Vector2d(y + t * d) : y; };
      auto f = [&](double t) {
        const Eigen::Vector2d p = moved(q.p, p0, t), a = moved(q.a, a0, t), b = moved(q.b, b0, t);
        return cross(b - a, p - a);
      };
      const double c0 = f(0), c1 = q.p == v ? cross(b0 - a0, d) : (q.a == v ? cross(d, b0 - p0) : cross(d, p0 - a0));
      if(c1 == 0) {
        if(c0 == 0) return 0; // collinear all along: refuse the move rather than follow it
        continue;
      }
      const double root = -c0 / c1;
      if(!(root > 0) || !(root < best)) continue;
      const Eigen::Vector2d p = moved(q.p, p0, root), a = moved(q.a, a0, root), b = moved(q.b, b0, root);
      const double l2 = (b - a).squaredNorm();
      if(!(l2 > 0)) continue;
      if(Border_barrier::within_segment((p - a).dot(b - a) / l2)) best = root;
    }
    return best;
  }

  // Whether, v having moved straight from `from` to its place in x, no gathered pair met on
  // the way, by exact predicates: the path of v against a segment, or a point against the
  // triangle swept by a segment of v (max_step() only chooses the step; this is the guarantee,
  // also against the slow creep, move after move, onto a pair the energy leaves out).
  bool clear(const Eigen::VectorXd& x, int v, const Eigen::Vector2d& from) const
  {
    using K = CGAL::Exact_predicates_inexact_constructions_kernel; // exact on double uv, see is_on_segment()
    auto kp = [](const Eigen::Vector2d& y) { return K::Point_2(y.x(), y.y()); };
    const K::Point_2 V0 = kp(from), V1 = kp(at(x, v));
    if(V0 == V1) return true;
    for(const Pair& q : pairs_) {
      if(q.p == v) {
        if(CGAL::do_intersect(K::Segment_2(V0, V1), K::Segment_2(kp(at(x, q.a)), kp(at(x, q.b))))) return false;
        continue;
      }
      const K::Point_2 P = kp(at(x, q.p)), B = kp(at(x, q.a == v ? q.b : q.a));
      const CGAL::Orientation o = CGAL::orientation(V0, V1, B);
      if(o == CGAL::COLLINEAR) {
        // the segment slides along its line: it sweeps the segments V0 B, V1 B and V0 V1
        if(CGAL::orientation(V0, V1, P) == CGAL::COLLINEAR &&
           (CGAL::collinear_are_ordered_along_line(V0, P, B) || CGAL::collinear_are_ordered_along_line(V1, P, B) ||
            CGAL::collinear_are_ordered_along_line(V0, P, V1)))
          return false;
        continue;
      }
      // P in the closed triangle V0 V1 B
      const CGAL::Orientation opposite = CGAL::Orientation(-int(o));
      if(CGAL::orientation(V0, V1, P) != opposite && CGAL::orientation(V1, B, P) != opposite &&
         CGAL::orientation(B, V0, P) != opposite)
        return false;
    }
    return true;
  }

private:
  using Pair = Border_barrier::Pair;

  static Eigen::Vector2d at(const Eigen::VectorXd& x, int k) { return Eigen::Vector2d(x[2 * k], x[2 * k + 1]); }
  static double cross(const Eigen::Vector2d& u, const Eigen::Vector2d& w) { return u.x() * w.y() - u.y() * w.x(); }
  int next(int v) const { return barrier_->next(v); }

  // the box (xmin, ymin, xmax, ymax) of the segment from a, grown by r
  std::array<double, 4> segment_box(const Eigen::VectorXd& x, int a, double r) const
  {
    const Eigen::Vector2d p = at(x, a), q = at(x, next(a));
    return {std::min(p.x(), q.x()) - r, std::min(p.y(), q.y()) - r, std::max(p.x(), q.x()) + r, std::max(p.y(), q.y()) + r};
  }
  // the cells (imin, jmin, imax, jmax) a box meets; clamped so that the indices stay small
  std::array<std::int64_t, 4> cell_range(const std::array<double, 4>& box) const
  {
    auto index = [&](double c) {
      return std::int64_t(std::floor(std::clamp(c / cell_, -1e9, 1e9)));
    };
    return {index(box[0]), index(box[1]), index(box[2]), index(box[3])};
  }
  static std::int64_t key(std::int64_t i, std::int64_t j) { return i * 4000000007LL + j; }
  void insert(int a, const std::array<std::int64_t, 4>& r)
  {
    range_[std::size_t(a)] = r;
    for(std::int64_t i = r[0]; i <= r[2]; ++i)
      for(std::int64_t j = r[1]; j <= r[3]; ++j) cells_[key(i, j)].push_back(a);
  }
  void erase(int a)
  {
    const auto& r = range_[std::size_t(a)];
    for(std::int64_t i = r[0]; i <= r[2]; ++i)
      for(std::int64_t j = r[1]; j <= r[3]; ++j) {
        auto& c = cells_[key(i, j)];
        const auto it = std::find(c.begin(), c.end(), a);
        if(it != c.end()) {
          *it = c.back();
          c.pop_back();
        }
      }
  }
  template <typename F>
  void for_each_cell(const std::array<std::int64_t, 4>& r, const F& f) const
  {
    for(std::int64_t i = r[0]; i <= r[2]; ++i)
      for(std::int64_t j = r[1]; j <= r[3]; ++j) {
        const auto it = cells_.find(key(i, j));
        if(it != cells_.end())
          for(int a : it->second) f(a);
      }
  }

  const Border_barrier* barrier_ = nullptr;
  std::vector<int> border_;   // the start of each border segment, in the barrier's order
  std::size_t vertices_ = 0;  // 1 + the largest border vertex
  std::vector<Pair> pairs_;   // near v: the pairs of the contacts
  std::vector<Pair> energy_pairs_; // those of them that count in the energy, in the same order
  // the grid: segment a (from a to its next border vertex) is in the cells of range_[a]
  bool grid_ = false;
  double cell_ = 0;
  std::unordered_map<std::int64_t, std::vector<int>> cells_;
  std::vector<std::array<std::int64_t, 4>> range_;
  std::vector<unsigned> segment_stamp_, point_stamp_;
  unsigned stamp_ = 0;
};

// One vertex relaxation: the state shared by the moves of a sweep.
template <typename Energy>
class Vertex_relaxation
{
public:
  // `constraints`: soft terms and pins, or null (hard points in faces cannot be kept by moves of
  // one vertex: minimize_distortion() refuses them here)
  Vertex_relaxation(const Energy& energy, const Distortion_problem& P, Eigen::VectorXd& x, bool use_barrier,
                    const Constraint_terms* constraints = nullptr)
    : energy_(energy), P_(P), x_(x), use_barrier_(use_barrier && !P.border_loops.empty()),
      constraints_(constraints != nullptr && !constraints->empty() ? constraints : nullptr)
  {
    if(use_barrier_) {
      init_border_barrier(barrier_, P.border_loops, x, P.triangles.empty() ? 0. : P.area / double(P.triangles.size()));
      local_.init(barrier_);
    }
  }

  // sum |T| f + barrier + soft constraint terms: what each move decreases
  double total_energy() const
  {
    double e = constraints_ != nullptr ? constraints_->value(x_) : 0.;
    for(std::size_t f = 0; f < P_.triangles.size(); ++f) {
      e += face_energy(energy_, P_.frames[f], face_uv(x_, P_.triangles[f]));
      if(!std::isfinite(e)) return e;
    }
    return use_barrier_ ? e + barrier_.value(x_) : e;
  }

  // the gradient of total_energy()
  double gradient_norm() const
  {
    Eigen::VectorXd g = Eigen::VectorXd::Zero(x_.size());
    Eigen::Matrix<double, 6, 1> fg;
    for(std::size_t f = 0; f < P_.triangles.size(); ++f) {
      const auto& t = P_.triangles[f];
      if(!std::isfinite(face_energy_derivatives(energy_, P_.frames[f], face_uv(x_, t), fg, nullptr)))
        return std::numeric_limits<double>::infinity();
      for(int k = 0; k < 3; ++k) g.segment<2>(2 * t[std::size_t(k)]) += fg.segment<2>(2 * k);
    }
    if(use_barrier_) {
      std::vector<Eigen::Matrix2d> blocks(P_.vertices, Eigen::Matrix2d::Zero());
      barrier_.add_gradient_and_hessian(x_, g, blocks);
    }
    if(constraints_ != nullptr) {
      constraints_->add_gradient(x_, g);
      if(constraints_->has_pins)
        for(std::size_t i = 0; i < P_.vertices; ++i)
          if(constraints_->pinned[i]) g.segment<2>(2 * Eigen::Index(i)).setZero();
    }
    return g.norm();
  }

  // before a sweep: the grid of the border at the current scale
  void start_sweep()
  {
    if(use_barrier_) local_.build_grid(x_);
  }

  // Moves vertex v by one damped 2x2 Newton step on the energy of its faces (and the barrier);
  // false if no step lowers it.
  bool relax(int v)
  {
    if(constraints_ != nullptr && constraints_->has_pins && constraints_->pinned[std::size_t(v)]) return false;
    const int begin = P_.vertex_face_offsets[std::size_t(v)], end = P_.vertex_face_offsets[std::size_t(v) + 1];
    Barrier_hook hook{*this, v};
    const bool moved = move_vertex(energy_, v, std::size_t(end - begin), [&](std::size_t k) {
      const std::size_t f = std::size_t(P_.vertex_faces[std::size_t(begin) + k]);
      return Local_face{&P_.triangles[f], &P_.frames[f]};
    }, x_, hook);
    if(moved && hook.here) local_.moved(x_, v);
    return moved;
  }

private:
  // The border barrier in a move of border vertex v (see move_vertex()): its terms that v is
  // in, the first contact as v moves; computed by Vertex_border_barrier, the energy equal to
  // the change of Border_barrier::value() (up to round-off).
  struct Barrier_hook
  {
    Vertex_relaxation& R;
    int v;
    bool here = false;
    double b0 = 0, c0 = 0; // the barrier's and the soft constraints' energy before the move

    double constraint_value() const { return R.constraints_ != nullptr ? R.constraints_->vertex_value(v, R.x_) : 0.; }

    bool prepare(const Eigen::Vector2d&, Eigen::Vector2d& g, Eigen::Matrix2d& H)
    {
      if(R.constraints_ != nullptr) {
        c0 = constraint_value();
        R.constraints_->add_vertex_derivatives(v, R.x_, g, H);
      }
      here = R.use_barrier_ && R.local_.on_border(v);
      if(!here) return true;
      // the pairs that act now, with a margin for round-off
      R.local_.gather(R.x_, v, 1.01 * R.local_.epsilon());
      if(!std::isfinite(R.local_.value(R.x_))) return false;
      R.local_.add_derivatives(R.x_, v, g, H);
      return true;
    }
    // t capped at 0.9 of the first contact as v alone moves along d
    double limit(const Eigen::Vector2d& d, double t)
    {
      if(!here) return t;
      // a distance changes by at most the length of the move: the pairs that may act or meet
      // along it (the contacts up to t / 0.9)
      R.local_.gather(R.x_, v, 1.01 * R.local_.epsilon() + 1.2 * t * d.norm());
      b0 = R.local_.value(R.x_);
      if(!std::isfinite(b0)) return 0;
      return std::min(t, 0.9 * R.local_.max_step(R.x_, v, d, t / 0.9));
    }
    bool clear(const Eigen::Vector2d& from) const { return !here || R.local_.clear(R.x_, v, from); }
    double base() const { return (here ? b0 : 0.) + c0; }
    double value() const { return (here ? R.local_.value(R.x_) : 0.) + constraint_value(); }
  };

  const Energy& energy_;
  const Distortion_problem& P_;
  Eigen::VectorXd& x_;
  bool use_barrier_;
  const Constraint_terms* constraints_;
  Border_barrier barrier_;       // the whole barrier: the energy reported
  Vertex_border_barrier local_;  // its terms in one vertex: the moves
};

// Minimizes sum |T| f (+ the border barrier with options.border_barrier, + the soft terms of
// options.constraints, whose pinned vertices do not move) by vertex relaxation
// (course §4.2, Fig. 4.6): one iteration is one Gauss-Seidel sweep over the vertices in index
// order, each moving alone by a 2x2 Newton step on the energy of its incident faces (their
// projected Hessian blocks, shifted by a small multiple of the identity when not definite),
// cut to 0.9 of the way to the border of the kernel of its one-ring (and, on the border, of the
// first contact of the uv border with itself), then halved until that local energy (with the
// barrier) decreases. Every move lowers the total energy and every iterate is flip-free, exactly:
// a move is accepted only if its faces are counterclockwise by exact predicates. x must be
// flip-free on entry (else nothing is done: stop = no_descent, energies +infinity).
// x is updated in place during the sweep, so options.callback, called after each sweep with
// (sweeps done, mean energy), may read the current map through a reference to x.
// Stops as documented in Minimization_options; no_descent when a sweep moves no vertex.
template <class Energy>
Minimization_outcome relax_vertices(const Energy& energy, const Distortion_problem& P, Eigen::VectorXd& x,
                                    const Minimization_options& options)
{
  Minimization_outcome out;
  Vertex_relaxation<Energy> relaxation(energy, P, x, options.border_barrier, options.constraints);
  const double area = P.area > 0 ? P.area : 1.;
  const double sqrt_area = std::sqrt(area);
  double E = relaxation.total_energy();
  out.initial_energy = out.energy = E / area;
  auto finish = [&](Minimization_stop stop) {
    out.stop = stop;
    out.energy = E / area;
    out.gradient_norm = std::isfinite(E) ? relaxation.gradient_norm() / sqrt_area : std::numeric_limits<double>::infinity();
    return out;
  };
  if(!std::isfinite(E)) return finish(Minimization_stop::no_descent);
  if(options.gradient_tolerance > 0 && relaxation.gradient_norm() / sqrt_area < options.gradient_tolerance)
    return finish(Minimization_stop::gradient_norm);
  for(std::size_t it = 0; it < options.maximum_iterations; ++it) {
    std::size_t moved = 0;
    relaxation.start_sweep();
    for(std::size_t v = 0; v < P.vertices; ++v)
      if(relaxation.relax(int(v))) ++moved;
    // recomputed rather than summed from the moves, so that round-off does not drift (it may
    // then exceed the last one by round-off when the moves were tiny)
    const double E_new = relaxation.total_energy();
    out.iterations = it + 1;
    out.relative_decrease = (E - E_new) / std::max(std::abs(E), std::numeric_limits<double>::min());
    E = E_new;
    if(options.callback) options.callback(out.iterations, E / area);
    if(moved == 0) return finish(Minimization_stop::no_descent);
    if(out.relative_decrease < options.energy_tolerance) return finish(Minimization_stop::energy_decrease);
    if(options.gradient_tolerance > 0 && relaxation.gradient_norm() / sqrt_area < options.gradient_tolerance)
      return finish(Minimization_stop::gradient_norm);
  }
  return finish(Minimization_stop::iterations);
}

} // namespace internal
} // namespace Mesh_parameterization
} // namespace CGAL

#endif // CGAL_MESH_PARAMETERIZATION_FREE_BORDER_INTERNAL_VERTEX_RELAXATION_H
