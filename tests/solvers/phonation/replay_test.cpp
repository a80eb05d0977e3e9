// The replay of the reference trace (docs/phonation.md §12): the TBCM run of case A by the
// original MATLAB code, all 30 870 samples at 12 digits, replayed through our phonation step.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "solvers/phonation/phonation_reference.hpp"
#include "vfbeam/solvers/phonation/replay.hpp"

using namespace vfbeam::phonation;

namespace {

/// max|Δ| / max|signal| over all samples.
double relative_error(const std::vector<double>& ref, const std::vector<double>& got) {
  double dmax = 0, smax = 0;
  for (std::size_t n = 0; n < ref.size(); ++n) {
    dmax = std::max(dmax, std::abs(ref[n] - got[n]));
    smax = std::max(smax, std::abs(ref[n]));
  }
  return dmax / smax;
}

struct Replayed {
  std::map<std::string, std::vector<double>> ref;
  std::map<std::string, std::vector<double>> got;
};

Replayed replay(bool reference_compatible) {
  Replayed r;
  const std::string& text = vfbeam::test::reference_trace_text();
  REQUIRE(!text.empty());
  r.ref = vfbeam::test::csv_columns(text);
  std::istringstream in(text);
  const auto trace = read_replay_trace(in, "caseA_nonoise_fulltrace.csv");
  ReplayOptions o;
  o.reference_compatible = reference_compatible;
  const PhonationSignals sig = replay_phonation(trace, o);
  REQUIRE(sig.samples.size() == trace.size());
  for (const auto& s : sig.samples) {
    r.got["xu"].push_back(s.state.x_u_m);
    r.got["xl"].push_back(s.state.x_l_m);
    r.got["xb"].push_back(s.state.x_b_m);
    r.got["vu"].push_back(s.state.v_u_m_s);
    r.got["vl"].push_back(s.state.v_l_m_s);
    r.got["vb"].push_back(s.state.v_b_m_s);
    r.got["a_m"].push_back(s.a_m_m2);
    r.got["Ug"].push_back(s.U_g_m3s);
    r.got["Psub"].push_back(s.P_sub_Pa);
    r.got["Psup"].push_back(s.P_sup_Pa);
    r.got["Pout"].push_back(s.P_out_Pa);
    r.got["Ps_plus"].push_back(s.P_s_plus_Pa);
    r.got["Pe_minus"].push_back(s.P_e_minus_Pa);
  }
  return r;
}

}  // namespace

TEST_CASE("replay of the reference trace, reference-compatible, reproduces every signal", "[solvers][phonation]") {
  const Replayed r = replay(true);
  REQUIRE(r.ref.at("xu").size() == 30870);
  // The trace's 12-digit rounding of the parameters and signals: max|Δ|/max|signal| ≤ 1e-7.
  constexpr double kReplayTolerance = 1e-7;
  for (const char* name : {"xu", "xl", "xb", "a_m", "Ug", "Psub", "Psup", "Pout", "vu", "vl", "vb"}) {
    const double e = relative_error(r.ref.at(name), r.got.at(name));
    INFO(name << ": max|d|/max|signal| = " << e);
    std::printf("replay (reference-compatible) %-5s %.3e\n", name, e);
    CHECK(e <= kReplayTolerance);
  }
}

TEST_CASE("replay without the compatibility switch differs from the reference, a little", "[solvers][phonation]") {
  const Replayed r = replay(false);
  // The mended details (§17 items 1-3; in case A mostly the lower-mass collision cubic) change
  // the signals: sample by sample the difference grows into a phase drift over 0.7 s, so it is
  // reported per signal and bounded through the cycle averages of the last 0.1 s.
  double worst = 0;
  for (const char* name : {"xu", "xl", "xb", "a_m", "Ug", "Psub", "Psup", "Pout"}) {
    const double e = relative_error(r.ref.at(name), r.got.at(name));
    std::printf("replay (mended) %-5s %.3e\n", name, e);
    worst = std::max(worst, e);
  }
  CHECK(worst > 1e-6);
  const std::size_t n = r.ref.at("Ug").size(), tail = 4410;
  auto tail_mean = [&](const std::vector<double>& v) {
    double s = 0;
    for (std::size_t k = n - tail; k < n; ++k) s += v[k];
    return s / static_cast<double>(tail);
  };
  auto tail_max = [&](const std::vector<double>& v) { return *std::max_element(v.end() - static_cast<long>(tail), v.end()); };
  const double dU = tail_mean(r.got.at("Ug")) / tail_mean(r.ref.at("Ug")) - 1.0;
  const double dP = tail_mean(r.got.at("Psub")) / tail_mean(r.ref.at("Psub")) - 1.0;
  const double dA = tail_max(r.got.at("a_m")) / tail_max(r.ref.at("a_m")) - 1.0;
  std::printf("replay (mended) last 0.1 s: mean flow %+.3e, mean Psub %+.3e, max a_m %+.3e (relative)\n", dU, dP, dA);
  CHECK(std::abs(dU) < 0.03);
  CHECK(std::abs(dP) < 0.01);
  CHECK(std::abs(dA) < 0.03);
}
