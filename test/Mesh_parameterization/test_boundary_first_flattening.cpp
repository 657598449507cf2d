// Boundary first flattening (Sawhney & Crane 2017): the free border keeps its lengths and the
// map is as conformal as LSCM's and bijective on the repository's disks; a circle target puts
// the border on a circle, a polygon target gives straight sides and the polygon's corner angles;
// a flat disk is reproduced up to a rigid motion; bad inputs and options get their statuses.
// With cones (place_cones(), cut_through_cones(), boundary_first_flattening_with_cones()): a
// cube with its eight corners as cones unfolds isometrically, and the maps are seamless up to
// rotation along the cut; bad cones get their statuses.
#include "analytic_meshes.h"
#include "test_utils.h"

#include <CGAL/Mesh_parameterization/constraints/uv_constraints.h>
#include <CGAL/Mesh_parameterization/free_border.h>
#include <CGAL/Mesh_parameterization/global/seamlessness.h>
#include <CGAL/Mesh_parameterization/metrics/distortion_metrics.h>

#include <Eigen/QR>

#include <boost/test/unit_test.hpp>

#include <cmath>
#include <complex>
#include <numbers>
#include <random>
#include <string>
#include <vector>

namespace MP = CGAL::Mesh_parameterization;

namespace {

using namespace mp_test;

// The border loop of a disk, faces on the left.
std::vector<vertex_descriptor> border_of(const Mesh& m)
{
  return MP::border_loop_vertices(MP::border_loops(m).front(), m);
}

// The largest |uv length / 3D length - 1| over the border edges.
double border_length_change(const Mesh& m, const Uv& uv)
{
  const auto loop = border_of(m);
  double worst = 0;
  for(std::size_t k = 0; k < loop.size(); ++k) {
    const auto a = loop[k], b = loop[(k + 1) % loop.size()];
    const double l3 = std::sqrt(CGAL::squared_distance(m.point(a), m.point(b)));
    const double l2 = std::sqrt(CGAL::squared_distance(get(uv, a), get(uv, b)));
    worst = std::max(worst, std::abs(l2 / l3 - 1));
  }
  return worst;
}

// The free border on the disks of the repository (and face.obj of the shared set): bijective,
// each border edge keeps its length up to `length_bound` (u_B = 0; the closure correction of the
// curve changes the lengths, more on coarse meshes), and its conformal distortion is LSCM's or
// less, nearly.
void check_free_border(const std::string& file, double length_bound)
{
  BOOST_TEST_CONTEXT(file)
  {
    Mesh m = read_mesh(file);
    BOOST_REQUIRE(!is_empty(m));
    Uv uv = fresh_uv(m, "v:bff"), lscm_uv = fresh_uv(m, "v:lscm");
    const MP::Result r = MP::boundary_first_flattening(m, uv);
    BOOST_REQUIRE_MESSAGE(bool(r), r.message());
    BOOST_TEST(r.is_bijective()); // the exact judge, full check by default
    const double change = border_length_change(m, uv);
    BOOST_TEST_MESSAGE(file << ": border length change " << change);
    BOOST_TEST(change < length_bound);
    const MP::Result l = MP::lscm(m, lscm_uv);
    BOOST_REQUIRE(uv_written(l));
    const double bff = MP::distortion_metrics(m, uv).conformal_distortion.mean;
    const double lscm = MP::distortion_metrics(m, lscm_uv).conformal_distortion.mean;
    BOOST_TEST_MESSAGE(file << ": mean sigma1/sigma2 " << bff << " (LSCM " << lscm << ")");
    BOOST_TEST(bff < 1.03 * lscm);
  }
}

// An (n+1) x (n+1) grid of the unit square, interior vertices jittered in the plane z = 0.
Mesh jittered_square(int n, double jitter)
{
  Mesh m;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> d(-jitter, jitter);
  for(int j = 0; j <= n; ++j)
    for(int i = 0; i <= n; ++i) {
      const bool border = i == 0 || j == 0 || i == n || j == n;
      const double x = double(i) / n + (border ? 0 : d(rng) / n), y = double(j) / n + (border ? 0 : d(rng) / n);
      m.add_vertex(Point_3(x, y, 0));
    }
  analytic_internal::add_grid_faces(m, n, n);
  return m;
}

// The angle at b of the uv corner (a, b, c).
double uv_angle(const Point_2& a, const Point_2& b, const Point_2& c)
{
  const double ux = a.x() - b.x(), uy = a.y() - b.y(), vx = c.x() - b.x(), vy = c.y() - b.y();
  return std::atan2(std::abs(ux * vy - uy * vx), ux * vx + uy * vy);
}

// The polygon target: the corners' uv angles are the polygon's, and the border vertices between
// two corners are on the straight side between them.
void check_polygon(const Mesh& m, const Uv& uv, const std::vector<vertex_descriptor>& corners,
                   const std::vector<std::array<double, 2>>& polygon)
{
  const auto loop = border_of(m);
  const std::size_t k = corners.size();
  std::vector<std::size_t> at(k);
  for(std::size_t j = 0; j < k; ++j) at[j] = std::size_t(std::find(loop.begin(), loop.end(), corners[j]) - loop.begin());
  double size = 0;
  for(auto v : vertices(m)) size = std::max(size, std::sqrt(CGAL::squared_distance(get(uv, v), get(uv, loop[0]))));
  double worst_angle = 0, worst_offset = 0;
  for(std::size_t j = 0; j < k; ++j) {
    const auto &a = polygon[(j + k - 1) % k], &b = polygon[j], &c = polygon[(j + 1) % k];
    const double expected = uv_angle(Point_2(a[0], a[1]), Point_2(b[0], b[1]), Point_2(c[0], c[1]));
    const double got = uv_angle(get(uv, corners[(j + k - 1) % k]), get(uv, corners[j]), get(uv, corners[(j + 1) % k]));
    worst_angle = std::max(worst_angle, std::abs(got - expected));
    // the side from corner j to corner j+1
    const Point_2 p = get(uv, corners[j]), q = get(uv, corners[(j + 1) % k]);
    const double len = std::sqrt(CGAL::squared_distance(p, q));
    for(std::size_t i = at[j] + 1; i % loop.size() != at[(j + 1) % k]; ++i) {
      const Point_2 x = get(uv, loop[i % loop.size()]);
      const double cross = (q.x() - p.x()) * (x.y() - p.y()) - (q.y() - p.y()) * (x.x() - p.x());
      worst_offset = std::max(worst_offset, std::abs(cross) / len);
    }
  }
  BOOST_TEST_MESSAGE("polygon: worst corner angle error " << worst_angle << ", worst side offset / size "
                                                         << worst_offset / size);
  BOOST_TEST(worst_angle < 1e-6);
  BOOST_TEST(worst_offset < 1e-10 * size);
}


using Corner_uv = Mesh::Property_map<Mesh::Halfedge_index, Point_2>;
using Cones = std::vector<std::pair<vertex_descriptor, double>>;


// The largest |uv length / 3D length - 1| over the edges of the faces, each side of a seam on its own.
double corner_length_change(const Mesh& m, const Corner_uv& uv)
{
  double worst = 0;
  for(auto f : faces(m))
    for(auto h : CGAL::halfedges_around_face(halfedge(f, m), m)) {
      const double l3 = std::sqrt(CGAL::squared_distance(m.point(source(h, m)), m.point(target(h, m))));
      const double l2 = std::sqrt(CGAL::squared_distance(get(uv, prev(h, m)), get(uv, h)));
      worst = std::max(worst, std::abs(l2 / l3 - 1));
    }
  return worst;
}

// A map with cones: written, seamless up to rotation (the two copies of each seam edge of one
// length, the uv angle sums 2 pi off the cones and the cone angles at them, to rounding), no
// flipped face, and the seams those of cut_through_cones().
void check_cone_map(Mesh& m, const Cones& cones, const Corner_uv& uv, const MP::Cone_flattening_result& r)
{
  BOOST_TEST_MESSAGE(r.outcome << "; " << r.cut_edges << " seam edges, seam residual " << r.seam_residual
                               << " (uv diagonal " << r.uv_diagonal << "), cone angle residual " << r.cone_angle_residual);
  BOOST_REQUIRE(uv_written(r));
  BOOST_TEST(r.cones == cones.size());
  BOOST_TEST(r.seam_residual < 1e-9 * r.uv_diagonal);
  BOOST_TEST(r.cone_angle_residual < 1e-9);
  BOOST_REQUIRE(r.validity.has_value());
  BOOST_TEST(r.validity->flipped_faces == 0u);
  BOOST_TEST(r.validity->degenerate_uv_faces == 0u);
  // the seam edges are those of the cut, and no other edge has two copies
  auto seams = m.add_property_map<Mesh::Edge_index, bool>("e:cone_seams", false).first;
  std::vector<vertex_descriptor> at;
  for(const auto& c : cones) at.push_back(c.first);
  BOOST_REQUIRE(MP::cut_through_cones(m, at, seams));
  const auto judged = MP::check_seamlessness(m, uv);
  std::size_t cut = 0;
  for(auto e : edges(m)) cut += get(seams, e) && !is_border(e, m);
  BOOST_TEST(judged.seam_edges == cut);
  BOOST_TEST(r.cut_edges == cut);
}


} // namespace

BOOST_AUTO_TEST_SUITE(boundary_first_flattening)

BOOST_AUTO_TEST_CASE(free_border_is_bijective_keeps_border_lengths_and_is_as_conformal_as_lscm)
{
  // not mannequin-devil.off nor three_peaks.off: their obtuse triangles fold LSCM's map and the
  // harmonic map onto a square as well (negative cotangent weights)
  // the bounds are about twice the changes measured; cat_head.obj and blob.off have 248 and 270
  // faces, and the largest corrections
  const std::vector<std::pair<const char*, double>> disks = {
    {"nefertiti.off", 1e-3}, {"cat_head.obj", 0.05}, {"hemisphere.obj", 1e-9}, {"blob.off", 0.1}, {"mushroom.off", 1e-4}};
  for(const auto& [name, bound] : disks) check_free_border(data_file(name), bound);
}

BOOST_AUTO_TEST_CASE(free_border_on_shared_face_is_bijective, *boost::unit_test::precondition(shared_set_present{}))
{
  check_free_border(shared_file("face.obj"), 1e-3);
}

BOOST_AUTO_TEST_CASE(developable_patch_is_unrolled_isometrically)
{
  // a cylinder patch: flat intrinsically, so u = 0 and every singular value is 1
  auto patch = make_cylinder_patch(24, 10);
  Mesh& m = patch.mesh;
  Uv uv = fresh_uv(m, "v:bff");
  const MP::Result r = MP::boundary_first_flattening(m, uv);
  BOOST_REQUIRE_MESSAGE(bool(r), r.message());
  BOOST_TEST(r.is_bijective());
  const auto d = MP::distortion_metrics(m, uv);
  BOOST_TEST(d.conformal_distortion.max - 1 < 1e-9);
  BOOST_TEST(border_length_change(m, uv) < 1e-9);
}

BOOST_AUTO_TEST_CASE(flat_disk_is_reproduced_up_to_a_rigid_motion)
{
  Mesh m = jittered_square(12, 0.3);
  Uv uv = fresh_uv(m);
  const MP::Result r = MP::boundary_first_flattening(m, uv);
  BOOST_REQUIRE_MESSAGE(bool(r), r.message());
  BOOST_TEST(r.is_bijective());
  BOOST_TEST(r.mollification_offset == 0.);
  // the rigid motion z -> alpha z + beta fitted in the least squares sense, |alpha| = 1
  using C = std::complex<double>;
  C ma = 0, mb = 0;
  for(auto v : vertices(m)) {
    ma += C(m.point(v).x(), m.point(v).y());
    mb += C(get(uv, v).x(), get(uv, v).y());
  }
  ma /= double(num_vertices(m));
  mb /= double(num_vertices(m));
  C num = 0;
  double den = 0;
  for(auto v : vertices(m)) {
    const C a = C(m.point(v).x(), m.point(v).y()) - ma, b = C(get(uv, v).x(), get(uv, v).y()) - mb;
    num += std::conj(a) * b;
    den += std::norm(a);
  }
  const C alpha = num / den;
  BOOST_TEST(std::abs(std::abs(alpha) - 1) < 1e-9);
  double worst = 0;
  for(auto v : vertices(m)) {
    const C a = C(m.point(v).x(), m.point(v).y()) - ma, b = C(get(uv, v).x(), get(uv, v).y()) - mb;
    worst = std::max(worst, std::abs(alpha / std::abs(alpha) * a - b));
  }
  BOOST_TEST(worst < 1e-9);
  // with a square target, the flat square comes out as itself: the corners are its corners
  std::vector<vertex_descriptor> corners = {vertex_descriptor(0), vertex_descriptor(12), vertex_descriptor(13 * 13 - 1),
                                            vertex_descriptor(13 * 12)};
  const MP::Result s =
    MP::boundary_first_flattening(m, uv, MP::parameters::border_shape(MP::Square_border{}).corners(corners));
  BOOST_REQUIRE_MESSAGE(bool(s), s.message());
  double worst_square = 0;
  for(auto v : vertices(m))
    worst_square = std::max(worst_square, std::sqrt(CGAL::squared_distance(get(uv, v), Point_2(m.point(v).x(), m.point(v).y()))));
  BOOST_TEST(worst_square < 1e-9);
}

BOOST_AUTO_TEST_CASE(circle_target_puts_the_border_on_a_circle)
{
  for(const char* name : {"nefertiti.off", "cat_head.obj", "hemisphere.obj", "blob.off"}) {
    BOOST_TEST_CONTEXT(name)
    {
      Mesh m = read_mesh(data_file(name));
      Uv uv = fresh_uv(m);
      const MP::Result r = MP::boundary_first_flattening(m, uv, MP::parameters::border_shape(MP::Circle_border{}));
      BOOST_REQUIRE_MESSAGE(bool(r), r.message());
      BOOST_TEST(r.is_bijective());
      BOOST_TEST(r.iterations >= 1u);
      BOOST_TEST(r.iterations <= 5u);
      // the centre of the circle of least squares x^2 + y^2 + D x + E y + F = 0 (the border
      // vertices are not spread evenly: their centroid is not the centre)
      const auto loop = border_of(m);
      Eigen::MatrixXd M(Eigen::Index(loop.size()), 3);
      Eigen::VectorXd b(Eigen::Index(loop.size()));
      for(std::size_t k = 0; k < loop.size(); ++k) {
        const double x = get(uv, loop[k]).x(), y = get(uv, loop[k]).y();
        M.row(Eigen::Index(k)) << x, y, 1;
        b(Eigen::Index(k)) = -(x * x + y * y);
      }
      const Eigen::Vector3d fit = M.colPivHouseholderQr().solve(b);
      const double cx = -fit(0) / 2, cy = -fit(1) / 2;
      double lo = std::numeric_limits<double>::infinity(), hi = 0;
      for(auto v : loop) {
        const double d = std::hypot(get(uv, v).x() - cx, get(uv, v).y() - cy);
        lo = std::min(lo, d);
        hi = std::max(hi, d);
      }
      BOOST_TEST_MESSAGE(name << ": circle radii " << lo << " .. " << hi << ", " << r.iterations << " Neumann solves");
      BOOST_TEST(hi / lo - 1 < 1e-12);
      // as conformal as the free border, nearly
      const double circle = MP::distortion_metrics(m, uv).conformal_distortion.mean;
      Uv free = fresh_uv(m, "v:free");
      BOOST_REQUIRE(bool(MP::boundary_first_flattening(m, free)));
      const double free_border = MP::distortion_metrics(m, free).conformal_distortion.mean;
      BOOST_TEST_MESSAGE(name << ": mean sigma1/sigma2 " << circle << " (free border " << free_border << ")");
      BOOST_TEST(circle < 1.1 * free_border);
    }
  }
}

BOOST_AUTO_TEST_CASE(polygon_targets_have_straight_sides_and_the_corner_angles)
{
  for(const char* name : {"nefertiti.off", "cat_head.obj", "hemisphere.obj"}) {
    BOOST_TEST_CONTEXT(name)
    {
      Mesh m = read_mesh(data_file(name));
      const auto loop = border_of(m);
      Uv uv = fresh_uv(m);
      // the square with its default corners: those of the fixed-border maps
      const MP::Result r = MP::boundary_first_flattening(m, uv, MP::parameters::border_shape(MP::Square_border{}));
      BOOST_REQUIRE_MESSAGE(bool(r), r.message());
      BOOST_TEST(r.is_bijective());
      Uv fixed = fresh_uv(m, "v:fixed");
      BOOST_REQUIRE(bool(MP::map_border(m, fixed, MP::parameters::border_shape(MP::Square_border{}).border_halfedge(
                                                   MP::border_loops(m).front()))));
      std::vector<vertex_descriptor> corners;
      for(auto v : loop)
        for(const auto& c : std::vector<Point_2>{{0, 0}, {1, 0}, {1, 1}, {0, 1}})
          if(get(fixed, v) == c) corners.push_back(v);
      BOOST_REQUIRE_EQUAL(corners.size(), 4u);
      check_polygon(m, uv, corners, {{0, 0}, {1, 0}, {1, 1}, {0, 1}});
      // a pentagon, corners given
      const std::vector<std::array<double, 2>> pentagon = {{0, 0}, {2, 0}, {3, 1.5}, {1, 3}, {-1, 1.5}};
      const std::size_t n = loop.size();
      const std::vector<vertex_descriptor> given = {loop[0], loop[n / 5], loop[2 * n / 5], loop[3 * n / 5], loop[4 * n / 5]};
      const MP::Result p = MP::boundary_first_flattening(
        m, uv, MP::parameters::border_shape(MP::Convex_polygon_border(pentagon)).corners(given));
      BOOST_REQUIRE_MESSAGE(bool(p), p.message());
      BOOST_TEST(p.is_bijective());
      check_polygon(m, uv, given, pentagon);
    }
  }
}

BOOST_AUTO_TEST_CASE(bad_inputs_and_options_get_their_statuses)
{
  Uv uv;
  {
    Mesh closed = read_mesh(data_file("cow.off"));
    uv = fresh_uv(closed);
    BOOST_TEST(MP::boundary_first_flattening(closed, uv).status() == MP::Status::No_border);
  }
  {
    // an annulus: two border loops
    Mesh annulus;
    const int rings = 3, around = 16;
    for(int j = 0; j <= rings; ++j)
      for(int i = 0; i < around; ++i) {
        const double a = 2 * std::numbers::pi * i / around, rad = 1 + double(j) / rings;
        annulus.add_vertex(Point_3(rad * std::cos(a), rad * std::sin(a), 0));
      }
    for(int j = 0; j < rings; ++j)
      for(int i = 0; i < around; ++i) {
        const int a = j * around + i, b = j * around + (i + 1) % around, c = b + around, d = a + around;
        analytic_internal::add_face_or_throw(annulus, a, b, c);
        analytic_internal::add_face_or_throw(annulus, a, c, d);
      }
    uv = fresh_uv(annulus);
    BOOST_TEST(MP::boundary_first_flattening(annulus, uv).status() == MP::Status::Several_borders);
  }
  Mesh m = read_mesh(data_file("nefertiti.off"));
  uv = fresh_uv(m);
  const MP::Result projected = MP::boundary_first_flattening(m, uv, MP::parameters::border_shape(MP::Projected_border{}));
  BOOST_TEST(projected.status() == MP::Status::Invalid_option);
  BOOST_TEST(projected.message().find("border_shape") != std::string::npos);
  const std::vector<std::array<double, 2>> dart = {{0, 0}, {2, 0}, {1, 0.2}, {1, 2}};
  BOOST_TEST(MP::boundary_first_flattening(m, uv, MP::parameters::border_shape(MP::Convex_polygon_border(dart))).status() ==
             MP::Status::Non_convex_polygon);
  const auto loop = border_of(m);
  BOOST_TEST(MP::boundary_first_flattening(
               m, uv, MP::parameters::border_shape(MP::Square_border{}).corners(std::vector<vertex_descriptor>{loop[0], loop[3]}))
               .status() == MP::Status::Invalid_option);
  const std::vector<MP::Uv_constraint<Mesh>> constraints = {MP::Uv_constraint<Mesh>::at_vertex(loop[0], {0, 0})};
  BOOST_TEST(MP::boundary_first_flattening(m, uv, MP::parameters::constraints(constraints)).status() ==
             MP::Status::Invalid_option);
  // nothing was written by the refused calls
  for(auto v : vertices(m)) BOOST_TEST_REQUIRE(get(uv, v) == Point_2(0, 0));
}

BOOST_AUTO_TEST_CASE(cube_with_right_angle_cones_unfolds_isometrically_and_seamlessly)
{
  const int n = 4;
  Mesh m = make_grid_cube(n);
  const Cones corners = grid_cube_corner_cones(m, n);
  BOOST_REQUIRE(corners.size() == 8u);
  Corner_uv uv = fresh_corner_uv(m);
  const MP::Cone_flattening_result r = MP::boundary_first_flattening_with_cones(m, corners, uv);
  check_cone_map(m, corners, uv, r);
  BOOST_TEST(corner_length_change(m, uv) < 1e-9); // the cube's net
  // seamless in the sense of global parameterizations: quarter turns across the seams, the
  // eight corners cones of index 1/4
  const auto s = MP::check_seamlessness(m, uv);
  BOOST_TEST_MESSAGE(s.outcome);
  BOOST_TEST(s.largest_residual < 1e-9 * s.uv_diagonal);
  BOOST_TEST(s.singularities.size() == 8u);
  for(const auto& c : s.singularities) BOOST_TEST(std::abs(c.index - 0.25) < 1e-9);
  // the greedy placement finds the corners (largest scale factor), with the angle they have
  Cones placed;
  const MP::Cone_placement_result p = MP::place_cones(m, 8, std::back_inserter(placed));
  BOOST_REQUIRE_MESSAGE(bool(p), p.message());
  BOOST_TEST(p.cones == 8u);
  BOOST_TEST(p.largest_scale_factor < 1e-9);
  for(const auto& c : placed) {
    const bool is_corner =
      std::find_if(corners.begin(), corners.end(), [&](const auto& k) { return k.first == c.first; }) != corners.end();
    BOOST_TEST(is_corner);
    BOOST_TEST(std::abs(c.second - 1.5 * std::numbers::pi) < 1e-9);
  }
}

BOOST_AUTO_TEST_CASE(placed_cones_give_seamless_maps_on_closed_meshes_and_disks)
{
  {
    // the cow (closed, genus 0): the cone curvatures sum to 4 pi; the map is seamless
    Mesh m = read_mesh(data_file("cow.off"));
    BOOST_REQUIRE(!is_empty(m));
    Cones cones;
    const MP::Cone_placement_result p = MP::place_cones(m, 8, std::back_inserter(cones));
    BOOST_REQUIRE_MESSAGE(bool(p), p.message());
    BOOST_TEST(cones.size() == 8u);
    BOOST_TEST(std::abs(p.total_curvature - 4 * std::numbers::pi) < 1e-12);
    Corner_uv uv = fresh_corner_uv(m);
    const MP::Cone_flattening_result r = MP::boundary_first_flattening_with_cones(m, cones, uv);
    BOOST_TEST_MESSAGE("cow: " << r.outcome);
    BOOST_REQUIRE(uv_written(r));
    BOOST_TEST(r.seam_residual < 1e-9 * r.uv_diagonal);
  }
  {
    // an icosphere: seamless and bijective
    Mesh m = icosphere(3);
    Cones cones;
    BOOST_REQUIRE(MP::place_cones(m, 6, std::back_inserter(cones)));
    Corner_uv uv = fresh_corner_uv(m);
    const MP::Cone_flattening_result r = MP::boundary_first_flattening_with_cones(m, cones, uv);
    check_cone_map(m, cones, uv, r);
    BOOST_TEST(r.is_bijective());
  }
  for(const char* name : {"hemisphere.obj", "nefertiti.off"}) {
    // a disk with cones inside: cut to the border, which keeps its lengths (u = 0 there) up to
    // the closure of the curve
    BOOST_TEST_CONTEXT(name)
    {
      Mesh m = read_mesh(data_file(name));
      BOOST_REQUIRE(!is_empty(m));
      Cones cones;
      BOOST_REQUIRE(MP::place_cones(m, 3, std::back_inserter(cones)));
      Corner_uv uv = fresh_corner_uv(m);
      const MP::Cone_flattening_result r = MP::boundary_first_flattening_with_cones(m, cones, uv);
      check_cone_map(m, cones, uv, r);
      BOOST_TEST(r.is_bijective());
      // with no cone, the free border of boundary_first_flattening(), up to a rigid motion
      Uv plain = fresh_uv(m, "v:plain");
      BOOST_REQUIRE(MP::boundary_first_flattening(m, plain));
      BOOST_REQUIRE(MP::boundary_first_flattening_with_cones(m, Cones{}, uv));
      double worst = 0;
      for(auto h : halfedges(m))
        if(!is_border(h, m))
          worst = std::max(worst, std::abs(std::sqrt(CGAL::squared_distance(get(uv, prev(h, m)), get(uv, h))) -
                                           std::sqrt(CGAL::squared_distance(get(plain, source(h, m)), get(plain, target(h, m))))));
      BOOST_TEST(worst < 1e-9);
    }
  }
}

BOOST_AUTO_TEST_CASE(placed_cones_on_shared_closed_meshes_are_seamless,
                     *boost::unit_test::precondition(shared_set_present{}))
{
  for(const char* name : {"bunny.off", "spot.obj"})
    BOOST_TEST_CONTEXT(name)
    {
      Mesh m = read_mesh(shared_file(name));
      BOOST_REQUIRE(!is_empty(m));
      Cones cones;
      BOOST_REQUIRE(MP::place_cones(m, 8, std::back_inserter(cones)));
      Corner_uv uv = fresh_corner_uv(m);
      const MP::Cone_flattening_result r = MP::boundary_first_flattening_with_cones(m, cones, uv);
      check_cone_map(m, cones, uv, r);
      BOOST_TEST(r.is_bijective());
    }
}

BOOST_AUTO_TEST_CASE(bad_cones_get_their_statuses)
{
  const int n = 3;
  Mesh cube = make_grid_cube(n);
  Corner_uv uv = fresh_corner_uv(cube);
  Cones corners = grid_cube_corner_cones(cube, n);
  auto status = [&](const Mesh& m, const Cones& c) { return MP::boundary_first_flattening_with_cones(m, c, uv).status(); };
  // Gauss-Bonnet: the curvatures must sum to 4 pi
  Cones wrong = corners;
  wrong[0].second = std::numbers::pi;
  BOOST_TEST(status(cube, wrong) == MP::Status::Invalid_option);
  BOOST_TEST(status(cube, Cones(corners.begin(), corners.begin() + 2)) == MP::Status::Invalid_option);
  wrong = corners;
  wrong[0].second = -1, wrong[1].second += 1 + 1.5 * std::numbers::pi; // the sum is right, an angle is not
  BOOST_TEST(status(cube, wrong) == MP::Status::Invalid_option);
  wrong = corners;
  wrong[0].second = std::numeric_limits<double>::quiet_NaN();
  BOOST_TEST(status(cube, wrong) == MP::Status::Invalid_option);
  wrong = corners;
  wrong.push_back({corners[0].first, 2 * std::numbers::pi}); // twice, with no curvature
  BOOST_TEST(status(cube, wrong) == MP::Status::Invalid_option);
  const MP::Cone_flattening_result constrained = MP::boundary_first_flattening_with_cones(
    cube, corners, uv, MP::parameters::constraints(std::vector<MP::Uv_constraint<Mesh>>{MP::Uv_constraint<Mesh>::at_vertex(corners[0].first, {0, 0})}));
  BOOST_TEST(constrained.status() == MP::Status::Invalid_option);
  Cones placed;
  BOOST_TEST(MP::place_cones(cube, 2, std::back_inserter(placed)).status() == MP::Status::Invalid_option);
  BOOST_TEST(MP::place_cones(cube, num_vertices(cube), std::back_inserter(placed)).status() == MP::Status::Invalid_option);
  BOOST_TEST(placed.empty());
  // a cone on the border of a disk
  Mesh disk = read_mesh(data_file("nefertiti.off"));
  Corner_uv disk_uv = fresh_corner_uv(disk);
  const vertex_descriptor on_border = border_of(disk).front();
  BOOST_TEST(MP::boundary_first_flattening_with_cones(disk, Cones{{on_border, std::numbers::pi}}, disk_uv).status() ==
             MP::Status::Invalid_option);
  auto seams = disk.add_property_map<Mesh::Edge_index, bool>("e:seams", false).first;
  BOOST_TEST(MP::cut_through_cones(disk, std::vector<vertex_descriptor>{on_border}, seams).status() ==
             MP::Status::Invalid_option);
  BOOST_TEST(MP::place_cones(disk, num_vertices(disk), std::back_inserter(placed)).status() == MP::Status::Invalid_option);
  // the wrong topology: a torus, a mesh with three borders
  Mesh torus = read_mesh(data_file("torus.obj"));
  Corner_uv torus_uv = fresh_corner_uv(torus);
  BOOST_TEST(MP::boundary_first_flattening_with_cones(torus, Cones{}, torus_uv).status() == MP::Status::Not_a_sphere);
  BOOST_TEST(MP::place_cones(torus, 8, std::back_inserter(placed)).status() == MP::Status::Not_a_sphere);
  Mesh head = read_mesh(data_file("head_3_borders.off"));
  Corner_uv head_uv = fresh_corner_uv(head);
  BOOST_TEST(MP::boundary_first_flattening_with_cones(head, Cones{}, head_uv).status() == MP::Status::Several_borders);
  // nothing was written by the refused calls
  for(auto h : halfedges(cube)) BOOST_TEST_REQUIRE(get(uv, h) == Point_2(0, 0));
  for(auto h : halfedges(disk)) BOOST_TEST_REQUIRE(get(disk_uv, h) == Point_2(0, 0));
}

BOOST_AUTO_TEST_SUITE_END()
