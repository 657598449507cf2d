// The base complex of MAPS (Lee et al. 1998, course §8.2): on a generated sphere and on the
// meshes of data/ (closed, open, several borders, genus above 0) every vertex lies in a base
// face with barycentric coordinates in [0, 1] summing to 1, the base vertices are input
// vertices mapped to themselves, and the point on the base mesh stays near its vertex; the
// shared closed meshes as extra cases (skipped by name without them); the bad inputs.
#include "analytic_meshes.h"

#include <CGAL/Mesh_parameterization/base_complex/maps_base_complex.h>

#include <CGAL/Polyhedron_3.h>
#include <CGAL/boost/graph/graph_traits_Polyhedron_3.h>
#include <boost/property_map/property_map.hpp>

#include <boost/test/unit_test.hpp>

#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace MP = CGAL::Mesh_parameterization;

namespace {

using namespace mp_test;
using Location_map = Mesh::Property_map<vertex_descriptor, MP::Base_location<Mesh>>;

Location_map fresh_location_map(Mesh& m)
{
  return m.add_property_map<vertex_descriptor, MP::Base_location<Mesh>>("v:base_location").first;
}

std::array<double, 3> xyz(const Point_3& p) { return {p.x(), p.y(), p.z()}; }

// The point of the base mesh at a location.
Point_3 point_on_base(const Mesh& base, const MP::Base_location<Mesh>& loc)
{
  auto h = halfedge(loc.first, base);
  const Point_3 a = base.point(source(h, base)), b = base.point(target(h, base)), c = base.point(target(next(h, base), base));
  const auto& w = loc.second;
  return Point_3(w[0] * a.x() + w[1] * b.x() + w[2] * c.x(), w[0] * a.y() + w[1] * b.y() + w[2] * c.y(),
                 w[0] * a.z() + w[1] * b.z() + w[2] * c.z());
}

double bbox_diagonal(const Mesh& m)
{
  CGAL::Bbox_3 box;
  for(auto v : vertices(m)) box += m.point(v).bbox();
  return std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin()) +
                   CGAL::square(box.zmax() - box.zmin()));
}

// Every base vertex is an input vertex (the same point) whose location is its own corner, with
// coordinate 1 there (and 0 at the two others).
boost::test_tools::assertion_result base_vertices_map_to_themselves(const Mesh& m, const Mesh& base, const Location_map& loc)
{
  std::multimap<std::array<double, 3>, vertex_descriptor> at; // a mesh may repeat a position
  for(auto v : vertices(m)) at.emplace(xyz(m.point(v)), v);
  boost::test_tools::assertion_result ok(true);
  for(auto b : vertices(base)) {
    const auto [first, last] = at.equal_range(xyz(base.point(b)));
    bool self = false;
    for(auto it = first; it != last && !self; ++it) {
      const auto& [f, w] = loc[it->second];
      auto h = halfedge(f, base);
      for(int i = 0; i < 3; ++i, h = next(h, base))
        if(source(h, base) == b && w[std::size_t(i)] == 1 && w[std::size_t((i + 1) % 3)] == 0 &&
           w[std::size_t((i + 2) % 3)] == 0)
          self = true;
    }
    if(!self) {
      ok = false;
      ok.message() << "base vertex " << b << " is no input vertex located at its own corner";
      return ok;
    }
  }
  return ok;
}

// The largest distance from a vertex to its point on the base mesh, relative to the diagonal.
double largest_offset(const Mesh& m, const Mesh& base, const Location_map& loc)
{
  double largest = 0;
  for(auto v : vertices(m))
    largest = std::max(largest, std::sqrt(CGAL::squared_distance(m.point(v), point_on_base(base, loc[v]))));
  return largest / bbox_diagonal(m);
}

// A base complex of m with n base vertices, judged: a success with n vertices (or, when
// `may_stop_early`, a documented stop above n), every vertex located, base vertices fixed.
MP::Base_complex_result judged_base_complex(Mesh& m, std::size_t n, const std::string& name,
                                            bool may_stop_early = false, double* offset = nullptr)
{
  Mesh base;
  Location_map loc = fresh_location_map(m);
  const MP::Base_complex_result r = MP::maps_base_complex(m, n, base, loc);
  if(may_stop_early && r.status() == MP::Status::Not_converged)
    BOOST_TEST(r.base_vertices > n, name);
  else {
    BOOST_TEST(r.status() == MP::Status::Success, name << ": " << r.outcome);
    BOOST_TEST(r.base_vertices == n, name);
  }
  BOOST_TEST(num_vertices(base) == r.base_vertices, name);
  BOOST_TEST(num_faces(base) == r.base_faces, name);
  BOOST_TEST(r.collapses == r.input_vertices - r.base_vertices, name);
  BOOST_TEST(CGAL::is_valid_polygon_mesh(base), name);
  BOOST_TEST(CGAL::is_triangle_mesh(base), name);
  const MP::Base_location_check c = MP::check_base_locations(m, base, loc);
  BOOST_TEST(c.checked_vertices == num_vertices(m), name);
  BOOST_TEST(c.is_valid(), name << ": " << c.without_face << " without face, " << c.coordinates_out_of_range
                                << " out of [0, 1], " << c.sums_off << " sums off");
  BOOST_TEST(c.largest_sum_error <= 1e-12, name);
  BOOST_TEST(r.largest_excursion <= 1e-12, name); // only rounding is clamped
  BOOST_TEST(base_vertices_map_to_themselves(m, base, loc), name);
  const double off = largest_offset(m, base, loc);
  if(offset) *offset = off;
  BOOST_TEST_MESSAGE(name << ": " << r.input_vertices << " -> " << r.base_vertices << " base vertices, "
                          << r.clamped_locations << " clamped, largest excursion " << r.largest_excursion
                          << ", largest offset " << off << " of the diagonal, " << r.rejected_collapses
                          << " collapses refused, " << r.total_time() << " s");
  return r;
}

// Runs the unwrap tool with `args`; its exit code and stderr.
std::pair<int, std::string> unwrap(const std::string& args)
{
  const std::filesystem::path err = std::filesystem::path(MP_TEST_OUTPUT_DIR) / "base_complex_tool.err";
  std::filesystem::create_directories(MP_TEST_OUTPUT_DIR);
  const int status = std::system(("\"" MP_UNWRAP_TOOL "\" " + args + " 2>\"" + err.string() + "\" </dev/null").c_str());
  std::ifstream in(err);
  std::stringstream ss;
  ss << in.rdbuf();
  BOOST_TEST_MESSAGE("unwrap " << args << " -> " << status << "; " << ss.str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, ss.str()};
}

} // namespace

BOOST_AUTO_TEST_SUITE(base_complex)

BOOST_AUTO_TEST_CASE(icosphere_vertices_land_in_base_faces_near_themselves)
{
  Mesh m = icosphere(3); // 642 vertices on the unit sphere
  for(const std::size_t n : {std::size_t(4), std::size_t(12), std::size_t(100)}) {
    double offset = 0;
    const MP::Base_complex_result r = judged_base_complex(m, n, "icosphere to " + std::to_string(n), false, &offset);
    BOOST_TEST(r.base_faces == 2 * n - 4); // a sphere: F = 2V - 4
    // measured: 0.26, 0.12, 0.021 of the diagonal (the base of 4 vertices is a tetrahedron)
    BOOST_TEST(offset < (n == 4 ? 0.35 : n == 12 ? 0.18 : 0.04), n);
  }
}

BOOST_AUTO_TEST_CASE(all_vertices_are_base_vertices_when_none_is_removed)
{
  Mesh m = icosphere(1);
  Mesh base;
  Location_map loc = fresh_location_map(m);
  const MP::Base_complex_result r = MP::maps_base_complex(m, num_vertices(m), base, loc);
  BOOST_TEST(r.status() == MP::Status::Success, r.outcome);
  BOOST_TEST(r.collapses == 0u);
  BOOST_TEST(num_faces(base) == num_faces(m));
  BOOST_TEST(base_vertices_map_to_themselves(m, base, loc));
  BOOST_TEST(largest_offset(m, base, loc) == 0);
}

BOOST_AUTO_TEST_CASE(isolated_vertices_get_the_null_face)
{
  Mesh m = icosphere(2); // 162 vertices
  const auto lone = m.add_vertex(Point_3(5, 5, 5));
  Mesh base;
  Location_map loc = fresh_location_map(m);
  const MP::Base_complex_result r = MP::maps_base_complex(m, 20, base, loc);
  BOOST_TEST(r.status() == MP::Status::Success, r.outcome);
  BOOST_TEST(r.input_vertices == 162u);
  BOOST_TEST((loc[lone].first == Mesh::null_face()));
  const MP::Base_location_check c = MP::check_base_locations(m, base, loc);
  BOOST_TEST(c.checked_vertices == 162u);
  BOOST_TEST(c.is_valid());
  BOOST_TEST(MP::maps_base_complex(m, 163, base, loc).status() == MP::Status::Invalid_option);
}

BOOST_AUTO_TEST_CASE(meshes_of_data_closed_open_and_of_higher_genus)
{
  struct Case
  {
    const char* file;
    std::size_t n;
  };
  for(const Case& c : {Case{"cow.off", 4}, Case{"cow.off", 200}, Case{"blob.off", 10}, Case{"nefertiti.off", 40},
                       Case{"mushroom.off", 50}, Case{"head_3_borders.off", 60}, Case{"lion.off", 100},
                       Case{"double-torus-example.off", 30}, Case{"eight.off", 40}, Case{"torus.obj", 20}}) {
    Mesh m = read_mesh(data_file(c.file));
    BOOST_TEST_REQUIRE(num_faces(m) > 0u, c.file);
    judged_base_complex(m, c.n, std::string(c.file) + " to " + std::to_string(c.n));
  }
}

BOOST_AUTO_TEST_CASE(simplification_that_cannot_reach_the_count_says_so_and_stays_valid)
{
  // a torus has at least 7 vertices; a mesh with 106 holes keeps its border vertices
  for(const auto& [file, n] : {std::pair<const char*, std::size_t>{"torus.obj", 4}, {"elephant-with-holes.off", 100}}) {
    Mesh m = read_mesh(data_file(file));
    const MP::Base_complex_result r = judged_base_complex(m, n, file, true);
    BOOST_TEST(r.status() == MP::Status::Not_converged, file << ": " << r.outcome);
    BOOST_TEST(r.message().find("stopped at") != std::string::npos, r.message());
  }
}

BOOST_AUTO_TEST_CASE(input_mesh_is_not_modified)
{
  Mesh m = read_mesh(data_file("cow.off"));
  const Mesh copy = m;
  Mesh base;
  Location_map loc = fresh_location_map(m);
  BOOST_TEST_REQUIRE(bool(MP::maps_base_complex(m, 50, base, loc)));
  BOOST_TEST(num_vertices(m) == num_vertices(copy));
  BOOST_TEST(num_faces(m) == num_faces(copy));
  bool same = true;
  for(auto v : vertices(m)) same = same && m.point(v) == copy.point(v);
  BOOST_TEST(same);
  // a second call on a used base mesh replaces it
  BOOST_TEST_REQUIRE(bool(MP::maps_base_complex(m, 30, base, loc)));
  BOOST_TEST(num_vertices(base) == 30u);
  BOOST_TEST(MP::check_base_locations(m, base, loc).is_valid());
}

BOOST_AUTO_TEST_CASE(judge_finds_bad_locations)
{
  Mesh m = read_mesh(data_file("blob.off"));
  Mesh base;
  Location_map loc = fresh_location_map(m);
  BOOST_TEST_REQUIRE(bool(MP::maps_base_complex(m, 10, base, loc)));
  const auto v0 = *vertices(m).begin(), v1 = *std::next(vertices(m).begin()), v2 = *std::next(vertices(m).begin(), 2);
  put(loc, v0, MP::Base_location<Mesh>(Mesh::null_face(), {1, 0, 0}));
  put(loc, v1, MP::Base_location<Mesh>(*faces(base).begin(), {1.5, -0.5, 0}));
  put(loc, v2, MP::Base_location<Mesh>(*faces(base).begin(), {0.5, 0.2, 0.2}));
  const MP::Base_location_check c = MP::check_base_locations(m, base, loc);
  BOOST_TEST(!c.is_valid());
  BOOST_TEST(c.without_face == 1u);
  BOOST_TEST(c.coordinates_out_of_range == 1u);
  BOOST_TEST(c.sums_off == 1u);
  BOOST_TEST(std::abs(c.largest_sum_error - 0.1) < 1e-12);
}

BOOST_AUTO_TEST_CASE(bad_inputs_get_a_clear_status)
{
  Mesh base;
  auto status = [&](Mesh& m, std::size_t n) {
    Location_map loc = fresh_location_map(m);
    const MP::Base_complex_result r = MP::maps_base_complex(m, n, base, loc);
    BOOST_TEST(!r.message().empty());
    return r.status();
  };
  Mesh empty;
  BOOST_TEST(status(empty, 4) == MP::Status::Empty_mesh);
  Mesh quads = read_mesh(data_file("cube_quad.off"));
  BOOST_TEST(status(quads, 4) == MP::Status::Not_triangle_mesh);
  Mesh pinched; // two triangles that share only a vertex
  {
    const auto c = pinched.add_vertex(Point_3(0, 0, 0));
    const auto a = pinched.add_vertex(Point_3(1, 0, 0)), b = pinched.add_vertex(Point_3(1, 1, 0));
    const auto d = pinched.add_vertex(Point_3(-1, 0, 0)), e = pinched.add_vertex(Point_3(-1, -1, 0));
    pinched.add_face(c, a, b);
    pinched.add_face(c, d, e);
  }
  BOOST_TEST(status(pinched, 4) == MP::Status::Non_manifold_vertex);
  Mesh nan = icosphere(1);
  nan.point(Mesh::Vertex_index(3)) = Point_3(std::numeric_limits<double>::quiet_NaN(), 0, 0);
  BOOST_TEST(status(nan, 10) == MP::Status::Non_finite_coordinates);
  Mesh sphere = icosphere(1); // 42 vertices
  BOOST_TEST(status(sphere, 3) == MP::Status::Invalid_option);
  BOOST_TEST(status(sphere, 0) == MP::Status::Invalid_option);
  BOOST_TEST(status(sphere, 43) == MP::Status::Invalid_option);
  BOOST_TEST(status(sphere, 42) == MP::Status::Success);
  Mesh two = icosphere(0);
  {
    Mesh other = icosphere(0);
    for(auto v : vertices(other)) other.point(v) = other.point(v) + Kernel::Vector_3(5, 0, 0);
    CGAL::copy_face_graph(other, two);
  }
  BOOST_TEST(status(two, 12) == MP::Status::Several_components);
}

// unwrap --base-complex: the base mesh read back, a line of locations per input vertex naming a
// face of it and its corners, coordinates in [0, 1] summing to 1, base vertices at their corner.
BOOST_AUTO_TEST_CASE(tool_writes_the_base_mesh_and_the_locations)
{
  const std::filesystem::path dir = std::filesystem::path(MP_TEST_OUTPUT_DIR) / "base_complex_tool";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const std::string base_path = (dir / "base.obj").string();
  const auto [code, err] = unwrap("--base-complex 50 -o \"" + base_path + "\" \"" + data_file("cow.off") + "\"");
  BOOST_TEST_REQUIRE(code == 0, err);
  BOOST_TEST(err.find("base complex of 50 vertices") != std::string::npos, err);
  Mesh input = read_mesh(data_file("cow.off")), base;
  BOOST_TEST_REQUIRE(CGAL::IO::read_polygon_mesh(base_path, base));
  BOOST_TEST(num_vertices(base) == 50u);
  std::ifstream in(dir / "base_locations.txt");
  BOOST_TEST_REQUIRE(bool(in));
  std::vector<std::array<double, 7>> lines;
  for(std::string line; std::getline(in, line);) {
    if(line.empty() || line[0] == '#') continue;
    std::istringstream is(line);
    std::array<double, 7> x{};
    for(double& d : x) is >> d;
    BOOST_TEST_REQUIRE(!is.fail(), line);
    lines.push_back(x);
  }
  BOOST_TEST_REQUIRE(lines.size() == num_vertices(input));
  std::size_t at_own_corner = 0;
  for(std::size_t i = 0; i < lines.size(); ++i) {
    const auto& x = lines[i];
    BOOST_TEST_REQUIRE(x[0] >= 0);
    BOOST_TEST_REQUIRE(x[0] < double(num_faces(base)));
    std::set<std::size_t> corners, named{std::size_t(x[1]), std::size_t(x[2]), std::size_t(x[3])};
    const Mesh::Face_index f{Mesh::size_type(x[0])};
    for(auto v : CGAL::vertices_around_face(halfedge(f, base), base)) corners.insert(std::size_t(v));
    BOOST_TEST(corners == named, i);
    BOOST_TEST(std::abs(x[4] + x[5] + x[6] - 1) < 1e-12, i);
    for(int k = 4; k < 7; ++k) BOOST_TEST((x[std::size_t(k)] >= 0 && x[std::size_t(k)] <= 1), i);
    for(int k = 1; k < 4; ++k)
      if(x[std::size_t(k + 3)] == 1 && base.point(Mesh::Vertex_index(Mesh::size_type(x[std::size_t(k)]))) ==
                                         input.point(Mesh::Vertex_index(Mesh::size_type(i))))
        ++at_own_corner;
  }
  BOOST_TEST(at_own_corner == 50u); // the base vertices, and they only (the cow repeats no point)

  // bad command lines and inputs
  BOOST_TEST(unwrap("--base-complex 3 -o \"" + base_path + "\" \"" + data_file("cow.off") + "\"").first == 1);
  BOOST_TEST(unwrap("--base-complex 50 \"" + data_file("cow.off") + "\"").first == 1);
  BOOST_TEST(unwrap("--base-complex 50 -o \"" + (dir / "base.svg").string() + "\" \"" + data_file("cow.off") + "\"").first == 1);
  BOOST_TEST(unwrap("--base-complex 50 --method lscm -o \"" + base_path + "\" \"" + data_file("cow.off") + "\"").first == 1);
  BOOST_TEST(unwrap("--locations x.txt \"" + data_file("cow.off") + "\"").first == 1);
  BOOST_TEST(unwrap("--base-complex 4 -o \"" + base_path + "\" \"" + data_file("cube_quad.off") + "\"").first == 3);
  const auto [torus_code, torus_err] = unwrap("--base-complex 4 -q -o \"" + base_path + "\" \"" + data_file("torus.obj") + "\"");
  BOOST_TEST(torus_code == 0);
  BOOST_TEST(torus_err.find("warning") != std::string::npos, torus_err);
}

// Any face graph: a Polyhedron_3 input onto a Polyhedron_3 base mesh, the locations in a
// std::map; the same base vertex count and valid locations as with Surface_mesh.
BOOST_AUTO_TEST_CASE(polyhedron_input_and_base_mesh)
{
  using Polyhedron = CGAL::Polyhedron_3<Kernel>;
  using P_vertex = boost::graph_traits<Polyhedron>::vertex_descriptor;
  Polyhedron p, base;
  CGAL::copy_face_graph(read_mesh(data_file("cow.off")), p);
  std::map<P_vertex, MP::Base_location<Polyhedron>> locations;
  auto loc = boost::make_assoc_property_map(locations);
  const MP::Base_complex_result r = MP::maps_base_complex(p, 60, base, loc);
  BOOST_TEST(r.status() == MP::Status::Success, r.outcome);
  BOOST_TEST(num_vertices(base) == 60u);
  BOOST_TEST(locations.size() == num_vertices(p));
  BOOST_TEST(MP::check_base_locations(p, base, loc).is_valid());
}

// The closed meshes of the shared set (MANIFEST.md): genus 0 down to a tetrahedron, higher genus
// to 100 base vertices.
BOOST_AUTO_TEST_CASE(shared_closed_meshes_land_in_base_faces, *boost::unit_test::precondition(shared_set_present{}))
{
  for(const std::string name : {"bunny.off", "spot.obj", "bear.off"}) {
    Mesh m = read_mesh(shared_file(name));
    BOOST_TEST_REQUIRE(num_faces(m) > 0u, name);
    const MP::Base_complex_result r = judged_base_complex(m, 4, name);
    BOOST_TEST(r.base_faces == 4u, name);
  }
  for(const std::string name : {"torus.obj", "eight.off", "double-torus-example.off", "fertility.off", "camel_69k.off", "kitten.obj"}) {
    Mesh m = read_mesh(shared_file(name));
    BOOST_TEST_REQUIRE(num_faces(m) > 0u, name);
    judged_base_complex(m, 100, name);
  }
}

BOOST_AUTO_TEST_SUITE_END()
