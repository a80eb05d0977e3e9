// Whole runs of cases A and D with the reference protocol (transient posture from rest,
// updated every 5 samples, triangular glottis, noise off, reference-compatible), against the
// table of docs/phonation.md §12 (the original MATLAB code under Octave).
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "solvers/phonation/phonation_reference.hpp"

#include "vfbeam/solvers/phonation/phonation_run.hpp"

using namespace vfbeam;
using namespace vfbeam::phonation;

namespace {

struct Expected {
  double f0_hz, flow_mean_ml_s, area_max_mm2, closed, spl_db, xi02_mm, L_g_mm, pgo_mm2;
};

constexpr Expected kCaseA{124.7, 197.7, 19.63, 0.184, 117.9, 0.214, 14.41, 1.49};
constexpr Expected kCaseD{205.9, 30.8, 4.29, 0.298, 108.6, -0.144, 16.71, 0.0};

/// The tolerances: f0 within 1 %, mean flow and maximum area within 3 %, closed
/// fraction within 0.03, SPL within 1 dB.
void check_measures(const PhonationMeasures& m, const Expected& e) {
  CHECK(*m.f0_hz == Approx(e.f0_hz).epsilon(0.01));
  CHECK(*m.flow_mean_m3s * 1e6 == Approx(e.flow_mean_ml_s).epsilon(0.03));
  CHECK(*m.area_max_m2 * 1e6 == Approx(e.area_max_mm2).epsilon(0.03));
  CHECK(*m.closed_fraction == Approx(e.closed).margin(0.03));
  CHECK(*m.spl_lips_db == Approx(e.spl_db).margin(1.0));
}

PhonationResult reference_run(const Activations& a) {
  PhonationOptions o;
  o.activations = a;
  o.lung_pressure_Pa = 800;
  o.duration_s = 0.7;
  o.analysis_s = 0.1;
  o.glottis = GlottisModel::triangular;
  o.posture = PostureMode::transient;
  o.noise = false;
  o.reference_compatible = true;
  o.record_signals = true;
  return run_phonation(o);
}

/// The whole run's last 0.1 s against the reference run's, sample by sample: max|Δ|/max|signal|.
void check_tail(const PhonationResult& r, const std::string& file) {
  const auto ref = vfbeam::test::csv_columns(vfbeam::test::read_gzip_reference("phonation/" + file));
  REQUIRE(ref.count("xu_m"));
  const std::size_t n = ref.at("xu_m").size();
  REQUIRE(n == 4410);
  const auto& got = r.signals.samples;
  REQUIRE(got.size() >= n);
  const std::size_t first = got.size() - n;
  auto value = [&](const std::string& col, const PhonationSample& s) {
    if (col == "xu_m") return s.state.x_u_m;
    if (col == "xl_m") return s.state.x_l_m;
    if (col == "xb_m") return s.state.x_b_m;
    if (col == "a_g_m2") return s.a_g_m2;
    if (col == "a_m_m2") return s.a_m_m2;
    if (col == "a_PGO_m2") return s.a_pgo_m2;
    if (col == "Ug_m3s") return s.U_g_m3s;
    if (col == "Psub_Pa") return s.P_sub_Pa;
    if (col == "Psup_Pa") return s.P_sup_Pa;
    return s.P_out_Pa;
  };
  // The reference files print 7 significant digits; the posture transient and the phonation
  // step each reproduce the original to far better than that, so the whole run must too.
  constexpr double kTailTolerance = 1e-5;
  for (const char* col : {"xu_m", "xl_m", "xb_m", "a_g_m2", "a_m_m2", "a_PGO_m2", "Ug_m3s", "Psub_Pa", "Psup_Pa", "Pout_Pa"}) {
    double dmax = 0, smax = 0;
    for (std::size_t k = 0; k < n; ++k) {
      dmax = std::max(dmax, std::abs(ref.at(col)[k] - value(col, got[first + k])));
      smax = std::max(smax, std::abs(ref.at(col)[k]));
    }
    if (smax == 0) {  // a signal that is zero throughout (the PGO of case D)
      CHECK(dmax == 0.0);
      continue;
    }
    std::printf("%s %-9s max|d|/max|signal| = %.3e\n", file.c_str(), col, dmax / smax);
    INFO(file << " " << col);
    CHECK(dmax / smax <= kTailTolerance);
  }
}

void check_against(const PhonationResult& r, const Expected& e, const char* name) {
  REQUIRE(r.status == PhonationStatus::converged);
  // The §12 table's measures are those of the last 0.2 s (its f0 "zc" says so; the mean flow,
  // maximum area and closed fraction of the last 0.1 s of the delivered files differ from the
  // table by 2.7 %, 0.2 % and 0.008 in case A, while those of the last 0.2 s of the full trace
  // agree with it to its digits).
  MeasureOptions mo;
  mo.analysis_s = 0.2;
  const PhonationMeasures m = phonation_measures(r.signals, mo);
  REQUIRE(m.oscillates);
  std::printf("%s: f0 %.2f Hz (ref %.1f), mean flow %.2f ml/s (ref %.1f), max area %.3f mm2 (ref %.2f), "
              "closed %.3f (ref %.3f), SPL %.2f dB (ref %.1f), xi02 %.4f mm, L_g %.3f mm, PGO %.3f mm2\n",
              name, *m.f0_hz, e.f0_hz, *m.flow_mean_m3s * 1e6, e.flow_mean_ml_s, *m.area_max_m2 * 1e6, e.area_max_mm2,
              *m.closed_fraction, e.closed, *m.spl_lips_db, e.spl_db, r.parameters.xi02_m * 1e3,
              r.parameters.L_g_m * 1e3, r.parameters.pgo_area_m2 * 1e6);
  check_measures(m, e);
  // The posture at t = 0.7 s (table of §12, printed to 3-4 digits).
  CHECK(r.parameters.xi02_m * 1e3 == Approx(e.xi02_mm).margin(0.0006));
  CHECK(r.parameters.L_g_m * 1e3 == Approx(e.L_g_mm).margin(0.006));
  CHECK(r.parameters.pgo_area_m2 * 1e6 == Approx(e.pgo_mm2).margin(0.006));
}

}  // namespace

TEST_CASE("case A, reference protocol, matches the reference table", "[solvers][phonation]") {
  // §12 table, "A, noise off": f0 zc 124.7 Hz, mean flow 197.7 ml/s, a_g max 19.63 mm²,
  // closed 0.184, SPL 117.9 dB, ξ02 0.214 mm, L_g 14.41 mm, PGO 1.49 mm².
  const PhonationResult r = reference_run(Activations{0.5, 0.5, 0.0, 0.1, 0.25});
  check_against(r, kCaseA, "case A");
  check_tail(r, "caseA_nonoise_last100ms.csv.gz");
  // The protocol (--analysis 0.1) is within the tolerances of the table too.
  check_measures(r.measures, kCaseA);
}

TEST_CASE("case D (pressed), reference protocol, matches the reference table", "[solvers][phonation]") {
  // §12 table, "D": f0 zc 205.9 Hz, mean flow 30.8 ml/s, a_g max 4.29 mm², closed 0.298,
  // SPL 108.6 dB, ξ02 −0.144 mm, L_g 16.71 mm, PGO 0 (the table's run has noise on; noise
  // changes f0 by < 0.1 % and SPL by 0.2 dB in case A).
  const PhonationResult r = reference_run(Activations{0.7, 0.7, 0.0, 0.5, 0.5});
  check_against(r, kCaseD, "case D");
  // The delivered case-D run has noise on, but its flow never exceeds the noise threshold
  // (Ut = Ug in the file), so it is noise-free and comparable sample by sample.
  check_tail(r, "caseD_last100ms.csv.gz");
  check_measures(r.measures, kCaseD);
}

TEST_CASE("beam glottis: the transient posture settles on the static one's phonation", "[solvers][phonation]") {
  PhonationOptions o;
  o.activations = Activations{0.5, 0.5, 0.0, 0.1, 0.25};
  o.glottis = GlottisModel::beam;
  o.noise = false;
  o.duration_s = 0.7;
  o.analysis_s = 0.1;
  o.record_signals = false;
  const PhonationResult held = run_phonation(o);
  o.posture = PostureMode::transient;
  const PhonationResult moving = run_phonation(o);
  REQUIRE(held.status == PhonationStatus::converged);
  REQUIRE(moving.status == PhonationStatus::converged);
  CHECK(held.counters.beam_solves == 1);
  CHECK(moving.counters.beam_solves == moving.counters.posture_updates + 1);
  REQUIRE(held.measures.oscillates);
  REQUIRE(moving.measures.oscillates);
  // After 0.7 s the posture is within ~1e-4 of its equilibrium (docs/posture.md §8.4), so the
  // two runs phonate alike; the beam's rest lengths agree to the posture's settling.
  CHECK(*moving.measures.f0_hz == Approx(*held.measures.f0_hz).epsilon(0.01));
  CHECK(*moving.measures.flow_mean_m3s == Approx(*held.measures.flow_mean_m3s).epsilon(0.05));
  CHECK(moving.rest_glottis.length_m == Approx(held.rest_glottis.length_m).epsilon(1e-4));
  CHECK(moving.rest_glottis.pattern == held.rest_glottis.pattern);
}
