#pragma once
/// \file wave_reflection_tract.hpp
/// The half-sample wave-reflection analogue of the supraglottal tract (with lip radiation) and
/// of the subglottal tract (with the lung end), docs/phonation.md §8 (Story 1995; Titze 2006 §6.4).
///
/// Section k (k = 0 at the glottis) carries a wave travelling away from the glottis and one
/// travelling towards it; its pressure is their sum. Every section delays by half a sample, so
/// one sample is two scattering half-steps: the junctions between sections (k, k+1) with odd
/// 1-based k+1 (k = 1, 3, …) from the old waves, then the far end, then the junctions with even
/// 1-based index (k = 0, 2, …) from the fresh waves (§8.1).
#include <vector>

#include "vfbeam/core/phonation/tract_area_function.hpp"

namespace vfbeam::phonation {

/// Physical constants of the tracts and the flow (docs/phonation.md §2, §8).
struct AcousticConstants {
  double rho_kg_m3 = 1.146;   ///< air density ρ [kg/m³]
  double c_m_s = 350.0;       ///< speed of sound c [m/s]
  double fs_hz = 44100.0;     ///< sampling rate [Hz]
};

/// The scattering junctions of a tract, shared by both tracts.
class WaveReflectionLine {
public:
  /// \param loss_coefficient per-section wall-loss factor: attenuation
  ///        A_k = 1 − loss_coefficient·Δz/√area_k (docs/phonation.md §8.1; 0 = lossless)
  WaveReflectionLine(const TractAreaFunction& tract, double loss_coefficient);

  std::size_t sections() const { return area_.size(); }
  double area_m2(std::size_t k) const { return area_[k]; }
  double attenuation(std::size_t k) const { return att_[k]; }
  void reset();

  /// The junctions between sections (k, k+1) for k = first, first+2, … < N−1 (0-based):
  ///   out_{k+1} = (1 + r_k)A_k·out_k − r_k·A_{k+1}·in_{k+1},
  ///   in_k      = r_k·A_k·out_k + (1 − r_k)·A_{k+1}·in_{k+1}  (docs/phonation.md §8.1).
  void scatter(std::size_t first);

  std::vector<double> out;  ///< waves travelling away from the glottis [Pa]
  std::vector<double> in;   ///< waves travelling towards the glottis [Pa]

private:
  std::vector<double> area_, att_, refl_;
};

/// Supraglottal tract with a piston-in-baffle lip radiation load (docs/phonation.md §8.1).
class SupraglottalTract {
public:
  /// loss_coefficient 8e-3 is the reference's (the a-TBCM uses 7.6e-3; §10).
  SupraglottalTract(const TractAreaFunction& tract, const AcousticConstants& k = {},
                    double loss_coefficient = 8e-3);
  void reset();
  /// Incident wave at the glottis P_e⁻ (towards the glottis) [Pa].
  double incident_wave() const { return line_.in[0]; }
  /// Total pressure of the first section P_sup [Pa].
  double glottal_pressure() const { return line_.out[0] + line_.in[0]; }
  /// Pressure radiated at the mouth opening P_out [Pa] (§8.1; not at a distant microphone).
  double radiated_pressure() const { return p_out_; }
  /// Net acoustic power into the radiation load at this sample,
  /// (A_N/ρc)·[(A_N F_N)² − B_N²] [W], from the waves at the lip end of the last step.
  double radiated_power_W() const { return lip_power_; }
  double first_area_m2() const { return line_.area_m2(0); }
  double last_area_m2() const { return line_.area_m2(line_.sections() - 1); }
  /// One sample with glottal volume velocity U [m³/s] entering section 1.
  void step(double U_m3s);
  const WaveReflectionLine& line() const { return line_; }

private:
  WaveReflectionLine line_;
  AcousticConstants k_;
  double b1_ = 0, b2_ = 0, c1_ = 0, c2_ = 0;
  double f_last_prev_ = 0;  ///< the lip-end forward wave of two samples ago
  double p_out_ = 0, lip_power_ = 0;
};

/// Subglottal tract from the glottis down to the lungs (docs/phonation.md §8.2).
class SubglottalTract {
public:
  /// loss_coefficient 11.2e-3 and r_end = −0.8 are the reference's.
  SubglottalTract(const TractAreaFunction& tract, const AcousticConstants& k = {},
                  double loss_coefficient = 11.2e-3, double lung_reflection = -0.8);
  void reset();
  /// Incident wave at the glottis P_s⁺ (travelling up) [Pa].
  double incident_wave() const { return line_.in[0]; }
  /// Total pressure below the glottis P_sub [Pa].
  double glottal_pressure() const { return line_.out[0] + line_.in[0]; }
  double first_area_m2() const { return line_.area_m2(0); }
  double lung_reflection() const { return r_end_; }
  /// One sample with glottal volume velocity U [m³/s] (positive upwards, out of the tract) and
  /// lung pressure P_L [Pa]: lung end B_N = P_L + r_end·A_N·F_N.
  void step(double U_m3s, double lung_pressure_Pa);
  const WaveReflectionLine& line() const { return line_; }

private:
  WaveReflectionLine line_;
  AcousticConstants k_;
  double r_end_;
};

}  // namespace vfbeam::phonation
