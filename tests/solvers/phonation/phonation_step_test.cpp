// The sample loop with the profile glottis (docs/phonation.md §16): a straight profile reproduces
// the triangular model, a bowed one never closes, and the glottal flow is continuous.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "vfbeam/solvers/phonation/phonation_step.hpp"

using namespace vfbeam::phonation;

namespace {

/// Case A's parameters at the end of the reference run (docs/phonation.md §4 table, full digits
/// from the reference trace's last row).
BodyCoverParameters case_a() {
  BodyCoverParameters p;
  p.L_g_m = 0.0144078928255;
  p.T_g_m = 0.00325947138919;
  p.T_u_m = 0.00190135831036;
  p.T_l_m = 0.00135811307883;
  p.xi02_m = 0.000213562141162;
  p.xi01_m = p.xi02_m + p.T_g_m * std::tan(1e-4);
  p.k_u_N_m = 52.8523397063;
  p.k_l_N_m = 37.7516712188;
  p.k_c_N_m = 3.22667782925;
  p.k_b_N_m = 369.465831964;
  p.m_u_kg = 8.72065759777e-05;
  p.m_l_kg = 6.22904114126e-05;
  p.m_b_kg = 9.96646582602e-05;
  p.pgo_area_m2 = 1.48774540689e-06;
  return p;
}

std::vector<PhonationSample> run(const BodyCoverParameters& p, const std::optional<ProfileGlottis>& profile, int n) {
  PhonationSystem sys(vowel_tract("A"), subglottal_tract(), TbcmVariant{false}, false, 1);
  if (profile) sys.set_profile(*profile);
  sys.init(p);
  std::vector<PhonationSample> out;
  for (int k = 1; k <= n; ++k) {
    const double P_L = k < 1764 ? 800 * std::sin(std::numbers::pi * k / (2.0 * 1764)) : 800.0;
    out.push_back(sys.step(p, P_L));
  }
  return out;
}

double rel(const std::vector<PhonationSample>& a, const std::vector<PhonationSample>& b, double PhonationSample::*f) {
  double d = 0, m = 0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    d = std::max(d, std::abs(a[k].*f - b[k].*f));
    m = std::max(m, std::abs(a[k].*f));
  }
  return d / m;
}

}  // namespace

TEST_CASE("a straight profile reproduces the triangular model, and the pointwise minimum changes little", "[solvers][phonation]") {
  const BodyCoverParameters p = case_a();
  const int n = 13230;  // 0.3 s
  const auto tri = run(p, std::nullopt, n);
  const auto same = run(p, straight_profile(p, 21, AreaRule::minimum_of_integrals), n);
  for (auto f : {&PhonationSample::a_m_m2, &PhonationSample::U_g_m3s, &PhonationSample::P_out_Pa, &PhonationSample::P_sub_Pa})
    CHECK(rel(tri, same, f) < 1e-8);
  // With the pointwise minimum (the beam model's rule) the area differs only while the two
  // profiles cross (x_u ≈ x_l along the fold): a small, reported difference.
  const auto pw = run(p, straight_profile(p, 21, AreaRule::pointwise_minimum), n);
  const double da = rel(tri, pw, &PhonationSample::a_m_m2), du = rel(tri, pw, &PhonationSample::U_g_m3s);
  std::printf("straight profile, pointwise-minimum area vs the TBCM's min of integrals over 0.3 s: "
              "a_m %.3e, U_g %.3e (max|d|/max)\n", da, du);
  CHECK(da > 0);
  CHECK(da < 0.2);
}

TEST_CASE("a bowed rest glottis never closes and leaks more", "[solvers][phonation]") {
  const BodyCoverParameters p = case_a();
  std::vector<double> z, g;
  for (int k = 0; k <= 40; ++k) {
    const double s = k / 40.0;
    z.push_back(p.L_g_m * s);
    g.push_back(p.xi02_m * s + 0.4e-3 * std::sin(std::numbers::pi * s));  // a 0.4 mm mid-membranous bow
  }
  const int n = 13230;
  const auto bowed = run(p, ProfileGlottis(z, g, p.xi01_m - p.xi02_m), n);
  const auto straight = run(p, straight_profile(p, 21), n);
  double min_am = 1, mean_b = 0, mean_s = 0;
  for (int k = n - 4410; k < n; ++k) {
    min_am = std::min(min_am, bowed[static_cast<std::size_t>(k)].a_m_m2);
    mean_b += bowed[static_cast<std::size_t>(k)].U_g_m3s / 4410;
    mean_s += straight[static_cast<std::size_t>(k)].U_g_m3s / 4410;
  }
  CHECK(min_am > 0);
  CHECK(mean_b > mean_s);
}

TEST_CASE("the glottal flow is continuous: what leaves the trachea enters the vocal tract", "[solvers][phonation]") {
  const BodyCoverParameters p = case_a();
  PhonationSystem sys(vowel_tract("A"), subglottal_tract(), TbcmVariant{false}, false, 1);
  sys.init(p);
  const double rho_c = 1.146 * 350.0;
  for (int k = 1; k <= 4000; ++k) {
    const double b_sub = sys.subglottal().incident_wave(), b_vt = sys.vocal_tract().incident_wave();
    const PhonationSample s = sys.step(p, 800.0);
    // Volume velocity injected into the first section of each tract, (A/ρc)(wave up − wave
    // down), with the incident wave attenuated by the section's wall loss as the reference
    // injects it (docs/phonation.md §7: A_att(1)·B(1) rather than B(1)).
    const double a_sub = sys.subglottal().line().attenuation(0), a_vt = sys.vocal_tract().line().attenuation(0);
    const double U_sub = sys.subglottal().first_area_m2() / rho_c * (a_sub * b_sub - sys.subglottal().line().out[0]);
    const double U_vt = sys.vocal_tract().first_area_m2() / rho_c * (sys.vocal_tract().line().out[0] - a_vt * b_vt);
    CHECK(U_sub == Approx(s.U_t_m3s).margin(1e-15));
    CHECK(U_vt == Approx(s.U_t_m3s).margin(1e-15));
  }
}

TEST_CASE("a posterior-opening rest glottis is in contact longer and leaks less than the straight one", "[solvers][phonation]") {
  // The same vocal-process gap ξ02, but the anterior half closed at rest: half the rest area.
  const BodyCoverParameters p = case_a();
  std::vector<double> z, g;
  for (int k = 0; k <= 40; ++k) {
    const double s = k / 40.0;
    z.push_back(p.L_g_m * s);
    g.push_back(std::max(0.0, 2.0 * p.xi02_m * (s - 0.5)));
  }
  const ProfileGlottis posterior(z, g, p.xi01_m - p.xi02_m);
  // At rest the anterior half touches (pressed by 1 nm: α = 1/2 to within 1 nm/(2ξ02)) and the
  // open area is half the straight one's.
  const ProfileGeometry pressed = posterior.evaluate(p, posterior.mean_upper_m() - 1e-9, posterior.mean_lower_m(), 5e6);
  CHECK(pressed.geometry.alpha_u == Approx(0.5).margin(1e-5));
  const ProfileGeometry rest = posterior.evaluate(p, posterior.mean_upper_m(), posterior.mean_lower_m(), 5e6);
  CHECK(rest.geometry.a_u_m2 == Approx(0.5 * p.xi02_m * p.L_g_m).epsilon(1e-12));
  const int n = 13230;
  const auto po = run(p, posterior, n), straight = run(p, straight_profile(p, 21), n);
  double alpha_po = 0, alpha_s = 0, mean_po = 0, mean_s = 0;
  for (int k = n - 4410; k < n; ++k) {
    const auto i = static_cast<std::size_t>(k);
    alpha_po += po[i].alpha_u / 4410;
    alpha_s += straight[i].alpha_u / 4410;
    mean_po += po[i].U_g_m3s / 4410;
    mean_s += straight[i].U_g_m3s / 4410;
  }
  std::printf("posterior-opening vs straight rest glottis: mean contact fraction %.3f vs %.3f, mean flow %.1f vs %.1f ml/s\n",
              alpha_po, alpha_s, mean_po * 1e6, mean_s * 1e6);
  CHECK(alpha_po > alpha_s);
  CHECK(mean_po < mean_s);
}
