// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_INTERNAL_PARALLEL_CHUNKS_H
#define CGAL_MESH_PARAMETERIZATION_INTERNAL_PARALLEL_CHUNKS_H

// Loops over the faces of a mesh cut into a few contiguous chunks, run concurrently with TBB when
// CGAL is linked with it (CGAL_LINKED_WITH_TBB) and the caller asked for it (a CGAL::Parallel_tag).
// Each chunk accumulates into its own slot and the slots are combined in chunk order, so that a
// result depends on the number of chunks only, never on the scheduling: a run is repeatable, and
// a sequential run (one chunk) gives the same result as before the loop was cut.

#include <CGAL/tags.h>

#ifdef CGAL_LINKED_WITH_TBB
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>
#endif

#include <algorithm>
#include <cstddef>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Mesh_parameterization {
namespace internal {

// whether a concurrency tag asks for (and the build allows) concurrent loops
template <typename ConcurrencyTag>
constexpr bool runs_in_parallel()
{
#ifdef CGAL_LINKED_WITH_TBB
  return std::is_convertible_v<ConcurrencyTag, CGAL::Parallel_tag>;
#else
  return false;
#endif
}

// the threads TBB may use (1 without TBB)
inline std::size_t concurrent_threads()
{
#ifdef CGAL_LINKED_WITH_TBB
  return std::size_t(std::max(1, tbb::this_task_arena::max_concurrency()));
#else
  return 1;
#endif
}

// The number of chunks a loop over n items is cut into: one per thread TBB may use, each of at
// least `grain` items, when `parallel`; otherwise 1.
inline std::size_t chunk_count(bool parallel, std::size_t n, std::size_t grain)
{
#ifdef CGAL_LINKED_WITH_TBB
  if(!parallel) return 1;
  const std::size_t threads = concurrent_threads();
  return std::max<std::size_t>(1, std::min(threads, n / std::max<std::size_t>(grain, 1)));
#else
  (void)parallel, (void)n, (void)grain;
  return 1;
#endif
}

// f(k) for k in [0, count), concurrently with TBB
template <typename F>
void run_concurrently(std::size_t count, const F& f)
{
#ifdef CGAL_LINKED_WITH_TBB
  if(count > 1) {
    tbb::parallel_for(std::size_t(0), count, [&](std::size_t k) { f(k); });
    return;
  }
#endif
  for(std::size_t k = 0; k < count; ++k) f(k);
}

// the first item of chunk c of `chunks` over [0, n)
inline std::size_t chunk_begin(std::size_t c, std::size_t chunks, std::size_t n) { return n * c / chunks; }

// f(c, begin, end) for each chunk c of [0, n), concurrently when there is more than one
template <typename F>
void for_each_chunk(std::size_t n, std::size_t chunks, const F& f)
{
  if(chunks <= 1) {
    f(std::size_t(0), std::size_t(0), n);
    return;
  }
#ifdef CGAL_LINKED_WITH_TBB
  tbb::parallel_for(std::size_t(0), chunks,
                    [&](std::size_t c) { f(c, chunk_begin(c, chunks, n), chunk_begin(c + 1, chunks, n)); });
#else
  for(std::size_t c = 0; c < chunks; ++c) f(c, chunk_begin(c, chunks, n), chunk_begin(c + 1, chunks, n));
#endif
}

// The sum of f(c, begin, end) over the chunks c of [0, n) (as for_each_chunk()), each chunk's
// term kept apart and the terms added in chunk order: the same result whatever the scheduling
template <typename F>
double sum_over_chunks(std::size_t n, std::size_t chunks, const F& f)
{
  std::vector<double> terms(std::max<std::size_t>(chunks, 1), 0.);
  for_each_chunk(n, chunks, [&](std::size_t c, std::size_t begin, std::size_t end) { terms[c] = f(c, begin, end); });
  double sum = 0;
  for(double t : terms) sum += t;
  return sum;
}

} // namespace internal
} // namespace Mesh_parameterization
} // namespace CGAL

#endif // CGAL_MESH_PARAMETERIZATION_INTERNAL_PARALLEL_CHUNKS_H
