// Least squares conformal map under positional constraints (course §6.2): as when a texture's
// feature points must land on given points of a mesh. Two vertices and one point inside a face
// are sent exactly (hard) to where a picture wants them, one more point only approximately
// (soft). No pins are needed: the constraints fix the position, orientation and size of the map.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Mesh_parameterization/free_border.h>

#include <array>
#include <cmath>
#include <iostream>
#include <iterator>
#include <string>
#include <vector>

namespace MP = CGAL::Mesh_parameterization;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
using Constraint = MP::Uv_constraint<Mesh>;

int main(int argc, char** argv)
{
  const std::string file = argc > 1 ? argv[1] : std::string(MP_DATA_DIR) + "/nefertiti.off";
  Mesh mesh;
  if(!CGAL::IO::read_polygon_mesh(file, mesh) || mesh.number_of_faces() < 2) {
    std::cerr << "cannot read " << file << '\n';
    return 1;
  }
  auto uv = mesh.add_property_map<Mesh::Vertex_index, Kernel::Point_2>("v:uv").first;

  // the plain map first, to pick targets a picture could ask for: where the points land in it,
  // scaled to the unit square and nudged a little
  MP::Result r = MP::lscm(mesh, uv);
  if(!r) {
    std::cerr << r.message() << '\n';
    return 1;
  }
  double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};
  for(auto v : mesh.vertices())
    for(int a = 0; a < 2; ++a) lo[a] = std::min(lo[a], get(uv, v)[a]), hi[a] = std::max(hi[a], get(uv, v)[a]);
  const double size = std::max(hi[0] - lo[0], hi[1] - lo[1]);
  auto picture_point = [&](const Constraint& c, double du, double dv) {
    const auto q = MP::constraint_landing(mesh, uv, c);
    return std::array<double, 2>{(q[0] - lo[0]) / size + du, (q[1] - lo[1]) / size + dv};
  };
  const auto vertex_a = *std::next(mesh.vertices().begin(), mesh.number_of_vertices() / 7);
  const auto vertex_b = *std::next(mesh.vertices().begin(), 2 * mesh.number_of_vertices() / 3);
  const auto face_c = *std::next(mesh.faces().begin(), mesh.number_of_faces() / 5);
  const auto face_d = *std::next(mesh.faces().begin(), 3 * mesh.number_of_faces() / 4);
  std::vector<Constraint> constraints = {Constraint::at_vertex(vertex_a, {0, 0}), Constraint::at_vertex(vertex_b, {0, 0}),
                                         Constraint::in_face(face_c, {0.2, 0.3, 0.5}, {0, 0}),
                                         Constraint::in_face(face_d, {1. / 3, 1. / 3, 1. / 3}, {0, 0}).soft(10.)};
  const double nudge[4][2] = {{0.002, 0}, {0, 0.002}, {-0.002, 0.001}, {0.003, 0.003}};
  for(std::size_t k = 0; k < constraints.size(); ++k)
    constraints[k].target = picture_point(constraints[k], nudge[k][0], nudge[k][1]);

  r = MP::lscm(mesh, uv, MP::parameters::constraints(constraints));
  std::cout << r.method << ": " << r.status() << ", " << r.total_time() << " s\n";
  if(r.status() != MP::Status::Success && r.status() != MP::Status::Constraints_fold) {
    std::cerr << r.message() << '\n';
    return 1;
  }
  // each constraint's distance from its target; the hard ones are met to rounding
  const std::vector<double> residuals = MP::constraint_residuals(mesh, uv, constraints);
  bool hard_met = true;
  for(std::size_t k = 0; k < constraints.size(); ++k) {
    std::cout << "constraint " << k << (constraints[k].hard ? " (hard)" : " (soft)") << ": residual " << residuals[k] << '\n';
    hard_met = hard_met && (!constraints[k].hard || residuals[k] <= 1e-9);
  }
  if(r.status() == MP::Status::Constraints_fold) std::cout << r.message() << '\n';
  return hard_met && r.is_bijective() ? 0 : 1;
}
