// Chord (spring) weights with the border on the unit square, corners chosen by arc length.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Mesh_parameterization/fixed_border.h>

#include <iostream>
#include <string>

namespace MP = CGAL::Mesh_parameterization;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;

int main(int argc, char** argv)
{
  const std::string file = argc > 1 ? argv[1] : std::string(MP_DATA_DIR) + "/cat_head.obj";
  Mesh mesh;
  if(!CGAL::IO::read_polygon_mesh(file, mesh)) {
    std::cerr << "cannot read " << file << '\n';
    return 1;
  }
  auto uv = mesh.add_property_map<Mesh::Vertex_index, Kernel::Point_2>("v:uv").first;
  const MP::Result r = MP::barycentric_map(
    mesh, uv, MP::parameters::weights(MP::Chord_weights{}).border_shape(MP::Square_border{}));
  if(!r) {
    std::cerr << r.message() << '\n';
    return 1;
  }
  std::cout << r.method << " with " << r.solver << ": " << r.validity->flipped_faces << " flipped faces, "
            << r.total_time() << " s\n";
  return r.validity->flipped_faces == 0 ? 0 : 1;
}
