#pragma once
/// \file fit_tasks.hpp
/// (private to solvers/inverse) The fit's threads: tasks of fixed size, each on a fresh copy of
/// the problem, so that a fit's result does not depend on how the threads share its work.
#include <algorithm>
#include <atomic>
#include <exception>
#include <condition_variable>
#include <mutex>
#include <set>
#include <thread>
#include <vector>

#include "vfbeam/solvers/inverse/glottis_fit.hpp"

namespace vfbeam::fit_detail {

inline int thread_count(const FitOptions& o) {
  return o.threads > 0 ? o.threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

/// At most `slots` tasks at a time across every for_each_index given one of its lanes: several
/// callers (the descriptions of the minima, each on its own thread) then share the fit's
/// threads. A free slot goes to the waiting task of the lowest lane, so that the minima are
/// described in order as far as they can be.
class TaskGate {
public:
  explicit TaskGate(int slots) : free_(std::max(1, slots)) {}
  void acquire(int lane) {
    std::unique_lock<std::mutex> lock(mutex_);
    waiting_.insert(lane);
    cv_.wait(lock, [&] { return free_ > 0 && *waiting_.begin() == lane; });
    waiting_.erase(waiting_.find(lane));
    --free_;
    if (free_ > 0 && !waiting_.empty()) cv_.notify_all();
  }
  void release() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      ++free_;
    }
    cv_.notify_all();
  }

private:
  std::mutex mutex_;
  std::condition_variable cv_;
  int free_;
  std::multiset<int> waiting_;
};

/// One caller's way through a gate: its tasks wait with priority `lane` (lower first).
struct GateLane {
  TaskGate* gate = nullptr;
  int lane = 0;
};

/// Holds a slot of a gate (none without one) from construction to destruction.
class GateSlot {
public:
  explicit GateSlot(const GateLane* lane) : gate_(lane ? lane->gate : nullptr) {
    if (gate_) gate_->acquire(lane->lane);
  }
  ~GateSlot() {
    if (gate_) gate_->release();
  }
  GateSlot(const GateSlot&) = delete;
  GateSlot& operator=(const GateSlot&) = delete;

private:
  TaskGate* gate_;
};

/// Turns taken in order: turn c begins once turns 0 … c − 1 have ended (the minima's checks,
/// which read the intervals of the minima described before them).
class Turns {
public:
  void wait_for(int turn) {
    std::unique_lock<std::mutex> lock(mutex_);
    cv_.wait(lock, [&] { return ended_ >= turn; });
  }
  void end(int turn) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      ended_ = std::max(ended_, turn + 1);
    }
    cv_.notify_all();
  }

private:
  std::mutex mutex_;
  std::condition_variable cv_;
  int ended_ = 0;
};

/// Runs work(i) for i = 0 … tasks − 1 on `threads` threads (each task in a slot of `lane`'s
/// gate, if given); rethrows the first exception.
template <class Work>
void for_each_index(int threads, int tasks, Work&& work, const GateLane* lane = nullptr) {
  std::atomic<int> next{0};
  std::mutex mutex;
  std::exception_ptr error;
  auto run = [&] {
    for (int i = next++; i < tasks; i = next++) {
      try {
        GateSlot slot(lane);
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

/// The lock of every for_each_task's additions to its main misfit's counters (one for all
/// calls: a function-local static would be one per instantiation).
inline std::mutex task_counters_mutex;

/// Runs work(i, misfit) for tasks i = 0 … tasks − 1 on `threads` threads, each task on its own
/// fresh copy of `pristine` (a misfit that has solved nothing: no warm start, no cache), so that
/// a task's result depends on its inputs only, not on which thread ran which tasks before.
/// The copies' counters are added to `main`'s (under task_counters_mutex, so that concurrent
/// calls may share `main`). An exception in any task is rethrown once all threads have joined.
template <class Work>
void for_each_task(GlottisMisfit& main, const GlottisMisfit& pristine, int threads, int tasks, Work&& work,
                   const GateLane* lane = nullptr) {
  for_each_index(
      threads, tasks,
      [&](int i) {
        GlottisMisfit own(pristine);
        work(i, own);
        std::lock_guard<std::mutex> lock(task_counters_mutex);
        main.add_counters(own);
      },
      lane);
}

}  // namespace vfbeam::fit_detail
