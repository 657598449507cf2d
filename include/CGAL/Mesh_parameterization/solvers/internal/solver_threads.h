// Copyright (c) 2026 CGAL Mesh Parameterization contributors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MESH_PARAMETERIZATION_SOLVERS_INTERNAL_SOLVER_THREADS_H
#define CGAL_MESH_PARAMETERIZATION_SOLVERS_INTERNAL_SOLVER_THREADS_H

// The thread limits that an application may ask the solver traits to set on the libraries under
// CHOLMOD during their calls (tune_suitesparse_for_this_process(), suitesparse_tuning.h), and that
// a library call never sets otherwise. Debian's CHOLMOD opens OpenMP parallel regions with a
// thread count fixed when it was built (OMP_NUM_THREADS does not lower it), and OpenBLAS runs its
// own thread pool; on the small supernodes of 2D mesh matrices, waking and joining those threads
// costs more than they compute (benchmark/Mesh_parameterization/results.md). The controls are
// looked up among the functions the process has loaded, so that nothing more needs to be linked;
// where they do not exist (another BLAS, no OpenMP) the limits are no-ops.

#include <atomic>
#include <mutex>

#if __has_include(<dlfcn.h>)
#include <dlfcn.h>
#define CGAL_MESH_PARAMETERIZATION_HAS_DLSYM 1
#endif

namespace CGAL {
namespace Mesh_parameterization {
namespace internal {

// A function of that name among those the process has loaded; null if there is none, or no dlsym().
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

// Whether the application opted in to the thread limits (tune_suitesparse_for_this_process()).
inline std::atomic<bool>& solver_thread_limits_enabled()
{
  static std::atomic<bool> enabled{false};
  return enabled;
}

// Only when the application opted in (solver_thread_limits_enabled()): limits OpenBLAS to `threads`
// threads and, when `threads` is 1, makes every OpenMP parallel region of the calling thread
// inactive (max-active-levels 0: the one setting that also overrides a num_threads clause), for
// the lifetime of the object; `threads` <= 0 changes nothing. OpenBLAS's count is process-wide:
// nested or concurrent scopes share it through a counter, the first one saving and the last one
// restoring it. OpenMP's max-active-levels is saved and restored by each scope (libgomp keeps it
// per thread).
class Scoped_solver_threads
{
public:
  explicit Scoped_solver_threads(int threads = 1)
  {
    if(threads <= 0 || !solver_thread_limits_enabled().load(std::memory_order_relaxed)) return;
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

} // namespace internal
} // namespace Mesh_parameterization
} // namespace CGAL

#endif // CGAL_MESH_PARAMETERIZATION_SOLVERS_INTERNAL_SOLVER_THREADS_H
