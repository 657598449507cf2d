// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_ATLAS_INTERNAL_MERGE_CHARTS_H
#define CGAL_MESH_PARAMETERIZATION_ATLAS_INTERNAL_MERGE_CHARTS_H

// The mapped charts of an atlas merged back together, two neighbours at a time, while the merged
// chart is a disk whose map is bijective and under the stretch bound. The segmentation draws
// charts by their shape in 3D, and the splits of map_chart_piece() halve a chart wherever its map
// fails: many neighbours can share one map, and fewer charts mean shorter seams and less gutter.
//
// A merge is kept when the union is a disk, its LSCM map is bijective and under the stretch bound,
// and its minimum-area box (at one texel density) is smaller than the two charts' boxes together
// by a margin (box_gain), so that the packing gains room. A prediction of that box, the two maps
// glued by the rigid motion that best fits their shared vertices, skips most of the trials that
// would fail.
//
// The merges go in rounds. The candidates (neighbours of equal importance whose merge was not
// tried yet) are ranked by how much of the shorter border the merge removes; a greedy matching
// gives each chart at most one candidate of the round; those pairs are mapped, concurrently under
// Parallel_tag. A pair that fails is not tried again unless one of its charts has changed. What is
// merged depends on the input only, not on the scheduling.

#include <CGAL/Mesh_parameterization/atlas/internal/chart_pieces.h>
#include <CGAL/Mesh_parameterization/atlas/internal/map_chart_piece.h>
#include <CGAL/Mesh_parameterization/packing/internal/minimum_area_box.h>

#include <CGAL/Polygon_mesh_processing/measure.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <set>
#include <unordered_map>
#include <utility>
#include <vector>

namespace CGAL {
namespace Mesh_parameterization {
namespace internal {

// a chart whose map is done: its piece, the uv of its vertices (in its own frame) and its figures
struct Mapped_chart
{
  Chart_piece piece;
  std::vector<Piece_kernel::Point_2> uv;
  Atlas_chart figures;
  bool fallback = false, repaired = false, above_bound = false;
  // measure_box(): the area of the minimum-area box around its uv scaled to its 3D area, that
  // scale, and whether its map is clockwise
  double box_area = -1, scale = 1;
  bool mirrored = false;
};

// the summed signed area of a chart's uv triangles: negative when its map is clockwise
inline double signed_uv_area(const Mapped_chart& chart)
{
  const Piece_mesh& m = chart.piece.mesh;
  double area = 0;
  for(auto f : m.faces()) {
    const auto h = m.halfedge(f);
    const auto &p = chart.uv[std::size_t(m.source(h))], &q = chart.uv[std::size_t(m.target(h))],
               &r = chart.uv[std::size_t(m.target(m.next(h)))];
    area += ((q.x() - p.x()) * (r.y() - p.y()) - (r.x() - p.x()) * (q.y() - p.y())) / 2;
  }
  return area;
}

// Sets `box_area`, the area of the minimum-area box around a chart's uv at the scale where its uv
// area is its 3D area: what the chart costs a packing at best, up to the gutter.
inline void measure_box(Mapped_chart& chart)
{
  const double uv_area = signed_uv_area(chart);
  chart.mirrored = uv_area < 0;
  chart.scale = uv_area != 0 && chart.figures.area > 0 ? std::sqrt(chart.figures.area / std::abs(uv_area)) : 1.;
  std::vector<std::array<double, 2>> points;
  points.reserve(chart.uv.size());
  for(const auto& p : chart.uv) points.push_back({p.x(), p.y()});
  chart.box_area = minimum_area_box_area(points) * chart.scale * chart.scale;
}

// What the merges need to know of the input's corners, by corner index: the input vertex a
// corner points to (any numbering), and the corner across its edge (no_corner on a border).
struct Corner_links
{
  std::vector<std::size_t> vertex;
  std::vector<std::size_t> opposite;
};

// the length of the border of a piece
inline double border_length(const Piece_mesh& m)
{
  double length = 0;
  for(auto h : m.halfedges())
    if(m.is_border(h)) length += CGAL::Polygon_mesh_processing::edge_length(h, m);
  return length;
}

// The union of two pieces glued along the edges they share, or nothing if it is not a disk. Two
// disks glued along their common border form a surface of Euler characteristic
// 2 - (Vs - Es), with Vs and Es the vertices and edges they share: it is 1 exactly when the
// shared part is one path, and the union is then a disk with one border loop.
inline std::optional<Chart_piece> merged_piece(const Chart_piece& a, const Chart_piece& b, const Corner_links& links)
{
  using Vertex = Piece_mesh::Vertex_index;
  Chart_piece u;
  const bool a_larger = a.mesh.number_of_faces() >= b.mesh.number_of_faces();
  u.segmentation_chart = a_larger ? a.segmentation_chart : b.segmentation_chart;
  u.splits = std::max(a.splits, b.splits);
  u.importance = a.importance;
  const std::size_t faces = a.mesh.number_of_faces() + b.mesh.number_of_faces();
  u.mesh.reserve(Piece_mesh::size_type(a.mesh.number_of_vertices() + b.mesh.number_of_vertices()),
                 Piece_mesh::size_type(a.mesh.number_of_edges() + b.mesh.number_of_edges()),
                 Piece_mesh::size_type(faces));
  std::unordered_map<std::size_t, Vertex> copy_of; // by input vertex
  copy_of.reserve(a.mesh.number_of_vertices() + b.mesh.number_of_vertices());
  for(const Chart_piece* p : {&a, &b})
    for(auto f : p->mesh.faces()) {
      std::array<Vertex, 3> v;
      std::array<std::size_t, 3> corner;
      std::size_t k = 0;
      for(auto h : CGAL::halfedges_around_face(p->mesh.halfedge(f), p->mesh)) {
        corner[k] = p->corner[std::size_t(h)];
        const auto [it, inserted] = copy_of.try_emplace(links.vertex[corner[k]]);
        if(inserted) it->second = u.mesh.add_vertex(p->mesh.point(p->mesh.target(h)));
        v[k++] = it->second;
      }
      const auto nf = u.mesh.add_face(v[0], v[1], v[2]);
      if(nf == Piece_mesh::null_face()) return std::nullopt;
      u.corner.resize(u.mesh.number_of_halfedges(), no_corner);
      for(auto h : CGAL::halfedges_around_face(u.mesh.halfedge(nf), u.mesh))
        u.corner[std::size_t(h)] = corner[u.mesh.target(h) == v[0] ? 0 : u.mesh.target(h) == v[1] ? 1 : 2];
    }
  u.corner.resize(u.mesh.number_of_halfedges(), no_corner);
  const long chi = long(u.mesh.number_of_vertices()) - long(u.mesh.number_of_edges()) + long(u.mesh.number_of_faces());
  if(chi != 1) return std::nullopt;
  // one border loop (a pinched vertex would show as a second one)
  std::size_t loops = 0;
  std::vector<bool> seen(u.mesh.number_of_halfedges(), false);
  for(auto h : u.mesh.halfedges()) {
    if(!u.mesh.is_border(h) || seen[std::size_t(h)]) continue;
    ++loops;
    for(auto g = h; !seen[std::size_t(g)]; g = u.mesh.next(g)) seen[std::size_t(g)] = true;
  }
  if(loops != 1) return std::nullopt;
  return u;
}

// The box that two charts would take if their maps were glued together as they are: b's uv
// moved by the rotation and translation that best fit its shared vertices onto a's (Kabsch), both
// at their 3D scale and counterclockwise. A merged map is a relaxed version of that; the
// prediction skips the trials that would most likely fail on their box.
inline double glued_box_area(const Mapped_chart& a, const Mapped_chart& b, const Corner_links& links)
{
  using Point = std::array<double, 2>;
  const auto scaled = [](const Mapped_chart& c, Piece_mesh::Vertex_index v) {
    const auto& p = c.uv[std::size_t(v)];
    return Point{(c.mirrored ? -p.x() : p.x()) * c.scale, p.y() * c.scale};
  };
  std::unordered_map<std::size_t, Point> in_b; // by input vertex
  in_b.reserve(b.uv.size());
  for(auto h : b.piece.mesh.halfedges()) {
    const std::size_t c = b.piece.corner[std::size_t(h)];
    if(c != no_corner) in_b.emplace(links.vertex[c], scaled(b, b.piece.mesh.target(h)));
  }
  std::vector<std::pair<Point, Point>> pairs; // (in a, in b)
  std::vector<bool> seen(a.uv.size(), false);
  for(auto h : a.piece.mesh.halfedges()) {
    const std::size_t c = a.piece.corner[std::size_t(h)];
    const auto v = a.piece.mesh.target(h);
    if(c == no_corner || seen[std::size_t(v)]) continue;
    seen[std::size_t(v)] = true;
    const auto it = in_b.find(links.vertex[c]);
    if(it != in_b.end()) pairs.emplace_back(scaled(a, v), it->second);
  }
  if(pairs.size() < 2) return std::numeric_limits<double>::infinity();
  Point ca{0, 0}, cb{0, 0};
  for(const auto& [p, q] : pairs) {
    ca = {ca[0] + p[0], ca[1] + p[1]};
    cb = {cb[0] + q[0], cb[1] + q[1]};
  }
  const double k = 1. / double(pairs.size());
  ca = {ca[0] * k, ca[1] * k};
  cb = {cb[0] * k, cb[1] * k};
  double dot = 0, cross = 0;
  for(const auto& [p, q] : pairs) {
    const double px = p[0] - ca[0], py = p[1] - ca[1], qx = q[0] - cb[0], qy = q[1] - cb[1];
    dot += qx * px + qy * py;
    cross += qx * py - qy * px;
  }
  const double t = std::atan2(cross, dot), cs = std::cos(t), sn = std::sin(t);
  std::vector<Point> points;
  points.reserve(a.uv.size() + b.uv.size());
  for(auto v : a.piece.mesh.vertices()) points.push_back(scaled(a, v));
  for(auto v : b.piece.mesh.vertices()) {
    const Point q = scaled(b, v);
    const double x = q[0] - cb[0], y = q[1] - cb[1];
    points.push_back({ca[0] + cs * x - sn * y, ca[1] + sn * x + cs * y});
  }
  return minimum_area_box_area(points);
}

// A merge is kept only if the merged chart's box is this much of the two charts' boxes or less:
// a merge that does not make room in the packing trades stretch for nothing but one seam.
constexpr double box_gain = 0.95;

// Maps the union of two charts by lscm(), neither split nor repaired: the merge is kept only when
// this map is bijective, under the stretch bound and smaller in a packing than the two charts
// apart. LSCM, whatever the chart method: most merges are tried and refused, and an LSCM solve
// costs a fraction of ABF++'s Newton steps.
inline std::optional<Mapped_chart> map_merged_pair(const Mapped_chart& a, const Mapped_chart& b, const Corner_links& links,
                                                   double maximum_stretch)
{
  std::optional<Chart_piece> u = merged_piece(a.piece, b.piece, links);
  if(!u) return std::nullopt;
  Piece_mesh& m = u->mesh;
  auto uv = m.add_property_map<Piece_mesh::Vertex_index, Piece_kernel::Point_2>("v:atlas_uv", Piece_kernel::Point_2(0, 0)).first;
  const Piece_map map = map_piece(m, uv, Chart_method::lscm, false);
  if(!map.bijective) return std::nullopt;
  Mapped_chart merged;
  merged.figures = measure_piece(*u, uv, map);
  if(!(merged.figures.l2_stretch <= maximum_stretch)) return std::nullopt;
  merged.uv = to_vector(m, uv);
  m.remove_property_map(uv);
  merged.piece = std::move(*u);
  measure_box(merged);
  if(!(merged.box_area <= box_gain * (a.box_area + b.box_area))) return std::nullopt;
  merged.figures.merges = a.figures.merges + b.figures.merges + 1;
  return merged;
}

// Merges neighbouring charts while the rules allow, in place; returns the number of merges.
// `for_each` runs a function on the indices 0..n-1, in any order.
template <typename ForEachIndex>
std::size_t merge_charts(std::vector<Mapped_chart>& charts, const Corner_links& links, double maximum_stretch,
                         const ForEachIndex& for_each)
{
  constexpr std::size_t none = std::size_t(-1);
  const std::size_t n = charts.size();
  if(n < 2 || !std::isfinite(maximum_stretch)) return 0;
  std::vector<std::size_t> chart_of(links.vertex.size(), none); // by input corner
  const auto own_corners = [&](std::size_t k) {
    const Chart_piece& p = charts[k].piece;
    for(std::size_t c : p.corner)
      if(c != no_corner) chart_of[c] = k;
  };
  // a chart's id changes with each merge, so that a failed pair is tried again once it changed
  std::vector<std::size_t> id(n);
  std::vector<double> perimeter(n);
  for(std::size_t k = 0; k < n; ++k) {
    own_corners(k);
    id[k] = k;
    perimeter[k] = border_length(charts[k].piece.mesh);
    if(charts[k].box_area < 0) measure_box(charts[k]);
  }
  std::size_t next_id = n;
  std::vector<bool> alive(n, true);
  std::set<std::pair<std::size_t, std::size_t>> failed, predicted; // by ids: refused, and glued well

  struct Candidate
  {
    double score;
    std::size_t a, b;
  };
  std::vector<Candidate> candidates;
  std::vector<std::pair<std::size_t, double>> shared; // (neighbour, length of the shared border)
  std::size_t merges = 0;
  for(;;) {
    candidates.clear();
    for(std::size_t a = 0; a < n; ++a) {
      if(!alive[a]) continue;
      shared.clear();
      const Piece_mesh& m = charts[a].piece.mesh;
      for(auto h : m.halfedges()) {
        const std::size_t c = charts[a].piece.corner[std::size_t(h)];
        if(c == no_corner || links.opposite[c] == no_corner) continue;
        const std::size_t b = chart_of[links.opposite[c]];
        if(b == a || b < a) continue;
        auto it = std::find_if(shared.begin(), shared.end(), [&](const auto& s) { return s.first == b; });
        if(it == shared.end()) it = shared.insert(shared.end(), {b, 0.});
        it->second += CGAL::Polygon_mesh_processing::edge_length(h, m);
      }
      for(const auto& [b, length] : shared) {
        if(charts[a].piece.importance != charts[b].piece.importance || failed.count({id[a], id[b]})) continue;
        // how much of the shorter border disappears: the merges that round charts off first
        candidates.push_back({length / std::min(perimeter[a], perimeter[b]), a, b});
      }
    }
    if(candidates.empty()) break;
    std::sort(candidates.begin(), candidates.end(), [](const Candidate& x, const Candidate& y) {
      return x.score != y.score ? x.score > y.score : std::make_pair(x.a, x.b) < std::make_pair(y.a, y.b);
    });
    std::vector<bool> taken(n, false);
    std::vector<Candidate> round;
    for(const Candidate& c : candidates) {
      if(taken[c.a] || taken[c.b]) continue;
      // a pair whose glued maps would not gain that much room is not tried
      const std::pair<std::size_t, std::size_t> ids{id[c.a], id[c.b]};
      if(!predicted.count(ids)) {
        if(!(glued_box_area(charts[c.a], charts[c.b], links) <= box_gain * (charts[c.a].box_area + charts[c.b].box_area))) {
          failed.insert(ids);
          continue;
        }
        predicted.insert(ids);
      }
      taken[c.a] = taken[c.b] = true;
      round.push_back(c);
    }
    std::vector<std::optional<Mapped_chart>> merged(round.size());
    for_each(round.size(), [&](std::size_t i) {
      merged[i] = map_merged_pair(charts[round[i].a], charts[round[i].b], links, maximum_stretch);
    });
    for(std::size_t i = 0; i < round.size(); ++i) {
      const std::size_t a = round[i].a, b = round[i].b;
      if(!merged[i]) {
        failed.insert({id[a], id[b]});
        continue;
      }
      charts[a] = std::move(*merged[i]);
      charts[b] = Mapped_chart();
      alive[b] = false;
      own_corners(a);
      id[a] = next_id++;
      perimeter[a] = border_length(charts[a].piece.mesh);
      ++merges;
    }
  }
  std::size_t kept = 0;
  for(std::size_t k = 0; k < n; ++k)
    if(alive[k]) {
      if(kept != k) charts[kept] = std::move(charts[k]);
      ++kept;
    }
  charts.resize(kept);
  return merges;
}

} // namespace internal
} // namespace Mesh_parameterization
} // namespace CGAL

#endif
