// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_SOLVERS_INTERNAL_HUGE_PAGE_ALLOCATOR_H
#define CGAL_MESH_PARAMETERIZATION_SOLVERS_INTERNAL_HUGE_PAGE_ALLOCATOR_H

// Allocators for SuiteSparse that put its large blocks on transparent huge pages (Linux), which an
// application may install (tune_suitesparse_for_this_process(), suitesparse_tuning.h) and a library
// call never does. A new factor is touched page by page, and every factorization allocates the
// permuted copies of its matrix and its workspace afresh: with 4 KB pages, the page faults cost
// about as much as the numeric work on large meshes (benchmark/Mesh_parameterization/results.md).
// Each block of 2 MB and more gets a mapping of its own, aligned on 2 MB and advised to huge pages
// as a whole; smaller blocks come from malloc, which may reuse memory already touched. The large
// blocks never come from the C library's heap: the same advice on heap memory that malloc reuses
// made later calls slower.

#include <SuiteSparse_config.h>

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <mutex>
#include <vector>

#if defined(__linux__) && __has_include(<sys/mman.h>)
#include <sys/mman.h>
#endif

namespace CGAL {
namespace Mesh_parameterization {
namespace internal {

#if defined(__linux__) && defined(MADV_HUGEPAGE)
// SuiteSparse's blocks of `smallest` (2 MB) and more, each in a mapping of its own, aligned on
// 2 MB and advised to huge pages as a whole, so that its first touch costs one fault per 2 MB and
// its release gives it back at once. They never come from, nor go to, the C library's heap (see
// above). The mappings are recorded, to tell them from the C library's blocks on free and realloc.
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

// Installs the allocators above in SuiteSparse if SuiteSparse still uses the C library's (an
// allocator the user installed is left in place); true if they are SuiteSparse's allocators
// afterwards. Only tune_suitesparse_for_this_process() calls it: the allocators are process-wide.
inline bool install_huge_page_allocators_in_suitesparse()
{
#if defined(__linux__) && defined(MADV_HUGEPAGE) && defined(SUITESPARSE_MAIN_VERSION) && SUITESPARSE_MAIN_VERSION < 7
  static std::mutex mutex;
  std::lock_guard<std::mutex> lock(mutex);
  using Malloc = void* (*)(std::size_t);
  using Calloc = void* (*)(std::size_t, std::size_t);
  using Realloc = void* (*)(void*, std::size_t);
  using Free = void (*)(void*);
  SuiteSparse_config_struct& c = SuiteSparse_config;
  if(c.malloc_func == static_cast<Malloc>(huge_page_malloc)) return true;
  if(c.malloc_func != static_cast<Malloc>(std::malloc) || c.calloc_func != static_cast<Calloc>(std::calloc) ||
     c.realloc_func != static_cast<Realloc>(std::realloc) || c.free_func != static_cast<Free>(std::free))
    return false;
  c.malloc_func = huge_page_malloc;
  c.calloc_func = huge_page_calloc;
  c.realloc_func = huge_page_realloc;
  c.free_func = huge_page_free;
  return true;
#else
  return false;
#endif
}

} // namespace internal
} // namespace Mesh_parameterization
} // namespace CGAL

#endif // CGAL_MESH_PARAMETERIZATION_SOLVERS_INTERNAL_HUGE_PAGE_ALLOCATOR_H
