// The profile glottis (docs/phonation.md §16): exact per-segment integrals against quadrature of
// the piecewise-linear profile, and the TBCM closed forms for a straight profile.
#include <catch2/catch.hpp>

#include "core/phonation/tbcm_fixtures.hpp"

#include <cmath>
#include <numbers>

#include "vfbeam/core/phonation/profile_glottis.hpp"
#include "vfbeam/core/phonation/tbcm_forces.hpp"

using namespace vfbeam::phonation;

namespace {

BodyCoverParameters params(double xi02) { return vfbeam::test::straight_fold(xi02); }

/// An hourglass-like profile: closed in the middle third, open anteriorly and posteriorly.
ProfileGlottis wavy(double L, AreaRule rule) {
  std::vector<double> z, g;
  for (int k = 0; k <= 30; ++k) {
    const double s = k / 30.0;
    z.push_back(L * s);
    g.push_back(0.25e-3 * s + 0.12e-3 * std::cos(2 * std::numbers::pi * s) - 0.02e-3);
  }
  return ProfileGlottis(z, g, 3e-7, rule);
}

/// The piecewise-linear profile at z.
double interp(const ProfileGlottis& pg, double z) {
  const auto& Z = pg.z_m();
  const auto& G = pg.g_m();
  std::size_t k = 0;
  while (k + 2 < Z.size() && z > Z[k + 1]) ++k;
  const double t = (z - Z[k]) / (Z[k + 1] - Z[k]);
  return G[k] + t * (G[k + 1] - G[k]);
}

}  // namespace

TEST_CASE("profile glottis: exact integrals equal quadrature of the profile", "[core][phonation]") {
  const BodyCoverParameters p = params(0.25e-3);
  const ProfileGlottis pg = wavy(p.L_g_m, AreaRule::pointwise_minimum);
  const double L = pg.length_m(), eta = 5e6, c = 3e-7 / L;
  for (double shift : {0.2e-3, 0.05e-3, 0.0, -0.06e-3, -0.3e-3}) {
    const double x_u = pg.mean_upper_m() + shift, x_l = pg.mean_lower_m() + shift - 0.03e-3;
    const ProfileGeometry r = pg.evaluate(p, x_u, x_l, eta);
    const int n = 300000;
    double au = 0, al = 0, am = 0, cu = 0, cl = 0, su = 0, sl = 0;
    for (int j = 0; j < n; ++j) {
      const double z = (j + 0.5) * L / n;
      const double g = interp(pg, z);
      const double wu = x_u - pg.mean_upper_m() + g, wl = x_l - pg.mean_lower_m() + g + c * z;
      au += std::max(0.0, wu);
      al += std::max(0.0, wl);
      am += std::max(0.0, std::min(wu, wl));
      if (wu < 0) { cu += 1; su += wu + eta * wu * wu * wu; }
      if (wl < 0) { cl += 1; sl += wl + eta * wl * wl * wl; }
    }
    const double dz = L / n;
    INFO("shift " << shift);
    CHECK(r.geometry.a_u_m2 == Approx(2 * au * dz).epsilon(1e-6).margin(1e-14));
    CHECK(r.geometry.a_l_m2 == Approx(2 * al * dz).epsilon(1e-6).margin(1e-14));
    CHECK(r.geometry.a_m_m2 == Approx(2 * am * dz).epsilon(1e-6).margin(1e-14));
    CHECK(r.geometry.alpha_u == Approx(cu / n).margin(1e-5));
    CHECK(r.geometry.alpha_l == Approx(cl / n).margin(1e-5));
    CHECK(r.collision_u_m == Approx(su * dz / L).epsilon(1e-5).margin(1e-13));
    CHECK(r.collision_l_m == Approx(sl * dz / L).epsilon(1e-5).margin(1e-13));
  }
}

TEST_CASE("profile glottis: a straight profile gives the TBCM closed forms", "[core][phonation]") {
  const BodyCoverParameters p = params(0.3e-3);
  const ProfileGlottis pg = straight_profile(p, 21, AreaRule::minimum_of_integrals);
  const TbcmVariant mended{false};
  const TbcmConstants k;
  CHECK(pg.mean_upper_m() == Approx(tbcm_spring_rest_upper(p, k, mended)).epsilon(1e-14));
  CHECK(pg.mean_lower_m() == Approx(tbcm_spring_rest_lower(p)).epsilon(1e-12));
  for (double x_u : {0.4e-3, 0.15e-3, 0.05e-3, -0.05e-3, -0.2e-3}) {
    TbcmState s;
    s.x_u_m = x_u;
    s.x_l_m = x_u - 0.02e-3;
    const TbcmGeometry t = tbcm_geometry(p, s.x_u_m, s.x_l_m, mended);
    const ProfileGeometry r = pg.evaluate(p, s.x_u_m, s.x_l_m, k.eta_col_m2);
    double F_u = 0, F_l = 0;
    tbcm_collision_forces(p, s, t, k, mended, F_u, F_l);
    INFO("x_u " << x_u);
    CHECK(r.geometry.a_u_m2 == Approx(t.a_u_m2).epsilon(1e-12).margin(1e-20));
    CHECK(r.geometry.a_l_m2 == Approx(t.a_l_m2).epsilon(1e-12).margin(1e-20));
    CHECK(r.geometry.a_m_m2 == Approx(t.a_m_m2).epsilon(1e-12).margin(1e-20));
    CHECK(r.geometry.alpha_u == Approx(t.alpha_u).margin(1e-12));
    CHECK(r.geometry.alpha_l == Approx(t.alpha_l).margin(1e-12));
    CHECK(-3 * p.k_u_N_m * r.collision_u_m == Approx(F_u).epsilon(1e-10).margin(1e-16));
    CHECK(-3 * p.k_l_N_m * r.collision_l_m == Approx(F_l).epsilon(1e-10).margin(1e-16));
  }
}

TEST_CASE("profile glottis: an hourglass at rest has two open regions", "[core][phonation]") {
  const BodyCoverParameters p = params(0.25e-3);
  const ProfileGlottis pg = wavy(p.L_g_m, AreaRule::pointwise_minimum);
  const ProfileGeometry r = pg.evaluate(p, pg.mean_upper_m(), pg.mean_lower_m(), 5e6);
  // Contact in the middle, open at both ends: some contact, positive open area.
  CHECK(r.geometry.alpha_u > 0.05);
  CHECK(r.geometry.alpha_u < 0.9);
  CHECK(r.geometry.a_m_m2 > 0);
  int regions = 0;
  bool open = false;
  for (double g : pg.g_m()) {
    if (g > 0 && !open) ++regions;
    open = g > 0;
  }
  CHECK(regions == 2);
}

/// A profile closed (g = 0, flat segments) on the anterior 40 %, then opening.
ProfileGlottis flat_then_open(double L, AreaRule rule) {
  std::vector<double> z, g;
  for (int k = 0; k <= 25; ++k) {
    const double s = k / 25.0;
    z.push_back(L * s);
    g.push_back(std::max(0.0, 0.5e-3 * (s - 0.4)));
  }
  return ProfileGlottis(z, g, 3e-7, rule);
}

TEST_CASE("profile glottis: the shift tables reproduce the exact sweep", "[core][phonation]") {
  const BodyCoverParameters p = params(0.25e-3);
  for (AreaRule rule : {AreaRule::pointwise_minimum, AreaRule::minimum_of_integrals})
  for (const ProfileGlottis& pg : {wavy(p.L_g_m, rule), flat_then_open(p.L_g_m, rule)}) {
    double worst = 0;
    for (int j = 0; j <= 4000; ++j) {
      // shifts from −0.6 mm to +0.6 mm, the lower mass sometimes crossing the upper one
      const double s = -0.6e-3 + 1.2e-3 * j / 4000.0;
      const double x_u = pg.mean_upper_m() + s;
      const double x_l = pg.mean_lower_m() + s + (j % 3 == 0 ? 1e-7 : -0.02e-3);
      const ProfileGeometry a = pg.evaluate(p, x_u, x_l, 5e6), b = pg.evaluate_exact(p, x_u, x_l, 5e6);
      auto d = [&](double u, double v, double scale) { worst = std::max(worst, std::abs(u - v) / scale); };
      d(a.geometry.a_u_m2, b.geometry.a_u_m2, 1e-5);
      d(a.geometry.a_l_m2, b.geometry.a_l_m2, 1e-5);
      d(a.geometry.a_m_m2, b.geometry.a_m_m2, 1e-5);
      d(a.geometry.alpha_u, b.geometry.alpha_u, 1.0);
      d(a.geometry.alpha_l, b.geometry.alpha_l, 1.0);
      d(a.collision_u_m, b.collision_u_m, 1e-4);
      d(a.collision_l_m, b.collision_l_m, 1e-4);
    }
    // Relative to the quantities' scales (10 mm², 1, 0.1 mm): rounding only.
    CHECK(worst < 1e-10);
    // Just inside a flat segment's contact: the tables see the jump at s = −g.
    const ProfileGeometry a = pg.evaluate(p, pg.mean_upper_m() - 1e-9, pg.mean_lower_m() + 1e-3, 5e6);
    const ProfileGeometry b = pg.evaluate_exact(p, pg.mean_upper_m() - 1e-9, pg.mean_lower_m() + 1e-3, 5e6);
    CHECK(a.geometry.alpha_u == Approx(b.geometry.alpha_u).margin(1e-12));
  }
}
