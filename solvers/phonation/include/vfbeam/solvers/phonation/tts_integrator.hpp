#pragma once
/// \file tts_integrator.hpp
/// The reference's explicit truncated Taylor series step (docs/phonation.md §6):
/// x ← x + Ts·v + ½Ts²·a, v ← v + Ts·a, with a from the forces at the old state. First order in
/// velocity, no sub-stepping; contact switches inside a step are seen at the next step.
#include "vfbeam/core/phonation/tbcm_forces.hpp"

namespace vfbeam::phonation {

inline void tts_step(TbcmState& s, const TbcmForces& f, double Ts_s) {
  const double h2 = 0.5 * Ts_s * Ts_s;
  s.x_u_m += Ts_s * s.v_u_m_s + h2 * f.acc_u_m_s2;
  s.x_l_m += Ts_s * s.v_l_m_s + h2 * f.acc_l_m_s2;
  s.x_b_m += Ts_s * s.v_b_m_s + h2 * f.acc_b_m_s2;
  s.v_u_m_s += Ts_s * f.acc_u_m_s2;
  s.v_l_m_s += Ts_s * f.acc_l_m_s2;
  s.v_b_m_s += Ts_s * f.acc_b_m_s2;
}

}  // namespace vfbeam::phonation
