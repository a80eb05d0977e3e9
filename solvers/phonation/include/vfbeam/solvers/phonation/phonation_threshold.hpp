#pragma once
/// \file phonation_threshold.hpp
/// The phonation threshold pressure: the lowest lung pressure at which the folds oscillate,
/// by bisection (assuming one crossing from steady to oscillating in the bracket).
#include <optional>
#include <string>
#include <vector>

#include "vfbeam/solvers/phonation/phonation_run.hpp"

namespace vfbeam::phonation {

struct ThresholdOptions {
  double low_Pa = 50.0, high_Pa = 3000.0;  ///< the bracket searched [Pa]
  double tolerance_Pa = 1.0;               ///< stop when the bracket is this narrow [Pa]
  double settle_s = 0.3;                   ///< each trial runs this long after the ramp [s]
  double analysis_s = 0.1;                 ///< the oscillation test's window [s]
  void validate() const;                   ///< throws InvalidInput naming the field
};

struct ThresholdResult {
  PhonationStatus status = PhonationStatus::failed;
  std::string message;
  std::optional<double> threshold_pressure_Pa;  ///< the upper end of the final bracket [Pa]
  std::optional<double> onset_f0_hz;            ///< f0 of the trial at the threshold [Hz]
  double bracket_low_Pa = 0, bracket_high_Pa = 0;  ///< the final bracket [Pa]
  int trials = 0;
  std::vector<std::string> warnings;
  double seconds = 0;
};

/// Bisection on base.lung_pressure_Pa with every other option of base (its duration and
/// analysis replaced by ramp + settle_s and analysis_s).
ThresholdResult phonation_threshold(const PhonationOptions& base, const ThresholdOptions& options = {});

}  // namespace vfbeam::phonation
