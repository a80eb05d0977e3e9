#include "vfbeam/solvers/phonation/phonation_step.hpp"

#include "vfbeam/solvers/phonation/tts_integrator.hpp"

namespace vfbeam::phonation {

PhonationSystem::PhonationSystem(const TractAreaFunction& vocal_tract, const TractAreaFunction& subglottal,
                                 TbcmVariant variant, bool noise, std::uint64_t seed, const PhonationStepConstants& k)
    : vt_(vocal_tract, k.acoustics),
      sub_(subglottal, k.acoustics),
      variant_(variant),
      k_(k),
      noise_enabled_(noise),
      seed_(seed),
      noise_(seed, k.noise, noise) {}

void PhonationSystem::init(const BodyCoverParameters& p) {
  state_ = TbcmState{};
  state_.x_u_m = profile_ ? profile_->mean_upper_m() : p.xi02_m / 2.0;
  state_.x_l_m = profile_ ? profile_->mean_lower_m() : p.xi01_m / 2.0;
  state_.x_b_m = k_.fold.x_b0_m;
  vt_.reset();
  sub_.reset();
  noise_ = AspirationNoise(seed_, k_.noise, noise_enabled_);
}

PhonationSample PhonationSystem::step(const BodyCoverParameters& p, double P_L) {
  PhonationSample out;
  const double Ts = 1.0 / k_.acoustics.fs_hz;
  const double A_e = vt_.first_area_m2(), A_s = sub_.first_area_m2();
  // 3. The incident waves of the previous step.
  out.P_s_plus_Pa = sub_.incident_wave();
  out.P_e_minus_Pa = vt_.incident_wave();
  // 4. Advance the folds with the total pressures of the previous step.
  const double P_s = sub_.glottal_pressure(), P_e = vt_.glottal_pressure();
  TbcmGeometry g;
  double C_u = 0, C_l = 0;  // profile collision integrals after the step
  if (profile_) {
    const ProfileGeometry pg0 = profile_->evaluate(p, state_.x_u_m, state_.x_l_m, k_.fold.eta_col_m2);
    const DrivingPressures d = driving_pressures(p, pg0.geometry, P_s, P_e, A_e, k_.fold, variant_);
    const double h_u = k_.fold.collision_factor * p.k_u_N_m, h_l = k_.fold.collision_factor * p.k_l_N_m;
    tts_step(state_,
             tbcm_forces(p, state_, pg0.geometry, d, k_.fold, profile_->mean_upper_m(), profile_->mean_lower_m(),
                         -h_u * pg0.collision_u_m, -h_l * pg0.collision_l_m),
             Ts);
    const ProfileGeometry pg = profile_->evaluate(p, state_.x_u_m, state_.x_l_m, k_.fold.eta_col_m2);
    g = pg.geometry;
    C_u = -h_u * pg.collision_u_m;
    C_l = -h_l * pg.collision_l_m;
  } else {
    const TbcmGeometry g0 = tbcm_geometry(p, state_.x_u_m, state_.x_l_m, variant_);
    const DrivingPressures d = driving_pressures(p, g0, P_s, P_e, A_e, k_.fold, variant_);
    tts_step(state_, tbcm_forces(p, state_, g0, d, k_.fold, variant_), Ts);
    // 5. Areas at the new positions.
    g = tbcm_geometry(p, state_.x_u_m, state_.x_l_m, variant_);
    if (g.contact_area_m2 > 0.0) tbcm_collision_forces(p, state_, g, k_.fold, variant_, C_u, C_l);
  }
  // 5. The PGO from the posture.
  out.a_m_m2 = g.a_m_m2;
  out.a_pgo_m2 = p.pgo_area_m2;
  out.a_g_m2 = g.a_m_m2 + p.pgo_area_m2;
  // 6.–7. Flow and aspiration noise.
  out.U_g_m3s = glottal_flow(out.a_g_m2, p.T_g_m, out.P_s_plus_Pa, out.P_e_minus_Pa, A_s, A_e, k_.flow);
  out.U_t_m3s = out.U_g_m3s + noise_.step(out.U_g_m3s);
  // 8. The tracts, subglottal first.
  sub_.step(out.U_t_m3s, P_L);
  vt_.step(out.U_t_m3s);
  // 9. Record.
  out.P_sub_Pa = sub_.glottal_pressure();
  out.P_sup_Pa = vt_.glottal_pressure();
  out.P_out_Pa = vt_.radiated_pressure();
  out.radiated_power_W = vt_.radiated_power_W();
  out.state = state_;
  out.alpha_u = g.alpha_u;
  out.alpha_l = g.alpha_l;
  if (g.contact_area_m2 > 0.0) out.contact_pressure_Pa = (C_u + C_l) / g.contact_area_m2;
  return out;
}

}  // namespace vfbeam::phonation
