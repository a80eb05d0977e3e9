#include "vfbeam/core/phonation/driving_pressures.hpp"

#include <algorithm>
#include <cmath>

namespace vfbeam::phonation {

DrivingPressures driving_pressures(const BodyCoverParameters& p, const TbcmGeometry& g, double P_s, double P_e,
                                   double A_e, const TbcmConstants& k, const TbcmVariant& v) {
  constexpr double P_h = 0.0;  // hydrostatic pressure during contact (never passed, §5.5)
  const double T_u = p.T_u_m, T_l = p.T_l_m, T = T_u + T_l;
  const double a_u = g.a_u_m2, a_l = g.a_l_m2;
  DrivingPressures d;
  if (g.a_m_m2 <= 0.0) {
    // (a) Closed: the contact rules.
    if (a_u <= 0.0 && a_l <= 0.0) {
      d.P_u_Pa = d.P_l_Pa = P_h;
    } else if (a_u <= 0.0) {
      // Upper closed, lower open: the contact height z_c from the lower end.
      const double z_c = std::abs(a_l) / (std::abs(a_u) + std::abs(a_l)) * T;
      if (z_c < T_l) {
        d.P_l_Pa = (z_c * P_s + (T_l - z_c) * P_h) / T_l;
        d.P_u_Pa = P_h;
      } else {
        d.P_l_Pa = P_s;
        d.P_u_Pa = ((z_c - T_l) * P_s + (T - z_c) * P_h) / T_u;
      }
    } else {
      // Lower closed, upper open: the upper portion sees the supraglottal pressure.
      d.P_u_Pa = d.P_l_Pa = P_e;
    }
    return d;
  }
  // (b) Open: Titze (2002), appendix.
  const double a_d = std::max(0.0, std::min(k.separation_ratio * a_l, a_u));
  const double a_n = a_l + T_l * (a_u - a_l) / T;
  double z_d;
  if (a_u == a_l)
    z_d = v.reference_compatible ? 0.0 : T;
  else
    z_d = std::min(T, std::max(0.0, (a_d - a_l) * T / (a_u - a_l)));
  const double k_e = 2.0 * (a_d / A_e) * (1.0 - a_d / A_e);
  const double P_kd = (P_s - P_e) / (1.0 - k_e);
  if (a_l >= a_u) {
    d.P_l_Pa = P_s - P_kd * (a_u * a_u) / (a_l * a_n);
    d.P_u_Pa = P_s - P_kd * a_u / a_n;
  } else if (z_d > T_l) {
    d.P_l_Pa = P_s - P_kd * (a_d * a_d) / (a_l * a_n);
    d.P_u_Pa = P_s - (P_kd / T_u) * (T - z_d + (a_d / a_n) * (z_d - T_l));
  } else {
    d.P_l_Pa = P_s - (P_kd / T_l) * (T_l - z_d + (a_d / a_l) * z_d);
    d.P_u_Pa = P_s - P_kd;
  }
  return d;
}

}  // namespace vfbeam::phonation
