// What CGAL 5.5.1's examples/Surface_mesh_parameterization/lscm.cpp does, with CGAL's own
// Surface_mesh_parameterization: a Surface_mesh read from a file, seams read from a selection
// file into a Seam_mesh, LSCM with two pinned vertices (Two_vertices_parameterizer_3) from the
// longest border, the uv written as an OFF file. The reference of ../compile_cost.sh.
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/Seam_mesh.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Surface_mesh_parameterization/IO/File_off.h>
#include <CGAL/Surface_mesh_parameterization/LSCM_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/Two_vertices_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/parameterize.h>

#include <cstdlib>
#include <fstream>
#include <iostream>

using Kernel = CGAL::Simple_cartesian<double>;
using Surface = CGAL::Surface_mesh<Kernel::Point_3>;
using Surface_edge = boost::graph_traits<Surface>::edge_descriptor;
using Surface_halfedge = boost::graph_traits<Surface>::halfedge_descriptor;
using Surface_vertex = boost::graph_traits<Surface>::vertex_descriptor;
using Seam_edges = Surface::Property_map<Surface_edge, bool>;
using Seam_vertices = Surface::Property_map<Surface_vertex, bool>;
using Mesh = CGAL::Seam_mesh<Surface, Seam_edges, Seam_vertices>;
namespace SMP = CGAL::Surface_mesh_parameterization;

int main(int argc, char** argv)
{
  if(argc < 3) return EXIT_FAILURE;
  Surface sm;
  if(!CGAL::IO::read_polygon_mesh(argv[1], sm)) return EXIT_FAILURE;
  Seam_edges seam_edges = sm.add_property_map<Surface_edge, bool>("e:on_seam", false).first;
  Seam_vertices seam_vertices = sm.add_property_map<Surface_vertex, bool>("v:on_seam", false).first;
  Mesh mesh(sm, seam_edges, seam_vertices);
  if(mesh.add_seams(argv[2]) == Surface_halfedge()) std::cerr << "no seams\n";
  auto uv = sm.add_property_map<Surface_halfedge, Kernel::Point_2>("h:uv").first;
  const auto border = CGAL::Polygon_mesh_processing::longest_border(mesh).first;
  using Parameterizer = SMP::LSCM_parameterizer_3<Mesh, SMP::Two_vertices_parameterizer_3<Mesh>>;
  if(SMP::parameterize(mesh, Parameterizer(), border, uv) != SMP::OK) return EXIT_FAILURE;
  std::ofstream out("result.off");
  SMP::IO::output_uvmap_to_off(mesh, border, uv, out);
  return EXIT_SUCCESS;
}
