// compute_atlas(): on closed, higher-genus, multi-border, several-component meshes of data/ (and
// on every mesh of the shared set that is not broken, when the set is present), the atlas is one
// map in [0,1]^2 with no flipped face and no two faces overlapping (the library's exact judge, and
// on small meshes an independent brute-force intersection of every pair of uv triangles), with as
// few charts and as high a utilization as measured once; the uv agree across every
// edge inside a chart (each chart is one continuous map); the chart ids partition the faces;
// every chart keeps its 3D area up to one common scale (one texel density); the stretch is within
// its bound. Bad options and bad meshes get their status; the input mesh is not modified.
#include "analytic_meshes.h"
#include "brute_force_overlaps.h"
#include "test_utils.h"

#include <CGAL/Mesh_parameterization/IO/read_and_repair_mesh.h>
#include <CGAL/Mesh_parameterization/atlas.h>

#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/boost/graph/graph_traits_Polyhedron_3.h>
#include <CGAL/boost/graph/copy_face_graph.h>

#include <boost/test/unit_test.hpp>

#include <algorithm>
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
using Corner_map = Mesh::Property_map<halfedge_descriptor, Point_2>;

struct Atlas_run
{
  MP::Atlas_result result;
  Chart_map chart;
  Corner_map uv;
};

template <typename NP = CGAL::parameters::Default_named_parameters>
Atlas_run run_atlas(Mesh& m, const NP& np = CGAL::parameters::default_values())
{
  Atlas_run run;
  run.chart = m.add_property_map<face_descriptor, std::size_t>("f:atlas_test_chart", 0).first;
  run.uv = m.add_property_map<halfedge_descriptor, Point_2>("h:atlas_test_uv", Point_2(0, 0)).first;
  run.result = MP::compute_atlas(m, run.chart, run.uv, np);
  return run;
}

double triangle_area(const Point_2& p, const Point_2& q, const Point_2& r)
{
  return ((q.x() - p.x()) * (r.y() - p.y()) - (r.x() - p.x()) * (q.y() - p.y())) / 2;
}

// What every atlas must be, checked here from the uv and the chart ids alone.
void check_atlas(Mesh& m, const Atlas_run& run, const std::string& name, double stretch_bound = 1.1)
{
  const MP::Atlas_result& r = run.result;
  BOOST_TEST_REQUIRE(bool(r), name << ": " << r.message());
  BOOST_TEST(r.is_bijective(), name);
  BOOST_TEST(r.number_of_charts == r.charts.size(), name);
  BOOST_TEST(r.number_of_charts >= 1u, name);
  // every uv finite and in the unit square, every chart id in range, every chart non-empty
  std::size_t outside = 0, bad_id = 0;
  std::vector<std::size_t> faces_of(r.number_of_charts, 0);
  std::vector<double> uv_area(r.number_of_charts, 0), area(r.number_of_charts, 0);
  for(face_descriptor f : m.faces()) {
    const std::size_t c = get(run.chart, f);
    if(c >= r.number_of_charts) {
      ++bad_id;
      continue;
    }
    ++faces_of[c];
    std::vector<Point_2> t;
    for(halfedge_descriptor h : CGAL::halfedges_around_face(m.halfedge(f), m)) {
      const Point_2& p = get(run.uv, h);
      outside += !(p.x() >= 0 && p.x() <= 1 && p.y() >= 0 && p.y() <= 1);
      t.push_back(p);
    }
    uv_area[c] += triangle_area(t[0], t[1], t[2]);
    area[c] += CGAL::Polygon_mesh_processing::face_area(f, m);
  }
  BOOST_TEST(outside == 0u, name);
  BOOST_TEST(bad_id == 0u, name);
  std::size_t empty = 0, counted_wrong = 0;
  for(std::size_t c = 0; c < r.number_of_charts; ++c) {
    empty += faces_of[c] == 0;
    counted_wrong += faces_of[c] != r.charts[c].faces;
  }
  BOOST_TEST(empty == 0u, name);
  BOOST_TEST(counted_wrong == 0u, name);
  // one texel density: uv area / (3D area times importance) is the same for every chart (each
  // counterclockwise)
  double density = -1;
  std::size_t other_density = 0, clockwise = 0;
  for(std::size_t c = 0; c < r.number_of_charts; ++c) {
    if(!(area[c] > 0)) continue;
    clockwise += uv_area[c] <= 0;
    const double d = uv_area[c] / (area[c] * r.charts[c].importance);
    if(density < 0) density = d;
    other_density += std::abs(d - density) > 1e-6 * density;
  }
  BOOST_TEST(clockwise == 0u, name);
  BOOST_TEST(other_density == 0u, name);
  // inside a chart, the two faces of an edge give its ends the same uv
  std::size_t torn = 0;
  for(auto e : m.edges()) {
    const halfedge_descriptor h = m.halfedge(e), o = m.opposite(h);
    if(m.is_border(h) || m.is_border(o) || get(run.chart, m.face(h)) != get(run.chart, m.face(o))) continue;
    // h and o run along the edge both ways: target(h) is the corner of face(o) at source(o)...
    const Point_2 h_target = get(run.uv, h), o_target = get(run.uv, o);
    const Point_2 h_source = get(run.uv, m.prev(h)), o_source = get(run.uv, m.prev(o));
    torn += h_target != o_source || h_source != o_target;
  }
  BOOST_TEST(torn == 0u, name);
  BOOST_TEST(r.l2_stretch >= 1 - 1e-9, name);
  BOOST_TEST(r.l2_stretch <= stretch_bound, name);
  BOOST_TEST(r.packing.utilization > 0, name);
  BOOST_TEST(r.packing.utilization <= 1, name);
}

// every pair of uv triangles, intersected exactly: no two with a common interior
std::size_t brute_force_overlap_count(const Mesh& m, const Corner_map& uv)
{
  std::vector<Triangle_uv> tris;
  for(face_descriptor f : m.faces()) {
    const halfedge_descriptor h = m.halfedge(f);
    tris.push_back({get(uv, h), get(uv, m.next(h)), get(uv, m.next(m.next(h)))});
  }
  return brute_force_overlaps(tris).size();
}

} // namespace

BOOST_AUTO_TEST_SUITE(atlas)

BOOST_AUTO_TEST_CASE(a_cube_gets_a_valid_atlas_checked_by_brute_force)
{
  Mesh cube = make_grid_cube(3);
  const Atlas_run run = run_atlas(cube);
  check_atlas(cube, run, "cube");
  BOOST_TEST(run.result.number_of_charts >= 2u); // a closed surface is no disk
  BOOST_TEST(brute_force_overlap_count(cube, run.uv) == 0u);
  BOOST_TEST(run.result.seam_length > 0);
}

BOOST_AUTO_TEST_CASE(two_cubes_are_packed_into_one_atlas)
{
  Mesh two = make_grid_cube(3, 10., make_grid_cube(2));
  const Atlas_run run = run_atlas(two);
  check_atlas(two, run, "two cubes");
  BOOST_TEST(brute_force_overlap_count(two, run.uv) == 0u);
}

BOOST_AUTO_TEST_CASE(closed_higher_genus_and_multi_border_meshes_of_data)
{
  for(const char* name : {"cow.off", "double-torus-example.off", "eight.off", "torus.obj",
                          "elephant-with-holes.off", "head_3_borders.off", "nefertiti.off"}) {
    Mesh m = read_mesh(data_file(name));
    BOOST_TEST_REQUIRE(!is_empty(m), name);
    const Atlas_run run = run_atlas(m);
    check_atlas(m, run, name);
    BOOST_TEST_MESSAGE(name << ": " << run.result.number_of_charts << " charts (" << run.result.segmentation.number_of_charts
                            << " from the segmentation), utilization " << run.result.packing.utilization
                            << ", L2 stretch " << run.result.l2_stretch);
  }
}

// Genus 5: a plate with five holes gets a valid atlas within the stretch bound.
BOOST_AUTO_TEST_CASE(a_closed_genus_5_plate)
{
  Mesh plate = make_plate_with_holes(5);
  const Atlas_run run = run_atlas(plate);
  check_atlas(plate, run, "genus-5 plate");
  BOOST_TEST_MESSAGE("genus-5 plate: " << run.result.number_of_charts << " charts, utilization "
                                       << run.result.packing.utilization << ", L2 stretch " << run.result.l2_stretch);
}

BOOST_AUTO_TEST_CASE(every_segmentation_and_chart_method)
{
  using MP::Segmentation_strategy;
  for(const char* name : {"eight.off", "cow.off"}) {
    for(const auto strategy : {Segmentation_strategy::vsa, Segmentation_strategy::features}) {
      Mesh m = read_mesh(data_file(name));
      const Atlas_run run = run_atlas(m, MP::parameters::segmentation_strategy(strategy));
      check_atlas(m, run, std::string(name) + ", " + std::string(MP::to_string(strategy)));
      BOOST_TEST(run.result.segmentation.strategy == MP::to_string(strategy));
    }
    Mesh m = read_mesh(data_file(name));
    const Atlas_run run = run_atlas(m, MP::parameters::chart_method(MP::Chart_method::lscm));
    check_atlas(m, run, std::string(name) + ", lscm");
    std::size_t by_abf = 0;
    for(const auto& c : run.result.charts) by_abf += c.method == "abf++";
    BOOST_TEST(by_abf == 0u);
  }
}

// face_importance_map: the faces of the cow above its median height count 4 times. Each chart's
// importance is its faces' mean weighted by area (charts not split), its uv area is that times
// its 3D area times one scale for all (check_atlas), and an importance that is not a finite
// positive number is refused.
BOOST_AUTO_TEST_CASE(face_importance_scales_the_texel_density_of_charts)
{
  Mesh m = read_mesh(data_file("cow.off"));
  auto importance = m.add_property_map<face_descriptor, double>("f:importance", 1.).first;
  auto height = [&](face_descriptor f) {
    double z = 0;
    for(auto v : CGAL::vertices_around_face(m.halfedge(f), m)) z += m.point(v).z();
    return z / 3;
  };
  std::vector<double> heights;
  for(face_descriptor f : m.faces()) heights.push_back(height(f));
  std::nth_element(heights.begin(), heights.begin() + std::ptrdiff_t(heights.size() / 2), heights.end());
  const double median = heights[heights.size() / 2];
  for(face_descriptor f : m.faces()) put(importance, f, height(f) > median ? 4. : 1.);
  const Atlas_run run = run_atlas(m, MP::parameters::face_importance_map(importance));
  check_atlas(m, run, "cow, importance", std::numeric_limits<double>::infinity());
  std::vector<double> weighted(run.result.number_of_charts, 0), area(run.result.number_of_charts, 0);
  for(face_descriptor f : m.faces()) {
    const double a = CGAL::Polygon_mesh_processing::face_area(f, m);
    weighted[get(run.chart, f)] += a * get(importance, f);
    area[get(run.chart, f)] += a;
  }
  std::size_t wrong = 0, unsplit = 0, both = 0;
  for(std::size_t c = 0; c < run.result.number_of_charts; ++c) {
    const MP::Atlas_chart& chart = run.result.charts[c];
    BOOST_TEST((chart.importance >= 1 - 1e-12 && chart.importance <= 4 + 1e-12), c); // a mean, rounded
    both += chart.importance > 1 + 1e-9 && chart.importance < 4 - 1e-9;
    if(chart.splits > 0) continue;
    ++unsplit;
    wrong += std::abs(chart.importance - weighted[c] / area[c]) > 1e-9 * chart.importance;
  }
  BOOST_TEST(unsplit > 0u);
  BOOST_TEST(wrong == 0u);
  BOOST_TEST_MESSAGE("cow with importance: " << run.result.number_of_charts << " charts, " << both
                                             << " with faces of both importances");
  // the same atlas without the map has every importance 1
  Mesh plain = read_mesh(data_file("cow.off"));
  const Atlas_run unweighted = run_atlas(plain);
  std::size_t not_one = 0;
  for(const auto& chart : unweighted.result.charts) not_one += chart.importance != 1;
  BOOST_TEST(not_one == 0u);

  for(const double bad : {0., -1., std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    put(importance, *m.faces().begin(), bad);
    const Atlas_run refused = run_atlas(m, MP::parameters::face_importance_map(importance));
    BOOST_TEST(refused.result.status() == MP::Status::Invalid_option, refused.result.message());
  }
}

// Merging: each merge replaces two charts by one, the merged charts are disks mapped by LSCM
// under the stretch bound, and the seams get shorter.
BOOST_AUTO_TEST_CASE(merging_neighbouring_charts_leaves_fewer_charts_and_shorter_seams)
{
  Mesh m = read_mesh(data_file("cow.off"));
  const Atlas_run apart = run_atlas(m, MP::parameters::merge_charts(false));
  check_atlas(m, apart, "cow, no merges");
  BOOST_TEST(apart.result.merges == 0u);
  Mesh m2 = read_mesh(data_file("cow.off"));
  const Atlas_run merged = run_atlas(m2);
  check_atlas(m2, merged, "cow, merged");
  const MP::Atlas_result& r = merged.result;
  BOOST_TEST(r.merges > 0u);
  BOOST_TEST(r.number_of_charts + r.merges == apart.result.number_of_charts);
  BOOST_TEST(r.seam_length < apart.result.seam_length);
  std::size_t merges = 0, not_lscm = 0, above = 0;
  for(const MP::Atlas_chart& c : r.charts) {
    merges += c.merges;
    if(c.merges == 0) continue;
    not_lscm += c.method != "lscm";
    above += !(c.l2_stretch <= 1.1);
  }
  BOOST_TEST(merges == r.merges);
  BOOST_TEST(not_lscm == 0u);
  BOOST_TEST(above == 0u);
  // every chart is a disk: V - E + F = 1 over its faces (it is edge-connected, and check_atlas
  // found its map continuous and bijective)
  std::vector<long> chi(r.number_of_charts, 0);
  for(face_descriptor f : m2.faces()) ++chi[get(merged.chart, f)];
  for(auto e : m2.edges()) {
    std::vector<std::size_t> sides;
    for(halfedge_descriptor h : {m2.halfedge(e), m2.opposite(m2.halfedge(e))})
      if(!m2.is_border(h)) sides.push_back(get(merged.chart, m2.face(h)));
    std::sort(sides.begin(), sides.end());
    sides.erase(std::unique(sides.begin(), sides.end()), sides.end());
    for(std::size_t c : sides) --chi[c];
  }
  for(auto v : m2.vertices()) {
    std::vector<std::size_t> around;
    for(face_descriptor f : CGAL::faces_around_target(m2.halfedge(v), m2))
      if(f != Mesh::null_face()) around.push_back(get(merged.chart, f));
    std::sort(around.begin(), around.end());
    around.erase(std::unique(around.begin(), around.end()), around.end());
    for(std::size_t c : around) ++chi[c];
  }
  std::size_t not_disk = 0;
  for(long x : chi) not_disk += x != 1;
  BOOST_TEST(not_disk == 0u);
  BOOST_TEST_MESSAGE("cow: " << apart.result.number_of_charts << " charts apart, " << r.number_of_charts
                             << " merged; seams " << apart.result.seam_length << " and " << r.seam_length);
}

BOOST_AUTO_TEST_CASE(a_lower_stretch_bound_splits_more)
{
  Mesh m = read_mesh(data_file("cow.off"));
  const Atlas_run loose = run_atlas(m, MP::parameters::maximum_chart_stretch(std::numeric_limits<double>::infinity()));
  check_atlas(m, loose, "cow, no stretch bound", std::numeric_limits<double>::infinity());
  BOOST_TEST(loose.result.splits_for_stretch == 0u);
  Mesh m2 = read_mesh(data_file("cow.off"));
  const Atlas_run tight = run_atlas(m2, MP::parameters::maximum_chart_stretch(1.001));
  check_atlas(m2, tight, "cow, stretch bound 1.001", 1.001 + 1e-3);
  BOOST_TEST(tight.result.splits_for_stretch > 0u);
  BOOST_TEST(tight.result.number_of_charts > loose.result.number_of_charts);
  BOOST_TEST(tight.result.l2_stretch <= loose.result.l2_stretch);
  std::size_t above = 0;
  for(const auto& c : tight.result.charts) above += c.l2_stretch > 1.001;
  BOOST_TEST(above == tight.result.charts_above_stretch_bound);
}

BOOST_AUTO_TEST_CASE(parallel_and_sequential_atlases_are_the_same)
{
  Mesh a = read_mesh(data_file("eight.off")), b = a;
  const Atlas_run sequential = run_atlas(a);
  Atlas_run parallel;
  parallel.chart = b.add_property_map<face_descriptor, std::size_t>("f:c", 0).first;
  parallel.uv = b.add_property_map<halfedge_descriptor, Point_2>("h:uv", Point_2(0, 0)).first;
  parallel.result = MP::compute_atlas<CGAL::Parallel_tag>(b, parallel.chart, parallel.uv);
  check_atlas(b, parallel, "eight.off, parallel");
  std::size_t different = 0;
  for(halfedge_descriptor h : a.halfedges())
    if(!a.is_border(h)) different += get(sequential.uv, h) != get(parallel.uv, h);
  BOOST_TEST(different == 0u);
}

BOOST_AUTO_TEST_CASE(a_polyhedron_gets_the_same_kind_of_atlas)
{
  using Polyhedron = CGAL::Polyhedron_3<Kernel>;
  const Mesh m = read_mesh(data_file("eight.off"));
  Polyhedron p;
  CGAL::copy_face_graph(m, p);
  std::map<Polyhedron::Face_handle, std::size_t> chart;
  std::map<Polyhedron::Halfedge_handle, Point_2> uv;
  const MP::Atlas_result r = MP::compute_atlas(p, boost::make_assoc_property_map(chart), boost::make_assoc_property_map(uv));
  BOOST_TEST_REQUIRE(bool(r), r.message());
  BOOST_TEST(r.is_bijective());
  BOOST_TEST(chart.size() == num_faces(p));
  BOOST_TEST(uv.size() == 3 * num_faces(p));
  std::size_t outside = 0;
  for(const auto& [h, q] : uv) outside += !(q.x() >= 0 && q.x() <= 1 && q.y() >= 0 && q.y() <= 1);
  BOOST_TEST(outside == 0u);
}

// Every mesh of the shared set that is not in its "broken" category (MANIFEST.md): 30 meshes of
// every topology, 562 to 269K faces. The bounds were measured once (`unwrap --atlas` gives the
// same figures) and are written here with some room: at most a tenth more charts (at least 2
// more), a utilization at most 0.03 below.
struct Shared_atlas_bound
{
  const char* name;
  std::size_t charts;
  double utilization;
};
const Shared_atlas_bound shared_atlas_bounds[] = {
  {"cat_head.obj", 3, 0.5442}, {"blob.off", 3, 0.5635}, {"nefertiti.off", 1, 0.7243},
  {"three_peaks.off", 7, 0.5367}, {"hemisphere.obj", 5, 0.6478}, {"mushroom.off", 8, 0.5958},
  {"nefertiti_9k.off", 1, 0.7345}, {"maze.obj", 1, 0.5292}, {"camelhead.off", 32, 0.6662},
  {"mannequin-devil.off", 218, 0.7699}, {"face.obj", 58, 0.7093}, {"head.off", 15, 0.6708},
  {"elephant-with-holes.off", 104, 0.6170}, {"mech-holes-shark.off", 8, 0.5219}, {"lion.off", 35, 0.6170},
  {"beetle.off", 21, 0.5635}, {"stanford-bunny.obj", 47, 0.6662}, {"cow.off", 55, 0.6662},
  {"spot.obj", 23, 0.6300}, {"bunny.off", 18, 0.6569}, {"bear.off", 23, 0.6615},
  {"double-torus-example.off", 10, 0.5596}, {"eight.off", 10, 0.5480}, {"torus.obj", 8, 0.5674},
  {"fertility.off", 32, 0.5480}, {"punctured-torus.obj", 8, 0.5557}, {"camel_69k.off", 81, 0.6170},
  {"nefertiti_100k.obj", 84, 0.7093}, {"kitten.obj", 20, 0.6478}, {"igea.off", 42, 0.6478},
};

BOOST_AUTO_TEST_CASE(every_shared_mesh_that_is_not_broken, *boost::unit_test::precondition(shared_set_present{}))
{
  for(const Shared_atlas_bound& b : shared_atlas_bounds) {
    Mesh m = read_mesh(shared_file(b.name));
    BOOST_TEST_REQUIRE(!is_empty(m), b.name);
    Atlas_run run;
    run.chart = m.add_property_map<face_descriptor, std::size_t>("f:c", 0).first;
    run.uv = m.add_property_map<halfedge_descriptor, Point_2>("h:uv", Point_2(0, 0)).first;
    run.result = MP::compute_atlas<CGAL::Parallel_tag>(m, run.chart, run.uv);
    check_atlas(m, run, b.name);
    BOOST_TEST(run.result.number_of_charts <= std::max(b.charts + 2, b.charts + b.charts / 10), b.name);
    BOOST_TEST(run.result.packing.utilization >= b.utilization - 0.03, b.name);
    BOOST_TEST_MESSAGE(b.name << ": " << run.result.number_of_charts << " charts, utilization "
                              << run.result.packing.utilization << ", L2 stretch " << run.result.l2_stretch);
  }
}

// The broken meshes of the shared set that have triangles, read by IO::read_and_repair_mesh()
// (what unwrap --repair does): each gets a valid atlas, non-manifold and unoriented ones too.
// (zero_area_face.obj, one triangle of no area, also does, but has no L2 stretch to check.)
BOOST_AUTO_TEST_CASE(broken_shared_meshes_repaired, *boost::unit_test::precondition(shared_set_present{}))
{
  for(const char* name : {"degtri_sliding.off", "cubes.off", "hourglass_ico.obj",
                          "triple_vierbein.obj", "moebius.off", "blobby-shuffled.off", "cow_common3d.obj",
                          "inverted_triangles.obj"}) {
    Mesh m;
    MP::IO::Mesh_repair_report report;
    const MP::Outcome read = MP::IO::read_and_repair_mesh(shared_file(name), m, report);
    BOOST_TEST_REQUIRE(bool(read), name << ": " << read.message());
    const Atlas_run run = run_atlas(m);
    check_atlas(m, run, name, std::numeric_limits<double>::infinity());
    BOOST_TEST_MESSAGE(name << " (" << report.summary() << "): " << run.result.number_of_charts << " charts");
  }
}

BOOST_AUTO_TEST_CASE(bad_input_and_bad_options_get_their_status)
{
  auto refused = [](Mesh m, MP::Status expected, const auto& np) {
    const Atlas_run run = run_atlas(m, np);
    BOOST_TEST(run.result.status() == expected, run.result.message());
    BOOST_TEST(!bool(run.result));
    BOOST_TEST(run.result.number_of_charts == 0u);
  };
  const auto none = CGAL::parameters::default_values();
  refused(Mesh(), MP::Status::Empty_mesh, none);
  refused(read_mesh(data_file("cube_quad.off")), MP::Status::Not_triangle_mesh, none);
  Mesh nan = make_grid_cube(2);
  nan.point(*nan.vertices().begin()) = Point_3(std::numeric_limits<double>::quiet_NaN(), 0, 0);
  refused(nan, MP::Status::Non_finite_coordinates, none);
  const Mesh cube = make_grid_cube(2);
  refused(cube, MP::Status::Invalid_option, MP::parameters::maximum_chart_stretch(0.5));
  refused(cube, MP::Status::Invalid_option, MP::parameters::maximum_chart_stretch(std::numeric_limits<double>::quiet_NaN()));
  refused(cube, MP::Status::Invalid_option, MP::parameters::number_of_charts(0));
  refused(cube, MP::Status::Invalid_option, MP::parameters::atlas_resolution(2));
  refused(cube, MP::Status::Invalid_option, MP::parameters::gutter(-1.));
}

BOOST_AUTO_TEST_CASE(the_input_mesh_is_not_modified)
{
  Mesh m = read_mesh(data_file("eight.off"));
  const Mesh before = m;
  const auto face_properties = m.properties<face_descriptor>();
  const auto vertex_properties = m.properties<vertex_descriptor>();
  const auto halfedge_properties = m.properties<halfedge_descriptor>();
  const Atlas_run run = run_atlas(m);
  BOOST_TEST_REQUIRE(bool(run.result), run.result.message());
  std::size_t moved = 0;
  for(auto v : m.vertices()) moved += m.point(v) != before.point(v);
  BOOST_TEST(moved == 0u);
  BOOST_TEST(m.number_of_faces() == before.number_of_faces());
  std::size_t rewired = 0;
  for(auto h : m.halfedges()) rewired += m.next(h) != before.next(h) || m.target(h) != before.target(h);
  BOOST_TEST(rewired == 0u);
  // the test's own two maps aside, no property was added or left behind
  BOOST_TEST(m.properties<vertex_descriptor>() == vertex_properties);
  BOOST_TEST(m.properties<face_descriptor>().size() == face_properties.size() + 1);
  BOOST_TEST(m.properties<halfedge_descriptor>().size() == halfedge_properties.size() + 1);
}

BOOST_AUTO_TEST_SUITE_END()
