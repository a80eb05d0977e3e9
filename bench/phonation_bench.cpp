// Phonation: cost per simulated sample, against the baseline of stepping the two tracts alone
// (the same run's tracts, measured in the same process).
//
//   BM_TractsOnly            baseline: the subglottal and the /A/ tract driven by a flow
//   BM_StepTriangular        one sample of the coupled system, triangular glottis (case A)
//   BM_StepBeam              the same with the beam's rest profile of case A (shift tables)
//   BM_RunTriangularStatic   a whole 0.5 s `phonate` run: static posture, triangular, noise on
//   BM_RunTriangularTransient  the same with the posture integrated every 5 samples
//   BM_RunBeamStatic         a whole 0.5 s run with the beam glottis (coupled beam solve included)
// Issue 23's targets: triangular ≤ 2.5× the tracts, beam ≤ 2× the triangular, a run < 10 ms.
#include <benchmark/benchmark.h>

#include <cmath>

#include "vfbeam/core/posture_model.hpp"
#include "vfbeam/solvers/coupled/coupled_model.hpp"
#include "vfbeam/solvers/phonation/phonation_run.hpp"
#include "vfbeam/solvers/phonation/phonation_step.hpp"
#include "vfbeam/solvers/posture/posture_static_solver.hpp"

namespace {

using namespace vfbeam;
using namespace vfbeam::phonation;

constexpr Activations kCaseA{0.5, 0.5, 0.0, 0.1, 0.25};

const BodyCoverParameters& params_a() {
  static const BodyCoverParameters p = [] {
    const PostureModel m(posture_parameter_set("Alzamendi2020"));
    const auto r = solve_posture_static(m, kCaseA);
    return body_cover_parameters(m, m.steady_state_of(r.q, kCaseA), kCaseA.ta);
  }();
  return p;
}

const ProfileGlottis& beam_profile_a() {
  static const ProfileGlottis g = [] {
    CoupledModel cm(CoupledSettings{});
    const CoupledSolution s = cm.solve(kCaseA);
    const BodyCoverParameters& p = params_a();
    std::vector<double> z;
    for (double v : s.shape.pattern_s) z.push_back(v * p.L_g_m);
    return ProfileGlottis(z, s.shape.pattern_gap_m, p.xi01_m - p.xi02_m);
  }();
  return g;
}

void BM_TractsOnly(benchmark::State& state) {
  SubglottalTract sub(subglottal_tract());
  SupraglottalTract vt(vowel_tract("A"));
  long n = 0;
  for (auto _ : state) {
    const double U = 2e-4 * (1.0 + std::sin(0.0178 * static_cast<double>(n++)));
    sub.step(U, 800.0);
    vt.step(U);
    benchmark::DoNotOptimize(vt.radiated_pressure());
  }
}

void step_bench(benchmark::State& state, bool beam) {
  PhonationSystem sys(vowel_tract("A"), subglottal_tract(), TbcmVariant{false}, true, 1);
  if (beam) sys.set_profile(beam_profile_a());
  const BodyCoverParameters& p = params_a();
  sys.init(p);
  for (int k = 0; k < 4410; ++k) sys.step(p, 800.0);  // past the onset
  for (auto _ : state) benchmark::DoNotOptimize(sys.step(p, 800.0).U_g_m3s);
}
void BM_StepTriangular(benchmark::State& state) { step_bench(state, false); }
void BM_StepBeam(benchmark::State& state) { step_bench(state, true); }

void run_bench(benchmark::State& state, GlottisModel g, PostureMode m) {
  PhonationOptions o;
  o.activations = kCaseA;
  o.glottis = g;
  o.posture = m;
  o.record_signals = false;
  for (auto _ : state) benchmark::DoNotOptimize(run_phonation(o).measures.f0_hz);
  state.counters["samples"] = 22050;  // per run: the time per sample is Time / 22050
}
void BM_RunTriangularStatic(benchmark::State& s) { run_bench(s, GlottisModel::triangular, PostureMode::static_equilibrium); }
void BM_RunTriangularTransient(benchmark::State& s) { run_bench(s, GlottisModel::triangular, PostureMode::transient); }
void BM_RunBeamStatic(benchmark::State& s) { run_bench(s, GlottisModel::beam, PostureMode::static_equilibrium); }

}  // namespace

BENCHMARK(BM_TractsOnly);
BENCHMARK(BM_StepTriangular);
BENCHMARK(BM_StepBeam);
BENCHMARK(BM_RunTriangularStatic)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RunTriangularTransient)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RunBeamStatic)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
