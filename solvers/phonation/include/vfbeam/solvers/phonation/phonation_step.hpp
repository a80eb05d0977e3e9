#pragma once
/// \file phonation_step.hpp
/// One sample of the coupled system — folds, flow, noise, both tracts — in the order of
/// docs/phonation.md §2 (steps 3–9), for the whole runs and the replay alike.
#include <cstdint>
#include <optional>

#include "vfbeam/core/phonation/aspiration_noise.hpp"
#include "vfbeam/core/phonation/glottal_flow.hpp"
#include "vfbeam/core/phonation/profile_glottis.hpp"
#include "vfbeam/core/phonation/tbcm_forces.hpp"
#include "vfbeam/core/phonation/wave_reflection_tract.hpp"

namespace vfbeam::phonation {

/// What one sample produces (the columns of `--signals`).
struct PhonationSample {
  double a_g_m2 = 0, a_m_m2 = 0, a_pgo_m2 = 0;  ///< glottal, membranous and PGO areas [m²]
  double U_g_m3s = 0, U_t_m3s = 0;             ///< noise-free and total flow [m³/s]
  double P_sub_Pa = 0, P_sup_Pa = 0, P_out_Pa = 0;  ///< below, above the glottis; at the lips [Pa]
  double P_s_plus_Pa = 0, P_e_minus_Pa = 0;    ///< incident waves used by the flow [Pa]
  TbcmState state;                             ///< the fold after the sample
  double alpha_u = 0, alpha_l = 0;             ///< contact fractions after the sample [-]
  double contact_pressure_Pa = 0;  ///< (F_u,col + F_l,col)/a_cont after the sample (≥ 0), 0 without contact [Pa]
  double radiated_power_W = 0;     ///< net acoustic power into the lip radiation load [W]
};

struct PhonationStepConstants {
  AcousticConstants acoustics;
  GlottalFlowConstants flow;
  TbcmConstants fold;
  AspirationNoise::Constants noise;
};

/// The coupled system of one fold pair (left–right symmetric), both tracts and the noise.
class PhonationSystem {
public:
  PhonationSystem(const TractAreaFunction& vocal_tract, const TractAreaFunction& subglottal, TbcmVariant variant,
                  bool noise, std::uint64_t seed, const PhonationStepConstants& k = {});

  /// Replaces the triangular glottis by a rest profile (docs/phonation.md §16): the spring rests
  /// are the profiles' means and every glottal quantity is the profile's exact integral.
  void set_profile(ProfileGlottis profile) { profile_ = std::move(profile); }
  const std::optional<ProfileGlottis>& profile() const { return profile_; }

  /// The reference's InitModel (§2 set-up step 3): x_u = ξ02/2, x_l = ξ01/2 (with a profile:
  /// its means ḡ_u, ḡ_l), x_b = x_b0, at rest; tracts and noise zeroed.
  void init(const BodyCoverParameters& p);
  /// One sample n with the parameters p of this sample and lung pressure P_L(n) [Pa].
  PhonationSample step(const BodyCoverParameters& p, double lung_pressure_Pa);

  const TbcmState& state() const { return state_; }
  const SupraglottalTract& vocal_tract() const { return vt_; }
  const SubglottalTract& subglottal() const { return sub_; }
  double fs_hz() const { return k_.acoustics.fs_hz; }

private:
  SupraglottalTract vt_;
  SubglottalTract sub_;
  TbcmVariant variant_;
  PhonationStepConstants k_;
  bool noise_enabled_;
  std::uint64_t seed_;
  AspirationNoise noise_;
  TbcmState state_;
  std::optional<ProfileGlottis> profile_;
};

}  // namespace vfbeam::phonation
