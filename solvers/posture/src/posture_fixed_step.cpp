#include "vfbeam/solvers/posture/posture_fixed_step.hpp"
#include "vfbeam/solvers/base/stopwatch.hpp"

#include <chrono>
#include <cmath>

#include "vfbeam/core/invalid_input.hpp"

namespace vfbeam {

void posture_fixed_step(const PostureModel& model, const Activations& a, double Ts, PostureState& y) {
  // The Kelvin rates at the old state (forward Euler, both equations with the old values).
  PostureState d;
  model.dynamics(y, a, d);
  PostureState z = y;
  for (int k = 10; k < kPostureStateSize; ++k) z[k] = y[k] + Ts * d[k];
  // Joint accelerations with the new forces at the old joint state.
  PostureState dz;
  model.dynamics(z, a, dz);
  for (int j = 0; j < 5; ++j) {
    const int pos = 2 * j, vel = 2 * j + 1;
    const double acc = dz[vel];
    z[pos] = y[pos] + Ts * y[vel] + 0.5 * Ts * Ts * acc;
    z[vel] = y[vel] + Ts * acc;
  }
  y = z;
}

PostureRelaxationResult simulate_fixed_step(const PostureModel& model, const Activations& a, double fs_hz,
                                            double duration_s, double trajectory_interval_s) {
  require_in_closed("fs_hz", fs_hz, 2000.0, 1e6);
  require_in_closed("duration_s", duration_s, 0.0, 100.0);
  require_in_closed("trajectory_interval_s", trajectory_interval_s, 0.0, 100.0);
  a.validate();
  const auto t0 = std::chrono::steady_clock::now();
  PostureRelaxationResult res;
  const double Ts = 1.0 / fs_hz;
  const long steps = std::lround(duration_s * fs_hz);
  const long window = std::lround(0.1 * fs_hz);
  const long record_every = trajectory_interval_s > 0 ? std::max(1L, std::lround(trajectory_interval_s * fs_hz)) : 0;
  PostureState y = PostureState::Zero();
  PostureOutputs before_last_window = model.outputs(PostureModel::joints_of(y));
  for (long n = 0; n <= steps; ++n) {
    if (record_every > 0 && n % record_every == 0)
      res.trajectory.push_back({n * Ts, model.outputs(PostureModel::joints_of(y))});
    if (n == steps) break;
    if (n == steps - window) before_last_window = model.outputs(PostureModel::joints_of(y));
    posture_fixed_step(model, a, Ts, y);
    if (!y.allFinite()) break;
  }
  res.steps = steps;
  res.rhs_evaluations = 2 * steps;
  res.t_final_s = steps * Ts;
  res.state = y;
  res.q = PostureModel::joints_of(y);
  res.outputs = model.outputs(res.q);
  if (!y.allFinite()) {
    res.status = SolverStatus::non_finite;
    res.message = "the explicit scheme diverged";
  } else if (steps >= window && std::abs(res.outputs.strain - before_last_window.strain) < 1e-9 &&
             std::abs(res.outputs.xi02 - before_last_window.xi02) < 1e-11) {
    res.status = SolverStatus::converged;
    res.message = "steady: |d strain| < 1e-9 and |d xi02| < 1e-11 m over the last 0.1 s";
  } else {
    res.status = SolverStatus::time_limit;
    res.message = "not steady at the end of the run (the last 0.1 s still moved)";
  }
  res.seconds = seconds_since(t0);
  return res;
}

}  // namespace vfbeam
