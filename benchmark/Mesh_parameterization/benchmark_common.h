// Shared code of the Mesh_parameterization benchmarks (solver_study.cpp, fixed_border_benchmark.cpp):
//   - timing and memory helpers (wall clock, current RSS, BLAS report),
//   - the generated bumpy disk of about one million faces (make_disk),
//   - a "bare" fixed-border system: the border loop on the unit circle by arc length, per-halfedge
//     weights and a direct compressed-column fill of the interior block A_II and of the rhs.
//
// The bare border follows the convention of CGAL::Mesh_parameterization::barycentric_map():
// the first border halfedge hb in halfedges() order (the only loop of an open disk), the loop
// target(hb), target(prev(hb)), ... (counterclockwise with the faces on the left), the first
// vertex at angle 0, angles proportional to the chord length along the loop. The bare weights are
// those of the package (up to a common factor per row, which does not change the solution), so
// the bare solution and the package's agree to rounding.
//
// Only depends on CGAL (Surface_mesh) and Eigen; no SuiteSparse here.

#ifndef MP_BENCHMARK_COMMON_H
#define MP_BENCHMARK_COMMON_H

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/iterator.h>

#include <Eigen/Sparse>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <string>
#include <utility>
#include <vector>

#include <dlfcn.h>
#include <unistd.h>

namespace mp_bench {

using Kernel   = CGAL::Simple_cartesian<double>;
using Point_3  = Kernel::Point_3;
using Point_2  = Kernel::Point_2;
using Vector_3 = Kernel::Vector_3;
using Mesh     = CGAL::Surface_mesh<Point_3>;
using VD       = Mesh::Vertex_index;
using HD       = Mesh::Halfedge_index;

using SpMat    = Eigen::SparseMatrix<double, Eigen::ColMajor, int>;
using DenseMat = Eigen::Matrix<double, Eigen::Dynamic, 2>;

// ---------------------------------------------------------------- utilities

inline double now_ms()
{
  using namespace std::chrono;
  return duration<double, std::milli>(steady_clock::now().time_since_epoch()).count();
}

inline long current_rss_kb()
{
  long pages = 0, resident = 0;
  if(FILE* f = std::fopen("/proc/self/statm", "r")) {
    if(std::fscanf(f, "%ld %ld", &pages, &resident) != 2) resident = 0;
    std::fclose(f);
  }
  return resident * (sysconf(_SC_PAGESIZE) / 1024);
}

inline void print_blas_info(const char* prefix = "# ")
{
  using cfg_fn = char* (*)();
  using nt_fn = int (*)();
  auto cfg = reinterpret_cast<cfg_fn>(dlsym(RTLD_DEFAULT, "openblas_get_config"));
  auto core = reinterpret_cast<cfg_fn>(dlsym(RTLD_DEFAULT, "openblas_get_corename"));
  auto nt = reinterpret_cast<nt_fn>(dlsym(RTLD_DEFAULT, "openblas_get_num_threads"));
  Dl_info info;
  void* dgemm = dlsym(RTLD_DEFAULT, "dgemm_");
  std::printf("%sBLAS: dgemm_ from %s\n", prefix, (dgemm && dladdr(dgemm, &info)) ? info.dli_fname : "?");
  if(cfg) std::printf("%sOpenBLAS config: %s | core: %s | threads: %d\n", prefix, cfg(), core ? core() : "?", nt ? nt() : -1);
  const char* ct = std::getenv("OPENBLAS_CORETYPE");
  const char* th = std::getenv("OPENBLAS_NUM_THREADS");
  std::printf("%sOPENBLAS_CORETYPE=%s OPENBLAS_NUM_THREADS=%s\n", prefix, ct ? ct : "(unset)", th ? th : "(unset)");
}

// Whether the benchmark tunes its process for SuiteSparse as the unwrap tool does
// (CGAL::Mesh_parameterization::tune_suitesparse_for_this_process()): yes unless the environment
// variable MP_BENCH_UNTUNED is set to something other than 0.
inline bool tuning_wanted()
{
  const char* e = std::getenv("MP_BENCH_UNTUNED");
  return !(e && *e && std::string(e) != "0");
}

// Whether the benchmark runs the package's calls with CGAL::Sequential_tag (their default) instead
// of CGAL::Parallel_if_available_tag, as the unwrap tool does: when the environment variable
// MP_BENCH_SEQUENTIAL is set to something other than 0.
inline bool sequential_wanted()
{
  const char* e = std::getenv("MP_BENCH_SEQUENTIAL");
  return e && *e && std::string(e) != "0";
}

// Which optional solvers the library under test was configured with.
inline void print_library_config()
{
#ifdef CGAL_MESH_PARAMETERIZATION_HAS_CHOLMOD
  std::printf("# library: CGAL_MESH_PARAMETERIZATION_HAS_CHOLMOD defined\n");
#else
  std::printf("# library: CGAL_MESH_PARAMETERIZATION_HAS_CHOLMOD NOT defined\n");
#endif
#ifdef CGAL_MESH_PARAMETERIZATION_HAS_UMFPACK
  std::printf("# library: CGAL_MESH_PARAMETERIZATION_HAS_UMFPACK defined\n");
#else
  std::printf("# library: CGAL_MESH_PARAMETERIZATION_HAS_UMFPACK NOT defined\n");
#endif
#ifdef CGAL_LINKED_WITH_TBB
  std::printf("# library: CGAL_LINKED_WITH_TBB defined\n");
#else
  std::printf("# library: CGAL_LINKED_WITH_TBB NOT defined\n");
#endif
}

// ------------------------------------------------------------ mesh creation

// Disk of K concentric rings (ring k has 6k vertices at radius k/K), zipped
// ring to ring; 6K^2 triangles, 3K(K+1)+1 vertices, with a smooth z-bump.
// K = 408 gives 998,784 faces.
inline Mesh make_disk(int K)
{
  Mesh m;
  m.reserve(3 * K * (K + 1) + 1, 9 * K * K + 3 * K, 6 * K * K);
  auto bump = [](double x, double y) {
    return 0.25 * std::exp(-6.0 * ((x - 0.2) * (x - 0.2) + y * y)) + 0.03 * std::sin(5.0 * x) * std::cos(3.0 * y);
  };
  std::vector<std::vector<VD>> ring(K + 1);
  ring[0].push_back(m.add_vertex(Point_3(0, 0, bump(0, 0))));
  for(int k = 1; k <= K; ++k) {
    const int n = 6 * k;
    const double r = double(k) / K, phase = (k % 2) ? 0.0 : 0.5;
    for(int i = 0; i < n; ++i) {
      const double a = 2.0 * CGAL_PI * (i + phase) / n;
      const double x = r * std::cos(a), y = r * std::sin(a);
      ring[k].push_back(m.add_vertex(Point_3(x, y, bump(x, y))));
    }
  }
  for(int j = 0; j < 6; ++j) m.add_face(ring[0][0], ring[1][j], ring[1][(j + 1) % 6]);
  for(int k = 2; k <= K; ++k) {
    const std::vector<VD>& in = ring[k - 1];
    const std::vector<VD>& out = ring[k];
    const long mi = long(in.size()), no = long(out.size());
    // angular positions in units of 1/(mi*no): inner i -> (i+p_in)*no, outer j -> (j+p_out)*mi
    const double p_in = ((k - 1) % 2) ? 0.0 : 0.5, p_out = (k % 2) ? 0.0 : 0.5;
    long i = 0, j = 0;
    while(i < mi || j < no) {
      const double next_in = (i + 1 + p_in) * no, next_out = (j + 1 + p_out) * mi;
      if(j < no && (i == mi || next_out <= next_in)) {
        m.add_face(in[i % mi], out[j % no], out[(j + 1) % no]);
        ++j;
      } else {
        m.add_face(in[i % mi], out[j % no], in[(i + 1) % mi]);
        ++i;
      }
    }
  }
  return m;
}

// --------------------------------------------------------------- bare assembly

// Cotan = discrete harmonic, Uniform = Tutte, MeanValue = Floater 2003, Chord = edge length,
// Wachspress = (cot + cot of the angles at the neighbour) / r^2.
enum class Weights { Cotan, Uniform, MeanValue, Chord, Wachspress };

inline const char* name(Weights w)
{
  switch(w) {
    case Weights::Cotan: return "cotan";
    case Weights::Uniform: return "uniform";
    case Weights::MeanValue: return "mvc";
    case Weights::Chord: return "chord";
    case Weights::Wachspress: return "wachspress";
  }
  return "?";
}

inline bool is_symmetric(Weights w)
{
  return w == Weights::Cotan || w == Weights::Uniform || w == Weights::Chord;
}

struct System
{
  SpMat A;     // interior-interior block (n x n), column major, compressed, sorted
  DenseMat B;  // rhs (n x 2)
  double t_weights = 0, t_fill = 0;  // ms
};

struct Border
{
  std::vector<int> idx;      // per vertex: interior index, or -1 for border vertices
  std::vector<double> u, v;  // per vertex: border uv (only for border vertices)
  int n_interior = 0;
};

inline double edge_length(const Mesh& m, HD h)
{
  return std::sqrt(CGAL::squared_distance(m.point(m.source(h)), m.point(m.target(h))));
}

// Border on the unit circle, by arc length (chord length along the loop), in the package's
// convention (see the header). Open disks only: the first border loop found is used.
inline Border map_border(const Mesh& m)
{
  Border b;
  b.idx.assign(m.number_of_vertices(), 0);
  b.u.assign(m.number_of_vertices(), 0.0);
  b.v.assign(m.number_of_vertices(), 0.0);
  HD hb;
  bool found = false;
  for(HD h : m.halfedges())
    if(m.is_border(h)) { hb = h; found = true; break; }
  if(!found) { std::cerr << "mesh has no border\n"; std::exit(1); }
  double total = 0;
  for(HD g : CGAL::halfedges_around_face(hb, m)) total += edge_length(m, g);
  // vertices target(hb), target(prev(hb)), ...: the edge from target(h) to target(prev(h)) = source(h) is h
  double s = 0;
  HD h = hb;
  do {
    const VD v = m.target(h);
    const double a = 2.0 * CGAL_PI * s / total;
    b.u[v] = std::cos(a);
    b.v[v] = std::sin(a);
    b.idx[v] = -1;
    s += edge_length(m, h);
    h = m.prev(h);
  } while(h != hb);
  int n = 0;
  for(VD v : m.vertices())
    if(b.idx[v] != -1) b.idx[v] = n++;
  b.n_interior = n;
  return b;
}

// Per-halfedge weight w[h] for h = (i -> j): the coefficient of x_j in the equation of x_i.
inline std::vector<double> halfedge_weights(const Mesh& m, Weights wt)
{
  const std::size_t nh = m.number_of_halfedges();
  std::vector<double> w(nh, 0.0);
  if(wt == Weights::Uniform) { std::fill(w.begin(), w.end(), 1.0); return w; }
  if(wt == Weights::Chord) {
    for(auto e : m.edges()) {
      const HD h = m.halfedge(e);
      w[h] = w[m.opposite(h)] = edge_length(m, h);
    }
    return w;
  }
  std::vector<double> c(nh, 0.0); // per face corner quantity attached to a halfedge of the face
  for(auto f : m.faces()) {
    HD h0 = m.halfedge(f), h1 = m.next(h0), h2 = m.next(h1);
    const HD hs[3] = {h0, h1, h2};
    for(int k = 0; k < 3; ++k) {
      HD h = hs[k];
      if(wt == Weights::Cotan) {
        // 0.5 * cot of the angle opposite h (at target(next(h)))
        const Point_3& p = m.point(m.target(m.next(h)));
        const Vector_3 a = m.point(m.source(h)) - p, b = m.point(m.target(h)) - p;
        const double cr = std::sqrt(CGAL::cross_product(a, b).squared_length());
        c[h] = 0.5 * (a * b) / cr;
      } else if(wt == Weights::Wachspress) {
        // cot of the angle at target(h), between source(h) and target(next(h))
        const Point_3& p = m.point(m.target(h));
        const Vector_3 a = m.point(m.source(h)) - p, b = m.point(m.target(m.next(h))) - p;
        const double cr = std::sqrt(CGAL::cross_product(a, b).squared_length());
        c[h] = (a * b) / cr;
      } else {
        // tan(theta/2) of the angle at source(h), theta between h and prev(h) reversed
        const Point_3& p = m.point(m.source(h));
        const Vector_3 a = m.point(m.target(h)) - p, b = m.point(m.source(m.prev(h))) - p;
        const double la = std::sqrt(a.squared_length()), lb = std::sqrt(b.squared_length());
        const double cr = std::sqrt(CGAL::cross_product(a, b).squared_length());
        c[h] = cr / (la * lb + a * b);
      }
    }
  }
  for(HD h : m.halfedges()) {
    if(wt == Weights::Cotan) {
      w[h] = c[h] + c[m.opposite(h)];
    } else if(wt == Weights::Wachspress) {
      // angles at j = target(h) in face(h) and in face(opposite(h)) (corner of prev(opposite(h)))
      const double len = edge_length(m, h);
      w[h] = (c[h] + c[m.prev(m.opposite(h))]) / (len * len);
    } else {
      // angles at source(h) in face(h) and in face(opposite(h)) (corner of next(opposite(h)))
      const double len = edge_length(m, h);
      w[h] = (c[h] + c[m.next(m.opposite(h))]) / len;
    }
  }
  return w;
}

// Direct compressed-column fill: column j holds -w(i->j) for interior neighbours i, and the
// diagonal sum_k w(j->k). Rows are sorted with a small insertion sort.
// (h runs over the halfedges i -> j incoming to j, so column j holds A_ij: no transpose needed.)
inline System assemble(const Mesh& m, const Border& bd, Weights wt)
{
  System S;
  double t0 = now_ms();
  const std::vector<double> w = halfedge_weights(m, wt);
  double t1 = now_ms();
  const int n = bd.n_interior;
  std::vector<VD> interior(n);
  for(VD v : m.vertices()) if(bd.idx[v] >= 0) interior[bd.idx[v]] = v;
  long nnz = 0;
  for(int j = 0; j < n; ++j) {
    nnz += 1;
    for(HD h : CGAL::halfedges_around_target(m.halfedge(interior[j]), m))
      if(bd.idx[m.source(h)] >= 0) ++nnz;
  }
  S.A.resize(n, n);
  S.A.resizeNonZeros(nnz);
  S.B.setZero(n, 2);
  int* outer = S.A.outerIndexPtr();
  int* inner = S.A.innerIndexPtr();
  double* val = S.A.valuePtr();
  long pos = 0;
  std::vector<std::pair<int, double>> col(64);
  for(int j = 0; j < n; ++j) {
    outer[j] = int(pos);
    int cnt = 0;
    double diag = 0, bu = 0, bv = 0;
    for(HD h : CGAL::halfedges_around_target(m.halfedge(interior[j]), m)) {
      const VD i = m.source(h);
      const HD out = m.opposite(h); // j -> i
      diag += w[out];
      if(bd.idx[i] >= 0) {
        if(cnt + 1 >= int(col.size())) col.resize(2 * col.size());
        col[cnt++] = {bd.idx[i], -w[h]};
      } else {
        bu += w[out] * bd.u[i];
        bv += w[out] * bd.v[i];
      }
    }
    col[cnt++] = {j, diag};
    for(int a = 1; a < cnt; ++a)
      for(int b = a; b > 0 && col[b - 1].first > col[b].first; --b) std::swap(col[b - 1], col[b]);
    for(int a = 0; a < cnt; ++a) { inner[pos] = col[a].first; val[pos] = col[a].second; ++pos; }
    // row j of the system: diag x_j - sum_i w(j->i) x_i = sum_border w(j->b) u_b
    S.B(j, 0) = bu;
    S.B(j, 1) = bv;
  }
  outer[n] = int(pos);
  double t2 = now_ms();
  S.t_weights = t1 - t0;
  S.t_fill = t2 - t1;
  return S;
}

} // namespace mp_bench

#endif // MP_BENCHMARK_COMMON_H
