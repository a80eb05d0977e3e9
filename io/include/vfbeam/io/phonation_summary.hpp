#pragma once
/// \file phonation_summary.hpp
/// The JSON of a phonation run (what `vfbeam phonate` prints and the Python layer returns):
/// the measures (null where they do not exist), the rest glottis, the body-cover parameters.
/// The pieces are written by their to_json (phonation_json.hpp); the named functions below are
/// the same, kept for their callers.
#include <nlohmann/json.hpp>

#include "vfbeam/io/phonation_json.hpp"
#include "vfbeam/solvers/phonation/phonation_run.hpp"

namespace vfbeam::phonation {

/// {"f0_hz", "jitter", …, "cpp_db"}: issue 23's keys, null for an empty measure.
inline nlohmann::json phonation_measures_json(const PhonationMeasures& m) { return m; }
/// {"model", "length_m", "xi02_m", "pgo_area_m2", "pattern", "profile": {"x1_m", "x2_m"}}.
inline nlohmann::json rest_glottis_json(const RestGlottis& r) { return r; }
/// The body-cover parameters at the end of the run, SI units in the key names.
inline nlohmann::json body_cover_json(const BodyCoverParameters& p) { return p; }
/// {"samples", "posture_updates", "beam_solves", "beam_seconds"}.
inline nlohmann::json phonation_counters_json(const PhonationCounters& c) { return c; }

}  // namespace vfbeam::phonation
