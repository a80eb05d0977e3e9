#pragma once
/// \file phonation_signals.hpp
/// The per-sample record of a phonation run and its CSV form (`--signals`).
#include <ostream>
#include <vector>

#include "vfbeam/solvers/phonation/phonation_step.hpp"

namespace vfbeam::phonation {

struct PhonationSignals {
  double fs_hz = 44100.0;
  std::vector<PhonationSample> samples;  ///< sample n (1-based) at samples[n − 1], t = n/fs
};

/// Writes `t_s,a_g_m2,a_m_m2,a_PGO_m2,Ug_m3s,Ut_m3s,Psub_Pa,Psup_Pa,Pout_Pa,xu_m,xl_m,xb_m,
/// alpha_u,alpha_l` (plus `vu_ms,vl_ms,vb_ms` with velocities), one row per sample, 12
/// significant digits.
void write_signals_csv(std::ostream& out, const PhonationSignals& s, bool velocities = false);

}  // namespace vfbeam::phonation
