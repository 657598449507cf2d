// End-to-end tests of the unwrap tool (tools/unwrap): every registered method runs on an open
// disk, and the outputs parse (the OBJ read back by CGAL and by read_obj_with_uv, the JSON report
// with Boost.PropertyTree, the SVG as XML, the PNG with libpng) and agree with the library (the
// uv of the OBJ are the library's, the report's figures are the judges'); a multi-border, a
// closed and broken meshes and bad command lines get their exit codes and messages; `evaluate`
// judges the uv of an OBJ file written by the tool or by another tool; no output overwrites the
// input or another output, a failed write leaves nothing behind, the report's status agrees
// with the exit code, its keys are documented and --help fits 100 columns.
#include "analytic_meshes.h"
#include "obj_lines.h"
#include "png_decode.h"
#include "test_utils.h"

#include <CGAL/Mesh_parameterization/IO/read_and_repair_mesh.h>
#include <CGAL/Mesh_parameterization/IO/read_mesh.h>
#include <CGAL/Mesh_parameterization/fixed_border.h>
#include <CGAL/Mesh_parameterization/free_border/boundary_first_flattening.h>
#include <CGAL/Mesh_parameterization/free_border/lscm.h>
#include <CGAL/Mesh_parameterization/global/seamlessness.h>
#include <CGAL/Mesh_parameterization/metrics/distortion_metrics.h>
#include <CGAL/Mesh_parameterization/spectral/laplace_beltrami_eigenfunctions.h>
#include <CGAL/Mesh_parameterization/sphere/spherical_validity.h>
#include <CGAL/Mesh_parameterization/validity/uv_validity.h>

#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/boost/graph/generators.h>

#include <boost/property_tree/json_parser.hpp>
#include <boost/property_tree/ptree.hpp>
#include <boost/property_tree/xml_parser.hpp>
#include <boost/test/unit_test.hpp>

#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace MP = CGAL::Mesh_parameterization;
namespace pt = boost::property_tree;
using namespace mp_test;

namespace {

struct Run
{
  int code = -1;
  std::string out, err;
};

std::string slurp(const std::string& path)
{
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::filesystem::path output_dir(const std::string& name)
{
  const std::filesystem::path dir = std::filesystem::path(MP_TEST_OUTPUT_DIR) / name;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

// Runs the tool with `args` (already quoted where needed) after the shell commands `prefix`,
// capturing stdout and stderr.
Run run_tool(const std::string& prefix, const std::string& args)
{
  static int counter = 0;
  const std::filesystem::path base = std::filesystem::path(MP_TEST_OUTPUT_DIR) / ("run_" + std::to_string(counter++));
  std::filesystem::create_directories(MP_TEST_OUTPUT_DIR);
  const std::string command = prefix + "\"" + MP_UNWRAP_TOOL + "\" " + args + " >\"" + base.string() + ".out\" 2>\"" +
                              base.string() + ".err\" </dev/null";
  const int status = std::system(command.c_str());
  Run r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(base.string() + ".out");
  r.err = slurp(base.string() + ".err");
  BOOST_TEST_MESSAGE(prefix << "unwrap " << args << " -> " << r.code << "; " << r.err);
  return r;
}

Run unwrap(const std::string& args) { return run_tool("", args); }

std::string shell_arg(const std::filesystem::path& p) { return "\"" + p.string() + "\""; }

// The same, in an address space of 2 GB.
Run unwrap_limited(const std::string& args) { return run_tool("ulimit -v 2000000; ", args); }

// The same, from the folder `dir`, for relative paths.
Run unwrap_in(const std::filesystem::path& dir, const std::string& args)
{
  return run_tool("cd " + shell_arg(dir) + " && ", args);
}

std::vector<std::string> registered_methods()
{
  const Run r = unwrap("--list-methods");
  BOOST_REQUIRE_EQUAL(r.code, 0);
  std::vector<std::string> names;
  std::istringstream is(r.out);
  for(std::string line; std::getline(is, line);)
    if(!line.empty()) names.push_back(line);
  return names;
}

pt::ptree read_json(const std::string& path)
{
  pt::ptree tree;
  pt::read_json(path, tree); // throws on malformed JSON
  return tree;
}

using Corner_map = Mesh::Property_map<Mesh::Halfedge_index, Point_2>;

// The mesh and corner uv of an OBJ written by the tool.
std::pair<Mesh, Corner_map> read_back(const std::string& obj)
{
  Mesh m;
  Corner_map uv = m.add_property_map<Mesh::Halfedge_index, Point_2>("h:uv").first;
  const MP::Outcome r = MP::IO::read_obj_with_uv(obj, m, uv);
  BOOST_TEST_REQUIRE(bool(r), r.message());
  return {std::move(m), uv};
}

// The outputs of a run with --output-dir are all there and parse.
void check_outputs_parse(const std::filesystem::path& dir, const std::string& stem, std::size_t faces)
{
  const std::string obj = (dir / (stem + ".obj")).string();
  Mesh by_cgal;
  BOOST_TEST(CGAL::IO::read_OBJ(obj, by_cgal)); // CGAL's own reader takes the file
  BOOST_TEST(by_cgal.number_of_faces() == faces);
  BOOST_TEST(read_back(obj).first.number_of_faces() == faces);
  BOOST_TEST(slurp((dir / (stem + ".mtl")).string()).find("map_Kd checkerboard.png") != std::string::npos);
  const Png_image texture = decode_png((dir / "checkerboard.png").string());
  BOOST_TEST(texture.width > 0);
  BOOST_TEST(texture.width == texture.height);
  pt::ptree svg;
  BOOST_CHECK_NO_THROW(pt::read_xml((dir / (stem + "_uv.svg")).string(), svg));
  BOOST_TEST(svg.count("svg") == 1u);
  const Png_image views = decode_png((dir / (stem + "_views.png")).string());
  BOOST_TEST(views.width == 1024);
  BOOST_TEST(views.height == 512);
  const pt::ptree report = read_json((dir / (stem + "_report.json")).string());
  BOOST_TEST(report.get<std::size_t>("input.faces") == faces);
  BOOST_TEST(!report.get<std::string>("tool.version").empty());
}

double relative_difference(double a, double b) { return std::abs(a - b) / std::max({1.0, std::abs(a), std::abs(b)}); }

// A mesh, a method (and more options), the exit codes its class may give.
struct Mesh_case
{
  const char* file;
  const char* method;
  const char* options;
  std::vector<int> codes;
};

// Each case gets an exit code of its class; when computed, its outputs parse and the report
// agrees with the exit code; when refused, one line that starts with "unwrap: ".
void check_mesh_classes(const std::vector<Mesh_case>& cases, std::string (*path)(const std::string&))
{
  for(std::size_t i = 0; i < cases.size(); ++i) {
    const Mesh_case& c = cases[i];
    const std::string stem = std::filesystem::path(c.file).stem().string();
    const std::filesystem::path dir = output_dir("class_" + std::to_string(i) + "_" + c.method + "_" + stem);
    const Run r = unwrap(std::string("--method ") + c.method + " " + c.options + " --output-dir " + shell_arg(dir) +
                         " " + shell_arg(path(c.file)));
    const std::string what = std::string(c.file) + " " + c.method + " " + c.options;
    BOOST_TEST((std::find(c.codes.begin(), c.codes.end(), r.code) != c.codes.end()), what << " -> " << r.code << ": " << r.err);
    if(r.code == 0 || r.code == 5) {
      check_outputs_parse(dir, stem, read_mesh(path(c.file)).number_of_faces());
      const pt::ptree report = read_json((dir / (stem + "_report.json")).string());
      BOOST_TEST(report.get<int>("exit_code") == r.code, what);
      BOOST_TEST(report.get<std::string>("status") == (r.code == 0 ? "success" : "invalid-map"), what);
    } else {
      BOOST_TEST(r.err.find("unwrap: ") == 0u, what);
      BOOST_TEST(std::count(r.err.begin(), r.err.end(), '\n') == 1, what); // one line
      BOOST_TEST(!std::filesystem::exists(dir / (stem + "_report.json")), what);
    }
  }
}

} // namespace

// Every key of the report's object `t`, found at `path`, has a row in tools/unwrap/report_schema.md;
// the keys of the library's phases under `<phases>.seconds` are documented as `<phase>`.
void check_keys_documented(const pt::ptree& t, const std::string& path)
{
  static const std::string doc = slurp(std::string(MP_TEST_DATA_DIR) + "/../tools/unwrap/report_schema.md");
  for(const auto& [key, child] : t) {
    if(key.empty()) { // an array: the keys of its objects are documented as `path[].key`
      for(const auto& [k, v] : child) BOOST_TEST(doc.find("| `" + path + "[]." + k + "` |") != std::string::npos, k);
      return;
    }
    const bool phase = path.ends_with(".seconds");
    const std::string name = phase ? path + ".<phase>" : path + "." + key;
    BOOST_TEST(doc.find("| `" + name + "` |") != std::string::npos, name);
    if(!phase) check_keys_documented(child, name);
  }
}

BOOST_AUTO_TEST_SUITE(unwrap_tool)

BOOST_AUTO_TEST_CASE(help_lists_every_registered_method)
{
  const std::vector<std::string> names = registered_methods();
  for(const char* expected : {"tutte", "chord", "wachspress", "harmonic", "mvc", "shape-preserving", "lscm", "dcp",
                              "spectral-conformal", "bff", "isomap", "evaluate"})
    BOOST_TEST((std::find(names.begin(), names.end(), expected) != names.end()), expected);
  const Run help = unwrap("--help");
  BOOST_TEST(help.code == 0);
  for(const auto& n : names) BOOST_TEST(help.out.find("  " + n + " ") != std::string::npos, n);
  const Run version = unwrap("--version");
  BOOST_TEST(version.code == 0);
  BOOST_TEST(version.out.find("CGAL") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(every_method_unwraps_an_open_disk)
{
  const std::string input = data_file("nefertiti.off");
  const std::size_t faces = read_mesh(input).number_of_faces();
  for(const std::string& method : registered_methods()) {
    if(method == "evaluate") continue;
    const std::filesystem::path dir = output_dir("disk_" + method);
    const Run r = unwrap("--method " + method + " --output-dir " + shell_arg(dir) + " " + shell_arg(input));
    // computed: valid (0) or not (5), and the report says which
    BOOST_TEST_REQUIRE((r.code == 0 || r.code == 5), method << ": " << r.err);
    BOOST_TEST(r.out.empty()); // nothing on stdout that was not asked for
    check_outputs_parse(dir, "nefertiti", faces);
    const pt::ptree report = read_json((dir / "nefertiti_report.json").string());
    BOOST_TEST(report.get<std::string>("method.name") == method);
    BOOST_TEST(report.get<bool>("validity.valid") == (r.code == 0), method);
    BOOST_TEST(report.get<std::string>("status") == (r.code == 0 ? "success" : "invalid-map"), method);
    BOOST_TEST(report.get<int>("exit_code") == r.code, method);
    BOOST_TEST(report.get<double>("total_seconds") >= 0.);
  }
}

BOOST_AUTO_TEST_CASE(obj_uv_and_report_equal_the_library)
{
  const std::string input = data_file("nefertiti.off");
  const Mesh mesh = read_mesh(input);
  auto uv = get(CGAL::dynamic_vertex_property_t<Point_2>(), mesh);
  BOOST_REQUIRE(MP::barycentric_map(mesh, uv, MP::parameters::weights(MP::Mean_value_weights{})
                                                .border_shape(MP::Square_border{})
                                                .border_distribution(MP::Uniform_distribution{})));
  const std::filesystem::path dir = output_dir("library");
  const Run r = unwrap("--method mvc --border square --distribution uniform --raw-uv --quiet -o " +
                       shell_arg(dir / "raw.obj") + " --report " + shell_arg(dir / "raw.json") + " " + shell_arg(input));
  BOOST_REQUIRE_EQUAL(r.code, 0);
  BOOST_TEST(r.err.empty()); // --quiet
  auto [back, corner] = read_back((dir / "raw.obj").string());
  BOOST_REQUIRE_EQUAL(back.number_of_vertices(), mesh.number_of_vertices());
  // same vertex order as the input file: the uv of every corner is the library's, exactly
  double worst = 0;
  for(auto h : halfedges(back))
    if(!back.is_border(h)) {
      const Point_2 q = get(uv, Mesh::Vertex_index(std::size_t(target(h, back))));
      worst = std::max({worst, std::abs(get(corner, h).x() - q.x()), std::abs(get(corner, h).y() - q.y())});
    }
  BOOST_TEST(worst == 0.);

  // the report's figures are the judges' figures on the library's map
  const MP::Distortion_metrics m = MP::distortion_metrics(mesh, uv);
  const MP::Uv_validity<Mesh> v = MP::check_uv_validity(mesh, uv);
  const pt::ptree report = read_json((dir / "raw.json").string());
  BOOST_TEST(report.get<std::size_t>("validity.flipped_faces") == v.flipped_faces.size());
  BOOST_TEST(report.get<std::size_t>("validity.overlapping_face_pairs") == v.overlaps.size());
  BOOST_TEST(report.get<bool>("validity.bijective") == v.is_bijective());
  for(auto [key, value] : std::vector<std::pair<std::string, double>>{
        {"l2_stretch.rms", m.l2_stretch.rms},
        {"linf_stretch.max", m.linf_stretch.max},
        {"conformal_distortion.mean", m.conformal_distortion.mean},
        {"conformal_distortion.max", m.conformal_distortion.max},
        {"area_distortion.mean", m.area_distortion.mean},
        {"angle_error_degrees.mean", m.angle_error_degrees.mean},
        {"symmetric_dirichlet.mean", m.symmetric_dirichlet.mean},
        {"uv_scale", m.uv_scale}})
    BOOST_TEST(relative_difference(report.get<double>("distortion." + key), value) < 1e-12, key);
  BOOST_TEST(report.get<std::size_t>("input.border_loops") == 1u);
  BOOST_TEST(report.get<long>("input.genus") == 0);
  BOOST_TEST(report.get<std::string>("method.options.border") == "square");

  // without --raw-uv the OBJ has the same layout fitted into the unit square
  const Run fitted = unwrap("--method mvc --border square --distribution uniform -q -o " + shell_arg(dir / "fit.obj") +
                            " " + shell_arg(input));
  BOOST_REQUIRE_EQUAL(fitted.code, 0);
  auto [back2, corner2] = read_back((dir / "fit.obj").string());
  double umin = 1e300, umax = -1e300, vmax = -1e300;
  worst = 0;
  for(auto h : halfedges(back2))
    if(!back2.is_border(h)) {
      umin = std::min(umin, get(corner2, h).x());
      umax = std::max(umax, get(corner2, h).x());
      vmax = std::max(vmax, get(corner2, h).y());
      // the unit square border stays the unit square
      const Point_2 q = get(uv, Mesh::Vertex_index(std::size_t(target(h, back2))));
      worst = std::max({worst, std::abs(get(corner2, h).x() - q.x()), std::abs(get(corner2, h).y() - q.y())});
    }
  BOOST_TEST(umin == 0.);
  BOOST_TEST(umax == 1.);
  BOOST_TEST(vmax == 1.);
  BOOST_TEST(worst < 1e-15);
}

BOOST_AUTO_TEST_CASE(reads_off_obj_ply_and_stl)
{
  const Mesh mesh = read_mesh(data_file("nefertiti.off"));
  const std::filesystem::path dir = output_dir("formats");
  double first = -1;
  for(const char* ext : {".off", ".obj", ".ply", ".stl"}) {
    const std::filesystem::path file = dir / (std::string("nefertiti") + ext);
    BOOST_REQUIRE(CGAL::IO::write_polygon_mesh(file.string(), mesh, CGAL::parameters::stream_precision(17)));
    const Run r = unwrap("-q --report " + shell_arg(dir / (std::string("report") + ext + ".json")) + " " + shell_arg(file));
    BOOST_TEST(r.code == 0, ext << ": " << r.err);
    const pt::ptree report = read_json((dir / (std::string("report") + ext + ".json")).string());
    BOOST_TEST(report.get<std::size_t>("input.faces") == mesh.number_of_faces(), ext);
    // the same mesh whatever the format (STL repeats the points of every triangle; CGAL merges them)
    const double shear = report.get<double>("distortion.conformal_distortion.mean");
    if(first < 0) first = shear;
    BOOST_TEST(relative_difference(shear, first) < 1e-6, ext);
  }
}

BOOST_AUTO_TEST_CASE(report_on_stdout_and_lscm_pins)
{
  const std::string input = data_file("nefertiti.off");
  const Run r = unwrap("--method lscm --pin 0:0,0 --pin 10:1,0 --report - " + shell_arg(input));
  BOOST_REQUIRE_EQUAL(r.code, 0);
  std::istringstream is(r.out);
  pt::ptree report;
  BOOST_REQUIRE_NO_THROW(pt::read_json(is, report)); // stdout is the report and nothing else
  BOOST_TEST(report.get_child("method.options.pins").size() == 2u);
  // the library with the same pins gives the same figures
  const Mesh mesh = read_mesh(input);
  auto uv = get(CGAL::dynamic_vertex_property_t<Point_2>(), mesh);
  const std::vector<std::pair<Mesh::Vertex_index, Point_2>> pins{{Mesh::Vertex_index(0), Point_2(0, 0)},
                                                                 {Mesh::Vertex_index(10), Point_2(1, 0)}};
  BOOST_REQUIRE(MP::lscm(mesh, uv, MP::parameters::pins(pins)));
  const MP::Distortion_metrics m = MP::distortion_metrics(mesh, uv);
  BOOST_TEST(relative_difference(report.get<double>("distortion.conformal_distortion.mean"),
                                 m.conformal_distortion.mean) < 1e-12);
  BOOST_TEST(relative_difference(report.get<double>("distortion.l2_stretch_unscaled"), m.l2_stretch_unscaled) < 1e-12);
}

// bff: a free border without --border, the shape of --border with it; bijective on nefertiti,
// with the library's figures; --border projected is the method's refusal, not a crash.
BOOST_AUTO_TEST_CASE(bff_free_and_square_borders)
{
  const std::string input = data_file("nefertiti.off");
  const Mesh mesh = read_mesh(input);
  auto uv = get(CGAL::dynamic_vertex_property_t<Point_2>(), mesh);
  for(const std::string border : {"", "square"}) {
    const Run r = unwrap("--method bff " + (border.empty() ? "" : "--border " + border + " ") + "--report - " + shell_arg(input));
    BOOST_TEST_REQUIRE(r.code == 0, border << ": " << r.err);
    std::istringstream is(r.out);
    pt::ptree report;
    BOOST_REQUIRE_NO_THROW(pt::read_json(is, report));
    BOOST_TEST(report.get<bool>("validity.bijective"), border);
    BOOST_TEST(report.get<std::string>("method.options.border") == (border.empty() ? "free" : border));
    const MP::Result l = border.empty() ? MP::boundary_first_flattening(mesh, uv)
                                        : MP::boundary_first_flattening(mesh, uv, MP::parameters::border_shape(MP::Square_border{}));
    BOOST_REQUIRE(bool(l));
    BOOST_TEST(relative_difference(report.get<double>("distortion.conformal_distortion.mean"),
                                   MP::distortion_metrics(mesh, uv).conformal_distortion.mean) < 1e-12, border);
  }
  const Run projected = unwrap("--method bff --border projected " + shell_arg(input));
  BOOST_TEST(projected.code != 0);
  BOOST_TEST(projected.err.find("border_shape") != std::string::npos, projected.err);
}

BOOST_AUTO_TEST_CASE(multi_border_mesh)
{
  const std::string input = data_file("head_3_borders.off");
  const Run fixed = unwrap("--method mvc " + shell_arg(input));
  BOOST_TEST(fixed.code == 3);
  BOOST_TEST(fixed.err.find("3 border loops") != std::string::npos);
  BOOST_TEST(fixed.err.find("lscm") != std::string::npos); // says what to try
  const std::filesystem::path dir = output_dir("multi_border");
  const Run free = unwrap("--method lscm --output-dir " + shell_arg(dir) + " " + shell_arg(input));
  BOOST_TEST_REQUIRE((free.code == 0 || free.code == 5), free.err);
  check_outputs_parse(dir, "head_3_borders", read_mesh(input).number_of_faces());
  const pt::ptree report = read_json((dir / "head_3_borders_report.json").string());
  BOOST_TEST(report.get<std::size_t>("input.border_loops") == 3u);
  BOOST_TEST(report.get<long>("input.genus") == 0);
}

// ABF++ reports its convergence figures; --convex-border keeps the border convex (a bijective
// map); one iteration is a warning, not a failure.
BOOST_AUTO_TEST_CASE(angle_space_figures_and_convex_border)
{
  const std::string input = shell_arg(data_file("nefertiti.off"));
  const std::filesystem::path dir = output_dir("angle_space");
  const Run plain = unwrap("--method abf++ --report " + shell_arg(dir / "abf.json") + " " + input);
  BOOST_TEST_REQUIRE(plain.code == 0, plain.err);
  const pt::ptree a = read_json((dir / "abf.json").string());
  BOOST_TEST(a.get<double>("method.figures.gradient_norm") < 1e-6);
  BOOST_TEST(a.get<double>("method.figures.reconstruction_residual") < 1e-8);
  BOOST_TEST(a.get<std::size_t>("method.figures.convex_border_constraints") == 0u);
  BOOST_TEST(a.get<std::string>("status") == "success");

  const Run convex = unwrap("--method abf++ --convex-border --report " + shell_arg(dir / "convex.json") + " " + input);
  BOOST_TEST_REQUIRE(convex.code == 0, convex.err);
  const pt::ptree c = read_json((dir / "convex.json").string());
  BOOST_TEST(c.get<double>("method.figures.convex_border_constraints") > 0);
  BOOST_TEST(c.get<bool>("validity.bijective"));

  const Run one = unwrap("--method abf++ --iterations 1 --report " + shell_arg(dir / "one.json") + " " + input);
  BOOST_TEST(one.code == 0, one.err); // the one-step map is still valid
  BOOST_TEST(one.err.find("warning") != std::string::npos);
  const pt::ptree o = read_json((dir / "one.json").string());
  BOOST_TEST(o.get<std::string>("status") == "not-converged");
  BOOST_TEST(o.get<std::string>("method.status") == "not-converged");
  BOOST_TEST(o.get<int>("exit_code") == 0);
}

// Circle patterns: registered beside abf++, its figures in the report, a valid map; a closed
// mesh is refused with the status of the library.
BOOST_AUTO_TEST_CASE(circle_patterns_method)
{
  const std::string input = shell_arg(data_file("nefertiti.off"));
  const std::filesystem::path dir = output_dir("circle_patterns");
  const Run run = unwrap("--method circle-patterns --report " + shell_arg(dir / "cp.json") + " " + input);
  BOOST_TEST_REQUIRE(run.code == 0, run.err);
  const pt::ptree r = read_json((dir / "cp.json").string());
  BOOST_TEST(r.get<std::string>("status") == "success");
  BOOST_TEST(r.get<double>("method.figures.gradient_norm") < 1e-10);
  BOOST_TEST(r.get<double>("method.figures.smallest_intersection_angle") > 0);
  BOOST_TEST(r.get<double>("method.figures.reconstruction_residual") < 1e-9);
  BOOST_TEST(r.get<double>("method.figures.delaunay_constraints") > 0);
  BOOST_TEST(r.get<std::size_t>("validity.flipped_faces") == 0u);

  const Run closed = unwrap("--method circle-patterns " + shell_arg(data_file("cow.off")));
  BOOST_TEST(closed.code == 3); // the input class of a closed mesh, as for abf++
}

// The distortion energies: their figures in the report, their options, and the classical
// optimizer on a hierarchy.
BOOST_AUTO_TEST_CASE(distortion_energies_and_their_options)
{
  const std::string input = shell_arg(data_file("nefertiti.off"));
  const std::filesystem::path dir = output_dir("distortion");
  const Run mips = unwrap("--method mips --report " + shell_arg(dir / "mips.json") + " " + input);
  BOOST_TEST_REQUIRE(mips.code == 0, mips.err);
  const pt::ptree m = read_json((dir / "mips.json").string());
  BOOST_TEST(m.get<double>("method.figures.energy") < m.get<double>("method.figures.initial_energy"));
  BOOST_TEST(m.get<double>("method.figures.energy") >= 2.); // sigma1/sigma2 + sigma2/sigma1
  BOOST_TEST(m.get<std::string>("method.figures.stopped_by") == "energy-decrease");
  BOOST_TEST(m.get<bool>("validity.bijective"));

  const Run linf = unwrap("--method stretch --order 8 --optimizer relaxation --multiresolution --report " +
                          shell_arg(dir / "linf.json") + " " + input);
  BOOST_TEST_REQUIRE(linf.code == 0, linf.err);
  const pt::ptree l = read_json((dir / "linf.json").string());
  BOOST_TEST(l.get<std::string>("method.options.optimizer") == "relaxation");
  BOOST_TEST(l.get<double>("method.options.order") == 8.);
  BOOST_TEST(l.get<bool>("validity.bijective"));

  BOOST_TEST(unwrap("--method mips --order 3 " + input).code == 1);     // mips has no order
  BOOST_TEST(unwrap("--method combined --theta -1 " + input).code == 1); // theta >= 0
  BOOST_TEST(unwrap("--method arap --optimizer lbfgs " + input).code == 1);
  const Run one = unwrap("--method symmetric-dirichlet --iterations 1 " + input);
  BOOST_TEST(one.code == 0, one.err);
  BOOST_TEST(one.err.find("warning") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(closed_and_broken_meshes_get_their_exit_codes)
{
  const std::filesystem::path dir = output_dir("broken");
  // a closed tetrahedron
  std::ofstream(dir / "tetrahedron.off") << "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";
  for(const char* method : {"mvc", "lscm"}) {
    const Run closed = unwrap(std::string("--method ") + method + " " + shell_arg(dir / "tetrahedron.off"));
    BOOST_TEST(closed.code == 3, method);
    BOOST_TEST(closed.err.find("closed") != std::string::npos, method);
    BOOST_TEST(closed.err.find("cut") != std::string::npos, method);
  }
  const Run quads = unwrap(shell_arg(data_file("cube_quad.off")));
  BOOST_TEST(quads.code == 3);
  BOOST_TEST(quads.err.find("triangulate") != std::string::npos);
  const Run moebius = unwrap(shell_arg(data_file("moebius.off")));
  BOOST_TEST(moebius.code == 3);
  BOOST_TEST(moebius.err.find("orient") != std::string::npos);
  const Run missing = unwrap(shell_arg(dir / "no_such_file.off"));
  BOOST_TEST(missing.code == 2);
  std::ofstream(dir / "garbage.off") << "OFF\n3 1 0\n0 0 zero\n";
  const Run garbage = unwrap(shell_arg(dir / "garbage.off"));
  BOOST_TEST(garbage.code == 2);
}

// --cut tree: closed meshes, handles and several borders become a disk; the OBJ keeps one v per
// vertex and splits the vt along the seams, and evaluate gives the same verdict.
BOOST_AUTO_TEST_CASE(cut_tree_unwraps_any_manifold_mesh)
{
  const std::filesystem::path dir = output_dir("cut");
  Mesh icosahedron;
  CGAL::make_icosahedron(icosahedron, Point_3(0, 0, 0), 1.0);
  BOOST_REQUIRE(CGAL::IO::write_polygon_mesh((dir / "icosahedron.off").string(), icosahedron,
                                             CGAL::parameters::stream_precision(17)));
  Mesh torus = make_grid(24, 12, [](int i, int j) { return i % 8 == 3 && j % 6 == 2; }, true); // genus 1, 6 holes
  BOOST_REQUIRE(CGAL::IO::write_polygon_mesh((dir / "torus.off").string(), torus, CGAL::parameters::stream_precision(17)));
  for(const std::string name : {"icosahedron", "torus"}) {
    const std::string input = shell_arg(dir / (name + ".off"));
    BOOST_TEST(unwrap("-q --method mvc " + input).code == 3, name); // not a disk without --cut
    const Run r = unwrap("--cut tree --method mvc -o " + shell_arg(dir / (name + ".obj")) + " --report " +
                         shell_arg(dir / (name + ".json")) + " " + input);
    BOOST_TEST_REQUIRE(r.code == 0, name << ": " << r.err);
    const pt::ptree report = read_json((dir / (name + ".json")).string());
    BOOST_TEST(report.get<std::size_t>("cut.seam_edges") > 0u, name);
    BOOST_TEST(report.get<bool>("validity.bijective"), name);
    const std::string obj = slurp((dir / (name + ".obj")).string());
    std::size_t v = 0, vt = 0;
    std::istringstream is(obj);
    for(std::string line; std::getline(is, line);) {
      if(line.rfind("v ", 0) == 0) ++v;
      if(line.rfind("vt ", 0) == 0) ++vt;
    }
    BOOST_TEST(v == read_mesh((dir / (name + ".off")).string()).number_of_vertices(), name);
    BOOST_TEST(vt > v, name); // the seams split the texture coordinates
    const Run again = unwrap("--method evaluate --report " + shell_arg(dir / (name + "_again.json")) + " " +
                             shell_arg(dir / (name + ".obj")));
    BOOST_TEST(again.code == 0, name << ": " << again.err);
    BOOST_TEST(read_json((dir / (name + "_again.json")).string()).get<std::size_t>("input.border_loops") ==
                 report.get<std::size_t>("input.border_loops"), name); // the seams glue: same surface
  }
  const std::string torus_file = shell_arg(dir / "torus.off");
  const int lscm_code = unwrap("--cut tree --method lscm -q " + torus_file).code;
  BOOST_TEST((lscm_code == 0 || lscm_code == 5)); // computed; LSCM may overlap on a cut torus
  BOOST_TEST(unwrap("--cut scissors " + torus_file).code == 1);
  const Run seamster = unwrap("--cut seamster --method mvc -q --report " + shell_arg(dir / "seamster.json") + " " +
                              shell_arg(dir / "icosahedron.off"));
  BOOST_TEST(seamster.code == 0, seamster.err);
  BOOST_TEST(read_json((dir / "seamster.json").string()).get<std::string>("cut.method") == "seamster");
  const Run hidden = unwrap("--cut hidden --method mvc -q --report " + shell_arg(dir / "hidden.json") + " " +
                            shell_arg(data_file("cow.off")));
  BOOST_TEST(hidden.code == 0, hidden.err);
  const auto hidden_report = read_json((dir / "hidden.json").string());
  BOOST_TEST(hidden_report.get<std::string>("cut.method") == "hidden");
  BOOST_TEST(hidden_report.get<std::size_t>("cut.seam_edges") > 0u);
  const Run gu = unwrap("--cut gu --method mvc -q --report " + shell_arg(dir / "gu.json") + " " + shell_arg(dir / "icosahedron.off"));
  BOOST_TEST(gu.code == 0, gu.err);
  BOOST_TEST(read_json((dir / "gu.json").string()).get_child("cut.linf_stretch_per_step").size() >= 1u);
  BOOST_TEST(unwrap("--cut tree --method lscm --pin 0:0,0 --pin 1:1,0 " + torus_file).code == 1);
}

BOOST_AUTO_TEST_CASE(bad_command_lines_are_usage_errors)
{
  const std::string input = shell_arg(data_file("nefertiti.off"));
  for(const std::string& args : {std::string("--method nope ") + input,
                                 std::string("--method mvc --pin 0:0,0 --pin 1:1,0 ") + input, // not an mvc option
                                 std::string("--border hexagon ") + input,
                                 std::string("--method lscm --pin 0:0,0 ") + input,         // one pin
                                 std::string("--corners 0,1,2,99999 --border square ") + input,
                                 std::string("--lambda 2 --method dcp ") + input,
                                 std::string("--lambda 0 --method dcp ") + input,           // the library refuses it
                                 std::string("--help nope"),
                                 std::string("--method lscm --convex-border ") + input,     // not an lscm option
                                 std::string("--frobnicate ") + input,
                                 std::string(""),
                                 std::string("--color-by beauty ") + input}) {
    const Run r = unwrap(args);
    BOOST_TEST(r.code == 1, args);
    BOOST_TEST(r.err.find("unwrap: ") == 0u, args);
    BOOST_TEST(r.out.empty(), args);
  }
  // corners that are not on the border: the library's own check, still a usage error
  const Mesh mesh = read_mesh(data_file("nefertiti.off"));
  std::string interior;
  for(auto v : vertices(mesh))
    if(!CGAL::is_border(v, mesh)) {
      interior = std::to_string(std::size_t(v));
      break;
    }
  const Run corners = unwrap("--border square --corners " + interior + "," + interior + "," + interior + "," +
                             interior + " " + input);
  BOOST_TEST(corners.code == 1);
  BOOST_TEST(corners.err.find("corner") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(evaluate_judges_an_obj_layout)
{
  const std::filesystem::path dir = output_dir("evaluate");
  const std::string input = shell_arg(data_file("nefertiti.off"));
  BOOST_REQUIRE_EQUAL(unwrap("-q --method lscm -o " + shell_arg(dir / "lscm.obj") + " --report " + shell_arg(dir / "lscm.json") + " " + input).code, 0);
  const Run again = unwrap("--method evaluate --report " + shell_arg(dir / "again.json") + " --svg " +
                           shell_arg(dir / "again.svg") + " --png " + shell_arg(dir / "again.png") + " " + shell_arg(dir / "lscm.obj"));
  BOOST_REQUIRE_EQUAL(again.code, 0);
  const pt::ptree a = read_json((dir / "lscm.json").string()), b = read_json((dir / "again.json").string());
  // the OBJ is fitted into the unit square: scale-free figures are unchanged
  for(const char* key : {"distortion.conformal_distortion.mean", "distortion.l2_stretch.rms", "distortion.angle_error.mean"})
    BOOST_TEST(relative_difference(a.get<double>(key), b.get<double>(key)) < 1e-9, key);
  BOOST_TEST(b.get<bool>("validity.bijective"));

  // a layout with two vertices swapped: flipped faces, exit 5 unless --allow-invalid
  std::ifstream in(dir / "lscm.obj");
  std::ofstream out(dir / "swapped.obj");
  std::vector<std::string> vt_lines;
  std::vector<std::string> lines;
  for(std::string line; std::getline(in, line);) lines.push_back(line);
  std::vector<std::size_t> vt_index;
  for(std::size_t i = 0; i < lines.size(); ++i)
    if(lines[i].rfind("vt ", 0) == 0) vt_index.push_back(i);
  BOOST_REQUIRE(vt_index.size() > 100);
  std::swap(lines[vt_index[40]], lines[vt_index[90]]);
  for(const auto& line : lines) out << line << '\n';
  out.close();
  const Run bad = unwrap("--method evaluate --report " + shell_arg(dir / "swapped.json") + " " + shell_arg(dir / "swapped.obj"));
  BOOST_TEST(bad.code == 5);
  BOOST_TEST(bad.err.find("flipped face") != std::string::npos);
  const pt::ptree s = read_json((dir / "swapped.json").string());
  BOOST_TEST(s.get<std::size_t>("validity.flipped_faces") > 0u);
  BOOST_TEST(!s.get<bool>("validity.valid"));
  BOOST_TEST(s.get<std::string>("status") == "invalid-map"); // never a success
  BOOST_TEST(s.get<int>("exit_code") == 5);
  BOOST_TEST(s.get<std::string>("message").find("flipped face") != std::string::npos);
  const Run allowed = unwrap("--allow-invalid --method evaluate --report " + shell_arg(dir / "allowed.json") + " " +
                             shell_arg(dir / "swapped.obj"));
  BOOST_TEST(allowed.code == 0);
  const pt::ptree al = read_json((dir / "allowed.json").string());
  BOOST_TEST(al.get<std::string>("status") == "invalid-map"); // still not valid, but allowed
  BOOST_TEST(al.get<int>("exit_code") == 0);
  // a file without texture coordinates cannot be evaluated
  BOOST_TEST(unwrap("--method evaluate " + shell_arg(data_file("cat_head.obj"))).code == 2);
}

BOOST_AUTO_TEST_CASE(evaluate_layouts_of_other_tools, *boost::unit_test::precondition(shared_set_present{}))
{
  // boundary-first-flattening's own uv, with seams (punctured torus: vt > v)
  for(const char* name : {"maze.obj", "punctured-torus.obj"}) {
    const std::filesystem::path dir = output_dir(std::string("other_") + name);
    const Run r = unwrap("--method evaluate --allow-invalid --output-dir " + shell_arg(dir) + " " + shell_arg(shared_file(name)));
    BOOST_TEST(r.code == 0, name << ": " << r.err);
    const std::string stem = std::filesystem::path(name).stem().string();
    check_outputs_parse(dir, stem, read_mesh(shared_file(name)).number_of_faces());
  }
}

// The shared meshes of each class: an open disk, a multi-boundary mesh, a closed one and the
// broken ones all get an exit code of their class, with outputs that parse when computed. Zero-
// area faces are mapped (mollified edge lengths), not refused.
BOOST_AUTO_TEST_CASE(shared_meshes_of_each_class, *boost::unit_test::precondition(shared_set_present{}))
{
  check_mesh_classes({{"camelhead.off", "lscm", "", {0, 5}},     {"mannequin-devil.off", "mvc", "", {0}},
                      {"lion.off", "dcp", "", {0, 5}},           {"lion.off", "harmonic", "", {3}},
                      {"cow.off", "lscm", "", {3}},              {"bunny.off", "mvc", "", {3}},
                      {"inverted_triangles.obj", "lscm", "", {3}}, {"cubes.off", "mvc", "", {3}},
                      {"hourglass_ico.obj", "mvc", "", {3}},     {"triple_vierbein.obj", "mvc", "", {3}},
                      {"zero_area_face.obj", "mvc", "", {0}},    {"degtri_sliding.off", "mvc", "", {0}},
                      {"blobby-shuffled.off", "lscm", "", {3}}, {"cow_common3d.obj", "mvc", "", {3}}},
                     shared_file);
}

// The same classes on the meshes of data/, so that a lone clone checks each of them: closed
// (cow), genus 1 (torus), several borders (head, lion, the elephant's 106 holes and genus 3),
// genus 2 (eight), and the broken ones.
BOOST_AUTO_TEST_CASE(bundled_meshes_of_each_class)
{
  check_mesh_classes({{"cow.off", "lscm", "", {3}},                 {"cow.off", "mvc", "--cut tree", {0, 5}},
                      {"torus.obj", "mvc", "", {3}},                {"torus.obj", "mvc", "--cut tree", {0, 5}},
                      {"eight.off", "lscm", "", {3}},               {"eight.off", "lscm", "--cut tree", {0, 5}},
                      {"head_3_borders.off", "harmonic", "", {3}},  {"head_3_borders.off", "dcp", "", {0, 5}},
                      {"lion.off", "harmonic", "", {3}},            {"lion.off", "lscm", "", {0, 5}},
                      {"elephant-with-holes.off", "mvc", "", {3}},  {"blob.off", "mvc", "", {0}},
                      {"cube_quad.off", "mvc", "", {3}},            {"cubes.off", "mvc", "", {3}},
                      {"hourglass_ico.obj", "mvc", "", {3}},        {"triple_vierbein.obj", "mvc", "", {3}},
                      {"zero_area_face.obj", "mvc", "", {0}},       {"degtri_sliding.off", "mvc", "", {0}},
                      {"blobby-shuffled.off", "lscm", "", {3}},     {"moebius.off", "lscm", "", {3}},
                      {"moebius.off", "mvc", "--cut tree", {3}}},
                     data_file);
}

// --help fits 100 columns with one line per method; --help METHOD says what the method needs
// and which options it reads, in 100 columns too.
BOOST_AUTO_TEST_CASE(help_fits_100_columns_with_a_line_per_method)
{
  auto lines_of = [](const std::string& text) {
    std::vector<std::string> lines;
    std::istringstream is(text);
    for(std::string line; std::getline(is, line);) lines.push_back(line);
    return lines;
  };
  const Run help = unwrap("--help");
  BOOST_REQUIRE_EQUAL(help.code, 0);
  for(const std::string& line : lines_of(help.out)) BOOST_TEST(line.size() <= 100u, line);
  const auto lines = lines_of(help.out);
  for(const std::string& name : registered_methods()) {
    const auto line = std::find_if(lines.begin(), lines.end(),
                                   [&](const std::string& l) { return l.rfind("  " + name + " ", 0) == 0; });
    BOOST_TEST_REQUIRE((line != lines.end()), name);
    BOOST_TEST((std::next(line) == lines.end() || std::next(line)->rfind(std::string(22, ' '), 0) != 0),
               name << ": its summary takes more than one line");
    const Run method = unwrap("--help " + name);
    BOOST_TEST(method.code == 0, name);
    BOOST_TEST(method.out.find("unwrap --method " + name) == 0u, name);
    BOOST_TEST(method.out.find("Needs:") != std::string::npos, name);
    for(const std::string& line : lines_of(method.out)) BOOST_TEST(line.size() <= 100u, name << ": " << line);
  }
  // each method's own options, and not the others
  const Run lscm = unwrap("--help=lscm");
  BOOST_TEST(lscm.out.find("--pin i:u,v") != std::string::npos);
  BOOST_TEST(lscm.out.find("--border S") == std::string::npos);
  const Run mvc = unwrap("--help mvc");
  BOOST_TEST(mvc.out.find("--border S") != std::string::npos);
  BOOST_TEST(mvc.out.find("--pin") == std::string::npos);
  // a method's name is its help's topic even where a file of that name exists, and a mesh file
  // after --help gets the general help
  {
    const std::filesystem::path dir = std::filesystem::path(MP_TEST_OUTPUT_DIR) / "help_topic_beside_a_file";
    std::filesystem::create_directories(dir);
    std::ofstream(dir / "lscm") << "not a mesh\n";
    std::ofstream(dir / "a.off") << "OFF\n0 0 0\n";
    const Run beside = unwrap_in(dir, "--help lscm");
    BOOST_TEST(beside.code == 0);
    BOOST_TEST(beside.out.find("unwrap --method lscm") == 0u, beside.out);
    const Run mesh = unwrap_in(dir, "--help a.off");
    BOOST_TEST(mesh.code == 0);
    BOOST_TEST(mesh.out == help.out);
  }
  // the general help still lists the exit codes and what is written
  BOOST_TEST(help.out.find("invalid-map") != std::string::npos);
  BOOST_TEST(help.out.find("--help METHOD") != std::string::npos);
  // the methods of --domain sphere have their --help too
  for(const std::string name : {"stereographic", "hemispheres", "gauss-seidel", "barycentric", "praun-hoppe"}) {
    const Run sphere = unwrap("--help " + name);
    BOOST_TEST(sphere.code == 0, name);
    BOOST_TEST(sphere.out.find("unwrap --domain sphere --method " + name) == 0u, name << ": " << sphere.out);
    BOOST_TEST(sphere.out.find("closed connected surface of genus 0") != std::string::npos, name);
    for(const std::string& line : lines_of(sphere.out)) BOOST_TEST(line.size() <= 100u, name << ": " << line);
  }
}

// chord: spring constants proportional to the edge lengths (exponent 1, the course's choice),
// as --help chord says, not their inverse.
BOOST_AUTO_TEST_CASE(chord_weights_are_the_edge_lengths_as_the_help_says)
{
  const Run help = unwrap("--help chord");
  BOOST_TEST(help.out.find("edge lengths") != std::string::npos);
  BOOST_TEST(help.out.find("inverse") == std::string::npos);
  const std::string input = data_file("nefertiti.off");
  const Mesh mesh = read_mesh(input);
  const std::filesystem::path dir = output_dir("chord");
  BOOST_REQUIRE_EQUAL(unwrap("-q --method chord --raw-uv -o " + shell_arg(dir / "chord.obj") + " " + shell_arg(input)).code, 0);
  auto [back, corner] = read_back((dir / "chord.obj").string());
  for(const double exponent : {1., -1.}) {
    auto uv = get(CGAL::dynamic_vertex_property_t<Point_2>(), mesh);
    BOOST_REQUIRE(MP::barycentric_map(mesh, uv, MP::parameters::weights(MP::Chord_weights{exponent})));
    double worst = 0;
    for(auto h : halfedges(back))
      if(!back.is_border(h)) {
        const Point_2 q = get(uv, Mesh::Vertex_index(std::size_t(target(h, back))));
        worst = std::max({worst, std::abs(get(corner, h).x() - q.x()), std::abs(get(corner, h).y() - q.y())});
      }
    if(exponent == 1.) BOOST_TEST(worst == 0.);
    else BOOST_TEST(worst > 1e-6); // the inverse lengths give another map
  }
}

// No output may be the input or another output, whatever the names, links or -d defaults: the
// run is refused (exit 1, naming both) before anything is read or written.
BOOST_AUTO_TEST_CASE(outputs_never_overwrite_the_input_or_each_other)
{
  const std::filesystem::path dir = output_dir("same_file");
  std::filesystem::copy_file(data_file("nefertiti.off"), dir / "in.off");
  const std::string original = slurp((dir / "in.off").string());
  BOOST_REQUIRE_EQUAL(unwrap("-q --method lscm -o " + shell_arg(dir / "in.obj") + " " + shell_arg(dir / "in.off")).code, 0);
  const std::string obj_before = slurp((dir / "in.obj").string());
  const std::string texture_before = slurp((dir / "checkerboard.png").string()); // the texture of in.obj
  BOOST_REQUIRE(!texture_before.empty());
  std::filesystem::create_symlink(dir / "in.off", dir / "link.off");
  std::filesystem::create_hard_link(dir / "in.off", dir / "hard.off");
  std::filesystem::create_directories(dir / "sub");
  const std::string in = shell_arg(dir / "in.off");
  auto at = [&](const char* name) { return shell_arg(dir / name); };
  const std::vector<std::pair<std::string, std::string>> cases{
    {"-o " + at("in.off") + " " + in, "the input"},
    {"--report " + at("in.off") + " " + in, "the report"},
    {"--svg " + at("in.off") + " " + in, "the SVG"},
    {"--png " + at("in.off") + " " + in, "the PNG"},
    {"-o " + at("sub/../in.off") + " " + in, "the OBJ"},           // the same path, spelled otherwise
    {"-o " + at("link.off") + " " + in, "the OBJ"},                // a symbolic link to the input
    {"--report " + at("hard.off") + " " + in, "the report"},       // a hard link to the input
    {"-o " + at("x.mtl") + " " + in, "the MTL of the OBJ"},        // the OBJ would be its own MTL
    {"-o " + at("x.obj") + " --png " + at("checkerboard.png") + " " + in, "the texture of the OBJ"},
    {"-o " + at("x.obj") + " --svg " + at("x.mtl") + " " + in, "the SVG"},
    {"--svg " + at("a.svg") + " --report " + at("a.svg") + " " + in, "the report"},
    {"-d " + shell_arg(dir) + " --svg " + at("in_report.json") + " " + in, "the SVG"}, // a -d default
    {"--method evaluate -o " + at("in.obj") + " " + at("in.obj"), "the input"}};
  for(const auto& [args, named] : cases) {
    const Run r = unwrap("-q " + args);
    BOOST_TEST(r.code == 1, args << ": " << r.err);
    BOOST_TEST(r.err.find("same file") != std::string::npos, args);
    BOOST_TEST(r.err.find(named) != std::string::npos, args << ": " << r.err);
  }
  BOOST_TEST(slurp((dir / "in.off").string()) == original);
  BOOST_TEST(slurp((dir / "in.obj").string()) == obj_before);
  BOOST_TEST(slurp((dir / "checkerboard.png").string()) == texture_before);
  for(const char* name : {"x.obj", "x.mtl", "a.svg", "in_uv.svg", "in_views.png"})
    BOOST_TEST(!std::filesystem::exists(dir / name), name);
  // relative paths, and a -d default
  BOOST_TEST(unwrap_in(dir, "-q -d . --svg in_report.json in.off").code == 1);
  BOOST_TEST(unwrap_in(dir, "-q -o ./sub/x.obj --svg sub/x.mtl in.off").code == 1);
  BOOST_TEST(!std::filesystem::exists(dir / "in_report.json"));
  // several outputs may go to a device
  BOOST_TEST(unwrap("-q --svg /dev/null --png /dev/null --report /dev/null " + in).code == 0);
}

// A write that fails (a full device) exits 6, and leaves no output of the run behind: the files
// already written go to temporaries that are removed, and an existing output stays as it was.
BOOST_AUTO_TEST_CASE(a_failed_write_leaves_nothing_behind, *boost::unit_test::precondition(full_device_present{}))
{
  const std::filesystem::path dir = output_dir("full");
  const std::string input = shell_arg(data_file("nefertiti.off"));
  for(const char* output : {"--report", "--svg", "--png"}) {
    const Run r = unwrap(std::string("-q ") + output + " /dev/full " + input);
    BOOST_TEST(r.code == 6, output << ": " << r.err);
    BOOST_TEST(r.err.find("/dev/full") != std::string::npos, output);
  }
  std::ofstream(dir / "x.obj") << "old\n";
  const Run r = unwrap("-q -o " + shell_arg(dir / "x.obj") + " --svg " + shell_arg(dir / "x.svg") +
                       " --report /dev/full " + input);
  BOOST_TEST(r.code == 6, r.err);
  BOOST_TEST(slurp((dir / "x.obj").string()) == "old\n"); // not replaced
  std::vector<std::string> left;
  for(const auto& e : std::filesystem::directory_iterator(dir)) left.push_back(e.path().filename().string());
  BOOST_TEST(left == std::vector<std::string>{"x.obj"}, "left: " << left.size()); // no MTL, texture, SVG, temporary
  // an output that is a folder
  std::filesystem::create_directories(dir / "folder.svg");
  const Run folder = unwrap("-q --svg " + shell_arg(dir / "folder.svg") + " " + input);
  BOOST_TEST(folder.code == 6);
  BOOST_TEST(folder.err.find("folder") != std::string::npos);
}

// Coordinates that read as finite but overflow or underflow once squared are a mesh the methods
// cannot take (3), not a usage error; so is a cut that cannot be made. A header that announces
// more elements than memory holds makes a file unreadable (2), not an internal error.
BOOST_AUTO_TEST_CASE(geometry_and_memory_problems_get_their_exit_codes)
{
  const std::filesystem::path dir = output_dir("geometry");
  const std::string tri = "4 2 0\n0 0 0\nS 0 0\n0 S 0\nS S 0\n3 0 1 2\n3 1 3 2\n";
  for(const char* scale : {"1e308", "1e200", "1e-310", "1e-160"}) {
    std::string text = "OFF\n" + tri;
    for(std::size_t k; (k = text.find('S')) != std::string::npos;) text.replace(k, 1, scale);
    const std::filesystem::path file = dir / (std::string("scale_") + scale + ".off");
    std::ofstream(file) << text;
    for(const char* method : {"mvc", "lscm", "abf++"}) {
      const Run r = unwrap(std::string("-q --method ") + method + " " + shell_arg(file));
      BOOST_TEST(r.code == 3, scale << " " << method << ": " << r.err);
      BOOST_TEST(r.err.find("double precision") != std::string::npos, scale << " " << method);
    }
  }
  // a cut of a one-sided surface cannot be made
  const Run moebius = unwrap("-q --cut tree " + shell_arg(data_file("moebius.off")));
  BOOST_TEST(moebius.code == 3, moebius.err);

  std::ofstream(dir / "huge.off") << "OFF\n2000000000 2000000000 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";
  std::ofstream(dir / "huge.ply") << "ply\nformat ascii 1.0\nelement vertex 4000000000\nproperty float x\n"
                                     "property float y\nproperty float z\nelement face 1\n"
                                     "property list uchar int vertex_indices\nend_header\n0 0 0\n";
  for(const char* name : {"huge.off", "huge.ply"}) {
    // a bounded address space, so that the allocation fails here as it would on a small machine
    const Run r = unwrap_limited(std::string("-q ") + shell_arg(dir / name));
    BOOST_TEST(r.code == 2, name << ": " << r.err);
    BOOST_TEST(r.err.find("internal error") == std::string::npos, name);
  }
}

// The report: its schema version, its status and exit code that agree, the library's phases
// in snake_case, every key documented in tools/unwrap/report_schema.md.
BOOST_AUTO_TEST_CASE(report_keys_are_stable_and_documented)
{
  const std::filesystem::path dir = output_dir("schema");
  const std::string doc = slurp(std::string(MP_TEST_DATA_DIR) + "/../tools/unwrap/report_schema.md");
  BOOST_REQUIRE(!doc.empty());
  const std::regex snake("[a-z0-9]+(_[a-z0-9]+)*");
  const std::vector<std::string> runs{"--method lscm -o " + shell_arg(dir / "lscm.obj") + " --svg " + shell_arg(dir / "lscm.svg") +
                                        " --png " + shell_arg(dir / "lscm.png"),
                                      "--method mvc --border polygon --polygon 0,0,1,0,0,1",
                                      "--method abf++ --convex-border --pin 0:0,0 --pin 9:1,0", "--method stretch --order 3",
                                      "--method intrinsic --lambda 0.5 --cut gu", "--method spectral-conformal --cut seamster"};
  for(std::size_t i = 0; i < runs.size(); ++i) {
    const std::string json = (dir / ("run" + std::to_string(i) + ".json")).string();
    const std::string mesh = i >= 4 ? data_file("double-torus-example.off") : data_file("nefertiti.off");
    const Run r = unwrap("-q " + runs[i] + " --report " + shell_arg(json) + " " + shell_arg(mesh));
    BOOST_TEST_REQUIRE((r.code == 0 || r.code == 5), runs[i] << ": " << r.err);
    const pt::ptree report = read_json(json);
    BOOST_TEST(report.get<int>("schema_version") == 1);
    BOOST_TEST(report.begin()->first == "schema_version");
    BOOST_TEST(report.get<int>("exit_code") == r.code, runs[i]);
    BOOST_TEST(report.get<std::string>("status") == (r.code == 0 ? "success" : "invalid-map"), runs[i]);
    BOOST_TEST(!report.get_child("method.seconds").empty(), runs[i]);
    for(const auto& [phase, value] : report.get_child("method.seconds")) {
      BOOST_TEST(std::regex_match(phase, snake), runs[i] << ": " << phase);
      BOOST_TEST(value.get_value<double>() >= 0., phase);
    }
    for(const char* phase : {"read", "cut", "method", "validity", "metrics", "write"})
      BOOST_TEST(report.get<double>(std::string("seconds.") + phase) >= 0., phase);
    // every key, with the open-ended names replaced by their placeholder, is in the schema
    std::vector<std::string> keys;
    std::function<void(const pt::ptree&, const std::string&)> walk = [&](const pt::ptree& t, const std::string& path) {
      for(const auto& [key, child] : t) {
        if(key.empty()) return; // an array: a leaf of the schema
        std::string name = path.empty() ? key : path + "." + key;
        if(path == "method.seconds") name = "method.seconds.<phase>";
        if(path == "distortion" && child.count("histogram")) name = "distortion.<summary>";
        keys.push_back(name);
        walk(child, name);
      }
    };
    walk(report, "");
    for(const std::string& key : keys) BOOST_TEST(doc.find("| `" + key + "` |") != std::string::npos, key);
  }
  // the library's "input checks" under its snake_case key, and the cut's time not among the method's
  const pt::ptree lscm = read_json((dir / "run0.json").string());
  BOOST_TEST(lscm.get<double>("method.seconds.factorization") >= 0.);
  BOOST_TEST(lscm.get<double>("method.seconds.input_checks") >= 0.);
  const pt::ptree cut = read_json((dir / "run4.json").string());
  BOOST_TEST(cut.get<double>("seconds.cut") > 0.);
  BOOST_TEST(cut.get_child("method.seconds").count("cut") == 0u);
}

// A computed map that the judges find folded is never a success: status invalid-map in the
// report, exit 5 (0 with --allow-invalid, the status unchanged), the outputs written all the
// same, and the method's own status kept beside it (here ABF++ diverging on a cut cow).
BOOST_AUTO_TEST_CASE(a_folded_map_is_never_a_success)
{
  const std::filesystem::path dir = output_dir("folded");
  // negative cotangent weights fold the harmonic map of three_peaks
  const Run r = unwrap("-q --method harmonic -d " + shell_arg(dir) + " " + shell_arg(data_file("three_peaks.off")));
  BOOST_TEST(r.code == 5, r.err);
  BOOST_TEST(r.err.find("flipped face") != std::string::npos);
  check_outputs_parse(dir, "three_peaks", read_mesh(data_file("three_peaks.off")).number_of_faces());
  const pt::ptree report = read_json((dir / "three_peaks_report.json").string());
  BOOST_TEST(report.get<std::string>("status") == "invalid-map");
  BOOST_TEST(report.get<int>("exit_code") == 5);
  BOOST_TEST(report.get<std::string>("method.status") == "success"); // the solve itself went well
  BOOST_TEST(!report.get<bool>("validity.valid"));
  BOOST_TEST(report.get<std::size_t>("validity.flipped_faces") > 0u);
  BOOST_TEST(report.get<std::size_t>("method.negative_weights") > 0u);
  // the faces at fault are red in the SVG
  const std::string svg = slurp((dir / "three_peaks_uv.svg").string());
  BOOST_TEST(svg.find("fill=\"#e41a1c\"") != std::string::npos);

  const Run allowed = unwrap("-q --allow-invalid --method harmonic --report " + shell_arg(dir / "allowed.json") + " " +
                             shell_arg(data_file("three_peaks.off")));
  BOOST_TEST(allowed.code == 0);
  const pt::ptree a = read_json((dir / "allowed.json").string());
  BOOST_TEST(a.get<std::string>("status") == "invalid-map");
  BOOST_TEST(a.get<int>("exit_code") == 0);

  const Run abf = unwrap("-q --cut tree --method abf++ --report " + shell_arg(dir / "abf.json") + " " +
                         shell_arg(data_file("cow.off")));
  BOOST_TEST_REQUIRE((abf.code == 0 || abf.code == 5), abf.err);
  const pt::ptree b = read_json((dir / "abf.json").string());
  BOOST_TEST(b.get<int>("exit_code") == abf.code);
  BOOST_TEST(b.get<std::string>("status") == (abf.code == 0 ? b.get<std::string>("method.status") : "invalid-map"));
  if(b.get<std::string>("method.status") == "not-converged" && abf.code == 5)
    BOOST_TEST(b.get<std::string>("message").find("did not converge") != std::string::npos);
}

// --charts: the segmentation instead of a map. The report's charts partition the faces and the
// area of the mesh; the PNG shows the charts; only --png and --report are written (-d names
// them NAME_charts.png and NAME_report.json), and every key of the report is in the schema.
BOOST_AUTO_TEST_CASE(charts_mode_writes_the_segmentation)
{
  const std::filesystem::path dir = output_dir("charts");
  const std::string json = (dir / "torus.json").string(), png = (dir / "torus.png").string();
  const Run r = unwrap("-q --charts vsa --png " + shell_arg(png) + " --report " + shell_arg(json) + " " +
                       shell_arg(data_file("torus.obj")));
  BOOST_TEST_REQUIRE(r.code == 0, r.err);
  const pt::ptree report = read_json(json);
  BOOST_TEST(report.get<int>("schema_version") == 1);
  BOOST_TEST(report.get<std::string>("status") == "success");
  BOOST_TEST(report.get<int>("exit_code") == 0);
  BOOST_TEST(report.get<std::string>("charts.strategy") == "vsa");
  const Mesh torus = read_mesh(data_file("torus.obj"));
  const std::size_t n = report.get<std::size_t>("charts.number_of_charts");
  BOOST_TEST(n >= 2u); // a closed surface is no disk
  std::size_t faces = 0, charts = 0;
  double area = 0;
  for(const auto& [key, c] : report.get_child("charts.per_chart")) {
    ++charts;
    faces += c.get<std::size_t>("faces");
    area += c.get<double>("area");
    BOOST_TEST(c.get<std::size_t>("faces") > 0u);
    BOOST_TEST(c.get<double>("border_length") > 0.); // the mesh is closed: every chart has a border
    BOOST_TEST(c.get<double>("fitting_error") >= 0.);
  }
  BOOST_TEST(charts == n);
  BOOST_TEST(faces == num_faces(torus));
  BOOST_TEST(faces == report.get<std::size_t>("input.faces"));
  const double mesh_area = CGAL::Polygon_mesh_processing::area(torus);
  BOOST_TEST(std::abs(area - mesh_area) < 1e-6 * mesh_area);
  const Png_image image = decode_png(png);
  BOOST_TEST(image.width == 1024);
  BOOST_TEST(image.height == 512);

  const std::string doc = slurp(std::string(MP_TEST_DATA_DIR) + "/../tools/unwrap/report_schema.md");
  std::function<void(const pt::ptree&, const std::string&)> walk = [&](const pt::ptree& t, const std::string& path) {
    for(const auto& [key, child] : t) {
      if(key.empty()) { // an array: its elements are documented as `path[]`
        for(const auto& [k, v] : child) BOOST_TEST(doc.find("| `" + path + "[]." + k + "` |") != std::string::npos, k);
        return;
      }
      const std::string name = path == "charts.seconds" ? "charts.seconds.<phase>" : path.empty() ? key : path + "." + key;
      BOOST_TEST(doc.find("| `" + name + "` |") != std::string::npos, name);
      walk(child, name);
    }
  };
  walk(report, "");

  const std::filesystem::path d = output_dir("charts_d");
  const Run all = unwrap("-q --charts default -d " + shell_arg(d) + " " + shell_arg(data_file("eight.off")));
  BOOST_TEST_REQUIRE(all.code == 0, all.err);
  std::vector<std::string> written;
  for(const auto& e : std::filesystem::directory_iterator(d)) written.push_back(e.path().filename().string());
  std::sort(written.begin(), written.end());
  BOOST_TEST(written == (std::vector<std::string>{"eight_charts.png", "eight_report.json"}), std::filesystem::path(d));
  const pt::ptree defaults = read_json((d / "eight_report.json").string());
  BOOST_TEST(defaults.get<std::string>("charts.strategy") == "default");
  BOOST_TEST(defaults.get<std::string>("charts.library_strategy") == "isocharts"); // the stretch-bounded default

  // the other strategies: their charts partition the faces too
  for(const std::string strategy : {"dcharts", "features", "isocharts"}) {
    const std::string out = (dir / ("torus_" + strategy + ".json")).string();
    const Run s = unwrap("-q --charts " + strategy + " --report " + shell_arg(out) + " " + shell_arg(data_file("torus.obj")));
    BOOST_TEST_REQUIRE(s.code == 0, strategy << ": " << s.err);
    const pt::ptree rs = read_json(out);
    BOOST_TEST(rs.get<std::string>("charts.library_strategy") == strategy);
    std::size_t covered = 0;
    for(const auto& [key, c] : rs.get_child("charts.per_chart")) covered += c.get<std::size_t>("faces");
    BOOST_TEST(covered == num_faces(torus), strategy);
    BOOST_TEST(rs.get<std::size_t>("charts.number_of_charts") >= 2u, strategy);
  }

  for(const std::string& bad : {"--charts bogus", "--charts vsa --method lscm", "--charts vsa --cut tree",
                                "--charts vsa -o x.obj", "--charts vsa --svg x.svg", "--charts vsa --border square",
                                "--charts vsa --color-by area"})
    BOOST_TEST(unwrap(bad + " " + shell_arg(data_file("torus.obj"))).code == 1, bad);
  const Run quads = unwrap("--charts vsa " + shell_arg(data_file("cube_quad.off")));
  BOOST_TEST(quads.code == 3);
  BOOST_TEST(quads.err.find("triangle") != std::string::npos, quads.err);
  BOOST_TEST(unwrap("--help").out.find("--charts") != std::string::npos);
}

// --atlas: a packed atlas of a closed mesh. The OBJ keeps the input's vertices in their order and
// has every vt in the unit square; read back, the library's judge finds it bijective; the
// report's charts partition the faces and every key of its "atlas" is in the schema.
// --repair: a file that read_mesh() refuses (two spheres glued at a vertex; a closed surface with
// its faces flipped at random) gets an atlas; the report says what was repaired, and the OBJ has
// the file's vertices, in the file's order.
BOOST_AUTO_TEST_CASE(atlas_of_a_broken_file_with_repair)
{
  const std::filesystem::path dir = output_dir("atlas_repair");
  for(const std::string name : {"hourglass_ico.obj", "blobby-shuffled.off"}) {
    const Run refused = unwrap("-q --atlas " + shell_arg(data_file(name)));
    BOOST_TEST(refused.code == 3, name << ": " << refused.err); // not a mesh the method takes
    const std::string obj = (dir / (name + ".obj")).string(), json = (dir / (name + ".json")).string();
    const Run r = unwrap("--atlas --repair -o " + shell_arg(obj) + " --report " + shell_arg(json) + " " +
                         shell_arg(data_file(name)));
    BOOST_TEST_REQUIRE(r.code == 0, name << ": " << r.err);
    BOOST_TEST(r.err.find(name == "hourglass_ico.obj" ? "duplicated 1 vertex" : "reversed") != std::string::npos, r.err);
    const pt::ptree report = read_json(json);
    BOOST_TEST(report.get<std::string>("status") == "success", name);
    BOOST_TEST(report.get<bool>("input.repair.changed"), name);
    MP::IO::Mesh_repair_report expected;
    Mesh repaired;
    BOOST_TEST_REQUIRE(bool(MP::IO::read_and_repair_mesh(data_file(name), repaired, expected)));
    BOOST_TEST(report.get<std::size_t>("input.repair.duplicated_vertices") == expected.duplicated_vertices, name);
    BOOST_TEST(report.get<std::size_t>("input.repair.reversed_faces") == expected.reversed_faces, name);
    BOOST_TEST(report.get<std::size_t>("input.repair.file_vertices") == expected.file_points.size(), name);
    // the OBJ: the file's points as its v lines, in order (the hourglass's glued vertex is one v
    // line again, so the OBJ is read line by line, not as a mesh), every vt in the unit square
    const Obj_lines lines = read_obj_lines(obj);
    std::size_t outside = 0;
    for(const auto& [u, v] : lines.vt) outside += !(u >= 0 && u <= 1 && v >= 0 && v <= 1);
    BOOST_TEST((lines.v == expected.file_points), name);
    BOOST_TEST(outside == 0u, name);
    BOOST_TEST(lines.f_vertices.size() == repaired.number_of_faces(), name);
  }
  // --repair names no vertex of the file for the options that do, and does not judge an OBJ's uv
  BOOST_TEST(unwrap("-q --repair --method evaluate " + shell_arg(data_file("cow.off"))).code == 1);
  BOOST_TEST(unwrap("-q --repair --method lscm --pin 0:0,0 --pin 1:1,1 " + shell_arg(data_file("nefertiti.off"))).code == 1);
}

BOOST_AUTO_TEST_CASE(atlas_of_a_closed_mesh)
{
  const std::filesystem::path dir = output_dir("atlas");
  const std::string obj = (dir / "cow.obj").string(), json = (dir / "cow.json").string(),
                    svg = (dir / "cow.svg").string();
  const Run r = unwrap("-q --atlas -o " + shell_arg(obj) + " --svg " + shell_arg(svg) + " --report " + shell_arg(json) +
                       " " + shell_arg(data_file("cow.off")));
  BOOST_TEST_REQUIRE(r.code == 0, r.err);
  const pt::ptree report = read_json(json);
  BOOST_TEST(report.get<std::string>("status") == "success");
  BOOST_TEST(report.get<std::string>("atlas.chart_method") == "abf++");
  const std::size_t n = report.get<std::size_t>("atlas.number_of_charts");
  BOOST_TEST(n >= 2u); // a closed surface is no disk
  std::size_t faces = 0, charts = 0;
  for(const auto& [key, c] : report.get_child("atlas.per_chart")) {
    ++charts;
    faces += c.get<std::size_t>("faces");
    BOOST_TEST(c.get<bool>("bijective"));
  }
  BOOST_TEST(charts == n);
  const Mesh cow = read_mesh(data_file("cow.off"));
  BOOST_TEST(faces == num_faces(cow));
  const double utilization = report.get<double>("atlas.packing.utilization");
  BOOST_TEST(utilization > 0.);
  BOOST_TEST(utilization <= 1.);
  // one texel density: at 1024 texels and utilization u, the mean density is near
  // 1024 sqrt(u / 3D area); the spread stays small under a stretch bound of 1.1
  const double p5 = report.get<double>("atlas.texel_density.p5"), p95 = report.get<double>("atlas.texel_density.p95");
  const double mean = report.get<double>("atlas.texel_density.mean");
  BOOST_TEST(p5 > 0.);
  BOOST_TEST(p5 <= mean);
  BOOST_TEST(mean <= p95);
  BOOST_TEST(report.get<double>("atlas.texel_density.spread") == p95 / p5, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(p95 / p5 < 2.);
  const double expected = 1024 * std::sqrt(utilization / CGAL::Polygon_mesh_processing::area(read_mesh(data_file("cow.off"))));
  BOOST_TEST(mean == expected, boost::test_tools::tolerance(0.1));

  const auto [back, uv] = read_back(obj);
  BOOST_TEST_REQUIRE(back.number_of_vertices() == cow.number_of_vertices());
  std::size_t moved = 0, outside = 0;
  for(auto v : cow.vertices())
    moved += CGAL::squared_distance(cow.point(v), back.point(Mesh::Vertex_index(std::size_t(v)))) > 1e-12;
  for(auto h : back.halfedges())
    if(!back.is_border(h)) {
      const Point_2& p = get(uv, h);
      outside += !(p.x() >= 0 && p.x() <= 1 && p.y() >= 0 && p.y() <= 1);
    }
  BOOST_TEST(moved == 0u);
  BOOST_TEST(outside == 0u);
  BOOST_TEST(MP::check_uv_validity(back, uv).is_bijective());

  const std::string doc = slurp(std::string(MP_TEST_DATA_DIR) + "/../tools/unwrap/report_schema.md");
  std::function<void(const pt::ptree&, const std::string&)> walk = [&](const pt::ptree& t, const std::string& path) {
    for(const auto& [key, child] : t) {
      if(key.empty()) {
        for(const auto& [k, v] : child) BOOST_TEST(doc.find("| `" + path + "[]." + k + "` |") != std::string::npos, k);
        return;
      }
      const std::string name = path + "." + key;
      BOOST_TEST(doc.find("| `" + name + "` |") != std::string::npos, name);
      walk(child, name);
    }
  };
  walk(report.get_child("atlas"), "atlas");

  // the other packer and chart method, on a mesh of genus 2
  const std::string eight = (dir / "eight.json").string();
  const Run t = unwrap("-q --atlas --packing tetris --method lscm --charts vsa --report " + shell_arg(eight) + " " +
                       shell_arg(data_file("eight.off")));
  BOOST_TEST_REQUIRE(t.code == 0, t.err);
  const pt::ptree te = read_json(eight);
  BOOST_TEST(te.get<std::string>("atlas.packing.strategy") == "tetris");
  BOOST_TEST(te.get<std::string>("atlas.strategy") == "vsa");
  BOOST_TEST(te.get<std::string>("status") == "success");

  // --no-merge keeps the charts apart: the merges of the default run are the difference
  const std::string apart = (dir / "cow_apart.json").string();
  const Run u = unwrap("-q --atlas --no-merge --report " + shell_arg(apart) + " " + shell_arg(data_file("cow.off")));
  BOOST_TEST_REQUIRE(u.code == 0, u.err);
  const pt::ptree ua = read_json(apart);
  BOOST_TEST(ua.get<std::size_t>("atlas.merges") == 0u);
  BOOST_TEST(report.get<std::size_t>("atlas.merges") > 0u);
  BOOST_TEST(ua.get<std::size_t>("atlas.number_of_charts") == n + report.get<std::size_t>("atlas.merges"));

  // options that do not go with --atlas, or without it
  for(const std::string bad : {"--atlas --method mvc", "--atlas --cut tree", "--packing tetris", "--atlas --resolution 4",
                               "--atlas --gutter -1", "--atlas --raw-uv", "--atlas --packing shelf", "--no-merge"}) {
    const Run b = unwrap("-q " + bad + " " + shell_arg(data_file("cow.off")));
    BOOST_TEST(b.code == 1, bad << ": " << b.err);
  }
}

// --bounded-distortion B: charts cut and flattened at once under the bound (Sorkine et al. 2002),
// packed as an atlas. The packing scales every chart alike, so the distortion bound holds up to
// that one scale: the report's figures are before it, and the tool's judge finds the whole
// packed atlas bijective. The report's keys are in the schema; options that do not apply exit 1.
BOOST_AUTO_TEST_CASE(bounded_distortion_atlas)
{
  const std::filesystem::path dir = output_dir("bounded_distortion");
  const std::string obj = (dir / "cow.obj").string(), json = (dir / "cow.json").string();
  const Run r = unwrap("-q --bounded-distortion 1.5 -o " + shell_arg(obj) + " --report " + shell_arg(json) + " " +
                       shell_arg(data_file("cow.off")));
  BOOST_TEST_REQUIRE(r.code == 0, r.err);
  const pt::ptree report = read_json(json);
  BOOST_TEST(report.get<std::string>("status") == "success");
  BOOST_TEST(report.get<std::string>("atlas.strategy") == "bounded-distortion");
  BOOST_TEST(report.get<std::string>("method.name") == "bounded-distortion");
  BOOST_TEST(report.get<double>("atlas.distortion_bound") == 1.5);
  BOOST_TEST(report.get<double>("atlas.worst_distortion") <= 1.5);
  const std::size_t n = report.get<std::size_t>("atlas.number_of_charts");
  BOOST_TEST(n >= 2u);
  std::size_t faces = 0, charts = 0;
  for(const auto& [key, c] : report.get_child("atlas.per_chart")) {
    ++charts;
    faces += c.get<std::size_t>("faces");
    BOOST_TEST(c.get<double>("worst_distortion") <= 1.5);
    BOOST_TEST(c.get<double>("mean_distortion") >= 1.);
  }
  BOOST_TEST(charts == n);
  const Mesh cow = read_mesh(data_file("cow.off"));
  BOOST_TEST(faces == num_faces(cow));
  const auto [back, uv] = read_back(obj);
  BOOST_TEST_REQUIRE(back.number_of_vertices() == cow.number_of_vertices());
  std::size_t outside = 0;
  for(auto h : back.halfedges())
    if(!back.is_border(h)) {
      const Point_2& p = get(uv, h);
      outside += !(p.x() >= 0 && p.x() <= 1 && p.y() >= 0 && p.y() <= 1);
    }
  BOOST_TEST(outside == 0u);
  BOOST_TEST(MP::check_uv_validity(back, uv).is_bijective());

  const std::string doc = slurp(std::string(MP_TEST_DATA_DIR) + "/../tools/unwrap/report_schema.md");
  for(const auto& [key, child] : report.get_child("atlas"))
    BOOST_TEST(doc.find("| `atlas." + key + "` |") != std::string::npos, key);
  for(const auto& [key, child] : report.get_child("atlas.per_chart").begin()->second)
    BOOST_TEST(doc.find("| `atlas.per_chart[]." + key + "` |") != std::string::npos, key);

  for(const std::string bad : {"--bounded-distortion 1", "--bounded-distortion x", "--bounded-distortion 2 --atlas",
                               "--bounded-distortion 2 --method lscm", "--bounded-distortion 2 --cut tree",
                               "--bounded-distortion 2 --charts vsa", "--bounded-distortion 2 --raw-uv"}) {
    const Run b = unwrap("-q " + bad + " " + shell_arg(data_file("cow.off")));
    BOOST_TEST(b.code == 1, bad << ": " << b.err);
  }
}

// The octahedral unfolding of a point of the unit sphere (Praun & Hoppe 2003), written again
// here from its definition: q = p / |p|_1 on the octahedron; its upper half is the inner diamond
// (q_x, q_y), a point of its lower half is folded out to its corner, ((1 - |q_y|) sign q_x,
// (1 - |q_x|) sign q_y); [-1, 1]^2 is then scaled to [0, 1]^2.
std::array<double, 2> octahedral_point(const std::array<double, 3>& p)
{
  const double n = std::abs(p[0]) + std::abs(p[1]) + std::abs(p[2]);
  const double x = p[0] / n, y = p[1] / n;
  const double sx = x >= 0 ? 1 : -1, sy = y >= 0 ? 1 : -1;
  const double u = p[2] >= 0 ? x : (1 - std::abs(y)) * sx, v = p[2] >= 0 ? y : (1 - std::abs(x)) * sy;
  return {(u + 1) / 2, (v + 1) / 2};
}

// --domain sphere on data/cow.off (closed, genus 0). The sphere OBJ has the input's vertices, in
// the file's order, and its faces, every vertex on the unit sphere, and the spherical judge finds
// it bijective. The OBJ of -o, read back, is bijective under the planar judge; a face inside
// one octant has at its corners the octahedral unfolding of their points on the sphere, and the
// faces cover the unit square once (their uv areas sum to its area, up to the slivers that the
// seam faces put outside it and leave open inside). The report's sphere figures are the
// spherical judge's and documented. The relaxation collapses on the cow, and says so (exit 5,
// outputs written); the torus and an open mesh exit 3 with what to try.
BOOST_AUTO_TEST_CASE(sphere_domain_maps_a_closed_genus_0_mesh)
{
  const std::filesystem::path dir = output_dir("sphere");
  const std::string input = data_file("cow.off");
  const std::string sphere = (dir / "cow_sphere.obj").string(), obj = (dir / "cow.obj").string(),
                    json = (dir / "cow.json").string(), png = (dir / "cow.png").string();
  const Run r = unwrap("-q --domain sphere --sphere " + shell_arg(sphere) + " -o " + shell_arg(obj) + " --png " +
                       shell_arg(png) + " --report " + shell_arg(json) + " " + shell_arg(input));
  BOOST_TEST_REQUIRE(r.code == 0, r.err);
  const Mesh cow = read_mesh(input);

  // the sphere: the input's vertices in order, its faces, on the unit sphere, bijective
  const Obj_lines lines = read_obj_lines(sphere);
  BOOST_TEST_REQUIRE(lines.v.size() == cow.number_of_vertices());
  BOOST_TEST_REQUIRE(lines.f_vertices.size() == cow.number_of_faces());
  std::size_t other_faces = 0;
  for(auto f : cow.faces()) {
    std::vector<std::size_t> corners;
    for(auto v : CGAL::vertices_around_face(cow.halfedge(f), cow)) corners.push_back(std::size_t(v) + 1);
    other_faces += corners != lines.f_vertices[std::size_t(f)];
  }
  BOOST_TEST(other_faces == 0u);
  double radius_error = 0;
  for(const auto& p : lines.v) radius_error = std::max(radius_error, std::abs(std::hypot(p[0], p[1], p[2]) - 1));
  BOOST_TEST(radius_error <= 1e-9);
  const Mesh on_sphere = read_mesh(sphere);
  BOOST_TEST_REQUIRE(on_sphere.number_of_vertices() == cow.number_of_vertices());
  const auto judged = MP::check_spherical_validity(on_sphere, on_sphere.points());
  BOOST_TEST(judged.is_bijective());

  // the octahedral uv: bijective, the unfolding of the sphere off the seams, covering the square
  const auto [back, uv] = read_back(obj);
  BOOST_TEST_REQUIRE(back.number_of_faces() == cow.number_of_faces());
  const auto validity = MP::check_uv_validity(back, uv);
  BOOST_TEST(validity.is_bijective());
  BOOST_TEST(validity.flipped_faces.size() == 0u);
  BOOST_TEST(validity.overlaps.size() == 0u);
  std::size_t in_one_octant = 0, unfolded = 0;
  double uv_area = 0;
  for(auto f : back.faces()) {
    std::vector<Mesh::Halfedge_index> h;
    for(auto g : CGAL::halfedges_around_face(back.halfedge(f), back)) h.push_back(g);
    const Point_2 a = get(uv, h[0]), b = get(uv, h[1]), c = get(uv, h[2]);
    uv_area += std::abs(CGAL::area(a, b, c));
    // a face inside one octant is mapped by one linear formula, which keeps it as it is
    std::set<std::array<bool, 3>> octants;
    for(auto g : h) {
      const Point_3& p = on_sphere.point(back.target(g));
      octants.insert({p.x() >= 0, p.y() >= 0, p.z() >= 0});
    }
    if(octants.size() != 1) continue;
    ++in_one_octant;
    bool same = true;
    for(auto g : h) {
      const Point_3& p = on_sphere.point(back.target(g));
      const auto q = octahedral_point({p.x(), p.y(), p.z()});
      same = same && std::abs(get(uv, g).x() - q[0]) < 1e-9 && std::abs(get(uv, g).y() - q[1]) < 1e-9;
    }
    unfolded += same;
  }
  BOOST_TEST(in_one_octant > 0.9 * double(cow.number_of_faces()));
  BOOST_TEST(unfolded == in_one_octant);
  BOOST_TEST(std::abs(uv_area - 1) < 0.02, "uv area " << uv_area);

  const pt::ptree report = read_json(json);
  BOOST_TEST(report.get<std::string>("status") == "success");
  BOOST_TEST(report.get<int>("exit_code") == 0);
  BOOST_TEST(report.get<std::string>("method.name") == "stereographic");
  BOOST_TEST(report.get<bool>("validity.valid"));
  BOOST_TEST(report.get<std::string>("sphere.method") == "stereographic");
  BOOST_TEST(report.get<bool>("sphere.bijective"));
  BOOST_TEST(report.get<std::size_t>("sphere.flipped_faces") == judged.flipped_faces.size());
  BOOST_TEST(report.get<long>("sphere.covering_degree") == 1);
  BOOST_TEST(std::abs(report.get<double>("sphere.spherical_area") - judged.spherical_area) < 1e-9);
  BOOST_TEST(report.get<double>("sphere.centroid_norm") <= 1e-9);
  BOOST_TEST(report.get<std::size_t>("sphere.mobius_iterations") > 0u);
  BOOST_TEST(report.get<double>("sphere.distortion.mean_conformal_distortion") >= 1.);
  BOOST_TEST(report.get<double>("sphere.distortion.mean_area_distortion") >= 1.);
  BOOST_TEST(report.get<std::size_t>("sphere.unfolding.seam_faces") > 0u);
  BOOST_TEST(report.get<std::size_t>("sphere.unfolding.one_octant_faces") < 0.01 * double(cow.number_of_faces()));
  // cotangent weights first; the uniform ones only when those folded the map
  const std::string weights = report.get<std::string>("sphere.weights");
  BOOST_TEST((weights == "cotangent" || weights == "uniform"));
  BOOST_TEST(report.get_child("sphere.cotangent_attempt").empty() == (weights == "cotangent"));
  if(weights == "uniform")
    BOOST_TEST(report.get<std::size_t>("sphere.cotangent_attempt.flipped_faces") +
                 report.get<std::size_t>("sphere.cotangent_attempt.degenerate_faces") > 0u);
  BOOST_TEST(report.get<std::string>("outputs.sphere") == sphere);
  const std::string doc = slurp(std::string(MP_TEST_DATA_DIR) + "/../tools/unwrap/report_schema.md");
  std::function<void(const pt::ptree&, const std::string&)> walk = [&](const pt::ptree& t, const std::string& path) {
    for(const auto& [key, child] : t) {
      if(key.empty()) return; // an array: a leaf of the schema
      const std::string name = path + "." + key;
      BOOST_TEST(doc.find("| `" + name + "` |") != std::string::npos, name);
      walk(child, name);
    }
  };
  walk(report.get_child("sphere"), "sphere");
  BOOST_TEST(doc.find("| `outputs.sphere` |") != std::string::npos);
  const Png_image views = decode_png(png);
  BOOST_TEST(views.width == 1024);
  BOOST_TEST(views.height == 512);

  // the two hemispheres: bijective, and so is their unfolding
  const std::string hemispheres = (dir / "hemispheres.json").string();
  const Run h = unwrap("-q --domain sphere --method hemispheres --report " + shell_arg(hemispheres) + " " + shell_arg(input));
  BOOST_TEST(h.code == 0, h.err);
  const pt::ptree hr = read_json(hemispheres);
  BOOST_TEST(hr.get<std::string>("sphere.method") == "hemispheres");
  BOOST_TEST(hr.get<std::string>("sphere.weights") == "mean value");
  BOOST_TEST(hr.get<bool>("sphere.bijective"));
  BOOST_TEST(hr.get<bool>("validity.valid"));

  // spherical barycentric coordinates: bijective on the cow, where the relaxation collapses, in
  // Newton steps, not Möbius-normalized
  const std::string barycentric = (dir / "barycentric.json").string();
  const Run b = unwrap("-q --domain sphere --method barycentric --report " + shell_arg(barycentric) + " " + shell_arg(input));
  BOOST_TEST(b.code == 0, b.err);
  const pt::ptree br = read_json(barycentric);
  BOOST_TEST(br.get<std::string>("sphere.method") == "barycentric");
  BOOST_TEST(br.get<std::string>("sphere.weights") == "uniform");
  BOOST_TEST(br.get<bool>("sphere.bijective"));
  BOOST_TEST(br.get<std::size_t>("sphere.sweeps") > 0u);
  BOOST_TEST(br.get<std::size_t>("sphere.mobius_iterations") == 0u);
  BOOST_TEST(br.get<std::string>("method.status") == "success");

  // Praun & Hoppe's multiresolution map: bijective on the cow, with a low L2 stretch (1.63
  // measured), not Möbius-normalized. The octants' formulas fold its octahedral unfolding under
  // every rotation judged (26 fold vertices, 414 overlapping pairs at the identity): the seams go
  // on edge paths instead, and that unfolding is bijective under the exact judge.
  const std::string praun_hoppe = (dir / "praun_hoppe.json").string();
  const Run ph = unwrap("-q --domain sphere --method praun-hoppe --report " + shell_arg(praun_hoppe) + " " +
                        shell_arg(input));
  BOOST_TEST(ph.code == 0, ph.err);
  const pt::ptree pr = read_json(praun_hoppe);
  BOOST_TEST(pr.get<std::string>("sphere.method") == "praun-hoppe");
  BOOST_TEST(pr.get<bool>("sphere.bijective"));
  BOOST_TEST(pr.get<std::size_t>("sphere.mobius_iterations") == 0u);
  BOOST_TEST(pr.get<double>("sphere.distortion.l2_stretch") <= 1.7);
  BOOST_TEST(pr.get<std::string>("method.status") == "success");
  BOOST_TEST(pr.get<std::string>("sphere.unfolding.seams") == "edges");
  BOOST_TEST(pr.get<bool>("validity.valid"));
  BOOST_TEST(pr.get<std::size_t>("validity.overlapping_face_pairs") == 0u);
  BOOST_TEST(pr.get<std::size_t>("sphere.unfolding.edge_seams.seam_vertices") > 4u);
  // every other vertex is weighed by positive mean value coordinates; most by the formulas'
  BOOST_TEST(pr.get<std::size_t>("sphere.unfolding.edge_seams.formula_one_rings") >
             10 * pr.get<std::size_t>("sphere.unfolding.edge_seams.chart_one_rings"));
  pt::ptree unfolding = pr.get_child("sphere.unfolding");
  unfolding.erase("rotation"); // rows of numbers, which the walk does not read
  check_keys_documented(unfolding, "sphere.unfolding");

  // --pole: the stereographic map with its pole in the given face, another map than the default's
  // (bijective with face 1000; not with every face: 0, 17 and 4000 flip a face, exit 5)
  const std::string pole_sphere = (dir / "cow_pole.obj").string(), default_sphere = (dir / "cow_default.obj").string();
  const Run pole = unwrap("-q --domain sphere --pole 1000 --sphere " + shell_arg(pole_sphere) + " " + shell_arg(input));
  BOOST_TEST(pole.code == 0, pole.err);
  BOOST_TEST(unwrap("-q --domain sphere --sphere " + shell_arg(default_sphere) + " " + shell_arg(input)).code == 0);
  auto file_text = [](const std::string& path) {
    std::ifstream in(path);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  };
  BOOST_TEST(!file_text(pole_sphere).empty());
  BOOST_TEST(file_text(pole_sphere) != file_text(default_sphere));
  for(const std::string bad : {"--domain sphere --method hemispheres --pole 3", "--pole 3", "--domain sphere --pole 99999",
                               "--domain sphere --pole x"})
    BOOST_TEST(unwrap("-q " + bad + " " + shell_arg(input)).code == 1, bad);

  // --repair (a closed surface with its faces flipped at random): the sphere OBJ has the file's
  // points as its v lines, in order, and the repaired faces, bijective on the sphere
  const std::string repaired_sphere = (dir / "blobby_sphere.obj").string();
  const Run rep = unwrap("-q --domain sphere --repair --sphere " + shell_arg(repaired_sphere) + " " +
                         shell_arg(data_file("blobby-shuffled.off")));
  BOOST_TEST_REQUIRE(rep.code == 0, rep.err);
  MP::IO::Mesh_repair_report expected;
  Mesh repaired;
  BOOST_TEST_REQUIRE(bool(MP::IO::read_and_repair_mesh(data_file("blobby-shuffled.off"), repaired, expected)));
  const Obj_lines blobby = read_obj_lines(repaired_sphere);
  BOOST_TEST(blobby.v.size() == expected.file_points.size());
  BOOST_TEST(blobby.f_vertices.size() == repaired.number_of_faces());
  std::size_t moved_corners = 0;
  for(auto f : repaired.faces()) {
    std::size_t k = 0;
    for(auto v : CGAL::vertices_around_face(repaired.halfedge(f), repaired))
      moved_corners += blobby.f_vertices[std::size_t(f)][k++] != expected.file_vertex[std::size_t(v)] + 1;
  }
  BOOST_TEST(moved_corners == 0u);
  const Mesh blobby_on_sphere = read_mesh(repaired_sphere);
  BOOST_TEST(MP::check_spherical_validity(blobby_on_sphere, blobby_on_sphere.points()).is_bijective());

  // the relaxation collapses on the cow: invalid-map, exit 5, every output written (-d)
  const std::filesystem::path d = output_dir("sphere_relaxed");
  const Run g = unwrap("-q --domain sphere --method gauss-seidel -d " + shell_arg(d) + " " + shell_arg(input));
  BOOST_TEST(g.code == 5, g.err);
  BOOST_TEST(g.err.find("collapse") != std::string::npos, g.err);
  for(const char* name : {"cow.obj", "cow_sphere.obj", "cow_views.png", "cow_uv.svg", "cow_report.json"})
    BOOST_TEST(std::filesystem::exists(d / name), name);
  const pt::ptree relaxed = read_json((d / "cow_report.json").string());
  BOOST_TEST(relaxed.get<std::string>("status") == "invalid-map");
  BOOST_TEST(relaxed.get<int>("exit_code") == 5);
  BOOST_TEST(relaxed.get<bool>("sphere.collapsed"));
  BOOST_TEST(!relaxed.get<bool>("sphere.bijective"));
  BOOST_TEST(!relaxed.get<bool>("validity.valid"));

  // not a closed surface of genus 0: exit 3, one line that says what to try, nothing written
  for(const std::string name : {"torus.obj", "hemisphere.obj"}) {
    const std::string out = (dir / (name + "_sphere.obj")).string();
    const Run t = unwrap("--domain sphere --sphere " + shell_arg(out) + " " + shell_arg(data_file(name)));
    BOOST_TEST(t.code == 3, name << ": " << t.err);
    BOOST_TEST(t.err.find(name == "torus.obj" ? "genus 1" : "border") != std::string::npos, t.err);
    BOOST_TEST(t.err.find("--atlas") != std::string::npos, t.err);
    BOOST_TEST(t.err.find("--cut") != std::string::npos, t.err);
    BOOST_TEST(std::count(t.err.begin(), t.err.end(), '\n') == 1, t.err);
    BOOST_TEST(!std::filesystem::exists(out), name);
  }

  for(const std::string bad : {"--domain sphere --method mvc", "--domain sphere --method two-hemispheres", "--sphere x.obj", "--domain sphere --cut tree",
                               "--domain sphere --atlas", "--domain sphere --border square", "--domain cube",
                               "--domain sphere --raw-uv", "--domain sphere --charts vsa"})
    BOOST_TEST(unwrap("-q " + bad + " " + shell_arg(input)).code == 1, bad);
  const Run help = unwrap("--help");
  BOOST_TEST(help.out.find("--domain sphere") != std::string::npos);
  // the help is wrapped: the words may be split over lines
  std::string words;
  for(char c : help.out)
    if(!std::isspace(static_cast<unsigned char>(c))) words += c;
    else if(!words.empty() && words.back() != ' ') words += ' ';
  BOOST_TEST(words.find("the default is stereographic") != std::string::npos);
  BOOST_TEST(words.find("gauss-seidel, barycentric") != std::string::npos);
}

// The Praun-Hoppe maps of the small closed genus-0 shared meshes: every one bijective on the
// sphere, and its octahedral unfolding bijective under the exact judge, the seams on edge paths
// where the octants' formulas fold it (cow, bunny and bear, measured).
BOOST_AUTO_TEST_CASE(sphere_unfolding_of_the_shared_closed_meshes, *boost::unit_test::precondition(shared_set_present{}))
{
  const std::filesystem::path dir = output_dir("sphere_shared");
  for(const std::string name : {"cow.off", "spot.obj", "bunny.off", "bear.off"}) {
    const std::string json = (dir / (name + ".json")).string();
    const Run r = unwrap("-q --domain sphere --method praun-hoppe -o " + shell_arg((dir / (name + ".obj")).string()) +
                         " --report " + shell_arg(json) + " " + shell_arg(shared_file(name)));
    BOOST_TEST(r.code == 0, name << ": " << r.err);
    if(r.code != 0) continue;
    const pt::ptree report = read_json(json);
    BOOST_TEST(report.get<bool>("sphere.bijective"), name);
    BOOST_TEST(report.get<bool>("validity.valid"), name);
    BOOST_TEST(report.get<std::size_t>("validity.overlapping_face_pairs") == 0u, name);
    BOOST_TEST(report.get<std::size_t>("validity.flipped_faces") == 0u, name);
  }
}

// --eigenfunctions K: the eigenvalues of the library in the report, every key documented, one row
// of two views per eigenfunction in the PNG, and the options that need a map refused.
BOOST_AUTO_TEST_CASE(eigenfunctions_pictures_and_report)
{
  const std::filesystem::path dir = output_dir("eigenfunctions");
  const std::string input = data_file("cow.off");
  const Run r = unwrap("-q --eigenfunctions 3 -d " + shell_arg(dir) + " " + shell_arg(input));
  BOOST_TEST_REQUIRE(r.code == 0, r.err);
  std::vector<std::string> written;
  for(const auto& e : std::filesystem::directory_iterator(dir)) written.push_back(e.path().filename().string());
  std::sort(written.begin(), written.end());
  BOOST_TEST(written == (std::vector<std::string>{"cow_eigenfunctions.png", "cow_report.json"}), dir);
  const pt::ptree report = read_json((dir / "cow_report.json").string());
  BOOST_TEST(report.get<std::string>("status") == "success");
  std::vector<double> eigenvalues;
  for(const auto& [k, v] : report.get_child("eigenfunctions.eigenvalues")) eigenvalues.push_back(v.get_value<double>());
  BOOST_TEST_REQUIRE(eigenvalues.size() == 4u);
  BOOST_TEST(std::is_sorted(eigenvalues.begin(), eigenvalues.end()));
  BOOST_TEST(std::abs(eigenvalues[0]) < 1e-8 * eigenvalues[1]);
  const Mesh mesh = read_mesh(input);
  auto phi = get(CGAL::dynamic_vertex_property_t<std::vector<double>>(), mesh);
  const MP::Eigenfunctions_result lib = MP::laplace_beltrami_eigenfunctions(mesh, 4, phi);
  BOOST_TEST_REQUIRE(bool(lib));
  for(std::size_t i = 1; i < 4; ++i) BOOST_TEST(eigenvalues[i] == lib.eigenvalues[i], boost::test_tools::tolerance(1e-9));
  check_keys_documented(report.get_child("eigenfunctions"), "eigenfunctions");
  check_keys_documented(report.get_child("seconds"), "seconds");
  const Png_image image = decode_png((dir / "cow_eigenfunctions.png").string());
  BOOST_TEST(image.width == 2 * 384);
  BOOST_TEST(image.height == 3 * 384);
  // the views are drawn in the colours of the functions: some pixels red, some blue
  std::size_t red = 0, blue = 0;
  for(int y = 0; y < image.height; ++y)
    for(int x = 0; x < image.width; ++x) {
      const auto p = image.pixel(x, y);
      red += p[0] > p[2] + 60;
      blue += p[2] > p[0] + 60;
    }
  BOOST_TEST(red > 1000u);
  BOOST_TEST(blue > 1000u);

  for(const std::string& bad : {"--eigenfunctions 0", "--eigenfunctions 17", "--eigenfunctions 2.5",
                                "--eigenfunctions 3 --method lscm", "--eigenfunctions 3 -o x.obj",
                                "--eigenfunctions 3 --atlas", "--eigenfunctions 3 --domain sphere",
                                "--eigenfunctions 3 --bounded-distortion 2", "--eigenfunctions 3 --base-complex 10 -o b.obj"})
    BOOST_TEST(unwrap(bad + " " + shell_arg(input)).code == 1, bad);
  const Run quads = unwrap("--eigenfunctions 2 " + shell_arg(data_file("cube_quad.off")));
  BOOST_TEST(quads.code == 3);
  BOOST_TEST(unwrap("--help").out.find("--eigenfunctions") != std::string::npos);
}

BOOST_AUTO_TEST_CASE(global_conformal_map_of_a_torus_and_a_double_torus)
{
  const std::filesystem::path dir = output_dir("global");
  // the torus: no zero, a fundamental domain whose seams match by translation, bijective
  const std::string torus = data_file("torus.obj"), obj = (dir / "torus.obj").string(),
                    json = (dir / "torus.json").string();
  const Run r = unwrap("-q --global conformal --raw-uv -o " + shell_arg(obj) + " --report " + shell_arg(json) + " " +
                       shell_arg(torus));
  BOOST_TEST_REQUIRE(r.code == 0, r.err);
  const pt::ptree report = read_json(json);
  BOOST_TEST(report.get<std::string>("status") == "success");
  BOOST_TEST(report.get<std::string>("method.name") == "global-conformal");
  BOOST_TEST(report.get<std::size_t>("global.genus") == 1u);
  BOOST_TEST(report.get<std::size_t>("global.homology_loops") == 2u);
  BOOST_TEST(report.get_child("global.periods").size() == 2u);
  BOOST_TEST(report.get<std::size_t>("global.number_of_zeros") == 0u);
  BOOST_TEST(report.get<double>("global.seam_residual") <= 1e-9);
  BOOST_TEST(report.get<std::size_t>("global.flipped_faces_away_from_zeros") == 0u);
  BOOST_TEST(report.get<bool>("validity.bijective"));
  check_keys_documented(report.get_child("global"), "global");
  // the OBJ read back, its vt per corner: every seam edge's two copies differ by a translation
  const auto [back, uv] = read_back(obj);
  BOOST_TEST_REQUIRE(back.number_of_faces() == read_mesh(torus).number_of_faces());
  const auto seams = MP::check_seamlessness(back, uv);
  BOOST_TEST_REQUIRE(bool(seams.outcome), seams.outcome.message());
  BOOST_TEST(seams.seam_edges == report.get<std::size_t>("global.seam_edges"));
  BOOST_TEST(seams.seam_edges > 0u);
  BOOST_TEST(seams.quarter_turns[0] == seams.seam_edges);
  BOOST_TEST(seams.largest_residual <= 1e-9 * seams.uv_diagonal);

  // the double torus: two zeros, the faces flipped next to them only: a valid global map
  const std::string two = (dir / "double_torus.json").string();
  const Run d = unwrap("-q --global conformal --report " + shell_arg(two) + " " +
                       shell_arg(data_file("double-torus-example.off")));
  BOOST_TEST_REQUIRE(d.code == 0, d.err);
  const pt::ptree double_torus = read_json(two);
  BOOST_TEST(double_torus.get<std::string>("status") == "success");
  BOOST_TEST(double_torus.get<std::size_t>("global.genus") == 2u);
  BOOST_TEST(double_torus.get<std::size_t>("global.number_of_zeros") == 2u);
  BOOST_TEST(double_torus.get_child("global.zeros").size() >= 1u);
  BOOST_TEST(double_torus.get<std::size_t>("global.flipped_faces_away_from_zeros") == 0u);
  BOOST_TEST(double_torus.get<double>("global.seam_residual") <= 1e-9);

  // the meshes it does not take, and the options it does not read
  BOOST_TEST(unwrap("-q --global conformal " + shell_arg(data_file("cow.off"))).code == 3); // genus 0
  BOOST_TEST(unwrap("-q --global conformal " + shell_arg(data_file("nefertiti.off"))).code == 3); // a border
  BOOST_TEST(unwrap("-q --global conformal --cut tree " + shell_arg(torus)).code == 1);
  BOOST_TEST(unwrap("-q --global conformal --method lscm " + shell_arg(torus)).code == 1);
  BOOST_TEST(unwrap("-q --global conformal --domain sphere " + shell_arg(torus)).code == 1);
  BOOST_TEST(unwrap("-q --global tong " + shell_arg(torus)).code == 1);
  BOOST_TEST(unwrap("-q --global conformal --cones auto " + shell_arg(torus)).code == 1);
  BOOST_TEST(unwrap("-q --global conformal --base-complex 10 " + shell_arg(torus)).code == 1);
}

// The largest difference of the uv lengths of the two copies of an edge of `m` between two faces,
// and the number of such edges whose copies differ (the seams of a corner map).
std::pair<double, std::size_t> seam_length_residual(const Mesh& m, Corner_map uv)
{
  double worst = 0;
  std::size_t seams = 0;
  for(auto e : edges(m)) {
    const auto h = m.halfedge(e), o = m.opposite(h);
    if(m.is_border(h) || m.is_border(o)) continue;
    // the copy in face(h), from source(h) to target(h), and that in face(o)
    const Point_2 a = get(uv, m.prev(h)), b = get(uv, h), a2 = get(uv, o), b2 = get(uv, m.prev(o));
    if(a == a2 && b == b2) continue;
    ++seams;
    worst = std::max(worst, std::abs(std::sqrt(CGAL::squared_distance(a, b)) - std::sqrt(CGAL::squared_distance(a2, b2))));
  }
  return {worst, seams};
}

// --cones: boundary first flattening with cones on a closed genus-0 mesh, no --cut: the OBJ keeps
// the input's vertices in order and its corner uv are seamless up to rotation (the two copies of
// every seam edge of one length), the SVG marks every copy of every cone, the report gives the
// cones and the residuals; the same cones read from a file give the same map. Cones on the cow
// leave a few flipped faces where its hooves are needles (examples/.../bff_cones.cpp), hence
// --allow-invalid; on an icosphere the map is bijective.
BOOST_AUTO_TEST_CASE(bff_with_cones_on_a_closed_mesh)
{
  const std::filesystem::path dir = output_dir("cones");
  const std::string input = data_file("cow.off");
  const Mesh mesh = read_mesh(input);
  const Run r = unwrap("-q --method bff --cones auto --allow-invalid -d " + shell_arg(dir) + " " + shell_arg(input));
  BOOST_TEST_REQUIRE(r.code == 0, r.err);
  check_outputs_parse(dir, "cow", mesh.number_of_faces());
  const pt::ptree report = read_json((dir / "cow_report.json").string());
  BOOST_TEST(report.get<std::string>("cones.source") == "auto");
  BOOST_TEST(report.get<std::size_t>("cones.count") == 8u);
  BOOST_TEST(report.get_child("cones.cones").size() == 8u);
  BOOST_TEST(report.get<std::string>("method.name") == "bff");
  const double diagonal = report.get<double>("cones.uv_diagonal");
  BOOST_TEST(report.get<double>("cones.seam_residual") < 1e-9 * diagonal);
  BOOST_TEST(std::abs(report.get<double>("cones.placement.total_curvature") - 4 * 3.14159265358979323846) < 1e-9);
  BOOST_TEST(report.get<double>("seconds.cut") > 0.);
  BOOST_TEST(report.get<std::size_t>("validity.flipped_faces") < 20u); // a few, at the hooves
  check_keys_documented(report.get_child("cones"), "cones");
  check_keys_documented(report.get_child("seconds"), "seconds");

  // the OBJ: the input's vertices in its order, more vt than v, seamless up to rotation
  const std::string obj = (dir / "cow.obj").string();
  const Obj_lines lines = read_obj_lines(obj);
  BOOST_TEST_REQUIRE(lines.v.size() == mesh.number_of_vertices());
  std::size_t moved = 0;
  for(auto v : vertices(mesh)) {
    const auto& p = lines.v[std::size_t(v)];
    moved += p != std::array<double, 3>{mesh.point(v).x(), mesh.point(v).y(), mesh.point(v).z()};
  }
  BOOST_TEST(moved == 0u);
  BOOST_TEST(lines.vt.size() > lines.v.size());
  auto [back, uv] = read_back(obj);
  const auto [residual, seams] = seam_length_residual(back, uv);
  BOOST_TEST(seams == report.get<std::size_t>("cones.seam_edges"));
  BOOST_TEST(seams > 0u);
  BOOST_TEST(residual < 1e-9, residual); // the OBJ's uv are in the unit square

  // the SVG: a dot on each copy of each cone, at least one per cone
  const std::string svg = slurp((dir / "cow_uv.svg").string());
  const std::size_t group = svg.find("<g id=\"cones\"");
  BOOST_TEST_REQUIRE(group != std::string::npos);
  const std::string dots = svg.substr(group, svg.find("</g>", group) - group);
  std::size_t circles = 0;
  for(std::size_t at = dots.find("<circle"); at != std::string::npos; at = dots.find("<circle", at + 1)) ++circles;
  BOOST_TEST(circles >= 8u);
  // each dot is on a corner of a drawn face: the points of the polygons, in the same pixels
  std::set<std::pair<std::string, std::string>> corners;
  for(std::size_t at = svg.find("points=\""); at != std::string::npos; at = svg.find("points=\"", at + 1)) {
    std::istringstream points(svg.substr(at + 8, svg.find('"', at + 8) - at - 8));
    for(std::string p; points >> p;) corners.emplace(p.substr(0, p.find(',')), p.substr(p.find(',') + 1));
  }
  auto attribute = [&](std::size_t at, const std::string& name) {
    const std::size_t start = dots.find(name + "=\"", at) + name.size() + 2;
    return dots.substr(start, dots.find('"', start) - start);
  };
  for(std::size_t at = dots.find("<circle"); at != std::string::npos; at = dots.find("<circle", at + 1))
    BOOST_TEST(corners.count({attribute(at, "cx"), attribute(at, "cy")}) == 1u, dots.substr(at, 60));
  pt::ptree xml;
  BOOST_CHECK_NO_THROW(pt::read_xml((dir / "cow_uv.svg").string(), xml));

  // the same cones from a file (comments and blank lines skipped) give the same seams
  const std::filesystem::path cone_file = dir / "cones.txt";
  {
    std::ofstream out(cone_file);
    out << "# the cones of --cones auto\n\n";
    out.precision(17);
    for(const auto& [key, c] : report.get_child("cones.cones"))
      out << c.get<std::size_t>("vertex") << ' ' << c.get<double>("angle") << "  # a cone\n";
  }
  const Run from_file = unwrap("-q --cones " + shell_arg(cone_file) + " --allow-invalid --report " +
                               shell_arg(dir / "file.json") + " " + shell_arg(input));
  BOOST_TEST_REQUIRE(from_file.code == 0, from_file.err);
  const pt::ptree file_report = read_json((dir / "file.json").string());
  BOOST_TEST(file_report.get<std::string>("cones.source") == "file");
  BOOST_TEST(file_report.get<std::size_t>("cones.seam_edges") == report.get<std::size_t>("cones.seam_edges"));
  BOOST_TEST(file_report.get_child("cones.placement").empty());

  // an icosphere with 6 cones: bijective, and the cone angles met
  Mesh sphere = icosphere(3);
  BOOST_REQUIRE(CGAL::IO::write_polygon_mesh((dir / "icosphere.off").string(), sphere, CGAL::parameters::stream_precision(17)));
  const Run ico = unwrap("-q --cones 6 --svg " + shell_arg(dir / "ico.svg") + " --report " + shell_arg(dir / "ico.json") +
                         " " + shell_arg(dir / "icosphere.off"));
  BOOST_TEST_REQUIRE(ico.code == 0, ico.err);
  const pt::ptree ico_report = read_json((dir / "ico.json").string());
  BOOST_TEST(ico_report.get<bool>("validity.bijective"));
  BOOST_TEST(ico_report.get<std::string>("cones.source") == "count");
  BOOST_TEST(ico_report.get<std::size_t>("cones.count") == 6u);
  BOOST_TEST(ico_report.get<double>("cones.cone_angle_residual") < 1e-9);
  BOOST_TEST(ico_report.get<double>("cones.seam_residual") < 1e-9 * ico_report.get<double>("cones.uv_diagonal"));

  // a disk: --cones auto places 3, cut to the border; the map is bijective
  const Run disk = unwrap("-q --cones auto --report " + shell_arg(dir / "disk.json") + " " + shell_arg(data_file("nefertiti.off")));
  BOOST_TEST_REQUIRE(disk.code == 0, disk.err);
  const pt::ptree disk_report = read_json((dir / "disk.json").string());
  BOOST_TEST(disk_report.get<std::size_t>("cones.count") == 3u);
  BOOST_TEST(disk_report.get<std::size_t>("cones.seam_edges") > 0u);
  BOOST_TEST(disk_report.get<bool>("validity.bijective"));
}

// --method abf++ --cones: ABF++ with the cone angles in its angle sums, on the uncut cow, laid out
// on the cut: six placed cones give a bijective map, seamless up to rotation, with the figures of
// abf++ and the quarter-turn residual.
BOOST_AUTO_TEST_CASE(abf_plus_plus_with_cones_on_a_closed_mesh)
{
  const std::filesystem::path dir = output_dir("abf_cones");
  const std::string input = data_file("cow.off");
  const Mesh mesh = read_mesh(input);
  const Run r = unwrap("-q --method abf++ --cones 6 -d " + shell_arg(dir) + " " + shell_arg(input));
  BOOST_TEST_REQUIRE(r.code == 0, r.err);
  check_outputs_parse(dir, "cow", mesh.number_of_faces());
  const pt::ptree report = read_json((dir / "cow_report.json").string());
  BOOST_TEST(report.get<std::string>("method.name") == "abf++");
  BOOST_TEST(report.get<std::string>("cones.source") == "count");
  BOOST_TEST(report.get<std::size_t>("cones.count") == 6u);
  BOOST_TEST(report.get<std::size_t>("cones.seam_edges") > 0u);
  BOOST_TEST(report.get<double>("cones.seam_residual") < 1e-9 * report.get<double>("cones.uv_diagonal"));
  BOOST_TEST(report.get<double>("cones.cone_angle_residual") < 1e-6);
  BOOST_TEST(report.get<double>("cones.quarter_turn_residual") >= 0.);
  BOOST_TEST(report.get<double>("method.figures.planarity_residual") < 1e-8);
  BOOST_TEST(report.get<double>("method.figures.reconstruction_residual") < 1e-8);
  BOOST_TEST(report.get<bool>("validity.bijective"));
  check_keys_documented(report.get_child("cones"), "cones");
  check_keys_documented(report.get_child("method.figures"), "method.figures");
  // another method with --cones is refused, naming both
  const Run lscm = unwrap("-q --method lscm --cones 6 " + shell_arg(input));
  BOOST_TEST(lscm.code == 1);
  BOOST_TEST(lscm.err.find("--method abf++") != std::string::npos, lscm.err);
  BOOST_TEST(unwrap("--help abf++").out.find("--cones") != std::string::npos);
}

// --cones refused: a bad file (named by its line), another method, --atlas, --cut, --domain
// sphere, a count a closed mesh cannot take; a mesh with handles exits 3 with what to try.
BOOST_AUTO_TEST_CASE(bad_cones_are_refused)
{
  const std::filesystem::path dir = output_dir("bad_cones");
  const std::string input = shell_arg(data_file("cow.off"));
  auto file_with = [&](const std::string& name, const std::string& text) {
    std::ofstream(dir / name) << text;
    return shell_arg(dir / name);
  };
  const std::vector<std::pair<std::string, std::string>> bad{
    {"--cones " + file_with("word.txt", "0 1.5\n12 abc\n") + " " + input, "word.txt:2:"},
    {"--cones " + file_with("three.txt", "0 1.5 7\n") + " " + input, "three.txt:1:"},
    {"--cones " + file_with("range.txt", "# far\n999999 1.5\n") + " " + input, "range.txt:2:"},
    {"--cones " + file_with("negative.txt", "4 -1\n") + " " + input, "negative.txt:1:"},
    {"--cones " + file_with("index.txt", "-4 1\n") + " " + input, "index.txt:1:"},
    {"--cones " + shell_arg(dir / "missing.txt") + " " + input, "cannot read"},
    {"--cones " + file_with("gauss.txt", "0 1\n1 1\n2 1\n") + " " + input, "Gauss-Bonnet"}, // curvatures not 4 pi
    {"--cones auto --method lscm " + input, "--method bff"},
    {"--cones auto --atlas " + input, "--atlas"},
    {"--cones auto --cut tree " + input, "--cut"},
    {"--cones auto --domain sphere " + input, "--domain"},
    {"--cones auto --border circle " + input, "--border"},
    {"--cones 2 " + input, "cones"}, // a closed mesh takes 3 or more
    {"--cones " + input, "no input mesh"}, // the mesh taken as the value of --cones
  };
  for(const auto& [args, says] : bad) {
    const Run r = unwrap(args);
    BOOST_TEST(r.code == 1, args << " -> " << r.code << ": " << r.err);
    BOOST_TEST(r.err.find("unwrap: ") == 0u, args);
    BOOST_TEST(r.err.find(says) != std::string::npos, args << ": " << r.err);
  }
  const Run torus = unwrap("--cones auto " + shell_arg(data_file("torus.obj")));
  BOOST_TEST(torus.code == 3, torus.err);
  BOOST_TEST(torus.err.find("--cut tree") != std::string::npos, torus.err);
  const Run help = unwrap("--help");
  BOOST_TEST(help.out.find("--cones auto|N|FILE") != std::string::npos);
  BOOST_TEST(unwrap("--help bff").out.find("--cones") != std::string::npos);
}

// --border rectangle --aspect A: the border box of the raw uv is A by 1, corners included; the
// report gives the aspect; --aspect without a rectangle or for a free-border method is refused.
BOOST_AUTO_TEST_CASE(rectangle_border_has_its_aspect)
{
  const std::filesystem::path dir = output_dir("rectangle");
  const std::string input = data_file("nefertiti.off");
  const Run r = unwrap("-q --method mvc --border rectangle --aspect 2 --raw-uv -o " + shell_arg(dir / "r.obj") +
                       " --report " + shell_arg(dir / "r.json") + " " + shell_arg(input));
  BOOST_TEST_REQUIRE(r.code == 0, r.err);
  const Obj_lines lines = read_obj_lines((dir / "r.obj").string());
  double xmin = 1e9, ymin = 1e9, xmax = -1e9, ymax = -1e9;
  for(const auto& q : lines.vt) xmin = std::min(xmin, q[0]), xmax = std::max(xmax, q[0]), ymin = std::min(ymin, q[1]), ymax = std::max(ymax, q[1]);
  BOOST_TEST(xmin == 0.);
  BOOST_TEST(ymin == 0.);
  BOOST_TEST(xmax == 2.);
  BOOST_TEST(ymax == 1.);
  const pt::ptree report = read_json((dir / "r.json").string());
  BOOST_TEST(report.get<std::string>("method.options.border") == "rectangle");
  BOOST_TEST(report.get<double>("method.options.aspect") == 2.);
  BOOST_TEST(report.get<bool>("validity.bijective"));
  // the fitted uv of -o keep the shape: a box of 1 by 1/2
  const Run fitted = unwrap("-q --border rectangle --aspect 2 -o " + shell_arg(dir / "f.obj") + " " + shell_arg(input));
  BOOST_TEST_REQUIRE(fitted.code == 0, fitted.err);
  double fx = 0, fy = 0;
  for(const auto& q : read_obj_lines((dir / "f.obj").string()).vt) fx = std::max(fx, q[0]), fy = std::max(fy, q[1]);
  BOOST_TEST(fx / fy == 2., boost::test_tools::tolerance(1e-12));
  for(const std::string& bad : {"--aspect 2", "--border square --aspect 2", "--border rectangle --aspect 0",
                                "--border rectangle --aspect -1", "--border rectangle --aspect x",
                                "--method lscm --aspect 2", "--method bff --border rectangle --aspect 2"})
    BOOST_TEST(unwrap(bad + " " + shell_arg(input)).code == 1, bad);
  BOOST_TEST(unwrap("--help mvc").out.find("--aspect A") != std::string::npos);
}

BOOST_AUTO_TEST_SUITE_END()
