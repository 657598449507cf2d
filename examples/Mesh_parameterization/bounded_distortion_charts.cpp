// Simultaneous cutting and parameterization with a distortion bound (Sorkine et al. 2002,
// course §6.1.2): bounded_distortion_charts() grows charts vertex by vertex, flattening each as it
// grows, and cuts the mesh wherever a face would be stretched or shrunk by more than the bound.
// Every face then meets the bound, and every chart is a disk mapped bijectively.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Mesh_parameterization/segmentation/bounded_distortion_charts.h>

#include <iostream>
#include <string>

namespace MP = CGAL::Mesh_parameterization;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;

int main(int argc, char** argv)
{
  const std::string file = argc > 1 ? argv[1] : std::string(MP_DATA_DIR) + "/cow.off";
  Mesh mesh;
  if(!CGAL::IO::read_polygon_mesh(file, mesh) || faces(mesh).empty()) {
    std::cerr << "cannot read " << file << '\n';
    return 1;
  }
  auto chart = mesh.add_property_map<Mesh::Face_index, std::size_t>("f:chart", 0).first;
  // one uv per corner: a vertex on a seam has one uv in each of its charts
  auto uv = mesh.add_property_map<Mesh::Halfedge_index, Kernel::Point_2>("h:uv").first;
  std::cout << file << ": " << num_faces(mesh) << " faces\n";

  for(double bound : {1.2, 2.0, 4.0}) {
    const MP::Bounded_distortion_result r =
      MP::bounded_distortion_charts(mesh, chart, uv, MP::parameters::stretch_bound(bound));
    if(!r) {
      std::cerr << r.message() << '\n';
      return 1;
    }
    std::cout << "bound " << bound << ": " << r.number_of_charts << " charts, largest distortion "
              << r.worst_distortion << ", seams " << r.seam_length << ", " << r.total_time() << " s\n";
  }
  return 0;
}
