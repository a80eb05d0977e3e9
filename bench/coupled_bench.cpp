// Coupled model: a continuation branch against point solves of the same activations, in the
// same run.
//
//   BM_Branch/<maneuver>       the traced branch (events and requested points included);
//                              counters: points, and time per point
//   BM_ColdPointSolves/<...>   cold coupled point solves (posture from rest, beam from zero) at
//                              the activations of the branch's points
// Paths: the paper's five maneuvers — lca_ia (LCA = IA 0 → 1), ta (TA 0 → 1, contact only
// near the end), hourglass (TA rising at LCA = IA = 0.6, with a jump over the collision
// switch), adductors (0 → (0.45, 0.45, 0.7)), pca (PCA 0 → 0.6 at (0.45, 0.45, 0.7)) — and two
// extremes: contact (TA 0.7 → 1, in contact throughout) and ta_open (TA 0 → 0.5, never in
// contact: the beam problem is linear there, and a cold point solve is one linear solve).
// Branch counters per point: residual evaluations, linearisations (factorisations), solves.
#include <benchmark/benchmark.h>

#include "branch_counters.hpp"
#include "vfbeam/solvers/coupled/coupled_branch.hpp"

namespace {

using namespace vfbeam;

SweepOptions options(const Activations& a, const Activations& b) {
  SweepOptions o;
  o.path = {a, b};
  o.engine.max_step = 0.02;  // 63 to 429 points on these paths
  return o;
}

const SweepOptions kTa = options({0, 0, 0, 0, 0}, {0, 0, 0, 0, 1});
const SweepOptions kHourglass = options({0.6, 0.6, 0, 0, 0}, {0.6, 0.6, 0, 0, 0.3});
const SweepOptions kContact = options({0, 0, 0, 0, 0.7}, {0, 0, 0, 0, 1});        // in contact throughout
const SweepOptions kPca = options({0.45, 0.45, 0, 0, 0.7}, {0.45, 0.45, 0.6, 0, 0.7});
const SweepOptions kLcaIa = options({0, 0, 0, 0, 0}, {1, 1, 0, 0, 0});
const SweepOptions kAdductors = options({0, 0, 0, 0, 0}, {0.45, 0.45, 0, 0, 0.7});
const SweepOptions kTaOpen = options({0, 0, 0, 0, 0}, {0, 0, 0, 0, 0.5});  // no contact

void BM_Branch(benchmark::State& state, SweepOptions o) {
  SweepResult r;
  for (auto _ : state) {
    r = run_sweep(CoupledSettings{}, o);
    benchmark::DoNotOptimize(r.points.data());
  }
  report_branch(state, r);
}

void BM_ColdPointSolves(benchmark::State& state, SweepOptions o) {
  const SweepResult r = run_sweep(CoupledSettings{}, o);
  std::vector<Activations> acts;
  for (const BranchPoint& p : r.points) acts.push_back(p.activations);
  CoupledModel model{CoupledSettings{}};
  for (auto _ : state)
    for (const Activations& a : acts) benchmark::DoNotOptimize(model.solve(a).shape.gap_area_m2);
  state.counters["points"] = static_cast<double>(acts.size());
  state.counters["per_point"] = benchmark::Counter(static_cast<double>(acts.size()), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

}  // namespace

BENCHMARK_CAPTURE(BM_Branch, lca_ia, kLcaIa)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ColdPointSolves, lca_ia, kLcaIa)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Branch, ta, kTa)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ColdPointSolves, ta, kTa)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Branch, hourglass, kHourglass)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ColdPointSolves, hourglass, kHourglass)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Branch, adductors, kAdductors)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ColdPointSolves, adductors, kAdductors)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Branch, contact, kContact)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ColdPointSolves, contact, kContact)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Branch, pca, kPca)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ColdPointSolves, pca, kPca)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Branch, ta_open, kTaOpen)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ColdPointSolves, ta_open, kTaOpen)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
