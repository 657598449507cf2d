// Parameterizes a disk with the installed package; exits non-zero on failure.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Mesh_parameterization/fixed_border.h>

#include <iostream>

int main(int argc, char** argv)
{
  using K = CGAL::Exact_predicates_inexact_constructions_kernel;
  using Mesh = CGAL::Surface_mesh<K::Point_3>;
  namespace MP = CGAL::Mesh_parameterization;
  Mesh mesh;
  if(argc < 2 || !CGAL::IO::read_polygon_mesh(argv[1], mesh)) return 2;
  auto uv = mesh.add_property_map<Mesh::Vertex_index, K::Point_2>("v:uv").first;
  const MP::Result r = MP::barycentric_map(mesh, uv);
  std::cout << r.message() << ", " << r.solver << ", flipped faces: " << r.flipped_faces.value_or(0) << '\n';
  return (r && r.is_locally_injective()) ? 0 : 1;
}
