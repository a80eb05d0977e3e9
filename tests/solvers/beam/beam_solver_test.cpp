#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <vector>

#include "beam_fixtures.hpp"
#include "vfbeam/solvers/beam/cubic.hpp"

using namespace vfbeam;
using vfbeam::test::solve_beam;

namespace {

struct Errors {
  double w, d2w;
};

/// L2 differences of w and w'' between a coarse and a fine solution, by 4-point Gauss on every
/// fine element (the coarse solution is a polynomial on each of them when the ratio is whole).
Errors l2_errors(const test::SolvedBeam& coarse, const test::SolvedBeam& fine) {
  const HermiteBeam& fb = *fine.beam;
  double ew = 0, ed = 0;
  for (int e = 0; e < fb.elements(); ++e)
    for (int q = 0; q < 4; ++q) {
      const double x = (e + Gauss4::x[q]) * fb.element_size_m();
      const BeamPoint a = evaluate_at(*coarse.beam, coarse.section, coarse.result.u, x);
      const BeamPoint b = evaluate_at(fb, fine.section, fine.result.u, x);
      const double wq = Gauss4::w[q] * fb.element_size_m();
      ew += wq * (a.w_m - b.w_m) * (a.w_m - b.w_m);
      ed += wq * (a.d2w_per_m - b.d2w_per_m) * (a.d2w_per_m - b.d2w_per_m);
    }
  return {std::sqrt(ew), std::sqrt(ed)};
}

}  // namespace

/// Least-squares slope of log(error) against log(N).
double fitted_order(const std::vector<int>& n, const std::vector<double>& e) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  const double m = static_cast<double>(n.size());
  for (std::size_t i = 0; i < n.size(); ++i) {
    const double x = std::log(static_cast<double>(n[i])), y = -std::log(e[i]);
    sx += x; sy += y; sxx += x * x; sxy += x * y;
  }
  return (m * sxy - sx * sy) / (m * sxx - sx * sx);
}

TEST_CASE("with contact: cubic Hermite convergence orders (4 in L2 of w, 2 in w'')",
          "[solvers][slow]") {
  // Successive differences d_N = ‖u_N − u_2N‖ converge at the order of the error itself and
  // stay clear of the round-off floor of very fine meshes (which grows like N³).
  BeamSolverOptions tight;
  tight.relative_residual_tol = 1e-15;  // stops at the round-off floor (precision_limited)
  for (const BeamLoad& load : {test::kTaLoad, test::kHourglassLoad}) {
    const std::vector<int> meshes{8, 16, 32, 64, 128, 256};
    std::vector<test::SolvedBeam> sols;
    for (int n : meshes) {
      sols.push_back(solve_beam(load, n, AnteriorCondition::full, {}, tight));
      REQUIRE(succeeded(sols.back().result.status));
      REQUIRE(sols.back().beam->contact_measures(sols.back().result.u).contact_length_m > 0);
    }
    std::vector<double> dw, dd;
    for (std::size_t i = 0; i + 1 < sols.size(); ++i) {
      const Errors e = l2_errors(sols[i], sols[i + 1]);
      dw.push_back(e.w);
      dd.push_back(e.d2w);
    }
    const std::vector<int> n(meshes.begin(), meshes.end() - 1);
    const double pw = fitted_order(n, dw);
    const double pd = fitted_order(n, dd);
    INFO("theta_g = " << load.theta_g_rad << ": order in L2 of w " << pw << ", of w'' " << pd
                      << "; differences in w " << dw.front() << " .. " << dw.back());
    CHECK(pw > 3.5);
    CHECK(pw < 4.6);
    CHECK(pd > 1.8);
    CHECK(pd < 2.3);
  }
}

TEST_CASE("energy decreases at every accepted Newton step", "[solvers]") {
  for (const BeamLoad& load : {test::kTaLoad, test::kHourglassLoad, BeamLoad{0.1, -0.1, 0.5}}) {
    const auto sb = solve_beam(load, 100);
    REQUIRE(succeeded(sb.result.status));
    REQUIRE(sb.result.history.size() >= 2);
    double previous = sb.result.initial_energy_J;
    for (const NewtonRecord& rec : sb.result.history) {
      // Allowed rise: the round-off of Π, from the size of the terms that cancel in it.
      CHECK(rec.energy_J <= previous + rec.energy_noise_J);
      previous = rec.energy_J;
    }
    // Semi-smooth Newton ends fast: once the contact set is found, the last step cuts the
    // residual by orders of magnitude (locally quadratic convergence).
    const auto& h = sb.result.history;
    CHECK(h.back().residual_norm <= 1e-9 * sb.result.residual_reference);
    CHECK(h.back().residual_norm <= 1e-3 * h[h.size() - 2].residual_norm);
    CHECK(sb.result.factorizations == sb.result.newton_iterations);
  }
}

TEST_CASE("contact makes the solution satisfy the discrete equations and stay near the plane",
          "[solvers]") {
  const auto sb = solve_beam(test::kTaLoad, 200);
  REQUIRE(sb.result.status == SolverStatus::converged);
  Eigen::VectorXd r(sb.beam->unknowns());
  sb.beam->residual(sb.result.u, r);
  CHECK(BeamSolver::scaled_norm(*sb.beam, r) <= 1e-9 * sb.result.residual_reference);
  const ContactMeasures m = sb.beam->contact_measures(sb.result.u);
  CHECK(m.contact_length_m > 0.2 * sb.section.length_m);
  CHECK(m.max_overlap_m > 0);
  CHECK(m.max_overlap_m < 5e-5);  // the penalty keeps the overlap to micrometres
  CHECK(m.contact_force_N > 0);
}

TEST_CASE("global equilibrium: the contact force and its moment against the end reactions",
          "[solvers]") {
  // Integrating μ_c w'''' + q = 0 (eq. BeamEqn) over [0, L], once plain and once times x:
  //   μ_c (w'''(L) − w'''(0)) = −∫ q dx,
  //   μ_c (L w'''(L) − w''(L) + w''(0)) = −∫ x q dx.
  // The end shears μ_c w''' come from the end elements (w'' is linear on an element), the
  // integrals of q by the trapezoidal rule on a fine grid of point values: independent of
  // the solver's assembly. Both balances hold to the discretisation error.
  for (const BeamLoad& load : {test::kTaLoad, test::kHourglassLoad}) {
    const auto sb = solve_beam(load, 400);
    REQUIRE(sb.result.status == SolverStatus::converged);
    const double L = sb.section.length_m, h = sb.beam->element_size_m(), mu = sb.section.mu_c_N_m2;
    auto at = [&](double x) { return evaluate_at(*sb.beam, sb.section, sb.result.u, x); };
    const double w3_0 = (at(0.75 * h).d2w_per_m - at(0.25 * h).d2w_per_m) / (0.5 * h);
    const double w3_L = (at(L - 0.25 * h).d2w_per_m - at(L - 0.75 * h).d2w_per_m) / (0.5 * h);
    const int m = 200000;
    double Q = 0.0, Qx = 0.0;
    for (int i = 0; i <= m; ++i) {
      const double x = L * i / m, wt = (i == 0 || i == m) ? 0.5 : 1.0;
      const double q = at(x).q_N_per_m;
      Q += wt * q * L / m;
      Qx += wt * x * q * L / m;
    }
    const double force = mu * (w3_L - w3_0) + Q;
    const double moment = mu * (L * w3_L - at(L).d2w_per_m + at(0).d2w_per_m) + Qx;
    INFO("theta_g " << load.theta_g_rad << ": contact force " << Q << " N, force imbalance " << force
                    << " N, moment imbalance " << moment << " N m (contact moment " << Qx << ")");
    REQUIRE(Q > 0);
    CHECK(std::abs(force) <= 1e-3 * Q);
    CHECK(std::abs(moment) <= 1e-3 * Qx);
    // The contact force reported by the solver is the same integral.
    CHECK(sb.beam->contact_measures(sb.result.u).contact_force_N == Approx(Q).epsilon(1e-6));
  }
}

TEST_CASE("not converging is a status, never a silent answer", "[solvers]") {
  BeamSolverOptions o;
  o.max_newton_iterations = 1;
  const auto sb = solve_beam(test::kTaLoad, 100, AnteriorCondition::full, {}, o);
  CHECK(sb.result.status == SolverStatus::max_iterations);
  CHECK_FALSE(succeeded(sb.result.status));
  CHECK(sb.result.u.allFinite());
  BeamSolverOptions bad;
  bad.relative_residual_tol = -1;
  CHECK_THROWS_WITH(BeamSolver(bad), Catch::Contains("relative_residual_tol"));
}

TEST_CASE("mesh refinement to the finest accepted mesh: every mesh gives the same answer",
          "[solvers][slow]") {
  // The hourglass case of the issue (ε̄ = 0, θ_G = 0.1, a_ta = 0.5) and two reference loads.
  // The reference is the 1000-element solution (discretisation error ~1e-12 m); every mesh up
  // to kMaxBeamElements must agree with it to 1e-3 of the largest gap in the half-gap profile,
  // keep the pattern, and, where it stops at the round-off floor, keep its promise.
  for (const BeamLoad& load : {BeamLoad{0.0, 0.1, 0.5}, test::kTaLoad, test::kHourglassLoad}) {
    const auto ref = solve_beam(load, 1000);
    REQUIRE(ref.result.status == SolverStatus::converged);
    const BeamSolution ref_sol = postprocess(*ref.beam, ref.section, ref.result.u, PatternOptions{});
    for (int elements : {100, 2000, 5000, 10000, 20000}) {
      INFO("theta_g " << load.theta_g_rad << ", elements " << elements);
      const auto sb = solve_beam(load, elements);
      INFO(to_string(sb.result.status) << ": " << sb.result.message);
      REQUIRE(succeeded(sb.result.status));
      CHECK(sb.result.newton_iterations < 40);
      const BeamSolution sol = postprocess(*sb.beam, sb.section, sb.result.u, PatternOptions{});
      CHECK(sol.pattern == ref_sol.pattern);
      double worst = 0.0;
      for (std::size_t k = 0; k < sol.profile_gap_m.size(); ++k)
        worst = std::max(worst, std::abs(sol.profile_gap_m[k] - ref_sol.profile_gap_m[k]));
      INFO("max |gap - gap_1000| = " << worst << " m, max gap " << ref_sol.max_gap_m << " m");
      CHECK(worst <= 1e-3 * ref_sol.max_gap_m);
      CHECK(std::abs(sol.gap_area_m2 - ref_sol.gap_area_m2) <= 1e-3 * ref_sol.gap_area_m2);
      // Where it stops at the floor, the promise holds against the independent reference.
      if (sb.result.status == SolverStatus::precision_limited) CHECK(worst <= sb.result.accuracy_bound_m + 1e-10);
    }
  }
  // Finer meshes are refused, naming the largest accepted value.
  CHECK_THROWS_WITH(HermiteBeam(kMaxBeamElements + 1, AnteriorCondition::full),
                    Catch::Contains("elements") && Catch::Contains("20000"));
}

TEST_CASE("a solve stopped at the round-off floor with a large last correction is not usable",
          "[solvers]") {
  // A promise no solution at the floor can keep: every floor stop becomes precision_insufficient,
  // never precision_limited, and is not counted as a success.
  BeamSolverOptions o;
  o.relative_residual_tol = 1e-16;
  o.precision_limited_accuracy = 0.0;
  o.max_newton_iterations = 30;
  const auto sb = solve_beam(test::kTaLoad, 5000, AnteriorCondition::full, {}, o);
  INFO(sb.result.message);
  CHECK(sb.result.status == SolverStatus::precision_insufficient);
  CHECK_FALSE(succeeded(sb.result.status));
  CHECK(sb.result.last_correction_m > 0.0);
}

TEST_CASE("scaled residual norm: force rows times h, moment rows as they are", "[solvers]") {
  for (int n_el : {1, 2, 5, 64}) {
    HermiteBeam beam(n_el, AnteriorCondition::full);
    const BeamParameters p;
    beam.set_problem(p, test::kBowedLoad);
    const int n = beam.unknowns();
    Eigen::VectorXd r(n);
    for (int i = 0; i < n; ++i) r[i] = std::cos(0.7 * i + 0.3);
    // The deflection unknowns are exactly the free w_k of the interior nodes.
    int deflections = 0;
    for (int k = 0; k <= n_el; ++k) {
      const int iw = beam.free_index(2 * k), is = beam.free_index(2 * k + 1);
      CHECK(is >= 0);
      CHECK_FALSE(beam.is_deflection_unknown(is));
      if (k == 0 || k == n_el) CHECK(iw == -1);
      else CHECK(beam.is_deflection_unknown(iw));
    }
    double s = 0.0;
    for (int i = 0; i < n; ++i) {
      deflections += beam.is_deflection_unknown(i) ? 1 : 0;
      const double v = beam.is_deflection_unknown(i) ? r[i] * beam.element_size_m() : r[i];
      s += v * v;
    }
    CHECK(deflections == n_el - 1);
    CHECK(BeamSolver::scaled_norm(beam, r) == Approx(std::sqrt(s)).epsilon(1e-14));
  }
}

TEST_CASE("one solver for many beams: the same answers as fresh solvers, and a warm start of the wrong size refused",
          "[solvers]") {
  const BeamParameters p;
  auto beam_of = [&](int n, AnteriorCondition a, const BeamLoad& load) {
    HermiteBeam b(n, a);
    b.set_problem(p, load);
    return b;
  };
  const HermiteBeam a20 = beam_of(20, AnteriorCondition::full, test::kHourglassLoad);
  const HermiteBeam b40 = beam_of(40, AnteriorCondition::full, test::kBowedLoad);
  const HermiteBeam c20 = beam_of(20, AnteriorCondition::simplified, test::kBowedLoad);
  BeamSolver shared;
  for (const HermiteBeam* b : {&a20, &b40, &c20, &a20}) {
    const BeamSolverResult mine = shared.solve(*b);
    const BeamSolverResult fresh = BeamSolver().solve(*b);
    REQUIRE(succeeded(mine.status));
    CHECK(mine.u == fresh.u);  // the symbolic analysis redone where the pattern differs
  }
  CHECK_THROWS_WITH(shared.solve(a20, Eigen::VectorXd::Zero(7)), Catch::Contains("u0") && Catch::Contains("40"));
}

TEST_CASE("the beam's floor bound lies above the floor", "[solvers][beam]") {
  for (int elements : {10, 200, 4000})
    for (BeamTheory theory : {BeamTheory::euler_bernoulli, BeamTheory::timoshenko}) {
      BeamParameters params;
      params.theory = theory;
      params.foundation_N_per_m2 = elements == 200 ? 50.0 : 0.0;
      params.K_p_N_m_per_rad = elements == 10 ? 1e-3 : 0.0;
      HermiteBeam beam(elements, AnteriorCondition::full);
      beam.set_problem(params, BeamLoad{0.1, 0.2, 0.5});
      BeamSolver solver;
      const BeamSolverResult r = solver.solve(beam);
      REQUIRE(r.u.size() == beam.unknowns());
      for (int k = 0; k < 4; ++k) {
        Eigen::VectorXd u = r.u;
        for (int i = 0; i < u.size(); ++i) u[i] *= 1.0 + 0.3 * k * std::sin(2.1 * i + k);
        Eigen::VectorXd rb;
        beam.residual(u, rb);
        const double floor = BeamSolver::residual_floor(beam, u);
        const double bound = BeamSolver::residual_floor_bound(beam, u, BeamSolver::scaled_norm(beam, rb));
        INFO("elements " << elements << " theory " << to_string(theory) << " k " << k);
        CHECK(floor > 0.0);
        CHECK(bound >= floor);
        CHECK(bound <= 1e3 * floor);  // tight enough to spare the floor's pass far from it
      }
    }
}
