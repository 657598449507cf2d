// The package's mesh readers (read_mesh.h and IO/internal/): every format reads the mesh that
// CGAL's readers read, every bad file gets its status and the line (or byte) where it is wrong,
// counts that the file cannot hold are refused before anything is allocated; and the OBJ writer
// (write_uv.h) reads back exactly and reports a failed write.
#include "obj_lines.h"
#include "test_utils.h"
#include "fuzz/mesh_files.h"

#include <CGAL/Mesh_parameterization/IO/read_and_repair_mesh.h>
#include <CGAL/Mesh_parameterization/IO/read_mesh.h>
#include <CGAL/Mesh_parameterization/IO/write_uv.h>

#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/boost/graph/graph_traits_Polyhedron_3.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/properties_Polyhedron_3.h>

#include <boost/test/unit_test.hpp>

#include <malloc.h>
#include <sys/resource.h>

#include <algorithm>
#include <array>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace MP = CGAL::Mesh_parameterization;
using namespace mp_test;

namespace {

std::string output_file(const std::string& name)
{
  const std::filesystem::path dir = std::filesystem::path(MP_TEST_OUTPUT_DIR) / "io_read";
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

std::string file_with(const std::string& name, const std::string& bytes)
{
  const std::string path = output_file(name);
  write_file(path, bytes);
  return path;
}

// The faces of a mesh as vertex index cycles from target(halfedge(f)), and its points.
template <typename PolygonMesh>
Soup soup_of(const PolygonMesh& m)
{
  Soup s;
  std::map<typename boost::graph_traits<PolygonMesh>::vertex_descriptor, std::size_t> index;
  for(auto v : vertices(m)) {
    index[v] = s.points.size();
    const auto& p = get(CGAL::vertex_point, m, v);
    s.points.push_back({CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())});
  }
  for(auto f : faces(m)) {
    s.faces.emplace_back();
    for(auto h : CGAL::halfedges_around_face(halfedge(f, m), m)) s.faces.back().push_back(index[target(h, m)]);
  }
  return s;
}

bool same_soup(const Soup& a, const Soup& b) { return a.points == b.points && a.faces == b.faces; }

// The mesh as CGAL's reader and CGAL's soup-to-mesh conversion make it.
Soup read_by_cgal(const std::string& path)
{
  std::vector<Point_3> points;
  std::vector<std::vector<std::size_t>> polygons;
  BOOST_REQUIRE(CGAL::IO::read_polygon_soup(path, points, polygons));
  BOOST_REQUIRE(CGAL::Polygon_mesh_processing::is_polygon_soup_a_polygon_mesh(polygons));
  Mesh m;
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, polygons, m);
  return soup_of(m);
}

Soup read_by_us(const std::string& path)
{
  Mesh m;
  const MP::Outcome r = MP::IO::read_mesh(path, m);
  BOOST_TEST_REQUIRE(bool(r), path << ": " << r.message());
  BOOST_TEST(is_valid_but_for_isolated_vertices(m), path);
  return soup_of(m);
}

MP::Result read(const std::string& path)
{
  Mesh m;
  MP::Outcome r = MP::IO::read_mesh(path, m);
  if(!r) BOOST_TEST(m.is_empty(), path << " left a mesh behind");
  return r;
}

} // namespace

BOOST_AUTO_TEST_SUITE(io_read)

BOOST_AUTO_TEST_CASE(bundled_files_read_as_cgal_reads_them)
{
  for(const char* name : {"nefertiti.off", "cat_head.obj", "cube_quad.off", "head_3_borders.off", "degtri_sliding.off",
                          "zero_area_face.obj"}) {
    BOOST_TEST_CONTEXT(name) { BOOST_TEST(same_soup(read_by_us(data_file(name)), read_by_cgal(data_file(name)))); }
  }
}

// Halfedge for halfedge, the mesh that CGAL's polygon_soup_to_polygon_mesh() builds: the methods
// that start from the first border halfedge, or go around a vertex from halfedge(v), give the
// same maps as with a mesh read by CGAL.
BOOST_AUTO_TEST_CASE(meshes_are_those_of_cgal_index_for_index)
{
  std::vector<std::string> files;
  for(const char* name : {"nefertiti.off", "cat_head.obj", "cube_quad.off", "head_3_borders.off"}) files.push_back(data_file(name));
  if(shared_meshes_available())
    for(const char* name : {"face.obj", "mannequin-devil.off", "kitten.obj"}) files.push_back(shared_file(name));
  for(const std::string& file : files) {
    Mesh ours, cgal;
    BOOST_REQUIRE(MP::IO::read_mesh(file, ours));
    std::vector<Point_3> points;
    std::vector<std::vector<std::size_t>> polygons;
    BOOST_REQUIRE(CGAL::IO::read_polygon_soup(file, points, polygons));
    CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, polygons, cgal);
    BOOST_REQUIRE_EQUAL(ours.number_of_halfedges(), cgal.number_of_halfedges());
    std::size_t differences = 0;
    for(auto h : cgal.halfedges())
      differences += ours.target(h) != cgal.target(h) || ours.next(h) != cgal.next(h) || ours.face(h) != cgal.face(h);
    for(auto v : cgal.vertices()) differences += ours.halfedge(v) != cgal.halfedge(v) || ours.point(v) != cgal.point(v);
    for(auto f : cgal.faces()) differences += ours.halfedge(f) != cgal.halfedge(f);
    BOOST_TEST(differences == 0u, file);
  }
}

BOOST_AUTO_TEST_CASE(shared_meshes_read_as_cgal_reads_them,
                     *boost::unit_test::precondition([](boost::unit_test::test_unit_id) { return shared_meshes_available(); }))
{
  for(const char* name : {"kitten.obj", "camelhead.off", "face.obj", "lion.off", "three_peaks.off"})
    BOOST_TEST_CONTEXT(name) { BOOST_TEST(same_soup(read_by_us(shared_file(name)), read_by_cgal(shared_file(name)))); }
}

BOOST_AUTO_TEST_CASE(ply_and_stl_written_by_cgal_read_as_cgal_reads_them)
{
  Mesh nefertiti;
  BOOST_REQUIRE(MP::IO::read_mesh(data_file("nefertiti.off"), nefertiti));
  for(bool binary : {false, true}) {
    const std::string ply = output_file(binary ? "cgal_binary.ply" : "cgal_ascii.ply");
    const std::string stl = output_file(binary ? "cgal_binary.stl" : "cgal_ascii.stl");
    BOOST_REQUIRE(CGAL::IO::write_PLY(ply, nefertiti, CGAL::parameters::use_binary_mode(binary).stream_precision(17)));
    BOOST_REQUIRE(CGAL::IO::write_STL(stl, nefertiti, CGAL::parameters::use_binary_mode(binary).stream_precision(17)));
    BOOST_TEST(same_soup(read_by_us(ply), read_by_cgal(ply)), ply);
    BOOST_TEST(same_soup(read_by_us(stl), read_by_cgal(stl)), stl);
    BOOST_TEST(read_by_us(stl).faces.size() == num_faces(nefertiti));
  }
}

BOOST_AUTO_TEST_CASE(every_layout_of_every_format_reads_the_same_mesh)
{
  for(const Soup& s : {grid_disk(5), tetrahedron(), quad_cube()}) {
    const bool triangles = s.faces.front().size() == 3;
    std::vector<std::pair<std::string, std::string>> files = {
      {"a.off", off_text(s)}, {"b.off", off_text(s, "NOFF")}, {"c.off", off_text(s, "STCNOFF")},
      {"ascii.ply", ply_ascii(s)}};
    for(int style = 0; style < 5; ++style) files.push_back({"s" + std::to_string(style) + ".obj", obj_text(s, style)});
    int i = 0;
    for(bool big : {false, true})
      for(bool dbl : {false, true})
        for(int count : {1, 2, 4})
          files.push_back({"binary" + std::to_string(i++) + ".ply",
                           ply_binary(s, Ply_layout{big, dbl, count, count == 2 ? 2 : 4, count != 1})});
    if(triangles) {
      files.push_back({"ascii.stl", stl_ascii(s)});
      files.push_back({"binary.stl", stl_binary(s)});
      files.push_back({"solid_binary.stl", stl_binary(s, "solid but binary")}); // some writers start binary files so
    }
    for(const auto& [name, bytes] : files)
      BOOST_TEST_CONTEXT(name << " of " << s.points.size() << " vertices")
      {
        const Soup ours = read_by_us(file_with(name, bytes));
        if(name.find("stl") != std::string::npos) { // the vertices in the order they first appear
          BOOST_TEST(same_soup(ours, read_by_cgal(output_file(name))));
          BOOST_TEST((ours.points.size() == s.points.size() && ours.faces.size() == s.faces.size()));
        } else
          BOOST_TEST(same_soup(ours, s));
        const bool cgal_reads_it = name.find("binary") == std::string::npos || name == "binary0.ply"; // PLY: int indices only
        if(cgal_reads_it && name.find("stl") == std::string::npos)
          BOOST_TEST(same_soup(read_by_cgal(output_file(name)), s));
      }
  }
}

BOOST_AUTO_TEST_CASE(off_variants_are_read)
{
  const Soup t = tetrahedron();
  const std::string faces = "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";
  // counts on the header line, no edge count, CRLF line ends, comments at the ends of lines
  BOOST_TEST(same_soup(read_by_us(file_with("v1.off", "OFF 4 4 6\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n" + faces)), t));
  BOOST_TEST(same_soup(read_by_us(file_with("v2.off", "OFF\n4 4\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n" + faces)), t));
  BOOST_TEST(same_soup(read_by_us(file_with("v3.off", "OFF\r\n4 4 0\r\n0 0 0\r\n1 0 0\r\n0 1 0\r\n0 0 1\r\n3 0 2 1\r\n"
                                                      "3 0 1 3\r\n3 0 3 2\r\n3 1 2 3")), t));
  BOOST_TEST(same_soup(read_by_us(file_with("v4.off", "# a\n\nOFF # b\n4 4 0\n0 0 0 # c\n# d\n\n+1 0 0\n0 1.0 0\n0 0 1e0\n"
                                                      "3 0 2 1 255 0 0\n3 0 1 3\n3 0 3 2\n3 1 2 3\n")), t));
  // homogeneous coordinates, colours after the vertices
  BOOST_TEST(same_soup(read_by_us(file_with("v5.off", "4OFF\n4 4 0\n0 0 0 2\n2 0 0 2\n0 4 0 4\n0 0 .5 .5\n" + faces)), t));
  BOOST_TEST(same_soup(read_by_us(file_with("v6.off", "COFF\n4 4 0\n0 0 0 1 0 0 1\n1 0 0 1 0 0 1\n0 1 0 1 0 0 1\n"
                                                      "0 0 1 1 0 0 1\n" + faces)), t));
  // an edge count of 2^30 (CGAL's header parser overflows on twice it) is ignored
  BOOST_TEST(same_soup(read_by_us(file_with("v7.off", "OFF\n4 4 1073741824\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n" + faces)), t));
}

BOOST_AUTO_TEST_CASE(obj_negative_indices_count_from_the_last_vertex)
{
  // the second face names its vertices relative to the fourth vertex, before the fifth is read
  const std::string obj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1 2 3\nf -3 -1 -2\nv 2 2 2\n";
  const Soup s = read_by_us(file_with("negative.obj", obj));
  BOOST_TEST(s.points.size() == 5);
  BOOST_TEST((s.faces == std::vector<std::vector<std::size_t>>{{0, 1, 2}, {1, 3, 2}}));
}

// Every refusal: its status, and the line (or byte) where the file is wrong in its message.
BOOST_AUTO_TEST_CASE(bad_files_get_a_status_and_the_line)
{
  struct Case
  {
    std::string name, bytes;
    MP::Status status;
    std::string where;
  };
  const std::string tet_v = "0 0 0\n1 0 0\n0 1 0\n0 0 1\n";
  const std::string tet_f = "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";
  const auto U = MP::Status::Unreadable_input;
  const std::string binary_ply_tet = ply_binary(tetrahedron(), Ply_layout{});
  const std::vector<Case> cases = {
    // OFF
    {"not_off.off", "PLY\n4 4 0\n", U, "line 1"},
    {"binary.off", "OFF BINARY\n", U, "line 1"},
    {"skel.off", "SKEL\n1 0\n0 0 0\n", U, "line 1"},
    {"no_counts.off", "OFF\nfour 4 0\n", U, "line 2"},
    {"two_coordinates.off", "OFF\n4 4 0\n0 0 0\n1 0\n0 1 0\n0 0 1\n" + tet_f, U, "line 4"},
    {"not_a_number.off", "OFF\n4 4 0\n0 0 0\n1 0 0\n0 x1 0\n0 0 1\n" + tet_f, U, "line 5"},
    {"bad_index.off", "OFF\n4 4 0\n" + tet_v + "3 0 2 1\n3 0 1 4\n3 0 3 2\n3 1 2 3\n", U, "line 8"},
    {"negative_index.off", "OFF\n4 4 0\n" + tet_v + "3 0 2 1\n3 0 -1 3\n3 0 3 2\n3 1 2 3\n", U, "line 8"},
    {"short_face_line.off", "OFF\n4 4 0\n" + tet_v + "3 0 2 1\n3 0 1\n3 0 3 2\n3 1 2 3\n", U, "line 8"},
    {"two_vertex_face.off", "OFF\n4 4 0\n" + tet_v + "3 0 2 1\n2 0 1\n3 0 3 2\n3 1 2 3\n", U, "line 8"},
    {"repeated_vertex.off", "OFF\n4 4 0\n" + tet_v + "3 0 2 1\n3 0 1 1\n3 0 3 2\n3 1 2 3\n", MP::Status::Degenerate_face, "line 8"},
    {"truncated_vertices.off", "OFF\n4 4 0\n0 0 0\n1 0 0\n", U, "line 5"},
    {"truncated_faces.off", "OFF\n4 4 0\n" + tet_v + "3 0 2 1\n", U, "line 8"},
    {"nan.off", "OFF\n4 4 0\n0 0 0\n1 0 nan\n0 1 0\n0 0 1\n" + tet_f, MP::Status::Non_finite_coordinates, "line 4"},
    {"inf.off", "OFF\n4 4 0\n0 0 0\n1 0 0\n-inf 1 0\n0 0 1\n" + tet_f, MP::Status::Non_finite_coordinates, "line 5"},
    {"overflow.off", "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1e999\n" + tet_f, MP::Status::Non_finite_coordinates, "line 6"},
    {"homogeneous_zero.off", "4OFF\n4 4 0\n0 0 0 1\n1 0 0 0\n0 1 0 1\n0 0 1 1\n" + tet_f, MP::Status::Non_finite_coordinates, "line 4"},
    {"no_face.off", "OFF\n4 0 0\n" + tet_v, MP::Status::Empty_mesh, ""},
    // the topology: two faces on one side of an edge, a misoriented face, a pinched vertex
    {"non_manifold_edge.off", "OFF\n5 3 0\n0 0 0\n1 0 0\n0 1 0\n0 -1 0\n0 0 1\n3 0 1 2\n3 1 0 3\n3 0 1 4\n",
     MP::Status::Non_manifold_edge, "line 8, line 9, line 10"},
    {"misoriented.off", "OFF\n4 2 0\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n3 0 1 2\n3 1 2 3\n", MP::Status::Not_oriented,
     "line 7 and line 8"},
    {"pinched.off", "OFF\n5 2 0\n0 0 0\n1 0 0\n1 1 0\n-1 0 0\n-1 -1 0\n3 0 1 2\n3 0 3 4\n",
     MP::Status::Non_manifold_vertex, "line 8 and line 9"},
    // OBJ
    {"bad_corner.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3/\n", U, "line 4"},
    {"zero_index.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n", U, "line 4"},
    {"negative_too_far.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -1 -2 -4\n", U, "line 4"},
    {"index_past_the_end.obj", "v 0 0 0\nv 1 0 0\n\nf 1 2 3\nv 0 1 0\n\nf 1 2 4\n", U, "line 7"},
    {"short_vertex.obj", "v 0 0 0\nv 1 0\nv 0 1 0\nf 1 2 3\n", U, "line 2"},
    {"nan.obj", "v 0 0 0\nv 1 0 0\nv NaN 1 0\nf 1 2 3\n", MP::Status::Non_finite_coordinates, "line 3"},
    {"no_face.obj", "v 0 0 0\n", MP::Status::Empty_mesh, ""},
    // PLY: the 49 bytes that crash CGAL 5.5.1's PLY_reader::init, then other headers and bodies
    {"property_first.ply", "ply\nformat ascii 1.0\nproperty float x\nend_header\n", U, "line 3"},
    {"not_ply.ply", "plyx\n", U, "line 1"},
    {"no_format.ply", "ply\nelement vertex 0\nend_header\n", U, "line 3"},
    {"bad_format.ply", "ply\nformat binary 1.0\nend_header\n", U, "line 2"},
    {"bad_type.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float128 x\nend_header\n", U, "line 4"},
    {"no_end_header.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n", U, "line 5"},
    {"no_xyz.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nend_header\n0 0\n", U, "line 3"},
    {"float_indices.ply", "ply\nformat ascii 1.0\nelement face 1\nproperty list uchar float vertex_indices\nend_header\n3 0 1 2\n",
     U, "line 3"},
    {"ascii_truncated.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                            "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1\n", U, "line 14"},
    {"ascii_nan.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                      "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 inf 0\n0 1 0\n3 0 1 2\n",
     MP::Status::Non_finite_coordinates, "line 11"},
    {"ascii_negative_index.ply", "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                                 "element face 1\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 -1 2\n",
     U, "line 13"},
    {"binary_truncated.ply", binary_ply_tet.substr(0, binary_ply_tet.find("end_header\n") + 11 + 60), U, "byte"},
    // STL
    {"four_corners.stl", "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nvertex 1 1 0\n"
                         "endloop\nendfacet\nendsolid t\n", U, "line 7"},
    {"no_endsolid.stl", "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\n",
     U, "line 9"},
    {"ascii_inf.stl", "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 inf\nendloop\nendfacet\n"
                      "endsolid t\n", MP::Status::Non_finite_coordinates, "line 6"},
    {"short_binary.stl", std::string(40, 'x'), U, "84 at least"},
    {"empty.stl", "", MP::Status::Empty_mesh, ""},
    // other files
    {"gocad.ts", "GOCAD TSurf 1\n", U, "GOCAD"},
    {"mesh.vtp", "<VTKFile/>", U, "unknown file extension"},
    {"no_extension", "OFF\n", U, "unknown file extension"},
  };
  for(const Case& c : cases) {
    const MP::Result r = read(file_with(c.name, c.bytes));
    BOOST_TEST_CONTEXT(c.name << ": " << r.message())
    {
      BOOST_TEST(r.status() == c.status);
      BOOST_TEST(r.message().find(c.where) != std::string::npos);
      BOOST_TEST(r.message().find(c.name) != std::string::npos);
    }
  }
  BOOST_TEST(read(output_file("does_not_exist.off")).status() == U);
  BOOST_TEST(read(MP_TEST_OUTPUT_DIR + std::string("/io_read/")).status() == U); // a directory
  std::filesystem::create_directories(output_file("folder.off"));
  BOOST_TEST(read(output_file("folder.off")).message().find("directory") != std::string::npos);
  // binary faces name their byte offset
  std::string binary_stl = stl_binary(tetrahedron());
  binary_stl.replace(84 + 50 * 2 + 12, 4, "\x00\x00\xc0\x7f", 4); // a NaN in the third triangle
  const MP::Result nan_stl = read(file_with("binary_nan.stl", binary_stl));
  BOOST_TEST(nan_stl.status() == MP::Status::Non_finite_coordinates);
  BOOST_TEST(nan_stl.message().find("face 2 (byte 184)") != std::string::npos, nan_stl.message());
  std::string binary_ply = ply_binary(tetrahedron(), Ply_layout{});
  const std::size_t body = binary_ply.find("end_header\n") + 11;
  binary_ply[body + 4 * 14 + 22 + 1 + 4] = 7; // the second index of the second face: 1 -> 7
  const MP::Result bad_index = read(file_with("binary_bad_index.ply", binary_ply));
  BOOST_TEST(bad_index.status() == MP::Status::Unreadable_input);
  BOOST_TEST(bad_index.message().find("face 1 (byte") != std::string::npos, bad_index.message());
}

// The counts of a header are checked against the size of the file before anything is allocated:
// only what the file can hold is reserved, and the parse of a larger count stops where the file
// ends, with its line (or byte).
BOOST_AUTO_TEST_CASE(counts_the_file_cannot_hold_are_refused)
{
  // 18 bytes that ask CGAL's reader for 48 GB
  BOOST_TEST(std::string("OFF\n2000000000 1 0").size() == 18);
  const MP::Result off = read(file_with("bomb.off", "OFF\n2000000000 1 0"));
  BOOST_TEST(off.status() == MP::Status::Unreadable_input);
  BOOST_TEST(off.message().find("line 2: the file ends after 0 of its 2000000000 vertices") != std::string::npos, off.message());
  // one face of degree 500,000,000 in 50 bytes
  const MP::Result degree = read(file_with("huge_face.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n500000000 0 1 2\n"));
  BOOST_TEST(degree.status() == MP::Status::Unreadable_input);
  BOOST_TEST(degree.message().find("line 6: the face announces 500000000 vertices") != std::string::npos, degree.message());
  BOOST_TEST(read(file_with("huge_counts.off", "OFF\n18446744073709551615 18446744073709551615 0\n")).status() ==
             MP::Status::Unreadable_input);
  BOOST_TEST(read(file_with("too_large_count.off", "OFF\n18446744073709551616 1 0\n")).status() == MP::Status::Unreadable_input);
  // binary PLY: element counts, a list length
  for(const std::string& header :
      {std::string("element vertex 4000000000\nproperty float x\nproperty float y\nproperty float z\n"),
       std::string("element vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
                   "element face 18446744073709551615\nproperty list uint int vertex_indices\n")}) {
    std::string ply = "ply\nformat binary_little_endian 1.0\n" + header + "end_header\n";
    ply.append(36, '\0');
    const MP::Result r = read(file_with("bomb.ply", ply));
    BOOST_TEST(r.status() == MP::Status::Unreadable_input);
    BOOST_TEST(r.message().find("the file ends in the element") != std::string::npos, r.message());
  }
  // an element without properties takes no byte: however many, nothing is read
  const MP::Result nothing =
    read(file_with("nothing.ply", "ply\nformat binary_little_endian 1.0\nelement nothing 18446744073709551615\nend_header\n"));
  BOOST_TEST(nothing.status() == MP::Status::Empty_mesh);
  std::string list = ply_binary(tetrahedron(), Ply_layout{false, false, 4, 4, false});
  list.replace(list.find("end_header\n") + 11 + 4 * 14, 4, "\xff\xff\xff\x7f", 4); // a list of 2^31 - 1 indices
  const MP::Result long_list = read(file_with("long_list.ply", list));
  BOOST_TEST(long_list.message().find("runs past the end of the file") != std::string::npos, long_list.message());
  // binary STL: the triangle count
  std::string stl = stl_binary(tetrahedron());
  stl.replace(80, 4, "\xff\xff\xff\xff", 4);
  const MP::Result r = read(file_with("bomb.stl", stl));
  BOOST_TEST(r.status() == MP::Status::Unreadable_input);
  BOOST_TEST(r.message().find("announces 4294967295 triangles") != std::string::npos, r.message());
}

// One face of 60,000 vertices whose last is its first: refused (the check sorts the face).
BOOST_AUTO_TEST_CASE(repeated_vertex_of_a_huge_face_is_refused)
{
  const std::size_t n = 60000;
  const std::string off = huge_face_off(n);
  const MP::Result r = read(file_with("huge_face_repeated.off", off));
  BOOST_TEST(r.status() == MP::Status::Degenerate_face);
  BOOST_TEST(r.message().find("line " + std::to_string(n + 3)) != std::string::npos, r.message());
}

// Not enough memory is a status, not an exception: with the address space limited to what the
// test uses plus twice the file, the reader's allocation of the points fails. Earlier cases may
// leave free memory inside the heap, which the limit does not count: the file is made large
// enough that its points cannot fit in it.
BOOST_AUTO_TEST_CASE(out_of_memory_is_unreadable_input)
{
  malloc_trim(0);
  const std::size_t free_in_heap = mallinfo2().fordblks;
  // points take 24 bytes a vertex and the file 6; with 12 allowed, 18 must come from the heap
  const std::size_t n = std::max<std::size_t>(1000000, free_in_heap / 8);
  std::string off = "OFF\n" + std::to_string(n) + " 0 0\n";
  off.reserve(off.size() + 6 * n);
  for(std::size_t i = 0; i < n; ++i) off += "0 0 0\n";
  const std::string path = file_with("memory.off", off);
  std::ifstream statm("/proc/self/statm");
  std::size_t pages = 0;
  statm >> pages;
  rlimit old{};
  BOOST_REQUIRE(getrlimit(RLIMIT_AS, &old) == 0);
  const rlim_t in_use = rlim_t(pages) * rlim_t(sysconf(_SC_PAGESIZE));
  rlimit tight = old;
  tight.rlim_cur = in_use + 2 * off.size();
  if(old.rlim_cur != RLIM_INFINITY && old.rlim_cur < tight.rlim_cur) return; // already tighter: nothing to show
  Mesh m;
  BOOST_REQUIRE(setrlimit(RLIMIT_AS, &tight) == 0);
  const MP::Outcome r = MP::IO::read_mesh(path, m);
  setrlimit(RLIMIT_AS, &old);
  BOOST_TEST(r.status() == MP::Status::Unreadable_input);
  BOOST_TEST(r.message().find("not enough memory") != std::string::npos, r.message());
  BOOST_TEST(m.is_empty());
}

BOOST_AUTO_TEST_CASE(a_polyhedron_reads_the_same_mesh)
{
  using Polyhedron = CGAL::Polyhedron_3<Kernel>;
  Polyhedron p;
  BOOST_REQUIRE(MP::IO::read_mesh(data_file("head_3_borders.off"), p));
  BOOST_TEST(CGAL::is_valid_polygon_mesh(p));
  BOOST_TEST(same_soup(soup_of(p), read_by_cgal(data_file("head_3_borders.off"))));
  BOOST_TEST(MP::IO::read_mesh(data_file("moebius.off"), p).status() == MP::Status::Not_oriented);
  BOOST_TEST(CGAL::is_empty(p));
}

BOOST_AUTO_TEST_CASE(obj_with_uv_reads_back_what_was_written_exactly)
{
  Mesh m;
  BOOST_REQUIRE(MP::IO::read_mesh(data_file("nefertiti.off"), m));
  // uv with every bit significant, and a seam: the corners of one face get their own uv
  auto uv = m.add_property_map<Mesh::Halfedge_index, Point_2>("h:uv").first;
  const auto seam_face = *m.faces().begin();
  for(auto h : m.halfedges()) {
    if(m.is_border(h)) continue;
    const Point_3& p = m.point(m.target(h));
    uv[h] = m.face(h) == seam_face ? Point_2(p.x() / 3 + 7, -p.y() / 7) : Point_2(p.x() / 3, p.y() * 0.1 + 1e-300);
  }
  const std::string path = output_file("round_trip.obj");
  BOOST_REQUIRE(MP::IO::write_obj_with_uv(path, m, uv, m.points(), "m.mtl"));
  Mesh back;
  auto back_uv = back.add_property_map<Mesh::Halfedge_index, Point_2>("h:uv").first;
  const MP::Outcome r = MP::IO::read_obj_with_uv(path, back, back_uv);
  BOOST_TEST_REQUIRE(bool(r), r.message());
  BOOST_TEST(same_soup(soup_of(back), soup_of(m)));
  // faces, vertices and halfedge(f) come in the same order: compare corner by corner
  auto f2 = back.faces().begin();
  for(auto f : m.faces()) {
    auto h2 = back.halfedge(*f2++);
    for(auto h : CGAL::halfedges_around_face(m.halfedge(f), m)) {
      BOOST_TEST(back_uv[h2] == uv[h]);
      h2 = back.next(h2);
    }
  }
  // the texture coordinates are required, and checked
  const std::string obj = "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\n";
  const std::vector<std::pair<std::string, std::string>> bad = {{obj + "f 1/1 2/2 3\n", "line 6"},
                                                                {obj + "f 1/1 2/2 3/3\n", "line 6"},
                                                                {obj + "vt 0 nan\nf 1/1 2/2 3/3\n", "line 6"},
                                                                {obj + "vt 0\nf 1/1 2/2 3/3\n", "line 6"}};
  for(const auto& [text, where] : bad) {
    Mesh e;
    auto e_uv = e.add_property_map<Mesh::Halfedge_index, Point_2>("h:uv").first;
    const MP::Outcome b = MP::IO::read_obj_with_uv(file_with("bad_uv.obj", text), e, e_uv);
    BOOST_TEST(!b);
    BOOST_TEST(b.message().find(where) != std::string::npos, b.message());
    BOOST_TEST(e.is_empty());
  }
  Mesh off_mesh;
  auto off_uv = off_mesh.add_property_map<Mesh::Halfedge_index, Point_2>("h:uv").first;
  BOOST_TEST(MP::IO::read_obj_with_uv(data_file("nefertiti.off"), off_mesh, off_uv).status() == MP::Status::Unreadable_input);
}

BOOST_AUTO_TEST_CASE(obj_writer_reports_a_failed_write,
                     *boost::unit_test::precondition([](boost::unit_test::test_unit_id) {
                       return std::filesystem::exists("/dev/full");
                     }))
{
  Mesh m;
  BOOST_REQUIRE(MP::IO::read_mesh(data_file("nefertiti.off"), m));
  auto uv = m.add_property_map<Mesh::Vertex_index, Point_2>("v:uv").first;
  BOOST_TEST(!MP::IO::write_obj_with_uv("/dev/full", m, uv, m.points()));
  BOOST_TEST(!MP::IO::write_obj_with_uv(output_file("no_such_folder/x.obj"), m, uv, m.points()));
  BOOST_TEST(MP::IO::write_obj_with_uv(output_file("fine.obj"), m, uv, m.points()));
}

// --- read_and_repair_mesh()

// The checks every repaired mesh passes: a valid mesh of triangles (CGAL's own check), each
// vertex at the point of the file it says it is.
void check_repaired(const Mesh& m, const MP::IO::Mesh_repair_report& r, const std::string& name)
{
  BOOST_TEST(CGAL::is_valid_polygon_mesh(m), name);
  BOOST_TEST(CGAL::is_triangle_mesh(m), name);
  BOOST_TEST_REQUIRE(r.file_vertex.size() == m.number_of_vertices(), name);
  std::size_t misplaced = 0;
  for(auto v : m.vertices()) {
    const std::size_t i = r.file_vertex[std::size_t(v)];
    const Point_3& p = m.point(v);
    misplaced += i >= r.file_points.size() || r.file_points[i] != std::array<double, 3>{p.x(), p.y(), p.z()};
  }
  BOOST_TEST(misplaced == 0u, name);
}

BOOST_AUTO_TEST_CASE(repair_reads_a_valid_file_as_read_mesh_does)
{
  for(const char* name : {"eight.off", "cow.off", "cat_head.obj"}) {
    Mesh read, repaired;
    BOOST_TEST_REQUIRE(bool(MP::IO::read_mesh(data_file(name), read)), name);
    MP::IO::Mesh_repair_report r;
    const MP::Outcome o = MP::IO::read_and_repair_mesh(data_file(name), repaired, r);
    BOOST_TEST_REQUIRE(bool(o), o.message());
    BOOST_TEST(same_soup(soup_of(read), soup_of(repaired)), name);
    BOOST_TEST(!r.changed(), name << ": " << r.summary());
    BOOST_TEST(r.summary() == "nothing to repair");
    std::size_t moved = 0;
    for(std::size_t i = 0; i < r.file_vertex.size(); ++i) moved += r.file_vertex[i] != i;
    BOOST_TEST(moved == 0u, name);
    check_repaired(repaired, r, name);
  }
}

BOOST_AUTO_TEST_CASE(repair_makes_a_mesh_of_the_broken_files_of_data)
{
  struct Broken
  {
    const char* name;
    MP::Status refused_as;
  };
  for(const Broken b : {Broken{"cubes.off", MP::Status::Non_manifold_edge},
                        Broken{"triple_vierbein.obj", MP::Status::Non_manifold_edge},
                        Broken{"hourglass_ico.obj", MP::Status::Non_manifold_vertex},
                        Broken{"moebius.off", MP::Status::Not_oriented},
                        Broken{"blobby-shuffled.off", MP::Status::Not_oriented}}) {
    Mesh m;
    BOOST_TEST(MP::IO::read_mesh(data_file(b.name), m).status() == b.refused_as, b.name);
    MP::IO::Mesh_repair_report r;
    const MP::Outcome o = MP::IO::read_and_repair_mesh(data_file(b.name), m, r);
    BOOST_TEST_REQUIRE(bool(o), b.name << ": " << o.message());
    BOOST_TEST(r.changed(), b.name);
    check_repaired(m, r, b.name);
    BOOST_TEST_MESSAGE(b.name << ": " << r.summary());
    if(b.refused_as == MP::Status::Not_oriented && std::string(b.name) != "moebius.off")
      BOOST_TEST(r.reversed_faces > 0u, b.name); // orientable: reversing faces is enough
    else
      BOOST_TEST(r.duplicated_vertices > 0u, b.name); // split where non-manifold, or cut
  }
  // the hourglass is two spheres glued at one vertex: split, one vertex more, and nothing else
  Mesh hourglass;
  MP::IO::Mesh_repair_report r;
  BOOST_TEST_REQUIRE(bool(MP::IO::read_and_repair_mesh(data_file("hourglass_ico.obj"), hourglass, r)));
  BOOST_TEST(r.duplicated_vertices == 1u);
  BOOST_TEST(hourglass.number_of_vertices() == r.file_points.size() + 1);
  BOOST_TEST(r.merged_points + r.unused_points + r.removed_faces + r.reversed_faces == 0u);
}

BOOST_AUTO_TEST_CASE(repair_counts_what_it_changed_and_the_obj_keeps_the_file_order)
{
  // a square of two triangles, written twice (a repeated face), with a copy of point 0 (5), an
  // unused point (4), a face of the copy that reverses the first (0 1 2 against 5 2 1 would be a
  // repeat once merged: removed), and a face with a point twice
  const std::string file = file_with("to_repair.off", "OFF\n6 5 0\n"
                                                       "0 0 0\n1 0 0\n1 1 0\n0 1 0\n9 9 9\n0 0 0\n"
                                                       "3 0 1 2\n3 0 2 3\n3 0 2 3\n3 5 1 2\n3 1 1 2\n");
  Mesh m;
  MP::IO::Mesh_repair_report r;
  const MP::Outcome o = MP::IO::read_and_repair_mesh(file, m, r);
  BOOST_TEST_REQUIRE(bool(o), o.message());
  BOOST_TEST(r.merged_points == 1u);
  BOOST_TEST(r.unused_points == 1u);
  BOOST_TEST(r.removed_faces == 3u); // the repeated face, the repeat through the copy, the degenerate
  BOOST_TEST(m.number_of_faces() == 2u);
  BOOST_TEST(m.number_of_vertices() == 4u);
  BOOST_TEST(r.file_points.size() == 6u);
  check_repaired(m, r, "to_repair.off");
  BOOST_TEST(r.summary() == "merged 1 point, left out 1 unused point, removed 3 faces");

  // the OBJ of the repaired mesh has the file's six points as its v lines, in order, and its faces
  // name them: here the square's corners, 1 to 4
  auto uv = m.add_property_map<Mesh::Vertex_index, Point_2>("v:uv", Point_2(0, 0)).first;
  for(auto v : m.vertices()) put(uv, v, Point_2(m.point(v).x(), m.point(v).y()));
  const std::string obj = output_file("repaired.obj");
  BOOST_TEST_REQUIRE(MP::IO::write_obj_with_uv(obj, m, uv, r));
  const Obj_lines lines = read_obj_lines(obj);
  BOOST_TEST((lines.v == r.file_points));
  BOOST_TEST(lines.f_vertices.size() == 2u);
  for(const auto& f : lines.f_vertices)
    for(const std::size_t i : f) BOOST_TEST((i >= 1 && i <= 4), i);
  // a report of another mesh is refused, and nothing is written
  MP::IO::Mesh_repair_report other = r;
  other.file_vertex.pop_back();
  BOOST_TEST(!MP::IO::write_obj_with_uv(output_file("refused.obj"), m, uv, other));
  BOOST_TEST(!std::filesystem::exists(output_file("refused.obj")));
}

BOOST_AUTO_TEST_CASE(repair_gives_the_statuses_of_read_mesh_to_unreadable_files)
{
  Mesh m;
  MP::IO::Mesh_repair_report r;
  BOOST_TEST(MP::IO::read_and_repair_mesh(data_file("no_such_file.off"), m, r).status() == MP::Status::Unreadable_input);
  BOOST_TEST(MP::IO::read_and_repair_mesh(file_with("nan.off", "OFF\n3 1 0\n0 0 0\n1 0 nan\n0 1 0\n3 0 1 2\n"), m, r)
               .status() == MP::Status::Non_finite_coordinates);
  // nothing is left of a file of degenerate faces
  BOOST_TEST(MP::IO::read_and_repair_mesh(file_with("flat.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 1\n"), m, r)
               .status() == MP::Status::Empty_mesh);
  BOOST_TEST(m.number_of_faces() == 0u);
}

BOOST_AUTO_TEST_SUITE_END()
