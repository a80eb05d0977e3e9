// The tract area data and the wave-reflection tracts (docs/phonation.md §8): the compiled table
// against its source file, and analytic truths of the lossless tracts.
#include <catch2/catch.hpp>

#include <cmath>
#include <tuple>

#include "reference_csv.hpp"
#include "vfbeam/core/invalid_input.hpp"
#include "vfbeam/core/phonation/wave_reflection_tract.hpp"

using namespace vfbeam;
using namespace vfbeam::phonation;

TEST_CASE("the compiled area functions equal tract_areas.csv", "[core][phonation]") {
  const auto rows = vfbeam::test::read_reference_csv("phonation/tract_areas.csv");
  REQUIRE(rows.size() == 11 * 44 + 38);
  std::size_t checked = 0;
  for (const auto& r : rows) {
    const std::string tract = r.str("tract");
    const TractAreaFunction t = tract == "subglottal_story_smooth" ? subglottal_tract() : vowel_tract(tract.substr(6));
    const auto k = static_cast<std::size_t>(std::stoi(r.str("section")) - 1);
    REQUIRE(k < t.area_m2.size());
    CHECK(t.area_m2[k] == r.num("area_m2"));
    CHECK(t.section_length_m == r.num("section_length_m"));
    ++checked;
  }
  CHECK(checked == rows.size());
  CHECK(vowel_tract("A").area_m2.size() == 44);
  CHECK(vowel_tract("A").area_m2.front() == Approx(0.56e-4));
  CHECK(subglottal_tract().area_m2.size() == 38);
  CHECK(subglottal_tract().area_m2.front() == Approx(0.31e-4));
}

TEST_CASE("vowel names, the uniform tube and bad tracts", "[core][phonation]") {
  CHECK(vowel_names().size() == 12);
  const TractAreaFunction u = vowel_tract("uniform");
  CHECK(u.area_m2.size() == 44);
  for (double a : u.area_m2) CHECK(a == 3e-4);
  try {
    (void)vowel_tract("Q");
    FAIL("no exception");
  } catch (const InvalidInput& e) {
    CHECK(e.parameter() == "vowel");
  }
  TractAreaFunction bad = u;
  bad.area_m2[3] = 0.0;
  CHECK_THROWS_AS(bad.validate("tract"), InvalidInput);
}

TEST_CASE("closed glottis: the lossless subglottal tract settles at 2 P_L / (1 - r_end)", "[core][phonation]") {
  SubglottalTract sub(subglottal_tract(), AcousticConstants{}, 0.0, -0.8);
  const double P_L = 800.0;
  for (int n = 0; n < 44100; ++n) sub.step(0.0, P_L);
  CHECK(sub.glottal_pressure() == Approx(2.0 * P_L / (1.0 + 0.8)).epsilon(1e-10));
  // Pressure is continuous at every junction, so the whole tract is at that pressure.
  const auto& line = sub.line();
  for (std::size_t k = 0; k < line.sections(); ++k)
    CHECK(line.out[k] + line.in[k] == Approx(2.0 * P_L / 1.8).epsilon(1e-9));
}

TEST_CASE("lossless vocal tract: the energy put in at the glottis is radiated at the lips", "[core][phonation]") {
  // After the pulse the stored energy decays through the lips only; /i/'s lowest resonance is
  // lightly damped, so it is given 20 s to empty (the balance then holds to 1e-6).
  for (const auto& [vowel, seconds, tol] : {std::tuple{"A", 2, 1e-9}, std::tuple{"uniform", 2, 1e-9}, std::tuple{"i", 20, 1e-6}}) {
    SupraglottalTract vt(vowel_tract(vowel), AcousticConstants{}, 0.0);
    double in = 0, out = 0;
    for (int n = 0; n < seconds * 44100; ++n) {
      const double t = (n - 40) / 10.0;
      const double U = n < 80 ? 1e-4 * std::exp(-t * t) : 0.0;  // a 0.1 l/s flow pulse
      // The pressure the flow enters against: the injected wave plus the incident one,
      // F_1 + B_1 = 2B_1 + (ρc/A_1)U, so that P·U = (A_1/ρc)(F_1² − B_1²).
      const double P = 2.0 * vt.incident_wave() + 1.146 * 350.0 / vt.first_area_m2() * U;
      vt.step(U);
      in += U * P;  // [W]
      out += vt.radiated_power_W();
    }
    INFO(vowel);
    REQUIRE(in > 0);
    CHECK(out == Approx(in).epsilon(tol));
  }
}

TEST_CASE("a lossless junction conserves the acoustic power flux", "[core][phonation]") {
  TractAreaFunction t{"two", {1e-4, 3e-4}, 3.9e-3};
  WaveReflectionLine line(t, 0.0);
  line.out[0] = 2.0;  // incident from the left
  line.in[1] = -0.7;  // incident from the right
  const double f = line.out[0], b = line.in[1];
  line.scatter(0);
  // A_1 (f² − b_1²) = A_2 (f_2² − b²): what arrives from each side leaves through the other.
  CHECK(1e-4 * (f * f - line.in[0] * line.in[0]) == Approx(3e-4 * (line.out[1] * line.out[1] - b * b)).epsilon(1e-14));
  // Pressure continuity: f + b_1 = f_2 + b.
  CHECK(f + line.in[0] == Approx(line.out[1] + b).epsilon(1e-14));
}
