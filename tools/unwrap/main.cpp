// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// unwrap: the command-line tool of CGAL Mesh Parameterization. It reads a triangle mesh (OFF,
// OBJ, PLY, STL), computes a uv map with any method of the library (or reads one, --method
// evaluate), judges it with the library's exact validity check and distortion metrics, and
// writes what was asked: a textured OBJ with its MTL and checkerboard texture, an SVG of the
// layout coloured by distortion, a PNG of the textured mesh from two views, a JSON report.
// Run `unwrap --help` for the options; the exit codes are listed there and in README.md.

#include "json.h"
#include "unwrap.h"

#include <CGAL/Mesh_parameterization/IO/read_mesh.h>
#include <CGAL/Mesh_parameterization/IO/render_textured_mesh.h>
#include <CGAL/Mesh_parameterization/IO/write_checkerboard_png.h>
#include <CGAL/Mesh_parameterization/IO/write_uv.h>
#include <CGAL/Mesh_parameterization/IO/write_uv_svg.h>
#include <CGAL/Mesh_parameterization/border/border_loops.h>
#include <CGAL/Mesh_parameterization/solvers/suitesparse_tuning.h>
#include <CGAL/Mesh_parameterization/metrics/distortion_metrics.h>
#include <CGAL/Mesh_parameterization/validity/uv_validity.h>

#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/version.h>
#include <Eigen/Core>

#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <sstream>

#ifndef MP_TOOL_VERSION
#define MP_TOOL_VERSION "unknown"
#endif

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

// ---------------------------------------------------------------- exit codes

enum Exit_code : int {
  exit_success = 0,
  exit_usage = 1,          // bad command line or bad option value
  exit_unreadable = 2,     // the input file cannot be read or parsed
  exit_unsupported = 3,    // the mesh is not one the method can take (topology, geometry)
  exit_solver_failure = 4, // the solver failed or did not converge
  exit_invalid_result = 5, // computed, but not a valid map (flips, folds, overlaps)
  exit_cannot_write = 6    // an output file cannot be written
};

struct Failure
{
  int code;
  std::string message;
};

[[noreturn]] void fail(int code, const std::string& message) { throw Failure{code, message}; }

// ---------------------------------------------------------------- command line

struct Command_line
{
  std::string input;
  std::string method = "mvc";
  Method_options options;
  std::set<std::string> method_options_given;
  std::vector<std::string> corner_indices; // resolved once the mesh is read
  std::vector<std::pair<std::string, std::array<double, 2>>> pin_indices;
  std::string output, svg, png, report, output_dir;
  std::string color_by = "stretch";
  std::string cut = "none";
  bool raw_uv = false, allow_invalid = false, quiet = false;
};

struct Color_quantity
{
  std::string name, label;
  double ideal;
  double MP::Face_distortion::*member;
  double factor;
};

const std::vector<Color_quantity>& color_quantities()
{
  static const std::vector<Color_quantity> q{
    {"stretch", "L2 stretch (Sander)", 1, &MP::Face_distortion::l2_stretch, 1},
    {"linf", "Linf stretch (Sander)", 1, &MP::Face_distortion::linf_stretch, 1},
    {"conformal", "shear sigma1/sigma2", 1, &MP::Face_distortion::conformal_distortion, 1},
    {"area", "area distortion max(s, 1/s)", 1, &MP::Face_distortion::area_distortion, 1},
    {"angle", "angle error (degrees)", 0, &MP::Face_distortion::angle_error, 180 / 3.14159265358979323846},
    {"mips", "MIPS energy", 2, &MP::Face_distortion::mips, 1},
    {"symmetric-dirichlet", "symmetric Dirichlet energy", 4, &MP::Face_distortion::symmetric_dirichlet, 1}};
  return q;
}

std::string option_list(const std::vector<std::string>& names)
{
  std::string s;
  for(const auto& n : names) s += (s.empty() ? "--" : ", --") + n;
  return s.empty() ? "none" : s;
}

std::string methods_needing(Needs needs)
{
  std::string s;
  for(const Method& m : method_registry())
    if(m.needs == needs) s += (s.empty() ? "" : ", ") + m.name;
  return s;
}

void print_help(std::ostream& os)
{
  os << "usage: unwrap [options] MESH\n\n"
        "Computes a uv map of the triangle mesh MESH (OFF, OBJ, PLY or STL), judges it with exact\n"
        "predicates (flips, folds, overlaps) and distortion metrics, and writes what is asked.\n\n"
        "Methods (--method NAME, default mvc):\n";
  for(const Method& m : method_registry()) {
    os << "  " << m.name << std::string(m.name.size() < 20 ? 20 - m.name.size() : 1, ' ') << m.summary << '\n'
       << std::string(22, ' ') << "needs "
       << (m.needs == Needs::disk ? "a disk (one border loop, genus 0)"
           : m.needs == Needs::border ? "a connected mesh with a border"
                                      : "an OBJ file with texture coordinates (vt)")
       << "; options: " << option_list(m.options) << '\n';
  }
  os << "\nOutputs (nothing is written unless asked):\n"
        "  -o, --output FILE.obj  textured mesh: OBJ with v, vt, f v/vt, its MTL and the\n"
        "                         checkerboard.png it maps, next to it\n"
        "      --svg FILE.svg     the uv layout, faces coloured by --color-by, flipped and\n"
        "                         overlapping faces red, borders black, seams magenta\n"
        "      --png FILE.png     the mesh textured with the checkerboard, from two views\n"
        "      --report FILE.json the JSON report (input, method, times, metrics, verdict); - for stdout\n"
        "  -d, --output-dir DIR   all four, named after the mesh (NAME.obj, NAME_uv.svg,\n"
        "                         NAME_views.png, NAME_report.json)\n"
        "      --color-by Q       stretch (default), linf, conformal, area, angle, mips,\n"
        "                         symmetric-dirichlet, or none\n"
        "      --raw-uv           write the method's uv in the OBJ as they are (default: fitted\n"
        "                         into the unit square, keeping the shape)\n\n"
        "Cutting:\n"
        "      --cut tree         cut a closed mesh, a mesh with handles or with several borders\n"
        "                         into a disk first (a shortest-path tree-cotree cut graph,\n"
        "                         pruned); the seams split the vt of the OBJ, not its vertices\n"
        "      --cut gu           the tree cut, then lengthened towards the worst stretch of the\n"
        "                         mean value map while that lowers it (Gu et al. 2002)\n"
        "      --cut seamster     the tree cut, then joined to the most curved vertices\n"
        "                         (Sheffer & Hart 2002)\n\n"
        "Method options:\n"
        "      --border S         circle (default), square, polygon, projected\n"
        "      --polygon x,y,...  corners of the convex polygon of --border polygon\n"
        "      --distribution D   chord (default), uniform, centripetal: border vertex spacing\n"
        "      --corners i,j,...  vertices (0-based, file order) at the corners of a square or polygon\n"
        "      --pin i:u,v        pin vertex i at (u, v); repeat, at least twice (default: two far\n"
        "                         apart border vertices)\n"
        "      --lambda X         conformal weight of the intrinsic family, in [0, 1]\n"
        "      --iterations N     maximum number of iterations of an iterative method\n"
        "      --tolerance X      convergence tolerance of an iterative method\n"
        "      --convex-border    keep the longest border loop of an angle-space map convex\n"
        "      --optimizer O      newton (default) or relaxation (vertex by vertex, course\n"
        "                         Fig. 4.6) for the distortion energies\n"
        "      --multiresolution  optimize a simplified mesh first, then refine (course Fig. 4.7)\n"
        "      --order P          order of the stretch and Sorkine energies (P > 0)\n"
        "      --theta X          exponent of the area term of the combined energy (X >= 0)\n"
        "      --no-border-barrier let a distortion energy's border overlap itself (the report\n"
        "                         says whether it does)\n\n"
        "Other:\n"
        "      --allow-invalid    exit 0 even when the map has flips, folds or overlaps\n"
        "  -q, --quiet            no progress line and no summary on stderr (errors still are)\n"
        "      --list-methods     print the method names, one per line\n"
        "  -h, --help             this text\n"
        "      --version          the version of the tool and of its libraries\n\n"
        "Exit codes: 0 success, 1 usage or bad option, 2 unreadable input, 3 mesh not supported by\n"
        "the method (topology or geometry), 4 solver failure, 5 map computed but not valid (flips,\n"
        "folds or overlaps; outputs are still written), 6 an output cannot be written.\n";
}

double parse_double(const std::string& option, const std::string& text)
{
  char* end = nullptr;
  const double d = std::strtod(text.c_str(), &end);
  if(text.empty() || *end != '\0' || !std::isfinite(d))
    fail(exit_usage, option + " needs a finite number, not '" + text + "'");
  return d;
}

std::vector<std::string> split(const std::string& text, char sep)
{
  std::vector<std::string> parts;
  std::string part;
  std::istringstream is(text);
  while(std::getline(is, part, sep)) parts.push_back(part);
  if(!text.empty() && text.back() == sep) parts.push_back("");
  return parts;
}

Command_line parse_command_line(int argc, char** argv)
{
  Command_line cl;
  std::vector<std::string> positional;
  for(int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    std::string inline_value;
    bool has_inline = false;
    if(a.rfind("--", 0) == 0 && a.find('=') != std::string::npos) { // --option=value
      inline_value = a.substr(a.find('=') + 1);
      a = a.substr(0, a.find('='));
      has_inline = true;
    }
    auto value = [&]() -> std::string {
      if(has_inline) return inline_value;
      if(i + 1 >= argc) fail(exit_usage, a + " needs a value");
      return argv[++i];
    };
    auto method_option = [&](const std::string& name) { cl.method_options_given.insert(name); };
    if(a == "-h" || a == "--help") {
      print_help(std::cout);
      std::exit(exit_success);
    } else if(a == "--version") {
      std::cout << "unwrap (CGAL Mesh Parameterization) " << MP_TOOL_VERSION << "\n  CGAL " << CGAL_VERSION_STR
                << ", Eigen " << EIGEN_WORLD_VERSION << '.' << EIGEN_MAJOR_VERSION << '.' << EIGEN_MINOR_VERSION
#ifdef CGAL_MESH_PARAMETERIZATION_HAS_CHOLMOD
                << ", CHOLMOD"
#endif
#ifdef CGAL_MESH_PARAMETERIZATION_HAS_UMFPACK
                << ", UMFPACK"
#endif
                << '\n';
      std::exit(exit_success);
    } else if(a == "--list-methods") {
      for(const Method& m : method_registry()) std::cout << m.name << '\n';
      std::exit(exit_success);
    } else if(a == "-m" || a == "--method") cl.method = value();
    else if(a == "-o" || a == "--output") cl.output = value();
    else if(a == "--svg") cl.svg = value();
    else if(a == "--png") cl.png = value();
    else if(a == "--report") cl.report = value();
    else if(a == "-d" || a == "--output-dir") cl.output_dir = value();
    else if(a == "--color-by") cl.color_by = value();
    else if(a == "--cut") {
      cl.cut = value();
      if(cl.cut != "none" && cl.cut != "tree" && cl.cut != "gu" && cl.cut != "seamster")
        fail(exit_usage, "--cut must be none, tree, gu or seamster, not '" + cl.cut + "'");
    }
    else if(a == "--raw-uv") cl.raw_uv = true;
    else if(a == "--allow-invalid") cl.allow_invalid = true;
    else if(a == "-q" || a == "--quiet") cl.quiet = true;
    else if(a == "--border") {
      method_option("border");
      cl.options.border = value();
      if(cl.options.border != "circle" && cl.options.border != "square" && cl.options.border != "polygon" &&
         cl.options.border != "projected")
        fail(exit_usage, "--border must be circle, square, polygon or projected, not '" + cl.options.border + "'");
    } else if(a == "--polygon") {
      method_option("polygon");
      const auto parts = split(value(), ',');
      if(parts.size() < 6 || parts.size() % 2 != 0)
        fail(exit_usage, "--polygon needs x,y pairs of at least three corners");
      for(std::size_t k = 0; k < parts.size(); k += 2)
        cl.options.polygon.push_back({parse_double("--polygon", parts[k]), parse_double("--polygon", parts[k + 1])});
    } else if(a == "--distribution") {
      method_option("distribution");
      cl.options.distribution = value();
      if(cl.options.distribution != "chord" && cl.options.distribution != "uniform" &&
         cl.options.distribution != "centripetal")
        fail(exit_usage, "--distribution must be chord, uniform or centripetal, not '" + cl.options.distribution + "'");
    } else if(a == "--corners") {
      method_option("corners");
      cl.corner_indices = split(value(), ',');
    } else if(a == "--pin") {
      method_option("pin");
      const std::string v = value();
      const std::size_t colon = v.find(':');
      const auto uv = colon == std::string::npos ? std::vector<std::string>{} : split(v.substr(colon + 1), ',');
      if(uv.size() != 2) fail(exit_usage, "--pin needs i:u,v (a vertex index and its uv), not '" + v + "'");
      cl.pin_indices.emplace_back(v.substr(0, colon),
                                  std::array<double, 2>{parse_double("--pin", uv[0]), parse_double("--pin", uv[1])});
    } else if(a == "--lambda") {
      method_option("lambda");
      cl.options.lambda = parse_double("--lambda", value());
      if(!(cl.options.lambda >= 0 && cl.options.lambda <= 1)) fail(exit_usage, "--lambda must be in [0, 1]");
    } else if(a == "--iterations") {
      method_option("iterations");
      const double n = parse_double("--iterations", value());
      if(!(n >= 1) || n != std::floor(n) || n > 1e9) fail(exit_usage, "--iterations must be a positive integer");
      cl.options.iterations = int(n);
    } else if(a == "--tolerance") {
      method_option("tolerance");
      cl.options.tolerance = parse_double("--tolerance", value());
      if(!(*cl.options.tolerance > 0)) fail(exit_usage, "--tolerance must be positive");
    } else if(a == "--convex-border") {
      method_option("convex-border");
      cl.options.convex_border = true;
    } else if(a == "--optimizer") {
      method_option("optimizer");
      cl.options.optimizer = value();
      if(cl.options.optimizer != "newton" && cl.options.optimizer != "relaxation")
        fail(exit_usage, "--optimizer must be newton or relaxation, not '" + cl.options.optimizer + "'");
    } else if(a == "--multiresolution") {
      method_option("multiresolution");
      cl.options.multiresolution = true;
    } else if(a == "--order") {
      method_option("order");
      cl.options.order = parse_double("--order", value());
      if(!(*cl.options.order > 0) || !std::isfinite(*cl.options.order)) fail(exit_usage, "--order must be positive");
    } else if(a == "--theta") {
      method_option("theta");
      cl.options.theta = parse_double("--theta", value());
      if(!(*cl.options.theta >= 0) || !std::isfinite(*cl.options.theta)) fail(exit_usage, "--theta must be non-negative");
    } else if(a == "--no-border-barrier") {
      method_option("no-border-barrier");
      cl.options.border_barrier = false;
    } else if(a.size() > 1 && a[0] == '-') {
      fail(exit_usage, "unknown option " + a);
    } else positional.push_back(a);
  }
  if(positional.size() != 1)
    fail(exit_usage, positional.empty() ? "no input mesh given" : "more than one input mesh given");
  cl.input = positional.front();
  const Method* m = find_method(cl.method);
  if(!m) fail(exit_usage, "unknown method '" + cl.method + "'; the methods are listed by --help");
  for(const auto& given : cl.method_options_given)
    if(std::find(m->options.begin(), m->options.end(), given) == m->options.end())
      fail(exit_usage, "--" + given + " does not apply to method " + m->name + " (its options: " +
                         option_list(m->options) + ")");
  if(cl.options.border == "polygon" && cl.options.polygon.empty())
    fail(exit_usage, "--border polygon needs --polygon x,y,x,y,...");
  if(!cl.options.polygon.empty() && cl.options.border != "polygon")
    fail(exit_usage, "--polygon is for --border polygon");
  if(cl.color_by != "none" &&
     std::none_of(color_quantities().begin(), color_quantities().end(),
                  [&](const Color_quantity& q) { return q.name == cl.color_by; }))
    fail(exit_usage, "unknown --color-by '" + cl.color_by + "' (see --help)");
  if(cl.pin_indices.size() == 1) fail(exit_usage, "one --pin is not enough: give at least two");
  if(cl.cut != "none" && m->needs == Needs::uv) fail(exit_usage, "--cut is for the methods that compute a map");
  if(cl.cut != "none" && (!cl.pin_indices.empty() || !cl.corner_indices.empty()))
    fail(exit_usage, "--pin and --corners name vertices of the input; they cannot be used with --cut");
  return cl;
}

Vertex vertex_of_index(const Mesh& mesh, const std::string& option, const std::string& text)
{
  char* end = nullptr;
  const long long i = std::strtoll(text.c_str(), &end, 10);
  if(text.empty() || *end != '\0' || i < 0)
    fail(exit_usage, option + " needs vertex indices (0-based), not '" + text + "'");
  if(std::size_t(i) >= mesh.number_of_vertices())
    fail(exit_usage, option + ": vertex " + text + " does not exist (the mesh has " +
                       std::to_string(mesh.number_of_vertices()) + " vertices)");
  return Vertex(static_cast<Mesh::size_type>(i));
}

// ---------------------------------------------------------------- input statistics

struct Input_stats
{
  std::size_t vertices = 0, isolated_vertices = 0, faces = 0, edges = 0, border_loops = 0, components = 0;
  std::size_t non_triangle_faces = 0;
  long euler_characteristic = 0, genus = 0;
};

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

// The exit code of a failed method, and what to try.
int exit_code_of(MP::Status s)
{
  switch(s) {
    case MP::Status::Invalid_option:
    case MP::Status::Non_convex_polygon:
    case MP::Status::Too_few_border_vertices: return exit_usage;
    case MP::Status::Unreadable_input: return exit_unreadable;
    case MP::Status::Solver_failure:
    case MP::Status::Solver_not_applicable: return exit_solver_failure;
    default: return exit_unsupported;
  }
}

std::string hint_for(MP::Status s, const Method& m, const Input_stats& stats)
{
  const std::string free_border = methods_needing(Needs::border);
  switch(s) {
    case MP::Status::No_border: return "try --cut tree";
    case MP::Status::Several_borders:
      return "try --cut tree, or a free-border method (" + free_border + "), which takes several border loops";
    case MP::Status::Not_a_disk: return "try --cut tree";
    case MP::Status::Several_components:
      return "the mesh has " + std::to_string(stats.components) +
             " connected components: unwrap them one by one "
             "(CGAL::Polygon_mesh_processing::split_connected_components)";
    case MP::Status::Not_triangle_mesh:
      return "the mesh has " + std::to_string(stats.non_triangle_faces) +
             " faces that are not triangles: triangulate it first "
             "(CGAL::Polygon_mesh_processing::triangulate_faces)";
    case MP::Status::Border_not_simple: return "use --border circle or --border square";
    case MP::Status::Solver_not_applicable:
    case MP::Status::Solver_failure: return "the mesh may have degenerate or nearly degenerate faces";
    default: return "";
  }
}

// ---------------------------------------------------------------- outputs

using Corner_uv_map = Mesh::Property_map<Mesh::Halfedge_index, Point_2>;

void write_or_fail(bool ok, const std::string& path)
{
  if(!ok) fail(exit_cannot_write, "cannot write '" + path + "'");
}

Json summary_json(const MP::Distortion_summary& s)
{
  Json h = Json::object();
  h.add("low", s.histogram.low).add("high", s.histogram.high);
  Json counts = Json::array(), fractions = Json::array();
  for(auto c : s.histogram.counts) counts.push(c);
  for(auto f : s.histogram.area_fractions) fractions.push(f);
  h.add("counts", counts).add("area_fractions", fractions).add("non_finite", s.histogram.non_finite);
  Json j = Json::object();
  j.add("mean", s.mean).add("rms", s.rms).add("min", s.min).add("max", s.max).add("histogram", h);
  return j;
}

// faces in at least one overlapping pair
template <typename Validity>
std::size_t overlapping_faces(const Validity& v)
{
  std::set<Mesh::Face_index> faces;
  for(const auto& p : v.overlaps) faces.insert(p.first), faces.insert(p.second);
  return faces.size();
}

template <typename Validity>
Json validity_json(const Validity& v)
{
  Json j = Json::object();
  j.add("valid", v.is_bijective())
    .add("locally_injective", v.is_locally_injective())
    .add("bijective", v.is_bijective())
    .add("orientation", v.orientation == CGAL::CLOCKWISE ? "clockwise" : "counterclockwise")
    .add("counterclockwise_faces", v.counterclockwise_faces)
    .add("clockwise_faces", v.clockwise_faces)
    .add("flipped_faces", v.flipped_faces.size())
    .add("degenerate_uv_faces", v.degenerate_faces.size())
    .add("non_injective_vertices", v.non_injective_vertices.size())
    .add("global_checked", v.global_checked)
    .add("border_intersections", v.border_intersections.size())
    .add("overlapping_face_pairs", v.overlaps.size())
    .add("overlapping_faces", overlapping_faces(v))
    .add("overlaps_truncated", v.overlaps_truncated);
  return j;
}

Json metrics_json(const MP::Distortion_metrics& m)
{
  Json j = Json::object();
  j.add("faces", m.faces)
    .add("zero_area_faces", m.zero_area_faces)
    .add("surface_area", m.surface_area)
    .add("uv_area", m.uv_area)
    .add("uv_scale", m.uv_scale)
    .add("l2_stretch_unscaled", m.l2_stretch_unscaled)
    .add("linf_stretch_unscaled", m.linf_stretch_unscaled)
    .add("l2_stretch", summary_json(m.l2_stretch))
    .add("linf_stretch", summary_json(m.linf_stretch))
    .add("conformal_distortion", summary_json(m.conformal_distortion))
    .add("mips", summary_json(m.mips))
    .add("area_ratio", summary_json(m.area_ratio))
    .add("area_distortion", summary_json(m.area_distortion))
    .add("green_lagrange", summary_json(m.green_lagrange))
    .add("symmetric_dirichlet", summary_json(m.symmetric_dirichlet))
    .add("angle_error", summary_json(m.angle_error))
    .add("angle_error_degrees", summary_json(m.angle_error_degrees));
  return j;
}

Json options_json(const Command_line& cl, const Method& m)
{
  Json j = Json::object();
  for(const auto& name : m.options) {
    const Method_options& o = cl.options;
    if(name == "border") j.add("border", o.border);
    else if(name == "polygon") {
      if(o.polygon.empty()) continue;
      Json p = Json::array();
      for(const auto& c : o.polygon) p.push(Json(Json::Array{c[0], c[1]}));
      j.add("polygon", p);
    } else if(name == "distribution") j.add("distribution", o.distribution);
    else if(name == "corners") {
      Json c = Json::array();
      for(auto v : o.corners) c.push(std::size_t(v));
      j.add("corners", c);
    } else if(name == "pin") {
      Json p = Json::array();
      for(const auto& pin : o.pins)
        p.push(Json(Json::Object{{"vertex", std::size_t(pin.first)},
                                 {"uv", Json(Json::Array{pin.second.x(), pin.second.y()})}}));
      j.add("pins", p); // empty: the default pins
    } else if(name == "lambda") j.add("lambda", o.lambda);
    else if(name == "iterations") j.add("iterations", o.iterations ? Json(*o.iterations) : Json());
    else if(name == "tolerance") j.add("tolerance", o.tolerance ? Json(*o.tolerance) : Json());
    else if(name == "convex-border") j.add("convex_border", o.convex_border);
    else if(name == "optimizer") j.add("optimizer", o.optimizer);
    else if(name == "multiresolution") j.add("multiresolution", o.multiresolution);
    else if(name == "order") j.add("order", o.order ? Json(*o.order) : Json());
    else if(name == "theta") j.add("theta", o.theta ? Json(*o.theta) : Json());
    else if(name == "no-border-barrier") j.add("border_barrier", o.border_barrier);
  }
  return j;
}

// `evaluate` computes nothing: main() reads the uv of the OBJ file and judges them like the
// result of any other method.
const Register_method evaluate{{.name = "evaluate",
                                .summary = "judge the uv already in an OBJ file (f v/vt), made by this tool or any other",
                                .needs = Needs::uv,
                                .order = 1000}};

std::string plural(std::size_t n, const std::string& one, const std::string& many = "")
{
  return std::to_string(n) + " " + (n == 1 ? one : many.empty() ? one + "s" : many);
}

int run(int argc, char** argv)
{
  Command_line cl = parse_command_line(argc, argv);
  const Method& method = *find_method(cl.method);
  const Progress progress(!cl.quiet && isatty(fileno(stderr)));
  std::vector<std::pair<std::string, double>> seconds;
  auto clock = std::chrono::steady_clock::now();
  auto lap = [&](const std::string& what) {
    const auto now = std::chrono::steady_clock::now();
    seconds.emplace_back(what, std::chrono::duration<double>(now - clock).count());
    clock = now;
  };

  // read
  progress.phase("reading " + cl.input);
  Mesh mesh;
  Corner_uv_map corner_uv; // the uv of every face corner, read or computed: what is judged and written
  MP::Result result;
  Json method_figures = Json::object();
  Json cut_json = Json::object();
  {
    MP::Result r;
    if(method.needs == Needs::uv) {
      corner_uv = mesh.add_property_map<Mesh::Halfedge_index, Point_2>("h:uv").first;
      r = MP::IO::read_obj_with_uv(cl.input, mesh, corner_uv);
    } else {
      r = MP::IO::read_mesh(cl.input, mesh); // clears the mesh and its property maps first
      corner_uv = mesh.add_property_map<Mesh::Halfedge_index, Point_2>("h:uv").first;
    }
    if(!r) fail(r.status() == MP::Status::Unreadable_input ? exit_unreadable : exit_unsupported, r.message());
  }
  lap("read");
  const Input_stats stats = input_stats(mesh);
  for(const auto& c : cl.corner_indices) cl.options.corners.push_back(vertex_of_index(mesh, "--corners", c));
  for(const auto& p : cl.pin_indices)
    cl.options.pins.emplace_back(vertex_of_index(mesh, "--pin", p.first), Point_2(p.second[0], p.second[1]));

  // compute (or take the uv that were read)
  if(method.needs == Needs::uv) {
    result.method = "evaluate (uv read from the file)";
    if(stats.non_triangle_faces > 0)
      fail(exit_unsupported, cl.input + ": " + hint_for(MP::Status::Not_triangle_mesh, method, stats));
  } else {
    // with --cut, the method runs on the mesh split along the seams, a disk
    Cut_mesh cut;
    const bool cutting = cl.cut != "none";
    if(cutting) {
      progress.phase("cutting into a disk");
      if(const MP::Outcome c = cut_into_disk(mesh, cl.cut, cut); !c)
        fail(exit_code_of(c.status()), cl.input + ": " + c.message());
      lap("cut");
      cut_json.add("method", cl.cut)
        .add("input_genus", cut.cut.genus)
        .add("input_border_loops", cut.cut.border_loops)
        .add("seam_edges", cut.cut.cut_edges)
        .add("seam_length", cut.cut.cut_length)
        .add("border_length", cut.cut.border_length);
      if(cl.cut == "gu") {
        Json steps = Json::array();
        for(double w : cut.worst_stretch) steps.push(w);
        cut_json.add("linf_stretch_per_step", steps);
      }
    }
    Mesh& unwrapped = cutting ? cut.mesh : mesh;
    Vertex_uv_map uv = unwrapped.add_property_map<Vertex, Point_2>("v:uv", Point_2(0, 0)).first;
    Method_result run = method.run(unwrapped, uv, cl.options, progress);
    result = std::move(run.result);
    for(const auto& f : run.figures) method_figures.add(f.first, f.second);
    for(const auto& w : run.words) method_figures.add(w.first, w.second);
    if(result.status() == MP::Status::Not_converged) {
      // the uv of the last iterate are written; the judges say what they are worth
      progress.done();
      std::cerr << "unwrap: warning: " << cl.input << ": " << result.message() << '\n';
    } else if(!result) {
      progress.done();
      const std::string hint = hint_for(result.status(), method, stats);
      fail(exit_code_of(result.status()), cl.input + ": " + result.message() + (hint.empty() ? "" : "; " + hint));
    }
    for(auto h : halfedges(unwrapped))
      if(!unwrapped.is_border(h))
        put(corner_uv, cutting ? cut.original[std::size_t(h)] : h, get(uv, target(h, unwrapped)));
  }
  for(const auto& t : result.outcome.timings) seconds.emplace_back(t.first, t.second);
  clock = std::chrono::steady_clock::now();

  // judge
  progress.phase("judging the map (exact validity, distortion)");
  const MP::Uv_validity<Mesh> validity = MP::check_uv_validity(mesh, corner_uv);
  lap("validity");
  auto face_distortion = mesh.add_property_map<Mesh::Face_index, MP::Face_distortion>("f:distortion").first;
  const MP::Distortion_metrics metrics =
    MP::distortion_metrics(mesh, corner_uv, MP::parameters::face_distortion_map(face_distortion));
  lap("metrics");

  // write
  progress.phase("writing the outputs");
  std::string output = cl.output, svg = cl.svg, png = cl.png, report = cl.report;
  const std::string stem = std::filesystem::path(cl.input).stem().string();
  if(!cl.output_dir.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(cl.output_dir, ec);
    if(ec) fail(exit_cannot_write, "cannot create the folder '" + cl.output_dir + "': " + ec.message());
    const std::filesystem::path dir(cl.output_dir);
    if(output.empty()) output = (dir / (stem + ".obj")).string();
    if(svg.empty()) svg = (dir / (stem + "_uv.svg")).string();
    if(png.empty()) png = (dir / (stem + "_views.png")).string();
    if(report.empty()) report = (dir / (stem + "_report.json")).string();
  }
  // red in the pictures: flipped, degenerate, overlapping faces, faces at folds and border crossings
  const std::vector<Mesh::Face_index> marked = MP::invalid_uv_faces(mesh, validity);

  Json outputs = Json::object();
  if(!output.empty()) {
    // the OBJ gets the uv fitted into the unit square (what a texture expects) unless --raw-uv
    double xmin = std::numeric_limits<double>::infinity(), ymin = xmin, xmax = -xmin, ymax = -xmin;
    for(auto h : halfedges(mesh))
      if(!mesh.is_border(h)) {
        const Point_2& q = get(corner_uv, h);
        if(!std::isfinite(q.x()) || !std::isfinite(q.y())) continue;
        xmin = std::min(xmin, q.x()), xmax = std::max(xmax, q.x());
        ymin = std::min(ymin, q.y()), ymax = std::max(ymax, q.y());
      }
    const double extent = std::max(xmax - xmin, ymax - ymin);
    const bool fit = !cl.raw_uv && extent > 0 && std::isfinite(extent);
    Corner_uv_map fitted = mesh.add_property_map<Mesh::Halfedge_index, Point_2>("h:uv_fitted").first;
    for(auto h : halfedges(mesh))
      if(!mesh.is_border(h)) {
        const Point_2& q = get(corner_uv, h);
        put(fitted, h, fit ? Point_2((q.x() - xmin) / extent, (q.y() - ymin) / extent) : q);
      }
    const std::filesystem::path obj_path(output);
    const std::filesystem::path mtl_path = std::filesystem::path(output).replace_extension(".mtl");
    const std::filesystem::path texture_path = obj_path.parent_path() / "checkerboard.png";
    write_or_fail(MP::IO::write_obj_with_uv(output, mesh, fitted, mesh.points(), mtl_path.filename().string()), output);
    std::ofstream mtl(mtl_path);
    mtl << "# written by unwrap (CGAL Mesh Parameterization)\nnewmtl checkerboard\nKa 1 1 1\nKd 1 1 1\n"
           "map_Kd checkerboard.png\n";
    write_or_fail(bool(mtl), mtl_path.string());
    write_or_fail(MP::IO::write_checkerboard_png(texture_path.string()), texture_path.string());
    outputs.add("obj", output).add("mtl", mtl_path.string()).add("texture", texture_path.string());
    mesh.remove_property_map(fitted);
  }
  std::string svg_title = stem + " - " + method.name + " - " +
                          (validity.is_bijective() ? std::string("valid") :
                           plural(validity.flipped_faces.size(), "flipped face") + ", " +
                             plural(validity.overlaps.size(), "overlapping pair"));
  if(!svg.empty()) {
    MP::IO::Uv_svg_options svg_options;
    svg_options.title = svg_title;
    bool ok = false;
    if(cl.color_by == "none") {
      ok = MP::IO::write_uv_svg(svg, mesh, corner_uv, marked, svg_options);
    } else {
      const Color_quantity& q = *std::find_if(color_quantities().begin(), color_quantities().end(),
                                              [&](const Color_quantity& c) { return c.name == cl.color_by; });
      auto value = mesh.add_property_map<Mesh::Face_index, double>("f:color_value").first;
      for(auto f : faces(mesh)) put(value, f, get(face_distortion, f).*q.member * q.factor);
      svg_options.value_name = q.label;
      svg_options.ideal_value = q.ideal;
      ok = MP::IO::write_uv_svg(svg, mesh, corner_uv, value, marked, svg_options);
      mesh.remove_property_map(value);
    }
    write_or_fail(ok, svg);
    outputs.add("svg", svg);
  }
  if(!png.empty()) {
    write_or_fail(MP::IO::write_textured_views_png(png, mesh, corner_uv, mesh.points(), marked), png);
    outputs.add("png", png);
  }
  lap("write");
  progress.done();

  const bool valid = validity.is_bijective();
  if(!report.empty()) {
    Json j = Json::object();
    j.add("tool", Json(Json::Object{{"name", "unwrap"},
                                   {"version", MP_TOOL_VERSION},
                                   {"library", "CGAL Mesh Parameterization"},
                                   {"cgal", CGAL_VERSION_STR}}));
    j.add("input", Json(Json::Object{{"file", cl.input},
                                    {"vertices", stats.vertices},
                                    {"isolated_vertices", stats.isolated_vertices},
                                    {"faces", stats.faces},
                                    {"edges", stats.edges},
                                    {"border_loops", stats.border_loops},
                                    {"components", stats.components},
                                    {"euler_characteristic", stats.euler_characteristic},
                                    {"genus", stats.genus}}));
    j.add("method", Json(Json::Object{{"name", method.name},
                                     {"description", result.method},
                                     {"options", options_json(cl, method)},
                                     {"solver", result.solver},
                                     {"unknowns", result.unknowns},
                                     {"nonzeros", result.nonzeros},
                                     {"iterations", result.iterations},
                                     {"negative_weights", result.negative_weights},
                                     {"figures", method_figures}}));
    j.add("cut", cut_json);
    j.add("status", std::string(MP::to_string(result.status())));
    Json secs = Json::object();
    double total = 0;
    for(const auto& s : seconds) secs.add(s.first, s.second), total += s.second;
    j.add("seconds", secs).add("total_seconds", total);
    j.add("validity", validity_json(validity));
    j.add("distortion", metrics_json(metrics));
    j.add("outputs", outputs);
    if(report == "-") {
      j.write(std::cout);
      std::cout << '\n';
    } else {
      std::ofstream os(report);
      j.write(os);
      os << '\n';
      write_or_fail(bool(os), report);
    }
  }

  if(!cl.quiet) {
    std::cerr << "unwrap: " << cl.input << " (" << stats.faces << " faces): " << method.name;
    if(method.needs != Needs::uv) std::cerr << ", " << result.total_time() << " s";
    std::cerr << "; " << (valid ? "valid (bijective)" : "NOT valid") << ", L2 stretch "
              << metrics.l2_stretch.rms << ", mean shear " << metrics.conformal_distortion.mean << '\n';
    if(!output.empty()) std::cerr << "  textured mesh: " << output << '\n';
    if(!svg.empty()) std::cerr << "  uv layout:     " << svg << '\n';
    if(!png.empty()) std::cerr << "  views:         " << png << '\n';
    if(!report.empty() && report != "-") std::cerr << "  report:        " << report << '\n';
  }
  if(!valid) {
    std::cerr << "unwrap: the map is not valid: " << plural(validity.flipped_faces.size(), "flipped face") << ", "
              << plural(validity.degenerate_faces.size(), "degenerate face") << ", "
              << plural(validity.non_injective_vertices.size(), "fold vertex", "fold vertices") << ", "
              << plural(validity.border_intersections.size(), "border intersection") << ", "
              << plural(overlapping_faces(validity), "overlapping face") << " (" << plural(validity.overlaps.size(), "pair")
              << ")" << (cl.allow_invalid ? "" : "; the outputs are written (--allow-invalid to exit 0)") << '\n';
    if(!cl.allow_invalid) return exit_invalid_result;
  }
  return exit_success;
}

} // namespace
} // namespace unwrap

int main(int argc, char** argv)
{
  CGAL::Mesh_parameterization::tune_suitesparse_for_this_process(); // an application may: see its doc
  try {
    return unwrap::run(argc, argv);
  } catch(const unwrap::Failure& f) {
    std::cerr << "unwrap: " << f.message << (f.code == unwrap::exit_usage ? " (see unwrap --help)" : "") << '\n';
    return f.code;
  } catch(const std::exception& e) {
    std::cerr << "unwrap: internal error: " << e.what() << '\n';
    return unwrap::exit_solver_failure;
  }
}
