// cut_graph(): every manifold orientable mesh becomes a disk (a Seam_mesh with Euler
// characteristic 1 and one border loop) on which Tutte's map with a circle border has no flipped
// face; generated tori, grids with holes and spheres, and the shared meshes of every class.
#include "test_utils.h"

#include <CGAL/Mesh_parameterization/IO/seam_selection.h>
#include <CGAL/Mesh_parameterization/cutting/cut_graph.h>
#include <CGAL/Mesh_parameterization/cutting/distortion_driven_cut.h>
#include <CGAL/Mesh_parameterization/cutting/seamster_cut.h>
#include <CGAL/Mesh_parameterization/fixed_border.h>

#include <CGAL/boost/graph/Seam_mesh.h>
#include <CGAL/boost/graph/generators.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>

#include <boost/test/unit_test.hpp>

#include <chrono>
#include <filesystem>
#include <fstream>

namespace MP = CGAL::Mesh_parameterization;
using namespace mp_test;

namespace {

using Seam_edge_map = Mesh::Property_map<Mesh::Edge_index, bool>;
using Seam_vertex_map = Mesh::Property_map<Mesh::Vertex_index, bool>;
using Seam = CGAL::Seam_mesh<Mesh, Seam_edge_map, Seam_vertex_map>;

struct Cut_check
{
  MP::Cut_result cut;
  std::size_t border_loops = 0;
  long euler = 0;
  std::size_t flipped = 0;
  bool disk = false;
};

// Cuts `mesh`, builds the seam mesh and unwraps it with Tutte's map on a circle.
Cut_check cut_and_unwrap(Mesh& mesh)
{
  Cut_check c;
  Seam_edge_map cut = mesh.add_property_map<Mesh::Edge_index, bool>("e:cut", false).first;
  c.cut = MP::cut_graph(mesh, cut);
  if(!c.cut) return c;
  Seam_edge_map seam_edges = mesh.add_property_map<Mesh::Edge_index, bool>("e:seam", false).first;
  Seam_vertex_map seam_vertices = mesh.add_property_map<Mesh::Vertex_index, bool>("v:seam", false).first;
  Seam seam(mesh, seam_edges, seam_vertices);
  BOOST_TEST(MP::add_seams(seam, mesh, cut) == c.cut.cut_edges);
  std::size_t nv = 0, nh = 0;
  for(auto v : vertices(seam)) (void)v, ++nv;
  for(auto h : halfedges(seam)) (void)h, ++nh;
  c.euler = long(nv) - long(nh / 2) + long(num_faces(seam));
  c.border_loops = MP::border_loops(seam).size();
  c.disk = bool(MP::check_input_mesh(seam, MP::Topology_requirement::Disk));
  auto uv = get(CGAL::dynamic_vertex_property_t<Point_2>(), seam);
  const MP::Result r = MP::barycentric_map(seam, uv, MP::parameters::weights(MP::Uniform_weights{}));
  BOOST_TEST(bool(r), r.message());
  c.flipped = r ? r.validity->flipped_faces + r.validity->degenerate_uv_faces : 1;
  mesh.remove_property_map(seam_edges);
  mesh.remove_property_map(seam_vertices);
  mesh.remove_property_map(cut);
  return c;
}

void check_disk(Mesh mesh, const std::string& what, std::size_t genus, std::size_t loops)
{
  const Cut_check c = cut_and_unwrap(mesh);
  BOOST_TEST_REQUIRE(bool(c.cut), what << ": " << c.cut.message());
  BOOST_TEST(c.cut.genus == genus, what);
  BOOST_TEST(c.cut.border_loops == loops, what);
  BOOST_TEST(c.euler == 1, what);
  BOOST_TEST(c.border_loops == 1u, what);
  BOOST_TEST(c.disk, what);
  BOOST_TEST(c.flipped == 0u, what);
  if(genus == 0 && loops == 1) BOOST_TEST(c.cut.cut_edges == 0u, what); // already a disk
  BOOST_TEST_MESSAGE(what << ": genus " << c.cut.genus << ", " << c.cut.border_loops << " loops, "
                          << c.cut.cut_edges << " cut edges, length " << c.cut.cut_length << ", "
                          << c.cut.total_time() << " s");
}

} // namespace

BOOST_AUTO_TEST_SUITE(cutting)

BOOST_AUTO_TEST_CASE(generated_meshes_become_disks)
{
  check_disk(make_grid(24, 12, [](int, int) { return false; }, true), "torus", 1, 0);
  check_disk(make_grid(24, 12, [](int i, int j) { return (i % 8 == 3 && j % 6 == 2); }, true), "torus with holes", 1, 6);
  check_disk(make_grid(12, 12, [](int i, int j) { return (i % 4 == 1 && j % 4 == 1); }), "grid with holes", 0, 10);
  check_disk(make_planar_grid(6), "square", 0, 1);
  Mesh icosahedron;
  CGAL::make_icosahedron(icosahedron, Point_3(0, 0, 0), 1.0);
  check_disk(icosahedron, "icosahedron", 0, 0);
}

BOOST_AUTO_TEST_CASE(bad_input)
{
  Mesh two = make_planar_grid(2);
  Mesh other = make_planar_grid(2);
  for(auto v : vertices(other)) other.point(v) = Point_3(other.point(v).x() + 5, other.point(v).y(), 0);
  CGAL::copy_face_graph(other, two);
  auto cut = two.add_property_map<Mesh::Edge_index, bool>("e:cut", false).first;
  BOOST_TEST(MP::cut_graph(two, cut).status() == MP::Status::Several_components);
  Mesh empty;
  auto cut_empty = empty.add_property_map<Mesh::Edge_index, bool>("e:cut", false).first;
  BOOST_TEST(MP::cut_graph(empty, cut_empty).status() == MP::Status::Empty_mesh);
}

BOOST_AUTO_TEST_CASE(shared_meshes_become_disks)
{
  if(!shared_meshes_available()) return;
  struct Case
  {
    const char* file;
    std::size_t genus, loops;
  };
  for(const Case& c : std::vector<Case>{{"cow.off", 0, 0},
                                        {"spot.obj", 0, 0},
                                        {"bunny.off", 0, 0},
                                        {"bear.off", 0, 0},
                                        {"double-torus-example.off", 2, 0},
                                        {"eight.off", 2, 0},
                                        {"torus.obj", 1, 0},
                                        {"fertility.off", 4, 0},
                                        {"punctured-torus.obj", 1, 1},
                                        {"head.off", 0, 3},
                                        {"elephant-with-holes.off", 3, 106},
                                        {"mech-holes-shark.off", 0, 4},
                                        {"lion.off", 0, 5},
                                        {"beetle.off", 0, 11},
                                        {"camelhead.off", 0, 1},
                                        {"camel_69k.off", 1, 0}}) {
    Mesh mesh = read_mesh(shared_file(c.file));
    BOOST_TEST_REQUIRE(!is_empty(mesh), c.file);
    check_disk(std::move(mesh), c.file, c.genus, c.loops);
  }
}

// Gu et al.'s distortion-driven cut: every kept step lowers the largest L-infinity stretch of
// the mean value map, and the mesh stays a disk with a Tutte map free of flips.
BOOST_AUTO_TEST_CASE(distortion_driven_cut_lowers_the_stretch)
{
  std::vector<Mesh> meshes; // spheres: the tree cut is a short slit, which stretches a lot
  meshes.push_back(make_grid(24, 12, [](int, int) { return false; }, true)); // a torus, last: no step required
  Mesh icosahedron;
  CGAL::make_icosahedron(icosahedron, Point_3(0, 0, 0), 1.0);
  CGAL::Polygon_mesh_processing::isotropic_remeshing(faces(icosahedron), 0.15, icosahedron);
  meshes.push_back(icosahedron);
  if(shared_meshes_available()) meshes.push_back(read_mesh(shared_file("cow.off")));
  std::rotate(meshes.begin(), meshes.begin() + 1, meshes.end());
  for(Mesh& mesh : meshes) {
    const bool sphere = &mesh != &meshes.back();
    auto seams = mesh.add_property_map<Mesh::Edge_index, bool>("e:gu", false).first;
    const MP::Cut_result tree = MP::cut_graph(mesh, seams);
    BOOST_REQUIRE(tree);
    std::vector<double> worst;
    const MP::Cut_result gu = MP::distortion_driven_cut(mesh, seams, worst, MP::parameters::maximum_iterations(8));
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
    // still a disk, and Tutte's map of it has no flip
    Seam_edge_map se = mesh.add_property_map<Mesh::Edge_index, bool>("e:seam", false).first;
    Seam_vertex_map sv = mesh.add_property_map<Mesh::Vertex_index, bool>("v:seam", false).first;
    Seam seam(mesh, se, sv);
    MP::add_seams(seam, mesh, seams);
    BOOST_TEST(bool(MP::check_input_mesh(seam, MP::Topology_requirement::Disk)));
    auto uv = get(CGAL::dynamic_vertex_property_t<Point_2>(), seam);
    const MP::Result r = MP::barycentric_map(seam, uv, MP::parameters::weights(MP::Uniform_weights{}));
    BOOST_TEST_REQUIRE(bool(r));
    BOOST_TEST(r.validity->flipped_faces == 0u);
  }
}

// The chains of the pruned cut graph between branch points are replaced by shorter paths where
// that keeps a disk (check_disk above checks the disk): on meshes with many border loops the
// tree paths that join the loops are far from shortest. Lengths before shortening were
// measured with the step disabled: beetle 3.695, elephant-with-holes 9.566.
BOOST_AUTO_TEST_CASE(cut_graph_is_shortened)
{
  if(!shared_meshes_available()) return;
  for(const auto& [file, unshortened] : std::vector<std::pair<std::string, double>>{{"beetle.off", 3.695},
                                                                                    {"elephant-with-holes.off", 9.566}}) {
    Mesh mesh = read_mesh(shared_file(file));
    const Cut_check c = cut_and_unwrap(mesh);
    BOOST_TEST_REQUIRE(bool(c.cut), file);
    BOOST_TEST(c.disk, file);
    BOOST_TEST(c.flipped == 0u, file);
    BOOST_TEST(c.cut.steps >= 1u, file); // chains replaced
    BOOST_TEST(c.cut.cut_length < 0.95 * unshortened, file);
    BOOST_TEST_MESSAGE(file << ": " << c.cut.steps << " chains shortened, length " << unshortened << " -> "
                            << c.cut.cut_length);
  }
}

// Seamster: on a sphere with four spikes the seams go through the four tips (the most curved
// stars); the mesh stays a disk whose Tutte map has no flip. Seams that are not a disk are refused.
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
  std::vector<Mesh> meshes;
  meshes.push_back(spiky);
  if(shared_meshes_available()) meshes.push_back(read_mesh(shared_file("cow.off")));
  for(std::size_t k = 0; k < meshes.size(); ++k) {
    Mesh& mesh = meshes[k];
    auto seams = mesh.add_property_map<Mesh::Edge_index, bool>("e:seamster", false).first;
    const MP::Cut_result tree = MP::cut_graph(mesh, seams);
    BOOST_REQUIRE(tree);
    std::vector<vertex_descriptor> extremities;
    const MP::Cut_result s = MP::seamster_cut(mesh, seams, extremities);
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
    Seam_edge_map se = mesh.add_property_map<Mesh::Edge_index, bool>("e:seam", false).first;
    Seam_vertex_map sv = mesh.add_property_map<Mesh::Vertex_index, bool>("v:seam", false).first;
    Seam seam(mesh, se, sv);
    MP::add_seams(seam, mesh, seams);
    BOOST_TEST(bool(MP::check_input_mesh(seam, MP::Topology_requirement::Disk)));
    auto uv = get(CGAL::dynamic_vertex_property_t<Point_2>(), seam);
    const MP::Result r = MP::barycentric_map(seam, uv, MP::parameters::weights(MP::Uniform_weights{}));
    BOOST_TEST_REQUIRE(bool(r));
    BOOST_TEST(r.validity->flipped_faces == 0u);
  }
  // no seams on a closed mesh: not a disk
  Mesh closed = spiky;
  auto none = closed.add_property_map<Mesh::Edge_index, bool>("e:none", false).first;
  std::vector<vertex_descriptor> extremities;
  BOOST_TEST(MP::seamster_cut(closed, none, extremities).status() == MP::Status::Invalid_option);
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

  if(!shared_meshes_available()) return;
  for(const char* name : {"lion.selection.txt", "lion2.selection.txt", "lion3.selection.txt", "lion4.selection.txt"}) {
    Mesh lion = read_mesh(shared_file("lion.off"));
    auto ours = lion.add_property_map<Mesh::Edge_index, bool>("e:ours", false).first;
    const std::string selection = shared_file(std::string("cgal_selections/") + name);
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

BOOST_AUTO_TEST_SUITE_END()
