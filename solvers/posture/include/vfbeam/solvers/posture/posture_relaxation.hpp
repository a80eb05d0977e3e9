#pragma once
/// \file posture_relaxation.hpp
/// The posture dynamics integrated to steady state with Boost.Odeint (adaptive Dormand–Prince
/// 5(4)), from the all-zero initial state of the original code (`InitModel`) or a given state.
///
/// Steady-state criterion (checked every `check_interval_s`): the joint velocities and the
/// rates of the Kelvin stresses are below the thresholds below, i.e. the state moves by less
/// than about threshold / λ_min per second, where λ_min ≈ 10 1/s is the slowest relaxation rate.
#include <functional>
#include <string>
#include <vector>

#include "vfbeam/core/posture_model.hpp"
#include "vfbeam/solvers/base/solver_status.hpp"

namespace vfbeam {

/// The recording interval of a trajectory asked for without one (`vfbeam posture --trajectory`) [s].
inline constexpr double kDefaultTrajectoryInterval_s = 1e-3;

struct PostureRelaxationOptions {
  double t_max_s = 10.0;            ///< time limit (simulated) [s]
  double t_min_s = 0.2;             ///< never stop before this time [s]
  double check_interval_s = 0.01;   ///< interval of the steady-state test [s]
  double abs_tol = 1e-10;           ///< odeint absolute error tolerance (state units)
  double rel_tol = 1e-8;            ///< odeint relative error tolerance
  double strain_rate_tol = 1e-8;    ///< steady when |dε_t/dt|, |dε_r/dt|, |dε_a/dt| ≤ this [1/s]
  double velocity_tol_m_s = 1e-10;  ///< and |dξ_a/dt|, |dψ_a/dt| ≤ this [m/s]
  double angular_tol_rad_s = 1e-8;  ///< and |dθ_a/dt| ≤ this [rad/s]
  double stress_rate_tol_Pa_s = 1e-2;  ///< and every |dσ/dt| ≤ this [Pa/s]
  double trajectory_interval_s = 0.0;  ///< > 0: record the state at this interval
  /// Smallest step [s]. Where the error control asks for less — at the collision switch the
  /// right side jumps — a plain Dormand–Prince step of this size is taken (the original code's
  /// own step is 1/8820 s), so the cost stays bounded; such steps are counted.
  double min_step_s = 1.0 / 8820.0;
  long max_rhs_evaluations = 5000000;  ///< budget; exceeding it ends with time_limit
  void validate() const;
};

struct PostureTrajectoryPoint {
  double t_s;
  PostureOutputs outputs;
};

struct PostureRelaxationResult {
  SolverStatus status = SolverStatus::time_limit;
  std::string message;
  double t_final_s = 0.0;
  long rhs_evaluations = 0;
  long steps = 0;
  long forced_steps = 0;  ///< steps taken at min_step_s without error control
  PostureState state = PostureState::Zero();
  JointState<double> q{};
  PostureOutputs outputs;
  std::vector<PostureTrajectoryPoint> trajectory;
  double seconds = 0.0;
};

PostureRelaxationResult relax_posture(const PostureModel& model, const Activations& a,
                                      const PostureRelaxationOptions& options = {},
                                      const PostureState* y0 = nullptr);

}  // namespace vfbeam
