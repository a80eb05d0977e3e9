// The refinements' cost against the paper's model, measured in the same run.
//
//   BM_ContactSolve/<theory>/N   the TA = 1 contact solve (~40 % contact) under Euler–Bernoulli
//                                and Timoshenko (issue target: Timoshenko within 1.5× at N = 128)
//   BM_Point/<case>/<coupling>   one coupled point solve, one-way against two-way, reusing the
//                                model (issue target: two-way within 2×). Cases: rest and
//                                LCA = IA = 1 (joint Newton from the one-way solution), TA = 1
//                                and (0.3, 0.3, 0, 0, 0.3) (the condensed Newton; and, as
//                                <case>_two_way_homotopy, with it switched off: the homotopy in
//                                the coupling strength).
//   BM_Branch/<maneuver>/<coupling>  a continuation run on the coupled system, one-way against
//                                two-way (the same target, per traced point): the paper's
//                                maneuvers LCA = IA 0 → 1, CT 0 → 1, TA 0 → 1, PCA 0 → 1 and
//                                the TA rise at LCA = IA = 0.6 (hourglass, over the collision
//                                switch). Counters as coupled_bench's (branch_counters.hpp).
#include <benchmark/benchmark.h>

#include "vfbeam/core/section.hpp"
#include "vfbeam/solvers/beam/beam_solver.hpp"
#include "branch_counters.hpp"
#include "vfbeam/solvers/coupled/coupled_branch.hpp"
#include "vfbeam/solvers/coupled/coupled_model.hpp"
#include "vfbeam/solvers/beam/hermite_beam.hpp"

namespace {

using namespace vfbeam;

constexpr BeamLoad kContact{-0.36849, 0.18333, 1.0};

void BM_ContactSolve(benchmark::State& state, BeamTheory theory) {
  const int n = static_cast<int>(state.range(0));
  BeamParameters params;
  params.theory = theory;
  HermiteBeam beam(n, AnteriorCondition::full);
  beam.set_problem(params, kContact);
  BeamSolver solver;
  solver.solve(beam);  // symbolic analysis once
  int iterations = 0;
  for (auto _ : state) {
    const auto res = solver.solve(beam);
    iterations = res.newton_iterations;
    benchmark::DoNotOptimize(res.u.data());
  }
  state.counters["newton_iterations"] = iterations;
}

void BM_Point(benchmark::State& state, Activations a, Coupling coupling, bool condensed = true) {
  CoupledSettings s;
  s.coupling = coupling;
  s.two_way_condensed_newton = condensed;
  CoupledModel model(s);
  int iterations = 0, homotopy = 0, beam_solves = 0;
  for (auto _ : state) {
    const CoupledSolution sol = model.solve(a);
    if (sol.two_way) {
      iterations = sol.two_way->newton_iterations;
      homotopy = sol.two_way->homotopy_points;
      beam_solves = sol.two_way->condensed_beam_solves;
    }
    benchmark::DoNotOptimize(sol.shape.max_gap_m);
  }
  state.counters["joint_newton"] = iterations;
  state.counters["homotopy_points"] = homotopy;
  state.counters["condensed_beam_solves"] = beam_solves;
}

void BM_Branch(benchmark::State& state, Activations start, Activations end, Coupling coupling) {
  CoupledSettings s;
  s.coupling = coupling;
  SweepOptions o;
  o.path = {start, end};
  SweepResult r;
  for (auto _ : state) {
    r = run_sweep(s, o);
    benchmark::DoNotOptimize(r.points.data());
  }
  report_branch(state, r);
}

void sizes(benchmark::internal::Benchmark* b) {
  for (int n : {32, 128, 512}) b->Arg(n);
  b->Unit(benchmark::kMicrosecond);
}

constexpr Activations kRest{0, 0, 0, 0, 0}, kLcaIa{1, 1, 0, 0, 0}, kTa{0, 0, 0, 0, 1}, kMixed{0.3, 0.3, 0, 0, 0.3};

}  // namespace

BENCHMARK_CAPTURE(BM_ContactSolve, euler_bernoulli, BeamTheory::euler_bernoulli)->Apply(sizes);
BENCHMARK_CAPTURE(BM_ContactSolve, timoshenko, BeamTheory::timoshenko)->Apply(sizes);
BENCHMARK_CAPTURE(BM_Point, rest_one_way, kRest, Coupling::one_way)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Point, rest_two_way, kRest, Coupling::two_way)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Point, lca_ia_one_way, kLcaIa, Coupling::one_way)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Point, lca_ia_two_way, kLcaIa, Coupling::two_way)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Point, ta_one_way, kTa, Coupling::one_way)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Point, ta_two_way, kTa, Coupling::two_way)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Point, mixed_one_way, kMixed, Coupling::one_way)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Point, mixed_two_way, kMixed, Coupling::two_way)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Point, ta_two_way_homotopy, kTa, Coupling::two_way, false)->Unit(benchmark::kMicrosecond);
BENCHMARK_CAPTURE(BM_Point, mixed_two_way_homotopy, kMixed, Coupling::two_way, false)->Unit(benchmark::kMicrosecond);

constexpr Activations kLcaIaHalf{0.6, 0.6, 0, 0, 0}, kHourglassEnd{0.6, 0.6, 0, 0, 0.3}, kCt{0, 0, 0, 1, 0}, kPca{0, 0, 1, 0, 0};
BENCHMARK_CAPTURE(BM_Branch, lca_ia_one_way, kRest, kLcaIa, Coupling::one_way)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Branch, lca_ia_two_way, kRest, kLcaIa, Coupling::two_way)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Branch, ct_one_way, kRest, kCt, Coupling::one_way)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Branch, ct_two_way, kRest, kCt, Coupling::two_way)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Branch, ta_one_way, kRest, kTa, Coupling::one_way)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Branch, ta_two_way, kRest, kTa, Coupling::two_way)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Branch, pca_one_way, kRest, kPca, Coupling::one_way)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Branch, pca_two_way, kRest, kPca, Coupling::two_way)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Branch, hourglass_one_way, kLcaIaHalf, kHourglassEnd, Coupling::one_way)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Branch, hourglass_two_way, kLcaIaHalf, kHourglassEnd, Coupling::two_way)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
