// The body-cover rules (docs/posture.md §10) against the golden values of its §12.5: the
// posture integrated 1 s from rest by the original fixed-step scheme at 8820 Hz (Alzamendi2020).
#include <catch2/catch.hpp>

#include "vfbeam/core/phonation/body_cover_parameters.hpp"
#include "vfbeam/solvers/posture/posture_fixed_step.hpp"

using namespace vfbeam;
using namespace vfbeam::phonation;

namespace {
// The golden values are printed to 11 digits; the posture transient matched its reference to 10.
constexpr double kGoldenTolerance = 1e-8;

BodyCoverParameters after_one_second(const Activations& a) {
  const PostureModel model(posture_parameter_set("Alzamendi2020"));
  const auto r = simulate_fixed_step(model, a, 8820.0, 1.0);
  return body_cover_parameters(model, r.state, a.ta);
}
}  // namespace

TEST_CASE("body-cover parameters at rest match posture-model §12.5", "[core][phonation]") {
  const BodyCoverParameters p = after_one_second(Activations{});
  CHECK(p.strain == Approx(-6.2678337310e-02).epsilon(kGoldenTolerance));
  CHECK(p.L_g_m == Approx(1.4997146603e-02).epsilon(kGoldenTolerance));
  CHECK(p.T_g_m == Approx(3.1583690569e-03).epsilon(kGoldenTolerance));
  CHECK(p.T_l_m == Approx(1.0527896856e-03).epsilon(kGoldenTolerance));
  CHECK(p.T_u_m == Approx(2.1055793713e-03).epsilon(kGoldenTolerance));
  CHECK(p.k_l_N_m == Approx(4.3365807246e+01).epsilon(kGoldenTolerance));
  CHECK(p.k_u_N_m == Approx(8.6731614491e+01).epsilon(kGoldenTolerance));
  CHECK(p.k_c_N_m == Approx(2.2490076976).epsilon(kGoldenTolerance));
  CHECK(p.m_l_kg == Approx(4.9886545873e-05).epsilon(kGoldenTolerance));
  CHECK(p.m_u_kg == Approx(9.9773091747e-05).epsilon(kGoldenTolerance));
  CHECK(p.k_b_N_m == Approx(1.1606479426e+02).epsilon(kGoldenTolerance));
  CHECK(p.m_b_kg == Approx(4.9886545873e-05).epsilon(kGoldenTolerance));
  CHECK(p.xi01_m == Approx(4.1044249699e-03).epsilon(kGoldenTolerance));
  CHECK(p.xi02_m == Approx(4.1041091330e-03).epsilon(kGoldenTolerance));
  CHECK(p.sigma_body_Pa == Approx(28475.148).epsilon(1e-7));
  CHECK(p.sigma_cover_Pa == Approx(19120.871).epsilon(1e-7));
}

TEST_CASE("body-cover parameters with TA only match posture-model §12.5", "[core][phonation]") {
  Activations a;
  a.ta = 0.5;
  const BodyCoverParameters p = after_one_second(a);
  CHECK(p.strain == Approx(-3.3539553321e-01).epsilon(kGoldenTolerance));
  CHECK(p.L_g_m == Approx(1.0633671469e-02).epsilon(kGoldenTolerance));
  CHECK(p.T_g_m == Approx(4.1001330479e-03).epsilon(kGoldenTolerance));
  CHECK(p.T_l_m == Approx(2.0500665239e-03).epsilon(kGoldenTolerance));
  CHECK(p.k_l_N_m == Approx(5.0072286540).epsilon(kGoldenTolerance));
  CHECK(p.k_u_N_m == Approx(5.0072286540).epsilon(kGoldenTolerance));
  CHECK(p.k_c_N_m == Approx(1.7192198889).epsilon(kGoldenTolerance));
  CHECK(p.m_l_kg == Approx(7.2905613183e-05).epsilon(kGoldenTolerance));
  CHECK(p.k_b_N_m == Approx(8.1340296819e+02).epsilon(kGoldenTolerance));
  CHECK(p.m_b_kg == Approx(1.4581122637e-04).epsilon(kGoldenTolerance));
  CHECK(p.xi01_m == Approx(2.8028167497e-03).epsilon(kGoldenTolerance));
  CHECK(p.sigma_cover_Pa == Approx(153.58482).epsilon(1e-6));
}

TEST_CASE("body-cover parameters of the pressed case match posture-model §12.5", "[core][phonation]") {
  const BodyCoverParameters p = after_one_second(Activations{0.7, 0.7, 0.0, 0.5, 0.5});
  CHECK(p.strain == Approx(4.4445288186e-02).epsilon(kGoldenTolerance));
  CHECK(p.L_g_m == Approx(1.6711124611e-02).epsilon(kGoldenTolerance));
  CHECK(p.k_u_N_m == Approx(1.7484721731e+02).epsilon(kGoldenTolerance));
  CHECK(p.k_c_N_m == Approx(5.2766583956).epsilon(kGoldenTolerance));
  CHECK(p.k_b_N_m == Approx(7.2808288884e+02).epsilon(kGoldenTolerance));
  CHECK(p.m_b_kg == Approx(1.4971469458e-04).epsilon(kGoldenTolerance));
  CHECK(p.xi01_m == Approx(-1.4365508647e-04).epsilon(kGoldenTolerance));
  CHECK(p.xi02_m == Approx(-1.4394478585e-04).epsilon(kGoldenTolerance));
  CHECK(p.sigma_body_Pa == Approx(139267.10).epsilon(1e-7));
}

TEST_CASE("the TBCM PGO: the trapezoid with the TBCM repository's wall, clamped", "[core][phonation]") {
  PostureOutputs o;
  o.xi02 = 0.4e-3;
  o.psi02 = 0.5e-3;
  o.xi_a = -0.2e-3;
  // (ξ02 + 3.2 mm + ξ_a)·(ψ02 + 2.5 mm)
  CHECK(tbcm_pgo_area(o) == Approx((0.4e-3 + 3.0e-3) * 3.0e-3).epsilon(1e-14));
  o.xi_a = -4e-3;  // the wall half-width clamps at 0
  CHECK(tbcm_pgo_area(o) == Approx(0.4e-3 * 3.0e-3).epsilon(1e-14));
  o.psi02 = -3e-3;  // the vocal process behind the wall: no opening
  CHECK(tbcm_pgo_area(o) == 0.0);
}
