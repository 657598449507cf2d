// Genericity: the same barycentric maps run on CGAL::Surface_mesh, CGAL::Polyhedron_3, OpenMesh
// (through CGAL's BGL adapters), CGAL::Seam_mesh and a mesh type written here with its own
// graph_traits (custom_mesh.h), and give the same uv to 1e-12.
#include <boost/test/unit_test.hpp>

#include "custom_mesh.h"
#include "test_utils.h"

#include <CGAL/Mesh_parameterization/fixed_border.h>

#include <CGAL/boost/graph/IO/OFF.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/boost/graph/Seam_mesh.h>
#include <CGAL/boost/graph/graph_traits_Polyhedron_3.h>
#include <CGAL/boost/graph/iterator.h>

#ifdef MP_TEST_WITH_OPENMESH
#include <CGAL/boost/graph/graph_traits_TriMesh_ArrayKernelT.h>
#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#endif

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <tuple>
#include <utility>
#include <vector>

namespace MP = CGAL::Mesh_parameterization;

namespace {

using namespace mp_test;
using Polyhedron = CGAL::Polyhedron_3<Kernel>;
using SM_halfedge = boost::graph_traits<Mesh>::halfedge_descriptor;
using SM_edge = boost::graph_traits<Mesh>::edge_descriptor;
using Seam_edge_map = Mesh::Property_map<SM_edge, bool>;
using Seam_vertex_map = Mesh::Property_map<vertex_descriptor, bool>;
using Seam = CGAL::Seam_mesh<Mesh, Seam_edge_map, Seam_vertex_map>;
using Seam_halfedge = boost::graph_traits<Seam>::halfedge_descriptor;
using Seam_vertex = boost::graph_traits<Seam>::vertex_descriptor;
#ifdef MP_TEST_WITH_OPENMESH
struct OM_traits : OpenMesh::DefaultTraits
{
  typedef OpenMesh::Vec3d Point;
};
using OM_mesh = OpenMesh::TriMesh_ArrayKernelT<OM_traits>;
#endif

const auto all_weights = std::make_tuple(MP::Uniform_weights{}, MP::Chord_weights{},
                                         MP::Discrete_harmonic_weights{}, MP::Wachspress_weights{},
                                         MP::Mean_value_weights{}, MP::Shape_preserving_weights{});
const auto positive_weights = std::make_tuple(MP::Uniform_weights{}, MP::Chord_weights{},
                                              MP::Mean_value_weights{},
                                              MP::Shape_preserving_weights{});

// the weights that are always positive: the map onto a circle is a bijection
template <typename W>
constexpr bool is_positive =
  std::is_same_v<W, MP::Uniform_weights> || std::is_same_v<W, MP::Chord_weights> ||
  std::is_same_v<W, MP::Mean_value_weights> || std::is_same_v<W, MP::Shape_preserving_weights>;

// A weight policy behind a std::function, for mesh type G: every policy of a given symmetry
// then shares one instantiation of barycentric_map per mesh type, which divides the compile time
// of this file by three. The reference runs on Surface_mesh use the policies themselves, so the
// comparison also checks that the wrapper changes nothing.
template <typename G, bool Symmetric>
struct Erased_weights
{
  using vertex_descriptor = typename boost::graph_traits<G>::vertex_descriptor;
  using VPM = typename boost::property_map<G, boost::vertex_point_t>::const_type;
  static constexpr bool is_symmetric = Symmetric;
  std::string_view label;
  std::function<void(vertex_descriptor, const G&, const VPM&, std::vector<double>&)> weights;

  std::string_view name() const { return label; }
  void one_ring_weights(vertex_descriptor v, const G& g, const VPM& vpm, std::vector<double>& w) const
  {
    weights(v, g, vpm, w);
  }
};
template <typename G, typename W>
Erased_weights<G, W::is_symmetric> erase(const W& w)
{
  return {w.name(), [w](auto v, const G& g, const auto& vpm, std::vector<double>& out) {
            w.one_ring_weights(v, g, vpm, out);
          }};
}

// printable forms of a status and of an optional count (-1: not computed)
std::string status_name(const MP::Result& r) { return std::string(MP::to_string(r.status())); }
// the flipped and degenerate uv faces of a checked result, -1 when it was not checked
long flipped(const MP::Result& r) { return r.validity ? long(r.validity->flipped_faces) : -1L; }
long degenerate(const MP::Result& r) { return r.validity ? long(r.validity->degenerate_uv_faces) : -1L; }

struct Run
{
  MP::Result result;
  std::vector<std::array<double, 2>> uv; // per input vertex, in the order of the OFF file
};

const Mesh& reference_mesh()
{
  static const Mesh m = read_mesh(data_file("nefertiti.off"));
  return m;
}

// The border edge where every run starts its border loop, as input vertex indices (source,
// target): the default start is the first border halfedge in the order of halfedges(), which
// differs between mesh types.
std::pair<int, int> reference_border_edge()
{
  const Mesh& m = reference_mesh();
  for(auto h : halfedges(m))
    if(is_border(h, m)) return {int(source(h, m).idx()), int(target(h, m).idx())};
  return {-1, -1};
}

// the vertices of `g` in the order of the input file
template <typename G>
std::vector<typename boost::graph_traits<G>::vertex_descriptor> input_order(const G& g)
{
  const auto range = vertices(g);
  return std::vector<typename boost::graph_traits<G>::vertex_descriptor>(range.begin(), range.end());
}
// a Seam_mesh vertex is a halfedge of the underlying mesh: take the one of each input vertex
std::vector<Seam_vertex> input_order(const Seam& s)
{
  std::vector<Seam_vertex> order;
  for(auto v : vertices(s.mesh())) order.push_back(target(Seam_halfedge(halfedge(v, s.mesh())), s));
  return order;
}

// the border halfedge of `g` from input vertex a to input vertex b
template <typename G, typename VList>
typename boost::graph_traits<G>::halfedge_descriptor border_halfedge(const G& g, const VList& order,
                                                                     std::pair<int, int> ab)
{
  for(auto h : halfedges(g))
    if(face(h, g) == boost::graph_traits<G>::null_face() && source(h, g) == order[ab.first] &&
       target(h, g) == order[ab.second])
      return h;
  return boost::graph_traits<G>::null_halfedge();
}

// Checks that `g` holds the points of the reference mesh, in the same order.
template <typename G, typename VList>
void check_same_points(const G& g, const VList& order)
{
  const Mesh& ref = reference_mesh();
  BOOST_REQUIRE_EQUAL(order.size(), ref.number_of_vertices());
  const auto vpm = get(CGAL::vertex_point, g);
  std::size_t i = 0, different = 0;
  for(auto v : vertices(ref)) {
    const auto& p = get(vpm, order[i++]);
    if(p.x() != ref.point(v).x() || p.y() != ref.point(v).y() || p.z() != ref.point(v).z())
      ++different;
  }
  BOOST_REQUIRE_EQUAL(different, 0u);
}

// Runs barycentric_map on `g` with weights `w`, a circle border starting at the reference border
// edge, and reads the uv back in input order.
template <typename G, typename UvMap, typename VList, typename W>
Run run(const G& g, UvMap uv, const VList& order, const W& w)
{
  const auto hb = border_halfedge(g, order, reference_border_edge());
  BOOST_REQUIRE(hb != boost::graph_traits<G>::null_halfedge());
  Run run;
  run.result = MP::barycentric_map(
    g, uv, MP::parameters::weights(w).border_shape(MP::Circle_border{}).border_halfedge(hb));
  for(auto v : order) {
    const auto& p = get(uv, v);
    run.uv.push_back({CGAL::to_double(p.x()), CGAL::to_double(p.y())});
  }
  return run;
}

// The Surface_mesh result of each weight policy, computed once.
template <typename W>
const Run& reference_run(const W& w)
{
  static const Run r = [&] {
    const Mesh& m = reference_mesh();
    return run(m, get(CGAL::dynamic_vertex_property_t<Point_2>(), m), input_order(m), w);
  }();
  return r;
}

// Checks one run against the Surface_mesh run of the same weights.
template <typename W>
void check_against_reference(const std::string& type, const W& w, const Run& r)
{
  BOOST_TEST_CONTEXT(type << ", " << w.name() << " weights")
  {
    const Run& ref = reference_run(w);
    BOOST_TEST(bool(ref.result), ref.result.message());
    BOOST_TEST(status_name(r.result) == status_name(ref.result), r.result.message());
    if(!r.result || !ref.result) return;
    if constexpr(is_positive<W>) {
      BOOST_TEST(flipped(r.result) == 0);
      BOOST_TEST(degenerate(r.result) == 0);
    }
    BOOST_TEST(flipped(r.result) == flipped(ref.result));
    BOOST_REQUIRE_EQUAL(r.uv.size(), ref.uv.size());
    double max_diff = 0;
    for(std::size_t i = 0; i < r.uv.size(); ++i)
      max_diff = std::max({max_diff, std::abs(r.uv[i][0] - ref.uv[i][0]),
                           std::abs(r.uv[i][1] - ref.uv[i][1])});
    BOOST_TEST(max_diff <= 1e-12, "max uv difference " << max_diff);
  }
}

// Runs every weight policy on `g`, with a fresh uv map from `make_uv()` for each.
template <typename G, typename MakeUv>
void check_all_weights(const std::string& type, const G& g, MakeUv make_uv)
{
  const auto order = input_order(g);
  check_same_points(g, order);
  std::apply(
    [&](const auto&... w) {
      (check_against_reference(type, w, run(g, make_uv(), order, erase<G>(w))), ...);
    },
    all_weights);
}

// The points and faces of the OFF file, in file order, for the mesh types built with their own
// API (OpenMesh's OFF reader, and the put() of CGAL's OpenMesh point map, round to float).
struct Soup
{
  std::vector<Point_3> points;
  std::vector<std::vector<int>> polygons;
};
const Soup& reference_soup()
{
  static const Soup soup = [] {
    const Mesh& m = reference_mesh();
    Soup s{{m.points().begin(), m.points().end()}, {}};
    for(auto f : faces(m)) {
      s.polygons.emplace_back();
      for(auto v : CGAL::vertices_around_face(halfedge(f, m), m))
        s.polygons.back().push_back(int(v.idx()));
    }
    return s;
  }();
  return soup;
}

} // namespace

BOOST_AUTO_TEST_SUITE(genericity)

BOOST_AUTO_TEST_CASE(surface_mesh)
{
  const Mesh& m = reference_mesh();
  BOOST_REQUIRE_EQUAL(m.number_of_vertices(), 299u);
  BOOST_REQUIRE_EQUAL(m.number_of_faces(), 562u);
  // a Surface_mesh property map instead of the dynamic one of the reference runs
  Mesh copy = m;
  check_all_weights("Surface_mesh", copy, [&] {
    return copy.add_property_map<vertex_descriptor, Point_2>("v:uv", Point_2(0, 0)).first;
  });
}

BOOST_AUTO_TEST_CASE(polyhedron_3)
{
  Polyhedron p;
  BOOST_REQUIRE(CGAL::IO::read_OFF(data_file("nefertiti.off"), p));
  check_all_weights("Polyhedron_3", p, [&] {
    return get(CGAL::dynamic_vertex_property_t<Point_2>(), std::as_const(p));
  });
}

#ifdef MP_TEST_WITH_OPENMESH
BOOST_AUTO_TEST_CASE(openmesh_trimesh)
{
  // built with OpenMesh's API: OpenMesh's OFF reader and CGAL's read_polygon_mesh (through the
  // put() of CGAL's OpenMesh point map) both round the points to float
  const Soup& soup = reference_soup();
  OM_mesh om;
  std::vector<OM_mesh::VertexHandle> vh;
  for(const auto& p : soup.points) vh.push_back(om.add_vertex(OM_mesh::Point(p.x(), p.y(), p.z())));
  for(const auto& f : soup.polygons) om.add_face(vh[f[0]], vh[f[1]], vh[f[2]]);
  BOOST_REQUIRE_EQUAL(num_faces(om), reference_mesh().number_of_faces());
  check_all_weights("OpenMesh TriMesh", om, [&] {
    return get(CGAL::dynamic_vertex_property_t<Point_2>(), std::as_const(om));
  });
}
#endif

BOOST_AUTO_TEST_CASE(custom_graph_traits)
{
  const custom::Mesh cm(reference_soup().points, reference_soup().polygons);
  BOOST_REQUIRE_EQUAL(num_halfedges(cm), reference_mesh().number_of_halfedges());
  check_all_weights("custom mesh", cm,
                    [&] { return get(CGAL::dynamic_vertex_property_t<Point_2>(), cm); });
}

BOOST_AUTO_TEST_CASE(seam_mesh_without_seam)
{
  Mesh m = reference_mesh();
  auto sem = m.add_property_map<SM_edge, bool>("e:seam", false).first;
  auto svm = m.add_property_map<vertex_descriptor, bool>("v:seam", false).first;
  const Seam seam(m, sem, svm);
  BOOST_REQUIRE_EQUAL(seam.number_of_seam_edges(), 0u);
  // uv on the halfedges of the underlying mesh, as in CGAL's Surface_mesh_parameterization
  check_all_weights("Seam_mesh", seam, [&] {
    return m.add_property_map<SM_halfedge, Point_2>("h:uv", Point_2(0, 0)).first;
  });
}

// A slit: a path of seam edges from a border vertex into the interior. The Seam_mesh is still a
// disk, with a longer border that runs along both sides of the slit.
BOOST_AUTO_TEST_CASE(seam_mesh_with_slit)
{
  Mesh m = reference_mesh();
  auto sem = m.add_property_map<SM_edge, bool>("e:seam", false).first;
  auto svm = m.add_property_map<vertex_descriptor, bool>("v:seam", false).first;
  Seam seam(m, sem, svm);

  // from the target of the reference border edge, walk 5 edges inward, each time to the
  // interior neighbour farthest from the start that is not on the path yet
  const auto [a, b] = reference_border_edge();
  std::vector<vertex_descriptor> path{vertex_descriptor(b)};
  while(path.size() < 6) {
    vertex_descriptor best;
    double best_d = -1;
    for(auto u : CGAL::vertices_around_target(path.back(), m)) {
      if(is_border(u, m) || std::find(path.begin(), path.end(), u) != path.end()) continue;
      const double d = CGAL::to_double(CGAL::squared_distance(m.point(u), m.point(path.front())));
      if(d > best_d) {
        best_d = d;
        best = u;
      }
    }
    BOOST_REQUIRE(best_d >= 0);
    BOOST_REQUIRE(seam.add_seam(path.back(), best));
    path.push_back(best);
  }
  BOOST_REQUIRE_EQUAL(seam.number_of_seam_edges(), 5u);

  // the reference border edge, as a border halfedge of the Seam_mesh
  SM_halfedge hb;
  for(auto h : halfedges(m))
    if(is_border(h, m) && int(source(h, m).idx()) == a && int(target(h, m).idx()) == b) hb = h;
  const Seam_halfedge shb(hb);
  BOOST_REQUIRE(face(shb, seam) == boost::graph_traits<Seam>::null_face());
  // the border now runs along both sides of the 5 slit edges
  std::size_t border_edges = 0, mesh_border_edges = 0;
  for([[maybe_unused]] auto h : CGAL::halfedges_around_face(shb, seam)) ++border_edges;
  for([[maybe_unused]] auto h : CGAL::halfedges_around_face(hb, m)) ++mesh_border_edges;
  BOOST_TEST(border_edges == mesh_border_edges + 10);

  auto check = [&](const auto& weights) {
    BOOST_TEST_CONTEXT("Seam_mesh with a slit, " << weights.name() << " weights")
    {
      auto uv = m.add_property_map<SM_halfedge, Point_2>("h:uv", Point_2(0, 0)).first;
      const MP::Result r = MP::barycentric_map(
        seam, uv,
        MP::parameters::weights(erase<Seam>(weights)).border_shape(MP::Circle_border{}).border_halfedge(shb));
      BOOST_TEST_REQUIRE(bool(r), r.message());
      BOOST_TEST(flipped(r) == 0);
      BOOST_TEST(degenerate(r) == 0);
      // each slit vertex but the tip is two Seam_mesh vertices, at different points of the
      // circle; the tip is one, on the circle too
      for(std::size_t k = 0; k < path.size(); ++k) {
        std::vector<Seam_vertex> copies;
        for(auto h : CGAL::halfedges_around_target(halfedge(path[k], m), m)) {
          if(is_border(h, m)) continue;
          const Seam_vertex sv = target(Seam_halfedge(h), seam);
          if(std::find(copies.begin(), copies.end(), sv) == copies.end()) copies.push_back(sv);
        }
        BOOST_TEST(copies.size() == (k + 1 < path.size() ? 2u : 1u), "slit vertex " << k);
        for(auto sv : copies) {
          const Point_2 p = get(uv, sv);
          BOOST_TEST(std::abs(std::hypot(p.x(), p.y()) - 1) < 1e-12, "slit vertex " << k);
        }
        if(copies.size() == 2) {
          const Point_2 p = get(uv, copies[0]), q = get(uv, copies[1]);
          BOOST_TEST(std::hypot(p.x() - q.x(), p.y() - q.y()) > 1e-3, "slit vertex " << k);
        }
      }
      m.remove_property_map(uv);
    }
  };
  std::apply([&](const auto&... w) { (check(w), ...); }, positive_weights);
}

BOOST_AUTO_TEST_SUITE_END()

// The package's named parameters are CGAL's: they chain in either order with CGAL's own, and a
// function reads each of them wherever it is in the chain.
BOOST_AUTO_TEST_SUITE(named_parameters)

BOOST_AUTO_TEST_CASE(chain_with_cgals_in_either_order)
{
  Mesh m = read_mesh(data_file("nefertiti.off"));
  BOOST_REQUIRE(num_faces(m) > 0u);
  // a vertex point map that moves the mesh: the map must differ from the default's
  auto moved = m.add_property_map<vertex_descriptor, Point_3>("v:moved").first;
  for(auto v : vertices(m)) moved[v] = Point_3(2 * m.point(v).x(), m.point(v).y(), m.point(v).z());
  auto fim = get(CGAL::face_index, m);
  auto a = m.add_property_map<vertex_descriptor, Point_2>("v:a").first;
  auto b = m.add_property_map<vertex_descriptor, Point_2>("v:b").first;
  auto c = m.add_property_map<vertex_descriptor, Point_2>("v:c").first;
  // CGAL's first, then the package's
  const MP::Result ra = MP::barycentric_map(m, a, CGAL::parameters::vertex_point_map(moved).check_validity(false)
                                                    .weights(MP::Discrete_harmonic_weights{}));
  // the package's first, then CGAL's
  const MP::Result rb = MP::barycentric_map(m, b, MP::parameters::check_validity(false).face_index_map(fim)
                                                    .vertex_point_map(moved).weights(MP::Discrete_harmonic_weights{}));
  const MP::Result rc = MP::barycentric_map(m, c, MP::parameters::weights(MP::Discrete_harmonic_weights{}));
  BOOST_TEST_REQUIRE(bool(ra), ra.message());
  BOOST_TEST_REQUIRE(bool(rb), rb.message());
  BOOST_TEST_REQUIRE(bool(rc), rc.message());
  BOOST_TEST(!ra.validity.has_value()); // check_validity(false) was read
  BOOST_TEST(!rb.validity.has_value());
  BOOST_TEST(rc.validity.has_value());
  double ab = 0, ac = 0;
  for(auto v : vertices(m)) {
    ab = std::max(ab, std::sqrt(CGAL::squared_distance(a[v], b[v])));
    ac = std::max(ac, std::sqrt(CGAL::squared_distance(a[v], c[v])));
  }
  BOOST_TEST(ab < 1e-12);  // the same options, in other orders
  BOOST_TEST(ac > 1e-3);   // the moved points were used (cotangent weights change with them)
  BOOST_TEST(ra.method == rc.method);
}

BOOST_AUTO_TEST_SUITE_END()
