// Border maps: shapes, distributions, corners and their statuses (course §3.4).
#include "test_utils.h"

#include <CGAL/Mesh_parameterization/fixed_border.h>

#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace MP = CGAL::Mesh_parameterization;
using namespace mp_test;

namespace {

struct Border_fixture
{
  Mesh mesh = read_mesh(data_file("nefertiti.off"));
  Mesh::Property_map<vertex_descriptor, Point_2> uv =
    mesh.add_property_map<vertex_descriptor, Point_2>("v:uv", Point_2(7, 7)).first;
  Mesh::Halfedge_index hb = MP::longest_border_halfedge(mesh, mesh.points());
  std::vector<vertex_descriptor> loop = MP::border_loop_vertices(hb, mesh);

  double length(vertex_descriptor a, vertex_descriptor b) const
  {
    return std::sqrt(CGAL::squared_distance(mesh.point(a), mesh.point(b)));
  }
  double signed_area() const
  {
    double a = 0;
    for(std::size_t i = 0; i < loop.size(); ++i) {
      const Point_2& p = uv[loop[i]];
      const Point_2& q = uv[loop[(i + 1) % loop.size()]];
      a += p.x() * q.y() - p.y() * q.x();
    }
    return a / 2;
  }
};

} // namespace

BOOST_FIXTURE_TEST_SUITE(border_maps, Border_fixture)

BOOST_AUTO_TEST_CASE(border_loops_are_found)
{
  BOOST_TEST(MP::border_loops(mesh).size() == 1u);
  BOOST_TEST(loop.size() > 20u);
  BOOST_TEST(MP::border_loop_length(hb, mesh, mesh.points()) > 0);
}

BOOST_AUTO_TEST_CASE(circle_border_is_counterclockwise_chord_length)
{
  BOOST_REQUIRE(MP::map_border(mesh, uv));
  double total = 0;
  for(std::size_t i = 0; i < loop.size(); ++i) total += length(loop[i], loop[(i + 1) % loop.size()]);
  for(std::size_t i = 0; i < loop.size(); ++i) {
    const Point_2& p = uv[loop[i]];
    const Point_2& q = uv[loop[(i + 1) % loop.size()]];
    BOOST_TEST(std::hypot(p.x(), p.y()) == 1., boost::test_tools::tolerance(1e-12));
    // the angle between consecutive border vertices is proportional to the edge length
    const double angle = std::atan2(p.x() * q.y() - p.y() * q.x(), p.x() * q.x() + p.y() * q.y());
    BOOST_TEST(angle == 2 * M_PI * length(loop[i], loop[(i + 1) % loop.size()]) / total,
               boost::test_tools::tolerance(1e-9));
  }
  BOOST_TEST(signed_area() > 3.0);
  // vertices that are not on the border are untouched
  std::size_t untouched = 0;
  for(auto v : mesh.vertices()) untouched += (uv[v] == Point_2(7, 7));
  BOOST_TEST(untouched == mesh.number_of_vertices() - loop.size());
}

BOOST_AUTO_TEST_CASE(uniform_distribution_spaces_vertices_equally)
{
  BOOST_REQUIRE(MP::map_border(mesh, uv, MP::parameters::border_distribution(MP::Uniform_distribution{})));
  const double step = 2 * std::sin(M_PI / double(loop.size()));
  for(std::size_t i = 0; i < loop.size(); ++i)
    BOOST_TEST(std::sqrt(CGAL::squared_distance(uv[loop[i]], uv[loop[(i + 1) % loop.size()]])) == step,
               boost::test_tools::tolerance(1e-9));
}

BOOST_AUTO_TEST_CASE(centripetal_distribution_follows_square_roots)
{
  BOOST_REQUIRE(MP::map_border(mesh, uv, MP::parameters::border_distribution(MP::Centripetal_distribution{})));
  double total = 0;
  for(std::size_t i = 0; i < loop.size(); ++i) total += std::sqrt(length(loop[i], loop[(i + 1) % loop.size()]));
  const Point_2& p = uv[loop[0]];
  const Point_2& q = uv[loop[1]];
  const double angle = std::atan2(p.x() * q.y() - p.y() * q.x(), p.x() * q.x() + p.y() * q.y());
  BOOST_TEST(angle == 2 * M_PI * std::sqrt(length(loop[0], loop[1])) / total,
             boost::test_tools::tolerance(1e-9));
}

BOOST_AUTO_TEST_CASE(square_border_puts_four_vertices_on_corners)
{
  BOOST_REQUIRE(MP::map_border(mesh, uv, MP::parameters::border_shape(MP::Square_border{})));
  int corners = 0;
  for(auto v : loop) {
    const Point_2& p = uv[v];
    BOOST_TEST((p.x() == 0 || p.x() == 1 || p.y() == 0 || p.y() == 1));
    BOOST_TEST((p.x() >= 0 && p.x() <= 1 && p.y() >= 0 && p.y() <= 1));
    corners += ((p.x() == 0 || p.x() == 1) && (p.y() == 0 || p.y() == 1));
  }
  BOOST_TEST(corners == 4);
  BOOST_TEST(signed_area() == 1., boost::test_tools::tolerance(1e-12));
}

BOOST_AUTO_TEST_CASE(square_border_honours_given_corners)
{
  const std::size_t n = loop.size();
  const std::array<vertex_descriptor, 4> c{loop[3], loop[n / 3], loop[n / 2], loop[n - 2]};
  BOOST_REQUIRE(MP::map_border(mesh, uv, MP::parameters::border_shape(MP::Square_border{}).corners(c)));
  BOOST_TEST(uv[c[0]] == Point_2(0, 0));
  BOOST_TEST(uv[c[1]] == Point_2(1, 0));
  BOOST_TEST(uv[c[2]] == Point_2(1, 1));
  BOOST_TEST(uv[c[3]] == Point_2(0, 1));
  // corners out of border order, repeated, not on the border, or too few are refused
  const std::array<vertex_descriptor, 4> swapped{c[1], c[0], c[2], c[3]};
  BOOST_TEST(MP::map_border(mesh, uv, MP::parameters::border_shape(MP::Square_border{}).corners(swapped)).status() ==
             MP::Status::Invalid_option);
  const std::array<vertex_descriptor, 4> repeated{c[0], c[0], c[2], c[3]};
  BOOST_TEST(MP::map_border(mesh, uv, MP::parameters::border_shape(MP::Square_border{}).corners(repeated)).status() ==
             MP::Status::Invalid_option);
  vertex_descriptor inner;
  for(auto v : mesh.vertices())
    if(!mesh.is_border(v)) inner = v;
  const std::array<vertex_descriptor, 4> off{c[0], c[1], inner, c[3]};
  BOOST_TEST(MP::map_border(mesh, uv, MP::parameters::border_shape(MP::Square_border{}).corners(off)).status() ==
             MP::Status::Invalid_option);
  const std::array<vertex_descriptor, 3> three{c[0], c[1], c[2]};
  BOOST_TEST(MP::map_border(mesh, uv, MP::parameters::border_shape(MP::Square_border{}).corners(three)).status() ==
             MP::Status::Invalid_option);
}

BOOST_AUTO_TEST_CASE(rectangle_border_has_its_aspect_ratio_and_four_corners)
{
  const double a = 2.5;
  BOOST_REQUIRE(MP::map_border(mesh, uv, MP::parameters::border_shape(MP::Rectangle_border{a})));
  int corners = 0;
  double xmax = 0, ymax = 0;
  for(auto v : loop) {
    const Point_2& p = uv[v];
    BOOST_TEST((p.x() == 0 || p.x() == a || p.y() == 0 || p.y() == 1));
    BOOST_TEST((p.x() >= 0 && p.x() <= a && p.y() >= 0 && p.y() <= 1));
    corners += ((p.x() == 0 || p.x() == a) && (p.y() == 0 || p.y() == 1));
    xmax = std::max(xmax, p.x()), ymax = std::max(ymax, p.y());
  }
  BOOST_TEST(corners == 4);
  BOOST_TEST(xmax == a);
  BOOST_TEST(ymax == 1.);
  BOOST_TEST(signed_area() == a, boost::test_tools::tolerance(1e-12));
  // the default corners are at the fractions of the rectangle's perimeter: with the chord
  // length distribution, each side takes about its share of the border's length
  double total = 0, bottom = 0;
  for(std::size_t i = 0; i < loop.size(); ++i) {
    const double l = length(loop[i], loop[(i + 1) % loop.size()]);
    total += l;
    if(uv[loop[i]].y() == 0 && uv[loop[(i + 1) % loop.size()]].y() == 0) bottom += l;
  }
  BOOST_TEST(std::abs(bottom / total - a / (2 * a + 2)) < 0.05);
  // aspect 1 is the square, corners given are honoured
  auto square = mesh.add_property_map<vertex_descriptor, Point_2>("v:square", Point_2(7, 7)).first;
  BOOST_REQUIRE(MP::map_border(mesh, uv, MP::parameters::border_shape(MP::Rectangle_border{1.})));
  BOOST_REQUIRE(MP::map_border(mesh, square, MP::parameters::border_shape(MP::Square_border{})));
  for(auto v : loop) BOOST_TEST(uv[v] == square[v]);
  const std::size_t n = loop.size();
  const std::array<vertex_descriptor, 4> c{loop[3], loop[n / 3], loop[n / 2], loop[n - 2]};
  BOOST_REQUIRE(MP::map_border(mesh, uv, MP::parameters::border_shape(MP::Rectangle_border{0.5}).corners(c)));
  BOOST_TEST(uv[c[0]] == Point_2(0, 0));
  BOOST_TEST(uv[c[1]] == Point_2(0.5, 0));
  BOOST_TEST(uv[c[2]] == Point_2(0.5, 1));
  BOOST_TEST(uv[c[3]] == Point_2(0, 1));
  // an aspect that is not positive and finite is refused
  for(double bad : {0., -1., std::numeric_limits<double>::infinity(), std::numeric_limits<double>::quiet_NaN()})
    BOOST_TEST(MP::map_border(mesh, uv, MP::parameters::border_shape(MP::Rectangle_border{bad})).status() ==
                 MP::Status::Invalid_option, bad);
  // and the barycentric map onto it is a bijection, as onto the square
  BOOST_TEST(MP::barycentric_map(mesh, uv, MP::parameters::border_shape(MP::Rectangle_border{a})).is_bijective());
}

BOOST_AUTO_TEST_CASE(convex_polygon_border_accepts_either_orientation)
{
  const std::vector<std::array<double, 2>> hexagon{{{2, 0}}, {{1, 1.7}}, {{-1, 1.7}}, {{-2, 0}}, {{-1, -1.7}}, {{1, -1.7}}};
  BOOST_REQUIRE(MP::map_border(mesh, uv, MP::parameters::border_shape(MP::Convex_polygon_border(hexagon))));
  BOOST_TEST(signed_area() > 0);
  std::vector<std::array<double, 2>> clockwise(hexagon.rbegin(), hexagon.rend());
  BOOST_REQUIRE(MP::map_border(mesh, uv, MP::parameters::border_shape(MP::Convex_polygon_border(clockwise))));
  BOOST_TEST(signed_area() > 0);
  // a polygon given as CGAL points
  const std::vector<Point_2> triangle{{0, 0}, {1, 0}, {0, 1}};
  BOOST_REQUIRE(MP::map_border(mesh, uv, MP::parameters::border_shape(MP::Convex_polygon_border(triangle))));
  BOOST_TEST(signed_area() == 0.5, boost::test_tools::tolerance(1e-12));
}

BOOST_AUTO_TEST_CASE(non_convex_polygon_is_refused)
{
  const std::vector<std::array<double, 2>> dart{{{0, 0}}, {{2, 1}}, {{0, 2}}, {{0.5, 1}}};
  BOOST_TEST(MP::map_border(mesh, uv, MP::parameters::border_shape(MP::Convex_polygon_border(dart))).status() ==
             MP::Status::Non_convex_polygon);
  // collinear corners are not strictly convex
  const std::vector<std::array<double, 2>> flat{{{0, 0}}, {{1, 0}}, {{2, 0}}, {{1, 1}}};
  BOOST_TEST(MP::map_border(mesh, uv, MP::parameters::border_shape(MP::Convex_polygon_border(flat))).status() ==
             MP::Status::Non_convex_polygon);
  // a pentagram: every turn is a left turn, but it winds twice
  std::vector<std::array<double, 2>> star;
  for(int k = 0; k < 5; ++k) star.push_back({{std::cos(4 * M_PI * k / 5), std::sin(4 * M_PI * k / 5)}});
  BOOST_TEST(MP::map_border(mesh, uv, MP::parameters::border_shape(MP::Convex_polygon_border(star))).status() ==
             MP::Status::Non_convex_polygon);
}

BOOST_AUTO_TEST_CASE(projected_border_of_a_planar_disk_is_isometric)
{
  const Mesh disk = make_planar_disk(6, 1.0);
  auto disk_uv = get(CGAL::dynamic_vertex_property_t<Point_2>(), disk);
  BOOST_REQUIRE(MP::map_border(disk, disk_uv, MP::parameters::border_shape(MP::Projected_border{})));
  for(auto h : disk.halfedges()) {
    if(!disk.is_border(h)) continue;
    const double d3 = std::sqrt(CGAL::squared_distance(disk.point(disk.source(h)), disk.point(disk.target(h))));
    const double d2 = std::sqrt(CGAL::squared_distance(get(disk_uv, disk.source(h)), get(disk_uv, disk.target(h))));
    BOOST_TEST(d2 == d3, boost::test_tools::tolerance(1e-12));
  }
}

BOOST_AUTO_TEST_CASE(projected_border_that_overlaps_itself_is_refused)
{
  // a strip wound one and a half times around the z axis, rising slowly: its border projects
  // onto the plane as a curve that crosses itself
  Mesh helix;
  const int n = 60;
  std::vector<vertex_descriptor> in, out;
  for(int i = 0; i <= n; ++i) {
    const double a = 3 * M_PI * i / n;
    in.push_back(helix.add_vertex(Point_3(std::cos(a), std::sin(a), 0.05 * a)));
    out.push_back(helix.add_vertex(Point_3(2 * std::cos(a), 2 * std::sin(a), 0.05 * a)));
  }
  for(int i = 0; i < n; ++i) {
    helix.add_face(in[i], out[i], out[i + 1]);
    helix.add_face(in[i], out[i + 1], in[i + 1]);
  }
  auto huv = get(CGAL::dynamic_vertex_property_t<Point_2>(), helix);
  BOOST_TEST(MP::map_border(helix, huv, MP::parameters::border_shape(MP::Projected_border{})).status() ==
             MP::Status::Border_not_simple);
  BOOST_TEST(MP::barycentric_map(helix, huv, MP::parameters::border_shape(MP::Projected_border{})).status() ==
             MP::Status::Border_not_simple);
  // with a circle border the same strip is fine
  BOOST_TEST(bool(MP::barycentric_map(helix, huv)));
}

BOOST_AUTO_TEST_CASE(a_polygon_needs_as_many_border_vertices_as_corners)
{
  Mesh tri;
  tri.add_face(tri.add_vertex(Point_3(0, 0, 0)), tri.add_vertex(Point_3(1, 0, 0)), tri.add_vertex(Point_3(0, 1, 0)));
  auto tuv = get(CGAL::dynamic_vertex_property_t<Point_2>(), tri);
  BOOST_TEST(MP::map_border(tri, tuv, MP::parameters::border_shape(MP::Square_border{})).status() ==
             MP::Status::Too_few_border_vertices);
  BOOST_TEST(bool(MP::map_border(tri, tuv)));
  // a single triangle has no interior vertex: the barycentric map is just the border map
  const MP::Result r = MP::barycentric_map(tri, tuv);
  BOOST_TEST(bool(r));
  BOOST_TEST(r.unknowns == 0u);
  BOOST_TEST(r.validity->flipped_faces == 0u);
}

BOOST_AUTO_TEST_CASE(border_halfedge_must_be_on_the_border)
{
  Mesh::Halfedge_index inner;
  for(auto h : mesh.halfedges())
    if(!mesh.is_border(mesh.edge(h))) inner = h;
  BOOST_TEST(MP::map_border(mesh, uv, MP::parameters::border_halfedge(inner)).status() == MP::Status::Invalid_option);
  BOOST_TEST(MP::barycentric_map(mesh, uv, MP::parameters::border_halfedge(inner)).status() == MP::Status::Invalid_option);
  // either halfedge of a border edge selects the loop
  BOOST_TEST(bool(MP::map_border(mesh, uv, MP::parameters::border_halfedge(mesh.opposite(hb)))));
}

BOOST_AUTO_TEST_SUITE_END()
