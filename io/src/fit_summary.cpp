#include "vfbeam/io/fit_summary.hpp"

#include <algorithm>
#include <cmath>

#include "vfbeam/io/shape_summary.hpp"

namespace vfbeam {
namespace {

using nlohmann::json;

json number(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

json numbers(const std::vector<double>& v) {
  json a = json::array();
  for (double x : v) a.push_back(number(x));
  return a;
}

json activations_json(const Activations& a) {
  json j;
  for (int k = 0; k < 5; ++k) j[kMuscleNames[k]] = a.muscle(k);
  return j;
}

json identifiability_json(const Identifiability& id) {
  json dirs = json::array();
  for (const ActivationDirection& d : id.directions) {
    json w;
    for (int k = 0; k < 5; ++k) w[kMuscleNames[k]] = d.weights[static_cast<std::size_t>(k)];
    dirs.push_back({{"weights", w},
                    {"singular_value", d.singular_value},
                    {"half_width", number(d.half_width)},
                    {"combination", d.combination},
                    {"determination", to_string(d.determination)}});
  }
  return {{"singular_values", numbers(id.singular_values())}, {"directions", dirs}, {"summary", id.summary}};
}

json measured(const std::optional<MeasuredValue>& m) {
  return m ? json{{"value", m->value}, {"sigma", m->sigma}} : json(nullptr);
}

}  // namespace

json fit_summary_json(const CoupledSettings& settings, const GlottisObservation& o, const FitOptions& options,
                      const FitResult& r) {
  json j;
  j["status"] = to_string(r.status);
  j["message"] = r.message;
  json sols = json::array();
  for (const FitSolution& s : r.solutions) {
    json js;
    js["activations"] = activations_json(s.activations);
    js["cost"] = number(s.cost);
    js["rms_m"] = number(s.rms_m);
    js["chi2"] = number(s.chi2);
    js["degrees_of_freedom"] = s.degrees_of_freedom;
    js["chi2_per_dof"] = number(s.chi2_per_dof);
    js["fit_probability"] = number(s.fit_probability);
    js["pattern"] = to_string(s.pattern);
    json iv, lin, fam;
    json at_bound = json::array();
    for (int k = 0; k < 5; ++k) {
      const auto kk = static_cast<std::size_t>(k);
      iv[kMuscleNames[k]] = {s.intervals[kk].lower, s.intervals[kk].upper};
      lin[kMuscleNames[k]] = {s.linearised_intervals[kk].lower, s.linearised_intervals[kk].upper};
      fam[kMuscleNames[k]] = {s.family[kk].lower, s.family[kk].upper};
      if (s.at_bound[kk]) at_bound.push_back(kMuscleNames[k]);
    }
    js["intervals"] = iv;
    js["interval_method"] = to_string(s.interval_method);
    js["linearised_intervals"] = lin;
    js["family"] = fam;
    js["starts"] = s.starts;
    js["at_bound"] = at_bound;
    js["identifiability"] = identifiability_json(s.identifiability);
    js["band"] = {{"x1_m", numbers(s.band_x1_m)}, {"x2_m", numbers(s.band_gap_m)}, {"sigma_m", numbers(s.band_sigma_m)}};
    js["warnings"] = s.warnings;
    const json shape = shape_summary_json(settings, s.activations, s.solution);
    js["posture"] = shape["posture"];
    js["beam"] = shape["beam"];
    sols.push_back(js);
  }
  j["solutions"] = sols;
  j["identifiability"] = r.solutions.empty() ? json(nullptr) : identifiability_json(r.solutions.front().identifiability);
  json free = json::array(), fixed = json::object(), bounds = json::object(), priors = json::object();
  for (int k = 0; k < 5; ++k) {
    const auto kk = static_cast<std::size_t>(k);
    if (options.parameters.free[kk]) {
      free.push_back(kMuscleNames[k]);
      bounds[kMuscleNames[k]] = {options.lower[kk], options.upper[kk]};
      if (options.parameters.priors[kk])
        priors[kMuscleNames[k]] = {{"mean", options.parameters.priors[kk]->mean},
                                   {"sigma", options.parameters.priors[kk]->sigma}};
    } else {
      fixed[kMuscleNames[k]] = options.parameters.fixed.muscle(k);
    }
  }
  j["free"] = free;
  j["fixed"] = fixed;
  j["bounds"] = bounds;
  j["priors"] = priors;
  j["observation"] = {{"points", o.points()},
                      {"noise_m", o.noise_m},
                      {"x1_range_m", o.x1_m.empty() ? json(nullptr)
                                                    : json{*std::min_element(o.x1_m.begin(), o.x1_m.end()),
                                                           *std::max_element(o.x1_m.begin(), o.x1_m.end())}},
                      {"pattern", o.pattern ? json{{"value", to_string(o.pattern->pattern)}, {"sigma", o.pattern->sigma_m}}
                                            : json(nullptr)},
                      {"posterior_gap", measured(o.posterior_gap_m)},
                      {"max_gap", measured(o.max_gap_m)},
                      {"gap_area", measured(o.gap_area_m2)},
                      {"glottic_angle_deg", measured(o.glottic_angle_deg)},
                      {"fold_length", measured(o.fold_length_m)},
                      {"extent", to_string(o.extent)}};
  j["coupling"] = to_string(settings.coupling);
  j["starts"] = r.starts;
  j["starts_converged"] = r.starts_converged;
  j["evaluations"] = r.evaluations;
  j["screening_evaluations"] = r.screening_evaluations;
  j["interval_evaluations"] = r.interval_evaluations;
  j["sensitivity_evaluations"] = r.sensitivity_evaluations;
  j["evaluations_after_stop"] = r.evaluations_after_stop;
  j["search"] = r.search;
  j["search_note"] = r.search_note;
  j["beam_solves"] = r.beam_solves;
  j["posture_solves"] = r.posture_solves;
  j["drive_starts"] = r.drive_starts;
  j["drive_minima"] = r.drive_minima;
  j["solve_seconds"] = r.solve_seconds;
  j["sensitivity_seconds"] = r.sensitivity_seconds;
  j["seconds"] = r.seconds;
  return j;
}

}  // namespace vfbeam
