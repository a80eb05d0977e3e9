#include "vfbeam/solvers/phonation/phonation_threshold.hpp"
#include "vfbeam/solvers/base/stopwatch.hpp"

#include <chrono>

#include "vfbeam/core/invalid_input.hpp"

namespace vfbeam::phonation {

void ThresholdOptions::validate() const {
  require_in_closed("low_Pa", low_Pa, 0.0, 20000.0);
  require_greater("high_Pa", high_Pa, low_Pa);
  require_in_closed("high_Pa", high_Pa, low_Pa, 20000.0);
  require_in_closed("tolerance_Pa", tolerance_Pa, 1e-3, 1e4);
  require_in_closed("settle_s", settle_s, 0.05, 10.0);
  require_in_closed("analysis_s", analysis_s, 0.01, settle_s);
}

ThresholdResult phonation_threshold(const PhonationOptions& base, const ThresholdOptions& t) {
  t.validate();
  const auto t0 = std::chrono::steady_clock::now();
  ThresholdResult res;
  PhonationOptions o = base;
  o.duration_s = o.ramp_s + t.settle_s;
  o.analysis_s = t.analysis_s;
  o.record_signals = false;
  std::optional<double> f0_high;
  // One trial: true when the folds oscillate; a failed or unstable run ends the search.
  auto oscillates = [&](double P, bool& ok) {
    o.lung_pressure_Pa = P;
    const PhonationResult r = run_phonation(o);
    ++res.trials;
    ok = r.status == PhonationStatus::converged;
    if (!ok) {
      res.status = r.status;
      res.message = "the trial at " + format_value(P) + " Pa: " + r.message;
      return false;
    }
    if (r.measures.oscillates) f0_high = r.measures.f0_hz;
    return r.measures.oscillates;
  };
  bool ok = true;
  double lo = t.low_Pa, hi = t.high_Pa;
  const bool osc_hi = oscillates(hi, ok);
  if (!ok) return res;
  std::optional<double> f0_at_hi = f0_high;
  if (!osc_hi) {
    res.status = PhonationStatus::converged;
    res.message = "no oscillation up to " + format_value(hi) + " Pa";
    res.warnings.push_back(res.message + ": no threshold in the bracket");
    res.bracket_low_Pa = res.bracket_high_Pa = hi;
    return res;
  }
  const bool osc_lo = oscillates(lo, ok);
  if (!ok) return res;
  if (osc_lo) {
    res.status = PhonationStatus::converged;
    res.message = "the folds oscillate already at " + format_value(lo) + " Pa";
    res.warnings.push_back(res.message + ": the threshold is below the bracket");
    res.bracket_low_Pa = res.bracket_high_Pa = lo;
    return res;
  }
  while (hi - lo > t.tolerance_Pa) {
    const double mid = 0.5 * (lo + hi);
    f0_high.reset();
    const bool osc = oscillates(mid, ok);
    if (!ok) return res;
    if (osc) {
      hi = mid;
      f0_at_hi = f0_high;
    } else {
      lo = mid;
    }
  }
  res.status = PhonationStatus::converged;
  res.message = "bisection to " + format_value(t.tolerance_Pa) + " Pa";
  res.threshold_pressure_Pa = hi;
  res.onset_f0_hz = f0_at_hi;
  res.bracket_low_Pa = lo;
  res.bracket_high_Pa = hi;
  res.seconds = seconds_since(t0);
  return res;
}

}  // namespace vfbeam::phonation
