// Times spherical_map() by each method on the shared closed genus-0 meshes (or the meshes given on
// the command line): the stereographic map with cotangent and with uniform weights and the two
// hemispheres (best of `reps` runs, with their phases), the Gauss-Seidel relaxation (one run),
// with the spherical judge's verdict and the distortion of each map.
//   ./sphere_benchmark [reps [MESH...]]
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Mesh_parameterization/sphere.h>
#include <CGAL/Mesh_parameterization/fixed_border/weights/uniform_weights.h>

#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

namespace MP = CGAL::Mesh_parameterization;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;

template <typename Run>
void measure(const std::string& name, const std::string& what, int reps, Run run)
{
  MP::Spherical_result best;
  double best_time = 1e300;
  for(int k = 0; k < reps; ++k) {
    MP::Spherical_result r = run();
    if(r.total_time() < best_time) best_time = r.total_time(), best = r;
  }
  std::printf("| %s | %s | %.3f | %s | %zu | %.4f | %.4g | %.3g | %zu/%zu |", name.c_str(), what.c_str(), best_time,
              std::string(MP::to_string(best.status())).c_str(), best.flipped_faces, best.distortion.mean_conformal_distortion,
              best.distortion.mean_area_distortion, best.centroid_norm, best.mobius_iterations, best.iterations);
  for(const auto& [phase, seconds] : best.outcome.timings) std::printf(" %s %.3f;", phase.c_str(), seconds);
  std::printf("\n");
}

int main(int argc, char** argv)
{
  const int reps = argc > 1 ? std::atoi(argv[1]) : 3;
  std::vector<std::string> files;
  for(int i = 2; i < argc; ++i) files.push_back(argv[i]);
  if(files.empty())
    for(const char* name : {"cow.off", "bunny.off", "spot.obj", "bear.off", "nefertiti_100k.obj"})
      files.push_back(std::string(MP_SHARED_MESH_DIR) + "/" + name);
  std::printf("| mesh | method | s | status | flipped | conformal mean | area mean | centroid | Möbius/sweeps | phases (s) |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|\n");
  for(const std::string& file : files) {
    Mesh mesh;
    if(!CGAL::IO::read_polygon_mesh(file, mesh)) {
      std::cerr << "cannot read " << file << '\n';
      continue;
    }
    const std::string name = file.substr(file.find_last_of('/') + 1) + " (" + std::to_string(num_faces(mesh)) + " F)";
    auto sphere = mesh.add_property_map<Mesh::Vertex_index, Kernel::Point_3>("v:sphere").first;
    measure(name, "stereographic, cotangent", reps, [&] { return MP::spherical_map(mesh, sphere); });
    measure(name, "stereographic, uniform", reps,
            [&] { return MP::spherical_map(mesh, sphere, MP::parameters::weights(MP::Uniform_weights{})); });
    measure(name, "two hemispheres, mean value", reps, [&] {
      return MP::spherical_map(mesh, sphere, MP::parameters::sphere_method(MP::Sphere_method::two_hemispheres));
    });
    measure(name, "Gauss-Seidel, uniform", 1, [&] {
      return MP::spherical_map(mesh, sphere, MP::parameters::sphere_method(MP::Sphere_method::gauss_seidel));
    });
  }
}
