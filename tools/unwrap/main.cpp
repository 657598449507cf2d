// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// unwrap: the command-line tool of CGAL Mesh Parameterization. It reads a triangle mesh (OFF,
// OBJ, PLY, STL), computes a uv map with any method of the library (or reads one, --method
// evaluate), judges it with the library's exact validity check and distortion metrics, and
// writes what was asked: a textured OBJ with its MTL and checkerboard texture, an SVG of the
// layout coloured by distortion, a PNG of the textured mesh from two views, a JSON report.
// Run `unwrap --help` for the options; the exit codes are listed there and in README.md.
//
// run() is the list of the steps: parse the command line, check the output paths, read,
// compute, judge, write the outputs and the report, each one a function below or in the
// files that tool.h lists.

#include "judged_map.h"

#include <CGAL/Mesh_parameterization/IO/read_and_repair_mesh.h>
#include <CGAL/Mesh_parameterization/IO/read_mesh.h>
#include <CGAL/Mesh_parameterization/border/border_loops.h>
#include <CGAL/Mesh_parameterization/solvers/suitesparse_tuning.h>

#include <CGAL/Polygon_mesh_processing/connected_components.h>

#include <unistd.h>

#include <cfloat>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <new>
#include <stdexcept>
#include <string>

namespace unwrap {

// ---------------------------------------------------------------- progress

void Progress::phase(const std::string& what) const
{
  if(enabled_) std::cerr << "\r\033[Kunwrap: " << what << "..." << std::flush;
}

void Progress::iteration(const std::string& what, std::size_t k, double energy) const
{
  if(!enabled_) return;
  // at most ten updates a second: a fast iteration must not spend its time on the terminal
  const auto now = std::chrono::steady_clock::now();
  if(k > 1 && now - last_update_ < std::chrono::milliseconds(100)) return;
  last_update_ = now;
  std::cerr << "\r\033[Kunwrap: " << what << ", iteration " << k << ", energy " << energy << std::flush;
}

void Progress::done() const
{
  if(enabled_) std::cerr << "\r\033[K" << std::flush;
}

namespace {

// The wall-clock time of the tool's phases, into the report's "seconds".
class Phase_clock
{
public:
  explicit Phase_clock(std::vector<std::pair<std::string, double>>& out) : out_(out) {}
  void lap(const std::string& phase)
  {
    const auto now = std::chrono::steady_clock::now();
    out_.emplace_back(phase, std::chrono::duration<double>(now - start_).count());
    start_ = now;
  }
  // the time since the last lap, as `first` (`first_seconds` of it) then `second` (the rest)
  void split(const std::string& first, double first_seconds, const std::string& second)
  {
    const auto now = std::chrono::steady_clock::now();
    const double all = std::chrono::duration<double>(now - start_).count();
    out_.emplace_back(first, std::min(first_seconds, all));
    out_.emplace_back(second, std::max(0., all - first_seconds));
    start_ = now;
  }

private:
  std::vector<std::pair<std::string, double>>& out_;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

// `evaluate` computes nothing: the read step takes the uv of the OBJ file, which are judged
// like the result of any other method.
const Register_method evaluate{
  {.name = "evaluate",
   .summary = "judge the uv already in an OBJ file (f v/vt), made by this tool or any other",
   .details = "Reads the texture coordinates of every face corner (a seam is a vertex whose corners have "
              "different vt) and judges them as the maps of the other methods are: the exact validity "
              "check and the distortion metrics; --svg, --png and --report show them.",
   .needs = Needs::uv,
   .order = 1000}};

// ---------------------------------------------------------------- read

Input_stats input_stats(Mesh& mesh) // adds and removes a face property map
{
  Input_stats s;
  for(auto v : vertices(mesh)) (mesh.is_isolated(v) ? s.isolated_vertices : s.vertices) += 1;
  s.faces = mesh.number_of_faces();
  s.edges = mesh.number_of_edges();
  for(auto f : faces(mesh))
    if(mesh.degree(f) != 3) ++s.non_triangle_faces;
  s.border_loops = MP::border_loops(mesh).size();
  auto component = mesh.add_property_map<Mesh::Face_index, std::size_t>("f:unwrap_component").first;
  s.components = CGAL::Polygon_mesh_processing::connected_components(mesh, component);
  mesh.remove_property_map(component);
  s.euler_characteristic = long(s.vertices) - long(s.edges) + long(s.faces);
  // per component chi = 2 - 2g - b, summed over the components
  s.genus = (2 * long(s.components) - long(s.border_loops) - s.euler_characteristic) / 2;
  return s;
}

// Coordinates that read as finite doubles but whose squares overflow (1e308) or underflow
// (1e-310): the lengths, angles and areas that every method and judge computes in double are
// then infinite or zero, though the exact predicates of the input checks find no degenerate
// face. Faces that are exactly degenerate, or not finite, are left to the library's checks.
void check_coordinate_range(const Mesh& mesh, const std::string& file)
{
  auto finite = [](const Point_3& p) { return std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.z()); };
  for(auto f : faces(mesh)) {
    if(mesh.degree(f) != 3) continue;
    const auto h = mesh.halfedge(f);
    const Point_3 &p = mesh.point(mesh.source(h)), &q = mesh.point(mesh.target(h)), &r = mesh.point(mesh.target(mesh.next(h)));
    if(!finite(p) || !finite(q) || !finite(r)) continue;
    const double lengths[3] = {(q - p).squared_length(), (r - q).squared_length(), (p - r).squared_length()};
    const double area = CGAL::cross_product(q - p, r - p).squared_length(); // 4 times the squared area
    const std::string face = "face " + std::to_string(std::size_t(f));
    if(!std::isfinite(area) || !std::isfinite(lengths[0]) || !std::isfinite(lengths[1]) || !std::isfinite(lengths[2]))
      fail(exit_unsupported, file + ": the coordinates are too large for double precision (the squared area of " +
                               face + " overflows): scale the mesh down");
    if((area < DBL_MIN || lengths[0] < DBL_MIN || lengths[1] < DBL_MIN || lengths[2] < DBL_MIN) &&
       !CGAL::collinear(p, q, r))
      fail(exit_unsupported, file + ": " + face + " is too small for double precision (its squared area or an " +
                               "edge's squared length underflows): scale the mesh up, or remove the sliver");
  }
}

// Reads the input into run.mesh (and the uv of its corners for evaluate). A file whose header
// announces more elements than memory holds is unreadable, not an internal error.
void read_input(const Command_line& cl, const Method& method, Judged_map& run)
{
  MP::Outcome r;
  try {
    if(method.needs == Needs::uv) {
      run.corner_uv = run.mesh.add_property_map<Mesh::Halfedge_index, Point_2>("h:uv").first;
      r = MP::IO::read_obj_with_uv(cl.input, run.mesh, run.corner_uv);
    } else if(cl.repair) {
      run.repair.emplace();
      r = MP::IO::read_and_repair_mesh(cl.input, run.mesh, *run.repair);
      run.corner_uv = run.mesh.add_property_map<Mesh::Halfedge_index, Point_2>("h:uv").first;
    } else {
      r = MP::IO::read_mesh(cl.input, run.mesh); // clears the mesh and its property maps first
      run.corner_uv = run.mesh.add_property_map<Mesh::Halfedge_index, Point_2>("h:uv").first;
    }
  } catch(const std::bad_alloc&) {
    fail(exit_unreadable, "cannot read '" + cl.input + "': memory ran out reading it (does it announce more "
                                                       "vertices or faces than it holds?)");
  } catch(const std::length_error&) {
    fail(exit_unreadable, "cannot read '" + cl.input + "': it announces more elements than can be stored");
  }
  if(!r) fail(r.status() == MP::Status::Unreadable_input ? exit_unreadable : exit_unsupported, r.message());
  if(run.repair && !cl.quiet) std::cerr << "unwrap: " << cl.input << ": " << run.repair->summary() << '\n';
  run.stats = input_stats(run.mesh);
  check_coordinate_range(run.mesh, cl.input);
}

Vertex vertex_of_index(const Mesh& mesh, const std::string& option, const std::string& text)
{
  char* end = nullptr;
  const long long i = std::strtoll(text.c_str(), &end, 10);
  if(text.empty() || *end != '\0' || i < 0) fail(exit_usage, option + " needs vertex indices (0-based), not '" + text + "'");
  if(std::size_t(i) >= mesh.number_of_vertices())
    fail(exit_usage, option + ": vertex " + text + " does not exist (the mesh has " +
                       std::to_string(mesh.number_of_vertices()) + " vertices)");
  return Vertex(static_cast<Mesh::size_type>(i));
}

// --corners, --pin and --constraints name vertices by their index in the file: known once it is read
void resolve_vertex_options(Command_line& cl, const Mesh& mesh)
{
  for(const auto& c : cl.corner_indices) cl.options.corners.push_back(vertex_of_index(mesh, "--corners", c));
  for(const auto& p : cl.pin_indices)
    cl.options.pins.emplace_back(vertex_of_index(mesh, "--pin", p.first), Point_2(p.second[0], p.second[1]));
  if(!cl.constraints_file.empty()) read_constraints_file(cl.constraints_file, mesh, cl.options);
}

// ---------------------------------------------------------------- compute

std::string methods_needing(Needs needs)
{
  std::string s;
  for(const Method& m : method_registry())
    if(m.needs == needs) s += (s.empty() ? "" : ", ") + m.name;
  return s;
}

// The exit code of a failed method or cut. Invalid_option is the user's when method options
// were given (corners, pins, lambda...); with the defaults, it is the mesh's (a border whose
// length is zero in double, seams that do not cut the mesh into a disk).
int exit_code_of(MP::Status s, bool options_given)
{
  switch(s) {
    case MP::Status::Success:
    case MP::Status::Not_converged: return exit_success;
    case MP::Status::Invalid_map:
    case MP::Status::Constraints_fold: return exit_invalid_result;
    case MP::Status::Unreadable_input: return exit_unreadable;
    case MP::Status::Non_convex_polygon: return exit_usage; // the polygon of --polygon
    case MP::Status::Invalid_option: return options_given ? exit_usage : exit_unsupported;
    case MP::Status::Solver_failure:
    case MP::Status::Solver_not_applicable:
    case MP::Status::Non_positive_angle: return exit_solver_failure;
    default: return exit_unsupported;
  }
}

// What to try after a failure.
std::string hint_for(MP::Status s, const Input_stats& stats)
{
  switch(s) {
    case MP::Status::No_border:
    case MP::Status::Not_a_disk: return "try --cut tree";
    case MP::Status::Several_borders:
      return "try --cut tree, or a free-border method (" + methods_needing(Needs::border) +
             "), which takes several border loops";
    case MP::Status::Several_components:
      return "the mesh has " + std::to_string(stats.components) +
             " connected components, which the tool unwraps one by one: a part that came apart is a bug of the "
             "tool, please report it";
    case MP::Status::Not_triangle_mesh:
      return "the mesh has " + std::to_string(stats.non_triangle_faces) +
             " faces that are not triangles: triangulate it first "
             "(CGAL::Polygon_mesh_processing::triangulate_faces)";
    case MP::Status::Border_not_simple: return "use --border circle or --border square";
    case MP::Status::Too_few_border_vertices: return "use --border circle";
    case MP::Status::Solver_not_applicable:
    case MP::Status::Solver_failure: return "the mesh may have degenerate or nearly degenerate faces";
    default: return "";
  }
}

[[noreturn]] void fail_with_status(MP::Status s, const std::string& message, bool options_given, const Judged_map& run,
                                   const std::string& input)
{
  const std::string hint = hint_for(s, run.stats);
  fail(exit_code_of(s, options_given), input + ": " + message + (hint.empty() ? "" : "; " + hint));
}

Json cut_json(const std::string& how, const Cut_mesh& cut)
{
  Json j = Json::object();
  j.add("method", how)
    .add("input_genus", cut.cut.genus)
    .add("input_border_loops", cut.cut.border_loops)
    .add("seam_edges", cut.cut.cut_edges)
    .add("seam_length", cut.cut.cut_length)
    .add("border_length", cut.cut.border_length);
  if(how == "gu") {
    Json steps = Json::array();
    for(double w : cut.worst_stretch) steps.push(w);
    j.add("linf_stretch_per_step", steps);
  }
  return j;
}

} // namespace

// The map of a mesh of one connected component: cut into a disk with `how` unless it is "none",
// then `method`; the uv of every corner of `mesh` go to `corner_uv`. The time of the cut is the
// phase "cut" of the result. Meshes of several components go to unwrap_components()
// (components.cpp) instead, which has the same signature: compute_map() calls one or the other.
Method_result unwrap_connected_mesh(Mesh& mesh, const std::string& how, const Method& method,
                                    const Method_options& options, const Progress& progress, Corner_uv_map corner_uv,
                                    Cut_mesh& cut)
{
  const bool cutting = how != "none";
  double cut_seconds = 0;
  if(cutting) {
    progress.phase("cutting into a disk");
    const auto start = std::chrono::steady_clock::now();
    const MP::Outcome c = cut_into_disk(mesh, how, cut);
    progress.done();
    if(!c) return Method_result(MP::Result(c));
    cut_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }
  Mesh& unwrapped = cutting ? cut.mesh : mesh;
  Vertex_uv_map uv = unwrapped.add_property_map<Vertex, Point_2>("v:uv", Point_2(0, 0)).first;
  Method_result r = method.run(unwrapped, uv, options, progress);
  progress.done();
  if(cutting) r.result.outcome.timings.insert(r.result.outcome.timings.begin(), {"cut", cut_seconds});
  for(auto h : halfedges(unwrapped))
    if(!unwrapped.is_border(h)) put(corner_uv, cutting ? cut.original[std::size_t(h)] : h, get(uv, target(h, unwrapped)));
  unwrapped.remove_property_map(uv);
  return r;
}

namespace {

// Moves the phases named `name` out of `timings`; returns their total.
double take_phase(std::vector<std::pair<std::string, double>>& timings, const std::string& name)
{
  double total = 0;
  std::erase_if(timings, [&](const auto& t) { return t.first == name && (total += t.second, true); });
  return total;
}

// Computes the uv of every corner of run.mesh (evaluate read them already). The one call site
// of the per-mesh computation: a mesh of several components is unwrapped component by
// component (`run.stats.components > 1 ? unwrap_components(...) : unwrap_connected_mesh(...)`).
void compute_map(const Command_line& cl, const Method& method, Judged_map& run, const Progress& progress,
                 Phase_clock& clock)
{
  if(method.needs == Needs::uv) {
    run.result.method = "evaluate (uv read from the file)";
    if(run.stats.non_triangle_faces > 0)
      fail(exit_unsupported, cl.input + ": " + hint_for(MP::Status::Not_triangle_mesh, run.stats));
    clock.lap("cut");
    clock.lap("method");
    return;
  }
  Cut_mesh cut;
  Method_result r = run.stats.components > 1
                      ? unwrap_components(run.mesh, cl.cut, method, cl.options, progress, run.corner_uv, cut)
                      : unwrap_connected_mesh(run.mesh, cl.cut, method, cl.options, progress, run.corner_uv, cut);
  run.result = std::move(r.result);
  const double cut_seconds = take_phase(run.result.outcome.timings, "cut");
  clock.split("cut", cut_seconds, "method");
  if(!cut.cut) // the cut's failure is the mesh's, whatever the options
    fail_with_status(cut.cut.status(), cut.cut.message(), false, run, cl.input);
  if(cl.cut != "none") run.cut = cut_json(cl.cut, cut);
  for(const auto& f : r.figures) run.method_figures.add(f.first, f.second);
  for(const auto& w : r.words) run.method_figures.add(w.first, w.second);
  if(run.result.status() == MP::Status::Not_converged) // the last iterate is judged and written
    std::cerr << "unwrap: warning: " << cl.input << ": " << run.result.message() << '\n';
  else if(!run.result)
    fail_with_status(run.result.status(), run.result.message(), !cl.method_options_given.empty(), run, cl.input);
}

// --atlas: the charts, their maps and the packing, in the phases "atlas" (the library's) and
// the tool's judge after it
void compute_atlas_map(const Command_line& cl, Judged_map& run, const Progress& progress, Phase_clock& clock)
{
  if(cl.bounded_distortion > 0) { // --bounded-distortion: charts and their flattening at once
    const MP::Outcome o = unwrap_bounded_distortion(cl, run, progress);
    if(!o) fail_with_status(o.status(), o.message(), false, run, cl.input);
    run.result = MP::Result(o);
    run.result.method = "atlas: " + o.message() + " (bounded distortion, Sorkine et al. 2002)";
    clock.split("cut", 0, "method");
    return;
  }
  const MP::Atlas_result r = unwrap_atlas(cl, run, progress);
  if(r.status() != MP::Status::Success && r.status() != MP::Status::Invalid_map)
    fail_with_status(r.status(), r.message(), false, run, cl.input);
  run.result = MP::Result(MP::Outcome(MP::Status::Success, r.message()));
  run.result.method = "atlas: " + std::to_string(r.number_of_charts) + " charts (" + r.segmentation.strategy +
                      "), each mapped by " + cl.method + ", packed by " + r.packing.strategy;
  run.result.outcome.timings = r.outcome.timings;
  clock.split("cut", 0, "method");
}

// ---------------------------------------------------------------- judge

void judge_map(Judged_map& run, const Progress& progress, Phase_clock& clock)
{
  progress.phase("judging the map (exact validity, distortion)");
  run.validity = MP::check_uv_validity(run.mesh, run.corner_uv);
  clock.lap("validity");
  run.face_distortion = run.mesh.add_property_map<Mesh::Face_index, MP::Face_distortion>("f:distortion").first;
  run.metrics = MP::distortion_metrics(run.mesh, run.corner_uv, MP::parameters::face_distortion_map(run.face_distortion));
  // red in the pictures: flipped, degenerate, overlapping faces, faces at folds and border crossings
  run.marked = MP::invalid_uv_faces(run.mesh, run.validity);
  clock.lap("metrics");
  progress.done();
}

std::string plural(std::size_t n, const std::string& one, const std::string& many = "")
{
  return std::to_string(n) + " " + (n == 1 ? one : many.empty() ? one + "s" : many);
}

// ---------------------------------------------------------------- report and summary

} // namespace

// The report is staged with the other outputs, or goes to stdout after they are in place.
void write_report_file(const Json& report, const std::string& path, Output_files& files)
{
  std::ofstream os(files.stage(path));
  report.write(os);
  os << '\n';
  os.close(); // a full disk shows when the buffer is written
  write_or_fail(!os.fail(), path);
}

void write_report_stdout(const Json& report)
{
  report.write(std::cout);
  std::cout << '\n';
  std::cout.flush();
  write_or_fail(bool(std::cout), "the report on stdout");
}

namespace {

void print_summary(const Judged_map& run, const Command_line& cl, const Method& method, const Output_paths& paths)
{
  std::cerr << "unwrap: " << cl.input << " (" << run.stats.faces << " faces): " << (cl.atlas ? run.result.method : method.name);
  if(method.needs != Needs::uv) std::cerr << ", " << run.result.total_time() << " s";
  std::cerr << "; " << (run.valid() ? "valid (bijective)" : "NOT valid") << ", L2 stretch " << run.metrics.l2_stretch.rms
            << ", mean shear " << run.metrics.conformal_distortion.mean << '\n';
  if(!paths.obj.empty()) std::cerr << "  textured mesh: " << paths.obj << '\n';
  if(!paths.svg.empty()) std::cerr << "  uv layout:     " << paths.svg << '\n';
  if(!paths.png.empty()) std::cerr << "  views:         " << paths.png << '\n';
  if(!paths.sphere.empty()) std::cerr << "  sphere:        " << paths.sphere << '\n';
  if(!paths.report.empty() && paths.report != "-") std::cerr << "  report:        " << paths.report << '\n';
}

void create_output_dir(const std::string& dir)
{
  if(dir.empty()) return;
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if(ec) fail(exit_cannot_write, "cannot create the folder '" + dir + "': " + ec.message());
}

int run(int argc, char** argv)
{
  Command_line cl = parse_command_line(argc, argv);
  if(cl.base_complex) return unwrap_base_complex(cl);
  const Method& method = cl.domain == "sphere" ? *find_sphere_method(cl.method) : *find_method(cl.method);
  const Output_paths paths = output_paths(cl);
  check_output_paths(cl.input, paths);
  const Progress progress(!cl.quiet && isatty(fileno(stderr)));

  Judged_map run;
  Phase_clock clock(run.seconds);
  progress.phase("reading " + cl.input);
  read_input(cl, method, run);
  resolve_vertex_options(cl, run.mesh);
  clock.lap("read");
  if(!cl.charts.empty() && !cl.atlas) {
    create_output_dir(cl.output_dir);
    return unwrap_charts(cl, paths, run, progress);
  }
  if(cl.eigenfunctions > 0) {
    create_output_dir(cl.output_dir);
    return unwrap_eigenfunctions(cl, paths, run, progress);
  }
  if(cl.atlas) compute_atlas_map(cl, run, progress, clock);
  else if(cl.domain == "sphere") {
    unwrap_sphere(cl, run, progress);
    clock.split("cut", 0, "method");
  } else if(!cl.global.empty()) {
    unwrap_global(cl, run, progress);
    clock.split("cut", 0, "method");
  } else if(!cl.cones.empty()) { // the cut through the cones is the library's phase "cut"
    unwrap_cones(cl, run, progress);
    double cut_seconds = 0;
    for(const auto& [phase, seconds] : run.result.outcome.timings)
      if(phase == "cut") cut_seconds += seconds;
    clock.split("cut", cut_seconds, "method");
  } else compute_map(cl, method, run, progress, clock);
  judge_map(run, progress, clock);
  if(!cl.global.empty()) judge_global_map(run);

  progress.phase("writing the outputs");
  create_output_dir(cl.output_dir);
  Output_files files;
  const Json outputs = write_outputs(run, cl, method, paths, files);
  clock.lap("write");
  const Verdict verdict = verdict_of(run, cl.allow_invalid);
  const Json report = paths.report.empty() ? Json() : report_json(run, cl, method, verdict, outputs);
  if(!paths.report.empty() && paths.report != "-") write_report_file(report, paths.report, files);
  files.commit();
  progress.done();
  if(paths.report == "-") write_report_stdout(report);

  if(!cl.quiet) print_summary(run, cl, method, paths);
  if(!run.valid())
    std::cerr << "unwrap: " << verdict.message
              << (cl.allow_invalid ? "" : "; the outputs are written (--allow-invalid to exit 0)") << '\n';
  return verdict.exit_code;
}

} // namespace

Verdict verdict_of(const Judged_map& run, bool allow_invalid)
{
  if(run.valid()) return {run.result.status(), run.result.message(), exit_success};
  if(run.global_flips_away_from_zeros) // --global: flips away from the zeros of the form
    return {MP::Status::Invalid_map,
            "the global map is not valid: " + plural(*run.global_flips_away_from_zeros, "flipped face") +
              " away from the zeros of the form, " + plural(run.validity.degenerate_faces.size(), "degenerate face"),
            allow_invalid ? exit_success : exit_invalid_result};
  if(!run.sphere_bijective) // --domain sphere: the map onto the sphere is not valid
    return {MP::Status::Invalid_map, run.result.message(), allow_invalid ? exit_success : exit_invalid_result};
  const MP::Uv_validity<Mesh>& v = run.validity;
  std::string message = "the map is not valid: " + plural(v.flipped_faces.size(), "flipped face") + ", " +
                        plural(v.degenerate_faces.size(), "degenerate face") + ", " +
                        plural(v.non_injective_vertices.size(), "fold vertex", "fold vertices") + ", " +
                        plural(v.border_intersections.size(), "border intersection") + ", " +
                        plural(overlapping_faces(v), "overlapping face") + " (" + plural(v.overlaps.size(), "pair") + ")";
  if(run.result.status() == MP::Status::Not_converged) message += "; the method did not converge";
  return {MP::Status::Invalid_map, message, allow_invalid ? exit_success : exit_invalid_result};
}

} // namespace unwrap

namespace {

// Starts the tool again, in place, with glibc's malloc asking the kernel for transparent huge
// pages (the tunable glibc.malloc.hugetlb=1 of glibc 2.35 and later, read only when a process
// starts). A run over a mesh of 100K faces touches tens of MB of fresh memory, and 4 KB pages
// make that thousands of page faults, which cost the most on virtual machines
// (benchmark/Mesh_parameterization/results.md measures it). Only when the kernel gives huge pages
// on request (mode "madvise"; with "always" malloc gets them anyway) and the caller has not set
// GLIBC_TUNABLES itself. An application may choose this for its own process; the library never
// does. If the exec fails, the tool goes on as it is.
void restart_with_huge_page_malloc([[maybe_unused]] char** argv)
{
#if defined(__linux__) && defined(__GLIBC__)
  if(std::getenv("GLIBC_TUNABLES") != nullptr) return;
  std::ifstream mode("/sys/kernel/mm/transparent_hugepage/enabled");
  std::string modes;
  if(!std::getline(mode, modes) || modes.find("[madvise]") == std::string::npos) return;
  // the file itself rather than /proc/self/exe, whose name the process would take (ps, top)
  std::error_code error;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", error);
  if(error || setenv("GLIBC_TUNABLES", "glibc.malloc.hugetlb=1", 0) != 0) return;
  execv(self.c_str(), argv);
  unsetenv("GLIBC_TUNABLES");
#endif
}

} // namespace

int main(int argc, char** argv)
{
  restart_with_huge_page_malloc(argv);
  CGAL::Mesh_parameterization::tune_suitesparse_for_this_process(); // an application may: see its doc
  try {
    return unwrap::run(argc, argv);
  } catch(const unwrap::Failure& f) {
    std::cerr << "unwrap: " << f.message << (f.code == unwrap::exit_usage ? " (see unwrap --help)" : "") << '\n';
    return f.code;
  } catch(const std::bad_alloc&) {
    std::cerr << "unwrap: memory ran out computing the map: the mesh is too large for this machine\n";
    return unwrap::exit_solver_failure;
  } catch(const std::exception& e) {
    std::cerr << "unwrap: internal error: " << e.what() << '\n';
    return unwrap::exit_solver_failure;
  }
}
