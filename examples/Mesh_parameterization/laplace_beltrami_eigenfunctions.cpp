// The first eigenfunctions of the Laplace-Beltrami operator (manifold harmonics) of a mesh: the
// eigenvalues, and the values of each eigenfunction per vertex in a vertex -> std::vector<double>
// map, here the range of the first non-constant one (the Fiedler vector, which runs along the
// length of the shape).
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Mesh_parameterization/spectral/laplace_beltrami_eigenfunctions.h>

#include <algorithm>
#include <iostream>
#include <string>
#include <vector>

namespace MP = CGAL::Mesh_parameterization;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;

int main(int argc, char** argv)
{
  const std::string file = argc > 1 ? argv[1] : std::string(MP_DATA_DIR) + "/cow.off";
  const int k = argc > 2 ? std::stoi(argv[2]) : 10;
  Mesh mesh;
  if(!CGAL::IO::read_polygon_mesh(file, mesh)) {
    std::cerr << "cannot read " << file << '\n';
    return 1;
  }
  auto phi = mesh.add_property_map<Mesh::Vertex_index, std::vector<double>>("v:eigenfunctions").first;
  const MP::Eigenfunctions_result r = MP::laplace_beltrami_eigenfunctions(mesh, k, phi);
  if(!r) {
    std::cerr << r.message() << '\n';
    return 1;
  }
  std::cout << file << ": " << r.eigenvalues.size() << " eigenvalues (" << r.solver << ", " << r.block_steps
            << " block steps):";
  for(double lambda : r.eigenvalues) std::cout << ' ' << lambda;
  double low = 0, high = 0;
  for(auto v : vertices(mesh)) low = std::min(low, get(phi, v)[1]), high = std::max(high, get(phi, v)[1]);
  std::cout << "\nthe first non-constant eigenfunction ranges over [" << low << ", " << high << "]\n";
  return 0;
}
