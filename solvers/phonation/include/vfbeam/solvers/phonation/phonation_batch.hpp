#pragma once
/// \file phonation_batch.hpp
/// Many independent phonation runs spread over threads (one row of measures per activation
/// vector and lung pressure). Every run is cold and independent, so the results do not depend
/// on the number of threads or the order.
#include <vector>

#include "vfbeam/solvers/phonation/phonation_run.hpp"

namespace vfbeam::phonation {

struct PhonationBatchOptions {
  int threads = 0;  ///< worker threads; 0: one per hardware thread; in [0, 1024]
  void validate() const;  ///< throws InvalidInput("threads", …)
};

/// Runs every options[k] (signals are not kept: record_signals is set false) and returns the
/// results in the same order. An InvalidInput of one row is rethrown naming the row
/// ("rows[k].FIELD") before any run starts.
std::vector<PhonationResult> phonate_batch(std::vector<PhonationOptions> options, const PhonationBatchOptions& batch = {});

}  // namespace vfbeam::phonation
