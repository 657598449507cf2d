// Pictures of a uv map: an LSCM map of a mesh written as a textured OBJ, an SVG of the layout
// coloured by the shear of each face (flipped or overlapping faces in red) and a PNG of the
// mesh textured with a checkerboard from two views; then the OBJ is read back with its uv and
// judged again, as `unwrap --method evaluate` does for a layout made by any tool.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Mesh_parameterization/IO/read_mesh.h>
#include <CGAL/Mesh_parameterization/IO/render_textured_mesh.h>
#include <CGAL/Mesh_parameterization/IO/write_checkerboard_png.h>
#include <CGAL/Mesh_parameterization/IO/write_uv.h>
#include <CGAL/Mesh_parameterization/IO/write_uv_svg.h>
#include <CGAL/Mesh_parameterization/free_border/lscm.h>
#include <CGAL/Mesh_parameterization/metrics/distortion_metrics.h>
#include <CGAL/Mesh_parameterization/validity/uv_validity.h>

#include <iostream>
#include <string>

namespace MP = CGAL::Mesh_parameterization;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
using Point_2 = Kernel::Point_2;

int main(int argc, char** argv)
{
  const std::string file = argc > 1 ? argv[1] : std::string(MP_DATA_DIR) + "/nefertiti.off";
  Mesh mesh;
  if(MP::Outcome r = MP::IO::read_mesh(file, mesh); !r) {
    std::cerr << r.message() << '\n';
    return 1;
  }
  auto uv = mesh.add_property_map<Mesh::Vertex_index, Point_2>("v:uv").first;
  if(MP::Result r = MP::lscm(mesh, uv); !r) {
    std::cerr << r.message() << '\n';
    return 1;
  }
  // per-face shear for the colours, the faces at fault for the red
  auto distortion = mesh.add_property_map<Mesh::Face_index, MP::Face_distortion>("f:distortion").first;
  MP::distortion_metrics(mesh, uv, MP::parameters::face_distortion_map(distortion));
  auto shear = mesh.add_property_map<Mesh::Face_index, double>("f:shear").first;
  for(auto f : faces(mesh)) shear[f] = distortion[f].conformal_distortion;
  const auto invalid = MP::invalid_uv_faces(mesh, MP::check_uv_validity(mesh, uv));

  const bool written = MP::IO::write_uv_svg("uv_map_layout.svg", mesh, uv,
                                            MP::parameters::face_value_map(shear)
                                              .marked_faces(invalid)
                                              .svg_title("LSCM of " + file)
                                              .value_name("shear sigma1/sigma2")) &&
                       MP::IO::write_textured_views_png("uv_map_views.png", mesh, uv, mesh.points(), invalid) &&
                       MP::IO::write_checkerboard_png("checkerboard.png") &&
                       MP::IO::write_obj_with_uv("uv_map.obj", mesh, uv, mesh.points());
  if(!written) {
    std::cerr << "cannot write the pictures here\n";
    return 1;
  }

  // read the OBJ back, with the uv of every corner, and judge it again
  Mesh back;
  auto corner_uv = back.add_property_map<Mesh::Halfedge_index, Point_2>("h:uv").first;
  if(MP::Outcome r = MP::IO::read_obj_with_uv("uv_map.obj", back, corner_uv); !r) {
    std::cerr << r.message() << '\n';
    return 1;
  }
  const bool bijective = MP::is_bijective(back, corner_uv);
  std::cout << "wrote uv_map_layout.svg, uv_map_views.png, uv_map.obj; " << invalid.size()
            << " faces at fault; read back: " << (bijective ? "bijective" : "NOT bijective") << '\n';
  return bijective == invalid.empty() ? 0 : 1;
}
