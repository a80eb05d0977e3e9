#pragma once
/// \file posture_fixed_step.hpp
/// The original code's fixed-step scheme (docs/posture.md §8.1–§8.2), for validation against its
/// transients: forward Euler on the Kelvin stresses, then a constant-acceleration Taylor step
/// of the joints with the accelerations evaluated at the old joint state and the new forces.
#include "vfbeam/core/posture_model.hpp"
#include "vfbeam/solvers/posture/posture_relaxation.hpp"

namespace vfbeam {

/// Advance y by one step of length Ts_s [s] with constant activations a.
void posture_fixed_step(const PostureModel& model, const Activations& a, double Ts_s, PostureState& y);

/// The original procedure (docs/posture.md §8.4): from the all-zero state, `duration_s` seconds at
/// `fs_hz` (≥ 2 kHz: the explicit scheme diverges below about 1.5 kHz). Status converged when,
/// over the last 0.1 s, |Δε_VF| < 1e-9 and |Δξ02| < 1e-11 m; time_limit otherwise.
/// A trajectory is recorded every `trajectory_interval_s` when that is > 0.
PostureRelaxationResult simulate_fixed_step(const PostureModel& model, const Activations& a, double fs_hz,
                                            double duration_s, double trajectory_interval_s = 0.0);

}  // namespace vfbeam
