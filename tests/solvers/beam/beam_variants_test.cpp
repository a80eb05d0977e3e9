// The refinements of docs/variants.md §1.2–1.3 for the Euler–Bernoulli beam: the Winkler
// foundation k_f and the posterior rotational spring K_p. Checked against a closed-form
// contact-free solution (with its convergence order), the independent reference of
// tests/reference/variant_cases.csv, and finite differences of every new term.
#include <catch2/catch.hpp>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "reference_csv.hpp"
#include "beam_fixtures.hpp"
#include "vfbeam/solvers/coupled/coupled_model.hpp"

using namespace vfbeam;
using vfbeam::test::solve_beam;

namespace {

BeamParameters refined(double k_f, double K_p) {
  BeamParameters p;
  p.foundation_N_per_m2 = k_f;
  p.K_p_N_m_per_rad = K_p;
  return p;
}

/// The contact-free solution of μ w'''' + k_f w = 0 on [0, L] with w(0) = w(L) = 0,
/// μ w''(0) + M_c,0 = M̃_r + K_r w'(0) and μ w''(L) + M_c,0 = −K_p w'(L) (the natural
/// conditions of the energy, docs/variants.md §1): w = Σ c_i f_i(βx) with β = (k_f/4μ)^¼ and
/// f = (cosh cos, cosh sin, sinh cos, sinh sin).
struct FoundationClosedForm {
  double beta;
  Eigen::Vector4d c;
  // Values and the first two derivatives of the four functions at x.
  static Eigen::Matrix<double, 3, 4> basis(double b, double x) {
    const double ch = std::cosh(b * x), sh = std::sinh(b * x), co = std::cos(b * x), si = std::sin(b * x);
    Eigen::Matrix<double, 3, 4> m;
    m.row(0) << ch * co, ch * si, sh * co, sh * si;
    m.row(1) << b * (sh * co - ch * si), b * (sh * si + ch * co), b * (ch * co - sh * si), b * (ch * si + sh * co);
    m.row(2) << -2 * b * b * sh * si, 2 * b * b * sh * co, -2 * b * b * ch * si, 2 * b * b * ch * co;
    return m;
  }
  FoundationClosedForm(const SectionProperties& s, const BeamParameters& p) {
    const double mu = s.mu_c_N_m2, L = s.length_m;
    beta = std::pow(p.foundation_N_per_m2 / (4 * mu), 0.25);
    const auto b0 = basis(beta, 0.0), bL = basis(beta, L);
    Eigen::Matrix4d A;
    Eigen::Vector4d rhs;
    A.row(0) = b0.row(0);
    rhs[0] = 0;
    A.row(1) = bL.row(0);
    rhs[1] = 0;
    A.row(2) = mu * b0.row(2) - p.K_r_N_m_per_rad * b0.row(1);
    rhs[2] = s.M_r_N_m - s.Mc0_N_m;
    A.row(3) = mu * bL.row(2) + p.K_p_N_m_per_rad * bL.row(1);
    rhs[3] = -s.Mc0_N_m;
    c = A.fullPivLu().solve(rhs);
  }
  double w(double x) const { return basis(beta, x).row(0).dot(c); }
  double dw(double x) const { return basis(beta, x).row(1).dot(c); }
};


}  // namespace

TEST_CASE("foundation and posterior spring, no contact: the closed form, at fourth order", "[solvers][variants]") {
  for (const auto& [k_f, K_p] : {std::pair{1e4, 0.02}, std::pair{1e5, 0.0}, std::pair{3e3, 1.0}}) {
    const BeamParameters p = refined(k_f, K_p);
    std::vector<double> errors;
    for (int n : {4, 8, 16, 32}) {
      const auto sb = solve_beam(test::kBowedLoad, n, AnteriorCondition::full, p);
      REQUIRE(succeeded(sb.result.status));
      REQUIRE(sb.beam->contact_measures(sb.result.u).elements_in_contact == 0);
      const FoundationClosedForm cf(sb.section, p);
      double err = 0, wmax = 0;
      for (int k = 0; k <= n; ++k) {
        const double x = sb.section.length_m * k / n;
        wmax = std::max(wmax, std::abs(cf.w(x)));
        err = std::max(err, std::abs(sb.beam->nodal_w(sb.result.u, k) - cf.w(x)));
        err = std::max(err, std::abs(sb.beam->nodal_slope(sb.result.u, k) - cf.dw(x)) * sb.section.length_m / n);
      }
      errors.push_back(err / wmax);
    }
    INFO("k_f " << k_f << " K_p " << K_p << ": relative nodal errors " << errors[0] << " " << errors[1] << " "
                << errors[2] << " " << errors[3]);
    for (std::size_t i = 1; i < errors.size(); ++i) CHECK(std::log2(errors[i - 1] / errors[i]) > 3.7);
    CHECK(errors.back() < 1e-6);
  }
}

TEST_CASE("both theories with foundation and posterior spring: the independent reference within 1 um", "[solvers][variants][reference]") {
  int checked = 0;
  const std::vector<test::CsvRow> rows = test::read_reference_csv("variant_cases.csv");
  REQUIRE_FALSE(rows.empty());
  for (const test::CsvRow& r : rows) {
    const auto& row = r.text;
    BeamParameters p = refined(std::stod(row.at("foundation")), std::stod(row.at("posterior_spring")));
    p.theory = beam_theory_from_string("theory", row.at("theory"));
    const BeamLoad load{std::stod(row.at("strain")), std::stod(row.at("theta_g")), std::stod(row.at("a_ta"))};
    for (int n : {100, 400}) {
      const auto sb = solve_beam(load, n, AnteriorCondition::full, p);
      REQUIRE(succeeded(sb.result.status));
      const auto sol = postprocess(*sb.beam, sb.section, sb.result.u, PatternOptions{});
      double worst = 0;
      for (int k = 0; k <= 20; ++k) {
        char key[16];
        std::snprintf(key, sizeof key, "gap_s%02d", k);
        worst = std::max(worst, std::abs(sol.profile_gap_m[k] - std::stod(row.at(key))));
      }
      INFO(row.at("theory") << ", " << n << " elements: largest difference " << worst << " m");
      CHECK(worst < 1e-6);
      ++checked;
    }
  }
  CHECK(checked == 6);
}

TEST_CASE("foundation and posterior spring: residual, Jacobian and sensitivities against finite differences",
          "[solvers][variants]") {
  const BeamParameters p = refined(2e4, 0.03);
  auto sb = solve_beam(test::kTaLoad, 24, AnteriorCondition::full, p);
  REQUIRE(succeeded(sb.result.status));
  HermiteBeam& beam = *sb.beam;
  REQUIRE(beam.contact_measures(sb.result.u).elements_in_contact > 0);
  const int n = beam.unknowns();
  const Eigen::VectorXd u = test::perturbed(sb.result.u);
  const test::FiniteDifferenceErrors errors = test::finite_difference_errors(beam, u);
  CHECK(errors.jacobian < 1e-6);
  CHECK(errors.gradient < 1e-4);
  Eigen::VectorXd rp(n), rm(n);
  // The foundation enters dR/dL through the element size.
  ResidualSensitivity sens;
  beam.residual_sensitivity(u, sens);
  const double hL = 1e-7 * sb.section.length_m;
  SectionProperties s = sb.section;
  s.length_m += hL;
  beam.set_problem_with_section(p, s, sb.load);
  beam.residual(u, rp);
  s.length_m -= 2 * hL;
  beam.set_problem_with_section(p, s, sb.load);
  beam.residual(u, rm);
  const Eigen::VectorXd fd = (rp - rm) / (2 * hL);
  CHECK((sens.d_length - fd).cwiseAbs().maxCoeff() < 1e-6 * fd.cwiseAbs().maxCoeff());
}

TEST_CASE("without refinements the beam is the paper's bit for bit, and a stiff posterior spring clamps the end",
          "[solvers][variants]") {
  // The refinements' terms enter continuously and vanish with their parameters: a foundation
  // and a spring a billion times below the ones of `compare` leave the paper's solution within
  // the Newton tolerance (1e-7 of its size), and those of `compare` move it by far more.
  const auto plain = solve_beam(test::kHourglassLoad, 50);
  const auto tiny = solve_beam(test::kHourglassLoad, 50, AnteriorCondition::full, refined(1e-5, 5e-11));
  const auto real = solve_beam(test::kHourglassLoad, 50, AnteriorCondition::full, refined(1e4, 0.05));
  REQUIRE(succeeded(tiny.result.status));
  REQUIRE(succeeded(real.result.status));
  const double size = plain.result.u.cwiseAbs().maxCoeff();
  CHECK((tiny.result.u - plain.result.u).cwiseAbs().maxCoeff() < 1e-7 * size);
  CHECK((real.result.u - plain.result.u).cwiseAbs().maxCoeff() > 1e-3 * size);
  const auto clamped = solve_beam(test::kBowedLoad, 50, AnteriorCondition::full, refined(0.0, 1e3));
  REQUIRE(succeeded(clamped.result.status));
  const auto free = solve_beam(test::kBowedLoad, 50);
  const double end_slope = clamped.beam->nodal_slope(clamped.result.u, 50);
  const double free_end = free.beam->nodal_slope(free.result.u, 50);
  CHECK(std::abs(end_slope) < 1e-3 * std::abs(free_end));
}

TEST_CASE("the support reactions balance the distributed loads: forces and moments about the anterior end",
          "[solvers][variants]") {
  // A rigid translation (w = 1) and a rigid rotation (w = x) are virtual displacements that
  // bending does not resist: at equilibrium R_0 + R_L = ∫ (k_f w + q) dx and
  // R_L L = ∫ (k_f w + q) x dx + K_r w'(0) + K_p w'(L) + M̃_r (the loads F act on the slopes).
  for (const auto& [k_f, K_p] : {std::pair{0.0, 0.0}, std::pair{1e4, 0.02}}) {
    for (const BeamLoad& load : {test::kTaLoad, test::kBowedLoad, test::kHourglassLoad}) {
      const BeamParameters p = refined(k_f, K_p);
      const auto sb = solve_beam(load, 200, AnteriorCondition::full, p);
      REQUIRE(succeeded(sb.result.status));
      const HermiteBeam& beam = *sb.beam;
      const auto R = beam.support_reactions(sb.result.u);
      // The distributed loads by composite quadrature of the solution (independent of the
      // element assembly): 8 Gauss points per element on a fine sub-grid.
      const double L = sb.section.length_m, t = beam.tan_theta_g();
      double force = 0, moment = 0;
      const int m = 4000;
      for (int k = 0; k < m; ++k)
        for (int q = 0; q < 4; ++q) {
          const double x = (k + Gauss4::x[q]) * L / m, wq = Gauss4::w[q] * L / m;
          const double w = evaluate_at(beam, sb.section, sb.result.u, x).w_m;
          const double load_x = k_f * w + beam.contact_stiffness() * std::max(w - x * t, 0.0);
          force += wq * load_x;
          moment += wq * load_x * x;
        }
      const double scale = std::abs(R.anterior_N) + std::abs(R.posterior_N) + 1e-6;
      INFO("k_f " << k_f << " theta_G " << load.theta_g_rad << ": R0 " << R.anterior_N << " RL " << R.posterior_N);
      CHECK(std::abs(R.anterior_N + R.posterior_N - force) < 1e-5 * scale + 1e-9);
      const double n_slope0 = beam.nodal_slope(sb.result.u, 0), n_slopeL = beam.nodal_slope(sb.result.u, 200);
      const double rhs = moment + p.K_r_N_m_per_rad * n_slope0 + K_p * n_slopeL + sb.section.M_r_N_m;
      CHECK(std::abs(R.posterior_N * L - rhs) < 1e-5 * scale * L + 1e-11);
    }
  }
}

TEST_CASE("the posterior reaction has the magnitudes of the specification's reference discretisation",
          "[solvers][variants][reference]") {
  // docs/variants.md §2 (one-way coupling): contact force 5.4 N and posterior end shear about
  // 2.6 N for TA = 1; 13.9 N and about 13.8 N for (0.45, 0.45, 0, 0, 0.7); about 0.23 N without
  // contact in the hourglass case (0.6, 0.6, 0, 0, 0.1), from the moments alone.
  struct Case {
    Activations a;
    double contact_N, reaction_N, tol_N;
  };
  for (const Case& c : {Case{{0, 0, 0, 0, 1}, 5.4, 2.6, 0.05}, Case{{0.45, 0.45, 0, 0, 0.7}, 13.9, 13.8, 0.1},
                        Case{{0.6, 0.6, 0, 0, 0.1}, 0.0, 0.23, 0.005}}) {
    const CoupledSolution s = run_shape(CoupledSettings{}, c.a);
    REQUIRE(succeeded(s.status));
    CHECK(s.shape.contact.contact_force_N == Approx(c.contact_N).margin(0.05));
    CHECK(std::abs(s.shape.posterior_reaction_N) == Approx(c.reaction_N).margin(c.tol_N));
  }
}
