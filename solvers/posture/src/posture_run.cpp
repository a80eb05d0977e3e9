#include "vfbeam/solvers/posture/posture_run.hpp"

#include "vfbeam/core/warnings.hpp"
#include "vfbeam/core/errors.hpp"
#include "vfbeam/core/invalid_input.hpp"
#include "vfbeam/solvers/posture/posture_fixed_step.hpp"

namespace vfbeam {

const char* to_string(PostureMethod m) {
  switch (m) {
    case PostureMethod::static_solve: return "static";
    case PostureMethod::dynamic: return "dynamic";
    case PostureMethod::fixed_step: return "fixed-step";
  }
  return "?";
}

PostureResult posture_result(const PostureStaticResult& r) {
  PostureResult out;
  static_cast<PostureStaticResult&>(out) = r;
  return out;
}

void PostureOptions::validate() const {
  activations.validate();
  posture_parameters(set, overrides);
  static_options.validate();
  relaxation.validate();
  require_in_closed("fs_hz", fs_hz, 2000.0, 1e6);
  require_in_closed("duration_s", duration_s, 0.0, 100.0);
}

PostureResult run_posture(const PostureOptions& in) {
  in.validate();
  const PostureModel model(posture_parameters(in.set, in.overrides), in.model);
  PostureResult out;
  if (in.method == PostureMethod::static_solve) {
    out = posture_result(solve_posture_equilibrium(model, in.activations, in.static_options));
  } else {
    PostureRelaxationResult r = in.method == PostureMethod::dynamic
                                    ? relax_posture(model, in.activations, in.relaxation)
                                    : simulate_fixed_step(model, in.activations, in.fs_hz, in.duration_s,
                                                          in.relaxation.trajectory_interval_s);
    out.status = r.status;
    out.message = r.message;
    out.iterations = static_cast<int>(r.steps);
    out.t_final_s = r.t_final_s;
    out.q = r.q;
    out.outputs = r.outputs;
    out.trajectory = std::move(r.trajectory);
    out.residual_norm_N = posture_residual_norm(model, r.q, in.activations);
  }
  return out;
}

double posture_rest_theta_g(const std::string& set, const PostureOverrides& overrides) {
  PostureOptions in;
  in.set = set;
  in.overrides = overrides;
  const PostureResult out = run_posture(in);
  if (!succeeded(out.status))
    throw SolverFailure(std::string("the rest posture of set ").append(set).append(" did not converge: ").append(out.message));
  return out.outputs.theta_g;
}

const std::array<const char*, kPostureOutputColumns>& posture_output_keys() {
  static const std::array<const char*, kPostureOutputColumns> keys{
      "strain", "strain_t", "strain_r", "strain_a", "theta_g", "xi02", "psi02",
      "theta_a", "xi_a", "psi_a", "glottic_angle_deg", "pgo_area", "length"};
  return keys;
}

std::array<double, kPostureOutputColumns> posture_output_values(const PostureOutputs& o) {
  return {o.strain, o.strain_t, o.strain_r, o.strain_a, o.theta_g, o.xi02, o.psi02,
          o.theta_a, o.xi_a, o.psi_a, o.glottic_angle_deg, o.pgo_area, o.length};
}

}  // namespace vfbeam
