// Gu & Yau's global conformal map of a closed surface of genus g >= 1 (here the double torus,
// genus 2): a holomorphic one-form integrated on the surface cut into a disk. The two sides of
// every seam differ by a translation, a period of the form, and the form has 2g - 2 zeros.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Mesh_parameterization/global/global_conformal_map.h>

#include <iostream>
#include <string>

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
  // uv per corner: a seam vertex has one uv per side
  auto uv = mesh.add_property_map<Mesh::Halfedge_index, Kernel::Point_2>("h:uv").first;
  const auto r = MP::global_conformal_map(mesh, uv);
  if(!r) {
    std::cerr << r.message() << '\n';
    return 1;
  }
  std::cout << file << ": genus " << r.genus << ", " << r.number_of_zeros << " zeros, " << r.flipped_faces
            << " flipped faces, seam residual " << r.seam_residual << " on " << r.seam_edges << " seam edges\n";
  for(std::size_t j = 0; j < r.periods.size(); ++j) std::cout << "period on loop " << j << ": " << r.periods[j] << '\n';
  for(const auto& z : r.zeros) std::cout << "zero of order " << z.order << " at vertex " << z.vertex << '\n';
  return r.seam_residual < 1e-9 ? 0 : 1;
}
