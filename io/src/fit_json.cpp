#include "vfbeam/io/fit_json.hpp"

#include <algorithm>

#include "vfbeam/io/json_values.hpp"
#include "vfbeam/io/posture_json.hpp"

namespace vfbeam {

using nlohmann::json;

void to_json(json& j, const ActivationInterval& i) { j = json::array({i.lower, i.upper}); }

void to_json(json& j, const ActivationPrior& p) { j = {{"mean", p.mean}, {"sigma", p.sigma}}; }

void to_json(json& j, const ActivationDirection& d) {
  j = {{"weights", muscle_object(d.weights)},
       {"singular_value", d.singular_value},
       {"half_width", finite_or_null(d.half_width)},
       {"combination", d.combination},
       {"determination", to_string(d.determination)}};
}

void to_json(json& j, const Identifiability& id) {
  j = {{"singular_values", finite_or_null(id.singular_values())}, {"directions", id.directions}, {"summary", id.summary}};
}

void to_json(json& j, const MeasuredValue& m) { j = {{"value", m.value}, {"sigma", m.sigma}}; }

void to_json(json& j, const ObservedPattern& p) { j = {{"value", to_string(p.pattern)}, {"sigma", p.sigma_m}}; }

void to_json(json& j, const GlottisObservation& o) {
  const auto [lo, hi] = std::minmax_element(o.x1_m.begin(), o.x1_m.end());
  j = {{"points", o.points()},
       {"noise_m", o.noise_m},
       {"x1_range_m", o.x1_m.empty() ? json(nullptr) : json::array({*lo, *hi})},
       {"pattern", value_or_null(o.pattern)},
       {"posterior_gap", value_or_null(o.posterior_gap_m)},
       {"max_gap", value_or_null(o.max_gap_m)},
       {"gap_area", value_or_null(o.gap_area_m2)},
       {"glottic_angle_deg", value_or_null(o.glottic_angle_deg)},
       {"fold_length", value_or_null(o.fold_length_m)},
       {"extent", to_string(o.extent)}};
}

void to_json(json& j, const FitSolution& s) {
  json at_bound = json::array();
  for (std::size_t k = 0; k < s.at_bound.size(); ++k)
    if (s.at_bound[k]) at_bound.push_back(kMuscleNames[k]);
  j = {{"activations", s.activations},
       {"cost", finite_or_null(s.cost)},
       {"rms_m", finite_or_null(s.rms_m)},
       {"chi2", finite_or_null(s.chi2)},
       {"degrees_of_freedom", s.degrees_of_freedom},
       {"chi2_per_dof", finite_or_null(s.chi2_per_dof)},
       {"fit_probability", finite_or_null(s.fit_probability)},
       {"pattern", to_string(s.pattern)},
       {"intervals", muscle_object(s.intervals)},
       {"interval_method", to_string(s.interval_method)},
       {"linearised_intervals", muscle_object(s.linearised_intervals)},
       {"family", muscle_object(s.family)},
       {"starts", s.starts},
       {"at_bound", at_bound},
       {"identifiability", s.identifiability},
       {"band",
        {{"x1_m", finite_or_null(s.band_x1_m)},
         {"x2_m", finite_or_null(s.band_gap_m)},
         {"sigma_m", finite_or_null(s.band_sigma_m)}}},
       {"warnings", s.warnings}};
}

void to_json(json& j, const FitResult& r) {
  j = {{"status", to_string(r.status)},
       {"message", r.message},
       {"solutions", r.solutions},
       {"identifiability", r.solutions.empty() ? json(nullptr) : json(r.solutions.front().identifiability)},
       {"starts", r.starts},
       {"starts_converged", r.starts_converged},
       {"evaluations", r.evaluations},
       {"screening_evaluations", r.screening_evaluations},
       {"interval_evaluations", r.interval_evaluations},
       {"sensitivity_evaluations", r.sensitivity_evaluations},
       {"evaluations_after_stop", r.evaluations_after_stop},
       {"search", r.search},
       {"search_note", r.search_note},
       {"beam_solves", r.beam_solves},
       {"posture_solves", r.posture_solves},
       {"posture_relaxations", r.posture_relaxations},
       {"drive_starts", r.drive_starts},
       {"drive_minima", r.drive_minima},
       {"interval_ends_checked", r.interval_ends_checked},
       {"interval_ends_moved", r.interval_ends_moved},
       {"interval_check_fits", r.interval_check_fits},
       {"elements", r.elements},
       {"fit_runs", r.fit_runs},
       {"discretisation_error_m", finite_or_null(r.discretisation_error_m)},
       {"solve_seconds", r.solve_seconds},
       {"sensitivity_seconds", r.sensitivity_seconds},
       {"seconds", r.seconds}};
}

}  // namespace vfbeam
