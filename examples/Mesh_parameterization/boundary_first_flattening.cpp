// Boundary first flattening (Sawhney & Crane 2017): a conformal map of a disk with a free border
// that keeps its lengths, then onto a circle and onto a rectangle (the square's corner angles,
// the sides the conformal map gives). The result says whether each map is bijective.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Mesh_parameterization/free_border.h>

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
  bool all_bijective = true;
  auto report = [&](const char* target, const MP::Result& r) {
    std::cout << target << ": " << r.outcome << ", " << (r.is_bijective() ? "bijective" : "not bijective") << ", "
              << r.total_time() << " s\n";
    all_bijective = all_bijective && r.is_bijective();
  };
  report("free border", MP::boundary_first_flattening(mesh, uv));
  report("circle", MP::boundary_first_flattening(mesh, uv, MP::parameters::border_shape(MP::Circle_border{})));
  report("square corners", MP::boundary_first_flattening(mesh, uv, MP::parameters::border_shape(MP::Square_border{})));
  return all_bijective ? 0 : 1;
}
