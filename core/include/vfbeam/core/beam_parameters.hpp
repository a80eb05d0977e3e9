#pragma once
/// \file beam_parameters.hpp
/// Parameters of the composite three-layer vocal-fold beam. Defaults are the paper's
/// Table (LayersProperties) and Table (SomeParametersBeam).
#include <array>
#include <string>

#include "vfbeam/core/layer_law.hpp"

namespace vfbeam {

/// Layer index set I = {muc, lig, ta}; the mucosa is the medial (glottal) surface.
enum class Layer : int { muc = 0, lig = 1, ta = 2 };
inline constexpr std::array<Layer, 3> kLayers{Layer::muc, Layer::lig, Layer::ta};
const char* layer_name(Layer layer);

struct LayerParameters {
  double area_m2 = 0.0;  ///< cross-sectional area A_i [m²]
  LayerLaw law;          ///< constitutive law σ̄_i
};

/// The largest foundation k_f accepted [N/m²]: docs/variants.md §1.2 gives 1e3–1e5 as the
/// sensible range; at 1e7 the foundation dominates the bending stiffness (k_f L⁴/μ_c ≈ 1e4)
/// and the solves still converge.
inline constexpr double kMaxFoundation_N_per_m2 = 1e7;
/// The largest posterior spring K_p accepted [N·m/rad]: 1 (20 times the anterior K_r) all but
/// clamps the posterior end.
inline constexpr double kMaxPosteriorSpring_N_m_per_rad = 1.0;

/// The beam theory (docs/variants.md §1.1): Euler–Bernoulli (the paper; no shear
/// deformation, the section rotation is w') or Timoshenko (shear stiffness S, rotation φ ≠ w').
enum class BeamTheory { euler_bernoulli, timoshenko };
/// "euler-bernoulli" or "timoshenko" (the CLI's and the parameter file's spelling).
const char* to_string(BeamTheory theory);
/// The theory named `name` ("euler-bernoulli" | "timoshenko"); throws InvalidInput naming
/// `field` otherwise.
BeamTheory beam_theory_from_string(const std::string& field, const std::string& name);

struct BeamParameters {
  double L0_m = 15e-3;              ///< rest length L0 [m]
  double b_m = 5e-3;                ///< common layer thickness b (inferior–superior) [m]
  double theta0_rad = 0.2540;       ///< rest glottal half-angle θ0 [rad]
  double K_col_N_per_m2 = 2e8;      ///< contact penalty stiffness K_col [N/m²]
  double K_r_N_m_per_rad = 0.05;    ///< anterior rotational stiffness K_r [N·m/rad]
  /// Winkler foundation k_f [N/m²] (docs/variants.md §1.2): the connective tissue lateral to
  /// the TA layer resists the deflection w with the load k_f w; 0 (the paper) by default.
  double foundation_N_per_m2 = 0.0;
  /// Posterior rotational spring K_p [N·m/rad] (docs/variants.md §1.3): M(L) = −K_p w'(L);
  /// 0 is the paper's free posterior moment M(L) = 0.
  double K_p_N_m_per_rad = 0.0;
  /// The beam theory; Euler–Bernoulli (the paper) by default.
  BeamTheory theory = BeamTheory::euler_bernoulli;
  /// Poisson's ratio ν of every layer [-], in [0, 0.5): G_i = E_i / (2 (1 + ν)) in the shear
  /// stiffness (docs/variants.md §1.1); 0.49, nearly incompressible tissue.
  double poisson = 0.49;
  /// Shear correction factor κ [-], in (0, 1]: S = κ (1 + ε̄) Σ G_i A_i; 5/6 (rectangle).
  double shear_correction = 5.0 / 6.0;
  std::array<LayerParameters, 3> layers{{
      {5.0e-6, {1.5e3, 7.0, 0.0}},      // muc
      {6.1e-6, {2.0e3, 10.0, 0.0}},     // lig
      {40.9e-6, {1.0e3, 8.0, 105e3}},   // ta
  }};

  const LayerParameters& layer(Layer l) const { return layers[static_cast<int>(l)]; }
  LayerParameters& layer(Layer l) { return layers[static_cast<int>(l)]; }

  /// Throws InvalidInput naming the first parameter that is not finite or out of range.
  /// Names are the parameter-file keys (e.g. "layers.ta.area_m2").
  void validate() const;
};

}  // namespace vfbeam
