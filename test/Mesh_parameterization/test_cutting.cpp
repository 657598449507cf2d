// The cutting functions: cut_graph(), seamster_cut() and distortion_driven_cut() make every
// component of every manifold oriented mesh a disk (checked on the Seam_mesh of each component
// by check_input_mesh(), with Euler characteristic 1 and one border loop), on which Tutte's map
// with a circle border has no flipped face: generated tori, grids with holes, spheres, meshes of
// several components, the meshes of data/ and, when it is present, every manifold mesh of the
// shared set. Also: the one definition of a cut edge and the figures of a cut, the output
// iterators of the named parameters, the selection files, and the unwrap tool on a mesh of
// several components (each chart its own disk, side by side, at the same texel density).
#include "test_utils.h"

#include <CGAL/Mesh_parameterization/IO/read_mesh.h>
#include <CGAL/Mesh_parameterization/IO/seam_selection.h>
#include <CGAL/Mesh_parameterization/cutting/cut_graph.h>
#include <CGAL/Mesh_parameterization/cutting/distortion_driven_cut.h>
#include <CGAL/Mesh_parameterization/cutting/seamster_cut.h>
#include <CGAL/Mesh_parameterization/cutting/vertex_visibility.h>
#include <CGAL/Mesh_parameterization/fixed_border.h>

#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/boost/graph/Face_filtered_graph.h>
#include <CGAL/boost/graph/Seam_mesh.h>
#include <CGAL/boost/graph/copy_face_graph.h>
#include <CGAL/boost/graph/generators.h>

#include <boost/property_tree/json_parser.hpp>
#include <boost/property_tree/ptree.hpp>
#include <boost/test/unit_test.hpp>

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

namespace MP = CGAL::Mesh_parameterization;
using namespace mp_test;

namespace {

using Seam_edge_map = Mesh::Property_map<Mesh::Edge_index, bool>;
using Seam_vertex_map = Mesh::Property_map<Mesh::Vertex_index, bool>;
using Seam = CGAL::Seam_mesh<Mesh, Seam_edge_map, Seam_vertex_map>;

// What the seam mesh of each component says about a cut.
struct Disk_check
{
  std::size_t components = 0, disks = 0; // components, and those whose seam mesh is a disk
  std::size_t flipped = 0;               // flipped or degenerate faces of the Tutte maps
  std::size_t seams_added = 0;           // seams Seam_mesh::add_seam() took
  std::string failure;                   // the first check that failed
  bool ok() const { return disks == components && flipped == 0 && failure.empty(); }
};

// Copies each component of `mesh` with its seams into a mesh of its own, builds the Seam_mesh,
// checks that it is a disk (check_input_mesh(), Euler characteristic, border loops) and maps it
// with Tutte's weights onto a circle. Independent of the cutting code: CGAL's Seam_mesh and the
// input checks of the methods decide.
Disk_check check_cut(const Mesh& mesh, const Seam_edge_map& seams)
{
  Disk_check c;
  auto component = get(CGAL::dynamic_face_property_t<std::size_t>(), mesh);
  c.components = CGAL::Polygon_mesh_processing::connected_components(mesh, component);
  for(std::size_t k = 0; k < c.components; ++k) {
    CGAL::Face_filtered_graph<Mesh> filtered(mesh, k, component);
    Mesh piece;
    std::vector<std::pair<Mesh::Halfedge_index, Mesh::Halfedge_index>> copied;
    CGAL::copy_face_graph(filtered, piece, CGAL::parameters::halfedge_to_halfedge_output_iterator(std::back_inserter(copied)));
    Seam_edge_map piece_seams = piece.add_property_map<Mesh::Edge_index, bool>("e:cut", false).first;
    for(const auto& [from, to] : copied) put(piece_seams, piece.edge(to), get(seams, mesh.edge(from)));
    Seam_edge_map seam_edges = piece.add_property_map<Mesh::Edge_index, bool>("e:seam", false).first;
    Seam_vertex_map seam_vertices = piece.add_property_map<Mesh::Vertex_index, bool>("v:seam", false).first;
    Seam seam(piece, seam_edges, seam_vertices);
    c.seams_added += MP::add_seams(seam, piece, piece_seams);
    std::size_t nv = 0, nh = 0;
    for(auto v : vertices(seam)) (void)v, ++nv;
    for(auto h : halfedges(seam)) (void)h, ++nh;
    const long euler = long(nv) - long(nh / 2) + long(num_faces(seam));
    const MP::Outcome disk = MP::check_input_mesh(seam, MP::Topology_requirement::Disk);
    if(!disk || euler != 1 || MP::border_loops(seam).size() != 1) {
      if(c.failure.empty())
        c.failure = "component " + std::to_string(k) + ": " + disk.message() + ", Euler characteristic " + std::to_string(euler);
      continue;
    }
    ++c.disks;
    auto uv = get(CGAL::dynamic_vertex_property_t<Point_2>(), seam);
    const MP::Result r = MP::barycentric_map(
      seam, uv, MP::parameters::weights(MP::Uniform_weights{}).check_validity(MP::Validity_check::local));
    if(!r.validity) {
      if(c.failure.empty()) c.failure = "component " + std::to_string(k) + ": Tutte's map: " + r.message();
      continue;
    }
    c.flipped += r.validity->flipped_faces + r.validity->degenerate_uv_faces;
  }
  return c;
}

// The three cuts of `mesh`, each checked by check_cut(), and the figures against cut_statistics().
// gu_steps bounds the steps of the distortion-driven cut (each step maps the whole mesh).
void check_every_cut(Mesh mesh, const std::string& what, std::size_t genus, std::size_t loops, int gu_steps = 20)
{
  Seam_edge_map tree = mesh.add_property_map<Mesh::Edge_index, bool>("e:tree", false).first;
  const MP::Cut_result t = MP::cut_graph(mesh, tree);
  BOOST_TEST_REQUIRE(bool(t), what << ": " << t.message());
  BOOST_TEST(t.genus == genus, what);
  BOOST_TEST(t.border_loops == loops, what);
  BOOST_TEST(t.components == 1u, what);
  if(genus == 0 && loops == 1) BOOST_TEST(t.cut_edges == 0u, what); // already a disk
  const Disk_check tc = check_cut(mesh, tree);
  BOOST_TEST(tc.ok(), what << ", tree cut: " << tc.failure << ", " << tc.flipped << " flipped");
  BOOST_TEST(tc.seams_added == t.cut_edges, what);

  Seam_edge_map seamster = mesh.add_property_map<Mesh::Edge_index, bool>("e:seamster", false).first;
  for(auto e : edges(mesh)) put(seamster, e, get(tree, e));
  std::vector<vertex_descriptor> extremities;
  const MP::Cut_result s = MP::seamster_cut(mesh, seamster, MP::parameters::extremities_output(std::back_inserter(extremities)));
  BOOST_TEST_REQUIRE(bool(s), what << ": " << s.message());
  BOOST_TEST(s.steps == extremities.size(), what);
  BOOST_TEST(s.cut_edges >= t.cut_edges, what);
  const Disk_check sc = check_cut(mesh, seamster);
  BOOST_TEST(sc.ok(), what << ", Seamster cut: " << sc.failure << ", " << sc.flipped << " flipped");

  std::vector<double> worst;
  const MP::Cut_result g = MP::distortion_driven_cut(
    mesh, tree, MP::parameters::maximum_iterations(gu_steps).worst_stretch_output(std::back_inserter(worst)));
  BOOST_TEST_REQUIRE(bool(g), what << ": " << g.message());
  BOOST_TEST(worst.size() == g.steps + 1, what);
  for(std::size_t k = 1; k < worst.size(); ++k) BOOST_TEST(worst[k] < worst[k - 1], what);
  const Disk_check gc = check_cut(mesh, tree);
  BOOST_TEST(gc.ok(), what << ", distortion-driven cut: " << gc.failure << ", " << gc.flipped << " flipped");

  // each result's figures are those of its seams
  for(const auto& [r, seams] : {std::pair{s, seamster}, std::pair{g, tree}}) {
    const MP::Cut_statistics m = MP::cut_statistics(mesh, seams);
    BOOST_TEST(r.cut_edges == m.cut_edges, what);
    BOOST_TEST(r.cut_length == m.cut_length, what);
    BOOST_TEST(r.genus == genus, what);
    BOOST_TEST(r.border_loops == loops, what);
  }
  BOOST_TEST_MESSAGE(what << ": genus " << t.genus << ", " << t.border_loops << " loops; tree " << t.cut_edges
                          << " cut edges (length " << t.cut_length << ", " << t.steps << " chains shortened, "
                          << t.total_time() << " s), Seamster " << s.cut_edges << " (" << s.steps << " extremities), Gu "
                          << g.cut_edges << " (" << g.steps << " steps, Linf stretch " << worst.front() << " -> "
                          << worst.back() << ")");
}

struct Expected
{
  const char* file;
  std::size_t genus, loops;
};

} // namespace

BOOST_AUTO_TEST_SUITE(cutting)

BOOST_AUTO_TEST_CASE(generated_meshes_become_disks)
{
  check_every_cut(make_grid(24, 12, [](int, int) { return false; }, true), "torus", 1, 0);
  check_every_cut(make_grid(24, 12, [](int i, int j) { return (i % 8 == 3 && j % 6 == 2); }, true), "torus with holes", 1, 6);
  check_every_cut(make_grid(12, 12, [](int i, int j) { return (i % 4 == 1 && j % 4 == 1); }), "grid with holes", 0, 10);
  check_every_cut(make_planar_grid(6), "square", 0, 1);
  check_every_cut(make_plate_with_holes(5), "plate with five holes", 5, 0);
  Mesh icosahedron;
  CGAL::make_icosahedron(icosahedron, Point_3(0, 0, 0), 1.0);
  check_every_cut(icosahedron, "icosahedron", 0, 0);
}

// The meshes of data/ that are manifold and oriented (data/MANIFEST.md): every class but the
// broken ones, always run.
BOOST_AUTO_TEST_CASE(data_meshes_become_disks)
{
  for(const Expected& c : std::vector<Expected>{{"cat_head.obj", 0, 1},
                                                {"blob.off", 0, 1},
                                                {"nefertiti.off", 0, 1},
                                                {"three_peaks.off", 0, 1},
                                                {"hemisphere.obj", 0, 1},
                                                {"mushroom.off", 0, 1},
                                                {"maze.obj", 0, 1},
                                                {"mannequin-devil.off", 0, 1},
                                                {"head_3_borders.off", 0, 3},
                                                {"elephant-with-holes.off", 3, 106},
                                                {"lion.off", 0, 5},
                                                {"cow.off", 0, 0},
                                                {"double-torus-example.off", 2, 0},
                                                {"eight.off", 2, 0},
                                                {"torus.obj", 1, 0}}) {
    Mesh mesh = read_mesh(data_file(c.file));
    BOOST_TEST_REQUIRE(!is_empty(mesh), c.file);
    check_every_cut(std::move(mesh), c.file, c.genus, c.loops);
  }
}

// Every manifold oriented mesh of the shared set (its MANIFEST.md: open disks, several borders,
// closed genus 0, genus > 0, the large ones) that data/ does not ship (those are cut above).
// kitten.obj (closed, genus 1) was left with two border loops before the shortening kept off the
// edges of the rest of the cut. The distortion-driven cut is held to 4 steps: each maps the mesh.
BOOST_AUTO_TEST_CASE(shared_meshes_become_disks, *boost::unit_test::precondition(shared_set_present{}))
{
  for(const Expected& c : std::vector<Expected>{{"nefertiti_9k.off", 0, 1},
                                                {"camelhead.off", 0, 1},
                                                {"face.obj", 0, 1},
                                                {"mech-holes-shark.off", 0, 4},
                                                {"beetle.off", 0, 11},
                                                {"stanford-bunny.obj", 0, 5},
                                                {"spot.obj", 0, 0},
                                                {"bunny.off", 0, 0},
                                                {"bear.off", 0, 0},
                                                {"fertility.off", 4, 0},
                                                {"punctured-torus.obj", 1, 1},
                                                {"camel_69k.off", 1, 0},
                                                {"nefertiti_100k.obj", 0, 0},
                                                {"kitten.obj", 1, 0},
                                                {"igea.off", 0, 0}}) {
    Mesh mesh = read_mesh(shared_file(c.file));
    BOOST_TEST_REQUIRE(!is_empty(mesh), c.file);
    check_every_cut(std::move(mesh), c.file, c.genus, c.loops, 4);
  }
}

// A theta graph on a torus, one of whose three chains is a single edge between the two branch
// points: shortening another chain must not take that edge (it is no replacement, and undoing
// the trial removed it, which left an annulus: kitten.obj's two border loops).
BOOST_AUTO_TEST_CASE(shortening_keeps_every_chain_of_a_theta_graph)
{
  const int nx = 24, ny = 12;
  Mesh torus = make_grid(nx, ny, [](int, int) { return false; }, true);
  auto at = [&](int i, int j) { return Mesh::Vertex_index(Mesh::size_type((j % ny) * nx + (i % nx))); };
  Seam_edge_map seams = torus.add_property_map<Mesh::Edge_index, bool>("e:theta", false).first;
  auto mark = [&](vertex_descriptor a, vertex_descriptor b) {
    const auto h = halfedge(a, b, torus);
    BOOST_REQUIRE(h.second);
    put(seams, torus.edge(h.first), true);
  };
  for(int j = 0; j < ny; ++j) mark(at(0, j), at(0, j + 1));          // a meridian
  for(int i = 0; i + 1 < nx; ++i) mark(at(i, 0), at(i + 1, 0));      // a longitude from (0, 0) ...
  mark(at(nx - 1, 0), at(0, 1));                                     // ... back to the meridian at (0, 1)
  BOOST_TEST_REQUIRE(check_cut(torus, seams).ok()); // a disk: (0, 0)-(0, 1) is the one-edge chain
  const std::size_t before = MP::cut_statistics(torus, seams).cut_edges;
  MP::internal::shorten_cut_chains(torus, MP::internal::edge_lengths(torus, torus.points()), seams, 1);
  const Disk_check c = check_cut(torus, seams);
  BOOST_TEST(c.ok(), c.failure);
  BOOST_TEST(get(seams, torus.edge(halfedge(at(0, 0), at(0, 1), torus).first)));
  BOOST_TEST(MP::cut_statistics(torus, seams).cut_edges <= before);
}

// Each component becomes its own disk; the seam mesh has one border loop per component.
BOOST_AUTO_TEST_CASE(several_components_become_one_disk_each)
{
  Mesh mesh = make_grid(24, 12, [](int, int) { return false; }, true); // a torus
  auto add = [&](Mesh part, double dx) {
    for(auto v : vertices(part)) part.point(v) = Point_3(part.point(v).x() + dx, part.point(v).y(), part.point(v).z());
    CGAL::copy_face_graph(part, mesh);
  };
  add(make_grid(12, 12, [](int i, int j) { return (i % 4 == 1 && j % 4 == 1); }), 5); // 10 holes
  Mesh icosahedron;
  CGAL::make_icosahedron(icosahedron, Point_3(0, 0, 0), 1.0);
  add(icosahedron, 20);
  add(make_planar_grid(4), 25);
  Seam_edge_map seams = mesh.add_property_map<Mesh::Edge_index, bool>("e:cut", false).first;
  const MP::Cut_result r = MP::cut_graph(mesh, seams);
  BOOST_TEST_REQUIRE(bool(r), r.message());
  BOOST_TEST(r.components == 4u);
  BOOST_TEST(r.genus == 1u);
  BOOST_TEST(r.border_loops == 11u);
  const Disk_check c = check_cut(mesh, seams);
  BOOST_TEST(c.components == 4u);
  BOOST_TEST(c.ok(), c.failure);
  {
    Seam_edge_map seam_edges = mesh.add_property_map<Mesh::Edge_index, bool>("e:seam", false).first;
    Seam_vertex_map seam_vertices = mesh.add_property_map<Mesh::Vertex_index, bool>("v:seam", false).first;
    Seam seam(mesh, seam_edges, seam_vertices);
    MP::add_seams(seam, mesh, seams);
    BOOST_TEST(MP::border_loops(seam).size() == 4u);
    mesh.remove_property_map(seam_edges);
    mesh.remove_property_map(seam_vertices);
  }
  // Seamster grows each component's cut; the distortion-driven cut maps the cut mesh as one
  // disk, so it asks for one component
  const MP::Cut_result s = MP::seamster_cut(mesh, seams);
  BOOST_TEST_REQUIRE(bool(s), s.message());
  BOOST_TEST(check_cut(mesh, seams).ok());
  BOOST_TEST(MP::distortion_driven_cut(mesh, seams).status() == MP::Status::Several_components);
}

BOOST_AUTO_TEST_CASE(bad_input)
{
  Mesh empty;
  auto cut_empty = empty.add_property_map<Mesh::Edge_index, bool>("e:cut", false).first;
  BOOST_TEST(MP::cut_graph(empty, cut_empty).status() == MP::Status::Empty_mesh);
  {
    Mesh mesh = read_mesh(data_file("cube_quad.off"));
    BOOST_TEST_REQUIRE(!is_empty(mesh));
    auto seams = mesh.add_property_map<Mesh::Edge_index, bool>("e:cut", false).first;
    BOOST_TEST(MP::cut_graph(mesh, seams).status() == MP::Status::Not_triangle_mesh);
    BOOST_TEST(MP::seamster_cut(mesh, seams).status() == MP::Status::Not_triangle_mesh);
    BOOST_TEST(MP::distortion_driven_cut(mesh, seams).status() == MP::Status::Not_triangle_mesh);
  }
  // zero-area faces are not bad input (the maps mollify the edge lengths): a disk with four of
  // them is left a disk by each cut
  {
    Mesh mesh = read_mesh(data_file("degtri_sliding.off"));
    BOOST_TEST_REQUIRE(!is_empty(mesh));
    auto seams = mesh.add_property_map<Mesh::Edge_index, bool>("e:cut", false).first;
    const MP::Cut_result tree = MP::cut_graph(mesh, seams);
    BOOST_TEST(bool(tree), tree.message());
    BOOST_TEST(check_cut(mesh, seams).ok());
    const MP::Cut_result seamster = MP::seamster_cut(mesh, seams);
    BOOST_TEST(bool(seamster), seamster.message());
    BOOST_TEST(check_cut(mesh, seams).ok());
    const MP::Cut_result gu = MP::distortion_driven_cut(mesh, seams);
    BOOST_TEST(bool(gu), gu.message());
    BOOST_TEST(check_cut(mesh, seams).ok());
  }
  // no seams on a closed mesh: not a disk
  Mesh cow = read_mesh(data_file("cow.off"));
  auto none = cow.add_property_map<Mesh::Edge_index, bool>("e:none", false).first;
  BOOST_TEST(MP::seamster_cut(cow, none).status() == MP::Status::Invalid_option);
  BOOST_TEST(MP::distortion_driven_cut(cow, none).status() == MP::Status::Invalid_option);
  BOOST_TEST(MP::seamster_cut(cow, none, MP::parameters::tolerance(-1.)).status() == MP::Status::Invalid_option);
}

// One definition of a cut edge: a seam on a border opens nothing and is not counted, by
// cut_statistics() nor by add_seams(); the border length of the cut mesh is that of the
// Seam_mesh's border loop.
BOOST_AUTO_TEST_CASE(a_cut_edge_is_a_seam_off_the_border)
{
  Mesh head = read_mesh(data_file("head_3_borders.off"));
  Seam_edge_map seams = head.add_property_map<Mesh::Edge_index, bool>("e:cut", false).first;
  const MP::Cut_result r = MP::cut_graph(head, seams);
  BOOST_TEST_REQUIRE(bool(r));
  BOOST_TEST(r.cut_edges > 0u);
  std::size_t border_edges = 0;
  for(auto e : edges(head))
    if(is_border(e, head)) {
      BOOST_TEST(!get(seams, e)); // cut_graph() marks no border edge
      put(seams, e, true), ++border_edges;
    }
  BOOST_TEST(border_edges > 0u);
  const MP::Cut_statistics m = MP::cut_statistics(head, seams);
  BOOST_TEST(m.cut_edges == r.cut_edges);
  BOOST_TEST(m.cut_length == r.cut_length);
  BOOST_TEST(m.border_length == r.border_length);
  BOOST_TEST(m.components == 1u);
  Seam_edge_map seam_edges = head.add_property_map<Mesh::Edge_index, bool>("e:seam", false).first;
  Seam_vertex_map seam_vertices = head.add_property_map<Mesh::Vertex_index, bool>("v:seam", false).first;
  Seam seam(head, seam_edges, seam_vertices);
  BOOST_TEST(MP::add_seams(seam, head, seams) == r.cut_edges);
  const auto loops = MP::border_loops(seam);
  BOOST_TEST_REQUIRE(loops.size() == 1u);
  const double length = MP::border_loop_length(loops.front(), seam, get(CGAL::vertex_point, seam));
  BOOST_TEST(std::abs(length - r.border_length) <= 1e-9 * length);
}

// Gu et al.'s distortion-driven cut: every kept step lowers the largest L-infinity stretch of
// the mean value map, and the mesh stays a disk with a Tutte map free of flips.
BOOST_AUTO_TEST_CASE(distortion_driven_cut_lowers_the_stretch)
{
  std::vector<std::pair<Mesh, bool>> meshes; // spheres: the tree cut is a short slit, which stretches a lot
  Mesh icosahedron;
  CGAL::make_icosahedron(icosahedron, Point_3(0, 0, 0), 1.0);
  CGAL::Polygon_mesh_processing::isotropic_remeshing(faces(icosahedron), 0.15, icosahedron);
  meshes.emplace_back(icosahedron, true);
  meshes.emplace_back(read_mesh(data_file("cow.off")), true);
  meshes.emplace_back(make_grid(24, 12, [](int, int) { return false; }, true), false); // a torus: no step required
  for(auto& [mesh, sphere] : meshes) {
    auto seams = mesh.add_property_map<Mesh::Edge_index, bool>("e:gu", false).first;
    const MP::Cut_result tree = MP::cut_graph(mesh, seams);
    BOOST_REQUIRE(tree);
    std::vector<double> worst;
    const MP::Cut_result gu = MP::distortion_driven_cut(
      mesh, seams, MP::parameters::maximum_iterations(8).worst_stretch_output(std::back_inserter(worst)));
    BOOST_TEST_REQUIRE(bool(gu), gu.message());
    BOOST_TEST(worst.size() == gu.steps + 1);
    if(sphere) {
      BOOST_TEST(gu.steps >= 1u); // a slit is not the best cut of a sphere
      BOOST_TEST(gu.cut_edges > tree.cut_edges);
      BOOST_TEST(worst.back() < worst.front() / 1.2);
    }
    for(std::size_t k = 1; k < worst.size(); ++k) BOOST_TEST(worst[k] < worst[k - 1]);
    BOOST_TEST_MESSAGE(num_faces(mesh) << " faces: Linf stretch " << worst.front() << " -> " << worst.back() << " in "
                                       << gu.steps << " steps, " << tree.cut_edges << " -> " << gu.cut_edges
                                       << " seam edges, " << gu.total_time() << " s");
    const Disk_check c = check_cut(mesh, seams);
    BOOST_TEST(c.ok(), c.failure);
  }
}

// The chains of the pruned cut graph between branch points are replaced by shorter paths where
// that keeps a disk (check_every_cut() checks the disk): on meshes with many border loops the
// tree paths that join the loops are far from shortest. Lengths before shortening were
// measured with the step disabled: elephant-with-holes 9.566, beetle 3.695.
BOOST_AUTO_TEST_CASE(cut_graph_is_shortened)
{
  Mesh mesh = read_mesh(data_file("elephant-with-holes.off"));
  auto seams = mesh.add_property_map<Mesh::Edge_index, bool>("e:cut", false).first;
  const MP::Cut_result r = MP::cut_graph(mesh, seams);
  BOOST_TEST_REQUIRE(bool(r));
  BOOST_TEST(r.steps >= 1u); // chains replaced
  BOOST_TEST(r.cut_length < 0.95 * 9.566);
  BOOST_TEST_MESSAGE("elephant-with-holes: " << r.steps << " chains shortened, length 9.566 -> " << r.cut_length);
}

BOOST_AUTO_TEST_CASE(cut_graph_is_shortened_on_beetle, *boost::unit_test::precondition(shared_set_present{}))
{
  Mesh mesh = read_mesh(shared_file("beetle.off"));
  auto seams = mesh.add_property_map<Mesh::Edge_index, bool>("e:cut", false).first;
  const MP::Cut_result r = MP::cut_graph(mesh, seams);
  BOOST_TEST_REQUIRE(bool(r));
  BOOST_TEST(r.steps >= 1u);
  BOOST_TEST(r.cut_length < 0.95 * 3.695);
  BOOST_TEST_MESSAGE("beetle: " << r.steps << " chains shortened, length 3.695 -> " << r.cut_length);
}

// Seamster: on a sphere with four spikes the seams go through the four tips (the most curved
// stars); the mesh stays a disk whose Tutte map has no flip.
BOOST_AUTO_TEST_CASE(seamster_cuts_through_the_most_curved_vertices)
{
  Mesh spiky;
  CGAL::make_icosahedron(spiky, Point_3(0, 0, 0), 1.0);
  CGAL::Polygon_mesh_processing::isotropic_remeshing(faces(spiky), 0.15, spiky);
  // the tips: the vertices nearest to four directions, pushed out
  std::vector<vertex_descriptor> tips;
  for(const Kernel::Vector_3 d : {Kernel::Vector_3(1, 0, 0), Kernel::Vector_3(-1, 0, 0), Kernel::Vector_3(0, 1, 0),
                                  Kernel::Vector_3(0, 0, -1)}) {
    vertex_descriptor best = *vertices(spiky).begin();
    for(auto v : vertices(spiky))
      if((spiky.point(v) - CGAL::ORIGIN) * d > (spiky.point(best) - CGAL::ORIGIN) * d) best = v;
    tips.push_back(best);
  }
  for(auto v : tips) spiky.point(v) = CGAL::ORIGIN + 1.8 * (spiky.point(v) - CGAL::ORIGIN);
  std::vector<Mesh> meshes{spiky, read_mesh(data_file("cow.off"))};
  for(std::size_t k = 0; k < meshes.size(); ++k) {
    Mesh& mesh = meshes[k];
    auto seams = mesh.add_property_map<Mesh::Edge_index, bool>("e:seamster", false).first;
    const MP::Cut_result tree = MP::cut_graph(mesh, seams);
    BOOST_REQUIRE(tree);
    std::vector<vertex_descriptor> extremities;
    const MP::Cut_result s = MP::seamster_cut(mesh, seams, MP::parameters::extremities_output(std::back_inserter(extremities)));
    BOOST_TEST_REQUIRE(bool(s), s.message());
    BOOST_TEST(s.steps == extremities.size());
    BOOST_TEST(extremities.size() >= 1u);
    BOOST_TEST(s.cut_edges > tree.cut_edges);
    auto on_seam = [&](vertex_descriptor v) {
      for(auto h : CGAL::halfedges_around_target(v, mesh))
        if(get(seams, edge(h, mesh))) return true;
      return false;
    };
    for(auto v : extremities) BOOST_TEST(on_seam(v));
    if(k == 0)
      for(auto v : tips) BOOST_TEST(on_seam(v)); // the tree cut may already pass through one
    BOOST_TEST_MESSAGE(num_faces(mesh) << " faces: " << extremities.size() << " extremities, " << tree.cut_edges << " -> "
                                       << s.cut_edges << " seam edges");
    const Disk_check c = check_cut(mesh, seams);
    BOOST_TEST(c.ok(), c.failure);
  }
}

// Seamster's visibility: on a sphere with two spikes and a deep trench along a meridian between
// them, the trench's floor is seen from a small part of its half-space and the far side from all
// of it; the tree cut joins the two tips along the shortest path, and with the visibility the
// seams move into the trench, as far as they can: about 0.6 of their length, the rest climbing
// the spikes (the mesh stays a disk).
BOOST_AUTO_TEST_CASE(seamster_hides_seams_where_visibility_is_low)
{
  Mesh mesh;
  CGAL::make_icosahedron(mesh, Point_3(0, 0, 0), 1.0);
  CGAL::Polygon_mesh_processing::isotropic_remeshing(faces(mesh), 0.06, mesh);
  auto in_trench = [](const Point_3& p) { return std::abs(p.y()) < 0.12 && p.x() > 0.2; };
  for(auto v : vertices(mesh)) {
    const Kernel::Vector_3 d = (mesh.point(v) - CGAL::ORIGIN) / std::sqrt(CGAL::to_double((mesh.point(v) - CGAL::ORIGIN).squared_length()));
    const double z = CGAL::to_double(d.z()), theta = std::acos(std::clamp(std::abs(z), 0., 1.));
    double r = 1 + 0.8 * std::exp(-theta * theta / 0.04);
    if(d.x() > 0) r -= 0.35 * std::exp(-CGAL::to_double(d.y() * d.y()) / 0.004) * std::exp(-std::pow(z / 0.75, 8));
    mesh.point(v) = CGAL::ORIGIN + r * d;
  }
  auto visibility = mesh.add_property_map<Mesh::Vertex_index, double>("v:visibility", -1.).first;
  const MP::Outcome o = MP::vertex_visibility<CGAL::Parallel_tag>(mesh, visibility);
  BOOST_TEST_REQUIRE(bool(o), o.message());
  double floor_sum = 0, far_sum = 0;
  std::size_t floor = 0, far = 0;
  for(auto v : vertices(mesh)) {
    const Point_3& p = mesh.point(v);
    BOOST_TEST((get(visibility, v) >= 0 && get(visibility, v) <= 1));
    if(std::abs(p.y()) < 0.03 && p.x() > 0.3 && std::abs(p.z()) < 0.5) floor_sum += get(visibility, v), ++floor;
    if(p.x() < -0.5 && std::abs(p.z()) < 0.5) far_sum += get(visibility, v), ++far;
  }
  BOOST_TEST_REQUIRE(floor > 5u);
  BOOST_TEST_REQUIRE(far > 50u);
  BOOST_TEST_MESSAGE("visibility: " << floor_sum / double(floor) << " on the trench's floor, " << far_sum / double(far)
                                     << " on the far side");
  BOOST_TEST(floor_sum / double(floor) < 0.5);
  BOOST_TEST(far_sum / double(far) > 0.97);
  // the same values sequentially
  auto sequential = mesh.add_property_map<Mesh::Vertex_index, double>("v:sequential", -1.).first;
  BOOST_TEST_REQUIRE(bool(MP::vertex_visibility(mesh, sequential)));
  bool same = true;
  for(auto v : vertices(mesh)) same = same && get(sequential, v) == get(visibility, v);
  BOOST_TEST(same);

  // the fraction of the seams' length that lies in the trench, with and without the visibility
  auto trench_fraction = [&](auto seams) {
    double in = 0, all = 0;
    for(auto e : edges(mesh)) {
      if(!get(seams, e)) continue;
      const Point_3 a = mesh.point(source(e, mesh)), b = mesh.point(target(e, mesh));
      const double l = std::sqrt(CGAL::to_double(CGAL::squared_distance(a, b)));
      all += l;
      if(in_trench(CGAL::midpoint(a, b))) in += l;
    }
    return in / all;
  };
  auto plain = mesh.add_property_map<Mesh::Edge_index, bool>("e:plain", false).first;
  auto hidden = mesh.add_property_map<Mesh::Edge_index, bool>("e:hidden", false).first;
  BOOST_TEST_REQUIRE(bool(MP::cut_graph(mesh, plain)));
  for(auto e : edges(mesh)) put(hidden, e, get(plain, e));
  BOOST_TEST_REQUIRE(bool(MP::seamster_cut(mesh, plain)));
  const MP::Cut_result s = MP::seamster_cut(mesh, hidden, MP::parameters::vertex_visibility_map(visibility));
  BOOST_TEST_REQUIRE(bool(s), s.message());
  const double plain_fraction = trench_fraction(plain), hidden_fraction = trench_fraction(hidden);
  BOOST_TEST_MESSAGE(num_faces(mesh) << " faces: seams in the trench " << plain_fraction << " of the length without "
                                     << "visibility, " << hidden_fraction << " with");
  // the rest of the seams climb the spikes, whose tips are the ends of the cut
  BOOST_TEST(hidden_fraction > 0.5);
  BOOST_TEST(hidden_fraction > plain_fraction + 0.25);
  const Disk_check c = check_cut(mesh, hidden);
  BOOST_TEST(c.ok(), c.failure);

  // a convex surface is seen from everywhere; an empty mesh and a non-finite point are refused
  Mesh ball;
  CGAL::make_icosahedron(ball, Point_3(0, 0, 0), 1.0);
  CGAL::Polygon_mesh_processing::isotropic_remeshing(faces(ball), 0.2, ball);
  auto ball_visibility = ball.add_property_map<Mesh::Vertex_index, double>("v:visibility", -1.).first;
  BOOST_TEST_REQUIRE(bool(MP::vertex_visibility(ball, ball_visibility)));
  for(auto v : vertices(ball)) BOOST_TEST(get(ball_visibility, v) == 1.);
  Mesh empty;
  auto empty_visibility = empty.add_property_map<Mesh::Vertex_index, double>("v:visibility", -1.).first;
  BOOST_TEST(MP::vertex_visibility(empty, empty_visibility).status() == MP::Status::Empty_mesh);
  ball.point(*vertices(ball).begin()) = Point_3(std::nan(""), 0, 0);
  BOOST_TEST(MP::vertex_visibility(ball, ball_visibility).status() == MP::Status::Non_finite_coordinates);
}

// Our reader of CGAL's selection files marks the same seams as CGAL's Seam_mesh::add_seams(),
// and what we write reads back the same.
BOOST_AUTO_TEST_CASE(selection_files)
{
  Mesh torus = make_grid(24, 12, [](int, int) { return false; }, true);
  auto cut = torus.add_property_map<Mesh::Edge_index, bool>("e:cut", false).first;
  BOOST_REQUIRE(MP::cut_graph(torus, cut));
  const std::string file = (std::filesystem::temp_directory_path() / "mp_torus_cut.selection.txt").string();
  BOOST_REQUIRE(MP::IO::write_seam_selection(file, torus, cut));
  auto back = torus.add_property_map<Mesh::Edge_index, bool>("e:back", false).first;
  BOOST_REQUIRE(MP::IO::read_seam_selection(file, torus, back));
  std::size_t differ = 0, marked = 0;
  for(auto e : edges(torus)) differ += get(cut, e) != get(back, e), marked += get(cut, e);
  BOOST_TEST(differ == 0u);
  BOOST_TEST(marked > 0u);
  std::ofstream(file + ".bad.selection.txt") << "\n\n0 1 2\n";
  BOOST_TEST(MP::IO::read_seam_selection(file + ".bad.selection.txt", torus, back).status() == MP::Status::Unreadable_input);

  for(const char* name : {"lion.selection.txt", "lion2.selection.txt", "lion3.selection.txt", "lion4.selection.txt"}) {
    Mesh lion = read_mesh(data_file("lion.off"));
    auto ours = lion.add_property_map<Mesh::Edge_index, bool>("e:ours", false).first;
    const std::string selection = data_file(std::string("selections/") + name);
    BOOST_TEST_REQUIRE(bool(MP::IO::read_seam_selection(selection, lion, ours)), name);
    Seam_edge_map cgal_edges = lion.add_property_map<Mesh::Edge_index, bool>("e:cgal", false).first;
    Seam_vertex_map cgal_vertices = lion.add_property_map<Mesh::Vertex_index, bool>("v:cgal", false).first;
    Seam seam(lion, cgal_edges, cgal_vertices);
    seam.add_seams(selection.c_str());
    std::size_t mismatches = 0, seams = 0;
    for(auto e : edges(lion)) mismatches += get(ours, e) != get(cgal_edges, e), seams += get(ours, e);
    BOOST_TEST(mismatches == 0u, name);
    BOOST_TEST(seams > 0u, name);
  }
}

// The unwrap tool on a mesh of three components (a square, a grid with holes, an icosahedron):
// without --cut the closed component is refused by name; with --cut each component is cut and
// unwrapped on its own, and the charts lie side by side: the judge finds no overlap, each chart's
// uv area is in the same ratio to its 3D area, and their bounding boxes are disjoint.
BOOST_AUTO_TEST_CASE(tool_unwraps_each_component_side_by_side)
{
  const std::filesystem::path dir = std::filesystem::path(MP_TEST_OUTPUT_DIR) / "components";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  auto run = [&](const std::string& args, const std::string& name) {
    const std::string out = (dir / (name + ".err")).string();
    const int status = std::system(("\"" MP_UNWRAP_TOOL "\" " + args + " >/dev/null 2>\"" + out + "\" </dev/null").c_str());
    std::stringstream err;
    err << std::ifstream(out).rdbuf();
    BOOST_TEST_MESSAGE("unwrap " << args << ": " << err.str());
    return std::make_pair(WIFEXITED(status) ? WEXITSTATUS(status) : -1, err.str());
  };
  Mesh mesh = make_planar_grid(6);
  Mesh holes = make_grid(8, 8, [](int i, int j) { return i % 4 == 1 && j % 4 == 1; });
  for(auto v : vertices(holes)) holes.point(v) = Point_3(0.5 * holes.point(v).x() + 10, 0.5 * holes.point(v).y(), 0);
  CGAL::copy_face_graph(holes, mesh);
  Mesh icosahedron;
  CGAL::make_icosahedron(icosahedron, Point_3(20, 0, 0), 2.0);
  CGAL::copy_face_graph(icosahedron, mesh);
  const std::string input = (dir / "three.off").string();
  BOOST_REQUIRE(CGAL::IO::write_polygon_mesh(input, mesh, CGAL::parameters::stream_precision(17)));

  const auto [closed_code, closed_err] = run("-q --method lscm \"" + input + "\"", "no_cut");
  BOOST_TEST(closed_code == 3);
  BOOST_TEST(closed_err.find("component 3 of 3") != std::string::npos, closed_err);
  BOOST_TEST(closed_err.find("--cut") != std::string::npos, closed_err);

  for(const std::string how : {"tree", "seamster", "gu"}) {
    const std::string obj = (dir / (how + ".obj")).string(), report = (dir / (how + ".json")).string();
    const auto [code, err] = run("--cut " + how + " --method mvc -o \"" + obj + "\" --report \"" + report + "\" \"" + input + "\"", how);
    BOOST_TEST_REQUIRE(code == 0, how << ": " << err);
    boost::property_tree::ptree j;
    boost::property_tree::read_json(report, j);
    BOOST_TEST(j.get<std::size_t>("input.components") == 3u, how);
    BOOST_TEST(j.get<bool>("validity.bijective"), how);
    BOOST_TEST(j.get<std::size_t>("validity.overlapping_face_pairs") == 0u, how);
    BOOST_TEST(j.get<std::size_t>("cut.seam_edges") > 0u, how);

    // the charts of the written file: same texel density, disjoint boxes
    Mesh back;
    auto uv = back.add_property_map<Mesh::Halfedge_index, Point_2>("h:uv").first;
    BOOST_TEST_REQUIRE(bool(MP::IO::read_obj_with_uv(obj, back, uv)), how);
    auto component = get(CGAL::dynamic_face_property_t<std::size_t>(), back);
    BOOST_TEST_REQUIRE(CGAL::Polygon_mesh_processing::connected_components(back, component) == 3u, how);
    std::vector<double> uv_area(3, 0), area(3, 0);
    std::vector<CGAL::Bbox_2> box(3);
    for(auto f : faces(back)) {
      const std::size_t k = get(component, f);
      const auto h = back.halfedge(f);
      const Point_2 &a = get(uv, h), &b = get(uv, back.next(h)), &c = get(uv, back.prev(h));
      uv_area[k] += CGAL::area(a, b, c);
      area[k] += CGAL::Polygon_mesh_processing::face_area(f, back);
      box[k] += a.bbox() + b.bbox() + c.bbox();
    }
    for(std::size_t k = 0; k < 3; ++k) {
      BOOST_TEST(uv_area[k] > 0, how); // every chart counterclockwise
      BOOST_TEST(std::abs(uv_area[k] / area[k] - uv_area[0] / area[0]) <= 1e-6 * uv_area[0] / area[0], how);
      for(std::size_t l = k + 1; l < 3; ++l) BOOST_TEST(!CGAL::do_overlap(box[k], box[l]), how);
    }
  }
  const auto [pin_code, pin_err] = run("-q --method lscm --pin 0:0,0 --pin 1:1,0 \"" + input + "\"", "pins");
  BOOST_TEST(pin_code == 1, pin_err);
}

BOOST_AUTO_TEST_SUITE_END()
