// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// What hard vertex constraints do to minimize_distortion() (issue 34): the symmetric Dirichlet
// energy minimized under k vertices pinned where the unconstrained lscm() map puts them, and
// under k vertices pinned where the unconstrained minimizer itself puts them (targets that a
// valid map meets), with the iterations, the time, the final energy, the status and the largest
// constraint residual of each call.
//   pins_study MESH [MESH ...]
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Mesh_parameterization/free_border.h>
#include <CGAL/Mesh_parameterization/free_border/minimize_distortion.h>

#include <algorithm>
#include <chrono>
#include <iostream>
#include <iterator>
#include <vector>

namespace MP = CGAL::Mesh_parameterization;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
using Uv = Mesh::Property_map<Mesh::Vertex_index, Kernel::Point_2>;
using Constraint = MP::Uv_constraint<Mesh>;

// k vertices spread over the vertex order, pinned where `at` puts them
std::vector<Constraint> pins(const Mesh& mesh, const Uv& at, int k)
{
  std::vector<Constraint> cs;
  const std::size_t n = mesh.number_of_vertices();
  for(int i = 0; i < k; ++i) {
    const auto v = *std::next(mesh.vertices().begin(), std::ptrdiff_t((std::size_t(i) * n) / std::size_t(k) + n / std::size_t(2 * k)));
    cs.push_back(Constraint::at_vertex(v, {get(at, v).x(), get(at, v).y()}));
  }
  return cs;
}

int main(int argc, char** argv)
{
  for(int a = 1; a < argc; ++a) {
    Mesh mesh;
    if(!CGAL::IO::read_polygon_mesh(argv[a], mesh)) {
      std::cerr << "cannot read " << argv[a] << '\n';
      return 1;
    }
    Uv lscm_uv = mesh.add_property_map<Mesh::Vertex_index, Kernel::Point_2>("v:lscm").first;
    Uv sd_uv = mesh.add_property_map<Mesh::Vertex_index, Kernel::Point_2>("v:sd").first;
    Uv out = mesh.add_property_map<Mesh::Vertex_index, Kernel::Point_2>("v:out").first;
    MP::lscm(mesh, lscm_uv);
    const auto sd = MP::parameters::energy(MP::Symmetric_dirichlet_energy{}).maximum_iterations(300);
    const MP::Distortion_result free = MP::minimize_distortion(mesh, sd_uv, sd);
    std::cout << argv[a] << ": unconstrained " << free.status() << ", " << free.iterations << " iterations, energy "
              << free.energy << '\n';
    for(const char* frame : {"lscm", "minimizer"})
      for(int k : {1, 2, 3, 5, 8}) {
        const auto cs = pins(mesh, frame[0] == 'l' ? lscm_uv : sd_uv, k);
        const auto t0 = std::chrono::steady_clock::now();
        const MP::Distortion_result r = MP::minimize_distortion(mesh, out, sd.constraints(cs));
        const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        double miss = 0;
        for(double d : MP::constraint_residuals(mesh, out, cs)) miss = std::max(miss, d);
        std::cout << "  " << k << " pins at the " << frame << "'s places: " << r.status() << ", " << r.iterations
                  << " iterations, " << s << " s, energy " << r.energy << ", largest residual " << miss
                  << (r.is_bijective() ? ", bijective" : "") << '\n';
      }
  }
  return 0;
}
