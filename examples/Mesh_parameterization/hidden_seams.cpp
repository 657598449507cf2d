// Seams where nobody looks (Seamster, Sheffer & Hart 2002): cut_graph() opens the cow into a
// disk, vertex_visibility() says how much of the world sees each vertex, and seamster_cut()
// joins the cut to the most curved vertices by paths weighed by that visibility; the program
// prints the mean visibility along the seams without and with the weighing.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Mesh_parameterization/cutting/cut_graph.h>
#include <CGAL/Mesh_parameterization/cutting/seamster_cut.h>
#include <CGAL/Mesh_parameterization/cutting/vertex_visibility.h>

#include <iostream>
#include <string>

namespace MP = CGAL::Mesh_parameterization;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;

int main(int argc, char** argv)
{
  const std::string file = argc > 1 ? argv[1] : std::string(MP_DATA_DIR) + "/cow.off";
  Mesh mesh;
  if(!CGAL::IO::read_polygon_mesh(file, mesh)) {
    std::cerr << "cannot read " << file << '\n';
    return 1;
  }
  auto visibility = mesh.add_property_map<Mesh::Vertex_index, double>("v:visibility", 1.).first;
  if(MP::Outcome o = MP::vertex_visibility<CGAL::Parallel_tag>(mesh, visibility); !o) {
    std::cerr << o.message() << '\n';
    return 1;
  }
  // the mean visibility along the seams, per unit of length
  auto seen = [&](auto seams) {
    double sum = 0, length = 0;
    for(auto e : edges(mesh))
      if(get(seams, e)) {
        const double l = std::sqrt(CGAL::squared_distance(mesh.point(source(e, mesh)), mesh.point(target(e, mesh))));
        sum += l * 0.5 * (get(visibility, source(e, mesh)) + get(visibility, target(e, mesh)));
        length += l;
      }
    return sum / length;
  };
  for(bool hide : {false, true}) {
    auto seams = mesh.add_property_map<Mesh::Edge_index, bool>(hide ? "e:hidden" : "e:plain", false).first;
    MP::Cut_result c = MP::cut_graph(mesh, seams);
    if(c) c = hide ? MP::seamster_cut(mesh, seams, MP::parameters::vertex_visibility_map(visibility))
                   : MP::seamster_cut(mesh, seams);
    if(!c) {
      std::cerr << c.message() << '\n';
      return 1;
    }
    std::cout << (hide ? "weighed by visibility: " : "plain lengths:         ") << c.cut_edges << " seam edges, length "
              << c.cut_length << ", mean visibility along them " << seen(seams) << '\n';
  }
  return 0;
}
