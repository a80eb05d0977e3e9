#include <catch2/catch.hpp>
#include <cmath>
#include <algorithm>
#include <vector>

#include "vfbeam/core/invalid_input.hpp"
#include "vfbeam/solvers/coupled/coupled_batch.hpp"
#include "vfbeam/solvers/coupled/coupled_model.hpp"

using namespace vfbeam;

namespace {

std::vector<Activations> study() {
  return {{0, 0, 0, 0, 0},       {1, 1, 0, 0, 0},     {0, 0, 0, 0, 1},          {0.6, 0.6, 0, 0, 0.1},
          {0.45, 0.45, 0, 0, 0.7}, {0.45, 0.45, 0.2, 0, 0.7}, {0.2, 0.7, 0.1, 0.9, 0.3}, {0.9, 0.1, 0, 0.5, 0.05},
          {0, 0, 1, 1, 0},       {0.3, 0.3, 0, 0.3, 0.3}};
}

}  // namespace

TEST_CASE("a batch gives, row by row and in order, what independent point solves give", "[solvers][batch]") {
  const std::vector<Activations> rows = study();
  BatchOptions o;
  o.threads = GENERATE(1, 2, 3);
  std::size_t calls = 0, last = 0;
  bool increasing = true;
  o.progress = [&](const Progress& at) {
    ++calls;
    increasing = increasing && at.done == last + 1 && at.total == rows.size() && std::isnan(at.lambda);
    last = at.done;
    return true;
  };
  const BatchResult r = run_batch(CoupledSettings{}, rows, o);
  CHECK(r.threads == o.threads);
  CHECK(calls == rows.size());
  CHECK(increasing);
  REQUIRE(r.rows.size() == rows.size());
  CoupledModel model{CoupledSettings{}};
  std::size_t ok = 0;
  for (std::size_t i = 0; i < rows.size(); ++i) {
    INFO("row " << i);
    const CoupledSolution s = model.solve(rows[i]);
    const BatchRow& b = r.rows[i];
    CHECK(b.activations.lca == rows[i].lca);
    CHECK(b.activations.ta == rows[i].ta);
    CHECK(b.status == s.status);
    CHECK(b.posture_status == s.posture.status);
    // Cold solves either way: the same numbers, not merely close ones.
    CHECK(b.posture.strain == s.posture.outputs.strain);
    CHECK(b.posture.theta_g == s.posture.outputs.theta_g);
    CHECK(b.posture.xi02 == s.posture.outputs.xi02);
    CHECK(b.shape.gap_area_m2 == s.shape.gap_area_m2);
    CHECK(b.shape.posterior_gap_m == s.shape.posterior_gap_m);
    CHECK(b.shape.contact.contact_length_m == s.shape.contact.contact_length_m);
    CHECK(b.section.M_r_N_m == s.section.M_r_N_m);
    CHECK(b.shape.pattern == s.shape.pattern);
    CHECK(b.shape.curvature == s.shape.curvature);
    ok += succeeded(s.status) ? 1 : 0;
  }
  CHECK(r.succeeded == ok);
  CHECK(ok == rows.size());
}

TEST_CASE("a batch rejects bad input before solving anything", "[solvers][batch]") {
  std::vector<Activations> rows = study();
  rows[7].ct = 1.5;
  std::size_t calls = 0;
  BatchOptions o;
  o.progress = [&](const Progress&) { ++calls; return true; };
  CHECK_THROWS_AS(run_batch(CoupledSettings{}, rows, o), InvalidInput);
  CHECK(calls == 0);
  o.threads = -1;
  CHECK_THROWS_AS(run_batch(CoupledSettings{}, study(), o), InvalidInput);
  // An empty batch is an empty result.
  o.threads = 2;
  const BatchResult r = run_batch(CoupledSettings{}, {}, o);
  CHECK(r.rows.empty());
  CHECK(r.succeeded == 0);
}

TEST_CASE("a batch stops when its progress callback says so", "[solvers][batch]") {
  const std::vector<Activations> rows = study();
  REQUIRE(rows.size() > 6);
  BatchOptions o;
  o.threads = GENERATE(1, 2);
  std::size_t calls = 0;
  o.progress = [&](const Progress& at) {
    ++calls;
    return at.done < 3;
  };
  const BatchResult r = run_batch(CoupledSettings{}, rows, o);
  CHECK(r.interrupted);
  REQUIRE(r.rows.size() == rows.size());
  // The rows being solved when the stop came finish (at most one per other worker); the
  // others are not solved, keep their activations and say so.
  const auto solved = std::count_if(r.rows.begin(), r.rows.end(),
                                    [](const BatchRow& row) { return row.status != SolverStatus::interrupted; });
  CHECK(solved >= 3);
  CHECK(solved <= 3 + o.threads - 1);
  CHECK(calls == static_cast<std::size_t>(solved));
  for (std::size_t i = 0; i < rows.size(); ++i) CHECK(r.rows[i].activations.lca == rows[i].lca);
  CHECK(r.succeeded <= static_cast<std::size_t>(solved));
}
