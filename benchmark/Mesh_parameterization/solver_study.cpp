// Solver study for fixed-border (Tutte-style) parameterization systems.
//
// For a disk mesh (a generated ~1M-face bumpy disk, or any file readable by
// CGAL::IO::read_polygon_mesh), the border is mapped to the unit circle by arc
// length and the interior-vertex system  A_II X = -A_IB U_B  (two rhs columns,
// u and v) is assembled for
//   - symmetric weights : cotangent, uniform          (A_II symmetric positive definite)
//   - non-symmetric     : mean value (Floater 2003)   (A_II M-matrix, non-symmetric)
// and solved with a range of sparse solvers (Eigen, CHOLMOD, UMFPACK, Krylov
// methods). Assembly, symbolic analysis, numeric factorization and solve are
// timed separately; every configuration runs in a forked child so that the
// reported peak RSS (ru_maxrss of the child, which includes the mesh inherited
// from the parent) is per configuration.
//
// Build (Debian 12, SuiteSparse 5.12, OpenBLAS):
//   g++ -O2 -DNDEBUG -std=c++20 -I/usr/include/eigen3 -I/usr/include/suitesparse
//       solver_study.cpp -o solver_study -lcholmod -lumfpack -lamd -lcolamd
//       -lsuitesparseconfig -lopenblas -lgmp -lmpfr -ldl
// Usage:
//   solver_study [--disk RINGS | MESH_FILE] [--weights cotan|uniform|mvc|all]
//                [--solver NAME,NAME,...|all] [--exclude NAME,...] [--no-fork] [--tol 1e-10]
//   (--disk 408 gives 998,784 faces; default when no mesh is given)

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include "benchmark_common.h"

#include <Eigen/Sparse>
#include <Eigen/SparseLU>
#include <Eigen/CholmodSupport>
#include <Eigen/UmfPackSupport>
#include <unsupported/Eigen/IterativeSolvers>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <iostream>
#include <string>
#include <vector>

#include <dlfcn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

using namespace mp_bench; // Mesh, SpMat, DenseMat, now_ms, make_disk, map_border, assemble...

// --------------------------------------------------------------- assembly

// Reference assembly with triplets + setFromTriplets (timing comparison only).
static double assemble_triplets_ms(const Mesh& m, const Border& bd, Weights wt)
{
  double t0 = now_ms();
  const std::vector<double> w = halfedge_weights(m, wt);
  std::vector<Eigen::Triplet<double>> trip;
  trip.reserve(7 * std::size_t(bd.n_interior));
  DenseMat B = DenseMat::Zero(bd.n_interior, 2);
  for(VD v : m.vertices()) {
    const int i = bd.idx[v];
    if(i < 0) continue;
    double diag = 0;
    for(HD h : CGAL::halfedges_around_source(m.halfedge(v), m)) { // h: i -> j
      const VD vj = m.target(h);
      diag += w[h];
      if(bd.idx[vj] >= 0) trip.emplace_back(i, bd.idx[vj], -w[h]);
      else { B(i, 0) += w[h] * bd.u[vj]; B(i, 1) += w[h] * bd.v[vj]; }
    }
    trip.emplace_back(i, i, diag);
  }
  SpMat A(bd.n_interior, bd.n_interior);
  A.setFromTriplets(trip.begin(), trip.end());
  double t1 = now_ms();
  static volatile long sink;
  sink = long(A.nonZeros()); // keep the assembly from being optimized away
  return t1 - t0;
}

// ----------------------------------------------------------- preconditioner

// Preconditioner for Eigen's Krylov solvers: z = S^{-1} (r ./ s) with S factorized by CHOLMOD
// (S symmetric positive definite on the same pattern, s a diagonal row scaling).
struct CholmodPreconditioner
{
  using Factor = Eigen::CholmodSupernodalLLT<SpMat, Eigen::Lower>;
  const Factor* F = nullptr;
  Eigen::VectorXd inv_scale;
  using StorageIndex = int;
  enum { ColsAtCompileTime = Eigen::Dynamic, MaxColsAtCompileTime = Eigen::Dynamic };
  CholmodPreconditioner() = default;
  template <typename M> CholmodPreconditioner& analyzePattern(const M&) { return *this; }
  template <typename M> CholmodPreconditioner& factorize(const M&) { return *this; }
  template <typename M> CholmodPreconditioner& compute(const M&) { return *this; }
  template <typename Rhs> Eigen::VectorXd solve(const Rhs& b) const
  {
    if(inv_scale.size()) return F->solve(Eigen::VectorXd(b.cwiseProduct(inv_scale)));
    return F->solve(Eigen::VectorXd(b));
  }
  Eigen::ComputationInfo info() const { return Eigen::Success; }
  Eigen::Index rows() const { return inv_scale.size(); }
  Eigen::Index cols() const { return inv_scale.size(); }
};

// -------------------------------------------------------------- solver runs

struct Result
{
  double analyze = 0, factor = 0, solve = 0; // ms
  int it_u = -1, it_v = -1;
  double residual = 0;
  std::string note;
};

static double rel_residual(const SpMat& A, const DenseMat& X, const DenseMat& B)
{
  double r = 0;
  for(int c = 0; c < 2; ++c)
    r = std::max(r, (A * X.col(c) - B.col(c)).norm() / B.col(c).norm());
  return r;
}

static const char* ordering_name(int o)
{
  switch(o) {
    case CHOLMOD_NATURAL: return "natural";
    case CHOLMOD_GIVEN: return "given";
    case CHOLMOD_AMD: return "AMD";
    case CHOLMOD_METIS: return "METIS";
    case CHOLMOD_NESDIS: return "NESDIS";
    case CHOLMOD_COLAMD: return "COLAMD";
    case CHOLMOD_POSTORDERED: return "postordered";
    default: return "?";
  }
}

// CHOLMOD ordering: -1 = library default (nmethods = 0), else one forced method.
static void set_cholmod_ordering(cholmod_common& c, int ordering)
{
  if(ordering < 0) return;
  c.nmethods = 1;
  c.method[0].ordering = ordering;
  c.postorder = 1;
}

static std::string cholmod_note(const cholmod_common& c)
{
  char buf[160];
  std::snprintf(buf, sizeof buf, "ord=%s nnz(L)=%.2fM flops=%.2fG", ordering_name(c.method[c.selected].ordering),
                c.lnz / 1e6, c.fl / 1e9);
  return buf;
}

template <typename Solver>
static Result run_direct(Solver& s, const SpMat& A, const DenseMat& B, DenseMat& X)
{
  Result r;
  double t0 = now_ms();
  s.analyzePattern(A);
  double t1 = now_ms();
  s.factorize(A);
  double t2 = now_ms();
  if(s.info() != Eigen::Success) { r.note = "factorization FAILED"; return r; }
  X = s.solve(B);
  double t3 = now_ms();
  r.analyze = t1 - t0; r.factor = t2 - t1; r.solve = t3 - t2;
  r.residual = rel_residual(A, X, B);
  return r;
}

template <typename Solver>
static Result run_iterative(Solver& s, const SpMat& A, const DenseMat& B, DenseMat& X, double tol)
{
  Result r;
  s.setTolerance(tol);
  s.setMaxIterations(5000);
  double t0 = now_ms();
  s.compute(A);
  double t1 = now_ms();
  X.resize(A.rows(), 2);
  X.col(0) = s.solve(B.col(0)); r.it_u = int(s.iterations());
  bool ok = s.info() == Eigen::Success;
  X.col(1) = s.solve(B.col(1)); r.it_v = int(s.iterations());
  ok = ok && s.info() == Eigen::Success;
  double t2 = now_ms();
  r.factor = t1 - t0; r.solve = t2 - t1;
  r.residual = rel_residual(A, X, B);
  if(!ok) r.note = "NOT CONVERGED ";
  return r;
}

// Krylov solver preconditioned by a CHOLMOD factor of an SPD matrix P (given by make_P).
template <typename Krylov>
static Result run_cholmod_preconditioned(const SpMat& A, const DenseMat& B, DenseMat& X, double tol,
                                         const SpMat& P, const Eigen::VectorXd& inv_scale, double t_makeP)
{
  Result r;
  CholmodPreconditioner::Factor F;
  set_cholmod_ordering(F.cholmod(), CHOLMOD_AMD); // METIS analysis is ~10x slower here (see report)
  double t0 = now_ms();
  F.analyzePattern(P);
  double t1 = now_ms();
  F.factorize(P);
  double t2 = now_ms();
  if(F.info() != Eigen::Success) { r.note = "preconditioner not SPD: FAILED"; return r; }
  Krylov s;
  s.setTolerance(tol);
  s.setMaxIterations(2000);
  s.compute(A);
  s.preconditioner().F = &F;
  s.preconditioner().inv_scale = inv_scale;
  X.resize(A.rows(), 2);
  X.col(0) = s.solve(B.col(0)); r.it_u = int(s.iterations());
  bool ok = s.info() == Eigen::Success;
  X.col(1) = s.solve(B.col(1)); r.it_v = int(s.iterations());
  ok = ok && s.info() == Eigen::Success;
  double t3 = now_ms();
  r.analyze = t_makeP + (t1 - t0); r.factor = t2 - t1; r.solve = t3 - t2;
  r.residual = rel_residual(A, X, B);
  r.note = (ok ? "" : "NOT CONVERGED ") + cholmod_note(F.cholmod());
  return r;
}

// Pattern-preserving helpers for the non-symmetric study.
static SpMat symmetric_part(const SpMat& A)
{
  SpMat At = A.transpose();
  return SpMat(0.5 * (A + At));
}

struct Config
{
  std::string name;
  bool symmetric; // applies to symmetric (cotan/uniform) or non-symmetric (mvc) systems
  std::function<Result(const SpMat&, const DenseMat&, DenseMat&)> run;
};

static double g_tol = 1e-10;
static const Mesh* g_mesh = nullptr;
static const Border* g_border = nullptr;

static std::vector<Config> make_configs()
{
  using namespace Eigen;
  std::vector<Config> c;
  // ---- symmetric
  c.push_back({"eigen_simplicial_ldlt_amd", true, [](auto& A, auto& B, auto& X) {
                 SimplicialLDLT<SpMat, Lower, AMDOrdering<int>> s; return run_direct(s, A, B, X); }});
  c.push_back({"eigen_simplicial_llt_amd", true, [](auto& A, auto& B, auto& X) {
                 SimplicialLLT<SpMat, Lower, AMDOrdering<int>> s; return run_direct(s, A, B, X); }});
  auto cholmod_sn = [](int ordering) {
    return [ordering](const SpMat& A, const DenseMat& B, DenseMat& X) {
      CholmodSupernodalLLT<SpMat, Lower> s;
      set_cholmod_ordering(s.cholmod(), ordering);
      Result r = run_direct(s, A, B, X);
      r.note += cholmod_note(s.cholmod());
      return r;
    };
  };
  c.push_back({"cholmod_supernodal_default", true, cholmod_sn(-1)});
  c.push_back({"cholmod_supernodal_amd", true, cholmod_sn(CHOLMOD_AMD)});
  c.push_back({"cholmod_supernodal_metis", true, cholmod_sn(CHOLMOD_METIS)});
  c.push_back({"cholmod_supernodal_nesdis", true, cholmod_sn(CHOLMOD_NESDIS)});
  auto cholmod_simp = [](int ordering) {
    return [ordering](const SpMat& A, const DenseMat& B, DenseMat& X) {
      CholmodSimplicialLDLT<SpMat, Lower> s;
      set_cholmod_ordering(s.cholmod(), ordering);
      Result r = run_direct(s, A, B, X);
      r.note += cholmod_note(s.cholmod());
      return r;
    };
  };
  c.push_back({"cholmod_simplicial_ldlt_amd", true, cholmod_simp(CHOLMOD_AMD)});
  c.push_back({"cholmod_simplicial_ldlt_metis", true, cholmod_simp(CHOLMOD_METIS)});
  auto cholmod_auto = [](int ordering) {
    return [ordering](const SpMat& A, const DenseMat& B, DenseMat& X) {
      CholmodDecomposition<SpMat, Lower> s; // CHOLMOD_AUTO: simplicial or supernodal by flops/nnz(L)
      set_cholmod_ordering(s.cholmod(), ordering);
      Result r = run_direct(s, A, B, X);
      r.note += cholmod_note(s.cholmod());
      return r;
    };
  };
  c.push_back({"cholmod_auto_amd", true, cholmod_auto(CHOLMOD_AMD)});
  c.push_back({"cholmod_auto_metis", true, cholmod_auto(CHOLMOD_METIS)});
  c.push_back({"eigen_cg_ichol", true, [](auto& A, auto& B, auto& X) {
                 ConjugateGradient<SpMat, Lower | Upper, IncompleteCholesky<double, Lower, AMDOrdering<int>>> s;
                 return run_iterative(s, A, B, X, g_tol); }});
  // ---- non-symmetric
  c.push_back({"eigen_sparselu_colamd", false, [](auto& A, auto& B, auto& X) {
                 SparseLU<SpMat, COLAMDOrdering<int>> s; return run_direct(s, A, B, X); }});
  c.push_back({"eigen_sparselu_amd", false, [](auto& A, auto& B, auto& X) {
                 SparseLU<SpMat, AMDOrdering<int>> s; return run_direct(s, A, B, X); }});
  auto umf = [](double ordering) {
    return [ordering](const SpMat& A, const DenseMat& B, DenseMat& X) {
      UmfPackLU<SpMat> s;
      if(ordering >= 0) s.umfpackControl()(UMFPACK_ORDERING) = ordering;
      Result r = run_direct(s, A, B, X);
      return r;
    };
  };
  c.push_back({"umfpack_default", false, umf(-1)});
  c.push_back({"umfpack_metis", false, umf(UMFPACK_ORDERING_METIS)});
  c.push_back({"eigen_bicgstab_ilut", false, [](auto& A, auto& B, auto& X) {
                 BiCGSTAB<SpMat, IncompleteLUT<double>> s; return run_iterative(s, A, B, X, g_tol); }});
  // CHOLMOD-preconditioned Krylov methods. The preconditioner is built from the mesh:
  //   cotan / uniform Laplacian on the same pattern, rows rescaled to match diag(A);
  //   or the symmetric part (A + A^T)/2 of the mean value matrix.
  auto precond = [](int kind, bool gmres) {
    return [kind, gmres](const SpMat& A, const DenseMat& B, DenseMat& X) {
      double t0 = now_ms();
      SpMat P;
      Eigen::VectorXd inv_scale;
      if(kind == 2) {
        P = symmetric_part(A);
      } else {
        P = assemble(*g_mesh, *g_border, kind == 0 ? Weights::Cotan : Weights::Uniform).A;
        inv_scale = P.diagonal().cwiseQuotient(A.diagonal()); // (D_A D_P^{-1})^{-1}
      }
      double t1 = now_ms();
      if(gmres) {
        return run_cholmod_preconditioned<GMRES<SpMat, CholmodPreconditioner>>(A, B, X, g_tol, P, inv_scale, t1 - t0);
      }
      return run_cholmod_preconditioned<BiCGSTAB<SpMat, CholmodPreconditioner>>(A, B, X, g_tol, P, inv_scale, t1 - t0);
    };
  };
  c.push_back({"bicgstab_cholmod(cotan)", false, precond(0, false)});
  c.push_back({"gmres_cholmod(cotan)", false, precond(0, true)});
  c.push_back({"bicgstab_cholmod(uniform)", false, precond(1, false)});
  c.push_back({"bicgstab_cholmod(sym(A))", false, precond(2, false)});
  c.push_back({"gmres_cholmod(sym(A))", false, precond(2, true)});
  return c;
}

// ------------------------------------------------------------------- report

int main(int argc, char** argv)
{
  std::string file, weights = "all", solver = "all", exclude;
  int rings = 408;
  bool use_fork = true;
  for(int a = 1; a < argc; ++a) {
    std::string s = argv[a];
    if(s == "--disk" && a + 1 < argc) rings = std::atoi(argv[++a]);
    else if(s == "--weights" && a + 1 < argc) weights = argv[++a];
    else if(s == "--solver" && a + 1 < argc) solver = argv[++a];
    else if(s == "--exclude" && a + 1 < argc) exclude = argv[++a];
    else if(s == "--tol" && a + 1 < argc) g_tol = std::atof(argv[++a]);
    else if(s == "--no-fork") use_fork = false;
    else file = s;
  }
  print_blas_info();

  Mesh mesh;
  double t0 = now_ms();
  if(file.empty()) mesh = make_disk(rings);
  else if(!CGAL::IO::read_polygon_mesh(file, mesh) || mesh.is_empty()) { std::cerr << "cannot read " << file << "\n"; return 1; }
  double t1 = now_ms();
  const Border border = map_border(mesh);
  g_mesh = &mesh;
  g_border = &border;
  std::printf("# mesh %s: V=%zu F=%zu interior=%d (load/generate %.0f ms, RSS after load %.0f MB)\n",
              file.empty() ? ("disk(" + std::to_string(rings) + ")").c_str() : file.c_str(),
              std::size_t(mesh.number_of_vertices()), std::size_t(mesh.number_of_faces()), border.n_interior,
              t1 - t0, current_rss_kb() / 1024.0);
  std::printf("%-8s %-30s %8s %8s %8s %8s %8s %9s %9s %10s %8s  %s\n", "weights", "solver", "assembly", "analyze",
              "factor", "solve", "total", "iters", "residual", "solve-only", "peakMB", "notes");
  std::fflush(stdout);

  const std::vector<Config> configs = make_configs();
  const Weights all_w[] = {Weights::Cotan, Weights::Uniform, Weights::MeanValue};
  for(Weights wt : all_w) {
    if(weights != "all" && weights != name(wt)) continue;
    {
      System S = assemble(mesh, border, wt);
      double tt = assemble_triplets_ms(mesh, border, wt);
      std::printf("# %s: n=%ld nnz=%ld assembly: weights %.0f ms + CSC fill %.0f ms (triplets+setFromTriplets: %.0f ms)\n",
                  name(wt), long(S.A.rows()), long(S.A.nonZeros()), S.t_weights, S.t_fill, tt);
      std::fflush(stdout);
    }
    for(const Config& cfg : configs) {
      if(cfg.symmetric != (wt != Weights::MeanValue)) continue;
      if(solver != "all" && ("," + solver + ",").find("," + cfg.name + ",") == std::string::npos) continue;
      if(("," + exclude + ",").find("," + cfg.name + ",") != std::string::npos) continue;
      int fd[2];
      if(use_fork && pipe(fd) != 0) { std::perror("pipe"); return 1; }
      pid_t pid = use_fork ? fork() : 0;
      if(pid == 0) {
        System S = assemble(mesh, border, wt);
        DenseMat X;
        Result r = cfg.run(S.A, S.B, X);
        const double assembly = S.t_weights + S.t_fill;
        char its[32] = "-";
        if(r.it_u >= 0) std::snprintf(its, sizeof its, "%d/%d", r.it_u, r.it_v);
        char line[512];
        std::snprintf(line, sizeof line, "%-8s %-30s %8.0f %8.0f %8.0f %8.0f %8.0f %9s %9.1e %10.0f", name(wt),
                      cfg.name.c_str(), assembly, r.analyze, r.factor, r.solve,
                      assembly + r.analyze + r.factor + r.solve, its, r.residual, r.analyze + r.factor + r.solve);
        std::string out = std::string(line) + "|" + r.note;
        if(!use_fork) {
          struct rusage ru;
          getrusage(RUSAGE_SELF, &ru);
          std::printf("%s %8.0f  %s\n", line, ru.ru_maxrss / 1024.0, r.note.c_str());
          std::fflush(stdout);
          continue;
        }
        close(fd[0]);
        if(write(fd[1], out.data(), out.size()) < 0) {}
        close(fd[1]);
        _exit(0);
      }
      close(fd[1]);
      std::string out;
      char buf[1024];
      ssize_t k;
      while((k = read(fd[0], buf, sizeof buf)) > 0) out.append(buf, std::size_t(k));
      close(fd[0]);
      int status = 0;
      struct rusage ru;
      wait4(pid, &status, 0, &ru);
      if(out.empty()) {
        std::printf("%-8s %-30s  CRASHED (status %d)\n", name(wt), cfg.name.c_str(), status);
      } else {
        const std::size_t bar = out.find('|');
        std::printf("%s %8.0f  %s\n", out.substr(0, bar).c_str(), ru.ru_maxrss / 1024.0, out.substr(bar + 1).c_str());
      }
      std::fflush(stdout);
    }
  }
  return 0;
}
