// The threshold search: the final bracket is 1 Pa wide, the folds oscillate at its upper end
// and not at its lower end (each checked by an independent run), and at the threshold f0 is
// that of the oscillating run.
#include <catch2/catch.hpp>

#include "vfbeam/solvers/phonation/phonation_threshold.hpp"

using namespace vfbeam;
using namespace vfbeam::phonation;

TEST_CASE("phonation threshold by bisection brackets the onset to 1 Pa", "[solvers][phonation]") {
  PhonationOptions o;
  o.activations = Activations{0.5, 0.5, 0.0, 0.1, 0.25};
  o.glottis = GlottisModel::triangular;
  o.noise = false;
  const ThresholdResult t = phonation_threshold(o);
  REQUIRE(t.status == PhonationStatus::converged);
  REQUIRE(t.threshold_pressure_Pa);
  CHECK(t.bracket_high_Pa - t.bracket_low_Pa <= 1.0);
  CHECK(*t.threshold_pressure_Pa == t.bracket_high_Pa);
  auto trial = [&](double P) {
    PhonationOptions q = o;
    q.lung_pressure_Pa = P;
    q.duration_s = q.ramp_s + 0.3;
    q.analysis_s = 0.1;
    return run_phonation(q);
  };
  const PhonationResult above = trial(t.bracket_high_Pa), below = trial(t.bracket_low_Pa);
  CHECK(above.measures.oscillates);
  CHECK(!below.measures.oscillates);
  REQUIRE(t.onset_f0_hz);
  CHECK(*t.onset_f0_hz == Approx(*above.measures.f0_hz).epsilon(1e-12));
  // And at 800 Pa the same folds phonate (case A), so the threshold is below it.
  CHECK(*t.threshold_pressure_Pa < 800);
}
