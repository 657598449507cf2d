// Free-border benchmark: CGAL::Mesh_parameterization::lscm() against
//   (1) CGAL 5.5.1's Surface_mesh_parameterization::LSCM_parameterizer_3 (its defaults: two pinned
//       vertices by Two_vertices_parameterizer_3, OpenNL least squares on Eigen SimplicialLDLT),
//       called through SMP::parameterize() with the border halfedge of PMP::longest_border();
//   (2) a bare assembly + factorization + solve of the same matrix: unknowns (u_0, v_0, u_1, ...),
//       M = [L 0; 0 L] (interleaved per vertex, L the cotangent Laplacian) minus the quadratic form
//       of the signed uv area of the border, the two default pins of lscm() eliminated (their
//       columns moved to the rhs, their rows dropped), the lower triangle filled straight in
//       compressed columns, CHOLMOD supernodal LLT with AMD ordering forced. The minimizer is
//       lscm()'s (lscm() minimizes twice this energy with the same pins).
//       The bare pattern holds only the structural non-zeros (u and v are coupled on the border
//       only), the lower triangle.
//
// Timed (wall clock, ms): ours = the full lscm(mesh, uv, check_validity(false)) call, best of
//   --reps, then one default call (validity phase, flips, overlaps); CGAL = longest_border() +
//   parameterize(), best of --reps (1 above --large faces); bare = pins + assembly +
//   factorization + solve, best of --reps. Each configuration runs in a forked child; peak = the
//   child's ru_maxrss (mesh included). The children write their uv in shared memory for
//   max |uv_ours - uv_bare|.
//
// With --bff, boundary_first_flattening() (free border, check_validity(false), best of --reps, then
//   one default call for the verdict) runs beside lscm() on each mesh, in a child of its own, and
//   gets a table of its own; --subdivide K Loop-subdivides every mesh read K times first
//   (CGAL::Subdivision_method_3, untimed: face.obj's 34K faces become 136K, 546K, 2.18M).
//
// Usage: free_border_benchmark [--meshes DIR] [--files a,b] [--quick] [--disk-rings N]
//          [--reps N] [--large F] [--skip-cgal-large] [--no-cgal] [--bff] [--subdivide K]

#include <CGAL/Mesh_parameterization/solvers/suitesparse_tuning.h>
#include <CGAL/Mesh_parameterization/free_border.h>
#include <CGAL/Mesh_parameterization/validity/uv_validity.h>

#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/repair.h>
#include <CGAL/Surface_mesh_parameterization/LSCM_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/parameterize.h>
#include <CGAL/Subdivision_method_3/subdivision_methods_3.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <Eigen/CholmodSupport>

#include "benchmark_common.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include <malloc.h>
#include <sys/mman.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

namespace MP = CGAL::Mesh_parameterization;
namespace SMP = CGAL::Surface_mesh_parameterization;
using namespace mp_bench;

// What a child sends back through its pipe (plain bytes).
struct Report
{
  int ok = 0;
  double ms = -1;                       // best wall-clock time
  int nph = 0;
  char ph_name[8][24] = {};
  double ph_ms[8] = {};                 // phases of the best run
  char solver[96] = "";
  long unknowns = -1, nonzeros = -1;
  long flipped = -1, overlaps = -1;
  double validity_ms = -1, default_ms = -1; // ours: the default call
  char msg[200] = "";

  void add_phase(const char* n, double t)
  {
    if(nph < 8) { std::snprintf(ph_name[nph], sizeof ph_name[nph], "%s", n); ph_ms[nph++] = t; }
  }
  double phase(const char* n) const
  {
    for(int i = 0; i < nph; ++i) if(std::strcmp(ph_name[i], n) == 0) return ph_ms[i];
    return -1;
  }
};

struct Child { Report rep; double peak_mb = -1; bool ran = false; };

static Child run_in_child(const std::function<Report()>& f)
{
  Child c;
  c.ran = true;
  std::fflush(stdout);
  int fd[2];
  if(pipe(fd) != 0) { std::perror("pipe"); std::exit(1); }
  const pid_t pid = fork();
  if(pid < 0) { std::perror("fork"); std::exit(1); }
  if(pid == 0) {
    close(fd[0]);
    const Report r = f();
    const char* p = reinterpret_cast<const char*>(&r);
    for(std::size_t left = sizeof r; left > 0;) {
      const ssize_t k = write(fd[1], p, left);
      if(k <= 0) break;
      p += k;
      left -= std::size_t(k);
    }
    _exit(0);
  }
  close(fd[1]);
  std::size_t got = 0;
  char* p = reinterpret_cast<char*>(&c.rep);
  while(got < sizeof(Report)) {
    const ssize_t k = read(fd[0], p + got, sizeof(Report) - got);
    if(k <= 0) break;
    got += std::size_t(k);
  }
  close(fd[0]);
  int status = 0;
  struct rusage ru;
  wait4(pid, &status, 0, &ru);
  c.peak_mb = ru.ru_maxrss / 1024.0;
  if(got != sizeof(Report)) {
    c.rep = Report();
    std::snprintf(c.rep.msg, sizeof c.rep.msg, "child crashed (status %d)", status);
  }
  return c;
}

// 2 doubles per vertex, shared by the parent and its children; NaN = not written.
struct Shared_uv
{
  double* d = nullptr;
  std::size_t n;
  explicit Shared_uv(std::size_t nv) : n(2 * nv + 2)
  {
    void* p = mmap(nullptr, n * sizeof(double), PROT_READ | PROT_WRITE, MAP_SHARED | MAP_ANONYMOUS, -1, 0);
    if(p == MAP_FAILED) { std::perror("mmap"); std::exit(1); }
    d = static_cast<double*>(p);
    std::fill(d, d + n, std::nan(""));
  }
  ~Shared_uv() { munmap(d, n * sizeof(double)); }
};

template <typename Uv>
static void copy_uv(const Mesh& m, const Uv& uv, double* out)
{
  for(VD v : m.vertices())
    if(m.halfedge(v) != Mesh::null_halfedge()) {
      out[2 * std::size_t(v)] = get(uv, v).x();
      out[2 * std::size_t(v) + 1] = get(uv, v).y();
    }
}

// ---------------------------------------------------------------- ours

// The best of `reps` calls of `map(mesh, uv, check_validity(false))` with its phases, then one
// default call `map(mesh, uv, default_values())` for the verdict; the uv of the best run go to
// `uv_out` if given.
template <typename Map>
static Report run_map(Mesh& mesh, int reps, double* uv_out, const Map& map)
{
  Report rep;
  auto uv = mesh.add_property_map<VD, Point_2>("v:bench_uv", Point_2(0, 0)).first;
  MP::Result best;
  for(int k = 0; k < reps; ++k) {
    const double t0 = now_ms();
    MP::Result r = map(mesh, uv, MP::parameters::check_validity(false));
    const double t = now_ms() - t0;
    if(!r) {
      std::snprintf(rep.msg, sizeof rep.msg, "%s: %s", std::string(MP::to_string(r.status())).c_str(), r.message().c_str());
      return rep;
    }
    if(rep.ms < 0 || t < rep.ms) { rep.ms = t; best = r; }
  }
  rep.ok = 1;
  std::snprintf(rep.solver, sizeof rep.solver, "%s", best.solver.c_str());
  rep.unknowns = long(best.unknowns);
  rep.nonzeros = long(best.nonzeros);
  double sum = 0;
  for(const auto& p : best.outcome.timings) { rep.add_phase(p.first.c_str(), 1e3 * p.second); sum += 1e3 * p.second; }
  rep.add_phase("other", rep.ms - sum);
  if(uv_out) copy_uv(mesh, uv, uv_out);
  const double t0 = now_ms();
  const MP::Result r = map(mesh, uv, CGAL::parameters::default_values());
  rep.default_ms = now_ms() - t0;
  for(const auto& p : r.outcome.timings) if(p.first == "validity") rep.validity_ms = 1e3 * p.second;
  rep.flipped = r.validity ? long(r.validity->flipped_faces) : -1;
  rep.overlaps = r.validity && r.validity->overlapping_face_pairs ? long(*r.validity->overlapping_face_pairs) : -1;
  return rep;
}

static Report run_ours(Mesh& mesh, int reps, double* uv_out)
{
  return run_map(mesh, reps, uv_out, [](const Mesh& m, auto uv, const auto& np) { return MP::lscm(m, uv, np); });
}

// ---------------------------------------------------------------- boundary first flattening

static Report run_bff(Mesh& mesh, int reps)
{
  return run_map(mesh, reps, nullptr,
                 [](const Mesh& m, auto uv, const auto& np) { return MP::boundary_first_flattening(m, uv, np); });
}

// ---------------------------------------------------------------- CGAL 5.5.1

static Report run_cgal(Mesh& mesh, int reps)
{
  Report rep;
  // CGAL's parameterize() requires is_valid_polygon_mesh(), which isolated vertices break (in a
  // release build it crashes): remove them first, untimed (stanford-bunny.obj has 1113)
  if(const std::size_t k = CGAL::Polygon_mesh_processing::remove_isolated_vertices(mesh)) {
    mesh.collect_garbage();
    std::snprintf(rep.msg, sizeof rep.msg, "(%zu isolated vertices removed first, untimed)", k);
  }
  auto uv = mesh.add_property_map<VD, Point_2>("v:bench_cgal_uv", Point_2(0, 0)).first;
  for(int k = 0; k < reps; ++k) {
    const double t0 = now_ms();
    const HD bhd = CGAL::Polygon_mesh_processing::longest_border(mesh).first;
    SMP::LSCM_parameterizer_3<Mesh> parameterizer;
    const SMP::Error_code err = SMP::parameterize(mesh, parameterizer, bhd, uv);
    const double t = now_ms() - t0;
    if(err != SMP::OK) {
      std::snprintf(rep.msg, sizeof rep.msg, "CGAL error: %s", SMP::get_error_message(err));
      return rep;
    }
    if(rep.ms < 0 || t < rep.ms) rep.ms = t;
  }
  rep.ok = 1;
  std::snprintf(rep.solver, sizeof rep.solver, "OpenNL + SimplicialLDLT");
  const auto v = MP::check_uv_validity(mesh, uv);
  rep.flipped = long(v.flipped_faces.size());
  rep.overlaps = long(v.overlaps.size());
  return rep;
}

// ---------------------------------------------------------------- bare

static Report run_bare(const Mesh& m, int reps, double* uv_out)
{
  Report rep;
  const std::size_t nv = m.number_of_vertices();
  Eigen::VectorXd X;
  std::vector<int> idx;
  std::vector<double> fu, fv;
  for(int rep_k = 0; rep_k < reps; ++rep_k) {
    const double t0 = now_ms();
    // pins (the default ones of lscm()) and the index of the free vertices; -1 no face, -2 pinned
    idx.assign(nv, -1);
    fu.assign(nv, 0.);
    fv.assign(nv, 0.);
    for(const auto& p : MP::internal::default_pins(m, get(CGAL::vertex_point, m))) {
      idx[p.first] = -2;
      fu[p.first] = p.second[0];
      fv[p.first] = p.second[1];
    }
    int n = 0;
    std::vector<VD> free_v;
    free_v.reserve(nv);
    for(VD v : m.vertices())
      if(m.halfedge(v) != Mesh::null_halfedge() && idx[v] != -2) { idx[v] = n++; free_v.push_back(v); }
    const double t1 = now_ms();
    // assembly: lower triangle of M, column 2k = u_j, 2k + 1 = v_j
    const std::vector<double> w = halfedge_weights(m, Weights::Cotan); // w[h] = -L_ij = (cot a + cot b) / 2
    const int N = 2 * n;
    SpMat A(N, N);
    A.resizeNonZeros(Eigen::Index(4 * m.number_of_edges() + 3 * std::size_t(N) + 16));
    Eigen::VectorXd B = Eigen::VectorXd::Zero(N);
    int* outer = A.outerIndexPtr();
    int* inner = A.innerIndexPtr();
    double* val = A.valuePtr();
    long pos = 0;
    struct Nb { int k; double l, b; }; // neighbour index, L_ij, M(v_i, u_j) (= -M(u_i, v_j))
    std::vector<Nb> nb;
    for(int kj = 0; kj < n; ++kj) {
      const VD j = free_v[std::size_t(kj)];
      nb.clear();
      double diag = 0, bu = 0, bvv = 0;
      for(HD h : CGAL::halfedges_around_target(m.halfedge(j), m)) { // h = i -> j
        const VD i = m.source(h);
        const HD o = m.opposite(h);
        diag += w[h];
        // border-area form: h on the face side (s = i, t = j): M(v_i, u_j) = +1/2; o on the face side: -1/2
        const double b = (!m.is_border(h) && m.is_border(o)) ? 0.5 : (m.is_border(h) && !m.is_border(o)) ? -0.5 : 0.;
        const int ki = idx[i];
        if(ki == -2) {
          // M(u_j, u_i) = -w, M(u_j, v_i) = b, M(v_j, u_i) = -b, M(v_j, v_i) = -w
          bu -= -w[h] * fu[i] + b * fv[i];
          bvv -= -b * fu[i] - w[h] * fv[i];
        } else if(ki > kj) {
          nb.push_back({ki, -w[h], b});
        }
      }
      std::sort(nb.begin(), nb.end(), [](const Nb& x, const Nb& y) { return x.k < y.k; });
      outer[2 * kj] = int(pos);
      inner[pos] = 2 * kj; val[pos++] = diag;
      for(const Nb& e : nb) {
        inner[pos] = 2 * e.k; val[pos++] = e.l;
        if(e.b != 0) { inner[pos] = 2 * e.k + 1; val[pos++] = e.b; }
      }
      outer[2 * kj + 1] = int(pos);
      inner[pos] = 2 * kj + 1; val[pos++] = diag;
      for(const Nb& e : nb) {
        if(e.b != 0) { inner[pos] = 2 * e.k; val[pos++] = -e.b; }
        inner[pos] = 2 * e.k + 1; val[pos++] = e.l;
      }
      B(2 * kj) = bu;
      B(2 * kj + 1) = bvv;
    }
    outer[N] = int(pos);
    A.resizeNonZeros(pos);
    const double t2 = now_ms();
    // the limits the library's CHOLMOD traits set in a tuned process (one thread), so that
    // ours/bare compares the work done and not the settings
    MP::internal::Scoped_solver_threads one_thread(1);
    Eigen::CholmodSupernodalLLT<SpMat, Eigen::Lower> s;
    s.cholmod().nmethods = 1;
    s.cholmod().method[0].ordering = CHOLMOD_AMD;
    s.cholmod().postorder = 1;
    s.analyzePattern(A);
    s.factorize(A);
    const double t3 = now_ms();
    if(s.info() != Eigen::Success) { std::snprintf(rep.msg, sizeof rep.msg, "CHOLMOD failed"); return rep; }
    X = s.solve(B);
    const double t4 = now_ms();
    if(rep.ms < 0 || t4 - t0 < rep.ms) {
      rep.ms = t4 - t0;
      rep.nph = 0;
      rep.add_phase("pins", t1 - t0);
      rep.add_phase("assembly", t2 - t1);
      rep.add_phase("factorization", t3 - t2);
      rep.add_phase("solve", t4 - t3);
      rep.unknowns = N;
      rep.nonzeros = pos; // lower triangle
    }
  }
  rep.ok = 1;
  std::snprintf(rep.solver, sizeof rep.solver, "CHOLMOD supernodal LLT (AMD)");
  for(VD v : m.vertices()) {
    const int k = idx[v];
    if(k == -1) continue;
    uv_out[2 * std::size_t(v)] = k >= 0 ? X(2 * k) : fu[v];
    uv_out[2 * std::size_t(v) + 1] = k >= 0 ? X(2 * k + 1) : fv[v];
  }
  return rep;
}

// ---------------------------------------------------------------- report

struct Row
{
  std::string mesh;
  std::size_t faces = 0;
  Child ours, cgal, bare, bff;
  double diff = -1, rel = -1;
};

static std::string fmt(double x, const char* f)
{
  if(x < 0) return "–";
  char b[64];
  std::snprintf(b, sizeof b, f, x);
  return b;
}
static std::string fmt_ms(double x) { return fmt(x, x < 10 ? "%.2f" : x < 100 ? "%.1f" : "%.0f"); }
static std::string num(long n) { return n < 0 ? "–" : std::to_string(n); }

// max |a - b| over the entries written by both, and the extent of b
static void compare(const Shared_uv& a, const Shared_uv& b, double& diff, double& extent)
{
  diff = 0;
  double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};
  for(std::size_t i = 0; i < a.n; ++i) {
    if(std::isnan(a.d[i]) && std::isnan(b.d[i])) continue;
    const double e = std::abs(a.d[i] - b.d[i]);
    diff = std::isnan(e) ? INFINITY : std::max(diff, e);
    if(!std::isnan(b.d[i])) { lo[i % 2] = std::min(lo[i % 2], b.d[i]); hi[i % 2] = std::max(hi[i % 2], b.d[i]); }
  }
  extent = std::max(hi[0] - lo[0], hi[1] - lo[1]);
}

int main(int argc, char** argv)
{
  if(mp_bench::tuning_wanted()) CGAL::Mesh_parameterization::tune_suitesparse_for_this_process();
  std::printf("# SuiteSparse tuning (tune_suitesparse_for_this_process()): %s\n",
              mp_bench::tuning_wanted() ? "on" : "off (MP_BENCH_UNTUNED)");
  std::string dir = "/work/shared/data/meshes";
  // the open disks and the multi-border meshes of MANIFEST.md (none of 100K+ faces is open)
  std::vector<std::string> files = {"cat_head.obj", "blob.off", "nefertiti.off", "three_peaks.off", "hemisphere.obj",
                                    "mushroom.off", "nefertiti_9k.off", "maze.obj", "camelhead.off",
                                    "mannequin-devil.off", "face.obj", "head.off", "elephant-with-holes.off",
                                    "mech-holes-shark.off", "lion.off", "beetle.off", "stanford-bunny.obj"};
  int rings = 408, reps = 3;
  std::size_t large = 200000;
  bool skip_cgal_large = false, no_cgal = false, bff = false;
  int subdivisions = 0;
  for(int a = 1; a < argc; ++a) {
    const std::string s = argv[a];
    auto next = [&]() -> std::string {
      if(a + 1 >= argc) { std::fprintf(stderr, "%s needs a value\n", s.c_str()); std::exit(2); }
      return argv[++a];
    };
    if(s == "--meshes") dir = next();
    else if(s == "--files") {
      files.clear();
      std::stringstream ss(next());
      for(std::string f; std::getline(ss, f, ',');) if(!f.empty()) files.push_back(f);
    }
    else if(s == "--quick") rings = 0;
    else if(s == "--disk-rings") rings = std::atoi(next().c_str());
    else if(s == "--reps") reps = std::max(1, std::atoi(next().c_str()));
    else if(s == "--large") large = std::size_t(std::atol(next().c_str()));
    else if(s == "--skip-cgal-large") skip_cgal_large = true;
    else if(s == "--no-cgal") no_cgal = true;
    else if(s == "--bff") bff = true;
    else if(s == "--subdivide") subdivisions = std::max(0, std::atoi(next().c_str()));
    else {
      std::fprintf(stderr, "usage: %s [--meshes DIR] [--files a,b] [--quick] [--disk-rings N] [--reps N] "
                   "[--large F] [--skip-cgal-large] [--no-cgal] [--bff] [--subdivide K]\n", argv[0]);
      return 2;
    }
  }
  std::printf("# free_border_benchmark: CGAL %s, Eigen %d.%d.%d, reps %d (CGAL on meshes > %zu faces: 1)\n",
              CGAL_VERSION_STR, EIGEN_WORLD_VERSION, EIGEN_MAJOR_VERSION, EIGEN_MINOR_VERSION, reps, large);
  print_blas_info();
  print_library_config();

  std::vector<std::string> inputs;
  for(const auto& f : files) inputs.push_back(dir + "/" + f);
  if(rings > 0) inputs.push_back("");
  std::vector<Row> rows;
  for(const std::string& path : inputs) {
    malloc_trim(0);
    Mesh mesh;
    Row row;
    if(path.empty()) {
      mesh = make_disk(rings);
      row.mesh = "disk(" + std::to_string(rings) + ")";
    } else {
      row.mesh = path.substr(path.find_last_of('/') + 1);
      if(!CGAL::IO::read_polygon_mesh(path, mesh) || mesh.is_empty()) {
        std::printf("# %s: cannot read, skipped\n", path.c_str());
        continue;
      }
      if(subdivisions > 0) {
        CGAL::Subdivision_method_3::Loop_subdivision(mesh, CGAL::parameters::number_of_iterations(subdivisions));
        row.mesh += " (Loop x" + std::to_string(subdivisions) + ")";
      }
    }
    row.faces = mesh.number_of_faces();
    std::printf("# mesh %s: V=%zu F=%zu, parent RSS with the mesh %.0f MB\n", row.mesh.c_str(),
                std::size_t(mesh.number_of_vertices()), row.faces, current_rss_kb() / 1024.0);
    Shared_uv uv_ours(mesh.number_of_vertices()), uv_bare(mesh.number_of_vertices());
    row.ours = run_in_child([&] { return run_ours(mesh, reps, uv_ours.d); });
    row.bare = run_in_child([&] { return run_bare(mesh, reps, uv_bare.d); });
    double ext = 0;
    if(row.ours.rep.ok && row.bare.rep.ok) { compare(uv_ours, uv_bare, row.diff, ext); row.rel = row.diff / ext; }
    if(bff) row.bff = run_in_child([&] { return run_bff(mesh, reps); });
    if(!no_cgal && !(skip_cgal_large && row.faces > large))
      row.cgal = run_in_child([&] { return run_cgal(mesh, row.faces > large ? 1 : reps); });
    const Report &o = row.ours.rep, &b = row.bare.rep, &c = row.cgal.rep;
    std::printf("#   ours %s ms (%s, %ld unknowns, %ld nnz, %.0f MB)%s | bare %s ms (%ld nnz lower, %.0f MB) %s | "
                "CGAL %s ms (%.0f MB) %s\n", fmt_ms(o.ms).c_str(), o.solver, o.unknowns, o.nonzeros, row.ours.peak_mb,
                o.ok ? "" : o.msg, fmt_ms(b.ms).c_str(), b.nonzeros, row.bare.peak_mb, b.msg, fmt_ms(c.ms).c_str(),
                row.cgal.peak_mb, c.msg);
    rows.push_back(row);
  }

  std::printf("\n## LSCM: ours (lscm()) vs CGAL 5.5.1 LSCM_parameterizer_3 vs bare CHOLMOD solve\n\n");
  std::printf("ours ms = lscm(check_validity(false)), best of %d; CGAL ms = longest_border() + parameterize(), best of %d "
              "(1 above %zu faces); bare = pins + assembly + AMD/CHOLMOD supernodal + solve, structural non-zeros, "
              "best of %d; peak = child ru_maxrss incl. the mesh; flips/overlaps = the default lscm() call's verdict, "
              "CGAL's by check_uv_validity(); max|uv-bare| absolute (relative to the uv extent). Targets on >= 20K "
              "faces: CGAL/ours >= 5, ours/bare <= 1.3; ~1M disk: default call < 8 s and < 2 GB.\n\n",
              reps, reps, large, reps);
  std::printf("| mesh | faces | ours ms | CGAL ms | CGAL/ours | bare ms | ours/bare | peak MB ours/CGAL/bare | ours solver "
              "| ours flips/overlaps | CGAL flips/overlaps | max\\|uv-bare\\| | target |\n");
  std::printf("|---|---:|---:|---:|---:|---:|---:|---|---|---|---|---|---|\n");
  for(const Row& r : rows) {
    const Report &o = r.ours.rep, &c = r.cgal.rep, &b = r.bare.rep;
    const double ours = o.ok ? o.ms : -1, cgal = c.ok ? c.ms : -1, bare = b.ok ? b.ms : -1;
    std::string target = "–";
    if(r.faces >= 20000) {
      std::vector<std::string> miss;
      if(ours < 0) miss.push_back("ours failed");
      if(cgal > 0 && ours > 0 && cgal / ours < 5) miss.push_back("CGAL/ours " + fmt(cgal / ours, "%.1f") + " < 5");
      if(bare > 0 && ours > 0 && ours / bare > 1.3) miss.push_back("ours/bare " + fmt(ours / bare, "%.2f") + " > 1.3");
      if(r.faces >= 900000) {
        if(!(o.default_ms > 0 && o.default_ms < 8000)) miss.push_back("default call " + fmt(o.default_ms / 1000, "%.1f") + " s >= 8 s");
        if(r.ours.peak_mb >= 2048) miss.push_back("peak " + fmt(r.ours.peak_mb, "%.0f") + " MB >= 2 GB");
      }
      target = miss.empty() ? "ok" : "MISS: ";
      for(std::size_t i = 0; i < miss.size(); ++i) target += (i ? ", " : "") + miss[i];
      if(cgal < 0 && miss.empty()) target = "ok (no CGAL run)";
    }
    std::string diff = "–";
    if(r.diff >= 0) diff = fmt(r.diff, "%.1e") + " (" + fmt(r.rel, "%.0e") + ")";
    std::printf("| %s | %zu | %s | %s | %s | %s | %s | %s/%s/%s | %s | %s/%s | %s/%s | %s | %s |\n", r.mesh.c_str(), r.faces,
                o.ok ? fmt_ms(ours).c_str() : ("FAILED: " + std::string(o.msg)).c_str(),
                r.cgal.ran ? (c.ok ? (fmt_ms(cgal) + (c.msg[0] ? " (isolated vertices removed first)" : "")).c_str() : c.msg)
                           : "skipped",
                cgal > 0 && ours > 0 ? fmt(cgal / ours, "%.1f").c_str() : "–",
                b.ok ? fmt_ms(bare).c_str() : b.msg, bare > 0 && ours > 0 ? fmt(ours / bare, "%.2f").c_str() : "–",
                fmt(r.ours.peak_mb, "%.0f").c_str(), r.cgal.ran ? fmt(r.cgal.peak_mb, "%.0f").c_str() : "–",
                fmt(r.bare.peak_mb, "%.0f").c_str(), o.solver, num(o.flipped).c_str(), num(o.overlaps).c_str(),
                c.ok ? num(c.flipped).c_str() : "–", c.ok ? num(c.overlaps).c_str() : "–", diff.c_str(), target.c_str());
  }

  if(bff) {
    std::printf("\n## Boundary first flattening (free border) beside lscm()\n\n");
    std::printf("bff ms = boundary_first_flattening(check_validity(false)), best of %d, with its phases; lscm ms as above; "
                "peak = child ru_maxrss incl. the mesh; flips/overlaps = the default call's verdict.\n\n", reps);
    std::printf("| mesh | faces | bff ms | lscm ms | bff/lscm | peak MB bff/lscm | checks | assembly | factorization | "
                "solve | other | default call | flips/overlaps | solver |\n");
    std::printf("|---|---:|---:|---:|---:|---|---:|---:|---:|---:|---:|---:|---|---|\n");
    for(const Row& r : rows) {
      const Report &f = r.bff.rep, &o = r.ours.rep;
      const double bff_ms = f.ok ? f.ms : -1, lscm_ms = o.ok ? o.ms : -1;
      std::printf("| %s | %zu | %s | %s | %s | %s/%s | %s | %s | %s | %s | %s | %s | %s/%s | %s |\n", r.mesh.c_str(), r.faces,
                  f.ok ? fmt_ms(bff_ms).c_str() : ("FAILED: " + std::string(f.msg)).c_str(), fmt_ms(lscm_ms).c_str(),
                  bff_ms > 0 && lscm_ms > 0 ? fmt(bff_ms / lscm_ms, "%.2f").c_str() : "–",
                  fmt(r.bff.peak_mb, "%.0f").c_str(), fmt(r.ours.peak_mb, "%.0f").c_str(),
                  fmt_ms(f.phase("input checks")).c_str(), fmt_ms(f.phase("assembly")).c_str(),
                  fmt_ms(f.phase("factorization")).c_str(), fmt_ms(f.phase("solve")).c_str(),
                  fmt_ms(f.phase("other")).c_str(), fmt_ms(f.default_ms).c_str(), num(f.flipped).c_str(),
                  num(f.overlaps).c_str(), f.solver);
    }
  }

  std::printf("\n## Phases (ms): ours (best check_validity(false) run; default call apart) and bare\n\n");
  std::printf("| mesh | faces | ours: checks | assembly | factorization | solve | other | default call | of which validity "
              "| unknowns | nnz | bare: pins | assembly | factorization | solve | nnz (lower) |\n");
  std::printf("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  for(const Row& r : rows) {
    const Report &o = r.ours.rep, &b = r.bare.rep;
    std::printf("| %s | %zu | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |\n",
                r.mesh.c_str(), r.faces, fmt_ms(o.phase("input checks")).c_str(), fmt_ms(o.phase("assembly")).c_str(),
                fmt_ms(o.phase("factorization")).c_str(), fmt_ms(o.phase("solve")).c_str(),
                fmt_ms(o.phase("other")).c_str(), fmt_ms(o.default_ms).c_str(), fmt_ms(o.validity_ms).c_str(),
                num(o.unknowns).c_str(), num(o.nonzeros).c_str(), fmt_ms(b.phase("pins")).c_str(),
                fmt_ms(b.phase("assembly")).c_str(), fmt_ms(b.phase("factorization")).c_str(),
                fmt_ms(b.phase("solve")).c_str(), num(b.nonzeros).c_str());
  }
  return 0;
}
