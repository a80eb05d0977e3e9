// Coupled model: a continuation branch against point solves of the same activations, in the
// same run.
//
//   BM_Branch/<maneuver>       the traced branch (events and requested points included);
//                              counters: points, and time per point
//   BM_ColdPointSolves/<...>   cold coupled point solves (posture from rest, beam from zero) at
//                              the activations of the branch's points
// Paths: ta (TA 0 → 1, contact only near the end), hourglass (TA rising at LCA = IA = 0.6,
// with a jump over the collision switch), contact (TA 0.7 → 1, in contact throughout), pca.
#include <benchmark/benchmark.h>

#include "vfbeam/solvers/coupled_branch.hpp"

namespace {

using namespace vfbeam;

SweepOptions options(const Activations& a, const Activations& b) {
  SweepOptions o;
  o.path = {a, b};
  o.max_step = 0.02;  // about 100 points on these paths
  return o;
}

const SweepOptions kTa = options({0, 0, 0, 0, 0}, {0, 0, 0, 0, 1});
const SweepOptions kHourglass = options({0.6, 0.6, 0, 0, 0}, {0.6, 0.6, 0, 0, 0.3});
const SweepOptions kContact = options({0, 0, 0, 0, 0.7}, {0, 0, 0, 0, 1});        // in contact throughout
const SweepOptions kPca = options({0.45, 0.45, 0, 0, 0.7}, {0.45, 0.45, 0.6, 0, 0.7});

void BM_Branch(benchmark::State& state, SweepOptions o) {
  std::size_t points = 0;
  for (auto _ : state) {
    const SweepResult r = run_sweep(CoupledSettings{}, o);
    points = r.points.size();
    benchmark::DoNotOptimize(r.points.data());
  }
  state.counters["points"] = static_cast<double>(points);
  state.counters["per_point"] = benchmark::Counter(static_cast<double>(points), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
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

BENCHMARK_CAPTURE(BM_Branch, ta, kTa)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ColdPointSolves, ta, kTa)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Branch, hourglass, kHourglass)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ColdPointSolves, hourglass, kHourglass)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Branch, contact, kContact)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ColdPointSolves, contact, kContact)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Branch, pca, kPca)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_ColdPointSolves, pca, kPca)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
