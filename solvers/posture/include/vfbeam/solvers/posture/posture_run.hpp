#pragma once
/// \file posture_run.hpp
/// One posture run as the command line sees it (`vfbeam posture`): its options, its result and
/// run_posture (their JSON/CSV rendering: vfbeam/io/posture_summary.hpp).
#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "vfbeam/core/posture_model.hpp"
#include "vfbeam/solvers/posture/posture_relaxation.hpp"
#include "vfbeam/solvers/posture/posture_static_solver.hpp"

namespace vfbeam {

/// How a posture is solved.

enum class PostureMethod { static_solve, dynamic, fixed_step };

struct PostureOptions {
  Activations activations;
  std::string set = "Alzamendi2020";   ///< posture parameter set
  PostureOverrides overrides;          ///< values replacing the set's (posture_parameters())
  PostureMethod method = PostureMethod::static_solve;
  PostureModelOptions model;
  PostureStaticOptions static_options;
  PostureRelaxationOptions relaxation;
  double fs_hz = 8820.0;         ///< fixed-step: sampling rate [Hz], in [2000, 1e6]
  double duration_s = 2.0;       ///< fixed-step: simulated time [s], in [0, 100]
  /// Throws InvalidInput naming the field (activations a_lca…, set, posture.KEY, fs_hz,
  /// duration_s, the solver options' fields).
  void validate() const;
};

/// A posture run's result: the static solver's result (status, message, iterations,
/// residual_norm_N [N], q, outputs, warnings; the same fields by the same names, so a static
/// run's is its solver's result as it is), with what only the dynamic methods report. For the
/// dynamic and fixed-step methods, iterations counts the accepted steps and residual_norm_N is
/// the scaled joint-balance residual at the end state; residual_evaluations and seconds are the
/// static solve's (0 for the other methods).
struct PostureResult : PostureStaticResult {
  double t_final_s = 0;         ///< dynamic only: the simulated time at the end [s]
  std::vector<PostureTrajectoryPoint> trajectory;  ///< dynamic only, when asked for
};

/// The run's result of a static result (the result itself, no trajectory).
PostureResult posture_result(const PostureStaticResult& r);

/// Static: Newton from rest, and when that fails the relaxation followed by Newton.
/// Dynamic: odeint relaxation from the all-zero state.
PostureResult run_posture(const PostureOptions& in);

/// Deprecated: the names before the entry points' one convention (docs/layout.md, "Entry points").
using PostureRunInput [[deprecated("use PostureOptions")]] = PostureOptions;
using PostureRunOutput [[deprecated("use PostureResult")]] = PostureResult;
[[deprecated("use posture_result")]] inline PostureResult posture_run_output(const PostureStaticResult& r) {
  return posture_result(r);
}

/// The rest half-angle θ_G of a parameter set (all activations 0), static solve [rad].
/// Throws SolverFailure when the rest posture does not converge.
double posture_rest_theta_g(const std::string& set, const PostureOverrides& overrides = {});

/// The JSON keys of the outputs, in order (CSV header of --format csv and the trajectory), and
/// the values of o in that order.
inline constexpr std::size_t kPostureOutputColumns = 13;
const std::array<const char*, kPostureOutputColumns>& posture_output_keys();
std::array<double, kPostureOutputColumns> posture_output_values(const PostureOutputs& o);

const char* to_string(PostureMethod m);

}  // namespace vfbeam
