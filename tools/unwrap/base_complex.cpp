// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// unwrap --base-complex N -o BASE.obj MESH: the base complex of MAPS (maps_base_complex()), the
// mesh simplified to N vertices, written to -o (OBJ or OFF), and the place of every input vertex
// on it, written to --locations (default: BASE_locations.txt next to -o), in the format that
// --help and base_complex_help() give.

#include "tool.h"

#include <CGAL/Mesh_parameterization/IO/read_mesh.h>
#include <CGAL/Mesh_parameterization/base_complex/maps_base_complex.h>

#include <CGAL/boost/graph/IO/OBJ.h>
#include <CGAL/boost/graph/IO/OFF.h>

#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>

namespace unwrap {

namespace {

std::string lower_extension(const std::string& path)
{
  std::string e = std::filesystem::path(path).extension().string();
  for(char& c : e) c = char(std::tolower(static_cast<unsigned char>(c)));
  return e;
}

int exit_code_of(MP::Status s)
{
  switch(s) {
    case MP::Status::Success:
    case MP::Status::Not_converged: return exit_success;
    case MP::Status::Invalid_option: return exit_usage;
    default: return exit_unsupported;
  }
}

} // namespace

std::string default_locations_path(const std::string& base_path)
{
  std::filesystem::path p(base_path);
  return (p.parent_path() / (p.stem().string() + "_locations.txt")).string();
}

void check_base_complex_command_line(const Command_line& cl)
{
  if(cl.output.empty()) fail(exit_usage, "--base-complex writes the base mesh to -o FILE.obj (or .off): give -o");
  const std::string e = lower_extension(cl.output);
  if(e != ".obj" && e != ".off") fail(exit_usage, "--base-complex writes the base mesh as OBJ or OFF, not '" + cl.output + "'");
  if(cl.method_given || !cl.method_options_given.empty() || cl.cut != "none" || cl.atlas || !cl.charts.empty() ||
     cl.domain != "plane" || !cl.svg.empty() || !cl.png.empty() || !cl.report.empty() || cl.repair || cl.raw_uv ||
     cl.allow_invalid || cl.color_by_given || !cl.pin_indices.empty() || !cl.corner_indices.empty() ||
     !cl.constraints_file.empty() || !cl.output_dir.empty() || cl.packing_given || cl.eigenfunctions > 0 ||
     cl.bounded_distortion > 0)
    fail(exit_usage, "--base-complex computes no uv map: it reads -o, --locations and -q only");
}

std::string base_complex_help()
{
  return "write the base complex of MAPS (Lee et al. 1998): the mesh simplified by edge collapses to N vertices "
         "(input vertices, N from 4 to the number of vertices), written to -o BASE.obj or BASE.off, and the place of "
         "every input vertex on it, each removed one-ring flattened by the z^a map, written to --locations (default "
         "BASE_locations.txt next to -o): lines starting with # are comments, then one line per input vertex in the "
         "file's order, 'f a b c wa wb wc': f the 0-based face of the base mesh, a b c its 0-based vertices in the "
         "order of the base file, wa wb wc their barycentric coordinates, in [0, 1], summing to 1 (a base vertex "
         "has 1 at its own corner); exit 0 also when the simplification stops above N (a warning says so), 1 for N "
         "out of range, 3 for a mesh the method does not take (not a connected manifold triangle mesh)";
}

int unwrap_base_complex(const Command_line& cl)
{
  const std::string locations_path = cl.locations.empty() ? default_locations_path(cl.output) : cl.locations;
  Output_paths paths;
  paths.obj = cl.output;
  check_output_paths(cl.input, paths);
  for(const auto& [what, other] : {std::pair<std::string, std::string>{"the input", cl.input}, {"the base mesh (-o)", cl.output}}) {
    std::error_code ec;
    if(locations_path == other || std::filesystem::equivalent(locations_path, other, ec))
      fail(exit_usage, "the locations '" + locations_path + "' and " + what + " '" + other +
                         "' are the same file: choose another output name");
  }
  const Progress progress(!cl.quiet && isatty(fileno(stderr)));

  progress.phase("reading " + cl.input);
  Mesh mesh;
  MP::Outcome read;
  try {
    read = MP::IO::read_mesh(cl.input, mesh);
  } catch(const std::bad_alloc&) {
    fail(exit_unreadable, "cannot read '" + cl.input + "': memory ran out reading it");
  }
  if(!read) fail(read.status() == MP::Status::Unreadable_input ? exit_unreadable : exit_unsupported, read.message());

  progress.phase("simplifying");
  Mesh base;
  auto location = mesh.add_property_map<Vertex, MP::Base_location<Mesh>>("v:base_location").first;
  const MP::Base_complex_result r = MP::maps_base_complex(mesh, cl.base_complex, base, location);
  if(r.status() != MP::Status::Success && r.status() != MP::Status::Not_converged)
    fail(exit_code_of(r.status()), cl.input + ": " + r.message());

  progress.phase("writing the outputs");
  Output_files files;
  {
    std::ofstream os(files.stage(cl.output));
    const bool ok = lower_extension(cl.output) == ".off"
                      ? CGAL::IO::write_OFF(os, base, CGAL::parameters::stream_precision(17))
                      : CGAL::IO::write_OBJ(os, base, CGAL::parameters::stream_precision(17));
    os.close();
    write_or_fail(ok && !os.fail(), cl.output);
  }
  {
    std::ofstream os(files.stage(locations_path));
    os << "# unwrap --base-complex " << cl.base_complex << " " << cl.input << "\n"
       << "# " << r.input_vertices << " input vertices on a base mesh of " << r.base_vertices << " vertices and "
       << r.base_faces << " faces (" << cl.output << ")\n"
       << "# one line per input vertex, in the order of the input file: f a b c wa wb wc\n"
       << "# f: 0-based base face; a b c: its 0-based base vertices; wa wb wc: their barycentric coordinates\n"
       << std::setprecision(17);
    for(Vertex v : mesh.vertices()) {
      const auto& [f, w] = location[v];
      if(f == Mesh::null_face()) {
        os << "-1 -1 -1 -1 0 0 0\n"; // an isolated vertex, which no face holds
        continue;
      }
      const auto h = base.halfedge(f);
      os << std::size_t(f) << ' ' << std::size_t(base.source(h)) << ' ' << std::size_t(base.target(h)) << ' '
         << std::size_t(base.target(base.next(h))) << ' ' << w[0] << ' ' << w[1] << ' ' << w[2] << '\n';
    }
    os.close();
    write_or_fail(!os.fail(), locations_path);
  }
  files.commit();
  progress.done();

  if(!cl.quiet) {
    std::cerr << "unwrap: " << cl.input << " (" << r.input_vertices << " vertices): base complex of " << r.base_vertices
              << " vertices and " << r.base_faces << " faces, " << r.total_time() << " s (";
    for(std::size_t k = 0; k < r.outcome.timings.size(); ++k)
      std::cerr << (k ? ", " : "") << r.outcome.timings[k].first << ' ' << r.outcome.timings[k].second << " s";
    std::cerr << ")\n  base mesh: " << cl.output << "\n  locations: " << locations_path << '\n';
  }
  if(r.status() == MP::Status::Not_converged) std::cerr << "unwrap: warning: " << r.message() << '\n';
  return exit_success;
}

} // namespace unwrap
