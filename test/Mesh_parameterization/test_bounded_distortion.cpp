// bounded_distortion_charts() (Sorkine et al. 2002): the guarantee, checked independently of the
// grower on every mesh: every face's distortion max(sigma1, 1/sigma2), recomputed from the written
// corner uv, is at most the bound; every chart, copied into a mesh of its own, is a topological
// disk (check_input_mesh() with Topology_requirement::Disk) whose map the exact judge finds
// bijective (check_uv_validity(), full check); the uv of a vertex agree within each chart. A
// developable patch is one chart; bad input gets its status and nothing is written; the input
// mesh is never modified.
#include "analytic_meshes.h"
#include "test_utils.h"

#include <CGAL/Mesh_parameterization/atlas/internal/chart_pieces.h>
#include <CGAL/Mesh_parameterization/segmentation/bounded_distortion_charts.h>
#include <CGAL/Mesh_parameterization/validity/check_input_mesh.h>
#include <CGAL/Mesh_parameterization/validity/uv_validity.h>

#include <boost/test/unit_test.hpp>

#include <cmath>
#include <limits>
#include <map>
#include <string>
#include <vector>

namespace MP = CGAL::Mesh_parameterization;
using namespace mp_test;

namespace {

using face_descriptor = Mesh::Face_index;
using halfedge_descriptor = Mesh::Halfedge_index;
using Chart_map = Mesh::Property_map<face_descriptor, std::size_t>;
using Corner_uv = Mesh::Property_map<halfedge_descriptor, Point_2>;
constexpr std::size_t unset = std::numeric_limits<std::size_t>::max();

std::array<double, 3> xyz(const Point_3& p) { return {p.x(), p.y(), p.z()}; }
std::array<double, 2> uv2(const Point_2& p) { return {p.x(), p.y()}; }

// Runs bounded_distortion_charts() on a copy of m and checks the guarantee; returns the result.
template <typename NP = CGAL::parameters::Default_named_parameters>
MP::Bounded_distortion_result check_charts(const Mesh& m, const std::string& name,
                                           const NP& np = CGAL::parameters::default_values())
{
  BOOST_TEST_CONTEXT(name)
  {
    Mesh copy = m;
    Chart_map chart = copy.add_property_map<face_descriptor, std::size_t>("f:chart", unset).first;
    Corner_uv uv = copy.add_property_map<halfedge_descriptor, Point_2>("h:uv", Point_2(0, 0)).first;
    const MP::Bounded_distortion_result r = MP::bounded_distortion_charts(copy, chart, uv, np);
    BOOST_TEST(r.status() == MP::Status::Success, r.message());
    // the input is not modified
    bool same_points = copy.number_of_vertices() == m.number_of_vertices();
    for(auto v : m.vertices()) same_points = same_points && copy.point(v) == m.point(v);
    BOOST_TEST(same_points);
    if(!r) return r;
    BOOST_TEST(r.charts.size() == r.number_of_charts);
    BOOST_TEST(r.faces_above_bound == 0u);

    // every face meets the bound (recomputed here from the written uv)
    std::size_t above = 0, total_faces = 0;
    double worst = 0;
    for(auto f : copy.faces()) {
      const auto h0 = copy.halfedge(f), h1 = copy.next(h0), h2 = copy.next(h1);
      BOOST_TEST_REQUIRE(get(chart, f) < r.number_of_charts);
      const MP::Face_jacobian fj =
        MP::face_jacobian(xyz(copy.point(copy.source(h0))), xyz(copy.point(copy.target(h0))), xyz(copy.point(copy.target(h1))),
                          uv2(get(uv, h2)), uv2(get(uv, h0)), uv2(get(uv, h1)));
      const double d = MP::sorkine_distortion(fj);
      worst = std::max(worst, d);
      above += d <= r.bound * (1 + 1e-9) ? 0 : 1;
      ++total_faces;
    }
    BOOST_TEST(above == 0u);
    BOOST_TEST(worst <= r.bound * (1 + 1e-9));
    BOOST_TEST(std::abs(worst - r.worst_distortion) <= 1e-9 * worst);
    std::size_t counted = 0;
    for(const auto& c : r.charts) {
      counted += c.faces;
      BOOST_TEST(c.faces > 0u);
      BOOST_TEST(c.worst_distortion <= r.bound * (1 + 1e-9));
    }
    BOOST_TEST(counted == total_faces);

    // each chart on its own: a disk, mapped bijectively, one uv per vertex
    std::vector<MP::internal::Chart_piece> pieces;
    BOOST_TEST_REQUIRE(MP::internal::copy_into_pieces(
      copy, copy.points(), r.number_of_charts, [&](face_descriptor f) { return get(chart, f); },
      [&](halfedge_descriptor h) { return std::size_t(h); }, pieces));
    std::size_t not_disks = 0, not_bijective = 0, uv_disagreements = 0;
    for(auto& piece : pieces) {
      auto& pm = piece.mesh;
      auto puv = pm.add_property_map<MP::internal::Piece_mesh::Vertex_index, MP::internal::Piece_kernel::Point_2>("v:uv").first;
      std::vector<bool> set(pm.number_of_vertices(), false);
      for(auto h : pm.halfedges()) {
        if(pm.is_border(h)) continue;
        const Point_2 q = get(uv, halfedge_descriptor(piece.corner[std::size_t(h)]));
        const auto v = pm.target(h);
        if(set[std::size_t(v)] && puv[v] != q) ++uv_disagreements;
        puv[v] = q;
        set[std::size_t(v)] = true;
      }
      if(!MP::check_input_mesh(pm, MP::Topology_requirement::Disk, MP::parameters::mollification_factor(0)))
        ++not_disks;
      if(!MP::check_uv_validity(pm, puv).is_bijective()) ++not_bijective;
    }
    BOOST_TEST(not_disks == 0u);
    BOOST_TEST(not_bijective == 0u);
    BOOST_TEST(uv_disagreements == 0u);
    return r;
  }
  return MP::Bounded_distortion_result();
}

} // namespace

BOOST_AUTO_TEST_SUITE(bounded_distortion)

BOOST_AUTO_TEST_CASE(a_developable_patch_is_one_chart)
{
  for(double bound : {1.01, 2.0}) {
    const auto r = check_charts(make_cylinder_patch(24, 10).mesh, "cylinder patch", MP::parameters::stretch_bound(bound));
    BOOST_TEST(r.number_of_charts == 1u);
    BOOST_TEST(r.worst_distortion <= 1 + 1e-6);
    BOOST_TEST(r.seam_length == 0.);
  }
  const auto cone = check_charts(make_cone_patch(12, 20).mesh, "cone patch", MP::parameters::stretch_bound(1.01));
  BOOST_TEST(cone.number_of_charts == 1u);
  BOOST_TEST(cone.worst_distortion <= 1 + 1e-6);
}

BOOST_AUTO_TEST_CASE(a_plane_is_one_chart_and_a_cube_is_cut)
{
  const auto plane = check_charts(make_planar_disk(8), "planar disk", MP::parameters::stretch_bound(1.01));
  BOOST_TEST(plane.number_of_charts == 1u);
  // a closed surface is never one chart (a chart is a disk)
  const auto cube = check_charts(make_grid_cube(4), "cube", MP::parameters::stretch_bound(1.01));
  BOOST_TEST(cube.number_of_charts >= 2u);
  BOOST_TEST(cube.seam_length > 0.);
}

BOOST_AUTO_TEST_CASE(generated_meshes_meet_the_bound)
{
  for(double bound : {1.1, 1.5, 3.0}) {
    const auto sphere = check_charts(icosphere(3), "icosphere", MP::parameters::stretch_bound(bound));
    BOOST_TEST(sphere.number_of_charts >= 2u);
    check_charts(make_disk(8, [](double x, double y) { return 0.5 * (x * x - y * y); }), "saddle",
                 MP::parameters::stretch_bound(bound));
  }
  // a tighter bound cuts more: longer seams on a sphere
  const auto tight = check_charts(icosphere(3), "icosphere 1.05", MP::parameters::stretch_bound(1.05));
  const auto loose = check_charts(icosphere(3), "icosphere 4", MP::parameters::stretch_bound(4.));
  BOOST_TEST_MESSAGE("icosphere: bound 1.05, " << tight.number_of_charts << " charts, seams " << tight.seam_length
                     << "; bound 4, " << loose.number_of_charts << " charts, seams " << loose.seam_length);
  BOOST_TEST(tight.seam_length > loose.seam_length);
}

BOOST_AUTO_TEST_CASE(data_meshes_meet_the_bound)
{
  for(const std::string name : {"cow.off", "eight.off", "torus.obj", "double-torus-example.off",
                                "elephant-with-holes.off", "mushroom.off", "lion.off", "blob.off", "head_3_borders.off"}) {
    const Mesh m = read_mesh(data_file(name));
    BOOST_TEST_REQUIRE(!m.is_empty(), name);
    for(double bound : {1.2, 2.0}) check_charts(m, name, MP::parameters::stretch_bound(bound));
  }
}

BOOST_AUTO_TEST_CASE(shared_meshes_meet_the_bound, *boost::unit_test::precondition(shared_set_present{}))
{
  for(const std::string name : {"bunny.off", "fertility.off", "spot.obj"}) {
    const Mesh m = read_mesh(shared_file(name));
    BOOST_TEST_REQUIRE(!m.is_empty(), name);
    check_charts(m, name);
  }
}

BOOST_AUTO_TEST_CASE(bad_input_gets_a_status)
{
  const auto refused = [](const Mesh& m, MP::Status expected, const auto& np) {
    Mesh copy = m;
    Chart_map chart = copy.add_property_map<face_descriptor, std::size_t>("f:chart", unset).first;
    Corner_uv uv = copy.add_property_map<halfedge_descriptor, Point_2>("h:uv", Point_2(7, 7)).first;
    const auto r = MP::bounded_distortion_charts(copy, chart, uv, np);
    BOOST_TEST(r.status() == expected, r.message());
    BOOST_TEST(!bool(r));
    BOOST_TEST(r.number_of_charts == 0u);
    std::size_t written = 0;
    for(auto f : copy.faces()) written += get(chart, f) != unset;
    for(auto h : copy.halfedges()) written += get(uv, h) != Point_2(7, 7);
    BOOST_TEST(written == 0u);
  };
  const auto none = CGAL::parameters::default_values();
  refused(Mesh(), MP::Status::Empty_mesh, none);
  refused(read_mesh(data_file("cube_quad.off")), MP::Status::Not_triangle_mesh, none);
  refused(read_mesh(data_file("zero_area_face.obj")), MP::Status::Degenerate_face, none);

  Mesh nan = make_grid_cube(2);
  nan.point(*nan.vertices().begin()) = Point_3(std::numeric_limits<double>::quiet_NaN(), 0, 0);
  refused(nan, MP::Status::Non_finite_coordinates, none);

  Mesh bowtie; // two triangles that share a vertex only
  const auto c = bowtie.add_vertex(Point_3(0, 0, 0));
  bowtie.add_face(c, bowtie.add_vertex(Point_3(1, 0, 0)), bowtie.add_vertex(Point_3(1, 1, 0)));
  bowtie.add_face(c, bowtie.add_vertex(Point_3(-1, 0, 0)), bowtie.add_vertex(Point_3(-1, -1, 0)));
  refused(bowtie, MP::Status::Non_manifold_vertex, none);

  const Mesh cube = make_grid_cube(2);
  refused(cube, MP::Status::Invalid_option, MP::parameters::stretch_bound(1.));
  refused(cube, MP::Status::Invalid_option, MP::parameters::stretch_bound(0.5));
  refused(cube, MP::Status::Invalid_option, MP::parameters::stretch_bound(std::numeric_limits<double>::infinity()));
  refused(cube, MP::Status::Invalid_option, MP::parameters::stretch_bound(std::numeric_limits<double>::quiet_NaN()));
}

BOOST_AUTO_TEST_CASE(several_components_are_charted_each)
{
  Mesh two = make_grid_cube(3);
  two = make_grid_cube(3, 10., two);
  const auto r = check_charts(two, "two cubes", MP::parameters::stretch_bound(1.5));
  BOOST_TEST(r.number_of_charts >= 4u);
}

BOOST_AUTO_TEST_SUITE_END()
