#include "vfbeam/core/phonation/tbcm_geometry.hpp"

#include <algorithm>

namespace vfbeam::phonation {

double tbcm_delta_upper(const BodyCoverParameters& p) { return std::max(0.0, p.xi02_m); }
double tbcm_delta_lower(const BodyCoverParameters& p) { return std::max(p.xi01_m - p.xi02_m, p.xi01_m); }

double tbcm_contact_fraction(double x, double opening) {
  if (opening == 0.0) return x <= 0.0 ? 1.0 : 0.0;
  return std::clamp(-(x - opening / 2.0) / opening, 0.0, 1.0);
}

namespace {
/// 2∫ max(0, w) dz of the linear profile with contact fraction α (§3) [m²].
double open_area(double x, double delta, double alpha, double L) {
  return 2.0 * std::max(0.0, (1.0 - alpha) * L * (x - delta / 2.0 + (1.0 + alpha) * delta / 2.0));
}
}  // namespace

TbcmGeometry tbcm_geometry(const BodyCoverParameters& p, double x_u, double x_l, const TbcmVariant& v) {
  TbcmGeometry g;
  g.delta_u_m = tbcm_delta_upper(p);
  g.delta_l_m = tbcm_delta_lower(p);
  const double opening_l = v.reference_compatible ? std::max(0.0, p.xi01_m) : g.delta_l_m;
  g.alpha_u = tbcm_contact_fraction(x_u, g.delta_u_m);
  g.alpha_l = tbcm_contact_fraction(x_l, opening_l);
  g.a_u_m2 = open_area(x_u, g.delta_u_m, g.alpha_u, p.L_g_m);
  g.a_l_m2 = open_area(x_l, g.delta_l_m, g.alpha_l, p.L_g_m);
  g.a_m_m2 = std::max(0.0, std::min(g.a_u_m2, g.a_l_m2));
  g.contact_area_m2 = p.L_g_m * (p.T_u_m * g.alpha_u + p.T_l_m * g.alpha_l);
  return g;
}

}  // namespace vfbeam::phonation
