#include "vfbeam/io/posture_summary.hpp"

#include "vfbeam/core/warnings.hpp"
#include "vfbeam/io/result_table.hpp"

namespace vfbeam {

nlohmann::json posture_summary_json(const PostureRunInput& in, const PostureRunOutput& out,
                                    const std::vector<std::string>& extra_warnings) {
  nlohmann::json j;
  j["status"] = to_string(out.status);
  j["message"] = out.message;
  j["set"] = in.set;
  j["overrides"] = nlohmann::json::object();
  for (const auto& [key, value] : in.overrides) j["overrides"][key] = value;
  j["method"] = to_string(in.method);
  j["collision"] = in.model.collision ? "on" : "off";
  j["collision_search"] = in.model.search == CollisionSearch::original ? "original" : "closed-form";
  j["activations"] = {{"lca", in.activations.lca}, {"ia", in.activations.ia}, {"pca", in.activations.pca},
                      {"ct", in.activations.ct}, {"ta", in.activations.ta}};
  const auto v = posture_output_values(out.outputs);
  for (std::size_t k = 0; k < v.size(); ++k) j[posture_output_keys()[k]] = v[k];
  j["strain_ct"] = out.outputs.strain_ct;
  j["iterations"] = out.iterations;
  j["residual_norm"] = out.residual_norm_N;
  if (in.method != PostureMethod::static_solve) j["t_final"] = out.t_final_s;
  j["warnings"] = joined(out.warnings, extra_warnings);
  return j;
}

std::string posture_outputs_csv_header() {
  std::string h;
  for (const char* k : posture_output_keys()) {
    if (!h.empty()) h += ',';
    h += k;
  }
  return h;
}

std::string posture_outputs_csv_row(const PostureOutputs& o) {
  std::string row;
  for (double v : posture_output_values(o)) {
    if (!row.empty()) row += ',';
    row += format_double(v);
  }
  return row;
}

}  // namespace vfbeam
