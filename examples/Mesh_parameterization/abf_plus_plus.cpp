// ABF++ (Sheffer et al. 2005): the planar angles closest to the 3D ones, then their uv. The
// result gives the iterations (Gauss-Newton, then Newton), the gradient norm and the constraint residuals;
// with convex_border(true) the border comes out convex, and the map of a disk bijective.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Mesh_parameterization/angle_space.h>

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
  MP::Angle_space_result r = MP::abf_plus_plus(mesh, uv);
  if(!r) {
    std::cerr << r.message() << '\n';
    return 1;
  }
  std::cout << r.method << ": " << r.iterations << " iterations, gradient norm " << r.gradient_norm
            << ", residuals " << r.triangle_residual << " (faces) " << r.planarity_residual << " (planarity) "
            << r.reconstruction_residual << " (sine rule), " << (r.is_bijective() ? "bijective" : "not bijective")
            << ", " << r.total_time() << " s\n";

  r = MP::abf_plus_plus(mesh, uv, MP::parameters::convex_border(true).tolerance(1e-8));
  std::cout << "convex border: " << r.convex_border_constraints << " border vertices constrained, "
            << (r.is_bijective() ? "bijective" : "not bijective") << '\n';
  return r && r.is_bijective() ? 0 : 1;
}
