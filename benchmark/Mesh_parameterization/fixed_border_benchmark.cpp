// Fixed-border parameterization benchmark: CGAL::Mesh_parameterization::barycentric_map() against
//   (1) the same method of CGAL 5.5.1's Surface_mesh_parameterization (SMP), with its defaults:
//       Barycentric_mapping_parameterizer_3 (Tutte, uniform weights),
//       Discrete_conformal_map_parameterizer_3 (discrete harmonic = cotangent weights),
//       Mean_value_coordinates_parameterizer_3,
//       each with Circular_border_arc_length_parameterizer_3 and Eigen BiCGSTAB + IncompleteLUT
//       (CGAL::Eigen_solver_traits, SMP's default), called through SMP::parameterize() with the
//       border halfedge of PMP::longest_border() (both timed, as a user would call it);
//   (2) a bare assembly + factorization + solve of the same matrix (benchmark_common.h):
//       circle border by arc length, per-halfedge weights, direct CSC fill, then
//       CHOLMOD supernodal LLT with AMD ordering forced (symmetric weights) or UMFPACK LU with its
//       default ordering (non-symmetric weights) -- the fastest solvers of solver_study.cpp.
//
// What is timed (wall clock, ms):
//   ours : the full call barycentric_map(mesh, uv, weights(W).check_validity(false))
//          (input checks + border + assembly + factorization + solve + writing uv), best of --reps;
//          then one default call (check_validity on) whose "validity" phase -- writing uv and
//          counting flipped / degenerate uv faces with exact predicates -- is reported apart.
//   CGAL : longest_border() + parameterize(), best of --reps.
//   bare : border + weights + CSC fill + CHOLMOD analyze/factorize (or UMFPACK) + solve, best of --reps.
//   Meshes of more than --large faces (default 200,000; the generated disk) are run once.
// Peak memory: every configuration (ours, CGAL, bare for one method on one mesh) runs in a forked
//   child; the reported figure is the child's ru_maxrss, which includes the mesh (and everything
//   else the parent process had resident when it forked: the parent holds only the current mesh).
//   The mesh-only RSS of the parent is printed per mesh for reference.
// Correctness: the ours and bare children write their uv into shared memory; the table gives the
//   largest |uv_ours - uv_bare| over the vertices.
//
// Usage:
//   fixed_border_benchmark [--meshes DIR] [--files a.off,b.obj,...] [--disk-rings N (408 -> 998,784
//     faces; 0 = no disk)] [--quick (no disk)] [--methods tutte,harmonic,mvc,chord,wachspress,shape]
//     [--reps 5] [--large 200000] [--skip-cgal-large] [--no-cgal] [--no-bare]

#include <CGAL/Mesh_parameterization/solvers/suitesparse_tuning.h>
#include <CGAL/Mesh_parameterization/fixed_border.h>
#include <CGAL/Mesh_parameterization/metrics/distortion_metrics.h>
#include <CGAL/Mesh_parameterization/validity/uv_validity.h>

#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Surface_mesh_parameterization/Barycentric_mapping_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/Discrete_conformal_map_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/Mean_value_coordinates_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/parameterize.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <Eigen/CholmodSupport>
#include <Eigen/UmfPackSupport>

#include "benchmark_common.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <malloc.h>
#include <sys/mman.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

namespace MP = CGAL::Mesh_parameterization;

// with the concurrency tag the unwrap tool passes, or the default one (mp_bench::sequential_wanted())
template <typename... Args>
auto run_barycentric_map(const Args&... args)
{
  return mp_bench::sequential_wanted() ? MP::barycentric_map<CGAL::Sequential_tag>(args...)
                                       : MP::barycentric_map<CGAL::Parallel_if_available_tag>(args...);
}
namespace SMP = CGAL::Surface_mesh_parameterization;
using namespace mp_bench;

// ------------------------------------------------------------------ child runs

// What a child sends back to the parent (plain bytes through a pipe).
struct Report
{
  int ok = 0;
  double ms = -1;                 // best wall-clock time of the timed call
  int nph = 0;
  char ph_name[10][32] = {};
  double ph_ms[10] = {};          // phases of the best run
  char solver[96] = "";
  long flipped = -1, degenerate = -1;
  double check_ms = -1;           // validity phase of the default run (ours)
  double default_ms = -1;         // wall-clock time of the default run (ours)
  long overlaps = -1;             // overlapping face pairs found by the judge
  double l2_stretch = -1, conformal_mean = -1, angle_error_deg = -1; // distortion_metrics()
  double metrics_ms = -1;         // time of distortion_metrics()
  char msg[256] = "";

  // the judges' verdict and figures on a uv map (ours and CGAL's alike)
  template <typename Uv>
  void judge(const Mesh& mesh, const Uv& uv)
  {
    const auto v = MP::check_uv_validity(mesh, uv);
    flipped = long(v.flipped_faces.size());
    degenerate = long(v.degenerate_faces.size());
    overlaps = long(v.overlaps.size());
    const double t0 = now_ms();
    const MP::Distortion_metrics m = MP::distortion_metrics(mesh, uv);
    metrics_ms = now_ms() - t0;
    l2_stretch = m.l2_stretch.rms;
    conformal_mean = m.conformal_distortion.mean;
    angle_error_deg = m.angle_error_degrees.mean;
  }

  void add_phase(const char* n, double t)
  {
    if(nph >= 10) return;
    std::snprintf(ph_name[nph], sizeof ph_name[nph], "%s", n);
    ph_ms[nph++] = t;
  }
  double phase(const char* n) const
  {
    for(int i = 0; i < nph; ++i)
      if(std::strcmp(ph_name[i], n) == 0) return ph_ms[i];
    return -1;
  }
};

struct Child_result
{
  Report rep;
  double peak_mb = -1;
  bool crashed = false;
  int status = 0;
};

static Child_result run_in_child(const std::function<Report()>& f)
{
  Child_result cr;
  std::fflush(stdout);
  int fd[2];
  if(pipe(fd) != 0) { std::perror("pipe"); std::exit(1); }
  const pid_t pid = fork();
  if(pid < 0) { std::perror("fork"); std::exit(1); }
  if(pid == 0) {
    close(fd[0]);
    Report r = f();
    const char* p = reinterpret_cast<const char*>(&r);
    std::size_t left = sizeof r;
    while(left > 0) {
      const ssize_t k = write(fd[1], p, left);
      if(k <= 0) break;
      p += k;
      left -= std::size_t(k);
    }
    close(fd[1]);
    _exit(0);
  }
  close(fd[1]);
  std::size_t got = 0;
  char* p = reinterpret_cast<char*>(&cr.rep);
  while(got < sizeof(Report)) {
    const ssize_t k = read(fd[0], p + got, sizeof(Report) - got);
    if(k <= 0) break;
    got += std::size_t(k);
  }
  close(fd[0]);
  struct rusage ru;
  wait4(pid, &cr.status, 0, &ru);
  cr.peak_mb = ru.ru_maxrss / 1024.0;
  if(got != sizeof(Report)) {
    cr.crashed = true;
    cr.rep = Report();
    std::snprintf(cr.rep.msg, sizeof cr.rep.msg, "child crashed (status %d)", cr.status);
  }
  return cr;
}

// Shared (parent + children) array of 2 doubles per vertex, for comparing solutions.
struct Shared_uv
{
  double* data = nullptr;
  std::size_t n = 0;
  explicit Shared_uv(std::size_t nv) : n(2 * nv)
  {
    void* p = mmap(nullptr, std::max<std::size_t>(n, 1) * sizeof(double), PROT_READ | PROT_WRITE,
                   MAP_SHARED | MAP_ANONYMOUS, -1, 0);
    if(p == MAP_FAILED) { std::perror("mmap"); std::exit(1); }
    data = static_cast<double*>(p);
    std::fill(data, data + n, std::nan(""));
  }
  ~Shared_uv() { munmap(data, std::max<std::size_t>(n, 1) * sizeof(double)); }
  Shared_uv(const Shared_uv&) = delete;
  Shared_uv& operator=(const Shared_uv&) = delete;
};

// ------------------------------------------------------------------ methods

struct Method
{
  std::string key;       // command-line name
  std::string label;     // table label
  int cgal = -1;         // 0 Tutte, 1 discrete conformal, 2 mean value, -1 none
  std::optional<Weights> bare;
};

static const std::vector<Method>& all_methods()
{
  static const std::vector<Method> m = {
    {"tutte", "Tutte (uniform)", 0, Weights::Uniform},
    {"harmonic", "discrete harmonic", 1, Weights::Cotan},
    {"mvc", "mean value", 2, Weights::MeanValue},
    {"chord", "chord", -1, Weights::Chord},
    {"wachspress", "Wachspress", -1, Weights::Wachspress},
    {"shape", "shape-preserving", -1, std::nullopt},
  };
  return m;
}

template <typename F>
static void with_weights(const std::string& key, F&& f)
{
  if(key == "tutte") f(MP::Uniform_weights{});
  else if(key == "harmonic") f(MP::Discrete_harmonic_weights{});
  else if(key == "mvc") f(MP::Mean_value_weights{});
  else if(key == "chord") f(MP::Chord_weights{});
  else if(key == "wachspress") f(MP::Wachspress_weights{});
  else if(key == "shape") f(MP::Shape_preserving_weights{});
}

// ours: the full call, check_validity(false), best of reps; then one default call.
static Report run_ours(Mesh& mesh, const std::string& key, int reps, double* uv_out)
{
  Report rep;
  with_weights(key, [&](auto w) {
    auto uv = mesh.add_property_map<VD, Point_2>("v:bench_uv", Point_2(0, 0)).first;
    MP::Result best;
    for(int k = 0; k < reps; ++k) {
      const double t0 = now_ms();
      MP::Result r = run_barycentric_map(mesh, uv, MP::parameters::weights(w).check_validity(false));
      const double t = now_ms() - t0;
      if(!r) {
        std::snprintf(rep.msg, sizeof rep.msg, "%s: %s", std::string(MP::to_string(r.status())).c_str(),
                      r.message().c_str());
        return;
      }
      if(rep.ms < 0 || t < rep.ms) {
        rep.ms = t;
        best = r;
      }
    }
    rep.ok = 1;
    std::snprintf(rep.solver, sizeof rep.solver, "%s", best.solver.c_str());
    double sum = 0;
    for(const auto& p : best.outcome.timings) {
      rep.add_phase(p.first.c_str(), 1e3 * p.second);
      sum += 1e3 * p.second;
    }
    rep.add_phase("other", rep.ms - sum); // writing uv, call overhead
    if(uv_out) {
      std::size_t i = 0;
      for(VD v : mesh.vertices()) {
        uv_out[2 * i] = get(uv, v).x();
        uv_out[2 * i + 1] = get(uv, v).y();
        ++i;
      }
    }
    // the default call, with the flip check
    const double t0 = now_ms();
    MP::Result r = run_barycentric_map(mesh, uv, MP::parameters::weights(w));
    rep.default_ms = now_ms() - t0;
    for(const auto& p : r.outcome.timings)
      if(p.first == "validity") rep.check_ms = 1e3 * p.second;
    rep.judge(mesh, uv);
  });
  return rep;
}

// CGAL SMP with its defaults.
template <typename Parameterizer>
static Report run_cgal_with(Mesh& mesh, int reps, const char* name)
{
  Report rep;
  auto uv = mesh.add_property_map<VD, Point_2>("v:bench_cgal_uv", Point_2(0, 0)).first;
  for(int k = 0; k < reps; ++k) {
    const double t0 = now_ms();
    const HD bhd = CGAL::Polygon_mesh_processing::longest_border(mesh).first;
    Parameterizer parameterizer;
    const SMP::Error_code err = SMP::parameterize(mesh, parameterizer, bhd, uv);
    const double t = now_ms() - t0;
    if(err != SMP::OK) {
      std::snprintf(rep.msg, sizeof rep.msg, "CGAL error: %s", SMP::get_error_message(err));
      return rep;
    }
    if(rep.ms < 0 || t < rep.ms) rep.ms = t;
  }
  rep.ok = 1;
  std::snprintf(rep.solver, sizeof rep.solver, "%s", name);
  rep.judge(mesh, uv);
  return rep;
}

static Report run_cgal(Mesh& mesh, int which, int reps)
{
  switch(which) {
    case 0: return run_cgal_with<SMP::Barycentric_mapping_parameterizer_3<Mesh>>(mesh, reps, "BiCGSTAB+ILUT");
    case 1: return run_cgal_with<SMP::Discrete_conformal_map_parameterizer_3<Mesh>>(mesh, reps, "BiCGSTAB+ILUT");
    case 2: return run_cgal_with<SMP::Mean_value_coordinates_parameterizer_3<Mesh>>(mesh, reps, "BiCGSTAB+ILUT");
  }
  return Report();
}

// bare: border + assembly + factorization + solve.
static Report run_bare(const Mesh& mesh, Weights wt, int reps, double* uv_out)
{
  Report rep;
  DenseMat X;
  Border keep;
  for(int k = 0; k < reps; ++k) {
    const double t0 = now_ms();
    Border bd = map_border(mesh);
    const double t1 = now_ms();
    System S = assemble(mesh, bd, wt);
    const double t2 = now_ms();
    double t3, t4;
    const char* solver;
    // the limits the library's CHOLMOD traits set in a tuned process (one thread), so that
    // ours/bare compares the work done and not the settings
    if(is_symmetric(wt)) {
      MP::internal::Scoped_solver_threads one_thread(1);
      Eigen::CholmodSupernodalLLT<SpMat, Eigen::Lower> s;
      s.cholmod().nmethods = 1;
      s.cholmod().method[0].ordering = CHOLMOD_AMD;
      s.cholmod().postorder = 1;
      s.analyzePattern(S.A);
      s.factorize(S.A);
      t3 = now_ms();
      if(s.info() != Eigen::Success) { std::snprintf(rep.msg, sizeof rep.msg, "CHOLMOD failed"); return rep; }
      X = s.solve(S.B);
      t4 = now_ms();
      solver = "CHOLMOD supernodal LLT (AMD)";
    } else {
      Eigen::UmfPackLU<SpMat> s;
      s.analyzePattern(S.A);
      s.factorize(S.A);
      t3 = now_ms();
      if(s.info() != Eigen::Success) { std::snprintf(rep.msg, sizeof rep.msg, "UMFPACK failed"); return rep; }
      X = s.solve(S.B);
      t4 = now_ms();
      solver = "UMFPACK LU";
    }
    const double t = t4 - t0;
    if(rep.ms < 0 || t < rep.ms) {
      rep.ms = t;
      rep.nph = 0;
      rep.add_phase("border", t1 - t0);
      rep.add_phase("assembly", t2 - t1);
      rep.add_phase("factorization", t3 - t2);
      rep.add_phase("solve", t4 - t3);
      std::snprintf(rep.solver, sizeof rep.solver, "%s", solver);
    }
    if(k + 1 == reps) keep = std::move(bd);
  }
  rep.ok = 1;
  if(uv_out) {
    std::size_t i = 0;
    for(VD v : mesh.vertices()) {
      const int j = keep.idx[v];
      uv_out[2 * i] = j >= 0 ? X(j, 0) : keep.u[v];
      uv_out[2 * i + 1] = j >= 0 ? X(j, 1) : keep.v[v];
      ++i;
    }
  }
  return rep;
}

// ------------------------------------------------------------------ report

struct Row
{
  std::string mesh;
  std::size_t faces = 0;
  std::string method;
  bool has_cgal = false, has_bare = false;
  Child_result ours, cgal, bare;
  double max_diff = -1;
};

static std::string fmt(double x, const char* f = "%.1f")
{
  if(x < 0) return "–";
  char b[64];
  std::snprintf(b, sizeof b, f, x);
  return b;
}

static std::string fmt_ms(double x)
{
  if(x < 0) return "–";
  return fmt(x, x < 10 ? "%.2f" : x < 100 ? "%.1f" : "%.0f");
}

static std::vector<std::string> split(const std::string& s)
{
  std::vector<std::string> out;
  std::stringstream ss(s);
  std::string item;
  while(std::getline(ss, item, ','))
    if(!item.empty()) out.push_back(item);
  return out;
}

int main(int argc, char** argv)
{
  if(mp_bench::tuning_wanted()) CGAL::Mesh_parameterization::tune_suitesparse_for_this_process();
  std::printf("# SuiteSparse tuning (tune_suitesparse_for_this_process()): %s\n",
              mp_bench::tuning_wanted() ? "on" : "off (MP_BENCH_UNTUNED)");
  std::printf("# concurrency tag: %s\n", mp_bench::sequential_wanted() ? "CGAL::Sequential_tag (MP_BENCH_SEQUENTIAL)"
                                                                      : "CGAL::Parallel_if_available_tag");
  std::string dir = "/work/shared/data/meshes";
  std::vector<std::string> files = {"cat_head.obj",   "blob.off",      "nefertiti.off",    "three_peaks.off",
                                    "hemisphere.obj", "mushroom.off",  "nefertiti_9k.off", "maze.obj",
                                    "camelhead.off",  "mannequin-devil.off", "face.obj"};
  std::vector<std::string> methods = {"tutte", "harmonic", "mvc", "chord", "wachspress", "shape"};
  int rings = 408, reps = 5;
  std::size_t large = 200000;
  bool skip_cgal_large = false, no_cgal = false, no_bare = false;
  for(int a = 1; a < argc; ++a) {
    const std::string s = argv[a];
    auto next = [&]() -> std::string {
      if(a + 1 >= argc) { std::fprintf(stderr, "%s needs a value\n", s.c_str()); std::exit(2); }
      return argv[++a];
    };
    if(s == "--meshes") dir = next();
    else if(s == "--files") files = split(next());
    else if(s == "--disk-rings") rings = std::atoi(next().c_str());
    else if(s == "--quick") rings = 0;
    else if(s == "--methods") methods = split(next());
    else if(s == "--reps") reps = std::max(1, std::atoi(next().c_str()));
    else if(s == "--large") large = std::size_t(std::atol(next().c_str()));
    else if(s == "--skip-cgal-large") skip_cgal_large = true;
    else if(s == "--no-cgal") no_cgal = true;
    else if(s == "--no-bare") no_bare = true;
    else {
      std::fprintf(stderr,
                   "usage: %s [--meshes DIR] [--files a,b,...] [--disk-rings N] [--quick] "
                   "[--methods tutte,harmonic,mvc,chord,wachspress,shape] [--reps N] [--large F] "
                   "[--skip-cgal-large] [--no-cgal] [--no-bare]\n",
                   argv[0]);
      return 2;
    }
  }
  for(const std::string& m : methods)
    if(std::none_of(all_methods().begin(), all_methods().end(), [&](const Method& x) { return x.key == m; })) {
      std::fprintf(stderr, "unknown method %s\n", m.c_str());
      return 2;
    }

  std::printf("# fixed_border_benchmark: CGAL %s, Eigen %d.%d.%d, reps %d (meshes > %zu faces: 1)\n",
              CGAL_VERSION_STR, EIGEN_WORLD_VERSION, EIGEN_MAJOR_VERSION, EIGEN_MINOR_VERSION, reps, large);
  print_blas_info();
  print_library_config();

  std::vector<std::string> inputs;
  for(const auto& f : files) inputs.push_back(dir + "/" + f);
  if(rings > 0) inputs.push_back("");  // the generated disk

  std::vector<Row> rows;
  for(const std::string& path : inputs) {
    malloc_trim(0);
    Mesh mesh;
    std::string mname;
    const double t0 = now_ms();
    if(path.empty()) {
      mesh = make_disk(rings);
      mname = "disk(" + std::to_string(rings) + ")";
    } else {
      mname = path.substr(path.find_last_of('/') + 1);
      if(!CGAL::IO::read_polygon_mesh(path, mesh) || mesh.is_empty()) {
        std::printf("# %s: cannot read, skipped\n", path.c_str());
        continue;
      }
    }
    const double t1 = now_ms();
    const std::size_t nf = mesh.number_of_faces();
    const bool is_large = nf > large;
    const int r = is_large ? 1 : reps;
    std::printf("# mesh %s: V=%zu F=%zu (load %.0f ms), parent RSS with the mesh %.0f MB\n", mname.c_str(),
                std::size_t(mesh.number_of_vertices()), nf, t1 - t0, current_rss_kb() / 1024.0);
    Shared_uv uv_ours(mesh.number_of_vertices()), uv_bare(mesh.number_of_vertices());
    for(const std::string& key : methods) {
      const Method& M = *std::find_if(all_methods().begin(), all_methods().end(),
                                      [&](const Method& x) { return x.key == key; });
      Row row;
      row.mesh = mname;
      row.faces = nf;
      row.method = M.label;
      std::fill(uv_ours.data, uv_ours.data + uv_ours.n, std::nan(""));
      std::fill(uv_bare.data, uv_bare.data + uv_bare.n, std::nan(""));
      row.ours = run_in_child([&] { return run_ours(mesh, key, r, uv_ours.data); });
      if(M.bare && !no_bare) {
        row.has_bare = true;
        row.bare = run_in_child([&] { return run_bare(mesh, *M.bare, r, uv_bare.data); });
        if(row.ours.rep.ok && row.bare.rep.ok) {
          double d = 0;
          for(std::size_t i = 0; i < uv_ours.n; ++i)
            if(std::isfinite(uv_ours.data[i]) || std::isfinite(uv_bare.data[i]))
              if(std::abs(uv_ours.data[i] - uv_bare.data[i]) > d) {
                d = std::abs(uv_ours.data[i] - uv_bare.data[i]);
                if(std::getenv("MPBENCH_DEBUG"))
                  std::printf("# diff at %zu: ours %g bare %g\n", i, uv_ours.data[i], uv_bare.data[i]);
              }
          row.max_diff = d;
        }
      }
      if(M.cgal >= 0 && !no_cgal && !(is_large && skip_cgal_large)) {
        row.has_cgal = true;
        row.cgal = run_in_child([&] { return run_cgal(mesh, M.cgal, r); });
      }
      std::printf("#   %-18s ours %s ms (%s, %.0f MB)%s%s | bare %s ms (%.0f MB) | CGAL %s ms (%.0f MB) %s %s\n",
                  M.label.c_str(), fmt_ms(row.ours.rep.ms).c_str(), row.ours.rep.solver, row.ours.peak_mb,
                  row.ours.rep.ok ? "" : " FAILED: ", row.ours.rep.msg, fmt_ms(row.bare.rep.ms).c_str(),
                  row.bare.peak_mb, fmt_ms(row.cgal.rep.ms).c_str(), row.cgal.peak_mb, row.bare.rep.msg,
                  row.cgal.rep.msg);
      rows.push_back(std::move(row));
    }
  }

  // ---- main table
  std::printf("\n## Fixed-border maps: ours vs CGAL 5.5.1 SMP vs bare solve\n\n");
  std::printf("ours = barycentric_map(), default solver, check_validity(false); \"check\" = the flip check of the "
              "default call (validity phase); ratios: CGAL/ours (target >= 5 on >= 20K faces), ours/bare (target "
              "<= 1.3); peak = child ru_maxrss in MB, including the mesh.\n\n");
  std::printf("| mesh | faces | method | ours ms | check ms | flipped | CGAL ms | CGAL/ours | bare ms | ours/bare | "
              "peak ours | peak CGAL | peak bare | ours solver | max\\|uv-bare\\| | target |\n");
  std::printf("|---|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|---:|---|\n");
  for(const Row& r : rows) {
    const double ours = r.ours.rep.ok ? r.ours.rep.ms : -1;
    const double cgal = r.has_cgal && r.cgal.rep.ok ? r.cgal.rep.ms : -1;
    const double bare = r.has_bare && r.bare.rep.ok ? r.bare.rep.ms : -1;
    std::string target = "";
    if(r.faces >= 20000 && ours > 0) {
      std::vector<std::string> miss;
      if(cgal > 0 && cgal / ours < 5) miss.push_back("<5x CGAL");
      if(bare > 0 && ours / bare > 1.3) miss.push_back(">1.3x bare");
      if(r.faces >= 900000) {
        if(r.ours.rep.default_ms > 5000) miss.push_back(">5 s");
        if(r.ours.peak_mb > 2048) miss.push_back(">2 GB");
      }
      target = miss.empty() ? "ok" : "MISS: ";
      for(std::size_t i = 0; i < miss.size(); ++i) target += (i ? ", " : "") + miss[i];
    }
    std::string flipped = r.ours.rep.flipped < 0 ? "–" : std::to_string(r.ours.rep.flipped);
    if(r.ours.rep.degenerate > 0) flipped += " (+" + std::to_string(r.ours.rep.degenerate) + " degen.)";
    char diff[32] = "–";
    if(r.max_diff >= 0) std::snprintf(diff, sizeof diff, "%.1e", r.max_diff);
    std::printf("| %s | %zu | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |\n", r.mesh.c_str(),
                r.faces, r.method.c_str(), r.ours.rep.ok ? fmt_ms(ours).c_str() : ("FAILED: " + std::string(r.ours.rep.msg)).c_str(),
                fmt_ms(r.ours.rep.check_ms).c_str(), flipped.c_str(),
                r.has_cgal ? (r.cgal.rep.ok ? fmt_ms(cgal).c_str() : r.cgal.rep.msg) : "–",
                (cgal > 0 && ours > 0) ? fmt(cgal / ours).c_str() : "–",
                r.has_bare ? (r.bare.rep.ok ? fmt_ms(bare).c_str() : r.bare.rep.msg) : "–",
                (bare > 0 && ours > 0) ? fmt(ours / bare, "%.2f").c_str() : "–", fmt(r.ours.peak_mb, "%.0f").c_str(),
                r.has_cgal ? fmt(r.cgal.peak_mb, "%.0f").c_str() : "–",
                r.has_bare ? fmt(r.bare.peak_mb, "%.0f").c_str() : "–", r.ours.rep.solver, diff, target.c_str());
  }

  // ---- quality, by the judges (metrics/ and validity/), of ours and of CGAL's results
  std::printf("\n## Quality: distortion_metrics() and check_uv_validity() on each result\n\n");
  std::printf("L2 = Sander's L2 stretch of the layout scaled to the surface area; shear = area-weighted mean "
              "sigma1/sigma2; angle = mean absolute corner angle error; metrics ms = the time of "
              "distortion_metrics(); check ms = the full validity check inside the default call.\n\n");
  std::printf("| mesh | faces | method | ours flipped | ours overlaps | ours L2 | ours shear | ours angle (deg) | "
              "metrics ms | check ms | CGAL flipped | CGAL overlaps | CGAL L2 | CGAL angle (deg) |\n");
  std::printf("|---|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  for(const Row& r : rows) {
    const Report& o = r.ours.rep;
    const bool c = r.has_cgal && r.cgal.rep.ok;
    const Report& g = r.cgal.rep;
    auto num = [](long n) { return n < 0 ? std::string("–") : std::to_string(n); };
    std::printf("| %s | %zu | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |\n", r.mesh.c_str(), r.faces,
                r.method.c_str(), num(o.flipped).c_str(), num(o.overlaps).c_str(), fmt(o.l2_stretch, "%.4f").c_str(),
                fmt(o.conformal_mean, "%.4f").c_str(), fmt(o.angle_error_deg, "%.2f").c_str(),
                fmt_ms(o.metrics_ms).c_str(), fmt_ms(o.check_ms).c_str(), c ? num(g.flipped).c_str() : "–",
                c ? num(g.overlaps).c_str() : "–", c ? fmt(g.l2_stretch, "%.4f").c_str() : "–",
                c ? fmt(g.angle_error_deg, "%.2f").c_str() : "–");
  }

  // ---- phases
  std::printf("\n## Phases (ms): ours (best check_validity(false) run) and bare\n\n");
  std::printf("| mesh | faces | method | ours: checks | border | assembly | factorization | solve | other | "
              "default call (with check) | bare: border | assembly | factorization | solve | bare solver |\n");
  std::printf("|---|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|\n");
  for(const Row& r : rows) {
    const Report& o = r.ours.rep;
    const Report& b = r.bare.rep;
    const bool hb = r.has_bare && b.ok;
    std::printf("| %s | %zu | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |\n", r.mesh.c_str(), r.faces,
                r.method.c_str(), fmt_ms(o.phase("input checks")).c_str(), fmt_ms(o.phase("border")).c_str(),
                fmt_ms(o.phase("assembly")).c_str(), fmt_ms(o.phase("factorization")).c_str(),
                fmt_ms(o.phase("solve")).c_str(), fmt_ms(o.phase("other")).c_str(), fmt_ms(o.default_ms).c_str(),
                hb ? fmt_ms(b.phase("border")).c_str() : "–", hb ? fmt_ms(b.phase("assembly")).c_str() : "–",
                hb ? fmt_ms(b.phase("factorization")).c_str() : "–", hb ? fmt_ms(b.phase("solve")).c_str() : "–",
                hb ? b.solver : "–");
  }
  return 0;
}
