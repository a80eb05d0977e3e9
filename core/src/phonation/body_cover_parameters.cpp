#include "vfbeam/core/phonation/body_cover_parameters.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "vfbeam/core/invalid_input.hpp"

namespace vfbeam::phonation {

double tbcm_pgo_area(const PostureOutputs& o, const PgoWall& wall) {
  const double wall_half_width = std::max(0.0, wall.xi_m + o.xi_a);
  return std::max(0.0, (o.xi02 + wall_half_width) * (o.psi02 - wall.psi_m));
}

BodyCoverParameters body_cover_parameters(const PostureModel& model, const PostureState& y, double a_ta,
                                          const BodyCoverDimensions& d, const PgoWall& wall) {
  require_in_closed("a_ta", a_ta, 0.0, 1.0);
  const PostureOutputs o = model.outputs(PostureModel::joints_of(y));
  const double sigma_mus = y[PostureStateIndex::sigma_y + static_cast<int>(Tissue::ta)];
  const double sigma_lig = y[PostureStateIndex::sigma_y + static_cast<int>(Tissue::lig)];
  const double sigma_muc = y[PostureStateIndex::sigma_y + static_cast<int>(Tissue::muc)];
  constexpr double G_c = 300.0, G_b = 600.0, rho = 1040.0;  // [Pa], [Pa], [kg/m³]
  const double pi2 = std::numbers::pi * std::numbers::pi;
  const double eps = o.strain;

  BodyCoverParameters p;
  p.strain = eps;
  p.L_g_m = d.length_m * (1.0 + eps);
  p.T_g_m = d.thickness_m / (1.0 + 0.8 * eps);
  const double Z = (1.0 + a_ta) * p.T_g_m / 3.0;
  p.T_l_m = Z;
  p.T_u_m = p.T_g_m - Z;
  const double zn = Z / p.T_g_m;
  const double D_b = (a_ta * d.muscle_depth_m + 0.5 * d.ligament_depth_m) / (1.0 + 0.2 * eps);
  const double D_c = (d.mucosa_depth_m + 0.5 * d.ligament_depth_m) / (1.0 + 0.2 * eps);
  p.xi02_m = o.xi02;
  p.xi01_m = p.T_g_m * std::tan(1e-4) + o.xi02;
  p.sigma_body_Pa = (0.5 * sigma_lig * d.ligament_depth_m + sigma_mus * d.muscle_depth_m) / D_b;
  p.sigma_cover_Pa = (0.5 * sigma_lig * d.ligament_depth_m + sigma_muc * d.mucosa_depth_m) / D_c;
  const double L = p.L_g_m, T = p.T_g_m, sc = p.sigma_cover_Pa, sb = p.sigma_body_Pa;
  p.k_l_N_m = 2.0 * G_c * (L * T / D_c) * zn + pi2 * sc * (D_c / L) * Z;
  p.k_u_N_m = 2.0 * G_c * (L * T / D_c) * (1.0 - zn) + pi2 * sc * (D_c / L) * T * (1.0 - zn);
  p.k_c_N_m = (0.5 * G_c * (L * D_c / T) / (1.0 / 3.0 - zn * (1.0 - zn)) - 2.0 * G_c * (L * T / D_c)) * zn * (1.0 - zn);
  p.m_l_kg = rho * L * T * D_c * zn;
  p.m_u_kg = rho * L * T * D_c * (1.0 - zn);
  p.k_b_N_m = 2.0 * G_b * (L * T / D_b) + pi2 * sb * (D_b / L) * T;
  p.m_b_kg = rho * L * T * D_b;
  p.pgo_area_m2 = tbcm_pgo_area(o, wall);
  return p;
}

}  // namespace vfbeam::phonation
