// Iso-charts (Zhou et al. 2004), iso_charts() and segment_into_charts() with
// Segmentation_strategy::iso_charts: the charts partition the faces, each is an edge-connected
// topological disk, and the LSCM map of each, computed here on a copy of the chart, has an L2
// stretch (area-weighted root mean square of Distortion_metrics::l2_stretch) within the bound.
#include "analytic_meshes.h"
#include "test_utils.h"

#include <CGAL/Mesh_parameterization/free_border/lscm.h>
#include <CGAL/Mesh_parameterization/metrics/distortion_metrics.h>
#include <CGAL/Mesh_parameterization/segmentation/iso_charts.h>
#include <CGAL/Mesh_parameterization/segmentation/segment_into_charts.h>

#include <CGAL/Polygon_mesh_processing/border.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>

#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

namespace MP = CGAL::Mesh_parameterization;
using namespace mp_test;

namespace {

using face_descriptor = Mesh::Face_index;
using Labels = Mesh::Property_map<face_descriptor, std::size_t>;

// The meshes of data/ a Surface_mesh reads, quads triangulated (on the copy read).
std::vector<std::pair<std::string, Mesh>> data_meshes()
{
  std::vector<std::pair<std::string, Mesh>> out;
  std::vector<std::filesystem::path> files;
  for(const auto& e : std::filesystem::directory_iterator(MP_TEST_DATA_DIR))
    if(e.path().extension() == ".off" || e.path().extension() == ".obj") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  for(const auto& file : files) {
    Mesh m = read_mesh(file.string());
    if(is_empty(m)) continue;
    if(!CGAL::is_triangle_mesh(m)) CGAL::Polygon_mesh_processing::triangulate_faces(m);
    out.emplace_back(file.filename().string(), std::move(m));
  }
  return out;
}

Labels labels_of(Mesh& m)
{
  auto chart = m.add_property_map<face_descriptor, std::size_t>("f:chart", std::size_t(-1)).first;
  for(auto f : faces(m)) chart[f] = std::size_t(-1);
  return chart;
}

struct Chart_check
{
  std::size_t charts = 0, not_disks = 0, above_bound = 0, single_faces = 0;
  double largest_stretch = 0;
};

// Every face has a label below n, each label is used, and each chart, copied into a mesh of its
// own, is connected, a disk (V - E + F = 1, one border loop) and its LSCM map's L2 stretch is at
// most `bound`.
Chart_check check_charts(const Mesh& m, const Labels& chart, std::size_t n, double bound, const std::string& name)
{
  Chart_check out;
  out.charts = n;
  std::vector<std::size_t> size(n, 0);
  std::size_t unlabelled = 0;
  for(auto f : faces(m)) {
    if(chart[f] < n) ++size[chart[f]];
    else ++unlabelled;
  }
  BOOST_TEST(unlabelled == 0u, name << ": faces without a chart");
  BOOST_TEST(std::count(size.begin(), size.end(), std::size_t(0)) == 0, name << ": an unused chart id");
  // each chart copied face by face in the order of faces(m), its vertices in the order they are
  // first met (the copy iso_charts() maps, so that LSCM picks the same default pins: LSCM
  // depends on them, and other pins give other stretches)
  std::vector<Mesh> pieces(n);
  std::vector<bool> valid(n, true);
  {
    std::vector<std::vector<Mesh::Vertex_index>> copy(n);
    for(auto& c : copy) c.assign(m.number_of_vertices() + m.number_of_removed_vertices(), Mesh::null_vertex());
    for(auto f : faces(m)) {
      const std::size_t c = chart[f];
      if(c >= n) continue;
      std::vector<Mesh::Vertex_index> v;
      for(auto h : CGAL::halfedges_around_face(halfedge(f, m), m)) {
        auto& w = copy[c][std::size_t(target(h, m))];
        if(w == Mesh::null_vertex()) w = pieces[c].add_vertex(m.point(target(h, m)));
        v.push_back(w);
      }
      if(pieces[c].add_face(v) == Mesh::null_face()) valid[c] = false;
    }
  }
  for(std::size_t c = 0; c < n; ++c) {
    Mesh& piece = pieces[c];
    std::vector<Mesh::Halfedge_index> loops;
    CGAL::Polygon_mesh_processing::extract_boundary_cycles(piece, std::back_inserter(loops));
    const long chi = long(piece.number_of_vertices()) - long(piece.number_of_edges()) + long(piece.number_of_faces());
    if(!valid[c] || chi != 1 || loops.size() != 1) {
      ++out.not_disks;
      continue;
    }
    if(piece.number_of_faces() == 1) {
      ++out.single_faces;
      continue;
    }
    Uv uv = fresh_uv(piece);
    const MP::Result r = MP::lscm(piece, uv, CGAL::parameters::check_validity(MP::Validity_check::local));
    const double s = r ? MP::distortion_metrics(piece, uv).l2_stretch.rms : HUGE_VAL;
    out.largest_stretch = std::max(out.largest_stretch, s);
    if(!(s <= bound)) ++out.above_bound;
  }
  BOOST_TEST(out.not_disks == 0u, name << ": " << out.not_disks << " charts that are not disks");
  BOOST_TEST(out.above_bound == 0u, name << ": " << out.above_bound << " charts above L2 stretch " << bound
                                         << " (largest " << out.largest_stretch << ")");
  return out;
}

Chart_check run_and_check(Mesh& m, const std::string& name, double bound = 1.1)
{
  Labels chart = labels_of(m);
  const std::size_t n = bound == 1.1 ? MP::iso_charts(m, chart) : MP::iso_charts(m, chart, MP::parameters::stretch_bound(bound));
  BOOST_TEST(n >= 1u, name);
  BOOST_TEST_MESSAGE(name << ": " << n << " iso-charts");
  return check_charts(m, chart, n, bound, name);
}

} // namespace

BOOST_AUTO_TEST_SUITE(iso_charts)

BOOST_AUTO_TEST_CASE(a_developable_patch_is_one_chart)
{
  Mesh plane = make_planar_grid(12);
  BOOST_TEST(run_and_check(plane, "planar grid").charts == 1u);
  Mesh cylinder = make_cylinder_patch(40, 12).mesh;
  BOOST_TEST(run_and_check(cylinder, "cylinder patch").charts == 1u);
}

BOOST_AUTO_TEST_CASE(a_sphere_is_split_into_charts_within_the_bound)
{
  Mesh sphere = icosphere(3);
  const Chart_check c = run_and_check(sphere, "icosphere");
  BOOST_TEST(c.charts >= 2u);
  BOOST_TEST(c.charts <= 40u);
  BOOST_TEST(c.single_faces == 0u);
  // a tighter bound gives more charts, within it
  Mesh again = icosphere(3);
  BOOST_TEST(run_and_check(again, "icosphere, bound 1.02", 1.02).charts > c.charts);
}

BOOST_AUTO_TEST_CASE(a_closed_cube_and_a_hemisphere)
{
  Mesh cube = make_grid_cube(4);
  BOOST_TEST(run_and_check(cube, "cube").charts >= 2u);
  Mesh hemisphere = make_hemisphere_orthographic(10).mesh;
  run_and_check(hemisphere, "hemisphere");
}

BOOST_AUTO_TEST_CASE(every_mesh_of_data_is_partitioned_within_the_bound)
{
  std::size_t meshes = 0;
  for(auto& [name, m] : data_meshes()) {
    run_and_check(m, name);
    ++meshes;
  }
  BOOST_TEST(meshes >= 15u);
}

BOOST_AUTO_TEST_CASE(segment_into_charts_keeps_the_iso_charts)
{
  Mesh m = read_mesh(data_file("cow.off"));
  BOOST_TEST_REQUIRE(!is_empty(m));
  Labels chart = labels_of(m);
  const MP::Segmentation_result r =
    MP::segment_into_charts(m, chart, MP::parameters::segmentation_strategy(MP::Segmentation_strategy::iso_charts));
  BOOST_TEST_REQUIRE(bool(r), r.outcome.message());
  BOOST_TEST(r.strategy == "isocharts");
  BOOST_TEST(r.number_of_charts == r.raw_charts);
  BOOST_TEST(r.disk_splits == 0u);
  BOOST_TEST(r.disconnected_parts == 0u);
  check_charts(m, chart, r.number_of_charts, 1.1, "cow (segment_into_charts)");
  // deterministic
  auto second = get(CGAL::dynamic_face_property_t<std::size_t>(), m);
  BOOST_TEST(MP::iso_charts(m, second) == r.number_of_charts);
  std::size_t differ = 0;
  for(auto f : faces(m)) differ += chart[f] != get(second, f);
  BOOST_TEST(differ == 0u);
}

BOOST_AUTO_TEST_CASE(bad_bounds_and_empty_meshes_are_refused)
{
  Mesh m = make_planar_grid(4);
  Labels chart = labels_of(m);
  const MP::Segmentation_result r = MP::segment_into_charts(
    m, chart, MP::parameters::segmentation_strategy(MP::Segmentation_strategy::iso_charts).stretch_bound(0.9));
  BOOST_TEST((r.outcome.status() == MP::Status::Invalid_option));
  BOOST_TEST(MP::iso_charts(m, chart, MP::parameters::stretch_bound(0.5)) == 0u);
  Mesh empty;
  Labels none = labels_of(empty);
  BOOST_TEST(MP::iso_charts(empty, none) == 0u);
  Mesh degenerate = read_mesh(data_file("zero_area_face.obj"));
  BOOST_TEST_REQUIRE(!is_empty(degenerate));
  Labels dchart = labels_of(degenerate);
  BOOST_TEST(MP::iso_charts(degenerate, dchart) >= 1u);
}

BOOST_AUTO_TEST_CASE(closed_shared_meshes, *boost::unit_test::precondition(shared_set_present{}))
{
  for(const std::string name : {"bunny.off", "spot.obj", "bear.off", "fertility.off"}) {
    Mesh m = read_mesh(shared_file(name));
    BOOST_TEST_REQUIRE(!is_empty(m), name);
    run_and_check(m, name);
  }
}

BOOST_AUTO_TEST_SUITE_END()
