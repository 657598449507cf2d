// Times abf_plus_plus_with_cones() against boundary_first_flattening_with_cones() on the same
// cones (place_cones(), 6 and 8) on the shared closed genus-0 meshes (best of `reps` runs each,
// without the validity check, which runs once on its own), and prints the figures of both maps:
// status, ABF++ iterations, flipped faces, seam residual, mean conformal and area distortion,
// Sander's L2 and L-infinity stretch.
//   ./abf_cones_benchmark [reps [MESH...]]
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Mesh_parameterization/IO/read_mesh.h>
#include <CGAL/Mesh_parameterization/angle_space/abf_plus_plus_with_cones.h>
#include <CGAL/Mesh_parameterization/free_border/bff_cones.h>
#include <CGAL/Mesh_parameterization/free_border/place_cones.h>
#include <CGAL/Mesh_parameterization/metrics/distortion_metrics.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <iterator>
#include <string>
#include <utility>
#include <vector>

namespace MP = CGAL::Mesh_parameterization;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
using Cones = std::vector<std::pair<Mesh::Vertex_index, double>>;

template <typename Map>
void row(const std::string& name, std::size_t faces, std::size_t n, const char* method, Mesh& mesh, int reps, Map map)
{
  auto uv = mesh.add_property_map<Mesh::Halfedge_index, Kernel::Point_2>("h:uv").first;
  double best = 1e30;
  for(int k = 0; k < reps; ++k) best = std::min(best, map(uv, MP::Validity_check::none).total_time());
  const auto checked = map(uv, MP::Validity_check::full);
  const auto m = MP::distortion_metrics(mesh, uv);
  std::size_t iterations = 0;
  if constexpr(requires { checked.iterations; }) iterations = checked.iterations;
  std::printf("| %s | %zu | %zu | %s | %.3f | %s | %zu | %zu | %.1e | %.4f | %.3f | %.3f | %.1f |\n", name.c_str(), faces, n,
              method, best, std::string(to_string(checked.status())).c_str(), iterations,
              checked.validity ? checked.validity->flipped_faces : 0, checked.seam_residual / checked.uv_diagonal,
              m.conformal_distortion.mean, m.area_distortion.mean, m.l2_stretch.rms, m.linf_stretch.max);
  mesh.remove_property_map(uv);
}

int main(int argc, char** argv)
{
  const int reps = argc > 1 ? std::max(1, std::atoi(argv[1])) : 3;
  std::vector<std::string> files;
  for(int i = 2; i < argc; ++i) files.push_back(argv[i]);
  if(files.empty())
    for(const char* name : {"bunny.off", "cow.off", "spot.obj"}) files.push_back(std::string(MP_SHARED_MESH_DIR) + "/" + name);
  std::printf("| mesh | faces | cones | method | s map | status | iterations | flipped | seam residual / diag | "
              "mean conformal distortion | mean area distortion | L2 stretch | Linf stretch |\n"
              "|---|---:|---:|---|---:|---|---:|---:|---:|---:|---:|---:|---:|\n");
  for(const auto& file : files) {
    Mesh mesh;
    if(!MP::IO::read_mesh(file, mesh)) {
      std::printf("| %s | unreadable |\n", file.c_str());
      continue;
    }
    const std::string name = file.substr(file.find_last_of('/') + 1);
    for(const std::size_t n : {std::size_t(6), std::size_t(8)}) {
      Cones cones;
      if(const auto p = MP::place_cones(mesh, n, std::back_inserter(cones)); !p) {
        std::printf("| %s | %zu | %s |\n", name.c_str(), n, p.message().c_str());
        continue;
      }
      row(name, num_faces(mesh), n, "bff", mesh, reps, [&](auto uv, MP::Validity_check c) {
        return MP::boundary_first_flattening_with_cones(mesh, cones, uv, MP::parameters::check_validity(c));
      });
      row(name, num_faces(mesh), n, "abf++", mesh, reps, [&](auto uv, MP::Validity_check c) {
        return MP::abf_plus_plus_with_cones(mesh, cones, uv, MP::parameters::check_validity(c));
      });
    }
  }
}
