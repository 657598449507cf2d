// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The command line of the unwrap tool: the options, --help (100 columns, a line per method),
// --help METHOD (what a method needs and reads), --version, and the checks that make a bad
// command line a usage error (exit 1) before anything is read.

#include "tool.h"

#include <CGAL/version.h>
#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <iostream>
#include <sstream>

#ifndef MP_TOOL_VERSION
#define MP_TOOL_VERSION "unknown"
#endif

namespace unwrap {

std::string option_list(const std::vector<std::string>& names)
{
  std::string s;
  for(const auto& n : names) s += (s.empty() ? "--" : ", --") + n;
  return s.empty() ? "none" : s;
}

namespace {

constexpr std::size_t help_width = 100; // columns of --help, tested
constexpr std::size_t help_indent = 27; // where the text of an entry starts

// ---------------------------------------------------------------- help

// Writes `lead` then `text` wrapped to help_width columns, the text starting at column
// `indent` on every line (on the next line when `lead` is too long).
void print_entry(std::ostream& os, const std::string& lead, const std::string& text, std::size_t indent = help_indent)
{
  std::string line = lead;
  const bool blank_lead = lead.find_first_not_of(' ') == std::string::npos;
  if(!blank_lead && line.size() + 1 > indent) {
    os << line << '\n';
    line.clear();
  }
  line.resize(indent, ' ');
  std::istringstream words(text);
  bool first = true;
  for(std::string w; words >> w;) {
    if(!first && line.size() + 1 + w.size() > help_width) {
      os << line << '\n';
      line.assign(indent, ' ');
      first = true;
    }
    line += (first ? "" : " ") + w;
    first = false;
  }
  os << line << '\n';
}

// A paragraph wrapped to help_width columns.
void print_paragraph(std::ostream& os, const std::string& text, std::size_t indent = 0)
{
  print_entry(os, std::string(indent, ' '), text, indent);
}

struct Option_help
{
  std::string name;  // as in Method::options, empty for the options every method reads
  std::string usage; // as typed
  std::string text;
};

const std::vector<Option_help>& method_option_help()
{
  static const std::vector<Option_help> h{
    {"border", "--border S",
     "circle (default), square, rectangle (of --aspect; not bff), polygon, projected: the shape of the fixed "
     "border"},
    {"polygon", "--polygon x,y,...", "corners of the convex polygon of --border polygon"},
    {"aspect", "--aspect A", "width over height of --border rectangle, A > 0 (default 1, the square)"},
    {"distribution", "--distribution D", "chord (default), uniform, centripetal: border vertex spacing"},
    {"corners", "--corners i,j,...",
     "vertices (0-based, file order) at the corners of a square, rectangle or polygon"},
    {"pin", "--pin i:u,v", "pin vertex i at (u, v); repeat, at least twice (default: two far apart border vertices)"},
    {"constraints", "--constraints FILE",
     "positional constraints, a line each: 'v INDEX U V [soft W]' or 'p FACE B0 B1 B2 U V [soft W]' (0-based, "
     "in raw uv; '#' comments); hard unless soft"},
    {"lambda", "--lambda X", "conformal weight of the intrinsic family, in [0, 1]"},
    {"iterations", "--iterations N", "maximum number of iterations of an iterative method"},
    {"tolerance", "--tolerance X", "convergence tolerance of an iterative method"},
    {"convex-border", "--convex-border", "keep the longest border loop of an angle-space map convex"},
    {"optimizer", "--optimizer O",
     "newton (default) or relaxation (vertex by vertex, course Fig. 4.6) for the distortion energies"},
    {"multiresolution", "--multiresolution", "optimize a simplified mesh first, then refine (course Fig. 4.7)"},
    {"order", "--order P", "order of the stretch and Sorkine energies (P > 0)"},
    {"theta", "--theta X", "exponent of the area term of the combined energy (X >= 0)"},
    {"no-border-barrier", "--no-border-barrier",
     "let a distortion energy's border overlap itself (the report says whether it does)"}};
  return h;
}

std::string needs_text(Needs needs)
{
  switch(needs) {
    case Needs::disk: return "a disk (one border loop, genus 0); --cut makes one of any manifold mesh";
    case Needs::border: return "a connected mesh with a border, several border loops included; --cut for a closed one";
    case Needs::uv: return "an OBJ file with texture coordinates (f v/vt)";
  }
  return "";
}

void print_methods(std::ostream& os)
{
  os << "Methods (--method NAME, default mvc; unwrap --help NAME for what it needs and reads):\n";
  for(const Method& m : method_registry()) print_entry(os, "  " + m.name, m.summary, 22);
}

void print_outputs(std::ostream& os)
{
  os << "\nOutputs (nothing is written unless asked; never over the input or another output):\n";
  print_entry(os, "  -o, --output FILE.obj", "textured mesh: OBJ with v, vt, f v/vt, its MTL and the checkerboard.png "
                                             "it maps, next to it");
  print_entry(os, "      --svg FILE.svg", "the uv layout, faces coloured by --color-by, flipped and overlapping "
                                          "faces red, borders black, seams magenta");
  print_entry(os, "      --png FILE.png", "the mesh textured with the checkerboard, from two views");
  print_entry(os, "      --report FILE.json", "the JSON report (input, method, times, metrics, verdict); - for stdout");
  print_entry(os, "  -d, --output-dir DIR", "all four, named after the mesh (NAME.obj, NAME_uv.svg, NAME_views.png, "
                                            "NAME_report.json)");
  std::string colours;
  for(const auto& n : color_by_names()) colours += n + (n == "stretch" ? " (default), " : ", ");
  print_entry(os, "      --color-by Q", colours + "or none");
  print_entry(os, "      --raw-uv", "write the method's uv in the OBJ as they are (default: fitted into the unit "
                                    "square, keeping the shape)");
}

void print_cutting(std::ostream& os)
{
  os << "\nCutting (for the methods that compute a map):\n";
  print_entry(os, "      --cut tree", "cut a closed mesh, a mesh with handles or with several borders into a disk "
                                      "first (a shortest-path tree-cotree cut graph, pruned); the seams split "
                                      "the vt of the OBJ, not its vertices");
  print_entry(os, "      --cut gu", "the tree cut, then lengthened towards the worst stretch of the mean value "
                                    "map while that lowers it (Gu et al. 2002)");
  print_entry(os, "      --cut seamster", "the tree cut, then joined to the most curved vertices (Sheffer & Hart 2002)");
  print_entry(os, "      --cut hidden", "the Seamster cut with its paths weighed by visibility (rays from each "
                                        "vertex): the seams move into folds and hollows, where they are least seen");
}

void print_cones(std::ostream& os)
{
  os << "\nCones (--method bff, the default, or abf++; a closed genus-0 mesh or a disk, no --cut):\n";
  print_entry(os, "      --cones auto|N|FILE", "boundary first flattening with cone singularities: N cones placed "
                                              "where the conformal scale factor is largest (auto: 8 on a closed "
                                              "mesh, 3 on a disk), or those of FILE, a line each: VERTEX_INDEX "
                                              "ANGLE_RADIANS (0-based, file order; '#' comments); the mesh is cut "
                                              "through its cones, the map is seamless up to rotation along the "
                                              "cut, and the SVG marks each copy of a cone; with --method abf++ "
                                              "the angles are solved on the uncut mesh with the cone angles in "
                                              "their sums, then laid out on the cut");
}

void print_charts(std::ostream& os)
{
  os << "\nCharts (instead of a map):\n";
  print_entry(os, "      --charts S", "segment the mesh into charts, each a topological disk, and write them "
                                      "(--png coloured by chart, --report with each chart's area, border and "
                                      "error; no uv map): vsa (planar charts, variational shape approximation), "
                                      "dcharts (quasi-developable charts, D-charts), features (charts "
                                      "bounded by sharp features), isocharts (charts split until the L2 "
                                      "stretch of each one's LSCM map is at most 1.1, Iso-charts) or default "
                                      "(isocharts: the fewest charts under the bound)");
}

void print_eigenfunctions(std::ostream& os)
{
  os << "\nEigenfunctions (instead of a map):\n";
  print_entry(os, "      --eigenfunctions K", "the first K (1 to 16) non-constant eigenfunctions of the Laplace-Beltrami "
                                              "operator (manifold harmonics: the cotangent Laplacian and the lumped "
                                              "mass) of any mesh: --png draws each, blue to red through white with "
                                              "level lines, two views a row; --report gives the eigenvalues and "
                                              "residuals; no uv map");
}

void print_atlas(std::ostream& os)
{
  os << "\nAtlas (any mesh: closed, any genus, several components):\n";
  print_entry(os, "      --atlas", "cut the mesh into charts (--charts, default dcharts), map each with --method "
                                   "abf++ (default; lscm where its map is not bijective) or lscm, split the "
                                   "charts whose map is not bijective or whose L2 stretch is above 1.1, merge "
                                   "neighbours whose LSCM map stays under it and packs smaller, scale them to "
                                   "one texel density and pack them into the unit square; -o writes the vt of "
                                   "every chart corner");
  print_entry(os, "      --packing P", "raster (default: each chart rasterized and placed at the first free "
                                       "place, rotations tried) or tetris (Levy et al. 2002)");
  print_entry(os, "      --resolution N", "texels along a side of the atlas, 8 to 16384 (default 1024)");
  print_entry(os, "      --gutter G", "texels kept free between charts (default 2)");
  print_entry(os, "      --no-merge", "keep the charts of the segmentation and of the splits, unmerged");
  print_entry(os, "      --bounded-distortion B", "instead of --atlas: cut and flatten the charts at once so "
                                                  "that no direction of any face is stretched or shrunk by more "
                                                  "than B > 1 (Sorkine et al. 2002), then pack them as --atlas "
                                                  "(--packing, --resolution, --gutter)");
}

void print_sphere(std::ostream& os)
{
  os << "\nSphere (closed genus-0 meshes, no cut):\n";
  print_entry(os, "      --domain sphere", "map the mesh onto the unit sphere, judged exactly (every face keeps its "
                                           "orientation seen from the centre, the faces cover the sphere once); a "
                                           "mesh that is not a closed connected surface of genus 0 exits 3. -o "
                                           "writes as uv the octahedral unfolding of the sphere into the unit square "
                                           "(Praun & Hoppe 2003; seams on the four lower half-meridians; the sphere "
                                           "turned until the unfolding is bijective), judged as any map; --png shows "
                                           "the sphere with its checkerboard");
  print_entry(os, "      --sphere FILE.obj", "the mesh with its vertices on the unit sphere: the same faces and the "
                                             "vertices in the file's order, a point on no face at the centre (-d: "
                                             "NAME_sphere.obj)");
  print_entry(os, "      --pole FACE", "stereographic: the face (0-based, in the file's order) that holds the "
                                       "pole, where the map is least resolved (default: a face of median area)");
  std::string names;
  for(const Method& m : sphere_methods()) names += (names.empty() ? "" : ", ") + m.name;
  print_entry(os, "      --method M", names + " (unwrap --help NAME for each); the default is stereographic, as "
                                        "in the library: " + sphere_methods().front().details);
  for(const Method& m : sphere_methods()) print_entry(os, "        " + m.name, m.summary);
}

void print_exit_codes(std::ostream& os)
{
  os << "\nExit codes, and the status of the report (written only with exit 0 or 5):\n";
  print_entry(os, "  0", "success: status success, or not-converged (a warning says so), or invalid-map with "
                         "--allow-invalid", 5);
  print_entry(os, "  1", "usage: a bad command line or option value, or an output that is the input or another "
                         "output", 5);
  print_entry(os, "  2", "the input cannot be read (or memory runs out reading it)", 5);
  print_entry(os, "  3", "the mesh is not one the method takes (topology, or coordinates too large or too small "
                         "for double precision), or the cut cannot be made", 5);
  print_entry(os, "  4", "the solver failed, or memory ran out computing", 5);
  print_entry(os, "  5", "status invalid-map: the map is computed but not valid (flips, folds, overlaps); the "
                         "outputs are still written", 5);
  print_entry(os, "  6", "an output cannot be written: none is left half-written, no existing file is touched", 5);
}

void print_help(std::ostream& os)
{
  os << "usage: unwrap [options] MESH\n"
        "       unwrap --help METHOD\n\n";
  print_paragraph(os, "Computes a uv map of the triangle mesh MESH (OFF, OBJ, PLY or STL), judges it with exact "
                      "predicates (flips, folds, overlaps) and distortion metrics, and writes what is asked.");
  os << '\n';
  print_methods(os);
  print_outputs(os);
  print_cutting(os);
  print_cones(os);
  print_charts(os);
  print_eigenfunctions(os);
  print_atlas(os);
  print_sphere(os);
  os << "\nGlobal maps (closed meshes of genus 1 or more, no cut):\n";
  print_entry(os, "      --global conformal", "Gu & Yau's global conformal map (2003): a holomorphic one-form "
                                              "integrated on the mesh cut along its homology loops; -o writes a "
                                              "vt per corner, the two sides of each seam differing by a "
                                              "translation; the report gives the periods, the 2g - 2 zeros of the "
                                              "form and the seam residual. Valid when no face away from a zero "
                                              "is flipped (the map winds around the zeros)");
  os << "\nBase complex (no uv map):\n";
  print_entry(os, "      --base-complex N", base_complex_help());
  print_entry(os, "      --locations FILE", "where --base-complex writes the locations");
  os << "\nMethod options (each method reads some of them and refuses the others; see --help METHOD):\n";
  for(const Option_help& o : method_option_help()) print_entry(os, "      " + o.usage, o.text);
  os << "\nOther:\n";
  print_entry(os, "      --allow-invalid", "exit 0 even when the map has flips, folds or overlaps");
  print_entry(os, "      --repair", "repair the input first (CGAL's repair_polygon_soup and orient_polygon_soup): "
                                   "equal points merged, degenerate and repeated faces removed, faces oriented, "
                                   "non-manifold vertices and edges split; the report says what changed, and -o "
                                   "writes the file's vertices in the file's order");
  print_entry(os, "  -q, --quiet", "no progress line and no summary on stderr (errors still are)");
  print_entry(os, "      --list-methods", "print the method names, one per line");
  print_entry(os, "  -h, --help [METHOD]", "this text, or what METHOD needs and reads");
  print_entry(os, "      --version", "the version of the tool and of its libraries");
  print_exit_codes(os);
}

// The top of --help METHOD: how the method is asked for, what it does and what it needs.
void print_method_heading(std::ostream& os, const std::string& usage, const Method& m, const std::string& needs)
{
  os << usage << '\n';
  print_paragraph(os, m.summary + ".", 2);
  if(!m.details.empty()) {
    os << '\n';
    print_paragraph(os, m.details, 2);
  }
  os << "\nNeeds:\n";
  print_paragraph(os, needs + ".", 2);
  os << "\nOptions of this method:\n";
}

void print_method_help(std::ostream& os, const Method& m)
{
  print_method_heading(os, "unwrap --method " + m.name, m, needs_text(m.needs));
  if(m.options.empty()) os << "  none\n";
  for(const Option_help& o : method_option_help())
    if(std::find(m.options.begin(), m.options.end(), o.name) != m.options.end())
      print_entry(os, "      " + o.usage, o.text);
  os << "\nThe outputs" << (m.needs == Needs::uv ? "" : ", --cut") << " and the other options of unwrap --help "
     << "apply too.\n";
}

// --help for a method of --domain sphere, which reads no method option
void print_sphere_method_help(std::ostream& os, const Method& m)
{
  print_method_heading(os, "unwrap --domain sphere --method " + m.name, m,
                       "a closed connected surface of genus 0; any other mesh exits 3");
  os << "  none\n\n";
  print_paragraph(os, "The outputs of --domain sphere (--sphere, -o as the octahedral unfolding, --png, --report) "
                      "and the other options of unwrap --help apply too.");
}

const Method* find_sphere_method(const std::string& name)
{
  for(const Method& m : sphere_methods())
    if(m.name == name) return &m;
  return nullptr;
}

void print_version(std::ostream& os)
{
  os << "unwrap (CGAL Mesh Parameterization) " << MP_TOOL_VERSION << "\n  CGAL " << CGAL_VERSION_STR << ", Eigen "
     << EIGEN_WORLD_VERSION << '.' << EIGEN_MAJOR_VERSION << '.' << EIGEN_MINOR_VERSION
#ifdef CGAL_MESH_PARAMETERIZATION_HAS_CHOLMOD
     << ", CHOLMOD"
#endif
#ifdef CGAL_MESH_PARAMETERIZATION_HAS_UMFPACK
     << ", UMFPACK"
#endif
     << '\n';
}

// --help, --help METHOD, --help=METHOD: a word after --help is a method name, unless it is a
// file (`unwrap --help mesh.off` is the general help)
[[noreturn]] void help_and_exit(int argc, char** argv, int& i, bool has_inline, const std::string& inline_value)
{
  std::string topic = has_inline ? inline_value : "";
  // the next word is the topic when it names a method, even if a file of that name exists, or
  // when it is not a file (then an unknown method is refused); a mesh file there gets the help
  if(!has_inline && i + 1 < argc && argv[i + 1][0] != '-' &&
     (find_method(argv[i + 1]) || find_sphere_method(argv[i + 1]) || !std::filesystem::exists(argv[i + 1])))
    topic = argv[i + 1];
  if(topic.empty()) print_help(std::cout);
  else if(const Method* m = find_method(topic)) print_method_help(std::cout, *m);
  else if(const Method* sphere = find_sphere_method(topic)) print_sphere_method_help(std::cout, *sphere);
  else fail(exit_usage, "--help: unknown method '" + topic + "' (--list-methods lists them)");
  std::cout.flush();
  std::exit(std::cout ? exit_success : exit_cannot_write);
}

// ---------------------------------------------------------------- values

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

// `value` must be one of `allowed`
void check_choice(const std::string& option, const std::string& value, const std::vector<std::string>& allowed)
{
  if(std::find(allowed.begin(), allowed.end(), value) != allowed.end()) return;
  std::string list;
  for(std::size_t k = 0; k < allowed.size(); ++k)
    list += (k == 0 ? "" : k + 1 == allowed.size() ? " or " : ", ") + allowed[k];
  fail(exit_usage, option + " must be " + list + ", not '" + value + "'");
}

using Value = std::function<std::string()>;

// ---------------------------------------------------------------- options

// The options of the run itself; false if `a` is not one of them.
bool read_run_option(const std::string& a, const Value& value, Command_line& cl)
{
  if(a == "-m" || a == "--method") {
    cl.method = value();
    cl.method_given = true;
  } else if(a == "--charts") {
    cl.charts = value();
    check_choice("--charts", cl.charts, {"vsa", "dcharts", "features", "isocharts", "default"});
  } else if(a == "--atlas") cl.atlas = true;
  else if(a == "--eigenfunctions") {
    const double k = parse_double(a, value());
    if(k != std::floor(k) || k < 1 || k > 16) fail(exit_usage, "--eigenfunctions needs a whole number from 1 to 16");
    cl.eigenfunctions = int(k);
  }
  else if(a == "--bounded-distortion") {
    const std::string v = value();
    char* end = nullptr;
    cl.bounded_distortion = std::strtod(v.c_str(), &end);
    if(v.empty() || *end != '\0' || !std::isfinite(cl.bounded_distortion) || !(cl.bounded_distortion > 1))
      fail(exit_usage, "--bounded-distortion must be a number above 1, not '" + v + "'");
  }
  else if(a == "--repair") cl.repair = true;
  else if(a == "--global") {
    cl.global = value();
    check_choice("--global", cl.global, {"conformal"});
  } else if(a == "--domain") {
    cl.domain = value();
    check_choice("--domain", cl.domain, {"plane", "sphere"});
  } else if(a == "--sphere") cl.sphere = value();
  else if(a == "--base-complex") {
    const double n = parse_double(a, value());
    if(n != std::floor(n) || n < 1 || n > 1e15) fail(exit_usage, "--base-complex needs a whole number of base vertices");
    cl.base_complex = std::size_t(n);
  } else if(a == "--locations") cl.locations = value();
  else if(a == "--pole") cl.pole = value();
  else if(a == "--cones") {
    cl.cones = value();
    if(cl.cones.empty()) fail(exit_usage, "--cones needs auto, a number of cones or a file");
  }
  else if(a == "--packing") {
    cl.packing = value();
    check_choice("--packing", cl.packing, {"raster", "tetris"});
    cl.packing_given = true;
  } else if(a == "--resolution") {
    cl.packing_given = true;
    const double r = parse_double(a, value());
    if(r != std::floor(r) || r < 8 || r > 16384) fail(exit_usage, "--resolution needs a whole number of texels from 8 to 16384");
    cl.resolution = int(r);
  } else if(a == "--gutter") {
    cl.packing_given = true;
    cl.gutter = parse_double(a, value());
    if(cl.gutter < 0) fail(exit_usage, "--gutter needs a number of texels, 0 or more");
  } else if(a == "--no-merge") {
    cl.packing_given = true;
    cl.merge_charts = false;
  }
  else if(a == "-o" || a == "--output") cl.output = value();
  else if(a == "--svg") cl.svg = value();
  else if(a == "--png") cl.png = value();
  else if(a == "--report") cl.report = value();
  else if(a == "-d" || a == "--output-dir") cl.output_dir = value();
  else if(a == "--color-by") cl.color_by = value(), cl.color_by_given = true;
  else if(a == "--cut") {
    cl.cut = value();
    check_choice("--cut", cl.cut, {"none", "tree", "gu", "seamster", "hidden"});
  } else if(a == "--raw-uv") cl.raw_uv = true;
  else if(a == "--allow-invalid") cl.allow_invalid = true;
  else if(a == "-q" || a == "--quiet") cl.quiet = true;
  else return false;
  return true;
}

void read_pin(const std::string& v, Command_line& cl)
{
  const std::size_t colon = v.find(':');
  const auto uv = colon == std::string::npos ? std::vector<std::string>{} : split(v.substr(colon + 1), ',');
  if(uv.size() != 2) fail(exit_usage, "--pin needs i:u,v (a vertex index and its uv), not '" + v + "'");
  cl.pin_indices.emplace_back(v.substr(0, colon),
                              std::array<double, 2>{parse_double("--pin", uv[0]), parse_double("--pin", uv[1])});
}

// The options of the border shape and the pins; false if `a` is not one of them.
bool read_placement_option(const std::string& a, const Value& value, Command_line& cl)
{
  Method_options& o = cl.options;
  if(a == "--border") {
    o.border = value();
    o.border_given = true;
    check_choice("--border", o.border, {"circle", "square", "rectangle", "polygon", "projected"});
  } else if(a == "--polygon") {
    const auto parts = split(value(), ',');
    if(parts.size() < 6 || parts.size() % 2 != 0) fail(exit_usage, "--polygon needs x,y pairs of at least three corners");
    for(std::size_t k = 0; k < parts.size(); k += 2)
      o.polygon.push_back({parse_double("--polygon", parts[k]), parse_double("--polygon", parts[k + 1])});
  } else if(a == "--aspect") {
    o.aspect = parse_double(a, value());
    if(!(o.aspect > 0)) fail(exit_usage, "--aspect must be positive (the width over the height of the rectangle)");
  } else if(a == "--distribution") {
    o.distribution = value();
    check_choice("--distribution", o.distribution, {"chord", "uniform", "centripetal"});
  } else if(a == "--corners") cl.corner_indices = split(value(), ',');
  else if(a == "--pin") read_pin(value(), cl);
  else if(a == "--constraints") cl.constraints_file = value();
  else return false;
  cl.method_options_given.insert(a.substr(2));
  return true;
}

// The options of the solvers and the energies; false if `a` is not one of them.
bool read_solver_option(const std::string& a, const Value& value, Command_line& cl)
{
  Method_options& o = cl.options;
  if(a == "--lambda") {
    o.lambda = parse_double(a, value());
    if(!(o.lambda >= 0 && o.lambda <= 1)) fail(exit_usage, "--lambda must be in [0, 1]");
  } else if(a == "--iterations") {
    const double n = parse_double(a, value());
    if(!(n >= 1) || n != std::floor(n) || n > 1e9) fail(exit_usage, "--iterations must be a positive integer");
    o.iterations = int(n);
  } else if(a == "--tolerance") {
    o.tolerance = parse_double(a, value());
    if(!(*o.tolerance > 0)) fail(exit_usage, "--tolerance must be positive");
  } else if(a == "--convex-border") o.convex_border = true;
  else if(a == "--optimizer") {
    o.optimizer = value();
    check_choice("--optimizer", o.optimizer, {"newton", "relaxation"});
  } else if(a == "--multiresolution") o.multiresolution = true;
  else if(a == "--order") {
    o.order = parse_double(a, value());
    if(!(*o.order > 0)) fail(exit_usage, "--order must be positive");
  } else if(a == "--theta") {
    o.theta = parse_double(a, value());
    if(!(*o.theta >= 0)) fail(exit_usage, "--theta must be non-negative");
  } else if(a == "--no-border-barrier") o.border_barrier = false;
  else return false;
  cl.method_options_given.insert(a.substr(2));
  return true;
}

// --domain sphere: its own methods, and none of the options of the planar maps.
void check_sphere_command_line(const Command_line& cl)
{
  if(!find_sphere_method(cl.method)) {
    std::string names;
    for(const Method& m : sphere_methods()) names += (names.empty() ? "" : ", ") + m.name;
    fail(exit_usage, "--domain sphere maps with --method " + names + ", not " + cl.method);
  }
  if(!cl.method_options_given.empty())
    fail(exit_usage, "--domain sphere reads none of the method options (given: " +
                       option_list({cl.method_options_given.begin(), cl.method_options_given.end()}) + ")");
  if(cl.atlas || !cl.charts.empty() || cl.cut != "none" || cl.eigenfunctions > 0)
    fail(exit_usage, "--domain sphere maps the closed mesh without a cut: --atlas, --charts, --eigenfunctions and "
                     "--cut do not apply");
  if(cl.raw_uv) fail(exit_usage, "--raw-uv does not apply to --domain sphere, whose uv are in the unit square already");
}

// --cones: boundary first flattening with cones, which cuts the mesh itself.
void check_cones_command_line(const Command_line& cl)
{
  if(cl.atlas || !cl.charts.empty() || cl.domain != "plane" || cl.eigenfunctions > 0 || cl.bounded_distortion > 0 ||
     cl.base_complex)
    fail(exit_usage, "--cones computes one map of the mesh cut through its cones: --atlas, --charts, --domain, "
                     "--eigenfunctions, --bounded-distortion and --base-complex do not apply");
  if(cl.method != "bff" && cl.method != "abf++")
    fail(exit_usage, "--cones is for --method bff (boundary first flattening with cones) and --method abf++ (ABF++ "
                     "with cones), not " + cl.method);
  if(cl.cones_from_file() && cl.repair)
    fail(exit_usage, "--cones FILE names vertices of the file, which --repair may merge or copy; they cannot be used "
                     "with --repair");
  if(cl.cut != "none")
    fail(exit_usage, "--cones cuts the mesh through its cones itself: --cut does not apply");
  if(!cl.method_options_given.empty() || !cl.pin_indices.empty() || !cl.corner_indices.empty() ||
     !cl.constraints_file.empty())
    fail(exit_usage, "--cones maps with a free border: --border, --polygon, --corners, --pin, --constraints and the "
                     "method options do not apply");
}

// What the options say together, once they are all read.
void check_command_line(const Command_line& cl)
{
  if(!cl.global.empty() && (!cl.cones.empty() || cl.base_complex))
    fail(exit_usage, "--global computes its own map: --cones and --base-complex do not apply");
  if(!cl.cones.empty()) check_cones_command_line(cl);
  if(cl.base_complex) return check_base_complex_command_line(cl);
  if(!cl.locations.empty()) fail(exit_usage, "--locations is for --base-complex");
  if(!cl.sphere.empty() && cl.domain != "sphere") fail(exit_usage, "--sphere is for --domain sphere");
  if(!cl.pole.empty() && (cl.domain != "sphere" || cl.method != "stereographic"))
    fail(exit_usage, "--pole is for --domain sphere --method stereographic");
  if(cl.domain == "sphere") {
    if(!cl.global.empty()) fail(exit_usage, "--global maps surfaces of genus 1 or more, --domain sphere those of genus 0");
    return check_sphere_command_line(cl);
  }
  if(!cl.global.empty()) {
    if(cl.atlas || !cl.charts.empty() || cl.eigenfunctions > 0 || cl.bounded_distortion > 0 || cl.cut != "none" ||
       cl.method_given || !cl.method_options_given.empty() || cl.packing_given)
      fail(exit_usage, "--global cuts the closed mesh along its homology loops and computes its own map: --atlas, "
                       "--bounded-distortion, --charts, --eigenfunctions, --cut, --method and the method and "
                       "packing options do not apply");
  }
  const Method* m = find_method(cl.method);
  if(!m) fail(exit_usage, "unknown method '" + cl.method + "'; the methods are listed by --help");
  for(const auto& given : cl.method_options_given)
    if(std::find(m->options.begin(), m->options.end(), given) == m->options.end())
      fail(exit_usage, "--" + given + " does not apply to method " + m->name + " (its options: " +
                         option_list(m->options) + ")");
  if(cl.options.border == "polygon" && cl.options.polygon.empty())
    fail(exit_usage, "--border polygon needs --polygon x,y,x,y,...");
  if(!cl.options.polygon.empty() && cl.options.border != "polygon") fail(exit_usage, "--polygon is for --border polygon");
  if(cl.method_options_given.count("aspect") && cl.options.border != "rectangle")
    fail(exit_usage, "--aspect is for --border rectangle");
  if(cl.color_by != "none" &&
     std::find(color_by_names().begin(), color_by_names().end(), cl.color_by) == color_by_names().end())
    fail(exit_usage, "unknown --color-by '" + cl.color_by + "' (see --help)");
  if(cl.pin_indices.size() == 1) fail(exit_usage, "one --pin is not enough: give at least two");
  if(cl.bounded_distortion > 0) {
    if(cl.atlas || !cl.charts.empty() || cl.method_given || !cl.merge_charts)
      fail(exit_usage, "--bounded-distortion makes its own charts and maps: --atlas, --charts, --method and "
                       "--no-merge do not apply");
    if(!cl.method_options_given.empty() || cl.cut != "none" || !cl.pin_indices.empty() || !cl.corner_indices.empty() ||
       !cl.constraints_file.empty() || cl.raw_uv)
      fail(exit_usage, "--bounded-distortion cuts the mesh itself and packs its uv into the unit square: --cut, "
                       "--pin, --corners, --constraints, --raw-uv and the method options do not apply");
  } else if(cl.atlas) {
    if(cl.method_given && cl.method != "abf++" && cl.method != "lscm")
      fail(exit_usage, "--atlas maps its charts with --method abf++ (the default) or lscm, not " + cl.method);
    if(!cl.method_options_given.empty() || cl.cut != "none")
      fail(exit_usage, "--atlas cuts the mesh into charts itself: --cut and the method options do not apply");
    if(!cl.pin_indices.empty() || !cl.corner_indices.empty())
      fail(exit_usage, "--pin and --corners do not apply to --atlas, which maps each chart with its own pins");
    if(cl.raw_uv) fail(exit_usage, "--raw-uv does not apply to --atlas, whose uv are in the unit square already");
  } else if(cl.packing_given)
    fail(exit_usage, "--packing, --resolution, --gutter and --no-merge are options of --atlas");
  if(cl.eigenfunctions > 0) {
    if(cl.atlas || !cl.charts.empty() || cl.method_given || !cl.method_options_given.empty() || cl.cut != "none" ||
       cl.repair || cl.bounded_distortion > 0)
      fail(exit_usage, "--eigenfunctions computes no map: --atlas, --bounded-distortion, --charts, --method, --cut, "
                       "--repair and the method options do not apply");
    if(!cl.output.empty() || !cl.svg.empty() || cl.raw_uv || cl.allow_invalid || cl.color_by_given)
      fail(exit_usage, "--eigenfunctions writes --png and --report only: -o, --svg, --raw-uv, --allow-invalid and "
                       "--color-by need a map");
  }
  if(!cl.charts.empty() && !cl.atlas) {
    if(cl.method_given || !cl.method_options_given.empty() || cl.cut != "none")
      fail(exit_usage, "--charts segments the mesh and computes no map: --method, --cut and the method options do "
                       "not apply");
    if(!cl.output.empty() || !cl.svg.empty() || cl.raw_uv || cl.allow_invalid || cl.color_by_given)
      fail(exit_usage, "--charts writes --png and --report only: -o, --svg, --raw-uv, --allow-invalid and --color-by "
                       "need a map");
  }
  if(cl.cut != "none" && m->needs == Needs::uv) fail(exit_usage, "--cut is for the methods that compute a map");
  if(cl.repair && m->needs == Needs::uv) fail(exit_usage, "--repair is for the methods that compute a map, not evaluate");
  if(cl.repair && (!cl.pin_indices.empty() || !cl.corner_indices.empty() || !cl.constraints_file.empty()))
    fail(exit_usage, "--pin, --corners and --constraints name vertices of the file, which --repair may merge or "
                     "copy; they cannot be used with --repair");
  if(cl.cut != "none" && (!cl.pin_indices.empty() || !cl.corner_indices.empty() || !cl.constraints_file.empty()))
    fail(exit_usage, "--pin, --corners and --constraints name vertices of the input; they cannot be used with --cut");
}

} // namespace

Command_line parse_command_line(int argc, char** argv)
{
  Command_line cl;
  std::vector<std::string> positional;
  for(int i = 1; i < argc; ++i) {
    std::string a = argv[i], inline_value;
    const bool has_inline = a.rfind("--", 0) == 0 && a.find('=') != std::string::npos; // --option=value
    if(has_inline) {
      inline_value = a.substr(a.find('=') + 1);
      a = a.substr(0, a.find('='));
    }
    const Value value = [&]() -> std::string {
      if(has_inline) return inline_value;
      if(i + 1 >= argc) fail(exit_usage, a + " needs a value");
      return argv[++i];
    };
    if(a == "-h" || a == "--help") help_and_exit(argc, argv, i, has_inline, inline_value);
    if(a == "--version" || a == "--list-methods") {
      if(a == "--version") print_version(std::cout);
      else
        for(const Method& m : method_registry()) std::cout << m.name << '\n';
      std::cout.flush();
      std::exit(std::cout ? exit_success : exit_cannot_write);
    }
    if(read_run_option(a, value, cl) || read_placement_option(a, value, cl) || read_solver_option(a, value, cl))
      continue;
    if(a.size() > 1 && a[0] == '-') fail(exit_usage, "unknown option " + a);
    positional.push_back(a);
  }
  if(positional.size() != 1)
    fail(exit_usage, positional.empty() ? "no input mesh given" : "more than one input mesh given");
  cl.input = positional.front();
  if(cl.domain == "sphere" && !cl.method_given) cl.method = sphere_methods().front().name;
  if(!cl.cones.empty() && !cl.method_given) cl.method = "bff"; // the method of the cones
  check_command_line(cl);
  if(cl.domain == "sphere") cl.raw_uv = true; // the unfolding is in the unit square already
  if(cl.bounded_distortion > 0) cl.atlas = true; // the atlas's outputs, with its own charts
  if(cl.atlas) {
    if(!cl.method_given) cl.method = "abf++";
    cl.raw_uv = true; // the packed uv are the texture's already
  }
  return cl;
}

} // namespace unwrap
