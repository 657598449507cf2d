// End-to-end tests of the unwrap tool (tools/unwrap): every registered method runs on an open
// disk, and the outputs parse (the OBJ read back by CGAL and by read_obj_with_uv, the JSON report
// with Boost.PropertyTree, the SVG as XML, the PNG with libpng) and agree with the library (the
// uv of the OBJ are the library's, the report's figures are the judges'); a multi-border, a
// closed and broken meshes and bad command lines get their exit codes and messages; `evaluate`
// judges the uv of an OBJ file written by the tool or by another tool.
#include "png_decode.h"
#include "test_utils.h"

#include <CGAL/Mesh_parameterization/IO/read_mesh.h>
#include <CGAL/Mesh_parameterization/fixed_border.h>
#include <CGAL/Mesh_parameterization/free_border/lscm.h>
#include <CGAL/Mesh_parameterization/metrics/distortion_metrics.h>
#include <CGAL/Mesh_parameterization/validity/uv_validity.h>

#include <CGAL/boost/graph/generators.h>

#include <boost/property_tree/json_parser.hpp>
#include <boost/property_tree/ptree.hpp>
#include <boost/property_tree/xml_parser.hpp>
#include <boost/test/unit_test.hpp>

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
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

// Runs the tool with `args` (already quoted where needed), capturing stdout and stderr.
Run unwrap(const std::string& args)
{
  static int counter = 0;
  const std::filesystem::path base = std::filesystem::path(MP_TEST_OUTPUT_DIR) / ("run_" + std::to_string(counter++));
  std::filesystem::create_directories(MP_TEST_OUTPUT_DIR);
  const std::string command = std::string("\"") + MP_UNWRAP_TOOL + "\" " + args + " >\"" + base.string() +
                              ".out\" 2>\"" + base.string() + ".err\" </dev/null";
  const int status = std::system(command.c_str());
  Run r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(base.string() + ".out");
  r.err = slurp(base.string() + ".err");
  BOOST_TEST_MESSAGE("unwrap " << args << " -> " << r.code << "; " << r.err);
  return r;
}

std::string shell_arg(const std::filesystem::path& p) { return "\"" + p.string() + "\""; }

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
  const MP::Result r = MP::IO::read_obj_with_uv(obj, m, uv);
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

} // namespace

BOOST_AUTO_TEST_SUITE(unwrap_tool)

BOOST_AUTO_TEST_CASE(help_lists_every_registered_method)
{
  const std::vector<std::string> names = registered_methods();
  for(const char* expected : {"tutte", "chord", "wachspress", "harmonic", "mvc", "shape-preserving", "lscm", "dcp",
                              "spectral-conformal", "evaluate"})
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
    BOOST_TEST(report.get<std::string>("status") == "success");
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
  BOOST_TEST(read_json((dir / "one.json").string()).get<std::string>("status") == "not-converged");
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
  BOOST_TEST(unwrap("--allow-invalid --method evaluate " + shell_arg(dir / "swapped.obj")).code == 0);
  // a file without texture coordinates cannot be evaluated
  BOOST_TEST(unwrap("--method evaluate " + shell_arg(data_file("cat_head.obj"))).code == 2);
}

BOOST_AUTO_TEST_CASE(evaluate_layouts_of_other_tools)
{
  if(!shared_meshes_available()) return;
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
BOOST_AUTO_TEST_CASE(shared_meshes_of_each_class)
{
  if(!shared_meshes_available()) return;
  struct Case
  {
    const char* file;
    const char* method;
    std::vector<int> codes;
  };
  const std::vector<Case> cases{{"camelhead.off", "lscm", {0, 5}},     {"mannequin-devil.off", "mvc", {0}},
                                {"lion.off", "dcp", {0, 5}},           {"lion.off", "harmonic", {3}},
                                {"cow.off", "lscm", {3}},              {"bunny.off", "mvc", {3}},
                                {"inverted_triangles.obj", "lscm", {3}}, {"cubes.off", "mvc", {3}},
                                {"hourglass_ico.obj", "mvc", {3}},     {"triple_vierbein.obj", "mvc", {3}},
                                {"zero_area_face.obj", "mvc", {0}},    {"degtri_sliding.off", "mvc", {0}},
                                {"blobby-shuffled.off", "lscm", {3}}, {"cow_common3d.obj", "mvc", {3}}};
  for(const Case& c : cases) {
    const std::filesystem::path dir = output_dir(std::string("shared_") + c.method + "_" + c.file);
    const Run r = unwrap(std::string("--method ") + c.method + " --output-dir " + shell_arg(dir) + " " +
                         shell_arg(shared_file(c.file)));
    BOOST_TEST((std::find(c.codes.begin(), c.codes.end(), r.code) != c.codes.end()),
               c.file << " " << c.method << " -> " << r.code << ": " << r.err);
    if(r.code == 0 || r.code == 5) {
      check_outputs_parse(dir, std::filesystem::path(c.file).stem().string(),
                          read_mesh(shared_file(c.file)).number_of_faces());
    } else {
      BOOST_TEST(r.err.find("unwrap: ") == 0u, c.file);
      BOOST_TEST(std::count(r.err.begin(), r.err.end(), '\n') == 1, c.file); // one line
    }
  }
}

BOOST_AUTO_TEST_SUITE_END()
