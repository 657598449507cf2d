// Times maps_base_complex() (MAPS, Lee et al. 1998) on the shared meshes (igea.off by default,
// or the meshes given), for a few numbers of base vertices: wall-clock and CPU time (best of
// `reps` runs), its phases, the figures of the result and the judge's verdict; and, for
// comparison, CGAL's plain edge_collapse() of the same copy (edge length cost, midpoint
// placement, the same number of vertices left), the part of the time that is the
// simplification itself.
//   ./base_complex_benchmark [reps [MESH...]]
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Mesh_parameterization/base_complex/maps_base_complex.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/Edge_length_cost.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/Midpoint_placement.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>
#include <vector>

namespace MP = CGAL::Mesh_parameterization;
namespace SMS = CGAL::Surface_mesh_simplification;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;

struct Vertex_count_stop
{
  std::size_t target;
  template <typename FT, typename Profile, typename Size>
  bool operator()(const FT&, const Profile& p, Size, Size) const
  {
    return p.surface_mesh().number_of_vertices() <= target;
  }
};

template <typename Run>
std::pair<double, double> best_of(int reps, Run run)
{
  double wall = 1e300, cpu = 1e300;
  for(int k = 0; k < reps; ++k) {
    const auto t0 = std::chrono::steady_clock::now();
    const std::clock_t c0 = std::clock();
    run();
    cpu = std::min(cpu, double(std::clock() - c0) / CLOCKS_PER_SEC);
    wall = std::min(wall, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  return {wall, cpu};
}

int main(int argc, char** argv)
{
  const int reps = argc > 1 ? std::atoi(argv[1]) : 3;
  std::vector<std::string> files;
  for(int i = 2; i < argc; ++i) files.push_back(argv[i]);
  if(files.empty()) files = {std::string(MP_SHARED_MESH_DIR) + "/igea.off"};
  std::printf("| mesh | faces | base vertices | status | wall s | CPU s | phases (s, last run) | clamped | refused | judge | plain edge_collapse wall s | CPU s |\n");
  std::printf("|---|---:|---:|---|---:|---:|---|---:|---:|---|---:|---:|\n");
  for(const std::string& file : files) {
    Mesh mesh;
    if(!CGAL::IO::read_polygon_mesh(file, mesh)) {
      std::fprintf(stderr, "cannot read %s\n", file.c_str());
      return 1;
    }
    const std::string name = file.substr(file.find_last_of('/') + 1);
    for(const std::size_t n : {std::size_t(100), std::size_t(1000)}) {
      Mesh base;
      auto loc = mesh.add_property_map<Mesh::Vertex_index, MP::Base_location<Mesh>>("v:base_location").first;
      MP::Base_complex_result r;
      const auto [wall, cpu] = best_of(reps, [&] { r = MP::maps_base_complex(mesh, n, base, loc); });
      const MP::Base_location_check c = MP::check_base_locations(mesh, base, loc);
      std::string phases;
      for(const auto& [phase, seconds] : r.outcome.timings) phases += phase + " " + std::to_string(seconds).substr(0, 5) + "; ";
      const auto [plain_wall, plain_cpu] = best_of(reps, [&] {
        Mesh copy = mesh;
        SMS::edge_collapse(copy, Vertex_count_stop{n},
                           CGAL::parameters::get_cost(SMS::Edge_length_cost<Mesh>())
                             .get_placement(SMS::Midpoint_placement<Mesh>()));
      });
      std::printf("| %s | %zu | %zu | %s | %.2f | %.2f | %s| %zu | %zu | %s | %.2f | %.2f |\n", name.c_str(),
                  num_faces(mesh), r.base_vertices, std::string(MP::to_string(r.status())).c_str(), wall, cpu,
                  phases.c_str(), r.clamped_locations, r.rejected_collapses, c.is_valid() ? "valid" : "INVALID",
                  plain_wall, plain_cpu);
      std::fflush(stdout);
    }
  }
  return 0;
}
