// Posture model: cost per activation vector, against baselines measured in the same run.
//
//   BM_PostureStatic/<case>       static equilibrium by Newton (AD Jacobian) from rest
//   BM_PostureRelaxation/<case>   odeint Dormand–Prince relaxation to the steady state
//   BM_OriginalScheme/<case>      baseline: the original explicit scheme, 1.5 s at 8820 Hz
//                                 (13230 steps, the recommended steady-state run of docs/posture.md §8.4)
//   BM_StaticResidual/<case>      baseline unit: one evaluation of the static residual
#include <benchmark/benchmark.h>

#include "vfbeam/solvers/posture/posture_fixed_step.hpp"
#include "vfbeam/solvers/posture/posture_relaxation.hpp"
#include "vfbeam/solvers/posture/posture_static_solver.hpp"

namespace {

using namespace vfbeam;

const PostureModel& model() {
  static const PostureModel m(posture_parameter_set("Alzamendi2020"));
  return m;
}

constexpr Activations kRest{0, 0, 0, 0, 0};
constexpr Activations kTa{0, 0, 0, 0, 0.5};
constexpr Activations kCollision{0.45, 0.45, 0, 0, 0.7};  // vocal processes in contact

void BM_PostureStatic(benchmark::State& state, Activations a) {
  for (auto _ : state) benchmark::DoNotOptimize(solve_posture_static(model(), a).outputs.strain);
}
void BM_PostureRelaxation(benchmark::State& state, Activations a) {
  long rhs = 0;
  for (auto _ : state) {
    const auto r = relax_posture(model(), a);
    rhs = r.rhs_evaluations;
    benchmark::DoNotOptimize(r.outputs.strain);
  }
  state.counters["rhs_evaluations"] = static_cast<double>(rhs);
}
void BM_OriginalScheme(benchmark::State& state, Activations a) {
  for (auto _ : state) {
    PostureState y = PostureState::Zero();
    for (int n = 0; n < 13230; ++n) posture_fixed_step(model(), a, 1.0 / 8820.0, y);
    benchmark::DoNotOptimize(y.data());
  }
}
void BM_StaticResidual(benchmark::State& state, Activations a) {
  const JointState<double> q{-1e-3, 1e-4, 0.05, -0.01, -0.03};
  for (auto _ : state) benchmark::DoNotOptimize(model().static_residual(q, a));
}

}  // namespace

BENCHMARK_CAPTURE(BM_PostureStatic, rest, kRest)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_PostureStatic, ta, kTa)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_PostureStatic, collision, kCollision)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_PostureRelaxation, rest, kRest)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PostureRelaxation, ta, kTa)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_PostureRelaxation, collision, kCollision)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_OriginalScheme, rest, kRest)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_OriginalScheme, collision, kCollision)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_StaticResidual, ta, kTa)->Unit(benchmark::kNanosecond);
BENCHMARK_MAIN();
