#include "vfbeam/solvers/posture/posture_relaxation.hpp"
#include "vfbeam/solvers/base/stopwatch.hpp"

#include <array>
#include <chrono>
#include <cmath>

#include <boost/numeric/odeint.hpp>

#include "vfbeam/core/invalid_input.hpp"
#include "vfbeam/solvers/posture/posture_static_solver.hpp"

namespace vfbeam {

void PostureRelaxationOptions::validate() const {
  require_greater("t_max_s", t_max_s, 0.0);
  require_in_closed("t_min_s", t_min_s, 0.0, t_max_s);
  require_greater("check_interval_s", check_interval_s, 0.0);
  require_greater("abs_tol", abs_tol, 0.0);
  require_greater("rel_tol", rel_tol, 0.0);
  require_greater("strain_rate_tol", strain_rate_tol, 0.0);
  require_greater("velocity_tol_m_s", velocity_tol_m_s, 0.0);
  require_greater("angular_tol_rad_s", angular_tol_rad_s, 0.0);
  require_greater("stress_rate_tol_Pa_s", stress_rate_tol_Pa_s, 0.0);
  require_in_closed("trajectory_interval_s", trajectory_interval_s, 0.0, t_max_s);
  require_in_closed("min_step_s", min_step_s, 1e-12, 1e-2);
  if (max_rhs_evaluations < 100)
    throw InvalidInput("max_rhs_evaluations", std::to_string(max_rhs_evaluations), "[100, inf)");
}

namespace {

bool is_steady(const PostureModel& m, const PostureState& y, const PostureState& dy,
               const PostureRelaxationOptions& o) {
  const PostureParameters& p = m.params();
  // dε_a/dt from the joint velocities (docs/posture.md §4).
  const double th = y[4];
  const double deps_a = -(1.0 / p.Lg0_m) *
                        (p.y_caj_m * std::sin(th) * dy[4] - (p.x_caj_m - p.x02_rest_m) * std::cos(th) * dy[4] + dy[2]);
  if (std::abs(dy[0]) > o.velocity_tol_m_s || std::abs(dy[2]) > o.velocity_tol_m_s) return false;
  if (std::abs(dy[4]) > o.angular_tol_rad_s) return false;
  if (std::abs(dy[6]) > o.strain_rate_tol || std::abs(dy[8]) > o.strain_rate_tol ||
      std::abs(deps_a) > o.strain_rate_tol)
    return false;
  for (int k = 10; k < kPostureStateSize; ++k)
    if (std::abs(dy[k]) > o.stress_rate_tol_Pa_s) return false;
  return true;
}

}  // namespace

PostureRelaxationResult relax_posture(const PostureModel& model, const Activations& a,
                                      const PostureRelaxationOptions& o, const PostureState* y0) {
  namespace odeint = boost::numeric::odeint;
  o.validate();
  a.validate();
  const auto t_start = std::chrono::steady_clock::now();
  PostureRelaxationResult res;
  // odeint works on a plain array (the Eigen views below cost nothing).
  using Array = std::array<double, kPostureStateSize>;
  Array ya{};
  Eigen::Map<PostureState> y(ya.data());
  if (y0) y = *y0;
  long rhs = 0;
  auto system = [&](const Array& x, Array& dxdt, double) {
    ++rhs;
    PostureState out;
    model.dynamics(Eigen::Map<const PostureState>(x.data()), a, out);
    Eigen::Map<PostureState>(dxdt.data()) = out;
  };
  using Stepper = odeint::runge_kutta_dopri5<Array>;
  auto stepper = odeint::make_controlled(o.abs_tol, o.rel_tol, Stepper());
  Stepper plain;
  double t = 0.0, dt = 1e-5;
  double window_start = 0.0;
  PostureOutputs window_out = model.outputs(PostureModel::joints_of(y));
  double next_record = 0.0;
  PostureState dy;
  res.status = SolverStatus::time_limit;
  bool still_on_switch = false;  // the joints stood still over the last window, on the switch
  while (true) {
    if (o.trajectory_interval_s > 0.0 && t >= next_record - 1e-12) {
      res.trajectory.push_back({t, model.outputs(PostureModel::joints_of(y))});
      next_record += o.trajectory_interval_s;
    }
    if (!y.allFinite()) { res.status = SolverStatus::non_finite; break; }
    model.dynamics(y, a, dy);
    ++rhs;
    if (t >= o.t_min_s && is_steady(model, y, dy, o)) { res.status = SolverStatus::converged; break; }
    // On the collision switch the right side jumps and the state chatters: steady there means
    // the joints no longer move over a window of 0.1 s (the displacement test of docs/posture.md §8.4).
    if (t >= window_start + 0.1 - 1e-12) {
      const JointState<double> q = PostureModel::joints_of(y);
      const PostureOutputs now = model.outputs(q);
      const bool still = std::abs(now.strain - window_out.strain) < 1e-9 && std::abs(now.xi02 - window_out.xi02) < 1e-10 &&
                         std::abs(now.theta_a - window_out.theta_a) < 1e-8 && std::abs(now.psi_a - window_out.psi_a) < 1e-10;
      still_on_switch = t >= o.t_min_s && still && res.forced_steps > 0 && std::abs(now.xi02) < 1e-5;
      if (still_on_switch) {
        // Only when the balance has no root here; a true equilibrium is left to the rate test.
        if (posture_residual_norm(model, q, a) > 1e-7) {
          res.status = SolverStatus::sliding_equilibrium;
          break;
        }
      }
      window_start = t;
      window_out = now;
    }
    if (t >= o.t_max_s) break;
    double t_end = std::min(t + o.check_interval_s, o.t_max_s);
    if (o.trajectory_interval_s > 0.0) t_end = std::min(t_end, next_record);
    // Adaptive steps up to t_end, landing on it exactly; below min_step_s a plain step.
    while (t < t_end) {
      dt = std::min(dt, t_end - t);
      bool stepped = false;
      while (!stepped) {
        const double h = dt;
        if (stepper.try_step(system, ya, t, dt) == odeint::success) {
          stepped = true;
        } else if (dt < o.min_step_s && h >= std::min(o.min_step_s, t_end - t) * (1 - 1e-12)) {
          // The controller wants a step below the floor: take the floor step unchecked.
          const double hf = std::min(o.min_step_s, t_end - t);
          plain.do_step(system, ya, t, hf);
          t += hf;
          stepper.reset();
          dt = hf;
          ++res.forced_steps;
          stepped = true;
        } else if (dt < o.min_step_s) {
          dt = std::min(o.min_step_s, t_end - t);
        }
      }
      ++res.steps;
      if (rhs > o.max_rhs_evaluations) break;
    }
    if (rhs > o.max_rhs_evaluations) {
      res.status = SolverStatus::time_limit;
      break;
    }
  }
  // Still on the switch at the time limit with a residual below the test above: the
  // balance has no exact root there either (the original collision search is not smooth), and
  // the joints stand still.
  if (res.status == SolverStatus::time_limit && still_on_switch) res.status = SolverStatus::sliding_equilibrium;
  res.rhs_evaluations = rhs;
  res.t_final_s = t;
  res.state = y;
  res.q = PostureModel::joints_of(y);
  res.outputs = model.outputs(res.q);
  res.seconds = seconds_since(t_start);
  switch (res.status) {
    case SolverStatus::converged: res.message = "steady state reached"; break;
    case SolverStatus::sliding_equilibrium:
      res.message = "steady state on the collision switch (the state chatters about xi02 = 0; the joints no longer move)";
      break;
    case SolverStatus::time_limit:
      res.message = rhs > o.max_rhs_evaluations ? "evaluation budget exhausted before steady state"
                                                : "time limit reached before steady state";
      break;
    case SolverStatus::non_finite: res.message = "integration failed (non-finite state or step underflow)"; break;
    default: res.message = to_string(res.status); break;
  }
  return res;
}

}  // namespace vfbeam
