// The TBCM folds, flow and noise (docs/phonation.md §3–§7) against closed forms, quadrature and
// published test vectors.
#include <catch2/catch.hpp>

#include "core/phonation/tbcm_fixtures.hpp"

#include <cmath>
#include <random>

#include "vfbeam/core/phonation/aspiration_noise.hpp"
#include "vfbeam/core/phonation/glottal_flow.hpp"
#include "vfbeam/core/phonation/tbcm_forces.hpp"

using namespace vfbeam::phonation;

namespace {

BodyCoverParameters straight(double xi02) { return vfbeam::test::straight_fold(xi02); }

/// Midpoint quadrature of ∫₀^L f(w(z)) dz for w = x − Δ/2 + Δz/L.
template <class F>
double quad(double x, double delta, double L, F f) {
  const int n = 400000;
  double s = 0;
  for (int j = 0; j < n; ++j) {
    const double z = (j + 0.5) * L / n;
    s += f(x - delta / 2 + delta * z / L);
  }
  return s * L / n;
}

}  // namespace

TEST_CASE("triangular glottis: areas and contact fractions are the integrals of the straight profile", "[core][phonation]") {
  const BodyCoverParameters p = straight(0.3e-3);
  const TbcmVariant mended{false};
  for (double x_u : {0.4e-3, 0.15e-3, 0.05e-3, -0.05e-3, -0.2e-3}) {
    const double x_l = x_u + 0.02e-3;
    const TbcmGeometry g = tbcm_geometry(p, x_u, x_l, mended);
    const double L = p.L_g_m;
    INFO("x_u = " << x_u);
    CHECK(g.a_u_m2 == Approx(2 * quad(x_u, g.delta_u_m, L, [](double w) { return std::max(0.0, w); })).epsilon(1e-6).margin(1e-15));
    CHECK(g.a_l_m2 == Approx(2 * quad(x_l, g.delta_l_m, L, [](double w) { return std::max(0.0, w); })).epsilon(1e-6).margin(1e-15));
    CHECK(g.alpha_u == Approx(quad(x_u, g.delta_u_m, L, [](double w) { return w <= 0 ? 1.0 : 0.0; }) / L).margin(1e-5));
    CHECK(g.a_m_m2 == std::max(0.0, std::min(g.a_u_m2, g.a_l_m2)));
    CHECK(g.contact_area_m2 == Approx(L * (p.T_u_m * g.alpha_u + p.T_l_m * g.alpha_l)));
  }
}

TEST_CASE("collision force: the length average of the cubic contact spring", "[core][phonation]") {
  const BodyCoverParameters p = straight(0.3e-3);
  const TbcmConstants k;
  for (double x : {0.1e-3, 0.0, -0.1e-3, -0.3e-3}) {
    TbcmState s;
    s.x_u_m = x;
    s.x_l_m = x - 0.05e-3;
    const TbcmGeometry g = tbcm_geometry(p, s.x_u_m, s.x_l_m, TbcmVariant{false});
    double F_u = 0, F_l = 0;
    tbcm_collision_forces(p, s, g, k, TbcmVariant{false}, F_u, F_l);
    auto spring = [&](double w) { return w < 0 ? w + k.eta_col_m2 * w * w * w : 0.0; };
    const double L = p.L_g_m;
    INFO("x = " << x);
    CHECK(F_u == Approx(-3 * p.k_u_N_m / L * quad(s.x_u_m, g.delta_u_m, L, spring)).epsilon(1e-6).margin(1e-12));
    CHECK(F_l == Approx(-3 * p.k_l_N_m / L * quad(s.x_l_m, g.delta_l_m, L, spring)).epsilon(1e-6).margin(1e-12));
    // The reference's lower cubic uses the upper depth range (§17 item 1): different when α_u ≠ α_l.
    double G_u = 0, G_l = 0;
    tbcm_collision_forces(p, s, g, k, TbcmVariant{true}, G_u, G_l);
    CHECK(G_u == F_u);
    if (g.alpha_l > 0 && g.alpha_u != g.alpha_l && g.alpha_l < 1) CHECK(G_l != F_l);
  }
}

TEST_CASE("at rest without pressure the folds feel no force", "[core][phonation]") {
  for (bool compat : {false, true}) {
    const BodyCoverParameters p = straight(0.3e-3);
    const TbcmVariant v{compat};
    const TbcmConstants k;
    TbcmState s;
    s.x_u_m = tbcm_spring_rest_upper(p, k, v);
    s.x_l_m = tbcm_spring_rest_lower(p);
    s.x_b_m = k.x_b0_m;
    const TbcmGeometry g = tbcm_geometry(p, s.x_u_m, s.x_l_m, v);
    const TbcmForces f = tbcm_forces(p, s, g, DrivingPressures{}, k, v);
    CHECK(f.acc_u_m_s2 == Approx(0).margin(1e-9));
    CHECK(f.acc_l_m_s2 == Approx(0).margin(1e-9));
    CHECK(f.acc_b_m_s2 == Approx(0).margin(1e-9));
  }
}

TEST_CASE("driving pressures: contact rules and the parallel-glottis limit", "[core][phonation]") {
  const BodyCoverParameters p = straight(0.3e-3);
  const TbcmConstants k;
  TbcmGeometry g;
  g.a_u_m2 = g.a_l_m2 = g.a_m_m2 = 0;
  const DrivingPressures closed = driving_pressures(p, g, 900, 100, 5e-5, k, TbcmVariant{false});
  CHECK(closed.P_u_Pa == 0);
  CHECK(closed.P_l_Pa == 0);
  g.a_l_m2 = 1e-6;  // upper closed, lower open: the lower mass sees P_s
  const DrivingPressures up = driving_pressures(p, g, 900, 100, 5e-5, k, TbcmVariant{false});
  CHECK(up.P_l_Pa == 900);
  // Equal areas: the convergent branch, the same in both variants (§17 item 3 changes only z_d).
  g.a_u_m2 = g.a_l_m2 = g.a_m_m2 = 5e-6;
  const DrivingPressures a = driving_pressures(p, g, 900, 100, 5e-5, k, TbcmVariant{false});
  const DrivingPressures b = driving_pressures(p, g, 900, 100, 5e-5, k, TbcmVariant{true});
  CHECK(a.P_u_Pa == b.P_u_Pa);
  CHECK(a.P_l_Pa == b.P_l_Pa);
  // With a_u = a_l = a_n the whole kinetic pressure is lost by the upper mass.
  const double k_e = 2 * (5e-6 / 5e-5) * (1 - 5e-6 / 5e-5);
  CHECK(a.P_u_Pa == Approx(900 - (900 - 100) / (1 - k_e)));
}

TEST_CASE("glottal flow solves its quasi-steady law", "[core][phonation]") {
  const GlottalFlowConstants k;
  const double A_s = 3.1e-5, A_e = 5.6e-5, T_g = 3e-3;
  const double A_star = 1.0 / (1.0 / A_e + 1.0 / A_s);
  for (double A_g : {1e-7, 2e-6, 1.5e-5, 4e-5})
    for (double dpp : {-300.0, 5.0, 450.0}) {
      const double U = glottal_flow(A_g, T_g, dpp, 0.0, A_s, A_e, k);
      const double dp = 2 * dpp;
      const double kt = std::pow(1 - A_g / A_e, 2) + std::pow(A_g / A_e, 2);
      const double gamma = 12 * k.mu_Pa_s * k.viscous_length_m * k.viscous_length_m * T_g;
      const double residual = kt * k.rho_kg_m3 / (2 * A_g * A_g) * U * std::abs(U) +
                              (gamma / std::pow(A_g, 3) + k.rho_kg_m3 * k.c_m_s / A_star) * U - dp;
      INFO("A_g " << A_g << " dp " << dp);
      CHECK(std::abs(residual) <= 1e-10 * std::abs(dp));
      CHECK((U > 0) == (dp > 0));
    }
  CHECK(glottal_flow(0.0, T_g, 400, 0, A_s, A_e, k) == 0.0);
}

TEST_CASE("noise generator: published splitmix64 vector, seeded and reproducible", "[core][phonation]") {
  std::uint64_t s = 1234567;  // Vigna's splitmix64.c, seed 1234567
  CHECK(splitmix64(s) == 6457827717110365317ULL);
  CHECK(splitmix64(s) == 3203168211198807973ULL);
  CHECK(splitmix64(s) == 9817491932198370423ULL);
  NormalGenerator a(7), b(7), c(8);
  double sum = 0, sum2 = 0;
  bool differ = false, same = true;
  const int n = 200000;
  for (int j = 0; j < n; ++j) {
    const double x = a.normal();
    same = same && x == b.normal();
    differ = differ || x != c.normal();
    sum += x;
    sum2 += x * x;
  }
  CHECK(same);
  CHECK(differ);
  CHECK(sum / n == Approx(0).margin(5.0 / std::sqrt(n)));
  CHECK(sum2 / n == Approx(1).epsilon(0.02));
  // The noise is zero below the critical Reynolds number and when switched off.
  AspirationNoise on(1), off(1, AspirationNoiseConstants{}, false);
  CHECK(on.step(100e-6) == 0.0);
  CHECK(off.step(500e-6) == 0.0);
  bool nonzero = false;
  for (int j = 0; j < 10; ++j) nonzero = nonzero || on.step(500e-6) != 0.0;
  CHECK(nonzero);
}
