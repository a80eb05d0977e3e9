// The threaded batch gives, row by row, what the single runs give, whatever the thread count.
#include <catch2/catch.hpp>

#include "vfbeam/core/invalid_input.hpp"
#include "vfbeam/solvers/phonation/phonation_batch.hpp"

using namespace vfbeam;
using namespace vfbeam::phonation;

TEST_CASE("phonate_batch equals the single runs, with 1 or 3 threads", "[solvers][phonation]") {
  std::vector<PhonationOptions> rows;
  for (double P : {400.0, 800.0})
    for (const Activations& a : {Activations{0.5, 0.5, 0, 0.1, 0.25}, Activations{0.7, 0.7, 0, 0.5, 0.5}, Activations{0, 0, 0, 0.2, 0.2}}) {
      PhonationOptions o;
      o.activations = a;
      o.lung_pressure_Pa = P;
      o.glottis = GlottisModel::triangular;
      o.duration_s = 0.25;
      o.analysis_s = 0.1;
      rows.push_back(o);
    }
  const auto one = phonate_batch(rows, PhonationBatchOptions{1});
  const auto three = phonate_batch(rows, PhonationBatchOptions{3});
  REQUIRE(one.size() == rows.size());
  for (std::size_t k = 0; k < rows.size(); ++k) {
    rows[k].record_signals = false;
    const PhonationResult single = run_phonation(rows[k]);
    INFO("row " << k);
    CHECK(one[k].status == single.status);
    CHECK(three[k].measures.oscillates == single.measures.oscillates);
    CHECK(three[k].measures.flow_mean_m3s == single.measures.flow_mean_m3s);
    CHECK(one[k].measures.f0_hz == single.measures.f0_hz);
  }
  rows[2].lung_pressure_Pa = -1;
  try {
    (void)phonate_batch(rows);
    FAIL("no exception");
  } catch (const InvalidInput& e) {
    CHECK(e.parameter() == "rows[2].lung_pressure_Pa");
  }
}
