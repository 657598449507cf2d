// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// unwrap --charts: segments the mesh into charts that are topological disks
// (segment_into_charts()) instead of computing a map, and writes the PNG views coloured by chart
// and the report with the figures of every chart. The per-chart maps and their packing into an
// atlas are not here yet.

#include "judged_map.h"

#include <CGAL/Mesh_parameterization/IO/render_textured_mesh.h>
#include <CGAL/Mesh_parameterization/segmentation.h>

#include <chrono>
#include <iostream>

namespace unwrap {

int unwrap_charts(const Command_line& cl, const Output_paths& paths, Judged_map& run, const Progress& progress)
{
  auto start = std::chrono::steady_clock::now();
  const auto lap = [&](const std::string& phase) {
    const auto now = std::chrono::steady_clock::now();
    run.seconds.emplace_back(phase, std::chrono::duration<double>(now - start).count());
    start = now;
  };
  progress.phase("segmenting into charts");
  auto chart = run.mesh.add_property_map<Mesh::Face_index, std::size_t>("f:unwrap_chart", 0).first;
  // "default" is the stretch-bounded default for texturing: Iso-charts, which gave the fewest
  // charts under the bound on every shared closed mesh (manual, "Chart segmentation")
  const MP::Segmentation_strategy strategy = cl.charts == "dcharts"    ? MP::Segmentation_strategy::d_charts
                                             : cl.charts == "features" ? MP::Segmentation_strategy::features
                                             : cl.charts == "vsa"      ? MP::Segmentation_strategy::vsa
                                                                       : MP::Segmentation_strategy::iso_charts;
  const MP::Segmentation_result r =
    MP::segment_into_charts(run.mesh, chart, MP::parameters::segmentation_strategy(strategy));
  progress.done();
  if(!r) fail(exit_unsupported, cl.input + ": " + r.message());
  lap("segmentation");

  progress.phase("writing the outputs");
  Output_files files;
  Json outputs = Json::object();
  if(!paths.png.empty()) {
    write_or_fail(MP::IO::write_chart_views_png(files.stage(paths.png), run.mesh, chart, run.mesh.points()), paths.png);
    outputs.add("png", paths.png);
  }
  lap("write");
  const Json report = paths.report.empty() ? Json() : charts_report_json(run, cl, r, outputs);
  if(!paths.report.empty() && paths.report != "-") write_report_file(report, paths.report, files);
  files.commit();
  progress.done();
  if(paths.report == "-") write_report_stdout(report);
  if(!cl.quiet) {
    std::cerr << "unwrap: " << cl.input << " (" << run.stats.faces << " faces): " << r.message() << " ("
              << cl.charts << "), " << r.total_time() << " s\n";
    if(!paths.png.empty()) std::cerr << "  charts:        " << paths.png << '\n';
    if(!paths.report.empty() && paths.report != "-") std::cerr << "  report:        " << paths.report << '\n';
  }
  run.mesh.remove_property_map(chart);
  return exit_success;
}

} // namespace unwrap
