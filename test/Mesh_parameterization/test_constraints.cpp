// Positional constraints (named parameter `constraints`, course §6.2) of lscm() and
// discrete_conformal_map(): hard ones met to rounding, soft ones closer as their weight grows,
// a set the connectivity cannot meet reported as Status::Constraints_fold with the constraints
// it names, bad constraints refused with a message; on Surface_mesh and Polyhedron_3.
#include <boost/test/unit_test.hpp>

#include "test_utils.h"

#include <CGAL/Polyhedron_3.h>
#include <CGAL/boost/graph/graph_traits_Polyhedron_3.h>
#include <CGAL/boost/graph/IO/OFF.h>

#include <CGAL/Mesh_parameterization/angle_space.h>
#include <CGAL/Mesh_parameterization/constraints/uv_constraints.h>
#include <CGAL/Mesh_parameterization/fixed_border.h>
#include <CGAL/Mesh_parameterization/free_border.h>
#include <CGAL/Mesh_parameterization/free_border/minimize_distortion.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <iterator>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace MP = CGAL::Mesh_parameterization;

namespace {

using namespace mp_test;
using Constraint = MP::Uv_constraint<Mesh>;
using face_descriptor = Mesh::Face_index;

// the diagonal of the bounding box of the uv of every vertex
template <typename TM, typename UvMap>
double layout_size(const TM& tm, const UvMap& uv)
{
  double lo[2] = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  double hi[2] = {-lo[0], -lo[1]};
  for(auto v : vertices(tm)) {
    const auto p = get(uv, v);
    lo[0] = std::min(lo[0], p.x()), hi[0] = std::max(hi[0], p.x());
    lo[1] = std::min(lo[1], p.y()), hi[1] = std::max(hi[1], p.y());
  }
  return std::hypot(hi[0] - lo[0], hi[1] - lo[1]);
}

double largest(const std::vector<double>& x) { return x.empty() ? 0. : *std::max_element(x.begin(), x.end()); }

// the n-th vertex and face of the mesh, in the order of the file
vertex_descriptor nth_vertex(const Mesh& m, std::size_t n) { return *std::next(m.vertices().begin(), long(n)); }
face_descriptor nth_face(const Mesh& m, std::size_t n) { return *std::next(m.faces().begin(), long(n)); }

// Targets a little away from where the points land in the unconstrained LSCM map `uv0`
// (by `shift` times the layout size, each in its own direction), so that they can be met
// without folding.
std::vector<Constraint> shifted(const Mesh& m, const Uv& uv0, std::vector<Constraint> c, double shift)
{
  const double size = layout_size(m, uv0);
  for(std::size_t k = 0; k < c.size(); ++k) {
    const auto q = MP::constraint_landing(m, uv0, c[k]);
    const double a = 2.0 * double(k) + 0.5;
    c[k].target = {q[0] + shift * size * std::cos(a), q[1] + shift * size * std::sin(a)};
  }
  return c;
}

struct Nefertiti
{
  Mesh m = read_mesh(data_file("nefertiti.off"));
  Uv uv0 = fresh_uv(m, "v:uv0");
  Nefertiti()
  {
    BOOST_REQUIRE(!is_empty(m));
    BOOST_REQUIRE(MP::lscm(m, uv0));
  }
  // two interior vertices and two points inside faces, spread over the mesh
  std::vector<Constraint> four_points() const
  {
    return {Constraint::at_vertex(nth_vertex(m, 40), {0, 0}), Constraint::at_vertex(nth_vertex(m, 200), {0, 0}),
            Constraint::in_face(nth_face(m, 100), {0.2, 0.3, 0.5}, {0, 0}),
            Constraint::in_face(nth_face(m, 420), {0.6, 0.1, 0.3}, {0, 0})};
  }
};

} // namespace

BOOST_AUTO_TEST_SUITE(constraints)

BOOST_AUTO_TEST_CASE(hard_constraints_are_met_to_rounding)
{
  Nefertiti n;
  const std::vector<Constraint> c = shifted(n.m, n.uv0, n.four_points(), 0.005);
  Uv uv = fresh_uv(n.m);
  // no pins: the constraints fix the similarity; the Hermitian path, the real one and DCP
  for(int run = 0; run < 3; ++run) {
    MP::Result r = run == 0   ? MP::lscm(n.m, uv, MP::parameters::constraints(c))
                   : run == 1 ? MP::lscm(n.m, uv, MP::parameters::constraints(c).solver(Plain_ldlt{}))
                              : MP::discrete_conformal_map(n.m, uv, MP::parameters::constraints(c));
    BOOST_TEST_INFO("run " << run);
    BOOST_REQUIRE_MESSAGE(r, r.message());
    BOOST_TEST(r.is_bijective());
    const double size = layout_size(n.m, uv);
    BOOST_TEST(size > 0.5 * layout_size(n.m, n.uv0)); // the targets set the size
    BOOST_TEST(largest(MP::constraint_residuals(n.m, uv, c)) <= 1e-9 * size);
  }
  // points inside faces only: no pin at all, the Schur complement alone
  const std::vector<Constraint> faces_only(c.begin() + 2, c.end());
  std::vector<Constraint> three = faces_only;
  three.push_back(shifted(n.m, n.uv0, {Constraint::in_face(nth_face(n.m, 250), {0.3, 0.3, 0.4}, {0, 0})}, 0.005)[0]);
  MP::Result r = MP::lscm(n.m, uv, MP::parameters::constraints(three));
  BOOST_REQUIRE_MESSAGE(r, r.message());
  BOOST_TEST(largest(MP::constraint_residuals(n.m, uv, three)) <= 1e-9 * layout_size(n.m, uv));
}

BOOST_AUTO_TEST_CASE(hermitian_and_real_systems_give_the_same_constrained_map)
{
  Nefertiti n;
  std::vector<Constraint> c = shifted(n.m, n.uv0, n.four_points(), 0.005);
  c[1] = c[1].soft(5.);
  c[3] = c[3].soft(0.5);
  Uv a = fresh_uv(n.m, "v:a"), b = fresh_uv(n.m, "v:b");
  BOOST_REQUIRE(MP::lscm(n.m, a, MP::parameters::constraints(c)));
  BOOST_REQUIRE(MP::lscm(n.m, b, MP::parameters::constraints(c).solver(Plain_ldlt{})));
  double diff = 0;
  for(auto v : vertices(n.m)) diff = std::max(diff, std::hypot(get(a, v).x() - get(b, v).x(), get(a, v).y() - get(b, v).y()));
  BOOST_TEST(diff <= 1e-9 * layout_size(n.m, a));
  const auto res = MP::constraint_residuals(n.m, a, c);
  BOOST_TEST(std::max(res[0], res[2]) <= 1e-9 * layout_size(n.m, a)); // the hard ones
  BOOST_TEST(res[3] > 1e-6 * layout_size(n.m, a));                      // a soft one is not met
}

BOOST_AUTO_TEST_CASE(soft_residuals_decrease_as_the_weight_grows)
{
  Nefertiti n;
  const std::vector<Constraint> hard = shifted(n.m, n.uv0, n.four_points(), 0.01);
  for(bool with_pins : {false, true}) {
    double previous = std::numeric_limits<double>::infinity();
    for(double w : {0.1, 1., 10., 100.}) {
      std::vector<Constraint> c;
      for(const auto& h : hard) c.push_back(h.soft(w));
      Uv uv = fresh_uv(n.m);
      // with pins: the default pins at their unconstrained uv
      std::vector<std::pair<vertex_descriptor, Point_2>> pins;
      if(with_pins)
        for(auto v : {nth_vertex(n.m, 0), nth_vertex(n.m, 120)}) pins.emplace_back(v, get(n.uv0, v));
      const MP::Result r = MP::lscm(n.m, uv, MP::parameters::constraints(c).pins(pins));
      BOOST_TEST_INFO("pins " << with_pins << ", weight " << w);
      BOOST_REQUIRE_MESSAGE(r, r.message());
      double sum = 0;
      for(double x : MP::constraint_residuals(n.m, uv, c)) sum += x * x;
      BOOST_TEST(sum < previous);
      previous = sum;
    }
    BOOST_TEST(std::sqrt(previous) < 0.01 * layout_size(n.m, n.uv0)); // closer than the shift
  }
}

BOOST_AUTO_TEST_CASE(swapped_targets_fold_and_are_named)
{
  Nefertiti n;
  // two far-apart vertices pinned where they are, two others sent to each other's place
  const vertex_descriptor a = nth_vertex(n.m, 40), b = nth_vertex(n.m, 200);
  auto at = [&](vertex_descriptor v) { return std::array<double, 2>{get(n.uv0, v).x(), get(n.uv0, v).y()}; };
  std::vector<Constraint> c;
  for(auto v : {nth_vertex(n.m, 0), nth_vertex(n.m, 120)}) c.push_back(Constraint::at_vertex(v, at(v)));
  c.push_back(Constraint::at_vertex(a, at(b)));
  c.push_back(Constraint::in_face(nth_face(n.m, 300), {0.2, 0.3, 0.5}, at(a)));
  Uv uv = fresh_uv(n.m);
  const MP::Result r = MP::lscm(n.m, uv, MP::parameters::constraints(c));
  BOOST_TEST(r.status() == MP::Status::Constraints_fold, r.status() << ": " << r.message());
  BOOST_TEST(r.message().find("constraint ") != std::string::npos, r.message());
  BOOST_TEST(MP::to_string(MP::Status::Constraints_fold) == "constraints-fold");
  BOOST_REQUIRE(r.validity);
  BOOST_TEST(!r.validity->is_valid());
  // the hard constraints still hold: the map is written
  BOOST_TEST(largest(MP::constraint_residuals(n.m, uv, c)) <= 1e-9 * layout_size(n.m, uv));
}

BOOST_AUTO_TEST_CASE(invalid_constraints_are_refused)
{
  Nefertiti n;
  const face_descriptor f = nth_face(n.m, 10);
  const double inf = std::numeric_limits<double>::infinity();
  struct Case
  {
    const char* what;
    Constraint c;
  };
  const std::vector<Case> cases = {
    {"not a vertex of the mesh", Constraint::at_vertex(vertex_descriptor(num_vertices(n.m) + 7), {0, 0})},
    {"do not sum to 1", Constraint::in_face(f, {0.3, 0.3, 0.3}, {0, 0})},
    {"negative", Constraint::in_face(f, {-0.1, 0.6, 0.5}, {0, 0})},
    {"not finite", Constraint::in_face(f, {0.2, 0.3, 0.5}, {inf, 0})},
    {"not finite", Constraint::in_face(f, {0.2, std::nan(""), 0.5}, {0, 0})},
    {"neither a vertex nor a face", Constraint::in_face(Mesh::null_face(), {0.2, 0.3, 0.5}, {0, 0})},
    {"not a face of the mesh", Constraint::in_face(face_descriptor(num_faces(n.m) + 3), {0.2, 0.3, 0.5}, {0, 0})},
    {"positive and finite", Constraint::in_face(f, {0.2, 0.3, 0.5}, {0, 0}).soft(0.)},
  };
  Uv uv = fresh_uv(n.m);
  for(const Case& k : cases) {
    // a valid constraint first: the message gives the rank of the bad one
    const std::vector<Constraint> c = {Constraint::at_vertex(nth_vertex(n.m, 3), {1, 1}), k.c};
    for(int method = 0; method < 2; ++method) {
      const MP::Result r = method == 0 ? MP::lscm(n.m, uv, MP::parameters::constraints(c))
                                       : MP::discrete_conformal_map(n.m, uv, MP::parameters::constraints(c));
      BOOST_TEST_INFO(k.what);
      BOOST_TEST(r.status() == MP::Status::Invalid_option);
      BOOST_TEST(r.message().find("constraint 1: ") != std::string::npos, r.message());
      BOOST_TEST(r.message().find(k.what) != std::string::npos, r.message());
    }
  }
  // barycentric coordinates within 1e-12 of the rules are taken
  const std::vector<Constraint> close = {Constraint::in_face(f, {-1e-13, 0.5, 0.5 + 2e-13}, {0, 0}).soft(1.)};
  const MP::Result near = MP::lscm(n.m, uv, MP::parameters::constraints(close));
  BOOST_TEST(near.status() != MP::Status::Invalid_option, near.message());
  // a vertex pinned twice, by a pin and a hard constraint
  const std::vector<std::pair<vertex_descriptor, Point_2>> pins = {{nth_vertex(n.m, 3), {0, 0}},
                                                                   {nth_vertex(n.m, 30), {1, 0}}};
  const std::vector<Constraint> twice = {Constraint::at_vertex(nth_vertex(n.m, 3), {0, 1})};
  MP::Result r = MP::lscm(n.m, uv, MP::parameters::constraints(twice).pins(pins));
  BOOST_TEST(r.status() == MP::Status::Invalid_option);
  BOOST_TEST(r.message().find("pinned twice") != std::string::npos, r.message());
  // the repair would not keep them; the fixed-border maps and ABF do not take them
  r = MP::lscm(n.m, uv, MP::parameters::constraints(twice).repair_flips(true));
  BOOST_TEST(r.status() == MP::Status::Invalid_option);
  BOOST_TEST(r.message().find("repair_flips") != std::string::npos, r.message());
  const auto np = MP::parameters::constraints(twice);
  for(const MP::Result& other : {MP::barycentric_map(n.m, uv, np), MP::spectral_conformal_map(n.m, uv, np),
                                 MP::Result(MP::abf_plus_plus(n.m, uv, np)), MP::Result(MP::abf(n.m, uv, np)),
                                 MP::Result(MP::minimize_distortion(n.m, uv, np))}) {
    BOOST_TEST(other.status() == MP::Status::Invalid_option);
    BOOST_TEST(other.message().find("does not take constraints") != std::string::npos, other.message());
  }
}

BOOST_AUTO_TEST_CASE(one_soft_constraint_keeps_the_default_pins)
{
  Nefertiti n;
  // one constraint cannot fix the size: the default pins stay, and the map is the plain one
  // pulled towards the target
  const std::vector<Constraint> c = shifted(n.m, n.uv0, {Constraint::in_face(nth_face(n.m, 100), {0.2, 0.3, 0.5}, {0, 0}).soft(10.)}, 0.005);
  Uv uv = fresh_uv(n.m);
  const MP::Result r = MP::lscm(n.m, uv, MP::parameters::constraints(c));
  BOOST_REQUIRE_MESSAGE(r, r.message());
  std::size_t same = 0;
  for(auto v : vertices(n.m)) same += get(uv, v) == get(n.uv0, v);
  BOOST_TEST(same == 2u); // the two pins
  BOOST_TEST(MP::constraint_residuals(n.m, uv, c)[0] < MP::constraint_residuals(n.m, n.uv0, c)[0]);
}

BOOST_AUTO_TEST_CASE(constraints_on_a_polyhedron)
{
  using Polyhedron = CGAL::Polyhedron_3<Kernel>;
  using P_constraint = MP::Uv_constraint<Polyhedron>;
  Polyhedron p;
  BOOST_REQUIRE(CGAL::IO::read_OFF(data_file("nefertiti.off"), p));
  auto uv = get(CGAL::dynamic_vertex_property_t<Point_2>(), std::as_const(p));
  const auto v = *std::next(vertices(p).begin(), 40);
  const auto f = *std::next(faces(p).begin(), 420);
  const auto g = *std::next(faces(p).begin(), 100);
  std::vector<P_constraint> c = {P_constraint::at_vertex(v, {0, 0}), P_constraint::in_face(f, {0.6, 0.1, 0.3}, {0, 0}),
                                 P_constraint::in_face(g, {0.2, 0.3, 0.5}, {0, 0}).soft(3.)};
  // the targets: a little away from where the points land in the plain map
  BOOST_REQUIRE(MP::lscm(p, uv));
  const double size0 = layout_size(p, uv);
  for(std::size_t k = 0; k < c.size(); ++k) {
    const auto q = MP::constraint_landing(p, uv, c[k]);
    c[k].target = {q[0] + 0.004 * size0 * double(k), q[1] - 0.003 * size0};
  }
  const MP::Result r = MP::lscm(p, uv, MP::parameters::constraints(c));
  BOOST_REQUIRE_MESSAGE(r, r.message());
  const auto res = MP::constraint_residuals(p, uv, c);
  BOOST_TEST(std::max(res[0], res[1]) <= 1e-9 * layout_size(p, uv));
  // a vertex of another mesh is refused
  Polyhedron other = p;
  const std::vector<P_constraint> foreign = {P_constraint::at_vertex(*vertices(other).begin(), {0, 0})};
  const MP::Result bad = MP::lscm(p, uv, MP::parameters::constraints(foreign));
  BOOST_TEST(bad.status() == MP::Status::Invalid_option);
  BOOST_TEST(bad.message().find("not a vertex of the mesh") != std::string::npos, bad.message());
}

BOOST_AUTO_TEST_SUITE_END()
