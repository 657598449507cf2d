// A texture atlas puts the charts of a mesh, each mapped on its own, side by side in one square.
// Here the closed torus of data/ is segmented into charts, each chart is projected onto its own
// best plane (the uv of its corners: a per-corner map, so that a vertex on a chart border gets one
// uv per chart), and pack_charts() turns and moves the charts into [0,1]^2 at one scale, two
// texels apart at 1024 x 1024; the exact judge then checks the whole atlas.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Mesh_parameterization/packing.h>
#include <CGAL/Mesh_parameterization/segmentation.h>
#include <CGAL/Mesh_parameterization/validity/uv_validity.h>

#include <cmath>
#include <iostream>
#include <string>
#include <vector>

namespace MP = CGAL::Mesh_parameterization;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
using Vector_3 = Kernel::Vector_3;

int main(int argc, char** argv)
{
  const std::string file = argc > 1 ? argv[1] : std::string(MP_DATA_DIR) + "/torus.obj";
  Mesh mesh;
  if(!CGAL::IO::read_polygon_mesh(file, mesh)) {
    std::cerr << "cannot read " << file << '\n';
    return 1;
  }
  auto chart = mesh.add_property_map<Mesh::Face_index, std::size_t>("f:chart", 0).first;
  const MP::Segmentation_result charts = MP::segment_into_charts(mesh, chart);
  if(!charts) {
    std::cerr << charts.message() << '\n';
    return 1;
  }

  // each chart projected onto the plane of its area-weighted normal: its own frame
  std::vector<Vector_3> normal(charts.number_of_charts, Vector_3(0, 0, 0));
  for(auto f : mesh.faces()) {
    const auto h = mesh.halfedge(f);
    const auto& p = mesh.point(mesh.source(h));
    normal[chart[f]] += CGAL::cross_product(mesh.point(mesh.target(h)) - p, mesh.point(mesh.target(mesh.next(h))) - p);
  }
  auto uv = mesh.add_property_map<Mesh::Halfedge_index, Kernel::Point_2>("h:uv").first;
  for(auto f : mesh.faces()) {
    const Vector_3 n = normal[chart[f]] / std::sqrt(normal[chart[f]].squared_length());
    Vector_3 u = CGAL::cross_product(n, std::abs(n.x()) < 0.9 ? Vector_3(1, 0, 0) : Vector_3(0, 1, 0));
    u = u / std::sqrt(u.squared_length());
    const Vector_3 v = CGAL::cross_product(n, u);
    for(auto h : CGAL::halfedges_around_face(mesh.halfedge(f), mesh)) {
      const Vector_3 p = mesh.point(mesh.target(h)) - CGAL::ORIGIN;
      uv[h] = Kernel::Point_2(p * u, p * v);
    }
  }

  const MP::Packing_result r =
    MP::pack_charts(mesh, chart, uv, MP::parameters::atlas_resolution(1024).gutter(2));
  if(!r) {
    std::cerr << r.message() << '\n';
    return 1;
  }
  std::cout << file << ": " << r.message() << "; every chart scaled by " << r.scale << ", " << r.rotated_charts
            << " turned\n";
  const auto verdict = MP::check_uv_validity(mesh, uv);
  std::cout << "the atlas: " << verdict.flipped_faces.size() << " flipped faces, " << verdict.overlaps.size()
            << " overlapping face pairs, " << verdict.border_intersections.size() << " border intersections\n";
  return verdict.is_bijective() ? 0 : 1;
}
