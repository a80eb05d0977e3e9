#pragma once
/// \file fit_json.hpp
/// The JSON of a fit's pieces (nlohmann to_json, found by argument-dependent lookup), with the
/// keys of `vfbeam fit`'s summary (fit_summary.hpp, README). Non-finite numbers are null.
#include <nlohmann/json.hpp>

#include "vfbeam/solvers/inverse/glottis_fit.hpp"

namespace vfbeam {

/// [lower, upper] [-].
void to_json(nlohmann::json& j, const ActivationInterval& i);
/// {"mean", "sigma"} [-].
void to_json(nlohmann::json& j, const ActivationPrior& p);
/// {"weights": {muscle: weight}, "singular_value", "half_width" (null when infinite),
/// "combination", "determination"}.
void to_json(nlohmann::json& j, const ActivationDirection& d);
/// {"singular_values", "directions", "summary"}.
void to_json(nlohmann::json& j, const Identifiability& id);
/// {"value", "sigma"}.
void to_json(nlohmann::json& j, const MeasuredValue& m);
/// {"value": the pattern's name, "sigma" [m]}.
void to_json(nlohmann::json& j, const ObservedPattern& p);
/// {"points", "noise_m", "x1_range_m": [min, max] (null without points), "pattern",
/// "posterior_gap", "max_gap", "gap_area", "glottic_angle_deg", "fold_length" (null when not
/// observed), "extent"}.
void to_json(nlohmann::json& j, const GlottisObservation& o);
/// {"activations", "cost", "rms_m", "chi2", "degrees_of_freedom", "chi2_per_dof",
/// "fit_probability", "pattern", "intervals", "interval_method", "linearised_intervals",
/// "family" ({muscle: [lo, hi]}), "starts", "at_bound" [muscles], "identifiability", "band"
/// {"x1_m", "x2_m", "sigma_m"}, "warnings"}. Not the point solve's "posture" and "beam": their
/// summaries need the coupled settings (fit_summary_json adds them).
void to_json(nlohmann::json& j, const FitSolution& s);
/// {"status", "message", "solutions", "identifiability" (the best solution's; null without
/// one), the counters ("starts", "starts_converged", "evaluations", …, "drive_minima"),
/// "search", "search_note", "solve_seconds", "sensitivity_seconds", "seconds"}.
void to_json(nlohmann::json& j, const FitResult& r);

}  // namespace vfbeam
