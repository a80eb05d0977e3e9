#pragma once
/// \file replay.hpp
/// The replay driver: the phonation step driven by a per-sample parameter trace instead of a
/// posture (docs/phonation.md §12), noise off. This is how a port is checked against the
/// reference trace sample by sample.
#include <istream>
#include <string>
#include <vector>

#include "vfbeam/core/phonation/body_cover_parameters.hpp"
#include "vfbeam/core/phonation/tract_area_function.hpp"
#include "vfbeam/solvers/phonation/phonation_signals.hpp"

namespace vfbeam::phonation {

/// One row of a trace: the lung pressure and the posture-derived parameters of sample n.
struct ReplaySample {
  double lung_pressure_Pa = 0;
  BodyCoverParameters params;
};

/// The trace's parameter columns, in the reference's names.
inline constexpr const char* kReplayColumns[] = {"PL_sim", "Lg", "Tg", "Tu", "Tl", "xi_01", "xi_02", "ku",
                                                 "kl", "kc", "kb", "mu", "ml", "mb", "a_PGO"};

/// Reads a trace CSV: lines starting with '#' are skipped, the first other line is the header
/// and must hold every column of kReplayColumns (others are ignored). Throws
/// InvalidInput(parameter, …) naming the source for a missing column, a malformed number or
/// an empty trace.
std::vector<ReplaySample> read_replay_trace(std::istream& in, const std::string& source,
                                            const std::string& parameter = "replay");

struct ReplayOptions {
  bool reference_compatible = true;
  TractAreaFunction vocal_tract = vowel_tract("A");
  TractAreaFunction subglottal = subglottal_tract();
};

/// Runs the trace from the reference's InitModel state for the first row's parameters.
PhonationSignals replay_phonation(const std::vector<ReplaySample>& trace, const ReplayOptions& options = {});

}  // namespace vfbeam::phonation
