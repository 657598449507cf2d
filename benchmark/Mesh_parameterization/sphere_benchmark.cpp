// Times spherical_map() by each method on the shared closed genus-0 meshes (or the meshes given on
// the command line; `icosphere:L` is the icosahedron subdivided L times, 20 * 4^L faces, on the
// unit sphere): the stereographic map with cotangent and with uniform weights and the two
// hemispheres (best of `reps` runs, with their phases), the Gauss-Seidel relaxation and the
// spherical barycentric map (one run each; `--no-relaxation` leaves the relaxation out), with the
// spherical judge's verdict and the distortion of each map, and the multiresolution map of Praun &
// Hoppe (best of `reps`). `--pair` runs only the stereographic map (cotangent weights) and Praun &
// Hoppe's; `loop:FILE` is the mesh of FILE Loop-subdivided once (four times the faces).
//   ./sphere_benchmark [reps [--no-relaxation] [--pair] [MESH...]]
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/subdivision_method_3.h>
#include <CGAL/Mesh_parameterization/sphere.h>
#include <CGAL/Mesh_parameterization/fixed_border/weights/uniform_weights.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <map>
#include <string>
#include <utility>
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
  std::printf("| %s | %s | %.3f | %s | %zu | %.4f | %.4g | %.4g | %.3g | %zu/%zu |", name.c_str(), what.c_str(), best_time,
              std::string(MP::to_string(best.status())).c_str(), best.flipped_faces, best.distortion.mean_conformal_distortion,
              best.distortion.mean_area_distortion, best.distortion.l2_stretch, best.centroid_norm,
              best.mobius_iterations, best.iterations);
  for(const auto& [phase, seconds] : best.outcome.timings) std::printf(" %s %.3f;", phase.c_str(), seconds);
  std::printf("\n");
  std::fflush(stdout);
}

// The icosahedron subdivided `levels` times (each face into four), its vertices on the unit sphere.
Mesh icosphere(int levels)
{
  const double t = (1 + std::sqrt(5.)) / 2;
  std::vector<std::array<double, 3>> p = {{-1, t, 0}, {1, t, 0}, {-1, -t, 0}, {1, -t, 0}, {0, -1, t}, {0, 1, t},
                                          {0, -1, -t}, {0, 1, -t}, {t, 0, -1}, {t, 0, 1}, {-t, 0, -1}, {-t, 0, 1}};
  std::vector<std::array<int, 3>> f = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                                       {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                       {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                                       {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  for(int l = 0; l < levels; ++l) {
    std::map<std::pair<int, int>, int> middle;
    auto mid = [&](int a, int b) {
      const auto key = std::minmax(a, b);
      if(auto it = middle.find(key); it != middle.end()) return it->second;
      const auto &u = p[std::size_t(a)], &v = p[std::size_t(b)];
      p.push_back({(u[0] + v[0]) / 2, (u[1] + v[1]) / 2, (u[2] + v[2]) / 2});
      return middle[key] = int(p.size()) - 1;
    };
    std::vector<std::array<int, 3>> g;
    for(const auto& c : f) {
      const int a = mid(c[0], c[1]), b = mid(c[1], c[2]), d = mid(c[2], c[0]);
      g.insert(g.end(), {{c[0], a, d}, {c[1], b, a}, {c[2], d, b}, {a, b, d}});
    }
    f.swap(g);
  }
  Mesh mesh;
  std::vector<Mesh::Vertex_index> v;
  for(const auto& q : p) {
    const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2]);
    v.push_back(mesh.add_vertex(Kernel::Point_3(q[0] / n, q[1] / n, q[2] / n)));
  }
  for(const auto& c : f) mesh.add_face(v[std::size_t(c[0])], v[std::size_t(c[1])], v[std::size_t(c[2])]);
  return mesh;
}

int main(int argc, char** argv)
{
  const int reps = argc > 1 ? std::atoi(argv[1]) : 3;
  std::vector<std::string> files;
  bool relaxation = true, pair = false;
  for(int i = 2; i < argc; ++i) {
    if(std::string(argv[i]) == "--no-relaxation") relaxation = false;
    else if(std::string(argv[i]) == "--pair") pair = true;
    else files.push_back(argv[i]);
  }
  if(files.empty())
    for(const char* name : {"cow.off", "bunny.off", "spot.obj", "bear.off", "nefertiti_100k.obj"})
      files.push_back(std::string(MP_SHARED_MESH_DIR) + "/" + name);
  std::printf("| mesh | method | s | status | flipped | conformal mean | area mean | L2 stretch | centroid | Möbius/sweeps | phases (s) |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|\n");
  for(const std::string& file : files) {
    Mesh mesh;
    const bool loop = file.rfind("loop:", 0) == 0;
    const std::string path = loop ? file.substr(5) : file;
    if(file.rfind("icosphere:", 0) == 0) mesh = icosphere(std::atoi(file.c_str() + 10));
    else if(!CGAL::IO::read_polygon_mesh(path, mesh)) {
      std::cerr << "cannot read " << path << '\n';
      continue;
    }
    if(loop) CGAL::Subdivision_method_3::Loop_subdivision(mesh, CGAL::parameters::number_of_iterations(1));
    const std::string name = (loop ? "Loop of " : "") + path.substr(path.find_last_of('/') + 1) + " (" +
                             std::to_string(num_faces(mesh)) + " F)";
    auto sphere = mesh.add_property_map<Mesh::Vertex_index, Kernel::Point_3>("v:sphere").first;
    measure(name, "stereographic, cotangent", reps, [&] { return MP::spherical_map(mesh, sphere); });
    measure(name, "Praun-Hoppe", reps, [&] {
      return MP::spherical_map(mesh, sphere, MP::parameters::sphere_method(MP::Sphere_method::praun_hoppe));
    });
    if(pair) continue;
    measure(name, "stereographic, uniform", reps,
            [&] { return MP::spherical_map(mesh, sphere, MP::parameters::weights(MP::Uniform_weights{})); });
    measure(name, "two hemispheres, mean value", reps, [&] {
      return MP::spherical_map(mesh, sphere, MP::parameters::sphere_method(MP::Sphere_method::two_hemispheres));
    });
    if(relaxation)
      measure(name, "Gauss-Seidel, uniform", 1, [&] {
        return MP::spherical_map(mesh, sphere, MP::parameters::sphere_method(MP::Sphere_method::gauss_seidel));
      });
    measure(name, "spherical barycentric, uniform", 1, [&] {
      return MP::spherical_map(mesh, sphere, MP::parameters::sphere_method(MP::Sphere_method::spherical_barycentric));
    });
  }
}
