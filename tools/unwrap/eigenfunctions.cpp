// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// unwrap --eigenfunctions K: the first K non-constant eigenfunctions of the Laplace-Beltrami
// operator of the mesh (laplace_beltrami_eigenfunctions()) instead of a map: the PNG draws each of
// them on the two views, the report gives the eigenvalues and their residuals.

#include "judged_map.h"

#include <CGAL/Mesh_parameterization/IO/render_textured_mesh.h>
#include <CGAL/Mesh_parameterization/spectral/laplace_beltrami_eigenfunctions.h>

#include <chrono>
#include <iostream>

namespace unwrap {

int unwrap_eigenfunctions(const Command_line& cl, const Output_paths& paths, Judged_map& run, const Progress& progress)
{
  auto start = std::chrono::steady_clock::now();
  const auto lap = [&](const std::string& phase) {
    const auto now = std::chrono::steady_clock::now();
    run.seconds.emplace_back(phase, std::chrono::duration<double>(now - start).count());
    start = now;
  };
  progress.phase("computing the eigenfunctions");
  auto phi = run.mesh.add_property_map<Mesh::Vertex_index, std::vector<double>>("v:unwrap_eigenfunctions").first;
  // the constant eigenfunction comes first, and is not drawn
  const MP::Eigenfunctions_result r = MP::laplace_beltrami_eigenfunctions(run.mesh, cl.eigenfunctions + 1, phi);
  progress.done();
  if(!r) fail(exit_unsupported, cl.input + ": " + r.message());
  lap("eigenfunctions");

  progress.phase("writing the outputs");
  Output_files files;
  Json outputs = Json::object();
  if(!paths.png.empty()) {
    std::vector<Mesh::Property_map<Mesh::Vertex_index, double>> functions;
    for(int i = 1; i <= cl.eigenfunctions; ++i) {
      auto f = run.mesh.add_property_map<Mesh::Vertex_index, double>("v:unwrap_eigenfunction_" + std::to_string(i)).first;
      for(const Mesh::Vertex_index v : vertices(run.mesh)) put(f, v, get(phi, v).size() > std::size_t(i) ? get(phi, v)[std::size_t(i)] : 0.);
      functions.push_back(f);
    }
    MP::IO::Render_options options;
    options.view_size = 384; // several rows of two views: a picture of a reasonable size
    write_or_fail(MP::IO::write_vertex_function_views_png(files.stage(paths.png), run.mesh, functions,
                                                          run.mesh.points(), options),
                  paths.png);
    for(auto& f : functions) run.mesh.remove_property_map(f);
    outputs.add("png", paths.png);
  }
  lap("write");
  if(!paths.report.empty()) {
    Json eigenvalues = Json::array(), residuals = Json::array(), library_seconds = Json::object();
    for(const double l : r.eigenvalues) eigenvalues.push(l);
    for(const double e : r.residuals) residuals.push(e);
    for(const auto& [phase, s] : r.outcome.timings) library_seconds.add(snake_case(phase), s);
    Json section = Json::object();
    section.add("requested", cl.eigenfunctions)
      .add("eigenvalues", eigenvalues)
      .add("residuals", residuals)
      .add("solver", r.solver)
      .add("shift", r.shift)
      .add("unknowns", r.unknowns)
      .add("block_steps", r.block_steps)
      .add("restarts", r.restarts)
      .add("seconds", library_seconds);
    const Json report = section_report_json(run, cl, r.outcome, "eigenfunctions", section, outputs);
    if(paths.report != "-") write_report_file(report, paths.report, files);
    files.commit();
    progress.done();
    if(paths.report == "-") write_report_stdout(report);
  } else {
    files.commit();
    progress.done();
  }
  if(!cl.quiet) {
    std::cerr << "unwrap: " << cl.input << " (" << run.stats.faces << " faces): " << r.message() << ", "
              << r.total_time() << " s\n";
    if(!paths.png.empty()) std::cerr << "  eigenfunctions: " << paths.png << '\n';
    if(!paths.report.empty() && paths.report != "-") std::cerr << "  report:         " << paths.report << '\n';
  }
  run.mesh.remove_property_map(phi);
  return exit_success;
}

} // namespace unwrap
