// Times laplace_beltrami_eigenfunctions() (k = 20 and k = 50, best of `reps` runs, with its phases,
// block steps and largest residual) and homology_basis() (best of `reps`, with the genus and the
// total loop length) on the meshes given on the command line, by default the shared
// nefertiti_100k.obj, igea.off, kitten.obj, fertility.off and elephant-with-holes.off.
//   ./spectral_benchmark [reps [MESH...]]
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Mesh_parameterization/IO/read_mesh.h>
#include <CGAL/Mesh_parameterization/global/homology_basis.h>
#include <CGAL/Mesh_parameterization/spectral/laplace_beltrami_eigenfunctions.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <iterator>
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
    for(const char* name : {"nefertiti_100k.obj", "igea.off", "kitten.obj", "fertility.off", "elephant-with-holes.off"})
      files.push_back(std::string(MP_SHARED_MESH_DIR) + "/" + name);
  std::printf("| mesh | vertices | what | best time (s) | status | figures | phases of the best run |\n|---|---|---|---|---|---|---|\n");
  for(const std::string& file : files) {
    Mesh m;
    if(!MP::IO::read_mesh(file, m)) {
      std::printf("| %s | cannot read |\n", file.c_str());
      continue;
    }
    const std::string name = file.substr(file.find_last_of('/') + 1);
    for(int k : {20, 50}) {
      auto phi = m.add_property_map<Mesh::Vertex_index, std::vector<double>>("v:phi").first;
      MP::Eigenfunctions_result best;
      double best_time = 1e300;
      for(int rep = 0; rep < reps; ++rep) {
        MP::Eigenfunctions_result r = MP::laplace_beltrami_eigenfunctions(m, k, phi);
        if(r.total_time() < best_time) best_time = r.total_time(), best = r;
      }
      const double worst = best.residuals.empty() ? 0 : *std::max_element(best.residuals.begin(), best.residuals.end());
      std::printf("| %s | %zu | eigenfunctions k=%d | %.3f | %s | lambda_%d %.4g, %zu block steps, %zu solves, %zu restarts, "
                  "residual <= %.2g, %s |", name.c_str(), std::size_t(num_vertices(m)), k, best_time,
                  std::string(MP::to_string(best.status())).c_str(), k - 1,
                  best.eigenvalues.empty() ? 0. : best.eigenvalues.back(), best.block_steps, best.solves, best.restarts,
                  worst, best.solver.c_str());
      for(const auto& [phase, seconds] : best.outcome.timings) std::printf(" %s %.3f;", phase.c_str(), seconds);
      std::printf("\n");
      std::fflush(stdout);
      m.remove_property_map(phi);
    }
    MP::Homology_basis_result best;
    double best_time = 1e300;
    for(int rep = 0; rep < reps; ++rep) {
      std::vector<std::vector<Mesh::Halfedge_index>> loops;
      MP::Homology_basis_result r = MP::homology_basis(m, std::back_inserter(loops));
      if(r.total_time() < best_time) best_time = r.total_time(), best = r;
    }
    std::printf("| %s | %zu | homology basis | %.3f | %s | genus %zu, %zu border loops, %zu loops of total length %.4g |",
                name.c_str(), std::size_t(num_vertices(m)), best_time, std::string(MP::to_string(best.status())).c_str(),
                best.genus, best.border_loops, best.loop_lengths.size(), best.total_length());
    for(const auto& [phase, seconds] : best.outcome.timings) std::printf(" %s %.3f;", phase.c_str(), seconds);
    std::printf("\n");
    std::fflush(stdout);
  }
  return 0;
}
