#pragma once
/// \file phonation_json.hpp
/// The JSON of a phonation run's pieces (nlohmann to_json, found by argument-dependent lookup),
/// written once for `vfbeam phonate`, `vfbeam voice` and the Python layer.
#include <nlohmann/json.hpp>

#include "vfbeam/solvers/phonation/phonation_run.hpp"

namespace vfbeam::phonation {

/// {"f0_hz", "jitter", …, "cpp_db"}: issue 23's keys, null for an empty measure.
void to_json(nlohmann::json& j, const PhonationMeasures& m);
/// {"model", "length_m", "xi02_m", "pgo_area_m2", "pattern", "profile": {"x1_m", "x2_m"}}.
void to_json(nlohmann::json& j, const RestGlottis& r);
/// The body-cover parameters, SI units in the key names ("length_m", "k_u_N_m", …, "strain").
void to_json(nlohmann::json& j, const BodyCoverParameters& p);
/// {"samples", "posture_updates", "beam_solves", "beam_seconds"}.
void to_json(nlohmann::json& j, const PhonationCounters& c);
/// {"status", "message", "oscillates", "measures", "rest_glottis", "body_cover", "counters",
/// "warnings", "seconds"} (vfbeam.phonate's summary; `vfbeam phonate` adds "posture" and
/// "settings", with its own warnings and wall clock).
void to_json(nlohmann::json& j, const PhonationResult& r);

}  // namespace vfbeam::phonation
