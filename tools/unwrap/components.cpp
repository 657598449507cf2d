// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A mesh of several connected components: each component is copied into a mesh of its own, cut
// (with --cut) and unwrapped by the method like a mesh of one component; the layouts (charts)
// are then scaled to the same texel density (uv area equal to 3D area), turned counterclockwise
// and placed side by side in shelves with a gap between them, so that the charts cannot overlap
// and the tool judges the whole layout as one map.

#include "unwrap.h"

#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/boost/graph/Face_filtered_graph.h>
#include <CGAL/boost/graph/copy_face_graph.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iterator>
#include <limits>

namespace unwrap {
namespace {

using Halfedge = Mesh::Halfedge_index;

// One component, unwrapped: the uv of the corners of the input it covers (by halfedge of the
// input with a face), and its 3D area.
struct Chart
{
  std::vector<std::pair<Halfedge, Point_2>> corners;
  double area_3d = 0;
  double xmin = 0, ymin = 0, width = 0, height = 0; // bounding box once scaled
};

// The signed uv area of a chart: the corners come three by three, in the order of the faces.
double uv_area(const Chart& c)
{
  double a = 0;
  for(std::size_t i = 0; i + 2 < c.corners.size(); i += 3) {
    const Point_2 &p = c.corners[i].second, &q = c.corners[i + 1].second, &r = c.corners[i + 2].second;
    a += ((q.x() - p.x()) * (r.y() - p.y()) - (r.x() - p.x()) * (q.y() - p.y())) / 2;
  }
  return a;
}

// Scales the chart so that its uv area is its 3D area, mirrors it if it came out clockwise
// (every method orients its faces alike within a chart, not across charts), and records its
// bounding box. A chart whose area is zero or not finite is left as it is: the judge reports it.
void normalize(Chart& c)
{
  const double a = uv_area(c);
  if(std::isfinite(a) && a != 0 && c.area_3d > 0) {
    const double s = std::sqrt(c.area_3d / std::abs(a));
    for(auto& corner : c.corners)
      corner.second = Point_2((a < 0 ? -s : s) * corner.second.x(), s * corner.second.y());
  }
  double xmin = std::numeric_limits<double>::infinity(), ymin = xmin, xmax = -xmin, ymax = -xmin;
  for(const auto& corner : c.corners) {
    const Point_2& p = corner.second;
    if(!std::isfinite(p.x()) || !std::isfinite(p.y())) continue;
    xmin = std::min(xmin, p.x()), xmax = std::max(xmax, p.x());
    ymin = std::min(ymin, p.y()), ymax = std::max(ymax, p.y());
  }
  if(xmin > xmax) xmin = xmax = ymin = ymax = 0;
  c.xmin = xmin, c.ymin = ymin, c.width = xmax - xmin, c.height = ymax - ymin;
}

// Shelf packing: the charts, tallest first, left to right in rows about as wide as the square
// root of their total box area (so that the layout is roughly square), a gap around each.
void place_side_by_side(std::vector<Chart>& charts)
{
  double box_area = 0, widest = 0, total_3d = 0;
  for(const Chart& c : charts) box_area += c.width * c.height, widest = std::max(widest, c.width), total_3d += c.area_3d;
  const double gap = 0.02 * std::sqrt(total_3d / double(charts.size()));
  const double row_width = std::max(widest, std::sqrt(box_area) * 1.2);
  std::vector<std::size_t> order(charts.size());
  for(std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return charts[a].height > charts[b].height; });
  double x = 0, y = 0, shelf_height = 0;
  for(std::size_t i : order) {
    Chart& c = charts[i];
    if(x > 0 && x + c.width > row_width) x = 0, y += shelf_height + gap, shelf_height = 0;
    const double dx = x - c.xmin, dy = y - c.ymin;
    for(auto& corner : c.corners) corner.second = Point_2(corner.second.x() + dx, corner.second.y() + dy);
    x += c.width + gap;
    shelf_height = std::max(shelf_height, c.height);
  }
}

// Adds `seconds` to the phase `name` of `timings`: the phases of all components are summed.
void add_time(std::vector<std::pair<std::string, double>>& timings, const std::string& name, double seconds)
{
  auto same = std::find_if(timings.begin(), timings.end(), [&](const auto& t) { return t.first == name; });
  if(same == timings.end()) timings.emplace_back(name, seconds);
  else same->second += seconds;
}

// Adds the figures and timings of one component's run to the whole run's.
void accumulate(Method_result& whole, const Method_result& part, std::size_t k, std::size_t n)
{
  MP::Result& w = whole.result;
  const MP::Result& p = part.result;
  if(k == 0) w.method = p.method, w.solver = p.solver;
  w.unknowns += p.unknowns;
  w.nonzeros += p.nonzeros;
  w.iterations = std::max(w.iterations, p.iterations);
  w.negative_weights += p.negative_weights;
  for(const auto& t : p.outcome.timings) add_time(w.outcome.timings, t.first, t.second);
  const std::string prefix = "component_" + std::to_string(k + 1) + "_of_" + std::to_string(n) + "_";
  for(const auto& f : part.figures) whole.figures.emplace_back(prefix + f.first, f.second);
  for(const auto& f : part.words) whole.words.emplace_back(prefix + f.first, f.second);
  if(p.status() == MP::Status::Not_converged && w.status() == MP::Status::Success)
    w.fail(MP::Status::Not_converged, "component " + std::to_string(k + 1) + " of " + std::to_string(n) + ": " + p.message());
}

} // namespace

Method_result unwrap_components(const Mesh& mesh, const std::string& how, const Method& method,
                                const Method_options& options, const Progress& progress,
                                Mesh::Property_map<Halfedge, Point_2> corner_uv, Cut_mesh& cuts)
{
  if(!options.pins.empty() || !options.corners.empty() || !options.constraints.empty())
    return Method_result(MP::Result(MP::Status::Invalid_option,
                                    "--pin, --corners and --constraints name vertices of the input; they cannot be "
                                    "used on a mesh of several components, which are unwrapped one by one"));
  auto component = get(CGAL::dynamic_face_property_t<std::size_t>(), mesh);
  const std::size_t n = CGAL::Polygon_mesh_processing::connected_components(mesh, component);
  Method_result whole{MP::Result()};
  whole.figures.emplace_back("components", double(n));
  cuts = Cut_mesh();
  cuts.cut.components = n;
  std::vector<Chart> charts(n);
  for(std::size_t k = 0; k < n; ++k) {
    const std::string which = "component " + std::to_string(k + 1) + " of " + std::to_string(n);
    // the component in a mesh of its own, and for each of its halfedges the input's
    CGAL::Face_filtered_graph<Mesh> filtered(mesh, k, component);
    Mesh piece;
    std::vector<std::pair<Halfedge, Halfedge>> copied; // (input, piece)
    CGAL::copy_face_graph(filtered, piece, CGAL::parameters::halfedge_to_halfedge_output_iterator(std::back_inserter(copied)));
    std::vector<Halfedge> input_of(piece.number_of_halfedges());
    for(const auto& [from, to] : copied) input_of[std::size_t(to)] = from;
    const std::string size = " (" + std::to_string(piece.number_of_faces()) + " faces)";

    Cut_mesh cut;
    const bool cutting = how != "none";
    if(cutting) {
      progress.phase(which + ": cutting into a disk");
      const auto start = std::chrono::steady_clock::now();
      if(const MP::Outcome c = cut_into_disk(piece, how, cut); !c)
        return Method_result(MP::Result(c.status(), which + size + ": " + c.message()));
      add_time(whole.result.outcome.timings, "cut",
               std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
      MP::Cut_result& sum = cuts.cut;
      sum.cut_edges += cut.cut.cut_edges;
      sum.cut_length += cut.cut.cut_length;
      sum.border_length += cut.cut.border_length;
      sum.genus += cut.cut.genus;
      sum.border_loops += cut.cut.border_loops;
      sum.steps += cut.cut.steps;
      cuts.worst_stretch.insert(cuts.worst_stretch.end(), cut.worst_stretch.begin(), cut.worst_stretch.end());
    }
    Mesh& unwrapped = cutting ? cut.mesh : piece;
    Vertex_uv_map uv = unwrapped.add_property_map<Vertex, Point_2>("v:uv", Point_2(0, 0)).first;
    Method_result run = method.run(unwrapped, uv, options, progress);
    if(!run.result && run.result.status() != MP::Status::Not_converged) {
      run.result.fail(run.result.status(), which + size + ": " + run.result.message());
      return run;
    }
    accumulate(whole, run, k, n);
    Chart& chart = charts[k];
    for(auto f : faces(unwrapped))
      for(Halfedge h : CGAL::halfedges_around_face(unwrapped.halfedge(f), unwrapped)) {
        const Halfedge in_piece = cutting ? cut.original[std::size_t(h)] : h;
        chart.corners.emplace_back(input_of[std::size_t(in_piece)], get(uv, target(h, unwrapped)));
      }
    chart.area_3d = CGAL::Polygon_mesh_processing::area(piece);
    normalize(chart);
  }
  place_side_by_side(charts);
  for(const Chart& c : charts)
    for(const auto& [h, p] : c.corners) put(corner_uv, h, p);
  return whole;
}

} // namespace unwrap
