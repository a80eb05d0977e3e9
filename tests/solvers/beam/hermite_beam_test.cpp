#include <catch2/catch.hpp>
#include <cmath>
#include <limits>

#include <Eigen/Dense>

#include "beam_fixtures.hpp"

using namespace vfbeam;
using vfbeam::test::solve_beam;

namespace {

/// Closed-form contact-free solution: w'' = (A + B (1 − x/L)) / μ with A = M̃_ta + M̃_muc and
/// B = M_c(0) (= M̃_r for the simplified anterior condition, M̃_r + K_r w'(0) for the full one).
struct ClosedForm {
  double A, B, mu, L;
  double w(double x) const {
    return (A * (x * x - L * x) / 2 + B * (x * x / 2 - x * x * x / (6 * L) - L * x / 3)) / mu;
  }
  double dw(double x) const { return (A * (2 * x - L) / 2 + B * (x - x * x / (2 * L) - L / 3)) / mu; }
  double d2w(double x) const { return (A + B * (1 - x / L)) / mu; }
};

ClosedForm closed_form(const SectionProperties& s, const BeamParameters& p, AnteriorCondition c) {
  const double A = s.M_ta_N_m + s.M_muc_N_m, mu = s.mu_c_N_m2, L = s.length_m;
  double B = s.M_r_N_m;
  if (c == AnteriorCondition::full) {
    const double Kr = p.K_r_N_m_per_rad;
    const double slope0 = (-A * L / 2 - s.M_r_N_m * L / 3) / mu / (1 + Kr * L / (3 * mu));
    B += Kr * slope0;
  }
  return {A, B, mu, L};
}

void check_reproduces_closed_form(AnteriorCondition c, int elements) {
  const auto sb = solve_beam(test::kBowedLoad, elements, c);
  REQUIRE(succeeded(sb.result.status));
  const auto sol = postprocess(*sb.beam, sb.section, sb.result.u, PatternOptions{});
  REQUIRE(sol.contact.contact_length_m == 0.0);  // q ≡ 0 for this load
  const ClosedForm cf = closed_form(sb.section, sb.params, c);
  double wmax = 0, d2max = 0;
  for (int k = 0; k <= 400; ++k) {
    const double x = cf.L * k / 400.0;
    wmax = std::max(wmax, std::abs(cf.w(x)));
    d2max = std::max(d2max, std::abs(cf.d2w(x)));
  }
  // Round-off: the stiffness condition number grows like N⁴, so the attainable relative
  // accuracy is about eps N⁴ (with a floor of 1e-12).
  const double n4 = std::pow(static_cast<double>(elements), 4);
  const double tol = std::max(1e-12, std::numeric_limits<double>::epsilon() * n4);
  double ew = 0, ed = 0, es = 0;
  for (int k = 0; k <= 400; ++k) {
    const double x = cf.L * k / 400.0;
    const BeamPoint p = evaluate_at(*sb.beam, sb.section, sb.result.u, x);
    ew = std::max(ew, std::abs(p.w_m - cf.w(x)) / wmax);
    ed = std::max(ed, std::abs(p.d2w_per_m - cf.d2w(x)) / d2max);
    es = std::max(es, std::abs(p.dw - cf.dw(x)) / std::abs(cf.dw(0)));
  }
  INFO("relative errors: w " << ew << ", w' " << es << ", w'' " << ed << " (tolerance " << tol << ")");
  CHECK(ew <= tol);
  CHECK(es <= tol);
  CHECK(ed <= 10 * tol);
}

}  // namespace

TEST_CASE("q = 0, simplified anterior condition: eq. (Wpp2) to round-off", "[solvers]") {
  for (int n : {1, 2, 7, 40, 200}) {
    INFO("elements = " << n);
    check_reproduces_closed_form(AnteriorCondition::simplified, n);
  }
}

TEST_CASE("q = 0, full anterior condition: the closed-form cubic to round-off", "[solvers]") {
  for (int n : {1, 3, 16, 200}) {
    INFO("elements = " << n);
    check_reproduces_closed_form(AnteriorCondition::full, n);
  }
}

TEST_CASE("full anterior condition keeps w'(0) close to theta_G - theta0 (K_r >> mu_c / L)",
          "[solvers]") {
  const auto sb = solve_beam(test::kBowedLoad, 100);
  const double target = test::kBowedLoad.theta_g_rad - sb.params.theta0_rad;
  const double slope0 = sb.beam->nodal_slope(sb.result.u, 0);
  CHECK(std::abs(slope0 - target) < 0.1 * std::abs(target));
}

TEST_CASE("hourglass condition (eq. HourGlassShapeCondition): w'' changes sign at x_cr",
          "[solvers]") {
  BeamParameters p;
  p.theta0_rad = 0.45;                      // strong adduction moment M̃_r
  const BeamLoad load{-0.23563, 0.30, 0.2};  // TA active: M̃_ta + M̃_muc < 0, open glottis
  const SectionProperties s = compute_section(p, load);
  const double Mlayers = s.M_ta_N_m + s.M_muc_N_m;
  REQUIRE(s.M_r_N_m > -Mlayers);
  REQUIRE(-Mlayers > 0);
  const double x_cr = s.length_m * (1 + Mlayers / s.M_r_N_m);
  for (int n : {10, 64}) {
    const auto sb = solve_beam(load, n, AnteriorCondition::simplified, p);
    REQUIRE(succeeded(sb.result.status));
    REQUIRE(sb.beam->contact_measures(sb.result.u).contact_length_m == 0.0);
    for (double f : {0.02, 0.3, 0.9, 0.99}) {
      CHECK(evaluate_at(*sb.beam, s, sb.result.u, f * x_cr).d2w_per_m > 0);
      const double xr = x_cr + (1 - f) * (s.length_m - x_cr);
      CHECK(evaluate_at(*sb.beam, s, sb.result.u, xr).d2w_per_m < 0);
    }
    // The zero of w'' (linear in x) sits at x_cr.
    const double x0 = 0.5 * x_cr, x1 = std::min(s.length_m, 1.2 * x_cr);
    const double c0 = evaluate_at(*sb.beam, s, sb.result.u, x0).d2w_per_m;
    const double c1 = evaluate_at(*sb.beam, s, sb.result.u, x1).d2w_per_m;
    CHECK(x0 - c0 * (x1 - x0) / (c1 - c0) == Approx(x_cr).epsilon(1e-9));
  }
}

TEST_CASE("residual is the gradient of the energy and the Jacobian matches finite differences",
          "[solvers]") {
  // A state with partial contact: the converged TA = 1 solution, perturbed.
  auto sb = solve_beam(test::kTaLoad, 24);
  REQUIRE(succeeded(sb.result.status));
  REQUIRE(sb.beam->contact_measures(sb.result.u).elements_in_contact > 0);
  const HermiteBeam& beam = *sb.beam;
  const int n = beam.unknowns();
  Eigen::VectorXd u = sb.result.u;
  for (int i = 0; i < n; ++i) u[i] += 1e-7 * std::sin(3.0 * i);
  const test::FiniteDifferenceErrors fd = test::finite_difference_errors(beam, u);
  CHECK(fd.jacobian < 1e-6);
  CHECK(fd.gradient < 1e-4);
  Eigen::SparseMatrix<double> J = beam.stiffness();
  beam.jacobian(u, J);
  const Eigen::MatrixXd Jd(J);
  // Symmetry of the Newton matrix.
  CHECK((Jd - Jd.transpose()).cwiseAbs().maxCoeff() <= 1e-14 * Jd.cwiseAbs().maxCoeff());
}

TEST_CASE("residual sensitivity to L, mu_c, tan theta_G, M_c0 and M_r matches central differences",
          "[solvers]") {
  for (const BeamLoad& load : {test::kTaLoad, test::kBowedLoad}) {
    for (AnteriorCondition c : {AnteriorCondition::full, AnteriorCondition::simplified}) {
      auto sb = solve_beam(load, 16, c);
      REQUIRE(succeeded(sb.result.status));
      HermiteBeam& beam = *sb.beam;
      Eigen::VectorXd u = sb.result.u;
      const int n = beam.unknowns();
      for (int i = 0; i < n; ++i) u[i] *= 1.0 + 0.01 * std::sin(5.0 * i);  // not an equilibrium
      ResidualSensitivity sens;
      beam.residual_sensitivity(u, sens);
      auto central = [&](auto perturb, double h) {
        Eigen::VectorXd rp, rm;
        SectionProperties s = sb.section;
        BeamLoad l = load;
        perturb(s, l, h);
        beam.set_problem_with_section(sb.params, s, l);
        beam.residual(u, rp);
        s = sb.section;
        l = load;
        perturb(s, l, -h);
        beam.set_problem_with_section(sb.params, s, l);
        beam.residual(u, rm);
        beam.set_problem_with_section(sb.params, sb.section, load);
        return Eigen::VectorXd((rp - rm) / (2 * h));
      };
      const double t0 = std::tan(load.theta_g_rad);
      const Eigen::VectorXd fdL = central([](SectionProperties& s, BeamLoad&, double h) { s.length_m += h; }, 1e-7 * sb.section.length_m);
      const Eigen::VectorXd fdmu = central([](SectionProperties& s, BeamLoad&, double h) { s.mu_c_N_m2 += h; }, 1e-6 * sb.section.mu_c_N_m2);
      const Eigen::VectorXd fdt = central([&](SectionProperties&, BeamLoad& l, double h) { l.theta_g_rad = std::atan(t0 + h); }, 1e-7);
      const Eigen::VectorXd fdM = central([](SectionProperties& s, BeamLoad&, double h) { s.Mc0_N_m += h; }, 1e-9);
      const Eigen::VectorXd fdR = central([](SectionProperties& s, BeamLoad&, double h) { s.M_r_N_m += h; }, 1e-9);
      INFO("theta_G " << load.theta_g_rad << " anterior " << to_string(c));
      auto rel = [](const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
        return (a - b).cwiseAbs().maxCoeff() / std::max(b.cwiseAbs().maxCoeff(), 1e-300);
      };
      CHECK(rel(sens.d_length, fdL) < 1e-6);
      CHECK(rel(sens.d_mu, fdmu) < 1e-7);
      CHECK(rel(sens.d_Mc0, fdM) < 1e-7);
      CHECK(rel(sens.d_Mr, fdR) < 1e-7);
      if (beam.contact_measures(u).elements_in_contact > 0) {
        CHECK(rel(sens.d_tan_theta, fdt) < 1e-6);
      } else {
        CHECK(sens.d_tan_theta.cwiseAbs().maxCoeff() == 0.0);
        CHECK(fdt.cwiseAbs().maxCoeff() == 0.0);
      }
    }
  }
}

TEST_CASE("element stiffness is symmetric positive definite after the Dirichlet elimination",
          "[solvers]") {
  HermiteBeam beam(5, AnteriorCondition::simplified);
  beam.set_problem(BeamParameters{}, test::kBowedLoad);
  const Eigen::MatrixXd K(beam.stiffness());
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(K);
  CHECK(es.eigenvalues().minCoeff() > 0);
  CHECK((K - K.transpose()).norm() == 0.0);
}
