// The whole process with CGAL 5.5.1's Surface_mesh_parameterization, as a user of CGAL alone
// writes it, for whole_process.sh: read the mesh with CGAL's reader, parameterize it with SMP's
// defaults (the longest border, a circle for Tutte and mean value, two pins for LSCM), write an
// OBJ with v, vt and f v/vt lines (17 digits, an ofstream), and print the time of each phase.
//
//   cgal_smp_unwrap tutte|mvc|lscm MESH OUT.obj
//   cgal_smp_unwrap --loop-subdivide N MESH OUT.off     (makes the benchmark's large disk)
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Subdivision_method_3/subdivision_methods_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_parameterization/Barycentric_mapping_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/LSCM_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/Mean_value_coordinates_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/parameterize.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <chrono>
#include <fstream>
#include <iostream>
#include <string>

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
namespace SMP = CGAL::Surface_mesh_parameterization;

namespace {

double now_ms() { return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

template <typename Parameterizer>
SMP::Error_code run(Mesh& mesh, Mesh::Property_map<Mesh::Vertex_index, Kernel::Point_2> uv)
{
  const auto border = CGAL::Polygon_mesh_processing::longest_border(mesh).first;
  Parameterizer parameterizer;
  return SMP::parameterize(mesh, parameterizer, border, uv);
}

} // namespace

int main(int argc, char** argv)
{
  if(argc != 4 && argc != 5) {
    std::cerr << "usage: cgal_smp_unwrap tutte|mvc|lscm MESH OUT.obj\n"
                 "       cgal_smp_unwrap --loop-subdivide N MESH OUT.off\n";
    return 1;
  }
  Mesh mesh;
  const std::string method = argv[1];
  if(method == "--loop-subdivide") {
    if(argc != 5 || !CGAL::IO::read_polygon_mesh(argv[3], mesh)) return 2;
    CGAL::Subdivision_method_3::Loop_subdivision(mesh, CGAL::parameters::number_of_iterations(std::stoi(argv[2])));
    return CGAL::IO::write_polygon_mesh(argv[4], mesh, CGAL::parameters::stream_precision(17)) ? 0 : 6;
  }
  const double t0 = now_ms();
  if(!CGAL::IO::read_polygon_mesh(argv[2], mesh)) return 2;
  const double t1 = now_ms();
  auto uv = mesh.add_property_map<Mesh::Vertex_index, Kernel::Point_2>("v:uv").first;
  SMP::Error_code err = SMP::ERROR_WRONG_PARAMETER;
  if(method == "tutte") err = run<SMP::Barycentric_mapping_parameterizer_3<Mesh>>(mesh, uv);
  else if(method == "mvc") err = run<SMP::Mean_value_coordinates_parameterizer_3<Mesh>>(mesh, uv);
  else if(method == "lscm") err = run<SMP::LSCM_parameterizer_3<Mesh>>(mesh, uv);
  if(err != SMP::OK) {
    std::cerr << SMP::get_error_message(err) << "\n";
    return 4;
  }
  const double t2 = now_ms();
  std::ofstream out(argv[3]);
  out.precision(17);
  for(auto v : mesh.vertices()) out << "v " << mesh.point(v) << '\n';
  for(auto v : mesh.vertices()) out << "vt " << uv[v] << '\n';
  for(auto f : mesh.faces()) {
    out << 'f';
    for(auto h : CGAL::halfedges_around_face(mesh.halfedge(f), mesh))
      out << ' ' << std::size_t(mesh.target(h)) + 1 << '/' << std::size_t(mesh.target(h)) + 1;
    out << '\n';
  }
  out.close();
  const double t3 = now_ms();
  if(!out) return 6;
  std::cout << "read " << t1 - t0 << " ms, parameterize " << t2 - t1 << " ms, write " << t3 - t2 << " ms\n";
  return 0;
}
