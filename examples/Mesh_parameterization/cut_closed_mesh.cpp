// A closed mesh has no border to map: cut_graph() finds seams that open it into a disk (here a
// torus, genus 1: two loops around its handle), add_seams() puts them into a CGAL::Seam_mesh, and
// any method of the package maps the seam mesh, whose uv live on the halfedges of the mesh (a
// vertex on a seam has one uv per side).
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/Seam_mesh.h>
#include <CGAL/Mesh_parameterization/cutting/cut_graph.h>
#include <CGAL/Mesh_parameterization/fixed_border.h>

#include <iostream>
#include <string>

namespace MP = CGAL::Mesh_parameterization;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
using Seam_edges = Mesh::Property_map<Mesh::Edge_index, bool>;
using Seam_vertices = Mesh::Property_map<Mesh::Vertex_index, bool>;
using Seam_mesh = CGAL::Seam_mesh<Mesh, Seam_edges, Seam_vertices>;

int main(int argc, char** argv)
{
  const std::string file = argc > 1 ? argv[1] : std::string(MP_DATA_DIR) + "/torus.obj";
  Mesh mesh;
  if(!CGAL::IO::read_polygon_mesh(file, mesh)) {
    std::cerr << "cannot read " << file << '\n';
    return 1;
  }

  // the seams: an edge -> bool map
  Seam_edges cut = mesh.add_property_map<Mesh::Edge_index, bool>("e:cut", false).first;
  const MP::Cut_result c = MP::cut_graph(mesh, cut);
  if(!c) {
    std::cerr << c.message() << '\n';
    return 1;
  }
  std::cout << file << ": genus " << c.genus << ", " << c.border_loops << " border loops; " << c.cut_edges
            << " seam edges, length " << c.cut_length << ":";
  std::size_t shown = 0;
  for(auto e : edges(mesh))
    if(get(cut, e) && shown++ < 12) std::cout << ' ' << source(e, mesh) << '-' << target(e, mesh);
  std::cout << (shown > 12 ? " ...\n" : "\n");

  // the seam mesh keeps its own marks; add_seams() copies the cut into them
  Seam_edges seam_edges = mesh.add_property_map<Mesh::Edge_index, bool>("e:seam", false).first;
  Seam_vertices seam_vertices = mesh.add_property_map<Mesh::Vertex_index, bool>("v:seam", false).first;
  Seam_mesh seam_mesh(mesh, seam_edges, seam_vertices);
  MP::add_seams(seam_mesh, mesh, cut);
  std::cout << "seam mesh: " << MP::border_loops(seam_mesh).size() << " border loop of length " << c.border_length << '\n';

  // a mean value map onto a circle; the uv of a seam mesh's vertex is that of a halfedge of the mesh
  auto uv = mesh.add_property_map<Mesh::Halfedge_index, Kernel::Point_2>("h:uv").first;
  const MP::Result r = MP::barycentric_map(seam_mesh, uv, MP::parameters::weights(MP::Mean_value_weights{}));
  if(!r.validity) { // the map was not made
    std::cerr << r.message() << '\n';
    return 1;
  }
  std::cout << r.method << ": " << r.message() << ", " << r.validity->flipped_faces << " flipped faces, "
            << (r.is_bijective() ? "bijective" : "not bijective") << ", " << r.total_time() << " s\n";
  return r && r.is_bijective() ? 0 : 1;
}
