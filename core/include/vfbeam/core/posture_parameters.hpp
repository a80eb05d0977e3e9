#pragma once
/// \file posture_parameters.hpp
/// Parameters of the Titze–Hunter posture model as implemented by Alzamendi et al.
/// (docs/posture.md §2–§3): seven tissues with the modified Kelvin law, the
/// cricoarytenoid (CAJ) and cricothyroid (CTJ) joints, and the three parameter sets.
#include <array>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace vfbeam {

/// Tissue order of the posture model (docs/posture.md §1.2).
enum class Tissue : int { lca = 0, ia = 1, pca = 2, ct = 3, ta = 4, lig = 5, muc = 6 };
inline constexpr int kTissues = 7;
const char* tissue_name(Tissue t);

struct TissueParameters {
  double L0_m = 0;          ///< rest length [m]
  double area_m2 = 0;       ///< cross-section A_c [m²]
  double eps_m = 0;         ///< optimal strain of the active law ε_m [-]
  double b = 0;             ///< width coefficient of the active law [-]
  double eps_dot_max = 0;   ///< maximum strain rate ε̇_max [1/s] (code: d_Sigma_m)
  double tau_i_s = 0;       ///< activation time constant τ_i [s]
  double tau_p_s = 0;       ///< parallel time constant τ_p [s]
  double tau_s_s = 0;       ///< series time constant τ_s [s]
  double alpha = 0;         ///< x direction cosine on the arytenoid [-]
  double beta = 0;          ///< y direction cosine on the arytenoid [-]
  double gamma_m = 0;       ///< moment arm about the CAJ [m]
  double sigma0_Pa = 0;     ///< passive law σ0 [Pa]
  double sigma2_Pa = 0;     ///< passive law σ2 [Pa]
  double eps1 = 0;          ///< passive law ε1 (< 0) [-]
  double eps2 = 0;          ///< passive law ε2 [-]
  double B = 0;             ///< passive exponential rate [-]
  double sigma_m_Pa = 0;    ///< maximum active stress σ_m [Pa]
};

struct PostureParameters {
  std::string set_name;
  std::array<TissueParameters, kTissues> tissue{};
  // Global constants (docs/posture.md §2), SI units.
  double M_a_kg = 1.37e-3;        ///< arytenoid mass
  double I_a_kg_m2 = 1.6e-6;      ///< arytenoid moment of inertia
  double tau_ax_s = 0.02, tau_ay_s = 0.02, tau_ar0_s = 0.02;  ///< CAJ damping times
  double x_caj_m = 10.1e-3;       ///< CAJ centre x
  double y_caj_m = -10.1e-3;      ///< CAJ centre y
  double x02_rest_m = 4.0e-3;     ///< rest vocal-process x (x̄02)
  double cos_phi = 0.76;          ///< direction cosine of the CT pull
  double h_ta_m = 16.1e-3;        ///< TA moment arm about the CTJ
  double w_ct_m = 11.1e-3;        ///< CT moment arm about the CTJ
  double I_r_kg_m2 = 10e-6;       ///< CTJ rotational inertia
  double M_t_kg = 10e-3;          ///< CTJ translational mass
  double tau_r_s = 0.04, tau_t_s = 0.04;  ///< CTJ damping times
  double Lg0_m = 17.3e-3;         ///< VF rest length of the posture model (= TA L0)
  double xi_pgo_m = 3.0e-3;       ///< posterior wall half-width (PGO trapezoid)
  double psi_pgo_m = -2.0e-3;     ///< posterior wall y (PGO trapezoid)
  double T_pgo_m = 5e-3;          ///< glottal thickness in the PGO formula
  double coef = 0.7;              ///< factor of the LCA/IA/PCA strain

  const TissueParameters& operator[](Tissue t) const { return tissue[static_cast<int>(t)]; }
  /// CAJ-to-vocal-process distance R_CAJ [m].
  double R_caj_m() const;
};

/// The parameter-set names, vfbeam's default first: Alzamendi2020, Titze2006, Palaparthi2019.
const std::vector<std::string>& posture_set_names();
/// The named set; throws InvalidInput("set", …) for an unknown name.
PostureParameters posture_parameter_set(const std::string& name);

/// Values that replace those of a named set, by key: a global constant by its field name
/// ("M_a_kg", "x_caj_m", …) or a tissue's field as "TISSUE.field" with the tissue's name
/// ("TA.sigma_m_Pa", "LCA.L0_m"; the names of tissue_name()). SI units, as the fields.
using PostureOverrides = std::map<std::string, double>;

/// Every key of PostureOverrides with its value in p, in a fixed order (globals, then the
/// tissues in Tissue order).
std::vector<std::pair<std::string, double>> posture_parameter_values(const PostureParameters& p);

/// The named set with `overrides` applied (Lg0_m follows TA.L0_m unless it is given itself).
/// Throws InvalidInput naming "posture.KEY" for an unknown key or a value outside its range:
/// lengths, areas, masses, inertias, time constants, rates, σ0, σ2, B and the PGO thickness
/// must be > 0 (σ_m, ε_m, b ≥ 0), ε1 < 0, the direction cosines in [-1, 1], cos_phi in (0, 1] (the CT strain divides by it, docs/posture.md §4), and
/// every value finite.
PostureParameters posture_parameters(const std::string& set, const PostureOverrides& overrides);

}  // namespace vfbeam
