// Angle space: abf_plus_plus() (Gauss-Newton, then Newton near the solution, on the reduced
// system of Sheffer et al. 2005) and
// abf() (Newton on the full KKT system) on the shared meshes, with lscm() on the same meshes.
//
//   angle_space_benchmark [filter]     only the meshes whose file name contains `filter`
//
// 1. The open disks: ABF++ wall time with check_validity(none) (best of 3 under 50K faces, one
//    run above), the wall time of the default call (full validity check), its iterations (of
//    which Newton steps), final
//    gradient norm, residuals of eqs. 5.1-5.3 (faces / planarity / sine rule), flipped faces and
//    overlapping pairs (default call), mean angle error and L2 stretch (distortion_metrics());
//    then lscm(): time (check_validity(none), same repetitions), angle error, flipped faces.
// 2. On nefertiti_9k.off and face.obj: the phases of that ABF++ run (Result::timings), and the time
//    of each step (one more run, with an iteration_callback).
// 3. Growth, one check_validity(none) run each: face.obj, stanford-bunny.obj (69K faces, five
//    border loops), face.obj Loop-subdivided once (136K) and twice (546K), camelhead.off
//    subdivided twice (363K), and nefertiti_100k.obj, which is closed (MANIFEST.md): it is cut
//    into a disk by cut_graph() and flattened as a CGAL::Seam_mesh (cut not timed).
// 4. abf() on the disks under 5K faces: time (best of 3, no check), iterations, gradient norm,
//    and the largest difference between its solved angles and those of ABF++ (corner_angle_map).
// Targets (issue): nefertiti_9k.off under 0.1 s, face.obj under 0.5 s, under 1 s at 70K faces,
// linear-ish growth up to 270K faces. All times are wall-clock, in one process.
#include "benchmark_common.h" // first: Surface_mesh's graph traits before Seam_mesh.h

#include <CGAL/Mesh_parameterization/solvers/suitesparse_tuning.h>
#include <CGAL/Mesh_parameterization/IO/read_mesh.h>
#include <CGAL/Mesh_parameterization/angle_space.h>
#include <CGAL/Mesh_parameterization/cutting/cut_graph.h>
#include <CGAL/Mesh_parameterization/free_border.h>
#include <CGAL/Mesh_parameterization/metrics/distortion_metrics.h>

#include <CGAL/Subdivision_method_3/subdivision_methods_3.h>
#include <CGAL/boost/graph/Seam_mesh.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace MP = CGAL::Mesh_parameterization;

// with the concurrency tag the unwrap tool passes, or the default one (mp_bench::sequential_wanted())
template <typename... Args>
auto run_abf_plus_plus(const Args&... args)
{
  return mp_bench::sequential_wanted() ? MP::abf_plus_plus<CGAL::Sequential_tag>(args...)
                                       : MP::abf_plus_plus<CGAL::Parallel_if_available_tag>(args...);
}
using namespace mp_bench; // Mesh (Surface_mesh of Simple_cartesian<double>), now_ms()

namespace {

const std::string folder = MP_SHARED_MESH_DIR;
std::string filter;

bool selected(const std::string& name) { return filter.empty() || name.find(filter) != std::string::npos; }

// The best wall-clock time (ms) of n calls of f(); `result` receives what the fastest call returned.
template <typename R, typename F>
double best_of(int n, R& result, F&& f)
{
  double best = -1;
  for(int k = 0; k < n; ++k) {
    const double t0 = now_ms();
    R r = f();
    const double t = now_ms() - t0;
    if(best < 0 || t < best) {
      best = t;
      result = std::move(r);
    }
  }
  return best;
}

int repetitions(const Mesh& m) { return m.number_of_faces() < 50000 ? 3 : 1; }

bool read(const std::string& name, Mesh& m)
{
  const MP::Result r = MP::IO::read_mesh(folder + "/" + name, m);
  if(!r) std::printf("| %s | (%s) |\n", name.c_str(), r.message().c_str());
  return bool(r);
}

Mesh subdivided(const Mesh& m, int times)
{
  Mesh copy = m;
  CGAL::Subdivision_method_3::Loop_subdivision(copy, CGAL::parameters::number_of_iterations(times));
  return copy;
}

std::string opt(const std::optional<std::size_t>& n) { return n ? std::to_string(*n) : std::string("-"); }

std::string status(const MP::Result& r) { return r ? "ok" : std::string(MP::to_string(r.status())); }

double ms_of_phase(const MP::Result& r, const std::string& name)
{
  double t = 0;
  for(const auto& p : r.outcome.timings) if(p.first == name) t += 1e3 * p.second;
  return t;
}

// Table 2: the phases of the best run, and the time of each Gauss-Newton step (gradient and step,
// from one more run with an iteration_callback) with the gradient norm after it.
struct Phase_run
{
  std::string name;
  MP::Angle_space_result r;
  std::vector<double> step_ms, gradient;
};
std::vector<Phase_run> phases;

template <typename Uv>
Phase_run steps_of(const std::string& name, const Mesh& m, Uv uv, const MP::Angle_space_result& best)
{
  Phase_run p{name, best, {}, {}};
  std::vector<double> at;
  const double t0 = now_ms();
  const MP::Angle_space_result r = run_abf_plus_plus(m, uv, MP::parameters::check_validity(MP::Validity_check::none)
    .iteration_callback([&](std::size_t, double g) { at.push_back(now_ms()); p.gradient.push_back(g); }));
  double last = t0 + 1e3 * (r.outcome.timings.at(0).second + r.outcome.timings.at(1).second); // after input checks and set-up
  for(double t : at) { p.step_ms.push_back(t - last); last = t; }
  return p;
}

// Table 1: one row per open disk.
void disk_row(const std::string& name)
{
  Mesh m;
  if(!read(name, m)) return;
  auto uv = m.add_property_map<VD, Point_2>("v:uv", Point_2(0, 0)).first;
  const int n = repetitions(m);
  MP::Angle_space_result fast, full;
  const double fast_ms = best_of(n, fast, [&] { return run_abf_plus_plus(m, uv, MP::parameters::check_validity(MP::Validity_check::none)); });
  const double full_ms = best_of(1, full, [&] { return run_abf_plus_plus(m, uv); });
  const MP::Distortion_metrics d = MP::distortion_metrics(m, uv);
  if(name == "nefertiti_9k.off" || name == "face.obj") phases.push_back(steps_of(name, m, uv, fast));

  MP::Result lf, ld;
  const double lscm_ms = best_of(n, lf, [&] { return MP::lscm(m, uv, MP::parameters::check_validity(MP::Validity_check::none)); });
  ld = MP::lscm(m, uv);
  const MP::Distortion_metrics dl = MP::distortion_metrics(m, uv);

  std::printf("| %s | %zu | %.1f | %.1f | %zu (%zu) | %.1e | %.0e / %.0e / %.0e | %s / %s | %.2f | %.4f | %s | %.1f | %.2f | %s / %s | %.4f |\n",
              name.c_str(), std::size_t(m.number_of_faces()), fast_ms, full_ms, full.iterations, full.newton_steps, full.gradient_norm,
              full.triangle_residual, full.planarity_residual, full.reconstruction_residual,
              opt(full.validity ? std::optional<std::size_t>(full.validity->flipped_faces) : std::nullopt).c_str(), opt(full.validity ? full.validity->overlapping_face_pairs : std::nullopt).c_str(), d.angle_error_degrees.mean,
              d.l2_stretch.rms, status(full).c_str(), lscm_ms, dl.angle_error_degrees.mean, opt(ld.validity ? std::optional<std::size_t>(ld.validity->flipped_faces) : std::nullopt).c_str(),
              opt(ld.validity ? ld.validity->overlapping_face_pairs : std::nullopt).c_str(), dl.l2_stretch.rms);
  std::fflush(stdout);
}

// Table 3: one ABF++ run without the validity check, on any mesh type and uv map.
template <typename TM, typename Uv>
void growth_row(const std::string& label, const TM& tm, Uv uv)
{
  MP::Angle_space_result r;
  const double ms = best_of(1, r, [&] { return run_abf_plus_plus(tm, uv, MP::parameters::check_validity(MP::Validity_check::none)); });
  const std::size_t faces = std::size_t(num_faces(tm));
  std::printf("| %s | %zu | %zu | %.2f | %.2f | %zu (%zu) | %.1e | %.2f | %.2f | %s |\n", label.c_str(), faces, r.unknowns,
              ms / 1e3, ms / 1e3 / (double(faces) / 1e5), r.iterations, r.newton_steps, r.gradient_norm,
              ms_of_phase(r, "iterations") / 1e3, (ms - ms_of_phase(r, "iterations")) / 1e3, status(r).c_str());
  std::fflush(stdout);
}

void growth_row(const std::string& label, const Mesh& m)
{
  Mesh copy = m; // a fresh uv property, the mesh unchanged
  auto uv = copy.add_property_map<VD, Point_2>("v:uv", Point_2(0, 0)).first;
  growth_row(label, copy, uv);
}

// nefertiti_100k.obj is closed: cut_graph() then a Seam_mesh (uv on the halfedges of the mesh).
void growth_row_cut(const std::string& name)
{
  Mesh m;
  if(!read(name, m)) return;
  using Seam_edges = Mesh::Property_map<Mesh::Edge_index, bool>;
  using Seam_vertices = Mesh::Property_map<VD, bool>;
  Seam_edges cut = m.add_property_map<Mesh::Edge_index, bool>("e:cut", false).first;
  const MP::Cut_result c = MP::cut_graph(m, cut);
  if(!c) { std::printf("| %s | cut_graph: %s |\n", name.c_str(), c.message().c_str()); return; }
  Seam_edges se = m.add_property_map<Mesh::Edge_index, bool>("e:seam", false).first;
  Seam_vertices sv = m.add_property_map<VD, bool>("v:seam", false).first;
  CGAL::Seam_mesh<Mesh, Seam_edges, Seam_vertices> seam(m, se, sv);
  MP::add_seams(seam, m, cut);
  auto uv = m.add_property_map<HD, Point_2>("h:uv", Point_2(0, 0)).first;
  growth_row(name + " (cut_graph, " + std::to_string(c.cut_edges) + " seam edges, Seam_mesh)", seam, uv);
}

// Table 4: abf() against abf_plus_plus(), both without the validity check.
void abf_row(const std::string& name)
{
  Mesh m;
  if(!read(name, m)) return;
  auto uv = m.add_property_map<VD, Point_2>("v:uv", Point_2(0, 0)).first;
  auto a_newton = m.add_property_map<HD, double>("h:abf", 0.).first;
  auto a_gauss = m.add_property_map<HD, double>("h:abf++", 0.).first;
  const auto none = MP::parameters::check_validity(MP::Validity_check::none);
  MP::Angle_space_result rn, rg;
  const double newton_ms = best_of(3, rn, [&] { return MP::abf(m, uv, none.corner_angle_map(a_newton)); });
  const double gauss_ms = best_of(3, rg, [&] { return run_abf_plus_plus(m, uv, none.corner_angle_map(a_gauss)); });
  double diff = 0;
  for(HD h : m.halfedges())
    if(!m.is_border(h)) diff = std::max(diff, std::abs(a_newton[h] - a_gauss[h]));
  std::printf("| %s | %zu | %zu | %.1f | %zu | %.1e | %s | %.2f | %zu | %.1e | %.1e |\n", name.c_str(),
              std::size_t(m.number_of_faces()), rn.unknowns, newton_ms, rn.iterations, rn.gradient_norm, status(rn).c_str(),
              gauss_ms, rg.iterations, rg.gradient_norm, diff);
  std::fflush(stdout);
}

} // namespace

int main(int argc, char** argv)
{
  if(mp_bench::tuning_wanted()) CGAL::Mesh_parameterization::tune_suitesparse_for_this_process();
  std::printf("# SuiteSparse tuning (tune_suitesparse_for_this_process()): %s\n",
              mp_bench::tuning_wanted() ? "on" : "off (MP_BENCH_UNTUNED)");
  std::printf("# concurrency tag: %s\n", mp_bench::sequential_wanted() ? "CGAL::Sequential_tag (MP_BENCH_SEQUENTIAL)"
                                                                      : "CGAL::Parallel_if_available_tag");
  if(argc > 1) filter = argv[1];
  print_blas_info();
  print_library_config();

  const std::vector<std::string> disks{"cat_head.obj", "blob.off", "nefertiti.off", "three_peaks.off",
                                       "hemisphere.obj", "mushroom.off", "nefertiti_9k.off", "maze.obj",
                                       "camelhead.off", "mannequin-devil.off", "face.obj"};
  std::printf("\n## ABF++ and LSCM on the open disks\n\n");
  std::printf("ABF++ ms: check_validity(none), best of 3 (1 run at >= 50K faces); full ms: the default call (full validity "
              "check), one run; its iterations (in brackets: of them Newton steps), gradient norm, residuals (faces / planarity / sine rule, radians and log), "
              "flipped / overlapping pairs, mean angle error (degrees) and L2 stretch; LSCM likewise.\n\n");
  std::printf("| mesh | faces | ABF++ ms | full ms | iter | gradient | residuals | flipped / overlaps | angle err ° | L2 | "
              "status | LSCM ms | LSCM angle err ° | LSCM flipped / overlaps | LSCM L2 |\n");
  std::printf("|---|---:|---:|---:|---:|---:|---|---|---:|---:|---|---:|---:|---|---:|\n");
  for(const auto& name : disks)
    if(selected(name)) disk_row(name);

  if(!phases.empty()) { // the same phases, in the same order, on every mesh
    std::printf("\n## ABF++ phases (ms, best check_validity(none) run)\n\n| phase |");
    for(const auto& p : phases) std::printf(" %s |", p.name.c_str());
    std::printf("\n|---|");
    for(std::size_t k = 0; k < phases.size(); ++k) std::printf("---:|");
    for(std::size_t i = 0; i < phases.front().r.outcome.timings.size(); ++i) {
      std::printf("\n| %s |", phases.front().r.outcome.timings[i].first.c_str());
      for(const auto& p : phases) std::printf(" %.1f |", i < p.r.outcome.timings.size() ? 1e3 * p.r.outcome.timings[i].second : 0.);
    }
    std::printf("\n| total |");
    for(const auto& p : phases) std::printf(" %.1f |", 1e3 * p.r.total_time());
    std::printf("\n| iterations, unknowns |");
    for(const auto& p : phases) std::printf(" %zu, %zu |", p.r.iterations, p.r.unknowns);
    std::size_t most = 0;
    for(const auto& p : phases) most = std::max(most, p.step_ms.size());
    for(std::size_t k = 0; k < most; ++k) {
      std::printf("\n| step %zu: ms (gradient after) |", k + 1);
      for(const auto& p : phases)
        k < p.step_ms.size() ? std::printf(" %.1f (%.1e) |", p.step_ms[k], p.gradient[k]) : std::printf(" |");
    }
    std::printf("\n\nsolver: %s. A step's time (another run, with an iteration_callback) covers the step and the next "
                "gradient; the first one also the first gradient.\n", phases.front().r.solver.c_str());
  }

  std::printf("\n## ABF++ growth (one check_validity(none) run each)\n\n");
  std::printf("| mesh | faces | unknowns | s | s per 100K faces | iter | gradient | iterations s | rest s | status |\n");
  std::printf("|---|---:|---:|---:|---:|---:|---:|---:|---:|---|\n");
  // by size: face.obj 34K, stanford-bunny 69K, nefertiti_100k 100K, face x1 136K, camelhead x2 363K, face x2 546K
  Mesh face, once;
  if(selected("face.obj") && read("face.obj", face)) {
    growth_row("face.obj", face);
    once = subdivided(face, 1);
  }
  Mesh bunny;
  if(selected("stanford-bunny.obj") && read("stanford-bunny.obj", bunny)) growth_row("stanford-bunny.obj (5 border loops)", bunny);
  if(selected("nefertiti_100k.obj")) growth_row_cut("nefertiti_100k.obj");
  if(!is_empty(once)) growth_row("face.obj, Loop x1", once);
  Mesh camel;
  if(selected("camelhead.off") && read("camelhead.off", camel)) growth_row("camelhead.off, Loop x2", subdivided(camel, 2));
  if(!is_empty(once)) growth_row("face.obj, Loop x2", subdivided(once, 1));

  std::printf("\n## ABF (Newton, full KKT system) vs ABF++ (check_validity(none), best of 3)\n\n");
  std::printf("| mesh | faces | ABF unknowns | ABF ms | ABF iter | ABF gradient | ABF status | ABF++ ms | ABF++ iter | "
              "ABF++ gradient | max \\|angle ABF - ABF++\\| |\n");
  std::printf("|---|---:|---:|---:|---:|---:|---|---:|---:|---:|---:|\n");
  for(const auto& name : {"cat_head.obj", "blob.off", "nefertiti.off", "three_peaks.off"})
    if(selected(name)) abf_row(name);
}
