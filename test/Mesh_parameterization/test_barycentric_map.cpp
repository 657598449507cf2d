// Barycentric maps (course ch. 3): linear reproduction, bijectivity on convex borders, the
// Wachspress singularity of course Fig. 3.4, solver failures as statuses and weight policies (the
// solvers themselves: test_solvers.cpp).
#include "test_utils.h"

#include <CGAL/Mesh_parameterization/fixed_border.h>
#include <CGAL/Mesh_parameterization/solvers/sor_solver.h>
#include <CGAL/Mesh_parameterization/validity/uv_orientation.h>

#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <filesystem>
#include <map>
#include <set>
#include <cmath>
#include <complex>
#include <cstdio>
#include <cstdint>
#include <limits>
#if defined(__unix__)
#include <unistd.h>
#endif

namespace MP = CGAL::Mesh_parameterization;
using namespace mp_test;

namespace {

using Uv_map = Mesh::Property_map<vertex_descriptor, Point_2>;

Uv_map add_uv(Mesh& m) { return m.add_property_map<vertex_descriptor, Point_2>("v:uv").first; }

// largest difference between uv and 3D edge lengths
double edge_length_error(const Mesh& m, const Uv_map& uv)
{
  double err = 0;
  for(auto e : m.edges()) {
    const auto h = m.halfedge(e);
    const double d3 = std::sqrt(CGAL::squared_distance(m.point(m.source(h)), m.point(m.target(h))));
    const double d2 = std::sqrt(CGAL::squared_distance(uv[m.source(h)], uv[m.target(h)]));
    err = std::max(err, std::abs(d3 - d2));
  }
  return err;
}

double max_difference(const Mesh& m, const Uv_map& a, const Uv_map& b)
{
  double d = 0;
  for(auto v : m.vertices())
    d = std::max({d, std::abs(a[v].x() - b[v].x()), std::abs(a[v].y() - b[v].y())});
  return d;
}

// the result of a map with the border projected on its plane, and its edge length error
template <typename Weights>
std::pair<MP::Result, double> reproduce(Mesh& disk, Weights w)
{
  Uv_map uv = add_uv(disk);
  MP::Result r = MP::barycentric_map(disk, uv, MP::parameters::weights(w).border_shape(MP::Projected_border{}));
  const double error = r ? edge_length_error(disk, uv) : -1.;
  return {r, error};
}

} // namespace

BOOST_AUTO_TEST_SUITE(barycentric_map)

BOOST_AUTO_TEST_CASE(weights_with_linear_reproduction_reproduce_a_planar_disk)
{
  Mesh disk = make_planar_disk(10, 1.0);
  for(auto [r, error] : {reproduce(disk, MP::Wachspress_weights{}), reproduce(disk, MP::Discrete_harmonic_weights{}),
                         reproduce(disk, MP::Mean_value_weights{}), reproduce(disk, MP::Shape_preserving_weights{})}) {
    BOOST_TEST_REQUIRE(bool(r), r.message());
    BOOST_TEST(error < 1e-9, r.method << ": " << error);
    BOOST_TEST(r.validity->flipped_faces == 0u);
  }
  // Tutte's and the chord weights ignore the geometry: they do not reproduce it
  for(auto [r, error] : {reproduce(disk, MP::Uniform_weights{}), reproduce(disk, MP::Chord_weights{})}) {
    BOOST_TEST_REQUIRE(bool(r), r.message());
    BOOST_TEST(error > 1e-3, r.method << ": " << error);
  }
}

// Faces that a square border makes degenerate in exact arithmetic. Split the interior vertices
// into the components of the graph without the border vertices; by the maximum principle, a
// component whose border neighbours all lie on one side of the square lies on that side too.
// A face whose three vertices lie on one side (border vertices on it, or such components) is
// collinear; floating point may give it either sign.
std::set<Mesh::Face_index> faces_forced_onto_a_side(const Mesh& m, const Uv_map& uv)
{
  auto sides_of = [&](const Point_2& p) {
    return (p.y() == 0 ? 1 : 0) | (p.x() == 1 ? 2 : 0) | (p.y() == 1 ? 4 : 0) | (p.x() == 0 ? 8 : 0);
  };
  std::map<vertex_descriptor, int> sides; // bit mask of the sides a vertex lies on
  for(auto v : m.vertices())
    if(m.is_border(v)) sides[v] = sides_of(uv[v]);
  std::set<vertex_descriptor> done;
  for(auto seed : m.vertices()) {
    if(m.is_border(seed) || done.count(seed)) continue;
    std::vector<vertex_descriptor> component{seed}, stack{seed};
    done.insert(seed);
    int common = 15;
    while(!stack.empty()) {
      const auto v = stack.back();
      stack.pop_back();
      for(auto w : CGAL::vertices_around_target(m.halfedge(v), m)) {
        if(m.is_border(w)) common &= sides[w];
        else if(done.insert(w).second) {
          component.push_back(w);
          stack.push_back(w);
        }
      }
    }
    for(auto v : component) sides[v] = common;
  }
  std::set<Mesh::Face_index> forced;
  for(auto f : m.faces()) {
    int common = 15;
    for(auto v : CGAL::vertices_around_face(m.halfedge(f), m)) common &= sides[v];
    if(common) forced.insert(f);
  }
  return forced;
}

// Tutte-Floater on each file: positive weights on a circle give a bijection; on a square, only
// the faces with all their corners on one side may be flat. Returns the number of such faces.
std::size_t check_positive_weights_never_flip(const std::vector<std::string>& files)
{
  std::size_t forced_total = 0;
  for(const auto& file : files) {
    const std::string name = std::filesystem::path(file).filename().string();
    Mesh m = read_mesh(file);
    BOOST_TEST_REQUIRE(m.number_of_faces() > 0u, name);
    Uv_map uv = add_uv(m);
    auto check = [&](auto weights, auto shape) {
      const MP::Result r = MP::barycentric_map(m, uv, MP::parameters::weights(weights).border_shape(shape));
      BOOST_TEST_REQUIRE(uv_written(r), name);
      BOOST_TEST(r.negative_weights == 0u);
      std::vector<Mesh::Face_index> flipped;
      const auto counts = MP::count_uv_orientations(m, uv, &flipped);
      BOOST_TEST(counts.clockwise == r.validity->flipped_faces);
      BOOST_TEST(counts.degenerate == r.validity->degenerate_uv_faces);
      if constexpr(std::is_same_v<decltype(shape), MP::Circle_border>) {
        // Tutte-Floater: positive weights on a strictly convex border give a bijection
        BOOST_TEST(r.validity->flipped_faces == 0u, name << ", " << r.method << ": " << r.validity->flipped_faces << " flips");
        BOOST_TEST(r.validity->degenerate_uv_faces == 0u, name << ", " << r.method);
        // and the judge confirms it: no fold, no border intersection, no overlap
        BOOST_TEST(r.is_bijective(), name << ", " << r.method);
        BOOST_TEST(*r.validity->border_intersections == 0u, name << ", " << r.method);
      } else {
        // on a square, faces with all their vertices on one side are collinear (the theorem
        // needs them absent); every other face is positively oriented
        const auto forced = faces_forced_onto_a_side(m, uv);
        forced_total += forced.size();
        std::size_t unforced_bad = 0;
        for(auto f : m.faces()) {
          const auto h = m.halfedge(f);
          const bool ccw = CGAL::orientation(uv[m.source(h)], uv[m.target(h)], uv[m.target(m.next(h))]) == CGAL::LEFT_TURN;
          if(!ccw && !forced.count(f)) ++unforced_bad;
        }
        if(name == "maze.obj") {
          // The maze's corridors that run along one side of the square are squeezed onto it:
          // the harmonic-like map decays exponentially along a corridor, below the resolution
          // of doubles, so hundreds of faces come out flat or flipped. The result says so
          // (the counts above are checked); the circle border has none of them.
          BOOST_TEST(r.validity->flipped_faces + r.validity->degenerate_uv_faces > forced.size());
        } else {
          BOOST_TEST(unforced_bad == 0u, name << ", " << r.method << ", square: " << unforced_bad);
          BOOST_TEST(r.validity->flipped_faces == 0u, name << ", " << r.method << ", square");
          BOOST_TEST(r.validity->degenerate_uv_faces <= forced.size());
        }
      }
    };
    auto run = [&](auto s) {
      check(MP::Uniform_weights{}, s);
      check(MP::Chord_weights{}, s);
      check(MP::Mean_value_weights{}, s);
      check(MP::Shape_preserving_weights{}, s);
    };
    run(MP::Circle_border{});
    run(MP::Square_border{});
  }
  return forced_total;
}

BOOST_AUTO_TEST_CASE(positive_weights_on_convex_borders_never_flip)
{
  std::vector<std::string> bundled;
  for(const auto& name : shared_open_disks())
    if(std::filesystem::exists(data_file(name))) bundled.push_back(data_file(name));
  BOOST_TEST_REQUIRE(bundled.size() >= 8u);
  // maze.obj has 109 border ears: the square's case is exercised
  BOOST_TEST(check_positive_weights_never_flip(bundled) > 0u);
}

BOOST_AUTO_TEST_CASE(positive_weights_never_flip_on_the_shared_disks,
                     *boost::unit_test::precondition(shared_set_present{}))
{
  check_positive_weights_never_flip(shared_only_open_disks());
}

BOOST_AUTO_TEST_CASE(vanishing_wachspress_weight_sum_is_reported)
{
  // Course Fig. 3.4 (its coordinates are not in the text): a planar fan around x = (0, 0) with
  // neighbours (a, 0), (1, 1), (-1, 1), (-1, -1), (1, -1). The Wachspress weights are
  // 4(a - 1)/a², 2/a, 2, 2, 2/a, and they sum to 4(a² + 2a - 1)/a² = 0 for a = √2 - 1.
  Mesh fan;
  const auto c = fan.add_vertex(Point_3(0, 0, 0));
  const double a = std::sqrt(2.) - 1;
  const std::vector<vertex_descriptor> n{fan.add_vertex(Point_3(a, 0, 0)), fan.add_vertex(Point_3(1, 1, 0)),
                                         fan.add_vertex(Point_3(-1, 1, 0)), fan.add_vertex(Point_3(-1, -1, 0)),
                                         fan.add_vertex(Point_3(1, -1, 0))};
  for(std::size_t k = 0; k < n.size(); ++k) fan.add_face(c, n[k], n[(k + 1) % n.size()]);
  Uv_map uv = add_uv(fan);
  const MP::Result r = MP::barycentric_map(fan, uv, MP::parameters::weights(MP::Wachspress_weights{}));
  BOOST_TEST(r.status() == MP::Status::Vanishing_weight_sum, r.message());
  // mean value weights are always positive and fine here
  const MP::Result mv = MP::barycentric_map(fan, uv);
  BOOST_TEST(bool(mv));
  BOOST_TEST(mv.validity->flipped_faces == 0u);
  BOOST_TEST(std::isfinite(uv[c].x()));
}

BOOST_AUTO_TEST_CASE(negative_weights_are_counted)
{
  // the vertex (a, 0) of the fan above is reflex: Wachspress weights are negative there, and a
  // harmonic weight is negative where the opposite angles sum to more than pi
  Mesh m = make_disk(8, [](double x, double y) { return 0.8 * std::sin(4 * x) * std::cos(3 * y); }, 1.0);
  Uv_map uv = add_uv(m);
  const MP::Result h = MP::barycentric_map(m, uv, MP::parameters::weights(MP::Discrete_harmonic_weights{}));
  BOOST_REQUIRE(bool(h));
  const MP::Result mv = MP::barycentric_map(m, uv, MP::parameters::weights(MP::Mean_value_weights{}));
  BOOST_REQUIRE(bool(mv));
  BOOST_TEST(mv.negative_weights == 0u);
  // count the negative cotangent weights by hand
  std::size_t expected = 0;
  for(auto v : m.vertices()) {
    if(m.is_border(v)) continue;
    std::vector<double> w;
    MP::Discrete_harmonic_weights{}.one_ring_weights(v, m, m.points(), w);
    expected += std::size_t(std::count_if(w.begin(), w.end(), [](double x) { return x < 0; }));
  }
  BOOST_TEST(expected > 0u);
  BOOST_TEST(h.negative_weights == expected);
}


BOOST_AUTO_TEST_CASE(symmetric_solver_refuses_non_symmetric_weights)
{
  Mesh m = read_mesh(data_file("cat_head.obj"));
  Uv_map uv = add_uv(m);
  const MP::Result r = MP::barycentric_map(
    m, uv, MP::parameters::weights(MP::Mean_value_weights{}).solver(MP::Eigen_simplicial_ldlt{}));
  BOOST_TEST(r.status() == MP::Status::Solver_not_applicable);
  BOOST_TEST(r.message().find("symmetric") != std::string::npos);
  BOOST_TEST(MP::barycentric_map(m, uv, MP::parameters::weights(MP::Shape_preserving_weights{})
                                          .solver(MP::Eigen_conjugate_gradient<>{})).status() ==
             MP::Status::Solver_not_applicable);
}

BOOST_AUTO_TEST_CASE(solver_failure_is_a_status)
{
  Mesh m = read_mesh(data_file("cat_head.obj"));
  Uv_map uv = add_uv(m);
  MP::SOR_solver bad;
  bad.omega = 3; // outside (0, 2): refused at factorization
  BOOST_TEST(MP::barycentric_map(m, uv, MP::parameters::solver(bad)).status() == MP::Status::Solver_failure);
  MP::SOR_solver slow;
  slow.max_iterations = 3; // cannot converge in 3 sweeps
  BOOST_TEST(MP::barycentric_map(m, uv, MP::parameters::solver(slow)).status() == MP::Status::Solver_failure);
  MP::Eigen_conjugate_gradient<> cg;
  cg.max_iterations = 1;
  BOOST_TEST(MP::barycentric_map(m, uv, MP::parameters::solver(cg).weights(MP::Uniform_weights{})).status() ==
             MP::Status::Solver_failure);
}

// A user's own weight policy: inverse squared edge lengths, symmetric.
struct Inverse_square_weights
{
  static constexpr bool is_symmetric = true;
  std::string_view name() const { return "inverse square"; }
  template <typename TM, typename VPM>
  void one_ring_weights(typename boost::graph_traits<TM>::vertex_descriptor v, const TM& tm, const VPM& vpm,
                        std::vector<double>& w) const
  {
    w.clear();
    for(auto h : CGAL::halfedges_around_target(halfedge(v, tm), tm))
      w.push_back(1. / CGAL::squared_distance(get(vpm, source(h, tm)), get(vpm, v)));
  }
};

BOOST_AUTO_TEST_CASE(a_user_weight_policy_is_used)
{
  Mesh m = read_mesh(data_file("nefertiti.off"));
  Uv_map uv = add_uv(m);
  auto chord = m.add_property_map<vertex_descriptor, Point_2>("v:chord").first;
  const MP::Result r = MP::barycentric_map(m, uv, MP::parameters::weights(Inverse_square_weights{}));
  BOOST_TEST_REQUIRE(bool(r), r.message());
  BOOST_TEST(r.method.find("inverse square") != std::string::npos);
  BOOST_TEST(r.validity->flipped_faces == 0u);
  // the same as chord weights with exponent -2
  MP::Chord_weights inverse_square;
  inverse_square.exponent = -2;
  BOOST_REQUIRE(MP::barycentric_map(m, chord, MP::parameters::weights(inverse_square)));
  BOOST_TEST(max_difference(m, uv, chord) < 1e-12);
}

BOOST_AUTO_TEST_CASE(result_reports_its_figures)
{
  Mesh m = read_mesh(data_file("nefertiti.off"));
  Uv_map uv = add_uv(m);
  const MP::Result r = MP::barycentric_map(m, uv);
  BOOST_REQUIRE(bool(r));
  BOOST_TEST(r.status() == MP::Status::Success);
  BOOST_TEST(r.unknowns == m.number_of_vertices() - MP::border_loop_vertices(MP::longest_border_halfedge(m, m.points()), m).size());
  BOOST_TEST(r.nonzeros > r.unknowns);
  BOOST_TEST(!r.solver.empty());
  BOOST_TEST(r.outcome.timings.size() >= 5u);
  BOOST_TEST(r.total_time() >= 0);
  BOOST_TEST(r.is_locally_injective());
  // without the validity check the figures are absent
  const MP::Result unchecked = MP::barycentric_map(m, uv, MP::parameters::check_validity(false));
  BOOST_TEST(!unchecked.validity.has_value());
  BOOST_TEST(!unchecked.is_locally_injective());
}

BOOST_AUTO_TEST_SUITE_END()
