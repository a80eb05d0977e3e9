// Throughput of vfbeam batch: a 6×6×6 grid over (a_lca = a_ia, a_ct, a_ta) of coupled point
// solves, on 1 thread (the baseline) and on 2. Compare the per_row counters of one run.
#include <benchmark/benchmark.h>

#include <vector>

#include "vfbeam/solvers/coupled/coupled_batch.hpp"

using namespace vfbeam;

namespace {

std::vector<Activations> grid() {
  std::vector<Activations> rows;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j)
      for (int k = 0; k < 6; ++k) rows.push_back({0.2 * i, 0.2 * i, 0.0, 0.2 * j, 0.2 * k});
  return rows;
}

void BM_Batch(benchmark::State& state) {
  const std::vector<Activations> rows = grid();
  BatchOptions o;
  o.threads = static_cast<int>(state.range(0));
  std::size_t ok = 0;
  for (auto _ : state) {
    const BatchResult r = run_batch(CoupledSettings{}, rows, o);
    ok = r.succeeded;
    benchmark::DoNotOptimize(r.rows.data());
  }
  state.counters["rows"] = static_cast<double>(rows.size());
  state.counters["succeeded"] = static_cast<double>(ok);
  state.counters["per_row"] = benchmark::Counter(static_cast<double>(rows.size()),
                                                 benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

}  // namespace

BENCHMARK(BM_Batch)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_MAIN();
