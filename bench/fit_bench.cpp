// The inverse problem: a whole fit, and the cost of the sensitivities against the point solve
// they follow, in the same run.
//
//   BM_Fit16/<case>     one fit of all five activations, 16 starts (screened from 64
//                       candidates), profile intervals, to a 25-point observation with 20 µm
//                       noise (100 elements). Cases: bowed (LCA = IA = 0.6, CT = 0.3), hourglass
//                       (LCA = IA = 0.3, CT = 0.3, TA = 0.1), lca_ia_end (LCA = IA = 1: the vocal
//                       processes in collision, where the posture's Newton often falls back on the
//                       slower odeint relaxation). Counters: point solves, sensitivities, and
//                       the time in sensitivities over the time in point solves, over the fit.
//   BM_Fit16Activations/<case>  the same fit with the search in the activations
//                       (FitOptions::reduced_search = false; the path before the reduced search):
//                       the ratio to BM_Fit16 in the same run. Counters of both: solves (coupled
//                       point solves), beam_solves, posture_solves, best_cost.
//   BM_Fit16Unchecked/<case>  the default fit without the coupled checks of the reduced
//                       search's interval ends (FitOptions::check_interval_ends = false; the fit
//                       before them): their cost in the same run. Counters of all three also:
//                       ends_checked, ends_moved, check_fits.
//   BM_ColdSolve/<case>        a cold point solve (posture from rest, beam from zero), as
//                              `vfbeam shape` makes it
//   BM_Solve/<case>            a warm point solve (the misfit's residuals) at a new point, as a
//                              fit makes it
//   BM_SolveSensitivities/<case>  the same with the sensitivities (one factorisation of the
//                              coupled Jacobian and five back-solves): the difference to
//                              BM_Solve is their cost; counter sens_over_solve is the ratio of
//                              the two parts as the misfit times them.
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>

#include "vfbeam/solvers/inverse/glottis_fit.hpp"

namespace {

using namespace vfbeam;

GlottisObservation observe(const Activations& a) {
  GlottisObservation o = observe_model(CoupledSettings{}, a, 0.0, 1.0, 25);
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 20e-6);
  for (double& x2 : o.x2_m) x2 += noise(rng);
  return o;
}

const Activations kBowed{0.6, 0.6, 0, 0.3, 0}, kHourglass{0.3, 0.3, 0, 0.3, 0.1}, kLcaIaEnd{1, 1, 0, 0, 0};

void fit16(benchmark::State& state, Activations truth, bool reduced, bool checked = true) {
  const GlottisObservation o = observe(truth);
  FitOptions fo;
  fo.reduced_search = reduced;
  fo.check_interval_ends = checked;
  FitResult r;
  for (auto _ : state) {
    r = run_fit(CoupledSettings{}, o, fo);
    benchmark::DoNotOptimize(r.solutions.data());
  }
  state.counters["solves"] = r.evaluations;
  state.counters["beam_solves"] = r.beam_solves;
  state.counters["posture_solves"] = r.posture_solves;
  state.counters["relaxations"] = r.posture_relaxations;
  state.counters["best_cost"] = r.solutions.empty() ? NAN : r.solutions.front().cost;
  state.counters["sensitivities"] = r.sensitivity_evaluations;
  state.counters["converged_starts"] = r.starts_converged;
  state.counters["ends_checked"] = r.interval_ends_checked;
  state.counters["ends_moved"] = r.interval_ends_moved;
  state.counters["check_fits"] = r.interval_check_fits;
  state.counters["sens_over_solve"] = r.sensitivity_seconds / r.solve_seconds;  // over the whole fit
}

/// The default fit: the reduced search (docs/inverse.md §10).
void BM_Fit16(benchmark::State& state, Activations truth) { fit16(state, truth, true); }
/// The same fit with the search in the activations (FitOptions::reduced_search = false), the
/// path before the reduced search, for the ratio in the same run.
void BM_Fit16Activations(benchmark::State& state, Activations truth) { fit16(state, truth, false); }
/// The default fit without the coupled checks of its interval ends (the fit before them).
void BM_Fit16Unchecked(benchmark::State& state, Activations truth) { fit16(state, truth, true, false); }

/// Points along a small circle around the truth: each a new point solve, warm-started.
std::vector<double> point(const Activations& a, int i) {
  const double t = 0.1 * i;
  return {a.lca + 0.01 * std::cos(t), a.ia + 0.01 * std::sin(t), a.pca + 0.01, a.ct + 0.01 * std::sin(t), a.ta + 0.01};
}

void solve_loop(benchmark::State& state, Activations truth, bool sensitivities) {
  GlottisMisfit m(CoupledSettings{}, observe(truth), FitParameters{});
  Eigen::VectorXd r;
  Eigen::MatrixXd J;
  int i = 0;
  for (auto _ : state) {
    const std::vector<double> p = point(truth, i++);
    benchmark::DoNotOptimize(m.evaluate(p.data(), r, sensitivities ? &J : nullptr));
  }
  if (sensitivities) state.counters["sens_over_solve"] = m.sensitivity_seconds() / m.solve_seconds();
}

void BM_Solve(benchmark::State& state, Activations truth) { solve_loop(state, truth, false); }
/// A cold point solve (posture from rest, beam from zero), as `vfbeam shape` makes it.
void BM_ColdSolve(benchmark::State& state, Activations truth) {
  CoupledModel model(CoupledSettings{});
  int i = 0;
  for (auto _ : state) {
    const std::vector<double> p = point(truth, i++);
    benchmark::DoNotOptimize(model.solve(Activations{p[0], p[1], p[2], p[3], p[4]}).shape.max_gap_m);
  }
}
void BM_SolveSensitivities(benchmark::State& state, Activations truth) { solve_loop(state, truth, true); }

}  // namespace

BENCHMARK_CAPTURE(BM_Fit16, bowed, kBowed)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_Fit16, hourglass, kHourglass)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_Fit16, lca_ia_end, kLcaIaEnd)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);
BENCHMARK_CAPTURE(BM_Fit16Unchecked, bowed, kBowed)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);
BENCHMARK_CAPTURE(BM_Fit16Unchecked, hourglass, kHourglass)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);
BENCHMARK_CAPTURE(BM_Fit16Unchecked, lca_ia_end, kLcaIaEnd)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);
BENCHMARK_CAPTURE(BM_Fit16Activations, bowed, kBowed)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);
BENCHMARK_CAPTURE(BM_Fit16Activations, hourglass, kHourglass)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);
BENCHMARK_CAPTURE(BM_Fit16Activations, lca_ia_end, kLcaIaEnd)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);
BENCHMARK_CAPTURE(BM_ColdSolve, bowed, kBowed)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Solve, bowed, kBowed)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_SolveSensitivities, bowed, kBowed)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_ColdSolve, hourglass, kHourglass)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Solve, hourglass, kHourglass)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_SolveSensitivities, hourglass, kHourglass)->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
