// Spherical maps of closed genus-0 meshes (course §8.1): the exact spherical judge on made maps,
// the conformality of the stereographic map on a round sphere, the Möbius normalization, the two
// hemispheres on round spheres and the cow, the multiresolution map of Praun & Hoppe, the methods on the repository's cow and on the
// shared closed genus-0 meshes, and the status of the meshes that are not spheres.
#include "analytic_meshes.h"

#include <CGAL/Mesh_parameterization/sphere.h>
#include <CGAL/Mesh_parameterization/fixed_border/weights/mean_value_weights.h>
#include <CGAL/Mesh_parameterization/fixed_border/weights/uniform_weights.h>

#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <utility>
#include <vector>

namespace MP = CGAL::Mesh_parameterization;

namespace {

using namespace mp_test;
using Sphere_map = Mesh::Property_map<vertex_descriptor, Point_3>;

Sphere_map fresh_sphere_map(Mesh& m)
{
  auto s = m.add_property_map<vertex_descriptor, Point_3>("v:sphere", Point_3(0, 0, 0)).first;
  for(auto v : vertices(m)) put(s, v, Point_3(0, 0, 0));
  return s;
}

double dot(const Point_3& a, const Point_3& b) { return a.x() * b.x() + a.y() * b.y() + a.z() * b.z(); }

// How far the map is from a rotation: the largest change of the dot product of a vertex with
// two fixed ones, whose images a rotation keeps.
double distance_to_a_rotation(const Mesh& m, const Sphere_map& s)
{
  double err = 0;
  for(auto v : vertices(m))
    for(auto w : {*vertices(m).begin(), *std::next(vertices(m).begin(), 5)})
      err = std::max(err, std::abs(dot(m.point(v), m.point(w)) - dot(get(s, v), get(s, w))));
  return err;
}

// The area centroid of the faces on the sphere, as mobius_centering() documents it, written
// again here: each face weighs its 3D area and sits at the projection of the mean of its images.
double area_centroid_norm(const Mesh& m, const Sphere_map& s)
{
  std::array<double, 3> mu{0, 0, 0};
  double total = 0;
  for(auto f : faces(m)) {
    std::vector<vertex_descriptor> c;
    for(auto v : CGAL::vertices_around_face(halfedge(f, m), m)) c.push_back(v);
    const double area = std::sqrt(CGAL::squared_area(m.point(c[0]), m.point(c[1]), m.point(c[2])));
    const auto q = CGAL::ORIGIN + ((get(s, c[0]) - CGAL::ORIGIN) + (get(s, c[1]) - CGAL::ORIGIN) + (get(s, c[2]) - CGAL::ORIGIN));
    const double n = std::sqrt(dot(q, q));
    mu[0] += area * q.x() / n, mu[1] += area * q.y() / n, mu[2] += area * q.z() / n;
    total += area;
  }
  return std::sqrt(mu[0] * mu[0] + mu[1] * mu[1] + mu[2] * mu[2]) / total;
}

// The equilibrium of spherical barycentric coordinates with uniform weights, written again here:
// the largest tangential part at x_i of the mean of x_j - x_i over the neighbours, relative to
// the mean length of the edges on the sphere (chords). Zero exactly when every point is, up to a
// radial component, the mean of its neighbours.
double uniform_equilibrium_residual(const Mesh& m, const Sphere_map& s)
{
  auto vec = [&](vertex_descriptor v) { return Eigen::Vector3d(get(s, v).x(), get(s, v).y(), get(s, v).z()); };
  double largest = 0, length = 0;
  std::size_t edges = 0;
  for(auto v : vertices(m)) {
    const Eigen::Vector3d x = vec(v).normalized();
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    std::size_t degree = 0;
    for(auto h : CGAL::halfedges_around_target(halfedge(v, m), m)) {
      const Eigen::Vector3d y = vec(source(h, m)).normalized();
      mean += y - x;
      length += (y - x).norm();
      ++degree, ++edges;
    }
    mean /= double(degree);
    largest = std::max(largest, (mean - mean.dot(x) * x).norm());
  }
  return largest / (length / double(edges));
}

// A method's result agrees with its verdict: a success is bijective and centred, a map found
// not bijective is Invalid_map, a bijective map stopped early is Not_converged.
boost::test_tools::assertion_result agrees_with_verdict(const MP::Spherical_result& r)
{
  boost::test_tools::assertion_result ok(
    (r.status() == MP::Status::Success && r.is_bijective()) ||
    (r.status() == MP::Status::Not_converged && r.is_bijective()) ||
    (r.status() == MP::Status::Invalid_map && (!r.is_bijective() || r.collapsed)));
  if(!ok) ok.message() << r.outcome << " (bijective " << r.is_bijective() << ")";
  return ok;
}

} // namespace

BOOST_AUTO_TEST_SUITE(sphere)

BOOST_AUTO_TEST_CASE(judge_accepts_the_round_sphere_and_finds_hand_made_flips)
{
  Mesh m = icosphere(2);
  Sphere_map s = fresh_sphere_map(m);
  for(auto v : vertices(m)) put(s, v, m.point(v));
  const auto ok = MP::check_spherical_validity(m, s);
  BOOST_TEST(ok.is_bijective());
  BOOST_TEST(ok.orientation == CGAL::POSITIVE);
  BOOST_TEST(ok.positive_faces == num_faces(m));
  BOOST_TEST(std::abs(ok.spherical_area - 4 * CGAL_PI) < 1e-9);
  BOOST_TEST(ok.largest_radius_error < 1e-15);

  // a vertex reflected through a neighbour: the faces of their edge turn the other way
  const vertex_descriptor v = *vertices(m).begin();
  const vertex_descriptor w = source(halfedge(v, m), m);
  const Point_3 p = m.point(v), q = m.point(w);
  put(s, v, Point_3(2 * q.x() - p.x(), 2 * q.y() - p.y(), 2 * q.z() - p.z()));
  const auto flipped = MP::check_spherical_validity(m, s);
  BOOST_TEST(!flipped.is_bijective());
  BOOST_TEST(flipped.flipped_faces.size() >= 2u);
  BOOST_TEST(flipped.flipped_area > 0);
  BOOST_TEST(flipped.degenerate_faces.empty());

  // a vertex on its neighbour: the two faces of their edge have collinear corners
  put(s, v, m.point(w));
  const auto degenerate = MP::check_spherical_validity(m, s);
  BOOST_TEST(!degenerate.is_bijective());
  BOOST_TEST(degenerate.degenerate_faces.size() == 2u);

  // the mirror image of the sphere is a bijection that turns every face the other way: the
  // majority is then NEGATIVE, and no face is flipped
  for(auto u : vertices(m)) put(s, u, Point_3(-m.point(u).x(), m.point(u).y(), m.point(u).z()));
  const auto mirror = MP::check_spherical_validity(m, s);
  BOOST_TEST(mirror.orientation == CGAL::NEGATIVE);
  BOOST_TEST(mirror.is_bijective());

  // twice around: every point sent to the point of twice its longitude covers the sphere twice
  for(auto u : vertices(m)) {
    const Point_3 q = m.point(u);
    const double r = std::hypot(q.x(), q.y()), phi = 2 * std::atan2(q.y(), q.x());
    put(s, u, Point_3(r * std::cos(phi), r * std::sin(phi), q.z()));
  }
  const auto twice = MP::check_spherical_validity(m, s);
  BOOST_TEST(!twice.is_bijective());
}

// Measured: mean conformal distortion 1.068 (max 1.97) on 5120 faces and 1.035 (max 2.02) on
// 20480 faces, the map 0.034 and 0.017 from a rotation: the discretization error halves when
// the edges do; the largest values are at the faces around the pole.
BOOST_AUTO_TEST_CASE(stereographic_map_of_the_round_sphere_is_conformal)
{
  double previous_error = 0;
  for(int levels : {4, 5}) {
    Mesh m = icosphere(levels);
    Sphere_map s = fresh_sphere_map(m);
    const MP::Spherical_result r = MP::stereographic_spherical_map(m, s);
    BOOST_TEST_REQUIRE(r.status() == MP::Status::Success, r.outcome);
    BOOST_TEST(r.is_bijective());
    BOOST_TEST(r.covering_degree == 1);
    BOOST_TEST(r.negative_weights == 0u);
    const double error = r.distortion.mean_conformal_distortion - 1;
    BOOST_TEST_MESSAGE(num_faces(m) << " faces: conformal distortion mean " << r.distortion.mean_conformal_distortion
                                    << ", max " << r.distortion.max_conformal_distortion << ", "
                                    << distance_to_a_rotation(m, s) << " from a rotation");
    BOOST_TEST(error < (levels == 4 ? 0.08 : 0.04));
    BOOST_TEST(r.distortion.max_conformal_distortion < 2.5);
    BOOST_TEST(distance_to_a_rotation(m, s) < (levels == 4 ? 0.045 : 0.025));
    if(levels == 5) BOOST_TEST(error < 0.6 * previous_error);
    previous_error = error;
  }
}

BOOST_AUTO_TEST_CASE(mobius_normalization_puts_the_area_centroid_at_the_centre)
{
  Mesh m = icosphere(3);
  Sphere_map s = fresh_sphere_map(m);
  // the round sphere boosted: the Möbius transformation that sends c to the centre
  const Eigen::Vector3d c(0.3, -0.2, 0.5);
  for(auto v : vertices(m)) {
    const Eigen::Vector3d x(m.point(v).x(), m.point(v).y(), m.point(v).z());
    const Eigen::Vector3d y = MP::internal::mobius_to_centre(c, x);
    put(s, v, Point_3(y[0], y[1], y[2]));
  }
  BOOST_TEST(area_centroid_norm(m, s) > 0.3);
  BOOST_TEST(MP::check_spherical_validity(m, s).is_bijective());
  const MP::Mobius_centering_result r = MP::mobius_centering(m, s);
  BOOST_TEST(r.converged);
  BOOST_TEST(r.initial_centroid_norm > 0.3);
  BOOST_TEST(r.centroid_norm <= 1e-9);
  BOOST_TEST(area_centroid_norm(m, s) <= 1e-9);
  BOOST_TEST(MP::check_spherical_validity(m, s).is_bijective());
  // the centred map of a symmetric mesh is unique up to a rotation: the boost is undone
  BOOST_TEST(distance_to_a_rotation(m, s) < 1e-6);

  // the stereographic map with and without the normalization
  const MP::Spherical_result centred = MP::stereographic_spherical_map(m, s);
  BOOST_TEST(centred.status() == MP::Status::Success);
  BOOST_TEST(area_centroid_norm(m, s) <= 1e-9);
  BOOST_TEST(centred.mobius_iterations > 0u);
  const MP::Spherical_result raw = MP::stereographic_spherical_map(m, s, MP::parameters::mobius_normalization(false));
  BOOST_TEST(raw.mobius_iterations == 0u);
  BOOST_TEST(area_centroid_norm(m, s) > 1e-4);
  // no step allowed: the map is written and bijective, but not centred
  const MP::Spherical_result stopped = MP::stereographic_spherical_map(m, s, MP::parameters::maximum_iterations(0));
  BOOST_TEST(stopped.status() == MP::Status::Not_converged);
  BOOST_TEST(stopped.is_bijective());
  BOOST_TEST(stopped.centroid_norm > 1e-4);
}

// The pole's face is where the caller says: before the normalization it covers the south pole,
// the image of the point at infinity; a face the mesh does not have is refused.
BOOST_AUTO_TEST_CASE(stereographic_pole_in_the_given_face)
{
  using face_descriptor = Mesh::Face_index;
  for(Mesh m : {icosphere(3), read_mesh(data_file("cow.off"))}) {
    BOOST_TEST_REQUIRE(!is_empty(m));
    const bool round = num_faces(m) == 1280;
    Sphere_map s = fresh_sphere_map(m);
    // whether the spherical triangle of f, counterclockwise seen from outside, contains the
    // south pole (all negative would be the north pole, in the antipodal triangle)
    auto covers_south_pole = [&](face_descriptor f) {
      std::vector<Kernel::Vector_3> p;
      for(auto v : CGAL::vertices_around_face(halfedge(f, m), m)) p.push_back(get(s, v) - CGAL::ORIGIN);
      const Kernel::Vector_3 south(0, 0, -1);
      auto side = [&](const Kernel::Vector_3& a, const Kernel::Vector_3& b) { return CGAL::determinant(a, b, south); };
      return side(p[0], p[1]) > 0 && side(p[1], p[2]) > 0 && side(p[2], p[0]) > 0;
    };
    for(std::size_t rank : {std::size_t(0), std::size_t(1000), std::size_t(num_faces(m) - 1)}) {
      const face_descriptor f = *std::next(faces(m).begin(), std::ptrdiff_t(rank));
      const auto np = MP::parameters::pole_face(f).mobius_normalization(false);
      const MP::Spherical_result r = MP::stereographic_spherical_map(m, s, np);
      // the cow's cotangent map may flip a few faces, wherever the pole is; the round sphere's not
      BOOST_TEST_REQUIRE((r.status() == MP::Status::Success || (!round && r.status() == MP::Status::Invalid_map)), r.outcome);
      BOOST_TEST(covers_south_pole(f), num_faces(m) << " faces, pole in face " << rank);
      if(r.status() == MP::Status::Success) {
        std::size_t covering = 0;
        for(auto g : faces(m)) covering += covers_south_pole(g) ? 1 : 0;
        BOOST_TEST(covering == 1u);
      }
      // spherical_map() passes it on
      (void)MP::spherical_map(m, s, np);
      BOOST_TEST(covers_south_pole(f));
    }
    const MP::Spherical_result beyond =
      MP::stereographic_spherical_map(m, s, MP::parameters::pole_face(face_descriptor(std::uint32_t(num_faces(m) + 5))));
    BOOST_TEST(beyond.status() == MP::Status::Invalid_option);
  }
}

BOOST_AUTO_TEST_CASE(gauss_seidel_map_of_the_round_sphere_is_bijective)
{
  Mesh m = icosphere(3);
  Sphere_map s = fresh_sphere_map(m);
  const MP::Spherical_result r = MP::spherical_map(m, s, MP::parameters::sphere_method(MP::Sphere_method::gauss_seidel));
  BOOST_TEST(r.status() == MP::Status::Success, r.outcome);
  BOOST_TEST(r.is_bijective());
  BOOST_TEST(!r.collapsed);
  BOOST_TEST(r.iterations > 0u);
  // stopped after a few sweeps: bijective, but the vertices still move
  const MP::Spherical_result early = MP::gauss_seidel_spherical_map(m, s, MP::parameters::maximum_iterations(3));
  BOOST_TEST(early.status() == MP::Status::Not_converged, early.outcome);
  BOOST_TEST(early.is_bijective());
  BOOST_TEST(early.iterations == 3u);
}

// data/cow.off: cotangent weights are negative across its obtuse angles and the default
// stereographic map folds (60 faces, measured); with uniform weights it is bijective; the
// relaxation folds the legs and horns and is stopped as a collapse (after 2040 sweeps).
BOOST_AUTO_TEST_CASE(each_method_on_the_cow_is_bijective_or_says_why)
{
  Mesh m = read_mesh(data_file("cow.off"));
  BOOST_TEST_REQUIRE(num_faces(m) == 5804u);
  Sphere_map s = fresh_sphere_map(m);
  const MP::Spherical_result cotangent = MP::spherical_map(m, s);
  BOOST_TEST(agrees_with_verdict(cotangent));
  BOOST_TEST(cotangent.status() == MP::Status::Invalid_map);
  BOOST_TEST(cotangent.flipped_faces > 0u);
  BOOST_TEST(cotangent.negative_weights > 0u);
  BOOST_TEST(MP::check_spherical_validity(m, s).flipped_faces.size() == cotangent.flipped_faces);

  const MP::Spherical_result uniform = MP::spherical_map(m, s, MP::parameters::weights(MP::Uniform_weights{}));
  BOOST_TEST(uniform.status() == MP::Status::Success, uniform.outcome);
  BOOST_TEST(uniform.is_bijective());
  BOOST_TEST(MP::check_spherical_validity(m, s).is_bijective());
  BOOST_TEST(area_centroid_norm(m, s) <= 1e-9);

  const MP::Spherical_result relaxed = MP::spherical_map(m, s, MP::parameters::sphere_method(MP::Sphere_method::gauss_seidel));
  BOOST_TEST(agrees_with_verdict(relaxed));
  BOOST_TEST(relaxed.status() == MP::Status::Invalid_map);
  BOOST_TEST(relaxed.collapsed);
  BOOST_TEST(relaxed.message().find("collapsed") != std::string::npos);
}

// Two hemispheres (Isenburg et al. 2001): a bijection on the round sphere, from the icosahedron
// up, and on the cow; without the Möbius normalization, the loop's vertices are on the equator
// and the faces above it have about half the surface area.
BOOST_AUTO_TEST_CASE(two_hemispheres_map_is_bijective)
{
  const auto two_hemispheres = MP::parameters::sphere_method(MP::Sphere_method::two_hemispheres);
  for(int levels : {0, 2, 4}) {
    Mesh m = icosphere(levels);
    Sphere_map s = fresh_sphere_map(m);
    const MP::Spherical_result r = MP::spherical_map(m, s, two_hemispheres);
    BOOST_TEST(r.status() == MP::Status::Success, levels << ": " << r.outcome);
    BOOST_TEST(r.is_bijective(), levels);
    BOOST_TEST(MP::check_spherical_validity(m, s).is_bijective(), levels);
    BOOST_TEST(area_centroid_norm(m, s) <= 1e-9, levels);
    BOOST_TEST(r.negative_weights == 0u); // mean value weights
    BOOST_TEST(r.method.find("two hemispheres") == 0u, r.method);
  }
  Mesh cow = read_mesh(data_file("cow.off"));
  Sphere_map s = fresh_sphere_map(cow);
  const MP::Spherical_result r = MP::spherical_map(cow, s, two_hemispheres);
  BOOST_TEST(r.status() == MP::Status::Success, r.outcome);
  BOOST_TEST(r.is_bijective());
  BOOST_TEST(MP::check_spherical_validity(cow, s).is_bijective());
  BOOST_TEST(area_centroid_norm(cow, s) <= 1e-9);
  BOOST_TEST(r.mobius_iterations > 0u);

  const MP::Spherical_result raw = MP::two_hemispheres_spherical_map(cow, s, MP::parameters::mobius_normalization(false));
  BOOST_TEST(raw.status() == MP::Status::Success, raw.outcome);
  BOOST_TEST(raw.mobius_iterations == 0u);
  BOOST_TEST(MP::check_spherical_validity(cow, s).is_bijective());
  std::size_t on_equator = 0;
  for(auto v : vertices(cow)) on_equator += get(s, v).z() == 0;
  double upper = 0, total = 0;
  for(auto f : faces(cow)) {
    std::vector<vertex_descriptor> c;
    bool above = true;
    for(auto v : CGAL::vertices_around_face(halfedge(f, cow), cow)) c.push_back(v), above = above && get(s, v).z() >= 0;
    const double area = std::sqrt(CGAL::squared_area(cow.point(c[0]), cow.point(c[1]), cow.point(c[2])));
    total += area;
    if(above) upper += area;
  }
  BOOST_TEST(on_equator >= 3u);
  BOOST_TEST(upper > 0.4 * total);
  BOOST_TEST(upper < 0.6 * total);
  BOOST_TEST(MP::to_string(MP::Sphere_method::two_hemispheres) == "hemispheres");
}

// Spherical barycentric coordinates (Gotsman et al. 2003), solved by Newton's method from the
// two hemispheres: on the round sphere and on data/cow.off, where the relaxation collapses, a
// bijection whose every point is the mean of its neighbours up to a radial part. Measured: the
// relative residual after the run is 2e-15 on the icospheres and 1.4e-12 on the cow, in 33
// Newton steps (the bound here leaves a margin); the Möbius-normalized map's is 0.038.
BOOST_AUTO_TEST_CASE(spherical_barycentric_map_is_bijective_and_balanced)
{
  const auto barycentric = MP::parameters::sphere_method(MP::Sphere_method::spherical_barycentric);
  for(int levels : {0, 3}) {
    Mesh m = icosphere(levels);
    Sphere_map s = fresh_sphere_map(m);
    const MP::Spherical_result r = MP::spherical_map(m, s, barycentric);
    BOOST_TEST(r.status() == MP::Status::Success, levels << ": " << r.outcome);
    BOOST_TEST(r.is_bijective(), levels);
    BOOST_TEST(MP::check_spherical_validity(m, s).is_bijective(), levels);
    BOOST_TEST(!r.collapsed);
    BOOST_TEST_MESSAGE(num_faces(m) << " faces: " << r.iterations << " Newton steps, residual "
                                    << uniform_equilibrium_residual(m, s));
    BOOST_TEST(uniform_equilibrium_residual(m, s) < 1e-9, levels);
    BOOST_TEST(r.method.find("spherical barycentric") == 0u, r.method);
  }
  Mesh cow = read_mesh(data_file("cow.off"));
  BOOST_TEST_REQUIRE(num_faces(cow) == 5804u);
  Sphere_map s = fresh_sphere_map(cow);
  const MP::Spherical_result r = MP::spherical_map(cow, s, barycentric);
  BOOST_TEST_MESSAGE("cow: " << r.outcome << ", " << r.iterations << " Newton steps, residual "
                             << uniform_equilibrium_residual(cow, s) << ", centroid " << r.centroid_norm);
  BOOST_TEST(r.status() == MP::Status::Success, r.outcome);
  BOOST_TEST(r.is_bijective());
  BOOST_TEST(MP::check_spherical_validity(cow, s).is_bijective());
  BOOST_TEST(r.iterations > 0u);
  BOOST_TEST(r.mobius_iterations == 0u);
  const double residual = uniform_equilibrium_residual(cow, s);
  BOOST_TEST(residual < 1e-9);
  // the start alone, the two hemispheres with the same weights, is far from the equilibrium
  const MP::Spherical_result start =
    MP::two_hemispheres_spherical_map(cow, s, MP::parameters::weights(MP::Uniform_weights{}));
  BOOST_TEST(start.is_bijective());
  BOOST_TEST(uniform_equilibrium_residual(cow, s) > 1e-3);

  // Möbius-normalized: still bijective and centred, but no longer in equilibrium
  const MP::Spherical_result centred = MP::spherical_barycentric_map(cow, s, MP::parameters::mobius_normalization(true));
  BOOST_TEST(centred.status() == MP::Status::Success, centred.outcome);
  BOOST_TEST(centred.is_bijective());
  BOOST_TEST(area_centroid_norm(cow, s) <= 1e-9);
  BOOST_TEST(centred.mobius_iterations > 0u);
  BOOST_TEST_MESSAGE("cow, Möbius-normalized: residual " << uniform_equilibrium_residual(cow, s));
  BOOST_TEST(uniform_equilibrium_residual(cow, s) > 1e3 * residual);

  // one Newton step: written, judged, and said to be unfinished
  const MP::Spherical_result early = MP::spherical_barycentric_map(cow, s, MP::parameters::maximum_iterations(1));
  BOOST_TEST(agrees_with_verdict(early));
  BOOST_TEST((early.status() == MP::Status::Not_converged || early.status() == MP::Status::Invalid_map), early.outcome);
  BOOST_TEST(early.iterations == 1u);

  // mean value weights, made symmetric: a solution of the symmetrized equations
  const MP::Spherical_result mean_value = MP::spherical_barycentric_map(cow, s, MP::parameters::weights(MP::Mean_value_weights{}));
  BOOST_TEST(agrees_with_verdict(mean_value));
  BOOST_TEST(mean_value.status() == MP::Status::Success, mean_value.outcome);
  BOOST_TEST(mean_value.method.find("mean value") != std::string::npos, mean_value.method);
  BOOST_TEST(MP::to_string(MP::Sphere_method::spherical_barycentric) == "barycentric");
}

BOOST_AUTO_TEST_CASE(shared_closed_meshes_get_a_bijective_or_a_documented_map,
                     *boost::unit_test::precondition(shared_set_present{}))
{
  for(const std::string name : {"bunny.off", "spot.obj", "bear.off"}) {
    Mesh m = read_mesh(shared_file(name));
    BOOST_TEST_REQUIRE(num_faces(m) > 0u, name);
    Sphere_map s = fresh_sphere_map(m);
    const MP::Spherical_result r = MP::spherical_map(m, s);
    BOOST_TEST(agrees_with_verdict(r), name);
    BOOST_TEST(r.status() == MP::Status::Success, name << ": " << r.outcome);
    BOOST_TEST(area_centroid_norm(m, s) <= 1e-9, name);
    BOOST_TEST_MESSAGE(name << ": stereographic, conformal distortion mean " << r.distortion.mean_conformal_distortion
                            << ", area distortion mean " << r.distortion.mean_area_distortion);
    const MP::Spherical_result g = MP::gauss_seidel_spherical_map(m, s, MP::parameters::maximum_iterations(3000));
    BOOST_TEST(agrees_with_verdict(g), name);
    BOOST_TEST_MESSAGE(name << ": Gauss-Seidel " << g.outcome << ", " << g.iterations << " sweeps");
    const MP::Spherical_result h = MP::two_hemispheres_spherical_map(m, s);
    BOOST_TEST(agrees_with_verdict(h), name);
    BOOST_TEST(h.is_bijective(), name << ": two hemispheres " << h.outcome);
  }
}

// Eigen's LDL^T, given as the solver, tells the inertia of the Newton matrices: the solution is
// a saddle point, not a minimum (measured: 5 and 4 pivots not positive in the last factorization
// on the icosphere and on the cow, the near-zero ones of the rotations among them), which is why
// the default solver is an LU, not a Cholesky factorization.
struct Inertia_ldlt : MP::Eigen_simplicial_ldlt
{
  std::size_t* last_negative = nullptr;
  bool factor(const Matrix& A)
  {
    const bool ok = MP::Eigen_simplicial_ldlt::factor(A);
    *last_negative = negative_pivots();
    return ok;
  }
};

BOOST_AUTO_TEST_CASE(spherical_barycentric_newton_matrices_are_indefinite)
{
  for(const bool cow : {false, true}) {
    Mesh m = cow ? read_mesh(data_file("cow.off")) : icosphere(3);
    Sphere_map s = fresh_sphere_map(m);
    std::size_t negative = 0;
    Inertia_ldlt ldlt;
    ldlt.last_negative = &negative;
    const MP::Spherical_result r = MP::spherical_barycentric_map(m, s, MP::parameters::solver(ldlt));
    BOOST_TEST_MESSAGE((cow ? "cow" : "icosphere") << ": " << r.outcome << ", " << r.solver << ", " << negative
                                                   << " negative eigenvalues");
    BOOST_TEST(r.status() == MP::Status::Success, r.outcome);
    BOOST_TEST(r.solver == "Eigen SimplicialLDLT");
    BOOST_TEST(negative > 0u);
    BOOST_TEST(uniform_equilibrium_residual(m, s) < 1e-9);
  }
}

// The closed genus-0 meshes of the shared set (MANIFEST.md): with the mean value weights (made
// symmetric) the spherical barycentric map is a bijection in equilibrium; with the default
// uniform weights too, but on spot.obj, whose path of weights from the mean value ones folds
// (measured: at about half of the way), where the map is the last solution reached, bijective,
// and said not converged. The two large ones, nefertiti_100k (a success, about a minute with
// uniform weights) and igea (not converged: the Newton steps stall with the mean value weights
// already), are left to sphere_benchmark (results.md), for the time they take.
BOOST_AUTO_TEST_CASE(spherical_barycentric_map_of_the_shared_closed_meshes,
                     *boost::unit_test::precondition(shared_set_present{}))
{
  for(const std::string name : {"cow.off", "spot.obj", "bunny.off", "bear.off"}) {
    Mesh m = read_mesh(shared_file(name));
    BOOST_TEST_REQUIRE(num_faces(m) > 0u, name);
    Sphere_map s = fresh_sphere_map(m);
    const MP::Spherical_result mv = MP::spherical_barycentric_map(m, s, MP::parameters::weights(MP::Mean_value_weights{}));
    BOOST_TEST_MESSAGE(name << ", mean value weights: " << mv.outcome << ", " << mv.iterations << " Newton steps, "
                            << mv.total_time() << " s");
    BOOST_TEST(agrees_with_verdict(mv), name);
    BOOST_TEST(mv.status() == MP::Status::Success, name << ": " << mv.outcome);
    BOOST_TEST(MP::check_spherical_validity(m, s).is_bijective(), name);

    const MP::Spherical_result r = MP::spherical_barycentric_map(m, s);
    const double residual = uniform_equilibrium_residual(m, s);
    BOOST_TEST_MESSAGE(name << ", uniform weights: " << r.outcome << ", " << r.iterations << " Newton steps, residual "
                            << residual << ", " << r.total_time() << " s");
    BOOST_TEST(agrees_with_verdict(r), name);
    BOOST_TEST(r.is_bijective(), name);
    if(name == "spot.obj") {
      BOOST_TEST(r.status() == MP::Status::Not_converged, name << ": " << r.outcome);
      BOOST_TEST(r.message().find("of the way from the mean value weights") != std::string::npos, r.message());
    } else {
      BOOST_TEST(r.status() == MP::Status::Success, name << ": " << r.outcome);
      BOOST_TEST(residual < 1e-9, name);
    }
  }
}

// Praun & Hoppe 2003: the coarsening to a tetrahedron and the insertions inside the kernels
// give a bijection at every level, on the round sphere and on the cow; on the cow, whose legs
// and horns the conformal maps shrink, its L2 stretch is far below the stereographic map's
// (measured 1.00006 on icosphere(3), 1.64 against 256 with uniform weights on the cow).
BOOST_AUTO_TEST_CASE(praun_hoppe_map_is_bijective_with_low_stretch)
{
  const auto praun_hoppe = MP::parameters::sphere_method(MP::Sphere_method::praun_hoppe);
  Mesh ico = icosphere(3);
  Sphere_map s = fresh_sphere_map(ico);
  const MP::Spherical_result round = MP::spherical_map(ico, s, praun_hoppe);
  BOOST_TEST(round.status() == MP::Status::Success, round.outcome);
  BOOST_TEST(round.is_bijective());
  BOOST_TEST(MP::check_spherical_validity(ico, s).is_bijective());
  BOOST_TEST(round.iterations > 0u);
  BOOST_TEST_MESSAGE("icosphere(3): Praun-Hoppe L2 stretch " << round.distortion.l2_stretch);
  BOOST_TEST(round.distortion.l2_stretch >= 1.0);
  BOOST_TEST(round.distortion.l2_stretch <= 1.001);

  Mesh cow = read_mesh(data_file("cow.off"));
  BOOST_TEST_REQUIRE(num_faces(cow) == 5804u);
  Sphere_map c = fresh_sphere_map(cow);
  const MP::Spherical_result stereographic = MP::spherical_map(cow, c, MP::parameters::weights(MP::Uniform_weights{}));
  BOOST_TEST_REQUIRE(stereographic.is_bijective());
  const MP::Spherical_result r = MP::praun_hoppe_spherical_map(cow, c);
  BOOST_TEST(agrees_with_verdict(r));
  BOOST_TEST(r.status() == MP::Status::Success, r.outcome);
  BOOST_TEST(MP::check_spherical_validity(cow, c).is_bijective());
  BOOST_TEST(r.method.find("Praun-Hoppe") != std::string::npos);
  BOOST_TEST_MESSAGE("cow: L2 stretch Praun-Hoppe " << r.distortion.l2_stretch << ", stereographic (uniform) "
                                                  << stereographic.distortion.l2_stretch);
  BOOST_TEST(r.distortion.l2_stretch <= 1.7);
  BOOST_TEST(r.distortion.l2_stretch * 50 < stereographic.distortion.l2_stretch);
  // the stretch agrees with spherical_distortion() on the written map
  BOOST_TEST(MP::spherical_distortion(cow, c).l2_stretch == r.distortion.l2_stretch, boost::test_tools::tolerance(1e-9));
  BOOST_TEST(MP::to_string(MP::Sphere_method::praun_hoppe) == "praun-hoppe");
}

// The shared closed genus-0 meshes: bijective, with a stretch below the stereographic map's
// (measured 1.21 against 190 on the bunny, 1.18 against 7.4 on spot, 1.22 against 6.4 on bear).
BOOST_AUTO_TEST_CASE(praun_hoppe_map_of_the_shared_closed_meshes, *boost::unit_test::precondition(shared_set_present{}))
{
  for(const std::string name : {"bunny.off", "spot.obj", "bear.off"}) {
    Mesh m = read_mesh(shared_file(name));
    BOOST_TEST_REQUIRE(num_faces(m) > 0u, name);
    Sphere_map s = fresh_sphere_map(m);
    const MP::Spherical_result stereographic = MP::spherical_map(m, s);
    const MP::Spherical_result r = MP::praun_hoppe_spherical_map(m, s);
    BOOST_TEST(agrees_with_verdict(r), name);
    BOOST_TEST(r.status() == MP::Status::Success, name << ": " << r.outcome);
    BOOST_TEST_MESSAGE(name << ": L2 stretch Praun-Hoppe " << r.distortion.l2_stretch << ", stereographic "
                            << stereographic.distortion.l2_stretch);
    BOOST_TEST(r.distortion.l2_stretch < stereographic.distortion.l2_stretch, name);
    BOOST_TEST(r.distortion.l2_stretch <= 2.0, name);
  }
}

BOOST_AUTO_TEST_CASE(meshes_that_are_not_spheres_get_not_a_sphere)
{
  for(const std::string name : {"torus.obj", "hemisphere.obj"}) {
    Mesh m = read_mesh(data_file(name));
    BOOST_TEST_REQUIRE(num_faces(m) > 0u, name);
    Sphere_map s = fresh_sphere_map(m);
    for(MP::Sphere_method method :
        {MP::Sphere_method::stereographic, MP::Sphere_method::gauss_seidel, MP::Sphere_method::two_hemispheres,
         MP::Sphere_method::spherical_barycentric, MP::Sphere_method::praun_hoppe}) {
      const MP::Spherical_result r = MP::spherical_map(m, s, MP::parameters::sphere_method(method));
      BOOST_TEST(r.status() == MP::Status::Not_a_sphere, name << ": " << r.outcome);
      BOOST_TEST(r.message().find(name == "torus.obj" ? "genus 1" : "border") != std::string::npos, r.message());
      BOOST_TEST(!r.is_bijective());
    }
    bool untouched = true;
    for(auto v : vertices(m)) untouched = untouched && get(s, v) == Point_3(0, 0, 0);
    BOOST_TEST(untouched, name << ": the sphere map was written");
  }
  BOOST_TEST(MP::to_string(MP::Status::Not_a_sphere) == "not-a-sphere");
  Mesh empty;
  Sphere_map s = fresh_sphere_map(empty);
  BOOST_TEST(MP::spherical_map(empty, s).status() == MP::Status::Empty_mesh);
}

BOOST_AUTO_TEST_SUITE_END()
