#include "vfbeam/cli/sweep_output.hpp"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <system_error>

#include "vfbeam/cli/beam_run.hpp"
#include "vfbeam/cli/output_file.hpp"
#include "vfbeam/cli/branch_figures.hpp"
#include "vfbeam/cli/posture_run.hpp"
#include "vfbeam/cli/warnings.hpp"
#include "vfbeam/core/errors.hpp"

namespace vfbeam::cli {

nlohmann::json shape_json(const CoupledSettings& settings, const Activations& a, const CoupledSolution& s,
                          const std::vector<std::string>& extra_warnings) {
  PostureRunInput pin;
  pin.activations = a;
  pin.set = settings.set;
  pin.model = settings.posture;
  const PostureRunOutput pout = posture_run_output(s.posture);
  BeamRunInput bin;
  bin.params = settings.beam;
  bin.load = s.load;
  bin.elements = settings.elements;
  bin.anterior = settings.anterior;
  bin.pattern = settings.pattern;
  bin.solver = settings.beam_solver;
  BeamRunOutput bout;
  bout.section = s.section;
  bout.result = s.beam;
  bout.solution = s.shape;
  nlohmann::json j;
  j["posture"] = posture_summary_json(pin, pout);
  j["beam"] = succeeded(s.posture.status) ? beam_summary_json(bin, bout) : nlohmann::json(nullptr);
  j["status"] = to_string(s.status);
  j["warnings"] = joined(s.warnings(), extra_warnings);
  return j;
}

const char* const kResultColumns =
    "strain,theta_g,gap_area,contact_length,max_gap,posterior_gap,pattern,curvature,xi02,mu_c,M_ta,M_muc,M_r";

void append_result_columns(std::string& csv, const PostureOutputs& posture, const SectionProperties& section,
                           const BeamSolution& shape, bool usable) {
  if (!usable) {
    csv += ",,,,,,,,,,,,";  // 13 empty fields
    return;
  }
  for (double v : {posture.strain, posture.theta_g, shape.gap_area_m2, shape.contact.contact_length_m, shape.max_gap_m,
                   shape.posterior_gap_m}) {
    csv += format_double(v);
    csv += ',';
  }
  csv += to_string(shape.pattern);
  csv += ',';
  csv += to_string(shape.curvature);
  for (double v : {posture.xi02, section.mu_c_N_m2, section.M_ta_N_m, section.M_muc_N_m, section.M_r_N_m}) {
    csv += ',';
    csv += format_double(v);
  }
}

std::string branch_csv(const SweepResult& r) {
  std::string csv = std::string("lambda,a_lca,a_ia,a_pca,a_ct,a_ta,") + kResultColumns + ",kind\n";
  for (const BranchPoint& p : r.points) {
    const Activations& a = p.activations;
    for (double v : {p.lambda, a.lca, a.ia, a.pca, a.ct, a.ta}) {
      csv += format_double(v);
      csv += ',';
    }
    append_result_columns(csv, p.posture, p.section, p.shape);
    csv += ',';
    csv += continuation::to_string(p.kind);
    csv += '\n';
  }
  return csv;
}

std::string events_csv(const SweepResult& r) {
  std::string csv = "kind,lambda,a_lca,a_ia,a_pca,a_ct,a_ta,detail,lambda_before,in_jump\n";
  for (const BranchEvent& e : r.events) {
    csv += e.kind;
    for (double v : {e.lambda, e.activations.lca, e.activations.ia, e.activations.pca, e.activations.ct, e.activations.ta}) {
      csv += ',';
      csv += format_double(v);
    }
    csv += ',';
    csv += e.detail;
    csv += ',';
    csv += format_double(e.lambda_before);
    csv += e.in_jump ? ",1\n" : ",0\n";
  }
  return csv;
}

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
      if (std::abs(p.lambda - l) <= 1e-12) {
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
  j["work"] = {{"residual_evaluations", r.work.residual_evaluations},
               {"linearizations", r.work.linearizations},
               {"linear_solves", r.work.linear_solves},
               {"tangents", r.work.tangents},
               {"event_corrections", r.work.event_corrections},
               {"seconds", r.seconds}};
  nlohmann::json events = nlohmann::json::array();
  for (const BranchEvent& e : r.events)
    events.push_back({{"kind", e.kind}, {"lambda", e.lambda}, {"lambda_before", e.lambda_before}, {"in_jump", e.in_jump},
                      {"activations", act(e.activations)}, {"detail", e.detail}});
  j["events"] = events;
  nlohmann::json at = nlohmann::json::array();
  for (double l : o.at)
    for (const BranchPoint& p : r.points)
      if (std::abs(p.lambda - l) <= 1e-12) {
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

void write_files(const std::string& dir, const std::map<std::string, std::string>& files) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (!fs::is_directory(dir, ec))
    throw OutputFailure("cannot write '" + dir + "': not a writable folder" + (ec ? " (" + ec.message() + ")" : ""));
  for (const auto& [name, content] : files) {
    const fs::path path = fs::path(dir) / name;
    fs::create_directories(path.parent_path(), ec);
    write_file_in_folder(path.string(), content);
  }
}

}  // namespace vfbeam::cli
