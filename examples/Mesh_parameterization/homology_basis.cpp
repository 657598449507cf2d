// The 2g loops of a homology basis of a closed surface (here the double torus, genus 2: four
// loops, two around each handle), short ones (Erickson & Whittlesey's greedy tree-cotree):
// the loops on which a global parameterization prescribes its periods.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Mesh_parameterization/global/homology_basis.h>

#include <iostream>
#include <iterator>
#include <string>
#include <vector>

namespace MP = CGAL::Mesh_parameterization;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;

int main(int argc, char** argv)
{
  const std::string file = argc > 1 ? argv[1] : std::string(MP_DATA_DIR) + "/double-torus-example.off";
  Mesh mesh;
  if(!CGAL::IO::read_polygon_mesh(file, mesh)) {
    std::cerr << "cannot read " << file << '\n';
    return 1;
  }
  // each loop: its halfedges head to tail
  std::vector<std::vector<Mesh::Halfedge_index>> loops;
  const MP::Homology_basis_result r = MP::homology_basis(mesh, std::back_inserter(loops));
  if(!r) {
    std::cerr << r.message() << '\n';
    return 1;
  }
  std::cout << file << ": genus " << r.genus << ", " << loops.size() << " loops\n";
  for(std::size_t i = 0; i < loops.size(); ++i) {
    std::cout << "loop " << i << ": " << loops[i].size() << " edges, length " << r.loop_lengths[i] << ", vertices";
    for(auto h : loops[i]) std::cout << ' ' << source(h, mesh);
    std::cout << '\n';
  }
  return loops.size() == 2 * r.genus ? 0 : 1;
}
