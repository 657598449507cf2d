// Cutting into a disk: cut_graph() (tree-cotree, pruned, shortened), seamster_cut() (Sheffer & Hart 2002)
// and distortion_driven_cut() (Gu et al. 2002) on the shared meshes, with each cut's time (the tree cut
// best of 3, the others one run from the tree cut), seam edges and length. With --hidden, instead:
// vertex_visibility() (under Parallel_tag) and seamster_cut() weighed by it, with the mean
// visibility along the seams of the plain and the weighed Seamster cuts.
//
//   cutting_benchmark [mesh folder] [--no-gu] [--hidden]
//
// Target (issue 7): igea.off (269K faces, closed) cut in under 2 s on the 2-core machine.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <CGAL/Mesh_parameterization/IO/read_mesh.h>
#include <CGAL/Mesh_parameterization/cutting/cut_graph.h>
#include <CGAL/Mesh_parameterization/cutting/distortion_driven_cut.h>
#include <CGAL/Mesh_parameterization/cutting/seamster_cut.h>
#include <CGAL/Mesh_parameterization/cutting/vertex_visibility.h>

#include <boost/iterator/function_output_iterator.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <iterator>
#include <string>
#include <vector>

namespace MP = CGAL::Mesh_parameterization;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;

namespace {

double milliseconds_since(std::chrono::steady_clock::time_point t0)
{
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
}

// the table of --hidden
void hidden_seams(const std::string& folder, const std::vector<std::string>& files)
{
  std::printf("| mesh | faces | visibility ms | seamster ms | seamster + visibility ms | seam length plain -> weighed | "
              "mean visibility on the seams plain -> weighed |\n|---|---|---|---|---|---|---|\n");
  for(const auto& name : files) {
    Mesh mesh;
    if(!MP::IO::read_mesh(folder + "/" + name, mesh)) continue;
    auto visibility = mesh.add_property_map<Mesh::Vertex_index, double>("v:visibility", 1.).first;
    auto t0 = std::chrono::steady_clock::now();
    if(!MP::vertex_visibility<CGAL::Parallel_tag>(mesh, visibility)) continue;
    const double visibility_ms = milliseconds_since(t0);
    auto seen = [&](auto seams) {
      double sum = 0, length = 0;
      for(auto e : mesh.edges())
        if(seams[e]) {
          const double l = std::sqrt(CGAL::squared_distance(mesh.point(mesh.vertex(e, 0)), mesh.point(mesh.vertex(e, 1))));
          sum += l * 0.5 * (visibility[mesh.vertex(e, 0)] + visibility[mesh.vertex(e, 1)]);
          length += l;
        }
      return sum / length;
    };
    auto plain = mesh.add_property_map<Mesh::Edge_index, bool>("e:plain", false).first;
    auto weighed = mesh.add_property_map<Mesh::Edge_index, bool>("e:weighed", false).first;
    if(!MP::cut_graph(mesh, plain)) continue;
    for(auto e : mesh.edges()) weighed[e] = plain[e];
    t0 = std::chrono::steady_clock::now();
    const MP::Cut_result p = MP::seamster_cut(mesh, plain);
    const double plain_ms = milliseconds_since(t0);
    t0 = std::chrono::steady_clock::now();
    const MP::Cut_result w = MP::seamster_cut(mesh, weighed, MP::parameters::vertex_visibility_map(visibility));
    const double weighed_ms = milliseconds_since(t0);
    if(!p || !w) continue;
    std::printf("| %s | %zu | %.0f | %.0f | %.0f | %.4g -> %.4g | %.3f -> %.3f |\n", name.c_str(),
                std::size_t(mesh.number_of_faces()), visibility_ms, plain_ms, weighed_ms, p.cut_length, w.cut_length,
                seen(plain), seen(weighed));
    std::fflush(stdout);
  }
}

} // namespace

int main(int argc, char** argv)
{
  std::string folder = MP_SHARED_MESH_DIR;
  bool gu = true, hidden = false;
  for(int i = 1; i < argc; ++i) {
    if(std::strcmp(argv[i], "--no-gu") == 0) gu = false;
    else if(std::strcmp(argv[i], "--hidden") == 0) hidden = true;
    else folder = argv[i];
  }
  const std::vector<std::string> files{"cow.off", "bunny.off", "bear.off", "fertility.off", "punctured-torus.obj",
                                       "elephant-with-holes.off", "lion.off", "beetle.off", "camel_69k.off",
                                       "kitten.obj", "nefertiti_100k.obj", "igea.off"};
  if(hidden) {
    hidden_seams(folder, files);
    return 0;
  }
  std::printf("| mesh | faces | genus | loops | tree cut ms | seam edges | seam length | seamster ms | extremities | "
              "seamster seam edges | seamster length | gu ms | gu steps | gu seam edges | Linf stretch before -> after gu |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for(const auto& name : files) {
    Mesh mesh;
    if(!MP::IO::read_mesh(folder + "/" + name, mesh)) {
      std::printf("| %s | (not readable) |\n", name.c_str());
      continue;
    }
    auto seams = mesh.add_property_map<Mesh::Edge_index, bool>("e:seam", false).first;
    MP::Cut_result tree;
    double best = 1e300;
    for(int k = 0; k < 3; ++k) {
      const auto t0 = std::chrono::steady_clock::now();
      tree = MP::cut_graph(mesh, seams);
      best = std::min(best, std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    }
    if(!tree) {
      std::printf("| %s | %zu | %s |\n", name.c_str(), std::size_t(mesh.number_of_faces()), tree.message().c_str());
      continue;
    }
    std::printf("| %s | %zu | %zu | %zu | %.1f | %zu | %.4g |", name.c_str(), std::size_t(mesh.number_of_faces()),
                tree.genus, tree.border_loops, best, tree.cut_edges, tree.cut_length);
    {
      // Seamster from the tree cut, on a copy of its seams
      auto more = mesh.add_property_map<Mesh::Edge_index, bool>("e:seamster", false).first;
      for(auto e : mesh.edges()) more[e] = seams[e];
      std::size_t extremities = 0;
      const auto t0 = std::chrono::steady_clock::now();
      const MP::Cut_result s =
        MP::seamster_cut(mesh, more, MP::parameters::extremities_output(boost::make_function_output_iterator(
                                       [&](Mesh::Vertex_index) { ++extremities; })));
      const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
      if(s) std::printf(" %.0f | %zu | %zu | %.4g |", ms, extremities, s.cut_edges, s.cut_length);
      else std::printf(" %s | - | - | - |", s.message().c_str());
      mesh.remove_property_map(more);
    }
    if(gu) {
      std::vector<double> worst;
      const auto t0 = std::chrono::steady_clock::now();
      const MP::Cut_result g = MP::distortion_driven_cut(mesh, seams, MP::parameters::worst_stretch_output(std::back_inserter(worst)));
      const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
      if(g)
        std::printf(" %.0f | %zu | %zu | %.4g -> %.4g |\n", ms, g.steps, g.cut_edges, worst.front(), worst.back());
      else
        std::printf(" %s | - | - | - |\n", g.message().c_str());
    } else {
      std::printf(" - | - | - | - |\n");
    }
    std::fflush(stdout);
  }
}
