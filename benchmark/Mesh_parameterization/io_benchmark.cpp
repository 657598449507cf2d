// The package's mesh readers and OBJ writer against CGAL 5.5.1's.
//
//   io_benchmark [MESH [REPS]]     default: kitten.obj of the shared meshes, 7 repetitions
//
// From MESH it writes the same mesh as OFF, OBJ, ASCII and binary PLY, ASCII and binary STL
// (numbers in their shortest round-trip form, as the package's writers write them) and times, in
// alternated runs (best of REPS):
//   - read_mesh() into a Surface_mesh, and its phases (file, parse, soup check, mesh build);
//   - CGAL's read_polygon_soup() (what CGAL's read_polygon_mesh() parses with), and CGAL's
//     whole path that read_mesh() used before (read_polygon_soup, is_polygon_soup_a_polygon_mesh,
//     polygon_soup_to_polygon_mesh);
//   - write_obj_with_uv() of the mesh with a uv map, and the iostream writer it replaced;
//   - read_mesh() of one face of 60,000 vertices with a repeated vertex (refused).
#include "../../test/Mesh_parameterization/fuzz/mesh_files.h"

#include <CGAL/Mesh_parameterization/IO/read_mesh.h>
#include <CGAL/Mesh_parameterization/IO/write_uv.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <string>
#include <vector>

namespace MP = CGAL::Mesh_parameterization;
namespace MPI = CGAL::Mesh_parameterization::IO::internal;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;

namespace {

double now_ms() { return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

double time_ms(const std::function<void()>& f)
{
  const double t = now_ms();
  f();
  return now_ms() - t;
}

// The OBJ writer before std::to_chars: an ofstream with 17 significant digits, one vector of
// (uv, index) per vertex.
bool iostream_write_obj(const std::string& filename, const Mesh& m, const Mesh::Property_map<Mesh::Vertex_index, Kernel::Point_2>& uv)
{
  std::ofstream out(filename);
  out.precision(17);
  std::vector<std::size_t> vt(m.number_of_vertices());
  std::size_t n = 0;
  for(auto v : m.vertices()) out << "v " << m.point(v).x() << ' ' << m.point(v).y() << ' ' << m.point(v).z() << '\n';
  for(auto v : m.vertices()) {
    out << "vt " << uv[v].x() << ' ' << uv[v].y() << '\n';
    vt[v] = ++n;
  }
  for(auto f : m.faces()) {
    out << 'f';
    for(auto h : CGAL::halfedges_around_face(m.halfedge(f), m)) out << ' ' << std::size_t(m.target(h)) + 1 << '/' << vt[m.target(h)];
    out << '\n';
  }
  return bool(out);
}

} // namespace

int main(int argc, char** argv)
{
  const std::string source = argc > 1 ? argv[1] : std::string(MP_SHARED_MESH_DIR) + "/kitten.obj";
  const int reps = argc > 2 ? std::max(1, std::stoi(argv[2])) : 7;
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "mp_io_benchmark";
  std::filesystem::create_directories(dir);

  Mesh mesh;
  if(MP::Result r = MP::IO::read_mesh(source, mesh); !r) {
    std::cerr << r.message() << "\n";
    return 1;
  }
  mp_test::Soup soup;
  for(auto v : mesh.vertices()) soup.points.push_back({mesh.point(v).x(), mesh.point(v).y(), mesh.point(v).z()});
  for(auto f : mesh.faces()) {
    soup.faces.emplace_back();
    for(auto h : CGAL::halfedges_around_face(mesh.halfedge(f), mesh)) soup.faces.back().push_back(std::size_t(mesh.target(h)));
  }
  std::cout << source << ": " << mesh.number_of_vertices() << " vertices, " << mesh.number_of_faces() << " faces; "
            << "best of " << reps << " alternated runs\n\n";

  const std::vector<std::pair<std::string, std::string>> files = {
    {"mesh.off", mp_test::off_text(soup)},
    {"mesh.obj", mp_test::obj_text(soup, 0)},
    {"mesh_ascii.ply", mp_test::ply_ascii(soup)},
    {"mesh_binary.ply", mp_test::ply_binary(soup, mp_test::Ply_layout{false, false, 1, 4, false})},
    {"mesh_ascii.stl", mp_test::stl_ascii(soup)},
    {"mesh_binary.stl", mp_test::stl_binary(soup)}};

  std::cout << "| file | MB | read_mesh() ms | MB/s | file + parse / check / build ms | CGAL read_polygon_soup ms | "
               "CGAL soup + check + build ms | speed-up (whole) |\n|---|---:|---:|---:|---|---:|---:|---:|\n";
  for(const auto& [name, bytes] : files) {
    const std::string path = (dir / name).string();
    mp_test::write_file(path, bytes);
    double ours = 1e30, parse = 1e30, check = 1e30, build = 1e30, cgal_soup = 1e30, cgal_whole = 1e30;
    bool ok = true;
    for(int rep = 0; rep < reps; ++rep) {
      ours = std::min(ours, time_ms([&] { Mesh m; ok = ok && bool(MP::IO::read_mesh(path, m)); }));
      MPI::Polygon_soup s;
      MPI::Soup_edges e;
      Mesh m;
      parse = std::min(parse, time_ms([&] { ok = ok && bool(MPI::read_polygon_soup(path, s)); }));
      check = std::min(check, time_ms([&] { ok = ok && bool(MPI::check_polygon_soup(path, s, e)); }));
      build = std::min(build, time_ms([&] { MPI::build_polygon_mesh(s, e, m); }));
      std::vector<Kernel::Point_3> points;
      std::vector<std::vector<std::size_t>> polygons;
      cgal_soup = std::min(cgal_soup, time_ms([&] { ok = ok && CGAL::IO::read_polygon_soup(path, points, polygons); }));
      cgal_whole = std::min(cgal_whole, time_ms([&] {
        std::vector<Kernel::Point_3> p;
        std::vector<std::vector<std::size_t>> f;
        Mesh c;
        ok = ok && CGAL::IO::read_polygon_soup(path, p, f) && CGAL::Polygon_mesh_processing::is_polygon_soup_a_polygon_mesh(f);
        CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(p, f, c);
      }));
    }
    const double mb = double(bytes.size()) / 1e6;
    std::printf("| %s | %.2f | %.1f | %.0f | %.1f / %.1f / %.1f | %.1f | %.1f | %.1f |%s\n", name.c_str(), mb, ours, mb / (ours / 1000),
                parse, check, build, cgal_soup, cgal_whole, cgal_whole / ours, ok ? "" : " READ FAILED");
  }

  // the OBJ writer
  auto uv = mesh.add_property_map<Mesh::Vertex_index, Kernel::Point_2>("v:uv").first;
  for(auto v : mesh.vertices()) uv[v] = Kernel::Point_2(mesh.point(v).x() / 3, mesh.point(v).y() / 7);
  const std::string out_ours = (dir / "written.obj").string(), out_old = (dir / "written_iostream.obj").string();
  double ours = 1e30, old = 1e30;
  for(int rep = 0; rep < reps; ++rep) {
    ours = std::min(ours, time_ms([&] { MP::IO::write_obj_with_uv(out_ours, mesh, uv, mesh.points()); }));
    old = std::min(old, time_ms([&] { iostream_write_obj(out_old, mesh, uv); }));
  }
  const double mb_ours = double(std::filesystem::file_size(out_ours)) / 1e6, mb_old = double(std::filesystem::file_size(out_old)) / 1e6;
  std::printf("\nwrite_obj_with_uv(): %.2f MB in %.1f ms, %.0f MB/s; the iostream writer (17 digits): %.2f MB in %.1f ms, %.0f MB/s\n",
              mb_ours, ours, mb_ours / (ours / 1000), mb_old, old, mb_old / (old / 1000));

  // one face of 60,000 vertices whose last is its first
  const std::size_t n = 60000;
  const std::string off = mp_test::huge_face_off(n);
  const std::string huge = (dir / "huge_face.off").string();
  mp_test::write_file(huge, off);
  double refused = 1e30;
  MP::Status status = MP::Status::Success;
  for(int rep = 0; rep < reps; ++rep) refused = std::min(refused, time_ms([&] { Mesh m; status = MP::IO::read_mesh(huge, m).status(); }));
  std::printf("one face of %zu vertices with a repeated vertex: %s in %.1f ms\n", n, std::string(MP::to_string(status)).c_str(), refused);
  return 0;
}
