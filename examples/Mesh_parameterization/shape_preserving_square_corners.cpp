// Shape-preserving weights (Floater 1997) on a square whose corners are given border vertices,
// with border vertices spread by the centripetal distribution.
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
  const auto loop = MP::border_loop_vertices(MP::longest_border_halfedge(mesh, mesh.points()), mesh);
  const std::size_t n = loop.size();
  const std::vector<Mesh::Vertex_index> corners{loop[0], loop[n / 4], loop[n / 2], loop[3 * n / 4]};
  const MP::Result r = MP::barycentric_map(mesh, uv,
                                           MP::parameters::weights(MP::Shape_preserving_weights{})
                                             .border_shape(MP::Square_border{})
                                             .corners(corners)
                                             .border_distribution(MP::Centripetal_distribution{}));
  if(!r) {
    std::cerr << r.message() << '\n';
    return 1;
  }
  std::cout << r.method << " with " << r.solver << ": " << r.validity->flipped_faces << " flipped faces, "
            << r.total_time() << " s\n";
  return r.validity->flipped_faces == 0 ? 0 : 1;
}
