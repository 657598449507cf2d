// Mean value coordinates (the default weights) with the border on a convex hexagon.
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
  const std::string file = argc > 1 ? argv[1] : std::string(MP_DATA_DIR) + "/nefertiti.off";
  Mesh mesh;
  if(!CGAL::IO::read_polygon_mesh(file, mesh)) {
    std::cerr << "cannot read " << file << '\n';
    return 1;
  }
  auto uv = mesh.add_property_map<Mesh::Vertex_index, Kernel::Point_2>("v:uv").first;
  const MP::Convex_polygon_border hexagon({{1., 0.}, {0.5, 0.87}, {-0.5, 0.87}, {-1., 0.}, {-0.5, -0.87}, {0.5, -0.87}});
  const MP::Result r = MP::barycentric_map(mesh, uv, MP::parameters::border_shape(hexagon));
  if(!r) {
    std::cerr << r.message() << '\n';
    return 1;
  }
  std::cout << r.method << " with " << r.solver << ": " << r.validity->flipped_faces << " flipped faces, "
            << r.total_time() << " s\n";
  return r.validity->flipped_faces == 0 ? 0 : 1;
}
