// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The linear free-border methods of the unwrap tool (course 4.3): LSCM, the discrete conformal
// map with its intrinsic family, and the spectral conformal map, which take any connected mesh
// with a border, several border loops included; boundary first flattening, on a disk; and the
// ISOMAP map of a disk (spectral, course 8.3), which the same disks take. And --cones, boundary
// first flattening with cone singularities: the cones placed (place_cones()) or read from a file
// (read_cones_file() gives the format), the mesh cut through them and mapped per corner.

#include "judged_map.h"

#include <CGAL/Mesh_parameterization/angle_space/abf_plus_plus_with_cones.h>
#include <CGAL/Mesh_parameterization/free_border.h>
#include <CGAL/Mesh_parameterization/spectral/isomap_map.h>

#include <CGAL/boost/graph/helpers.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <sstream>

namespace unwrap {

// the figures of an angle-space run for the report (methods_angle_space.cpp)
Method_result with_angle_space_figures(const MP::Angle_space_result& r);

namespace {

const Register_method lscm{{
  .name = "lscm",
  .summary = "least squares conformal map, Levy et al. 2002; two pins (course 4.3)",
  .details = "The conformal energy of the piecewise-linear map minimized with two vertices pinned (by default "
             "the ends of a diameter of the longest border loop); one sparse Cholesky factorization of the "
             "complex Hermitian system. The free border may overlap itself: the judge says so. --constraints FILE "
             "sends vertices and points inside faces to given uv, exactly or (soft) in the least-squares "
             "sense; the report gives each one's residual.",
  .needs = Needs::border,
  .options = {"pin", "constraints"},
  .order = 100,
  .run = [](const Mesh& mesh, Vertex_uv_map uv, const Method_options& o, const Progress& p) {
    p.phase("solving the LSCM system");
    // an empty range of pins means the default ones (the ends of a border diameter), and an
    // empty range of constraints none
    Method_result r = MP::lscm(
      mesh, uv, MP::parameters::pins(o.pins).constraints(o.constraints).check_validity(MP::Validity_check::none));
    add_constraint_figures(mesh, uv, o, r);
    return r;
  }}};

const Register_method dcp{{
  .name = "dcp",
  .summary = "discrete conformal map with a free border, Desbrun et al. 2002 (course 4.3)",
  .details = "The discrete conformal energy with a free border and two pins; --lambda below 1 (but above 0: a "
             "free border needs a conformal part) mixes in the discrete authalic energy. With lambda 1 the "
             "map is the LSCM one.",
  .needs = Needs::border,
  .options = {"pin", "lambda", "constraints"},
  .order = 101,
  .run = [](const Mesh& mesh, Vertex_uv_map uv, const Method_options& o, const Progress& p) {
    p.phase("solving the discrete conformal system");
    Method_result r = MP::discrete_conformal_map(
      mesh, uv,
      MP::parameters::pins(o.pins).constraints(o.constraints).conformal_weight(o.lambda).check_validity(
        MP::Validity_check::none));
    add_constraint_figures(mesh, uv, o, r);
    return r;
  }}};

const Register_method spectral{{
  .name = "spectral-conformal",
  .summary = "spectral conformal map, Mullen et al. 2008: no pins, a generalized eigenvector",
  .details = "The conformal energy minimized under a unit-norm constraint instead of pins: the Fiedler "
             "vector of a generalized eigenproblem, found by inverse iteration (--iterations, --tolerance).",
  .needs = Needs::border,
  .options = {"iterations", "tolerance"},
  .order = 102,
  .run = [](const Mesh& mesh, Vertex_uv_map uv, const Method_options& o, const Progress& p) {
    p.phase("inverse iteration for the spectral conformal map");
    // the library's defaults, written here because the tool passes both parameters always
    return MP::spectral_conformal_map(
      mesh, uv,
      MP::parameters::maximum_iterations(o.iterations.value_or(200))
        .tolerance(o.tolerance.value_or(1e-10))
        .iteration_callback([&p](std::size_t k, double rayleigh) { p.iteration("inverse iteration", k, rayleigh); })
        .check_validity(MP::Validity_check::none));
  }}};

const Register_method bff{{
  .name = "bff",
  .summary = "boundary first flattening, Sawhney & Crane 2017: border free, circle, polygon",
  .details = "A conformal map whose border is chosen: without --border, free with the least area distortion (the "
             "border edges keep their lengths); --border circle, a disk; --border square or polygon (--polygon, "
             "--corners), the polygon's angles at the corner vertices and straight sides, whose lengths the "
             "conformal map gives. One Cholesky factorization of the interior cotangent Laplacian, and one of "
             "the grounded full one for a circle or a polygon; the interior is the harmonic extension of the "
             "border curve. --cones auto|N|FILE adds cone singularities (closed genus-0 meshes and disks, no "
             "--cut): the mesh is cut through its cones and the map, one uv per corner, is seamless up to "
             "rotation along the cut.",
  .needs = Needs::disk,
  .options = {"border", "polygon", "corners"},
  .order = 103,
  .run = [](const Mesh& mesh, Vertex_uv_map uv, const Method_options& o, const Progress& p) -> Method_result {
    p.phase("boundary first flattening");
    const auto no_check = MP::parameters::check_validity(MP::Validity_check::none);
    if(!o.border_given) return MP::boundary_first_flattening(mesh, uv, no_check);
    // --border projected is refused by the method, with its message
    return MP::boundary_first_flattening(mesh, uv, no_check.border_shape(border_shape_of(o)).corners(o.corners));
  }}};

const Register_method isomap{{
  .name = "isomap",
  .summary = "ISOMAP, Zigelman et al. 2002: scaling of geodesic distances (course 8.3)",
  .details = "Classical multidimensional scaling of the shortest-path distances along the edges, in its landmark "
             "form: 64 landmarks by farthest-point sampling, a Dijkstra search from each, every vertex placed by "
             "its distances to them. Nearly an isometry on a developable disk; on a curved one no map is, and "
             "this one may fold where the surface is far from developable (the judge says so).",
  .needs = Needs::disk,
  .options = {},
  .order = 104,
  .run = [](const Mesh& mesh, Vertex_uv_map uv, const Method_options&, const Progress& p) -> Method_result {
    p.phase("landmark multidimensional scaling");
    return MP::isomap_map(mesh, uv, MP::parameters::check_validity(MP::Validity_check::none));
  }}};

using Cone_list = std::vector<std::pair<Vertex, double>>;

// --cones auto: 8 cones on a closed mesh (as the example bff_cones.cpp), where the cones take all
// of its curvature, 3 on a disk, whose free border takes a part of it (8 cones fold the map of
// data/nefertiti.off, 3 do not); fewer on a mesh too small for them: a closed mesh takes 3 to
// n - 1 cones, a disk at most its interior vertices.
std::size_t default_cone_count(const Mesh& mesh, bool closed)
{
  std::size_t vertices = 0, interior = 0;
  for(auto v : mesh.vertices())
    if(!mesh.is_isolated(v)) ++vertices, interior += !CGAL::is_border(v, mesh);
  if(closed) return std::max<std::size_t>(3, std::min<std::size_t>(8, vertices > 0 ? vertices - 1 : 0));
  return std::min<std::size_t>(3, interior);
}

// --cones FILE: one cone a line, `VERTEX_INDEX ANGLE_RADIANS` (the vertex 0-based, in the file's
// order; the angle positive, radians); `#` starts a comment, blank lines are skipped. Fails with
// exit_usage, naming the line, on a line that is not right.
Cone_list read_cones_file(const std::string& path, const Mesh& mesh)
{
  std::ifstream in(path);
  if(!in) fail(exit_usage, "--cones: cannot read the file '" + path + "' (--cones takes auto, a number of cones or a file)");
  Cone_list cones;
  std::string line;
  for(std::size_t number = 1; std::getline(in, line); ++number) {
    std::istringstream words(line.substr(0, line.find('#')));
    std::vector<std::string> w;
    for(std::string word; words >> word;) w.push_back(word);
    if(w.empty()) continue;
    auto refuse = [&](const std::string& why) {
      fail(exit_usage, "--cones: " + path + ":" + std::to_string(number) + ": " + why);
    };
    if(w.size() != 2) refuse("expected 'VERTEX_INDEX ANGLE_RADIANS'");
    if(w[0].find_first_not_of("0123456789") != std::string::npos)
      refuse("the vertex index '" + w[0] + "' is not a non-negative integer");
    if(w[0].size() > 18 || std::stoull(w[0]) >= mesh.number_of_vertices())
      refuse("vertex " + w[0] + " does not exist (the mesh has " + std::to_string(mesh.number_of_vertices()) +
             " vertices)");
    char* end = nullptr;
    errno = 0;
    const double angle = std::strtod(w[1].c_str(), &end);
    if(*end != '\0' || errno == ERANGE || !std::isfinite(angle))
      refuse("the cone angle '" + w[1] + "' is not a finite number (radians)");
    if(!(angle > 0)) refuse("the cone angle " + w[1] + " is not positive");
    cones.emplace_back(Vertex(static_cast<Mesh::size_type>(std::stoull(w[0]))), angle);
  }
  return cones;
}

// The exit code and the message of a failure of the cone placement or of the map; the cones of
// the command line (a count or a file) make an Invalid_option the user's.
[[noreturn]] void fail_cones(const MP::Outcome& o, bool cones_given, const std::string& input)
{
  int code = exit_unsupported;
  std::string hint;
  switch(o.status()) {
    case MP::Status::Invalid_option: code = cones_given ? exit_usage : exit_unsupported; break;
    case MP::Status::Solver_failure:
    case MP::Status::Solver_not_applicable:
      code = exit_solver_failure;
      hint = "the mesh may have degenerate or nearly degenerate faces";
      break;
    case MP::Status::Not_a_sphere:
    case MP::Status::Not_a_disk:
    case MP::Status::Several_borders:
      hint = "--cones takes a closed genus-0 mesh or a disk; for another mesh, cut it (--cut tree, without --cones) "
             "or make an atlas (--atlas)";
      break;
    case MP::Status::Not_triangle_mesh: hint = "triangulate it first (CGAL::Polygon_mesh_processing::triangulate_faces)"; break;
    default: break;
  }
  fail(code, input + ": " + o.message() + (hint.empty() ? "" : "; " + hint));
}

// The result `r` of a map with cones (bff or abf++), its cone figures `cut` and the method's
// figures for the report, into run.
void record_cone_map(const MP::Result& r, const MP::Cone_map_figures& cut, const Method_result& figures,
                     const Cone_list& cones, bool placed, const Json& placement,
                     const std::vector<std::pair<std::string, double>>& placement_timings, const Command_line& cl,
                     Judged_map& run)
{
  run.result = r;
  run.result.outcome.timings.insert(run.result.outcome.timings.begin(), placement_timings.begin(), placement_timings.end());
  for(const auto& [name, value] : figures.figures) run.method_figures.add(name, value);
  Json list = Json::array();
  run.cone_vertices.clear();
  for(const auto& [v, angle] : cones) {
    list.push(Json(Json::Object{{"vertex", std::size_t(v)}, {"angle", angle}}));
    run.cone_vertices.push_back(v);
  }
  run.cones = Json::object()
                .add("source", placed ? (cl.cones == "auto" ? "auto" : "count") : "file")
                .add("count", cut.cones)
                .add("cones", list)
                .add("seam_edges", cut.cut_edges)
                .add("seam_length", cut.cut_length)
                .add("seam_residual", cut.seam_residual)
                .add("cone_angle_residual", cut.cone_angle_residual)
                .add("uv_diagonal", cut.uv_diagonal)
                .add("placement", placement);
}

} // namespace

void unwrap_cones(const Command_line& cl, Judged_map& run, const Progress& progress)
{
  const Mesh& mesh = run.mesh;
  if(run.stats.components > 1)
    fail(exit_unsupported, cl.input + ": the mesh has " + std::to_string(run.stats.components) +
                             " connected components; --cones takes one, a closed genus-0 mesh or a disk (try --atlas)");
  const bool placed = !cl.cones_from_file();
  Cone_list cones;
  Json placement = Json::object();
  std::vector<std::pair<std::string, double>> placement_timings;
  if(placed) {
    std::size_t count = 0;
    if(cl.cones == "auto") count = default_cone_count(mesh, run.stats.border_loops == 0);
    else if(cl.cones.size() > 9) fail(exit_usage, "--cones " + cl.cones + ": too many cones");
    else count = std::stoul(cl.cones);
    progress.phase("placing " + std::to_string(count) + " cones");
    const MP::Cone_placement_result p = MP::place_cones(mesh, count, std::back_inserter(cones));
    if(!p) fail_cones(p.outcome, cl.cones != "auto", cl.input);
    placement.add("solves", p.solves)
      .add("largest_scale_factor", p.largest_scale_factor)
      .add("total_curvature", p.total_curvature);
    for(const auto& [phase, seconds] : p.outcome.timings) placement_timings.emplace_back("placement " + phase, seconds);
  } else {
    cones = read_cones_file(cl.cones, mesh);
  }
  // the tool judges the map itself, on the corners it writes; bff or abf++ (check_cones_command_line())
  if(cl.method == "abf++") {
    progress.phase("ABF++ with " + std::to_string(cones.size()) + " cones");
    const MP::Cone_angle_space_result r = MP::abf_plus_plus_with_cones(
      mesh, cones, run.corner_uv,
      MP::parameters::check_validity(MP::Validity_check::none).iteration_callback([&](std::size_t k, double gradient) {
        progress.iteration("ABF++ gradient norm", k, gradient);
      }));
    progress.done();
    // Not_converged: the uv of the last angles are written, and judged
    if(r.status() != MP::Status::Success && r.status() != MP::Status::Invalid_map &&
       r.status() != MP::Status::Not_converged)
      fail_cones(r.outcome, true, cl.input);
    record_cone_map(r, r, with_angle_space_figures(r), cones, placed, placement, placement_timings, cl, run);
    run.cones.add("quarter_turn_residual", r.quarter_turn_residual);
    return;
  }
  progress.phase("boundary first flattening with " + std::to_string(cones.size()) + " cones");
  const MP::Cone_flattening_result r = MP::boundary_first_flattening_with_cones(
    mesh, cones, run.corner_uv, MP::parameters::check_validity(MP::Validity_check::none));
  progress.done();
  if(r.status() != MP::Status::Success && r.status() != MP::Status::Invalid_map) fail_cones(r.outcome, true, cl.input);
  record_cone_map(r, r, Method_result(r), cones, placed, placement, placement_timings, cl, run);
}

} // namespace unwrap
