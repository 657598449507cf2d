// Angle-space methods (course ch. 5): ABF++, ABF and circle patterns, and ABF++ with cones (a cube
// with its corners as cones unfolds into its net). Developable inputs keep their angles and
// unroll isometrically; on the shared open disks ABF++ converges, meets the constraints, flips
// no face and has a lower ABF energy than LSCM; ABF and ABF++ reach the same angles; hard
// meshes, several borders, a Seam_mesh, the convex border and every status are exercised.
#include "analytic_meshes.h"
#include "test_utils.h"

#include <CGAL/Mesh_parameterization/angle_space.h>
#include <CGAL/Mesh_parameterization/cutting/distortion_driven_cut.h>
#include <CGAL/Mesh_parameterization/free_border.h>
#include <CGAL/Mesh_parameterization/metrics/distortion_metrics.h>

#include <CGAL/boost/graph/Seam_mesh.h>
#include <CGAL/boost/graph/generators.h>

#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <iterator>
#include <limits>
#include <map>
#include <numbers>
#include <string>
#include <string_view>
#include <vector>

namespace MP = CGAL::Mesh_parameterization;

namespace {

using namespace mp_test;
using Halfedge = Mesh::Halfedge_index;
using Angles = Mesh::Property_map<Halfedge, double>;

Angles fresh_angles(Mesh& m, const std::string& name)
{
  return m.add_property_map<Halfedge, double>(name, 0.).first;
}

// the angle at a of the triangle (a, b, c)
double angle_2(const Point_2& a, const Point_2& b, const Point_2& c)
{
  const double ux = b.x() - a.x(), uy = b.y() - a.y(), wx = c.x() - a.x(), wy = c.y() - a.y();
  return std::atan2(std::abs(ux * wy - uy * wx), ux * wx + uy * wy);
}
double angle_3(const Point_3& a, const Point_3& b, const Point_3& c)
{
  const auto u = b - a, w = c - a;
  return std::atan2(std::sqrt(CGAL::cross_product(u, w).squared_length()), u * w);
}

// the corner angle at target(h) in face(h), in 3D and in uv
double corner_angle_3d(const Mesh& m, Halfedge h)
{
  return angle_3(m.point(target(h, m)), m.point(source(h, m)), m.point(target(next(h, m), m)));
}
double corner_angle_uv(const Mesh& m, const Uv& uv, Halfedge h)
{
  return angle_2(get(uv, target(h, m)), get(uv, source(h, m)), get(uv, target(next(h, m), m)));
}

// The energy ABF minimizes, sum (alpha - beta)^2 / beta^2, of the angles of a uv map, with beta
// the 3D angles scaled at interior vertices to sum to 2 pi. Any planar map without flips meets
// the constraints of ABF, so ABF's optimum has the lowest value of all.
double abf_energy(const Mesh& m, const Uv& uv)
{
  std::map<vertex_descriptor, double> sum;
  for(auto h : halfedges(m))
    if(!is_border(h, m)) sum[target(h, m)] += corner_angle_3d(m, h);
  double e = 0;
  for(auto h : halfedges(m)) {
    if(is_border(h, m)) continue;
    double beta = corner_angle_3d(m, h);
    if(!is_border(target(h, m), m)) beta *= 2 * std::numbers::pi / sum[target(h, m)];
    const double d = corner_angle_uv(m, uv, h) - beta;
    e += d * d / (beta * beta);
  }
  return e;
}

void check_converged(const MP::Angle_space_result& r)
{
  BOOST_REQUIRE_MESSAGE(bool(r), r.message());
  BOOST_TEST(r.gradient_norm < 1e-6);
  BOOST_TEST(r.triangle_residual < 1e-8);
  BOOST_TEST(r.planarity_residual < 1e-8);
  BOOST_TEST(r.reconstruction_residual < 1e-8);
  BOOST_TEST(r.smallest_angle > 0);
  BOOST_TEST(r.largest_angle < std::numbers::pi);
  BOOST_REQUIRE(r.validity.has_value());
  BOOST_TEST(r.validity->flipped_faces == 0u);
  BOOST_TEST(r.validity->degenerate_uv_faces == 0u);
  BOOST_TEST(r.validity->non_injective_vertices == 0u);
}

bool all_uv_finite(const Mesh& m, const Uv& uv)
{
  return std::all_of(vertices(m).begin(), vertices(m).end(),
                     [&](auto v) { return std::isfinite(get(uv, v).x()) && std::isfinite(get(uv, v).y()); });
}

// the largest uv angle sum over the border vertices of m
double largest_border_angle_sum(const Mesh& m, const Uv& uv)
{
  double worst = 0;
  for(auto v : vertices(m)) {
    if(!is_border(v, m)) continue;
    double sum = 0;
    for(auto h : CGAL::halfedges_around_target(v, m))
      if(!is_border(h, m)) sum += corner_angle_uv(m, uv, h);
    worst = std::max(worst, sum);
  }
  return worst;
}

} // namespace

BOOST_AUTO_TEST_SUITE(angle_space)

// A developable mesh flattens with no change of angle: the solved angles are the 3D ones and
// the layout is isometric up to scale.
BOOST_AUTO_TEST_CASE(developable_meshes_keep_their_angles)
{
  int k = 0;
  std::vector<Mesh_with_uv> developable = {make_cylinder_patch(24, 10), make_cone_patch(10, 30), make_spiral_strip()};
  for(Mesh_with_uv& mu : developable) {
    BOOST_TEST_CONTEXT("developable mesh " << k++)
    {
      Mesh& m = mu.mesh;
      Uv uv = fresh_uv(m);
      Angles angles = fresh_angles(m, "h:angles");
      const MP::Angle_space_result r = MP::abf_plus_plus(m, uv, MP::parameters::corner_angle_map(angles));
      check_converged(r);
      BOOST_TEST(r.is_bijective());
      double worst = 0;
      for(auto h : halfedges(m))
        if(!is_border(h, m)) worst = std::max(worst, std::abs(get(angles, h) - corner_angle_3d(m, h)));
      BOOST_TEST(worst < 1e-6);
      const auto d = MP::distortion_metrics(m, uv);
      BOOST_TEST(d.conformal_distortion.max - 1 < 1e-6); // sigma1 / sigma2
      BOOST_TEST(std::abs(d.linf_stretch.max - 1) < 1e-6);
      BOOST_TEST(std::abs(d.area_distortion.max - 1) < 1e-6);
    }
  }
}

// Course ch. 5: ABF++ converges to 1e-6 in 5 to 10 iterations. On every shared open disk: the
// constraints are met, no face flips (exact check), and the ABF energy of the uv angles is
// below LSCM's.
BOOST_AUTO_TEST_CASE(converges_on_the_open_disks)
{
  const std::vector<std::string> files = open_disks();
  // Gauss-Newton alone leaves out the curvature of the sine-rule constraints and converges
  // linearly, slowly where that curvature is large (mannequin-devil.off, needles of 0.026
  // degrees: 33 steps; three_peaks.off: 12); the Newton steps near the solution bring both to
  // 10 or less.
  // The ABF energy below is that of the 3D angles: both methods see the lengths as they are (no
  // open disk here has a zero-area face). With the default mollification the needles' targets
  // are the angles of the lengthened edges, and on mannequin-devil.off ABF++'s energy of the 3D
  // angles is then above LSCM's (results.md, degenerate triangles).
  const auto unmollified = MP::parameters::mollification_factor(0.);
  for(const std::string& file : files) {
    BOOST_TEST_CONTEXT(file)
    {
      Mesh m = read_mesh(file);
      BOOST_REQUIRE(num_faces(m) > 0u);
      Uv uv = fresh_uv(m), lscm_uv = fresh_uv(m, "v:lscm");
      const MP::Angle_space_result r =
        MP::abf_plus_plus(m, uv, unmollified.check_validity(MP::Validity_check::local));
      check_converged(r);
      BOOST_TEST(r.iterations <= 10u);
      BOOST_TEST(r.iterations >= 1u);
      BOOST_TEST(r.newton_steps <= r.iterations);
      if(r.iterations >= 4) BOOST_TEST(r.newton_steps >= 1u); // the last steps start below the switch
      BOOST_REQUIRE(MP::lscm(m, lscm_uv, unmollified.check_validity(MP::Validity_check::none)));
      const double abf = abf_energy(m, uv), lscm = abf_energy(m, lscm_uv);
      BOOST_TEST_MESSAGE(file << ": " << r.iterations << " iterations, ABF energy " << abf << " (LSCM " << lscm << ")");
      BOOST_TEST(abf <= lscm);
    }
  }
}

// Newton on the whole Lagrangian (products of sines) and Gauss-Newton then Newton on the reduced
// system (logarithms) solve the same constrained problem: the same angles.
BOOST_AUTO_TEST_CASE(abf_and_abf_plus_plus_agree)
{
  std::vector<std::string> files = {data_file("nefertiti.off"), data_file("cat_head.obj")};
  files.push_back(data_file("blob.off"));
  for(const std::string& file : files) {
    BOOST_TEST_CONTEXT(file)
    {
      Mesh m = read_mesh(file);
      Uv uv = fresh_uv(m), uv2 = fresh_uv(m, "v:uv2");
      Angles newton = fresh_angles(m, "h:newton"), gauss_newton = fresh_angles(m, "h:gauss_newton");
      const MP::Angle_space_result a = MP::abf(m, uv, MP::parameters::corner_angle_map(newton));
      const MP::Angle_space_result b = MP::abf_plus_plus(m, uv2, MP::parameters::corner_angle_map(gauss_newton));
      check_converged(a);
      check_converged(b);
      BOOST_TEST(a.iterations <= 6u);
      BOOST_TEST(b.iterations <= 6u);
      BOOST_TEST(a.newton_steps == a.iterations);
      BOOST_TEST(a.unknowns > 4 * num_faces(m)); // the whole system; ABF++'s is 2 per interior vertex
      BOOST_TEST(b.unknowns < num_faces(m));
      double worst = 0;
      for(auto h : halfedges(m))
        if(!is_border(h, m)) worst = std::max(worst, std::abs(get(newton, h) - get(gauss_newton, h)));
      BOOST_TEST(worst < 1e-6);
    }
  }
}

// angles_to_uv() of the solved angles gives the uv of abf_plus_plus() (same default pins), and
// the iteration callback sees every step.
BOOST_AUTO_TEST_CASE(angles_to_uv_and_callback)
{
  Mesh m = read_mesh(data_file("nefertiti.off"));
  Uv uv = fresh_uv(m), uv2 = fresh_uv(m, "v:uv2");
  Angles angles = fresh_angles(m, "h:angles");
  std::vector<double> gradients;
  const MP::Angle_space_result r =
    MP::abf_plus_plus(m, uv, MP::parameters::corner_angle_map(angles).iteration_callback([&](std::size_t k, double g) {
      BOOST_TEST(k == gradients.size() + 1);
      gradients.push_back(g);
    }));
  check_converged(r);
  BOOST_TEST(gradients.size() == r.iterations);
  BOOST_TEST(gradients.back() == r.gradient_norm);
  const MP::Result c = MP::angles_to_uv(m, angles, uv2);
  BOOST_REQUIRE_MESSAGE(bool(c), c.message());
  double worst = 0;
  for(auto v : vertices(m))
    worst = std::max({worst, std::abs(get(uv, v).x() - get(uv2, v).x()), std::abs(get(uv, v).y() - get(uv2, v).y())});
  BOOST_TEST(worst < 1e-12);
  // the uv triangles have the solved angles
  double angle_gap = 0;
  for(auto h : halfedges(m))
    if(!is_border(h, m)) angle_gap = std::max(angle_gap, std::abs(corner_angle_uv(m, uv, h) - get(angles, h)));
  BOOST_TEST(angle_gap < 1e-7);
}

// A needle triangle and a spike of very high curvature: a clear status, never NaN.
BOOST_AUTO_TEST_CASE(needles_and_spikes)
{
  // a spike: the center of a disk lifted high above its ring
  Mesh spike = make_disk(6, [](double x, double y) { return x * x + y * y < 1e-12 ? 20. : 0.; });
  // a needle: one vertex of the first ring pulled almost onto its neighbour
  // on a saddle, so that the angles have to move
  auto saddle = [](double x, double y) { return 0.3 * (x * x - y * y); };
  Mesh needle = make_disk(6, saddle);
  {
    const auto v1 = *std::next(vertices(needle).begin()), v2 = *std::next(vertices(needle).begin(), 2);
    const Point_3 a = needle.point(v1), b = needle.point(v2);
    const double x = b.x() + 1e-7 * (a.x() - b.x()), y = b.y() + 1e-7 * (a.y() - b.y()) + 1e-9;
    needle.point(v1) = Point_3(x, y, saddle(x, y));
  }
  std::vector<Mesh> meshes = {spike, needle};
  meshes.push_back(read_mesh(data_file("three_peaks.off")));
  if(shared_meshes_available()) meshes.push_back(read_mesh(shared_file("camelhead.off")));
  int k = 0;
  for(Mesh& m : meshes) {
    BOOST_TEST_CONTEXT("mesh " << k++)
    {
      Uv uv = fresh_uv(m);
      const MP::Angle_space_result r = MP::abf_plus_plus(m, uv);
      BOOST_TEST_MESSAGE(r.status() << ": " << r.message() << ", " << r.iterations << " iterations");
      BOOST_TEST((r.status() == MP::Status::Success || r.status() == MP::Status::Not_converged ||
                  r.status() == MP::Status::Degenerate_face));
      if(r.status() == MP::Status::Success || r.status() == MP::Status::Not_converged) {
        BOOST_TEST(all_uv_finite(m, uv));
        BOOST_TEST(std::isfinite(r.gradient_norm));
      }
      if(r) BOOST_TEST(r.validity->flipped_faces == 0u);
    }
  }
}

// Several border loops, and a Seam_mesh (a planar grid slit open: the angles are the planar
// ones, the map conformal).
BOOST_AUTO_TEST_CASE(several_borders_and_seam_mesh)
{
  Mesh holes = read_mesh(data_file("head_3_borders.off"));
  Uv uv = fresh_uv(holes);
  check_converged(MP::abf_plus_plus(holes, uv));

  using SM_edge = Mesh::Edge_index;
  using Seam = CGAL::Seam_mesh<Mesh, Mesh::Property_map<SM_edge, bool>, Mesh::Property_map<vertex_descriptor, bool>>;
  Mesh g = make_planar_grid(8);
  auto sem = g.add_property_map<SM_edge, bool>("e:seam", false).first;
  auto svm = g.add_property_map<vertex_descriptor, bool>("v:seam", false).first;
  Seam seam(g, sem, svm);
  auto at = [&](int i, int j) { return vertex_descriptor(std::size_t(j * 9 + i)); };
  for(int j = 0; j < 5; ++j) BOOST_REQUIRE(seam.add_seam(at(4, j), at(4, j + 1)));
  auto huv = g.add_property_map<Halfedge, Point_2>("h:uv").first;
  const MP::Angle_space_result r = MP::abf_plus_plus(seam, huv, MP::parameters::check_validity(MP::Validity_check::local));
  BOOST_REQUIRE_MESSAGE(bool(r), r.message());
  BOOST_TEST(r.validity->flipped_faces == 0u);
  BOOST_TEST(r.iterations <= 2u); // planar: the 3D angles meet every constraint
  BOOST_TEST(MP::distortion_metrics(seam, huv).conformal_distortion.max - 1 < 1e-8);
}

// A closed cow cut along one short path (cut_graph() of a genus-0 mesh) leaves the whole 4 pi
// of curvature to a slit: the Gauss-Newton steps run into the positivity safeguard and the
// multipliers grow tenfold per step. That is reported as a divergence, early; the longer
// distortion-driven cut then flattens without a flip.
BOOST_AUTO_TEST_CASE(divergence_is_reported)
{
  Mesh cow = read_mesh(data_file("cow.off"));
  BOOST_TEST_REQUIRE(num_faces(cow) > 0u);
  auto seams = cow.add_property_map<Mesh::Edge_index, bool>("e:cut", false).first;
  BOOST_REQUIRE(MP::cut_graph(cow, seams));
  auto run = [&]() {
    auto sem = cow.add_property_map<Mesh::Edge_index, bool>("e:seam", false).first;
    auto svm = cow.add_property_map<vertex_descriptor, bool>("v:seam", false).first;
    for(auto e : edges(cow)) put(sem, e, false);
    for(auto v : vertices(cow)) put(svm, v, false);
    CGAL::Seam_mesh<Mesh, decltype(sem), decltype(svm)> seam(cow, sem, svm);
    MP::add_seams(seam, cow, seams);
    auto huv = cow.add_property_map<Halfedge, Point_2>("h:uv").first;
    return MP::abf_plus_plus(seam, huv, MP::parameters::check_validity(MP::Validity_check::local));
  };
  const MP::Angle_space_result short_cut = run();
  // diverged, and (checked) not even locally injective: the map is invalid, and the message
  // also says why the iterations stopped
  BOOST_TEST((short_cut.status() == MP::Status::Not_converged || short_cut.status() == MP::Status::Invalid_map));
  BOOST_TEST(short_cut.message().find("diverges") != std::string::npos);
  BOOST_TEST(short_cut.iterations < 20u);
  BOOST_REQUIRE(MP::distortion_driven_cut(cow, seams));
  const MP::Angle_space_result long_cut = run();
  check_converged(long_cut);
}

// Zayer et al. 2003: with convex_border the border vertices that ABF++ makes reflex are
// constrained until none is, and the map of a disk is then bijective.
BOOST_AUTO_TEST_CASE(convex_border)
{
  Mesh m = read_mesh(data_file("nefertiti.off"));
  Uv uv = fresh_uv(m);
  check_converged(MP::abf_plus_plus(m, uv));
  BOOST_TEST(largest_border_angle_sum(m, uv) > std::numbers::pi + 1e-3); // reflex vertices: the test means something
  const MP::Angle_space_result r = MP::abf_plus_plus(m, uv, MP::parameters::convex_border(true));
  check_converged(r);
  BOOST_TEST(r.convex_border_constraints > 0u);
  BOOST_TEST(largest_border_angle_sum(m, uv) < std::numbers::pi);
  BOOST_TEST(r.is_bijective());
  Uv uv2 = fresh_uv(m, "v:uv2");
  const MP::Angle_space_result a = MP::abf(m, uv2, MP::parameters::convex_border(true));
  check_converged(a);
  BOOST_TEST(largest_border_angle_sum(m, uv2) < std::numbers::pi);
}

BOOST_AUTO_TEST_CASE(statuses)
{
  Mesh empty;
  Uv e_uv = fresh_uv(empty);
  BOOST_TEST(MP::abf_plus_plus(empty, e_uv).status() == MP::Status::Empty_mesh);
  BOOST_TEST(MP::abf(empty, e_uv).status() == MP::Status::Empty_mesh);

  Mesh closed;
  CGAL::make_tetrahedron(Point_3(0, 0, 0), Point_3(1, 0, 0), Point_3(0, 1, 0), Point_3(0, 0, 1), closed);
  Uv c_uv = fresh_uv(closed);
  BOOST_TEST(MP::abf_plus_plus(closed, c_uv).status() == MP::Status::No_border);

  Mesh m = read_mesh(data_file("nefertiti.off"));
  Uv uv = fresh_uv(m);
  BOOST_TEST(MP::abf_plus_plus(m, uv, MP::parameters::tolerance(-1.)).status() == MP::Status::Invalid_option);
  BOOST_TEST(MP::abf_plus_plus(m, uv, MP::parameters::angle_weights([](double) { return -1.; })).status() ==
             MP::Status::Invalid_option);
  BOOST_TEST(MP::abf(m, uv, MP::parameters::solver(MP::Eigen_simplicial_ldlt{})).status() ==
             MP::Status::Solver_not_applicable);
  BOOST_TEST(all_uv_finite(m, uv));
  BOOST_TEST(get(uv, *vertices(m).begin()) == Point_2(0, 0)); // nothing written on failure

  // one step is not enough: Not_converged, and the uv of that step are written
  const MP::Angle_space_result one = MP::abf_plus_plus(m, uv, MP::parameters::maximum_iterations(1));
  BOOST_TEST(one.status() == MP::Status::Not_converged);
  BOOST_TEST(one.iterations == 1u);
  BOOST_TEST(one.gradient_norm > 1e-6);
  BOOST_TEST(all_uv_finite(m, uv));
  BOOST_TEST(one.validity->flipped_faces == 0u);

  // uniform weights are an option: they converge too, to other angles
  check_converged(MP::abf_plus_plus(m, uv, MP::parameters::angle_weights([](double) { return 1.; })));

  // angles outside (0, pi)
  auto angles = fresh_angles(m, "h:angles");
  for(auto h : halfedges(m)) put(angles, h, std::numbers::pi / 3);
  put(angles, *halfedges(m).begin(), 0.);
  Uv uv2 = fresh_uv(m, "v:uv2");
  BOOST_TEST(MP::angles_to_uv(m, angles, uv2).status() == MP::Status::Non_positive_angle);
  BOOST_TEST(get(uv2, *vertices(m).begin()) == Point_2(0, 0));

  // the full steps leave (0, pi) on a mesh with needles; the shortened ones do not
  {
    Mesh devil = read_mesh(data_file("mannequin-devil.off"));
    Uv d_uv = fresh_uv(devil);
    BOOST_TEST(MP::abf_plus_plus(devil, d_uv, MP::parameters::keep_angles_positive(false).check_validity(false)).status() ==
               MP::Status::Non_positive_angle);
  }
}

// The negative pivots that decide ABF++'s Newton steps: the solver traits count them, and a
// solver that cannot (Plain_ldlt) gets Gauss-Newton steps only, which reach the same angles in
// more steps.
BOOST_AUTO_TEST_CASE(newton_steps_need_a_pivot_count)
{
  MP::Sparse_matrix definite(3, 3), indefinite(3, 3);
  for(int i = 0; i < 3; ++i) {
    definite.insert(i, i) = 1. + i;
    indefinite.insert(i, i) = i == 1 ? -2. : 1. + i;
  }
  MP::Eigen_simplicial_ldlt ldlt;
  BOOST_REQUIRE(ldlt.factor(definite));
  BOOST_TEST(ldlt.negative_pivots() == 0u);
  BOOST_TEST(ldlt.is_positive_definite());
  BOOST_REQUIRE(ldlt.factor(indefinite));
  BOOST_TEST(ldlt.negative_pivots() == 1u);
  BOOST_TEST(!ldlt.is_positive_definite());
  MP::Default_solver solver;
  solver.set_symmetric(true);
  BOOST_REQUIRE(solver.factor(indefinite));
  BOOST_TEST(solver.negative_pivots() == 1u);
  solver.symmetric.supernodal_threshold = 1; // CHOLMOD's LL^T when it is there: it cannot count
  if(!solver.factor(indefinite)) BOOST_TEST(solver.negative_pivots() == std::numeric_limits<std::size_t>::max());
  BOOST_REQUIRE(solver.factor(definite));
  BOOST_TEST(solver.negative_pivots() == 0u);
  BOOST_TEST(solver.is_positive_definite());

  Mesh m = read_mesh(data_file("three_peaks.off"));
  Uv uv = fresh_uv(m), uv2 = fresh_uv(m, "v:uv2");
  Angles newton = fresh_angles(m, "h:newton"), gauss_newton = fresh_angles(m, "h:gauss_newton");
  const MP::Angle_space_result a = MP::abf_plus_plus(m, uv, MP::parameters::corner_angle_map(newton));
  const MP::Angle_space_result b =
    MP::abf_plus_plus(m, uv2, MP::parameters::corner_angle_map(gauss_newton).solver(Plain_ldlt{}));
  check_converged(a);
  check_converged(b);
  BOOST_TEST(a.newton_steps >= 1u);
  BOOST_TEST(b.newton_steps == 0u);
  BOOST_TEST(a.iterations < b.iterations);
  double worst = 0;
  for(auto h : halfedges(m))
    if(!is_border(h, m)) worst = std::max(worst, std::abs(get(newton, h) - get(gauss_newton, h)));
  BOOST_TEST(worst < 1e-6);
}

// The conversion's system is solved in its Hermitian form by the default solver, as the real
// one by a solver without it: the same uv.
BOOST_AUTO_TEST_CASE(angles_to_uv_hermitian_and_real)
{
  Mesh m = read_mesh(data_file("nefertiti.off"));
  Uv uv = fresh_uv(m), uv2 = fresh_uv(m, "v:uv2");
  Angles angles = fresh_angles(m, "h:angles");
  check_converged(MP::abf_plus_plus(m, uv, MP::parameters::corner_angle_map(angles)));
  const MP::Result a = MP::angles_to_uv(m, angles, uv);
  const MP::Result b = MP::angles_to_uv(m, angles, uv2, MP::parameters::solver(Plain_ldlt{}));
  BOOST_REQUIRE_MESSAGE(bool(a), a.message());
  BOOST_REQUIRE_MESSAGE(bool(b), b.message());
  BOOST_TEST(a.solver == "Eigen SimplicialLDLT (complex Hermitian)");
  BOOST_TEST(b.solver == "plain LDLT");
  double worst = 0, size = 0;
  for(auto v : vertices(m)) {
    worst = std::max({worst, std::abs(get(uv, v).x() - get(uv2, v).x()), std::abs(get(uv, v).y() - get(uv2, v).y())});
    size = std::max({size, std::abs(get(uv, v).x()), std::abs(get(uv, v).y())});
  }
  BOOST_TEST(worst < 1e-10 * size);
}

BOOST_AUTO_TEST_SUITE_END()

// Circle patterns (Kharevych, Springborn & Schröder 2006): a developable mesh whose triangulation
// is Delaunay unrolls isometrically up to a similarity, the uv meet the angles of the pattern (and
// so its intersection angles), no face flips on the open disks, bad input has a status.
BOOST_AUTO_TEST_SUITE(circle_patterns)

namespace {

// A developable strip on a cylinder of radius 1: rulings i = 0..nu at azimuth i * dt, vertices
// on ruling i at heights (j + (i % 2) / 2) h (+ a jitter), j = 0..nv. Each triangle has its
// corners on two neighbouring rulings, which are parallel lines: the strip between them is
// planar, so the piecewise-linear surface is developable, and its unrolling puts ruling i at
// x = i * chord, heights kept. With chord = h sqrt(3) / 2 the triangles are nearly equilateral,
// Delaunay with a wide margin.
Mesh staggered_cylinder(int nu, int nv, double jitter, std::vector<Point_2>& unrolled)
{
  Mesh m;
  const double h = 1. / nv, chord = h * std::sqrt(3.) / 2, dt = 2 * std::asin(chord / 2);
  std::vector<std::vector<vertex_descriptor>> ruling(std::size_t(nu + 1));
  unsigned seed = 12345;
  auto random = [&seed]() { // in [-1, 1]
    seed = seed * 1103515245u + 12345u;
    return double((seed >> 8) & 0xffff) / 32767.5 - 1.;
  };
  for(int i = 0; i <= nu; ++i)
    for(int j = 0; j <= nv; ++j) {
      const double z = (j + 0.5 * (i % 2)) * h + (j > 0 && j < nv ? jitter * h * random() : 0.);
      ruling[std::size_t(i)].push_back(m.add_vertex(Point_3(std::cos(i * dt), std::sin(i * dt), z)));
      unrolled.push_back(Point_2(i * chord, z));
    }
  auto z_of = [&](vertex_descriptor v) { return m.point(v).z(); };
  for(int i = 0; i < nu; ++i) { // the zigzag between rulings i and i + 1
    const auto& L = ruling[std::size_t(i)];
    const auto& R = ruling[std::size_t(i + 1)];
    std::size_t a = 0, b = 0;
    while(a + 1 < L.size() || b + 1 < R.size()) {
      const bool left = b + 1 == R.size() || (a + 1 < L.size() && z_of(L[a + 1]) < z_of(R[b + 1]));
      if(left) m.add_face(L[a], R[b], L[a + 1]), ++a;
      else m.add_face(L[a], R[b], R[b + 1]), ++b;
    }
  }
  return m;
}

// the largest |uv angle - pattern angle| over the corners
double largest_angle_error(const Mesh& m, const Uv& uv, const Angles& angles)
{
  double worst = 0;
  for(auto h : halfedges(m))
    if(!is_border(h, m)) worst = std::max(worst, std::abs(corner_angle_uv(m, uv, h) - get(angles, h)));
  return worst;
}

// max / min - 1 of the ratio of uv to 3D edge lengths: 0 for a map that is a similarity
double length_ratio_spread(const Mesh& m, const Uv& uv)
{
  double lo = std::numeric_limits<double>::infinity(), hi = 0;
  for(auto e : edges(m)) {
    const auto h = halfedge(e, m);
    const double l3 = std::sqrt(CGAL::squared_distance(m.point(source(h, m)), m.point(target(h, m))));
    const double l2 = std::sqrt(CGAL::squared_distance(get(uv, source(h, m)), get(uv, target(h, m))));
    lo = std::min(lo, l2 / l3);
    hi = std::max(hi, l2 / l3);
  }
  return hi / lo - 1;
}

void check_pattern(const Mesh& m, const Uv& uv, const Angles& angles, const MP::Circle_patterns_result& r)
{
  BOOST_REQUIRE_MESSAGE(bool(r), r.message());
  BOOST_TEST(r.gradient_norm < 1e-10);
  BOOST_TEST(r.smallest_intersection_angle > 0);
  BOOST_TEST(r.intersection_angle_residual < 1e-12);
  BOOST_TEST(r.triangle_residual < 1e-9);
  BOOST_TEST(r.planarity_residual < 1e-9);
  BOOST_TEST(r.reconstruction_residual < 1e-9);
  BOOST_REQUIRE(r.validity.has_value());
  BOOST_TEST(r.validity->flipped_faces == 0u);
  BOOST_TEST(r.validity->degenerate_uv_faces == 0u);
  // the uv angles are those of the pattern, so the intersection angles pi - alpha_k - alpha_l
  // of the uv are its theta to twice this
  const double err = largest_angle_error(m, uv, angles);
  BOOST_TEST_MESSAGE("largest uv angle error " << err << ", " << r.iterations << " Newton steps, "
                                               << r.angle_rounds << " active-set rounds, "
                                               << r.delaunay_constraints << " Delaunay, "
                                               << r.positivity_constraints << " positivity constraints, "
                                               << (r.optimal_angles ? "optimal" : "feasible") << " angles");
  BOOST_TEST(err < 5e-10);
}

} // namespace

BOOST_AUTO_TEST_CASE(developable_mesh_unrolls_isometrically)
{
  for(double jitter : {0., 0.15}) {
    BOOST_TEST_CONTEXT("jitter " << jitter)
    {
      std::vector<Point_2> unrolled;
      Mesh m = staggered_cylinder(24, 16, jitter, unrolled);
      const std::vector<Point_3> before(m.points().begin(), m.points().end());
      Uv uv = fresh_uv(m);
      Angles angles = fresh_angles(m, "h:pattern");
      const MP::Circle_patterns_result r = MP::circle_patterns(m, uv, MP::parameters::corner_angle_map(angles));
      check_pattern(m, uv, angles, r);
      BOOST_TEST(r.delaunay_constraints == 0u);
      BOOST_TEST(r.positivity_constraints == 0u);
      BOOST_TEST(r.optimal_angles);
      const double spread = length_ratio_spread(m, uv);
      BOOST_TEST_MESSAGE("edge length ratio spread " << spread);
      BOOST_TEST(spread < 1e-9);
      BOOST_TEST(std::equal(before.begin(), before.end(), m.points().begin())); // not modified
    }
  }
}

// The grid cylinder of analytic_meshes.h is developable too, but its diagonals are not strictly
// Delaunay (two right angles face each diagonal, theta = 0): the margin moves the angles, the
// active set holds the diagonals at pi - 1e-3, and the map is nearly, not exactly, isometric.
BOOST_AUTO_TEST_CASE(degenerate_delaunay_edges)
{
  auto cyl = make_cylinder_patch(12, 8);
  Mesh& m = cyl.mesh;
  Uv uv = fresh_uv(m);
  Angles angles = fresh_angles(m, "h:pattern");
  const MP::Circle_patterns_result r = MP::circle_patterns(m, uv, MP::parameters::corner_angle_map(angles));
  check_pattern(m, uv, angles, r);
  BOOST_TEST(r.delaunay_constraints > 0u);
  BOOST_TEST(r.smallest_intersection_angle >= 1e-2 - 1e-12);
  const double spread = length_ratio_spread(m, uv);
  BOOST_TEST_MESSAGE("edge length ratio spread " << spread);
  BOOST_TEST(spread < 0.1); // 0.056 measured
}

BOOST_AUTO_TEST_CASE(open_disks_of_data)
{
  for(const char* name : {"cat_head.obj", "blob.off", "nefertiti.off", "three_peaks.off", "hemisphere.obj",
                          "mushroom.off", "maze.obj", "mannequin-devil.off"}) {
    BOOST_TEST_CONTEXT(name)
    {
      Mesh m = read_mesh(data_file(name));
      BOOST_REQUIRE(num_faces(m) > 0u);
      Uv uv = fresh_uv(m);
      Angles angles = fresh_angles(m, "h:pattern");
      const MP::Circle_patterns_result r = MP::circle_patterns(
        m, uv, MP::parameters::corner_angle_map(angles).check_validity(MP::Validity_check::local));
      BOOST_TEST_MESSAGE(name << ": " << r.message() << ", " << r.total_time() << " s");
      check_pattern(m, uv, angles, r);
      BOOST_TEST(r.validity->non_injective_vertices == 0u);
    }
  }
}

BOOST_AUTO_TEST_CASE(shared_open_disks, *boost::unit_test::precondition(shared_set_present{}))
{
  for(const std::string& file : shared_only_open_disks()) {
    BOOST_TEST_CONTEXT(file)
    {
      Mesh m = read_mesh(file);
      BOOST_REQUIRE(num_faces(m) > 0u);
      Uv uv = fresh_uv(m);
      Angles angles = fresh_angles(m, "h:pattern");
      const MP::Circle_patterns_result r = MP::circle_patterns(
        m, uv, MP::parameters::corner_angle_map(angles).check_validity(MP::Validity_check::local));
      BOOST_TEST_MESSAGE(file << ": " << r.message() << ", " << r.total_time() << " s");
      check_pattern(m, uv, angles, r);
    }
  }
}

// Several border loops: the pattern is computed as on a disk, but its flat metric may turn or
// shift around a hole, and the layout is the least-squares fit of its angles (0.31 radians off at
// worst on head_3_borders.off), without a flip here. A Seam_mesh: the developable strip slit along
// a ruling from its bottom border, which unrolls isometrically (the slit closed again).
BOOST_AUTO_TEST_CASE(several_borders_and_seam_mesh)
{
  Mesh holes = read_mesh(data_file("head_3_borders.off"));
  Uv uv = fresh_uv(holes);
  Angles angles = fresh_angles(holes, "h:pattern");
  const MP::Circle_patterns_result h = MP::circle_patterns(holes, uv, MP::parameters::corner_angle_map(angles));
  BOOST_REQUIRE_MESSAGE(bool(h), h.message());
  BOOST_TEST(h.gradient_norm < 1e-10);
  BOOST_TEST(h.reconstruction_residual < 1e-9);
  BOOST_TEST(h.validity->flipped_faces == 0u);
  BOOST_TEST_MESSAGE("head_3_borders.off: largest uv angle error " << largest_angle_error(holes, uv, angles));

  using SM_edge = Mesh::Edge_index;
  using Seam = CGAL::Seam_mesh<Mesh, Mesh::Property_map<SM_edge, bool>, Mesh::Property_map<vertex_descriptor, bool>>;
  std::vector<Point_2> unrolled;
  const int nv = 16;
  Mesh g = staggered_cylinder(24, nv, 0.1, unrolled);
  auto sem = g.add_property_map<SM_edge, bool>("e:seam", false).first;
  auto svm = g.add_property_map<vertex_descriptor, bool>("v:seam", false).first;
  Seam seam(g, sem, svm);
  auto at = [&](int i, int j) { return vertex_descriptor(std::size_t(i * (nv + 1) + j)); };
  for(int j = 0; j < 6; ++j) BOOST_REQUIRE(seam.add_seam(at(12, j), at(12, j + 1)));
  auto huv = g.add_property_map<Halfedge, Point_2>("h:uv").first;
  // The exact unrolling closes the slit again: its two sides overlap, and the fan of its tip
  // winds 2 pi, a fold in rounding. So the local check, and Invalid_map is expected.
  const MP::Circle_patterns_result r =
    MP::circle_patterns(seam, huv, MP::parameters::check_validity(MP::Validity_check::local));
  BOOST_TEST_MESSAGE("seam mesh: " << r.message());
  BOOST_TEST((r || r.status() == MP::Status::Invalid_map));
  BOOST_TEST(r.gradient_norm < 1e-10);
  BOOST_TEST(r.validity->flipped_faces == 0u);
  BOOST_TEST(r.delaunay_constraints == 0u);
  const double conformal = MP::distortion_metrics(seam, huv).conformal_distortion.max - 1;
  BOOST_TEST_MESSAGE("seam mesh: largest conformal distortion - 1 = " << conformal);
  BOOST_TEST(conformal < 1e-8);
}

BOOST_AUTO_TEST_CASE(statuses)
{
  Mesh empty;
  Uv e_uv = fresh_uv(empty);
  BOOST_TEST(MP::circle_patterns(empty, e_uv).status() == MP::Status::Empty_mesh);

  Mesh closed;
  CGAL::make_tetrahedron(Point_3(0, 0, 0), Point_3(1, 0, 0), Point_3(0, 1, 0), Point_3(0, 0, 1), closed);
  Uv c_uv = fresh_uv(closed);
  BOOST_TEST(MP::circle_patterns(closed, c_uv).status() == MP::Status::No_border);

  Mesh quads = read_mesh(data_file("cube_quad.off"));
  Uv q_uv = fresh_uv(quads);
  BOOST_TEST(MP::circle_patterns(quads, q_uv).status() != MP::Status::Success);

  Mesh m = read_mesh(data_file("nefertiti.off"));
  Uv uv = fresh_uv(m);
  BOOST_TEST(MP::circle_patterns(m, uv, MP::parameters::tolerance(0.)).status() == MP::Status::Invalid_option);
  BOOST_TEST(MP::circle_patterns(m, uv, MP::parameters::convex_border(true)).status() == MP::Status::Invalid_option);
  BOOST_TEST(MP::circle_patterns(m, uv, MP::parameters::angle_weights([](double) { return -1.; })).status() ==
             MP::Status::Invalid_option);
  BOOST_TEST(get(uv, *vertices(m).begin()) == Point_2(0, 0)); // nothing written on failure

  // one Newton step: Not_converged, the uv of that step written
  const MP::Circle_patterns_result one = MP::circle_patterns(m, uv, MP::parameters::maximum_iterations(1));
  BOOST_TEST(one.status() == MP::Status::Not_converged);
  BOOST_TEST(one.iterations == 1u);
  BOOST_TEST(all_uv_finite(m, uv));

  // a zero-area face: the mollified lengths give it angles, and the map is computed
  Mesh z = read_mesh(data_file("degtri_sliding.off"));
  Uv z_uv = fresh_uv(z);
  const MP::Circle_patterns_result zr = MP::circle_patterns(z, z_uv);
  BOOST_TEST_MESSAGE("degtri_sliding.off: " << zr.message());
  BOOST_TEST((zr || zr.status() == MP::Status::Invalid_map));
  BOOST_TEST(all_uv_finite(z, z_uv));
}

BOOST_AUTO_TEST_SUITE_END()

// ABF++ with cones (abf_plus_plus_with_cones()): the angles solved on the uncut mesh with the
// cone angles in their sums, laid out on the mesh cut through the cones.
namespace {

using Corner_uv = Mesh::Property_map<Mesh::Halfedge_index, Point_2>;
using Cones = std::vector<std::pair<Mesh::Vertex_index, double>>;



// The largest |uv corner angle - 3D corner angle| of a corner map.
double corner_angle_change(const Mesh& m, const Corner_uv& uv)
{
  double worst = 0;
  for(auto h : halfedges(m))
    if(!is_border(h, m))
      worst = std::max(worst, std::abs(angle_2(get(uv, h), get(uv, prev(h, m)), get(uv, next(h, m))) - corner_angle_3d(m, h)));
  return worst;
}

// A map with cones: written, converged, constraints met, seamless up to rotation, no flipped face.
void check_abf_cone_map(const Cones& cones, const MP::Cone_angle_space_result& r, double seam_bound)
{
  BOOST_TEST_MESSAGE(r.outcome << "; " << r.iterations << " iterations, " << r.cut_edges << " seam edges, seam residual "
                               << r.seam_residual << " (uv diagonal " << r.uv_diagonal << "), cone angle residual "
                               << r.cone_angle_residual << ", quarter-turn residual " << r.quarter_turn_residual);
  BOOST_REQUIRE(uv_written(r));
  BOOST_TEST(r.status() == MP::Status::Success);
  BOOST_TEST(r.cones == cones.size());
  BOOST_TEST(r.cut_edges > 0u);
  BOOST_TEST(r.planarity_residual < 1e-8);
  BOOST_TEST(r.reconstruction_residual < 1e-8);
  BOOST_TEST(r.seam_residual < seam_bound * r.uv_diagonal);
  BOOST_TEST(r.cone_angle_residual < 1e-6);
  BOOST_REQUIRE(r.validity.has_value());
  BOOST_TEST(r.validity->flipped_faces == 0u);
  BOOST_TEST(r.validity->degenerate_uv_faces == 0u);
}

} // namespace

BOOST_AUTO_TEST_SUITE(abf_plus_plus_with_cones)

BOOST_AUTO_TEST_CASE(cube_with_right_angle_cones_unfolds_isometrically)
{
  const int n = 4;
  Mesh m = make_grid_cube(n);
  const Cones corners = grid_cube_corner_cones(m, n);
  BOOST_REQUIRE(corners.size() == 8u);
  Corner_uv uv = fresh_corner_uv(m, "h:uv");
  const MP::Cone_angle_space_result r = MP::abf_plus_plus_with_cones(m, corners, uv);
  check_abf_cone_map(corners, r, 1e-9);
  BOOST_TEST(r.cone_angle_residual < 1e-9);
  BOOST_TEST(corner_angle_change(m, uv) < 1e-9); // the cube's net
  // quarter turns across the seams, the eight corners cones of index 1/4
  BOOST_TEST(r.quarter_turn_residual < 1e-9 * r.uv_diagonal);
  const auto s = MP::check_seamlessness(m, uv);
  BOOST_TEST(s.singularities.size() == 8u);
  for(const auto& c : s.singularities) BOOST_TEST(std::abs(c.index - 0.25) < 1e-9);
}

BOOST_AUTO_TEST_CASE(placed_cones_on_a_closed_mesh_and_a_disk)
{
  {
    // the cow, closed: with six cones the map is bijective (with eight, whose angles reach
    // 15.5 radians at a vertex of valence 7, the iteration diverges)
    Mesh m = read_mesh(data_file("cow.off"));
    BOOST_REQUIRE(!is_empty(m));
    Cones cones;
    BOOST_REQUIRE(MP::place_cones(m, 6, std::back_inserter(cones)));
    Corner_uv uv = fresh_corner_uv(m, "h:uv");
    const MP::Cone_angle_space_result r = MP::abf_plus_plus_with_cones(m, cones, uv);
    check_abf_cone_map(cones, r, 1e-9);
    BOOST_TEST(r.is_bijective());
  }
  {
    // a disk with cones inside, cut to its border
    Mesh m = read_mesh(data_file("nefertiti.off"));
    BOOST_REQUIRE(!is_empty(m));
    Cones cones;
    BOOST_REQUIRE(MP::place_cones(m, 3, std::back_inserter(cones)));
    Corner_uv uv = fresh_corner_uv(m, "h:uv");
    const MP::Cone_angle_space_result r = MP::abf_plus_plus_with_cones(m, cones, uv);
    check_abf_cone_map(cones, r, 1e-9);
    BOOST_TEST(r.is_bijective());
  }
}

BOOST_AUTO_TEST_CASE(placed_cones_on_shared_closed_meshes, *boost::unit_test::precondition(shared_set_present{}))
{
  for(const char* name : {"bunny.off", "spot.obj"})
    BOOST_TEST_CONTEXT(name)
    {
      Mesh m = read_mesh(shared_file(name));
      BOOST_REQUIRE(!is_empty(m));
      Cones cones;
      BOOST_REQUIRE(MP::place_cones(m, 8, std::back_inserter(cones)));
      Corner_uv uv = fresh_corner_uv(m, "h:uv");
      const MP::Cone_angle_space_result r = MP::abf_plus_plus_with_cones(m, cones, uv);
      check_abf_cone_map(cones, r, 1e-9);
      BOOST_TEST(r.is_bijective());
    }
}

BOOST_AUTO_TEST_CASE(bad_cones_and_options_are_refused)
{
  const int n = 3;
  Mesh cube = make_grid_cube(n);
  Corner_uv uv = fresh_corner_uv(cube, "h:uv");
  const Cones corners = grid_cube_corner_cones(cube, n);
  auto status = [&](const Mesh& m, const Cones& c) { return MP::abf_plus_plus_with_cones(m, c, uv).status(); };
  Cones wrong = corners;
  wrong[0].second = std::numbers::pi; // Gauss-Bonnet broken
  BOOST_TEST(status(cube, wrong) == MP::Status::Invalid_option);
  BOOST_TEST(status(cube, Cones(corners.begin(), corners.begin() + 2)) == MP::Status::Invalid_option);
  wrong = corners;
  wrong[0].second = -1, wrong[1].second += 1 + 1.5 * std::numbers::pi; // the sum is right, an angle is not
  BOOST_TEST(status(cube, wrong) == MP::Status::Invalid_option);
  wrong = corners;
  wrong[0].second = std::numeric_limits<double>::quiet_NaN();
  BOOST_TEST(status(cube, wrong) == MP::Status::Invalid_option);
  wrong = corners;
  wrong.push_back({corners[0].first, 2 * std::numbers::pi}); // twice
  BOOST_TEST(status(cube, wrong) == MP::Status::Invalid_option);
  wrong = corners; // a cone angle of more than pi per corner, the sum and the others right
  const auto around = CGAL::halfedges_around_target(corners[0].first, cube);
  const double too_wide = std::numbers::pi * double(std::distance(around.begin(), around.end())) + 0.1;
  for(std::size_t k = 1; k < wrong.size(); ++k) wrong[k].second -= (too_wide - wrong[0].second) / double(wrong.size() - 1);
  wrong[0].second = too_wide;
  BOOST_TEST(std::all_of(wrong.begin(), wrong.end(), [](const auto& c) { return c.second > 0; }));
  const MP::Cone_angle_space_result wide = MP::abf_plus_plus_with_cones(cube, wrong, uv);
  BOOST_TEST(wide.status() == MP::Status::Invalid_option);
  BOOST_TEST(wide.message().find("corners") != std::string::npos, wide.message());
  BOOST_TEST(MP::abf_plus_plus_with_cones(cube, corners, uv, MP::parameters::convex_border(true)).status() ==
             MP::Status::Invalid_option);
  BOOST_TEST(MP::abf_plus_plus_with_cones(cube, corners, uv, MP::parameters::repair_flips(true)).status() ==
             MP::Status::Invalid_option);
  BOOST_TEST(MP::abf_plus_plus_with_cones(cube, corners, uv, MP::parameters::tolerance(0.)).status() ==
             MP::Status::Invalid_option);
  // a cone on the border of a disk
  Mesh disk = read_mesh(data_file("nefertiti.off"));
  Corner_uv disk_uv = fresh_corner_uv(disk, "h:uv");
  Mesh::Vertex_index on_border;
  for(auto v : vertices(disk))
    if(is_border(v, disk)) on_border = v;
  BOOST_TEST(MP::abf_plus_plus_with_cones(disk, Cones{{on_border, std::numbers::pi}}, disk_uv).status() ==
             MP::Status::Invalid_option);
  // the wrong topology: a torus, a mesh with three borders, quads
  Mesh torus = read_mesh(data_file("torus.obj"));
  Corner_uv torus_uv = fresh_corner_uv(torus, "h:uv");
  BOOST_TEST(MP::abf_plus_plus_with_cones(torus, Cones{}, torus_uv).status() == MP::Status::Not_a_sphere);
  Mesh head = read_mesh(data_file("head_3_borders.off"));
  Corner_uv head_uv = fresh_corner_uv(head, "h:uv");
  BOOST_TEST(MP::abf_plus_plus_with_cones(head, Cones{}, head_uv).status() == MP::Status::Several_borders);
  Mesh quads = read_mesh(data_file("cube_quad.off"));
  Corner_uv quads_uv = fresh_corner_uv(quads, "h:uv");
  BOOST_TEST(MP::abf_plus_plus_with_cones(quads, Cones{}, quads_uv).status() == MP::Status::Not_triangle_mesh);
  // nothing was written by the refused calls, and the input is unchanged
  for(auto h : halfedges(cube)) BOOST_TEST_REQUIRE(get(uv, h) == Point_2(0, 0));
  for(auto h : halfedges(disk)) BOOST_TEST_REQUIRE(get(disk_uv, h) == Point_2(0, 0));
  const Mesh before = make_grid_cube(n);
  BOOST_REQUIRE(MP::abf_plus_plus_with_cones(cube, corners, uv));
  for(auto v : vertices(cube)) BOOST_TEST_REQUIRE(cube.point(v) == before.point(v));
}

BOOST_AUTO_TEST_SUITE_END()
