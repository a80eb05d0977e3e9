#include <catch2/catch.hpp>
#include <cmath>

#include "vfbeam/core/invalid_input.hpp"
#include "vfbeam/core/section.hpp"

using namespace vfbeam;

TEST_CASE("mu_c equals the neutral-axis form for several strains", "[core]") {
  const BeamParameters p;
  for (double eps : {-0.45, -0.2, -0.06, 0.0, 0.1, 0.3}) {
    for (double a : {0.0, 0.6}) {
      const SectionProperties s = compute_section(p, {eps, 0.1, a});
      // Independent: neutral axis and parallel-axis theorem from the raw layer data.
      const double b = p.b_m;
      const double d[3] = {p.layers[0].area_m2 / b, p.layers[1].area_m2 / b, p.layers[2].area_m2 / b};
      const double r[3] = {d[2] + d[1] + d[0] / 2, d[2] + d[1] / 2, d[2] / 2};
      double EA = 0, EAr = 0;
      double E[3];
      for (int i = 0; i < 3; ++i) {
        E[i] = p.layers[i].law.m_Pa * p.layers[i].law.n * std::exp(std::abs(p.layers[i].law.n * eps));
        EA += E[i] * p.layers[i].area_m2;
        EAr += E[i] * p.layers[i].area_m2 * r[i];
      }
      const double rn = EAr / EA;
      double mu = 0;
      for (int i = 0; i < 3; ++i)
        mu += E[i] * (b * d[i] * d[i] * d[i] / 12 + p.layers[i].area_m2 * (r[i] - rn) * (r[i] - rn));
      mu *= (1 + eps);
      CHECK(s.mu_c_N_m2 == Approx(mu).epsilon(1e-12));
      CHECK(bending_stiffness_neutral_axis(p, s, eps) == Approx(mu).epsilon(1e-12));
    }
  }
}

TEST_CASE("nominal moment splits into the induced moments M_ta + M_muc", "[core]") {
  const BeamParameters p;
  for (double eps : {-0.35, -0.07, 0.15}) {
    const SectionProperties s = compute_section(p, {eps, 0.05, 0.4});
    CHECK(-s.Mc0_N_m == Approx(s.M_ta_N_m + s.M_muc_N_m).epsilon(1e-12));
    CHECK(s.length_m == Approx((1 + eps) * p.L0_m));
    CHECK(s.M_r_N_m == Approx(p.K_r_N_m_per_rad * (p.theta0_rad - 0.05)));
    // Compression: the passive TA stress is negative, so the TA force lies below its active
    // part a_ta σ_a,max A_ta; and M̃_ta has the opposite sign of the TA force (the TA layer lies
    // on the lateral side of the neutral axis; the sign convention of eq. TildeMta).
    if (eps < 0) CHECK(s.force0_N[2] < 0.4 * 105e3 * p.layers[2].area_m2);
    CHECK(s.force0_N[2] != 0.0);
    CHECK((s.M_ta_N_m > 0) == (s.force0_N[2] < 0));
  }
}

TEST_CASE("load and parameter validation name the parameter", "[core]") {
  BeamLoad bad{-1.0, 0.1, 0.2};
  REQUIRE_THROWS_AS(bad.validate(), InvalidInput);
  REQUIRE_THROWS_WITH((BeamLoad{0.0, 0.1, 1.5}).validate(), Catch::Contains("a_ta"));
  REQUIRE_THROWS_WITH((BeamLoad{NAN, 0.1, 0.5}).validate(), Catch::Contains("strain"));
  BeamParameters p;
  p.layer(Layer::lig).area_m2 = -1.0;
  REQUIRE_THROWS_WITH(p.validate(), Catch::Contains("layers.lig.area_m2"));
  BeamParameters q;
  q.layer(Layer::ta).law.m_Pa = 0.0;
  REQUIRE_THROWS_WITH(q.validate(), Catch::Contains("layers.ta.m_Pa"));
  REQUIRE_NOTHROW(BeamParameters{}.validate());
}

TEST_CASE("section load derivatives match central differences of compute_section", "[core]") {
  const BeamParameters p;
  // Away from ε̄ = 0, where E_i(ε̄) has a kink.
  for (double eps : {-0.4, -0.12, -0.02, 0.03, 0.25}) {
    for (double a : {0.0, 0.7}) {
      const BeamLoad load{eps, 0.08, a};
      const SectionProperties s = compute_section(p, load);
      const SectionLoadDerivatives d = section_load_derivatives(p, load, s);
      const double h = 1e-6;
      BeamLoad lp = load, lm = load;
      lp.strain += h;
      lm.strain -= h;
      const SectionProperties sp = compute_section(p, lp), sm = compute_section(p, lm);
      INFO("strain " << eps << " a_ta " << a);
      CHECK(d.dL_dstrain_m == Approx((sp.length_m - sm.length_m) / (2 * h)).epsilon(1e-8));
      CHECK(d.dmu_dstrain_N_m2 == Approx((sp.mu_c_N_m2 - sm.mu_c_N_m2) / (2 * h)).epsilon(1e-7));
      CHECK(d.dMc0_dstrain_N_m == Approx((sp.Mc0_N_m - sm.Mc0_N_m) / (2 * h)).epsilon(1e-7));
      CHECK(d.dS_dstrain_N == Approx((sp.shear_stiffness_N - sm.shear_stiffness_N) / (2 * h)).epsilon(1e-7));
      lp = load;
      lm = load;
      lp.a_ta += 1e-3;
      lm.a_ta -= 1e-3;  // M_c,0 is affine in a_ta
      CHECK(d.dMc0_da_ta_N_m ==
            Approx((compute_section(p, lp).Mc0_N_m - compute_section(p, lm).Mc0_N_m) / 2e-3).epsilon(1e-9));
      lp = load;
      lp.theta_g_rad += 0.01;
      CHECK(d.dMr_dtheta_N_m_per_rad == Approx((compute_section(p, lp).M_r_N_m - s.M_r_N_m) / 0.01).epsilon(1e-9));
    }
  }
}
