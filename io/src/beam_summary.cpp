#include "vfbeam/io/beam_summary.hpp"

#include "vfbeam/core/warnings.hpp"
#include "vfbeam/io/beam_json.hpp"
#include "vfbeam/io/result_table.hpp"

namespace vfbeam {

nlohmann::json beam_summary_json(const BeamOptions& in, const BeamResult& out,
                                 const std::vector<std::string>& extra_warnings) {
  nlohmann::json j = in;
  j.update(nlohmann::json(out));
  if (out.elements > 0) j["elements"] = out.elements;  // the mesh the accuracy chose
  j["warnings"] = joined(out.solution.warnings, extra_warnings);
  return j;
}

std::string beam_profile_csv(const BeamResult& out) { return beam_profile_csv(out.solution); }

std::string beam_profile_csv(const BeamSolution& solution) {
  std::string csv = "x,w,dw,d2w,Mc,q,x1,x2\n";
  const NodalFields& n = solution.nodes;
  for (Eigen::Index k = 0; k < n.size(); ++k) {
    const BeamPoint p = n.at(k);
    for (double v : {p.x_m, p.w_m, p.dw, p.d2w_per_m, p.Mc_N_m, p.q_N_per_m, p.x1_m}) {
      csv += format_double(v);
      csv += ',';
    }
    csv += format_double(p.x2_m);
    csv += '\n';
  }
  return csv;
}

}  // namespace vfbeam
