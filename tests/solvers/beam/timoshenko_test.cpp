// The Timoshenko beam of docs/variants.md §1.1 (interdependent interpolation elements):
// a closed-form contact-free solution, the Euler–Bernoulli limit S → ∞, the convergence order
// with contact, and finite differences of the residual, the Jacobian, every sensitivity and the
// posterior reaction (the independent reference of tests/reference/variant_cases.csv is checked
// in beam_variants_test.cpp).
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>

#include <Eigen/Dense>

#include "beam_fixtures.hpp"

using namespace vfbeam;
using vfbeam::test::solve_beam;

namespace {

BeamParameters timoshenko(double k_f = 0.0, double K_p = 0.0) {
  BeamParameters p;
  p.theory = BeamTheory::timoshenko;
  p.foundation_N_per_m2 = k_f;
  p.K_p_N_m_per_rad = K_p;
  return p;
}

/// Solve with the section's shear stiffness multiplied by `factor`.
test::SolvedBeam solve_scaled_shear(const BeamLoad& load, int elements, const BeamParameters& p, double factor) {
  test::SolvedBeam s;
  s.params = p;
  s.load = load;
  s.section = compute_section(p, load);
  s.section.shear_stiffness_N *= factor;
  s.beam = std::make_unique<HermiteBeam>(elements, AnteriorCondition::full);
  s.beam->set_problem_with_section(p, s.section, load);
  BeamSolver solver;
  s.result = solver.solve(*s.beam);
  return s;
}

/// The contact-free Timoshenko beam without foundation, derived from the equations of
/// docs/variants.md §1: the shear force V = S (w' − φ) is constant and the moment
/// M = μ φ' + M_c,0 linear, M(x) = M_0 + (M_L − M_0) x/L with V = (M_0 − M_L)/L. Integrating,
///   φ(x) = φ_0 + [(M_0 − M_c,0) x + (M_L − M_0) x²/(2L)]/μ,
///   w(x) = φ_0 x + [(M_0 − M_c,0) x²/2 + (M_L − M_0) x³/(6L)]/μ + V x/S,
/// and the three unknowns (φ_0, M_0, M_L) follow from w(L) = 0, M_0 = M̃_r + K_r φ_0 and
/// M_L = −K_p φ(L).
struct TimoshenkoClosedForm {
  double mu, S, L, Mc0, phi0, M0, ML;
  TimoshenkoClosedForm(const SectionProperties& s, const BeamParameters& p)
      : mu(s.mu_c_N_m2), S(s.shear_stiffness_N), L(s.length_m), Mc0(s.Mc0_N_m) {
    const double Kr = p.K_r_N_m_per_rad, Kp = p.K_p_N_m_per_rad;
    Eigen::Matrix3d A;
    Eigen::Vector3d b;
    // w(L) = 0
    A.row(0) << L, L * L / (2 * mu) - L * L / (6 * mu) + 1 / S, L * L / (6 * mu) - 1 / S;
    b[0] = Mc0 * L * L / (2 * mu);
    // M_0 − K_r φ_0 = M̃_r
    A.row(1) << -Kr, 1, 0;
    b[1] = s.M_r_N_m;
    // M_L + K_p (φ_0 + [(M_0 − M_c,0) L + (M_L − M_0) L/2]/μ) = 0
    A.row(2) << Kp, Kp * L / (2 * mu), 1 + Kp * L / (2 * mu);
    b[2] = Kp * Mc0 * L / mu;
    const Eigen::Vector3d x = A.fullPivLu().solve(b);
    phi0 = x[0];
    M0 = x[1];
    ML = x[2];
  }
  double w(double x) const {
    const double V = (M0 - ML) / L;
    return phi0 * x + ((M0 - Mc0) * x * x / 2 + (ML - M0) * x * x * x / (6 * L)) / mu + V * x / S;
  }
  double phi(double x) const { return phi0 + ((M0 - Mc0) * x + (ML - M0) * x * x / (2 * L)) / mu; }
};

/// Largest difference of the half-gap profiles of two solutions [m].
double profile_difference(const test::SolvedBeam& a, const test::SolvedBeam& b) {
  const BeamSolution sa = postprocess(*a.beam, a.section, a.result.u, PatternOptions{});
  const BeamSolution sb = postprocess(*b.beam, b.section, b.result.u, PatternOptions{});
  double worst = 0;
  for (std::size_t k = 0; k < sa.profile_gap_m.size(); ++k)
    worst = std::max(worst, std::abs(sa.profile_gap_m[k] - sb.profile_gap_m[k]));
  return worst;
}

}  // namespace

TEST_CASE("the shear stiffness and Phi have the paper's magnitude", "[solvers][timoshenko]") {
  // docs/variants.md §1.1: with the paper's numbers Φ = 12 μ_c/(S L²) ≈ 2–4.
  for (const BeamLoad& load : {test::kBowedLoad, test::kTaLoad, test::kHourglassLoad}) {
    const SectionProperties s = compute_section(timoshenko(), load);
    INFO("strain " << load.strain << ": S = " << s.shear_stiffness_N << " N, Phi = " << s.shear_parameter);
    CHECK(s.shear_parameter > 0.5);
    CHECK(s.shear_parameter < 10.0);
    // S = κ (1 + ε̄) Σ E_i A_i / (2 (1 + ν)), recomputed from the moduli.
    double sum = 0;
    for (int i = 0; i < 3; ++i) sum += s.modulus_Pa[i] * BeamParameters{}.layers[i].area_m2;
    CHECK(s.shear_stiffness_N == Approx(5.0 / 6.0 * (1 + load.strain) * sum / (2 * 1.49)).epsilon(1e-14));
  }
}

TEST_CASE("Timoshenko without contact: the closed form, exact on every mesh", "[solvers][timoshenko]") {
  // The bowed case has no contact; with and without a posterior spring.
  for (double K_p : {0.0, 0.02}) {
    const BeamParameters p = timoshenko(0.0, K_p);
    for (int n : {1, 3, 40}) {
      const auto sb = solve_beam(test::kBowedLoad, n, AnteriorCondition::full, p);
      REQUIRE(succeeded(sb.result.status));
      REQUIRE(sb.beam->contact_measures(sb.result.u).elements_in_contact == 0);
      const TimoshenkoClosedForm exact(sb.section, p);
      const double L = sb.section.length_m, scale = std::abs(exact.w(L / 2));
      double worst_w = 0, worst_phi = 0;
      for (int k = 0; k <= n; ++k) {
        const double x = L * k / n;
        worst_w = std::max(worst_w, std::abs(sb.beam->nodal_w(sb.result.u, k) - exact.w(x)));
        worst_phi = std::max(worst_phi, std::abs(sb.beam->nodal_slope(sb.result.u, k) - exact.phi(x)));
      }
      // Between the nodes too: the IIE interpolant is the exact cubic.
      for (double s : {0.13, 0.5, 0.77}) {
        const BeamPoint pt = evaluate_at(*sb.beam, sb.section, sb.result.u, s * L);
        worst_w = std::max(worst_w, std::abs(pt.w_m - exact.w(s * L)));
      }
      INFO("K_p " << K_p << ", " << n << " elements: |w - w_exact| " << worst_w << " m (scale " << scale
                  << "), |phi - phi_exact| " << worst_phi);
      CHECK(worst_w < 1e-11 * scale + 1e-15);
      CHECK(worst_phi < 1e-9 * std::abs(exact.phi0));
      // Shear matters: the closed form differs from the Euler–Bernoulli beam by far more.
      const auto eb = solve_beam(test::kBowedLoad, n, AnteriorCondition::full, [&] {
        BeamParameters q = p;
        q.theory = BeamTheory::euler_bernoulli;
        return q;
      }());
      CHECK(std::abs(eb.beam->nodal_slope(eb.result.u, 0) - exact.phi0) > 1e-3 * std::abs(exact.phi0));
    }
  }
}

TEST_CASE("Timoshenko with S x 1e6 is the Euler-Bernoulli beam, the difference falling like 1/S",
          "[solvers][timoshenko]") {
  for (const BeamLoad& load : {test::kTaLoad, test::kHourglassLoad}) {
    for (const BeamParameters& base : {BeamParameters{}, [] {
           BeamParameters q;
           q.foundation_N_per_m2 = 2e4;
           q.K_p_N_m_per_rad = 0.02;
           return q;
         }()}) {
      const auto eb = solve_beam(load, 64, AnteriorCondition::full, base);
      BeamParameters p = base;
      p.theory = BeamTheory::timoshenko;
      const double d1 = profile_difference(solve_scaled_shear(load, 64, p, 1.0), eb);
      const double d4 = profile_difference(solve_scaled_shear(load, 64, p, 1e4), eb);
      const double d6 = profile_difference(solve_scaled_shear(load, 64, p, 1e6), eb);
      const double gap = postprocess(*eb.beam, eb.section, eb.result.u, PatternOptions{}).max_gap_m;
      INFO("theta_g " << load.theta_g_rad << ", k_f " << base.foundation_N_per_m2 << ": max gap " << gap
                      << " m; |T - EB| at S x 1: " << d1 << ", x 1e4: " << d4 << ", x 1e6: " << d6);
      CHECK(d1 > 1e-2 * gap);           // shear is not negligible at the real S
      CHECK(d4 / d6 == Approx(100).epsilon(0.05));  // O(1/S)
      CHECK(d6 < 1e-5 * gap);
    }
  }
}

TEST_CASE("Timoshenko with contact converges at second order between the nodes", "[solvers][timoshenko]") {
  // On fine meshes Φ_e = 12 μ_c/(S h²) is large and the IIE deflection tends to the linear
  // interpolant of the nodal values, so w_h between the nodes, and with it the contact load,
  // is second-order accurate (the Hermite element of Euler–Bernoulli is fourth order). The
  // nodal values of the coarsest mesh's nodes converge at the same rate.
  const BeamParameters p = timoshenko(1e4, 0.01);
  for (const BeamLoad& load : {test::kTaLoad, test::kHourglassLoad}) {
    const auto ref = solve_beam(load, 2048, AnteriorCondition::full, p);
    REQUIRE(succeeded(ref.result.status));
    std::vector<double> err, nodal;
    for (int n : {16, 32, 64, 128}) {
      const auto sb = solve_beam(load, n, AnteriorCondition::full, p);
      REQUIRE(succeeded(sb.result.status));
      err.push_back(profile_difference(sb, ref));
      double e = 0;
      for (int k = 0; k <= 16; ++k)
        e = std::max(e, std::abs(sb.beam->nodal_w(sb.result.u, k * n / 16) - ref.beam->nodal_w(ref.result.u, k * 2048 / 16)));
      nodal.push_back(e);
    }
    for (std::size_t k = 1; k < err.size(); ++k) {
      INFO("theta_g " << load.theta_g_rad << ": profile error " << err[k - 1] << " -> " << err[k] << " m (ratio "
                      << err[k - 1] / err[k] << "), nodal " << nodal[k - 1] << " -> " << nodal[k] << " (ratio "
                      << nodal[k - 1] / nodal[k] << ")");
      CHECK(err[k - 1] / err[k] > 3.6);  // order ≥ 1.85
      CHECK(nodal[k - 1] / nodal[k] > 3.6);
    }
    CHECK(err.back() < 1e-7);
  }
}

TEST_CASE("Timoshenko: residual, Jacobian, every sensitivity and the posterior reaction against finite differences",
          "[solvers][timoshenko]") {
  // The closing adductors' load (0.45, 0.45, 0, 0, 0.7): θ_G ≈ 0, so the contact reaches the
  // posterior element and the reaction's contact part is checked too.
  const BeamParameters p = timoshenko(2e4, 0.03);
  auto sb = solve_beam(BeamLoad{-0.3509, -0.0033, 0.7}, 24, AnteriorCondition::full, p);
  REQUIRE(succeeded(sb.result.status));
  HermiteBeam& beam = *sb.beam;
  REQUIRE(beam.contact_measures(sb.result.u).elements_in_contact > 0);
  {
    const double L = sb.section.length_m, h = L / 24;
    REQUIRE(evaluate_at(beam, sb.section, sb.result.u, L - 0.25 * h).q_N_per_m > 0.0);
  }
  const int n = beam.unknowns();
  const Eigen::VectorXd u = test::perturbed(sb.result.u);
  const test::FiniteDifferenceErrors errors = test::finite_difference_errors(beam, u);
  CHECK(errors.jacobian < 1e-6);
  CHECK(errors.gradient < 1e-4);

  ResidualSensitivity sens;
  beam.residual_sensitivity(u, sens);
  Eigen::VectorXd rp(n), rm(n);
  // Each section scalar perturbed alone (set_problem_with_section), central differences.
  struct Case {
    const char* name;
    double SectionProperties::*field;
    double BeamLoad::*load_field;
    const Eigen::VectorXd* analytic;
    double reaction;
  };
  const Case cases[] = {
      {"L", &SectionProperties::length_m, nullptr, &sens.d_length, sens.reaction.d_length},
      {"mu_c", &SectionProperties::mu_c_N_m2, nullptr, &sens.d_mu, sens.reaction.d_mu},
      {"S", &SectionProperties::shear_stiffness_N, nullptr, &sens.d_shear, sens.reaction.d_shear},
      {"Mc0", &SectionProperties::Mc0_N_m, nullptr, &sens.d_Mc0, 0.0},
      {"Mr", &SectionProperties::M_r_N_m, nullptr, &sens.d_Mr, 0.0},
  };
  for (const Case& c : cases) {
    SectionProperties s = sb.section;
    const double step = 1e-5 * std::abs(s.*c.field);
    s.*c.field += step;
    beam.set_problem_with_section(p, s, sb.load);
    beam.residual(u, rp);
    const double RLp = beam.support_reactions(u).posterior_N;
    s.*c.field -= 2 * step;
    beam.set_problem_with_section(p, s, sb.load);
    beam.residual(u, rm);
    const double RLm = beam.support_reactions(u).posterior_N;
    const Eigen::VectorXd fd = (rp - rm) / (2 * step);
    const double fd_reaction = (RLp - RLm) / (2 * step);
    INFO(c.name << ": |dR - fd| " << (*c.analytic - fd).cwiseAbs().maxCoeff() << " of " << fd.cwiseAbs().maxCoeff()
                << "; dR_L " << c.reaction << " fd " << fd_reaction);
    CHECK((*c.analytic - fd).cwiseAbs().maxCoeff() <= 1e-6 * fd.cwiseAbs().maxCoeff());
    CHECK(std::abs(c.reaction - fd_reaction) <= 1e-6 * std::abs(fd_reaction) + 1e-9);
  }
  {  // tan θ_G through the load (a small step: the contact pieces move, and the residual is only C¹)
    const double th = sb.load.theta_g_rad, step = 1e-9;
    BeamLoad lp = sb.load, lm = sb.load;
    lp.theta_g_rad = std::atan(std::tan(th) + step);
    lm.theta_g_rad = std::atan(std::tan(th) - step);
    beam.set_problem_with_section(p, sb.section, lp);
    beam.residual(u, rp);
    const double RLp = beam.support_reactions(u).posterior_N;
    beam.set_problem_with_section(p, sb.section, lm);
    beam.residual(u, rm);
    const double RLm = beam.support_reactions(u).posterior_N;
    const Eigen::VectorXd fd = (rp - rm) / (2 * step);
    CHECK((sens.d_tan_theta - fd).cwiseAbs().maxCoeff() <= 1e-6 * fd.cwiseAbs().maxCoeff());
    CHECK(std::abs(sens.reaction.d_tan_theta - (RLp - RLm) / (2 * step)) <= 1e-6 * std::abs(sens.reaction.d_tan_theta));
  }
  beam.set_problem_with_section(p, sb.section, sb.load);
  // dR_L/du against differences of the reaction.
  Eigen::VectorXd g;
  beam.posterior_reaction_gradient(u, g);
  double worst = 0;
  for (int j = 0; j < n; ++j) {
    const double step = 1e-6 * std::max(1e-5, std::abs(u[j]));
    Eigen::VectorXd up = u, um = u;
    up[j] += step;
    um[j] -= step;
    const double fd = (beam.support_reactions(up).posterior_N - beam.support_reactions(um).posterior_N) / (2 * step);
    worst = std::max(worst, std::abs(fd - g[j]) / g.cwiseAbs().maxCoeff());
  }
  CHECK(worst < 1e-6);
  CHECK(g.head(n - 6).cwiseAbs().maxCoeff() == 0.0);  // only the last element's dofs
}
