// ABF++ with cone singularities: cones placed where the conformal scale factor is largest
// (place_cones()), the angles solved on the closed mesh with the cone angles in their sums, then
// laid out on the mesh cut through the cones, one uv per corner: seamless up to rotation along
// the cut, the two copies of each seam edge of one length. On data/cow.off six cones give a
// bijective map; with eight, one cone of 15.5 radians at a vertex of valence 7 makes the
// iteration diverge (the result says so).
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Mesh_parameterization/angle_space.h>
#include <CGAL/Mesh_parameterization/free_border/place_cones.h>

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
  const std::size_t number_of_cones = argc > 2 ? std::stoul(argv[2]) : 6;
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
  const MP::Cone_angle_space_result r = MP::abf_plus_plus_with_cones(mesh, cones, uv);
  std::cout << "map: " << r.outcome << ", " << r.iterations << " iterations, "
            << (r.is_bijective() ? "bijective" : "not bijective") << ", " << r.cut_edges << " seam edges, seam residual "
            << r.seam_residual << " (uv diagonal " << r.uv_diagonal << "), cone angle residual "
            << r.cone_angle_residual << ", " << r.total_time() << " s\n";
  const bool written = r.status() == MP::Status::Success || r.status() == MP::Status::Invalid_map;
  return written && r.seam_residual <= 1e-9 * r.uv_diagonal ? 0 : 1;
}
