// A closed genus-0 mesh mapped onto the unit sphere: the stereographic map (conformal, the
// default), then, when its cotangent weights fold it, the same map with uniform weights, the
// Gauss-Seidel relaxation, the two hemispheres, spherical barycentric coordinates and the
// multiresolution stretch-minimizing map of Praun & Hoppe; each judged by the spherical judge. The first bijective map is written as an OFF file of the same faces
// with the vertices on the sphere.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Mesh_parameterization/sphere.h>
#include <CGAL/Mesh_parameterization/fixed_border/weights/uniform_weights.h>

#include <fstream>
#include <iostream>
#include <string>

namespace MP = CGAL::Mesh_parameterization;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;

void print(const std::string& what, const MP::Spherical_result& r)
{
  std::cout << what << ": " << r.outcome << "\n  " << r.flipped_faces << " flipped faces, covering degree "
            << r.covering_degree << ", Möbius steps " << r.mobius_iterations << ", sweeps " << r.iterations
            << ", area centroid " << r.centroid_norm << "\n  conformal distortion mean "
            << r.distortion.mean_conformal_distortion << ", area distortion mean " << r.distortion.mean_area_distortion
            << ", L2 stretch " << r.distortion.l2_stretch << '\n';
}

int main(int argc, char** argv)
{
  const std::string file = argc > 1 ? argv[1] : std::string(MP_DATA_DIR) + "/cow.off";
  const std::string out = argc > 2 ? argv[2] : "sphere.off";
  Mesh mesh;
  if(!CGAL::IO::read_polygon_mesh(file, mesh)) {
    std::cerr << "cannot read " << file << '\n';
    return 1;
  }
  auto sphere = mesh.add_property_map<Mesh::Vertex_index, Kernel::Point_3>("v:sphere").first;
  MP::Spherical_result r = MP::spherical_map(mesh, sphere);
  print("stereographic, cotangent weights", r);
  if(r.status() == MP::Status::Not_a_sphere || r.status() == MP::Status::Empty_mesh) return 1;
  if(!r.is_bijective()) {
    r = MP::spherical_map(mesh, sphere, MP::parameters::weights(MP::Uniform_weights{}));
    print("stereographic, uniform weights", r);
  }
  const bool bijective = r.is_bijective();
  Mesh on_sphere = mesh;
  if(bijective)
    for(auto v : vertices(on_sphere)) on_sphere.point(v) = sphere[v];
  if(bijective && !CGAL::IO::write_polygon_mesh(out, on_sphere)) std::cerr << "cannot write " << out << '\n';

  auto relaxed_sphere = mesh.add_property_map<Mesh::Vertex_index, Kernel::Point_3>("v:relaxed").first;
  print("Gauss-Seidel, uniform weights",
        MP::spherical_map(mesh, relaxed_sphere, MP::parameters::sphere_method(MP::Sphere_method::gauss_seidel)));
  auto hemispheres = mesh.add_property_map<Mesh::Vertex_index, Kernel::Point_3>("v:hemispheres").first;
  print("two hemispheres, mean value weights",
        MP::spherical_map(mesh, hemispheres, MP::parameters::sphere_method(MP::Sphere_method::two_hemispheres)));
  print("spherical barycentric, uniform weights",
        MP::spherical_map(mesh, hemispheres, MP::parameters::sphere_method(MP::Sphere_method::spherical_barycentric)));
  auto stretch_sphere = mesh.add_property_map<Mesh::Vertex_index, Kernel::Point_3>("v:praun_hoppe").first;
  print("Praun-Hoppe, multiresolution L2 stretch",
        MP::spherical_map(mesh, stretch_sphere, MP::parameters::sphere_method(MP::Sphere_method::praun_hoppe)));
  return bijective ? 0 : 1;
}
