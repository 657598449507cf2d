// bounded_distortion_charts() (Sorkine et al. 2002) on the shared meshes: for each bound, the
// wall-clock and the CPU time of the call (the CPU time says how much of the wall clock is the
// call's own work on a loaded machine), the chart count, the largest distortion of a face and
// the seam length.
//
//   bounded_distortion_benchmark [mesh folder] [mesh ...]
//
// Default meshes: kitten.obj, bunny.off, igea.off; bounds 1.2, 2 and 4.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Mesh_parameterization/IO/read_mesh.h>
#include <CGAL/Mesh_parameterization/segmentation/bounded_distortion_charts.h>

#include <cstdio>
#include <ctime>
#include <string>
#include <vector>

namespace MP = CGAL::Mesh_parameterization;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;

int main(int argc, char** argv)
{
  const std::string folder = argc > 1 ? argv[1] : std::string(MP_SHARED_MESH_DIR);
  std::vector<std::string> names;
  for(int i = 2; i < argc; ++i) names.push_back(argv[i]);
  if(names.empty()) names = {"kitten.obj", "bunny.off", "igea.off"};
  std::printf("| mesh | faces | bound | charts | largest distortion | seam length | wall s | CPU s |\n");
  std::printf("|---|---:|---:|---:|---:|---:|---:|---:|\n");
  int failures = 0;
  for(const std::string& name : names) {
    Mesh mesh;
    if(!MP::IO::read_mesh(folder + "/" + name, mesh)) {
      std::fprintf(stderr, "cannot read %s\n", name.c_str());
      ++failures;
      continue;
    }
    auto chart = mesh.add_property_map<Mesh::Face_index, std::size_t>("f:chart", 0).first;
    auto uv = mesh.add_property_map<Mesh::Halfedge_index, Kernel::Point_2>("h:uv").first;
    for(double bound : {1.2, 2.0, 4.0}) {
      const std::clock_t start = std::clock();
      const MP::Bounded_distortion_result r =
        MP::bounded_distortion_charts(mesh, chart, uv, MP::parameters::stretch_bound(bound));
      const double cpu = double(std::clock() - start) / CLOCKS_PER_SEC;
      if(!r) {
        std::fprintf(stderr, "%s: %s\n", name.c_str(), r.message().c_str());
        ++failures;
        continue;
      }
      std::printf("| %s | %zu | %.1f | %zu | %.4f | %.3f | %.2f | %.2f |\n", name.c_str(), std::size_t(num_faces(mesh)),
                  bound, r.number_of_charts, r.worst_distortion, r.seam_length, r.total_time(), cpu);
    }
  }
  return failures == 0 ? 0 : 1;
}
