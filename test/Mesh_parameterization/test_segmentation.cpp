// segment_into_charts() and its VSA strategy: the charts partition the faces, each is
// edge-connected and a topological disk (checked here on its own faces, independently of the
// library: one border loop and Euler characteristic 1), their areas add up to the mesh's and their
// borders to the cut edges counted from both sides plus the mesh border, on a cube (6 planar
// charts), generated tori and spheres, several components, every closed, higher-genus and
// multi-boundary mesh of data/ and, when it is present, the closed meshes of the shared set. Bad
// input gets its status and leaves the face chart map alone; the input mesh is never modified.
#include "analytic_meshes.h"
#include "test_utils.h"

#include <CGAL/Mesh_parameterization/segmentation.h>

#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/boost/graph/helpers.h>

#include <boost/test/unit_test.hpp>

#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

namespace MP = CGAL::Mesh_parameterization;
using namespace mp_test;

namespace {

using face_descriptor = Mesh::Face_index;
using halfedge_descriptor = Mesh::Halfedge_index;
using Chart_map = Mesh::Property_map<face_descriptor, std::size_t>;
constexpr std::size_t unset = std::numeric_limits<std::size_t>::max();

// What the test checks of a chart, counted on its own faces.
struct Chart_topology
{
  std::size_t faces = 0;
  long euler = 0;
  std::size_t border_loops = 0;
  bool edge_connected = false;
};

std::vector<Chart_topology> chart_topologies(const Mesh& m, const Chart_map& chart, std::size_t n)
{
  std::vector<std::vector<face_descriptor>> members(n);
  for(auto f : m.faces()) members[get(chart, f)].push_back(f);
  std::vector<Chart_topology> out(n);
  auto in = [&](face_descriptor f, std::size_t c) { return f != Mesh::null_face() && get(chart, f) == c; };
  for(std::size_t c = 0; c < n; ++c) {
    Chart_topology& t = out[c];
    t.faces = members[c].size();
    if(t.faces == 0) continue;
    std::set<vertex_descriptor> vertices;
    std::set<Mesh::Edge_index> edges;
    std::vector<halfedge_descriptor> border;
    for(auto f : members[c])
      for(auto h : CGAL::halfedges_around_face(m.halfedge(f), m)) {
        vertices.insert(m.target(h));
        edges.insert(m.edge(h));
        if(!in(m.face(m.opposite(h)), c)) border.push_back(h);
      }
    t.euler = long(vertices.size()) - long(edges.size()) + long(t.faces);
    // border loops: from a border halfedge, the next one turns around its target inside the chart
    std::set<halfedge_descriptor> left(border.begin(), border.end());
    while(!left.empty()) {
      ++t.border_loops;
      halfedge_descriptor h = *left.begin();
      while(left.erase(h)) {
        halfedge_descriptor g = m.next(h);
        while(in(m.face(m.opposite(g)), c)) g = m.next(m.opposite(g));
        h = g;
      }
    }
    // edge-connected: a walk across the chart's interior edges meets all its faces
    std::set<face_descriptor> seen{members[c].front()};
    std::vector<face_descriptor> stack{members[c].front()};
    while(!stack.empty()) {
      const auto f = stack.back();
      stack.pop_back();
      for(auto h : CGAL::halfedges_around_face(m.halfedge(f), m)) {
        const auto g = m.face(m.opposite(h));
        if(in(g, c) && seen.insert(g).second) stack.push_back(g);
      }
    }
    t.edge_connected = seen.size() == t.faces;
  }
  return out;
}

// Segments `m` and checks everything the result promises, independently of the library.
template <typename NamedParameters = CGAL::parameters::Default_named_parameters>
MP::Segmentation_result check_segmentation(const Mesh& m, const std::string& name,
                                           const NamedParameters& np = CGAL::parameters::default_values())
{
  Mesh copy = m;
  Chart_map chart = copy.add_property_map<face_descriptor, std::size_t>("f:chart", unset).first;
  const MP::Segmentation_result r = MP::segment_into_charts(copy, chart, np);
  BOOST_TEST_REQUIRE(bool(r), name << ": " << r.message());
  const std::size_t n = r.number_of_charts;
  BOOST_TEST(n >= 1, name);
  BOOST_TEST(r.charts.size() == n, name);
  const MP::Segmentation_strategy strategy = CGAL::parameters::choose_parameter(
    CGAL::parameters::get_parameter(np, CGAL::internal_np::segmentation_strategy), MP::Segmentation_strategy::vsa);
  BOOST_TEST(r.strategy == MP::to_string(strategy), name); // VSA by default
  std::size_t unlabelled = 0;
  for(auto f : copy.faces()) unlabelled += get(chart, f) >= n;
  BOOST_TEST_REQUIRE(unlabelled == 0u, name << ": faces without a chart");

  const auto topologies = chart_topologies(copy, chart, n);
  std::size_t not_disks = 0, faces = 0;
  std::size_t miscounted = 0;
  for(std::size_t c = 0; c < n; ++c) {
    const Chart_topology& t = topologies[c];
    miscounted += t.faces == 0 || t.faces != r.charts[c].faces;
    faces += t.faces;
    if(!(t.edge_connected && t.euler == 1 && t.border_loops == 1)) ++not_disks;
  }
  BOOST_TEST(miscounted == 0u, name << ": charts empty or whose face count is not the result's");
  BOOST_TEST(faces == num_faces(copy), name);
  BOOST_TEST(not_disks == 0u, name << ": " << not_disks << " of " << n << " charts are not disks");

  // charts never span two components
  auto component = copy.add_property_map<face_descriptor, std::size_t>("f:component", 0).first;
  CGAL::Polygon_mesh_processing::connected_components(copy, component);
  std::vector<std::size_t> component_of(n, unset);
  std::size_t spanning = 0;
  for(auto f : copy.faces()) {
    std::size_t& k = component_of[get(chart, f)];
    if(k == unset) k = get(component, f);
    else if(k != get(component, f)) ++spanning;
  }
  BOOST_TEST(spanning == 0u, name);

  // areas add up; borders are the edges between charts, counted from both sides, and the mesh's
  double area = 0, border = 0, cut = 0;
  std::size_t bad_errors = 0;
  for(const auto& s : r.charts) {
    area += s.area;
    border += s.border_length;
    // VSA's L2,1 error on every chart, no error from the other strategies
    bad_errors += r.strategy == "vsa" ? !(s.fitting_error && *s.fitting_error >= 0.) : s.fitting_error.has_value();
  }
  BOOST_TEST(bad_errors == 0u, name << ": charts whose fitting error is not the strategy's");
  for(auto e : copy.edges()) {
    const auto h = copy.halfedge(e);
    const auto f = copy.face(h), g = copy.face(copy.opposite(h));
    const double length = CGAL::Polygon_mesh_processing::edge_length(h, copy);
    if(f == Mesh::null_face() || g == Mesh::null_face()) cut += length;
    else if(get(chart, f) != get(chart, g)) cut += 2 * length;
  }
  const double mesh_area = CGAL::Polygon_mesh_processing::area(copy);
  BOOST_TEST(std::abs(area - mesh_area) <= 1e-9 * mesh_area, name);
  BOOST_TEST(std::abs(border - cut) <= 1e-9 * (cut + 1e-300), name);
  return r;
}

} // namespace

BOOST_AUTO_TEST_SUITE(segmentation)

BOOST_AUTO_TEST_CASE(vsa_cuts_a_cube_into_its_six_planar_sides)
{
  const Mesh cube = make_grid_cube(3);
  const auto r = check_segmentation(cube, "cube", MP::parameters::number_of_charts(6));
  BOOST_TEST(r.number_of_charts == 6u);
  for(const auto& s : r.charts) {
    BOOST_TEST(s.faces == 18u);
    BOOST_TEST(std::abs(s.area - 9.) < 1e-12);
    BOOST_TEST(std::abs(s.border_length - 12.) < 1e-12);
    BOOST_TEST(*s.fitting_error < 1e-12); // a side spanning two planes would have about 9
  }
}

// cube_quad.off (quads) triangulated on a copy: two triangles a side, too few for six charts
// (CGAL takes at most a third of the faces), yet the charts are disks
BOOST_AUTO_TEST_CASE(vsa_charts_of_the_triangulated_quad_cube_are_disks)
{
  Mesh cube = read_mesh(data_file("cube_quad.off"));
  BOOST_TEST_REQUIRE(!is_empty(cube));
  CGAL::Polygon_mesh_processing::triangulate_faces(cube);
  const auto r = check_segmentation(cube, "cube_quad.off", MP::parameters::number_of_charts(6));
  BOOST_TEST(r.number_of_charts >= 2u); // a closed surface is no disk
}

// One raw chart on a closed mesh is a sphere or a surface with handles: it must be split.
BOOST_AUTO_TEST_CASE(one_raw_chart_of_a_closed_mesh_is_split_into_disks)
{
  const Mesh torus = make_grid(24, 12, [](int, int) { return false; }, true);
  const auto t = check_segmentation(torus, "grid torus", MP::parameters::number_of_charts(1));
  BOOST_TEST(t.raw_charts == 1u);
  BOOST_TEST(t.disk_splits >= 2u);
  const auto s = check_segmentation(make_grid_cube(4), "cube", MP::parameters::number_of_charts(1));
  BOOST_TEST(s.raw_charts == 1u);
  BOOST_TEST(s.disk_splits >= 1u);
}

BOOST_AUTO_TEST_CASE(charts_never_span_two_components)
{
  const Mesh two = make_grid_cube(3, 10., make_grid_cube(2));
  const auto r = check_segmentation(two, "two cubes", MP::parameters::number_of_charts(2));
  BOOST_TEST(r.number_of_charts >= 4u); // each cube is closed: at least two disks each
  check_segmentation(two, "two cubes, default");
}

BOOST_AUTO_TEST_CASE(closed_higher_genus_and_multi_border_meshes_of_data_get_disks)
{
  for(const char* name : {"cow.off", "double-torus-example.off", "eight.off", "torus.obj",
                          "elephant-with-holes.off", "head_3_borders.off", "lion.off"}) {
    const Mesh m = read_mesh(data_file(name));
    BOOST_TEST_REQUIRE(!is_empty(m), name);
    check_segmentation(m, name);
    check_segmentation(m, std::string(name) + ", 4 charts", MP::parameters::number_of_charts(4));
    check_segmentation(m, std::string(name) + ", error 0.3", MP::parameters::maximum_fitting_error(0.3));
  }
}

// Genus 5 (a plate with five holes, square-cut as a CAD part): every strategy's charts are disks.
BOOST_AUTO_TEST_CASE(a_closed_genus_5_plate_gets_disks)
{
  const Mesh plate = make_plate_with_holes(5);
  using MP::Segmentation_strategy;
  for(const auto strategy : {Segmentation_strategy::vsa, Segmentation_strategy::d_charts, Segmentation_strategy::features,
                              Segmentation_strategy::iso_charts}) {
    const std::string s(MP::to_string(strategy));
    const auto r = check_segmentation(plate, "genus-5 plate, " + s, MP::parameters::segmentation_strategy(strategy));
    // a surface of genus 5 needs charts: at least two, and the flat sides make many more
    BOOST_TEST(r.number_of_charts >= 2u, s);
  }
  // the features are the plate's edges: every chart is flat, one side of the part
  const auto f = check_segmentation(plate, "genus-5 plate, features",
                                    MP::parameters::segmentation_strategy(Segmentation_strategy::features));
  BOOST_TEST(f.number_of_charts >= 2u + 4 * 5u + 4u);
}

// D-charts, feature charts and iso-charts through the framework: their labels become disks too
BOOST_AUTO_TEST_CASE(every_strategy_gives_disks)
{
  using MP::Segmentation_strategy;
  for(const auto strategy : {Segmentation_strategy::d_charts, Segmentation_strategy::features, Segmentation_strategy::iso_charts}) {
    const std::string s(MP::to_string(strategy));
    for(const char* name : {"cow.off", "double-torus-example.off", "eight.off", "torus.obj",
                            "elephant-with-holes.off", "head_3_borders.off"}) {
      const Mesh m = read_mesh(data_file(name));
      BOOST_TEST_REQUIRE(!is_empty(m), name);
      const auto r = check_segmentation(m, std::string(name) + ", " + s, MP::parameters::segmentation_strategy(strategy));
      BOOST_TEST(r.strategy == s);
      BOOST_TEST(r.number_of_charts >= 1u);
    }
    const auto cube = check_segmentation(make_grid_cube(3), "cube, " + s, MP::parameters::segmentation_strategy(strategy));
    BOOST_TEST(cube.number_of_charts >= 2u, s); // a closed surface is no disk
  }
  // the features of a cube are its 12 edges: its 6 sides
  BOOST_TEST(check_segmentation(make_grid_cube(3), "cube, features",
                                MP::parameters::segmentation_strategy(Segmentation_strategy::features))
               .number_of_charts == 6u);
  // a D-charts bound must be positive; VSA's is relative, below 1
  Mesh cow = read_mesh(data_file("cow.off"));
  auto chart = cow.add_property_map<Mesh::Face_index, std::size_t>("f:c", 0).first;
  BOOST_TEST(MP::segment_into_charts(cow, chart, MP::parameters::segmentation_strategy(Segmentation_strategy::d_charts)
                                                   .maximum_fitting_error(-1.))
               .status() == MP::Status::Invalid_option);
  BOOST_TEST(bool(MP::segment_into_charts(cow, chart, MP::parameters::segmentation_strategy(Segmentation_strategy::d_charts)
                                                        .maximum_fitting_error(2.))));
}

BOOST_AUTO_TEST_CASE(small_charts_are_merged_and_stay_disks)
{
  for(const char* name : {"elephant-with-holes.off", "eight.off"}) {
    const Mesh m = read_mesh(data_file(name));
    const auto loose = check_segmentation(m, name, MP::parameters::number_of_charts(60));
    std::size_t small = 0;
    for(const auto& s : loose.charts) small += s.faces < 40;
    const auto merged = check_segmentation(m, std::string(name) + ", merged",
                                           MP::parameters::number_of_charts(60).minimum_chart_size(40));
    std::size_t still_small = 0;
    for(const auto& s : merged.charts) still_small += s.faces < 40;
    BOOST_TEST(merged.merged_charts > 0u, name << ": " << small << " charts below 40 faces");
    BOOST_TEST(merged.number_of_charts + merged.merged_charts == loose.number_of_charts, name);
    BOOST_TEST(still_small < small, name);
  }
}

BOOST_AUTO_TEST_CASE(closed_meshes_of_the_shared_set_get_disks, *boost::unit_test::precondition(shared_set_present{}))
{
  for(const char* name : {"spot.obj", "bunny.off", "bear.off", "fertility.off", "punctured-torus.obj",
                          "camel_69k.off", "kitten.obj"}) {
    const Mesh m = read_mesh(shared_file(name));
    BOOST_TEST_REQUIRE(!is_empty(m), name);
    check_segmentation(m, name);
  }
}

BOOST_AUTO_TEST_CASE(bad_input_gets_its_status_and_leaves_the_map_alone)
{
  auto refused = [](const Mesh& m, MP::Status expected, const auto& np) {
    Mesh copy = m;
    Chart_map chart = copy.add_property_map<face_descriptor, std::size_t>("f:chart", unset).first;
    const auto r = MP::segment_into_charts(copy, chart, np);
    BOOST_TEST(r.status() == expected, r.message());
    BOOST_TEST(!bool(r));
    BOOST_TEST(r.number_of_charts == 0u);
    std::size_t written = 0;
    for(auto f : copy.faces()) written += get(chart, f) != unset;
    BOOST_TEST(written == 0u);
  };
  const auto none = CGAL::parameters::default_values();
  refused(Mesh(), MP::Status::Empty_mesh, none);
  refused(read_mesh(data_file("cube_quad.off")), MP::Status::Not_triangle_mesh, none);

  Mesh nan = make_grid_cube(2);
  nan.point(*nan.vertices().begin()) = Point_3(std::numeric_limits<double>::quiet_NaN(), 0, 0);
  refused(nan, MP::Status::Non_finite_coordinates, none);

  Mesh bowtie; // two triangles that share a vertex only
  const auto c = bowtie.add_vertex(Point_3(0, 0, 0));
  bowtie.add_face(c, bowtie.add_vertex(Point_3(1, 0, 0)), bowtie.add_vertex(Point_3(1, 1, 0)));
  bowtie.add_face(c, bowtie.add_vertex(Point_3(-1, 0, 0)), bowtie.add_vertex(Point_3(-1, -1, 0)));
  refused(bowtie, MP::Status::Non_manifold_vertex, none);

  const Mesh cube = make_grid_cube(2);
  refused(cube, MP::Status::Invalid_option, MP::parameters::number_of_charts(0));
  refused(cube, MP::Status::Invalid_option, MP::parameters::maximum_fitting_error(1.5));
  refused(cube, MP::Status::Invalid_option, MP::parameters::maximum_fitting_error(0.));
}

BOOST_AUTO_TEST_CASE(a_zero_area_face_is_one_chart)
{
  const Mesh m = read_mesh(data_file("zero_area_face.obj"));
  BOOST_TEST_REQUIRE(num_faces(m) == 1u);
  const auto r = check_segmentation(m, "zero_area_face.obj");
  BOOST_TEST(r.number_of_charts == 1u);
}

BOOST_AUTO_TEST_CASE(the_input_mesh_is_not_modified)
{
  Mesh m = read_mesh(data_file("eight.off"));
  const Mesh before = m;
  const auto face_properties = m.properties<face_descriptor>();
  const auto vertex_properties = m.properties<vertex_descriptor>();
  auto chart = get(CGAL::dynamic_face_property_t<std::size_t>(), m);
  const auto r = MP::segment_into_charts(m, chart, MP::parameters::number_of_charts(5).minimum_chart_size(10));
  BOOST_TEST_REQUIRE(bool(r), r.message());
  BOOST_TEST(m.number_of_vertices() == before.number_of_vertices());
  BOOST_TEST(m.number_of_faces() == before.number_of_faces());
  BOOST_TEST(m.number_of_halfedges() == before.number_of_halfedges());
  std::size_t moved = 0;
  for(auto v : m.vertices()) moved += m.point(v) != before.point(v);
  BOOST_TEST(moved == 0u);
  std::size_t rewired = 0;
  for(auto h : m.halfedges()) rewired += m.next(h) != before.next(h) || m.target(h) != before.target(h);
  BOOST_TEST(rewired == 0u);
  // the dynamic property of the chart map aside, no property was added or left behind
  BOOST_TEST(m.properties<vertex_descriptor>() == vertex_properties);
  BOOST_TEST(m.properties<face_descriptor>().size() == face_properties.size() + 1);
}

BOOST_AUTO_TEST_SUITE_END()
