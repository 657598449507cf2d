// The base complex of MAPS (Lee et al. 1998): the cow simplified to 100 vertices by edge
// collapses, and every vertex of the cow located on it, a base face and barycentric coordinates,
// checked by the judge. The base complex is the domain of a global map of the cow.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Mesh_parameterization/base_complex/maps_base_complex.h>

#include <cstdlib>
#include <iostream>
#include <string>

namespace MP = CGAL::Mesh_parameterization;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;

int main(int argc, char** argv)
{
  const std::string file = argc > 1 ? argv[1] : std::string(MP_DATA_DIR) + "/cow.off";
  const std::size_t base_vertices = argc > 2 ? std::strtoul(argv[2], nullptr, 10) : 100;
  Mesh mesh;
  if(!CGAL::IO::read_polygon_mesh(file, mesh)) {
    std::cerr << "cannot read " << file << '\n';
    return 1;
  }
  Mesh base;
  auto location = mesh.add_property_map<Mesh::Vertex_index, MP::Base_location<Mesh>>("v:base_location").first;
  const MP::Base_complex_result r = MP::maps_base_complex(mesh, base_vertices, base, location);
  if(!r) {
    std::cerr << r.message() << '\n';
    return 1;
  }
  std::cout << file << ": " << r.input_vertices << " vertices on a base mesh of " << r.base_vertices
            << " vertices and " << r.base_faces << " faces, " << r.clamped_locations
            << " coordinates clamped (largest excursion " << r.largest_excursion << "), " << r.total_time() << " s\n";
  for(const auto& [phase, seconds] : r.outcome.timings) std::cout << "  " << phase << ": " << seconds << " s\n";
  // vertex 0 lies in this base face, at these barycentric coordinates
  const auto& [f, b] = location[Mesh::Vertex_index(0)];
  std::cout << "vertex 0: base face " << f << ", coordinates " << b[0] << ' ' << b[1] << ' ' << b[2] << '\n';

  const MP::Base_location_check check = MP::check_base_locations(mesh, base, location);
  std::cout << (check.is_valid() ? "every vertex in a base face" : "INVALID") << '\n';
  return check.is_valid() ? 0 : 1;
}
