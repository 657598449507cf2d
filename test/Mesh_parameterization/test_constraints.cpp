// Positional constraints (named parameter `constraints`, course §6.2) of lscm(),
// discrete_conformal_map() and minimize_distortion(): hard ones met to rounding, soft ones
// closer as their weight grows, a set the connectivity cannot meet reported as
// Status::Constraints_fold with the constraints it names, bad constraints refused with a
// message; on Surface_mesh and Polyhedron_3.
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
#include <CGAL/Mesh_parameterization/free_border/multiresolution.h>
#include <CGAL/Mesh_parameterization/metrics/distortion_metrics.h>

#include <boost/property_tree/json_parser.hpp>
#include <boost/property_tree/ptree.hpp>

#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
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
  // a valid map meets them, though: minimize_distortion() does not start from the folded lscm()
  // map but pulls the mean-value map onto them without a flip (constraint_homotopy.h)
  Uv md = fresh_uv(n.m, "v:md");
  const MP::Distortion_result d = MP::minimize_distortion(n.m, md, MP::parameters::constraints(c));
  BOOST_REQUIRE_MESSAGE(d, d.status() << ": " << d.message());
  BOOST_TEST(d.is_bijective());
  BOOST_TEST(largest(MP::constraint_residuals(n.m, md, c)) <= 1e-9 * layout_size(n.m, md));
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
    for(int method = 0; method < 3; ++method) {
      const MP::Result r = method == 0   ? MP::lscm(n.m, uv, MP::parameters::constraints(c))
                           : method == 1 ? MP::discrete_conformal_map(n.m, uv, MP::parameters::constraints(c))
                                         : MP::Result(MP::minimize_distortion(n.m, uv, MP::parameters::constraints(c)));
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
                                 MP::Result(MP::abf_plus_plus(n.m, uv, np)), MP::Result(MP::abf(n.m, uv, np))}) {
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

// A single hard constraint fixes the position of the map, not its rotation and size: the map
// is the plain one translated onto it (with both default pins beside it, the map was held at
// three places and folded); minimize_distortion() starts from it and keeps the point.
BOOST_AUTO_TEST_CASE(one_hard_constraint_translates_the_plain_map)
{
  Mesh m = read_mesh(data_file("cat_head.obj"));
  Uv plain = fresh_uv(m, "v:plain");
  BOOST_REQUIRE(MP::lscm(m, plain));
  const double size = layout_size(m, plain);
  for(const Constraint& c : {Constraint::at_vertex(nth_vertex(m, 60), {5., 7.}),
                             Constraint::in_face(nth_face(m, 30), {0.2, 0.3, 0.5}, {-3., 2.})}) {
    Uv uv = fresh_uv(m);
    const std::vector<Constraint> one = {c};
    const MP::Result r = MP::lscm(m, uv, MP::parameters::constraints(one));
    BOOST_REQUIRE_MESSAGE(r, r.message());
    BOOST_TEST((r.validity && r.validity->is_bijective()));
    BOOST_TEST(MP::constraint_residuals(m, uv, one)[0] <= 1e-9 * size);
    // uv - plain is one translation
    const vertex_descriptor p = nth_vertex(m, 0);
    const double tu = get(uv, p).x() - get(plain, p).x(), tv = get(uv, p).y() - get(plain, p).y();
    double worst = 0;
    for(vertex_descriptor v : vertices(m))
      worst = std::max(worst, std::hypot(get(uv, v).x() - get(plain, v).x() - tu, get(uv, v).y() - get(plain, v).y() - tv));
    BOOST_TEST(worst <= 1e-9 * size);
    // the non-linear optimizer starts from that map and keeps the point
    Uv md = fresh_uv(m, "v:md");
    const MP::Distortion_result d = MP::minimize_distortion(m, md, MP::parameters::constraints(one));
    BOOST_TEST(d.status() == MP::Status::Success, d.message());
    BOOST_TEST(MP::constraint_residuals(m, md, one)[0] <= 1e-9 * layout_size(m, md));
  }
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


// minimize_distortion() under constraints, on disks of the repository: mushroom.off (4608
// faces), whose LSCM map is bijective, and three_peaks.off (3671 faces), whose LSCM map folds
namespace {

struct Disk
{
  Mesh m;
  Uv uv0;
  // uv0: the unconstrained minimizer of `energy`, or the LSCM map
  template <typename Energy = MP::Symmetric_dirichlet_energy>
  explicit Disk(const std::string& name, const Energy& energy = {}, bool lscm = false)
    : m(read_mesh(data_file(name))), uv0(fresh_uv(m, "v:uv0"))
  {
    BOOST_REQUIRE(!is_empty(m));
    const MP::Result r = lscm ? MP::lscm(m, uv0) : MP::Result(MP::minimize_distortion(m, uv0, MP::parameters::energy(energy)));
    BOOST_REQUIRE_MESSAGE(r, r.message());
  }
  // two vertices and two points inside faces, spread over the mesh, their targets `shift`
  // times the layout size away from where they land in uv0
  std::vector<Constraint> four_points(double shift) const
  {
    return shifted(m, uv0,
                   {Constraint::at_vertex(nth_vertex(m, 300), {0, 0}), Constraint::at_vertex(nth_vertex(m, 1500), {0, 0}),
                    Constraint::in_face(nth_face(m, 700), {0.2, 0.3, 0.5}, {0, 0}),
                    Constraint::in_face(nth_face(m, 3000), {0.6, 0.1, 0.3}, {0, 0})},
                   shift);
  }
};

double sum_of_squares(const std::vector<double>& x)
{
  double s = 0;
  for(double r : x) s += r * r;
  return s;
}

} // namespace

BOOST_AUTO_TEST_CASE(minimize_distortion_soft_residuals_decrease_as_the_weight_grows)
{
  // three_peaks: the lscm() start under the soft constraints folds, so the mean-value start
  // moved onto the targets by a similarity starts instead; mushroom: the lscm() start
  for(const char* name : {"three_peaks.off", "mushroom.off"}) {
    Disk t(name);
    const std::vector<Constraint> targets = t.four_points(0.005);
    // where the unconstrained map puts the points
    const double plain = std::sqrt(sum_of_squares(MP::constraint_residuals(t.m, t.uv0, targets)));
    double previous = std::numeric_limits<double>::infinity();
    for(double w : {1., 10., 100.}) {
      std::vector<Constraint> c;
      for(const auto& h : targets) c.push_back(h.soft(w));
      Uv uv = fresh_uv(t.m);
      const MP::Distortion_result r = MP::minimize_distortion(t.m, uv, MP::parameters::constraints(c));
      BOOST_TEST_INFO(name << ", weight " << w);
      BOOST_REQUIRE_MESSAGE(r, r.message());
      BOOST_TEST(r.is_bijective());
      const double s = std::sqrt(sum_of_squares(MP::constraint_residuals(t.m, uv, c)));
      BOOST_TEST(s < previous);
      previous = s;
    }
    BOOST_TEST(previous < 0.5 * plain, name << ": " << previous << " against " << plain);
  }
}

BOOST_AUTO_TEST_CASE(minimize_distortion_meets_hard_constraints)
{
  // targets a little away from the LSCM map, which lscm() can meet without folding
  Disk t("mushroom.off", MP::Symmetric_dirichlet_energy{}, true);
  for(int run = 0; run < 3; ++run) {
    // 0: from lscm(); 1: from the caller's start, lscm() under the constraints; 2: by vertex
    // relaxation, the point in a face soft
    BOOST_TEST_INFO("run " << run);
    std::vector<Constraint> c = t.four_points(0.005);
    c[3] = c[3].soft(10.);
    if(run == 2) c[2] = c[2].soft(10.);
    Uv start = fresh_uv(t.m, "v:start");
    BOOST_REQUIRE(MP::lscm(t.m, start, MP::parameters::constraints(c)));
    // the energy of the lscm() start: no iteration from it
    Uv uv = fresh_uv(t.m);
    for(auto v : vertices(t.m)) put(uv, v, get(start, v));
    const MP::Distortion_result s =
      MP::minimize_distortion(t.m, uv, MP::parameters::constraints(c).start_from_uv(true).maximum_iterations(0));
    BOOST_TEST(s.status() == MP::Status::Not_converged, s.message());
    for(auto v : vertices(t.m)) put(uv, v, run == 1 ? get(start, v) : Point_2(0, 0));
    const auto np = MP::parameters::constraints(c);
    const MP::Distortion_result r =
      run == 0   ? MP::minimize_distortion(t.m, uv, np)
      : run == 1 ? MP::minimize_distortion(t.m, uv, np.start_from_uv(true))
                 : MP::minimize_distortion(t.m, uv, np.optimizer(MP::Distortion_optimizer::vertex_relaxation).maximum_iterations(30));
    BOOST_REQUIRE_MESSAGE(r || (run == 2 && r.status() == MP::Status::Not_converged), r.message());
    BOOST_TEST(r.is_bijective());
    const std::vector<double> res = MP::constraint_residuals(t.m, uv, c);
    const double size = layout_size(t.m, uv);
    BOOST_TEST(std::max(res[0], res[1]) <= 1e-9 * size);
    if(run < 2) BOOST_TEST(res[2] <= 1e-9 * size);
    // the start is the lscm() map under the constraints, and the result is better than it
    BOOST_TEST(std::abs(r.initial_energy - s.initial_energy) <= 1e-9 * s.initial_energy);
    BOOST_TEST(r.energy < s.initial_energy);
  }
}

BOOST_AUTO_TEST_CASE(minimize_distortion_refuses_what_it_cannot_keep)
{
  Nefertiti n;
  // a start that misses a hard constraint
  const vertex_descriptor v = nth_vertex(n.m, 40);
  const double size = layout_size(n.m, n.uv0);
  const std::vector<Constraint> c = {Constraint::at_vertex(v, {get(n.uv0, v).x() + 0.05 * size, get(n.uv0, v).y()})};
  Uv uv = fresh_uv(n.m);
  for(auto w : vertices(n.m)) put(uv, w, get(n.uv0, w));
  MP::Distortion_result r = MP::minimize_distortion(n.m, uv, MP::parameters::constraints(c).start_from_uv(true));
  BOOST_TEST(r.status() == MP::Status::Invalid_option);
  BOOST_TEST(r.message().find("misses a hard constraint") != std::string::npos, r.message());
  // the same start takes it as a soft one
  r = MP::minimize_distortion(n.m, uv, MP::parameters::constraints(std::vector<Constraint>{c[0].soft(1.)}).start_from_uv(true));
  BOOST_TEST(r.status() == MP::Status::Success, r.message());
  // hard points in faces with the vertex relaxation, and constraints with multiresolution
  const std::vector<Constraint> in_face = {Constraint::in_face(nth_face(n.m, 100), {0.2, 0.3, 0.5}, {0, 0})};
  r = MP::minimize_distortion(
    n.m, uv, MP::parameters::constraints(in_face).optimizer(MP::Distortion_optimizer::vertex_relaxation));
  BOOST_TEST(r.status() == MP::Status::Invalid_option);
  BOOST_TEST(r.message().find("vertex relaxation") != std::string::npos, r.message());
  r = MP::minimize_distortion(n.m, uv, MP::parameters::constraints(in_face).multiresolution(MP::Multiresolution{}));
  BOOST_TEST(r.status() == MP::Status::Invalid_option);
  BOOST_TEST(r.message().find("multiresolution does not take constraints") != std::string::npos, r.message());
}

// k hard vertex constraints spread over the vertex order, where `at` puts them (those of
// benchmark/Mesh_parameterization/pins_study.cpp)
std::vector<Constraint> spread_pins(const Mesh& m, const Uv& at, std::size_t k)
{
  std::vector<Constraint> cs;
  const std::size_t n = num_vertices(m);
  for(std::size_t i = 0; i < k; ++i) {
    const vertex_descriptor v = nth_vertex(m, (i * n) / k + n / (2 * k));
    cs.push_back(Constraint::at_vertex(v, {get(at, v).x(), get(at, v).y()}));
  }
  return cs;
}

// The sets that pins_study showed refused (results.md, "Hard vertex constraints in
// minimize_distortion()"): the lscm() map under them folds, so it cannot start the
// minimization; the start is the mean-value map pulled onto them without a flip by a rising
// penalty (constraint_homotopy.h), then the constraints are held hard.
BOOST_AUTO_TEST_CASE(minimize_distortion_reaches_hard_constraints_where_lscm_folds)
{
  struct Case
  {
    const char* mesh;
    std::size_t pins;
    bool at_lscm;       // targets where the plain lscm() map puts them, else the plain minimizer
    bool point_in_face; // and a hard point inside a face, where the plain map puts it
    double energy;      // a bound on the result's energy, measured once (+1%)
  };
  // the energies of the plain minimizers: mushroom 5.393, cat_head 5.361; cat_head with two
  // pins at the lscm() map's places (not at the minimizer's distance): 6.298
  const Case cases[] = {{"mushroom.off", 5, false, false, 5.45}, {"mushroom.off", 8, false, true, 5.45},
                        {"cat_head.obj", 2, true, false, 6.36},  {"cat_head.obj", 3, false, false, 5.42},
                        {"cat_head.obj", 5, false, true, 5.42}};
  for(const Case& k : cases) {
    BOOST_TEST_INFO(k.mesh << ", " << k.pins << " pins at the " << (k.at_lscm ? "lscm() map" : "minimizer")
                           << "'s places" << (k.point_in_face ? " and a point in a face" : ""));
    Mesh m = read_mesh(data_file(k.mesh));
    BOOST_REQUIRE(!is_empty(m));
    Uv at = fresh_uv(m, "v:at");
    const MP::Result plain = k.at_lscm ? MP::lscm(m, at) : MP::Result(MP::minimize_distortion(m, at));
    BOOST_REQUIRE_MESSAGE(plain, plain.message());
    std::vector<Constraint> c = spread_pins(m, at, k.pins);
    if(k.point_in_face) {
      Constraint p = Constraint::in_face(nth_face(m, num_faces(m) / 3), {0.2, 0.3, 0.5}, {0, 0});
      p.target = MP::constraint_landing(m, at, p);
      c.push_back(p);
    }
    Uv folded = fresh_uv(m, "v:folded");
    const MP::Result l = MP::lscm(m, folded, MP::parameters::constraints(c));
    BOOST_TEST(l.status() == MP::Status::Constraints_fold, l.status() << ": " << l.message());
    Uv uv = fresh_uv(m);
    const MP::Distortion_result r = MP::minimize_distortion(m, uv, MP::parameters::constraints(c).maximum_iterations(300));
    BOOST_REQUIRE_MESSAGE(r, r.status() << ": " << r.message());
    BOOST_TEST_MESSAGE(k.mesh << ", " << k.pins << " pins: energy " << r.energy << ", " << r.iterations << " iterations");
    BOOST_TEST(r.is_bijective()); // the exact judge, Validity_check::full
    BOOST_TEST(largest(MP::constraint_residuals(m, uv, c)) <= 1e-9 * layout_size(m, uv));
    BOOST_TEST(r.energy <= k.energy, r.energy);
    BOOST_TEST(r.energy < r.initial_energy);
  }
  // an energy without a flip barrier (the penalty rounds by the symmetric Dirichlet energy), and
  // the vertex relaxation
  Mesh m = read_mesh(data_file("cat_head.obj"));
  Uv at = fresh_uv(m, "v:at");
  BOOST_REQUIRE(MP::minimize_distortion(m, at));
  const std::vector<Constraint> c = spread_pins(m, at, 3);
  for(int run = 0; run < 2; ++run) {
    BOOST_TEST_INFO((run == 0 ? "ARAP" : "vertex relaxation"));
    Uv uv = fresh_uv(m);
    const auto np = MP::parameters::constraints(c);
    const MP::Distortion_result r =
      run == 0 ? MP::minimize_distortion(m, uv, np.energy(MP::Arap_energy{}))
               : MP::minimize_distortion(m, uv, np.optimizer(MP::Distortion_optimizer::vertex_relaxation));
    BOOST_REQUIRE_MESSAGE(r || r.status() == MP::Status::Not_converged, r.status() << ": " << r.message());
    BOOST_TEST(r.is_bijective());
    BOOST_TEST(largest(MP::constraint_residuals(m, uv, c)) <= 1e-9 * layout_size(m, uv));
  }
}

// Hard constraints that no valid map meets: two corners of one face swapped (the face would be
// mirrored whatever the other vertices do), and a vertex sent across the chart while its
// one-ring is held where it is (it must stay inside the ring). The penalty rounds stay far from
// them, and the result says so; uv holds the lscm() map, which meets them and folds. (Two
// far-apart vertices swapped with two others held are met by a valid map, which the rounds find:
// the points pass beside each other.)
BOOST_AUTO_TEST_CASE(minimize_distortion_refuses_unreachable_hard_constraints)
{
  Mesh m = read_mesh(data_file("cat_head.obj"));
  Uv at = fresh_uv(m, "v:at");
  BOOST_REQUIRE(MP::minimize_distortion(m, at));
  auto place = [&](vertex_descriptor v) { return std::array<double, 2>{get(at, v).x(), get(at, v).y()}; };
  const auto h = halfedge(nth_face(m, num_faces(m) / 2), m);
  const vertex_descriptor a = source(h, m), b = target(h, m), o = target(next(h, m), m);
  std::vector<std::vector<Constraint>> sets = {
    {Constraint::at_vertex(a, place(b)), Constraint::at_vertex(b, place(a)), Constraint::at_vertex(o, place(o))}, {}};
  // an interior vertex, to the place of a vertex far from it; its ring where it is
  vertex_descriptor v = nth_vertex(m, num_vertices(m) / 3);
  while(CGAL::is_border(v, m)) v = vertex_descriptor(std::size_t(v) + 1);
  vertex_descriptor far = v;
  for(auto w : vertices(m))
    if(std::hypot(place(w)[0] - place(v)[0], place(w)[1] - place(v)[1]) >
       std::hypot(place(far)[0] - place(v)[0], place(far)[1] - place(v)[1]))
      far = w;
  sets[1].push_back(Constraint::at_vertex(v, place(far)));
  for(auto w : CGAL::vertices_around_target(halfedge(v, m), m)) sets[1].push_back(Constraint::at_vertex(w, place(w)));
  for(std::size_t k = 0; k < sets.size(); ++k) {
    BOOST_TEST_INFO((k == 0 ? "a face mirrored" : "a vertex out of its held ring"));
    const std::vector<Constraint>& c = sets[k];
    Uv uv = fresh_uv(m);
    const MP::Distortion_result r = MP::minimize_distortion(m, uv, MP::parameters::constraints(c));
    BOOST_TEST_MESSAGE(r.message());
    BOOST_TEST(r.status() == MP::Status::Constraints_fold, r.status() << ": " << r.message());
    BOOST_TEST(r.message().find("the lscm() map under the same constraints") != std::string::npos, r.message());
    BOOST_TEST(r.message().find("stays farthest from constraint ") != std::string::npos, r.message());
    BOOST_REQUIRE(r.validity);
    BOOST_TEST(!r.validity->is_valid());
    BOOST_TEST(largest(MP::constraint_residuals(m, uv, c)) <= 1e-9 * layout_size(m, uv));
  }
}

BOOST_AUTO_TEST_CASE(minimize_distortion_other_energies_and_relaxation_take_soft_constraints)
{
  // MIPS and ARAP (no flip barrier: the symmetric Dirichlet warm-up runs under the constraints
  // too) by Newton, and the symmetric Dirichlet energy by vertex relaxation from the
  // unconstrained minimizer (start_from_uv); the targets a little away from the unconstrained
  // minimizer of the same energy
  for(int run = 0; run < 3; ++run) {
    BOOST_TEST_INFO("run " << run);
    Disk t = run == 0 ? Disk("mushroom.off", MP::Mips_energy{})
                            : run == 1 ? Disk("mushroom.off", MP::Arap_energy{}) : Disk("mushroom.off");
    std::vector<Constraint> c = t.four_points(0.005);
    for(auto& k : c) k = k.soft(100.);
    Uv uv = fresh_uv(t.m);
    for(auto v : vertices(t.m)) put(uv, v, run == 2 ? get(t.uv0, v) : Point_2(0, 0));
    const auto np = MP::parameters::constraints(c);
    const MP::Distortion_result r =
      run == 0   ? MP::minimize_distortion(t.m, uv, np.energy(MP::Mips_energy{}))
      : run == 1 ? MP::minimize_distortion(t.m, uv, np.energy(MP::Arap_energy{}))
                 : MP::minimize_distortion(
                     t.m, uv, np.optimizer(MP::Distortion_optimizer::vertex_relaxation).start_from_uv(true).maximum_iterations(100));
    BOOST_REQUIRE_MESSAGE(r || r.status() == MP::Status::Not_converged, r.message());
    BOOST_TEST(r.is_bijective());
    const std::vector<double> res = MP::constraint_residuals(t.m, uv, c);
    const double plain = std::sqrt(sum_of_squares(MP::constraint_residuals(t.m, t.uv0, c)));
    BOOST_TEST(std::sqrt(sum_of_squares(res)) < 0.5 * plain,
               "run " << run << ": " << std::sqrt(sum_of_squares(res)) << " against " << plain);
  }
}

// unwrap --constraints FILE: the tool's lscm, dcp and a non-linear method meet the file's hard
// constraints and report each residual; a bad line is refused with its number; other methods refuse the option.
BOOST_AUTO_TEST_CASE(unwrap_tool_constraints)
{
  Nefertiti n;
  const std::filesystem::path dir = std::filesystem::path(MP_TEST_OUTPUT_DIR) / "constraints_tool";
  std::filesystem::create_directories(dir);
  auto run = [&](const std::string& args, std::string& err) {
    const std::string command = std::string("\"") + MP_UNWRAP_TOOL + "\" -q " + args + " 2>\"" +
                                (dir / "err.txt").string() + "\" >/dev/null </dev/null";
    const int status = std::system(command.c_str());
    std::ifstream in(dir / "err.txt");
    std::stringstream ss;
    ss << in.rdbuf();
    err = ss.str();
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  };
  auto write = [&](const std::string& name, const std::string& text) {
    std::ofstream(dir / name) << text;
    return "\"" + (dir / name).string() + "\"";
  };
  const std::string input = "\"" + data_file("nefertiti.off") + "\"";
  // the targets of four_points(), by index in the file
  std::vector<Constraint> c = shifted(n.m, n.uv0, n.four_points(), 0.005);
  c[3] = c[3].soft(10.);
  std::ostringstream text;
  text.precision(17);
  text << "# two vertices, a point in a face, a soft one\n"
       << "v 40 " << c[0].target[0] << ' ' << c[0].target[1] << "\n"
       << "v 200 " << c[1].target[0] << ' ' << c[1].target[1] << "  # trailing comment\n\n"
       << "p 100 0.2 0.3 0.5 " << c[2].target[0] << ' ' << c[2].target[1] << "\n"
       << "p 420 0.6 0.1 0.3 " << c[3].target[0] << ' ' << c[3].target[1] << " soft 10\n";
  const std::string good = write("good.txt", text.str());
  for(const std::string method : {"lscm", "dcp", "mips"}) {
    std::string err;
    const std::filesystem::path report = dir / (method + ".json");
    const int code = run("--method " + method + " --constraints " + good + " --report \"" + report.string() +
                           "\" " + input,
                         err);
    BOOST_TEST_INFO(method);
    BOOST_REQUIRE_MESSAGE(code == 0, err);
    boost::property_tree::ptree r;
    boost::property_tree::read_json(report.string(), r);
    // the library with the same constraints gives the same residuals (the minimization to the
    // round-off of its path, on the tool's threads)
    Uv uv = fresh_uv(n.m);
    const auto np = MP::parameters::constraints(c);
    const MP::Result same =
      method == "lscm"  ? MP::lscm(n.m, uv, np)
      : method == "dcp" ? MP::discrete_conformal_map(n.m, uv, np)
                        : MP::Result(MP::minimize_distortion<CGAL::Parallel_if_available_tag>(n.m, uv, np.energy(MP::Mips_energy{})));
    BOOST_REQUIRE_MESSAGE(same, same.message());
    const std::vector<double> res = MP::constraint_residuals(n.m, uv, c);
    const double size = layout_size(n.m, uv);
    for(std::size_t k = 0; k < c.size(); ++k) {
      const double reported = r.get<double>("method.figures.constraint_" + std::to_string(k) + "_residual");
      BOOST_TEST(std::abs(reported - res[k]) <= (method == "mips" ? 1e-6 : 1e-9) * size);
    }
    BOOST_TEST(r.get<double>("method.figures.largest_hard_constraint_residual") <= 1e-9 * size);
    BOOST_TEST(r.get<double>("method.figures.largest_soft_constraint_residual") > 0);
  }
  // the SVG circles the four targets, each with its tail
  {
    std::string err;
    const std::filesystem::path svg = dir / "lscm.svg";
    BOOST_REQUIRE_MESSAGE(run("--method lscm --constraints " + good + " --svg \"" + svg.string() + "\" " + input, err) == 0, err);
    std::ifstream in(svg);
    std::stringstream picture;
    picture << in.rdbuf();
    const std::string text = picture.str();
    BOOST_TEST(text.find("constraints: 4") != std::string::npos);
    std::size_t circles = 0;
    for(auto at = text.find("<circle "); at != std::string::npos; at = text.find("<circle ", at + 1)) ++circles;
    BOOST_TEST(circles == 4u);
  }
  {
    // the non-linear methods with the multiresolution: refused with the library's message
    std::string err;
    BOOST_TEST(run("--method mips --multiresolution --constraints " + good + " " + input, err) != 0);
    BOOST_TEST(err.find("multiresolution does not take constraints") != std::string::npos, err);
  }
  // bad lines, each refused with its line number
  const std::vector<std::pair<std::string, std::string>> bad = {
    {"v 1 0 0\nv 299 0 0\n", ":2: vertex 299 does not exist"},
    {"# c\np 562 0.2 0.3 0.5 0 0\n", ":2: face 562 does not exist"},
    {"v 1 0 0\n\np 3 0.2 0.3 0.4 0 0\n", ":3: the barycentric coordinates do not sum to 1"},
    {"p 3 -0.2 0.7 0.5 0 0\n", ":1: a barycentric coordinate is negative"},
    {"v 1 0 x\n", ":1: 'x' is not a finite number"},
    {"v 1 0 inf\n", ":1: 'inf' is not a finite number"},
    {"v 1 0 0 soft 0\n", ":1: the weight of a soft constraint must be positive"},
    {"v 1 0 0 hard\n", ":1: expected 'v INDEX U V [soft W]'"},
    {"q 1 0 0\n", ":1: a line starts with v"},
    {"v -1 0 0\n", ":1: vertex index '-1' is not a non-negative integer"},
  };
  for(std::size_t k = 0; k < bad.size(); ++k) {
    std::string err;
    const int code = run("--method lscm --constraints " + write("bad" + std::to_string(k) + ".txt", bad[k].first) + " " + input, err);
    BOOST_TEST(code == 1, err);
    BOOST_TEST(err.find(bad[k].second) != std::string::npos, err);
  }
  std::string err;
  BOOST_TEST(run("--method mvc --constraints " + good + " " + input, err) == 1);
  BOOST_TEST(err.find("--constraints does not apply to method mvc") != std::string::npos, err);
  BOOST_TEST(run("--method abf++ --constraints " + good + " " + input, err) == 1);
  BOOST_TEST(run("--method lscm --cut tree --constraints " + good + " " + input, err) == 1);
}

BOOST_AUTO_TEST_SUITE_END()
