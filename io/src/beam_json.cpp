#include "vfbeam/io/beam_json.hpp"

#include "vfbeam/io/json_values.hpp"

namespace vfbeam {

using nlohmann::json;

void to_json(json& j, const BeamLoad& load) {
  j = {{"strain", load.strain}, {"theta_g", load.theta_g_rad}, {"a_ta", load.a_ta}};
}

void to_json(json& j, const SectionProperties& s) {
  json f0 = json::object();
  for (Layer l : kLayers) f0[layer_name(l)] = s.force0_N[static_cast<std::size_t>(l)];
  j = {{"length", s.length_m},         {"shear_stiffness", s.shear_stiffness_N}, {"Phi", s.shear_parameter},
       {"mu_c", s.mu_c_N_m2},          {"Mc0", s.Mc0_N_m},                       {"M_ta", s.M_ta_N_m},
       {"M_muc", s.M_muc_N_m},         {"M_r", s.M_r_N_m},                       {"F0", f0}};
}

void to_json(json& j, const ContactMeasures& c) {
  j = {{"contact_length", c.contact_length_m}, {"contact_force", c.contact_force_N}, {"max_overlap", c.max_overlap_m}};
}

void to_json(json& j, const BeamSolverResult& r) {
  j = {{"status", to_string(r.status)},
       {"message", r.message},
       {"newton_iterations", r.newton_iterations},
       {"residual_norm", r.residual_norm},
       {"residual_reference", r.residual_reference},
       {"last_correction", r.last_correction_m},
       {"accuracy_bound", r.accuracy_bound_m}};
}

void to_json(json& j, const BeamSolution& s) {
  j = s.contact;
  j.update({{"gap_area", s.gap_area_m2},
            {"anterior_reaction", s.anterior_reaction_N},
            {"posterior_reaction", s.posterior_reaction_N},
            {"max_gap", s.max_gap_m},
            {"posterior_gap", s.posterior_gap_m},
            {"anterior_slope", s.anterior_slope},
            {"max_abs_slope", s.max_abs_slope},
            {"curvature", to_string(s.curvature)},
            {"pattern", to_string(s.pattern)},
            {"gap_profile", {{"s", s.profile_s}, {"gap", s.profile_gap_m}}},
            {"discretisation_error_m", finite_or_null(s.discretisation_error_m)},
            {"warnings", s.warnings}});
}

void to_json(json& j, const BeamOptions& in) {
  j = in.load;
  j.update({{"elements", in.elements},
            {"anterior", to_string(in.anterior)},
            {"theta0", in.params.theta0_rad},
            {"theory", to_string(in.params.theory)},
            {"foundation", in.params.foundation_N_per_m2},
            {"posterior_spring", in.params.K_p_N_m_per_rad},
            {"closure_threshold", in.pattern.closure_threshold_m}});
}

void to_json(json& j, const BeamResult& out) {
  j = out.section;
  j.update(json(out.result));
  j.update(json(out.solution));
}

}  // namespace vfbeam
