// Every bad-input class gets its own status, before any solve, and the input is never modified.
#include "test_utils.h"

#include <CGAL/Mesh_parameterization/IO/read_mesh.h>
#include <CGAL/Mesh_parameterization/fixed_border.h>

#include <boost/test/unit_test.hpp>

#include <limits>

namespace MP = CGAL::Mesh_parameterization;
using namespace mp_test;

namespace {

MP::Status fixed_border_status(const Mesh& m)
{
  auto uv = get(CGAL::dynamic_vertex_property_t<Point_2>(), m);
  return MP::barycentric_map(m, uv).status();
}

MP::Status read_status(const std::string& path)
{
  Mesh m;
  return MP::IO::read_mesh(path, m).status();
}

} // namespace

BOOST_AUTO_TEST_SUITE(input_checks)

BOOST_AUTO_TEST_CASE(empty_mesh_is_reported)
{
  Mesh m;
  BOOST_TEST(fixed_border_status(m) == MP::Status::Empty_mesh);
}

BOOST_AUTO_TEST_CASE(quad_faces_are_reported)
{
  const Mesh m = read_mesh(data_file("cube_quad.off"));
  BOOST_REQUIRE(m.number_of_faces() == 6);
  BOOST_TEST(fixed_border_status(m) == MP::Status::Not_triangle_mesh);
}

BOOST_AUTO_TEST_CASE(zero_area_faces_are_reported)
{
  for(const char* name : {"zero_area_face.obj", "degtri_sliding.off"}) {
    const Mesh m = read_mesh(data_file(name));
    BOOST_REQUIRE(m.number_of_faces() > 0);
    BOOST_TEST(fixed_border_status(m) == MP::Status::Degenerate_face, name);
  }
}

BOOST_AUTO_TEST_CASE(non_finite_coordinates_are_reported)
{
  Mesh m = make_planar_grid(3);
  m.point(Mesh::Vertex_index(5)) = Point_3(std::numeric_limits<double>::quiet_NaN(), 0, 0);
  BOOST_TEST(fixed_border_status(m) == MP::Status::Non_finite_coordinates);
  m.point(Mesh::Vertex_index(5)) = Point_3(std::numeric_limits<double>::infinity(), 0, 0);
  BOOST_TEST(fixed_border_status(m) == MP::Status::Non_finite_coordinates);
}

BOOST_AUTO_TEST_CASE(pinched_vertex_is_reported)
{
  // two triangles that share only a vertex
  Mesh m;
  const auto c = m.add_vertex(Point_3(0, 0, 0));
  const auto a = m.add_vertex(Point_3(1, 0, 0)), b = m.add_vertex(Point_3(1, 1, 0));
  const auto d = m.add_vertex(Point_3(-1, 0, 0)), e = m.add_vertex(Point_3(-1, -1, 0));
  BOOST_REQUIRE(m.add_face(c, a, b) != Mesh::null_face());
  BOOST_REQUIRE(m.add_face(c, d, e) != Mesh::null_face());
  BOOST_TEST(fixed_border_status(m) == MP::Status::Non_manifold_vertex);
}

BOOST_AUTO_TEST_CASE(several_components_are_reported)
{
  Mesh m;
  for(double x : {0., 5.}) {
    const auto a = m.add_vertex(Point_3(x, 0, 0)), b = m.add_vertex(Point_3(x + 1, 0, 0)),
               c = m.add_vertex(Point_3(x, 1, 0));
    m.add_face(a, b, c);
  }
  BOOST_TEST(fixed_border_status(m) == MP::Status::Several_components);
}

BOOST_AUTO_TEST_CASE(closed_mesh_is_reported)
{
  const Mesh torus = make_grid(8, 6, [](int, int) { return false; }, true);
  BOOST_REQUIRE(torus.number_of_faces() == 96);
  BOOST_TEST(fixed_border_status(torus) == MP::Status::No_border);
  auto uv = get(CGAL::dynamic_vertex_property_t<Point_2>(), torus);
  BOOST_TEST(MP::map_border(torus, uv).status() == MP::Status::No_border);
}

BOOST_AUTO_TEST_CASE(several_border_loops_are_reported)
{
  const Mesh annulus = make_grid(5, 5, [](int i, int j) { return i == 2 && j == 2; });
  BOOST_TEST(fixed_border_status(annulus) == MP::Status::Several_borders);
}

BOOST_AUTO_TEST_CASE(punctured_torus_is_not_a_disk)
{
  const Mesh t = make_grid(8, 6, [](int i, int j) { return i == 0 && j == 0; }, true);
  BOOST_TEST(fixed_border_status(t) == MP::Status::Not_a_disk);
}

BOOST_AUTO_TEST_CASE(broken_files_get_their_own_status)
{
  BOOST_TEST(read_status(data_file("does_not_exist.off")) == MP::Status::Unreadable_input);
  BOOST_TEST(read_status(data_file("cubes.off")) == MP::Status::Non_manifold_edge);
  BOOST_TEST(read_status(data_file("hourglass_ico.obj")) == MP::Status::Non_manifold_vertex);
  BOOST_TEST(read_status(data_file("moebius.off")) == MP::Status::Not_oriented);
  BOOST_TEST(read_status(data_file("nefertiti.off")) == MP::Status::Success);
  BOOST_TEST(read_status(data_file("triple_vierbein.obj")) == MP::Status::Non_manifold_edge);
  BOOST_TEST(read_status(data_file("blobby-shuffled.off")) == MP::Status::Not_oriented);
  if(shared_meshes_available()) {
    BOOST_TEST(read_status(shared_file("inverted_triangles.obj")) == MP::Status::Not_oriented);
    BOOST_TEST(read_status(shared_file("cow_common3d.obj")) == MP::Status::Non_manifold_vertex);
  }
  // files that read into a mesh but are refused by the methods
  Mesh m;
  BOOST_REQUIRE(MP::IO::read_mesh(data_file("cube_quad.off"), m));
  BOOST_TEST(fixed_border_status(m) == MP::Status::Not_triangle_mesh);
  BOOST_REQUIRE(MP::IO::read_mesh(data_file("zero_area_face.obj"), m));
  BOOST_TEST(fixed_border_status(m) == MP::Status::Degenerate_face);
}

BOOST_AUTO_TEST_CASE(input_mesh_is_not_modified)
{
  const Mesh m = read_mesh(data_file("nefertiti.off"));
  Mesh copy = m;
  auto uv = get(CGAL::dynamic_vertex_property_t<Point_2>(), m);
  BOOST_REQUIRE(MP::barycentric_map(m, uv, MP::parameters::weights(MP::Discrete_harmonic_weights{})));
  BOOST_TEST(m.number_of_vertices() == copy.number_of_vertices());
  BOOST_TEST(m.number_of_faces() == copy.number_of_faces());
  for(auto v : m.vertices()) BOOST_TEST(m.point(v) == copy.point(v));
  for(auto f : m.faces()) BOOST_TEST((m.halfedge(f) == copy.halfedge(f)));
}

BOOST_AUTO_TEST_SUITE_END()
