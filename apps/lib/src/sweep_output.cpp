#include "vfbeam/cli/sweep_output.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <system_error>

#include "vfbeam/io/beam_summary.hpp"
#include "vfbeam/io/result_table.hpp"
#include "vfbeam/cli/output_file.hpp"
#include "vfbeam/cli/branch_figures.hpp"
#include "vfbeam/solvers/posture/posture_run.hpp"
#include "vfbeam/core/warnings.hpp"
#include "vfbeam/core/errors.hpp"

namespace vfbeam::cli {

std::string branch_csv(const SweepResult& r) { return branch_table(r).to_csv(); }

std::string events_csv(const SweepResult& r) { return events_table(r).to_csv(); }

namespace {

/// λ with `decimals` decimals.
std::string fixed(double lambda, int decimals) {
  char b[64];
  std::snprintf(b, sizeof b, "%.*f", decimals, lambda);
  return b;
}

}  // namespace

std::string profile_file_name(double lambda, const std::vector<double>& at) {
  for (int decimals = 6; decimals <= 17; ++decimals) {
    bool distinct = true;
    for (std::size_t i = 0; i < at.size() && distinct; ++i)
      for (std::size_t j = i + 1; j < at.size() && distinct; ++j)
        distinct = at[i] == at[j] || fixed(at[i], decimals) != fixed(at[j], decimals);
    if (distinct) return "profile_lambda_" + fixed(lambda, decimals) + ".csv";
  }
  char b[64];
  const auto r = std::to_chars(b, b + sizeof b, lambda);
  return "profile_lambda_" + std::string(b, r.ptr) + ".csv";
}

std::map<std::string, std::string> sweep_files(const SweepOptions& o, const SweepResult& r, bool figures) {
  std::map<std::string, std::string> files;
  files["branch.csv"] = branch_csv(r);
  files["events.csv"] = events_csv(r);
  for (double l : o.at)
    for (const BranchPoint& p : r.points)
      if (continuation::same_parameter(p.lambda, l)) {
        files[profile_file_name(l, o.at)] = beam_profile_csv(p.shape);
        break;
      }
  if (figures) {
    const Maneuver m = sweep_maneuver(o);
    files["shapes.svg"] = shapes_svg(m, r);
    files["moments.svg"] = moments_svg(m, r);
  }
  return files;
}

nlohmann::json sweep_summary_json(const SweepOptions& o, const SweepResult& r,
                                  const std::map<std::string, std::string>& files, const std::string& dir,
                                  const std::vector<std::string>& extra_warnings) {
  auto act = [](const Activations& a) {
    return nlohmann::json{{"lca", a.lca}, {"ia", a.ia}, {"pca", a.pca}, {"ct", a.ct}, {"ta", a.ta}};
  };
  nlohmann::json j;
  j["status"] = continuation::to_string(r.status);
  j["message"] = r.message;
  j["start"] = act(o.path.start);
  j["end"] = act(o.path.end);
  j["points"] = r.points.size();
  j["corrector_failures"] = r.corrector_failures;
  j["elements"] = r.elements;
  j["traces"] = r.traces;
  j["discretisation_error_m"] =
      std::isfinite(r.discretisation_error_m) ? nlohmann::json(r.discretisation_error_m) : nlohmann::json(nullptr);
  j["work"] = {{"residual_evaluations", r.work.residual_evaluations},
               {"linearizations", r.work.linearizations},
               {"linear_solves", r.work.linear_solves},
               {"tangents", r.work.tangents},
               {"event_corrections", r.work.event_corrections},
               {"seconds", r.seconds}};
  nlohmann::json events = nlohmann::json::array();
  for (const BranchEvent& e : r.events)
    events.push_back({{"kind", to_string(e.kind)}, {"lambda", e.lambda}, {"lambda_before", e.lambda_before}, {"in_jump", e.in_jump},
                      {"activations", act(e.activations)}, {"detail", e.detail}});
  j["events"] = events;
  nlohmann::json at = nlohmann::json::array();
  for (double l : o.at)
    for (const BranchPoint& p : r.points)
      if (continuation::same_parameter(p.lambda, l)) {
        at.push_back({{"lambda", l}, {"activations", act(p.activations)}, {"pattern", to_string(p.shape.pattern)},
                      {"curvature", to_string(p.shape.curvature)}, {"strain", p.posture.strain},
                      {"theta_g", p.posture.theta_g}, {"gap_area", p.shape.gap_area_m2},
                      {"posterior_gap", p.shape.posterior_gap_m}, {"file", profile_file_name(l, o.at)}});
        break;
      }
  j["requested"] = at;
  nlohmann::json names = nlohmann::json::array();
  for (const auto& [name, content] : files) names.push_back(name);
  j["directory"] = dir;
  j["files"] = names;
  j["warnings"] = joined(r.warnings, extra_warnings);
  return j;
}

}  // namespace vfbeam::cli
