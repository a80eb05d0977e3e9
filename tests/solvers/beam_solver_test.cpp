#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <vector>

#include "beam_fixtures.hpp"
#include "vfbeam/solvers/detail/cubic.hpp"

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
      const double x = (e + detail::Gauss4::x[q]) * fb.element_size_m();
      const BeamPoint a = evaluate_at(*coarse.beam, coarse.section, coarse.result.u, x);
      const BeamPoint b = evaluate_at(fb, fine.section, fine.result.u, x);
      const double wq = detail::Gauss4::w[q] * fb.element_size_m();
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
    // Semi-smooth Newton ends fast: the last two steps cut the residual sharply.
    const auto& h = sb.result.history;
    CHECK(h.back().residual_norm <= 1e-9 * sb.result.residual_reference);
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
  // Global equilibrium: the contact force is balanced by the end shear forces, i.e. it equals
  // K_col ∫ overlap and is positive.
  CHECK(m.contact_force_N > 0);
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

TEST_CASE("very fine meshes report the double-precision floor instead of iterating to the cap",
          "[solvers][slow]") {
  const auto ref = solve_beam(test::kTaLoad, 400);
  const double x = 0.5 * ref.section.length_m;
  for (int elements : {10000, 20000}) {
    INFO("elements " << elements);
    const auto sb = solve_beam(test::kTaLoad, elements);
    CHECK(sb.result.status == SolverStatus::precision_limited);
    CHECK(sb.result.newton_iterations < 30);
    // The answer is still the converged one to a tenth of a micrometre (the floor of these
    // meshes: the contact set chatters by a few elements there). A floor test on the residual
    // alone stopped at 20000 elements while the contact set was still moving, 33 µm off.
    CHECK(std::abs(evaluate_at(*sb.beam, sb.section, sb.result.u, x).w_m -
                   evaluate_at(*ref.beam, ref.section, ref.result.u, x).w_m) < 1e-7);
  }
}

TEST_CASE("scaled residual norm: force rows times h, moment rows as they are", "[solvers]") {
  for (int n_el : {1, 2, 5, 64}) {
    HermiteBeam beam(n_el, AnteriorCondition::full);
    const BeamParameters p;
    beam.set_problem(p, compute_section(p, test::kBowedLoad), test::kBowedLoad);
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
