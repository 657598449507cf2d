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
//   And every factorization allocates the permuted copies of its matrix and its workspace
//   afresh: ABF++ on stanford-bunny.obj (69K rows) asked SuiteSparse for 240 MB of blocks of
//   64 KB and more in one call, and faulted about 20K pages. `use_huge_pages_in_suitesparse()`
//   gives SuiteSparse's blocks of 2 MB and more a mapping each, aligned on 2 MB and advised to
//   huge pages as a whole (`Huge_page_blocks`), and the smaller ones to malloc. The advice used
//   to go only to the aligned interior of blocks of 4 MB and more from malloc, so that blocks of
//   2 to 4 MB (the index arrays of the permuted copies of a 69K-row matrix) stayed on 4 KB pages,
//   as did the first and last pages of the others. The bunny's ABF++ call now faults 10K pages
//   instead of 20K and takes 0.87-0.90 of the time (alternated in one process); from 256 KB
//   on, the faults were about as few but smaller meshes were up to 7% slower: a fresh 2 MB page
//   is zeroed for each small block, where malloc may reuse memory already touched.
//   The blocks never come from the C library's heap: the same advice on Eigen's factor, which
//   malloc reuses, made the calls after the first slower (face.obj LSCM, best of 5:
//   factorization 70 ms instead of 53 ms). The allocators are process-wide, so other SuiteSparse
//   users in the process get them too; one the user installed is left in place.
//
// Both are no-ops where the functions they need do not exist (another BLAS, no OpenMP, not
// Linux).

#include <SuiteSparse_config.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <vector>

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

// A function of that name among those the process has loaded (what CHOLMOD links: OpenBLAS or
// another BLAS, LAPACK, the OpenMP runtime), so that nothing more needs to be linked; null if
// there is none, or no dlsym().
template <typename Function>
Function loaded_function(const char* name)
{
#ifdef CGAL_MESH_PARAMETERIZATION_HAS_DLSYM
  return reinterpret_cast<Function>(dlsym(RTLD_DEFAULT, name));
#else
  (void)name;
  return nullptr;
#endif
}

// The thread controls of OpenBLAS and of the OpenMP runtime (loaded_function()).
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
      r.blas_get = loaded_function<Get>("openblas_get_num_threads");
      r.blas_set = loaded_function<Set>("openblas_set_num_threads");
      r.omp_get_levels = loaded_function<Get>("omp_get_max_active_levels");
      r.omp_set_levels = loaded_function<Set>("omp_set_max_active_levels");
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

#if defined(__linux__) && defined(MADV_HUGEPAGE)
// SuiteSparse's blocks of `smallest` (2 MB) and more, each in a mapping of its own, aligned on
// 2 MB and advised to huge pages as a whole, so that its first touch costs one fault per 2 MB and
// its release gives it back at once. They never come from, nor go to, the C library's heap
// (the advice on reused heap memory made later calls slower, see above). The mappings are
// recorded, to tell them from the C library's blocks on free and realloc.
class Huge_page_blocks
{
public:
  static constexpr std::size_t huge_page = std::size_t(2) << 20;
  static constexpr std::size_t smallest = huge_page;

  static Huge_page_blocks& instance()
  {
    static Huge_page_blocks b;
    return b;
  }

  // a block of n bytes (zero, as every fresh mapping), or nullptr
  void* allocate(std::size_t n)
  {
    constexpr std::size_t huge = huge_page;
    if(n > std::size_t(-1) - 2 * huge) return nullptr;
    const std::size_t size = (n + huge - 1) & ~(huge - 1);
    // map one huge page more, to cut the aligned part out of it
    char* raw = static_cast<char*>(mmap(nullptr, size + huge, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0));
    if(raw == MAP_FAILED) return nullptr;
    char* p = reinterpret_cast<char*>((reinterpret_cast<std::uintptr_t>(raw) + huge - 1) & ~std::uintptr_t(huge - 1));
    if(p > raw) munmap(raw, std::size_t(p - raw));
    if(raw + huge > p) munmap(p + size, std::size_t(raw + huge - p));
    madvise(p, size, MADV_HUGEPAGE); // a hint: failure is harmless
    try {
      std::lock_guard<std::mutex> lock(mutex_);
      blocks_.push_back({p, size, n});
    } catch(...) { // no exception may leave a C allocator: the request fails instead
      munmap(p, size);
      return nullptr;
    }
    return p;
  }

  // the requested size of p if it is one of these blocks, else 0
  std::size_t size_of(void* p)
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for(const Block& b : blocks_)
      if(b.p == p) return b.requested;
    return 0;
  }

  // releases p if it is one of these blocks
  bool release(void* p)
  {
    std::size_t size = 0;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      for(std::size_t k = blocks_.size(); k-- > 0;)
        if(blocks_[k].p == p) {
          size = blocks_[k].size;
          blocks_[k] = blocks_.back();
          blocks_.pop_back();
          break;
        }
    }
    if(size == 0) return false;
    munmap(p, size);
    return true;
  }

private:
  struct Block
  {
    void* p;
    std::size_t size, requested;
  };
  std::mutex mutex_;
  std::vector<Block> blocks_; // a few dozen at most: a factorization's arrays and workspace
};

// The allocators SuiteSparse gets: the blocks above from `smallest` bytes on, the C library's
// below.
inline void* huge_page_malloc(std::size_t n)
{
  if(n >= Huge_page_blocks::smallest)
    if(void* p = Huge_page_blocks::instance().allocate(n)) return p;
  return std::malloc(n);
}
inline void* huge_page_calloc(std::size_t count, std::size_t size)
{
  if(size != 0 && count > std::size_t(-1) / size) return nullptr;
  if(count * size >= Huge_page_blocks::smallest)
    if(void* p = Huge_page_blocks::instance().allocate(count * size)) return p; // already zero
  return std::calloc(count, size);
}
inline void* huge_page_realloc(void* old, std::size_t n)
{
  if(old == nullptr) return huge_page_malloc(n);
  const std::size_t old_size = Huge_page_blocks::instance().size_of(old);
  if(old_size == 0) return std::realloc(old, n); // a C library block stays one
  void* p = huge_page_malloc(n);
  if(p == nullptr) return nullptr;
  std::memcpy(p, old, std::min(old_size, n));
  Huge_page_blocks::instance().release(old);
  return p;
}
inline void huge_page_free(void* p)
{
  if(p != nullptr && !Huge_page_blocks::instance().release(p)) std::free(p);
}
#endif

// Installs the allocators above in SuiteSparse, once, if SuiteSparse still uses the C library's.
inline void use_huge_pages_in_suitesparse()
{
#if defined(__linux__) && defined(MADV_HUGEPAGE) && defined(SUITESPARSE_MAIN_VERSION) && SUITESPARSE_MAIN_VERSION < 7
  static const bool installed = [] {
    using Malloc = void* (*)(std::size_t);
    using Calloc = void* (*)(std::size_t, std::size_t);
    using Realloc = void* (*)(void*, std::size_t);
    using Free = void (*)(void*);
    SuiteSparse_config_struct& c = SuiteSparse_config;
    if(c.malloc_func != static_cast<Malloc>(std::malloc) || c.calloc_func != static_cast<Calloc>(std::calloc) ||
       c.realloc_func != static_cast<Realloc>(std::realloc) || c.free_func != static_cast<Free>(std::free))
      return false;
    c.malloc_func = huge_page_malloc;
    c.calloc_func = huge_page_calloc;
    c.realloc_func = huge_page_realloc;
    c.free_func = huge_page_free;
    return true;
  }();
  (void)installed;
#endif
}

} // namespace internal
} // namespace Mesh_parameterization
} // namespace CGAL

#endif
