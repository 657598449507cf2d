// pack_charts(): both packers put every chart of a per-corner uv map into the unit square, turned
// and moved but not deformed (every edge of a chart is the same vector, turned by one angle and
// multiplied by the one global scale, to 1e-9), without any overlap or flip (the exact judge on
// the whole corner map) and no two charts closer than the gutter (brute force over every pair of
// triangles of different charts). Charts: generated squares, strips, L-shapes and triangles of
// varied sizes, turned at random, and the charts of data/torus.obj projected onto their planes.
// The raster packer fills at least as much of the atlas as Tetris, and both at least the
// utilization measured once and written here. Bad options and bad input get their status and
// leave the uv alone; Polyhedron_3 packs like Surface_mesh.
#include "brute_force_overlaps.h"
#include "test_utils.h"

#include <CGAL/Mesh_parameterization/packing.h>
#include <CGAL/Mesh_parameterization/segmentation.h>
#include <CGAL/Mesh_parameterization/validity/uv_validity.h>

#include <CGAL/Polyhedron_3.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/graph_traits_Polyhedron_3.h>
#include <CGAL/boost/graph/iterator.h>

#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <random>
#include <utility>
#include <vector>

namespace MP = CGAL::Mesh_parameterization;
using namespace mp_test;

namespace {

using Polyhedron = CGAL::Polyhedron_3<Kernel>;

template <typename TM>
using Chart_map = decltype(get(CGAL::dynamic_face_property_t<std::size_t>(), std::declval<TM&>()));
template <typename TM>
using Corner_map = decltype(get(CGAL::dynamic_halfedge_property_t<Point_2>(), std::declval<TM&>()));

// Charts, each a connected component of `tm` in the plane z = 0 whose corner uv are its x and y:
// in turn a k x k square of cells (k in 1..3), a strip of 4 to 12 cells, an L of two arms of 2
// to 6 cells, and a single triangle; cells of side 0.5 to 2, turned by a random angle and moved
// by up to 10, so that the input charts overlap each other.
template <typename TM>
struct Synthetic_charts
{
  using face_descriptor = typename boost::graph_traits<TM>::face_descriptor;
  TM tm;
  std::vector<std::pair<face_descriptor, std::size_t>> face_chart;
  std::size_t charts = 0;

  Synthetic_charts(std::size_t count, unsigned seed)
  {
    using vertex_descriptor = typename boost::graph_traits<TM>::vertex_descriptor;
    std::mt19937 g(seed);
    auto unit = [&] { return brute_force_internal::unit(g); };
    auto vpm = get(CGAL::vertex_point, tm);
    for(std::size_t c = 0; c < count; ++c) {
      std::vector<std::array<int, 2>> cells;
      std::vector<std::array<std::array<double, 2>, 3>> triangles; // in cell units
      switch(c % 4) {
        case 0: {
          const int k = 1 + int(3 * unit());
          for(int i = 0; i < k; ++i)
            for(int j = 0; j < k; ++j) cells.push_back({i, j});
          break;
        }
        case 1: {
          const int n = 4 + int(9 * unit());
          for(int i = 0; i < n; ++i) cells.push_back({i, 0});
          break;
        }
        case 2: {
          const int a = 2 + int(5 * unit()), b = 2 + int(5 * unit());
          for(int i = 0; i < a; ++i) cells.push_back({i, 0});
          for(int j = 1; j < b; ++j) cells.push_back({0, j});
          break;
        }
        default:
          triangles.push_back({{{0., 0.}, {2., 0.}, {0.4 + unit(), 0.5 + unit()}}});
      }
      const double size = 0.5 + 1.5 * unit(), angle = 2 * M_PI * unit();
      const double dx = 10 * unit(), dy = 10 * unit();
      auto place = [&](double x, double y) {
        return Point_3(size * (std::cos(angle) * x - std::sin(angle) * y) + dx,
                       size * (std::sin(angle) * x + std::cos(angle) * y) + dy, 0);
      };
      std::map<std::array<int, 2>, vertex_descriptor> grid;
      auto grid_vertex = [&](int i, int j) {
        auto it = grid.find({i, j});
        if(it != grid.end()) return it->second;
        const vertex_descriptor v = add_vertex(tm);
        put(vpm, v, place(i, j));
        return grid[{i, j}] = v;
      };
      auto add = [&](vertex_descriptor a, vertex_descriptor b, vertex_descriptor d) {
        const face_descriptor f = CGAL::Euler::add_face(std::array<vertex_descriptor, 3>{a, b, d}, tm);
        BOOST_REQUIRE(f != boost::graph_traits<TM>::null_face());
        face_chart.emplace_back(f, c);
      };
      for(const auto& [i, j] : cells) {
        add(grid_vertex(i, j), grid_vertex(i + 1, j), grid_vertex(i + 1, j + 1));
        add(grid_vertex(i, j), grid_vertex(i + 1, j + 1), grid_vertex(i, j + 1));
      }
      for(const auto& t : triangles) {
        std::array<vertex_descriptor, 3> v;
        for(int k = 0; k < 3; ++k) {
          v[k] = add_vertex(tm);
          put(vpm, v[k], place(t[k][0], t[k][1]));
        }
        add(v[0], v[1], v[2]);
      }
    }
    charts = count;
  }

  // the chart of every face (its component), and the corner uv (x, y)
  Chart_map<TM> chart_map(std::size_t id_stride = 1)
  {
    auto chart = get(CGAL::dynamic_face_property_t<std::size_t>(), tm);
    for(const auto& [f, c] : face_chart) put(chart, f, c * id_stride);
    return chart;
  }
  Corner_map<TM> corner_uv()
  {
    auto uv = get(CGAL::dynamic_halfedge_property_t<Point_2>(), tm);
    auto vpm = get(CGAL::vertex_point, tm);
    for(auto f : faces(tm))
      for(auto h : CGAL::halfedges_around_face(halfedge(f, tm), tm))
        put(uv, h, Point_2(get(vpm, target(h, tm)).x(), get(vpm, target(h, tm)).y()));
    return uv;
  }
};

// Every corner uv in [0, 1] x [0, height].
template <typename TM, typename Uv>
bool uv_inside(const TM& tm, const Uv& uv, double height = 1)
{
  for(auto f : faces(tm))
    for(auto h : CGAL::halfedges_around_face(halfedge(f, tm), tm)) {
      const Point_2 p = get(uv, h);
      if(!(p.x() >= 0 && p.x() <= 1 && p.y() >= 0 && p.y() <= height)) return false;
    }
  return true;
}

// Whether every chart was moved rigidly (a rotation, no mirror) and scaled by `scale`: each edge
// vector of a face, after, is the one before turned by the chart's angle (that of its first
// edge) and multiplied by scale, to 1e-9 of its length. With `rotations` false the angle is 0.
template <typename TM, typename Charts, typename Uv>
boost::test_tools::assertion_result moved_rigidly(const TM& tm, const Charts& chart, const Uv& before, const Uv& after,
                                                  double scale, bool rotations = true)
{
  std::map<std::size_t, std::array<double, 2>> turn; // (cos, sin) of each chart
  for(auto f : faces(tm))
    for(auto h : CGAL::halfedges_around_face(halfedge(f, tm), tm)) {
      const auto p = prev(h, tm);
      const double bx = get(before, h).x() - get(before, p).x(), by = get(before, h).y() - get(before, p).y();
      const double ax = get(after, h).x() - get(after, p).x(), ay = get(after, h).y() - get(after, p).y();
      const double b = std::hypot(bx, by), a = std::hypot(ax, ay);
      auto it = turn.find(get(chart, f));
      if(it == turn.end())
        it = turn.emplace(get(chart, f), std::array<double, 2>{(ax * bx + ay * by) / (a * b), (bx * ay - by * ax) / (a * b)}).first;
      const auto [c, s] = it->second;
      const double ex = scale * (c * bx - s * by) - ax, ey = scale * (s * bx + c * by) - ay;
      if(std::hypot(ex, ey) > 1e-9 * scale * b || (!rotations && std::abs(s) > 1e-12)) {
        boost::test_tools::assertion_result r(false);
        r.message() << "chart " << get(chart, f) << ": an edge of length " << b << " became " << a << " for a scale of "
                    << scale << ", error " << std::hypot(ex, ey) << " (turn " << c << ", " << s << ")";
        return r;
      }
    }
  return true;
}

// The judge's verdict on the whole corner map: no flip, no degenerate face, no fold, no
// overlapping pair, no border intersection (the charts do not touch: gutter > 0).
template <typename TM, typename Uv>
boost::test_tools::assertion_result bijective(const TM& tm, const Uv& uv)
{
  const auto v = MP::check_uv_validity(tm, uv);
  boost::test_tools::assertion_result r(v.is_bijective() && v.border_intersections.empty());
  r.message() << v.flipped_faces.size() << " flipped, " << v.degenerate_faces.size() << " degenerate, "
              << v.non_injective_vertices.size() << " fold vertices, " << v.overlaps.size() << " overlapping pairs, "
              << v.border_intersections.size() << " border intersections";
  return r;
}

// The least distance between triangles of different charts, by brute force over every pair of
// edges (the triangles do not overlap: the judge said so).
template <typename TM, typename Charts, typename Uv>
double least_distance_between_charts(const TM& tm, const Charts& chart, const Uv& uv)
{
  std::vector<std::pair<std::size_t, Kernel::Segment_2>> edges;
  for(auto f : faces(tm))
    for(auto h : CGAL::halfedges_around_face(halfedge(f, tm), tm))
      edges.emplace_back(get(chart, f), Kernel::Segment_2(get(uv, prev(h, tm)), get(uv, h)));
  double least = std::numeric_limits<double>::infinity();
  for(std::size_t i = 0; i < edges.size(); ++i)
    for(std::size_t j = i + 1; j < edges.size(); ++j)
      if(edges[i].first != edges[j].first)
        least = std::min(least, CGAL::squared_distance(edges[i].second, edges[j].second));
  return std::sqrt(least);
}

template <typename TM, typename Uv>
Corner_map<TM> copy_of(TM& tm, const Uv& uv)
{
  auto out = get(CGAL::dynamic_halfedge_property_t<Point_2>(), tm);
  for(auto h : halfedges(tm))
    if(face(h, tm) != boost::graph_traits<TM>::null_face()) put(out, h, get(uv, h));
  return out;
}

// The utilization each packer reaches at least on the 60 generated charts at 512 x 512 texels
// with a 2-texel gutter, measured once (raster 0.790, Tetris 0.477 for seed 7), with a margin.
constexpr double raster_utilization_bound = 0.75;
constexpr double tetris_utilization_bound = 0.45;

} // namespace

BOOST_AUTO_TEST_SUITE(packing)

BOOST_AUTO_TEST_CASE(both_packers_put_generated_charts_in_the_unit_square_rigidly_without_overlap)
{
  Synthetic_charts<Mesh> s(60, 7);
  const auto chart = s.chart_map();
  const auto input = s.corner_uv();
  double utilization[2] = {0, 0};
  for(const auto strategy : {MP::Packing_strategy::tetris, MP::Packing_strategy::raster}) {
    BOOST_TEST_CONTEXT(to_string(strategy))
    {
      auto uv = copy_of(s.tm, input);
      const MP::Packing_result r =
        MP::pack_charts(s.tm, chart, uv, MP::parameters::packing_strategy(strategy).atlas_resolution(512));
      BOOST_REQUIRE_MESSAGE(r, r.message());
      BOOST_TEST_MESSAGE(r.message() << ", scale " << r.scale << ", " << r.attempts << " attempts, "
                                     << r.rotated_charts << " rotated");
      BOOST_TEST(r.strategy == to_string(strategy));
      BOOST_TEST(r.number_of_charts == 60u);
      BOOST_TEST(r.width_in_texels == 512u);
      BOOST_TEST(r.height_in_texels == 512u);
      BOOST_TEST(uv_inside(s.tm, uv));
      BOOST_TEST(bijective(s.tm, uv));
      BOOST_TEST(moved_rigidly(s.tm, chart, input, uv, r.scale));
      // the utilization is what the uv cover
      double area = 0;
      for(auto f : faces(s.tm)) {
        const auto h = halfedge(f, s.tm);
        area += CGAL::area(get(uv, prev(h, s.tm)), get(uv, h), get(uv, next(h, s.tm)));
      }
      BOOST_TEST(r.utilization == area, boost::test_tools::tolerance(1e-9));
      utilization[strategy == MP::Packing_strategy::raster] = r.utilization;
    }
  }
  BOOST_TEST(utilization[0] >= tetris_utilization_bound);
  BOOST_TEST(utilization[1] >= raster_utilization_bound);
  BOOST_TEST(utilization[1] >= utilization[0]);
}

BOOST_AUTO_TEST_CASE(no_two_charts_come_closer_than_the_gutter)
{
  Synthetic_charts<Mesh> s(14, 3);
  const auto chart = s.chart_map();
  const auto input = s.corner_uv();
  for(const auto strategy : {MP::Packing_strategy::tetris, MP::Packing_strategy::raster})
    for(const double gutter : {0.5, 1.0, 3.0, 6.0}) {
      BOOST_TEST_CONTEXT(to_string(strategy) << ", gutter " << gutter)
      {
        auto uv = copy_of(s.tm, input);
        const MP::Packing_result r = MP::pack_charts(
          s.tm, chart, uv, MP::parameters::packing_strategy(strategy).atlas_resolution(128).gutter(gutter));
        BOOST_REQUIRE_MESSAGE(r, r.message());
        BOOST_TEST(uv_inside(s.tm, uv));
        BOOST_TEST(bijective(s.tm, uv));
        BOOST_TEST(least_distance_between_charts(s.tm, chart, uv) * 128 >= gutter);
      }
    }
  // no gutter: the charts may touch, never overlap
  auto uv = copy_of(s.tm, input);
  const MP::Packing_result r = MP::pack_charts(s.tm, chart, uv, MP::parameters::atlas_resolution(128).gutter(0));
  BOOST_REQUIRE_MESSAGE(r, r.message());
  BOOST_TEST(MP::check_uv_validity(s.tm, uv).overlaps.empty());
  BOOST_TEST(uv_inside(s.tm, uv));
}

BOOST_AUTO_TEST_CASE(without_rotations_every_chart_keeps_its_orientation)
{
  Synthetic_charts<Mesh> s(30, 11);
  const auto chart = s.chart_map();
  const auto input = s.corner_uv();
  for(const auto strategy : {MP::Packing_strategy::tetris, MP::Packing_strategy::raster}) {
    BOOST_TEST_CONTEXT(to_string(strategy))
    {
      auto uv = copy_of(s.tm, input);
      const MP::Packing_result r = MP::pack_charts(
        s.tm, chart, uv, MP::parameters::packing_strategy(strategy).atlas_resolution(256).allow_rotations(false));
      BOOST_REQUIRE_MESSAGE(r, r.message());
      BOOST_TEST(r.rotated_charts == 0u);
      BOOST_TEST(uv_inside(s.tm, uv));
      BOOST_TEST(bijective(s.tm, uv));
      BOOST_TEST(moved_rigidly(s.tm, chart, input, uv, r.scale, false));
    }
  }
}

BOOST_AUTO_TEST_CASE(a_free_aspect_atlas_is_as_wide_and_fills_at_least_as_much)
{
  Synthetic_charts<Mesh> s(40, 5);
  const auto chart = s.chart_map();
  const auto input = s.corner_uv();
  for(const auto strategy : {MP::Packing_strategy::tetris, MP::Packing_strategy::raster}) {
    BOOST_TEST_CONTEXT(to_string(strategy))
    {
      auto square_uv = copy_of(s.tm, input);
      const MP::Packing_result square =
        MP::pack_charts(s.tm, chart, square_uv, MP::parameters::packing_strategy(strategy).atlas_resolution(256));
      auto uv = copy_of(s.tm, input);
      const MP::Packing_result r = MP::pack_charts(
        s.tm, chart, uv, MP::parameters::packing_strategy(strategy).atlas_resolution(256).square_atlas(false));
      BOOST_REQUIRE_MESSAGE(square, square.message());
      BOOST_REQUIRE_MESSAGE(r, r.message());
      BOOST_TEST(r.width_in_texels == 256u);
      BOOST_TEST(r.height_in_texels <= 256u);
      BOOST_TEST(uv_inside(s.tm, uv, double(r.height_in_texels) / 256));
      BOOST_TEST(bijective(s.tm, uv));
      BOOST_TEST(moved_rigidly(s.tm, chart, input, uv, r.scale));
      // the square packing is one of those a free aspect may keep, cropped to its rows
      BOOST_TEST(r.utilization >= square.utilization);
    }
  }
}

BOOST_AUTO_TEST_CASE(chart_ids_need_not_be_consecutive)
{
  Synthetic_charts<Mesh> s(12, 2);
  const auto chart = s.chart_map(10); // ids 0, 10, 20, ...
  auto uv = s.corner_uv();
  const auto input = copy_of(s.tm, uv);
  const MP::Packing_result r = MP::pack_charts(s.tm, chart, uv, MP::parameters::atlas_resolution(128));
  BOOST_REQUIRE_MESSAGE(r, r.message());
  BOOST_TEST(r.number_of_charts == 12u);
  BOOST_TEST(bijective(s.tm, uv));
  BOOST_TEST(moved_rigidly(s.tm, chart, input, uv, r.scale));
}

// The charts of a closed mesh, each projected onto its own best plane (the area-weighted normal):
// injective on the charts of data/torus.obj, which the judge checks before packing.
BOOST_AUTO_TEST_CASE(the_charts_of_a_segmented_torus_pack_without_overlap)
{
  Mesh m = read_mesh(data_file("torus.obj"));
  BOOST_REQUIRE(!m.is_empty());
  auto chart = get(CGAL::dynamic_face_property_t<std::size_t>(), m);
  const MP::Segmentation_result seg = MP::segment_into_charts(m, chart);
  BOOST_REQUIRE_MESSAGE(seg, seg.message());
  std::vector<Kernel::Vector_3> normal(seg.number_of_charts, Kernel::Vector_3(0, 0, 0));
  for(auto f : m.faces()) {
    const auto h = m.halfedge(f);
    const Point_3 &p = m.point(m.source(h)), &q = m.point(m.target(h)), &r = m.point(m.target(m.next(h)));
    normal[get(chart, f)] = normal[get(chart, f)] + CGAL::cross_product(q - p, r - p);
  }
  auto input = get(CGAL::dynamic_halfedge_property_t<Point_2>(), m);
  for(auto f : m.faces()) {
    Kernel::Vector_3 n = normal[get(chart, f)];
    n = n / std::sqrt(n.squared_length());
    const Kernel::Vector_3 a = std::abs(n.x()) < 0.9 ? Kernel::Vector_3(1, 0, 0) : Kernel::Vector_3(0, 1, 0);
    Kernel::Vector_3 u = CGAL::cross_product(n, a);
    u = u / std::sqrt(u.squared_length());
    const Kernel::Vector_3 v = CGAL::cross_product(n, u);
    for(auto h : CGAL::halfedges_around_face(m.halfedge(f), m)) {
      const Kernel::Vector_3 p = m.point(m.target(h)) - CGAL::ORIGIN;
      put(input, h, Point_2(p * u, p * v));
    }
  }
  // each chart's projection is a valid map: no flip, fold or overlap within a chart
  const auto before = MP::check_uv_validity(m, input);
  BOOST_REQUIRE(before.is_locally_injective());
  for(const auto& [f, g] : before.overlaps) BOOST_REQUIRE(get(chart, f) != get(chart, g));

  for(const auto strategy : {MP::Packing_strategy::tetris, MP::Packing_strategy::raster}) {
    BOOST_TEST_CONTEXT(to_string(strategy))
    {
      auto uv = copy_of(m, input);
      const MP::Packing_result r = MP::pack_charts(m, chart, uv, MP::parameters::packing_strategy(strategy));
      BOOST_REQUIRE_MESSAGE(r, r.message());
      BOOST_TEST_MESSAGE("torus.obj: " << r.message() << ", scale " << r.scale << ", " << r.attempts << " attempts");
      BOOST_TEST(r.number_of_charts == seg.number_of_charts);
      BOOST_TEST(uv_inside(m, uv));
      BOOST_TEST(bijective(m, uv));
      BOOST_TEST(moved_rigidly(m, chart, input, uv, r.scale));
      // measured once: raster 0.567, Tetris 0.384
      BOOST_TEST(r.utilization >= (strategy == MP::Packing_strategy::raster ? 0.53 : 0.35));
    }
  }
}

BOOST_AUTO_TEST_CASE(bad_options_and_bad_input_get_their_status_and_leave_the_uv_alone)
{
  Synthetic_charts<Mesh> s(8, 1);
  const auto chart = s.chart_map();
  auto uv = s.corner_uv();
  const auto input = copy_of(s.tm, uv);
  auto unchanged = [&] {
    for(auto h : halfedges(s.tm))
      if(!is_border(h, s.tm) && get(uv, h) != get(input, h)) return false;
    return true;
  };
  auto status = [&](const auto& np) { return MP::pack_charts(s.tm, chart, uv, np).status(); };
  using MP::Status;
  BOOST_TEST(status(MP::parameters::atlas_resolution(7)) == Status::Invalid_option);
  BOOST_TEST(status(MP::parameters::atlas_resolution(16385)) == Status::Invalid_option);
  BOOST_TEST(status(MP::parameters::atlas_resolution(100.5)) == Status::Invalid_option);
  BOOST_TEST(status(MP::parameters::gutter(-1)) == Status::Invalid_option);
  BOOST_TEST(status(MP::parameters::gutter(std::numeric_limits<double>::quiet_NaN())) == Status::Invalid_option);
  BOOST_TEST(unchanged());

  // too many charts for the resolution with the gutter, whatever the scale
  {
    Synthetic_charts<Mesh> many(40, 4);
    auto many_uv = many.corner_uv();
    const MP::Packing_result r =
      MP::pack_charts(many.tm, many.chart_map(), many_uv, MP::parameters::atlas_resolution(8).gutter(2));
    BOOST_TEST(r.status() == Status::Invalid_option);
    BOOST_TEST(r.message().find("do not fit") != std::string::npos, r.message());
  }
  // a corner uv that is not finite
  const auto some = *std::find_if(halfedges(s.tm).begin(), halfedges(s.tm).end(),
                                  [&](auto h) { return !is_border(h, s.tm); });
  put(uv, some, Point_2(std::numeric_limits<double>::infinity(), 0));
  BOOST_TEST(status(CGAL::parameters::default_values()) == Status::Non_finite_coordinates);
  put(uv, some, get(input, some));
  // a chart of zero area: every corner of chart 3 at one point
  for(const auto& [f, c] : s.face_chart)
    if(c == 3)
      for(auto h : CGAL::halfedges_around_face(halfedge(f, s.tm), s.tm)) put(uv, h, Point_2(1, 2));
  BOOST_TEST(status(CGAL::parameters::default_values()) == Status::Degenerate_face);
  for(const auto& [f, c] : s.face_chart)
    if(c == 3)
      for(auto h : CGAL::halfedges_around_face(halfedge(f, s.tm), s.tm)) put(uv, h, get(input, h));
  BOOST_TEST(unchanged());

  // an empty mesh, a mesh with a quad
  Mesh empty;
  auto empty_uv = get(CGAL::dynamic_halfedge_property_t<Point_2>(), empty);
  BOOST_TEST(MP::pack_charts(empty, get(CGAL::dynamic_face_property_t<std::size_t>(), empty), empty_uv).status() ==
             Status::Empty_mesh);
  Mesh quad;
  quad.add_face(quad.add_vertex(Point_3(0, 0, 0)), quad.add_vertex(Point_3(1, 0, 0)), quad.add_vertex(Point_3(1, 1, 0)),
                quad.add_vertex(Point_3(0, 1, 0)));
  auto quad_uv = get(CGAL::dynamic_halfedge_property_t<Point_2>(), quad);
  auto quad_chart = get(CGAL::dynamic_face_property_t<std::size_t>(), quad);
  for(auto f : faces(quad)) put(quad_chart, f, std::size_t(0));
  for(auto h : halfedges(quad)) put(quad_uv, h, Point_2(quad.point(quad.target(h)).x(), quad.point(quad.target(h)).y()));
  BOOST_TEST(MP::pack_charts(quad, quad_chart, quad_uv).status() == Status::Not_triangle_mesh);
}

BOOST_AUTO_TEST_CASE(a_polyhedron_packs_like_a_surface_mesh)
{
  Synthetic_charts<Mesh> s(30, 9);
  Synthetic_charts<Polyhedron> p(30, 9);
  auto s_uv = s.corner_uv();
  auto p_uv = p.corner_uv();
  const auto p_input = copy_of(p.tm, p_uv);
  const auto p_chart = p.chart_map();
  const MP::Packing_result rs = MP::pack_charts(s.tm, s.chart_map(), s_uv, MP::parameters::atlas_resolution(256));
  const MP::Packing_result rp = MP::pack_charts(p.tm, p_chart, p_uv, MP::parameters::atlas_resolution(256));
  BOOST_REQUIRE_MESSAGE(rp, rp.message());
  BOOST_TEST(rp.number_of_charts == 30u);
  BOOST_TEST(bijective(p.tm, p_uv));
  BOOST_TEST(moved_rigidly(p.tm, p_chart, p_input, p_uv, rp.scale));
  // the same charts, read in the same order: the same packing
  BOOST_TEST(rp.scale == rs.scale, boost::test_tools::tolerance(1e-12));
  BOOST_TEST(rp.utilization == rs.utilization, boost::test_tools::tolerance(1e-12));
}

BOOST_AUTO_TEST_SUITE_END()
