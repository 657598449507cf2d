// Boundary first flattening with cone singularities (Sawhney & Crane 2017; Ben-Chen et al. 2008):
// cones placed where the conformal scale factor is largest, the closed mesh cut through them,
// and a conformal map per corner that is seamless up to rotation along the cut. The judge's
// verdict is printed: on data/cow.off, whose hooves are spikes of needle triangles (negative
// cotangent weights where the cone metric shrinks them most), a few faces flip.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Mesh_parameterization/free_border.h>

#include <iostream>
#include <string>
#include <utility>
#include <vector>

namespace MP = CGAL::Mesh_parameterization;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;

int main(int argc, char** argv)
{
  const std::string file = argc > 1 ? argv[1] : std::string(MP_DATA_DIR) + "/cow.off";
  const std::size_t number_of_cones = argc > 2 ? std::stoul(argv[2]) : 8;
  Mesh mesh;
  if(!CGAL::IO::read_polygon_mesh(file, mesh)) {
    std::cerr << "cannot read " << file << '\n';
    return 1;
  }
  // the cones: vertex and cone angle (radians)
  std::vector<std::pair<Mesh::Vertex_index, double>> cones;
  const MP::Cone_placement_result placed = MP::place_cones(mesh, number_of_cones, std::back_inserter(cones));
  std::cout << "cones: " << placed.outcome << '\n';
  if(!placed) return 1;
  // one uv per corner (halfedge): a vertex on the cut has one per side
  auto uv = mesh.add_property_map<Mesh::Halfedge_index, Kernel::Point_2>("h:uv").first;
  const MP::Cone_flattening_result r = MP::boundary_first_flattening_with_cones(mesh, cones, uv);
  std::cout << "map: " << r.outcome << ", " << (r.is_bijective() ? "bijective" : "not bijective") << ", "
            << r.cut_edges << " seam edges, seam residual " << r.seam_residual << " (uv diagonal " << r.uv_diagonal
            << "), cone angle residual " << r.cone_angle_residual << ", " << r.total_time() << " s\n";
  const bool written = r.status() == MP::Status::Success || r.status() == MP::Status::Invalid_map;
  return written && r.seam_residual <= 1e-9 * r.uv_diagonal ? 0 : 1;
}
