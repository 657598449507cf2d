// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// unwrap --atlas: a texture atlas of any mesh (compute_atlas()): charts, a map of each, packing
// into the unit square. The uv of every corner go to run.corner_uv, judged afterwards by the
// tool like any map; the figures of the atlas go to run.atlas (the report's "atlas").

#include "judged_map.h"

#include <CGAL/Mesh_parameterization/atlas.h>

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

namespace unwrap {
namespace {

// The texel density of every face (texels per unit of 3D length: the resolution times the
// square root of its uv area over its 3D area), summarized over the surface by area: its mean,
// and the densities below which 5% and 95% of the area lie. One texel density for all charts
// makes the spread the stretch inside the charts, and the importance where it is given.
Json texel_density(const Mesh& m, const Corner_uv_map& uv, double resolution)
{
  std::vector<std::pair<double, double>> density; // (density, 3D area)
  double total = 0, weighted = 0;
  for(auto f : m.faces()) {
    const auto h = m.halfedge(f);
    const Point_3 &p = m.point(m.source(h)), &q = m.point(m.target(h)), &o = m.point(m.target(m.next(h)));
    const double area = std::sqrt(CGAL::to_double(CGAL::squared_area(p, q, o)));
    const auto &a = get(uv, m.prev(h)), &b = get(uv, h), &c = get(uv, m.next(h));
    const double uv_area = std::abs((b.x() - a.x()) * (c.y() - a.y()) - (c.x() - a.x()) * (b.y() - a.y())) / 2;
    if(!(area > 0) || !std::isfinite(uv_area)) continue;
    const double d = resolution * std::sqrt(uv_area / area);
    density.emplace_back(d, area);
    total += area;
    weighted += d * area;
  }
  Json out = Json::object();
  if(density.empty() || !(total > 0)) return out;
  std::sort(density.begin(), density.end());
  const auto below = [&](double fraction) {
    double sum = 0;
    for(const auto& [d, a] : density) {
      sum += a;
      if(sum >= fraction * total) return d;
    }
    return density.back().first;
  };
  const double p5 = below(0.05), p95 = below(0.95);
  return out.add("mean", weighted / total).add("p5", p5).add("p95", p95).add("spread", p5 > 0 ? p95 / p5 : 0.);
}

} // namespace

MP::Atlas_result unwrap_atlas(const Command_line& cl, Judged_map& run, const Progress& progress)
{
  progress.phase("computing the atlas");
  auto chart = run.mesh.add_property_map<Mesh::Face_index, std::size_t>("f:atlas_chart", 0).first;
  const MP::Segmentation_strategy strategy = cl.charts == "vsa"         ? MP::Segmentation_strategy::vsa
                                             : cl.charts == "features"  ? MP::Segmentation_strategy::features
                                             : cl.charts == "isocharts" ? MP::Segmentation_strategy::iso_charts
                                                                        : MP::Segmentation_strategy::d_charts;
  const auto np = MP::parameters::segmentation_strategy(strategy)
                    .chart_method(cl.method == "lscm" ? MP::Chart_method::lscm : MP::Chart_method::abf_plus_plus)
                    .packing_strategy(cl.packing == "tetris" ? MP::Packing_strategy::tetris : MP::Packing_strategy::raster)
                    .atlas_resolution(cl.resolution)
                    .gutter(cl.gutter)
                    .merge_charts(cl.merge_charts)
                    // the tool judges the whole atlas itself, as every map
                    .check_validity(MP::Validity_check::none);
  MP::Atlas_result r = MP::compute_atlas<CGAL::Parallel_tag>(run.mesh, chart, run.corner_uv, np);
  progress.done();
  run.mesh.remove_property_map(chart);
  if(r.status() != MP::Status::Success && r.status() != MP::Status::Invalid_map) return r;

  Json per_chart = Json::array();
  for(const MP::Atlas_chart& c : r.charts)
    per_chart.push(Json::object()
                     .add("faces", c.faces)
                     .add("area", c.area)
                     .add("l2_stretch", c.l2_stretch)
                     .add("method", c.method)
                     .add("bijective", c.bijective)
                     .add("segmentation_chart", c.segmentation_chart)
                     .add("splits", c.splits)
                     .add("merges", c.merges));
  run.atlas = Json::object()
                .add("strategy", std::string(MP::to_string(strategy)))
                .add("chart_method", cl.method)
                .add("segmentation_charts", r.segmentation.number_of_charts)
                .add("number_of_charts", r.number_of_charts)
                .add("splits_for_validity", r.splits_for_validity)
                .add("splits_for_stretch", r.splits_for_stretch)
                .add("merges", r.merges)
                .add("fallback_charts", r.fallback_charts)
                .add("repaired_charts", r.repaired_charts)
                .add("invalid_charts", r.invalid_charts)
                .add("charts_above_stretch_bound", r.charts_above_stretch_bound)
                .add("l2_stretch", r.l2_stretch)
                .add("seam_length", r.seam_length)
                .add("texel_density", texel_density(run.mesh, run.corner_uv, double(cl.resolution)))
                .add("packing", Json::object()
                                  .add("strategy", r.packing.strategy)
                                  .add("resolution", cl.resolution)
                                  .add("gutter", cl.gutter)
                                  .add("utilization", r.packing.utilization)
                                  .add("rotated_charts", r.packing.rotated_charts))
                .add("per_chart", per_chart);
  Json seconds = Json::object();
  for(const auto& [phase, t] : r.outcome.timings) seconds.add(phase, t);
  run.atlas.add("seconds", seconds);
  return r;
}

} // namespace unwrap
