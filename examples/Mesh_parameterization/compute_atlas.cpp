// A texture atlas of a closed mesh: compute_atlas() cuts the cow (closed, genus 0) into charts,
// maps each with ABF++, splits the charts whose map is not bijective or too stretched, scales
// them to one texel density, packs them into the unit square, and judges the whole atlas with
// exact predicates. The OBJ it writes has one vt per chart corner.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Mesh_parameterization/IO/write_uv.h>
#include <CGAL/Mesh_parameterization/atlas.h>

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

  // the chart of every face, and the uv of every face corner (a halfedge and its face)
  auto chart = mesh.add_property_map<Mesh::Face_index, std::size_t>("f:chart", 0).first;
  auto uv = mesh.add_property_map<Mesh::Halfedge_index, Kernel::Point_2>("h:uv").first;
  const MP::Atlas_result r =
    MP::compute_atlas<CGAL::Parallel_tag>(mesh, chart, uv, MP::parameters::atlas_resolution(1024).gutter(2.));
  if(!r) {
    std::cerr << file << ": " << r.message() << '\n';
    return 1;
  }
  std::cout << file << ": " << r.message() << "\n  " << r.segmentation.number_of_charts
            << " charts from the segmentation, " << r.splits_for_validity + r.splits_for_stretch << " splits, "
            << r.fallback_charts << " charts by LSCM; seams " << r.seam_length << ", "
            << (r.is_bijective() ? "bijective" : "NOT bijective") << '\n';
  const std::string out = argc > 2 ? argv[2] : "cow_atlas.obj";
  if(!MP::IO::write_obj_with_uv(out, mesh, uv, mesh.points())) {
    std::cerr << "cannot write " << out << '\n';
    return 1;
  }
  std::cout << "  written to " << out << '\n';
  return 0;
}
