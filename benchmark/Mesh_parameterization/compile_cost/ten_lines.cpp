// The "Ten lines" example of README.md, as it is there: its compile cost is measured by
// ../compile_cost.sh.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Mesh_parameterization/fixed_border.h>
#include <iostream>
namespace MP = CGAL::Mesh_parameterization;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
int main(int, char** argv) {
  CGAL::Surface_mesh<K::Point_3> mesh;  CGAL::IO::read_polygon_mesh(argv[1], mesh);
  auto uv = mesh.add_property_map<CGAL::SM_Vertex_index, K::Point_2>("v:uv").first;
  MP::Result r = MP::barycentric_map(mesh, uv, MP::parameters::weights(MP::Mean_value_weights{})
                                                  .border_shape(MP::Circle_border{}));
  std::cout << r.message() << (r.is_bijective() ? ", bijective" : ", NOT bijective") << '\n';
}
