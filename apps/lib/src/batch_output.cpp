#include "vfbeam/cli/batch_output.hpp"

#include "vfbeam/cli/beam_run.hpp"

namespace vfbeam::cli {

std::string batch_csv(const BatchResult& r) {
  std::string csv =
      "row,a_lca,a_ia,a_pca,a_ct,a_ta,strain,theta_g,gap_area,contact_length,max_gap,posterior_gap,pattern,curvature,"
      "xi02,mu_c,M_ta,M_muc,M_r,max_abs_slope,status,posture_status\n";
  std::size_t n = 0;
  for (const BatchRow& row : r.rows) {
    csv += std::to_string(++n);
    const Activations& a = row.activations;
    for (double v : {a.lca, a.ia, a.pca, a.ct, a.ta}) {
      csv += ',';
      csv += format_double(v);
    }
    const bool usable = succeeded(row.status);
    auto put = [&](double v) {
      csv += ',';
      if (usable) csv += format_double(v);
    };
    for (double v : {row.posture.strain, row.posture.theta_g, row.gap_area_m2, row.contact_length_m, row.max_gap_m,
                     row.posterior_gap_m})
      put(v);
    csv += ',';
    if (usable) csv += to_string(row.pattern);
    csv += ',';
    if (usable) csv += to_string(row.curvature);
    for (double v : {row.posture.xi02, row.mu_c_N_m2, row.M_ta_N_m, row.M_muc_N_m, row.M_r_N_m, row.max_abs_slope}) put(v);
    csv += ',';
    csv += to_string(row.status);
    csv += ',';
    csv += to_string(row.posture_status);
    csv += '\n';
  }
  return csv;
}

nlohmann::json batch_summary_json(const BatchResult& r, const std::string& file) {
  nlohmann::json patterns = nlohmann::json::object(), statuses = nlohmann::json::object();
  for (const BatchRow& row : r.rows) {
    const std::string st = to_string(row.status);
    statuses[st] = statuses.value(st, 0) + 1;
    if (!succeeded(row.status)) continue;
    const std::string p = to_string(row.pattern);
    patterns[p] = patterns.value(p, 0) + 1;
  }
  nlohmann::json j;
  j["rows"] = r.rows.size();
  j["succeeded"] = r.succeeded;
  j["not_converged"] = r.rows.size() - r.succeeded;
  j["threads"] = r.threads;
  j["seconds"] = r.seconds;
  j["patterns"] = patterns;
  j["statuses"] = statuses;
  if (!file.empty()) j["file"] = file;
  return j;
}

}  // namespace vfbeam::cli
