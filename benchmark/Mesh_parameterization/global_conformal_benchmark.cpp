// Times global_conformal_map() (best of `reps` runs, with its phases) and gives its figures: the
// residuals of closedness, co-closedness, conjugation and seams, the zeros, the flipped faces and
// the area distortion, on the meshes given on the command line, by default the shared
// fertility.off, eight.off, double-torus-example.off, torus.obj and kitten.obj.
//   ./global_conformal_benchmark [reps [MESH...]]
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Mesh_parameterization/IO/read_mesh.h>
#include <CGAL/Mesh_parameterization/global/global_conformal_map.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

namespace MP = CGAL::Mesh_parameterization;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;

int main(int argc, char** argv)
{
  const int reps = argc > 1 ? std::max(1, std::atoi(argv[1])) : 3;
  std::vector<std::string> files;
  for(int i = 2; i < argc; ++i) files.push_back(argv[i]);
  if(files.empty())
    for(const char* name : {"fertility.off", "eight.off", "double-torus-example.off", "torus.obj", "kitten.obj"})
      files.push_back(std::string(MP_SHARED_MESH_DIR) + "/" + name);
  std::printf("| mesh | faces | genus | best time (s) | status | zeros | flipped | seam residual | closed | co-closed | "
              "conjugate residual | area distortion | phases of the best run |\n"
              "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for(const std::string& file : files) {
    Mesh m;
    if(!MP::IO::read_mesh(file, m)) {
      std::printf("| %s | cannot read |\n", file.c_str());
      continue;
    }
    const std::string name = file.substr(file.find_last_of('/') + 1);
    auto uv = m.add_property_map<Mesh::Halfedge_index, Kernel::Point_2>("h:uv").first;
    MP::Global_conformal_result<Mesh> best;
    double best_time = 1e300;
    for(int rep = 0; rep < reps; ++rep) {
      auto r = MP::global_conformal_map(m, uv);
      if(r.total_time() < best_time) best_time = r.total_time(), best = std::move(r);
    }
    std::printf("| %s | %zu | %zu | %.3f | %s | %zu | %zu | %.1e | %.1e | %.1e | %.3f | %.3f |", name.c_str(),
                std::size_t(num_faces(m)), best.genus, best_time, std::string(MP::to_string(best.status())).c_str(),
                best.number_of_zeros, best.flipped_faces, best.seam_residual, best.closedness_residual,
                best.coclosedness_residual, best.conjugate_residual, best.area_distortion);
    for(const auto& [phase, seconds] : best.outcome.timings) std::printf(" %s %.3f;", phase.c_str(), seconds);
    std::printf(" %s |\n", best.solver.c_str());
    std::fflush(stdout);
  }
  return 0;
}
