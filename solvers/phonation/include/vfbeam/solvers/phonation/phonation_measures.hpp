#pragma once
/// \file phonation_measures.hpp
/// Voice measures of a phonation run on its last `analysis_s` seconds, by vfbeam's own
/// definitions (docs/phonation.md §1 choice 8; docs/phonation.md §9 lists them). A measure that does
/// not exist (no oscillation, no contact) is empty, never NaN.
///
/// Definitions (U = total glottal flow U_t, the window = the last N = round(analysis_s·fs) samples):
/// - zero crossings: the upward crossings of U − mean(U), located by linear interpolation
///   between samples; a cycle runs from one crossing to the next.
/// - `oscillates`: at least 4 crossings (3 cycles), a peak-to-peak flow of at least
///   max(1e-6 m³/s, 5 % of |mean U|), the peak-to-peak of the last third of the window at least
///   half that of the first third (not a decaying transient), and f0 in [40, 2000] Hz.
/// - f0 = fs·(M − 1)/(t_M − t_1) over the M crossings: the mean period's frequency.
/// - jitter = mean |T_{i+1} − T_i| / mean T (relative); shimmer = mean |A_{i+1} − A_i| / mean A
///   with A_i the peak-to-peak radiated pressure of cycle i (relative).
/// - flow AC = mean over cycles of max − min; MFDR = mean over cycles of −min(dU/dt), dU/dt the
///   backward difference times fs.
/// - open, speed, closing quotients: per cycle between successive flow minima, the flow is
///   "open" above min + 10 % of the cycle's peak-to-peak (instants interpolated);
///   OQ = open time / period, SQ = (peak − opening) / (closing − peak), CQ = (closing − peak) /
///   period; averaged over cycles. NAQ = AC·f0/MFDR.
/// - H1−H2: the Hann-windowed spectrum of U − mean, peaks searched within ±5 % of f0 and 2f0
///   (golden-section search of the DTFT magnitude).
/// - closed fraction: the fraction of samples with membranous area a_m ≤ 0.
/// - collision pressure: the largest contact force over contact area, (F_u,col + F_l,col)/a_cont
///   (pressures below 1 mPa, the rounding of a contact integral, do not count).
/// - vocal efficiency: mean net acoustic power into the lip radiation load over the
///   aerodynamic power mean(P_sub)·mean(U).
/// - SPL at the lips: 20 log10(rms(P_out)/20 µPa) over the window, empty below 0 dB (the
///   rounding residue of a steady leak without noise). At distance r > 0 the
///   low-frequency baffled-piston ratio p(r)/p_lips = 3πa/(16r) (a = √(A_lips/π); the far field
///   jωρU/(2πr) over the lip-load pressure jωρU·8/(3π²a)), capped at 1.
/// - CPP of P_out: the real cepstrum of the Hann-windowed dB power spectrum; the peak for
///   quefrencies in [1 ms, 16.7 ms] above the regression line fitted there.
#include <optional>

#include "vfbeam/solvers/phonation/phonation_signals.hpp"

namespace vfbeam::phonation {

struct PhonationMeasures {
  bool oscillates = false;
  std::optional<double> f0_hz, jitter;
  std::optional<double> area_max_m2, area_min_m2, membranous_area_min_m2, closed_fraction;
  std::optional<double> flow_mean_m3s, flow_min_m3s, flow_max_m3s, flow_ac_m3s, mfdr_m3s2;
  std::optional<double> h1_h2_db, open_quotient, speed_quotient, closing_quotient, naq, shimmer;
  std::optional<double> subglottal_pressure_pa, collision_pressure_max_pa, vocal_efficiency;
  std::optional<double> spl_db, spl_lips_db, cpp_db;
};

struct MeasureOptions {
  double analysis_s = 0.2;      ///< length of the analysed tail [s]
  double distance_m = 0.0;      ///< microphone distance for spl_db [m] (0: at the lips)
  double lips_area_m2 = 0.0;    ///< last vocal-tract area, for spl_db at a distance [m²]
};

/// The measures of `s` (throws InvalidInput("analysis_s", …) when the run is shorter).
PhonationMeasures phonation_measures(const PhonationSignals& s, const MeasureOptions& options);

}  // namespace vfbeam::phonation
