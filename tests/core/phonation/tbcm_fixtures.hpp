#pragma once
// Body-cover parameters of a typical fold (case A's magnitudes) with a straight triangular
// glottis of vocal-process half-width xi02, for the geometry and force tests.
#include <cmath>

#include "vfbeam/core/phonation/body_cover_parameters.hpp"

namespace vfbeam::test {

inline phonation::BodyCoverParameters straight_fold(double xi02) {
  phonation::BodyCoverParameters p;
  p.L_g_m = 14e-3;
  p.T_g_m = 3e-3;
  p.T_u_m = 1.8e-3;
  p.T_l_m = 1.2e-3;
  p.xi02_m = xi02;
  p.xi01_m = xi02 + p.T_g_m * std::tan(1e-4);
  p.k_u_N_m = 50;
  p.k_l_N_m = 40;
  p.k_c_N_m = 3;
  p.k_b_N_m = 300;
  p.m_u_kg = 9e-5;
  p.m_l_kg = 6e-5;
  p.m_b_kg = 1e-4;
  return p;
}

}  // namespace vfbeam::test
