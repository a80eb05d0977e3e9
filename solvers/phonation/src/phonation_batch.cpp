#include "vfbeam/solvers/phonation/phonation_batch.hpp"

#include <algorithm>
#include <atomic>
#include <thread>

#include "vfbeam/core/invalid_input.hpp"

namespace vfbeam::phonation {

void PhonationBatchOptions::validate() const {
  if (threads < 0 || threads > 1024) throw InvalidInput("threads", std::to_string(threads), "[0, 1024]");
}

std::vector<PhonationResult> phonate_batch(std::vector<PhonationOptions> options, const PhonationBatchOptions& batch) {
  batch.validate();
  for (std::size_t k = 0; k < options.size(); ++k) {
    options[k].record_signals = false;
    try {
      options[k].validate();
    } catch (const InvalidInput& e) {
      const std::string what = e.what();
      const std::string rest = what.substr(std::min(what.size(), e.parameter().size() + 2));
      throw InvalidInput("rows[" + std::to_string(k) + "]." + e.parameter(), rest);
    }
  }
  std::vector<PhonationResult> results(options.size());
  const unsigned hw = std::max(1u, std::thread::hardware_concurrency());
  const std::size_t n_threads =
      std::min<std::size_t>(options.size(), batch.threads > 0 ? static_cast<std::size_t>(batch.threads) : hw);
  std::atomic<std::size_t> next{0};
  auto worker = [&] {
    for (std::size_t k; (k = next.fetch_add(1)) < options.size();) {
      try {
        results[k] = run_phonation(options[k]);
      } catch (const std::exception& e) {
        results[k].status = PhonationStatus::failed;
        results[k].message = e.what();
      }
    }
  };
  std::vector<std::thread> pool;
  for (std::size_t t = 1; t < n_threads; ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  return results;
}

}  // namespace vfbeam::phonation
