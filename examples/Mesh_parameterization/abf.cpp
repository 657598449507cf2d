// The original angle based flattening (Sheffer & de Sturler 2001): Newton's method on the whole
// Lagrangian. It reaches the angles of ABF++ in fewer, much costlier steps; the solved angles
// can be read back through corner_angle_map.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Mesh_parameterization/angle_space.h>

#include <algorithm>
#include <cmath>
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
  auto newton = mesh.add_property_map<Mesh::Halfedge_index, double>("h:abf").first;
  auto abf_pp_angles = mesh.add_property_map<Mesh::Halfedge_index, double>("h:abf++").first;
  const MP::Angle_space_result r = MP::abf(mesh, uv, MP::parameters::corner_angle_map(newton));
  if(!r) {
    std::cerr << r.message() << '\n';
    return 1;
  }
  std::cout << r.method << ": " << r.iterations << " Newton steps on " << r.unknowns << " unknowns, gradient norm "
            << r.gradient_norm << ", " << (r.is_bijective() ? "bijective" : "not bijective") << ", "
            << r.total_time() << " s\n";
  const MP::Angle_space_result s = MP::abf_plus_plus(mesh, uv, MP::parameters::corner_angle_map(abf_pp_angles));
  double difference = 0;
  for(auto h : halfedges(mesh))
    if(!is_border(h, mesh)) difference = std::max(difference, std::abs(newton[h] - abf_pp_angles[h]));
  std::cout << s.method << ": " << s.iterations << " steps (" << s.newton_steps << " of them Newton's) on " << s.unknowns
            << " unknowns; largest angle difference " << difference << " rad\n";
  return r && s && difference < 1e-6 ? 0 : 1;
}
