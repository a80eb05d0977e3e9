#pragma once
/// \file fit_tasks.hpp
/// (private to solvers/inverse) The fit's threads: tasks of fixed size, each on a fresh copy of
/// the problem, so that a fit's result does not depend on how the threads share its work.
#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

#include "vfbeam/solvers/inverse/glottis_fit.hpp"

namespace vfbeam::fit_detail {

inline int thread_count(const FitOptions& o) {
  return o.threads > 0 ? o.threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

/// Runs work(i) for i = 0 … tasks − 1 on `threads` threads; rethrows the first exception.
template <class Work>
void for_each_index(int threads, int tasks, Work&& work) {
  std::atomic<int> next{0};
  std::mutex mutex;
  std::exception_ptr error;
  auto run = [&] {
    for (int i = next++; i < tasks; i = next++) {
      try {
        work(i);
      } catch (...) {
        std::lock_guard<std::mutex> lock(mutex);
        if (!error) error = std::current_exception();
        next = tasks;
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < std::min(threads, tasks); ++t) pool.emplace_back(run);
  run();
  for (std::thread& t : pool) t.join();
  if (error) std::rethrow_exception(error);
}

/// Runs work(i, misfit) for tasks i = 0 … tasks − 1 on `threads` threads, each task on its own
/// fresh copy of `pristine` (a misfit that has solved nothing: no warm start, no cache), so that
/// a task's result depends on its inputs only, not on which thread ran which tasks before.
/// The copies' counters are added to `main`'s. An exception in any task is rethrown once all
/// threads have joined.
template <class Work>
void for_each_task(GlottisMisfit& main, const GlottisMisfit& pristine, int threads, int tasks, Work&& work) {
  std::mutex mutex;
  for_each_index(threads, tasks, [&](int i) {
    GlottisMisfit own(pristine);
    work(i, own);
    std::lock_guard<std::mutex> lock(mutex);
    main.add_counters(own);
  });
}

}  // namespace vfbeam::fit_detail
