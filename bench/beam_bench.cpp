// Beam solve cost against linear-algebra baselines measured in the same run.
//
//   BM_BeamSolve/contact/N   full semi-smooth Newton contact solve (TA = 1 case, ~40 % contact)
//   BM_BeamSolve/free/N      contact-free case (one Newton step plus the residual check)
//   BM_BandedLdlt/N          baseline: one banded LDLᵀ factor + solve of the converged Newton matrix
//   BM_EigenSimplicialLdlt/N baseline: Eigen's SimplicialLDLT factor + solve of the same matrix
//   BM_CholmodRefactor/N     one CHOLMOD numeric refactorisation + solve (pattern analysed once)
#include <benchmark/benchmark.h>

#include <Eigen/SparseCholesky>

#include "vfbeam/core/section.hpp"
#include "vfbeam/solvers/beam/banded_ldlt.hpp"
#include "vfbeam/solvers/beam/beam_solver.hpp"
#include "vfbeam/solvers/beam/hermite_beam.hpp"
#include "vfbeam/solvers/beam/sparse_ldlt.hpp"

namespace {

using namespace vfbeam;

constexpr BeamLoad kContact{-0.36849, 0.18333, 1.0};
constexpr BeamLoad kFree{-0.07556, 0.03964, 0.0};

struct Setup {
  BeamParameters params;
  SectionProperties section;
  HermiteBeam beam;
  Setup(const BeamLoad& load, int n) : section(compute_section(params, load)), beam(n, AnteriorCondition::full) {
    beam.set_problem_with_section(params, section, load);
  }
};

/// The Newton matrix at the converged contact solution.
Eigen::SparseMatrix<double> converged_jacobian(int n) {
  Setup s(kContact, n);
  BeamSolver solver;
  const auto res = solver.solve(s.beam);
  Eigen::SparseMatrix<double> J = s.beam.stiffness();
  s.beam.jacobian(res.u, J);
  return J;
}

void BM_BeamSolve(benchmark::State& state, BeamLoad load) {
  const int n = static_cast<int>(state.range(0));
  Setup s(load, n);
  BeamSolver solver;  // symbolic analysis happens on the first solve, reused afterwards
  solver.solve(s.beam);
  int iterations = 0;
  for (auto _ : state) {
    const auto res = solver.solve(s.beam);
    iterations = res.newton_iterations;
    benchmark::DoNotOptimize(res.u.data());
  }
  state.counters["newton_iterations"] = iterations;
}

void BM_BandedLdlt(benchmark::State& state) {
  const auto J = converged_jacobian(static_cast<int>(state.range(0)));
  const Eigen::VectorXd b = Eigen::VectorXd::Ones(J.rows());
  BandedLdlt ldlt;
  for (auto _ : state) {
    ldlt.assign(J);
    ldlt.factorize();
    Eigen::VectorXd x = b;
    ldlt.solve_in_place(x);
    benchmark::DoNotOptimize(x.data());
  }
}

void BM_EigenSimplicialLdlt(benchmark::State& state) {
  const auto J = converged_jacobian(static_cast<int>(state.range(0)));
  const Eigen::VectorXd b = Eigen::VectorXd::Ones(J.rows());
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt;
  ldlt.analyzePattern(J);
  for (auto _ : state) {
    ldlt.factorize(J);
    Eigen::VectorXd x = ldlt.solve(b);
    benchmark::DoNotOptimize(x.data());
  }
}

void BM_CholmodRefactor(benchmark::State& state) {
  const auto J = converged_jacobian(static_cast<int>(state.range(0)));
  const Eigen::VectorXd b = Eigen::VectorXd::Ones(J.rows());
  SparseLdlt ldlt;
  ldlt.analyze(J);
  for (auto _ : state) {
    ldlt.factorize(J);
    Eigen::VectorXd x = ldlt.solve(b);
    benchmark::DoNotOptimize(x.data());
  }
}

void sizes(benchmark::internal::Benchmark* b) {
  for (int n = 16; n <= 4096; n *= 2) b->Arg(n);
  b->Unit(benchmark::kMicrosecond);
}

}  // namespace

BENCHMARK_CAPTURE(BM_BeamSolve, contact, kContact)->Apply(sizes);
BENCHMARK_CAPTURE(BM_BeamSolve, free, kFree)->Apply(sizes);
BENCHMARK(BM_BandedLdlt)->Apply(sizes);
BENCHMARK(BM_EigenSimplicialLdlt)->Apply(sizes);
BENCHMARK(BM_CholmodRefactor)->Apply(sizes);
BENCHMARK_MAIN();
