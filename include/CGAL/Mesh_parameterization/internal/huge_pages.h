// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_INTERNAL_HUGE_PAGES_H
#define CGAL_MESH_PARAMETERIZATION_INTERNAL_HUGE_PAGES_H

// Transparent huge pages for large blocks that are about to be written for the first time.
// Touching a new 4 KB page costs a page fault; on the virtual test machine a fault costs about
// 11 us, so that first writing 1 GB takes 3 s against 0.05 s for writing it again (2 MB pages:
// 0.1 to 2 s, depending on how much the kernel must compact). advise_huge_pages() asks Linux for
// 2 MB pages on the aligned interior of a block of 4 MB or more that has been allocated but not
// yet touched; it is a hint (madvise MADV_HUGEPAGE), harmless where it is refused, a no-op
// elsewhere.
//
// It is used for SuiteSparse's allocations only (solvers/internal/suitesparse_tuning.h), whose
// large blocks are fresh mappings every time. Advising Eigen's factor and the assembly buffers
// too made the first LSCM of a process faster (face.obj: factorization 111 ms instead of 135 ms)
// but the next ones slower, once malloc reuses freed memory (face.obj, best of 5 in one process:
// factorization 70 ms instead of 53 ms with the factor advised; with the assembly buffers too,
// 106 ms, and the assembly 20 ms instead of 6 ms), so it was not kept.

#include <cstddef>
#include <cstdint>
#include <cstdlib>

#if defined(__linux__) && __has_include(<sys/mman.h>)
#include <sys/mman.h>
#endif

namespace CGAL {
namespace Mesh_parameterization {
namespace internal {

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

} // namespace internal
} // namespace Mesh_parameterization
} // namespace CGAL

#endif
