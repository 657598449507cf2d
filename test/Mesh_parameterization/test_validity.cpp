// The validity judge on constructed layouts: flips, folds, border self-intersections, overlaps
// between charts, seams, the exactness of the predicates, and agreement with a brute-force
// O(n^2) overlap check written with exact constructions.
#include "brute_force_overlaps.h"
#include "test_utils.h"

#include <CGAL/Mesh_parameterization/fixed_border.h>
#include <CGAL/Mesh_parameterization/validity/uv_validity.h>

#include <CGAL/boost/graph/Seam_mesh.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>

#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <set>
#include <utility>
#include <vector>

namespace MP = CGAL::Mesh_parameterization;

namespace {

using namespace mp_test;
using face_descriptor = Mesh::Face_index;
using halfedge_descriptor = Mesh::Halfedge_index;
using Uv_pmap = Mesh::Property_map<vertex_descriptor, Point_2>;

Uv_pmap uv_map(Mesh& m) { return m.add_property_map<vertex_descriptor, Point_2>("v:uv").first; }

// A square chart [x0, x0 + size]^2 split into n x n cells, added to m as its own component;
// its uv is its (x, y), shifted by (du, dv).
std::vector<vertex_descriptor> add_square_chart(Mesh& m, Uv_pmap uv, int n, double x0, double y0,
                                                double size, double du = 0, double dv = 0)
{
  std::vector<vertex_descriptor> v;
  for(int j = 0; j <= n; ++j)
    for(int i = 0; i <= n; ++i) {
      const double x = x0 + size * i / n, y = y0 + size * j / n;
      v.push_back(m.add_vertex(Point_3(x, y, 0)));
      put(uv, v.back(), Point_2(x + du, y + dv));
    }
  auto at = [&](int i, int j) { return v[std::size_t(j * (n + 1) + i)]; };
  for(int j = 0; j < n; ++j)
    for(int i = 0; i < n; ++i) {
      m.add_face(at(i, j), at(i + 1, j), at(i + 1, j + 1));
      m.add_face(at(i, j), at(i + 1, j + 1), at(i, j + 1));
    }
  return v;
}

Mesh identity_disk(Uv_pmap& uv, int rings = 6, double jitter = 0.4)
{
  Mesh m = make_disk(rings, [](double x, double y) { return 0.2 * x * y; }, jitter);
  uv = uv_map(m);
  for(auto v : vertices(m)) put(uv, v, Point_2(m.point(v).x(), m.point(v).y()));
  return m;
}

// the overlapping pairs as sorted pairs of face indices
template <typename Validity>
std::set<std::pair<std::size_t, std::size_t>> pair_set(const Validity& val)
{
  std::set<std::pair<std::size_t, std::size_t>> s;
  for(const auto& p : val.overlaps) {
    const std::size_t a = std::size_t(p.first), b = std::size_t(p.second);
    s.emplace(std::min(a, b), std::max(a, b));
  }
  return s;
}

} // namespace

BOOST_AUTO_TEST_SUITE(validity)

BOOST_AUTO_TEST_CASE(identity_map_of_a_disk_is_bijective)
{
  Uv_pmap uv;
  const Mesh m = identity_disk(uv);
  const auto val = MP::check_uv_validity(m, uv);
  BOOST_TEST(val.counterclockwise_faces == num_faces(m));
  BOOST_TEST(val.orientation == CGAL::COUNTERCLOCKWISE);
  BOOST_TEST(val.global_checked);
  BOOST_TEST(val.border_intersections.empty());
  BOOST_TEST(val.is_locally_injective());
  BOOST_TEST(val.is_bijective());
  BOOST_TEST(MP::is_bijective(m, uv));
  // mirrored: every face turns clockwise, which is the majority, so nothing is flipped
  Mesh mirrored = m;
  auto uvm = uv_map(mirrored);
  for(auto v : vertices(mirrored)) put(uvm, v, Point_2(-get(uv, v).x(), get(uv, v).y()));
  const auto valm = MP::check_uv_validity(mirrored, uvm);
  BOOST_TEST(valm.orientation == CGAL::CLOCKWISE);
  BOOST_TEST(valm.is_bijective());
  // unless counterclockwise is asked for
  const auto valc = MP::check_uv_validity(mirrored, uvm, MP::parameters::uv_orientation(CGAL::COUNTERCLOCKWISE));
  BOOST_TEST(valc.flipped_faces.size() == num_faces(m));
  BOOST_TEST(!valc.is_locally_injective());
}

BOOST_AUTO_TEST_CASE(one_flipped_face)
{
  // a strip of three triangles; the last corner is pulled over the middle triangle
  Mesh m;
  auto uv = uv_map(m);
  const Point_2 q[5] = {{0, 0}, {1, 0}, {0, 1}, {1, 1}, {2, 1}};
  vertex_descriptor v[5];
  for(int i = 0; i < 5; ++i) {
    v[i] = m.add_vertex(Point_3(q[i].x(), q[i].y(), 0));
    put(uv, v[i], q[i]);
  }
  m.add_face(v[0], v[1], v[2]);
  m.add_face(v[1], v[3], v[2]);
  const face_descriptor last = m.add_face(v[1], v[4], v[3]);
  BOOST_REQUIRE(MP::is_bijective(m, uv));
  put(uv, v[4], Point_2(0.6, 0.9)); // now (1,0), (0.6,0.9), (1,1) turns clockwise
  const auto val = MP::check_uv_validity(m, uv);
  BOOST_TEST(val.flipped_faces.size() == 1u);
  BOOST_TEST((val.flipped_faces.front() == last));
  BOOST_TEST(val.degenerate_faces.empty());
  BOOST_TEST(!val.is_locally_injective());
  BOOST_TEST(!val.is_bijective());
  // it lies over its neighbour (1, 3, 2)
  BOOST_TEST(val.overlaps.size() == 1u);
  BOOST_TEST(!MP::is_locally_injective(m, uv));
}

BOOST_AUTO_TEST_CASE(collinear_uv_corners_are_degenerate)
{
  Uv_pmap uv;
  Mesh m = identity_disk(uv, 3, 0.);
  const face_descriptor f = *faces(m).begin();
  const auto h = halfedge(f, m);
  const Point_2 a = get(uv, source(h, m)), b = get(uv, target(h, m));
  // the third corner on the line through the first two, exactly (the midpoint is exact here)
  put(uv, target(next(h, m), m), CGAL::midpoint(a, b));
  const auto val = MP::check_uv_validity(m, uv);
  BOOST_TEST(std::count(val.degenerate_faces.begin(), val.degenerate_faces.end(), f) == 1);
  BOOST_TEST(!val.is_locally_injective());
  BOOST_TEST(!val.is_bijective());
}

// An interior vertex whose seven neighbours go twice around it: every face turns
// counterclockwise, yet the map is not locally injective there.
BOOST_AUTO_TEST_CASE(vertex_whose_fan_winds_twice)
{
  Mesh m;
  auto uv = uv_map(m);
  const vertex_descriptor c = m.add_vertex(Point_3(0, 0, 0));
  put(uv, c, Point_2(0, 0));
  std::vector<vertex_descriptor> ring;
  const int n = 7;
  for(int i = 0; i < n; ++i) {
    const double a3 = 2 * M_PI * i / n, a2 = 4 * M_PI * i / n;
    ring.push_back(m.add_vertex(Point_3(std::cos(a3), std::sin(a3), 0)));
    put(uv, ring.back(), Point_2(std::cos(a2), std::sin(a2)));
  }
  for(int i = 0; i < n; ++i) m.add_face(c, ring[i], ring[(i + 1) % n]);
  const auto val = MP::check_uv_validity(m, uv);
  BOOST_TEST(val.flipped_faces.empty());
  BOOST_TEST(val.degenerate_faces.empty());
  BOOST_REQUIRE(val.non_injective_vertices.size() == 1u);
  BOOST_TEST((val.non_injective_vertices.front() == c));
  BOOST_TEST(!val.is_locally_injective());
  BOOST_TEST(!val.border_intersections.empty()); // the border is a star polygon
  BOOST_TEST(!val.overlaps.empty());
  // a border vertex whose fan wraps over 2 pi: the same fan, opened
  Mesh open;
  auto uvo = uv_map(open);
  const vertex_descriptor oc = open.add_vertex(Point_3(0, 0, 0));
  put(uvo, oc, Point_2(0, 0));
  std::vector<vertex_descriptor> oring;
  for(int i = 0; i <= 6; ++i) {
    const double a3 = M_PI * i / 6, a2 = 2.5 * M_PI * i / 6; // 450 degrees in uv
    oring.push_back(open.add_vertex(Point_3(std::cos(a3), std::sin(a3), 0)));
    put(uvo, oring.back(), Point_2((1 + 0.1 * i) * std::cos(a2), (1 + 0.1 * i) * std::sin(a2)));
  }
  for(int i = 0; i < 6; ++i) open.add_face(oc, oring[i], oring[i + 1]);
  const auto valo = MP::check_uv_validity(open, uvo);
  BOOST_TEST(valo.flipped_faces.empty());
  BOOST_TEST(valo.non_injective_vertices.size() == 1u);
  BOOST_TEST(!valo.overlaps.empty());
}

// A strip wound in uv along a spiral of 1.3 turns of radius 1 to 1.3 and width 0.4: its faces
// all turn counterclockwise, but the end covers the start.
BOOST_AUTO_TEST_CASE(folded_border)
{
  Mesh m = make_grid(60, 2, [](int, int) { return false; });
  auto uv = uv_map(m);
  for(auto v : vertices(m)) {
    const double s = m.point(v).x() / 60., t = m.point(v).y() / 2.;
    const double a = 2 * M_PI * 1.3 * s, r = 1 + 0.3 * s + 0.4 * t;
    put(uv, v, Point_2(r * std::cos(a), r * std::sin(a)));
  }
  const auto val = MP::check_uv_validity(m, uv);
  BOOST_TEST(val.flipped_faces.empty());
  BOOST_TEST(val.is_locally_injective());
  BOOST_TEST(!val.border_intersections.empty());
  BOOST_TEST(!val.overlaps.empty());
  BOOST_TEST(!val.is_bijective());
  // the same strip on 0.9 turns does not overlap
  for(auto v : vertices(m)) {
    const double s = m.point(v).x() / 60., t = m.point(v).y() / 2.;
    const double a = 2 * M_PI * 0.9 * s, r = 1 + 0.3 * s + 0.4 * t;
    put(uv, v, Point_2(r * std::cos(a), r * std::sin(a)));
  }
  BOOST_TEST(MP::is_bijective(m, uv));
}

BOOST_AUTO_TEST_CASE(two_charts_overlapping_by_a_sliver)
{
  Mesh m;
  auto uv = uv_map(m);
  add_square_chart(m, uv, 4, 0, 0, 1);
  add_square_chart(m, uv, 4, 2, 0, 1, -1.01 + 0.0, 0.3); // its uv starts at x = 0.99
  const auto val = MP::check_uv_validity(m, uv);
  BOOST_TEST(val.is_locally_injective());
  BOOST_TEST(!val.border_intersections.empty());
  BOOST_TEST(!val.overlaps.empty());
  // only the faces of the columns along x = 1 of the first chart and x = 0.99 of the second
  for(const auto& p : val.overlaps) {
    const bool first_a = std::size_t(p.first) < 32, first_b = std::size_t(p.second) < 32;
    BOOST_TEST(first_a != first_b);
  }
  BOOST_TEST(!val.is_bijective());
}

// One chart inside another, touching no border segment of it: the winding of the border
// polygons, not their crossings, reveals it.
BOOST_AUTO_TEST_CASE(chart_nested_inside_another)
{
  Mesh m;
  auto uv = uv_map(m);
  add_square_chart(m, uv, 6, 0, 0, 3);
  add_square_chart(m, uv, 2, 10, 10, 0.5, -9.2, -9.1);
  const auto val = MP::check_uv_validity(m, uv);
  BOOST_TEST(val.is_locally_injective());
  BOOST_TEST(val.border_intersections.empty());
  std::vector<Triangle_uv> tris;
  for(auto f : faces(m)) {
    Triangle_uv t;
    int k = 0;
    for(auto v : vertices_around_face(halfedge(f, m), m)) t[std::size_t(k++)] = get(uv, v);
    tris.push_back(t);
  }
  const auto expected = brute_force_overlaps(tris);
  BOOST_TEST(expected.size() > 8u); // the inner chart's 8 faces each overlap a few outer ones
  BOOST_TEST((pair_set(val) == std::set<std::pair<std::size_t, std::size_t>>(expected.begin(), expected.end())));
  BOOST_TEST(!val.is_bijective());
}

BOOST_AUTO_TEST_CASE(two_charts_touching_along_an_edge)
{
  // the same uv along x = 1, with the same vertices: the sides glue like an interior edge
  Mesh m;
  auto uv = uv_map(m);
  add_square_chart(m, uv, 3, 0, 0, 1);
  add_square_chart(m, uv, 3, 5, 0, 1, -4, 0);
  const auto val = MP::check_uv_validity(m, uv);
  BOOST_TEST(val.border_intersections.empty());
  BOOST_TEST(val.overlaps.empty());
  BOOST_TEST(val.is_bijective());
  // different vertices along x = 1 (3 and 5 cells): the borders touch (T-contacts), no overlap
  Mesh t;
  auto uvt = uv_map(t);
  add_square_chart(t, uvt, 3, 0, 0, 1);
  add_square_chart(t, uvt, 5, 5, 0, 1, -4, 0);
  const auto valt = MP::check_uv_validity(t, uvt);
  BOOST_TEST(!valt.border_intersections.empty());
  BOOST_TEST(valt.overlaps.empty());
  BOOST_TEST(valt.is_bijective());
  // touching at one corner only
  Mesh c;
  auto uvc = uv_map(c);
  add_square_chart(c, uvc, 2, 0, 0, 1);
  add_square_chart(c, uvc, 2, 5, 5, 1, -4, -4);
  BOOST_TEST(MP::is_bijective(c, uvc));
}

// Seams: a Seam_mesh whose seam sides get the same uv, and a per-corner uv map of a plain mesh,
// first continuous, then with the two sides of a cut moved apart or over each other.
BOOST_AUTO_TEST_CASE(seams_and_corner_maps)
{
  using SM_edge = Mesh::Edge_index;
  using Seam = CGAL::Seam_mesh<Mesh, Mesh::Property_map<SM_edge, bool>, Mesh::Property_map<vertex_descriptor, bool>>;
  Mesh m = make_planar_grid(6);
  auto sem = m.add_property_map<SM_edge, bool>("e:seam", false).first;
  auto svm = m.add_property_map<vertex_descriptor, bool>("v:seam", false).first;
  Seam seam(m, sem, svm);
  // a seam along the segment x = 3, from y = 0 (on the border) to y = 4
  auto vertex_at = [&](int i, int j) { return vertex_descriptor(std::size_t(j * 7 + i)); };
  for(int j = 0; j < 4; ++j) BOOST_REQUIRE(seam.add_seam(vertex_at(3, j), vertex_at(3, j + 1)));
  BOOST_REQUIRE_EQUAL(seam.number_of_seam_edges(), 4u);
  auto huv = m.add_property_map<halfedge_descriptor, Point_2>("h:uv").first;
  for(auto h : halfedges(m)) put(huv, h, Point_2(m.point(target(h, m)).x(), m.point(target(h, m)).y()));
  // on the Seam_mesh both sides of the seam are border halfedges, mapped onto the same segments
  const auto vs = MP::check_uv_validity(seam, huv);
  BOOST_TEST(vs.border_intersections.empty());
  BOOST_TEST(vs.non_injective_vertices.empty());
  BOOST_TEST(vs.is_bijective());

  // the same halfedge map as a per-corner map of the plain mesh
  static_assert(MP::Corner_uv_map<decltype(huv), Mesh>);
  BOOST_TEST(MP::is_bijective(m, huv));
  // cut the grid along x = 3 entirely and move the right part away: two charts, no overlap
  for(auto h : halfedges(m)) {
    if(is_border(h, m)) continue;
    const auto f = face(h, m);
    double cx = 0;
    for(auto v : vertices_around_face(halfedge(f, m), m)) cx += m.point(v).x() / 3;
    const Point_3& p = m.point(target(h, m));
    put(huv, h, Point_2(p.x() + (cx > 3 ? 0.5 : 0.), p.y()));
  }
  const auto vcut = MP::check_uv_validity(m, huv);
  BOOST_TEST(vcut.border_intersections.empty());
  BOOST_TEST(vcut.is_bijective());
  // move it back over the left part instead: the charts overlap
  for(auto h : halfedges(m)) {
    if(is_border(h, m)) continue;
    const auto f = face(h, m);
    double cx = 0;
    for(auto v : vertices_around_face(halfedge(f, m), m)) cx += m.point(v).x() / 3;
    const Point_3& p = m.point(target(h, m));
    put(huv, h, Point_2(p.x() - (cx > 3 ? 0.5 : 0.), p.y()));
  }
  const auto vover = MP::check_uv_validity(m, huv);
  BOOST_TEST(vover.is_locally_injective());
  BOOST_TEST(!vover.overlaps.empty());
  BOOST_TEST(!vover.is_bijective());
}

// Floating-point orientation of nearly collinear points has the wrong sign for some inputs; the
// exact predicate does not. Find such a triple, put it in a mesh and check that the verdict
// follows the exact sign.
BOOST_AUTO_TEST_CASE(exact_orientation_where_floating_point_fails)
{
  using Exact = CGAL::Exact_predicates_exact_constructions_kernel;
  auto naive = [](const Point_2& p, const Point_2& q, const Point_2& r) {
    const double d = (q.x() - p.x()) * (r.y() - p.y()) - (q.y() - p.y()) * (r.x() - p.x());
    return d > 0 ? 1 : (d < 0 ? -1 : 0);
  };
  auto exact = [](const Point_2& p, const Point_2& q, const Point_2& r) {
    return int(CGAL::orientation(Exact::Point_2(p.x(), p.y()), Exact::Point_2(q.x(), q.y()),
                                 Exact::Point_2(r.x(), r.y())));
  };
  // Kettner et al., "Classroom examples of robustness problems": points near the line y = x
  Point_2 p, q(12, 12), r(24, 24);
  bool found = false;
  for(int i = 0; i < 256 && !found; ++i)
    for(int j = 0; j < 256 && !found; ++j) {
      p = Point_2(0.5 + i * std::ldexp(1., -53), 0.5 + j * std::ldexp(1., -53));
      found = naive(p, q, r) != exact(p, q, r) && exact(p, q, r) == -1;
    }
  BOOST_REQUIRE(found);
  // two clearly counterclockwise faces and the near-degenerate one, exactly clockwise
  Mesh m;
  auto uv = uv_map(m);
  auto add = [&](const Point_2& a) {
    const auto v = m.add_vertex(Point_3(a.x(), a.y(), 0));
    put(uv, v, a);
    return v;
  };
  const auto vp = add(p), vq = add(q), vr = add(r), va = add(Point_2(20, 0)), vb = add(Point_2(0, 30));
  m.add_face(vp, va, vq);
  const face_descriptor thin = m.add_face(vp, vq, vr);
  m.add_face(vp, vr, vb);
  const auto val = MP::check_uv_validity(m, uv);
  BOOST_TEST(val.counterclockwise_faces == 2u);
  BOOST_REQUIRE(val.flipped_faces.size() == 1u);
  BOOST_TEST((val.flipped_faces.front() == thin));
}

// Random soups of triangles (corners shared by value, tiny ones, clockwise ones): the overlaps
// are those of the brute-force check, pair for pair.
BOOST_AUTO_TEST_CASE(agrees_with_brute_force_on_random_layouts)
{
  for(unsigned seed = 1; seed <= 40; ++seed) {
    const auto tris = random_uv_triangles(6 + seed % 25, seed);
    Mesh m;
    auto uv = uv_map(m);
    for(const auto& t : tris) {
      vertex_descriptor v[3];
      for(int k = 0; k < 3; ++k) {
        v[k] = m.add_vertex(Point_3(t[k].x(), t[k].y(), 0));
        put(uv, v[k], t[k]);
      }
      // keep each mesh face counterclockwise in 3D-agnostic terms: the mesh only needs faces
      m.add_face(v[0], v[1], v[2]);
    }
    BOOST_REQUIRE(num_faces(m) == tris.size());
    const auto val = MP::check_uv_validity(m, uv);
    const auto expected = brute_force_overlaps(tris);
    const std::set<std::pair<std::size_t, std::size_t>> want(expected.begin(), expected.end());
    BOOST_TEST_CONTEXT("seed " << seed) { BOOST_TEST((pair_set(val) == want)); }
  }
}

// Locally injective layouts of several charts dropped at random, some overlapping: the
// shortcuts (no search for a disk, a search from the border otherwise) must agree with the brute
// force, pair for pair.
BOOST_AUTO_TEST_CASE(shortcuts_agree_with_brute_force)
{
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> pos(0., 3.);
  int with_overlap = 0, without = 0;
  for(int trial = 0; trial < 30; ++trial) {
    Mesh m;
    auto uv = uv_map(m);
    const int charts = 1 + trial % 3;
    for(int c = 0; c < charts; ++c) {
      const double size = 0.3 + 0.7 * (c + 1) / charts;
      add_square_chart(m, uv, 3 + c, 10. * c, 0, size, pos(rng) - 10. * c, pos(rng));
    }
    std::vector<Triangle_uv> tris;
    for(auto f : faces(m)) {
      Triangle_uv t;
      int k = 0;
      for(auto v : vertices_around_face(halfedge(f, m), m)) t[std::size_t(k++)] = get(uv, v);
      tris.push_back(t);
    }
    const auto expected = brute_force_overlaps(tris);
    const bool overlap = !expected.empty();
    (overlap ? with_overlap : without)++;
    const auto val = MP::check_uv_validity(m, uv);
    BOOST_TEST_CONTEXT("trial " << trial)
    {
      BOOST_TEST(val.is_bijective() == !overlap);
      // every pair, also those far from the borders, found by walking from the border
      BOOST_TEST((pair_set(val) == std::set<std::pair<std::size_t, std::size_t>>(expected.begin(), expected.end())));
    }
  }
  BOOST_TEST(with_overlap > 0);
  BOOST_TEST(without > 0);
}

BOOST_AUTO_TEST_CASE(maximum_overlaps_stops_the_search)
{
  // every face on top of the same triangle
  Mesh m;
  auto uv = uv_map(m);
  for(int i = 0; i < 30; ++i) {
    vertex_descriptor v[3];
    const Point_2 q[3] = {{0, 0}, {1, 0}, {0, 1}};
    for(int k = 0; k < 3; ++k) {
      v[k] = m.add_vertex(Point_3(q[k].x() + 2 * i, q[k].y(), 0));
      put(uv, v[k], q[k]);
    }
    m.add_face(v[0], v[1], v[2]);
  }
  const auto all = MP::check_uv_validity(m, uv);
  BOOST_TEST(all.overlaps.size() == 30u * 29u / 2u);
  BOOST_TEST(!all.overlaps_truncated);
  const auto some = MP::check_uv_validity(m, uv, MP::parameters::maximum_overlaps(std::size_t(10)));
  BOOST_TEST(some.overlaps.size() == 10u);
  BOOST_TEST(some.overlaps_truncated);
  BOOST_TEST(!some.is_bijective());
}

BOOST_AUTO_TEST_CASE(results_of_methods_carry_the_verdict)
{
  const Mesh m = make_disk(8, [](double x, double y) { return 0.3 * x * x - 0.2 * y; }, 0.3);
  auto uv = get(CGAL::dynamic_vertex_property_t<Point_2>(), m);
  const MP::Result full = MP::barycentric_map(m, uv);
  BOOST_REQUIRE(full);
  BOOST_TEST(full.is_locally_injective());
  BOOST_TEST(full.is_bijective());
  BOOST_TEST(*full.validity->border_intersections == 0u);
  BOOST_TEST(*full.validity->overlapping_face_pairs == 0u);
  BOOST_TEST(full.validity->non_injective_vertices == 0u);
  const MP::Result local = MP::barycentric_map(m, uv, MP::parameters::check_validity(MP::Validity_check::local));
  BOOST_TEST(local.is_locally_injective());
  BOOST_TEST(!local.validity->overlapping_face_pairs.has_value());
  BOOST_TEST(!local.is_bijective()); // not checked, so not claimed
  const MP::Result none = MP::barycentric_map(m, uv, MP::parameters::check_validity(false));
  BOOST_TEST(!none.validity.has_value());
  BOOST_TEST(!none.is_locally_injective());
}

BOOST_AUTO_TEST_SUITE_END()
