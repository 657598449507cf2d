// The extra cost of positional constraints in lscm(): the plain call against the same call with
// 10 hard constraints (5 vertices, 5 points inside faces), 10 soft ones (the same places) and
// all 20, on one open disk (default /tmp/disk103k.off). The targets are where the points land in
// the plain map, nudged by 0.01% of the layout size, a small fraction of a face there (a point
// pulled by a sizeable part of a face folds the faces around it), so that the maps stay valid.
// The four calls alternate, REPS rounds (default 5); the best wall time of each is printed with
// the largest residual of its hard and soft constraints and the status. With ONLY (0 plain, 1 hard,
// 2 soft, 3 both, -1 none), only that call runs, once, after the plain one that sets the targets:
// for instruction counts (valgrind --tool=callgrind), the difference with ONLY = -1.
// With --minimize-distortion first, the same for minimize_distortion() (symmetric Dirichlet,
// projected Newton): plain (from the mean-value map), 10 hard (5 vertices, 5 points in faces:
// every step factors), 10 soft and 10 hard vertices (pins: the steps keep the conjugate
// gradient on an earlier factorization), each constrained call starting from lscm() under its
// constraints, which the time includes.
//   ./constraints_benchmark [--minimize-distortion] [MESH [REPS [ONLY]]]
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Mesh_parameterization/IO/read_mesh.h>
#include <CGAL/Mesh_parameterization/free_border.h>
#include <CGAL/Mesh_parameterization/free_border/minimize_distortion.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <iterator>
#include <limits>
#include <string>
#include <vector>

namespace MP = CGAL::Mesh_parameterization;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
using Constraint = MP::Uv_constraint<Mesh>;

int main(int argc, char** argv)
{
  const bool md = argc > 1 && std::string(argv[1]) == "--minimize-distortion";
  if(md) --argc, ++argv;
  const std::string file = argc > 1 ? argv[1] : "/tmp/disk103k.off";
  const int reps = argc > 2 ? std::max(1, std::atoi(argv[2])) : 5;
  const int only = argc > 3 ? std::atoi(argv[3]) : 4; // 4: all of them
  Mesh mesh;
  if(MP::Outcome o = MP::IO::read_mesh(file, mesh); !o) {
    std::fprintf(stderr, "cannot read %s: %s\n", file.c_str(), o.message().c_str());
    return 1;
  }
  auto uv = mesh.add_property_map<Mesh::Vertex_index, Kernel::Point_2>("v:uv").first;
  if(!MP::lscm(mesh, uv)) return 1;
  double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};
  for(auto v : mesh.vertices())
    for(int a = 0; a < 2; ++a) lo[a] = std::min(lo[a], get(uv, v)[a]), hi[a] = std::max(hi[a], get(uv, v)[a]);
  const double size = std::hypot(hi[0] - lo[0], hi[1] - lo[1]);

  // places spread over the mesh: every (n/11)-th vertex and face
  std::vector<Constraint> hard, soft, both;
  const std::size_t nv = mesh.number_of_vertices(), nf = mesh.number_of_faces();
  for(int k = 1; k <= 5; ++k) {
    hard.push_back(Constraint::at_vertex(*std::next(mesh.vertices().begin(), long(k * nv / 11)), {0, 0}));
    hard.push_back(Constraint::in_face(*std::next(mesh.faces().begin(), long((k + 5) * nf / 11)), {0.2, 0.3, 0.5}, {0, 0}));
  }
  for(std::size_t k = 0; k < hard.size(); ++k) {
    const auto q = MP::constraint_landing(mesh, uv, hard[k]);
    hard[k].target = {q[0] + 1e-4 * size * std::cos(double(k)), q[1] + 1e-4 * size * std::sin(double(k))};
  }
  for(const auto& c : hard) soft.push_back(c.soft(1.));
  // for both: the soft ones at other places, a little apart from the hard ones
  for(auto c : soft) {
    if(c.on_vertex()) c.vertex = Mesh::Vertex_index(std::uint32_t(c.vertex) + 1);
    else c.face = Mesh::Face_index(std::uint32_t(c.face) + 1);
    const auto q = MP::constraint_landing(mesh, uv, c);
    c.target = {q[0] + 1e-4 * size, q[1]};
    both.push_back(c);
  }
  both.insert(both.end(), hard.begin(), hard.end());
  // for minimize_distortion(): 10 hard vertices, the 5 of `hard` and the next ones
  std::vector<Constraint> pins;
  for(const auto& c : hard) {
    if(!c.on_vertex()) continue;
    pins.push_back(c);
    auto d = c;
    d.vertex = Mesh::Vertex_index(std::uint32_t(c.vertex) + 7);
    const auto q = MP::constraint_landing(mesh, uv, d);
    d.target = {q[0] - 1e-4 * size, q[1]};
    pins.push_back(d);
  }

  const char* lscm_names[4] = {"plain lscm()", "10 hard", "10 soft", "10 hard + 10 soft"};
  const char* md_names[4] = {"plain minimize", "10 hard", "10 soft", "10 hard vertices"};
  const char* const* names = md ? md_names : lscm_names;
  const std::vector<Constraint>* sets[4] = {nullptr, &hard, &soft, md ? &pins : &both};
  auto call = [&](const std::vector<Constraint>* c) -> MP::Result {
    if(md)
      return c ? MP::Result(MP::minimize_distortion(mesh, uv, MP::parameters::constraints(*c)))
               : MP::Result(MP::minimize_distortion(mesh, uv));
    return c ? MP::lscm(mesh, uv, MP::parameters::constraints(*c)) : MP::lscm(mesh, uv);
  };
  double best[4];
  std::fill(best, best + 4, std::numeric_limits<double>::infinity());
  MP::Result last[4];
  if(only < 4) {
    if(only >= 0) {
      const MP::Result r = call(sets[only]);
      std::printf("%s: %s\n", names[only], std::string(MP::to_string(r.status())).c_str());
    }
    return 0;
  }
  for(int rep = 0; rep < reps; ++rep)
    for(int k = 0; k < 4; ++k) {
      const auto t0 = std::chrono::steady_clock::now();
      last[k] = call(sets[k]);
      best[k] = std::min(best[k], std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
      if(k > 0 && rep == reps - 1) {
        double h = 0, s = 0;
        const auto res = MP::constraint_residuals(mesh, uv, *sets[k]);
        for(std::size_t i = 0; i < res.size(); ++i) {
          double& largest = (*sets[k])[i].hard ? h : s;
          largest = std::max(largest, res[i] / size);
        }
        std::printf("%-20s residuals / layout size: hard %.2e, soft %.2e\n", names[k], h, s);
      }
    }
  std::printf("%s: %zu faces, best of %d alternated rounds (check_validity full)\n", file.c_str(), nf, reps);
  for(int k = 0; k < 4; ++k)
    std::printf("%-20s %8.3f s  %+6.1f%%  %s\n", names[k], best[k], 100 * (best[k] / best[0] - 1),
                std::string(MP::to_string(last[k].status())).c_str());
  return 0;
}
