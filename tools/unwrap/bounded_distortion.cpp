// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// unwrap --bounded-distortion B: charts cut and flattened at once under a bound B on the
// distortion of every face (bounded_distortion_charts(), Sorkine et al. 2002), then packed into
// the unit square (pack_charts()). The uv of every corner go to run.corner_uv, judged afterwards
// by the tool like any map; the figures go to run.atlas (the report's "atlas"), the distortion
// before the packing's one scale.

#include "judged_map.h"

#include <CGAL/Mesh_parameterization/packing.h>
#include <CGAL/Mesh_parameterization/segmentation/bounded_distortion_charts.h>

#include <string>

namespace unwrap {

MP::Outcome unwrap_bounded_distortion(const Command_line& cl, Judged_map& run, const Progress& progress)
{
  progress.phase("growing charts under the distortion bound");
  auto chart = run.mesh.add_property_map<Mesh::Face_index, std::size_t>("f:bounded_distortion_chart", 0).first;
  const MP::Bounded_distortion_result r = MP::bounded_distortion_charts(
    run.mesh, chart, run.corner_uv, MP::parameters::stretch_bound(cl.bounded_distortion));
  if(!r) {
    progress.done();
    run.mesh.remove_property_map(chart);
    return r.outcome;
  }
  progress.phase("packing the charts");
  const MP::Packing_result packing = MP::pack_charts(
    run.mesh, chart, run.corner_uv,
    MP::parameters::packing_strategy(cl.packing == "tetris" ? MP::Packing_strategy::tetris : MP::Packing_strategy::raster)
      .atlas_resolution(cl.resolution)
      .gutter(cl.gutter));
  progress.done();
  run.mesh.remove_property_map(chart);
  if(!packing) return MP::Outcome(packing.status(), "packing: " + packing.message());

  Json per_chart = Json::array();
  for(const MP::Bounded_distortion_chart& c : r.charts)
    per_chart.push(Json::object()
                     .add("faces", c.faces)
                     .add("area", c.area)
                     .add("worst_distortion", c.worst_distortion)
                     .add("mean_distortion", c.mean_distortion));
  run.atlas = Json::object()
                .add("strategy", std::string("bounded-distortion"))
                .add("distortion_bound", r.bound)
                .add("number_of_charts", r.number_of_charts)
                .add("worst_distortion", r.worst_distortion)
                .add("seam_length", r.seam_length)
                .add("packing", Json::object()
                                  .add("strategy", packing.strategy)
                                  .add("resolution", cl.resolution)
                                  .add("gutter", cl.gutter)
                                  .add("utilization", packing.utilization)
                                  .add("rotated_charts", packing.rotated_charts))
                .add("per_chart", per_chart);
  Json seconds = Json::object();
  for(const auto& [phase, t] : r.outcome.timings) seconds.add(phase, t);
  seconds.add("packing", packing.outcome.total_time());
  run.atlas.add("seconds", seconds);
  MP::Outcome out(MP::Status::Success, r.message() + ", packing utilization " + std::to_string(packing.utilization));
  out.timings = r.outcome.timings;
  out.timings.emplace_back("packing", packing.outcome.total_time());
  return out;
}

} // namespace unwrap
