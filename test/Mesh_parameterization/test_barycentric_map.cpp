// Barycentric maps (course ch. 3): linear reproduction, bijectivity on convex borders, the
// Wachspress singularity of course Fig. 3.4, solvers and weight policies.
#include "test_utils.h"

#include <CGAL/Mesh_parameterization/fixed_border.h>
#include <CGAL/Mesh_parameterization/validity/uv_orientation.h>
#ifdef CGAL_MESH_PARAMETERIZATION_HAS_CHOLMOD
#include <CGAL/Mesh_parameterization/solvers/cholmod_solver.h>
#include <CGAL/Mesh_parameterization/solvers/supernodal_unpivoted_ldu.h>
#endif

#include <boost/test/unit_test.hpp>

#include <algorithm>
#include <filesystem>
#include <map>
#include <set>
#include <cmath>
#include <complex>
#include <cstdio>
#include <cstdint>
#include <limits>
#if defined(__unix__)
#include <unistd.h>
#endif

namespace MP = CGAL::Mesh_parameterization;
using namespace mp_test;

namespace {

using Uv_map = Mesh::Property_map<vertex_descriptor, Point_2>;

Uv_map add_uv(Mesh& m) { return m.add_property_map<vertex_descriptor, Point_2>("v:uv").first; }

// largest difference between uv and 3D edge lengths
double edge_length_error(const Mesh& m, const Uv_map& uv)
{
  double err = 0;
  for(auto e : m.edges()) {
    const auto h = m.halfedge(e);
    const double d3 = std::sqrt(CGAL::squared_distance(m.point(m.source(h)), m.point(m.target(h))));
    const double d2 = std::sqrt(CGAL::squared_distance(uv[m.source(h)], uv[m.target(h)]));
    err = std::max(err, std::abs(d3 - d2));
  }
  return err;
}

double max_difference(const Mesh& m, const Uv_map& a, const Uv_map& b)
{
  double d = 0;
  for(auto v : m.vertices())
    d = std::max({d, std::abs(a[v].x() - b[v].x()), std::abs(a[v].y() - b[v].y())});
  return d;
}

// the result of a map with the border projected on its plane, and its edge length error
template <typename Weights>
std::pair<MP::Result, double> reproduce(Mesh& disk, Weights w)
{
  Uv_map uv = add_uv(disk);
  MP::Result r = MP::barycentric_map(disk, uv, MP::parameters::weights(w).border_shape(MP::Projected_border{}));
  const double error = r ? edge_length_error(disk, uv) : -1.;
  return {r, error};
}

} // namespace

BOOST_AUTO_TEST_SUITE(barycentric_map)

BOOST_AUTO_TEST_CASE(weights_with_linear_reproduction_reproduce_a_planar_disk)
{
  Mesh disk = make_planar_disk(10, 1.0);
  for(auto [r, error] : {reproduce(disk, MP::Wachspress_weights{}), reproduce(disk, MP::Discrete_harmonic_weights{}),
                         reproduce(disk, MP::Mean_value_weights{}), reproduce(disk, MP::Shape_preserving_weights{})}) {
    BOOST_TEST_REQUIRE(bool(r), r.message());
    BOOST_TEST(error < 1e-9, r.method << ": " << error);
    BOOST_TEST(r.validity->flipped_faces == 0u);
  }
  // Tutte's and the chord weights ignore the geometry: they do not reproduce it
  for(auto [r, error] : {reproduce(disk, MP::Uniform_weights{}), reproduce(disk, MP::Chord_weights{})}) {
    BOOST_TEST_REQUIRE(bool(r), r.message());
    BOOST_TEST(error > 1e-3, r.method << ": " << error);
  }
}

// Faces that a square border makes degenerate in exact arithmetic. Split the interior vertices
// into the components of the graph without the border vertices; by the maximum principle, a
// component whose border neighbours all lie on one side of the square lies on that side too.
// A face whose three vertices lie on one side (border vertices on it, or such components) is
// collinear; floating point may give it either sign.
std::set<Mesh::Face_index> faces_forced_onto_a_side(const Mesh& m, const Uv_map& uv)
{
  auto sides_of = [&](const Point_2& p) {
    return (p.y() == 0 ? 1 : 0) | (p.x() == 1 ? 2 : 0) | (p.y() == 1 ? 4 : 0) | (p.x() == 0 ? 8 : 0);
  };
  std::map<vertex_descriptor, int> sides; // bit mask of the sides a vertex lies on
  for(auto v : m.vertices())
    if(m.is_border(v)) sides[v] = sides_of(uv[v]);
  std::set<vertex_descriptor> done;
  for(auto seed : m.vertices()) {
    if(m.is_border(seed) || done.count(seed)) continue;
    std::vector<vertex_descriptor> component{seed}, stack{seed};
    done.insert(seed);
    int common = 15;
    while(!stack.empty()) {
      const auto v = stack.back();
      stack.pop_back();
      for(auto w : CGAL::vertices_around_target(m.halfedge(v), m)) {
        if(m.is_border(w)) common &= sides[w];
        else if(done.insert(w).second) {
          component.push_back(w);
          stack.push_back(w);
        }
      }
    }
    for(auto v : component) sides[v] = common;
  }
  std::set<Mesh::Face_index> forced;
  for(auto f : m.faces()) {
    int common = 15;
    for(auto v : CGAL::vertices_around_face(m.halfedge(f), m)) common &= sides[v];
    if(common) forced.insert(f);
  }
  return forced;
}

// Tutte-Floater on each file: positive weights on a circle give a bijection; on a square, only
// the faces with all their corners on one side may be flat. Returns the number of such faces.
std::size_t check_positive_weights_never_flip(const std::vector<std::string>& files)
{
  std::size_t forced_total = 0;
  for(const auto& file : files) {
    const std::string name = std::filesystem::path(file).filename().string();
    Mesh m = read_mesh(file);
    BOOST_TEST_REQUIRE(m.number_of_faces() > 0u, name);
    Uv_map uv = add_uv(m);
    auto check = [&](auto weights, auto shape) {
      const MP::Result r = MP::barycentric_map(m, uv, MP::parameters::weights(weights).border_shape(shape));
      BOOST_TEST_REQUIRE(uv_written(r), name);
      BOOST_TEST(r.negative_weights == 0u);
      std::vector<Mesh::Face_index> flipped;
      const auto counts = MP::count_uv_orientations(m, uv, &flipped);
      BOOST_TEST(counts.clockwise == r.validity->flipped_faces);
      BOOST_TEST(counts.degenerate == r.validity->degenerate_uv_faces);
      if constexpr(std::is_same_v<decltype(shape), MP::Circle_border>) {
        // Tutte-Floater: positive weights on a strictly convex border give a bijection
        BOOST_TEST(r.validity->flipped_faces == 0u, name << ", " << r.method << ": " << r.validity->flipped_faces << " flips");
        BOOST_TEST(r.validity->degenerate_uv_faces == 0u, name << ", " << r.method);
        // and the judge confirms it: no fold, no border intersection, no overlap
        BOOST_TEST(r.is_bijective(), name << ", " << r.method);
        BOOST_TEST(*r.validity->border_intersections == 0u, name << ", " << r.method);
      } else {
        // on a square, faces with all their vertices on one side are collinear (the theorem
        // needs them absent); every other face is positively oriented
        const auto forced = faces_forced_onto_a_side(m, uv);
        forced_total += forced.size();
        std::size_t unforced_bad = 0;
        for(auto f : m.faces()) {
          const auto h = m.halfedge(f);
          const bool ccw = CGAL::orientation(uv[m.source(h)], uv[m.target(h)], uv[m.target(m.next(h))]) == CGAL::LEFT_TURN;
          if(!ccw && !forced.count(f)) ++unforced_bad;
        }
        if(name == "maze.obj") {
          // The maze's corridors that run along one side of the square are squeezed onto it:
          // the harmonic-like map decays exponentially along a corridor, below the resolution
          // of doubles, so hundreds of faces come out flat or flipped. The result says so
          // (the counts above are checked); the circle border has none of them.
          BOOST_TEST(r.validity->flipped_faces + r.validity->degenerate_uv_faces > forced.size());
        } else {
          BOOST_TEST(unforced_bad == 0u, name << ", " << r.method << ", square: " << unforced_bad);
          BOOST_TEST(r.validity->flipped_faces == 0u, name << ", " << r.method << ", square");
          BOOST_TEST(r.validity->degenerate_uv_faces <= forced.size());
        }
      }
    };
    auto run = [&](auto s) {
      check(MP::Uniform_weights{}, s);
      check(MP::Chord_weights{}, s);
      check(MP::Mean_value_weights{}, s);
      check(MP::Shape_preserving_weights{}, s);
    };
    run(MP::Circle_border{});
    run(MP::Square_border{});
  }
  return forced_total;
}

BOOST_AUTO_TEST_CASE(positive_weights_on_convex_borders_never_flip)
{
  std::vector<std::string> bundled;
  for(const auto& name : shared_open_disks())
    if(std::filesystem::exists(data_file(name))) bundled.push_back(data_file(name));
  BOOST_TEST_REQUIRE(bundled.size() >= 8u);
  // maze.obj has 109 border ears: the square's case is exercised
  BOOST_TEST(check_positive_weights_never_flip(bundled) > 0u);
}

BOOST_AUTO_TEST_CASE(positive_weights_never_flip_on_the_shared_disks,
                     *boost::unit_test::precondition(shared_set_present{}))
{
  check_positive_weights_never_flip(shared_only_open_disks());
}

BOOST_AUTO_TEST_CASE(vanishing_wachspress_weight_sum_is_reported)
{
  // Course Fig. 3.4 (its coordinates are not in the text): a planar fan around x = (0, 0) with
  // neighbours (a, 0), (1, 1), (-1, 1), (-1, -1), (1, -1). The Wachspress weights are
  // 4(a - 1)/a², 2/a, 2, 2, 2/a, and they sum to 4(a² + 2a - 1)/a² = 0 for a = √2 - 1.
  Mesh fan;
  const auto c = fan.add_vertex(Point_3(0, 0, 0));
  const double a = std::sqrt(2.) - 1;
  const std::vector<vertex_descriptor> n{fan.add_vertex(Point_3(a, 0, 0)), fan.add_vertex(Point_3(1, 1, 0)),
                                         fan.add_vertex(Point_3(-1, 1, 0)), fan.add_vertex(Point_3(-1, -1, 0)),
                                         fan.add_vertex(Point_3(1, -1, 0))};
  for(std::size_t k = 0; k < n.size(); ++k) fan.add_face(c, n[k], n[(k + 1) % n.size()]);
  Uv_map uv = add_uv(fan);
  const MP::Result r = MP::barycentric_map(fan, uv, MP::parameters::weights(MP::Wachspress_weights{}));
  BOOST_TEST(r.status() == MP::Status::Vanishing_weight_sum, r.message());
  // mean value weights are always positive and fine here
  const MP::Result mv = MP::barycentric_map(fan, uv);
  BOOST_TEST(bool(mv));
  BOOST_TEST(mv.validity->flipped_faces == 0u);
  BOOST_TEST(std::isfinite(uv[c].x()));
}

BOOST_AUTO_TEST_CASE(negative_weights_are_counted)
{
  // the vertex (a, 0) of the fan above is reflex: Wachspress weights are negative there, and a
  // harmonic weight is negative where the opposite angles sum to more than pi
  Mesh m = make_disk(8, [](double x, double y) { return 0.8 * std::sin(4 * x) * std::cos(3 * y); }, 1.0);
  Uv_map uv = add_uv(m);
  const MP::Result h = MP::barycentric_map(m, uv, MP::parameters::weights(MP::Discrete_harmonic_weights{}));
  BOOST_REQUIRE(bool(h));
  const MP::Result mv = MP::barycentric_map(m, uv, MP::parameters::weights(MP::Mean_value_weights{}));
  BOOST_REQUIRE(bool(mv));
  BOOST_TEST(mv.negative_weights == 0u);
  // count the negative cotangent weights by hand
  std::size_t expected = 0;
  for(auto v : m.vertices()) {
    if(m.is_border(v)) continue;
    std::vector<double> w;
    MP::Discrete_harmonic_weights{}.one_ring_weights(v, m, m.points(), w);
    expected += std::size_t(std::count_if(w.begin(), w.end(), [](double x) { return x < 0; }));
  }
  BOOST_TEST(expected > 0u);
  BOOST_TEST(h.negative_weights == expected);
}

BOOST_AUTO_TEST_CASE(every_solver_gives_the_same_map)
{
  Mesh m = read_mesh(data_file("nefertiti.off"));
  Uv_map reference = add_uv(m);
  auto other = m.add_property_map<vertex_descriptor, Point_2>("v:other").first;
  const auto harmonic = MP::parameters::weights(MP::Discrete_harmonic_weights{});
  BOOST_REQUIRE(MP::barycentric_map(m, reference, harmonic.solver(MP::Eigen_simplicial_ldlt{})));
  auto agree = [&](auto solver, double tol) {
    const MP::Result r = MP::barycentric_map(m, other, harmonic.solver(solver));
    BOOST_TEST_REQUIRE(bool(r), r.message());
    if constexpr(!std::is_same_v<decltype(solver), MP::Default_solver>)
      BOOST_TEST(r.solver == std::string(solver.name()));
    else // a small symmetric system
      BOOST_TEST(r.solver == "Eigen SimplicialLDLT");
    BOOST_TEST(max_difference(m, reference, other) < tol, r.solver << ": " << max_difference(m, reference, other));
  };
  agree(MP::Eigen_sparse_lu{}, 1e-10);
  agree(MP::Eigen_conjugate_gradient<>{}, 1e-7);
  agree(MP::Eigen_bicgstab<>{}, 1e-7);
  agree(MP::SOR_solver{}, 1e-7);
  agree(MP::Default_solver{}, 1e-10);
#ifdef CGAL_MESH_PARAMETERIZATION_HAS_CHOLMOD
  for(auto o : {MP::Cholmod_ordering::Automatic, MP::Cholmod_ordering::Amd, MP::Cholmod_ordering::Metis,
                MP::Cholmod_ordering::Nesdis}) {
    MP::Cholmod_supernodal_llt s;
    s.ordering = o;
    agree(s, 1e-10);
  }
  MP::Cholmod_supernodal_llt threaded; // the process's own thread settings, 4 KB pages
  threaded.threads = 0;
  threaded.huge_pages = false;
  agree(threaded, 1e-10);
#endif
  agree(MP::Unpivoted_ldu{}, 1e-10);
  // non-symmetric weights: LU, LDU, BiCGSTAB and SOR agree too
  const auto mean_value = MP::parameters::weights(MP::Mean_value_weights{});
  BOOST_REQUIRE(MP::barycentric_map(m, reference, mean_value.solver(MP::Eigen_sparse_lu{})));
  BOOST_REQUIRE(MP::barycentric_map(m, other, mean_value.solver(MP::Unpivoted_ldu{})));
  BOOST_TEST(max_difference(m, reference, other) < 1e-12);
  const MP::Result by_default = MP::barycentric_map(m, other, mean_value);
  BOOST_TEST(by_default.solver == "unpivoted sparse LDU");
  BOOST_TEST(max_difference(m, reference, other) < 1e-12);
#ifdef CGAL_MESH_PARAMETERIZATION_HAS_CHOLMOD
  BOOST_REQUIRE(MP::barycentric_map(m, other, mean_value.solver(MP::Supernodal_unpivoted_ldu{})));
  BOOST_TEST(max_difference(m, reference, other) < 1e-12);
#endif
  BOOST_REQUIRE(MP::barycentric_map(m, other, mean_value.solver(MP::Eigen_bicgstab<>{})));
  BOOST_TEST(max_difference(m, reference, other) < 1e-7);
  BOOST_REQUIRE(MP::barycentric_map(m, other, mean_value.solver(MP::SOR_solver{})));
  BOOST_TEST(max_difference(m, reference, other) < 1e-7);
}

#ifdef CGAL_MESH_PARAMETERIZATION_HAS_CHOLMOD
// The thread limit of Cholmod_supernodal_llt holds inside a call and is undone after it, nested
// scopes included; the huge-page allocators replace SuiteSparse's only if they are its defaults.
BOOST_AUTO_TEST_CASE(cholmod_thread_limit_is_scoped)
{
  const MP::internal::Thread_control_functions& f = MP::internal::Thread_control_functions::instance();
  if(!f.blas_set) BOOST_TEST_MESSAGE("OpenBLAS is not the BLAS here: its thread limit is not tested");
  if(!f.omp_set_levels) BOOST_TEST_MESSAGE("no OpenMP runtime is loaded: its limit is not tested");
  if(f.blas_set) f.blas_set(2);
  const int blas_before = f.blas_set ? f.blas_get() : 0;
  const int levels_before = f.omp_set_levels ? f.omp_get_levels() : 0;
  {
    MP::internal::Scoped_solver_threads outer(1);
    if(f.blas_set) BOOST_TEST(f.blas_get() == 1);
    if(f.omp_set_levels) BOOST_TEST(f.omp_get_levels() == 0);
    {
      MP::internal::Scoped_solver_threads inner(1);
      if(f.blas_set) BOOST_TEST(f.blas_get() == 1);
    }
    if(f.blas_set) BOOST_TEST(f.blas_get() == 1); // the outer scope still holds
    if(f.omp_set_levels) BOOST_TEST(f.omp_get_levels() == 0);
  }
  if(f.blas_set) BOOST_TEST(f.blas_get() == blas_before);
  if(f.omp_set_levels) BOOST_TEST(f.omp_get_levels() == levels_before);
  {
    MP::internal::Scoped_solver_threads untouched(0);
    if(f.blas_set) BOOST_TEST(f.blas_get() == blas_before);
    if(f.omp_set_levels) BOOST_TEST(f.omp_get_levels() == levels_before);
  }

  // a factorization and a solve leave the settings as they found them, and solve correctly
  MP::Sparse_matrix A(3, 3);
  A.insert(0, 0) = 4;
  A.insert(1, 0) = 1;
  A.insert(0, 1) = 1;
  A.insert(1, 1) = 3;
  A.insert(2, 2) = 2;
  A.makeCompressed();
  MP::Dense_matrix B(3, 1), X;
  B << 1, 2, 3;
  MP::Cholmod_supernodal_llt s;
  BOOST_REQUIRE(s.factor(A));
  BOOST_REQUIRE(s.solve(B, X));
  BOOST_TEST((A * X - B).norm() < 1e-14);
  if(f.blas_set) BOOST_TEST(f.blas_get() == blas_before);
  if(f.omp_set_levels) BOOST_TEST(f.omp_get_levels() == levels_before);

  // the allocators: installed over the C library's (this test program installs no other)
#if defined(__linux__) && defined(MADV_HUGEPAGE) && SUITESPARSE_MAIN_VERSION < 7
  BOOST_TEST(SuiteSparse_config.malloc_func == &MP::internal::huge_page_malloc);
  BOOST_TEST(SuiteSparse_config.calloc_func == &MP::internal::huge_page_calloc);
  BOOST_TEST(SuiteSparse_config.realloc_func == &MP::internal::huge_page_realloc);
  BOOST_TEST(SuiteSparse_config.free_func == &MP::internal::huge_page_free);
  // a large block: a mapping of its own, aligned on 2 MB, zeroed by calloc, its content kept
  // by realloc whichever way it goes
  MP::internal::Huge_page_blocks& blocks = MP::internal::Huge_page_blocks::instance();
  const std::size_t n = std::size_t(3) << 20;
  auto* p = static_cast<unsigned char*>(MP::internal::huge_page_calloc(n, 4)); // 12 MB
  BOOST_REQUIRE(p != nullptr);
  BOOST_TEST(reinterpret_cast<std::uintptr_t>(p) % (std::uintptr_t(2) << 20) == 0);
  BOOST_TEST(blocks.size_of(p) == 4 * n);
  BOOST_TEST(p[0] == 0);
  BOOST_TEST(p[4 * n - 1] == 0);
  p[0] = 7;
  p[4 * n - 1] = 9;
  p = static_cast<unsigned char*>(MP::internal::huge_page_realloc(p, 5 * n)); // grows
  BOOST_REQUIRE(p != nullptr);
  BOOST_TEST(p[0] == 7);
  BOOST_TEST(p[4 * n - 1] == 9);
  p = static_cast<unsigned char*>(MP::internal::huge_page_realloc(p, 1000)); // to the C library's
  BOOST_REQUIRE(p != nullptr);
  BOOST_TEST(blocks.size_of(p) == 0);
  BOOST_TEST(p[0] == 7);
  MP::internal::huge_page_free(p);
  // a small block is the C library's, and stays one when it grows
  void* q = MP::internal::huge_page_malloc(100);
  BOOST_REQUIRE(q != nullptr);
  BOOST_TEST(blocks.size_of(q) == 0);
  q = MP::internal::huge_page_realloc(q, 4 * n);
  BOOST_REQUIRE(q != nullptr);
  BOOST_TEST(blocks.size_of(q) == 0);
  MP::internal::huge_page_free(q);
  MP::internal::huge_page_free(nullptr);
  void* r = MP::internal::huge_page_malloc(4 * n);
  BOOST_TEST(blocks.size_of(r) == 4 * n);
  MP::internal::huge_page_free(r);
  BOOST_TEST(blocks.size_of(r) == 0);
#endif
}

// An indefinite matrix: the factorization says so by its return value, and CHOLMOD writes
// nothing on standard output (minimize_distortion() factors such matrices before shifting them).
BOOST_AUTO_TEST_CASE(cholmod_refuses_an_indefinite_matrix_quietly)
{
  MP::Sparse_matrix A(2, 2), P(2, 2);
  A.insert(0, 0) = 1;
  A.insert(1, 0) = 2;
  A.insert(0, 1) = 2;
  A.insert(1, 1) = 1; // eigenvalues 3 and -1
  A.makeCompressed();
  P = A;
  P.coeffRef(1, 1) = 5; // definite, same pattern
  MP::Cholmod_supernodal_llt s;
#if defined(__unix__)
  std::fflush(stdout);
  std::FILE* sink = std::tmpfile();
  BOOST_REQUIRE(sink != nullptr);
  const int saved = dup(1);
  BOOST_REQUIRE(saved >= 0);
  BOOST_REQUIRE(dup2(fileno(sink), 1) >= 0);
#endif
  const bool factored = s.factor(A);
  const bool positive = s.is_positive_definite();
  const bool refactored_definite = s.refactor(P);
  const bool refactored_indefinite = s.refactor(A);
#if defined(__unix__)
  std::fflush(stdout);
  dup2(saved, 1);
  close(saved);
  std::fseek(sink, 0, SEEK_END);
  const long printed = std::ftell(sink);
  std::fclose(sink);
  BOOST_TEST(printed == 0);
#endif
  BOOST_TEST(!factored);
  BOOST_TEST(!positive);
  BOOST_TEST(refactored_definite);
  BOOST_TEST(!refactored_indefinite);
  BOOST_TEST(s.negative_pivots() == std::numeric_limits<std::size_t>::max());
}
#endif

// The Hermitian factorizations of the solver traits solve a complex Hermitian system, reading
// its lower triangle only.
BOOST_AUTO_TEST_CASE(hermitian_factorizations_solve)
{
  using C = std::complex<double>;
  const int n = 40;
  std::vector<Eigen::Triplet<C>> t;
  for(int i = 0; i < n; ++i) {
    t.emplace_back(i, i, C(4 + 0.1 * i, 0));
    if(i + 1 < n) t.emplace_back(i + 1, i, C(-1, 0.3 * std::sin(i)));
    if(i + 7 < n) t.emplace_back(i + 7, i, C(0.2 * std::cos(i), -0.5));
  }
  MP::Complex_sparse_matrix lower(n, n);
  lower.setFromTriplets(t.begin(), t.end());
  const Eigen::MatrixXcd full = Eigen::MatrixXcd(lower).selfadjointView<Eigen::Lower>();
  MP::Complex_dense_matrix B(n, 2), X;
  for(int i = 0; i < n; ++i) B(i, 0) = C(1, i), B(i, 1) = C(std::sin(i), -1);
  auto check = [&](auto solver, const std::string& expected) {
    BOOST_TEST_CONTEXT(expected)
    {
      BOOST_REQUIRE(solver.factor_hermitian(lower));
      BOOST_REQUIRE(solver.solve_hermitian(B, X));
      BOOST_TEST((full * X - B).norm() < 1e-12 * B.norm());
      BOOST_TEST(std::string(solver.name()) == expected);
    }
  };
  check(MP::Eigen_simplicial_ldlt{}, "Eigen SimplicialLDLT");
  check(MP::Default_solver{}, "Eigen SimplicialLDLT");
#ifdef CGAL_MESH_PARAMETERIZATION_HAS_CHOLMOD
  check(MP::Cholmod_supernodal_llt{}, "CHOLMOD supernodal LLT");
  MP::Default_solver supernodal;
  supernodal.hermitian_supernodal_threshold = n;
  check(supernodal, "CHOLMOD supernodal LLT");
  // an indefinite Hermitian matrix: the LL^T refuses it
  MP::Complex_sparse_matrix indefinite = lower;
  indefinite.coeffRef(5, 5) = C(-3, 0);
  MP::Cholmod_supernodal_llt s;
  BOOST_TEST(!s.factor_hermitian(indefinite));
#endif
  // nothing factored yet
  MP::Eigen_simplicial_ldlt fresh;
  BOOST_TEST(!fresh.solve_hermitian(B, X));
}

// The default solver factors a system whose factorization is little work simplicially, and one
// whose factorization is much work supernodally (when CHOLMOD is there), or simplicially when the
// caller needs the inertia; moving between the two on one pattern gives the right answers.
BOOST_AUTO_TEST_CASE(default_solver_chooses_by_work_and_inertia)
{
  // a path (its factor has one entry per column) and a dense matrix (119 per column in the
  // first): diagonally dominant, so the signs of the diagonal are those of the eigenvalues
  auto matrix = [](int n, bool dense, int negative) {
    std::vector<Eigen::Triplet<double>> t;
    for(int j = 0; j < n; ++j)
      for(int i = j; i < n; ++i) {
        if(i == j) t.emplace_back(i, j, j < negative ? -double(n) : double(n));
        else if(dense || i == j + 1) t.emplace_back(i, j, 1. / (1 + i - j));
      }
    MP::Sparse_matrix lower(n, n);
    lower.setFromTriplets(t.begin(), t.end());
    return MP::Sparse_matrix(lower.selfadjointView<Eigen::Lower>());
  };
  const int n = 120;
  const MP::Sparse_matrix path = matrix(n, false, 0), dense = matrix(n, true, 0), indefinite = matrix(n, true, 5);
  const MP::Dense_matrix B = MP::Dense_matrix::Ones(n, 1);
  MP::Dense_matrix X;
  auto solves = [&](MP::Default_solver& s, const MP::Sparse_matrix& A) {
    return s.solve(B, X) && (A * X - B).norm() < 1e-12 * B.norm();
  };
  // the path's factorization takes 119 multiply-adds, the dense matrix's 5.7e5: the thresholds
  // between them
  MP::Default_solver s;
  s.supernodal_operations = s.hermitian_supernodal_operations = 1e5;
  s.set_symmetric(true);
  BOOST_REQUIRE(s.factor(path));
  BOOST_TEST(std::string(s.name()) == "Eigen SimplicialLDLT");
  BOOST_TEST(solves(s, path));
  BOOST_REQUIRE(s.factor(dense));
  BOOST_TEST(solves(s, dense));
#ifdef CGAL_MESH_PARAMETERIZATION_HAS_CHOLMOD
  BOOST_TEST(std::string(s.name()) == "CHOLMOD supernodal LLT");
  BOOST_TEST(s.negative_pivots() == 0u);
  // the same pattern with 5 negative eigenvalues: the LL^T refuses it, the LDL^T counts them
  BOOST_TEST(!s.refactor(indefinite));
  s.set_inertia_needed(true);
  BOOST_REQUIRE(s.refactor(indefinite));
  BOOST_TEST(std::string(s.name()) == "Eigen SimplicialLDLT");
  BOOST_TEST(s.negative_pivots() == 5u);
  BOOST_TEST(solves(s, indefinite));
  s.set_inertia_needed(false);
  BOOST_REQUIRE(s.refactor(dense));
  BOOST_TEST(std::string(s.name()) == "CHOLMOD supernodal LLT");
  BOOST_TEST(solves(s, dense));
  // the default threshold keeps the simplicial factorization of this small system
  MP::Default_solver t;
  t.set_symmetric(true);
  BOOST_REQUIRE(t.factor(dense));
  BOOST_TEST(std::string(t.name()) == "Eigen SimplicialLDLT");
  // the Hermitian factorization chooses likewise
  const MP::Complex_sparse_matrix path_c = path.cast<std::complex<double>>().triangularView<Eigen::Lower>();
  const MP::Complex_sparse_matrix dense_c = dense.cast<std::complex<double>>().triangularView<Eigen::Lower>();
  const MP::Complex_dense_matrix Bc = MP::Complex_dense_matrix::Ones(n, 1);
  MP::Complex_dense_matrix Xc;
  BOOST_REQUIRE(s.factor_hermitian(path_c));
  BOOST_TEST(std::string(s.name()) == "Eigen SimplicialLDLT");
  BOOST_REQUIRE(s.factor_hermitian(dense_c));
  BOOST_TEST(std::string(s.name()) == "CHOLMOD supernodal LLT");
  BOOST_REQUIRE(s.solve_hermitian(Bc, Xc));
  BOOST_TEST((dense.cast<std::complex<double>>() * Xc - Bc).norm() < 1e-12 * Bc.norm());
#else
  BOOST_TEST(std::string(s.name()) == "Eigen SimplicialLDLT");
#endif
}

// The size of the factor the default solver chooses by is the simplicial factor's, exactly; the
// factorizations given an ordering solve right with it.
BOOST_AUTO_TEST_CASE(factor_size_and_given_orderings)
{
  // a 30 x 30 grid with one diagonal per cell: the pattern of a triangle mesh's Laplacian,
  // shifted to be definite
  const int side = 30, n = side * side;
  std::vector<Eigen::Triplet<double>> t;
  for(int y = 0; y < side; ++y)
    for(int x = 0; x < side; ++x) {
      const int i = y * side + x;
      t.emplace_back(i, i, 7. + 0.01 * (i % 7));
      if(x + 1 < side) t.emplace_back(i + 1, i, -1.);
      if(y + 1 < side) t.emplace_back(i + side, i, -1.);
      if(x + 1 < side && y + 1 < side) t.emplace_back(i + side + 1, i, -0.5);
    }
  MP::Sparse_matrix lower(n, n);
  lower.setFromTriplets(t.begin(), t.end());
  const MP::Sparse_matrix full = lower.selfadjointView<Eigen::Lower>();
  const MP::Dense_matrix B = MP::Dense_matrix::Random(n, 2);
  MP::Dense_matrix X;
  // a given ordering: the reversed one (banded: much fill)
  MP::internal::Simplicial_ldlt<MP::Sparse_matrix>::Permutation reversed(n);
  for(int k = 0; k < n; ++k) reversed.indices()[k] = n - 1 - k;
  MP::Eigen_simplicial_ldlt banded;
  BOOST_REQUIRE(banded.analyze(lower, reversed));
  BOOST_REQUIRE(banded.refactor(lower));
  BOOST_REQUIRE(banded.solve(B, X));
  BOOST_TEST((full * X - B).norm() < 1e-12 * B.norm());
#ifdef CGAL_MESH_PARAMETERIZATION_HAS_CHOLMOD
  const MP::internal::Simplicial_analysis analysis = MP::internal::suitesparse_analysis(lower);
  BOOST_REQUIRE(analysis.ordering.size() == n);
  std::vector<int> seen(std::size_t(n), 0);
  for(int k = 0; k < n; ++k) ++seen[std::size_t(analysis.ordering.indices()[k])];
  BOOST_TEST(std::count(seen.begin(), seen.end(), 1) == n); // a permutation
  // the size told is that of the simplicial factor in that ordering, entries and work
  MP::Eigen_simplicial_ldlt given;
  BOOST_REQUIRE(given.analyze(lower, analysis.ordering));
  BOOST_REQUIRE(given.refactor(lower));
  BOOST_TEST(analysis.entries == double(given.solver->factor_entries()));
  const auto& L = given.solver->matrixL().nestedExpression();
  double squares = 0;
  for(int j = 0; j < n; ++j) squares += std::pow(double(L.outerIndexPtr()[j + 1] - L.outerIndexPtr()[j] + 1), 2);
  BOOST_TEST(analysis.operations == squares);
  BOOST_TEST(analysis.entries > 2. * n); // some fill: the count is not just the pattern's
  // AMD on a grid fills far less than the banded order
  BOOST_TEST(analysis.entries < double(banded.solver->factor_entries()) / 2);
  BOOST_REQUIRE(given.solve(B, X));
  BOOST_TEST((full * X - B).norm() < 1e-12 * B.norm());
  // the Hermitian analysis, on the same pattern
  const MP::Complex_sparse_matrix lower_c = lower.cast<std::complex<double>>();
  BOOST_TEST(MP::internal::suitesparse_analysis(lower_c).entries == analysis.entries);
  MP::Cholmod_supernodal_llt supernodal;
  BOOST_REQUIRE(supernodal.factor(lower, analysis.ordering.indices().data()));
  BOOST_REQUIRE(supernodal.solve(B, X));
  BOOST_TEST((full * X - B).norm() < 1e-12 * B.norm());
  MP::Complex_dense_matrix Bc = B.cast<std::complex<double>>(), Xc;
  BOOST_REQUIRE(supernodal.factor_hermitian(lower_c, analysis.ordering.indices().data()));
  BOOST_REQUIRE(supernodal.solve_hermitian(Bc, Xc));
  BOOST_TEST((full.cast<std::complex<double>>() * Xc - Bc).norm() < 1e-12 * Bc.norm());
#endif
}

#ifdef CGAL_MESH_PARAMETERIZATION_HAS_CHOLMOD
// Cholmod_supernodal lays out P A P^T itself and refactors in it: entries that the ordering
// moves above the diagonal come back conjugated, the upper triangle of a full matrix is not
// read, a new matrix of the same pattern is factored in the same layout, and a matrix that is
// not positive definite fails without spoiling the next factorization
#ifdef CGAL_MESH_PARAMETERIZATION_HAS_CHOLMOD
// The lower triangle of a side x side grid of vertices with one diagonal per cell, two unknowns
// per vertex (the pattern of minimize_distortion()'s Newton matrices): full 2 x 2 blocks, and
// diagonally dominant (definite), also with any phases given to its entries below the diagonal.
MP::Sparse_matrix grid_block_matrix(int side)
{
  const int n = 2 * side * side;
  std::vector<Eigen::Triplet<double>> t;
  auto block = [&](int i, int j, double a, double b, double c) { // lower triangle only
    t.emplace_back(2 * i, 2 * j, a);
    t.emplace_back(2 * i + 1, 2 * j + 1, c);
    t.emplace_back(2 * i + 1, 2 * j, b);
    if(i != j) t.emplace_back(2 * i, 2 * j + 1, b);
  };
  for(int y = 0; y < side; ++y)
    for(int x = 0; x < side; ++x) {
      const int i = y * side + x;
      block(i, i, 9. + 0.01 * (i % 5), 0.5, 8.);
      if(x + 1 < side) block(i + 1, i, -1., 0.2, -1.);
      if(y + 1 < side) block(i + side, i, -1., -0.1, -1.);
      if(x + 1 < side && y + 1 < side) block(i + side + 1, i, -0.5, 0.1, -0.5);
    }
  MP::Sparse_matrix lower(n, n);
  lower.setFromTriplets(t.begin(), t.end());
  return lower;
}
#endif

BOOST_AUTO_TEST_CASE(block_orderings_keep_blocks_together_and_solve)
{
#ifdef CGAL_MESH_PARAMETERIZATION_HAS_CHOLMOD
  // a 100 x 100 grid of vertices with one diagonal per cell, two unknowns per vertex (the
  // pattern of minimize_distortion()'s Newton matrices): full 2 x 2 blocks, definite. (On
  // smaller grids AMD does as well as METIS: 40 x 40, 7.2e6 multiply-adds both; here 1.52e8
  // against 1.45e8.)
  const int side = 100, vertices = side * side, n = 2 * vertices;
  const MP::Sparse_matrix lower = grid_block_matrix(side);
  const MP::Sparse_matrix full = lower.selfadjointView<Eigen::Lower>();
  // the work of a given ordering, counted on the simplicial factor
  auto operations = [&](const std::vector<int>& order) {
    MP::internal::Simplicial_ldlt<MP::Sparse_matrix>::Permutation p(n);
    std::copy(order.begin(), order.end(), p.indices().data());
    MP::Eigen_simplicial_ldlt given;
    BOOST_REQUIRE(given.analyze(lower, p));
    BOOST_REQUIRE(given.refactor(lower));
    const auto& L = given.solver->matrixL().nestedExpression();
    double squares = 0;
    for(int j = 0; j < n; ++j) squares += std::pow(double(L.outerIndexPtr()[j + 1] - L.outerIndexPtr()[j] + 1), 2);
    return squares;
  };
  const double infinity = std::numeric_limits<double>::infinity();
  const MP::internal::Block_ordering amd = MP::internal::block_fill_reducing_ordering(lower, 2, infinity);
  const MP::internal::Block_ordering nested = MP::internal::block_fill_reducing_ordering(lower, 2, 0.);
  for(const auto* o : {&amd, &nested}) {
    BOOST_REQUIRE(o->order.size() == std::size_t(n));
    std::vector<int> seen(std::size_t(n), 0);
    for(int k : o->order) ++seen[std::size_t(k)];
    BOOST_TEST(std::count(seen.begin(), seen.end(), 1) == n); // a permutation
    bool together = true; // u then v of each vertex, next to each other
    for(int k = 0; k < vertices; ++k)
      together = together && o->order[std::size_t(2 * k)] % 2 == 0 && o->order[std::size_t(2 * k + 1)] == o->order[std::size_t(2 * k)] + 1;
    BOOST_TEST(together);
    // the estimate is the work of the ordering it gives, to within a factor 1.5
    const double counted = operations(o->order);
    BOOST_TEST(o->operations > counted / 1.5);
    BOOST_TEST(o->operations < counted * 1.5);
  }
  BOOST_TEST(!amd.nested_dissection);
  // METIS, where CHOLMOD has it, is kept only when it does less work
  if(nested.nested_dissection) BOOST_TEST(nested.operations < amd.operations);
  else BOOST_TEST(nested.operations == amd.operations);
  // a size that is not a multiple of the block: no ordering
  BOOST_TEST(MP::internal::block_fill_reducing_ordering(lower, 3, 0.).order.empty());

  // Default_solver told of the blocks: ordered by them above its threshold, and solving; with
  // blocks that do not divide the size, CHOLMOD's own ordering
  const MP::Dense_matrix B = MP::Dense_matrix::Random(n, 1);
  MP::Dense_matrix X;
  for(int b : {2, 3}) {
    MP::Default_solver solver;
    solver.set_symmetric(true);
    solver.set_block_size(b);
    solver.supernodal_threshold = 100;
    solver.nested_dissection_operations = 0;
    BOOST_REQUIRE(solver.factor(lower));
    BOOST_TEST(solver.name() == "CHOLMOD supernodal LLT");
    BOOST_REQUIRE(solver.solve(B, X));
    BOOST_TEST((full * X - B).norm() < 1e-12 * B.norm());
    // the solve in single precision: to float's accuracy, not double's (so it did run in
    // single precision)
    MP::Dense_matrix Xs;
    BOOST_REQUIRE(solver.solve_in_single_precision(B, Xs));
    BOOST_TEST((full * Xs - B).norm() < 1e-5 * B.norm());
    BOOST_TEST((Xs - X).norm() > 1e-10 * X.norm());
    const MP::Sparse_matrix twice = 2. * lower; // the same pattern, new values
    BOOST_REQUIRE(solver.refactor(twice));
    BOOST_REQUIRE(solver.solve(B, X));
    BOOST_TEST((2. * full * X - B).norm() < 1e-12 * B.norm());
    // rounded again after the new factorization
    BOOST_REQUIRE(solver.solve_in_single_precision(B, Xs));
    BOOST_TEST((2. * full * Xs - B).norm() < 1e-5 * B.norm());
  }
  // a simplicial factor: the solve is the double-precision one
  MP::Default_solver simplicial;
  simplicial.set_symmetric(true);
  simplicial.set_block_size(2);
  simplicial.supernodal_threshold = n + 1;
  simplicial.supernodal_operations = infinity;
  BOOST_REQUIRE(simplicial.factor(lower));
  BOOST_TEST(simplicial.name() == "Eigen SimplicialLDLT");
  MP::Dense_matrix Xs;
  BOOST_REQUIRE(simplicial.solve(B, X));
  BOOST_REQUIRE(simplicial.solve_in_single_precision(B, Xs));
  BOOST_TEST((Xs - X).norm() == 0.);
#endif
}

// analyze() then refactor() is factor(), whichever factorization the pattern takes (the
// supernodal Cholesky or the simplicial LDLT of Default_solver, and Cholmod_supernodal_llt
// alone): the analysis reads no value (it is given the pattern with zero values), it prepares
// the single-precision solve, and Default_solver refuses it for a non-symmetric matrix.
// (minimize_distortion() has its Newton matrix analyzed so, while the start is computed.)
BOOST_AUTO_TEST_CASE(analyze_then_refactor_is_factor)
{
#ifdef CGAL_MESH_PARAMETERIZATION_HAS_CHOLMOD
  const int side = 60, n = 2 * side * side;
  const MP::Sparse_matrix lower = grid_block_matrix(side);
  const MP::Sparse_matrix full = lower.selfadjointView<Eigen::Lower>();
  MP::Sparse_matrix zero = lower;
  zero.coeffs().setZero();
  const MP::Dense_matrix B = MP::Dense_matrix::Random(n, 1);
  for(const bool supernodal : {true, false}) {
    auto configured = [&] {
      MP::Default_solver s;
      s.set_symmetric(true);
      s.set_block_size(2);
      s.supernodal_threshold = supernodal ? 100 : n + 1;
      if(!supernodal) s.supernodal_operations = std::numeric_limits<double>::infinity();
      return s;
    };
    MP::Default_solver factored = configured(), analyzed = configured();
    BOOST_REQUIRE(factored.factor(lower));
    BOOST_REQUIRE(analyzed.analyze(zero));
    BOOST_REQUIRE(analyzed.refactor(lower));
    BOOST_TEST(analyzed.name() == (supernodal ? "CHOLMOD supernodal LLT" : "Eigen SimplicialLDLT"));
    BOOST_TEST(analyzed.name() == factored.name());
    MP::Dense_matrix X, Y, Ys;
    BOOST_REQUIRE(factored.solve(B, X));
    BOOST_REQUIRE(analyzed.solve(B, Y));
    BOOST_TEST((full * Y - B).norm() < 1e-12 * B.norm());
    BOOST_TEST((Y - X).norm() <= 1e-13 * X.norm());
    BOOST_REQUIRE(analyzed.solve_in_single_precision(B, Ys));
    BOOST_TEST((full * Ys - B).norm() < 1e-5 * B.norm());
    // and again with new values
    const MP::Sparse_matrix twice = 2. * lower;
    BOOST_REQUIRE(analyzed.refactor(twice));
    BOOST_REQUIRE(analyzed.solve(B, Y));
    BOOST_TEST((2. * full * Y - B).norm() < 1e-12 * B.norm());
  }
  MP::Default_solver general; // not told the matrix is symmetric
  BOOST_TEST(!general.analyze(lower));
  MP::Cholmod_supernodal_llt llt, reference;
  BOOST_REQUIRE(llt.analyze(zero));
  BOOST_REQUIRE(llt.refactor(lower));
  BOOST_REQUIRE(reference.factor(lower));
  MP::Dense_matrix X, Y;
  BOOST_REQUIRE(llt.solve(B, Y));
  BOOST_REQUIRE(reference.solve(B, X));
  BOOST_TEST((full * Y - B).norm() < 1e-12 * B.norm());
  BOOST_TEST((Y - X).norm() <= 1e-13 * X.norm());
#endif
}

// The supernodal factorization and solves shared among workers (supernodal_schedule.h), three
// of them whatever the machine's cores (run_concurrently() runs them on TBB's threads, or in
// turn without TBB): the schedule gives each worker whole subtrees of the elimination tree and
// keeps the rest, the top, for after them; the factor is the one-worker factor to round-off; the
// solves in double and single precision agree with the one-worker ones; an indefinite matrix
// fails whether its bad pivot is in a worker's subtree or in the top, and the factorization
// recovers after it. Complex (Hermitian) factors are not shared, and still right.
BOOST_AUTO_TEST_CASE(concurrent_subtrees_factor_and_solve_as_one_worker)
{
#ifdef CGAL_MESH_PARAMETERIZATION_HAS_CHOLMOD
  const int side = 80, n = 2 * side * side;
  const MP::Sparse_matrix lower = grid_block_matrix(side);
  const MP::Sparse_matrix full = lower.selfadjointView<Eigen::Lower>();
  using Real_factor = MP::internal::Cholmod_supernodal<MP::Sparse_matrix>;
  auto factor_values = [](const cholmod_factor* L) {
    return Eigen::Map<const Eigen::VectorXd>(static_cast<const double*>(L->x), Eigen::Index(L->xsize));
  };
  Real_factor one, three;
  three.set_workers(3);
  for(Real_factor* f : {&one, &three}) {
    f->analyzePattern(lower);
    f->factorize(lower);
    BOOST_REQUIRE(f->info() == Eigen::Success);
    BOOST_REQUIRE(f->factor()->is_super);
  }
  BOOST_TEST(!one.schedule().concurrent());
  const MP::internal::Supernodal_schedule& schedule = three.schedule();
  BOOST_REQUIRE(schedule.concurrent());
  BOOST_TEST(schedule.workers.size() == 3u);
  // a partition of the supernodes into whole subtrees and the top
  const cholmod_factor& L = *three.factor();
  const int* super = static_cast<const int*>(L.super);
  const int* row_start = static_cast<const int*>(L.pi);
  const int* rows = static_cast<const int*>(L.s);
  std::vector<int> owner(L.nsuper, -2);
  const std::vector<int> supernode_of = MP::internal::supernode_of_columns(L);
  std::size_t assigned = 0;
  for(std::size_t k = 0; k < 3; ++k) {
    BOOST_TEST(!schedule.workers[k].empty());
    BOOST_TEST(std::is_sorted(schedule.workers[k].begin(), schedule.workers[k].end()));
    for(int s : schedule.workers[k]) owner[std::size_t(s)] = int(k), ++assigned;
  }
  for(int s : schedule.top) owner[std::size_t(s)] = -1, ++assigned;
  BOOST_TEST(assigned == L.nsuper);
  BOOST_TEST(std::count(owner.begin(), owner.end(), -2) == 0);
  bool subtrees = true; // the parent of a worker's supernode is the same worker's or the top's
  for(std::size_t s = 0; s < L.nsuper; ++s) {
    const int columns = super[s + 1] - super[s];
    if(row_start[s + 1] - row_start[s] == columns) continue; // a root
    const int parent = supernode_of[std::size_t(rows[row_start[s] + columns])];
    const int o = owner[s], po = owner[std::size_t(parent)];
    subtrees = subtrees && (o == -1 ? po == -1 : (po == o || po == -1));
  }
  BOOST_TEST(subtrees);
  BOOST_TEST(schedule.top_rows.size() == std::size_t(std::count(schedule.is_top_row.begin(), schedule.is_top_row.end(), 1)));
  // the same factor and solves
  BOOST_TEST((factor_values(three.factor()) - factor_values(one.factor())).norm() <=
             1e-12 * factor_values(one.factor()).norm());
  const MP::Dense_matrix B = MP::Dense_matrix::Random(n, 2);
  MP::Dense_matrix X1, X3, S1, S3;
  BOOST_TEST(!one.solve_concurrently(B, X1)); // not shared: CHOLMOD's solve
  X1 = one.solve(B);
  BOOST_REQUIRE(three.solve_concurrently(B, X3));
  BOOST_TEST((full * X3 - B).norm() < 1e-12 * B.norm());
  BOOST_TEST((X3 - X1).norm() < 1e-12 * X1.norm());
  BOOST_REQUIRE(one.solve_in_single_precision(B, S1));
  BOOST_REQUIRE(three.solve_in_single_precision(B, S3));
  BOOST_TEST((full * S3 - B).norm() < 1e-5 * B.norm());
  BOOST_TEST((S3 - S1).norm() < 1e-5 * S1.norm());
  BOOST_TEST((S3 - X3).norm() > 1e-10 * X3.norm()); // single precision indeed
  // an indefinite matrix, its bad pivot in a worker's subtree or in the top: refused
  const int* perm = static_cast<const int*>(L.Perm);
  for(const bool in_top : {false, true}) {
    int column = -1; // of L, then its row of the matrix
    for(int j = 0; j < n && column < 0; ++j)
      if(bool(schedule.is_top_row[std::size_t(j)]) == in_top) column = j;
    BOOST_REQUIRE(column >= 0);
    MP::Sparse_matrix indefinite = lower;
    indefinite.coeffRef(perm[column], perm[column]) = -1.;
    three.factorize(indefinite);
    BOOST_TEST(three.info() != Eigen::Success);
    BOOST_TEST(!three.solve_concurrently(B, X3));
    three.factorize(lower);
    BOOST_REQUIRE(three.info() == Eigen::Success);
    BOOST_TEST((factor_values(three.factor()) - factor_values(one.factor())).norm() <=
               1e-12 * factor_values(one.factor()).norm());
  }

  // complex Hermitian (the entries below the diagonal turned by phases): one worker whatever asked
  MP::Complex_sparse_matrix hermitian = lower.cast<std::complex<double>>();
  for(int j = 0; j < n; ++j)
    for(MP::Complex_sparse_matrix::InnerIterator it(hermitian, j); it; ++it)
      if(it.row() > j) it.valueRef() *= std::polar(1., 0.3 * double(it.row() % 7) - 0.7 * double(j % 3));
  using Complex_factor = MP::internal::Cholmod_supernodal<MP::Complex_sparse_matrix>;
  Complex_factor c1, c3;
  c3.set_workers(3);
  for(Complex_factor* f : {&c1, &c3}) {
    f->analyzePattern(hermitian);
    f->factorize(hermitian);
    BOOST_REQUIRE(f->info() == Eigen::Success);
  }
  BOOST_TEST(!c3.schedule().concurrent()); // complex factors stay on one thread
  auto complex_values = [](const cholmod_factor* F) {
    return Eigen::Map<const Eigen::VectorXcd>(static_cast<const std::complex<double>*>(F->x), Eigen::Index(F->xsize));
  };
  BOOST_TEST((complex_values(c3.factor()) - complex_values(c1.factor())).norm() <= 1e-12 * complex_values(c1.factor()).norm());
  const MP::Complex_dense_matrix Bc = MP::Complex_dense_matrix::Random(n, 1);
  const MP::Complex_dense_matrix Xc = c3.solve(Bc);
  const MP::Complex_sparse_matrix hermitian_full = hermitian.selfadjointView<Eigen::Lower>();
  BOOST_TEST((hermitian_full * Xc - Bc).norm() < 1e-12 * Bc.norm());
#endif
}

BOOST_AUTO_TEST_CASE(cholmod_refactors_in_its_own_permuted_layout)
{
  const int side = 24, n = side * side;
  using C = std::complex<double>;
  std::vector<Eigen::Triplet<C>> t;
  for(int y = 0; y < side; ++y)
    for(int x = 0; x < side; ++x) {
      const int i = y * side + x;
      t.emplace_back(i, i, C(9. + 0.01 * (i % 5), 0.));
      if(x + 1 < side) t.emplace_back(i + 1, i, C(-1., 0.4 + 0.001 * i));
      if(y + 1 < side) t.emplace_back(i + side, i, C(-0.8, -0.7));
      if(x + 1 < side && y + 1 < side) t.emplace_back(i + side + 1, i, C(0.2, 1.1));
    }
  MP::Complex_sparse_matrix lower(n, n);
  lower.setFromTriplets(t.begin(), t.end());
  lower.makeCompressed();
  const MP::Complex_sparse_matrix full = lower.selfadjointView<Eigen::Lower>();
  const MP::Complex_dense_matrix Bc = MP::Complex_dense_matrix::Random(n, 2);
  MP::Complex_dense_matrix Xc;
  MP::Cholmod_supernodal_llt supernodal;
  BOOST_REQUIRE(supernodal.factor_hermitian(lower));
  BOOST_REQUIRE(supernodal.solve_hermitian(Bc, Xc));
  BOOST_TEST((full * Xc - Bc).norm() < 1e-12 * Bc.norm());
  // the AMD ordering moves some entries of the lower triangle above the diagonal
  const int* perm = supernodal.hermitian->permutation();
  BOOST_REQUIRE(perm);
  std::vector<int> position(std::size_t(n), 0);
  for(int k = 0; k < n; ++k) position[std::size_t(perm[k])] = k;
  int moved_up = 0;
  for(int j = 0; j < n; ++j)
    for(MP::Complex_sparse_matrix::InnerIterator it(lower, j); it; ++it)
      moved_up += position[std::size_t(it.row())] < position[std::size_t(j)];
  BOOST_TEST(moved_up > 0);
  BOOST_REQUIRE(supernodal.factor_hermitian(full)); // both triangles given: the upper one is not read
  BOOST_REQUIRE(supernodal.solve_hermitian(Bc, Xc));
  BOOST_TEST((full * Xc - Bc).norm() < 1e-12 * Bc.norm());

  // real: refactor a new matrix of the same pattern, then one that is not definite, then a good one
  MP::Sparse_matrix real_lower = lower.real();
  real_lower.makeCompressed();
  const MP::Dense_matrix B = MP::Dense_matrix::Random(n, 1);
  MP::Dense_matrix X;
  BOOST_REQUIRE(supernodal.factor(real_lower));
  MP::Sparse_matrix other = real_lower;
  for(int j = 0; j < n; ++j)
    for(MP::Sparse_matrix::InnerIterator it(other, j); it; ++it) it.valueRef() *= it.row() == j ? 1.5 : 0.5 + 0.001 * j;
  BOOST_REQUIRE(supernodal.refactor(other));
  BOOST_REQUIRE(supernodal.solve(B, X));
  const MP::Sparse_matrix other_full = other.selfadjointView<Eigen::Lower>();
  BOOST_TEST((other_full * X - B).norm() < 1e-12 * B.norm());
  MP::Sparse_matrix indefinite = other;
  indefinite.coeffRef(n / 2, n / 2) = -1.;
  BOOST_TEST(!supernodal.refactor(indefinite));
  BOOST_TEST(!supernodal.is_positive_definite());
  BOOST_REQUIRE(supernodal.refactor(real_lower));
  BOOST_REQUIRE(supernodal.solve(B, X));
  const MP::Sparse_matrix real_full = real_lower.selfadjointView<Eigen::Lower>();
  BOOST_TEST((real_full * X - B).norm() < 1e-12 * B.norm());
}
#endif

BOOST_AUTO_TEST_CASE(unpivoted_ldu_refuses_a_zero_pivot_and_the_default_solver_falls_back)
{
  // [[0, 1], [1, 1]] has an LU factorization only with a row exchange
  MP::Sparse_matrix A(2, 2);
  A.insert(0, 1) = 1;
  A.insert(1, 0) = 1;
  A.insert(1, 1) = 1;
  A.makeCompressed();
  MP::Dense_matrix B(2, 1), X;
  B << 1, 2;
  MP::Unpivoted_ldu ldu;
  BOOST_TEST(!ldu.factor(A));
  MP::Default_solver solver;
  solver.set_symmetric(false);
  BOOST_REQUIRE(solver.factor(A));
  BOOST_TEST(solver.name() != ldu.name());
  BOOST_REQUIRE(solver.solve(B, X));
  BOOST_TEST(X(0, 0) == 1., boost::test_tools::tolerance(1e-14)); // x1 = 1, x0 = 2 - x1
  BOOST_TEST(X(1, 0) == 1., boost::test_tools::tolerance(1e-14));
  // a diagonally dominant non-symmetric matrix is factored without pivoting, exactly
  MP::Sparse_matrix D(3, 3);
  D.insert(0, 0) = 4; D.insert(0, 1) = -1; D.insert(1, 0) = -2; D.insert(1, 1) = 5;
  D.insert(1, 2) = -1; D.insert(2, 1) = -3; D.insert(2, 2) = 6;
  D.makeCompressed();
  MP::Dense_matrix b(3, 2), x;
  b << 3, 1, 2, 0, 3, 1;
  BOOST_REQUIRE(ldu.factor(D));
  BOOST_REQUIRE(ldu.solve(b, x));
  BOOST_TEST((D * x - b).norm() < 1e-14);
}

#ifdef CGAL_MESH_PARAMETERIZATION_HAS_CHOLMOD
BOOST_AUTO_TEST_CASE(supernodal_unpivoted_ldu_matches_the_simplicial_one)
{
  // a non-symmetric M-matrix on a 70 x 70 grid with diagonals (the pattern of a mean-value
  // system): row i has -w_ij off the diagonal and the sum of its w_ij plus a little on it
  const int side = 70, n = side * side;
  std::vector<Eigen::Triplet<double>> t;
  std::uint32_t seed = 12345;
  auto weight = [&] { seed = seed * 1664525u + 1013904223u; return 0.2 + double(seed >> 8) / double(1u << 24); };
  for(int y = 0; y < side; ++y)
    for(int x = 0; x < side; ++x) {
      const int i = y * side + x;
      double sum = 0.01;
      for(auto [dx, dy] : {std::pair{1, 0}, {-1, 0}, {0, 1}, {0, -1}, {1, 1}, {-1, -1}}) {
        if(x + dx < 0 || x + dx >= side || y + dy < 0 || y + dy >= side) continue;
        const double w = weight();
        sum += w;
        t.emplace_back(i, (y + dy) * side + x + dx, -w);
      }
      t.emplace_back(i, i, sum);
    }
  MP::Sparse_matrix A(n, n);
  A.setFromTriplets(t.begin(), t.end());
  A.makeCompressed();
  BOOST_REQUIRE(!A.isApprox(MP::Sparse_matrix(A.transpose()))); // not symmetric
  const MP::Dense_matrix B = MP::Dense_matrix::Random(n, 2);
  MP::Dense_matrix X, Y;
  MP::Unpivoted_ldu simplicial;
  BOOST_REQUIRE(simplicial.factor(A));
  BOOST_REQUIRE(simplicial.solve(B, X));
  BOOST_REQUIRE(MP::Supernodal_unpivoted_ldu::is_available());
  MP::Supernodal_unpivoted_ldu supernodal;
  BOOST_TEST(!supernodal.solve(B, Y)); // nothing factored yet
  BOOST_REQUIRE(supernodal.factor(A));
  BOOST_REQUIRE(supernodal.solve(B, Y));
  BOOST_TEST((A * Y - B).norm() < 1e-12 * B.norm());
  BOOST_TEST((X - Y).norm() < 1e-11 * X.norm());
  // a copy shares the factor
  MP::Supernodal_unpivoted_ldu copy = supernodal;
  MP::Dense_matrix Z;
  BOOST_REQUIRE(copy.solve(B, Z));
  BOOST_TEST((Z - Y).norm() == 0.);
  // zero pivots in any symmetric ordering ([[0, 1], [1, 0]]): refused, as by Unpivoted_ldu,
  // and Default_solver falls back on the pivoting LU
  MP::Sparse_matrix Z2(2, 2);
  Z2.insert(0, 1) = 1;
  Z2.insert(1, 0) = 1;
  Z2.makeCompressed();
  BOOST_TEST(!supernodal.factor(Z2));
  BOOST_TEST(!supernodal.solve(B, Y));
  MP::Default_solver solver;
  solver.set_symmetric(false);
  solver.supernodal_ldu_threshold = 1;
  BOOST_REQUIRE(solver.factor(Z2));
  BOOST_TEST(solver.name() != supernodal.name());
  MP::Dense_matrix b(2, 1), x;
  b << 1, 2;
  BOOST_REQUIRE(solver.solve(b, x));
  BOOST_TEST((Z2 * x - b).norm() < 1e-14);
  // Default_solver: supernodal from its threshold on, simplicial below
  BOOST_REQUIRE(solver.factor(A));
  BOOST_TEST(solver.name() == supernodal.name());
  BOOST_REQUIRE(solver.solve(B, Y));
  BOOST_TEST((X - Y).norm() < 1e-11 * X.norm());
  solver.supernodal_ldu_threshold = n + 1;
  BOOST_REQUIRE(solver.factor(A));
  BOOST_TEST(solver.name() == simplicial.name());
}
#endif

BOOST_AUTO_TEST_CASE(symmetric_solver_refuses_non_symmetric_weights)
{
  Mesh m = read_mesh(data_file("cat_head.obj"));
  Uv_map uv = add_uv(m);
  const MP::Result r = MP::barycentric_map(
    m, uv, MP::parameters::weights(MP::Mean_value_weights{}).solver(MP::Eigen_simplicial_ldlt{}));
  BOOST_TEST(r.status() == MP::Status::Solver_not_applicable);
  BOOST_TEST(r.message().find("symmetric") != std::string::npos);
  BOOST_TEST(MP::barycentric_map(m, uv, MP::parameters::weights(MP::Shape_preserving_weights{})
                                          .solver(MP::Eigen_conjugate_gradient<>{})).status() ==
             MP::Status::Solver_not_applicable);
}

BOOST_AUTO_TEST_CASE(solver_failure_is_a_status)
{
  Mesh m = read_mesh(data_file("cat_head.obj"));
  Uv_map uv = add_uv(m);
  MP::SOR_solver bad;
  bad.omega = 3; // outside (0, 2): refused at factorization
  BOOST_TEST(MP::barycentric_map(m, uv, MP::parameters::solver(bad)).status() == MP::Status::Solver_failure);
  MP::SOR_solver slow;
  slow.max_iterations = 3; // cannot converge in 3 sweeps
  BOOST_TEST(MP::barycentric_map(m, uv, MP::parameters::solver(slow)).status() == MP::Status::Solver_failure);
  MP::Eigen_conjugate_gradient<> cg;
  cg.max_iterations = 1;
  BOOST_TEST(MP::barycentric_map(m, uv, MP::parameters::solver(cg).weights(MP::Uniform_weights{})).status() ==
             MP::Status::Solver_failure);
}

// A user's own weight policy: inverse squared edge lengths, symmetric.
struct Inverse_square_weights
{
  static constexpr bool is_symmetric = true;
  std::string_view name() const { return "inverse square"; }
  template <typename TM, typename VPM>
  void one_ring_weights(typename boost::graph_traits<TM>::vertex_descriptor v, const TM& tm, const VPM& vpm,
                        std::vector<double>& w) const
  {
    w.clear();
    for(auto h : CGAL::halfedges_around_target(halfedge(v, tm), tm))
      w.push_back(1. / CGAL::squared_distance(get(vpm, source(h, tm)), get(vpm, v)));
  }
};

BOOST_AUTO_TEST_CASE(a_user_weight_policy_is_used)
{
  Mesh m = read_mesh(data_file("nefertiti.off"));
  Uv_map uv = add_uv(m);
  auto chord = m.add_property_map<vertex_descriptor, Point_2>("v:chord").first;
  const MP::Result r = MP::barycentric_map(m, uv, MP::parameters::weights(Inverse_square_weights{}));
  BOOST_TEST_REQUIRE(bool(r), r.message());
  BOOST_TEST(r.method.find("inverse square") != std::string::npos);
  BOOST_TEST(r.validity->flipped_faces == 0u);
  // the same as chord weights with exponent -2
  MP::Chord_weights inverse_square;
  inverse_square.exponent = -2;
  BOOST_REQUIRE(MP::barycentric_map(m, chord, MP::parameters::weights(inverse_square)));
  BOOST_TEST(max_difference(m, uv, chord) < 1e-12);
}

BOOST_AUTO_TEST_CASE(result_reports_its_figures)
{
  Mesh m = read_mesh(data_file("nefertiti.off"));
  Uv_map uv = add_uv(m);
  const MP::Result r = MP::barycentric_map(m, uv);
  BOOST_REQUIRE(bool(r));
  BOOST_TEST(r.status() == MP::Status::Success);
  BOOST_TEST(r.unknowns == m.number_of_vertices() - MP::border_loop_vertices(MP::longest_border_halfedge(m, m.points()), m).size());
  BOOST_TEST(r.nonzeros > r.unknowns);
  BOOST_TEST(!r.solver.empty());
  BOOST_TEST(r.outcome.timings.size() >= 5u);
  BOOST_TEST(r.total_time() >= 0);
  BOOST_TEST(r.is_locally_injective());
  // without the validity check the figures are absent
  const MP::Result unchecked = MP::barycentric_map(m, uv, MP::parameters::check_validity(false));
  BOOST_TEST(!unchecked.validity.has_value());
  BOOST_TEST(!unchecked.is_locally_injective());
}

BOOST_AUTO_TEST_SUITE_END()
