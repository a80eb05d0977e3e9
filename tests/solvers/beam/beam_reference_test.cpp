// Agreement with the independent finite-difference reference solutions in
// tests/reference/beam_cases.csv (2000 intervals, accuracy about 2e-8 m).
#include <catch2/catch.hpp>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "reference_csv.hpp"
#include "beam_fixtures.hpp"

using namespace vfbeam;


TEST_CASE("beam reference cases: gap profile and deflection within 1 um", "[solvers][reference]") {
  const std::vector<test::CsvRow> rows = test::read_reference_csv("beam_cases.csv");
  REQUIRE(rows.size() == 3);
  constexpr double kTol = 1e-6;  // m, the acceptance tolerance
  for (const test::CsvRow& r : rows) {
    std::map<std::string, double> row;
    for (const auto& [key, value] : r.text) row[key] = std::stod(value);
    const BeamLoad load{row.at("strain"), row.at("theta_g"), row.at("a_ta")};
    for (int n : {100, 400}) {
      const auto sb = test::solve_beam(load, n);
      REQUIRE(succeeded(sb.result.status));
      CHECK(sb.section.mu_c_N_m2 == Approx(row.at("mu_c")).epsilon(1e-9));
      CHECK(sb.section.M_ta_N_m == Approx(row.at("M_ta")).epsilon(1e-9));
      CHECK(sb.section.M_muc_N_m == Approx(row.at("M_muc")).epsilon(1e-9));
      const auto sol = postprocess(*sb.beam, sb.section, sb.result.u, PatternOptions{});
      double worst_gap = 0, worst_w = 0;
      for (int k = 0; k <= 20; ++k) {
        char key[16];
        std::snprintf(key, sizeof key, "gap_s%02d", k);
        worst_gap = std::max(worst_gap, std::abs(sol.profile_gap_m[k] - row.at(key)));
        std::snprintf(key, sizeof key, "w_s%02d", k);
        const double x = sb.section.length_m * k / 20.0;
        worst_w = std::max(worst_w, std::abs(evaluate_at(*sb.beam, sb.section, sb.result.u, x).w_m - row.at(key)));
      }
      INFO("theta_g = " << load.theta_g_rad << ", elements = " << n << ": max |gap error| = "
                        << worst_gap << " m, max |w error| = " << worst_w << " m");
      CHECK(worst_gap < kTol);
      CHECK(worst_w < kTol);
      // In fact the two independent discretisations agree to the reference's own accuracy.
      CHECK(worst_gap < 5e-8);
    }
  }
}
