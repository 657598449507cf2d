// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// What the read, compute and judge steps of the unwrap tool (main.cpp) hand to the writers of
// the outputs (outputs.cpp) and of the report (report.cpp): the input mesh and its figures, the
// uv of every face corner, how they were computed, and the verdict of the judges.

#ifndef CGAL_MESH_PARAMETERIZATION_TOOLS_UNWRAP_JUDGED_MAP_H
#define CGAL_MESH_PARAMETERIZATION_TOOLS_UNWRAP_JUDGED_MAP_H

#include "json.h"
#include "tool.h"

#include <CGAL/Mesh_parameterization/IO/mesh_repair_report.h>
#include <CGAL/Mesh_parameterization/metrics/distortion_metrics.h>
#include <CGAL/Mesh_parameterization/atlas/atlas_result.h>
#include <CGAL/Mesh_parameterization/segmentation/segmentation_result.h>
#include <CGAL/Mesh_parameterization/validity/uv_validity.h>

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace unwrap {

using Corner_uv_map = Mesh::Property_map<Mesh::Halfedge_index, Point_2>;
using Face_distortion_map = Mesh::Property_map<Mesh::Face_index, MP::Face_distortion>;
using Sphere_point_map = Mesh::Property_map<Vertex, Point_3>;

/// The figures of the input mesh for the report and the error hints.
struct Input_stats
{
  std::size_t vertices = 0, isolated_vertices = 0, faces = 0, edges = 0, border_loops = 0, components = 0;
  std::size_t non_triangle_faces = 0;
  long euler_characteristic = 0, genus = 0;
};

/// A run of the tool once the map is judged.
struct Judged_map
{
  Mesh mesh;                 // as read; never changed but for property maps
  Corner_uv_map corner_uv;   // the uv of every face corner, read or computed
  Input_stats stats;
  std::optional<MP::IO::Mesh_repair_report> repair; // with --repair: what it changed
  MP::Result result;         // of the method (its status: success or not-converged)
  Json method_figures = Json::object();
  Json cut = Json::object(); // the figures of --cut, empty without it
  Json atlas = Json::object(); // the figures of --atlas, empty without it
  Json sphere = Json::object(); // the figures of --domain sphere, empty without it
  std::optional<Sphere_point_map> sphere_points; // --domain sphere: the point of each vertex on the sphere
  bool sphere_bijective = true; // --domain sphere: the spherical judge's verdict
  Json global = Json::object(); // the figures of --global, empty without it
  std::vector<Vertex> global_zeros; // --global: the zeros of the holomorphic form
  std::optional<std::size_t> global_flips_away_from_zeros; // --global: the verdict's count
  Json cones = Json::object(); // the figures of --cones, empty without it
  std::vector<Vertex> cone_vertices; // --cones: the cones, marked in the SVG
  MP::Uv_validity<Mesh> validity;  // the exact check, in full (overlaps included)
  MP::Distortion_metrics metrics;
  Face_distortion_map face_distortion;
  std::vector<Mesh::Face_index> marked; // the faces at fault, red in the pictures
  std::vector<std::pair<std::string, double>> seconds; // the tool's phases, in order

  // a global map winds around the zeros of its form: valid when no face away from them is
  // flipped or degenerate (overlaps are its nature)
  bool valid() const
  {
    if(global_flips_away_from_zeros) return *global_flips_away_from_zeros == 0 && validity.degenerate_faces.empty();
    return validity.is_bijective() && sphere_bijective;
  }
};

/// The status the report gives and the exit code that goes with it, which always agree:
/// invalid-map (exit 5, 0 with --allow-invalid) when the judges find the map not valid, else
/// the method's status, success or not-converged (exit 0).
struct Verdict
{
  MP::Status status;
  std::string message;
  int exit_code;
};

Verdict verdict_of(const Judged_map& run, bool allow_invalid);

/// faces in at least one overlapping pair
std::size_t overlapping_faces(const MP::Uv_validity<Mesh>& v);

/// Writes the OBJ (with its MTL and texture), the SVG and the PNG that were asked for, each to
/// its staged name (outputs.cpp); returns the "outputs" object of the report.
Json write_outputs(Judged_map& run, const Command_line& cl, const Method& method, const Output_paths& paths,
                   Output_files& files);

/// The JSON report (report.cpp).
Json report_json(const Judged_map& run, const Command_line& cl, const Method& method, const Verdict& verdict,
                 const Json& outputs);

/// Writes the report to the staged name of `path` among `files`, or to stdout (main.cpp).
void write_report_file(const Json& report, const std::string& path, Output_files& files);
void write_report_stdout(const Json& report);

/// --charts: segments run.mesh (read) into charts, writes the PNG coloured by chart and the report
/// that were asked for (charts.cpp); returns the exit code. The read phase is in run.seconds.
int unwrap_charts(const Command_line& cl, const Output_paths& paths, Judged_map& run, const Progress& progress);

/// --eigenfunctions K: the first K non-constant Laplace-Beltrami eigenfunctions of run.mesh (read),
/// the PNG that draws them and the report that were asked for (eigenfunctions.cpp); returns the
/// exit code.
int unwrap_eigenfunctions(const Command_line& cl, const Output_paths& paths, Judged_map& run, const Progress& progress);

/// --atlas: computes the atlas of run.mesh into run.corner_uv and its figures into run.atlas
/// (atlas.cpp); returns the library's result, which the caller turns into an exit code when it
/// failed.
MP::Atlas_result unwrap_atlas(const Command_line& cl, Judged_map& run, const Progress& progress);

/// --bounded-distortion B: cuts and flattens run.mesh into charts under the bound B, packs them
/// into run.corner_uv and writes their figures into run.atlas (bounded_distortion.cpp); returns
/// the library's outcome, which the caller turns into an exit code when it failed.
MP::Outcome unwrap_bounded_distortion(const Command_line& cl, Judged_map& run, const Progress& progress);

/// --domain sphere (sphere.cpp): maps run.mesh onto the unit sphere by the sphere method
/// cl.method into run.sphere_points, its octahedral unfolding into run.corner_uv, its figures
/// into run.result and run.sphere; fails with exit_unsupported (what to try) on a mesh that is
/// not a closed surface of genus 0.
void unwrap_sphere(const Command_line& cl, Judged_map& run, const Progress& progress);

/// --global conformal (global.cpp): Gu & Yau's global conformal map of run.mesh into
/// run.corner_uv, its figures into run.result and run.global; fails with exit_unsupported on a
/// mesh with a border or of genus 0.
void unwrap_global(const Command_line& cl, Judged_map& run, const Progress& progress);

/// --global, once the map is judged: counts the flipped faces that touch no zero of the form
/// (the verdict of a global map) into run.
void judge_global_map(Judged_map& run);
/// --cones (methods_free_border.cpp): the cones of cl.cones (placed by place_cones(), or read
/// from a file) on run.mesh, a closed genus-0 mesh or a disk, the mesh cut through them and
/// mapped by boundary_first_flattening_with_cones() into run.corner_uv, its figures into
/// run.result and run.cones; fails with the exit code of the failure (exit_usage for a bad file
/// or count, exit_unsupported for a mesh it does not take).
void unwrap_cones(const Command_line& cl, Judged_map& run, const Progress& progress);

/// --sphere: writes run.mesh with the vertices at run.sphere_points, same faces, the vertices in
/// the file's order (sphere.cpp); false if a write fails.
bool write_sphere_obj(const std::string& path, const Judged_map& run);

/// The JSON report of a run that computes no map but the figures of `section` (report.cpp): the
/// status of `outcome`, the input, `section` under `key`, the tool's seconds and the outputs.
Json section_report_json(const Judged_map& run, const Command_line& cl, const MP::Outcome& outcome,
                         const std::string& key, Json section, const Json& outputs);

/// The JSON report of --charts (report.cpp): the input, the segmentation and its charts.
Json charts_report_json(const Judged_map& run, const Command_line& cl, const MP::Segmentation_result& r,
                        const Json& outputs);

} // namespace unwrap

#endif
