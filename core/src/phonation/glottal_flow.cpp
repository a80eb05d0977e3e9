#include "vfbeam/core/phonation/glottal_flow.hpp"

#include <cmath>

namespace vfbeam::phonation {

double glottal_flow(double A_g, double T_g, double P_s_plus, double P_e_minus, double A_s, double A_e,
                    const GlottalFlowConstants& k) {
  if (!(A_g > 0.0)) return 0.0;
  const double A_star = 1.0 / (1.0 / A_e + 1.0 / A_s);
  const double ratio = A_g / A_e;
  const double k_t = (1.0 - ratio) * (1.0 - ratio) + ratio * ratio;
  const double dp = 2.0 * P_s_plus - 2.0 * P_e_minus;
  const double gamma = 12.0 * k.mu_Pa_s * k.viscous_length_m * k.viscous_length_m * T_g;
  const double A3 = A_g * A_g * A_g;
  const double B = k.rho_kg_m3 * k.c_m_s * A3 / A_star + gamma;
  return 2.0 * A3 * dp / (B + std::sqrt(B * B + 2.0 * k_t * k.rho_kg_m3 * A3 * A_g * std::abs(dp)));
}

}  // namespace vfbeam::phonation
