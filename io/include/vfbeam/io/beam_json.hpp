#pragma once
/// \file beam_json.hpp
/// The JSON of a beam run's pieces (nlohmann to_json, found by argument-dependent lookup:
/// `nlohmann::json j = solution;`), each written once and shared by the summaries that report
/// it (beam_summary_json, shape_summary_json, fit_summary_json, the Python branch points). The
/// keys are those of `vfbeam beam`'s JSON summary (README), SI units, flat: a summary merges
/// the objects of its pieces into one (`j.update(…)`).
#include <nlohmann/json.hpp>

#include "vfbeam/solvers/beam/beam_run.hpp"

namespace vfbeam {

/// {"strain" [-], "theta_g" [rad], "a_ta" [-]}.
void to_json(nlohmann::json& j, const BeamLoad& load);
/// {"length" [m], "shear_stiffness" [N], "Phi" [-], "mu_c" [N·m²], "Mc0", "M_ta", "M_muc", "M_r"
/// [N·m], "F0": {"muc", "lig", "ta"} [N]}.
void to_json(nlohmann::json& j, const SectionProperties& s);
/// {"contact_length" [m], "contact_force" [N], "max_overlap" [m]}.
void to_json(nlohmann::json& j, const ContactMeasures& c);
/// {"status", "message", "newton_iterations", "residual_norm", "residual_reference" [N·m],
/// "last_correction", "accuracy_bound" [m]}.
void to_json(nlohmann::json& j, const BeamSolverResult& r);
/// The contact measures' keys and {"gap_area" [m²], "anterior_reaction", "posterior_reaction"
/// [N], "max_gap", "posterior_gap" [m], "anterior_slope", "max_abs_slope" [-], "curvature",
/// "pattern", "gap_profile": {"s", "gap" [m]}, "discretisation_error_m" (null when not
/// estimated), "warnings"}; the nodal fields are the CSV profile's (beam_profile_csv).
void to_json(nlohmann::json& j, const BeamSolution& s);
/// The load's keys and {"elements", "anterior", "theta0" [rad], "theory", "foundation" [N/m²],
/// "posterior_spring" [N·m/rad], "closure_threshold" [m]}.
void to_json(nlohmann::json& j, const BeamOptions& in);
/// The section's, the solver result's and the solution's keys (not "elements": the summary
/// takes the input's when the output has no mesh of its own).
void to_json(nlohmann::json& j, const BeamResult& out);

}  // namespace vfbeam
