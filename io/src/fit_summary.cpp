#include "vfbeam/io/fit_summary.hpp"

#include "vfbeam/io/fit_json.hpp"
#include "vfbeam/io/shape_summary.hpp"

namespace vfbeam {

using nlohmann::json;

json fit_summary_json(const CoupledSettings& settings, const GlottisObservation& o, const FitOptions& options,
                      const FitResult& r) {
  json j = r;
  // Each solution's point solve, as `vfbeam shape` reports it.
  for (std::size_t k = 0; k < r.solutions.size(); ++k) {
    const FitSolution& s = r.solutions[k];
    const json shape = shape_summary_json(settings, s.activations, s.solution);
    j["solutions"][k]["posture"] = shape["posture"];
    j["solutions"][k]["beam"] = shape["beam"];
  }
  // The fitted muscles with their bounds and priors, and the fixed ones' values.
  json free = json::array(), fixed = json::object(), bounds = json::object(), priors = json::object();
  for (Muscle m : kMuscles) {
    const char* name = to_string(m);
    if (options.parameters.free[m]) {
      free.push_back(name);
      bounds[name] = ActivationInterval{options.lower[m], options.upper[m]};
      if (options.parameters.priors[m]) priors[name] = *options.parameters.priors[m];
    } else {
      fixed[name] = options.parameters.fixed[m];
    }
  }
  j["free"] = free;
  j["fixed"] = fixed;
  j["bounds"] = bounds;
  j["priors"] = priors;
  j["observation"] = o;
  j["coupling"] = to_string(settings.coupling);
  return j;
}

}  // namespace vfbeam
