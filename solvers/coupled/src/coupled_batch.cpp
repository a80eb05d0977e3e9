#include "vfbeam/solvers/coupled/coupled_batch.hpp"
#include "vfbeam/solvers/base/stopwatch.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>
#include <mutex>
#include <thread>

#include "vfbeam/core/invalid_input.hpp"
#include "vfbeam/solvers/beam/beam_run.hpp"

namespace vfbeam {

void BatchOptions::validate() const {
  if (threads < 0 || threads > 1024) throw InvalidInput("threads", std::to_string(threads), "0 (one per hardware thread) … 1024");
  if (accuracy_m != 0) require_in_closed("accuracy_m", accuracy_m, kMinAccuracy_m, kMaxAccuracy_m);
}

namespace {

BatchRow row_of(const Activations& a, CoupledSolution s, int elements) {
  // The nodal fields are most of a solution's memory; a study keeps the scalars.
  s.shape.nodes.clear();
  s.shape.profile_s = {};
  s.shape.profile_gap_m = {};
  return {a, s.status, s.posture.status, s.posture.outputs, s.section, std::move(s.shape), elements};
}

}  // namespace

BatchResult run_batch(const CoupledSettings& settings, const std::vector<Activations>& activations,
                      const BatchOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  options.validate();
  settings.validate();
  for (const Activations& a : activations) a.validate();

  BatchResult res;
  res.rows.resize(activations.size());
  for (std::size_t i = 0; i < activations.size(); ++i) res.rows[i].activations = activations[i];
  const std::size_t total = activations.size();
  int threads = options.threads > 0 ? options.threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  threads = static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(threads), std::max<std::size_t>(total, 1)));
  res.threads = threads;

  // Rows are handed out one at a time (their cost varies by two orders of magnitude, from a
  // linear beam solve to a collision case), each worker with its own model.
  std::atomic<std::size_t> next{0};
  std::size_t done = 0;
  std::mutex progress_mutex;
  std::exception_ptr error;
  auto work = [&] {
    try {
      AccurateSolver solver(settings, options.accuracy_m);
      for (std::size_t i = next++; i < total; i = next++) {
        int elements = 0;
        CoupledSolution s = solver.solve(activations[i], elements);
        res.rows[i] = row_of(activations[i], std::move(s), elements);
        std::lock_guard<std::mutex> lock(progress_mutex);
        ++done;
        Progress at;
        at.done = done;
        at.total = total;
        if (options.progress && !options.progress(at) && !res.interrupted) {
          res.interrupted = true;
          next = total;  // every worker stops at its next row
        }
      }
    } catch (...) {
      std::lock_guard<std::mutex> lock(progress_mutex);
      if (!error) error = std::current_exception();
      next = total;  // the others stop at their next row
    }
  };
  if (threads == 1) {
    work();
  } else {
    std::vector<std::thread> pool;
    pool.reserve(static_cast<std::size_t>(threads));
    for (int t = 0; t < threads; ++t) pool.emplace_back(work);
    for (std::thread& t : pool) t.join();
  }
  if (error) std::rethrow_exception(error);
  res.succeeded = static_cast<std::size_t>(
      std::count_if(res.rows.begin(), res.rows.end(), [](const BatchRow& r) { return succeeded(r.status); }));
  res.seconds = seconds_since(t0);
  return res;
}

}  // namespace vfbeam
