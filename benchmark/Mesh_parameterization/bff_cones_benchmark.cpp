// Times place_cones() and boundary_first_flattening_with_cones() (best of `reps` runs each, the map
// without its validity check, which is timed once on its own) for 8 and 16 cones on the shared
// closed genus-0 meshes, and on bunny.off Loop-subdivided 1 to 3 times; prints the figures of
// the map: status, seam and cone-angle residuals, flipped faces, the largest |u| and the mean
// area distortion.
//   ./bff_cones_benchmark [reps [MESH...]]
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Subdivision_method_3/subdivision_methods_3.h>
#include <CGAL/Mesh_parameterization/IO/read_mesh.h>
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

void run(const std::string& name, const Mesh& mesh, int reps)
{
  for(const std::size_t n : {std::size_t(8), std::size_t(16)}) {
    double place = 1e30, map = 1e30;
    Cones cones;
    MP::Cone_placement_result p;
    for(int k = 0; k < reps; ++k) {
      cones.clear();
      p = MP::place_cones(mesh, n, std::back_inserter(cones));
      place = std::min(place, p.total_time());
    }
    if(!p) {
      std::printf("| %s | %zu | %s |\n", name.c_str(), n, p.message().c_str());
      continue;
    }
    Mesh copy = mesh;
    auto uv = copy.add_property_map<Mesh::Halfedge_index, Kernel::Point_2>("h:uv").first;
    MP::Cone_flattening_result r;
    for(int k = 0; k < reps; ++k) {
      r = MP::boundary_first_flattening_with_cones(copy, cones, uv, MP::parameters::check_validity(MP::Validity_check::none));
      map = std::min(map, r.total_time());
    }
    const MP::Cone_flattening_result checked = MP::boundary_first_flattening_with_cones(copy, cones, uv);
    double validity = 0;
    for(const auto& t : checked.outcome.timings)
      if(t.first == "validity") validity = t.second;
    const auto metrics = MP::distortion_metrics(copy, uv);
    std::printf("| %s | %zu | %zu | %.3f | %.3f | %.3f | %s | %zu | %zu | %.1e | %.1e | %zu/%zu | %.2f | %.3f |\n", name.c_str(),
                num_faces(mesh), n, place, map, validity, std::string(to_string(checked.status())).c_str(),
                checked.cut_edges, checked.validity ? checked.validity->flipped_faces : 0, r.seam_residual / r.uv_diagonal,
                r.cone_angle_residual, checked.validity ? checked.validity->non_injective_vertices : 0,
                checked.validity && checked.validity->overlapping_face_pairs ? *checked.validity->overlapping_face_pairs : 0,
                p.largest_scale_factor, metrics.area_distortion.mean);
  }
}

int main(int argc, char** argv)
{
  const int reps = argc > 1 ? std::max(1, std::atoi(argv[1])) : 3;
  std::vector<std::string> files;
  for(int i = 2; i < argc; ++i) files.push_back(argv[i]);
  if(files.empty())
    for(const char* name : {"cow.off", "spot.obj", "bunny.off", "bear.off"})
      files.push_back(std::string(MP_SHARED_MESH_DIR) + "/" + name);
  std::printf("| mesh | faces | cones | s place_cones | s map | s validity | status | seam edges | flipped | "
              "seam residual / diag | cone angle residual | folds/overlaps | largest abs u | mean area distortion |\n"
              "|---|---:|---:|---:|---:|---:|---|---:|---:|---:|---:|---:|---:|---:|\n");
  for(const auto& file : files) {
    Mesh mesh;
    if(!MP::IO::read_mesh(file, mesh)) {
      std::printf("| %s | unreadable |\n", file.c_str());
      continue;
    }
    const std::string name = file.substr(file.find_last_of('/') + 1);
    run(name, mesh, reps);
    if(name == "bunny.off")
      for(int level = 1; level <= 3; ++level) {
        CGAL::Subdivision_method_3::Loop_subdivision(mesh, CGAL::parameters::number_of_iterations(1));
        run(name + " Loop x" + std::to_string(level), mesh, reps);
      }
  }
}
