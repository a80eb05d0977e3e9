#pragma once
/// \file branch_counters.hpp
/// What a benchmark of a traced branch reports: its points, the time per point, and the
/// continuation engine's work per point (residual evaluations, linearisations, linear solves).
/// A branch that did not reach its end is reported as an error, not timed as if it had.
#include <benchmark/benchmark.h>

#include "vfbeam/solvers/coupled/coupled_branch.hpp"

inline void report_branch(benchmark::State& state, const vfbeam::SweepResult& r) {
  if (r.status != vfbeam::continuation::Status::finished) state.SkipWithError(r.message.c_str());
  const double points = static_cast<double>(r.points.size());
  state.counters["points"] = points;
  state.counters["res_per_pt"] = r.work.residual_evaluations / points;
  state.counters["lin_per_pt"] = r.work.linearizations / points;
  state.counters["solves_per_pt"] = r.work.linear_solves / points;
  state.counters["per_point"] =
      benchmark::Counter(points, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}
