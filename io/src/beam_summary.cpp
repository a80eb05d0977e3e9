#include "vfbeam/io/beam_summary.hpp"

#include <cmath>

#include "vfbeam/core/warnings.hpp"
#include "vfbeam/io/result_table.hpp"

namespace vfbeam {

nlohmann::json beam_summary_json(const BeamRunInput& in, const BeamRunOutput& out,
                                 const std::vector<std::string>& extra_warnings) {
  const SectionProperties& s = out.section;
  const BeamSolution& sol = out.solution;
  const BeamSolverResult& r = out.result;
  nlohmann::json j;
  j["status"] = to_string(r.status);
  j["message"] = r.message;
  j["newton_iterations"] = r.newton_iterations;
  j["residual_norm"] = r.residual_norm;
  j["residual_reference"] = r.residual_reference;
  j["last_correction"] = r.last_correction_m;
  j["accuracy_bound"] = r.accuracy_bound_m;
  j["elements"] = out.elements > 0 ? out.elements : in.elements;
  j["anterior"] = to_string(in.anterior);
  j["strain"] = in.load.strain;
  j["theta_g"] = in.load.theta_g_rad;
  j["a_ta"] = in.load.a_ta;
  j["length"] = s.length_m;
  j["theta0"] = in.params.theta0_rad;
  j["theory"] = to_string(in.params.theory);
  j["shear_stiffness"] = s.shear_stiffness_N;
  j["Phi"] = s.shear_parameter;
  j["foundation"] = in.params.foundation_N_per_m2;
  j["posterior_spring"] = in.params.K_p_N_m_per_rad;
  j["mu_c"] = s.mu_c_N_m2;
  j["Mc0"] = s.Mc0_N_m;
  j["M_ta"] = s.M_ta_N_m;
  j["M_muc"] = s.M_muc_N_m;
  j["M_r"] = s.M_r_N_m;
  j["F0"] = {{"muc", s.force0_N[0]}, {"lig", s.force0_N[1]}, {"ta", s.force0_N[2]}};
  j["gap_area"] = sol.gap_area_m2;
  j["contact_length"] = sol.contact.contact_length_m;
  j["contact_force"] = sol.contact.contact_force_N;
  j["max_overlap"] = sol.contact.max_overlap_m;
  j["anterior_reaction"] = sol.anterior_reaction_N;
  j["posterior_reaction"] = sol.posterior_reaction_N;
  j["max_gap"] = sol.max_gap_m;
  j["posterior_gap"] = sol.posterior_gap_m;
  j["anterior_slope"] = sol.anterior_slope;
  j["max_abs_slope"] = sol.max_abs_slope;
  j["closure_threshold"] = in.pattern.closure_threshold_m;
  j["curvature"] = to_string(sol.curvature);
  j["pattern"] = to_string(sol.pattern);
  j["gap_profile"] = {{"s", sol.profile_s}, {"gap", sol.profile_gap_m}};
  j["discretisation_error_m"] = std::isfinite(sol.discretisation_error_m) ? nlohmann::json(sol.discretisation_error_m)
                                                                          : nlohmann::json(nullptr);
  j["warnings"] = joined(sol.warnings, extra_warnings);
  return j;
}

std::string beam_profile_csv(const BeamRunOutput& out) { return beam_profile_csv(out.solution); }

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
