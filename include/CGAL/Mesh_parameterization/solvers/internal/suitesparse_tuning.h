// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_SOLVERS_INTERNAL_SUITESPARSE_TUNING_H
#define CGAL_MESH_PARAMETERIZATION_SOLVERS_INTERNAL_SUITESPARSE_TUNING_H

// Two process-level settings that decide how fast CHOLMOD and UMFPACK run on mesh matrices, and
// that a caller cannot reach through Eigen's wrappers (figures: refactorizations of face.obj's
// LSCM matrix, 34K unknowns, and of its Loop subdivision, 547K, on the 2-core test machine):
//
// - Threads. Debian's CHOLMOD opens OpenMP parallel regions with a thread count fixed when it was
//   built (OMP_NUM_THREADS does not lower it), and OpenBLAS runs its own thread pool. On the
//   supernodes of a 2D mesh matrix, which are small, waking and joining those threads costs more
//   than they compute: with one thread of each, 82-108 ms instead of 149-176 ms at 34K unknowns,
//   2.2-2.7 s instead of 3.1-3.6 s at 547K. `Scoped_solver_threads` sets both limits for its
//   lifetime and restores them after.
//
// - Huge pages. Touching a new 4 KB page costs a page fault, about 11 us on the test machine
//   (first writing 1 GB: 3 s; writing it again: 0.05 s; with 2 MB pages 0.1 to 2 s, depending on
//   how much the kernel must compact). A new factor is touched page by page: at 547K unknowns the
//   ordering and first factorization take 4.9-5.6 s with 4 KB pages, 3.1-3.6 s with huge pages.
//   `use_huge_pages_in_suitesparse()` routes SuiteSparse's allocations through malloc followed by
//   madvise(MADV_HUGEPAGE) on the aligned interior of blocks of 4 MB and more. The memory still
//   comes from malloc and is released by free, so SuiteSparse users elsewhere in the process are
//   unaffected but for the hint; an allocator the user installed is left in place. Only
//   SuiteSparse's blocks get the advice: they are fresh mappings every time, while the same
//   advice on Eigen's factor made the calls after the first slower once malloc reuses memory
//   (face.obj LSCM, best of 5: factorization 70 ms instead of 53 ms).
//
// Both are no-ops where the functions they need do not exist (another BLAS, no OpenMP, not
// Linux).

#include <SuiteSparse_config.h>

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <mutex>

#if __has_include(<dlfcn.h>)
#include <dlfcn.h>
#define CGAL_MESH_PARAMETERIZATION_HAS_DLSYM 1
#endif
#if defined(__linux__) && __has_include(<sys/mman.h>)
#include <sys/mman.h>
#endif

namespace CGAL {
namespace Mesh_parameterization {
namespace internal {

// The thread controls of OpenBLAS and of the OpenMP runtime, looked up at run time in whatever
// the process has loaded (CHOLMOD brings both in), so that nothing more needs to be linked.
struct Thread_control_functions
{
  using Get = int (*)();
  using Set = void (*)(int);
  Get blas_get = nullptr;
  Set blas_set = nullptr;
  Get omp_get_levels = nullptr;
  Set omp_set_levels = nullptr;

  static const Thread_control_functions& instance()
  {
    static const Thread_control_functions f = [] {
      Thread_control_functions r;
#ifdef CGAL_MESH_PARAMETERIZATION_HAS_DLSYM
      r.blas_get = reinterpret_cast<Get>(dlsym(RTLD_DEFAULT, "openblas_get_num_threads"));
      r.blas_set = reinterpret_cast<Set>(dlsym(RTLD_DEFAULT, "openblas_set_num_threads"));
      r.omp_get_levels = reinterpret_cast<Get>(dlsym(RTLD_DEFAULT, "omp_get_max_active_levels"));
      r.omp_set_levels = reinterpret_cast<Set>(dlsym(RTLD_DEFAULT, "omp_set_max_active_levels"));
#endif
      if(!r.blas_get || !r.blas_set) r.blas_get = nullptr, r.blas_set = nullptr;
      if(!r.omp_get_levels || !r.omp_set_levels) r.omp_get_levels = nullptr, r.omp_set_levels = nullptr;
      return r;
    }();
    return f;
  }
};

// Limits OpenBLAS to `threads` threads and, when `threads` is 1, makes every OpenMP parallel region
// of the calling thread inactive (max-active-levels 0: the one setting that also overrides a
// num_threads clause), for the lifetime of the object; `threads` <= 0 changes nothing.
// OpenBLAS's count is process-wide: nested or concurrent scopes share it through a counter, the
// first one saving and the last one restoring it. OpenMP's max-active-levels is saved and
// restored by each scope (libgomp keeps it per thread).
class Scoped_solver_threads
{
public:
  explicit Scoped_solver_threads(int threads)
  {
    if(threads <= 0) return;
    const Thread_control_functions& f = Thread_control_functions::instance();
    if(f.blas_set) {
      std::lock_guard<std::mutex> lock(blas_state().mutex);
      Blas_state& s = blas_state();
      if(s.depth++ == 0) {
        s.saved = f.blas_get();
        if(s.saved != threads) f.blas_set(threads);
      }
      limits_blas = true;
    }
    if(f.omp_set_levels && threads == 1) {
      saved_levels = f.omp_get_levels();
      if(saved_levels != 0) f.omp_set_levels(0);
      limits_omp = true;
    }
  }
  ~Scoped_solver_threads()
  {
    const Thread_control_functions& f = Thread_control_functions::instance();
    if(limits_omp && saved_levels != 0) f.omp_set_levels(saved_levels);
    if(limits_blas) {
      std::lock_guard<std::mutex> lock(blas_state().mutex);
      Blas_state& s = blas_state();
      if(--s.depth == 0 && f.blas_get() != s.saved) f.blas_set(s.saved);
    }
  }
  Scoped_solver_threads(const Scoped_solver_threads&) = delete;
  Scoped_solver_threads& operator=(const Scoped_solver_threads&) = delete;

private:
  struct Blas_state
  {
    std::mutex mutex;
    int depth = 0;
    int saved = 0;
  };
  static Blas_state& blas_state()
  {
    static Blas_state s;
    return s;
  }
  bool limits_blas = false, limits_omp = false;
  int saved_levels = 0;
};

// Asks Linux for 2 MB pages on the aligned interior of a block of 4 MB or more that is allocated
// but not yet written; a hint, harmless where it is refused.
inline void advise_huge_pages(void* p, std::size_t n)
{
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  constexpr std::uintptr_t huge = std::uintptr_t(2) << 20;
  if(p == nullptr || n < 2 * huge) return;
  const std::uintptr_t begin = (reinterpret_cast<std::uintptr_t>(p) + huge - 1) & ~(huge - 1);
  const std::uintptr_t end = (reinterpret_cast<std::uintptr_t>(p) + n) & ~(huge - 1);
  if(end > begin) madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE); // a hint: failure is harmless
#else
  (void)p;
  (void)n;
#endif
}

// The allocators SuiteSparse gets: the C library's, then the hint.
inline void* huge_page_malloc(std::size_t n)
{
  void* p = std::malloc(n);
  advise_huge_pages(p, n);
  return p;
}
inline void* huge_page_calloc(std::size_t count, std::size_t size)
{
  // calloc hands large blocks over as fresh, untouched zero pages, so the advice still applies
  void* p = std::calloc(count, size);
  if(size != 0 && count <= std::size_t(-1) / size) advise_huge_pages(p, count * size);
  return p;
}
inline void* huge_page_realloc(void* old, std::size_t n)
{
  void* p = std::realloc(old, n);
  advise_huge_pages(p, n);
  return p;
}

// Installs the allocators above in SuiteSparse, once, if SuiteSparse still uses the C library's.
inline void use_huge_pages_in_suitesparse()
{
#if defined(__linux__) && defined(MADV_HUGEPAGE) && defined(SUITESPARSE_MAIN_VERSION) && SUITESPARSE_MAIN_VERSION < 7
  static const bool installed = [] {
    using Malloc = void* (*)(std::size_t);
    using Calloc = void* (*)(std::size_t, std::size_t);
    using Realloc = void* (*)(void*, std::size_t);
    SuiteSparse_config_struct& c = SuiteSparse_config;
    if(c.malloc_func != static_cast<Malloc>(std::malloc) || c.calloc_func != static_cast<Calloc>(std::calloc) ||
       c.realloc_func != static_cast<Realloc>(std::realloc))
      return false;
    c.malloc_func = huge_page_malloc;
    c.calloc_func = huge_page_calloc;
    c.realloc_func = huge_page_realloc;
    return true;
  }();
  (void)installed;
#endif
}

} // namespace internal
} // namespace Mesh_parameterization
} // namespace CGAL

#endif
